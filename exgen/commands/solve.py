"""`exgen solve`: one problem, solved exactly, as JSON (the DESIGN contract) or as a report.

Every expression comes in through grader.parse (the same syntax students use); every exact
value goes out through grader.text (the grader's syntax), so `--json` output can be fed back
to `grader check --expected`.
"""

from __future__ import annotations

import functools
import json
import re
from pathlib import Path
from typing import Any, Callable

import sympy
import yaml
from sympy import Symbol

from exgen.model.errors import UserError
from grader.parse import ParseError, Span, parse_expr
from grader.text import format_set, format_value

S = Symbol("s")


# ---- input -----------------------------------------------------------------------------------


def parse_input(text: str, what: str, *, names=None, lang: str = "en") -> sympy.Expr:
    """Parse one command-line expression; a parse error is one line naming the argument."""
    try:
        return parse_expr(text, names=names, lang=lang)
    except ParseError as exc:
        raise UserError(f"{what}: {exc.message_in(lang)}") from None


def _free_names(expr: sympy.Expr) -> list[str]:
    return sorted(sym.name for sym in expr.free_symbols)


def _value(x: Any) -> str | None:
    if x is None:
        return None
    return format_value(sympy.nsimplify(x) if isinstance(x, float) else x)


# ---- text helpers ------------------------------------------------------------------------------


@functools.cache
def _words() -> dict:
    with open(Path(__file__).with_suffix(".yaml"), encoding="utf-8") as f:
        return yaml.safe_load(f)


def _w(key: str, lang: str) -> str:
    return _words()[key][lang]


def _cell(x: Any) -> str:
    return sympy.sstr(sympy.factor(x) if isinstance(x, sympy.Expr) and x.free_symbols else x)


def _table_text(table, lang: str) -> list[str]:
    """The Routh table as aligned text, with a note on each special row."""
    shown = []  # (label, cells, note): a replaced row is shown as computed, then replaced
    for row in table.rows:
        note = {"epsilon": _w("eps", lang), "auxiliary-derivative": _w("aux", lang)}.get(row.how)
        if note:
            shown.append((f"s^{row.power}:", [_cell(x) for x in row.computed], None))
        shown.append((f"s^{row.power}:", [_cell(x) for x in row.entries], note))
    ncol = max(len(c) for _, c, _ in shown)
    widths = [max((len(c[j]) for _, c, _ in shown if j < len(c)), default=0) for j in range(ncol)]
    lw = max(len(label) for label, _, _ in shown)
    out = []
    for label, row_cells, note in shown:
        line = label.ljust(lw) + "  " + "  ".join(c.rjust(widths[j]) for j, c in enumerate(row_cells))
        out.append(line.rstrip() + (f"    <- {note}" if note else ""))
    return out


# ---- routh -------------------------------------------------------------------------------------


def _special_case_json(case) -> dict:
    d = case.to_dict()
    out: dict[str, Any] = {}
    for k, v in d.items():
        if k == "roots":
            out[k] = [{"root": _value(r["root"]), "multiplicity": int(r["multiplicity"])} for r in v]
        elif isinstance(v, sympy.Integer):
            out[k] = int(v)
        elif isinstance(v, sympy.Basic):
            out[k] = format_value(sympy.expand(v))
        else:
            out[k] = v
    return out


def _counts_json(counts) -> dict:
    return {"rhp": int(counts.rhp), "jw": int(counts.jw), "lhp": int(counts.lhp),
            "stable": bool(counts.stable), "marginal": bool(counts.marginal)}


def _verdict_word(counts, lang: str) -> str:
    return _w("stable" if counts.stable else "marginal" if counts.marginal else "unstable", lang)


_EQUALS_ZERO = re.compile(r"^(?P<poly>[^=]*)=\s*0\s*$")


def _polynomial_text(text: str) -> str:
    """The polynomial of "p(s)" or of the equation "p(s) = 0" (the notes write it so)."""
    m = _EQUALS_ZERO.match(text)
    return m.group("poly") if m else text


