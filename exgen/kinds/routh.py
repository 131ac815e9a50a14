"""Kind `routh`: the Routh-Hurwitz criterion, as in the course notes.

Two setups:

* a loop ``1 + K G(s) H(s) = 0`` (setup ``G``, optional ``H``) or a characteristic polynomial in
  the gain ``K`` (setup ``poly`` with ``K``): the characteristic polynomial, the stability range of
  K (unions allowed), the critical gain and the oscillation frequency (from the auxiliary
  polynomial), the Routh table in K;
* a numeric polynomial (setup ``poly`` without ``K``): roots in the right half plane, on the
  imaginary axis, in the left half plane; stable / marginally stable / unstable; which special
  case occurs (none, I: a zero first element, II: a row of zeros); the Routh table (with epsilon).

Exact values come from `exgen.engine.stability` / `exgen.engine.routh`; every variant is checked by the numeric
oracles of `exgen.oracle` (root counts, the stability set over sampled gains, the roots at the
critical gain, the table in K against numeric root counts at sample gains). Known wrong answers
(only-positive-coefficients, an isolated excluded point ignored, the condition of one row only,
"stable" for a row of zeros, axis roots counted as RHP roots, the epsilon row ignored, ...) are
listed with feedback in Portuguese and English; each is kept only if the grader tells it apart
from the right answer and from the mistakes before it.
"""

from __future__ import annotations

import math
from fractions import Fraction

import sympy
from sympy import I, Poly, Symbol, oo

from exgen.engine import lti
from exgen.model.errors import UserError
from exgen.kinds import OracleDisagreement, Reject
from exgen.engine.routh import EPSILON, CaseI, CaseII, routh_table
from exgen.engine.stability import set_from_condition, stability_range, to_realset
from exgen.model.variant import Figure, OracleCheck, Question, Step, Table, TableRow, Variant

NAME = "routh"

DESCRIPTION = {
    "pt": "Critério de Routh-Hurwitz: faixa de K para estabilidade (uniões), ganho crítico e "
          "frequência de oscilação, tabela de Routh; raízes no semiplano direito e no eixo "
          "imaginário de um polinômio numérico, casos especiais I e II",
    "en": "Routh-Hurwitz criterion: the stability range of K (unions), critical gain and "
          "oscillation frequency, the Routh table; roots in the right half plane and on the "
          "imaginary axis of a numeric polynomial, special cases I and II",
}

SETUP_VARIABLES = ("s",)

