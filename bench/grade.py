"""Benchmark of the grader in batch, side by side with the naive SymPy approach.

    python bench/grade.py                 # 10,000 answers, naive on a 1,500-answer sample
    python bench/grade.py --n 2000 --naive 600 --jobs 2
    python bench/grade.py --readme        # also rewrite the "grade" section of bench/README.md

What it does:

1. generates, from a seed, answers of six types (number, set, expression, tf, polynomial,
   assignments) with their specs: right (in several equivalent forms, some in Portuguese with a
   decimal comma), wrong, a known mistake of the spec, and malformed (typos; and hostile input:
   huge powers, factorials, deep nesting, 200 KB sums, attribute-walking code);
2. grades all of them with ``grader.evaluate`` in a persistent ``grader.sandbox.Pool`` (what
   ``grader grade`` does): answers per second, p50/p99 latency per type (measured around
   ``evaluate`` inside the worker; the pool's own per-task cost is measured apart);
3. runs the naive approach (``sympify`` both texts, ``simplify(a - b) == 0``) on a stratified
   sample of the non-hostile answers, in the same kind of pool and with the same number of
   workers, and the grader again on that same sample: throughput of each, latency, and the
   agreement of the two verdicts;
4. grades the labelled corpus of student answers (tests/data/corpus: written and labelled by
   people who had not read the grader) in the same pool and prints its agreement with the
   labels per answer type (an answer not graded right -- unreadable, asked to be rewritten,
   an internal error, a timeout -- counts as not accepted).

The naive approach calls ``eval`` (through ``sympify``). It runs here ONLY on text this script
generated itself, never on student input, and never on the hostile part of the corpus.
"""

from __future__ import annotations

import argparse
import os
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader.sandbox import Pool, Timeout  # noqa: E402

TYPES = ("number", "set", "expression", "tf", "polynomial", "assignments")
SYMBOLIC = ("expression", "tf", "polynomial")

HOSTILE = [
    "9^9^9^9", "2^(10^10)", "factorial(10^7)", "(s+1)^100000", "10^10^10",
    "(" * 5000 + "1" + ")" * 5000, "1+" * 100_000 + "1", "s*" * 60_000 + "s",
    "__import__('os').system('echo owned')", "().__class__.__bases__[0].__subclasses__()",
    "lambda: 1", "exec('1')", "K\x00 > 1", "\u202e1 + 1", "9" * 5000,
]
TYPOS = ["7.5.3", "1//2", "2 +* 3", "(s+1", "K >", "abc(", "s^^2", "", "?", "K_P == 9"]


def _dec(fr: Fraction) -> str | None:
    """A terminating decimal form of a fraction, or None."""
    for digits in range(0, 6):
        scaled = fr * 10**digits
        if scaled.denominator == 1:
            n = scaled.numerator
            if digits == 0:
                return str(n)
            sign = "-" if n < 0 else ""
            s = str(abs(n)).rjust(digits + 1, "0")
            return f"{sign}{s[:-digits]}.{s[-digits:]}"
    return None


def _pt(text: str) -> str:
    return text.replace(".", ",")


def gen_number(rng):
    value = Fraction(rng.randint(1, 60), rng.choice([1, 2, 4, 5, 8]))
    if value.denominator == 1:
        value += Fraction(1, 2)
    inverse = 1 / value
    spec = {"type": "number", "expected": str(value),
            "mistakes": [{"expected": str(inverse), "note": "mistake:inverted", "score": 0,
                          "feedback": {"en": "inverted", "pt": "invertido"}}]}
    dec = _dec(value)
    rights = [(str(value), "en"), (dec, "en"), (_pt(dec), "pt"),
              (f"({value.numerator})/({value.denominator})", "en"),
              (f"{2 * value.numerator}/{2 * value.denominator}", "en")]
    naive_expected = str(value)
    return spec, naive_expected, {
        "right": rights,
        "wrong": [(str(value + 1), "en"), (_dec(value * 2) or str(value * 2), "en")],
        "mistake": [(str(inverse), "en"), (_dec(inverse) or str(inverse), "en")],
    }


