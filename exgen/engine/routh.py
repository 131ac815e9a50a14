"""Exact Routh-Hurwitz analysis.

Two exact paths live here and check each other:

* the Routh table as a student writes it (`routh_table`): roots at the origin factored out
  first, case I (a zero first element in a non-zero row: replaced by epsilon, signs taken as
  limits epsilon -> 0+) and case II (a row of zeros: the auxiliary polynomial of the row above,
  its derivative in place of the zero row);
* a structural count (`root_counts`) that needs no special case: with p = s^k p0,
  D = gcd(p0(s), p0(-s)) holds every pair of roots symmetric about the origin (the axis roots
  among them), D(s) = d(s^2) and the axis roots are the negative real roots of d; q = p0 / D has
  no root on the axis, and its right-half-plane roots follow from the Cauchy index of
  I/R (q(jw) = R(w) + j I(w)) computed with a Sturm chain.

A third exact fact is used as a cross-check of the table: the axis roots of p, with multiplicity,
are the real roots of gcd(R, I) with multiplicity.

Counting from the table: the number of sign changes of the first column (limits epsilon -> 0+)
is the number of RHP roots; with a row of zeros, the axis roots are deg(aux) - 2 * (sign changes
from the first auxiliary row down) (nested zero rows: repeated roots, counted by the outermost
auxiliary polynomial). One more rule is needed after a case I: epsilon destroys the exact zero
row that the axis roots would have produced, and the row comes out as entries that all vanish
as epsilon -> 0 (e.g. eps^2/(eps^2 - 3 eps + 1) for (s^2 + 1)(s^3 + s + 1)). Such a row is
treated as a row of zeros: the auxiliary polynomial is the limit of the row above. Taking its
sign instead would count the axis pair on one side. Every numeric table is checked against both
exact counts; a disagreement raises EngineError (a bug, never seen over 22,000 random
polynomials built to hit both special cases).

Everything is SymPy / Fraction arithmetic over the rationals; no floats.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, ClassVar

import sympy
from sympy import QQ, Poly, Symbol

from exgen.model.errors import UserError
from exgen.model.memo import Memo

__all__ = [
    "RootCounts",
    "RouthRow",
    "OriginRoots",
    "CaseI",
    "CaseII",
    "EPSILON",
    "RouthTable",
    "EngineError",
    "root_counts",
    "is_hurwitz",
    "is_hurwitz_coeffs",
    "axis_roots_gcd",
    "routh_table",
    "as_poly",
]

_s_default = Symbol("s")


class EngineError(AssertionError):
    """Two exact computations disagree: a bug in the engine, never a user error."""


# --------------------------------------------------------------------------------------------
# Result types
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RootCounts:
    """Numbers of roots (with multiplicity) in the open right half plane, on the imaginary
    axis (s = 0 included) and in the open left half plane; `jw_simple` is True when every axis
    root is simple (vacuously True when there is none)."""

    rhp: int
    jw: int
    lhp: int
    jw_simple: bool

    @property
    def degree(self) -> int:
        return self.rhp + self.jw + self.lhp

    @property
    def stable(self) -> bool:
        """All roots in the open left half plane."""
        return self.rhp == 0 and self.jw == 0

    @property
    def marginal(self) -> bool:
        """No root in the right half plane, at least one on the axis, all axis roots simple."""
        return self.rhp == 0 and self.jw > 0 and self.jw_simple

    @property
    def verdict(self) -> str:
        """'stable', 'marginal' or 'unstable'."""
        if self.stable:
            return "stable"
        if self.marginal:
            return "marginal"
        return "unstable"


# --------------------------------------------------------------------------------------------
# Input normalisation
# --------------------------------------------------------------------------------------------


def _single_symbol(expr: sympy.Expr, what: str = "polynomial") -> Symbol | None:
    free = sorted(expr.free_symbols, key=lambda x: x.name)
    if len(free) > 1:
        names = ", ".join(x.name for x in free)
        raise UserError(f"the {what} has more than one free symbol ({names}); give the variable")
    return free[0] if free else None


def _check_poly(p: Poly) -> Poly:
    if p.is_zero:
        raise UserError("the polynomial is zero")
    if p.degree() < 1:
        raise UserError("the polynomial is a constant: it has no roots")
    return p


def _fast_poly(poly: Poly, s: Symbol, params: tuple, numeric: bool) -> Poly | None:
    """A Poly already in the right shape (univariate in s, domain QQ/ZZ or a polynomial ring /
    fraction field over QQ in exactly the parameters) is used as it is."""
    if poly.gens != (s,):
        return None
    dom = poly.domain
    if dom.is_ZZ or dom.is_QQ:
        return _check_poly(poly.set_domain(QQ))
    if numeric or not params:
        return None
    if (dom.is_PolynomialRing or dom.is_FractionField) and dom.domain.is_QQ | dom.domain.is_ZZ:
        if set(dom.symbols) <= set(params):
            return _check_poly(poly.set_domain(QQ.frac_field(*params)))
    return None


def as_poly(poly: Any, s: Symbol | None = None, *, params: tuple = (), numeric: bool = True) -> Poly:
    """Turn a SymPy Poly or expression into a Poly in `s`.

    With `numeric=True` the coefficients must be rational numbers; otherwise they may be
    polynomials / rational functions of the symbols in `params` (domain QQ(params) or QQ[params]).
    Raises UserError (one line) for a zero polynomial, a non-polynomial, inexact (float)
    coefficients, unexpected free symbols, or a constant.
    """
    if isinstance(poly, (list, tuple)):
        if not poly:
            raise UserError("the polynomial is zero")
        if all(sympy.sympify(c) == 0 for c in poly):
            raise UserError("the polynomial is zero")
        if sympy.sympify(poly[0]) == 0:
            raise UserError("the leading coefficient is zero: drop it or give the true degree")
        s = s or _s_default
        n = len(poly) - 1
        poly = sympy.Add(*[sympy.sympify(c) * s ** (n - i) for i, c in enumerate(poly)])
    if isinstance(poly, Poly):
        if s is None:
            if len(poly.gens) != 1:
                raise UserError("the polynomial must be in one variable")
            s = poly.gens[0]
        fast = _fast_poly(poly, s, params, numeric)
        if fast is not None:
            return fast
        expr = poly.as_expr()
    else:
        try:
            expr = sympy.sympify(poly)
        except (sympy.SympifyError, TypeError) as exc:  # pragma: no cover - defensive
            raise UserError(f"not a polynomial: {poly!r}") from exc
        if not isinstance(expr, sympy.Expr):
            raise UserError("not a polynomial expression")
        if s is None:
            s = _single_symbol(expr) or _s_default
    if expr.has(sympy.Float):
        raise UserError("inexact (floating-point) coefficient; write numbers exactly, e.g. 15/2")
    if expr.has(sympy.I):
        raise UserError("complex coefficient; the characteristic polynomial must be real")
    allowed = {s, *params}
    extra = sorted((x for x in expr.free_symbols if x not in allowed), key=lambda x: x.name)
    if extra:
        names = ", ".join(x.name for x in extra)
        if numeric:
            raise UserError(f"the coefficients must be numbers, found the parameter(s) {names}")
        raise UserError(f"unexpected free symbol(s) {names}")
    expr = sympy.cancel(sympy.together(expr))
    num, den = sympy.fraction(expr)
    if den.has(s):
        raise UserError(f"not a polynomial in {s}: there is {s} in a denominator")
    try:
        p = Poly(num, s) if not params else Poly(num, s, domain=QQ.frac_field(*params))
    except (sympy.PolynomialError, sympy.CoercionFailed) as exc:
        raise UserError(f"not a polynomial in {s}") from exc
    if numeric:
        if not (p.domain.is_QQ or p.domain.is_ZZ):
            raise UserError("the coefficients must be rational numbers")
        p = p.set_domain(QQ)
    if den != 1:
        p = p.quo_ground(p.domain.from_sympy(den))
    if p.is_zero:
        raise UserError("the polynomial is zero")
    if p.degree() < 1:
        raise UserError("the polynomial is a constant: it has no roots")
    return p


# --------------------------------------------------------------------------------------------
# Fast Hurwitz test (regular Routh, Fractions)
# --------------------------------------------------------------------------------------------


def _fractions(coeffs) -> list[Fraction]:
    out = []
    for c in coeffs:
        if isinstance(c, Fraction):
            out.append(c)
        elif isinstance(c, int):
            out.append(Fraction(c))
        else:
            c = sympy.Rational(c)
            out.append(Fraction(int(c.p), int(c.q)))
    return out


def is_hurwitz_coeffs(coeffs) -> bool:
    """True iff the polynomial with these coefficients (highest power first, rationals) has all
    its roots in the open left half plane. Regular Routh: any zero in the first column (or a
    zero / sign-changing coefficient) means not Hurwitz."""
    a = _fractions(coeffs)
    while a and a[0] == 0:  # a zero leading coefficient is a degree drop
        a.pop(0)
    n = len(a) - 1
    if n < 1:
        return False
    if a[0] < 0:
        a = [-x for x in a]
    if any(x <= 0 for x in a):  # necessary condition: every coefficient positive
        return False
    if n <= 2:
        return True
    top = a[0::2]
    bot = a[1::2]
    for _ in range(n - 1):
        # next row from (top, bot); first elements are positive here
        b0 = bot[0]
        t0 = top[0]
        m = len(top)
        new = []
        for i in range(1, m):
            bi = bot[i] if i < len(bot) else 0
            new.append((b0 * top[i] - t0 * bi) / b0)
        while new and new[-1] == 0 and len(new) > 1:
            new.pop()
        if not new or new[0] <= 0:
            return False
        top, bot = bot, new
    return True


def is_hurwitz(poly: Any, s: Symbol | None = None) -> bool:
    """True iff every root of the rational polynomial lies in the open left half plane."""
    p = as_poly(poly, s)
    return is_hurwitz_coeffs(p.all_coeffs())


# --------------------------------------------------------------------------------------------
# Structural exact counts (no special cases needed)
# --------------------------------------------------------------------------------------------


def _reflect(p: Poly) -> Poly:
    """p(-s)."""
    c = p.all_coeffs()
    n = len(c) - 1
    return Poly([ci if (n - i) % 2 == 0 else -ci for i, ci in enumerate(c)], *p.gens, domain=p.domain)


def _jw_parts(p: Poly, w: Symbol) -> tuple[Poly, Poly]:
    """R, I with p(j w) = R(w) + j I(w) (as polynomials in w over QQ)."""
    R: dict = {}
    I: dict = {}
    for (i,), c in p.terms():
        sign = 1 if i % 4 in (0, 1) else -1
        (R if i % 2 == 0 else I)[(i,)] = sign * c
    dom = p.domain
    Rp = Poly.from_dict(R, w, domain=dom) if R else Poly(0, w, domain=dom)
    Ip = Poly.from_dict(I, w, domain=dom) if I else Poly(0, w, domain=dom)
    return Rp, Ip


def _sign_changes(values) -> int:
    vals = [v for v in values if v != 0]
    return sum(1 for a, b in zip(vals, vals[1:]) if (a > 0) != (b > 0))


def _cauchy_index_inf(num: Poly, den: Poly) -> int:
    """Cauchy index of num/den over (-oo, oo), by a Sturm chain."""
    if den.is_zero:
        raise EngineError("Cauchy index with a zero denominator")
    num = num.rem(den)
    if num.is_zero:
        return 0
    chain = [den, num]
    while True:
        r = chain[-2].rem(chain[-1])
        if r.is_zero:
            break
        chain.append(-r)
    at_pinf = [f.LC() for f in chain]
    at_minf = [f.LC() * (-1) ** f.degree() for f in chain]
    return _sign_changes(at_minf) - _sign_changes(at_pinf)


def _rhp_no_axis(q: Poly) -> int:
    """Right-half-plane roots of q, which must have no root on the imaginary axis."""
    n = q.degree()
    if n <= 0:
        return 0
    w = Symbol("w")
    R, I = _jw_parts(q, w)
    if n % 2 == 1:
        x = _cauchy_index_inf(R, I)  # n_L - n_R
    else:
        x = -_cauchy_index_inf(I, R)
    if (n - x) % 2:
        raise EngineError("Cauchy index parity")
    return (n - x) // 2


def _count_real_roots(f: Poly, inf=None, sup=None) -> int:
    return int(f.count_roots(inf, sup))


_COUNTS = Memo(4096)


def _structural_counts(p: Poly) -> RootCounts:
    """Exact counts without the Routh table (see the module docstring); memoized on the exact
    coefficients (the stability verdict and the table's cross-check count the same polynomial)."""
    p = p.set_domain(QQ)
    return _COUNTS.get((p.gens, tuple(p.rep.to_list())), lambda: _structural_counts_uncached(p))


def _structural_counts_uncached(p: Poly) -> RootCounts:
    n = p.degree()
    coeffs = p.all_coeffs()
    k = 0
    while coeffs[-1 - k] == 0:
        k += 1
    s = p.gens[0]
    p0 = Poly(coeffs[: len(coeffs) - k], s, domain=QQ)
    D = p0.gcd(_reflect(p0))
    D = D.monic()
    # D is even: D(s) = d(s^2)
    dc = D.all_coeffs()
    if any(c != 0 for c in dc[1::2]):
        raise EngineError("gcd(p(s), p(-s)) is not even")
    w = Symbol("w")
    d = Poly(dc[0::2], w, domain=QQ)
    pairs = 0
    repeated = False
    if d.degree() > 0:
        for f, m in d.sqf_list()[1]:
            cnt = _count_real_roots(f, None, 0)
            pairs += m * cnt
            if cnt and m > 1:
                repeated = True
    q = p0.quo(D)
    rhp_q = _rhp_no_axis(q)
    rhp_d = (D.degree() - 2 * pairs) // 2
    jw = k + 2 * pairs
    rhp = rhp_q + rhp_d
    return RootCounts(rhp=rhp, jw=jw, lhp=n - rhp - jw, jw_simple=(k <= 1 and not repeated))


def axis_roots_gcd(p: Poly) -> tuple[int, bool]:
    """(number of axis roots with multiplicity, all simple) from gcd(R, I), p(jw) = R + jI."""
    w = Symbol("w")
    R, I = _jw_parts(p.set_domain(QQ), w)
    g = R.gcd(I)
    if g.degree() <= 0:
        return 0, True
    total = 0
    simple = True
    for f, m in g.sqf_list()[1]:
        cnt = _count_real_roots(f)
        total += m * cnt
        if cnt and m > 1:
            simple = False
    return total, simple


def root_counts(poly: Any, s: Symbol | None = None) -> RootCounts:
    """Exact numbers of roots of a rational polynomial in the RHP, on the axis and in the LHP.

    `poly` is a sympy Poly in s (rational coefficients) or an expression (with `s`, or with a
    single free symbol). Raises UserError for a zero or constant polynomial, a non-polynomial or
    non-rational coefficients.
    """
    p = as_poly(poly, s)
    return _structural_counts(p)


# --------------------------------------------------------------------------------------------
# The Routh table
# --------------------------------------------------------------------------------------------

EPSILON = Symbol("epsilon")


@dataclass(frozen=True)
class RouthRow:
    """One row of the table. `how` is "coefficients" (the two first rows), "computed",
    "epsilon" (a zero first element replaced by epsilon; `computed` holds the row before the
    replacement) or "auxiliary-derivative" (a row of zeros replaced by the derivative of the
    auxiliary polynomial of the row above; `computed` holds the zeros)."""

    power: int
    entries: tuple
    how: str
    computed: tuple

    @property
    def first(self):
        return self.entries[0]


class _Shown:
    """A special case as plain data (`exgen solve --json`): its kind, then the fields SHOWN."""

    SHOWN: ClassVar[tuple[str, ...]] = ()

    def to_dict(self) -> dict:
        return {"kind": self.kind, **{name: getattr(self, name) for name in self.SHOWN}}


@dataclass(frozen=True)
class OriginRoots(_Shown):
    """s^k factored out of the polynomial before building the table (k roots at s = 0)."""

    multiplicity: int
    kind: str = "origin"
    SHOWN: ClassVar[tuple[str, ...]] = ("multiplicity",)


@dataclass(frozen=True)
class CaseI(_Shown):
    """Special case I: the first element of the row of s^power was zero (the rest was not); it
    was replaced by epsilon and the signs are limits epsilon -> 0+."""

    power: int
    kind: str = "I"
    SHOWN: ClassVar[tuple[str, ...]] = ("power",)


@dataclass(frozen=True)
class CaseII(_Shown):
    """Special case II: the row of s^power was entirely zero. `aux` is the auxiliary polynomial
    of the row above (s^(power+1)), `derivative` its derivative (which replaced the zero row),
    `roots` the roots of `aux` with multiplicity (exact; None when the coefficients depend on a
    parameter). They are roots of the polynomial, symmetric about the origin.

    `in_limit` is True when the row was not identically zero but every entry vanished as
    epsilon -> 0 (after a case I above): a row of zeros in the limit. The auxiliary polynomial is
    then the limit epsilon -> 0 of the row above, and the rows below are built from it. (Taking
    the sign of such a row instead would miss the roots on the axis.)"""

    power: int
    aux: Any
    derivative: Any
    roots: tuple | None
    in_limit: bool = False
    kind: str = "II"
    SHOWN: ClassVar[tuple[str, ...]] = ("power", "aux", "derivative", "in_limit")

    def to_dict(self) -> dict:
        d = super().to_dict()
        if self.roots is not None:
            d["roots"] = [{"root": r, "multiplicity": m} for r, m in self.roots]
        return d


@dataclass(frozen=True)
class RouthTable:
    """The Routh table of `poly` as the notes build it.

    For numeric (rational) coefficients `signs` are the signs of the first column as
    epsilon -> 0+, `sign_changes` their number of changes and `counts` the root counts (checked
    against two independent exact computations). With parameters (`params` non-empty) the
    entries are rational functions of them and `signs`, `sign_changes`, `counts` are None.
    """

    poly: Poly
    s: Symbol
    params: tuple
    origin_multiplicity: int
    reduced: Poly
    rows: tuple
    epsilon: Symbol | None
    auxiliaries: tuple  # ((power of the aux row, aux, derivative), ...)
    first_column: tuple
    signs: tuple | None
    sign_changes: int | None
    special_cases: tuple
    counts: RootCounts | None

    @property
    def has_epsilon(self) -> bool:
        return self.epsilon is not None


def _row_len(power: int) -> int:
    return power // 2 + 1


def _limit_sign(x, dom) -> int:
    """Sign of a nonzero element of QQ or QQ(epsilon) as epsilon -> 0+."""
    if dom.is_QQ or dom.is_ZZ:
        return 1 if x > 0 else -1
    num, den = x.numer, x.denom

    def low(pe):
        mon, c = min(pe.terms(), key=lambda t: t[0])
        return c

    v = low(num) * low(den)
    return 1 if v > 0 else -1


def _aux_roots(aux: Expr_t, s: Symbol) -> tuple:
    """Exact roots of the auxiliary polynomial with multiplicity, in a canonical order."""
    P = Poly(aux, s, domain=QQ)
    out = []
    for f, m in P.factor_list()[1]:
        if f.degree() <= 2 or (f.degree() == 4 and all(c == 0 for c in f.all_coeffs()[1::2])):
            rs = sympy.roots(f, multiple=True)
            if len(rs) != f.degree():
                rs = f.all_roots()
        else:
            rs = f.all_roots()
        for r in rs:
            out.append((r, m))
    def key(t):
        z = complex(sympy.N(t[0], 30))
        return (round(z.real, 12), round(z.imag, 12))
    out.sort(key=key)
    return tuple(out)


Expr_t = sympy.Expr


def routh_table(poly: Any, s: Symbol | None = None, params: tuple | None = None) -> RouthTable:
    """Build the Routh table.

    `params` are symbols allowed in the coefficients (e.g. (K,)); by default any free symbol
    other than `s` is a parameter when `s` is given, none otherwise. Raises UserError for bad
    input (zero, constant, non-polynomial)."""
    if isinstance(poly, (list, tuple)):
        poly = as_poly(poly, s, params=tuple(params or ()), numeric=not params)
    if s is None and isinstance(poly, Poly):
        s = poly.gens[0]
    if s is None:
        expr = sympy.sympify(poly)
        s = _single_symbol(expr) or _s_default
    if params is None:
        expr = poly.as_expr() if isinstance(poly, Poly) else sympy.sympify(poly)
        params = tuple(sorted((x for x in expr.free_symbols if x != s), key=lambda x: x.name))
    params = tuple(params)
    if EPSILON in params:
        raise UserError("epsilon is reserved for the Routh table; use another parameter name")
    p = as_poly(poly, s, params=params, numeric=not params)
    if params:
        dom = QQ.frac_field(*params)
        p = p.set_domain(dom)
    else:
        dom = QQ
        p = p.set_domain(QQ)
    n = p.degree()
    coeffs = p.rep.to_list()  # domain elements, highest power first
    k = 0
    while coeffs[-1 - k] == dom.zero:
        k += 1
    red = coeffs[: len(coeffs) - k]
    m = len(red) - 1
    special: list = []
    if k:
        special.append(OriginRoots(k))
    rows_raw: list = []  # (power, entries (domain elems), how, computed)
    eps_dom = None
    auxes: list = []

    cur = dom
    if m >= 0:
        r0 = [red[i] for i in range(0, m + 1, 2)]
        r1 = [red[i] for i in range(1, m + 1, 2)]
        r0 += [cur.zero] * (_row_len(m) - len(r0))
        rows_raw.append([m, r0, "coefficients", list(r0)])
        if m >= 1:
            r1 += [cur.zero] * (_row_len(m - 1) - len(r1))
            rows_raw.append([m - 1, r1, "coefficients", list(r1)])

    def upgrade_to_eps():
        nonlocal cur, eps_dom
        if eps_dom is not None:
            return
        eps_dom = QQ.frac_field(*params, EPSILON)
        src = cur
        for row in rows_raw:
            row[1] = [eps_dom.convert_from(x, src) for x in row[1]]
            row[3] = [eps_dom.convert_from(x, src) for x in row[3]]
        cur = eps_dom

    events: list = []  # (row index, "I" | "II")

    work: dict = {}  # row index -> entries used for the next rows when they differ from the shown ones
    limit_rows: set = set()  # rows of zeros in the limit epsilon -> 0 (not identically zero)

    def order(x) -> int | None:
        """Order in epsilon of x (None for 0): lowest power in the numerator minus the denominator's."""
        if x == cur.zero:
            return None
        if eps_dom is None:
            return 0
        num_low = min(mon[-1] for mon, _ in x.numer.terms())
        den_low = min(mon[-1] for mon, _ in x.denom.terms())
        return num_low - den_low

    def limit(x):
        """x at epsilon = 0 (x of order >= 0), as an element of the current domain."""
        if eps_dom is None or x == cur.zero:
            return x
        e = cur.to_sympy(x)
        return cur.from_sympy(sympy.cancel(e).subs(EPSILON, 0) if order(x) == 0 else sympy.Integer(0))

    def fix_row(idx):
        """Apply case II, then case I, to rows_raw[idx] (just appended)."""
        power, ent, how, comp = rows_raw[idx]
        zero_row = all(x == cur.zero for x in ent)
        in_limit = False
        if not zero_row and eps_dom is not None and not params:
            # every entry vanishes as epsilon -> 0: a row of zeros in the limit
            if all(order(x) is None or order(x) > 0 for x in ent):
                zero_row = in_limit = True
        if zero_row:
            if idx == 0 or power < 0:
                raise EngineError("unexpected zero row")
            apow, above = rows_raw[idx - 1][0], work.get(idx - 1, rows_raw[idx - 1][1])
            if in_limit:
                if any(order(x) is not None and order(x) < 0 for x in above):
                    raise EngineError("row of zeros in the limit below an unbounded row")
                above = [limit(x) for x in above]
                work[idx - 1] = above
                limit_rows.add(idx)
            deriv = [above[i] * (apow - 2 * i) for i in range(_row_len(power))]
            if all(x == cur.zero for x in deriv):
                raise EngineError("zero row below a constant auxiliary polynomial")
            auxes.append([apow, list(above), list(deriv), idx - 1])
            rows_raw[idx] = [power, deriv, "auxiliary-derivative", list(ent)]
            events.append((idx, "II"))
            ent, how = deriv, "auxiliary-derivative"
        if ent[0] == cur.zero:
            upgrade_to_eps()
            power, ent, how, comp = rows_raw[idx]
            e = cur.from_sympy(EPSILON)
            rows_raw[idx] = [power, [e] + list(ent[1:]), "epsilon", list(comp)]
            events.append((idx, "I"))

    if m >= 1:
        fix_row(1)
    while rows_raw and rows_raw[-1][0] > 0:
        A = work.get(len(rows_raw) - 2, rows_raw[-2][1])
        B = rows_raw[-1][1]
        power = rows_raw[-1][0] - 1
        b0, a0 = B[0], A[0]
        new = []
        for i in range(_row_len(power)):
            ai = A[i + 1] if i + 1 < len(A) else cur.zero
            bi = B[i + 1] if i + 1 < len(B) else cur.zero
            new.append((b0 * ai - a0 * bi) / b0)
        rows_raw.append([power, new, "computed", list(new)])
        fix_row(len(rows_raw) - 1)

    def poly_expr(entries, power):
        return sympy.expand(sum(cur.to_sympy(c) * s ** (power - 2 * i) for i, c in enumerate(entries)))

    # aux = the row above the zero row; its derivative replaced the zero row (its first element
    # is deg(aux) times a nonzero element, so that row never needs epsilon)
    aux_info = []
    for apow, _above, _deriv, j in auxes:
        aux_info.append((apow, poly_expr(work.get(j, rows_raw[j][1]), apow), poly_expr(rows_raw[j + 1][1], apow - 1), j))
    sc: list = [OriginRoots(k)] if k else []
    ai = 0
    for idx, kind in events:
        if kind == "II":
            apow, aux_expr, der_expr, j = aux_info[ai]
            ai += 1
            rts = None
            if not params and not aux_expr.has(EPSILON):
                rts = _aux_roots(aux_expr, s)
            sc.append(CaseII(power=rows_raw[idx][0], aux=aux_expr, derivative=der_expr, roots=rts,
                             in_limit=idx in limit_rows))
        else:
            sc.append(CaseI(power=rows_raw[idx][0]))
    auxes = aux_info

    conv_cache: dict = {}

    def conv(x):
        try:
            return conv_cache[x]
        except KeyError:
            e = conv_cache[x] = cur.to_sympy(x)
            return e
        except TypeError:  # unhashable: convert directly
            return cur.to_sympy(x)

    rows = tuple(
        RouthRow(power=r[0], entries=tuple(conv(x) for x in r[1]), how=r[2],
                 computed=tuple(conv(x) for x in r[3]))
        for r in rows_raw
    )
    first = tuple(r.entries[0] for r in rows)
    signs = changes = counts = None
    if not params:
        signs = tuple(_limit_sign(r[1][0], cur) for r in rows_raw)
        changes = _sign_changes(signs)
        jw0 = 0
        if auxes:
            j = auxes[0][3]
            below = _sign_changes(signs[j:])
            jw0 = sympy.degree(auxes[0][1], s) - 2 * below
        jw = k + jw0
        rhp = changes
        g_jw, g_simple = axis_roots_gcd(p)
        if g_jw != jw:
            raise EngineError(f"Routh table gives {jw} axis roots, gcd(R, I) gives {g_jw} for {p.as_expr()}")
        counts = RootCounts(rhp=rhp, jw=jw, lhp=n - rhp - jw, jw_simple=g_simple)
        ref = _structural_counts(p)
        if ref != counts:
            raise EngineError(f"Routh table counts {counts} disagree with the structural count {ref} "
                              f"for {p.as_expr()}")
    return RouthTable(
        poly=p, s=s, params=params, origin_multiplicity=k,
        reduced=Poly([dom.to_sympy(c) for c in red], s, domain=dom) if m >= 0 else Poly(1, s),
        rows=rows, epsilon=EPSILON if eps_dom is not None else None,
        auxiliaries=tuple((a[0], a[1], a[2]) for a in auxes),
        first_column=first, signs=signs, sign_changes=changes, special_cases=tuple(sc), counts=counts,
    )
