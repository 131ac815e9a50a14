"""Exact values -> text.

``format_value`` and ``format_set`` write the grader's own syntax (what a key stores and
``exgen solve --json`` prints); ``grader.parse`` reads it back to the same object:
``parse_expr(format_value(v)) == v`` and ``parse_set(format_set(s)) == s``.
``format_human`` writes what a student is shown ("understood: K ∈ (7,5; ∞)").
"""

from __future__ import annotations

import functools
import re

import sympy
from sympy import S
from sympy.printing.str import StrPrinter

from grader.parse import DEFAULT_LIMITS, RESERVED_NAMES, RealSet, Relation, Span, is_valid_name
from grader.parse.realset import as_sympy
from grader.parse.vocabulary import GREEK

__all__ = ["format_value", "format_set", "format_human"]

_ALLOWED_FUNCS = (sympy.exp, sympy.log, sympy.sin, sympy.cos, sympy.tan, sympy.atan, sympy.Abs)
_ALLOWED_ATOMS = (S.Pi, S.Exp1, S.ImaginaryUnit, S.Infinity, S.NegativeInfinity)


def _exact(value) -> sympy.Expr:
    expr = as_sympy(value)
    if expr is None:
        if isinstance(value, bool):
            raise ValueError("format_value: a bool is not a value")
        raise ValueError(f"format_value: not an exact SymPy value: {type(value).__name__}")
    return expr


def _check(expr: sympy.Basic) -> None:
    """Refuse what grader.parse could not read back."""
    stack = [expr]
    while stack:
        e = stack.pop()
        if isinstance(e, sympy.Float):
            raise ValueError(f"format_value: floats are not exact ({e}); use a Rational")
        if e is S.NaN or e is S.ComplexInfinity:
            raise ValueError(f"format_value: {e} is not a value")
        if e.is_Rational or any(e is a for a in _ALLOWED_ATOMS):
            continue
        if isinstance(e, sympy.Symbol):
            if isinstance(e, sympy.Dummy) or not is_valid_name(e.name) or e.name in RESERVED_NAMES:
                raise ValueError(f"format_value: the symbol name {e.name!r} cannot be written "
                                 "in the grader's syntax")
            continue
        if isinstance(e, sympy.CRootOf):
            continue
        if isinstance(e, (sympy.Add, sympy.Mul, sympy.Pow)) or isinstance(e, _ALLOWED_FUNCS):
            stack.extend(e.args)
            continue
        raise ValueError(f"format_value: {type(e).__name__} cannot be written in the "
                         "grader's syntax")


_LONG_DIGITS = re.compile(r"[0-9]{%d,}" % (DEFAULT_LIMITS.max_literal_digits + 1))
_CHUNK = 36


def _chunked(match: re.Match) -> str:
    """A literal longer than the parser accepts, as an exact sum: (c0*10**72 + c1*10**36 + c2)."""
    digits = match.group()
    parts = []
    while digits:
        digits, chunk = digits[:-_CHUNK], digits[-_CHUNK:]
        parts.append(chunk)
    terms = []
    for k in range(len(parts) - 1, -1, -1):
        c = int(parts[k])
        if c:
            terms.append(f"{c}*10**{k * _CHUNK}" if k else str(c))
    return "(" + " + ".join(terms) + ")"


def format_value(value) -> str:
    """An exact SymPy value in the grader's syntax: ``"15/2"``, ``"sqrt(5)/2 + 3/2"``,
    ``"oo"``, ``"-oo"``, ``"3 + 2*I"``, ``"CRootOf(x**5 - x - 1, 0)"``. Integers longer than
    the parser's literal limit are written as exact sums of powers of ten."""
    return _format_exact(_exact(value))


@functools.lru_cache(maxsize=4096)  # a generator writes the same values again and again
def _format_exact(expr) -> str:
    _check(expr)
    text = sympy.sstr(expr)
    if len(text) > DEFAULT_LIMITS.max_literal_digits:
        text = _LONG_DIGITS.sub(_chunked, text)
    return text


def _spans(value) -> tuple[Span, ...]:
    if isinstance(value, Span):
        return tuple(RealSet([value]))
    if isinstance(value, RealSet):
        return tuple(value)
    return tuple(RealSet(value))


def format_set(value) -> str:
    """A ``RealSet`` in interval notation with `` U `` between parts: ``"(0, 1) U (1, oo)"``,
    ``"[2, 3]"``, ``"{3}"`` for a single point, ``"EmptySet"``, ``"(-oo, oo)"``."""
    spans = _spans(value)
    if not spans:
        return "EmptySet"
    parts = []
    for s in spans:
        if s.is_point:
            parts.append("{" + format_value(s.lo) + "}")
        else:
            parts.append(("[" if s.lo_closed else "(") + format_value(s.lo) + ", "
                         + format_value(s.hi) + ("]" if s.hi_closed else ")"))
    return " U ".join(parts)


# --------------------------------------------------------------------------------------------
# What a student sees
# --------------------------------------------------------------------------------------------

_GREEK_OF = {}
for _ch, _name in GREEK.items():
    _GREEK_OF.setdefault(_name, _ch)
