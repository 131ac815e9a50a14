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
K_D > 0). The closed loop must be stable (always checked).

Every variant is checked with python-control (``exgen.oracle``): closed-loop poles and zero,
zeta and wn read off the poles, T at a test point, and the step-response specs by simulation.

This module also holds the small helpers the kinds ``actions`` and ``disturbance`` share
(texts per language, mistakes without duplicates, numeric checks, figures).
"""

from __future__ import annotations

import cmath
import functools
import math
from typing import TYPE_CHECKING, Any, Callable

import sympy
from sympy import I, Rational, Symbol, exp, log, oo, pi, sqrt

from exgen.engine import design
from exgen.model.errors import UserError
from exgen.kinds import OracleDisagreement, Reject
from exgen.model.variant import Figure, OracleCheck, Question, Step, Variant

if TYPE_CHECKING:
    from collections import OrderedDict

S = Symbol("s")
ZETA = Symbol("zeta")
WN = Symbol("omega_n")
KP_S = Symbol("K_P")
KD_S = Symbol("K_D")

# =============================================================================================
# Shared helpers (used by the kinds pd, actions and disturbance)
# =============================================================================================


class Kit:
    """Texts restricted to the languages of the bank, and answer-spec builders."""

    def __init__(self, languages):
        self.langs = tuple(languages)

    def t(self, pt: str, en: str) -> dict:
        return {lang: (pt if lang == "pt" else en) for lang in self.langs}

    def same_text(self, text: str) -> dict:
        return {lang: text for lang in self.langs}

    def mistake(self, value_text, mid: str, score: float, pt: str, en: str) -> dict:
        return {"expected": value_text, "note": f"mistake:{mid}", "score": float(score),
                "feedback": self.t(pt, en)}


def fmt(value) -> str:
    """An exact value in the grader's syntax (grader.text)."""
    return _fmt(sympy.sympify(value))


@functools.lru_cache(maxsize=4096)
def _fmt(value) -> str:
    from grader.text import format_value

    return format_value(value)


def tex(value) -> str:
    """LaTeX with j for the imaginary unit (the course's habit)."""
    return _tex(sympy.sympify(value))


@functools.lru_cache(maxsize=4096)
def _tex(value) -> str:
    # SymPy orders the factors alphabetically (omega_n zeta); the course writes zeta omega_n
    return sympy.latex(value, imaginary_unit="j").replace("\\omega_{n} \\zeta", "\\zeta \\omega_{n}")


def _coeff_tex(c, k: int) -> str:
    """LaTeX of the coefficient c of s^k, sign excluded (c > 0 or symbolic)."""
    if k == 0:
        return tex(c)
    if c == 1:
        return ""
    text = tex(c)
    if isinstance(c, sympy.Add):
        return f"\\left({text}\\right)"
    return text + " "


def poly_tex(p, var=S) -> str:
    """A polynomial in s as written in the notes: highest power first, coefficients in front
    (3/2 s + 1, not 3s/2 + 1)."""
    p = p if isinstance(p, sympy.Poly) else sympy.Poly(p, var)
    parts = []
    for (k,), c in p.terms():
        c = sympy.sympify(c)
        neg = c.could_extract_minus_sign()
        body = _coeff_tex(-c if neg else c, k)
        power = "" if k == 0 else (var.name if k == 1 else f"{var.name}^{{{k}}}")
        term = body + power
        if not parts:
            parts.append(("-" if neg else "") + term)
        else:
            parts.append((" - " if neg else " + ") + term)
    return "".join(parts) or "0"


@functools.lru_cache(maxsize=2048)
def display(tf):
    """``tf.display()`` (both polynomials factored), memoized: a build shows the same transfer
    functions in several questions, steps and languages, and factoring is its costliest part."""
    return tf.display()


def tf_tex(expr, var=S) -> str:
    """A rational function of s written as the bank wrote it (numerator over denominator, each
    a polynomial with coefficients in front); falls back to SymPy's LaTeX."""
    expr = sympy.sympify(expr)
    num, den = sympy.fraction(expr)
    try:
        if den == 1:
            return poly_tex(num, var)
        return f"\\frac{{{poly_tex(num, var)}}}{{{poly_tex(den, var)}}}"
    except (sympy.PolynomialError, sympy.GeneratorsNeeded):
        return tex(expr)


def dec(value, lang: str, digits: int = 4) -> str:
    """A decimal approximation for LaTeX math: 0{,}5912 in Portuguese, 0.5912 in English."""
    x = cnum(value)
    if abs(x.imag) > 1e-12 * max(1.0, abs(x)):
        re_, im_ = x.real, x.imag
        sign = "-" if im_ < 0 else "+"
        text = f"{_g(re_, digits)} {sign} {_g(abs(im_), digits)}j"
    else:
        text = _g(x.real, digits)
    return text.replace(".", "{,}") if lang == "pt" else text


def _g(x: float, digits: int) -> str:
    if x == 0:
        return "0"
    text = f"{x:.{digits}g}"
    if "e" in text:
        mant, ex = text.split("e")
        return f"{mant} \\cdot 10^{{{int(ex)}}}"
    return text


def approx_tex(value, lang: str) -> str:
    """`exact` or `exact \\approx decimal` when the value is not rational."""
    return _approx_tex(sympy.sympify(value), lang)


@functools.lru_cache(maxsize=4096)
def _approx_tex(v, lang: str) -> str:
    if v.is_Rational or v.free_symbols or v in (oo, -oo):
        return tex(v)
    return f"{tex(v)} \\approx {dec(v, lang)}"


_FUNCS = {sympy.exp: cmath.exp, sympy.log: cmath.log, sympy.sin: cmath.sin, sympy.cos: cmath.cos,
          sympy.tan: cmath.tan, sympy.atan: cmath.atan}


def fnum(e, env: dict | None = None) -> complex:
    """Complex float value of an exact SymPy expression (symbols from `env`): a tree walk, much
    faster than evalf; for comparisons and figures only, never for a key."""
    if e.is_Rational:
        return complex(int(e.p) / int(e.q))
    if e.is_Symbol:
        return complex(env[e])
    if e.is_Add:
        return sum((fnum(a, env) for a in e.args), 0j)
    if e.is_Mul:
        out = 1 + 0j
        for a in e.args:
            out *= fnum(a, env)
        return out
    if e.is_Pow:
        base, ex = e.args
        zb = fnum(base, env)
        if ex.is_Integer:
            return zb ** int(ex)
        if ex is sympy.S.Half:
            return cmath.sqrt(zb)
        return cmath.exp(fnum(ex, env) * cmath.log(zb))
    if e is sympy.S.Pi:
        return complex(math.pi)
    if e is sympy.S.ImaginaryUnit:
        return 1j
    if e is sympy.S.Exp1:
        return complex(math.e)
    f = _FUNCS.get(e.func)
    if f is not None and len(e.args) == 1:
        return complex(f(fnum(e.args[0], env)))
    sub = e.xreplace({k: sympy.Float(v.real) + sympy.I * sympy.Float(v.imag)
                      for k, v in env.items()}) if env else e
    return complex(sympy.N(sub, 20))


def cnum(value, env: dict | None = None) -> complex:
    """A finite exact number as a complex float (ValueError for infinities / undefined)."""
    v = sympy.sympify(value)
    if v.has(sympy.zoo, sympy.nan, oo, -oo):
        raise ValueError("not finite")
    try:
        z = fnum(v, env)
    except (ZeroDivisionError, OverflowError, ValueError):
        raise ValueError("not finite") from None
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        raise ValueError("not finite")
    return z


def close(a: complex, b: complex, rtol: float, atol: float = 1e-12) -> bool:
    return abs(a - b) <= atol + rtol * max(abs(a), abs(b))


def _bad(value) -> bool:
    try:
        v = sympy.sympify(value)
    except (sympy.SympifyError, TypeError):
        return True
    if isinstance(v, dict):
        return False
    return bool(v.has(sympy.zoo, sympy.nan))


def same_number(rtol: float, atol: float = 1e-9) -> Callable:
    """Two exact numbers a grader with this tolerance could confuse (3x the tolerance)."""

    def same(a, b) -> bool:
        a, b = sympy.sympify(a), sympy.sympify(b)
        if a in (oo, -oo) or b in (oo, -oo):
            return a == b
        try:
            return close(cnum(a), cnum(b), 3 * rtol, 3 * atol)
        except ValueError:
            return True  # undefined: drop it

    return same


