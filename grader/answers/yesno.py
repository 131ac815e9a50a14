"""yesno: yes or no, in either language (sim/não, yes/no, s/n, y/n, true/false,
verdadeiro/falso); a longer answer that starts with one of the words counts. Asked in Moodle as
a MULTICHOICE field; in a notebook ``True``/``False`` (and 1/0).
"""

from __future__ import annotations

import re

from grader import messages as M
from grader import pyvalues
from grader.answers import asking
from grader.answers.base import MAX_WORDS, AnswerType, SpecValue, Unreadable, ok, wrong
from grader.answers.reading import words
from grader.spec import TEXT_OR_BOOL, Schema

__all__ = ["YesNo"]

_YES = {"yes", "y", "sim", "s", "true", "t", "verdadeiro", "v", "certo"}
_NO = {"no", "n", "nao", "false", "f", "falso", "errado"}


def _yesno(text: str):
    w = words(text)
    if w in _YES:
        return True
    if w in _NO:
        return False
    m = re.match(r"([a-z]+)(?:[\s,;:.!—–-]|$)", w)
    if m and m.group(1) in _YES | _NO and m.group(1) not in {"s", "n", "t", "f", "v", "y"}:
        return m.group(1) in _YES
    return None


class YesNo(AnswerType):
    name = "yesno"
    schema = Schema(expected=TEXT_OR_BOOL)

    def expected_value(self, raw, p):
        if isinstance(raw, bool):
            return raw
        value = _yesno(raw)
        if value is None:
            raise SpecValue("not yes or no")
        return value

    def read(self, text, p, lang):
        if len(text) > MAX_WORDS:
            raise Unreadable("too-long")
        if not text.strip():
            raise Unreadable("empty")
        value = _yesno(text)
        if value is None:
            raise Unreadable("yesno-unknown")
        return value

    def judge(self, value, target, p):
        return ok() if value == target else wrong()

    def show(self, value, p, lang):
        return M.text("yes" if value else "no", lang)

    def _truth(self, spec) -> bool:
        expected = spec.get("expected")
        return expected if isinstance(expected, bool) else \
            str(expected).strip().lower() in ("yes", "sim", "true", "1")

    def moodle(self, spec, lang):
        truth = self._truth(spec)
        return asking.Asked((asking.MultiChoice(((M.text("yes", lang), truth, ""),
                                                 (M.text("no", lang), not truth, ""))),), True)

    def literal(self, spec, lang):
        return "True" if self._truth(spec) else "False"

    def python_text(self, value, lang):
        value = pyvalues.scalar(value)
        if isinstance(value, int) and value in (0, 1):  # 1/0 are yes/no here (True/False too)
            return M.text("yes" if value else "no", M.norm_lang(lang))
        return pyvalues.text_of(value, lang)
