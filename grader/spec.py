"""The structure of an answer spec, and the verdict on an answer: SpecError, Verdict, Schema.

An answer spec is one question of a key (docs/contracts.md, "Answer specs"). Its structure is
checked here without SymPy and without knowing any answer type by name: the keys every spec
may have are listed here, and each answer type declares a :class:`Schema` (its own keys, the
shape of its expected value, its partial-credit weights, any check across keys), built from
the shapes and key checks below.

    validate(spec, schemas)   # schemas: type name -> Schema, in the registry's order

``grader.validate_spec(spec)`` is ``validate`` over the registered types. The values
themselves (``expected``, the mistakes' ``expected``) are read when the spec is prepared by
``grader.answers``, which raises SpecError if they cannot be read.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Mapping

from grader import messages as M

__all__ = ["SpecError", "Verdict", "timeout_verdict", "Schema", "validate", "fail", "is_number",
           "COMMON_KEYS", "NUMERIC_KEYS", "DEFAULT_PRECISION", "precision_tolerance", "TEXT",
           "TEXT_OR_NUMBER", "TEXT_OR_INTEGER", "TEXT_OR_BOOL", "TEXT_OR_NAMES", "TEXT_OR_ROWS",
           "one_of", "boolean"]


class SpecError(ValueError):
    """An answer spec that cannot be used: the instructor's (or the key generator's) error."""


@dataclass(frozen=True)
class Verdict:
    correct: bool
    score: float
    feedback: str
    note: str
    understood: str

    def to_json(self) -> dict:
        """Exactly the keys of ``grader check --json``."""
        return {"correct": bool(self.correct), "score": float(self.score),
                "feedback": self.feedback, "note": self.note, "understood": self.understood}

    @classmethod
    def from_json(cls, data: dict) -> "Verdict":
        return cls(bool(data["correct"]), float(data["score"]), str(data["feedback"]),
                   str(data["note"]), str(data["understood"]))


def timeout_verdict(lang: str = "en", note: str = "timeout") -> Verdict:
    """The verdict of an answer that could not be graded in time (``note="timeout"``) or whose
    worker died (``note="worker-error"``, out of memory): not a wrong answer."""
    return Verdict(False, 0.0, M.text(note, M.norm_lang(lang)), note, "")


# ------------------------------------------------------------------------------------------
# the vocabulary a type declares its schema with

# A shape check takes a value (the expected value, or a mistake's) and returns what it must be
# ("must be ...") when it does not fit, else None. A key check does the same for a key's value.
Check = Callable[[object], "str | None"]


def is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _plain(value, kind: type) -> bool:
    return isinstance(value, kind) and not isinstance(value, bool)


def TEXT(value):
    """A string in the grader's syntax."""
    if isinstance(value, str):
        return None
    return f"must be a string in the grader's syntax, not {type(value).__name__}"


def TEXT_OR_NUMBER(value):
    """A string, or a finite JSON number."""
    return None if is_number(value) else TEXT(value)


def TEXT_OR_INTEGER(value):
    if isinstance(value, str) or _plain(value, int):
        return None
    return "must be a string (or an integer)"


def TEXT_OR_BOOL(value):
    return None if isinstance(value, (str, bool)) else "must be 'yes' or 'no'"


def TEXT_OR_NAMES(value):
    """A string ``"K_P = 9, K_D = 2"``, or an object name -> value."""
    if isinstance(value, str) or (isinstance(value, dict) and value and all(
            isinstance(k, str) and (isinstance(v, str) or _plain(v, int))
            for k, v in value.items())):
        return None
    return "must be an object name -> value (strings), or a string 'K_P = 9, K_D = 2'"


def TEXT_OR_ROWS(value):
    """A string (rows separated by ``;``), or a list of rows (lists of strings)."""
    if isinstance(value, str) or (isinstance(value, list) and value and all(
            isinstance(row, list) and row and all(isinstance(c, str) or _plain(c, int)
                                                  for c in row) for row in value)):
        return None
    return "must be a list of rows (lists of strings)"