_GREEK_OF["pi"] = "π"


def _decimal(r: sympy.Rational, lang: str) -> str | None:
    """A terminating decimal for p/q (q = 2^a 5^b) with at most 12 digits after the point."""
    p, q = int(r.p), int(r.q)
    k = 0
    qq = q
    for f in (2, 5):
        while qq % f == 0:
            qq //= f
    if qq != 1:
        return None
    while (10 ** k) % q:
        k += 1
        if k > 12:
            return None
    scaled = abs(p) * (10 ** k // q)
    digits = str(scaled).rjust(k + 1, "0")
    text = digits[:-k] + ("," if lang == "pt" else ".") + digits[-k:] if k else digits
    return ("-" if p < 0 else "") + text


def _printed_as(text: str):
    """A printer method that writes one fixed text (for a constant)."""
    return lambda self, expr: text


class _HumanPrinter(StrPrinter):
    def __init__(self, lang: str):
        super().__init__()
        self._lang = lang

    def _print_Rational(self, expr):
        text = _decimal(expr, self._lang)
        return text if text is not None else super()._print_Rational(expr)

    def _print_Mul(self, expr):
        # a decimal times j as typed: -0.866j, not -433j/500
        coeff, rest = expr.as_coeff_Mul()
        if rest is S.ImaginaryUnit and coeff.is_Rational and coeff.q != 1:
            text = _decimal(coeff, self._lang)
            if text is not None:
                return text + "j"
        return super()._print_Mul(expr)

    _print_Infinity = _printed_as("∞")
    _print_NegativeInfinity = _printed_as("-∞")
    _print_ImaginaryUnit = _printed_as("j")
    _print_Pi = _printed_as("π")
    _print_Exp1 = _printed_as("e")

    def _print_Symbol(self, expr):
        name = expr.name
        head, sep, rest = name.partition("_")
        if head in _GREEK_OF:
            return _GREEK_OF[head] + sep + rest
        return name


_IMAG_RE = re.compile(r"(\d)\*j\b")


def _human_expr(value, lang: str) -> str:
    expr = _exact(value)
    text = _HumanPrinter(lang).doprint(expr)
    text = text.replace("**", "^")
    text = _IMAG_RE.sub(r"\1j", text)
    text = text.replace("*", "·").replace("sqrt(", "√(")
    return text


def _human_set(value, lang: str) -> str:
    spans = _spans(value)
    if not spans:
        return "∅"
    sep = "; " if lang == "pt" else ", "
    parts = []
    for s in spans:
        if s.lo is S.NegativeInfinity and s.hi is S.Infinity:
            parts.append("ℝ")
        elif s.is_point:
            parts.append("{" + _human_expr(s.lo, lang) + "}")
        else:
            parts.append(("[" if s.lo_closed else "(") + _human_expr(s.lo, lang) + sep
                         + _human_expr(s.hi, lang) + ("]" if s.hi_closed else ")"))
    return " ∪ ".join(parts)


_HUMAN_OPS = {"<": "<", "<=": "≤", ">": ">", ">=": "≥", "=": "=", "!=": "≠"}


def format_human(value, lang: str = "en", variable: str | None = None) -> str:
    """A value as a student reads it, on one line: decimals with a decimal comma in Portuguese
    (``7,5``), ``∞``, ``√``, ``j``, Greek letters; sets as ``K ∈ (7,5; ∞)`` when ``variable``
    is given; lists and assignments separated by ``;`` in Portuguese, ``,`` in English; tables
    in the table syntax of both languages (rows ``; ``, entries ``, ``, or `` | `` when an entry
    shows a decimal comma); booleans as sim/não, yes/no."""
    lang = "pt" if str(lang).lower().startswith("pt") else "en"
    sep = "; " if lang == "pt" else ", "
    if value is None:
        return ""
    if isinstance(value, bool):
        return ("sim" if value else "não") if lang == "pt" else ("yes" if value else "no")
    if isinstance(value, str):
        return " ".join(value.split())
    if isinstance(value, (RealSet, Span)):
        text = _human_set(value, lang)
        return f"{_human_name(variable)} ∈ {text}" if variable else text
    if isinstance(value, Relation):
        return (f"{_human_expr(value.lhs, lang)} {_HUMAN_OPS.get(value.op, value.op)} "
                f"{_human_expr(value.rhs, lang)}")
    if isinstance(value, dict):
        return sep.join(f"{_human_name(k)} = {_human_expr(v, lang)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(r, (list, tuple)) for r in value):
            return human_table([[_human_expr(v, lang) for v in row] for row in value])
        return sep.join(_human_expr(v, lang) for v in value)
    return _human_expr(value, lang)


def human_table(rows: list[list[str]]) -> str:
    """Shown entries as a table in the one table syntax: rows separated by ``; ``, entries by
    ``, `` (by `` | `` when an entry has a comma, a Portuguese decimal): one reading each."""
    sep = " | " if any("," in cell for row in rows for cell in row) else ", "
    return "; ".join(sep.join(row) for row in rows)


def _human_name(name: str) -> str:
    return _HumanPrinter("en")._print_Symbol(sympy.Symbol(str(name)))
