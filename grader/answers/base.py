"""What an answer type is: the interface every type module implements, the prepared spec it
works on, and the outcome of comparing two values.

An answer type (one module of ``grader/answers``, one instance in the registry) declares:

- its structure: ``name``, ``schema`` (a :class:`grader.spec.Schema`: its own keys, the shape
  of its expected value, its partial-credit weights), ``default_variable``, ``notes`` (what
  its ``judge`` may say besides ``correct`` and ``wrong``);
- its texts: ``grader/texts/<name>.yaml`` (its ``example`` and its notes' feedback), read
  through ``self.texts``;
- how it is graded, in this order (``grader.answers.grading``): ``setup`` -> ``expected_value``
  (the key's value and each mistake's) -> ``finish``; then per answer ``read`` -> ``judge`` ->
  ``show``;
- its numbers (what exgen's filters and validation read): ``numbers``, ``coefficients``,
  ``spread``;
- how it is asked in each medium (``grader.answers.asking``): ``moodle`` (the fields of a Cloze
  question, several for one answer if need be, each with the spec that regrades its response);
  ``example``, ``literal``, ``typed_text`` and ``python_text`` for a notebook.

A live preview (what was understood, without grading) needs nothing more than ``read`` and
``show``: ``grader.answers.preview``.
"""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import dataclass, field

from grader import messages as M
from grader import pyvalues
from grader.answers import asking
from grader.spec import DEFAULT_PRECISION, Schema, precision_tolerance

__all__ = ["AnswerType", "Prepared", "Mistake", "Outcome", "ok", "wrong", "Unreadable",
           "SpecValue", "DEFAULT_RTOL", "DEFAULT_ATOL", "MAX_WORDS", "sample_unit"]

DEFAULT_RTOL = 1e-3
DEFAULT_ATOL = 1e-9
MAX_WORDS = 500  # choice / yes-no answers longer than this are not read


class Unreadable(Exception):
    """A student's text that parsed but is not a value of the asked type (say, a set where a
    number was asked). Reported like a parse error: "could not read", not "wrong"."""

    def __init__(self, key: str, **params):
        super().__init__(key)
        self.key = key
        self.params = params

    def message_in(self, lang: str, texts: M.Catalogue | None = None) -> str:
        return (texts or M.catalogue(M.SHARED)).text(self.key, lang, **self.params)


class SpecValue(Exception):
    """An instructor's value that parses but is not of the spec's type."""


@dataclass
class Outcome:
    correct: bool
    score: float
    note: str
    message: list  # [(message key, params), ...] joined with spaces


def ok(message="correct", note="correct", **params) -> Outcome:
    return Outcome(True, 1.0, note, [(message, params)])


def wrong(note="wrong", message="wrong", score=0.0, **params) -> Outcome:
    return Outcome(False, float(score), note, [(message, params)])


