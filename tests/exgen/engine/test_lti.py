"""Exact loop algebra and steady-state errors: the notes' examples and exact unit cases."""

from __future__ import annotations

import random

import numpy as np
import pytest
import sympy as sp
from hurwitz_numeric import grid, hurwitz_at, hurwitz_family

from exgen.model.errors import UserError
from exgen.engine.lti import (
    S as s,
    as_tf,
    characteristic_polynomial,
    closed_loop,
    error_constants,
    ess,
    system_type,
)

oo = sp.oo


def same(a, b) -> bool:
    return sp.cancel(sp.together(a - b)) == 0


# --------------------------------------------------------------------------------------------
# the notes' sensor example: G = 5/(s+1), H = (s+1)/(s(s+50))
# --------------------------------------------------------------------------------------------

G_N = 5 / (s + 1)
H_N = (s + 1) / (s * (s + 50))


def test_notes_sensor_example_ramp():
    r = ess(G_N, H_N, input="ramp")
    assert r.type == 1
    assert r.Kp == oo and r.Kv == sp.Rational(1, 10) and r.Ka == 0
    assert r.e_ss == 10                 # z(t) follows a ramp with error 1/Kv
    assert r.y_ss == 50                 # y(t) -> 50 for a ramp r(t)
    assert r.e_y_ss == oo               # so r - y grows without bound (F = 1)
    assert r.stable is True
    assert r.reasons["e_ss"].code == "final-value"
    assert r.reasons["e_y_ss"].code == "unbounded"


def test_notes_sensor_example_prefilter_F_equals_H():
    r = ess(G_N, H_N, F=H_N, input="ramp")
    assert r.e_y_ss == 10               # e^_ss = 10 with F = H
    assert r.e_ss == 10
    assert same(r.Y_Rhat, r.Z_R)        # Y/R^ = Z/R = HG/(1 + HG)
    assert same(r.Ehat_Rhat, r.E_R)     # E^/R^ = E/R


def test_notes_sensor_example_transfer_functions_are_exact():
    r = ess(G_N, H_N, input="ramp")
    # exact: s^2 + 50 s + 5 (the notes write the approximation (s + 50)(s + 1/10))
    assert same(r.Y_R, 5 * s * (s + 50) / ((s + 1) * (s**2 + 50 * s + 5)))
    assert same(r.Z_R, 5 / (s**2 + 50 * s + 5))
    assert same(r.E_R, s * (s + 50) / (s**2 + 50 * s + 5))
    assert not same(r.Z_R, 5 / ((s + 50) * (s + sp.Rational(1, 10))))
    # the characteristic polynomial keeps the (s + 1) cancelled between H and G
    assert sp.expand(r.characteristic - (s + 1) * (s**2 + 50 * s + 5)) == 0
    assert same(r.HG, 5 / (s * (s + 50)))


def test_notes_sensor_example_step():
    r = ess(G_N, H_N, input="step")
    assert r.e_ss == 0      # z follows a step without error
    assert r.y_ss == 0      # but y goes to 0: H has a pole at the origin
    assert r.e_y_ss == 1


# --------------------------------------------------------------------------------------------
# the notes' PI / PD / PID examples (symbolic)
# --------------------------------------------------------------------------------------------

KP, KI, KD, zeta, wn = sp.symbols("K_P K_I K_D zeta omega_n")
P2 = 1 / (s**2 + 2 * zeta * wn * s + wn**2)


def test_notes_PI_on_second_order_plant():
    G = (KP * s + KI) / s * P2
    r = ess(G, input="ramp")
    assert r.type == 1
    assert r.e_ss == wn**2 / KI
    assert r.stable is None and r.reasons["stable"].code == "conditional"
    assert "assuming" in r.reasons["e_ss"].en and "supondo" in r.reasons["e_ss"].pt
    assert same(r.Y_R, (KP * s + KI) / (s * (s**2 + 2 * zeta * wn * s + wn**2) + KI + KP * s))
    assert same(r.E_R, s * (s**2 + 2 * zeta * wn * s + wn**2)
                / (s**3 + 2 * zeta * wn * s**2 + (KP + wn**2) * s + KI))
    # Routh conditions of s^3 + 2 zeta wn s^2 + (K_P + wn^2) s + K_I
    at = {zeta: sp.Rational(1, 2), wn: 2, KP: 1}
    cond = r.condition.subs(at)
    assert bool(cond.subs(KI, 9)) is True and bool(cond.subs(KI, 11)) is False
    assert bool(cond.subs(KI, -1)) is False


