"""Helpers the kinds' tests share: the Variants of the suite's validation run of a shipped bank
(module fixtures ``kept`` and ``distinct``), grading every expected value and known mistake of a
variant, checking its texts in both languages, rendering it, and exercises written inline
(``exercise_yaml``, ``one_exercise``, ``one_variant``)."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

import grader
from grader.answers import classify
from repo_paths import BANKS
from shipped import kept_variants
from exgen import bank
from exgen.kinds.base import BUILDS
from exgen.render import markdown, richtext
from exgen.sampling import draw_variant
from exgen.model.variant import ProblemSet, Student, StudentSheet


def answer_text(spec: dict, value) -> str:
    """What a student would type for a value of the key (assignments as `K_P = 9, K_D = 2`)."""
    if isinstance(value, dict):
        return ", ".join(f"{k} = {v}" for k, v in value.items())
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)


def check_grading(variants) -> tuple[int, int]:
    """Every expected value is graded correct; every listed mistake is graded as that mistake.
    Identical specs (same draw) are graded once."""
    seen = set()
    n_expected = n_mistakes = 0
    for v in variants:
        for q in v.questions:
            spec = q.answer
            key = repr(sorted(spec.items(), key=lambda kv: kv[0]))
            if key in seen:
                continue
            seen.add(key)
            verdict = grader.evaluate(spec, answer_text(spec, spec["expected"]))
            assert verdict.correct and verdict.score == 1, (v.exercise, v.params, q.id, spec["expected"], verdict)
            # the kinds sort their mistakes with classify: it must decide as grading does
            assert classify(spec, answer_text(spec, spec["expected"])) == (True, verdict.note)
            n_expected += 1
            for m in spec.get("mistakes", []):
                verdict = grader.evaluate(spec, answer_text(spec, m["expected"]))
                assert verdict.note == m["note"] and not verdict.correct, (v.exercise, v.params, q.id, m, verdict)
                assert verdict.score == m["score"]
                assert classify(spec, answer_text(spec, m["expected"])) == (False, m["note"])
                n_mistakes += 1
            for wrong in ("0", "-1", "s", "K"):
                verdict = grader.evaluate(spec, wrong)
                if verdict.note != "timeout":
                    assert classify(spec, wrong) == (verdict.correct, verdict.note), (q.id, wrong, verdict)
    return n_expected, n_mistakes


def check_texts(variants, languages=("pt", "en")) -> None:
    for v in variants:
        texts = [v.statement, v.title] + [q.prompt for q in v.questions] + [q.solution for q in v.questions]
        texts += [s.title for s in v.steps] + [s.body for s in v.steps] + [f.caption for f in v.figures]
        for m in (m for q in v.questions for m in q.answer.get("mistakes", [])):
            texts.append(m["feedback"])
        for text in texts:
            assert set(text) == set(languages), text
            for lang in languages:
                assert text[lang].strip() and "{{" not in text[lang] and "{%" not in text[lang], text
        assert v.checks, f"{v.exercise}: no oracle check recorded"
        names = {f.name for f in v.figures}
        assert all(s.figure is None or s.figure in names for s in v.steps)


def graded_mistakes(ex, variants, to_text=str, languages=("pt", "en")) -> list:
    """Grade every answer spec of the variants: the expected value graded right (in every
    language for the first 25 variants, then in Portuguese), every listed mistake (feedback in
    every language) graded as itself in Portuguese. Returns (mistake, verdict) of each mistake."""
    graded = []
    for i, v in enumerate(variants):
        assert [q.id for q in v.questions] == list(ex.spec.questions)
        for q in v.questions:
            spec = q.answer
            grader.validate_spec(spec)
            for lang in (languages if i < 25 else ("pt",)):
                verdict = grader.evaluate(spec, to_text(spec["expected"]), lang)
                assert verdict.correct, (ex.id, v.params, q.id, verdict)
            for m in spec.get("mistakes", []):
                assert set(m["feedback"]) == set(languages) and all(m["feedback"].values())
                verdict = grader.evaluate(spec, to_text(m["expected"]), "pt")
                assert not verdict.correct and verdict.note == m["note"], (ex.id, v.params, q.id, m, verdict)
                graded.append((m, verdict))
    return graded


def check_rich_texts(variant, languages=("pt", "en")) -> None:
    """Every text of a Variant is there in every language, with no template or None left, and
    converts to Markdown and to LaTeX."""
    v = variant
    for textmap in [v.statement, v.title] + [q.prompt for q in v.questions] + [q.solution for q in v.questions] \
            + [s.title for s in v.steps] + [s.body for s in v.steps] + [f.caption for f in v.figures]:
        assert set(textmap) == set(languages)
        for lang in languages:
            assert textmap[lang].strip() and "{{" not in textmap[lang] and "None" not in textmap[lang]
            richtext.to_markdown(textmap[lang])
            richtext.to_latex(textmap[lang])


def check_drawn(variants, oracle_ran) -> None:
    """What every kind's test asks of the Variants drawn from its bank: texts in both languages,
    every expected value graded right and every known mistake as itself (some of each), the
    oracle ran on each (``oracle_ran(check)`` holds for one of its OracleChecks), and they render."""
    check_texts(variants)
    n_expected, n_mistakes = check_grading(variants)
    assert n_expected > 0 and n_mistakes > 0
    assert all(any(oracle_ran(c) for c in v.checks) for v in variants)
    render_all(variants[:5])


def render_all(variants) -> None:
    sheet = StudentSheet(Student("s001"), tuple(variants))
    pset = ProblemSet(id="t", title={"pt": "t", "en": "t"}, languages=("pt", "en"), sheets=(sheet,))
    for lang in ("pt", "en"):
        assert markdown.render_problems(pset, sheet, lang)
        assert markdown.render_solutions(pset, sheet, lang)


def kept(bank_name: str):
    """The module fixture ``drawn``: exercise id -> the Variants of the first KEPT samples of
    `exgen validate --samples 500` of a shipped bank (tests/conftest.py; tests/exgen/bank/
    test_validate_banks.py asserts its report)."""

    @pytest.fixture(scope="module")
    def drawn(validated):
        return kept_variants(validated(bank_name))

    return drawn


def distinct(bank_name: str):
    """The module fixture ``drawn``: exercise id -> (exercise, the distinct Variants among
    those samples)."""

    @pytest.fixture(scope="module")
    def drawn(validated):
        return distinct_by_exercise(bank.load_bank(BANKS / f"{bank_name}.yaml"), validated(bank_name))

    return drawn


def exercise_ids(bank_name: str) -> list[str]:
    """The exercise ids of a shipped bank (to parametrize tests)."""
    return [ex.id for ex in bank.load_bank(BANKS / f"{bank_name}.yaml").exercises]


def exercise_yaml(kind: str, setup: str, questions: str, filters: str | None = None,
                  statement: str = '{pt: "x", en: "x"}', params: str | None = None) -> str:
    """The YAML of one exercise of `kind` (setup, questions, filters, params: flow mappings as
    text), for one_exercise and one_variant."""
    lines = ["- id: e", f"  kind: {kind}", "  title: {pt: T, en: T}", f"  setup: {setup}"]
    lines += [f"  {key}: {value}" for key, value in (("params", params), ("filters", filters)) if value]
    return "\n".join(lines + [f"  questions: {questions}", f"  statement: {statement}"])


def one_exercise(tmp_path: Path, text: str):
    """The exercise of a bank written inline (its YAML, an item of `exercises`)."""
    path = tmp_path / "t.yaml"
    path.write_text("bank: t\nexercises:\n" + textwrap.indent(textwrap.dedent(text).strip("\n"), "  ") + "\n",
                    encoding="utf-8")
    return bank.load_bank(path).exercises[0]


def one_variant(tmp_path: Path, text: str):
    """A student's Variant of the exercise of a bank written inline."""
    return draw_variant(one_exercise(tmp_path, text), course_seed="t", set_id="t", student_id="s").variant


def drawn_twice(ex) -> tuple:
    """A student's Variant of `ex`, drawn twice with the build cache emptied in between."""
    first = draw_variant(ex, course_seed="c", set_id="s", student_id="x").variant
    BUILDS.clear()
    return first, draw_variant(ex, course_seed="c", set_id="s", student_id="x").variant


def by_id(variant):
    return {q.id: q.answer for q in variant.questions}


def answer(variant, qid):
    return next(q.answer for q in variant.questions if q.id == qid)


def grade(variant, qid, text, lang="en"):
    return grader.evaluate(answer(variant, qid), text, lang)


def distinct_by_exercise(the_bank, report) -> dict:
    """exercise id -> (exercise, the distinct variants among the kept samples of `report`)."""
    kept = kept_variants(report)
    out = {}
    for ex in the_bank.exercises:
        variants = {}
        for v in kept[ex.id]:
            variants.setdefault(v.key, v)
        out[ex.id] = (ex, list(variants.values()))
    return out
