"""number: one real number (a gain, a steady-state error, a frequency), ``oo`` included.

Compared with the tolerance (``rtol`` 1e-3, ``atol`` 1e-9 by default, or a stated
``precision``), infinities exactly; ``exact: true`` asks for the exact value (a decimal
approximation is ``not-exact``). ``K = 7.5`` is read as 7.5. Asked in Moodle as a NUMERICAL
field (a text field for an infinite or non-real value). Also the values the list, complex,
integer and assignments types are made of: :class:`Num`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from grader import parse as P
from grader.answers import asking
import grader.answers.rounding as R
from grader.answers.base import AnswerType, Prepared, SpecValue, Unreadable, ok, wrong
from grader.answers.functions import exact_zero
from grader.answers.numeric import NotFinite, value_at
from grader.answers.units import strip_unit
from grader.answers.reading import exact_number, human, parse_trusted, split_lhs
from grader.spec import NUMERIC_KEYS, TEXT_OR_NUMBER, Schema

__all__ = ["Number", "Num", "to_num", "num_equal", "num_match", "num_exact", "NumbersOnly"]


_NO_DIGITS = -1  # Num.digits of a value whose digits are not known: read from the value


@dataclass(frozen=True)
class Num:
    expr: object  # exact SymPy number
    z: complex | None  # None for an infinity
    inf: int = 0  # +1 for oo, -1 for -oo
    lhs: str | None = None  # "K" in "K = 7.5"
    # significant figures shown: None for an exact form (no decimal typed: 1296, 15/2,
    # sqrt(11)/2), _NO_DIGITS when not known (then read from the value, grader.answers.rounding)
    digits: int | None = _NO_DIGITS
    bad_unit: str | None = None  # a unit of another quantity typed after it (``1.658 s``)
    thousands: str | None = None  # "1,296" in English, read as 1296: the text typed


def to_num(expr, lhs=None, digits=_NO_DIGITS) -> Num:
    """An exact SymPy number as a Num; Unreadable("not-number") if it is not one."""
    if expr.free_symbols:
        raise Unreadable("not-number")
    if expr is sp.S.Infinity:
        return Num(expr, None, 1, lhs, digits)
    if expr is sp.S.NegativeInfinity:
        return Num(expr, None, -1, lhs, digits)
    try:
        z = value_at(expr, {})
    except NotFinite:
        value = expr.evalf(30)
        if value is sp.S.Infinity or value is sp.S.NegativeInfinity:
            return Num(expr, None, 1 if value is sp.S.Infinity else -1, lhs, digits)
        raise Unreadable("not-number") from None
    return Num(expr, z, 0, lhs, digits)


def num_match(a: Num, b: Num, p: Prepared) -> str | None:
    """How the student's ``a`` matches the expected ``b`` (grader.answers.rounding): "exact",
    "close" (right to the precision asked), "few" (right to the digits shown, fewer than the
    precision asked) or None."""
    if a.inf or b.inf:
        return "exact" if a.inf == b.inf else None
    return R.match(a.expr, a.z, _digits(a), b.expr, b.z, _digits(b), p)


def _digits(a: Num):
    return R.digits_of_value(a.expr) if a.digits == _NO_DIGITS else a.digits


def num_equal(a: Num, b: Num, p: Prepared) -> bool:
    """``a`` is ``b`` to the precision asked (infinities exactly)."""
    return num_match(a, b, p) in ("exact", "close")


def num_exact(a: Num, b: Num) -> bool:
    if a.inf or b.inf:
        return a.inf == b.inf
    return a.expr == b.expr or exact_zero(a.expr - b.expr)


def number_text(expr, lang: str, percent: bool = False) -> str:
    """A number as the student typed it: decimals as decimals in each part of a complex number
    (``-0.5 - 0.866j``, not ``-0.5 - 433j/500``), ``37,5 %`` for a fraction asked in %."""
    if percent and expr.is_Rational:
        return f"{human(expr * 100, lang)} %"
    if expr.is_number and not expr.is_real and expr.free_symbols == set():
        re_, im_ = expr.as_real_imag()
        if re_.is_Rational and im_.is_Rational and im_ != 0:
            imag = human(abs(im_), lang)
            imag = "j" if imag == "1" else f"{imag}j"
            if re_ == 0:
                return f"-{imag}" if im_ < 0 else imag
            return f"{human(re_, lang)} {'-' if im_ < 0 else '+'} {imag}"
    return human(expr, lang)


class NumbersOnly(AnswerType):
    """A type whose value is made of numbers only, read the same way from the key's text (any
    name, in English: a name is an error) and from the student's (no name, the spec's aliases,
    in the student's language)."""

    asks_precision = True
    what = ""  # what a key's value that cannot be read is not: "a list of numbers"

    def numbers_in(self, text: str, names, aliases, lang: str):
        raise NotImplementedError

    def expected_value(self, raw, p):
        try:
            return self.numbers_in(str(raw), None, None, "en")
        except Unreadable:
            raise SpecValue(f"not {self.what}") from None

    def read(self, text, p, lang):
        return self.numbers_in(text, set(), p.aliases, lang)


