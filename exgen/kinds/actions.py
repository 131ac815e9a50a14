"""Kind ``actions``: the effect of P, PI, PD and PID actions on a second-order plant.

Course notes ("Efeito das ações de controle no desempenho do sistema"): on
P(s) = 1/(s^2 + 2 zeta wn s + wn^2) the PI and PID raise the type and the order and add one or
two zeros; the ramp error is e_ss = wn^2/K_I. On P(s) = 1/(s^2 + s) the PD keeps type and
order and gives e_ss = 1/K_v = 1/K_P to a unit ramp.

Setup:

- ``controller``: P, PI, PD or PID (K = K_P, K_P + K_I/s, K_P + K_D s, K_P + K_I/s + K_D s);
- ``plant``: b/(s^2 + a1 s + a0) (any scaling), in the parameters and possibly the symbols
  ``zeta`` and ``omega_n`` (the notes' symbolic plant ``1/(s^2 + 2 zeta omega_n s + omega_n^2)``);
- ``KP``, ``KI``, ``KD``: the gains (numbers or expressions in the parameters); a gain not given
  stays the symbol K_P, K_I, K_D (a symbolic variant, as in the notes);
- ``rtol`` (optional, default 1e-3): tolerance of numeric answers.

Filter ``stable_nominal: true``: a numeric closed loop must be stable (decided exactly); with
symbolic gains or plant the values assume the loop is stable (the Routh conditions are shown).
A symbolic loop that no value of the symbols stabilises (engine verdict 'never-stable') has no
steady state: a draw that asks one is rejected (``never_stable``), otherwise the worked solution
says the loop is not stable for any value. A ramp or step error that is infinite with a sign
that depends on the symbols has no single key: the draw is rejected (``sign_depends``).

Every variant is checked with python-control (``exgen.oracle``): closed-loop poles or
characteristic polynomial, zeros, system type, K_v and the steady-state errors (at sample values
of the symbols for a symbolic variant). Texts: actions.yaml.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy
from sympy import Rational, Symbol

from exgen.engine import controllers, design, lti
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import nice_horizon, pz_figure, simulate, step_figure
from exgen.kinds.kit.mistakes import Candidates, gain_aliases, same_expr, same_list, same_number, same_plain
from exgen.kinds.kit.notation import approx_tex, display, fmt, tex, tf_tex
from exgen.kinds.kit.numeric import close, cnum, ffloat, float_coeffs, match_roots, rational, tf_value
from exgen.kinds.kit.setup import STABLE_NOMINAL, bank_error, check_asked, controller_schema, controller_setup, filters_schema
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import OracleCheck, Step

S = Symbol("s")
KP, KI, KD = (controllers.GAIN_SYMBOLS[k] for k in ("KP", "KI", "KD"))
ZETA, WN = Symbol("zeta"), Symbol("omega_n")
GAIN_VARS = ["K_P", "K_I", "K_D"]
PLANT_VARS = ["s", "zeta", "omega_n"]

_EXPR = {"type": ["string", "number"], "x-variables": GAIN_VARS,
         "x-expected": "a number or an expression in the parameters (K_P, K_I, K_D stay symbols)"}

_SAMPLES = (
    {ZETA: Rational(1, 2), WN: Rational(2), KP: Rational(3), KI: Rational(2), KD: Rational(1)},
    {ZETA: Rational(7, 10), WN: Rational(3), KP: Rational(10), KI: Rational(1), KD: Rational(2)},
    {ZETA: Rational(3, 5), WN: Rational(1), KP: Rational(4), KI: Rational(1, 2), KD: Rational(3)},
)

_PLANT_ORDER = 2


@dataclass(frozen=True)
class Solution:
    """A controller on the plant, exactly: the forward path, the closed loop and its errors."""

    kind: str  # P, PI, PD or PID
    rtol: float
    plant: sympy.Expr  # as the bank wrote it; pc: its b, a1, a0
    pc: design.PlantCoefficients
    kp: sympy.Expr
    ki: sympy.Expr
    kd: sympy.Expr
    knum: sympy.Expr  # the numerator of K(s)
    K: Any  # exgen.engine.lti.TF: the controller, the plant, the forward path, the closed loop
    P: Any
    G: Any
    T: Any
    delta: Any  # the characteristic polynomial (Poly)
    order: int
    type: int
    stability: Any  # exgen.engine.lti.Stability of delta
    added: int  # zeros added by the controller
    zeros: list | None  # exactly, for a numeric controller
    ramp: Any  # exgen.engine.lti.EssResult for the unit ramp and step, when asked
    step: Any
    symbolic: bool
    names: list  # the free names of the answers (s and the symbols)
    aliases: dict


def _gain(ctx, key: str):
    if key not in ctx.exercise.setup:
        return controllers.GAIN_SYMBOLS[key]
    v = sympy.sympify(ctx.expr(key, variables=tuple(GAIN_VARS)))
    if v.has(S):
        raise bank_error(ctx, f"setup.{key}", "a gain must not depend on s")
    return v


def _numeric_sample(symbols, kind, b, a1, a0, kp, ki, kd, stable=True):
    """Values of the symbols at which the loop is stable (exact test), for the numeric check;
    with ``stable`` false (a loop no value stabilises) the first sample."""
    if not stable:
        return {x: _SAMPLES[0].get(x, Rational(3, 2)) for x in symbols}
    for sample in _SAMPLES:
        sub = {x: sample.get(x, Rational(3, 2)) for x in symbols}
        vals = [sympy.sympify(v).xreplace(sub) for v in (b, a1, a0, kp, ki, kd)]
        nb, na1, na0, nkp, nki, nkd = vals
        kn, kd_ = controllers.fraction(kind, nkp, nki, nkd)
        G = lti.forward_path(rational(kn, kd_), rational(nb, S**2 + na1 * S + na0))
        try:
            if lti.stability(lti.closed_loop(G).delta).stable:
                return sub
        except UserError:
            continue
    return None


def _same_value(exact, num) -> bool:
    """An exact value (possibly infinite, or None) against python-control's float."""
    if exact is None or num is None:
        return exact is None and num is None
    e = sympy.sympify(exact)
    if e in (sympy.oo, -sympy.oo):
        return math.isinf(num) and (num > 0) == (e == sympy.oo)
    if math.isinf(num):
        return False
    return close(cnum(e).real, float(num), 1e-6, 1e-9)


