"""Typed answers against labelled answer sets (tests/data/labelled/*.yaml).

Each case is an answer as a student types it, with the verdict a person expects: right, wrong,
mistaken in a known way (``mistake:<id>``), or malformed (``unparsable``).
"""

from __future__ import annotations

import math
import pathlib

import pytest
import yaml

from grader import evaluate
from grader.answers import TYPES
from repo_paths import DATA as _DATA

DATA = _DATA / "labelled"


def _load():
    out = {}
    for path in sorted(DATA.glob("*.yaml")):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        out[path.stem] = doc
    return out


LABELLED = _load()


def _params():
    for stem, doc in LABELLED.items():
        for group in doc["groups"]:
            for i, case in enumerate(group["cases"]):
                label = case["a"].replace("\n", "⏎")[:28]
                yield pytest.param(group["spec"], case,
                                   id=f"{stem}-{group['name']}-{i}-{label}")


@pytest.mark.parametrize("spec,case", list(_params()))
def test_labelled(spec, case):
    lang = case.get("lang", "en")
    v = evaluate(spec, case["a"], lang=lang)
    expected_score = case.get("score", 1.0 if case["correct"] else 0.0)
    got = (v.correct, v.note)
    assert got == (case["correct"], case["note"]), (v, case.get("why"))
    assert math.isclose(v.score, expected_score, abs_tol=1e-3), v
    assert 0.0 <= v.score <= 1.0
    assert v.feedback.strip(), v
    if "understood" in case:
        assert v.understood == case["understood"], v
    if "understood_has" in case:
        assert case["understood_has"] in v.understood, v
    if "feedback_has" in case:
        assert case["feedback_has"] in v.feedback, v
    if v.note == "unparsable":
        # "could not be read", never "wrong", and nothing is shown as understood
        assert v.understood == ""
        prefix = {"en": "Could not read the answer", "pt": "Não foi possível ler a resposta"}
        assert v.feedback.startswith(prefix[lang]), v.feedback
    else:
        assert v.understood.startswith({"en": "Understood: ", "pt": "Entendi: "}[lang]), v


def test_every_type_has_a_labelled_set():
    assert sorted(d["type"] for d in LABELLED.values()) == sorted(TYPES)
    for stem, doc in LABELLED.items():
        for group in doc["groups"]:
            assert group["spec"]["type"] == doc["type"], (stem, group["name"])


@pytest.mark.parametrize("stem", sorted(LABELLED))
def test_labelled_sets_cover_each_kind_of_answer(stem):
    cases = [c for g in LABELLED[stem]["groups"] for c in g["cases"]]
    assert len(cases) >= 15, stem
    notes = {c["note"] for c in cases}
    assert any(c["correct"] for c in cases)
    assert any(not c["correct"] and c["note"] not in ("unparsable",) and
               not c["note"].startswith("mistake:") for c in cases), "a wrong answer"
    assert "unparsable" in notes, "a malformed answer"
    assert any(n.startswith("mistake:") for n in notes), "a known mistake"
    if stem in ("number", "set", "list", "assignments", "yesno", "choice"):
        assert any(c.get("lang") == "pt" for c in cases), "Portuguese input"


def test_sets_and_numbers_have_more_cases():
    count = {stem: sum(len(g["cases"]) for g in d["groups"]) for stem, d in LABELLED.items()}
    assert count["set"] >= 50
    assert count["number"] >= 40


# --- behaviour a user notices, beyond the tables ------------------------------------------


def test_understood_in_portuguese_uses_decimal_comma():
    spec = {"type": "set", "expected": "(15/2, oo)", "variable": "K"}
    v = evaluate(spec, "]7,5; +∞[", lang="pt")
    assert v.correct and v.understood.startswith("Entendi: K ∈ ")
    v_en = evaluate(spec, "K > 7.5", lang="en")
    assert v_en.understood.startswith("Understood: K ∈ ")


def test_feedback_language_follows_lang():
    spec = {"type": "set", "expected": "(0, 20)", "variable": "K"}
    en = evaluate(spec, "K < 20", lang="en")
    pt = evaluate(spec, "K < 20", lang="pt")
    assert en.note == pt.note == "missing-lower-bound"
    assert "lower bound is missing" in en.feedback
    assert "falta um limite inferior" in pt.feedback


def test_wrong_answer_feedback_does_not_reveal_the_expected_value():
    spec = {"type": "number", "expected": "15/2"}
    v = evaluate(spec, "8")
    assert "15/2" not in v.feedback and "7.5" not in v.feedback
    spec = {"type": "set", "expected": "(0, 20)", "variable": "K"}
    for answer in ("K > 0", "0 < K < 25", "K < 20"):
        v = evaluate(spec, answer)
        assert "20" not in v.feedback.replace(answer, ""), v


def test_correct_decimal_shows_exact_value():
    v = evaluate({"type": "number", "expected": "sqrt(5)/2 + 3/2"}, "2.618")
    assert v.correct and v.feedback == "Correct. Exact value: √(5)/2 + 1.5.", v.feedback
    v = evaluate({"type": "number", "expected": "sqrt(5)/2 + 3/2"}, "2,618", lang="pt")
    assert v.correct and "Valor exato" in v.feedback


def test_unparsable_feedback_says_what_and_where():
    v = evaluate({"type": "number", "expected": "1"}, "2 +* 3")
    assert v.note == "unparsable" and not v.correct and v.score == 0
    detail = v.feedback.split(":", 1)[1].strip()
    assert detail and "character" in detail  # what, and where
    v_pt = evaluate({"type": "number", "expected": "1"}, "2 +* 3", lang="pt")
    assert v_pt.feedback.startswith("Não foi possível ler a resposta")
    assert "caractere" in v_pt.feedback


def test_unknown_name_is_unparsable_not_wrong():
    v = evaluate({"type": "set", "expected": "(0, oo)", "variable": "K"}, "k > 0")
    assert v.note == "unparsable"
    assert "k" in v.feedback


def test_tf_cancellation_policy():
    allow = {"type": "tf", "expected": "1/(s + 2)"}
    forbid = dict(allow, cancellation="forbid")
    answer = "(s - 1)/(s^2 + s - 2)"
    va, vf = evaluate(allow, answer), evaluate(forbid, answer)
    assert (va.correct, va.note, va.score) == (True, "cancelled-pole-zero", 1.0)
    assert (vf.correct, vf.note, vf.score) == (False, "cancelled-pole-zero", 0.0)
    assert "s - 1" in va.feedback or "s − 1" in va.feedback


def test_numeric_points_are_deterministic():
    from grader.answers import prepare

    spec = {"type": "expression", "expected": "exp(-zeta)", "names": ["zeta"]}
    import sympy as sp

    z = sp.Symbol("zeta")
    a = [prepare(spec).point(z, i, "real") for i in range(6)]
    b = [prepare(dict(spec)).point(z, i, "real") for i in range(6)]
    assert a == b
    assert len(set(a)) == 6


def test_mistake_checked_with_the_types_own_tolerance():
    spec = {"type": "set", "expected": "(15/2, oo)", "variable": "K",
            "mistakes": [{"expected": "(6, oo)", "note": "mistake:coefficient-of-s"}]}
    assert evaluate(spec, "K > 6.001").note == "mistake:coefficient-of-s"
    assert evaluate(spec, "K >= 6").note != "mistake:coefficient-of-s"  # endpoint type exact


def test_right_answer_wins_over_an_equal_mistake():
    spec = {"type": "number", "expected": "2",
            "mistakes": [{"expected": "2", "note": "mistake:same"}]}
    assert evaluate(spec, "2").note == "correct"
