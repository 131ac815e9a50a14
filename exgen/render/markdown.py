"""Markdown: per language, a problem sheet and a solutions sheet per student.

Files: `DIR/<lang>/problems/<student>.md`, `DIR/<lang>/solutions/<student>.md`, and the PNG
figures they link (`DIR/figures/<student>/...`, see `exgen.render.plots`). Math stays in
`$...$` / `$$...$$` (GitHub, GitLab, Jupyter and pandoc render it); tables are pipe tables
with LaTeX cells in `$...$`.
"""

from __future__ import annotations

import re
from pathlib import Path

from exgen.render import plots
from exgen.render.common import (atomic_write_text, format_points, label, languages, pick, prompt_of,
                                 question_id, question_letter, safe_stem, sheet_access_code,
                                 statement_figures, student_title)
from exgen.render.needs import Needs
from exgen.render.sheets import SHEETS, sheet_lines
from exgen.render.richtext import inline_markdown, markdown_cell, to_markdown
from exgen.model.variant import Figure, ProblemSet, StudentSheet, Table, Variant

NEEDS = Needs(figures=True)

_MD_SPECIALS = re.compile(r"([\\`*_\[\]<>#|$])")


def md_escape(text: str) -> str:
    """Plain text (names, ids, oracle details) safe in Markdown prose."""
    return _MD_SPECIALS.sub(r"\\\1", " ".join(str(text).split()))


def _cell_math(latex: str) -> str:
    latex = " ".join(latex.split())
    return f"${latex}$".replace("|", "\\|") if latex else ""


def table_markdown(table: Table, lang: str) -> str:
    """A pipe table: a label column, the cells (padded), and a note column if any row has one."""
    width = max((len(row.cells) for row in table.rows), default=0)
    has_notes = any(row.note for row in table.rows)
    header = list(table.header or ())
    if len(header) == width + 1:
        label_head, cell_heads = header[0], header[1:]
    else:
        label_head, cell_heads = "", header[:width]
    cell_heads += [""] * (width - len(cell_heads))
    head = [_cell_math(label_head)] + [_cell_math(h) for h in cell_heads]
    if has_notes:
        head.append(md_escape(label(lang, "note")))
    lines = []
    if table.caption:
        lines += [f"*{inline_markdown(pick(table.caption, lang))}*", ""]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "|".join([" ---: "] + [" :---: "] * width + ([" --- "] if has_notes else [])) + "|")
    for row in table.rows:
        cells = [_cell_math(c) for c in row.cells] + [""] * (width - len(row.cells))
        line = [_cell_math(row.label)] + cells
        if has_notes:
            line.append(markdown_cell(pick(row.note, lang)) if row.note else "")
        lines.append("| " + " | ".join(line) + " |")
    return "\n".join(lines)


def _figure_markdown(sheet: StudentSheet, variant: Variant, figure: Figure, lang: str,
                     langs: tuple[str, ...]) -> str:
    rel = plots.figure_relpath(sheet.student, variant, figure, lang, langs)
    caption = inline_markdown(pick(figure.caption, lang))
    alt = re.sub(r"[\[\]]", "", caption.replace("$", "")) or figure.name
    out = f"![{alt}](../../{rel})"
    if caption:
        out += f"\n\n*{label(lang, 'figure')}:* {caption}"
    return out


def _prefixed(prefix: str, body: str) -> str:
    """`**(a)** text`; a body starting with a list gets the prefix on a line of its own."""
    if not body or body.startswith("- ") or body.startswith("$$"):
        return f"{prefix}\n\n{body}" if body else prefix
    return f"{prefix} {body}"


def sheet_header(pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> list[str]:
    """The lines atop a sheet: the set's title and the sheet's name, the student, the variants."""
    title = inline_markdown(pick(pset.title, lang)) or md_escape(pset.id)
    keys = ", ".join(f"{md_escape(v.exercise)} `{v.key}`" for v in sheet.variants if v.key)
    out = [
        f"# {title} — {label(lang, which)}",
        "",
        f"**{label(lang, 'student')}:** {md_escape(student_title(sheet.student))}",
    ]
    code = sheet_access_code(pset, sheet.student)
    if code:
        out[-1] += "  "
        out.append(f"**{label(lang, 'access_code')}:** `{code}`")
    if keys:
        out[-1] += "  "
        out.append(f"**{label(lang, 'variants')}:** {keys}")
    return out


def statement_blocks(variant: Variant, number: int, lang: str) -> list[str]:
    """The Markdown blocks of an exercise's statement: its numbered title, its text, its tables
    (figures are linked or embedded by each renderer its own way)."""
    out = [f"## {number}. {inline_markdown(pick(variant.title, lang))}"]
    body = to_markdown(pick(variant.statement, lang))
    if body:
        out.append(body)
    out += [table_markdown(table, lang) for table in variant.tables]
    return out


def _statement(sheet, variant: Variant, number: int, lang: str, langs) -> list[str]:
    out = []
    for block in statement_blocks(variant, number, lang):
        out += [block, ""]
    for figure in statement_figures(variant):
        out += [_figure_markdown(sheet, variant, figure, lang, langs), ""]
    return out


def question_markdown(question, index: int, lang: str) -> str:
    """`**(a)** prompt`: a question's letter and prompt (a prompt that opens with a list or
    display math goes on the lines below); each sheet adds its own tail."""
    return _prefixed(f"**({question_letter(index)})**", to_markdown(prompt_of(question, lang)))


class _Markdown:
    """The pieces of a sheet in Markdown (see exgen.render.sheets)."""

    header = staticmethod(sheet_header)
    statement = staticmethod(_statement)
    escape = staticmethod(md_escape)
    inline = staticmethod(inline_markdown)
    block = staticmethod(to_markdown)
    table = staticmethod(table_markdown)
    figure = staticmethod(_figure_markdown)

    @staticmethod
    def question(variant: Variant, q, index: int, lang: str) -> str:
        tail = f"*({format_points(q.points, lang)} · `{question_id(variant, q)}`)*"
        return question_markdown(q, index, lang) + " " + tail

    @staticmethod
    def heading(text: str, level: int) -> str:
        return f"{'#' * (level + 2)} {text}"

    @staticmethod
    def answer(solution: str, lang: str) -> str:
        return _prefixed(f"*{label(lang, 'answer')}:*", solution)

    @staticmethod
    def verified(checks: str, lang: str) -> str:
        return f"*{label(lang, 'verified')}:* {checks}"


def _sheet(pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> str:
    return "\n".join(sheet_lines(_Markdown, pset, sheet, lang, which)).rstrip("\n") + "\n"


def render_problems(pset: ProblemSet, sheet: StudentSheet, lang: str) -> str:
    return _sheet(pset, sheet, lang, "problems")


def render_solutions(pset: ProblemSet, sheet: StudentSheet, lang: str) -> str:
    return _sheet(pset, sheet, lang, "solutions")


def write(pset: ProblemSet, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    written = plots.write(pset, out_dir)
    for lang in languages(pset):
        for sheet in pset.sheets:
            stem = safe_stem(sheet.student.id)
            for which in SHEETS:
                written.append(atomic_write_text(out_dir / lang / which / f"{stem}.md",
                                                 _sheet(pset, sheet, lang, which)))
    return written
