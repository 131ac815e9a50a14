"""Answer diversity (issue 12): distinct answers and the share of the most common one, per
question; a warning above half the students unless the bank says same_for_all."""

from __future__ import annotations

from types import SimpleNamespace

from exgen.bank import load_any
from exgen.sampling.diversity import answer_fingerprint, tally


def _spec(**questions):
    return SimpleNamespace(id="ex", questions=questions)


def test_counts_distinct_answers_and_the_most_common_share():
    spec = _spec(a={"points": 1}, b={"points": 1})
    answers = [{"a": "1", "b": "x"}, {"a": "1", "b": "y"}, {"a": "1", "b": "z"},
               {"a": "2", "b": "w"}]
    a, b = tally(spec, answers)
    assert (a.id, a.students, a.distinct, a.top_share) == ("ex.a", 4, 2, 0.75)
    assert (b.distinct, b.top_share) == (4, 0.25)
    assert "one answer for 75% of the 4 students (2 distinct)" in a.warning()
    assert b.warning() == ""
    assert a.text() == "ex.a: 2 distinct of 4, most common 75%"


def test_same_for_all_and_small_classes_do_not_warn():
    spec = _spec(a={"points": 1, "same_for_all": True}, b={"points": 1})
    same = [{"a": "1", "b": "1"}] * 3
    a, b = tally(spec, same)
    assert a.same_for_all and a.warning() == "" and a.text().endswith("(same for all, by the bank)")
    assert b.warning() == ""  # 3 students say nothing
    assert tally(spec, same + [{"a": "1", "b": "1"}])[1].warning()


def test_a_fingerprint_is_the_expected_value_whatever_its_key_order():
    assert answer_fingerprint({"expected": {"K_P": "9", "K_D": "2"}, "points": 1}) == \
        answer_fingerprint({"points": 2, "expected": {"K_D": "2", "K_P": "9"}})
    assert answer_fingerprint({"expected": "1"}) != answer_fingerprint({"expected": "2"})


def test_a_bank_marks_a_question_same_for_all(tmp_path):
    bank = tmp_path / "b.yaml"
    bank.write_text("""bank: b
languages: [en]
exercises:
  - id: fo
    kind: first_order
    title: {en: "Step response"}
    params:
      b: {int: [1, 20]}
    setup: {plant: "b/(s + 1)"}
    questions:
      gain: 1
      time_constant: {points: 1, same_for_all: true}
    statement: {en: "The plant $P(s) = {{ plant }}$."}
""", encoding="utf-8")
    questions = load_any(bank).exercises[0].spec.questions
    assert questions == {"gain": {"points": 1.0},
                         "time_constant": {"points": 1.0, "same_for_all": True}}
