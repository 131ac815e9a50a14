"""The unit after a number (spec key ``unit``; issue 11, "units").

A bare number is read in the unit asked (a question that names no unit ignores a unit typed
after the number); the unit asked, one of its spellings (``rad/sec``,
``rad/seg``, ``seg``) or a prefix of it (``250 ms`` for seconds) is taken off, the value
converted; a unit of another quantity (``1.658 s`` for rad/s, ``Hz``, ``rpm``) is the note
``wrong-unit``. ``%``: the expected value is a fraction, ``16.3 %`` is 0.163 and a bare number
is the fraction itself. Nothing else is taken off: an unknown word is the parser's to report.

    strip_unit(text, unit, lang) -> (rest, factor, typed unit or None, wrong unit or None)
"""

from __future__ import annotations

import re
from fractions import Fraction

__all__ = ["strip_unit", "canonical"]

#: spellings -> canonical unit
_SPELLINGS = {
    "s": "s", "sec": "s", "secs": "s", "seg": "s", "segs": "s", "second": "s", "seconds": "s",
    "segundo": "s", "segundos": "s",
    "rad/s": "rad/s", "rad/sec": "rad/s", "rad/seg": "rad/s", "rads^-1": "rad/s",
    "rad*s^-1": "rad/s", "rad·s^-1": "rad/s", "rad.s^-1": "rad/s", "rad/segundo": "rad/s",
    "rad/second": "rad/s",
    "hz": "Hz", "rpm": "rpm", "min": "min", "h": "h", "rad": "rad", "deg": "deg", "°": "deg",
    "grau": "deg", "graus": "deg", "degrees": "deg", "a": "A", "v": "V", "%": "%",
    "s^-1": "1/s", "s⁻¹": "1/s", "s-1": "1/s", "1/s": "1/s", "1/seg": "1/s", "1/sec": "1/s",
    "s^-2": "1/s^2", "s⁻²": "1/s^2", "1/s^2": "1/s^2", "1/s²": "1/s^2",
    "rad/s^2": "rad/s^2", "rad/s²": "rad/s^2", "m": "m", "m/s": "m/s", "n": "N", "w": "W",
    "ohm": "ohm", "ω": "ohm", "kg": "kg", "g": "g", "db": "dB",
}
_PREFIX = {"m": Fraction(1, 1000), "µ": Fraction(1, 10 ** 6), "μ": Fraction(1, 10 ** 6),
           "u": Fraction(1, 10 ** 6), "k": Fraction(1000), "n": Fraction(1, 10 ** 9)}

# a unit at the end: letters (with / · * ^ and a power) or %, after a digit, ')' or a space
_TAIL = re.compile(r"(?:(?<=[\d)\s.,])|(?<=\d))\s*(%|(?:(?<=\s)1\s*/\s*)?[A-Za-zµμ°Ω][A-Za-zµμ°Ω]*"
                   r"(?:\s*[/·*.]\s*[A-Za-z]+)?(?:\s*\^?\s*-?\d|²|³|⁻[¹²])?)\s*\.?\s*\Z")


def canonical(word: str) -> str | None:
    w = re.sub(r"\s+", "", word)
    if w in _SPELLINGS:
        return _SPELLINGS[w]
    return _SPELLINGS.get(w.lower())


def _with_prefix(word: str, unit: str):
    """(factor) when ``word`` is a prefixed ``unit`` (``ms`` for ``s``, ``mA`` for ``A``)."""
    w = re.sub(r"\s+", "", word)
    if len(w) > 1 and w[0] in _PREFIX:
        rest = canonical(w[1:])
        if rest is not None and rest == canonical(unit):
            return _PREFIX[w[0]]
        if w[1:] == unit:
            return _PREFIX[w[0]]
    return None


def strip_unit(text: str, unit: str | None, lang: str = "en"):
    """The number's text without its unit, the factor to the unit asked, and the wrong unit
    typed (None when it is the unit asked or there is none)."""
    m = _TAIL.search(text[:500])
    if not unit:  # the question names no unit: a unit typed after the number is harmless
        if m and text[:m.start()].strip() and (canonical(m.group(1)) is not None
                                               or _with_prefix_any(m.group(1))) \
                and m.group(1) != "%":
            return text[:m.start()], 1, None
        return text, 1, None
    if not m or not text[:m.start()].strip():
        return text, 1, None
    word = m.group(1)
    rest = text[:m.start()]
    want = canonical(unit) or unit
    if word == "%":
        return rest, (Fraction(1, 100) if want == "%" else 1), (None if want == "%" else "%")
    if re.sub(r"\s+", "", word) == re.sub(r"\s+", "", unit):
        return rest, 1, None
    got = canonical(word)
    if got is not None and got == want:
        return rest, 1, None
    factor = _with_prefix(word, unit)
    if factor is not None:
        return rest, factor, None
    if got is not None or _with_prefix_any(word):
        return rest, 1, word.strip()
    return text, 1, None


def _with_prefix_any(word: str) -> bool:
    w = re.sub(r"\s+", "", word)
    return len(w) > 1 and w[0] in _PREFIX and canonical(w[1:]) is not None
