"""assignments: named values, ``K_P = 9, K_D = 2`` (a designed controller's gains).

Each name is compared as a number (with the tolerance) or, when the expected value has names
in it, as an expression; partial credit for each right name. One expected name may be given as
a bare value. Asked in Moodle as one NUMERICAL field per name.
"""

from __future__ import annotations

from dataclasses import dataclass

from grader import parse as P
from grader.answers import asking
from grader.answers.base import AnswerType, Outcome, SpecValue, Unreadable, ok, wrong
from grader.answers.functions import compare_functions, exact_zero
from grader.answers.number import num_equal, to_num
from grader.pyvalues import separator
from grader.answers.reading import exact_number, human, spec_names, symbols_of
from grader.spec import NUMERIC_KEYS, TEXT_OR_NAMES, Schema

__all__ = ["Assignments", "Assign"]


@dataclass(frozen=True)
class Assign:
    values: dict  # name -> SymPy expr, in the order given


class Assignments(AnswerType):
    name = "assignments"
    schema = Schema(expected=TEXT_OR_NAMES, keys=NUMERIC_KEYS, partial={"each": 1.0})
    notes = ("wrong-value", "missing-value", "extra-value", "not-exact")
    spread = True
    asks_precision = True

    def expected_value(self, raw, p):
        if isinstance(raw, str):
            values = P.parse_assignments(raw, names=spec_names(p), aliases=p.aliases or None,
                                         lang="en")
        else:
            values = {k: P.parse_expr(str(v), names=spec_names(p), aliases=p.aliases or None,
                                      lang="en") for k, v in raw.items()}
        if not values:
            raise SpecValue("no names")
        return Assign(dict(values))

    def finish(self, p):
        values = [p.expected.values] + [m.value.values for m in p.mistakes]
        names = symbols_of(values)
        if p.spec.get("names") is not None:
            names |= spec_names(p)
        p.names = frozenset(names)

    def read(self, text, p, lang):
        try:
            values = P.parse_assignments(text, names=p.names, aliases=p.aliases, lang=lang)
        except P.ParseError:
            if len(p.expected.values) != 1 or "=" in text:
                raise
            (only,) = p.expected.values
            values = {only: P.parse_expr(text, names=p.names, aliases=p.aliases, lang=lang)}
        return Assign(dict(values))

    def _same(self, a, b, p) -> bool:
        if not a.free_symbols and not b.free_symbols:
            try:
                return num_equal(to_num(a), to_num(b), p)
            except Unreadable:
                return False
        return compare_functions(a, b, p).equal

    def judge(self, value, target, p):
        got, want = value.values, target.values
        right = [n for n in want if n in got and self._same(got[n], want[n], p)]
        wrong_names = [n for n in want if n in got and n not in right]
        missing = [n for n in want if n not in got]
        extra = [n for n in got if n not in want]
        if not wrong_names and not missing and not extra:
            exact = all(exact_zero(got[n] - want[n]) for n in want)
            if exact or not p.exact:
                return ok()
            return wrong("not-exact", "not-exact")
        score = p.weight("each") * len(right) / (len(want) + len(extra))
        note = "wrong-value" if wrong_names else ("missing-value" if missing else "extra-value")
        message = [("wrong", {})]
        if right:
            message.append(("assign-right", {"names": right}))
        if wrong_names:
            message.append(("assign-wrong", {"names": wrong_names}))
        if missing:
            message.append(("assign-missing", {"names": missing}))
        if extra:
            message.append(("assign-extra", {"names": extra}))
        return Outcome(False, score, note, message)

    def show(self, value, p, lang):
        sep = "; " if lang == "pt" else ", "
        return sep.join(f"{n} = {human(v, lang)}" for n, v in value.values.items())

    def numbers(self, spec):
        expected = spec.get("expected")
        if isinstance(expected, dict):
            return [exact_number(v) for _, v in sorted(expected.items())]
        return []

    # --- Moodle: one field per name, in alphabetical order -----------------------------------

    def moodle(self, spec, lang):
        """One number field per name, in alphabetical order; values that are not numbers
        (symbolic gains) have no faithful field: the whole answer is left for the regrade."""
        expected = spec.get("expected")
        if not isinstance(expected, dict):
            return asking.as_text(spec, lang)
        values = {name: exact_number(str(expected[name]), imaginary=True) for name in expected}
        if not all(v.is_number and v.is_real for v in values.values()):
            text = separator(lang).join(f"{n} = {expected[n]}" for n in sorted(expected))
            return asking.for_regrade(spec, text, lang)
        parts: list = []
        for name in sorted(expected):
            if parts:
                parts.append("; ")
            parts += [asking.Math(name), " = ", *asking.numerical(spec, values[name], lang=lang)]
        return asking.Asked(tuple(parts), True)

