"""A structural check of Moodle XML question files: what Moodle's XML importer and its Cloze
(multianswer) parser expect. Used by the tests on hand-built and generated sets."""

from __future__ import annotations

import base64
import re
import xml.etree.ElementTree as ET

CLOZE_FIELD = re.compile(r"\{(\d*):([A-Z_]+):((?:\\.|[^\\}])*)\}")
CLOZE_TYPES = {"NUMERICAL", "NM", "SHORTANSWER", "SA", "MW", "SHORTANSWER_C", "SAC", "MWC",
               "MULTICHOICE", "MC", "MULTICHOICE_V", "MCV", "MULTICHOICE_H", "MCH"}
ALT_WEIGHT = re.compile(r"^(=|%-?\d+(?:\.\d+)?%)")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _split_unescaped(text: str, sep: str) -> list[str]:
    parts, cur, esc = [], [], False
    for ch in text:
        if esc:
            cur.append(ch)
            esc = False
        elif ch == "\\":
            cur.append(ch)
            esc = True
        elif ch == sep:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return parts


def check_cloze_text(text: str) -> int:
    """Every embedded answer is well formed; returns the number of fields."""
    fields = CLOZE_FIELD.findall(text)
    assert fields, "a Cloze question needs at least one embedded answer"
    for weight, kind, body in fields:
        assert kind in CLOZE_TYPES, kind
        assert weight == "" or int(weight) >= 1
        alts = _split_unescaped(body, "~")
        assert any(a.startswith("=") or a.startswith("%100%") for a in alts), f"no right answer in {body!r}"
        for alt in alts:
            m = ALT_WEIGHT.match(alt)
            assert m, f"alternative without a weight: {alt!r}"
            answer = _split_unescaped(alt[m.end():], "#")[0]
            if kind in ("NUMERICAL", "NM"):
                value, _, tol = answer.partition(":")
                float(value)
                if tol:
                    assert float(tol) >= 0
            else:
                assert answer != "", f"empty answer in {body!r}"
    return len(fields)


def _check_files(element: ET.Element) -> None:
    text = element.findtext("text") or ""
    names = {f.get("name"): f for f in element.findall("file")}
    for ref in re.findall(r"@@PLUGINFILE@@/([^\"'\s>]+)", text):
        assert ref in names, f"{ref} is referenced but not embedded"
        f = names[ref]
        assert f.get("encoding") == "base64" and f.get("path") == "/"
        assert base64.b64decode(f.text or "").startswith(PNG_MAGIC)


def check_moodle_xml(data: bytes) -> dict:
    """Parse and verify a Moodle XML file; returns counts per category."""
    root = ET.fromstring(data)
    assert root.tag == "quiz"
    per_category: dict[str, int] = {}
    current = None
    ids = set()
    for q in root.findall("question"):
        qtype = q.get("type")
        if qtype == "category":
            current = q.findtext("category/text")
            assert current and current.startswith("$course$/"), current
            per_category[current] = 0
            continue
        assert current is not None, "a question before any category"
        assert qtype in ("cloze", "numerical", "shortanswer", "multichoice"), qtype
        assert (q.findtext("name/text") or "").strip()
        qt = q.find("questiontext")
        assert qt is not None and qt.get("format") == "html"
        if qtype == "cloze":
            check_cloze_text(qt.findtext("text") or "")
        _check_files(qt)
        gf = q.find("generalfeedback")
        assert gf is not None and (gf.findtext("text") or "").strip()
        _check_files(gf)
        idn = q.findtext("idnumber")
        assert idn and idn not in ids, f"duplicate idnumber {idn}"
        ids.add(idn)
        per_category[current] += 1
    return per_category