SETUP_SCHEMA = {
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

FILTERS_SCHEMA = {
    "type": "object",
    "properties": {
        "special_case": {"enum": ["none", "I", "II"]},
        "range_shape": {"enum": ["bounded", "unbounded", "union"]},
        "critical_gain": {"type": "boolean"},
        "nonempty_range": {"type": "boolean"},
        "rational_range": {"type": "boolean"},
        "verdict": {"enum": ["stable", "marginal", "unstable"]},
    },
    "additionalProperties": False,
}

QUESTIONS = {
    "char_poly": {"pt": "o polinômio característico de 1 + K·G(s)·H(s) = 0 (a menos de uma constante)",
                  "en": "the characteristic polynomial of 1 + K·G(s)·H(s) = 0 (up to a constant)"},
    "range": {"pt": "o conjunto de K para o qual a malha fechada é estável (uniões permitidas)",
              "en": "the set of K for which the closed loop is stable (unions allowed)"},
    "critical_gain": {"pt": "o ganho crítico K* (raízes sobre o eixo imaginário)",
                      "en": "the critical gain K* (roots on the imaginary axis)"},
    "omega": {"pt": "a frequência de oscilação no ganho crítico (polinômio auxiliar), em rad/s",
              "en": "the oscillation frequency at the critical gain (auxiliary polynomial), in rad/s"},
    "table": {"pt": "a tabela de Routh (em K, ou com ε para um polinômio numérico)",
              "en": "the Routh table (in K, or with ε for a numeric polynomial)"},
    "rhp": {"pt": "número de raízes no semiplano direito (polinômio numérico)",
            "en": "number of roots in the right half plane (numeric polynomial)"},
    "jw": {"pt": "número de raízes sobre o eixo imaginário, s = 0 incluído (polinômio numérico)",
           "en": "number of roots on the imaginary axis, s = 0 included (numeric polynomial)"},
    "lhp": {"pt": "número de raízes no semiplano esquerdo (polinômio numérico)",
            "en": "number of roots in the left half plane (numeric polynomial)"},
    "verdict": {"pt": "estável, marginalmente estável ou instável (polinômio numérico)",
                "en": "stable, marginally stable or unstable (numeric polynomial)"},
    "special_case": {"pt": "qual caso especial ocorre na tabela: nenhum, I ou II (polinômio numérico)",
                     "en": "which special case occurs in the table: none, I or II (numeric polynomial)"},
}

CONTEXT = {
    "G": {"pt": "G(s) em LaTeX (sem o ganho K)", "en": "G(s) in LaTeX (without the gain K)"},
    "H": {"pt": "H(s) em LaTeX (1 sem sensor)", "en": "H(s) in LaTeX (1 without a sensor)"},
    "loop": {"pt": "K·G(s)·H(s) em LaTeX", "en": "K·G(s)·H(s) in LaTeX"},
    "poly": {"pt": "o polinômio característico em LaTeX (potências de s decrescentes)",
             "en": "the characteristic polynomial in LaTeX (descending powers of s)"},
    "equation": {"pt": "a equação característica em LaTeX (polinômio = 0)",
                 "en": "the characteristic equation in LaTeX (polynomial = 0)"},
    "degree": {"pt": "o grau do polinômio", "en": "the degree of the polynomial"},
    "gain": {"pt": "o nome do ganho (K)", "en": "the name of the gain (K)"},
    "has_sensor": {"pt": "verdadeiro quando há H(s)", "en": "true when there is an H(s)"},
}

S = Symbol("s")
K = Symbol("K")

_LATEX_NAMES = {EPSILON: r"\varepsilon"}

# ---------------------------------------------------------------------------------------------
# small helpers (text, LaTeX)
# ---------------------------------------------------------------------------------------------


def text(ctx, pt: str, en: str) -> dict:
    """A Text for the languages of the exercise."""
    both = {"pt": pt, "en": en}
    return {lang: both[lang] for lang in ctx.languages}


def latex(expr) -> str:
    return sympy.latex(expr, symbol_names=_LATEX_NAMES)


def latex_poly(expr, s: Symbol = S) -> str:
    key = (type(expr), expr, s.name)  # SymPy equality is structural (as srepr), and cheaper
    hit = _LATEX_POLY_CACHE.get(key)
    if hit is None:
        hit = _latex_poly(expr, s)
        if len(_LATEX_POLY_CACHE) > 4096:
            _LATEX_POLY_CACHE.clear()
        _LATEX_POLY_CACHE[key] = hit
    return hit


_LATEX_POLY_CACHE: dict = {}


def _latex_poly(expr, s: Symbol = S) -> str:
    """A polynomial in s in descending powers, coefficients (possibly in K) in parentheses when
    they are sums: ``s^{3} + 5 s^{2} + \\left(K - 6\\right) s + K``."""
    P = Poly(sympy.expand(expr), s)
    out = ""
    for (k,), c in sorted(P.terms(), key=lambda t: -t[0][0]):
        c = sympy.factor(c) if c.free_symbols else sympy.sympify(c)
        neg = c.could_extract_minus_sign()
        mag = -c if neg else c
        power = "" if k == 0 else ("s" if k == 1 else f"s^{{{k}}}")
        if mag == 1 and k > 0:
            body = power
        else:
            cl = latex(mag)
            if isinstance(mag, sympy.Add):
                cl = rf"\left({cl}\right)"
            body = f"{cl} {power}".strip()
        if not out:
            out = ("-" if neg else "") + body
        else:
            out += (" - " if neg else " + ") + body
    return out or "0"


def _end_latex(x) -> str:
    if x == oo:
        return r"\infty"
    if x == -oo:
        return r"-\infty"
    return latex(x)


def latex_set(spans, lang: str = "en") -> str:
    spans = tuple(spans)
    if not spans:
        return r"\emptyset"
    sep = r";\ " if lang == "pt" else ", "
    parts = []
    for sp in spans:
        left = "[" if sp.lo_closed else "("
        right = "]" if sp.hi_closed else ")"
        parts.append(rf"\left{left}{_end_latex(sp.lo)}{sep}{_end_latex(sp.hi)}\right{right}")
    return r" \cup ".join(parts)


def latex_condition(spans, var: str = "K", lang: str = "en") -> str:
    """`K > a`, `a < K < b`, `K < b` for one interval; `K \\in ...` otherwise."""
    spans = tuple(spans)
    if len(spans) == 1 and not spans[0].lo_closed and not spans[0].hi_closed:
        sp = spans[0]
        if sp.lo == -oo and sp.hi == oo:
            return rf"{var} \in \mathbb{{R}}"
        if sp.hi == oo:
            return rf"{var} > {latex(sp.lo)}"
        if sp.lo == -oo:
            return rf"{var} < {latex(sp.hi)}"
        return rf"{latex(sp.lo)} < {var} < {latex(sp.hi)}"
    return rf"{var} \in {latex_set(spans, lang)}"


def root_latex(r) -> str:
    """A root as a person writes it: `-2`, `j\\sqrt{7}`, `-1 + j2`."""
    re_, im_ = (sympy.nsimplify(x) if x.is_Float else x for x in sympy.sympify(r).as_real_imag())
    re_, im_ = _simple(re_), _simple(im_)
    if im_ == 0:
        return latex(re_)
    mag = latex(abs(im_)) if abs(im_) != 1 else ""
    jpart = ("-" if im_ < 0 else "") + "j" + mag
    if re_ == 0:
        return jpart
    return f"{latex(re_)} {'-' if im_ < 0 else '+'} j{mag}"


def fmt(value) -> str:
    from grader.text import format_value

    return format_value(sympy.sympify(value))


def fmt_set(spans) -> str:
    from grader.text import format_set

    return format_set(to_realset(tuple(spans)))


def row_label(power: int) -> str:
    return f"s^{{{power}}}" if power != 1 else "s^{1}"


def _simple(x) -> sympy.Expr:
    """A readable exact form of an algebraic number."""
    x = sympy.sympify(x)
    if x.is_Rational:
        return x
    return sympy.radsimp(sympy.expand(x))


def _float(x) -> float:
    return float(sympy.N(x, 30))


def _rounded(z: complex, digits: int = 6) -> list[float]:
    re_, im_ = round(z.real, digits), round(z.imag, digits)
    return [0.0 if re_ == 0 else re_, 0.0 if im_ == 0 else im_]


def finalize_mistakes(spec: dict) -> dict:
    """Keep the known wrong answers the grader tells apart: a mistake graded as correct, or as
    a mistake listed before it, is dropped (it could never be reported as itself)."""
    from grader.answers import classify  # grader.evaluate's verdict, without its texts

    kept: list = []
    for m in spec.get("mistakes", []):
        trial = dict(spec)
        trial["mistakes"] = kept
        correct, note = classify(trial, m["expected"] if isinstance(m["expected"], str) else _table_text(m["expected"]))
        if correct or note in {k["note"] for k in kept}:
            continue
        kept.append(m)
    out = dict(spec)
    if kept:
        out["mistakes"] = kept
    else:
        out.pop("mistakes", None)
    return out


def _table_text(rows) -> str:
    return "\n".join(", ".join(str(c) for c in row) for row in rows)


def mistake(note: str, expected, pt: str, en: str, ctx, score: float = 0.0) -> dict:
    return {"expected": expected, "note": note, "score": score, "feedback": text(ctx, pt, en)}


def tf_display(tf):
    """num/den with both factored over the rationals (as lti's display, from Poly.factor_list,
    which is several times faster than factoring the expression)."""
    if tf.num.is_zero:
        return sympy.Integer(0)
    if not tf.is_numeric or not (tf.num.domain.is_QQ or tf.num.domain.is_ZZ) \
            or not (tf.den.domain.is_QQ or tf.den.domain.is_ZZ):
        return tf.display()

    def part(p):
        c, fs = p.factor_list()
        return sympy.sympify(c), [f.as_expr() ** m for f, m in fs]

    cn, fn = part(tf.num)
    cd, fd = part(tf.den)
    c = cn / cd
    num = sympy.Mul(c.p, *fn)
    den = sympy.Mul(c.q, *fd)
    return num / den if den != 1 else num


# ---------------------------------------------------------------------------------------------
# Routh tables as variant Tables (also used by the ess kind)
# ---------------------------------------------------------------------------------------------


_ENTRY_CACHE: dict = {}


def _entry(e):
    """(factored entry, its LaTeX), memoized (the same entries recur in a build)."""
    key = (type(e), e)  # structural equality, as srepr
    hit = _ENTRY_CACHE.get(key)
    if hit is None:
        f = sympy.factor(e) if e.free_symbols else e
        hit = (f, latex(f))
        if len(_ENTRY_CACHE) > 20000:
            _ENTRY_CACHE.clear()
        _ENTRY_CACHE[key] = hit
    return hit


def table_view(ctx, tab, caption: dict | None = None) -> Table:
    """The Routh table of `exgen.engine.routh.routh_table` as a variant Table, with a note on every row
    that is not computed the regular way (epsilon, derivative of the auxiliary polynomial)."""
    aux_by_power = {apow - 1: (aux, der) for apow, aux, der in tab.auxiliaries}
    rows = []
    for r in tab.rows:
        note = None
        if r.how == "epsilon":
            note = text(ctx, "primeiro elemento nulo substituído por $\\varepsilon \\to 0^+$ (caso especial I)",
                        "zero first element replaced by $\\varepsilon \\to 0^+$ (special case I)")
        elif r.how == "auxiliary-derivative":
            aux, der = aux_by_power.get(r.power, (None, None))
            if aux is not None:
                a, d = latex_poly(aux, tab.s), latex_poly(der, tab.s)
                note = text(ctx, f"linha de zeros: coeficientes de $A'(s) = {d}$, com $A(s) = {a}$ (caso especial II)",
                            f"row of zeros: coefficients of $A'(s) = {d}$, with $A(s) = {a}$ (special case II)")
            else:  # pragma: no cover - the engine always records the auxiliary polynomial
                note = text(ctx, "linha de zeros (caso especial II)", "row of zeros (special case II)")
        rows.append(TableRow(row_label(r.power), tuple(_entry(e)[1] for e in r.entries), note=note))
    return Table(rows=tuple(rows), caption=caption)


def blank_table(ctx, tab) -> Table:
    """The table to complete: the two coefficient rows, the other rows blank."""
    rows = []
    for i, r in enumerate(tab.rows):
        cells = r.computed if i < 2 else ("",) * len(r.entries)
        rows.append(TableRow(row_label(r.power), tuple(latex(c) if c != "" else "" for c in cells)))
    return Table(rows=tuple(rows), caption=text(ctx, "Tabela de Routh a completar", "Routh table to complete"))


def table_expected(tab) -> list[list[str]]:
    return [[fmt(_entry(e)[0]) for e in r.entries] for r in tab.rows]


# ---------------------------------------------------------------------------------------------
# build
# ---------------------------------------------------------------------------------------------

_PARAM_ONLY = ("char_poly", "range", "critical_gain", "omega")
_NUMERIC_ONLY = ("rhp", "jw", "lhp", "verdict", "special_case")


def _where(ctx, key: str) -> str | None:
    return ctx.exercise.locations.get(key) or ctx.exercise.locations.get("") or None


def cached_build(build_fn, size: int = 256):
    """Memoize a kind's build over (exercise, drawn parameters): a build is deterministic, and
    the sampler draws the same parameters many times (students, `exgen validate`). A Reject or
    an OracleDisagreement is remembered too. Least recently used entries go first (a variant
    with figures holds some 100 kB of floats)."""
    import copy
    import json
    from collections import OrderedDict
    from dataclasses import replace

    cache: OrderedDict = OrderedDict()

    def wrapper(ctx):
        ex = ctx.exercise
        try:
            # control_oracles too: see exgen.kinds.pd.memoized
            key = json.dumps([ex.source, ex.bank, ex.id, ex.kind, ex.setup, ex.filters, ex.questions,
                              ex.statement, ex.title, list(ctx.languages),
                              sorted((k, sympy.srepr(v)) for k, v in ctx.params.items()),
                              bool(getattr(ctx, "control_oracles", True))],
                             sort_keys=True, default=str)
        except (TypeError, ValueError):  # pragma: no cover - unusual setup values
            return build_fn(ctx)
        hit = cache.get(key)
        if hit is None:
            try:
                hit = ("ok", build_fn(ctx))
            except (Reject, OracleDisagreement) as exc:
                hit = ("raise", exc)
            cache[key] = hit
            while len(cache) > size:
                cache.popitem(last=False)
        else:
            cache.move_to_end(key)
        kind, value = hit
        if kind == "raise":
            if isinstance(value, Reject):
                raise Reject(value.filter_name, value.detail)
            raise OracleDisagreement(*value.args)
        # the answer specs are plain dicts a caller might edit: each caller gets its own; the
        # rest (text, tables, figure data) is treated as read-only by everything downstream
        return replace(value, questions=copy.deepcopy(value.questions))

    wrapper.cache = cache
    wrapper.__wrapped__ = build_fn
    wrapper.__doc__ = build_fn.__doc__
    return wrapper


@cached_build
def build(ctx):
    """Solve, verify with the oracles, build the Variant (see the module docstring)."""
    setup = ctx.exercise.setup
    if "K" in ctx.params:
        raise UserError(f"{ctx.exercise.id}: 'K' is the gain of kind routh; use another parameter name",
                        _where(ctx, "params.K"))
    if "G" in setup:
        G = ctx.expr("G")
        H = ctx.expr("H") if "H" in setup else None
        return _build_param(ctx, G=G, H=H)
    if "H" in setup:
        raise UserError(f"{ctx.exercise.id}.setup.H: a sensor goes with G (the loop 1 + K·G·H)",
                        _where(ctx, "setup.H"))
    poly = sympy.expand(ctx.expr("poly", ("s", "K")))
    if poly.has(K):
        return _build_param(ctx, poly=poly)
    return _build_numeric(ctx, poly)


def _check_questions(ctx, allowed_mode: str):
    bad = _NUMERIC_ONLY if allowed_mode == "param" else _PARAM_ONLY
    for qid in bad:
        if ctx.asked(qid):
            need = ("a numeric polynomial (setup poly without K)" if allowed_mode == "param"
                    else "a gain K (setup G, or poly with K)")
            raise UserError(f"{ctx.exercise.id}.questions.{qid}: this question needs {need}",
                            _where(ctx, f"questions.{qid}"))
    for key in ("range_shape", "critical_gain", "nonempty_range", "rational_range") if allowed_mode == "numeric" else ("verdict",):
        if key in ctx.exercise.filters:
            raise UserError(f"{ctx.exercise.id}.filters.{key}: this filter needs "
                            + ("a gain K" if allowed_mode == "numeric" else "a numeric polynomial"),
                            _where(ctx, f"filters.{key}"))


# ------------------------------------------------------------------------------ with a gain K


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
        return _simple(v)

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


def _pz_figure(ctx, name: str, poles, zeros, caption) -> Figure:
    return Figure(name=name, kind="pole-zero",
                  data={"poles": [_rounded(z) for z in poles], "zeros": [_rounded(z) for z in zeros]},
                  caption=caption)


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
        vals = []
        for num, den in col:
            d = _horner(den, x)
            if d == 0:
                vals = None
                break
            vals.append(_horner(num, x) / d)
        if vals is None or any(v == 0 for v in vals):
            continue
        coeffs = []
        for num, den in pk:
            d = _horner(den, x)
            if d == 0:
                coeffs = None
                break
            coeffs.append(_horner(num, x) / d)
        if coeffs is None or coeffs[0] == 0:
            continue
        signs = [1 if v > 0 else -1 for v in vals]
        changes = sum(1 for a, b in zip(signs, signs[1:]) if a != b)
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


def _build_param(ctx, G=None, H=None, poly=None):
    _check_questions(ctx, "param")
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
        zeros_expr = None
        if ctx.asked("char_poly"):
            raise UserError(f"{ctx.exercise.id}.questions.char_poly: the polynomial is given (setup poly); "
                            "ask it with setup G", _where(ctx, "questions.char_poly"))
    if Poly(poly, S).degree() < 1:
        raise Reject("degree", "the characteristic polynomial is constant")
    res = stability_range(poly, S, K)
    spans = res.set
    tab = res.table
    kinds = {type(c) for c in tab.special_cases}
    # ---- filters
    sc = filters.get("special_case")
    if sc is not None:
        has1, has2 = CaseI in kinds, CaseII in kinds
        got = "II" if has2 and not has1 else "I" if has1 and not has2 else "none" if not (has1 or has2) else "both"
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

    # ---- oracle: the stability set, sampled
    from exgen.oracle import check_stability_set

    chk = check_stability_set(poly, S, K, spans)
    if not chk.ok:
        raise OracleDisagreement("stability set: " + "; ".join(chk.problems[:3]))
    if chk.inconclusive:
        raise Reject("oracle_inconclusive", chk.inconclusive[0])
    checks = [OracleCheck("stability-set", f"{chk.points} sampled gains agree with {fmt_set(spans)} (numeric roots)")]
    table_samples = _table_in_K_check(res, poly)
    checks.append(OracleCheck("routh-table", "first-column sign changes = numeric RHP roots at K = "
                              + ", ".join(fmt(x) for x in table_samples)))
    Kstar = omega = None
    aux = None
    if crit is not None:
        Kstar = _simple(crit.K)
        omega = _simple([w for w in crit.omegas if _float(w) > 0][0])
        rts = _roots_float(poly, at=Kstar)
        wf = _float(omega)
        scale = max(1.0, max(abs(z) for z in rts))
        if not any(abs(z - 1j * wf) < 1e-6 * scale for z in rts):
            raise OracleDisagreement(f"no numeric root at j{wf:.9g} for K* = {_float(Kstar):.12g}")
        aux = _aux_at(tab, Kstar)
        if aux is not None:
            val = sympy.N(aux[1].subs(S, I * omega), 50)
            if abs(complex(val)) > 1e-30 * max(1.0, abs(_float(Kstar))):
                raise OracleDisagreement(f"A(j w) = {val} != 0 at the critical gain")
        checks.append(OracleCheck("critical-gain", f"numeric roots at K* = {fmt(Kstar)} include ±j{fmt(omega)}"))

    pc = res.positive_coefficients()

    # ---- values for the templates
    deg = Poly(poly, S).degree()
    gd = tf_display(g) if g is not None else None
    hd = tf_display(h) if h is not None else None
    loop = ""
    if g is not None:
        loop = "K " + (rf"\left({latex(gd)}\right)" if isinstance(gd, sympy.Add) else latex(gd))
        if h is not None:
            loop += rf" \cdot {latex(hd)}"
    values = {
        "G": latex(gd) if g is not None else "",
        "H": latex(hd) if h is not None else "1",
        "loop": loop,
        "poly": latex_poly(poly),
        "equation": latex_poly(poly) + " = 0",
        "degree": deg,
        "gain": "K",
        "has_sensor": h is not None,
    }

    # ---- questions
    questions = []
    if ctx.asked("char_poly"):
        eq_kgh = "1 + K\\,G(s)H(s)" if h is not None else "1 + K\\,G(s)"
        wrong = sympy.expand(poly - 2 * K * kterm)  # den - K num: 1 - K G H
        spec = {"type": "polynomial", "expected": fmt(poly), "variable": "s", "names": ["s", "K"],
                "aliases": {"k": "K"}, "up_to_constant": True,
                "mistakes": [mistake("mistake:positive-feedback", fmt(wrong),
                                     "A realimentação é negativa: a equação característica é 1 + K·G(s)·H(s) = 0, não 1 − K·G(s)·H(s) = 0.",
                                     "The feedback is negative: the characteristic equation is 1 + K·G(s)·H(s) = 0, not 1 − K·G(s)·H(s) = 0.", ctx)]}
        questions.append(_question(ctx, "char_poly", spec,
                                   text(ctx, f"Escreva o polinômio característico da malha fechada, ${eq_kgh} = 0$, em potências de $s$.",
                                        f"Write the closed-loop characteristic polynomial, ${eq_kgh} = 0$, in powers of $s$."),
                                   {lang: f"${latex_poly(poly)}$" for lang in ctx.languages}, values))
    if ctx.asked("range"):
        questions.append(_question(ctx, "range", _range_spec(ctx, res, pc),
                                   text(ctx, "Para que valores de $K$ a malha fechada é estável? (Responda com um intervalo, uma desigualdade ou uma união.)",
                                        "For which values of $K$ is the closed loop stable? (Answer with an interval, an inequality or a union.)"),
                                   {lang: f"${latex_condition(spans, 'K', lang)}$" for lang in ctx.languages}, values))
    if ctx.asked("critical_gain"):
        spec = {"type": "number", "expected": fmt(Kstar)}
        questions.append(_question(ctx, "critical_gain", spec,
                                   text(ctx, "Qual é o ganho crítico $K^*$, no qual raízes da malha fechada ficam sobre o eixo imaginário?",
                                        "What is the critical gain $K^*$, at which closed-loop roots lie on the imaginary axis?"),
                                   {lang: f"$K^* = {latex(Kstar)}$" for lang in ctx.languages}, values))
    if ctx.asked("omega"):
        ms = [mistake("mistake:omega-squared", fmt(_simple(omega ** 2)),
                      "Esse é ω², a raiz de A(s) em s²; a frequência é ω = √(ω²).",
                      "That is ω², the root of A(s) in s²; the frequency is ω = √(ω²).", ctx),
              mistake("mistake:hertz", fmt(omega / (2 * sympy.pi)),
                      "A frequência pedida é em rad/s (ω), não em Hz (ω/2π).",
                      "The frequency asked for is in rad/s (ω), not in Hz (ω/2π).", ctx)]
        spec = {"type": "number", "expected": fmt(omega), "mistakes": ms}
        questions.append(_question(ctx, "omega", spec,
                                   text(ctx, "Com que frequência (em rad/s) a malha fechada oscila no ganho crítico?",
                                        "At which frequency (in rad/s) does the closed loop oscillate at the critical gain?"),
                                   {lang: f"$\\omega = {latex(omega)}$ rad/s" for lang in ctx.languages}, values))
    tables = ()
    if ctx.asked("table"):
        spec = {"type": "table", "expected": table_expected(tab), "names": ["K"], "aliases": {"k": "K"},
                "compare": "rows"}
        questions.append(_question(ctx, "table", spec,
                                   text(ctx, "Complete a tabela de Routh em função de $K$ (uma linha por potência de $s$, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha).",
                                        "Complete the Routh table as a function of $K$ (one row per power of $s$, highest first; rows separated by semicolons or line breaks)."),
                                   {lang: _table_solution(tab, lang) for lang in ctx.languages}, values))
        tables = (blank_table(ctx, tab),)

    # ---- figures and steps
    figures = []
    steps = _param_steps(ctx, res, pc, poly, g, h, crit, Kstar, omega, aux, values)
    if spans:
        K0 = _sample_gain(spans)
        poles = _roots_float(poly, at=K0)
        zeros = _roots_float(zeros_expr) if zeros_expr is not None and Poly(zeros_expr, S).degree() > 0 else []
        figures.append(_pz_figure(ctx, "pz", poles, zeros,
                                  text(ctx, f"Polos (×) e zeros (○) da malha fechada para $K = {latex(K0)}$ (estável).",
                                       f"Closed-loop poles (×) and zeros (○) for $K = {latex(K0)}$ (stable).")))
        steps.append(Step(title=text(ctx, "Verificação gráfica", "A picture"),
                          body=text(ctx, f"Para $K = {latex(K0)}$, dentro da faixa, todos os polos estão no semiplano esquerdo.",
                                    f"For $K = {latex(K0)}$, inside the range, every pole is in the left half plane."),
                          figure="pz"))
    if Kstar is not None:
        poles = _roots_float(poly, at=Kstar)
        zeros = _roots_float(zeros_expr) if zeros_expr is not None and Poly(zeros_expr, S).degree() > 0 else []
        figures.append(_pz_figure(ctx, "pz_critical", poles, zeros,
                                  text(ctx, f"Polos (×) e zeros (○) no ganho crítico $K^* = {latex(Kstar)}$: um par em $\\pm j{latex(omega)}$.",
                                       f"Poles (×) and zeros (○) at the critical gain $K^* = {latex(Kstar)}$: a pair at $\\pm j{latex(omega)}$.")))
    statement = ctx.render(ctx.exercise.statement, **values)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=statement, questions=in_bank_order(ctx, questions), steps=tuple(steps), figures=tuple(figures),
        tables=tables, checks=tuple(checks),
    )


