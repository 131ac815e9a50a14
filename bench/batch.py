"""Benchmark of `grader grade` on a class: N students of the shipped weekly set (30 questions
each), every answer in one wide CSV, graded with `--jobs` workers.

    python bench/batch.py                          # 2,000 students, --jobs 2
    python bench/batch.py --students 400 --rounds 1
    python bench/side_by_side.py e5908b4^ batch.py --students 2000
    python bench/batch.py --readme                 # also rewrite bench/README.md "batch"

The key is made once by `exgen generate --format json` with THIS tree's exgen (so both sides of
`side_by_side.py` grade the same key) and kept in `--cache`; the responses are drawn from a seed:
per answer, the key's own value (right), one of its known mistakes, a plausible wrong number,
a typo or a blank, in the student's language. What is timed is the whole `grader grade`
process (start, reading, grading, every report and feedback file written and synced), wall and
CPU (its own and its workers'); the best of `--rounds` runs is kept.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import random
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TARGET_S = 30.0  # issue 11: 2,000 students x 30 questions with --jobs 2, on this 2-core machine


def make_key(students: int, seed: int, jobs: int, cache: Path) -> Path:
    """The key of ``students`` anonymous students of the weekly set (made once per size, seed)."""
    key = cache / f"key-{students}-{seed}.json"
    if key.exists():
        return key
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache) as tmp:
        env = dict(os.environ, PYTHONPATH=str(REPO))  # this tree's exgen, whichever side runs
        subprocess.run([sys.executable, "-m", "exgen", "generate", "--count", str(students),
                        "--seed", str(seed), "--format", "json", "--jobs", str(jobs),
                        "--out", tmp], check=True, env=env, capture_output=True)
        data = json.loads((Path(tmp) / "key.json").read_text(encoding="utf-8"))
        if not data.get("variants"):  # students only: the same key in format 1, which the
            data["version"] = 1       # baseline commits of side_by_side.py read too
        key.write_text(json.dumps(data, ensure_ascii=False, indent=1, sort_keys=True) + "\n",
                       encoding="utf-8")
    return key


def answer_text(spec: dict, lang: str) -> str:
    """The key's expected value as a student types it (the answer type's own typed text, which
    the grader of the baseline commit has too)."""
    from grader.answers import answer_type

    return answer_type(spec["type"]).typed_text(spec, lang)


def draw_answer(rng: random.Random, spec: dict, lang: str) -> str:
    """One answer as a class gives them: mostly right, then known mistakes, wrong values,
    typos and blanks."""
    roll = rng.random()
    mistakes = [m for m in spec.get("mistakes") or () if isinstance(m.get("expected"), str)]
    if roll < 0.55:
        return answer_text(spec, lang)
    if roll < 0.75 and mistakes:
        return rng.choice(mistakes)["expected"]
    if roll < 0.88:
        return rng.choice(["7", "0", "-1", "2.5" if lang == "en" else "2,5", "K > 3", "s + 1"])
    if roll < 0.94:
        return rng.choice(["(s+1", "K >", "7.5.3", "??", "s^^2"])
    return ""


def make_responses(key_path: Path, seed: int, out: Path) -> int:
    """A wide CSV (student, language, one column per question); returns the answers written."""
    key = json.loads(key_path.read_text(encoding="utf-8"))
    qids = [q["id"] for q in key["questions"]]
    rng = random.Random(seed)
    count = 0
    with out.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["student", *qids])
        for sid in sorted(key["students"]):
            answers = key["students"][sid]["answers"]
            lang = "pt" if rng.random() < 0.6 else "en"
            row = [sid]
            for qid in qids:
                text = draw_answer(rng, answers[qid], lang) if qid in answers else ""
                count += bool(text)
                row.append(text)
            w.writerow(row)
    return count


def grade_once(key: Path, responses: Path, jobs: int, work: Path) -> tuple[float, float]:
    """(wall, CPU) seconds of one `grader grade` run into a fresh --out folder."""
    out = work / "out"
    shutil.rmtree(out, ignore_errors=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "grader", "grade", str(key), str(responses),
                           "--out", str(out), "--jobs", str(jobs)],
                          capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"grader grade failed ({proc.returncode}): {proc.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--students", type=int, default=2000)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--rounds", type=int, default=2, help="runs; the best is kept (default 2)")
    ap.add_argument("--cache", type=Path,
                    default=Path(tempfile.gettempdir()) / "exgen-bench-batch",
                    help="where the generated key is kept between runs")
    ap.add_argument("--readme", action="store_true", help="rewrite bench/README.md 'batch'")
    args = ap.parse_args(argv)

    key = make_key(args.students, args.seed, args.jobs, args.cache)
    load_start = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="exgen-bench-batch-") as tmp:
        work = Path(tmp)
        responses = work / "responses.csv"
        answers = make_responses(key, args.seed, responses)
        questions = len(json.loads(key.read_text(encoding="utf-8"))["questions"])
        runs = [grade_once(key, responses, args.jobs, work) for _ in range(args.rounds)]
        files = sum(1 for p in (work / "out").rglob("*") if p.is_file())
    wall, cpu = min(runs)
    lines = [
        f"class: {args.students} students x {questions} questions, {answers} answers "
        f"(seed {args.seed}), --jobs {args.jobs}; {os.cpu_count()} CPUs, load average "
        f"{load_start:.1f} at the start, {os.getloadavg()[0]:.1f} at the end",
        f"grader grade: {wall:.1f} s wall, {cpu:.1f} s CPU, {answers / wall:,.0f} answers/s, "
        f"{files} files written (best of {args.rounds}: "
        + ", ".join(f"{w:.1f} s" for w, _ in runs) + ")",
        f"target < {TARGET_S:g} s for 2,000 students with --jobs 2: "
        + ("met" if wall < TARGET_S else "NOT met") + f" ({wall:.1f} s)"
        + ("" if args.students == 2000 and args.jobs == 2 else " (other size: not the target's)"),
    ]
    text = "\n".join(lines)
    print(text)
    if args.readme:
        from readme_section import replace_figures

        replace_figures("batch", SECTION.format(students=args.students, jobs=args.jobs), text)
    return 0


SECTION = """## batch

`python bench/batch.py` grades a class with `grader grade`: {students:,} anonymous students of
the shipped weekly set (30 questions each; the key made once by `exgen generate --format json`
and cached), one wide CSV of answers drawn from a seed (the key's value, a known mistake, a
wrong value, a typo or a blank, 60% of the students in Portuguese), with `--jobs {jobs}`. The
whole process is timed: start, reading, grading in the sandbox pool, and every report and
feedback file written into a new folder that is synced once and renamed into place.
`python bench/side_by_side.py REV batch.py` runs it against an older commit, alternating.

Target (issue 11): under 30 s for 2,000 students x 30 questions with `--jobs 2` here (71 s
measured before).
"""


if __name__ == "__main__":
    sys.exit(main())
