"""Helpers for grading inside a Jupyter kernel (nbgrader test cells, students' self-checks).

    identity = resolve_student(typed, assignment="hw1", env_vars=("MY_ID", "JUPYTERHUB_USER"))
    answer_text(value, lang)           # a notebook value -> the text the grader reads
    score_cell(spec, value, points=2)  # an nbgrader test cell: feedback on stdout, a float
    self_check(spec, value)            # right/wrong and feedback, never the expected value

Facts of nbgrader this module is shaped by (see nbgrader's ``utils.determine_grade``): a test
cell scores 0 on an exception or on any stderr output; its last expression, when it is a plain
Python float, is the partial credit; any other value (or none) is FULL credit. So
``score_cell`` always returns a plain ``float`` for a positive score, raises
:class:`NoCredit` for zero, and writes only to stdout.

A value typed in a notebook is turned into text and read by the answer types like any other
answer: it never reaches ``sympify`` or ``eval``, and grading runs in a bounded worker
(``grader.compare.check``). A timeout is "could not grade": the cell raises
:class:`CouldNotGrade` (nbgrader has no "ungraded" state for a test cell) with a message that
says the answer was not judged wrong, so that the instructor reviews it.

Nothing here imports SymPy at import time, nor exgen, nor python-control.
"""

from __future__ import annotations

import json
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from grader import messages as M
from grader import pyvalues
from grader.compare import Verdict, check
from grader.pyvalues import MAX_TEXT

__all__ = [
    "GRADE_NOTE_PREFIX",
    "MAX_TEXT",
    "MISSING",
    "CellGrade",
    "CouldNotGrade",
    "Identity",
    "IdentityError",
    "NoCredit",
    "SelfCheck",
    "answer_text",
    "grade_answer",
    "pack_specs",
    "resolve_student",
    "score_cell",
    "self_check",
]

# a line every test cell prints first, so that an instructor can grep the feedback for notes
GRADE_NOTE_PREFIX = "[grader]"

MAX_ID = 200  # characters of a typed student id that are kept (it is echoed in every test cell)

_TEXTS = M.catalogue("notebook")


class _ShortError:
    """An exception a notebook shows as one line: IPython renders ``_render_traceback_``
    instead of a traceback (which would show the server's file paths in nbgrader's feedback)."""

    def _render_traceback_(self) -> list[str]:
        return [str(self)]


class NoCredit(_ShortError, AssertionError):
    """Raised by a test cell that gives no points (nbgrader scores an exception as 0)."""


class CouldNotGrade(_ShortError, RuntimeError):
    """Raised by a test cell whose answer could not be graded in time (not a wrong answer)."""


class IdentityError(_ShortError, RuntimeError):
    """The student cannot be identified (nothing typed, or an autograde folder out of shape)."""


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"


MISSING = _Missing()  # what a test cell passes when the answer variable is not defined


# ------------------------------------------------------------------------------- identity


@dataclass(frozen=True)
class Identity:
    """Who is working or being graded, and how that was found out.

    ``source``: ``"autograde"`` (the folder nbgrader grades in: always wins), the name of the
    environment variable it came from, or ``"typed"`` (the editable id cell). ``typed``: what
    the student typed, kept so that a different typed id can be pointed out."""

    id: str
    source: str
    typed: str = ""

    @property
    def mismatch(self) -> bool:
        return bool(self.typed) and self.typed != self.id

    def notice(self, lang: str = "en") -> str:
        """The line that says a typed id is not the one graded ("" when they agree)."""
        return _TEXTS.text("id-mismatch", lang, typed=self.typed, actual=self.id) if self.mismatch else ""


def _autograde_folder(environ: Mapping[str, str], cwd: Path) -> Path:
    session = environ.get("JPY_SESSION_NAME", "")
    if session:
        p = Path(session)
        return p.parent if p.suffix == ".ipynb" else p
    return cwd


