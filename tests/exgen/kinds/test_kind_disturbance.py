"""Kind `disturbance`: y_ss under P/PI/PD/PID on K0/(Ts + 1) with step r, d_u, d_y, d_n — the shipped
bank over many seeds, and the course notes' four examples as fixed cases."""

from __future__ import annotations

import pytest

import grader
from shipped import KEPT as SEEDS
from kindcheck import by_id, check_drawn, exercise_yaml, kept, one_variant
from exgen import bank
from repo_paths import BANKS

BANK = BANKS / "disturbance.yaml"


# ---------------------------------------------------------------------------- the shipped bank


drawn = kept("disturbance")


def test_bank_has_the_four_notes_examples(drawn):
    b = bank.load_bank(BANK)
    examples = {ex.spec.setup["controller"] for ex in b.exercises
                if ex.id.startswith("example-") and ex.id != "example-2-pi"}
    assert examples == {"P", "PD", "PID"}
    # the set's exercise draws the controller (and whether the plant integrates)
    assert b.exercise("example-2-pi").spec.setup["controller"] == {"by": "c", "cases": ["P", "PD", "PI", "PID"]}
    for ex in b.exercises:
        if ex.id.startswith("example-"):
            assert ex.spec.filters.get("stable_nominal") is True
            assert len(drawn[ex.id]) == SEEDS and len({v.key for v in drawn[ex.id]}) > SEEDS * 3 // 4


@pytest.mark.parametrize("exercise", ["example-1-p", "example-2-pi", "example-3-pd", "example-4-pid",
                                      "p-symbolic-large-gain", "pd-large-gain", "pi-symbolic-gains"])
def test_exercise_over_many_seeds(drawn, exercise):
    variants = drawn[exercise]
    check_drawn(variants, lambda c: c.name == "dcgain")


def test_integral_action_rejects_load_and_output_steps(drawn):
    for exercise, fixed in (("example-1-p", "none"), ("example-2-pi", None), ("example-3-pd", "none"),
                            ("example-4-pid", "du_dy"), ("pi-symbolic-gains", "du_dy")):
        for v in drawn[exercise]:
            rejected = fixed
            if fixed is None:
                # the controller's integrator (i) rejects d_u and d_y; without it the plant's own
                # pole at s = 0 (u) rejects d_y only: Y/D_y = 1/(1 + PK) -> 0, Y/D_u -> 1/K_P
                i, u = int(v.params["i"]), int(v.params["u"])
                rejected = "du_dy" if i else "dy" if u else "none"
            a = by_id(v)
            if "rejected" in a:
                assert a["rejected"]["expected"] == rejected
            for d in ("du", "dy", "dn"):
                if f"rejects_{d}" in a:
                    want = "yes" if (rejected == "du_dy" and d != "dn") else "no"
                    assert a[f"rejects_{d}"]["expected"] == want


def test_pd_said_to_reject_the_load_step_is_a_known_mistake(drawn):
    for v in drawn["example-3-pd"][:50]:
        a = by_id(v)
        verdict = grader.evaluate(a["rejects_du"], "sim", lang="pt")
        assert verdict.note == "mistake:pd-rejects-du" and verdict.score == 0
        assert "integrador" in verdict.feedback
        assert grader.evaluate(a["rejected"], "du_dy").note == "mistake:pd-rejects-du"
        assert grader.evaluate(a["rejected"], "nenhum", lang="pt").correct


def test_the_set_exercise_spreads_which_disturbances_are_rejected(drawn):
    from collections import Counter

    counts = Counter(by_id(v)["rejected"]["expected"] for v in drawn["example-2-pi"])
    assert set(counts) == {"none", "dy", "du_dy"} and max(counts.values()) <= 0.5 * sum(counts.values()), counts


def test_figures_show_the_disturbances_one_after_the_other(drawn):
    v = next(v for v in drawn["example-2-pi"] if v.params["i"] == "1")
    fig = next(f for f in v.figures if f.name == "disturbances")
    y = fig.data["series"][0]["y"]
    r = fig.data["series"][1]["y"][0]
    from fractions import Fraction

    dn = float(Fraction(v.params["n0"]))
    assert abs(y[-1] - (r - dn)) < 1e-2 * max(1.0, abs(r))  # PI: y -> r - d_n


