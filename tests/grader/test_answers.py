"""Typed answers against labelled answer sets (tests/data/labelled/*.yaml).

Each case is an answer as a student types it, with the verdict a person expects: right, wrong,
mistaken in a known way (``mistake:<id>``), or malformed (``unparsable``).
"""

from __future__ import annotations

import ast
import math

import pytest
import yaml

from grader import SpecError, evaluate, validate_spec
from grader.answers import TYPES, Preview, asking, preview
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
    v = evaluate({"type": "set", "expected": "(0, oo)", "variable": "K"}, "x > 0")
    assert v.note == "unparsable"
    assert "x" in v.feedback


def test_tf_cancellation_policy():
    allow = {"type": "tf", "expected": "1/(s + 2)"}
    forbid = dict(allow, cancellation="forbid")
    answer = "(s - 1)/(s^2 + s - 2)"
    va, vf = evaluate(allow, answer), evaluate(forbid, answer)
    assert (va.correct, va.note, va.score) == (True, "cancelled-pole-zero", 1.0)
    assert (vf.correct, vf.note, vf.score) == (False, "cancelled-pole-zero", 0.0)
    assert "s - 1" in va.feedback or "s − 1" in va.feedback


@pytest.mark.parametrize("expected,answer,note", [
    ("1/(s + 2)", "(s+1)/((s+1)(s+2))", "cancelled-pole-zero"),  # SymPy merges it as it builds
    ("(3*s + 6)/(s**2 + 2*s)", "3/s", "missing-pole-zero"),     # together() took the content
    ("(3*s + 6)/(s**2 + 2*s)", "3(s+2)/(s(s+2))", "correct"),
    ("(s + 1)/s**2", "1/s + 1/s^2", "correct"),                  # no factor over the lcd
    ("(s + 1)/s**2", "(s^2 + s)/s^3", "cancelled-pole-zero"),
])
def test_tf_cancellation_sees_the_form_as_written(expected, answer, note):
    verdict = evaluate({"type": "tf", "expected": expected, "cancellation": "forbid"}, answer)
    assert verdict.note == note and verdict.correct == (note == "correct")


@pytest.mark.parametrize("answer,score,note", [
    ("s^3 + 5s^2 + (K+6)s + 9K", 1.0, "correct"),
    ("s^3+5s^2+6s+Ks+9K", 1.0, "correct"),
    ("2s^3 + 10s^2 + (2K+12)s + 18K", 1.0, "correct"),  # up_to_constant
    ("s(s+2)(s+3) + K(s+9)", 0.5, "not-expanded"),
    ("s^2(s+5) + (K+6)s + 9K", 0.5, "not-expanded"),
    ("s^3 + 5s^2 + (6 - K)s - 9K", 0.0, "wrong"),
])
def test_a_polynomial_asked_in_powers_of_s(answer, score, note):
    spec = {"type": "polynomial", "expected": "K*s + 9*K + s**3 + 5*s**2 + 6*s",
            "names": ["s", "K"], "up_to_constant": True, "expanded": True}
    verdict = evaluate(spec, answer)
    assert (verdict.score, verdict.note) == (score, note)
    assert evaluate(dict(spec, expanded=False), "s(s+2)(s+3) + K(s+9)").correct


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


# --- what a type declares, and how it is asked ----------------------------------------------


def test_every_type_declares_the_notes_it_gives():
    for stem, doc in LABELLED.items():
        kind = TYPES[doc["type"]]
        for case in (c for g in doc["groups"] for c in g["cases"]):
            note = case["note"]
            assert note in ("correct", "wrong", "unparsable") or note.startswith("mistake:") \
                or note in kind.notes, (stem, note)


def test_every_type_has_an_example_in_each_language():
    for name, kind in TYPES.items():
        assert kind.name == name
        for lang in ("en", "pt"):
            assert kind.example(lang, ("a", "b")).strip(), (name, lang)
    assert TYPES["choice"].example("en", ("a", "b")) == '"a" | "b"'


CHOICE = {"type": "choice", "expected": "b",
          "options": [{"id": "a", "label": {"en": "stable", "pt": "estável"}},
                      {"id": "b", "label": {"en": "unstable", "pt": "instável"}}]}
ASKED = [
    {"type": "number", "expected": "15/2"},
    {"type": "number", "expected": "oo"},
    {"type": "integer", "expected": "2"},
    {"type": "set", "expected": "(0, 1) U (1, oo)", "variable": "K"},
    {"type": "set", "expected": "(-oo, 3)", "variable": "K"},
    {"type": "assignments", "expected": {"K_P": "9", "K_D": "5/2"}},
    {"type": "yesno", "expected": "no"},
    CHOICE,
    {"type": "tf", "expected": "1/(s + 1)"},
    {"type": "list", "expected": "-1, -2"},
]


