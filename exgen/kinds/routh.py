"""Kind `routh`: the Routh-Hurwitz criterion, as in the course notes.

Two setups:

* a loop ``1 + K G(s) H(s) = 0`` (setup ``G``, optional ``H``) or a characteristic polynomial in
  the gain ``K`` (setup ``poly`` with ``K``): the characteristic polynomial, the stability range of
  K (unions allowed), the critical gain and the oscillation frequency (from the auxiliary
  polynomial), the Routh table in K;
* a numeric polynomial (setup ``poly`` without ``K``): roots in the right half plane, on the
  imaginary axis, in the left half plane; stable / marginally stable / unstable; which special
  case occurs (none, I: a zero first element, II: a row of zeros); the Routh table (with epsilon).

Exact values come from `exgen.engine.stability` / `exgen.engine.routh`; the range is the exact set
(a gain where the leading coefficient vanishes is decided on its own and explained in a step).
Every variant is checked by the numeric oracles of `exgen.oracle` (root counts, the special case
against the roots symmetric about the origin and the first event of a plain Routh array, the
stability set over sampled gains, the roots at the critical gain, the table in K against numeric
root counts at sample gains). Known wrong answers
(only-positive-coefficients, an isolated excluded point ignored, the condition of one row only,
"stable" for a row of zeros, axis roots counted as RHP roots, the epsilon row ignored, ...) are
listed with feedback in Portuguese and English (routh.yaml); each is kept only if the grader
tells it apart from the right answer and from the mistakes before it.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, ClassVar

import sympy
from sympy import I, Poly, Symbol, oo

from exgen.engine import lti
from exgen.engine.routh import EPSILON, CaseI, CaseII, routh_table
from exgen.engine.stability import set_from_condition, stability_range
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import roots_figure
from exgen.kinds.kit.mistakes import finalize_mistakes, mistake
from exgen.kinds.kit.notation import (
    factored,
    fmt,
    fmt_set,
    latex,
    latex_condition,
    latex_poly,
    root_latex,
    simple,
)
from exgen.kinds.kit.setup import filters_schema, where
from exgen.kinds.kit.tables import (
    blank_table,
    entry,
    table_expected,
    table_solution,
    table_view,
)
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import OracleCheck, Step

S = Symbol("s")
K = Symbol("K")

_PARAM_ONLY = ("char_poly", "range", "critical_gain", "omega")
_NUMERIC_ONLY = ("rhp", "jw", "lhp", "verdict", "special_case")


@dataclass(frozen=True)
class GainSolution:
    """The closed loop in the gain K: its stability set, table in K and critical gain."""

    poly: sympy.Expr  # the characteristic polynomial in s and K
    g: Any  # G and H (exgen.engine.lti.TF), None when the setup gives the polynomial
    h: Any
    zeros: sympy.Expr | None  # the polynomial whose roots are the closed-loop zeros
    kterm: sympy.Expr | None  # the part of the polynomial that multiplies K
    res: Any  # exgen.engine.stability.StabilityRange
    positive: Any  # the set of K where every coefficient is positive (necessary)
    crit: Any  # the critical crossing (one gain, one frequency), or None
    Kstar: sympy.Expr | None
    omega: sympy.Expr | None
    aux: tuple | None  # (power of the auxiliary row, A(s)) at K*, when a row vanishes there

    @property
    def spans(self) -> tuple:
        return tuple(self.res.set)

    @property
    def table(self):
        return self.res.table


@dataclass(frozen=True)
class PolynomialSolution:
    """A numeric polynomial: its Routh table, root counts and special case."""

    poly: sympy.Expr
    P: Poly
    table: Any  # exgen.engine.routh.RouthTable
    case: str  # "none", "I" or "II"

    @property
    def counts(self):
        return self.table.counts


def _float(x) -> float:
    return float(sympy.N(x, 30))


def _crossings(res):
    """Positive gains where a pair of roots crosses the imaginary axis at w > 0."""
    out = []
    for c in res.critical:
        if "axis-pair" not in c.kinds:
            continue
        if not (_float(c.K) > 0):
            continue
        out.append(c)
    return out


_FK = sympy.QQ.frac_field(K)


def _qq_pair(e):
    """A rational function of K as (numerator, denominator) coefficient lists (Fractions)."""
    x = _FK.from_sympy(sympy.sympify(e))
    num = [Fraction(int(c.numerator), int(c.denominator)) for c in x.numer.to_dense()]
    den = [Fraction(int(c.numerator), int(c.denominator)) for c in x.denom.to_dense()]
    return num, den


_FAMILY: dict = {}


def _family(poly):
    """The coefficients (highest power of s first) of a polynomial in s and K as Fraction
    pairs (numerator, denominator coefficients in K), memoized."""
    key = (type(poly), poly)  # structural equality, as srepr
    hit = _FAMILY.get(key)
    if hit is None:
        hit = [_qq_pair(c) for c in Poly(poly, S).all_coeffs()]
        if len(_FAMILY) > 4096:
            _FAMILY.clear()
        _FAMILY[key] = hit
    return hit


def _horner(cs, x):
    v = Fraction(0)
    for c in cs:
        v = v * x + c
    return v


def _aux_at(tab, Kstar):
    """(power of the auxiliary row, A(s)) where a row of the table in K vanishes at K = K*:
    the row above it, at K*, is the auxiliary polynomial. None when no row vanishes entirely."""
    rows = tab.rows

    def at(e):
        if Kstar.is_Rational:
            num, den = _qq_pair(e)
            x = Fraction(int(Kstar.p), int(Kstar.q))
            d = _horner(den, x)
            if d == 0:
                return None
            v = _horner(num, x) / d
            return sympy.Rational(v.numerator, v.denominator)
        v = sympy.cancel(sympy.together(e)).subs(K, Kstar)
        if v.has(sympy.zoo, sympy.nan, oo):
            return None
        return simple(v)

    for i in range(1, len(rows)):
        vals = []
        ok = True
        for e in rows[i].entries:
            v = at(e)
            if v is None:
                ok = False
                break
            vals.append(v)
        if not ok or not all(v == 0 or sympy.N(v, 40) == 0 for v in vals):
            continue
        above = []
        for e in rows[i - 1].entries:
            v = at(e)
            if v is None:
                return None
            above.append(v)
        if all(v == 0 for v in above):
            return None
        p = rows[i - 1].power
        aux = sympy.expand(sum(c * S ** (p - 2 * j) for j, c in enumerate(above)))
        return p, aux
    return None


def _sample_gain(spans):
    """A simple gain inside the first interval of the set (for the pole-zero map)."""
    sp = spans[0]
    lo, hi = sp.lo, sp.hi
    if lo == -oo and hi == oo:
        return sympy.Integer(1)
    if hi == oo:
        a = _float(lo)
        return sympy.Integer(math.floor(a) + 1 + math.floor(abs(a) / 2))
    if lo == -oo:
        b = _float(hi)
        return sympy.Integer(math.ceil(b) - 1 - math.floor(abs(b) / 2))
    a, b = _float(lo), _float(hi)
    mid = Fraction(a + b) / 2
    x = sympy.Rational(round(mid * 4), 4)
    if not (a < float(x) < b):
        x = sympy.nsimplify((a + b) / 2, rational=True)
    return x


def _roots_float(expr, s=S, at=None) -> list[complex]:
    """Numeric roots (numpy) of a polynomial in s; with `at`, of the polynomial in s and K at
    K = at (evaluated exactly when `at` is rational)."""
    import numpy as np

    if at is None:
        P = Poly(expr, s)
        coeffs = [float(c) if c.is_Rational else complex(sympy.N(c, 30)) for c in P.all_coeffs()]
    elif sympy.sympify(at).is_Rational:
        x = Fraction(int(at.p), int(at.q))
        coeffs = [float(_horner(num, x) / _horner(den, x)) for num, den in _family(expr)]
    else:
        P = Poly(expr, s)
        xf = sympy.N(at, 30)
        coeffs = [complex(sympy.N(sympy.sympify(c).subs(K, xf), 30)) for c in P.all_coeffs()]
    while coeffs and coeffs[0] == 0:
        coeffs.pop(0)
    if len(coeffs) < 2:
        return []
    rts = np.roots(coeffs)
    return sorted((complex(z) for z in rts), key=lambda z: (round(z.real, 9), round(z.imag, 9)))


def _values_at(fractions, x: Fraction) -> list | None:
    """The rational functions of K given as (numerator, denominator) pairs at K = x; None when
    a denominator vanishes there."""
    out = []
    for num, den in fractions:
        d = _horner(den, x)
        if d == 0:
            return None
        out.append(_horner(num, x) / d)
    return out


def _table_in_K_check(res, poly):
    """Independent check of the table in K: at sample gains, the sign changes of the first
    column (evaluated exactly) equal the numeric count of RHP roots."""
    from exgen.oracle import OracleInconclusive, count_roots_numeric

    samples = []
    candidates = [_sample_gain((sp,)) for sp in res.set]
    candidates += [sympy.Rational(n, 2) for n in (-7, -1, 1, 3, 9, 25, 61)]
    col = [_qq_pair(e) for e in res.table.first_column]
    pk = _family(poly)
    for K0 in candidates:
        if len(samples) >= 3:
            break
        x = Fraction(int(K0.p), int(K0.q))
        vals = _values_at(col, x)
        if vals is None or any(v == 0 for v in vals):
            continue
        coeffs = _values_at(pk, x)
        if coeffs is None or coeffs[0] == 0:
            continue
        signs = [1 if v > 0 else -1 for v in vals]
        changes = sum(1 for a, b in itertools.pairwise(signs) if a != b)
        try:
            nc = count_roots_numeric(coeffs)
        except OracleInconclusive:
            continue
        if nc.jw:
            continue
        if nc.rhp != changes:
            raise OracleDisagreement(f"table in K at K = {K0}: {changes} sign changes, numeric roots give {nc.rhp} in the RHP")
        samples.append(K0)
    return samples


def _loop_latex(g, h) -> str:
    """K G(s) H(s) in LaTeX, each factored."""
    gd = factored(g)
    loop = "K " + (rf"\left({latex(gd)}\right)" if isinstance(gd, sympy.Add) else latex(gd))
    if h is not None:
        loop += rf" \cdot {latex(factored(h))}"
    return loop


def _changes(signs) -> int:
    return sum(1 for a, b in itertools.pairwise(signs) if a != b)


def _naive_epsilon_signs(tab):
    """The first-column signs of someone who drops the 1/ε terms (keeps the ε-free part of each
    entry computed with ε); None when that part vanishes (no sign to read)."""
    out = []
    for r in tab.rows:
        e = sympy.sympify(r.entries[0])
        if e == EPSILON:
            out.append(1)
            continue
        if e.has(EPSILON):
            c0 = sympy.series(e, EPSILON, 0, 1).removeO().coeff(EPSILON, 0)
            if c0 == 0 or c0.has(EPSILON):
                return None
            out.append(1 if c0 > 0 else -1)
        else:
            out.append(1 if e > 0 else -1)
    return out


def _special_case_check(sol: PolynomialSolution) -> OracleCheck:
    """Independent check of the special case: a row of zeros (II) comes with nonzero roots
    symmetric about the origin (numeric roots) and none without it; the first event of the plain
    Routh array, recomputed in exact Fractions by the oracle, is the engine's first one."""
    from exgen.oracle import routh_first_event, symmetric_roots_numeric

    coeffs = sol.P.all_coeffs()
    symmetric = symmetric_roots_numeric(coeffs)
    first = routh_first_event(coeffs)
    engine_first = (None if not sol.table.special_cases
                    else "I" if isinstance(sol.table.special_cases[0], CaseI) else "II")
    if first != engine_first or symmetric != (sol.case in ("II", "both")):
        raise OracleDisagreement(f"special case {sol.case} (first {engine_first}) but the oracle finds first "
                                 f"{first}, {'' if symmetric else 'no '}roots symmetric about the origin")
    return OracleCheck("special-case", f"first event of the Routh array: {first or 'none'}; roots symmetric "
                       f"about the origin: {'yes' if symmetric else 'no'} (numeric roots)")