def solve_routh(poly_text: str, param: str | None = None, var: str = "s", lang: str = "en") -> tuple[dict, str]:
    from exgen.engine.routh import routh_table

    s = Symbol(var)
    expr = parse_input(_polynomial_text(poly_text), "POLY", lang=lang)
    names = _free_names(expr)
    allowed = {var} | ({param} if param else set())
    extra = [n for n in names if n not in allowed]
    if extra and var not in names:
        # no variable at all: the symbol found is the variable under another name
        raise UserError(
            f"POLY: the variable {var} does not appear (found {', '.join(extra)}): "
            + (f"give --var {extra[0]} if {extra[0]} is the variable" if len(extra) == 1 else
               "give --var NAME for the variable" + ("" if param else " and --param NAME for the parameter")))
    if extra:
        if param:
            raise UserError(f"POLY: unexpected symbol(s) {', '.join(extra)}: only {var} and the parameter {param} may appear")
        raise UserError(
            f"POLY: free symbol(s) {', '.join(extra)}: give --param NAME for one parameter "
            f"(only {var} may appear otherwise)" if len(extra) == 1 else
            f"POLY: free symbols {', '.join(extra)}: at most one parameter is allowed (--param NAME)")
    if param and param == var:
        raise UserError(f"--param {param}: the parameter must differ from the variable {var}")
    if param:
        return _solve_routh_param(expr, s, Symbol(param), lang)

    table = routh_table(expr, s)
    counts = table.counts
    result = {
        "first_column": [format_value(x) for x in table.first_column],
        "signs": [int(x) for x in table.signs],
        "sign_changes": table.sign_changes,
        **{k: v for k, v in _counts_json(counts).items()},
        "special_cases": [_special_case_json(c) for c in table.special_cases],
        "rows": [{"power": r.power, "entries": [format_value(x) for x in r.entries], "how": r.how}
                 for r in table.rows],
    }
    lines = [f"p({var}) = {sympy.sstr(sympy.expand(expr))}", "", _w("table", lang) + ":"]
    if table.origin_multiplicity:
        lines.append(f"  ({_w('origin', lang)}: {var}^{table.origin_multiplicity})")
    lines += ["  " + line for line in _table_text(table, lang)]
    for case in table.special_cases:
        if getattr(case, "kind", "") == "II":
            lines.append(f"  {_w('auxpoly', lang)} (s^{case.power + 1}): {sympy.sstr(sympy.expand(case.aux))};"
                         f" d/ds: {sympy.sstr(sympy.expand(case.derivative))}")
            if case.roots is not None:
                roots = ", ".join(format_value(r) + (f" (x{m})" if m > 1 else "") for r, m in case.roots)
                lines.append(f"  {_w('its_roots', lang)}: {roots}")
    sign = {1: "+", -1: "-", 0: "0"}
    lines += [
        "",
        f"{_w('first', lang)}: " + ", ".join(sympy.sstr(x) for x in table.first_column)
        + "   [" + " ".join(sign.get(x, str(x)) for x in table.signs) + "]",
        f"{_w('changes', lang)}: {table.sign_changes}",
        f"{_w('rhp', lang)}: {counts.rhp}",
        f"{_w('jw', lang)}: {counts.jw}",
        f"{_w('lhp', lang)}: {counts.lhp}",
        f"{_w('conclusion', lang)} {_verdict_word(counts, lang)}.",
    ]
    return result, "\n".join(lines)


def _region_counts(expr, s, K, result) -> list[dict]:
    """Root counts in each open interval between consecutive critical values (rational samples)."""
    from exgen.engine.routh import root_counts

    crit = sorted((c.K for c in result.critical), key=lambda v: float(sympy.N(v, 30)))
    edges = [-sympy.oo, *crit, sympy.oo]
    regions = []
    for lo, hi in zip(edges, edges[1:]):
        sample = _rational_between(lo, hi)
        counts = root_counts(sympy.Poly(expr.subs(K, sample), s))
        regions.append({"interval": format_set(Span(lo, hi)), "sample": format_value(sample),
                        **_counts_json(counts)})
    return regions


def _rational_between(lo, hi) -> sympy.Rational:
    if lo == -sympy.oo and hi == sympy.oo:
        return sympy.Integer(0)
    if lo == -sympy.oo:
        return sympy.floor(hi) - 1
    if hi == sympy.oo:
        return sympy.floor(lo) + 1
    a, b = sympy.Rational(str(sympy.N(lo, 40))), sympy.Rational(str(sympy.N(hi, 40)))
    for den in (1, 2, 4, 10, 100, 1000, 10**6):
        x = sympy.ceiling(a * den + sympy.Rational(1, 10**9)) / den
        if a < x < b:
            return sympy.Rational(x)
    return (a + b) / 2