def test_notes_PID_on_second_order_plant():
    G = (KD * s**2 + KP * s + KI) / s * P2
    r = ess(G, input="ramp")
    assert r.e_ss == wn**2 / KI
    assert same(r.Y_R, (KD * s**2 + KP * s + KI)
                / (s**3 + (KD + 2 * zeta * wn) * s**2 + (KP + wn**2) * s + KI))
    assert ess(G, input="step").e_ss == 0
    assert ess(G, input="parabola").e_ss == oo


def test_notes_PD_on_type_1_plant():
    G = (KP + KD * s) / (s**2 + s)
    r = ess(G, input="ramp")
    assert r.type == 1 and r.Kv == KP and r.e_ss == 1 / KP
    assert same(r.Y_R, (KP + KD * s) / (s**2 + (KD + 1) * s + KP))
    assert set(r.conditions) == {KD + 1 > 0, KP > 0}


def test_notes_routh_example_conditions():
    K = sp.Symbol("K")
    r = ess(K * (s + 1) / (s * (s - 1) * (s + 6)), input="step")
    assert sp.expand(r.characteristic - (s**3 + 5 * s**2 + (K - 6) * s + K)) == 0
    for k, ok in ((8, True), (sp.Rational(15, 2), False), (7, False), (-1, False), (100, True)):
        assert bool(r.condition.subs(K, k)) is ok


def test_mirror_branch_of_the_routh_conditions():
    """A symbolic leading coefficient: stable when every first-column entry is negative too."""
    K = sp.Symbol("K")
    r = ess(K * s / (s - 2), input="step")  # Delta = (1 + K) s - 2: only the negative branch
    assert r.conditions == (-K - 1 > 0,) and r.stability.mirror is None
    for k, ok in ((-2, True), (-5, True), (0, False), (5, False), (-1, False)):
        assert bool(r.condition.subs(K, k)) is ok
    M = sp.Symbol("M")
    r = ess(M / (K * s), input="step")  # Delta = K s + M: both branches
    assert r.stability.mirror is not None
    for k, m, ok in ((1, 2, True), (-1, -2, True), (1, -2, False), (-1, 2, False)):
        assert bool(r.condition.subs({K: k, M: m})) is ok


# --------------------------------------------------------------------------------------------
# types, constants and the final value policy
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "L, typ, Kp, Kv, Ka",
    [
        (2 / (s + 1), 0, 2, 0, 0),
        (2 / (s * (s + 4)), 1, oo, sp.Rational(1, 2), 0),
        (6 * (s + 1) / (s**2 * (s + 3)), 2, oo, oo, 2),
        ((s + 1) / s**3, 3, oo, oo, oo),
        (s / (s + 1) ** 2, 0, 0, 0, 0),  # zero at the origin: "negative type" -> type 0, Kp = 0
    ],
)
def test_type_and_error_constants(L, typ, Kp, Kv, Ka):
    assert error_constants(L) == (typ, Kp, Kv, Ka)
    assert system_type(L) == typ


@pytest.mark.parametrize(
    "G, inp, e",
    [
        (2 / (s + 1), "step", sp.Rational(1, 3)),
        (2 / (s + 1), "ramp", oo),
        (4 / (s * (s + 2)), "step", 0),
        (4 / (s * (s + 2)), "ramp", sp.Rational(1, 2)),
        (4 / (s * (s + 2)), "parabola", oo),
        (2 * (s + 1) / (s**2 * (s + 4)), "parabola", 2),
        (s / ((s + 1) * (s + 2)), "step", 1),
    ],
)
def test_unit_input_errors(G, inp, e):
    assert ess(G, input=inp).e_ss == e