def _times_s_plus_a(t, sol: PolynomialSolution) -> list:
    """The other way of the notes for a zero first element: multiply p(s) by (s + a), a root in the
    left half plane, so that the table is regular; its sign changes count the same RHP roots.
    The first a = 1, 2, 3 that gives a regular table, or nothing when none does."""
    for a in (1, 2, 3):
        other = routh_table(Poly(sympy.expand((S + a) * sol.poly), S), S)
        if not other.special_cases and not other.origin_multiplicity:
            first = ",\\ ".join(latex(e) for e in other.first_column)
            return [t("explain.table.times_s_plus_a", a=a, first=first, changes=other.sign_changes)]
    return []


def _case(special_cases) -> str:
    """Which special case a table meets: none, I, II or both."""
    has1 = any(isinstance(c, CaseI) for c in special_cases)
    has2 = any(isinstance(c, CaseII) for c in special_cases)
    return "II" if has2 and not has1 else "I" if has1 and not has2 else "none" if not (has1 or has2) else "both"


class Routh(Kind):
    NAME = "routh"
    TEXTS = Catalogue.beside(__file__)
    SETUP_SCHEMA: ClassVar[dict] = {
        "type": "object",
        "properties": {
            "G": {"type": ["string", "number"], "x-variables": ["s"],
                  "x-expected-type": "an expression in s, e.g. (s+1)/(s(s-1)(s+6))"},
            "H": {"type": ["string", "number"], "x-variables": ["s"],
                  "x-expected-type": "an expression in s (the sensor), e.g. 1/(s+10)"},
            "poly": {"type": ["string"], "x-variables": ["s", "K"],
                     "x-expected-type": "a polynomial in s (and the gain K), e.g. s^3 + 5s^2 + (K-6)s + K"},
            "table_compare": {"enum": ["rows", "signs"]},
        },
        "additionalProperties": False,
        "oneOf": [{"required": ["G"], "not": {"required": ["poly"]}},
                  {"required": ["poly"], "not": {"required": ["G"]}}],
        "x-expected": "exactly one of G (the loop 1 + K·G(s)·H(s) = 0) or poly (a characteristic polynomial)",
    }
    FILTERS_SCHEMA = filters_schema({
        "special_case": {"enum": ["none", "I", "II"]},
        "range_shape": {"enum": ["bounded", "unbounded", "union"]},
        "critical_gain": {"type": "boolean"},
        "nonempty_range": {"type": "boolean"},
        "rational_range": {"type": "boolean"},
        "verdict": {"enum": ["stable", "marginal", "unstable"]},
    })

    def final_answer(self, qid: str, answer: dict) -> dict:
        return finalize_mistakes(answer)

    # ------------------------------------------------------------------ solve

    def solve(self, ctx):
        setup = ctx.exercise.setup
        if "K" in ctx.params:
            raise UserError(f"{ctx.exercise.id}: 'K' is the gain of kind routh; use another parameter name",
                            where(ctx, "params.K"))
        if "G" in setup:
            G = ctx.expr("G")
            H = ctx.expr("H") if "H" in setup else None
            return self._solve_gain(ctx, G=G, H=H)
        if "H" in setup:
            raise UserError(f"{ctx.exercise.id}.setup.H: a sensor goes with G (the loop 1 + K·G·H)",
                            where(ctx, "setup.H"))
        poly = sympy.expand(ctx.expr("poly", ("s", "K")))
        if poly.has(K):
            return self._solve_gain(ctx, poly=poly)
        return self._solve_polynomial(ctx, poly)

    @staticmethod
    def _check_questions(ctx, allowed_mode: str):
        bad = _NUMERIC_ONLY if allowed_mode == "param" else _PARAM_ONLY
        for qid in bad:
            if ctx.asked(qid):
                need = ("a numeric polynomial (setup poly without K)" if allowed_mode == "param"
                        else "a gain K (setup G, or poly with K)")
                raise UserError(f"{ctx.exercise.id}.questions.{qid}: this question needs {need}",
                                where(ctx, f"questions.{qid}"))
        for key in ("range_shape", "critical_gain", "nonempty_range", "rational_range") if allowed_mode == "numeric" else ("verdict",):
            if key in ctx.exercise.filters:
                raise UserError(f"{ctx.exercise.id}.filters.{key}: this filter needs "
                                + ("a gain K" if allowed_mode == "numeric" else "a numeric polynomial"),
                                where(ctx, f"filters.{key}"))

    def _solve_gain(self, ctx, G=None, H=None, poly=None) -> GainSolution:
        self._check_questions(ctx, "param")
        filters = ctx.exercise.filters
        if G is not None:
            g = lti.as_tf(G, "G", params=())
            h = lti.as_tf(H, "H", params=()) if H is not None else None
            delta = lti.characteristic_polynomial(lti.TF.const(K) * g, h)
            poly = sympy.expand(delta.as_expr())
            zeros_expr = sympy.expand(g.num.as_expr() * (h.den.as_expr() if h is not None else 1))
            kterm = sympy.expand(g.num.as_expr() * (h.num.as_expr() if h is not None else 1))
        else:
            g = h = None
            zeros_expr = kterm = None
            if ctx.asked("char_poly"):
                raise UserError(f"{ctx.exercise.id}.questions.char_poly: the polynomial is given (setup poly); "
                                "ask it with setup G", where(ctx, "questions.char_poly"))
        if Poly(poly, S).degree() < 1:
            raise Reject("degree", "the characteristic polynomial is constant")
        res = stability_range(poly, S, K)
        spans = res.set
        tab = res.table
        # ---- filters
        sc = filters.get("special_case")
        if sc is not None:
            got = _case(tab.special_cases)
            if got != sc:
                raise Reject("special_case", f"table in K: {got}")
        if filters.get("nonempty_range") and not spans:
            raise Reject("nonempty_range", "empty stability range")
        shape = filters.get("range_shape")
        if shape is not None:
            if not spans:
                raise Reject("range_shape", "empty")
            got = "union" if len(spans) > 1 else (
                "bounded" if spans[0].lo != -oo and spans[0].hi != oo else "unbounded")
            if got != shape:
                raise Reject("range_shape", got)
        if filters.get("rational_range"):
            for sp in spans:
                for e in (sp.lo, sp.hi):
                    if e not in (oo, -oo) and not e.is_Rational:
                        raise Reject("rational_range", f"endpoint {e}")
        crossings = _crossings(res)
        need_crit = filters.get("critical_gain") or ctx.asked("critical_gain") or ctx.asked("omega")
        crit = None
        if need_crit:
            if len(crossings) != 1:
                raise Reject("critical_gain", f"{len(crossings)} positive crossing gains")
            crit = crossings[0]
            pos = [w for w in crit.omegas if _float(w) > 0]
            if len(pos) != 1 or not crit.exact or not crit.boundary:
                raise Reject("critical_gain", "not a single crossing frequency on the boundary")
        elif len(crossings) == 1:
            c = crossings[0]
            if c.exact and c.boundary and len([w for w in c.omegas if _float(w) > 0]) == 1:
                crit = c
        if ctx.asked("table") and (tab.has_epsilon or tab.auxiliaries):
            raise Reject("table", "the table in K needs a special case")
        Kstar = omega = aux = None
        if crit is not None:
            Kstar = simple(crit.K)
            omega = simple(next(w for w in crit.omegas if _float(w) > 0))
            aux = _aux_at(tab, Kstar)
        return GainSolution(poly=poly, g=g, h=h, zeros=zeros_expr, kterm=kterm, res=res,
                            positive=res.positive_coefficients(), crit=crit,
                            Kstar=Kstar, omega=omega, aux=aux)

    def _solve_polynomial(self, ctx, poly) -> PolynomialSolution:
        self._check_questions(ctx, "numeric")
        filters = ctx.exercise.filters
        P = Poly(poly, S)
        if P.degree() < 1:
            raise Reject("degree", "constant polynomial")
        if any(not c.is_Rational for c in P.all_coeffs()):
            raise UserError(f"{ctx.exercise.id}.setup.poly: the coefficients must be rational numbers",
                            where(ctx, "setup.poly"))
        if P.LC() < 0:
            P = -P
        tab = routh_table(P, S)
        case = _case(tab.special_cases)
        sc = filters.get("special_case")
        if sc is not None and case != sc:
            raise Reject("special_case", case)
        if ctx.asked("special_case") and case == "both":
            raise Reject("special_case", "both special cases occur")
        vf = filters.get("verdict")
        if vf is not None and tab.counts.verdict != vf:
            raise Reject("verdict", tab.counts.verdict)
        if tab.origin_multiplicity and (ctx.asked("table") or ctx.asked("special_case")):
            raise Reject("origin_root", "a root at s = 0 (the table would be of p(s)/s^k)")
        return PolynomialSolution(poly=P.as_expr(), P=P, table=tab, case=case)

    # ------------------------------------------------------------------ verify (numeric: always run)

    def verify(self, ctx, sol) -> list[OracleCheck]:
        if isinstance(sol, PolynomialSolution):
            from exgen.oracle import OracleInconclusive, count_roots_numeric

            counts = sol.counts
            try:
                nc = count_roots_numeric(sol.P.all_coeffs())
            except OracleInconclusive as exc:
                raise Reject("oracle_inconclusive", str(exc)) from None
            if (nc.rhp, nc.jw, nc.lhp, nc.jw_simple) != (counts.rhp, counts.jw, counts.lhp, counts.jw_simple):
                raise OracleDisagreement(f"Routh counts {counts} but numeric roots give rhp={nc.rhp}, jw={nc.jw}, "
                                         f"lhp={nc.lhp}, simple={nc.jw_simple}")
            return [OracleCheck("roots", f"numeric roots: {nc.rhp} in the RHP, {nc.jw} on the axis, {nc.lhp} in the LHP"),
                    _special_case_check(sol)]

        from exgen.oracle import check_stability_set

        chk = check_stability_set(sol.poly, S, K, sol.res.set)
        if not chk.ok:
            raise OracleDisagreement("stability set: " + "; ".join(chk.problems[:3]))
        if chk.inconclusive:
            raise Reject("oracle_inconclusive", chk.inconclusive[0])
        checks = [OracleCheck("stability-set", f"{chk.points} sampled gains agree with {fmt_set(sol.res.set)} (numeric roots)")]
        table_samples = _table_in_K_check(sol.res, sol.poly)
        checks.append(OracleCheck("routh-table", "first-column sign changes = numeric RHP roots at K = "
                                  + ", ".join(fmt(x) for x in table_samples)))
        if sol.crit is not None:
            Kstar, omega = sol.Kstar, sol.omega
            rts = _roots_float(sol.poly, at=Kstar)
            wf = _float(omega)
            scale = max(1.0, max(abs(z) for z in rts))
            if not any(abs(z - 1j * wf) < 1e-6 * scale for z in rts):
                raise OracleDisagreement(f"no numeric root at j{wf:.9g} for K* = {_float(Kstar):.12g}")
            if sol.aux is not None:
                val = sympy.N(sol.aux[1].subs(S, I * omega), 50)
                if abs(complex(val)) > 1e-30 * max(1.0, abs(_float(Kstar))):
                    raise OracleDisagreement(f"A(j w) = {val} != 0 at the critical gain")
            checks.append(OracleCheck("critical-gain", f"numeric roots at K* = {fmt(Kstar)} include ±j{fmt(omega)}"))
        return checks

    # ------------------------------------------------------------------ ask

    def values(self, ctx, sol) -> dict:
        if isinstance(sol, PolynomialSolution):
            return {"G": "", "H": "1", "loop": "", "poly": latex_poly(sol.poly),
                    "equation": latex_poly(sol.poly) + " = 0", "degree": sol.P.degree(), "gain": "K",
                    "has_sensor": False}
        g, h = sol.g, sol.h
        return {
            "G": latex(factored(g)) if g is not None else "",
            "H": latex(factored(h)) if h is not None else "1",
            "loop": _loop_latex(g, h) if g is not None else "",
            "poly": latex_poly(sol.poly),
            "equation": latex_poly(sol.poly) + " = 0",
            "degree": Poly(sol.poly, S).degree(),
            "gain": "K",
            "has_sensor": h is not None,
        }

    def ask(self, ctx, sol, values: dict) -> list:
        if isinstance(sol, PolynomialSolution):
            return self._ask_polynomial(ctx, sol, values)
        t = self.texts(ctx)
        poly, spans, tab = sol.poly, sol.spans, sol.table
        questions = []

        def add(qid, spec, solution, prompt=None):
            questions.append(self.question(ctx, qid, spec, prompt or t(f"ask.{qid}.prompt"), solution, values))

        if ctx.asked("char_poly"):
            eq_kgh = "1 + K\\,G(s)H(s)" if sol.h is not None else "1 + K\\,G(s)"
            wrong = sympy.expand(poly - 2 * K * sol.kterm)  # den - K num: 1 - K G H
            spec = {"type": "polynomial", "expected": fmt(poly), "variable": "s", "names": ["s", "K"],
                    "aliases": {"k": "K"}, "up_to_constant": True, "expanded": True,  # "in powers of s"
                    "mistakes": [mistake("positive-feedback", fmt(wrong), t("ask.char_poly.mistakes.positive-feedback"))]}
            add("char_poly", spec, t.same(f"${latex_poly(poly)}$"), t("ask.char_poly.prompt", equation=eq_kgh))
        if ctx.asked("range"):
            add("range", self._range_spec(t, sol), t.each(lambda lang: f"${latex_condition(spans, 'K', lang)}$"))
        if ctx.asked("critical_gain"):
            add("critical_gain", {"type": "number", "expected": fmt(sol.Kstar)}, t.same(f"$K^* = {latex(sol.Kstar)}$"))
        if ctx.asked("omega"):
            omega = sol.omega
            ms = [mistake("omega-squared", fmt(simple(omega ** 2)), t("ask.omega.mistakes.omega-squared")),
                  mistake("hertz", fmt(omega / (2 * sympy.pi)), t("ask.omega.mistakes.hertz"))]
            add("omega", {"type": "number", "expected": fmt(omega), "mistakes": ms},
                t.same(f"$\\omega = {latex(omega)}$ rad/s"))
        if ctx.asked("table"):
            spec = {"type": "table", "expected": table_expected(tab), "names": ["K"], "aliases": {"k": "K"},
                    "compare": "rows"}
            add("table", spec, t.same(table_solution(tab)), t("ask.table_in_K.prompt"))
        return questions

    @staticmethod
    def _range_spec(t, sol: GainSolution) -> dict:
        res = sol.res
        spans = tuple(res.set)
        seen = {spans}
        ms = []

        def add(candidate, m):
            candidate = tuple(candidate)
            if not candidate or candidate in seen:
                return
            seen.add(candidate)
            m["expected"] = fmt_set(candidate)
            ms.append(m)

        add(res.generic_set, mistake("degree-drop", None, t("ask.range.mistakes.degree-drop")))
        add(res.ignoring_isolated(), mistake("isolated-point", None, t("ask.range.mistakes.isolated-point")))
        add(sol.positive,
            mistake("positive-coefficients", None, t("ask.range.mistakes.positive-coefficients")))
        if res.table is not None and not res.table.has_epsilon:
            for r in res.table.rows:
                e = r.entries[0]
                if not sympy.sympify(e).has(K):
                    continue
                only = set_from_condition([e], K, "all-positive")
                add(only, mistake("one-row-only", None, t("ask.range.mistakes.one-row-only", row=f"s^{r.power}")))
        spec = {"type": "set", "expected": fmt_set(spans), "variable": "K", "names": ["K"], "aliases": {"k": "K"}}
        if ms:
            spec["mistakes"] = ms
        return spec

    def _ask_polynomial(self, ctx, sol: PolynomialSolution, values: dict) -> list:
        t = self.texts(ctx)
        tab, counts, case = sol.table, sol.counts, sol.case
        has1 = any(isinstance(c, CaseI) for c in tab.special_cases)
        has2 = any(isinstance(c, CaseII) for c in tab.special_cases)
        all_pos = all(c > 0 for c in sol.P.all_coeffs())
        questions = []

        def add(qid, spec, solution, prompt=None):
            questions.append(self.question(ctx, qid, spec, prompt or t(f"ask.{qid}.prompt"), solution, values))

        def wrong(qid, mid, expected):
            return mistake(mid, expected, t(f"ask.{qid}.mistakes.{mid}"))

        eps_rows = [i for i, r in enumerate(tab.rows) if r.how == "epsilon"]
        if ctx.asked("rhp"):
            ms = []
            if counts.jw:
                ms.append(wrong("rhp", "axis-as-rhp", str(counts.rhp + counts.jw)))
            if eps_rows and tab.signs is not None:
                naive = _naive_epsilon_signs(tab)
                if naive is not None:
                    ms.append(wrong("rhp", "epsilon-sign-ignored", str(_changes(naive))))
                kept = [sg for i, sg in enumerate(tab.signs) if i not in eps_rows]
                ms.append(wrong("rhp", "epsilon-row-ignored", str(_changes(kept))))
            add("rhp", {"type": "integer", "expected": str(counts.rhp), "mistakes": ms}, t.same(f"${counts.rhp}$"))
        if ctx.asked("jw"):
            ms = []
            if has1 and counts.jw == 0:
                ms.append(wrong("jw", "zero-means-axis", "2"))
            if has2 and counts.jw:
                ms.append(wrong("jw", "zero-row-ignored", "0"))
            add("jw", {"type": "integer", "expected": str(counts.jw), "mistakes": ms}, t.same(f"${counts.jw}$"))
        if ctx.asked("lhp"):
            ms = []
            if counts.jw:
                ms.append(wrong("lhp", "axis-as-lhp", str(counts.lhp + counts.jw)))
            add("lhp", {"type": "integer", "expected": str(counts.lhp), "mistakes": ms}, t.same(f"${counts.lhp}$"))
        if ctx.asked("verdict"):
            v = counts.verdict
            ms = []
            if v == "marginal" and has2:
                ms.append(wrong("verdict", "zero-row-stable", "stable"))
            if v == "unstable" and all_pos:
                ms.append(wrong("verdict", "positive-coefficients", "stable"))
            if v == "unstable" and counts.rhp == 0 and counts.jw:
                ms.append(wrong("verdict", "repeated-axis-roots", "marginal"))
            if v == "unstable" and counts.rhp > 0 and counts.jw and counts.jw_simple:
                ms.append(wrong("verdict", "rhp-ignored", "marginal"))
            spec = {"type": "choice", "expected": v, "options": self._options(t, "verdict_options"), "mistakes": ms}
            word = t(f"verdicts.{v}")
            add("verdict", spec, {lang: word[lang].capitalize() + "." for lang in word})
        if ctx.asked("special_case"):
            ms = []
            if case == "II":
                ms.append(wrong("special_case", "zero-row-as-epsilon", "I"))
            if case == "I":
                ms.append(wrong("special_case", "zero-element-as-zero-row", "II"))
            spec = {"type": "choice", "expected": case, "options": self._options(t, "case_options"), "mistakes": ms}
            add("special_case", spec, t(f"ask.special_case.solutions.{case}"))
        if ctx.asked("table"):
            compare = ctx.exercise.setup.get("table_compare", "rows")
            expected = table_expected(tab)
            spec = {"type": "table", "expected": expected, "compare": compare}
            if tab.has_epsilon:
                spec["names"] = ["epsilon"]
            ms = []
            # the notes' handling of a one-element row of zeros: epsilon instead of A'(s)
            for i, r in enumerate(tab.rows):
                if r.how == "auxiliary-derivative" and r.power == 1 and i + 1 < len(tab.rows) and len(tab.rows[i - 1].entries) >= 2:
                    rows = [list(row) for row in expected[:i]] + [["epsilon"], [fmt(tab.rows[i - 1].entries[1])]]
                    ms.append(wrong("table", "zero-row-as-epsilon", rows))
                    spec["names"] = ["epsilon"]
                    break
            if ms:
                spec["mistakes"] = ms
            add("table", spec, t.same(table_solution(tab)),
                t("ask.table.prompt_signs" if compare == "signs" else "ask.table.prompt"))
        return questions

    @staticmethod
    def _options(t, section: str) -> list:
        return [{"id": oid, "label": t(f"{section}.{oid}")} for oid in t.catalogue.section(section)]

    def tables(self, ctx, sol) -> tuple:
        if ctx.asked("table"):
            return (blank_table(ctx.languages, sol.table, coefficients=not ctx.asked("char_poly")),)
        return ()

    # ------------------------------------------------------------------ explain

    def figures(self, ctx, sol) -> list:
        t = self.texts(ctx)
        if isinstance(sol, PolynomialSolution):
            counts = sol.counts
            return [roots_figure("roots", _roots_float(sol.poly), [],
                                 t("figures.roots", poly=latex_poly(sol.poly), rhp=counts.rhp, jw=counts.jw,
                                   lhp=counts.lhp))]
        figures = []
        zeros_expr = sol.zeros
        has_zeros = zeros_expr is not None and Poly(zeros_expr, S).degree() > 0
        if sol.spans:
            K0 = _sample_gain(sol.spans)
            zeros = _roots_float(zeros_expr) if has_zeros else []
            figures.append(roots_figure("pz", _roots_float(sol.poly, at=K0), zeros, t("figures.pz", K=latex(K0))))
        if sol.Kstar is not None:
            zeros = _roots_float(zeros_expr) if has_zeros else []
            figures.append(roots_figure("pz_critical", _roots_float(sol.poly, at=sol.Kstar), zeros,
                                        t("figures.pz_critical", K=latex(sol.Kstar), w=latex(sol.omega))))
        return figures

    def explain(self, ctx, sol, figures: dict) -> list:
        if isinstance(sol, PolynomialSolution):
            return self._explain_polynomial(ctx, sol)
        t = self.texts(ctx)
        res, poly, spans, tab = sol.res, sol.poly, sol.spans, sol.table
        steps = []
        if sol.g is not None:
            loop = _loop_latex(sol.g, sol.h)
            body = t.same(f"$$1 + {loop} = 0 \\quad\\Longrightarrow\\quad {latex_poly(poly)} = 0$$")
        else:
            body = t.same(f"$${latex_poly(poly)} = 0$$")
        steps.append(Step(title=t("explain.equation.title"), body=body))
        pc = sol.positive
        condition = t.each(lambda lang: latex_condition(pc, "K", lang)) if pc else "K \\in \\emptyset"
        steps.append(Step(title=t("explain.necessary.title"), body=t("explain.necessary.body", condition=condition)))
        steps.append(Step(title=t("explain.table_in_K.title"), body=t("explain.table_in_K.body"),
                          table=table_view(ctx.languages, tab)))
        conds = lti.tidy_conditions(tab.first_column)
        first = ",\\ ".join(entry(e)[1] for e in tab.first_column)
        if conds:
            body = t("explain.conditions.body", first=first, conditions=",\\quad ".join(latex(c) for c in conds))
        else:
            body = t("explain.conditions.body_none", first=first)
        steps.append(Step(title=t("explain.conditions.title"), body=body))
        steps += self._degree_drop_steps(t, sol)
        excluded = [c for c in res.critical
                    if c.boundary and not c.in_set and any(sp.lo == c.K for sp in spans) and any(sp.hi == c.K for sp in spans)]
        if spans:
            extra = ""
            if excluded:
                extra = t("explain.range.excluded", points=", ".join(f"$K = {latex(simple(c.K))}$" for c in excluded))
            body = t("explain.range.stable_iff", condition=t.each(lambda lang: latex_condition(spans, "K", lang)),
                     excluded=extra)
        else:
            body = t("explain.range.never")
        steps.append(Step(title=t("explain.range.title"), body=body))
        if sol.crit is not None and sol.Kstar is not None:
            w, k = latex(sol.omega), latex(sol.Kstar)
            if sol.aux is not None:
                apow, A = sol.aux
                body = t("explain.critical.auxiliary", K=k, row=apow - 1, arow=apow, A=latex_poly(A), w=w)
            else:
                body = t("explain.critical.roots", K=k, w=w)
            steps.append(Step(title=t("explain.critical.title"), body=body, figure="pz_critical"))
        if spans:
            steps.append(Step(title=t("explain.picture.title"),
                              body=t("explain.picture.body", K=latex(_sample_gain(spans))), figure="pz"))
        return steps

    @staticmethod
    def _degree_drop_steps(t, sol: GainSolution) -> list:
        """One step per gain at which the leading coefficient vanishes: the table in K divides by
        that coefficient, so the point is decided on its own (the polynomial of lower degree)."""
        steps = []
        lead_power = Poly(sol.poly, S).degree()
        for d in sol.res.degree_drops:
            k = latex(simple(d.K))
            what = "constant" if d.degree == 0 else "stable" if d.stable else "unstable"
            body = t("explain.degree_drop.body", K=k, n=lead_power, m=d.degree, poly=latex_poly(sympy.expand(d.poly)),
                     verdict=t(f"explain.degree_drop.{what}", K=k))
            steps.append(Step(title=t("explain.degree_drop.title"), body=body))
        return steps

    def _explain_polynomial(self, ctx, sol: PolynomialSolution) -> list:
        t = self.texts(ctx)
        tab, counts = sol.table, sol.counts
        steps = []
        coeffs = sol.P.all_coeffs()
        eq = latex_poly(sol.poly)
        if tab.origin_multiplicity:
            body = t("explain.polynomial.origin", equation=eq, k=tab.origin_multiplicity,
                     reduced=latex_poly(tab.reduced.as_expr()))
        elif all(c > 0 for c in coeffs) and len(coeffs) == sol.P.degree() + 1:
            body = t("explain.polynomial.positive", equation=eq)
        else:
            body = t("explain.polynomial.not_positive", equation=eq)
        steps.append(Step(title=t("explain.polynomial.title"), body=body))
        notes = []
        for c in tab.special_cases:
            if isinstance(c, CaseI):
                notes.append(t("explain.table.case_I", power=c.power))
                notes += _times_s_plus_a(t, sol)
            elif isinstance(c, CaseII):
                roots = ""
                if c.roots:
                    roots = ",\\ ".join(root_latex(r) for r, m in c.roots for _ in range(m))
                notes.append(t("explain.table.case_II", power=c.power, A=latex_poly(c.aux), dA=latex_poly(c.derivative),
                               roots=roots, limit=t("explain.table.in_limit") if c.in_limit else ""))
        if notes:
            body = {lang: " ".join(n[lang] for n in notes) for lang in ctx.languages}
        else:
            body = t("explain.table.regular")
        steps.append(Step(title=t("explain.table.title"), body=body, table=table_view(ctx.languages, tab)))
        signs = " ".join("+" if x > 0 else "-" for x in tab.signs)
        first = ",\\ ".join(latex(e) for e in tab.first_column)
        lim = " ($\\varepsilon \\to 0^+$)" if tab.has_epsilon else ""
        steps.append(Step(title=t("explain.first_column.title"),
                          body=t("explain.first_column.body", first=first, limit=lim, signs=signs,
                                 changes=tab.sign_changes)))
        if counts.verdict in ("stable", "marginal"):
            why = counts.verdict
        else:
            why = "rhp" if counts.rhp else "repeated"

        def roots(n):
            return t("words.root" if n == 1 else "words.roots", n=n)

        body = t("explain.conclusion.body", rhp=roots(counts.rhp), jw=roots(counts.jw), lhp=roots(counts.lhp),
                 verdict=t(f"verdicts.{counts.verdict}"), why=t(f"explain.conclusion.why.{why}"))
        steps.append(Step(title=t("explain.conclusion.title"), body=body, figure="roots"))
        return steps


KIND = Routh()
