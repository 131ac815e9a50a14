"""Figures of a Variant drawn with matplotlib (Agg, imported lazily) as PNG files.

Files: `DIR/figures/<student>/<exercise>-<name>.png`. A figure whose labels differ between
the set's languages is drawn once per language, as `<exercise>-<name>.<lang>.png`; labels that
are the same in every language (usually math such as `$y(t)$`) give one file for all.

Kinds of figure (see `exgen.model.variant.Figure`):
- "response": `data["t"]`, `data["series"]` = [{"label": Text, "y": [...], "style"?: "dashed"}],
  optional `data["mark"]` = {"t", "y0", "y1", "label": Text} drawn as a vertical segment with
  arrows (the steady-state error), optional `data["xlabel"]`/`data["ylabel"]` (Text);
- "pole-zero": `data["poles"]`, `data["zeros"]` as [[re, im], ...]: x for poles, o for zeros,
  axes through the origin, equal aspect, the multiplicity written next to repeated points.

Same data, same bytes: fixed size and dpi, matplotlib's default style whatever the user's
matplotlibrc says, PNG written without the Software (or any time) metadata. Each PNG carries a
fingerprint of its data (a PNG text chunk); a file whose fingerprint matches is not drawn again,
so `--format md,tex,ipynb` draws each figure once, and students whose figures are identical
(a shared variant) get one drawing written to each of their paths (`plan`, `draw`).

Speed: a picture is a background (axes, grid, ticks and their labels, axis labels) that depends
only on its `layout` — round limits, so that a class's pictures share a few hundred — drawn once
per canvas and restored, with the data drawn on top (`Canvas`). `split` shares the pictures
among parallel `draw`s keeping each background in one of them.
"""

from __future__ import annotations

import hashlib
import json
import math
import struct
import zlib
from pathlib import Path
from typing import Any, Iterable, NamedTuple

from exgen.render.common import atomic_write_bytes, pick, safe_stem
from exgen.model.variant import Figure, ProblemSet, Student, Variant

WIDTH_IN, HEIGHT_IN, DPI = 5.0, 3.2, 100
FINGERPRINT_KEY = "exgen-figure"
_STYLE_VERSION = "4"  # bump when the drawing code changes the pictures
_LEFT, _RIGHT, _BOTTOM, _TOP = 0.12, 0.97, 0.15, 0.96  # axes box in figure fractions
MAX_POINTS = 600  # longer series are thinned for drawing (figures are illustrations)


# ---------------------------------------------------------------------------- names


def _label_texts(figure: Figure) -> list[Any]:
    data = figure.data or {}
    texts: list[Any] = [s.get("label") for s in data.get("series", ()) or ()]
    if isinstance(data.get("mark"), dict):
        texts.append(data["mark"].get("label"))
    texts += [data.get("xlabel"), data.get("ylabel")]
    return [t for t in texts if t]


def depends_on_language(figure: Figure, languages: Iterable[str]) -> bool:
    """Whether some label of the figure reads differently in two of the languages."""
    langs = list(languages)
    for text in _label_texts(figure):
        if isinstance(text, dict) and len({pick(text, lang) for lang in langs}) > 1:
            return True
    return False


def figure_relpath(
    student: Student, variant: Variant, figure: Figure, lang: str, languages: Iterable[str]
) -> str:
    """Path of the PNG relative to the output folder, with `/` separators."""
    stem = f"{safe_stem(variant.exercise)}-{safe_stem(figure.name)}"
    if depends_on_language(figure, languages):
        stem += f".{lang}"
    return f"figures/{safe_stem(student.id)}/{stem}.png"


# ---------------------------------------------------------------------------- fingerprint


def _fingerprint(figure: Figure, lang: str | None) -> str:
    import matplotlib

    payload = {
        "kind": figure.kind,
        "data": figure.data,
        "lang": lang,
        "style": _STYLE_VERSION,
        "matplotlib": matplotlib.__version__,
        "size": [WIDTH_IN, HEIGHT_IN, DPI],
    }
    blob = json.dumps(payload, sort_keys=True, ensure_ascii=False, default=repr)
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()


