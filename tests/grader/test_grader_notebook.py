"""grader.notebook: what nbgrader test cells and students' self-checks call."""

from __future__ import annotations

import subprocess
import sys
from fractions import Fraction

import pytest
import sympy

from grader import notebook as gnb

RANGE = {"type": "set", "expected": "(15/2, oo)", "variable": "K", "names": ["K"], "points": 2,
         "mistakes": [{"expected": "(0, oo)", "note": "mistake:one-row-only", "score": 0.0,
                       "feedback": {"en": "Only the s^0 row was used.", "pt": "Só a linha s^0 foi usada."}}]}
GAINS = {"type": "assignments", "expected": {"K_P": "4", "K_D": "7/5"}, "names": ["K_P", "K_D"],
         "partial": {"each": 1.0}}
NUMBER = {"type": "number", "expected": "55/4", "exact": False, "rtol": 1e-3}


# --------------------------------------------------------------------------- answer_text

@pytest.mark.parametrize("value, lang, text", [
    ("(15/2, oo)", "en", "(15/2, oo)"),
    (7, "en", "7"),
    (7.5, "pt", "7.5"),
    (Fraction(15, 2), "en", "15/2"),
    (float("inf"), "en", "oo"),
    (-float("inf"), "en", "-oo"),
    (1 - 2j, "en", "1.0 - 2.0j"),
    (True, "pt", "sim"),
    (False, "en", "no"),
    ({"K_P": 4, "K_D": Fraction(7, 5)}, "en", "K_P = 4, K_D = 7/5"),
    ({"K_P": 4, "K_D": 1.4}, "pt", "K_P = 4; K_D = 1.4"),
    ([-1, -2], "pt", "-1; -2"),
    ([[1, 2], [3]], "en", "1, 2\n3"),
    (None, "en", ""),
    (gnb.MISSING, "en", ""),
])
def test_answer_text_of_plain_python_values(value, lang, text):
    assert gnb.answer_text(value, lang) == text


def test_answer_text_knows_what_a_value_means_for_the_answer_type():
    assert gnb.answer_text({-1, 2}, "en", kind="set") == "{-1, 2}"
    assert gnb.answer_text({-1, 2}, "pt", kind="list") == "-1; 2"
    assert gnb.answer_text(1, "pt", kind="yesno") == "sim" and gnb.answer_text(0, "en", kind="yesno") == "no"
    assert gnb.answer_text(2, "en", kind="yesno") == "2"
    # a Routh table whose last rows have one entry, given as plain numbers
    table = gnb.answer_text([[1, 5], [3, 15], 6, 15], "en")
    assert table == "1, 5\n3, 15\n6\n15"
    spec = {"type": "table", "expected": [["1", "5"], ["3", "15"], ["6"], ["15"]]}
    assert gnb.check(spec, table).correct
    assert gnb.check({"type": "set", "expected": "{-1, 2}", "variable": "K"},
                     gnb.answer_text({2, -1}, "en", kind="set")).correct


def test_a_typed_id_is_bounded():
    ident = gnb.resolve_student("x" * 10_000, environ={})
    assert len(ident.id) == gnb.MAX_ID


def test_answer_text_of_sympy_objects_uses_the_grader_notation():
    K, s = sympy.symbols("K s")
    assert gnb.answer_text(sympy.Interval.open(sympy.Rational(15, 2), sympy.oo)) == "(15/2, oo)"
    assert gnb.answer_text(sympy.Interval(0, 1, right_open=True), "pt") == "[0; 1)"
    u = sympy.Union(sympy.Interval.open(0, 1), sympy.Interval.open(1, 2))
    assert gnb.answer_text(u) == "(0, 1) U (1, 2)"
    assert gnb.answer_text(sympy.Poly(s**2 + K, s)) == "K + s**2"
    assert gnb.answer_text(sympy.sqrt(6) / 2) == "sqrt(6)/2"


def test_answer_text_of_numpy_scalars_and_python_control_tf():
    np = pytest.importorskip("numpy")
    assert gnb.answer_text(np.float64(7.5)) == "7.5"
    assert gnb.answer_text(np.int64(3)) == "3"

    class TF:  # the shape of control.TransferFunction (SISO): num[0][0], den[0][0]
        num = [[np.array([1.0, 2.0])]]
        den = [[np.array([1.0, 0.0, 5.0])]]

    text = gnb.answer_text(TF())
    v = gnb.check({"type": "tf", "expected": "(s + 2)/(s^2 + 5)", "variable": "s", "names": ["s"]}, text)
    assert v.correct, text


def test_answer_text_is_bounded():
    assert len(gnb.answer_text("x" * 10**6)) == gnb.MAX_TEXT + 1
    huge = gnb.answer_text(10 ** 40000)
    assert len(huge) <= gnb.MAX_TEXT + 1
    v = gnb.check(NUMBER, huge)
    assert not v.correct and v.note in ("unparsable", "too-long")


# --------------------------------------------------------------------------- identity

def test_autograde_folder_wins_over_everything():
    env = {"NBGRADER_EXECUTION": "autograde", "JPY_SESSION_NAME": "/c/autograded/bob/hw1/hw1.ipynb",
           "EXGEN_STUDENT_ID": "mallory", "JUPYTERHUB_USER": "mallory"}
    ident = gnb.resolve_student("alice", assignment="hw1", env_vars=("EXGEN_STUDENT_ID", "JUPYTERHUB_USER"),
                                environ=env)
    assert (ident.id, ident.source, ident.typed) == ("bob", "autograde", "alice")
    assert ident.mismatch and "'alice'" in ident.notice("en") and "'bob'" in ident.notice("en")


