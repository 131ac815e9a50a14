"""The Kind base: what an exercise kind declares, and its build in phases.

A kind is a subclass of ``Kind`` with one instance, ``KIND``, in its module (exgen.kinds.registry
imports it). Its build is

    memo -> solve -> verify -> ask -> explain -> figures

- ``solve(ctx) -> Solution``: read the setup (a bank error is a UserError), solve exactly with
  exgen.engine and apply the kind's filters (``Reject``: the sampler draws again). The
  Solution is a frozen dataclass of the kind: everything the later phases read.
- ``verify(ctx, sol) -> checks``: the independent numeric oracles (exgen.oracle); a
  disagreement raises ``OracleDisagreement`` (never silent), an inconclusive check rejects the
  draw. The python-control oracles are skipped when ``ctx.control_oracles`` is false.
- ``values(ctx, sol)``: the template values of the statement and the prompts (CONTEXT).
- ``ask(ctx, sol, values) -> questions``: typed answer specs with their known mistakes, built
  with ``question``; ``tables(ctx, sol)``: tables that belong to the statement.
- ``figures(ctx, sol)`` and ``explain(ctx, sol, figures) -> steps``: the worked solution.

``build`` assembles the Variant (the sampler fills in its key, seed and parameters) and
memoizes it (``BuildCache``). Texts come from the kind's catalogue (``TEXTS``, see
exgen.kinds.kit.text); ``DESCRIPTION``, ``QUESTIONS`` and ``CONTEXT`` are its sections.
"""

from __future__ import annotations

import copy
import json
from abc import ABC, abstractmethod
from collections import OrderedDict
from dataclasses import replace
from typing import Any

import sympy

from exgen.kinds.context import BuildContext, Reject
from exgen.kinds.kit.mistakes import readable
from exgen.kinds.kit.text import Catalogue, Texts
from exgen.model.variant import Figure, OracleCheck, Question, Step, Table, Text, Variant


class BuildCache:
    """Built Variants (and Rejects) by kind, exercise and drawn parameters, least recently used
    first out (a variant with figures holds some 100 kB of floats).

    A build is a pure function of its key, so a cached outcome is the one a new build would give:
    the cache never changes which draw is accepted. It keeps what the sampler acts on, a Variant
    or a Reject (the sampler draws again), but never an error (an OracleDisagreement, a bug): an
    error is raised by the build that met it, with its own traceback, and is not kept alive with
    that traceback's frames. The answer specs are plain dicts a caller may edit (the sampler, a
    test): every caller gets its own copy, so that nobody edits the cached Variant's.
    """

    def __init__(self, size: int):
        self.size = size
        self._table: OrderedDict[str, Any] = OrderedDict()

    @staticmethod
    def key(kind: "Kind", ctx: BuildContext) -> str | None:
        ex = ctx.exercise
        try:
            # control_oracles too: a variant built without the python-control checks (a
            # notebook kernel) must never be handed to a caller that wants them
            return json.dumps([f"{type(kind).__module__}.{type(kind).__qualname__}", ex.bank, ex.source, ex.id, ex.kind, ex.setup, ex.filters,
                               ex.questions, ex.statement, ex.title, list(ctx.languages),
                               sorted((k, sympy.srepr(v)) for k, v in ctx.params.items()),
                               bool(ctx.control_oracles)],
                              sort_keys=True, ensure_ascii=False)
        except (TypeError, ValueError):  # pragma: no cover - unusual setup values: not cached
            return None

    def build(self, kind: "Kind", ctx: BuildContext) -> Variant:
        key = self.key(kind, ctx)
        if key is None:  # pragma: no cover
            return kind.compose(ctx)
        hit = self._table.get(key)
        if hit is None:
            try:
                hit = kind.compose(ctx)
            except Reject as r:
                hit = (r.filter_name, r.detail)
            self._table[key] = hit
            while len(self._table) > self.size:
                self._table.popitem(last=False)
        else:
            self._table.move_to_end(key)
        if isinstance(hit, tuple):
            raise Reject(*hit)
        return replace(hit, questions=copy.deepcopy(hit.questions))

    def clear(self) -> None:
        self._table.clear()

    def __len__(self) -> int:
        return len(self._table)


#: One cache for every kind (a run's working set is one exercise at a time).
BUILDS = BuildCache(1024)


