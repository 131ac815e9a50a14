"""How a MULTICHOICE Cloze field grades a choice, and what its response looks like.

Ported from moodle/moodle ``public/question/type/multichoice/question.php`` @b1b5f263
(``qtype_multichoice_base::start_attempt`` / ``get_order``, ``qtype_multichoice_single_question``:
``is_complete_response``, ``grade_response``, ``summarise_response``, ``get_correct_response``),
and ``question/type/multianswer/questiontype.php`` (``initialise_question_instance``: a
subquestion's shuffle is switched off when the Cloze question's own ``shuffleanswers`` is 0).

A response is ``{'answer': k}`` where ``k`` is the *position* of the chosen option in the
attempt's order (the shuffled order for MULTICHOICE_S / _VS / _HS, the written order otherwise),
``''`` or ``'-1'`` for none. Layouts: 0 dropdown (MULTICHOICE, MC, _S), 1 vertical radio buttons
(_V), 2 horizontal (_H). A choice is graded with the fraction of the chosen answer; anything
else gives 0. The response summary is the chosen answer as plain text (``html_to_text``,
approximated here: tags removed, entities decoded, white space collapsed).
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, field

from .answer import QuestionAnswer as Choice
from . import php
from .numerical import graded_state_for_fraction

LAYOUT_DROPDOWN, LAYOUT_VERTICAL, LAYOUT_HORIZONTAL = 0, 1, 2


def html_to_text(text: str) -> str:
    """An approximation of Moodle's html_to_text() good enough for short option labels."""
    text = re.sub(r"<br\s*/?>", "\n", text, flags=re.I)
    text = php.html_entity_decode(php.strip_tags(text))
    return re.sub(r"[ \t\r\n]+", " ", text).strip()


@dataclass
class MultichoiceSingleQuestion:
    answers: list[Choice]
    shuffleanswers: bool = False
    layout: int = LAYOUT_DROPDOWN
    defaultmark: float = 1.0
    order: list[int] = field(default_factory=list)

    def start_attempt(self, rng: random.Random | None = None, order: list[int] | None = None) -> None:
        """The order of the options for this attempt (indices into ``answers``)."""
        self.order = list(range(len(self.answers))) if order is None else list(order)
        if order is None and self.shuffleanswers:
            (rng or random.Random()).shuffle(self.order)

    def _ensure_order(self):
        if not self.order:
            self.start_attempt()

    def is_complete_response(self, response: dict) -> bool:
        return "answer" in response and response["answer"] != "" and str(response["answer"]) != "-1"

    is_gradable_response = is_complete_response

    def _position(self, value):
        try:
            pos = int(value) if isinstance(value, int) or re.fullmatch(r"-?\d+", str(value)) else None
        except ValueError:
            pos = None
        return pos if pos is not None and 0 <= pos < len(self.order) else None

    def grade_response(self, response: dict) -> tuple[float, str]:
        self._ensure_order()
        pos = self._position(response.get("answer")) if "answer" in response else None
        fraction = self.answers[self.order[pos]].fraction if pos is not None else 0
        return (fraction, graded_state_for_fraction(fraction))

    def summarise_response(self, response: dict):
        self._ensure_order()
        if not self.is_complete_response(response):
            return None
        pos = self._position(response["answer"])
        return None if pos is None else html_to_text(self.answers[self.order[pos]].answer)

    def get_correct_response(self) -> dict:
        self._ensure_order()
        for key, index in enumerate(self.order):
            if graded_state_for_fraction(self.answers[index].fraction) == "gradedright":
                return {"answer": key}
        return {}

    def response_for_text(self, text: str) -> dict:
        """The response a student gives by picking the option whose label reads ``text``."""
        self._ensure_order()
        for key, index in enumerate(self.order):
            if html_to_text(self.answers[index].answer) == text:
                return {"answer": key}
        return {"answer": ""}


__all__ = ["MultichoiceSingleQuestion", "Choice", "html_to_text", "LAYOUT_DROPDOWN", "LAYOUT_VERTICAL",
           "LAYOUT_HORIZONTAL"]