def _png_text(path: Path, key: str) -> str | None:
    """The value of a tEXt chunk of a PNG file (None if absent or unreadable)."""
    try:
        with open(path, "rb") as handle:
            data = handle.read(4096)  # the text chunks come before the image data
    except OSError:
        return None
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        return None
    pos = 8
    want = key.encode("latin-1")
    while pos + 8 <= len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        ctype = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        if ctype == b"tEXt":
            name, _, value = body.partition(b"\x00")
            if name == want:
                return value.decode("latin-1")
        if ctype in (b"IDAT", b"IEND"):
            return None  # text chunks come before the image data
        pos += 12 + length
    return None


# ---------------------------------------------------------------------------- layout
#
# A picture is its static background (axes, grid, ticks, tick labels, axis labels, the
# pole-zero map's axes through the origin) under its data (lines, markers, the error mark,
# multiplicity labels, legend). The layout — limits, ticks, axis labels — is a pure function of
# the figure's data and language (`layout`), with the limits snapped to a small set of round
# values, so that the ~2,000 pictures of a class share a few hundred backgrounds: each is drawn
# once per canvas and every picture is that background restored plus its data drawn on top.

_BOX = ((_RIGHT - _LEFT) * WIDTH_IN) / ((_TOP - _BOTTOM) * HEIGHT_IN)  # axes width / height
_STEPS = (1.0, 2.0, 5.0)  # tick steps: these × 10^k (short tick labels)
_PZ_X_STEPS = (1.0, 2.0, 2.5, 5.0)  # the pole-zero map's x axis has room for 2.5
_X_BINS, _Y_BINS = 10, 8  # at most this many tick intervals
_PZ_X_BINS, _PZ_X_MAX_BINS, _PZ_Y_BINS = 8, 10, 6  # pole-zero x: aimed at, accepted; y
_Y_MARGIN = 0.02  # of the data's span, above and below: no line lies on a spine
_PZ_PAD = 0.12  # of the points' span, around the points of a pole-zero map


class Layout(NamedTuple):
    """What a picture's background is made of. Two pictures with equal layouts share one."""

    kind: str  # "response" or "pole-zero"
    xlim: tuple[float, float]
    ylim: tuple[float, float]
    xticks: tuple[float, ...]
    yticks: tuple[float, ...]
    xlabel: str
    ylabel: str


def _decimal(m: float, e: int) -> float:
    """The float nearest m × 10^e (m a small multiple of 1/2, exact in binary)."""
    return m * 10.0**e if e >= 0 else m / 10.0 ** (-e)


def _steps_from(raw: float, steps=_STEPS):
    """Nice tick steps (mantissa, exponent), from the smallest one ≥ raw upward."""
    e = math.floor(math.log10(raw)) if raw > 0 else 0
    while True:
        for s in steps:
            if _decimal(s, e) >= raw * (1 - 1e-9):
                yield s, e
        e += 1


def _ticks(lo: float, hi: float, raw: float, steps=_STEPS) -> tuple[float, ...]:
    """The multiples in [lo, hi] (inclusive, up to rounding) of the smallest nice step ≥ raw."""
    s, e = next(_steps_from(raw, steps))
    step = _decimal(s, e)
    k0, k1 = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    return tuple(_decimal(k * s, e) for k in range(k0, k1 + 1))


def _finite(values) -> list[float]:
    """The finite numbers among `values`."""
    try:
        out = [float(v) for v in values or ()]
        if math.isfinite(sum(out)):
            return out
    except (TypeError, ValueError):
        out = []
        for v in values or ():
            try:
                out.append(float(v))
            except (TypeError, ValueError):
                pass
    return [v for v in out if math.isfinite(v)]


