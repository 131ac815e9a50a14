"""Kind `ess`: steady-state error, with sensor dynamics and a prefilter, as in the course notes.

The loop: Y = G/(1 + HG) R, Z = H Y, E = R − Z, and R = F R̂ (F = 1 unless the setup gives it).
Setup: ``G`` (required), optional ``H`` (sensor) and ``F`` (prefilter), ``input`` (step, ramp,
parabola, or a list of them; the first is "the" input of the questions e_ss, y_ss, e_y_ss).

Questions: the type of H·G, Kp, Kv, Ka, e_ss of E = R − Z (for the input, or for each of the
three unit inputs), whether the loop is stable and whether e(t) settles, the transfer functions
E/R and Y/R, and with a sensor: y_ss and ê_ss = lim (r̂ − y) with F = 1 (or the setup's F) and
with F = H, and the prefilter F = H that makes y follow r̂ as z follows r.

Exact values come from `exgen.engine.lti`; every variant is checked against `exgen.oracle.oracle_ess`
(python-control: feedback, dcgain, poles) for every prefilter and input it uses. Known wrong
answers: 1/Kv where 1/(1+Kp) applies and vice versa, 1/Kp, the error of z instead of y, the
type or constant of G instead of H·G, the sensor ignored, a steady state claimed for an
unstable loop. Figures: the response to the input (python-control simulation, floats only
there) with the steady-state error marked.
"""

from __future__ import annotations

import math

import sympy
from sympy import Poly, Symbol, oo

from exgen.engine import lti
from exgen.model.errors import UserError
from exgen.kinds import OracleDisagreement, Reject
from exgen.kinds.pd import nice_horizon
from exgen.kinds.routh import (
    cached_build,
    finalize_mistakes,
    fmt,
    in_bank_order,
    latex,
    latex_poly,
    mistake,
    roots_en,
    roots_pt,
    table_view,
    tf_display,
    text,
)
from exgen.model.memo import Memo
from exgen.engine.routh import routh_table
from exgen.model.variant import Figure, OracleCheck, Question, Step, Variant

NAME = "ess"

DESCRIPTION = {
    "pt": "Erro estacionário: tipo do sistema, constantes Kp, Kv, Ka, erro ao degrau, à rampa e à "
          "parábola; com dinâmica do sensor H(s): o erro de z versus o comportamento de y, e o "
          "pré-filtro F = H",
    "en": "Steady-state error: system type, constants Kp, Kv, Ka, error to a step, a ramp and a "
          "parabola; with sensor dynamics H(s): the error of z versus the behaviour of y, and the "
          "prefilter F = H",
}

INPUT_NAMES = ("step", "ramp", "parabola")

SETUP_VARIABLES = ("s",)

SETUP_SCHEMA = {
    "type": "object",
    "required": ["G"],
    "properties": {
        "G": {"type": ["string", "number"], "x-variables": ["s"],
              "x-expected-type": "an expression in s, e.g. 5/(s+1)"},
        "H": {"type": ["string", "number"], "x-variables": ["s"],
              "x-expected-type": "an expression in s (the sensor), e.g. (s+1)/(s(s+50))"},
        "F": {"type": ["string", "number"], "x-variables": ["s"],
              "x-expected-type": "an expression in s (the prefilter)"},
        "input": {"x-expr": False,
                  "anyOf": [{"enum": list(INPUT_NAMES)},
                            {"type": "array", "minItems": 1, "uniqueItems": True,
                             "items": {"enum": list(INPUT_NAMES)}}],
                  "x-expected": "step, ramp or parabola, or a list of them"},
    },
    "additionalProperties": False,
}

FILTERS_SCHEMA = {
    "type": "object",
    "properties": {
        "stable_nominal": {"type": "boolean"},
        "system_type": {"anyOf": [{"type": "integer", "minimum": 0},
                                  {"type": "array", "minItems": 1, "items": {"type": "integer", "minimum": 0}}],
                        "x-expected": "a type (0, 1, 2, ...) or a list of them"},
        "finite_error": {"type": "boolean"},
    },
    "additionalProperties": False,
}

QUESTIONS = {
    "type": {"pt": "o tipo do sistema (de H·G)", "en": "the system type (of H·G)"},
    "Kp": {"pt": "a constante de erro de posição Kp", "en": "the position error constant Kp"},
    "Kv": {"pt": "a constante de erro de velocidade Kv", "en": "the velocity error constant Kv"},
    "Ka": {"pt": "a constante de erro de aceleração Ka", "en": "the acceleration error constant Ka"},
    "e_ss": {"pt": "o erro estacionário de e = r − z para a entrada", "en": "the steady-state error of e = r − z for the input"},
    "e_ss_step": {"pt": "o erro estacionário ao degrau unitário", "en": "the steady-state error to a unit step"},
    "e_ss_ramp": {"pt": "o erro estacionário à rampa unitária", "en": "the steady-state error to a unit ramp"},
    "e_ss_parabola": {"pt": "o erro estacionário à parábola unitária", "en": "the steady-state error to a unit parabola"},
    "stable": {"pt": "se a malha fechada é estável (sim/não)", "en": "whether the closed loop is stable (yes/no)"},
    "steady_state": {"pt": "se e(t) tende a um valor finito (sim/não)", "en": "whether e(t) tends to a finite value (yes/no)"},
    "E_R": {"pt": "a função de transferência E(s)/R(s)", "en": "the transfer function E(s)/R(s)"},
    "Y_R": {"pt": "a função de transferência Y(s)/R(s)", "en": "the transfer function Y(s)/R(s)"},
    "y_ss": {"pt": "o valor final de y (com F = 1 ou o F dado)", "en": "the final value of y (with F = 1 or the given F)"},
    "e_y_ss": {"pt": "o erro estacionário de ê = r̂ − y (com F = 1 ou o F dado)",
               "en": "the steady-state error of ê = r̂ − y (with F = 1 or the given F)"},
    "y_ss_H": {"pt": "o valor final de y com o pré-filtro F = H", "en": "the final value of y with the prefilter F = H"},
    "e_y_ss_H": {"pt": "o erro estacionário de ê = r̂ − y com F = H", "en": "the steady-state error of ê = r̂ − y with F = H"},
    "prefilter": {"pt": "o pré-filtro F(s) que faz y seguir r̂ como z segue r", "en": "the prefilter F(s) that makes y follow r̂ as z follows r"},
}