def _right_responses(asked, lang):
    """What a student who is right types in each Moodle field."""
    out = []
    for f in asked.fields:
        if isinstance(f, asking.Numerical):
            text = repr(f.value)
            out.append(text.replace(".", ",") if lang == "pt" else text)
        elif isinstance(f, asking.ShortAnswer):
            out.append(f.right[0])
        else:
            out.append(next(text for text, right, _ in f.options if right))
    return out


@pytest.mark.parametrize("lang", ["en", "pt"])
@pytest.mark.parametrize("spec", ASKED, ids=lambda s: f"{s['type']}-{s['expected']}")
def test_each_moodle_field_regrades_its_right_response(spec, lang):
    asked = TYPES[spec["type"]].moodle(spec, lang)
    for f, text in zip(asked.fields, _right_responses(asked, lang)):
        assert evaluate(f.regrade, text, lang).correct, (f.regrade, text)


def test_several_fields_for_one_answer():
    asked = TYPES["set"].moodle({"type": "set", "expected": "(0, 1) U (1, oo)"}, "en")
    assert [type(f).__name__ for f in asked.fields] == ["MultiChoice", "Numerical", "Numerical",
                                                         "MultiChoice", "MultiChoice", "Numerical",
                                                         "ShortAnswer", "MultiChoice"]
    assert asked.faithful and asked.fields[6].right[0] == "oo"  # an infinity is typed
    gains = {"type": "assignments", "expected": {"K_P": "9", "K_D": "2"}}
    asked = TYPES["assignments"].moodle(gains, "en")
    assert [f.value for f in asked.fields] == [2.0, 9.0]  # in the order of the names
    symbolic = {"type": "assignments", "expected": {"K_P": "omega_n**2 - 5", "K_D": "1"}}
    assert not TYPES["assignments"].moodle(symbolic, "en").faithful  # left for the regrade


def test_a_stated_precision_sets_the_tolerance():
    spec = {"type": "number", "expected": "sqrt(2)", "precision": 3}  # 1.41421...: ± 0.005
    assert evaluate(spec, "1.41").correct and evaluate(spec, "1.414").correct
    assert not evaluate(spec, "1.40").correct
    # issue 11: 3 significant figures by default (half a unit of the last digit shown)
    assert evaluate({"type": "number", "expected": "sqrt(2)"}, "1.41").correct
    assert evaluate(dict(spec, precision=True), "1.41").correct  # true: 3 figures
    (field,) = TYPES["number"].moodle(spec, "en").fields
    assert field.tolerance == pytest.approx(0.005)
    spec_1234 = {"type": "number", "expected": "1234", "precision": 2}  # ± 50
    (field,) = TYPES["number"].moodle(spec_1234, "en").fields
    assert field.tolerance == pytest.approx(50)
    spec = {"type": "set", "expected": "(sqrt(2), oo)", "variable": "K", "precision": 3}
    assert evaluate(spec, "K > 1.41").correct


def test_a_unit_is_written_after_the_field_and_may_be_typed():
    spec = {"type": "number", "expected": "5/2", "unit": "rad/s"}
    assert evaluate(spec, "2.5 rad/s").correct and evaluate(spec, "2.5").correct
    # issue 11: the precision wanted follows the unit ("(give 3 significant figures)")
    assert TYPES["number"].moodle(spec, "en").parts[1] == " rad/s"


@pytest.mark.parametrize("spec,fragment", [
    ({"type": "number", "expected": "1", "precision": 0}, "'precision' must be"),
    ({"type": "number", "expected": "1", "unit": ""}, "'unit' must be"),
    ({"type": "tf", "expected": "1/s", "unit": "s"}, "does not apply"),
])
def test_precision_and_unit_are_checked(spec, fragment):
    with pytest.raises(SpecError, match=fragment):
        validate_spec(spec)


LITERALS = [
    ({"type": "integer", "expected": "16"}, "en", "16"),
    ({"type": "number", "expected": "16"}, "en", "16"),
    ({"type": "number", "expected": "55/4"}, "en", '"55/4"'),
    ({"type": "set", "expected": "K > 55/4", "variable": "K"}, "en", '"K > 55/4"'),
    ({"type": "yesno", "expected": "sim"}, "pt", "True"),
    ({"type": "list", "expected": "-1, -5/2"}, "pt", '"-1; -5/2"'),
    (CHOICE, "en", '"b"'),
]


