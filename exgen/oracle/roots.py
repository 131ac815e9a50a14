"""Root counts of a polynomial with exact rational coefficients, from numerically computed roots.

Tolerance policy (honest: never guess):

1. numpy (float64 companion eigenvalues). If every root has |Re z| > 1e-2 * max(1, |z|) the
   sides are read off directly (float64 error, even for a root of multiplicity 8, stays far
   below that margin for the small coefficients we test).
2. otherwise mpmath.polyroots at 150 digits. Roots are clustered (relative distance 1e-9); the
   centroid of a cluster (a multiple root) is accurate to near working precision even when its
   members are only accurate to 10^(-150/m). A cluster is on the axis when |Re centroid| <
   1e-60 * max(1, |z|), clearly off it when > 1e-8 * max(1, |z|); anything between raises
   OracleInconclusive instead of guessing. The origin (z = 0) is counted as an axis root.

jw_simple is False when an axis cluster has more than one member.
"""

from dataclasses import dataclass
from fractions import Fraction

import mpmath as mp
import numpy as np


class OracleInconclusive(Exception):
    """The numeric evidence does not decide the question at the precision used."""


@dataclass(frozen=True)
class NumericCounts:
    rhp: int
    jw: int
    lhp: int
    jw_simple: bool
    method: str  # "numpy" or "mpmath"

    @property
    def stable(self) -> bool:
        return self.rhp == 0 and self.jw == 0

    @property
    def marginal(self) -> bool:
        return self.rhp == 0 and self.jw > 0 and self.jw_simple


def as_fraction(c) -> Fraction:
    if isinstance(c, Fraction):
        return c
    if isinstance(c, int):
        return Fraction(c)
    p = getattr(c, "p", None)
    q = getattr(c, "q", None)
    if p is not None and q is not None:  # sympy Rational / Integer
        return Fraction(int(p), int(q))
    num = getattr(c, "numerator", None)
    den = getattr(c, "denominator", None)
    if num is not None and den is not None:
        return Fraction(int(num), int(den))
    raise TypeError(f"oracle needs exact rational coefficients, got {c!r}")


def strip_leading_zeros(coeffs: list) -> list:
    i = 0
    while i < len(coeffs) and coeffs[i] == 0:
        i += 1
    return coeffs[i:]


def mp_roots(coeffs_mp, dps: int):
    with mp.workdps(dps):
        try:
            return list(mp.polyroots(coeffs_mp, maxsteps=4000, extraprec=2 * dps))
        except mp.libmp.NoConvergence:
            n = len(coeffs_mp) - 1
            C = mp.matrix(n, n)
            for j in range(n):
                C[0, j] = -coeffs_mp[j + 1] / coeffs_mp[0]
            for i in range(1, n):
                C[i, i - 1] = 1
            return list(mp.eig(C, left=False, right=False))


def clusters(roots, rel: float):
    """Group roots closer than rel * max(1, |z|) (single linkage)."""
    groups: list[list] = []
    for z in roots:
        placed = None
        for g in groups:
            if any(abs(z - y) <= rel * max(1, abs(z), abs(y)) for y in g):
                if placed is None:
                    g.append(z)
                    placed = g
                else:  # z links two groups: merge
                    placed.extend(g)
                    g.clear()
        groups = [g for g in groups if g]
        if placed is None:
            groups.append([z])
    return groups


def _derivative(c: list) -> list:
    n = len(c) - 1
    return [c[i] * (n - i) for i in range(n)]


def refine_cluster(cm: list, z0: complex, m: int, dps: int):
    """Newton on p^(m-1) from z0 (a multiple root of p is a simple root of p^(m-1)); returns
    the refined root if p, p', ..., p^(m-1) all vanish there to working precision, else None."""
    ders = [cm]
    for _ in range(m):
        ders.append(_derivative(ders[-1]))
    f, fp = ders[m - 1], ders[m]
    with mp.workdps(dps):
        z = mp.mpc(z0)
        for _ in range(100):
            fz = mp.polyval(f, z)
            dz = mp.polyval(fp, z)
            if dz == 0:
                return None
            step = fz / dz
            z -= step
            if abs(step) <= mp.mpf(10) ** (-dps + 8) * max(1, abs(z)):
                break
        else:
            return None
        for _ in range(2):  # converged: two more (quadratic) steps reach working precision
            dz = mp.polyval(fp, z)
            if dz == 0:
                break
            z -= mp.polyval(f, z) / dz
        az = max(1, abs(z))
        for d in ders[:m]:
            size = sum(abs(c) * az ** (len(d) - 1 - i) for i, c in enumerate(d))
            if abs(mp.polyval(d, z)) > mp.mpf(10) ** (-dps + 15) * size:
                return None
        return z


