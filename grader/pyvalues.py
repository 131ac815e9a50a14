"""Python values as answer text: what a value left in a notebook (or a key's JSON value) reads
as, before an answer type reads the text like any other answer.

    text_of(value, lang, rows=False) -> str

Strings are taken as typed. Numbers (int, float, Fraction, complex, numpy scalars) are written
out exactly as Python holds them; ``True``/``False`` are yes/no; dicts are assignments
(``K_P = 9, K_D = 2``); a list of lists is a table (one row per line, a lone value a row of
one; ``rows=True``: every sequence is a table); other sequences are lists; SymPy objects are
written in the grader's notation; a python-control transfer function (``num``/``den``) as a
ratio of polynomials in s. Lists are separated by ``;`` in Portuguese (the comma is the decimal
comma there). Nothing is evaluated, and every text is bounded by ``MAX_TEXT``.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Mapping

from grader import messages as M

__all__ = ["text_of", "scalar", "separator", "MAX_TEXT"]

MAX_TEXT = 4000  # characters of an answer turned into text (the parser's own limit is lower)


def separator(lang: str) -> str:
    return "; " if M.norm_lang(lang) == "pt" else ", "


def scalar(x):
    """numpy scalars and 0-d arrays as Python numbers (no numpy import needed)."""
    item = getattr(x, "item", None)
    if item is not None and type(x).__module__.startswith("numpy"):
        try:
            return item()
        except (TypeError, ValueError):
            return x
    return x


def _number_text(x) -> str:
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        if x.bit_length() > 3 * MAX_TEXT:
            return "9" * (MAX_TEXT + 1)  # far too long: the parser says so
        return str(x)
    if isinstance(x, float):
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "oo" if x > 0 else "-oo"
        return repr(x)
    if isinstance(x, Fraction):
        return f"{x.numerator}/{x.denominator}" if x.denominator != 1 else str(x.numerator)
    if isinstance(x, complex):
        re_, im = x.real, x.imag
        sign = "-" if im < 0 or (im == 0 and math.copysign(1, im) < 0) else "+"
        return f"{_number_text(re_)} {sign} {_number_text(abs(im))}j"
    raise TypeError


def _poly_text(coeffs, var: str = "s") -> str:
    coeffs = [scalar(c) for c in coeffs]
    n = len(coeffs) - 1
    terms = []
    for i, c in enumerate(coeffs):
        power = n - i
        ct = _number_text(c)
        if ct in ("0", "0.0", "-0.0"):
            continue
        mono = "" if power == 0 else (var if power == 1 else f"{var}^{power}")
        terms.append(f"({ct})" + (f"*{mono}" if mono else ""))
    return " + ".join(terms) or "0"


def _sympy_text(value, lang: str) -> str | None:
    """SymPy objects the student built: sets and polynomials in the grader's notation; the
    rest through ``str`` (SymPy prints ``**``, ``sqrt``, ``I``, ``oo``, which the parser reads)."""
    name = type(value).__name__
    if name == "Interval":
        lo = "(" if value.left_open or value.start.is_infinite else "["
        hi = ")" if value.right_open or value.end.is_infinite else "]"
        return f"{lo}{value.start}, {value.end}{hi}" if M.norm_lang(lang) == "en" else f"{lo}{value.start}; {value.end}{hi}"
    if name == "Union":
        return " U ".join(_sympy_text(a, lang) or str(a) for a in value.args)
    if name == "FiniteSet":
        return "{" + separator(lang).join(str(a) for a in value.args) + "}"
    if name == "EmptySet":
        return "{}"
    if name == "Reals":
        return "R"
    if name == "Poly":
        return str(value.as_expr())
    if name in ("MutableDenseMatrix", "ImmutableDenseMatrix", "Matrix"):
        return "\n".join(separator(lang).join(str(x) for x in value.row(i)) for i in range(value.rows))
    return None


def _is_row(x) -> bool:
    return isinstance(scalar(x), (list, tuple)) or type(x).__name__ == "ndarray"


def text_of(value: Any, lang: str = "en", rows: bool = False) -> str:
    """The text the grader reads for ``value`` (see the module's docstring)."""
    lang = M.norm_lang(lang)
    value = scalar(value)
    if value is None:
        return ""
    if isinstance(value, str):
        return value[: MAX_TEXT + 1]
    if isinstance(value, bool):
        return M.text("yes" if value else "no", lang)
    try:
        return _number_text(value)
    except TypeError:
        pass
    if type(value).__module__.startswith("sympy"):
        text = _sympy_text(value, lang)
        return (text if text is not None else str(value))[: MAX_TEXT + 1]
    if isinstance(value, Mapping):
        return separator(lang).join(f"{k} = {text_of(v, lang)}" for k, v in list(value.items())[:500])[: MAX_TEXT + 1]
    num, den = getattr(value, "num", None), getattr(value, "den", None)
    if num is not None and den is not None:  # python-control TransferFunction (SISO)
        try:
            return f"({_poly_text(list(num[0][0]))})/({_poly_text(list(den[0][0]))})"
        except (TypeError, IndexError, KeyError):
            pass
    if isinstance(value, (list, tuple, set, frozenset)) or type(value).__name__ == "ndarray":
        items = list(value)[:1000] if not isinstance(value, (set, frozenset)) else sorted(value, key=repr)[:1000]
        if items and (rows or any(_is_row(r) for r in items)):
            table = (r if _is_row(r) else [r] for r in items)
            return "\n".join(separator(lang).join(text_of(x, lang) for x in row) for row in table)[: MAX_TEXT + 1]
        return separator(lang).join(text_of(x, lang) for x in items)[: MAX_TEXT + 1]
    return str(value)[: MAX_TEXT + 1]
