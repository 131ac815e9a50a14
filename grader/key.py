"""The answer-key file: its typed model, its one reader and its one writer.

exgen writes a key (``exgen generate --format json`` -> ``DIR/key.json``), ``grader grade`` and
``grader check --key`` read it; docs/contracts.md ("Answer key file") describes the format.
A key holds a format version, the set, its languages, the table of questions and the entries:
each entry is one set of answer specs under an id that responses carry back. Version 1 holds
student entries, under ``"students"``; version 2 (written today; version 1 is still read) may
also hold, under ``"variants"``, the pre-generated variants of a Moodle export: entries of kind
``"variant"`` with the exercise they belong to and, per question, the Moodle fields it is asked
in (their weights and the spec each field's response is regraded with).

Writing is deterministic: sorted keys, indent 1, UTF-8 (``ensure_ascii=False``), a trailing
newline; the same key, the same bytes.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from grader.files import FileError, atomic_write, read_bytes

__all__ = ["FORMAT", "VERSION", "READABLE", "KeyFileError", "Question", "Entry", "Key", "read", "loads",
           "dumps", "write", "json_number"]

FORMAT = "exgen-key"
VERSION = 2
READABLE = (1, 2)


class KeyFileError(ValueError):
    """A key that cannot be used: one line, starting with where it was read from
    (``file:line:column`` for bad JSON)."""


@dataclass(frozen=True)
class Question:
    """A row of the questions table: the id, the points, the title in each language, and
    which exercise and answer type it comes from."""

    id: str
    points: float = 1.0
    title: dict[str, str] = field(default_factory=dict)
    exercise: str = ""
    type: str = ""

    def title_in(self, lang: str) -> str:
        """The title in ``lang``, else in English, Portuguese or any language; "" if none."""
        for candidate in (lang, "en", "pt"):
            t = self.title.get(candidate)
            if isinstance(t, str) and t.strip():
                return t
        return next((t for t in self.title.values() if isinstance(t, str) and t.strip()), "")


@dataclass(frozen=True)
class Entry:
    """One set of answers: a student's (``kind="student"``, with a name and the variant key
    drawn for each exercise) or a pre-generated variant's (``kind="variant"``, with its
    ``exercise`` and ``fields``: question id -> the Moodle fields, in order, each
    ``{"weight": int, "spec": answer spec}``). ``answers`` maps a question id to its answer
    spec (docs/contracts.md)."""

    id: str
    answers: dict[str, dict[str, Any]]
    kind: Literal["student", "variant"] = "student"
    name: str = ""
    email: str = ""
    variants: dict[str, str] = field(default_factory=dict)
    exercise: str = ""
    fields: dict[str, list[dict[str, Any]]] = field(default_factory=dict)


@dataclass(frozen=True)
class Key:
    """A whole key. ``entries`` maps an entry id to its Entry; ``source`` says where the key
    was read from (for messages; "" for a key built in memory)."""

    set: str
    languages: tuple[str, ...]
    questions: tuple[Question, ...]
    entries: dict[str, Entry]
    version: int = VERSION
    source: str = ""

    def __post_init__(self):
        object.__setattr__(self, "_questions", {q.id: q for q in self.questions})

    def question(self, qid: str) -> Question | None:
        return self._questions.get(qid)

    def entry(self, entry_id: str) -> Entry | None:
        return self.entries.get(entry_id)

    def of_kind(self, kind: str) -> dict[str, Entry]:
        """The entries of one kind (``"student"`` or ``"variant"``), by id."""
        return {i: e for i, e in self.entries.items() if e.kind == kind}


# --------------------------------------------------------------------------------------------
# reading


def read(path) -> Key:
    """Read and check the key file at ``path``; KeyFileError (one line) when it cannot be
    used."""
    where = str(Path(path))
    try:
        raw = read_bytes(path, "key file")
    except FileError as exc:
        raise KeyFileError(str(exc)) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise KeyFileError(f"{where}: not UTF-8 text (byte {exc.start})") from None
    return loads(text, where)


def loads(text: str, where: str = "key") -> Key:
    """A key from its JSON text; ``where`` starts every error message."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise KeyFileError(f"{where}:{exc.lineno}:{exc.colno}: invalid JSON: {exc.msg}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise KeyFileError(f'{where}: not an exgen answer key (expected "format": "{FORMAT}"); '
                           "not an answer key the grader reads")
    version = data.get("version")
    if version not in READABLE:
        raise KeyFileError(f"{where}: unsupported key version {version!r} "
                           f"(this grader reads versions {', '.join(map(str, READABLE))})")
    languages = data.get("languages", ["en"])
    if (not isinstance(languages, list) or not languages
            or not all(isinstance(x, str) for x in languages)):
        raise KeyFileError(f'{where}: "languages" must be a non-empty list of strings')
    questions = _questions(data.get("questions"), languages, where)
    qids = {q.id for q in questions}
    if version == 1 or "variants" not in data:
        entries = _students(data.get("students"), qids, where)
    else:
        entries = _students(data["students"], qids, where) if data.get("students") else {}
        for vid, entry in _variants(data["variants"], qids, where).items():
            if vid in entries:
                raise KeyFileError(f"{where}: id {vid!r} is both a student and a variant")
            entries[vid] = entry
    set_name = data.get("set", "")
    return Key(set=set_name if isinstance(set_name, str) else str(set_name),
               languages=tuple(languages), questions=questions, entries=entries,
               version=version, source=where)


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _questions(raw, languages: list, where: str) -> tuple[Question, ...]:
    if not isinstance(raw, list) or not raw:
        raise KeyFileError(f'{where}: "questions" must be a non-empty list')
    questions, seen = [], set()
    for i, q in enumerate(raw):
        if not isinstance(q, dict) or not isinstance(q.get("id"), str) or not q["id"].strip():
            raise KeyFileError(f"{where}: question {i + 1} has no id")
        qid = q["id"]
        if qid in seen:
            raise KeyFileError(f"{where}: question id {qid!r} appears twice")
        seen.add(qid)
        points = q.get("points", 1)
        if not _is_number(points) or points < 0:
            raise KeyFileError(f"{where}: question {qid!r}: points must be a number >= 0")
        title = q.get("title") or {}
        if isinstance(title, str):
            title = {lang: title for lang in languages}
        if not isinstance(title, dict):
            raise KeyFileError(f"{where}: question {qid!r}: title must be text or "
                               "an object language -> text")
        questions.append(Question(qid, float(points), title, _text(q.get("exercise")),
                                  _text(q.get("type"))))
    return tuple(questions)


