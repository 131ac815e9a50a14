"""Floats of exact values, for the kinds' comparisons, oracle checks and figures (never a key).

Also the two exact helpers the numeric code reads transfer functions through (``rational``,
``tf_pair``: exgen.engine.lti.TF in lowest terms).
"""

from __future__ import annotations

import cmath
import math

import sympy
from sympy import Symbol, oo

S = Symbol("s")

_FUNCS = {sympy.exp: cmath.exp, sympy.log: cmath.log, sympy.sin: cmath.sin, sympy.cos: cmath.cos,
          sympy.tan: cmath.tan, sympy.atan: cmath.atan}


def fnum(e, env: dict | None = None) -> complex:
    """Complex float value of an exact SymPy expression (symbols from `env`): a tree walk, much
    faster than evalf; for comparisons and figures only, never for a key."""
    if e.is_Rational:
        return complex(int(e.p) / int(e.q))
    if e.is_Symbol:
        return complex(env[e])
    if e.is_Add:
        return sum((fnum(a, env) for a in e.args), 0j)
    if e.is_Mul:
        out = 1 + 0j
        for a in e.args:
            out *= fnum(a, env)
        return out
    if e.is_Pow:
        base, ex = e.args
        zb = fnum(base, env)
        if ex.is_Integer:
            return zb ** int(ex)
        if ex is sympy.S.Half:
            return cmath.sqrt(zb)
        return cmath.exp(fnum(ex, env) * cmath.log(zb))
    if e is sympy.S.Pi:
        return complex(math.pi)
    if e is sympy.S.ImaginaryUnit:
        return 1j
    if e is sympy.S.Exp1:
        return complex(math.e)
    f = _FUNCS.get(e.func)
    if f is not None and len(e.args) == 1:
        return complex(f(fnum(e.args[0], env)))
    sub = e.xreplace({k: sympy.Float(v.real) + sympy.I * sympy.Float(v.imag)
                      for k, v in env.items()}) if env else e
    return complex(sympy.N(sub, 20))


def cnum(value, env: dict | None = None) -> complex:
    """A finite exact number as a complex float (ValueError for infinities / undefined)."""
    v = sympy.sympify(value)
    if v.has(sympy.zoo, sympy.nan, oo, -oo):
        raise ValueError("not finite")
    try:
        z = fnum(v, env)
    except (ZeroDivisionError, OverflowError, ValueError):
        raise ValueError("not finite") from None
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        raise ValueError("not finite")
    return z


def ffloat(value) -> float:
    """The real part of a finite exact number, as a float."""
    return cnum(value).real


def close(a: complex, b: complex, rtol: float, atol: float = 1e-12) -> bool:
    return abs(a - b) <= atol + rtol * max(abs(a), abs(b))


def float_coeffs(poly_expr, var=S) -> list[float]:
    p = poly_expr if isinstance(poly_expr, sympy.Poly) else sympy.Poly(poly_expr, var)
    return [cnum(c).real for c in p.all_coeffs()]


def rational(num, den, var=S):
    """num/den (polynomials in `var`) in lowest terms, as an exgen.engine.lti.TF (cheaper than cancel)."""
    from exgen.engine.lti import TF

    return TF.reduce(sympy.Poly(num, var), sympy.Poly(den, var))


def tf_pair(expr, var=S):
    """(num, den) Polys of a rational function in lowest terms (exgen.engine.lti.TF), cheaply."""
    from exgen.engine.lti import TF, as_tf

    tf = expr if isinstance(expr, TF) else as_tf(expr, "T", proper=False)
    return tf.num, tf.den


def tf_value(expr, point: complex, var=S) -> complex:
    """Value of a numeric rational function at a complex point, with floats (numpy polyval)."""
    import numpy as np

    num, den = tf_pair(expr, var)
    return complex(np.polyval(float_coeffs(num, var), point) / np.polyval(float_coeffs(den, var), point))


def match_roots(exact, numeric, tol: float = 1e-6) -> bool:
    """Multisets of roots equal within a relative tolerance."""
    rest = [complex(z) for z in numeric]
    ex = [cnum(z) for z in exact]
    if len(rest) != len(ex):
        return False
    for z in ex:
        best = min(range(len(rest)), key=lambda i: abs(rest[i] - z), default=None)
        if best is None or abs(rest[best] - z) > tol * max(1.0, abs(z)):
            return False
        del rest[best]
    return True


def expm(M, degree: int):
    """Matrix exponential of a small matrix: scaling and squaring with a Taylor polynomial of
    `degree` (numpy; scipy's expm costs milliseconds of overhead on 3x3 matrices)."""
    import numpy as np

    norm = float(np.abs(M).sum(axis=1).max()) if M.size else 0.0
    k = max(0, int(math.ceil(math.log2(norm / 0.25)))) if norm > 0.25 else 0
    A = M / (2.0 ** k)
    term = np.eye(len(M))
    out = term.copy()
    for i in range(1, degree + 1):
        term = term @ A / i
        out = out + term
    for _ in range(k):
        out = out @ out
    return out
