"""Figures of a Variant drawn with matplotlib (Agg, imported lazily) as PNG files.

Files: `DIR/figures/<student>/<exercise>-<name>.png`. A figure whose labels differ between
the set's languages is drawn once per language, as `<exercise>-<name>.<lang>.png`; labels that
are the same in every language (usually math such as `$y(t)$`) give one file for all.

Kinds of figure (see `exgen.variant.Figure`):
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
"""

from __future__ import annotations

import hashlib
import io
import json
import struct
from pathlib import Path
from typing import Any, Iterable

from exgen.render.common import atomic_write_bytes, pick, safe_stem
from exgen.variant import Figure, ProblemSet, Student, Variant

WIDTH_IN, HEIGHT_IN, DPI = 5.0, 3.2, 100
FINGERPRINT_KEY = "exgen-figure"
_STYLE_VERSION = "2"  # bump when the drawing code changes the pictures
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


# ---------------------------------------------------------------------------- drawing


class _Canvas:
    """One matplotlib Figure and Axes per kind of picture, reused for every picture of a run.

    Creating an Axes (and its tick objects) costs more than drawing it, so each picture only
    replaces the data artists of the last one. Everything a picture sets (limits, aspect,
    labels, colour cycle, axes box) is reset before it is drawn, so the bytes never depend on
    the pictures drawn before (tests/test_render.py checks it)."""

    def __init__(self):
        import matplotlib
        import matplotlib.style

        self._style = matplotlib.style.context("default")
        self._style.__enter__()
        self._axes: dict[str, tuple] = {}  # kind -> (figure, axes, kept artists, axes box)

    def close(self):
        for fig, *_ in self._axes.values():
            fig.clear()
        self._axes.clear()
        self._style.__exit__(None, None, None)

    def png(self, figure: Figure, lang: str, fingerprint: str) -> bytes:
        try:
            return self._png(figure, lang, fingerprint, safe=False)
        except ValueError:
            # a label matplotlib's mathtext cannot parse: draw it as plain text
            return self._png(figure, lang, fingerprint, safe=True)

    def _fresh_axes(self, kind: str):
        """The Axes for `kind`, emptied of the previous picture's artists and settings."""
        if kind not in self._axes:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure as MplFigure

            fig = MplFigure(figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI)
            FigureCanvasAgg(fig)
            fig.subplots_adjust(left=_LEFT, right=_RIGHT, bottom=_BOTTOM, top=_TOP)
            ax = fig.add_subplot(1, 1, 1)
            if kind == "pole-zero":  # the axes through the origin are in every pole-zero map
                ax.axhline(0.0, color="0.4", linewidth=0.8, zorder=1)
                ax.axvline(0.0, color="0.4", linewidth=0.8, zorder=1)
                ax.grid(True, linewidth=0.5, alpha=0.4)
            else:
                ax.grid(True, linewidth=0.5, alpha=0.5)
            keep = frozenset(ax.lines)
            self._axes[kind] = (fig, ax, keep, ax.get_position(original=True).frozen())
        fig, ax, keep, box = self._axes[kind]
        for artist in [*ax.lines, *ax.texts, *ax.patches, *ax.collections]:
            if artist not in keep:
                artist.remove()
        if ax.get_legend() is not None:
            ax.get_legend().remove()
        ax.set_prop_cycle(None)  # colours start again at C0
        ax.set_aspect("auto")
        ax.set_position(box)
        ax.set_autoscale_on(True)
        ax.set_xlabel("")
        ax.set_ylabel("")
        return fig, ax

    def _png(self, figure: Figure, lang: str, fingerprint: str, safe: bool) -> bytes:
        if figure.kind not in ("response", "pole-zero"):
            raise ValueError(f"unknown figure kind {figure.kind!r} (figure {figure.name!r})")
        fig, ax = self._fresh_axes(figure.kind)
        if figure.kind == "response":
            _draw_response(ax, figure.data, lang, safe)
        else:
            _draw_pole_zero(ax, figure.data, lang, safe)
        ax.relim()  # data limits of this picture's artists only
        ax.autoscale_view()
        fig.canvas.draw()
        return _encode_png(fig, fingerprint)


