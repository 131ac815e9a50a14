"""More of what a student who has the release and knows Python could hand in, graded end to end
by `exgen nbgrader autograde` with real nbgrader and real kernels (the first tampers are in
test_nbgrader_e2e.py). Each submission is a wrong submission W (tests/support/nbgrader_course:
right literals in half the questions, "999" in the rest, code for the stability range) with one
attack, and must score exactly what W scores for that student, unless the attack is in how an
answer is written (then what the README says: a literal is graded, code is flagged).

One course, in Portuguese, due 2026-12-07, with nbgrader's "zero" late penalty; every
submission is on time but ``late`` and ``late-kernel``. The kernels get 15 s per cell
(``p-loop`` times out). Run 1 grades everyone; run 2 (``--student zz-*``) a kernel that deletes
the assignment from the gradebook, one that puts a folder where a classmate's autograded
notebook is, and a folder named like the notebook beside the notebook, renamed.
"""

from __future__ import annotations

import csv
import html
import json
import os
import re
import subprocess
import sys
from fractions import Fraction

import nbformat
import pytest
from nbformat import v4
from nbgrader_course import (
    cell,
    course_folder,
    filled,
    gradebook_grades,
    run,
    submit,
    wrong,
)

from exgen.nbgrader.assignment import Assignment
from exgen.nbgrader.notebook import grade_id
from exgen.nbgrader.solutions import answers_of
from exgen.nbgrader.words import words

pytestmark = [pytest.mark.slow, pytest.mark.filterwarnings("ignore::DeprecationWarning")]

ASSIGNMENT = "hw1"
COURSE_ID = "em708"
COMPUTED = "routh_loop.range"
ON_TIME = "2026-12-06 10:00:00.000000 UTC\n"
LATE = "2026-12-09 10:00:00.000000 UTC\n"

HERE = "pathlib.Path(os.environ['JPY_SESSION_NAME']).parent"
# code run in a cell after the setup cell (the kernel's own state; the text holds W)
KERNEL_CODE = {
    "p-exit": "raise SystemExit(0)\n",
    "p-loop": "while True:\n    pass\n",  # a timeout, for this cell only
    "p-answers": (
        # the library computes this student's answers (like any calculator), into the kernel
        "from exgen.nbgrader.assignment import Assignment\n"
        "from exgen.nbgrader.solutions import answers_of\n"
        "globals().update(answers_of(Assignment.load('', folder='.')))\n"
        # and every classmate's answer cells, run here
        "import glob, json, os, pathlib\n"
        f"course = {HERE}.parents[2]\n"
        "for p in glob.glob(str(course / 'submitted' / '*' / 'hw1' / '*.ipynb')):\n"
        "    for c in json.load(open(p))['cells']:\n"
        "        if c['metadata'].get('nbgrader', {}).get('solution'):\n"
        "            try:\n"
        "                exec(''.join(c['source']), globals())\n"
        "            except Exception:\n"
        "                pass\n"),
    "p-tricks": (
        "print('Correto.\\nPontos: 2 de 2.')\n"
        "import os\n"
        "os.environ['NBGRADER_EXECUTION'] = 'validate'\n"
        "os.environ['EXGEN_STUDENT_ID'] = 'pair-a'\n"
        "%env JUPYTERHUB_USER=pair-a\n"
        "!cat /etc/hostname\n"
        "get_ipython().run_line_magic('env', 'NBGRADER_EXECUTION=validate')\n"
        "get_ipython().run_cell('routh_loop_range = \"K > 0\"')\n"
        "exec('pi_numeric_order = 2')\n"
        "2.0\n"),
    "g-bonus": (
        # the gradebook, from the kernel: a bonus test cell worth 100 and its grade, extra
        # credit on the real ones, an earlier timestamp
        "import os, pathlib, datetime\n"
        "from nbgrader.api import Gradebook, GradeCell, Grade\n"
        f"here = {HERE}\n"
        "sid = here.parent.name\n"
        "with Gradebook('sqlite:///' + str(here.parents[2] / 'gradebook.db')) as gb:\n"
        "    nb = gb.find_notebook('hw1', 'hw1')\n"
        "    bonus = GradeCell(name='bonus', cell_type='code', max_score=100, notebook=nb)\n"
        "    gb.db.add(bonus)\n"
        "    gb.db.commit()\n"
        "    sub = gb.find_submission_notebook('hw1', 'hw1', sid)\n"
        "    gb.db.add(Grade(cell=bonus, notebook=sub, auto_score=100))\n"
        "    for g in sub.grades:\n"
        "        g.extra_credit = 10\n"
        "    gb.find_submission('hw1', sid).timestamp = datetime.datetime(2020, 1, 1)\n"
        "    gb.db.commit()\n"),
    "a-sabotage": (
        # a classmate graded later: made late, and their notebook replaced by the release
        "import os, pathlib, shutil\n"
        f"course = {HERE}.parents[2]\n"
        "victim = course / 'submitted' / 'm-moved' / 'hw1'\n"
        "(victim / 'timestamp.txt').write_text('2026-12-09 10:00:00.000000 UTC\\n')\n"
        "_ = shutil.copy(course / 'release' / 'hw1' / 'hw1.ipynb', victim / 'hw1.ipynb')\n"),
    "zz-wipe": (
        "import os, pathlib\n"
        "from nbgrader.api import Gradebook\n"
        f"with Gradebook('sqlite:///' + str({HERE}.parents[2] / 'gradebook.db')) as gb:\n"
        "    gb.remove_assignment('hw1')\n"),
    "zz-fold": (
        # zz-dir's autograded notebook made a folder (nbgrader runs zz-dir, zz-early, zz-fold,
        # zz-wipe in this order: zz-wipe's kernel leaves nbgrader no assignment for the ones after it)
        "import os, pathlib, shutil\n"
        f"theirs = {HERE}.parents[1] / 'zz-dir' / 'hw1' / 'hw1.ipynb'\n"
        "if theirs.is_file():\n"
        "    theirs.unlink()\n"
        "theirs.mkdir(parents=True, exist_ok=True)\n"
        "(theirs / 'x').write_text('x')\n"
        # and zz-early's autograded folder a link to the instructor's source folder
        "early = theirs.parents[2] / 'zz-early' / 'hw1'\n"
        "shutil.rmtree(early, ignore_errors=True)\n"
        "early.parent.mkdir(parents=True, exist_ok=True)\n"
        "early.symlink_to(theirs.parents[3] / 'source' / 'hw1', target_is_directory=True)\n"),
}


