"""Moodle XML export: structure as Moodle's importer expects it, answers as the key says."""

from __future__ import annotations

import re

import pytest

from exgen.render import RENDERERS, moodle
from moodle_check import CLOZE_FIELD, check_cloze_text, check_moodle_xml
from render_fixtures import make_pset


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


def test_numerical_fields_carry_the_key_tolerance():
    spec = {"type": "number", "expected": "15/2", "rtol": 1e-2,
            "mistakes": [{"expected": "0", "note": "mistake:x", "feedback": {"en": "only a_n > 0"}}]}
    fields, exact = moodle.answer_fields(spec, 2, "en")
    assert exact and check_cloze_text(fields) == 1
    assert "%100%7.5:0.075" in fields and "%0%0:" in fields and "only a_n > 0" in fields


def test_stability_range_as_its_bounds():
    spec = {"type": "set", "expected": "(0, 1) U (1, oo)", "variable": "K"}
    fields, _ = moodle.answer_fields(spec, 2, "pt")
    assert check_cloze_text(fields) == 4
    kinds = [m[1] for m in CLOZE_FIELD.findall(fields)]
    assert kinds == ["NUMERICAL", "NUMERICAL", "NUMERICAL", "SHORTANSWER"]
    assert "%100%oo" in fields and " ou " in fields


def test_cloze_special_characters_are_escaped():
    spec = {"type": "tf", "expected": "1/(s^2 + 2*s + 5)",
            "mistakes": [{"expected": "1/(s+1)", "feedback": {"en": "a ~ b # c } d"}}]}
    fields, exact = moodle.answer_fields(spec, 1, "en")
    assert not exact  # compared as text by Moodle: the question says so
    assert check_cloze_text(fields) == 1
    assert r"1\/(s^2 + 2*s + 5)" in fields and r"a \~ b \# c \} d" in fields


def test_images_are_embedded(written):
    out, paths = written
    text = paths[0].read_text(encoding="utf-8")
    refs = re.findall(r"@@PLUGINFILE@@/([\w.-]+\.png)", text)
    assert refs, "the hand-built set has figures"
    for ref in set(refs):
        assert f'<file name="{ref}" path="/" encoding="base64">' in text