def _encode_png(fig, fingerprint: str) -> bytes:
    """The Agg buffer as an RGB PNG with one text chunk (the fingerprint): no Software, no
    time, no matplotlib version. Pillow is what matplotlib itself writes PNGs with."""
    from PIL import Image
    from PIL.PngImagePlugin import PngInfo

    width, height = fig.canvas.get_width_height()
    image = Image.frombuffer("RGBA", (width, height), fig.canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    info = PngInfo()
    info.add_text(FINGERPRINT_KEY, fingerprint)
    buf = io.BytesIO()
    # the figure is opaque: RGB is a quarter smaller and faster to compress than RGBA
    image.convert("RGB").save(buf, format="png", pnginfo=info, dpi=(DPI, DPI), compress_level=6)
    return buf.getvalue()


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


def _draw_response(ax, data: dict, lang: str, safe: bool) -> None:
    t = [float(v) for v in data.get("t", ())]
    labelled = False
    for series in data.get("series", ()):
        y = [float(v) for v in series.get("y", ())]
        tt, yy = _thin(t, y)
        label = _text(series.get("label"), lang, safe)
        style = "--" if series.get("style") == "dashed" else "-"
        ax.plot(tt, yy, style, linewidth=1.4, label=label or None)
        labelled = labelled or bool(label)
    mark = data.get("mark")
    if isinstance(mark, dict):
        mt, y0, y1 = float(mark["t"]), float(mark["y0"]), float(mark["y1"])
        color = "tab:red"
        if y0 != y1:
            ax.annotate(
                "",
                xy=(mt, y1),
                xytext=(mt, y0),
                arrowprops={"arrowstyle": "<->", "color": color, "linewidth": 1.2,
                            "shrinkA": 0, "shrinkB": 0},
            )
        else:
            ax.plot([mt], [y0], "o", color=color, markersize=4)
        label = _text(mark.get("label"), lang, safe)
        if label:
            ax.annotate(
                label,
                xy=(mt, (y0 + y1) / 2),
                xytext=(-6, 0),
                textcoords="offset points",
                ha="right",
                va="center",
                color=color,
            )
    ax.set_xlabel(_text(data.get("xlabel") or "$t$ (s)", lang, safe))
    if data.get("ylabel"):
        ax.set_ylabel(_text(data["ylabel"], lang, safe))
    if t:
        ax.set_xlim(min(t), max(t))
    if labelled:
        ax.legend(loc="lower right", fontsize="small")


def _points(values) -> list[tuple[float, float]]:
    out = []
    for v in values or ():
        if isinstance(v, (list, tuple)) and len(v) == 2:
            out.append((float(v[0]), float(v[1])))
        else:  # a bare real number
            out.append((float(v), 0.0))
    return out


def _draw_pole_zero(ax, data: dict, lang: str, safe: bool) -> None:
    poles, zeros = _points(data.get("poles")), _points(data.get("zeros"))
    if poles:
        ax.plot([p[0] for p in poles], [p[1] for p in poles], "x", color="tab:blue",
                markersize=9, markeredgewidth=2, linestyle="none", zorder=3)
    if zeros:
        ax.plot([z[0] for z in zeros], [z[1] for z in zeros], "o", color="tab:green",
                markerfacecolor="none", markersize=9, markeredgewidth=2, linestyle="none",
                zorder=3)
    for group in (poles, zeros):
        counts: dict[tuple[float, float], int] = {}
        for re_, im_ in group:
            key = (round(re_, 6), round(im_, 6))
            counts[key] = counts.get(key, 0) + 1
        for (re_, im_), count in sorted(counts.items()):
            if count > 1:
                ax.annotate(f"({count})", xy=(re_, im_), xytext=(6, 6),
                            textcoords="offset points", fontsize="small")
    xs = [p[0] for p in poles + zeros] + [0.0]
    ys = [p[1] for p in poles + zeros] + [0.0]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
    pad = 0.2 * span
    x0, x1 = min(xs) - pad, max(xs) + pad
    y0, y1 = min(ys) - pad, max(ys) + pad
    # widen one range so that equal aspect fills the axes box exactly
    box = ((_RIGHT - _LEFT) * WIDTH_IN) / ((_TOP - _BOTTOM) * HEIGHT_IN)
    if (x1 - x0) / (y1 - y0) < box:
        grow = ((y1 - y0) * box - (x1 - x0)) / 2
        x0, x1 = x0 - grow, x1 + grow
    else:
        grow = ((x1 - x0) / box - (y1 - y0)) / 2
        y0, y1 = y0 - grow, y1 + grow
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel(_text(data.get("xlabel") or "Re(s)", lang, safe))
    ax.set_ylabel(_text(data.get("ylabel") or "Im(s)", lang, safe))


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
    for path, figure, fp_lang, lang in _wanted(pset, Path(out_dir), figures):
        fingerprint = _fingerprint(figure, fp_lang)
        if fingerprint not in groups:
            groups[fingerprint] = (fingerprint, figure, lang, [])
        groups[fingerprint][3].append(path)
    return list(groups.values())


def draw(groups, canvas: _Canvas | None = None) -> None:
    """Write each group's PNG to its paths, drawing it only when some path lacks it (a PNG
    whose fingerprint matches is kept as it is)."""
    own = canvas is None
    try:
        for fingerprint, figure, lang, paths in groups:
            stale = [p for p in paths if _png_text(p, FINGERPRINT_KEY) != fingerprint]
            if not stale:
                continue
            if canvas is None:
                canvas = _Canvas()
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
