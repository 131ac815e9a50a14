"""polynomial: a polynomial in ``variable`` (default s), such as a characteristic polynomial.

Compared by its coefficients (exactly, else within the tolerance); ``up_to_constant: true``
accepts any nonzero constant multiple. The wrong degree is ``wrong-degree``, a non-polynomial
``not-polynomial``. ``expanded: true`` (the prompt asks for it "in powers of s") makes an equal
polynomial left as a product, ``s(s+2)(s+3) + K(s+9)``, ``not-expanded`` (partial ``form``,
0.5): each term must be a coefficient free of the variable times a power of it.
"""

from __future__ import annotations

import functools

import sympy as sp

from grader.answers import asking
from grader.answers.base import SpecValue, ok, wrong
from grader.answers.expression import Expr, Expression
from grader.answers.functions import Compared, compare_functions, exact_zero, vectors_close
from grader.answers.number import num_equal, to_num
from grader.answers.reading import exact_number
from grader.answers.numeric import close, value_at
from grader.spec import Schema, boolean

__all__ = ["Polynomial"]


@functools.lru_cache(maxsize=512)
def _poly(expr, var):
    """A key's polynomial (the same few for every student's answer)."""
    return sp.Poly(expr, var)


def _in_powers(expr, var) -> bool:
    """Whether ``expr`` is written as a sum of coefficients (free of ``var``) times powers of
    ``var``: ``s^3 + 5s^2 + (K + 6)s + 9K`` is, ``s(s + 2)(s + 3) + K(s + 9)`` is not."""
    for term in sp.Add.make_args(expr):
        _coeff, power = term.as_independent(var, as_Add=False)
        if power == 1 or power == var:
            continue
        if not (power.is_Pow and power.base == var and power.exp.is_Integer
                and power.exp > 0):
            return False
    return True


class Polynomial(Expression):
    name = "polynomial"
    schema = Schema(keys={"up_to_constant": boolean, "expanded": boolean},
                    partial={"approximate": 0.0, "constant": 0.0, "form": 0.5})
    notes = ("wrong-degree", "not-polynomial", "constant-factor", "wrong-sign", "not-exact",
             "not-expanded")
    default_variable = "s"
    complex_variable = True

    def setup(self, p):
        p.opts["up_to_constant"] = bool(p.spec.get("up_to_constant", False))
        p.opts["expanded"] = bool(p.spec.get("expanded", False))

    def judge(self, value, target, p):
        outcome = self._judge(value, target, p)
        if outcome.correct and p.opts["expanded"] and \
                not _in_powers(value.expr, sp.Symbol(p.variable)):
            return wrong("not-expanded", "not-expanded", p.weight("form"), var=p.variable)
        return outcome

    def expected_value(self, raw, p):
        value = super().expected_value(raw, p)
        var = sp.Symbol(p.variable)
        expr = value.expr
        if not expr.is_polynomial(var):
            expr = sp.cancel(expr)
            if not expr.is_polynomial(var):
                raise SpecValue(f"not a polynomial in {p.variable}")
        if expr == 0:
            raise SpecValue("the zero polynomial")
        return Expr(expr)

    def _judge(self, value, target, p):
        var = sp.Symbol(p.variable)
        expr = value.expr
        if not expr.is_polynomial(var):
            expr = sp.cancel(sp.together(expr))
            if not expr.is_polynomial(var):
                return wrong("not-polynomial", "not-polynomial", var=p.variable)
        if expr == 0:
            return wrong()
        pa, pb = sp.Poly(expr, var), _poly(target.expr, var)
        if pa.degree() != pb.degree():
            return wrong("wrong-degree", "wrong-degree")
        if pa == pb:
            return ok()
        ca, cb = pa.all_coeffs(), pb.all_coeffs()
        numeric = not any(c.free_symbols for c in ca + cb)
        if numeric:
            va, vb = [value_at(c, {}) for c in ca], [value_at(c, {}) for c in cb]
            equal = vectors_close(va, vb, p) or all(
                num_equal(to_num(x), to_num(y), p) for x, y in zip(ca, cb))
            exact = equal and all(exact_zero(x - y) for x, y in zip(ca, cb))
            ratio = va[0] / vb[0]
            proportional = vectors_close(va, [ratio * y for y in vb], p)
        else:
            cmps = [compare_functions(x, y, p) for x, y in zip(ca, cb)]
            equal = all(c.equal for c in cmps)
            exact = all(c.exact for c in cmps)
            ratio = None
            q = sp.cancel(ca[0] / cb[0])
            proportional = not q.free_symbols and q != 0 and pa * cb[0] == pb * ca[0]
            if proportional:
                ratio = value_at(q, {})
        if equal:
            return self._accept(value, target, p, Compared(True, exact))
        if proportional:
            if p.opts["up_to_constant"]:
                if numeric and p.exact:
                    lc_a, lc_b = ca[0], cb[0]
                    if not all(exact_zero(x * lc_b - y * lc_a) for x, y in zip(ca, cb)):
                        return wrong("not-exact", "not-exact", p.weight("approximate"))
                return ok()
            if ratio is not None and close(ratio, -1, p.rtol, 0.0):
                return wrong("wrong-sign", "wrong-sign", p.weight("constant"))
            return wrong("constant-factor", "constant-factor", p.weight("constant"))
        return wrong()


    def moodle(self, spec, lang):
        """One number field per coefficient, from the highest power down; with
        ``up_to_constant`` normalized to a leading coefficient of 1. Coefficients that hold
        other names leave the whole polynomial for the regrade."""
        var = spec.get("variable") or self.default_variable
        expected = spec.get("expected")
        if not isinstance(expected, str):
            return asking.as_text(spec, lang)
        coeffs = asking.exact_coefficients(sp.expand(exact_number(expected, imaginary=True)), var)
        if coeffs is None:
            return asking.as_text(spec, lang)
        monic = bool(spec.get("up_to_constant"))
        if monic:
            coeffs = [c / coeffs[0] for c in coeffs]
        hint = self.texts.text("moodle-hint-monic" if monic else "moodle-hint", lang, var=var,
                             digits=asking.digits(spec))
        return asking.Asked((*asking.polynomial_parts(spec, coeffs, var, monic), " " + hint), True)
