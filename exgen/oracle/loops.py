"""Loop, steady-state error, PD/PID and disturbance oracles, by python-control."""

import math
from fractions import Fraction

import numpy as np

from .roots import as_fraction, count_roots_numeric, strip_leading_zeros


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

_CONTROL = None


def python_control():
    """python-control, imported on first use (it is slow to import)."""
    global _CONTROL
    if _CONTROL is None:
        import warnings

        import control

        warnings.filterwarnings("ignore", module="control")
        _CONTROL = control
    return _CONTROL


_ORIGIN_TOL = 1e-6
_AXIS_TOL = 1e-6


def _fractions(seq) -> list:
    out = strip_leading_zeros([as_fraction(c) for c in seq])
    return out or [Fraction(0)]


def _poly_mul(a: list, b: list) -> list:
    out = [Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out


def _poly_add(a: list, b: list) -> list:
    n = max(len(a), len(b))
    a = [Fraction(0)] * (n - len(a)) + list(a)
    b = [Fraction(0)] * (n - len(b)) + list(b)
    return strip_leading_zeros([x + y for x, y in zip(a, b)]) or [Fraction(0)]


def _block(blk):
    """Exact (num, den) lists; None is the unit block 1/1."""
    if blk is None:
        return ([Fraction(1)], [Fraction(1)])
    num, den = blk
    return (_fractions(num), _fractions(den))


def _tf(blk):
    ctl = python_control()
    num, den = blk
    return ctl.tf([float(c) for c in num], [float(c) for c in den])


def _classify_loop(poles, exact_coeffs) -> str:
    """'stable' | 'marginal' | 'unstable' for the polynomial with these (float) roots and exact
    coefficients (used only when a root is too close to the axis)."""
    poles = np.atleast_1d(poles)
    if len(exact_coeffs) - 1 == 0:
        return "stable"
    if len(poles) == len(exact_coeffs) - 1 and all(
        abs(p.real) > _AXIS_TOL * max(1.0, abs(p)) for p in poles
    ):
        return "stable" if all(p.real < 0 for p in poles) else "unstable"
    c = count_roots_numeric(exact_coeffs)
    if c.stable:
        return "stable"
    return "marginal" if c.marginal else "unstable"


def _times_s(X, k: int):
    """``X * tf(s^k)`` (k > 0) or ``X * tf(1, s^-k)`` (k < 0): for a SISO transfer function
    with float coefficients, the same coefficient arrays (bit for bit: what
    `TransferFunction.__mul__` computes, its zero padding and additions included) built
    without the generic MIMO product."""
    ctl = python_control()
    num, den = X.num_array[0, 0], X.den_array[0, 0]
    if X.issiso() and num.dtype == np.float64 and den.dtype == np.float64:
        if k >= 0:
            return ctl.tf(np.polymul(num, [1] + [0] * k) + 0.0, den + 0.0, X.dt)
        return ctl.tf(num + 0.0, np.polymul(den, [1] + [0] * -k) + 0.0, X.dt)
    if k >= 0:
        return X * ctl.tf([1] + [0] * k, [1])
    return X * ctl.tf([1], [1] + [0] * -k)


def _limit0(X, k: int = 0):
    """lim_{s->0} s^k X(s) as a float: finite, 0.0, +inf/-inf (a pole remains at the origin;
    the sign is that of X on the small positive real axis). Returns (value, order) where order
    is the multiplicity of the remaining pole of s^k X at the origin (negative for a zero)."""
    ctl = python_control()
    if k:
        X = _times_s(X, k)
    Xm = X.minreal(_ORIGIN_TOL)
    num = np.atleast_1d(Xm.num_array[0, 0])
    if not np.any(num):
        return 0.0, -1
    p = np.atleast_1d(Xm.poles())
    z = np.atleast_1d(Xm.zeros())
    m = int(np.sum(np.abs(p) < _ORIGIN_TOL)) - int(np.sum(np.abs(z) < _ORIGIN_TOL))
    if m < 0:
        return 0.0, m
    if m == 0:
        return float(np.real(ctl.dcgain(Xm))), 0
    v = complex(Xm(1e-7, warn_infinite=False)).real
    return (math.inf if v > 0 else -math.inf), m


def oracle_loop_stability(G, H=None) -> str:
    """Closed-loop verdict for forward path G and sensor H from the poles of
    python-control's `feedback(G, H)` (den(G) den(H) + num(G) num(H), no cancellation)."""
    g, h = _block(G), _block(H)
    T = python_control().feedback(_tf(g), _tf(h))
    delta = _poly_add(_poly_mul(g[1], h[1]), _poly_mul(g[0], h[0]))
    return _classify_loop(T.poles(), delta)


INPUT_ORDER = {"step": 1, "ramp": 2, "parabola": 3}


def oracle_ess(G, H=None, F=None, input: str = "step", outputs: bool = True) -> dict:
    """Steady state of the loop of the notes, numerically (python-control).

    Returns a dict: 'ill_posed' (bool; then nothing else), 'verdict' ('stable' | 'marginal' |
    'unstable'), 'type', 'Kp', 'Kv', 'Ka' (floats, inf for infinite), 'prefilter_ok', and
    'e_ss', 'e_y_ss', 'y_ss' (float, +-inf, or None when there is no limit). Unit inputs:
    R = 1/s, 1/s^2, 1/s^3 (r = t^2/2). With ``outputs=False`` (a caller that checks only the
    error e = r - z) 'e_y_ss' and 'y_ss' are not computed (absent)."""
    ctl = python_control()
    g, h, f = _block(G), _block(H), _block(F)
    # the part that does not depend on F is computed once per exact (G, H, input): a kind
    # checks the same loop with several prefilters
    key = (tuple(g[0]), tuple(g[1]), tuple(h[0]), tuple(h[1]), input)
    base = _LOOPS.get(key)
    if base is None:
        base = _oracle_ess_loop(g, h, input)
        if len(_LOOPS) >= 256:
            _LOOPS.clear()
        _LOOPS[key] = base
    if base is None:
        return {"ill_posed": True}
    out, T, e_ss = base
    out = dict(out)
    Fc = _tf(f)
    verdict = out["verdict"]
    # prefilter: poles in the open LHP or at the origin
    fp = np.atleast_1d(Fc.poles())
    fp = [p for p in fp if abs(p) >= _ORIGIN_TOL]
    if all(p.real < -_AXIS_TOL * max(1.0, abs(p)) for p in fp):
        f_ok = True
    elif any(p.real > _AXIS_TOL * max(1.0, abs(p)) for p in fp):
        f_ok = False
    else:
        den = list(f[1])
        while den and den[-1] == 0:
            den.pop()
        c = count_roots_numeric(den) if len(den) > 1 else None
        f_ok = c is None or c.stable
    out["prefilter_ok"] = f_ok
    k = INPUT_ORDER[input]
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
        out[name] = _limit0(_times_s(X, -k), 1)[0]  # X R, R = 1/s^k
    return out


_LOOPS: dict = {}  # its own table: the oracles share no code with the exact path


def _oracle_ess_loop(g, h, input):
    """The F-independent part of `oracle_ess` for exact blocks g, h: None when ill-posed, else
    ({'ill_posed', 'verdict', 'type', 'Kp', 'Kv', 'Ka'}, Y/R = feedback(G, H), e_ss)."""
    ctl = python_control()
    delta = _poly_add(_poly_mul(g[1], h[1]), _poly_mul(g[0], h[0]))
    open_deg = max(len(g[1]) + len(h[1]), len(g[0]) + len(h[0])) - 2
    if delta == [0] or len(delta) - 1 < open_deg:
        return None
    Gc, Hc = _tf(g), _tf(h)
    T = ctl.feedback(Gc, Hc)  # Y/R
    verdict = _classify_loop(T.poles(), delta)
    L = Hc * Gc
    out = {"ill_posed": False, "verdict": verdict}
    kp, m = _limit0(L, 0)
    out["type"] = max(m, 0)
    out["Kp"] = math.inf if m > 0 else kp
    kv, m1 = _limit0(L, 1)
    out["Kv"] = math.inf if m1 > 0 else kv
    ka, m2 = _limit0(L, 2)
    out["Ka"] = math.inf if m2 > 0 else ka
    e_ss = None
    if verdict == "stable":
        k = INPUT_ORDER[input]
        E_R = ctl.feedback(ctl.tf([1], [1]), L)
        e_ss = _limit0(_times_s(E_R, -k), 1)[0]  # E/R R, R = 1/s^k
    return out, T, e_ss


def simulate_final_value(num, den, input: str = "step", *, horizon: float | None = None,
                         points: int = 20001) -> float:
    """Value at the end of a long simulation (python-control `forced_response`) of the stable
    system num/den driven by a unit step / ramp / parabola: a check of the dcgain approach."""
    ctl = python_control()
    sys = ctl.tf([float(c) for c in num], [float(c) for c in den])
    p = np.atleast_1d(sys.poles())
    slow = min(abs(x.real) for x in p) if len(p) else 1.0
    t_end = horizon or 30.0 / slow
    t = np.linspace(0.0, t_end, points)
    k = INPUT_ORDER[input]
    u = t ** (k - 1) / math.factorial(k - 1)
    res = ctl.forced_response(sys, T=t, U=u)
    return float(np.atleast_1d(res.outputs)[-1])





def oracle_pd_loop(b, a1, a0, kp, kd, s0: complex = 0.3 + 0.7j) -> dict:
    """Closed loop of K = kp + kd s on b/(s^2 + a1 s + a0) (python-control `feedback`):
    'poles' (sorted by imaginary part), 'zeros', 'T(s0)' and the (zeta, wn) read off the poles
    (wn = sqrt(p1 p2), zeta = -(p1 + p2) / (2 wn)) when p1 p2 > 0."""
    ctl = python_control()
    P = ctl.tf([float(b)], [1.0, float(a1), float(a0)])
    K = ctl.tf([float(kd), float(kp)], [1.0]) if float(kd) != 0 else ctl.tf([float(kp)], [1.0])
    T = ctl.feedback(P * K, 1)
    # the poles from Y/Du = P/(1 + PK), whose numerator is never zero (T is 0 when K = 0)
    poles = sorted(np.atleast_1d(ctl.feedback(P, K).poles()), key=lambda z: (z.imag, z.real))
    zeros = list(np.atleast_1d(T.zeros())) if len(T.num_array[0, 0]) > 1 else []
    out = {"poles": poles, "zeros": zeros, "T(s0)": complex(T(s0))}
    if len(poles) == 2:
        prod = (poles[0] * poles[1]).real
        if prod > 0:
            wn = math.sqrt(prod)
            out["wn"] = wn
            out["zeta"] = -(poles[0] + poles[1]).real / (2 * wn)
    return out



def oracle_pid(b, a1, a0, kp, ki, kd, errors: bool = True) -> dict:
    """PID K = kp + ki/s + kd s on b/(s^2 + a1 s + a0), unity feedback (python-control):
    'char' (monic closed-loop denominator of `feedback`, highest power first), 'verdict',
    'e_ss_step', 'e_ss_ramp' (None when not stable; not computed with ``errors=False``, for a
    caller that checks the errors with `oracle_ess`)."""
    ctl = python_control()
    P = ((as_fraction(b),), (1, as_fraction(a1), as_fraction(a0)))
    K = ((as_fraction(kd), as_fraction(kp), as_fraction(ki)), (1, 0))
    Pc, Kc = _tf(_block(P)), _tf(_block(K))
    T = ctl.feedback(Pc * Kc, 1)
    den = np.atleast_1d(T.den_array[0, 0]).astype(float)
    exact = _poly_add(_poly_mul(list(P[1]), list(K[1])), _poly_mul(list(P[0]), list(K[0])))
    verdict = _classify_loop(T.poles(), exact)
    out = {"char": list(den / den[0]), "verdict": verdict}
    if not errors:
        return out
    if verdict != "stable":
        out["e_ss_step"] = out["e_ss_ramp"] = None
        return out
    E = ctl.feedback(ctl.tf([1], [1]), Pc * Kc)
    out["e_ss_step"] = _limit0(_times_s(E, -1), 1)[0]  # E/s
    out["e_ss_ramp"] = _limit0(_times_s(E, -2), 1)[0]  # E/s^2
    return out


# -- disturbances --



def oracle_disturbance(P, K) -> dict:
    """Steady-state gains to y of step r, du, dy, dn for plant P and controller K (blocks as
    (num, den) exact coefficient sequences, lowest terms; K may be improper), by python-control:
    T_r = feedback(P K, 1), T_du = feedback(P, K), T_dy = feedback(1, P K), T_dn = -T_r and
    `dcgain` of each. Returns 'ill_posed', 'verdict', 'gains' (None unless stable) and
    'rejected' (disturbances with |gain| < 1e-9)."""
    ctl = python_control()
    p, k = _block(P), _block(K)
    open_den = _poly_mul(p[1], k[1])
    pk = _poly_mul(p[0], k[0])
    delta = _poly_add(open_den, pk)
    if delta == [0] or len(delta) < max(len(open_den), len(pk)):
        return {"ill_posed": True}
    Pc, Kc = _tf(p), _tf(k)
    L = Pc * Kc
    T_r = ctl.feedback(L, 1)
    verdict = _classify_loop(T_r.poles(), delta)
    out = {"ill_posed": False, "verdict": verdict, "gains": None, "rejected": None}
    if verdict != "stable":
        return out
    T_du = ctl.feedback(Pc, Kc)
    T_dy = ctl.feedback(ctl.tf([1], [1]), L)
    g = {
        "r": float(np.real(ctl.dcgain(T_r))),
        "du": float(np.real(ctl.dcgain(T_du))),
        "dy": float(np.real(ctl.dcgain(T_dy))),
    }
    g["dn"] = -g["r"]
    out["gains"] = g
    out["rejected"] = tuple(n for n in ("du", "dy", "dn") if abs(g[n]) < 1e-9)
    return out