# ---------------------------------------------------------------------------- the notes, as fixed cases


def _notes(tmp_path, controller, questions, extra=""):
    """The answer specs, by question, of a notes' example on K_0/(T s + 1)."""
    return by_id(one_variant(tmp_path, exercise_yaml(
        "disturbance", f'{{controller: {controller}, plant: "K_0/(T s + 1)"{extra}}}', questions,
        statement='{pt: "$P(s) = {{ plant }}$, ${{ controller }}$", en: "$P(s) = {{ plant }}$"}')))


# juxtaposition binds tighter than "/" in the grader's syntax: a/(b) c is a/(b c), so write the "*"
P_YSS = "K_0/(1 + K_0 K_P)*d_u + K_0 K_P/(1 + K_0 K_P)*(r - d_n) + 1/(1 + K_0 K_P)*d_y"


def test_notes_example_1_p(tmp_path):
    a = _notes(tmp_path, "P", "{y_ss: 1, tf_du: 1, tf_r: 1, tf_dy: 1, tf_dn: 1, rejects_du: 1, rejects_dn: 1, "
                              "large_gain: 1, large_gain_approx: 1}")
    assert grader.evaluate(a["y_ss"], P_YSS).correct
    assert grader.evaluate(a["tf_du"], "K_0/(T s + 1 + K_0 K_P)").correct
    assert grader.evaluate(a["tf_r"], "K_0 K_P/(T s + 1 + K_0 K_P)").correct
    assert grader.evaluate(a["tf_dy"], "(T s + 1)/(T s + 1 + K_0 K_P)").correct
    assert grader.evaluate(a["tf_dn"], "-K_0 K_P/(T s + 1 + K_0 K_P)").correct
    assert a["rejects_du"]["expected"] == "no" and a["rejects_dn"]["expected"] == "no"
    assert grader.evaluate(a["large_gain"], "r - d_n").correct
    assert grader.evaluate(a["large_gain_approx"], "d_u/K_P + (r - d_n) + d_y/(K_0 K_P)").correct
    # known wrong answers
    assert grader.evaluate(a["y_ss"], "r").note == "mistake:y-equals-r"
    assert grader.evaluate(a["y_ss"], "r - d_n").note == "mistake:large-gain-limit"
    assert grader.evaluate(a["large_gain"], "r").note == "mistake:dn-rejected"
    assert grader.evaluate(a["rejects_dn"], "yes").note == "mistake:dn-rejected"


def test_notes_example_2_pi(tmp_path):
    a = _notes(tmp_path, "PI", "{y_ss: 1, tf_du: 1, tf_dy: 1, rejected: 1, rejects_dn: 1}")
    assert grader.evaluate(a["y_ss"], "r - d_n").correct
    assert grader.evaluate(a["tf_du"], "K_0 s/(T s^2 + (K_0 K_P + 1) s + K_0 K_I)").correct
    assert grader.evaluate(a["tf_dy"], "s (T s + 1)/(T s^2 + (K_0 K_P + 1) s + K_0 K_I)").correct
    assert grader.evaluate(a["rejected"], "d_u and d_y").correct
    assert grader.evaluate(a["rejected"], "all").note == "mistake:dn-rejected"
    assert grader.evaluate(a["rejects_dn"], "sim", lang="pt").note == "mistake:dn-rejected"
    assert grader.evaluate(a["y_ss"], "r").note == "mistake:y-equals-r"


def test_notes_example_3_pd(tmp_path):
    a = _notes(tmp_path, "PD", "{y_ss: 1, tf_du: 1, rejects_du: 1, rejected: 1}")
    assert grader.evaluate(a["y_ss"], P_YSS).correct  # the same as with P
    assert grader.evaluate(a["tf_du"], "K_0/(T s + 1 + K_0 (K_P + K_D s))").correct
    assert a["rejects_du"]["expected"] == "no"
    assert grader.evaluate(a["rejects_du"], "yes").note == "mistake:pd-rejects-du"
    assert grader.evaluate(a["y_ss"], "K_0 K_P/(1 + K_0 K_P)*(r - d_n) + d_y/(1 + K_0 K_P)").note \
        == "mistake:pd-rejects-du"