def _response_layout(data: dict, lang: str, safe: bool) -> Layout:
    """x: the time window (the kinds end it at a round time); y: the data (series and mark)
    and a small margin, widened to half-multiples of the tick step."""
    t = _finite(data.get("t"))
    x0, x1 = (min(t), max(t)) if t else (0.0, 1.0)
    if not x1 > x0:
        x1 = x0 + 1.0
    n = len(data.get("t") or ())
    ys: list[float] = []
    for series in data.get("series", ()) or ():
        ys += _finite(list(series.get("y", ()) or ())[:n])
    mark = data.get("mark")
    if isinstance(mark, dict):
        ys += _finite([mark.get("y0"), mark.get("y1")])
    lo, hi = (min(ys), max(ys)) if ys else (0.0, 1.0)
    if hi - lo <= 1e-9 * max(1.0, abs(lo), abs(hi)):  # flat data: a range around it
        d = 0.5 * abs(lo) if lo else 1.0
        lo, hi = lo - d, hi + d
    margin = _Y_MARGIN * (hi - lo)
    lo, hi = lo - margin, hi + margin
    for s, e in _steps_from((hi - lo) / _Y_BINS):
        half = _decimal(s / 2, e)  # the limits are on multiples of half a step
        k0, k1 = math.floor(lo / half), math.ceil(hi / half)
        if k1 - k0 <= 2 * _Y_BINS:
            break
    ylim = (_decimal(k0 * s / 2, e), _decimal(k1 * s / 2, e))
    return Layout("response", (x0, x1), ylim,
                  _ticks(x0, x1, (x1 - x0) / _X_BINS), _ticks(*ylim, _decimal(s, e)),
                  _text(data.get("xlabel") or "$t$ (s)", lang, safe),
                  _text(data.get("ylabel") or "", lang, safe))


def _pole_zero_layout(data: dict, lang: str, safe: bool) -> Layout:
    """The points and the origin with some room, x on multiples of a nice step, y centred on
    the points with the height that makes the aspect equal, filling the axes box."""
    points = [p for p in _points(data.get("poles")) + _points(data.get("zeros"))
              if math.isfinite(p[0]) and math.isfinite(p[1])]
    xs = [p[0] for p in points] + [0.0]
    ys = [p[1] for p in points] + [0.0]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
    pad = _PZ_PAD * span
    lo_x, hi_x = min(xs) - pad, max(xs) + pad
    lo_y, hi_y = min(ys) - pad, max(ys) + pad
    need = max(hi_x - lo_x, (hi_y - lo_y) * _BOX)
    for s, e in _steps_from(need / _PZ_X_BINS, _PZ_X_STEPS):
        step = _decimal(s, e)
        k0, k1 = math.floor(lo_x / step), math.ceil(hi_x / step)
        c = math.floor((lo_y + hi_y) / 2 / step + 0.5)  # the y range is centred on a multiple
        while True:  # equal aspect filling the box: widen x in whole steps until y fits
            half = (k1 - k0) * step / _BOX / 2
            if c * step - half <= lo_y and c * step + half >= hi_y:
                break
            if lo_x - k0 * step <= k1 * step - hi_x:
                k0 -= 1
            else:
                k1 += 1
        if k1 - k0 <= _PZ_X_MAX_BINS:
            break
    xlim = (_decimal(k0 * s, e), _decimal(k1 * s, e))
    ylim = (c * step - half, c * step + half)
    return Layout("pole-zero", xlim, ylim,
                  _ticks(*xlim, step, _PZ_X_STEPS), _ticks(*ylim, 2 * half / _PZ_Y_BINS),
                  _text(data.get("xlabel") or "Re(s)", lang, safe),
                  _text(data.get("ylabel") or "Im(s)", lang, safe))


def layout(figure: Figure, lang: str, safe: bool = False) -> Layout:
    """The background of the picture of `figure` in `lang`: a pure function of the figure's
    data and language. `safe`: labels drawn as plain text (see `Canvas.png`)."""
    if figure.kind == "response":
        return _response_layout(figure.data or {}, lang, safe)
    if figure.kind == "pole-zero":
        return _pole_zero_layout(figure.data or {}, lang, safe)
    raise ValueError(f"unknown figure kind {figure.kind!r} (figure {figure.name!r})")


def _group_key(group) -> str:
    """The background a group's picture is drawn on, as a sortable string."""
    fingerprint, figure, lang, _paths = group
    try:
        return repr(layout(figure, lang))
    except Exception:  # noqa: BLE001 - drawing it will say what is wrong
        return f"~{fingerprint}"


_BACKGROUND_COST = 4.0  # drawing a background costs about as much as this many pictures


