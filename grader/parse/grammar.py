"""Stage 3, grammar: tokens -> a small tree of tuples of our own (no SymPy object yet).

A recursive-descent parser with limits on depth and size. Grammar of one expression (highest
binding last)::

    sum      := ['±'] term (('+' | '-' | '±') term)*
    term     := unary (('*' | '/') unary)*
    unary    := ('+' | '-') unary | implicit
    implicit := power power*                 juxtaposition: 2s, 2 s, s(s+1), (s+1)(s+2)
    power    := postfix [('^' | '**') exponent]      right-associative
    exponent := ('+' | '-') exponent | power
    postfix  := atom '%'*
    atom     := number | name | function '(' args ')' | '(' sum ')' | '[' sum ']' | '√' atom | '∞'

Juxtaposition binds tighter than ``*`` and ``/``, as in handwriting; but a denominator that is
a juxtaposition outside brackets (``1/2s``, ``K/s(s+1)``) and an exponent without brackets
followed by a factor (``e^-2t``) have two readings: they raise ``ambiguous_denominator`` /
``ambiguous_exponent`` (note ``ambiguous``), never guessed. A number cannot be the right factor of a juxtaposition
(``2 3``, ``s 2`` and ``(s+1)2`` are refused rather than guessed).

The tree::

    ("n", Fraction)            number            ("s", name)           symbol
    ("c", "pi"|"E"|"I"|"oo")   constant          ("+", [terms])        sum
    ("*", [factors])           product           ("/", a, b, pos)      quotient
    ("neg", a)                 negation          ("^", b, e, pos)      power
    ("f", name, [args], pos)   function call     ("pm", a)             ±a inside a sum

``pos`` is the operator's index in the normalized text (``Context.pos`` maps it back).
"""

from __future__ import annotations

from fractions import Fraction

from grader.parse.context import Context
from grader.parse.errors import ParseError, error, show
from grader.parse.tokens import OPEN_CLOSE, Token, is_op, token_text
from grader.parse.vocabulary import (AND_WORDS, BANNED, CONSTANTS, FUNCTION_WORDS, FUNCTIONS,
                                     IMAGINARY, SET_WORDS, is_valid_name)

__all__ = ["Grammar"]


