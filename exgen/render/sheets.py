"""The order of a problem or solution sheet, shared by the text formats (Markdown, LaTeX).

A sheet is a header, then per exercise its statement and its questions; a solution sheet adds
each question's answer, the worked steps (title, text, table, figure) and the checks that
verified them. A format says how each piece is written (`Markup`); the order lives here once.
"""

from __future__ import annotations

from typing import Protocol

from exgen.model.errors import UserError
from exgen.model.variant import Figure, ProblemSet, Question, StudentSheet, Table, Variant
from exgen.render.common import figure_by_name, label, languages, pick

SHEETS = ("problems", "solutions")


class Markup(Protocol):
    """How one format writes the pieces of a sheet (each returns its text)."""

    def header(self, pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> list[str]: ...

    def statement(self, sheet: StudentSheet, variant: Variant, number: int, lang: str,
                  langs: tuple[str, ...]) -> list[str]: ...

    def question(self, variant: Variant, question: Question, index: int, lang: str) -> str: ...

    def escape(self, text: str) -> str: ...  # plain text (names, labels)

    def inline(self, text: str) -> str: ...  # rich text of one line (a title)

    def block(self, text: str) -> str: ...  # rich text of paragraphs

    def heading(self, text: str, level: int) -> str: ...  # 1: answers, steps; 2: a step's title

    def answer(self, solution: str, lang: str) -> str: ...

    def verified(self, checks: str, lang: str) -> str: ...

    def table(self, table: Table, lang: str) -> str: ...

    def figure(self, sheet: StudentSheet, variant: Variant, figure: Figure, lang: str,
               langs: tuple[str, ...]) -> str: ...


def sheet_lines(markup: Markup, pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> list[str]:
    """The lines of one sheet (`which`: "problems" or "solutions"), each piece followed by a
    blank line; a UserError names the exercise it came from."""
    langs = languages(pset)
    out = markup.header(pset, sheet, lang, which) + [""]
    for number, variant in enumerate(sheet.variants, 1):
        try:
            out += markup.statement(sheet, variant, number, lang, langs)
            if which == "solutions":
                out += [markup.heading(markup.escape(label(lang, "answers")), 1), ""]
            for index, q in enumerate(variant.questions):
                out += [markup.question(variant, q, index, lang), ""]
                solution = markup.block(pick(q.solution, lang)) if which == "solutions" else ""
                if solution:
                    out += [markup.answer(solution, lang), ""]
            if which == "solutions":
                out += _solution_lines(markup, sheet, variant, lang, langs)
        except UserError as err:
            raise UserError(err.message, where=f"exercise {variant.exercise} ({lang})") from None
    return out


def _solution_lines(markup: Markup, sheet: StudentSheet, variant: Variant, lang: str,
                    langs: tuple[str, ...]) -> list[str]:
    out = []
    if variant.steps:
        out += [markup.heading(markup.escape(label(lang, "steps")), 1), ""]
    for step in variant.steps:
        title = markup.inline(pick(step.title, lang))
        if title:
            out += [markup.heading(title, 2), ""]
        body = markup.block(pick(step.body, lang))
        if body:
            out += [body, ""]
        if step.table is not None:
            out += [markup.table(step.table, lang), ""]
        if step.figure:
            out += [markup.figure(sheet, variant, figure_by_name(variant, step.figure), lang, langs), ""]
    if variant.checks:
        checks = "; ".join(
            markup.escape(c.name) + (f" ({markup.escape(c.detail)})" if c.detail else "") for c in variant.checks
        )
        out += [markup.verified(checks, lang), ""]
    return out