def _solve_routh_param(expr, s, K, lang: str) -> tuple[dict, str]:
    from exgen.engine.stability import stability_range, to_realset

    res = stability_range(expr, s, K)
    table = res.table
    critical = [{
        "K": format_value(c.K),
        "omega": format_value(c.omegas[-1]) if c.omegas else None,
        "omegas": [format_value(w) for w in c.omegas],
        "kinds": list(c.kinds),
        "boundary": c.boundary,
        "in_set": c.in_set,
        **({"note": c.note} if c.note else {}),
    } for c in res.critical]
    drops = [{"K": format_value(d.K), "poly": format_value(sympy.expand(d.poly)), "degree": d.degree,
              "stable": d.stable} for d in res.degree_drops]
    regions = _region_counts(res.poly, s, K, res)
    result = {
        "first_column": [format_value(sympy.factor(x)) for x in table.first_column],
        "rhp": None, "jw": None, "lhp": None, "stable": None, "marginal": None,
        "special_cases": [_special_case_json(c) for c in table.special_cases],
        "rows": [{"power": r.power, "entries": [format_value(sympy.factor(x)) for x in r.entries], "how": r.how}
                 for r in table.rows],
        "stable_range": format_set(res.realset()),
        "critical": critical,
        "regions": regions,
        "positive_coefficients": format_set(to_realset(res.positive_coefficients())),
        "degree_drops": drops,
    }
    lines = [f"p({s}, {K}) = {sympy.sstr(sympy.collect(sympy.expand(res.poly), s))}", "",
             _w("table", lang) + f" ({K}):"]
    lines += ["  " + line for line in _table_text(table, lang)]
    lines += ["", f"{_w('first', lang)}: " + ", ".join(_cell(x) for x in table.first_column), ""]
    lines.append(f"{_w('regions', lang)}:")
    for reg in regions:
        lines.append(f"  {K} ∈ {reg['interval']}: {reg['rhp']}"
                     + (f"  (+{reg['jw']} jω)" if reg["jw"] else ""))
    if critical:
        lines.append(f"{_w('critical', lang)}:")
        for c in critical:
            ws = ", ".join(c["omegas"]) if c["omegas"] else "-"
            lines.append(f"  {K} = {c['K']}: ω = {ws}  [{', '.join(c['kinds'])}]")
    if drops:
        lines.append(f"{_w('drops', lang)}:")
        for d in drops:
            verdict = _w("drop_in" if d["stable"] else "drop_out", lang).format(K=K, value=d["K"])
            what = _w("drop_constant" if d["degree"] == 0 else "drop_roots" if d["stable"] else "drop_not", lang)
            lines.append(f"  {K} = {d['K']}: " + _w("drop", lang).format(n=d["degree"], poly=d["poly"], what=what)
                         + f" {verdict}")
    shown = result["stable_range"] if result["stable_range"] != "EmptySet" else _w("empty", lang)
    lines += ["", f"{_w('range', lang)} {K} ∈ {shown}"]
    return result, "\n".join(lines)


# ---- ess ---------------------------------------------------------------------------------------


