"""`exgen nbgrader`: an nbgrader source assignment whose every student gets their own variant.

Writes, in the course folder ``DIR``:

- ``nbgrader_config.py`` when missing (course id, cell timeout, ``add_missing_cells``, the
  pattern that drops warnings from stderr);
- ``source/NAME/NAME.ipynb``: one notebook for everyone (nbgrader schema 3);
- ``source/NAME/exgen_assignment.json`` (set, the assignment's seed, language, questions),
  ``exgen_set.yaml`` and ``exgen_bank_*.yaml`` (the set, and its banks trimmed to the
  exercises it uses, so that the notebook does not depend on the instructor's files):
  nbgrader copies them into every release and every autograded folder, overwriting a
  student's copy.

The notebook (see exgen.nbgrader.interface for what its cells call):

1. a read-only introduction; an editable cell ``STUDENT_ID = ""``;
2. a locked setup cell that resolves the student and shows who is graded;
3. per exercise a locked cell that shows the student's statement, tables, figures and questions;
4. per question an autograded answer cell (a placeholder between ``### BEGIN SOLUTION`` and
   ``### END SOLUTION``, nbgrader's stub in the release; the student writes a literal there)
   ending with a self-check, and a locked test cell worth the question's points that gives
   feedback in the kernel. The grade is `exgen nbgrader autograde`'s, from the notebook's text
   (exgen.nbgrader.autograde): no value in the notebook is expected or trusted.

Same set, seed and language give the same bytes (cell ids are derived from question ids).
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

import yaml

from exgen.bank import SetRecipe
from exgen.model.errors import UserError
from exgen.nbgrader.interface import (
    DATA_FILE,
    ID_VARIABLE,
    SET_FILE,
    assignment_data,
    data_text,
    setup_source,
    show_source,
    solution_source,
    test_source,
    variable_name,
)
from exgen.render.common import (
    atomic_write_bytes,
    atomic_write_text,
    pick,
    question_id,
    question_letter,
)
from grader.answers import answer_type
from grader.key import json_number

CELL_TIMEOUT = 120  # s per cell: drawing a variant and a cold SymPy cache on a loaded machine
KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}
_GRADE_ID = re.compile(r"[^A-Za-z0-9_-]+")

_TEXT = {
    "pt": {
        "intro": (
            "Cada aluno recebe a sua própria variante de cada exercício: os valores abaixo são "
            "os seus. Escreva cada resposta na variável indicada, como texto na sintaxe do "
            "corretor (por exemplo `\"7,5\"`, `\"]0; 5[ U ]7; +∞[\"`, `\"K_P = 9; K_D = 2\"`, "
            "`\"(s + 1)/(s^2 + 2s + 5)\"`) ou como número, e execute a célula: ela confere a "
            "resposta e diz o que está errado, sem revelar o valor esperado. Escreva o valor "
            "em si (`x = \"55/4\"`): a nota vem do texto do notebook enviado, e um código que "
            "calcula a resposta não é corrigido automaticamente.\n\n"
            "Fora do JupyterHub, digite sua identificação na célula abaixo antes de executar o "
            "notebook e confira a identificação mostrada logo abaixo dela. Na correção vale a "
            "identificação do envio. Não renomeie o notebook."
        ),
        "id_cell": "{var} = \"\"  # sua identificação (ex.: RA ou usuário), entre aspas",
        "answer": "resposta em {var}; formato, por exemplo: {example}",
        "end": "Fim. Execute todas as células (Kernel → Restart & Run All) antes de enviar.",
    },
    "en": {
        "intro": (
            "Every student gets their own variant of each exercise: the values below are yours. "
            "Put each answer in the variable named, as a string in the grader's syntax (for "
            "example `\"15/2\"`, `\"(0, 5) U (7, oo)\"`, `\"K_P = 9, K_D = 2\"`, "
            "`\"(s + 1)/(s^2 + 2s + 5)\"`) or as a number, and run the cell: it checks the "
            "answer and says what is wrong, without revealing the expected value. Write the "
            "value itself (`x = \"55/4\"`): the grade comes from the text of the notebook you "
            "submit, and code that computes an answer is not graded automatically.\n\n"
            "Outside JupyterHub, type your student id in the cell below before running the "
            "notebook, and check the id shown under it. When grading, the id of the "
            "submission is what counts. Do not rename the notebook."
        ),
        "id_cell": "{var} = \"\"  # your student id (e.g. your username), in quotes",
        "answer": "answer in {var}; format, for example: {example}",
        "end": "The end. Run every cell (Kernel → Restart & Run All) before you submit.",
    },
}


@dataclass(frozen=True)
class QuestionCell:
    qid: str
    exercise: str
    variable: str
    points: float
    type: str
    options: tuple[str, ...] = ()


MAX_ID = 64  # nbformat's limit for a cell id (the cells' ids are their grade ids)


def grade_id(*parts: str) -> str:
    """nbgrader's grade ids: letters, digits, _ and - only, unique per notebook; a long one is
    cut and given 8 hex digits of its hash, so that it stays unique and within nbformat's 64."""
    gid = _GRADE_ID.sub("_", "-".join(parts)).strip("_")
    if len(gid) > MAX_ID:
        gid = f"{gid[:MAX_ID - 9]}-{hashlib.sha256(gid.encode('utf-8')).hexdigest()[:8]}"
    return gid


