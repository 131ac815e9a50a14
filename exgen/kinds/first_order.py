"""Kind ``first_order``: the step response of a first-order plant K/(tau s + 1) (notes: K_0/(Ts + 1)).

For a step of amplitude A, y(t) = K A (1 - e^(-t/tau)): the DC gain K = P(0), the time constant
tau, the 2 % settling time 4 tau (e^-4 < 2 %) and the final value K A. Setup: ``plant`` (b/(s + a),
any scaling, a stable pole), ``amplitude`` (A, default 1). Oracle (python-control): the DC gain and
pole of the plant as written, and its simulated step response at tau and 4 tau."""

import math
from dataclasses import dataclass

import sympy

from exgen.engine import lti
from exgen.kinds.base import Kind
from exgen.kinds.context import OracleDisagreement, Reject
from exgen.kinds.kit.figures import step_figure
from exgen.kinds.kit.mistakes import Candidates, same_number
from exgen.kinds.kit.notation import approx_tex, fmt, tex, tf_tex
from exgen.kinds.kit.numeric import close, ffloat, float_coeffs
from exgen.kinds.kit.setup import bank_error, filters_schema, setup_number, setup_schema
from exgen.kinds.kit.text import Catalogue
from exgen.model.errors import UserError
from exgen.model.variant import OracleCheck, Step


@dataclass(frozen=True)
class Solution:
    plant: sympy.Expr  # as the bank wrote it; P: the same, in lowest terms (exgen.engine.lti.TF)
    P: lti.TF
    K: sympy.Expr  # the DC gain, the time constant, the step amplitude
    tau: sympy.Expr
    A: sympy.Expr