@pytest.mark.parametrize("spec,lang,literal", LITERALS)
def test_the_literal_of_a_notebook_answer_cell_is_graded_right(spec, lang, literal):
    from grader.notebook import answer_text

    assert TYPES[spec["type"]].literal(spec, lang) == literal
    value = ast.literal_eval(literal)
    assert evaluate(spec, answer_text(value, lang, kind=spec["type"]), lang).correct


def test_preview_echoes_what_was_understood_without_grading():
    spec = {"type": "set", "expected": "(15/2, oo)", "variable": "K"}
    wrong = preview(spec, "K > 0")
    assert wrong == Preview(True, "Understood: K ∈ (0, ∞)", "")
    bad = preview(spec, "K > ((")
    assert not bad.readable and bad.understood == ""
    assert bad.message == evaluate(spec, "K > ((").feedback
    assert preview(spec, "K > 7,5", "pt").understood == "Entendi: K ∈ (7,5; ∞)"


# --- issue 11: rounding, units, names ---------------------------------------------------------

OMEGA = {"type": "number", "expected": "sqrt(11)/2", "unit": "rad/s"}  # 1.65831...


@pytest.mark.parametrize("spec,answer,lang,correct,note", [
    (OMEGA, "1.66", "en", True, "correct"),  # 3 figures, within half a unit of the last
    (OMEGA, "1,66", "pt", True, "correct"),
    (OMEGA, "1.658", "en", True, "correct"),
    (OMEGA, "1.6583123951777", "en", True, "correct"),
    (OMEGA, "1,66·10^0", "pt", True, "correct"),
    (OMEGA, "√11/2", "pt", True, "correct"),
    (OMEGA, "1.65", "en", False, "wrong"),  # truncated
    (OMEGA, "1,65", "pt", False, "wrong"),
    (OMEGA, "1.7", "en", False, "too-few-digits"),
    (OMEGA, "1,7", "pt", False, "too-few-digits"),
    ({"type": "number", "expected": "15/2"}, "7.503", "en", True, "correct"),  # rtol
    ({"type": "number", "expected": "15/2"}, "7.52", "en", False, "wrong"),
    ({"type": "number", "expected": "15/2"}, "7.5", "en", True, "correct"),  # exact
    ({"type": "number", "expected": "1/4"}, "0,25", "pt", True, "correct"),  # exact, 2 figures
    ({"type": "number", "expected": "1/11"}, "0.091", "en", False, "too-few-digits"),
    ({"type": "number", "expected": "1/11"}, "0,0909", "pt", True, "correct"),
    ({"type": "number", "expected": "1296"}, "1297", "en", False, "wrong"),  # exact form
    ({"type": "number", "expected": "1296"}, "1297", "pt", False, "wrong"),
    ({"type": "number", "expected": "1296"}, "1.30e3", "en", True, "correct"),
    ({"type": "number", "expected": "1296"}, "1300", "en", False, "wrong"),
    ({"type": "number", "expected": "1296"}, "1,296", "en", True, "correct"),  # thousands
    ({"type": "integer", "expected": "2"}, "2.0", "pt", True, "correct"),
    ({"type": "integer", "expected": "2"}, "2.0000000000000000001", "en", False, "not-integer"),
    ({"type": "polynomial", "expected": "s^2 + 1296"}, "s^2 + 1297", "en", False, "wrong"),
    ({"type": "polynomial", "expected": "s^2 + 1296"}, "s^2 + 1297", "pt", False, "wrong"),
    ({"type": "tf", "expected": "1/(s^2 + 1296)"}, "1/(s^2 + 1297)", "en", False, "wrong"),
    ({"type": "polynomial", "expected": "s^2 + 4*s*sqrt(21)/ 4 + 15.1715"},
     "s^2 + 4,58s + 15,2", "pt", True, "correct"),
    ({"type": "list", "expected": "-1297"}, "-1296", "en", False, "wrong-items"),
    ({"type": "list", "expected": "-1/2 + sqrt(11)/2*j, -1/2 - sqrt(11)/2*j"},
     "-0,5 ± 1,66j", "pt", True, "correct"),
    ({"type": "list", "expected": "-1/2 + sqrt(11)/2*j, -1/2 - sqrt(11)/2*j"},
     "-0.5 ± 1.7j", "en", False, "too-few-digits"),
    ({"type": "complex", "expected": "-1/2 + sqrt(11)/2*j"}, "-0.5 + 1.66j", "en", True,
     "correct"),
    ({"type": "complex", "expected": "-1/2 + sqrt(11)/2*j"}, "-0,5 - 1,66j", "pt", False,
     "conjugate"),
    ({"type": "assignments", "expected": {"K_P": "pi^2 + log(10)^2", "K_D": "2*log(10) - 1"}},
     "K_P = 15,2; K_D = 3,61", "pt", True, "correct"),
])
def test_rounding_to_three_significant_figures(spec, answer, lang, correct, note):
    v = evaluate(spec, answer, lang)
    assert (v.correct, v.note) == (correct, note), v