def resolve_student(typed: Any = "", *, assignment: str | None = None,
                    env_vars: tuple[str, ...] = ("JUPYTERHUB_USER",),
                    environ: Mapping[str, str] | None = None, cwd: str | os.PathLike | None = None,
                    lang: str = "en") -> Identity:
    """The student's id: at autograde from the folder nbgrader runs the notebook in
    (``<autograded>/<student>/<assignment>/``), else from the first of ``env_vars`` that is
    set, else from what the student ``typed``. Raises IdentityError when there is none, or
    when nbgrader is autograding in a folder that does not have that shape."""
    environ = os.environ if environ is None else environ
    typed_text = str(typed).strip()[:MAX_ID] if typed is not None else ""
    if environ.get("NBGRADER_EXECUTION") == "autograde":
        folder = _autograde_folder(environ, Path(cwd) if cwd is not None else Path.cwd())
        if (assignment and folder.name != assignment) or not folder.parent.name:
            raise IdentityError(_TEXTS.text("bad-autograde-path", lang,
                                            assignment=assignment or "<assignment>",
                                            path=str(folder)))
        return Identity(folder.parent.name, "autograde", typed_text)
    for name in env_vars:
        value = environ.get(name, "").strip()
        if value:
            return Identity(value, name, typed_text)
    if typed_text:
        return Identity(typed_text, "typed", typed_text)
    raise IdentityError(_TEXTS.text("no-id", lang, envs=" / ".join(env_vars) or "—"))


# ------------------------------------------------------------------------------ values -> text


def answer_text(value: Any, lang: str = "en", kind: str | None = None) -> str:
    """The text the grader reads for a value a student left in a notebook.

    Strings are taken as typed; numbers, booleans, dicts, sequences, SymPy objects and
    python-control transfer functions are written out as ``grader.pyvalues`` says.
    ``kind`` (the answer type, when known) settles what a value means there: the type is asked
    (a Python set is a set of points for a ``set`` answer, 1/0 are yes/no for a ``yesno``
    answer). ``MISSING`` (no answer) is the empty text."""
    if value is MISSING:
        return ""
    if kind is None:
        return pyvalues.text_of(value, lang)
    from grader.answers import answer_type  # SymPy, which grading the text needs anyway

    return answer_type(kind).python_text(value, lang)


# ------------------------------------------------------------------------------- grading


_VERDICTS: dict[tuple[str, str, str], Verdict] = {}  # the self-check's verdict, reused by the test cell
_VERDICTS_MAX = 512


def _verdict(spec: dict, value: Any, lang: str, timeout: float) -> Verdict:
    text = answer_text(value, lang, kind=spec.get("type") if isinstance(spec, dict) else None)
    try:
        key = (json.dumps(spec, sort_keys=True, ensure_ascii=False), text, lang)
    except (TypeError, ValueError):
        key = None
    if key is not None and key in _VERDICTS:
        return _VERDICTS[key]
    with warnings.catch_warnings():
        # a warning is written to stderr, and nbgrader scores any stderr output as 0
        warnings.simplefilter("ignore")
        verdict = check(spec, text, lang=lang, timeout=timeout)
    if key is not None and verdict.note not in ("timeout", "worker-error"):  # a timeout may pass next time
        if len(_VERDICTS) >= _VERDICTS_MAX:
            _VERDICTS.pop(next(iter(_VERDICTS)))
        _VERDICTS[key] = verdict
    return verdict


def _points_text(x: float, lang: str) -> str:
    text = f"{x:g}"
    return text.replace(".", ",") if M.norm_lang(lang) == "pt" else text


@dataclass(frozen=True)
class CellGrade:
    """One answer graded for an nbgrader test cell: the points got, whether an instructor must
    look at it (it could not be graded), and the lines the cell shows."""

    got: float
    review: bool
    lines: tuple[str, ...]


def grade_answer(spec: dict, value: Any, *, points: float, lang: str = "en", name: str = "",
                 notices: tuple[str, ...] = (), timeout: float = 2.0) -> CellGrade:
    """Grade one answer worth ``points``: the notices (e.g. an id mismatch), what was
    understood, the feedback and the points, as lines; ``MISSING`` is "no answer" (0)."""
    lang = M.norm_lang(lang)
    points = float(points)
    lines = [line for line in notices if line]
    if value is MISSING:
        return CellGrade(0.0, False, (*lines, _TEXTS.text("no-answer", lang, name=name or "?")))
    verdict = _verdict(spec, value, lang, timeout)
    if verdict.note in ("timeout", "worker-error"):
        return CellGrade(0.0, True, (*lines, f"{GRADE_NOTE_PREFIX} could-not-grade ({verdict.note})",
                                     _TEXTS.text("could-not-grade", lang)))
    if verdict.understood:
        lines.append(verdict.understood)
    lines.append(verdict.feedback)
    got = min(points, max(0.0, round(points * float(verdict.score), 4)))
    lines.append(_TEXTS.text("points", lang, got=_points_text(got, lang), total=_points_text(points, lang)))
    return CellGrade(float(got), False, tuple(lines))


