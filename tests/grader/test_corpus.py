"""The labelled corpus of student answers (tests/data/corpus: A and B for issue 11, C and D after
it): written and labelled by people who had not read the grader. At least 97% of its verdicts agree with the labels, and no
answer labelled wrong is accepted. An answer not graded right (unreadable, asked to be
rewritten, an internal error) counts as not accepted."""

from __future__ import annotations

from collections import Counter

import pytest
import yaml

from grader import SpecError, Verdict, evaluate
from repo_paths import DATA

CORPUS = sorted((DATA / "corpus").glob("*.yaml"))


def _items():
    for path in CORPUS:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        for item in doc["items"]:
            yield doc["category"], item


def _grade(item) -> Verdict:
    try:
        return evaluate(dict(item["spec"]), item["answer"], lang=item["lang"])
    except SpecError as exc:  # a spec of the corpus the grader cannot use: not accepted
        return Verdict(correct=False, score=0.0, feedback=str(exc), note="spec-error", understood="")


@pytest.fixture(scope="module")
def graded():
    return [(category, item, _grade(item)) for category, item in _items()]


def test_the_corpus_is_large_and_covers_every_category_in_both_languages():
    per = Counter((category, item["lang"]) for category, item in _items())
    assert sum(per.values()) >= 2200
    assert len({category for category, _ in per}) == 21  # D-tables adds to A-tables
    assert min(per.values()) >= 20, per


def test_at_least_97_percent_agree_and_no_wrong_answer_is_accepted(graded):
    agree = sum(v.correct == item["accept"] for _, item, v in graded)
    accepted_wrong = [(item["id"], item["answer"], v.note) for _, item, v in graded
                      if v.correct and not item["accept"]]
    assert not accepted_wrong, accepted_wrong
    assert agree >= 0.97 * len(graded), (agree, len(graded))


def test_feedback_on_a_wrong_answer_does_not_give_the_answer_away(graded):
    leaks = [(item["id"], s) for _, item, v in graded if not v.correct
             for s in item.get("feedback_must_not_contain", ()) if s in v.feedback]
    assert not leaks, leaks


def test_no_answer_is_an_internal_error(graded):
    assert not [(item["id"], item["answer"]) for _, item, v in graded if v.note == "internal-error"]
