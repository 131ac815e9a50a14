"""Tables (such as a Routh array): rows and entries found on the tokens, then each entry read
as one expression."""

from __future__ import annotations

import re
from typing import Iterable, Mapping

import sympy

from grader.parse.build import values
from grader.parse.context import Context, read
from grader.parse.errors import error
from grader.parse.grammar import Grammar
from grader.parse.limits import Limits
from grader.parse.tokens import LINES, Token, is_op

__all__ = ["parse_table"]

_BINOPS = frozenset({"+", "-", "*", "/", "^", "±"})
_LABEL_RE = re.compile(r"[A-Za-z][0-9]*(\^\(?[0-9]+\)?)?\Z")


def parse_table(text: str, *, names: Iterable[str] | None = None,
                aliases: Mapping[str, str] | None = None, lang: str = "en",
                limits: Limits | None = None,
                imaginary: bool = True) -> list[list[sympy.Expr]]:
    """A table (such as a Routh array) -> list of rows, each a list of values.

    Rows are separated by line breaks, and also by ``;`` or ``|`` in English, by ``|`` in
    Portuguese. Entries are separated by ``,`` (and ``;`` in Portuguese); when a row has no such
    separator, by spaces: ``1 -3 2`` has three entries, while a lone operator joins its
    neighbours (``2ε + 1  3`` has two). A row label ending in ``:`` (``s^3: 1 2``) is dropped, and
    blank rows are skipped. The nested form ``[[1, 2], [3, 4]]`` is accepted too."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    toks = read(text, ctx, LINES)
    row_seps = ("|",) if ctx.lang == "pt" else (";", "|")
    entry_seps = (";", ",") if ctx.lang == "pt" else (",",)
    body = toks[:-1]
    rows_toks = _nested_rows(body)
    if rows_toks is None:
        rows_toks = _split_top(body, lambda t: t.kind == "nl" or is_op(t, *row_seps))
    table: list[list[sympy.Expr]] = []
    cells = 0
    for row in rows_toks:
        row = _drop_label(row, ctx)
        if not row:
            continue
        if any(_depth0(row, lambda t: is_op(t, *entry_seps))):
            entries = _split_top(row, lambda t: is_op(t, *entry_seps))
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
        table.append(row_values)
    if not table:
        raise error("empty_answer")
    return table


def _depth0(toks, pred):
    """For each token: whether it is outside every bracket and ``pred`` holds."""
    depth = 0
    for t in toks:
        if t.kind == "op":
            if t.value in ("(", "[", "{"):
                depth += 1
            elif t.value in (")", "]", "}"):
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


def _drop_label(row, ctx: Context):
    """Drop a Routh-style row label: ``s^3:``, ``s3:``, ``s³:``, ``s:``."""
    for k, t in enumerate(row):
        if is_op(t, ":"):
            label = ctx.text[row[0].start:row[k - 1].end].replace(" ", "") if k else ""
            if _LABEL_RE.match(label):
                return row[k + 1:]
            return row
    return row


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
            if t.value in ("(", "[", "{"):
                depth += 1
            elif t.value in (")", "]", "}"):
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