CONTEXT = {
    "G": {"pt": "G(s) em LaTeX", "en": "G(s) in LaTeX"},
    "H": {"pt": "H(s) em LaTeX (1 sem sensor)", "en": "H(s) in LaTeX (1 without a sensor)"},
    "F": {"pt": "F(s) em LaTeX (1 sem pré-filtro)", "en": "F(s) in LaTeX (1 without a prefilter)"},
    "HG": {"pt": "H(s)G(s) em LaTeX", "en": "H(s)G(s) in LaTeX"},
    "delta": {"pt": "o polinômio característico da malha fechada em LaTeX", "en": "the closed-loop characteristic polynomial in LaTeX"},
    "input": {"pt": "a (primeira) entrada, por extenso", "en": "the (first) input, in words"},
    "input_r": {"pt": "a (primeira) entrada em LaTeX, r(t) = ...", "en": "the (first) input in LaTeX, r(t) = ..."},
    "inputs": {"pt": "todas as entradas, por extenso", "en": "all the inputs, in words"},
    "has_sensor": {"pt": "verdadeiro quando há H(s)", "en": "true when there is an H(s)"},
    "has_prefilter": {"pt": "verdadeiro quando há F(s)", "en": "true when there is an F(s)"},
}

S = Symbol("s")

_INPUT_WORDS = {"step": ("degrau unitário", "unit step"), "ramp": ("rampa unitária", "unit ramp"),
                "parabola": ("parábola unitária", "unit parabola")}
_INPUT_R = {"step": "r(t) = 1", "ramp": "r(t) = t", "parabola": r"r(t) = \tfrac{t^2}{2}"}
_CONST = {"step": "Kp", "ramp": "Kv", "parabola": "Ka"}
_CONST_TEX = {"Kp": "K_p", "Kv": "K_v", "Ka": "K_a"}
_FORMULA = {"step": r"\frac{1}{1 + K_p}", "ramp": r"\frac{1}{K_v}", "parabola": r"\frac{1}{K_a}"}


def _where(ctx, key: str):
    return ctx.exercise.locations.get(key)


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


def _val_tex(x) -> str:
    if x == oo:
        return r"\infty"
    if x == -oo:
        return r"-\infty"
    return latex(x)


_TF_TEX = Memo(20000)


def _tf_tex(tf: lti.TF) -> str:
    """LaTeX of a transfer function, factored (memoized: the same few recur in a build)."""
    # Polys hash cheaply; srepr of both expressions was a large part of a build
    return _TF_TEX.get((tf.num, tf.den), lambda: latex(tf_display(tf)))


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


# ---------------------------------------------------------------------------------------------