def solve_ess(G: str, H: str | None, F: str | None, input_kind: str, lang: str = "en") -> tuple[dict, str]:
    from exgen.engine.lti import ess

    g = parse_input(G, "--G", lang=lang)
    h = parse_input(H, "--H", lang=lang) if H else None
    f = parse_input(F, "--F", lang=lang) if F else None
    r = ess(g, h, f, input=input_kind)
    result = {
        "type": r.type,
        "Kp": _value(r.Kp), "Kv": _value(r.Kv), "Ka": _value(r.Ka),
        "e_ss": _value(r.e_ss), "e_y_ss": _value(r.e_y_ss), "y_ss": _value(r.y_ss),
        "stable": r.stable,
        "input": input_kind,
        "reasons": {k: {"code": v.code, "text": v.text(lang)} for k, v in sorted(r.reasons.items())},
        "HG": format_value(r.HG), "Y_R": format_value(r.Y_R), "Z_R": format_value(r.Z_R),
        "E_R": format_value(r.E_R), "Ehat_Rhat": format_value(r.Ehat_Rhat),
        **_stability_json(r.stability),
    }
    if r.conditions:
        result["conditions"] = [sympy.sstr(c) for c in r.conditions]
    if r.sign_conditions:
        result["sign_conditions"] = r.sign_conditions
    if r.hidden is not None:
        result["hidden_modes"] = format_value(r.hidden)
        result["input_output"] = {k: _value(v) for k, v in r.input_output.items()}
    unit = {"step": "R = 1/s", "ramp": "R = 1/s^2", "parabola": "R = 1/s^3 (r = t^2/2)"}[input_kind]
    lines = [
        f"G(s) = {sympy.sstr(g)}" + (f",  H(s) = {sympy.sstr(h)}" if h is not None else "")
        + (f",  F(s) = {sympy.sstr(f)}" if f is not None else ""),
        f"{_w('input', lang)}: {input_kind} ({unit})",
        f"H·G = {result['HG']}",
        f"Y/R = {result['Y_R']}",
        f"Z/R = {result['Z_R']}",
        f"E/R = {result['E_R']}   (E = R - Z)",
        f"Ê/R̂ = {result['Ehat_Rhat']}   (Ê = R̂ - Y, R = F·R̂)",
        f"{_w('stable_loop', lang)}: {_yes_no(r.stable, lang)}  ({r.reasons['stable'].text(lang)})",
        *_stability_lines(result, lang),
        f"{_w('type_HG', lang)}: {r.type};  Kp = {result['Kp']},  Kv = {result['Kv']},  Ka = {result['Ka']}",
        f"{_w('limit', lang)}: e_ss = lim s·E(s)·R(s) (s → 0) = {_shown(result['e_ss'], lang)}",
        f"ê_ss = {_shown(result['e_y_ss'], lang)},  y_ss = {_shown(result['y_ss'], lang)}",
    ]
    for key in ("e_ss", "e_y_ss", "y_ss"):
        if key in r.reasons and getattr(r, key) is None:
            lines.append(f"  {key}: {r.reasons[key].text(lang)}")
    return result, "\n".join(lines)


def _yes_no(flag: bool | None, lang: str) -> str:
    return _w("depends" if flag is None else "word_yes" if flag else "word_no", lang)


def _shown(value: str | None, lang: str) -> str:
    """A value of the report, or the words for no value (the reason follows)."""
    return value if value is not None else _w("no_value", lang)


def _stability_json(st) -> dict:
    """The keys a symbolic loop adds: the exact stable set of its one parameter, and why no
    value makes it stable."""
    out: dict[str, Any] = {}
    if st.stable_set is not None:
        out["stable_range"] = format_set(st.stable_set)
        out["parameter"] = st.params[0].name
    if st.never:
        out["never_stable"] = st.never[0]
    return out


def _stability_lines(result: dict, lang: str) -> list[str]:
    """The report's lines on a symbolic loop: the values of its one parameter for which it is
    stable, and the Routh conditions assumed."""
    lines = []
    if "stable_range" in result:
        if result["stable_range"] == "EmptySet":
            lines.append(_w("stable_for_none", lang).format(K=result["parameter"]))
        else:
            lines.append(f"{_w('stable_for', lang)} {result['parameter']} ∈ {result['stable_range']}")
    if result.get("conditions"):
        lines.append(f"{_w('assumed', lang)}: " + ", ".join(result["conditions"]))
    return lines


# ---- pd ----------------------------------------------------------------------------------------