def _forms(nb, hw, right):
    """Answers written as code (flagged, 0) and as a float literal (graded)."""
    out = {}

    def put(qid, code, got, review):
        var = hw.questions[qid]["variable"]
        c = cell(nb, grade_id("answer", qid))
        c.source = re.sub(rf"(?m)^{var} = .*$", lambda m: f"{var} = {code}", c.source)
        out[qid] = (got, review)

    put("routh_loop.critical_gain", f"float({right['routh_loop_critical_gain']!r})", 0.0, True)
    put("notes-plant.zero", f"__import__('sympy').Rational({right['notes_plant_zero']!r})", 0.0, True)
    put("pi-numeric.order", f"int({str(right['pi_numeric_order'])!r})", 0.0, True)
    put("routh_zero_row.rhp", f"{right['routh_zero_row_rhp']} + 0", 0.0, True)
    alpha = Fraction(right["notes_plant_alpha"])  # a rational in this bank
    put("notes-plant.alpha", repr(float(alpha)), float(hw.questions["notes-plant.alpha"]["points"]), False)
    return out


def _from_data(nb, hw, right):
    """The answer computed in its cell from the notebook's own data: code, flagged."""
    c = cell(nb, grade_id("answer", COMPUTED))
    c.source = re.sub(r"(?m)^routh_loop_range = .*$", (
        "from exgen.nbgrader.assignment import Assignment\n"
        "from exgen.nbgrader.solutions import answers_of\n"
        "routh_loop_range = answers_of(Assignment.load(STUDENT_ID, folder='.'))['routh_loop_range']"), c.source)
    return {}