def test_too_few_digits_says_how_many_in_each_language():
    assert "3 significant figures" in evaluate(OMEGA, "1.7", "en").feedback
    assert "3 algarismos significativos" in evaluate(OMEGA, "1,7", "pt").feedback
    four = dict(OMEGA, precision=4)
    assert evaluate(four, "1.658", "en").correct
    v = evaluate(four, "1,66", "pt")
    assert v.note == "too-few-digits" and "4 algarismos" in v.feedback


@pytest.mark.parametrize("spec,answer,lang,correct,note", [
    (OMEGA, "1.658 rad/s", "en", True, "correct"),
    (OMEGA, "1,658rad/s", "pt", True, "correct"),
    (OMEGA, "1.6583 rad/sec", "en", True, "correct"),
    (OMEGA, "1,6583 rad/seg", "pt", True, "correct"),
    (OMEGA, "1.658 s", "en", False, "wrong-unit"),
    (OMEGA, "1,658 Hz", "pt", False, "wrong-unit"),
    (OMEGA, "1,658 rad/s²", "pt", False, "wrong-unit"),
    ({"type": "number", "expected": "1/4", "unit": "s"}, "250 ms", "en", True, "correct"),
    ({"type": "number", "expected": "1/4", "unit": "s"}, "250 ms", "pt", True, "correct"),
    ({"type": "number", "expected": "1/4", "unit": "s"}, "0.25 ms", "en", False, "wrong"),
    ({"type": "number", "expected": "1/4", "unit": "s"}, "250", "pt", False, "wrong"),
    ({"type": "number", "expected": "2", "unit": "s"}, "ts = 2 seg", "pt", True, "correct"),
    ({"type": "number", "expected": "pi/(2*sqrt(3))", "unit": "s"}, "907 ms", "pt", True,
     "correct"),
    ({"type": "number", "expected": "50", "unit": "rad"}, "50 mA", "en", False, "wrong-unit"),
    ({"type": "number", "expected": "exp(-pi/sqrt(3))", "unit": "%"}, "16,3 %", "pt", True,
     "correct"),
    ({"type": "number", "expected": "exp(-pi/sqrt(3))", "unit": "%"}, "16.3%", "en", True,
     "correct"),
    ({"type": "number", "expected": "exp(-pi/sqrt(3))", "unit": "%"}, "0.163", "en", True,
     "correct"),
    ({"type": "number", "expected": "exp(-pi/sqrt(3))", "unit": "%"}, "0,163 %", "pt", False,
     "wrong"),
    ({"type": "number", "expected": "exp(-pi/sqrt(3))", "unit": "%"}, "16.3", "en", False,
     "ambiguous"),
])
def test_units(spec, answer, lang, correct, note):
    v = evaluate(spec, answer, lang)
    assert (v.correct, v.note) == (correct, note), v


def test_a_wrong_unit_has_its_own_feedback():
    v = evaluate(OMEGA, "1.658 s", "en")
    assert "rad/s" in v.feedback and "unknown name" not in v.feedback
    v = evaluate(OMEGA, "1,658 Hz", "pt")
    assert "Hz" in v.feedback and "unidade" in v.feedback


@pytest.mark.parametrize("spec,answer,lang", [
    ({"type": "set", "expected": "(15/2, oo)", "variable": "K"}, "k > 7,5", "pt"),
    ({"type": "set", "expected": "(15/2, oo)", "variable": "K"}, "k > 7.5", "en"),
    ({"type": "assignments", "expected": {"K_P": "16", "K_D": "3"}}, "Kp = 16; kd = 3", "pt"),
    ({"type": "assignments", "expected": {"K_P": "16", "K_D": "3"}}, "KP = 16, K_d = 3", "en"),
    ({"type": "expression", "expected": "omega_n^2/K_I", "names": ["omega_n", "K_I"]},
     "wn^2/Ki", "en"),
    ({"type": "expression", "expected": "omega_n^2/K_I", "names": ["omega_n", "K_I"]},
     "ωn²/Ki", "pt"),
    ({"type": "expression", "expected": "2*zeta*omega_n - 1", "names": ["zeta", "omega_n"]},
     "2ξwn - 1", "pt"),
    ({"type": "polynomial", "expected": "s^3 + 5*s^2 + (K - 6)*s + K"},
     "s^3 + 5s^2 + (k - 6)s + k", "en"),
])
def test_usual_spellings_of_names(spec, answer, lang):
    v = evaluate(spec, answer, lang)
    assert v.correct, v