@cached_build
def build(ctx):
    """Solve, verify with the oracle, build the Variant (see the module docstring)."""
    setup = ctx.exercise.setup
    filters = ctx.exercise.filters
    raw_input = setup.get("input", "step")
    inputs = [raw_input] if isinstance(raw_input, str) else list(raw_input)
    first = inputs[0]
    G = ctx.expr("G")
    H = ctx.expr("H") if "H" in setup else None
    F = ctx.expr("F") if "F" in setup else None
    g = lti.as_tf(G, "G", params=())
    h = lti.as_tf(H, "H", params=()) if H is not None else None
    f = lti.as_tf(F, "F", params=()) if F is not None else None
    sensor = h is not None and not (h.num.as_expr() == h.den.as_expr())
    for qid in ("y_ss", "e_y_ss", "y_ss_H", "e_y_ss_H", "prefilter"):
        if ctx.asked(qid) and h is None:
            raise UserError(f"{ctx.exercise.id}.questions.{qid}: this question needs a sensor (setup H)",
                            _where(ctx, f"questions.{qid}"))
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

    # ---- oracle (python-control)
    from exgen.oracle import oracle_ess

    checks = []
    combos = [(kind, f, res[kind], "F") for kind in sorted(wanted)]
    if res_H is not None:
        combos.append((first, h, res_H, "H"))
    for kind, filt, rr, label in (combos if ctx.control_oracles else ()):
        o = oracle_ess(_blocks(g), _blocks(h), _blocks(filt), kind)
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

    lp = r.loop
    values = {
        "G": _tf_tex(g),
        "H": _tf_tex(h) if h is not None else "1",
        "F": _tf_tex(f) if f is not None else "1",
        "HG": _tf_tex(lp.L),
        "delta": latex_poly(lp.delta.as_expr()),
        "input": text(ctx, *_INPUT_WORDS[first]),
        "input_r": _INPUT_R[first],
        "inputs": text(ctx, _join_pt([_INPUT_WORDS[k][0] for k in inputs]), _join_en([_INPUT_WORDS[k][1] for k in inputs])),
        "has_sensor": h is not None,
        "has_prefilter": f is not None,
    }
    questions = []
    Z = "z" if sensor else "y"
    LT = "H(s)G(s)" if h is not None else "G(s)"
    # --- type
    if ctx.asked("type"):
        ms = []
        if h is not None:
            tg = lti.system_type(g)
            ms.append(mistake("mistake:type-of-G", str(tg),
                              "O tipo que importa é o da malha aberta H(s)G(s) (número de polos de H·G em s = 0), não o de G(s) sozinha.",
                              "The type that matters is that of the open loop H(s)G(s) (number of poles of H·G at s = 0), not that of G(s) alone.", ctx))
        spec = {"type": "integer", "expected": str(r.type), "mistakes": ms}
        questions.append(_q(ctx, "type", spec,
                            text(ctx, f"Qual é o tipo do sistema (número de polos de ${LT}$ em $s = 0$)?",
                                 f"What is the system type (number of poles of ${LT}$ at $s = 0$)?"),
                            {lang: f"Tipo {r.type}." if lang == "pt" else f"Type {r.type}." for lang in ctx.languages}, values))
    # --- constants
    const_defs = {"Kp": (0, rf"\lim_{{s \to 0}} {LT}"), "Kv": (1, rf"\lim_{{s \to 0}} s\,{LT}"),
                  "Ka": (2, rf"\lim_{{s \to 0}} s^2 {LT}")}
    for name in ("Kp", "Kv", "Ka"):
        if not ctx.asked(name):
            continue
        value = getattr(r, name)
        ms = []
        if res_G is not None:
            ms.append(mistake("mistake:constant-of-G", fmt(getattr(res_G, name)),
                              f"{name} se calcula com a malha aberta H(s)G(s), não com G(s) sozinha.",
                              f"{name} is computed from the open loop H(s)G(s), not from G(s) alone.", ctx))
        spec = {"type": "number", "expected": fmt(value), "mistakes": ms}
        k, lim = const_defs[name]
        word_pt = {"Kp": "posição", "Kv": "velocidade", "Ka": "aceleração"}[name]
        word_en = {"Kp": "position", "Kv": "velocity", "Ka": "acceleration"}[name]
        questions.append(_q(ctx, name, spec,
                            text(ctx, f"Quanto vale a constante de erro de {word_pt} ${_CONST_TEX[name]}$? (Escreva oo ou ∞ para infinito.)",
                                 f"What is the {word_en} error constant ${_CONST_TEX[name]}$? (Write oo or ∞ for infinity.)"),
                            {lang: f"${_CONST_TEX[name]} = {lim} = {_val_tex(value)}$" for lang in ctx.languages}, values))
    # --- e_ss
    for qid, kind in [("e_ss", first)] + [(f"e_ss_{k}", k) for k in INPUT_NAMES]:
        if not ctx.asked(qid):
            continue
        rr = res[kind]
        questions.append(_q(ctx, qid, _ess_spec(ctx, rr, kind, res_G if h is not None else None, sensor),
                            _ess_prompt(ctx, kind, sensor),
                            {lang: f"$e_{{ss}} = {_FORMULA[kind]} = {_val_tex(rr.e_ss)}$" for lang in ctx.languages}, values))
    # --- stability and settling
    if ctx.asked("stable"):
        yes = st.verdict == "stable"
        ms = []
        coeffs = [sympy.sympify(c) for c in lp.delta.all_coeffs()]
        if not yes and st.verdict == "marginal":
            ms.append(mistake("mistake:marginal-as-stable", "yes",
                              "Há polos simples sobre o eixo imaginário: a malha é marginalmente estável (oscila), não estável.",
                              "There are simple poles on the imaginary axis: the loop is marginally stable (it oscillates), not stable.", ctx))
        elif not yes and all(c > 0 for c in coeffs) and len(coeffs) == lp.delta.degree() + 1:
            ms.append(mistake("mistake:positive-coefficients", "yes",
                              "Todos os coeficientes positivos não bastam: a primeira coluna de Routh troca de sinal.",
                              "All coefficients positive is not enough: the Routh first column changes sign.", ctx))
        spec = {"type": "yesno", "expected": "yes" if yes else "no", "mistakes": ms}
        questions.append(_q(ctx, "stable", spec,
                            text(ctx, "A malha fechada é estável?", "Is the closed loop stable?"),
                            text(ctx, "Sim." if yes else "Não.", "Yes." if yes else "No."), values))
    if ctx.asked("steady_state"):
        finite = st.verdict == "stable" and r.e_ss is not None and r.e_ss not in (oo, -oo)
        ms = []
        if st.verdict != "stable":
            ms.append(mistake("mistake:unstable-no-steady-state", "yes",
                              "A malha fechada não é estável: e(t) não converge e o teorema do valor final não se aplica (o limite de sE(s) não tem significado).",
                              "The closed loop is not stable: e(t) does not converge and the final value theorem does not apply (the limit of sE(s) means nothing).", ctx))
        elif not finite:
            ms.append(mistake("mistake:unbounded-error", "yes",
                              f"Com tipo {r.type}, o erro à {_INPUT_WORDS[first][0]} cresce sem limite: s·E(s) ainda tem polo em s = 0.",
                              f"With type {r.type} the error to a {_INPUT_WORDS[first][1]} grows without bound: s·E(s) still has a pole at s = 0.", ctx))
        spec = {"type": "yesno", "expected": "yes" if finite else "no", "mistakes": ms}
        questions.append(_q(ctx, "steady_state", spec,
                            text(ctx, f"Para a entrada ${_INPUT_R[first]}$, o erro $e(t) = r(t) - {Z}(t)$ tende a um valor finito?",
                                 f"For the input ${_INPUT_R[first]}$, does the error $e(t) = r(t) - {Z}(t)$ tend to a finite value?"),
                            text(ctx, "Sim." if finite else "Não.", "Yes." if finite else "No."), values))
    # --- transfer functions
    if ctx.asked("E_R"):
        ms = []
        if sensor:
            ms.append(mistake("mistake:ignoring-sensor", fmt(lti.closed_loop(g).E_R.expr),
                              "Com sensor, E/R = 1/(1 + H(s)G(s)); H não pode ser omitido.",
                              "With a sensor, E/R = 1/(1 + H(s)G(s)); H cannot be left out.", ctx))
        ms.append(mistake("mistake:z-over-r", fmt(lp.Z_R.expr),
                          f"Essa é {Z.upper()}/R = H·G/(1 + H·G); E/R = 1 − {Z.upper()}/R = 1/(1 + H·G).",
                          f"That is {Z.upper()}/R = H·G/(1 + H·G); E/R = 1 − {Z.upper()}/R = 1/(1 + H·G).", ctx))
        spec = {"type": "tf", "expected": fmt(lp.E_R.expr), "variable": "s", "names": ["s"], "mistakes": ms}
        questions.append(_q(ctx, "E_R", spec,
                            text(ctx, f"Escreva $E(s)/R(s)$, com $E = R - {Z.upper()}$.", f"Write $E(s)/R(s)$, with $E = R - {Z.upper()}$."),
                            {lang: f"$\\frac{{E(s)}}{{R(s)}} = \\frac{{1}}{{1 + H(s)G(s)}} = {_tf_tex(lp.E_R)}$" for lang in ctx.languages}, values))
    if ctx.asked("Y_R"):
        ms = []
        if sensor:
            ms.append(mistake("mistake:z-for-y", fmt(lp.Z_R.expr),
                              "Essa é Z/R = H·G/(1 + H·G); a saída é Y = G/(1 + H·G)·R (Z = H·Y é a medida do sensor).",
                              "That is Z/R = H·G/(1 + H·G); the output is Y = G/(1 + H·G)·R (Z = H·Y is the sensor's reading).", ctx))
            ms.append(mistake("mistake:ignoring-sensor", fmt(lti.closed_loop(g).Y_R.expr),
                              "Com sensor, Y/R = G/(1 + H(s)G(s)); H não pode ser omitido.",
                              "With a sensor, Y/R = G/(1 + H(s)G(s)); H cannot be left out.", ctx))
        spec = {"type": "tf", "expected": fmt(lp.Y_R.expr), "variable": "s", "names": ["s"], "mistakes": ms}
        questions.append(_q(ctx, "Y_R", spec,
                            text(ctx, "Escreva $Y(s)/R(s)$.", "Write $Y(s)/R(s)$."),
                            {lang: f"$\\frac{{Y(s)}}{{R(s)}} = \\frac{{G(s)}}{{1 + H(s)G(s)}} = {_tf_tex(lp.Y_R)}$" for lang in ctx.languages}, values))
    # --- output with the sensor
    fpt = "o pré-filtro $F(s)$" if f is not None else "$F = 1$, isto é, $R = \\hat R$"
    fen = "the prefilter $F(s)$" if f is not None else "$F = 1$, that is $R = \\hat R$"
    if ctx.asked("y_ss"):
        z_ss = _final(lp.Z_R * lp.F, first)
        ms = [mistake("mistake:z-for-y", fmt(z_ss),
                      "Esse é o valor final de z (a medida do sensor), não o de y: com sensor, Y = G/(1 + HG)·R.",
                      "That is the final value of z (the sensor's reading), not of y: with a sensor, Y = G/(1 + HG)·R.", ctx)]
        r_final = {"step": sympy.Integer(1), "ramp": oo, "parabola": oo}[first]
        ms.append(mistake("mistake:y-tracks-r", fmt(r_final),
                          "y não segue r: o tipo de H·G diz como z (não y) se comporta em relação a r.",
                          "y does not follow r: the type of H·G tells how z (not y) behaves with respect to r.", ctx))
        spec = {"type": "number", "expected": fmt(r.y_ss), "mistakes": ms}
        questions.append(_q(ctx, "y_ss", spec,
                            text(ctx, f"Para $\\hat r(t)$ {_INPUT_WORDS[first][0]} (com {fpt}), para que valor tende $y(t)$? (Escreva oo ou ∞ se crescer sem limite.)",
                                 f"For $\\hat r(t)$ a {_INPUT_WORDS[first][1]} (with {fen}), what does $y(t)$ tend to? (Write oo or ∞ if it grows without bound.)"),
                            {lang: f"$y_{{ss}} = \\lim_{{s \\to 0}} s\\,Y(s) = {_val_tex(r.y_ss)}$" for lang in ctx.languages}, values))
    if ctx.asked("e_y_ss"):
        ms = [mistake("mistake:z-error-for-y", fmt(r.e_ss),
                      "Esse é o erro de z (e = r − z). Com dinâmica do sensor, nada se afirma sobre y a partir dele: calcule Ê = R̂ − Y = (1 + G(H − F))/(1 + HG)·R̂.",
                      "That is the error of z (e = r − z). With sensor dynamics it says nothing about y: compute Ê = R̂ − Y = (1 + G(H − F))/(1 + HG)·R̂.", ctx)]
        spec = {"type": "number", "expected": fmt(r.e_y_ss), "mistakes": ms}
        questions.append(_q(ctx, "e_y_ss", spec,
                            text(ctx, f"Com {fpt}, quanto vale o erro estacionário $\\hat e_{{ss}}$ de $\\hat e(t) = \\hat r(t) - y(t)$ para $\\hat r(t)$ {_INPUT_WORDS[first][0]}? (Escreva oo ou ∞ se crescer sem limite.)",
                                 f"With {fen}, what is the steady-state error $\\hat e_{{ss}}$ of $\\hat e(t) = \\hat r(t) - y(t)$ for $\\hat r(t)$ a {_INPUT_WORDS[first][1]}? (Write oo or ∞ if it grows without bound.)"),
                            {lang: f"$\\hat e_{{ss}} = \\lim_{{s \\to 0}} s\\,\\hat E(s) = {_val_tex(r.e_y_ss)}$" for lang in ctx.languages}, values))
    if ctx.asked("y_ss_H"):
        ms = [mistake("mistake:forgot-prefilter", fmt(res_1.y_ss) if res_1.y_ss is not None else "oo",
                      "Esse é o valor sem pré-filtro (F = 1); com F = H, Y/R̂ = H·G/(1 + H·G).",
                      "That is the value without a prefilter (F = 1); with F = H, Y/R̂ = H·G/(1 + H·G).", ctx)]
        spec = {"type": "number", "expected": fmt(res_H.y_ss), "mistakes": ms}
        questions.append(_q(ctx, "y_ss_H", spec,
                            text(ctx, f"Com o pré-filtro $F(s) = H(s)$ e $\\hat r(t)$ {_INPUT_WORDS[first][0]}, para que valor tende $y(t)$? (Escreva oo ou ∞ se crescer sem limite.)",
                                 f"With the prefilter $F(s) = H(s)$ and $\\hat r(t)$ a {_INPUT_WORDS[first][1]}, what does $y(t)$ tend to? (Write oo or ∞ if it grows without bound.)"),
                            {lang: f"$y_{{ss}} = {_val_tex(res_H.y_ss)}$" for lang in ctx.languages}, values))
    if ctx.asked("e_y_ss_H"):
        ms = [mistake("mistake:forgot-prefilter", fmt(res_1.e_y_ss) if res_1.e_y_ss is not None else "oo",
                      "Esse é o erro sem pré-filtro (F = 1); com F = H, Ê/R̂ = E/R = 1/(1 + H·G).",
                      "That is the error without a prefilter (F = 1); with F = H, Ê/R̂ = E/R = 1/(1 + H·G).", ctx)]
        spec = {"type": "number", "expected": fmt(res_H.e_y_ss), "mistakes": ms}
        questions.append(_q(ctx, "e_y_ss_H", spec,
                            text(ctx, f"Com o pré-filtro $F(s) = H(s)$, quanto vale $\\hat e_{{ss}}$ para $\\hat r(t)$ {_INPUT_WORDS[first][0]}? (Escreva oo ou ∞ se crescer sem limite.)",
                                 f"With the prefilter $F(s) = H(s)$, what is $\\hat e_{{ss}}$ for $\\hat r(t)$ a {_INPUT_WORDS[first][1]}? (Write oo or ∞ if it grows without bound.)"),
                            {lang: f"$\\hat e_{{ss}} = e_{{ss}} = {_val_tex(res_H.e_y_ss)}$" for lang in ctx.languages}, values))
    if ctx.asked("prefilter"):
        ms = [mistake("mistake:inverse-sensor", fmt(1 / h.expr),
                      "F = 1/H não dá Y/R̂ = Z/R; a escolha das notas é F(s) = H(s), que deixa Ê/R̂ = E/R = 1/(1 + HG).",
                      "F = 1/H does not give Y/R̂ = Z/R; the notes' choice is F(s) = H(s), which leaves Ê/R̂ = E/R = 1/(1 + HG).", ctx),
              mistake("mistake:no-prefilter", "1",
                      "Sem pré-filtro (F = 1), o tipo de H·G não diz nada sobre y; com F(s) = H(s), Y/R̂ = Z/R.",
                      "Without a prefilter (F = 1) the type of H·G says nothing about y; with F(s) = H(s), Y/R̂ = Z/R.", ctx)]
        spec = {"type": "tf", "expected": fmt(h.expr), "variable": "s", "names": ["s"], "mistakes": ms}
        questions.append(_q(ctx, "prefilter", spec,
                            text(ctx, "Que pré-filtro $F(s)$, com $R = F\\hat R$, faz $Y/\\hat R = Z/R$ (e portanto $\\hat E/\\hat R = E/R$)?",
                                 "Which prefilter $F(s)$, with $R = F\\hat R$, makes $Y/\\hat R = Z/R$ (and so $\\hat E/\\hat R = E/R$)?"),
                            {lang: f"$F(s) = H(s) = {_tf_tex(h)}$" for lang in ctx.languages}, values))

    steps, figures = _steps(ctx, g, h, f, sensor, inputs, first, res, res_H, res_1, values)
    statement = ctx.render(ctx.exercise.statement, **values)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=statement, questions=in_bank_order(ctx, questions), steps=tuple(steps), figures=tuple(figures),
        checks=tuple(checks),
    )


