"""Second-order step-response specifications (overshoot, peak and settling times), simulated."""

import math

import numpy as np

from .loops import python_control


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
    ctl = python_control()
    sys = ctl.tf([wn * wn], [1.0, 2 * zeta * wn, wn * wn])
    p = np.atleast_1d(sys.poles())
    wd = max(abs(z.imag) for z in p)
    sigma = -max(z.real for z in p)
    t = np.linspace(0.0, 1.6 * math.pi / wd, points)
    res = ctl.step_response(sys, T=t)
    y = np.atleast_1d(res.outputs).ravel()
    final = float(np.real(ctl.dcgain(sys)))
    i = int(np.argmax(y))
    i = min(max(i, 1), len(y) - 2)
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    dt = t[1] - t[0]
    den = y0 - 2 * y1 + y2
    shift = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    tp = t[i] + shift * dt
    ymax = y1 - 0.25 * (y0 - y2) * shift
    out = {"Mp": (ymax - final) / final, "tp": tp, "sigma": sigma}
    env = -math.log(0.02 * math.sqrt(1 - zeta * zeta)) / sigma
    t2 = np.linspace(0.0, 1.5 * env, points)
    y2s = np.atleast_1d(ctl.step_response(sys, T=t2).outputs).ravel()
    outside = np.nonzero(np.abs(y2s - final) > 0.02 * abs(final))[0]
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
    z = np.asarray(zetas, dtype=float)
    w = np.asarray(wns, dtype=float)
    n = len(z)
    A = np.zeros((n, 2, 2))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = -w * w
    A[:, 1, 1] = -2 * z * w
    eig = np.linalg.eigvals(A)
    wd = np.max(np.abs(eig.imag), axis=1)
    sigma = -np.max(eig.real, axis=1)

    lam, V = np.linalg.eig(A)  # distinct eigenvalues (0 < zeta < 1)
    Vinv = np.linalg.inv(V)
    Ainv = np.linalg.inv(A)
    Bv = np.array([0.0, 1.0])

    def simulate(t_end):
        dt = t_end / (points - 1)
        # exact zero-order-hold discretisation: Phi = exp(A dt) = V exp(L dt) V^-1,
        # Gamma = A^-1 (Phi - I) B
        Phi = np.real(np.einsum("nij,nj,njk->nik", V, np.exp(lam * dt[:, None]), Vinv))
        Gam = np.einsum("nij,nj->ni", Ainv, np.einsum("nij,j->ni", Phi, Bv) - Bv)
        x = np.zeros((n, 2))
        ys = np.empty((points, n))
        ys[0] = 0.0
        for k in range(1, points):
            x = np.einsum("nij,nj->ni", Phi, x) + Gam
            ys[k] = w * w * x[:, 0]
        return ys, dt

    ys, dt = simulate(1.6 * math.pi / wd)
    i = np.argmax(ys, axis=0)
    i = np.clip(i, 1, points - 2)
    cols = np.arange(n)
    y0, y1, y2 = ys[i - 1, cols], ys[i, cols], ys[i + 1, cols]
    den = y0 - 2 * y1 + y2
    shift = np.where(den != 0, 0.5 * (y0 - y2) / np.where(den != 0, den, 1), 0.0)
    tp = (i + shift) * dt
    ymax = y1 - 0.25 * (y0 - y2) * shift
    env = -np.log(0.02 * np.sqrt(1 - z * z)) / sigma
    if not settle:
        return {"Mp": ymax - 1.0, "tp": tp, "sigma": sigma}
    ys2, dt2 = simulate(1.5 * env)
    outside = np.abs(ys2 - 1.0) > 0.02
    last = points - 1 - np.argmax(outside[::-1], axis=0)
    ts_true = np.where(outside.any(axis=0), (last + 1) * dt2, 0.0)
    return {"Mp": ymax - 1.0, "tp": tp, "sigma": sigma, "ts_true": ts_true,
            "ts_envelope": env, "dt_settle": dt2}