def test_open_loop_unstable_but_closed_loop_stable_gives_signed_values():
    r = ess(3 / (s - 1), input="step")        # Delta = s + 2, Kp = -3
    assert r.stable and r.Kp == -3
    assert r.e_ss == sp.Rational(-1, 2)        # 1/(1 + Kp)
    assert ess(3 / (s - 1), input="ramp").e_ss == -oo


def test_unstable_loop_has_no_final_value():
    r = ess(1 / (s - 2), input="step")
    assert r.stable is False
    assert r.e_ss is None and r.e_y_ss is None and r.y_ss is None
    assert r.reasons["e_ss"].code == "unstable"
    assert "unstable" in r.reasons["e_ss"].en and "instável" in r.reasons["e_ss"].pt
    assert r.stability.rhp == 1


def test_marginal_loop_is_undefined():
    r = ess(1 / s**2, input="step")           # Delta = s^2 + 1
    assert r.stability.verdict == "marginal" and r.e_ss is None
    assert r.reasons["e_ss"].code == "marginal"


def test_hidden_unstable_cancellation_is_not_stable():
    """(s - 1) cancels between G and H, so HG looks stable; the loop is not."""
    G = (s - 1) / ((s + 2) * (s + 3))
    H = 1 / (s - 1)
    assert same(closed_loop(G, H).L.expr, 1 / ((s + 2) * (s + 3)))
    r = ess(G, H, input="step")
    assert r.stable is False and r.e_ss is None
    delta = characteristic_polynomial(G, H)
    assert sp.expand(delta.as_expr() - (s - 1) * (s**2 + 5 * s + 7)) == 0


def test_cancellation_at_the_origin_between_blocks_is_marginal():
    r = ess(1 / s, s / (s + 1), input="step")  # Delta = s (s + 2)
    assert r.stability.verdict == "marginal" and r.e_ss is None


def test_unstable_prefilter():
    r = ess(2 / (s + 1), F=1 / (s - 1), input="step")
    assert r.e_ss == sp.Rational(1, 3)
    assert r.e_y_ss is None and r.y_ss is None
    assert r.reasons["y_ss"].code == "prefilter"


def test_prefilter_with_integrator_is_allowed():
    r = ess(2 / (s + 1), F=1 / s, input="step")  # r = F r^ is a ramp
    assert r.y_ss == oo and r.e_y_ss == -oo   # y ~ 2t/3 grows, r^ - y -> -oo


def test_parabola_is_t_squared_over_two():
    # type 2, Ka = 2: e_ss = 1/Ka for r = t^2/2
    assert ess(2 / s**2 * (s + 1) / (s + 4) * 4, input="parabola").e_ss == sp.Rational(1, 2)


def test_deterministic_output():
    a = ess(G_N, H_N, F=H_N, input="ramp")
    b = ess(G_N, H_N, F=H_N, input="ramp")
    assert repr(a) == repr(b) and str(a.Y_Rhat) == str(b.Y_Rhat)


def test_symbol_named_s_with_assumptions_is_s():
    s_real = sp.Symbol("s", real=True)
    assert ess(2 / (s_real + 1), input="step").e_ss == sp.Rational(1, 3)


def test_rational_coefficients():
    r = ess(sp.Rational(1, 3) / (s + sp.Rational(1, 10)), input="step")
    assert r.e_ss == sp.Rational(3, 13)


# --------------------------------------------------------------------------------------------
# validation: one clear line
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"G": s**2 / (s + 1)}, "improper"),
        ({"G": sp.exp(s) / (s + 1)}, "not a rational function"),
        ({"G": sp.sqrt(s) / (s + 1)}, "not a rational function"),
        ({"G": sp.Float(0.5) / (s + 1)}, "floating-point"),
        ({"G": sp.Integer(0)}, "is zero"),
        ({"G": sp.zoo}, "zero denominator"),
        ({"G": 1 / (s + 1), "H": s**3 / (s + 1)}, "H(s) is improper"),
        ({"G": sp.Integer(-1)}, "ill-posed"),
        ({"G": -s / (s + 1)}, "ill-posed"),
        ({"G": 1 / (s + 1), "input": "impulse"}, "unknown input"),
        ({"G": "not math"}, "expression"),
    ],
)
def test_user_errors(kwargs, words):
    with pytest.raises(UserError) as exc:
        ess(**kwargs)
    msg = str(exc.value)
    assert words in msg and "\n" not in msg


