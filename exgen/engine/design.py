"""PD / PID design for second-order plants b/(s^2 + a1 s + a0), and the second-order specs.

Exact throughout (SymPy): rationals, algebraic numbers, ``sqrt``, ``log``, ``pi``, symbolic
parameters. The notes' plant 1/(s^2 + s) is b = 1, a1 = 1, a0 = 0.

PD: K(s) = K_P + K_D s in unity feedback gives the closed loop

    T(s) = b (K_P + K_D s) / (s^2 + (a1 + b K_D) s + (a0 + b K_P))

so matching s^2 + 2 zeta wn s + wn^2 gives K_P = (wn^2 - a0)/b, K_D = (2 zeta wn - a1)/b
(notes: K_P = wn^2, K_D = 2 zeta wn - 1), a closed-loop zero at -K_P/K_D, and

    T = beta Tm + s alpha Tm,   Tm = wn^2 / (s^2 + 2 zeta wn s + wn^2),
    alpha = b K_D / wn^2 = (2 zeta wn - a1) / wn^2,   beta = b K_P / wn^2 = 1 - a0 / wn^2

(the notes' alpha = (2 zeta wn - 1)/wn^2 and beta = 1).

Specs of Tm (second order without zero, 0 < zeta < 1): overshoot Mp = exp(-zeta pi /
sqrt(1 - zeta^2)) (a fraction; percent = 100 Mp), peak time tp = pi / (wn sqrt(1 - zeta^2)),
and the 2 % settling time ts = 4 / (zeta wn). The last one is the usual textbook
approximation (envelope exp(-zeta wn t) = e^-4 ~ 1.8 %), the definition used by the course; the
answer key uses exactly that definition, not the true settling time of the response.

PID: K(s) = K_P + K_I/s + K_D s gives the characteristic polynomial
s^3 + (a1 + b K_D) s^2 + (a0 + b K_P) s + b K_I, stable iff (Routh, as in the notes for a
monic cubic s^3 + c2 s^2 + c1 s + c0) c2 > 0, c0 > 0 and c2 c1 - c0 > 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy
from sympy import Poly, Symbol, exp, log, pi, sqrt

from exgen.model.errors import UserError
from exgen.engine.lti import S, TF, Reason, as_tf, error_constants, final_value, sympified
from exgen.engine.routh import is_hurwitz

__all__ = [
    "KP",
    "KI",
    "KD",
    "PlantCoefficients",
    "PDDesign",
    "PIDAnalysis",
    "Specs",
    "plant_coefficients",
    "pd_design",
    "pd_from_gains",
    "overshoot",
    "percent_overshoot",
    "peak_time",
    "settling_time",
    "specs",
    "zeta_from_overshoot",
    "wn_from_peak_time",
    "wn_from_settling_time",
    "pid_analysis",
]

KP = Symbol("K_P")
KI = Symbol("K_I")
KD = Symbol("K_D")


# --------------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------------


def _exact(x: Any, name: str) -> sympy.Expr:
    e = sympified(x, name + " is not a number: {x!r}", f"{name} is not a number")
    if e.has(sympy.Float):
        raise UserError(f"{name} is a floating-point number; write it exactly (e.g. 7/10, not 0.7)")
    if e.has(sympy.zoo, sympy.nan, sympy.I) or e.has(sympy.oo, -sympy.oo):
        raise UserError(f"{name} must be a finite real number")
    if e.has(S):
        raise UserError(f"{name} must not depend on s")
    return e


def _truth(rel) -> bool | None:
    """Exact truth value of a relation between numbers (None when symbolic / undecidable)."""
    if rel in (sympy.true, True):
        return True
    if rel in (sympy.false, False):
        return False
    return None


def _sign(x: sympy.Expr) -> int | None:
    """Sign of a real number: exact for rationals; otherwise SymPy's evaluation with a guard
    (a 30-digit value clearly away from 0, else SymPy's own relational decision)."""
    if x.is_Rational:
        return 1 if x.is_positive else -1 if x.is_negative else 0
    v = x.evalf(30)
    if v.is_Number and abs(v) > sympy.Float("1e-20", 30):
        return 1 if v > 0 else -1
    t = _truth(x > 0)
    if t is None:
        return None
    return 1 if t else (0 if _truth(sympy.Eq(x, 0)) else -1)


def _check_positive(x: sympy.Expr, name: str) -> None:
    if x.free_symbols:
        return
    if _sign(x) != 1:
        raise UserError(f"{name} must be positive (got {x})")


def _check_open_unit(x: sympy.Expr, name: str) -> None:
    if x.free_symbols:
        return
    if _sign(x) != 1 or _sign(1 - x) != 1:
        raise UserError(f"{name} must be in the open interval (0, 1) for this formula (got {x})")


def _simp(e: sympy.Expr) -> sympy.Expr:
    e = sympy.sympify(e)
    if e.is_Rational:
        return e
    if e.free_symbols:
        return sympy.factor(e) if e.is_rational_function() else sympy.simplify(e)
    # algebraic numbers: expanded, no heuristic simplification (radsimp identifies numbers
    # numerically, which has no place on the exact path)
    return sympy.expand(e)


# --------------------------------------------------------------------------------------------
# Plants
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PlantCoefficients:
    """The plant b / (s^2 + a1 s + a0)."""

    b: sympy.Expr
    a1: sympy.Expr
    a0: sympy.Expr

    @property
    def expr(self) -> sympy.Expr:
        return self.b / (S**2 + self.a1 * S + self.a0)


def plant_coefficients(plant: Any) -> PlantCoefficients:
    """b, a1, a0 of a plant b / (s^2 + a1 s + a0) (any scaling of numerator and denominator,
    e.g. 2/(2s^2 + 2s)). UserError for anything else (a zero, another order)."""
    tf = as_tf(plant, "P")
    if tf.den.degree() != 2 or tf.num.degree() != 0:
        raise UserError(
            "the plant must have the form b/(s^2 + a1 s + a0) (constant numerator, second-order "
            f"denominator); got {sympy.factor(tf.expr)}"
        )
    c2, c1, c0 = tf.den.all_coeffs()
    b = tf.num.as_expr()
    return PlantCoefficients(_simp(b / c2), _simp(c1 / c2), _simp(c0 / c2))


def _coefficients(plant: Any, b: Any, a1: Any, a0: Any) -> PlantCoefficients:
    if plant is not None:
        return plant_coefficients(plant)
    pc = PlantCoefficients(_exact(b, "b"), _exact(a1, "a1"), _exact(a0, "a0"))
    if pc.b == 0:
        raise UserError("the plant gain b must not be zero")
    return pc


# --------------------------------------------------------------------------------------------
# PD design
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PDDesign:
    """A PD design K(s) = K_P + K_D s for the plant b/(s^2 + a1 s + a0) in unity feedback.

    `zero` is the closed-loop zero -K_P/K_D (None when K_D = 0: no finite zero). `poles` are the
    closed-loop poles. `alpha`, `beta`: T = beta Tm + s alpha Tm. `warnings` lists the Reasons
    for anything a student should notice (negative gains allowed on request, zeta outside
    (0, 1), ...)."""

    plant: PlantCoefficients
    zeta: sympy.Expr
    wn: sympy.Expr
    KP: sympy.Expr
    KD: sympy.Expr
    zero: sympy.Expr | None
    alpha: sympy.Expr
    beta: sympy.Expr
    poles: tuple
    characteristic: sympy.Expr
    T: sympy.Expr
    Tm: sympy.Expr
    warnings: tuple = ()


def _poles(zeta: sympy.Expr, wn: sympy.Expr) -> tuple:
    """Roots of s^2 + 2 zeta wn s + wn^2 (exact)."""
    if zeta.free_symbols or wn.free_symbols:
        # underdamped form, the one the course writes
        d = wn * sqrt(1 - zeta**2)
        return (-zeta * wn + sympy.I * d, -zeta * wn - sympy.I * d)
    r = _simp(sqrt(zeta**2 - 1) * wn)
    sigma = _simp(-zeta * wn)
    return (sympy.expand(sigma + r), sympy.expand(sigma - r))


def _pd_result(pc: PlantCoefficients, zeta, wn, kp, kd, warnings) -> PDDesign:
    s = S
    char = s**2 + 2 * zeta * wn * s + wn**2
    zero = None if kd == 0 else _simp(-kp / kd)
    alpha = _simp(pc.b * kd / wn**2)
    beta = _simp(pc.b * kp / wn**2)
    T = pc.b * (kp + kd * s) / (s**2 + _simp(pc.a1 + pc.b * kd) * s + _simp(pc.a0 + pc.b * kp))
    Tm = wn**2 / char
    return PDDesign(
        plant=pc, zeta=zeta, wn=wn, KP=kp, KD=kd, zero=zero, alpha=alpha, beta=beta,
        poles=_poles(zeta, wn), characteristic=sympy.expand(char), T=T, Tm=Tm,
        warnings=tuple(warnings),
    )


def pd_design(zeta: Any, wn: Any, plant: Any = None, *, b: Any = 1, a1: Any = 1, a0: Any = 0,
              allow_negative: bool = False) -> PDDesign:
    """K_P = (wn^2 - a0)/b, K_D = (2 zeta wn - a1)/b for the plant `plant` (an expression
    b/(s^2 + a1 s + a0)) or the coefficients b, a1, a0 (default: the notes' 1/(s^2 + s)).

    zeta > 0 and wn > 0 are required (when numeric). A design that needs a negative gain raises
    UserError unless `allow_negative`, in which case it is listed in `warnings`."""
    pc = _coefficients(plant, b, a1, a0)
    zeta = _exact(zeta, "zeta")
    wn = _exact(wn, "wn")
    _check_positive(zeta, "zeta")
    _check_positive(wn, "wn")
    kp = _simp((wn**2 - pc.a0) / pc.b)
    kd = _simp((2 * zeta * wn - pc.a1) / pc.b)
    warnings = []
    for name, k in (("K_P", kp), ("K_D", kd)):
        if not k.free_symbols and _sign(k) == -1:
            msg_en = f"{name} = {k} < 0: the specification needs a negative gain"
            if not allow_negative:
                raise UserError(msg_en)
            warnings.append(Reason("negative-gain",
                                   f"{name} = {k} < 0: a especificação exige ganho negativo", msg_en))
    if not zeta.free_symbols and _sign(zeta - 1) != -1:
        warnings.append(Reason("not-underdamped",
                               f"ζ = {zeta} ≥ 1: polos reais (sem sobressinal)",
                               f"zeta = {zeta} >= 1: real poles (no overshoot)"))
    return _pd_result(pc, zeta, wn, kp, kd, warnings)


def pd_from_gains(kp: Any, kd: Any, plant: Any = None, *, b: Any = 1, a1: Any = 1,
                  a0: Any = 0) -> PDDesign:
    """The inverse: wn = sqrt(a0 + b K_P), zeta = (a1 + b K_D) / (2 wn) (notes: wn = sqrt(K_P),
    zeta = (1 + K_D)/(2 sqrt(K_P))). UserError when a0 + b K_P <= 0 (no wn)."""
    pc = _coefficients(plant, b, a1, a0)
    kp = _exact(kp, "K_P")
    kd = _exact(kd, "K_D")
    wn2 = _simp(pc.a0 + pc.b * kp)
    if not wn2.free_symbols and _sign(wn2) != 1:
        raise UserError(
            f"a0 + b K_P = {wn2} <= 0: the closed loop has no natural frequency (it is not stable)"
        )
    wn = sqrt(wn2)
    wn = _simp(wn)
    zeta = _simp((pc.a1 + pc.b * kd) / (2 * wn))
    warnings = []
    if not zeta.free_symbols:
        if _sign(zeta) != 1:
            warnings.append(Reason("not-stable", f"ζ = {zeta} ≤ 0: malha fechada não é estável",
                                   f"zeta = {zeta} <= 0: the closed loop is not stable"))
        elif _sign(zeta - 1) != -1:
            warnings.append(Reason("not-underdamped", f"ζ = {zeta} ≥ 1: polos reais (sem sobressinal)",
                                   f"zeta = {zeta} >= 1: real poles (no overshoot)"))
    return _pd_result(pc, zeta, wn, kp, kd, warnings)


# --------------------------------------------------------------------------------------------
# Second-order specs
# --------------------------------------------------------------------------------------------


def overshoot(zeta: Any) -> sympy.Expr:
    """Mp = exp(-zeta pi / sqrt(1 - zeta^2)) as a fraction of the final value (0 < zeta < 1)."""
    zeta = _exact(zeta, "zeta")
    _check_open_unit(zeta, "zeta")
    return exp(-zeta * pi / sqrt(1 - zeta**2))


def percent_overshoot(zeta: Any) -> sympy.Expr:
    """100 Mp."""
    return 100 * overshoot(zeta)


def _zeta_and(zeta: Any, value: Any, name: str, *, value_first: bool = False) -> tuple[sympy.Expr, sympy.Expr]:
    """(zeta, value), exact, with 0 < zeta < 1 and value > 0; ``value_first``: the value is
    read and checked before zeta (the order in which the errors are reported)."""
    args = [(zeta, "zeta", _check_open_unit), (value, name, _check_positive)]
    if value_first:
        args.reverse()
    exact = [_exact(x, label) for x, label, _ in args]
    for e, (_, label, check) in zip(exact, args):
        check(e, label)
    if value_first:
        exact.reverse()
    return exact[0], exact[1]


def peak_time(zeta: Any, wn: Any) -> sympy.Expr:
    """tp = pi / (wn sqrt(1 - zeta^2)) (0 < zeta < 1, wn > 0)."""
    zeta, wn = _zeta_and(zeta, wn, "wn")
    return pi / (wn * sqrt(1 - zeta**2))


def settling_time(zeta: Any, wn: Any) -> sympy.Expr:
    """2 % settling time by the course's approximation ts = 4 / (zeta wn) (0 < zeta < 1)."""
    zeta, wn = _zeta_and(zeta, wn, "wn")
    return 4 / (zeta * wn)


@dataclass(frozen=True)
class Specs:
    """Step-response specs of Tm = wn^2/(s^2 + 2 zeta wn s + wn^2): Mp (fraction), percent,
    tp, ts (2 %, ts = 4/(zeta wn), the course's approximation)."""

    zeta: sympy.Expr
    wn: sympy.Expr
    Mp: sympy.Expr
    percent: sympy.Expr
    tp: sympy.Expr
    ts: sympy.Expr


def specs(zeta: Any, wn: Any) -> Specs:
    mp = overshoot(zeta)
    return Specs(_exact(zeta, "zeta"), _exact(wn, "wn"), mp, 100 * mp, peak_time(zeta, wn),
                 settling_time(zeta, wn))


def zeta_from_overshoot(mp: Any, *, percent: bool = False) -> sympy.Expr:
    """zeta = -ln(Mp) / sqrt(pi^2 + ln^2(Mp)) for 0 < Mp < 1 (`percent`: Mp given in %)."""
    mp = _exact(mp, "Mp")
    if percent:
        mp = mp / 100
    _check_open_unit(mp, "Mp (as a fraction)" if not percent else "Mp/100")
    L = log(mp)
    return -L / sqrt(pi**2 + L**2)


def wn_from_peak_time(tp: Any, zeta: Any) -> sympy.Expr:
    """wn = pi / (tp sqrt(1 - zeta^2))."""
    zeta, tp = _zeta_and(zeta, tp, "tp", value_first=True)
    return pi / (tp * sqrt(1 - zeta**2))


def wn_from_settling_time(ts: Any, zeta: Any) -> sympy.Expr:
    """wn = 4 / (zeta ts) (the course's 2 % approximation)."""
    zeta, ts = _zeta_and(zeta, ts, "ts", value_first=True)
    return 4 / (zeta * ts)


# --------------------------------------------------------------------------------------------
# PID on the same plant
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PIDAnalysis:
    """PID K(s) = K_P + K_I/s + K_D s on b/(s^2 + a1 s + a0), unity feedback.

    `characteristic` s^3 + c2 s^2 + c1 s + c0; `first_column` the Routh first column
    (1, c2, (c2 c1 - c0)/c2, c0); `conditions` the exact inequalities c2 > 0, c2 c1 - c0 > 0,
    c0 > 0 (all must hold; the ones that are already True for numeric values are dropped, a
    False one is kept as False); `stable` True/False for numeric gains, None for symbolic;
    `e_ss_step`, `e_ss_ramp` the steady-state errors (assuming stability when symbolic; None
    when numeric and not stable)."""

    plant: PlantCoefficients
    KP: sympy.Expr
    KI: sympy.Expr
    KD: sympy.Expr
    characteristic: Poly
    first_column: tuple
    conditions: tuple
    stable: bool | None
    T: sympy.Expr
    e_ss_step: sympy.Expr | None
    e_ss_ramp: sympy.Expr | None
    Kv: sympy.Expr


def _condition(expr: sympy.Expr):
    expr = sympy.expand(expr)
    if not expr.free_symbols:
        return sympy.true if _sign(expr) == 1 else sympy.false
    # divide by the positive numeric content for a tidier inequality
    c, prim = expr.as_content_primitive()
    if c.is_positive:
        expr = prim
    return sympy.StrictGreaterThan(expr, 0)


def pid_analysis(plant: Any = None, *, b: Any = 1, a1: Any = 1, a0: Any = 0, kp: Any = KP,
                 ki: Any = KI, kd: Any = KD) -> PIDAnalysis:
    """Characteristic polynomial, Routh conditions and steady-state errors of the PID loop.

    Gains default to the symbols K_P, K_I, K_D; numbers give a yes/no answer."""
    pc = _coefficients(plant, b, a1, a0)
    kp = _exact(kp, "K_P")
    ki = _exact(ki, "K_I")
    kd = _exact(kd, "K_D")
    if ki == 0:
        raise UserError("K_I = 0 is a PD controller (the PID cubic would have a root at s = 0); "
                        "use the PD design")
    s = S
    c2 = sympy.expand(pc.a1 + pc.b * kd)
    c1 = sympy.expand(pc.a0 + pc.b * kp)
    c0 = sympy.expand(pc.b * ki)
    char = Poly(s**3 + c2 * s**2 + c1 * s + c0, s)
    h = sympy.expand(c2 * c1 - c0)
    first = (sympy.Integer(1), c2, h / c2 if c2 != 0 else sympy.Integer(0), c0)
    conds = []
    numeric = True
    for e in (c2, h, c0):
        cond = _condition(e)
        if cond is sympy.true:
            continue
        if cond is not sympy.false:
            numeric = False
        conds.append(cond)
    stable = None
    if numeric:
        stable = not conds
        coeffs = char.all_coeffs()
        if all(sympy.sympify(c).is_Rational for c in coeffs):
            exact = is_hurwitz(char)
            if exact != stable:  # pragma: no cover - two exact computations disagree
                raise AssertionError(f"PID Routh conditions disagree with is_hurwitz on {char}")
    num = Poly(pc.b * (kd * s**2 + kp * s + ki), s)
    open_den = Poly(s * (s**2 + pc.a1 * s + pc.a0), s)
    T = num.as_expr() / char.as_expr()
    e_step = e_ramp = None
    # limits at s = 0 only need the lowest-order terms: no cancellation required
    Kv = error_constants(TF(num, open_den))[2]
    if stable is not False:
        # E/R = 1/(1 + G) = s (s^2 + a1 s + a0) / char; s E R = E (step), E / s (ramp)
        e_step = final_value(TF(open_den, char))[0]
        e_ramp = final_value(TF(open_den, char * Poly(s, s)))[0]
    return PIDAnalysis(
        plant=pc, KP=kp, KI=ki, KD=kd, characteristic=char, first_column=first,
        conditions=tuple(conds), stable=stable, T=T, e_ss_step=e_step, e_ss_ramp=e_ramp, Kv=Kv,
    )