def _meta(grade_id_: str, *, grade=False, solution=False, locked=False, points=None) -> dict:
    meta = {"schema_version": 3, "grade": grade, "solution": solution, "locked": locked,
            "task": False, "grade_id": grade_id_}
    if grade:
        meta["points"] = json_number(points)
    return {"nbgrader": meta}


def questions_of(recipe: SetRecipe, sample_variants: dict) -> list[QuestionCell]:
    """The questions in notebook order: the set's exercises, each in its variant's order
    (a sample draw gives the order and the answer types; they do not depend on the draw)."""
    out: list[QuestionCell] = []
    seen_vars: dict[str, str] = {}
    for entry in recipe.entries:
        ex = entry.exercise.spec
        variant = sample_variants[ex.id]
        for q in variant.questions:
            qid = question_id(variant, q)
            var = variable_name(qid)
            if var in seen_vars:
                raise UserError(f"questions {seen_vars[var]} and {qid} would share the notebook variable {var}; "
                                "give one exercise another id in the set")
            seen_vars[var] = qid
            answer = q.answer if isinstance(q.answer, dict) else {}
            options = tuple(str(o.get("id")) for o in answer.get("options", ()) if isinstance(o, dict))
            out.append(QuestionCell(qid=qid, exercise=ex.id, variable=var, points=float(q.points),
                                    type=str(answer.get("type", "")), options=options))
    return out


def _example(q: QuestionCell, lang: str) -> str:
    """What an answer looks like, for the comment of the answer cell: the type says."""
    return answer_type(q.type).example(lang, q.options)


def build_notebook(recipe: SetRecipe, questions: list[QuestionCell], lang: str, titles: dict):
    """The source notebook (nbformat v4)."""
    from nbformat import v4

    t = _TEXT[lang]
    cells = []

    def md(source, gid):
        cell = v4.new_markdown_cell(source, id=gid)
        cell.metadata.update(_meta(gid, locked=True))
        cells.append(cell)

    def code(source, gid, **meta):
        cell = v4.new_code_cell(source, id=gid)
        if meta:
            cell.metadata.update(_meta(gid, **meta))
        cells.append(cell)

    md(f"# {pick(recipe.title, lang)}\n\n{t['intro']}", "intro")
    code(t["id_cell"].format(var=ID_VARIABLE), "student-id")  # editable, no nbgrader metadata
    code(setup_source(), "setup", locked=True)
    by_exercise: dict[str, list[QuestionCell]] = {}
    for q in questions:
        by_exercise.setdefault(q.exercise, []).append(q)
    for entry in recipe.entries:
        eid = entry.exercise.spec.id
        code(show_source(eid), grade_id("show", eid), locked=True)
        for index, q in enumerate(by_exercise.get(eid, ())):
            head = f"# ({question_letter(index)}) " + t["answer"].format(var=q.variable, example=_example(q, lang))
            code(f"{head}\n{solution_source(q.variable, q.qid)}", grade_id("answer", q.qid), solution=True)
            code(test_source(q.qid), grade_id("test", q.qid), grade=True, locked=True, points=q.points)
    md(t["end"], "end")
    nb = v4.new_notebook(cells=cells)
    nb.nbformat_minor = 5
    nb.metadata = {"kernelspec": dict(KERNELSPEC), "language_info": {"name": "python"},
                   "exgen": {"set": recipe.id, "language": lang}}
    return nb


def _original_exercise_id(entry) -> str:
    for ex in entry.bank.exercises:
        if ex.where == entry.exercise.where:
            return ex.id
    return entry.exercise.id


class _BlockDumper(yaml.SafeDumper):
    """Multi-line strings (statements, templates) as YAML literal blocks, as a person writes them."""


def _str_representer(dumper, value: str):
    style = "|" if "\n" in value else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)


_BlockDumper.add_representer(str, _str_representer)


def trimmed_bank(src: Path, keep: set[str]) -> str:
    """The bank at `src` with only the exercises `keep`: a kernel compiles just what it needs
    (a whole bank costs a notebook about a second of schema checks and template compiles)."""
    data = yaml.safe_load(Path(src).read_text(encoding="utf-8-sig"))
    data["exercises"] = [e for e in data.get("exercises", []) if isinstance(e, dict) and e.get("id") in keep]
    return (f"# Written by `exgen nbgrader` from {Path(src).name}: the exercises this assignment uses.\n"
            + yaml.dump(data, Dumper=_BlockDumper, allow_unicode=True, sort_keys=False, width=100))


