"""`exgen solve`: the JSON contract of DESIGN.md, the notes' examples through the CLI, and
bad input as one line with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from exgen.cli import main
from grader.parse import parse_expr, parse_set


def run_json(capsys, *argv) -> dict:
    assert main(["solve", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


ROUTH_KEYS = {"first_column", "rhp", "jw", "lhp", "stable", "marginal", "special_cases"}


def test_routh_contract_keys_and_notes_case_I(capsys):
    out = run_json(capsys, "routh", "s^3-3s+2")
    assert ROUTH_KEYS <= out.keys()
    assert (out["rhp"], out["jw"], out["lhp"]) == (2, 0, 1)
    assert out["stable"] is False and out["marginal"] is False
    assert [c["kind"] for c in out["special_cases"]] == ["I"]
    eps = parse_expr("epsilon")
    col = [parse_expr(x) for x in out["first_column"]]
    assert col[1] == eps and col[0] == 1 and col[3] == 2


def test_routh_one_element_zero_row_is_case_II_marginal(capsys):
    out = run_json(capsys, "routh", "s^3+2s^2+s+2")
    assert [c["kind"] for c in out["special_cases"]] == ["II"]
    assert (out["rhp"], out["jw"], out["lhp"]) == (0, 2, 1)
    assert out["stable"] is False and out["marginal"] is True
    assert parse_expr(out["special_cases"][0]["aux"], names={"s"}) == parse_expr("2s^2+2", names={"s"})


def test_routh_case_II_notes_fifth_degree(capsys):
    out = run_json(capsys, "routh", "s^5+2s^4+24s^3+48s^2-25s-50")
    assert (out["rhp"], out["jw"], out["lhp"]) == (1, 2, 2)
    case = out["special_cases"][0]
    assert parse_expr(case["aux"], names={"s"}) == parse_expr("2s^4+48s^2-50", names={"s"})
    assert parse_expr(case["derivative"], names={"s"}) == parse_expr("8s^3+96s", names={"s"})


def test_routh_roots_at_origin_counted_on_axis(capsys):
    out = run_json(capsys, "routh", "s^2(s+1)")
    assert (out["rhp"], out["jw"], out["lhp"]) == (0, 2, 1)
    assert out["marginal"] is False  # a double root at the origin is not simple


def test_routh_param_notes_example(capsys):
    out = run_json(capsys, "routh", "s^3 + 5s^2 + (K-6)s + K", "--param", "K")
    assert ROUTH_KEYS | {"stable_range", "critical"} <= out.keys()
    assert out["stable_range"] == "(15/2, oo)"
    assert parse_set(out["stable_range"], variable="K") == parse_set("K > 7.5", variable="K")
    crit = {c["K"]: c["omega"] for c in out["critical"]}
    assert crit == {"0": "0", "15/2": "sqrt(6)/2"}


def test_routh_param_isolated_point_union(capsys):
    # (K-1)^2 in the constant term: a double root at s = 0 for K = 1 only
    out = run_json(capsys, "routh", "s^2 + 2s + K(K-1)^2 + (K-1)^2", "--param", "K")
    assert out["stable_range"] == "(-1, 1) U (1, oo)"


def test_ess_contract_and_sensor_example(capsys):
    out = run_json(capsys, "ess", "--G", "5/(s+1)", "--H", "(s+1)/(s(s+50))", "--input", "ramp")
    assert {"type", "Kp", "Kv", "Ka", "e_ss", "e_y_ss", "stable"} <= out.keys()
    assert out["type"] == 1 and out["Kv"] == "1/10" and out["e_ss"] == "10"
    assert out["y_ss"] == "50" and out["e_y_ss"] == "oo" and out["stable"] is True
    withF = run_json(capsys, "ess", "--G", "5/(s+1)", "--H", "(s+1)/(s(s+50))",
                     "--F", "(s+1)/(s(s+50))", "--input", "ramp")
    assert withF["e_y_ss"] == "10"


def test_ess_unstable_loop_has_no_steady_state(capsys):
    out = run_json(capsys, "ess", "--G", "1/(s-2)", "--input", "step")
    assert out["stable"] is False and out["e_ss"] is None
    assert out["reasons"]["e_ss"]["code"]


def test_pd_contract_notes_formulas(capsys):
    out = run_json(capsys, "pd", "--plant", "1/(s^2+s)", "--zeta", "1/2", "--wn", "4")
    assert {"KP", "KD", "zero", "zeta", "wn"} <= out.keys()
    assert (out["KP"], out["KD"], out["zero"]) == ("16", "3", "-16/3")  # wn^2, 2 zeta wn - 1, -KP/KD
    back = run_json(capsys, "pd", "--plant", "1/(s^2+s)", "--KP", "16", "--KD", "3")
    assert (back["zeta"], back["wn"]) == ("1/2", "4")


def test_disturbance_contract_PI_rejects_du_dy(capsys):
    out = run_json(capsys, "disturbance", "--plant", "K0/(T s + 1)", "--controller", "K_P + K_I/s")
    assert {"y_ss", "rejected", "Y_R", "Y_Du", "Y_Dy", "Y_Dn"} <= out.keys()
    assert sorted(out["rejected"]) == ["du", "dy"]
    assert parse_expr(out["y_ss"]) == parse_expr("r - d_n")


@pytest.mark.parametrize("argv, fragment", [
    (["routh", "s^3 + (("], "POLY"),
    (["routh", "s^3 + __import__('os')"], "POLY"),
    (["routh", "0"], "zero"),
    (["routh", "1/s + 1"], "polynomial"),
    (["routh", "s^2 + a s + b"], "parameter"),
    (["routh", "s^2 + a s + b", "--param", "a"], "b"),
    (["ess", "--G", "s^2/(s+1)", "--input", "step"], "improper"),
    (["ess", "--G", "1/(s+1)", "--input", "jerk"], "invalid choice"),
    (["pd", "--plant", "1/(s^2+s)", "--zeta", "1/2"], "--zeta and --wn"),
])
def test_bad_input_one_line_exit_2(argv, fragment):
    proc = subprocess.run([sys.executable, "-m", "exgen.cli", "solve", *argv],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert fragment.lower() in lines[0].lower()
    assert proc.stdout == ""


def test_text_report_in_portuguese(capsys):
    assert main(["solve", "routh", "s^3+2s^2+s+2", "--lang", "pt"]) == 0
    text = capsys.readouterr().out
    assert "Tabela de Routh" in text and "marginalmente estável" in text
    assert "polinômio auxiliar" in text.lower()


# ---- issue 12: the engine items through the command line (JSON, and text in pt and en) -------
# Expectations are derived by hand in the comments (or from numeric roots), not from the engine.


def run_text(capsys, *argv, lang="en") -> str:
    assert main(["solve", *argv, "--lang", lang]) == 0
    return capsys.readouterr().out


def run_cli(*argv):
    """A subprocess run: exit code, stdout, stderr (a traceback would show in stderr)."""
    proc = subprocess.run([sys.executable, "-m", "exgen.cli", "solve", *argv],
                          capture_output=True, text=True, timeout=120)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc.returncode, proc.stdout, proc.stderr


NEVER_STABLE = [
    # s^3 + 2 s^2 + K: no s term
    ["ess", "--G", "K/(s^2(s+2))", "--input", "parabola"],
    # s^3 + s^2 - 6 s + K: -6 < 0 < 1
    ["ess", "--G", "K/(s(s-2)(s+3))", "--input", "ramp"],
    # T s^3 + s^2 + K0 K_I: no s term
    ["disturbance", "--plant", "K0/(T s + 1)", "--controller", "K_I/s^2"],
    # s^3 + 5 s^2 - 4 s + 4 (K_P - 5): -4 < 0 < 1
    ["disturbance", "--plant", "4/((s-2)(s+2)(s+5))", "--controller", "K_P"],
]


@pytest.mark.parametrize("argv", NEVER_STABLE)
def test_never_stable_loops_get_no_value(capsys, argv):
    out = run_json(capsys, *argv)
    assert out["stable"] is False
    values = ("e_ss", "e_y_ss", "y_ss") if argv[0] == "ess" else ("y_ss",)
    for key in values:
        assert out[key] is None and out["reasons"][key]["code"] == "never-stable"
    assert out["reasons"]["stable"]["code"] == "never-stable"
    assert "conditions" not in out
    if "stable_range" in out:  # one parameter: the exact set, empty
        assert out["stable_range"] == "EmptySet"
    for lang, words in (("en", "not stable for any value"), ("pt", "nenhum valor")):
        text = run_text(capsys, *argv, lang=lang)
        assert words in text and "None" not in text and "assuming" not in text and "supondo" not in text


@pytest.mark.parametrize("argv, key, pos, neg", [
    # Y/R = K/(s + 1 + K), stable iff K > -1; y ~ K/(1 + K) t
    (["ess", "--G", "K/(s+1)", "--input", "ramp"], "y_ss", "K > 0", "-1 < K < 0"),
    # F = 1/s and a step: the same y(t)
    (["ess", "--G", "K/(s+1)", "--F", "1/s", "--input", "step"], "y_ss", "K > 0", "-1 < K < 0"),
])
def test_sign_that_depends_on_the_parameter_is_null_with_both_conditions(capsys, argv, key, pos, neg):
    code, stdout, stderr = run_cli(*argv, "--json")
    assert code == 0, stderr
    out = json.loads(stdout)
    assert out[key] is None and out["reasons"][key]["code"] == "sign-depends"
    cond = out["sign_conditions"][key]
    assert parse_set(cond["oo"], variable="K") == parse_set(pos, variable="K")
    assert parse_set(cond["-oo"], variable="K") == parse_set(neg, variable="K")
    assert parse_set(out["stable_range"], variable="K") == parse_set("K > -1", variable="K")
    en = run_text(capsys, *argv)
    assert "+∞ for K ∈ (0, ∞), −∞ for K ∈ (-1, 0)" in en and "None" not in en
    pt = run_text(capsys, *argv, lang="pt")
    assert "+∞ para K ∈ (0; ∞), −∞ para K ∈ (-1; 0)" in pt and "sem valor" in pt


@pytest.mark.parametrize("poly, expected, drop_degree", [
    # K != 0: K > 0 and 1 > K; K = 0: s^2 + s + 1, stable
    ("K s^3 + s^2 + s + 1", "0 <= K < 1", 2),
    # -K^2 > 0 never; K = 0: s^2 + s + 1
    ("-K^2 s^3 + s^2 + s + 1", "K = 0", 2),
])
def test_routh_range_includes_degree_drop_points(capsys, poly, expected, drop_degree):
    out = run_json(capsys, "routh", poly, "--param", "K")
    assert parse_set(out["stable_range"], variable="K") == parse_set(expected, variable="K")
    (drop,) = out["degree_drops"]
    assert drop["K"] == "0" and drop["degree"] == drop_degree and drop["stable"] is True
    assert parse_expr(drop["poly"], names={"s"}) == parse_expr("s^2 + s + 1", names={"s"})
    crit = {c["K"]: c for c in out["critical"]}
    assert crit["0"]["in_set"] is True and "degree-drop" in crit["0"]["kinds"]
    en = run_text(capsys, "routh", poly, "--param", "K")
    assert "the degree drops to 2: p(s) = s**2 + s + 1" in en and "K = 0 is in the set." in en
    pt = run_text(capsys, "routh", poly, "--param", "K", lang="pt")
    assert "o grau cai para 2: p(s) = s**2 + s + 1" in pt and "K = 0 pertence ao conjunto." in pt


def test_conditions_are_not_repeated(capsys):
    # s^3 + 2 s^2 + K s + K: first column 1, 2, K/2, K: the single condition K > 0
    out = run_json(capsys, "ess", "--G", "K(s+1)/(s^2(s+2))", "--input", "step")
    assert out["conditions"] == ["K > 0"]
    assert parse_set(out["stable_range"], variable="K") == parse_set("K > 0", variable="K")


def test_unstable_loop_text_has_no_None(capsys):
    for lang, words in (("en", "no value"), ("pt", "sem valor")):
        text = run_text(capsys, "ess", "--G", "1/(s-2)", "--input", "step", lang=lang)
        assert "None" not in text and words in text
        text = run_text(capsys, "disturbance", "--plant", "1/(s-2)", "--controller", "1", lang=lang)
        assert "None" not in text and words in text


def test_hidden_unstable_cancellation_is_internally_unstable(capsys):
    argv = ["ess", "--G", "(s-1)/((s+1)(s+2))", "--H", "1/(s-1)", "--input", "step"]
    out = run_json(capsys, *argv)
    # Delta = (s - 1)(s^2 + 3 s + 3): unstable; E/R = (s + 1)(s + 2)/(s^2 + 3 s + 3): E/R(0) = 2/3
    assert out["stable"] is False and out["e_ss"] is None
    assert parse_expr(out["hidden_modes"], names={"s"}) == parse_expr("s - 1", names={"s"})
    assert out["input_output"]["e_ss"] == "2/3"
    assert out["reasons"]["e_ss"]["code"] == "unstable-hidden"
    en = run_text(capsys, *argv)
    assert "internally unstable" in en and "hidden mode" in en and "unbounded" not in en
    pt = run_text(capsys, *argv, lang="pt")
    assert "internamente instável" in pt and "modo oculto" in pt


def test_pd_gives_negative_gains_with_a_warning(capsys):
    import numpy as np

    out = run_json(capsys, "pd", "--plant", "1/(s^2+s)", "--zeta", "1/10", "--wn", "2")
    # K_P = wn^2 = 4, K_D = 2 zeta wn - 1 = -3/5
    assert (out["KP"], out["KD"]) == ("4", "-3/5")
    assert out["warning_codes"] == ["negative-gain"]
    roots = np.roots([1, 1 + float(parse_expr(out["KD"])), float(parse_expr(out["KP"]))])
    assert abs(roots[0]) == pytest.approx(2) and -roots[0].real / abs(roots[0]) == pytest.approx(0.1)
    assert "negative gain" in run_text(capsys, "pd", "--plant", "1/(s^2+s)", "--zeta", "1/10", "--wn", "2")
    assert "ganho negativo" in run_text(capsys, "pd", "--plant", "1/(s^2+s)", "--zeta", "1/10", "--wn", "2",
                                        lang="pt")


def test_expressions_that_start_with_a_minus_sign(capsys):
    # -(s + 1)(s + 2): both roots in the LHP
    out = run_json(capsys, "routh", "-s^2-3s-2")
    assert (out["rhp"], out["jw"], out["lhp"]) == (0, 0, 2)
    # G = -3/(1 - s) = 3/(s - 1): Delta = s + 2, Kp = G(0) = -3, e_ss = 1/(1 + Kp) = -1/2
    out = run_json(capsys, "ess", "--G", "-3/(1-s)", "--input", "step")
    assert out["stable"] is True and out["e_ss"] == "-1/2"
    code, stdout, _ = run_cli("routh", "-s^2-3s-2", "--json")
    assert code == 0 and json.loads(stdout)["lhp"] == 2


def test_equation_equals_zero_is_accepted(capsys):
    assert run_json(capsys, "routh", "s^3+2s^2+s+2 = 0") == run_json(capsys, "routh", "s^3+2s^2+s+2")
    out = run_json(capsys, "routh", "s^3 + 5s^2 + (K-6)s + K = 0", "--param", "K")
    assert out["stable_range"] == "(15/2, oo)"


@pytest.mark.parametrize("argv, fragment, absent", [
    (["routh", "x^2+x+1"], "--var x", "--param"),
    (["routh", "x^2+K x+1"], "--var", None),
    (["routh", "s^2 + 1 = 5"], "POLY", None),
    (["routh", "-s^2 - a s - b"], "parameter", None),
])
def test_more_bad_input_one_line_exit_2(argv, fragment, absent):
    code, stdout, stderr = run_cli(*argv)
    lines = stderr.strip().splitlines()
    assert code == 2 and len(lines) == 1 and stdout == "", stderr
    assert fragment in lines[0] and (absent is None or absent not in lines[0])


def test_var_hint_is_right(capsys):
    out = run_json(capsys, "routh", "x^2+x+1", "--var", "x")
    assert out["stable"] is True
