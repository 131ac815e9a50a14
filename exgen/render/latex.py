"""LaTeX: per language, per student, a problem sheet and a solutions sheet.

Files: `DIR/<lang>/tex/<student>-problems.tex` and `DIR/<lang>/tex/<student>-solutions.tex`
(compiled by `exgen.render.pdf` next to them), and the PNG figures they include
(`DIR/figures/...`, relative paths, so compile from the tex folder).

Written for pdflatex with packages of texlive-latex-base and lmodern (inputenc,
fontenc, lmodern, amsmath, amssymb, array, graphicx, geometry; babel brazilian for Portuguese
only when its file is installed). The reproducibility primitives (`\\pdftrailerid{}`,
`\\pdfinfoomitdate`, `\\pdfsuppressptexinfo`) are guarded, so the files also compile with
engines that lack them. Routh arrays are tabulars with a rule after the row labels.
"""

from __future__ import annotations

from pathlib import Path

from exgen.render import plots
from exgen.render.common import (atomic_write_text, format_points, label, languages, pick, prompt_of,
                                 question_id, question_letter, safe_stem, sheet_access_code,
                                 statement_figures, student_title)
from exgen.render.needs import Needs
from exgen.render.sheets import SHEETS, sheet_lines
from exgen.render.richtext import escape_latex, inline_latex, latex_math, to_latex
from exgen.model.variant import Figure, ProblemSet, StudentSheet, Table, Variant

NEEDS = Needs(figures=True)

FIGURE_WIDTH = r"0.6\linewidth"
NOTE_WIDTH = "5.2cm"


def preamble(lang: str) -> str:
    lines = [
        r"\documentclass[11pt,a4paper]{article}",
        r"\ifdefined\pdftrailerid \pdftrailerid{}\fi",
        r"\ifdefined\pdfinfoomitdate \pdfinfoomitdate=1\relax\fi",
        r"\ifdefined\pdfsuppressptexinfo \pdfsuppressptexinfo=-1\relax\fi",
        r"\usepackage[utf8]{inputenc}",
        r"\usepackage[T1]{fontenc}",
        r"\usepackage{lmodern}",
        r"\usepackage{textcomp}",
        r"\usepackage[a4paper,margin=2.2cm]{geometry}",
        r"\usepackage{amsmath,amssymb}",
        r"\usepackage{array}",
        r"\usepackage{graphicx}",
    ]
    if lang == "pt":
        lines.append(r"\IfFileExists{brazilian.ldf}{\usepackage[brazilian]{babel}}{}")
    lines += [
        r"\setlength{\parindent}{0pt}",
        r"\setlength{\parskip}{0.5\baselineskip plus 2pt}",
        r"\newcommand{\exgenfig}[2]{\begin{center}\includegraphics[width=" + FIGURE_WIDTH
        + r"]{#1}\par{\small #2}\end{center}}",
    ]
    return "\n".join(lines)


def _math(cell: str) -> str:
    cell = " ".join(cell.split())
    return f"${latex_math(cell)}$" if cell else ""


def table_latex(table: Table, lang: str) -> str:
    """A tabular: row labels, a vertical rule, centred math cells, an optional note column."""
    width = max((len(row.cells) for row in table.rows), default=0)
    has_notes = any(row.note for row in table.rows)
    spec = "r|" + "c" * width
    if has_notes:
        spec += r">{\raggedright\arraybackslash\footnotesize}p{" + NOTE_WIDTH + "}"
    lines = [r"\begin{center}"]
    if table.caption:
        lines.append(r"\textit{" + inline_latex(pick(table.caption, lang)) + r"}\par\smallskip")
    lines += [r"\renewcommand{\arraystretch}{1.4}", r"\begin{tabular}{" + spec + "}"]
    header = list(table.header or ())
    if any(h.strip() for h in header):
        if len(header) == width + 1:
            label_head, cell_heads = header[0], header[1:]
        else:
            label_head, cell_heads = "", header[:width]
        cell_heads += [""] * (width - len(cell_heads))
        head = [_math(label_head) or "{}"] + [_math(h) for h in cell_heads]
        if has_notes:
            head.append(r"\textit{" + escape_latex(label(lang, "note")) + "}")
        lines.append(" & ".join(head) + r" \\ \hline")
    for row in table.rows:
        cells = [_math(c) for c in row.cells] + [""] * (width - len(row.cells))
        line = [_math(row.label) or "{}"] + cells
        if has_notes:
            line.append(inline_latex(pick(row.note, lang)) if row.note else "")
        lines.append(" & ".join(line) + r" \\")
    lines += [r"\end{tabular}", r"\end{center}"]
    return "\n".join(lines)


