"""Random rational polynomials for the Routh property tests: small integer factors with axis
roots, roots at the origin, symmetric pairs and sparse coefficients mixed in, so that both
special cases of the Routh table occur often."""

from __future__ import annotations

import random

from sympy import Mul, Poly, Rational, Symbol, degree, expand

s = Symbol("s")


def random_poly(rng: random.Random) -> Poly:
    """A polynomial of degree 1..8 with rational coefficients (never zero)."""
    while True:
        target = rng.randint(1, 8)
        parts = []
        deg = 0
        while deg < target:
            r = rng.random()
            left = target - deg
            if r < 0.15 and left >= 2:
                f = s ** 2 + rng.randint(1, 9)  # axis pair
            elif r < 0.22:
                f = s  # root at the origin
            elif r < 0.30 and left >= 2:
                f = s ** 2 - rng.randint(1, 9)  # real symmetric pair
            elif r < 0.38 and left >= 4:
                f = s ** 4 + rng.randint(-5, 5) * s ** 2 + rng.randint(1, 9)  # quadruple / pairs
            elif r < 0.50:
                d = rng.randint(1, min(left, 4))  # sparse: zeros in the first column
                f = s ** d + sum(rng.choice([0, 0, 0, 1, -1, 2, -2, 3]) * s ** j for j in range(d))
            else:
                d = rng.randint(1, min(left, 3))
                f = s ** d + sum(rng.randint(-4, 4) * s ** j for j in range(d))
            parts.append(f)
            deg += degree(f, s)
        p = Poly(expand(Mul(*parts) * rng.choice([1, 1, 2, -1, Rational(1, 3)])), s)
        if not p.is_zero and p.degree() >= 1:
            return p