def test_autograde_without_session_uses_the_working_folder(tmp_path):
    folder = tmp_path / "autograded" / "s042" / "hw1"
    folder.mkdir(parents=True)
    ident = gnb.resolve_student("", assignment="hw1", environ={"NBGRADER_EXECUTION": "autograde"}, cwd=folder)
    assert ident.id == "s042" and not ident.mismatch


def test_autograde_in_a_folder_of_another_shape_is_an_error(tmp_path):
    with pytest.raises(gnb.IdentityError, match="hw1"):
        gnb.resolve_student("", assignment="hw1", environ={"NBGRADER_EXECUTION": "autograde"}, cwd=tmp_path)


def test_environment_then_typed_id():
    envs = ("EXGEN_STUDENT_ID", "JUPYTERHUB_USER")
    assert gnb.resolve_student("typed", env_vars=envs, environ={"JUPYTERHUB_USER": "hub"}).id == "hub"
    both = {"JUPYTERHUB_USER": "hub", "EXGEN_STUDENT_ID": "env"}
    assert gnb.resolve_student("typed", env_vars=envs, environ=both).source == "EXGEN_STUDENT_ID"
    ident = gnb.resolve_student("  ana ", env_vars=envs, environ={"NBGRADER_EXECUTION": "validate"})
    assert (ident.id, ident.source, ident.mismatch) == ("ana", "typed", False)
    with pytest.raises(gnb.IdentityError, match="STUDENT_ID"):
        gnb.resolve_student("", env_vars=envs, environ={})


# --------------------------------------------------------------------------- test cells

def test_score_cell_returns_a_plain_float_and_prints_feedback_on_stdout(capsys):
    got = gnb.score_cell(RANGE, "K > 7.5", points=2, lang="en")
    assert type(got) is float and got == 2.0
    out = capsys.readouterr()
    assert "Correct." in out.out and out.err == ""


def test_score_cell_gives_partial_credit_as_a_float_no_higher_than_the_points(capsys):
    got = gnb.score_cell(GAINS, {"K_P": 4, "K_D": 3}, points=3, lang="pt")
    assert type(got) is float and got == 1.5
    out = capsys.readouterr()
    assert "Certo: K_P" in out.out and "1,5 de 3" in out.out and out.err == ""


def test_score_cell_raises_for_zero_with_the_mistake_feedback(capsys):
    with pytest.raises(gnb.NoCredit):
        gnb.score_cell(RANGE, "(0, oo)", points=2, lang="pt")
    out = capsys.readouterr()
    assert "Só a linha s^0 foi usada." in out.out and out.err == ""


def test_score_cell_on_a_missing_answer(capsys):
    with pytest.raises(gnb.NoCredit):
        gnb.score_cell(RANGE, gnb.MISSING, points=2, name="routh_range")
    assert "routh_range" in capsys.readouterr().out


def test_score_cell_prints_the_identity_notice_first(capsys):
    gnb.score_cell(NUMBER, "13.75", points=1, notices=("you typed alice",))
    assert capsys.readouterr().out.startswith("you typed alice\n")


def test_timeout_is_could_not_grade_not_wrong(capsys, monkeypatch):
    from grader import compare

    monkeypatch.setattr(gnb, "_VERDICTS", {})
    monkeypatch.setattr(gnb, "check", lambda spec, text, lang, timeout: compare.timeout_verdict(lang))
    with pytest.raises(gnb.CouldNotGrade, match="NOT judged wrong"):
        gnb.score_cell(NUMBER, "13.75", points=1)
    assert "could-not-grade" in capsys.readouterr().out
    assert gnb._VERDICTS == {}  # a timeout is not remembered: the next run may grade it


def test_the_test_cell_reuses_the_self_checks_verdict(capsys, monkeypatch):
    calls = []
    real = gnb.check
    monkeypatch.setattr(gnb, "_VERDICTS", {})
    monkeypatch.setattr(gnb, "check", lambda *a, **k: calls.append(a) or real(*a, **k))
    gnb.self_check(RANGE, "K > 15/2")
    assert gnb.score_cell(RANGE, "K > 15/2", points=2) == 2.0
    assert len(calls) == 1
    gnb.score_cell(RANGE, "K > 7.5", points=2)  # another text: graded again
    assert len(calls) == 2


def test_a_hostile_answer_is_bounded_and_scores_zero(capsys):
    with pytest.raises(gnb.NoCredit):
        gnb.score_cell(NUMBER, "9" * 50 + "^" + "9" * 50 + "^9999", points=1)
    with pytest.raises(gnb.NoCredit):
        gnb.score_cell(NUMBER, "__import__('os').system('touch /tmp/pwned')", points=1)
    assert capsys.readouterr().err == ""


def test_self_check_says_right_or_wrong_without_the_expected_value(capsys):
    assert gnb.self_check(RANGE, "(0, 15/2)", lang="en") is None
    out = capsys.readouterr().out
    assert out.splitlines()[-1].startswith("✘")
    assert "15/2, oo" not in out and "7.5, ∞" not in out
    gnb.self_check(RANGE, "K > 15/2", lang="en")
    assert "✔" in capsys.readouterr().out


def test_import_does_not_import_sympy_exgen_or_control():
    code = ("import sys, grader.notebook; "
            "print(sorted(m for m in ('sympy', 'exgen', 'control') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
