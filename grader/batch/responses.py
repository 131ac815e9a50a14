"""A responses CSV read and planned, without grading: the file decoded and split into
records, its layout, the grading language, and the plan of what every record became."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from grader.batch.csvfile import (Record, decode, detect_delimiter, sep_line, split_records,
                                  strip_cell)
from grader.batch.errors import GradeInputError
from grader.batch.layout import PT_HEADER_WORDS, Layout, Matcher, detect_layout, norm
from grader.batch.plan import Plan, make_plan
from grader.files import FileError, read_bytes
from grader.key import Key

__all__ = ["Responses", "read_responses"]


@dataclasses.dataclass
class Responses:
    """What :func:`read_responses` read."""

    encoding: str
    delimiter: str
    records: list[Record]
    layout: Layout
    plan: Plan
    lang: str
    lang_reason: str        # why this language: "--lang", the key, the file
    header: list | None     # the header's cells (None without a header)
    header_line: int | None


def read_responses(csv_path, key: Key, lang: str | None = None) -> Responses:
    """Decode, split and plan a responses CSV (no grading); GradeInputError (one line) when
    it cannot be used. ``lang`` None or ``"auto"``: Portuguese when the file looks Brazilian
    (``;``, Latin-1, Portuguese headers) and the key has it, else the key's first language."""
    csv_path = Path(csv_path)
    try:
        data = read_bytes(csv_path, "CSV file")
    except FileError as exc:
        raise GradeInputError(str(exc)) from None
    text, encoding = decode(data)
    if not text.strip():
        raise GradeInputError(f"{csv_path}: empty file")
    text, delimiter = sep_line(text)   # Excel's "sep=;" first line names the delimiter
    if not text.strip():
        raise GradeInputError(f"{csv_path}: empty file")
    delimiter = delimiter or detect_delimiter(text)
    records = split_records(text, delimiter)
    matcher = Matcher(key)
    try:
        layout = detect_layout(records, matcher)
    except GradeInputError as exc:
        raise GradeInputError(f"{csv_path}: {exc}") from None
    first = next(r for r in records if r.fields and any(f.strip() for f in r.fields))
    header_norm = " ".join(norm(f) for f in first.fields)
    brazilian = (delimiter == ";" or encoding in ("windows-1252", "latin-1")
                 or any(w in header_norm for w in PT_HEADER_WORDS))
    if lang in (None, "", "auto"):
        if brazilian and "pt" in key.languages:
            lang, why = "pt", "the file looks Brazilian and the key has Portuguese"
        elif key.languages[0] in ("pt", "en"):
            lang, why = key.languages[0], "the key's first language"
        else:
            lang, why = ("pt" if brazilian else "en"), "the file"
    else:
        lang, why = str(lang), "--lang"
        if lang not in ("pt", "en"):
            raise GradeInputError(f"--lang must be pt or en, not {lang!r}")
    plan = make_plan(records, layout, matcher, lang)
    return Responses(encoding, delimiter, records, layout, plan, lang, why,
                     [strip_cell(f) for f in first.fields] if layout.has_header else None,
                     first.line if layout.has_header else None)
