"""A Markdown sheet of OUT as HTML for the page: math as MathML rendered here (latex2mathml,
no network, no script), figures pointed at the student's own figure route, raw HTML never
passed through, and the sheet split after each question so that the page can put an answer
field there.

    render_sheet(markdown_text, figure_prefix) -> Sheet(title, parts)
    Sheets(workers=1).get(text, figure_prefix) -> Sheet     # in a worker process, cached

``parts`` is a list of ``("html", text)`` and ``("question", question_id)``: a question is
the line that ends with the sheet's ``*(1 point · `id`)*`` tail (exgen.render.markdown).
A figure ``../../figures/<id>/<name>.png`` becomes ``<figure_prefix><name>``.

Rendering is pure Python (about 0.1 s a sheet), so the page renders in a worker process of
its own (the server's event loop keeps answering checks meanwhile) and keeps the result: a
page without JavaScript is rendered again after every Preview and Check.
"""

from __future__ import annotations

import collections
import functools
import html
import multiprocessing
import re
import threading
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from urllib.parse import quote

from latex2mathml.converter import convert as latex_to_mathml
from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

__all__ = ["Sheet", "Sheets", "render_sheet"]

# the tail exgen.render.markdown puts after each question's prompt
QUESTION_TAIL = re.compile(r"\*\([^()`]*·\s*`([^`]+)`\)\*\s*$")
FIGURE_SRC = re.compile(r"(?:\.\./)*figures/[^/]+/([A-Za-z0-9][A-Za-z0-9._-]*\.png)$")


@dataclass(frozen=True)
class Sheet:
    title: str
    parts: tuple[tuple[str, str], ...]


@functools.lru_cache(maxsize=50_000)
def _mathml(latex: str, display: bool) -> str:
    try:
        return latex_to_mathml(latex, display="block" if display else "inline")
    except Exception:  # noqa: BLE001 - a formula latex2mathml cannot read is shown as code
        return f"<code>{html.escape(latex)}</code>"


def _math(display: bool):
    def render(self, tokens, idx, options, env):
        return _mathml(tokens[idx].content.strip(), display)
    return render


@functools.cache
def _parser() -> MarkdownIt:
    md = MarkdownIt("commonmark", {"html": False}).enable("table")
    md.use(dollarmath_plugin, double_inline=True)
    md.add_render_rule("math_inline", _math(False))
    md.add_render_rule("math_inline_double", _math(True))
    md.add_render_rule("math_block", _math(True))
    md.add_render_rule("math_block_label", _math(True))
    default_image = md.renderer.rules["image"]

    def image(self, tokens, idx, options, env):
        token = tokens[idx]
        found = FIGURE_SRC.search(token.attrGet("src") or "")
        token.attrSet("src", env["figure_prefix"] + quote(found.group(1)) if found else "")
        return default_image(tokens, idx, options, env)

    md.add_render_rule("image", image)
    return md


def _body(text: str) -> tuple[str, list[str]]:
    """(the title, the lines after the header): the header (student, access code, variant
    keys) is the page's business, not the sheet's."""
    lines = text.splitlines()
    title = lines[0].lstrip("# ").strip() if lines and lines[0].startswith("# ") else ""
    start = next((i for i, line in enumerate(lines) if line.startswith("## ")), len(lines))
    return title, lines[start:]


def render_sheet(text: str, figure_prefix: str) -> Sheet:
    md = _parser()
    env = {"figure_prefix": figure_prefix}
    title, lines = _body(text)
    parts: list[tuple[str, str]] = []
    chunk: list[str] = []
    for line in lines:
        chunk.append(line)
        found = QUESTION_TAIL.search(line)
        if found:
            parts.append(("html", md.render("\n".join(chunk), env)))
            parts.append(("question", found.group(1)))
            chunk = []
    if chunk:
        parts.append(("html", md.render("\n".join(chunk), env)))
    return Sheet(title=html.escape(title), parts=tuple(parts))


class Sheets:
    """Rendered sheets, kept (the ``keep`` most recent), rendered in a worker process."""

    def __init__(self, workers: int = 1, keep: int = 2048):
        self._executor = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"))
        # fork the worker now, before the server starts its threads (a fork among threads can
        # copy a lock that one of them holds)
        self._executor.submit(int).result()
        self._kept: collections.OrderedDict = collections.OrderedDict()
        self._keep = keep
        self._lock = threading.Lock()

    def get(self, text: str, figure_prefix: str) -> Sheet:
        key = (text, figure_prefix)
        with self._lock:
            if key in self._kept:
                self._kept.move_to_end(key)
                return self._kept[key]
        sheet = self._executor.submit(render_sheet, text, figure_prefix).result()
        with self._lock:
            self._kept[key] = sheet
            while len(self._kept) > self._keep:
                self._kept.popitem(last=False)
        return sheet

    def close(self) -> None:
        self._executor.shutdown(cancel_futures=True)
