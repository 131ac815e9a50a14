"""Kind `first_order`: the step response of K/(tau s + 1) — the shipped bank over many seeds, the
notes' plant K_0/(Ts + 1) as a fixed case, and the ordinary commands: every format of
`exgen generate` and `exgen nbgrader`."""

from __future__ import annotations

import json

import pytest

import grader
from kindcheck import by_id, check_drawn, exercise_yaml, kept, one_variant
from exgen.cli import main
from repo_paths import BANKS

BANK = BANKS / "first_order.yaml"
QUESTIONS = "{gain: 1, time_constant: 1, settling_time: 1, final_value: 1}"

drawn = kept("first_order")


@pytest.mark.parametrize("exercise", ["notes-form", "pole-form"])
def test_exercise_over_many_seeds(drawn, exercise):
    variants = drawn[exercise]
    check_drawn(variants, lambda c: c.name == "step-response")


def test_the_notes_plant_with_a_step_of_amplitude_3(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("first_order", '{plant: "2/(0.5 s + 1)", amplitude: 3}', QUESTIONS))
    a = by_id(v)
    assert [a[q]["expected"] for q in ("gain", "time_constant", "settling_time", "final_value")] == ["2", "1/2", "2", "6"]
    assert grader.evaluate(a["time_constant"], "0,5", lang="pt").correct
    assert grader.evaluate(a["time_constant"], "2").note == "mistake:pole"
    assert grader.evaluate(a["settling_time"], "1.5").note == "mistake:5-percent"
    assert grader.evaluate(a["final_value"], "2").note == "mistake:amplitude-missing"
    assert grader.evaluate(a["final_value"], "3").note == "mistake:input"
    assert "63,2 %" in v.steps[1].body["pt"] and "63.2 %" in v.steps[1].body["en"]


def test_an_unstable_pole_is_never_drawn(tmp_path):
    from exgen.sampling import Unsatisfiable

    with pytest.raises(Unsatisfiable, match="stable"):
        one_variant(tmp_path, exercise_yaml("first_order", '{plant: "1/(s - 2)"}', "{gain: 1}"))


def test_the_ordinary_commands_write_every_format(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["generate", str(BANK), "--format", "md,tex,ipynb,moodle,json", "--count", "3", "--out", str(out)]) == 0
    for lang in ("pt", "en"):
        assert (out / lang / "problems" / "s001.md").read_text(encoding="utf-8").count("$") > 4
        assert "\\frac" in (out / lang / "tex" / "s003-solutions.tex").read_text(encoding="utf-8")
        assert json.loads((out / lang / "notebooks" / "s002.ipynb").read_text(encoding="utf-8"))["cells"]
    assert list((out / "moodle").iterdir())
    key = json.loads((out / "key.json").read_text(encoding="utf-8"))
    assert {a["type"] for s in key["students"].values() for a in s["answers"].values()} == {"number"}
    course = tmp_path / "course"
    assert main(["nbgrader", str(BANK), "--course", str(course), "--assignment", "week01"]) == 0
    assert (course / "source" / "week01" / "week01.ipynb").is_file()
