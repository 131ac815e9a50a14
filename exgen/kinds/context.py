"""What a kind's build gets and what it may raise: the exercise (ExerciseSpec, validated by
exgen.bank), the BuildContext the sampler makes for one draw, Reject and OracleDisagreement."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy

from exgen.model.variant import Text


class Reject(Exception):
    """The draw does not pass a filter; the sampler tries again."""

    def __init__(self, filter_name: str, detail: str = ""):
        self.filter_name = filter_name
        self.detail = detail
        super().__init__(f"{filter_name}: {detail}" if detail else filter_name)


class OracleDisagreement(Exception):
    """The independent numeric check disagrees with the exact solution: a bug, never a key."""


@dataclass(frozen=True)
class ExerciseSpec:
    """One exercise of a bank, validated (see exgen.bank)."""

    bank: str
    id: str
    kind: str
    title: Text
    params: dict[str, Any]  # raw parameter specs, validated
    constraints: tuple[str, ...]
    setup: dict[str, Any]  # kind-specific, validated against the kind's SETUP_SCHEMA
    filters: dict[str, Any]
    questions: dict[str, dict[str, Any]]  # question id -> {"points": float, "prompt"?: Text,
    #                                        "same_for_all"?: True}
    statement: Text  # Jinja2 templates, one per language
    languages: tuple[str, ...]
    source: str = ""  # "banks/routh.yaml"
    locations: dict[str, str] = field(default_factory=dict)  # "setup.G" -> "banks/x.yaml:12:7"


@dataclass
class BuildContext:
    """What a kind's build() gets: the exercise, the drawn parameters, and helpers.

    ``params`` maps parameter names to exact SymPy values. The helpers that parse setup
    expressions, render templates and make questions are provided by exgen.sampling, which
    creates the context; kinds only call them.
    """

    exercise: ExerciseSpec
    params: dict[str, sympy.Expr]
    languages: tuple[str, ...]
    helpers: Any = None  # exgen.sampling.ContextHelpers
    # False in a notebook kernel (exgen.nbgrader.runtime): the python-control oracles are skipped
    # there, so grading never imports control. They only ever raise OracleDisagreement (never
    # Reject), so skipping them cannot change which draw is accepted: the variant is the one
    # the generator verifies. The numeric Routh oracles (numpy, mpmath) always run.
    control_oracles: bool = True

    def expr(self, key: str, variables: tuple[str, ...] = ("s",)) -> sympy.Expr:
        """Parse ``setup[key]`` with grader.parse and substitute the parameters."""
        return self.helpers.expr(self, key, variables)

    def render(self, templates: Text, **values: Any) -> Text:
        """Render Jinja2 templates (strict undefined) per language with the given values."""
        return self.helpers.render(self, templates, values)

    def asked(self, question_id: str) -> bool:
        return question_id in self.exercise.questions

    def points(self, question_id: str) -> float:
        return float(self.exercise.questions[question_id].get("points", 1))

    def prompt(self, question_id: str, default: Text) -> Text:
        """The bank's prompt override for a question, else the kind's default."""
        return self.exercise.questions.get(question_id, {}).get("prompt") or default
