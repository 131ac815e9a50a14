"""The verdict, spec validation, the bounded ``check`` and what ``import grader`` costs."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import grader
from grader import SpecError, Verdict, check, evaluate

KEYS = ["correct", "score", "feedback", "note", "understood"]
SET_SPEC = {"id": "ex1.range", "type": "set", "expected": "(15/2, oo)", "variable": "K",
            "mistakes": [{"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                          "feedback": {"en": "Only the coefficients.",
                                       "pt": "Só os coeficientes."}}]}


# --- Verdict ------------------------------------------------------------------------------


def test_verdict_json_has_exactly_the_five_keys():
    v = evaluate(SET_SPEC, "K > 7.5")
    data = v.to_json()
    assert list(data) == KEYS
    assert isinstance(data["correct"], bool) and isinstance(data["score"], float)
    assert Verdict.from_json(json.loads(json.dumps(data))) == v


def test_api_exports():
    assert set(grader.__all__) >= {"check", "evaluate", "Verdict", "SpecError"}


# --- spec validation: the instructor's error, one clear line --------------------------------


@pytest.mark.parametrize("spec,fragment", [
    ("not a dict", "must be an object"),
    ({"type": "numbr", "expected": "1"}, "unknown type"),
    ({"type": "number"}, "'expected' is missing"),
    ({"type": "number", "expected": "1", "rtol": -1}, "'rtol'"),
    ({"type": "number", "expected": "1", "rtoll": 0.1}, "did you mean 'rtol'"),
    ({"type": "number", "expected": "1", "options": {"a": "A"}}, "does not apply"),
    ({"type": "set", "expected": "(0, 1)", "partial": {"bound": 0.5}}, "partial-credit key"),
    ({"type": "set", "expected": "(0, 1)", "partial": {"bounds": 2}}, "in [0, 1]"),
    ({"type": "number", "expected": "1", "mistakes": [{"expected": "2"}]}, "give a 'note'"),
    ({"type": "number", "expected": "1", "mistakes": [{"expected": "2", "id": "x",
                                                       "score": 3}]}, "'score'"),
    ({"type": "choice", "expected": "d", "options": {"a": "A", "b": "B"}}, "not an option id"),
    ({"type": "choice", "expected": "a"}, "'options' is missing"),
    ({"type": "table", "expected": [["1"]], "compare": "cols"}, "'compare'"),
    ({"type": "tf", "expected": "1/s", "cancellation": "maybe"}, "'cancellation'"),
    ({"type": "assignments", "expected": ["K", "1"]}, "object name -> value"),
    ({"type": "number", "expected": ""}, "is empty"),
])
def test_bad_spec_structure(spec, fragment):
    with pytest.raises(SpecError) as info:
        evaluate(spec, "1")
    message = str(info.value)
    assert fragment in message and "\n" not in message


@pytest.mark.parametrize("spec,fragment", [
    ({"id": "q1", "type": "set", "expected": "(15/2, oo", "variable": "K"}, "cannot be read"),
    ({"type": "number", "expected": "K + 1"}, "not a number"),
    ({"type": "integer", "expected": "5/2"}, "not an integer"),
    ({"type": "polynomial", "expected": "1/s"}, "not a polynomial"),
    ({"type": "yesno", "expected": "perhaps"}, "not yes or no"),
    ({"type": "number", "expected": "1", "mistakes": [{"expected": "((", "id": "x"}]},
     "mistakes[0].expected"),
])
def test_bad_spec_values(spec, fragment):
    with pytest.raises(SpecError) as info:
        evaluate(spec, "1")
    assert fragment in str(info.value) and "\n" not in str(info.value)


def test_spec_error_names_the_question():
    with pytest.raises(SpecError, match="'q7'"):
        evaluate({"id": "q7", "type": "number", "expected": "(("}, "1")


def test_bad_language():
    with pytest.raises(ValueError):
        evaluate(SET_SPEC, "K > 7.5", lang="fr")
    assert evaluate(SET_SPEC, "K > 7,5", lang="pt-BR").correct


def test_unknown_extension_keys_are_ignored():
    spec = dict(SET_SPEC, **{"x-source": "bank.yaml:3", "title": {"en": "Range"}})
    assert evaluate(spec, "K > 7.5").correct


# --- mistakes -----------------------------------------------------------------------------


def test_mistake_note_feedback_and_default_score():
    v = evaluate(SET_SPEC, "K > 0", lang="pt")
    assert v.to_json() == {"correct": False, "score": 0.0, "feedback": "Só os coeficientes.",
                           "note": "mistake:positive-coefficients",
                           "understood": v.understood}
    assert v.understood.startswith("Entendi: K ∈ ")


def test_mistake_note_is_normalized_and_feedback_defaults():
    spec = {"type": "number", "expected": "1",
            "mistakes": [{"expected": "2", "note": "doubled"}, {"expected": "3", "id": "tripled"}]}
    assert evaluate(spec, "2").note == "mistake:doubled"
    v = evaluate(spec, "3")
    assert v.note == "mistake:tripled" and v.feedback


def test_mistake_feedback_falls_back_to_the_other_language():
    spec = {"type": "number", "expected": "1",
            "mistakes": [{"expected": "2", "id": "x", "feedback": {"en": "Only English."}}]}
    assert evaluate(spec, "2", lang="pt").feedback == "Only English."


# --- determinism --------------------------------------------------------------------------


ANSWERS = [
    ({"type": "expression", "expected": "exp(-zeta*pi/sqrt(1 - zeta^2))", "names": ["zeta"]},
     "exp(-zeta*pi/sqrt(1-zeta))"),
    ({"type": "tf", "expected": "1/(s^2 + 3*s + 2)"}, "1/(s^2+3s+2.001)"),
    (SET_SPEC, "K >= 7.5"),
    ({"type": "table", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]]},
     "1, -3; ε, 2; -3ε - 2; 2"),
]


def test_same_inputs_same_verdicts_across_processes():
    code = ("import json, sys, grader\n"
            "cases = json.loads(sys.stdin.read())\n"
            "print(json.dumps([grader.evaluate(s, a).to_json() for s, a in cases]))\n")
    outputs = set()
    for seed in ("0", "1", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        out = subprocess.run([sys.executable, "-c", code], input=json.dumps(ANSWERS),
                             capture_output=True, text=True, env=env, check=True).stdout
        outputs.add(out)
    assert len(outputs) == 1
    assert json.loads(outputs.pop()) == [evaluate(s, a).to_json() for s, a in ANSWERS]


# --- check: the bounded path --------------------------------------------------------------


def test_check_gives_the_same_verdict_as_evaluate():
    for spec, answer in ANSWERS:
        assert check(spec, answer) == evaluate(spec, answer)


def test_check_raises_spec_error_for_a_bad_spec():
    with pytest.raises(SpecError):
        check({"type": "nope", "expected": "1"}, "1")
    with pytest.raises(SpecError):  # read in the worker, re-raised here
        check({"type": "set", "expected": "(1, ", "variable": "K"}, "K > 1")


def test_check_timeout_is_its_own_verdict(monkeypatch):
    from grader import sandbox

    def overrun(*args, **kwargs):
        raise sandbox.Timeout("deadline")

    monkeypatch.setattr(sandbox, "run_bounded", overrun)
    v = check(SET_SPEC, "K > 7.5", timeout=0.5)
    assert v.to_json() == {"correct": False, "score": 0.0,
                           "feedback": "Could not grade — try a simpler form.",
                           "note": "timeout", "understood": ""}
    v = check(SET_SPEC, "K > 7.5", lang="pt")
    assert v.feedback == "Não foi possível corrigir — tente uma forma mais simples."


def test_check_worker_death_is_not_a_wrong_answer(monkeypatch):
    from grader import sandbox

    def died(*args, **kwargs):
        raise sandbox.WorkerError("worker ran out of memory")

    monkeypatch.setattr(sandbox, "run_bounded", died)
    v = check(SET_SPEC, "K > 7.5")
    assert (v.correct, v.score, v.note) == (False, 0.0, "worker-error")


def test_check_really_bounds_time(monkeypatch):
    """An evaluation that overruns is cut at the deadline and reported as a timeout."""
    import time

    from grader import compare

    def slow(spec, answer, lang):
        time.sleep(5)

    monkeypatch.setattr(compare, "_evaluate_in_worker", slow)
    start = time.monotonic()
    v = check(SET_SPEC, "K > 7.5", timeout=0.3)
    assert v.note == "timeout" and time.monotonic() - start < 3


def test_check_in_a_pool():
    from grader.sandbox import Pool

    with Pool(workers=1, timeout=2.0) as pool:
        assert check(SET_SPEC, "K > 7.5", pool=pool).correct
        assert check(SET_SPEC, "K > 0", pool=pool).note == "mistake:positive-coefficients"


# --- import cost --------------------------------------------------------------------------


def test_grader_never_imports_control_or_exgen():
    code = ("import sys, grader\n"
            "assert 'sympy' not in sys.modules, 'import grader loads sympy'\n"
            "spec = {'type': 'tf', 'expected': '1/(s+1)'}\n"
            "assert grader.evaluate(spec, '1/(1+s)').correct\n"
            "assert grader.check(spec, '1/(s+1)').correct\n"
            "assert grader.evaluate({'type': 'set', 'expected': '(0, oo)'}, 'K > 0').correct\n"
            "bad = [m for m in sys.modules if m == 'control' or m.startswith('control.')"
            " or m == 'exgen' or m.startswith('exgen.')]\n"
            "assert not bad, bad\n")
    subprocess.run([sys.executable, "-c", code], check=True)


# --- anything a student types gives a verdict, never an exception -------------------------

FUZZ_SPECS = [
    {"type": "number", "expected": "15/2"},
    {"type": "integer", "expected": "2"},
    {"type": "complex", "expected": "-2 + 3*I"},
    {"type": "list", "expected": "-1, -2 + 3*I, -2 - 3*I"},
    {"type": "expression", "expected": "K/(1 + K)", "names": ["K"]},
    {"type": "tf", "expected": "K/(s*(s + 2) + K)", "names": ["K", "s"]},
    {"type": "polynomial", "expected": "s^3 + 2*s^2 + s + 2"},
    {"type": "set", "expected": "(0, 1) U (1, oo)", "variable": "K"},
    {"type": "assignments", "expected": {"K_P": "9", "K_D": "2"}},
    {"type": "choice", "expected": "b", "options": {"a": "stable", "b": "unstable"}},
    {"type": "yesno", "expected": "no"},
    {"type": "table", "expected": [["1", "-3"], ["epsilon", "2"], ["-3 - 2/epsilon"], ["2"]]},
]
ALPHABET = "0123456789+-*/^()[]{},.;:<>=!|% \nKsεejiUR∞√²_PDabn∪≤≥"


@settings(max_examples=400, deadline=2000, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(FUZZ_SPECS), st.text(ALPHABET, max_size=40), st.sampled_from(["en", "pt"]))
def test_any_text_gives_a_verdict(spec, text, lang):
    v = evaluate(spec, text, lang=lang)
    assert isinstance(v, Verdict)
    assert 0.0 <= v.score <= 1.0 and isinstance(v.correct, bool)
    assert v.feedback and isinstance(v.note, str) and v.note
    assert (v.note in ("unparsable", "ambiguous")) == (v.understood == "")


# --- student text never raises (issue 11) ---------------------------------------------------

RAISED_BEFORE = [
    ({"type": "tf", "expected": "1/(s + 1)"}, "CRootOf(s^2+s+1, 0)"),
    ({"type": "polynomial", "expected": "s + 1"}, "j - oo"),
    ({"type": "set", "expected": "(15/2, oo)"}, "K < sin(oo)"),
    ({"type": "set", "expected": "(15/2, oo)"}, "K < sin(oo) U (0, 1)"),
    ({"type": "tf", "expected": "1/(s + 1)"}, "log(2j)^(-oo)"),
]


@pytest.mark.parametrize("spec,answer", RAISED_BEFORE)
@pytest.mark.parametrize("lang", ["en", "pt"])
def test_hostile_answers_get_a_verdict(spec, answer, lang):
    v = evaluate(spec, answer, lang=lang)
    assert not v.correct and v.score == 0
    assert v.feedback.strip() and "\n" not in v.feedback


def test_an_exception_while_grading_is_an_internal_error_verdict(monkeypatch):
    from grader.answers.registry import TYPES

    def boom(*args, **kwargs):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(TYPES["number"], "judge", boom)
    for lang, word in (("en", "internal error"), ("pt", "erro interno")):
        v = evaluate({"type": "number", "expected": "3"}, "3", lang=lang)
        assert (v.correct, v.score, v.note) == (False, 0.0, "internal-error")
        assert word in v.feedback and "\n" not in v.feedback and "a bug" not in v.feedback
    with pytest.raises(SpecError):  # a bad spec is still the instructor's error
        evaluate({"type": "number"}, "3")


def test_polar_form_is_not_a_huge_power():
    """exp(j*2.0344): the size of a complex argument, not its digits (grader/parse/bounds)."""
    for text in ("sqrt(5)*exp(j*2.0344)", "sqrt(5)*exp(2.0344j)"):
        v = evaluate({"type": "complex", "expected": "-1 + 2*I"}, text)
        assert v.correct, v