def _poles_pt(n: int) -> str:
    return "nenhum polo" if n == 0 else "1 polo" if n == 1 else f"{n} polos"


def _poles_en(n: int) -> str:
    return "no pole" if n == 0 else "1 pole" if n == 1 else f"{n} poles"


def _join_pt(words):
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " e " + words[-1]


def _join_en(words):
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def _q(ctx, qid, spec, default_prompt, solution, values) -> Question:
    spec = finalize_mistakes(spec)
    prompt = ctx.render(ctx.prompt(qid, default_prompt), **values)
    return Question(id=qid, prompt=prompt, answer=spec, points=ctx.points(qid), solution=solution)


def _ess_prompt(ctx, kind, sensor):
    z = "z" if sensor else "y"
    return text(ctx, f"Qual é o erro estacionário $e_{{ss}}$ de $e(t) = r(t) - {z}(t)$ para ${_INPUT_R[kind]}$ ({_INPUT_WORDS[kind][0]})? (Escreva oo ou ∞ se o erro crescer sem limite.)",
                f"What is the steady-state error $e_{{ss}}$ of $e(t) = r(t) - {z}(t)$ for ${_INPUT_R[kind]}$ (a {_INPUT_WORDS[kind][1]})? (Write oo or ∞ if the error grows without bound.)")


