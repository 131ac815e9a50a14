"""The Routh / stability oracles themselves: they must be right on known cases and must catch
wrong answers (an oracle that always agrees checks nothing)."""

from __future__ import annotations

from fractions import Fraction

import pytest
from pathlib import Path
from sympy import Poly, Rational, Symbol, expand, oo, sqrt

from exgen.oracle import (OracleInconclusive, axis_frequencies_numeric,
                          check_crossings, check_stability_set, count_roots_numeric)
from exgen.engine.stability import CriticalPoint, Span

s = Symbol("s")
K = Symbol("K")


def coeffs(e):
    return Poly(expand(e), s).all_coeffs()


def counts(e):
    c = count_roots_numeric(coeffs(e))
    return (c.rhp, c.jw, c.lhp, c.jw_simple)


def test_oracle_does_not_import_the_exact_engine():
    import exgen.oracle as o

    src = "\n".join(f.read_text(encoding="utf-8") for f in sorted(Path(o.__file__).parent.rglob("*.py")))
    for mod in ("exgen.engine.routh", "exgen.engine.stability", "from .routh", "from .stability"):
        assert mod not in src.replace("no import of exgen.engine.routh, exgen.engine.stability", "")


@pytest.mark.parametrize("poly, expected", [
    (s ** 3 + 2 * s ** 2 + s + 2, (0, 2, 1, True)),
    (s ** 3 - 3 * s + 2, (2, 0, 1, True)),
    (s ** 5 + 2 * s ** 4 + 24 * s ** 3 + 48 * s ** 2 - 25 * s - 50, (1, 2, 2, True)),
    (s ** 3 + 2 * s ** 2 - s - 2, (1, 0, 2, True)),
    ((s ** 2 + 1) ** 2 * (s + 1), (0, 4, 1, False)),
    ((s ** 2 + 1) ** 3 * (s - 2), (1, 6, 0, False)),
    (s ** 3 * (s + 1), (0, 3, 1, False)),
    ((s + 1) ** 8, (0, 0, 8, True)),
    ((s - 1) ** 4 * (s ** 2 + 4), (4, 2, 0, True)),
    (s ** 4 + 1, (2, 0, 2, True)),
    (s + 1, (0, 0, 1, True)),
])
def test_counts_on_known_polynomials(poly, expected):
    assert counts(poly) == expected


def test_accepts_fractions_ints_and_sympy():
    assert count_roots_numeric([Fraction(1, 2), 1, Rational(1, 3)]).stable
    assert count_roots_numeric([1, 0, 1]).marginal
    with pytest.raises(TypeError):
        count_roots_numeric([1.5, 1])
    with pytest.raises(ValueError):
        count_roots_numeric([0, 3])


def test_inconclusive_rather_than_guessing():
    # a root with real part 1e-20: the oracle must not call it an axis root nor a side at the
    # float level; with 150 digits it is clearly off the axis (> 1e-60 but < 1e-8 is undecided)
    e = Rational(1, 10 ** 20)
    p = expand((s - e) ** 2 + 1)  # roots 1e-20 +- j
    with pytest.raises(OracleInconclusive):
        count_roots_numeric(coeffs(p))


# ---- stability sets ---------------------------------------------------------------------------

NOTES = s ** 3 + 5 * s ** 2 + (K - 6) * s + K


def test_set_check_accepts_the_right_answer():
    chk = check_stability_set(NOTES, s, K, [Span(Rational(15, 2), oo)])
    assert chk.ok and not chk.inconclusive and chk.points > 5


@pytest.mark.parametrize("wrong", [
    [Span(Rational(15, 2) + Rational(1, 10 ** 6), oo)],  # endpoint a bit off
    [Span(7, oo)],
    [Span(6, oo)],  # the positive-coefficients answer
    [Span(0, oo)],
    [Span(Rational(15, 2), 100)],  # a finite upper end that is not there
    [],
    [Span(Rational(15, 2), oo, lo_closed=True)],  # closed at a marginal point
])
def test_set_check_rejects_wrong_answers(wrong):
    assert not check_stability_set(NOTES, s, K, wrong).ok


