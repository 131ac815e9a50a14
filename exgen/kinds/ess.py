"""Kind `ess`: steady-state error, with sensor dynamics and a prefilter, as in the course notes.

The loop: Y = G/(1 + HG) R, Z = H Y, E = R − Z, and R = F R̂ (F = 1 unless the setup gives it).
Setup: ``G`` (required), optional ``H`` (sensor) and ``F`` (prefilter), ``input`` (step, ramp,
parabola, or a list of them: the first is "the" input of the questions e_ss, y_ss, e_y_ss; or
drawn, ``{by: PARAM, cases: [...]}``, see kit.setup.option).

Questions: the type of H·G, Kp, Kv, Ka, e_ss of E = R − Z (for the input, or for each of the
three unit inputs), whether the loop is stable and whether e(t) settles, the transfer functions
E/R and Y/R, and with a sensor: y_ss and ê_ss = lim (r̂ − y) with F = 1 (or the setup's F) and
with F = H, and the prefilter F = H that makes y follow r̂ as z follows r.

Exact values come from `exgen.engine.lti`; every variant is checked against `exgen.oracle.oracle_ess`
(python-control: feedback, dcgain, poles) for every prefilter and input it uses. Known wrong
answers: 1/Kv where 1/(1+Kp) applies and vice versa, 1/Kp, the error of z instead of y, the
type or constant of G instead of H·G, the sensor ignored, a steady state claimed for an
unstable loop. Figures: the response to the input (python-control simulation, floats only
there) with the steady-state error marked. Texts: ess.yaml.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import sympy
from sympy import Poly, Symbol, oo

from exgen.engine import lti
from exgen.engine.routh import routh_table
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import nice_horizon, simulate_power_input
from exgen.kinds.kit.mistakes import finalize_mistakes, mistake
from exgen.kinds.kit.notation import fmt, latex_poly, tf_latex, value_tex
from exgen.kinds.kit.setup import (
    STABLE_NOMINAL,
    filters_schema,
    option,
    option_schema,
    setup_schema,
    where,
)
from exgen.kinds.kit.tables import table_view
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import Figure, OracleCheck, Step

INPUT_NAMES = ("step", "ramp", "parabola")

S = Symbol("s")

_INPUT_R = {"step": "r(t) = 1", "ramp": "r(t) = t", "parabola": r"r(t) = \tfrac{t^2}{2}"}
_CONST_TEX = {"Kp": "K_p", "Kv": "K_v", "Ka": "K_a"}
_FORMULA = {"step": r"\frac{1}{1 + K_p}", "ramp": r"\frac{1}{K_v}", "parabola": r"\frac{1}{K_a}"}
_SENSOR_QUESTIONS = ("y_ss", "e_y_ss", "y_ss_H", "e_y_ss_H", "prefilter")


@dataclass(frozen=True)
class Solution:
    """The loop's steady-state errors, exactly, for every input and prefilter the questions use."""

    g: Any  # G, H, F (exgen.engine.lti.TF; H and F None when not given)
    h: Any
    f: Any
    sensor: bool  # H is not 1
    inputs: list  # the setup's inputs; the first is "the" input
    res: dict  # input -> exgen.engine.lti.EssResult (with F)
    res_H: Any  # with the prefilter F = H (when asked)
    res_1: Any  # with F = 1
    res_G: Any  # G alone in unity feedback (a sensor's mistakes)

    @property
    def first(self) -> str:
        return self.inputs[0]

    @property
    def r(self):
        return self.res[self.first]


def _inv(x):
    """1/x with 1/0 = oo and 1/oo = 0 (the textbook's conventions for the constants)."""
    x = sympy.sympify(x)
    if x == 0:
        return oo
    if x in (oo, -oo):
        return sympy.Integer(0)
    return sympy.radsimp(1 / x)


def _one_plus_inv(x):
    x = sympy.sympify(x)
    if x in (oo, -oo):
        return sympy.Integer(0)
    if x == -1:
        return oo
    return 1 / (1 + x)


def _blocks(tf: lti.TF | None):
    if tf is None:
        return None
    return (list(tf.num.all_coeffs()), list(tf.den.all_coeffs()))


def _agree(exact, num, rtol=1e-6, atol=1e-9) -> bool:
    if exact is None or num is None:
        return exact is None and num is None
    if exact == oo:
        return num == math.inf
    if exact == -oo:
        return num == -math.inf
    if math.isinf(num):
        return False
    x = float(sympy.N(exact, 30))
    return abs(x - num) <= atol + rtol * max(1.0, abs(x))


