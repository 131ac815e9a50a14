"""Autograde time per submission of an `exgen nbgrader` assignment, side by side with an
assignment of the same cells made trivial, in the same course, with real nbgrader.

    python bench/autograde.py                 # 4 submissions per assignment, 3 rounds
    python bench/autograde.py --readme        # also rewrite the "autograde" section of bench/README.md

The trivial assignment is the generated notebook with every cell's code replaced by the
cheapest code of the same role (the id cell and setup cell `x = 0`, each statement cell
`pass`, each answer cell a solution region assigning 1, each test cell `assert` + the points
as a float): same number of cells, same grade ids and points, same nbgrader pipeline, so the
difference is what our cells cost (imports, drawing the variants, grading). Rounds alternate
the two assignments so that a change in the machine's load hits both. The kernel-side
breakdown (imports, drawing, first and later grading) is measured in a fresh interpreter in
the assignment's folder, as a kernel would run it.
"""

from __future__ import annotations

import argparse
import json
import os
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


def _run(args, cwd, env) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, args))} failed:\n{proc.stderr[-2000:]}")
    return elapsed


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
from exgen.nbgrader.runtime import start, show, check, grade, solution
t1 = time.perf_counter()
hw = start("probe-student", show=False)
t2 = time.perf_counter()
for e in hw._entries:
    hw.variant(e)
t3 = time.perf_counter()
import __main__
with contextlib.redirect_stdout(io.StringIO()):
    for e in hw._entries:
        show(e)
    t4 = time.perf_counter()
    qs = list(hw.questions)
    for q in qs:
        setattr(__main__, hw.questions[q]["variable"], solution(q))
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
    ap.add_argument("--students", type=int, default=4, help="submissions per assignment")
    ap.add_argument("--rounds", type=int, default=3, help="autograde runs per assignment (alternating)")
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
        for a in ("exgen_hw", "trivial_hw"):
            _run([sys.executable, "-m", "nbgrader", "generate_assignment", a, "--force"], course, env)
            src = nbformat.read(course / "source" / a / f"{a}.ipynb", 4)
            for i in range(args.students):
                folder = course / "submitted" / f"student{i:02d}" / a
                folder.mkdir(parents=True, exist_ok=True)
                nbformat.write(src, folder / f"{a}.ipynb")
        times: dict[str, list[float]] = {"exgen_hw": [], "trivial_hw": []}
        for _ in range(args.rounds):
            for a in ("trivial_hw", "exgen_hw"):
                wall = _run([sys.executable, "-m", "nbgrader", "autograde", a, "--force"], course, env)
                times[a].append(wall / args.students)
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
        f"{args.students} submissions per assignment, {args.rounds} alternating autograde runs each; "
        f"{os.cpu_count()} CPUs, load average {load0:.1f} at the start, {load1:.1f} at the end",
        f"notebook: {cells} code cells ({k['questions']} questions, {k['questions']} test cells); every "
        f"submission scored {min(full):g}/{max_score:g}",
        "",
        "| assignment | autograde s per submission (median) | runs |",
        "|---|---:|---|",
        f"| trivial cells | {base:.2f} | {', '.join(f'{t:.2f}' for t in times['trivial_hw'])} |",
        f"| exgen (default weekly set) | {ours:.2f} | {', '.join(f'{t:.2f}' for t in times['exgen_hw'])} |",
        "",
        f"overhead ratio exgen / trivial: {ratio:.2f}x (target < 1.5x: {'met' if ratio < 1.5 else 'NOT met'}); "
        f"{ours - base:+.2f} s per submission",
        "",
        "in the kernel (fresh interpreter, seconds):",
        f"  import exgen.nbgrader.runtime {k['import']:.3f}; start (SymPy, the set and its banks) {k['start']:.3f}; "
        f"drawing the 6 variants {k['draw']:.3f}; showing them {k['show']:.3f}",
        f"  first check (forks the grading worker) {k['first_grade']:.3f}; each later check or grade "
        f"{1000 * k['rest']:.1f} ms; modules never imported: control, matplotlib, scipy "
        f"({'true' if not k['modules'] else 'FALSE: ' + ', '.join(k['modules'])})",
        f"interpreter start + import, best of 3: nothing {imp_none:.3f} s; exgen.nbgrader.runtime {imp_rt:.3f} s; "
        f"sympy {imp_sympy:.3f} s; control {imp_control:.3f} s (for comparison: never imported while grading)",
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
code of the same role (same cells, grade ids and points). It submits the source notebook of each
as several students, runs `nbgrader autograde` for each assignment in alternating rounds, and
divides the wall time by the number of submissions (nbgrader's own start-up is shared by the
submissions of a run). The ratio is our overhead: importing SymPy and the banks, drawing the
student's variants, and grading each answer in a bounded worker. The kernel-side line breaks
that cost down in a fresh interpreter.

Target (issue 5): overhead ratio under 1.5x.
"""
    replace_figures("autograde", section, text)


if __name__ == "__main__":
    sys.exit(main())
