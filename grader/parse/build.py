"""Stage 5, build: a bounded tree -> exact SymPy values, through an allow-list of node kinds.

:func:`values` is the only way from a tree to SymPy: it refuses a misplaced ``±``, runs the
bounds (:mod:`grader.parse.bounds`) and only then builds. Numbers are exact (``Integer``,
``Rational``); SymPy's own failures and undefined results (``0/0``, ``oo - oo``) are
ParseErrors.
"""

from __future__ import annotations

import sympy
from sympy import S

from grader.parse import bounds
from grader.parse.context import Context
from grader.parse.errors import ParseError, error
from grader.parse.tokens import Token

__all__ = ["values"]

_CONST_VALUE = {"pi": S.Pi, "E": S.Exp1, "I": S.ImaginaryUnit, "oo": S.Infinity}
_FUNC_VALUE = {
    "sqrt": sympy.sqrt, "exp": sympy.exp, "log": sympy.log, "sin": sympy.sin,
    "cos": sympy.cos, "tan": sympy.tan, "atan": sympy.atan, "abs": sympy.Abs,
}


def values(node, ctx: Context, pm: list[Token] = (), allow_pm: bool = False) -> list:
    """SymPy values of a parsed expression: two (``+`` then ``-``) when it holds a ``±``
    (``pm``: its ``±`` tokens; allowed only with ``allow_pm``, once), else one."""
    if pm:
        if not allow_pm:
            raise error("pm_not_here", ctx.pos(pm[0]))
        if len(pm) > 1:
            raise error("pm_twice", ctx.pos(pm[1]))
    bounds.check(node, ctx)
    out = []
    for sign in ((1, -1) if pm else (1,)):
        try:
            value = _build(node, sign, ctx)
        except ParseError:
            raise
        except RecursionError:
            raise error("too_deep", None, max=ctx.limits.max_depth) from None
        except Exception:  # SymPy's own evaluation failed (it has a few internal bugs)
            raise error("not_evaluable", None) from None
        if not value.is_Number or value is S.NaN or value is S.ComplexInfinity:
            if value.has(S.NaN, S.ComplexInfinity):
                raise error("undefined", None)
        out.append(value)
    return out


def _build(node, sign: int, ctx: Context):
    kind = node[0]
    if kind == "n":
        v = node[1]
        if v.denominator == 1:
            return sympy.Integer(v.numerator)
        return sympy.Rational(v.numerator, v.denominator)
    if kind == "s":
        return sympy.Symbol(node[1])
    if kind == "c":
        return _CONST_VALUE[node[1]]
    if kind == "+":
        return sympy.Add(*[_build(t, sign, ctx) for t in node[1]])
    if kind == "pm":
        x = _build(node[1], sign, ctx)
        return x if sign == 1 else -x
    if kind == "neg":
        return -_build(node[1], sign, ctx)
    if kind == "*":
        return sympy.Mul(*[_build(t, sign, ctx) for t in node[1]])
    if kind == "/":
        return sympy.Mul(_build(node[1], sign, ctx),
                         sympy.Pow(_build(node[2], sign, ctx), S.NegativeOne))
    if kind == "^":
        return sympy.Pow(_build(node[1], sign, ctx), _build(node[2], sign, ctx))
    if kind == "f":
        name = node[1]
        if name == "CRootOf":
            return _rootof(node, sign, ctx)
        return _FUNC_VALUE[name](_build(node[2][0], sign, ctx))
    raise AssertionError(kind)  # pragma: no cover


def _rootof(node, sign: int, ctx: Context):
    L = ctx.limits
    expr = _build(node[2][0], sign, ctx)
    k_node = node[2][1]
    k = -k_node[1][1].numerator if k_node[0] == "neg" else k_node[1].numerator
    pos = ctx.pos(node[3])
    syms = expr.free_symbols
    if len(syms) != 1:
        raise error("rootof_poly", pos)
    x = next(iter(syms))
    try:
        poly = sympy.Poly(expr, x)
    except sympy.PolynomialError:
        raise error("rootof_poly", pos) from None
    if not (poly.domain.is_ZZ or poly.domain.is_QQ):
        raise error("rootof_poly", pos)
    deg = poly.degree()
    if deg < 1:
        raise error("rootof_poly", pos)
    if deg > L.max_rootof_degree:
        raise error("rootof_degree", pos, max=L.max_rootof_degree)
    if not -deg <= k < deg:
        raise error("rootof_index", pos, lo=-deg, hi=deg - 1)
    return sympy.CRootOf(expr, k)
