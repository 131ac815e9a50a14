"""Floating-point values of exact SymPy expressions: a tree walk over the node kinds
``grader.parse`` builds, much faster than ``evalf``; for comparisons only, never for a key.

    value_at(expr, {symbol: complex}) -> complex      # NotFinite at a pole or an overflow
    close(a, b, rtol, atol) -> bool                   # |a - b| <= atol + rtol·|b|
"""

from __future__ import annotations

import cmath
import math

import sympy as sp

__all__ = ["NotFinite", "value_at", "close"]


class NotFinite(Exception):
    """A pole, an overflow or an undefined value."""


def value_at(e, env: dict) -> complex:
    """Complex value of a SymPy expression at ``env`` (Symbol -> complex), in floating point.

    Anything the walk does not know goes through ``evalf``. Raises NotFinite for a pole, an
    overflow or an undefined value."""
    try:
        value = _walk(e, env)
    except (OverflowError, ZeroDivisionError, ValueError):
        raise NotFinite from None
    if not (math.isfinite(value.real) and math.isfinite(value.imag)):
        raise NotFinite
    return value


def close(a: complex, b: complex, rtol: float, atol: float) -> bool:
    return abs(a - b) <= atol + rtol * abs(b)


_UNARY = {sp.exp: cmath.exp, sp.log: cmath.log, sp.sin: cmath.sin, sp.cos: cmath.cos,
          sp.tan: cmath.tan, sp.atan: cmath.atan, sp.Abs: lambda z: complex(abs(z)),
          sp.sinh: cmath.sinh, sp.cosh: cmath.cosh, sp.tanh: cmath.tanh,
          sp.asin: cmath.asin, sp.acos: cmath.acos,
          sp.re: lambda z: complex(z.real), sp.im: lambda z: complex(z.imag),
          sp.conjugate: lambda z: z.conjugate()}


def _walk(e, env) -> complex:
    if e.is_Symbol:
        return env[e]
    if e.is_Rational:
        return complex(int(e.p) / int(e.q))
    if e.is_Float:
        return complex(float(e))
    if e is sp.S.ImaginaryUnit:
        return 1j
    if e is sp.S.Pi:
        return complex(math.pi)
    if e is sp.S.Exp1:
        return complex(math.e)
    if e.is_Add:
        total = 0j
        for arg in e.args:
            total += _walk(arg, env)
        return total
    if e.is_Mul:
        prod = 1 + 0j
        for arg in e.args:
            prod *= _walk(arg, env)
        return prod
    if e.is_Pow:
        base, expo = e.args
        zb = _walk(base, env)
        if expo is sp.S.Half:
            return cmath.sqrt(zb)
        if expo.is_Integer:
            n = int(expo)
            if abs(n) > 100000:
                raise OverflowError
            if zb == 0 and n < 0:
                raise ZeroDivisionError
            return zb ** n
        zx = _walk(expo, env)
        if zb == 0:
            if zx.real > 0:
                return 0j
            raise ZeroDivisionError
        return cmath.exp(zx * cmath.log(zb))
    func = _UNARY.get(e.func)
    if func is not None and len(e.args) == 1:
        return complex(func(_walk(e.args[0], env)))
    if e.is_infinite or e is sp.S.NaN or e is sp.S.ComplexInfinity:
        raise NotFinite
    # anything else (CRootOf, a function SymPy kept unevaluated): evalf at the point
    sub = {s: sp.Float(v.real, 17) + sp.I * sp.Float(v.imag, 17) for s, v in env.items()}
    value = e.xreplace(sub).evalf(20) if sub else e.evalf(20)
    try:
        return complex(value)
    except (TypeError, ValueError):
        raise NotFinite from None
