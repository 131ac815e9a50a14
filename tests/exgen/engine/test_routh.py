"""The exact Routh engine: the notes' examples, tricky cases, bad input, and the property test
against the numeric oracle (root counts from computed roots)."""

from __future__ import annotations

import collections
import random
import time

import pytest
import sympy
from sympy import I, Poly, Rational, Symbol, expand

from exgen.model.errors import UserError
from exgen.oracle import count_roots_numeric
from exgen.engine.routh import (EPSILON, CaseI, CaseII, OriginRoots, RootCounts, axis_roots_gcd,
                         is_hurwitz, root_counts, routh_table)

from gen_routh import random_poly

s = Symbol("s")
K = Symbol("K")
eps = EPSILON


def rows(table):
    return [(r.power, list(r.entries)) for r in table.rows]


def same(a, b):
    return sympy.simplify(sympy.sympify(a) - sympy.sympify(b)) == 0


# ---- the notes' examples ---------------------------------------------------------------------


def test_notes_one_element_zero_row_is_case_II_and_marginal():
    t = routh_table(s ** 3 + 2 * s ** 2 + s + 2)
    assert rows(t) == [(3, [1, 1]), (2, [2, 2]), (1, [4]), (0, [2])]
    assert [r.how for r in t.rows] == ["coefficients", "coefficients", "auxiliary-derivative", "computed"]
    assert t.rows[2].computed == (0,)
    (case,) = t.special_cases
    assert isinstance(case, CaseII) and case.power == 1
    assert case.aux == 2 * s ** 2 + 2 and case.derivative == 4 * s
    assert case.roots == ((-I, 1), (I, 1))
    assert not t.has_epsilon
    assert t.counts == RootCounts(rhp=0, jw=2, lhp=1, jw_simple=True)
    assert t.counts.marginal and not t.counts.stable
    assert t.sign_changes == 0


def test_notes_case_I_epsilon():
    t = routh_table(s ** 3 - 3 * s + 2)
    assert t.has_epsilon and t.epsilon == eps
    assert [r.power for r in t.rows] == [3, 2, 1, 0]
    col = t.first_column
    assert col[0] == 1 and col[1] == eps and same(col[2], -3 - 2 / eps) and col[3] == 2
    assert t.rows[1].how == "epsilon" and t.rows[1].computed == (0, 2)
    assert t.signs == (1, 1, -1, 1)
    assert t.sign_changes == 2
    assert [type(c) for c in t.special_cases] == [CaseI] and t.special_cases[0].power == 2
    assert t.counts == RootCounts(rhp=2, jw=0, lhp=1, jw_simple=True)
    assert t.counts.verdict == "unstable"


def test_notes_case_II_fifth_order():
    t = routh_table(s ** 5 + 2 * s ** 4 + 24 * s ** 3 + 48 * s ** 2 - 25 * s - 50)
    assert rows(t) == [(5, [1, 24, -25]), (4, [2, 48, -50]), (3, [8, 96]), (2, [24, -50]),
                       (1, [Rational(338, 3)]), (0, [-50])]
    (case,) = t.special_cases
    assert case.power == 3
    assert case.aux == 2 * s ** 4 + 48 * s ** 2 - 50
    assert case.derivative == 8 * s ** 3 + 96 * s
    assert sorted(case.roots, key=str) == sorted([(-1, 1), (1, 1), (-5 * I, 1), (5 * I, 1)], key=str)
    assert t.sign_changes == 1
    assert t.counts == RootCounts(rhp=1, jw=2, lhp=2, jw_simple=True)
    assert not t.counts.stable and not t.counts.marginal


def test_notes_case_II_third_order():
    t = routh_table(s ** 3 + 2 * s ** 2 - s - 2)
    assert rows(t) == [(3, [1, -1]), (2, [2, -2]), (1, [4]), (0, [-2])]
    (case,) = t.special_cases
    assert case.aux == 2 * s ** 2 - 2 and case.derivative == 4 * s
    assert case.roots == ((-1, 1), (1, 1))
    assert t.counts == RootCounts(rhp=1, jw=0, lhp=2, jw_simple=True)


def test_notes_table_in_K():
    t = routh_table(s ** 3 + 5 * s ** 2 + (K - 6) * s + K, s, params=(K,))
    r = rows(t)
    assert [p for p, _ in r] == [3, 2, 1, 0]
    assert r[0][1] == [1, K - 6] and r[1][1] == [5, K]
    assert same(r[2][1][0], (4 * K - 30) / 5) and r[3][1] == [K]
    assert t.counts is None and t.signs is None


# ---- tricky exact cases ----------------------------------------------------------------------