def in_bank_order(ctx, questions) -> tuple:
    """The questions in the order the bank lists them."""
    order = list(ctx.exercise.questions)
    return tuple(sorted(questions, key=lambda q: order.index(q.id)))


def _question(ctx, qid, spec, default_prompt, solution, values) -> Question:
    spec = finalize_mistakes(spec)
    prompt = ctx.render(ctx.prompt(qid, default_prompt), **values)
    return Question(id=qid, prompt=prompt, answer=spec, points=ctx.points(qid), solution=solution)


def _row_name(power: int) -> str:
    return f"s^{power}"


def _range_spec(ctx, res, pc) -> dict:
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

    add(res.ignoring_isolated(), mistake(
        "mistake:isolated-point", None,
        "Há um valor isolado de K em que uma entrada da primeira coluna se anula (raízes sobre o eixo imaginário): ele deve ser excluído.",
        "At an isolated value of K an entry of the first column vanishes (roots on the imaginary axis): it must be excluded.", ctx))
    add(pc, mistake(
        "mistake:positive-coefficients", None,
        "Coeficientes todos positivos é condição necessária, mas não suficiente: é preciso que toda a primeira coluna da tabela de Routh seja positiva.",
        "All coefficients positive is a necessary condition, not a sufficient one: every entry of the Routh first column must be positive.", ctx))
    if res.table is not None and not res.table.has_epsilon:
        for r in res.table.rows:
            e = r.entries[0]
            if not sympy.sympify(e).has(K):
                continue
            only = set_from_condition([e], K, "all-positive")
            name = _row_name(r.power)
            add(only, mistake(
                "mistake:one-row-only", None,
                f"Você usou só a condição da linha {name} da primeira coluna; todas as entradas da primeira coluna devem ser positivas ao mesmo tempo.",
                f"You used only the condition of row {name} of the first column; every entry of the first column must be positive at the same time.", ctx))
    spec = {"type": "set", "expected": fmt_set(spans), "variable": "K", "names": ["K"], "aliases": {"k": "K"}}
    if ms:
        spec["mistakes"] = ms
    return spec


