"""Independent numeric expectations for the engine's stability decisions: roots by numpy (and
mpmath where a root is close to the axis), never the engine's own code.

`numeric_hurwitz(coeffs)`: every root of the polynomial (highest power first, leading zeros
dropped: a degree drop) strictly in the open left half plane; a nonzero constant has no roots.
`hurwitz_at(poly, s, values)`: the same for a SymPy polynomial at parameter values;
`hurwitz_family(poly, s, K)`: a fast k -> hurwitz_at(poly, s, {K: k}) for rational k.
`grid(lo, hi, n)`: rational sample points (exact, so that a boundary point is hit exactly).
"""

from __future__ import annotations

from fractions import Fraction

import mpmath as mp
import numpy as np
import sympy


def _mpf(x):
    if isinstance(x, sympy.Rational):
        return mp.mpf(int(x.p)) / int(x.q)
    return mp.mpf(float(x))


def numeric_hurwitz(coeffs, margin: float = 1e-9) -> bool:
    c = list(coeffs)
    while c and c[0] == 0:
        c.pop(0)
    if not c:
        raise ValueError("zero polynomial")
    if len(c) == 1:
        return True
    roots = np.roots([float(x) for x in c])
    worst = max(z.real / max(1.0, abs(z)) for z in roots)
    if abs(worst) < 1e-6:  # near the axis: 50-digit roots decide
        with mp.workdps(50):
            roots = mp.polyroots([_mpf(x) for x in c], maxsteps=400, extraprec=200)
            worst = max(mp.re(z) / max(1, abs(z)) for z in roots)
        return bool(worst < -mp.mpf(10) ** -30)
    return bool(worst < -margin)


def hurwitz_at(poly, s: sympy.Symbol, values: dict) -> bool:
    """numeric_hurwitz of poly(s) with the parameters replaced by `values` (exact numbers)."""
    p = sympy.Poly(sympy.expand(sympy.sympify(poly).xreplace(values)), s)
    return numeric_hurwitz([c if c.is_Rational else float(c) for c in p.all_coeffs()])


def hurwitz_family(poly, s: sympy.Symbol, K: sympy.Symbol):
    """k -> numeric_hurwitz(poly(s, k)) for rational k, the coefficients evaluated exactly
    (Fractions) from the polynomial in (s, K): fast enough for fine grids."""
    P = sympy.Poly(sympy.expand(sympy.sympify(poly)), s, K)
    n = P.degree(s)
    rows = [[Fraction(0)] * (P.degree(K) + 1) for _ in range(n + 1)]
    for (i, j), c in P.terms():
        rows[n - i][j] = Fraction(int(c.p), int(c.q))

    def at(k) -> bool:
        k = Fraction(int(sympy.Rational(k).p), int(sympy.Rational(k).q))
        return numeric_hurwitz([sympy.Rational(sum(c * k**j for j, c in enumerate(row)))
                                for row in rows])

    return at


def grid(lo, hi, n: int) -> list:
    """n + 1 equally spaced exact rationals from lo to hi."""
    lo, hi = sympy.Rational(lo), sympy.Rational(hi)
    return [lo + (hi - lo) * sympy.Rational(i, n) for i in range(n + 1)]
