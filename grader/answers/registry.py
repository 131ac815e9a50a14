"""The registry of answer types: one explicit import and one entry per type, in the order
``grader check --type`` lists them. A new type is its module, its texts
(``grader/texts/<name>.yaml``) and one line here.
"""

from __future__ import annotations

from grader import messages as M
from grader.answers import asking
from grader.answers.assignments import Assignments
from grader.answers.base import AnswerType
from grader.answers.choice import Choice
from grader.answers.complex import Complex
from grader.answers.expression import Expression
from grader.answers.integer import Integer
from grader.answers.list import List
from grader.answers.number import Number
from grader.answers.pair import Pair
from grader.answers.polynomial import Polynomial
from grader.answers.set import Set
from grader.answers.table import Table
from grader.answers.tf import TF
from grader.answers.yesno import YesNo

__all__ = ["TYPES", "SCHEMAS", "answer_type", "prompt_precision"]

TYPES: dict[str, AnswerType] = {t.name: t for t in (
    Number(),
    Integer(),
    Complex(),
    List(),
    Expression(),
    TF(),
    Polynomial(),
    Set(),
    Assignments(),
    Choice(),
    YesNo(),
    Table(),
    Pair(),
)}

SCHEMAS = {name: t.schema for name, t in TYPES.items()}


def answer_type(name: str) -> AnswerType:
    """The registered type ``name``; KeyError naming the known ones if there is none."""
    try:
        return TYPES[name]
    except KeyError:
        raise KeyError(f"unknown answer type {name!r} (one of {', '.join(TYPES)})") from None


def prompt_precision(spec: dict, lang: str) -> str:
    """What a sheet's prompt adds to say the precision wanted ("(give 3 significant figures)")
    when the answer is typed as decimals and the spec does not set its own rtol; else ""."""
    kind = TYPES.get(spec.get("type", ""))
    if kind is None or not kind.asks_precision or "rtol" in spec:
        return ""
    return M.catalogue(M.SHARED).text("precision-hint", lang, digits=asking.digits(spec))