def gen_set(rng):
    lo = Fraction(rng.randint(1, 40), rng.choice([1, 2, 4]))
    dec = _dec(lo)
    if rng.random() < 0.5:
        spec = {"type": "set", "expected": f"({lo}, oo)", "variable": "K", "names": ["K"],
                "mistakes": [{"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                              "score": 0, "feedback": {"en": "only a0 > 0", "pt": "só a0 > 0"}}]}
        rights = [(f"K > {dec}", "en"), (f"({lo}, oo)", "en"), (f"]{_pt(dec)}; +∞[", "pt"),
                  (f"{dec} < K", "en"), (f"K > {_pt(dec)}", "pt")]
        wrong = [(f"K >= {dec}", "en"), (f"({lo + 1}, oo)", "en"), (f"K < {dec}", "en")]
        naive_expected = f"({lo}, oo)"
    else:
        hi = lo + rng.randint(1, 30)
        hdec = _dec(hi)
        spec = {"type": "set", "expected": f"({lo}, {hi})", "variable": "K", "names": ["K"],
                "mistakes": [{"expected": f"(0, {hi})", "note": "mistake:positive-coefficients",
                              "score": 0, "feedback": {"en": "only a0 > 0", "pt": "só a0 > 0"}}]}
        rights = [(f"{dec} < K < {hdec}", "en"), (f"({lo}, {hi})", "en"),
                  (f"]{_pt(dec)}; {_pt(hdec)}[", "pt"), (f"K > {dec} and K < {hdec}", "en")]
        wrong = [(f"[{dec}, {hdec}]", "en"), (f"({lo}, {hi + 1})", "en"), (f"K > {dec}", "en")]
        naive_expected = f"({lo}, {hi})"
    return spec, naive_expected, {
        "right": rights, "wrong": wrong,
        "mistake": [(spec["mistakes"][0]["expected"], "en"),
                    ("K > 0" if spec["expected"].endswith("oo)") else f"0 < K < {_dec(hi)}",
                     "en")],
    }


def gen_expression(rng):
    a, b = rng.randint(1, 9), rng.randint(2, 12)
    if rng.random() < 0.5:
        spec = {"type": "expression", "expected": f"K*(s + {a})/(s*(s + {b}))",
                "names": ["K", "s"],
                "mistakes": [{"expected": f"K*(s - {a})/(s*(s + {b}))", "note": "mistake:sign",
                              "score": 0, "feedback": {"en": "sign", "pt": "sinal"}}]}
        rights = [(f"K(s+{a})/(s(s+{b}))", "en"), (f"K*(s + {a})/(s^2 + {b}*s)", "en"),
                  (f"K/(s+{b}) + {a}*K/(s*(s+{b}))", "en"),
                  (f"(K*s + {a}*K)/(s**2 + {b}*s)", "en")]
        wrong = [(f"K*(s + {a + 1})/(s*(s + {b}))", "en"), (f"K*(s + {a})/(s + {b})", "en")]
        mistake = [(f"K*(s - {a})/(s*(s + {b}))", "en"), (f"(K s - {a} K)/(s^2 + {b} s)", "en")]
    else:
        spec = {"type": "expression", "expected": f"K*exp(-{a}*t)*sin({b}*t)",
                "names": ["K", "t"],
                "mistakes": [{"expected": f"K*exp({a}*t)*sin({b}*t)", "note": "mistake:sign",
                              "score": 0, "feedback": {"en": "sign", "pt": "sinal"}}]}
        rights = [(f"K e^(-{a} t) sin({b} t)", "en"), (f"K*sin({b}*t)*exp(-{a}*t)", "en"),
                  (f"K*sin({b}*t)/exp({a}*t)", "en")]
        wrong = [(f"K*exp(-{a}*t)*cos({b}*t)", "en"), (f"K*exp(-{a + 1}*t)*sin({b}*t)", "en")]
        mistake = [(f"K*exp({a}*t)*sin({b}*t)", "en"), (f"K e^({a} t) sin({b} t)", "en")]
    return spec, spec["expected"], {"right": rights, "wrong": wrong, "mistake": mistake}


def gen_tf(rng):
    p1, p2 = rng.sample(range(1, 10), 2)
    k = rng.randint(1, 20)
    c1, c0 = p1 + p2, p1 * p2 + k
    spec = {"type": "tf", "expected": f"{k}/(s^2 + {c1}*s + {c0})",
            "mistakes": [{"expected": f"{k}/((s + {p1})*(s + {p2}))", "note": "mistake:open-loop",
                          "score": 0, "feedback": {"en": "open loop", "pt": "malha aberta"}}]}
    rights = [(f"{k}/((s+{p1})(s+{p2}) + {k})", "en"), (f"{k}/(s^2+{c1}s+{c0})", "en"),
              (f"{2 * k}/(2s^2 + {2 * c1}s + {2 * c0})", "en"),
              (f"{k}/(s**2 + {c1}*s + {c0})", "en")]
    wrong = [(f"{k}/(s^2 + {c1}*s + {c0 + 1})", "en"), (f"{k + 1}/(s^2 + {c1}*s + {c0})", "en"),
             (f"{k}*s/(s^2 + {c1}*s + {c0})", "en")]
    mistake = [(f"{k}/((s+{p1})(s+{p2}))", "en"), (f"{k}/(s^2 + {c1}s + {p1 * p2})", "en")]
    return spec, spec["expected"], {"right": rights, "wrong": wrong, "mistake": mistake}


def gen_polynomial(rng):
    r = rng.sample(range(1, 9), 3)
    c2, c1, c0 = sum(r), r[0] * r[1] + r[0] * r[2] + r[1] * r[2], r[0] * r[1] * r[2]
    spec = {"type": "polynomial", "expected": f"s^3 + {c2}*s^2 + {c1}*s + {c0}",
            "mistakes": [{"expected": f"s^3 - {c2}*s^2 + {c1}*s - {c0}",
                          "note": "mistake:root-signs", "score": 0,
                          "feedback": {"en": "roots vs poles", "pt": "sinais das raízes"}}]}
    rights = [(f"(s+{r[0]})(s+{r[1]})(s+{r[2]})", "en"),
              (f"{c0} + {c1} s + {c2} s^2 + s^3", "en"),
              (f"(s + {r[0]})*(s^2 + {r[1] + r[2]}*s + {r[1] * r[2]})", "en")]
    wrong = [(f"s^3 + {c2}*s^2 + {c1}*s + {c0 + 1}", "en"),
             (f"(s+{r[0]})(s+{r[1]})(s+{r[2] + 1})", "en")]
    mistake = [(f"(s-{r[0]})(s-{r[1]})(s-{r[2]})", "en"),
               (f"s^3 - {c2} s^2 + {c1} s - {c0}", "en")]
    return spec, spec["expected"], {"right": rights, "wrong": wrong, "mistake": mistake}


def gen_assignments(rng):
    kp, kd = rng.randint(1, 40), rng.randint(1, 10)
    if kp == kd:
        kp += 1
    spec = {"type": "assignments", "expected": {"K_P": str(kp), "K_D": str(kd)},
            "names": ["K_P", "K_D"], "aliases": {"Kp": "K_P", "Kd": "K_D"},
            "mistakes": [{"expected": {"K_P": str(kd), "K_D": str(kp)}, "note": "mistake:swapped",
                          "score": 0, "feedback": {"en": "swapped", "pt": "trocados"}}]}
    rights = [(f"K_P = {kp}, K_D = {kd}", "en"), (f"K_D = {kd}, K_P = {kp}", "en"),
              (f"Kp = {kp}, Kd = {kd}", "en"), (f"K_P = {kp}; K_D = {kd}", "pt")]
    wrong = [(f"K_P = {kp + 1}, K_D = {kd}", "en"), (f"K_P = {kp}", "en")]
    mistake = [(f"K_P = {kd}, K_D = {kp}", "en")]
    return spec, f"K_P = {kp}, K_D = {kd}", {"right": rights, "wrong": wrong, "mistake": mistake}


GENERATORS = {"number": gen_number, "set": gen_set, "expression": gen_expression, "tf": gen_tf,
              "polynomial": gen_polynomial, "assignments": gen_assignments}
LABELS = (("right", 0.45), ("wrong", 0.20), ("mistake", 0.15), ("malformed", 0.12),
          ("hostile", 0.08))


def corpus(n: int, seed: int) -> list[dict]:
    rng = random.Random(seed)
    items = []
    for i in range(n):
        kind = TYPES[i % len(TYPES)]
        spec, naive_expected, answers = GENERATORS[kind](rng)
        label = rng.choices([x for x, _ in LABELS], [w for _, w in LABELS])[0]
        if label == "malformed":
            text, lang = rng.choice(TYPOS), "en"
        elif label == "hostile":
            text, lang = rng.choice(HOSTILE), "en"
        else:
            text, lang = rng.choice(answers[label])
        items.append({"type": kind, "label": label, "spec": spec, "answer": text, "lang": lang,
                      "naive_expected": naive_expected})
    return items


# --------------------------------------------------------------------------------------------
# tasks run in the workers (module level: sent to a worker by reference)


def grade_timed(task):
    from grader.compare import evaluate

    spec, answer, lang = task
    start = time.perf_counter()
    verdict = evaluate(spec, answer, lang)
    return verdict.correct, verdict.note, time.perf_counter() - start


def naive_timed(task):
    # The naive approach calls eval through sympify. Only text generated by this benchmark
    # reaches it (never student input, never the hostile corpus): it is measured, not used.
    import sympy

    expected, answer = task
    start = time.perf_counter()
    try:
        a = sympy.sympify(answer)
        b = sympy.sympify(expected)
        result = bool(sympy.simplify(a - b) == 0)
    except Exception:  # noqa: BLE001 - the naive approach fails on sets, lists, syntax
        result = None
    return result, time.perf_counter() - start


def corpus_verdict(task):
    from grader import SpecError
    from grader.compare import evaluate

    spec, answer, lang = task
    try:
        verdict = evaluate(spec, answer, lang)
    except SpecError:  # a spec the grader cannot use: not accepted
        return False, "spec-error"
    return verdict.correct, verdict.note


def labelled_corpus() -> list[dict]:
    """The labelled items of tests/data/corpus, each with its category."""
    import yaml

    items = []
    for path in sorted((ROOT / "tests" / "data" / "corpus").glob("*.yaml")):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        items += [dict(item, category=doc["category"]) for item in doc["items"]]
    return items


def corpus_agreement(pool, timeout) -> list[str]:
    """Lines reporting the labelled corpus's agreement per answer type."""
    items = labelled_corpus()
    out, _ = run(pool, corpus_verdict,
                 [(dict(it["spec"]), it["answer"], it["lang"]) for it in items], timeout)
    per: dict[str, list[int]] = {}
    wrong_accepted = 0
    for it, verdict in zip(items, out):
        correct = isinstance(verdict, tuple) and verdict[0]  # a timeout is not accepted
        row = per.setdefault(it["spec"]["type"], [0, 0])
        row[0] += int(correct == it["accept"])
        row[1] += 1
        wrong_accepted += int(correct and not it["accept"])
    agree, total = sum(a for a, _ in per.values()), sum(n for _, n in per.values())
    lines = [f"labelled corpus (tests/data/corpus): {total} answers, agreement with the labels "
             f"{agree / max(1, total):.1%}, wrong answers accepted {wrong_accepted} "
             "(target >= 97%, 0)", "",
             "| type | answers | agreement |", "|---|---:|---:|"]
    lines += [f"| {kind} | {n} | {a / n:.1%} |" for kind, (a, n) in sorted(per.items())]
    return lines


def noop(x):
    return x


# --------------------------------------------------------------------------------------------


def pct(values, q):
    if not values:
        return float("nan")
    values = sorted(values)
    k = min(len(values) - 1, max(0, int(round(q / 100 * (len(values) - 1)))))
    return values[k]


def run(pool, func, tasks, timeout):
    start = time.perf_counter()
    out = pool.map(func, tasks, timeout=timeout, errors="return")
    return out, time.perf_counter() - start


def measure_pool(jobs):
    import grader.answers  # noqa: F401  (what a batch preloads)

    start = time.perf_counter()
    with Pool(workers=1, timeout=5.0, preload=("grader.answers",)) as p:
        p.run(noop, 0)
        cold = time.perf_counter() - start
        n = 2000
        start = time.perf_counter()
        for i in range(n):
            p.run(noop, i)
        single = (time.perf_counter() - start) / n
    with Pool(workers=jobs, timeout=5.0) as p:
        p.map(noop, range(10))
        start = time.perf_counter()
        p.map(noop, range(n))
        mapped = (time.perf_counter() - start) / n
    return cold, single, mapped


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=10_000, help="answers to grade (default 10,000)")
    ap.add_argument("--naive", type=int, default=1500,
                    help="size of the non-hostile sample for the naive approach (default 1500)")
    ap.add_argument("--jobs", type=int, default=2, help="workers for both approaches")
    ap.add_argument("--seed", type=int, default=2024)
    ap.add_argument("--timeout", type=float, default=2.0, help="grader, seconds per answer")
    ap.add_argument("--naive-timeout", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=2,
                    help="runs of each approach on the sample; the best is kept (default 2)")
    ap.add_argument("--readme", action="store_true", help="rewrite bench/README.md 'grade'")
    args = ap.parse_args(argv)

    import grader.answers  # noqa: F401 - imported before the pool forks: warm workers

    load_start = os.getloadavg()[0]
    items = corpus(args.n, args.seed)
    tasks = [(it["spec"], it["answer"], it["lang"]) for it in items]
    # as `grader grade` does: one grading per type in this process before the workers fork
    # (SymPy's lazy imports and caches are then inherited); the naive approach gets the same
    # courtesy on a few of its own texts
    from grader.batch import warm_up

    warm_rng = random.Random(args.seed - 1)
    warm_specs = [GENERATORS[kind](warm_rng)[0] for kind in TYPES]
    warm_up(warm_specs)
    for it in corpus(6, args.seed - 2):
        naive_timed((it["naive_expected"], it["naive_expected"]))
    cold, single, mapped = measure_pool(args.jobs)

    with Pool(workers=args.jobs, timeout=args.timeout, preload=("grader.answers",)) as pool:
        run(pool, grade_timed, tasks[:60], args.timeout)  # warm caches of each worker a bit
        ours, wall = run(pool, grade_timed, tasks, args.timeout)
        labelled = corpus_agreement(pool, args.timeout)

    ours_lat = {t: [] for t in TYPES}
    hostile_lat, timeouts, errors = [], 0, 0
    for it, out in zip(items, ours):
        if isinstance(out, Timeout):
            timeouts += 1
            it["ours"] = None
            continue
        if isinstance(out, BaseException):
            errors += 1
            it["ours"] = None
            it["error"] = f"{type(out).__name__}: {out}"
            continue
        it["ours"], it["note"], elapsed = out
        ours_lat[it["type"]].append(elapsed)  # hostile answers included: the bound is for all
        if it["label"] == "hostile":
            hostile_lat.append(elapsed)

    # expected verdicts of the generated labels (a sanity check of the grader itself)
    label_ok = sum(1 for it in items if it.get("ours") is not None and
                   (it["ours"] == (it["label"] == "right")))
    graded = sum(1 for it in items if it.get("ours") is not None)

    # naive: a stratified, seeded sample of the non-hostile answers
    rng = random.Random(args.seed + 1)
    per_type = max(1, args.naive // len(TYPES))
    sample = []
    for kind in TYPES:
        pool_items = [it for it in items if it["type"] == kind and it["label"] != "hostile"]
        sample += rng.sample(pool_items, min(per_type, len(pool_items)))
    naive_tasks = [(it["naive_expected"], it["answer"]) for it in sample]
    ours_tasks = [(it["spec"], it["answer"], it["lang"]) for it in sample]
    # best of `--repeat` runs of each, alternating, each in a fresh pool (a worker keeps the
    # specs it prepared: a second pass over the same specs would flatter the grader)
    best = {}
    for _ in range(args.repeat):
        for name, func, work, limit, preload in (
                ("ours", grade_timed, ours_tasks, args.timeout, ("grader.answers",)),
                ("naive", naive_timed, naive_tasks, args.naive_timeout, ())):
            with Pool(workers=args.jobs, timeout=limit, preload=preload) as pool:
                pool.map(noop, range(2 * args.jobs))
                out, elapsed = run(pool, func, work, limit)
            if name not in best or elapsed < best[name][1]:
                best[name] = (out, elapsed)
    (ours_s, ours_s_wall), (naive, naive_wall) = best["ours"], best["naive"]

    naive_lat = {t: [] for t in TYPES}
    agree = {t: [0, 0] for t in TYPES}       # same verdict, compared
    naive_fail = {t: 0 for t in TYPES}
    naive_timeouts = 0
    # seconds of each approach on the answers where the naive one gave a verdict
    worked_naive = worked_ours = 0.0
    worked = worked_agree = 0
    naive_label = ours_label = 0  # verdicts equal to the generated label ("right" or not)
    for it, nv, ov in zip(sample, naive, ours_s):
        kind = it["type"]
        if isinstance(nv, BaseException):  # Timeout, WorkerError
            naive_timeouts += 1
            nres = None
        else:
            nres, elapsed = nv
            naive_lat[kind].append(elapsed)
            if nres is not None and isinstance(ov, tuple):
                worked += 1
                worked_naive += elapsed
                worked_ours += ov[2]
                worked_agree += int(nres == bool(ov[0]))
        if nres is None:
            naive_fail[kind] += 1
        ocorrect = ov[0] if isinstance(ov, tuple) else False
        truth = it["label"] == "right"
        naive_label += int(bool(nres) == truth)
        ours_label += int(bool(ocorrect) == truth)
        agree[kind][1] += 1
        agree[kind][0] += int(bool(nres) == bool(ocorrect))

    # ---- report
    rate = len(items) / wall
    rate_s = len(sample) / ours_s_wall
    naive_rate = len(sample) / naive_wall
    lines = []
    load = f"{load_start:.1f} at the start, {os.getloadavg()[0]:.1f} at the end"
    lines.append(f"corpus: {len(items)} answers (seed {args.seed}), {args.jobs} workers, "
                 f"timeout {args.timeout:g} s; {os.cpu_count()} CPUs, load average {load}")
    lines.append(f"grader: {rate:,.0f} answers/s over the corpus ({wall:.1f} s); "
                 f"timeouts {timeouts}, errors {errors}; verdict = generated label on "
                 f"{label_ok}/{graded} ({label_ok / max(1, graded):.1%})")
    lines.append(f"pool: cold start + first task {cold * 1e3:.1f} ms; per task "
                 f"run() {single * 1e3:.3f} ms, map() {mapped * 1e3:.3f} ms")
    worst = max(hostile_lat, default=0.0)
    lines.append(f"hostile answers: {len(hostile_lat)}, p50 {pct(hostile_lat, 50) * 1e3:.2f} ms,"
                 f" p99 {pct(hostile_lat, 99) * 1e3:.2f} ms, max {worst * 1e3:.1f} ms")
    lines.append("")
    lines.append(f"same {len(sample)}-answer non-hostile sample (best of {args.repeat}, fresh "
                 f"pools): grader {rate_s:,.0f} answers/s, naive {naive_rate:,.1f} answers/s "
                 f"-> {rate_s / naive_rate:.1f}x; naive timeouts {naive_timeouts}")
    lines.append("")
    head = ("| type | answers | grader p50 ms | grader p99 ms | naive p50 ms | naive p99 ms | "
            "naive could not compare | agreement |")
    lines.append(head)
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    tot_a = tot_n = 0
    for kind in TYPES:
        lat, nl = ours_lat[kind], naive_lat[kind]
        a, n = agree[kind]
        tot_a, tot_n = tot_a + a, tot_n + n
        lines.append(f"| {kind} | {len(lat)} | {pct(lat, 50) * 1e3:.2f} | {pct(lat, 99) * 1e3:.2f}"
                     f" | {pct(nl, 50) * 1e3:.1f} | {pct(nl, 99) * 1e3:.1f} | "
                     f"{naive_fail[kind]}/{n} | {a / max(1, n):.0%} |")
    sym = [x for k in SYMBOLIC for x in ours_lat[k]]
    lines.append(f"| **all symbolic** | {len(sym)} | {pct(sym, 50) * 1e3:.2f} | "
                 f"{pct(sym, 99) * 1e3:.2f} | | | | |")
    lines.append("")
    if worked:
        lines.append(f"on the {worked} sample answers where the naive approach gave a verdict: "
                     f"grader {worked_ours / worked * 1e3:.2f} ms per answer, naive "
                     f"{worked_naive / worked * 1e3:.2f} ms -> "
                     f"{worked_naive / max(worked_ours, 1e-9):.1f}x")
    lines.append(f"agreement with the naive verdict: {tot_a / max(1, tot_n):.1%} of {tot_n} "
                 "(a naive failure counts as 'not correct'); "
                 f"{worked_agree / max(1, worked):.1%} of the {worked} it could compare")
    lines.append(f"verdict = the generated label on the sample: grader {ours_label}/{tot_n}, "
                 f"naive {naive_label}/{tot_n}")
    p99 = pct(sym, 99) * 1e3
    ratio = rate_s / naive_rate
    lines.append("")
    lines.append(f"target p99 < 20 ms per symbolic answer: {'met' if p99 < 20 else 'NOT met'} "
                 f"({p99:.1f} ms); target >= 5x the naive throughput: "
                 f"{'met' if ratio >= 5 else 'NOT met'} ({ratio:.1f}x on the sample)")
    lines += [""] + labelled
    text = "\n".join(lines)
    print(text)
    if args.readme:
        write_readme(text, args)
    return 0


def write_readme(text: str, args) -> None:
    from readme_section import replace_figures

    section = f"""## grade

`python bench/grade.py` grades {args.n:,} generated answers (six types: number, set,
expression, tf, polynomial, assignments; right in several equivalent forms, some in Portuguese
with a decimal comma; wrong; a known mistake of the spec; malformed; hostile) with
`grader.evaluate` in a persistent `grader.sandbox.Pool` of {args.jobs} workers, as `grader grade`
does, then compares with the naive approach (`sympify` both texts, `simplify(a - b) == 0`) on a
stratified {args.naive:,}-answer sample of the non-hostile answers, in the same kind of pool.
The naive approach calls `eval`: the script runs it only on text it generated itself.

How to read the figures:

- latencies are measured around `evaluate` inside the worker; the pool's own cost per task is
  the `pool` line (a pickle round trip through a pipe), the cold start is forking a worker from
  a process that already imported SymPy;
- "naive could not compare": `sympify` raised (implicit multiplication `2s`, `K > 7.5`,
  interval notation, `K_P = 9, K_D = 2`, a decimal comma) — the naive approach then counts the
  answer as not correct, which is where most disagreements come from; where it could compare,
  the two agree on nearly every answer, and the remaining differences are the naive side's
  (the generated label says which verdict is right);
- the naive approach is fast exactly where it fails at once, and 10–100x slower where it does
  symbolic work (`simplify` on trigonometric or rational expressions): the line "where the
  naive approach gave a verdict" compares the two on equal work;
- throughput on the sample is measured in fresh pools (a worker keeps the specs it prepared, so
  a second pass over the same specs would flatter the grader); a fresh worker also pays its
  first-touch copy-on-write pages and cold SymPy caches, so a short batch runs slower per answer
  than the 10,000-answer corpus;
- the machine here has 2 cores shared with other jobs; the load average is printed with the
  figures, and a loaded machine inflates every wall-clock latency (p99 most).

The last table grades the labelled corpus of tests/data/corpus (written from how students write
on paper, in Moodle and in notebooks, and labelled by people who had not read the grader) and
gives its agreement with the labels per answer type; tests/grader/test_corpus.py asserts the
same targets.

Targets (issues 4 and 11): p99 under 20 ms per symbolic answer; at least 5x the naive
throughput; at least 97% agreement with the labelled corpus and no wrong answer accepted.
"""
    replace_figures("grade", section, text)


if __name__ == "__main__":
    sys.exit(main())
