"""Autograde time per submission of an `exgen nbgrader` assignment (`exgen nbgrader autograde`:
the grading from the notebooks' text, then nbgrader autograde), side by side with an
assignment of the same cells made trivial (plain `nbgrader autograde`), in the same course,
with real nbgrader.

    python bench/autograde.py                 # 12 submissions per assignment, 2 rounds
    python bench/autograde.py --readme        # also rewrite the "autograde" section of bench/README.md

The trivial assignment is the generated notebook with every cell's code replaced by the
cheapest code of the same role (the id cell and setup cell `x = 0`, each statement cell
`pass`, each answer cell a solution region assigning 1, each test cell `assert` + the points
as a float): same number of cells, same grade ids and points, same nbgrader pipeline, so the
difference is what our cells and our grading step cost (the wrapper's imports, grading from
the text before nbgrader runs, the statements, writing the grades). Each exgen submission is the release
with that student's right literals (`exgen nbgrader solutions`' answers.json). Rounds alternate
the two assignments so that a change in the machine's load hits both. The kernel-side
breakdown (imports, drawing, first and later grading) is measured in a fresh interpreter in
the assignment's folder, as a kernel would run it.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
COURSE_ID = "bench"


def _env(home: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("JUPYTER", "NBGRADER", "EXGEN_", "JPY_")) and k != "JUPYTERHUB_USER"}
    env.update(HOME=str(home), JUPYTER_CONFIG_DIR=str(home / ".jupyter"), PYTHONWARNINGS="ignore",
               JUPYTER_DATA_DIR=str(home / ".local" / "share" / "jupyter"),
               PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", ""))
    return env


def _run(args, cwd, env) -> tuple[float, str]:
    t0 = time.perf_counter()
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, args))} failed:\n{proc.stderr[-2000:]}")
    return elapsed, proc.stdout


def filled(release, values: dict):
    """The release with a literal in each answer cell (nbgrader's stub replaced)."""
    import nbformat

    nb = nbformat.from_dict(json.loads(json.dumps(release)))
    for cell in nb.cells:
        if cell.metadata.get("nbgrader", {}).get("solution"):
            var = re.search(r"resposta em (\w+)|answer in (\w+)", cell.source)
            name = var.group(1) or var.group(2)
            cell.source = cell.source.replace("# YOUR CODE HERE\nraise NotImplementedError()",
                                              f"{name} = {values[name]!r}")
    return nb


def trivial_notebook(nb):
    """The same cells, each with the cheapest code of its role."""
    import nbformat

    out = nbformat.from_dict(json.loads(json.dumps(nb)))
    n = 0
    for cell in out.cells:
        if cell.cell_type != "code":
            continue
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution"):
            n += 1
            cell.source = f"### BEGIN SOLUTION\nanswer_{n} = 1\n### END SOLUTION"
        elif meta.get("grade"):
            cell.source = f"assert answer_{n} == 1\n{float(meta['points'])!r}"
        elif meta.get("grade_id", "").startswith("show"):
            cell.source = "pass"
        else:
            cell.source = "x = 0"
    return out


KERNEL_PROBE = r"""
import io, contextlib, json, sys, time
t0 = time.perf_counter()
from exgen.nbgrader.runtime import start, show, check, grade
t1 = time.perf_counter()
with contextlib.redirect_stdout(io.StringIO()):
    start("probe-student")
t2 = time.perf_counter()
from exgen.nbgrader import runtime
hw = runtime._current()
for e in hw.entries:
    hw.variant(e)
t3 = time.perf_counter()
import __main__
from exgen.nbgrader.solutions import answers_of
right = answers_of(hw)
with contextlib.redirect_stdout(io.StringIO()):
    for e in hw.entries:
        show(e)
    t4 = time.perf_counter()
    qs = list(hw.questions)
    for q in qs:
        setattr(__main__, hw.questions[q]["variable"], right[hw.questions[q]["variable"]])
    check(qs[0])
    t5 = time.perf_counter()
    for q in qs[1:]:
        check(q)
    for q in qs:
        grade(q)
    t6 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "start": t2 - t1, "draw": t3 - t2, "show": t4 - t3,
                  "first_grade": t5 - t4, "rest": (t6 - t5) / (2 * len(qs) - 1), "questions": len(qs),
                  "modules": sorted(m for m in ("control", "matplotlib", "scipy") if m in sys.modules)}))
"""


def _import_time(code: str, env, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True)
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--students", type=int, default=12, help="submissions per assignment")
    ap.add_argument("--rounds", type=int, default=2, help="autograde runs per assignment (alternating)")
    ap.add_argument("--readme", action="store_true", help="rewrite bench/README.md 'autograde'")
    args = ap.parse_args()

    import nbformat

    load0 = os.getloadavg()[0]
    tmp = Path(tempfile.mkdtemp(prefix="bench-autograde-"))
    try:
        home = tmp / "home"
        home.mkdir()
        env = _env(home)
        course = tmp / COURSE_ID
        _run([sys.executable, "-m", "exgen.cli", "nbgrader", "--course", str(course), "--assignment", "exgen_hw",
              "--seed", "bench", "--check-ids", "1"], tmp, env)
        nb = nbformat.read(course / "source" / "exgen_hw" / "exgen_hw.ipynb", 4)
        (course / "source" / "trivial_hw").mkdir(parents=True)
        nbformat.write(trivial_notebook(nb), course / "source" / "trivial_hw" / "trivial_hw.ipynb")
        cells = sum(1 for c in nb.cells if c.cell_type == "code")
        students = [f"student{i:02d}" for i in range(args.students)]
        for a in ("exgen_hw", "trivial_hw"):
            _run([sys.executable, "-m", "nbgrader", "generate_assignment", a, "--force"], course, env)
        roster = tmp / "roster.csv"
        roster.write_text("id\n" + "".join(f"{s}\n" for s in students), encoding="utf-8")
        _run([sys.executable, "-m", "exgen.cli", "nbgrader", "solutions", "--course", str(course), "--assignment",
              "exgen_hw", "--students", str(roster), "--no-pdf"], tmp, env)
        answers = json.loads((course / "solutions" / "exgen_hw" / "answers.json").read_text(encoding="utf-8"))
        release = nbformat.read(course / "release" / "exgen_hw" / "exgen_hw.ipynb", 4)
        trivial = nbformat.read(course / "source" / "trivial_hw" / "trivial_hw.ipynb", 4)
        for sid in students:
            for a, sub in (("exgen_hw", filled(release, answers[sid])), ("trivial_hw", trivial)):
                folder = course / "submitted" / sid / a
                folder.mkdir(parents=True, exist_ok=True)
                nbformat.write(sub, folder / f"{a}.ipynb")
        commands = {"trivial_hw": [sys.executable, "-m", "nbgrader", "autograde", "trivial_hw", "--force"],
                    "exgen_hw": [sys.executable, "-m", "exgen.cli", "nbgrader", "autograde", "--course", str(course),
                                 "--assignment", "exgen_hw", "--force"]}
        times: dict[str, list[float]] = {"exgen_hw": [], "trivial_hw": []}
        static: list[float] = []
        for _ in range(args.rounds):
            for a in ("trivial_hw", "exgen_hw"):
                wall, out = _run(commands[a], course, env)
                times[a].append(wall / args.students)
                if a == "exgen_hw":
                    static.append(float(re.search(r"from their text in ([0-9.]+) s", out).group(1)) / args.students)
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from nbgrader.api import Gradebook

            with Gradebook(f"sqlite:///{course / 'gradebook.db'}", course_id=COURSE_ID) as gb:
                full = [gb.find_submission("exgen_hw", f"student{i:02d}").score for i in range(args.students)]
                max_score = gb.find_assignment("exgen_hw").max_score
        probe = subprocess.run([sys.executable, "-c", KERNEL_PROBE], cwd=course / "source" / "exgen_hw",
                               env=env, capture_output=True, text=True, check=True)
        k = json.loads(probe.stdout.strip().splitlines()[-1])
        imp_none = _import_time("pass", env)
        imp_rt = _import_time("import exgen.nbgrader.runtime", env)
        imp_sympy = _import_time("import sympy", env)
        imp_control = _import_time("import control", env)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    ours, base = statistics.median(times["exgen_hw"]), statistics.median(times["trivial_hw"])
    ratio = ours / base
    load1 = os.getloadavg()[0]
    lines = [
        (f"{args.students} submissions per assignment, {args.rounds} alternating autograde runs each; "
        f"{os.cpu_count()} CPUs, load average {load0:.1f} at the start, {load1:.1f} at the end"),
        (f"notebook: {cells} code cells ({k['questions']} questions, {k['questions']} test cells); every "
        f"submission scored {min(full):g}/{max_score:g}"),
        "",
        "| assignment | autograde s per submission (median) | runs |",
        "|---|---:|---|",
        f"| trivial cells | {base:.2f} | {', '.join(f'{t:.2f}' for t in times['trivial_hw'])} |",
        f"| exgen (default weekly set) | {ours:.2f} | {', '.join(f'{t:.2f}' for t in times['exgen_hw'])} |",
        (f"| of which: grading from the text | {statistics.median(static):.2f} | "
        f"{', '.join(f'{t:.2f}' for t in static)} |"),
        "",
        (f"overhead ratio exgen / trivial: {ratio:.2f}x (target < 1.5x: {'met' if ratio < 1.5 else 'NOT met'}); "
        f"{ours - base:+.2f} s per submission"),
        "",
        "in a student's kernel, self-checking (fresh interpreter, seconds; at autograde these cells do nothing):",
        (f"  import exgen.nbgrader.runtime {k['import']:.3f}; start (SymPy, the set and its banks) {k['start']:.3f}; "
        f"drawing the 6 variants {k['draw']:.3f}; showing them {k['show']:.3f}"),
        (f"  first check (forks the grading worker) {k['first_grade']:.3f}; each later check or grade "
        f"{1000 * k['rest']:.1f} ms; modules never imported: control, matplotlib, scipy "
        f"({'true' if not k['modules'] else 'FALSE: ' + ', '.join(k['modules'])})"),
        (f"interpreter start + import, best of 3: nothing {imp_none:.3f} s; exgen.nbgrader.runtime {imp_rt:.3f} s; "
        f"sympy {imp_sympy:.3f} s; control {imp_control:.3f} s (for comparison: never imported while grading)"),
    ]
    text = "\n".join(lines)
    print(text)
    if args.readme:
        write_readme(text)
    return 0


def write_readme(text: str) -> None:
    from readme_section import replace_figures

    section = """## autograde

`python bench/autograde.py` makes one nbgrader course with two assignments: the default weekly
set from `exgen nbgrader`, and the same notebook with every cell's code replaced by the cheapest
code of the same role (same cells, grade ids and points). Several students submit each: the
exgen release filled with each one's right literals (answers.json of `exgen nbgrader
solutions`), the trivial notebook as it is. Alternating rounds run `exgen nbgrader autograde`
(the grading from the notebooks' text, nbgrader autograde, the grades written to the gradebook
and the verdicts into the autograded notebooks) and plain `nbgrader autograde` on the trivial
one; the wall time is divided by the number of submissions (start-up is shared by the
submissions of a run). The ratio is our overhead: the wrapper's start (nbgrader's gradebook
API, SymPy, the banks), the grading from the text, drawing each student's statements and
writing the grades and the autograded notebooks (the exgen cells do nothing in an autograde
kernel). The kernel-side lines are what a student's own run costs (self-checks), in a fresh
interpreter.

Target (issues 5 and 14): overhead ratio under 1.5x, the grading from the text included.
`exgen nbgrader autograde` has a fixed start of about 8 s a run (nbgrader's gradebook API,
SymPy and the banks, matplotlib for the statements' figures) that the class shares: measured
with 4 submissions at load average 4, 1.76x (+2.71 s per submission, 0.35 s of it the grading
from the text); with 12, below.
"""
    replace_figures("autograde", section, text)


if __name__ == "__main__":
    sys.exit(main())
