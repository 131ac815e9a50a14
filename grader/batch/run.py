"""Grading the planned answers in a persistent sandbox pool: each answer through
``evaluate(spec, answer, lang=...)`` in a worker with a deadline and a memory limit; a timeout
or a dead worker is "could not grade", a verdict of its own, never "wrong"."""

from __future__ import annotations

import json
import math

from grader import messages
from grader.sandbox import Pool, Timeout, WorkerError

__all__ = ["MEMORY_MB", "run_grading", "unique_tasks", "warm_up", "warm_up_specs", "verdict_dict"]

MEMORY_MB = 512


def verdict_dict(verdict) -> dict:
    """A verdict (a Verdict, anything with ``to_json`` or the same attributes, or a dict) as
    the plain dict the reports read, the score clamped to [0, 1]."""
    if isinstance(verdict, dict):
        data = verdict
    elif hasattr(verdict, "to_json"):
        data = verdict.to_json()
        if isinstance(data, str):
            data = json.loads(data)
    else:
        data = {k: getattr(verdict, k, None) for k in
                ("correct", "score", "feedback", "note", "understood")}
    score = data.get("score")
    finite = (isinstance(score, (int, float)) and not isinstance(score, bool)
              and math.isfinite(score))
    score = float(score) if finite else (1.0 if data.get("correct") else 0.0)
    return {"correct": bool(data.get("correct")), "score": min(1.0, max(0.0, score)),
            "feedback": str(data.get("feedback") or ""), "note": str(data.get("note") or ""),
            "understood": str(data.get("understood") or "")}


def _grade_task(task):
    """Runs in a worker: one answer through ``evaluate``; a plain dict back."""
    evaluate, spec, answer, lang = task
    return verdict_dict(evaluate(spec, answer, lang=lang))


def _expected_text(expected) -> str:
    if isinstance(expected, dict):
        return ", ".join(f"{k} = {v}" for k, v in expected.items())
    if isinstance(expected, list):
        return "\n".join(", ".join(str(x) for x in row) if isinstance(row, list) else str(row)
                         for row in expected)
    return str(expected)


def warm_up(specs, evaluate=None, lang: str = "en") -> int:
    """Grade each spec's own expected value once in this process, before workers are forked.

    SymPy imports many of its modules lazily, on first use, and fills caches; doing that once
    here means every forked worker (and every replacement) inherits it, instead of each paying
    it inside its first answers' deadlines (measured: 25-40% less time over a fresh worker's
    first 750 answers). Only the key's own text is graded here, never a student's. Errors are
    ignored (the real grading reports them). Returns how many specs were graded.
    """
    if evaluate is None:
        from grader.compare import evaluate
    done = 0
    for spec in specs:
        try:
            evaluate(spec, _expected_text(spec.get("expected", "")), lang=lang)
            done += 1
        except Exception:  # noqa: BLE001 - a warm-up only
            pass
    return done


def warm_up_specs(key) -> list:
    """One spec per answer type of the key (the first entry's, in key order)."""
    by_type = {}
    for sid in sorted(key.entries):
        for q in key.questions:
            spec = key.entries[sid].answers.get(q.id)
            if spec is not None and spec["type"] not in by_type:
                by_type[spec["type"]] = spec
    return [by_type[t] for t in sorted(by_type)]


def _could_not_grade(note: str, lang: str, detail: str = "") -> dict:
    feedback = messages.text("timeout" if note == "timeout" else "worker-error", lang)
    return {"correct": False, "score": 0.0, "feedback": feedback, "note": note,
            "understood": "", **({"detail": detail} if detail else {})}


def unique_tasks(tasks: list) -> tuple[list, list[int]]:
    """The distinct (spec, answer) pairs of ``tasks`` (entry id, question id, spec, answer), in
    first-seen order, and for each task the index of its pair: grading is deterministic, so a
    pair many students share (the same spec of a count or a choice, the same typed value) is
    graded once."""
    first: dict[str, int] = {}
    pairs, index = [], []
    for (_sid, _qid, spec, answer) in tasks:
        ident = json.dumps([spec, answer], sort_keys=True, ensure_ascii=False, default=repr)
        if ident not in first:
            first[ident] = len(pairs)
            pairs.append((spec, answer))
        index.append(first[ident])
    return pairs, index


def run_grading(tasks: list, evaluate, lang: str, jobs: int, timeout: float, pool=None,
                preload=()) -> list[dict]:
    """The verdict dict of each (entry id, question id, spec, answer) task, in order: in
    ``pool`` when given, else in a pool of ``jobs`` workers made for this run; each distinct
    (spec, answer) pair once."""
    pairs, index = unique_tasks(tasks)
    payload = [(evaluate, spec, answer, lang) for spec, answer in pairs]
    if not payload:
        return []
    if pool is not None:
        outcomes = pool.map(_grade_task, payload, timeout=timeout, errors="return")
    else:
        with Pool(workers=max(1, min(jobs, len(payload))), timeout=timeout,
                  memory_mb=MEMORY_MB, preload=preload) as own:
            outcomes = own.map(_grade_task, payload, errors="return")
    verdicts = []
    for outcome in outcomes:
        if isinstance(outcome, Timeout):
            verdicts.append(_could_not_grade("timeout", lang))
        elif isinstance(outcome, WorkerError):
            verdicts.append(_could_not_grade("worker-error", lang, str(outcome)))
        elif isinstance(outcome, BaseException):
            verdicts.append(_could_not_grade("error", lang,
                                             f"{type(outcome).__name__}: {outcome}"))
        else:
            verdicts.append(outcome)
    return [dict(verdicts[i]) for i in index]
