"""How question/type/shortanswer matches a response.

Ported from moodle/moodle ``question/type/shortanswer/question.php``
(``qtype_shortanswer_question``: ``compare_response_with_answer``, ``compare_string_with_wildcard``,
``safe_normalize``, ``clean_response``, ``get_correct_response``, ``summarise_response``,
``is_complete_response``; the first-matching-answer strategy of ``question_graded_by_strategy``
/ ``question_first_matching_answer_grading_strategy`` in question/type/questionbase.php).

The stored root-path versions reachable (@5a449045, @068b4594) are pre-4.x; the 4.x test
``tests/question_test.php`` @2d003286 requires what they lack (runs of ``*`` act as one ``*`` —
``test_compare_string_with_wildcard_many_stars`` — and both sides normalised to Unicode NFC),
which is what the 4.5-based snapshot OshratLuski/petel45-pullGuru @2343de0d has; this port
follows that behaviour:

- the answer (pattern) is split on runs of ``*`` not preceded by a backslash; each piece has
  ``\\*`` turned into ``*`` and is quoted; the pieces are joined with ``.*`` and anchored
  ``^...$`` (``.`` does not match a newline);
- case-insensitive unless the answer is case-sensitive (Cloze SHORTANSWER_C / SAC / MWC);
- the response is PHP-``trim``med (space, tab, newlines, NUL, vertical tab only) — it was already
  trimmed on input (PARAM_RAW_TRIMMED); no other normalisation: inner spaces, ``^`` vs ``**``,
  ``\\`` all count. A literal ``*`` in an answer is a wildcard that also matches a ``*`` typed.
- answers are tried in order and the first match gives the fraction; no match gives 0.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from .answer import QuestionAnswer as ShortAnswer
from . import php
from .numerical import GRADEDWRONG, graded_state_for_fraction


def safe_normalize(text: str) -> str:
    return unicodedata.normalize("NFC", text) if text else ""


def compare_string_with_wildcard(string: str, pattern: str, ignorecase: bool) -> bool:
    pattern = safe_normalize(pattern)
    string = safe_normalize(string)
    bits = re.split(r"(?<!\\)\*+", pattern)
    regexp = "^" + ".*".join(re.escape(bit.replace("\\*", "*")) for bit in bits) + "$"
    flags = re.IGNORECASE if ignorecase else 0
    return re.search(regexp, php.trim(string), flags) is not None


def clean_response(answer: str) -> str:
    """The right answer as shown to people: unescaped, each ``*`` replaced by a space."""
    bits = re.split(r"(?<!\\)\*", answer)
    return php.trim(" ".join(bit.replace("\\*", "*") for bit in bits))


@dataclass
class ShortanswerQuestion:
    answers: list[ShortAnswer]
    usecase: bool = False
    defaultmark: float = 1.0

    def compare_response_with_answer(self, response: dict, answer: ShortAnswer) -> bool:
        if response.get("answer") is None:
            return False
        return compare_string_with_wildcard(response["answer"], answer.answer, not self.usecase)

    def get_matching_answer(self, response: dict):
        for answer in self.answers:
            if self.compare_response_with_answer(response, answer):
                return answer
        return None

    def grade_response(self, response: dict) -> tuple[float, str]:
        answer = self.get_matching_answer(response)
        if answer is None:
            return (0, GRADEDWRONG)
        return (answer.fraction, graded_state_for_fraction(answer.fraction))

    def is_complete_response(self, response: dict) -> bool:
        a = response.get("answer")
        return "answer" in response and (php.truthy(a) or a == "0")

    is_gradable_response = is_complete_response

    def summarise_response(self, response: dict):
        return response.get("answer")

    def get_correct_response(self) -> dict:
        for answer in self.answers:
            if graded_state_for_fraction(answer.fraction) == "gradedright":
                return {"answer": clean_response(answer.answer)}
        return {}


def cloze_shortanswer(answers: list[tuple[str, float]], usecase: bool, defaultmark: float = 1.0,
                      feedback: list[str] | None = None) -> ShortanswerQuestion:
    """The shortanswer question Moodle saves for a Cloze SHORTANSWER field: answers are stored
    trimmed and completely blank ones are skipped (question_type::save_question_answers)."""
    out = []
    for i, (text, fraction) in enumerate(answers):
        fb = (feedback or [""] * len(answers))[i]
        if php.trim(text) == "" and float(fraction) == 0 and php.trim(fb) == "":
            continue
        out.append(ShortAnswer(php.trim(text), float(fraction), fb))
    return ShortanswerQuestion(out, usecase=bool(usecase), defaultmark=defaultmark)


__all__ = ["compare_string_with_wildcard", "clean_response", "safe_normalize", "ShortAnswer",
           "ShortanswerQuestion", "cloze_shortanswer"]
