"""Sequences of items: a list of values (``a ± b`` gives two) and assignments
``name = value``, separated by ``,``, ``;`` or line breaks."""

from __future__ import annotations

from typing import Iterable, Mapping

import sympy

from grader.parse.build import values
from grader.parse.context import Context, read
from grader.parse.errors import show
from grader.parse.grammar import Grammar
from grader.parse.limits import Limits
from grader.parse.tokens import LINES, LIST, Token
from grader.parse.vocabulary import BANNED, FUNCTION_WORDS, RESERVED_NAMES, is_valid_name

__all__ = ["parse_list", "parse_assignments"]


def parse_list(text: str, *, names: Iterable[str] | None = None,
               aliases: Mapping[str, str] | None = None, lang: str = "en",
               limits: Limits | None = None, imaginary: bool = True) -> list[sympy.Expr]:
    """Items separated by ``,`` or ``;`` (under ``pt`` a comma between digits is decimal) or
    line breaks, optionally in brackets; ``a ± b`` gives the two items ``a + b`` and ``a - b``.
    A sign with a space before it and none after (``-1 -2``) is refused as ambiguous."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    p = Grammar(read(text, ctx, LIST), ctx, mode="list")
    out: list[sympy.Expr] = []
    _skip_newlines(p)
    while p.peek().kind != "end":
        tok = p.peek()
        if p.is_op(tok, ",", ";"):
            raise p.err("missing_item", tok, tok=tok.value)
        p.new_item()
        out.extend(values(p.sum_(), ctx, p.pm, allow_pm=True))
        if len(out) > ctx.limits.max_items:
            raise p.err("too_many_items", tok, max=ctx.limits.max_items)
        _next_item(p, assignments=False)
    return out


def parse_assignments(text: str, *, names: Iterable[str] | None = None,
                      aliases: Mapping[str, str] | None = None, lang: str = "en",
                      limits: Limits | None = None,
                      imaginary: bool = True) -> dict[str, sympy.Expr]:
    """``K_P = 9, K_D = 2`` (also ``;``, line breaks, ``e``/``and``) -> ``{"K_P": 9, "K_D": 2}``
    with canonical names (aliases applied), in the order written; a name given twice is an
    error."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    p = Grammar(read(text, ctx, LINES), ctx, mode="assign")
    out: dict[str, sympy.Expr] = {}
    _skip_newlines(p)
    while p.peek().kind != "end":
        tok = p.advance()
        if tok.kind != "name" or not p.is_op(p.peek(), "="):
            raise p.err("expected_assignment", tok)
        name = _assigned_name(p, tok)
        p.advance()  # '='
        p.new_item()
        if name in out:
            raise p.err("duplicate_assignment", tok, name=name)
        out[name] = values(p.sum_(), ctx, p.pm)[0]
        if len(out) > ctx.limits.max_items:
            raise p.err("too_many_items", tok, max=ctx.limits.max_items)
        _next_item(p, assignments=True)
    return out


def _skip_newlines(p: Grammar):
    while p.peek().kind == "nl":
        p.advance()


def _next_item(p: Grammar, assignments: bool):
    """Past the separator after an item (``e``/``and`` too between assignments)."""
    sep = p.peek()
    if p.is_op(sep, ",", ";") or sep.kind == "nl" or (assignments and p.assign_separator(0)):
        if not (sep.kind == "name" and p.is_op(p.peek(1), "=")):
            p.advance()
        _skip_newlines(p)
    elif sep.kind != "end":
        raise p.unexpected(sep)


def _assigned_name(p: Grammar, tok: Token) -> str:
    ctx = p.ctx
    name = tok.value
    if name in ctx.aliases:
        return ctx.aliases[name]
    if ctx.names is not None:
        if name in ctx.names:
            return name
        cand = ctx.greek_subscript(tok)
        if cand in ctx.names:
            return cand
        raise ctx.unknown_name(tok)
    if name in BANNED:
        raise p.err("forbidden_name", tok, name=show(name))
    if name in RESERVED_NAMES or name in FUNCTION_WORDS or not is_valid_name(name):
        raise p.err("not_assignable", tok, name=show(name))
    return name
