"""A compiled bank as plain data: parameters, constraints, exercises, banks and set recipes."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class ParamSpec:
    """One randomized parameter, compiled. Bounds and values are exact SymPy expressions that
    may use the parameters declared above it."""

    name: str
    kind: str  # int | rational | choice | value
    lo: Any = None
    hi: Any = None
    step: Any = None
    choices: tuple = ()
    value: Any = None
    exclude: tuple = ()
    where: str = ""
    count: int | None = None  # number of candidate values when it does not depend on others


@dataclass(frozen=True)
class Constraint:
    text: str
    relation: Any
    where: str


@dataclass(frozen=True)
class Exercise:
    """An exercise ready to sample: the kind's view (`spec`) plus what the sampler needs."""

    spec: Any  # exgen.kinds.ExerciseSpec
    params: tuple[ParamSpec, ...]
    constraints: tuple[Constraint, ...]
    generic_filters: dict
    where: str  # location of the exercise in its bank
    path: str  # key path, e.g. "exercises[2]"
    max_variants: int | None = None  # product of candidate counts, when known

    @property
    def id(self) -> str:
        return self.spec.id

    @property
    def kind(self) -> str:
        return self.spec.kind


@dataclass(frozen=True)
class Bank:
    id: str
    path: str  # as shown
    file: Path  # resolved
    title: dict
    description: dict
    languages: tuple[str, ...]
    exercises: tuple[Exercise, ...]

    def exercise(self, exercise_id: str) -> Exercise:
        for ex in self.exercises:
            if ex.id == exercise_id:
                return ex
        raise KeyError(exercise_id)


@dataclass(frozen=True)
class SetEntry:
    exercise: Exercise  # with the set's id and points applied
    bank: Bank
    where: str


@dataclass(frozen=True)
class SetRecipe:
    id: str
    title: dict
    languages: tuple[str, ...]
    seed: str | None
    entries: tuple[SetEntry, ...]
    path: str = ""  # "" when made from banks