def split(groups, parts: int) -> list[list]:
    """The groups of `plan` in `parts` lists for parallel `draw`s: the groups of one background
    in the same list (each list draws its backgrounds once), the lists balanced in estimated
    drawing cost (pictures, plus the backgrounds). Deterministic: the same groups give the same
    lists (and `draw` writes the same bytes whichever list a group lands in)."""
    parts = max(1, int(parts))
    buckets: dict[str, list] = {}
    for group in groups:
        buckets.setdefault(_group_key(group), []).append(group)
    out: list[list] = [[] for _ in range(parts)]
    load = [0.0] * parts
    for key in sorted(buckets, key=lambda k: (-len(buckets[k]), k)):
        i = min(range(parts), key=lambda j: (load[j], j))
        out[i].extend(buckets[key])
        load[i] += len(buckets[key]) + _BACKGROUND_COST
    return out


# ---------------------------------------------------------------------------- drawing


class Canvas:
    """One matplotlib Figure and Axes per kind of picture, reused for every picture of a run,
    and the backgrounds drawn so far (the last few, by layout).

    Every picture is drawn the same way: its background (drawn now, or kept from an earlier
    picture with the same layout: the same pixels) restored, then its data artists drawn on
    top, so the bytes never depend on the pictures drawn before (tests/exgen/render/test_render.py)."""

    KEEP = 16  # backgrounds kept (640 KB each); `draw` sorts its groups by background

    def __init__(self):
        import matplotlib
        import matplotlib.style

        self._style = matplotlib.style.context("default")
        self._style.__enter__()
        self._axes: dict[tuple, tuple] = {}  # (kind, y label?) -> (figure, axes)
        self._backgrounds: dict[Layout, Any] = {}  # layout -> Agg buffer region, oldest first
        self._legends: dict[tuple, tuple] = {}  # entries -> (row, column, RGBA pixels)

    def close(self):
        for fig, _ax in self._axes.values():
            fig.clear()
        self._axes.clear()
        self._backgrounds.clear()
        self._legends.clear()
        self._style.__exit__(None, None, None)

    def png(self, figure: Figure, lang: str, fingerprint: str) -> bytes:
        try:
            return self._png(figure, lang, fingerprint, safe=False)
        except ValueError:
            # a label matplotlib's mathtext cannot parse: draw every label as plain text
            return self._png(figure, lang, fingerprint, safe=True)

    def _axes_for(self, kind: str, ylabel: bool = True):
        """The Figure and Axes of `kind` ("response", "pole-zero" or "legend"); `ylabel`:
        whether the pictures have a y label (placed by matplotlib, left of the tick labels)."""
        if (kind, ylabel) not in self._axes:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure as MplFigure

            fig = MplFigure(figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI)
            FigureCanvasAgg(fig)
            fig.subplots_adjust(left=_LEFT, right=_RIGHT, bottom=_BOTTOM, top=_TOP)
            ax = fig.add_subplot(1, 1, 1)
            ax.set_autoscale_on(False)
            if kind == "legend":  # only legends, over transparency (see `_legend`)
                fig.patch.set_visible(False)
                ax.set_axis_off()
            else:
                if kind == "pole-zero":  # the axes through the origin are in every map
                    ax.axhline(0.0, color="0.4", linewidth=0.8, zorder=1)
                    ax.axvline(0.0, color="0.4", linewidth=0.8, zorder=1)
                    ax.grid(True, linewidth=0.5, alpha=0.4)
                else:
                    ax.grid(True, linewidth=0.5, alpha=0.5)
                # The x label goes where matplotlib puts it below the tick labels, which are
                # one line of digits, as high whatever they read: found once here, then fixed
                # (matplotlib would measure every tick label of every background for it).
                ax.set_xticks([0.0, 1.0])
                ax.set_xlabel("x")
                fig.canvas.draw()
                label = ax.xaxis.label
                where = label.get_transform().transform(label.get_position())
                ax.xaxis.set_label_coords(*ax.transAxes.inverted().transform(where))
                ax.set_xlabel("")
                if not ylabel:  # no y label to place
                    ax.yaxis.set_label_coords(0.0, 0.5)
            self._axes[(kind, ylabel)] = (fig, ax)
        return self._axes[(kind, ylabel)]

    def _legend(self, entries: tuple) -> tuple:
        """The legend of response lines `entries` ((label, style, colour), ...) as RGBA pixels
        over transparency, and where they go: its place ("lower right" of the axes box) and
        looks depend on nothing else, so each is drawn once and composited onto the pictures."""
        if entries not in self._legends:
            import numpy as np

            fig, ax = self._axes_for("legend")
            try:
                for label, style, color in entries:
                    ax.plot([], [], style, color=color, linewidth=1.4, label=label)
                ax.legend(loc="lower right", fontsize="small")
                fig.canvas.draw()
            finally:
                for line in list(ax.lines):
                    line.remove()
                if ax.get_legend() is not None:
                    ax.get_legend().remove()
            pixels = np.asarray(fig.canvas.buffer_rgba())
            rows = np.flatnonzero(pixels[:, :, 3].any(axis=1))
            cols = np.flatnonzero(pixels[:, :, 3].any(axis=0))
            r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
            self._legends[entries] = (r0, c0, pixels[r0:r1, c0:c1].copy())
        return self._legends[entries]

    def _png(self, figure: Figure, lang: str, fingerprint: str, safe: bool) -> bytes:
        lay = layout(figure, lang, safe)
        fig, ax = self._axes_for(lay.kind, bool(lay.ylabel))
        if ax.get_xlim() != lay.xlim:
            ax.set_xlim(*lay.xlim)
        if ax.get_ylim() != lay.ylim:
            ax.set_ylim(*lay.ylim)
        background = self._backgrounds.pop(lay, None)
        if background is None:
            ax.set_xticks(lay.xticks)
            ax.set_yticks(lay.yticks)
            ax.set_xlabel(lay.xlabel)
            ax.set_ylabel(lay.ylabel)
            fig.canvas.draw()  # only the background artists are in the axes now
            background = fig.canvas.copy_from_bbox(fig.bbox)
        self._backgrounds[lay] = background  # the most recent last
        while len(self._backgrounds) > self.KEEP:
            del self._backgrounds[next(iter(self._backgrounds))]
        fig.canvas.restore_region(background)
        artists: list = []  # lines (not in the axes) and annotations (in the axes)
        legend = None
        try:
            if lay.kind == "response":
                entries = _draw_response(ax, figure.data or {}, lang, safe, artists)
                if entries:
                    legend = self._legend(entries)
            else:
                _draw_pole_zero(ax, figure.data or {}, artists)
            renderer = fig.canvas.get_renderer()
            for artist in sorted(artists, key=lambda a: a.get_zorder()):  # stable
                artist.draw(renderer)
        finally:
            for artist in artists:
                if artist.axes is not None:
                    artist.remove()
        if legend is not None:  # above everything, as matplotlib draws it
            _composite(fig, *legend)
        return _encode_png(fig, fingerprint)


