"""Independent numeric oracles.

Nothing here shares code with the exact path (no import of exgen.engine.routh, exgen.engine.stability,
exgen.engine.lti, exgen.engine.design or exgen.engine.disturbance): each check recomputes its answer another
way -- floating-point polynomial roots (numpy; mpmath where precision matters) and
python-control (feedback, dcgain, simulation) -- so that an error in the exact engine
cannot hide behind the same error in its check.
"""

# ---- Routh / stability oracles (roots of polynomials) ----------------------------------
#
# Root counts from numerically computed roots. Tolerance policy (honest: never guess):
#   1. numpy (float64 companion eigenvalues). If every root has |Re z| > 1e-2 * max(1, |z|)
#      the sides are read off directly (float64 error, even for a root of multiplicity 8, stays
#      far below that margin for the small coefficients we test).
#   2. otherwise mpmath.polyroots at 150 digits. Roots are clustered (relative distance 1e-9);
#      the centroid of a cluster (a multiple root) is accurate to near working precision even
#      when its members are only accurate to 10^(-150/m). A cluster is on the axis when
#      |Re centroid| < 1e-60 * max(1, |z|), clearly off it when > 1e-8 * max(1, |z|); anything
#      between raises OracleInconclusive instead of guessing. The origin (z = 0) is counted as
#      an axis root.
#   jw_simple is False when an axis cluster has more than one member.

import math as _math
from dataclasses import dataclass as _dataclass
from fractions import Fraction as _Fraction

import mpmath as _mp
import numpy as _np


class OracleInconclusive(Exception):
    """The numeric evidence does not decide the question at the precision used."""


@_dataclass(frozen=True)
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


def _as_fraction(c) -> _Fraction:
    if isinstance(c, _Fraction):
        return c
    if isinstance(c, int):
        return _Fraction(c)
    p = getattr(c, "p", None)
    q = getattr(c, "q", None)
    if p is not None and q is not None:  # sympy Rational / Integer
        return _Fraction(int(p), int(q))
    num = getattr(c, "numerator", None)
    den = getattr(c, "denominator", None)
    if num is not None and den is not None:
        return _Fraction(int(num), int(den))
    raise TypeError(f"oracle needs exact rational coefficients, got {c!r}")


def _strip_leading_zeros(coeffs: list) -> list:
    i = 0
    while i < len(coeffs) and coeffs[i] == 0:
        i += 1
    return coeffs[i:]


def _mp_roots(coeffs_mp, dps: int):
    with _mp.workdps(dps):
        try:
            return list(_mp.polyroots(coeffs_mp, maxsteps=4000, extraprec=2 * dps))
        except _mp.libmp.NoConvergence:
            n = len(coeffs_mp) - 1
            C = _mp.matrix(n, n)
            for j in range(n):
                C[0, j] = -coeffs_mp[j + 1] / coeffs_mp[0]
            for i in range(1, n):
                C[i, i - 1] = 1
            return list(_mp.eig(C, left=False, right=False))


def _clusters(roots, rel: float):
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


def _refine_cluster(cm: list, z0: complex, m: int, dps: int):
    """Newton on p^(m-1) from z0 (a multiple root of p is a simple root of p^(m-1)); returns
    the refined root if p, p', ..., p^(m-1) all vanish there to working precision, else None."""
    ders = [cm]
    for _ in range(m):
        ders.append(_derivative(ders[-1]))
    f, fp = ders[m - 1], ders[m]
    with _mp.workdps(dps):
        z = _mp.mpc(z0)
        for _ in range(100):
            fz = _mp.polyval(f, z)
            dz = _mp.polyval(fp, z)
            if dz == 0:
                return None
            step = fz / dz
            z -= step
            if abs(step) <= _mp.mpf(10) ** (-dps + 8) * max(1, abs(z)):
                break
        else:
            return None
        for _ in range(2):  # converged: two more (quadratic) steps reach working precision
            dz = _mp.polyval(fp, z)
            if dz == 0:
                break
            z -= _mp.polyval(f, z) / dz
        az = max(1, abs(z))
        for d in ders[:m]:
            size = sum(abs(c) * az ** (len(d) - 1 - i) for i, c in enumerate(d))
            if abs(_mp.polyval(d, z)) > _mp.mpf(10) ** (-dps + 15) * size:
                return None
        return z


def _classify(z, mag, axis_tol, side_tol):
    re = abs(_mp.re(z)) / mag
    if re < axis_tol:
        return "jw"
    if re > side_tol:
        return "rhp" if _mp.re(z) > 0 else "lhp"
    return None


def count_roots_numeric(coeffs, *, dps: int = 150) -> NumericCounts:
    """Roots of the polynomial with exact rational `coeffs` (highest power first) in the open
    RHP, on the imaginary axis (s = 0 included) and in the open LHP, with multiplicity.

    Fast path: numpy roots; clusters (multiple roots) and roots near the axis are refined by
    Newton in mpmath (60 digits) on the right derivative and verified (p and its derivatives
    vanish there). When the fast path cannot verify, all roots are recomputed with
    mpmath.polyroots at `dps` digits (see the policy above)."""
    fr = _strip_leading_zeros([_as_fraction(c) for c in coeffs])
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
    roots = _np.roots([float(c / scale) for c in core])
    if len(roots) == len(core) - 1 and all(abs(z.real) > 1e-2 * max(1.0, abs(z)) for z in roots):
        r = sum(1 for z in roots if z.real > 0)
        return NumericCounts(rhp=r, jw=k, lhp=n - k - r, jw_simple=k <= 1, method="numpy")
    # fast path with verification
    counts = {"rhp": 0, "jw": k, "lhp": 0}
    simple = k <= 1
    ok = len(roots) == len(core) - 1
    if ok:
        with _mp.workdps(60):
            cm = [_mp.mpf(c.numerator) / c.denominator for c in core]
            for g in _clusters(list(roots), 1e-3):
                zc = complex(sum(g) / len(g))
                m = len(g)
                if m == 1 and abs(zc.real) > 1e-2 * max(1.0, abs(zc)):
                    counts["rhp" if zc.real > 0 else "lhp"] += 1
                    continue
                z = _refine_cluster(cm, zc, m, 60)
                side = None if z is None else _classify(z, max(1, abs(z)), _mp.mpf(10) ** -40, _mp.mpf(10) ** -8)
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
    with _mp.workdps(dps):
        cm = [_mp.mpf(c.numerator) / c.denominator for c in core]
        for g in _clusters(_mp_roots(cm, dps), 1e-9):
            c = sum(g) / len(g)
            side = _classify(c, max(1, abs(c)), _mp.mpf(10) ** -60, _mp.mpf(10) ** -8)
            if side is None:
                raise OracleInconclusive(f"root {_mp.nstr(c, 20)} too close to the axis to decide")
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


