"""How question/type/numerical reads and grades a response.

Ported from moodle/moodle:

- ``public/question/type/numerical/questiontype.php`` @f747c15c (5.1+, the only stored version
  whose ``qtype_numerical_answer_processor`` has the ``null``/blank guard that the 4.x test
  ``tests/answerprocessor_test.php`` @58299c8f asserts; the processor's logic is the one those
  4.x tests pin): ``qtype_numerical_answer_processor`` (``build_regex``, ``parse_response``,
  ``apply_units``, ``contains_thousands_seaparator``, ``is_known_unit``, ``add_unit``),
  ``qtype_numerical::is_valid_number``, ``qtype_numerical::save_question_options`` (how an
  answer and a tolerance are stored: ``apply_unit`` then PHP's float->string).
- ``question/type/numerical/question.php`` @3536435e (``qtype_numerical_question``:
  ``is_gradable_response``, ``is_complete_response``, ``get_validation_error``,
  ``get_matching_answer``, ``apply_unit_penalty``, ``grade_response``, ``summarise_response``,
  ``get_correct_response``, ``get_correct_answer``; ``qtype_numerical_answer``:
  ``get_tolerance_interval``, ``within_tolerance``). Two 4.x changes that version lacks are
  required by Moodle's 4.x ``tests/answer_test.php`` @58299c8f and are ported as those tests
  pin them: a blank tolerance is ``(float)``-cast (``test_within_tolerance_blank``) and a
  negative answer's geometric interval is ``[a*q, a/q]`` (``test_within_tolerance_geometric``).
- ``question/engine/states.php`` (``question_state::graded_state_for_fraction``: wrong below
  0.000001, right above 0.999999).

Decimal separator: the processor takes ``decsep``/``thousandssep`` from ``langconfig`` of the
language in force when the attempt starts (``start_attempt`` stores them in ``_separators``):
en ``.`` and ``,``; pt_br ``,`` and ``.`` (see ``langs``). ``apply_units`` (what grading uses) is
lax: a response containing ``.`` or several ``,`` has its commas removed; otherwise the
language's thousands separator is removed and its decimal separator and ``,`` become ``.``
(so on an *en* site ``2,5`` is 25, on a *pt_br* site ``2,5`` and ``2.5`` are both 2.5).
Whatever follows the number is a unit: ``15/2`` reads as 15 with unit ``/2``.

Cloze: a NUMERICAL field is a numerical question with no units, ``showunits`` UNITNONE,
``unitgradingtype`` 0 (so no unit penalty ever) and the default *nominal* tolerance type.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from . import php
from .langs import get_string

UNITINPUT, UNITRADIO, UNITSELECT, UNITNONE = 0, 1, 2, 3
UNITOPTIONAL, UNITGRADED = 0, 1
UNITGRADEDOUTOFMARK, UNITGRADEDOUTOFMAX = 1, 2

PHP_PRECISION = 14  # php.ini "precision", used by (string)$float and by get_tolerance_interval

GRADEDWRONG, GRADEDPARTIAL, GRADEDRIGHT, GAVEUP = "gradedwrong", "gradedpartial", "gradedright", "gaveup"


def graded_state_for_fraction(fraction: float) -> str:
    """question_state::graded_state_for_fraction (question/engine/states.php)."""
    if fraction < 0.000001:
        return GRADEDWRONG
    if fraction > 0.999999:
        return GRADEDRIGHT
    return GRADEDPARTIAL


def php_number(numberstring: str):
    """``$numberstring + 0`` for a string matched by apply_units' number regex: an int when it
    has no '.' nor exponent (and fits), else a float."""
    if re.fullmatch(r"[+-]?\d+", numberstring):
        n = int(numberstring)
        return n if -2**63 <= n < 2**63 else float(n)
    return float(numberstring)


def php_float_str(x) -> str:
    """PHP's ``(string)$float`` with ``precision=14`` (how a stored answer/tolerance looks)."""
    if isinstance(x, int):
        return str(x)
    if math.isinf(x):
        return "INF" if x > 0 else "-INF"
    if math.isnan(x):
        return "NAN"
    s = f"{x:.{PHP_PRECISION}G}"
    if "E" in s:
        mant, exp = s.split("E")
        if "." in mant:
            mant = mant.rstrip("0").rstrip(".")
        sign = exp[0]
        digits = exp[1:].lstrip("0") or "0"
        mant = mant if "." in mant else mant + ".0"
        return f"{mant}E{sign}{digits}"
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return "-0" if s == "-0" else s