def _composite(fig, row: int, col: int, over) -> None:
    """Draw RGBA pixels `over` (not premultiplied) onto the opaque Agg buffer of `fig`, their
    top left corner at (row, col): the "over" operator, rounded."""
    import numpy as np

    buffer = np.asarray(fig.canvas.buffer_rgba())
    height, width = over.shape[:2]
    under = buffer[row : row + height, col : col + width, :3].astype(np.uint32)
    alpha = over[:, :, 3:4].astype(np.uint32)
    mixed = (over[:, :, :3].astype(np.uint32) * alpha + under * (255 - alpha) + 127) // 255
    buffer[row : row + height, col : col + width, :3] = mixed.astype(np.uint8)


# zlib level 3: half the time of level 6 on these pictures (1.0 against 2.2 ms) for files a
# fifth larger (about 14 KiB)
_DEFLATE_LEVEL = 3


def _png_chunk(tag: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + tag + body + struct.pack(">I", zlib.crc32(tag + body))


def _encode_png(fig, fingerprint: str) -> bytes:
    """The Agg buffer as an RGB PNG (the figure is opaque) with the pixel density and one text
    chunk, the fingerprint, before the image data: no Software, no time, no matplotlib version.
    Rows unfiltered and deflated (`_DEFLATE_LEVEL`): written here rather than by Pillow, whose
    adaptive row filters cost more time than they save bytes on these mostly flat pictures."""
    import numpy as np

    width, height = fig.canvas.get_width_height()
    rgba = np.asarray(fig.canvas.buffer_rgba())
    rows = np.empty((height, 1 + 3 * width), dtype=np.uint8)
    rows[:, 0] = 0  # each row's filter: None
    rgb = rows[:, 1:].reshape(height, width, 3)
    for channel in range(3):  # (faster than one strided copy)
        rgb[:, :, channel] = rgba[:, :, channel]
    ppm = int(DPI / 0.0254 + 0.5)  # pixels per metre
    return b"".join((
        b"\x89PNG\r\n\x1a\n",
        _png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)),
        _png_chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1)),
        _png_chunk(b"tEXt", FINGERPRINT_KEY.encode("latin-1") + b"\x00" + fingerprint.encode("latin-1")),
        _png_chunk(b"IDAT", zlib.compress(rows, _DEFLATE_LEVEL)),
        _png_chunk(b"IEND", b""),
    ))


