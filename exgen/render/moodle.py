"""Moodle XML (`DIR/moodle/<lang>.xml`): per exercise a question category holding one question
per pre-generated variant, as R/exams does for Moodle.

Each sheet of the ProblemSet is one variant (the pipeline draws `--variants N` pseudo-students
v001..vNNN for this format). A question is a Cloze ("multianswer") question: the statement,
then one embedded answer field per part —

- number / integer: NUMERICAL with the key's tolerance (max(rtol·|x|, atol); 0 for integers);
- set (a stability range): for each interval, its lower and upper bound as NUMERICAL fields,
  an infinite bound as SHORTANSWER accepting `oo`, `inf`, `∞` (with the sign);
- assignments: one NUMERICAL field per name;
- choice / yes-no: MULTICHOICE;
- anything else (transfer functions, polynomials, expressions, lists, tables): SHORTANSWER with
  the exact answer text; Moodle compares strings, so such parts are better graded with
  `grader grade` from an exported response CSV — the question text says so.

Known wrong answers become wrong-answer alternatives with their feedback, where Moodle's field
type can express them (NUMERICAL and SHORTANSWER). The general feedback is the worked solution,
with the figures embedded as base64 PNG files (`@@PLUGINFILE@@/name.png`).
Math is written for Moodle's MathJax filter: `\\( ... \\)` inline, `\\[ ... \\]` display.
"""

from __future__ import annotations

import base64
import html
import re
from pathlib import Path
from typing import Any

import sympy

from exgen.render import plots
from exgen.render.common import atomic_write_text, label, languages, pick
from exgen.render.needs import Needs
from exgen.render.richtext import Node, parse_blocks, parse_inline
from exgen.model.variant import ProblemSet, StudentSheet, Table, Variant

# Characters with a meaning inside a Cloze field: escaped with a backslash in answers/feedback.
NEEDS = Needs(whole_set=True, variants=True)

_CLOZE_SPECIAL = re.compile(r"([}#~/\"\\=])")
_INFINITY_WORDS = ("oo", "inf", "∞", "infinity", "infinito")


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


def _cloze_text(text: str) -> str:
    return _CLOZE_SPECIAL.sub(r"\\\1", text)


def _feedback(spec: dict, lang: str, default: str = "") -> str:
    fb = spec.get("feedback")
    return _cloze_text(pick(fb, lang) if isinstance(fb, dict) else (fb or default))


def _value(text: Any) -> sympy.Expr:
    from grader.parse import parse_expr

    return parse_expr(str(text), imaginary=True)


def _float(x: sympy.Expr) -> float:
    return float(sympy.N(x, 17))


def _num(x: float) -> str:
    return repr(round(x, 12)) if x != int(x) or abs(x) > 1e15 else str(int(x))


def _tolerance(spec: dict, x: float, integer: bool = False) -> float:
    if integer:
        return 0.0
    rtol = float(spec.get("rtol", 1e-3))
    atol = float(spec.get("atol", 1e-9))
    return max(rtol * abs(x), atol)


def _numerical(spec: dict, value: sympy.Expr, points: int, lang: str, integer: bool = False,
               mistakes: list[tuple[sympy.Expr, str]] = ()) -> str:
    x = _float(value)
    alts = [f"%100%{_num(x)}:{_num(_tolerance(spec, x, integer))}"]
    for wrong, feedback in mistakes:
        w = _float(wrong)
        if abs(w - x) > 2 * _tolerance(spec, x, integer):
            alts.append(f"%0%{_num(w)}:{_num(_tolerance(spec, w, integer))}#{feedback}")
    return "{" + f"{points}:NUMERICAL:" + "~".join(alts) + "}"


def _shortanswer(right: list[str], points: int, mistakes: list[tuple[str, str]] = ()) -> str:
    alts = [f"%100%{_cloze_text(r)}" for r in right]
    alts += [f"%0%{_cloze_text(w)}#{fb}" for w, fb in mistakes if w not in right]
    return "{" + f"{points}:SHORTANSWER:" + "~".join(alts) + "}"


def _multichoice(options: list[tuple[str, bool, str]], points: int) -> str:
    alts = [("%100%" if ok else "%0%") + _cloze_text(text) + (f"#{fb}" if fb else "") for text, ok, fb in options]
    return "{" + f"{points}:MULTICHOICE:" + "~".join(alts) + "}"


