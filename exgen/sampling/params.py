"""One draw of every parameter of an exercise, in the bank's order, and its constraints."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import sympy

from exgen.bank import Exercise, decide_relation
from exgen.model.errors import UserError
from exgen.sampling.seeds import canonical


class Rejected(Exception):
    def __init__(self, reason: str):
        self.reason = reason


# Exact arithmetic on rationals with fractions.Fraction (about 20x faster than SymPy for the
# bounds, steps and constraints of a draw); anything else (sqrt(2), pi) goes through SymPy.
# Both give the same exact values, so the draws do not depend on which path was taken.

_FAST: dict[Any, Any] = {}
_NOT_FAST = object()


def _compile_fast(expr):
    """A function env -> Fraction for a rational expression in symbols, or None."""
    if expr.is_Integer:
        value = Fraction(int(expr))
        return lambda env: value
    if expr.is_Rational:
        value = Fraction(int(expr.p), int(expr.q))
        return lambda env: value
    if expr.is_Symbol:
        name = expr.name
        return lambda env: env[name]
    if expr.is_Add or expr.is_Mul:
        parts = [_compile_fast(a) for a in expr.args]
        if any(p is None for p in parts):
            return None
        if expr.is_Add:
            def add(env, parts=parts):
                total = parts[0](env)
                for q in parts[1:]:
                    total = total + q(env)
                return total
            return add

        def mul(env, parts=parts):
            total = parts[0](env)
            for q in parts[1:]:
                total = total * q(env)
            return total
        return mul
    if expr.is_Pow and expr.exp.is_Integer and abs(int(expr.exp)) <= 64:
        base = _compile_fast(expr.base)
        if base is None:
            return None
        k = int(expr.exp)
        return lambda env: base(env) ** k
    return None


def _fast(expr):
    f = _FAST.get(expr, None)
    if f is None:
        f = _compile_fast(expr) or _NOT_FAST
        if len(_FAST) < 50000:
            _FAST[expr] = f
    return None if f is _NOT_FAST else f


def to_sympy(v):
    if isinstance(v, Fraction):
        return sympy.Integer(v.numerator) if v.denominator == 1 else sympy.Rational(v.numerator, v.denominator)
    return v


def _evaluate(expr, values: dict):
    """The exact value of `expr` for the parameter values drawn so far (Fraction or SymPy)."""
    f = _fast(expr)
    if f is not None:
        try:
            out = f(values)
            if isinstance(out, Fraction):
                return out
        except (KeyError, ZeroDivisionError, TypeError):
            pass
    if not expr.free_symbols:
        return expr
    subs = {sympy.Symbol(n): to_sympy(v) for n, v in values.items()}
    return expr.xreplace(subs)


def _is_int(x) -> bool:
    return x.denominator == 1 if isinstance(x, Fraction) else bool(x.is_integer)


def _is_rational(x) -> bool:
    return isinstance(x, Fraction) or bool(x.is_Rational)


def _same(a, b) -> bool:
    if isinstance(a, Fraction) and isinstance(b, Fraction):
        return a == b
    a, b = to_sympy(a), to_sympy(b)
    if a == b:
        return True
    if a.is_Rational and b.is_Rational:
        return False
    return bool((a - b).is_zero)


def draw_values(ex: Exercise, rng: random.Random) -> dict[str, Any]:
    """One draw of every parameter (values as Fraction where rational, else SymPy)."""
    values: dict[str, Any] = {}
    for p in ex.params:
        if p.kind == "value":
            v = _evaluate(p.value, values)
        elif p.kind == "choice":
            cands = [_evaluate(c, values) for c in p.choices]
            if p.exclude:
                excl = [_evaluate(x, values) for x in p.exclude]
                cands = [c for c in cands if not any(_same(c, x) for x in excl)]
            if not cands:
                raise Rejected(f"parameter {p.name}: every choice is excluded")
            v = cands[rng.randrange(len(cands))]
        else:
            lo, hi, step = (_evaluate(e, values) for e in (p.lo, p.hi, p.step))
            if p.kind == "int" and not (_is_int(lo) and _is_int(hi) and _is_int(step)):
                raise Rejected(f"parameter {p.name}: bounds or step not integers")
            if p.kind == "rational" and not (_is_rational(lo) and _is_rational(hi) and _is_rational(step)):
                raise Rejected(f"parameter {p.name}: bounds or step not rational")
            lo, hi, step = (_to_fraction(x) for x in (lo, hi, step))
            if not step > 0:
                raise Rejected(f"parameter {p.name}: step not positive")
            n = int((hi - lo) // step) + 1 if hi >= lo else 0
            excluded = set()
            for x in p.exclude:
                xv = _evaluate(x, values)
                if not _is_rational(xv):
                    continue
                k = (_to_fraction(xv) - lo) / step
                if k.denominator == 1 and 0 <= k < n:
                    excluded.add(int(k))
            m = n - len(excluded)
            if m <= 0:
                raise Rejected(f"parameter {p.name}: empty range")
            k = rng.randrange(m)
            for e in sorted(excluded):
                if e <= k:
                    k += 1
                else:
                    break
            v = lo + k * step
        values[p.name] = v
    return values


def _to_fraction(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    return Fraction(int(x.p), int(x.q))


def sample_params(ex: Exercise, rng: random.Random) -> dict[str, Any]:
    """One draw of every parameter, in the bank's order, as exact SymPy values.
    Raises Rejected for an empty range."""
    return {n: to_sympy(v) for n, v in draw_values(ex, rng).items()}


_FAST_REL: dict[Any, Any] = {}


def _decide(rel, values: dict):
    f = _FAST_REL.get(rel, _NOT_FAST)
    if f is _NOT_FAST:
        f = _fast(rel.lhs - rel.rhs)
        if len(_FAST_REL) < 10000:
            _FAST_REL[rel] = f
    if f is not None:
        try:
            d = f(values)
        except (KeyError, ZeroDivisionError, TypeError):
            d = None
        if isinstance(d, Fraction):
            return {"<": d < 0, "<=": d <= 0, ">": d > 0, ">=": d >= 0, "=": d == 0, "!=": d != 0}[rel.op]
    subs = {sympy.Symbol(n): to_sympy(v) for n, v in values.items()}
    return decide_relation(rel, subs)


def failed_constraint(ex: Exercise, values: dict) -> str | None:
    """The text of the first constraint the values violate, or None."""
    for c in ex.constraints:
        truth = _decide(c.relation, values)
        if truth is None:
            raise UserError(
                f"{ex.path}: constraint '{c.text}' cannot be decided for {params_text(values)}", c.where
            )
        if not truth:
            return c.text
    return None



def params_text(values: dict) -> str:
    return ", ".join(f"{k} = {canonical(v)}" for k, v in values.items())