class FirstOrder(Kind):
    NAME = "first_order"
    SETUP_SCHEMA = setup_schema(["plant"], {"plant": {"type": "string", "x-expected": "the plant b/(s + a) as text"},
                                            "amplitude": {"type": ["string", "number"]}})
    FILTERS_SCHEMA = filters_schema({})
    TEXTS = Catalogue.from_yaml(r"""
description:
  pt: 'Resposta ao degrau de uma planta de 1ª ordem K/(τs + 1): ganho DC, constante de tempo, tempo de acomodação (2 %), valor final'
  en: 'Step response of a first-order plant K/(τs + 1): DC gain, time constant, settling time (2 %), final value'
questions:
  gain: {pt: 'o ganho DC K = P(0)', en: 'the DC gain K = P(0)'}
  time_constant: {pt: 'a constante de tempo τ', en: 'the time constant τ'}
  settling_time: {pt: 'o tempo de acomodação (critério de 2 %)', en: 'the settling time (2 % criterion)'}
  final_value: {pt: 'o valor final de y para o degrau de amplitude A', en: 'the final value of y for the step of amplitude A'}
context:
  plant: {pt: 'LaTeX da planta P(s)', en: 'LaTeX of the plant P(s)'}
  amplitude: {pt: 'LaTeX da amplitude A do degrau', en: 'LaTeX of the step amplitude A'}
ask:
  gain:
    prompt: {pt: 'Qual é o ganho DC $K = P(0)$ da planta?', en: 'What is the DC gain $K = P(0)$ of the plant?'}
    mistakes: {numerator: {pt: 'Esse é o numerador de $P(s)$ com o denominador mônico; o ganho DC é $P(0)$.', en: 'That is the numerator of $P(s)$ with a monic denominator; the DC gain is $P(0)$.'}}
  time_constant:
    prompt: {pt: 'Qual é a constante de tempo $\tau$ (s)?', en: 'What is the time constant $\tau$ (s)?'}
    mistakes: {pole: {pt: 'Esse é o módulo do polo, $1/\tau$; escreva $P(s) = K/(\tau s + 1)$.', en: 'That is the magnitude of the pole, $1/\tau$; write $P(s) = K/(\tau s + 1)$.'}}
  settling_time:
    prompt: {pt: 'Qual é o tempo de acomodação $t_s$ (critério de 2 %, em s)?', en: 'What is the settling time $t_s$ (2 % criterion, in s)?'}
    mistakes:
      5-percent: {pt: '$3\tau$ é o critério de 5 %; o de 2 % é $t_s = 4\tau$.', en: '$3\tau$ is the 5 % criterion; the 2 % one is $t_s = 4\tau$.'}
      pole: {pt: 'Use a constante de tempo, não o polo: $t_s = 4\tau$.', en: 'Use the time constant, not the pole: $t_s = 4\tau$.'}
  final_value:
    prompt: {pt: 'Para que valor tende $y(t)$?', en: 'What does $y(t)$ tend to?'}
    mistakes:
      amplitude-missing: {pt: 'Esse é $K$; o degrau tem amplitude $A$: $y_{ss} = K A$.', en: 'That is $K$; the step has amplitude $A$: $y_{ss} = K A$.'}
      input: {pt: 'A saída não segue o degrau: $y_{ss} = K A$.', en: 'The output does not follow the step: $y_{ss} = K A$.'}
explain:
  form:
    title: {pt: 'Forma padrão', en: 'Standard form'}
    body:
      pt: &form '$$P(s) = {{plant}} = \frac{K}{\tau s + 1}, \qquad K = {{K}}, \quad \tau = {{tau}}$$'
      en: *form
  response:
    title: {pt: 'Resposta ao degrau', en: 'Step response'}
    body:
      pt: '$$y(t) = K A \left(1 - e^{-t/\tau}\right) \longrightarrow y_{ss} = K A = {{final}}$$
        Em $t = \tau$, $y$ alcança 63,2 % de $y_{ss}$; como $e^{-4} < 2\,\%$, $t_s = 4\tau = {{ts}}$ s.'
      en: '$$y(t) = K A \left(1 - e^{-t/\tau}\right) \longrightarrow y_{ss} = K A = {{final}}$$
        At $t = \tau$, $y$ reaches 63.2 % of $y_{ss}$; as $e^{-4} < 2\,\%$, $t_s = 4\tau = {{ts}}$ s.'
figures:
  step: {pt: 'Resposta ao degrau de amplitude $A$.', en: 'Response to the step of amplitude $A$.'}
""")

    def solve(self, ctx) -> Solution:
        plant = sympy.sympify(ctx.expr("plant"))
        try:
            P = lti.as_tf(plant, "P")
        except UserError as exc:
            raise bank_error(ctx, "setup.plant", exc.message) from None
        if P.num.degree() != 0 or P.den.degree() != 1:
            raise bank_error(ctx, "setup.plant", f"expected b/(s + a), got {sympy.factor(P.expr)}")
        d1, d0 = P.den.all_coeffs()
        if not (d0 / d1 > 0):
            raise Reject("stable", f"the pole {-d0 / d1} is not in the left half plane")
        A = setup_number(ctx, "amplitude")
        return Solution(plant=plant, P=P, K=P.num.as_expr() / d0, tau=d1 / d0, A=sympy.Integer(1) if A is None else A)

    def verify(self, ctx, sol: Solution) -> list:
        if not ctx.control_oracles:
            return []
        import control
        import numpy as np

        plant = control.tf(float_coeffs(sol.P.num), float_coeffs(sol.P.den))  # the bank's, not K/(tau s + 1)
        tau, final = ffloat(sol.tau), ffloat(sol.K * sol.A)
        t, y = control.step_response(ffloat(sol.A) * plant, T=np.linspace(0.0, 4 * tau, 401))
        pairs = {"DC gain": (ffloat(sol.K), control.dcgain(plant)), "pole": (-1 / tau, control.poles(plant)[0].real),
                 "y(tau)": (final * (1 - math.exp(-1)), y[100]), "y(4 tau)": (final * (1 - math.exp(-4)), y[400])}
        for name, (exact, numeric) in pairs.items():
            if not close(exact, float(numeric), 1e-6, 1e-9):
                raise OracleDisagreement(f"{name}: exact {exact}, python-control {numeric}")
        return [OracleCheck("step-response", "python-control: DC gain, pole, y(tau) and y(4 tau) of the simulated step response agree")]

    def values(self, ctx, sol: Solution) -> dict:
        return {"plant": tf_tex(sol.plant), "amplitude": tex(sol.A)}

    def ask(self, ctx, sol: Solution, values: dict) -> list:
        t, qs, pole = self.texts(ctx), [], 1 / sol.tau
        asked = {  # question: value, its solution as "$lhs = value$ unit", the mistakes
            "gain": (sol.K, "K = P(0)", "", [("numerator", sol.K * pole)]),
            "time_constant": (sol.tau, "\\tau", " s", [("pole", pole)]),
            "settling_time": (4 * sol.tau, "t_s = 4\\tau", " s", [("5-percent", 3 * sol.tau), ("pole", 4 * pole)]),
            "final_value": (sol.K * sol.A, "y_{ss} = K A", "", [("amplitude-missing", sol.K), ("input", sol.A)])}
        for qid in filter(ctx.asked, asked):
            value, lhs, unit, wrong = asked[qid]
            c = Candidates(t, qid)
            for mid, mistaken in wrong:
                c.add(mid, mistaken)
            answer = {"type": "number", "expected": fmt(value), "rtol": 1e-3, "mistakes": c.specs(value, same_number(1e-3), fmt)}
            solution = t.each(lambda lang: f"${lhs} = {approx_tex(value, lang)}${unit}")
            qs.append(self.question(ctx, qid, answer, t(f"ask.{qid}.prompt"), solution, values))
        return qs

    def figures(self, ctx, sol: Solution) -> list:
        t = self.texts(ctx)
        return [step_figure("step", [(sol.A * sol.P.expr, t.same("$y(t)$"), None)], t("figures.step"))]

    def explain(self, ctx, sol: Solution, figures: dict) -> list:
        t = self.texts(ctx)
        form = t("explain.form.body", plant=tf_tex(sol.plant), K=tex(sol.K), tau=tex(sol.tau))
        response = t("explain.response.body", final=t.each(lambda lang: approx_tex(sol.K * sol.A, lang)),
                     ts=t.each(lambda lang: approx_tex(4 * sol.tau, lang)))
        return [Step(title=t("explain.form.title"), body=form),
                Step(title=t("explain.response.title"), body=response, figure="step")]


KIND = FirstOrder()
