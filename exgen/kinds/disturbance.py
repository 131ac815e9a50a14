"""Kind ``disturbance``: the output in steady state under step reference and disturbances.

Course notes ("Efeito do distúrbio na saída do sistema"), unity feedback with a load disturbance
d_u at the plant input, an output disturbance d_y and sensor noise d_n:

    Y = P/(1 + PK) D_u + PK/(1 + PK) (R - D_n) + 1/(1 + PK) D_y.

On P(s) = K0/(T s + 1) the four examples are P, PI, PD and PID: with P and PD
y_ss = K0/(1 + K0 K_P) d_u + K0 K_P/(1 + K0 K_P)(r - d_n) + 1/(1 + K0 K_P) d_y (d_u and d_y only
attenuated, y_ss -> r - d_n for a large K_P); with PI and PID y_ss = r - d_n (d_u and d_y
rejected whatever the gains); d_n is never rejected.

Setup:

- ``controller``: P, PI, PD or PID;
- ``plant``: the plant (the notes: ``K_0/(T s + 1)``), in the parameters and possibly the
  symbols ``K_0`` and ``T``;
- ``KP``, ``KI``, ``KD``: the gains; a gain not given stays the symbol K_P, K_I, K_D;
- ``r``, ``du``, ``dy``, ``dn``: the step amplitudes; not given, they stay the symbols r, d_u,
  d_y, d_n;
- ``rtol`` (optional, default 1e-3).

Filter ``stable_nominal: true``: a numeric closed loop must be stable (exactly); with symbols the
values assume it is (the Routh conditions are shown in the solution). A numeric loop that is not
stable is always rejected when a steady state is asked, and so is a symbolic loop that no value
of the symbols stabilises (engine verdict 'never-stable', rejected as ``never_stable``: it has
no steady state to ask).

The plant may have a pole at s = 0 (``k0/(s (tau s + 1))``): with a P or PD it rejects d_y itself
and only d_u is attenuated, which the feedback and the worked solution say.

Checked with python-control (``exgen.oracle.oracle_disturbance``): the steady-state gain of
every input and the rejected disturbances, at sample values of the symbols when there are any,
and the limit for a large K_P. Texts: disturbance.yaml.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import sympy
from sympy import Rational, Symbol, oo

from exgen.engine import controllers, lti
from exgen.engine import disturbance as D
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import nice_horizon, simulate
from exgen.kinds.kit.mistakes import Candidates, gain_aliases, same_expr, same_number, same_plain
from exgen.kinds.kit.notation import approx_tex, display, fmt, tex, tf_tex
from exgen.kinds.kit.numeric import close, cnum, float_coeffs
from exgen.kinds.kit.setup import STABLE_NOMINAL, bank_error, controller_schema, controller_setup, filters_schema
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import Figure, OracleCheck, Step

S = Symbol("s")
KP, KI, KD = (controllers.GAIN_SYMBOLS[k] for k in ("KP", "KI", "KD"))
K0, TAU = Symbol("K_0"), Symbol("T")
AMP = D.AMPLITUDE_SYMBOLS  # "r" -> r, "du" -> d_u, ...
GAIN_VARS = ["K_P", "K_I", "K_D"]
PLANT_VARS = ["s", "K_0", "T"]
AMP_VARS = ["r", "d_u", "d_y", "d_n"]

_GAIN = {"type": ["string", "number"], "x-variables": GAIN_VARS,
         "x-expected": "a number or an expression in the parameters"}
_AMPL = {"type": ["string", "number"], "x-variables": AMP_VARS,
         "x-expected": "a number or an expression in the parameters"}

_SAMPLES = (
    {K0: Rational(2), TAU: Rational(3, 2), KP: Rational(5, 2), KI: Rational(3, 4), KD: Rational(1, 3)},
    {K0: Rational(1, 2), TAU: Rational(4), KP: Rational(7), KI: Rational(2), KD: Rational(3, 2)},
)

# the choice "which disturbances are rejected": option id by the set rejected
_OPTION_OF = {frozenset(): "none", frozenset({"du"}): "du", frozenset({"dy"}): "dy",
              frozenset({"du", "dy"}): "du_dy", frozenset({"dn"}): "dn", frozenset({"du", "dy", "dn"}): "all"}
_LABELS = {"du": "d_u", "dy": "d_y", "dn": "d_n"}


@dataclass(frozen=True)
class Solution:
    """The loop's output in steady state, exactly, and its limit for a large K_P."""

    kind: str  # P, PI, PD or PID
    rtol: float
    plant: sympy.Expr
    K: sympy.Expr  # the controller
    gains: dict  # "KP", "KI", "KD" -> value (0 for an action the controller has not)
    amps: dict  # "r", "du", "dy", "dn" -> step amplitude (a symbol when not given)
    res: Any  # exgen.engine.disturbance.DisturbanceResult
    large_gain: Any  # exgen.engine.disturbance.LargeGain, when asked
    names: list  # the free names of the answers
    aliases: dict
    plant_poles_at_0: int  # poles of the plant at s = 0 (an integrating plant rejects d_y itself)

    @property
    def integral(self) -> bool:
        return controllers.has_integrator(self.kind)

    @property
    def plant_rejects(self) -> bool:
        """The plant's integrator, not the controller's, rejects d_y (a P or PD on it)."""
        return not self.integral and self.plant_poles_at_0 > 0


