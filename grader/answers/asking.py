"""How an answer is asked in a medium that has fields of its own (Moodle's Cloze questions).

An answer type's ``moodle(spec, lang)`` returns an :class:`Asked`: the parts of the answer's
line in the question, in order — plain text, inline math, and fields. One answer may need
several fields (a stability range as its bounds, named gains as one number each); the type's
``from_fields(spec, responses, lang)`` turns the fields' responses, in the same order, back
into ONE answer text for ``grader grade`` to regrade. A field says what Moodle can grade by
itself (its right answers and the known wrong ones with their feedback, already in ``lang``);
``Asked.faithful`` says whether Moodle's grading of the fields is the grader's. The renderer
(exgen.render.moodle) only writes the parts in Cloze syntax.

A numeric field's tolerance is :func:`tolerance`: ``max(rtol·|x|, atol)``, or, when the spec
states a precision of n significant figures, half a unit of the n-th (``grader.spec``:
``precision``, ``unit``).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from grader import messages as M
from grader.spec import DEFAULT_PRECISION, precision_tolerance

__all__ = ["Asked", "Math", "Numerical", "ShortAnswer", "MultiChoice", "tolerance",
           "as_text", "numerical", "text_field", "mistake_texts", "stated_precision",
           "precision_hint"]


@dataclass(frozen=True)
class Math:
    """Inline math in the answer's line (``K``, ``K_P``)."""
    tex: str


@dataclass(frozen=True)
class Numerical:
    """A number within ``tolerance`` of ``value``; ``wrong``: (value, tolerance, feedback)."""
    value: float
    tolerance: float
    wrong: tuple[tuple[float, float, str], ...] = ()


@dataclass(frozen=True)
class ShortAnswer:
    """A text equal to one of ``right``; ``wrong``: (text, feedback)."""
    right: tuple[str, ...]
    wrong: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class MultiChoice:
    """One of ``options``: (text, right, feedback)."""
    options: tuple[tuple[str, bool, str], ...]


Field = Numerical | ShortAnswer | MultiChoice


@dataclass(frozen=True)
class Asked:
    """The answer's line: ``parts`` are str (plain text), Math and fields, in order."""
    parts: tuple
    faithful: bool

    @property
    def fields(self) -> tuple:
        return tuple(p for p in self.parts if isinstance(p, (Numerical, ShortAnswer, MultiChoice)))


def stated_precision(spec: dict) -> int | None:
    """The significant figures a spec asks for (``precision``; ``true`` is the default 3)."""
    precision = spec.get("precision")
    return DEFAULT_PRECISION if precision is True else precision


def tolerance(spec: dict, x: float, integer: bool = False) -> float:
    """The absolute tolerance of a numeric field at ``x``."""
    if integer:
        return 0.0
    atol = float(spec.get("atol", 1e-9))
    rtol = float(spec.get("rtol", 1e-3))
    digits = stated_precision(spec)
    if digits is None and "rtol" not in spec:
        digits = DEFAULT_PRECISION  # every numeric answer has a precision (issue 11)
    if digits is not None:
        return max(precision_tolerance(x, digits, atol), rtol * abs(x) if "rtol" in spec else 0)
    return max(rtol * abs(x), atol)


def _float(x) -> float:
    return float(sympy.N(x, 17))


def numerical(spec: dict, value, integer: bool = False, mistakes=(), lang: str | None = None) -> tuple:
    """The parts of one numeric field for the exact ``value`` (and its unit, if the spec has
    one). ``mistakes``: (exact value, feedback); those Moodle could not tell from the right
    answer (within twice its tolerance) are left out. With ``lang``, the precision wanted is
    written after the field ("(3 significant figures)") unless the spec sets its own rtol."""
    x = _float(value)
    tol = tolerance(spec, x, integer)
    wrong = []
    for w_value, feedback in mistakes:
        w = _float(w_value)
        if abs(w - x) > 2 * tol:
            wrong.append((w, tolerance(spec, w, integer), feedback))
    field = Numerical(x, tol, tuple(wrong))
    unit = spec.get("unit")
    parts = (field, f" {unit}") if unit else (field,)
    if lang is not None and not integer and "rtol" not in spec:  # the prompt says it
        parts += (" " + precision_hint(spec, lang),)
    return parts


def precision_hint(spec: dict, lang: str) -> str:
    """How a numeric prompt states the precision it wants: "(3 significant figures)"."""
    digits = stated_precision(spec) or DEFAULT_PRECISION
    return M.catalogue(M.SHARED).text("precision-hint", lang, digits=digits)


def mistake_texts(spec: dict, lang: str) -> list[tuple[str, str]]:
    """The known wrong answers written as text, with their feedback in ``lang``."""
    out = []
    for m in spec.get("mistakes", ()) or ():
        if isinstance(m.get("expected"), str):
            out.append((m["expected"], M.pick(m.get("feedback"), lang, "")))
    return out


def as_text(spec: dict, lang: str) -> Asked:
    """One text field with the exact answer: Moodle compares strings, so the grader's
    grading is not Moodle's (the default of a type)."""
    expected = spec.get("expected")
    text = expected if isinstance(expected, str) else str(expected)
    return Asked((text_field((text,), mistake_texts(spec, lang)),), False)


def text_field(right, mistakes=()) -> ShortAnswer:
    """A text field: ``right`` answers, and the ``mistakes`` (text, feedback) that are not."""
    return ShortAnswer(tuple(right), tuple((w, fb) for w, fb in mistakes if w not in right))
