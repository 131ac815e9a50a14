"""What the notebook writer and the kernel runtime agree on: the data file beside the notebook,
the answer variables, and the runtime calls each kind of cell makes.

`exgen.nbgrader.notebook` writes these and `exgen.nbgrader.runtime` serves them; neither
imports the other. Light on purpose: a notebook kernel imports it with the runtime.
"""

from __future__ import annotations

import json

DATA_FILE = "exgen_assignment.json"
SET_FILE = "exgen_set.yaml"  # the set recipe beside the notebook, its banks next to it
FORMAT = "exgen-nbgrader"
VERSION = 1
ID_VARIABLE = "STUDENT_ID"  # the editable id cell's variable
RUNTIME = "exgen.nbgrader.runtime"  # the module the cells import


def variable_name(qid: str) -> str:
    """The Python variable a question's answer goes in: ``notes-plant.gains`` ->
    ``notes_plant_gains``."""
    name = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in qid)
    return name if name[:1].isalpha() else f"q_{name}"


def assignment_data(*, assignment: str, set_id: str, seed: str, lang: str, questions: dict,
                    id_format: dict | None = None) -> dict:
    """The data file's content; ``questions``: qid -> {exercise, variable, points};
    ``id_format``: {pattern, example} learned from the roster (exgen.nbgrader.idformat), or None."""
    data = {
        "format": FORMAT, "version": VERSION, "assignment": assignment, "set": set_id,
        "set_file": SET_FILE, "seed": seed, "lang": lang, "questions": questions,
    }
    if id_format:
        data["id_format"] = id_format
    return data


def data_text(data: dict) -> str:
    return json.dumps(data, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def is_assignment_data(data) -> bool:
    return isinstance(data, dict) and data.get("format") == FORMAT and data.get("version") == VERSION


# -- the cells' calls into the runtime


def setup_source() -> str:
    return f"from {RUNTIME} import start, show, check\n\nstart(globals().get(\"{ID_VARIABLE}\", \"\"))"


def show_source(exercise: str) -> str:
    return f"from {RUNTIME} import show\n\nshow({json.dumps(exercise)})"


def solution_source(variable: str, qid: str) -> str:
    """The solution part of an answer cell (in the instructor's copy a placeholder: each
    student's value is in `exgen nbgrader solutions`), then its self-check. The release has
    nbgrader's stub instead, which assigns nothing: blank."""
    return (f"### BEGIN SOLUTION\n{variable} = ...  # {SOLUTIONS_HINT}\n### END SOLUTION\n\n"
            f"check({json.dumps(qid)})")


SOLUTIONS_HINT = "each student's own value: exgen nbgrader solutions"


def test_source(qid: str) -> str:
    return f"from {RUNTIME} import grade\n\ngrade({json.dumps(qid)})"