def _figure_latex(sheet: StudentSheet, variant: Variant, figure: Figure, lang: str,
                  langs: tuple[str, ...]) -> str:
    rel = plots.figure_relpath(sheet.student, variant, figure, lang, langs)
    stem, _, ext = f"../../{rel}".rpartition(".")
    # `{stem}.png`: a file name with several dots stays one name for graphicx
    path = "{" + stem + "}." + ext
    caption = inline_latex(pick(figure.caption, lang))
    if caption:
        caption = r"\textit{" + escape_latex(label(lang, "figure")) + ":} " + caption
    return r"\exgenfig{" + path + "}{" + caption + "}"


def _header(pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> list[str]:
    title = inline_latex(pick(pset.title, lang)) or escape_latex(pset.id)
    out = [
        r"\begin{center}",
        r"{\Large\bfseries " + title + " --- " + escape_latex(label(lang, which)) + r"}\par\medskip",
        escape_latex(label(lang, "student")) + ": " + escape_latex(student_title(sheet.student))
        + r"\par",
    ]
    code = sheet_access_code(pset, sheet.student)
    if code:
        out.append(escape_latex(label(lang, "access_code")) + r": \texttt{" + code + r"}\par")
    keys = ", ".join(
        escape_latex(v.exercise) + r"~\texttt{" + escape_latex(v.key) + "}"
        for v in sheet.variants
        if v.key
    )
    if keys:
        out.append(r"{\small " + escape_latex(label(lang, "variants")) + ": " + keys + r"}\par")
    out.append(r"\end{center}")
    return out


def _statement(sheet, variant: Variant, number: int, lang: str, langs) -> list[str]:
    out = [r"\section*{" + f"{number}." + r"\quad " + inline_latex(pick(variant.title, lang)) + "}", ""]
    body = to_latex(pick(variant.statement, lang))
    if body:
        out += [body, ""]
    for table in variant.tables:
        out += [table_latex(table, lang), ""]
    for figure in statement_figures(variant):
        out += [_figure_latex(sheet, variant, figure, lang, langs), ""]
    return out


def _question(variant: Variant, q, index: int, lang: str) -> str:
    prompt = to_latex(prompt_of(q, lang))
    tail = (r"{\small(" + escape_latex(format_points(q.points, lang)) + r" $\cdot$ \texttt{"
            + escape_latex(question_id(variant, q)) + "})}")
    return r"\textbf{(" + question_letter(index) + ")} " + prompt + " " + tail


class _Latex:
    """The pieces of a sheet in LaTeX (see exgen.render.sheets)."""

    header = staticmethod(_header)
    statement = staticmethod(_statement)
    question = staticmethod(_question)
    escape = staticmethod(escape_latex)
    inline = staticmethod(inline_latex)
    block = staticmethod(to_latex)
    table = staticmethod(table_latex)
    figure = staticmethod(_figure_latex)

    @staticmethod
    def heading(text: str, level: int) -> str:
        return "\\" + "sub" * level + "section*{" + text + "}"

    @staticmethod
    def answer(solution: str, lang: str) -> str:
        return r"\textit{" + escape_latex(label(lang, "answer")) + ":} " + solution

    @staticmethod
    def verified(checks: str, lang: str) -> str:
        return r"{\small\textit{" + escape_latex(label(lang, "verified")) + ":} " + checks + "}"


def _document(pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> str:
    out = [
        f"% exgen: set {pset.id}, student {sheet.student.id}, {which}, {lang}".replace("\n", " "),
        preamble(lang),
        r"\begin{document}",
        "",
    ]
    out += sheet_lines(_Latex, pset, sheet, lang, which)
    out += [r"\end{document}"]
    return "\n".join(out) + "\n"


def render(pset: ProblemSet, sheet: StudentSheet, lang: str, which: str) -> str:
    """The .tex source of one sheet; `which` is "problems" or "solutions"."""
    return _document(pset, sheet, lang, which)


def tex_paths(pset: ProblemSet, out_dir: Path) -> list[Path]:
    """Every .tex path `write` produces, in its order."""
    out_dir = Path(out_dir)
    return [
        out_dir / lang / "tex" / f"{safe_stem(sheet.student.id)}-{which}.tex"
        for lang in languages(pset)
        for sheet in pset.sheets
        for which in SHEETS
    ]


def write(pset: ProblemSet, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    written = plots.write(pset, out_dir)
    for lang in languages(pset):
        for sheet in pset.sheets:
            stem = safe_stem(sheet.student.id)
            for which in SHEETS:
                path = out_dir / lang / "tex" / f"{stem}-{which}.tex"
                written.append(atomic_write_text(path, _document(pset, sheet, lang, which)))
    return written