def sample_unit(seed: str, *parts) -> float:
    """A number in [0, 1) drawn from SHA-256 of ``seed`` and ``parts``: the same everywhere."""
    digest = hashlib.sha256("|".join([seed, *map(str, parts)]).encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") / 2.0 ** 64


@dataclass
class Mistake:
    value: object
    note: str
    score: float
    feedback: object  # str or {lang: str} or None


@dataclass
class Prepared:
    """A validated spec with its values read: what ``read`` and ``judge`` work with."""

    spec: dict
    kind: "AnswerType"
    id: str
    rtol: float
    atol: float
    exact: bool
    variable: str | None
    names: frozenset | None  # names a student may use (None: any)
    aliases: dict
    partial: dict
    seed: str
    precision: int | None = None  # significant figures asked for (``precision``), if any
    unit: str | None = None  # the unit of a numeric answer (``unit``), if any
    expected: object = None
    mistakes: list = field(default_factory=list)
    opts: dict = field(default_factory=dict)

    @classmethod
    def of(cls, spec: dict, kind: "AnswerType") -> "Prepared":
        partial = dict(kind.schema.partial)
        given = spec.get("partial", True)
        if given is False:
            partial = {k: 0.0 for k in partial}
        elif isinstance(given, dict):
            partial.update({k: float(v) for k, v in given.items()})
        precision = spec.get("precision")
        return cls(
            spec=spec, kind=kind, id=str(spec.get("id", "")),
            rtol=float(spec.get("rtol", DEFAULT_RTOL)), atol=float(spec.get("atol", DEFAULT_ATOL)),
            exact=bool(spec.get("exact", False)),
            variable=spec.get("variable", kind.default_variable),
            names=None, aliases=dict(spec.get("aliases", {})), partial=partial,
            seed=hashlib.sha256(json.dumps([spec["type"], spec["expected"]], sort_keys=True,
                                           ensure_ascii=False).encode("utf-8")).hexdigest()[:16],
            precision=DEFAULT_PRECISION if precision is True else precision,
            unit=spec.get("unit"))

    def weight(self, key: str) -> float:
        return float(self.partial.get(key, 0.0))

    def tolerance(self, target: complex | float) -> float:
        """How far a number may be from ``target`` and still be it: ``atol + rtol·|target|``,
        or, with a stated precision of n significant figures, half a unit of the n-th."""
        if self.precision is not None:
            return precision_tolerance(target, self.precision, self.atol)
        return self.atol + self.rtol * abs(target)

    def close(self, value: complex | float, target: complex | float) -> bool:
        return abs(value - target) <= self.tolerance(target)

    def point(self, sym, i: int, kind: str) -> complex:
        """The i-th sample value of ``sym``: "complex" (a transfer function's variable),
        "real" (a positive parameter) or "eps" (a small positive epsilon)."""
        u = sample_unit(self.seed, sym.name, i, "u")
        if kind == "complex":
            v = sample_unit(self.seed, sym.name, i, "v")
            im = 0.4 + 2.6 * v
            if sample_unit(self.seed, sym.name, i, "w") < 0.5:
                im = -im
            return complex(-2.5 + 5.0 * u, im)
        if kind == "eps":
            return complex(0.02 + 0.4 * u)
        return complex(0.35 + 2.9 * u)


class AnswerType:
    """The interface of an answer type (see the module's docstring); the defaults are those
    of a type asked as one line of text."""

    name = ""
    schema = Schema()
    default_variable: str | None = None
    notes: tuple[str, ...] = ()
    spread = False  # numbers() span a range worth reporting (exgen validate's lowest..highest)
    asks_precision = False  # typed as decimals, read with the precision rule (grader.answers.rounding)

    @functools.cached_property
    def texts(self) -> M.Catalogue:
        """``grader/texts/<name>.yaml``, the shared texts behind it."""
        return M.catalogue(self.name)

    # --- grading ----------------------------------------------------------------------------

    def setup(self, p: Prepared) -> None:
        """Type-specific options (before the values are read)."""

    def finish(self, p: Prepared) -> None:
        """After the expected value and the mistakes are read (say, fix the allowed names)."""

    def expected_value(self, raw, p: Prepared):
        """The key's value (or a mistake's) as this type compares it; SpecValue if it is not
        one, grader.parse.ParseError if it cannot be read."""
        raise NotImplementedError

    def read(self, text: str, p: Prepared, lang: str):
        """A student's text as a value; grader.parse.ParseError or Unreadable if it is not."""
        raise NotImplementedError

    def judge(self, value, target, p: Prepared) -> Outcome:
        raise NotImplementedError

    def show(self, value, p: Prepared, lang: str) -> str:
        """A value as the student is told it was understood (and the exact value is shown)."""
        raise NotImplementedError

    # --- numbers ----------------------------------------------------------------------------

    def numbers(self, spec: dict) -> list:
        """The exact numbers the expected value is made of (exgen's generic filters)."""
        return []

    def coefficients(self, spec: dict) -> set:
        """The rational numbers inside a symbolic expected value (``max_denominator``)."""
        return set()

    # --- how it is asked --------------------------------------------------------------------

    def moodle(self, spec: dict, lang: str):
        """The Cloze fields of the answer, between texts (``asking.Asked``)."""
        return asking.as_text(spec, lang)

    def example(self, lang: str, options: tuple[str, ...] = ()) -> str:
        """What an answer looks like, for the comment of a notebook answer cell."""
        return self.texts.text("example", lang)

    def typed_text(self, spec: dict, lang: str) -> str:
        """The expected value as a student would type it in ``lang``."""
        return self.python_text(spec.get("expected"), lang)

    def literal(self, spec: dict, lang: str) -> str:
        """The Python literal a student would type in a notebook answer cell for the expected
        value: a string in the grader's syntax unless a plain number or boolean says it."""
        return json.dumps(self.typed_text(spec, lang), ensure_ascii=False)

    def python_text(self, value, lang: str) -> str:
        """The text the grader reads for a Python value a student left in a notebook."""
        return pyvalues.text_of(value, lang)