def one_of(*allowed: str) -> Check:
    """A key whose value is one of ``allowed``."""
    def check(value):
        if value in allowed:
            return None
        return f"must be {' or '.join(map(repr, allowed))}, not {value!r}"
    return check


def boolean(value):
    return None if isinstance(value, bool) else "must be true or false"


DEFAULT_PRECISION = 3  # significant figures of ``"precision": true``
_MAX_PRECISION = 15


def _precision(value):
    if value is True or (_plain(value, int) and 1 <= value <= _MAX_PRECISION):
        return None
    return (f"must be a number of significant figures from 1 to {_MAX_PRECISION} "
            f"(or true: {DEFAULT_PRECISION})")


def _unit(value):
    return None if isinstance(value, str) and value.strip() else "must be a unit, e.g. 'rad/s'"


def precision_tolerance(target: complex | float, digits: int, floor: float) -> float:
    """How far a number may be from ``target`` when ``digits`` significant figures are asked
    for: half a unit of the last of them (``floor`` at 0, and never less than ``floor``)."""
    size = abs(target)
    if size == 0 or not math.isfinite(size):
        return floor
    return max(floor, 0.5 * 10.0 ** (math.floor(math.log10(size)) - digits + 1))


# keys every numeric type understands: a stated precision and a unit (docs/contracts.md)
NUMERIC_KEYS: Mapping[str, Check] = {"precision": _precision, "unit": _unit}


@dataclass(frozen=True)
class Schema:
    """What an answer type declares about the structure of its specs.

    ``expected``: the shape of the expected value and of every mistake's; ``keys``: the keys
    only this type reads, each with its check (None: ``check`` looks at it); ``partial``: the
    partial-credit weights it gives, with their defaults (``"partial": false`` sets all to 0);
    ``check(spec)``: what must hold across keys, raising SpecError through :func:`fail`."""

    expected: Check = TEXT
    keys: Mapping[str, Check | None] = field(default_factory=dict)
    partial: Mapping[str, float] = field(default_factory=dict)
    check: Callable[[dict], None] | None = None


# ------------------------------------------------------------------------------------------
# validation

# keys every spec may have
COMMON_KEYS = frozenset({"id", "type", "expected", "mistakes", "partial", "points", "title",
                         "exercise", "aliases", "names", "rtol", "atol", "exact", "variable",
                         "solution", "display", "case_sensitive"})
_MISTAKE_KEYS = ("expected", "note", "id", "feedback", "score")


def fail(spec, message: str):
    """Raise the SpecError ``message``, naming the spec by its id when it has one."""
    where = spec.get("id") if isinstance(spec, dict) else None
    raise SpecError(f"answer spec {where!r}: {message}" if where else f"answer spec: {message}")