_PROBE = (Rational(37, 100) + Rational(11, 10) * I, Rational(-13, 10) + Rational(7, 10) * I,
          Rational(21, 10) - Rational(3, 5) * I)
_PROBE_REAL = (Rational(7, 10), Rational(13, 10), Rational(23, 10), Rational(17, 20))


def same_expr(rtol: float = 1e-3) -> Callable:
    """Two expressions a grader could confuse: close at a few probe points (then, for rational
    functions, equal exactly; other expressions count as the same when close everywhere)."""

    def same(a, b) -> bool:
        a, b = sympy.sympify(a), sympy.sympify(b)
        syms = sorted(a.free_symbols | b.free_symbols, key=lambda x: x.name)
        for k in range(3):
            env = {}
            for i, x in enumerate(syms):
                env[x] = complex(fnum(_PROBE[(k + i) % 3])) if x == S else \
                    float(_PROBE_REAL[(k + i) % 4]) + i / 7
            try:
                za, zb = cnum(a, env), cnum(b, env)
            except ValueError:
                continue
            if not close(za, zb, 3 * rtol):
                return False
        return True

    return same


def same_assign(rtol: float) -> Callable:
    num, ex = same_number(rtol), same_expr(rtol)

    def same(a: dict, b: dict) -> bool:
        if set(a) != set(b):
            return False
        for k in a:
            va, vb = sympy.sympify(a[k]), sympy.sympify(b[k])
            f = ex if (va.free_symbols or vb.free_symbols) else num
            if not f(va, vb):
                return False
        return True

    return same


def same_list(rtol: float) -> Callable:
    def same(a, b) -> bool:
        if len(a) != len(b):
            return False
        rest = [cnum(x) for x in b]
        for x in a:
            zx = cnum(x)
            for i, y in enumerate(rest):
                if close(zx, y, 3 * rtol, 1e-9):
                    del rest[i]
                    break
            else:
                return False
        return True

    return same


def same_plain(a, b) -> bool:
    return a == b


def distinct_mistakes(expected, candidates, same: Callable) -> list:
    """Keep the candidate mistakes (dicts with 'value') that differ from the expected value and
    from every mistake kept before them (a grader could not tell them apart otherwise)."""
    kept = []
    for c in candidates:
        v = c["value"]
        if v is None:
            continue
        if not isinstance(v, (dict, list, tuple, bool, str)) and _bad(v):
            continue
        try:
            if same(v, expected) or any(same(v, k["value"]) for k in kept):
                continue
        except (ValueError, TypeError, ZeroDivisionError):
            continue
        kept.append(c)
    return kept


def cand(mid: str, value, pt: str, en: str, score: float = 0.0) -> dict:
    return {"id": mid, "value": value, "pt": pt, "en": en, "score": score}


def mistakes_spec(kit: Kit, kept: list, to_text: Callable) -> list:
    return [kit.mistake(to_text(c["value"]), c["id"], c["score"], c["pt"], c["en"]) for c in kept]


def assign_text(values: dict, names: tuple) -> dict:
    return {n: fmt(values[n]) for n in names}


def gain_aliases(*names: str) -> dict:
    """Aliases students write for K_P, K_I, K_D (never case-folded by the grader itself)."""
    out = {}
    for n in names:
        letter = n[-1]
        for alias in (f"K{letter}", f"K{letter.lower()}", f"K_{letter.lower()}", f"k{letter.lower()}",
                      f"k_{letter.lower()}", f"k{letter}", f"k_{letter}"):
            if alias != n:
                out[alias] = n
    return out


def float_coeffs(poly_expr, var=S) -> list[float]:
    p = poly_expr if isinstance(poly_expr, sympy.Poly) else sympy.Poly(poly_expr, var)
    return [cnum(c).real for c in p.all_coeffs()]


def ffloat(value) -> float:
    return cnum(value).real


def tf_value(expr, point: complex, var=S) -> complex:
    """Value of a numeric rational function at a complex point, with floats (numpy polyval)."""
    import numpy as np

    num, den = tf_pair(expr, var)
    return complex(np.polyval(float_coeffs(num, var), point) / np.polyval(float_coeffs(den, var), point))


def match_roots(exact, numeric, tol: float = 1e-6) -> bool:
    """Multisets of roots equal within a relative tolerance."""
    rest = [complex(z) for z in numeric]
    ex = [cnum(z) for z in exact]
    if len(rest) != len(ex):
        return False
    for z in ex:
        best = min(range(len(rest)), key=lambda i: abs(rest[i] - z), default=None)
        if best is None or abs(rest[best] - z) > tol * max(1.0, abs(z)):
            return False
        del rest[best]
    return True


def _expm(M):
    """Matrix exponential of a small matrix: scaling and squaring with a Taylor series (numpy;
    scipy's expm costs milliseconds of overhead on 3x3 matrices)."""
    import numpy as np

    norm = float(np.abs(M).sum(axis=1).max()) if M.size else 0.0
    k = max(0, int(math.ceil(math.log2(norm / 0.25)))) if norm > 0.25 else 0
    A = M / (2.0 ** k)
    term = np.eye(len(M))
    out = term.copy()
    for i in range(1, 14):
        term = term @ A / i
        out = out + term
    for _ in range(k):
        out = out @ out
    return out


def rational(num, den, var=S):
    """num/den (polynomials in `var`) in lowest terms, as an exgen.engine.lti.TF (cheaper than cancel)."""
    from exgen.engine.lti import TF

    return TF.reduce(sympy.Poly(num, var), sympy.Poly(den, var))


def tf_pair(expr, var=S):
    """(num, den) Polys of a rational function in lowest terms (exgen.engine.lti.TF), cheaply."""
    from exgen.engine.lti import TF, as_tf

    tf = expr if isinstance(expr, TF) else as_tf(expr, "T", proper=False)
    return tf.num, tf.den


def simulate(num: list, den: list, t, kind_input: str = "step"):
    """Response of the proper system num/den (float coefficients, highest power first) to a
    unit step or ramp on the uniform grid t (numpy): controllable canonical form, exact
    zero-order-hold discretization (scipy expm; exact for a step), one matrix product a step.
    For figures only."""
    import numpy as np

    num = list(num)
    den = list(den)
    if kind_input == "ramp":
        den = den + [0.0]  # the ramp response is the step response of num/(s den)
    lead = den[0]
    den = [c / lead for c in den]
    num = [c / lead for c in num]
    n = len(den) - 1
    num = [0.0] * (n + 1 - len(num)) + num
    d_ff = num[0]
    c = [num[n - i] - d_ff * den[n - i] for i in range(n)]  # coefficients of s^0 .. s^(n-1)
    if n == 0:
        return np.full(len(t), d_ff)
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1, :] = [-den[n - i] for i in range(n)]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A
    M[n - 1, n] = 1.0
    dt = float(t[1] - t[0])
    E = _expm(M * dt)
    Phi, Gam = E[:n, :n], E[:n, n]
    C = np.array(c)
    x = np.zeros(n)
    y = np.empty(len(t))
    for k in range(len(t)):
        y[k] = C @ x + d_ff
        x = Phi @ x + Gam
    return y


_NICE_HORIZONS = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)


def nice_horizon(t: float) -> float:
    """t rounded up to 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10^k: the end of a figure's time
    axis (few distinct horizons: the pictures of a class share their backgrounds)."""
    if not (t > 0 and math.isfinite(t)):
        return t
    e = math.floor(math.log10(t))
    while True:
        for m in _NICE_HORIZONS:
            nice = m * 10.0**e if e >= 0 else m / 10.0 ** (-e)
            if nice >= t * (1 - 1e-9):
                return nice
        e += 1


