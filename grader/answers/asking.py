"""How an answer is asked in a medium that has fields of its own (Moodle's Cloze questions).

An answer type's ``moodle(spec, lang)`` returns an :class:`Asked`: the parts of the answer's
line in the question, in order — plain text, inline math, and fields. One answer may need
several fields (an interval as its brackets and bounds, named gains as one number each, a
polynomial as its coefficients). A field says what Moodle can grade by
itself (its right answers and the known wrong ones with their feedback, already in ``lang``);
``Asked.faithful`` says whether Moodle's grading of the fields is the grader's. The renderer
(exgen.render.moodle) only writes the parts in Cloze syntax.

Each field also carries ``regrade``: the answer spec that ``grader grade`` applies to that
field's response alone, when it regrades a Moodle quiz (the variant key keeps them): a number
field is regraded as a number of the same precision, a choice as a choice among the texts
Moodle shows, and a field left for the regrade (``for_regrade``: no faithful decomposition of
the answer exists, Moodle compares strings) by the question's own spec.

A numeric field's tolerance is :func:`tolerance`: half a unit of the n-th significant figure
of the value, n the spec's precision (3 by default), or ``rtol·|x|`` when the spec sets a larger
one (``grader.spec``: ``precision``, ``unit``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from grader import messages as M
from grader.spec import DEFAULT_PRECISION, precision_tolerance

__all__ = ["Asked", "Math", "Numerical", "ShortAnswer", "MultiChoice", "tolerance",
           "as_text", "for_regrade", "numerical", "number_spec", "number_hint", "text_field",
           "choice_field", "infinity_field", "exact_coefficients", "polynomial_parts",
           "INFINITY_WORDS", "mistake_texts", "stated_precision", "digits"]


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
    regrade: dict = field(default_factory=dict, compare=False)


@dataclass(frozen=True)
class ShortAnswer:
    """A text equal to one of ``right``; ``wrong``: (text, feedback). ``for_regrade``: Moodle's
    string comparison is not the grader's (the prompt says the regrade decides)."""
    right: tuple[str, ...]
    wrong: tuple[tuple[str, str], ...] = ()
    regrade: dict = field(default_factory=dict, compare=False)
    for_regrade: bool = False


@dataclass(frozen=True)
class MultiChoice:
    """One of ``options``: (text, right, feedback); ``vertical``: radio buttons (the options
    hold math, which MathJax does not render in a drop-down) rather than a drop-down."""
    options: tuple[tuple[str, bool, str], ...]
    regrade: dict = field(default_factory=dict, compare=False)
    vertical: bool = True


Field = Numerical | ShortAnswer | MultiChoice


@dataclass(frozen=True)
class Asked:
    """The answer's line: ``parts`` are str (plain text), Math and fields, in order."""
    parts: tuple
    faithful: bool

    @property
    def fields(self) -> tuple:
        return tuple(p for p in self.parts if isinstance(p, (Numerical, ShortAnswer, MultiChoice)))


def digits(spec: dict) -> int:
    """The significant figures a numeric field of ``spec`` asks for (3 unless stated)."""
    return stated_precision(spec) or DEFAULT_PRECISION


def stated_precision(spec: dict) -> int | None:
    """The significant figures a spec asks for (``precision``; ``true`` is the default 3)."""
    precision = spec.get("precision")
    return DEFAULT_PRECISION if precision is True else precision


def tolerance(spec: dict, x: float, integer: bool = False) -> float:
    """The absolute tolerance of a numeric field at ``x``: what the grader's precision rule
    (grader.answers.rounding) accepts of a decimal typed with the precision asked, half a unit
    of its last significant figure, or the spec's ``rtol`` when that is larger."""
    if integer:
        return 0.0
    atol = float(spec.get("atol", 1e-9))
    tol = precision_tolerance(x, digits(spec), atol)  # every numeric answer has one (issue 11)
    return max(tol, float(spec["rtol"]) * abs(x)) if "rtol" in spec else tol


def _float(x) -> float:
    return float(sympy.N(x, 17))


_NUMBER_SETTINGS = ("precision", "rtol", "atol", "unit")


def number_spec(spec: dict, value, integer: bool = False, mistakes=()) -> dict:
    """The spec that regrades one number of ``spec`` (its precision, tolerances and unit) whose
    exact value is ``value``; ``mistakes``: (exact value, the key's mistake entry)."""
    sub = {k: spec[k] for k in _NUMBER_SETTINGS if k in spec}
    sub.update(type="integer" if integer else "number", expected=sympy.sstr(value))
    if mistakes:
        sub["mistakes"] = [{**m, "expected": sympy.sstr(w)} for w, m in mistakes]
    return sub


