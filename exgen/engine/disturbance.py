"""Disturbances: Y = P/(1+PK) Du + PK/(1+PK) (R - Dn) + 1/(1+PK) Dy (notes, unity feedback).

P(s) is the plant, K(s) the controller (symbolic or numeric parameters; K may be improper, e.g.
an ideal PD or PID). The four transfer functions to Y are exact (lowest terms). The steady state
for step inputs of amplitudes r, du, dy, dn is

    y_ss = T_r(0) r + T_du(0) du + T_dy(0) dy + T_dn(0) dn,   T_dn = -T_r,

valid only when the closed loop is stable. Stability is decided on the characteristic polynomial
Delta = den(P) den(K) + num(P) num(K) (each block in lowest terms, no cancellation between P and
K, as in `exgen.engine.lti`): exactly when the coefficients are numbers; with symbolic parameters the
values are given assuming the parameters make the loop stable, and the Routh conditions are
returned (`conditions`), unless no parameter value makes it stable (verdict 'never-stable', as
in `exgen.engine.lti.stability`: no value). A disturbance is *rejected* when its steady-state gain is identically
zero (for every parameter value where the loop is stable; symbolic parameters are generic).

Amplitudes not given are the symbols ``r``, ``d_u``, ``d_y``, ``d_n`` (the notes' r, d_u, d_y,
d_n); the dictionaries are keyed by "r", "du", "dy", "dn".
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import sympy
from sympy import Symbol, oo

from exgen.model.errors import UserError
from exgen.engine.lti import (
    TF, Reason, Stability, as_tf, display_poly, displayed, never_stable_why, stability, sympified,
)

__all__ = [
    "INPUTS",
    "AMPLITUDE_SYMBOLS",
    "DisturbanceResult",
    "LargeGain",
    "disturbance",
    "large_gain",
]

INPUTS = ("r", "du", "dy", "dn")
AMPLITUDE_SYMBOLS = {
    "r": Symbol("r"),
    "du": Symbol("d_u"),
    "dy": Symbol("d_y"),
    "dn": Symbol("d_n"),
}


@dataclass(frozen=True)
class DisturbanceResult:
    """Steady state of y for step inputs r, du, dy, dn.

    `tf` maps "r", "du", "dy", "dn" to the exact transfer function to Y (TF, lowest terms);
    `Y_R`, `Y_Du`, `Y_Dy`, `Y_Dn` are the same factored for display. `gains` maps each input
    to its steady-state gain T(0) (None when the loop is not stable); `y_ss` is the sum of
    gain times amplitude (None when not stable); `rejected` the disturbances ("du", "dy",
    "dn") whose gain is exactly 0. `stable` is True/False (numbers) or None (symbolic: then
    `conditions` are the Routh conditions assumed to hold). `reasons` has keys 'stable' and
    'y_ss'."""

    P: TF
    K: TF
    tf: dict
    characteristic: sympy.Poly
    stability: Stability = field(repr=False)
    stable: bool | None
    amplitudes: dict
    gains: dict | None
    y_ss: sympy.Expr | None
    rejected: tuple
    reasons: dict

    @property
    def conditions(self) -> tuple:
        """Routh conditions assumed to hold (symbolic parameters), () when numeric."""
        return self.stability.conditions

    @property
    def condition(self):
        """The exact stability condition on the parameters (SymPy Boolean)."""
        return self.stability.condition

    # the transfer functions to Y, factored for display
    Y_R = displayed(lambda d: d.tf["r"])
    Y_Du = displayed(lambda d: d.tf["du"])
    Y_Dy = displayed(lambda d: d.tf["dy"])
    Y_Dn = displayed(lambda d: d.tf["dn"])

    @cached_property
    def characteristic_display(self) -> sympy.Expr:
        return display_poly(self.characteristic)


def _amplitude(x: Any, name: str) -> sympy.Expr:
    if x is None:
        return AMPLITUDE_SYMBOLS[name]
    inexact = f"the amplitude {name} must be an exact number (e.g. 1/2, not 0.5)"
    e = sympified(x, f"the amplitude {name} is not a number: " + "{x!r}", inexact)
    if e.has(sympy.Float):
        raise UserError(inexact)
    if e.has(sympy.Symbol("s")) or e.has(sympy.zoo, sympy.nan, oo, -oo, sympy.I):
        raise UserError(f"the amplitude {name} must be a finite real constant")
    return e


def _gain_at_zero(T: TF) -> sympy.Expr:
    """T(0) for a transfer function without a pole at s = 0 (generic in the parameters)."""
    if T.num.is_zero:
        return sympy.Integer(0)
    m = T.order_at_zero()
    if m > 0:  # pragma: no cover - excluded by the stability check
        raise AssertionError("pole at s = 0 in a closed-loop transfer function of a stable loop")
    if m < 0:
        return sympy.Integer(0)
    c = sympy.sympify(T.leading_at_zero())
    return sympy.factor(c) if c.free_symbols else sympy.expand(c)


_REASONS = {
    "stable": ("malha fechada estável: regime permanente pelo teorema do valor final",
               "closed loop stable: steady state by the final value theorem"),
    "assumed": ("parâmetros simbólicos: supõe-se que os ganhos tornam a malha estável (condições de Routh)",
                "symbolic parameters: the gains are assumed to make the loop stable (Routh conditions)"),
    "unstable": ("malha fechada instável: y(t) não tem regime permanente",
                 "closed loop unstable: y(t) has no steady state"),
    "marginal": ("malha fechada marginalmente estável: y(t) não converge",
                 "closed loop marginally stable: y(t) does not settle"),
    "never-stable": ("a malha fechada não é estável para nenhum valor dos parâmetros: {why}",
                     "the closed loop is not stable for any value of the parameters: {why}"),
}


def _reason(code: str, st: Stability | None = None) -> Reason:
    pt, en = _REASONS[code]
    if code == "never-stable":
        why = never_stable_why(st)
        pt, en = pt.format(why=why["pt"]), en.format(why=why["en"])
    return Reason(code, pt, en)


def disturbance(P: Any, K: Any, r: Any = None, du: Any = None, dy: Any = None,
                dn: Any = None) -> DisturbanceResult:
    """The loop of the notes with plant P(s), controller K(s) and step inputs.

    P must be proper; K may be improper (ideal PD / PID) as long as the loop is well posed.
    Amplitudes default to the symbols r, d_u, d_y, d_n."""
    p = as_tf(P, "P")
    k = as_tf(K, "K", proper=False)
    pk_num = p.num * k.num
    open_den = p.den * k.den
    delta = open_den + pk_num
    if delta.is_zero:
        raise UserError("1 + P(s)K(s) is identically zero: the loop is ill-posed")
    if delta.degree() < max(open_den.degree(), pk_num.degree()):
        raise UserError("1 + P(s)K(s) vanishes at s = oo: the loop is ill-posed")
    T_r = TF.reduce(pk_num, delta)
    T_du = TF.reduce(p.num * k.den, delta)
    T_dy = TF.reduce(open_den, delta)
    lc = sympy.sympify(delta.LC())
    if lc.is_number and lc.is_negative:
        delta = -delta  # the characteristic polynomial shown with a positive leading coefficient
    T_dn = -T_r
    tfs = {"r": T_r, "du": T_du, "dy": T_dy, "dn": T_dn}
    amps = {"r": _amplitude(r, "r"), "du": _amplitude(du, "du"), "dy": _amplitude(dy, "dy"),
            "dn": _amplitude(dn, "dn")}
    st = stability(delta)
    reasons = {}
    if st.verdict in ("unstable", "marginal", "never-stable"):
        reasons["stable"] = _reason(st.verdict, st)
        reasons["y_ss"] = reasons["stable"]
        return DisturbanceResult(p, k, tfs, delta, st, st.stable, amps, None,
                                 None, (), reasons)
    reasons["stable"] = _reason("stable" if st.stable else "assumed")
    gains = {name: _gain_at_zero(tfs[name]) for name in ("r", "du", "dy")}
    gains["dn"] = -gains["r"]  # T_dn = -T_r
    y = (gains["r"] * (amps["r"] - amps["dn"]) + gains["du"] * amps["du"]
         + gains["dy"] * amps["dy"])
    if not y.free_symbols - set(AMPLITUDE_SYMBOLS.values()):
        y = sympy.expand(y)
    rejected = tuple(n for n in ("du", "dy", "dn") if gains[n] == 0)
    reasons["y_ss"] = reasons["stable"]
    return DisturbanceResult(p, k, tfs, delta, st, st.stable, amps, gains, y,
                             rejected, reasons)


@dataclass(frozen=True)
class LargeGain:
    """What a large gain does: `limits[name]` = lim gain->oo of each steady-state gain,
    `leading[name]` its leading asymptotic term c gain^k (k <= 0 for a bounded limit),
    `y_ss` = the limit of y_ss, `approx` = the sum of leading terms times amplitudes (the notes'
    y_ss ~ du/K_P + (r - dn) + dy/(K0 K_P)). The other parameters are generic (non-zero)."""

    gain: Symbol
    limits: dict
    leading: dict
    y_ss: sympy.Expr
    approx: sympy.Expr


def _asymptotic(c: sympy.Expr, g: Symbol) -> tuple[sympy.Expr, sympy.Expr]:
    """(limit, leading term) of the rational function c(g) as g -> oo."""
    c = sympy.sympify(c)  # already in lowest terms (factored) by `disturbance`
    n, d = sympy.fraction(sympy.together(c)) if c.is_Add else sympy.fraction(c)
    if not c.has(g):
        return c, c
    try:
        pn = sympy.Poly(n, g)
        pd = sympy.Poly(d, g)
    except sympy.PolynomialError:
        raise UserError(f"the steady-state gain is not a rational function of {g}") from None
    k = pn.degree() - pd.degree()
    ratio = sympy.factor(sympy.cancel(pn.LC() / pd.LC()))
    lead = ratio * g**k
    if k < 0:
        lim = sympy.Integer(0)
    elif k == 0:
        lim = ratio
    else:
        lim = oo * sympy.sign(ratio) if ratio.free_symbols else (oo if ratio > 0 else -oo)
    return lim, lead


def large_gain(result: DisturbanceResult, gain: Symbol) -> LargeGain:
    """The limit gain -> oo of the steady state of `result` (e.g. K_P -> oo: y_ss -> r - dn for
    the notes' P and PD examples)."""
    if result.gains is None:
        raise UserError("the closed loop is not stable: there is no steady state to take a limit of")
    if not isinstance(gain, Symbol):
        raise UserError("the gain must be a symbol, e.g. K_P")
    limits, leading = {}, {}
    for name, c in result.gains.items():
        limits[name], leading[name] = _asymptotic(c, gain)
    a = result.amplitudes
    y = (limits["r"] * a["r"] + limits["du"] * a["du"] + limits["dy"] * a["dy"]
         + limits["dn"] * a["dn"])
    approx = (leading["r"] * a["r"] + leading["du"] * a["du"] + leading["dy"] * a["dy"]
              + leading["dn"] * a["dn"])
    return LargeGain(gain, limits, leading, y, approx)