def set_files(recipe: SetRecipe) -> tuple[str, dict[str, str]]:
    """The set recipe as a YAML text that names local banks, and those banks (file name ->
    YAML text, each trimmed to the exercises the set uses)."""
    names: dict[Path, str] = {}
    used: dict[Path, set[str]] = {}
    exercises = []
    for entry in recipe.entries:
        src = Path(entry.bank.file)
        if src not in names:
            stem = re.sub(r"[^A-Za-z0-9_-]+", "_", src.stem)
            name, n = f"exgen_bank_{stem}.yaml", 1
            while name in names.values():
                n += 1
                name = f"exgen_bank_{stem}_{n}.yaml"
            names[src] = name
        original = _original_exercise_id(entry)
        used.setdefault(src, set()).add(original)
        spec = entry.exercise.spec
        item = {"bank": names[src], "exercise": original, "id": spec.id,
                "points": {qid: json_number(float(q.get("points", 1))) for qid, q in spec.questions.items()}}
        exercises.append(item)
    # a set made of several banks has an id like "routh+ess", which a set file cannot spell:
    # the file gets a spelled-out id, and the runtime seeds with the real one (the data file's)
    set_id = re.sub(r"[^A-Za-z0-9_.-]+", "-", recipe.id).strip("-.") or "set"
    doc = {"set": set_id, "title": dict(recipe.title), "languages": list(recipe.languages),
           "exercises": exercises}
    text = ("# Written by `exgen nbgrader`: the set of this assignment, with its banks beside it.\n"
            + yaml.safe_dump(doc, allow_unicode=True, sort_keys=False, width=100))
    banks = {names[src]: trimmed_bank(src, used[src]) for src in names}
    return text, banks


def config_text(course_id: str) -> str:
    return f'''# nbgrader configuration written by `exgen nbgrader` (edit freely: it is not rewritten).
c = get_config()  # noqa: F821 - provided by nbgrader

c.CourseDirectory.course_id = {course_id!r}
# a notebook draws the student's variants and grades each answer in a bounded worker; the
# first cell pays the imports (SymPy): generous on a loaded machine
c.ExecutePreprocessor.timeout = {CELL_TIMEOUT}
# a student who deleted a test cell gets it back (and graded) instead of losing the points silently
c.OverwriteCells.add_missing_cells = True
# nbgrader scores any stderr output of a test cell as 0: drop Python warnings from stderr
c.IgnorePattern.enabled = True
c.IgnorePattern.pattern = r".*(Warning|warn\\().*"
# files a student submits beside the notebook are copied into the folder the kernel runs in,
# first on its import path: Python code there would replace the grading library itself
c.CourseDirectory.ignore = [".ipynb_checkpoints", "*.pyc", "__pycache__", "feedback",
                            "*.py", "*.so", "*.pth"]
# nbgrader 0.9 stops autograding a notebook whose test cell was deleted together with the
# answer cell before it; exgen's RestoreMissingCells puts such a test cell back instead
from exgen.nbgrader.cells import RestoreMissingCells  # noqa: E402
from nbgrader.preprocessors import CheckCellMetadata, ClearOutput, DeduplicateIds, OverwriteKernelspec  # noqa: E402

c.Autograde.sanitize_preprocessors = [ClearOutput, DeduplicateIds, OverwriteKernelspec, RestoreMissingCells,
                                      CheckCellMetadata]
'''


def write_files(folder: Path, name: str, recipe: SetRecipe, *, seed: str, lang: str,
                questions: list[QuestionCell], id_format: dict | None = None) -> list[Path]:
    """The notebook and its data files, in `folder` (a staging folder: see exgen.nbgrader.command)."""
    import nbformat

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    set_text, banks = set_files(recipe)
    data = assignment_data(
        assignment=name, set_id=recipe.id, seed=seed, lang=lang,
        questions={q.qid: {"exercise": q.exercise, "variable": q.variable, "points": json_number(q.points)}
                   for q in questions},
        id_format=id_format,
    )
    nb = build_notebook(recipe, questions, lang, {})
    nbformat.validate(nb)
    _validate_nbgrader(nb)
    written = [atomic_write_text(folder / fname, text) for fname, text in sorted(banks.items())]
    written.append(atomic_write_text(folder / SET_FILE, set_text))
    written.append(atomic_write_text(folder / DATA_FILE, data_text(data)))
    written.append(atomic_write_text(folder / f"{name}.ipynb", nbformat.writes(nb, version=4)))
    return written


def install(staged: list[Path], target: Path) -> list[Path]:
    """Copy the staged files into `target` (each written atomically, the notebook last, so that
    it never names banks that are not there yet); then drop the banks an earlier run wrote
    there that this one does not use."""
    target.mkdir(parents=True, exist_ok=True)
    out = [atomic_write_bytes(target / p.name, p.read_bytes()) for p in staged]
    names = {p.name for p in staged}
    for old in target.glob("exgen_bank_*.yaml"):
        if old.name not in names:
            old.unlink()
    return out


def _validate_nbgrader(nb) -> None:
    """nbgrader's own metadata check, when nbgrader is installed here (it need not be: the
    instructor may run nbgrader elsewhere)."""
    try:
        from nbgrader.nbgraderformat import MetadataValidator
    except ImportError:
        return
    MetadataValidator().validate_nb(nb)