def _table_solution(tab, lang: str) -> str:
    lines = []
    for r in tab.rows:
        cells = " & ".join(_entry(e)[1] for e in r.entries)
        lines.append(f"{row_label(r.power)}: & {cells}")
    return "$$\\begin{array}{l" + "c" * max(len(r.entries) for r in tab.rows) + "} " + " \\\\ ".join(lines) + " \\end{array}$$"


def _param_steps(ctx, res, pc, poly, g, h, crit, Kstar, omega, aux, values) -> list:
    steps = []
    spans = tuple(res.set)
    if g is not None:
        loop = values["loop"]
        steps.append(Step(
            title=text(ctx, "Equação característica", "Characteristic equation"),
            body=text(ctx, f"$$1 + {loop} = 0 \\quad\\Longrightarrow\\quad {latex_poly(poly)} = 0$$",
                      f"$$1 + {loop} = 0 \\quad\\Longrightarrow\\quad {latex_poly(poly)} = 0$$")))
    else:
        steps.append(Step(title=text(ctx, "Equação característica", "Characteristic equation"),
                          body=text(ctx, f"$${latex_poly(poly)} = 0$$", f"$${latex_poly(poly)} = 0$$")))
    empty = "K \\in \\emptyset"
    pc_pt = latex_condition(pc, "K", "pt") if pc else empty
    pc_en = latex_condition(pc, "K", "en") if pc else empty
    steps.append(Step(
        title=text(ctx, "Condição necessária", "Necessary condition"),
        body=text(ctx, f"Todos os coeficientes positivos: ${pc_pt}$. "
                       "É necessária, mas não suficiente: a tabela de Routh decide.",
                  f"All coefficients positive: ${pc_en}$. "
                  "Necessary, not sufficient: the Routh table decides.")))
    tab = res.table
    steps.append(Step(title=text(ctx, "Tabela de Routh", "Routh table"),
                      body=text(ctx, "Os coeficientes formam as duas primeiras linhas; as demais vêm da regra de Routh.",
                                "The coefficients fill the first two rows; the others follow from Routh's rule."),
                      table=table_view(ctx, tab)))
    conds = lti.tidy_conditions(tab.first_column)
    cond_tex = ",\\quad ".join(latex(c) for c in conds) if conds else ""
    first = ",\\ ".join(_entry(e)[1] for e in tab.first_column)
    body_pt = f"Primeira coluna: ${first}$. Para que não haja troca de sinal, todas devem ser positivas:"
    body_en = f"First column: ${first}$. For no sign change, all must be positive:"
    if cond_tex:
        body_pt += f" $$ {cond_tex} $$"
        body_en += f" $$ {cond_tex} $$"
    else:
        body_pt += " não há condição em $K$."
        body_en += " there is no condition on $K$."
    steps.append(Step(title=text(ctx, "Condições da primeira coluna", "First-column conditions"),
                      body=text(ctx, body_pt, body_en)))
    excluded = [c for c in res.critical if c.boundary and any(sp.lo == c.K for sp in spans) and any(sp.hi == c.K for sp in spans)]
    extra_pt = extra_en = ""
    if excluded:
        pts = ", ".join(f"$K = {latex(_simple(c.K))}$" for c in excluded)
        extra_pt = f" O(s) ponto(s) isolado(s) {pts} fica(m) de fora: ali há raízes sobre o eixo imaginário."
        extra_en = f" The isolated point(s) {pts} are excluded: there the loop has roots on the imaginary axis."
    if spans:
        concl_pt = f"A malha fechada é estável se e somente se ${latex_condition(spans, 'K', 'pt')}$.{extra_pt}"
        concl_en = f"The closed loop is stable if and only if ${latex_condition(spans, 'K', 'en')}$.{extra_en}"
    else:
        concl_pt = "Nenhum valor de $K$ torna a malha fechada estável: $K \\in \\emptyset$."
        concl_en = "No value of $K$ makes the closed loop stable: $K \\in \\emptyset$."
    steps.append(Step(title=text(ctx, "Conclusão", "Conclusion"), body=text(ctx, concl_pt, concl_en)))
    if crit is not None and Kstar is not None:
        w = latex(omega)
        if aux is not None:
            apow, A = aux
            a_tex = latex_poly(A)
            body_pt = (f"Em $K^* = {latex(Kstar)}$ a linha $s^{{{apow - 1}}}$ se anula (caso especial II). "
                       f"O polinômio auxiliar da linha $s^{{{apow}}}$ é $$A(s) = {a_tex} = 0 \\quad\\Longrightarrow\\quad s = \\pm j{w},$$ "
                       f"logo a malha oscila com $\\omega = {w}$ rad/s.")
            body_en = (f"At $K^* = {latex(Kstar)}$ the row $s^{{{apow - 1}}}$ vanishes (special case II). "
                       f"The auxiliary polynomial of row $s^{{{apow}}}$ is $$A(s) = {a_tex} = 0 \\quad\\Longrightarrow\\quad s = \\pm j{w},$$ "
                       f"so the loop oscillates at $\\omega = {w}$ rad/s.")
        else:
            body_pt = (f"Em $K^* = {latex(Kstar)}$ o polinômio tem as raízes $s = \\pm j{w}$ "
                       f"(parte real e imaginária de $p(j\\omega)$ nulas): a malha oscila com $\\omega = {w}$ rad/s.")
            body_en = (f"At $K^* = {latex(Kstar)}$ the polynomial has the roots $s = \\pm j{w}$ "
                       f"(real and imaginary parts of $p(j\\omega)$ zero): the loop oscillates at $\\omega = {w}$ rad/s.")
        steps.append(Step(title=text(ctx, "Ganho crítico e frequência de oscilação", "Critical gain and frequency"),
                          body=text(ctx, body_pt, body_en), figure="pz_critical"))
    return steps


