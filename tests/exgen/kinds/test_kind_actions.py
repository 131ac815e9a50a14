"""Kind `actions`: the effect of P/PI/PD/PID on a second-order plant — the shipped bank over many
seeds, and the course notes' results as fixed cases (PI and PID on 1/(s^2 + 2 zeta wn s + wn^2):
type and order up, e_ss = wn^2/K_I; PD on 1/(s^2 + s): type and order unchanged, e_ss = 1/K_P)."""

from __future__ import annotations

import pytest

import grader
from shipped import KEPT as SEEDS
from kindcheck import by_id, check_drawn, exercise_yaml, kept, one_variant
from exgen import bank
from exgen.model.errors import UserError
from repo_paths import BANKS

BANK = BANKS / "actions.yaml"


# ---------------------------------------------------------------------------- the shipped bank


drawn = kept("actions")


def test_bank_covers_every_controller(drawn):
    b = bank.load_bank(BANK)
    written = {ex.spec.setup["controller"] for ex in b.exercises if isinstance(ex.spec.setup["controller"], str)}
    assert written == {"P", "PI", "PD", "PID"}
    drawn_option = b.exercise("pi-numeric").spec.setup["controller"]  # the set's exercise draws it
    assert drawn_option == {"by": "c", "cases": ["P", "PD", "PI", "PID"]}
    symbolic = [ex.id for ex in b.exercises if "KP" not in ex.spec.setup]
    assert symbolic, "a symbolic variant (as in the notes)"
    assert set(drawn) == {ex.id for ex in b.exercises}


@pytest.mark.parametrize("exercise", ["pi-numeric", "pid-numeric", "pd-numeric", "p-numeric", "pi-symbolic",
                                      "pid-symbolic", "pd-symbolic"])
def test_exercise_over_many_seeds(drawn, exercise):
    variants = drawn[exercise]
    assert len(variants) == SEEDS
    check_drawn(variants, lambda c: c.name == "closed-loop" and "python-control" in c.detail)


def test_numeric_variants_have_ramp_and_pole_zero_figures(drawn):
    for exercise in ("pi-numeric", "pid-numeric", "pd-numeric"):
        for v in drawn[exercise][:20]:
            kinds = {f.name: f for f in v.figures}
            assert "pz" in kinds and "ramp" in kinds
            ramp = kinds["ramp"]
            e = by_id(v)["ess_ramp"]["expected"]
            if e in ("0", "oo"):  # type 2 follows the ramp, type 0 falls behind without bound
                assert "mark" not in ramp.data
            else:
                assert ramp.data["mark"]["y1"] > ramp.data["mark"]["y0"]  # y lags the ramp by e_ss > 0
            assert all(isinstance(x, float) for x in ramp.data["series"][0]["y"])


def test_numeric_loops_are_stable_and_types_are_right(drawn):
    want_type = {"pid-numeric": 1, "pd-numeric": 1, "pi-symbolic": 1, "pid-symbolic": 1, "pd-symbolic": 1}
    want_order = {"pid-numeric": 3, "pd-numeric": 2, "p-numeric": 2, "pi-symbolic": 3,
                  "pid-symbolic": 3, "pd-symbolic": 2}
    for exercise, variants in drawn.items():
        for v in variants:
            a = by_id(v)
            if exercise == "pi-numeric":
                # the structure drawn: the plant's pole at 0 (u = 0) and the controller's integrator (i)
                i, u = int(v.params["i"]), int(v.params["u"])
                want_type[exercise], want_order[exercise] = 1 - u + i, 2 + i
                name = ["proportional (P)", "proportional-derivative (PD)", "proportional-integral (PI)",
                        "proportional-integral-derivative (PID)"][int(v.params["c"])]
                assert f"{name} action" in v.statement["en"]
            if exercise in want_type:
                assert a["type"]["expected"] == str(want_type[exercise])
            assert a["order"]["expected"] == str(want_order[exercise])


def test_the_set_exercise_spreads_its_structure(drawn):
    # no single type or order for the class: each is under 60 % of the kept samples
    from collections import Counter

    variants = drawn["pi-numeric"]
    for qid, outcomes in (("type", 3), ("order", 2)):
        counts = Counter(by_id(v)[qid]["expected"] for v in variants)
        assert len(counts) == outcomes and max(counts.values()) <= 0.6 * len(variants), (qid, counts)


# ---------------------------------------------------------------------------- the notes, as fixed cases


def _symbolic(tmp_path, controller, plant, questions):
    return one_variant(tmp_path, exercise_yaml("actions", f'{{controller: {controller}, plant: "{plant}"}}', questions,
                                               statement='{pt: "$P = {{ plant }}$, ${{ controller }}$", en: "$P = {{ plant }}$"}'))


