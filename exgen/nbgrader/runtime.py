"""What an nbgrader notebook made by `exgen nbgrader` runs: the student's own variant, drawn
at run time from the student id, and the grading of each answer against it.

nbgrader gives every student the same notebook. The notebook therefore holds no parameter and
no expected value: a data file next to it (`exgen_assignment.json`, plus the set and its banks
as YAML) says which set, seed (the assignment's, see exgen.nbgrader.command) and language; the locked setup cell resolves the student
id (at autograde from the folder nbgrader grades in, which always wins; else
``EXGEN_STUDENT_ID``, ``JUPYTERHUB_USER``, or the editable id cell) and shows that student's
statements. Test cells call :func:`grade`, which recomputes the expected answer here, from the
id, never from the notebook's variables. nbgrader restores locked cells, test cells and the
data files from the instructor's copy before it grades, so edits to them do not count.

The draw is the generator's, with the assignment's own seed (derived one way from the course
seed by `exgen nbgrader`, see exgen.nbgrader.command): given that seed, set and student id, the
variant is `exgen generate`'s first draw for that id (the distinct-variant pass of a roster does
not apply here). The python-control oracles are skipped in the kernel (they never change which
draw is accepted; see ``BuildContext.control_oracles``) so grading never imports control;
`exgen nbgrader` runs them, with the numeric ones, over a sample of ids when it writes the
assignment.

A known limit of the nbgrader pattern: the kernel that grades also runs the student's code,
so a determined student can reach this module (and the assignment's seed in the data file)
from an answer cell. The notebook gives nothing away by itself; the grades are as trustworthy as the
kernel.
"""

from __future__ import annotations

import copy
import functools
import json
import os
import sys
from pathlib import Path
from typing import Any

import yaml

from grader import notebook as gnb

from exgen.nbgrader.interface import DATA_FILE, FORMAT, ID_VARIABLE, VERSION, is_assignment_data, variable_name

ID_ENV_VARS = ("EXGEN_STUDENT_ID", "JUPYTERHUB_USER")


@functools.cache
def _labels(lang: str) -> dict:
    with open(Path(__file__).with_suffix(".yaml"), encoding="utf-8") as f:
        return yaml.safe_load(f)[lang]


class AssignmentError(RuntimeError):
    """The assignment's data cannot be read (a missing or damaged data file)."""


def _find_folder(folder: str | os.PathLike | None) -> Path:
    if folder is not None:
        return Path(folder)
    cwd = Path.cwd()
    if (cwd / DATA_FILE).is_file():
        return cwd
    session = os.environ.get("JPY_SESSION_NAME", "")
    if session and (Path(session).parent / DATA_FILE).is_file():
        return Path(session).parent
    return cwd


class Assignment:
    """One student's view of the assignment: their variants, the answer specs, the grading."""

    def __init__(self, folder: Path, data: dict, identity: gnb.Identity):
        from exgen.bank import load_set

        self.folder = folder
        self.data = data
        self.lang = data["lang"]
        self.identity = identity
        # files `exgen nbgrader` wrote from validated banks (and nbgrader restores at autograde)
        self.recipe = load_set(folder / data["set_file"], trusted=True)
        self._entries = {e.exercise.spec.id: e for e in self.recipe.entries}
        self._variants: dict[str, Any] = {}
        self.questions: dict[str, dict] = data["questions"]  # qid -> {exercise, variable, points}

    # -- loading

    @classmethod
    def load(cls, student_id: Any = "", folder: str | os.PathLike | None = None,
             environ=None) -> "Assignment":
        folder = _find_folder(folder)
        path = folder / DATA_FILE
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise AssignmentError(_labels("en")["no_data"].format(name=DATA_FILE, folder=folder)) from None
        except (OSError, ValueError) as exc:
            raise AssignmentError(f"{path}: cannot be read ({exc})") from None
        if not is_assignment_data(data):
            raise AssignmentError(f"{path}: not an exgen assignment file (format {FORMAT} v{VERSION})")
        identity = gnb.resolve_student(student_id, assignment=data.get("assignment"), env_vars=ID_ENV_VARS,
                                       environ=environ, lang=data.get("lang", "en"))
        return cls(folder, data, identity)

    @property
    def student_id(self) -> str:
        return self.identity.id

    # -- the variant

    def variant(self, exercise: str):
        """The student's variant of one exercise (drawn once per kernel)."""
        if exercise not in self._variants:
            from exgen.sampling import draw_variant

            entry = self._entries[exercise]
            draw = draw_variant(entry.exercise, course_seed=str(self.data["seed"]), set_id=self.data["set"],
                                student_id=self.student_id, control_oracles=False)
            self._variants[exercise] = draw.variant
        return self._variants[exercise]

    def _question(self, qid: str):
        info = self.questions.get(qid)
        if info is None:
            raise KeyError(_labels(self.lang)["unknown_question"].format(qid=qid, known=", ".join(self.questions)))
        variant = self.variant(info["exercise"])
        qname = qid[len(info["exercise"]) + 1:]
        for q in variant.questions:
            if q.id == qname:
                return info, variant, q
        raise KeyError(_labels(self.lang)["unknown_question"].format(qid=qid, known=", ".join(self.questions)))

    def spec(self, qid: str) -> dict:
        """The answer spec of one question for this student (as in the answer key)."""
        info, _, q = self._question(qid)
        spec = copy.deepcopy(dict(q.answer))
        spec["id"] = qid
        spec["points"] = info["points"]
        return spec

    def solution(self, qid: str) -> str:
        """The right answer for this student, as text in the grader's syntax."""
        return expected_text(self.spec(qid), self.lang)

    # -- showing

    def header_markdown(self) -> str:
        labels = _labels(self.lang)
        source = labels["from"].get(self.identity.source, self.identity.source)
        lines = [f"**{labels['student']}:** `{self.student_id}` ({source})"]
        notice = self.identity.notice(self.lang)
        if notice:
            lines += ["", f"> {notice}"]
        return "\n".join(lines)

    def exercise_markdown(self, exercise: str) -> str:
        from exgen.render.common import format_points, question_id
        from exgen.render.markdown import question_markdown, statement_blocks

        variant = self.variant(exercise)
        lang = self.lang
        number = list(self._entries).index(exercise) + 1
        parts = statement_blocks(variant, number, lang)
        for index, q in enumerate(variant.questions):
            qid = question_id(variant, q)
            if qid not in self.questions:
                continue
            tail = (f" *({format_points(self.questions[qid]['points'], lang)}; "
                    f"{_labels(lang)['answer_in']} `{self.questions[qid]['variable']}`)*")
            parts.append(question_markdown(q, index, lang) + tail)
        return "\n\n".join(parts)

    def statement_figures_png(self, exercise: str) -> list[bytes]:
        from exgen.render.common import statement_figures

        figures = statement_figures(self.variant(exercise))
        if not figures:
            return []
        from exgen.render import plots

        canvas = plots.Canvas()
        try:
            return [canvas.png(f, self.lang, "") for f in figures]
        finally:
            canvas.close()