def _input_tf(kind: str) -> lti.TF:
    return lti.TF(Poly(1, S), Poly(S ** lti.INPUTS[kind], S))


def _final(T: lti.TF, kind: str):
    """lim s T(s) R(s) for the unit input (T stable apart from s = 0)."""
    value, _code = lti.final_value((T * _input_tf(kind)).shift(1))
    return value


def _sig(x: float, digits: int = 6) -> float:
    if x == 0 or not math.isfinite(x):
        return 0.0 if x == 0 else x
    v = float(f"{x:.{digits}g}")
    return 0.0 if v == 0 else v


class Ess(Kind):
    NAME = "ess"
    TEXTS = Catalogue.beside(__file__)
    SETUP_SCHEMA = setup_schema(
        ["G"],
        {
            "G": {"type": ["string", "number"], "x-variables": ["s"],
                  "x-expected-type": "an expression in s, e.g. 5/(s+1)"},
            "H": {"type": ["string", "number"], "x-variables": ["s"],
                  "x-expected-type": "an expression in s (the sensor), e.g. (s+1)/(s(s+50))"},
            "F": {"type": ["string", "number"], "x-variables": ["s"],
                  "x-expected-type": "an expression in s (the prefilter)"},
            "input": {"x-expr": False,
                      "anyOf": [*option_schema(INPUT_NAMES, "")["anyOf"],
                                {"type": "array", "minItems": 1, "uniqueItems": True,
                                 "items": {"enum": list(INPUT_NAMES)}}],
                      "x-expected": "step, ramp or parabola, a list of them, or {by: PARAM, cases: [...]} to draw one"},
        },
    )
    FILTERS_SCHEMA = filters_schema({
        **STABLE_NOMINAL,
        "system_type": {"anyOf": [{"type": "integer", "minimum": 0},
                                  {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 0}}],
                        "x-expected": "a type (0, 1, 2, ...) or a list of them"},
        "finite_error": {"type": "boolean"},
    })

    def final_answer(self, qid: str, answer: dict) -> dict:
        return finalize_mistakes(answer)

    # ------------------------------------------------------------------ solve

    def solve(self, ctx) -> Solution:
        setup = ctx.exercise.setup
        filters = ctx.exercise.filters
        raw_input = option(ctx, "input", "step")
        inputs = [raw_input] if isinstance(raw_input, str) else list(raw_input)
        first = inputs[0]
        G = ctx.expr("G")
        H = ctx.expr("H") if "H" in setup else None
        F = ctx.expr("F") if "F" in setup else None
        g = lti.as_tf(G, "G", params=())
        h = lti.as_tf(H, "H", params=()) if H is not None else None
        f = lti.as_tf(F, "F", params=()) if F is not None else None
        sensor = h is not None and not (h.num.as_expr() == h.den.as_expr())
        for qid in _SENSOR_QUESTIONS:
            if ctx.asked(qid) and h is None:
                raise UserError(f"{ctx.exercise.id}.questions.{qid}: this question needs a sensor (setup H)",
                                where(ctx, f"questions.{qid}"))
        wanted = {first}
        for kind in INPUT_NAMES:
            if ctx.asked(f"e_ss_{kind}"):
                wanted.add(kind)
        try:
            r = lti.ess(g, h, f, first)
        except UserError as exc:
            raise Reject("ill_posed", exc.message) from None
        st = r.stability
        # ---- filters
        if filters.get("stable_nominal", True) and st.verdict != "stable":
            raise Reject("stable_nominal", st.verdict)
        types = filters.get("system_type")
        if types is not None:
            types = [types] if isinstance(types, int) else list(types)
            if r.type not in types:
                raise Reject("system_type", f"type {r.type}")
        if filters.get("finite_error"):
            if r.e_ss is None or r.e_ss in (oo, -oo, 0):
                raise Reject("finite_error", f"e_ss = {r.e_ss}")
        for qid in ("e_ss", "e_ss_step", "e_ss_ramp", "e_ss_parabola", "y_ss", "e_y_ss", "y_ss_H", "e_y_ss_H"):
            if ctx.asked(qid) and st.verdict != "stable":
                raise Reject("stable_nominal", f"{qid} needs a stable loop ({st.verdict})")
        if f is not None and (ctx.asked("y_ss") or ctx.asked("e_y_ss")) and r.y_ss is None:
            raise Reject("prefilter", "the prefilter has unstable poles")
        try:
            res = {kind: (r if kind == first else lti.ess(g, h, f, kind)) for kind in sorted(wanted)}
            res_H = lti.ess(g, h, h, first) if (ctx.asked("y_ss_H") or ctx.asked("e_y_ss_H")) else None
            res_1 = lti.ess(g, h, None, first) if (h is not None and f is not None) else r
            res_G = lti.ess(g, None, None, first) if h is not None else None
        except UserError as exc:  # pragma: no cover - the same loop as r, another input or prefilter
            raise Reject("ill_posed", exc.message) from None
        return Solution(g=g, h=h, f=f, sensor=sensor, inputs=inputs, res=res, res_H=res_H, res_1=res_1, res_G=res_G)

    # ------------------------------------------------------------------ verify (python-control)

    def verify(self, ctx, sol: Solution) -> list[OracleCheck]:
        if not ctx.control_oracles:
            return []
        from exgen.oracle import oracle_ess

        checks = []
        combos = [(kind, sol.f, sol.res[kind], "F") for kind in sorted(sol.res)]
        if sol.res_H is not None:
            combos.append((sol.first, sol.h, sol.res_H, "H"))
        for kind, filt, rr, label in combos:
            o = oracle_ess(_blocks(sol.g), _blocks(sol.h), _blocks(filt), kind)
            if o.get("ill_posed"):
                raise OracleDisagreement("python-control finds the loop ill-posed")
            problems = []
            if o["verdict"] != rr.stability.verdict:
                problems.append(f"verdict {o['verdict']} != {rr.stability.verdict}")
            if o["type"] != rr.type:
                problems.append(f"type {o['type']} != {rr.type}")
            for name in ("Kp", "Kv", "Ka"):
                if not _agree(getattr(rr, name), o[name]):
                    problems.append(f"{name} {o[name]} != {getattr(rr, name)}")
            for name in ("e_ss", "e_y_ss", "y_ss"):
                if not _agree(getattr(rr, name), o[name], rtol=1e-5):
                    problems.append(f"{name} {o[name]} != {getattr(rr, name)}")
            if problems:
                raise OracleDisagreement(f"{kind} input, F = {label}: " + "; ".join(problems))
            checks.append(OracleCheck("dcgain", f"python-control agrees ({kind}, F = {'H' if label == 'H' else ('F' if filt is not None else '1')}): "
                                      f"type {rr.type}, Kp {fmt(rr.Kp)}, Kv {fmt(rr.Kv)}, Ka {fmt(rr.Ka)}, "
                                      f"e_ss {fmt(rr.e_ss) if rr.e_ss is not None else 'none'}"))
        return checks

    # ------------------------------------------------------------------ ask

    def values(self, ctx, sol: Solution) -> dict:
        t = self.texts(ctx)
        g, h, f, lp = sol.g, sol.h, sol.f, sol.r.loop
        words = [t(f"inputs.{k}") for k in sol.inputs]
        conj = t("words.and")
        return {
            "G": tf_latex(g),
            "H": tf_latex(h) if h is not None else "1",
            "F": tf_latex(f) if f is not None else "1",
            "HG": tf_latex(lp.L),
            "delta": latex_poly(lp.delta.as_expr()),
            "input": words[0],
            "input_r": _INPUT_R[sol.first],
            "inputs": t.each(lambda lang: words[0][lang] if len(words) == 1 else
                             ", ".join(w[lang] for w in words[:-1]) + conj[lang] + words[-1][lang]),
            "has_sensor": h is not None,
            "has_prefilter": f is not None,
        }

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t = self.texts(ctx)
        g, h, f, sensor, first = sol.g, sol.h, sol.f, sol.sensor, sol.first
        r, res_G = sol.r, sol.res_G
        st, lp = r.stability, r.loop
        questions = []
        Z = "z" if sensor else "y"
        LT = "H(s)G(s)" if h is not None else "G(s)"
        word = t(f"inputs.{first}")

        def add(qid, spec, solution, prompt=None):
            questions.append(self.question(ctx, qid, spec, prompt or t(f"ask.{qid}.prompt"), solution, values))

        def wrong(qid, mid, expected, **more):
            return mistake(mid, expected, t(f"ask.{qid}.mistakes.{mid}", **more))

        if ctx.asked("type"):
            ms = []
            if h is not None:
                ms.append(wrong("type", "type-of-G", str(lti.system_type(g))))
            add("type", {"type": "integer", "expected": str(r.type), "mistakes": ms},
                t("ask.type.solution", type=r.type), t("ask.type.prompt", LT=LT))
        limits = {"Kp": rf"\lim_{{s \to 0}} {LT}", "Kv": rf"\lim_{{s \to 0}} s\,{LT}", "Ka": rf"\lim_{{s \to 0}} s^2 {LT}"}
        for name in ("Kp", "Kv", "Ka"):
            if not ctx.asked(name):
                continue
            value = getattr(r, name)
            ms = []
            if res_G is not None:
                ms.append(wrong("constant", "constant-of-G", fmt(getattr(res_G, name)), name=name))
            K = _CONST_TEX[name]
            add(name, {"type": "number", "expected": fmt(value), "mistakes": ms},
                t.same(f"${K} = {limits[name]} = {value_tex(value)}$"),
                t("ask.constant.prompt", word=t(f"constants.{name}"), K=K))
        for qid, kind in [("e_ss", first)] + [(f"e_ss_{k}", k) for k in INPUT_NAMES]:
            if not ctx.asked(qid):
                continue
            rr = sol.res[kind]
            prompt = t("ask.e_ss.prompt", z="z" if sensor else "y", r=_INPUT_R[kind], input=t(f"inputs.{kind}"))
            add(qid, self._ess_spec(t, rr, kind, res_G if h is not None else None, sensor),
                t.same(f"$e_{{ss}} = {_FORMULA[kind]} = {value_tex(rr.e_ss)}$"), prompt)
        if ctx.asked("stable"):
            yes = st.verdict == "stable"
            ms = []
            coeffs = [sympy.sympify(c) for c in lp.delta.all_coeffs()]
            if not yes and st.verdict == "marginal":
                ms.append(wrong("stable", "marginal-as-stable", "yes"))
            elif not yes and all(c > 0 for c in coeffs) and len(coeffs) == lp.delta.degree() + 1:
                ms.append(wrong("stable", "positive-coefficients", "yes"))
            add("stable", {"type": "yesno", "expected": "yes" if yes else "no", "mistakes": ms},
                t("ask.stable.yes" if yes else "ask.stable.no"))
        if ctx.asked("steady_state"):
            finite = st.verdict == "stable" and r.e_ss is not None and r.e_ss not in (oo, -oo)
            ms = []
            if st.verdict != "stable":
                ms.append(wrong("steady_state", "unstable-no-steady-state", "yes"))
            elif not finite:
                ms.append(wrong("steady_state", "unbounded-error", "yes", type=r.type, input=word))
            add("steady_state", {"type": "yesno", "expected": "yes" if finite else "no", "mistakes": ms},
                t("ask.stable.yes" if finite else "ask.stable.no"), t("ask.steady_state.prompt", r=_INPUT_R[first], z=Z))
        if ctx.asked("E_R"):
            ms = []
            if sensor:
                ms.append(wrong("E_R", "ignoring-sensor", fmt(lti.closed_loop(g).E_R.expr)))
            ms.append(wrong("E_R", "z-over-r", fmt(lp.Z_R.expr), Z=Z.upper()))
            spec = {"type": "tf", "expected": fmt(lp.E_R.expr), "variable": "s", "names": ["s"], "mistakes": ms}
            add("E_R", spec, t.same(f"$\\frac{{E(s)}}{{R(s)}} = \\frac{{1}}{{1 + H(s)G(s)}} = {tf_latex(lp.E_R)}$"),
                t("ask.E_R.prompt", Z=Z.upper()))
        if ctx.asked("Y_R"):
            ms = []
            if sensor:
                ms.append(wrong("Y_R", "z-for-y", fmt(lp.Z_R.expr)))
                ms.append(wrong("Y_R", "ignoring-sensor", fmt(lti.closed_loop(g).Y_R.expr)))
            spec = {"type": "tf", "expected": fmt(lp.Y_R.expr), "variable": "s", "names": ["s"], "mistakes": ms}
            add("Y_R", spec, t.same(f"$\\frac{{Y(s)}}{{R(s)}} = \\frac{{G(s)}}{{1 + H(s)G(s)}} = {tf_latex(lp.Y_R)}$"))
        prefilter = t("ask.prefilter_words.given" if f is not None else "ask.prefilter_words.none")
        if ctx.asked("y_ss"):
            r_final = {"step": sympy.Integer(1), "ramp": oo, "parabola": oo}[first]
            ms = [wrong("y_ss", "z-for-y", fmt(_final(lp.Z_R * lp.F, first))),
                  wrong("y_ss", "y-tracks-r", fmt(r_final))]
            add("y_ss", {"type": "number", "expected": fmt(r.y_ss), "mistakes": ms},
                t.same(f"$y_{{ss}} = \\lim_{{s \\to 0}} s\\,Y(s) = {value_tex(r.y_ss)}$"),
                t("ask.y_ss.prompt", input=word, prefilter=prefilter))
        if ctx.asked("e_y_ss"):
            ms = [wrong("e_y_ss", "z-error-for-y", fmt(r.e_ss))]
            add("e_y_ss", {"type": "number", "expected": fmt(r.e_y_ss), "mistakes": ms},
                t.same(f"$\\hat e_{{ss}} = \\lim_{{s \\to 0}} s\\,\\hat E(s) = {value_tex(r.e_y_ss)}$"),
                t("ask.e_y_ss.prompt", input=word, prefilter=prefilter))
        res_1, res_H = sol.res_1, sol.res_H
        if ctx.asked("y_ss_H"):
            ms = [wrong("y_ss_H", "forgot-prefilter", fmt(res_1.y_ss) if res_1.y_ss is not None else "oo")]
            add("y_ss_H", {"type": "number", "expected": fmt(res_H.y_ss), "mistakes": ms},
                t.same(f"$y_{{ss}} = {value_tex(res_H.y_ss)}$"), t("ask.y_ss_H.prompt", input=word))
        if ctx.asked("e_y_ss_H"):
            ms = [wrong("e_y_ss_H", "forgot-prefilter", fmt(res_1.e_y_ss) if res_1.e_y_ss is not None else "oo")]
            add("e_y_ss_H", {"type": "number", "expected": fmt(res_H.e_y_ss), "mistakes": ms},
                t.same(f"$\\hat e_{{ss}} = e_{{ss}} = {value_tex(res_H.e_y_ss)}$"), t("ask.e_y_ss_H.prompt", input=word))
        if ctx.asked("prefilter"):
            ms = [wrong("prefilter", "inverse-sensor", fmt(1 / h.expr)), wrong("prefilter", "no-prefilter", "1")]
            spec = {"type": "tf", "expected": fmt(h.expr), "variable": "s", "names": ["s"], "mistakes": ms}
            add("prefilter", spec, t.same(f"$F(s) = H(s) = {tf_latex(h)}$"))
        return questions

    @staticmethod
    def _ess_spec(t, rr, kind, res_G, sensor) -> dict:
        def wrong(mid, expected):
            return mistake(mid, expected, t(f"ask.e_ss.mistakes.{mid}"))

        Kp, Kv, Ka = rr.Kp, rr.Kv, rr.Ka
        if kind == "step":
            ms = [wrong("1/Kp", fmt(_inv(Kp))), wrong("1/Kv-for-step", fmt(_inv(Kv)))]
        elif kind == "ramp":
            ms = [wrong("1/(1+Kp)-for-ramp", fmt(_one_plus_inv(Kp))), wrong("1/(1+Kv)", fmt(_one_plus_inv(Kv)))]
        else:
            ms = [wrong("1/Kv-for-parabola", fmt(_inv(Kv))), wrong("1/(1+Ka)", fmt(_one_plus_inv(Ka)))]
        if res_G is not None and sensor:
            try:
                rg = lti.ess(res_G.loop.G, None, None, kind)
            except UserError:  # pragma: no cover - G alone in unity feedback is ill-posed
                rg = None
            if rg is not None and rg.e_ss is not None:
                ms.append(wrong("ignoring-sensor", fmt(rg.e_ss)))
        return {"type": "number", "expected": fmt(rr.e_ss), "mistakes": ms}

    # ------------------------------------------------------------------ explain

    def figures(self, ctx, sol: Solution) -> list:
        r = sol.r
        if r.stability.verdict != "stable":
            return []
        figures = []
        shown = next((k for k in sol.inputs if k in sol.res and sol.res[k].e_ss is not None
                      and sol.res[k].e_ss not in (oo, -oo, 0)), sol.first)
        figures.append(self._response(ctx, "response", r.loop.Z_R, shown, sol.res[shown].e_ss, sol.sensor, None))
        if sol.h is not None and sol.sensor:
            figures.append(self._response(ctx, "response_y", r.loop.Y_Rhat, sol.first, r.e_y_ss, sol.sensor, "y"))
            if sol.res_H is not None or ctx.asked("prefilter"):
                rh = self._with_F_H(sol)
                figures.append(self._response(ctx, "response_prefilter", rh.loop.Y_Rhat, sol.first, rh.e_y_ss,
                                              sol.sensor, "yH"))
        return [fig for fig in figures if fig is not None]

    @staticmethod
    def _with_F_H(sol: Solution):
        return sol.res_H if sol.res_H is not None else lti.ess(sol.g, sol.h, sol.h, sol.first)

    def _response(self, ctx, name, T: lti.TF, kind, err, sensor, which):
        """The response of the output (z, or y) to the unit input, simulated, with the
        steady-state error marked at the end of the window when it is finite and nonzero."""
        import numpy as np

        t_ = self.texts(ctx)
        den = [float(c) for c in T.den.all_coeffs()]
        poles = np.roots(den) if len(den) > 1 else np.array([])
        slow = [abs(p.real) for p in poles if abs(p) > 1e-9]
        sigma = min(slow) if slow else 1.0
        t_end = nice_horizon(min(max(6.0 / sigma, 2.0), 200.0))
        t = np.linspace(0.0, t_end, 301)
        k = lti.INPUTS[kind]
        u = t ** (k - 1) / math.factorial(k - 1)
        y = simulate_power_input(T, k, t)
        if y is None or not np.all(np.isfinite(y)):
            return None
        if which is None:
            lab = "$z(t)$" if sensor else "$y(t)$"
            rlab = "$r(t)$"
        else:
            lab = "$y(t)$"
            rlab = r"$\hat r(t)$"
        series = [{"label": t_.same(rlab), "y": [_sig(v) for v in u], "style": "dashed"},
                  {"label": t_.same(lab), "y": [_sig(v) for v in y]}]
        data = {"t": [_sig(v) for v in t], "series": series, "xlabel": t_.same("t (s)")}
        if err is not None and err not in (oo, -oo) and err != 0:
            e = float(sympy.N(err, 20))
            r_end = float(u[-1])
            elab = "$e_{ss}$" if which is None else r"$\hat e_{ss}$"
            data["mark"] = {"t": _sig(t_end), "y0": _sig(r_end - e), "y1": _sig(r_end), "label": t_.same(elab)}
        if which == "yH":
            signal = t_("figures.with_F_H")
        else:
            signal = "$y(t)$" if which == "y" or not sensor else "$z(t)$"
        caption = t_("figures.response", signal=signal, input=t_(f"to_inputs.{kind}"),
                     mark=t_("figures.marked") if "mark" in data else "")
        return Figure(name=name, kind="response", data=data, caption=caption)

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        h, f, first = sol.h, sol.f, sol.first
        r = sol.r
        lp, st = r.loop, r.stability
        steps = []
        LT = "H(s)G(s)" if h is not None else "G(s)"
        if h is not None:
            body = (f"$$H(s)G(s) = {tf_latex(lp.L)}$$"
                    f"$$\\frac{{Y}}{{R}} = \\frac{{G}}{{1 + HG}} = {tf_latex(lp.Y_R)}, \\qquad "
                    f"\\frac{{Z}}{{R}} = \\frac{{HG}}{{1 + HG}} = {tf_latex(lp.Z_R)}, \\qquad "
                    f"\\frac{{E}}{{R}} = \\frac{{1}}{{1 + HG}} = {tf_latex(lp.E_R)}$$")
            if f is not None:
                body += (f"$$\\frac{{Y}}{{\\hat R}} = \\frac{{GF}}{{1 + HG}} = {tf_latex(lp.Y_Rhat)}, \\qquad "
                         f"\\frac{{\\hat E}}{{\\hat R}} = \\frac{{1 + G(H - F)}}{{1 + HG}} = {tf_latex(lp.Ehat_Rhat)}$$")
            steps.append(Step(title=t("explain.loop.title"), body=t("explain.loop.sensor", body=body)))
        else:
            body = (f"$$\\frac{{Y}}{{R}} = \\frac{{G}}{{1 + G}} = {tf_latex(lp.Y_R)}, \\qquad "
                    f"\\frac{{E}}{{R}} = \\frac{{1}}{{1 + G}} = {tf_latex(lp.E_R)}$$")
            steps.append(Step(title=t("explain.loop.title"), body=t("explain.loop.unity", body=body)))
        # stability
        delta = lp.delta.as_expr()
        tab = None
        try:
            if lp.delta.degree() >= 1:
                tab = routh_table(Poly(delta, S), S)
        except UserError:  # pragma: no cover - irrational coefficients are refused by as_tf's checks
            tab = None

        def roots(n):
            return t("words.root" if n == 1 else "words.roots", n=n)

        if st.verdict == "stable":
            conclusion = t("explain.stability.stable")
        elif st.verdict == "marginal":
            conclusion = t("explain.stability.marginal", jw=roots(st.jw))
        else:
            conclusion = t("explain.stability.unstable", rhp=roots(st.rhp))
        steps.append(Step(title=t("explain.stability.title"),
                          body=t("explain.stability.body", delta=latex_poly(delta), conclusion=conclusion),
                          table=table_view(ctx.languages, tab) if tab is not None else None))
        # type and constants
        n = r.type
        poles = t("words.no_pole" if n == 0 else "words.pole" if n == 1 else "words.poles", n=n)
        steps.append(Step(title=t("explain.type.title"),
                          body=t("explain.type.body", LT=LT, L=tf_latex(lp.L), poles=poles, type=n)))
        consts = (f"$$K_p = \\lim_{{s \\to 0}} {LT} = {value_tex(r.Kp)}, \\quad K_v = \\lim_{{s \\to 0}} s\\,{LT} = {value_tex(r.Kv)}, "
                  f"\\quad K_a = \\lim_{{s \\to 0}} s^2 {LT} = {value_tex(r.Ka)}$$")
        steps.append(Step(title=t("explain.constants.title"), body=t.same(consts)))
        # e_ss for each input
        if st.verdict == "stable":
            lines = []
            for kind in [k for k in INPUT_NAMES if k in sol.res]:
                rr = sol.res[kind]
                k = lti.INPUTS[kind]
                sk = "s" if k == 1 else f"s^{{{k}}}"
                limit = f"e_{{ss}} = \\lim_{{s \\to 0}} s \\cdot \\frac{{1}}{{1 + {LT}}} \\cdot \\frac{{1}}{{{sk}}} = {_FORMULA[kind]} = {value_tex(rr.e_ss)}"
                reason = rr.reasons.get("e_ss")
                word = t(f"inputs.{kind}")
                name = {lang: w.capitalize() for lang, w in word.items()}
                if rr.e_ss in (oo, -oo) and reason:
                    lines.append(t("explain.ess.line_reason", input=name, r=_INPUT_R[kind], limit=limit,
                                   reason={"pt": reason.pt, "en": reason.en}))
                else:
                    lines.append(t("explain.ess.line", input=name, r=_INPUT_R[kind], limit=limit))
            steps.append(Step(title=t("explain.ess.title"),
                              body={lang: "\n".join(line[lang] for line in lines) for lang in ctx.languages},
                              figure="response" if "response" in figures else None))
        else:
            reason = r.reasons.get("e_ss")
            steps.append(Step(title=t("explain.no_ess.title"),
                              body=t("explain.no_ess.body", reason={"pt": reason.pt, "en": reason.en} if reason else "")))
        # the output with a sensor
        if h is not None and sol.sensor and st.verdict == "stable":
            prefilter = t("explain.output.given" if f is not None else "explain.output.none")
            body = t("explain.output.body", input=t(f"inputs.{first}"), prefilter=prefilter,
                     y=value_tex(r.y_ss), e=value_tex(r.e_y_ss))
            steps.append(Step(title=t("explain.output.title"), body=body,
                              figure="response_y" if "response_y" in figures else None))
            if sol.res_H is not None or ctx.asked("prefilter"):
                rh = self._with_F_H(sol)
                body = t("explain.prefilter.body", H=tf_latex(h), e=value_tex(rh.e_y_ss), y=value_tex(rh.y_ss))
                steps.append(Step(title=t("explain.prefilter.title"), body=body,
                                  figure="response_prefilter" if "response_prefilter" in figures else None))
        return steps


KIND = Ess()