# Stability sets in one parameter, checked numerically.
#
# For a claimed set S of K (spans with exact endpoints) the check evaluates the relative
# spectral abscissa a(K) = max over roots z of Re z / max(1, |z|) (a < 0 iff every root is in
# the open LHP):
#   * inside every span: three interior points and one point at distance delta from each finite
#     end (delta = 1e-6 * max(1, |end|), less than an eighth of the width): must be stable
#     (a < -1e-40 at 40 digits);
#   * outside (the gaps between spans and beyond): the same kind of points: must not be stable;
#   * at every finite endpoint (evaluated at 40 digits): must not be stable, or be a point where
#     the problem is ill-posed (leading coefficient or a denominator zero, polynomial zero);
#   * a scan of a(K) on a grid over each span and each gap (numpy, batched companion
#     eigenvalues), refining interior local maxima inside spans (a missed isolated excluded point
#     shows up as a local maximum reaching 0) and interior local minima in gaps (a missed stable
#     piece shows up as a minimum below 0) by golden-section search.
# Points too close to the axis to decide (|a| < 1e-40 where a sign is expected) are reported as
# inconclusive, never as agreement.


@_dataclass
class StabilityCheck:
    ok: bool
    problems: list
    points: int
    inconclusive: list


def _numeric_family(poly, s, K):
    """Coefficients of the numerator in s as exact polynomials in K (lists of Fractions,
    highest power first), and the denominator in K, from a SymPy expression."""
    import sympy as _sp

    if isinstance(poly, _sp.Poly) and set(poly.gens) <= {s, K} and (poly.domain.is_ZZ or poly.domain.is_QQ):
        num, den = poly, _sp.Integer(1)
    else:
        expr = _sp.together(_sp.sympify(poly))
        num, den = _sp.fraction(expr)
    P = _sp.Poly(num, s, K)
    n = P.degree(s)
    by_pow: dict = {}
    for (i, j), c in P.terms():
        by_pow.setdefault(i, {})[j] = _Fraction(int(c.p), int(c.q))
    coeffs = []
    for i in range(n, -1, -1):
        d = by_pow.get(i, {})
        top = max(d) if d else 0
        coeffs.append([d.get(j, _Fraction(0)) for j in range(top, -1, -1)])
    D = _sp.Poly(den, K)
    dco = [_Fraction(int(c.p), int(c.q)) for c in D.all_coeffs()]
    return coeffs, dco


def _horner(c, x):
    v = 0 * x
    for ci in c:
        v = v * x + ci
    return v


