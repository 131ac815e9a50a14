"""Exact stability range in one parameter.

For p(s, K) = a0(K) s^n + a1(K) s^(n-1) + ... + an(K) the set of real K with every root in the
open left half plane is found without solving inequalities:

* the roots move continuously with K, so the number of right-half-plane roots can only change
  where a root crosses the imaginary axis or escapes to infinity: at s = 0 (an(K) = 0), at a
  pair +-jw (then two roots sum to zero, and by Orlando's formula
  Delta_{n-1} = (-1)^(n(n-1)/2) a0^(n-1) prod_{i<j} (r_i + r_j) vanishes), or at infinity
  (a0(K) = 0);
* so between consecutive real roots of a0 * an * Delta_{n-1} (and of the denominators of the
  coefficients, and of their common factor) the polynomial is either Hurwitz for every K or for
  none: one exact test (regular Routh in Fractions) at one rational point per open interval
  decides;
* the critical points where the degree stays are never in the set: an(K*) = 0 puts a root at
  the origin, Delta_{n-1}(K*) = 0 means two roots sum to zero (they cannot both be in the open
  LHP);
* a K* at which the leading coefficient a0 vanishes is decided on its own: the polynomial there
  is p(s, K*) of a lower degree (a root went to infinity), and K* is in the set exactly when
  every root of that polynomial is in the open LHP (Routh in Q(K*), signs exact), e.g. K = 0 for
  K s^3 + s^2 + s + 1 (s^2 + s + 1): [0, 1). A nonzero constant has no roots: it counts as
  stable (vacuously), as a closed loop without poles does.

Policy for the remaining critical points, documented because it is a choice: a K at which a
coefficient's denominator vanishes, or at which every coefficient vanishes, is excluded from
the set (the problem is ill-posed there).

Endpoints are exact: rationals, radicals for factors of degree 2, CRootOf otherwise. Crossing
frequencies come from the common roots of R and I (p(jw) = R(w) + j I(w)) at K*, computed in
Q(K*) (exact for any algebraic K*): w = 0 for a root at the origin, w = sqrt(u) where u is a
positive root of gcd(R2, I2) (R = R2(w^2), I = w I2(w^2)).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy
from sympy import QQ, Poly, Symbol
from sympy.polys.densearith import dup_mul, dup_neg, dup_rem, dup_sub
from sympy.polys.euclidtools import dup_invert

from exgen.model.errors import UserError
from exgen.engine.routh import RouthTable, is_hurwitz_coeffs, routh_table
from grader.parse import RealSet, Span
from grader.text import format_set as _format_set

__all__ = [
    "RealSet",
    "Span",
    "CriticalPoint",
    "DegreeDrop",
    "StabilityResult",
    "stability_range",
    "set_from_condition",
    "format_set",
]


# --------------------------------------------------------------------------------------------
# Sets of reals
# --------------------------------------------------------------------------------------------


# The set type is the grader's: a RealSet (tuple of disjoint sorted Span(lo, hi, lo_closed,
# hi_closed) with exact endpoints), so a key can hold the engine's answer as it is.


def format_set(spans) -> str:
    """Interval notation with ' U ' between parts ("(0, 1) U (1, oo)"); "EmptySet" if empty."""
    return _format_set(RealSet(spans))


def to_realset(spans) -> RealSet:
    return RealSet(spans)


# --------------------------------------------------------------------------------------------
# Exact real roots of a family of polynomials in K, sorted, with rational separators
# --------------------------------------------------------------------------------------------


@dataclass
class _Root:
    factor: Poly  # irreducible over QQ, primitive, positive leading coefficient
    index: int  # among the real roots of factor, ascending
    lo: Fraction
    hi: Fraction  # isolating interval [lo, hi] (lo == hi for a rational root)
    roles: set = field(default_factory=set)

    def value(self):
        v = getattr(self, "_value", None)
        if v is None:
            v = self._value = self._compute_value()
        return v

    def _compute_value(self):
        f = self.factor
        d = f.degree()
        if d == 1:
            c1, c0 = f.all_coeffs()
            return sympy.Rational(-c0, c1)
        if d == 2:
            a, b, c = f.all_coeffs()  # integers, a > 0: the roots ascending are -, +
            disc = sympy.sqrt(sympy.Integer(b * b - 4 * a * c))
            sign = -1 if self.index == 0 else 1
            return sympy.Rational(-b, 2 * a) + sign * disc / (2 * a)
        return sympy.CRootOf(f, self.index)

    def mid(self) -> Fraction:
        return (self.lo + self.hi) / 2


def _frac(x) -> Fraction:
    x = sympy.Rational(x)
    return Fraction(int(x.p), int(x.q))


def _canon(f: Poly) -> Poly:
    f = f.set_domain(QQ)
    f = f.monic()
    _, f = f.clear_denoms()
    f = f.primitive()[1]
    if f.LC() < 0:
        f = -f
    return f


def _real_roots_sorted(factors: dict) -> list[_Root]:
    """factors: canonical irreducible Poly (in K) -> set of roles. Returns the real roots of all
    of them, ascending, with pairwise disjoint closed isolating intervals."""
    roots: list[_Root] = []
    for f, roles in factors.items():
        if f.degree() < 1:
            continue
        if f.degree() == 1:
            c1, c0 = f.all_coeffs()
            r = Fraction(int(-c0), int(c1)) if isinstance(c0, sympy.Integer) else _frac(sympy.Rational(-c0, c1))
            roots.append(_Root(f, 0, r, r, set(roles)))
            continue
        ivs = f.intervals()
        for i, ((a, b), _m) in enumerate(ivs):
            roots.append(_Root(f, i, _frac(a), _frac(b), set(roles)))
    # make the closed intervals pairwise disjoint (roots of distinct irreducibles are distinct)
    changed = True
    while changed:
        changed = False
        roots.sort(key=lambda r: (r.lo, r.hi))
        for x, y in zip(roots, roots[1:]):
            if y.lo <= x.hi:
                for z in (x, y):
                    if z.lo != z.hi:
                        _refine(z)
                changed = True
                break
    return roots


def _refine(r: _Root) -> None:
    """Shrink the isolating interval of an irrational root (at least halve it)."""
    lo = sympy.Rational(r.lo.numerator, r.lo.denominator)
    hi = sympy.Rational(r.hi.numerator, r.hi.denominator)
    a, b = r.factor.refine_root(lo, hi, eps=(hi - lo) / 4)
    r.lo, r.hi = _frac(a), _frac(b)


def _simple_between(a: Fraction, b: Fraction) -> Fraction:
    """A rational with a small denominator strictly between a < b."""
    if a >= b:
        raise ValueError("empty gap")
    import math

    lo_i = math.floor(a) + 1
    if lo_i < b:
        # an integer in (a, b): the one closest to 0
        hi_i = math.ceil(b) - 1
        if lo_i <= 0 <= hi_i:
            return Fraction(0)
        return Fraction(lo_i if lo_i > 0 else hi_i)
    q = 2
    while True:
        p = math.floor(a * q) + 1
        if Fraction(p, q) < b:
            return Fraction(p, q)
        q *= 2


def _gaps(roots: list[_Root]) -> list[tuple]:
    """[(left root or None, right root or None, rational sample strictly between)]."""
    if not roots:
        return [(None, None, Fraction(0))]
    out = [(None, roots[0], _left_sample(roots[0].lo))]
    for x, y in zip(roots, roots[1:]):
        out.append((x, y, _simple_between(x.hi, y.lo)))
    out.append((roots[-1], None, _right_sample(roots[-1].hi)))
    return out


def _left_sample(a: Fraction) -> Fraction:
    import math

    return Fraction(math.ceil(a) - 1) if math.ceil(a) - 1 < a else Fraction(math.floor(a) - 1)


def _right_sample(b: Fraction) -> Fraction:
    import math

    return Fraction(math.floor(b) + 1)


# --------------------------------------------------------------------------------------------
# Polynomials in s with coefficients in Q[K]
# --------------------------------------------------------------------------------------------


def _kpoly_eval(c: list[Fraction], x: Fraction) -> Fraction:
    v = Fraction(0)
    for ci in c:
        v = v * x + ci
    return v


def _prepare(poly: Any, s: Symbol, K: Symbol):
    """Return (coefficient polys in K over QQ (highest power of s first, primitive), excluded
    factor polys (denominators and common content))."""
    P0 = None
    if isinstance(poly, Poly) and (poly.domain.is_QQ or poly.domain.is_ZZ) and set(poly.gens) <= {s, K}:
        P0 = Poly(poly, s, K, domain=QQ)  # fast path: already a polynomial in (s, K)
        expr = None
    elif isinstance(poly, Poly):
        expr = poly.as_expr()
    else:
        try:
            expr = sympy.sympify(poly)
        except (sympy.SympifyError, TypeError) as exc:
            raise UserError(f"not a polynomial: {poly!r}") from exc
    if P0 is not None:
        return _prepare_poly(P0, sympy.Integer(1), s, K)
    if not isinstance(expr, sympy.Expr):
        raise UserError("not a polynomial expression")
    if expr.has(sympy.Float):
        raise UserError("inexact (floating-point) coefficient; write numbers exactly, e.g. 15/2")
    if expr.has(sympy.I):
        raise UserError("complex coefficient; the characteristic polynomial must be real")
    extra = sorted((x for x in expr.free_symbols if x not in (s, K)), key=lambda x: x.name)
    if extra:
        names = ", ".join(x.name for x in extra)
        raise UserError(f"more than one free parameter: {names} besides {K}")
    try:
        P0 = Poly(expr, s, K, domain=QQ)
    except (sympy.PolynomialError, sympy.CoercionFailed):
        P0 = None
    if P0 is not None:
        num, den = P0.as_expr(), sympy.Integer(1)
    else:
        num, den = sympy.fraction(sympy.together(expr))
    if den.has(s):
        num, den = sympy.fraction(sympy.cancel(sympy.together(expr)))
        if den.has(s):
            raise UserError(f"not a polynomial in {s}: there is {s} in a denominator")
    try:
        P = Poly(num, s, K, domain=QQ)
    except (sympy.PolynomialError, sympy.CoercionFailed) as exc:
        raise UserError(f"not a polynomial in {s} with coefficients polynomial in {K}") from exc
    return _prepare_poly(P, den, s, K)


def _prepare_poly(P: Poly, den, s: Symbol, K: Symbol):
    try:
        D = Poly(den, K, domain=QQ)
    except (sympy.PolynomialError, sympy.CoercionFailed) as exc:
        raise UserError(f"not a polynomial in {s} with coefficients polynomial in {K}") from exc
    if P.is_zero:
        raise UserError("the polynomial is zero")
    n = P.degree(s)
    if n < 1:
        raise UserError(f"the polynomial does not depend on {s}: it has no roots")
    terms: dict = {}
    for (i, j), c in P.terms():
        terms.setdefault(i, {})[(j,)] = c
    coeffs = [Poly.from_dict(terms[i], K, domain=QQ) if i in terms else Poly(0, K, domain=QQ)
              for i in range(n, -1, -1)]
    content = Poly(0, K, domain=QQ)
    for c in coeffs:
        content = content.gcd(c)
    excluded = []
    if D.degree() > 0:
        excluded.append(("undefined", D))
    if content.degree() > 0:
        excluded.append(("vanishes", content))
        coeffs = [c.quo(content) for c in coeffs]
    return coeffs, excluded


def _det_fraction(M: list[list[Fraction]]) -> Fraction:
    """Determinant by Gaussian elimination in exact Fractions."""
    M = [row[:] for row in M]
    m = len(M)
    det = Fraction(1)
    for c in range(m):
        piv = next((r for r in range(c, m) if M[r][c] != 0), None)
        if piv is None:
            return Fraction(0)
        if piv != c:
            M[c], M[piv] = M[piv], M[c]
            det = -det
        pc = M[c][c]
        det *= pc
        for r in range(c + 1, m):
            f = M[r][c]
            if f:
                f = f / pc
                Mr, Mc = M[r], M[c]
                for k in range(c + 1, m):
                    Mr[k] -= f * Mc[k]
    return det


def _hurwitz_det(coeffs: list[Poly], K: Symbol) -> Poly:
    """Delta_{n-1}(K): the leading principal minor of order n-1 of the Hurwitz matrix.

    Exact: its degree in K is at most (n-1) * max deg a_i, so it is interpolated from its values
    at that many + 1 integer points, each an exact Fraction determinant."""
    n = len(coeffs) - 1
    if n <= 1:
        return Poly(1, K, domain=QQ)
    m = n - 1
    dK = max(c.degree() for c in coeffs if not c.is_zero)
    D = m * max(dK, 0)
    cf = [[_frac(x) for x in c.all_coeffs()] for c in coeffs]
    xs = list(range(-(D // 2), D - D // 2 + 1))
    ys = []
    for x in xs:
        X = Fraction(x)
        a = [_kpoly_eval(c, X) for c in cf]

        def A(k):
            return a[k] if 0 <= k <= n else Fraction(0)

        ys.append(_det_fraction([[A(2 * j - i) for j in range(1, m + 1)] for i in range(1, m + 1)]))
    return _interpolate(xs, ys, K)


def _interpolate(xs: list[int], ys: list[Fraction], K: Symbol) -> Poly:
    """The polynomial of degree < len(xs) through the points (Newton divided differences)."""
    n = len(xs)
    c = list(ys)
    for j in range(1, n):
        for i in range(n - 1, j - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - j])
    # Horner on the Newton form, in dense coefficient lists (highest first)
    poly = [c[-1]]
    for i in range(n - 2, -1, -1):
        # poly = poly * (K - xs[i]) + c[i]
        new = poly + [Fraction(0)]
        for k in range(len(poly)):
            new[k + 1] -= xs[i] * poly[k]
        new[-1] += c[i]
        poly = new
    while len(poly) > 1 and poly[0] == 0:
        poly.pop(0)
    return Poly([sympy.Rational(v.numerator, v.denominator) for v in poly], K, domain=QQ)


# --------------------------------------------------------------------------------------------
# Arithmetic in Q(K*) = Q[K]/(f) for the crossing frequencies
# --------------------------------------------------------------------------------------------


class _NumberField:
    """Q[K]/(f) for an irreducible f; the Euclidean algorithm for polynomials over it works on
    dense coefficient lists (sympy's dup_* functions over QQ) for speed."""

    def __init__(self, f: Poly):
        self.f = f
        self._f = f.set_domain(QQ).rep.to_list()

    def red(self, a: Poly) -> Poly:
        return a.rem(self.f)

    def inv(self, a: Poly) -> Poly:
        return a.invert(self.f)

    def _red(self, a: list) -> list:
        return dup_rem(a, self._f, QQ)

    def poly_gcd(self, A: list[Poly], B: list[Poly]) -> list[Poly]:
        """Monic gcd of two polynomials (lists of coefficients in Q[K]/(f), highest first)."""
        f = self._f
        gen = self.f.gens[0]

        def strip(P):
            P = [self._red(c) for c in P]
            while P and not P[0]:
                P.pop(0)
            return P

        A, B = strip(A), strip(B)
        while B:
            inv_lb = dup_invert(B[0], f, QQ)
            R = list(A)
            while len(R) >= len(B):
                q = self._red(dup_mul(R[0], inv_lb, QQ))
                for i in range(len(B)):
                    R[i] = self._red(dup_sub(R[i], dup_mul(q, B[i], QQ), QQ))
                R.pop(0)
                while R and not R[0]:
                    R.pop(0)
            A, B = B, R
        if not A:
            return []
        inv_la = dup_invert(A[0], f, QQ)
        out = [self._red(dup_mul(c, inv_la, QQ)) for c in A]
        return [Poly(c, gen, domain=QQ) if c else Poly(0, gen, domain=QQ) for c in out]


def _even_odd_w2(cl: list[list]):
    """R2, I2 with p(jw) = R2(w^2) + j w I2(w^2), from the dense coefficient lists (in K, over
    QQ) of p (highest power of s first); results are lists of dense lists, highest first."""
    n = len(cl) - 1
    R2: dict[int, list] = {}
    I2: dict[int, list] = {}
    for idx, c in enumerate(cl):
        i = n - idx  # power of s
        if not c:
            continue
        if i % 2 == 0:
            R2[i // 2] = c if i % 4 == 0 else dup_neg(c, QQ)
        else:
            I2[(i - 1) // 2] = c if i % 4 == 1 else dup_neg(c, QQ)

    def to_list(d):
        if not d:
            return []
        top = max(d)
        return [d.get(k, []) for k in range(top, -1, -1)]

    return to_list(R2), to_list(I2)


def _crossing_u(cl: list[list], f: Poly) -> list[Poly]:
    """Monic gcd (in u = w^2) of R2 and I2 over Q[K]/(f); coefficients as Polys in K."""
    F = _NumberField(f)
    R2, I2 = _even_odd_w2(cl)
    if not R2 and not I2:
        return []
    return F.poly_gcd(R2 or I2, I2 if R2 else [])


def _eval_in_field(c: Poly, Kstar) -> sympy.Expr:
    """c(K*) as a SymPy expression (K* rational, a radical or a CRootOf)."""
    if isinstance(Kstar, sympy.Rational):
        return c.eval(Kstar)
    e = c.as_expr().subs(c.gens[0], Kstar)
    return sympy.radsimp(sympy.expand(e)) if not Kstar.has(sympy.CRootOf) else e


def _sgn(v) -> int:
    return 1 if bool(v > 0) else -1 if bool(v < 0) else 0


def _sign_at_root(c: Poly, r: _Root) -> int:
    """Exact sign of c(K*) where K* is the root r (c already reduced modulo r.factor)."""
    if c.is_zero:
        return 0
    if r.lo == r.hi:
        v = c.eval(sympy.Rational(r.lo.numerator, r.lo.denominator))
        return _sgn(v)
    if c.degree() <= 0:
        v = c.LC()
        return _sgn(v)
    # c(K*) != 0 (f irreducible and deg c < deg f): shrink the interval until c has no root in it
    lo = sympy.Rational(r.lo.numerator, r.lo.denominator)
    hi = sympy.Rational(r.hi.numerator, r.hi.denominator)
    f = r.factor
    while c.count_roots(lo, hi) > 0:
        lo, hi = f.refine_root(lo, hi, eps=(hi - lo) / 8)
    v = c.eval(lo)
    if v == 0:
        v = c.eval(hi)
    return _sgn(v)


def _positive_roots_q(Hq: Poly) -> list:
    """Positive real roots (exact) of a polynomial over QQ, ascending, without multiplicity."""
    out = []
    for g, _m in Hq.factor_list()[1]:
        d = g.degree()
        if d == 1:
            c1, c0 = g.all_coeffs()
            r = sympy.Rational(-c0, c1)
            if r > 0:
                out.append((r, r))
            continue
        ivs = g.intervals()
        for i, ((a, b), _mult) in enumerate(ivs):
            a, b = sympy.Rational(a), sympy.Rational(b)
            while a < 0 < b:
                a, b = g.refine_root(a, b, eps=(b - a) / 8)
            if a >= 0 and b > 0:
                if d == 2:
                    A, B, C = g.all_coeffs()
                    disc = sympy.sqrt(B ** 2 - 4 * A * C)
                    rs = sorted([(-B - disc) / (2 * A), (-B + disc) / (2 * A)], key=lambda e: sympy.N(e, 30))
                    val = sympy.radsimp(rs[i])
                else:
                    val = sympy.CRootOf(g.as_expr(), i)
                out.append((val, a))
    out.sort(key=lambda t: t[1])
    return [v for v, _ in out]


def _positive_sqrt_roots(H: list[Poly], r: _Root, Kstar) -> tuple[list, bool]:
    """w = sqrt(u) for the positive real roots u of the monic H (coefficients in Q(K*), as
    polynomials in K reduced modulo r.factor). Returns (list of w ascending, exact flag)."""
    deg = len(H) - 1
    f = r.factor
    if deg <= 0:
        return [], True
    if f.degree() == 1:
        u = Symbol("u")
        Hq = Poly([c.eval(Kstar) for c in H], u, domain=QQ)
        return [sympy.sqrt(v) for v in _positive_roots_q(Hq)], True
    F = _NumberField(f)
    if deg == 1:
        u0 = F.red(-H[1])
        if _sign_at_root(u0, r) > 0:
            w = sympy.sqrt(_eval_in_field(u0, Kstar))
            if f.degree() == 2:
                w = sympy.sqrtdenest(w)
            return [w], True
        return [], True
    if deg == 2:
        b, c = H[1], H[2]
        disc = F.red(b * b - 4 * c)
        sd = _sign_at_root(disc, r)
        if sd < 0:
            return [], True
        sb, sc = _sign_at_root(b, r), _sign_at_root(c, r)
        be = _eval_in_field(b, Kstar)
        de = _eval_in_field(disc, Kstar)
        out = []
        # u = (-b - sqrt(disc))/2 > 0  iff  b < 0 and c > 0 ;  u = (-b + sqrt(disc))/2 > 0  iff  b < 0 or c < 0
        if sb < 0 and sc > 0:
            out.append(sympy.sqrt((-be - sympy.sqrt(de)) / 2))
        if sb < 0 or sc < 0:
            out.append(sympy.sqrt((-be + sympy.sqrt(de)) / 2))
        if sd == 0:
            out = out[:1]
        return out, True
    # degree >= 3 in u over a field of degree >= 2: no closed form attempted
    return [], False


def _lowered(coeffs: list[Poly], r: _Root) -> list[Poly]:
    """The coefficients of p(s, K*) (K* the root r), reduced modulo r.factor, leading zeros
    dropped (a reduced coefficient is zero exactly when it vanishes at K*: r.factor is
    irreducible)."""
    F = _NumberField(r.factor)
    red = [F.red(c) for c in coeffs]
    while red and red[0].is_zero:
        red.pop(0)
    return red


def _hurwitz_at(red: list[Poly], r: _Root) -> bool:
    """Every root of the polynomial with coefficients `red` (elements of Q(K*) as reduced Polys
    in K, leading one nonzero) in the open left half plane: regular Routh in Q(K*), each sign
    exact (`_sign_at_root`). A zero coefficient or first-column entry, or a sign change, means
    no; a nonzero constant has no roots: yes."""
    n = len(red) - 1
    if n < 1:
        return True
    signs = [_sign_at_root(c, r) for c in red]
    if 0 in signs or len(set(signs)) > 1:  # necessary condition: all nonzero, one sign
        return False
    if n <= 2:
        return True
    F = _NumberField(r.factor)
    zero = Poly(0, r.factor.gens[0], domain=QQ)
    top, bot = red[0::2], red[1::2]
    for _ in range(n - 1):
        b0, t0 = bot[0], top[0]
        inv = F.inv(b0)
        new = [F.red((b0 * top[i] - t0 * (bot[i] if i < len(bot) else zero)) * inv)
               for i in range(1, len(top))]
        while len(new) > 1 and new[-1].is_zero:
            new.pop()
        # every row keeps the sign of the coefficients when all first entries have it
        if not new or _sign_at_root(new[0], r) != signs[0]:
            return False
        top, bot = bot, new
    return True


def _degree_drop(coeffs: list[Poly], r: _Root, s: Symbol) -> DegreeDrop:
    red = _lowered(coeffs, r)
    Kstar = r.value()
    m = len(red) - 1
    poly = sympy.Add(*[_eval_in_field(c, Kstar) * s ** (m - i) for i, c in enumerate(red)])
    return DegreeDrop(K=Kstar, poly=poly, degree=m, stable=_hurwitz_at(red, r))


# --------------------------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CriticalPoint:
    """A real K* where the root-count may change.

    `kinds` (sorted) among: "origin" (a root at s = 0), "axis-pair" (a pair +-j w on the axis,
    w > 0), "symmetric-pair" (two roots summing to zero off the axis: no crossing),
    "degree-drop" (leading coefficient zero), "undefined" (a denominator is zero),
    "vanishes" (every coefficient is zero). `omegas`: every w >= 0 with p(jw, K*) = 0, exact,
    ascending (0 for a root at the origin): the crossing frequencies when K* is a boundary (not
    computed at "undefined" / "vanishes" points). `boundary`: K* is a boundary point of the
    stable set (an endpoint of a span, an isolated point of it included). `in_set`: K* itself
    belongs to the set (only possible at a degree drop). `exact` is False only when the
    frequencies could not be written in closed form (w^2 a root of a polynomial of degree >= 3
    over Q(K*) with K* of degree >= 2; see `note`)."""

    K: Any
    omegas: tuple
    kinds: tuple
    boundary: bool
    exact: bool = True
    note: str = ""
    in_set: bool = False


@dataclass(frozen=True)
class DegreeDrop:
    """A K* at which the leading coefficient vanishes: `poly` = p(s, K*) (an expression in s,
    exact) has the lower degree `degree`; `stable`: every root of it is in the open left half
    plane (a nonzero constant, degree 0, has none: stable), so that K* is in the stable set."""

    K: Any
    poly: Any
    degree: int
    stable: bool


@dataclass(frozen=True)
class StabilityResult:
    poly: Any  # the characteristic polynomial (primitive in K), an Expr
    s: Symbol
    K: Symbol
    set: RealSet  # every root in the open LHP (open spans, and the degree-drop points that qualify)
    critical: tuple  # of CriticalPoint
    table: RouthTable | None  # Routh table in K
    lead: Any  # a0(K)
    constant: Any  # an(K)
    hurwitz_det: Any  # Delta_{n-1}(K)
    coefficients: tuple  # a0(K), ..., an(K)
    degree_drops: tuple = ()  # of DegreeDrop, ascending in K

    @property
    def generic_set(self) -> RealSet:
        """The set without the degree-drop points: the values of K for which p keeps its degree
        and every root is in the open LHP (the answer when K is taken as generic, e.g. a plant
        coefficient that cannot vanish)."""
        drops = [d.K for d in self.degree_drops if d.stable]
        if not drops:
            return self.set
        return RealSet(self.set).difference(RealSet([Span(k, k, True, True) for k in drops]))

    @property
    def first_column(self) -> tuple:
        return self.table.first_column if self.table is not None else ()

    @property
    def set_text(self) -> str:
        return format_set(self.set)

    def realset(self):
        return to_realset(self.set)

    def ignoring_isolated(self) -> RealSet:
        """The set with isolated excluded points filled in ((0, 1) U (1, oo) -> (0, oo)): the
        answer of someone who overlooks a double root of a first-column factor."""
        return _merge_touching(self.set)

    def positive_coefficients(self) -> RealSet:
        """{K : every coefficient a_i(K) > 0} (the necessary condition alone: a typical wrong
        answer for the range)."""
        return set_from_condition(list(self.coefficients), self.K, "all-positive")

    def same_sign_coefficients(self) -> RealSet:
        """{K : all coefficients nonzero with one sign} (the necessary condition)."""
        return set_from_condition(list(self.coefficients), self.K, "same-sign")

    def first_column_positive(self) -> RealSet | None:
        """{K : every entry of the first column of the table in K is > 0} (entries as rational
        functions of K, evaluated where defined): what solving the first-column inequalities
        gives. None when the table in K needed epsilon, an auxiliary polynomial or the removal of
        roots at the origin (then there is no plain first column to solve), or was not computed."""
        if self.table is None or self.table.special_cases:
            return None
        return set_from_condition(list(self.table.first_column), self.K, "all-positive")


def _merge_touching(spans) -> RealSet:
    out: list[Span] = []
    for sp in spans:
        if out and out[-1].hi == sp.lo and sp.lo not in (sympy.oo, -sympy.oo):
            out[-1] = Span(out[-1].lo, sp.hi, out[-1].lo_closed, sp.hi_closed)
        else:
            out.append(sp)
    return RealSet(out)


def _spans_from_gaps(gaps, good) -> RealSet:
    spans = []
    for (left, right, _x), ok in zip(gaps, good):
        if ok:
            lo = left.value() if left is not None else -sympy.oo
            hi = right.value() if right is not None else sympy.oo
            spans.append(Span(lo, hi, False, False))
    return RealSet(spans)


def set_from_condition(exprs: list, K: Symbol, mode: str) -> RealSet:
    """The open set of K where the rational functions `exprs` of K are all > 0 (mode
    "all-positive") or all nonzero with one sign ("same-sign"); points where one of them is zero
    or undefined are excluded. An entry may be a Poly in K over QQ (or ZZ): it is used as it is
    (the numerator of its expression is the same polynomial up to a nonzero constant factor,
    with denominator that constant: the same zeros and the same exact values)."""
    factors: dict = {}
    evals = []
    for e in exprs:
        if isinstance(e, Poly) and e.gens == (K,) and (e.domain.is_QQ or e.domain.is_ZZ):
            N = e.set_domain(QQ)
            Dn = Poly(1, K, domain=QQ)
        else:
            N = Dn = None
            e = sympy.sympify(e)
            if e.free_symbols <= {K} and not e.has(sympy.Float):
                # lowest terms in QQ(K) directly (as cancel(together(e)) does, up to a constant)
                try:
                    x = QQ.frac_field(K).from_sympy(e)
                except (sympy.PolynomialError, sympy.CoercionFailed, ValueError, TypeError):
                    x = None
                if x is not None:
                    N = Poly(x.numer.as_expr(), K, domain=QQ)
                    Dn = Poly(x.denom.as_expr(), K, domain=QQ)
            if N is None:
                num, den = sympy.fraction(sympy.cancel(sympy.together(e)))
                N = Poly(num, K, domain=QQ)
                Dn = Poly(den, K, domain=QQ)
        for P in (N, Dn):
            if P.is_zero:
                continue
            for g, _m in P.factor_list()[1]:
                if g.degree() > 0:
                    factors.setdefault(_canon(g), set()).add("zero")
        evals.append(([_frac(c) for c in N.all_coeffs()], [_frac(c) for c in Dn.all_coeffs()], N.is_zero))
    roots = _real_roots_sorted(factors)
    gaps = _gaps(roots)
    good = []
    for _l, _r, x in gaps:
        signs = []
        for nc, dc, zero in evals:
            if zero:
                signs.append(0)
                continue
            v = _kpoly_eval(nc, x) / _kpoly_eval(dc, x)
            signs.append((v > 0) - (v < 0))
        if mode == "all-positive":
            good.append(all(g > 0 for g in signs))
        else:
            good.append(all(g != 0 for g in signs) and len(set(signs)) == 1)
    return _spans_from_gaps(gaps, good)


# --------------------------------------------------------------------------------------------
# The main entry point
# --------------------------------------------------------------------------------------------


def stability_range(poly: Any, s: Symbol, K: Symbol, *, table: bool = True) -> StabilityResult:
    """Exact set of K for which every root of poly(s, K) is in the open left half plane.

    `poly` is a SymPy expression (or Poly) polynomial in `s` whose coefficients are polynomials
    or rational functions of `K`. Raises UserError for bad input. `table=False` skips the
    Routh table in K (display only)."""
    if not isinstance(s, Symbol) or not isinstance(K, Symbol) or s == K:
        raise UserError("give two distinct symbols: the variable and the parameter")
    coeffs, excluded = _prepare(poly, s, K)
    n = len(coeffs) - 1
    lead, const = coeffs[0], coeffs[-1]
    delta = _hurwitz_det(coeffs, K)

    factors: dict = {}

    def add(P: Poly, role: str):
        if P.is_zero or P.degree() < 1:
            return
        for g, _m in P.factor_list()[1]:
            if g.degree() > 0:
                factors.setdefault(_canon(g), set()).add(role)

    add(lead, "degree-drop")
    add(const, "origin")
    add(delta, "delta")
    for role, P in excluded:
        add(P, role)
    empty = const.is_zero or delta.is_zero
    roots = _real_roots_sorted(factors)
    gaps = _gaps(roots)
    coeff_fr = [[_frac(c) for c in a.all_coeffs()] for a in coeffs]
    good = []
    for _l, _r, x in gaps:
        if empty:
            good.append(False)
            continue
        good.append(is_hurwitz_coeffs([_kpoly_eval(c, x) for c in coeff_fr]))
    # a degree drop is decided at the point itself (see the module docstring)
    drops = {i: _degree_drop(coeffs, r, s) for i, r in enumerate(roots)
             if "degree-drop" in r.roles and not {"undefined", "vanishes"} & r.roles}
    points = [Span(d.K, d.K, True, True) for d in drops.values() if d.stable]
    spans = RealSet(tuple(_spans_from_gaps(gaps, good)) + tuple(points))

    # critical points
    cl = [c.rep.to_list() for c in coeffs]
    crit = []
    h_cache: dict = {}
    for i, r in enumerate(roots):
        left_ok = good[i]
        right_ok = good[i + 1]
        in_set = i in drops and drops[i].stable
        Kstar = r.value()
        kinds = set()
        omegas: list = []
        exact = True
        note = ""
        ill = {"undefined", "vanishes"} & r.roles
        if ill:
            kinds |= ill
        else:
            if "degree-drop" in r.roles:
                kinds.add("degree-drop")
            F = _NumberField(r.factor)
            if const.is_zero or F.red(const).is_zero:
                kinds.add("origin")
                omegas.append(sympy.Integer(0))
            key = tuple(r.factor.all_coeffs())
            if key not in h_cache:
                h_cache[key] = _crossing_u(cl, r.factor)
            H = h_cache[key]
            ws, exact = _positive_sqrt_roots(H, r, Kstar)
            if not exact:
                note = ("w^2 is a positive root of " + sympy.sstr(sum(
                    _eval_in_field(c, Kstar) * Symbol("u") ** (len(H) - 1 - k) for k, c in enumerate(H)))
                    + " (no closed form computed)")
            if ws:
                kinds.add("axis-pair")
                omegas.extend(ws)
            elif exact and "delta" in r.roles:
                double_origin = "origin" in kinds and (coeffs[-2].is_zero or F.red(coeffs[-2]).is_zero)
                if not double_origin:
                    kinds.add("symmetric-pair")
        interior = left_ok and right_ok and in_set
        crit.append(CriticalPoint(K=Kstar, omegas=tuple(omegas), kinds=tuple(sorted(kinds)),
                                  boundary=(left_ok or right_ok or in_set) and not interior,
                                  exact=exact, note=note, in_set=in_set))

    tab = None
    P_expr = Poly.from_dict({(n - i, j): c for i, a in enumerate(coeffs) for (j,), c in a.terms()},
                            s, K, domain=QQ).as_expr()
    if table:
        FK = QQ.frac_field(K)
        ring = FK.field.ring
        elems = [FK.field.field_new(ring.from_dict(dict(c.rep.to_dict()))) for c in coeffs]
        P_s = Poly.new(sympy.polys.polyclasses.DMP(elems, FK), s)
        tab = routh_table(P_s, s, params=(K,))
    return StabilityResult(
        poly=P_expr, s=s, K=K, set=spans, critical=tuple(crit), table=tab,
        lead=lead.as_expr(), constant=const.as_expr(), hurwitz_det=delta.as_expr(),
        coefficients=tuple(coeffs), degree_drops=tuple(drops[i] for i in sorted(drops)),
    )
