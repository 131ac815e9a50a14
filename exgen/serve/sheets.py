"""A Markdown sheet of OUT as HTML for the page: math as MathML rendered here (latex2mathml,
no network, no script), figures pointed at the student's own figure route, raw HTML never
passed through, and the sheet split after each question so that the page can put an answer
field there.

    render_sheet(markdown_text, figure_url) -> Sheet(title, parts)

``parts`` is a list of ``("html", text)`` and ``("question", question_id)``: a question is
the line that ends with the sheet's ``*(1 point · `id`)*`` tail (exgen.render.markdown).
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass
from typing import Callable

from latex2mathml.converter import convert as latex_to_mathml
from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

__all__ = ["Sheet", "render_sheet"]

# the tail exgen.render.markdown puts after each question's prompt
QUESTION_TAIL = re.compile(r"\*\([^()`]*·\s*`([^`]+)`\)\*\s*$")
FIGURE_SRC = re.compile(r"(?:\.\./)*figures/[^/]+/([A-Za-z0-9][A-Za-z0-9._-]*\.png)$")


@dataclass(frozen=True)
class Sheet:
    title: str
    parts: tuple[tuple[str, str], ...]


def _math(display: bool):
    def render(self, tokens, idx, options, env):
        latex = tokens[idx].content.strip()
        try:
            return latex_to_mathml(latex, display="block" if display else "inline")
        except Exception:  # noqa: BLE001 - a formula latex2mathml cannot read is shown as code
            return f"<code>{html.escape(latex)}</code>"
    return render


def _parser(figure_url: Callable[[str], str]) -> MarkdownIt:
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
        token.attrSet("src", figure_url(found.group(1)) if found else "")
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


def render_sheet(text: str, figure_url: Callable[[str], str]) -> Sheet:
    md = _parser(figure_url)
    title, lines = _body(text)
    parts: list[tuple[str, str]] = []
    chunk: list[str] = []
    for line in lines:
        chunk.append(line)
        found = QUESTION_TAIL.search(line)
        if found:
            parts.append(("html", md.render("\n".join(chunk))))
            parts.append(("question", found.group(1)))
            chunk = []
    if chunk:
        parts.append(("html", md.render("\n".join(chunk))))
    return Sheet(title=html.escape(title), parts=tuple(parts))
