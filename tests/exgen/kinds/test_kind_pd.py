"""Kind `pd`: PD design on b/(s^2 + a1 s + a0) — the shipped bank over many seeds, and the
course notes' results as fixed cases (K_P = wn^2, K_D = 2 zeta wn - 1, zero -K_P/K_D)."""

from __future__ import annotations

import pytest

import grader
from shipped import KEPT as SEEDS
from kindcheck import by_id, check_drawn, exercise_yaml, kept, one_variant
from exgen import bank
from exgen.model.errors import UserError
from exgen.sampling import draw_variant
from repo_paths import BANKS

BANK = BANKS / "pd.yaml"


# ---------------------------------------------------------------------------- the shipped bank


drawn = kept("pd")


def test_bank_has_every_design_family(drawn):
    b = bank.load_bank(BANK)
    given = {ex.spec.setup["given"] for ex in b.exercises}
    assert {"zeta_wn", "gains", "overshoot_peak_time", "overshoot_settling_time", "symbolic"} <= given
    assert len(drawn) == len(b.exercises) >= 6


@pytest.mark.parametrize("exercise", ["notes-plant", "general-plant", "from-gains", "specs-peak-time",
                                      "specs-settling-time", "symbolic-gains"])
def test_exercise_over_many_seeds(drawn, exercise):
    variants = drawn[exercise]
    assert len(variants) == SEEDS
    check_drawn(variants, lambda c: c.name == "closed-loop-poles")


def test_specs_variants_run_the_simulation_oracle(drawn):
    for exercise in ("specs-peak-time", "specs-settling-time"):
        assert all(any(c.name == "step-specs" for c in v.checks) for v in drawn[exercise])


def test_figures_are_floats_and_keys_are_exact(drawn):
    v = drawn["notes-plant"][0]
    step = next(f for f in v.figures if f.name == "step")
    assert all(isinstance(x, float) for x in step.data["t"])
    assert len(step.data["series"]) == 2
    pz = next(f for f in v.figures if f.kind == "pole-zero")
    assert len(pz.data["poles"]) == 2 and len(pz.data["zeros"]) == 1
    for q in v.questions:
        assert "." not in str(q.answer["expected"]) or q.answer["type"] == "assignments"


def test_same_seed_same_variant():
    b = bank.load_bank(BANK)
    ex = b.exercise("specs-peak-time")
    one = draw_variant(ex, course_seed="x", set_id="y", student_id="z").variant
    two = draw_variant(ex, course_seed="x", set_id="y", student_id="z").variant
    assert one == two


def test_filters_hold_on_every_draw(drawn):
    import sympy

    from grader import parse

    for exercise in ("notes-plant", "general-plant", "specs-peak-time", "specs-settling-time"):
        for v in drawn[exercise]:
            gains = next(q for q in v.questions if q.id == "gains").answer["expected"]
            for value in gains.values():
                assert parse.parse_expr(value).is_positive
    for v in drawn["from-gains"]:
        zeta = parse.parse_expr(next(q for q in v.questions if q.id == "zeta").answer["expected"])
        assert sympy.Rational(1, 5) <= zeta <= sympy.Rational(19, 20)


# ---------------------------------------------------------------------------- the notes, as fixed cases


NOTES_SYMBOLIC = """
- id: notes
  kind: pd
  title: {pt: Notas, en: Notes}
  setup:
    plant: "1/(s^2 + s)"
    given: symbolic
  questions: {gains: 2, zero: 1, alpha: 1, closed_loop: 1, characteristic: 1}
  statement: {pt: "$P = {{ plant }}$", en: "$P = {{ plant }}$"}
"""


def test_notes_gain_formulas(tmp_path):
    v = one_variant(tmp_path, NOTES_SYMBOLIC)
    a = by_id(v)
    assert grader.evaluate(a["gains"], "K_P = omega_n^2, K_D = 2 zeta omega_n - 1").correct
    assert grader.evaluate(a["gains"], "Kp = ωn², Kd = 2ζωn - 1").correct  # aliases and Unicode
    assert grader.evaluate(a["zero"], "-omega_n^2/(2 zeta omega_n - 1)").correct
    assert grader.evaluate(a["alpha"], "(2 zeta omega_n - 1)/omega_n^2").correct
    assert grader.evaluate(a["closed_loop"],
                           "(omega_n^2 + (2 zeta omega_n - 1) s)/(s^2 + 2 zeta omega_n s + omega_n^2)").correct
    # the notes' wrong turns
    v1 = grader.evaluate(a["gains"], "K_P = omega_n^2, K_D = 2 zeta omega_n")
    assert v1.note == "mistake:kd-without-a1" and v1.score == 0.5
    assert grader.evaluate(a["gains"], "K_P = omega_n, K_D = 2 zeta omega_n - 1").note == "mistake:kp-not-squared"
    assert grader.evaluate(a["zero"], "-(2 zeta omega_n - 1)/omega_n^2").note == "mistake:zero-inverted"
    # one of two right: partial credit
    half = grader.evaluate(a["gains"], "K_P = omega_n^2, K_D = 7")
    assert not half.correct and half.score == 0.5