def _text(value: Any, lang: str, safe: bool) -> str:
    text = pick(value, lang) if isinstance(value, dict) else str(value or "")
    text = " ".join(text.split())
    if safe:
        text = text.replace("$", "").replace("\\", "")
    return text


def _thin(t: list[float], y: list[float]) -> tuple[list[float], list[float]]:
    n = min(len(t), len(y))
    t, y = list(t[:n]), list(y[:n])
    if n <= MAX_POINTS:
        return t, y
    step = (n - 1) / (MAX_POINTS - 1)
    idx = sorted({round(k * step) for k in range(MAX_POINTS)})
    return [t[i] for i in idx], [y[i] for i in idx]


def _line(ax, x, y, **props):
    """A Line2D in the data coordinates of `ax`, clipped to it, drawn without being added to
    it (adding updates the data limits, and removing it again costs as much)."""
    from matplotlib.lines import Line2D

    line = Line2D(x, y, **props)
    line.set_figure(ax.figure)
    line.set_transform(ax.transData)
    line.set_clip_box(ax.bbox)
    return line


def _draw_response(ax, data: dict, lang: str, safe: bool, artists: list) -> tuple:
    """Add the data artists of a response picture to `ax` (and to `artists`); the entries of
    its legend: ((label, style, colour), ...)."""
    t = [float(v) for v in data.get("t", ())]
    entries = []  # of the legend
    for k, series in enumerate(data.get("series", ())):
        y = [float(v) for v in series.get("y", ())]
        tt, yy = _thin(t, y)
        label = _text(series.get("label"), lang, safe)
        style = "--" if series.get("style") == "dashed" else "-"
        color = f"C{k % 10}"
        artists.append(_line(ax, tt, yy, linestyle=style, color=color, linewidth=1.4))
        if label:
            entries.append((label, style, color))
    mark = data.get("mark")
    if isinstance(mark, dict):
        mt, y0, y1 = float(mark["t"]), float(mark["y0"]), float(mark["y1"])
        color = "tab:red"
        if y0 != y1:
            artists.append(ax.annotate(
                "",
                xy=(mt, y1),
                xytext=(mt, y0),
                arrowprops={"arrowstyle": "<->", "color": color, "linewidth": 1.2,
                            "shrinkA": 0, "shrinkB": 0},
            ))
        else:
            artists.append(_line(ax, [mt], [y0], linestyle="none", marker="o", color=color,
                                 markersize=4))
        label = _text(mark.get("label"), lang, safe)
        if label:
            artists.append(ax.annotate(
                label,
                xy=(mt, (y0 + y1) / 2),
                xytext=(-6, 0),
                textcoords="offset points",
                ha="right",
                va="center",
                color=color,
            ))
    return tuple(entries)


def _points(values) -> list[tuple[float, float]]:
    out = []
    for v in values or ():
        if isinstance(v, (list, tuple)) and len(v) == 2:
            out.append((float(v[0]), float(v[1])))
        else:  # a bare real number
            out.append((float(v), 0.0))
    return out