def step_figure(name: str, systems: list, caption: dict, horizon: float | None = None,
                points: int = 241, mark: dict | None = None, kind_input: str = "step",
                extra: list | None = None) -> Figure:
    """A response figure from numeric rational functions [(expr, label Text, style)] (floats
    only here). `extra`: series given directly as (function of t, label, style)."""
    import numpy as np

    polys = []
    slow = None
    for expr, _label, _style in systems:
        num, den = tf_pair(expr)
        n, d = float_coeffs(num), float_coeffs(den)
        polys.append((n, d))
        roots = np.roots(d) if len(d) > 1 else []
        for r in roots:
            if r.real < -1e-9:
                slow = -r.real if slow is None else min(slow, -r.real)
    t_end = nice_horizon(horizon or (6.0 / slow if slow else 10.0))
    t = np.linspace(0.0, t_end, points)
    series = []
    for fn, label, style in extra or ():
        entry = {"label": label, "y": [round(float(fn(v)), 6) for v in t]}
        if style:
            entry["style"] = style
        series.append(entry)
    for (n, d), (_expr, label, style) in zip(polys, systems):
        y = simulate(n, d, t, kind_input)
        entry = {"label": label, "y": [round(float(v), 6) for v in y]}
        if style:
            entry["style"] = style
        series.append(entry)
    data = {"t": [round(float(v), 6) for v in t], "series": series}
    if mark:
        data["mark"] = mark
    return Figure(name=name, kind="response", data=data, caption=caption)


def pz_figure(name: str, poles, zeros, caption: dict) -> Figure:
    def pts(values):
        out = []
        for v in values:
            z = complex(v) if isinstance(v, (complex, float, int)) else cnum(v)
            out.append([round(z.real, 6), round(z.imag, 6)])
        return sorted(out)

    return Figure(name=name, kind="pole-zero", data={"poles": pts(poles), "zeros": pts(zeros)},
                  caption=caption)


def setup_number(ctx, key: str, variables=()) -> sympy.Expr | None:
    """ctx.expr(key) when the setup has the key, else None."""
    if key not in ctx.exercise.setup:
        return None
    return sympy.sympify(ctx.expr(key, variables=tuple(variables) or ("s",)))


def where(ctx, key: str) -> str | None:
    return ctx.exercise.locations.get(key) or ctx.exercise.locations.get("") or None


def bank_error(ctx, key: str, message: str) -> UserError:
    return UserError(f"exercise '{ctx.exercise.id}' {key}: {message}", where(ctx, key))


def exact_filter_value(raw) -> sympy.Expr:
    if isinstance(raw, bool):
        raise TypeError("boolean")
    if isinstance(raw, (int, float)):
        from exgen.model.exact import exact_number

        return exact_number(raw)
    from grader import parse

    return parse.parse_expr(str(raw), names=(), imaginary=False)


def readable(answer: dict) -> dict:
    """The answer spec as the grader reads it: every value must round-trip through
    grader.parse. A mistake the grader cannot read is dropped; an expected value it cannot
    read rejects the draw (filter ``key_unreadable``): a key nobody can grade is never shown."""
    import re

    from grader.answers import prepare
    from grader.compare import SpecError

    answer = dict(answer)
    for _ in range(len(answer.get("mistakes", [])) + 1):
        try:
            prepare(answer)
            return answer
        except SpecError as exc:
            m = re.search(r"mistakes\[(\d+)\]", str(exc))
            if m is None:
                raise Reject("key_unreadable", f"{answer.get('id', '')}: {exc}") from None
            mistakes = list(answer["mistakes"])
            del mistakes[int(m.group(1))]
            answer["mistakes"] = mistakes
    raise Reject("key_unreadable", str(answer.get("id", "")))  # pragma: no cover


CONTROLLER_TEX = {
    "P": "K_P",
    "PI": "K_P + \\frac{K_I}{s}",
    "PD": "K_P + K_D s",
    "PID": "K_P + \\frac{K_I}{s} + K_D s",
}


def make_question(ctx, kit: Kit, qid: str, default_prompt: dict, answer: dict, solution: dict,
                  values: dict) -> Question:
    prompt = ctx.render(ctx.prompt(qid, default_prompt), **values)
    answer = dict(answer)
    answer.setdefault("id", qid)
    answer = readable(answer)
    return Question(id=qid, prompt=prompt, answer=answer, points=ctx.points(qid), solution=solution)


_BUILD_CACHE: "OrderedDict[str, Any] | None" = None
_BUILD_CACHE_SIZE = 512


def memoized(build_fn):
    """Memoize a kind's build on (module, exercise, drawn parameters): build is a pure function
    of them, so a repeated draw (rejection sampling, an exercise with few variants, 300
    students) returns the Variant — or the Reject — computed and verified the first time.
    OracleDisagreement and other errors are never cached."""
    import json
    from collections import OrderedDict

    global _BUILD_CACHE
    if _BUILD_CACHE is None:
        _BUILD_CACHE = OrderedDict()

    @functools.wraps(build_fn)
    def build(ctx):
        ex = ctx.exercise
        try:
            # control_oracles too: a variant built without the python-control checks (a
            # notebook kernel) must never be handed to a caller that wants them
            key = json.dumps([build_fn.__module__, ex.bank, ex.source, ex.id, ex.kind, ex.setup, ex.filters,
                              ex.questions, ex.statement, ex.title, list(ctx.languages),
                              sorted((k, sympy.srepr(v)) for k, v in ctx.params.items()),
                              bool(getattr(ctx, "control_oracles", True))],
                             sort_keys=True, ensure_ascii=False)
        except (TypeError, ValueError):
            return build_fn(ctx)
        hit = _BUILD_CACHE.get(key)
        if hit is not None:
            _BUILD_CACHE.move_to_end(key)
            if isinstance(hit, Reject):
                raise Reject(hit.filter_name, hit.detail)
            return hit
        try:
            result = build_fn(ctx)
        except Reject as r:
            result = r
        _BUILD_CACHE[key] = result
        while len(_BUILD_CACHE) > _BUILD_CACHE_SIZE:
            _BUILD_CACHE.popitem(last=False)
        if isinstance(result, Reject):
            raise Reject(result.filter_name, result.detail)
        return result

    return build


def check_asked(ctx, available: dict, mode_label: str) -> None:
    """A question the kind cannot ask in this setup is the bank's error (one line)."""
    for qid in ctx.exercise.questions:
        if qid not in available:
            raise UserError(
                f"exercise '{ctx.exercise.id}': question '{qid}' cannot be asked when {mode_label} "
                f"(available: {', '.join(sorted(available))})",
                ctx.exercise.locations.get(f"questions.{qid}"),
            )


# =============================================================================================
# The kind
# =============================================================================================

NAME = "pd"
DESCRIPTION = {
    "pt": "Projeto de controlador PD para planta de 2ª ordem b/(s² + a₁s + a₀): ganhos a partir de "
          "ζ e ωn ou das especificações, ζ e ωn a partir dos ganhos, zero de malha fechada, α",
    "en": "PD design for a second-order plant b/(s² + a₁s + a₀): gains from ζ and ωn or from the "
          "specs, ζ and ωn from the gains, closed-loop zero, α",
}

MODES = ("zeta_wn", "gains", "overshoot_peak_time", "overshoot_settling_time", "symbolic")

_EXPR = {"type": ["string", "number"], "x-expected": "a number or an expression in the parameters"}

SETUP_SCHEMA = {
    "type": "object",
    "required": ["plant", "given"],
    "properties": {
        "plant": {"type": "string", "x-expected": "the plant b/(s^2 + a1 s + a0) as text"},
        "given": {"enum": list(MODES)},
        "zeta": dict(_EXPR),
        "wn": dict(_EXPR),
        "KP": dict(_EXPR),
        "KD": dict(_EXPR),
        "overshoot": dict(_EXPR, **{"x-expected": "the maximum overshoot in percent"}),
        "peak_time": dict(_EXPR),
        "settling_time": dict(_EXPR),
        "rtol": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.2},
    },
    "additionalProperties": False,
    "allOf": [
        {"if": {"properties": {"given": {"const": "zeta_wn"}}}, "then": {"required": ["zeta", "wn"]}},
        {"if": {"properties": {"given": {"const": "gains"}}}, "then": {"required": ["KP", "KD"]}},
        {"if": {"properties": {"given": {"const": "overshoot_peak_time"}}},
         "then": {"required": ["overshoot", "peak_time"]}},
        {"if": {"properties": {"given": {"const": "overshoot_settling_time"}}},
         "then": {"required": ["overshoot", "settling_time"]}},
    ],
}

FILTERS_SCHEMA = {
    "type": "object",
    "properties": {
        "zeta_range": {"type": "array", "minItems": 2, "maxItems": 2,
                       "items": {"type": ["string", "number"]},
                       "x-expected": "[low, high], e.g. [\"0.3\", \"0.8\"]"},
        "positive_gains": {"type": "boolean"},
    },
    "additionalProperties": False,
}