def test_numeric_required():
    K = sp.Symbol("K")
    with pytest.raises(UserError, match="parameter K where a number is needed"):
        as_tf(K / (s + 1), numeric=True)
    with pytest.raises(UserError, match="zero denominator"):
        as_tf(sp.Integer(1) / sp.Integer(0))
    with pytest.raises(UserError, match="unknown symbol M"):
        as_tf(sp.Symbol("M") / (s + K), params=[K])


def test_zero_denominator_expression():
    with pytest.raises(UserError, match="zero denominator"):
        as_tf(sp.Mul(1, sp.Pow(s - s, -1, evaluate=False), evaluate=False))


# --------------------------------------------------------------------------------------------
# issue 12: loops that no parameter value stabilises, signs that depend on the parameters,
# hidden unstable modes, repeated conditions. Expectations are written by hand or computed
# from numeric roots (tests/support/hurwitz_numeric.py), never from the engine.
# --------------------------------------------------------------------------------------------

K, T, K0 = sp.symbols("K T K_0")
GRID = grid(-50, 50, 2000) + grid(-1, 1, 400)  # exact rationals, fine near 0


@pytest.mark.parametrize("G, inp, why", [
    # s^3 + 2 s^2 + K: no s term, never Hurwitz (the example, e_ss was 2/K)
    (K / (s**2 * (s + 2)), "parabola", "missing-term"),
    # s^3 + s^2 - 6 s + K: the coefficients of s^3 and s have opposite signs for every K
    (K / (s * (s - 2) * (s + 3)), "ramp", "opposite-signs"),
    # s^3 + 5 s^2 - 4 s + 4 (K - 5) (the disturbance example, as a forward path)
    (4 * K / ((s - 2) * (s + 2) * (s + 5)), "step", "opposite-signs"),
])
def test_never_stable_for_one_parameter(G, inp, why):
    r = ess(G, input=inp)
    at = hurwitz_family(r.loop.delta.as_expr(), s, K)
    assert not any(at(k) for k in GRID)  # numeric: no K on the grid
    assert r.stable is False and r.stability.verdict == "never-stable"
    assert r.stability.never[0] == why and r.stability.stable_set == ()
    assert r.e_ss is None and r.e_y_ss is None and r.y_ss is None
    for key in ("e_ss", "e_y_ss", "y_ss"):
        assert r.reasons[key].code == "never-stable"
    assert r.reasons["stable"].code == "never-stable"
    assert "not stable for any value" in r.reasons["stable"].en
    assert "nenhum valor" in r.reasons["stable"].pt
    assert r.conditions == ()


def test_never_stable_with_several_parameters():
    # K0 K_I / (s^2 (T s + 1)): T s^3 + s^2 + K0 K_I, no s term for any T, K0, K_I
    KI = sp.Symbol("K_I")
    r = ess(K0 * KI / (s**2 * (T * s + 1)), input="step")
    delta = r.loop.delta.as_expr()
    rng = random.Random(3)
    for _ in range(300):
        vals = {x: sp.Rational(rng.randint(-60, 60), rng.choice([1, 2, 7])) for x in (T, K0, KI)}
        if vals[T] != 0:
            assert not hurwitz_at(delta, s, vals)
    assert r.stability.verdict == "never-stable" and r.stability.never[0] == "missing-term"
    assert r.stability.stable_set is None and r.e_ss is None
    # T s^2 + s - T K: the coefficients T and -T K... product -T^2 K has no fixed sign: undecided
    # by the sufficient tests, and indeed stable for T = 1, K = -1 (s^2 + s + 1)
    r = ess(-T * K / (s * (T * s + 1)), input="step")
    assert r.stability.verdict == "conditional"
    assert hurwitz_at(r.loop.delta.as_expr(), s, {T: 1, K: -1})


