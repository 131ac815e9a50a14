"""Exact loop algebra on rational functions of s.

Everything here is SymPy with exact coefficients: rationals, algebraic numbers, and possibly
symbolic parameters (plain symbols such as ``K``, ``zeta``, ``omega_n``). No floats.

Conventions and policies (the answer key relies on them):

* **A block is its transfer function.** Each block the user gives (G, H, F, P, K) is reduced to
  lowest terms on its own: a transfer function has no hidden modes. Cancellations *between*
  blocks are not made when judging stability: the closed-loop characteristic polynomial is
  ``Delta = den(G) den(H) + num(G) num(H)`` (G = num/den and H = num/den each in lowest terms),
  so that an unstable pole of one block cancelled by a zero of another is still seen (internal
  stability). The transfer functions shown (Y/R, Z/R, E/R, ...) are the input-output rational
  functions in lowest terms.
* **Type of H·G**: number of poles at s = 0 of the reduced loop H·G. A negative count (zeros at
  the origin) is reported as type 0 with Kp = 0 (and Kv = Ka = 0).
* **Kp, Kv, Ka**: lim H G, lim s H G, lim s^2 H G at s -> 0; each 0, finite or ``oo``.
* **Final values** are taken only when the closed loop is (internally) stable: every root of
  Delta in the open left half plane. A marginally stable loop (simple roots on the axis) gives
  no limit ("undefined"); an unstable one gives an unbounded signal. When the loop is stable and
  s X(s) still has a pole at s = 0 (e.g. type 0 and a ramp) the signal grows without bound and
  the value is ``oo`` or ``-oo`` (the sign of its dominant term t^k).
* **Prefilter F** lies outside the loop: for Y and E^ = R^ - Y its poles must be in the open left
  half plane or at s = 0, otherwise y(t) has no limit.
* **Symbolic parameters** are treated as generic: a coefficient that is not identically zero is
  taken as non-zero (so K_I/s keeps the type, and the degree of Delta never drops). When no
  parameter value makes the loop stable (decided exactly for one parameter, by sound
  sufficient tests for several: a missing term, two coefficients of opposite signs for every
  value, a Routh table that is special for every value) the verdict is 'never-stable' and no
  value is given. Otherwise stability cannot be decided: ``stable`` is None, the values are
  given *assuming* the parameters make the loop stable, and the Routh conditions on the
  parameters are returned instead; an infinite value whose sign depends on the parameters is
  None ('sign-depends') with the condition for each sign.
* **Hidden modes**: a numeric loop whose only unstable (or axis) modes cancel between G and H
  is internally unstable (marginal): no value, and the reasons say which factor cancels and what
  the (stable) transfer function from the input alone would give.
* **Inputs** are unit step R = 1/s, unit ramp R = 1/s^2 and unit parabola r = t^2/2, R = 1/s^3.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Callable, Iterable

import sympy
import yaml
from sympy import Poly, Symbol, oo
from sympy.core.exprtools import _keep_coeff

from exgen.model.errors import UserError
from exgen.model.memo import Memo

__all__ = [
    "S",
    "TF",
    "Reason",
    "Stability",
    "Loop",
    "EssResult",
    "INPUTS",
    "sympified",
    "as_tf",
    "forward_path",
    "loop_gain",
    "characteristic_polynomial",
    "closed_loop",
    "system_type",
    "error_constants",
    "final_value",
    "growth_coefficient",
    "never_stable_why",
    "stability",
    "tidy_conditions",
    "ess",
]

S = Symbol("s")

#: unit inputs: name -> power k of R(s) = 1/s^k
INPUTS = {"step": 1, "ramp": 2, "parabola": 3}


# --------------------------------------------------------------------------------------------
# Rational functions
# --------------------------------------------------------------------------------------------


def _poly(expr: sympy.Expr, s: Symbol = S) -> Poly:
    p = Poly(expr, s)
    if p.domain.is_EX and not (expr.free_symbols - {s}):
        # algebraic numbers: an algebraic field, so that gcds (cancellation) are exact
        return Poly(expr, s, extension=True)
    return p


def _is_numeric(p: Poly) -> bool:
    return p.domain.is_QQ or p.domain.is_ZZ or p.domain.is_AlgebraicField or (
        p.domain.is_EX and not (p.as_expr().free_symbols - set(p.gens))
    )


@dataclass(frozen=True)
class TF:
    """A rational function num/den of s (Polys in s), kept in lowest terms by `reduce`."""

    num: Poly
    den: Poly

    # -- construction ----------------------------------------------------------------------
    @staticmethod
    def reduce(num: Poly, den: Poly) -> "TF":
        """num/den in lowest terms; a numeric denominator gets a positive leading coefficient."""
        if den.is_zero:
            raise UserError("zero denominator")
        num, den = _unify(num, den)
        if num.is_zero:
            return TF(num, Poly(1, den.gens[0], domain=den.domain))
        p, q = num.cancel(den, include=True)
        lc = q.LC()
        if lc.is_number and lc.is_negative:
            p, q = -p, -q
        return TF(p, q)

    @staticmethod
    def const(c: Any, s: Symbol = S) -> "TF":
        c = sympy.sympify(c)
        return TF(_poly(c, s), Poly(1, s))

    # -- arithmetic -------------------------------------------------------------------------
    def __mul__(self, other: "TF") -> "TF":
        return TF.reduce(self.num * other.num, self.den * other.den)

    def __truediv__(self, other: "TF") -> "TF":
        if other.num.is_zero:
            raise UserError("division by a zero transfer function")
        return TF.reduce(self.num * other.den, self.den * other.num)

    def __add__(self, other: "TF") -> "TF":
        return TF.reduce(self.num * other.den + other.num * self.den, self.den * other.den)

    def __sub__(self, other: "TF") -> "TF":
        return TF.reduce(self.num * other.den - other.num * self.den, self.den * other.den)

    def __neg__(self) -> "TF":
        return TF(-self.num, self.den)

    def shift(self, k: int) -> "TF":
        """self * s^k (k may be negative)."""
        s = self.den.gens[0]
        if k >= 0:
            return TF.reduce(self.num * Poly(s**k, s), self.den)
        return TF.reduce(self.num, self.den * Poly(s ** (-k), s))

    # -- inspection -------------------------------------------------------------------------
    @property
    def s(self) -> Symbol:
        return self.den.gens[0]

    @property
    def is_zero(self) -> bool:
        return self.num.is_zero

    @property
    def is_numeric(self) -> bool:
        return _is_numeric(self.num) and _is_numeric(self.den)

    @property
    def expr(self) -> sympy.Expr:
        """num/den as one SymPy expression (lowest terms, expanded polynomials)."""
        return self.num.as_expr() / self.den.as_expr()

    def display(self) -> sympy.Expr:
        """num/den with both polynomials factored (over the rationals / the given field)."""
        if self.num.is_zero:
            return sympy.Integer(0)
        return display_poly(self.num) / display_poly(self.den)

    def order_at_zero(self) -> int:
        """Multiplicity of the pole at s = 0 (negative: order of a zero at s = 0)."""
        return _ord0(self.den) - _ord0(self.num)

    def leading_at_zero(self) -> sympy.Expr:
        """c in num/den ~ c / s^m near s = 0 (m = order_at_zero())."""
        return _tc(self.num) / _tc(self.den)

    def at_zero(self) -> sympy.Expr:
        """lim_{s->0} num/den: 0, the finite value, or oo for a pole at the origin."""
        m = self.order_at_zero()
        if m < 0:
            return sympy.Integer(0)
        if m == 0:
            return _simplify(self.leading_at_zero())
        return oo


def display_poly(p: Poly) -> sympy.Expr:
    """A polynomial in s for display: factored over the rationals (or the coefficient field)
    when the coefficients are numbers; with parameters, s^k times the rest collected in powers
    of s with factored coefficients, unless it factors into several factors in s."""
    s = p.gens[0]
    e = p.as_expr()
    if p.is_zero:
        return sympy.Integer(0)
    if not (e.free_symbols - {s}):
        if p.domain.is_ZZ or p.domain.is_QQ:
            return _factor_rational(p)
        return sympy.factor(e)
    f = sympy.factor(e)
    in_s = [a for a in sympy.Mul.make_args(f) if a.has(s) and not (a == s or (a.is_Pow and a.base == s))]
    if len(in_s) >= 2:
        return f
    k = _ord0(p)
    content = sympy.Integer(1)
    try:
        c, q = p.primitive()  # content: gcd of the coefficients (may involve the parameters)
        content, p = sympy.sympify(c), q
    except (sympy.PolynomialError, NotImplementedError):  # pragma: no cover - exotic domains
        pass
    if sympy.sympify(p.LC()).could_extract_minus_sign():
        content, p = -content, -p
    terms = [sympy.factor(c) * s ** (i - k) for (i,), c in p.terms()]
    return content * s**k * sympy.Add(*terms)


def _factor_rational(p: Poly) -> sympy.Expr:
    """``sympy.factor(p.as_expr())`` for rational coefficients, built as factor() builds it
    (content times the product of the irreducible factors, `_keep_coeff`) from
    `Poly.factor_list`, without factor()'s `together` pass over the expression (the
    factorization into primitive irreducibles is unique, so the expression is the same)."""
    c, fs = p.factor_list()
    return _keep_coeff(sympy.sympify(c), sympy.Mul(*[f.as_expr() ** k for f, k in fs]))


def _unify(a: Poly, b: Poly) -> tuple[Poly, Poly]:
    if a.domain == b.domain:
        return a, b
    dom = a.domain.unify(b.domain)
    return a.set_domain(dom), b.set_domain(dom)


def _ord0(p: Poly) -> int:
    if p.is_zero:
        raise UserError("zero polynomial")
    return p.monoms()[-1][0]


def _tc(p: Poly) -> sympy.Expr:
    """Coefficient of the lowest-degree term."""
    if p.is_zero:
        raise UserError("zero polynomial")
    return p.terms()[-1][1]


def _numeric_expr(e: sympy.Expr) -> bool:
    return not e.free_symbols


# --------------------------------------------------------------------------------------------
# Validation
# --------------------------------------------------------------------------------------------


def sympified(x: Any, unreadable: str, not_expression: str) -> sympy.Expr:
    """`x` as a SymPy expression; UserError(unreadable, with {x!r} filled in) when SymPy cannot
    read it, UserError(not_expression) when it is something else (a relation, a tuple)."""
    try:
        e = sympy.sympify(x)
    except (sympy.SympifyError, TypeError, SyntaxError):
        raise UserError(unreadable.format(x=x)) from None
    if not isinstance(e, sympy.Expr):
        raise UserError(not_expression)
    return e


def as_tf(
    expr: Any,
    name: str = "G",
    *,
    proper: bool = True,
    numeric: bool = False,
    nonzero: bool = True,
    params: Iterable[Symbol] | None = None,
    s: Symbol = S,
) -> TF:
    """Validate `expr` as a transfer function of `s` and return it in lowest terms.

    Raises UserError (one line) for: a value that is not an expression, floating-point
    numbers, a zero or infinite denominator, a non-rational function of s, a free symbol other
    than s when `numeric` (or one not in `params` when `params` is given), a zero transfer
    function when `nonzero`, an improper one when `proper`.
    """
    label = f"{name}(s)"
    e = sympified(expr, label + " is not a mathematical expression: {x!r}", f"{label} is not an expression")
    # a symbol spelled "s" with other assumptions is the same variable to a user
    alias = {x: s for x in e.free_symbols if x.name == s.name and x != s}
    if alias:
        e = e.xreplace(alias)
    if e.has(sympy.Float):
        raise UserError(f"{label} has a floating-point number; write it exactly (e.g. 1/10, not 0.1)")
    if e.has(sympy.zoo, sympy.nan):
        raise UserError(f"{label} has a zero denominator")
    if e.has(oo, -oo):
        raise UserError(f"{label} has an infinite coefficient")
    if e.has(sympy.I):
        raise UserError(f"{label} has a complex coefficient; transfer functions here are real")
    if e.is_rational_function(s) is not True:
        raise UserError(f"{label} is not a rational function of {s}")
    extra = sorted((x for x in e.free_symbols if x != s), key=lambda x: x.name)
    if numeric and extra:
        raise UserError(
            f"{label} has the parameter {', '.join(x.name for x in extra)} where a number is needed"
        )
    if params is not None:
        allowed = set(params)
        bad = [x.name for x in extra if x not in allowed]
        if bad:
            raise UserError(f"{label} has the unknown symbol {', '.join(bad)}")
    n, d = e.as_numer_denom()
    n = sympy.expand(n)
    d = sympy.expand(d)
    if d == 0:
        raise UserError(f"{label} has a zero denominator")
    try:
        tf = TF.reduce(_poly(n, s), _poly(d, s))
    except sympy.PolynomialError:
        raise UserError(f"{label} is not a rational function of {s}") from None
    if tf.num.is_zero and nonzero:
        raise UserError(f"{label} is zero")
    if proper and not tf.num.is_zero and tf.num.degree() > tf.den.degree():
        raise UserError(
            f"{label} is improper (numerator degree {tf.num.degree()} > denominator degree "
            f"{tf.den.degree()}); a proper transfer function is required"
        )
    return tf


def _tf(x: Any, name: str, **kw) -> TF:
    return x if isinstance(x, TF) else as_tf(x, name, **kw)


# Memo of pure functions of exact inputs (Polys / TFs keyed on their generators, domain and
# exact coefficients; never floats). The values are immutable.
_MEMO = Memo(1024)


def _pkey(p: Poly) -> tuple:
    return (p.gens, p.domain, tuple(p.rep.to_list()))


def _tfkey(t: "TF | None"):
    return None if t is None else (_pkey(t.num), _pkey(t.den))


@functools.lru_cache(maxsize=None)
def _one(s: Symbol) -> TF:
    """TF.const(1, s), built once per variable (a TF is immutable)."""
    return TF.const(1, s)


# --------------------------------------------------------------------------------------------
# Loop algebra
# --------------------------------------------------------------------------------------------


def forward_path(*blocks: Any) -> TF:
    """Product of the blocks in series (e.g. controller and plant)."""
    if not blocks:
        raise UserError("the forward path needs at least one block")
    out = _tf(blocks[0], "G1", proper=False)
    for i, b in enumerate(blocks[1:], start=2):
        out = out * _tf(b, f"G{i}", proper=False)
    return out


def loop_gain(G: Any, H: Any = None) -> TF:
    """H(s) G(s) in lowest terms (cancellations between the blocks made)."""
    g = _tf(G, "G")
    h = TF.const(1, g.s) if H is None else _tf(H, "H")
    return h * g


def characteristic_polynomial(G: Any, H: Any = None) -> Poly:
    """Delta = den(G) den(H) + num(G) num(H), each block in lowest terms, no cancellation
    between the blocks (its roots are the closed-loop poles, hidden modes included).

    Raises UserError when the loop is ill-posed (1 + H G identically zero, or 1 + H(oo) G(oo)
    = 0 so that the closed loop would be improper)."""
    g = _tf(G, "G", proper=False)
    h = TF.const(1, g.s) if H is None else _tf(H, "H", proper=False)
    open_den = g.den * h.den
    delta = open_den + g.num * h.num
    if delta.is_zero:
        raise UserError("1 + H(s)G(s) is identically zero: the loop is ill-posed")
    if delta.degree() < max(open_den.degree(), (g.num * h.num).degree()):
        raise UserError(
            "1 + H(s)G(s) vanishes at s = oo: the loop is ill-posed (the closed loop is improper)"
        )
    lc = delta.LC()
    if lc.is_number and lc.is_negative:
        delta = -delta
    return delta


@dataclass(frozen=True)
class Loop:
    """The closed loop of the notes: Y = G/(1+HG) R, Z = H Y, E = R - Z, R = F R^."""

    G: TF
    H: TF
    F: TF
    L: TF            # H G (lowest terms)
    delta: Poly      # characteristic polynomial (no cancellation between blocks)
    Y_R: TF          # G / (1 + HG)
    Z_R: TF          # HG / (1 + HG)
    E_R: TF          # 1 / (1 + HG)
    Y_Rhat: TF       # G F / (1 + HG)
    Ehat_Rhat: TF    # (1 + G(H - F)) / (1 + HG)


def closed_loop(G: Any, H: Any = None, F: Any = None) -> Loop:
    """The transfer functions of the loop with sensor H (default 1) and prefilter F (default 1).

    G, H and F must be proper. Exact; the returned TFs are in lowest terms."""
    g = _tf(G, "G")
    one = _one(g.s)
    h = one if H is None else _tf(H, "H")
    f = one if F is None else _tf(F, "F")
    delta, L, E_R, Y_R, Z_R = _loop_core(g, h)
    Y_Rhat = Y_R * f
    Ehat_Rhat = one - Y_Rhat
    return Loop(g, h, f, L, delta, Y_R, Z_R, E_R, Y_Rhat, Ehat_Rhat)


def _loop_core(g: TF, h: TF) -> tuple:
    """(Delta, H G, E/R, Y/R, Z/R) of the loop (g, h): memoized on the exact blocks (the same
    loop recurs with another prefilter or input within a build)."""
    def compute():
        delta = characteristic_polynomial(g, h)
        L = h * g
        E_R = TF.reduce(L.den, L.den + L.num)
        Y_R = g * E_R
        Z_R = L * E_R
        return delta, L, E_R, Y_R, Z_R

    return _MEMO.get(("loop", _tfkey(g), _tfkey(h)), compute)


def system_type(L: Any) -> int:
    """Type of the open loop L = H G: poles at s = 0 after cancellation; zeros at the origin
    (a negative count) give type 0."""
    l = _tf(L, "L", proper=False)
    return max(l.order_at_zero(), 0)


def error_constants(L: Any) -> tuple[int, sympy.Expr, sympy.Expr, sympy.Expr]:
    """(type, Kp, Kv, Ka) of the open loop L = H G (each constant 0, finite or oo)."""
    l = _tf(L, "L", proper=False)
    m = l.order_at_zero()
    c = _simplify(l.leading_at_zero())
    zero = sympy.Integer(0)

    def const(k: int) -> sympy.Expr:  # lim s^k L
        if m > k:
            return oo
        if m == k:
            return c
        return zero

    return max(m, 0), const(0), const(1), const(2)


def _simplify(e: sympy.Expr) -> sympy.Expr:
    e = sympy.sympify(e)
    if e.is_Rational:
        return e
    if e.free_symbols:
        return sympy.factor(e)
    return sympy.expand(e)


# --------------------------------------------------------------------------------------------
# Stability of the closed loop
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Reason:
    """Why a value is what it is: a stable code and the explanation in each language."""

    code: str
    pt: str
    en: str

    def text(self, lang: str = "en") -> str:
        return self.pt if lang == "pt" else self.en


@dataclass(frozen=True)
class Stability:
    """Verdict on a characteristic polynomial.

    `verdict` is 'stable', 'marginal', 'unstable' (numeric coefficients, decided exactly),
    'never-stable' (symbolic coefficients, but no parameter value makes the loop stable; `never`
    says why, see `_never_stable`) or 'conditional' (symbolic coefficients, `stable` None). In
    the conditional case the loop is stable iff every entry of the Routh first column has the
    same sign: `conditions` is the branch "all entries > 0" in readable form (see
    `tidy_conditions`), `mirror` the branch "all entries < 0" (None when a numeric entry rules
    it out, e.g. a positive numeric leading coefficient; when only the negative branch is
    possible it is `conditions`); `condition` is the whole exact condition (a SymPy Boolean).

    With one parameter (`params` = (K,)) `stable_set` is the exact set of K for which the loop
    is stable (a RealSet; K generic: a value at which the degree of the polynomial drops is not
    counted, see `exgen.engine.stability.StabilityResult.generic_set`); None otherwise."""

    poly: Poly
    verdict: str
    stable: bool | None
    rhp: int | None = None
    jw: int | None = None
    lhp: int | None = None
    first_column: tuple = ()
    branches: tuple = ()  # signs (+1 / -1) of the possible all-same-sign branches
    params: tuple = ()
    stable_set: Any = None
    never: tuple = ()  # (code, {detail: value}) of the test that found no stable value

    @cached_property
    def _tidy(self) -> tuple:
        return tuple(tidy_conditions([sg * c for c in self.first_column]) for sg in self.branches)

    @property
    def conditions(self) -> tuple:
        return self._tidy[0] if self.branches else ()

    @property
    def mirror(self) -> tuple | None:
        return self._tidy[1] if len(self.branches) > 1 else None

    @property
    def condition(self):
        if self.stable is not None:
            return sympy.true if self.stable else sympy.false
        main = sympy.And(*self.conditions)
        if self.mirror is None:
            return main
        return sympy.Or(main, sympy.And(*self.mirror))


def stability(delta: Poly) -> Stability:
    """Exact stability of the closed loop whose characteristic polynomial is `delta` (memoized
    on its exact coefficients; see `_stability`)."""
    return _MEMO.get(("stability", _pkey(delta)), lambda: _stability(delta))


def _stability(delta: Poly) -> Stability:
    """Exact stability of the closed loop whose characteristic polynomial is `delta`.

    Rational coefficients: decided by `exgen.engine.routh.root_counts` (verdict 'stable',
    'marginal' or 'unstable'). Symbolic coefficients: the Routh first column
    (`exgen.engine.routh.routh_table`) and the conditions that its entries all have the same
    sign (verdict 'conditional', `stable` None; see `Stability`), unless no parameter value can
    make the loop stable (verdict 'never-stable', `stable` False): decided exactly for one
    parameter (the stability range of `exgen.engine.stability` is empty), by the sound
    sufficient tests of `_never_stable` for several. Irrational numeric coefficients are
    refused (UserError): the exact test needs rationals."""
    from exgen.engine import routh

    s = delta.gens[0]
    if delta.degree() == 0:
        return Stability(delta, "stable", True, 0, 0, 0)
    if len(delta.gens) == 1 and (delta.domain.is_ZZ or delta.domain.is_QQ):  # the same Poly as below, built directly
        rc = routh.root_counts(delta.set_domain(sympy.QQ))
        return Stability(delta, rc.verdict, rc.stable, rc.rhp, rc.jw, rc.lhp)
    coeffs = [sympy.sympify(c) for c in delta.all_coeffs()]
    if all(_numeric_expr(c) for c in coeffs):
        if not all(c.is_Rational for c in coeffs):
            raise UserError(
                "the closed-loop polynomial has irrational coefficients; the exact stability "
                "test needs rational numbers"
            )
        rc = routh.root_counts(Poly(coeffs, s, domain=sympy.QQ))
        return Stability(delta, rc.verdict, rc.stable, rc.rhp, rc.jw, rc.lhp)
    params = tuple(sorted(set().union(*(c.free_symbols for c in coeffs)), key=lambda x: x.name))
    try:
        table = routh.routh_table(Poly(coeffs, s), s, params=params)
    except UserError:
        raise UserError(
            "the closed-loop polynomial has coefficients the Routh table cannot handle exactly "
            "(only rational functions of the parameters are supported)"
        ) from None
    col = tuple(sympy.sympify(c) for c in table.first_column)
    pos_ok = all(c.free_symbols or c.is_positive for c in col)
    neg_ok = all(c.free_symbols or c.is_negative for c in col)
    never = _never_stable(coeffs, table, pos_ok or neg_ok)
    stable_set = None
    if len(params) == 1:
        stable_set = _one_parameter_set(delta, s, params[0])
        if not never and stable_set is not None and stable_set.is_empty:
            never = ("empty-range", {})
    if never:
        return Stability(delta, "never-stable", False, first_column=col, params=params,
                         stable_set=stable_set, never=never)
    branches = tuple(sg for sg, ok in ((1, pos_ok), (-1, neg_ok)) if ok)
    return Stability(delta, "conditional", None, first_column=col, branches=branches, params=params,
                     stable_set=stable_set)


def _one_parameter_set(delta: Poly, s: Symbol, K: Symbol):
    """The exact set of K (generic: degree kept) where delta is Hurwitz, or None when the
    coefficients are outside what `stability_range` handles (e.g. algebraic numbers)."""
    from exgen.engine.stability import stability_range

    try:
        return stability_range(delta.as_expr(), s, K, table=False).generic_set
    except UserError:
        return None


def _never_stable(coeffs: list, table, column_ok: bool) -> tuple:
    """Sound sufficient tests that no parameter value makes the polynomial with these
    coefficients (highest power first, polynomials in the parameters) Hurwitz, the parameters
    being generic (a coefficient not identically zero, the leading one in particular, is taken
    as nonzero). Returns (code, details) for the first test that applies, () if none does:

    * "origin": the constant term is identically zero (a root at s = 0 for every value);
    * "missing-term": the coefficient of s^power is identically zero (the necessary condition
      "every coefficient nonzero with one sign" fails for every value);
    * "opposite-signs": two coefficients whose product is <= 0 for every real value (a square
      times a factor of known sign, see `_sign_everywhere`), e.g. K and -K, or -6 and 1;
    * "table": the Routh table in the parameters has a zero first element or a row of zeros
      for every value (roots symmetric about the origin);
    * "first-column": numeric entries of both signs in the Routh first column."""
    n = len(coeffs) - 1
    if coeffs[-1] == 0:
        return ("origin", {})
    for i, c in enumerate(coeffs[1:], start=1):
        if c == 0:
            return ("missing-term", {"power": n - i})
    for i in range(n + 1):
        for j in range(i + 1, n + 1):
            if _sign_everywhere(sympy.expand(coeffs[i] * coeffs[j])) == -1:
                return ("opposite-signs", {"powers": (n - i, n - j), "coefficients": (coeffs[i], coeffs[j])})
    if table.origin_multiplicity or table.special_cases:
        return ("table", {})
    if not column_ok:
        return ("first-column", {})
    return ()


def _sign_everywhere(e: sympy.Expr) -> int | None:
    """+1 when the polynomial e is >= 0 for every real value of its symbols, -1 when it is
    <= 0, None when this test cannot tell (sound, not complete): factors of even multiplicity
    are squares, and each factor of odd multiplicity must be a sum of monomials with only even
    exponents and coefficients of one sign."""
    if e == 0:
        return None
    if not e.free_symbols:
        return 1 if e > 0 else -1
    coeff, factors = sympy.factor_list(e)
    sign = 1 if coeff > 0 else -1
    for f, m in factors:
        if m % 2 == 0:
            continue
        P = Poly(f, *sorted(f.free_symbols, key=lambda x: x.name))
        signs = {c > 0 for c in P.coeffs()}
        if len(signs) != 1 or any(k % 2 for mon in P.monoms() for k in mon):
            return None
        sign *= 1 if signs.pop() else -1
    return sign


def tidy_conditions(column: Iterable[sympy.Expr]) -> tuple:
    """The conditions ``c > 0`` for the entries of a Routh first column, in a readable form.

    Each entry c = n/d is read in order, assuming the conditions before it hold: factors of d
    that are (up to sign and a numeric constant) earlier condition expressions, or squares,
    have a known sign and are dropped, so that (4K - 30)/5 > 0 becomes 2K - 15 > 0 and
    (a b - c)/a > 0 after a > 0 becomes a b - c > 0. Entries that are positive numbers are
    omitted, and so are repeats of a condition already listed (K/2 > 0 after K > 0);
    equivalent to the plain list of ``c > 0`` under the stated order."""
    known: list[sympy.Expr] = []
    out: list = []
    for c in column:
        c = sympy.factor(sympy.sympify(c))
        if not c.free_symbols:
            continue
        n, d = sympy.fraction(c)
        sign = 1
        keep = sympy.Integer(1)
        coeff = sympy.Integer(1)
        whole = _known_sign(d, known)
        if whole is not None:
            sign = whole
        else:
            coeff, factors = sympy.factor_list(d)
            for f, m in factors:
                if m % 2 == 0:
                    continue
                hit = _known_sign(f, known)
                if hit is None:
                    keep *= f**m
                else:
                    sign *= hit
        if keep == 1:
            e = sympy.expand(sign * coeff * n)
            content, prim = e.as_content_primitive()
            if content.is_positive:
                e = prim
            rel = sympy.StrictGreaterThan(sympy.factor(e) if _is_product(e) else e, 0)
            known.append(sympy.expand(e))
        else:
            rel = sympy.StrictGreaterThan(c, 0)
            known.append(sympy.expand(c))
        if rel not in out:
            out.append(rel)
    return tuple(out)


def _known_sign(f: sympy.Expr, known: list) -> int | None:
    """+1 / -1 when f is a numeric multiple of an expression known to be positive."""
    if not f.free_symbols:
        return 1 if f.is_positive else -1 if f.is_negative else None
    for k in known:
        r = sympy.cancel(f / k)
        if not r.free_symbols and r != 0:
            return 1 if r.is_positive else -1
    return None


def _is_product(e: sympy.Expr) -> bool:
    f = sympy.factor(e)
    return isinstance(f, sympy.Mul) and sum(1 for a in f.args if a.free_symbols) > 1


# --------------------------------------------------------------------------------------------
# Final values
# --------------------------------------------------------------------------------------------


def final_value(sX: TF, known_positive: Iterable[sympy.Expr] = ()) -> tuple[sympy.Expr | None, str]:
    """lim_{t->oo} x(t) from s X(s), for a signal whose poles other than s = 0 are all in the
    open left half plane (the caller has checked that): (value, 'final-value') when s X(s)
    has no pole at 0, otherwise (+-oo, 'unbounded'): x(t) ~ c t^k / k! with c the leading
    Laurent coefficient (`growth_coefficient`), whose sign gives the sign of the infinity.
    With symbolic parameters (taken real) the sign is decided from the factors of c: squares
    are positive, and so are the expressions in `known_positive` (the Routh conditions assumed
    to hold); when it cannot be decided: (None, 'sign-depends')."""
    m = sX.order_at_zero()
    if m < 0:
        return sympy.Integer(0), "final-value"
    if m == 0:
        return _simplify(sX.leading_at_zero()), "final-value"
    sg = _sign_of(growth_coefficient(sX), list(known_positive))
    if sg is None:
        return None, "sign-depends"
    return (oo if sg > 0 else -oo), "unbounded"


def growth_coefficient(sX: TF) -> sympy.Expr:
    """c in s X(s) ~ c / s^k near s = 0 (x(t) ~ c t^k / k!), simplified."""
    return _simplify(sX.leading_at_zero())


def _sign_of(c: sympy.Expr, known: list) -> int | None:
    if not c.free_symbols:
        return 1 if c.is_positive else -1 if c.is_negative else None
    sg = 1
    for part in sympy.fraction(sympy.factor(c)):
        try:
            coeff, factors = sympy.factor_list(part)
        except sympy.PolynomialError:  # pragma: no cover - not a rational function
            return None
        if not coeff.is_positive:
            if not coeff.is_negative:
                return None
            sg = -sg
        for f, m in factors:
            if m % 2 == 0:
                continue
            h = _known_sign(f, known)
            if h is None:
                return None
            sg *= h
    return sg


def _input_tf(kind: str, s: Symbol) -> TF:
    try:
        k = INPUTS[kind]
    except KeyError:
        raise UserError(f"unknown input {kind!r}; use step, ramp or parabola") from None
    return _MEMO.get(("input", s, k), lambda: TF(Poly(1, s), Poly(s**k, s)))


def displayed(tf_of: Callable[[Any], TF]) -> cached_property:
    """A cached property of a result: the transfer function ``tf_of(result)``, factored for display."""
    return cached_property(lambda result: tf_of(result).display())


@dataclass(frozen=True)
class EssResult:
    """Steady-state analysis of the loop for one unit input.

    `e_ss` is the limit of e = r - z (unit input r), `e_y_ss` that of e^ = r^ - y with
    r = F r^ (unit r^), `y_ss` that of y for unit r^. Each is an exact value, ``oo``/``-oo``
    (stable loop, signal growing without bound) or None (no limit: unstable or marginal loop,
    never stable for any parameter value, unstable prefilter, or an unbounded growth whose sign
    depends on the parameters); `reasons[name]` says why (keys 'stable', 'e_ss', 'e_y_ss',
    'y_ss'). `stable` is None for symbolic parameters: the values then assume stability and
    `conditions` are the Routh conditions for it.

    `sign_conditions[name]` = {"oo": condition, "-oo": condition} for a value left None
    because its infinity has a sign that depends on the parameters (reason 'sign-depends'):
    with one parameter K the exact sets of K (within the stable set) as "K ∈ (0, oo)", else
    "c > 0" / "c < 0" for the growth coefficient c. `hidden` is the product of the factors of
    the characteristic polynomial that cancel between G and H and are not in the open left half
    plane (a numeric loop that is internally unstable or marginal), None when there is none;
    `input_output[name]` is then what the transfer function from r alone would give (its poles
    being stable): not a steady state of the loop."""

    input: str
    type: int
    Kp: sympy.Expr
    Kv: sympy.Expr
    Ka: sympy.Expr
    e_ss: sympy.Expr | None
    e_y_ss: sympy.Expr | None
    y_ss: sympy.Expr | None
    stable: bool | None
    reasons: dict
    loop: Loop = field(repr=False)
    stability: Stability = field(repr=False)
    sign_conditions: dict = field(default_factory=dict)
    hidden: sympy.Expr | None = None
    input_output: dict = field(default_factory=dict)

    @property
    def conditions(self) -> tuple:
        """Routh conditions (symbolic parameters; see `Stability.conditions`), () if numeric."""
        return self.stability.conditions

    @property
    def condition(self):
        """The exact stability condition on the parameters (a SymPy Boolean; true/false when
        numeric)."""
        return self.stability.condition

    # transfer functions, factored for display
    HG = displayed(lambda r: r.loop.L)
    Y_R = displayed(lambda r: r.loop.Y_R)
    Z_R = displayed(lambda r: r.loop.Z_R)
    E_R = displayed(lambda r: r.loop.E_R)
    Y_Rhat = displayed(lambda r: r.loop.Y_Rhat)
    Ehat_Rhat = displayed(lambda r: r.loop.Ehat_Rhat)

    @cached_property
    def characteristic(self) -> sympy.Expr:
        """Closed-loop characteristic polynomial, factored (see `display_poly`)."""
        return display_poly(self.loop.delta)


@functools.cache
def _texts() -> dict:
    with open(Path(__file__).with_suffix(".yaml"), encoding="utf-8") as f:
        return yaml.safe_load(f)


def _reason(section: str, key: str, code: str, **values) -> Reason:
    """The Reason ``code`` with the texts at ``section.key``; a value given as {pt, en} is
    picked per language."""
    texts = _texts()[section][key]
    return Reason(code, *(texts[lang].format(**{k: v[lang] if isinstance(v, dict) else v for k, v in values.items()})
                          for lang in ("pt", "en")))


def _power(k: int) -> str:
    return "s" if k == 1 else f"s^{k}"


def never_stable_why(st: Stability) -> dict:
    """{pt, en}: why no parameter value makes the loop stable (st.verdict 'never-stable')."""
    code, detail = st.never
    values: dict = {}
    if code == "missing-term":
        values = {"term": _power(detail["power"])}
    elif code == "opposite-signs":
        (i, j), (a, b) = detail["powers"], detail["coefficients"]
        values = {"ti": _power(i), "tj": _power(j),
                  "a": sympy.sstr(sympy.factor(a)), "b": sympy.sstr(sympy.factor(b))}
    elif code == "empty-range":
        values = {"K": st.params[0].name}
    texts = _texts()["never"][code]
    return {lang: texts[lang].format(**values) for lang in ("pt", "en")}


def _stability_reason(st: Stability, hidden: sympy.Expr | None = None) -> Reason:
    if hidden is not None:
        return _reason("stability", f"{st.verdict}-hidden", st.verdict, jw=st.jw, rhp=st.rhp,
                       modes=sympy.sstr(hidden))
    if st.verdict == "unstable" and st.rhp is None:
        return _reason("stability", "unstable-sign", "unstable")
    if st.verdict == "never-stable":
        return _reason("stability", "never-stable", "never-stable", why=never_stable_why(st))
    if st.verdict in ("stable", "marginal", "unstable"):
        return _reason("stability", st.verdict, st.verdict, jw=st.jw, rhp=st.rhp)
    return _reason("stability", "conditional", "conditional")


def _value_reason(name: str, code: str, value, kind: str, st: Stability, **more) -> Reason:
    signal = _texts()["signals"][name]
    assume = _texts()["assume"] if st.stable is None else ""
    return _reason("values", code, code, sig=signal, X=signal["X"], value=value, inp=_texts()["inputs"][kind],
                   assume=more.pop("assume", assume), **more)


def _prefilter_ok(F: TF) -> bool | None:
    """True when the poles of F are in the open LHP or at s = 0; None if undecidable (symbolic)."""
    from exgen.engine import routh

    d = F.den
    k = _ord0(d)
    coeffs = [sympy.sympify(c) for c in d.all_coeffs()]
    coeffs = coeffs[: len(coeffs) - k] if k else coeffs
    if len(coeffs) <= 1:
        return True
    if not all(_numeric_expr(c) for c in coeffs):
        return None
    if not all(c.is_Rational for c in coeffs):
        raise UserError("F(s) has irrational coefficients; the exact stability test needs rational numbers")
    # the coefficients are rational with a nonzero leading one and degree >= 1: is_hurwitz
    # would rebuild exactly this list (through an expression); test it directly
    return routh.is_hurwitz_coeffs(list(coeffs))


def _hidden_modes(lp: Loop) -> sympy.Expr | None:
    """For a numeric loop: the factors of Delta that cancel between G and H (Delta = c (den L +
    num L), c the common factor of num(G) num(H) and den(G) den(H)) and are not all in the open
    LHP, factored; None when there is none or when 1 + HG itself is not stable (then the
    visible loop is unstable anyway)."""
    from exgen.engine import routh

    visible = lp.E_R.den  # den L + num L up to a constant (num L, den L coprime)
    q, rem = lp.delta.set_domain(sympy.QQ).div(visible.set_domain(sympy.QQ))
    if not rem.is_zero or q.degree() < 1 or not routh.is_hurwitz_coeffs(visible.all_coeffs()):
        return None
    bad = [(f, m) for f, m in q.factor_list()[1] if not routh.is_hurwitz_coeffs(f.all_coeffs())]
    if not bad:
        return None
    return sympy.Mul(*[display_poly(f) ** m for f, m in bad])


def _infinity_sign(sX: TF, st: Stability) -> tuple:
    """(value, code, conditions, texts) for a signal growing without bound whose sign
    `final_value` could not decide. With one parameter the exact sets of K (inside the stable
    set) where the growth coefficient c is positive and negative decide it when one of them is
    empty; otherwise the value is None ('sign-depends'), `conditions` = {"oo": ..., "-oo": ...}
    in the grader's syntax ("K ∈ (0, oo)", or "c > 0" / "c < 0" with several parameters) and
    `texts` the same as a reader sees them ({"pos": {pt, en}, "neg": {pt, en}})."""
    from grader.text import format_human, format_set

    c = growth_coefficient(sX)
    if st.stable_set is not None:
        from exgen.engine.stability import set_from_condition

        K = st.params[0]
        pos = st.stable_set.intersection(set_from_condition([c], K, "all-positive"))
        neg = st.stable_set.intersection(set_from_condition([-c], K, "all-positive"))
        if neg.is_empty:
            return oo, "unbounded", None, {}
        if pos.is_empty:
            return -oo, "unbounded", None, {}
        cond = {"oo": f"{K} ∈ {format_set(pos)}", "-oo": f"{K} ∈ {format_set(neg)}"}
        human = {key: {lang: format_human(x, lang, variable=K.name) for lang in ("pt", "en")}
                 for key, x in (("pos", pos), ("neg", neg))}
        return None, "sign-depends", cond, human
    c = sympy.factor(c)
    cond = {"oo": sympy.sstr(sympy.StrictGreaterThan(c, 0)), "-oo": sympy.sstr(sympy.StrictLessThan(c, 0))}
    return None, "sign-depends", cond, {"pos": cond["oo"], "neg": cond["-oo"]}


def ess(G: Any, H: Any = None, F: Any = None, input: str = "step") -> EssResult:
    """Steady-state analysis of the loop of the notes for a unit `input`.

    G (forward path), H (sensor, default 1), F (prefilter, default 1): SymPy expressions in s
    (or TF), proper, exact coefficients, possibly symbolic parameters."""
    g = _tf(G, "G")
    h = None if H is None else _tf(H, "H")
    f = None if F is None else _tf(F, "F")
    return _MEMO.get(("ess", _tfkey(g), _tfkey(h), _tfkey(f), input), lambda: _ess(g, h, f, input))


def _ess(g: TF, H: TF | None, F: TF | None, input: str) -> EssResult:
    s = g.s
    lp = closed_loop(g, H, F)
    Rk = _input_tf(input, s)
    typ, Kp, Kv, Ka = error_constants(lp.L)
    st = stability(lp.delta)
    hidden = _hidden_modes(lp) if st.verdict in ("unstable", "marginal") else None
    reasons: dict[str, Reason] = {"stable": _stability_reason(st, hidden)}
    values: dict[str, Any] = {}
    signs: dict = {}
    io: dict = {}
    f_ok = _prefilter_ok(lp.F)
    # with symbolic parameters, the signs the Routh conditions fix (single branch only)
    known = []
    if st.verdict == "conditional" and st.mirror is None:
        known = [c.lhs - c.rhs for c in st.conditions if isinstance(c, sympy.StrictGreaterThan)]
    for name, T in (("e_ss", lp.E_R), ("e_y_ss", lp.Ehat_Rhat), ("y_ss", lp.Y_Rhat)):
        sX = (T * Rk).shift(1)
        if st.verdict in ("unstable", "marginal", "never-stable"):
            values[name] = None
            if hidden is not None and (name == "e_ss" or f_ok):
                # the transfer function from r alone has stable poles: what it would give
                io[name] = final_value(sX)[0]
                reasons[name] = _value_reason(name, f"{st.verdict}-hidden", io[name], input, st,
                                              modes=sympy.sstr(hidden))
            else:
                reasons[name] = _value_reason(name, st.verdict, None, input, st)
            continue
        if name != "e_ss" and f_ok is False:
            values[name] = None
            reasons[name] = _value_reason(name, "prefilter", None, input, st)
            continue
        v, code = final_value(sX, known)
        extra = {}
        if code == "sign-depends":
            v, code, cond, extra = _infinity_sign(sX, st)
            if cond is not None:
                signs[name] = cond
                if st.stable_set is not None:
                    extra["assume"] = ""  # the sets lie inside the stable set
        values[name] = v
        reasons[name] = _value_reason(name, code, v, input, st, **extra)
    return EssResult(
        input=input,
        type=typ,
        Kp=Kp,
        Kv=Kv,
        Ka=Ka,
        e_ss=values["e_ss"],
        e_y_ss=values["e_y_ss"],
        y_ss=values["y_ss"],
        stable=st.stable,
        reasons=reasons,
        loop=lp,
        stability=st,
        sign_conditions=signs,
        hidden=hidden,
        input_output=io,
    )