QUESTIONS = {
    "gains": {"pt": "ganhos K_P e K_D (atribuições)", "en": "gains K_P and K_D (assignments)"},
    "zeta": {"pt": "coeficiente de amortecimento ζ de malha fechada", "en": "closed-loop damping ratio ζ"},
    "wn": {"pt": "frequência natural ωn de malha fechada", "en": "closed-loop natural frequency ωn"},
    "zero": {"pt": "zero de malha fechada −K_P/K_D", "en": "closed-loop zero −K_P/K_D"},
    "alpha": {"pt": "α em T = βTm + sαTm", "en": "α in T = βTm + sαTm"},
    "poles": {"pt": "polos de malha fechada (lista)", "en": "closed-loop poles (list)"},
    "characteristic": {"pt": "polinômio característico de malha fechada", "en": "closed-loop characteristic polynomial"},
    "closed_loop": {"pt": "função de transferência de malha fechada T(s)", "en": "closed-loop transfer function T(s)"},
    "overshoot": {"pt": "sobressinal máximo (%) de Tm", "en": "maximum overshoot (%) of Tm"},
    "peak_time": {"pt": "tempo de pico de Tm", "en": "peak time of Tm"},
    "settling_time": {"pt": "tempo de acomodação (2 %) de Tm", "en": "settling time (2 %) of Tm"},
}

CONTEXT = {
    "plant": {"pt": "LaTeX da planta P(s)", "en": "LaTeX of the plant P(s)"},
    "controller": {"pt": "LaTeX de K(s) = K_P + K_D s", "en": "LaTeX of K(s) = K_P + K_D s"},
    "zeta": {"pt": "LaTeX de ζ", "en": "LaTeX of ζ"},
    "wn": {"pt": "LaTeX de ωn", "en": "LaTeX of ωn"},
    "KP": {"pt": "LaTeX de K_P", "en": "LaTeX of K_P"},
    "KD": {"pt": "LaTeX de K_D", "en": "LaTeX of K_D"},
    "overshoot": {"pt": "LaTeX do sobressinal em %", "en": "LaTeX of the overshoot in %"},
    "peak_time": {"pt": "LaTeX do tempo de pico", "en": "LaTeX of the peak time"},
    "settling_time": {"pt": "LaTeX do tempo de acomodação", "en": "LaTeX of the settling time"},
    "b": {"pt": "ganho b da planta", "en": "plant gain b"},
    "a1": {"pt": "coeficiente a₁ da planta", "en": "plant coefficient a₁"},
    "a0": {"pt": "coeficiente a₀ da planta", "en": "plant coefficient a₀"},
}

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

_MODE_LABEL = {
    "zeta_wn": "given is zeta_wn",
    "gains": "given is gains",
    "overshoot_peak_time": "given is overshoot_peak_time",
    "overshoot_settling_time": "given is overshoot_settling_time",
    "symbolic": "given is symbolic",
}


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


def _rtol(ctx, mode: str) -> float:
    if "rtol" in ctx.exercise.setup:
        return float(ctx.exercise.setup["rtol"])
    return 1e-2 if mode.startswith("overshoot") else 1e-3


def _given(ctx, key: str) -> sympy.Expr:
    v = setup_number(ctx, key)
    if v is None:  # pragma: no cover - the schema requires it
        raise bank_error(ctx, f"setup.{key}", "missing")
    if v.free_symbols:
        raise bank_error(ctx, f"setup.{key}", f"expected a number once the parameters are drawn, got {v}")
    return v


@memoized
def build(ctx) -> Variant:
    kit = Kit(ctx.languages)
    setup = ctx.exercise.setup
    mode = setup["given"]
    check_asked(ctx, dict.fromkeys(_AVAILABLE[mode]), _MODE_LABEL[mode])
    filters = ctx.exercise.filters
    plant = sympy.sympify(ctx.expr("plant"))
    try:
        pc = design.plant_coefficients(plant)
    except UserError as exc:
        raise bank_error(ctx, "setup.plant", exc.message) from None
    b, a1, a0 = pc.b, pc.a1, pc.a0
    if any(x.free_symbols for x in (b, a1, a0)):
        raise bank_error(ctx, "setup.plant", "expected numbers once the parameters are drawn")
    rtol = _rtol(ctx, mode)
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
    for q in ("overshoot", "peak_time", "settling_time"):
        if ctx.asked(q) and not underdamped:
            raise Reject("underdamped", f"zeta = {zeta} >= 1: no {q}")

    # ---- exact values
    char = sympy.expand(S**2 + (a1 + b * kd) * S + (a0 + b * kp))
    T = rational(b * (kp + kd * S), char)
    Tm = rational(wn**2, S**2 + 2 * zeta * wn * S + wn**2)
    zero = d.zero
    alpha = d.alpha
    poles = list(d.poles)
    statement_text = " ".join(ctx.exercise.statement.values()) + " ".join(
        t for q in ctx.exercise.questions.values() for t in (q.get("prompt") or {}).values())
    wants = {q: underdamped and (ctx.asked(q) or bool(spec_given) or q in statement_text)
             for q in ("overshoot", "peak_time", "settling_time")}
    any_spec = any(wants.values())
    mp_frac = design.overshoot(zeta) if any_spec else None
    tp = design.peak_time(zeta, wn) if any_spec else None
    ts = design.settling_time(zeta, wn) if any_spec else None

    need_specs = underdamped and (bool(spec_given) or any(
        ctx.asked(q) for q in ("overshoot", "peak_time", "settling_time")))
    checks = [] if not ctx.control_oracles else _oracle(
        b, a1, a0, kp, kd, zeta, wn, poles, zero, T, symbolic, need_specs, mp_frac, tp, ts, spec_given)

    # ---- statement values
    K_tex = "K(s) = K_P + K_D s"
    values = {
        "plant": tf_tex(plant), "controller": K_tex,
        "zeta": tex(zeta), "wn": tex(wn), "KP": tex(kp), "KD": tex(kd),
        "overshoot": _tex_or_blank(spec_given.get("Mp", 100 * mp_frac if mp_frac is not None else None)),
        "peak_time": _tex_or_blank(spec_given.get("tp", tp)),
        "settling_time": _tex_or_blank(spec_given.get("ts", ts)),
        "b": tex(b), "a1": tex(a1), "a0": tex(a0),
    }

    qs = _questions(ctx, kit, mode, values, rtol, b, a1, a0, kp, kd, zeta, wn, zero, alpha, poles,
                    char, T, Tm, mp_frac, tp, ts, spec_given)
    steps, figures = _steps(ctx, kit, mode, b, a1, a0, kp, kd, zeta, wn, zero, alpha, d.beta,
                            char, T, Tm, poles, spec_given, underdamped)
    return Variant(
        exercise=ctx.exercise.id, kind=NAME, key="", title=dict(ctx.exercise.title), params={},
        statement=ctx.render(ctx.exercise.statement, **values), questions=tuple(qs),
        steps=tuple(steps), figures=tuple(figures), checks=tuple(checks),
    )


def _tex_or_blank(value) -> str:
    return "" if value is None else tex(value)


# ---------------------------------------------------------------------------------- oracle