def test_stable_set_of_one_parameter_matches_numeric_roots():
    """Random loops K G(s) (small integer poles and zeros, some unstable): the engine's verdict
    and exact stable set against numpy roots on a grid of K."""
    rng = random.Random(12)
    seen = {"never-stable": 0, "conditional": 0}
    for _ in range(60):
        poles = [rng.choice([0, 0, 1, 2, -1, -2, -3, -5]) for _ in range(rng.randint(2, 3))]
        zeros = [rng.choice([-1, -4, 2]) for _ in range(rng.randint(0, len(poles) - 1))]
        G = K * sp.Mul(*[s + z for z in zeros]) / sp.Mul(*[s + p for p in poles])
        try:
            r = ess(G, input="step")
        except UserError:
            continue
        st = r.stability
        seen[st.verdict] += 1
        delta = r.loop.delta.as_expr()
        at = hurwitz_family(delta, s, K)
        numeric = {k: at(k) for k in grid(-40, 40, 320)}
        if st.verdict == "never-stable":
            assert not any(numeric.values()), (G, [k for k, v in numeric.items() if v][:3])
            assert r.e_ss is None
        else:
            ends = [e for span in st.stable_set for e in (span.lo, span.hi) if e.is_finite]
            for k, ok in numeric.items():
                if any(abs(float(k - e)) < 1e-6 for e in ends):  # the boundary: a root on the axis
                    continue
                assert st.stable_set.contains(k) == ok, (G, k)
    assert seen["never-stable"] >= 5 and seen["conditional"] >= 5, seen


def test_infinite_value_with_a_parameter_dependent_sign_is_none_with_both_conditions():
    # Y/R = K/(s + 1 + K), stable iff K > -1; for a unit ramp y ~ K/(1 + K) t: +oo for K > 0,
    # -oo for -1 < K < 0 (by hand); e = r - y ~ t/(1 + K) > 0: +oo
    r = ess(K / (s + 1), input="ramp")
    assert r.y_ss is None and r.reasons["y_ss"].code == "sign-depends"
    assert r.sign_conditions["y_ss"] == {"oo": "K ∈ (0, oo)", "-oo": "K ∈ (-1, 0)"}
    assert r.e_ss == oo and r.e_y_ss == oo
    assert "+∞ for K ∈ (0, ∞), −∞ for K ∈ (-1, 0)" in r.reasons["y_ss"].en
    assert "+∞ para K ∈ (0; ∞), −∞ para K ∈ (-1; 0)" in r.reasons["y_ss"].pt
    # F = 1/s and a step: the same y; r^ - y ~ (1 - K/(1 + K)) ... = t/(1 + K) - ... by hand:
    # s E^ = 1 - K/(s (s + 1 + K)) ~ -K/(1 + K) / s: +oo for -1 < K < 0, -oo for K > 0
    r = ess(K / (s + 1), F=1 / s, input="step")
    assert r.y_ss is None and r.e_y_ss is None
    assert r.sign_conditions["e_y_ss"] == {"oo": "K ∈ (-1, 0)", "-oo": "K ∈ (0, oo)"}
    assert r.e_ss == 1 / (K + 1)


def test_sign_dependent_infinity_agrees_with_simulation():
    """The slope of y(t) for a unit ramp into K/(s + 1) (simulated with scipy): positive for
    K = 2 and 1/2, negative for K = -1/2 and -9/10, as the sign conditions say."""
    from scipy import signal

    cond = ess(K / (s + 1), input="ramp").sign_conditions["y_ss"]
    from grader.parse import parse_set

    pos, neg = parse_set(cond["oo"], variable="K"), parse_set(cond["-oo"], variable="K")
    t = np.linspace(0, 200, 20001)
    for k in (2.0, 0.5, -0.5, -0.9):
        _t, y, _x = signal.lsim(([k], [1.0, 1.0 + k]), U=t, T=t)
        slope = (y[-1] - y[-2001]) / (t[-1] - t[-2001])
        kk = sp.nsimplify(k)
        assert (slope > 0) == pos.contains(kk) and (slope < 0) == neg.contains(kk), (k, slope)


def test_sign_conditions_with_several_parameters_are_relations():
    # Delta = T s^2 + (T + 1) s + 1 + K T: both branches possible, so the sign of e ~ t/(1 + K T)
    # is not fixed: +oo for 1/(K T + 1) > 0, -oo for < 0
    r = ess(K * T / ((s + 1) * (T * s + 1)), input="ramp")
    assert r.e_ss is None and r.reasons["e_ss"].code == "sign-depends"
    assert r.sign_conditions["e_ss"] == {"oo": "1/(K*T + 1) > 0", "-oo": "1/(K*T + 1) < 0"}