def _value(ctx, key: str, variables, default):
    if key not in ctx.exercise.setup:
        return default
    v = sympy.sympify(ctx.expr(key, variables=tuple(variables)))
    if v.has(S):
        raise bank_error(ctx, f"setup.{key}", "must not depend on s")
    return v


def _poles_at_0(expr) -> int:
    """The multiplicity of s = 0 as a pole of a rational function of s."""
    den = sympy.Poly(sympy.fraction(sympy.cancel(sympy.together(expr)))[1], S)
    coeffs = den.all_coeffs()[::-1]
    return next(i for i, c in enumerate(coeffs) if c != 0)


def _blocks(expr):
    tf = lti.as_tf(expr, "X", proper=False)
    out = []
    for p in (tf.num, tf.den):
        coeffs = []
        for c in p.all_coeffs():
            c = sympy.sympify(c)
            if not c.is_Rational:
                raise OracleDisagreement(f"non-rational coefficient {c} in a numeric check")
            coeffs.append(Fraction(int(c.p), int(c.q)))
        out.append(coeffs)
    return tuple(out)


def _yn(flag: bool) -> str:
    return "yes" if flag else "no"


class Disturbance(Kind):
    NAME = "disturbance"
    TEXTS = Catalogue.beside(__file__)
    SETUP_SCHEMA = controller_schema(
        plant={"type": "string", "x-variables": PLANT_VARS, "x-expected": "the plant as text, e.g. K_0/(T s + 1)"},
        gain=_GAIN, r=dict(_AMPL), du=dict(_AMPL), dy=dict(_AMPL), dn=dict(_AMPL))
    FILTERS_SCHEMA = filters_schema(STABLE_NOMINAL)

    # ------------------------------------------------------------------ solve

    def solve(self, ctx) -> Solution:
        kind, rtol, plant = controller_setup(ctx, PLANT_VARS)
        uses = controllers.GAINS[kind]
        gains = {k: (_value(ctx, k, GAIN_VARS, controllers.GAIN_SYMBOLS[k]) if k in uses else sympy.Integer(0))
                 for k in ("KP", "KI", "KD")}
        kp, ki, kd = gains["KP"], gains["KI"], gains["KD"]
        for k in uses:
            if not gains[k].free_symbols and gains[k] == 0:
                raise bank_error(ctx, f"setup.{k}", "the gain must not be zero (use another controller)")
        amps = {k: _value(ctx, k, AMP_VARS, AMP[k]) for k in ("r", "du", "dy", "dn")}
        K = controllers.controller(kind, kp, ki, kd)
        try:
            res = D.disturbance(plant, K, **amps)
        except UserError as exc:
            raise bank_error(ctx, "setup.plant", exc.message) from None
        if res.stable is False:
            if res.stability.verdict == "never-stable":  # no steady state for any value of the symbols
                raise Reject("never_stable", lti.never_stable_why(res.stability)["en"])
            raise Reject("stable_nominal", f"closed loop {res.stability.verdict}")
        if res.stable is None and ctx.exercise.filters.get("stable_nominal") and not res.conditions:
            raise Reject("stable_nominal", "never stable")

        lg = None
        if ctx.asked("large_gain") or ctx.asked("large_gain_approx"):
            if kp != KP:
                raise UserError(f"exercise '{ctx.exercise.id}': large_gain needs K_P as a symbol (leave setup.KP out)",
                                ctx.exercise.locations.get("questions.large_gain") or ctx.exercise.locations.get("questions.large_gain_approx"))
            lg = D.large_gain(res, KP)
        names = sorted(set().union(*(sympy.sympify(v).free_symbols for v in
                                     [plant, kp, ki, kd] + list(amps.values()))) - {S}, key=lambda x: x.name)
        name_list = [x.name for x in names]
        aliases = {k: v for k, v in dict(gain_aliases("K_P", "K_I", "K_D"), K0="K_0", k0="K_0",
                                         du="d_u", dy="d_y", dn="d_n").items() if v in name_list}
        return Solution(kind=kind, rtol=rtol, plant=plant, K=K, gains=gains, amps=amps, res=res, large_gain=lg,
                        names=name_list, aliases=aliases, plant_poles_at_0=_poles_at_0(plant))

    # ------------------------------------------------------------------ verify

    def verify(self, ctx, sol: Solution) -> list[OracleCheck]:
        if not ctx.control_oracles:
            return []
        from exgen import oracle

        plant, K, res, lg = sol.plant, sol.K, sol.res, sol.large_gain
        syms = sorted((plant.free_symbols | sympy.sympify(K).free_symbols) - {S}, key=lambda x: x.name)
        subs_list = []
        if syms:
            for sample in _SAMPLES:
                sub = {x: sample.get(x, Rational(3, 2)) for x in syms}
                r = D.disturbance(plant.xreplace(sub), sympy.sympify(K).xreplace(sub))
                if r.stable:
                    subs_list.append((sub, r))
                    break
            if not subs_list:  # pragma: no cover - the samples make the notes' loops stable
                raise OracleDisagreement("no stable sample of the symbolic loop to check numerically")
        else:
            subs_list.append(({}, res))
        for sub, r in subs_list:
            o = oracle.oracle_disturbance(_blocks(plant.xreplace(sub)), _blocks(sympy.sympify(K).xreplace(sub)))
            if o.get("ill_posed") or o["verdict"] != "stable":
                raise OracleDisagreement(f"python-control: the loop is {o.get('verdict', 'ill-posed')}, exact: stable")
            for name in ("r", "du", "dy", "dn"):
                exact = sympy.sympify(res.gains[name]).xreplace(sub)
                if not close(cnum(exact).real, o["gains"][name], 1e-7, 1e-10):
                    raise OracleDisagreement(f"steady-state gain of {name}: exact {exact}, python-control {o['gains'][name]}")
            if tuple(sorted(o["rejected"])) != tuple(sorted(res.rejected)):
                raise OracleDisagreement(f"rejected: exact {res.rejected}, python-control {o['rejected']}")
        detail = "python-control dcgain of the four transfer functions to y; rejected disturbances"
        if lg is not None:
            sub = dict(subs_list[0][0]) if syms else {}
            base = {x: v for x, v in sub.items() if x != KP}
            for x in (sympy.sympify(K).free_symbols | plant.free_symbols) - {S, KP}:
                base.setdefault(x, _SAMPLES[0].get(x, Rational(3, 2)))
            big = {**base, KP: sympy.Integer(10) ** 7}
            o = oracle.oracle_disturbance(_blocks(plant.xreplace(big)), _blocks(sympy.sympify(K).xreplace(big)))
            if o.get("ill_posed") or o["verdict"] != "stable":
                raise OracleDisagreement("python-control: the loop with K_P = 1e7 is not stable")
            for name in ("r", "du", "dy", "dn"):
                lim = sympy.sympify(lg.limits[name]).xreplace(base)
                if lim in (oo, -oo):
                    continue
                if not close(cnum(lim).real, o["gains"][name], 1e-5, 1e-5):
                    raise OracleDisagreement(f"large K_P limit of the gain of {name}: exact {lim}, python-control at K_P = 1e7 {o['gains'][name]}")
            detail += "; limit K_P -> oo against K_P = 1e7"
        if syms:
            detail += " (at sample values of " + ", ".join(x.name for x in syms) + ")"
        return [OracleCheck("dcgain", detail)]

    # ------------------------------------------------------------------ ask

    def values(self, ctx, sol: Solution) -> dict:
        t = self.texts(ctx)
        uses = controllers.GAINS[sol.kind]
        gains, amps = sol.gains, sol.amps
        numeric_amps = {k: v for k, v in amps.items() if not v.free_symbols}
        return {
            "plant": tf_tex(sol.plant), "controller": f"K(s) = {controllers.LATEX[sol.kind]}",
            "controller_name": t(f"controller_names.{sol.kind}"), "action": sol.kind,
            "gains": ",\\ ".join(f"{n} = {tex(gains[n.replace('_', '')])}" for n in ("K_P", "K_I", "K_D")
                                 if n.replace("_", "") in uses and not gains[n.replace("_", "")].free_symbols),
            "amplitudes": ",\\ ".join(f"{tex(AMP[k])} = {tex(v)}" for k, v in numeric_amps.items()),
            "KP": tex(gains["KP"]), "KI": tex(gains["KI"]), "KD": tex(gains["KD"]),
            "r": tex(amps["r"]), "du": tex(amps["du"]), "dy": tex(amps["dy"]), "dn": tex(amps["dn"]),
        }

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t = self.texts(ctx)
        kind, res, lg, rtol, names, aliases = sol.kind, sol.res, sol.large_gain, sol.rtol, sol.names, sol.aliases
        qs = []
        g = res.gains
        r, dy, dn = sol.amps["r"], sol.amps["dy"], sol.amps["dn"]
        y = res.y_ss
        numeric_y = not sympy.sympify(y).free_symbols

        def add(qid, answer, solution, prompt=None):
            qs.append(self.question(ctx, qid, answer, prompt or t(f"ask.{qid}.prompt"), solution, values))

        def expr_spec(value, c: Candidates, extra_names=()):
            if not sympy.sympify(value).free_symbols and all(
                    not sympy.sympify(x["value"]).free_symbols for x in c.items if x["value"] is not None):
                return {"type": "number", "expected": fmt(value), "rtol": rtol,
                        "mistakes": c.specs(value, same_number(rtol), fmt)}
            spec = {"type": "expression", "expected": fmt(value), "names": sorted(set(names) | set(extra_names)),
                    "rtol": rtol, "mistakes": c.specs(value, same_expr(rtol), fmt)}
            if aliases:
                spec["aliases"] = dict(aliases)
            return spec

        def yes_no(qid, value: str, c: Candidates, prompt, solution):
            spec = {"type": "yesno", "expected": value, "mistakes": c.specs(value, same_plain, lambda v: v)}
            add(qid, spec, solution, prompt)

        if ctx.asked("y_ss"):
            c = Candidates(t, "y_ss")
            which = "integral" if sol.integral else "plant" if sol.plant_rejects else "proportional"
            c.add("y-equals-r", r, text=f"ask.y_ss.mistakes.y-equals-r.{which}")
            if not sol.integral:
                c.add("large-gain-limit", r - dn, text="ask.y_ss.mistakes.large-gain-limit." + which)
                if kind == "PD":
                    c.add("pd-rejects-du", sympy.expand(g["r"] * (r - dn) + g["dy"] * dy))
                c.add("reference-only", sympy.expand(g["r"] * r))
            c.add("dn-sign", sympy.expand(y + 2 * g["r"] * dn))
            answer = expr_spec(y, c, AMP_VARS if not numeric_y else ())
            prompt = t("ask.y_ss.prompt_assuming_stable" if res.stable is None else "ask.y_ss.prompt")
            solution = t.each(lambda lang: f"$y_{{ss}} = {approx_tex(y, lang) if numeric_y else tex(y)}$")
            add("y_ss", answer, solution, prompt)

        for key, tfkey, label in (("tf_r", "r", "R"), ("tf_du", "du", "D_u"), ("tf_dy", "dy", "D_y"), ("tf_dn", "dn", "D_n")):
            if not ctx.asked(key):
                continue
            T = res.tf[tfkey]
            c = Candidates(t, "tf")
            if tfkey == "dn":
                c.add("dn-sign", (-T).expr)
            if tfkey == "du":
                c.add("du-as-r", res.tf["r"].expr)
            if tfkey == "dy":
                c.add("dy-as-du", res.tf["du"].expr)
            spec = {"type": "tf", "expected": fmt(T.expr), "variable": "s",
                    "names": [n for n in sorted(set(names) | {"s"}) if n not in AMP_VARS],
                    "rtol": rtol, "mistakes": c.specs(T.expr, same_expr(rtol), fmt)}
            if aliases:
                spec["aliases"] = {k: v for k, v in aliases.items() if v in spec["names"]}
            add(key, spec, t.same(f"$Y/{label} = {tex(display(T))}$"), t("ask.tf.prompt", label=label))

        if ctx.asked("characteristic"):
            ch = res.characteristic.as_expr()
            names_c = sorted((set(names) | {"s"}) - set(AMP_VARS))
            spec = {"type": "polynomial", "expected": fmt(ch), "variable": "s", "names": names_c,
                    "up_to_constant": True, "rtol": rtol, "mistakes": []}
            if aliases:
                spec["aliases"] = {k: v for k, v in aliases.items() if v in names_c}
            add("characteristic", spec, t.same(f"${tex(res.characteristic_display)} = 0$"))

        for dist in ("du", "dy", "dn"):
            qid = f"rejects_{dist}"
            if not ctx.asked(qid):
                continue
            rejected = dist in res.rejected
            words = t(f"disturbances.{dist}")
            c = Candidates(t, "rejects")
            if not rejected:
                if dist == "du" and kind == "PD":
                    c.add("pd-rejects-du", "yes")
                elif dist == "dn":
                    c.add("dn-rejected", "yes")
                else:
                    c.add(f"{kind.lower()}-rejects-{dist}", "yes", text="ask.rejects.mistakes.attenuated",
                          disturbance=words)
            elif sol.integral:
                c.add("integrator-ignored", "no", kind=kind, disturbance=words)
            else:
                c.add("plant-integrator-ignored", "no", disturbance=words)
            label, gain = _LABELS[dist], tex(res.gains[dist])
            solution = t("ask.rejects.solution_yes" if rejected else "ask.rejects.solution_no", label=label, gain=gain)
            yes_no(qid, _yn(rejected), c, t("ask.rejects.prompt", label=label), solution)

        if ctx.asked("rejected"):
            expected = _OPTION_OF.get(frozenset(res.rejected))
            if expected is None:
                raise Reject("rejected", f"no option for {sorted(set(res.rejected))}")
            c = Candidates(t, "rejected")
            if sol.plant_rejects:
                c.add("plant-rejects-du", "du_dy", kind=kind)
                c.add("plant-integrator-ignored", "none")
            elif kind == "PD":
                c.add("pd-rejects-du", "du_dy", text="ask.rejected.mistakes.pd-rejects-du_dy")
                c.add("pd-rejects-du", "du")
            elif kind == "P":
                c.add("p-rejects", "du_dy")
            if sol.integral:
                c.add("dn-rejected", "all")
                c.add("integrator-ignored", "none", kind=kind)
            labels = {oid: t(f"options.{oid}") for oid in t.catalogue.section("options")}
            options = [{"id": oid, "label": label} for oid, label in labels.items()]
            spec = {"type": "choice", "expected": expected, "options": options,
                    "mistakes": c.specs(expected, same_plain, lambda v: v)}
            lines = t.each(lambda lang: "; ".join(f"({oid}) {label[lang]}" for oid, label in labels.items()))
            add("rejected", spec, t.each(lambda lang: f"({expected}) {labels[expected][lang]}."),
                t("ask.rejected.prompt", options=lines))

        if ctx.asked("large_gain"):
            lim = lg.y_ss
            c = Candidates(t, "large_gain")
            c.add("dn-rejected", r)
            c.add("dn-sign", r + dn)
            add("large_gain", expr_spec(lim, c, AMP_VARS if sympy.sympify(lim).free_symbols else ()),
                t.same(f"$\\lim_{{K_P \\to \\infty}} y_{{ss}} = {tex(lim)}$"))

        if ctx.asked("large_gain_approx"):
            ap = sympy.expand(lg.approx)
            c = Candidates(t, "large_gain_approx")
            c.add("approx-limit-only", lg.y_ss)
            add("large_gain_approx", expr_spec(ap, c, AMP_VARS + ["K_P"]), t.same(f"$y_{{ss}} \\approx {tex(ap)}$"))
        return qs

    # ------------------------------------------------------------------ explain

    def figures(self, ctx, sol: Solution) -> list:
        """y(t) for r at t = 0 and d_u, d_y, d_n applied one after the other (numeric loop only)."""
        if sol.res.stable is None:
            return []
        import numpy as np

        t = self.texts(ctx)
        res, amps = sol.res, sol.amps
        numeric = {k: (v if not sympy.sympify(v).free_symbols else sympy.Integer(1)) for k, v in amps.items()}
        polys = {}
        slow = None
        for name in ("r", "du", "dy", "dn"):
            T = res.tf[name]
            if T.num.is_zero:
                polys[name] = None
                continue
            n, d = float_coeffs(T.num), float_coeffs(T.den)
            polys[name] = (n, d)
            for root in np.roots(d) if len(d) > 1 else []:
                if root.real < -1e-9:
                    slow = -root.real if slow is None else min(slow, -root.real)
        seg = nice_horizon(min(max(5.0 / slow if slow else 5.0, 0.5), 50.0))  # each input's window
        starts = {"r": 0.0, "du": seg, "dy": 2 * seg, "dn": 3 * seg}
        points = 321
        tt = np.linspace(0.0, 4 * seg, points)
        y = np.zeros(points)
        dt = tt[1] - tt[0]
        for name, pd_ in polys.items():
            if pd_ is None:
                continue
            amp = cnum(numeric[name]).real
            if amp == 0:
                continue
            k0 = int(round(starts[name] / dt))
            resp = simulate(pd_[0], pd_[1], tt[: points - k0], "step")
            y[k0:] += amp * resp
        rline = [cnum(numeric["r"]).real] * points
        symbolic_amps = any(sympy.sympify(v).free_symbols for v in amps.values())
        data = {"t": [round(float(v), 6) for v in tt],
                "series": [{"label": t.same("$y(t)$"), "y": [round(float(v), 6) for v in y]},
                           {"label": t.same("$r$"), "y": [round(float(v), 6) for v in rline], "style": "dashed"}]}
        return [Figure(name="disturbances", kind="response", data=data,
                       caption=t("figures.disturbances_symbolic" if symbolic_amps else "figures.disturbances"))]

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        res, lg = sol.res, sol.large_gain
        tf = res.tf
        steps = []
        body = t.same(
            "$$Y(s) = \\frac{P}{1 + PK} D_u + \\frac{PK}{1 + PK}\\,(R - D_n) + \\frac{1}{1 + PK} D_y$$\n\n"
            f"$$\\frac{{Y}}{{D_u}} = {tex(display(tf['du']))}, \\quad \\frac{{Y}}{{R}} = {tex(display(tf['r']))}, "
            f"\\quad \\frac{{Y}}{{D_y}} = {tex(display(tf['dy']))}$$")
        steps.append(Step(title=t("explain.output.title"), body=body))
        ch = tex(res.characteristic_display)
        if res.stable:
            body = t("explain.stability.stable", ch=ch)
        else:
            body = t("explain.stability.assumed", ch=ch, conditions=",\\ ".join(tex(c) for c in res.conditions) or "\\text{—}")
        steps.append(Step(title=t("explain.stability.title"), body=body))
        g = res.gains
        gains = {"gr": tex(g["r"]), "gdu": tex(g["du"]), "gdy": tex(g["dy"])}
        if any(not sympy.sympify(v).free_symbols for v in sol.amps.values()):
            body = t("explain.steady_state.body_value", **gains, y=t.each(lambda lang: approx_tex(res.y_ss, lang)))
        else:
            body = t("explain.steady_state.body", **gains)
        steps.append(Step(title=t("explain.steady_state.title"), body=body))
        rej = [x for x in ("du", "dy", "dn") if x in res.rejected]
        if rej:
            rejected = t("explain.rejected.some", names=", ".join(f"${_LABELS[x]}$" for x in rej))
        else:
            rejected = t("explain.rejected.none")
        if sol.integral:
            action = t("explain.rejected.integral")
        elif sol.plant_rejects:
            action = t("explain.rejected.plant_integrator")
        else:
            action = t("explain.rejected.attenuated_pd" if sol.kind == "PD" else "explain.rejected.attenuated")
        steps.append(Step(title=t("explain.rejected.title"), body=t("explain.rejected.body", rejected=rejected, action=action),
                          figure="disturbances" if "disturbances" in figures else None))
        if lg is not None:
            steps.append(Step(title=t("explain.large_gain.title"),
                              body=t("explain.large_gain.body", approx=tex(sympy.expand(lg.approx)), limit=tex(lg.y_ss))))
        return steps


KIND = Disturbance()
