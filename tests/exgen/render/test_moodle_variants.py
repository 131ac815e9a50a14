"""Every variant of the Moodle export of the shipped banks, read by the port of Moodle 4.5.15's
own rules (tests/support/moodle_rules: Cloze extraction and validation, numerical, short-answer
and multichoice grading, the XML import), in both languages (the pt file on a pt_br site, the
en file on an English one):

- every question passes Moodle's validation and the XML import;
- the key's right answers, typed as each field's prompt asks, score full marks;
- each known mistake of the key, typed the same way, does not (unless the grader itself takes
  it as right: then Moodle cannot be asked to tell it apart);
- every key question's share of the Cloze weights is its share of the key's points.

Banks and variants are discovered (other work changes the banks): nothing here counts them.
The default run checks the hand-built set of tests/support/render_fixtures; the slow run the
export of every shipped bank with SLOW_VARIANTS variants per exercise.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from moodle_export import (
    SITE,
    SLOW_VARIANTS,
    hand_built_export,
    mistaken_fields,
    questions,
    shipped_export,
    typed,
)
from moodle_rules import MOODLE_RELEASE, cloze

from grader.compare import evaluate


def _attempt(variant, lang):
    return cloze.ClozeAttempt.from_question(variant.question, SITE[lang])


def _fractions(variant, lang, typed_by_position):
    attempt = _attempt(variant, lang)
    return attempt.grade_parts(attempt.responses_from_typed(typed_by_position))


def _share(variant, qid, fractions) -> float:
    fields = variant.question.fields
    total = sum(fields[i].weight for i in variant.spans[qid])
    return sum(fields[i].weight * fractions[i] for i in variant.spans[qid]) / total


def check_export(out, key, lang) -> dict:
    """Every check over the export's questions in ``lang``; the problems found, by kind."""
    assert MOODLE_RELEASE.startswith("4.5.15")
    xml, variants = questions(out, key, lang)
    problems = {"xml": list(xml.errors) + [f"{q.name}: {e}" for q in xml.questions for e in q.errors],
                "right": [], "mistake": [], "weights": []}
    assert variants, "no Cloze question in the export"
    for v in variants:
        right = {}
        for qid, span in v.spans.items():
            for pos, f in zip(span, v.entry.fields[qid]):
                right[pos] = typed(f["spec"], lang)
        fractions = _fractions(v, lang, right)
        for qid in v.spans:
            if _share(v, qid, fractions) != 1:
                problems["right"].append(f"{v.entry.id} {qid} ({lang}): "
                                         f"{[right[i] for i in v.spans[qid]]}")
        points = {qid: Fraction(v.entry.answers[qid]["points"]).limit_denominator(1000) for qid in v.spans}
        weights = {qid: sum(Fraction(v.question.fields[i].defaultmark) for i in span)
                   for qid, span in v.spans.items()}
        for qid in v.spans:
            if weights[qid] / sum(weights.values()) != points[qid] / sum(points.values()):
                problems["weights"].append(f"{v.entry.id} {qid}: weight {weights[qid]}, points {points[qid]}")
        for qid, span in v.spans.items():
            spec = v.entry.answers[qid]
            for m in spec.get("mistakes", ()) or ():
                fields = mistaken_fields(spec, m, lang)
                if len(fields) != len(span):
                    continue  # another shape: the fields cannot hold it
                texts = [typed(f, lang) for f in fields]
                if evaluate(spec, _answer_text(spec, m), lang="en").correct:
                    continue  # the grader takes it as right too
                wrong = dict(right) | dict(zip(span, texts))
                if _share(v, qid, _fractions(v, lang, wrong)) == 1:
                    problems["mistake"].append(f"{v.entry.id} {qid} ({lang}) {m.get('note')}: {texts}")
    return problems


def _answer_text(spec, mistake) -> str:
    from grader.answers import answer_type
    return answer_type(spec["type"]).typed_text({**spec, "expected": mistake["expected"]}, "en")


def _assert_clean(problems):
    found = {k: v for k, v in problems.items() if v}
    assert not found, {k: (len(v), v[:5]) for k, v in found.items()}


@pytest.fixture(scope="module")
def hand_built(tmp_path_factory):
    out = tmp_path_factory.mktemp("moodle-hand")
    return out, hand_built_export(out)[1]


@pytest.mark.parametrize("lang", ["pt", "en"])
def test_hand_built_variants_answerable_in_moodle(hand_built, lang):
    out, key = hand_built
    _assert_clean(check_export(out, key, lang))


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["pt", "en"])
def test_every_variant_of_every_shipped_exercise_answerable_in_moodle(tmp_path_factory, lang):
    out, key = shipped_export(tmp_path_factory, SLOW_VARIANTS)
    _assert_clean(check_export(out, key, lang))