def _alpha_at_mp(coeffs, dco, Kv, dps=40):
    """(relative spectral abscissa, status) at K = Kv (an mpf) with `dps` digits; status is
    "ok", "degree-drop", "undefined" or "zero"."""
    with _mp.workdps(dps):
        Kv = _mp.mpf(Kv)
        den = _horner([_mp.mpf(c.numerator) / c.denominator for c in dco], Kv)
        vals = [_horner([_mp.mpf(c.numerator) / c.denominator for c in cs], Kv) for cs in coeffs]
        big = max(abs(v) for v in vals)
        tiny = _mp.mpf(10) ** (-dps + 10)
        if abs(den) <= tiny * max(1, max(abs(_mp.mpf(c.numerator) / c.denominator) for c in dco)):
            return None, "undefined"
        if big <= tiny:
            return None, "zero"
        if abs(vals[0]) <= tiny * big:
            return None, "degree-drop"
        if vals[-1] == 0:
            return _mp.mpf(0), "ok"  # an exact root at the origin
        scale = big
        fl = [float(v / scale) for v in vals]
        roots = _np.roots(fl) if all(_math.isfinite(x) for x in fl) else []
        n = len(vals) - 1
        if len(roots) == n:
            rel = [z.real / max(1.0, abs(z)) for z in roots]
            if max(rel) > 1e-3 or all(abs(r) > 1e-3 for r in rel):
                # a root clearly in the RHP, or every root far from the axis: float64 decides
                return _mp.mpf(max(rel)), "ok"
            # only the roots near the axis matter: refine and verify those clusters
            near = [z for z, r in zip(roots, rel) if abs(r) <= 1e-3]
            got = []
            for g in _clusters(near, 1e-4):
                z = _refine_cluster(vals, complex(sum(g) / len(g)), len(g), dps)
                if z is None or any(abs(z - y) < _mp.mpf(10) ** (-dps // 2) * max(1, abs(z)) for y in got):
                    got = None
                    break
                got.append(z)
            if got:
                return max(_mp.re(z) / max(1, abs(z)) for z in got), "ok"
        refined = _roots_refined(vals, dps, roots)
        return max(_mp.re(z) / max(1, abs(z)) for z in refined), "ok"


def _roots_refined(vals, dps, roots=None):
    """All roots (with multiplicity) of the mpf coefficients `vals` at `dps` digits: numpy
    roots, clusters refined by Newton on the right derivative and verified, the whole set
    checked against a1/a0 and an/a0 (Vieta); mpmath.polyroots when any check fails."""
    n = len(vals) - 1
    with _mp.workdps(dps):
        if roots is None:
            big = max(abs(v) for v in vals)
            fl = [float(v / big) for v in vals]
            roots = _np.roots(fl) if all(_math.isfinite(x) for x in fl) else []
        refined = None
        if len(roots) == n:
            refined = []
            for g in _clusters(list(roots), 1e-4):
                z = _refine_cluster(vals, complex(sum(g) / len(g)), len(g), dps)
                if z is None:
                    refined = None
                    break
                refined.extend([z] * len(g))
            if refined is not None:
                tol = _mp.mpf(10) ** (-dps + 12)
                ssum = sum(refined)
                prod = _mp.fprod(refined)
                a1 = -vals[1] / vals[0]
                an = (-1) ** n * vals[-1] / vals[0]
                mag = max(1, max(abs(z) for z in refined)) ** n
                if abs(ssum - a1) > tol * n * max(1, abs(a1), *(abs(z) for z in refined)) \
                        or abs(prod - an) > tol * mag * n:
                    refined = None
        if refined is None:
            refined = _mp_roots(vals, dps)
        return refined


def _alpha_grid(coeffs, Ks):
    """Relative spectral abscissa at many float K at once (batched companion eigenvalues);
    NaN where the leading coefficient vanishes."""
    Ks = _np.asarray(Ks, dtype=float)
    vals = _np.array([_np.polyval(cs, Ks) for cs in coeffs])  # (n+1, N); cs: floats
    n = len(coeffs) - 1
    out = _np.full(Ks.shape, _np.nan)
    lead = vals[0]
    okm = _np.abs(lead) > 1e-12 * _np.max(_np.abs(vals), axis=0)
    if n == 0 or not okm.any():
        return out
    v = vals[:, okm] / lead[okm]
    m = v.shape[1]
    C = _np.zeros((m, n, n))
    C[:, 0, :] = -v[1:].T
    if n > 1:
        idx = _np.arange(n - 1)
        C[:, idx + 1, idx] = 1.0
    ev = _np.linalg.eigvals(C)
    rel = ev.real / _np.maximum(1.0, _np.abs(ev))
    out[okm] = rel.max(axis=1)
    return out


def _zoom(fvec, a, b, maximize, iters=22, k=9):
    """Local extremum of fvec on [a, b] by repeated grid zooming (vectorized)."""
    best_x, best_f = a, None
    prev = None
    for it in range(iters):
        xs = _np.linspace(a, b, k)
        fs = fvec(xs)
        fs = _np.where(_np.isnan(fs), -_np.inf if maximize else _np.inf, fs)
        i = int(_np.argmax(fs) if maximize else _np.argmin(fs))
        best_x, best_f = xs[i], fs[i]
        a, b = xs[max(i - 1, 0)], xs[min(i + 1, k - 1)]
        if b - a <= 1e-13 * max(1.0, abs(best_x)):
            break
        # stop early on a plateau far from 0 (a smooth extremum has converged; an isolated
        # axis touch keeps moving towards 0 by a factor ~16 per step)
        if prev is not None and it >= 3 and abs(best_f) > 1e-4 and abs(best_f - prev) < 1e-3 * abs(best_f):
            break
        if (maximize and best_f > -1e-14) or (not maximize and best_f < -1e-6):
            break
        prev = best_f
    return best_x, float(best_f)


def _bracketed_root(cs, a, b, dps):
    """The root of the polynomial cs (mpf coefficients) in [a, b], where it changes sign:
    Newton steps kept inside the bracket, bisection otherwise."""
    fa = _mp.polyval(cs, a)
    fb = _mp.polyval(cs, b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    tol = _mp.mpf(10) ** (-dps - 3) * max(1, abs(a), abs(b))
    if b - a <= tol * 1000:  # already refined past the working precision (rounding of a, b)
        return (a + b) / 2
    if (fa > 0) == (fb > 0):
        raise OracleInconclusive("isolating interval without a sign change")
    x = (a + b) / 2
    for _ in range(2000):
        fx, dfx = _mp.polyval(cs, x, derivative=True)
        if fx == 0:
            return x
        if (fx > 0) == (fa > 0):
            a, fa = x, fx
        else:
            b = x
        if b - a <= tol:
            return (a + b) / 2
        nx = x - fx / dfx if dfx != 0 else None
        if nx is None or not (a < nx < b):
            nx = (a + b) / 2
        if abs(nx - x) <= tol:
            return nx
        x = nx
    raise OracleInconclusive("root refinement did not converge")


def _to_mpf(x, dps=60):
    import sympy as _sp

    x = _sp.sympify(x)
    if x == _sp.oo:
        return _mp.inf
    if x == -_sp.oo:
        return -_mp.inf
    with _mp.workdps(dps + 10):
        if isinstance(x, _sp.CRootOf) and x.is_real:
            # the real root of x.poly in its isolating interval, by a bracketing solver
            iv = x._get_interval()
            fa, fb = _as_fraction(iv.a), _as_fraction(iv.b)
            a = _mp.mpf(fa.numerator) / fa.denominator
            b = _mp.mpf(fb.numerator) / fb.denominator
            cs = [_mp.mpf(int(c.p)) / int(c.q) for c in x.poly.all_coeffs()]
            return _bracketed_root(cs, a, b, dps)
        roots = [r for r in x.atoms(_sp.CRootOf) if r.is_real]
        if roots:  # an expression in real CRootOf's (a crossing frequency): substitute them first
            x = x.xreplace({r: _sp.Float(_mp.nstr(_to_mpf(r, dps + 10), dps + 10), dps + 10) for r in roots})
        return +_mp.mpf(str(_sp.N(x, dps)))


def check_stability_set(poly, s, K, spans, *, grid: int = 48, scan: bool = True) -> StabilityCheck:
    """Check numerically that `spans` (objects with lo, hi, lo_closed, hi_closed; exact SymPy
    endpoints, -oo/oo allowed, sorted and disjoint) is the set of K where every root of
    poly(s, K) is in the open left half plane. See the policy above."""
    coeffs, dco = _numeric_family(poly, s, K)
    spans = list(spans)
    problems: list = []
    inconclusive: list = []
    npts = 0
    ends = []
    for sp in spans:
        ends.append((_to_mpf(sp.lo), _to_mpf(sp.hi), bool(getattr(sp, "lo_closed", False)),
                     bool(getattr(sp, "hi_closed", False))))
    # the gaps (complement), as open intervals
    gaps = []
    prev = -_mp.inf
    for lo, hi, _lc, _hc in ends:
        if lo > prev:
            gaps.append((prev, lo))
        prev = hi
    if prev < _mp.inf:
        gaps.append((prev, _mp.inf))
    if not spans:
        gaps = [(-_mp.inf, _mp.inf)]

    def pts(lo, hi):
        """Interior sample points of (lo, hi) and the near-end points."""
        out = []
        if lo == -_mp.inf and hi == _mp.inf:
            out = [_mp.mpf(0), _mp.mpf(1), _mp.mpf(-1), _mp.mpf(37), _mp.mpf(-37), _mp.mpf(1000), _mp.mpf(-1000)]
            return out, []
        if lo == -_mp.inf:
            out = [hi - 1, hi - 10, hi - 1000]
            near = [(hi, -1)]
        elif hi == _mp.inf:
            out = [lo + 1, lo + 10, lo + 1000]
            near = [(lo, 1)]
        else:
            w = hi - lo
            out = [lo + w / 2, lo + w / 10, lo + 9 * w / 10]
            near = [(lo, 1), (hi, -1)]
        near_pts = []
        for e, direction in near:
            delta = _mp.mpf(10) ** -6 * max(1, abs(e))
            if lo != -_mp.inf and hi != _mp.inf:
                delta = min(delta, (hi - lo) / 8)
            near_pts.append(e + direction * delta)
        return out, near_pts

    def stable_at(Kv, expect):
        nonlocal npts
        npts += 1
        a, status = _alpha_at_mp(coeffs, dco, Kv)
        if status != "ok":
            return None, status
        # at 40 digits a root on the axis shows |a| ~ 1e-33 or less; anything below 1e-20 is
        # recomputed at 100 digits, where an axis root gives |a| < 1e-50
        if abs(a) < _mp.mpf(10) ** -20:
            a2, _st = _alpha_at_mp(coeffs, dco, Kv, dps=100)
            if a2 is None or abs(a2) < _mp.mpf(10) ** -50:
                return (False if expect is False else None), "axis"
            a = a2
        return bool(a < 0), "ok"

    for lo, hi, lc, hc in ends:
        inner, near = pts(lo, hi)
        for Kv in inner + near:
            st, status = stable_at(Kv, True)
            if st is None:
                inconclusive.append(f"K = {_mp.nstr(Kv, 15)} ({status}) inside ({_mp.nstr(lo, 10)}, {_mp.nstr(hi, 10)})")
            elif not st:
                problems.append(f"K = {_mp.nstr(Kv, 15)} is in the set but not stable")
    for lo, hi in gaps:
        if lo == hi:
            continue
        inner, near = pts(lo, hi)
        for Kv in inner + near:
            st, status = stable_at(Kv, False)
            if st:
                problems.append(f"K = {_mp.nstr(Kv, 15)} is outside the set but stable")

    def stable_at_end(Kv):
        """At an exact endpoint (given to 70 digits), 60-digit roots; on the axis when
        |a| < 1e-30 (the endpoint's own error moves an axis root by ~1e-70 / sensitivity)."""
        nonlocal npts
        npts += 1
        a, status = _alpha_at_mp(coeffs, dco, Kv, dps=60)
        if status != "ok":
            return None, status
        if abs(a) < _mp.mpf(10) ** -30:
            return None, "axis"
        return bool(a < 0), "ok"

    ends_exact = []
    for sp in spans:
        ends_exact.append((_to_mpf(sp.lo, 70), bool(getattr(sp, "lo_closed", False))))
        ends_exact.append((_to_mpf(sp.hi, 70), bool(getattr(sp, "hi_closed", False))))
    for e, closed in ends_exact:
        if e in (_mp.inf, -_mp.inf):
            continue
        st, status = stable_at_end(e)
        if status in ("degree-drop", "undefined", "zero"):
            if closed:
                problems.append(f"endpoint K = {_mp.nstr(e, 15)} is included but ill-posed ({status})")
            continue
        if st is None:
            if closed:
                problems.append(f"endpoint K = {_mp.nstr(e, 15)} is included but has a root on the axis")
            continue  # on the axis: not stable, as expected for an open end
        if bool(st) != bool(closed):
            problems.append(f"endpoint K = {_mp.nstr(e, 15)}: stable={st}, included={closed}")
    # ill-posed points (leading coefficient or denominator zero) must not be inside a span
    for name, cs in (("leading coefficient", coeffs[0]), ("denominator", dco)):
        cf = [float(c) for c in cs]
        while cf and cf[0] == 0:
            cf.pop(0)
        if len(cf) < 2:
            continue
        for z in _np.roots(cf):
            if abs(z.imag) <= 1e-6 * max(1.0, abs(z)):
                x = z.real
                for lo, hi, _lc, _hc in ends:
                    if float(lo) + 1e-6 * max(1.0, abs(x)) < x < float(hi) - 1e-6 * max(1.0, abs(x)):
                        problems.append(f"K ~ {x:.12g} in the set: the {name} vanishes there")
    if scan:
        fco = [[float(c) for c in cs] for cs in coeffs]

        def alpha_v(xs):
            return _alpha_grid(fco, xs)

        def scan_interval(lo, hi, inside):
            lo_f, hi_f = float(lo), float(hi)
            geo = _np.logspace(-3, 4, grid)
            if lo_f == -_np.inf and hi_f == _np.inf:
                xs = _np.concatenate([-geo[::-1], [0.0], geo, _np.linspace(-20, 20, grid)])
            elif lo_f == -_np.inf:
                xs = _np.concatenate([hi_f - geo[::-1] * max(1.0, abs(hi_f)),
                                      hi_f - _np.linspace(20, 1e-3, grid)])
            elif hi_f == _np.inf:
                xs = _np.concatenate([lo_f + geo * max(1.0, abs(lo_f)), lo_f + _np.linspace(1e-3, 20, grid)])
            else:
                w = hi_f - lo_f
                if not (w > 0):
                    return
                xs = _np.linspace(lo_f + w * 1e-3, hi_f - w * 1e-3, grid)
            xs = _np.unique(xs)
            xs = xs[(xs > lo_f) & (xs < hi_f)]
            if len(xs) < 3:
                return
            al = alpha_v(xs)
            for i in range(1, len(xs) - 1):
                a0, a1, a2 = al[i - 1], al[i], al[i + 1]
                if _np.isnan(a0) or _np.isnan(a1) or _np.isnan(a2):
                    continue
                # float64 suspicions are confirmed at 40 digits before being reported (near a
                # double root float64 roots are off by ~1e-8)
                if inside and a1 >= a0 and a1 >= a2 and a1 > -0.05:
                    x, fx = (xs[i], a1) if a1 >= 0 else _zoom(alpha_v, xs[i - 1], xs[i + 1], True)
                    if fx > -1e-9:
                        am, st = _alpha_at_mp(coeffs, dco, _mp.mpf(x))
                        if st != "ok" or am > -_mp.mpf(10) ** -12:
                            problems.append(f"K ~ {x:.12g} in the set: spectral abscissa reaches "
                                            f"{_mp.nstr(am, 3) if am is not None else st} (an excluded point missed?)")
                if not inside and a1 <= a0 and a1 <= a2 and a1 < 0.05:
                    x, fx = (xs[i], a1) if a1 < -1e-9 else _zoom(alpha_v, xs[i - 1], xs[i + 1], False)
                    if fx < -1e-9:
                        am, st = _alpha_at_mp(coeffs, dco, _mp.mpf(x))
                        if st == "ok" and am < -_mp.mpf(10) ** -30:
                            problems.append(f"K ~ {x:.12g} outside the set but stable (a = {_mp.nstr(am, 3)})")
        for lo, hi, _lc, _hc in ends:
            scan_interval(lo, hi, True)
        for lo, hi in gaps:
            scan_interval(lo, hi, False)
    return StabilityCheck(ok=not problems, problems=problems, points=npts, inconclusive=inconclusive)


def axis_frequencies_numeric(poly, s, K, Kstar, *, dps: int = 50) -> list:
    """The distinct w >= 0 with p(j w, K*) = 0, from 50-digit roots (a root is on the axis when
    |Re z| < 1e-25 max(1, |z|)); Kstar is an exact SymPy number. Raises OracleInconclusive for a
    root neither clearly on nor clearly off the axis (1e-25 <= |Re z| / max(1, |z|) < 1e-10)."""
    coeffs, _dco = _numeric_family(poly, s, K)
    return _axis_freqs(coeffs, Kstar, dps)


def _axis_freqs(coeffs, Kstar, dps):
    Kv = _to_mpf(Kstar, dps + 10)
    with _mp.workdps(dps):
        vals = [_horner([_mp.mpf(c.numerator) / c.denominator for c in cs], Kv) for cs in coeffs]
        while vals and abs(vals[0]) < _mp.mpf(10) ** (-dps + 20) * max(abs(v) for v in vals):
            vals.pop(0)
        ws: list = []
        k = 0
        while vals and abs(vals[-1]) < _mp.mpf(10) ** (-dps + 20) * max(abs(v) for v in vals):
            vals.pop()
            k += 1
        if k:
            ws.append(_mp.mpf(0))
        if len(vals) >= 2:
            for g in _clusters(_roots_refined(vals, dps), 1e-12):
                z = sum(g) / len(g)
                rel = abs(_mp.re(z)) / max(1, abs(z))
                if rel < _mp.mpf(10) ** (-dps // 2):
                    w = abs(_mp.im(z))
                    if not any(abs(w - x) < _mp.mpf(10) ** (-dps // 3) * max(1, w) for x in ws):
                        ws.append(w)
                elif rel < _mp.mpf(10) ** -10:
                    raise OracleInconclusive(f"root {_mp.nstr(z, 20)} at K = {Kstar}")
        return sorted(ws)


def check_crossings(poly, s, K, critical) -> list:
    """Problems (empty list: agreement) with the claimed crossing frequencies: `critical` holds
    objects with K, omegas, kinds, exact. Ill-posed points (degree drop, undefined, zero
    polynomial) are skipped."""
    problems = []
    coeffs = None
    for c in critical:
        if set(c.kinds) & {"degree-drop", "undefined", "vanishes"} or not c.exact:
            continue
        if coeffs is None:
            coeffs, _dco = _numeric_family(poly, s, K)
        got = _axis_freqs(coeffs, c.K, 50)
        want = sorted(_to_mpf(w, 40) for w in c.omegas)
        if len(got) != len(want) or any(abs(a - b) > _mp.mpf(10) ** -15 * max(1, abs(a)) for a, b in zip(got, want)):
            problems.append(f"K* = {c.K}: axis frequencies {[_mp.nstr(x, 12) for x in got]}, "
                            f"claimed {[_mp.nstr(x, 12) for x in want]}")
    return problems


# ---- Loop, steady-state error, design and disturbance oracles (python-control) ----------
#
# Blocks are given as (numerator, denominator) coefficient sequences, highest power first, with
# exact rational entries (int, Fraction, sympy Rational), each block in lowest terms (the engine
# reduces every block on its own; cancellations *between* blocks are the point of the checks).
# python-control does the loop algebra in floats (tf products, `feedback`, `minreal`, `dcgain`,
# evaluation, poles); nothing is cancelled between blocks unless `minreal` finds a numeric
# pole/zero pair. Tolerance policy:
#   * stability: poles of the closed loop from python-control; when some pole has
#     |Re p| <= 1e-6 max(1, |p|) the question is handed to `count_roots_numeric` (mpmath at 150
#     digits) on the exact characteristic polynomial, computed here with Fractions.
#   * limits at s = 0: `minreal(tol=1e-6)` removes cancelling pairs (origin pairs included);
#     poles / zeros with |z| < 1e-6 are at the origin (the test generators use small integer
#     or dyadic coefficients, whose non-zero roots are far larger); the sign of an infinite
#     limit is that of X(1e-7) on the positive real axis.

_LP_CTL = None


def _lp_ctl():
    """python-control, imported on first use (it is slow to import)."""
    global _LP_CTL
    if _LP_CTL is None:
        import warnings

        import control

        warnings.filterwarnings("ignore", module="control")
        _LP_CTL = control
    return _LP_CTL


_lp_ORIGIN_TOL = 1e-6
_lp_AXIS_TOL = 1e-6


def _lp_fr_list(seq) -> list:
    out = _strip_leading_zeros([_as_fraction(c) for c in seq])
    return out or [_Fraction(0)]


def _lp_fr_mul(a: list, b: list) -> list:
    out = [_Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out


def _lp_fr_add(a: list, b: list) -> list:
    n = max(len(a), len(b))
    a = [_Fraction(0)] * (n - len(a)) + list(a)
    b = [_Fraction(0)] * (n - len(b)) + list(b)
    return _strip_leading_zeros([x + y for x, y in zip(a, b)]) or [_Fraction(0)]


def _lp_block(blk):
    """Exact (num, den) lists; None is the unit block 1/1."""
    if blk is None:
        return ([_Fraction(1)], [_Fraction(1)])
    num, den = blk
    return (_lp_fr_list(num), _lp_fr_list(den))


def _lp_tfc(blk):
    ctl = _lp_ctl()
    num, den = blk
    return ctl.tf([float(c) for c in num], [float(c) for c in den])


def _lp_classify(poles, exact_coeffs) -> str:
    """'stable' | 'marginal' | 'unstable' for the polynomial with these (float) roots and exact
    coefficients (used only when a root is too close to the axis)."""
    poles = _np.atleast_1d(poles)
    if len(exact_coeffs) - 1 == 0:
        return "stable"
    if len(poles) == len(exact_coeffs) - 1 and all(
        abs(p.real) > _lp_AXIS_TOL * max(1.0, abs(p)) for p in poles
    ):
        return "stable" if all(p.real < 0 for p in poles) else "unstable"
    c = count_roots_numeric(exact_coeffs)
    if c.stable:
        return "stable"
    return "marginal" if c.marginal else "unstable"


def _lp_times_s(X, k: int):
    """``X * tf(s^k)`` (k > 0) or ``X * tf(1, s^-k)`` (k < 0): for a SISO transfer function
    with float coefficients, the same coefficient arrays (bit for bit: what
    `TransferFunction.__mul__` computes, its zero padding and additions included) built
    without the generic MIMO product."""
    ctl = _lp_ctl()
    num, den = X.num_array[0, 0], X.den_array[0, 0]
    if X.issiso() and num.dtype == _np.float64 and den.dtype == _np.float64:
        if k >= 0:
            return ctl.tf(_np.polymul(num, [1] + [0] * k) + 0.0, den + 0.0, X.dt)
        return ctl.tf(num + 0.0, _np.polymul(den, [1] + [0] * -k) + 0.0, X.dt)
    if k >= 0:
        return X * ctl.tf([1] + [0] * k, [1])
    return X * ctl.tf([1], [1] + [0] * -k)


def _lp_limit0(X, k: int = 0):
    """lim_{s->0} s^k X(s) as a float: finite, 0.0, +inf/-inf (a pole remains at the origin;
    the sign is that of X on the small positive real axis). Returns (value, order) where order
    is the multiplicity of the remaining pole of s^k X at the origin (negative for a zero)."""
    ctl = _lp_ctl()
    if k:
        X = _lp_times_s(X, k)
    Xm = X.minreal(_lp_ORIGIN_TOL)
    num = _np.atleast_1d(Xm.num_array[0, 0])
    if not _np.any(num):
        return 0.0, -1
    p = _np.atleast_1d(Xm.poles())
    z = _np.atleast_1d(Xm.zeros())
    m = int(_np.sum(_np.abs(p) < _lp_ORIGIN_TOL)) - int(_np.sum(_np.abs(z) < _lp_ORIGIN_TOL))
    if m < 0:
        return 0.0, m
    if m == 0:
        return float(_np.real(ctl.dcgain(Xm))), 0
    v = complex(Xm(1e-7, warn_infinite=False)).real
    return (_math.inf if v > 0 else -_math.inf), m


def oracle_loop_stability(G, H=None) -> str:
    """Closed-loop verdict for forward path G and sensor H from the poles of
    python-control's `feedback(G, H)` (den(G) den(H) + num(G) num(H), no cancellation)."""
    g, h = _lp_block(G), _lp_block(H)
    T = _lp_ctl().feedback(_lp_tfc(g), _lp_tfc(h))
    delta = _lp_fr_add(_lp_fr_mul(g[1], h[1]), _lp_fr_mul(g[0], h[0]))
    return _lp_classify(T.poles(), delta)


_lp_INPUT_K = {"step": 1, "ramp": 2, "parabola": 3}


def oracle_ess(G, H=None, F=None, input: str = "step", outputs: bool = True) -> dict:
    """Steady state of the loop of the notes, numerically (python-control).

    Returns a dict: 'ill_posed' (bool; then nothing else), 'verdict' ('stable' | 'marginal' |
    'unstable'), 'type', 'Kp', 'Kv', 'Ka' (floats, inf for infinite), 'prefilter_ok', and
    'e_ss', 'e_y_ss', 'y_ss' (float, +-inf, or None when there is no limit). Unit inputs:
    R = 1/s, 1/s^2, 1/s^3 (r = t^2/2). With ``outputs=False`` (a caller that checks only the
    error e = r - z) 'e_y_ss' and 'y_ss' are not computed (absent)."""
    ctl = _lp_ctl()
    g, h, f = _lp_block(G), _lp_block(H), _lp_block(F)
    # the part that does not depend on F is computed once per exact (G, H, input): a kind
    # checks the same loop with several prefilters
    key = (tuple(g[0]), tuple(g[1]), tuple(h[0]), tuple(h[1]), input)
    base = _lp_LOOPS.get(key)
    if base is None:
        base = _oracle_ess_loop(g, h, input)
        if len(_lp_LOOPS) >= 256:
            _lp_LOOPS.clear()
        _lp_LOOPS[key] = base
    if base is None:
        return {"ill_posed": True}
    out, T, e_ss = base
    out = dict(out)
    Fc = _lp_tfc(f)
    verdict = out["verdict"]
    # prefilter: poles in the open LHP or at the origin
    fp = _np.atleast_1d(Fc.poles())
    fp = [p for p in fp if abs(p) >= _lp_ORIGIN_TOL]
    if all(p.real < -_lp_AXIS_TOL * max(1.0, abs(p)) for p in fp):
        f_ok = True
    elif any(p.real > _lp_AXIS_TOL * max(1.0, abs(p)) for p in fp):
        f_ok = False
    else:
        den = list(f[1])
        while den and den[-1] == 0:
            den.pop()
        c = count_roots_numeric(den) if len(den) > 1 else None
        f_ok = c is None or c.stable
    out["prefilter_ok"] = f_ok
    k = _lp_INPUT_K[input]
    one = ctl.tf([1], [1])
    out["e_ss"] = e_ss
    if not outputs:
        return out
    Y_Rhat = T * Fc
    Eh = one - Y_Rhat
    for name, X in (("e_y_ss", Eh), ("y_ss", Y_Rhat)):
        if verdict != "stable" or not f_ok:
            out[name] = None
            continue
        out[name] = _lp_limit0(_lp_times_s(X, -k), 1)[0]  # X R, R = 1/s^k
    return out


_lp_LOOPS: dict = {}  # its own table: the oracles share no code with the exact path


def _oracle_ess_loop(g, h, input):
    """The F-independent part of `oracle_ess` for exact blocks g, h: None when ill-posed, else
    ({'ill_posed', 'verdict', 'type', 'Kp', 'Kv', 'Ka'}, Y/R = feedback(G, H), e_ss)."""
    ctl = _lp_ctl()
    delta = _lp_fr_add(_lp_fr_mul(g[1], h[1]), _lp_fr_mul(g[0], h[0]))
    open_deg = max(len(g[1]) + len(h[1]), len(g[0]) + len(h[0])) - 2
    if delta == [0] or len(delta) - 1 < open_deg:
        return None
    Gc, Hc = _lp_tfc(g), _lp_tfc(h)
    T = ctl.feedback(Gc, Hc)  # Y/R
    verdict = _lp_classify(T.poles(), delta)
    L = Hc * Gc
    out = {"ill_posed": False, "verdict": verdict}
    kp, m = _lp_limit0(L, 0)
    out["type"] = max(m, 0)
    out["Kp"] = _math.inf if m > 0 else kp
    kv, m1 = _lp_limit0(L, 1)
    out["Kv"] = _math.inf if m1 > 0 else kv
    ka, m2 = _lp_limit0(L, 2)
    out["Ka"] = _math.inf if m2 > 0 else ka
    e_ss = None
    if verdict == "stable":
        k = _lp_INPUT_K[input]
        E_R = ctl.feedback(ctl.tf([1], [1]), L)
        e_ss = _lp_limit0(_lp_times_s(E_R, -k), 1)[0]  # E/R R, R = 1/s^k
    return out, T, e_ss


def simulate_final_value(num, den, input: str = "step", *, horizon: float | None = None,
                         points: int = 20001) -> float:
    """Value at the end of a long simulation (python-control `forced_response`) of the stable
    system num/den driven by a unit step / ramp / parabola: a check of the dcgain approach."""
    ctl = _lp_ctl()
    sys = ctl.tf([float(c) for c in num], [float(c) for c in den])
    p = _np.atleast_1d(sys.poles())
    slow = min(abs(x.real) for x in p) if len(p) else 1.0
    t_end = horizon or 30.0 / slow
    t = _np.linspace(0.0, t_end, points)
    k = _lp_INPUT_K[input]
    u = t ** (k - 1) / _math.factorial(k - 1)
    res = ctl.forced_response(sys, T=t, U=u)
    return float(_np.atleast_1d(res.outputs)[-1])


# -- PD / PID designs and second-order specs --


def oracle_pd_loop(b, a1, a0, kp, kd, s0: complex = 0.3 + 0.7j) -> dict:
    """Closed loop of K = kp + kd s on b/(s^2 + a1 s + a0) (python-control `feedback`):
    'poles' (sorted by imaginary part), 'zeros', 'T(s0)' and the (zeta, wn) read off the poles
    (wn = sqrt(p1 p2), zeta = -(p1 + p2) / (2 wn)) when p1 p2 > 0."""
    ctl = _lp_ctl()
    P = ctl.tf([float(b)], [1.0, float(a1), float(a0)])
    K = ctl.tf([float(kd), float(kp)], [1.0]) if float(kd) != 0 else ctl.tf([float(kp)], [1.0])
    T = ctl.feedback(P * K, 1)
    # the poles from Y/Du = P/(1 + PK), whose numerator is never zero (T is 0 when K = 0)
    poles = sorted(_np.atleast_1d(ctl.feedback(P, K).poles()), key=lambda z: (z.imag, z.real))
    zeros = list(_np.atleast_1d(T.zeros())) if len(T.num_array[0, 0]) > 1 else []
    out = {"poles": poles, "zeros": zeros, "T(s0)": complex(T(s0))}
    if len(poles) == 2:
        prod = (poles[0] * poles[1]).real
        if prod > 0:
            wn = _math.sqrt(prod)
            out["wn"] = wn
            out["zeta"] = -(poles[0] + poles[1]).real / (2 * wn)
    return out


def desired_poles(zeta: float, wn: float) -> list:
    """-zeta wn +- wn sqrt(zeta^2 - 1), sorted like `oracle_pd_loop`."""
    import cmath

    r = wn * cmath.sqrt(zeta * zeta - 1)
    return sorted([-zeta * wn + r, -zeta * wn - r], key=lambda z: (z.imag, z.real))


def oracle_step_specs(zeta: float, wn: float, points: int = 4001) -> dict:
    """Simulated step response of wn^2/(s^2 + 2 zeta wn s + wn^2) (python-control
    `step_response`), 0 < zeta < 1: 'Mp' (first peak minus the final value, as a fraction),
    'tp' (time of the first peak, refined by a parabola through the three samples around it),
    'sigma' (-Re of the poles, from python-control), 'ts_true' (last time |y - 1| > 2 % on a
    long horizon) and 'ts_envelope' = -ln(0.02 sqrt(1 - zeta^2)) / sigma, the time after which
    the envelope keeps the response within 2 %."""
    ctl = _lp_ctl()
    sys = ctl.tf([wn * wn], [1.0, 2 * zeta * wn, wn * wn])
    p = _np.atleast_1d(sys.poles())
    wd = max(abs(z.imag) for z in p)
    sigma = -max(z.real for z in p)
    t = _np.linspace(0.0, 1.6 * _math.pi / wd, points)
    res = ctl.step_response(sys, T=t)
    y = _np.atleast_1d(res.outputs).ravel()
    final = float(_np.real(ctl.dcgain(sys)))
    i = int(_np.argmax(y))
    i = min(max(i, 1), len(y) - 2)
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    dt = t[1] - t[0]
    den = y0 - 2 * y1 + y2
    shift = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    tp = t[i] + shift * dt
    ymax = y1 - 0.25 * (y0 - y2) * shift
    out = {"Mp": (ymax - final) / final, "tp": tp, "sigma": sigma}
    env = -_math.log(0.02 * _math.sqrt(1 - zeta * zeta)) / sigma
    t2 = _np.linspace(0.0, 1.5 * env, points)
    y2s = _np.atleast_1d(ctl.step_response(sys, T=t2).outputs).ravel()
    outside = _np.nonzero(_np.abs(y2s - final) > 0.02 * abs(final))[0]
    out["ts_true"] = float(t2[outside[-1] + 1]) if len(outside) else 0.0
    out["ts_envelope"] = env
    out["dt_settle"] = float(t2[1] - t2[0])
    return out


def step_specs_batch(zetas, wns, points: int = 4001, settle: bool = True) -> dict:
    """The measurements of `oracle_step_specs` for many (zeta, wn) at once (0 < zeta < 1).

    Vectorised simulation with numpy: the realisation x' = A x + B u, A = [[0, 1], [-wn^2,
    -2 zeta wn]], B = [0, 1]^T, y = wn^2 x1, is discretised exactly for a step input (zero-order
    hold, exp(A dt) from the eigendecomposition of A) and stepped on each system's own
    time grid. `oracle_step_specs` (python-control `step_response`) checks it on a few cases.
    With `settle=False` the long settling-time run is skipped."""
    z = _np.asarray(zetas, dtype=float)
    w = _np.asarray(wns, dtype=float)
    n = len(z)
    A = _np.zeros((n, 2, 2))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = -w * w
    A[:, 1, 1] = -2 * z * w
    eig = _np.linalg.eigvals(A)
    wd = _np.max(_np.abs(eig.imag), axis=1)
    sigma = -_np.max(eig.real, axis=1)

    lam, V = _np.linalg.eig(A)  # distinct eigenvalues (0 < zeta < 1)
    Vinv = _np.linalg.inv(V)
    Ainv = _np.linalg.inv(A)
    Bv = _np.array([0.0, 1.0])

    def simulate(t_end):
        dt = t_end / (points - 1)
        # exact zero-order-hold discretisation: Phi = exp(A dt) = V exp(L dt) V^-1,
        # Gamma = A^-1 (Phi - I) B
        Phi = _np.real(_np.einsum("nij,nj,njk->nik", V, _np.exp(lam * dt[:, None]), Vinv))
        Gam = _np.einsum("nij,nj->ni", Ainv, _np.einsum("nij,j->ni", Phi, Bv) - Bv)
        x = _np.zeros((n, 2))
        ys = _np.empty((points, n))
        ys[0] = 0.0
        for k in range(1, points):
            x = _np.einsum("nij,nj->ni", Phi, x) + Gam
            ys[k] = w * w * x[:, 0]
        return ys, dt

    ys, dt = simulate(1.6 * _math.pi / wd)
    i = _np.argmax(ys, axis=0)
    i = _np.clip(i, 1, points - 2)
    cols = _np.arange(n)
    y0, y1, y2 = ys[i - 1, cols], ys[i, cols], ys[i + 1, cols]
    den = y0 - 2 * y1 + y2
    shift = _np.where(den != 0, 0.5 * (y0 - y2) / _np.where(den != 0, den, 1), 0.0)
    tp = (i + shift) * dt
    ymax = y1 - 0.25 * (y0 - y2) * shift
    env = -_np.log(0.02 * _np.sqrt(1 - z * z)) / sigma
    if not settle:
        return {"Mp": ymax - 1.0, "tp": tp, "sigma": sigma}
    ys2, dt2 = simulate(1.5 * env)
    outside = _np.abs(ys2 - 1.0) > 0.02
    last = points - 1 - _np.argmax(outside[::-1], axis=0)
    ts_true = _np.where(outside.any(axis=0), (last + 1) * dt2, 0.0)
    return {"Mp": ymax - 1.0, "tp": tp, "sigma": sigma, "ts_true": ts_true,
            "ts_envelope": env, "dt_settle": dt2}


def oracle_pid(b, a1, a0, kp, ki, kd, errors: bool = True) -> dict:
    """PID K = kp + ki/s + kd s on b/(s^2 + a1 s + a0), unity feedback (python-control):
    'char' (monic closed-loop denominator of `feedback`, highest power first), 'verdict',
    'e_ss_step', 'e_ss_ramp' (None when not stable; not computed with ``errors=False``, for a
    caller that checks the errors with `oracle_ess`)."""
    ctl = _lp_ctl()
    P = ((_as_fraction(b),), (1, _as_fraction(a1), _as_fraction(a0)))
    K = ((_as_fraction(kd), _as_fraction(kp), _as_fraction(ki)), (1, 0))
    Pc, Kc = _lp_tfc(_lp_block(P)), _lp_tfc(_lp_block(K))
    T = ctl.feedback(Pc * Kc, 1)
    den = _np.atleast_1d(T.den_array[0, 0]).astype(float)
    exact = _lp_fr_add(_lp_fr_mul(list(P[1]), list(K[1])), _lp_fr_mul(list(P[0]), list(K[0])))
    verdict = _lp_classify(T.poles(), exact)
    out = {"char": list(den / den[0]), "verdict": verdict}
    if not errors:
        return out
    if verdict != "stable":
        out["e_ss_step"] = out["e_ss_ramp"] = None
        return out
    E = ctl.feedback(ctl.tf([1], [1]), Pc * Kc)
    out["e_ss_step"] = _lp_limit0(_lp_times_s(E, -1), 1)[0]  # E/s
    out["e_ss_ramp"] = _lp_limit0(_lp_times_s(E, -2), 1)[0]  # E/s^2
    return out


# -- disturbances --


def oracle_disturbance(P, K) -> dict:
    """Steady-state gains to y of step r, du, dy, dn for plant P and controller K (blocks as
    (num, den) exact coefficient sequences, lowest terms; K may be improper), by python-control:
    T_r = feedback(P K, 1), T_du = feedback(P, K), T_dy = feedback(1, P K), T_dn = -T_r and
    `dcgain` of each. Returns 'ill_posed', 'verdict', 'gains' (None unless stable) and
    'rejected' (disturbances with |gain| < 1e-9)."""
    ctl = _lp_ctl()
    p, k = _lp_block(P), _lp_block(K)
    open_den = _lp_fr_mul(p[1], k[1])
    pk = _lp_fr_mul(p[0], k[0])
    delta = _lp_fr_add(open_den, pk)
    if delta == [0] or len(delta) < max(len(open_den), len(pk)):
        return {"ill_posed": True}
    Pc, Kc = _lp_tfc(p), _lp_tfc(k)
    L = Pc * Kc
    T_r = ctl.feedback(L, 1)
    verdict = _lp_classify(T_r.poles(), delta)
    out = {"ill_posed": False, "verdict": verdict, "gains": None, "rejected": None}
    if verdict != "stable":
        return out
    T_du = ctl.feedback(Pc, Kc)
    T_dy = ctl.feedback(ctl.tf([1], [1]), L)
    g = {
        "r": float(_np.real(ctl.dcgain(T_r))),
        "du": float(_np.real(ctl.dcgain(T_du))),
        "dy": float(_np.real(ctl.dcgain(T_dy))),
    }
    g["dn"] = -g["r"]
    out["gains"] = g
    out["rejected"] = tuple(n for n in ("du", "dy", "dn") if abs(g[n]) < 1e-9)
    return out
