"""The generic filters of a bank (positive, integer, max_denominator, max_abs) on a variant's answers."""

from __future__ import annotations

import sympy

from exgen.bank import Exercise
from exgen.model.errors import UserError
from exgen.sampling.seeds import canonical


def _numbers(answer: dict) -> list:
    """The exact numbers in an answer spec's `expected` (for the generic filters): its answer
    type says which."""
    from grader.answers import TYPES

    kind = TYPES.get(answer.get("type"))
    return kind.numbers(answer) if kind is not None else []


def _symbolic_numbers(answer: dict) -> list:
    """The rational numbers appearing in a symbolic answer (coefficients of a tf, ...)."""
    from grader.answers import TYPES

    kind = TYPES.get(answer.get("type"))
    return sorted(kind.coefficients(answer), key=canonical) if kind is not None else []


def failed_filter(ex: Exercise, variant) -> tuple[str, str] | None:
    """(filter name, detail) of the first generic filter the variant's answers fail, or None."""
    f = ex.generic_filters
    if not f:
        return None
    by_id = {q.id: q for q in variant.questions}
    cache: dict[str, list] = {}

    def nums(q):
        if q.id not in cache:
            cache[q.id] = _numbers(q.answer)
        return cache[q.id]

    for name in ("positive", "integer"):
        for qid in f.get(name, []):
            q = by_id.get(qid)
            if q is None:
                continue
            values = nums(q)
            if not values:
                raise UserError(
                    f"{ex.path}.filters.{name}: question '{qid}' has a {q.answer.get('type')} answer; "
                    "expected a numeric question", ex.spec.locations.get(f"filters.{name}", ex.where))
            for v in values:
                ok = v.is_positive if name == "positive" else v.is_integer
                if not ok:
                    return name, f"{qid} = {canonical(v)}"
    if "max_denominator" in f or "max_abs" in f:
        qmax = f.get("max_denominator")
        amax = f.get("max_abs")
        for q in variant.questions:
            values = nums(q)
            for v in values:
                if amax is not None and v.is_finite and bool(sympy.Abs(v) > amax):
                    return "max_abs", f"{q.id} = {canonical(v)}"
                if qmax is not None:
                    for r in (v.atoms(sympy.Rational) if not v.is_Rational else {v}):
                        if r.q > qmax:
                            return "max_denominator", f"{q.id} = {canonical(v)}"
            if qmax is not None:
                for r in _symbolic_numbers(q.answer):
                    if r.q > qmax:
                        return "max_denominator", f"{q.id} has {canonical(r)}"
    return None
