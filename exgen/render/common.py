"""Small helpers shared by the renderers: atomic writes, file names, labels, lookups.

Nothing here knows a kind or a format; everything reads `exgen.model.variant` data only.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from exgen.model.access import access_code
from exgen.model.variant import Figure, ProblemSet, Student, Text, Variant
from grader.answers import prompt_precision
from grader.files import atomic_write

# Words the renderers put around the data, per language ("en" is the fallback).
LABELS: dict[str, dict[str, str]] = {
    "pt": {
        "student": "Aluno(a)",
        "access_code": "Código de acesso",
        "variants": "Variantes",
        "exercise": "Exercício",
        "problems": "Problemas",
        "solutions": "Soluções",
        "point": "ponto",
        "points": "pontos",
        "answers": "Respostas",
        "answer": "Resposta",
        "steps": "Resolução",
        "verified": "Verificado por",
        "figure": "Figura",
        "note": "obs.",
        "statement": "Enunciado",
        "question": "Questão",
        "how_to": (
            "Escreva cada resposta como texto (entre aspas) na sintaxe do corretor, "
            "por exemplo `\"7,5\"` ou `\"]0; 5[ U ]7; +∞[\"`."
        ),
        "check": (
            "Execute a célula de cada resposta: ela confere a resposta com a sua própria variante "
            "(os dados dela estão neste notebook) e diz o que está errado, sem mostrar o valor esperado."
        ),
        "own_data": "os dados da sua variante, para conferir as respostas (só os seus)",
        "save": "Por fim, execute a célula abaixo: ela grava as respostas num arquivo CSV, que você entrega.",
        "answer_here": "sua resposta aqui, como texto",
    },
    "en": {
        "student": "Student",
        "access_code": "Access code",
        "variants": "Variants",
        "exercise": "Exercise",
        "problems": "Problems",
        "solutions": "Solutions",
        "point": "point",
        "points": "points",
        "answers": "Answers",
        "answer": "Answer",
        "steps": "Worked solution",
        "verified": "Verified by",
        "figure": "Figure",
        "note": "note",
        "statement": "Statement",
        "question": "Question",
        "how_to": (
            "Write each answer as a string in the grader's syntax, "
            "for example `\"15/2\"` or `\"(0, 5) U (7, oo)\"`."
        ),
        "check": (
            "Run each answer's cell: it checks the answer against your own variant (its data is in "
            "this notebook) and says what is wrong, without showing the expected value."
        ),
        "own_data": "your variant's data, to check your answers (yours only)",
        "save": "At the end, run the cell below: it writes your answers to a CSV file, which you hand in.",
        "answer_here": "your answer here, as a string",
    },
}


def label(lang: str, name: str) -> str:
    return LABELS.get(lang, LABELS["en"])[name]


def pick(text: Text | None, lang: str) -> str:
    """The text in `lang`; falls back to English, then to the first language present."""
    if not text:
        return ""
    if lang in text:
        return text[lang]
    if "en" in text:
        return text["en"]
    return text[sorted(text)[0]]


def prompt_of(question, lang: str) -> str:
    """A question's prompt in ``lang`` (rich text), with the precision a numeric answer is
    wanted in ("(give 3 significant figures)"), as every sheet and notebook states it."""
    text = pick(question.prompt, lang)
    wanted = prompt_precision(question.answer, lang)
    return f"{text} {wanted}" if wanted else text


def format_points(points: float, lang: str) -> str:
    """`2 pontos`, `1 ponto`, `1,5 pontos` (pt) / `2 points`, `1.5 points` (en)."""
    p = float(points)
    if p.is_integer():
        number = str(int(p))
    else:
        number = repr(p)
        if lang == "pt":
            number = number.replace(".", ",")
    word = label(lang, "point") if p == 1 else label(lang, "points")
    return f"{number} {word}"


_SAFE_STEM = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,79}$")


def safe_stem(name: str) -> str:
    """A file-name stem for a student or exercise id.

    Ids made of letters, digits, `.`, `_` and `-` are used as they are; any other id gets a
    slug plus a short hash of the id, so two different ids never share a file.
    """
    if _SAFE_STEM.match(name) and not name.endswith("."):
        return name
    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", name).strip("-.")[:40] or "id"
    digest = hashlib.sha256(name.encode("utf-8")).hexdigest()[:8]
    return f"{slug}-{digest}"


def atomic_write_bytes(path: Path, data: bytes) -> Path:
    """An output file written whole or not at all (grader.files.atomic_write; no fsync: a
    run writes thousands of files, and the next run rewrites them)."""
    return atomic_write(path, data, sync=False)


def atomic_write_text(path: Path, text: str) -> Path:
    """A text output file, ending with a newline."""
    return atomic_write_bytes(path, (text if text.endswith("\n") else text + "\n").encode("utf-8"))


def sheet_access_code(pset: ProblemSet, student: Student) -> str:
    """The code the student logs in with on ``exgen serve`` ("" for a set built without one)."""
    return access_code(pset.access_secret, student.id) if pset.access_secret else ""


def student_title(student: Student) -> str:
    """`Ana Souza (s001)` or just `s001`."""
    return f"{student.name} ({student.id})" if student.name else student.id


def statement_figures(variant: Variant) -> tuple[Figure, ...]:
    """Figures no step names: they belong to the statement."""
    used = {step.figure for step in variant.steps if step.figure}
    return tuple(f for f in variant.figures if f.name not in used)


def figure_by_name(variant: Variant, name: str) -> Figure:
    """The figure a step names; a name the variant lacks is a bug of the kind."""
    for figure in variant.figures:
        if figure.name == name:
            return figure
    raise ValueError(f"a step of exercise {variant.exercise!r} shows figure {name!r}, "
                     f"which the variant does not have")


def question_id(variant: Variant, question) -> str:
    """The id of a question in the key: `<exercise>.<question>`."""
    return f"{variant.exercise}.{question.id}"


def languages(pset: ProblemSet) -> tuple[str, ...]:
    return tuple(pset.languages) or ("en",)


def question_letter(index: int) -> str:
    """a, b, ..., z, then 27, 28, ... (questions of one exercise)."""
    return chr(ord("a") + index) if index < 26 else str(index + 1)
