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
stable is always rejected when a steady state is asked.

Checked with python-control (``exgen.oracle.oracle_disturbance``): the steady-state gain of
every input and the rejected disturbances, at sample values of the symbols when there are any,
and the limit for a large K_P.
"""

from __future__ import annotations

import sympy
from sympy import Rational, Symbol, oo

from exgen.engine import disturbance as D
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
    close,
    cnum,
    distinct_mistakes,
    fmt,
    gain_aliases,
    make_question,
    memoized,
    mistakes_spec,
    nice_horizon,
    same_expr,
    same_number,
    same_plain,
    simulate,
    float_coeffs,
    tex,
    tf_tex,
)
from exgen.model.variant import Figure, OracleCheck, Step, Variant

NAME = "disturbance"
DESCRIPTION = {
    "pt": "Distúrbios com P, PI, PD e PID em K0/(Ts + 1): y_ss para degraus em r, d_u, d_y, d_n, "
          "distúrbios rejeitados, efeito de um K_P grande",
    "en": "Disturbances with P, PI, PD and PID on K0/(Ts + 1): y_ss for steps in r, d_u, d_y, d_n, "
          "rejected disturbances, effect of a large K_P",
}

KP, KI, KD = Symbol("K_P"), Symbol("K_I"), Symbol("K_D")
K0, TAU = Symbol("K_0"), Symbol("T")
AMP = D.AMPLITUDE_SYMBOLS  # "r" -> r, "du" -> d_u, ...
CONTROLLERS = ("P", "PI", "PD", "PID")
GAIN_VARS = ["K_P", "K_I", "K_D"]
PLANT_VARS = ["s", "K_0", "T"]
AMP_VARS = ["r", "d_u", "d_y", "d_n"]

_GAIN = {"type": ["string", "number"], "x-variables": GAIN_VARS,
         "x-expected": "a number or an expression in the parameters"}
_AMPL = {"type": ["string", "number"], "x-variables": AMP_VARS,
         "x-expected": "a number or an expression in the parameters"}

SETUP_SCHEMA = {
    "type": "object",
    "required": ["controller", "plant"],
    "properties": {
        "controller": {"enum": list(CONTROLLERS)},
        "plant": {"type": "string", "x-variables": PLANT_VARS,
                  "x-expected": "the plant as text, e.g. K_0/(T s + 1)"},
        "KP": dict(_GAIN), "KI": dict(_GAIN), "KD": dict(_GAIN),
        "r": dict(_AMPL), "du": dict(_AMPL), "dy": dict(_AMPL), "dn": dict(_AMPL),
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
    "y_ss": {"pt": "saída em regime permanente y_ss", "en": "steady-state output y_ss"},
    "tf_r": {"pt": "Y/R", "en": "Y/R"},
    "tf_du": {"pt": "Y/D_u", "en": "Y/D_u"},
    "tf_dy": {"pt": "Y/D_y", "en": "Y/D_y"},
    "tf_dn": {"pt": "Y/D_n", "en": "Y/D_n"},
    "characteristic": {"pt": "polinômio característico de malha fechada", "en": "closed-loop characteristic polynomial"},
    "rejects_du": {"pt": "d_u é rejeitado? (sim/não)", "en": "is d_u rejected? (yes/no)"},
    "rejects_dy": {"pt": "d_y é rejeitado? (sim/não)", "en": "is d_y rejected? (yes/no)"},
    "rejects_dn": {"pt": "d_n é rejeitado? (sim/não)", "en": "is d_n rejected? (yes/no)"},
    "rejected": {"pt": "quais distúrbios são rejeitados (escolha)", "en": "which disturbances are rejected (choice)"},
    "large_gain": {"pt": "limite de y_ss para K_P → ∞", "en": "limit of y_ss as K_P → ∞"},
    "large_gain_approx": {"pt": "aproximação de y_ss para K_P grande (termos dominantes)",
                          "en": "approximation of y_ss for a large K_P (leading terms)"},
}

CONTEXT = {
    "plant": {"pt": "LaTeX da planta P(s)", "en": "LaTeX of the plant P(s)"},
    "controller": {"pt": "LaTeX de K(s)", "en": "LaTeX of K(s)"},
    "controller_name": {"pt": "nome do controlador", "en": "name of the controller"},
    "action": {"pt": "sigla: P, PI, PD ou PID", "en": "acronym: P, PI, PD or PID"},
    "gains": {"pt": "LaTeX dos ganhos numéricos", "en": "LaTeX of the numeric gains"},
    "amplitudes": {"pt": "LaTeX das amplitudes numéricas dos degraus", "en": "LaTeX of the numeric step amplitudes"},
    "KP": {"pt": "LaTeX de K_P", "en": "LaTeX of K_P"},
    "KI": {"pt": "LaTeX de K_I", "en": "LaTeX of K_I"},
    "KD": {"pt": "LaTeX de K_D", "en": "LaTeX of K_D"},
    "r": {"pt": "LaTeX de r", "en": "LaTeX of r"},
    "du": {"pt": "LaTeX de d_u", "en": "LaTeX of d_u"},
    "dy": {"pt": "LaTeX de d_y", "en": "LaTeX of d_y"},
    "dn": {"pt": "LaTeX de d_n", "en": "LaTeX of d_n"},
}

_NAMES = {
    "P": ("proporcional (P)", "proportional (P)"),
    "PI": ("PI", "PI"),
    "PD": ("PD", "PD"),
    "PID": ("PID", "PID"),
}
_USES = {"P": ("KP",), "PI": ("KP", "KI"), "PD": ("KP", "KD"), "PID": ("KP", "KI", "KD")}
_SYMBOL = {"KP": KP, "KI": KI, "KD": KD}
_INTEGRAL = {"P": False, "PI": True, "PD": False, "PID": True}

# the choice "which disturbances are rejected"
_OPTIONS = {
    "none": ("nenhum", "none"),
    "du": ("só d_u", "only d_u"),
    "dy": ("só d_y", "only d_y"),
    "du_dy": ("d_u e d_y", "d_u and d_y"),
    "dn": ("só d_n", "only d_n"),
    "all": ("d_u, d_y e d_n", "d_u, d_y and d_n"),
}

_SAMPLES = (
    {K0: Rational(2), TAU: Rational(3, 2), KP: Rational(5, 2), KI: Rational(3, 4), KD: Rational(1, 3)},
    {K0: Rational(1, 2), TAU: Rational(4), KP: Rational(7), KI: Rational(2), KD: Rational(3, 2)},
)

_WORDS = {
    "du": ("o distúrbio de carga $d_u$ (na entrada da planta)", "the load disturbance $d_u$ (at the plant input)"),
    "dy": ("o distúrbio na saída $d_y$", "the output disturbance $d_y$"),
    "dn": ("o ruído de medição $d_n$ (no sensor)", "the measurement noise $d_n$ (at the sensor)"),
}


def _controller(kind, kp, ki, kd):
    if kind == "P":
        return kp
    if kind == "PI":
        return kp + ki / S
    if kind == "PD":
        return kp + kd * S
    return kp + ki / S + kd * S


def _value(ctx, key: str, variables, default):
    if key not in ctx.exercise.setup:
        return default
    v = sympy.sympify(ctx.expr(key, variables=tuple(variables)))
    if v.has(S):
        raise bank_error(ctx, f"setup.{key}", "must not depend on s")
    return v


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
    gains = {k: (_value(ctx, k, GAIN_VARS, _SYMBOL[k]) if k in _USES[kind] else sympy.Integer(0))
             for k in ("KP", "KI", "KD")}
    kp, ki, kd = gains["KP"], gains["KI"], gains["KD"]
    for k in _USES[kind]:
        if not gains[k].free_symbols and gains[k] == 0:
            raise bank_error(ctx, f"setup.{k}", "the gain must not be zero (use another controller)")
    amps = {k: _value(ctx, k, AMP_VARS, AMP[k]) for k in ("r", "du", "dy", "dn")}
    K = _controller(kind, kp, ki, kd)
    try:
        res = D.disturbance(plant, K, **amps)
    except UserError as exc:
        raise bank_error(ctx, "setup.plant", exc.message) from None
    if res.stable is False:
        raise Reject("stable_nominal", f"closed loop {res.stability.verdict}")
    if res.stable is None and ctx.exercise.filters.get("stable_nominal") and not res.conditions:
        raise Reject("stable_nominal", "never stable")
    symbolic_loop = res.stable is None

    lg = None
    if ctx.asked("large_gain") or ctx.asked("large_gain_approx"):
        if kp != KP:
            raise UserError(f"exercise '{ctx.exercise.id}': large_gain needs K_P as a symbol (leave setup.KP out)",
                            ctx.exercise.locations.get("questions.large_gain") or ctx.exercise.locations.get("questions.large_gain_approx"))
        lg = D.large_gain(res, KP)

    checks = [] if not ctx.control_oracles else _oracle(plant, K, res, lg, kind)

    names = sorted(set().union(*(sympy.sympify(v).free_symbols for v in
                                 [plant, kp, ki, kd] + list(amps.values()))) - {S}, key=lambda x: x.name)
    name_list = [x.name for x in names]
    aliases = {k: v for k, v in dict(gain_aliases("K_P", "K_I", "K_D"), K0="K_0", k0="K_0",
                                     du="d_u", dy="d_y", dn="d_n").items() if v in name_list}
    numeric_amps = {k: v for k, v in amps.items() if not v.free_symbols}
    values = {
        "plant": tf_tex(plant), "controller": f"K(s) = {CONTROLLER_TEX[kind]}",
        "controller_name": kit.t(*_NAMES[kind]), "action": kind,
        "gains": ",\\ ".join(f"{n} = {tex(gains[n.replace('_', '')])}" for n in ("K_P", "K_I", "K_D")
                             if n.replace("_", "") in _USES[kind] and not gains[n.replace("_", "")].free_symbols),
        "amplitudes": ",\\ ".join(f"{tex(AMP[k])} = {tex(v)}" for k, v in numeric_amps.items()),
        "KP": tex(kp), "KI": tex(ki), "KD": tex(kd),
        "r": tex(amps["r"]), "du": tex(amps["du"]), "dy": tex(amps["dy"]), "dn": tex(amps["dn"]),
    }
    qs = _questions(ctx, kit, kind, values, rtol, res, lg, amps, name_list, aliases, kp)
    steps, figures = _steps(ctx, kit, kind, res, lg, amps, plant, K, symbolic_loop)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=ctx.render(ctx.exercise.statement, **values), questions=tuple(qs),
        steps=tuple(steps), figures=tuple(figures), checks=tuple(checks),
    )


# ---------------------------------------------------------------------------------- oracle


def _blocks(expr):
    from fractions import Fraction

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


def _oracle(plant, K, res, lg, kind):
    from exgen import oracle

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


# ---------------------------------------------------------------------------------- questions


def _yn(flag: bool) -> str:
    return "yes" if flag else "no"


def _questions(ctx, kit, kind, values, rtol, res, lg, amps, names, aliases, kp):
    t = kit.t
    L = kit.langs
    qs = []
    g = res.gains
    r, dy, dn = amps["r"], amps["dy"], amps["dn"]
    y = res.y_ss
    numeric_y = not sympy.sympify(y).free_symbols

    def expr_spec(value, cands, extra_names=()):
        if not sympy.sympify(value).free_symbols and all(
                not sympy.sympify(c["value"]).free_symbols for c in cands if c["value"] is not None):
            kept = distinct_mistakes(value, cands, same_number(rtol))
            return {"type": "number", "expected": fmt(value), "rtol": rtol,
                    "mistakes": mistakes_spec(kit, kept, fmt)}
        kept = distinct_mistakes(value, cands, same_expr(rtol))
        spec = {"type": "expression", "expected": fmt(value), "names": sorted(set(names) | set(extra_names)),
                "rtol": rtol, "mistakes": mistakes_spec(kit, kept, fmt)}
        if aliases:
            spec["aliases"] = dict(aliases)
        return spec

    if ctx.asked("y_ss"):
        c = [cand("y-equals-r", r,
                  "A saída não segue $r$ exatamente: "
                  + ("o ruído $d_n$ entra como a referência ($y_{ss} = r - d_n$)." if _INTEGRAL[kind] else
                     "sem integrador, $y_{ss}$ depende dos ganhos e dos distúrbios."),
                  "The output does not follow $r$ exactly: "
                  + ("the noise $d_n$ enters like the reference ($y_{ss} = r - d_n$)." if _INTEGRAL[kind] else
                     "without an integrator, $y_{ss}$ depends on the gains and the disturbances."))]
        if not _INTEGRAL[kind]:
            c.append(cand("large-gain-limit", r - dn,
                          "$r - d_n$ é só o limite para $K_P \\to \\infty$; com $K_P$ finito, $d_u$ e $d_y$ são "
                          "apenas atenuados.",
                          "$r - d_n$ is only the limit as $K_P \\to \\infty$; with a finite $K_P$, $d_u$ and $d_y$ "
                          "are only attenuated."))
            if kind == "PD":
                c.append(cand("pd-rejects-du", sympy.expand(g["r"] * (r - dn) + g["dy"] * dy),
                              "O PD não rejeita o distúrbio de carga: em regime $K_D s \\to 0$ e o PD age como um P; "
                              "só um integrador no controlador rejeita $d_u$.",
                              "The PD does not reject the load disturbance: in steady state $K_D s \\to 0$ and the PD "
                              "acts as a P; only an integrator in the controller rejects $d_u$."))
            c.append(cand("reference-only", sympy.expand(g["r"] * r),
                          "Faltam os distúrbios: some as contribuições de $d_u$, $d_y$ e $d_n$ (superposição).",
                          "The disturbances are missing: add the contributions of $d_u$, $d_y$ and $d_n$ (superposition)."))
        c.append(cand("dn-sign", sympy.expand(y + 2 * g["r"] * dn),
                      "Sinal de $d_n$: o ruído entra com sinal negativo, $E = R - Y - D_n$.",
                      "Sign of $d_n$: the noise enters with a minus sign, $E = R - Y - D_n$."))
        answer = expr_spec(y, c, AMP_VARS if not numeric_y else ())
        prompt = t("Supondo degraus de amplitudes $r$, $d_u$, $d_y$ e $d_n$, qual é a saída em regime permanente $y_{ss}$"
                   + (" (supondo a malha estável)?" if res.stable is None else "?"),
                   "For steps of amplitudes $r$, $d_u$, $d_y$ and $d_n$, what is the steady-state output $y_{ss}$"
                   + (" (assuming a stable loop)?" if res.stable is None else "?"))
        sol = {lang: f"$y_{{ss}} = {approx_tex(y, lang) if numeric_y else tex(y)}$" for lang in L}
        qs.append(make_question(ctx, kit, "y_ss", prompt, answer, sol, values))

    for key, tfkey, label in (("tf_r", "r", "R"), ("tf_du", "du", "D_u"), ("tf_dy", "dy", "D_y"), ("tf_dn", "dn", "D_n")):
        if not ctx.asked(key):
            continue
        T = res.tf[tfkey]
        c = []
        if tfkey == "dn":
            c.append(cand("dn-sign", (-T).expr, "Sinal: $Y/D_n = -PK/(1 + PK)$.", "Sign: $Y/D_n = -PK/(1 + PK)$."))
        if tfkey == "du":
            c.append(cand("du-as-r", res.tf["r"].expr, "Essa é $Y/R = PK/(1 + PK)$; $D_u$ entra antes da planta: $Y/D_u = P/(1 + PK)$.",
                          "That is $Y/R = PK/(1 + PK)$; $D_u$ enters before the plant: $Y/D_u = P/(1 + PK)$."))
        if tfkey == "dy":
            c.append(cand("dy-as-du", res.tf["du"].expr, "Essa é $Y/D_u$; $D_y$ entra na saída: $Y/D_y = 1/(1 + PK)$.",
                          "That is $Y/D_u$; $D_y$ enters at the output: $Y/D_y = 1/(1 + PK)$."))
        kept = distinct_mistakes(T.expr, c, same_expr(rtol))
        spec = {"type": "tf", "expected": fmt(T.expr), "variable": "s", "names": sorted(set(names) | {"s"}) ,
                "rtol": rtol, "mistakes": mistakes_spec(kit, kept, fmt)}
        spec["names"] = [n for n in spec["names"] if n not in AMP_VARS]
        if aliases:
            spec["aliases"] = {k: v for k, v in aliases.items() if v in spec["names"]}
        prompt = t(f"Qual é a função de transferência $Y(s)/{label}(s)$?", f"What is the transfer function $Y(s)/{label}(s)$?")
        qs.append(make_question(ctx, kit, key, prompt, spec, kit.same_text(f"$Y/{label} = {tex(display(T))}$"), values))

    if ctx.asked("characteristic"):
        ch = res.characteristic.as_expr()
        names_c = sorted((set(names) | {"s"}) - set(AMP_VARS))
        spec = {"type": "polynomial", "expected": fmt(ch), "variable": "s", "names": names_c,
                "up_to_constant": True, "rtol": rtol, "mistakes": []}
        if aliases:
            spec["aliases"] = {k: v for k, v in aliases.items() if v in names_c}
        prompt = t("Qual é o polinômio característico de malha fechada?", "What is the closed-loop characteristic polynomial?")
        qs.append(make_question(ctx, kit, "characteristic", prompt, spec, kit.same_text(f"${tex(res.characteristic_display)} = 0$"), values))

    for dist in ("du", "dy", "dn"):
        qid = f"rejects_{dist}"
        if not ctx.asked(qid):
            continue
        rejected = dist in res.rejected
        cands = []
        if not rejected:
            if dist == "du" and kind == "PD":
                cands.append(cand("pd-rejects-du", "yes",
                                  "Não: em regime $K_D s \\to 0$, o PD age como um P e só atenua $d_u$; rejeitar um "
                                  "distúrbio de carga em degrau exige um integrador no controlador.",
                                  "No: in steady state $K_D s \\to 0$, the PD acts as a P and only attenuates $d_u$; "
                                  "rejecting a step load disturbance needs an integrator in the controller."))
            elif dist == "dn":
                cands.append(cand("dn-rejected", "yes",
                                  "Não: o ruído de medição entra como a referência ($R - D_n$); a malha não distingue "
                                  "$d_n$ de $r$ e $y_{ss}$ fica com $-d_n$.",
                                  "No: measurement noise enters like the reference ($R - D_n$); the loop cannot tell "
                                  "$d_n$ from $r$, and $y_{ss}$ keeps $-d_n$."))
            else:
                cands.append(cand(f"{kind.lower()}-rejects-{dist}", "yes",
                                  f"Não: sem integrador no controlador, {_WORDS[dist][0]} é apenas atenuado (ganho "
                                  f"estático não nulo).",
                                  f"No: without an integrator in the controller, {_WORDS[dist][1]} is only attenuated "
                                  f"(non-zero static gain)."))
        else:
            cands.append(cand("integrator-ignored", "no",
                              f"Sim: o integrador do {kind} faz o ganho estático de {_WORDS[dist][0]} para $y$ ser "
                              f"nulo, quaisquer que sejam os ganhos (com a malha estável).",
                              f"Yes: the {kind}'s integrator makes the static gain from {_WORDS[dist][1]} to $y$ zero, "
                              f"whatever the gains (with a stable loop)."))
        kept = distinct_mistakes(_yn(rejected), cands, same_plain)
        spec = {"type": "yesno", "expected": _yn(rejected), "mistakes": mistakes_spec(kit, kept, lambda v: v)}
        label = {"du": "d_u", "dy": "d_y", "dn": "d_n"}[dist]
        prompt = t(f"Um degrau em ${label}$ é rejeitado (não afeta $y_{{ss}}$)? Responda sim ou não.",
                   f"Is a step in ${label}$ rejected (no effect on $y_{{ss}}$)? Answer yes or no.")
        sol = t(("Sim" if rejected else "Não") + f": ganho estático de ${label}$ para $y$ igual a ${tex(res.gains[dist])}$.",
                ("Yes" if rejected else "No") + f": static gain from ${label}$ to $y$ equal to ${tex(res.gains[dist])}$.")
        qs.append(make_question(ctx, kit, qid, prompt, spec, sol, values))

    if ctx.asked("rejected"):
        rej = set(res.rejected)
        ids = {frozenset(): "none", frozenset({"du"}): "du", frozenset({"dy"}): "dy",
               frozenset({"du", "dy"}): "du_dy", frozenset({"dn"}): "dn", frozenset({"du", "dy", "dn"}): "all"}
        expected = ids.get(frozenset(rej))
        if expected is None:
            raise Reject("rejected", f"no option for {sorted(rej)}")
        cands = []
        if kind == "PD":
            cands.append(cand("pd-rejects-du", "du_dy",
                              "O PD não rejeita $d_u$ nem $d_y$: em regime $K_D s \\to 0$ e ele age como um P. Só um "
                              "integrador no controlador rejeita distúrbios em degrau.",
                              "The PD rejects neither $d_u$ nor $d_y$: in steady state $K_D s \\to 0$ and it acts as a "
                              "P. Only an integrator in the controller rejects step disturbances."))
            cands.append(cand("pd-rejects-du", "du",
                              "O PD não rejeita o distúrbio de carga $d_u$: só o integrador o faz.",
                              "The PD does not reject the load disturbance $d_u$: only an integrator does."))
        if kind == "P":
            cands.append(cand("p-rejects", "du_dy",
                              "O P só atenua $d_u$ e $d_y$ (tanto mais quanto maior $K_P$); não os rejeita.",
                              "The P only attenuates $d_u$ and $d_y$ (the more, the larger $K_P$); it does not reject them."))
        if _INTEGRAL[kind]:
            cands.append(cand("dn-rejected", "all",
                              "O ruído $d_n$ nunca é rejeitado: entra como a referência e $y_{ss} = r - d_n$.",
                              "The noise $d_n$ is never rejected: it enters like the reference and $y_{ss} = r - d_n$."))
            cands.append(cand("integrator-ignored", "none",
                              f"O integrador do {kind} rejeita $d_u$ e $d_y$ em degrau, quaisquer que sejam os ganhos.",
                              f"The {kind}'s integrator rejects step $d_u$ and $d_y$, whatever the gains."))
        kept = distinct_mistakes(expected, cands, same_plain)
        options = [{"id": oid, "label": kit.t(*lab)} for oid, lab in _OPTIONS.items()]
        spec = {"type": "choice", "expected": expected, "options": options,
                "mistakes": mistakes_spec(kit, kept, lambda v: v)}
        lines = {lang: "; ".join(f"({oid}) {lab[0] if lang == 'pt' else lab[1]}" for oid, lab in _OPTIONS.items())
                 for lang in L}
        prompt = {lang: (("Quais distúrbios em degrau são rejeitados (não afetam $y_{ss}$)? Escolha uma opção: "
                          if lang == "pt" else
                          "Which step disturbances are rejected (do not affect $y_{ss}$)? Choose one option: ")
                         + lines[lang] + ".") for lang in L}
        label = _OPTIONS[expected]
        sol = t(f"({expected}) {label[0]}.", f"({expected}) {label[1]}.")
        qs.append(make_question(ctx, kit, "rejected", prompt, spec, sol, values))

    if ctx.asked("large_gain"):
        lim = lg.y_ss
        c = [cand("dn-rejected", r, "O ruído não desaparece com $K_P$ grande: $y_{ss} \\to r - d_n$.",
                  "The noise does not go away with a large $K_P$: $y_{ss} \\to r - d_n$."),
             cand("dn-sign", r + dn, "Sinal de $d_n$: $E = R - Y - D_n$, logo $y_{ss} \\to r - d_n$.",
                  "Sign of $d_n$: $E = R - Y - D_n$, so $y_{ss} \\to r - d_n$.")]
        answer = expr_spec(lim, c, AMP_VARS if sympy.sympify(lim).free_symbols else ())
        prompt = t("Para que valor tende $y_{ss}$ quando $K_P \\to \\infty$?", "What does $y_{ss}$ tend to as $K_P \\to \\infty$?")
        qs.append(make_question(ctx, kit, "large_gain", prompt, answer,
                                kit.same_text(f"$\\lim_{{K_P \\to \\infty}} y_{{ss}} = {tex(lim)}$"), values))

    if ctx.asked("large_gain_approx"):
        ap = sympy.expand(lg.approx)
        c = [cand("approx-limit-only", lg.y_ss,
                  "Pede-se a aproximação com os termos dominantes de cada distúrbio (como $d_u/K_P$), não só o limite.",
                  "The approximation with the leading term of each disturbance (such as $d_u/K_P$) is asked, not just the limit.")]
        answer = expr_spec(ap, c, AMP_VARS + ["K_P"])
        prompt = t("Para $K_P$ grande, aproxime $y_{ss}$ pelo termo dominante de cada contribuição.",
                   "For a large $K_P$, approximate $y_{ss}$ by the leading term of each contribution.")
        qs.append(make_question(ctx, kit, "large_gain_approx", prompt, answer,
                                kit.same_text(f"$y_{{ss}} \\approx {tex(ap)}$"), values))

    order = list(ctx.exercise.questions)
    qs.sort(key=lambda q: order.index(q.id))
    return qs


# ---------------------------------------------------------------------------------- steps


def _steps(ctx, kit, kind, res, lg, amps, plant, K, symbolic_loop):
    t = kit.t
    L = kit.langs
    steps, figures = [], []
    tf = res.tf
    body = kit.same_text(
        "$$Y(s) = \\frac{P}{1 + PK} D_u + \\frac{PK}{1 + PK}\\,(R - D_n) + \\frac{1}{1 + PK} D_y$$\n\n"
        f"$$\\frac{{Y}}{{D_u}} = {tex(display(tf['du']))}, \\quad \\frac{{Y}}{{R}} = {tex(display(tf['r']))}, "
        f"\\quad \\frac{{Y}}{{D_y}} = {tex(display(tf['dy']))}$$")
    steps.append(Step(title=t("Saída com distúrbios", "Output with disturbances"), body=body))
    body = {}
    for lang in L:
        ch = tex(res.characteristic_display)
        if res.stable:
            body[lang] = (f"Polinômio característico ${ch}$: todas as raízes no semiplano esquerdo, a malha é estável e o "
                          "teorema do valor final se aplica." if lang == "pt" else
                          f"Characteristic polynomial ${ch}$: every root in the left half plane, the loop is stable and "
                          "the final value theorem applies.")
        else:
            conds = ",\\ ".join(tex(c) for c in res.conditions) or "\\text{—}"
            body[lang] = (f"Polinômio característico ${ch}$. Supõe-se a malha estável (Routh: ${conds}$)." if lang == "pt"
                          else f"Characteristic polynomial ${ch}$. The loop is assumed stable (Routh: ${conds}$).")
    steps.append(Step(title=t("Estabilidade", "Stability"), body=body))
    g = res.gains
    yss = res.y_ss
    body = {}
    for lang in L:
        gl = (f"$$y_{{ss}} = \\lim_{{s\\to 0}} sY(s) = {tex(g['r'])}\\,(r - d_n) + {tex(g['du'])}\\,d_u + {tex(g['dy'])}\\,d_y$$")
        body[lang] = (("Para degraus ($R = r/s$, $D_u = d_u/s$, ...), pelo teorema do valor final:\n\n" if lang == "pt" else
                       "For steps ($R = r/s$, $D_u = d_u/s$, ...), by the final value theorem:\n\n")
                      + gl + (f"\n\n$$y_{{ss}} = {approx_tex(yss, lang)}$$" if amps_given(amps) else ""))
    steps.append(Step(title=t("Regime permanente", "Steady state"), body=body))
    body = {}
    for lang in L:
        rej = [x for x in ("du", "dy", "dn") if x in res.rejected]
        names = {"du": "$d_u$", "dy": "$d_y$", "dn": "$d_n$"}
        if lang == "pt":
            txt = ("Rejeitados: " + ", ".join(names[x] for x in rej) + "." if rej else "Nenhum distúrbio é rejeitado.")
            txt += (" O integrador do controlador anula o ganho estático de $d_u$ e $d_y$." if _INTEGRAL[kind] else
                    " Sem integrador, $d_u$ e $d_y$ são só atenuados (tanto mais quanto maior $K_P$)"
                    + ("; o termo derivativo não atua em regime ($K_D s \\to 0$)." if kind == "PD" else "."))
            txt += " O ruído $d_n$ nunca é rejeitado: entra como a referência."
        else:
            txt = ("Rejected: " + ", ".join(names[x] for x in rej) + "." if rej else "No disturbance is rejected.")
            txt += (" The controller's integrator zeroes the static gain of $d_u$ and $d_y$." if _INTEGRAL[kind] else
                    " Without an integrator, $d_u$ and $d_y$ are only attenuated (the more, the larger $K_P$)"
                    + ("; the derivative term does nothing in steady state ($K_D s \\to 0$)." if kind == "PD" else "."))
            txt += " The noise $d_n$ is never rejected: it enters like the reference."
        body[lang] = txt
    fig = _figure(kit, res, amps, plant, K) if not symbolic_loop else None
    if fig is not None:
        figures.append(fig)
    steps.append(Step(title=t("Distúrbios rejeitados", "Rejected disturbances"), body=body,
                      figure=fig.name if fig is not None else None))
    if lg is not None:
        body = {}
        for lang in L:
            body[lang] = (("Com $K_P \\to \\infty$ (os demais parâmetros fixos):" if lang == "pt" else
                           "As $K_P \\to \\infty$ (the other parameters fixed):")
                          + f"\n\n$$y_{{ss}} \\approx {tex(sympy.expand(lg.approx))} \\;\\longrightarrow\\; {tex(lg.y_ss)}$$")
        steps.append(Step(title=t("Ganho $K_P$ grande", "Large gain $K_P$"), body=body))
    return steps, figures


def amps_given(amps) -> bool:
    return any(not sympy.sympify(v).free_symbols for v in amps.values())


def _figure(kit, res, amps, plant, K):
    """y(t) for r at t = 0 and d_u, d_y, d_n applied one after the other (numeric loop only)."""
    import numpy as np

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
    labels_pt = "$r$ em $t = 0$; $d_u$, $d_y$, $d_n$ aplicados depois, um de cada vez"
    labels_en = "$r$ at $t = 0$; $d_u$, $d_y$, $d_n$ applied later, one at a time"
    if any(sympy.sympify(v).free_symbols for v in amps.values()):
        labels_pt += " (amplitudes simbólicas tomadas iguais a 1)"
        labels_en += " (symbolic amplitudes taken as 1)"
    data = {"t": [round(float(v), 6) for v in tt],
            "series": [{"label": kit.same_text("$y(t)$"), "y": [round(float(v), 6) for v in y]},
                       {"label": kit.same_text("$r$"), "y": [round(float(v), 6) for v in rline], "style": "dashed"}]}
    return Figure(name="disturbances", kind="response", data=data,
                  caption=kit.t(f"Resposta de $y(t)$: {labels_pt}.", f"Response $y(t)$: {labels_en}."))
