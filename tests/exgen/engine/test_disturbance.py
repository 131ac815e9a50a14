"""Disturbances: the notes' four examples (P, PI, PD, PID on K0/(Ts + 1)) and exact cases."""

from __future__ import annotations

import random

import pytest
import sympy as sp
from hurwitz_numeric import grid, hurwitz_at, hurwitz_family
from sympy import Rational

from exgen.engine.disturbance import AMPLITUDE_SYMBOLS, disturbance, large_gain
from exgen.model.errors import UserError
from exgen.engine.lti import S as s
from exgen.engine.stability import Span

K0, T, KP, KI, KD = sp.symbols("K_0 T K_P K_I K_D")
r, du, dy, dn = (AMPLITUDE_SYMBOLS[k] for k in ("r", "du", "dy", "dn"))
P = K0 / (T * s + 1)


def same(a, b) -> bool:
    return sp.cancel(sp.together(a - b)) == 0


def p_form():
    """The notes' y_ss for P and PD control."""
    return (K0 / (1 + K0 * KP) * du + K0 * KP / (1 + K0 * KP) * (r - dn)
            + 1 / (1 + K0 * KP) * dy)


def test_notes_example_1_P():
    res = disturbance(P, KP)
    assert same(res.Y_Du, K0 / (T * s + 1 + K0 * KP))
    assert same(res.Y_R, K0 * KP / (T * s + 1 + K0 * KP))
    assert same(res.Y_Dy, (T * s + 1) / (T * s + 1 + K0 * KP))
    assert same(res.Y_Dn, -res.Y_R)
    assert same(res.y_ss, p_form())
    assert res.rejected == ()
    assert res.stable is None and res.reasons["stable"].code == "assumed"
    assert "assumed" in res.reasons["y_ss"].en
    lg = large_gain(res, KP)
    assert same(lg.y_ss, r - dn)                       # a large K_P: y_ss -> r - dn
    assert same(lg.approx, du / KP + (r - dn) + dy / (K0 * KP))   # the notes' approximation


def test_notes_example_2_PI():
    res = disturbance(P, (KP * s + KI) / s)
    den = T * s**2 + (K0 * KP + 1) * s + K0 * KI
    assert same(res.Y_Du, K0 * s / den)
    assert same(res.Y_R, K0 * (KP * s + KI) / den)
    assert same(res.Y_Dy, s * (T * s + 1) / den)
    assert same(res.y_ss, r - dn)
    assert res.rejected == ("du", "dy")                # rejected whatever the gains
    assert bool(res.condition.subs({T: 1, K0: 2, KP: 1, KI: 3})) is True
    assert bool(res.condition.subs({T: 1, K0: 2, KP: 1, KI: -3})) is False
    assert same(large_gain(res, KP).y_ss, r - dn)


def test_notes_example_3_PD():
    res = disturbance(P, KP + KD * s)
    den = T * s + 1 + K0 * (KP + KD * s)
    assert same(res.Y_Du, K0 / den)
    assert same(res.Y_R, K0 * (KP + KD * s) / den)
    assert same(res.Y_Dy, (T * s + 1) / den)
    assert same(res.y_ss, p_form())                    # same as P
    assert res.rejected == ()
    lg = large_gain(res, KP)
    assert same(lg.y_ss, r - dn)
    assert same(lg.approx, du / KP + (r - dn) + dy / (K0 * KP))


def test_notes_example_4_PID():
    res = disturbance(P, (KD * s**2 + KP * s + KI) / s)
    den = (K0 * KD + T) * s**2 + (K0 * KP + 1) * s + K0 * KI
    assert same(res.Y_Du, K0 * s / den)
    assert same(res.Y_R, K0 * (KD * s**2 + KP * s + KI) / den)
    assert same(res.Y_Dy, (T * s + 1) * s / den)
    assert same(res.y_ss, r - dn)
    assert res.rejected == ("du", "dy")
    # stability: the three coefficients with one sign
    assert bool(res.condition.subs({T: 1, K0: 1, KD: 1, KP: 1, KI: 1})) is True
    assert bool(res.condition.subs({T: 1, K0: 1, KD: -2, KP: 1, KI: 1})) is False


