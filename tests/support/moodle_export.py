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

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from exgen.bank import shipped_banks
from exgen.commands.generate import generate
from exgen.render.moodle import shown_text
from grader import key as answer_key
from grader import messages as M
from grader.answers import answer_type
from grader.answers.reading import exact_number
from grader.pyvalues import separator
from grader.spec import DEFAULT_PRECISION
from moodle_rules import cloze, xml_format

SITE = {"pt": "pt_br", "en": "en"}


def export(out: Path, variants: int, seed: str = "13") -> answer_key.Key:
    generate([str(p) for p in shipped_banks()], count=1, formats="moodle,json", out_dir=out,
             variants=variants, seed=seed)
    return answer_key.read(out / "key.json")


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


def _decimal(x: float, digits: int) -> str:
    """``x`` with at least ``digits`` significant figures, as a plain decimal."""
    if x == 0:
        return "0"
    exponent = math.floor(math.log10(abs(x)))
    decimals = max(digits - 1 - exponent, 1)
    return f"{x:.{decimals}f}"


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
        text = _decimal(float(value), digits)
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
