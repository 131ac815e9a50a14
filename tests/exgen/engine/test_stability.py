"""The exact stability range in one parameter: the notes' example, constructed cases (isolated
excluded point, union of intervals, radical and CRootOf endpoints, degree drop, denominators),
bad input, and the property tests against the numeric oracles."""

from __future__ import annotations

import collections
import random
import time

import pytest
import sympy
from sympy import CRootOf, Rational, Symbol, expand, oo, sqrt

from exgen.model.errors import UserError
from exgen.oracle import check_crossings, check_stability_set
from exgen.engine.stability import RealSet, Span, format_set, stability_range

from gen_stability import random_family
from hurwitz_numeric import grid, hurwitz_at

s = Symbol("s")
K = Symbol("K")


def spans(*pairs):
    return tuple(Span(lo, hi) for lo, hi in pairs)


def crit_map(res):
    return {c.K: (c.omegas, c.kinds, c.boundary) for c in res.critical}


# ---- the notes' example ----------------------------------------------------------------------


def test_notes_example_K_greater_than_15_over_2():
    # 1 + K (s+1) / (s (s-1) (s+6)) = 0  ->  s^3 + 5 s^2 + (K - 6) s + K = 0
    loop = 1 + K * (s + 1) / (s * (s - 1) * (s + 6))
    char = sympy.fraction(sympy.together(loop))[0]
    assert expand(char) == expand(s ** 3 + 5 * s ** 2 + (K - 6) * s + K)
    r = stability_range(char, s, K)
    assert r.set == spans((Rational(15, 2), oo))
    assert r.set_text == "(15/2, oo)"
    cm = crit_map(r)
    assert cm[Rational(15, 2)] == ((sqrt(6) / 2,), ("axis-pair",), True)
    assert cm[0] == ((0,), ("origin",), False)
    assert len(cm) == 2
    col = r.first_column
    assert col[0] == 1 and col[1] == 5 and sympy.simplify(col[2] - (4 * K - 30) / 5) == 0 and col[3] == K
    assert [list(row.entries) for row in r.table.rows][:2] == [[1, K - 6], [5, K]]
    # the typical wrong answers the key lists
    assert r.positive_coefficients() == spans((6, oo))
    assert r.first_column_positive() == spans((Rational(15, 2), oo))
    assert r.ignoring_isolated() == r.set
    assert r.hurwitz_det == 4 * K - 30


# ---- constructed cases -----------------------------------------------------------------------


def test_isolated_excluded_point():
    # (s^2 + (K-1)^2 s + 1)(s + K): at K = 1 an axis pair +-j touches the axis and goes back
    p = expand((s ** 2 + (K - 1) ** 2 * s + 1) * (s + K))
    r = stability_range(p, s, K)
    assert r.set == spans((0, 1), (1, oo))
    assert r.set_text == "(0, 1) U (1, oo)"
    cm = crit_map(r)
    assert cm[1] == ((1,), ("axis-pair",), True)
    assert cm[0][1] == ("origin",)
    assert r.ignoring_isolated() == spans((0, oo))
    assert check_stability_set(p, s, K, r.set).ok
    assert not check_stability_set(p, s, K, r.ignoring_isolated()).ok


def test_union_of_two_separated_intervals():
    p = expand((s + K ** 2 - 1) * (s + 4 - K) * (s ** 2 + s + 3))
    r = stability_range(p, s, K)
    assert r.set == spans((-oo, -1), (1, 4))
    assert r.set_text == "(-oo, -1) U (1, 4)"
    assert all(c.kinds == ("origin",) and c.omegas == (0,) for c in r.critical)


def test_radical_endpoints_from_quadratic_coefficient():
    r = stability_range(s ** 3 + s ** 2 + (K ** 2 - 2) * s + 3, s, K)
    assert r.set == spans((-oo, -sqrt(5)), (sqrt(5), oo))
    cm = crit_map(r)
    assert cm[sqrt(5)] == ((sqrt(3),), ("axis-pair",), True)
    assert cm[-sqrt(5)] == ((sqrt(3),), ("axis-pair",), True)