def _php_str_replace_seq(subject: str, pairs) -> str:
    # PHP str_replace(array, array, subject): each pair in turn over the whole subject; an
    # empty search string is skipped.
    for search, replace in pairs:
        if search != "":
            subject = subject.replace(search, replace)
    return subject


_EXPONENT = r"(?:e|E|(?:x|\*|×)10(?:\^|\*\*))([+-]?\d+)"


class AnswerProcessor:
    """qtype_numerical_answer_processor (question/type/numerical/questiontype.php)."""

    def __init__(self, units: dict | None = None, unitsbefore: bool = False, decsep: str | None = None,
                 thousandssep: str | None = None, lang: str = "en"):
        self.units = dict(units or {})
        self.unitsbefore = bool(unitsbefore)
        self.decsep = get_string("decsep", "langconfig", lang=lang) if decsep is None else decsep
        self.thousandssep = get_string("thousandssep", "langconfig", lang=lang) if thousandssep is None else thousandssep
        self._regex = None

    def set_characters(self, decsep: str, thousandssep: str) -> None:
        self.decsep, self.thousandssep, self._regex = decsep, thousandssep, None

    def get_point(self) -> str:
        return self.decsep

    def get_separator(self) -> str:
        return self.thousandssep

    def contains_thousands_seaparator(self, value: str) -> bool:
        """(sic, Moodle's spelling) True if a '.' or ',' thousands separator is in the value."""
        if self.thousandssep not in (".", ","):
            return False
        return self.thousandssep in value

    def build_regex(self) -> re.Pattern:
        if self._regex is None:
            before = r"([+-]?[" + re.escape(self.thousandssep) + r"\d]*)"
            decimals = re.escape(self.decsep) + r"(\d*)"
            numberbit = f"{before}(?:{decimals})?(?:{_EXPONENT})?"
            pattern = f"{numberbit}$" if self.unitsbefore else f"^{numberbit}"
            self._regex = re.compile(pattern, re.ASCII)
        return self._regex

    def parse_response(self, response: str):
        """The strict parser (kept by Moodle, not used for grading): [before, decimals,
        exponent, unit], or four Nones."""
        m = self.build_regex().search(response)
        if not m:
            return [None, None, None, None]
        matched = m.group(0)
        beforepoint, decimals, exponent = (g or "" for g in m.groups())
        beforepoint = beforepoint.replace(self.thousandssep, "") if self.thousandssep else beforepoint
        if beforepoint == "" and decimals == "":
            return [None, None, None, None]
        if self.unitsbefore:
            unit = response[:len(response) - len(matched)]
        else:
            unit = response[len(matched):]
        return [beforepoint, decimals, exponent, php.trim(unit)]

    def apply_units(self, response, separateunit: str | None = None):
        """(value, unit, multiplier): the number with the unit split off, as grading reads it."""
        if response is None or php.trim(str(response)) == "":
            return (None, None, None)
        response = str(response).replace(" ", "")
        response = re.sub(_EXPONENT, r"e\1", response, flags=re.ASCII)
        if "." in response or response.count(",") > 1:
            response = response.replace(",", "")
        else:
            response = _php_str_replace_seq(response, [(self.thousandssep, ""), (self.decsep, "."), (",", ".")])
        number = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?"
        m = re.search(number + "$" if self.unitsbefore else "^" + number, response, flags=re.ASCII)
        if not m:
            return (None, None, None)
        numberstring = m.group(0)
        if self.unitsbefore:
            unit = response[:len(response) - len(numberstring)]
        else:
            unit = response[len(numberstring):]
        if separateunit is not None:
            unit = separateunit
        multiplier = 1 / self.units[unit] if self.is_known_unit(unit) else None
        return (php_number(numberstring), unit, multiplier)

    def get_default_unit(self):
        return next(iter(self.units), None)

    def add_unit(self, answer: str, unit: str | None = None) -> str:
        if unit is None:
            unit = self.get_default_unit()
        if not unit:
            return answer
        return f"{unit} {answer}" if self.unitsbefore else f"{answer} {unit}"

    def is_known_unit(self, unit) -> bool:
        return unit in self.units