def _ess_spec(ctx, rr, kind, res_G, sensor) -> dict:
    ms = []
    Kp, Kv, Ka = rr.Kp, rr.Kv, rr.Ka
    if kind == "step":
        ms.append(mistake("mistake:1/Kp", fmt(_inv(Kp)),
                          "Ao degrau, e_ss = 1/(1 + Kp), não 1/Kp.", "For a step, e_ss = 1/(1 + Kp), not 1/Kp.", ctx))
        ms.append(mistake("mistake:1/Kv-for-step", fmt(_inv(Kv)),
                          "1/Kv é o erro à rampa; ao degrau, e_ss = 1/(1 + Kp).",
                          "1/Kv is the error to a ramp; for a step, e_ss = 1/(1 + Kp).", ctx))
    elif kind == "ramp":
        ms.append(mistake("mistake:1/(1+Kp)-for-ramp", fmt(_one_plus_inv(Kp)),
                          "1/(1 + Kp) é o erro ao degrau; à rampa, e_ss = 1/Kv.",
                          "1/(1 + Kp) is the error to a step; for a ramp, e_ss = 1/Kv.", ctx))
        ms.append(mistake("mistake:1/(1+Kv)", fmt(_one_plus_inv(Kv)),
                          "À rampa, e_ss = 1/Kv (não 1/(1 + Kv)).", "For a ramp, e_ss = 1/Kv (not 1/(1 + Kv)).", ctx))
    else:
        ms.append(mistake("mistake:1/Kv-for-parabola", fmt(_inv(Kv)),
                          "1/Kv é o erro à rampa; à parábola, e_ss = 1/Ka.",
                          "1/Kv is the error to a ramp; for a parabola, e_ss = 1/Ka.", ctx))
        ms.append(mistake("mistake:1/(1+Ka)", fmt(_one_plus_inv(Ka)),
                          "À parábola, e_ss = 1/Ka (não 1/(1 + Ka)).", "For a parabola, e_ss = 1/Ka (not 1/(1 + Ka)).", ctx))
    if res_G is not None and sensor:
        try:
            rg = lti.ess(res_G.loop.G, None, None, kind)
        except UserError:  # pragma: no cover - G alone in unity feedback is ill-posed
            rg = None
        if rg is not None and rg.e_ss is not None:
            ms.append(mistake("mistake:ignoring-sensor", fmt(rg.e_ss),
                              "Esse é o erro com realimentação unitária; com o sensor, E/R = 1/(1 + H(s)G(s)).",
                              "That is the error with unity feedback; with the sensor, E/R = 1/(1 + H(s)G(s)).", ctx))
    return {"type": "number", "expected": fmt(rr.e_ss), "mistakes": ms}


