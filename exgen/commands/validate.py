"""`exgen validate`: the stress test of banks (as R/exams' stresstest_exercise, STACK's bulk tests).

Each exercise is sampled N times (sample i is the draw of student ``sample00000+i`` under a
fixed validation seed, so a report is reproducible); every accepted draw was solved exactly
and checked by the kind's oracles. Per exercise it reports the acceptance rate (accepted
draws / tries), the distinct variants, oracle failures (must be 0), errors raised by the kind,
the rejection reasons, and the spread of each question's answers (distinct answers, the share
of the most common one; min/max of the numbers in numeric answers).

A problem fails the run (exit 1): an oracle disagreement, an error in a kind, an exercise with
no acceptable draw. Warnings do not: an acceptance rate under 5 %, a single distinct variant,
one answer for more than half the samples of a question the bank does not mark
``same_for_all: true`` (exgen.sampling.diversity).
"""

from __future__ import annotations

import sys
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from exgen.bank import Bank, Exercise, SetRecipe, load_any, shipped_banks
from exgen.model.errors import UserError
from exgen.sampling import DrawStats, Unsatisfiable, canonical, draw_variant, value_text
from exgen.sampling.diversity import AnswerDiversity, answer_fingerprint, from_counts
from exgen.sampling.filters import _numbers
from grader.answers import TYPES

VALIDATION_SEED = "validate"
DEFAULT_SAMPLES = 200
CHUNK = 25  # samples per block (an unsatisfiable draw ends its block): fixed, so the report does not depend on --jobs
LOW_ACCEPTANCE = 0.05

# the answer types whose numbers span a range worth reporting (lowest..highest): they say so
NUMERIC_TYPES = tuple(name for name, kind in TYPES.items() if kind.spread)


@dataclass
class QuestionSpread:
    id: str
    type: str = ""
    distinct: int = 0
    low: str | None = None  # exact, grader syntax
    high: str | None = None
    diversity: AnswerDiversity | None = None  # the share of the most common answer


@dataclass
class ExerciseReport:
    source: str  # bank file as shown
    bank: str
    exercise: str
    kind: str
    where: str
    samples: int
    accepted: int = 0
    tries: int = 0
    distinct: int = 0
    oracle_failures: int = 0
    oracle_examples: list = field(default_factory=list)
    errors: dict = field(default_factory=dict)
    reasons: dict = field(default_factory=dict)
    unsatisfied: str = ""  # the error message when no draw was accepted
    spreads: list[QuestionSpread] = field(default_factory=list)
    max_variants: int | None = None
    variants: list = field(default_factory=list)  # the first `keep` accepted Variants, in sample order

    @property
    def acceptance(self) -> float:
        return self.accepted / self.tries if self.tries else 0.0

    @property
    def problems(self) -> list[str]:
        out = []
        if self.oracle_failures:
            out.append(f"{self.oracle_failures} oracle disagreement(s)")
        if self.errors:
            out.append(f"{sum(self.errors.values())} error(s) in kind {self.kind}")
        if self.unsatisfied:
            out.append("no acceptable draw")
        return out

    @property
    def warnings(self) -> list[str]:
        out = []
        if self.accepted and self.acceptance < LOW_ACCEPTANCE:
            out.append(f"low acceptance rate ({100 * self.acceptance:.1f}%): loosen the constraints or filters")
        if self.accepted > 1 and self.distinct == 1:
            out.append("a single distinct variant: every student gets the same exercise")
        out += [s.diversity.warning() for s in self.spreads if s.diversity and s.diversity.warning()]
        return out