def test_set_check_finds_a_missed_isolated_point():
    p = expand((s ** 2 + (K - 1) ** 2 * s + 1) * (s + K))
    assert check_stability_set(p, s, K, [Span(0, 1), Span(1, oo)]).ok
    chk = check_stability_set(p, s, K, [Span(0, oo)])
    assert not chk.ok and any("excluded point" in m or "not stable" in m for m in chk.problems)
    # isolated point off a grid node
    p = expand((s ** 2 + (K - Rational(7, 3)) ** 2 * s + 1) * (s + 1))
    assert check_stability_set(p, s, K, [Span(-oo, Rational(7, 3)), Span(Rational(7, 3), oo)]).ok
    assert not check_stability_set(p, s, K, [Span(-oo, oo)]).ok


def test_set_check_finds_a_missed_interval():
    p = expand((s + K ** 2 - 1) * (s + 4 - K) * (s ** 2 + s + 3))
    assert check_stability_set(p, s, K, [Span(-oo, -1), Span(1, 4)]).ok
    assert not check_stability_set(p, s, K, [Span(1, 4)]).ok


def test_fixed_axis_pair_next_to_a_near_axis_pair_is_never_stable():
    # (s^2 + 4)(s^2 + s + 5)(s^2 + (K - 1/2)^2 s + 4): +-2j for every K, and at K = 1/2 a second
    # pair touches +-2j. Found by the 20,000-case run: Newton stopped at 1e-32 while the axis
    # threshold was 1e-40, so the fixed pair was read as (barely) stable.
    p = expand((s ** 2 + 4) * (s ** 2 + s + 5) * (s ** 2 + (K - Rational(1, 2)) ** 2 * s + 4))
    assert check_stability_set(p, s, K, []).ok
    assert not check_stability_set(p, s, K, [Span(-oo, oo)]).ok


def test_set_check_degree_drop_policy():
    # at K = 1 the polynomial is s + 1 (stable): K = 1 belongs to the set
    p = (K - 1) ** 2 * s ** 2 + s + 1
    assert check_stability_set(p, s, K, [Span(-oo, oo)]).ok
    assert not check_stability_set(p, s, K, [Span(-oo, 1), Span(1, oo)]).ok
    # at K = 0, s^2 + s + 1: [0, 1), not (0, 1)
    p = K * s ** 3 + s ** 2 + s + 1
    assert check_stability_set(p, s, K, [Span(0, 1, True, False)]).ok
    assert not check_stability_set(p, s, K, [Span(0, 1)]).ok
    # at K = 0, s^2 - s + 1 (unstable): (0, 1) only
    p = K * s ** 3 + s ** 2 - s + 1
    assert not check_stability_set(p, s, K, [Span(0, 0, True, True)]).ok


def test_set_check_with_radical_endpoints():
    p = s ** 3 + s ** 2 + (K ** 2 - 2) * s + 3
    assert check_stability_set(p, s, K, [Span(-oo, -sqrt(5)), Span(sqrt(5), oo)]).ok
    assert not check_stability_set(p, s, K, [Span(-oo, -Rational(224, 100)), Span(sqrt(5), oo)]).ok


# ---- crossing frequencies ---------------------------------------------------------------------


def test_axis_frequencies():
    assert axis_frequencies_numeric(NOTES, s, K, Rational(15, 2)) == pytest.approx([float(sqrt(6) / 2)])
    assert axis_frequencies_numeric(NOTES, s, K, 0) == [0]
    assert axis_frequencies_numeric(NOTES, s, K, 3) == []


def test_crossing_check_rejects_a_wrong_frequency():
    good = [CriticalPoint(K=Rational(15, 2), omegas=(sqrt(6) / 2,), kinds=("axis-pair",), boundary=True)]
    assert check_crossings(NOTES, s, K, good) == []
    bad = [CriticalPoint(K=Rational(15, 2), omegas=(sqrt(3) / 2,), kinds=("axis-pair",), boundary=True)]
    assert check_crossings(NOTES, s, K, bad)
    missing = [CriticalPoint(K=0, omegas=(), kinds=("symmetric-pair",), boundary=False)]
    assert check_crossings(NOTES, s, K, missing)
