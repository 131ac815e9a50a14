"""Exact loop algebra, designs and disturbances against the independent numeric oracles.

Each engine function is run on at least 300 random cases in the default run (5,000 under
``-m slow``) and must agree with its oracle in every case. The generators are deterministic
(seeded `random.Random`) and build every block in lowest terms from small integer / dyadic
coefficients (exact in floats, so that the oracle's origin tests are clean); cancellations
*between* blocks (G and H, P and K) are generated on purpose, unstable ones included.
"""

from __future__ import annotations

import math
import random
from collections import Counter
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from exgen import oracle
from exgen.engine.design import (
    KD as sKD,
    KI as sKI,
    KP as sKP,
    overshoot,
    pd_design,
    pd_from_gains,
    peak_time,
    pid_analysis,
    settling_time,
    wn_from_peak_time,
    wn_from_settling_time,
    zeta_from_overshoot,
)
from exgen.engine.disturbance import disturbance, large_gain
from exgen.model.errors import UserError
from exgen.engine.lti import S as s
from exgen.engine.lti import ess
from grader.parse import parse_set

N_FAST = 300
N_SLOW = 5000
INF = math.inf


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------


def pmul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def to_expr(coeffs):
    n = len(coeffs) - 1
    return sp.Add(*[sp.Rational(Fraction(c).numerator, Fraction(c).denominator) * s ** (n - i)
                    for i, c in enumerate(coeffs)])


def coprime(num, den) -> bool:
    def poly(c):
        return sp.Poly([sp.Rational(Fraction(x).numerator, Fraction(x).denominator) for x in c], s)

    return poly(num).gcd(poly(den)).degree() == 0


def close(a, b, rtol=1e-6, atol=1e-8) -> bool:
    """Exact value `a` (SymPy, possibly +-oo or None) against the oracle's float `b`."""
    if a is None or b is None:
        return a is None and b is None
    if a in (sp.oo, -sp.oo) or b in (INF, -INF):
        return (a == sp.oo and b == INF) or (a == -sp.oo and b == -INF)
    af = float(a)
    return abs(af - b) <= atol + rtol * max(abs(af), abs(b))


GAINS = [1, 2, 3, 5, 10, -1, -2, Fraction(1, 2), Fraction(3, 4), Fraction(5, 2), Fraction(-3, 2)]


def rand_factor(rng):
    r = rng.random()
    if r < 0.15:
        return [1, 0]
    if r < 0.65:
        return [1, rng.randint(-2, 6)]
    return [1, rng.randint(-1, 5), rng.randint(0, 10)]


def rand_block(rng, max_den=3, min_den=1, share=()):
    """(num, den) coefficient lists of a proper block in lowest terms, and its factors."""
    while True:
        dfs = [rand_factor(rng) for _ in range(rng.randint(min_den, max_den))]
        if share and rng.random() < 0.5:
            dfs.append(rng.choice(share))
        dd = sum(len(f) - 1 for f in dfs)
        nfs, deg = [], 0
        for _ in range(rng.randint(0, 2)):
            f = rand_factor(rng)
            if deg + len(f) - 1 <= dd:
                nfs.append(f)
                deg += len(f) - 1
        num = [rng.choice(GAINS)]
        for f in nfs:
            num = pmul(num, f)
        den = [1]
        for f in dfs:
            den = pmul(den, f)
        if coprime(num, den):
            return (num, den), dfs + nfs


def rand_loop(rng):
    (g, fs) = rand_block(rng, 3, 1)
    h = f = None
    if rng.random() < 0.6:
        h, _ = rand_block(rng, 2, 0, share=fs)  # shares a factor of G half of the time
    if rng.random() < 0.4:
        f, _ = rand_block(rng, 2, 0)
    return g, h, f, rng.choice(["step", "ramp", "parabola"])


def expr_of(block):
    return None if block is None else to_expr(block[0]) / to_expr(block[1])


# --------------------------------------------------------------------------------------------
# steady-state error
# --------------------------------------------------------------------------------------------


