"""Sets: the set grammar over the expression grammar, read straight into a ``RealSet``.

Intervals ``(a, b]``, ``]a, b[``, inequalities and chains ``7.5 < K < 20``, linear conditions,
``K ∈ ...``, set-builder ``{K | K > 0}``, points ``{1, 2}``, ``R`` and the empty set, combined
with unions, intersections and differences (``and`` binds tighter than ``or``). Each endpoint
and each side of a comparison is an expression, bounded and built as soon as it is read, so
that the first error met is the one reported.
"""

from __future__ import annotations

import re
from typing import Iterable, Mapping

import sympy
from sympy import S

from grader.parse.build import values
from grader.parse.context import Context, read
from grader.parse.grammar import Grammar
from grader.parse.limits import Limits
from grader.parse.realset import RealSet, Span, compare, relation_set, union_all
from grader.parse.tokens import EXPRESSION, Token
from grader.parse.vocabulary import (AND_WORDS, EMPTY_WORDS, FLIP, REALS_WORDS, RELOPS,
                                     SET_WORDS, UNION_WORDS, declared)

__all__ = ["parse_set"]


def parse_set(text: str, *, variable: str | None = None, names: Iterable[str] | None = None,
              aliases: Mapping[str, str] | None = None, lang: str = "en",
              limits: Limits | None = None, imaginary: bool = True) -> RealSet:
    """A subset of the real line: intervals ``(a, b]``, ``]a, b[``, ``[a, b)``, inequalities
    ``K > 7.5``, ``7.5 < K < 20``, ``K > 0 and K != 1``, points ``{3}``, ``R``, ``{}``, combined
    with unions (``U ∪ or ou |``), intersections (``and e & ∧ ∩``, a comma between
    inequalities) and differences (``\\``). Endpoints must be real constants."""
    if variable is not None:
        variable = declared(variable)
        if names is not None:
            names = set(names) | {variable}
    ctx = Context(names, aliases, lang, limits, imaginary)
    p = _SetGrammar(read(text, ctx, EXPRESSION), ctx)
    if variable is not None:
        p.setvar = sympy.Symbol(ctx.aliases.get(variable, variable))
    result, _ = p.set_union()
    p.expect_end()
    return result