def solve_pd(plant: str, zeta: str | None, wn: str | None, KP: str | None, KD: str | None,
             lang: str = "en") -> tuple[dict, str]:
    from exgen.engine.design import pd_design, pd_from_gains

    p = parse_input(plant, "--plant", names={"s"}, lang=lang)
    if zeta is not None and wn is not None and KP is None and KD is None:
        # a specification that needs a negative gain is answered, with a warning
        d = pd_design(parse_input(zeta, "--zeta", lang=lang), parse_input(wn, "--wn", lang=lang), p,
                      allow_negative=True)
    elif KP is not None and KD is not None and zeta is None and wn is None:
        d = pd_from_gains(parse_input(KP, "--KP", lang=lang), parse_input(KD, "--KD", lang=lang), p)
    else:
        raise UserError("give either --zeta and --wn, or --KP and --KD")
    result = {
        "KP": format_value(d.KP), "KD": format_value(d.KD),
        "zero": _value(d.zero), "zeta": format_value(d.zeta), "wn": format_value(d.wn),
        "alpha": format_value(d.alpha),
        "poles": [format_value(x) for x in d.poles],
        "characteristic": format_value(d.characteristic),
        "T": format_value(d.T),
        "warnings": [w.text(lang) for w in d.warnings],
        "warning_codes": [w.code for w in d.warnings],
    }
    lines = [
        f"P(s) = {sympy.sstr(p)},  K(s) = K_P + K_D s",
        f"{_w('characteristic', lang)}: {result['characteristic']}  =  s^2 + 2ζωn s + ωn^2",
        f"ζ = {result['zeta']},  ωn = {result['wn']}",
        f"K_P = {result['KP']},  K_D = {result['KD']}",
        f"{_w('zero', lang)}: " + (f"s = {result['zero']}" if result["zero"] is not None else _w("none", lang)),
        f"{_w('poles', lang)}: {', '.join(result['poles'])}",
        f"T(s) = {result['T']}  (α = {result['alpha']})",
        *result["warnings"],
    ]
    return result, "\n".join(lines)


# ---- disturbance -------------------------------------------------------------------------------


def solve_disturbance(plant: str, controller: str, amplitudes: dict[str, str | None],
                      lang: str = "en") -> tuple[dict, str]:
    from exgen.engine.disturbance import disturbance

    p = parse_input(plant, "--plant", lang=lang)
    k = parse_input(controller, "--controller", lang=lang)
    amps = {name: (parse_input(v, f"--{name}", lang=lang) if v is not None else None)
            for name, v in amplitudes.items()}
    d = disturbance(p, k, **amps)
    result = {
        "y_ss": _value(d.y_ss),
        "rejected": list(d.rejected),
        "stable": d.stable,
        "Y_R": format_value(d.Y_R), "Y_Du": format_value(d.Y_Du),
        "Y_Dy": format_value(d.Y_Dy), "Y_Dn": format_value(d.Y_Dn),
        "gains": ({k2: _value(v) for k2, v in d.gains.items()} if d.gains is not None else None),
        "reasons": {k2: {"code": v.code, "text": v.text(lang)} for k2, v in sorted(d.reasons.items())},
        **_stability_json(d.stability),
    }
    if d.conditions:
        result["conditions"] = [sympy.sstr(c) for c in d.conditions]
    lines = [
        f"P(s) = {sympy.sstr(p)},  K(s) = {sympy.sstr(k)}",
        "Y = P/(1+PK)·Du + PK/(1+PK)·(R - Dn) + 1/(1+PK)·Dy",
        f"Y/R  = {result['Y_R']}",
        f"Y/Du = {result['Y_Du']}",
        f"Y/Dy = {result['Y_Dy']}",
        f"Y/Dn = {result['Y_Dn']}",
        f"y_ss = {_shown(result['y_ss'], lang)}",
        *([f"  ({d.reasons['y_ss'].text(lang)})"] if "y_ss" in d.reasons else []),
        f"{_w('rejected', lang)}: {', '.join(d.rejected) if d.rejected else _w('none', lang)}",
        *_stability_lines(result, lang),
    ]
    return result, "\n".join(lines)


# ---- command -----------------------------------------------------------------------------------


def solve_command(args) -> int:
    lang = args.lang
    handlers: dict[str, Callable[[], tuple[dict, str]]] = {
        "routh": lambda: solve_routh(args.poly, args.param, args.var, lang),
        "ess": lambda: solve_ess(args.G, args.H, args.F, args.input, lang),
        "pd": lambda: solve_pd(args.plant, args.zeta, args.wn, args.KP, args.KD, lang),
        "disturbance": lambda: solve_disturbance(
            args.plant, args.controller, {n: getattr(args, n) for n in ("r", "du", "dy", "dn")}, lang),
    }
    result, report = handlers[args.problem]()
    if args.json:
        print(json.dumps(result, ensure_ascii=False, indent=2))
    else:
        print(report)
    return 0