def _oracle(b, a1, a0, kp, kd, zeta, wn, poles, zero, T, symbolic, need_specs, mp_frac, tp, ts,
            spec_given) -> list[OracleCheck]:
    from exgen import oracle

    checks = []
    if symbolic:
        samples = ((Rational(3, 5), Rational(5, 2)), (Rational(9, 10), Rational(4)))
    else:
        samples = ((None, None),)
    for zs, ws in samples:
        sub = {} if zs is None else {ZETA: zs, WN: ws}
        kpn, kdn = (sympy.sympify(x).xreplace(sub) for x in (kp, kd))
        z_n, w_n = sympy.sympify(zeta).xreplace(sub), sympy.sympify(wn).xreplace(sub)
        res = oracle.oracle_pd_loop(ffloat(b), ffloat(a1), ffloat(a0), ffloat(kpn), ffloat(kdn))
        exact_poles = [sympy.sympify(p).xreplace(sub) for p in poles]
        if not match_roots(exact_poles, res["poles"], 1e-6):
            raise OracleDisagreement(f"closed-loop poles: exact {exact_poles}, python-control {res['poles']}")
        if zero is not None:
            zn = sympy.sympify(zero).xreplace(sub)
            if sympy.sympify(kdn) != 0 and not match_roots([zn], res["zeros"], 1e-6):
                raise OracleDisagreement(f"closed-loop zero: exact {zn}, python-control {res['zeros']}")
        if "zeta" in res:
            if not close(cnum(z_n), complex(res["zeta"]), 1e-6) or not close(cnum(w_n), complex(res["wn"]), 1e-6):
                raise OracleDisagreement(f"zeta, wn: exact {z_n}, {w_n}; from the poles {res['zeta']}, {res['wn']}")
        Tn = T if not sub else T.expr.xreplace(sub)  # numeric: T itself, not its expression re-read
        if not close(tf_value(Tn, 0.3 + 0.7j), res["T(s0)"], 1e-8):
            raise OracleDisagreement(f"T(0.3+0.7j): exact {tf_value(Tn, 0.3 + 0.7j)}, python-control {res['T(s0)']}")
    checks.append(OracleCheck("closed-loop-poles",
                              "python-control feedback: poles, zero, zeta, wn and T(0.3+0.7j) agree"
                              + (" at two sample values of zeta, wn" if symbolic else "")))
    if need_specs:
        sim = _step_specs(ffloat(zeta), ffloat(wn))
        if not close(ffloat(mp_frac), float(sim["Mp"]), 1e-4, 1e-7):
            raise OracleDisagreement(f"overshoot: exact {mp_frac}, simulated {sim['Mp']}")
        if not close(ffloat(tp), float(sim["tp"]), 1e-3):
            raise OracleDisagreement(f"peak time: exact {tp}, simulated {sim['tp']}")
        if not close(ffloat(ts), 4.0 / float(sim["sigma"]), 1e-9):
            raise OracleDisagreement(f"settling time 4/(zeta wn): exact {ts}, from the poles {4.0 / sim['sigma']}")
        for key, value in spec_given.items():
            mine = {"Mp": 100 * mp_frac, "tp": tp, "ts": ts}[key]
            if not close(cnum(mine), cnum(value), 1e-9):
                raise OracleDisagreement(f"{key}: given {value}, from the designed zeta and wn {mine}")
        checks.append(OracleCheck("step-specs", "simulated step response of Tm: overshoot and peak time agree; ts = 4/sigma"))
    return checks


# ---------------------------------------------------------------------------------- questions