_PLAIN_NUMBER = re.compile(r"-?\d+(\.\d+)?")
_COMMA_DIGITS = re.compile(r"\d,\d")
_THOUSANDS = re.compile(r"\s*[-+]?\d{1,3}(,\d{3})+\s*")


class Number(AnswerType):
    name = "number"
    schema = Schema(expected=TEXT_OR_NUMBER, keys=NUMERIC_KEYS, partial={"approximate": 0.0})
    notes = ("wrong-sign", "not-exact", "too-few-digits", "wrong-unit", "ambiguous",
             "decimal-comma")
    asks_precision = True
    spread = True
    imaginary = False  # "2j" is read (a complex answer)
    integral = False  # compared exactly, and a Moodle field with no tolerance

    def expected_value(self, raw, p):
        expr = parse_trusted(str(raw), None, None, self.imaginary)
        if expr.free_symbols:
            raise SpecValue(f"not a number (names {sorted(s.name for s in expr.free_symbols)})")
        digits = R.shown_digits(repr(raw) if isinstance(raw, float) else str(raw))
        try:
            value = to_num(expr, None, digits)
        except Unreadable:
            raise SpecValue("not a number") from None
        try:
            return self._check(value, p)
        except Unreadable:
            raise SpecValue("not a real number (use the type 'complex')") from None

    def _check(self, value: Num, p) -> Num:
        if value.z is not None and abs(value.z.imag) > p.tolerance(value.z):
            raise Unreadable("not-real")
        return value

    def read(self, text, p, lang):
        lhs, rest = split_lhs(text)
        rest, factor, bad_unit = strip_unit(rest, p.unit, lang)
        thousands = None
        if lang != "pt" and _COMMA_DIGITS.search(rest):
            if not _THOUSANDS.fullmatch(rest):
                raise Unreadable("decimal-comma")
            thousands = rest.strip()
            rest = rest.replace(",", "")
        expr = P.parse_expr(rest, names=set(), aliases=p.aliases, lang=lang,
                            imaginary=self.imaginary)
        digits = R.shown_digits(rest, lang)
        if factor != 1:
            expr = expr * sp.Rational(factor.numerator, factor.denominator)
            if digits is None and expr.is_Rational and not expr.is_Integer:
                digits = len(rest.strip().lstrip("-+").lstrip("0")) or 1  # 907 ms: 3 figures
        num = to_num(expr, lhs, digits)
        if bad_unit is not None or thousands is not None:
            num = Num(num.expr, num.z, num.inf, num.lhs, num.digits, bad_unit, thousands)
        return num

    def judge(self, value, target, p):
        if value.bad_unit is not None:
            return wrong("wrong-unit", "wrong-unit", unit=value.bad_unit, asked=p.unit)
        how = num_match(value, target, p)
        if how is None and p.unit == "%" and value.z is not None and target.z is not None:
            as_percent = Num(value.expr / 100, value.z / 100, 0, None, value.digits)
            if num_match(as_percent, target, p) is not None:
                return wrong("ambiguous", "percent-sign")
        if how is None and value.thousands is not None:
            return wrong("decimal-comma", "decimal-comma-read", typed=value.thousands,
                         read=("value", value.expr))
        if how == "exact":
            return ok()
        if how == "close":
            if p.exact:
                return wrong("not-exact", "not-exact", p.weight("approximate"))
            return ok("correct-exact", exact="{exact}")
        if how == "few":
            return wrong("too-few-digits", "too-few-digits", digits=R.precision_of(p))
        if value.z is not None and target.z is not None and abs(target.z) > p.atol:
            negated = Num(-value.expr, -value.z, 0, None, value.digits)
            if num_match(negated, target, p) is not None:
                return wrong("wrong-sign", "wrong-sign")
        return wrong()

    def show(self, value, p, lang):
        text = number_text(value.expr, lang or "en", percent=p.unit == "%")
        return f"{value.lhs} = {text}" if value.lhs else text

    def numbers(self, spec):
        return [exact_number(spec.get("expected"), self.imaginary)]

    def moodle(self, spec, lang):
        expected = spec.get("expected")
        if not isinstance(expected, str):
            return asking.as_text(spec, lang)
        value = exact_number(expected, imaginary=True)
        if value in (sp.oo, -sp.oo):
            return asking.Asked((asking.infinity_field(value, spec),), True)
        if not value.is_real:
            return asking.as_text(spec, lang)
        numeric = []
        for m in spec.get("mistakes", ()) or ():
            try:
                w = exact_number(m.get("expected"), imaginary=True)
            except Exception:  # a mistake Moodle cannot express numerically
                continue
            if w.is_real and w not in (sp.oo, -sp.oo):
                numeric.append((w, m))
        return asking.Asked(asking.numerical(spec, value, self.integral, numeric, lang), True)

    def literal(self, spec, lang):
        text = self.typed_text(spec, lang)
        return text if _PLAIN_NUMBER.fullmatch(text) else super().literal(spec, lang)