def _entries(raw, kind: str, qids: set, where: str, build) -> dict[str, Entry]:
    """The entries of one kind (``raw``: id -> entry object), each checked, then built."""
    if not isinstance(raw, dict) or not raw:
        raise KeyFileError(f'{where}: "{kind}s" must be a non-empty object id -> {kind}')
    entries = {}
    for eid, item in raw.items():
        _answers(item, eid, kind, qids, where)
        entries[eid] = build(eid, item, where)
    return entries


def _student(sid: str, st: dict, where: str) -> Entry:
    variants = st.get("variants")
    return Entry(sid, st["answers"], "student", _text(st.get("name")), _text(st.get("email")),
                 variants if isinstance(variants, dict) else {})


def _students(raw, qids: set, where: str) -> dict[str, Entry]:
    return _entries(raw, "student", qids, where, _student)


def _answers(raw, eid: str, kind: str, qids: set, where: str) -> None:
    """The checks every entry's answers pass."""
    if not eid.strip():
        raise KeyFileError(f"{where}: a {kind} has an empty id")
    if not isinstance(raw, dict) or not isinstance(raw.get("answers"), dict):
        raise KeyFileError(f'{where}: {kind} {eid!r} has no "answers" object')
    for qid, spec in raw["answers"].items():
        if qid not in qids:
            raise KeyFileError(f"{where}: {kind} {eid!r}: answer for unknown question {qid!r}")
        _spec(spec, f"{kind} {eid!r}, question {qid!r}", where)


def _spec(spec, what: str, where: str) -> None:
    if not isinstance(spec, dict) or not isinstance(spec.get("type"), str) \
            or "expected" not in spec:
        raise KeyFileError(f'{where}: {what}: an answer spec needs "type" and "expected"')
    if "points" in spec and (not _is_number(spec["points"]) or spec["points"] < 0):
        raise KeyFileError(f"{where}: {what}: points must be a number >= 0")


def _variants(raw, qids: set, where: str) -> dict[str, Entry]:
    return _entries(raw, "variant", qids, where, _variant)


def _variant(vid: str, var: dict, where: str) -> Entry:
    fields = var.get("fields")
    if not isinstance(fields, dict) or set(fields) != set(var["answers"]):
        raise KeyFileError(f'{where}: variant {vid!r}: "fields" must list the fields of '
                           "each of its questions")
    for qid, items in fields.items():
        if not isinstance(items, list) or not items:
            raise KeyFileError(f"{where}: variant {vid!r}, question {qid!r}: no fields")
        for i, item in enumerate(items, 1):
            weight = item.get("weight") if isinstance(item, dict) else None
            if not isinstance(weight, int) or isinstance(weight, bool) or weight < 1:
                raise KeyFileError(f"{where}: variant {vid!r}, question {qid!r}, field {i}: "
                                   "the weight must be a whole number >= 1")
            _spec(item.get("spec"), f"variant {vid!r}, question {qid!r}, field {i}", where)
    return Entry(vid, var["answers"], "variant", exercise=_text(var.get("exercise")),
                 fields=fields)


def _text(value) -> str:
    return value if isinstance(value, str) else ""


# --------------------------------------------------------------------------------------------
# writing


def json_number(value: float) -> int | float:
    """Points as the key writes them: ``2`` rather than ``2.0``, ``1.5``."""
    f = float(value)
    return int(f) if f.is_integer() else f


def _plain(key: Key) -> dict[str, Any]:
    students, variants = {}, {}
    for entry in key.entries.values():
        if entry.kind == "variant":
            variants[entry.id] = {"exercise": entry.exercise, "answers": entry.answers,
                                  "fields": entry.fields}
            continue
        students[entry.id] = {"name": entry.name, "variants": entry.variants,
                              "answers": entry.answers}
        if entry.email:
            students[entry.id]["email"] = entry.email
    extra = {"variants": variants} if variants else {}
    return extra | {
        "format": FORMAT,
        "version": VERSION,
        "set": key.set,
        "languages": list(key.languages),
        "questions": [{"id": q.id, "exercise": q.exercise, "points": json_number(q.points),
                       "type": q.type, "title": q.title} for q in key.questions],
        "students": students,
    }


def dumps(key: Key) -> str:
    """The key file's text; ValueError when an answer spec holds something JSON cannot
    (a SymPy number, a float nan)."""
    data = _plain(key)
    try:
        text = json.dumps(data, sort_keys=True, indent=1, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as err:
        raise ValueError(f"answer key is not plain JSON ({err}); "
                         "answer specs must hold strings, numbers, lists and dicts") from None
    return text + "\n"


def write(key: Key, path) -> Path:
    """Write the key file at ``path`` atomically; returns the path."""
    return atomic_write(path, dumps(key))