def test_hidden_unstable_mode_says_internally_unstable_and_what_E_over_R_gives():
    G = (s - 1) / ((s + 1) * (s + 2))
    H = 1 / (s - 1)
    r = ess(G, H, input="step")
    # by hand: Delta = (s + 1)(s + 2)(s - 1) + (s - 1) = (s - 1)(s^2 + 3 s + 3); E/R = 1/(1 + HG)
    # = (s + 1)(s + 2)/(s^2 + 3 s + 3), stable, E/R(0) = 2/3
    roots = np.roots([float(c) for c in r.loop.delta.all_coeffs()])
    assert max(z.real for z in roots) == pytest.approx(1.0)
    assert all(z.real < 0 for z in np.roots([1, 3, 3]))
    assert r.stable is False and r.e_ss is None
    assert r.hidden == s - 1
    assert r.input_output["e_ss"] == sp.Rational(2, 3)
    assert r.reasons["e_ss"].code == "unstable-hidden"
    assert "internally unstable" in r.reasons["stable"].en and "internamente instável" in r.reasons["stable"].pt
    assert "hidden mode" in r.reasons["e_ss"].en and "= 2/3" in r.reasons["e_ss"].en
    assert "modo oculto" in r.reasons["e_ss"].pt
    assert "unbounded" not in r.reasons["e_ss"].en
    # a visibly unstable loop keeps the plain reason
    r = ess(1 / (s - 2), input="step")
    assert r.hidden is None and r.reasons["e_ss"].code == "unstable"


def test_hidden_mode_on_the_axis_is_internally_marginal():
    # G = s/(s + 1), H = 1/s: Delta = s (s + 1) + s = s (s + 2); E/R = (s + 1)/(s + 2), step: 1/2
    r = ess(s / (s + 1), 1 / s, input="step")
    assert r.stability.verdict == "marginal" and r.e_ss is None and r.hidden == s
    assert r.input_output["e_ss"] == sp.Rational(1, 2)
    assert r.reasons["e_ss"].code == "marginal-hidden"


def test_repeated_routh_conditions_are_listed_once():
    # Delta = s^3 + 2 s^2 + K s + K: first column 1, 2, K/2, K (by hand): the one condition K > 0
    r = ess(K * (s + 1) / (s**2 * (s + 2)), input="step")
    assert r.conditions == (K > 0,)
    delta = r.loop.delta.as_expr()
    assert all(hurwitz_at(delta, s, {K: k}) == (k > 0) for k in grid(-5, 5, 100) if k != 0)


def test_never_stable_claims_with_several_parameters_are_sound():
    """Random loops with a gain K and a symbolic plant pole a or time constant T: whenever the
    engine says 'never-stable', no random sample of the parameters is Hurwitz (numpy roots)."""
    a = sp.Symbol("a")
    rng = random.Random(2024)
    claims = 0
    for _ in range(80):
        fixed = sp.Mul(*[s + rng.choice([0, 0, 1, -2, 3]) for _ in range(rng.randint(0, 2))])
        slow = rng.choice([s + a, T * s + 1, s**2 + a * s + 1, s**2 + a])
        num = rng.choice([K, K * (s + 1), K * (s - 1), K * a])
        try:
            r = ess(num / (fixed * slow), input="step")
        except UserError:
            continue
        if r.stability.verdict != "never-stable":
            continue
        claims += 1
        delta = r.loop.delta.as_expr()
        syms = sorted(delta.free_symbols - {s}, key=lambda x: x.name)
        for _ in range(150):
            vals = {x: sp.Rational(rng.randint(-80, 80), rng.choice([1, 3, 10])) for x in syms}
            p = sp.Poly(delta.xreplace(vals), s)
            if p.degree() == sp.Poly(delta, s).degree():  # generic values: the degree kept
                assert not hurwitz_at(p.as_expr(), s, {}), (num / (fixed * slow), vals)
    assert claims >= 10, claims
