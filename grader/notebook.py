"""Helpers for grading inside a Jupyter kernel (nbgrader test cells, students' self-checks).

    identity = resolve_student(typed, assignment="hw1", env_vars=("MY_ID", "JUPYTERHUB_USER"))
    answer_text(value, lang)           # a notebook value -> the text the grader reads
    score_cell(spec, value, points=2)  # an nbgrader test cell: feedback on stdout, a float
    self_check(spec, value)            # right/wrong and feedback, never the expected value

Facts of nbgrader this module is shaped by (see nbgrader's ``utils.determine_grade``): a test
cell scores 0 on an exception or on any stderr output; its last expression, when it is a plain
Python float, is the partial credit; any other value (or none) is FULL credit. So
``score_cell`` always returns a plain ``float`` for a positive score, raises
:class:`NoCredit` for zero, and writes only to stdout.

A value typed in a notebook is turned into text and read by the answer types like any other
answer: it never reaches ``sympify`` or ``eval``, and grading runs in a bounded worker
(``grader.compare.check``). A timeout is "could not grade": the cell raises
:class:`CouldNotGrade` (nbgrader has no "ungraded" state for a test cell) with a message that
says the answer was not judged wrong, so that the instructor reviews it.

Nothing here imports SymPy at import time, nor exgen, nor python-control.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Mapping

from grader import messages as M
from grader.compare import Verdict, check

__all__ = ["Identity", "resolve_student", "answer_text", "score_cell", "self_check",
           "NoCredit", "CouldNotGrade", "MISSING", "IdentityError", "GRADE_NOTE_PREFIX"]

# a line every test cell prints first, so that an instructor can grep the feedback for notes
GRADE_NOTE_PREFIX = "[grader]"

MAX_TEXT = 4000  # characters of an answer turned into text (the parser's own limit is lower)
MAX_ID = 200  # characters of a typed student id that are kept (it is echoed in every test cell)

_TEXTS = {
    "no-answer": {"en": "No answer: `{name}` is not defined (write your answer in the cell above and run it).",
                  "pt": "Sem resposta: `{name}` não está definida (escreva sua resposta na célula acima e execute-a)."},
    "no-credit": {"en": "No credit for this question.", "pt": "Sem pontos nesta questão."},
    "could-not-grade": {"en": "This answer could not be graded in time; it was NOT judged wrong. "
                              "Your instructor will review it.",
                        "pt": "Não foi possível corrigir esta resposta a tempo; ela NÃO foi considerada "
                              "errada. Seu professor vai revisá-la."},
    "points": {"en": "Points: {got} of {total}.", "pt": "Pontos: {got} de {total}."},
    "check-right": {"en": "✔ {feedback}", "pt": "✔ {feedback}"},
    "check-wrong": {"en": "✘ {feedback}", "pt": "✘ {feedback}"},
    "check-partial": {"en": "(this answer would get {percent}% of the points)",
                      "pt": "(esta resposta valeria {percent}% dos pontos)"},
    "id-mismatch": {"en": "Note: you typed the student id '{typed}', but this notebook is graded as "
                          "'{actual}': the questions and answers are those of '{actual}'.",
                    "pt": "Atenção: você digitou a identificação '{typed}', mas este notebook é "
                          "corrigido como '{actual}': as questões e respostas são as de '{actual}'."},
    "no-id": {"en": "No student id: type yours in the cell above (STUDENT_ID = \"...\") and run it, "
                    "or set the environment variable {envs}.",
              "pt": "Sem identificação do aluno: digite a sua na célula acima (STUDENT_ID = \"...\") "
                    "e execute-a, ou defina a variável de ambiente {envs}."},
    "bad-autograde-path": {"en": "nbgrader is grading, but the notebook is not in "
                                 "<autograded>/<student>/{assignment}/ (it is in {path}).",
                           "pt": "o nbgrader está corrigindo, mas o notebook não está em "
                                 "<autograded>/<aluno>/{assignment}/ (está em {path})."},
}


def _t(key: str, lang: str, **params) -> str:
    return _TEXTS[key][M.norm_lang(lang)].format(**params)


class NoCredit(AssertionError):
    """Raised by a test cell that gives no points (nbgrader scores an exception as 0)."""


class CouldNotGrade(RuntimeError):
    """Raised by a test cell whose answer could not be graded in time (not a wrong answer)."""


class IdentityError(RuntimeError):
    """The student cannot be identified (nothing typed, or an autograde folder out of shape)."""


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"


MISSING = _Missing()  # what a test cell passes when the answer variable is not defined


# ------------------------------------------------------------------------------- identity


@dataclass(frozen=True)
class Identity:
    """Who is working or being graded, and how that was found out.

    ``source``: ``"autograde"`` (the folder nbgrader grades in: always wins), the name of the
    environment variable it came from, or ``"typed"`` (the editable id cell). ``typed``: what
    the student typed, kept so that a different typed id can be pointed out."""

    id: str
    source: str
    typed: str = ""

    @property
    def mismatch(self) -> bool:
        return bool(self.typed) and self.typed != self.id

    def notice(self, lang: str = "en") -> str:
        """The line that says a typed id is not the one graded ("" when they agree)."""
        return _t("id-mismatch", lang, typed=self.typed, actual=self.id) if self.mismatch else ""


def _autograde_folder(environ: Mapping[str, str], cwd: Path) -> Path:
    session = environ.get("JPY_SESSION_NAME", "")
    if session:
        p = Path(session)
        return p.parent if p.suffix == ".ipynb" else p
    return cwd


def resolve_student(typed: Any = "", *, assignment: str | None = None,
                    env_vars: tuple[str, ...] = ("JUPYTERHUB_USER",),
                    environ: Mapping[str, str] | None = None, cwd: str | os.PathLike | None = None,
                    lang: str = "en") -> Identity:
    """The student's id: at autograde from the folder nbgrader runs the notebook in
    (``<autograded>/<student>/<assignment>/``), else from the first of ``env_vars`` that is
    set, else from what the student ``typed``. Raises IdentityError when there is none, or
    when nbgrader is autograding in a folder that does not have that shape."""
    environ = os.environ if environ is None else environ
    typed_text = str(typed).strip()[:MAX_ID] if typed is not None else ""
    if environ.get("NBGRADER_EXECUTION") == "autograde":
        folder = _autograde_folder(environ, Path(cwd) if cwd is not None else Path.cwd())
        if (assignment and folder.name != assignment) or not folder.parent.name:
            raise IdentityError(_t("bad-autograde-path", lang, assignment=assignment or "<assignment>",
                                   path=str(folder)))
        return Identity(folder.parent.name, "autograde", typed_text)
    for name in env_vars:
        value = environ.get(name, "").strip()
        if value:
            return Identity(value, name, typed_text)
    if typed_text:
        return Identity(typed_text, "typed", typed_text)
    raise IdentityError(_t("no-id", lang, envs=" / ".join(env_vars) or "—"))


# ------------------------------------------------------------------------------ values -> text


def _sep(lang: str) -> str:
    return "; " if M.norm_lang(lang) == "pt" else ", "


def _number_text(x) -> str:
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        if x.bit_length() > 3 * MAX_TEXT:
            return "9" * (MAX_TEXT + 1)  # far too long: the parser says so
        return str(x)
    if isinstance(x, float):
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "oo" if x > 0 else "-oo"
        return repr(x)
    if isinstance(x, Fraction):
        return f"{x.numerator}/{x.denominator}" if x.denominator != 1 else str(x.numerator)
    if isinstance(x, complex):
        re_, im = x.real, x.imag
        sign = "-" if im < 0 or (im == 0 and math.copysign(1, im) < 0) else "+"
        return f"{_number_text(re_)} {sign} {_number_text(abs(im))}j"
    raise TypeError


def _poly_text(coeffs, var: str = "s") -> str:
    coeffs = [_scalar(c) for c in coeffs]
    n = len(coeffs) - 1
    terms = []
    for i, c in enumerate(coeffs):
        power = n - i
        ct = _number_text(c)
        if ct in ("0", "0.0", "-0.0"):
            continue
        mono = "" if power == 0 else (var if power == 1 else f"{var}^{power}")
        terms.append(f"({ct})" + (f"*{mono}" if mono else ""))
    return " + ".join(terms) or "0"


def _scalar(x):
    """numpy scalars and 0-d arrays as Python numbers (no numpy import needed)."""
    item = getattr(x, "item", None)
    if item is not None and type(x).__module__.startswith("numpy"):
        try:
            return item()
        except (TypeError, ValueError):
            return x
    return x


def _sympy_text(value, lang: str) -> str | None:
    """SymPy objects the student built: sets and polynomials in the grader's notation; the
    rest through ``str`` (SymPy prints ``**``, ``sqrt``, ``I``, ``oo``, which the parser reads)."""
    name = type(value).__name__
    if name == "Interval":
        lo = "(" if value.left_open or value.start.is_infinite else "["
        hi = ")" if value.right_open or value.end.is_infinite else "]"
        return f"{lo}{value.start}, {value.end}{hi}" if M.norm_lang(lang) == "en" else f"{lo}{value.start}; {value.end}{hi}"
    if name == "Union":
        return " U ".join(_sympy_text(a, lang) or str(a) for a in value.args)
    if name == "FiniteSet":
        return "{" + _sep(lang).join(str(a) for a in value.args) + "}"
    if name == "EmptySet":
        return "{}"
    if name == "Reals":
        return "R"
    if name == "Poly":
        return str(value.as_expr())
    if name in ("MutableDenseMatrix", "ImmutableDenseMatrix", "Matrix"):
        return "\n".join(_sep(lang).join(str(x) for x in value.row(i)) for i in range(value.rows))
    return None


def _is_row(x) -> bool:
    return isinstance(_scalar(x), (list, tuple)) or type(x).__name__ == "ndarray"


def answer_text(value: Any, lang: str = "en", kind: str | None = None) -> str:
    """The text the grader reads for a value a student left in a notebook.

    Strings are taken as typed. Numbers (int, float, Fraction, complex, numpy scalars) are
    written out exactly as Python holds them; ``True``/``False`` are yes/no; dicts are
    assignments (``K_P = 9, K_D = 2``); a list of lists is a table (one row per line, a lone
    value a row of one); other sequences are lists; SymPy objects are written in the grader's
    notation; a python-control transfer function (``num``/``den``) as a ratio of polynomials
    in s. Lists are separated by ``;`` in Portuguese (the comma is the decimal comma there).
    ``kind`` (the answer type, when known) settles what a value means there: a Python set is
    a set of points for a ``set`` answer, 1/0 are yes/no for a ``yesno`` answer."""
    lang = M.norm_lang(lang)
    value = _scalar(value)
    if value is None or value is MISSING:
        return ""
    if isinstance(value, str):
        return value[: MAX_TEXT + 1]
    if isinstance(value, bool) or (kind == "yesno" and isinstance(value, int) and value in (0, 1)):
        return M.text("yes" if value else "no", lang)
    if kind == "set" and isinstance(value, (set, frozenset)):
        return "{" + _sep(lang).join(answer_text(x, lang) for x in sorted(value, key=repr)[:1000]) + "}"
    try:
        return _number_text(value)
    except TypeError:
        pass
    if type(value).__module__.startswith("sympy"):
        text = _sympy_text(value, lang)
        return (text if text is not None else str(value))[: MAX_TEXT + 1]
    if isinstance(value, Mapping):
        return _sep(lang).join(f"{k} = {answer_text(v, lang)}" for k, v in list(value.items())[:500])[: MAX_TEXT + 1]
    num, den = getattr(value, "num", None), getattr(value, "den", None)
    if num is not None and den is not None:  # python-control TransferFunction (SISO)
        try:
            return f"({_poly_text(list(num[0][0]))})/({_poly_text(list(den[0][0]))})"
        except (TypeError, IndexError, KeyError):
            pass
    if isinstance(value, (list, tuple, set, frozenset)) or type(value).__name__ == "ndarray":
        items = list(value)[:1000] if not isinstance(value, (set, frozenset)) else sorted(value, key=repr)[:1000]
        if items and (kind == "table" or any(_is_row(r) for r in items)):
            rows = (r if _is_row(r) else [r] for r in items)
            return "\n".join(_sep(lang).join(answer_text(x, lang) for x in row) for row in rows)[: MAX_TEXT + 1]
        return _sep(lang).join(answer_text(x, lang) for x in items)[: MAX_TEXT + 1]
    return str(value)[: MAX_TEXT + 1]


# ------------------------------------------------------------------------------- grading


_VERDICTS: dict[tuple[str, str, str], Verdict] = {}  # the self-check's verdict, reused by the test cell
_VERDICTS_MAX = 512


def _verdict(spec: dict, value: Any, lang: str, timeout: float) -> Verdict:
    text = answer_text(value, lang, kind=spec.get("type") if isinstance(spec, dict) else None)
    try:
        key = (json.dumps(spec, sort_keys=True, ensure_ascii=False), text, lang)
    except (TypeError, ValueError):
        key = None
    if key is not None and key in _VERDICTS:
        return _VERDICTS[key]
    with warnings.catch_warnings():
        # a warning is written to stderr, and nbgrader scores any stderr output as 0
        warnings.simplefilter("ignore")
        verdict = check(spec, text, lang=lang, timeout=timeout)
    if key is not None and verdict.note not in ("timeout", "worker-error"):  # a timeout may pass next time
        if len(_VERDICTS) >= _VERDICTS_MAX:
            _VERDICTS.pop(next(iter(_VERDICTS)))
        _VERDICTS[key] = verdict
    return verdict


def _points_text(x: float, lang: str) -> str:
    text = f"{x:g}"
    return text.replace(".", ",") if M.norm_lang(lang) == "pt" else text


def score_cell(spec: dict, value: Any, *, points: float, lang: str = "en", name: str = "",
               notices: tuple[str, ...] = (), timeout: float = 2.0) -> float:
    """Grade one answer in an nbgrader test cell worth ``points``.

    Prints the notices (e.g. an id mismatch), what was understood and the feedback on stdout.
    Returns ``float(points * score)`` when the score is positive (nbgrader's partial credit:
    a plain float, never above ``points``); raises NoCredit for zero and CouldNotGrade when
    the answer could not be graded in time."""
    lang = M.norm_lang(lang)
    points = float(points)
    for line in notices:
        if line:
            print(line)
    if value is MISSING:
        print(_t("no-answer", lang, name=name or "?"))
        raise NoCredit(_t("no-credit", lang))
    verdict = _verdict(spec, value, lang, timeout)
    if verdict.note in ("timeout", "worker-error"):
        print(f"{GRADE_NOTE_PREFIX} could-not-grade ({verdict.note})")
        raise CouldNotGrade(_t("could-not-grade", lang))
    if verdict.understood:
        print(verdict.understood)
    print(verdict.feedback)
    got = min(points, max(0.0, round(points * float(verdict.score), 4)))
    print(_t("points", lang, got=_points_text(got, lang), total=_points_text(points, lang)))
    if got <= 0:
        raise NoCredit(_t("no-credit", lang))
    return float(got)


def self_check(spec: dict, value: Any, *, lang: str = "en", name: str = "", notices: tuple[str, ...] = (),
               timeout: float = 2.0) -> None:
    """What a student runs to check an answer: prints right/wrong, what was understood and the
    feedback (the same feedback a test cell gives, which never states the expected value of a
    wrong answer). Returns nothing a notebook would display."""
    lang = M.norm_lang(lang)
    for line in notices:
        if line:
            print(line)
    if value is MISSING:
        print(_t("no-answer", lang, name=name or "?"))
        return None
    verdict = _verdict(spec, value, lang, timeout)
    if verdict.note in ("timeout", "worker-error"):
        print(verdict.feedback)
        return None
    if verdict.understood:
        print(verdict.understood)
    print(_t("check-right" if verdict.correct else "check-wrong", lang, feedback=verdict.feedback))
    if not verdict.correct and 0 < verdict.score < 1:
        print(_t("check-partial", lang, percent=f"{100 * verdict.score:g}"))
    return None
