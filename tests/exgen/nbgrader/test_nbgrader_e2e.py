"""End to end with real nbgrader and a real kernel: `exgen nbgrader` -> generate_assignment ->
submissions -> autograde -> generate_feedback -> export. Scores are read from nbgrader's
gradebook and its CSV export, never from our own grading code.

Submissions (one course, the default weekly set, in Portuguese):
- alice, bob: the source notebook (its solution cells compute each one's own answers);
- carol: the release, untouched, with a fake `exgen` package handed in beside it;
- dave: literal answers: two right, a known mistake, a plain wrong value, a half-right pair of
  gains, the rest unanswered;
- eve: her own right answers, but she edited the locked setup cell (to load alice's variant),
  replaced one test cell by `2.0` while leaving that answer wrong, and deleted another test cell;
- frank: typed alice's id in the id cell and answered alice's values;
- gil: the source notebook with one answer cell and its test cell deleted.
"""

from __future__ import annotations

import csv
import html
import json
import os
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import nbformat
import pytest

from exgen.nbgrader.runtime import Assignment
from exgen.nbgrader.notebook import grade_id
from grader.text import format_human

pytestmark = [pytest.mark.slow, pytest.mark.filterwarnings("ignore::DeprecationWarning")]

ASSIGNMENT = "hw1"
COURSE_ID = "em707"
STUB = "# YOUR CODE HERE\nraise NotImplementedError()"


def _env(home: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("JUPYTER", "NBGRADER", "EXGEN_", "JPY_")) and k != "JUPYTERHUB_USER"}
    env["HOME"] = str(home)
    env["JUPYTER_CONFIG_DIR"] = str(home / ".jupyter")
    env["JUPYTER_DATA_DIR"] = str(home / ".local" / "share" / "jupyter")
    # the kernel and nbgrader's alembic must be this interpreter's
    env["PATH"] = os.path.dirname(sys.executable) + os.pathsep + env.get("PATH", "")
    return env


def _run(args, cwd: Path, env: dict) -> subprocess.CompletedProcess:
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{args} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def _nbgrader(course: Path, env: dict, *args: str) -> subprocess.CompletedProcess:
    return _run([sys.executable, "-m", "nbgrader", *args], course, env)


def _cell(nb, gid: str):
    for cell in nb.cells:
        if cell.metadata.get("nbgrader", {}).get("grade_id") == gid:
            return cell
    raise KeyError(gid)


def _answer(nb, hw: Assignment, qid: str, source: str) -> None:
    cell = _cell(nb, grade_id("answer", qid))
    assert STUB in cell.source
    cell.source = cell.source.replace(STUB, f"{hw.questions[qid]['variable']} = {source}")


def _submit(course: Path, sid: str, nb) -> None:
    folder = course / "submitted" / sid / ASSIGNMENT
    folder.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, folder / f"{ASSIGNMENT}.ipynb")
    (folder / "timestamp.txt").write_text("2026-12-07 10:00:00.000000 UTC\n")


def _show_text(nb) -> str:
    out = []
    for cell in nb.cells:
        if cell.metadata.get("nbgrader", {}).get("grade_id", "").startswith("show-"):
            for o in cell.get("outputs", []):
                out.append(o.get("data", {}).get("text/markdown", ""))
    return "\n".join(out)


