"""integer: a whole number (a count of roots, a system type, an order), compared exactly.

``2.0``, ``4/2`` and ``sqrt(9)`` are 2; ``2.5`` is ``not-integer``. Asked in Moodle as a
NUMERICAL field with no tolerance; in a notebook as a plain number.
"""

from __future__ import annotations

from grader.answers.base import SpecValue, ok, wrong
from grader.answers.number import Number
from grader.answers.functions import exact_zero
from grader.spec import NUMERIC_KEYS, TEXT_OR_INTEGER, Schema

__all__ = ["Integer"]


class Integer(Number):
    name = "integer"
    schema = Schema(expected=TEXT_OR_INTEGER, keys=NUMERIC_KEYS)
    notes = ("not-integer", "wrong-sign")
    integral = True
    asks_precision = False  # a count: 2.0 roots is 2

    def expected_value(self, raw, p):
        value = super().expected_value(raw, p)
        if value.inf or not value.expr.is_Integer:
            raise SpecValue("not an integer")
        return value

    def judge(self, value, target, p):
        if value.inf or not value.expr.is_Integer:
            if not value.inf and exact_zero(value.expr - target.expr):
                return ok()  # an integer written another way, exactly (sqrt(9), 4/2)
            return wrong("not-integer", "not-integer")
        if value.expr == target.expr:
            return ok()
        if value.expr == -target.expr:
            return wrong("wrong-sign", "wrong-sign")
        return wrong()
