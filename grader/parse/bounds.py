"""Stage 4, bounds: what the tree would cost SymPy, checked before any SymPy object exists.

Exponents, polynomial degrees, the digits of numeric powers and of the numbers under roots,
and the shape of ``CRootOf``'s polynomial, each against :class:`Limits`. Without this, text
with no eval at all can still cost hours: ``9^9^9^9``, ``(s+1)^100000``, ``2^(10^10)``.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Callable

from grader.parse.context import Context
from grader.parse.errors import error

__all__ = ["check"]

_CONST_H = {"pi": 1.0, "E": 1.0, "I": 0.0, "oo": 0.0}
_CONST_F = {"pi": math.pi, "E": math.e}
_FUNC_F = {"sqrt": math.sqrt, "exp": math.exp, "log": math.log, "ln": math.log, "sin": math.sin,
           "cos": math.cos, "tan": math.tan, "atan": math.atan, "abs": abs}
_VAL_H = 300.0  # fold exact values only while they stay this small (log10 of the height)


def check(node, ctx: Context) -> None:
    """Raise the ParseError of the first bound ``node`` breaks (the digits under roots are
    counted over the whole of ``node``)."""
    _Measure(ctx).measure(node)


class _Measure:
    def __init__(self, ctx: Context):
        self.ctx = ctx
        self.limits = ctx.limits
        self.root_digits = 0.0

    def measure(self, node):
        """(h, deg, sym, val): log10 bound of the height of numbers SymPy may form, degree
        bound, whether a symbol occurs, the exact value when the node is a small rational."""
        L = self.limits
        kind = node[0]
        if kind == "n":
            v = node[1]
            return math.log10(max(abs(v.numerator), v.denominator)), 0.0, False, v
        if kind == "s":
            return 0.0, 1.0, True, None
        if kind == "c":
            return _CONST_H[node[1]], 0.0, False, None
        if kind == "+":
            h = math.log10(len(node[1]))
            deg, sym, val = 0.0, False, Fraction(0)
            for t in node[1]:
                th, td, ts, tv = self.measure(t)
                h += th
                deg = max(deg, td)
                sym = sym or ts
                val = val + tv if (val is not None and tv is not None) else None
            return h, deg, sym, (val if h <= _VAL_H else None)
        if kind == "pm":
            h, d, s, _ = self.measure(node[1])
            return h, d, s, None
        if kind == "neg":
            h, d, s, v = self.measure(node[1])
            return h, d, s, (-v if v is not None else None)
        if kind == "*":
            h, deg, sym, val = 0.0, 0.0, False, Fraction(1)
            for t in node[1]:
                th, td, ts, tv = self.measure(t)
                h += th
                deg += td
                sym = sym or ts
                val = val * tv if (val is not None and tv is not None) else None
            if deg > L.max_degree:
                raise error("degree_too_large", None, max=L.max_degree)
            return h, deg, sym, (val if h <= _VAL_H else None)
        if kind == "/":
            ha, da, sa, va = self.measure(node[1])
            hb, db, sb, vb = self.measure(node[2])
            if vb == 0:
                raise error("div_zero", self.ctx.pos(node[3]))
            deg = da + db
            if deg > L.max_degree:
                raise error("degree_too_large", None, max=L.max_degree)
            h = ha + hb
            val = va / vb if (va is not None and vb is not None and h <= _VAL_H) else None
            return h, deg, sa or sb, val
        if kind == "^":
            return self.power(self.measure(node[1]), self.measure(node[2]), node[3], node[2])
        if kind == "f":
            return self.call(node)
        raise AssertionError(kind)  # pragma: no cover

    def power(self, mb, me, pos, exponent=None):
        L = self.limits
        hb, db, sb, vb = mb
        he, de, se, ve = me
        if ve is not None:
            mag = float(abs(ve)) if he < 300 else math.inf
        else:
            mag = 10.0 ** he if he < 300 else math.inf
            if exponent is not None and not se:
                # the height of an exponent that is not a small rational bounds its numerator
                # and denominator, not its size (13*pi/407, 2.214j are small): its magnitude,
                # from a float walk of our own tree, or a complex one (e^(j*2.0344))
                x = _float_value(exponent)
                if x is None:
                    x = _complex_value(exponent)
                if x is not None and math.isfinite(abs(x)):
                    mag = min(mag, abs(x))
        integral = ve is not None and ve.denominator == 1
        if sb:
            if mag > L.max_exponent:
                raise error("exp_too_large", self.ctx.pos(pos), max=L.max_exponent)
            deg = db * mag
            if deg > L.max_degree:
                raise error("degree_too_large", self.ctx.pos(pos), max=L.max_degree)
            return hb * max(1.0, mag) + he, deg, True, None
        if ve is not None and not integral:
            # SymPy writes b^(p/q) with b^p under a q-th root: the numerator sets the size
            mag = float(abs(ve.numerator)) if he < 300 else math.inf
        hres = hb * max(1.0, mag)
        if hres > L.max_power_digits:
            raise error("power_too_large", self.ctx.pos(pos), max=L.max_power_digits)
        if not integral and hb > 0:
            # SymPy factors numbers under roots, and merges roots in a product: one budget
            # for the digits under all the roots of the expression
            self.root_digits += hb
            if self.root_digits > L.max_root_digits:
                raise error("root_too_large", self.ctx.pos(pos), max=L.max_root_digits)
        val = None
        if vb is not None and integral:
            if vb == 0 and ve < 0:
                raise error("div_zero", self.ctx.pos(pos))
            if hres <= _VAL_H:
                val = vb ** int(ve)
        return hres, (1.0 if se else 0.0), se, val

    def call(self, node):
        name, args, pos = node[1], node[2], node[3]
        if name == "CRootOf":
            return self.rootof(node)
        h, d, s, v = self.measure(args[0])
        if name == "sqrt":
            return self.power((h, d, s, v), (0.301, 0.0, False, Fraction(1, 2)), pos)
        if name == "exp":
            return self.power((1.0, 0.0, False, None), (h, d, s, v), pos, args[0])
        if name == "log":
            return h + 1.0, (1.0 if s else 0.0), s, None
        return h, (max(d, 1.0) if s else 0.0), s, None  # sin cos tan atan abs

    def rootof(self, node):
        L = self.limits
        poly, index, pos = node[2][0], node[2][1], node[3]
        names: set[str] = set()
        if not _polynomial(poly, names) or len(names) != 1:
            raise error("rootof_poly", self.ctx.pos(pos))
        h, d, _, _ = self.measure(poly)
        if d > L.max_rootof_degree:
            raise error("rootof_degree", self.ctx.pos(pos), max=L.max_rootof_degree)
        if h > 4 * L.max_literal_digits:
            raise error("rootof_coefficients", self.ctx.pos(pos), max=4 * L.max_literal_digits)
        k = index[1] if index[0] == "neg" else index
        if k[0] != "n" or k[1].denominator != 1:
            raise error("rootof_index", self.ctx.pos(pos), lo=-L.max_rootof_degree,
                        hi=L.max_rootof_degree - 1)
        return h, 0.0, False, None


def _polynomial(node, names: set | None) -> bool:
    """Whether ``node`` is a polynomial with rational coefficients, its symbols added to
    ``names``; with ``names`` None, whether it is a rational constant."""
    kind = node[0]
    if kind == "n":
        return True
    if kind == "s":
        if names is None:
            return False
        names.add(node[1])
        return True
    if kind in ("+", "*"):
        return all(_polynomial(t, names) for t in node[1])
    if kind == "neg":
        return _polynomial(node[1], names)
    if kind == "/":
        return _polynomial(node[1], names) and _polynomial(node[2], None)
    if kind == "^":
        e = node[2]
        return (names is not None and _polynomial(node[1], names) and e[0] == "n"
                and e[1].denominator == 1 and e[1] >= 0)
    return False


@dataclass(frozen=True)
class _Arithmetic:
    """How ``_value`` computes: in floating point (a finite real) or in complex numbers."""

    number: Callable        # Fraction -> value
    constant: Callable      # name -> value, or None
    power: Callable         # (a, b) -> a^b, or None where it is not computed
    functions: dict         # name -> function of one value
    overflow: object        # what an overflow gives


def _real_power(a, b):
    if (a < 0 and b != int(b)) or (a == 0 and b < 0):
        return None
    return math.pow(a, b)


def _complex_power(a, b):
    if (a == 0 and b.real <= 0) or abs(b) > 1e6:
        return None
    return a ** b


_CFUNC = {"sqrt": cmath.sqrt, "exp": cmath.exp, "log": cmath.log, "ln": cmath.log,
          "sin": cmath.sin, "cos": cmath.cos, "tan": cmath.tan, "atan": cmath.atan, "abs": abs,
          "Abs": abs}
_REAL = _Arithmetic(float, _CONST_F.get, _real_power, _FUNC_F, math.inf)
_COMPLEX = _Arithmetic(complex, lambda name: 1j if name == "I" else _CONST_F.get(name),
                       _complex_power, _CFUNC, None)


def _value(node, ar: _Arithmetic):
    """The value of a symbol-free node of our own (already bounded) tree in the arithmetic
    ``ar``, or None when it cannot be computed there. Only used to bound sizes."""
    try:
        kind = node[0]
        if kind == "n":
            return ar.number(node[1])
        if kind == "c":
            return ar.constant(node[1])
        if kind in ("neg", "pm"):
            x = _value(node[1], ar)
            return None if x is None else -x
        if kind in ("+", "*"):
            acc = ar.number(0 if kind == "+" else 1)
            for term in node[1]:
                x = _value(term, ar)
                if x is None:
                    return None
                acc = acc + x if kind == "+" else acc * x
            return acc
        if kind == "/":
            a, b = _value(node[1], ar), _value(node[2], ar)
            return None if a is None or not b else a / b
        if kind == "^":
            a, b = _value(node[1], ar), _value(node[2], ar)
            return None if a is None or b is None else ar.power(a, b)
        if kind == "f" and node[1] in ar.functions and len(node[2]) == 1:
            x = _value(node[2][0], ar)
            return None if x is None else ar.number(ar.functions[node[1]](x))
    except OverflowError:
        return ar.overflow
    except (ValueError, ZeroDivisionError, TypeError):
        return None
    return None


def _float_value(node) -> float | None:
    """The value of a symbol-free node in floating point, or None when it is not a finite
    real; an overflow gives inf."""
    return _value(node, _REAL)


def _complex_value(node) -> complex | None:
    """As ``_float_value``, in complex arithmetic (``j`` allowed); an overflow gives None."""
    return _value(node, _COMPLEX)
