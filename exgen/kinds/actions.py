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

Every variant is checked with python-control (``exgen.oracle``): closed-loop poles or
characteristic polynomial, zeros, system type, K_v and the steady-state errors (at sample values
of the symbols for a symbolic variant).
"""

from __future__ import annotations

import sympy
from sympy import Rational, Symbol

from exgen.engine import design

from exgen.engine import lti
from exgen.model.errors import UserError
from exgen.kinds import OracleDisagreement, Reject
from exgen.kinds.pd import (
    display,
    S,
    CONTROLLER_TEX,
    Kit,
    approx_tex,
    bank_error,
    cand,
    check_asked,
    close,
    cnum,
    distinct_mistakes,
    ffloat,
    float_coeffs,
    fmt,
    gain_aliases,
    make_question,
    memoized,
    match_roots,
    mistakes_spec,
    nice_horizon,
    pz_figure,
    rational,
    same_expr,
    same_list,
    same_number,
    same_plain,
    simulate,
    step_figure,
    tex,
    tf_tex,
    tf_value,
)
from exgen.model.variant import OracleCheck, Step, Variant

NAME = "actions"
DESCRIPTION = {
    "pt": "Efeito das ações P, PI, PD e PID numa planta de 2ª ordem: ramo direto, malha fechada, "
          "ordem, tipo, zeros acrescentados, erro estacionário à rampa",
    "en": "Effect of P, PI, PD and PID actions on a second-order plant: forward path, closed loop, "
          "order, type, added zeros, steady-state ramp error",
}

KP, KI, KD = Symbol("K_P"), Symbol("K_I"), Symbol("K_D")
ZETA, WN = Symbol("zeta"), Symbol("omega_n")
CONTROLLERS = ("P", "PI", "PD", "PID")
GAIN_VARS = ["K_P", "K_I", "K_D"]
PLANT_VARS = ["s", "zeta", "omega_n"]

_EXPR = {"type": ["string", "number"], "x-variables": GAIN_VARS,
         "x-expected": "a number or an expression in the parameters (K_P, K_I, K_D stay symbols)"}

SETUP_SCHEMA = {
    "type": "object",
    "required": ["controller", "plant"],
    "properties": {
        "controller": {"enum": list(CONTROLLERS)},
        "plant": {"type": "string", "x-variables": PLANT_VARS,
                  "x-expected": "the plant b/(s^2 + a1 s + a0) as text"},
        "KP": dict(_EXPR),
        "KI": dict(_EXPR),
        "KD": dict(_EXPR),
        "rtol": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.2},
    },
    "additionalProperties": False,
}

FILTERS_SCHEMA = {
    "type": "object",
    "properties": {"stable_nominal": {"type": "boolean"}},
    "additionalProperties": False,
}

QUESTIONS = {
    "forward": {"pt": "função de transferência do ramo direto G(s) = K(s)P(s)",
                "en": "forward-path transfer function G(s) = K(s)P(s)"},
    "closed_loop": {"pt": "função de transferência de malha fechada T(s)", "en": "closed-loop transfer function T(s)"},
    "characteristic": {"pt": "polinômio característico de malha fechada", "en": "closed-loop characteristic polynomial"},
    "order": {"pt": "ordem do sistema em malha fechada (inteiro)", "en": "order of the closed loop (integer)"},
    "type": {"pt": "tipo do sistema (de G = KP, inteiro)", "en": "system type (of G = KP, integer)"},
    "zeros": {"pt": "zeros acrescentados pelo controlador (lista; expressão para PI/PD simbólicos)",
              "en": "zeros added by the controller (list; an expression for symbolic PI/PD)"},
    "zero_count": {"pt": "número de zeros acrescentados (inteiro)", "en": "number of added zeros (integer)"},
    "ess_ramp": {"pt": "erro estacionário à rampa unitária", "en": "steady-state error to a unit ramp"},
    "ess_step": {"pt": "erro estacionário ao degrau unitário", "en": "steady-state error to a unit step"},
}

CONTEXT = {
    "plant": {"pt": "LaTeX da planta P(s)", "en": "LaTeX of the plant P(s)"},
    "controller": {"pt": "LaTeX de K(s)", "en": "LaTeX of K(s)"},
    "controller_name": {"pt": "nome da ação de controle", "en": "name of the control action"},
    "action": {"pt": "sigla: P, PI, PD ou PID", "en": "acronym: P, PI, PD or PID"},
    "KP": {"pt": "LaTeX de K_P", "en": "LaTeX of K_P"},
    "KI": {"pt": "LaTeX de K_I", "en": "LaTeX of K_I"},
    "KD": {"pt": "LaTeX de K_D", "en": "LaTeX of K_D"},
    "gains": {"pt": "LaTeX dos ganhos numéricos (ex.: K_P = 2,\\ K_I = 1)",
              "en": "LaTeX of the numeric gains (e.g. K_P = 2,\\ K_I = 1)"},
}

_NAMES = {
    "P": ("proporcional (P)", "proportional (P)"),
    "PI": ("proporcional-integral (PI)", "proportional-integral (PI)"),
    "PD": ("proporcional-derivativa (PD)", "proportional-derivative (PD)"),
    "PID": ("proporcional-integral-derivativa (PID)", "proportional-integral-derivative (PID)"),
}

_USES = {"P": ("KP",), "PI": ("KP", "KI"), "PD": ("KP", "KD"), "PID": ("KP", "KI", "KD")}
_SYMBOL = {"KP": KP, "KI": KI, "KD": KD}


def _controller_tf(kind: str, kp, ki, kd):
    """K(s) as (numerator, denominator) polynomials in s."""
    if kind == "P":
        return kp, sympy.Integer(1)
    if kind == "PI":
        return kp * S + ki, S
    if kind == "PD":
        return kd * S + kp, sympy.Integer(1)
    return kd * S**2 + kp * S + ki, S


def _gain(ctx, key: str):
    if key not in ctx.exercise.setup:
        return _SYMBOL[key]
    v = sympy.sympify(ctx.expr(key, variables=tuple(GAIN_VARS)))
    if v.has(S):
        raise bank_error(ctx, f"setup.{key}", "a gain must not depend on s")
    return v


_SAMPLES = (
    {ZETA: Rational(1, 2), WN: Rational(2), KP: Rational(3), KI: Rational(2), KD: Rational(1)},
    {ZETA: Rational(7, 10), WN: Rational(3), KP: Rational(10), KI: Rational(1), KD: Rational(2)},
    {ZETA: Rational(3, 5), WN: Rational(1), KP: Rational(4), KI: Rational(1, 2), KD: Rational(3)},
)


@memoized
def build(ctx) -> Variant:
    kit = Kit(ctx.languages)
    setup = ctx.exercise.setup
    kind = setup["controller"]
    rtol = float(setup.get("rtol", 1e-3))
    for key in ("KP", "KI", "KD"):
        if key in setup and key not in _USES[kind]:
            raise bank_error(ctx, f"setup.{key}", f"a {kind} controller has no {key}")
    plant = sympy.sympify(ctx.expr("plant", variables=tuple(PLANT_VARS)))
    try:
        pc = design.plant_coefficients(plant)
    except UserError as exc:
        raise bank_error(ctx, "setup.plant", exc.message) from None
    b, a1, a0 = pc.b, pc.a1, pc.a0
    kp = _gain(ctx, "KP")
    ki = _gain(ctx, "KI") if "KI" in _USES[kind] else sympy.Integer(0)
    kd = _gain(ctx, "KD") if "KD" in _USES[kind] else sympy.Integer(0)
    knum, kden = _controller_tf(kind, kp, ki, kd)
    K = rational(knum, kden)
    P = rational(b, S**2 + a1 * S + a0)
    symbols = set().union(*(sympy.sympify(x).free_symbols for x in (b, a1, a0, kp, ki, kd)))
    symbolic = bool(symbols)
    for x, name in ((kp, "KP"), (ki, "KI"), (kd, "KD")):
        if name in _USES[kind] and not x.free_symbols and x == 0:
            raise bank_error(ctx, f"setup.{name}", "the gain must not be zero (use another controller)")

    # ---- exact engine
    knum_poly = sympy.Poly(knum, S)  # built once (a Poly is immutable)
    common = sympy.gcd(knum_poly, P.den) if not symbolic else sympy.Integer(1)
    if not symbolic and sympy.Poly(common, S).degree() > 0:
        raise Reject("cancellation", f"a zero of K(s) cancels a pole of P(s): {sympy.factor(common.as_expr())}")
    G = lti.forward_path(K, P)
    loop = lti.closed_loop(G)
    delta = loop.delta
    T = loop.Y_R
    order = delta.degree()
    typ = lti.system_type(G)
    st = lti.stability(delta)
    if st.stable is False:
        if ctx.exercise.filters.get("stable_nominal") or ctx.asked("ess_ramp") or ctx.asked("ess_step"):
            raise Reject("stable_nominal", f"closed loop {st.verdict}")
    added = knum_poly.degree()
    zeros_exact = None
    if not symbolic:
        zeros_exact = sympy.roots(knum_poly, multiple=True)
        if len(zeros_exact) != added:
            raise Reject("zeros", "zeros of K(s) not found exactly")
    ramp = lti.ess(G, input="ramp") if ctx.asked("ess_ramp") else None
    step = lti.ess(G, input="step") if ctx.asked("ess_step") else None
    if (ctx.asked("ess_ramp") and ramp.e_ss is None) or (ctx.asked("ess_step") and step.e_ss is None):
        raise Reject("stable_nominal", "no steady state")

    available = dict.fromkeys(QUESTIONS)
    if symbolic and kind == "PID":
        available.pop("zeros")
    check_asked(ctx, available, f"the controller is {kind}" + (" with symbolic gains" if symbolic else ""))

    checks = [] if not ctx.control_oracles else _oracle(kind, b, a1, a0, kp, ki, kd, G, T, delta, typ, zeros_exact, ramp, step, symbolic, knum)

    values = {
        "plant": tf_tex(plant), "controller": f"K(s) = {CONTROLLER_TEX[kind]}",
        "controller_name": kit.t(*_NAMES[kind]), "action": kind,
        "KP": tex(kp), "KI": tex(ki), "KD": tex(kd),
        "gains": ",\\ ".join(f"{n} = {tex(v)}" for n, v in (("K_P", kp), ("K_I", ki), ("K_D", kd))
                             if n.replace("_", "") in _USES[kind] and not sympy.sympify(v).free_symbols),
    }
    names = sorted({x.name for x in symbols} | {"s"})
    aliases = dict(gain_aliases("K_P", "K_I", "K_D"), wn="omega_n", w_n="omega_n")
    aliases = {k: v for k, v in aliases.items() if v in names}
    qs = _questions(ctx, kit, kind, values, rtol, b, a1, a0, kp, ki, kd, K, P, G, T, delta, order, typ,
                    added, zeros_exact, ramp, step, symbolic, names, aliases)
    steps, figures = _steps(ctx, kit, kind, b, a1, a0, kp, ki, kd, K, P, G, T, delta, order, typ, added,
                            zeros_exact, ramp, st, symbolic, knum)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=ctx.render(ctx.exercise.statement, **values), questions=tuple(qs),
        steps=tuple(steps), figures=tuple(figures), checks=tuple(checks),
    )


# ---------------------------------------------------------------------------------- oracle


def _numeric_sample(symbols, kind, b, a1, a0, kp, ki, kd):
    """Values of the symbols at which the loop is stable (exact test), for the numeric check."""
    for sample in _SAMPLES:
        sub = {x: sample.get(x, Rational(3, 2)) for x in symbols}
        vals = [sympy.sympify(v).xreplace(sub) for v in (b, a1, a0, kp, ki, kd)]
        nb, na1, na0, nkp, nki, nkd = vals
        kn, kd_ = _controller_tf(kind, nkp, nki, nkd)
        G = lti.forward_path(rational(kn, kd_), rational(nb, S**2 + na1 * S + na0))
        try:
            if lti.stability(lti.closed_loop(G).delta).stable:
                return sub
        except UserError:
            continue
    return None


def _oracle(kind, b, a1, a0, kp, ki, kd, G, T, delta, typ, zeros_exact, ramp, step, symbolic, knum):
    from exgen import oracle

    symbols = sorted(set().union(*(sympy.sympify(x).free_symbols for x in (b, a1, a0, kp, ki, kd))),
                     key=lambda x: x.name)
    if symbols:
        sub = _numeric_sample(symbols, kind, b, a1, a0, kp, ki, kd)
        if sub is None:  # pragma: no cover - the samples make the notes' loops stable
            raise OracleDisagreement("no stable sample of the symbolic loop to check numerically")
    else:
        sub = {}
    nb, na1, na0, nkp, nki, nkd = (sympy.sympify(v).xreplace(sub) for v in (b, a1, a0, kp, ki, kd))
    Gn = G.expr.xreplace(sub)
    Tn = T if not sub else T.expr.xreplace(sub)  # numeric: T itself, not its expression re-read
    dn = sympy.Poly(delta.as_expr().xreplace(sub), S)
    detail = []
    if kind in ("P", "PD"):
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
    from fractions import Fraction

    if sub:
        num, den = sympy.fraction(sympy.together(Gn))
        num, den = sympy.Poly(num, S), sympy.Poly(den, S)
    else:  # G in lowest terms: the coefficients together(G.expr) has, without re-reading it
        num, den = G.num, G.den
    exact_blocks = tuple([Fraction(int(c.p), int(c.q)) for c in x.all_coeffs()] for x in (num, den))
    o = oracle.oracle_ess(exact_blocks, None, None, "ramp", outputs=False)
    if o.get("ill_posed"):
        raise OracleDisagreement("python-control finds the loop ill-posed")
    if o["type"] != typ:
        raise OracleDisagreement(f"system type: exact {typ}, python-control {o['type']}")
    if o["verdict"] == "stable":
        ex = ramp if (not symbols and ramp is not None) else lti.ess(Gn, input="ramp")
        if not _same_value(ex.Kv, o["Kv"]) or not _same_value(ex.e_ss, o["e_ss"]) or not _same_value(ex.Kp, o["Kp"]):
            raise OracleDisagreement(f"Kp, Kv, ramp e_ss: exact {ex.Kp}, {ex.Kv}, {ex.e_ss}; "
                                     f"python-control {o['Kp']}, {o['Kv']}, {o['e_ss']}")
        detail.append("type, Kp, Kv and the ramp error (dcgain)")
    else:
        detail.append("type (dcgain)")
    import numpy as np

    kn = sympy.Poly(sympy.sympify(knum).xreplace(sub), S)
    if kn.degree() > 0:
        nz = np.roots([cnum(c).real for c in kn.all_coeffs()])
        if zeros_exact is not None and not match_roots(zeros_exact, nz, 1e-6):
            raise OracleDisagreement(f"zeros of K(s): exact {zeros_exact}, numpy {nz}")
    text = "python-control: " + "; ".join(detail)
    if symbols:
        text += " at sample values of " + ", ".join(x.name for x in symbols)
    return [OracleCheck("closed-loop", text)]


def _same_value(exact, num) -> bool:
    import math

    if exact is None or num is None:
        return exact is None and num is None
    e = sympy.sympify(exact)
    if e in (sympy.oo, -sympy.oo):
        return math.isinf(num) and (num > 0) == (e == sympy.oo)
    if math.isinf(num):
        return False
    return close(cnum(e).real, float(num), 1e-6, 1e-9)


# ---------------------------------------------------------------------------------- questions


def _questions(ctx, kit, kind, values, rtol, b, a1, a0, kp, ki, kd, K, P, G, T, delta, order, typ,
               added, zeros_exact, ramp, step, symbolic, names, aliases):
    t = kit.t
    L = kit.langs
    qs = []
    plant_type = lti.system_type(P)
    plant_order = 2

    def spec_of(type_, value, cands, same, extra=None):
        kept = distinct_mistakes(value, cands, same)
        answer = {"type": type_, "expected": fmt(value) if type_ != "integer" else str(int(value)),
                  "mistakes": mistakes_spec(kit, kept, (lambda v: str(int(v))) if type_ == "integer" else fmt)}
        if type_ in ("tf", "polynomial", "expression"):
            answer["names"] = list(names)
            if aliases:
                answer["aliases"] = dict(aliases)
            answer["rtol"] = rtol
            if type_ != "expression":
                answer["variable"] = "s"
        elif type_ == "number":
            answer["rtol"] = rtol
        if extra:
            answer.update(extra)
        return answer

    if ctx.asked("forward"):
        c = []
        if kind in ("PI", "PID"):
            c.append(cand("missing-integrator", rational(sympy.Poly(_controller_tf(kind, kp, ki, kd)[0], S).as_expr() * b,
                                                         S**2 + a1 * S + a0).expr,
                          "Faltou o integrador: $K_I/s$ põe um polo em $s = 0$ no ramo direto, "
                          "$K(s) = (\\ldots)/s$.",
                          "The integrator is missing: $K_I/s$ puts a pole at $s = 0$ in the forward path, "
                          "$K(s) = (\\ldots)/s$."))
        if kind == "PD":
            c.append(cand("pd-swapped", rational(b * (kp * S + kd), S**2 + a1 * S + a0).expr,
                          "Os ganhos estão trocados: $K(s) = K_P + K_D s$.",
                          "The gains are swapped: $K(s) = K_P + K_D s$."))
        if kind == "PI":
            c.append(cand("pi-swapped", rational(b * (ki * S + kp), S * (S**2 + a1 * S + a0)).expr,
                          "Os ganhos estão trocados: $K(s) = (K_P s + K_I)/s$.",
                          "The gains are swapped: $K(s) = (K_P s + K_I)/s$."))
        c.append(cand("closed-instead-of-forward", T.expr,
                      "Esta é a malha fechada $T = G/(1+G)$; o ramo direto é só $G(s) = K(s)P(s)$.",
                      "This is the closed loop $T = G/(1+G)$; the forward path is just $G(s) = K(s)P(s)$."))
        answer = spec_of("tf", G.expr, c, same_expr(rtol))
        prompt = t("Qual é a função de transferência do ramo direto $G(s) = K(s)P(s)$?",
                   "What is the forward-path transfer function $G(s) = K(s)P(s)$?")
        qs.append(make_question(ctx, kit, "forward", prompt, answer,
                                kit.same_text(f"$G(s) = {tex(display(G))}$"), values))

    if ctx.asked("closed_loop"):
        c = [cand("open-loop", G.expr,
                  "Este é o ramo direto $G(s)$; em malha fechada com realimentação unitária, $T = G/(1 + G)$.",
                  "This is the forward path $G(s)$; with unity feedback the closed loop is $T = G/(1 + G)$."),
             cand("positive-feedback", rational(G.num.as_expr() * 1, (G.den - G.num).as_expr()).expr,
                  "Sinal errado: a realimentação é negativa, $T = G/(1 + G)$, não $G/(1 - G)$.",
                  "Wrong sign: the feedback is negative, $T = G/(1 + G)$, not $G/(1 - G)$."),
             cand("error-tf", rational(G.den.as_expr(), (G.den + G.num).as_expr()).expr,
                  "Essa é a função do erro $E/R = 1/(1 + G)$; pede-se $Y/R = G/(1 + G)$.",
                  "That is the error function $E/R = 1/(1 + G)$; $Y/R = G/(1 + G)$ is asked.")]
        answer = spec_of("tf", T.expr, c, same_expr(rtol))
        prompt = t("Qual é a função de transferência de malha fechada $T(s) = Y(s)/R(s)$?",
                   "What is the closed-loop transfer function $T(s) = Y(s)/R(s)$?")
        qs.append(make_question(ctx, kit, "closed_loop", prompt, answer,
                                kit.same_text(f"$T(s) = {tex(display(T))}$"), values))

    if ctx.asked("characteristic"):
        dexpr = delta.as_expr()
        c = [cand("open-loop-denominator", G.den.as_expr(),
                  "Este é o denominador de $G(s)$; o de malha fechada é $\\text{den}(G) + \\text{num}(G)$.",
                  "This is the denominator of $G(s)$; the closed-loop one is $\\text{den}(G) + \\text{num}(G)$."),
             cand("char-sign", (G.den - G.num).as_expr(),
                  "Sinal errado: $1 + G(s) = 0$ dá $\\text{den}(G) + \\text{num}(G) = 0$.",
                  "Wrong sign: $1 + G(s) = 0$ gives $\\text{den}(G) + \\text{num}(G) = 0$.")]
        answer = spec_of("polynomial", dexpr, c, same_expr(rtol))
        prompt = t("Qual é o polinômio característico de malha fechada?",
                   "What is the closed-loop characteristic polynomial?")
        qs.append(make_question(ctx, kit, "characteristic", prompt, answer,
                                kit.same_text(f"${tex(dexpr)} = 0$"), values))

    if ctx.asked("order"):
        c = []
        if kind in ("PI", "PID"):
            c.append(cand("order-unchanged", plant_order,
                          f"O integrador do {kind} acrescenta um polo em $s = 0$: a ordem passa de 2 para 3.",
                          f"The integrator of the {kind} adds a pole at $s = 0$: the order goes from 2 to 3."))
        if kind == "PID":
            c.append(cand("pid-order-plus-two", plant_order + 2,
                          "O PID acrescenta dois zeros, mas um só polo (em $s = 0$): a ordem sobe de 1.",
                          "The PID adds two zeros but a single pole (at $s = 0$): the order goes up by 1."))
        if kind == "PD":
            c.append(cand("pd-order-plus-one", plant_order + 1,
                          "O PD acrescenta um zero, nenhum polo: a ordem não muda.",
                          "The PD adds a zero and no pole: the order does not change."))
        answer = spec_of("integer", sympy.Integer(order), c, same_plain)
        prompt = t("Qual é a ordem do sistema em malha fechada?", "What is the order of the closed-loop system?")
        qs.append(make_question(ctx, kit, "order", prompt, answer,
                                t(f"Ordem {order} (grau do polinômio característico).",
                                  f"Order {order} (degree of the characteristic polynomial)."), values))

    if ctx.asked("type"):
        c = []
        if kind in ("PI", "PID"):
            c.append(cand("type-unchanged", plant_type,
                          "O integrador do controlador ($K_I/s$) é um polo em $s = 0$ no ramo direto: o tipo aumenta em 1.",
                          "The controller's integrator ($K_I/s$) is a pole at $s = 0$ in the forward path: the type goes up by 1."))
        else:
            c.append(cand("type-plus-one", plant_type + 1,
                          f"A ação {kind} não tem integrador: o tipo de $G = KP$ é o da planta.",
                          f"The {kind} action has no integrator: the type of $G = KP$ is the plant's."))
        answer = spec_of("integer", sympy.Integer(typ), c, same_plain)
        prompt = t("Qual é o tipo do sistema (número de polos de $G(s) = K(s)P(s)$ em $s = 0$)?",
                   "What is the system type (number of poles of $G(s) = K(s)P(s)$ at $s = 0$)?")
        qs.append(make_question(ctx, kit, "type", prompt, answer, t(f"Tipo {typ}.", f"Type {typ}."), values))

    if ctx.asked("zeros"):
        if symbolic:
            if kind == "PI":
                z, inv = -ki / kp, -kp / ki
            elif kind == "PD":
                z, inv = -kp / kd, -kd / kp
            else:  # P: no zero; asked -> bank error
                raise UserError(f"exercise '{ctx.exercise.id}': a P controller adds no zero; ask zero_count",
                                ctx.exercise.locations.get("questions.zeros"))
            c = [cand("zero-inverted", inv,
                      "Invertido: o zero é a raiz do numerador de $K(s)$.",
                      "Inverted: the zero is the root of the numerator of $K(s)$."),
                 cand("zero-sign", -z, "Sinal errado: o zero fica no semiplano esquerdo para ganhos positivos.",
                      "Wrong sign: the zero is in the left half plane for positive gains.")]
            answer = spec_of("expression", z, c, same_expr(rtol))
            prompt = t("Onde fica o zero acrescentado pelo controlador?", "Where is the zero added by the controller?")
            qs.append(make_question(ctx, kit, "zeros", prompt, answer, kit.same_text(f"$s = {tex(z)}$"), values))
        else:
            c = []
            knum_poly = sympy.Poly(_controller_tf(kind, kp, ki, kd)[0], S)
            if knum_poly.degree() >= 1:
                rev = sympy.Poly(list(reversed(knum_poly.all_coeffs())), S)
                if rev.degree() == knum_poly.degree():
                    c.append(cand("zeros-inverted", sympy.roots(rev, multiple=True),
                                  "Invertido: os zeros são as raízes do numerador de $K(s)$ "
                                  + {"PI": "($K_P s + K_I = 0$).", "PD": "($K_D s + K_P = 0$).",
                                     "PID": "($K_D s^2 + K_P s + K_I = 0$)."}.get(kind, "."),
                                  "Inverted: the zeros are the roots of the numerator of $K(s)$ "
                                  + {"PI": "($K_P s + K_I = 0$).", "PD": "($K_D s + K_P = 0$).",
                                     "PID": "($K_D s^2 + K_P s + K_I = 0$)."}.get(kind, ".")))
            kept = distinct_mistakes(zeros_exact, c, same_list(rtol))
            answer = {"type": "list", "expected": ", ".join(fmt(z) for z in zeros_exact) if zeros_exact else "none",
                      "rtol": rtol, "mistakes": mistakes_spec(kit, kept, lambda v: ", ".join(fmt(z) for z in v))}
            if not zeros_exact:
                answer["expected"] = "[]"
            prompt = t("Quais zeros o controlador acrescenta? (lista; use $j$ para a unidade imaginária; "
                       "escreva `nenhum` se não houver)",
                       "Which zeros does the controller add? (a list; use $j$ for the imaginary unit; "
                       "write `none` if there is none)")
            sol = {lang: ("$s = " + ",\\ ".join(approx_tex(z, lang) for z in zeros_exact) + "$") if zeros_exact
                   else ("Nenhum." if lang == "pt" else "None.") for lang in L}
            qs.append(make_question(ctx, kit, "zeros", prompt, answer, sol, values))

    if ctx.asked("zero_count"):
        c = []
        if kind == "PID":
            c.append(cand("pid-one-zero", 1, "O numerador $K_D s^2 + K_P s + K_I$ é de 2º grau: dois zeros.",
                          "The numerator $K_D s^2 + K_P s + K_I$ is of second degree: two zeros."))
        if kind in ("PI", "PD"):
            c.append(cand("no-zero", 0, f"O numerador de $K(s)$ do {kind} é de 1º grau: um zero.",
                          f"The numerator of the {kind}'s $K(s)$ is of first degree: one zero."))
        answer = spec_of("integer", sympy.Integer(added), c, same_plain)
        prompt = t("Quantos zeros o controlador acrescenta?", "How many zeros does the controller add?")
        qs.append(make_question(ctx, kit, "zero_count", prompt, answer,
                                t(f"{added} (grau do numerador de $K(s)$).", f"{added} (degree of the numerator of $K(s)$)."),
                                values))

    if ctx.asked("ess_ramp"):
        e = ramp.e_ss
        c = []
        Kv = ramp.Kv
        if kind in ("PI", "PID"):
            c.append(cand("without-wn2", 1 / ki,
                          "Falta o fator da planta: $K_v = \\lim_{s\\to 0} sG(s) = bK_I/a_0$ "
                          "(nas notas, $K_I/\\omega_n^2$), logo $e_{ss} = \\omega_n^2/K_I$.",
                          "The plant's factor is missing: $K_v = \\lim_{s\\to 0} sG(s) = bK_I/a_0$ "
                          "(in the notes, $K_I/\\omega_n^2$), so $e_{ss} = \\omega_n^2/K_I$."))
            c.append(cand("ramp-error-zero", sympy.Integer(0),
                          "Com um integrador o sistema é do tipo 1: o erro à rampa é finito, não nulo "
                          "(nulo seria para o tipo 2).",
                          "With one integrator the system is of type 1: the ramp error is finite, not zero "
                          "(zero needs type 2)."))
        if kind in ("P", "PD") and typ == 1:
            c.append(cand("ramp-kd", a1 / (b * kd) if kind == "PD" else None,
                          "$K_v = \\lim_{s\\to 0} sG(s)$: em $s = 0$ o termo $K_D s$ some e fica $K_P$.",
                          "$K_v = \\lim_{s\\to 0} sG(s)$: at $s = 0$ the term $K_D s$ vanishes, leaving $K_P$."))
        if Kv not in (sympy.oo, 0) and Kv is not None:
            c.append(cand("ramp-1-over-1-plus-kv", 1 / (1 + Kv),
                          "A fórmula $1/(1 + K)$ é a do degrau (com $K_p$); à rampa, $e_{ss} = 1/K_v$.",
                          "$1/(1 + K)$ is the step formula (with $K_p$); for a ramp, $e_{ss} = 1/K_v$."))
            c.append(cand("ramp-kv", Kv, "Invertido: $e_{ss} = 1/K_v$.", "Inverted: $e_{ss} = 1/K_v$."))
        if e == sympy.oo and ramp.Kp not in (sympy.oo, 0):
            c.append(cand("ramp-finite-type0", 1 / (1 + ramp.Kp),
                          "O sistema é do tipo 0: o erro à rampa cresce sem limite ($e_{ss} = \\infty$).",
                          "The system is of type 0: the ramp error grows without bound ($e_{ss} = \\infty$)."))
        type_ = "expression" if symbolic else "number"
        same = same_expr(rtol) if symbolic else same_number(rtol)
        if symbolic and e in (sympy.oo, -sympy.oo):
            type_, same = "number", same_number(rtol)
        answer = spec_of(type_, e, c, same)
        if type_ == "number":
            answer.pop("names", None)
        prompt = t("Qual é o erro estacionário $e_{ss}$ para uma entrada rampa unitária"
                   + (" (supondo a malha estável)?" if symbolic else "?"),
                   "What is the steady-state error $e_{ss}$ to a unit ramp"
                   + (" (assuming a stable loop)?" if symbolic else "?"))
        sol = {lang: (f"$K_v = \\lim_{{s\\to 0}} sG(s) = {tex(Kv)}$, $e_{{ss}} = 1/K_v = {approx_tex(e, lang)}$")
               for lang in L}
        qs.append(make_question(ctx, kit, "ess_ramp", prompt, answer, sol, values))

    if ctx.asked("ess_step"):
        e = step.e_ss
        c = []
        Kp = step.Kp
        if kind in ("PI", "PID"):
            if Kp == sympy.oo and plant_type == 0:
                Kp_plant = b * kp / a0 if a0 != 0 else None
                c.append(cand("integrator-ignored", 1 / (1 + Kp_plant) if Kp_plant is not None else None,
                              "O integrador torna o sistema do tipo 1: o erro ao degrau é nulo.",
                              "The integrator makes the system type 1: the step error is zero."))
        if Kp not in (sympy.oo, 0) and Kp is not None:
            c.append(cand("step-1-over-kp", 1 / Kp, "Ao degrau, $e_{ss} = 1/(1 + K_p)$, não $1/K_p$.",
                          "For a step, $e_{ss} = 1/(1 + K_p)$, not $1/K_p$."))
        type_ = "expression" if symbolic else "number"
        same = same_expr(rtol) if symbolic else same_number(rtol)
        answer = spec_of(type_, e, c, same)
        prompt = t("Qual é o erro estacionário $e_{ss}$ para um degrau unitário"
                   + (" (supondo a malha estável)?" if symbolic else "?"),
                   "What is the steady-state error $e_{ss}$ to a unit step"
                   + (" (assuming a stable loop)?" if symbolic else "?"))
        sol = {lang: f"$K_p = {tex(Kp)}$, $e_{{ss}} = 1/(1 + K_p) = {approx_tex(e, lang)}$" for lang in L}
        qs.append(make_question(ctx, kit, "ess_step", prompt, answer, sol, values))

    order_ = list(ctx.exercise.questions)
    qs.sort(key=lambda q: order_.index(q.id))
    return qs


# ---------------------------------------------------------------------------------- steps


def _steps(ctx, kit, kind, b, a1, a0, kp, ki, kd, K, P, G, T, delta, order, typ, added, zeros_exact,
           ramp, st, symbolic, knum):
    t = kit.t
    L = kit.langs
    steps, figures = [], []
    steps.append(Step(
        title=t("Ramo direto", "Forward path"),
        body=kit.same_text(f"$$K(s) = {CONTROLLER_TEX[kind]} = {tex(display(K))}, \\qquad "
                           f"G(s) = K(s)P(s) = {tex(display(G))}$$"),
    ))
    body = {}
    for lang in L:
        if lang == "pt":
            body[lang] = (f"$$T(s) = \\frac{{G(s)}}{{1 + G(s)}} = {tex(display(T))}$$\n\n"
                          f"O polinômio característico ${tex(delta.as_expr())}$ tem grau {order}: o sistema em malha "
                          f"fechada é de ordem {order} (a planta é de ordem 2).")
        else:
            body[lang] = (f"$$T(s) = \\frac{{G(s)}}{{1 + G(s)}} = {tex(display(T))}$$\n\n"
                          f"The characteristic polynomial ${tex(delta.as_expr())}$ has degree {order}: the closed "
                          f"loop is of order {order} (the plant is of order 2).")
    steps.append(Step(title=t("Malha fechada", "Closed loop"), body=body))
    body = {}
    ztext = {}
    for lang in L:
        if added == 0:
            ztext[lang] = "não acrescenta zeros" if lang == "pt" else "adds no zero"
        elif zeros_exact is not None:
            zs = ",\\ ".join(approx_tex(z, lang) for z in zeros_exact)
            ztext[lang] = (f"acrescenta {added} zero{'s' if added > 1 else ''} em $s = {zs}$" if lang == "pt"
                           else f"adds {added} zero{'s' if added > 1 else ''} at $s = {zs}$")
        else:
            roots_of = tex(sympy.sympify(knum)) + " = 0"
            ztext[lang] = (f"acrescenta {added} zero{'s' if added > 1 else ''} (raízes de ${roots_of}$)" if lang == "pt"
                           else f"adds {added} zero{'s' if added > 1 else ''} (roots of ${roots_of}$)")
        if lang == "pt":
            body[lang] = (f"$G(s)$ tem {typ} polo{'s' if typ != 1 else ''} em $s = 0$: sistema do tipo {typ}. "
                          f"O controlador {ztext[lang]}.")
        else:
            body[lang] = (f"$G(s)$ has {typ} pole{'s' if typ != 1 else ''} at $s = 0$: a type-{typ} system. "
                          f"The controller {ztext[lang]}.")
    steps.append(Step(title=t("Tipo e zeros", "Type and zeros"), body=body))
    if ramp is not None:
        body = {}
        for lang in L:
            cond = ""
            if st.stable is None and st.conditions:
                conds = ",\\ ".join(tex(c) for c in st.conditions)
                cond = (f" Supondo a malha estável (Routh: ${conds}$)," if lang == "pt"
                        else f" Assuming the loop is stable (Routh: ${conds}$),")
            e = ramp.e_ss
            if lang == "pt":
                body[lang] = (f"$E(s) = R(s)/(1 + G(s))$ e, para a rampa unitária, "
                              f"$K_v = \\lim_{{s \\to 0}} sG(s) = {tex(ramp.Kv)}$.{cond} "
                              f"$$e_{{ss}} = \\lim_{{s\\to 0}} sE(s) = \\frac{{1}}{{K_v}} = {approx_tex(e, lang)}$$")
            else:
                body[lang] = (f"$E(s) = R(s)/(1 + G(s))$ and, for a unit ramp, "
                              f"$K_v = \\lim_{{s \\to 0}} sG(s) = {tex(ramp.Kv)}$.{cond} "
                              f"$$e_{{ss}} = \\lim_{{s\\to 0}} sE(s) = \\frac{{1}}{{K_v}} = {approx_tex(e, lang)}$$")
        fig = None
        if not symbolic and st.stable:
            fig = "ramp"
            e = ramp.e_ss
            import numpy as np

            num, den = T.num, T.den
            d = float_coeffs(den)
            slow = min((-r.real for r in np.roots(d) if r.real < 0), default=1.0)
            t_set = 5.0 / slow
            t_end = t_set
            if e not in (sympy.oo, -sympy.oo):
                t_end = max(t_set, min(4 * t_set, 8 * cnum(e).real))
            t_end = nice_horizon(min(max(t_end, 1.0), 100.0))
            mark = None
            if e not in (sympy.oo, -sympy.oo):
                tt = np.linspace(0.0, t_end, 241)
                y = simulate(float_coeffs(num), d, tt, "ramp")
                mark = {"t": round(float(tt[-1]), 6), "y0": round(float(y[-1]), 6), "y1": round(float(tt[-1]), 6),
                        "label": kit.same_text("$e_{ss}$")}
            figures.append(step_figure(
                "ramp", [(T, kit.same_text("$y(t)$"), None)],
                t("Resposta à rampa unitária; o erro estacionário está marcado.",
                  "Unit-ramp response; the steady-state error is marked."),
                horizon=t_end, mark=mark, kind_input="ramp",
                extra=[(lambda x: x, kit.same_text("$r(t) = t$"), "dashed")],
            ))
        steps.append(Step(title=t("Erro estacionário à rampa", "Steady-state error to a ramp"), body=body, figure=fig))
    if not symbolic:
        import numpy as np

        poles = np.roots(float_coeffs(T.den))
        zs = np.roots(float_coeffs(T.num)) if T.num.degree() > 0 else []
        figures.append(pz_figure("pz", [complex(p) for p in poles], [complex(z) for z in zs],
                                 t("Polos (×) e zeros (○) de malha fechada.", "Closed-loop poles (×) and zeros (○).")))
        steps.append(Step(title=t("Polos e zeros de malha fechada", "Closed-loop poles and zeros"),
                          body=t("Os zeros de $T(s)$ são os de $G(s)$: os do controlador (e os da planta, que não tem).",
                                 "The zeros of $T(s)$ are those of $G(s)$: the controller's (the plant has none)."),
                          figure="pz"))
    return steps, figures
