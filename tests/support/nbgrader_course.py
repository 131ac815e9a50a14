"""Helpers of the end-to-end tests with real nbgrader (tests/exgen/nbgrader): an isolated
environment, submissions made from the release, and the scores read from the gradebook.

    root, course, env = course_folder(tmp_path_factory, "t", "em707")   # an isolated home
    run([...], cwd, env)                            # a command that must succeed
    nb = filled(release, hw, {"order": 2})          # answers in the answer cells ("=code" is code)
    submit(course, "s001", "hw1", nb)               # submitted/s001/hw1/hw1.ipynb + timestamp
    scores, grades, review = gradebook_grades(course, "em707", "hw1", sids, qids)
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import nbformat
import pytest

from exgen.nbgrader.notebook import grade_id
from exgen.nbgrader.solutions import answers_of

STUB = "# YOUR CODE HERE\nraise NotImplementedError()"  # nbgrader's stub in the release
TIMESTAMP = "2026-12-07 10:00:00.000000 UTC\n"


def isolated_env(home: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("JUPYTER", "NBGRADER", "EXGEN_", "JPY_")) and k != "JUPYTERHUB_USER"}
    env["HOME"] = str(home)
    env["JUPYTER_CONFIG_DIR"] = str(home / ".jupyter")
    env["JUPYTER_DATA_DIR"] = str(home / ".local" / "share" / "jupyter")
    # the kernel and nbgrader's alembic must be this interpreter's
    env["PATH"] = os.path.dirname(sys.executable) + os.pathsep + env.get("PATH", "")
    return env


def course_folder(tmp_path_factory, name: str, course_id: str) -> tuple[Path, Path, dict]:
    """A temporary folder, the course folder in it (not made) and an environment whose home is
    there; fails when nbgrader's alembic (which creating a gradebook runs) is missing."""
    if shutil.which("alembic", path=os.path.dirname(sys.executable)) is None and shutil.which("alembic") is None:
        pytest.fail("nbgrader's alembic executable is missing: install the test extras (pip install -e '.[test]')")
    root = tmp_path_factory.mktemp(name)
    home = root / "home"
    home.mkdir()
    return root, root / course_id, isolated_env(home)


def run(args, cwd: Path, env: dict) -> subprocess.CompletedProcess:
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=900, check=False)
    assert proc.returncode == 0, f"{args} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def cell(nb, gid: str):
    for c in nb.cells:
        if c.metadata.get("nbgrader", {}).get("grade_id") == gid:
            return c
    raise KeyError(gid)


def filled(release, hw, values: dict):
    """The release with ``values`` (variable -> value; a str starting with '=' is code) in the
    answer cells of ``hw``'s questions."""
    nb = nbformat.from_dict(json.loads(json.dumps(release)))
    for qid, info in hw.questions.items():
        var = info["variable"]
        if var in values:
            value = values[var]
            code = value[1:] if isinstance(value, str) and value.startswith("=") else repr(value)
            c = cell(nb, grade_id("answer", qid))
            assert STUB in c.source
            c.source = c.source.replace(STUB, f"{var} = {code}")
    return nb


def wrong(hw, computed: str) -> tuple[dict, dict]:
    """A wrong submission W for this student, and the points each question must get: the right
    literal in every other question, "999" in the rest, code for question ``computed``."""
    right = answers_of(hw)
    values, points = {}, {}
    for i, (qid, info) in enumerate(hw.questions.items()):
        var, p = info["variable"], float(info["points"])
        if qid == computed:
            values[var], points[qid] = '="K > " + "1"', 0.0
        elif i % 2 == 0:
            values[var], points[qid] = right[var], p
        else:
            assert right[var] not in ("999", 999), qid
            values[var], points[qid] = "999", 0.0
    return values, points


def submit(course: Path, sid: str, assignment: str, nb, name: str | None = None,
           timestamp: str = TIMESTAMP) -> Path:
    folder = course / "submitted" / sid / assignment
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.ipynb"):
        old.unlink()
    path = folder / (name or f"{assignment}.ipynb")
    nbformat.write(nb, path)
    (folder / "timestamp.txt").write_text(timestamp)
    return path


def gradebook_grades(course: Path, course_id: str, assignment: str, sids, qids) -> tuple[dict, dict, dict]:
    """Each student's score, each question's score and the questions flagged for manual grading."""
    from nbgrader.api import Gradebook

    scores, grades, review = {}, {}, {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with Gradebook(f"sqlite:///{course / 'gradebook.db'}", course_id=course_id) as gb:
            for sid in sids:
                scores[sid] = gb.find_submission(assignment, sid).score
                found = {q: gb.find_grade(grade_id("test", q), assignment, assignment, sid) for q in qids}
                grades[sid] = {q: g.score for q, g in found.items()}
                review[sid] = {q for q, g in found.items() if g.needs_manual_grade}
    return scores, grades, review
