"""Benchmark of `exgen generate`: N students x the default set, Markdown (problems and
solutions) and the answer key, every variant solved exactly and checked by its oracles.

    python bench/generate.py                 # 300 students, --jobs 1 and --jobs 2
    python bench/generate.py --students 100 --jobs 1 2 4 --set banks/sets/week-05.yaml
    python bench/generate.py --jobs 2 --baseline ea0e04b   # side by side with an older commit

Each run is a fresh process (imports included, as a user would see it); the table gives the
wall time and the peak resident memory of the main process and of its largest worker
(resource.getrusage). The outputs of all runs are compared: they must be byte-identical.

With ``--baseline REV`` each run of the current code is preceded by the same run of commit REV
(a git worktree, imported first through PYTHONPATH), so that both see the same machine: the
machine here drifts by a third in speed over an hour, which no recorded figure can tell apart
from a change in the code. The ratio is printed per --jobs value.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
# wall s of recorded runs (bench/README.md; 300 students, default set, md+json, this machine),
# for the "vs" lines: the first one, and the one before the background-blitted figures and
# the draws in rounds
BASELINES = {
    "the first recorded run": {1: 237.9, 2: 291.7},
    "the previous recorded run": {1: 146.3, 2: 77.9},
}


def _child(args) -> None:
    """One measured run (in its own process)."""
    try:  # a --baseline commit from before issue 10's move (tried first: the editable install
        # would otherwise complete an old tree's exgen package with today's exgen.commands)
        from exgen.generate import generate
    except ImportError:
        from exgen.commands.generate import generate

    t0 = time.perf_counter()
    summary = generate(
        [args.set] if args.set else [],
        count=args.students,
        seed="bench",
        formats=args.formats,
        out_dir=args.out,
        jobs=args.run_jobs,
        progress=False,
    )
    wall = time.perf_counter() - t0
    self_usage = resource.getrusage(resource.RUSAGE_SELF)
    kids_usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    me, kids = self_usage.ru_maxrss, kids_usage.ru_maxrss
    cpu = sum(u.ru_utime + u.ru_stime for u in (self_usage, kids_usage))
    digest = hashlib.sha256()
    for p in sorted(Path(args.out).rglob("*")):
        if p.is_file():
            digest.update(p.relative_to(args.out).as_posix().encode())
            digest.update(p.read_bytes())
    print(json.dumps({
        "inner_s": wall,
        "cpu_s": cpu,
        "loadavg": os.getloadavg()[0],
        "maxrss_main_kb": me,
        "maxrss_worker_kb": kids,
        "files": len(summary.all_files) + 1,
        "exercises": len(summary.exercises),
        "questions": summary.questions,
        "digest": digest.hexdigest(),
        "timings": summary.timings,
    }))


def _burn(n: int) -> int:
    total = 0
    for i in range(n):
        total += i * i
    return total


def parallel_efficiency(n: int = 20_000_000) -> float:
    """How much work 2 processes get done compared with 1 (2.0 on 2 idle cores): tells how much
    of the machine the benchmark really had."""
    from concurrent.futures import ProcessPoolExecutor

    t0 = time.perf_counter()
    _burn(n)
    one = time.perf_counter() - t0
    with ProcessPoolExecutor(2) as pool:
        pool.submit(_burn, 1).result()  # start the workers first
        t0 = time.perf_counter()
        list(pool.map(_burn, [n, n]))
        two = time.perf_counter() - t0
    return 2 * one / two


def _sources_digest() -> str:
    """A hash of the code and banks: a benchmark is void if they change while it runs."""
    h = hashlib.sha256()
    for folder, pattern in (("exgen", "**/*.py"), ("grader", "**/*.py"), ("banks", "**/*.yaml")):
        for p in sorted((REPO / folder).glob(pattern)):
            h.update(p.relative_to(REPO).as_posix().encode())
            h.update(p.read_bytes())
    return h.hexdigest()


def _run_child(args, jobs: int, out: Path, tree: Path | None) -> dict | None:
    """One measured run in a fresh process, of the current code or of the worktree `tree`."""
    cmd = [sys.executable, __file__, "--child", "--run-jobs", str(jobs), "--out", str(out),
           "--students", str(args.students), "--formats", args.formats]
    if args.set:
        cmd += ["--set", args.set]
    env = dict(os.environ)
    if tree is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(tree)] + [p for p in [env.get("PYTHONPATH")] if p])
        env["EXGEN_BANKS"] = str(tree / "banks")
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tree or REPO, env=env)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        return None
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    data.update(jobs=jobs, wall_s=wall)
    return data


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--students", type=int, default=300)
    ap.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--set", default=None, help="a set recipe (default: the shipped default set)")
    ap.add_argument("--formats", default="md,json")
    ap.add_argument("--baseline", metavar="REV", help="also run commit REV, alternating, and print the ratios")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--run-jobs", type=int, default=1, help=argparse.SUPPRESS)
    ap.add_argument("--out", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        _child(args)
        return 0

    rows, base_rows = [], []
    sources = _sources_digest()
    efficiency_before = parallel_efficiency()
    with tempfile.TemporaryDirectory(prefix="exgen-bench-") as tmp:
        base_tree = None
        if args.baseline:
            base_tree = Path(tmp) / "baseline"
            made = subprocess.run(["git", "worktree", "add", "--detach", "-q", str(base_tree), args.baseline],
                                  cwd=REPO, capture_output=True, text=True)
            if made.returncode != 0:
                sys.stderr.write(f"--baseline {args.baseline}: {made.stderr.strip()}\n")
                return 2
        try:
            for jobs in args.jobs:
                trees = ([("baseline", base_tree)] if base_tree else []) + [("current", None)]
                for label, tree in trees:
                    out = Path(tmp) / f"{label}-jobs{jobs}"
                    data = _run_child(args, jobs, out, tree)
                    if data is None:
                        return 1
                    (base_rows if tree else rows).append(data)
        finally:
            if base_tree is not None:
                subprocess.run(["git", "worktree", "remove", "--force", str(base_tree)], cwd=REPO,
                               capture_output=True)
    efficiency = (efficiency_before + parallel_efficiency()) / 2
    first = rows[0]
    print(f"exgen generate: {args.students} students x {first['exercises']} exercises "
          f"({first['questions']} questions), formats {args.formats}; {os.cpu_count()} CPUs; "
          f"2 processes did {efficiency:.2f}x the work of 1 here (2.00 when 2 cores are free)")
    code = "  code" if base_rows else ""
    print(f"{'jobs':>4}  {'wall s':>7}  {'generate s':>10}  {'CPU s':>6}  {'peak MB main':>12}  "
          f"{'peak MB worker':>14}  {'files':>5}  {'load':>4}{code}")
    labelled = [(r, args.baseline) for r in base_rows] + [(r, "current" if base_rows else "") for r in rows]
    for r, label in sorted(labelled, key=lambda rl: (rl[0]["jobs"], rl[1] != args.baseline)):
        print(f"{r['jobs']:>4}  {r['wall_s']:>7.1f}  {r['inner_s']:>10.1f}  {r['cpu_s']:>6.1f}  "
              f"{r['maxrss_main_kb'] / 1024:>12.0f}  {r['maxrss_worker_kb'] / 1024:>14.0f}  {r['files']:>5}  "
              f"{r['loadavg']:>4.1f}{'  ' + label if label else ''}")
    for r in rows:
        phases = ", ".join(f"{k} {v:.1f} s" for k, v in r["timings"].items())
        print(f"  --jobs {r['jobs']}: {phases}")
    for b, r in zip(base_rows, rows):
        print(f"side by side, --jobs {r['jobs']}: {args.baseline} {b['wall_s']:.1f} s -> current "
              f"{r['wall_s']:.1f} s wall ({b['wall_s'] / r['wall_s']:.2f}x), CPU {b['cpu_s']:.1f} -> "
              f"{r['cpu_s']:.1f} s ({b['cpu_s'] / r['cpu_s']:.2f}x)")
    print("wall s: the whole process (imports included); generate s: inside generate(); CPU s: user+system "
          "of the process and its workers; load: 1-minute load average at the end (other work on the machine)")
    if args.students == 300 and not args.set and args.formats == "md,json":
        for name, walls in BASELINES.items():
            ratios = [f"--jobs {r['jobs']} {walls[r['jobs']] / r['wall_s']:.1f}x faster "
                      f"({walls[r['jobs']]:.0f} s -> {r['wall_s']:.0f} s)"
                      for r in rows if r["jobs"] in walls]
            if ratios:
                print(f"vs {name}: " + "; ".join(ratios))
    if _sources_digest() != sources:
        print("the code or the banks changed during the benchmark: run it again")
        return 1
    same = len({r["digest"] for r in rows}) == 1
    print("outputs byte-identical across --jobs: " + ("yes" if same else "NO"))
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
