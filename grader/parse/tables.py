"""Tables (such as a Routh array): rows and entries found on the tokens, then each entry read
as one expression.

One syntax for both languages: rows are separated by ``;`` or line breaks; entries by ``,``,
``|`` or tabs (or, when a row has none of these, by spaces). A decimal comma (``0,5``: a
comma between two digits, no space) can only be told from an entry separator when the entries
are separated by ``|`` or tabs; in Portuguese, anywhere else, it is refused as ambiguous with a
hint (never guessed). In English the comma always separates entries."""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Iterable, Mapping

import sympy

from grader.parse.build import values
from grader.parse.context import Context
from grader.parse.errors import error
from grader.parse.grammar import Grammar
from grader.parse.limits import Limits
from grader.parse.normalize import normalize
from grader.parse.tokens import Token, is_op, refuse_empty, tokenize

__all__ = ["parse_table"]

_BINOPS = frozenset({"+", "-", "*", "/", "^", "±"})
_LABEL_RE = re.compile(r"[A-Za-z][0-9]*(\^\(?[0-9]+\)?)?\Z")
_BARE_LABEL_RE = re.compile(r"s(\^?\(?[0-9]+\)?)\Z")
_OPEN = ("(", "[", "{")
_CLOSE = (")", "]", "}")


def parse_table(text: str, *, names: Iterable[str] | None = None,
                aliases: Mapping[str, str] | None = None, lang: str = "en",
                limits: Limits | None = None,
                imaginary: bool = True) -> list[list[sympy.Expr]]:
    """A table (such as a Routh array) -> list of rows, each a list of values.

    The same syntax in both languages: rows separated by ``;`` or line breaks, entries by
    ``,``, ``|`` or tabs; a row with none of these is split at spaces (``1 -3 2`` has three
    entries, while a lone operator joins its neighbours: ``2ε + 1  3`` has two). A row label
    (``s^3:``, ``s3:``, ``s³:``, or ``s3 |``) is dropped, blank rows are skipped, and a row of
    zeros followed by a row with the same label (the notes' layout of special case II) is the
    row that the next one replaces. The nested form ``[[1, 2], [3, 4]]`` is accepted too. A
    decimal comma is read only in a table whose entries are separated by ``|`` or tabs; in
    Portuguese a comma between two digits anywhere else is refused (``ambiguous``)."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    if not isinstance(text, str):
        raise TypeError(f"the text to parse must be a str, not {type(text).__name__}")
    if len(text) > ctx.limits.max_length:
        raise error("too_long", None, n=len(text), max=ctx.limits.max_length)
    ctx.text, ctx.pmap = normalize(_latex_array(text))
    # commas are always tokens here: whether one is a decimal comma is decided below
    toks = refuse_empty(tokenize(ctx.text, "en", ctx.limits, ctx.pos))
    body = _tabs_as_bars(toks[:-1], ctx)
    bars = any(_depth0(body, lambda t: is_op(t, "|")))
    body = _decimal_commas(body, ctx, bars)
    rows_toks = _nested_rows(body)
    if rows_toks is None:
        rows_toks = _split_top(_strip_matrix(body),
                               lambda t: t.kind == "nl" or is_op(t, ";"))
    table: list[list[sympy.Expr]] = []
    labels: list[str | None] = []
    cells = 0
    for row in rows_toks:
        row, label = _drop_label(row, ctx)
        if not row:
            continue
        seps = _entry_separators(row)
        if any(seps):
            entries = [[]]
            for t, is_sep in zip(row, seps):
                if is_sep:
                    entries.append([])
                else:
                    entries[-1].append(t)
            if entries and not entries[-1] and len(entries) > 1 and is_op(row[-1], "|"):
                entries.pop()  # a trailing "|" (a table drawn with borders)
            for e in entries:
                if not e:
                    raise error("missing_item", ctx.pos(row[0]), tok=",")
        else:
            entries = _space_chunks(row)
        row_values = []
        for e in entries:
            row_values.append(_entry(e, ctx))
            cells += 1
            if cells > ctx.limits.max_items:
                raise error("too_many_items", ctx.pos(e[0]), max=ctx.limits.max_items)
        if (table and label is not None and labels[-1] == label
                and all(v == 0 for v in table[-1])):
            table.pop()  # "s^1: 0" then "s^1: 4": the row of zeros and the row replacing it
            labels.pop()
        table.append(row_values)
        labels.append(label)
    if not table:
        raise error("empty_answer")
    return table


_ARRAY_OPEN = re.compile(r"\\begin\s*\{(?:array|tabular|matrix|bmatrix|pmatrix)\}(?:\s*\{[^{}]*\})?")
_ARRAY_CLOSE = re.compile(r"\\end\s*\{(?:array|tabular|matrix|bmatrix|pmatrix)\}|\\hline")


def _latex_array(text: str) -> str:
    """A LaTeX array (``\\begin{array}{cc} 1 & K \\\\ 5 & 2 \\end{array}``) in the table
    syntax, character for character (``&`` -> ``|``, ``\\\\`` -> ``;``), so that positions stay
    those of the text typed. The entries are read as any other (LaTeX in them is the parser's
    business)."""
    if "\\begin" not in text and "&" not in text:
        return text
    text = _ARRAY_OPEN.sub(lambda m: " " * len(m.group()), text)
    text = _ARRAY_CLOSE.sub(lambda m: " " * len(m.group()), text)
    return text.replace("\\\\", "; ").replace("&", "|")


def _tabs_as_bars(toks, ctx: Context) -> list[Token]:
    """A tab between two tokens of one line (pasted from a spreadsheet): a ``|`` there."""
    out: list[Token] = []
    for k, t in enumerate(toks):
        if k and t.kind not in ("nl", "end") and out[-1].kind != "nl" \
                and "\t" in ctx.text[toks[k - 1].end:t.start] \
                and not is_op(t, "|") and not is_op(toks[k - 1], "|"):
            out.append(Token("op", "|", t.start, t.start, True))
        out.append(t)
    return out


def _decimal_commas(toks, ctx: Context, bars: bool):
    """Digits, a comma and digits with no space (``0,5``): a decimal number in a Portuguese
    table whose entries are separated by ``|`` or tabs; elsewhere in Portuguese, ambiguous
    (refused with a hint); in English, an entry separator."""
    if ctx.lang != "pt":
        return toks
    out: list[Token] = []
    i, n = 0, len(toks)
    while i < n:
        t = toks[i]
        if (t.kind == "num" and i + 2 < n and is_op(toks[i + 1], ",")
                and toks[i + 2].kind == "num" and toks[i + 1].start == t.end
                and toks[i + 2].start == toks[i + 1].end):
            whole, frac = ctx.raw(t), ctx.raw(toks[i + 2])
            if not bars or not whole.isdigit() or not frac.isdigit():
                raise error("table_comma", ctx.pos(t), text=ctx.text[t.start:toks[i + 2].end],
                            point=f"{whole}.{frac}", two=f"{whole}, {frac}")
            number = Fraction(int(whole + frac), 10 ** len(frac))
            out.append(Token("num", number, t.start, toks[i + 2].end, t.spaced))
            i += 3
            continue
        out.append(t)
        i += 1
    return out


def _depth0(toks, pred):
    """For each token: whether it is outside every bracket and ``pred`` holds."""
    depth = 0
    for t in toks:
        if t.kind == "op":
            if t.value in _OPEN:
                depth += 1
            elif t.value in _CLOSE:
                depth -= 1
        yield depth == 0 and pred(t)


def _split_top(toks, pred) -> list[list[Token]]:
    """``toks`` split at the tokens outside brackets where ``pred`` holds."""
    out: list[list[Token]] = [[]]
    for t, is_sep in zip(toks, _depth0(toks, pred)):
        if is_sep:
            out.append([])
        else:
            out[-1].append(t)
    return out


def _entry_separators(row) -> list[bool]:
    """For each token of a row: whether it separates two entries (``,`` or ``|`` outside
    brackets; a tab became a ``|``)."""
    return list(_depth0(row, lambda t: is_op(t, ",", "|")))


def _nested_rows(body):
    """Rows of ``[[1, 2], [3, 4]]``, or None when the text is not in that form."""
    b = [t for t in body if t.kind != "nl"]
    if len(b) < 4 or not (is_op(b[0], "[") and is_op(b[1], "[")):
        return None
    if not is_op(b[-1], "]"):
        return None
    rows = []
    for part in _split_top(b[1:-1], lambda t: is_op(t, ",", ";")):
        if len(part) < 2 or not (part[0].value == "[" and part[-1].value == "]"):
            return None
        rows.append(part[1:-1])
    return rows


def _strip_matrix(body):
    """``[1, 2; 3, 4]`` (brackets around the whole table, rows inside): without them."""
    b = [t for t in body if t.kind != "nl"]
    if len(b) < 3 or not (is_op(b[0], "[") and is_op(b[-1], "]")):
        return body
    depth = 0
    rows = False
    for k, t in enumerate(b):
        if t.kind == "op" and t.value in _OPEN:
            depth += 1
        elif t.kind == "op" and t.value in _CLOSE:
            depth -= 1
            if depth == 0 and k < len(b) - 1:
                return body
        elif depth == 1 and is_op(t, ";"):
            rows = True
    if not rows:
        return body
    first, last = body.index(b[0]), body.index(b[-1])
    return body[first + 1:last] + body[last + 1:]


def _drop_label(row, ctx: Context):
    """A Routh-style row label dropped: ``s^3:``, ``s3:``, ``s³:``, ``s:``; and ``s3 |`` or
    ``s^3`` then a tab when ``s`` is not a declared name. -> (row, label or None)."""
    row = [t for t in row if t.kind != "nl"]
    for k, t in enumerate(row):
        if is_op(t, ":"):
            label = ctx.text[row[0].start:row[k - 1].end].replace(" ", "") if k else ""
            if _LABEL_RE.match(label):
                return row[k + 1:], _label_key(label)
            return row, None
    if ctx.names is not None and "s" in ctx.names:
        return row, None
    for k, t in enumerate(row[:6]):
        if k and is_op(t, "|"):
            label = ctx.text[row[0].start:row[k - 1].end].replace(" ", "")
            if _BARE_LABEL_RE.match(label):
                return row[k + 1:], _label_key(label)
            break
        if t.kind == "op" and t.value in (",", ";"):
            break
    return row, None


def _label_key(label: str) -> str:
    return re.sub(r"[\^()]", "", label)


def _space_chunks(row) -> list[list[Token]]:
    """Entries separated by spaces; a lone operator, or one that ends or starts a chunk,
    joins its neighbours."""
    chunks: list[list[Token]] = []
    depth = 0
    for t in row:
        if t.kind == "nl":
            continue
        if (not chunks) or (t.spaced and depth == 0):
            chunks.append([t])
        else:
            chunks[-1].append(t)
        if t.kind == "op":
            if t.value in _OPEN:
                depth += 1
            elif t.value in _CLOSE:
                depth -= 1
    out: list[list[Token]] = []
    glue_next = False
    for ch in chunks:
        only_ops = all(t.kind == "op" and t.value in _BINOPS for t in ch)
        starts_binary = is_op(ch[0], "*", "/", "^")
        if out and (glue_next or only_ops or starts_binary):
            out[-1].extend(ch)
        else:
            out.append(list(ch))
        glue_next = ch[-1].kind == "op" and ch[-1].value in _BINOPS
    return out


def _entry(chunk: list[Token], ctx: Context):
    """One entry of the table: its tokens read as one expression."""
    end = chunk[-1]
    toks = [t for t in chunk if t.kind != "nl"] + [Token("end", None, end.end, end.end, False)]
    p = Grammar(toks, ctx)
    node = p.sum_()
    p.expect_end()
    return values(node, ctx, p.pm)[0]
