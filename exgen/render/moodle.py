r"""Moodle XML (`DIR/moodle/<lang>.xml`): per exercise a question category holding one question
per pre-generated variant, as R/exams does for Moodle.

Each sheet of the ProblemSet is one variant (the pipeline draws `--variants N` pseudo-students
v001..vNNN for this format). A question is a Cloze ("multianswer") question: the statement,
then per part the answer's fields, as its answer type asks it (``grader.answers``: the type's
``moodle`` gives texts and NUMERICAL, SHORTANSWER or MULTICHOICE fields, several for one answer
when need be: an interval as its brackets and bounds, a polynomial or a transfer function as its
coefficients, a table as its entries, named gains one field each). An answer with no faithful
decomposition (a symbolic expression) is one text field that the question says is left for the
regrade with ``grader grade``.

Fields, weights, escaping and the variant id are exgen.render.cloze's (shared with the key).
Known wrong answers become wrong-answer alternatives with their feedback where the field type
can express them. The general feedback is the worked solution, with the figures embedded
as base64 PNG files (``@@PLUGINFILE@@/name.png``).
"""

from __future__ import annotations

import base64
import html
from pathlib import Path

from exgen.model.variant import ProblemSet, StudentSheet, Table, Variant
from exgen.render import plots
from exgen.render.cloze import (
    answer_fields,
    asked_questions,
    html_nodes,
    inline_html,
    variant_id,
    variant_marker,
)
from exgen.render.common import atomic_write_text, label, languages, pick
from exgen.render.needs import Needs
from exgen.render.richtext import parse_blocks, parse_inline

NEEDS = Needs(whole_set=True, variants=True)

# ---------------------------------------------------------------------------- rich text -> HTML


def rich_to_html(text: str) -> str:
    parts = []
    for kind, value in parse_blocks(text):
        if kind == "para":
            parts.append(f"<p>{html_nodes(parse_inline(value))}</p>")
        else:
            items = "".join(f"<li>{html_nodes(parse_inline(item))}</li>" for item in value)
            parts.append(f"<ul>{items}</ul>")
    return "\n".join(parts)


def table_html(table: Table, lang: str) -> str:
    rows = []
    if table.header and any(h.strip() for h in table.header):
        rows.append("<tr>" + "<th></th>" + "".join(f"<th>\\({html.escape(h)}\\)</th>" for h in table.header) + "</tr>")
    for row in table.rows:
        cells = "".join(f"<td>\\({html.escape(c)}\\)</td>" for c in row.cells)
        note = f"<td><em>{inline_html(pick(row.note, lang))}</em></td>" if row.note else ""
        rows.append(f"<tr><th>\\({html.escape(row.label)}\\)</th>{cells}{note}</tr>")
    caption = f"<caption>{inline_html(pick(table.caption, lang))}</caption>" if table.caption else ""
    return f'<table border="1" cellpadding="4">{caption}{"".join(rows)}</table>'


# ---------------------------------------------------------------------------- questions


def _figure_file(out_dir: Path, sheet: StudentSheet, variant: Variant, name: str, lang: str,
                 langs) -> tuple[str, str]:
    figure = next(f for f in variant.figures if f.name == name)
    rel = plots.figure_relpath(sheet.student, variant, figure, lang, langs)
    data = (out_dir / rel).read_bytes()
    fname = Path(rel).name
    return fname, base64.b64encode(data).decode("ascii")