def _questions(ctx, kit, mode, values, rtol, b, a1, a0, kp, kd, zeta, wn, zero, alpha, poles,
               char, T, Tm, mp_frac, tp, ts, spec_given) -> list[Question]:
    symbolic = mode == "symbolic"
    qs = []
    t = kit.t
    L = kit.langs

    def solution(pt, en):
        return t(pt, en)

    if ctx.asked("gains"):
        exp_ = {"K_P": kp, "K_D": kd}
        c = []
        if a1 != 0:
            c.append(cand("kd-without-a1", {"K_P": kp, "K_D": 2 * zeta * wn / b},
                          "$K_P$ está certo, mas $K_D$ não: o coeficiente de $s$ em malha fechada é $a_1 + bK_D$; "
                          "o amortecimento próprio da planta ($a_1$) deve ser descontado: $K_D = (2\\zeta\\omega_n - a_1)/b$.",
                          "$K_P$ is right, $K_D$ is not: the coefficient of $s$ in closed loop is $a_1 + bK_D$; the "
                          "plant's own damping ($a_1$) must be subtracted: $K_D = (2\\zeta\\omega_n - a_1)/b$.", 0.5))
        c.append(cand("kp-not-squared", {"K_P": (wn - a0) / b, "K_D": kd},
                      "$K_D$ está certo, mas $K_P$ não: o termo independente é $\\omega_n^2$, não $\\omega_n$.",
                      "$K_D$ is right, $K_P$ is not: the constant term is $\\omega_n^2$, not $\\omega_n$.", 0.5))
        if a0 != 0:
            c.append(cand("kp-without-a0", {"K_P": wn**2 / b, "K_D": kd},
                          "$K_D$ está certo, mas $K_P$ não: o termo independente em malha fechada é $a_0 + bK_P$, "
                          "logo $K_P = (\\omega_n^2 - a_0)/b$.",
                          "$K_D$ is right, $K_P$ is not: the closed-loop constant term is $a_0 + bK_P$, so "
                          "$K_P = (\\omega_n^2 - a_0)/b$.", 0.5))
        c.append(cand("notes-formula", {"K_P": wn**2, "K_D": 2 * zeta * wn - 1},
                      "As fórmulas $K_P = \\omega_n^2$ e $K_D = 2\\zeta\\omega_n - 1$ valem só para a planta "
                      "$1/(s^2 + s)$ das notas; iguale os coeficientes para esta planta.",
                      "$K_P = \\omega_n^2$ and $K_D = 2\\zeta\\omega_n - 1$ hold only for the notes' plant "
                      "$1/(s^2 + s)$; match the coefficients for this plant."))
        if b != 1:
            c.append(cand("without-b", {"K_P": wn**2 - a0, "K_D": 2 * zeta * wn - a1},
                          "Faltou dividir pelo ganho $b$ da planta: em malha fechada aparecem $bK_P$ e $bK_D$.",
                          "You forgot to divide by the plant gain $b$: the closed loop has $bK_P$ and $bK_D$."))
        c.append(cand("swapped", {"K_P": kd, "K_D": kp},
                      "Os valores estão trocados: $K_P$ ajusta o termo independente ($\\omega_n^2$) e $K_D$ o "
                      "coeficiente de $s$ ($2\\zeta\\omega_n$).",
                      "The values are swapped: $K_P$ sets the constant term ($\\omega_n^2$) and $K_D$ the "
                      "coefficient of $s$ ($2\\zeta\\omega_n$)."))
        kept = distinct_mistakes(exp_, c, same_assign(rtol))
        names = ["K_P", "K_D"] + (["zeta", "omega_n"] if symbolic else [])
        answer = {"type": "assignments", "expected": assign_text(exp_, ("K_P", "K_D")),
                  "aliases": dict(gain_aliases("K_P", "K_D"), **({"wn": "omega_n", "w_n": "omega_n"} if symbolic else {})),
                  "names": names, "rtol": rtol, "partial": {"each": 1.0},
                  "mistakes": mistakes_spec(kit, kept, lambda v: assign_text(v, ("K_P", "K_D")))}
        if symbolic:
            prompt = t("Em função de $\\zeta$ e $\\omega_n$, determine $K_P$ e $K_D$ (responda na forma "
                       "$K_P = \\ldots;\\ K_D = \\ldots$, usando `zeta` e `omega_n`).",
                       "In terms of $\\zeta$ and $\\omega_n$, find $K_P$ and $K_D$ (answer as "
                       "$K_P = \\ldots,\\ K_D = \\ldots$, using `zeta` and `omega_n`).")
        else:
            prompt = t("Determine os ganhos $K_P$ e $K_D$ do controlador PD (responda na forma "
                       "$K_P = \\ldots;\\ K_D = \\ldots$).",
                       "Find the gains $K_P$ and $K_D$ of the PD controller (answer as "
                       "$K_P = \\ldots,\\ K_D = \\ldots$).")
        sol = {lang: f"$K_P = {approx_tex(kp, lang)}$, $K_D = {approx_tex(kd, lang)}$" + (
            " (projeto único)." if lang == "pt" else " (the design is unique).") for lang in L}
        qs.append(make_question(ctx, kit, "gains", prompt, answer, sol, values))

    def number_q(qid, value, cands, prompt, sol_pt, sol_en, exact_rtol=None):
        r = exact_rtol if exact_rtol is not None else rtol
        if symbolic:
            kept = distinct_mistakes(value, cands, same_expr(r))
            answer = {"type": "expression", "expected": fmt(value), "names": ["zeta", "omega_n"],
                      "aliases": {"wn": "omega_n", "w_n": "omega_n"}, "rtol": r,
                      "mistakes": mistakes_spec(kit, kept, fmt)}
        else:
            kept = distinct_mistakes(value, cands, same_number(r))
            answer = {"type": "number", "expected": fmt(value), "rtol": r,
                      "mistakes": mistakes_spec(kit, kept, fmt)}
        sol = {lang: (sol_pt if lang == "pt" else sol_en).replace("@", approx_tex(value, lang)) for lang in L}
        qs.append(make_question(ctx, kit, qid, prompt, answer, sol, values))

    if ctx.asked("zeta"):
        c = []
        if mode == "gains":
            c.append(cand("zeta-notes-formula", (1 + kd) / (2 * sqrt(kp)),
                          "A fórmula $\\zeta = (1 + K_D)/(2\\sqrt{K_P})$ é a da planta $1/(s^2+s)$ das notas; aqui "
                          "$\\zeta = (a_1 + bK_D)/(2\\omega_n)$ com $\\omega_n = \\sqrt{a_0 + bK_P}$.",
                          "$\\zeta = (1 + K_D)/(2\\sqrt{K_P})$ is the formula for the notes' plant $1/(s^2+s)$; here "
                          "$\\zeta = (a_1 + bK_D)/(2\\omega_n)$ with $\\omega_n = \\sqrt{a_0 + bK_P}$."))
            c.append(cand("zeta-without-sqrt", (a1 + b * kd) / (2 * wn**2),
                          "Divida por $2\\omega_n$, não por $2\\omega_n^2$: o coeficiente de $s$ é $2\\zeta\\omega_n$.",
                          "Divide by $2\\omega_n$, not by $2\\omega_n^2$: the coefficient of $s$ is $2\\zeta\\omega_n$."))
            c.append(cand("zeta-without-2", (a1 + b * kd) / wn,
                          "Faltou o fator 2: o coeficiente de $s$ é $2\\zeta\\omega_n$.",
                          "The factor 2 is missing: the coefficient of $s$ is $2\\zeta\\omega_n$."))
            if a1 != 0:
                c.append(cand("zeta-without-a1", b * kd / (2 * wn),
                              "O amortecimento próprio da planta também conta: o coeficiente de $s$ é $a_1 + bK_D$.",
                              "The plant's own damping counts too: the coefficient of $s$ is $a_1 + bK_D$."))
        else:
            mp = spec_given["Mp"] / 100
            l10 = log(mp) / log(10)
            c.append(cand("zeta-log10", -l10 / sqrt(pi**2 + l10**2),
                          "Use o logaritmo natural ($\\ln$), não o decimal: $\\zeta = -\\ln M_p/\\sqrt{\\pi^2 + \\ln^2 M_p}$.",
                          "Use the natural logarithm ($\\ln$), not log base 10: $\\zeta = -\\ln M_p/\\sqrt{\\pi^2 + \\ln^2 M_p}$."))
            c.append(cand("zeta-no-sqrt", -log(mp) / pi,
                          "Faltou resolver para $\\zeta$: de $M_p = e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}$ vem "
                          "$\\zeta = -\\ln M_p/\\sqrt{\\pi^2 + \\ln^2 M_p}$, não $-\\ln M_p/\\pi$.",
                          "Solve for $\\zeta$: $M_p = e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}$ gives "
                          "$\\zeta = -\\ln M_p/\\sqrt{\\pi^2 + \\ln^2 M_p}$, not $-\\ln M_p/\\pi$."))
        prompt = t("Quanto vale o coeficiente de amortecimento $\\zeta$ de malha fechada?",
                   "What is the closed-loop damping ratio $\\zeta$?")
        number_q("zeta", zeta, c, prompt, "$\\zeta = @$", "$\\zeta = @$")

    if ctx.asked("wn"):
        c = []
        if mode == "gains":
            c.append(cand("wn-not-sqrt", a0 + b * kp,
                          "O termo independente é $\\omega_n^2$: tire a raiz quadrada.",
                          "The constant term is $\\omega_n^2$: take the square root."))
            c.append(cand("wn-notes-formula", sqrt(kp),
                          "$\\omega_n = \\sqrt{K_P}$ vale só para a planta $1/(s^2+s)$; aqui $\\omega_n = \\sqrt{a_0 + bK_P}$.",
                          "$\\omega_n = \\sqrt{K_P}$ holds only for the plant $1/(s^2+s)$; here $\\omega_n = \\sqrt{a_0 + bK_P}$."))
        elif mode == "overshoot_peak_time":
            c.append(cand("wn-is-wd", pi / spec_given["tp"],
                          "$\\pi/t_p$ é a frequência amortecida $\\omega_d = \\omega_n\\sqrt{1-\\zeta^2}$, não $\\omega_n$.",
                          "$\\pi/t_p$ is the damped frequency $\\omega_d = \\omega_n\\sqrt{1-\\zeta^2}$, not $\\omega_n$."))
        else:
            c.append(cand("ts-4-over-wn", 4 / spec_given["ts"],
                          "O tempo de acomodação (2 %) é $t_s = 4/(\\zeta\\omega_n)$, não $4/\\omega_n$.",
                          "The (2 %) settling time is $t_s = 4/(\\zeta\\omega_n)$, not $4/\\omega_n$."))
            c.append(cand("ts-5-percent", 3 / (zeta * spec_given["ts"]),
                          "$t_s = 3/(\\zeta\\omega_n)$ é o critério de 5 %; o enunciado usa 2 %: $t_s = 4/(\\zeta\\omega_n)$.",
                          "$t_s = 3/(\\zeta\\omega_n)$ is the 5 % criterion; the statement uses 2 %: $t_s = 4/(\\zeta\\omega_n)$."))
        prompt = t("Quanto vale a frequência natural $\\omega_n$ de malha fechada (rad/s)?",
                   "What is the closed-loop natural frequency $\\omega_n$ (rad/s)?")
        number_q("wn", wn, c, prompt, "$\\omega_n = @$ rad/s", "$\\omega_n = @$ rad/s")

    if ctx.asked("zero"):
        c = [cand("zero-inverted", -kd / kp,
                  "O zero é a raiz de $K_P + K_D s = 0$: $s = -K_P/K_D$, não $-K_D/K_P$.",
                  "The zero is the root of $K_P + K_D s = 0$: $s = -K_P/K_D$, not $-K_D/K_P$."),
             cand("zero-sign", kp / kd,
                  "Sinal errado: $K_P + K_D s = 0$ dá $s = -K_P/K_D$ (semiplano esquerdo para ganhos positivos).",
                  "Wrong sign: $K_P + K_D s = 0$ gives $s = -K_P/K_D$ (left half plane for positive gains).")]
        prompt = t("Onde fica o zero de malha fechada?", "Where is the closed-loop zero?")
        number_q("zero", zero, c, prompt, "$s = -K_P/K_D = @$", "$s = -K_P/K_D = @$")

    if ctx.asked("alpha"):
        c = []
        if a1 != 0:
            c.append(cand("alpha-without-a1", 2 * zeta / wn,
                          "$\\alpha = bK_D/\\omega_n^2 = (2\\zeta\\omega_n - a_1)/\\omega_n^2$: o amortecimento da planta "
                          "($a_1$) não entra no numerador do controlador.",
                          "$\\alpha = bK_D/\\omega_n^2 = (2\\zeta\\omega_n - a_1)/\\omega_n^2$: the plant's damping ($a_1$) "
                          "is not part of the controller's numerator."))
        c.append(cand("alpha-not-normalized", b * kd,
                      "Falta dividir por $\\omega_n^2$: $T_m$ já tem $\\omega_n^2$ no numerador.",
                      "Divide by $\\omega_n^2$: $T_m$ already has $\\omega_n^2$ in its numerator."))
        c.append(cand("alpha-inverted", wn**2 / (b * kd),
                      "Invertido: $\\alpha = bK_D/\\omega_n^2$.", "Inverted: $\\alpha = bK_D/\\omega_n^2$."))
        prompt = t("Escrevendo $T(s) = \\beta\\,T_m(s) + s\\,\\alpha\\,T_m(s)$ com "
                   "$T_m(s) = \\omega_n^2/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)$, quanto vale $\\alpha$?",
                   "Writing $T(s) = \\beta\\,T_m(s) + s\\,\\alpha\\,T_m(s)$ with "
                   "$T_m(s) = \\omega_n^2/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)$, what is $\\alpha$?")
        number_q("alpha", alpha, c, prompt, "$\\alpha = bK_D/\\omega_n^2 = @$", "$\\alpha = bK_D/\\omega_n^2 = @$")

    if ctx.asked("poles"):
        c = []
        ol = sympy.roots(sympy.Poly(S**2 + a1 * S + a0, S), multiple=True)
        if len(ol) == 2:
            c.append(cand("open-loop-poles", ol,
                          "Estes são os polos da planta (malha aberta); os de malha fechada são as raízes de "
                          "$s^2 + 2\\zeta\\omega_n s + \\omega_n^2$.",
                          "These are the plant's (open-loop) poles; the closed-loop ones are the roots of "
                          "$s^2 + 2\\zeta\\omega_n s + \\omega_n^2$."))
        kept = distinct_mistakes(poles, c, same_list(rtol))
        answer = {"type": "list", "expected": ", ".join(fmt(p) for p in poles), "rtol": rtol,
                  "mistakes": mistakes_spec(kit, kept, lambda v: ", ".join(fmt(p) for p in v))}
        prompt = t("Quais são os polos de malha fechada? (use $j$ para a unidade imaginária)",
                   "What are the closed-loop poles? (use $j$ for the imaginary unit)")
        sol = {lang: "$s = " + ",\\ ".join(approx_tex(p, lang) for p in poles) + "$" for lang in L}
        qs.append(make_question(ctx, kit, "poles", prompt, answer, sol, values))

    if ctx.asked("characteristic"):
        c = [cand("open-loop-denominator", S**2 + a1 * S + a0,
                  "Este é o denominador da planta; em malha fechada some-se o numerador de $P(s)K(s)$.",
                  "This is the plant's denominator; the closed loop adds the numerator of $P(s)K(s)$.")]
        if b != 1:
            c.append(cand("char-without-b", sympy.expand(S**2 + (a1 + kd) * S + a0 + kp),
                          "Faltou o ganho $b$ da planta: os ganhos aparecem como $bK_P$ e $bK_D$.",
                          "The plant gain $b$ is missing: the gains appear as $bK_P$ and $bK_D$."))
        kept = distinct_mistakes(char, c, same_expr(rtol))
        names = ["s"] + (["zeta", "omega_n"] if symbolic else [])
        answer = {"type": "polynomial", "expected": fmt(char), "variable": "s", "names": names,
                  "rtol": rtol, "mistakes": mistakes_spec(kit, kept, fmt)}
        if symbolic:
            answer["aliases"] = {"wn": "omega_n", "w_n": "omega_n"}
        prompt = t("Qual é o polinômio característico de malha fechada (mônico, em $s$)?",
                   "What is the closed-loop characteristic polynomial (monic, in $s$)?")
        sol = kit.same_text(f"$s^2 + (a_1 + bK_D)s + (a_0 + bK_P) = {tex(char)}$")
        qs.append(make_question(ctx, kit, "characteristic", prompt, answer, sol, values))

    if ctx.asked("closed_loop"):
        G = rational(b * (kp + kd * S), S**2 + a1 * S + a0)
        c = [cand("tm-without-zero", Tm.expr,
                  "Falta o zero do PD: o numerador de $T(s)$ é $b(K_P + K_D s)$, não só $\\omega_n^2$.",
                  "The PD zero is missing: the numerator of $T(s)$ is $b(K_P + K_D s)$, not just $\\omega_n^2$."),
             cand("open-loop", G.expr,
                  "Esta é a função de malha aberta $P(s)K(s)$; em malha fechada $T = PK/(1 + PK)$.",
                  "This is the open-loop function $P(s)K(s)$; the closed loop is $T = PK/(1 + PK)$."),
             cand("numerator-kp-only", rational(b * kp, char).expr,
                  "O termo derivativo também aparece no numerador: $b(K_P + K_D s)$.",
                  "The derivative term is in the numerator too: $b(K_P + K_D s)$.")]
        kept = distinct_mistakes(T.expr, c, same_expr(rtol))
        names = ["s"] + (["zeta", "omega_n"] if symbolic else [])
        answer = {"type": "tf", "expected": fmt(T.expr), "variable": "s", "names": names,
                  "rtol": rtol, "mistakes": mistakes_spec(kit, kept, fmt)}
        if symbolic:
            answer["aliases"] = {"wn": "omega_n", "w_n": "omega_n"}
        prompt = t("Qual é a função de transferência de malha fechada $T(s) = Y(s)/R(s)$?",
                   "What is the closed-loop transfer function $T(s) = Y(s)/R(s)$?")
        sol = kit.same_text(f"$T(s) = {tex(T.expr)}$")
        qs.append(make_question(ctx, kit, "closed_loop", prompt, answer, sol, values))

    if ctx.asked("overshoot"):
        c = [cand("fraction-not-percent", mp_frac,
                  "Esse é $M_p$ como fração; a pergunta pede a porcentagem ($100\\,M_p$).",
                  "That is $M_p$ as a fraction; the question asks for the percentage ($100\\,M_p$)."),
             cand("overshoot-wrong-formula", 100 * exp(-pi * zeta),
                  "A fórmula é $M_p = e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}$: faltou $\\sqrt{1-\\zeta^2}$.",
                  "The formula is $M_p = e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}$: the $\\sqrt{1-\\zeta^2}$ is missing.")]
        prompt = t("Pelas fórmulas do sistema de 2ª ordem padrão $T_m(s)$ (sem o zero), qual é o sobressinal "
                   "máximo, em %?",
                   "By the formulas of the standard second-order system $T_m(s)$ (without the zero), what is "
                   "the maximum overshoot, in %?")
        number_q("overshoot", 100 * mp_frac, c, prompt,
                 "$M_p = 100\\,e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}\\ \\% = @\\ \\%$ (de $T_m$; o zero de $T$ aumenta o sobressinal)",
                 "$M_p = 100\\,e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}\\ \\% = @\\ \\%$ (of $T_m$; the zero of $T$ adds overshoot)",
                 exact_rtol=max(rtol, 1e-3))

    if ctx.asked("peak_time"):
        c = [cand("tp-with-wn", pi / wn,
                  "O tempo de pico é $\\pi/\\omega_d$ com $\\omega_d = \\omega_n\\sqrt{1-\\zeta^2}$, não $\\pi/\\omega_n$.",
                  "The peak time is $\\pi/\\omega_d$ with $\\omega_d = \\omega_n\\sqrt{1-\\zeta^2}$, not $\\pi/\\omega_n$.")]
        prompt = t("Pelas fórmulas de $T_m(s)$, qual é o tempo de pico $t_p$ (s)?",
                   "By the formulas of $T_m(s)$, what is the peak time $t_p$ (s)?")
        number_q("peak_time", tp, c, prompt, "$t_p = \\pi/(\\omega_n\\sqrt{1-\\zeta^2}) = @$ s",
                 "$t_p = \\pi/(\\omega_n\\sqrt{1-\\zeta^2}) = @$ s")

    if ctx.asked("settling_time"):
        c = [cand("ts-4-over-wn", 4 / wn,
                  "O tempo de acomodação (2 %) é $t_s = 4/(\\zeta\\omega_n)$, não $4/\\omega_n$.",
                  "The (2 %) settling time is $t_s = 4/(\\zeta\\omega_n)$, not $4/\\omega_n$."),
             cand("ts-5-percent", 3 / (zeta * wn),
                  "$3/(\\zeta\\omega_n)$ é o critério de 5 %; pede-se o de 2 %: $t_s = 4/(\\zeta\\omega_n)$.",
                  "$3/(\\zeta\\omega_n)$ is the 5 % criterion; the 2 % one is asked: $t_s = 4/(\\zeta\\omega_n)$.")]
        prompt = t("Pelas fórmulas de $T_m(s)$, qual é o tempo de acomodação $t_s$ (critério de 2 %, em s)?",
                   "By the formulas of $T_m(s)$, what is the settling time $t_s$ (2 % criterion, in s)?")
        number_q("settling_time", ts, c, prompt, "$t_s = 4/(\\zeta\\omega_n) = @$ s", "$t_s = 4/(\\zeta\\omega_n) = @$ s")

    # the order of the bank's questions
    order = list(ctx.exercise.questions)
    qs.sort(key=lambda q: order.index(q.id))
    return qs


