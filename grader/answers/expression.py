"""expression: a formula in the spec's names (``2*zeta*wn - 1``, a gain in terms of K).

``T = ...`` is read as its right side. Compared at deterministic sample points, and exactly
for rational functions (grader.answers.functions); off by a constant factor is
``constant-factor`` (``wrong-sign`` for -1). Asked in Moodle as one text field. Also the base
of the tf and polynomial types: :class:`Expr`.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from grader import parse as P
from grader.answers.base import AnswerType, Outcome, ok, wrong
from grader.answers.functions import compare_functions, ratio_outcome
from grader.answers.rounding import typed_exactly
from grader.answers.reading import (allow_names_from_values, human, parse_trusted, spec_names,
                                   split_lhs)
from grader.spec import Schema

__all__ = ["Expression", "Expr"]


@dataclass(frozen=True)
class Expr:
    expr: object
    lhs: str | None = None
    written: object = None  # tf: the student's form, unevaluated (its common factors)


class Expression(AnswerType):
    name = "expression"
    schema = Schema(partial={"approximate": 0.0})
    notes = ("constant-factor", "wrong-sign", "not-exact")
    complex_variable = False  # the variable is sampled at complex points (s)

    def expected_value(self, raw, p):
        names = spec_names(p)
        expr = parse_trusted(str(raw), None if names is None else frozenset(names),
                             tuple(sorted(p.aliases.items())) if p.aliases else None, True)
        return Expr(expr)

    def finish(self, p):
        allow_names_from_values(p, [p.expected.expr] + [m.value.expr for m in p.mistakes])

    def read(self, text, p, lang):
        lhs, rest = split_lhs(text)
        return Expr(P.parse_expr(rest, names=p.names, aliases=p.aliases, lang=lang), lhs)

    def _complex_syms(self, p):
        return frozenset({p.variable}) if self.complex_variable and p.variable else frozenset()

    def judge(self, value, target, p):
        cmp = compare_functions(value.expr, target.expr, p, self._complex_syms(p))
        if cmp.equal:
            return self._accept(value, target, p, cmp)
        return ratio_outcome(cmp, p)

    def _accept(self, value, target, p, cmp) -> Outcome:
        if cmp.exact:
            return ok()
        if typed_exactly(value.expr) and typed_exactly(target.expr):
            return wrong()  # an exact form is compared exactly: 1297 is a wrong 1296
        if p.exact:
            return wrong("not-exact", "not-exact", p.weight("approximate"))
        return ok("approximate", exact="{exact}")

    def show(self, value, p, lang):
        text = human(value.expr, lang)
        return f"{value.lhs} = {text}" if value.lhs else text

    def coefficients(self, spec):
        return P.parse_expr(str(spec.get("expected")), names=None).atoms(sp.Rational)
