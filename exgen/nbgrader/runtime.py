"""What the cells of a notebook made by `exgen nbgrader` call in the kernel: the student's
own variant, drawn at run time from the student id (exgen.nbgrader.assignment), and feedback.

nbgrader gives every student the same notebook, so the notebook holds no parameter and no
expected value. The locked setup cell resolves the student id (at autograde from the folder
nbgrader grades in, which always wins; else ``EXGEN_STUDENT_ID``, ``JUPYTERHUB_USER``, or the
editable id cell), shows it with a fingerprint of the variants, and warns when the id does not
have the roster's format. Answer cells end with :func:`check`, test cells call :func:`grade`.

Feedback only: the kernel runs the student's code, which can replace anything here, so the
grade that counts is computed by `exgen nbgrader autograde` from the submitted notebook's text
before any kernel starts (exgen.nbgrader.autograde), which also writes what the setup, exercise
and test cells show in the autograded notebook. At autograde (``NBGRADER_EXECUTION=autograde``)
these cells therefore do nothing in the kernel, and :func:`grade` raises a one-line NoCredit:
a plain ``nbgrader autograde`` scores 0, never what the kernel's code would like.

No function here returns an expected answer: :func:`start`, :func:`show` and :func:`check`
return None and :func:`grade` a score. (The library that draws the variant can solve it, like
any calculator: see the README.)
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

from exgen.nbgrader.interface import DATA_FILE, ID_VARIABLE, variable_name
from grader import notebook as gnb

__all__ = ["check", "grade", "show", "start"]

_CURRENT: dict[str, Any] = {}


def _find_folder() -> Path:
    cwd = Path.cwd()
    if (cwd / DATA_FILE).is_file():
        return cwd
    session = os.environ.get("JPY_SESSION_NAME", "")
    if session and (Path(session).parent / DATA_FILE).is_file():
        return Path(session).parent
    return cwd


def _user_namespace() -> dict:
    try:
        from IPython import get_ipython

        shell = get_ipython()
    except ImportError:
        shell = None
    if shell is not None:
        return shell.user_ns
    return sys.modules["__main__"].__dict__


def _display_markdown(text: str) -> None:
    try:
        from IPython.display import Markdown, display
    except ImportError:
        print(text)
        return
    display(Markdown(text))


def _display_png(data: bytes) -> None:
    try:
        from IPython.display import Image, display
    except ImportError:
        return
    display(Image(data=data, format="png"))


def _current():
    if "hw" not in _CURRENT:
        _load(_user_namespace().get(ID_VARIABLE, ""))
    return _CURRENT["hw"]


def _load(student_id: Any):
    from exgen.nbgrader.assignment import Assignment

    hw = Assignment.load(student_id, folder=_find_folder())
    _CURRENT["hw"] = hw
    return hw


def _autograding() -> bool:
    return os.environ.get("NBGRADER_EXECUTION") == "autograde"


def start(student_id: Any = "") -> None:
    """The setup cell: resolve the student, show who they are and their variants' fingerprint."""
    if _autograding():
        return
    _display_markdown(_load(student_id).header_markdown())


def show(exercise: str) -> None:
    """An exercise cell: the student's own statement, tables, figures and questions."""
    if _autograding():
        return
    hw = _current()
    _display_markdown(hw.exercise_markdown(exercise))
    for png in hw.statement_figures_png(exercise):
        _display_png(png)


def _answer(hw, qid: str):
    info = hw.questions.get(qid)
    name = info["variable"] if info else variable_name(qid)
    return name, _user_namespace().get(name, gnb.MISSING)


def _notices(hw) -> tuple[str, ...]:
    return (hw.id_warning(), hw.identity.notice(hw.lang))


def check(qid: str) -> None:
    """Self-check: right or wrong with feedback, never the expected value. Silent at autograde,
    where the test cell that follows gives the feedback."""
    if _autograding():
        return
    hw = _current()
    name, value = _answer(hw, qid)
    gnb.self_check(hw.answer_spec(qid), value, lang=hw.lang, name=name, notices=_notices(hw), timeout=_timeout())


# seconds an answer may take to grade: a student waits for a self-check; `exgen nbgrader
# autograde` must not turn a right answer into "could not grade" on a slow machine
CHECK_TIMEOUT = 2.0
AUTOGRADE_TIMEOUT = 15.0


def _timeout() -> float:
    return CHECK_TIMEOUT


def grade(qid: str) -> float:
    """A test cell (``nbgrader validate``, a student's own run): feedback on stdout and
    nbgrader's partial credit (a plain float, or a one-line exception for zero). At autograde a
    one-line NoCredit: the grade is `exgen nbgrader autograde`'s."""
    if _autograding():
        from exgen.nbgrader.words import words

        raise gnb.NoCredit(words("pt")["graded_outside"] + " / " + words("en")["graded_outside"])
    try:
        hw = _current()
        name, value = _answer(hw, qid)
        spec = hw.answer_spec(qid)
    except gnb.NoCredit:
        raise
    except Exception as exc:  # noqa: BLE001 - a short verdict, never a traceback with paths
        raise gnb.NoCredit(f"{type(exc).__name__}: {exc}") from None
    return gnb.score_cell(spec, value, points=float(hw.questions[qid]["points"]), lang=hw.lang, name=name,
                          notices=_notices(hw), timeout=_timeout())
