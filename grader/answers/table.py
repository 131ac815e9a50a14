"""table: a table (a Routh array), ε written ``epsilon``, ``eps`` or ``ε``.

``compare: "rows"`` (default): each row up to a positive factor (depending on ε only where the
expected row has ε), trailing zeros ignored; ``compare: "signs"``: the sign pattern of the
first column as ε -> 0+ (the first column alone is accepted). In a notebook every sequence is
a table (one row per line).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from grader import parse as P
from grader import pyvalues
from grader.answers.base import AnswerType, SpecValue, Unreadable, ok, wrong
from grader.answers.functions import POINTS, TRIES
from grader.answers.numeric import NotFinite, close, value_at
from grader.answers.reading import exact_number, human, spec_names, symbols_of
from grader.spec import TEXT_OR_ROWS, Schema, one_of

__all__ = ["Table"]


@dataclass(frozen=True)
class TableValue:
    rows: tuple  # tuple of tuples of SymPy expressions


def _strip_zeros(row):
    row = list(row)
    while len(row) > 1 and row[-1] == 0:
        row.pop()
    return row


class Table(AnswerType):
    name = "table"
    schema = Schema(expected=TEXT_OR_ROWS, keys={"compare": one_of("rows", "signs")},
                    partial={"rows": 0.5})
    notes = ("wrong-rows", "wrong-row-count", "wrong-signs")
    spread = True

    def setup(self, p):
        p.opts["compare"] = p.spec.get("compare", "rows")
        p.aliases = {"eps": "epsilon", **p.aliases}

    def _names(self, p):
        names = spec_names(p)
        return None if names is None else names | {"epsilon"}

    def expected_value(self, raw, p):
        if isinstance(raw, str):
            rows = P.parse_table(raw, names=self._names(p), aliases=p.aliases, lang="en")
        else:
            rows = [[P.parse_expr(str(c), names=self._names(p), aliases=p.aliases, lang="en")
                     for c in row] for row in raw]
        if not rows:
            raise SpecValue("empty table")
        table = TableValue(tuple(tuple(r) for r in rows))
        if p.opts["compare"] == "signs":
            extra = symbols_of(table.rows) - {"epsilon"}
            if extra:
                raise SpecValue(f"compare 'signs' needs a numeric table (names {sorted(extra)})")
            self._signs(table, p)
        return table

    def finish(self, p):
        names = symbols_of([p.expected.rows] + [m.value.rows for m in p.mistakes]) | {"epsilon"}
        if p.spec.get("names") is not None:
            names |= spec_names(p)
        p.names = frozenset(names)

    def read(self, text, p, lang):
        rows = P.parse_table(text, names=p.names, aliases=p.aliases, lang=lang)
        if not rows:
            raise Unreadable("empty")
        return TableValue(tuple(tuple(r) for r in rows))

    # first column, signs as epsilon -> 0+
    def _first_column(self, table: TableValue, n_expected: int):
        rows = table.rows
        if len(rows) == 1 and len(rows[0]) == n_expected > 1:
            return list(rows[0])
        return [r[0] for r in rows]

    def _signs(self, table_or_column, p):
        column = table_or_column if isinstance(table_or_column, list) else \
            [r[0] for r in table_or_column.rows]
        eps = sp.Symbol("epsilon")
        signs = []
        for entry in column:
            if entry.free_symbols - {eps}:
                raise Unreadable("not-number")
            found = None
            for small in (sp.Rational(1, 10 ** 9), sp.Rational(1, 10 ** 12)):
                value = entry.xreplace({eps: small})
                try:
                    z = complex(value.evalf(30))
                except (TypeError, ValueError):
                    z = None
                if z is None or not math.isfinite(z.real):
                    continue
                s = 0 if value == 0 else (1 if z.real > 0 else -1 if z.real < 0 else 0)
                found = s
            signs.append(found)
        return signs

    def judge(self, value, target, p):
        n = len(target.rows)
        if p.opts["compare"] == "signs":
            try:
                got = self._signs(self._first_column(value, n), p)
            except Unreadable:
                return wrong("wrong-signs", "wrong-signs")
            want = self._signs(target, p)
            if len(got) != len(want):
                return wrong("wrong-row-count", "wrong-row-count", count=len(got), total=n)
            return ok() if got == want else wrong("wrong-signs", "wrong-signs")
        if len(value.rows) != n:
            return wrong("wrong-row-count", "wrong-row-count", count=len(value.rows), total=n)
        right = [i for i in range(n) if self._row_same(value.rows[i], target.rows[i], p)]
        if len(right) == n:
            return ok()
        wrong_rows = [i + 1 for i in range(n) if i not in right]
        return wrong("wrong-rows", "wrong-rows", p.weight("rows") * len(right) / n,
                     rows=wrong_rows, total=n)

    def _row_same(self, u, v, p) -> bool:
        """u equals c*v for a positive c (c may depend on epsilon and the parameters)."""
        u, v = _strip_zeros(u), _strip_zeros(v)
        if len(u) != len(v):
            return False
        if all(a == b for a, b in zip(u, v)):
            return True
        syms = sorted(set().union(*(e.free_symbols for e in u + v)), key=lambda s: s.name)
        eps = sp.Symbol("epsilon")
        # the factor may depend on epsilon only where the expected row does (-3 - 2/ε may be
        # written -3ε - 2); elsewhere it is a positive constant (so ε is not a multiple of 4)
        constant_factor = not any(e.has(eps) for e in v)
        if constant_factor and any(e.has(eps) for e in u):
            return False
        factors = []
        good = 0
        for i in range(TRIES):
            env = {s: p.point(s, i, "eps" if s.name == "epsilon" else "real") for s in syms}
            try:
                U = [value_at(e, env) for e in u]
                V = [value_at(e, env) for e in v]
            except NotFinite:
                continue
            j = max(range(len(V)), key=lambda k: abs(V[k]))
            if abs(V[j]) == 0:
                if any(abs(x) > p.atol for x in U):
                    return False
            else:
                c = U[j] / V[j]
                if not (c.real > 0 and abs(c.imag) <= 1e-9 * abs(c)):
                    return False
                if not all(abs(x - c * y) <= p.atol + 2 * p.rtol * max(abs(c * y), abs(x))
                           for x, y in zip(U, V)):
                    return False
                if constant_factor and factors and not close(c, factors[0], 2 * p.rtol, 0.0):
                    return False
                factors.append(c)
            good += 1
            if good == POINTS or not syms:
                break
        return good > 0

    def show(self, value, p, lang):
        sep = "; " if lang == "pt" else ", "
        return " | ".join(sep.join(human(e, lang) for e in row) for row in value.rows)

    def numbers(self, spec):
        expected = spec.get("expected")
        if isinstance(expected, list):
            return [exact_number(x) for row in expected for x in row]
        return []

    def python_text(self, value, lang):
        return pyvalues.text_of(value, lang, rows=True)