# ---------------------------------------------------------------------------------------------
# worked steps and figures


def _steps(ctx, g, h, f, sensor, inputs, first, res, res_H, res_1, values):
    r = res[first]
    lp = r.loop
    st = r.stability
    steps = []
    figures = []
    LT = "H(s)G(s)" if h is not None else "G(s)"
    if h is not None:
        body = (f"$$H(s)G(s) = {_tf_tex(lp.L)}$$"
                f"$$\\frac{{Y}}{{R}} = \\frac{{G}}{{1 + HG}} = {_tf_tex(lp.Y_R)}, \\qquad "
                f"\\frac{{Z}}{{R}} = \\frac{{HG}}{{1 + HG}} = {_tf_tex(lp.Z_R)}, \\qquad "
                f"\\frac{{E}}{{R}} = \\frac{{1}}{{1 + HG}} = {_tf_tex(lp.E_R)}$$")
        if f is not None:
            body += (f"$$\\frac{{Y}}{{\\hat R}} = \\frac{{GF}}{{1 + HG}} = {_tf_tex(lp.Y_Rhat)}, \\qquad "
                     f"\\frac{{\\hat E}}{{\\hat R}} = \\frac{{1 + G(H - F)}}{{1 + HG}} = {_tf_tex(lp.Ehat_Rhat)}$$")
        steps.append(Step(title=text(ctx, "Funções de transferência da malha", "Loop transfer functions"),
                          body=text(ctx, "Com $Z = HY$ e $E = R - Z$:" + body, "With $Z = HY$ and $E = R - Z$:" + body)))
    else:
        body = (f"$$\\frac{{Y}}{{R}} = \\frac{{G}}{{1 + G}} = {_tf_tex(lp.Y_R)}, \\qquad "
                f"\\frac{{E}}{{R}} = \\frac{{1}}{{1 + G}} = {_tf_tex(lp.E_R)}$$")
        steps.append(Step(title=text(ctx, "Funções de transferência da malha", "Loop transfer functions"),
                          body=text(ctx, "Realimentação unitária ($H = 1$, $z = y$):" + body,
                                    "Unity feedback ($H = 1$, $z = y$):" + body)))
    # stability
    delta = lp.delta.as_expr()
    tab = None
    try:
        if lp.delta.degree() >= 1:
            tab = routh_table(Poly(delta, S), S)
    except UserError:  # pragma: no cover - irrational coefficients are refused by as_tf's checks
        tab = None
    dtex = latex_poly(delta)
    if st.verdict == "stable":
        concl_pt = "nenhuma troca de sinal na primeira coluna: a malha fechada é estável e o teorema do valor final se aplica."
        concl_en = "no sign change in the first column: the closed loop is stable and the final value theorem applies."
    elif st.verdict == "marginal":
        concl_pt = f"{roots_pt(st.jw)} sobre o eixo imaginário: a malha fechada é marginalmente estável; $e(t)$ oscila e não há valor final."
        concl_en = f"{roots_en(st.jw)} on the imaginary axis: the closed loop is marginally stable; $e(t)$ oscillates and has no final value."
    else:
        concl_pt = (f"{roots_pt(st.rhp)} no semiplano direito: a malha fechada é instável; os sinais crescem sem limite e o "
                    "teorema do valor final não se aplica (não há regime permanente).")
        concl_en = (f"{roots_en(st.rhp)} in the right half plane: the closed loop is unstable; the signals grow without bound and "
                    "the final value theorem does not apply (there is no steady state).")
    steps.append(Step(
        title=text(ctx, "Estabilidade da malha fechada", "Closed-loop stability"),
        body=text(ctx, f"Polinômio característico (sem cancelamentos entre blocos): $$\\Delta(s) = {dtex}$$ Tabela de Routh: {concl_pt}",
                  f"Characteristic polynomial (no cancellation between blocks): $$\\Delta(s) = {dtex}$$ Routh table: {concl_en}"),
        table=table_view(ctx, tab) if tab is not None else None))
    # type and constants
    L = lp.L
    steps.append(Step(
        title=text(ctx, "Tipo do sistema", "System type"),
        body=text(ctx, f"${LT} = {_tf_tex(L)}$ tem {_poles_pt(r.type)} em $s = 0$: o sistema é do **tipo {r.type}**.",
                  f"${LT} = {_tf_tex(L)}$ has {_poles_en(r.type)} at $s = 0$: the system is of **type {r.type}**.")))
    consts = (f"$$K_p = \\lim_{{s \\to 0}} {LT} = {_val_tex(r.Kp)}, \\quad K_v = \\lim_{{s \\to 0}} s\\,{LT} = {_val_tex(r.Kv)}, "
              f"\\quad K_a = \\lim_{{s \\to 0}} s^2 {LT} = {_val_tex(r.Ka)}$$")
    steps.append(Step(title=text(ctx, "Constantes de erro", "Error constants"), body=text(ctx, consts, consts)))
    # e_ss for each input
    if st.verdict == "stable":
        parts_pt, parts_en = [], []
        for kind in [k for k in INPUT_NAMES if k in res]:
            rr = res[kind]
            k = lti.INPUTS[kind]
            sk = "s" if k == 1 else f"s^{{{k}}}"
            lim = f"e_{{ss}} = \\lim_{{s \\to 0}} s \\cdot \\frac{{1}}{{1 + {LT}}} \\cdot \\frac{{1}}{{{sk}}} = {_FORMULA[kind]} = {_val_tex(rr.e_ss)}"
            reason = rr.reasons.get("e_ss")
            parts_pt.append(f"- {_INPUT_WORDS[kind][0].capitalize()} (${_INPUT_R[kind]}$): $${lim}$$" + (f" ({reason.pt})" if rr.e_ss in (oo, -oo) and reason else ""))
            parts_en.append(f"- {_INPUT_WORDS[kind][1].capitalize()} (${_INPUT_R[kind]}$): $${lim}$$" + (f" ({reason.en})" if rr.e_ss in (oo, -oo) and reason else ""))
        steps.append(Step(title=text(ctx, "Erro estacionário (teorema do valor final)", "Steady-state error (final value theorem)"),
                          body=text(ctx, "\n".join(parts_pt), "\n".join(parts_en)),
                          figure=None))
        shown = next((k for k in inputs if k in res and res[k].e_ss is not None
                      and res[k].e_ss not in (oo, -oo, 0)), first)
        fig = _response_figure(ctx, "response", lp.Z_R, shown, res[shown].e_ss, sensor, None)
        if fig is not None:
            figures.append(fig)
            steps[-1] = Step(title=steps[-1].title, body=steps[-1].body, figure="response")
    else:
        reason = r.reasons.get("e_ss")
        steps.append(Step(title=text(ctx, "Erro estacionário", "Steady-state error"),
                          body=text(ctx, f"Não há erro estacionário: {reason.pt if reason else ''}.",
                                    f"There is no steady-state error: {reason.en if reason else ''}.")))
    # the output with a sensor
    if h is not None and sensor and st.verdict == "stable":
        wpt, wen = _INPUT_WORDS[first]
        fdesc_pt = "com o pré-filtro $F(s)$" if f is not None else "com $F = 1$ ($R = \\hat R$)"
        fdesc_en = "with the prefilter $F(s)$" if f is not None else "with $F = 1$ ($R = \\hat R$)"
        body_pt = (f"O tipo de $HG$ prevê $z$, não $y$. Para $\\hat r$ {wpt}, {fdesc_pt}: "
                   f"$$y_{{ss}} = \\lim_{{s \\to 0}} s\\,\\frac{{G F}}{{1 + HG}}\\hat R(s) = {_val_tex(r.y_ss)}, \\qquad "
                   f"\\hat e_{{ss}} = \\lim_{{s \\to 0}} s\\,\\frac{{1 + G(H - F)}}{{1 + HG}}\\hat R(s) = {_val_tex(r.e_y_ss)}$$")
        body_en = (f"The type of $HG$ predicts $z$, not $y$. For $\\hat r$ a {wen}, {fdesc_en}: "
                   f"$$y_{{ss}} = \\lim_{{s \\to 0}} s\\,\\frac{{G F}}{{1 + HG}}\\hat R(s) = {_val_tex(r.y_ss)}, \\qquad "
                   f"\\hat e_{{ss}} = \\lim_{{s \\to 0}} s\\,\\frac{{1 + G(H - F)}}{{1 + HG}}\\hat R(s) = {_val_tex(r.e_y_ss)}$$")
        fig = _response_figure(ctx, "response_y", lp.Y_Rhat, first, r.e_y_ss, sensor, "y")
        steps.append(Step(title=text(ctx, "A saída y com dinâmica do sensor", "The output y with sensor dynamics"),
                          body=text(ctx, body_pt, body_en), figure=fig.name if fig is not None else None))
        if fig is not None:
            figures.append(fig)
        if res_H is not None or ctx.asked("prefilter"):
            rh = res_H if res_H is not None else lti.ess(g, h, h, first)
            body_pt = (f"Com $F(s) = H(s) = {_tf_tex(h)}$: $\\frac{{Y}}{{\\hat R}} = \\frac{{HG}}{{1 + HG}} = \\frac{{Z}}{{R}}$ e "
                       f"$\\frac{{\\hat E}}{{\\hat R}} = \\frac{{1}}{{1 + HG}} = \\frac{{E}}{{R}}$, logo "
                       f"$$\\hat e_{{ss}} = e_{{ss}} = {_val_tex(rh.e_y_ss)}, \\qquad y_{{ss}} = {_val_tex(rh.y_ss)}.$$ "
                       "O comportamento de $y$ em relação a $\\hat r$ é o de $z$ em relação a $r$.")
            body_en = (f"With $F(s) = H(s) = {_tf_tex(h)}$: $\\frac{{Y}}{{\\hat R}} = \\frac{{HG}}{{1 + HG}} = \\frac{{Z}}{{R}}$ and "
                       f"$\\frac{{\\hat E}}{{\\hat R}} = \\frac{{1}}{{1 + HG}} = \\frac{{E}}{{R}}$, so "
                       f"$$\\hat e_{{ss}} = e_{{ss}} = {_val_tex(rh.e_y_ss)}, \\qquad y_{{ss}} = {_val_tex(rh.y_ss)}.$$ "
                       "The behaviour of $y$ with respect to $\\hat r$ is that of $z$ with respect to $r$.")
            fig = _response_figure(ctx, "response_prefilter", rh.loop.Y_Rhat, first, rh.e_y_ss, sensor, "yH")
            steps.append(Step(title=text(ctx, "Pré-filtro F = H", "Prefilter F = H"), body=text(ctx, body_pt, body_en),
                              figure=fig.name if fig is not None else None))
            if fig is not None:
                figures.append(fig)
    return steps, figures