class Kind(ABC):
    """An exercise kind; subclasses set the declarations and write the phases."""

    NAME: str = ""
    TEXTS: Catalogue
    SETUP_SCHEMA: dict | None = None  # JSON schema of `setup` (see banks/README.md, For kind authors)
    FILTERS_SCHEMA: dict | None = None  # JSON schema of the kind's own filters
    SETUP_VARIABLES: tuple[str, ...] = ("s",)  # free variables of setup expressions besides the parameters

    # ------------------------------------------------------------------ declarations (catalogue)

    @property
    def DESCRIPTION(self) -> Text:
        return self.TEXTS.section("description")

    @property
    def QUESTIONS(self) -> dict[str, Text]:
        return self.TEXTS.section("questions")

    @property
    def CONTEXT(self) -> dict[str, Text]:
        return self.TEXTS.section("context")

    # ------------------------------------------------------------------ the build

    def build(self, ctx: BuildContext) -> Variant:
        """The Variant of a draw (memoized); raises Reject, OracleDisagreement or UserError."""
        return BUILDS.build(self, ctx)

    def compose(self, ctx: BuildContext) -> Variant:
        """The build itself, phase by phase (not memoized)."""
        sol = self.solve(ctx)
        checks = self.verify(ctx, sol)
        values = self.values(ctx, sol)
        questions = self.ask(ctx, sol, values)
        tables = self.tables(ctx, sol)
        figures = tuple(self.figures(ctx, sol))
        steps = self.explain(ctx, sol, {f.name: f for f in figures})
        order = list(ctx.exercise.questions)
        return Variant(
            exercise=ctx.exercise.id, kind=self.NAME, key="", title=dict(ctx.exercise.title), params={},
            statement=ctx.render(ctx.exercise.statement, **values),
            questions=tuple(sorted(questions, key=lambda q: order.index(q.id))),
            steps=tuple(steps), figures=figures, tables=tuple(tables), checks=tuple(checks),
        )

    @abstractmethod
    def solve(self, ctx: BuildContext):
        """The kind's Solution of the draw (a frozen dataclass); Reject, UserError."""

    @abstractmethod
    def verify(self, ctx: BuildContext, sol) -> list[OracleCheck]:
        """The oracle checks the Solution passed; OracleDisagreement (Reject when inconclusive)."""

    @abstractmethod
    def values(self, ctx: BuildContext, sol) -> dict[str, Any]:
        """The template values of the statement and the prompts (the kind's CONTEXT)."""

    @abstractmethod
    def ask(self, ctx: BuildContext, sol, values: dict) -> list[Question]:
        """The questions the bank asks, in any order (``question`` builds each)."""

    def tables(self, ctx: BuildContext, sol) -> tuple[Table, ...]:
        """Tables that belong to the statement (a Routh table to complete)."""
        return ()

    def figures(self, ctx: BuildContext, sol) -> list[Figure]:
        """The figures of the worked solution (floats only here)."""
        return []

    @abstractmethod
    def explain(self, ctx: BuildContext, sol, figures: dict[str, Figure]) -> list[Step]:
        """The worked steps; a step may show one of `figures` (name -> Figure)."""

    # ------------------------------------------------------------------ helpers of the phases

    def texts(self, ctx: BuildContext) -> Texts:
        """The kind's catalogue in the languages of the exercise."""
        return Texts(self.TEXTS, ctx.languages)

    def question(self, ctx: BuildContext, qid: str, answer: dict, prompt: Text, solution: Text,
                 values: dict) -> Question:
        """A question: the bank's prompt (else `prompt`) rendered with the template values, the
        answer spec made final (``final_answer``) and the points the bank gives it."""
        prompt = ctx.render(ctx.prompt(qid, prompt), **values)
        return Question(id=qid, prompt=prompt, answer=self.final_answer(qid, answer), points=ctx.points(qid),
                        solution=solution)

    def final_answer(self, qid: str, answer: dict) -> dict:
        """The answer spec as the key stores it: with its id, and only the mistakes the grader
        can read (kit.mistakes.readable; the kind kept its mistakes by value with
        kit.mistakes.distinct_mistakes). A kind that lists mistakes for the grader to sort
        returns ``kit.mistakes.finalize_mistakes(answer)`` instead."""
        answer = dict(answer)
        answer.setdefault("id", qid)
        return readable(answer)

    def __repr__(self) -> str:
        return f"<kind {self.NAME}>"

    def __reduce__(self):
        # pickled by reference (a worker's registry names the same instance): the module's KIND
        return "KIND"