def test_notes_example_4_pid(tmp_path):
    a = _notes(tmp_path, "PID", "{y_ss: 1, tf_du: 1, characteristic: 1, rejected: 1}")
    assert grader.evaluate(a["y_ss"], "r - d_n").correct
    assert grader.evaluate(a["tf_du"], "K_0 s/((K_0 K_D + T) s^2 + (K_0 K_P + 1) s + K_0 K_I)").correct
    assert grader.evaluate(a["characteristic"], "(K_0 K_D + T) s^2 + (K_0 K_P + 1) s + K_0 K_I").correct
    assert a["rejected"]["expected"] == "du_dy"


def test_numeric_p_example(tmp_path):
    v = one_variant(tmp_path, exercise_yaml("disturbance", '{controller: P, plant: "2/(s + 1)", KP: 4, r: 1, du: 1, dy: 1, dn: 0}',
                                            "{y_ss: 1, rejected: 1}", filters="{stable_nominal: true}",
                                            statement='{pt: "${{ amplitudes }}$", en: "${{ amplitudes }}$"}'))
    a = by_id(v)
    assert a["y_ss"]["expected"] == "11/9"  # 2/9 + 8/9 + 1/9
    assert grader.evaluate(a["y_ss"], "1,2222", lang="pt").correct
    assert grader.evaluate(a["y_ss"], "1").note == "mistake:y-equals-r"
    assert a["rejected"]["expected"] == "none"


def test_p_on_an_integrating_plant_rejects_the_output_step_only(tmp_path):
    # P = 2/(s (s + 1)), K = 4: Y/D_y = s(s + 1)/(s^2 + s + 8) -> 0, Y/D_u = 2/(s^2 + s + 8) -> 1/4,
    # Y/R = 8/(s^2 + s + 8) -> 1: y_ss = r - d_n + d_u/4 = 1 - 0 + 1/4
    v = one_variant(tmp_path, exercise_yaml("disturbance", '{controller: P, plant: "2/(s (s + 1))", KP: 4, r: 1, du: 1, dy: 1, dn: 0}',
                                            "{y_ss: 1, rejected: 1, rejects_dy: 1}", filters="{stable_nominal: true}"))
    a = by_id(v)
    assert a["y_ss"]["expected"] == "5/4"
    assert a["rejected"]["expected"] == "dy" and a["rejects_dy"]["expected"] == "yes"
    verdict = grader.evaluate(a["rejected"], "du_dy")
    assert verdict.note == "mistake:plant-rejects-du" and "only attenuates" in verdict.feedback
    assert grader.evaluate(a["rejected"], "none").note == "mistake:plant-integrator-ignored"
    assert grader.evaluate(a["rejects_dy"], "no").note == "mistake:plant-integrator-ignored"
    step = next(s for s in v.steps if s.title["en"] == "Rejected disturbances")
    assert "plant's pole at $s = 0$" in step.body["en"]


def test_a_loop_no_gain_stabilises_has_no_steady_state(tmp_path):
    import numpy as np

    from exgen.sampling import Unsatisfiable

    # P on 4/((s - 2)(s + 2)(s + 5)): s^3 + 5 s^2 - 4 s - 20 + 4 K_P keeps its s coefficient -4, and
    # numerically some root is right of the axis for every K_P of a wide grid
    for kp in [x / 4 for x in range(-200, 201)]:
        assert max(r.real for r in np.roots([1, 5, -4, -20 + 4 * kp])) > 0
    with pytest.raises(Unsatisfiable, match="never_stable"):
        one_variant(tmp_path, exercise_yaml("disturbance", '{controller: P, plant: "4/((s - 2)(s + 2)(s + 5))"}',
                                            "{y_ss: 1}"))


def test_unstable_numeric_loop_is_rejected(tmp_path):
    from exgen.sampling import Unsatisfiable

    with pytest.raises(Unsatisfiable, match="stable_nominal"):
        one_variant(tmp_path, exercise_yaml("disturbance", '{controller: P, plant: "2/(s + 1)", KP: -1}', "{y_ss: 1}",
                                            filters="{stable_nominal: true}"))