def test_names_that_differ_only_in_case_and_case_sensitive_specs():
    both = {"type": "expression", "expected": "K/k", "names": ["K", "k"]}
    assert not evaluate(both, "k/K").correct  # K and k both exist: never folded
    strict = {"type": "set", "expected": "(15/2, oo)", "variable": "K", "case_sensitive": True}
    assert evaluate(strict, "k > 7.5").note == "unparsable"
    assert evaluate(dict(strict, case_sensitive=False), "k > 7.5").correct
    with pytest.raises(SpecError, match="case_sensitive"):
        validate_spec(dict(strict, case_sensitive="yes"))


@pytest.mark.parametrize("spec,answer,lang,must_not", [
    ({"type": "number", "expected": "15/2"}, "-7.5", "en", ["7.5", "15/2"]),
    ({"type": "number", "expected": "15/2"}, "-7,5", "pt", ["7,5", "15/2"]),
    ({"type": "complex", "expected": "-1/2 + sqrt(11)/2*j"}, "-0.5 - 1.66j", "en",
     ["1.66", "√", "sqrt"]),
    ({"type": "complex", "expected": "-1/2 + sqrt(11)/2*j"}, "-0,5 - 1,66j", "pt",
     ["1,66", "√", "sqrt"]),
    ({"type": "list", "expected": "-1, -2"}, "1, 2", "en", ["-1", "-2"]),
])
def test_wrong_sign_and_conjugate_do_not_give_the_answer_away(spec, answer, lang, must_not):
    v = evaluate(spec, answer, lang)
    assert not v.correct and v.note in ("wrong-sign", "conjugate")
    assert not any(s in v.feedback for s in must_not), v.feedback


def test_decimal_comma_in_english_and_number_format_in_portuguese():
    v = evaluate({"type": "number", "expected": "15/2"}, "7,5", "en")
    assert v.note == "unparsable" and "decimal separator is a point" in v.feedback
    assert "7.5" not in v.feedback
    v = evaluate(OMEGA, "1,658 rad/s", "en")
    assert not v.correct and v.note == "decimal-comma"
    v = evaluate({"type": "number", "expected": "3/8", "unit": "%"}, "37,5 %", "pt")
    assert v.correct and v.understood == "Entendi: 37,5 %"
    v = evaluate({"type": "complex", "expected": "-1/2 + sqrt(3)/2*j"}, "-0,5 + 0,866j", "pt")
    assert v.understood == "Entendi: -0,5 + 0,866j"


def test_list_feedback_plurals():
    spec = {"type": "list", "expected": "-1, -2, -3"}
    assert "falta um" in evaluate(spec, "-1; -2", "pt").feedback
    assert "faltam 2" in evaluate(spec, "-1", "pt").feedback
    assert "one is missing" in evaluate(spec, "-1, -2", "en").feedback
    assert "1 of the 3 values is right" in evaluate(spec, "-1, -5, -6", "en").feedback
    assert "1 dos 3 valores está certo" in evaluate(spec, "-1; -5; -6", "pt").feedback


def test_moodle_numerical_fields_state_the_precision():
    spec = {"type": "number", "expected": "sqrt(11)/2", "unit": "rad/s"}
    asked = TYPES["number"].moodle(spec, "pt")
    assert asked.parts[-1] == " (um número decimal, como 0,125, não uma fração; 3 algarismos significativos)"
    (field,) = asked.fields
    assert field.tolerance == pytest.approx(0.005)  # every 3-figure rounding is accepted
    assert "significant figures" in TYPES["number"].moodle(spec, "en").parts[-1]


def test_a_unit_where_the_question_names_none_is_harmless():
    spec = {"type": "number", "expected": "sqrt(11)/2"}
    assert evaluate(spec, "w = 1.658 rad/s", "en").correct
    assert evaluate(spec, "1,658 rad/s", "pt").correct
    assert evaluate({"type": "number", "expected": "2*pi"}, "2pi").correct  # not a unit


def test_the_usual_spellings_do_not_crowd_the_unknown_name_message():
    v = evaluate({"type": "assignments", "expected": {"K_P": "16", "K_D": "3"}}, "Kx = 16")
    assert v.note == "unparsable" and "(allowed: K_D, K_P)" in v.feedback
    v = evaluate({"type": "assignments", "expected": {"K_P": "16", "K_D": "3"}}, "Kx = 16", "pt")
    assert "(permitidos: K_D, K_P)" in v.feedback
