"""table: a table (a Routh array), ε written ``epsilon``, ``eps`` or ``ε``.

``compare: "rows"`` (default): each row up to a positive factor (depending on ε only where the
expected row has ε), trailing zeros ignored; ``compare: "signs"``: the sign pattern of the
first column as ε -> 0+ (the first column alone is accepted). In a notebook every sequence is
a table (one row per line).
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import sympy as sp

from grader import parse as P
from grader import pyvalues
from grader.answers import asking
from grader.answers.base import AnswerType, SpecValue, Unreadable, ok, wrong
from grader.answers.functions import POINTS, TRIES
from grader.answers.numeric import NotFinite, close, value_at
from grader.answers.reading import exact_number, human, spec_names, symbols_of
from grader.spec import DEFAULT_PRECISION, TEXT_OR_ROWS, Schema, one_of
from grader.text import human_table

__all__ = ["Table"]


@dataclass(frozen=True)
class TableValue:
    rows: tuple  # tuple of tuples of SymPy expressions


_EXACT = 1e-9  # relative: a scaled row is exact (rounding noise of the sample values only)
_NOT_A_SCALING = 0.05  # a factor this close to 1 (not 1) is a rounded value, not a scaling


def _decimal_digits(r):
    """(significant figures, exponent of the last digit) of a rational typed as a decimal
    (a terminating fraction that is not an integer), or None for an integer or a fraction
    that does not terminate (an exact form)."""
    q = int(r.q)
    if q == 1:
        return None
    twos = fives = 0
    while q % 2 == 0:
        q //= 2
        twos += 1
    while q % 5 == 0:
        q //= 5
        fives += 1
    if q != 1:
        return None
    places = max(twos, fives)
    digits = str(abs(int(r.p) * 10 ** places // int(r.q))).lstrip("0")
    return len(digits), -places


def _monomial_in_eps(pairs) -> bool:
    """Whether the factors c at the values of ε seen so far are a·ε^k for one integer k and
    one a > 0 (a row multiplied by ε, or divided by it)."""
    if len(pairs) < 2:
        return True
    (e1, c1), (e2, c2) = pairs[0], pairs[1]
    try:
        k = cmath.log(c1 / c2).real / cmath.log(e1 / e2).real
    except (ValueError, ZeroDivisionError):
        return False
    if abs(k - round(k)) > 1e-6:
        return False
    k = round(k)
    a0 = c1 / e1 ** k
    return all(abs(c / e ** k - a0) <= 1e-7 * abs(a0) for e, c in pairs)


def _count_key(count: int) -> str:
    return "wrong-row-count-one" if count == 1 else "wrong-row-count"


def _strip_zeros(row):
    row = list(row)
    while len(row) > 1 and row[-1] == 0:
        row.pop()
    return row


def _coefficients(row) -> list:
    """The rational coefficients of a row's entries (in whatever symbols they hold)."""
    return [c for e in row for term in sp.Add.make_args(sp.expand(e))
            for c in [term.as_coeff_Mul()[0]] if c.is_Rational and c != 0]


def _a_simplification(u, v) -> bool:
    """Whether u = c·v (c > 0 constant) is what a student multiplies a row for: c a whole
    number or its inverse, and u then with a leading 1, or with smaller denominators (5 for
    5/3, 4K - 30 for (4K - 30)/5), or as small with smaller numbers (2, K for 12, 6K). 0.6 for
    5/3 (c = 9/25), 2 for 5/3 (c = 6/5) or (K - 128)/12 for (K - 128)/2 simplify nothing:
    wrong rows, not scalings."""
    j = next(k for k, y in enumerate(v) if y != 0)
    c = sp.nsimplify(sp.cancel(u[j] / v[j]))
    if not c.is_Rational or c <= 0 or not (c.p == 1 or c.q == 1):
        return False
    if u[0] == 1:
        return True
    cu, cv = _coefficients(u), _coefficients(v)
    lcm_u, lcm_v = math.lcm(*[int(x.q) for x in cu]), math.lcm(*[int(x.q) for x in cv])
    if lcm_u != lcm_v:
        return lcm_u < lcm_v
    return max((abs(x.p) for x in cu), default=0) < max((abs(x.p) for x in cv), default=0)