# ------------------------------------------------------------------------------ numeric polynomial

_VERDICT_OPTIONS = [
    {"id": "stable", "label": {"pt": "estável", "en": "stable"}},
    {"id": "marginal", "label": {"pt": "marginalmente estável", "en": "marginally stable"}},
    {"id": "unstable", "label": {"pt": "instável", "en": "unstable"}},
]
_CASE_OPTIONS = [
    {"id": "none", "label": {"pt": "nenhum", "en": "none"}},
    {"id": "I", "label": {"pt": "caso especial I (zero na primeira coluna)", "en": "special case I (a zero in the first column)"}},
    {"id": "II", "label": {"pt": "caso especial II (linha de zeros)", "en": "special case II (a row of zeros)"}},
]
_VERDICT_WORDS = {"stable": ("estável", "stable"), "marginal": ("marginalmente estável", "marginally stable"),
                  "unstable": ("instável", "unstable")}


def _options(ctx, options):
    return [{"id": o["id"], "label": {lang: o["label"][lang] for lang in ctx.languages}} for o in options]


def _changes(signs) -> int:
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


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


def _build_numeric(ctx, poly):
    _check_questions(ctx, "numeric")
    filters = ctx.exercise.filters
    P = Poly(poly, S)
    if P.degree() < 1:
        raise Reject("degree", "constant polynomial")
    if any(not c.is_Rational for c in P.all_coeffs()):
        raise UserError(f"{ctx.exercise.id}.setup.poly: the coefficients must be rational numbers",
                        _where(ctx, "setup.poly"))
    if P.LC() < 0:
        P = -P
    poly = P.as_expr()
    tab = routh_table(P, S)
    counts = tab.counts
    has1 = any(isinstance(c, CaseI) for c in tab.special_cases)
    has2 = any(isinstance(c, CaseII) for c in tab.special_cases)
    case = "II" if has2 and not has1 else "I" if has1 and not has2 else "none" if not (has1 or has2) else "both"
    sc = filters.get("special_case")
    if sc is not None and case != sc:
        raise Reject("special_case", case)
    if ctx.asked("special_case") and case == "both":
        raise Reject("special_case", "both special cases occur")
    vf = filters.get("verdict")
    if vf is not None and counts.verdict != vf:
        raise Reject("verdict", counts.verdict)
    if tab.origin_multiplicity and (ctx.asked("table") or ctx.asked("special_case")):
        raise Reject("origin_root", "a root at s = 0 (the table would be of p(s)/s^k)")

    # ---- oracle: numeric root counts
    from exgen.oracle import OracleInconclusive, count_roots_numeric

    try:
        nc = count_roots_numeric(P.all_coeffs())
    except OracleInconclusive as exc:
        raise Reject("oracle_inconclusive", str(exc)) from None
    if (nc.rhp, nc.jw, nc.lhp, nc.jw_simple) != (counts.rhp, counts.jw, counts.lhp, counts.jw_simple):
        raise OracleDisagreement(f"Routh counts {counts} but numeric roots give rhp={nc.rhp}, jw={nc.jw}, "
                                 f"lhp={nc.lhp}, simple={nc.jw_simple}")
    checks = [OracleCheck("roots", f"numeric roots: {nc.rhp} in the RHP, {nc.jw} on the axis, {nc.lhp} in the LHP")]

    deg = P.degree()
    values = {"G": "", "H": "1", "loop": "", "poly": latex_poly(poly), "equation": latex_poly(poly) + " = 0",
              "degree": deg, "gain": "K", "has_sensor": False}
    all_pos = all(c > 0 for c in P.all_coeffs())
    questions = []
    eps_rows = [i for i, r in enumerate(tab.rows) if r.how == "epsilon"]
    if ctx.asked("rhp"):
        ms = []
        if counts.jw:
            ms.append(mistake("mistake:axis-as-rhp", str(counts.rhp + counts.jw),
                              "As raízes sobre o eixo imaginário (do polinômio auxiliar) não estão no semiplano direito: não as conte ali.",
                              "The roots on the imaginary axis (from the auxiliary polynomial) are not in the right half plane: do not count them there.", ctx))
        if eps_rows and tab.signs is not None:
            naive = _naive_epsilon_signs(tab)
            if naive is not None:
                ms.append(mistake("mistake:epsilon-sign-ignored", str(_changes(naive)),
                                  "Ao tomar ε → 0⁺, os termos em 1/ε dominam e podem trocar o sinal da entrada (ex.: −3 − 2/ε < 0); não os despreze.",
                                  "As ε → 0⁺ the 1/ε terms dominate and may change the sign of the entry (e.g. −3 − 2/ε < 0); do not drop them.", ctx))
            kept = [sg for i, sg in enumerate(tab.signs) if i not in eps_rows]
            ms.append(mistake("mistake:epsilon-row-ignored", str(_changes(kept)),
                              "A linha com ε também conta: tome ε → 0⁺ e conte as trocas de sinal que passam por ela.",
                              "The row with ε counts too: take ε → 0⁺ and count the sign changes through it.", ctx))
        spec = {"type": "integer", "expected": str(counts.rhp), "mistakes": ms}
        questions.append(_question(ctx, "rhp", spec,
                                   text(ctx, "Quantas raízes têm parte real positiva (semiplano direito)?",
                                        "How many roots have a positive real part (right half plane)?"),
                                   {lang: f"${counts.rhp}$" for lang in ctx.languages}, values))
    if ctx.asked("jw"):
        ms = []
        if has1 and counts.jw == 0:
            ms.append(mistake("mistake:zero-means-axis", "2",
                              "Um zero só no primeiro elemento (caso especial I) não indica raízes no eixo imaginário: troque-o por ε e conte as trocas de sinal.",
                              "A zero first element alone (special case I) does not mean roots on the imaginary axis: replace it by ε and count the sign changes.", ctx))
        if has2 and counts.jw:
            ms.append(mistake("mistake:zero-row-ignored", "0",
                              "A linha de zeros (caso especial II) indica raízes simétricas em relação à origem: as do polinômio auxiliar sobre o eixo imaginário contam aqui.",
                              "The row of zeros (special case II) means roots symmetric about the origin: those of the auxiliary polynomial on the imaginary axis count here.", ctx))
        spec = {"type": "integer", "expected": str(counts.jw), "mistakes": ms}
        questions.append(_question(ctx, "jw", spec,
                                   text(ctx, "Quantas raízes estão sobre o eixo imaginário (contando $s = 0$ e multiplicidades)?",
                                        "How many roots lie on the imaginary axis (counting $s = 0$ and multiplicities)?"),
                                   {lang: f"${counts.jw}$" for lang in ctx.languages}, values))
    if ctx.asked("lhp"):
        ms = []
        if counts.jw:
            ms.append(mistake("mistake:axis-as-lhp", str(counts.lhp + counts.jw),
                              "As raízes sobre o eixo imaginário não estão no semiplano esquerdo aberto.",
                              "The roots on the imaginary axis are not in the open left half plane.", ctx))
        spec = {"type": "integer", "expected": str(counts.lhp), "mistakes": ms}
        questions.append(_question(ctx, "lhp", spec,
                                   text(ctx, "Quantas raízes têm parte real negativa (semiplano esquerdo)?",
                                        "How many roots have a negative real part (left half plane)?"),
                                   {lang: f"${counts.lhp}$" for lang in ctx.languages}, values))
    if ctx.asked("verdict"):
        v = counts.verdict
        ms = []
        if v == "marginal" and has2:
            ms.append(mistake("mistake:zero-row-stable", "stable",
                              "A linha de zeros indica raízes sobre o eixo imaginário (polinômio auxiliar): o sistema é marginalmente estável, não estável.",
                              "The row of zeros means roots on the imaginary axis (auxiliary polynomial): the system is marginally stable, not stable.", ctx))
        if v == "unstable" and all_pos:
            ms.append(mistake("mistake:positive-coefficients", "stable",
                              "Coeficientes todos positivos não bastam: há trocas de sinal na primeira coluna (raízes no semiplano direito).",
                              "All coefficients positive is not enough: the first column changes sign (roots in the right half plane).", ctx))
        if v == "unstable" and counts.rhp == 0 and counts.jw:
            ms.append(mistake("mistake:repeated-axis-roots", "marginal",
                              "Há raízes repetidas sobre o eixo imaginário: a resposta cresce (t·sen ωt), o sistema é instável.",
                              "There are repeated roots on the imaginary axis: the response grows (t·sin ωt), the system is unstable.", ctx))
        if v == "unstable" and counts.rhp > 0 and counts.jw and counts.jw_simple:
            ms.append(mistake("mistake:rhp-ignored", "marginal",
                              "Além das raízes sobre o eixo, há raízes no semiplano direito (trocas de sinal na primeira coluna): instável.",
                              "Besides the roots on the axis there are roots in the right half plane (sign changes in the first column): unstable.", ctx))
        spec = {"type": "choice", "expected": v, "options": _options(ctx, _VERDICT_OPTIONS), "mistakes": ms}
        pt_w, en_w = _VERDICT_WORDS[v]
        questions.append(_question(ctx, "verdict", spec,
                                   text(ctx, "O sistema é estável, marginalmente estável ou instável?",
                                        "Is the system stable, marginally stable or unstable?"),
                                   text(ctx, pt_w.capitalize() + ".", en_w.capitalize() + "."), values))
    if ctx.asked("special_case"):
        ms = []
        if case == "II":
            ms.append(mistake("mistake:zero-row-as-epsilon", "I",
                              "Toda a linha é nula (mesmo uma linha de um só elemento): é o caso especial II, resolvido com o polinômio auxiliar, não com ε.",
                              "The whole row is zero (even a one-element row): that is special case II, handled with the auxiliary polynomial, not with ε.", ctx))
        if case == "I":
            ms.append(mistake("mistake:zero-element-as-zero-row", "II",
                              "Só o primeiro elemento da linha é nulo, não a linha inteira: é o caso especial I (troque-o por ε).",
                              "Only the first element of the row is zero, not the whole row: that is special case I (replace it by ε).", ctx))
        spec = {"type": "choice", "expected": case, "options": _options(ctx, _CASE_OPTIONS), "mistakes": ms}
        sol = {"none": ("Nenhum: a tabela é regular.", "None: the table is regular."),
               "I": ("Caso especial I: um zero na primeira coluna, trocado por $\\varepsilon$.",
                     "Special case I: a zero in the first column, replaced by $\\varepsilon$."),
               "II": ("Caso especial II: uma linha de zeros, trocada pela derivada do polinômio auxiliar.",
                      "Special case II: a row of zeros, replaced by the derivative of the auxiliary polynomial.")}[case]
        questions.append(_question(ctx, "special_case", spec,
                                   text(ctx, "Qual caso especial ocorre na tabela de Routh: nenhum, I (zero na primeira coluna) ou II (linha de zeros)?",
                                        "Which special case occurs in the Routh table: none, I (a zero in the first column) or II (a row of zeros)?"),
                                   text(ctx, *sol), values))
    tables = ()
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
                wrong = [list(row) for row in expected[:i]] + [["epsilon"], [fmt(tab.rows[i - 1].entries[1])]]
                ms.append(mistake("mistake:zero-row-as-epsilon", wrong,
                                  "A linha s^1 é inteira nula (caso especial II): use a derivada do polinômio auxiliar da linha acima, não ε.",
                                  "Row s^1 is entirely zero (special case II): use the derivative of the auxiliary polynomial of the row above, not ε.", ctx))
                spec["names"] = ["epsilon"]
                break
        if ms:
            spec["mistakes"] = ms
        how_pt = ("uma linha por potência de $s$, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha; "
                  "escreva $\\varepsilon$ como eps e, para uma linha de zeros, a linha que a substitui")
        how_en = ("one row per power of $s$, highest first, rows separated by semicolons or line breaks; "
                  "write $\\varepsilon$ as eps and, for a row of zeros, the row that replaces it")
        if compare == "signs":
            how_pt += "; basta a primeira coluna"
            how_en += "; the first column is enough"
        questions.append(_question(ctx, "table", spec,
                                   text(ctx, f"Complete a tabela de Routh ({how_pt}).", f"Complete the Routh table ({how_en})."),
                                   {lang: _table_solution(tab, lang) for lang in ctx.languages}, values))
        tables = (blank_table(ctx, tab),)

    steps = _numeric_steps(ctx, poly, tab, counts, case)
    rts = _roots_float(poly)
    figures = (_pz_figure(ctx, "roots", rts, [],
                          text(ctx, f"Raízes de ${latex_poly(poly)}$ no plano $s$: {counts.rhp} no semiplano direito, "
                                    f"{counts.jw} sobre o eixo imaginário, {counts.lhp} no semiplano esquerdo.",
                               f"Roots of ${latex_poly(poly)}$ in the $s$-plane: {counts.rhp} in the right half plane, "
                               f"{counts.jw} on the imaginary axis, {counts.lhp} in the left half plane.")),)
    last = steps[-1]
    steps[-1] = Step(title=last.title, body=last.body, table=last.table, figure="roots")
    statement = ctx.render(ctx.exercise.statement, **values)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=statement, questions=in_bank_order(ctx, questions), steps=tuple(steps), figures=figures,
        tables=tables, checks=tuple(checks),
    )