def score_cell(spec: dict, value: Any, *, points: float, lang: str = "en", name: str = "",
               notices: tuple[str, ...] = (), timeout: float = 2.0) -> float:
    """Grade one answer in an nbgrader test cell worth ``points``.

    Prints :func:`grade_answer`'s lines on stdout. Returns ``float(points * score)`` when the
    score is positive (nbgrader's partial credit: a plain float, never above ``points``);
    raises NoCredit for zero and CouldNotGrade when the answer could not be graded in time."""
    result = grade_answer(spec, value, points=points, lang=lang, name=name, notices=notices, timeout=timeout)
    for line in result.lines:
        print(line)
    if result.review:
        raise CouldNotGrade(_TEXTS.text("could-not-grade", M.norm_lang(lang)))
    if result.got <= 0:
        raise NoCredit(_TEXTS.text("no-credit", M.norm_lang(lang)))
    return result.got


def self_check(spec: dict, value: Any, *, lang: str = "en", name: str = "", notices: tuple[str, ...] = (),
               timeout: float = 2.0) -> None:
    """What a student runs to check an answer: prints right/wrong, what was understood and the
    feedback (the same feedback a test cell gives, which never states the expected value of a
    wrong answer). Returns nothing a notebook would display."""
    lang = M.norm_lang(lang)
    for line in notices:
        if line:
            print(line)
    if value is MISSING:
        print(_TEXTS.text("no-answer", lang, name=name or "?"))
        return
    verdict = _verdict(spec, value, lang, timeout)
    if verdict.note in ("timeout", "worker-error"):
        print(verdict.feedback)
        return
    if verdict.understood:
        print(verdict.understood)
    print(_TEXTS.text("check-right" if verdict.correct else "check-wrong", lang, feedback=verdict.feedback))
    if not verdict.correct and 0 < verdict.score < 1:
        print(_TEXTS.text("check-partial", lang, percent=f"{100 * verdict.score:g}"))
    return


# ------------------------------------------------------------------ a student's own notebook


def pack_specs(specs: dict[str, dict]) -> str:
    """A student's own answer specs (question id -> spec) as the text a self-checking notebook
    carries: compact JSON, zlib, base64 (short, and not read at a glance; not a secret: they
    are that student's own)."""
    import base64
    import zlib

    raw = json.dumps(specs, sort_keys=True, ensure_ascii=False, separators=(",", ":")).encode("utf-8")
    return base64.b64encode(zlib.compress(raw, 9)).decode("ascii")


class SelfCheck:
    """The self-checks of a notebook made for one student (``exgen generate --format ipynb``)
    and the file of answers it hands in::

        sheet = SelfCheck("s001", "pt", "<packed specs>")
        sheet.check("routh_loop.range", answers)   # right/wrong and feedback, never the value
        sheet.save(answers)                        # answers-s001.csv, read by `grader grade`
    """

    def __init__(self, student: str, lang: str, packed: str):
        import base64
        import zlib

        self.student = str(student)
        self.lang = M.norm_lang(lang)
        self.specs: dict[str, dict] = json.loads(zlib.decompress(base64.b64decode(packed)).decode("utf-8"))

    def check(self, qid: str, answers: Mapping[str, Any]) -> None:
        value = answers.get(qid, MISSING) if isinstance(answers, Mapping) else MISSING
        self_check(self.specs[qid], value, lang=self.lang, name=f'answers["{qid}"]')

    def save(self, answers: Mapping[str, Any], path: str | os.PathLike | None = None) -> Path:
        """Write the answers as the long CSV `grader grade KEY CSV` reads (student, question,
        answer), one row per question of this notebook, in its order."""
        import csv
        import io

        from grader.files import atomic_write

        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["student", "question", "answer"])
        for qid, spec in self.specs.items():
            value = answers.get(qid, MISSING) if isinstance(answers, Mapping) else MISSING
            writer.writerow([self.student, qid, answer_text(value, self.lang, kind=spec.get("type"))])
        target = Path(path) if path is not None else Path(f"answers-{self.student}.csv")
        atomic_write(target, out.getvalue().encode("utf-8"))
        print(_TEXTS.text("saved", self.lang, path=target.name))
        return target