def test_repeated_axis_roots_are_not_marginal():
    t = routh_table(expand((s ** 2 + 1) ** 2 * (s + 1)))
    assert t.counts == RootCounts(rhp=0, jw=4, lhp=1, jw_simple=False)
    assert not t.counts.marginal and t.counts.verdict == "unstable"
    assert [c.kind for c in t.special_cases] == ["II", "II"]  # nested zero rows
    assert t.special_cases[0].aux == s ** 4 + 2 * s ** 2 + 1
    assert t.special_cases[1].aux == s ** 2 + 1


def test_triple_axis_pair_nested_three_times():
    t = routh_table(expand((s ** 2 + 1) ** 3 * (s + 2)))
    assert [c.power for c in t.special_cases] == [5, 3, 1]
    assert t.counts == RootCounts(rhp=0, jw=6, lhp=1, jw_simple=False)


def test_nested_zero_rows_off_the_axis():
    # (s^2 - 1)^2: symmetric real roots, repeated: nested zero rows, no axis root
    t = routh_table(expand((s ** 2 - 1) ** 2))
    assert [c.kind for c in t.special_cases] == ["II", "II"]
    assert t.counts == RootCounts(rhp=2, jw=0, lhp=2, jw_simple=True)


def test_roots_at_origin_with_multiplicity():
    t = routh_table(expand(s ** 3 * (s + 1)))
    assert isinstance(t.special_cases[0], OriginRoots) and t.special_cases[0].multiplicity == 3
    assert t.origin_multiplicity == 3
    assert t.counts == RootCounts(rhp=0, jw=3, lhp=1, jw_simple=False)
    t = routh_table(expand(s * (s + 1) * (s + 2)))
    assert t.counts == RootCounts(rhp=0, jw=1, lhp=2, jw_simple=True) and t.counts.marginal
    t = routh_table(expand(s * (s - 3) * (s ** 2 + 4)))
    assert t.counts == RootCounts(rhp=1, jw=3, lhp=0, jw_simple=True)
    # s = 0 double together with a simple axis pair: not marginal
    assert not root_counts(expand(s ** 2 * (s ** 2 + 1))).marginal
    assert root_counts(s ** 4) == RootCounts(rhp=0, jw=4, lhp=0, jw_simple=False)


def test_case_I_then_zero_row_in_the_limit():
    # (s^2 + 1)(s^3 + s + 1): epsilon at s^4; the s^1 row is eps^2/(...) -> 0: a row of zeros in
    # the limit. Taking its sign would miss the axis pair (2 RHP + 3 LHP: wrong).
    t = routh_table(s ** 5 + 2 * s ** 3 + s ** 2 + s + 1)
    kinds = [c.kind for c in t.special_cases]
    assert kinds == ["I", "II"]
    case2 = t.special_cases[1]
    assert case2.in_limit and case2.aux == s ** 2 + 1 and case2.roots == ((-I, 1), (I, 1))
    assert t.counts == RootCounts(rhp=2, jw=2, lhp=1, jw_simple=True)


def test_case_II_then_case_I():
    t = routh_table(s ** 4 + 1)
    assert [c.kind for c in t.special_cases] == ["II", "I"]
    assert t.counts == RootCounts(rhp=2, jw=0, lhp=2, jw_simple=True)
    assert len(t.special_cases[0].roots) == 4


def test_two_consecutive_zero_first_elements():
    t = routh_table(-s ** 5 + 3 * s - 2)
    assert [(c.kind, c.power) for c in t.special_cases] == [("I", 4), ("I", 3)]
    assert t.counts == RootCounts(rhp=2, jw=0, lhp=3, jw_simple=True)


def test_low_degrees():
    assert root_counts(s + 1) == RootCounts(0, 0, 1, True)
    assert root_counts(s - 1) == RootCounts(1, 0, 0, True)
    assert root_counts(s) == RootCounts(0, 1, 0, True)
    assert root_counts(-3 * s) == RootCounts(0, 1, 0, True)
    assert root_counts(s ** 2 + 1).marginal
    assert root_counts(s ** 2 + s + 1).stable
    assert root_counts(s ** 2 - s + 1) == RootCounts(2, 0, 0, True)
    assert root_counts(s ** 2 - 1) == RootCounts(1, 0, 1, True)
    assert root_counts(s ** 2) == RootCounts(0, 2, 0, False)
    t = routh_table(2 * s + 3)
    assert rows(t) == [(1, [2]), (0, [3])] and t.counts.stable


def test_negative_leading_coefficient_and_rationals():
    assert root_counts(-(s ** 3 + 2 * s ** 2 + 3 * s + 1)).stable
    assert root_counts(Rational(1, 3) * s ** 2 + Rational(1, 2) * s + 7).stable
    assert is_hurwitz(-(s + 1) * (s + 2))


