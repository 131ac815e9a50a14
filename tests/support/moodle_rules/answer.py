"""question_answer (question/type/questionbase.php, Moodle 4.5): one answer of a question, the
same class for short-answer and multichoice answers (numerical answers add a tolerance)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class QuestionAnswer:
    answer: str  # the text (HTML for multichoice)
    fraction: float
    feedback: str = ""