@dataclass
class Report:
    exercises: list[ExerciseReport]
    samples: int
    seed: str

    @property
    def ok(self) -> bool:
        return not any(e.problems for e in self.exercises)

    def text(self) -> str:
        head = ("exercise", "kind", "accepted", "tries", "accept", "distinct", "oracle", "errors", "status")
        rows = []
        for e in self.exercises:
            status = "FAIL" if e.problems else ("warn" if e.warnings else "ok")
            rows.append((
                f"{e.bank}/{e.exercise}",
                e.kind,
                f"{e.accepted}/{e.samples}",
                str(e.tries),
                f"{100 * e.acceptance:.1f}%",
                str(e.distinct),
                str(e.oracle_failures),
                str(sum(e.errors.values())),
                status,
            ))
        widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
        left = {0, 1, 8}

        def fmt(row):
            return "  ".join(c.ljust(w) if i in left else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths))).rstrip()

        lines = [fmt(head), fmt(tuple("-" * w for w in widths))]
        lines += [fmt(r) for r in rows]
        for e in self.exercises:
            lines.append("")
            lines.append(f"{e.bank}/{e.exercise} ({e.where})")
            if e.reasons:
                top = sorted(e.reasons.items(), key=lambda kv: (-kv[1], kv[0]))
                lines.append("  rejected: " + "; ".join(f"{r} x{n}" for r, n in top))
            else:
                lines.append("  rejected: none")
            for s in e.spreads:
                rng = f", {s.low} .. {s.high}" if s.low is not None else ""
                top = ""
                if s.diversity:
                    top = f", most common {s.diversity.top_share:.0%}" + (
                        " (same for all, by the bank)" if s.diversity.same_for_all else "")
                lines.append(f"  {s.id} ({s.type}): {s.distinct} distinct answer{'s' if s.distinct != 1 else ''}"
                             f"{top}{rng}")
            for p in e.problems:
                lines.append(f"  PROBLEM: {p}")
            for ex in e.oracle_examples:
                lines.append(f"    oracle: {ex}")
            for msg, n in sorted(e.errors.items()):
                lines.append(f"    error x{n}: {msg}")
            if e.unsatisfied:
                lines.append(f"    {e.unsatisfied}")
            for w in e.warnings:
                lines.append(f"  warning: {w}")
        total = len(self.exercises)
        bad = sum(1 for e in self.exercises if e.problems)
        lines.append("")
        lines.append(
            f"{total} exercise{'s' if total != 1 else ''}, {self.samples} samples each (seed {self.seed!r}): "
            + ("all passed" if not bad else f"{bad} failed")
        )
        return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- sampling


def _float(v) -> float:
    try:
        return float(v.evalf(30))
    except (TypeError, ValueError):
        return float("nan")


def _shown(v, f: float) -> str:
    """The exact value in grader syntax when short, else about 4 significant digits."""
    try:
        text = value_text(v)
    except Exception:  # pragma: no cover - display only
        text = canonical(v)
    return text if len(text) <= 16 else f"~{f:.4g}"


def _sample_chunk(ex: Exercise, set_id: str, seed: str, start: int, stop: int, keep: int = 0) -> dict:
    """Samples start..stop-1 of one exercise: stats, keys, answers (plain, picklable), and the
    Variants of the samples numbered below `keep`."""
    stats = DrawStats()
    keys: list[str] = []
    variants = []
    answers: dict[str, dict] = {}
    unsat = ""
    for i in range(start, stop):
        try:
            d = draw_variant(ex, course_seed=seed, set_id=set_id, student_id=f"sample{i:05d}", stats=stats, tolerate=True)
        except Unsatisfiable as exc:
            unsat = str(exc)
            break
        keys.append(d.key)
        if i < keep:
            variants.append(d.variant)
        for q in d.variant.questions:
            a = answers.setdefault(q.id, {"type": q.answer.get("type", ""), "expected": [], "low": None, "high": None})
            a["expected"].append(answer_fingerprint(q.answer))
            if a["type"] in NUMERIC_TYPES:
                try:
                    nums = [v for v in _numbers(q.answer) if v.is_real and v.is_finite]
                except Exception:  # a spread is informative only
                    nums = []
                for v in nums:
                    f = _float(v)
                    if f != f:  # nan: cannot be ordered
                        continue
                    if a["low"] is None or f < a["low"][0]:
                        a["low"] = (f, _shown(v, f))
                    if a["high"] is None or f > a["high"][0]:
                        a["high"] = (f, _shown(v, f))
    return {"stats": stats, "keys": keys, "answers": answers, "unsat": unsat, "variants": variants}


_WORKER: dict[str, Any] = {}


def _init_worker(exercises, kinds):
    from exgen.kinds import registry

    registry.install(kinds)
    _WORKER["exercises"] = exercises


def _worker(index: int, blocks: list[tuple[int, int]], seed: str, keep: int) -> list[dict]:
    # every block of one exercise in one worker: the kinds memoize their builds, and an
    # exercise's draws repeat (a few hundred distinct variants in 500 samples)
    ex, set_id = _WORKER["exercises"][index]
    return [_sample_chunk(ex, set_id, seed, start, stop, keep) for start, stop in blocks]


def _targets(paths: Sequence) -> list[tuple[Exercise, str, str, str]]:
    """(exercise, set id for the seeds, bank id, bank file shown) for every exercise to test."""
    files = [Path(p) for p in paths] if paths else shipped_banks()
    if not files:
        raise UserError("no banks to validate (name bank files, or set EXGEN_BANKS)")
    out = []
    for f in files:
        item = load_any(f)
        if isinstance(item, SetRecipe):
            for e in item.entries:
                out.append((e.exercise, item.id, e.bank.id, e.bank.path))
        else:
            assert isinstance(item, Bank)
            for ex in item.exercises:
                out.append((ex, item.id, item.id, item.path))
    return out


