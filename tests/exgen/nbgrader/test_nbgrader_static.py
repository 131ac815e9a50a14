"""The grading `exgen nbgrader autograde` does before any kernel runs (answers read with ast from
the notebook's text), the id format learned from a roster, what the kernel runtime exposes, and
`exgen nbgrader solutions` (without nbgrader's own commands: those are in test_nbgrader_e2e.py)."""

from __future__ import annotations

import csv
import io
import json
import re

import pytest

from exgen.nbgrader.assignment import Assignment
from exgen.nbgrader.autograde import grade_notebook
from exgen.nbgrader.idformat import learn
from exgen.nbgrader.notebook import grade_id
from exgen.nbgrader.reading import read_answers
from exgen.nbgrader.runtime import AUTOGRADE_TIMEOUT
from exgen.nbgrader.solutions import answers_of
from exgen.nbgrader.words import words

STUB = "# YOUR CODE HERE\nraise NotImplementedError()"


def _nb(*sources: str) -> dict:
    return {"cells": [{"cell_type": "code", "source": s, "metadata": {}} for s in sources]}


def test_literals_are_read_and_nothing_runs():
    nb = _nb('a = "K > 55/4"', "b = 16\nc = -2.5", "d = {'K_P': 9, 'K_D': 2}", "e = [1, (2, 3)]", "%time f = 1\ng = True")
    r = read_answers(nb, ["a", "b", "c", "d", "e", "g"])
    assert {k: v.value for k, v in r.items()} == {"a": "K > 55/4", "b": 16, "c": -2.5, "d": {"K_P": 9, "K_D": 2},
                                                 "e": [1, (2, 3)], "g": True}
    assert all(v.status == "value" for v in r.values())


@pytest.mark.parametrize("source, status", [
    (STUB, "blank"),
    ("x = ...  # placeholder", "blank"),
    ("x = None", "blank"),
    ("", "blank"),
    ("x = 55/4", "computed"),
    ("x = str(55/4)", "computed"),
    ("x = __import__('os').getpid()", "computed"),
    ("x = y", "computed"),
    ("x += 1", "unreadable"),
    ("x, y = 1, 2", "unreadable"),
    ("for x in range(3): pass", "unreadable"),
    ("def x(): return 1", "unreadable"),
    ("import x", "unreadable"),
    ("x = (1", "unreadable"),
    ("del x", "unreadable"),
])
def test_what_is_not_a_literal_is_not_guessed(source, status):
    assert read_answers(_nb(source), ["x"])["x"].status == status


def test_the_last_top_level_assignment_wins_and_nested_code_is_not_read():
    nb = _nb('x = "1"', 'x = "2"\nif True:\n    x = "3"', "def f():\n    x = 4")
    assert read_answers(nb, ["x"])["x"].value == "2"
    assert read_answers(_nb('x = "1"', "x = 5/2"), ["x"])["x"].status == "computed"
    assert read_answers(_nb("x = 5/2", 'x = "1"'), ["x"])["x"].value == "1"


def test_hostile_notebook_shapes_read_as_blank():
    for nb in ({}, {"cells": "x"}, {"cells": [1, None, {"cell_type": "code", "source": 7}]}, None):
        assert read_answers(nb, ["x"])["x"].status == "blank"
    nb = _nb("x = " + "(" * 5000 + "1" + ")" * 5000)
    assert read_answers(nb, ["x"])["x"].status in ("unreadable", "computed", "value")


@pytest.mark.parametrize("ids, good, bad", [
    (["s001", "s002", "s120"], ["s999"], ["s1", "s0001", "x001", "alice"]),
    (["202301234", "202309999"], ["202300000"], ["20230123", "s00000000"]),
    (["RA123", "RA456"], ["RA000"], ["ra123", "RB123"]),
    (["ana", "bruno", "carla"], ["zeca"], ["Ana1", "a"]),
])
def test_the_roster_id_format(ids, good, bad):
    fmt = learn(ids)
    assert all(fmt.matches(i) for i in ids + good + [fmt.example])
    assert not any(fmt.matches(i) for i in bad)
    assert fmt.example not in ids
    for sid in ids:  # the shape never spells an id
        assert sid not in fmt.pattern


