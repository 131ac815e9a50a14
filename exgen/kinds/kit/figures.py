"""Figures of a variant: time responses simulated with numpy, and pole-zero maps.

Floats appear here only (figures are illustrations, never part of a key). Time axes end at
"nice" horizons (``nice_horizon``) so that the pictures of a class share their backgrounds.
"""

from __future__ import annotations

import math

from exgen.kinds.kit.numeric import S, cnum, expm, float_coeffs, tf_pair
from exgen.model.variant import Figure

_NICE_HORIZONS = (1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)


def nice_horizon(t: float) -> float:
    """t rounded up to 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10^k: the end of a figure's time
    axis (few distinct horizons: the pictures of a class share their backgrounds)."""
    if not (t > 0 and math.isfinite(t)):
        return t
    e = math.floor(math.log10(t))
    while True:
        for m in _NICE_HORIZONS:
            nice = m * 10.0**e if e >= 0 else m / 10.0 ** (-e)
            if nice >= t * (1 - 1e-9):
                return nice
        e += 1


def simulate(num: list, den: list, t, kind_input: str = "step"):
    """Response of the proper system num/den (float coefficients, highest power first) to a
    unit step or ramp on the uniform grid t (numpy): controllable canonical form, exact
    zero-order-hold discretization (exact for a step), one matrix product a step."""
    import numpy as np

    num = list(num)
    den = list(den)
    if kind_input == "ramp":
        den = den + [0.0]  # the ramp response is the step response of num/(s den)
    lead = den[0]
    den = [c / lead for c in den]
    num = [c / lead for c in num]
    n = len(den) - 1
    num = [0.0] * (n + 1 - len(num)) + num
    d_ff = num[0]
    c = [num[n - i] - d_ff * den[n - i] for i in range(n)]  # coefficients of s^0 .. s^(n-1)
    if n == 0:
        return np.full(len(t), d_ff)
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1, :] = [-den[n - i] for i in range(n)]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A
    M[n - 1, n] = 1.0
    dt = float(t[1] - t[0])
    E = expm(M * dt, 13)
    Phi, Gam = E[:n, :n], E[:n, n]
    C = np.array(c)
    x = np.zeros(n)
    y = np.empty(len(t))
    for k in range(len(t)):
        y[k] = C @ x + d_ff
        x = Phi @ x + Gam
    return y


def simulate_power_input(T, k: int, t):
    """y(t) for Y(s) = T(s)/s^k (T an exgen.engine.lti.TF, proper): the impulse response of the
    strictly proper N(s)/(D(s) s^k) in controllable canonical form, y(t_j) = C exp(A t_j) B,
    stepped with one matrix exponential on the uniform grid `t`; None when not strictly proper."""
    import numpy as np
    import sympy

    num = [float(c) for c in T.num.all_coeffs()]
    den = [float(c) for c in (T.den * sympy.Poly(S ** k, S)).all_coeffs()]
    lead = den[0]
    den = [c / lead for c in den]
    num = [c / lead for c in num]
    n = len(den) - 1
    if n < 1 or len(num) > n:
        return None
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1, :] = -np.array(den[1:][::-1])
    B = np.zeros(n)
    B[-1] = 1.0
    C = np.zeros(n)
    asc = num[::-1]
    C[: len(asc)] = asc
    dt = float(t[1] - t[0])
    Phi = expm(A * dt, 18)
    x = B.copy()
    out = np.empty(len(t))
    for j in range(len(t)):
        out[j] = C @ x
        x = Phi @ x
    return out


def step_figure(name: str, systems: list, caption: dict, horizon: float | None = None,
                points: int = 241, mark: dict | None = None, kind_input: str = "step",
                extra: list | None = None) -> Figure:
    """A response figure from numeric rational functions [(expr, label Text, style)] (floats
    only here). `extra`: series given directly as (function of t, label, style)."""
    import numpy as np

    polys = []
    slow = None
    for expr, _label, _style in systems:
        num, den = tf_pair(expr)
        n, d = float_coeffs(num), float_coeffs(den)
        polys.append((n, d))
        roots = np.roots(d) if len(d) > 1 else []
        for r in roots:
            if r.real < -1e-9:
                slow = -r.real if slow is None else min(slow, -r.real)
    t_end = nice_horizon(horizon or (6.0 / slow if slow else 10.0))
    t = np.linspace(0.0, t_end, points)
    series = []
    for fn, label, style in extra or ():
        entry = {"label": label, "y": [round(float(fn(v)), 6) for v in t]}
        if style:
            entry["style"] = style
        series.append(entry)
    for (n, d), (_expr, label, style) in zip(polys, systems):
        y = simulate(n, d, t, kind_input)
        entry = {"label": label, "y": [round(float(v), 6) for v in y]}
        if style:
            entry["style"] = style
        series.append(entry)
    data = {"t": [round(float(v), 6) for v in t], "series": series}
    if mark:
        data["mark"] = mark
    return Figure(name=name, kind="response", data=data, caption=caption)


def pz_figure(name: str, poles, zeros, caption: dict) -> Figure:
    """A pole-zero map of exact or complex values, each list sorted (6 decimals)."""
    def pts(values):
        out = []
        for v in values:
            z = complex(v) if isinstance(v, (complex, float, int)) else cnum(v)
            out.append([round(z.real, 6), round(z.imag, 6)])
        return sorted(out)

    return Figure(name=name, kind="pole-zero", data={"poles": pts(poles), "zeros": pts(zeros)},
                  caption=caption)


def roots_figure(name: str, poles, zeros, caption: dict) -> Figure:
    """A pole-zero map of numeric roots in the order given (6 decimals, no signed zeros)."""
    def pts(values):
        out = []
        for z in values:
            re_, im_ = round(z.real, 6), round(z.imag, 6)
            out.append([0.0 if re_ == 0 else re_, 0.0 if im_ == 0 else im_])
        return out

    return Figure(name=name, kind="pole-zero", data={"poles": pts(poles), "zeros": pts(zeros)},
                  caption=caption)