def validate(spec, schemas: Mapping[str, Schema]) -> None:
    """Check the structure of an answer spec against its type's schema; raise SpecError with
    one clear line."""
    if not isinstance(spec, dict):
        raise SpecError(f"answer spec must be an object, not {type(spec).__name__}")
    kind = spec.get("type")
    if kind not in schemas:
        fail(spec, f"unknown type {kind!r} (one of {', '.join(schemas)})")
    schema = schemas[kind]
    if "id" in spec and not isinstance(spec["id"], str):
        fail(spec, "'id' must be a string")
    specific = {key for s in schemas.values() for key in s.keys}
    known = COMMON_KEYS | specific
    for key in spec:
        if not isinstance(key, str):
            fail(spec, f"key {key!r} is not a string")
        if key in specific and key not in schema.keys:
            fail(spec, f"key {key!r} does not apply to type {kind!r}")
        if key not in known and not key.startswith(("x-", "_")):
            import difflib

            close = difflib.get_close_matches(key, sorted(known), n=1, cutoff=0.75)
            if close:
                fail(spec, f"unknown key {key!r} (did you mean {close[0]!r}?)")
    if "expected" not in spec:
        fail(spec, "'expected' is missing")
    _check_value(spec, schema, spec["expected"], "expected")
    for key in ("rtol", "atol"):
        if key in spec and (not is_number(spec[key]) or spec[key] < 0):
            fail(spec, f"{key!r} must be a number >= 0, not {spec[key]!r}")
    if "points" in spec and (not is_number(spec["points"]) or spec["points"] < 0):
        fail(spec, f"'points' must be a number >= 0, not {spec['points']!r}")
    if "case_sensitive" in spec and not isinstance(spec["case_sensitive"], bool):
        fail(spec, "'case_sensitive' must be true or false")
    if "exact" in spec and not isinstance(spec["exact"], bool):
        fail(spec, "'exact' must be true or false")
    if "variable" in spec and (not isinstance(spec["variable"], str) or not spec["variable"]):
        fail(spec, "'variable' must be a name")
    if "names" in spec:
        names = spec["names"]
        if not isinstance(names, list) or not all(isinstance(n, str) and n for n in names):
            fail(spec, "'names' must be a list of names")
    if "aliases" in spec:
        aliases = spec["aliases"]
        if not isinstance(aliases, dict) or not all(
                isinstance(k, str) and k and isinstance(v, str) and v for k, v in aliases.items()):
            fail(spec, "'aliases' must be an object alias -> name")
    for key, check in schema.keys.items():
        problem = check(spec[key]) if check is not None and key in spec else None
        if problem:
            fail(spec, f"{key!r} {problem}")
    _check_partial(spec, kind, schema.partial)
    if schema.check is not None:
        schema.check(spec)
    mistakes = spec.get("mistakes", [])
    if not isinstance(mistakes, list):
        fail(spec, "'mistakes' must be a list")
    for i, mistake in enumerate(mistakes):
        label = f"mistakes[{i}]"
        if not isinstance(mistake, dict):
            fail(spec, f"{label} must be an object")
        for key in mistake:
            if key not in _MISTAKE_KEYS:
                fail(spec, f"{label}: unknown key {key!r}")
        if "expected" not in mistake:
            fail(spec, f"{label}: 'expected' is missing")
        _check_value(spec, schema, mistake["expected"], f"{label}.expected")
        if "note" not in mistake and "id" not in mistake:
            fail(spec, f"{label}: give a 'note' (mistake:<id>) or an 'id'")
        for key in ("note", "id"):
            if key in mistake and (not isinstance(mistake[key], str) or not mistake[key]):
                fail(spec, f"{label}: {key!r} must be a non-empty string")
        if "score" in mistake and (not is_number(mistake["score"])
                                   or not 0 <= mistake["score"] <= 1):
            fail(spec, f"{label}: 'score' must be a number in [0, 1]")
        feedback = mistake.get("feedback")
        if feedback is not None and not isinstance(feedback, str) and not (
                isinstance(feedback, dict)
                and all(isinstance(k, str) and isinstance(v, str) for k, v in feedback.items())):
            fail(spec, f"{label}: 'feedback' must be a string or an object language -> text")


def _check_value(spec, schema: Schema, value, label: str) -> None:
    problem = schema.expected(value)
    if problem:
        fail(spec, f"{label} {problem}")
    if isinstance(value, str) and not value.strip():
        fail(spec, f"{label} is empty")


def _check_partial(spec, kind: str, allowed: Mapping[str, float]) -> None:
    if "partial" not in spec:
        return
    partial = spec["partial"]
    if isinstance(partial, bool):
        return
    if not isinstance(partial, dict):
        fail(spec, "'partial' must be an object (or false)")
    for key, weight in partial.items():
        if key not in allowed:
            hint = f" (for {kind}: {', '.join(sorted(allowed))})" if allowed else \
                f" ({kind} has no partial credit)"
            fail(spec, f"unknown partial-credit key {key!r}{hint}")
        if not is_number(weight) or not 0 <= weight <= 1:
            fail(spec, f"partial {key!r} must be a number in [0, 1]")