def roots_pt(n: int) -> str:
    return f"{n} raiz" if n == 1 else f"{n} raízes"


def roots_en(n: int) -> str:
    return f"{n} root" if n == 1 else f"{n} roots"


def _sign_word(sg: int) -> str:
    return "+" if sg > 0 else "-"


def _numeric_steps(ctx, poly, tab, counts, case) -> list:
    steps = []
    P = Poly(poly, S)
    coeffs = P.all_coeffs()
    eq = latex_poly(poly)
    if tab.origin_multiplicity:
        k = tab.origin_multiplicity
        body_pt = f"$${eq} = 0$$ O termo independente é nulo: $s = 0$ é raiz de multiplicidade {k}; a tabela é montada para $p(s)/s^{{{k}}} = {latex_poly(tab.reduced.as_expr())}$."
        body_en = f"$${eq} = 0$$ The constant term is zero: $s = 0$ is a root of multiplicity {k}; the table is built for $p(s)/s^{{{k}}} = {latex_poly(tab.reduced.as_expr())}$."
    elif all(c > 0 for c in coeffs) and len(coeffs) == P.degree() + 1:
        body_pt = f"$${eq} = 0$$ Todos os coeficientes são positivos (condição necessária); a tabela de Routh decide."
        body_en = f"$${eq} = 0$$ Every coefficient is positive (the necessary condition); the Routh table decides."
    else:
        body_pt = f"$${eq} = 0$$ Há coeficiente nulo ou negativo: a condição necessária falha, o sistema não é estável; a tabela diz onde estão as raízes."
        body_en = f"$${eq} = 0$$ A coefficient is zero or negative: the necessary condition fails, the system is not stable; the table tells where the roots are."
    steps.append(Step(title=text(ctx, "Polinômio característico", "Characteristic polynomial"), body=text(ctx, body_pt, body_en)))
    notes_pt, notes_en = [], []
    for c in tab.special_cases:
        if isinstance(c, CaseI):
            notes_pt.append(f"Na linha $s^{{{c.power}}}$ o primeiro elemento é zero (o resto não): caso especial I, troca-se o zero por $\\varepsilon > 0$ pequeno e os sinais são os limites $\\varepsilon \\to 0^+$.")
            notes_en.append(f"In row $s^{{{c.power}}}$ the first element is zero (the rest is not): special case I, the zero becomes a small $\\varepsilon > 0$ and the signs are the limits $\\varepsilon \\to 0^+$.")
        elif isinstance(c, CaseII):
            a, d = latex_poly(c.aux), latex_poly(c.derivative)
            roots = ""
            if c.roots:
                roots = ",\\ ".join(root_latex(r) for r, m in c.roots for _ in range(m))
            lim_pt = " (no limite $\\varepsilon \\to 0$)" if c.in_limit else ""
            lim_en = " (in the limit $\\varepsilon \\to 0$)" if c.in_limit else ""
            notes_pt.append(f"A linha $s^{{{c.power}}}$ é toda nula{lim_pt}: caso especial II. O polinômio auxiliar da linha de cima é "
                            f"$A(s) = {a}$; os coeficientes de sua derivada, $A'(s) = {d}$, substituem a linha de zeros. "
                            f"As raízes de $A(s)$ são raízes do polinômio, simétricas em relação à origem: ${roots}$.")
            notes_en.append(f"Row $s^{{{c.power}}}$ is entirely zero{lim_en}: special case II. The auxiliary polynomial of the row above is "
                            f"$A(s) = {a}$; the coefficients of its derivative, $A'(s) = {d}$, replace the row of zeros. "
                            f"The roots of $A(s)$ are roots of the polynomial, symmetric about the origin: ${roots}$.")
    body_pt = " ".join(notes_pt) if notes_pt else "Tabela regular: nenhum caso especial."
    body_en = " ".join(notes_en) if notes_en else "A regular table: no special case."
    steps.append(Step(title=text(ctx, "Tabela de Routh", "Routh table"), body=text(ctx, body_pt, body_en),
                      table=table_view(ctx, tab)))
    signs = " ".join(_sign_word(x) for x in tab.signs)
    first = ",\\ ".join(latex(e) for e in tab.first_column)
    lim = " ($\\varepsilon \\to 0^+$)" if tab.has_epsilon else ""
    steps.append(Step(
        title=text(ctx, "Primeira coluna", "First column"),
        body=text(ctx, f"Primeira coluna: ${first}$; sinais{lim}: {signs}. "
                       f"Número de trocas de sinal: {tab.sign_changes} = número de raízes no semiplano direito.",
                  f"First column: ${first}$; signs{lim}: {signs}. "
                  f"Number of sign changes: {tab.sign_changes} = number of roots in the right half plane.")))
    pt_w, en_w = _VERDICT_WORDS[counts.verdict]
    if counts.verdict == "stable":
        why_pt, why_en = "todas as raízes no semiplano esquerdo aberto", "every root in the open left half plane"
    elif counts.verdict == "marginal":
        why_pt = "raízes simples sobre o eixo imaginário e nenhuma no semiplano direito"
        why_en = "simple roots on the imaginary axis and none in the right half plane"
    elif counts.rhp:
        why_pt, why_en = "há raízes no semiplano direito", "there are roots in the right half plane"
    else:
        why_pt, why_en = "há raízes repetidas sobre o eixo imaginário", "there are repeated roots on the imaginary axis"
    steps.append(Step(
        title=text(ctx, "Conclusão", "Conclusion"),
        body=text(ctx, f"{roots_pt(counts.rhp)} no semiplano direito, {roots_pt(counts.jw)} sobre o eixo imaginário e "
                       f"{roots_pt(counts.lhp)} no semiplano esquerdo: o sistema é **{pt_w}** ({why_pt}).",
                  f"{roots_en(counts.rhp)} in the right half plane, {roots_en(counts.jw)} on the imaginary axis and "
                  f"{roots_en(counts.lhp)} in the left half plane: the system is **{en_w}** ({why_en}).")))
    return steps
