"""What Moodle's XML question import (question/format/xml/format.php) needs, as a checker.

Ported from moodle/moodle ``public/question/format/xml/format.php`` @fa2676cf (``readquestions``,
``import_questions``, ``import_question``, ``import_category``, ``import_headers``,
``import_text_with_files``, ``import_files_as_draft``, ``import_multianswer``,
``import_multichoice``, ``import_shortanswer``, ``import_numerical``, ``import_description``,
``import_essay``, ``trans_format``); the import loop (question/format.php) drops an idnumber
already used in the category (not re-read this session: stated as a warning only).

Rules checked, per ``<question>`` of a well-formed ``<quiz>``:

- ``type`` is one the importer knows (multichoice, truefalse, shortanswer, numerical,
  description, matching/match, cloze/multianswer, essay, calculated*, category), else
  ``xmltypeunsupported``.
- ``category``: ``<category><text>`` is read without a default — required.
- every type but cloze: ``<name><text>`` is required (``xmlimportnoname``); multichoice,
  truefalse, shortanswer, numerical read ``<answer>`` elements without a default — at least one
  is needed (multichoice: two).
- cloze: the name is optional (else made from the text); ``<questiontext><text>`` is run through
  ``qtype_multianswer_extract_question`` and ``qtype_multianswer_validate_question`` and any error
  refuses the question (``invalidmultianswerquestion``); ``<defaultgrade>`` is ignored (the mark
  is the sum of the field weights).
- text formats other than moodle_auto_format, html, plain_text, wiki_like, markdown are taken
  as html (a debugging notice): warning.
- ``<file name= path= encoding="base64">`` become draft files; a ``@@PLUGINFILE@@/x`` that no
  ``<file>`` of the same element provides shows as a broken image: warning.
"""

from __future__ import annotations

import base64
import binascii
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from . import cloze

KNOWN_TYPES = {"multichoice", "truefalse", "shortanswer", "numerical", "description", "matching", "match",
               "cloze", "multianswer", "essay", "calculated", "calculatedsimple", "calculatedmulti", "category"}
FORMATS = {"moodle_auto_format", "html", "plain_text", "wiki_like", "markdown"}
NEEDS_ANSWERS = {"multichoice": 2, "truefalse": 1, "shortanswer": 1, "numerical": 1}


@dataclass
class QuestionCheck:
    index: int
    qtype: str | None
    name: str = ""
    idnumber: str | None = None
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    cloze: cloze.ClozeQuestion | None = None
    cloze_errors: dict = field(default_factory=dict)

    @property
    def refused(self) -> bool:
        return bool(self.errors)


@dataclass
class XmlCheck:
    questions: list[QuestionCheck] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)

    @property
    def refused(self) -> list[QuestionCheck]:
        return [q for q in self.questions if q.refused]

    @property
    def ok(self) -> bool:
        return not self.errors and not self.refused


def _text(el, path: str):
    node = el.find(path)
    return None if node is None else (node.text or "")


def _files_ok(el, where: str, check: QuestionCheck) -> None:
    if el is None:
        return
    names = set()
    for f in el.findall("file"):
        name = f.get("name", "")
        if f.get("encoding") != "base64":
            check.warnings.append(f"{where}: file {name!r} is not base64")
        try:
            base64.b64decode(f.text or "", validate=False)
        except (binascii.Error, ValueError):
            check.errors.append(f"{where}: file {name!r} is not valid base64")
        names.add(f.get("path", "/") + name)
    text = _text(el, "text") or ""
    for ref in re.findall(r"@@PLUGINFILE@@/([^\"'\s>?#]+)", text):
        if "/" + ref not in names:
            check.warnings.append(f"{where}: @@PLUGINFILE@@/{ref} has no <file>")


def _format(el, where: str, check: QuestionCheck) -> None:
    if el is not None and el.get("format") is not None and el.get("format").strip() not in FORMATS:
        check.warnings.append(f"{where}: unknown format {el.get('format')!r}, read as html")


def check_question(q: ET.Element, index: int, lang: str = "en") -> QuestionCheck:
    qtype = q.get("type")
    check = QuestionCheck(index=index, qtype=qtype)
    if qtype not in KNOWN_TYPES:
        check.errors.append(f"xmltypeunsupported: {qtype!r}")
        return check
    check.idnumber = _text(q, "idnumber")
    if qtype == "category":
        text = _text(q, "category/text")
        if text is None or text.strip() == "":
            check.errors.append("category: <category><text> is missing")
        else:
            check.name = text.strip()
            if not re.match(r"^\$(course|cat|module|system)\$", check.name):
                check.warnings.append(f"category {check.name!r} does not start with a context ($course$...)")
        return check
    name = _text(q, "name/text")
    if name is not None:
        check.name = name.strip()
        if len(check.name) > 255:
            check.warnings.append("name longer than 255 characters: Moodle shortens it")
    qt = q.find("questiontext")
    _format(qt, "questiontext", check)
    _files_ok(qt, "questiontext", check)
    gf = q.find("generalfeedback")
    _format(gf, "generalfeedback", check)
    _files_ok(gf, "generalfeedback", check)
    if qtype in ("cloze", "multianswer"):
        text = (_text(q, "questiontext/text") or "").strip()
        check.cloze = cloze.qtype_multianswer_extract_question(text)
        check.cloze_errors = cloze.qtype_multianswer_validate_question(check.cloze, lang)
        for key, (component, string, a) in sorted(check.cloze_errors.items()):
            check.errors.append(f"invalidmultianswerquestion: {key}: {component}:{string}" + (f" ({a})" if a else ""))
        return check
    if name is None or name.strip() == "":
        check.errors.append("xmlimportnoname")
    need = NEEDS_ANSWERS.get(qtype)
    if need and len(q.findall("answer")) < need:
        check.errors.append(f"{qtype}: {len(q.findall('answer'))} <answer> elements, needs {need}")
    return check


def check_xml(data: bytes | str, lang: str = "en") -> XmlCheck:
    """Check a Moodle XML question file as Moodle's importer reads it (``lang``: the importing
    user's language, used to read NUMERICAL answers)."""
    out = XmlCheck()
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        out.errors.append(f"not well-formed XML: {e}")
        return out
    if root.tag != "quiz":
        out.errors.append(f"root element is <{root.tag}>, not <quiz>")
        return out
    questions = root.findall("question")
    if not questions:
        out.errors.append("noquestions")
    seen: dict[tuple[str, str], int] = {}
    category = ""
    for i, q in enumerate(questions):
        c = check_question(q, i, lang)
        if c.qtype == "category":
            category = c.name
        elif c.idnumber:
            key = (category, c.idnumber.strip())
            if key in seen:
                c.warnings.append(f"idnumber {c.idnumber!r} already used in the category: Moodle drops it")
            seen[key] = i
        out.questions.append(c)
    return out


__all__ = ["check_xml", "check_question", "XmlCheck", "QuestionCheck", "KNOWN_TYPES"]
