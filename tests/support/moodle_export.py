"""The Moodle export of the shipped banks read back through the port of Moodle's rules
(moodle_rules, Moodle 4.5.15): the questions Moodle would import, matched to the variant
entries of the key, and answers typed as each field's prompt asks.

``export(out, variants)`` runs ``exgen generate --format moodle,json`` on every shipped bank;
``questions(out, lang)`` gives, per variant of the key, the port's Cloze question and the key
questions' spans of its fields; ``typed(spec, lang)`` is what a student types in a field whose
regrade spec is ``spec`` when doing what the prompt asks (a decimal number with the precision
asked, or the integer; ``oo`` for an infinity; a choice's text; the key's text for a field left
for the regrade).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

import sympy as sp
from moodle_rules import cloze, xml_format

from exgen.bank import shipped_banks
from exgen.commands.generate import generate
from exgen.render.cloze import shown_text
from grader import key as answer_key
from grader import messages as M
from grader.answers import answer_type
from grader.answers.reading import exact_number
from grader.pyvalues import separator
from grader.spec import DEFAULT_PRECISION

SITE = {"pt": "pt_br", "en": "en"}  # the Moodle site language each file is for
SLOW_VARIANTS = 5  # variants per exercise in the slow tests (the issue's --variants 5)


def export(out: Path, variants: int, seed: str = "13") -> answer_key.Key:
    generate([str(p) for p in shipped_banks()], count=1, formats="moodle,json", out_dir=out,
             variants=variants, seed=seed)
    return answer_key.read(out / "key.json")


_EXPORTS: dict[int, tuple[Path, answer_key.Key]] = {}


def shipped_export(tmp_path_factory, variants: int) -> tuple[Path, answer_key.Key]:
    """The export of the shipped banks with ``variants`` variants, made once per session (the
    slow tests of the render and of the regrade share it)."""
    if variants not in _EXPORTS:
        out = tmp_path_factory.mktemp(f"moodle-shipped-{variants}")
        _EXPORTS[variants] = (out, export(out, variants))
    return _EXPORTS[variants]


def hand_built_export(out: Path) -> tuple[Path, answer_key.Key]:
    """The export of the hand-built set of tests/support/render_fixtures (its two sheets as the
    variants): fast, every answer type the renderer tests need."""
    from render_fixtures import make_pset

    from exgen.render import key as key_renderer
    from exgen.render import moodle

    pset = make_pset()
    moodle.write(pset, out)
    path = answer_key.write(key_renderer.build(pset, variants=pset), out / "key.json")
    return path, answer_key.read(path)


@dataclass
class Variant:
    entry: answer_key.Entry
    question: cloze.ClozeQuestion          # as the port extracts it
    spans: dict[str, range]                # key question id -> positions of its fields (1-based)
    questiontext: str


def questions(out: Path, key: answer_key.Key, lang: str) -> tuple[xml_format.XmlCheck, list[Variant]]:
    data = (out / "moodle" / f"{lang}.xml").read_bytes()
    check = xml_format.check_xml(data, SITE[lang])
    root = ET.fromstring(data)
    found = []
    for q in root.findall("question"):
        if q.get("type") != "cloze":
            continue
        entry = key.entry(q.findtext("idnumber"))
        text = q.findtext("questiontext/text") or ""
        extracted = cloze.qtype_multianswer_extract_question(text.strip())
        spans, start = {}, 1
        for kq in key.questions:
            if kq.id in entry.answers:
                n = len(entry.fields[kq.id])
                spans[kq.id] = range(start, start + n)
                start += n
        assert start - 1 == len(extracted.fields), (entry.id, start - 1, len(extracted.fields))
        found.append(Variant(entry, extracted, spans, text))
    return check, found


def _decimal(value, digits: int) -> str:
    """The exact ``value`` with at least ``digits`` significant figures, as a plain decimal,
    a tie rounded away from zero (the grader's rule: 12.25 -> 12.3)."""
    x = Decimal(str(sp.N(value, 30)))
    if x == 0:
        return "0"
    decimals = max(digits - 1 - x.adjusted(), 1)
    return str(x.quantize(Decimal(1).scaleb(-decimals), rounding=ROUND_HALF_UP))


def typed(spec: dict, lang: str) -> str:
    """What the field's prompt asks a student to type for the right answer of ``spec``."""
    kind = spec["type"]
    if kind in ("number", "integer"):
        value = exact_number(spec["expected"])
        if value in (sp.oo, -sp.oo):
            return spec["expected"]
        if value.is_Integer:
            return str(int(value))
        digits = spec.get("precision") if isinstance(spec.get("precision"), int) else DEFAULT_PRECISION
        text = _decimal(value, digits)
        return text.replace(".", ",") if lang == "pt" else text
    if kind == "choice":
        option = next(o for o in spec["options"] if o["id"] == spec["expected"])
        label = M.pick(option.get("label"), lang)
        return shown_text(label) if label else option["id"]
    if kind == "yesno":
        return M.text(spec["expected"], lang)
    expected = spec["expected"]  # a field left for the regrade: the key's text
    if isinstance(expected, dict):  # named values, in alphabetical order
        return separator(lang).join(f"{n} = {expected[n]}" for n in sorted(expected))
    return expected if isinstance(expected, str) else answer_type(kind).typed_text(spec, lang).replace("\n", "; ")


def mistaken_fields(qspec: dict, mistake: dict, lang: str) -> list[dict] | None:
    """The regrade specs of the fields a key question would have if the mistake were its
    right answer (what a student who makes that mistake types), or None when the mistake has
    another shape (it cannot be typed in these fields)."""
    asked = answer_type(qspec["type"]).moodle({**qspec, "expected": mistake["expected"]}, lang)
    return [f.regrade for f in asked.fields]


# ------------------------------------------------------------------ a quiz and its Responses report

def wrong_text(spec: dict, lang: str) -> str:
    """A wrong answer typed in a field whose regrade spec is ``spec``."""
    kind = spec["type"]
    if kind in ("number", "integer"):
        value = exact_number(spec["expected"])
        wrong = 7 if value in (sp.oo, -sp.oo) else float(value) * 3 + 7
        return typed({**spec, "type": kind, "expected": sp.sstr(sp.nsimplify(round(wrong)))}, lang)
    if kind == "choice":
        option = next(o for o in spec["options"] if o["id"] != spec["expected"])
        return typed({**spec, "expected": option["id"]}, lang)
    if kind == "yesno":
        return M.text("no" if spec["expected"] == "yes" else "yes", lang)
    return "0"


def report_slot(variant: Variant, lang: str, how: str):
    """(question summary, response summary, Moodle's fraction) of one slot answered ``how``:
    "right", "wrong" or "blank" (never answered: no summary)."""
    from moodle_rules import responses_report
    attempt = cloze.ClozeAttempt.from_question(variant.question, SITE[lang])
    shown = {}
    for i, f in variant.question.fields.items():
        shown[i] = "{" + "; ".join(a.text for a in f.answers) + "}" if f.qtype == "multichoice" else "_____"
    summary = responses_report.cloze_question_summary(variant.question.questiontext, shown)
    if how == "blank":
        return summary, None, 0.0
    typed_at = {}
    for qid, span in variant.spans.items():
        for pos, f in zip(span, variant.entry.fields[qid]):
            typed_at[pos] = (typed if how == "right" else wrong_text)(f["spec"], lang)
    response = attempt.responses_from_typed(typed_at)
    return (summary, attempt.summarise_response(response, SITE[lang]),
            attempt.grade_response(response)[0])
