"""The set of gains K for which a polynomial in s and K is stable, checked numerically, and its
axis crossings."""

import math
from dataclasses import dataclass
from fractions import Fraction

import mpmath as mp
import numpy as np

from .roots import OracleInconclusive, as_fraction, clusters, mp_roots, refine_cluster


# Stability sets in one parameter, checked numerically.
#
# For a claimed set S of K (spans with exact endpoints) the check evaluates the relative
# spectral abscissa a(K) = max over roots z of Re z / max(1, |z|) (a < 0 iff every root is in
# the open LHP):
#   * inside every span: three interior points and one point at distance delta from each finite
#     end (delta = 1e-6 * max(1, |end|), less than an eighth of the width): must be stable
#     (a < -1e-40 at 40 digits);
#   * outside (the gaps between spans and beyond): the same kind of points: must not be stable;
#   * at every finite endpoint (evaluated at 60 digits): included iff stable there, or excluded
#     where the problem is ill-posed (a denominator zero, polynomial zero); where the leading
#     coefficient vanishes the polynomial of lower degree is the one tested (a nonzero constant
#     has no roots: stable), so a degree drop can be an included endpoint or isolated point;
#   * a scan of a(K) on a grid over each span and each gap (numpy, batched companion
#     eigenvalues), refining interior local maxima inside spans (a missed isolated excluded point
#     shows up as a local maximum reaching 0) and interior local minima in gaps (a missed stable
#     piece shows up as a minimum below 0) by golden-section search.
# Points too close to the axis to decide (|a| < 1e-40 where a sign is expected) are reported as
# inconclusive, never as agreement.


@dataclass
class StabilityCheck:
    ok: bool
    problems: list
    points: int
    inconclusive: list


def _numeric_family(poly, s, K):
    """Coefficients of the numerator in s as exact polynomials in K (lists of Fractions,
    highest power first), and the denominator in K, from a SymPy expression."""
    import sympy

    if isinstance(poly, sympy.Poly) and set(poly.gens) <= {s, K} and (poly.domain.is_ZZ or poly.domain.is_QQ):
        num, den = poly, sympy.Integer(1)
    else:
        expr = sympy.together(sympy.sympify(poly))
        num, den = sympy.fraction(expr)
    P = sympy.Poly(num, s, K)
    n = P.degree(s)
    by_pow: dict = {}
    for (i, j), c in P.terms():
        by_pow.setdefault(i, {})[j] = Fraction(int(c.p), int(c.q))
    coeffs = []
    for i in range(n, -1, -1):
        d = by_pow.get(i, {})
        top = max(d) if d else 0
        coeffs.append([d.get(j, Fraction(0)) for j in range(top, -1, -1)])
    D = sympy.Poly(den, K)
    dco = [Fraction(int(c.p), int(c.q)) for c in D.all_coeffs()]
    return coeffs, dco


def _horner(c, x):
    v = 0 * x
    for ci in c:
        v = v * x + ci
    return v