def test_inputs_forms():
    assert root_counts(Poly(s ** 2 + 2 * s + 1, s)).stable
    assert root_counts([1, 2, 1]).stable
    x = Symbol("x")
    assert root_counts(x ** 2 + 1).marginal  # the single free symbol is the variable
    assert routh_table([1, 2, 1, 2]).counts.marginal


@pytest.mark.parametrize("bad", [
    0, sympy.Integer(5), 1 / s, s ** 2 + K * s + 1, s ** 2 + 0.5 * s + 1, (s + 1) / (s + 2),
    [0, 1, 2], [0, 0, 0], [], s ** 2 + I * s,
])
def test_bad_input_is_one_line_user_error(bad):
    with pytest.raises(UserError) as ei:
        root_counts(bad, s)
    assert "\n" not in str(ei.value) and str(ei.value)


def test_bad_table_input():
    with pytest.raises(UserError):
        routh_table(sympy.Integer(0), s)
    with pytest.raises(UserError):
        routh_table(s ** 2 + K * s + Symbol("T"), s, params=(K,))
    with pytest.raises(UserError):
        routh_table(s ** 2 + EPSILON * s + 1, s)


def test_axis_gcd_check_agrees():
    for p in [(s ** 2 + 1) ** 2 * (s + 1), s * (s ** 2 + 4), s ** 3 + 2 * s ** 2 + s + 2, (s + 1) ** 3]:
        P = Poly(expand(p), s)
        n, simple = axis_roots_gcd(P)
        c = root_counts(P)
        assert (n, simple) == (c.jw, c.jw_simple)


def test_is_hurwitz_examples():
    assert is_hurwitz(expand((s + 1) * (s + 2) * (s + 3) * (s ** 2 + s + 5)))
    assert not is_hurwitz(s ** 3 + 2 * s ** 2 + s + 2)
    assert not is_hurwitz(s ** 4 + s ** 3 + s ** 2 + s + 1)  # a zero in the first column
    assert not is_hurwitz(s ** 3 + s ** 2 + 2)  # missing coefficient


def test_table_is_deterministic():
    p = s ** 5 + 2 * s ** 4 + 24 * s ** 3 + 48 * s ** 2 - 25 * s - 50
    a, b = routh_table(p), routh_table(p)
    assert repr(a.rows) == repr(b.rows) and repr(a.special_cases) == repr(b.special_cases)


# ---- property test against the oracle ---------------------------------------------------------


def _run_property(n_cases: int, seed: int):
    rng = random.Random(seed)
    freq = collections.Counter()
    bad = []
    for _ in range(n_cases):
        p = random_poly(rng)
        exact = root_counts(p)
        table = routh_table(p)  # checks itself against two independent exact counts
        num = count_roots_numeric(p.all_coeffs())
        if (exact.rhp, exact.jw, exact.lhp, exact.jw_simple) != (num.rhp, num.jw, num.lhp, num.jw_simple):
            bad.append((p.as_expr(), exact, num))
        if table.counts != exact:
            bad.append((p.as_expr(), "table", table.counts, exact))
        if is_hurwitz(p) != exact.stable:
            bad.append((p.as_expr(), "is_hurwitz", exact))
        kinds = {c.kind for c in table.special_cases}
        freq["origin"] += "origin" in kinds
        freq["case I"] += "I" in kinds
        freq["case II"] += "II" in kinds
        freq["zero row in the limit"] += any(getattr(c, "in_limit", False) for c in table.special_cases)
        freq["nested zero rows"] += sum(1 for c in table.special_cases if c.kind == "II") >= 2
        freq["repeated axis roots"] += exact.jw > 0 and not exact.jw_simple
        freq["marginal"] += exact.marginal
        freq["stable"] += exact.stable
    return bad, freq


def _report(freq, n):
    return ", ".join(f"{k}: {100 * v / n:.1f}%" for k, v in sorted(freq.items()))


def test_root_counts_vs_oracle():
    n = 500
    t0 = time.perf_counter()
    bad, freq = _run_property(n, seed=20240501)
    print(f"\nroot counts vs oracle, {n} cases in {time.perf_counter() - t0:.1f}s; {_report(freq, n)}")
    assert not bad, bad[:5]
    assert freq["case I"] >= 0.04 * n and freq["case II"] >= 0.3 * n and freq["origin"] >= 0.2 * n


@pytest.mark.slow
def test_root_counts_vs_oracle_many():
    n = 10000
    bad, freq = _run_property(n, seed=777)
    print(f"\nroot counts vs oracle, {n} cases; {_report(freq, n)}")
    assert not bad, bad[:5]