def validate(
    bank_paths: Sequence = (),
    samples: int = DEFAULT_SAMPLES,
    seed: str = VALIDATION_SEED,
    jobs: int = 1,
    progress: bool | None = None,
    keep: int = 0,
) -> Report:
    """Sample every exercise of the banks (or sets) `samples` times and report.

    ``keep``: also return the Variants of the first `keep` samples of each exercise
    (`ExerciseReport.variants`; the kinds' tests grade them)."""
    if not isinstance(samples, int) or samples < 1:
        raise UserError(f"--samples: expected a positive number, got {samples}")
    seed = VALIDATION_SEED if seed is None else str(seed)
    targets = _targets(list(bank_paths))
    blocks = [(s, min(s + CHUNK, samples)) for s in range(0, samples, CHUNK)]
    from tqdm import tqdm

    enabled = sys.stderr.isatty() and len(targets) * samples >= 50 if progress is None else progress
    bar = tqdm(total=len(targets) * samples, desc="validating", unit="sample", file=sys.stderr,
               disable=not enabled, leave=False)
    by_target: dict[int, list[dict]] = {}
    jobs = max(1, int(jobs or 1))
    try:
        if jobs == 1 or len(targets) == 1:
            for i, (ex, set_id, _, _) in enumerate(targets):
                for s, t in blocks:
                    by_target.setdefault(i, []).append(_sample_chunk(ex, set_id, seed, s, t, keep))
                    bar.update(t - s)
        else:
            from exgen.kinds import registry

            payload = [(ex, set_id) for ex, set_id, _, _ in targets]
            pool = ProcessPoolExecutor(max_workers=jobs, initializer=_init_worker,
                                       initargs=(payload, registry.kinds()))
            try:
                futures = [pool.submit(_worker, i, blocks, seed, keep) for i in range(len(targets))]
                for i, fut in enumerate(futures):
                    by_target[i] = fut.result()
                    bar.update(samples)
            except BaseException:
                pool.shutdown(wait=True, cancel_futures=True)
                raise
            pool.shutdown(wait=True)
    finally:
        bar.close()

    reports = []
    for i, (ex, set_id, bank_id, shown) in enumerate(targets):
        stats = DrawStats()
        keys: set[str] = set()
        answers: dict[str, dict] = {}
        order: list[str] = []
        unsat = ""
        kept = []
        for res in by_target.get(i, []):
            kept += res["variants"]
            stats.merge(res["stats"])
            keys.update(res["keys"])
            unsat = unsat or res["unsat"]
            for qid, a in res["answers"].items():
                if qid not in answers:
                    answers[qid] = {"type": a["type"], "expected": Counter(), "low": None, "high": None}
                    order.append(qid)
                agg = answers[qid]
                agg["expected"].update(a["expected"])
                if a["low"] is not None and (agg["low"] is None or a["low"][0] < agg["low"][0]):
                    agg["low"] = a["low"]
                if a["high"] is not None and (agg["high"] is None or a["high"][0] > agg["high"][0]):
                    agg["high"] = a["high"]
        diversity = {d.question: d for d in from_counts(ex.spec, {q: answers[q]["expected"] for q in order})}
        spreads = [
            QuestionSpread(
                id=q,
                type=answers[q]["type"],
                distinct=len(answers[q]["expected"]),
                low=answers[q]["low"][1] if answers[q]["low"] else None,
                high=answers[q]["high"][1] if answers[q]["high"] else None,
                diversity=diversity.get(q),
            )
            for q in order
        ]
        reports.append(ExerciseReport(
            source=shown,
            bank=bank_id,
            exercise=ex.id,
            kind=ex.kind,
            where=ex.where,
            samples=samples,
            accepted=stats.accepted,
            tries=stats.tries,
            distinct=len(keys),
            oracle_failures=stats.oracle_failures,
            oracle_examples=list(stats.oracle_examples),
            errors=dict(stats.errors),
            reasons=dict(stats.reasons),
            unsatisfied=unsat,
            spreads=spreads,
            max_variants=ex.max_variants,
            variants=kept,
        ))
    return Report(exercises=reports, samples=samples, seed=seed)


def validate_command(args) -> int:
    """`exgen validate`. Attributes of `args`: banks (list of bank or set files; empty: every
    shipped bank), samples (int), seed (str); optionally jobs (int). Exit 0 when every
    exercise passed, 1 when any has a problem; a malformed bank raises UserError (exit 2)."""
    report = validate(
        list(getattr(args, "banks", None) or []),
        samples=getattr(args, "samples", None) or DEFAULT_SAMPLES,
        seed=getattr(args, "seed", None) or VALIDATION_SEED,
        jobs=getattr(args, "jobs", None) or 1,
    )
    sys.stdout.write(report.text())
    return 0 if report.ok else 1


__all__ = ["validate", "validate_command", "Report", "ExerciseReport", "QuestionSpread", "VALIDATION_SEED"]
