"""pair: an ordered pair of real numbers, such as the point where a root locus crosses the
imaginary axis, (K_cr, ω_cr).

Written ``(55/4, sqrt(5))`` or ``55/4, sqrt(5)`` (``;`` between them in Portuguese). Each
number is compared with the tolerance, in order: the two swapped is ``swapped``, one of them
right ``one-right`` (partial credit ``one``, default 0.5). Asked in Moodle as two NUMERICAL
fields; in a notebook a tuple ``(13.75, 2.24)`` will do.
"""

from __future__ import annotations

from grader import parse as P
from grader.answers import asking
from grader.answers.base import Unreadable, ok, wrong
from grader.answers.number import NumbersOnly, num_equal, num_exact, to_num
from grader.answers.reading import human
from grader.pyvalues import separator
from grader.spec import NUMERIC_KEYS, Schema

__all__ = ["Pair"]


class Pair(NumbersOnly):
    name = "pair"
    schema = Schema(keys=NUMERIC_KEYS, partial={"one": 0.5, "approximate": 0.0})
    notes = ("swapped", "one-right", "not-exact")
    spread = True
    what = "a pair of numbers"

    def numbers_in(self, text, names, aliases, lang):
        items = P.parse_list(text, names=names, aliases=aliases, lang=lang, imaginary=False)
        if len(items) != 2:
            raise Unreadable("not-a-pair", count=len(items))
        return tuple(to_num(e) for e in items)

    def judge(self, value, target, p):
        first, second = (num_equal(v, t, p) for v, t in zip(value, target))
        if first and second:
            if all(num_exact(v, t) for v, t in zip(value, target)):
                return ok()
            if p.exact:
                return wrong("not-exact", "not-exact", p.weight("approximate"))
            return ok("correct-exact", exact="{exact}")
        if num_equal(value[0], target[1], p) and num_equal(value[1], target[0], p):
            return wrong("swapped", "swapped")
        if first or second:
            return wrong("one-right", "one-right", p.weight("one"),
                         which=("text", "first" if first else "second"))
        return wrong()

    def show(self, value, p, lang):
        return "(" + separator(lang).join(human(v.expr, lang) for v in value) + ")"

    def numbers(self, spec):
        return P.parse_list(str(spec.get("expected")), names=None, imaginary=False)

    def moodle(self, spec, lang):
        first, second = self.numbers(spec)
        return asking.Asked(("(", *asking.numerical(spec, first), separator(lang),
                             *asking.numerical(spec, second), ") ",
                             asking.number_hint(spec, lang)), True)

