"""Cloze (qtype_multianswer): how Moodle reads the ``{N:TYPE:...}`` fields of a question text,
what makes it refuse a question, and how it grades and summarises a response.

Ported from moodle/moodle ``public/question/type/multianswer/questiontype.php`` @b1b5f263
(the ``ANSWER_*`` / ``NUMBER_REGEX`` / ``NUMERICAL_ALTERNATIVE_REGEX`` definitions,
``qtype_multianswer_initialise_multichoice_subquestion``, ``qtype_multianswer_extract_question``,
``qtype_multianswer_validate_question``, ``qtype_multianswer::initialise_question_instance``) and
``question/type/multianswer/question.php`` @0a32dca4 (``qtype_multianswer_question``:
``grade_response``, ``combine_states``, ``summarise_response``, ``get_num_parts_right``). The
4.4+/4.5 test ``question/type/multianswer/tests/question_type_test.php`` @4929d6c3 pins the
parts that changed in 4.x (the _S/_VS/_HS shuffled variants, a ``,`` decimal in ``%P%``); the
validation is the one ``question/format/xml/format.php`` (``import_multianswer``) runs on import.

What a field is (``ANSWER_REGEX``): ``{`` weight (digits, may be empty -> 1) ``:`` TYPE ``:``
alternatives ``}``. TYPE, with its aliases (case matters):

==========================  ======================  ===================================
NUMERICAL, NM               numerical
SHORTANSWER, SA, MW         shortanswer, any case
SHORTANSWER_C, SAC, MWC     shortanswer, case must match
MULTICHOICE, MC             multichoice, dropdown, in order
MULTICHOICE_S, MCS          dropdown, shuffled
MULTICHOICE_V, MCV          vertical radio buttons;   _VS, MCVS shuffled
MULTICHOICE_H, MCH          horizontal radio buttons; _HS, MCHS shuffled
MULTIRESPONSE, MR           checkboxes, vertical (_H/MRH horizontal, _S/MRS and _HS/MRHS shuffled)
==========================  ======================  ===================================

An alternative is ``[=|%P%]answer[#feedback]`` separated by ``~``: ``=`` is 100 %, ``%P%`` is P %
(P an integer or decimal with ``.`` or ``,``, may be negative), none is 0 %. An answer is the
shortest text up to a ``~``, ``#`` or ``}`` (or the end) not preceded by a backslash — and a
``#`` preceded by ``&`` or ``&amp;`` does not end it either (so ``&#123;`` survives); a feedback
runs up to a ``~`` or ``}`` not preceded by a backslash. Then, for answers that are not numbers
of a NUMERICAL field and for all feedback: ``html_entity_decode(ENT_QUOTES)``, then ``\\}`` ->
``}``, then ``\\#`` -> ``#``. **No other backslash is removed**: ``\\/``, ``\\~``, ``\\=``,
``\\\\`` stay as typed. A NUMERICAL alternative whose answer reads
``-?(digits[.,]?digits*|[.,]digits)([eE][-+]?digits)?`` optionally followed by ``:`` and a
number is a number with that absolute tolerance (its sign dropped), else it is kept as text and
validation refuses it unless it is ``*``.

Refusals (``validate_question``): no field at all; a field whose answers are all blank; a
MULTICHOICE with fewer than two non-blank answers; a NUMERICAL answer that is neither a number
Moodle reads without a unit (in the importing user's language) nor ``*``; no answer with
fraction exactly 1 (for MULTIRESPONSE: none above 0).
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field

from . import php
from .langs import get_string
from .multichoice import LAYOUT_DROPDOWN, LAYOUT_HORIZONTAL, LAYOUT_VERTICAL, Choice, MultichoiceSingleQuestion
from .numerical import GAVEUP, GRADEDPARTIAL, GRADEDRIGHT, GRADEDWRONG, cloze_numerical, is_valid_number
from .shortanswer import cloze_shortanswer

# ---------------------------------------------------------------- the regular expressions
ANSWER_ALTERNATIVE_FRACTION_REGEX = r"=|%(-?[0-9]+(?:[.,][0-9]*)?)%"
# Moodle's lookbehind (?<!\\|&|&amp;) has branches of different widths, which Python's re does
# not accept in one lookbehind; three negative lookbehinds in a row mean the same.
ANSWER_ALTERNATIVE_ANSWER_REGEX = r".+?(?<!\\)(?<!&)(?<!&amp;)(?=[~#}]|$)"
ANSWER_ALTERNATIVE_FEEDBACK_REGEX = r".*?(?<!\\)(?=[~}]|$)"
ANSWER_ALTERNATIVE_REGEX = ("(" + ANSWER_ALTERNATIVE_FRACTION_REGEX + ")?"
                            + "(" + ANSWER_ALTERNATIVE_ANSWER_REGEX + ")"
                            + "(#(" + ANSWER_ALTERNATIVE_FEEDBACK_REGEX + "))?")
ALT_FRACTION, ALT_PERCENTILE, ALT_ANSWER, ALT_FEEDBACK = 1, 2, 3, 5

NUMBER_REGEX = r"-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)"
NUMERICAL_ALTERNATIVE_REGEX = "^(" + NUMBER_REGEX + ")(:" + NUMBER_REGEX + ")?$"
NUMERICAL_CORRECT_ANSWER, NUMERICAL_ABS_ERROR_MARGIN = 1, 6

ANSWER_TYPE_DEF_REGEX = ("(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_V|MCV)|(MULTICHOICE_H|MCH)|"
                         "(SHORTANSWER|SA|MW)|(SHORTANSWER_C|SAC|MWC)|"
                         "(MULTICHOICE_S|MCS)|(MULTICHOICE_VS|MCVS)|(MULTICHOICE_HS|MCHS)|"
                         "(MULTIRESPONSE|MR)|(MULTIRESPONSE_H|MRH)|(MULTIRESPONSE_S|MRS)|(MULTIRESPONSE_HS|MRHS)")
ANSWER_START_REGEX = r"\{([0-9]*):(" + ANSWER_TYPE_DEF_REGEX + "):"
ANSWER_REGEX = (ANSWER_START_REGEX + "(" + ANSWER_ALTERNATIVE_REGEX + "(~" + ANSWER_ALTERNATIVE_REGEX + ")*)\\}")

# group numbers of ANSWER_REGEX
NORM, TYPE_TOKEN = 1, 2
(T_NUMERICAL, T_MULTICHOICE, T_MC_REGULAR, T_MC_HORIZONTAL, T_SHORTANSWER, T_SHORTANSWER_C,
 T_MC_SHUFFLED, T_MC_REGULAR_SHUFFLED, T_MC_HORIZONTAL_SHUFFLED, T_MULTIRESPONSE,
 T_MULTIRESPONSE_HORIZONTAL, T_MULTIRESPONSE_SHUFFLED, T_MULTIRESPONSE_HORIZONTAL_SHUFFLED) = range(3, 16)
ALTERNATIVES = 16

_ANSWER_RE = re.compile(ANSWER_REGEX, re.S)
_ALT_RE = re.compile("~?" + ANSWER_ALTERNATIVE_REGEX, re.S)
_NUMERICAL_RE = re.compile(NUMERICAL_ALTERNATIVE_REGEX, re.S)
FIELD_START = re.compile(r"\{[0-9]*:[A-Za-z_]+:")  # anything that looks like the start of a field

# group -> (qtype, usecase, single, shuffleanswers, layout)
_KINDS = {
    T_NUMERICAL: ("numerical", None, None, None, None),
    T_SHORTANSWER: ("shortanswer", False, None, None, None),
    T_SHORTANSWER_C: ("shortanswer", True, None, None, None),
    T_MULTICHOICE: ("multichoice", None, 1, 0, LAYOUT_DROPDOWN),
    T_MC_SHUFFLED: ("multichoice", None, 1, 1, LAYOUT_DROPDOWN),
    T_MC_REGULAR: ("multichoice", None, 1, 0, LAYOUT_VERTICAL),
    T_MC_REGULAR_SHUFFLED: ("multichoice", None, 1, 1, LAYOUT_VERTICAL),
    T_MC_HORIZONTAL: ("multichoice", None, 1, 0, LAYOUT_HORIZONTAL),
    T_MC_HORIZONTAL_SHUFFLED: ("multichoice", None, 1, 1, LAYOUT_HORIZONTAL),
    T_MULTIRESPONSE: ("multichoice", None, 0, 0, LAYOUT_VERTICAL),
    T_MULTIRESPONSE_HORIZONTAL: ("multichoice", None, 0, 0, LAYOUT_HORIZONTAL),
    T_MULTIRESPONSE_SHUFFLED: ("multichoice", None, 0, 1, LAYOUT_VERTICAL),
    T_MULTIRESPONSE_HORIZONTAL_SHUFFLED: ("multichoice", None, 0, 1, LAYOUT_HORIZONTAL),
}
# Moodle checks the groups in this order (only one can be non-empty anyway)
_CHECK_ORDER = (T_NUMERICAL, T_SHORTANSWER, T_SHORTANSWER_C, T_MULTICHOICE, T_MC_SHUFFLED, T_MC_REGULAR,
                T_MC_REGULAR_SHUFFLED, T_MC_HORIZONTAL, T_MC_HORIZONTAL_SHUFFLED, T_MULTIRESPONSE,
                T_MULTIRESPONSE_HORIZONTAL, T_MULTIRESPONSE_SHUFFLED, T_MULTIRESPONSE_HORIZONTAL_SHUFFLED)


# ---------------------------------------------------------------- extracted structure
@dataclass
class ClozeAnswer:
    text: str           # the answer as stored (decoded); for a NUMERICAL number, the number text
    fraction: float
    feedback: str = ""
    tolerance: object = None  # NUMERICAL numbers only: the tolerance text ('0' when absent)
    numeric: bool = False     # a NUMERICAL alternative that matched the number syntax


@dataclass
class ClozeField:
    position: int
    qtype: str            # 'numerical' | 'shortanswer' | 'multichoice'
    type_token: str       # as written: 'NM', 'MULTICHOICE_V', ...
    defaultmark: str      # the weight as Moodle keeps it (a string; '1' when empty)
    source: str           # the whole {...} text
    answers: list[ClozeAnswer] = field(default_factory=list)
    usecase: bool | None = None
    single: int | None = None
    shuffleanswers: int | None = None
    layout: int | None = None

    @property
    def weight(self) -> float:
        return float(self.defaultmark)


@dataclass
class ClozeQuestion:
    questiontext: str                      # with {#1}, {#2}... in place of the fields
    defaultmark: float
    fields: dict[int, ClozeField] = field(default_factory=dict)

    @property
    def subquestions(self) -> list[ClozeField]:
        return [self.fields[k] for k in sorted(self.fields)]


def _decode(text: str) -> str:
    # "Undo quoting done by the HTML editor", then the two escapes Moodle removes.
    text = php.html_entity_decode(text, quotes="both")
    return text.replace("\\}", "}").replace("\\#", "#")


def qtype_multianswer_extract_question(text: str) -> ClozeQuestion:
    """qtype_multianswer_extract_question: the fields of a Cloze question text, in order."""
    question = ClozeQuestion(questiontext=text, defaultmark=0.0)
    positionkey = 1
    while True:
        m = _ANSWER_RE.search(question.questiontext)
        if not m:
            break
        norm = m.group(NORM)
        defaultmark = norm if norm is not None and norm != "" else "1"
        group = next((g for g in _CHECK_ORDER if m.group(g)), None)
        if group is None:  # cannot happen: the regex only matches known types
            raise ValueError(f"unknownquestiontype {m.group(TYPE_TOKEN)}")
        qtype, usecase, single, shuffle, layout = _KINDS[group]
        f = ClozeField(position=positionkey, qtype=qtype, type_token=m.group(TYPE_TOKEN), defaultmark=defaultmark,
                       source=m.group(0), usecase=usecase, single=single, shuffleanswers=shuffle, layout=layout)
        hasspecificfraction = False
        remaining = m.group(ALTERNATIVES)
        while True:
            alt = _ALT_RE.search(remaining)
            if not alt:
                break
            if alt.group(ALT_FRACTION) == "=":
                fraction = 1.0
            elif php.truthy(alt.group(ALT_PERCENTILE)):
                fraction = 0.01 * float(alt.group(ALT_PERCENTILE).replace(",", "."))
                hasspecificfraction = True
            else:
                fraction = 0.0
            feedback = _decode(alt.group(ALT_FEEDBACK)) if alt.group(ALT_FEEDBACK) is not None else ""
            raw = alt.group(ALT_ANSWER)
            num = _NUMERICAL_RE.search(raw) if qtype == "numerical" else None
            if num:
                tol = num.group(NUMERICAL_ABS_ERROR_MARGIN)
                f.answers.append(ClozeAnswer(num.group(NUMERICAL_CORRECT_ANSWER), fraction, feedback,
                                             tol if tol is not None else 0, numeric=True))
            else:
                f.answers.append(ClozeAnswer(_decode(raw), fraction, feedback))
            remaining = remaining.split(alt.group(0), 1)[1]
        if f.single == 0:  # MULTIRESPONSE: positive fractions add up to 1
            total = sum(a.fraction for a in f.answers if a.fraction > 0)
            if total:
                for a in f.answers:
                    if a.fraction > 0:
                        a.fraction = a.fraction / total
                    elif not hasspecificfraction:
                        a.fraction = -(1.0 / total)
        question.defaultmark += float(defaultmark)
        question.fields[positionkey] = f
        question.questiontext = question.questiontext.replace(m.group(0), "{#%d}" % positionkey, 1)
        positionkey += 1
    return question


extract_question = qtype_multianswer_extract_question


def qtype_multianswer_validate_question(question: ClozeQuestion, lang: str = "en") -> dict[str, tuple]:
    """qtype_multianswer_validate_question: {form field: (component, string key, a)}; empty
    means Moodle accepts it. ``lang`` is the importing user's language (numbers are read with
    its decimal separator)."""
    errors: dict[str, tuple] = {}
    subs = copy.deepcopy(question.subquestions)
    if not subs:
        errors["questiontext"] = ("qtype_multianswer", "questionsmissing", None)
        return errors
    for sub, f in enumerate(subs, 1):
        prefix = f"sub_{sub}_"
        answercount = 0
        maxgrade = False
        for key, ans in enumerate(f.answers):
            trimmed = php.trim(ans.text)
            if trimmed == "":
                continue
            answercount += 1
            if f.qtype == "numerical" and not (is_valid_number(trimmed, lang) or trimmed == "*"):
                errors[f"{prefix}answer[{key}]"] = ("qtype_numerical", "answermustbenumberorstar", None)
            if ans.fraction == 1:
                maxgrade = True
            if f.qtype == "multichoice" and f.single == 0 and ans.fraction > 0:
                maxgrade = True
        if f.qtype == "multichoice" and answercount < 2:
            errors[f"{prefix}answer[0]"] = ("qtype_multichoice", "notenoughanswers", 2)
        elif answercount == 0:
            errors[f"{prefix}answer[0]"] = ("question", "notenoughanswers", 1)
        if not maxgrade:
            errors[f"{prefix}fraction[0]"] = ("question", "fractionsnomax", None)
    return errors


validate_question = qtype_multianswer_validate_question


# ---------------------------------------------------------------- grading
def make_subquestion(f: ClozeField, lang: str = "en", shuffle_override: bool | None = None, order=None):
    """The question Moodle saves and grades for one field (``lang``: the attempt's language)."""
    if f.qtype == "numerical":
        return cloze_numerical([(a.text, a.fraction, a.tolerance if a.numeric else 0) for a in f.answers],
                               lang=lang, defaultmark=f.weight, feedback=[a.feedback for a in f.answers])
    if f.qtype == "shortanswer":
        return cloze_shortanswer([(a.text, a.fraction) for a in f.answers], usecase=bool(f.usecase),
                                 defaultmark=f.weight, feedback=[a.feedback for a in f.answers])
    if f.single == 0:
        raise NotImplementedError("MULTIRESPONSE grading is not ported (the project does not export it)")
    choices = [Choice(a.text, a.fraction, a.feedback) for a in f.answers if php.trim(a.text) != ""]
    shuffle = bool(f.shuffleanswers) if shuffle_override is None else shuffle_override
    q = MultichoiceSingleQuestion(choices, shuffleanswers=shuffle, layout=f.layout, defaultmark=f.weight)
    q.start_attempt(order=order)
    return q


def combine_states(overall, new):
    if overall is None:
        return new
    if overall == GAVEUP and new == GAVEUP:
        return GAVEUP
    if (overall, new) in ((GAVEUP, GRADEDWRONG), (GRADEDWRONG, GAVEUP), (GRADEDWRONG, GRADEDWRONG)):
        return GRADEDWRONG
    if overall == GRADEDRIGHT and new == GRADEDRIGHT:
        return GRADEDRIGHT
    return GRADEDPARTIAL


@dataclass
class ClozeAttempt:
    """qtype_multianswer_question for one attempt: subquestions keyed by position."""

    subquestions: dict[int, object]

    @classmethod
    def from_question(cls, question: ClozeQuestion, lang: str = "en", orders: dict[int, list[int]] | None = None):
        return cls({k: make_subquestion(f, lang, order=(orders or {}).get(k)) for k, f in question.fields.items()})

    def responses_from_typed(self, typed: dict[int, str | None]) -> dict[str, object]:
        """``sub{i}_answer`` values from what a student typed (or, for a choice, the option
        label picked); None/absent means left blank."""
        out = {}
        for i, sub in self.subquestions.items():
            value = typed.get(i)
            if value is None:
                continue
            if isinstance(sub, MultichoiceSingleQuestion):
                out[f"sub{i}_answer"] = sub.response_for_text(value)["answer"]
            else:
                out[f"sub{i}_answer"] = php.trim(value)  # PARAM_RAW_TRIMMED
        return out

    @staticmethod
    def _sub(response: dict, i: int) -> dict:
        key = f"sub{i}_answer"
        return {"answer": response[key]} if key in response else {}

    def grade_response(self, response: dict) -> tuple[float, str]:
        overall = None
        fractionsum = fractionmax = 0.0
        for i, sub in self.subquestions.items():
            fractionmax += sub.defaultmark
            subresp = self._sub(response, i)
            if not sub.is_gradable_response(subresp):
                overall = combine_states(overall, GAVEUP)
            else:
                subfraction, newstate = sub.grade_response(subresp)
                fractionsum += subfraction * sub.defaultmark
                overall = combine_states(overall, newstate)
        return (fractionsum / fractionmax, overall)

    def grade_parts(self, response: dict) -> dict[int, float]:
        """Each field's own fraction (blank: 0)."""
        out = {}
        for i, sub in self.subquestions.items():
            subresp = self._sub(response, i)
            out[i] = sub.grade_response(subresp)[0] if sub.is_gradable_response(subresp) else 0.0
        return out

    def get_num_parts_right(self, response: dict) -> tuple[int, int]:
        right = sum(1 for i, sub in self.subquestions.items()
                    if sub.grade_response(self._sub(response, i))[1] == GRADEDRIGHT)
        return right, len(self.subquestions)

    def summarise_response(self, response: dict, lang: str = "en") -> str:
        parts = []
        for i, sub in self.subquestions.items():
            parts.append(get_string("subqresponse", "qtype_multianswer",
                                    {"i": i, "response": sub.summarise_response(self._sub(response, i))}, lang=lang))
        return "; ".join(parts)

    def get_correct_response(self) -> dict:
        out = {}
        for i, sub in self.subquestions.items():
            for name, value in sub.get_correct_response().items():
                out[f"sub{i}_{name}"] = value
        return out

    def right_answer_summary(self, lang: str = "en") -> str:
        """question_definition::get_right_answer_summary: the summary of the correct response."""
        return self.summarise_response(self.get_correct_response(), lang)


__all__ = ["qtype_multianswer_extract_question", "qtype_multianswer_validate_question", "extract_question",
           "validate_question", "ClozeQuestion", "ClozeField", "ClozeAnswer", "ClozeAttempt", "make_subquestion",
           "combine_states", "ANSWER_REGEX", "NUMERICAL_ALTERNATIVE_REGEX", "FIELD_START"]
