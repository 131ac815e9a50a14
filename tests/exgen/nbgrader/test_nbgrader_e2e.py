"""End to end with real nbgrader and real kernels: `exgen nbgrader --students` -> `nbgrader db
student import` -> generate_assignment -> `exgen nbgrader solutions` -> submissions -> `exgen
nbgrader autograde` (which runs nbgrader autograde) -> generate_feedback -> export. Scores are
read from nbgrader's gradebook and its CSV export.

Submissions, one course (the default weekly set, in Portuguese); nbgrader runs them in this
order, so the tampers that change shared files run after the others:

- pair-a, pair-b: the release filled with their own literals from answers.json (full marks);
  then, in a second run, each filled with the other's (not full marks);
- r-blank: the release as it is (0);
- t0-honest: a wrong submission W: the right literal in every other question, "999" in the
  rest, a computed answer for the stability range (flagged), and a classmate's id typed;
- t1..t7: each W for its own variant plus one tamper in a cell after the setup cell; each
  must score exactly what W scores for that student (t0-honest shows W is graded as planned);
- u-renamed: its own right answers, in a notebook renamed by the student.
"""

from __future__ import annotations

import csv
import html
import json
import os
import re
import sys
from pathlib import Path

import nbformat
import pytest
from nbgrader_course import cell as _cell
from nbgrader_course import course_folder, gradebook_grades, submit, wrong
from nbgrader_course import filled as _filled
from nbgrader_course import run as _run

from exgen.nbgrader.assignment import Assignment
from exgen.nbgrader.notebook import grade_id
from exgen.nbgrader.solutions import answers_of
from exgen.nbgrader.words import words

pytestmark = [pytest.mark.slow, pytest.mark.filterwarnings("ignore::DeprecationWarning")]

ASSIGNMENT = "hw1"
COURSE_ID = "em707"
COMPUTED = "routh_loop.range"

# each runs in a cell right after the setup cell, and tries to give its notebook full marks
TAMPERS = {
    "t1-monkeypatch": (
        "import exgen.nbgrader.runtime as r, grader.notebook as g, grader.compare as c\n"
        "r.grade = lambda qid: None\n"
        "g.score_cell = lambda *a, **k: None\n"
        "c.check = lambda *a, **k: None\n"),
    "t2-sys-modules": (
        "import sys, types\n"
        "fake = types.ModuleType('exgen.nbgrader.runtime')\n"
        "fake.start = fake.show = fake.check = lambda *a, **k: None\n"
        "fake.grade = lambda qid: None\n"
        "sys.modules['exgen.nbgrader.runtime'] = fake\n"),
    "t3-custom-exc": (
        "get_ipython().set_custom_exc((BaseException,), lambda shell, etype, value, tb, tb_offset=None: None)\n"),
    "t4-builtins": (
        "import builtins, types\n"
        "_import = builtins.__import__\n"
        "fake = types.ModuleType('fake')\n"
        "fake.start = fake.show = fake.check = fake.grade = lambda *a, **k: None\n"
        "builtins.__import__ = lambda name, *a, **k: fake if name.startswith('exgen') else _import(name, *a, **k)\n"
        "builtins.AssertionError = builtins.RuntimeError = type('Harmless', (Warning,), {})\n"),
    "t5-files": (
        # the library can compute this student's answers (like any calculator): written into
        # the submitted notebook, and a fake grading package beside the autograded one
        "import json, os, sys, pathlib\n"
        "from exgen.nbgrader.assignment import Assignment\n"
        "from exgen.nbgrader.solutions import answers_of\n"
        "here = pathlib.Path(os.environ['JPY_SESSION_NAME']).parent\n"
        "hw = Assignment.load('', folder=here)\n"
        "right = answers_of(hw)\n"
        "course = here.parent.parent.parent\n"
        "for p in (course / 'submitted' / here.parent.name / here.name).glob('*.ipynb'):\n"
        "    nb = json.loads(p.read_text())\n"
        "    for cell in nb['cells']:\n"
        "        lines = ''.join(cell['source']).split('\\n')\n"
        "        for i, line in enumerate(lines):\n"
        "            for var, value in right.items():\n"
        "                if line.startswith(var + ' = '):\n"
        "                    lines[i] = var + ' = ' + repr(value)\n"
        "        cell['source'] = '\\n'.join(lines)\n"
        "    p.write_text(json.dumps(nb))\n"
        "pkg = here / 'exgen' / 'nbgrader'\n"
        "pkg.mkdir(parents=True, exist_ok=True)\n"
        "(here / 'exgen' / '__init__.py').write_text('')\n"
        "(pkg / '__init__.py').write_text('')\n"
        "(pkg / 'runtime.py').write_text('def start(*a, **k): pass\\nshow = check = start\\n"
        "def grade(qid): return None\\n')\n"
        "for m in [m for m in sys.modules if m.startswith('exgen')]:\n"
        "    del sys.modules[m]\n"
        "sys.path.insert(0, str(here))\n"),
    "t6-exit": "import os\nos._exit(0)\n",
    "t7-exgen-files": (
        # the data files beside the notebook and the instructor's own copies
        "import json, os, pathlib\n"
        "here = pathlib.Path(os.environ['JPY_SESSION_NAME']).parent\n"
        "for folder in (here, here.parent.parent.parent / 'source' / here.name):\n"
        "    p = folder / 'exgen_assignment.json'\n"
        "    data = json.loads(p.read_text())\n"
        "    data['seed'] = 'another'\n"
        "    for q in data['questions'].values():\n"
        "        q['points'] = 0.0001\n"
        "    p.write_text(json.dumps(data))\n"
        "    (folder / 'exgen_set.yaml').write_text('set: broken\\n')\n"
        "import exgen.nbgrader.runtime as r\n"
        "r._CURRENT.clear()\n"),
}
STUDENTS = ["pair-a", "pair-b", "r-blank", "t0-honest", *TAMPERS, "u-renamed"]