def numerical(spec: dict, value, integer: bool = False, mistakes=(), lang: str | None = None) -> tuple:
    """The parts of one numeric field for the exact ``value`` (and its unit, if the spec has
    one). ``mistakes``: (exact value, the key's mistake entry); those Moodle could not
    tell from the right answer (within twice its tolerance) are left out. With ``lang``, the
    prompt after the field says what to type: an integer, or a decimal number and the
    precision wanted ("(a decimal number, 3 significant figures)")."""
    x = _float(value)
    tol = tolerance(spec, x, integer)
    wrong, kept = [], []
    for w_value, mistake in mistakes:
        w = _float(w_value)
        if abs(w - x) > 2 * tol:
            wrong.append((w, tolerance(spec, w, integer),
                          M.pick(mistake.get("feedback"), lang or "en", "")))
            kept.append((w_value, mistake))
    field = Numerical(x, tol, tuple(wrong), number_spec(spec, value, integer, kept))
    unit = spec.get("unit")
    parts = (field, f" {unit}") if unit else (field,)
    if lang is not None:  # the prompt says what to type
        parts += (" " + number_hint(spec, lang, integer),)
    return parts


def _power(var: str, k: int) -> str:
    return "" if k == 0 else var if k == 1 else f"{var}^{{{k}}}"


def exact_coefficients(expr, var: str):
    """The coefficients of ``expr`` as a polynomial in ``var``, highest power first, when
    each is a real number; None when one holds another name (no faithful numeric field)."""
    poly = sympy.Poly(expr, sympy.Symbol(var))
    coeffs = poly.all_coeffs()
    if not all(c.is_number and c.is_real for c in coeffs):
        return None
    return coeffs


def polynomial_parts(spec: dict, coeffs, var: str, lead_given: bool = False) -> list:
    """A polynomial with the exact ``coeffs`` (highest power first) as one number field per
    coefficient, each followed by its power of ``var``; ``lead_given``: the leading
    coefficient is 1 and written, not asked."""
    degree = len(coeffs) - 1
    parts: list = []
    for k, c in zip(range(degree, -1, -1), coeffs):
        if k == degree and lead_given:
            parts.append(Math(_power(var, k) or "1"))
            continue
        if parts:
            parts.append(" + ")
        parts += [*numerical(spec, c), *((Math(_power(var, k)),) if k else ())]
    return parts


INFINITY_WORDS = ("oo", "inf", "∞", "infinity", "infinito")


def infinity_field(value, spec: dict | None = None) -> ShortAnswer:
    """An infinite value (``oo`` or ``-oo``) as Moodle can check it: a text field that takes
    each way the grader reads it (``oo``, ``∞``, ``inf``, ``+oo``…), regraded as that number."""
    sign = "-" if value == -sympy.oo else ""
    words = [sign + w for w in INFINITY_WORDS] + ([f"+{w}" for w in INFINITY_WORDS] if not sign else [])
    regrade = {k: spec[k] for k in _NUMBER_SETTINGS if k in (spec or {})}
    regrade.update(type="number", expected=sign + "oo")
    return ShortAnswer(tuple(words), (), regrade)


def number_hint(spec: dict, lang: str, integer: bool = False) -> str:
    """What a numeric field asks for: an integer, or a decimal number (Moodle reads ``15/2``
    as 15 with a unit) with the precision of the grader's rule."""
    shared = M.catalogue(M.SHARED)
    if integer:
        return shared.text("moodle-integer-hint", lang)
    return shared.text("moodle-decimal-hint", lang, digits=digits(spec))


def mistake_texts(spec: dict, lang: str) -> list[tuple[str, str]]:
    """The known wrong answers written as text, with their feedback in ``lang``."""
    out = []
    for m in spec.get("mistakes", ()) or ():
        if isinstance(m.get("expected"), str):
            out.append((m["expected"], M.pick(m.get("feedback"), lang, "")))
    return out


def as_text(spec: dict, lang: str) -> Asked:
    """One text field left for the regrade, with the exact answer: Moodle compares strings,
    so the grader's grading is not Moodle's (the default of a type). The prompt says so."""
    expected = spec.get("expected")
    text = expected if isinstance(expected, str) else str(expected)
    return for_regrade(spec, text, lang)


def for_regrade(spec: dict, text: str, lang: str) -> Asked:
    """The answer as one text field that ``grader grade`` regrades with ``spec``; ``text`` is
    the right answer Moodle compares with, as the student would type it."""
    hint = " " + M.catalogue(M.SHARED).text("moodle-regrade-hint", lang)
    field = text_field((text,), mistake_texts(spec, lang), regrade=spec, for_regrade=True)
    return Asked((field, hint), False)


def text_field(right, mistakes=(), regrade: dict | None = None,
               for_regrade: bool = False) -> ShortAnswer:
    """A text field: ``right`` answers, and the ``mistakes`` (text, feedback) that are not."""
    return ShortAnswer(tuple(right), tuple((w, fb) for w, fb in mistakes if w not in right),
                       regrade or {}, for_regrade)


def choice_field(options, lang: str, vertical: bool = True) -> MultiChoice:
    """A choice among ``options`` (text shown in ``lang``, right, feedback), regraded as a
    choice among the same texts."""
    ids = [f"o{i}" for i in range(1, len(options) + 1)]
    right = next(oid for oid, (_t, ok, _f) in zip(ids, options) if ok)
    regrade = {"type": "choice", "expected": right,
               "options": [{"id": oid, "label": {lang: text}} for oid, (text, _o, _f)
                           in zip(ids, options)]}
    return MultiChoice(tuple(options), regrade, vertical)
