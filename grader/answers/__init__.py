"""Typed answer values: how each answer type reads a student's text, compares it with the
key's value, says what is wrong, and is asked in each medium.

One module per type (``number``, ``integer``, ``complex``, ``list``, ``expression``, ``tf``,
``polynomial``, ``set``, ``assignments``, ``choice``, ``yesno``, ``table``), each a subclass of
:class:`grader.answers.base.AnswerType` listed in ``registry``; their texts are
``grader/texts/<type>.yaml``. Every text, the student's and the key's, is read by
``grader.parse``; nothing here evaluates text. Shared machinery: ``numeric`` (floating-point
values), ``functions`` (comparing expressions), ``reading``, ``asking`` (Moodle fields),
``grading`` (the verdict); ``grader.pyvalues`` turns notebook values into text.

A numeric point is drawn from a SHA-256 of the spec's expected value, the symbol and the point
number: the same spec gives the same points on every run and machine.

    grade(spec, text, lang) -> Verdict          # the whole verdict (order: grader.compare)
    classify(spec, text, lang) -> (correct, note)
    preview(spec, text, lang) -> Preview        # what was understood, without grading
    answer_type(name) -> AnswerType             # what renderers and exgen ask
    prompt_precision(spec, lang) -> str         # "(give 3 significant figures)" or ""
"""

from grader.answers.base import AnswerType, Prepared
from grader.answers.grading import Preview, classify, grade, prepare, preview, validate_spec
from grader.answers.registry import TYPES, answer_type, prompt_precision

__all__ = ["grade", "classify", "preview", "Preview", "prepare", "Prepared", "validate_spec",
           "AnswerType", "TYPES", "answer_type", "prompt_precision"]
