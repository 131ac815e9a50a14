"""`exgen validate` reports each question's answer diversity and warns when one answer covers
more than half the samples, unless the bank marks the question same_for_all (issue 12)."""

from __future__ import annotations

from exgen.commands.validate import validate

BANK = """bank: b
languages: [en]
exercises:
  - id: fo
    kind: first_order
    title: {{en: "Step response"}}
    params:
      b: {{int: [1, 20]}}
    setup: {{plant: "b/(s + 2)"}}
    questions:
      gain: 1
      time_constant: {time_constant}
    statement: {{en: "The plant $P(s) = {{{{ plant }}}}$."}}
"""


def _report(tmp_path, time_constant: str):
    bank = tmp_path / "b.yaml"
    bank.write_text(BANK.format(time_constant=time_constant), encoding="utf-8")
    return validate([bank], samples=12, progress=False)


def test_a_question_with_one_answer_for_everyone_is_a_warning(tmp_path):
    report = _report(tmp_path, "1")
    (exercise,) = report.exercises
    spread = {s.id: s for s in exercise.spreads}
    assert spread["time_constant"].distinct == 1
    assert spread["time_constant"].diversity.top_share == 1.0
    assert spread["gain"].diversity.top_share < 0.5
    assert exercise.warnings == [
        "fo.time_constant: one answer for 100% of the 12 students (1 distinct); draw its "
        "structure, or mark it same_for_all: true"]
    text = report.text()
    assert "time_constant (number): 1 distinct answer, most common 100%" in text
    assert report.ok  # a warning, not a failure


def test_same_for_all_in_the_bank_silences_it(tmp_path):
    report = _report(tmp_path, "{points: 1, same_for_all: true}")
    (exercise,) = report.exercises
    assert exercise.warnings == []
    assert "most common 100% (same for all, by the bank)" in report.text()
