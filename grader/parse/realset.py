"""Subsets of the real line with exact endpoints: ``Span`` and ``RealSet`` (canonical:
disjoint, sorted, touching spans merged), the values a set answer is read into."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Iterable

import sympy
from sympy import S

__all__ = ["Span", "RealSet", "compare", "union_all", "relation_set", "as_sympy"]


def as_sympy(value):
    """An ``int``, a ``Fraction`` or a SymPy value as SymPy; None for anything else (bools
    included)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int):
        return sympy.Integer(value)
    if isinstance(value, Fraction):
        return sympy.Rational(value.numerator, value.denominator)
    if isinstance(value, sympy.Basic):
        return value
    return None


@dataclass(frozen=True)
class Span:
    """One interval of the real line with exact endpoints (``-oo``/``oo`` allowed, always open)."""

    lo: sympy.Expr
    hi: sympy.Expr
    lo_closed: bool = False
    hi_closed: bool = False

    @property
    def is_point(self) -> bool:
        return self.lo_closed and self.hi_closed and self.lo == self.hi


def compare(a, b) -> int:
    """Order of two exact real values (-1, 0, 1); equal when they differ by less than 1e-40."""
    if a == b:
        return 0
    if a is S.Infinity or b is S.NegativeInfinity:
        return 1
    if a is S.NegativeInfinity or b is S.Infinity:
        return -1
    if a.is_Rational and b.is_Rational:
        return -1 if a < b else 1
    fa, fb = _approx(a), _approx(b)
    if fa is not None and fb is not None:
        scale = max(abs(fa), abs(fb), 1.0)
        if abs(fa - fb) > 1e-9 * scale:
            return 1 if fa > fb else -1
    d = a - b
    if d.is_Rational:
        return 0 if d == 0 else (1 if d > 0 else -1)
    v = sympy.re(d.evalf(50))
    if not v.is_Number:
        raise ValueError(f"cannot order {a} and {b}")
    if abs(v) < _CMP_EQUAL:
        return 0
    return 1 if v > 0 else -1


_CMP_EQUAL = sympy.Float("1e-40")


@functools.lru_cache(maxsize=4096)
def _approx(x) -> float | None:
    """A float close to a finite real value (for a quick ordering), or None."""
    try:
        v = complex(x.evalf(20))
    except (TypeError, ValueError, OverflowError):
        return None
    if v.imag or not math.isfinite(v.real):
        return None
    return v.real


def _as_endpoint(x):
    value = as_sympy(x)
    if value is None:
        if isinstance(x, bool):
            raise TypeError("a set endpoint must be an exact number, not a bool")
        raise TypeError(f"a set endpoint must be an exact SymPy number, not {type(x).__name__}")
    if isinstance(value, sympy.Float):
        raise TypeError("set endpoints must be exact (got a Float)")
    return value


def _canonical(spans) -> list[Span]:
    items = []
    for s in spans:
        if not isinstance(s, Span):
            raise TypeError(f"a RealSet holds Span objects, not {type(s).__name__}")
        lo, hi = _as_endpoint(s.lo), _as_endpoint(s.hi)
        c = compare(lo, hi)
        if c > 0 or (c == 0 and not (s.lo_closed and s.hi_closed)):
            continue  # empty
        if (s.lo_closed and lo.is_infinite) or (s.hi_closed and hi.is_infinite):
            raise ValueError("an infinite endpoint of a Span must be open")
        items.append(Span(lo, hi, bool(s.lo_closed), bool(s.hi_closed)))
    if len(items) <= 1:
        return items

    def order(p: Span, q: Span) -> int:
        c = compare(p.lo, q.lo)
        if c:
            return c
        return (0 if p.lo_closed == q.lo_closed else (-1 if p.lo_closed else 1))

    items.sort(key=functools.cmp_to_key(order))
    out = [items[0]]
    for s in items[1:]:
        cur = out[-1]
        c = compare(s.lo, cur.hi)
        if c < 0 or (c == 0 and (cur.hi_closed or s.lo_closed)):
            d = compare(s.hi, cur.hi)
            if d > 0:
                out[-1] = Span(cur.lo, s.hi, cur.lo_closed, s.hi_closed)
            elif d == 0 and s.hi_closed and not cur.hi_closed:
                out[-1] = Span(cur.lo, cur.hi, cur.lo_closed, True)
        else:
            out.append(s)
    return out