class Table(AnswerType):
    name = "table"
    schema = Schema(expected=TEXT_OR_ROWS, keys={"compare": one_of("rows", "signs")},
                    partial={"rows": 0.5})
    notes = ("wrong-rows", "wrong-row-count", "wrong-signs", "epsilon-not-here")
    spread = True
    asks_precision = True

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
            eps = sp.Symbol("epsilon")
            if any(e.has(eps) for r in value.rows for e in r) and \
                    not any(e.has(eps) for r in target.rows for e in r):
                # the signs may come out the same, but a row of zeros is not a zero first entry
                return wrong("epsilon-not-here", "epsilon-not-here")
            if len(got) != len(want):
                return wrong("wrong-row-count", _count_key(len(got)), count=len(got), total=n)
            return ok() if got == want else wrong("wrong-signs", "wrong-signs")
        if len(value.rows) != n:
            return wrong("wrong-row-count", _count_key(len(value.rows)), count=len(value.rows),
                         total=n)
        right: list[int] = []
        for i in range(n):
            last = i == n - 1 and n >= 3
            if (not last and self._row_same(value.rows[i], target.rows[i], p)) or \
                    (last and self._rows_equal(value.rows[i], target.rows[i], p)) or \
                    (i >= 2 and {i - 2, i - 1} <= set(right)
                     and self._computed(value.rows[i - 2], value.rows[i - 1], value.rows[i], p)):
                right.append(i)
        if len(right) == n:
            return ok()
        wrong_rows = [i + 1 for i in range(n) if i not in right]
        return wrong("wrong-rows", "wrong-rows", p.weight("rows") * len(right) / n,
                     rows=wrong_rows, total=n)

    def _row_same(self, u, v, p) -> bool:
        """u is v entry by entry (a decimal rounded to the precision asked, see ``_entry_same``),
        or u equals c*v exactly for a positive c that is a scaling, not a rounding (c may depend
        on epsilon where the expected row does)."""
        if self._rows_equal(u, v, p):
            return True
        u, v = _strip_zeros(u), _strip_zeros(v)
        return len(u) == len(v) and self._scaled(u, v, p)

    def _rows_equal(self, u, v, p) -> bool:
        """u is v entry by entry, trailing zeros ignored (no scaling)."""
        u, v = _strip_zeros(u), _strip_zeros(v)
        return len(u) == len(v) and all(self._entry_same(a, b, p) for a, b in zip(u, v))

    def _computed(self, above2, above, row, p) -> bool:
        """``row`` is what the Routh recurrence gives from the student's own two rows above
        (right ones, maybe scaled): a row scaled by c scales the row two below it by c, so
        1, 12 for 8, 96 makes 169/12 of 338/3 right; the last row (s^0) is checked only so,
        never scaled on its own."""
        a, b = list(above2), list(above)
        if not b or b[0] == 0:
            return False
        width = max(len(a), len(b))
        a, b = a + [0] * (width - len(a)), b + [0] * (width - len(b))
        computed = [sp.cancel((b[0] * a[j + 1] - a[0] * b[j + 1]) / b[0])
                    for j in range(width - 1)]
        if not computed or computed[0] == 0:
            return False  # a special case: the table replaces that row (ε, or the auxiliary's)
        return self._rows_equal(row, computed, p)

    def _entry_same(self, a, b, p) -> bool:
        """One entry against the expected one, without scaling: a number typed as a decimal
        (a terminating fraction that is not an integer) is right when it shows the precision
        asked (3 significant figures by default) and lies within half a unit of its last digit
        or the relative tolerance; an integer or a fraction is compared exactly; an expression
        at sample points within the tolerance."""
        if a == b:
            return True
        if a.is_Rational and b.is_number:
            digits = _decimal_digits(a)
            if digits is None:
                return False  # an exact form (integer, fraction) that is not the value
            try:
                target = complex(b.evalf(30))
            except (TypeError, ValueError):
                return False
            if abs(target.imag) > 1e-12 * max(1.0, abs(target)):
                return False
            wanted = p.precision or DEFAULT_PRECISION
            if digits[0] < wanted:
                return False
            x = float(a)
            half = 0.5 * 10.0 ** digits[1]
            return abs(x - target.real) <= max(half, p.rtol * abs(target.real)) + p.atol
        syms = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
        good = 0
        for i in range(TRIES):
            env = {s: p.point(s, i, "eps" if s.name == "epsilon" else "real") for s in syms}
            try:
                x, y = value_at(a, env), value_at(b, env)
            except NotFinite:
                continue
            if not close(x, y, p.rtol, p.atol):
                return False
            good += 1
            if good == POINTS or not syms:
                break
        return good > 0

    def _scaled(self, u, v, p) -> bool:
        """u = c*v (to rounding noise) for a positive c other than a rounding of 1."""
        syms = sorted(set().union(*(e.free_symbols for e in u + v)), key=lambda s: s.name)
        eps = sp.Symbol("epsilon")
        # the factor may depend on epsilon only where the expected row has it (-3 - 2/ε may be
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
                if not all(abs(x - c * y) <= p.atol + _EXACT * max(abs(c * y), abs(x))
                           for x, y in zip(U, V)):
                    return False
                e_val = next((env[x] for x in env if x.name == "epsilon"), None)
                if not constant_factor and e_val is not None:
                    factors.append((e_val, c))
                    if not _monomial_in_eps(factors):
                        return False  # 2/(3ε + 2) is not a scaling: only c·ε^k is
                    good += 1
                    if good == POINTS:
                        break
                    continue
                if constant_factor:
                    if factors and not close(c, factors[0], _EXACT, 0.0):
                        return False
                    if abs(c - 1) < _NOT_A_SCALING:  # 113 for 338/3 is a rounding, not a scaling
                        return False
                factors.append(c)
            good += 1
            if good == POINTS or not syms:
                break
        return good > 0 and (not constant_factor or _a_simplification(u, v))

    def show(self, value, p, lang):
        """Rows separated by ``; ``, entries by ``, `` (by `` | `` when a shown entry has a
        decimal comma): the table syntax of both languages, read back with one reading."""
        return human_table([[human(e, lang) for e in row] for row in value.rows])

    def numbers(self, spec):
        expected = spec.get("expected")
        if isinstance(expected, list):
            return [exact_number(x) for row in expected for x in row]
        return []

    def moodle(self, spec, lang):
        """Compared by rows, a table of numbers is one number field per entry, each row as the
        algorithm gives it (no row multiplied by a constant). Entries that hold names, or a
        table compared by its signs only, leave the table for the regrade, typed in the table
        syntax on one line (``1, K - 6; 5, K; …``)."""
        expected = spec.get("expected")
        rows = None
        if isinstance(expected, list) and spec.get("compare", "rows") == "rows":
            rows = [[exact_number(str(x)) for x in row] for row in expected]
            if not all(x.is_number and x.is_real for row in rows for x in row):
                rows = None
        if rows is None:
            return asking.for_regrade(spec, self.typed_text(spec, lang).replace("\n", "; "), lang)
        parts: list = []
        for i, row in enumerate(rows, 1):
            if parts:
                parts.append("; ")
            parts.append(self.texts.text("moodle-row", lang, n=i) + ": ")
            for j, x in enumerate(row):
                parts += ([", "] if j else []) + [*asking.numerical(spec, x)]
        parts.append(" " + self.texts.text("moodle-hint", lang, digits=asking.digits(spec)))
        return asking.Asked(tuple(parts), True)

    def python_text(self, value, lang):
        """Every sequence a table, one row per line, entries separated by ``, `` (by `` | ``
        when an entry's text has a comma): the same text in both languages."""
        value = pyvalues.scalar(value)
        if hasattr(value, "tolist") and not isinstance(value, str):
            value = value.tolist()
        if isinstance(value, (list, tuple)):
            rows = []
            for row in list(value)[:1000]:
                row = pyvalues.scalar(row)
                if hasattr(row, "tolist") and not isinstance(row, str):
                    row = row.tolist()
                cells = list(row)[:1000] if isinstance(row, (list, tuple)) else [row]
                rows.append([pyvalues.text_of(x, "en") for x in cells])
            sep = " | " if any("," in c for r in rows for c in r) else ", "
            return "\n".join(sep.join(r) for r in rows)[: pyvalues.MAX_TEXT + 1]
        return pyvalues.text_of(value, lang, rows=True)
