"""One expression, or one comparison of two: the simplest compositions of the stages."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping

import sympy

from grader.parse.build import values
from grader.parse.context import Context, read
from grader.parse.grammar import Grammar
from grader.parse.limits import Limits
from grader.parse.tokens import EXPRESSION
from grader.parse.vocabulary import RELOPS

__all__ = ["Relation", "parse_expr", "parse_relation"]


@dataclass(frozen=True)
class Relation:
    """A single comparison ``lhs op rhs``; ``op`` is one of ``<  <=  >  >=  =  !=``."""

    lhs: sympy.Expr
    op: str
    rhs: sympy.Expr


def parse_expr(text: str, *, names: Iterable[str] | None = None,
               aliases: Mapping[str, str] | None = None, lang: str = "en",
               limits: Limits | None = None, imaginary: bool = True,
               as_written: bool = False) -> sympy.Expr:
    """One expression -> an exact SymPy expression (``"7.5"`` -> ``Rational(15, 2)``).
    ``as_written``: built with SymPy's automatic evaluation off, so that the form stays the
    student's (``(s+1)/((s+1)(s+2))`` keeps its factor (s+1) twice), for a caller that looks
    at the form, not the value."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    p = Grammar(read(text, ctx, EXPRESSION), ctx)
    node = p.sum_()
    p.expect_end()
    if as_written:
        with sympy.evaluate(False):
            return values(node, ctx, p.pm)[0]
    return values(node, ctx, p.pm)[0]


def parse_relation(text: str, *, names: Iterable[str] | None = None,
                   aliases: Mapping[str, str] | None = None, lang: str = "en",
                   limits: Limits | None = None, imaginary: bool = True) -> Relation:
    """One comparison ``a < b``, ``a <= b``, ``a > b``, ``a >= b``, ``a = b`` or ``a != b``."""
    ctx = Context(names, aliases, lang, limits, imaginary)
    p = Grammar(read(text, ctx, EXPRESSION), ctx)
    lhs = p.sum_()
    tok = p.peek()
    if not (tok.kind == "op" and tok.value in RELOPS):
        if tok.kind == "end":
            raise p.err("expected_relation", tok)
        raise p.unexpected(tok)
    op = tok.value
    p.advance()
    rhs = p.sum_()
    tok = p.peek()
    if tok.kind == "op" and tok.value in RELOPS:
        raise p.err("one_relation", tok)
    p.expect_end()
    return Relation(values(lhs, ctx, p.pm)[0], op, values(rhs, ctx, p.pm)[0])
