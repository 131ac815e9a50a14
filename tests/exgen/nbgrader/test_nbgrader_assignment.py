"""`exgen nbgrader` and exgen.nbgrader.runtime without nbgrader's own commands (those are in
test_nbgrader_e2e.py): the files written, their determinism, the notebook's cells, the
runtime's draws and answers, and the one-line errors."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from exgen.cli import main
from exgen.nbgrader import assignment as nbassignment
from exgen.nbgrader import interface as nbinterface
from exgen.nbgrader.assignment import Assignment
from exgen.nbgrader.command import assignment_seed
from exgen.nbgrader.solutions import answer_value
from exgen.render.common import question_id
from exgen.sampling import draw_variant
from grader.compare import evaluate
from grader.notebook import answer_text


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_writes_config_notebook_and_data_files(course):
    names = set(_files(course))
    assert {"nbgrader_config.py", "source/week01/week01.ipynb", "source/week01/exgen_assignment.json",
            "source/week01/exgen_set.yaml"} <= names
    assert any(n.startswith("source/week01/exgen_bank_") for n in names)
    config = (course / "nbgrader_config.py").read_text()
    for needle in ("course_id = 'em707'", "ExecutePreprocessor.timeout", "add_missing_cells = True",
                   "IgnorePattern.enabled = True", "IgnorePattern.pattern"):
        assert needle in config
    compile(config, "nbgrader_config.py", "exec")


def test_same_arguments_same_bytes_and_config_kept(course_args, course, tmp_path):
    assert main(["nbgrader", "--course", str(tmp_path / "c2"), *course_args]) == 0
    assert _files(tmp_path / "c2") == _files(course)
    (tmp_path / "c2" / "nbgrader_config.py").write_text("c = get_config()  # mine\n")
    assert main(["nbgrader", "--course", str(tmp_path / "c2"), *course_args[:2], "--seed", "other", *course_args[4:]]) == 0
    assert (tmp_path / "c2" / "nbgrader_config.py").read_text() == "c = get_config()  # mine\n"
    data = json.loads((tmp_path / "c2" / "source" / "week01" / "exgen_assignment.json").read_text())
    assert data["seed"] == assignment_seed("other", "week01")


def test_notebook_cells_follow_the_nbgrader_schema(course):
    from nbgrader.nbgraderformat import MetadataValidator

    nb = nbformat.read(course / "source" / "week01" / "week01.ipynb", 4)
    MetadataValidator().validate_nb(nb)
    assert nb.metadata.kernelspec.name == "python3"
    data = json.loads((course / "source" / "week01" / "exgen_assignment.json").read_text())
    meta = [c.metadata.get("nbgrader", {}) for c in nb.cells]
    tests = [(c, m) for c, m in zip(nb.cells, meta) if m.get("grade")]
    answers = [(c, m) for c, m in zip(nb.cells, meta) if m.get("solution")]
    assert len(tests) == len(answers) == len(data["questions"]) == 30
    graded = []
    for cell, m in tests:
        # a test cell names its question and nothing else: no value, no notebook variable
        found = re.fullmatch(r'from exgen\.nbgrader\.runtime import grade\n\ngrade\("([A-Za-z0-9_.-]+)"\)', cell.source)
        assert found, cell.source
        qid = found.group(1)
        graded.append(qid)
        assert m["locked"] and m["points"] == data["questions"][qid]["points"]
    assert sorted(graded) == sorted(data["questions"])
    for cell, m in answers:
        assert "### BEGIN SOLUTION" in cell.source and "### END SOLUTION" in cell.source and not m["locked"]
    setup = next(c for c, m in zip(nb.cells, meta) if m.get("grade_id") == "setup")
    assert meta[nb.cells.index(setup)]["locked"] and "start(" in setup.source
    assert any(c.source.startswith("STUDENT_ID =") and "nbgrader" not in c.metadata for c in nb.cells)


@pytest.mark.parametrize("lang", ["pt", "en"])
def test_the_right_literal_of_answers_json_grades_right_for_any_student(course, lang, tmp_path):
    folder = course / "source" / "week01"
    data = json.loads((folder / nbinterface.DATA_FILE).read_text())
    data["lang"] = lang
    for f in folder.iterdir():
        (tmp_path / f.name).write_bytes(f.read_bytes())
    (tmp_path / nbinterface.DATA_FILE).write_text(json.dumps(data))
    for i in range(15):
        hw = Assignment.load(f"student-{lang}-{i}", folder=tmp_path, environ={})
        for qid in hw.questions:
            spec = hw.answer_spec(qid)
            value = answer_value(hw, qid)
            v = evaluate(spec, answer_text(value, lang, kind=spec["type"]), lang)
            assert v.correct and v.score == 1, (hw.student_id, qid, value, v)


def test_kernel_draw_is_the_generators_first_draw(course):
    folder = course / "source" / "week01"
    for sid in ("ana", "bruno", "carla"):
        hw = Assignment.load(sid, folder=folder, environ={})
        for entry in hw.recipe.entries:
            full = draw_variant(entry.exercise, course_seed=assignment_seed("s3cret", "week01"), set_id=hw.recipe.id,
                                student_id=sid)
            mine = hw.variant(entry.exercise.spec.id)
            assert mine.key == full.key and mine.questions == full.variant.questions
            for q in full.variant.questions:
                assert hw.answer_spec(question_id(full.variant, q))["expected"] == q.answer["expected"]


def test_grading_in_a_kernel_never_imports_python_control(course):
    folder = course / "source" / "week01"
    right = answer_value(Assignment.of_student("zoe", folder), "routh_loop.range")
    code = (
        "import sys\n"
        "from exgen.nbgrader.runtime import start, grade\n"
        "start('zoe')\n"
        f"routh_loop_range = {right!r}\n"
        "assert grade('routh_loop.range') == 2.0\n"
        "print(sorted(m for m in ('control', 'matplotlib', 'scipy.signal') if m in sys.modules))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], cwd=folder, capture_output=True, text=True, check=False,
                          env={"PATH": "/usr/bin:/bin", "HOME": str(folder), "PYTHONPATH": ":".join(sys.path)})
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1] == "[]"


def test_show_renders_the_students_own_statement(course):
    hw = Assignment.load("ana", folder=course / "source" / "week01", environ={})
    other = Assignment.load("bruno", folder=course / "source" / "week01", environ={})
    text = hw.exercise_markdown("routh_loop")
    assert text.startswith("## 1. ") and "`routh_loop_range`" in text and "(b)" in text
    assert text != other.exercise_markdown("routh_loop")
    assert "`ana`" in hw.header_markdown() and f"`{hw.fingerprint()}`" in hw.header_markdown()
    assert hw.fingerprint() != other.fingerprint()


def test_statement_figures_are_drawn_as_png(course, monkeypatch):
    from dataclasses import replace

    from exgen.model.variant import Figure

    hw = Assignment.load("ana", folder=course / "source" / "week01", environ={})
    v = hw.variant("routh_loop")
    fig = Figure(name="pz", kind="pole-zero", data={"poles": [[-1.0, 2.0], [-1.0, -2.0]], "zeros": [[-3.0, 0.0]]},
                 caption={"pt": "polos", "en": "poles"})
    hw._variants["routh_loop"] = replace(v, figures=(fig,), steps=())
    pngs = hw.statement_figures_png("routh_loop")
    assert len(pngs) == 1 and pngs[0].startswith(b"\x89PNG")


@pytest.mark.parametrize("args, message", [
    (["--course", "{tmp}/c", "--assignment", "week 1"], "--assignment"),
    (["--course", "{tmp}/c", "--assignment", "w1", "--lang", "fr"], "invalid choice"),
    (["--course", "{tmp}/c", "--assignment", "w1", "{tmp}/nope.yaml"], "nope.yaml"),
    (["--course", "{tmp}/file", "--assignment", "w1"], "not a folder"),
    (["--assignment", "w1"], "--course"),
    (["--course", "{tmp}/withfile", "--assignment", "w1"], "not a folder"),
    (["--course", "{tmp}/c", "--assignment", "w" * 41], "--assignment"),
])
def test_bad_input_is_one_line_and_exit_2(args, message, tmp_path):
    (tmp_path / "file").write_text("x")
    (tmp_path / "withfile" / "source").mkdir(parents=True)
    (tmp_path / "withfile" / "source" / "w1").write_text("x")  # the assignment's folder is a file
    argv = [a.replace("{tmp}", str(tmp_path)) for a in args]
    proc = subprocess.run([sys.executable, "-m", "exgen.cli", "nbgrader", *argv], capture_output=True, text=True,
                          check=False)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in proc.stderr
    assert not (tmp_path / "c").exists()
    assert not (tmp_path / "withfile" / "nbgrader_config.py").exists()


def test_runtime_without_data_file_or_id_says_what_to_do(tmp_path, course):
    with pytest.raises(nbassignment.AssignmentError, match="exgen_assignment.json"):
        Assignment.load("ana", folder=tmp_path, environ={})
    from grader.notebook import IdentityError

    with pytest.raises(IdentityError, match="STUDENT_ID"):
        Assignment.load("", folder=course / "source" / "week01", environ={})


def test_a_failed_verification_leaves_the_course_as_it_was(course_args, tmp_path, monkeypatch):
    from exgen.model.errors import UserError
    from exgen.nbgrader import command as assignment

    def fail(*args, **kwargs):
        raise UserError("question x: the solution cell's answer does not grade as right")

    monkeypatch.setattr(assignment, "verify", fail)
    assert main(["nbgrader", "--course", str(tmp_path / "c"), *course_args]) == 2
    leftovers = [p for p in (tmp_path / "c").rglob("*") if p.is_file()] if (tmp_path / "c").exists() else []
    assert leftovers == []


def test_banks_beside_the_notebook_hold_only_the_exercises_used(course):
    import yaml

    folder = course / "source" / "week01"
    used = {e["exercise"] for e in yaml.safe_load((folder / "exgen_set.yaml").read_text())["exercises"]}
    kept = set()
    for bank in folder.glob("exgen_bank_*.yaml"):
        kept |= {e["id"] for e in yaml.safe_load(bank.read_text())["exercises"]}
    assert kept == used and len(used) == 6


def test_banks_instead_of_a_set(tmp_path):
    from exgen.bank import default_banks_dir

    banks = [str(default_banks_dir() / "pd.yaml"), str(default_banks_dir() / "disturbance.yaml")]
    assert main(["nbgrader", *banks, "--course", str(tmp_path / "c"), "--assignment", "mix", "--seed", "1",
                 "--check-ids", "1"]) == 0
    folder = tmp_path / "c" / "source" / "mix"
    data = json.loads((folder / nbinterface.DATA_FILE).read_text())
    assert data["set"] == "pd+disturbance"  # the generator's set id, which seeds the draws
    hw = Assignment.load("ana", folder=folder, environ={})
    entry = hw.recipe.entries[0]
    full = draw_variant(entry.exercise, course_seed=assignment_seed("1", "mix"), set_id="pd+disturbance",
                        student_id="ana")
    assert hw.variant(entry.exercise.spec.id).key == full.key


def test_the_release_carries_a_derived_seed_never_the_course_seed(course):
    folder = course / "source" / "week01"
    data = json.loads((folder / nbinterface.DATA_FILE).read_text())
    assert data["seed"] == assignment_seed("s3cret", "week01") != "s3cret"
    for f in folder.iterdir():
        assert b"s3cret" not in f.read_bytes(), f.name
    assert assignment_seed("s3cret", "week02") != data["seed"]  # each assignment its own


def test_an_empty_seed_is_no_seed(tmp_path, capsys):
    assert main(["nbgrader", "--course", str(tmp_path / "c"), "--assignment", "w1", "--seed", "",
                 "--check-ids", "1"]) == 0
    assert "no course seed given" in capsys.readouterr().err


def test_an_existing_config_is_kept_and_missing_settings_are_named(course_args, tmp_path, capsys):
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "nbgrader_config.py").write_text("c = get_config()\nc.CourseDirectory.course_id = 'x'\n")
    assert main(["nbgrader", "--course", str(tmp_path / "c"), *course_args]) == 0
    err = capsys.readouterr().err
    for setting in ("add_missing_cells", "IgnorePattern.enabled", "CourseDirectory.ignore", "sanitize_preprocessors"):
        assert setting in err
    assert (tmp_path / "c" / "nbgrader_config.py").read_text().endswith("course_id = 'x'\n")


def test_long_ids_stay_unique_and_within_nbformat(course):
    from exgen.nbgrader.notebook import MAX_ID, grade_id

    a = grade_id("answer", "an-exercise-with-a-very-long-name-indeed-and-more." + "q" * 30)
    b = grade_id("answer", "an-exercise-with-a-very-long-name-indeed-and-more." + "q" * 31)
    assert len(a) <= MAX_ID and len(b) <= MAX_ID and a != b
    assert re.fullmatch(r"[A-Za-z0-9_-]+", a)