# ---------------------------------------------------------------------------------- steps


def _steps(ctx, kit, mode, b, a1, a0, kp, kd, zeta, wn, zero, alpha, beta, char, T, Tm, poles,
           spec_given, underdamped):
    t = kit.t
    L = kit.langs
    steps = []
    figures = []
    symbolic = mode == "symbolic"
    coeffs = f"b = {tex(b)},\\ a_1 = {tex(a1)},\\ a_0 = {tex(a0)}"

    if mode.startswith("overshoot"):
        mp = spec_given["Mp"]
        body = {}
        for lang in L:
            zt = approx_tex(zeta, lang)
            wt = approx_tex(wn, lang)
            if "tp" in spec_given:
                wline = (f"$$\\omega_n = \\frac{{\\pi}}{{t_p\\sqrt{{1-\\zeta^2}}}} = {wt}$$")
            else:
                wline = (f"$$\\omega_n = \\frac{{4}}{{\\zeta\\,t_s}} = {wt}$$")
            if lang == "pt":
                body[lang] = (f"Com $M_p = {tex(mp)}\\,\\% = {tex(mp / 100)}$:\n\n"
                              f"$$\\zeta = \\frac{{-\\ln M_p}}{{\\sqrt{{\\pi^2 + \\ln^2 M_p}}}} = {zt}$$\n\n"
                              + ("e, do tempo de pico,\n\n" if "tp" in spec_given else
                                 "e, do tempo de acomodação (critério de 2 %, $t_s = 4/(\\zeta\\omega_n)$),\n\n")
                              + wline)
            else:
                body[lang] = (f"With $M_p = {tex(mp)}\\,\\% = {tex(mp / 100)}$:\n\n"
                              f"$$\\zeta = \\frac{{-\\ln M_p}}{{\\sqrt{{\\pi^2 + \\ln^2 M_p}}}} = {zt}$$\n\n"
                              + ("and, from the peak time,\n\n" if "tp" in spec_given else
                                 "and, from the settling time (2 % criterion, $t_s = 4/(\\zeta\\omega_n)$),\n\n")
                              + wline)
        steps.append(Step(title=t("Das especificações a $\\zeta$ e $\\omega_n$", "From the specs to $\\zeta$ and $\\omega_n$"),
                          body=body))

    body = {}
    for lang in L:
        head = ("Com $K(s) = K_P + K_D s$ e realimentação unitária" if lang == "pt"
                else "With $K(s) = K_P + K_D s$ and unity feedback")
        tail = (f" ($P(s) = b/(s^2 + a_1 s + a_0)$ com ${coeffs}$):" if lang == "pt"
                else f" ($P(s) = b/(s^2 + a_1 s + a_0)$ with ${coeffs}$):")
        body[lang] = (head + tail + "\n\n$$T(s) = \\frac{P(s)K(s)}{1 + P(s)K(s)} = "
                      "\\frac{b(K_P + K_D s)}{s^2 + (a_1 + bK_D)s + (a_0 + bK_P)}$$")
    steps.append(Step(title=t("Malha fechada", "Closed loop"), body=body))

    if mode == "gains":
        body = {}
        for lang in L:
            if lang == "pt":
                body[lang] = ("Comparando $s^2 + (a_1 + bK_D)s + (a_0 + bK_P)$ com $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$:\n\n"
                              f"$$\\omega_n = \\sqrt{{a_0 + bK_P}} = {approx_tex(wn, lang)}, \\qquad "
                              f"\\zeta = \\frac{{a_1 + bK_D}}{{2\\omega_n}} = {approx_tex(zeta, lang)}$$")
            else:
                body[lang] = ("Comparing $s^2 + (a_1 + bK_D)s + (a_0 + bK_P)$ with $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$:\n\n"
                              f"$$\\omega_n = \\sqrt{{a_0 + bK_P}} = {approx_tex(wn, lang)}, \\qquad "
                              f"\\zeta = \\frac{{a_1 + bK_D}}{{2\\omega_n}} = {approx_tex(zeta, lang)}$$")
        steps.append(Step(title=t("$\\zeta$ e $\\omega_n$ a partir dos ganhos", "$\\zeta$ and $\\omega_n$ from the gains"),
                          body=body))
    else:
        body = {}
        for lang in L:
            kpt, kdt = approx_tex(kp, lang), approx_tex(kd, lang)
            if lang == "pt":
                body[lang] = ("Igualando o denominador a $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$:\n\n"
                              "$$a_1 + bK_D = 2\\zeta\\omega_n, \\qquad a_0 + bK_P = \\omega_n^2$$\n\n"
                              f"$$K_P = \\frac{{\\omega_n^2 - a_0}}{{b}} = {kpt}, \\qquad "
                              f"K_D = \\frac{{2\\zeta\\omega_n - a_1}}{{b}} = {kdt}$$\n\n"
                              "São duas equações lineares em duas incógnitas: o projeto é único — qualquer PD que "
                              "ponha os polos de malha fechada nesses lugares tem exatamente estes ganhos.")
            else:
                body[lang] = ("Matching the denominator with $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$:\n\n"
                              "$$a_1 + bK_D = 2\\zeta\\omega_n, \\qquad a_0 + bK_P = \\omega_n^2$$\n\n"
                              f"$$K_P = \\frac{{\\omega_n^2 - a_0}}{{b}} = {kpt}, \\qquad "
                              f"K_D = \\frac{{2\\zeta\\omega_n - a_1}}{{b}} = {kdt}$$\n\n"
                              "Two linear equations in two unknowns: the design is unique — any PD that puts the "
                              "closed-loop poles there has exactly these gains.")
        steps.append(Step(title=t("Igualando os coeficientes", "Matching the coefficients"), body=body))

    if zero is not None:
        body = {}
        for lang in L:
            z = approx_tex(zero, lang)
            body[lang] = (("O numerador $b(K_P + K_D s)$ se anula em" if lang == "pt" else
                           "The numerator $b(K_P + K_D s)$ vanishes at")
                          + f"\n\n$$s = -\\frac{{K_P}}{{K_D}} = {z}$$")
        steps.append(Step(title=t("Zero de malha fechada", "Closed-loop zero"), body=body))

    body = {}
    for lang in L:
        a_t = approx_tex(alpha, lang)
        be = approx_tex(beta, lang)
        if lang == "pt":
            body[lang] = ("Com $T_m(s) = \\omega_n^2/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)$,\n\n"
                          "$$T(s) = \\beta\\,T_m(s) + s\\,\\alpha\\,T_m(s), \\qquad "
                          f"\\alpha = \\frac{{bK_D}}{{\\omega_n^2}} = {a_t}, \\quad \\beta = \\frac{{bK_P}}{{\\omega_n^2}} = {be}$$\n\n"
                          "O termo $s\\,\\alpha\\,T_m$ (a derivada da resposta de $T_m$) antecipa a resposta e aumenta "
                          "o sobressinal em relação a $T_m$.")
        else:
            body[lang] = ("With $T_m(s) = \\omega_n^2/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)$,\n\n"
                          "$$T(s) = \\beta\\,T_m(s) + s\\,\\alpha\\,T_m(s), \\qquad "
                          f"\\alpha = \\frac{{bK_D}}{{\\omega_n^2}} = {a_t}, \\quad \\beta = \\frac{{bK_P}}{{\\omega_n^2}} = {be}$$\n\n"
                          "The term $s\\,\\alpha\\,T_m$ (the derivative of $T_m$'s response) speeds the response up and "
                          "adds overshoot compared with $T_m$.")
    step_fig = None if symbolic else "step"
    steps.append(Step(title=t("$T = \\beta T_m + s\\alpha T_m$", "$T = \\beta T_m + s\\alpha T_m$"), body=body,
                      figure=step_fig))
    if not symbolic:
        figures.append(step_figure(
            "step",
            [(T, kit.same_text("$T(s)$"), None), (Tm, kit.same_text("$T_m(s)$"), "dashed")],
            t("Resposta ao degrau unitário de $T(s)$ (com o zero) e de $T_m(s)$ (sem o zero).",
              "Unit-step response of $T(s)$ (with the zero) and of $T_m(s)$ (without the zero)."),
        ))
        body = {}
        for lang in L:
            ptxt = ",\\ ".join(approx_tex(p, lang) for p in poles)
            body[lang] = (("Polos de malha fechada" if lang == "pt" else "Closed-loop poles")
                          + f": $s = {ptxt}$" + (
                              (("; zero" if lang == "en" else "; zero") + f": $s = {approx_tex(zero, lang)}$.")
                              if zero is not None else "."))
        steps.append(Step(title=t("Polos e zero", "Poles and zero"), body=body, figure="pz"))
        figures.append(pz_figure("pz", poles, [zero] if zero is not None else [],
                                 t("Polos (×) e zero (○) de malha fechada.", "Closed-loop poles (×) and zero (○).")))
    return steps, figures