NOTES_PLANT = "1/(s^2 + 2 zeta omega_n s + omega_n^2)"


def test_notes_pi(tmp_path):
    v = _symbolic(tmp_path, "PI", NOTES_PLANT,
                  "{forward: 1, closed_loop: 1, order: 1, type: 1, zeros: 1, zero_count: 1, ess_ramp: 1}")
    a = by_id(v)
    assert grader.evaluate(a["forward"], "(K_P s + K_I)/(s (s^2 + 2 zeta omega_n s + omega_n^2))").correct
    assert grader.evaluate(a["closed_loop"],
                           "(K_P s + K_I)/(s (s^2 + 2 zeta omega_n s + omega_n^2) + K_I + K_P s)").correct
    assert a["order"]["expected"] == "3" and a["type"]["expected"] == "1"
    assert grader.evaluate(a["zeros"], "-K_I/K_P").correct
    assert a["zero_count"]["expected"] == "1"
    assert grader.evaluate(a["ess_ramp"], "omega_n^2/K_I").correct
    assert grader.evaluate(a["ess_ramp"], "ωn²/Ki").correct
    # the known wrong answers
    assert grader.evaluate(a["ess_ramp"], "1/K_I").note == "mistake:without-wn2"
    assert grader.evaluate(a["type"], "0").note == "mistake:type-unchanged"
    assert grader.evaluate(a["order"], "2").note == "mistake:order-unchanged"
    assert grader.evaluate(a["zeros"], "-K_P/K_I").note == "mistake:zero-inverted"
    assert grader.evaluate(a["closed_loop"], "(K_P s + K_I)/(s (s^2 + 2 zeta omega_n s + omega_n^2))").note \
        == "mistake:open-loop"


def test_notes_pid(tmp_path):
    v = _symbolic(tmp_path, "PID", NOTES_PLANT,
                  "{closed_loop: 1, characteristic: 1, order: 1, type: 1, zero_count: 1, ess_ramp: 1}")
    a = by_id(v)
    assert grader.evaluate(a["closed_loop"], "(K_D s^2 + K_P s + K_I)/(s^3 + (K_D + 2 zeta omega_n) s^2 "
                                             "+ (K_P + omega_n^2) s + K_I)").correct
    assert grader.evaluate(a["characteristic"],
                           "s^3 + (K_D + 2 zeta omega_n) s^2 + (K_P + omega_n^2) s + K_I").correct
    assert a["order"]["expected"] == "3" and a["type"]["expected"] == "1" and a["zero_count"]["expected"] == "2"
    assert grader.evaluate(a["ess_ramp"], "omega_n^2/K_I").correct
    assert grader.evaluate(a["order"], "2").note == "mistake:order-unchanged"
    assert grader.evaluate(a["zero_count"], "1").note == "mistake:pid-one-zero"
    with pytest.raises(UserError, match="cannot be asked"):
        _symbolic(tmp_path, "PID", NOTES_PLANT, "{zeros: 1}")


def test_notes_pd(tmp_path):
    v = _symbolic(tmp_path, "PD", "1/(s^2 + s)",
                  "{forward: 1, closed_loop: 1, order: 1, type: 1, zeros: 1, ess_ramp: 1}")
    a = by_id(v)
    assert grader.evaluate(a["forward"], "(K_P + K_D s)/(s^2 + s)").correct
    assert grader.evaluate(a["closed_loop"], "(K_P + K_D s)/(s^2 + (K_D + 1) s + K_P)").correct
    assert a["order"]["expected"] == "2" and a["type"]["expected"] == "1"  # neither changes
    assert grader.evaluate(a["ess_ramp"], "1/K_P").correct                   # 1/Kv, Kv = K_P
    assert grader.evaluate(a["ess_ramp"], "1/K_D").note == "mistake:ramp-kd"
    assert grader.evaluate(a["order"], "3").note == "mistake:pd-order-plus-one"
    assert grader.evaluate(a["type"], "2").note == "mistake:type-plus-one"
    assert grader.evaluate(a["zeros"], "-K_P/K_D").correct