def _sig(x: float, digits: int = 6) -> float:
    if x == 0 or not math.isfinite(x):
        return 0.0 if x == 0 else x
    v = float(f"{x:.{digits}g}")
    return 0.0 if v == 0 else v


def _expm_small(M):
    """exp(M) for a small matrix: scaling and squaring with a degree-18 Taylor polynomial (pure
    numpy; LAPACK-based expm is slower than this for the 2x2 .. 8x8 matrices of a figure)."""
    import numpy as np

    norm = float(np.max(np.sum(np.abs(M), axis=1))) if M.size else 0.0
    j = max(0, int(math.ceil(math.log2(norm / 0.25))) if norm > 0.25 else 0)
    X = M / (2.0 ** j)
    term = np.eye(M.shape[0])
    E = term.copy()
    for i in range(1, 19):
        term = term @ X / i
        E = E + term
    for _ in range(j):
        E = E @ E
    return E


def _simulate(T: lti.TF, k: int, t):
    """y(t) for Y(s) = T(s)/s^k (T proper): the impulse response of the strictly proper
    N(s)/(D(s) s^k) in controllable canonical form, y(t_j) = C exp(A t_j) B, stepped with one
    matrix exponential on the uniform grid `t`. Floats: figures only."""
    import numpy as np

    num = [float(c) for c in T.num.all_coeffs()]
    den = [float(c) for c in (T.den * Poly(S ** k, S)).all_coeffs()]
    lead = den[0]
    den = [c / lead for c in den]
    num = [c / lead for c in num]
    n = len(den) - 1
    if n < 1 or len(num) > n:
        return None
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1, :] = -np.array(den[1:][::-1])
    B = np.zeros(n)
    B[-1] = 1.0
    C = np.zeros(n)
    asc = num[::-1]
    C[: len(asc)] = asc
    dt = float(t[1] - t[0])
    Phi = _expm_small(A * dt)
    x = B.copy()
    out = np.empty(len(t))
    for j in range(len(t)):
        out[j] = C @ x
        x = Phi @ x
    return out


