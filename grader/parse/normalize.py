"""Stage 1, normalization: the text a student pasted -> the text the tokenizer reads.

NUL, bidi and control characters are refused; superscripts become powers (``s²`` ->
``s^(2)``), subscripts become ``_`` (``K₁`` -> ``K_1``); pasted symbols are mapped (``−`` ``·``
``×`` ``÷`` ``≤`` ``≥`` ``≠`` ...); the rest goes through NFKC (full-width forms, non-breaking
spaces). Every character of the result remembers where it came from, for error positions.
"""

from __future__ import annotations

import re
import unicodedata

from grader.parse.errors import error
from grader.parse.vocabulary import GREEK

__all__ = ["normalize"]

_BIDI = frozenset("\u061c\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069")
_ASCII_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")

_SUPERSCRIPTS = {
    "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8",
    "⁹": "9", "⁺": "+", "⁻": "-", "⁽": "(", "⁾": ")", "ⁿ": "n", "ⁱ": "i", "ˢ": "s", "ᵗ": "t",
    "ˣ": "x", "ᵏ": "k", "ᵀ": "T", "ᴷ": "K",
}
_SUBSCRIPTS = {
    "₀": "0", "₁": "1", "₂": "2", "₃": "3", "₄": "4", "₅": "5", "₆": "6", "₇": "7", "₈": "8",
    "₉": "9", "ₐ": "a", "ₑ": "e", "ₒ": "o", "ₓ": "x", "ₕ": "h", "ₖ": "k", "ₗ": "l", "ₘ": "m",
    "ₙ": "n", "ₚ": "p", "ₛ": "s", "ₜ": "t", "ᵢ": "i", "ⱼ": "j", "ᵣ": "r", "ᵤ": "u", "ᵥ": "v",
}
_CHARMAP = {
    # minus signs and dashes
    "\u2212": "-", "\u2010": "-", "\u2011": "-", "\u2012": "-", "\u2013": "-", "\u2014": "-",
    "\ufe63": "-", "\uff0d": "-",
    # multiplication and division
    "\u00b7": "*", "\u00d7": "*", "\u22c5": "*", "\u2219": "*", "\u2022": "*", "\u2217": "*",
    "\u00f7": "/", "\u2215": "/",
    # comparisons
    "\u2264": "<=", "\u2265": ">=", "\u2260": "!=", "\u2a7d": "<=", "\u2a7e": ">=",
    # spaces and invisible characters
    "\u00a0": " ", "\u2009": " ", "\u200a": " ", "\u202f": " ", "\u2007": " ", "\u3000": " ",
    "\u200b": "", "\u200c": "", "\u200d": "", "\u2060": "", "\ufeff": "", "\u00ad": "",
    # Greek capitals that look like Latin letters
    "Α": "A", "Β": "B", "Ε": "E", "Ζ": "Z", "Η": "H", "Ι": "I", "Κ": "K", "Μ": "M",
    "Ν": "N", "Ο": "O", "Ρ": "P", "Τ": "T", "Υ": "Y", "Χ": "X",
    # kept as they are (NFKC would change ℝ into R)
    "ℝ": "ℝ", "∞": "∞", "√": "√", "±": "±", "∓": "±",
    # quotes are refused by the tokenizer with a clear message
    "\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"',
}


def normalize(text: str) -> tuple[str, list[int] | None]:
    """The text the tokenizer reads, and a map from its indices to the original ones."""
    if text.isascii():
        m = _ASCII_CONTROL.search(text)
        if m:
            _raise_control(m.group(), m.start())
        return text, None
    out: list[str] = []
    pmap: list[int] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch < "\x80":
            if ch < " " and ch not in "\t\n\r" or ch == "\x7f":
                _raise_control(ch, i)
            out.append(ch)
            pmap.append(i)
            i += 1
            continue
        if ch in _BIDI:
            raise error("bidi", i, code=f"{ord(ch):04X}")
        for table, prefix, suffix in ((_SUPERSCRIPTS, "^(", ")"), (_SUBSCRIPTS, "_", "")):
            if ch in table:
                j = i
                while j < n and text[j] in table:
                    j += 1
                rep = prefix + "".join(table[c] for c in text[i:j]) + suffix
                out.append(rep)
                pmap.extend([i] * len(rep))
                i = j
                break
        else:
            rep = _CHARMAP.get(ch)
            if rep is None:
                if ch in GREEK:
                    rep = ch
                else:
                    cat = unicodedata.category(ch)
                    if cat == "Cc" or cat == "Cs":
                        _raise_control(ch, i)
                    if cat == "Cf":
                        rep = ""
                    else:
                        rep = unicodedata.normalize("NFKC", ch)
                        if "\u2044" in rep:  # vulgar fractions such as ½
                            raise error("vulgar_fraction", i, ch=ch)
                        rep = "".join(_CHARMAP.get(c, c) for c in rep)
            out.append(rep)
            pmap.extend([i] * len(rep))
            i += 1
    return "".join(out), pmap


def _raise_control(ch: str, pos: int):
    if ch == "\x00":
        raise error("nul", pos)
    raise error("control", pos, code=f"{ord(ch):04X}")