def is_valid_number(x: str, lang: str = "en") -> bool:
    """qtype_numerical::is_valid_number: a number in the current language, with no unit."""
    value, unit, _ = AnswerProcessor({}, lang=lang).apply_units(x)
    return value is not None and not php.truthy(unit)


def stored_answer(answerdata: str, lang: str = "en") -> str:
    """What qtype_numerical::save_question_options keeps for an answer: '*' as is, else
    apply_unit() (no units) and PHP's float->string. None if it cannot be read."""
    if php.trim(answerdata) == "*":
        return "*"
    value, _, _ = AnswerProcessor({}, lang=lang).apply_units(answerdata)
    return None if value is None else php_float_str(value)


def stored_tolerance(tolerance, lang: str = "en") -> str:
    text = str(tolerance)
    if php.trim(text) == "":
        return ""
    value, _, _ = AnswerProcessor({}, lang=lang).apply_units(text)
    return "" if value is None else php_float_str(value)


def _php_float(x) -> float:
    if isinstance(x, (int, float)):
        return float(x)
    m = re.match(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?", str(x))
    return float(m.group(0)) if m else 0.0


@dataclass
class NumericalAnswer:
    """qtype_numerical_answer (question/type/numerical/question.php)."""

    answer: str
    fraction: float
    tolerance: float = 0.0
    feedback: str = ""
    tolerancetype: int | str = 2  # 1 relative, 2 nominal (the default, and Cloze's), 3 geometric
    id: int = 0
    unitisright: bool | None = None

    def __post_init__(self):
        self.tolerance = abs(_php_float(self.tolerance))

    def get_tolerance_interval(self) -> tuple[float, float]:
        if self.answer == "*":
            raise ValueError("Cannot work out tolerance interval for answer *.")
        epsilon = 10.0 ** -PHP_PRECISION
        answer = _php_float(self.answer)
        tolerance = abs(self.tolerance) + epsilon
        if self.tolerancetype in (1, "relative"):
            rng = abs(answer) * tolerance
            return (answer - rng, answer + rng)
        if self.tolerancetype in (2, "nominal"):
            tolerance = self.tolerance + epsilon * max(abs(self.tolerance), abs(answer), epsilon)
            return (answer - tolerance, answer + tolerance)
        if self.tolerancetype in (3, "geometric"):
            quotient = 1 + abs(tolerance)
            if answer < 0:
                return (answer * quotient, answer / quotient)
            return (answer / quotient, answer * quotient)
        raise ValueError(f"Unknown tolerance type {self.tolerancetype}")

    def within_tolerance(self, value) -> bool:
        if self.answer == "*":
            return True
        lo, hi = self.get_tolerance_interval()
        return lo <= value <= hi


@dataclass
class NumericalQuestion:
    """qtype_numerical_question (question/type/numerical/question.php); answers in order."""

    answers: list[NumericalAnswer]
    unitdisplay: int = UNITNONE
    unitgradingtype: int = 0
    unitpenalty: float = 1.0
    ap: AnswerProcessor = field(default_factory=AnswerProcessor)
    defaultmark: float = 1.0

    def has_separate_unit_field(self) -> bool:
        return self.unitdisplay in (UNITRADIO, UNITSELECT)

    def is_gradable_response(self, response: dict) -> bool:
        a = response.get("answer")
        return "answer" in response and (php.truthy(a) or a == "0" or a == 0)

    def is_complete_response(self, response: dict) -> bool:
        if not self.is_gradable_response(response):
            return False
        value, unit, _ = self.ap.apply_units(response["answer"])
        if value is None:
            return False
        if self.unitdisplay != UNITINPUT and php.truthy(unit):
            return False
        if self.has_separate_unit_field() and not php.truthy(response.get("unit")):
            return False
        if self.ap.contains_thousands_seaparator(str(response["answer"])):
            return False
        return True

    def get_validation_error(self, response: dict) -> str:
        """'' or the qtype_numerical string key Moodle shows."""
        if not self.is_gradable_response(response):
            return "pleaseenterananswer"
        value, unit, _ = self.ap.apply_units(response["answer"])
        if value is None:
            return "invalidnumber"
        if self.unitdisplay != UNITINPUT and php.truthy(unit):
            return "invalidnumbernounit"
        if self.has_separate_unit_field() and not php.truthy(response.get("unit")):
            return "unitnotselected"
        if self.ap.contains_thousands_seaparator(str(response["answer"])):
            return "pleaseenteranswerwithoutthousandssep"
        return ""

    def get_matching_answer(self, value, multiplier):
        if value is None or value == "":
            return None
        scaled = value * multiplier if multiplier is not None else value
        for answer in self.answers:
            if answer.within_tolerance(scaled):
                answer.unitisright = multiplier is not None
                return answer
            if answer.within_tolerance(value):
                answer.unitisright = False
                return answer
        return None

    def get_correct_answer(self):
        for answer in self.answers:
            if graded_state_for_fraction(answer.fraction) == GRADEDRIGHT:
                return answer
        return None

    def apply_unit_penalty(self, fraction: float, unitisright: bool) -> float:
        if unitisright:
            return fraction
        if self.unitgradingtype == UNITGRADEDOUTOFMARK:
            fraction -= self.unitpenalty * fraction
        elif self.unitgradingtype == UNITGRADEDOUTOFMAX:
            fraction -= self.unitpenalty
        return max(fraction, 0)

    def grade_response(self, response: dict) -> tuple[float, str]:
        selectedunit = response.get("unit") if self.has_separate_unit_field() else None
        value, _, multiplier = self.ap.apply_units(response.get("answer"), selectedunit)
        answer = self.get_matching_answer(value, multiplier)
        if not answer:
            return (0, GRADEDWRONG)
        fraction = self.apply_unit_penalty(answer.fraction, answer.unitisright)
        return (fraction, graded_state_for_fraction(fraction))

    def summarise_response(self, response: dict):
        resp = response.get("answer")
        if self.has_separate_unit_field() and php.truthy(response.get("unit")):
            resp = self.ap.add_unit(resp, response["unit"])
        return resp

    def get_correct_response(self) -> dict:
        answer = self.get_correct_answer()
        if not answer:
            return {}
        out = {"answer": answer.answer.replace(".", self.ap.get_point())}
        if self.has_separate_unit_field():
            out["unit"] = self.ap.get_default_unit()
        elif self.unitdisplay == UNITINPUT:
            out["answer"] = self.ap.add_unit(answer.answer)
        return out


def cloze_numerical(answers: list[tuple[str, float, object]], lang: str = "en", defaultmark: float = 1.0,
                    feedback: list[str] | None = None) -> NumericalQuestion:
    """The numerical question Moodle saves for a Cloze NUMERICAL field: (answer text, fraction,
    tolerance) per alternative, stored as save_question_options stores them (blank answers
    skipped), graded with the separators of ``lang``."""
    out = []
    for i, (text, fraction, tolerance) in enumerate(answers):
        fb = (feedback or [""] * len(answers))[i]
        if php.trim(str(text)) == "" and float(fraction) == 0 and php.trim(fb) == "":
            continue
        stored = stored_answer(str(text), lang)
        out.append(NumericalAnswer(answer="" if stored is None else stored, fraction=float(fraction),
                                   tolerance=stored_tolerance(tolerance, lang), feedback=fb, id=i + 1))
    return NumericalQuestion(answers=out, unitdisplay=UNITNONE, unitgradingtype=0, unitpenalty=1.0,
                             ap=AnswerProcessor({}, lang=lang), defaultmark=defaultmark)


__all__ = ["AnswerProcessor", "NumericalAnswer", "NumericalQuestion", "is_valid_number", "stored_answer",
           "stored_tolerance", "cloze_numerical", "graded_state_for_fraction", "php_float_str",
           "UNITINPUT", "UNITRADIO", "UNITSELECT", "UNITNONE", "UNITOPTIONAL", "UNITGRADED",
           "UNITGRADEDOUTOFMARK", "UNITGRADEDOUTOFMAX", "GRADEDWRONG", "GRADEDPARTIAL", "GRADEDRIGHT", "GAVEUP"]