def _classify(z, mag, axis_tol, side_tol):
    re = abs(mp.re(z)) / mag
    if re < axis_tol:
        return "jw"
    if re > side_tol:
        return "rhp" if mp.re(z) > 0 else "lhp"
    return None


def count_roots_numeric(coeffs, *, dps: int = 150) -> NumericCounts:
    """Roots of the polynomial with exact rational `coeffs` (highest power first) in the open
    RHP, on the imaginary axis (s = 0 included) and in the open LHP, with multiplicity.

    Fast path: numpy roots; clusters (multiple roots) and roots near the axis are refined by
    Newton in mpmath (60 digits) on the right derivative and verified (p and its derivatives
    vanish there). When the fast path cannot verify, all roots are recomputed with
    mpmath.polyroots at `dps` digits (see the policy above)."""
    fr = strip_leading_zeros([as_fraction(c) for c in coeffs])
    if len(fr) < 2:
        raise ValueError("the oracle needs a polynomial of degree >= 1")
    n = len(fr) - 1
    k = 0  # roots at the origin are exact: trailing zero coefficients
    while fr[-1 - k] == 0:
        k += 1
    core = fr[: len(fr) - k]
    if len(core) < 2:
        return NumericCounts(rhp=0, jw=k, lhp=0, jw_simple=k <= 1, method="exact")
    scale = max(abs(c) for c in core)
    roots = np.roots([float(c / scale) for c in core])
    if len(roots) == len(core) - 1 and all(abs(z.real) > 1e-2 * max(1.0, abs(z)) for z in roots):
        r = sum(1 for z in roots if z.real > 0)
        return NumericCounts(rhp=r, jw=k, lhp=n - k - r, jw_simple=k <= 1, method="numpy")
    # fast path with verification
    counts = {"rhp": 0, "jw": k, "lhp": 0}
    simple = k <= 1
    ok = len(roots) == len(core) - 1
    if ok:
        with mp.workdps(60):
            cm = [mp.mpf(c.numerator) / c.denominator for c in core]
            for g in clusters(list(roots), 1e-3):
                zc = complex(sum(g) / len(g))
                m = len(g)
                if m == 1 and abs(zc.real) > 1e-2 * max(1.0, abs(zc)):
                    counts["rhp" if zc.real > 0 else "lhp"] += 1
                    continue
                z = refine_cluster(cm, zc, m, 60)
                side = None if z is None else _classify(z, max(1, abs(z)), mp.mpf(10) ** -40, mp.mpf(10) ** -8)
                if side is None:
                    ok = False
                    break
                counts[side] += m
                if side == "jw" and m > 1:
                    simple = False
    if ok and sum(counts.values()) == n:
        return NumericCounts(rhp=counts["rhp"], jw=counts["jw"], lhp=counts["lhp"], jw_simple=simple,
                             method="numpy+newton")
    # slow path
    rhp = lhp = 0
    jw = k
    simple = k <= 1
    with mp.workdps(dps):
        cm = [mp.mpf(c.numerator) / c.denominator for c in core]
        for g in clusters(mp_roots(cm, dps), 1e-9):
            c = sum(g) / len(g)
            side = _classify(c, max(1, abs(c)), mp.mpf(10) ** -60, mp.mpf(10) ** -8)
            if side is None:
                raise OracleInconclusive(f"root {mp.nstr(c, 20)} too close to the axis to decide")
            if side == "jw":
                jw += len(g)
                simple = simple and len(g) == 1
            elif side == "rhp":
                rhp += len(g)
            else:
                lhp += len(g)
    if rhp + jw + lhp != n:
        raise OracleInconclusive("root count mismatch")
    return NumericCounts(rhp=rhp, jw=jw, lhp=lhp, jw_simple=simple, method="mpmath")