class Actions(Kind):
    NAME = "actions"
    TEXTS = Catalogue.beside(__file__)
    SETUP_SCHEMA = controller_schema(
        plant={"type": "string", "x-variables": PLANT_VARS, "x-expected": "the plant b/(s^2 + a1 s + a0) as text"},
        gain=_EXPR)
    FILTERS_SCHEMA = filters_schema(STABLE_NOMINAL)

    # ------------------------------------------------------------------ solve

    def solve(self, ctx) -> Solution:
        kind, rtol, plant = controller_setup(ctx, PLANT_VARS)
        uses = controllers.GAINS[kind]
        try:
            pc = design.plant_coefficients(plant)
        except UserError as exc:
            raise bank_error(ctx, "setup.plant", exc.message) from None
        b, a1, a0 = pc.b, pc.a1, pc.a0
        kp = _gain(ctx, "KP")
        ki = _gain(ctx, "KI") if "KI" in uses else sympy.Integer(0)
        kd = _gain(ctx, "KD") if "KD" in uses else sympy.Integer(0)
        knum, kden = controllers.fraction(kind, kp, ki, kd)
        K = rational(knum, kden)
        P = rational(b, S**2 + a1 * S + a0)
        symbols = set().union(*(sympy.sympify(x).free_symbols for x in (b, a1, a0, kp, ki, kd)))
        symbolic = bool(symbols)
        for x, name in ((kp, "KP"), (ki, "KI"), (kd, "KD")):
            if name in uses and not x.free_symbols and x == 0:
                raise bank_error(ctx, f"setup.{name}", "the gain must not be zero (use another controller)")

        # ---- exact engine
        knum_poly = sympy.Poly(knum, S)  # built once (a Poly is immutable)
        common = sympy.gcd(knum_poly, P.den) if not symbolic else sympy.Integer(1)
        if not symbolic and sympy.Poly(common, S).degree() > 0:
            raise Reject("cancellation", f"a zero of K(s) cancels a pole of P(s): {sympy.factor(common.as_expr())}")
        G = lti.forward_path(K, P)
        loop = lti.closed_loop(G)
        delta = loop.delta
        typ = lti.system_type(G)
        st = lti.stability(delta)
        if st.stable is False:
            if ctx.exercise.filters.get("stable_nominal") or ctx.asked("ess_ramp") or ctx.asked("ess_step"):
                if st.verdict == "never-stable":  # no steady state to ask, for any value of the symbols
                    raise Reject("never_stable", lti.never_stable_why(st)["en"])
                raise Reject("stable_nominal", f"closed loop {st.verdict}")
        added = knum_poly.degree()
        zeros_exact = None
        if not symbolic:
            zeros_exact = sympy.roots(knum_poly, multiple=True)
            if len(zeros_exact) != added:
                raise Reject("zeros", "zeros of K(s) not found exactly")
        ramp = lti.ess(G, input="ramp") if ctx.asked("ess_ramp") else None
        step = lti.ess(G, input="step") if ctx.asked("ess_step") else None
        for res in (ramp, step):
            if res is not None and res.e_ss is None:
                reason = res.reasons.get("e_ss")
                if reason is not None and reason.code == "sign-depends":  # +oo or -oo: no single key
                    raise Reject("sign_depends", reason.en)
                raise Reject("stable_nominal", "no steady state")

        available = dict.fromkeys(self.QUESTIONS)
        if symbolic and kind == "PID":
            available.pop("zeros")
        check_asked(ctx, available, f"the controller is {kind}" + (" with symbolic gains" if symbolic else ""))
        names = sorted({x.name for x in symbols} | {"s"})
        aliases = dict(gain_aliases("K_P", "K_I", "K_D"), wn="omega_n", w_n="omega_n")
        return Solution(
            kind=kind, rtol=rtol, plant=plant, pc=pc, kp=kp, ki=ki, kd=kd, knum=knum,
            K=K, P=P, G=G, T=loop.Y_R, delta=delta, order=delta.degree(), type=typ,
            stability=st, added=added, zeros=zeros_exact, ramp=ramp, step=step, symbolic=symbolic,
            names=names, aliases={k: v for k, v in aliases.items() if v in names},
        )

    # ------------------------------------------------------------------ verify

    def verify(self, ctx, sol: Solution) -> list[OracleCheck]:
        if not ctx.control_oracles:
            return []
        from exgen import oracle

        params = (sol.pc.b, sol.pc.a1, sol.pc.a0, sol.kp, sol.ki, sol.kd)
        symbols = sorted(set().union(*(sympy.sympify(x).free_symbols for x in params)), key=lambda x: x.name)
        if symbols:
            sub = _numeric_sample(symbols, sol.kind, *params, stable=sol.stability.verdict != "never-stable")
            if sub is None:  # pragma: no cover - the samples make the notes' loops stable
                raise OracleDisagreement("no stable sample of the symbolic loop to check numerically")
        else:
            sub = {}
        nb, na1, na0, nkp, nki, nkd = (sympy.sympify(v).xreplace(sub) for v in params)
        Gn = sol.G.expr.xreplace(sub)
        Tn = sol.T if not sub else sol.T.expr.xreplace(sub)  # numeric: T itself, not its expression re-read
        dn = sympy.Poly(sol.delta.as_expr().xreplace(sub), S)
        detail = []
        if sol.kind in ("P", "PD"):
            res = oracle.oracle_pd_loop(ffloat(nb), ffloat(na1), ffloat(na0), ffloat(nkp), ffloat(nkd))
            exact_poles = sympy.roots(dn, multiple=True)
            if len(exact_poles) != dn.degree():  # pragma: no cover - P and PD loops are of order 2
                raise OracleDisagreement(f"no exact roots for {dn.as_expr()}")
            if len(res["poles"]) != dn.degree() or not match_roots(exact_poles, res["poles"], 1e-6):
                raise OracleDisagreement(f"closed-loop poles: exact roots of {dn.as_expr()}, python-control {res['poles']}")
            if not close(tf_value(Tn, 0.3 + 0.7j), res["T(s0)"], 1e-8):
                raise OracleDisagreement("closed-loop T(0.3+0.7j) differs from python-control")
            detail.append("poles and T(0.3+0.7j) (feedback)")
        else:
            # the ramp error is checked below with oracle_ess
            res = oracle.oracle_pid(nb, na1, na0, nkp, nki, nkd, errors=False)
            monic = [cnum(c).real / cnum(dn.LC()).real for c in dn.all_coeffs()]
            if len(monic) != len(res["char"]) or not all(close(x, y, 1e-8, 1e-10) for x, y in zip(monic, res["char"])):
                raise OracleDisagreement(f"closed-loop denominator: exact {monic}, python-control {res['char']}")
            detail.append("characteristic polynomial (feedback)")
        if sub:
            num, den = sympy.fraction(sympy.together(Gn))
            num, den = sympy.Poly(num, S), sympy.Poly(den, S)
        else:  # G in lowest terms: the coefficients together(G.expr) has, without re-reading it
            num, den = sol.G.num, sol.G.den
        exact_blocks = tuple([Fraction(int(c.p), int(c.q)) for c in x.all_coeffs()] for x in (num, den))
        o = oracle.oracle_ess(exact_blocks, None, None, "ramp", outputs=False)
        if o.get("ill_posed"):
            raise OracleDisagreement("python-control finds the loop ill-posed")
        if o["type"] != sol.type:
            raise OracleDisagreement(f"system type: exact {sol.type}, python-control {o['type']}")
        if sol.stability.verdict == "never-stable" and o["verdict"] == "stable":
            raise OracleDisagreement(f"the loop is stable at {sub}, exact: stable for no value")
        if o["verdict"] == "stable":
            ex = sol.ramp if (not symbols and sol.ramp is not None) else lti.ess(Gn, input="ramp")
            if not _same_value(ex.Kv, o["Kv"]) or not _same_value(ex.e_ss, o["e_ss"]) or not _same_value(ex.Kp, o["Kp"]):
                raise OracleDisagreement(f"Kp, Kv, ramp e_ss: exact {ex.Kp}, {ex.Kv}, {ex.e_ss}; "
                                         f"python-control {o['Kp']}, {o['Kv']}, {o['e_ss']}")
            detail.append("type, Kp, Kv and the ramp error (dcgain)")
        else:
            detail.append("type (dcgain)")
        import numpy as np

        kn = sympy.Poly(sympy.sympify(sol.knum).xreplace(sub), S)
        if kn.degree() > 0:
            nz = np.roots([cnum(c).real for c in kn.all_coeffs()])
            if sol.zeros is not None and not match_roots(sol.zeros, nz, 1e-6):
                raise OracleDisagreement(f"zeros of K(s): exact {sol.zeros}, numpy {nz}")
        text = "python-control: " + "; ".join(detail)
        if symbols:
            text += " at sample values of " + ", ".join(x.name for x in symbols)
        return [OracleCheck("closed-loop", text)]

    # ------------------------------------------------------------------ ask

    def values(self, ctx, sol: Solution) -> dict:
        t = self.texts(ctx)
        uses = controllers.GAINS[sol.kind]
        gains = (("K_P", sol.kp), ("K_I", sol.ki), ("K_D", sol.kd))
        return {
            "plant": tf_tex(sol.plant), "controller": f"K(s) = {controllers.LATEX[sol.kind]}",
            "controller_name": t(f"controller_names.{sol.kind}"), "action": sol.kind,
            "KP": tex(sol.kp), "KI": tex(sol.ki), "KD": tex(sol.kd),
            "gains": ",\\ ".join(f"{n} = {tex(v)}" for n, v in gains
                                 if n.replace("_", "") in uses and not sympy.sympify(v).free_symbols),
        }

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t = self.texts(ctx)
        kind, (b, a1, a0), kp, ki, kd = sol.kind, (sol.pc.b, sol.pc.a1, sol.pc.a0), sol.kp, sol.ki, sol.kd
        G, T, rtol, symbolic = sol.G, sol.T, sol.rtol, sol.symbolic
        qs = []
        plant_type = lti.system_type(sol.P)

        def spec_of(type_, value, c: Candidates, same):
            integer = type_ == "integer"
            answer = {"type": type_, "expected": str(int(value)) if integer else fmt(value),
                      "mistakes": c.specs(value, same, (lambda v: str(int(v))) if integer else fmt)}
            if type_ in ("tf", "polynomial", "expression"):
                answer["names"] = list(sol.names)
                if sol.aliases:
                    answer["aliases"] = dict(sol.aliases)
                answer["rtol"] = rtol
                if type_ != "expression":
                    answer["variable"] = "s"
            elif type_ == "number":
                answer["rtol"] = rtol
            return answer

        def add(qid, answer, solution, prompt=None):
            qs.append(self.question(ctx, qid, answer, prompt or t(f"ask.{qid}.prompt"), solution, values))

        if ctx.asked("forward"):
            c = Candidates(t, "forward")
            if kind in ("PI", "PID"):
                c.add("missing-integrator", rational(sympy.Poly(sol.knum, S).as_expr() * b, S**2 + a1 * S + a0).expr)
            if kind == "PD":
                c.add("pd-swapped", rational(b * (kp * S + kd), S**2 + a1 * S + a0).expr)
            if kind == "PI":
                c.add("pi-swapped", rational(b * (ki * S + kp), S * (S**2 + a1 * S + a0)).expr)
            c.add("closed-instead-of-forward", T.expr)
            add("forward", spec_of("tf", G.expr, c, same_expr(rtol)), t.same(f"$G(s) = {tex(display(G))}$"))

        if ctx.asked("closed_loop"):
            c = Candidates(t, "closed_loop")
            c.add("open-loop", G.expr)
            c.add("positive-feedback", rational(G.num.as_expr() * 1, (G.den - G.num).as_expr()).expr)
            c.add("error-tf", rational(G.den.as_expr(), (G.den + G.num).as_expr()).expr)
            add("closed_loop", spec_of("tf", T.expr, c, same_expr(rtol)), t.same(f"$T(s) = {tex(display(T))}$"))

        if ctx.asked("characteristic"):
            dexpr = sol.delta.as_expr()
            c = Candidates(t, "characteristic")
            c.add("open-loop-denominator", G.den.as_expr())
            c.add("char-sign", (G.den - G.num).as_expr())
            add("characteristic", spec_of("polynomial", dexpr, c, same_expr(rtol)), t.same(f"${tex(dexpr)} = 0$"))

        if ctx.asked("order"):
            c = Candidates(t, "order")
            if kind in ("PI", "PID"):
                c.add("order-unchanged", _PLANT_ORDER, kind=kind)
            if kind == "PID":
                c.add("pid-order-plus-two", _PLANT_ORDER + 2)
            if kind == "PD":
                c.add("pd-order-plus-one", _PLANT_ORDER + 1)
            add("order", spec_of("integer", sympy.Integer(sol.order), c, same_plain),
                t("ask.order.solution", order=sol.order))

        if ctx.asked("type"):
            c = Candidates(t, "type")
            if kind in ("PI", "PID"):
                c.add("type-unchanged", plant_type)
            else:
                c.add("type-plus-one", plant_type + 1, kind=kind)
            add("type", spec_of("integer", sympy.Integer(sol.type), c, same_plain), t("ask.type.solution", type=sol.type))

        if ctx.asked("zeros"):
            c = Candidates(t, "zeros")
            if symbolic:
                if kind == "PI":
                    z, inv = -ki / kp, -kp / ki
                elif kind == "PD":
                    z, inv = -kp / kd, -kd / kp
                else:  # P: no zero; asked -> bank error
                    raise UserError(f"exercise '{ctx.exercise.id}': a P controller adds no zero; ask zero_count",
                                    ctx.exercise.locations.get("questions.zeros"))
                c.add("zero-inverted", inv)
                c.add("zero-sign", -z)
                add("zeros", spec_of("expression", z, c, same_expr(rtol)), t.same(f"$s = {tex(z)}$"),
                    t("ask.zeros.prompt_symbolic"))
            else:
                zeros = sol.zeros
                knum_poly = sympy.Poly(controllers.fraction(kind, kp, ki, kd)[0], S)
                if knum_poly.degree() >= 1:
                    rev = sympy.Poly(list(reversed(knum_poly.all_coeffs())), S)
                    if rev.degree() == knum_poly.degree():
                        c.add("zeros-inverted", sympy.roots(rev, multiple=True),
                              text=f"ask.zeros.mistakes.zeros-inverted.{kind}")
                answer = {"type": "list", "expected": ", ".join(fmt(z) for z in zeros) if zeros else "none",
                          "rtol": rtol, "mistakes": c.specs(zeros, same_list(rtol), lambda v: ", ".join(fmt(z) for z in v))}
                if not zeros:
                    answer["expected"] = "[]"
                if zeros:
                    solution = t.each(lambda lang: "$s = " + ",\\ ".join(approx_tex(z, lang) for z in zeros) + "$")
                else:
                    solution = t("ask.zeros.solution_none")
                add("zeros", answer, solution)

        if ctx.asked("zero_count"):
            c = Candidates(t, "zero_count")
            if kind == "PID":
                c.add("pid-one-zero", 1)
            if kind in ("PI", "PD"):
                c.add("no-zero", 0, kind=kind)
            add("zero_count", spec_of("integer", sympy.Integer(sol.added), c, same_plain),
                t("ask.zero_count.solution", count=sol.added))

        if ctx.asked("ess_ramp"):
            ramp = sol.ramp
            e, Kv = ramp.e_ss, ramp.Kv
            c = Candidates(t, "ess_ramp")
            if kind in ("PI", "PID"):
                c.add("without-wn2", 1 / ki)
                c.add("ramp-error-zero", sympy.Integer(0))
            if kind in ("P", "PD") and sol.type == 1:
                c.add("ramp-kd", a1 / (b * kd) if kind == "PD" else None)
            if Kv not in (sympy.oo, 0) and Kv is not None:
                c.add("ramp-1-over-1-plus-kv", 1 / (1 + Kv))
                c.add("ramp-kv", Kv)
            if e == sympy.oo and ramp.Kp not in (sympy.oo, 0):
                c.add("ramp-finite-type0", 1 / (1 + ramp.Kp))
            type_ = "expression" if symbolic else "number"
            same = same_expr(rtol) if symbolic else same_number(rtol)
            if symbolic and e in (sympy.oo, -sympy.oo):
                type_, same = "number", same_number(rtol)
            answer = spec_of(type_, e, c, same)
            if type_ == "number":
                answer.pop("names", None)
            solution = t("ask.ess_ramp.solution", Kv=tex(Kv), e=t.each(lambda lang: approx_tex(e, lang)))
            add("ess_ramp", answer, solution, t("ask.ess_ramp.prompt_symbolic" if symbolic else "ask.ess_ramp.prompt"))

        if ctx.asked("ess_step"):
            step = sol.step
            e, Kp = step.e_ss, step.Kp
            c = Candidates(t, "ess_step")
            if kind in ("PI", "PID"):
                if Kp == sympy.oo and plant_type == 0:
                    Kp_plant = b * kp / a0 if a0 != 0 else None
                    c.add("integrator-ignored", 1 / (1 + Kp_plant) if Kp_plant is not None else None)
            if Kp not in (sympy.oo, 0) and Kp is not None:
                c.add("step-1-over-kp", 1 / Kp)
            type_ = "expression" if symbolic else "number"
            same = same_expr(rtol) if symbolic else same_number(rtol)
            solution = t("ask.ess_step.solution", Kp=tex(Kp), e=t.each(lambda lang: approx_tex(e, lang)))
            add("ess_step", spec_of(type_, e, c, same), solution,
                t("ask.ess_step.prompt_symbolic" if symbolic else "ask.ess_step.prompt"))
        return qs

    # ------------------------------------------------------------------ explain

    def figures(self, ctx, sol: Solution) -> list:
        import numpy as np

        t = self.texts(ctx)
        figures = []
        if sol.ramp is not None and not sol.symbolic and sol.stability.stable:
            e = sol.ramp.e_ss
            T = sol.T
            d = float_coeffs(T.den)
            slow = min((-r.real for r in np.roots(d) if r.real < 0), default=1.0)
            t_set = 5.0 / slow
            t_end = t_set
            if e not in (sympy.oo, -sympy.oo):
                t_end = max(t_set, min(4 * t_set, 8 * cnum(e).real))
            t_end = nice_horizon(min(max(t_end, 1.0), 100.0))
            mark = None
            if e not in (sympy.oo, -sympy.oo) and e != 0:  # an error to mark (none for type 0 or 2)
                tt = np.linspace(0.0, t_end, 241)
                y = simulate(float_coeffs(T.num), d, tt, "ramp")
                mark = {"t": round(float(tt[-1]), 6), "y0": round(float(y[-1]), 6), "y1": round(float(tt[-1]), 6),
                        "label": t.same("$e_{ss}$")}
            figures.append(step_figure(
                "ramp", [(T, t.same("$y(t)$"), None)], t("figures.ramp"),
                horizon=t_end, mark=mark, kind_input="ramp",
                extra=[(lambda x: x, t.same("$r(t) = t$"), "dashed")],
            ))
        if not sol.symbolic:
            poles = np.roots(float_coeffs(sol.T.den))
            zs = np.roots(float_coeffs(sol.T.num)) if sol.T.num.degree() > 0 else []
            figures.append(pz_figure("pz", [complex(p) for p in poles], [complex(z) for z in zs], t("figures.pz")))
        return figures

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        steps = [Step(
            title=t("explain.forward.title"),
            body=t.same(f"$$K(s) = {controllers.LATEX[sol.kind]} = {tex(display(sol.K))}, \\qquad "
                        f"G(s) = K(s)P(s) = {tex(display(sol.G))}$$"),
        )]
        steps.append(Step(title=t("explain.closed_loop.title"),
                          body=t("explain.closed_loop.body", T=tex(display(sol.T)), delta=tex(sol.delta.as_expr()),
                                 order=sol.order)))
        if sol.stability.verdict == "never-stable":
            steps.append(Step(title=t("explain.never_stable.title"),
                              body=t("explain.never_stable.body", why=lti.never_stable_why(sol.stability))))
        added = sol.added
        plural = "s" if added > 1 else ""
        if added == 0:
            zeros = t("explain.type_zeros.no_zero")
        elif sol.zeros is not None:
            at = t.each(lambda lang: ",\\ ".join(approx_tex(z, lang) for z in sol.zeros))
            zeros = t("explain.type_zeros.zeros_at", added=added, plural=plural, zeros=at)
        else:
            zeros = t("explain.type_zeros.zeros_of", added=added, plural=plural,
                      roots_of=tex(sympy.sympify(sol.knum)) + " = 0")
        steps.append(Step(title=t("explain.type_zeros.title"),
                          body=t("explain.type_zeros.body", type=sol.type, type_plural="s" if sol.type != 1 else "",
                                 zeros=zeros)))
        if sol.ramp is not None:
            st = sol.stability
            condition = ""
            if st.stable is None and st.conditions:
                condition = t("explain.ramp.assuming_stable", conditions=",\\ ".join(tex(c) for c in st.conditions))
            e = sol.ramp.e_ss
            body = t("explain.ramp.body", Kv=tex(sol.ramp.Kv), condition=condition,
                     e=t.each(lambda lang: approx_tex(e, lang)))
            steps.append(Step(title=t("explain.ramp.title"), body=body, figure="ramp" if "ramp" in figures else None))
        if "pz" in figures:
            steps.append(Step(title=t("explain.poles.title"), body=t("explain.poles.body"), figure="pz"))
        return steps


KIND = Actions()