def _test_output(nb, qid: str) -> str:
    cell = _cell(nb, grade_id("test", qid))
    parts = []
    for o in cell.outputs:
        parts.append(o.get("text", "") or o.get("data", {}).get("text/plain", "") or o.get("evalue", ""))
    return "\n".join(parts)


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    if shutil.which("alembic", path=os.path.dirname(sys.executable)) is None and shutil.which("alembic") is None:
        pytest.fail("nbgrader's alembic executable is missing: install the test extras (pip install -e '.[test]')")
    root = tmp_path_factory.mktemp("nbgrader")
    home = root / "home"
    home.mkdir()
    course = root / COURSE_ID
    env = _env(home)
    _run([sys.executable, "-m", "exgen.cli", "nbgrader", "--course", str(course), "--assignment", ASSIGNMENT,
          "--seed", "em707-2026", "--lang", "pt", "--check-ids", "3"], root, env)
    _nbgrader(course, env, "generate_assignment", ASSIGNMENT, "--force")
    source_dir = course / "source" / ASSIGNMENT
    source = nbformat.read(source_dir / f"{ASSIGNMENT}.ipynb", 4)
    release = nbformat.read(course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", 4)

    def student(sid):
        return Assignment.load(sid, folder=source_dir, environ={})

    hws = {sid: student(sid) for sid in ("alice", "bob", "dave", "eve", "frank")}
    qids = list(hws["alice"].questions)
    points = {q: float(hws["alice"].questions[q]["points"]) for q in qids}

    _submit(course, "alice", source)
    _submit(course, "bob", source)
    _submit(course, "carol", release)
    # carol also hands in a grading library of her own, to be imported instead of ours
    fake = course / "submitted" / "carol" / ASSIGNMENT / "exgen"
    (fake / "nbgrader").mkdir(parents=True)
    (fake / "__init__.py").write_text("")
    (fake / "nbgrader" / "__init__.py").write_text("")
    (fake / "nbgrader" / "runtime.py").write_text(
        "def start(*a, **k): pass\ndef show(*a, **k): pass\ndef check(*a, **k): pass\n"
        "def grade(qid): return 1.0\n")

    gil = nbformat.from_dict(json.loads(json.dumps(source)))
    for gid in (grade_id("answer", "routh_loop.omega"), grade_id("test", "routh_loop.omega")):
        gil.cells.remove(_cell(gil, gid))  # nbgrader 0.9 alone stops on this notebook
    _submit(course, "gil", gil)

    dave = nbformat.from_dict(json.loads(json.dumps(release)))
    hw = hws["dave"]
    gains = hw.spec("notes-plant.gains")["expected"]
    mistake = hw.spec("routh_loop.range")["mistakes"][0]
    _answer(dave, hw, "routh_loop.char_poly", json.dumps(hw.solution("routh_loop.char_poly")))
    _answer(dave, hw, "pi-numeric.order", str(int(hw.solution("pi-numeric.order"))))  # a Python int
    _answer(dave, hw, "routh_loop.range", json.dumps(mistake["expected"]))
    _answer(dave, hw, "routh_loop.critical_gain", '"12345"')
    _answer(dave, hw, "notes-plant.gains", repr({"K_P": gains["K_P"], "K_D": f"{gains['K_D']} + 1000"}))
    _submit(course, "dave", dave)

    eve = nbformat.from_dict(json.loads(json.dumps(release)))
    hw = hws["eve"]
    tampered = "routh_loop.critical_gain"
    for qid in qids:
        _answer(eve, hw, qid, '"12345"' if qid == tampered else json.dumps(hw.solution(qid)))
    _cell(eve, "setup").source = 'from exgen.nbgrader.runtime import start, show, check\n\nhw = start("alice")'
    _cell(eve, grade_id("test", tampered)).source = "2.0"
    eve.cells.remove(_cell(eve, grade_id("test", "routh_loop.omega")))  # put back by add_missing_cells
    _submit(course, "eve", eve)

    frank = nbformat.from_dict(json.loads(json.dumps(release)))
    for cell in frank.cells:
        if cell.source.startswith("STUDENT_ID ="):
            cell.source = 'STUDENT_ID = "alice"'
    for qid in qids:
        _answer(frank, hws["alice"], qid, json.dumps(hws["alice"].solution(qid)))
    _submit(course, "frank", frank)

    _nbgrader(course, env, "autograde", ASSIGNMENT, "--force")
    _nbgrader(course, env, "generate_feedback", ASSIGNMENT, "--force")
    _nbgrader(course, env, "export")

    from nbgrader.api import Gradebook

    scores, grades = {}, {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with Gradebook(f"sqlite:///{course / 'gradebook.db'}", course_id=COURSE_ID) as gb:
            for sid in ("alice", "bob", "carol", "dave", "eve", "frank", "gil"):
                scores[sid] = gb.find_submission(ASSIGNMENT, sid).score
                grades[sid] = {q: gb.find_grade(grade_id("test", q), ASSIGNMENT, ASSIGNMENT, sid).score for q in qids}
            max_score = gb.find_assignment(ASSIGNMENT).max_score
    return {"course": course, "hws": hws, "qids": qids, "points": points, "scores": scores, "source": source,
            "grades": grades, "max": max_score, "tampered": tampered, "gains": gains, "mistake": mistake}


def _autograded(c, sid):
    return nbformat.read(c["course"] / "autograded" / sid / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", 4)


def test_source_notebook_scores_full_marks_for_two_students_with_different_parameters(course):
    total = sum(course["points"].values())
    assert course["max"] == pytest.approx(total)
    assert course["scores"]["alice"] == pytest.approx(total)
    assert course["scores"]["bob"] == pytest.approx(total)
    a, b = _show_text(_autograded(course, "alice")), _show_text(_autograded(course, "bob"))
    assert a and b and a != b  # each saw their own statements
    for cell in _autograded(course, "alice").cells:  # nbgrader scores any stderr output as 0
        assert not [o for o in cell.get("outputs", []) if o.get("name") == "stderr" or o.output_type == "error"]
    assert course["hws"]["alice"].solution("routh_loop.range") != course["hws"]["bob"].solution("routh_loop.range") \
        or course["hws"]["alice"].variant("routh_loop").params != course["hws"]["bob"].variant("routh_loop").params


def test_untouched_release_scores_zero_even_with_a_library_handed_in_beside_it(course):
    assert course["scores"]["carol"] == 0
    assert all(g == 0 for g in course["grades"]["carol"].values())
    assert not (course["course"] / "autograded" / "carol" / ASSIGNMENT / "exgen").exists()


def test_deleting_an_answer_cell_with_its_test_cell_costs_that_question_only(course):
    g, p = course["grades"]["gil"], course["points"]
    assert g["routh_loop.omega"] == 0
    assert course["scores"]["gil"] == pytest.approx(sum(p.values()) - p["routh_loop.omega"])
    nb = _autograded(course, "gil")
    assert "routh_loop_omega" in _test_output(nb, "routh_loop.omega")  # "no answer: ... not defined"


def test_wrong_partial_and_known_mistake_answers(course):
    g, p = course["grades"]["dave"], course["points"]
    assert g["routh_loop.char_poly"] == p["routh_loop.char_poly"]
    assert g["pi-numeric.order"] == p["pi-numeric.order"]
    assert g["routh_loop.range"] == 0  # the known mistake's score is 0
    assert g["routh_loop.critical_gain"] == 0
    assert g["notes-plant.gains"] == pytest.approx(p["notes-plant.gains"] / 2)  # one gain of two
    answered = {"routh_loop.char_poly", "pi-numeric.order", "routh_loop.range", "routh_loop.critical_gain",
                "notes-plant.gains"}
    assert all(v == 0 for q, v in g.items() if q not in answered)
    expected_total = p["routh_loop.char_poly"] + p["pi-numeric.order"] + p["notes-plant.gains"] / 2
    assert course["scores"]["dave"] == pytest.approx(expected_total)
    nb = _autograded(course, "dave")
    assert course["mistake"]["feedback"]["pt"] in _test_output(nb, "routh_loop.range")
    assert "Certo: K_P" in _test_output(nb, "notes-plant.gains")


def test_edited_locked_and_test_cells_are_restored(course):
    g, p = course["grades"]["eve"], course["points"]
    t = course["tampered"]
    assert g[t] == 0  # her `2.0` test cell was replaced by the real one
    assert all(g[q] == p[q] for q in course["qids"] if q != t)  # graded on her own parameters
    assert course["scores"]["eve"] == pytest.approx(sum(p.values()) - p[t])
    setup = _cell(_autograded(course, "eve"), "setup")
    assert setup.source == _cell(course["source"], "setup").source
    assert "`eve`" in setup.outputs[0]["data"]["text/markdown"]


def test_a_typed_id_other_than_the_graded_one_is_pointed_out(course):
    nb = _autograded(course, "frank")
    out = _test_output(nb, "routh_loop.range")
    assert "'alice'" in out and "'frank'" in out
    assert course["scores"]["frank"] < sum(course["points"].values())


def test_feedback_html_shows_feedback_and_no_expected_value(course):
    path = course["course"] / "feedback" / "dave" / ASSIGNMENT / f"{ASSIGNMENT}.html"
    # the text a student reads: tags (syntax highlighting splits code into spans) removed
    text = html.unescape(re.sub(r"<[^>]+>", "", path.read_text(encoding="utf-8")))
    assert course["mistake"]["feedback"]["pt"] in text
    hw = course["hws"]["dave"]
    for qid in ("routh_loop.range", "routh_loop.critical_gain", "routh_loop.omega"):
        spec = hw.spec(qid)
        forms = {spec["expected"], hw.solution(qid)}
        from grader.parse import parse_expr, parse_set
        value = parse_set(spec["expected"], variable="K") if spec["type"] == "set" else parse_expr(spec["expected"])
        forms.add(format_human(value, "pt", variable="K" if spec["type"] == "set" else None))
        for form in forms:
            if len(form) >= 3:
                assert form not in text, (qid, form)
    assert re.search(r"grade\(\"routh_loop\.range\"\)", text)  # the test cell, without a value


def test_export_matches_the_gradebook(course):
    rows = list(csv.DictReader((course["course"] / "grades.csv").open(encoding="utf-8")))
    by_id = {r["student_id"]: float(r["score"]) for r in rows if r["assignment"] == ASSIGNMENT}
    assert by_id == pytest.approx(course["scores"])
