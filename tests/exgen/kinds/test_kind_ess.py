"""Kind `ess` and banks/ess.yaml: every exercise over many seeds, graded by the grader; the notes'
sensor example as a fixed case; the oracle is never silent."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy

from shipped import KEPT
from kindcheck import (answer, check_rich_texts, distinct, drawn_twice, exercise_ids, exercise_yaml, grade,
                       graded_mistakes, one_exercise, one_variant)
from exgen import bank
from exgen.model.errors import UserError
from exgen.kinds import BuildContext, OracleDisagreement, Reject
from exgen.kinds.base import BUILDS
from exgen.kinds.ess import KIND as kind
from exgen.render import latex as latex_render
from exgen.render import markdown
from exgen.sampling import ContextHelpers, GenerationError, draw_variant
from exgen.model.variant import ProblemSet, Student, StudentSheet
from repo_paths import ROOT

BANK = ROOT / "banks" / "ess.yaml"
SEEDS = KEPT
LANGS = ("pt", "en")


@pytest.fixture(scope="module")
def ess_bank():
    return bank.load_bank(BANK)


drawn = distinct("ess")


def ctx_for(ess_bank, exercise_id, spec_changes=None, **params):
    ex = ess_bank.exercise(exercise_id)
    spec = replace(ex.spec, **spec_changes) if spec_changes else ex.spec
    return BuildContext(exercise=spec, params={k: sympy.sympify(v) for k, v in params.items()},
                        languages=spec.languages, helpers=ContextHelpers(ex))


def build_with(ess_bank, exercise_id, spec_changes=None, **params):
    return kind.compose(ctx_for(ess_bank, exercise_id, spec_changes, **params))


# ------------------------------------------------------------------------------ the bank


def test_bank_covers_what_the_issue_asks(ess_bank):
    assert len(ess_bank.exercises) >= 5
    asked = set().union(*(ex.spec.questions for ex in ess_bank.exercises))
    assert asked >= {"type", "Kp", "Kv", "Ka", "e_ss", "e_ss_step", "e_ss_ramp", "e_ss_parabola", "y_ss",
                     "e_y_ss", "e_y_ss_H", "y_ss_H", "prefilter", "stable", "steady_state", "E_R", "Y_R"}
    notes = ess_bank.exercise("ess_sensor_ramp").spec.setup
    assert notes["input"] == {"by": "i", "cases": ["step", "ramp", "parabola"]}  # the input is drawn


@pytest.mark.parametrize("exercise_id", exercise_ids("ess"))
def test_every_answer_is_graded_right_and_every_mistake_as_itself(drawn, exercise_id):
    ex, variants = drawn[exercise_id]
    assert len(variants) >= 10, "too few distinct variants"
    notes_seen = {m["note"] for m, _verdict in graded_mistakes(ex, variants, str, LANGS)}
    expected_notes = {
        "ess_unity": {"mistake:1/Kp", "mistake:1/Kv-for-step", "mistake:1/(1+Kp)-for-ramp", "mistake:1/Kv-for-parabola"},
        "ess_sensor_ramp": {"mistake:type-of-G", "mistake:z-for-y", "mistake:z-error-for-y", "mistake:no-prefilter",
                            "mistake:forgot-prefilter", "mistake:ignoring-sensor"},
        "ess_sensor_step": {"mistake:z-for-y", "mistake:z-error-for-y"},
        "ess_sensor_type": {"mistake:type-of-G", "mistake:constant-of-G", "mistake:z-for-y"},
        "ess_stability_first": {"mistake:unstable-no-steady-state", "mistake:positive-coefficients"},
    }[exercise_id]
    assert expected_notes <= notes_seen


@pytest.mark.parametrize("exercise_id", exercise_ids("ess"))
def test_oracle_ran_and_texts_exist_in_both_languages(drawn, exercise_id):
    ex, variants = drawn[exercise_id]
    for v in variants:
        assert any(c.name == "dcgain" for c in v.checks)
        check_rich_texts(v, LANGS)
        assert {s.figure for s in v.steps if s.figure} == {f.name for f in v.figures}
        for f in v.figures:
            assert f.kind == "response"
            n = len(f.data["t"])
            assert all(len(s["y"]) == n and all(isinstance(x, float) for x in s["y"]) for s in f.data["series"])


def test_stable_nominal_by_default(drawn):
    for _exercise_id, (ex, variants) in drawn.items():
        if ex.spec.filters.get("stable_nominal", True):
            for v in variants:
                step = next(s for s in v.steps if s.title["en"] == "Closed-loop stability")
                assert "the closed loop is stable" in step.body["en"]
                assert step.table is not None  # the Routh table of the characteristic polynomial
    # the exercise that allows unstable loops does produce some
    stable = [answer(v, "stable")["expected"] for v in drawn["ess_stability_first"][1]]
    assert "yes" in stable and "no" in stable


def test_the_whole_bank_renders_in_both_languages(drawn, tmp_path):
    from exgen.render import plots

    variants = tuple(vs[0] for _ex, vs in drawn.values())
    pset = ProblemSet(id="t", title={"pt": "Lista", "en": "Set"}, languages=LANGS,
                      sheets=(StudentSheet(Student("s1", "Ana"), variants),))
    for lang in LANGS:
        sheet = pset.sheets[0]
        assert "G(s)" in markdown.render_problems(pset, sheet, lang)
        markdown.render_solutions(pset, sheet, lang)
        latex_render.render(pset, sheet, lang, "problems")
        latex_render.render(pset, sheet, lang, "solutions")
    assert len(plots.write(pset, tmp_path)) == sum(len(v.figures) for v in variants)


def test_same_draw_same_variant(ess_bank):
    a, b = drawn_twice(ess_bank.exercise("ess_sensor_step"))
    assert a == b


# ------------------------------------------------------------------------------ the notes' sensor example

# G = 5/(s+1), H = (s+1)/(s(s+50)), unit ramp: type n = 1 from the sensor (q = 1, m = 0), input 1
NOTES = {"n": 1, "q": 1, "m": 0, "i": 1, "k": 5, "a": 1, "z": 2, "b": 50, "c": 1}


def test_notes_sensor_example(ess_bank):
    # G = 5/(s+1), H = (s+1)/(s(s+50)), unit ramp
    v = build_with(ess_bank, "ess_sensor_ramp", **NOTES)
    assert answer(v, "type")["expected"] == "1"
    assert grade(v, "type", "0").note == "mistake:type-of-G"
    assert answer(v, "Kv")["expected"] == "1/10"
    assert grade(v, "Kv", "0,1", "pt").correct
    assert grade(v, "Kv", "0").note == "mistake:constant-of-G"
    assert answer(v, "e_ss")["expected"] == "10"
    assert grade(v, "e_ss", "0").note == "mistake:1/(1+Kp)-for-ramp"
    assert grade(v, "e_ss", "oo").note == "mistake:ignoring-sensor"
    assert answer(v, "y_ss")["expected"] == "50"
    assert grade(v, "y_ss", "infinito", "pt").note == "mistake:z-for-y"
    assert answer(v, "e_y_ss")["expected"] == "oo"  # F = 1: y does not follow the ramp
    assert grade(v, "e_y_ss", "10").note == "mistake:z-error-for-y"
    assert answer(v, "e_y_ss_H")["expected"] == "10"
    assert grade(v, "e_y_ss_H", "oo").note == "mistake:forgot-prefilter"
    assert grade(v, "prefilter", "(s+1)/(s(s+50))").correct
    assert grade(v, "prefilter", "(s+1)/(s^2+50s)").correct
    assert grade(v, "prefilter", "1").note == "mistake:no-prefilter"
    assert grade(v, "prefilter", "s(s+50)/(s+1)").note == "mistake:inverse-sensor"
    # the exact closed loop (the notes approximate s^2 + 50s + 5 by (s + 50)(s + 1/10))
    first = v.steps[0].body["en"]
    assert "s^{2} + 50 s + 5" in first
    # the response with F = H: the error marked is e^_ss = 10 at the end of the window
    fig = next(f for f in v.figures if f.name == "response_prefilter")
    mark = fig.data["mark"]
    assert abs((mark["y1"] - mark["y0"]) - 10) < 1e-6
    y = fig.data["series"][1]["y"]
    r = fig.data["series"][0]["y"]
    assert abs((r[-1] - y[-1]) - 10) < 0.5  # the simulation has converged near the exact value


def _limit(coefficient, exponent):
    """lim c s^k as s -> 0 (c > 0): c for k = 0, 0 for k > 0, oo for k < 0."""
    return coefficient if exponent == 0 else 0 if exponent > 0 else sympy.oo


def _hand_ess(n, q, m, i, k, a, z, b, c):
    """e_ss and y_ss (F = 1) of ess_sensor_ramp derived by hand. After the sensor's zero cancels
    the plant's pole, HG = c k (s + z)^m/(s^n (s + b)) ~ L0/s^n and G ~ G0/s^m near s = 0, so for
    R = 1/s^p (p = i + 1): s E = s^(1-p)/(1 + HG) ~ s^(n+1-p)/L0 (n >= 1; 1/(1 + L0) s^(1-p) for
    n = 0) and s Y = s^(1-p) G/(1 + HG) ~ (G0/L0) s^(q+1-p) (n >= 1; G0/(1 + L0) s^(1-p) for n = 0)."""
    L0 = sympy.Rational(c * k * z**m, b)
    G0 = sympy.Rational(k * z**m, a)
    p = i + 1
    if n == 0:
        return _limit(1 / (1 + L0), 1 - p), _limit(G0 / (1 + L0), 1 - p)
    return _limit(1 / L0, n + 1 - p), _limit(G0 / L0, q + 1 - p)


@pytest.mark.parametrize("n, q, i", [(0, 0, 0), (1, 1, 0), (1, 0, 1), (2, 1, 1), (2, 1, 2), (1, 1, 1), (2, 0, 0)])
def test_the_drawn_structure_against_hand_derived_limits(ess_bank, n, q, i):
    params = {"n": n, "q": q, "m": n - q, "i": i, "k": 3, "a": 2, "z": 4, "b": 20, "c": 1}
    v = build_with(ess_bank, "ess_sensor_ramp", **params)
    e, y = _hand_ess(**params)
    assert answer(v, "type")["expected"] == str(n)
    assert answer(v, "e_ss")["expected"] == str(e)
    assert answer(v, "y_ss")["expected"] == str(y)
    assert answer(v, "e_y_ss_H")["expected"] == str(e)  # F = H: the error of y is that of z
    word = ["a unit step", "a unit ramp", "a unit parabola"][i]
    assert v.statement["en"].rstrip().endswith(f"({word}).")


def test_a_drawn_option_names_a_parameter_in_range(tmp_path):
    text = exercise_yaml("ess", '{G: "1/(s + 1)", input: {by: j, cases: [step, ramp]}}', "{e_ss: 1}",
                         params="{j: {int: [0, 2]}}")
    ex = one_exercise(tmp_path, text)
    ctx = BuildContext(exercise=ex.spec, params={"j": sympy.Integer(2)}, languages=LANGS, helpers=ContextHelpers(ex))
    with pytest.raises(UserError, match="picks no case"):
        kind.compose(ctx)
    with pytest.raises(UserError, match="not a parameter"):
        one_variant(tmp_path, text.replace("by: j", "by: x"))
    ctx = BuildContext(exercise=ex.spec, params={"j": sympy.Integer(0)}, languages=LANGS, helpers=ContextHelpers(ex))
    assert answer(kind.compose(ctx), "e_ss")["expected"] == "1/2"  # step: 1/(1 + 1)


def test_error_formulas_and_their_confusions(ess_bank):
    # type 1: Kv = k a/(b c) = 1
    v = build_with(ess_bank, "ess_unity", n=1, k=6, a=1, b=2, c=3)
    assert [answer(v, q)["expected"] for q in ("type", "Kp", "Kv", "Ka")] == ["1", "oo", "1", "0"]
    assert [answer(v, f"e_ss_{k}")["expected"] for k in ("step", "ramp", "parabola")] == ["0", "1", "oo"]
    assert grade(v, "e_ss_step", "1").note == "mistake:1/Kv-for-step"
    assert grade(v, "e_ss_ramp", "0").note == "mistake:1/(1+Kp)-for-ramp"
    assert grade(v, "e_ss_ramp", "1/2").note == "mistake:1/(1+Kv)"
    assert grade(v, "e_ss_parabola", "1").note == "mistake:1/Kv-for-parabola"
    # type 0: Kp = 1, e_ss = 1/2 to a step
    v = build_with(ess_bank, "ess_unity", n=0, k=6, a=1, b=2, c=3)
    assert answer(v, "e_ss_step")["expected"] == "1/2"
    assert grade(v, "e_ss_step", "1").note == "mistake:1/Kp"
    assert grade(v, "e_ss_step", "oo").note == "mistake:1/Kv-for-step"
    assert grade(v, "e_ss_ramp", "oo").correct
    assert grade(v, "e_ss_ramp", "1/2").note == "mistake:1/(1+Kp)-for-ramp"
    fig = v.figures[0]
    assert "mark" in fig.data and abs(fig.data["mark"]["y1"] - fig.data["mark"]["y0"] - 0.5) < 1e-9


def test_a_sensor_gain_moves_y(ess_bank):
    # G = 2/(s(s+3)), H = 5*10/(s+10): z follows a step, y -> 1/5
    v = build_with(ess_bank, "ess_sensor_step", k=2, a=3, c=10, h=5)
    assert answer(v, "e_ss")["expected"] == "0"
    assert answer(v, "y_ss")["expected"] == "1/5"
    assert grade(v, "y_ss", "1").note == "mistake:z-for-y"
    assert answer(v, "e_y_ss")["expected"] == "4/5"
    assert grade(v, "e_y_ss", "0").note == "mistake:z-error-for-y"
    assert answer(v, "y_ss_H")["expected"] == "1"


def test_unstable_loops_have_no_steady_state(ess_bank):
    # K/(s(s+1)(s+2)) is stable only for K < 6
    v = build_with(ess_bank, "ess_stability_first", a=1, b=2, k=90)
    assert answer(v, "stable")["expected"] == "no"
    assert grade(v, "stable", "sim", "pt").note == "mistake:positive-coefficients"
    assert answer(v, "steady_state")["expected"] == "no"
    verdict = grade(v, "steady_state", "yes")
    assert verdict.note == "mistake:unstable-no-steady-state" and "final value theorem" in verdict.feedback
    assert not v.figures
    v = build_with(ess_bank, "ess_stability_first", a=1, b=2, k=3)
    assert answer(v, "stable")["expected"] == "yes" and answer(v, "steady_state")["expected"] == "yes"
    # with the default filter the unstable draw is rejected
    with pytest.raises(Reject) as info:
        build_with(ess_bank, "ess_stability_first", {"filters": {}}, a=1, b=2, k=90)
    assert info.value.filter_name == "stable_nominal"
    # an e_ss question needs a steady state even when unstable loops are allowed
    with pytest.raises(Reject):
        build_with(ess_bank, "ess_stability_first",
                   {"questions": {"e_ss": {"points": 1.0}}}, a=1, b=2, k=90)


# ------------------------------------------------------------------------------ never silent


def test_an_oracle_disagreement_raises_and_stops_generation(ess_bank, monkeypatch):
    from exgen import oracle

    real = oracle.oracle_ess

    def off(*a, **k):
        out = dict(real(*a, **k))
        out["Kv"] = out["Kv"] * 1.01 if out["Kv"] not in (0.0, float("inf")) else 3.0
        return out

    monkeypatch.setattr(oracle, "oracle_ess", off)
    with pytest.raises(OracleDisagreement, match="Kv"):
        build_with(ess_bank, "ess_sensor_ramp", **NOTES)
    BUILDS.clear()
    with pytest.raises(GenerationError, match="oracle disagrees"):
        draw_variant(ess_bank.exercise("ess_sensor_ramp"), course_seed="o", set_id="s", student_id="x")
    BUILDS.clear()


def test_sensor_questions_need_a_sensor(tmp_path):
    text = exercise_yaml("ess", '{G: "1/(s (s + 1))", input: ramp}', "{prefilter: 1}",
                         statement='{pt: "$G = {{ G }}$", en: "$G = {{ G }}$"}')
    with pytest.raises(UserError, match="needs a sensor"):
        one_variant(tmp_path, text)
    with pytest.raises(UserError, match="step, ramp or parabola"):
        one_exercise(tmp_path, text.replace("input: ramp", "input: rampa"))


def test_a_prefilter_given_in_the_setup(tmp_path):
    text = exercise_yaml("ess", '{G: "k/(s + 1)", H: "(s + 1)/(s (s + 50))", F: "(s + 1)/(s (s + 50))", input: [ramp, step]}',
                         "{y_ss: 1, e_y_ss: 1, e_ss: 1, e_ss_step: 1}", params="{k: {int: [2, 9]}}",
                         statement='{pt: "$F = {{ F }}$, {{ inputs }}", en: "$F = {{ F }}$, {{ inputs }}"}')
    ex = one_exercise(tmp_path, text)
    ctx = BuildContext(exercise=ex.spec, params={"k": sympy.Integer(4)}, languages=LANGS, helpers=ContextHelpers(ex))
    v = kind.compose(ctx)
    assert v.statement["pt"].endswith("rampa unitária e degrau unitário")
    # F = H: e^ = e, so e^_ss = 1/Kv = 50/4 for the ramp, and y grows with it
    assert [answer(v, q)["expected"] for q in ("y_ss", "e_y_ss", "e_ss", "e_ss_step")] == ["oo", "25/2", "25/2", "0"]
    # an unstable prefilter leaves y without a limit: the draw is rejected
    ex = one_exercise(tmp_path, text.replace('F: "(s + 1)/(s (s + 50))"', 'F: "1/(s - 1)"'))
    ctx = BuildContext(exercise=ex.spec, params={"k": sympy.Integer(4)}, languages=LANGS, helpers=ContextHelpers(ex))
    with pytest.raises(Reject) as info:
        kind.compose(ctx)
    assert info.value.filter_name == "prefilter"
