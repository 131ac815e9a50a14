"""complex: one complex number (a pole, a root), ``-1 + 2j`` with ``j``, ``i`` or ``I``.

Compared with the tolerance on the modulus of the difference; the conjugate of the expected
value is ``conjugate``. Asked in Moodle as one text field.
"""

from __future__ import annotations

import sympy as sp

from grader.answers import asking
from grader.answers.base import wrong
from grader.answers.number import Num, Number, num_match
from grader.answers.reading import exact_number, semicolon_list

__all__ = ["Complex"]


class Complex(Number):
    name = "complex"
    notes = ("conjugate", "wrong-sign", "not-exact")
    spread = False  # its numbers are a real and an imaginary part, not a range
    imaginary = True

    def _check(self, value, p):
        return value

    def judge(self, value, target, p):
        outcome = super().judge(value, target, p)
        if outcome.correct or outcome.note != "wrong":
            return outcome
        if value.z is not None and target.z is not None and \
                abs(target.z.imag) > p.tolerance(target.z):
            conj = Num(sp.conjugate(value.expr), value.z.conjugate(), 0, None, value.digits)
            if num_match(conj, target, p) is not None:
                return wrong("conjugate", "conjugate")
        return outcome

    def numbers(self, spec):
        z = exact_number(spec.get("expected"), imaginary=True)
        return [sp.re(z), sp.im(z)]

    def moodle(self, spec, lang):
        return asking.as_text(spec, lang)

    def typed_text(self, spec, lang):
        return semicolon_list(spec, lang) or super().typed_text(spec, lang)
