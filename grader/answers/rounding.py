"""How a student's number is compared with the expected one (issue 11, "rounding").

Every numeric answer has a precision: ``precision`` significant figures (3 by default). A
value equal to the exact one is right whatever its digits (``0.25`` for 1/4, ``7.5`` for 15/2).
An exact form (no decimal typed: ``1296``, ``15/2``, ``sqrt(11)/2``) is compared exactly when
the expected value is exact too: ``1297`` is a wrong 1296. A decimal is right when it shows at
least the precision asked and lies within the larger of half a unit of its last digit and the
relative tolerance ``rtol`` of the expected value (``1.66`` and ``1.658`` for 1.6583, ``7.503``
for 7.5; not ``7.52``); with fewer digits, and within half a unit of its last one, it is
"too few digits" (``1.7``), never a bare wrong. A complex number: the same for each part.

    shown_digits(text, lang) -> int | None    # significant figures of the decimals typed
    digits_of_value(expr) -> int | None       # the same guessed from an exact value
    match(...) -> "exact" | "close" | "few" | None
"""

from __future__ import annotations

import math
import re

import sympy as sp

from grader.answers.functions import exact_zero
from grader.spec import DEFAULT_PRECISION

__all__ = ["shown_digits", "digits_of_value", "match", "precision_of", "half_unit",
           "typed_exactly"]

_LITERAL = {
    "en": re.compile(r"(?<![A-Za-z_0-9.])(\d*)(?:\.(\d+))?(?:[eE]([+-]?\d+))?"),
    "pt": re.compile(r"(?<![A-Za-z_0-9.,])(\d*)(?:[.,](\d+))?(?:[eE]([+-]?\d+))?"),
}


def shown_digits(text: str, lang: str = "en") -> int | None:
    """The significant figures of the decimals in ``text`` (the most of any), or None when
    it has no decimal (an exact form: an integer, a fraction, a radical). ``1.30e3`` has 3,
    ``0.091`` has 2, ``16,30`` (pt) has 4."""
    best = None
    for m in _LITERAL["pt" if lang == "pt" else "en"].finditer(text[:2000]):
        whole, frac, exp = m.group(1), m.group(2), m.group(3)
        if frac is None and exp is None:
            continue
        if not whole and frac is None:
            continue
        mantissa = (whole + (frac or "")).lstrip("0")
        n = max(1, len(mantissa))
        best = n if best is None else max(best, n)
    return best


def _decimal_digits(q) -> int | None:
    """Significant figures of a rational with a terminating decimal expansion, else None."""
    if not q.is_Rational:
        return None
    if q.is_Integer:
        return None
    den = int(q.q)
    while den % 2 == 0:
        den //= 2
    while den % 5 == 0:
        den //= 5
    if den != 1:
        return None
    k = 0
    while (q * 10 ** k).q != 1:
        k += 1
    return max(1, len(str(abs(int(q * 10 ** k))).rstrip("0")))


def digits_of_value(expr) -> int | None:
    """The decimals of an exact value whose text is not known (a list item, an assignment):
    a terminating decimal that is not an integer (``361/100`` -> 3), else None (an exact
    form)."""
    try:
        re_, im_ = expr.as_real_imag()
    except Exception:  # noqa: BLE001 - not a plain number
        return None
    parts = [_decimal_digits(x) for x in (re_, im_) if x != 0]
    parts = [d for d in parts if d is not None]
    return max(parts) if parts else None


def typed_exactly(expr) -> bool:
    """No number of ``expr`` looks like a decimal (a terminating non-integer, a Float): an
    exact form such as ``1/(s^2 + 1297)``, compared exactly when the expected value is exact."""
    if expr.has(sp.Float):
        return False
    return all(_decimal_digits(q) is None for q in expr.atoms(sp.Rational))


def precision_of(p) -> int:
    return p.precision if p.precision is not None else DEFAULT_PRECISION


def half_unit(x: float, digits: int) -> float:
    """Half a unit of the last of ``digits`` significant figures of ``x``."""
    size = abs(x)
    if size == 0 or not math.isfinite(size):
        return 0.0
    return 0.5 * 10.0 ** (math.floor(math.log10(size)) - digits + 1)


def match(a_expr, a_z, a_digits, b_expr, b_z, b_digits, p) -> str | None:
    """The student's value ``a`` against the expected ``b`` (both finite): "exact", "close",
    "few" or None. ``*_digits``: significant figures shown (None: an exact form)."""
    if a_expr == b_expr:
        return "exact"
    if a_digits is None and b_digits is None:
        return "exact" if _exactly(a_expr, b_expr) else None
    if _exactly(a_expr, b_expr):
        return "exact"
    scale = abs(b_z)
    rel = max(p.atol, p.rtol * scale)
    if p.precision is not None:  # a stated precision: half a unit of its last figure
        rel = max(rel, half_unit(scale, p.precision) if a_digits is None else 0.0)
    if a_digits is None:  # an exact form against a decimal key
        return "close" if abs(a_z - b_z) <= rel else None
    if abs(a_z - b_z) <= p.atol or ("rtol" in p.spec and abs(a_z - b_z) <= rel):
        return "close"  # within the spec's own tolerance, whatever the digits shown
    for x, y in ((a_z.real, b_z.real), (a_z.imag, b_z.imag)):
        if x == y or abs(x - y) <= rel:
            continue
        half = half_unit(x, a_digits)
        if abs(x - y) > half * (1 + 1e-9):
            return None
        if abs(x - y) >= half * (1 - 1e-9) and not abs(x) > abs(y):
            return None  # a tie is rounded away from zero (13.75 -> 13.8, 0.25 -> 0.3)
    return "few" if a_digits < precision_of(p) else "close"


def _exactly(a, b) -> bool:
    try:
        return bool(exact_zero(sp.expand(a - b)) if (a - b).free_symbols == set() else False)
    except Exception:  # noqa: BLE001 - SymPy could not decide: not the same
        return False
