"""The verdict on one answer, in the order grader.compare describes: read (a text that cannot
be read is ``unparsable``), compare with the expected value, else with the known mistakes,
else the type's own diagnosis; and the preview of a web page, which stops after reading.

    validate_spec(spec)                     # structure, against the registered types' schemas
    prepare(spec) -> Prepared               # validated, values read (cached)
    grade(spec, text, lang) -> Verdict
    classify(spec, text, lang) -> (correct, note)
    preview(spec, text, lang) -> Preview    # what was understood, without grading
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass

from grader import messages as M
from grader import parse as P
from grader.answers.base import Mistake, Prepared, SpecValue, Unreadable
from grader.answers.reading import human, usual_aliases
from grader.answers.registry import SCHEMAS, TYPES
from grader.parse.student import prepare as student_text
from grader.spec import SpecError, Verdict, validate

__all__ = ["validate_spec", "prepare", "grade", "classify", "preview", "Preview"]


def validate_spec(spec) -> None:
    """Check the structure of an answer spec (no value is read); raise SpecError."""
    validate(spec, SCHEMAS)


def prepare(spec: dict) -> Prepared:
    """Validate a spec and read its values (cached by the spec's canonical JSON)."""
    validate_spec(spec)
    try:
        key = json.dumps(spec, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise SpecError(f"answer spec is not plain JSON data: {exc}") from None
    return _prepare_cached(key)


@functools.lru_cache(maxsize=2048)
def _prepare_cached(key: str) -> Prepared:
    spec = json.loads(key)
    kind = TYPES[spec["type"]]
    p = Prepared.of(spec, kind)
    kind.setup(p)
    p.expected = _instructor(kind, spec["expected"], p, "expected")
    for i, m in enumerate(spec.get("mistakes", [])):
        note = m.get("note") or f"mistake:{m['id']}"
        if not note.startswith("mistake:"):
            note = "mistake:" + note
        value = _instructor(kind, m["expected"], p, f"mistakes[{i}].expected")
        p.mistakes.append(Mistake(value, note, float(m.get("score", 0.0)), m.get("feedback")))
    kind.finish(p)
    if p.names:  # the usual spellings of the names (issue 11), the spec's aliases first
        p.aliases = {**usual_aliases(p.names, p.aliases, bool(spec.get("case_sensitive"))),
                     **p.aliases}
    return p


def _instructor(kind, raw, p, label):
    try:
        return kind.expected_value(raw, p)
    except P.ParseError as exc:
        where = f"answer spec {p.id!r}: " if p.id else "answer spec: "
        raise SpecError(f"{where}{label} {raw!r} cannot be read: {exc}") from None
    except (Unreadable, SpecValue) as exc:
        where = f"answer spec {p.id!r}: " if p.id else "answer spec: "
        detail = exc.message_in("en", kind.texts) if isinstance(exc, Unreadable) else str(exc)
        raise SpecError(f"{where}{label} {raw!r}: {detail}") from None


def _render(message: list, lang: str, p: Prepared) -> str:
    """An outcome's messages in ``lang``: a parameter ``("value", expr)`` is shown as a value,
    ``("text", key)`` is the type's text ``key``, ``"{exact}"`` the exact expected value."""
    texts = p.kind.texts
    parts = []
    for key, params in message:
        filled = {}
        for name, value in params.items():
            if isinstance(value, tuple) and len(value) == 2 and value[0] == "text":
                filled[name] = texts.text(value[1], lang)
            elif isinstance(value, tuple) and len(value) == 2 and value[0] == "value":
                filled[name] = human(value[1], lang)
            elif value == "{exact}":
                filled[name] = p.kind.show(p.expected, p, lang)
            else:
                filled[name] = value
        parts.append(texts.text(key, lang, **filled))
    return " ".join(parts)


def _read(p: Prepared, text: str, lang: str):
    """(value, None), or (None, the ParseError or Unreadable of a text that cannot be read)."""
    try:
        text, _remarks = student_text(text, lang, p.kind.name, p.variable)
        return p.kind.read(text, p, lang), None
    except (P.ParseError, Unreadable) as exc:
        return None, exc


def _unreadable(p: Prepared, error, lang: str) -> str:
    detail = error.message_in(lang, p.kind.texts) if isinstance(error, Unreadable) else \
        error.message_in(lang)
    return M.text("unparsable", lang, detail=detail)


def _decide(p: Prepared, text: str, lang: str):
    """What `grade` decides, without its texts: (error, value, outcome, mistake). `error` is
    the ParseError or Unreadable of a text that cannot be read (the rest None); `mistake` the
    known mistake the answer matches when it is not correct (else None)."""
    kind = p.kind
    value, error = _read(p, text, lang)
    if error is not None:
        return error, None, None, None
    outcome = kind.judge(value, p.expected, p)
    if not outcome.correct:
        for mistake in p.mistakes:
            if kind.judge(value, mistake.value, p).correct:
                return None, value, outcome, mistake
    return None, value, outcome, None


def grade(spec: dict, text: str, lang: str) -> Verdict:
    p = prepare(spec)
    error, value, outcome, mistake = _decide(p, text, lang)
    if error is not None:
        return Verdict(False, 0.0, _unreadable(p, error, lang), _error_note(error), "")
    understood = _understood(p, value, text, lang)
    if mistake is not None:
        feedback = M.pick(mistake.feedback, lang) or M.text("mistake", lang)
        return Verdict(False, _clip(mistake.score), feedback, mistake.note, understood)
    return Verdict(bool(outcome.correct), _clip(outcome.score), _render(outcome.message, lang, p),
                   outcome.note, understood)


def classify(spec: dict, text: str, lang: str = "en") -> tuple[bool, str]:
    """(correct, note) of ``grade(spec, text, lang)``, without building its feedback texts
    (for a caller that only sorts answers: which known mistakes the grader tells apart)."""
    error, _value, outcome, mistake = _decide(prepare(spec), text, lang)
    if error is not None:
        return False, _error_note(error)
    if mistake is not None:
        return False, mistake.note
    return bool(outcome.correct), outcome.note


@dataclass(frozen=True)
class Preview:
    """What a web page echoes while the student types: ``readable``, and either what was
    understood (``"Understood: K ∈ (7.5, ∞)"``) or why the text cannot be read (``message``,
    the feedback an ``unparsable`` verdict would give). Nothing is graded."""

    readable: bool
    understood: str
    message: str


def preview(spec: dict, text: str, lang: str = "en") -> Preview:
    """The grader's echo of ``text`` for ``spec``, without grading (as ``evaluate``, run it in
    a bounded worker for untrusted input: ``grader.sandbox.run_bounded``)."""
    lang = M.norm_lang(lang)
    p = prepare(spec)
    value, error = _read(p, text, lang)
    if error is not None:
        return Preview(False, "", _unreadable(p, error, lang))
    return Preview(True, _understood(p, value, text, lang), "")


def _error_note(error) -> str:
    """``ambiguous`` for a text with two readings (the student is asked for one), else
    ``unparsable``."""
    return "ambiguous" if getattr(error, "note", None) == "ambiguous" else "unparsable"


def _understood(p: Prepared, value, text: str, lang: str) -> str:
    """The echo of what was read; a remark dropped from the answer is shown as ignored."""
    understood = M.text("understood", lang, value=p.kind.show(value, p, lang))
    try:
        _text, remarks = student_text(text, lang, p.kind.name, p.variable)
    except P.ParseError:
        remarks = []
    if remarks:
        understood += " " + M.text("ignored", lang, text="; ".join(remarks)[:80])
    return understood


def _clip(score: float) -> float:
    return round(min(1.0, max(0.0, float(score))), 4)
