"""``grader check`` and the wiring of ``grader grade``: exit codes, JSON keys, friendly text."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from grader.cli import main

KEYS = ["correct", "score", "feedback", "note", "understood"]


def _run(*args):
    return subprocess.run([sys.executable, "-m", "grader.cli", *args], capture_output=True,
                          text=True)


def _key(tmp_path, **over):
    spec = {"id": "ex1.range", "type": "set", "expected": "(15/2, oo)", "variable": "K",
            "mistakes": [{"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                          "feedback": {"pt": "Só os coeficientes.", "en": "Only coefficients."}}]}
    key = {"format": "exgen-key", "version": 1, "set": "week-05", "languages": ["pt", "en"],
           "questions": [{"id": "ex1.range", "exercise": "ex1", "points": 2, "type": "set",
                          "title": {"pt": "Faixa", "en": "Range"}}],
           "students": {"s001": {"name": "Ana", "variants": {"ex1": "a3f9c2"},
                                 "answers": {"ex1.range": spec}}}}
    key.update(over)
    path = tmp_path / "key.json"
    path.write_text(json.dumps(key, ensure_ascii=False), encoding="utf-8")
    return path


# --- through a real process ---------------------------------------------------------------


def test_subprocess_json_verdict():
    r = _run("check", "--type", "set", "--expected", "(15/2, oo)", "--variable", "K",
             "K > 7.5", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert list(data) == KEYS and data["correct"] is True and data["note"] == "correct"


def test_subprocess_wrong_answer_exits_0():
    r = _run("check", "--type", "number", "--expected", "15/2", "--lang", "pt", "8", "--json")
    assert r.returncode == 0
    assert json.loads(r.stdout)["correct"] is False


def test_subprocess_user_error_is_one_line_exit_2(tmp_path):
    r = _run("check", "--key", str(tmp_path / "missing.json"), "--student", "s1",
             "--question", "q", "1")
    assert r.returncode == 2
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert "no such file" in r.stderr


def test_subprocess_bad_spec_exit_2():
    r = _run("check", "--type", "number", "--expected", "((", "1")
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


# --- in process ---------------------------------------------------------------------------


def test_friendly_text_english(capsys):
    assert main(["check", "--type", "set", "--expected", "(0, 20)", "--variable", "K",
                 "K < 20"]) == 0
    out = capsys.readouterr().out
    assert "Understood: K ∈" in out
    assert "Result: not correct (score 0.50)" in out
    assert "lower bound is missing" in out
    assert "missing-lower-bound" in out


def test_friendly_text_portuguese(capsys):
    assert main(["check", "--type", "set", "--expected", "(15/2, oo)", "--lang", "pt",
                 "]7,5; +∞["]) == 0
    out = capsys.readouterr().out
    assert "Entendi: K ∈" in out and "Resultado: correto (nota 1,00)" in out


def test_friendly_unparsable(capsys):
    assert main(["check", "--type", "number", "--expected", "1", "2 +* 3"]) == 0
    out = capsys.readouterr().out
    assert "Result: not graded" in out and "Could not read the answer" in out


def test_json_in_process(capsys):
    assert main(["check", "--type", "number", "--expected", "15/2", "--rtol", "0.01",
                 "7.54", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert list(data) == KEYS and data["correct"] is True


def test_options_of_other_types(capsys):
    cases = [
        (["--type", "tf", "--expected", "1/(s+2)", "--cancellation", "forbid",
          "(s-1)/(s^2+s-2)"], "cancelled-pole-zero", False),
        (["--type", "polynomial", "--expected", "s^2+3*s+2", "--up-to-constant",
          "2s^2+6s+4"], "correct", True),
        (["--type", "assignments", "--expected", "K_P = 9, K_D = 2", "--alias", "Kp=K_P",
          "--alias", "Kd=K_D", "Kp = 9, Kd = 2"], "correct", True),
        (["--type", "choice", "--expected", "b", "--option", "a=stable",
          "--option", "b=unstable", "unstable"], "correct", True),
        (["--type", "yesno", "--expected", "no", "--lang", "pt", "não"], "correct", True),
        (["--type", "table", "--expected", "1, 1; 2, 2; 4; 2", "1, 1; 1, 1; 1; 1"],
         "correct", True),
        (["--type", "table", "--expected", "1, -3; epsilon, 2; -3 - 2/epsilon; 2",
          "--compare", "signs", "1, ε, -2/ε, 2"], "correct", True),
        (["--type", "number", "--expected", "sqrt(2)", "--exact", "1.4142"], "not-exact", False),
        (["--type", "expression", "--expected", "K/(1+K)", "--names", "K", "K/(K+1)"],
         "correct", True),
        (["--type", "list", "--expected", "-1, -2", "-2, -1"], "correct", True),
    ]
    for args, note, correct in cases:
        assert main(["check", *args, "--json"]) == 0, args
        data = json.loads(capsys.readouterr().out)
        assert (data["note"], data["correct"]) == (note, correct), (args, data)


def test_answer_that_looks_like_an_option(capsys):
    assert main(["check", "--type", "complex", "--expected", "-2+3*I", "-2+3j", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["correct"] is True
    assert main(["check", "--type", "complex", "--expected", "-2+3*I", "--json", "--",
                 "-2-3j"]) == 0
    assert json.loads(capsys.readouterr().out)["note"] == "conjugate"


def test_key_self_check(tmp_path, capsys):
    key = _key(tmp_path)
    assert main(["check", "--key", str(key), "--student", "s001", "--question", "ex1.range",
                 "]7,5; +∞[", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["correct"] is True and data["understood"].startswith("Entendi:"), \
        "the key's first language is the default"
    assert main(["check", "--key", str(key), "--student", "s001", "--question", "ex1.range",
                 "--lang", "en", "K > 0", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["note"] == "mistake:positive-coefficients"
    assert data["feedback"] == "Only coefficients."


@pytest.mark.parametrize("args,fragment", [
    (["--student", "s999", "--question", "ex1.range"], "unknown student 's999'"),
    (["--student", "s001", "--question", "ex9"], "has no question 'ex9'"),
    (["--question", "ex1.range"], "needs --student"),
])
def test_key_user_errors(tmp_path, capsys, args, fragment):
    key = _key(tmp_path)
    assert main(["check", "--key", str(key), *args, "K > 1"]) == 2
    err = capsys.readouterr().err
    assert fragment in err and len(err.strip().splitlines()) == 1


def test_key_file_errors(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "exgen-key",\n "version": 1,,}', encoding="utf-8")
    assert main(["check", "--key", str(bad), "--student", "a", "--question", "q", "1"]) == 2
    assert f"{bad}:2:" in capsys.readouterr().err
    other = tmp_path / "other.json"
    other.write_text('{"format": "something"}', encoding="utf-8")
    assert main(["check", "--key", str(other), "--student", "a", "--question", "q", "1"]) == 2
    assert "not an exgen answer key" in capsys.readouterr().err
    v3 = _key(tmp_path, version=3)
    assert main(["check", "--key", str(v3), "--student", "s001", "--question", "ex1.range",
                 "1"]) == 2
    assert "version 3" in capsys.readouterr().err


def test_bad_spec_from_the_command_line(capsys):
    assert main(["check", "--type", "choice", "--expected", "a", "a"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("grader: error: ") and "options" in err


def test_missing_pieces(capsys):
    assert main(["check", "--type", "number", "1"]) == 2
    assert "--expected" in capsys.readouterr().err
    assert main(["check", "--type", "number", "--expected", "1"]) == 2
    assert "ANSWER" in capsys.readouterr().err


def test_grade_is_wired_to_batch(monkeypatch, tmp_path):
    import grader.batch

    seen = {}

    def fake(args):
        seen.update(key=args.key, responses=args.responses, out=args.out, lang=args.lang)
        return 0

    monkeypatch.setattr(grader.batch, "grade_command", fake)
    assert main(["grade", "k.json", "r.csv", "--out", str(tmp_path), "--lang", "pt"]) == 0
    assert seen == {"key": "k.json", "responses": "r.csv", "out": str(tmp_path), "lang": "pt"}


def test_table_in_portuguese_has_the_same_syntax(capsys):
    """issue 11: rows are separated by ';' in both languages, for --expected as for the
    answer."""
    args = ["check", "--type", "table", "--lang", "pt", "--expected",
            "1, K-20; 8, 4*K; (K-40)/2; 4*K", "1, K-20; 8, 4K; (K-40)/2; 4K", "--json"]
    assert main(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert (data["note"], data["correct"]) == ("correct", True), data
    assert main(["check", "--type", "table", "--lang", "pt", "--expected", "1, 1; 2, 2; 4; 2",
                 "1,1;2,2;4;2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["note"] == "unparsable" and "duas leituras" in data["feedback"], data


def test_an_internal_error_is_a_clear_line_not_a_traceback(capsys):
    assert main(["check", "--type", "set", "--expected", "K > 0", "K < sin(oo)"]) == 0
    out = capsys.readouterr()
    assert "Traceback" not in out.out + out.err