def test_radical_endpoints_from_a_quadratic_factor_of_delta():
    # a1 a2 - a3 = 2 (K + 1) - K^2 = 0  ->  K = 1 +- sqrt(3); a3 = K^2 touches 0 at K = 0
    r = stability_range(s ** 3 + 2 * s ** 2 + (K + 1) * s + K ** 2, s, K)
    assert r.set == spans((1 - sqrt(3), 0), (0, 1 + sqrt(3)))
    assert r.set_text == "(1 - sqrt(3), 0) U (0, 1 + sqrt(3))"
    w = dict((c.K, c.omegas) for c in r.critical)[1 + sqrt(3)]
    assert len(w) == 1 and sympy.simplify(w[0] ** 2 - (2 + sqrt(3))) == 0
    assert check_crossings(s ** 3 + 2 * s ** 2 + (K + 1) * s + K ** 2, s, K, r.critical) == []


def test_crootof_endpoint_and_frequency():
    p = s ** 3 + 3 * s ** 2 + (K ** 3 - 2) * s + 1
    r = stability_range(p, s, K)
    (sp,) = r.set
    assert isinstance(sp.lo, CRootOf) and sp.hi == oo
    assert sympy.simplify(sp.lo - (Rational(7, 3)) ** Rational(1, 3)) == 0
    (c,) = r.critical
    assert c.kinds == ("axis-pair",) and c.omegas == (sqrt(3) / 3,)
    assert check_crossings(p, s, K, r.critical) == []


def test_algebraic_critical_gain_of_degree_three():
    # Delta_2 = 2 K (K^2 + 1) - 1 has one real root: a cubic CRootOf; w^2 = (K^2 + 1) there
    p = s ** 3 + 2 * K * s ** 2 + (K ** 2 + 1) * s + 1
    r = stability_range(p, s, K)
    assert check_stability_set(p, s, K, r.set).ok
    assert check_crossings(p, s, K, r.critical) == []
    ax = [c for c in r.critical if "axis-pair" in c.kinds]
    assert ax and all(c.exact for c in ax) and isinstance(ax[0].K, CRootOf)


def numeric_disagreements(p, r, lo=-4, hi=4, n=400) -> list:
    """K where membership in r.set differs from numeric roots (numpy / mpmath): a grid of exact
    rationals plus every exact critical point (degree drops included); grid points within 1e-6
    of a critical point are left to the exact points."""
    crit = [c.K for c in r.critical]
    near = [float(c) for c in crit]
    bad = []
    for k in grid(lo, hi, n) + crit:
        if k not in crit and any(abs(float(k) - c) < 1e-6 for c in near):
            continue
        if RealSet(r.set).contains(k) != hurwitz_at(p, s, {K: k}):
            bad.append(k)
    return bad


def closed(lo, hi, lo_closed, hi_closed):
    return Span(lo, hi, lo_closed, hi_closed)


# the sets written by hand: for K with a0(K) != 0 the notes' cubic conditions (a0, a1, a3 of one
# sign and a1 a2 > a0 a3), and at a0(K*) = 0 the polynomial of lower degree on its own
@pytest.mark.parametrize("p, expected", [
    # 0 < K < 1, and K = 0 gives s^2 + s + 1: [0, 1) (the example)
    (K * s ** 3 + s ** 2 + s + 1, [closed(0, 1, True, False)]),
    # -K^2 > 0 never; K = 0 gives s^2 + s + 1: {0}
    (-K ** 2 * s ** 3 + s ** 2 + s + 1, [closed(0, 0, True, True)]),
    # 2 < K^2 < 3, and K^2 = 2 gives s^2 + s + 1: radical endpoints included
    ((K ** 2 - 2) * s ** 3 + s ** 2 + s + 1,
     [closed(-sqrt(3), -sqrt(2), False, True), closed(sqrt(2), sqrt(3), True, False)]),
    # K = sqrt(2) gives sqrt(2) s^2 + s + 1 (in), K = -sqrt(2) gives -sqrt(2) s^2 + s + 1 (out);
    # for K^2 > 2: K > 0 and K > K^2 - 2, so sqrt(2) < K < 2
    ((K ** 2 - 2) * s ** 3 + K * s ** 2 + s + 1, [closed(sqrt(2), 2, True, False)]),
    # (K - 1)^2 > 0 off K = 1, and K = 1 gives s + 1: every K
    ((K - 1) ** 2 * s ** 2 + s + 1, [closed(-oo, oo, False, False)]),
    ((K - 1) * s ** 2 + s + 1, [closed(1, oo, True, False)]),
    # (s + 1)(K s^2 + 1): an axis pair for K > 0, a real root > 0 for K < 0; K = 0 gives s + 1
    (K * s ** 3 + K * s ** 2 + s + 1, [closed(0, 0, True, True)]),
    # K = 0 gives the constant 1: no roots, so none outside the open left half plane
    (K * s + 1, [closed(0, oo, True, False)]),
])
def test_degree_drop_point_is_in_the_set_when_the_lower_degree_polynomial_is_hurwitz(p, expected):
    r = stability_range(p, s, K)
    assert r.set == RealSet(expected)
    assert numeric_disagreements(p, r) == []
    assert check_stability_set(p, s, K, r.set).ok
    drops = {d.K: d for d in r.degree_drops}
    assert drops and all(c.in_set == drops[c.K].stable for c in r.critical if c.K in drops)
    for d in drops.values():  # the lower-degree polynomial, recomputed by substitution
        assert expand(d.poly - expand(p.subs(K, d.K))) == 0
        assert d.stable == hurwitz_at(d.poly, s, {})
    # K generic (the degree kept): the same set without the degree-drop points
    assert r.generic_set == RealSet(expected).difference(RealSet([Span(k, k, True, True) for k in drops]))


