"""Exercise kinds: one module per family of the course.

A kind module defines:

- ``NAME``: the kind's name as written in a bank (``kind: routh``);
- ``DESCRIPTION``: Text (pt/en), shown by ``exgen list``;
- ``SETUP_SCHEMA``: a JSON schema (dict) for the exercise's ``setup`` mapping;
- ``QUESTIONS``: dict question id -> Text describing it (what a bank may ask for);
- ``CONTEXT``: dict template variable -> Text describing it (what statements may use);
- ``build(ctx: BuildContext) -> Variant``: solve exactly, verify with the oracle, and build
  the Variant; raise ``Reject`` when the draw fails a filter (the sampler draws again) and
  ``OracleDisagreement`` when the oracle disagrees with the exact solution (never silent).

Optional, read by the bank loader (exgen.bank; see banks/README.md "For kind authors"):

- in ``SETUP_SCHEMA``, a top-level string property is an expression in grader syntax (checked
  when the bank loads: parse errors and unknown names at their line and column) unless it has
  ``enum``/``const`` or ``"x-expr": false``; ``"x-variables": ["s", "K"]`` lists its free
  variables besides the parameters (default: ``SETUP_VARIABLES``, else ``("s",)``);
  ``"x-expected": "..."`` words the "expected ..." of a schema error;
- ``SETUP_VARIABLES``: the default free variables of setup expressions;
- ``FILTERS_SCHEMA``: a JSON schema for the kind's own filters (``ctx.exercise.filters`` holds
  only those; the generic ``max_denominator``, ``max_abs``, ``positive``, ``integer`` are
  applied by the sampler on the built Variant's answers).

Bank prompts (``ctx.prompt``) are templates like the statement: render them with ``ctx.render``
and the same values. In ``ctx.render``, a value given as ``{"pt": ..., "en": ...}`` is picked
per language; templates also see ``params`` (name -> LaTeX of the value) and ``lang``. The
sampler fills in ``Variant.key``, ``seed``, ``params`` and ``exercise`` after ``build``.

Kinds never render a format and never read files.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any

import sympy

from exgen.model.variant import Text

KIND_MODULES = {
    "routh": "exgen.kinds.routh",
    "ess": "exgen.kinds.ess",
    "pd": "exgen.kinds.pd",
    "actions": "exgen.kinds.actions",
    "disturbance": "exgen.kinds.disturbance",
}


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
    questions: dict[str, dict[str, Any]]  # question id -> {"points": float, "prompt"?: Text}
    statement: Text  # Jinja2 templates, one per language
    languages: tuple[str, ...]
    source: str = ""  # "banks/routh.yaml"
    locations: dict[str, str] = field(default_factory=dict)  # "setup.G" -> "banks/x.yaml:12:7"


def get_kind(name: str):
    """The kind module for a name (imported on first use)."""
    try:
        module_name = KIND_MODULES[name]
    except KeyError:
        raise KeyError(name) from None
    return importlib.import_module(module_name)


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
