"""Stage 2, tokens: a strict regular-expression tokenizer over the normalized text.

ASCII digits and letters, Greek letters and a fixed set of operators; anything else is refused
with a message naming it. The length of the token stream, the bracket depth and the size of
number literals are checked here, before any tree exists. Numbers become exact ``Fraction``
values from their digit strings (``7.5`` -> ``15/2``; ``7,5`` too under Portuguese).

After tokenizing, a parse applies a tuple of small token steps (:data:`EXPRESSION`,
:data:`LINES`, :data:`LIST`), each a function from tokens to tokens, in order.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Callable, NamedTuple

from grader.parse.errors import error, show
from grader.parse.limits import Limits
from grader.parse.vocabulary import GREEK

__all__ = ["Token", "OPEN_CLOSE", "is_op", "tokenize", "token_text", "drop_newlines",
           "refuse_empty", "strip_outer", "EXPRESSION", "LINES", "LIST"]


class Token(NamedTuple):
    """One token. ``kind`` is ``"num"`` (``value``: a Fraction), ``"name"`` (the name, a
    leading Greek letter spelled out), ``"op"`` (the normalized operator), ``"nl"`` or
    ``"end"``; ``start``/``end`` index the normalized text; ``spaced``: white space came
    before it."""

    kind: str
    value: object
    start: int
    end: int
    spaced: bool


_new_token = tuple.__new__  # Token(...) without the Python-level __new__: the tokenizer's hot path

_GREEK_CLASS = "".join(sorted(GREEK))
_OPS = (r"\*\*|\+/-|<=|>=|!=|==|=<|=>|<>|&&|\|\|"
        r"|[-+*/^()\[\]{},;:=<>|&%\\±√∞∈∪∩∧∨∅ℝ∖]")
_TOKEN_TEMPLATE = (r"(?P<ws>[ \t\f\v]+)|(?P<nl>\r\n|\r|\n)|(?P<num>NUMBER)"
                   r"|(?P<name>[A-Za-z" + _GREEK_CLASS + r"][A-Za-z0-9_]*)"
                   r"|(?P<op>" + _OPS + r")|(?P<bad>.)")
_NUM_EN = r"(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_NUM_PT = r"(?:[0-9]+(?:[.,][0-9]+)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_TOKEN_RE = {
    "en": re.compile(_TOKEN_TEMPLATE.replace("NUMBER", _NUM_EN), re.S),
    "pt": re.compile(_TOKEN_TEMPLATE.replace("NUMBER", _NUM_PT), re.S),
}
_NUM_PARTS = re.compile(r"([0-9]*)(?:[.,]([0-9]+))?(?:[eE]([+-]?[0-9]+))?\Z")
_OPMAP = {
    "**": "^", "+/-": "±", "==": "=", "=<": "<=", "=>": ">=", "<>": "!=", "&&": "&", "||": "|",
    "∪": "U", "∩": "&", "∧": "&", "∨": "|", "∖": "\\", "∈": "in", "∞": "oo", "∅": "empty",
    "ℝ": "reals",
}
def is_op(tok: Token, *values) -> bool:
    """Whether ``tok`` is one of the operators ``values``."""
    return tok.kind == "op" and tok.value in values


#: Opening brackets -> their closing ones.
OPEN_CLOSE = {"(": ")", "[": "]", "{": "}"}


def tokenize(text: str, lang: str, limits: Limits,
             pos: Callable[[int], int | None] = lambda i: i) -> list[Token]:
    """Tokens of the normalized text, ending with an ``end`` token; ``pos`` maps its indices
    to the original text (for error positions)."""
    toks: list[Token] = []
    spaced = False
    depth = 0
    max_tokens = limits.max_tokens
    for m in _TOKEN_RE[lang].finditer(text):
        kind = m.lastgroup
        if kind == "ws":
            spaced = True
            continue
        start, end = m.span()
        raw = m.group()
        if kind == "num":
            value = _number(raw, pos(start), limits)
            if lang == "pt" and "," in raw and text.startswith(",", end) \
                    and end + 1 < len(text) and text[end + 1].isdigit():
                j = end + 1
                while j < len(text) and (text[j].isdigit() or text[j] == ","):
                    j += 1
                raise error("pt_commas", pos(start), text=show(text[start:j]))
        elif kind == "name":
            value = _name(raw, pos(start))
        elif kind == "op":
            value = _OPMAP.get(raw, raw)
            if value in ("(", "{"):
                depth += 1
                if depth > limits.max_depth:
                    raise error("too_deep", pos(start), max=limits.max_depth)
            elif value in (")", "}"):
                depth -= 1
        elif kind == "nl":
            value = "\n"
        else:
            _bad_char(raw, pos(start))
        toks.append(_new_token(Token, (kind, value, start, end, spaced)))
        spaced = False
        if len(toks) > max_tokens:
            raise error("too_many_tokens", None, max=max_tokens)
    toks.append(Token("end", None, len(text), len(text), spaced))
    return toks


def _bad_char(ch: str, pos: int):
    if ch in "'\"`":
        raise error("quote", pos)
    if ch == "!":
        raise error("factorial", pos)
    if ch == ".":
        raise error("dot", pos)
    if ch == "_":
        raise error("underscore_start", pos)
    shown = ch if ch.isprintable() and not ch.isspace() else f"U+{ord(ch):04X}"
    raise error("bad_char", pos, ch=shown)


def _number(raw: str, pos: int, limits: Limits) -> Fraction:
    if raw.isdigit():  # the common case: a plain integer
        if len(raw.lstrip("0")) > limits.max_literal_digits:
            raise error("literal_too_large", pos, text=show(raw), max=limits.max_literal_digits)
        return Fraction(int(raw))
    m = _NUM_PARTS.match(raw)
    int_part, frac, exp = m.group(1), m.group(2) or "", m.group(3)
    digits = (int_part + frac).lstrip("0")
    if len(digits) > limits.max_literal_digits:
        raise error("literal_too_large", pos, text=show(raw), max=limits.max_literal_digits)
    e = 0
    if exp is not None:
        if len(exp.lstrip("+-").lstrip("0")) > 6 or abs(int(exp)) > limits.max_literal_exponent:
            raise error("literal_exp_too_large", pos, text=show(raw),
                        max=limits.max_literal_exponent)
        e = int(exp)
    mantissa = int(digits) if digits else 0
    scale = e - len(frac)
    if scale >= 0:
        return Fraction(mantissa * 10 ** scale)
    return Fraction(mantissa, 10 ** -scale)


def _name(raw: str, pos: int) -> str:
    if "__" in raw:
        raise error("dunder", pos, name=show(raw))
    if raw.endswith("_"):
        raise error("trailing_underscore", pos, name=show(raw))
    first = raw[0]
    if first in GREEK:
        return GREEK[first] + raw[1:]
    return raw


def token_text(tok: Token) -> str:
    """A token as a message quotes it."""
    if tok.kind == "num":
        value = tok.value
        return show(str(value) if value.denominator == 1 else f"{float(value):g}")
    if tok.kind == "nl":
        return "line break"
    if tok.kind == "end":
        return "end"
    return show(str(tok.value))


# --------------------------------------------------------------------------------------------
# token steps: each takes the tokens and returns the tokens the next step reads


def drop_newlines(toks: list[Token]) -> list[Token]:
    """Line breaks as mere white space (one expression may span lines)."""
    out = []
    pending = False
    for t in toks:
        if t.kind == "nl":
            pending = True
            continue
        if pending:
            t = t._replace(spaced=True)
            pending = False
        out.append(t)
    return out


def refuse_empty(toks: list[Token]) -> list[Token]:
    """Nothing but line breaks: the ``empty`` error."""
    if all(t.kind in ("nl", "end") for t in toks):
        raise error("empty_answer")
    return toks


def strip_outer(toks: list[Token]) -> list[Token]:
    """Drop brackets around a whole list, ``[1, 2]``, ``{1, 2}`` or ``(1, 2)`` (round ones
    only when a separator shows that they hold a list)."""
    body = [t for t in toks if t.kind != "nl"]
    if len(body) < 3 or body[0].kind != "op" or body[0].value not in OPEN_CLOSE:
        return toks
    open_, close = body[0].value, OPEN_CLOSE[body[0].value]
    depth = 0
    has_sep = False
    for k, t in enumerate(body[:-1]):
        if t.kind == "op":
            if t.value in OPEN_CLOSE:
                depth += 1
            elif t.value in (")", "]", "}"):
                depth -= 1
                if depth == 0 and k < len(body) - 2:
                    return toks  # the first bracket closes before the end
            elif depth == 1 and t.value in (",", ";"):
                has_sep = True
    last = body[-2]
    if not (last.kind == "op" and last.value == close):
        return toks
    if open_ == "(" and not has_sep:
        return toks
    first_i = toks.index(body[0])
    last_i = toks.index(last)
    return toks[first_i + 1:last_i] + toks[last_i + 1:]


#: One expression (line breaks are spaces).
EXPRESSION = (drop_newlines, refuse_empty)
#: Assignments and tables (line breaks separate).
LINES = (refuse_empty,)
#: A list (line breaks separate; brackets around the whole list are dropped).
LIST = (refuse_empty, strip_outer)
