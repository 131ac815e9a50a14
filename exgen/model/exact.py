"""Exact numbers from plain data: YAML numbers become SymPy rationals, never floats."""

from __future__ import annotations


def exact_number(value):
    """An int/float from YAML as an exact SymPy number (0.1 -> 1/10)."""
    import sympy

    if isinstance(value, bool):
        raise TypeError("boolean")
    if isinstance(value, int):
        return sympy.Integer(value)
    if isinstance(value, float):
        return sympy.Rational(repr(value))
    raise TypeError(type(value).__name__)
