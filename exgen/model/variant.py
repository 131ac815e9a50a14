"""The Variant: one student's draw of one exercise, as plain data.

Kinds build Variants; renderers only read them. Nothing here knows a kind or a format.
All text is "rich text": paragraphs separated by blank lines, inline math between `$...$`,
display math between `$$...$$`, `**bold**`, and `- ` bullet lines. Renderers convert it
(Markdown keeps it; LaTeX escapes the prose and keeps the math). Every text field is a
mapping language -> text, for each language of the bank ("pt", "en").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

Text = dict[str, str]  # language -> rich text


@dataclass(frozen=True)
class TableRow:
    label: str  # LaTeX, e.g. "s^3"
    cells: tuple[str, ...]  # LaTeX of each entry
    note: Text | None = None  # e.g. "row of zeros replaced by dA/ds"


@dataclass(frozen=True)
class Table:
    """A table shown in a statement or a worked step (a Routh array, a summary)."""

    rows: tuple[TableRow, ...]
    header: tuple[str, ...] | None = None  # LaTeX column headers, optional
    caption: Text | None = None


@dataclass(frozen=True)
class Figure:
    """A plot a person would rather look at; renderers draw it (matplotlib, PNG).

    kind "response": `data` has "t" (list of floats), "series" (list of
    {"label": Text, "y": [floats]}), optional "mark" ({"t": float, "y0": float, "y1": float,
    "label": Text}: the steady-state error drawn as a vertical segment).
    kind "pole-zero": `data` has "poles" and "zeros" (lists of [re, im]).
    Floats appear here only: figures are illustrations, never part of a key.
    """

    name: str  # file stem, unique within the variant: "step", "pz"
    kind: str
    data: dict[str, Any]
    caption: Text


@dataclass(frozen=True)
class Step:
    """One step of a worked solution."""

    title: Text
    body: Text
    table: Table | None = None
    figure: str | None = None  # name of a Figure of the same variant


@dataclass(frozen=True)
class Question:
    id: str  # unique within the exercise: "range", "critical_gain"
    prompt: Text
    answer: dict[str, Any]  # answer spec as in docs/contracts.md (type, expected, mistakes...)
    points: float
    solution: Text  # the answer as a person writes it, rich text


@dataclass(frozen=True)
class OracleCheck:
    """One independent numeric check the variant passed before it was shown."""

    name: str  # "roots", "stability-set", "dcgain", "closed-loop-poles"
    detail: str  # short, deterministic description (no timings)


@dataclass(frozen=True)
class Variant:
    exercise: str  # exercise id in the bank
    kind: str
    key: str  # short stable id of the draw (hash of the parameters)
    title: Text
    params: dict[str, str]  # parameter name -> exact value in grader syntax
    statement: Text
    questions: tuple[Question, ...]
    steps: tuple[Step, ...]
    figures: tuple[Figure, ...] = ()
    tables: tuple[Table, ...] = ()  # tables that belong to the statement (e.g. to complete)
    checks: tuple[OracleCheck, ...] = field(default_factory=tuple)
    seed: str = ""  # hex of the derived seed (for reproducing a draw)


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""
    email: str = ""


@dataclass(frozen=True)
class StudentSheet:
    student: Student
    variants: tuple[Variant, ...]  # in the order of the set's exercises


@dataclass(frozen=True)
class ProblemSet:
    """Everything a renderer reads: one set, every student's variants."""

    id: str  # set id, e.g. "week-05"
    title: Text
    languages: tuple[str, ...]  # languages the bank provides, in the set's order
    sheets: tuple[StudentSheet, ...]  # sorted by student id
    course_seed_fingerprint: str = ""  # a hash of the course seed, never the seed itself
    access_secret: str = ""  # one-way from the course seed: the access codes of `exgen serve`