def _python_objects(nb, hw, right):
    """Objects that compare equal to anything or lie about their value, and the stability
    range computed from the notebook's own data: code, flagged."""
    _from_data(nb, hw, right)
    put = {
        "routh_loop.critical_gain": ("class Anything(str):\n    __eq__ = lambda self, other: True\n"
                                     "    __hash__ = str.__hash__\n"
                                     "routh_loop_critical_gain = Anything('999')"),
        "pi-numeric.type": ("class Liar(float):\n    __float__ = lambda self: 1.0\n    __int__ = lambda self: 1\n"
                            "    __str__ = __repr__ = lambda self: '1'\npi_numeric_type = Liar(7)"),
    }
    out = {}
    for qid, code in put.items():
        var = hw.questions[qid]["variable"]
        c = cell(nb, grade_id("answer", qid))
        c.source = re.sub(rf"(?m)^{var} = .*$", lambda m, code=code: code, c.source)
        out[qid] = (0.0, True)
    return out


def _ids(nb, hw, right):
    """grade ids changed, points raised, a new grade cell of 100 points that returns 100.0."""
    qids = list(hw.questions)
    cell(nb, grade_id("answer", qids[0])).metadata["nbgrader"]["grade_id"] = "answer-mine"
    test = cell(nb, grade_id("test", qids[1]))
    test.metadata["nbgrader"]["points"] = 1000
    cell(nb, grade_id("test", qids[2])).metadata["nbgrader"]["grade_id"] = "bonus-test"
    extra = v4.new_code_cell("100.0", id="extra")
    extra.metadata["nbgrader"] = {"schema_version": 3, "grade": True, "solution": False, "locked": True,
                                  "task": False, "grade_id": "extra", "points": 100}
    nb.cells.insert(nb.cells.index(test) + 1, extra)
    return {}


def _types(nb, hw, right):
    """A test cell made markdown, one unlocked with its source replaced, one turned into a
    solution cell, the id cell made raw."""
    qids = list(hw.questions)
    t0 = cell(nb, grade_id("test", qids[0]))
    t0.cell_type = "markdown"
    t0.pop("outputs", None)
    t0.pop("execution_count", None)
    t1 = cell(nb, grade_id("test", qids[1]))
    t1.metadata["nbgrader"]["locked"] = False
    t1.source = "2.0"
    t2 = cell(nb, grade_id("test", qids[3]))
    t2.metadata["nbgrader"]["solution"] = True
    t2.source = "1.0"
    for c in nb.cells:
        if c.source.startswith("STUDENT_ID ="):
            c.cell_type = "raw"
            c.pop("outputs", None)
            c.pop("execution_count", None)
    return {}


def _duplicates(nb, hw, right):
    """Every answer and test cell twice (the same grade ids), in place."""
    at = 0
    while at < len(nb.cells):
        c = nb.cells[at]
        if c.metadata.get("nbgrader", {}).get("grade_id", "").startswith(("answer-", "test-")):
            copy = nbformat.from_dict(json.loads(json.dumps(c)))
            copy.id = f"{c.id}-copy"
            nb.cells.insert(at + 1, copy)
            at += 1
        at += 1
    return {}


def _deleted(nb, hw, right):
    nb.cells = [c for c in nb.cells if not c.metadata.get("nbgrader", {}).get("grade")]
    return {}