def test_notes_numeric_design(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: zeta_wn, zeta: "1/2", wn: 4}',
                                            "{gains: 2, zero: 1, alpha: 1, poles: 1, settling_time: 1}"))
    a = by_id(v)
    assert a["gains"]["expected"] == {"K_P": "16", "K_D": "3"}
    assert grader.evaluate(a["gains"], "K_D = 3; K_P = 16", lang="pt").correct
    assert a["zero"]["expected"] == "-16/3"
    assert a["alpha"]["expected"] == "3/16"  # (2 zeta wn - 1)/wn^2
    assert grader.evaluate(a["poles"], "-2 + 2*sqrt(3) j, -2 - 2 sqrt(3) j").correct
    assert grader.evaluate(a["settling_time"], "2").correct
    assert grader.evaluate(a["settling_time"], "1").note == "mistake:ts-4-over-wn"


def test_a_spec_that_needs_a_negative_gain_gets_it_with_a_warning(tmp_path):
    import numpy as np

    from exgen.sampling import Unsatisfiable

    # 1/(s^2 + 5 s) for zeta = 1/2, wn = 2: K_P = wn^2 = 4, K_D = 2 zeta wn - 5 = -3 (by hand); the
    # closed loop s^2 + (5 + K_D) s + K_P = s^2 + 2 s + 4 has the poles asked (numpy)
    poles = np.roots([1, 5 - 3, 4])
    assert np.allclose(sorted(poles.imag), [-np.sqrt(3), np.sqrt(3)]) and np.allclose(poles.real, -1)
    text = exercise_yaml("pd", '{plant: "1/(s^2 + 5 s)", given: zeta_wn, zeta: "1/2", wn: 2}', "{gains: 2, poles: 1}",
                         filters="{positive_gains: false}")
    v = one_variant(tmp_path, text)
    a = by_id(v)
    assert a["gains"]["expected"] == {"K_P": "4", "K_D": "-3"}
    assert grader.evaluate(a["poles"], "-1 + sqrt(3) j, -1 - sqrt(3) j").correct
    step = next(s for s in v.steps if s.title["en"] == "A negative gain")
    assert "K_D = -3 < 0" in step.body["en"] and "K_D = -3 < 0" in step.body["pt"]
    # a design with positive gains has no such step; the default filter rejects negative ones
    v = one_variant(tmp_path, text.replace("5 s", "s"))
    assert not any(s.title["en"] == "A negative gain" for s in v.steps)
    with pytest.raises(Unsatisfiable, match="positive_gains"):
        one_variant(tmp_path, text.replace("{positive_gains: false}", "{positive_gains: true}"))


def test_gains_given_on_the_notes_plant(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: gains, KP: 9, KD: 2}',
                                            "{zeta: 1, wn: 1, zero: 1}"))
    a = by_id(v)
    assert a["wn"]["expected"] == "3"           # sqrt(K_P)
    assert a["zeta"]["expected"] == "1/2"       # (1 + K_D)/(2 sqrt(K_P))
    assert grader.evaluate(a["zeta"], "0,5", lang="pt").correct
    assert grader.evaluate(a["wn"], "9").note == "mistake:wn-not-sqrt"
    assert grader.evaluate(a["zero"], "-4.5").correct


def test_specs_are_exact_with_log_pi_sqrt(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: overshoot_peak_time, overshoot: 10, peak_time: 1}',
                                            "{zeta: 1, wn: 1, gains: 2}"))
    a = by_id(v)
    assert "log" in a["zeta"]["expected"] and "pi" in a["zeta"]["expected"]
    assert a["zeta"]["rtol"] == 1e-2
    assert grader.evaluate(a["zeta"], "0.591").correct          # a calculator's value
    assert grader.evaluate(a["wn"], "3.88").correct             # sqrt(pi^2 + ln^2 0.1)/1 = 3.8816
    assert grader.evaluate(a["wn"], "3.1416").note == "mistake:wn-is-wd"
    kp = 3.8816 ** 2
    kd = 2 * 0.59116 * 3.8816 - 1
    assert grader.evaluate(a["gains"], f"K_P = {kp:.3f}, K_D = {kd:.3f}").correct


def test_settling_time_spec_and_its_mistake(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: overshoot_settling_time, overshoot: 20, settling_time: 2}',
                                            "{wn: 1}"))
    a = by_id(v)
    assert grader.evaluate(a["wn"], "2").note == "mistake:ts-4-over-wn"  # 4/ts
    import math

    L = math.log(0.2)
    zeta = -L / math.sqrt(math.pi ** 2 + L ** 2)
    assert grader.evaluate(a["wn"], f"{4 / (zeta * 2):.4f}").correct


def test_question_not_available_in_a_mode_is_a_bank_error(tmp_path):
    with pytest.raises(UserError, match="cannot be asked"):
        one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: zeta_wn, zeta: "1/2", wn: 4}',
                                            "{zeta: 1}"))


def test_missing_setup_key_for_the_mode_is_reported_at_load(tmp_path):
    with pytest.raises(UserError, match="missing required key 'wn'"):
        one_variant(tmp_path, exercise_yaml("pd", '{plant: "1/(s^2 + s)", given: zeta_wn, zeta: "1/2"}', "{gains: 1}"))
