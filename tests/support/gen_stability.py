"""Random one-parameter characteristic polynomials for the stability-range property tests
(shared by tests/test_stability.py and bench/solve.py).

`random_family(rng)` returns (p, label): p is a sympy Poly in (s, K) over QQ, or (for a few
cases with K in a denominator) an expression."""

from __future__ import annotations

import random

from sympy import QQ, Poly, Rational, Symbol

s = Symbol("s")
K = Symbol("K")


def P(e) -> Poly:
    return Poly(e, s, K, domain=QQ)


def _rand_factor(rng: random.Random, deg: int, stable: bool = False) -> Poly:
    """A monic polynomial in s of degree deg with small integer roots / pairs, some unstable
    (with stable=True: all roots in the open LHP)."""
    out = P(1)
    d = 0
    while d < deg:
        r = rng.random()
        if r < 0.15 and not stable:
            f, k = s, 1
        elif r < 0.55 or deg - d < 2:
            roots = [1, 2, 3, 4, 5, 6, 10] + ([] if stable else [-1, -2, -3])
            f, k = s + rng.choice(roots), 1
        else:
            a = rng.choice([1, 2, 3] if stable else [0, 1, 2, 3, -1])
            b = rng.choice([1, 2, 4, 5, 9])
            f, k = s ** 2 + a * s + b, 2
        out = out * P(f)
        d += k
    return out


def random_family(rng: random.Random, degree: int | None = None):
    """(polynomial in s and K, label). Degrees 3..6 in s by default."""
    n = degree if degree is not None else rng.randint(3, 6)
    kind = rng.random()
    if kind < 0.40:  # loop 1 + K G(s): den(s) + K num(s)
        if rng.random() < 0.5:  # an open loop with at most one pole at 0 or in the RHP
            den = _rand_factor(rng, n - 1, stable=True) * P(s + rng.choice([0, 0, -1, -2, 1]))
        else:
            den = _rand_factor(rng, n)
        m = rng.randint(0, n - 1)
        num = _rand_factor(rng, m) * P(rng.choice([1, 1, 2, -1, Rational(1, 2)]))
        return den + P(K) * num, "loop"
    if kind < 0.60:  # affine in K
        coeffs = [1] + [rng.randint(-3, 6) + rng.choice([0, 0, 1, -1, 2]) * K for _ in range(n)]
        return P(sum(c * s ** (n - i) for i, c in enumerate(coeffs))), "affine"
    if kind < 0.75:  # quadratic in K
        coeffs = [1] + [rng.randint(-2, 6) + rng.choice([0, 1, -1, 2]) * K
                        + rng.choice([0, 0, 0, 1, -1]) * K ** 2 for _ in range(n)]
        return P(sum(c * s ** (n - i) for i, c in enumerate(coeffs))), "quadratic"
    if kind < 0.85:  # isolated excluded point: an axis pair touching at K = a
        a = rng.choice([-2, -1, 0, 1, 2, 3, Rational(1, 2), Rational(7, 3)])
        b = rng.choice([1, 2, 4])
        rest = _rand_factor(rng, n - 2)
        if rng.random() < 0.5:
            rest = rest + P(K * rng.choice([0, 1]) * s ** rng.randint(0, max(0, n - 3)))
        return P(s ** 2 + (K - a) ** 2 * s + b) * rest, "isolated"
    if kind < 0.93:  # a product of factors with K (unions of intervals, radical endpoints)
        f1 = s + rng.choice([K, K ** 2 - rng.choice([1, 2, 3]), 4 - K, K - 1])
        f2 = s + rng.choice([3 - K, K + 2, 5 - K ** 2, K])
        rest = _rand_factor(rng, n - 2)
        return P(f1) * P(f2) * rest, "product"
    # leading coefficient depending on K, or K in a denominator
    coeffs = [rng.choice([K, K - 1, (K - 1) ** 2, 1 + K ** 2])] + [
        rng.randint(1, 5) + rng.choice([0, 1, -1]) * K for _ in range(n)]
    e = sum(c * s ** (n - i) for i, c in enumerate(coeffs))
    if rng.random() < 0.5:
        return e / rng.choice([K, K + 2, K ** 2 + 1]), "lead"
    return P(e), "lead"