def _without_origin_roots(coeffs) -> list[Fraction]:
    """The coefficients as Fractions, leading zeros and the roots at s = 0 (trailing zeros) removed."""
    fr = strip_leading_zeros([as_fraction(c) for c in coeffs])
    while len(fr) > 1 and fr[-1] == 0:
        fr = fr[:-1]
    return fr


def _divide(a: list[Fraction], b: list[Fraction]) -> tuple[list[Fraction], list[Fraction]]:
    """(quotient, remainder) of a by b (coefficients highest power first, b's leading one
    nonzero), the remainder's leading zeros stripped."""
    a, quotient = list(a), []
    while len(a) >= len(b):
        q = a[0] / b[0]
        quotient.append(q)
        for i, c in enumerate(b):
            a[i] -= q * c
        a = a[1:]
    return quotient, strip_leading_zeros(a)


def _square_free(fr: list[Fraction]) -> list[Fraction]:
    """p / gcd(p, p'): the polynomial with p's roots, each once (exact, Euclid over Fraction)."""
    a, b = fr, strip_leading_zeros(_derivative(fr))
    while b:
        a, b = b, _divide(a, b)[1]
    return _divide(fr, a)[0] if len(a) > 1 else fr


def symmetric_roots_numeric(coeffs, *, dps: int = 60) -> bool:
    """Whether the polynomial with exact rational `coeffs` (highest power first) has two nonzero
    roots z and -z (a pair ±jω on the axis, ±σ on the real axis or a quadruple ±σ ± jω): what a
    row of zeros in the Routh table (special case II) announces. Roots at s = 0 are left out, as
    the table leaves them out. Screened with float64 roots, decided with the roots at `dps`
    digits: a root z pairs with -z when they are closer than 1e-12 · max(1, |z|) (a double root
    keeps about dps/2 digits)."""
    fr = _without_origin_roots(coeffs)
    if len(fr) < 3:
        return False
    # float64 roots screen (a root of multiplicity m is off by about 1e-16^(1/m)): no two of them
    # nearly opposite means no symmetric pair; otherwise the precise roots decide
    scale = max(abs(c) for c in fr)
    rough = np.roots([float(c / scale) for c in fr])
    if not any(abs(z + y) <= 1e-3 * max(1.0, abs(z)) for i, z in enumerate(rough) for y in rough[i + 1:]):
        return False
    # each root once: z pairs with -z in p exactly when it does in p's square-free part, whose
    # roots are simple, where polyroots converges fast (a repeated pair (s^2 + 4)^2 took it 2.7 s)
    core = _square_free(fr)
    if len(core) < 3:
        return False
    with mp.workdps(dps):
        roots = mp_roots([mp.mpf(c.numerator) / c.denominator for c in core], dps)
        tol = mp.mpf(10) ** -12
        return any(abs(z + y) <= tol * max(1, abs(z)) for i, z in enumerate(roots) for y in roots[i + 1:])


def routh_first_event(coeffs) -> str | None:
    """The first special case the plain Routh array of the polynomial meets, recomputed here in
    exact Fraction arithmetic (roots at s = 0 removed first, as the course notes do): "I" when a
    row's first element is zero and the row is not, "II" when a whole row is zero, None when the
    table is regular."""
    fr = _without_origin_roots(coeffs)
    n = len(fr) - 1
    width = n // 2 + 1
    top = fr[0::2] + [Fraction(0)] * (width - len(fr[0::2]))
    bot = fr[1::2] + [Fraction(0)] * (width - len(fr[1::2]))
    for _ in range(n):
        if all(x == 0 for x in bot):
            return "II"
        if bot[0] == 0:
            return "I"
        top, bot = bot, [(bot[0] * top[j + 1] - top[0] * bot[j + 1]) / bot[0] for j in range(width - 1)] + [Fraction(0)]
    return None
