"""Issue 12, acceptance 1: handing in a classmate's right answers earns little.

The default set is generated for 40 students; each student's row of a wide CSV is filled with
a classmate's key answers, typed as a student types them, for several random pairings (each a
permutation without fixed points), and graded with `grader grade`. On average over the
pairings a classmate's answers earn at most 15% of the points overall and at most 40% of any
one exercise's; a choice answer's chance agreement counts like any other. The same rows with
each student's own key answers earn every point.
"""

from __future__ import annotations

import csv
import random
from collections import defaultdict
from pathlib import Path

import pytest

from exgen.commands.generate import generate
from grader import key as answer_key
from grader.answers import answer_type
from grader.batch import grade_file
from grader.sandbox import Pool

pytestmark = pytest.mark.slow

STUDENTS = 40
PAIRINGS = 5
MAX_OVERALL = 0.15
MAX_EXERCISE = 0.40


def _derangement(ids: list[str], rng: random.Random) -> dict[str, str]:
    """student -> the classmate whose answers they hand in (nobody their own)."""
    while True:
        other = ids[:]
        rng.shuffle(other)
        if all(a != b for a, b in zip(ids, other)):
            return dict(zip(ids, other))


def _write_rows(key: answer_key.Key, source: dict[str, str], path: Path) -> None:
    qids = [q.id for q in key.questions]
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["student", *qids])
        for sid in sorted(key.entries):
            answers = key.entries[source[sid]].answers
            w.writerow([sid, *(answer_type(answers[q]["type"]).typed_text(answers[q], "en")
                               for q in qids)])


def _earned(out: Path, key: answer_key.Key) -> tuple[float, dict[str, float]]:
    """(share of all points, share per exercise) earned by the class in grades.csv."""
    exercise = {q.id: q.exercise for q in key.questions}
    points = {q.id: q.points for q in key.questions}
    got: dict[str, float] = defaultdict(float)
    possible: dict[str, float] = defaultdict(float)
    with (out / "grades.csv").open(encoding="utf-8") as f:
        for row in csv.DictReader(f):
            for qid, ex in exercise.items():
                got[ex] += float(row[qid] or 0)
                possible[ex] += points[qid]
    return (sum(got.values()) / sum(possible.values()),
            {ex: got[ex] / possible[ex] for ex in possible})


@pytest.fixture(scope="module")
def class_key(tmp_path_factory) -> tuple[Path, answer_key.Key]:
    out = tmp_path_factory.mktemp("set")
    generate(count=STUDENTS, seed="classmates", formats="json", out_dir=out, jobs=2,
             progress=False)
    return out / "key.json", answer_key.read(out / "key.json")


def test_own_answers_earn_everything_and_a_classmates_little(class_key, tmp_path):
    key_path, key = class_key
    ids = sorted(key.entries)
    rng = random.Random(12)
    with Pool(workers=2, timeout=10.0, preload=("grader.answers",)) as pool:
        _write_rows(key, {s: s for s in ids}, tmp_path / "own.csv")
        grade_file(key_path, tmp_path / "own.csv", tmp_path / "own", jobs=2, pool=pool)
        overall, per_exercise = _earned(tmp_path / "own", key)
        assert overall == 1.0, per_exercise

        shares, exercise_shares = [], defaultdict(list)
        for n in range(PAIRINGS):
            rows = tmp_path / f"pairing{n}.csv"
            _write_rows(key, _derangement(ids, rng), rows)
            grade_file(key_path, rows, tmp_path / f"pairing{n}", jobs=2, pool=pool)
            overall, per_exercise = _earned(tmp_path / f"pairing{n}", key)
            shares.append(overall)
            for ex, share in per_exercise.items():
                exercise_shares[ex].append(share)
    mean = sum(shares) / len(shares)
    per = {ex: sum(v) / len(v) for ex, v in exercise_shares.items()}
    shown = ", ".join(f"{ex} {v:.0%}" for ex, v in sorted(per.items()))
    print(f"a classmate's answers: {mean:.1%} of the points overall ({shown})")
    assert mean <= MAX_OVERALL, f"{mean:.1%} of the points overall ({shown})"
    assert max(per.values()) <= MAX_EXERCISE, shown
