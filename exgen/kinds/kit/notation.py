"""How the kinds write exact values: in the grader's syntax (what a key stores) and in LaTeX.

Two LaTeX conventions live here: ``tex`` writes j for the imaginary unit and zeta before
omega_n (the control kinds: pd, actions, disturbance); ``latex`` is SymPy's LaTeX with the
Routh epsilon as varepsilon (routh, ess). Decimals follow the language (0{,}5 in Portuguese).
"""

from __future__ import annotations

import functools

import sympy
from sympy import Poly, Symbol, oo

from exgen.engine.routh import EPSILON
from exgen.engine.stability import to_realset
from exgen.kinds.kit.numeric import cnum
from exgen.model.memo import Memo

S = Symbol("s")

_LATEX_NAMES = {EPSILON: r"\varepsilon"}


# ---------------------------------------------------------------------- the grader's syntax


def fmt(value) -> str:
    """An exact value in the grader's syntax (grader.text)."""
    return _fmt(sympy.sympify(value))


@functools.lru_cache(maxsize=4096)
def _fmt(value) -> str:
    from grader.text import format_value

    return format_value(value)


def fmt_set(spans) -> str:
    """A union of intervals (exgen.engine.stability spans) in the grader's syntax."""
    from grader.text import format_set

    return format_set(to_realset(tuple(spans)))


# ---------------------------------------------------------------------- LaTeX, control kinds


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


@functools.lru_cache(maxsize=2048)
def display(tf):
    """``tf.display()`` (both polynomials factored), memoized: a build shows the same transfer
    functions in several questions, steps and languages, and factoring is its costliest part."""
    return tf.display()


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


# ---------------------------------------------------------------------- LaTeX, routh and ess


def latex(expr) -> str:
    """SymPy's LaTeX, with the Routh epsilon as varepsilon."""
    return sympy.latex(expr, symbol_names=_LATEX_NAMES)


def value_tex(x) -> str:
    """LaTeX of a value that may be infinite."""
    if x == oo:
        return r"\infty"
    if x == -oo:
        return r"-\infty"
    return latex(x)


_LATEX_POLY = Memo(4096)


def latex_poly(expr, s: Symbol = S) -> str:
    """A polynomial in s in descending powers, coefficients (possibly in K) in parentheses when
    they are sums: ``s^{3} + 5 s^{2} + \\left(K - 6\\right) s + K``."""
    # SymPy equality is structural (as srepr), and cheaper
    return _LATEX_POLY.get((type(expr), expr, s.name), lambda: _latex_poly(expr, s))


def _latex_poly(expr, s: Symbol) -> str:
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


def latex_set(spans, lang: str = "en") -> str:
    """A union of intervals in LaTeX (; between the ends in Portuguese)."""
    spans = tuple(spans)
    if not spans:
        return r"\emptyset"
    sep = r";\ " if lang == "pt" else ", "
    parts = []
    for sp in spans:
        if sp.lo == sp.hi:  # an isolated point of the set (a degree drop)
            parts.append(rf"\left\{{{value_tex(sp.lo)}\right\}}")
            continue
        left = "[" if sp.lo_closed else "("
        right = "]" if sp.hi_closed else ")"
        parts.append(rf"\left{left}{value_tex(sp.lo)}{sep}{value_tex(sp.hi)}\right{right}")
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


def simple(x) -> sympy.Expr:
    """A readable exact form of an algebraic number."""
    x = sympy.sympify(x)
    if x.is_Rational:
        return x
    return sympy.radsimp(sympy.expand(x))


def root_latex(r) -> str:
    """A root as a person writes it: `-2`, `j\\sqrt{7}`, `-1 + j2`."""
    re_, im_ = (sympy.nsimplify(x) if x.is_Float else x for x in sympy.sympify(r).as_real_imag())
    re_, im_ = simple(re_), simple(im_)
    if im_ == 0:
        return latex(re_)
    mag = latex(abs(im_)) if abs(im_) != 1 else ""
    jpart = ("-" if im_ < 0 else "") + "j" + mag
    if re_ == 0:
        return jpart
    return f"{latex(re_)} {'-' if im_ < 0 else '+'} j{mag}"


def factored(tf):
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


_TF_LATEX = Memo(20000)


def tf_latex(tf) -> str:
    """LaTeX of a transfer function, factored (memoized: the same few recur in a build)."""
    # Polys hash cheaply; srepr of both expressions was a large part of a build
    return _TF_LATEX.get((tf.num, tf.den), lambda: latex(factored(tf)))


def row_label(power: int) -> str:
    """The label of a Routh row: s^{3}."""
    return f"s^{{{power}}}"