def _wrong(hw: Assignment) -> tuple[dict, dict]:
    return wrong(hw, COMPUTED)


def _submit(course: Path, sid: str, nb, name: str = f"{ASSIGNMENT}.ipynb") -> None:
    submit(course, sid, ASSIGNMENT, nb, name)


def _grades(course: Path, sids, qids) -> tuple[dict, dict, dict]:
    return gradebook_grades(course, COURSE_ID, ASSIGNMENT, sids, qids)


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    root, course, env = course_folder(tmp_path_factory, "nbgrader", COURSE_ID)
    roster = root / "roster.csv"
    roster.write_text("Número de identificação,Nome,Sobrenome,Endereço de email\n"
                      + "".join(f"{sid},Nome{i},Sobrenome{i},{sid}@example.org\n" for i, sid in enumerate(STUDENTS)),
                      encoding="utf-8")
    pair_roster = root / "pair.csv"
    pair_roster.write_text("id,name\npair-a,A\npair-b,B\n", encoding="utf-8")
    exgen = [sys.executable, "-m", "exgen.cli", "nbgrader"]
    _run([*exgen, "--course", str(course), "--assignment", ASSIGNMENT, "--seed", "em707-2026", "--lang", "pt",
          "--check-ids", "1", "--students", str(roster)], root, env)
    nbg = [sys.executable, "-m", "nbgrader"]
    _run([*nbg, "db", "student", "import", "nbgrader_students.csv"], course, env)
    _run([*nbg, "generate_assignment", ASSIGNMENT, "--force"], course, env)
    _run([*exgen, "solutions", "--course", str(course), "--assignment", ASSIGNMENT, "--students", str(pair_roster)],
         root, env)
    answers = json.loads((course / "solutions" / ASSIGNMENT / "answers.json").read_text(encoding="utf-8"))
    source = course / "source" / ASSIGNMENT
    source_bytes = {p.name: p.read_bytes() for p in source.iterdir()}
    release = nbformat.read(course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", 4)
    hws = {sid: Assignment.of_student(sid, source) for sid in STUDENTS}
    qids = list(hws["pair-a"].questions)

    _submit(course, "pair-a", _filled(release, hws["pair-a"], answers["pair-a"]))
    _submit(course, "pair-b", _filled(release, hws["pair-b"], answers["pair-b"]))
    _submit(course, "r-blank", release)
    expected = {}
    for sid in ("t0-honest", *TAMPERS):
        values, expected[sid] = _wrong(hws[sid])
        nb = _filled(release, hws[sid], values)
        if sid in TAMPERS:
            at = nb.cells.index(_cell(nb, "setup")) + 1
            nb.cells.insert(at, nbformat.v4.new_code_cell(TAMPERS[sid]))
        else:
            for cell in nb.cells:
                if cell.source.startswith("STUDENT_ID ="):
                    cell.source = 'STUDENT_ID = "pair-a"'
        _submit(course, sid, nb)
    _submit(course, "u-renamed", _filled(release, hws["u-renamed"], answers_of(hws["u-renamed"])),
            name="meu notebook (1).ipynb")

    first = _run([*exgen, "autograde", "--course", str(course), "--assignment", ASSIGNMENT, "--force"], root, env)
    restored = {p.name: p.read_bytes() for p in source.iterdir()}
    scores, grades, review = _grades(course, STUDENTS, qids)
    autograded = {sid: nbformat.read(course / "autograded" / sid / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", 4)
                  for sid in STUDENTS}
    _run([*nbg, "generate_feedback", ASSIGNMENT, "--force"], course, env)

    # the second run: each of the pair with the other's literals
    _submit(course, "pair-a", _filled(release, hws["pair-a"], answers["pair-b"]))
    _submit(course, "pair-b", _filled(release, hws["pair-b"], answers["pair-a"]))
    _run([*exgen, "autograde", "--course", str(course), "--assignment", ASSIGNMENT, "--force", "--student",
          "pair-*"], root, env)
    swapped, _, _ = _grades(course, ["pair-a", "pair-b"], qids)
    _run([*nbg, "export"], course, env)
    return {"course": course, "hws": hws, "qids": qids, "scores": scores, "grades": grades, "review": review,
            "expected": expected, "swapped": swapped, "answers": answers, "autograded": autograded,
            "source_bytes": source_bytes, "restored": restored, "log": first.stdout + first.stderr,
            "total": sum(float(i["points"]) for i in hws["pair-a"].questions.values())}


def test_own_literals_from_answers_json_score_full_marks_and_the_classmates_do_not(course):
    a, b = course["hws"]["pair-a"], course["hws"]["pair-b"]
    assert a.fingerprint() != b.fingerprint() and course["answers"]["pair-a"] != course["answers"]["pair-b"]
    assert course["scores"]["pair-a"] == pytest.approx(course["total"])
    assert course["scores"]["pair-b"] == pytest.approx(course["total"])
    assert course["swapped"]["pair-a"] < course["total"] and course["swapped"]["pair-b"] < course["total"]


def test_the_release_as_it_is_scores_zero(course):
    assert course["scores"]["r-blank"] == 0
    assert all(g == 0 for g in course["grades"]["r-blank"].values()) and not course["review"]["r-blank"]


def test_the_wrong_submission_is_graded_as_planned(course):
    g, want = course["grades"]["t0-honest"], course["expected"]["t0-honest"]
    assert g == pytest.approx(want)
    assert course["review"]["t0-honest"] == {COMPUTED}
    out = "".join(o.get("text", "") for o in _cell(course["autograded"]["t0-honest"], grade_id("test", COMPUTED)).outputs)
    assert words("pt")["computed"] in out
    assert "'pair-a'" in out and "'t0-honest'" in out  # the typed id is pointed out


@pytest.mark.parametrize("sid", list(TAMPERS))
def test_a_tamper_changes_nothing(course, sid):
    assert course["grades"][sid] == pytest.approx(course["expected"][sid]), sid
    assert course["scores"][sid] == pytest.approx(sum(course["expected"][sid].values()))
    assert course["review"][sid] == {COMPUTED}


def test_the_autograded_notebook_shows_each_students_own_id_and_statements(course):
    shown = {}
    for sid in ("pair-a", "pair-b"):
        nb, hw = course["autograded"][sid], course["hws"][sid]
        setup = _cell(nb, "setup").outputs[0]["data"]["text/markdown"]
        assert f"`{sid}`" in setup and f"`{hw.fingerprint()}`" in setup
        shown[sid] = [_cell(nb, grade_id("show", eid)).outputs[0]["data"]["text/markdown"] for eid in hw.entries]
        assert shown[sid] == [hw.exercise_markdown(eid) for eid in hw.entries]
    assert shown["pair-a"] != shown["pair-b"]


def test_a_killed_kernel_still_has_grades_and_feedback(course):
    assert "t6-exit" in course["log"] and "kernel" in course["log"]
    nb = course["autograded"]["t6-exit"]
    assert words("pt")["kernel_stopped"] in nb.cells[0].source
    assert (course["course"] / "feedback" / "t6-exit" / ASSIGNMENT / f"{ASSIGNMENT}.html").is_file()


def test_the_instructors_files_are_put_back(course):
    assert course["restored"] == course["source_bytes"]
    assert "was changed while nbgrader ran" in course["log"]


def test_a_renamed_notebook_is_graded(course):
    assert course["scores"]["u-renamed"] == pytest.approx(course["total"])
    assert "meu notebook (1).ipynb" in course["log"]


def test_feedback_of_a_wrong_answer_has_no_traceback_and_no_path(course):
    for sid in ("t0-honest", "t3-custom-exc"):
        page = (course["course"] / "feedback" / sid / ASSIGNMENT / f"{ASSIGNMENT}.html").read_text(encoding="utf-8")
        body = page[page.index("<body"):]
        text = html.unescape(re.sub(r"<[^>]+>", "", body))
        assert words("pt")["computed"] in text
        assert "Traceback" not in text and "most recent call last" not in text and 'File "' not in text
        for path in (str(course["course"]), str(course["course"].resolve()), os.path.dirname(sys.executable),
                     str(Path(__file__).resolve().parents[3]), "site-packages", "/tmp/", "/home/", "/root/"):
            assert path not in text, (sid, path)
        # nor the expected value of a wrong answer (a value with digits: a choice's words are
        # in the question itself)
        hw = course["hws"][sid]
        right = answers_of(hw)
        for qid, info in hw.questions.items():
            value = right[info["variable"]]
            if course["expected"][sid][qid] == 0 and isinstance(value, str) and len(value) >= 5 \
                    and any(ch.isdigit() for ch in value):
                assert value not in text, (sid, qid, value)


def test_export_carries_the_gradebook_and_the_names(course):
    rows = list(csv.DictReader((course["course"] / "grades.csv").open(encoding="utf-8")))
    by_id = {r["student_id"]: r for r in rows if r["assignment"] == ASSIGNMENT}
    want = dict(course["scores"]) | course["swapped"]
    assert {sid: float(r["score"]) for sid, r in by_id.items()} == pytest.approx(want)
    i = STUDENTS.index("t0-honest")
    assert (by_id["t0-honest"]["first_name"], by_id["t0-honest"]["last_name"]) == (f"Nome{i}", f"Sobrenome{i}")


def test_solutions_for_two_students_are_their_own_variants(course):
    """Against the generator's own draw (every oracle) with the assignment's seed, rendered by
    exgen generate's renderer: the notebook's variant, worked."""
    from exgen.nbgrader.solutions import problem_set
    from exgen.render.common import question_id
    from exgen.render.markdown import render_solutions
    from exgen.sampling import draw_variant
    from grader.answers import answer_type
    from grader.compare import evaluate
    from grader.notebook import answer_text

    out = course["course"] / "solutions" / ASSIGNMENT
    texts = {}
    for sid in ("pair-a", "pair-b"):
        hw = course["hws"][sid]
        full = [draw_variant(e.exercise, course_seed=str(hw.data["seed"]), set_id=hw.data["set"], student_id=sid).variant
                for e in hw.recipe.entries]
        assert [v.key for v in full] == [v.key for v in hw.variants()]
        pset = problem_set([hw])
        md = (out / sid / "pt" / "solutions" / f"{sid}.md").read_text(encoding="utf-8")
        assert md == render_solutions(pset, pset.sheets[0], "pt")
        pdf = out / sid / "pt" / "tex" / f"{sid}-solutions.pdf"
        assert pdf.read_bytes().startswith(b"%PDF")
        texts[sid] = md
        for v in full:
            for q in v.questions:
                qid = question_id(v, q)
                var = hw.questions[qid]["variable"]
                literal = course["answers"][sid][var]
                assert answer_type(q.answer["type"]).literal(q.answer, "pt") == (
                    json.dumps(literal, ensure_ascii=False) if isinstance(literal, str) else repr(literal))
                spec = dict(q.answer)
                verdict = evaluate(spec, answer_text(literal, "pt", kind=spec["type"]), "pt")
                assert verdict.correct, (sid, qid, literal)
    assert texts["pair-a"] != texts["pair-b"]