def _draw_pole_zero(ax, data: dict, artists: list) -> None:
    """Add the data artists of a pole-zero map to `ax` (and to `artists`)."""
    poles, zeros = _points(data.get("poles")), _points(data.get("zeros"))
    if poles:
        artists.append(_line(ax, [p[0] for p in poles], [p[1] for p in poles], marker="x",
                             color="tab:blue", markersize=9, markeredgewidth=2,
                             linestyle="none", zorder=3))
    if zeros:
        artists.append(_line(ax, [z[0] for z in zeros], [z[1] for z in zeros], marker="o",
                             color="tab:green", markerfacecolor="none", markersize=9,
                             markeredgewidth=2, linestyle="none", zorder=3))
    for group in (poles, zeros):
        counts: dict[tuple[float, float], int] = {}
        for re_, im_ in group:
            key = (round(re_, 6), round(im_, 6))
            counts[key] = counts.get(key, 0) + 1
        for (re_, im_), count in sorted(counts.items()):
            if count > 1:
                artists.append(ax.annotate(f"({count})", xy=(re_, im_), xytext=(6, 6),
                                           textcoords="offset points", fontsize="small"))


# ---------------------------------------------------------------------------- writing


def _wanted(pset: ProblemSet, out_dir: Path, figures=None):
    """(path, figure, fingerprint language, drawing language) for every PNG the set needs,
    each path once, sorted by path."""
    langs = tuple(pset.languages) or ("en",)
    jobs: dict[Path, tuple[Figure, str | None, str]] = {}
    for sheet in pset.sheets:
        for variant in sheet.variants:
            for figure in variant.figures:
                if figures is not None and (sheet.student.id, variant.exercise, figure.name) not in figures:
                    continue
                per_lang = depends_on_language(figure, langs)
                for lang in langs if per_lang else langs[:1]:
                    rel = figure_relpath(sheet.student, variant, figure, lang, langs)
                    jobs.setdefault(out_dir / rel, (figure, lang if per_lang else None, lang))
    return [(path, *jobs[path]) for path in sorted(jobs)]


def plan(pset: ProblemSet, out_dir: Path, figures=None) -> list[tuple[str, Figure, str, list[Path]]]:
    """The distinct pictures of the set: (fingerprint, figure, language, paths), in the order
    of their first path. Students who share a variant (or only a figure) share a picture: it
    is drawn once and written to each of their paths."""
    groups: dict[str, tuple[str, Figure, str, list[Path]]] = {}
    known: dict[tuple[int, str | None], str] = {}  # students who share a variant share its Figures
    for path, figure, fp_lang, lang in _wanted(pset, Path(out_dir), figures):
        fingerprint = known.get((id(figure), fp_lang))
        if fingerprint is None:
            fingerprint = known[(id(figure), fp_lang)] = _fingerprint(figure, fp_lang)
        if fingerprint not in groups:
            groups[fingerprint] = (fingerprint, figure, lang, [])
        groups[fingerprint][3].append(path)
    return list(groups.values())


def draw(groups, canvas: Canvas | None = None) -> None:
    """Write each group's PNG to its paths, drawing it only when some path lacks it (a PNG
    whose fingerprint matches is kept as it is)."""
    own = canvas is None
    try:
        # by background: each is drawn once (the order changes no byte of any picture)
        for fingerprint, figure, lang, paths in sorted(groups, key=_group_key):
            stale = [p for p in paths if _png_text(p, FINGERPRINT_KEY) != fingerprint]
            if not stale:
                continue
            if canvas is None:
                canvas = Canvas()
            png = canvas.png(figure, lang, fingerprint)
            for path in stale:
                atomic_write_bytes(path, png)
    finally:
        if own and canvas is not None:
            canvas.close()


def write(pset: ProblemSet, out_dir: Path, figures=None) -> list[Path]:
    """Draw every figure of the set (or only `figures`: a set of (student, exercise, name)).

    PNGs already on disk with the same fingerprint are kept as they are.
    """
    groups = plan(pset, Path(out_dir), figures)
    draw(groups)
    return sorted(path for group in groups for path in group[3])
