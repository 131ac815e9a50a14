"""The rich-text mini format of `exgen.model.variant`, converted to Markdown and to LaTeX.

The format: paragraphs separated by blank lines; lines starting with `- ` are bullets (an
indented line after a bullet continues it); inline math between `$...$`, display math between
`$$...$$`, `**bold**`; `\\$` is a literal dollar sign.

Markdown keeps the format (normalized). LaTeX escapes the prose (`%`, `&`, `_`, `#`, `{`, ...),
keeps the math verbatim, and turns the Unicode symbols pdflatex does not know (Greek letters,
`∞`, `≤`, ...) into commands, in prose and in math alike.

An unclosed `$` or `$$` is a UserError: it comes from a bank's statement template.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from exgen.model.errors import UserError

# ---------------------------------------------------------------------------- parsing


@dataclass(frozen=True)
class Node:
    kind: str  # "text", "math", "display", "bold"
    value: str = ""
    children: tuple["Node", ...] = ()


Block = tuple[str, object]  # ("para", str) or ("list", [str, ...])


def _snippet(text: str, at: int) -> str:
    piece = text[max(0, at - 10) : at + 30].replace("\n", " ")
    return piece


def _find_close(text: str, start: int, delim: str) -> int:
    """Index of the next unescaped `delim` at or after `start`, or -1."""
    i = start
    while True:
        j = text.find(delim, i)
        if j < 0:
            return -1
        if j > 0 and text[j - 1] == "\\" and (j < 2 or text[j - 2] != "\\"):
            i = j + 1
            continue
        return j


# what ends a run of plain text: an escaped dollar, display or inline math, bold
_SPECIAL = re.compile(r"\\\$|\$\$|\$|\*\*")


def _tokens(text: str) -> list[tuple[str, str]]:
    """Flat tokens: ("text", s), ("math", s), ("display", s), ("bold", "")."""
    out: list[tuple[str, str]] = []
    buf: list[str] = []
    i, n = 0, len(text)

    def flush():
        if buf:
            out.append(("text", "".join(buf)))
            buf.clear()

    while i < n:
        m = _SPECIAL.search(text, i)
        if m is None:
            buf.append(text[i:])
            break
        if m.start() > i:
            buf.append(text[i : m.start()])
        i, token = m.start(), m.group()
        if token == "\\$":
            buf.append("$")
            i += 2
        elif token == "$$":
            j = _find_close(text, i + 2, "$$")
            if j < 0:
                raise UserError(f"unclosed '$$' (display math) in text: \"{_snippet(text, i)}\"")
            flush()
            out.append(("display", text[i + 2 : j].strip()))
            i = j + 2
        elif token == "$":
            j = _find_close(text, i + 1, "$")
            if j < 0:
                raise UserError(f"unclosed '$' (inline math) in text: \"{_snippet(text, i)}\"")
            flush()
            out.append(("math", text[i + 1 : j]))
            i = j + 1
        else:
            flush()
            out.append(("bold", ""))
            i += 2
    flush()
    return out


def parse_inline(text: str) -> tuple[Node, ...]:
    """Inline nodes of one paragraph or bullet (bold may contain math, never nests)."""
    tokens = _tokens(text)
    marks = [k for k, (kind, _) in enumerate(tokens) if kind == "bold"]
    if len(marks) % 2:
        # an unmatched `**` is literal text
        last = marks.pop()
        tokens[last] = ("text", "**")
    pairs = {marks[k]: marks[k + 1] for k in range(0, len(marks), 2)}
    nodes: list[Node] = []
    k = 0
    while k < len(tokens):
        if k in pairs:
            end = pairs[k]
            inner = tuple(_leaf(t) for t in tokens[k + 1 : end])
            nodes.append(Node("bold", children=inner))
            k = end + 1
        else:
            nodes.append(_leaf(tokens[k]))
            k += 1
    return _merge_text(nodes)


def _leaf(token: tuple[str, str]) -> Node:
    kind, value = token
    if kind == "bold":  # cannot happen after pairing, kept literal for safety
        return Node("text", "**")
    return Node(kind, value)


def _merge_text(nodes: list[Node]) -> tuple[Node, ...]:
    out: list[Node] = []
    for node in nodes:
        if node.kind == "text" and out and out[-1].kind == "text":
            out[-1] = Node("text", out[-1].value + node.value)
        elif node.kind == "text" and not node.value:
            continue
        else:
            out.append(node)
    return tuple(out)


def _open_display(line: str, open_: bool) -> bool:
    """Whether display math is still open after `line` (counts unescaped `$$`)."""
    count = len(re.findall(r"(?<!\\)\$\$", line))
    return open_ ^ (count % 2 == 1)


def parse_blocks(text: str) -> list[Block]:
    """Paragraphs and bullet lists, in order."""
    text = (text or "").replace("\r\n", "\n").replace("\r", "\n")
    lines = [line.rstrip() for line in text.split("\n")]
    chunks: list[list[str]] = [[]]
    in_display = False
    for line in lines:
        if not line.strip() and not in_display:
            if chunks[-1]:
                chunks.append([])
            continue
        if not line.strip():
            continue  # a blank line inside $$...$$ would break LaTeX and Markdown
        chunks[-1].append(line)
        in_display = _open_display(line, in_display)
    blocks: list[Block] = []
    for chunk in chunks:
        if not chunk:
            continue
        para: list[str] = []
        items: list[str] = []
        for line in chunk:
            if line.startswith("- "):
                if para:
                    blocks.append(("para", "\n".join(para)))
                    para = []
                items.append(line[2:].strip())
            elif items and line.startswith(" "):
                items[-1] += "\n" + line.strip()
            else:
                if items:
                    blocks.append(("list", items))
                    items = []
                para.append(line.strip())
        if para:
            blocks.append(("para", "\n".join(para)))
        if items:
            blocks.append(("list", items))
    return blocks


# ---------------------------------------------------------------------------- Markdown


def _md_nodes(nodes: tuple[Node, ...]) -> str:
    parts: list[str] = []
    for node in nodes:
        if node.kind == "text":
            parts.append(node.value.replace("$", "\\$"))
        elif node.kind == "math":
            parts.append(f"${node.value}$")
        elif node.kind == "display":
            parts.append(f"\n$${node.value}$$\n")
        elif node.kind == "bold":
            inner = _md_nodes(node.children)
            stripped = inner.strip()
            if stripped:
                lead = inner[: len(inner) - len(inner.lstrip())]
                trail = inner[len(inner.rstrip()) :]
                parts.append(f"{lead}**{stripped}**{trail}")
            else:
                parts.append(inner)
    text = "".join(parts)
    # display math on its own lines, without blank lines around inside a paragraph
    text = re.sub(r"[ \t]*\n[ \t]*", "\n", text)
    return text.strip("\n ")


@functools.lru_cache(maxsize=8192)  # the same texts recur across students and sheets
def to_markdown(text: str) -> str:
    """Rich text -> Markdown (paragraphs separated by one blank line, `- ` bullets)."""
    out: list[str] = []
    for kind, value in parse_blocks(text):
        if kind == "para":
            out.append(_md_nodes(parse_inline(value)))
        else:
            items = []
            for item in value:
                body = _md_nodes(parse_inline(item)).replace("\n", "\n  ")
                items.append(f"- {body}")
            out.append("\n".join(items))
    return "\n\n".join(out)


@functools.lru_cache(maxsize=8192)
def inline_markdown(text: str) -> str:
    """Rich text on one line (titles, captions, table cells): no paragraphs, no bullets."""
    pieces = []
    for line in _one_line_pieces(text):
        nodes = tuple(Node("math", n.value) if n.kind == "display" else n for n in parse_inline(line))
        pieces.append(_md_nodes(nodes).replace("\n", " "))
    return " ".join(p for p in pieces if p)


def _one_line_pieces(text: str):
    """Each paragraph and each list item of rich text, in order: what a one-line rendering joins."""
    for kind, value in parse_blocks(text):
        yield from ([value] if kind == "para" else value)


def markdown_cell(text: str) -> str:
    """Inline Markdown safe inside a table cell (pipes escaped)."""
    return inline_markdown(text).replace("|", "\\|")


# ---------------------------------------------------------------------------- LaTeX

_LATEX_SPECIALS = {
    "\\": r"\textbackslash{}",
    "{": r"\{",
    "}": r"\}",
    "$": r"\$",
    "&": r"\&",
    "%": r"\%",
    "#": r"\#",
    "_": r"\_",
    "^": r"\textasciicircum{}",
    "~": r"\textasciitilde{}",
    "<": r"\textless{}",
    ">": r"\textgreater{}",
    "|": r"\textbar{}",
    '"': r"\textquotedbl{}",
}

# Unicode that pdflatex (utf8 inputenc, T1) does not know, as math commands.
_UNICODE_MATH = {
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\varepsilon",
    "ϵ": r"\epsilon", "ζ": r"\zeta", "η": r"\eta", "θ": r"\theta", "ϑ": r"\vartheta",
    "ι": r"\iota", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu", "ν": r"\nu", "ξ": r"\xi",
    "π": r"\pi", "ρ": r"\rho", "σ": r"\sigma", "ς": r"\varsigma", "τ": r"\tau",
    "υ": r"\upsilon", "φ": r"\varphi", "ϕ": r"\phi", "χ": r"\chi", "ψ": r"\psi",
    "ω": r"\omega", "Γ": r"\Gamma", "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda",
    "Ξ": r"\Xi", "Π": r"\Pi", "Σ": r"\Sigma", "Υ": r"\Upsilon", "Φ": r"\Phi", "Ψ": r"\Psi",
    "Ω": r"\Omega", "∞": r"\infty", "≤": r"\leq", "≥": r"\geq", "≠": r"\neq",
    "≈": r"\approx", "≡": r"\equiv", "∼": r"\sim", "→": r"\to", "←": r"\leftarrow",
    "↔": r"\leftrightarrow", "⇒": r"\Rightarrow", "⇐": r"\Leftarrow", "⇔": r"\Leftrightarrow",
    "∈": r"\in", "∉": r"\notin", "⊂": r"\subset", "⊆": r"\subseteq", "∪": r"\cup",
    "∩": r"\cap", "∅": r"\emptyset", "ℝ": r"\mathbb{R}", "ℂ": r"\mathbb{C}",
    "ℕ": r"\mathbb{N}", "ℤ": r"\mathbb{Z}", "√": r"\surd", "−": "-", "∓": r"\mp",
    "∂": r"\partial", "∑": r"\sum", "∏": r"\prod", "∫": r"\int", "⋅": r"\cdot",
    "∗": "*", "′": r"\prime", "∠": r"\angle", "∀": r"\forall", "∃": r"\exists",
    "ℓ": r"\ell", "∇": r"\nabla", "⊥": r"\perp", "∥": r"\parallel", "≪": r"\ll",
    "≫": r"\gg", "↑": r"\uparrow", "↓": r"\downarrow", "∘": r"\circ",
    "○": r"\circ", "●": r"\bullet", "•": r"\bullet", "✓": r"\checkmark", "□": r"\square",
    "⊕": r"\oplus", "⊗": r"\otimes",
}
# Latin-1 characters pdflatex knows in prose but not in math.
_LATIN1_MATH = {
    "·": r"\cdot", "×": r"\times", "±": r"\pm", "°": r"^\circ", "²": "^2", "³": "^3",
    "¹": "^1", "µ": r"\mu", "÷": r"\div", "¬": r"\neg", "½": r"\tfrac12",
}
_SPACES = {"\u00a0": "~", "\u202f": r"\,", "\u2009": r"\,", "\u200b": "", "\u00ad": r"\-"}


def _unicode_prose(c: str) -> str | None:
    if c in _UNICODE_MATH:
        return r"\ensuremath{" + _UNICODE_MATH[c] + "}"
    return _SPACES.get(c)


def escape_latex(text: str) -> str:
    """Plain text -> LaTeX prose (no math): specials escaped, Unicode symbols as commands."""
    out: list[str] = []
    for c in text:
        if c in _LATEX_SPECIALS:
            out.append(_LATEX_SPECIALS[c])
            continue
        repl = _unicode_prose(c)
        out.append(c if repl is None else repl)
    return "".join(out)


def latex_math(math: str) -> str:
    """Math kept verbatim, except Unicode symbols pdflatex would reject."""
    out: list[str] = []
    for c in math:
        cmd = _UNICODE_MATH.get(c) or _LATIN1_MATH.get(c)
        if cmd is not None:
            # a space ends a control word (`\\varepsilon x`) and keeps operator spacing
            out.append(cmd + " " if re.search(r"\\[A-Za-z]+$", cmd) else cmd)
        elif c in _SPACES:
            out.append(" " if c != "\u00ad" else "")
        else:
            out.append(c)
    return "".join(out)


def _tex_nodes(nodes: tuple[Node, ...], display_inline: bool = False) -> str:
    parts: list[str] = []
    for node in nodes:
        if node.kind == "text":
            parts.append(escape_latex(node.value))
        elif node.kind == "math":
            parts.append(f"${latex_math(node.value)}$")
        elif node.kind == "display":
            if display_inline:
                parts.append(f"$\\displaystyle {latex_math(node.value)}$")
            else:
                parts.append(f"\n\\[ {latex_math(node.value)} \\]\n")
        elif node.kind == "bold":
            parts.append(r"\textbf{" + _tex_nodes(node.children, True) + "}")
    text = "".join(parts)
    text = re.sub(r"[ \t]*\n[ \t]*", "\n", text)
    return text.strip("\n ")


@functools.lru_cache(maxsize=8192)
def to_latex(text: str) -> str:
    """Rich text -> LaTeX body (paragraphs separated by one blank line, itemize lists)."""
    out: list[str] = []
    for kind, value in parse_blocks(text):
        if kind == "para":
            out.append(_tex_nodes(parse_inline(value)))
        else:
            items = []
            for item in value:
                body = _tex_nodes(parse_inline(item))
                # `\item [x]` would read `[x]` as the item's label
                items.append(r"\item " + ("{}" if body.startswith("[") else "") + body)
            out.append("\\begin{itemize}\n" + "\n".join(items) + "\n\\end{itemize}")
    return "\n\n".join(out)


@functools.lru_cache(maxsize=8192)
def inline_latex(text: str) -> str:
    """Rich text on one line (titles, captions, table cells): no paragraphs, no lists."""
    pieces = [_tex_nodes(parse_inline(line), display_inline=True).replace("\n", " ")
              for line in _one_line_pieces(text)]
    return " ".join(p for p in pieces if p)
