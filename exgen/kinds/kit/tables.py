"""Routh tables (exgen.engine.routh.routh_table) as a variant shows them and as a key expects them."""

from __future__ import annotations

import sympy

from exgen.kinds.kit.notation import fmt, latex, latex_poly, row_label
from exgen.kinds.kit.text import Catalogue
from exgen.model.memo import Memo
from exgen.model.variant import Table, TableRow

TEXTS = Catalogue.beside(__file__)

_ENTRIES = Memo(20000)


def entry(e):
    """(factored entry, its LaTeX), memoized (the same entries recur in a build)."""
    def compute():
        f = sympy.factor(e) if e.free_symbols else e
        return f, latex(f)

    return _ENTRIES.get((type(e), e), compute)  # structural equality, as srepr


def table_view(languages, tab, caption: dict | None = None) -> Table:
    """The table as a variant Table, with a note on every row that is not computed the regular
    way (epsilon, derivative of the auxiliary polynomial)."""
    aux_by_power = {apow - 1: (aux, der) for apow, aux, der in tab.auxiliaries}
    rows = []
    for r in tab.rows:
        note = None
        if r.how == "epsilon":
            note = TEXTS.text("notes.epsilon", languages)
        elif r.how == "auxiliary-derivative":
            aux, der = aux_by_power.get(r.power, (None, None))
            if aux is not None:
                note = TEXTS.text("notes.auxiliary", languages, A=latex_poly(aux, tab.s), dA=latex_poly(der, tab.s))
            else:  # pragma: no cover - the engine always records the auxiliary polynomial
                note = TEXTS.text("notes.zero_row", languages)
        rows.append(TableRow(row_label(r.power), tuple(entry(e)[1] for e in r.entries), note=note))
    return Table(rows=tuple(rows), caption=caption)


def blank_table(languages, tab, *, coefficients: bool = True) -> Table:
    """The table to complete: the two coefficient rows (only with `coefficients`: they give the
    characteristic polynomial away where that is asked), the other rows blank."""
    rows = []
    for i, r in enumerate(tab.rows):
        cells = r.computed if i < 2 and coefficients else ("",) * len(r.entries)
        rows.append(TableRow(row_label(r.power), tuple(latex(c) if c != "" else "" for c in cells)))
    return Table(rows=tuple(rows), caption=TEXTS.text("to_complete", languages))


def table_expected(tab) -> list[list[str]]:
    """The table as a key expects it: one list of entries (grader syntax) per row."""
    return [[fmt(entry(e)[0]) for e in r.entries] for r in tab.rows]


def table_solution(tab) -> str:
    """The table as display math, for a worked solution."""
    lines = []
    for r in tab.rows:
        cells = " & ".join(entry(e)[1] for e in r.entries)
        lines.append(f"{row_label(r.power)}: & {cells}")
    return "$$\\begin{array}{l" + "c" * max(len(r.entries) for r in tab.rows) + "} " + " \\\\ ".join(lines) + " \\end{array}$$"