def fast_and_slow(fast_seed: int, slow_seed: int, parts: int = 1):
    """The (n, seeds) of a property run: N_FAST cases by default; N_SLOW under the slow marker,
    in `parts` runs of N_SLOW // parts cases (seeds slow_seed, slow_seed + 1, ...)."""
    slow = (N_SLOW // parts, tuple(range(slow_seed, slow_seed + parts)))
    return pytest.mark.parametrize(
        "n, seeds", [(N_FAST, (fast_seed,)), pytest.param(*slow, marks=pytest.mark.slow)], ids=["fast", "slow"])


def run_ess(n, seed):
    rng = random.Random(seed)
    stats = Counter()
    bad = []
    for _ in range(n):
        g, h, f, inp = rand_loop(rng)
        o = oracle.oracle_ess(g, h, f, inp)
        try:
            r = ess(expr_of(g), expr_of(h), expr_of(f), inp)
        except UserError as exc:
            stats["ill-posed"] += 1
            if not o["ill_posed"] or "ill-posed" not in str(exc):
                bad.append(("error", g, h, f, inp, str(exc), o))
            continue
        if o["ill_posed"]:
            bad.append(("not ill-posed", g, h, f, inp))
            continue
        v = r.stability.verdict
        stats[v] += 1
        if v != o["verdict"]:
            bad.append(("verdict", g, h, f, inp, v, o["verdict"]))
            continue
        if r.type != o["type"]:
            bad.append(("type", g, h, f, inp, r.type, o["type"]))
        for key in ("Kp", "Kv", "Ka", "e_ss", "e_y_ss", "y_ss"):
            a, b = getattr(r, key), o[key]
            if not close(a, b):
                bad.append((key, g, h, f, inp, a, b))
        if v == "stable":
            for key in ("e_ss", "e_y_ss", "y_ss"):
                a = getattr(r, key)
                kind = "None" if a is None else "oo" if a in (sp.oo, -sp.oo) else "0" if a == 0 else "finite"
                stats[f"{key}:{kind}"] += 1
    return stats, bad


def check_ess(n, seed):
    stats, bad = run_ess(n, seed)
    print(f"\ness: {n} cases, split {dict(sorted(stats.items()))}")
    assert not bad, f"{len(bad)} disagreements, first: {bad[:3]}"
    # the generator must exercise every branch
    assert stats["stable"] > 0.25 * n and stats["unstable"] > 0.2 * n and stats["marginal"] > 0
    for key in ("e_ss", "e_y_ss", "y_ss"):
        for kind in ("0", "finite", "oo"):
            assert stats[f"{key}:{kind}"] > 0, (key, kind)
    assert stats["e_y_ss:None"] > 0  # unstable prefilters


@fast_and_slow(1, 1001)
def test_ess_vs_oracle(n, seeds):
    for seed in seeds:
        check_ess(n, seed)


def test_ess_symbolic_gain_vs_oracle():
    """The symbolic path: G with a gain K; the Routh conditions evaluated at random K decide
    stability as the oracle does, and the symbolic values evaluated at K agree with it."""
    rng = random.Random(7)
    K = sp.Symbol("K")
    bad = []
    split = Counter()
    cases = 0
    while cases < 300:
        g, h, f, inp = rand_loop(rng)
        if f is not None and rng.random() < 0.5:
            f = None
        G = K * expr_of(g)
        try:
            r = ess(G, expr_of(h), expr_of(f), inp)
        except UserError:
            continue
        for _ in range(3):
            k = Fraction(rng.randint(-40, 80), rng.choice([1, 2, 4]))
            if k == 0:
                continue
            gk = ([c * k for c in g[0]], g[1])
            o = oracle.oracle_ess(gk, h, f, inp)
            if o["ill_posed"]:
                continue
            cases += 1
            if r.stable is False:
                ok = o["verdict"] != "stable"
            else:
                holds = bool(r.condition.subs(K, sp.Rational(k.numerator, k.denominator)))
                ok = holds == (o["verdict"] == "stable")
            split[o["verdict"]] += 1
            if not ok:
                bad.append(("stability", g, h, f, inp, k, r.conditions, o["verdict"]))
                continue
            if o["verdict"] != "stable":
                continue
            kk = sp.Rational(k.numerator, k.denominator)
            for key in ("e_ss", "e_y_ss", "y_ss"):
                a = getattr(r, key)
                if a is None and r.reasons[key].code == "sign-depends":
                    # the sign of the infinity depends on K: K must lie in the oracle's sign's set
                    want = "oo" if o[key] == INF else "-oo" if o[key] == -INF else None
                    if want is None or not parse_set(r.sign_conditions[key][want], variable="K").contains(kk):
                        bad.append((key, g, h, f, inp, k, r.sign_conditions[key], o[key]))
                    continue
                if a is not None and a.free_symbols:
                    a = a.subs(K, kk)
                    if a.has(sp.sign):
                        a = sp.simplify(a)
                if not close(a, o[key]):
                    bad.append((key, g, h, f, inp, k, getattr(r, key), o[key]))
    print(f"\nsymbolic ess: {cases} (case, K) pairs, oracle verdicts {dict(split)}")
    assert split["stable"] > 50 and split["unstable"] > 50
    assert not bad, bad[:3]


def test_ess_dcgain_confirmed_by_simulation():
    """The oracle's limits (dcgain approach) agree with long simulations on a few loops."""
    rng = random.Random(11)
    done = 0
    ctl = oracle.python_control()
    while done < 12:
        g, h, f, inp = rand_loop(rng)
        o = oracle.oracle_ess(g, h, None, inp)
        if o.get("verdict") != "stable" or o["e_ss"] in (INF, -INF):
            continue
        Gc = ctl.tf([float(c) for c in g[0]], [float(c) for c in g[1]])
        Hc = ctl.tf([1.0], [1.0]) if h is None else ctl.tf([float(c) for c in h[0]], [float(c) for c in h[1]])
        E = ctl.feedback(ctl.tf([1], [1]), Hc * Gc)
        poles = E.poles()
        if min(abs(p.real) for p in poles) < 0.05:
            continue
        num = np.atleast_1d(E.num_array[0, 0])
        den = np.atleast_1d(E.den_array[0, 0])
        sim = oracle.simulate_final_value(num, den, inp)
        r = ess(expr_of(g), expr_of(h), None, inp)
        assert abs(sim - float(r.e_ss)) < 1e-3 * max(1, abs(sim)), (g, h, inp, sim, r.e_ss)
        done += 1


# --------------------------------------------------------------------------------------------
# PD design
# --------------------------------------------------------------------------------------------


def rand_q(rng, lo, hi, dens=(1, 2, 4, 5, 10)):
    d = rng.choice(dens)
    return Fraction(rng.randint(int(lo * d), int(hi * d)), d)


def R(x):
    x = Fraction(x)
    return sp.Rational(x.numerator, x.denominator)


def rand_plant(rng):
    b = rng.choice([1, 2, 3, Fraction(1, 2), 5, -1, -2])
    return b, rng.randint(-3, 6), rng.randint(-4, 10)


def run_pd(n, seed):
    rng = random.Random(seed)
    bad = []
    for _ in range(n):
        b, a1, a0 = rand_plant(rng)
        zeta = rand_q(rng, 0.05, 2.0, (20, 10, 4))
        if zeta <= 0:
            zeta = Fraction(1, 2)
        wn = rand_q(rng, 0.2, 12, (1, 2, 5, 10))
        if wn <= 0:
            wn = Fraction(1)
        zeta_e = R(zeta) if rng.random() < 0.8 else sp.sqrt(2) / 2
        d = pd_design(zeta_e, R(wn), b=R(b), a1=a1, a0=a0, allow_negative=True)
        o = oracle.oracle_pd_loop(b, a1, a0, float(d.KP), float(d.KD))
        want = oracle.desired_poles(float(zeta_e), float(wn))
        got = o["poles"]
        if len(got) != 2 or any(abs(x - y) > 1e-7 * max(1, abs(y)) for x, y in zip(got, want)):
            bad.append(("poles", b, a1, a0, zeta_e, wn, got, want))
            continue
        exact_poles = sorted((complex(sp.N(p)) for p in d.poles), key=lambda z: (z.imag, z.real))
        if any(abs(x - y) > 1e-7 * max(1, abs(y)) for x, y in zip(exact_poles, want)):
            bad.append(("exact poles", d.poles, want))
        if d.zero is None:
            if o["zeros"]:
                bad.append(("zero", d.KD, o["zeros"]))
        elif len(o["zeros"]) != 1 or abs(o["zeros"][0] - float(d.zero)) > 1e-7 * max(1, abs(float(d.zero))):
            bad.append(("zero", d.zero, o["zeros"]))
        s0 = 0.3 + 0.7j
        w = float(wn)
        tm = w * w / (s0 * s0 + 2 * float(zeta_e) * w * s0 + w * w)
        via_alpha = (float(d.beta) + s0 * float(d.alpha)) * tm
        if abs(via_alpha - o["T(s0)"]) > 1e-9 * max(1, abs(via_alpha)):
            bad.append(("alpha/beta", d.alpha, d.beta, via_alpha, o["T(s0)"]))
        negative = float(d.KP) < 0 or float(d.KD) < 0
        try:
            pd_design(zeta_e, R(wn), b=R(b), a1=a1, a0=a0)
            raised = False
        except UserError:
            raised = True
        if raised != negative:
            bad.append(("negative gains", b, a1, a0, zeta_e, wn, d.KP, d.KD))
    return bad


@fast_and_slow(2, 1002)
def test_pd_design_vs_oracle(n, seeds):
    bad = [b for seed in seeds for b in run_pd(n, seed)]
    assert not bad, bad[:3]


def run_pd_inverse(n, seed):
    rng = random.Random(seed)
    bad = []
    done = 0
    while done < n:
        b, a1, a0 = rand_plant(rng)
        kp = rand_q(rng, -5, 30, (1, 2, 4))
        kd = rand_q(rng, -3, 10, (1, 2, 4))
        if Fraction(b) * kp + a0 <= 0:
            with pytest.raises(UserError):
                pd_from_gains(R(kp), R(kd), b=R(b), a1=a1, a0=a0)
            continue
        done += 1
        d = pd_from_gains(R(kp), R(kd), b=R(b), a1=a1, a0=a0)
        o = oracle.oracle_pd_loop(b, a1, a0, float(kp), float(kd))
        if abs(float(d.wn) - o["wn"]) > 1e-9 * o["wn"] or abs(float(d.zeta) - o["zeta"]) > 1e-8 * max(1, abs(o["zeta"])):
            bad.append((b, a1, a0, kp, kd, d.zeta, d.wn, o))
    return bad


@fast_and_slow(3, 1003)
def test_pd_inverse_vs_oracle(n, seeds):
    bad = [b for seed in seeds for b in run_pd_inverse(n, seed)]
    assert not bad, bad[:3]


# --------------------------------------------------------------------------------------------
# second-order specs (simulation)
# --------------------------------------------------------------------------------------------


def run_specs(n, seed):
    rng = random.Random(seed)
    zetas, wns, exact = [], [], []
    for _ in range(n):
        z = Fraction(rng.randint(1, 18), 20) if rng.random() < 0.9 else None
        ze = R(z) if z is not None else sp.sqrt(2) / 2
        w = rand_q(rng, 0.2, 20, (1, 2, 5, 10))
        if w <= 0:
            w = Fraction(1)
        zetas.append(float(ze))
        wns.append(float(w))
        exact.append((overshoot(ze), peak_time(ze, R(w)), settling_time(ze, R(w))))
    m = oracle.step_specs_batch(zetas, wns)
    bad = []
    for i, (mp, tp, ts) in enumerate(exact):
        if abs(float(mp) - m["Mp"][i]) > 1e-6:
            bad.append(("Mp", zetas[i], wns[i], mp, m["Mp"][i]))
        if abs(float(tp) - m["tp"][i]) > 1e-5 * float(tp):
            bad.append(("tp", zetas[i], wns[i], tp, m["tp"][i]))
        # ts is the course's approximation 4/(zeta wn): 4 / sigma with sigma from the poles,
        # and the true 2 % settling time never exceeds the envelope bound
        if abs(float(ts) - 4 / m["sigma"][i]) > 1e-9 * float(ts):
            bad.append(("ts", zetas[i], wns[i], ts, 4 / m["sigma"][i]))
        if m["ts_true"][i] > m["ts_envelope"][i] + 2 * m["dt_settle"][i]:
            bad.append(("ts envelope", zetas[i], wns[i], m["ts_true"][i], m["ts_envelope"][i]))
    return bad


@fast_and_slow(4, 1004, parts=10)
def test_specs_vs_simulation(n, seeds):
    bad = [b for seed in seeds for b in run_specs(n, seed)]
    assert not bad, bad[:3]


def test_batch_simulation_matches_python_control():
    rng = random.Random(5)
    zs = [rng.uniform(0.05, 0.9) for _ in range(6)]
    ws = [rng.uniform(0.3, 15) for _ in range(6)]
    m = oracle.step_specs_batch(zs, ws)
    for i, (z, w) in enumerate(zip(zs, ws)):
        one = oracle.oracle_step_specs(z, w)
        assert abs(one["Mp"] - m["Mp"][i]) < 1e-9
        assert abs(one["tp"] - m["tp"][i]) < 1e-9 * one["tp"] + 1e-12
        assert abs(one["ts_true"] - m["ts_true"][i]) <= 1e-9 + 1e-9 * one["ts_true"]


def run_spec_inverses(n, seed):
    rng = random.Random(seed)
    mps, tps, tss, zs, ws, ws2 = [], [], [], [], [], []
    for _ in range(n):
        percent = rng.random() < 0.2
        mp = Fraction(rng.randint(1, 700), 10) if percent else Fraction(rng.randint(1, 70), 100)
        z = zeta_from_overshoot(R(mp), percent=percent)
        tp = rand_q(rng, 0.1, 10, (1, 2, 10))
        tp = tp if tp > 0 else Fraction(1)
        ts = rand_q(rng, 0.2, 20, (1, 2, 10))
        ts = ts if ts > 0 else Fraction(2)
        w = wn_from_peak_time(R(tp), z)
        w2 = wn_from_settling_time(R(ts), z)
        mps.append(float(mp / 100 if percent else mp))
        tps.append(float(tp))
        tss.append(float(ts))
        zs.append(float(z))
        ws.append(float(w))
        ws2.append(float(w2))
    m = oracle.step_specs_batch(zs, ws, settle=False)
    m2 = oracle.step_specs_batch(zs, ws2, points=3, settle=False)
    bad = []
    for i in range(n):
        if abs(m["Mp"][i] - mps[i]) > 1e-6:
            bad.append(("zeta from Mp", mps[i], zs[i], m["Mp"][i]))
        if abs(m["tp"][i] - tps[i]) > 1e-5 * tps[i]:
            bad.append(("wn from tp", tps[i], ws[i], m["tp"][i]))
        if abs(4 / m2["sigma"][i] - tss[i]) > 1e-9 * tss[i]:
            bad.append(("wn from ts", tss[i], ws2[i], 4 / m2["sigma"][i]))
    return bad


@fast_and_slow(6, 1006, parts=10)
def test_spec_inverses_vs_simulation(n, seeds):
    bad = [b for seed in seeds for b in run_spec_inverses(n, seed)]
    assert not bad, bad[:3]


# --------------------------------------------------------------------------------------------
# PID
# --------------------------------------------------------------------------------------------


def run_pid(n, seed):
    rng = random.Random(seed)
    bad = []
    split = Counter()
    symbolic = {}
    # a pool of plants, so that the symbolic analysis of each is reused for many gains
    pool = [rand_plant(rng) for _ in range(max(50, n // 12))]
    for _ in range(n):
        b, a1, a0 = rng.choice(pool)
        kp = rand_q(rng, -3, 20, (1, 2, 4))
        ki = rand_q(rng, -2, 15, (1, 2, 4))
        if ki == 0:
            ki = Fraction(1)
        kd = rand_q(rng, -3, 8, (1, 2, 4))
        a = pid_analysis(b=R(b), a1=a1, a0=a0, kp=R(kp), ki=R(ki), kd=R(kd))
        o = oracle.oracle_pid(b, a1, a0, kp, ki, kd)
        split[o["verdict"]] += 1
        coeffs = [float(c) for c in a.characteristic.all_coeffs()]
        if len(coeffs) != len(o["char"]) or any(abs(x - y) > 1e-9 * max(1, abs(y)) for x, y in zip(coeffs, o["char"])):
            bad.append(("char", b, a1, a0, kp, ki, kd, coeffs, o["char"]))
        if a.stable != (o["verdict"] == "stable"):
            bad.append(("stable", b, a1, a0, kp, ki, kd, a.conditions, o["verdict"]))
            continue
        # the symbolic conditions of the plant, evaluated at the gains
        key = (b, a1, a0)
        if key not in symbolic:
            symbolic[key] = pid_analysis(b=R(b), a1=a1, a0=a0)
        sub = {sKP: R(kp), sKI: R(ki), sKD: R(kd)}
        holds = all(bool(c.xreplace(sub)) for c in symbolic[key].conditions)
        if holds != (o["verdict"] == "stable"):
            bad.append(("conditions", key, symbolic[key].conditions, kp, ki, kd, o["verdict"]))
        if a.stable:
            if not close(a.e_ss_step, o["e_ss_step"]) or not close(a.e_ss_ramp, o["e_ss_ramp"]):
                bad.append(("e_ss", b, a1, a0, kp, ki, kd, a.e_ss_step, a.e_ss_ramp, o))
            ramp = symbolic[key].e_ss_ramp
            ramp = ramp.xreplace(sub) if ramp is not None and ramp.free_symbols else ramp
            if not close(ramp, o["e_ss_ramp"]):
                bad.append(("symbolic ramp e_ss", key, symbolic[key].e_ss_ramp, o["e_ss_ramp"]))
    return bad, split


def test_pid_vs_oracle():
    bad, split = run_pid(N_FAST, 8)
    print(f"\npid: {N_FAST} cases, oracle verdicts {dict(split)}")
    assert split["stable"] > 0.2 * N_FAST and split["unstable"] > 0.2 * N_FAST
    assert not bad, bad[:3]


@pytest.mark.slow
def test_pid_vs_oracle_slow():
    bad, _ = run_pid(N_SLOW, 1008)
    assert not bad, bad[:3]


# --------------------------------------------------------------------------------------------
# disturbances
# --------------------------------------------------------------------------------------------


def rand_plant_block(rng):
    while True:
        if rng.random() < 0.4:
            k0 = rng.choice([1, 2, 5, Fraction(1, 2), -1, 3])
            T = rng.choice([1, 2, Fraction(1, 2), 4, -1, Fraction(1, 4)])
            num, den = [k0], [T, 1]
        else:
            b = rng.choice([1, 2, Fraction(1, 2), 4, -1])
            num = [b] if rng.random() < 0.7 else pmul([b], [1, rng.randint(-2, 5)])
            den = [1, rng.randint(-2, 6), rng.randint(-2, 10)]
        if coprime(num, den):
            return (num, den)


def rand_controller(rng):
    kind = rng.choice(["P", "PI", "PD", "PID"])
    kp = rand_q(rng, -2, 20, (1, 2, 4))
    ki = rand_q(rng, -1, 10, (1, 2, 4)) or Fraction(1)
    kd = rand_q(rng, -1, 6, (1, 2, 4)) or Fraction(1, 2)
    if kind == "P":
        return kind, ([kp or 1], [1])
    if kind == "PI":
        return kind, ([kp, ki], [1, 0])
    if kind == "PD":
        return kind, ([kd, kp], [1])
    return kind, ([kd, kp, ki], [1, 0])


def run_disturbance(n, seed):
    rng = random.Random(seed)
    bad = []
    split = Counter()
    for _ in range(n):
        p = rand_plant_block(rng)
        kind, k = rand_controller(rng)
        amps = [rand_q(rng, -5, 5, (1, 2)) for _ in range(4)]
        o = oracle.oracle_disturbance(p, k)
        try:
            r = disturbance(expr_of(p), expr_of(k), *[R(a) for a in amps])
        except UserError as exc:
            if not o["ill_posed"]:
                bad.append(("error", p, k, str(exc)))
            split["ill-posed"] += 1
            continue
        if o["ill_posed"]:
            bad.append(("not ill-posed", p, k))
            continue
        split[(kind, r.stability.verdict)] += 1
        if r.stability.verdict != o["verdict"]:
            bad.append(("verdict", p, k, r.stability.verdict, o["verdict"]))
            continue
        if o["gains"] is None:
            if r.gains is not None or r.y_ss is not None:
                bad.append(("gains of an unstable loop", p, k))
            continue
        for name in ("r", "du", "dy", "dn"):
            if not close(r.gains[name], o["gains"][name]):
                bad.append(("gain", name, p, k, r.gains[name], o["gains"][name]))
        if r.rejected != o["rejected"]:
            bad.append(("rejected", p, k, r.rejected, o["rejected"]))
        y = sum(o["gains"][nm] * float(a) for nm, a in zip(("r", "du", "dy", "dn"), amps))
        if not close(r.y_ss, y):
            bad.append(("y_ss", p, k, amps, r.y_ss, y))
    return bad, split


def test_disturbance_vs_oracle():
    bad, split = run_disturbance(N_FAST, 9)
    print(f"\ndisturbance: {N_FAST} cases, split {dict(sorted(split.items(), key=str))}")
    stable = sum(v for k, v in split.items() if k[1:] == ("stable",))
    assert stable > 0.3 * N_FAST and N_FAST - stable > 0.1 * N_FAST
    assert not bad, bad[:3]


@pytest.mark.slow
def test_disturbance_vs_oracle_slow():
    bad, _ = run_disturbance(N_SLOW, 1009)
    assert not bad, bad[:3]


def run_large_gain(n, seed):
    """K_P -> oo: the engine's limit of y_ss (symbolic K_P) against the oracle's steady-state
    gains at K_P = 1e7 (when that loop is stable)."""
    rng = random.Random(seed)
    bad = []
    done = 0
    while done < n:
        p = rand_plant_block(rng)
        kind, k = rand_controller(rng)
        KPs = sp.Symbol("K_P")
        if kind == "P":
            K = KPs
            knum = lambda v: ([v], [1])  # noqa: E731
        elif kind == "PI":
            ki = R(k[0][1])
            K = (KPs * s + ki) / s
            knum = lambda v, ki=k[0][1]: ([v, ki], [1, 0])  # noqa: E731
        elif kind == "PD":
            kd = R(k[0][0])
            K = KPs + kd * s
            knum = lambda v, kd=k[0][0]: ([kd, v], [1])  # noqa: E731
        else:
            kd, ki = R(k[0][0]), R(k[0][2])
            K = (kd * s**2 + KPs * s + ki) / s
            knum = lambda v, kd=k[0][0], ki=k[0][2]: ([kd, v, ki], [1, 0])  # noqa: E731
        try:
            r = disturbance(expr_of(p), K)
        except UserError:
            continue
        if r.gains is None:
            continue
        big = 10**7
        o = oracle.oracle_disturbance(p, knum(big))
        if o.get("verdict") != "stable":
            continue
        done += 1
        lg = large_gain(r, KPs)
        for name in ("r", "du", "dy", "dn"):
            lim = lg.limits[name]
            got = o["gains"][name]
            if lim in (sp.oo, -sp.oo) or lim.free_symbols:
                bad.append(("unbounded limit", p, kind, name, lim))
                continue
            lead = lg.leading[name]
            # |gain(1e7) - limit| must be of the order of the first neglected term: the limit
            # is right to ~1e-5 relative, and a zero limit decays like the leading term
            if abs(float(lim) - got) > 1e-4 * max(1, abs(got)):
                bad.append(("limit", p, kind, name, lim, got))
            if lim == 0 and got != 0:
                est = float(lead.subs(KPs, big))
                if abs(est - got) > 1e-3 * abs(got):
                    bad.append(("leading", p, kind, name, lead, got))
    return bad


@fast_and_slow(10, 1010)
def test_large_gain_vs_oracle(n, seeds):
    bad = [b for seed in seeds for b in run_large_gain(n, seed)]
    assert not bad, bad[:3]


def test_oracle_shares_no_code_with_the_exact_path():
    import ast
    import inspect
    from pathlib import Path

    package = Path(inspect.getfile(oracle)).parent
    for path in sorted(package.glob("*.py")):  # every module of the package
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                assert node.level <= 1, (path.name, node.module)  # relative: only its own package
                assert not (node.module or "").startswith("exgen"), node.module
            elif isinstance(node, ast.Import):
                assert not any(a.name.startswith("exgen") for a in node.names)
