"""Grading for the page, through `grader` only (never python-control): each answer runs in
one of a few persistent sandbox pools (grader.sandbox: a killed worker at the deadline, a
memory limit), a timeout being "could not grade".

A sandbox Pool runs one task at a time, so the page keeps ``workers`` one-worker pools and
hands each request a free one; SymPy and the key's answer types are warmed up once in this
process before the workers are forked (grader.batch.run.warm_up).

What leaves this module never holds the expected value: a right answer's feedback is the
page's own "correct" (the grader's names the exact value), a wrong one's is the grader's
diagnosis or the known mistake's feedback, which speak of the student's answer.
"""

from __future__ import annotations

import queue

from exgen.serve import texts
from grader import compare
from grader.answers import preview as grader_preview
from grader.batch.run import verdict_dict, warm_up, warm_up_specs
from grader.sandbox import Pool, SandboxError

__all__ = ["TIMEOUT", "Grading"]

TIMEOUT = 2.0
MEMORY_MB = 512


def _preview_task(spec: dict, answer: str, lang: str) -> dict:
    """Runs in a worker: the grader's echo of the answer, nothing graded."""
    found = grader_preview(spec, answer, lang)
    return {"readable": found.readable, "understood": found.understood, "message": found.message}


def _safe_feedback(verdict: dict, lang: str) -> dict:
    if verdict["correct"]:
        key = "right-approximate" if verdict["note"] == "approximate" else "right"
        verdict = dict(verdict, feedback=texts.text(key, lang))
    return verdict


class Grading:
    def __init__(self, key, workers: int = 2, timeout: float = TIMEOUT):
        self.timeout = timeout
        warm_up(warm_up_specs(key), compare.evaluate)
        self._free: queue.Queue = queue.Queue()
        self._pools = [Pool(workers=1, timeout=timeout, memory_mb=MEMORY_MB,
                            preload=("grader.answers",)) for _ in range(max(1, workers))]
        for pool in self._pools:
            self._free.put(pool)

    def _with_pool(self, call):
        pool = self._free.get()
        try:
            return call(pool)
        finally:
            self._free.put(pool)

    def run_batch(self, call):
        """``call(pool)`` with one of the pools to itself (``grader grade`` over a class)."""
        return self._with_pool(call)

    def check(self, spec: dict, answer: str, lang: str) -> dict:
        """The verdict dict (correct, score, feedback, note, understood) safe to show."""
        verdict = self._with_pool(lambda pool: compare.check(spec, answer, lang,
                                                             timeout=self.timeout, pool=pool))
        return _safe_feedback(verdict_dict(verdict), lang)

    def preview(self, spec: dict, answer: str, lang: str) -> dict:
        """{readable, understood, message}: what the grader understood, or why it could not."""
        try:
            return self._with_pool(lambda pool: pool.run(_preview_task, spec, answer, lang,
                                                         timeout=self.timeout))
        except SandboxError:
            return {"readable": False, "understood": "",
                    "message": texts.text("preview-timeout", lang)}

    def close(self) -> None:
        for pool in self._pools:
            pool.close()