def test_degree_drop_boundary_flags():
    r = stability_range(K * s ** 3 + s ** 2 + s + 1, s, K)
    c0 = next(c for c in r.critical if c.K == 0)
    assert c0.kinds == ("degree-drop",) and c0.in_set and c0.boundary
    r = stability_range((K - 1) ** 2 * s ** 2 + s + 1, s, K)
    (c1,) = r.critical
    assert c1.in_set and not c1.boundary  # inside (-oo, oo)


def test_denominators_in_K_are_excluded():
    # s^3 + s^2/K + K s + 1: needs 1/K > 0, K > 0 and (1/K) K > 1: never
    assert stability_range(s ** 3 + s ** 2 / K + K * s + 1, s, K).set == ()
    # s^2 + s/(K - 2) + 1: stable for K > 2; K = 2 is undefined
    r = stability_range(s ** 2 + s / (K - 2) + 1, s, K)
    assert r.set == spans((2, oo))
    assert dict((c.K, c.kinds) for c in r.critical)[2] == ("undefined",)
    # a removable-looking factor still excludes its zero: (K^2 - 1)/(K - 1) is undefined at 1
    r = stability_range(s ** 2 + (K ** 2 - 1) / (K - 1) * s + 1, s, K)
    assert r.set == spans((-1, 1), (1, oo))


def test_common_factor_in_K_vanishes():
    # every coefficient has the factor (K - 3): the polynomial is zero at K = 3
    r = stability_range(expand((K - 3) * (s ** 2 + 2 * s + K)), s, K)
    assert r.set == spans((0, 3), (3, oo))
    assert dict((c.K, c.kinds) for c in r.critical)[3] == ("vanishes",)


def test_empty_when_delta_or_constant_vanish_identically():
    assert stability_range(s ** 4 + 2 * s ** 2 + K, s, K).set == ()  # Delta_3 = 0 for every K
    assert stability_range(s ** 3 + s ** 2 + K * s, s, K).set == ()  # a root at 0 for every K
    r = stability_range(s ** 3 + K * s ** 2 + s + K, s, K)  # (s^2 + 1)(s + K)
    assert r.set == ()


def test_whole_line_and_format():
    r = stability_range(s ** 2 + 2 * s + K ** 2 + 1, s, K)
    assert r.set == spans((-oo, oo)) and r.critical == ()
    assert format_set(()) == "EmptySet"


def test_first_order():
    r = stability_range(s + K - 2, s, K)
    assert r.set == spans((2, oo))
    r = stability_range(K * s + 1, s, K)
    assert r.set == (Span(0, oo, True, False),)  # K = 0: the constant 1 (no roots)


def test_other_symbol_names():
    x, a = Symbol("x"), Symbol("a")
    r = stability_range(x ** 3 + 5 * x ** 2 + (a - 6) * x + a, x, a)
    assert r.set == spans((Rational(15, 2), oo))