def test_numeric_pi_zero_and_error(tmp_path):
    v = one_variant(tmp_path, exercise_yaml(
        "actions", '{controller: PI, plant: "1/(s^2 + 2 s + 4)", KP: 6, KI: 3}',
        "{zeros: 1, ess_ramp: 1, ess_step: 1, type: 1}", filters="{stable_nominal: true}",
        statement='{pt: "$P = {{ plant }}$ com ${{ gains }}$", en: "$P = {{ plant }}$ with ${{ gains }}$"}'))
    a = by_id(v)
    assert a["zeros"]["expected"] == "-1/2"
    assert a["ess_ramp"]["expected"] == "4/3"                # wn^2/K_I
    assert grader.evaluate(a["ess_ramp"], "1,333", lang="pt").correct
    assert grader.evaluate(a["ess_ramp"], "1/3").note == "mistake:without-wn2"
    assert a["ess_step"]["expected"] == "0"
    assert "K_P = 6" in v.statement["en"] and "K_I = 3" in v.statement["en"]


def test_unstable_numeric_loop_is_rejected(tmp_path):
    from exgen.sampling import Unsatisfiable

    with pytest.raises(Unsatisfiable, match="stable_nominal"):
        one_variant(tmp_path, exercise_yaml("actions", '{controller: PI, plant: "1/(s^2 + s + 1)", KP: 1, KI: 10}',
                                            "{order: 1}", filters="{stable_nominal: true}"))


def _max_real_part(coeffs) -> float:
    import numpy as np

    return max(r.real for r in np.roots([float(c) for c in coeffs]))


def test_a_loop_no_gain_stabilises_has_no_steady_state(tmp_path):
    from exgen.sampling import Unsatisfiable

    # PI on 1/s^2: s^3 + K_P s + K_I has no s^2 term; numerically, for every K_P, K_I on a grid of
    # both signs, some root is on or right of the axis
    grid = [x / 2 for x in range(-12, 13) if x]
    assert all(_max_real_part([1, 0, kp, ki]) >= -1e-9 for kp in grid for ki in grid)
    with pytest.raises(Unsatisfiable, match="never_stable"):
        _symbolic(tmp_path, "PI", "1/s^2", "{ess_ramp: 1}")
    v = _symbolic(tmp_path, "PI", "1/s^2", "{closed_loop: 1, order: 1}")
    step = next(s for s in v.steps if s.title["en"] == "Stability")
    assert "not stable for any value" in step.body["en"] and "s^2" in step.body["en"]
    assert not any(s.title["en"].startswith("Steady-state error") for s in v.steps)


def test_an_infinite_ramp_error_takes_its_sign_from_the_stable_gains(tmp_path):
    # P on 1/(s^2 + 3 s - 2): Delta = s^2 + 3 s + K_P - 2, stable iff K_P > 2 (numeric roots agree);
    # s E(s) = (s^2 + 3 s - 2)/(s (Delta)) ~ -2/((K_P - 2) s): the error runs to -oo on every stable gain
    assert all(_max_real_part([1, 3, kp - 2]) < 0 for kp in (2.01, 3, 10, 1000))
    assert all(_max_real_part([1, 3, kp - 2]) >= 0 for kp in (-5, 0, 1.99))
    a = by_id(_symbolic(tmp_path, "P", "1/(s^2 + 3 s - 2)", "{ess_ramp: 1}"))
    assert a["ess_ramp"]["expected"] == "-oo"


def test_an_infinite_ramp_error_of_either_sign_is_no_key(tmp_path):
    from exgen.sampling import Unsatisfiable

    # P on 1/(s^2 + 2 zeta omega_n s + omega_n - 1): s E ~ (omega_n - 1)/((omega_n - 1 + K_P) s); on
    # stable loops (zeta omega_n > 0, omega_n - 1 + K_P > 0) its sign is that of omega_n - 1, which
    # can be either (zeta = 1, K_P = 5: omega_n = 2 gives +, omega_n = 1/2 gives -)
    for wn, sign in ((2.0, 1), (0.5, -1)):
        assert _max_real_part([1, 2 * wn, wn - 1 + 5]) < 0
        assert (wn - 1) / (wn - 1 + 5) * sign > 0
    with pytest.raises(Unsatisfiable, match="sign_depends"):
        _symbolic(tmp_path, "P", "1/(s^2 + 2 zeta omega_n s + omega_n - 1)", "{ess_ramp: 1}")


def test_p_on_a_type0_plant_cannot_follow_a_ramp(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("actions", '{controller: P, plant: "2/(s^2 + 3 s + 2)", KP: 4}',
                                            "{ess_ramp: 1, ess_step: 1}"))
    a = by_id(v)
    assert a["ess_ramp"]["expected"] == "oo"
    assert grader.evaluate(a["ess_ramp"], "infinito", lang="pt").correct
    assert grader.evaluate(a["ess_ramp"], "1/5").note == "mistake:ramp-finite-type0"
    assert a["ess_step"]["expected"] == "1/5"                 # 1/(1 + Kp), Kp = 4
    assert grader.evaluate(a["ess_step"], "1/4").note == "mistake:step-1-over-kp"