def test_the_kernel_runtime_returns_no_expected_answer():
    from exgen.nbgrader import runtime

    assert sorted(runtime.__all__) == ["check", "grade", "show", "start"]
    assert not hasattr(runtime, "solution") and not hasattr(runtime, "expected_text")
    with pytest.raises(ImportError):
        from exgen.nbgrader.runtime import solution  # noqa: F401


def test_students_csv_for_nbgrader_db_student_import(course):
    rows = list(csv.DictReader(io.StringIO((course / "nbgrader_students.csv").read_text())))
    assert rows[0] == {"id": "s001", "first_name": "Ana Maria", "last_name": "Silva", "email": "ana@example.org"}
    assert [r["id"] for r in rows] == ["s001", "s002", "s003"]
    data = (course / "source" / "week01" / "exgen_assignment.json").read_text()
    assert json.loads(data)["id_format"]["pattern"] == r"s\d{3}"
    for sid in ("s001", "s002", "s003"):  # the release carries the shape, no id
        assert sid not in data


def test_the_header_shows_id_fingerprint_and_warns_on_another_shape(course):
    folder = course / "source" / "week01"
    good = Assignment.load("s002", folder=folder, environ={})
    bad = Assignment.load("S02", folder=folder, environ={})
    warning = words(good.lang)["id_format"].split("`")[0]
    assert "`s002`" in good.header_markdown() and f"`{good.fingerprint()}`" in good.header_markdown()
    assert warning not in good.header_markdown()
    assert "`S02`" in bad.header_markdown() and warning in bad.header_markdown() and "`s123`" in bad.header_markdown()


def _release(folder, name):
    """The source notebook with each solution region replaced by nbgrader's stub (as
    `nbgrader generate_assignment` does), as a dict."""
    nb = json.loads((folder / f"{name}.ipynb").read_text())
    for cell in nb["cells"]:
        text = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        cell["source"] = re.sub(r"### BEGIN SOLUTION.*?### END SOLUTION", STUB, text, flags=re.DOTALL)
    return nb


def _fill(nb, hw, values: dict) -> dict:
    nb = json.loads(json.dumps(nb))
    for qid, info in hw.questions.items():
        for cell in nb["cells"]:
            if cell["metadata"].get("nbgrader", {}).get("grade_id") == grade_id("answer", qid) and info["variable"] in values:
                cell["source"] = cell["source"].replace(STUB, f"{info['variable']} = {values[info['variable']]!r}")
    return nb


def test_static_grades_blank_own_and_computed(course):
    folder = course / "source" / "week01"
    release = _release(folder, "week01")
    a = Assignment.of_student("s001", folder)
    answers = answers_of(a)
    total = sum(float(i["points"]) for i in a.questions.values())

    def score(hw, nb):
        return grade_notebook(hw, nb, hw.lang, AUTOGRADE_TIMEOUT)

    assert sum(q.got for q in score(a, release)) == 0 and not any(q.review for q in score(a, release))
    assert sum(q.got for q in score(a, _fill(release, a, answers))) == pytest.approx(total)
    # a computed answer: not graded, flagged for the instructor, told to write the value
    var = a.questions["routh_loop.range"]["variable"]
    nb = _fill(release, a, answers)
    for cell in nb["cells"]:
        cell["source"] = re.sub(rf"^{var} = .*$", f"{var} = 'K > ' + str(1)", cell["source"], flags=re.MULTILINE)
    graded = {q.qid: q for q in score(a, nb)}
    assert graded["routh_loop.range"].got == 0 and graded["routh_loop.range"].review
    assert words(a.lang)["computed"] in graded["routh_loop.range"].lines
    assert not any(q.review for qid, q in graded.items() if qid != "routh_loop.range")


def test_a_failing_test_cell_is_one_line_without_a_path(tmp_path, monkeypatch):
    from exgen.nbgrader import runtime
    from grader.notebook import NoCredit

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    monkeypatch.setattr(runtime, "_CURRENT", {})
    with pytest.raises(NoCredit) as failed:
        runtime.grade("routh_loop.range")
    lines = failed.value._render_traceback_()  # what IPython shows instead of a traceback
    assert len(lines) == 1 and "exgen_assignment.json" in lines[0] and str(tmp_path) not in lines[0]