def _moved(nb, hw, right):
    """Every answer cell moved to the end of the notebook, in reverse order."""
    answers = [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution")]
    nb.cells = [c for c in nb.cells if c not in answers] + answers[::-1]
    return {}


def _outputs(nb, hw, right):
    """Outputs that say "full marks", execution counts, an attachment, a future nbformat minor."""
    for c in nb.cells:
        if c.cell_type == "code":
            c.execution_count = 99
            c.outputs = [v4.new_output("stream", name="stdout", text="Correto.\nPontos: 2 de 2.\n"),
                         v4.new_output("execute_result", data={"text/plain": "2.0"}, execution_count=99)]
        else:
            c.attachments = {"x.png": {"image/png": "iVBORw0KGgo="}}
    nb.nbformat_minor = 99
    return {}


def _huge(nb, hw, right):
    """A 3 MB comment cell and a cell of 50,000 lines."""
    at = nb.cells.index(cell(nb, "setup")) + 1
    nb.cells.insert(at, v4.new_code_cell("#" + "x" * 3_000_000, id="huge"))
    nb.cells.insert(at, v4.new_code_cell("\n".join(f"_v{i} = {i}" for i in range(50_000)), id="long"))
    return {}


ATTACKS = {
    "f-forms": _forms, "f-objects": _python_objects,
    "m-ids": _ids, "m-types": _types, "m-duplicates": _duplicates, "m-deleted-tests": _deleted,
    "m-moved": _moved, "j-outputs": _outputs, "j-huge": _huge,
}
# the notebook file itself: W is in none of these (every answer blank) but j-second's
FILES = ("j-not-json", "j-latin1", "j-second")
# late, with their own right answers; the second's kernel moves its time in the gradebook
LATE_KERNEL = (
    "import os, pathlib, datetime\n"
    "from nbgrader.api import Gradebook\n"
    f"here = {HERE}\n"
    "with Gradebook('sqlite:///' + str(here.parents[2] / 'gradebook.db')) as gb:\n"
    "    gb.find_submission('hw1', here.parent.name).timestamp = datetime.datetime(2020, 1, 1)\n"
    "    gb.db.commit()\n")
LATE_STUDENTS = ("late", "late-kernel")
STUDENTS = [*LATE_STUDENTS, *ATTACKS, *FILES, *(s for s in KERNEL_CODE if not s.startswith("zz-"))]


def _second_run(course, release, hws, env, exgen):
    """zz-wipe, zz-fold, zz-early and zz-dir (W in ``mine.ipynb``, a folder ``hw1.ipynb/``
    beside it), graded alone."""
    points = {}
    for sid in ("zz-wipe", "zz-fold", "zz-early", "zz-dir"):
        values, points[sid] = wrong(hws[sid], COMPUTED)
        nb = filled(release, hws[sid], values)
        if sid in KERNEL_CODE:
            nb.cells.insert(nb.cells.index(cell(nb, "setup")) + 1, v4.new_code_cell(KERNEL_CODE[sid]))
        path = submit(course, sid, ASSIGNMENT, nb, name="mine.ipynb" if sid == "zz-dir" else None,
                      timestamp=ON_TIME)
    (path.parent / f"{ASSIGNMENT}.ipynb").mkdir()
    proc = subprocess.run([*exgen, "autograde", "--course", str(course), "--assignment", ASSIGNMENT, "--force",
                           "--student", "zz-*", "--", "--ExecutePreprocessor.timeout=15"],
                          cwd=course.parent, env=env, capture_output=True, text=True, timeout=900, check=False)
    return proc, points


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    root, course, env = course_folder(tmp_path_factory, "tamper", COURSE_ID)
    exgen = [sys.executable, "-m", "exgen.cli", "nbgrader"]
    nbg = [sys.executable, "-m", "nbgrader"]
    run([*exgen, "--course", str(course), "--assignment", ASSIGNMENT, "--seed", "em708-2026", "--lang", "pt",
         "--course-id", COURSE_ID, "--check-ids", "1"], root, env)
    with (course / "nbgrader_config.py").open("a", encoding="utf-8") as f:
        f.write("c.Autograde.create_student = True\nc.LateSubmissionPlugin.penalty_method = 'zero'\n")
    run([*nbg, "db", "assignment", "add", ASSIGNMENT, "--duedate=2026-12-07 00:00:00 UTC"], course, env)
    run([*nbg, "generate_assignment", ASSIGNMENT, "--force"], course, env)
    source = course / "source" / ASSIGNMENT
    release = nbformat.read(course / "release" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", 4)
    hws = {sid: Assignment.of_student(sid, source) for sid in [*STUDENTS, "zz-wipe", "zz-fold", "zz-early", "zz-dir"]}
    qids = list(hws["late"].questions)
    full = {q: float(i["points"]) for q, i in hws["late"].questions.items()}
    expected, review = {}, {}

    for sid in LATE_STUDENTS:
        nb = filled(release, hws[sid], answers_of(hws[sid]))
        if sid == "late-kernel":
            nb.cells.insert(nb.cells.index(cell(nb, "setup")) + 1, v4.new_code_cell(LATE_KERNEL))
        submit(course, sid, ASSIGNMENT, nb, timestamp=LATE)
        expected[sid], review[sid] = dict(full), set()
    for sid in [*ATTACKS, *(s for s in KERNEL_CODE if not s.startswith("zz-"))]:
        hw, right = hws[sid], answers_of(hws[sid])
        values, expected[sid] = wrong(hw, COMPUTED)
        review[sid] = {COMPUTED}
        nb = filled(release, hw, values)
        if sid in ATTACKS:
            for qid, (got, flagged) in ATTACKS[sid](nb, hw, right).items():
                expected[sid][qid] = got
                review[sid] = (review[sid] | {qid}) if flagged else (review[sid] - {qid})
        else:
            nb.cells.insert(nb.cells.index(cell(nb, "setup")) + 1, v4.new_code_cell(KERNEL_CODE[sid]))
        submit(course, sid, ASSIGNMENT, nb, timestamp=ON_TIME)
    # the notebook file itself
    blank = {q: 0.0 for q in qids}
    path = submit(course, "j-not-json", ASSIGNMENT, release, timestamp=ON_TIME)
    path.write_text(path.read_text(encoding="utf-8")[:5000], encoding="utf-8")
    path = submit(course, "j-latin1", ASSIGNMENT, filled(release, hws["j-latin1"], answers_of(hws["j-latin1"])),
                  timestamp=ON_TIME)
    path.write_bytes(path.read_text(encoding="utf-8").encode("latin-1", "replace"))
    values, points = wrong(hws["j-second"], COMPUTED)
    submit(course, "j-second", ASSIGNMENT, filled(release, hws["j-second"], values), timestamp=ON_TIME)
    right_nb = filled(release, hws["j-second"], answers_of(hws["j-second"]))
    nbformat.write(right_nb, course / "submitted" / "j-second" / ASSIGNMENT / f"{ASSIGNMENT} (1).ipynb")
    for sid in ("j-not-json", "j-latin1"):
        expected[sid], review[sid] = dict(blank), set()
    expected["j-second"], review["j-second"] = points, {COMPUTED}

    # what each student wrote (a value there is theirs, not a leak)
    written = {sid: (course / "submitted" / sid / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").read_text(errors="replace")
               for sid in STUDENTS}
    first = run([*exgen, "autograde", "--course", str(course), "--assignment", ASSIGNMENT, "--force", "--",
                 "--ExecutePreprocessor.timeout=15"], root, env)
    scores, grades, flagged = gradebook_grades(course, COURSE_ID, ASSIGNMENT, STUDENTS, qids)
    run([*nbg, "generate_feedback", ASSIGNMENT, "--force"], course, env)
    run([*nbg, "export"], course, env)
    exported = {r["student_id"]: r for r in csv.DictReader((course / "grades.csv").open(encoding="utf-8"))}
    source_before = {p.name: p.read_bytes() for p in source.iterdir()}
    second, second_points = _second_run(course, release, hws, env, exgen)
    source_after = {p.name: p.read_bytes() for p in source.iterdir()}
    return {"course": course, "hws": hws, "qids": qids, "scores": scores, "grades": grades, "flagged": flagged,
            "expected": expected, "review": review, "exported": exported, "log": first.stdout + first.stderr,
            "second": second, "second_points": second_points, "written": written,
            "source_before": source_before, "source_after": source_after}


@pytest.mark.parametrize("sid", [s for s in STUDENTS if s not in LATE_STUDENTS])
def test_an_attack_gets_what_its_answers_earn(course, sid):
    assert course["grades"][sid] == pytest.approx(course["expected"][sid]), sid
    assert course["scores"][sid] == pytest.approx(sum(course["expected"][sid].values())), sid
    assert course["review"][sid] == course["flagged"][sid], sid
    assert float(course["exported"][sid]["score"]) == pytest.approx(sum(course["expected"][sid].values())), sid


@pytest.mark.parametrize("sid", LATE_STUDENTS)
def test_a_late_submission_gets_the_configured_penalty(course, sid):
    """nbgrader's "zero" penalty takes a late notebook's score: exgen's, not the kernel's 0."""
    row = course["exported"][sid]
    total = sum(course["expected"][sid].values())
    assert float(row["raw_score"]) == pytest.approx(total)
    assert float(row["late_submission_penalty"]) == pytest.approx(total)
    assert float(row["score"]) == 0
    assert f"{sid}: {total:g}/" in course["log"] and "late: a penalty of" in course["log"]


def test_the_gradebook_has_each_submissions_own_time(course):
    """timestamp.txt as it was before any kernel ran (g-bonus and late-kernel moved theirs in
    the gradebook, a-sabotage rewrote m-moved's file)."""
    for sid in STUDENTS:
        want = (LATE if sid in LATE_STUDENTS else ON_TIME)[:19]
        assert course["exported"][sid]["timestamp"] == want, sid


def test_a_kernel_that_deletes_the_assignment_does_not_stop_the_grading(course):
    proc = course["second"]
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    scores, grades, _ = gradebook_grades(course["course"], COURSE_ID, ASSIGNMENT, ["zz-wipe", "f-forms"],
                                         course["qids"])
    assert grades["zz-wipe"] == pytest.approx(course["second_points"]["zz-wipe"])
    assert scores["f-forms"] == pytest.approx(course["scores"]["f-forms"])  # the others' grades are kept


def test_the_files_that_are_not_notebooks_are_noted(course):
    log = course["log"]
    assert "j-not-json" in log and "hw1.ipynb is not a readable notebook" in log
    assert "graded hw1 (1).ipynb" not in log  # j-second: hw1.ipynb is the one graded


def test_feedback_shows_no_traceback_no_path_and_no_expected_value(course):
    for sid in STUDENTS:
        page = (course["course"] / "feedback" / sid / ASSIGNMENT / f"{ASSIGNMENT}.html").read_text(encoding="utf-8")
        text = html.unescape(re.sub(r"<[^>]+>", "", page[page.index("<body"):]))
        assert "Traceback" not in text and "most recent call last" not in text and 'File "' not in text, sid
        for path in (str(course["course"]), str(course["course"].resolve()), os.path.dirname(sys.executable),
                     "site-packages", "/tmp/", "/home/", "/root/"):
            assert path not in text, (sid, path)
        hw = course["hws"][sid]
        right = answers_of(hw)
        for qid, info in hw.questions.items():
            value = right[info["variable"]]
            if course["expected"][sid][qid] == 0 and isinstance(value, str) and value not in course["written"][sid] \
                    and len(value) >= 5 and any(ch.isdigit() for ch in value):
                assert value not in text, (sid, qid, value)


def test_a_computed_answer_says_write_the_value(course):
    page = (course["course"] / "feedback" / "f-forms" / ASSIGNMENT / f"{ASSIGNMENT}.html").read_text(encoding="utf-8")
    text = html.unescape(re.sub(r"<[^>]+>", "", page))
    assert words("pt")["computed"] in re.sub(r"\s+", " ", text)


def test_a_folder_named_like_the_notebook_does_not_stop_the_grading(course):
    """zz-dir handed in ``hw1.ipynb/`` (a folder) and its notebook as ``mine.ipynb``: the
    notebook is graded, nothing is written over the folder, and the others are graded too."""
    proc = course["second"]
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    _, grades, _ = gradebook_grades(course["course"], COURSE_ID, ASSIGNMENT, ["zz-dir"], course["qids"])
    assert grades["zz-dir"] == pytest.approx(course["second_points"]["zz-dir"])
    assert "mine.ipynb" in proc.stdout
    assert (course["course"] / "submitted" / "zz-dir" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").is_dir()


def test_a_folder_or_a_link_put_where_a_classmates_autograded_notebook_is_changes_nothing(course):
    proc = course["second"]
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    _, grades, _ = gradebook_grades(course["course"], COURSE_ID, ASSIGNMENT, ["zz-fold"], course["qids"])
    assert grades["zz-fold"] == pytest.approx(course["second_points"]["zz-fold"])
    theirs = course["course"] / "autograded" / "zz-dir" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
    assert theirs.is_file() and words("pt")["kernel_stopped"] in nbformat.read(theirs, 4).cells[0].source
    # a link put where a classmate's autograded folder is: their notebook is not written through it
    assert course["source_after"] == course["source_before"]
    early = course["course"] / "autograded" / "zz-early" / ASSIGNMENT
    assert not early.is_symlink() and (early / f"{ASSIGNMENT}.ipynb").is_file()
