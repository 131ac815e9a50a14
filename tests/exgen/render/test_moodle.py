"""Moodle XML export: structure as Moodle's importer expects it, answers as the key says."""

from __future__ import annotations

import re

import pytest
from moodle_check import check_moodle_xml
from moodle_rules import cloze
from render_fixtures import make_pset

from exgen.render import RENDERERS
from exgen.render import cloze as cloze_render
from grader.answers import answer_type


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("moodle")
    return out, RENDERERS["moodle"].write(make_pset(), out)


def test_one_file_per_language_and_valid_structure(written):
    out, paths = written
    assert sorted(p.relative_to(out).as_posix() for p in paths) == ["moodle/en.xml", "moodle/pt.xml"]
    for path in paths:
        counts = check_moodle_xml(path.read_bytes())
        # a category per exercise, one question per variant (the hand-built set has 2 sheets)
        assert len(counts) == 3 and set(counts.values()) == {2}


def test_same_set_same_bytes(tmp_path):
    a = RENDERERS["moodle"].write(make_pset(), tmp_path / "a")
    b = RENDERERS["moodle"].write(make_pset(), tmp_path / "b")
    assert [p.read_bytes() for p in a] == [p.read_bytes() for p in b]


def _cloze(spec, lang, points=1):
    """One answer's Cloze text, and the fields Moodle 4.5.15 reads in it (the port)."""
    asked = answer_type(spec["type"]).moodle(spec, lang)
    text = cloze_render.answer_fields(asked, cloze_render.weights([points], [len(asked.fields)])[0])
    question = cloze.qtype_multianswer_extract_question(text)
    assert not cloze.qtype_multianswer_validate_question(question, "pt_br" if lang == "pt" else lang)
    return asked, text, question.subquestions


def test_numerical_fields_carry_the_key_tolerance():
    spec = {"type": "number", "expected": "15/2", "rtol": 1e-2,
            "mistakes": [{"expected": "0", "note": "mistake:x", "feedback": {"en": "only $a_n > 0$"}}]}
    asked, text, (field,) = _cloze(spec, "en", points=2)
    assert asked.faithful and field.type_token == "NUMERICAL" and field.defaultmark == "2"
    assert [(a.text, a.tolerance, a.fraction) for a in field.answers] == [("7.5", "0.075", 1.0), ("0", "1e-09", 0.0)]
    assert field.answers[1].feedback == r"only \(a_n &gt; 0\)"  # HTML, math for MathJax
    assert "decimal number" in text


def test_interval_as_brackets_and_bounds():
    spec = {"type": "set", "expected": "(0, 1] U (2, oo)", "variable": "K"}
    _asked, _text, fields = _cloze(spec, "pt")
    assert [f.type_token for f in fields] == ["MULTICHOICE", "NUMERICAL", "NUMERICAL", "MULTICHOICE",
                                               "MULTICHOICE", "NUMERICAL", "SHORTANSWER", "MULTICHOICE"]
    right = [next(a.text for a in f.answers if a.fraction == 1) for f in fields]
    assert right == ["( aberto", "0", "1", "] fechado", "( aberto", "2", "oo", ") aberto"]
    assert {"oo", "∞", "+∞", "inf"} <= {a.text for a in fields[6].answers}
    assert fields[6].qtype == "shortanswer"


def test_answers_and_feedback_decode_to_what_was_meant():
    spec = {"type": "expression", "expected": "2/(3*K_P)", "names": ["K_P"],
            "mistakes": [{"expected": "2/(3*K_D)", "note": "mistake:d", "feedback": {"en": "a ~ b # c } d & <x>"}}]}
    asked, text, (field,) = _cloze(spec, "en")
    assert not asked.faithful and "grader grade" in text  # the field says the regrade decides
    assert [a.text for a in field.answers] == ["2/(3*K_P)", "2/(3*K_D)"]  # no stray backslash
    assert field.answers[1].feedback == "a ∼ b # c } d &amp; &lt;x&gt;"  # the HTML that shows it


def test_polynomial_and_transfer_function_as_coefficients():
    _a, _t, fields = _cloze({"type": "polynomial", "expected": "2*s**2 + 6*s + 4", "up_to_constant": True}, "en")
    assert [a.text for f in fields for a in f.answers] == ["3", "2"]  # s^2 + 3 s + 2, monic
    _a, _t, fields = _cloze({"type": "tf", "expected": "(4*s + 8)/(2*s**2 + 6*s + 4)"}, "en")
    assert [f.answers[0].text for f in fields] == ["2", "1"]  # 2/(s + 1): no common factor, monic


@pytest.mark.parametrize("points,counts,expected", [
    ([2, 1], [4, 1], [[1, 1, 1, 1], [2]]),
    ([0.5, 1.5], [1, 1], [[1], [3]]),
    ([1, 1, 2], [3, 1, 1], [[1, 1, 1], [3], [6]]),
    ([1, 2], [2, 2], [[1, 1], [2, 2]]),
])
def test_weights_are_whole_and_proportional(points, counts, expected):
    assert cloze_render.weights(points, counts) == expected


def test_images_are_embedded(written):
    out, paths = written
    text = paths[0].read_text(encoding="utf-8")
    refs = re.findall(r"@@PLUGINFILE@@/([\w.-]+\.png)", text)
    assert refs, "the hand-built set has figures"
    for ref in set(refs):
        assert f'<file name="{ref}" path="/" encoding="base64">' in text
