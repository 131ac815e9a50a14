"""One student's view of an `exgen nbgrader` assignment: the data files beside the notebook,
the student's variants drawn from them, each question's answer spec, and what the notebook
shows (statements, the id, a short fingerprint of the variants).

The data file (`exgen_assignment.json`, plus the set and its banks as YAML) says which set,
seed (the assignment's, see exgen.nbgrader.command) and language. The draw is the
generator's, with that seed: given it, the set and the student id, the variant is `exgen
generate`'s first draw for that id (the distinct-variant pass of a roster does not apply). The
python-control oracles are skipped (they never change which draw is accepted; see
``BuildContext.control_oracles``) so that a kernel never imports control; `exgen nbgrader`
runs them over a sample of ids when it writes the assignment.

Used by the kernel runtime (feedback), by `exgen nbgrader autograde` (the grades, from the
instructor's source folder, in a process no student code ran in) and by `exgen nbgrader
solutions`.
"""

from __future__ import annotations

import copy
import hashlib
import json
import os
from pathlib import Path
from typing import Any

from exgen.nbgrader.interface import DATA_FILE, FORMAT, VERSION, is_assignment_data
from exgen.nbgrader.words import words
from grader import notebook as gnb

ID_ENV_VARS = ("EXGEN_STUDENT_ID", "JUPYTERHUB_USER")


class AssignmentError(RuntimeError):
    """The assignment's data cannot be read (a missing or damaged data file)."""

    def _render_traceback_(self):  # IPython: one line in the notebook, no traceback, no path
        return [f"{type(self).__name__}: {self}"]


def read_data(folder: Path) -> dict:
    path = Path(folder) / DATA_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise AssignmentError(words("en")["no_data"].format(name=DATA_FILE)) from None
    except (OSError, ValueError) as exc:
        raise AssignmentError(f"{DATA_FILE}: cannot be read ({type(exc).__name__})") from None
    if not is_assignment_data(data):
        raise AssignmentError(f"{DATA_FILE}: not an exgen assignment file (format {FORMAT} v{VERSION})")
    return data


class Assignment:
    """One student's variants of the assignment in ``folder``, and the answer specs."""

    def __init__(self, folder: Path, data: dict, identity: gnb.Identity, recipe=None):
        from exgen.bank import load_set

        self.folder = Path(folder)
        self.data = data
        self.lang = data["lang"]
        self.identity = identity
        # files `exgen nbgrader` wrote from validated banks (and nbgrader restores at autograde);
        # a class's students share one loaded recipe
        self.recipe = recipe if recipe is not None else load_set(self.folder / data["set_file"], trusted=True)
        self.entries = {e.exercise.spec.id: e for e in self.recipe.entries}
        self._variants: dict[str, Any] = {}
        self.questions: dict[str, dict] = data["questions"]  # qid -> {exercise, variable, points}

    @classmethod
    def load(cls, student_id: Any = "", folder: str | os.PathLike = ".", environ=None) -> Assignment:
        data = read_data(Path(folder))
        identity = gnb.resolve_student(student_id, assignment=data.get("assignment"), env_vars=ID_ENV_VARS,
                                       environ=environ, lang=data.get("lang", "en"))
        return cls(Path(folder), data, identity)

    @classmethod
    def of_student(cls, student_id: str, folder: str | os.PathLike, like: Assignment | None = None) -> Assignment:
        """The variants of ``student_id`` as the data files in ``folder`` give them (no
        environment: the instructor's side); ``like``: a classmate's, whose data and loaded
        set are reused."""
        if like is not None:
            return cls(like.folder, like.data, gnb.Identity(student_id, "given"), like.recipe)
        return cls(Path(folder), read_data(Path(folder)), gnb.Identity(student_id, "given"))

    @property
    def student_id(self) -> str:
        return self.identity.id

    def variant(self, exercise: str):
        """The student's variant of one exercise (drawn once per object)."""
        if exercise not in self._variants:
            from exgen.sampling import draw_variant

            draw = draw_variant(self.entries[exercise].exercise, course_seed=str(self.data["seed"]),
                                set_id=self.data["set"], student_id=self.student_id, control_oracles=False)
            self._variants[exercise] = draw.variant
        return self._variants[exercise]

    def variants(self) -> list:
        return [self.variant(eid) for eid in self.entries]

    def fingerprint(self) -> str:
        """8 hex digits that tell two students' variants apart (the same in the notebook and
        in `exgen nbgrader solutions`), saying nothing about them."""
        keys = "\x1f".join(f"{eid}={self.variant(eid).key}" for eid in self.entries)
        return hashlib.sha256(f"exgen-variant\x1f{keys}".encode()).hexdigest()[:8]

    def _question(self, qid: str):
        info = self.questions.get(qid)
        if info is None:
            raise KeyError(words(self.lang)["unknown_question"].format(qid=qid))
        variant = self.variant(info["exercise"])
        qname = qid[len(info["exercise"]) + 1:]
        for q in variant.questions:
            if q.id == qname:
                return info, q
        raise KeyError(words(self.lang)["unknown_question"].format(qid=qid))

    def answer_spec(self, qid: str) -> dict:
        """The answer spec of one question for this student (as in the answer key)."""
        info, q = self._question(qid)
        spec = copy.deepcopy(dict(q.answer))
        spec["id"] = qid
        spec["points"] = info["points"]
        return spec

    # -- what the notebook shows

    def id_warning(self) -> str:
        """The warning when the id does not have the roster's format ("" when it has, or when
        the assignment was written without a roster)."""
        from exgen.nbgrader.idformat import IdFormat

        shape = self.data.get("id_format")
        if not isinstance(shape, dict) or self.identity.source == "autograde":
            return ""
        fmt = IdFormat(str(shape.get("pattern", "")), str(shape.get("example", "")))
        if fmt.matches(self.student_id):
            return ""
        return words(self.lang)["id_format"].format(id=self.student_id, example=fmt.example)

    def header_markdown(self) -> str:
        labels = words(self.lang)
        source = labels["from"].get(self.identity.source, self.identity.source)
        lines = [(f"**{labels['student']}:** `{self.student_id}` ({source}) · {labels['variant']} "
                 f"`{self.fingerprint()}`")]
        for notice in (self.id_warning(), self.identity.notice(self.lang)):
            if notice:
                lines += ["", f"> {notice}"]
        return "\n".join(lines)

    def exercise_markdown(self, exercise: str) -> str:
        from exgen.render.common import format_points, question_id
        from exgen.render.markdown import question_markdown, statement_blocks

        variant = self.variant(exercise)
        lang = self.lang
        number = list(self.entries).index(exercise) + 1
        parts = statement_blocks(variant, number, lang)
        for index, q in enumerate(variant.questions):
            qid = question_id(variant, q)
            if qid not in self.questions:
                continue
            tail = (f" *({format_points(self.questions[qid]['points'], lang)}; "
                    f"{words(lang)['answer_in']} `{self.questions[qid]['variable']}`)*")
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
