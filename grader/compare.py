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

Student text never raises: any exception while grading an answer (after the spec was read)
becomes a verdict with ``note="internal-error"`` and one clear line (``evaluate``, the one
place that catches it).

The structure of a spec (``validate_spec``) is checked in the caller, so that a bad spec is
a SpecError here and not in a worker; the answer types declare it (``grader.spec`` holds the
vocabulary, ``grader.answers`` the types). This module imports no SymPy at import time: the
types are loaded when something is validated or graded.
"""

from __future__ import annotations

from grader import messages as M
from grader.spec import SpecError, Verdict, timeout_verdict

__all__ = ["Verdict", "SpecError", "evaluate", "check", "validate_spec", "timeout_verdict",
           "internal_error_verdict"]


def validate_spec(spec) -> None:
    """Check the structure of an answer spec (no value is read): its type is a registered
    one and every key fits what that type declares. Raise SpecError with one clear line.

    The values themselves (``expected`` and the mistakes' ``expected``) are read when the spec
    is prepared by ``grader.answers``, which raises SpecError if they cannot be read."""
    from grader.answers import grading  # the types' schemas (SymPy is imported here)

    grading.validate_spec(spec)


# ------------------------------------------------------------------------------------------
# grading


def evaluate(spec: dict, answer: str, lang: str = "en") -> Verdict:
    """Grade ``answer`` against ``spec`` in this process (no time bound: use ``check`` for
    untrusted input outside a worker). Raises SpecError for a bad spec, ValueError for a bad
    ``lang``."""
    lang = M.norm_lang(lang)
    if not isinstance(answer, str):
        raise TypeError(f"answer must be a string, not {type(answer).__name__}")
    from grader.answers import grading  # SymPy is imported here, not with grader

    grading.prepare(spec)  # a bad spec is the instructor's SpecError, raised as such
    try:
        return grading.grade(spec, answer, lang)
    except Exception:  # noqa: BLE001 - student text must never raise: the one place
        return internal_error_verdict(lang)


def internal_error_verdict(lang: str = "en") -> Verdict:
    """The verdict on an answer whose grading raised: not correct, score 0, note
    ``internal-error``, one line saying so (never counted as wrong by the reports' sense:
    it could not be graded)."""
    lang = M.norm_lang(lang)
    return Verdict(False, 0.0, M.text("internal-error", lang), "internal-error", "")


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