def test_numeric_amplitudes_and_gains():
    res = disturbance(2 / (s + 1), 3, r=1, du=2, dy=3, dn=sp.Rational(1, 2))
    assert res.stable is True
    assert res.gains == {"r": sp.Rational(6, 7), "du": sp.Rational(2, 7),
                         "dy": sp.Rational(1, 7), "dn": sp.Rational(-6, 7)}
    assert res.y_ss == sp.Rational(6, 7) * sp.Rational(1, 2) + sp.Rational(4, 7) + sp.Rational(3, 7)
    sym = disturbance(2 / (s + 1), 3)
    assert same(sym.y_ss, sp.Rational(6, 7) * (r - dn) + sp.Rational(2, 7) * du + dy / 7)


def test_unstable_loop_has_no_steady_state():
    res = disturbance(2 / (s - 1), sp.Rational(1, 4))
    assert res.stable is False and res.y_ss is None and res.gains is None
    assert res.reasons["y_ss"].code == "unstable"
    with pytest.raises(UserError, match="not stable"):
        large_gain(res, KP)


def test_integrator_in_the_plant_rejects_output_disturbances():
    res = disturbance(1 / (s * (s + 1)), 2)
    assert res.stable is True
    assert res.rejected == ("dy",)
    assert res.gains["du"] == sp.Rational(1, 2) and res.gains["r"] == 1


def test_hidden_unstable_cancellation_between_plant_and_controller():
    res = disturbance(1 / (s - 1), (s - 1) / (s + 2))
    assert res.stable is False and res.y_ss is None


def test_improper_controller_is_allowed_but_not_plant():
    assert disturbance(1 / (s + 1), 1 + s).stable is True
    with pytest.raises(UserError, match="P\\(s\\) is improper"):
        disturbance(s**2 / (s + 1), 1)


def test_ill_posed_loop():
    with pytest.raises(UserError, match="ill-posed"):
        disturbance(1 / (s + 1), -(s + 1))


def test_bad_amplitude():
    with pytest.raises(UserError, match="exact"):
        disturbance(1 / (s + 1), 1, r=0.5)


def test_deterministic():
    a = disturbance(P, (KP * s + KI) / s)
    b = disturbance(P, (KP * s + KI) / s)
    assert str(a.y_ss) == str(b.y_ss) and str(a.Y_Dy) == str(b.Y_Dy)


# ---- issue 12: loops no gain stabilises get no steady state (numeric roots as the oracle) -----


def test_never_stable_symbolic_loops_have_no_steady_state():
    rng = random.Random(5)
    # K0/(T s + 1) with K_I/s^2: T s^3 + s^2 + K0 K_I, no s term (the example)
    res = disturbance(P, KI / s**2)
    delta = res.characteristic.as_expr()
    for _ in range(300):
        vals = {x: sp.Rational(rng.randint(-50, 50), rng.choice([1, 4])) for x in (T, K0, KI)}
        if vals[T] != 0:
            assert not hurwitz_at(delta, s, vals)
    assert res.stable is False and res.y_ss is None and res.gains is None and res.rejected == ()
    assert res.reasons["stable"].code == "never-stable" and res.reasons["y_ss"].code == "never-stable"
    assert "s term" in res.reasons["y_ss"].en and "termo em s" in res.reasons["y_ss"].pt
    # 4/((s - 2)(s + 2)(s + 5)) with K_P: s^3 + 5 s^2 - 4 s + 4 (K_P - 5): -4 < 0 < 1 for every K_P
    res = disturbance(4 / ((s - 2) * (s + 2) * (s + 5)), KP)
    at = hurwitz_family(res.characteristic.as_expr(), s, KP)
    assert not any(at(k) for k in grid(-100, 100, 4000))
    assert res.stable is False and res.y_ss is None
    assert res.stability.stable_set == () and res.stability.never[0] == "opposite-signs"


def test_one_parameter_disturbance_loop_has_its_exact_stable_set():
    # K0 = 2, T = 1, P control: s + 1 + 2 K_P, stable iff K_P > -1/2 (by hand)
    res = disturbance(2 / (s + 1), KP)
    assert res.stable is None and res.stability.stable_set == (Span(Rational(-1, 2), sp.oo),)
    at = hurwitz_family(res.characteristic.as_expr(), s, KP)
    assert all(at(k) == (k > Rational(-1, 2)) for k in grid(-3, 3, 120) if k != Rational(-1, 2))