class _SetGrammar(Grammar):
    """Set expressions; each ``set_*`` method returns (RealSet, "set" or "rel"), "rel" for a
    bare condition (a comma may join two conditions, never two sets)."""

    def __init__(self, toks: list[Token], ctx: Context):
        super().__init__(toks, ctx, mode="set")
        self.setvar = None  # sympy.Symbol of the set's variable, once known

    def one(self, node):
        return values(node, self.ctx, self.pm)[0]

    def set_union(self):
        left, kind = self.set_inter()
        parts = [left]  # a chain of unions is made canonical once
        while True:
            tok = self.peek()
            if self.is_op(tok, "U", "|") or (tok.kind == "name" and tok.value in UNION_WORDS):
                self.advance()
                right, _ = self.set_inter()
                parts.append(right)
                kind = "set"
            elif self.is_op(tok, "\\") or (self.is_op(tok, "-") and kind == "set"):
                self.advance()
                right, _ = self.set_inter()
                left = union_all(parts) if len(parts) > 1 else parts[0]
                parts = [left.difference(right)]
                kind = "set"
            else:
                return (union_all(parts) if len(parts) > 1 else parts[0]), kind

    def set_inter(self):
        left, kind = self.set_primary()
        while True:
            tok = self.peek()
            if self.is_op(tok, "&") or (tok.kind == "name" and tok.value in AND_WORDS):
                self.advance()
                right, _ = self.set_primary()
                left = left.intersection(right)
                kind = "set"
            elif self.is_op(tok, ",", ";"):
                if kind != "rel":
                    raise self.err("comma_between_sets", tok, tok=tok.value)
                self.advance()
                right, rkind = self.set_primary()
                if rkind != "rel":
                    raise self.err("comma_between_sets", tok, tok=tok.value)
                left = left.intersection(right)
            else:
                return left, kind

    def set_primary(self):
        tok = self.peek()
        kind, value = tok.kind, tok.value
        if kind == "op":
            if value in ("[", "]"):
                return self.interval(), "set"
            if value == "(":
                shape = self.classify_paren()
                if shape == "interval":
                    return self.interval(), "set"
                if shape == "group":
                    self.advance()
                    self.enter(tok)
                    inner, _ = self.set_union()
                    end = self.advance()
                    if not self.is_op(end, ")"):
                        raise self.unexpected(end)
                    self.leave()
                    return inner, "set"
            elif value == "{":
                return self.braces(), "set"
            elif value == "empty":
                self.advance()
                return RealSet(), "set"
            elif value == "reals":
                self.advance()
                return RealSet.reals(), "set"
        elif kind == "name":
            nxt = self.peek(1)
            if value in REALS_WORDS and not (nxt.kind == "op" and nxt.value in RELOPS):
                self.advance()
                return RealSet.reals(), "set"
            if value in EMPTY_WORDS and not (nxt.kind == "op" and nxt.value in RELOPS):
                self.advance()
                return RealSet(), "set"
            if self.is_in(nxt):
                self.check_variable_token(tok)
                self.advance()
                self.advance()
                inner, _ = self.set_primary()
                return inner, "set"
        if kind == "end":
            raise self.err("incomplete", tok)
        return self.relation_chain(), "rel"

    @staticmethod
    def is_in(tok: Token) -> bool:
        """``∈`` or the word ``in``."""
        return tok.value == "in" and tok.kind in ("op", "name")

    def classify_paren(self) -> str:
        """At '(': 'interval' ((a, b), (a, b]), 'group' (a parenthesized set or condition) or
        'expr' (an expression that starts a comparison, such as (K+1)/2 > 3)."""
        depth = 0
        has_sep = has_setop = False
        for j in range(self.i, len(self.toks)):
            kind, value = self.toks[j].kind, self.toks[j].value
            if kind == "name":
                if depth == 1 and value in SET_WORDS:
                    has_setop = True
                continue
            if kind != "op":
                if kind == "end":
                    break
                continue
            if value in ("(", "{"):
                depth += 1
            elif value in (")", "}"):
                depth -= 1
                if depth == 0:
                    nxt = self.toks[j + 1] if j + 1 < len(self.toks) else self.toks[-1]
                    if (not has_sep and not has_setop and self.ctx.lang == "pt"
                            and not (nxt.kind == "op" and nxt.value in RELOPS)
                            and self.pt_pair(self.i + 1, j) is not None):
                        return "interval"  # "(0,5)" in a set: the interval (0; 5)
                    break
            elif depth == 1:
                if value in (",", ";"):
                    has_sep = True
                elif value in ("]", "["):
                    # after the separator it closes this interval, (0, 1]; before it, it can
                    # only open an inner interval (no expression holds brackets in a set)
                    return "interval" if has_sep and not has_setop else "group"
                elif value in RELOPS or value in ("U", "|", "&", "\\", "in", "empty", "reals"):
                    has_setop = True
        if has_setop:
            return "group"
        return "interval" if has_sep else "expr"

    def interval(self):
        lang_pt = self.ctx.lang == "pt"
        open_tok = self.advance()
        self.enter(open_tok)
        lo_closed = open_tok.value == "["
        lo_first = self.peek()
        start = self.i
        lo = self.endpoint()
        sep = self.advance()
        if lang_pt and self.is_op(sep, ")", "]", "["):
            pair = self.pt_pair(start, self.i - 1)
            if pair is not None:  # "(0,5)" in a set can only be the interval (0; 5)
                self.leave()
                return self.make_interval(open_tok, pair[0], pair[1], lo_closed, sep)
        if not self.is_op(sep, ",", ";"):
            if lang_pt and lo_first.kind == "num" and "," in self.ctx.raw(lo_first):
                raise self.err("expected_sep_pt", sep, text=self.ctx.raw(lo_first))
            if sep.kind == "end":
                raise self.err("incomplete", sep)
            raise self.err("expected_sep", sep, sep=";" if lang_pt else ",")
        hi = self.endpoint()
        close = self.advance()
        if not self.is_op(close, ")", "]", "["):
            if close.kind == "end":
                raise self.err("expected_close", close)
            raise self.unexpected(close)
        self.leave()
        return self.make_interval(open_tok, lo, hi, lo_closed, close)

    def make_interval(self, open_tok: Token, lo, hi, lo_closed: bool, close: Token):
        hi_closed = close.value == "]"
        if (lo_closed and lo.is_infinite) or (hi_closed and hi.is_infinite):
            raise self.err("infinite_closed", open_tok if lo_closed and lo.is_infinite else close)
        if compare(lo, hi) > 0:
            raise self.err("reversed", open_tok)
        return RealSet([Span(lo, hi, lo_closed, hi_closed)])

    def pt_pair(self, start: int, stop: int):
        """The two integers of a lone "a,b" (optionally signed) between interval brackets."""
        toks = self.toks[start:stop]
        sign = 1
        if len(toks) == 2 and self.is_op(toks[0], "-", "+"):
            sign = -1 if toks[0].value == "-" else 1
            toks = toks[1:]
        if len(toks) != 1 or toks[0].kind != "num":
            return None
        m = re.fullmatch(r"([0-9]+),([0-9]+)", self.ctx.raw(toks[0]))
        if not m:
            return None
        return sympy.Integer(sign * int(m.group(1))), sympy.Integer(int(m.group(2)))

    def endpoint(self):
        tok = self.peek()
        value = self.one(self.sum_())
        self.check_constant(value, tok)
        return value

    def check_constant(self, value, tok: Token, finite: bool = False):
        if value.free_symbols or not _is_real(value):
            raise self.err("not_real", tok)
        if finite and value.is_infinite:
            raise self.err("point_not_finite", tok)

    def braces(self):
        open_tok = self.advance()
        self.enter(open_tok)
        if self.is_op(self.peek(), "}"):
            self.advance()
            self.leave()
            return RealSet()
        # set-builder notation: {K | K > 0}, {K : K > 0}, {K ∈ R | K > 0}
        t0, t1, t2, t3 = self.peek(), self.peek(1), self.peek(2), self.peek(3)
        builder = None
        if t0.kind == "name":
            if self.is_op(t1, "|", ":"):
                builder = 2
            elif (self.is_in(t1)
                  and ((t2.kind == "name" and t2.value in REALS_WORDS) or self.is_op(t2, "reals"))
                  and self.is_op(t3, "|", ":")):
                builder = 4
        if builder is not None:
            self.check_variable_token(t0)
            for _ in range(builder):
                self.advance()
            inner, _ = self.set_union()
            end = self.advance()
            if not self.is_op(end, "}"):
                raise self.unexpected(end)
            self.leave()
            return inner
        spans = []
        while True:
            tok = self.peek()
            value = self.one(self.sum_())
            self.check_constant(value, tok, finite=True)
            spans.append(Span(value, value, True, True))
            if len(spans) > self.limits.max_items:
                raise self.err("too_many_items", tok, max=self.limits.max_items)
            sep = self.advance()
            if self.is_op(sep, ",", ";"):
                continue
            if self.is_op(sep, "}"):
                break
            raise self.unexpected(sep)
        self.leave()
        return RealSet(spans)

    def check_variable_token(self, tok: Token):
        """The name before ``∈`` or ``|``: the set's variable (or the one already known)."""
        node = self.resolve(tok, False)
        if node[0] != "s":
            raise self.err("expected_set", tok)
        sym = sympy.Symbol(node[1])
        if self.setvar is None:
            self.setvar = sym
        elif sym != self.setvar:
            raise self.err("wrong_variable", tok, name=str(sym), var=str(self.setvar))

    def relation_chain(self):
        first = self.peek()
        self.new_item()
        terms = [self.sum_()]
        toks = [first]
        ops = []
        while True:
            tok = self.peek()
            if tok.kind == "op" and tok.value in RELOPS:
                self.advance()
                ops.append((tok.value, tok))
                toks.append(self.peek())
                terms.append(self.sum_())
            else:
                break
        if not ops:
            raise self.err("expected_set", first)
        if len(ops) > 2:
            raise self.err("chain_too_long", ops[2][1])
        if len(ops) == 2:
            a, b = ops[0][0], ops[1][0]
            rising, falling = ("<", "<="), (">", ">=")
            if not ((a in rising and b in rising) or (a in falling and b in falling)):
                raise self.err("chain_direction", ops[1][1])
        sides = [self.one(t) for t in terms]
        result = RealSet.reals()
        for k, (op, tok) in enumerate(ops):
            result = result.intersection(
                self.condition(sides[k], op, sides[k + 1], toks[k], tok))
        return result

    def condition(self, a, op: str, b, tok: Token, op_tok: Token) -> RealSet:
        """The set where ``a op b`` holds, for one variable; linear conditions solved."""
        syms = a.free_symbols | b.free_symbols
        var = self.setvar
        if not syms:
            raise self.err("no_variable", op_tok,
                           var=str(var) if var is not None else "a variable")
        if var is None:
            if len(syms) > 1:
                two = sorted(str(s) for s in syms)[:2]
                raise self.err("two_variables", op_tok, a=two[0], b=two[1])
            var = next(iter(syms))
            self.setvar = var
        elif syms != {var}:
            other = sorted(str(s) for s in syms if s != var)[0]
            raise self.err("wrong_variable", tok, name=other, var=str(var))
        if a == var and var not in b.free_symbols:
            c, rel = b, op
        elif b == var and var not in a.free_symbols:
            c, rel = a, FLIP[op]
        else:
            try:
                f = sympy.expand(a - b)
                k1 = f.coeff(var, 1)
                k0 = f.coeff(var, 0)
                linear = (not k1.has(var) and not k0.has(var)
                          and sympy.expand(f - k1 * var - k0) == 0 and k1 != 0)
            except Exception:  # noqa: BLE001 - SymPy could not expand: not a linear condition
                linear = False
            if not linear or k1.is_extended_real is not True:
                raise self.err("nonlinear", op_tok, var=str(var))
            positive = compare(k1, S.Zero) > 0
            c = -k0 / k1
            rel = op if positive else FLIP[op]
        if not _is_real(c):
            raise self.err("not_real", tok)
        return relation_set(rel, c)


def _is_real(value) -> bool:
    """A real number or ±oo: not nan, zoo, or the bounds sin(oo) evaluates to (AccumBounds,
    which SymPy calls real, yet no interval can end at)."""
    return (value.is_extended_real is True and not value.has(S.NaN, S.ComplexInfinity)
            and not value.has(sympy.AccumBounds))