def _alpha_at_mp(coeffs, dco, Kv, dps=40):
    """(relative spectral abscissa, status) at K = Kv (an mpf) with `dps` digits; status is
    "ok", "undefined" or "zero". Where the leading coefficients vanish (to the working
    precision) the polynomial of lower degree is measured; a nonzero constant gives -1 (no
    roots, the least abscissa)."""
    with mp.workdps(dps):
        Kv = mp.mpf(Kv)
        den = _horner([mp.mpf(c.numerator) / c.denominator for c in dco], Kv)
        vals = [_horner([mp.mpf(c.numerator) / c.denominator for c in cs], Kv) for cs in coeffs]
        big = max(abs(v) for v in vals)
        tiny = mp.mpf(10) ** (-dps + 10)
        if abs(den) <= tiny * max(1, max(abs(mp.mpf(c.numerator) / c.denominator) for c in dco)):
            return None, "undefined"
        if big <= tiny:
            return None, "zero"
        while abs(vals[0]) <= tiny * big:  # a degree drop (big > tiny: some value is not zero)
            vals = vals[1:]
        if len(vals) == 1:
            return mp.mpf(-1), "ok"
        if vals[-1] == 0:
            return mp.mpf(0), "ok"  # an exact root at the origin
        scale = big
        fl = [float(v / scale) for v in vals]
        roots = np.roots(fl) if all(math.isfinite(x) for x in fl) else []
        n = len(vals) - 1
        if len(roots) == n:
            rel = [z.real / max(1.0, abs(z)) for z in roots]
            if max(rel) > 1e-3 or all(abs(r) > 1e-3 for r in rel):
                # a root clearly in the RHP, or every root far from the axis: float64 decides
                return mp.mpf(max(rel)), "ok"
            # only the roots near the axis matter: refine and verify those clusters
            near = [z for z, r in zip(roots, rel) if abs(r) <= 1e-3]
            got = []
            for g in clusters(near, 1e-4):
                z = refine_cluster(vals, complex(sum(g) / len(g)), len(g), dps)
                if z is None or any(abs(z - y) < mp.mpf(10) ** (-dps // 2) * max(1, abs(z)) for y in got):
                    got = None
                    break
                got.append(z)
            if got:
                return max(mp.re(z) / max(1, abs(z)) for z in got), "ok"
        refined = _roots_refined(vals, dps, roots)
        return max(mp.re(z) / max(1, abs(z)) for z in refined), "ok"


def _roots_refined(vals, dps, roots=None):
    """All roots (with multiplicity) of the mpf coefficients `vals` at `dps` digits: numpy
    roots, clusters refined by Newton on the right derivative and verified, the whole set
    checked against a1/a0 and an/a0 (Vieta); mpmath.polyroots when any check fails."""
    n = len(vals) - 1
    with mp.workdps(dps):
        if roots is None:
            big = max(abs(v) for v in vals)
            fl = [float(v / big) for v in vals]
            roots = np.roots(fl) if all(math.isfinite(x) for x in fl) else []
        refined = None
        if len(roots) == n:
            refined = []
            for g in clusters(list(roots), 1e-4):
                z = refine_cluster(vals, complex(sum(g) / len(g)), len(g), dps)
                if z is None:
                    refined = None
                    break
                refined.extend([z] * len(g))
            if refined is not None:
                tol = mp.mpf(10) ** (-dps + 12)
                ssum = sum(refined)
                prod = mp.fprod(refined)
                a1 = -vals[1] / vals[0]
                an = (-1) ** n * vals[-1] / vals[0]
                mag = max(1, max(abs(z) for z in refined)) ** n
                if abs(ssum - a1) > tol * n * max(1, abs(a1), *(abs(z) for z in refined)) \
                        or abs(prod - an) > tol * mag * n:
                    refined = None
        if refined is None:
            refined = mp_roots(vals, dps)
        return refined


def _alpha_grid(coeffs, Ks):
    """Relative spectral abscissa at many float K at once (batched companion eigenvalues);
    NaN where the leading coefficient vanishes."""
    Ks = np.asarray(Ks, dtype=float)
    vals = np.array([np.polyval(cs, Ks) for cs in coeffs])  # (n+1, N); cs: floats
    n = len(coeffs) - 1
    out = np.full(Ks.shape, np.nan)
    lead = vals[0]
    okm = np.abs(lead) > 1e-12 * np.max(np.abs(vals), axis=0)
    if n == 0 or not okm.any():
        return out
    v = vals[:, okm] / lead[okm]
    m = v.shape[1]
    C = np.zeros((m, n, n))
    C[:, 0, :] = -v[1:].T
    if n > 1:
        idx = np.arange(n - 1)
        C[:, idx + 1, idx] = 1.0
    ev = np.linalg.eigvals(C)
    rel = ev.real / np.maximum(1.0, np.abs(ev))
    out[okm] = rel.max(axis=1)
    return out


def _zoom(fvec, a, b, maximize, iters=22, k=9):
    """Local extremum of fvec on [a, b] by repeated grid zooming (vectorized)."""
    best_x, best_f = a, None
    prev = None
    for it in range(iters):
        xs = np.linspace(a, b, k)
        fs = fvec(xs)
        fs = np.where(np.isnan(fs), -np.inf if maximize else np.inf, fs)
        i = int(np.argmax(fs) if maximize else np.argmin(fs))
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
    fa = mp.polyval(cs, a)
    fb = mp.polyval(cs, b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    tol = mp.mpf(10) ** (-dps - 3) * max(1, abs(a), abs(b))
    if b - a <= tol * 1000:  # already refined past the working precision (rounding of a, b)
        return (a + b) / 2
    if (fa > 0) == (fb > 0):
        raise OracleInconclusive("isolating interval without a sign change")
    x = (a + b) / 2
    for _ in range(2000):
        fx, dfx = mp.polyval(cs, x, derivative=True)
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
    import sympy

    x = sympy.sympify(x)
    if x == sympy.oo:
        return mp.inf
    if x == -sympy.oo:
        return -mp.inf
    with mp.workdps(dps + 10):
        if isinstance(x, sympy.CRootOf) and x.is_real:
            # the real root of x.poly in its isolating interval, by a bracketing solver
            iv = x._get_interval()
            fa, fb = as_fraction(iv.a), as_fraction(iv.b)
            a = mp.mpf(fa.numerator) / fa.denominator
            b = mp.mpf(fb.numerator) / fb.denominator
            cs = [mp.mpf(int(c.p)) / int(c.q) for c in x.poly.all_coeffs()]
            return _bracketed_root(cs, a, b, dps)
        roots = [r for r in x.atoms(sympy.CRootOf) if r.is_real]
        if roots:  # an expression in real CRootOf's (a crossing frequency): substitute them first
            x = x.xreplace({r: sympy.Float(mp.nstr(_to_mpf(r, dps + 10), dps + 10), dps + 10) for r in roots})
        return +mp.mpf(str(sympy.N(x, dps)))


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
    prev = -mp.inf
    for lo, hi, _lc, _hc in ends:
        if lo > prev:
            gaps.append((prev, lo))
        prev = hi
    if prev < mp.inf:
        gaps.append((prev, mp.inf))
    if not spans:
        gaps = [(-mp.inf, mp.inf)]

    def pts(lo, hi):
        """Interior sample points of (lo, hi) and the near-end points."""
        out = []
        if lo == -mp.inf and hi == mp.inf:
            out = [mp.mpf(0), mp.mpf(1), mp.mpf(-1), mp.mpf(37), mp.mpf(-37), mp.mpf(1000), mp.mpf(-1000)]
            return out, []
        if lo == -mp.inf:
            out = [hi - 1, hi - 10, hi - 1000]
            near = [(hi, -1)]
        elif hi == mp.inf:
            out = [lo + 1, lo + 10, lo + 1000]
            near = [(lo, 1)]
        else:
            w = hi - lo
            out = [lo + w / 2, lo + w / 10, lo + 9 * w / 10]
            near = [(lo, 1), (hi, -1)]
        near_pts = []
        for e, direction in near:
            delta = mp.mpf(10) ** -6 * max(1, abs(e))
            if lo != -mp.inf and hi != mp.inf:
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
        if abs(a) < mp.mpf(10) ** -20:
            a2, _st = _alpha_at_mp(coeffs, dco, Kv, dps=100)
            if a2 is None or abs(a2) < mp.mpf(10) ** -50:
                return (False if expect is False else None), "axis"
            a = a2
        return bool(a < 0), "ok"

    for lo, hi, lc, hc in ends:
        inner, near = pts(lo, hi)
        for Kv in inner + near:
            st, status = stable_at(Kv, True)
            if st is None:
                inconclusive.append(f"K = {mp.nstr(Kv, 15)} ({status}) inside ({mp.nstr(lo, 10)}, {mp.nstr(hi, 10)})")
            elif not st:
                problems.append(f"K = {mp.nstr(Kv, 15)} is in the set but not stable")
    for lo, hi in gaps:
        if lo == hi:
            continue
        inner, near = pts(lo, hi)
        for Kv in inner + near:
            st, status = stable_at(Kv, False)
            if st:
                problems.append(f"K = {mp.nstr(Kv, 15)} is outside the set but stable")

    def stable_at_end(Kv):
        """At an exact endpoint (given to 70 digits), 60-digit roots; on the axis when
        |a| < 1e-30 (the endpoint's own error moves an axis root by ~1e-70 / sensitivity)."""
        nonlocal npts
        npts += 1
        a, status = _alpha_at_mp(coeffs, dco, Kv, dps=60)
        if status != "ok":
            return None, status
        if abs(a) < mp.mpf(10) ** -30:
            return None, "axis"
        return bool(a < 0), "ok"

    ends_exact = []
    for sp in spans:
        ends_exact.append((_to_mpf(sp.lo, 70), bool(getattr(sp, "lo_closed", False))))
        ends_exact.append((_to_mpf(sp.hi, 70), bool(getattr(sp, "hi_closed", False))))
    for e, closed in ends_exact:
        if e in (mp.inf, -mp.inf):
            continue
        st, status = stable_at_end(e)
        if status in ("undefined", "zero"):
            if closed:
                problems.append(f"endpoint K = {mp.nstr(e, 15)} is included but ill-posed ({status})")
            continue
        if st is None:
            if closed:
                problems.append(f"endpoint K = {mp.nstr(e, 15)} is included but has a root on the axis")
            continue  # on the axis: not stable, as expected for an open end
        if bool(st) != bool(closed):
            problems.append(f"endpoint K = {mp.nstr(e, 15)}: stable={st}, included={closed}")
    # ill-posed points (a denominator zero) must not be inside a span; a point inside a span
    # where the leading coefficient vanishes must be stable (its value at 40 digits is a point
    # next to the degree drop, of full degree: stable on both sides when the drop is inside)
    for name, cs in (("leading coefficient", coeffs[0]), ("denominator", dco)):
        cf = [float(c) for c in cs]
        while cf and cf[0] == 0:
            cf.pop(0)
        if len(cf) < 2:
            continue
        for z in np.roots(cf):
            if abs(z.imag) <= 1e-6 * max(1.0, abs(z)):
                x = z.real
                for lo, hi, _lc, _hc in ends:
                    if float(lo) + 1e-6 * max(1.0, abs(x)) < x < float(hi) - 1e-6 * max(1.0, abs(x)):
                        if name == "denominator":
                            problems.append(f"K ~ {x:.12g} in the set: the {name} vanishes there")
                        elif stable_at(mp.mpf(x), True)[0] is False:
                            problems.append(f"K ~ {x:.12g} in the set (the {name} vanishes there) but not stable")
    if scan:
        fco = [[float(c) for c in cs] for cs in coeffs]

        def alpha_v(xs):
            return _alpha_grid(fco, xs)

        def scan_interval(lo, hi, inside):
            lo_f, hi_f = float(lo), float(hi)
            geo = np.logspace(-3, 4, grid)
            if lo_f == -np.inf and hi_f == np.inf:
                xs = np.concatenate([-geo[::-1], [0.0], geo, np.linspace(-20, 20, grid)])
            elif lo_f == -np.inf:
                xs = np.concatenate([hi_f - geo[::-1] * max(1.0, abs(hi_f)),
                                      hi_f - np.linspace(20, 1e-3, grid)])
            elif hi_f == np.inf:
                xs = np.concatenate([lo_f + geo * max(1.0, abs(lo_f)), lo_f + np.linspace(1e-3, 20, grid)])
            else:
                w = hi_f - lo_f
                if not (w > 0):
                    return
                xs = np.linspace(lo_f + w * 1e-3, hi_f - w * 1e-3, grid)
            xs = np.unique(xs)
            xs = xs[(xs > lo_f) & (xs < hi_f)]
            if len(xs) < 3:
                return
            al = alpha_v(xs)
            for i in range(1, len(xs) - 1):
                a0, a1, a2 = al[i - 1], al[i], al[i + 1]
                if np.isnan(a0) or np.isnan(a1) or np.isnan(a2):
                    continue
                # float64 suspicions are confirmed at 40 digits before being reported (near a
                # double root float64 roots are off by ~1e-8)
                if inside and a1 >= a0 and a1 >= a2 and a1 > -0.05:
                    x, fx = (xs[i], a1) if a1 >= 0 else _zoom(alpha_v, xs[i - 1], xs[i + 1], True)
                    if fx > -1e-9:
                        am, st = _alpha_at_mp(coeffs, dco, mp.mpf(x))
                        if st != "ok" or am > -mp.mpf(10) ** -12:
                            problems.append(f"K ~ {x:.12g} in the set: spectral abscissa reaches "
                                            f"{mp.nstr(am, 3) if am is not None else st} (an excluded point missed?)")
                if not inside and a1 <= a0 and a1 <= a2 and a1 < 0.05:
                    x, fx = (xs[i], a1) if a1 < -1e-9 else _zoom(alpha_v, xs[i - 1], xs[i + 1], False)
                    if fx < -1e-9:
                        am, st = _alpha_at_mp(coeffs, dco, mp.mpf(x))
                        if st == "ok" and am < -mp.mpf(10) ** -30:
                            problems.append(f"K ~ {x:.12g} outside the set but stable (a = {mp.nstr(am, 3)})")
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
    with mp.workdps(dps):
        vals = [_horner([mp.mpf(c.numerator) / c.denominator for c in cs], Kv) for cs in coeffs]
        while vals and abs(vals[0]) < mp.mpf(10) ** (-dps + 20) * max(abs(v) for v in vals):
            vals.pop(0)
        ws: list = []
        k = 0
        while vals and abs(vals[-1]) < mp.mpf(10) ** (-dps + 20) * max(abs(v) for v in vals):
            vals.pop()
            k += 1
        if k:
            ws.append(mp.mpf(0))
        if len(vals) >= 2:
            for g in clusters(_roots_refined(vals, dps), 1e-12):
                z = sum(g) / len(g)
                rel = abs(mp.re(z)) / max(1, abs(z))
                if rel < mp.mpf(10) ** (-dps // 2):
                    w = abs(mp.im(z))
                    if not any(abs(w - x) < mp.mpf(10) ** (-dps // 3) * max(1, w) for x in ws):
                        ws.append(w)
                elif rel < mp.mpf(10) ** -10:
                    raise OracleInconclusive(f"root {mp.nstr(z, 20)} at K = {Kstar}")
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
        if len(got) != len(want) or any(abs(a - b) > mp.mpf(10) ** -15 * max(1, abs(a)) for a, b in zip(got, want)):
            problems.append(f"K* = {c.K}: axis frequencies {[mp.nstr(x, 12) for x in got]}, "
                            f"claimed {[mp.nstr(x, 12) for x in want]}")
    return problems
