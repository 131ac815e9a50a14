"""Jupyter notebooks: one per student per language (nbformat v4, kernel python3).

File: `DIR/<lang>/notebooks/<student>.ipynb`. Cells: a header (set, student, variants), how
to answer and check, a setup cell (`answers = {}` and a `grader.notebook.SelfCheck` holding
this student's own answer specs, packed: no other student's, no seed), then per exercise a
markdown cell with the statement (tables as Markdown, statement figures as cell attachments so
the notebook travels alone) and per question a markdown cell with the prompt and a code cell
`answers["<exercise>.<question>"] = ""` followed by its self-check; the last cell writes the
answers to `answers-<student>.csv`, which `grader grade key.json` reads. Cell ids are derived
from the ids of the set, so the same ProblemSet gives the same bytes.
"""

from __future__ import annotations

import base64
import copy
import json
import re
from pathlib import Path

from exgen.model.errors import UserError
from exgen.model.variant import ProblemSet, StudentSheet
from exgen.render import plots
from exgen.render.common import (
    atomic_write_text,
    format_points,
    label,
    languages,
    pick,
    prompt_of,
    question_id,
    question_letter,
    safe_stem,
    statement_figures,
)
from exgen.render.markdown import sheet_header, statement_blocks
from exgen.render.needs import Needs
from exgen.render.richtext import inline_markdown, to_markdown

NEEDS = Needs()

NBFORMAT_MINOR = 5
KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}


class _Ids:
    """Unique nbformat cell ids (letters, digits, - and _; at most 64 characters)."""

    def __init__(self):
        self.seen: set[str] = set()

    def __call__(self, *parts: str) -> str:
        base = re.sub(r"[^A-Za-z0-9_-]+", "-", "-".join(parts)).strip("-")[:56] or "cell"
        cid, n = base, 1
        while cid in self.seen:
            n += 1
            cid = f"{base}-{n}"
        self.seen.add(cid)
        return cid


def own_specs(sheet: StudentSheet) -> dict[str, dict]:
    """This student's answer specs, as in the key (question id -> spec)."""
    from grader.key import json_number

    specs = {}
    for variant in sheet.variants:
        for q in variant.questions:
            spec = copy.deepcopy(dict(q.answer))
            spec["id"] = question_id(variant, q)
            spec["points"] = json_number(q.points)
            specs[spec["id"]] = spec
    return specs


def _setup_source(sheet: StudentSheet, lang: str) -> str:
    from grader.notebook import pack_specs

    return (f"# {label(lang, 'own_data')}\nfrom grader.notebook import SelfCheck\n\n"
            f"answers = {{}}\nsheet = SelfCheck({json.dumps(sheet.student.id)}, {json.dumps(lang)}, "
            f"{json.dumps(pack_specs(own_specs(sheet)))})")


def build(pset: ProblemSet, sheet: StudentSheet, lang: str, out_dir: Path | None = None):
    """The nbformat NotebookNode of one student in one language."""
    from nbformat import v4

    langs = languages(pset)
    ids = _Ids()
    sid = sheet.student.id
    cells = [
        v4.new_markdown_cell("\n".join(sheet_header(pset, sheet, lang, "problems")), id=ids("header")),
    ]
    how = [label(lang, "how_to"), "", label(lang, "check")]
    cells.append(v4.new_markdown_cell("\n".join(how), id=ids("how-to")))
    cells.append(v4.new_code_cell(_setup_source(sheet, lang), id=ids("setup")))
    for number, variant in enumerate(sheet.variants, 1):
        try:
            parts = statement_blocks(variant, number, lang)
            attachments = {}
            for figure in statement_figures(variant):
                rel = plots.figure_relpath(sheet.student, variant, figure, lang, langs)
                name = rel.rsplit("/", 1)[-1]
                if out_dir is not None and (Path(out_dir) / rel).exists():
                    png = (Path(out_dir) / rel).read_bytes()
                    attachments[name] = {"image/png": base64.b64encode(png).decode("ascii")}
                    link = f"attachment:{name}"
                else:
                    link = f"../../{rel}"
                caption = inline_markdown(pick(figure.caption, lang))
                parts.append(f"![{figure.name}]({link})" + (f"\n\n*{caption}*" if caption else ""))
            cell = v4.new_markdown_cell("\n\n".join(parts), id=ids(variant.exercise, "statement"))
            if attachments:
                cell["attachments"] = attachments
            cells.append(cell)
            for index, q in enumerate(variant.questions):
                qid = question_id(variant, q)
                prompt = to_markdown(prompt_of(q, lang))
                head = f"**({question_letter(index)})**"
                text = f"{head}\n\n{prompt}" if prompt.startswith(("- ", "$$")) else f"{head} {prompt}"
                text += f" *({format_points(q.points, lang)})*"
                cells.append(v4.new_markdown_cell(text, id=ids(qid, "prompt")))
                kind = str(q.answer.get("type", "")) if isinstance(q.answer, dict) else ""
                comment = f"# {label(lang, 'answer_here')}" + (f" ({kind})" if kind else "")
                code = f'answers["{qid}"] = ""  {comment}\nsheet.check("{qid}", answers)'
                cells.append(v4.new_code_cell(code, id=ids(qid, "answer")))
        except UserError as err:
            raise UserError(err.message, where=f"exercise {variant.exercise} ({lang})") from None
    cells.append(v4.new_markdown_cell(label(lang, "save"), id=ids("save-how")))
    cells.append(v4.new_code_cell("sheet.save(answers)", id=ids("save")))
    nb = v4.new_notebook(cells=cells)
    nb.nbformat_minor = NBFORMAT_MINOR
    nb.metadata = {
        "kernelspec": dict(KERNELSPEC),
        "language_info": {"name": "python"},
        "exgen": {"set": pset.id, "student": sid, "language": lang},
    }
    return nb


def write(pset: ProblemSet, out_dir: Path) -> list[Path]:
    import nbformat

    out_dir = Path(out_dir)
    written: list[Path] = []
    wanted = {
        (sheet.student.id, v.exercise, f.name)
        for sheet in pset.sheets
        for v in sheet.variants
        for f in statement_figures(v)
    }
    if wanted:
        written += plots.write(pset, out_dir, figures=wanted)
    for lang in languages(pset):
        for sheet in pset.sheets:
            nb = build(pset, sheet, lang, out_dir)
            nbformat.validate(nb)
            text = nbformat.writes(nb, version=4)
            path = out_dir / lang / "notebooks" / f"{safe_stem(sheet.student.id)}.ipynb"
            written.append(atomic_write_text(path, text))
    return written
