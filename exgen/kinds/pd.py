"""Kind ``pd``: PD design for a second-order plant b/(s^2 + a1 s + a0) (course notes: 1/(s^2 + s)).

K(s) = K_P + K_D s in unity feedback gives

    T(s) = b (K_P + K_D s) / (s^2 + (a1 + b K_D) s + (a0 + b K_P)),

and matching the denominator with s^2 + 2 zeta wn s + wn^2 gives the unique design
K_P = (wn^2 - a0)/b, K_D = (2 zeta wn - a1)/b (notes: K_P = wn^2, K_D = 2 zeta wn - 1), a
closed-loop zero at -K_P/K_D and T = beta Tm + s alpha Tm with alpha = b K_D / wn^2 (notes:
alpha = (2 zeta wn - 1)/wn^2, beta = 1).

Setup (``given`` says what the statement gives):

- ``plant``: the plant, b/(s^2 + a1 s + a0) (any scaling), with the parameters;
- ``given: zeta_wn`` with ``zeta``, ``wn``; ``given: gains`` with ``KP``, ``KD``;
  ``given: overshoot_peak_time`` with ``overshoot`` (percent) and ``peak_time``;
  ``given: overshoot_settling_time`` with ``overshoot`` (percent) and ``settling_time``
  (2 % criterion, ts = 4/(zeta wn), the course's approximation);
  ``given: symbolic``: zeta and wn stay symbols (the gain formulas of the notes);
- ``rtol`` (optional): the relative tolerance of numeric answers (default 1e-3; 1e-2 when the
  values come from overshoot and a time, which students compute with a calculator).

Filters: ``zeta_range: [lo, hi]`` (inclusive), ``positive_gains`` (default true: K_P > 0 and
K_D > 0; with ``false`` a design that needs a negative gain is kept, and its worked solution
says so with the engine's warning). The closed loop must be stable (always checked).

Every variant is checked with python-control (``exgen.oracle``): closed-loop poles and zero,
zeta and wn read off the poles, T at a test point, and the step-response specs by simulation.
Texts: pd.yaml.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import sympy
from sympy import Rational, Symbol, exp, log, pi, sqrt

from exgen.engine import design
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import pz_figure, step_figure
from exgen.kinds.kit.mistakes import (
    Candidates,
    assign_text,
    gain_aliases,
    same_assign,
    same_expr,
    same_list,
    same_number,
)
from exgen.kinds.kit.notation import approx_tex, fmt, tex, tf_tex
from exgen.kinds.kit.numeric import close, cnum, ffloat, match_roots, rational, tf_value
from exgen.kinds.kit.setup import RTOL, bank_error, check_asked, exact_filter_value, filters_schema, setup_number, setup_schema
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import OracleCheck, Step

S = Symbol("s")
ZETA = Symbol("zeta")
WN = Symbol("omega_n")

MODES = ("zeta_wn", "gains", "overshoot_peak_time", "overshoot_settling_time", "symbolic")

_EXPR = {"type": ["string", "number"], "x-expected": "a number or an expression in the parameters"}

# the questions each mode can ask
_AVAILABLE = {
    "zeta_wn": ("gains", "zero", "alpha", "poles", "characteristic", "closed_loop", "overshoot",
                "peak_time", "settling_time"),
    "gains": ("zeta", "wn", "zero", "alpha", "poles", "characteristic", "closed_loop", "overshoot",
              "peak_time", "settling_time"),
    "overshoot_peak_time": ("zeta", "wn", "gains", "zero", "alpha", "poles", "characteristic",
                            "closed_loop", "settling_time"),
    "overshoot_settling_time": ("zeta", "wn", "gains", "zero", "alpha", "poles", "characteristic",
                                "closed_loop", "peak_time"),
    "symbolic": ("gains", "zero", "alpha", "characteristic", "closed_loop"),
}

_SPECS = ("overshoot", "peak_time", "settling_time")
_SYMBOL_ALIASES = {"wn": "omega_n", "w_n": "omega_n"}


@dataclass(frozen=True)
class Solution:
    """A PD design, exactly: the plant, the gains, the closed loop and its specs."""

    mode: str
    rtol: float
    plant: sympy.Expr  # as the bank wrote it; pc: its b, a1, a0
    pc: design.PlantCoefficients
    kp: sympy.Expr
    kd: sympy.Expr
    zeta: sympy.Expr
    wn: sympy.Expr
    zero: sympy.Expr | None
    alpha: sympy.Expr
    beta: sympy.Expr
    poles: list
    char: sympy.Expr  # the closed-loop characteristic polynomial, monic
    T: Any  # the closed loop (exgen.engine.lti.TF)
    Tm: Any  # the standard second-order system of the same zeta and wn
    spec_given: dict  # "Mp" (percent) and "tp" or "ts", when the statement gives specs
    underdamped: bool
    need_specs: bool  # the step-response specs are checked by simulation
    mp_frac: sympy.Expr | None  # overshoot as a fraction, peak and settling time (when used)
    tp: sympy.Expr | None
    ts: sympy.Expr | None
    warnings: tuple = ()  # the design's Reasons worth a student's attention (a negative gain)

    @property
    def symbolic(self) -> bool:
        return self.mode == "symbolic"


@functools.lru_cache(maxsize=512)
def _specs_to_zeta_wn(mp_percent: sympy.Expr, time_kind: str, time: sympy.Expr):
    """zeta and wn (exact, tidied) from the overshoot in percent and tp or ts (engine formulas)."""
    zeta = design.zeta_from_overshoot(mp_percent, percent=True)
    if time_kind == "tp":
        wn = design.wn_from_peak_time(time, zeta)
    else:
        wn = design.wn_from_settling_time(time, zeta)
    return _tidy(zeta), _tidy(wn)


def _tidy(e: sympy.Expr) -> sympy.Expr:
    """A transcendental constant in a short form (only for the few spec values: cached)."""
    e = sympy.sympify(e)
    if e.is_Rational:
        return e
    t = sympy.simplify(e)
    return t if sympy.count_ops(t) <= sympy.count_ops(e) else e


@functools.lru_cache(maxsize=512)
def _step_specs(zeta: float, wn: float) -> dict:
    from exgen import oracle

    return oracle.oracle_step_specs(zeta, wn, points=601)


def _given(ctx, key: str) -> sympy.Expr:
    v = setup_number(ctx, key)
    if v is None:  # pragma: no cover - the schema requires it
        raise bank_error(ctx, f"setup.{key}", "missing")
    if v.free_symbols:
        raise bank_error(ctx, f"setup.{key}", f"expected a number once the parameters are drawn, got {v}")
    return v


def _tex_or_blank(value) -> str:
    return "" if value is None else tex(value)


class PD(Kind):
    NAME = "pd"
    TEXTS = Catalogue.beside(__file__)
    SETUP_SCHEMA = setup_schema(
        ["plant", "given"],
        {
            "plant": {"type": "string", "x-expected": "the plant b/(s^2 + a1 s + a0) as text"},
            "given": {"enum": list(MODES)},
            "zeta": dict(_EXPR),
            "wn": dict(_EXPR),
            "KP": dict(_EXPR),
            "KD": dict(_EXPR),
            "overshoot": dict(_EXPR, **{"x-expected": "the maximum overshoot in percent"}),
            "peak_time": dict(_EXPR),
            "settling_time": dict(_EXPR),
            "rtol": RTOL,
        },
        allOf=[
            {"if": {"properties": {"given": {"const": "zeta_wn"}}}, "then": {"required": ["zeta", "wn"]}},
            {"if": {"properties": {"given": {"const": "gains"}}}, "then": {"required": ["KP", "KD"]}},
            {"if": {"properties": {"given": {"const": "overshoot_peak_time"}}},
             "then": {"required": ["overshoot", "peak_time"]}},
            {"if": {"properties": {"given": {"const": "overshoot_settling_time"}}},
             "then": {"required": ["overshoot", "settling_time"]}},
        ],
    )
    FILTERS_SCHEMA = filters_schema({
        "zeta_range": {"type": "array", "minItems": 2, "maxItems": 2, "items": {"type": ["string", "number"]},
                       "x-expected": "[low, high], e.g. [\"0.3\", \"0.8\"]"},
        "positive_gains": {"type": "boolean"},
    })

    # ------------------------------------------------------------------ solve

    def solve(self, ctx) -> Solution:
        setup = ctx.exercise.setup
        mode = setup["given"]
        check_asked(ctx, dict.fromkeys(_AVAILABLE[mode]), f"given is {mode}")
        filters = ctx.exercise.filters
        plant = sympy.sympify(ctx.expr("plant"))
        try:
            pc = design.plant_coefficients(plant)
        except UserError as exc:
            raise bank_error(ctx, "setup.plant", exc.message) from None
        b, a1, a0 = pc.b, pc.a1, pc.a0
        if any(x.free_symbols for x in (b, a1, a0)):
            raise bank_error(ctx, "setup.plant", "expected numbers once the parameters are drawn")
        if "rtol" in setup:
            rtol = float(setup["rtol"])
        else:
            rtol = 1e-2 if mode.startswith("overshoot") else 1e-3
        spec_given: dict[str, Any] = {}

        if mode == "symbolic":
            zeta, wn = ZETA, WN
            d = design.pd_design(zeta, wn, b=b, a1=a1, a0=a0, allow_negative=True)
        elif mode == "zeta_wn":
            zeta, wn = _given(ctx, "zeta"), _given(ctx, "wn")
            if not (zeta.is_positive and wn.is_positive):
                raise Reject("stable_nominal", f"zeta = {zeta}, wn = {wn}")
            d = design.pd_design(zeta, wn, b=b, a1=a1, a0=a0, allow_negative=True)
        elif mode == "gains":
            kp, kd = _given(ctx, "KP"), _given(ctx, "KD")
            wn2 = a0 + b * kp
            if not (wn2 > 0) or not (a1 + b * kd > 0):
                raise Reject("stable_nominal", f"K_P = {kp}, K_D = {kd}")
            d = design.pd_from_gains(kp, kd, b=b, a1=a1, a0=a0)
            zeta, wn = d.zeta, d.wn
        else:
            mp = _given(ctx, "overshoot")
            if not (0 < mp < 100):
                raise bank_error(ctx, "setup.overshoot", f"expected a percentage between 0 and 100, got {mp}")
            if mode == "overshoot_peak_time":
                tk, tv = "tp", _given(ctx, "peak_time")
            else:
                tk, tv = "ts", _given(ctx, "settling_time")
            if not tv.is_positive:
                raise bank_error(ctx, f"setup.{'peak_time' if tk == 'tp' else 'settling_time'}",
                                 f"expected a positive time, got {tv}")
            zeta, wn = _specs_to_zeta_wn(mp, tk, tv)
            spec_given = {"Mp": mp, tk: tv}
            d = design.pd_design(zeta, wn, b=b, a1=a1, a0=a0, allow_negative=True)

        kp, kd = d.KP, d.KD
        symbolic = mode == "symbolic"

        # ---- filters
        if not symbolic:
            if filters.get("positive_gains", True) and not (kp.is_positive and kd.is_positive):
                raise Reject("positive_gains", f"K_P = {kp}, K_D = {kd}")
            if "zeta_range" in filters:
                lo, hi = (exact_filter_value(x) for x in filters["zeta_range"])
                if not (lo <= zeta <= hi):
                    raise Reject("zeta_range", f"zeta = {zeta}")
        if ctx.asked("zero") and kd == 0:
            raise Reject("zero", "K_D = 0: no closed-loop zero")
        if not symbolic and kd != 0 and sympy.expand((S**2 + a1 * S + a0).subs(S, -kp / kd)) == 0:
            raise Reject("cancellation", f"the PD zero {-kp / kd} cancels a pole of the plant")
        underdamped = (not symbolic) and bool(zeta < 1)
        for q in _SPECS:
            if ctx.asked(q) and not underdamped:
                raise Reject("underdamped", f"zeta = {zeta} >= 1: no {q}")

        # ---- exact values
        char = sympy.expand(S**2 + (a1 + b * kd) * S + (a0 + b * kp))
        statement_text = " ".join(ctx.exercise.statement.values()) + " ".join(
            t for q in ctx.exercise.questions.values() for t in (q.get("prompt") or {}).values())
        any_spec = any(underdamped and (ctx.asked(q) or bool(spec_given) or q in statement_text) for q in _SPECS)
        return Solution(
            mode=mode, rtol=rtol, plant=plant, pc=pc, kp=kp, kd=kd, zeta=zeta, wn=wn,
            zero=d.zero, alpha=d.alpha, beta=d.beta, poles=list(d.poles), char=char,
            T=rational(b * (kp + kd * S), char), Tm=rational(wn**2, S**2 + 2 * zeta * wn * S + wn**2),
            spec_given=spec_given, underdamped=underdamped,
            need_specs=underdamped and (bool(spec_given) or any(ctx.asked(q) for q in _SPECS)),
            mp_frac=design.overshoot(zeta) if any_spec else None,
            tp=design.peak_time(zeta, wn) if any_spec else None,
            ts=design.settling_time(zeta, wn) if any_spec else None,
            warnings=tuple(w for w in getattr(d, "warnings", ()) if w.code == "negative-gain"),
        )

    # ------------------------------------------------------------------ verify

    def verify(self, ctx, sol: Solution) -> list[OracleCheck]:
        if not ctx.control_oracles:
            return []
        from exgen import oracle

        checks = []
        if sol.symbolic:
            samples = ((Rational(3, 5), Rational(5, 2)), (Rational(9, 10), Rational(4)))
        else:
            samples = ((None, None),)
        for zs, ws in samples:
            sub = {} if zs is None else {ZETA: zs, WN: ws}
            kpn, kdn = (sympy.sympify(x).xreplace(sub) for x in (sol.kp, sol.kd))
            z_n, w_n = sympy.sympify(sol.zeta).xreplace(sub), sympy.sympify(sol.wn).xreplace(sub)
            res = oracle.oracle_pd_loop(ffloat(sol.pc.b), ffloat(sol.pc.a1), ffloat(sol.pc.a0), ffloat(kpn), ffloat(kdn))
            exact_poles = [sympy.sympify(p).xreplace(sub) for p in sol.poles]
            if not match_roots(exact_poles, res["poles"], 1e-6):
                raise OracleDisagreement(f"closed-loop poles: exact {exact_poles}, python-control {res['poles']}")
            if sol.zero is not None:
                zn = sympy.sympify(sol.zero).xreplace(sub)
                if sympy.sympify(kdn) != 0 and not match_roots([zn], res["zeros"], 1e-6):
                    raise OracleDisagreement(f"closed-loop zero: exact {zn}, python-control {res['zeros']}")
            if "zeta" in res:
                if not close(cnum(z_n), complex(res["zeta"]), 1e-6) or not close(cnum(w_n), complex(res["wn"]), 1e-6):
                    raise OracleDisagreement(f"zeta, wn: exact {z_n}, {w_n}; from the poles {res['zeta']}, {res['wn']}")
            Tn = sol.T if not sub else sol.T.expr.xreplace(sub)  # numeric: T itself, not its expression re-read
            if not close(tf_value(Tn, 0.3 + 0.7j), res["T(s0)"], 1e-8):
                raise OracleDisagreement(f"T(0.3+0.7j): exact {tf_value(Tn, 0.3 + 0.7j)}, python-control {res['T(s0)']}")
        checks.append(OracleCheck("closed-loop-poles",
                                  "python-control feedback: poles, zero, zeta, wn and T(0.3+0.7j) agree"
                                  + (" at two sample values of zeta, wn" if sol.symbolic else "")))
        if sol.need_specs:
            mp_frac, tp, ts = sol.mp_frac, sol.tp, sol.ts
            sim = _step_specs(ffloat(sol.zeta), ffloat(sol.wn))
            if not close(ffloat(mp_frac), float(sim["Mp"]), 1e-4, 1e-7):
                raise OracleDisagreement(f"overshoot: exact {mp_frac}, simulated {sim['Mp']}")
            if not close(ffloat(tp), float(sim["tp"]), 1e-3):
                raise OracleDisagreement(f"peak time: exact {tp}, simulated {sim['tp']}")
            if not close(ffloat(ts), 4.0 / float(sim["sigma"]), 1e-9):
                raise OracleDisagreement(f"settling time 4/(zeta wn): exact {ts}, from the poles {4.0 / sim['sigma']}")
            for key, value in sol.spec_given.items():
                mine = {"Mp": 100 * mp_frac, "tp": tp, "ts": ts}[key]
                if not close(cnum(mine), cnum(value), 1e-9):
                    raise OracleDisagreement(f"{key}: given {value}, from the designed zeta and wn {mine}")
            checks.append(OracleCheck("step-specs", "simulated step response of Tm: overshoot and peak time agree; ts = 4/sigma"))
        return checks

    # ------------------------------------------------------------------ ask

    def values(self, ctx, sol: Solution) -> dict:
        given = sol.spec_given
        return {
            "plant": tf_tex(sol.plant), "controller": "K(s) = K_P + K_D s",
            "zeta": tex(sol.zeta), "wn": tex(sol.wn), "KP": tex(sol.kp), "KD": tex(sol.kd),
            "overshoot": _tex_or_blank(given.get("Mp", 100 * sol.mp_frac if sol.mp_frac is not None else None)),
            "peak_time": _tex_or_blank(given.get("tp", sol.tp)),
            "settling_time": _tex_or_blank(given.get("ts", sol.ts)),
            "b": tex(sol.pc.b), "a1": tex(sol.pc.a1), "a0": tex(sol.pc.a0),
        }

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t = self.texts(ctx)
        (b, a1, a0), kp, kd, zeta, wn = (sol.pc.b, sol.pc.a1, sol.pc.a0), sol.kp, sol.kd, sol.zeta, sol.wn
        rtol, symbolic, given = sol.rtol, sol.symbolic, sol.spec_given
        qs = []

        def number(qid, value, c: Candidates, exact_rtol=None):
            """A number (an expression in zeta and omega_n when symbolic) with its mistakes."""
            r = exact_rtol if exact_rtol is not None else rtol
            if symbolic:
                answer = {"type": "expression", "expected": fmt(value), "names": ["zeta", "omega_n"],
                          "aliases": dict(_SYMBOL_ALIASES), "rtol": r, "mistakes": c.specs(value, same_expr(r), fmt)}
            else:
                answer = {"type": "number", "expected": fmt(value), "rtol": r,
                          "mistakes": c.specs(value, same_number(r), fmt)}
            sol_text = t(f"ask.{qid}.solution", value=t.each(lambda lang: approx_tex(value, lang)))
            qs.append(self.question(ctx, qid, answer, t(f"ask.{qid}.prompt"), sol_text, values))

        if ctx.asked("gains"):
            expected = {"K_P": kp, "K_D": kd}
            c = Candidates(t, "gains")
            if a1 != 0:
                c.add("kd-without-a1", {"K_P": kp, "K_D": 2 * zeta * wn / b}, 0.5)
            c.add("kp-not-squared", {"K_P": (wn - a0) / b, "K_D": kd}, 0.5)
            if a0 != 0:
                c.add("kp-without-a0", {"K_P": wn**2 / b, "K_D": kd}, 0.5)
            c.add("notes-formula", {"K_P": wn**2, "K_D": 2 * zeta * wn - 1})
            if b != 1:
                c.add("without-b", {"K_P": wn**2 - a0, "K_D": 2 * zeta * wn - a1})
            c.add("swapped", {"K_P": kd, "K_D": kp})
            answer = {"type": "assignments", "expected": assign_text(expected, ("K_P", "K_D")),
                      "aliases": dict(gain_aliases("K_P", "K_D"), **(_SYMBOL_ALIASES if symbolic else {})),
                      "names": ["K_P", "K_D"] + (["zeta", "omega_n"] if symbolic else []),
                      "rtol": rtol, "partial": {"each": 1.0},
                      "mistakes": c.specs(expected, same_assign(rtol), lambda v: assign_text(v, ("K_P", "K_D")))}
            prompt = t("ask.gains.prompt_symbolic" if symbolic else "ask.gains.prompt")
            sol_text = t("ask.gains.solution", kp=t.each(lambda lang: approx_tex(kp, lang)),
                         kd=t.each(lambda lang: approx_tex(kd, lang)))
            qs.append(self.question(ctx, "gains", answer, prompt, sol_text, values))

        if ctx.asked("zeta"):
            c = Candidates(t, "zeta")
            if sol.mode == "gains":
                c.add("zeta-notes-formula", (1 + kd) / (2 * sqrt(kp)))
                c.add("zeta-without-sqrt", (a1 + b * kd) / (2 * wn**2))
                c.add("zeta-without-2", (a1 + b * kd) / wn)
                if a1 != 0:
                    c.add("zeta-without-a1", b * kd / (2 * wn))
            else:
                mp = given["Mp"] / 100
                l10 = log(mp) / log(10)
                c.add("zeta-log10", -l10 / sqrt(pi**2 + l10**2))
                c.add("zeta-no-sqrt", -log(mp) / pi)
            number("zeta", zeta, c)

        if ctx.asked("wn"):
            c = Candidates(t, "wn")
            if sol.mode == "gains":
                c.add("wn-not-sqrt", a0 + b * kp)
                c.add("wn-notes-formula", sqrt(kp))
            elif sol.mode == "overshoot_peak_time":
                c.add("wn-is-wd", pi / given["tp"])
            else:
                c.add("ts-4-over-wn", 4 / given["ts"])
                c.add("ts-5-percent", 3 / (zeta * given["ts"]))
            number("wn", wn, c)

        if ctx.asked("zero"):
            c = Candidates(t, "zero")
            c.add("zero-inverted", -kd / kp)
            c.add("zero-sign", kp / kd)
            number("zero", sol.zero, c)

        if ctx.asked("alpha"):
            c = Candidates(t, "alpha")
            if a1 != 0:
                c.add("alpha-without-a1", 2 * zeta / wn)
            c.add("alpha-not-normalized", b * kd)
            c.add("alpha-inverted", wn**2 / (b * kd))
            number("alpha", sol.alpha, c)

        if ctx.asked("poles"):
            c = Candidates(t, "poles")
            ol = sympy.roots(sympy.Poly(S**2 + a1 * S + a0, S), multiple=True)
            if len(ol) == 2:
                c.add("open-loop-poles", ol)
            answer = {"type": "list", "expected": ", ".join(fmt(p) for p in sol.poles), "rtol": rtol,
                      "mistakes": c.specs(sol.poles, same_list(rtol), lambda v: ", ".join(fmt(p) for p in v))}
            poles = t.each(lambda lang: ",\\ ".join(approx_tex(p, lang) for p in sol.poles))
            qs.append(self.question(ctx, "poles", answer, t("ask.poles.prompt"), t("ask.poles.solution", poles=poles),
                                    values))

        def in_s(qid, type_, value, c: Candidates):
            """A polynomial or transfer function in s (and zeta, omega_n when symbolic)."""
            answer = {"type": type_, "expected": fmt(value), "variable": "s",
                      "names": ["s"] + (["zeta", "omega_n"] if symbolic else []),
                      "rtol": rtol, "mistakes": c.specs(value, same_expr(rtol), fmt)}
            if symbolic:
                answer["aliases"] = dict(_SYMBOL_ALIASES)
            qs.append(self.question(ctx, qid, answer, t(f"ask.{qid}.prompt"),
                                    t(f"ask.{qid}.solution", value=tex(value)), values))

        if ctx.asked("characteristic"):
            c = Candidates(t, "characteristic")
            c.add("open-loop-denominator", S**2 + a1 * S + a0)
            if b != 1:
                c.add("char-without-b", sympy.expand(S**2 + (a1 + kd) * S + a0 + kp))
            in_s("characteristic", "polynomial", sol.char, c)

        if ctx.asked("closed_loop"):
            c = Candidates(t, "closed_loop")
            c.add("tm-without-zero", sol.Tm.expr)
            c.add("open-loop", rational(b * (kp + kd * S), S**2 + a1 * S + a0).expr)
            c.add("numerator-kp-only", rational(b * kp, sol.char).expr)
            in_s("closed_loop", "tf", sol.T.expr, c)

        if ctx.asked("overshoot"):
            c = Candidates(t, "overshoot")
            c.add("fraction-not-percent", sol.mp_frac)
            c.add("overshoot-wrong-formula", 100 * exp(-pi * zeta))
            number("overshoot", 100 * sol.mp_frac, c, exact_rtol=max(rtol, 1e-3))

        if ctx.asked("peak_time"):
            c = Candidates(t, "peak_time")
            c.add("tp-with-wn", pi / wn)
            number("peak_time", sol.tp, c)

        if ctx.asked("settling_time"):
            c = Candidates(t, "settling_time")
            c.add("ts-4-over-wn", 4 / wn)
            c.add("ts-5-percent", 3 / (zeta * wn))
            number("settling_time", sol.ts, c)
        return qs

    # ------------------------------------------------------------------ explain

    def figures(self, ctx, sol: Solution) -> list:
        if sol.symbolic:
            return []
        t = self.texts(ctx)
        return [
            step_figure("step", [(sol.T, t.same("$T(s)$"), None), (sol.Tm, t.same("$T_m(s)$"), "dashed")],
                        t("figures.step")),
            pz_figure("pz", sol.poles, [sol.zero] if sol.zero is not None else [], t("figures.pz")),
        ]

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        steps = []

        def approx(value):
            return t.each(lambda lang: approx_tex(value, lang))

        if sol.mode.startswith("overshoot"):
            mp = sol.spec_given["Mp"]
            body = t("explain.specs.body_tp" if "tp" in sol.spec_given else "explain.specs.body_ts",
                     mp=tex(mp), mp_fraction=tex(mp / 100), zeta=approx(sol.zeta), wn=approx(sol.wn))
            steps.append(Step(title=t("explain.specs.title"), body=body))
        coefficients = f"b = {tex(sol.pc.b)},\\ a_1 = {tex(sol.pc.a1)},\\ a_0 = {tex(sol.pc.a0)}"
        steps.append(Step(title=t("explain.closed_loop.title"),
                          body=t("explain.closed_loop.body", coefficients=coefficients)))
        if sol.mode == "gains":
            steps.append(Step(title=t("explain.from_gains.title"),
                              body=t("explain.from_gains.body", wn=approx(sol.wn), zeta=approx(sol.zeta))))
        else:
            steps.append(Step(title=t("explain.matching.title"),
                              body=t("explain.matching.body", kp=approx(sol.kp), kd=approx(sol.kd))))
        for warning in sol.warnings:
            steps.append(Step(title=t("explain.negative_gain.title"),
                              body=t("explain.negative_gain.body", why={"pt": warning.pt, "en": warning.en})))
        if sol.zero is not None:
            steps.append(Step(title=t("explain.zero.title"), body=t("explain.zero.body", zero=approx(sol.zero))))
        steps.append(Step(title=t("explain.decomposition.title"),
                          body=t("explain.decomposition.body", alpha=approx(sol.alpha), beta=approx(sol.beta)),
                          figure="step" if "step" in figures else None))
        if "pz" in figures:
            poles = t.each(lambda lang: ",\\ ".join(approx_tex(p, lang) for p in sol.poles))
            if sol.zero is not None:
                body = t("explain.poles.body_zero", poles=poles, zero=approx(sol.zero))
            else:
                body = t("explain.poles.body", poles=poles)
            steps.append(Step(title=t("explain.poles.title"), body=body, figure="pz"))
        return steps


KIND = PD()
