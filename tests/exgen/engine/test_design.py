"""PD / PID design and the second-order specs: the notes' formulas and exact unit cases."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp

from exgen.engine.design import (
    KD,
    KI,
    KP,
    overshoot,
    pd_design,
    pd_from_gains,
    peak_time,
    percent_overshoot,
    pid_analysis,
    plant_coefficients,
    settling_time,
    specs,
    wn_from_peak_time,
    wn_from_settling_time,
    zeta_from_overshoot,
)
from exgen.model.errors import UserError
from exgen.engine.lti import S as s
from exgen.engine.routh import routh_table

zeta, wn = sp.symbols("zeta omega_n")


def same(a, b) -> bool:
    return sp.simplify(a - b) == 0


# --------------------------------------------------------------------------------------------
# the notes: PD on 1/(s^2 + s)
# --------------------------------------------------------------------------------------------


def test_notes_pd_gains_symbolic():
    d = pd_design(zeta, wn)  # default plant: the notes' 1/(s^2 + s)
    assert d.KP == wn**2
    assert sp.expand(d.KD - (2 * zeta * wn - 1)) == 0
    assert same(d.zero, -wn**2 / (2 * zeta * wn - 1))          # -K_P/K_D
    assert same(d.alpha, (2 * zeta * wn - 1) / wn**2)
    assert d.beta == 1
    Tm = wn**2 / (s**2 + 2 * zeta * wn * s + wn**2)
    assert same(d.T, Tm + s * d.alpha * Tm)                    # T = Tm + s alpha Tm
    assert same(d.T, (d.KP + d.KD * s) / (s**2 + (d.KD + 1) * s + d.KP))


def test_notes_pd_inverse_symbolic():
    Kp, Kd = sp.symbols("K_P K_D")
    d = pd_from_gains(Kp, Kd)
    assert d.wn == sp.sqrt(Kp)
    assert same(d.zeta, (1 + Kd) / (2 * sp.sqrt(Kp)))


def test_pd_numeric_and_round_trip():
    d = pd_design(sp.Rational(1, 2), 2)
    assert (d.KP, d.KD, d.zero) == (4, 1, -4)
    assert d.alpha == sp.Rational(1, 4)
    assert set(d.poles) == {-1 + sp.sqrt(3) * sp.I, -1 - sp.sqrt(3) * sp.I}
    back = pd_from_gains(d.KP, d.KD)
    assert (back.zeta, back.wn) == (sp.Rational(1, 2), 2)


def test_pd_general_plant():
    d = pd_design(sp.Rational(3, 5), 5, 2 / (s**2 + 3 * s + 1))  # b = 2, a1 = 3, a0 = 1
    assert d.KP == sp.Rational(25 - 1, 2) and d.KD == sp.Rational(6 - 3, 2)
    assert same(d.beta, sp.Rational(24, 25))
    assert same(d.T, 2 * (d.KP + d.KD * s) / (s**2 + 6 * s + 25))


def test_pd_zero_absent_when_KD_is_zero():
    d = pd_design(sp.Rational(1, 2), 1)  # 2 zeta wn = 1 = a1 -> K_D = 0
    assert d.KD == 0 and d.zero is None


def test_plant_coefficients():
    pc = plant_coefficients(2 / (2 * s**2 + 2 * s))
    assert (pc.b, pc.a1, pc.a0) == (1, 1, 0)
    for bad in ((s + 1) / (s**2 + s), 1 / (s**3 + 1), 1 / (s + 1)):
        with pytest.raises(UserError, match="b/\\(s\\^2"):
            plant_coefficients(bad)


def test_negative_gain_reported():
    with pytest.raises(UserError, match="K_D = -.* < 0"):
        pd_design(sp.Rational(1, 10), 1, 1 / (s**2 + 5 * s))
    d = pd_design(sp.Rational(1, 10), 1, 1 / (s**2 + 5 * s), allow_negative=True)
    assert d.KD < 0 and [w.code for w in d.warnings] == ["negative-gain"]
    with pytest.raises(UserError, match="K_P = -3 < 0"):
        pd_design(sp.Rational(1, 2), 1, 1 / (s**2 + s + 4))


@pytest.mark.parametrize("z, w", [(0, 1), (-1, 1), (sp.Rational(1, 2), 0), (sp.Rational(1, 2), -2)])
def test_pd_rejects_bad_specs(z, w):
    with pytest.raises(UserError, match="must be positive"):
        pd_design(z, w)


def test_pd_inverse_needs_positive_wn2():
    with pytest.raises(UserError, match="no natural frequency"):
        pd_from_gains(-1, 1)
    d = pd_from_gains(4, -3)  # zeta = (1 - 3)/4 < 0
    assert d.zeta == sp.Rational(-1, 2) and d.warnings[0].code == "not-stable"


def test_floats_are_refused():
    with pytest.raises(UserError, match="floating-point"):
        pd_design(0.5, 2)


# --------------------------------------------------------------------------------------------
# specs
# --------------------------------------------------------------------------------------------


def test_specs_exact():
    sp_ = specs(sp.Rational(1, 2), 2)
    assert sp_.Mp == sp.exp(-sp.pi / sp.sqrt(3))
    assert sp_.percent == 100 * sp.exp(-sp.pi / sp.sqrt(3))
    assert same(sp_.tp, sp.pi / sp.sqrt(3))
    assert sp_.ts == 4
    assert percent_overshoot(sp.Rational(1, 2)) == sp_.percent
    assert settling_time(zeta, wn) == 4 / (zeta * wn)
    assert peak_time(zeta, wn) == sp.pi / (wn * sp.sqrt(1 - zeta**2))
    assert overshoot(zeta) == sp.exp(-zeta * sp.pi / sp.sqrt(1 - zeta**2))


def test_spec_inverses_exact():
    z = zeta_from_overshoot(sp.Rational(1, 10))
    assert z == sp.log(10) / sp.sqrt(sp.pi**2 + sp.log(10) ** 2)
    assert zeta_from_overshoot(10, percent=True) == z
    with mpmath.workdps(50):
        assert abs(sp.N(overshoot(z), 40) - sp.Rational(1, 10)) < 1e-35
    assert same(wn_from_peak_time(1, sp.Rational(1, 2)), 2 * sp.pi / sp.sqrt(3))
    assert wn_from_settling_time(2, sp.Rational(1, 2)) == 4
    # round trips
    assert same(peak_time(sp.Rational(3, 5), wn_from_peak_time(sp.Rational(7, 2), sp.Rational(3, 5))),
                sp.Rational(7, 2))


@pytest.mark.parametrize(
    "fn, args",
    [
        (overshoot, (1,)),
        (overshoot, (0,)),
        (peak_time, (sp.Rational(3, 2), 1)),
        (settling_time, (sp.Rational(1, 2), 0)),
        (zeta_from_overshoot, (sp.Rational(6, 5),)),
        (zeta_from_overshoot, (0,)),
        (wn_from_peak_time, (-1, sp.Rational(1, 2))),
        (wn_from_settling_time, (1, 1)),
    ],
)
def test_spec_validation(fn, args):
    with pytest.raises(UserError):
        fn(*args)


# --------------------------------------------------------------------------------------------
# PID
# --------------------------------------------------------------------------------------------


def test_notes_pid_characteristic_and_ramp_error():
    a = pid_analysis(b=1, a1=2 * zeta * wn, a0=wn**2)
    assert sp.expand(a.characteristic.as_expr()
                     - (s**3 + (KD + 2 * zeta * wn) * s**2 + (KP + wn**2) * s + KI)) == 0
    assert a.e_ss_ramp == wn**2 / KI and a.e_ss_step == 0
    assert a.stable is None
    c2, c1, c0 = KD + 2 * zeta * wn, KP + wn**2, KI
    assert a.conditions == (c2 > 0, sp.expand(c2 * c1 - c0) > 0, KI > 0)


def test_pid_conditions_agree_with_the_routh_table():
    a = pid_analysis(b=2, a1=3, a0=1)
    t = routh_table(a.characteristic, s, params=(KD, KI, KP))
    for mine, theirs in zip(a.first_column, t.first_column):
        assert sp.simplify(mine - theirs) == 0


def test_pid_numeric():
    a = pid_analysis(kp=2, ki=1, kd=1)  # s^3 + 2 s^2 + 2 s + 1
    assert a.stable is True and a.conditions == () and a.e_ss_ramp == 0
    b = pid_analysis(kp=2, ki=5, kd=1)  # 2*2 - 5 < 0
    assert b.stable is False and b.e_ss_ramp is None
    c = pid_analysis(b=1, a1=3, a0=2, kp=1, ki=4, kd=1)  # s^3 + 4 s^2 + 3 s + 4: stable
    assert c.stable and c.e_ss_ramp == sp.Rational(2, 4)


def test_pid_needs_integral_gain():
    with pytest.raises(UserError, match="K_I = 0"):
        pid_analysis(kp=1, ki=0, kd=1)