class RealSet(tuple):
    """A subset of the real line: a tuple of disjoint, sorted ``Span`` objects (canonical:
    touching spans merge unless the shared endpoint is excluded on both sides)."""

    __slots__ = ()

    def __new__(cls, spans: Iterable[Span] = ()):
        return tuple.__new__(cls, _canonical(spans))

    @classmethod
    def reals(cls) -> "RealSet":
        return cls([Span(S.NegativeInfinity, S.Infinity, False, False)])

    @classmethod
    def point(cls, x) -> "RealSet":
        x = _as_endpoint(x)
        return cls([Span(x, x, True, True)])

    @property
    def is_empty(self) -> bool:
        return len(self) == 0

    def union(self, other: "RealSet") -> "RealSet":
        return RealSet(tuple(self) + tuple(other))

    def intersection(self, other: "RealSet") -> "RealSet":
        a, b = tuple(self), tuple(RealSet(other))
        out = []
        i = j = 0
        while i < len(a) and j < len(b):  # both sorted and disjoint: one sweep
            p, q = a[i], b[j]
            c = compare(p.lo, q.lo)
            if c > 0:
                lo, lc = p.lo, p.lo_closed
            elif c < 0:
                lo, lc = q.lo, q.lo_closed
            else:
                lo, lc = p.lo, p.lo_closed and q.lo_closed
            c = compare(p.hi, q.hi)
            if c < 0:
                hi, hc = p.hi, p.hi_closed
                i += 1
            elif c > 0:
                hi, hc = q.hi, q.hi_closed
                j += 1
            else:
                hi, hc = p.hi, p.hi_closed and q.hi_closed
                i += 1
                j += 1
            out.append(Span(lo, hi, lc, hc))
        return RealSet(out)

    def complement(self) -> "RealSet":
        out = []
        lo, lc = S.NegativeInfinity, False
        for s in self:
            out.append(Span(lo, s.lo, lc, not s.lo_closed))
            lo, lc = s.hi, not s.hi_closed
        out.append(Span(lo, S.Infinity, lc, False))
        return RealSet(out)

    def difference(self, other: "RealSet") -> "RealSet":
        return self.intersection(RealSet(other).complement())

    def contains(self, x) -> bool:
        x = _as_endpoint(x)
        for s in self:
            c_lo, c_hi = compare(x, s.lo), compare(x, s.hi)
            if (c_lo > 0 or (c_lo == 0 and s.lo_closed)) and (c_hi < 0 or (c_hi == 0 and s.hi_closed)):
                return True
        return False

    def __repr__(self) -> str:
        return f"RealSet({list(self)!r})"


def union_all(parts) -> RealSet:
    """The union of several RealSets, made canonical once."""
    return RealSet([span for part in parts for span in part])


def relation_set(rel: str, c) -> RealSet:
    """The set of x with ``x rel c`` (``rel`` one of ``< <= > >= = !=``)."""
    finite = not c.is_infinite
    if rel == ">":
        return RealSet([Span(c, S.Infinity, False, False)])
    if rel == ">=":
        return RealSet([Span(c, S.Infinity, finite, False)])
    if rel == "<":
        return RealSet([Span(S.NegativeInfinity, c, False, False)])
    if rel == "<=":
        return RealSet([Span(S.NegativeInfinity, c, False, finite)])
    if rel == "=":
        return RealSet.point(c) if finite else RealSet()
    # "!="
    return RealSet.point(c).complement() if finite else RealSet.reals()
