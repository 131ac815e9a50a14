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

Weights (:func:`weights`): whole numbers, one factor for the whole exercise, so that each key
question's fields weigh in proportion to its points. The variant id ``[exgen <exercise>-<key>]``
opens the question text: the quiz Responses report carries it back in its "Question N" column
(the question summary), which is how ``grader grade`` finds the variant an attempt drew.

Cloze syntax as Moodle's parser reads it (question/type/multianswer/questiontype.php): an
answer or feedback ends at an unescaped ``~``, ``#`` or ``}``; after ``html_entity_decode`` only
``\}`` and ``\#`` lose their backslash, so those two are escaped, every other character is
written as HTML entities decode it back, and ``~`` (which cannot be escaped) is written as
``∼``. Known wrong answers become wrong-answer alternatives with their feedback where the field
type can express them. Math is written for Moodle's MathJax filter: ``\( ... \)`` inline,
``\[ ... \]`` display. The general feedback is the worked solution, with the figures embedded
as base64 PNG files (``@@PLUGINFILE@@/name.png``).
"""

from __future__ import annotations

import base64
import html
import re
from fractions import Fraction
from pathlib import Path

from exgen.render import plots
from exgen.render.common import atomic_write_text, label, languages, pick
from exgen.render.needs import Needs
from exgen.render.richtext import Node, parse_blocks, parse_inline
from exgen.model.variant import ProblemSet, StudentSheet, Table, Variant
from grader.answers import answer_type, asking

NEEDS = Needs(whole_set=True, variants=True)

# the factor of an exercise's weights is looked for up to this (points are small fractions)
MAX_FACTOR = 1000


# ---------------------------------------------------------------------------- rich text -> HTML


def _html_nodes(nodes: tuple[Node, ...]) -> str:
    out = []
    for node in nodes:
        if node.kind == "text":
            out.append(html.escape(node.value, quote=False))
        elif node.kind == "math":
            out.append(f"\\({html.escape(node.value, quote=False)}\\)")
        elif node.kind == "display":
            out.append(f"\\[{html.escape(node.value, quote=False)}\\]")
        elif node.kind == "bold":
            out.append(f"<strong>{_html_nodes(node.children)}</strong>")
    return "".join(out)


def rich_to_html(text: str) -> str:
    parts = []
    for kind, value in parse_blocks(text):
        if kind == "para":
            parts.append(f"<p>{_html_nodes(parse_inline(value))}</p>")
        else:
            items = "".join(f"<li>{_html_nodes(parse_inline(item))}</li>" for item in value)
            parts.append(f"<ul>{items}</ul>")
    return "\n".join(parts)


def _inline_html(text: str) -> str:
    return " ".join(_html_nodes(parse_inline(v if isinstance(v, str) else " ".join(v)))
                    for _, v in parse_blocks(text))


def table_html(table: Table, lang: str) -> str:
    rows = []
    if table.header and any(h.strip() for h in table.header):
        rows.append("<tr>" + "<th></th>" + "".join(f"<th>\\({html.escape(h)}\\)</th>" for h in table.header) + "</tr>")
    for row in table.rows:
        cells = "".join(f"<td>\\({html.escape(c)}\\)</td>" for c in row.cells)
        note = f"<td><em>{_inline_html(pick(row.note, lang))}</em></td>" if row.note else ""
        rows.append(f"<tr><th>\\({html.escape(row.label)}\\)</th>{cells}{note}</tr>")
    caption = f"<caption>{_inline_html(pick(table.caption, lang))}</caption>" if table.caption else ""
    return f'<table border="1" cellpadding="4">{caption}{"".join(rows)}</table>'


# ---------------------------------------------------------------------------- answer fields


def variant_id(variant: Variant) -> str:
    """The id of a variant in the key and in Moodle (its question's idnumber)."""
    return f"{variant.exercise}-{variant.key}"


def variant_marker(variant: Variant) -> str:
    """The text that opens a variant's question, read back from the Responses report."""
    return f"[exgen {variant_id(variant)}]"


def _cloze_escape(text: str) -> str:
    r"""Text inside a Cloze answer or feedback: HTML entities for what the HTML editor and
    ``html_entity_decode`` read, ``\}`` and ``\#`` for the two escapes Moodle undoes, and
    ``~`` (an unescapable separator) as ``∼``."""
    text = html.escape(text.replace("~", "∼"), quote=False)
    return text.replace("}", "\\}").replace("#", "\\#")


def _feedback(text: str) -> str:
    r"""A field's feedback: the key's rich text as HTML (math in ``\( \)``), written so that
    Moodle's decoding gives that HTML back."""
    return _cloze_escape(_inline_html(text)) if text else ""


def _num(x: float) -> str:
    return repr(round(x, 12)) if x != int(x) or abs(x) > 1e15 else str(int(x))


def _alternatives(field) -> list[str]:
    if isinstance(field, asking.Numerical):
        alts = [f"%100%{_num(field.value)}:{_num(field.tolerance)}"]
        return alts + [f"%0%{_num(w)}:{_num(tol)}#{_feedback(fb)}" for w, tol, fb in field.wrong]
    if isinstance(field, asking.ShortAnswer):
        alts = [f"%100%{_cloze_escape(r)}" for r in field.right]
        return alts + [f"%0%{_cloze_escape(w)}#{_feedback(fb)}" for w, fb in field.wrong]
    return [("%100%" if right else "%0%") + _cloze_escape(_inline_html(text))
            + (f"#{_feedback(fb)}" if fb else "") for text, right, fb in field.options]


def cloze_field(field, weight: int) -> str:
    """One answer field in Cloze syntax, worth ``weight``."""
    if isinstance(field, asking.Numerical):
        kind = "NUMERICAL"
    elif isinstance(field, asking.ShortAnswer):
        kind = "SHORTANSWER"
    else:
        kind = "MULTICHOICE_V" if field.vertical else "MULTICHOICE"
    return "{" + f"{weight}:{kind}:" + "~".join(_alternatives(field)) + "}"


def weights(points, field_counts) -> list[list[int]]:
    """Whole-number weights for the fields of an exercise's questions: question q (worth
    ``points[q]``, with ``field_counts[q]`` fields) gets ``F·points[q]`` in all, split as evenly
    as whole numbers allow, with the smallest factor F that makes every total whole and at
    least one per field."""
    exact = [Fraction(p).limit_denominator(1000) for p in points]
    if any(p <= 0 for p in exact):
        raise ValueError("a question worth no points cannot be weighted in Moodle")
    for factor in range(1, MAX_FACTOR + 1):
        totals = [factor * p for p in exact]
        if all(t.denominator == 1 and t >= n for t, n in zip(totals, field_counts)):
            out = []
            for t, n in zip(totals, field_counts):
                base, extra = divmod(int(t), n)
                out.append([base + (1 if i < extra else 0) for i in range(n)])
            return out
    raise ValueError(f"no whole weights up to a factor of {MAX_FACTOR} for points {points}")


def asked_questions(variant: Variant, lang: str) -> list[tuple[object, asking.Asked, list[int]]]:
    """Each question of the variant with how it is asked in ``lang`` and its fields' weights."""
    asked = [answer_type(q.answer.get("type")).moodle(q.answer, lang) for q in variant.questions]
    w = weights([q.points for q in variant.questions], [len(a.fields) for a in asked])
    return list(zip(variant.questions, asked, w))


def shown_text(text: str) -> str:
    """The plain text Moodle reports for a choice whose text is ``text`` (the option's HTML
    through html_to_text: tags dropped, entities decoded, math left in ``\\( \\)``)."""
    return html.unescape(re.sub(r"<[^>]*>", "", _inline_html(text))).strip()


def regrade_fields(variant: Variant, langs) -> dict[str, list[dict]]:
    """Question id -> its Moodle fields, in order: the weight and the spec that regrades the
    field's response; a choice's options carry the text Moodle reports in each language."""
    out: dict[str, list[dict]] = {}
    per_lang = {lang: asked_questions(variant, lang) for lang in langs}
    first = per_lang[langs[0]]
    for index, (q, asked, field_weights) in enumerate(first):
        items = []
        for k, (fld, weight) in enumerate(zip(asked.fields, field_weights)):
            spec = dict(fld.regrade)
            if isinstance(fld, asking.MultiChoice) and spec.get("type") == "choice" \
                    and all("label" in o for o in spec["options"]):
                spec["options"] = [
                    {"id": o["id"], "label": {lang: shown_text(per_lang[lang][index][1].fields[k].options[i][0])
                                              for lang in langs}}
                    for i, o in enumerate(spec["options"])]
            items.append({"weight": weight, "spec": spec})
        for lang in langs[1:]:
            if len(per_lang[lang][index][1].fields) != len(items):
                raise ValueError(f"{variant_id(variant)}: question {q.id} has a different number "
                                 f"of Moodle fields in {lang} and in {langs[0]}")
        out[q.id] = items
    return out


def _part(part) -> str:
    if isinstance(part, str):
        return html.escape(part, quote=False)
    return f"\\({html.escape(part.tex, quote=False)}\\)"


def answer_fields(asked: asking.Asked, field_weights: list[int]) -> str:
    """The Cloze text of one answer: its texts and math, and its fields with their weights."""
    weights_left = iter(field_weights)
    return "".join(cloze_field(p, next(weights_left))
                   if isinstance(p, (asking.Numerical, asking.ShortAnswer, asking.MultiChoice))
                   else _part(p) for p in asked.parts)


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
        title = _inline_html(pick(step.title, lang))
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
    for sheet in pset.sheets:
        for variant in sheet.variants:
            if variant.exercise not in by_exercise:
                exercises.append(variant.exercise)
                by_exercise[variant.exercise] = []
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


__all__ = ["write", "build", "answer_fields", "asked_questions", "cloze_field", "weights",
           "variant_id", "variant_marker", "regrade_fields", "shown_text", "rich_to_html"]