class Grammar:
    """The expression grammar over a token list. ``mode`` is ``"expr"``, ``"list"`` (a sign
    spaced like a separator is refused), ``"assign"`` (``e``/``and`` before ``name =``
    separates) or ``"set"`` (set words and ``[`` do not start a factor). ``pm`` holds the
    ``±`` tokens of the current item."""

    def __init__(self, toks: list[Token], ctx: Context, mode: str = "expr"):
        self.toks = toks
        self.i = 0
        self.ctx = ctx
        self.limits = ctx.limits
        self.mode = mode
        self.depth = 0
        self.nodes = 0
        self.pm: list[Token] = []
        self.rootof_free = False  # inside CRootOf's first argument: any name is its variable

    # -- moving over the tokens ---------------------------------------------------------------
    def peek(self, k: int = 0) -> Token:
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else self.toks[-1]

    def advance(self) -> Token:
        t = self.toks[self.i]
        if t.kind != "end":
            self.i += 1
        return t

    is_op = staticmethod(is_op)

    def err(self, key, at=None, /, **kw) -> ParseError:
        return error(key, self.ctx.pos(at), **kw)

    def unexpected(self, tok: Token) -> ParseError:
        if tok.kind == "end":
            return self.err("incomplete", tok)
        return self.err("unexpected", tok, tok=token_text(tok))

    def expect_end(self):
        tok = self.peek()
        if tok.kind != "end":
            raise self.unexpected(tok)

    def enter(self, tok: Token):
        self.depth += 1
        if self.depth > self.limits.max_depth:
            raise self.err("too_deep", tok, max=self.limits.max_depth)

    def leave(self):
        self.depth -= 1

    def mk(self, *node):
        self.nodes += 1
        if self.nodes > self.limits.max_nodes:
            raise error("too_large", None, max=self.limits.max_nodes)
        return node

    def new_item(self):
        """The size limit and the ``±`` count start again (a new item of a list, a table...)."""
        self.nodes = 0
        self.pm = []

    # -- expressions --------------------------------------------------------------------------
    def sum_(self):
        tok = self.peek()
        if self.is_op(tok, "±"):
            self.advance()
            self.pm.append(tok)
            terms = [self.mk("pm", self.term())]
        else:
            terms = [self.term()]
        while True:
            tok = self.peek()
            if tok.kind != "op" or tok.value not in ("+", "-", "±"):
                break
            if self.mode == "list" and tok.spaced and tok.value != "±" and not self.peek(1).spaced:
                sep = ";" if self.ctx.lang == "pt" else ","
                raise self.err("list_spacing", tok, tok=tok.value, sep=sep)
            self.advance()
            t = self.term()
            if tok.value == "-":
                t = self.mk("neg", t)
            elif tok.value == "±":
                self.pm.append(tok)
                t = self.mk("pm", t)
            terms.append(t)
        return terms[0] if len(terms) == 1 else self.mk("+", terms)

    def term(self):
        node = self.unary()
        while True:
            tok = self.peek()
            if self.is_op(tok, "*"):
                self.advance()
                rhs = self.unary()
                if node[0] == "*":
                    node[1].append(rhs)
                else:
                    node = self.mk("*", [node, rhs])
            elif self.is_op(tok, "/"):
                self.advance()
                start = self.i
                rhs = self.unary()
                if self.juxtaposed_since(start):
                    raise self.err("ambiguous_denominator", tok,
                                   text=show(self.ctx.text[self.toks[start].start:
                                                           self.toks[self.i - 1].end]))
                node = self.mk("/", node, rhs, tok.start)
            else:
                return node

    def juxtaposed_since(self, start: int) -> bool:
        """Whether the tokens from ``start`` to the current one hold a juxtaposition outside
        brackets (``2s``, ``s(s+1)``): a denominator written so is ambiguous (``1/2s``)."""
        depth = 0
        prev = None
        for t in self.toks[start:self.i]:
            if t.kind == "op" and t.value in OPEN_CLOSE:
                if depth == 0 and prev is not None and _ends_factor(prev) and \
                        not (prev.kind == "name" and prev.value in FUNCTIONS):
                    return True
                depth += 1
            elif t.kind == "op" and t.value in (")", "]", "}"):
                depth -= 1
            elif depth == 0 and prev is not None and _ends_factor(prev) and \
                    (t.kind in ("name", "num") or (t.kind == "op" and t.value in ("√", "oo"))):
                return True
            prev = t if depth == 0 else None
            if depth > 0:
                prev = None
        return False

    def signed(self, operand):
        """``('+' | '-') signed | operand()``: the unary signs before a term or an exponent."""
        tok = self.peek()
        if self.is_op(tok, "-", "+"):
            self.advance()
            self.enter(tok)
            x = self.signed(operand)
            self.leave()
            return self.mk("neg", x) if tok.value == "-" else x
        return operand()

    def unary(self):
        return self.signed(self.implicit)

    def starts_factor(self, tok: Token) -> bool:
        kind = tok.kind
        if kind == "name":
            if self.mode == "assign" and self.assign_separator(0):
                return False
            return not (self.mode == "set" and tok.value in SET_WORDS)
        if kind == "num":
            return True
        if kind == "op":
            v = tok.value
            return v in ("(", "√", "oo") or (v == "[" and self.mode != "set")
        return False

    def implicit(self):
        node = self.power()
        factors = None
        while self.starts_factor(self.peek()):
            tok = self.peek()
            if tok.kind == "num":
                raise self.err("adjacent_number", tok, tok=token_text(tok))
            if tok.value == "[" and self.toks[self.i - 1].kind == "name":
                raise self.err("indexing", tok)
            f = self.power()
            if factors is None:
                factors = [node]
            factors.append(f)
        return node if factors is None else self.mk("*", factors)

    def power(self):
        base = self.postfix()
        tok = self.peek()
        if self.is_op(tok, "^"):
            self.advance()
            self.enter(tok)
            first = self.peek()
            e = self.signed(self.power)
            self.leave()
            nxt = self.peek()
            if not self.is_op(first, "(") and self.starts_factor(nxt) and \
                    not self.is_op(nxt, "(", "[") and \
                    (not nxt.spaced or self.is_op(first, "-", "+")):
                raise self.err("ambiguous_exponent", tok,
                               text=show(self.ctx.text[tok.start:nxt.end]))
            return self.mk("^", base, e, tok.start)
        return base

    def postfix(self):
        node = self.atom()
        while self.is_op(self.peek(), "%"):
            tok = self.advance()
            node = self.mk("/", node, self.mk("n", Fraction(100)), tok.start)
        return node

    def atom(self):
        tok = self.advance()
        kind, value = tok.kind, tok.value
        if kind == "num":
            return self.mk("n", value)
        if kind == "name":
            if value in FUNCTIONS and not self.rootof_free or value == "CRootOf":
                if self.is_op(self.peek(), "("):
                    return self.call(tok)
                raise self.err("needs_parens", tok, name=value)
            return self.resolve(tok, self.is_op(self.peek(), "("))
        if kind == "op":
            if value == "(" or (value == "[" and self.mode != "set"):
                close = OPEN_CLOSE[value]
                self.enter(tok)
                if self.is_op(self.peek(), close):
                    raise self.err("empty_parens", tok)
                x = self.sum_()
                end = self.advance()
                if not self.is_op(end, close):
                    if end.kind == "end":
                        raise self.err("missing_close", end, close=close, open=value,
                                       at=self.ctx.pos(tok) + 1)
                    raise self.unexpected(end)
                self.leave()
                return x
            if value == "√":
                self.enter(tok)
                x = self.postfix()
                self.leave()
                return self.mk("f", "sqrt", [x], tok.start)
            if value == "oo":
                return self.mk("c", "oo")
        raise self.unexpected(tok)

    def call(self, name_tok: Token):
        name = name_tok.value
        open_tok = self.advance()
        self.enter(open_tok)
        args = []
        while True:
            if self.is_op(self.peek(), ")") and not args:
                break
            if name == "CRootOf" and not args:
                if self.rootof_free:
                    raise self.err("unexpected", name_tok, tok=name)
                self.rootof_free = True
                try:
                    args.append(self.sum_())
                finally:
                    self.rootof_free = False
            else:
                args.append(self.sum_())
            if self.is_op(self.peek(), ",", ";"):
                self.advance()
                continue
            break
        end = self.advance()
        if not self.is_op(end, ")"):
            if end.kind == "end":
                raise self.err("missing_close", end, close=")", open="(",
                               at=self.ctx.pos(open_tok) + 1)
            raise self.unexpected(end)
        self.leave()
        n = FUNCTIONS[name]
        if len(args) != n:
            raise self.err("arity", name_tok, name=name, n=n, s="" if n == 1 else "s")
        if name == "ln":
            name = "log"
        elif name == "Abs":
            name = "abs"
        return self.mk("f", name, args, name_tok.start)

    def assign_separator(self, k: int) -> bool:
        """``e``/``and`` followed by ``name =``: a separator between assignments."""
        t0, t1, t2 = self.peek(k), self.peek(k + 1), self.peek(k + 2)
        if t0.kind == "name" and t1.kind == "op" and t1.value == "=" and k == 0 and \
                self.i > 0 and t0.spaced:
            return True  # Kp = 16 Kd = 3: the next name = starts the next assignment
        return (t0.kind == "name" and t0.value in AND_WORDS and t1.kind == "name"
                and t2.kind == "op" and t2.value == "=")

    # -- names --------------------------------------------------------------------------------
    def resolve(self, tok: Token, paren_follows: bool):
        """A name token -> a symbol, a constant or a product of known names."""
        name = tok.value
        ctx = self.ctx
        if self.rootof_free:  # the variable of CRootOf's polynomial: any name
            c = CONSTANTS.get(name)
            if c is not None:
                return self.mk("c", c)
            if name in BANNED or name in FUNCTION_WORDS:
                raise self.err("forbidden_name", tok, name=show(name))
            return self.mk("s", name)
        canon = ctx.aliases.get(name)
        if canon is not None:
            return self.mk("s", canon)
        if ctx.names is not None and name in ctx.names:
            return self.mk("s", name)
        c = CONSTANTS.get(name)
        if c is not None:
            return self.mk("c", c)
        if ctx.imaginary and name in IMAGINARY:
            return self.mk("c", "I")
        if name in BANNED:
            raise self.err("forbidden_name", tok, name=show(name))
        if paren_follows and name in FUNCTION_WORDS:
            raise self.err("unknown_function", tok, name=show(name))
        if ctx.names is None:
            if not is_valid_name(name):
                raise self.err("unknown_name", tok, name=show(name), allowed="", allowed_pt="")
            return self.mk("s", name)
        cand = ctx.greek_subscript(tok)
        if cand in ctx.names:
            return self.mk("s", cand)
        if cand in ctx.aliases:
            return self.mk("s", ctx.aliases[cand])
        readings = _readings(name, ctx.pieces())
        if len(readings) > 1:
            raise self.err("ambiguous_name", tok, name=show(name), a="*".join(readings[0]),
                           b="*".join(readings[1]))
        if readings:
            return self.mk("*", [self.piece(p) for p in readings[0]])
        if paren_follows and len(name) > 1:
            raise self.err("unknown_function", tok, name=show(name))
        raise ctx.unknown_name(tok)

    def piece(self, word: str):
        ctx = self.ctx
        if word in ctx.aliases:
            return self.mk("s", ctx.aliases[word])
        if ctx.names is not None and word in ctx.names:
            return self.mk("s", word)
        if word == "pi":
            return self.mk("c", "pi")
        return self.mk("c", "I")


def _ends_factor(t: Token) -> bool:
    """A token after which a name, a number or a bracket is a juxtaposition."""
    return t.kind in ("name", "num") or (t.kind == "op" and t.value in (")", "]", "}", "oo"))


def _readings(name: str, pieces: tuple[str, ...]) -> list[list[str]]:
    """Up to two ways to read ``name`` as a product of ``pieces`` (none for a name longer
    than 64 characters)."""
    n = len(name)
    if n > 64:
        return []
    # readings[i]: up to two readings of name[i:], each (piece, next index, reading there)
    readings: list[list] = [[] for _ in range(n + 1)]
    readings[n] = [None]
    for i in range(n - 1, -1, -1):
        out = readings[i]
        for p in pieces:
            j = i + len(p)
            if name.startswith(p, i):
                for r in range(len(readings[j])):
                    out.append((p, j, r))
                    if len(out) == 2:
                        break
            if len(out) == 2:
                break

    def walk(r: int) -> list[str]:
        words, i = [], 0
        while i < n:
            p, i, r = readings[i][r]
            words.append(p)
        return words

    return [walk(r) for r in range(len(readings[0]))]
