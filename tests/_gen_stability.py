"""Random one-parameter characteristic polynomials for the stability-range property tests
(shared by tests/test_stability.py and bench/solve.py)."""

from __future__ import annotations

import random

import sympy
from sympy import Rational, Symbol, expand

s = Symbol("s")
K = Symbol("K")


def _rand_factor(rng: random.Random, deg: int):
    """A monic polynomial in s of degree deg with small integer roots / pairs, some unstable."""
    out = sympy.Integer(1)
    d = 0
    while d < deg:
        r = rng.random()
        if r < 0.15:
            f = s
        elif r < 0.55 or deg - d < 2:
            f = s + rng.choice([1, 2, 3, 4, 5, 6, 10, -1, -2, -3])
        else:
            a = rng.choice([0, 1, 2, 3, -1])
            b = rng.choice([1, 2, 4, 5, 9])
            f = s ** 2 + a * s + b
        if sympy.degree(f, s) + d > deg:
            continue
        out *= f
        d += sympy.degree(f, s)
    return expand(out)


def random_family(rng: random.Random, degree: int | None = None):
    """(polynomial in s and K, label). Degrees 3..6 in s by default."""
    n = degree if degree is not None else rng.randint(3, 6)
    kind = rng.random()
    if kind < 0.40:  # loop 1 + K G(s): den(s) + K num(s)
        den = _rand_factor(rng, n)
        m = rng.randint(0, n - 1)
        num = _rand_factor(rng, m) * rng.choice([1, 1, 2, -1, Rational(1, 2)])
        return expand(den + K * num), "loop"
    if kind < 0.60:  # affine in K
        coeffs = [1] + [rng.randint(-3, 6) + rng.choice([0, 0, 1, -1, 2]) * K for _ in range(n)]
        return expand(sum(c * s ** (n - i) for i, c in enumerate(coeffs))), "affine"
    if kind < 0.75:  # quadratic in K
        coeffs = [1] + [rng.randint(-2, 6) + rng.choice([0, 1, -1, 2]) * K
                        + rng.choice([0, 0, 0, 1, -1]) * K ** 2 for _ in range(n)]
        return expand(sum(c * s ** (n - i) for i, c in enumerate(coeffs))), "quadratic"
    if kind < 0.85:  # isolated excluded point: an axis pair touching at K = a
        a = rng.choice([-2, -1, 0, 1, 2, 3, Rational(1, 2), Rational(7, 3)])
        b = rng.choice([1, 2, 4])
        rest = _rand_factor(rng, n - 2)
        if rng.random() < 0.5:
            rest = expand(rest + K * rng.choice([0, 1]) * s ** rng.randint(0, max(0, n - 3)))
        return expand((s ** 2 + (K - a) ** 2 * s + b) * rest), "isolated"
    if kind < 0.93:  # a product of factors with K (unions of intervals, radical endpoints)
        f1 = s + rng.choice([K, K ** 2 - rng.choice([1, 2, 3]), 4 - K, K - 1])
        f2 = s + rng.choice([3 - K, K + 2, 5 - K ** 2, K])
        rest = _rand_factor(rng, n - 2)
        return expand(f1 * f2 * rest), "product"
    # leading coefficient depending on K, or K in a denominator
    coeffs = [rng.choice([K, K - 1, (K - 1) ** 2, 1 + K ** 2])] + [
        rng.randint(1, 5) + rng.choice([0, 1, -1]) * K for _ in range(n)]
    e = sum(c * s ** (n - i) for i, c in enumerate(coeffs))
    if rng.random() < 0.5:
        e = e / rng.choice([K, K + 2, K ** 2 + 1])
    return e, "lead"
