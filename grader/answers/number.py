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
from grader.answers.base import AnswerType, Prepared, SpecValue, Unreadable, ok, wrong
from grader.answers.functions import exact_zero
from grader.answers.numeric import NotFinite, value_at
from grader.answers.reading import exact_number, human, parse_trusted, split_lhs
from grader.spec import NUMERIC_KEYS, TEXT_OR_NUMBER, Schema

__all__ = ["Number", "Num", "to_num", "num_equal", "num_exact", "NumbersOnly"]


@dataclass(frozen=True)
class Num:
    expr: object  # exact SymPy number
    z: complex | None  # None for an infinity
    inf: int = 0  # +1 for oo, -1 for -oo
    lhs: str | None = None  # "K" in "K = 7.5"


def to_num(expr, lhs=None) -> Num:
    """An exact SymPy number as a Num; Unreadable("not-number") if it is not one."""
    if expr.free_symbols:
        raise Unreadable("not-number")
    if expr is sp.S.Infinity:
        return Num(expr, None, 1, lhs)
    if expr is sp.S.NegativeInfinity:
        return Num(expr, None, -1, lhs)
    try:
        z = value_at(expr, {})
    except NotFinite:
        value = expr.evalf(30)
        if value is sp.S.Infinity or value is sp.S.NegativeInfinity:
            return Num(expr, None, 1 if value is sp.S.Infinity else -1, lhs)
        raise Unreadable("not-number") from None
    return Num(expr, z, 0, lhs)


def num_equal(a: Num, b: Num, p: Prepared) -> bool:
    """``a`` is ``b`` within the spec's tolerance (infinities exactly)."""
    if a.inf or b.inf:
        return a.inf == b.inf
    return p.close(a.z, b.z)


def num_exact(a: Num, b: Num) -> bool:
    if a.inf or b.inf:
        return a.inf == b.inf
    return a.expr == b.expr or exact_zero(a.expr - b.expr)


class NumbersOnly(AnswerType):
    """A type whose value is made of numbers only, read the same way from the key's text (any
    name, in English: a name is an error) and from the student's (no name, the spec's aliases,
    in the student's language)."""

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


class Number(AnswerType):
    name = "number"
    schema = Schema(expected=TEXT_OR_NUMBER, keys=NUMERIC_KEYS, partial={"approximate": 0.0})
    notes = ("wrong-sign", "not-exact")
    spread = True
    imaginary = False  # "2j" is read (a complex answer)
    integral = False  # compared exactly, and a Moodle field with no tolerance

    def expected_value(self, raw, p):
        expr = parse_trusted(str(raw), None, None, self.imaginary)
        if expr.free_symbols:
            raise SpecValue(f"not a number (names {sorted(s.name for s in expr.free_symbols)})")
        try:
            value = to_num(expr)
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
        lhs, rest = split_lhs(_without_unit(text, p.unit))
        expr = P.parse_expr(rest, names=set(), aliases=p.aliases, lang=lang,
                            imaginary=self.imaginary)
        return to_num(expr, lhs)

    def judge(self, value, target, p):
        if num_equal(value, target, p):
            if num_exact(value, target):
                return ok()
            if p.exact:
                return wrong("not-exact", "not-exact", p.weight("approximate"))
            return ok("correct-exact", exact="{exact}")
        if value.z is not None and target.z is not None and abs(target.z) > p.atol and \
                p.close(-value.z, target.z):
            return wrong("wrong-sign", "wrong-sign")
        return wrong()

    def show(self, value, p, lang):
        text = human(value.expr, lang or "en")
        return f"{value.lhs} = {text}" if value.lhs else text

    def numbers(self, spec):
        return [exact_number(spec.get("expected"), self.imaginary)]

    def moodle(self, spec, lang):
        expected = spec.get("expected")
        if not isinstance(expected, str):
            return asking.as_text(spec, lang)
        value = exact_number(expected, imaginary=True)
        mistakes = asking.mistake_texts(spec, lang)
        if value in (sp.oo, -sp.oo) or not value.is_real:
            return asking.Asked((asking.text_field([expected], mistakes),), True)
        numeric = []
        for text, feedback in mistakes:
            try:
                w = exact_number(text, imaginary=True)
            except Exception:  # a mistake Moodle cannot express numerically
                continue
            if w.is_real and w not in (sp.oo, -sp.oo):
                numeric.append((w, feedback))
        return asking.Asked(asking.numerical(spec, value, self.integral, numeric), True)

    def literal(self, spec, lang):
        text = self.typed_text(spec, lang)
        return text if _PLAIN_NUMBER.fullmatch(text) else super().literal(spec, lang)


def _without_unit(text: str, unit: str | None) -> str:
    """The answer without the spec's unit after it (``7.5 rad/s`` -> ``7.5``)."""
    if unit:
        stripped = text.rstrip()
        if stripped.endswith(unit) and stripped[:-len(unit)].strip():
            return stripped[:-len(unit)]
    return text
