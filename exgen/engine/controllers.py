"""The controllers of the course: P, PI, PD and PID, exactly.

K(s) = K_P, K_P + K_I/s, K_P + K_D s and K_P + K_I/s + K_D s. A gain may be a number or a
symbol (K_P, K_I, K_D stay symbols when an exercise does not give them).
"""

from __future__ import annotations

import sympy
from sympy import Symbol

from exgen.engine.design import KD, KI, KP

__all__ = ["CONTROLLERS", "GAINS", "GAIN_SYMBOLS", "LATEX", "has_integrator", "controller", "fraction"]

S = Symbol("s")

CONTROLLERS = ("P", "PI", "PD", "PID")

#: the gains each controller has, by their setup names
GAINS = {"P": ("KP",), "PI": ("KP", "KI"), "PD": ("KP", "KD"), "PID": ("KP", "KI", "KD")}

GAIN_SYMBOLS = {"KP": KP, "KI": KI, "KD": KD}

#: K(s) as the notes write it
LATEX = {
    "P": "K_P",
    "PI": "K_P + \\frac{K_I}{s}",
    "PD": "K_P + K_D s",
    "PID": "K_P + \\frac{K_I}{s} + K_D s",
}


def has_integrator(kind: str) -> bool:
    """Whether the controller has the integral action K_I/s."""
    return "KI" in GAINS[kind]


def controller(kind: str, kp, ki, kd) -> sympy.Expr:
    """K(s) as a sum of its actions."""
    if kind == "P":
        return kp
    if kind == "PI":
        return kp + ki / S
    if kind == "PD":
        return kp + kd * S
    return kp + ki / S + kd * S


def fraction(kind: str, kp, ki, kd) -> tuple[sympy.Expr, sympy.Expr]:
    """K(s) as (numerator, denominator) polynomials in s."""
    if kind == "P":
        return kp, sympy.Integer(1)
    if kind == "PI":
        return kp * S + ki, S
    if kind == "PD":
        return kd * S + kp, sympy.Integer(1)
    return kd * S**2 + kp * S + ki, S
