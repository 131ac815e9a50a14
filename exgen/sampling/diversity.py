"""Answer diversity: how many distinct expected answers each question has over the students
drawn, and the share of the most common one (issue 12).

A question whose answer is the same for most students lets a classmate's answer earn its
points; ``exgen validate`` and ``exgen generate`` report the diversity of every question and
warn when one answer covers more than half the students, unless the bank marks the question
``same_for_all: true`` (a question that is the same by design, such as a definition).

    tally(exercise_spec, answers) -> list[AnswerDiversity]   # one per question, bank order
    from_counts(exercise_spec, counts) -> list[AnswerDiversity]
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from typing import Iterable

__all__ = ["AnswerDiversity", "MAX_TOP_SHARE", "MIN_STUDENTS", "answer_fingerprint", "from_counts",
           "tally"]

MAX_TOP_SHARE = 0.5  # one answer for more than half the students: a warning
MIN_STUDENTS = 4  # below this a share says nothing


@dataclass(frozen=True)
class AnswerDiversity:
    exercise: str
    question: str
    students: int
    distinct: int
    top_share: float  # share of the students whose answer is the most common one
    same_for_all: bool = False  # the bank says the answer is the same by design

    @property
    def id(self) -> str:
        return f"{self.exercise}.{self.question}"

    def text(self) -> str:
        """``routh_loop.range: 38 distinct of 40, most common 5%``."""
        tail = " (same for all, by the bank)" if self.same_for_all else ""
        return (f"{self.id}: {self.distinct} distinct of {self.students}, most common "
                f"{self.top_share:.0%}{tail}")

    def warning(self) -> str:
        """A warning when one answer covers more than half the students ("" if not)."""
        if self.same_for_all or self.students < MIN_STUDENTS or self.top_share <= MAX_TOP_SHARE:
            return ""
        return (f"{self.id}: one answer for {self.top_share:.0%} of the {self.students} "
                f"students ({self.distinct} distinct); draw its structure, or mark it "
                "same_for_all: true")


def answer_fingerprint(answer: dict) -> str:
    """What makes two expected answers the same: the expected value (as the key writes it)."""
    return json.dumps(answer.get("expected"), sort_keys=True, ensure_ascii=False)


def tally(spec, answers: Iterable[dict[str, str]]) -> list[AnswerDiversity]:
    """The diversity of every question of the exercise ``spec`` (an ExerciseSpec) over
    ``answers``: one mapping question id -> answer fingerprint per student."""
    counts: dict[str, Counter] = {qid: Counter() for qid in spec.questions}
    for student in answers:
        for qid, fingerprint in student.items():
            counts.setdefault(qid, Counter())[fingerprint] += 1
    return from_counts(spec, counts)


def from_counts(spec, counts: dict[str, Counter]) -> list[AnswerDiversity]:
    """The diversity of every question from its counts of answer fingerprints."""
    out = []
    for qid, counter in counts.items():
        students = sum(counter.values())
        if not students:
            continue
        out.append(AnswerDiversity(
            exercise=spec.id, question=qid, students=students, distinct=len(counter),
            top_share=max(counter.values()) / students,
            same_for_all=bool(spec.questions.get(qid, {}).get("same_for_all"))))
    return out
