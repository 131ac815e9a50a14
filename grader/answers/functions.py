"""Comparing two expressions: at deterministic sample points, then exactly.

Rational functions (expressions, transfer functions, polynomials) are decided exactly by
``cancel(together(a - b)) == 0`` once the values at the points did not already tell them
apart; other expressions by their values at the points, and by 40 digits at two exact points
to tell an identity from a decimal approximation.

    compare_functions(a, b, p) -> Compared(equal, exact, ratio)
    exact_zero(e), same_rational(a, b), vectors_close(a, b, p)
"""

from __future__ import annotations

import math

import sympy as sp
from sympy.polys.fields import sfield

from grader.answers.base import Outcome, Prepared, wrong
from grader.answers.numeric import NotFinite, close, value_at

__all__ = ["Compared", "compare_functions", "ratio_outcome", "same_rational", "exact_zero",
           "vectors_close", "POINTS", "TRIES"]

POINTS = 6  # sample points where both sides must agree
TRIES = 24  # points tried to find them (some may be poles)


class Compared:
    """How two expressions compare: ``equal`` (within the tolerance), ``exact`` (identical as
    functions), and ``ratio`` (a constant ratio a/b at every point, when there is one)."""

    def __init__(self, equal: bool, exact: bool, ratio: complex | None = None):
        self.equal, self.exact, self.ratio = equal, exact, ratio


def _plain_rational(e) -> bool:
    """Only symbols, rational numbers, + * and integer powers (no sqrt(2), no pi)."""
    for node in sp.preorder_traversal(e):
        if node.is_Symbol or node.is_Rational or node.is_Add or node.is_Mul:
            continue
        if node.is_Pow and node.exp.is_Integer:
            continue
        return False
    return True


def same_rational(a, b) -> bool:
    """``cancel(together(a - b)) == 0`` for two rational functions, decided in a field of
    rational functions (SymPy's ``sfield``: both reduced to lowest terms, then compared), which
    is several times faster; with algebraic numbers in the coefficients a "different" is
    confirmed by ``cancel(together(a - b))``."""
    if a == b:
        return True
    try:
        _field, (fa, fb) = sfield([a, b])
        if fa == fb:
            return True
        if _plain_rational(a) and _plain_rational(b):
            return False
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
            TypeError, NotImplementedError):
        pass
    return sp.cancel(sp.together(a - b)) == 0


def exact_zero(e) -> bool:
    """``e == 0`` decided for rational functions (cancel), else with 40 significant digits."""
    if e == 0:
        return True
    syms = sorted(e.free_symbols, key=str)
    if not syms:
        value = e.evalf(45)
        try:
            return abs(complex(value)) < 1e-38
        except (TypeError, ValueError):
            return False
    if e.is_rational_function(*syms):
        return sp.cancel(sp.together(e)) == 0
    return False


def _ratio_at(a, b, env):
    """a/b at a point where floating point overflows (exp(K^10)): with SymPy's arbitrary
    range floats. None where either is undefined or b is 0."""
    sub = {s: sp.Float(v.real, 20) + sp.I * sp.Float(v.imag, 20) for s, v in env.items()}
    try:
        va, vb = a.xreplace(sub).evalf(25), b.xreplace(sub).evalf(25)
        if vb == 0 or not (va.is_number and vb.is_number) or va.has(sp.zoo, sp.nan, sp.oo) \
                or vb.has(sp.zoo, sp.nan, sp.oo):
            return None
        r = complex((va / vb).evalf(25))
    except (TypeError, ValueError, OverflowError, ZeroDivisionError):
        return None
    return r if math.isfinite(r.real) and math.isfinite(r.imag) else None


def compare_functions(a, b, p: Prepared, complex_syms=frozenset()) -> Compared:
    if a == b:
        return Compared(True, True, 1)
    syms = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    rational = a.is_rational_function(*syms) and b.is_rational_function(*syms)
    values = []
    for i in range(TRIES):
        env = {s: p.point(s, i, "complex" if s.name in complex_syms else "real") for s in syms}
        try:
            values.append((value_at(a, env), value_at(b, env)))
        except NotFinite:
            ratio = _ratio_at(a, b, env)
            if ratio is None:
                continue
            values.append((ratio, 1 + 0j))
        if len(values) == POINTS or not syms:
            break
    if len(values) < min(3, POINTS) and syms or not values:
        # too few points where both are defined: decide exactly if possible, else "different"
        if rational:
            exact = same_rational(a, b)
            return Compared(exact, exact)
        return Compared(False, False)
    numeric_equal = all(close(va, vb, p.rtol, p.atol) for va, vb in values)
    if not numeric_equal:
        ratio = None
        ratios = [va / vb for va, vb in values if abs(vb) > 1e-300]
        if syms and len(ratios) == len(values) and ratios[0] != 0 and all(
                close(r, ratios[0], p.rtol, 0.0) for r in ratios):
            ratio = ratios[0]
        elif not syms and values[0][1] != 0:
            ratio = values[0][0] / values[0][1]
        return Compared(False, False, ratio)
    if rational:
        return Compared(True, same_rational(a, b), 1)
    return Compared(True, _same_to_40_digits(a, b, p, syms, complex_syms), 1)


def _same_to_40_digits(a, b, p: Prepared, syms, complex_syms) -> bool:
    """Not rational, equal within the tolerance: identical as functions if they agree to 40
    digits at two exact rational points (a decimal approximation does not)."""
    for i in range(2):
        sub = {}
        for s in syms:
            z = p.point(s, i, "complex" if s.name in complex_syms else "real")
            sub[s] = sp.Rational(round(z.real * 10 ** 6), 10 ** 6) + \
                sp.I * sp.Rational(round(z.imag * 10 ** 6), 10 ** 6)
        try:
            vb = b.xreplace(sub).evalf(45)
            d = (a - b).xreplace(sub).evalf(45)
            rel = abs(complex((d / vb if abs(vb) > 1 else d).evalf(20)))
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            return False
        if not rel < 1e-35:
            return False
    return True


def ratio_outcome(cmp: Compared, p: Prepared) -> Outcome:
    """A wrong answer off by a constant: ``wrong-sign`` for -1, else ``constant-factor``."""
    if cmp.ratio is not None:
        if close(cmp.ratio, -1, p.rtol, 0.0):
            return wrong("wrong-sign", "wrong-sign")
        return wrong("constant-factor", "constant-factor")
    return wrong()


def vectors_close(a, b, p: Prepared) -> bool:
    """Two coefficient vectors equal within the tolerance, relative to the largest of ``b``."""
    scale = max(abs(x) for x in b)
    return all(abs(x - y) <= p.atol + p.rtol * max(abs(y), 1e-3 * scale)
               for x, y in zip(a, b))
