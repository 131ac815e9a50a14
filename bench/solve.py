"""Benchmark: exact Routh table + stability range in one parameter vs the straightforward SymPy
approach, on the same fixed, seeded one-parameter polynomials of degree 3..8.

    python bench/solve.py [--per-degree 20] [--timeout 10] [--write]

* ours: `exgen.engine.stability.stability_range(p, s, K)` (critical gains from a0, an and the Hurwitz
  determinant, one exact Routh test per interval, crossing frequencies, and the Routh table in K
  for display), timed in this process;
* naive: the Routh first column in K with `sympy.cancel` on every entry, then
  `sympy.reduce_inequalities([c > 0 for c in column], K)`, run in a child process per
  polynomial with a per-case timeout (a case past the timeout counts as "timeout", is left out
  of the naive median, and the rest of a degree is skipped once half of its first five cases
  timed out).

The two answers are compared as sets of reals (every boundary point of either set and a point
inside every piece between them, decided exactly where possible and else at 50 digits);
disagreements are listed with the point where they differ. `--write` puts the table in the
"solve" section of bench/README.md (between the solve markers; other sections are left alone).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import random
import statistics
import sys
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "support"))
sys.path.insert(0, ROOT)

import sympy  # noqa: E402
from sympy import Interval, Poly, S, Symbol, Union  # noqa: E402

from gen_stability import random_family  # noqa: E402

s = Symbol("s")
K = Symbol("K")

LABELS_USED = ("loop", "affine", "quadratic", "isolated", "product")


def polynomials(per_degree: int, seed: int = 20240611):
    """A fixed seeded set: per_degree polynomials of each degree 3..8 in s (leading coefficient 1
    or a positive constant, polynomial coefficients in K, as the naive approach needs)."""
    out = {}
    for n in range(3, 9):
        rng = random.Random(seed + n)
        ps = []
        while len(ps) < per_degree:
            p, label = random_family(rng, n)
            if label not in LABELS_USED:
                continue
            ps.append((p.as_expr(), label))
        out[n] = ps
    return out


# ---- the naive approach -----------------------------------------------------------------------


def naive_first_column(p):
    P = Poly(p, s)
    a = P.all_coeffs()
    n = len(a) - 1
    r0 = a[0::2]
    r1 = a[1::2]
    width = len(r0)
    r1 = r1 + [0] * (width - len(r1))
    rows = [r0, r1]
    for _ in range(n - 1):
        A, B = rows[-2], rows[-1]
        if sympy.cancel(B[0]) == 0:
            raise ValueError("zero first element (the naive approach has no special cases)")
        new = [sympy.cancel((B[0] * A[i + 1] - A[0] * B[i + 1]) / B[0]) for i in range(width - 1)] + [0]
        rows.append(new)
    return [r[0] for r in rows[: n + 1]]


def naive_solve(p):
    col = naive_first_column(p)
    conds = [c > 0 for c in col if not (c.is_number and c > 0)]
    if any(c == sympy.false for c in conds):
        return S.EmptySet
    conds = [c for c in conds if c != sympy.true]
    if not conds:
        return S.Reals
    sol = sympy.reduce_inequalities(conds, K)
    return sol.as_set() if sol not in (sympy.true, sympy.false) else (S.Reals if sol else S.EmptySet)


def _child(p_str, q):
    try:
        p = sympy.sympify(p_str, locals={"s": s, "K": K})
        t0, c0 = time.perf_counter(), time.process_time()
        res = naive_solve(p)
        dt = (time.perf_counter() - t0, time.process_time() - c0)
        q.put(("ok", dt, res))  # SymPy objects pickle
    except Exception as exc:  # the naive approach may simply fail
        q.put(("error", 0.0, f"{type(exc).__name__}: {exc}".splitlines()[0][:160]))


def run_naive(p, timeout):
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    proc = ctx.Process(target=_child, args=(sympy.sstr(p), q))
    proc.start()
    proc.join(timeout)
    if proc.is_alive():
        proc.kill()
        proc.join()
        return "timeout", None, None
    try:
        status, dt, payload = q.get(timeout=5)
    except Exception:
        return "error", None, "no result"
    if status == "ok":
        return "ok", dt, payload
    return "error", None, payload


# ---- ours -------------------------------------------------------------------------------------


def ours(p):
    from exgen.engine.stability import stability_range

    t0, c0 = time.perf_counter(), time.process_time()
    r = stability_range(p, s, K)
    return (time.perf_counter() - t0, time.process_time() - c0), r


def spans_to_set(spans):
    parts = [Interval(sp.lo, sp.hi, not sp.lo_closed, not sp.hi_closed) for sp in spans]
    return Union(*parts) if parts else S.EmptySet


def compare_sets(a, b):
    """None if the sets agree, else a point where they differ."""
    pts = set()
    for X in (a, b):
        pts |= {x for x in X.boundary if x.is_finite} if X not in (S.EmptySet,) else set()
    pts = sorted(pts, key=lambda x: sympy.N(x, 50))
    probes = list(pts)
    if pts:
        probes.append(pts[0] - 1)
        probes.append(pts[-1] + 1)
        for x, y in zip(pts, pts[1:]):
            probes.append((x + y) / 2)
    else:
        probes.append(sympy.Integer(0))
    for x in probes:
        ina = a.contains(x)
        inb = b.contains(x)
        if ina not in (sympy.true, sympy.false) or inb not in (sympy.true, sympy.false):
            xv = sympy.N(x, 50)
            ina, inb = a.contains(xv), b.contains(xv)
        if bool(ina) != bool(inb):
            return x
    return None


def fmt_ms(x):
    return "-" if x is None else (f"{x * 1000:.1f}" if x < 10 else f"{x:.0f} s")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-degree", type=int, default=20)
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--write", action="store_true", help="write the table into bench/README.md")
    args = ap.parse_args(argv)

    from exgen.engine.stability import stability_range

    stability_range(s ** 3 + 5 * s ** 2 + (K - 6) * s + K, s, K)  # warm caches/imports
    sets = polynomials(args.per_degree)
    lines = []
    disagreements = []
    failures = []
    header = ("| degree | n | ours median wall / CPU (ms) | ours max wall (ms) | naive median wall / CPU (ms) "
              "| ratio naive/ours (CPU) | naive timeouts | naive errors | disagreements |")
    lines.append(header)
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for n, ps in sets.items():
        t_ours, t_naive, t_pair = [], [], []
        timeouts = errors = disagree = 0
        skipped = 0
        for idx, (p, label) in enumerate(ps):
            dt, r = ours(p)
            t_ours.append(dt)
            if idx >= 5 and timeouts * 2 >= 5 and timeouts >= idx // 2:
                skipped += 1
                continue
            status, dtn, res = run_naive(p, args.timeout)
            if status == "timeout":
                timeouts += 1
                continue
            if status == "error":
                errors += 1
                failures.append((n, label, sympy.sstr(p), res))
                continue
            t_naive.append(dtn)
            t_pair.append((dt, dtn))
            x = compare_sets(spans_to_set(r.set), res)
            if x is not None:
                disagree += 1
                disagreements.append((n, label, sympy.sstr(p), r.set_text, sympy.sstr(res), sympy.sstr(x)))
        med_o = statistics.median(t[0] for t in t_ours)
        med_oc = statistics.median(t[1] for t in t_ours)
        med_n = statistics.median(t[0] for t in t_naive) if t_naive else None
        med_nc = statistics.median(t[1] for t in t_naive) if t_naive else None
        ratio = statistics.median([b[1] / a[1] for a, b in t_pair]) if t_pair else None
        to_txt = f"{timeouts}" + (f" (+{skipped} skipped)" if skipped else "")
        lines.append(f"| {n} | {len(ps)} | {fmt_ms(med_o)} / {fmt_ms(med_oc)} | {fmt_ms(max(t[0] for t in t_ours))} | "
                     f"{fmt_ms(med_n)} / {fmt_ms(med_nc)} | "
                     f"{'-' if ratio is None else f'{ratio:.0f}x'} | {to_txt} | {errors} | {disagree} |")
        print(lines[-1], flush=True)
    print()
    print("\n".join(lines))
    if disagreements:
        print("\ndisagreements (degree, family, polynomial, ours, naive, a point where they differ):")
        for d in disagreements:
            print("  ", *d, sep=" | ")
    if failures:
        print("\nnaive failures:")
        for f in failures:
            print("  ", *f, sep=" | ")
    if args.write:
        write_readme(lines, disagreements, failures, args)
    return 0


def write_readme(lines, disagreements, failures, args):
    from readme_section import replace_section

    body = [
        "## solve",
        "",
        "`python bench/solve.py --write` times `exgen.engine.stability.stability_range` (exact critical gains",
        "from a0, an and the Hurwitz determinant, one exact Routh test per interval, crossing",
        "frequencies, and the Routh table in K for display) against the straightforward SymPy approach",
        "(Routh first column in K with `cancel`, then `reduce_inequalities` over `column > 0`) on the",
        f"same fixed, seeded polynomials ({args.per_degree} per degree, families loop 1 + K G(s), affine and",
        "quadratic in K, an isolated excluded point, products of factors in K; leading coefficient",
        "constant). The naive approach runs in a child process per case with a",
        f"{args.timeout:g} s timeout (wall clock); its time is measured inside the child. The ratio is the",
        "median of the per-polynomial CPU-time ratios over the cases where the naive approach finished.",
        "CPU time is given beside wall time because the machine is shared (load average"
        f" {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores when these figures were taken).",
        "",
        *lines,
        "",
    ]
    if disagreements:
        body.append("Where the answers differ (the exact answer is checked by the numeric oracle in the tests):")
        body.append("")
        for n, label, p, o, nv, x in disagreements:
            body.append(f"- degree {n} ({label}): `{p}`: ours `{o}`, naive `{nv}`, e.g. at K = `{x}`")
        body.append("")
    else:
        body.append("The two answers agree on every case where the naive approach finished.")
        body.append("")
    body.append("The naive median is over the cases it finished: biased low wherever the timeout column is")
    body.append("not zero.")
    body.append("")
    if failures:
        by_msg: dict = {}
        for n, label, p, msg in failures:
            by_msg.setdefault(msg, []).append((n, label, p))
        body.append(f"The naive approach failed on {len(failures)} of the polynomials (it has no special"
                    " cases; the exact engine handles them with epsilon or an auxiliary polynomial):")
        body.append("")
        for msg, cases in by_msg.items():
            degs = ", ".join(str(d) for d in sorted({c[0] for c in cases}))
            body.append(f"- {len(cases)} x `{msg}` (degrees {degs}), e.g. `{min(cases, key=lambda c: len(c[2]))[2]}`")
        body.append("")
    replace_section("solve", "\n".join(body))


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.exit(130)
    except Exception:
        traceback.print_exc()
        sys.exit(1)