def _response_figure(ctx, name, T: lti.TF, kind, err, sensor, which):
    """The response of the output (z, or y) to the unit input, simulated with python-control,
    with the steady-state error marked at the end of the window when it is finite and nonzero."""
    import numpy as np

    den = [float(c) for c in T.den.all_coeffs()]
    poles = np.roots(den) if len(den) > 1 else np.array([])
    slow = [abs(p.real) for p in poles if abs(p) > 1e-9]
    sigma = min(slow) if slow else 1.0
    t_end = nice_horizon(min(max(6.0 / sigma, 2.0), 200.0))
    t = np.linspace(0.0, t_end, 301)
    k = lti.INPUTS[kind]
    u = t ** (k - 1) / math.factorial(k - 1)
    y = _simulate(T, k, t)
    if y is None or not np.all(np.isfinite(y)):
        return None
    if which is None:
        lab = "$z(t)$" if sensor else "$y(t)$"
        rlab = "$r(t)$"
    else:
        lab = "$y(t)$"
        rlab = r"$\hat r(t)$"
    series = [{"label": {lang: rlab for lang in ctx.languages}, "y": [_sig(v) for v in u], "style": "dashed"},
              {"label": {lang: lab for lang in ctx.languages}, "y": [_sig(v) for v in y]}]
    data = {"t": [_sig(v) for v in t], "series": series,
            "xlabel": {lang: "t (s)" for lang in ctx.languages}}
    if err is not None and err not in (oo, -oo) and err != 0:
        e = float(sympy.N(err, 20))
        r_end = float(u[-1])
        elab = "$e_{ss}$" if which is None else r"$\hat e_{ss}$"
        data["mark"] = {"t": _sig(t_end), "y0": _sig(r_end - e), "y1": _sig(r_end),
                        "label": {lang: elab for lang in ctx.languages}}
    if which is None:
        sig_pt = sig_en = "$z(t)$" if sensor else "$y(t)$"
    elif which == "y":
        sig_pt = sig_en = "$y(t)$"
    else:
        sig_pt, sig_en = "$y(t)$ (com $F = H$)", "$y(t)$ (with $F = H$)"
    to_pt = {"step": "ao degrau unitário", "ramp": "à rampa unitária", "parabola": "à parábola unitária"}[kind]
    to_en = {"step": "a unit step", "ramp": "a unit ramp", "parabola": "a unit parabola"}[kind]
    mark_pt = "; o erro estacionário está marcado" if "mark" in data else ""
    mark_en = "; the steady-state error is marked" if "mark" in data else ""
    caption = text(ctx, f"Resposta de {sig_pt} {to_pt} (simulação numérica){mark_pt}.",
                   f"Response of {sig_en} to {to_en} (numerical simulation){mark_en}.")
    return Figure(name=name, kind="response", data=data, caption=caption)
