"""yesno: yes or no, in either language (sim/não, yes/no, s/n, y/n, true/false,
verdadeiro/falso); a longer answer that starts with one of the words counts ("Sim, rejeita"),
and a stability question may be answered with the property ("instável" is no). An answer that
says both ("sim e não") or hedges ("não sei", "no idea", "talvez", "depende") is not read. Asked in Moodle as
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

_YES = {"yes", "y", "sim", "s", "true", "t", "verdadeiro", "v", "certo", "yeah", "yep", "claro"}
_NO = {"no", "n", "nao", "false", "f", "falso", "errado", "nope"}
_SHORT = {"s", "n", "t", "f", "v", "y"}
#: words that leave the answer open: "não sei", "no idea", "talvez", "depende", "I don't know"
_HEDGES = {"talvez", "maybe", "perhaps", "depende", "depends", "depend", "sei", "know", "idea",
           "ideia", "sure", "certeza", "unsure", "acho", "think", "provavelmente", "probably",
           "possivelmente", "possibly", "guess", "sometimes", "vezes", "depender"}
_CONNECT = {"e", "and", "ou", "or", "/", "nem", "nor"}
#: a stability question answered with the property: "instável" is no, "é estável" yes
_STABLE = {"estavel", "stable"}
_UNSTABLE = {"instavel", "unstable"}
_NEGATION = {"nao", "not", "isnt", "doesnt", "dont", "nunca", "never", "nem"}
_SUBJECT = {"o", "a", "sistema", "system", "the", "it", "is", "e", "ele", "ela", "malha",
            "fechada", "closed", "loop", "its", "sim"}


def _words_of(text: str) -> list[str]:
    w = words(text).replace("'", "").replace("’", "")
    return re.findall(r"[a-z0-9]+|/", w)


def _yesno(text: str):
    """True, False, or None when the text is not a clear yes or no (``"ambiguous"`` when it
    hedges or says both)."""
    text = re.sub(r"\\(?:text|mathrm|textrm|textbf|mbox)\s*\{([^{}]*)\}", r"\1", text)
    w = words(text)
    if w in _YES:
        return True
    if w in _NO:
        return False
    toks = _words_of(text)
    if not toks:
        return None
    # a hedge counts outside a parenthesized justification: "Não; só atenua (y_ss depende
    # de d_u)" answers no
    outside = _words_of(re.sub(r"\([^()]*\)", " ", text))
    if any(t in _HEDGES for t in outside) or "?" in text:
        return "ambiguous"
    first = toks[0]
    if first in (_YES | _NO) - _SHORT:
        # "sim e não", "yes/no": both answers
        if len(toks) >= 3 and toks[1] in _CONNECT and toks[2] in (_YES | _NO) - _SHORT \
                and (toks[2] in _YES) != (first in _YES):
            return "ambiguous"
        if len(toks) == 2 and toks[1] in (_YES | _NO) - _SHORT and (toks[1] in _YES) != (first in _YES):
            return "ambiguous"
        return first in _YES
    # "instável", "é estável", "the system is not stable", "unstable (40 > 30)"
    core = [t for t in toks if t not in _SUBJECT]
    if core and core[0] in _UNSTABLE:
        return False
    if core and core[0] in _STABLE:
        return True
    if len(core) >= 2 and core[0] in _NEGATION and core[1] in _STABLE:
        return False
    return None


class YesNo(AnswerType):
    name = "yesno"
    schema = Schema(expected=TEXT_OR_BOOL)

    def expected_value(self, raw, p):
        if isinstance(raw, bool):
            return raw
        value = _yesno(raw)
        if not isinstance(value, bool):
            raise SpecValue("not yes or no")
        return value

    def read(self, text, p, lang):
        if len(text) > MAX_WORDS:
            raise Unreadable("too-long")
        if not text.strip():
            raise Unreadable("empty")
        value = _yesno(text)
        if value == "ambiguous":
            raise Unreadable("yesno-ambiguous")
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
        field = asking.MultiChoice(((M.text("yes", lang), truth, ""), (M.text("no", lang), not truth, "")),
                                   {"type": "yesno", "expected": "yes" if truth else "no"})
        return asking.Asked((field,), True)

    def literal(self, spec, lang):
        return "True" if self._truth(spec) else "False"

    def python_text(self, value, lang):
        value = pyvalues.scalar(value)
        if isinstance(value, int) and value in (0, 1):  # 1/0 are yes/no here (True/False too)
            return M.text("yes" if value else "no", M.norm_lang(lang))
        return pyvalues.text_of(value, lang)
