"""The verdict on one answer: ``evaluate`` (in process) and ``check`` (in a bounded worker).

    evaluate(spec, answer, lang="en") -> Verdict
    check(spec, answer, lang="en", timeout=2.0) -> Verdict

``spec`` is one answer spec of a key (docs/contracts.md, "Answer specs"); ``answer`` is the
student's text. The order of grading is always the same:

1. the text is read by the answer type (through ``grader.parse``); a text that cannot be read
   gives ``note="unparsable"`` and says what could not be read and where;
2. the value is compared with the expected value by the type's own comparison; right gives
   ``correct=True`` (note ``correct``, or a more precise one such as ``approximate`` or
   ``cancelled-pole-zero``);
3. otherwise the known wrong answers of the spec (``mistakes``) are tried with the same
   comparison; the first that matches gives its feedback, its note (``mistake:<id>``) and score;
4. otherwise the type says what is wrong (``endpoint-closed``, ``missing-lower-bound``…) and
   gives partial credit where the spec's ``partial`` allows it.

This module imports no SymPy at import time: ``check`` validates the spec's structure in the
caller and does the rest in the worker.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from grader import messages as M

__all__ = ["Verdict", "SpecError", "evaluate", "check", "validate_spec", "TYPES",
           "PARTIAL_DEFAULTS", "timeout_verdict"]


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
# spec schema (structure only; the values are read by grader.answers)

TYPES = ("number", "integer", "complex", "list", "expression", "tf", "polynomial", "set",
         "assignments", "choice", "yesno", "table")

# keys every spec may have
_COMMON = {"id", "type", "expected", "mistakes", "partial", "points", "title", "exercise",
           "aliases", "names", "rtol", "atol", "exact", "variable", "solution", "display"}
# keys only some types read
_SPECIFIC = {"options": {"choice"}, "up_to_constant": {"polynomial"}, "compare": {"table"},
             "cancellation": {"tf"}}

# default partial credit (a weight in [0, 1]) per type; "partial": false sets all to 0
PARTIAL_DEFAULTS: dict[str, dict[str, float]] = {
    "number": {"approximate": 0.0},
    "integer": {},
    "complex": {"approximate": 0.0},
    "list": {"items": 0.5, "approximate": 0.0},
    "expression": {"approximate": 0.0},
    "tf": {"approximate": 0.0, "cancellation": 0.0},
    "polynomial": {"approximate": 0.0, "constant": 0.0},
    "set": {"bounds": 0.5, "endpoints": 0.5, "excluded": 0.5, "parts": 0.5},
    "assignments": {"each": 1.0},
    "choice": {},
    "yesno": {},
    "table": {"rows": 0.5},
}


def _fail(spec, message: str):
    where = spec.get("id") if isinstance(spec, dict) else None
    raise SpecError(f"answer spec {where!r}: {message}" if where else f"answer spec: {message}")


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def validate_spec(spec) -> None:
    """Check the structure of an answer spec (no SymPy); raise SpecError with one clear line.

    The values themselves (``expected`` and the mistakes' ``expected``) are read when the spec
    is prepared by ``grader.answers``, which raises SpecError if they cannot be read.
    """
    if not isinstance(spec, dict):
        raise SpecError(f"answer spec must be an object, not {type(spec).__name__}")
    kind = spec.get("type")
    if kind not in TYPES:
        _fail(spec, f"unknown type {kind!r} (one of {', '.join(TYPES)})")
    if "id" in spec and not isinstance(spec["id"], str):
        _fail(spec, "'id' must be a string")
    known = _COMMON | set(_SPECIFIC)
    for key in spec:
        if not isinstance(key, str):
            _fail(spec, f"key {key!r} is not a string")
        if key in _SPECIFIC and kind not in _SPECIFIC[key]:
            _fail(spec, f"key {key!r} does not apply to type {kind!r}")
        if key not in known and not key.startswith(("x-", "_")):
            import difflib

            close = difflib.get_close_matches(key, sorted(known), n=1, cutoff=0.75)
            if close:
                _fail(spec, f"unknown key {key!r} (did you mean {close[0]!r}?)")
    if "expected" not in spec:
        _fail(spec, "'expected' is missing")
    _check_expected_shape(spec, spec["expected"], "expected")
    for key in ("rtol", "atol"):
        if key in spec and (not _is_number(spec[key]) or spec[key] < 0):
            _fail(spec, f"{key!r} must be a number >= 0, not {spec[key]!r}")
    if "points" in spec and (not _is_number(spec["points"]) or spec["points"] < 0):
        _fail(spec, f"'points' must be a number >= 0, not {spec['points']!r}")
    for key in ("exact", "up_to_constant"):
        if key in spec and not isinstance(spec[key], bool):
            _fail(spec, f"{key!r} must be true or false")
    if "variable" in spec and (not isinstance(spec["variable"], str) or not spec["variable"]):
        _fail(spec, "'variable' must be a name")
    if "names" in spec:
        names = spec["names"]
        if not isinstance(names, list) or not all(isinstance(n, str) and n for n in names):
            _fail(spec, "'names' must be a list of names")
    if "aliases" in spec:
        aliases = spec["aliases"]
        if not isinstance(aliases, dict) or not all(
                isinstance(k, str) and k and isinstance(v, str) and v for k, v in aliases.items()):
            _fail(spec, "'aliases' must be an object alias -> name")
    if "compare" in spec and spec["compare"] not in ("rows", "signs"):
        _fail(spec, f"'compare' must be 'rows' or 'signs', not {spec['compare']!r}")
    if "cancellation" in spec and spec["cancellation"] not in ("allow", "forbid"):
        _fail(spec, f"'cancellation' must be 'allow' or 'forbid', not {spec['cancellation']!r}")
    _check_partial(spec, kind)
    if kind == "choice":
        _check_options(spec)
    mistakes = spec.get("mistakes", [])
    if not isinstance(mistakes, list):
        _fail(spec, "'mistakes' must be a list")
    for i, mistake in enumerate(mistakes):
        label = f"mistakes[{i}]"
        if not isinstance(mistake, dict):
            _fail(spec, f"{label} must be an object")
        for key in mistake:
            if key not in ("expected", "note", "id", "feedback", "score"):
                _fail(spec, f"{label}: unknown key {key!r}")
        if "expected" not in mistake:
            _fail(spec, f"{label}: 'expected' is missing")
        _check_expected_shape(spec, mistake["expected"], f"{label}.expected")
        if "note" not in mistake and "id" not in mistake:
            _fail(spec, f"{label}: give a 'note' (mistake:<id>) or an 'id'")
        for key in ("note", "id"):
            if key in mistake and (not isinstance(mistake[key], str) or not mistake[key]):
                _fail(spec, f"{label}: {key!r} must be a non-empty string")
        if "score" in mistake and (not _is_number(mistake["score"])
                                   or not 0 <= mistake["score"] <= 1):
            _fail(spec, f"{label}: 'score' must be a number in [0, 1]")
        feedback = mistake.get("feedback")
        if feedback is not None and not isinstance(feedback, str) and not (
                isinstance(feedback, dict)
                and all(isinstance(k, str) and isinstance(v, str) for k, v in feedback.items())):
            _fail(spec, f"{label}: 'feedback' must be a string or an object language -> text")


def _check_expected_shape(spec, value, label: str) -> None:
    kind = spec["type"]
    if kind == "assignments":
        ok = isinstance(value, str) or (isinstance(value, dict) and value and all(
            isinstance(k, str) and isinstance(v, (str, int)) and not isinstance(v, bool)
            for k, v in value.items()))
        if not ok:
            _fail(spec, f"{label} must be an object name -> value (strings), or a string "
                        "'K_P = 9, K_D = 2'")
    elif kind == "table":
        ok = isinstance(value, str) or (isinstance(value, list) and value and all(
            isinstance(row, list) and row and all(
                isinstance(c, (str, int)) and not isinstance(c, bool) for c in row)
            for row in value))
        if not ok:
            _fail(spec, f"{label} must be a list of rows (lists of strings)")
    elif kind == "yesno":
        if not isinstance(value, (str, bool)):
            _fail(spec, f"{label} must be 'yes' or 'no'")
    elif kind == "integer":
        if not isinstance(value, (str, int)) or isinstance(value, bool):
            _fail(spec, f"{label} must be a string (or an integer)")
    elif not isinstance(value, str):
        if kind in ("number", "complex") and _is_number(value):
            return
        _fail(spec, f"{label} must be a string in the grader's syntax, not "
                    f"{type(value).__name__}")
    if isinstance(value, str) and not value.strip():
        _fail(spec, f"{label} is empty")


def _check_partial(spec, kind: str) -> None:
    if "partial" not in spec:
        return
    partial = spec["partial"]
    if isinstance(partial, bool):
        return
    if not isinstance(partial, dict):
        _fail(spec, "'partial' must be an object (or false)")
    allowed = PARTIAL_DEFAULTS[kind]
    for key, weight in partial.items():
        if key not in allowed:
            hint = f" (for {kind}: {', '.join(sorted(allowed))})" if allowed else \
                f" ({kind} has no partial credit)"
            _fail(spec, f"unknown partial-credit key {key!r}{hint}")
        if not _is_number(weight) or not 0 <= weight <= 1:
            _fail(spec, f"partial {key!r} must be a number in [0, 1]")


def _check_options(spec) -> None:
    options = spec.get("options")
    if isinstance(options, dict):
        items = list(options.items())
    elif isinstance(options, list):
        items = []
        for opt in options:
            if not isinstance(opt, dict) or "id" not in opt:
                _fail(spec, "each option must be an object with an 'id' (and a 'label')")
            items.append((opt["id"], opt.get("label")))
    else:
        _fail(spec, "'options' is missing (a list of {id, label} or an object id -> label)")
    if not items:
        _fail(spec, "'options' is empty")
    ids = set()
    for oid, label in items:
        if not isinstance(oid, str) or not oid.strip():
            _fail(spec, f"option id {oid!r} must be a non-empty string")
        if oid in ids:
            _fail(spec, f"option id {oid!r} appears twice")
        ids.add(oid)
        if label is not None and not isinstance(label, str) and not (
                isinstance(label, dict) and all(isinstance(v, str) for v in label.values())):
            _fail(spec, f"option {oid!r}: 'label' must be a string or an object language -> text")
    for label, value in [("expected", spec.get("expected"))] + [
            (f"mistakes[{i}].expected", m.get("expected"))
            for i, m in enumerate(spec.get("mistakes", []) or []) if isinstance(m, dict)]:
        if isinstance(value, str) and value not in ids:
            _fail(spec, f"{label} {value!r} is not an option id ({', '.join(sorted(ids))})")


# ------------------------------------------------------------------------------------------
# grading


def evaluate(spec: dict, answer: str, lang: str = "en") -> Verdict:
    """Grade ``answer`` against ``spec`` in this process (no time bound: use ``check`` for
    untrusted input outside a worker). Raises SpecError for a bad spec, ValueError for a bad
    ``lang``."""
    lang = M.norm_lang(lang)
    if not isinstance(answer, str):
        raise TypeError(f"answer must be a string, not {type(answer).__name__}")
    from grader import answers  # SymPy is imported here, not with grader

    return answers.grade(spec, answer, lang)


def _evaluate_in_worker(spec, answer, lang):
    return evaluate(spec, answer, lang)


def check(spec: dict, answer: str, lang: str = "en", timeout: float = 2.0,
          memory_mb: int = 512, pool=None) -> Verdict:
    """Grade ``answer`` in a bounded worker (``grader.sandbox``): at most ``timeout`` seconds
    and ``memory_mb`` MB. Overrunning gives the timeout verdict (``note="timeout"``, "could not
    grade — try a simpler form"), never a wrong answer. ``pool`` is an optional
    ``grader.sandbox.Pool`` to run in (batches); by default a warm one-worker pool is used.
    Raises SpecError for a bad spec."""
    lang = M.norm_lang(lang)
    if not isinstance(answer, str):
        raise TypeError(f"answer must be a string, not {type(answer).__name__}")
    validate_spec(spec)
    from grader import sandbox

    try:
        if pool is not None:
            return pool.run(_evaluate_in_worker, spec, answer, lang, timeout=timeout)
        return sandbox.run_bounded(_evaluate_in_worker, spec, answer, lang, timeout=timeout,
                                   memory_mb=memory_mb)
    except sandbox.Timeout:
        return timeout_verdict(lang)
    except sandbox.WorkerError:
        # out of memory or a crash: as for a timeout, the answer could not be graded
        return timeout_verdict(lang, note="worker-error")
