"""Issue 12: no part of a statement (title, text, table, caption) shows another question's
answer of the same exercise.

Over the suite's validation samples of every shipped bank, in both languages:

- every math segment of the title and statement (and each side of an equation in it), read by
  the grader as a student's answer, must not be a right answer to a symbolic question
  (polynomial, transfer function, expression) of the exercise: the grader decides equality, so
  `s^3 + 2s^2 + K` given as `K + 2 s^2 + s^3` is caught (a block the statement gives, such as
  `H(s) = …`, is data: a transfer function equal to it, as the prefilter F = H, is derived);
- a table in the statement whose first two rows are the first rows of a Routh array gives its
  polynomial (the rows interleaved): that polynomial must not be a right answer either;
- the label of the right option of a choice (when it is two words or more, e.g. "caso especial
  II (linha de zeros)") must not appear in the title or statement.
"""

from __future__ import annotations

import re

import pytest

from grader import evaluate
from shipped import SHIPPED, kept_variants

SYMBOLIC = ("polynomial", "tf", "expression")
_MATH = re.compile(r"\$\$(.+?)\$\$|\$(.+?)\$", re.S)
_SIDES = re.compile(r"=|\\quad|\\qquad|,\s|;\s")


def _texts(variant, lang: str) -> list[str]:
    out = [variant.title.get(lang, ""), variant.statement.get(lang, "")]
    out += [(t.caption or {}).get(lang, "") for t in variant.tables]
    return [t for t in out if t]


_BLOCK = re.compile(r"^[A-Z](_\{?\w+\}?)?\(s\)$")  # G(s), H(s), G_c(s): a block given as data


def _math_pieces(text: str) -> list[tuple[str, bool]]:
    """(piece, whether it defines a block) for each side of each math segment."""
    pieces = []
    for m in _MATH.finditer(text):
        segment = (m.group(1) or m.group(2)).strip()
        sides = [p.strip() for p in _SIDES.split(segment)]
        for i, piece in enumerate(sides):
            if piece:
                pieces.append((piece, i > 0 and bool(_BLOCK.match(sides[i - 1]))))
    return pieces


def _table_polynomials(variant) -> list[str]:
    """The polynomial that the first two rows of each statement table spell (s^n first)."""
    out = []
    for table in variant.tables:
        if len(table.rows) < 2:
            continue
        first, second = table.rows[0].cells, table.rows[1].cells
        coefficients = [c for pair in zip(first, second + ("0",) * len(first)) for c in pair]
        coefficients = coefficients[:len(first) + len(second)]
        n = len(coefficients) - 1
        out.append(" + ".join(f"({c}) s^{n - i}" for i, c in enumerate(coefficients)))
    return out


def _right(spec: dict, text: str, lang: str) -> bool:
    try:
        return evaluate(dict(spec), text, lang=lang).correct
    except Exception:  # noqa: BLE001 - a piece the grader cannot take is no leak
        return False


def statement_leaks(variant) -> list[str]:
    leaks = []
    for lang in ("pt", "en"):
        texts = _texts(variant, lang)
        pieces = [p for t in texts for p in _math_pieces(t)]
        pieces += [(p, False) for p in _table_polynomials(variant)]
        lowered = " ".join(texts).casefold()
        for q in variant.questions:
            spec = q.answer
            if spec.get("type") in SYMBOLIC:
                leaks += [f"{variant.exercise}/{variant.key} {lang}: {q.id} is shown as {p!r}"
                          for p, block in pieces
                          if not (block and spec["type"] == "tf") and _right(spec, p, lang)]
            if spec.get("type") == "choice":
                for option in spec.get("options") or ():
                    if option.get("id") != spec.get("expected"):
                        continue
                    label = (option.get("label") or {}).get(lang, "")
                    for phrase in {label, label.split("(")[0].strip()}:
                        if len(phrase.split()) >= 2 and phrase.casefold() in lowered:
                            leaks.append(f"{variant.exercise}/{variant.key} {lang}: {q.id}'s "
                                         f"answer {phrase!r} is in the statement")
    return leaks


@pytest.mark.parametrize("bank_name", SHIPPED)
def test_no_statement_shows_an_answer_of_its_own_exercise(validated, bank_name):
    leaks = [leak for variants in kept_variants(validated(bank_name)).values()
             for variant in variants[:40] for leak in statement_leaks(variant)]
    assert not leaks, f"{len(leaks)} leaks, e.g. " + "; ".join(leaks[:6])