def _mistakes(spec: dict, lang: str) -> list[tuple[str, str]]:
    out = []
    for m in spec.get("mistakes", ()) or ():
        if isinstance(m.get("expected"), str):
            out.append((m["expected"], _feedback(m, lang)))
    return out


def _bound_field(value: sympy.Expr, spec: dict, points: int, lang: str) -> str:
    if value in (sympy.oo, -sympy.oo):
        sign = "-" if value == -sympy.oo else ""
        words = [sign + w for w in _INFINITY_WORDS] + ([f"+{w}" for w in _INFINITY_WORDS] if not sign else [])
        return _shortanswer(words, points)
    return _numerical(spec, value, points, lang)


def answer_fields(spec: dict, points: float, lang: str) -> tuple[str, bool]:
    """The Cloze fields for one answer spec, and whether they grade it faithfully."""
    kind = spec.get("type")
    weight = max(1, round(float(points)))
    expected = spec.get("expected")
    words = {"pt": ("de", "até", "ou", "sim", "não"), "en": ("from", "to", "or", "yes", "no")}.get(lang, ("from", "to", "or", "yes", "no"))
    if kind in ("number", "integer") and isinstance(expected, str):
        value = _value(expected)
        if value in (sympy.oo, -sympy.oo) or not value.is_real:
            return _shortanswer([expected], weight, _mistakes(spec, lang)), True
        mistakes = []
        for wrong, fb in _mistakes(spec, lang):
            try:
                w = _value(wrong)
            except Exception:  # a mistake Moodle cannot express numerically
                continue
            if w.is_real and w not in (sympy.oo, -sympy.oo):
                mistakes.append((w, fb))
        return _numerical(spec, value, weight, lang, integer=kind == "integer", mistakes=mistakes), True
    if kind == "set" and isinstance(expected, str):
        from grader.parse import parse_set

        spans = list(parse_set(expected, variable=spec.get("variable")))
        if not spans:
            return _shortanswer(["EmptySet", "{}", "∅"], weight), False
        var = spec.get("variable") or "K"
        parts = []
        for sp in spans:
            lo = _bound_field(sp.lo, spec, weight, lang)
            hi = _bound_field(sp.hi, spec, weight, lang)
            parts.append(f"\\({var}\\) {words[0]} {lo} {words[1]} {hi}")
        return f" {words[2]} ".join(parts), all(not sp.lo_closed and not sp.hi_closed for sp in spans)
    if kind == "assignments" and isinstance(expected, dict):
        parts = []
        for name in sorted(expected):
            value = _value(expected[name])
            parts.append(f"\\({html.escape(name)}\\) = " + _numerical(spec, value, weight, lang))
        return "; ".join(parts), True
    if kind == "yesno":
        truth = expected if isinstance(expected, bool) else str(expected).strip().lower() in ("yes", "sim", "true", "1")
        return _multichoice([(words[3], truth, ""), (words[4], not truth, "")], weight), True
    if kind == "choice":
        options = spec.get("options", [])
        opts = []
        for opt in options:
            oid = opt.get("id") if isinstance(opt, dict) else str(opt)
            text = pick(opt.get("label"), lang) if isinstance(opt, dict) and opt.get("label") else oid
            opts.append((text, oid == expected, ""))
        if opts:
            return _multichoice(opts, weight), True
    text = expected if isinstance(expected, str) else str(expected)
    return _shortanswer([text], weight, _mistakes(spec, lang)), False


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
    body = [rich_to_html(pick(variant.statement, lang))]
    for table in variant.tables:
        body.append(table_html(table, lang))
    body += [image(f.name) for f in variant.figures if f.name not in used_in_steps]
    body.append("<ol type=\"a\">")
    faithful = True
    for q_index, q in enumerate(variant.questions):
        fields, exact = answer_fields(q.answer, q.points, lang)
        faithful &= exact
        body.append(f"<li>{rich_to_html(pick(q.prompt, lang))}<p>{fields}</p></li>")
    body.append("</ol>")
    if not faithful:
        body.append("<p><em>" + {
            "pt": "Algumas respostas são comparadas como texto pelo Moodle; a correção completa é feita com <code>grader grade</code>.",
            "en": "Some answers are compared as text by Moodle; full grading is done with <code>grader grade</code>.",
        }.get(lang, "Some answers are compared as text by Moodle.") + "</em></p>")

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
        f"    <idnumber>{html.escape(variant.exercise)}-{variant.key}</idnumber>\n"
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


__all__ = ["write", "build", "answer_fields", "rich_to_html"]