def _question_xml(pset: ProblemSet, sheet: StudentSheet, variant: Variant, index: int, lang: str,
                  out_dir: Path, langs) -> str:
    files: dict[str, str] = {}

    def image(name: str) -> str:
        fname, data = _figure_file(out_dir, sheet, variant, name, lang, langs)
        files[fname] = data
        return f'<p><img src="@@PLUGINFILE@@/{fname}" alt="{html.escape(name)}"></p>'

    used_in_steps = {s.figure for s in variant.steps if s.figure}
    body = [f"<p><small>{html.escape(variant_marker(variant))}</small></p>",
            rich_to_html(pick(variant.statement, lang))]
    for table in variant.tables:
        body.append(table_html(table, lang))
    body += [image(f.name) for f in variant.figures if f.name not in used_in_steps]
    body.append("<ol type=\"a\">")
    for q, asked, field_weights in asked_questions(variant, lang):
        body.append(f"<li>{rich_to_html(pick(q.prompt, lang))}<p>{answer_fields(asked, field_weights)}</p></li>")
    body.append("</ol>")

    general = [f"<h4>{html.escape(label(lang, 'answers'))}</h4>", "<ol type=\"a\">"]
    general += [f"<li>{rich_to_html(pick(q.solution, lang))}</li>" for q in variant.questions]
    general.append("</ol>")
    if variant.steps:
        general.append(f"<h4>{html.escape(label(lang, 'steps'))}</h4>")
    for step in variant.steps:
        title = inline_html(pick(step.title, lang))
        if title:
            general.append(f"<h5>{title}</h5>")
        general.append(rich_to_html(pick(step.body, lang)))
        if step.table is not None:
            general.append(table_html(step.table, lang))
        if step.figure:
            general.append(image(step.figure))
    if variant.checks:
        general.append("<p><em>" + html.escape(label(lang, "verified")) + ": "
                       + html.escape("; ".join(c.name for c in variant.checks)) + "</em></p>")

    question_text = "\n".join(body)
    feedback_text = "\n".join(general)
    # files must sit in the element whose text refers to them
    q_files = {n: d for n, d in files.items() if f"@@PLUGINFILE@@/{n}" in question_text}
    f_files = {n: d for n, d in files.items() if f"@@PLUGINFILE@@/{n}" in feedback_text}
    name = f"{pick(variant.title, lang)} — {index:03d} [{variant.key}]"
    return (
        '  <question type="cloze">\n'
        f"    <name><text>{html.escape(name)}</text></name>\n"
        f'    <questiontext format="html"><text><![CDATA[{_cdata(question_text)}]]></text>'
        + "".join(f'<file name="{n}" path="/" encoding="base64">{d}</file>' for n, d in sorted(q_files.items()))
        + "</questiontext>\n"
        f'    <generalfeedback format="html"><text><![CDATA[{_cdata(feedback_text)}]]></text>'
        + "".join(f'<file name="{n}" path="/" encoding="base64">{d}</file>' for n, d in sorted(f_files.items()))
        + "</generalfeedback>\n"
        "    <penalty>0.3333333</penalty>\n"
        "    <hidden>0</hidden>\n"
        f"    <idnumber>{html.escape(variant_id(variant))}</idnumber>\n"
        "  </question>\n"
    )


def _cdata(text: str) -> str:
    return text.replace("]]>", "]]]]><![CDATA[>")


def build(pset: ProblemSet, lang: str, out_dir: Path) -> str:
    """The Moodle XML quiz file for one language (figures must already be drawn in out_dir)."""
    langs = languages(pset)
    exercises: list[str] = []
    by_exercise: dict[str, list[tuple[StudentSheet, Variant]]] = {}
    seen: set[str] = set()
    for sheet in pset.sheets:
        for variant in sheet.variants:
            if variant.exercise not in by_exercise:
                exercises.append(variant.exercise)
                by_exercise[variant.exercise] = []
            if variant_id(variant) not in seen:  # the same draw twice is one question
                seen.add(variant_id(variant))
                by_exercise[variant.exercise].append((sheet, variant))
    set_title = pick(pset.title, lang) or pset.id
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<quiz>"]
    for exercise in exercises:
        entries = by_exercise[exercise]
        title = pick(entries[0][1].title, lang) or exercise
        category = f"$course$/top/{set_title}/{title}".replace("<", "").replace(">", "")
        out.append('  <question type="category">\n'
                   f"    <category><text>{html.escape(category)}</text></category>\n"
                   f'    <info format="html"><text>{html.escape(exercise)}</text></info>\n'
                   "  </question>")
        for index, (sheet, variant) in enumerate(entries, 1):
            out.append(_question_xml(pset, sheet, variant, index, lang, out_dir, langs).rstrip("\n"))
    out.append("</quiz>")
    return "\n".join(out) + "\n"


def write(pset: ProblemSet, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    plots.write(pset, out_dir)  # the PNGs to embed
    written = []
    for lang in languages(pset):
        path = out_dir / "moodle" / f"{lang}.xml"
        atomic_write_text(path, build(pset, lang, out_dir))
        written.append(path)
    return written


__all__ = ["build", "rich_to_html", "table_html", "write"]