@pytest.mark.parametrize("bad", [
    s ** 2 + K * s + Symbol("T"),  # two parameters
    1 / s + K,  # not a polynomial in s
    sympy.Integer(0),
    K + 1,  # constant in s
    s ** 2 + 0.5 * K * s + 1,  # float
    (s + K) / (s + 1),
])
def test_bad_input_one_line(bad):
    with pytest.raises(UserError) as ei:
        stability_range(bad, s, K)
    assert "\n" not in str(ei.value)


def test_deterministic():
    p = s ** 4 + 2 * s ** 3 + 3 * s ** 2 + K * s + K ** 2
    a, b = stability_range(p, s, K), stability_range(p, s, K)
    assert a.set_text == b.set_text and repr(a.critical) == repr(b.critical)
    assert a.set_text == "(0, 6/5)"


# ---- property tests against the oracles -------------------------------------------------------


def _property_sets(n: int, seed: int):
    rng = random.Random(seed)
    bad, labels, shapes = [], collections.Counter(), collections.Counter()
    for _ in range(n):
        p, label = random_family(rng)
        labels[label] += 1
        r = stability_range(p, s, K, table=False)
        shapes["empty" if not r.set else f"{len(r.set)} span(s)"] += 1
        shapes["isolated point"] += r.ignoring_isolated() != r.set
        chk = check_stability_set(p, s, K, r.set)
        if not chk.ok or chk.inconclusive:
            bad.append((p, r.set_text, chk.problems[:3], chk.inconclusive[:3]))
    return bad, labels, shapes


def _property_crossings(n: int, seed: int):
    rng = random.Random(seed)
    bad, kinds = [], collections.Counter()
    for _ in range(n):
        p, _label = random_family(rng)
        r = stability_range(p, s, K, table=False)
        for c in r.critical:
            for k in c.kinds:
                kinds[k] += 1
            kinds["inexact"] += not c.exact
        probs = check_crossings(p, s, K, r.critical)
        if probs:
            bad.append((p, probs[:3]))
    return bad, kinds


def test_stability_range_vs_oracle():
    t0 = time.perf_counter()
    bad, labels, shapes = _property_sets(400, seed=4242)
    print(f"\nstability sets vs oracle: 400 cases in {time.perf_counter() - t0:.1f}s; {dict(labels)}; {dict(shapes)}")
    assert not bad, bad[:5]


def test_critical_frequencies_vs_oracle():
    t0 = time.perf_counter()
    bad, kinds = _property_crossings(400, seed=99)
    print(f"\ncrossing frequencies vs oracle: 400 cases in {time.perf_counter() - t0:.1f}s; {dict(kinds)}")
    assert not bad, bad[:5]


def test_table_in_K_first_column_matches_stability_at_samples():
    # the table in K is display material; check it at rational points against the exact range
    rng = random.Random(5)
    from exgen.engine.routh import is_hurwitz

    for _ in range(150):
        p, _label = random_family(rng)
        r = stability_range(p, s, K)
        if r.table.special_cases:  # epsilon, zero rows or s^k removed: not a plain first column
            continue
        for x in (Rational(-7, 2), Rational(-1, 3), Rational(1, 2), 2, Rational(13, 3), 9):
            col = [sympy.sympify(e).subs(K, x) for e in r.first_column]
            if any(not v.is_finite for v in col) or any(v == 0 for v in col):
                continue
            first_col_ok = all(v > 0 for v in col) or all(v < 0 for v in col)
            assert first_col_ok == is_hurwitz(sympy.expand(r.poly.subs(K, x)), s), (p, x)


@pytest.mark.slow
def test_stability_range_vs_oracle_many():
    bad, labels, shapes = _property_sets(5000, seed=2024)
    print(f"\nstability sets vs oracle: 5000 cases; {dict(labels)}; {dict(shapes)}")
    assert not bad, bad[:5]


@pytest.mark.slow
def test_critical_frequencies_vs_oracle_many():
    bad, kinds = _property_crossings(5000, seed=2025)
    print(f"\ncrossing frequencies vs oracle: 5000 cases; {dict(kinds)}")
    assert not bad, bad[:5]
