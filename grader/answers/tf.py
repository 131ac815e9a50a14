"""tf: a transfer function, a rational function of ``variable`` (default s).

``G(s) = ...`` is read as its right side. Compared as an expression with complex sample points
for s, or by its reduced coefficients within the tolerance (``1/(s^2 + 3s + 2.001)`` for
``1/(s^2 + 3s + 2)``: the values differ most near the poles, the coefficients do not). A
pole-zero pair that cancels in the student's form is ``cancelled-pole-zero``: right under
``cancellation: "allow"`` (the default), wrong under ``"forbid"``, which also gives
``missing-pole-zero`` when the student cancelled a pair the system keeps.
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.fields import sfield
from sympy.polys.rings import sring

from grader import parse as P
from grader.answers import asking
from grader.answers.base import Outcome, wrong
from grader.answers.expression import Expr, Expression
from grader.answers.reading import exact_number, split_lhs
from grader.answers.functions import Compared, compare_functions, ratio_outcome, vectors_close
from grader.answers.numeric import NotFinite, value_at
from grader.spec import Schema, one_of

__all__ = ["TF"]


def _sum_of_fractions(expr, var) -> bool:
    """Whether ``expr`` adds terms with ``var`` in a denominator (``1/s + 1/s^2``)."""
    return any(isinstance(node, sp.Add) and any(sp.denom(t).has(var) for t in node.args)
               for node in sp.preorder_traversal(expr))


def _common_factor(expr, var):
    """The common factor (in ``var``) of the numerator and denominator of ``expr`` as written:
    (degree in var, factor) or (0, None). ``as_numer_denom`` keeps a fraction as written; of a
    sum of fractions it multiplies the denominators, so a factor it finds there is checked
    over the least common denominator, as ``together`` writes it (which is not used on a
    single fraction: it takes out the content and cancels what the student wrote,
    (3s + 6)/(s^2 + 2s) becoming 3/s)."""
    splits = [lambda e: e.as_numer_denom()]
    if _sum_of_fractions(expr, var):
        splits.append(lambda e: sp.fraction(sp.together(e)))
    for split in splits:
        num, den = split(expr)
        if not (num.is_polynomial(var) and den.is_polynomial(var)) or not den.has(var):
            return 0, None
        try:
            _ring, (pn, pd) = sring([num, den])
            g = pn.gcd(pd).as_expr()
        except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
                TypeError, NotImplementedError):
            g = sp.gcd(num, den)
        if not g.has(var):
            return 0, None
    return sp.degree(g, var), g


_VECTORS: dict = {}


def _reduced_vectors(e, var):
    """(numerator, denominator) coefficients of ``e`` in lowest terms, scaled to a unit leading
    denominator coefficient, as complex numbers; None when there is none. Memoized for exact
    expressions (no Float): the expected value of a spec is compared again and again."""
    exact = not e.has(sp.Float)
    if exact:
        key = (e, var)
        hit = _VECTORS.get(key)
        if hit is not None:
            return hit[0]
    try:
        field, element = sfield(e)
        if tuple(field.symbols) != (var,):
            raise ValueError("not a field over one symbol")
        num, den = element.numer.as_expr(), element.denom.as_expr()
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed, ValueError,
            TypeError, NotImplementedError):
        num, den = sp.fraction(sp.cancel(sp.together(e)))
    pn, pd = sp.Poly(num, var), sp.Poly(den, var)
    lead = pd.LC()
    out = None
    if lead != 0:
        try:
            out = (tuple(value_at(c / lead, {}) for c in pn.all_coeffs()),
                   tuple(value_at(c / lead, {}) for c in pd.all_coeffs()))
        except NotFinite:
            out = None
    if exact:
        if len(_VECTORS) >= 2048:
            _VECTORS.clear()
        _VECTORS[key] = (out,)
    return out


def _coefficients_close(a, b, var, p) -> bool:
    """Two rational functions of ``var`` with numeric coefficients whose reduced forms,
    scaled to the same leading denominator coefficient, agree coefficient by coefficient within
    the tolerance."""
    if (a.free_symbols | b.free_symbols) - {var}:
        return False
    if not (a.is_rational_function(var) and b.is_rational_function(var)):
        return False
    vectors = []
    for e in (a, b):
        v = _reduced_vectors(e, var)
        if v is None:
            return False
        vectors.append(v)
    (na, da), (nb, db) = vectors
    if len(na) != len(nb) or len(da) != len(db):
        return False
    return vectors_close(na, nb, p) and vectors_close(da, db, p)


class TF(Expression):
    name = "tf"
    schema = Schema(keys={"cancellation": one_of("allow", "forbid")},
                    partial={"approximate": 0.0, "cancellation": 0.0})
    notes = ("cancelled-pole-zero", "missing-pole-zero", "not-rational", "constant-factor",
             "wrong-sign", "not-exact")
    default_variable = "s"
    complex_variable = True

    def setup(self, p):
        p.opts["cancellation"] = p.spec.get("cancellation", "allow")

    def read(self, text, p, lang):
        value = super().read(text, p, lang)
        if "/" not in text:
            return value
        _lhs, rest = split_lhs(text)
        # SymPy merges equal factors as it builds: (s+1)/((s+1)(s+2)) is 1/(s+2) at once; the
        # form as written still shows the pair the student left in
        written = P.parse_expr(rest, names=p.names, aliases=p.aliases, lang=lang,
                               as_written=True)
        return Expr(value.expr, value.lhs, written)

    def judge(self, value, target, p):
        var = sp.Symbol(p.variable)
        cmp = compare_functions(value.expr, target.expr, p, self._complex_syms(p))
        if not cmp.equal:
            if target.expr.is_rational_function(var) and \
                    not value.expr.is_rational_function(var):
                return wrong("not-rational", "not-rational", var=p.variable)
            if cmp.ratio is None and _coefficients_close(value.expr, target.expr, var, p):
                cmp = Compared(True, False)
            else:
                return ratio_outcome(cmp, p)
        deg_v, factor_v = _common_factor(value.expr if value.written is None else value.written,
                                         var)
        deg_t, _factor_t = _common_factor(target.expr, var)
        forbid = p.opts["cancellation"] == "forbid"
        if deg_v > deg_t:
            factor = ("value", sp.factor(factor_v))
            if forbid:
                return wrong("cancelled-pole-zero", "cancelled-pole-zero-forbidden",
                             p.weight("cancellation"), factor=factor)
            outcome = self._accept(value, target, p, cmp)
            if outcome.correct:
                return Outcome(True, 1.0, "cancelled-pole-zero",
                               [("cancelled-pole-zero", {"factor": factor})])
            return outcome
        if deg_v < deg_t and forbid:
            return wrong("missing-pole-zero", "missing-pole-zero", p.weight("cancellation"))
        return self._accept(value, target, p, cmp)


    def moodle(self, spec, lang):
        """The numerator's and the denominator's coefficients, one number field each, with no
        common factor and the denominator's leading coefficient 1 (written, not asked).
        Coefficients that hold other names leave the whole function for the regrade."""
        var = spec.get("variable") or self.default_variable
        expected = spec.get("expected")
        if not isinstance(expected, str):
            return asking.as_text(spec, lang)
        num, den = sp.fraction(sp.cancel(sp.together(exact_number(expected, imaginary=True))))
        num_c = asking.exact_coefficients(sp.expand(num), var)
        den_c = asking.exact_coefficients(sp.expand(den), var)
        if num_c is None or den_c is None:
            return asking.as_text(spec, lang)
        lead = den_c[0]
        num_c, den_c = [c / lead for c in num_c], [c / lead for c in den_c]
        hint = self.texts.text("moodle-hint", lang, var=var, digits=asking.digits(spec))
        return asking.Asked(("(", *asking.polynomial_parts(spec, num_c, var), ") / (",
                             *asking.polynomial_parts(spec, den_c, var, lead_given=True), ") ",
                             hint), True)
