"""set: a subset of the real line in one variable (default K): the stability-range type.

Read from intervals, inequalities and unions (``]7,5; +∞[``, ``K > 7.5``, ``(0, 1) U (1, oo)``)
into canonical disjoint intervals; endpoints compared with the tolerance, endpoint types
exactly, with a note for each way to be almost right (a closed endpoint, a missing bound, a
missing excluded point, a missing part). Asked in Moodle as the bounds of each interval (a
NUMERICAL field each; an infinite bound a text field accepting ``oo``, ``inf``, ``∞``), which
grade the answer faithfully when every endpoint is open.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

import grader.answers.rounding as R
from grader import parse as P
from grader.answers import asking
from grader.answers.base import AnswerType, Outcome, Unreadable, ok, wrong
from grader.answers.functions import exact_zero
from grader.answers.numeric import NotFinite, value_at
from grader import pyvalues
from grader.pyvalues import separator
from grader.answers.reading import human, spec_names
from grader.spec import NUMERIC_KEYS, Schema

__all__ = ["Set", "SetValue", "End"]

INFINITY_WORDS = asking.INFINITY_WORDS
_EMPTY_FIELD = ("EmptySet", "{}", "∅")


@dataclass(frozen=True)
class End:
    expr: object
    x: float  # math.inf / -math.inf for the infinities
    closed: bool


@dataclass(frozen=True)
class SetValue:
    raw: object  # the RealSet from grader.parse (for display)
    spans: tuple  # ((End lo, End hi), ...)


def _end(expr, closed) -> End:
    if expr is sp.S.Infinity:
        return End(expr, math.inf, False)
    if expr is sp.S.NegativeInfinity:
        return End(expr, -math.inf, False)
    z = value_at(expr, {})
    return End(expr, z.real, bool(closed))


def _to_set(realset) -> SetValue:
    spans = []
    for span in realset:
        spans.append((_end(span.lo, span.lo_closed), _end(span.hi, span.hi_closed)))
    return SetValue(realset, tuple(spans))


class Set(AnswerType):
    name = "set"
    schema = Schema(keys=NUMERIC_KEYS,
                    partial={"bounds": 0.5, "endpoints": 0.5, "excluded": 0.5, "parts": 0.5})
    notes = ("endpoint-closed", "endpoint-open", "missing-lower-bound", "missing-upper-bound",
             "extra-bound", "wrong-endpoint", "missing-excluded-point", "extra-excluded-point",
             "union-missing-part", "extra-part", "not-a-range", "not-exact")
    default_variable = "K"
    spread = True
    asks_precision = True

    def expected_value(self, raw, p):
        names = spec_names(p) or {p.variable}
        return _to_set(P.parse_set(str(raw), variable=p.variable, names=names,
                                   aliases=p.aliases or None, lang="en"))

    def finish(self, p):
        p.names = frozenset(spec_names(p) or {p.variable})

    def read(self, text, p, lang):
        realset = P.parse_set(text, variable=p.variable, names=p.names, aliases=p.aliases, lang=lang)
        try:
            return _to_set(realset)
        except NotFinite:  # an end too large for a float (K > 10^400)
            raise Unreadable("endpoint-not-real") from None

    def _same_x(self, a: End, b: End, p) -> bool:
        if math.isinf(a.x) or math.isinf(b.x):
            return a.x == b.x
        # issue 11: the rule of every number (grader.answers.rounding); an endpoint's digits
        # are read from its exact value
        return R.match(a.expr, complex(a.x), R.digits_of_value(a.expr), b.expr, complex(b.x),
                       R.digits_of_value(b.expr), p) in ("exact", "close")

    def _same_end(self, a: End, b: End, p) -> bool:
        return self._same_x(a, b, p) and a.closed == b.closed

    def _same_span(self, s, e, p, types=True) -> bool:
        same = self._same_end if types else self._same_x
        return same(s[0], e[0], p) and same(s[1], e[1], p)

    def judge(self, value, target, p):
        S, E = value.spans, target.spans
        if not E or not S:
            return ok() if not E and not S else wrong()
        if all(self._is_point(s) for s in S) and not all(self._is_point(e) for e in E):
            return wrong("not-a-range", "not-a-range")
        if len(S) == len(E) and all(self._same_span(s, e, p, types=False) for s, e in zip(S, E)):
            for s, e in zip(S, E):
                for a, b in ((s[0], e[0]), (s[1], e[1])):
                    if a.closed != b.closed:
                        key = "endpoint-closed" if a.closed else "endpoint-open"
                        return wrong(key, key, p.weight("endpoints"), value=("value", a.expr))
            exact = all(a.expr == b.expr or (not math.isinf(a.x) and exact_zero(a.expr - b.expr))
                        for s, e in zip(S, E) for a, b in zip(s, e))
            if exact:
                return ok()
            if p.exact:
                return wrong("not-exact", "not-exact")
            return ok("correct-exact", exact="{exact}")
        merged_e = self._merge_points(E)
        merged_s = self._merge_points(S)
        if len(merged_e) < len(E) and len(S) == len(merged_e) and all(
                self._same_span(s, e, p) for s, e in zip(S, merged_e)):
            return wrong("missing-excluded-point", "missing-excluded-point",
                         p.weight("excluded"))
        if len(merged_s) < len(S) and len(merged_s) == len(E) and all(
                self._same_span(s, e, p) for s, e in zip(merged_s, E)):
            return wrong("extra-excluded-point", "extra-excluded-point")
        matched_s = [any(self._same_span(s, e, p) for e in E) for s in S]
        matched_e = [any(self._same_span(s, e, p) for s in S) for e in E]
        if all(matched_s) and len(S) < len(E):
            return wrong("union-missing-part", "union-missing-part",
                         p.weight("parts") * len(S) / len(E))
        if all(matched_e) and len(S) > len(E):
            return wrong("extra-part", "extra-part")
        if len(S) == len(E):
            differing = [(s, e) for s, e in zip(S, E) if not self._same_span(s, e, p)]
            if len(differing) == 1:
                return self._bounds(*differing[0], p)
        return wrong()

    @staticmethod
    def _is_point(span) -> bool:
        return span[0].closed and span[1].closed and span[0].x == span[1].x

    @staticmethod
    def _merge_points(spans):
        """Join parts that touch at one excluded point: (0, 1) U (1, oo) -> (0, oo)."""
        out = []
        for lo, hi in spans:
            if out and out[-1][1].x == lo.x and not math.isinf(lo.x):
                out[-1] = (out[-1][0], hi)
            else:
                out.append((lo, hi))
        return tuple(out)

    def _bounds(self, s, e, p) -> Outcome:
        """One interval against one: which bound is right, which is missing or wrong."""
        lo_ok, hi_ok = self._same_x(s[0], e[0], p), self._same_x(s[1], e[1], p)
        if lo_ok == hi_ok:  # both wrong (both right is handled by the caller)
            return wrong()
        right, wrong_side = (0, 1) if lo_ok else (1, 0)
        good = s[right]
        good_is_finite = not math.isinf(good.x)
        score = p.weight("bounds") if good_is_finite and good.closed == e[right].closed else 0.0
        mine, theirs = s[wrong_side], e[wrong_side]
        side_key = "upper" if wrong_side == 1 else "lower"
        if math.isinf(mine.x) and not math.isinf(theirs.x):
            key = f"missing-{side_key}-bound"
            if not good_is_finite:  # "R" for (7.5, oo): no bound of it is right
                return wrong(key, f"{key}-only")
            return wrong(key, key, score)
        if not math.isinf(mine.x) and math.isinf(theirs.x):
            return wrong("extra-bound", "extra-bound", score, value=("value", mine.expr))
        if good_is_finite:
            return wrong("wrong-endpoint", "wrong-endpoint", score,
                         side=("text", "side-lower" if right == 0 else "side-upper"),
                         other=("text", f"side-{side_key}"))
        return wrong("wrong-endpoint", "wrong")

    def show(self, value, p, lang):
        return human(value.raw, lang, variable=p.variable)

    def numbers(self, spec):
        realset = P.parse_set(str(spec.get("expected")), variable=spec.get("variable", "K"),
                              names=None)
        return [end for span in realset for end in (span.lo, span.hi) if end.is_finite]

    def python_text(self, value, lang):
        value = pyvalues.scalar(value)
        if isinstance(value, (set, frozenset)):  # a Python set is a set of points here
            items = sorted(value, key=repr)[:1000]
            return "{" + separator(lang).join(pyvalues.text_of(x, lang) for x in items) + "}"
        return pyvalues.text_of(value, lang)

    # --- Moodle: each interval as its brackets and bounds, one field each --------------------

    def moodle(self, spec, lang):
        """Per interval: its opening bracket (open or closed), its lower and upper bounds (a
        number, or an infinity typed as the grader reads it) and its closing bracket."""
        expected = spec.get("expected")
        if not isinstance(expected, str):
            return asking.as_text(spec, lang)
        spans = list(P.parse_set(expected, variable=spec.get("variable")))
        if not spans:
            return asking.for_regrade(spec, _EMPTY_FIELD[0], lang)
        var = spec.get("variable") or "K"
        parts: list = [asking.Math(var), " ∈ "]
        for i, span in enumerate(spans):
            if i:
                parts.append(" ∪ ")
            parts += [self._bracket("(", "[", span.lo_closed, lang), *self._bound(spec, span.lo),
                      ", ", *self._bound(spec, span.hi), self._bracket(")", "]", span.hi_closed, lang)]
        parts.append(" " + self.texts.text("moodle-hint", lang, digits=asking.digits(spec)))
        return asking.Asked(tuple(parts), True)

    def _bracket(self, open_mark: str, closed_mark: str, closed: bool, lang: str):
        """An interval's bracket in a drop-down (plain text, no math): "( open" or "[ closed",
        regraded as the choice of the word."""
        texts = {kind: f"{mark} {self.texts.text(kind, lang)}"
                 for kind, mark in (("open", open_mark), ("closed", closed_mark))}
        regrade = {"type": "choice", "expected": "closed" if closed else "open",
                   "options": [{"id": kind, "label": {lang: text}} for kind, text in texts.items()]}
        return asking.MultiChoice(((texts["open"], not closed, ""), (texts["closed"], closed, "")),
                                  regrade, vertical=False)

    @staticmethod
    def _bound(spec, value) -> tuple:
        if value in (sp.oo, -sp.oo):
            return (asking.infinity_field(value, spec),)
        return asking.numerical(spec, value)