def expected_text(spec: dict, lang: str) -> str:
    """An answer spec's expected value as a student would type it in ``lang``: the same text a
    notebook value becomes (grader.notebook.answer_text), except that a list written with
    commas in the key is rewritten with ``;`` for Portuguese (there the comma is decimal)."""
    from grader.answers import answer_type

    return answer_type(spec.get("type")).typed_text(spec, lang)


# ------------------------------------------------------------------- what the cells call

_CURRENT: dict[str, Assignment] = {}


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


def current() -> Assignment:
    """The assignment of this kernel (loaded on first use, with the typed id if any)."""
    if "hw" not in _CURRENT:
        start(_user_namespace().get(ID_VARIABLE, ""), show=False)
    return _CURRENT["hw"]


def start(student_id: Any = "", *, show: bool = True, folder: str | os.PathLike | None = None) -> Assignment:
    """The setup cell: resolve the student, draw their variants, show who they are."""
    hw = Assignment.load(student_id, folder=folder)
    _CURRENT["hw"] = hw
    if show:
        _display_markdown(hw.header_markdown())
    return hw


def show(exercise: str) -> None:
    """An exercise cell: the student's own statement, tables, figures and questions."""
    hw = current()
    _display_markdown(hw.exercise_markdown(exercise))
    for png in hw.statement_figures_png(exercise):
        _display_png(png)


def solution(qid: str) -> str:
    """The right answer of this student (what the source notebook's solution cells run)."""
    return current().solution(qid)


def _answer(hw: Assignment, qid: str):
    info = hw.questions.get(qid)
    name = info["variable"] if info else variable_name(qid)
    return name, _user_namespace().get(name, gnb.MISSING)


def check(qid: str) -> None:
    """Self-check: right or wrong with feedback, never the expected value. Silent at autograde,
    where the test cell that follows gives the same feedback (and the grade)."""
    if os.environ.get("NBGRADER_EXECUTION") == "autograde":
        return
    hw = current()
    name, value = _answer(hw, qid)
    gnb.self_check(hw.spec(qid), value, lang=hw.lang, name=name, notices=(hw.identity.notice(hw.lang),),
                   timeout=_timeout())


# seconds an answer may take to grade: a student waits for a self-check; at autograde a slow
# machine must not turn a right answer into "could not grade" (cells may take CELL_TIMEOUT)
CHECK_TIMEOUT = 2.0
AUTOGRADE_TIMEOUT = 15.0


def _timeout() -> float:
    return AUTOGRADE_TIMEOUT if os.environ.get("NBGRADER_EXECUTION") == "autograde" else CHECK_TIMEOUT


def grade(qid: str) -> float:
    """A test cell: the expected answer recomputed here from the student id; feedback on
    stdout; a plain float for partial credit, NoCredit for zero."""
    hw = current()
    name, value = _answer(hw, qid)
    spec = hw.spec(qid)
    return gnb.score_cell(spec, value, points=float(hw.questions[qid]["points"]), lang=hw.lang, name=name,
                          notices=(hw.identity.notice(hw.lang),), timeout=_timeout())
