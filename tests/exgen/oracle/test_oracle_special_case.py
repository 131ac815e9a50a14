"""The oracle's special-case checks: roots symmetric about the origin (numeric) and the first
event of a plain Routh array (exact Fractions), against polynomials factored by hand."""

from __future__ import annotations

import pytest

from exgen.oracle import routh_first_event, symmetric_roots_numeric

# (coefficients, first event, roots symmetric about the origin), each from a factored form
CASES = [
    ([1, 2, 1, 2], "II", True),  # (s + 2)(s^2 + 1): the notes' one-element row of zeros
    ([1, 2, -1, -2], "II", True),  # (s + 2)(s + 1)(s - 1): the notes' real symmetric pair
    ([1, 2, 24, 48, -25, -50], "II", True),  # (s + 2)(s^2 + 25)(s^2 - 1): the notes' fifth degree
    ([1, 0, -3, 2], "I", False),  # (s - 1)^2 (s + 2): the notes' zero first element
    ([1, 1, 2, 2, 1], "I", False),  # s^4 + s^3 + 2s^2 + 2s + 1: row s^2 is 0, 1
    ([1, 3, 3, 1], None, False),  # (s + 1)^3
    ([1, -1, 2, 0], None, False),  # s (s^2 - s + 2): the root at s = 0 is left out
    ([1, 0, 0, 0, 4], "II", True),  # s^4 + 4 = (s^2 + 2s + 2)(s^2 - 2s + 2): roots ±1 ± j
    ([1, 0, 2, 0, 1], "II", True),  # (s^2 + 1)^2: repeated pairs on the axis
    ([2, 1, 7, 3], None, False),  # 2s^3 + s^2 + 7s + 3: first column 2, 1, 1, 3
]


@pytest.mark.parametrize("coeffs,first,symmetric", CASES)
def test_special_cases_of_hand_factored_polynomials(coeffs, first, symmetric):
    assert routh_first_event(coeffs) == first
    assert symmetric_roots_numeric(coeffs) is symmetric


def test_a_near_symmetric_pair_is_not_symmetric():
    # (s - 1)(s + 1 + 10^-6): roots 1 and -1 - 10^-6, far above the 1e-12 tolerance
    from fractions import Fraction

    d = Fraction(1, 10**6)
    assert symmetric_roots_numeric([1, d, -(1 + d)]) is False
