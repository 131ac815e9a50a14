"""Run one benchmark script on an older commit and on the current code, alternately, and print
the ratio of each figure it reports.

    python bench/side_by_side.py a068192 grade.py --n 4000 --naive 300
    python bench/side_by_side.py a068192 --rounds 3 solve.py --per-degree 10

The machine here drifts by a third in speed over an hour, so a figure recorded earlier cannot
tell a change of the code from a change of the machine; runs that alternate can. The script is
always today's `bench/<script>` (the same harness on both sides); the older commit is checked
out in a temporary git worktree and imported first through PYTHONPATH. Each figure is read from
the script's output with a regular expression (FIGURES below, or `--figure NAME=REGEX`, one
number group); a ratio above 1 means the current code is faster (old / new for times, new / old
for rates).
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# script -> [(figure, regex with one number group, "time" or "rate")]
FIGURES = {
    "batch.py": [
        ("grader grade wall s", r"^grader grade: ([\d.]+) s wall", "time"),
        ("grader grade CPU s", r"^grader grade: [\d.]+ s wall, ([\d.]+) s CPU", "time"),
    ],
    "serve.py": [
        ("p50 ms of a check", r" p50 (\d+) ms,", "time"),
        ("p99 ms of a check", r" p99 (\d+) ms,", "time"),
        ("checks/s", r" (\d+) checks/s", "rate"),
        ("server CPU s", r"CPU: server ([\d.]+) s", "time"),
    ],
    "grade.py": [
        ("answers/s over the corpus", r"^grader: ([\d.]+) answers/s over the corpus", "rate"),
        ("p50 ms, all symbolic", r"^\| \*\*all symbolic\*\* \| \d+ \| ([\d.]+) \|", "time"),
        ("p99 ms, all symbolic", r"^\| \*\*all symbolic\*\* \| \d+ \| [\d.]+ \| ([\d.]+) \|", "time"),
    ],
}


def run(script: str, args: list[str], tree: Path | None) -> str:
    env = dict(os.environ)
    if tree is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(tree)] + [p for p in [env.get("PYTHONPATH")] if p])
        env["EXGEN_BANKS"] = str(tree / "banks")
    proc = subprocess.run([sys.executable, str(REPO / "bench" / script), *args], cwd=tree or REPO,
                          env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{script} failed on {'the baseline' if tree else 'the current code'}:\n"
                         f"{proc.stderr[-3000:]}")
    return proc.stdout


def figures_of(text: str, patterns) -> dict[str, float]:
    found = {}
    for name, regex, _ in patterns:
        m = re.search(regex, text, re.M)
        if m:
            found[name] = float(m.group(1))
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("baseline", metavar="REV", help="the older commit")
    ap.add_argument("--rounds", type=int, default=2, help="runs of each side, alternating (default 2)")
    ap.add_argument("--figure", action="append", default=[], metavar="NAME=REGEX",
                    help="an extra figure to read (a time: lower is better)")
    ap.add_argument("script", help="a script of bench/, e.g. grade.py")
    ap.add_argument("args", nargs=argparse.REMAINDER, help="its arguments")
    args = ap.parse_args(argv)
    patterns = list(FIGURES.get(args.script, []))
    for extra in args.figure:
        name, _, regex = extra.partition("=")
        patterns.append((name, regex, "time"))
    if not patterns:
        ap.error(f"no figures known for {args.script}: give --figure NAME=REGEX")

    values: dict[str, dict[str, list[float]]] = {"baseline": {}, "current": {}}
    with tempfile.TemporaryDirectory(prefix="exgen-side-") as tmp:
        tree = Path(tmp) / "baseline"
        made = subprocess.run(["git", "worktree", "add", "--detach", "-q", str(tree), args.baseline],
                              cwd=REPO, capture_output=True, text=True)
        if made.returncode != 0:
            print(f"{args.baseline}: {made.stderr.strip()}", file=sys.stderr)
            return 2
        try:
            for _ in range(args.rounds):
                for side, where in (("baseline", tree), ("current", None)):
                    for name, value in figures_of(run(args.script, args.args, where), patterns).items():
                        values[side].setdefault(name, []).append(value)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO, capture_output=True)

    print(f"{args.script} {' '.join(args.args)}: {args.baseline} vs current, {args.rounds} alternating "
          f"rounds, median of each; {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
    print(f"{'figure':<28} {args.baseline:>10} {'current':>10} {'ratio':>7}")
    for name, _, sense in patterns:
        old, new = values["baseline"].get(name), values["current"].get(name)
        if not old or not new:
            print(f"{name:<28} {'-':>10} {'-':>10}   (not in the output)")
            continue
        o, n = statistics.median(old), statistics.median(new)
        ratio = (n / o) if sense == "rate" else (o / n)
        print(f"{name:<28} {o:>10.2f} {n:>10.2f} {ratio:>6.2f}x")
    print("ratio: above 1, the current code is faster (old/new for times, new/old for rates)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
