"""Moodle's quiz Responses report, regraded against the variant entries of a key.

The report (``mod/quiz/report/responses/``, downloaded as CSV, English or Portuguese) has a row
per attempt: the user's names and identity columns (Email address, ID number, Username: the
site decides), the state, dates, ``Grade/<max>``, then per slot ``Question N`` (the question
summary, when the download includes the question text) and ``Response N``. It has no column
with the question's name: the variant an attempt drew is found by the ``[exgen <id>]`` marker
that opens each exported question's text, hence in its summary. A Cloze response is
``part 1: …; part 2: …`` (``parte N: …`` on a Portuguese site); it is split with the variant's
known field count, so a response that itself holds ``; `` stays whole.

Each field's response is graded with the spec the key keeps for it (a number of the question's
precision, a choice, or the question's own spec for a field left for the regrade), and a
question's score is its fields' scores weighted by their Cloze weights.

Students are matched by email, ID number or username, from a roster CSV when one is given
(else from the report's own columns: they are Moodle's users). The file for Moodle's grade
import (``grade/import/csv/``) lists only matched users (one unknown user aborts Moodle's whole
import), keyed by ID number when every one has it, else by email, else by username, with the
grade on the quiz's scale (``--grade-max``, else the ``Grade/<max>`` header's maximum, else the
key's points). Only finished attempts are graded; of several, the last in the file.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import re
from pathlib import Path

from grader.batch.csvfile import (
    Record,
    decode,
    detect_delimiter,
    sep_line,
    split_records,
    strip_cell,
)
from grader.batch.errors import GradeInputError
from grader.batch.layout import Layout, norm
from grader.batch.plan import Plan
from grader.batch.responses import Responses
from grader.files import FileError, read_bytes
from grader.key import Entry, Key

__all__ = [
    "IMPORT_FILE",
    "LEFT_OUT_FILE",
    "MoodleReport",
    "Person",
    "read_report",
    "read_roster",
    "split_parts",
]

IMPORT_FILE = "moodle-grade-import.csv"
LEFT_OUT_FILE = "moodle-grade-import-left-out.txt"

_RESPONSE = re.compile(r"^(?:response|resposta) (\d+)$")
_QUESTION = re.compile(r"^(?:question|questao) (\d+)$")
_GRADE = re.compile(r"^(?:grade|nota|avaliar)/(\d+(?:[.,]\d+)?)$")
_MARKER = re.compile(r"\[exgen ([^\]\s]+)\]")
_PART_WORDS = ("part", "parte")
_IDENTITY = {  # user field -> the headers Moodle gives it (en, pt_br), compared by ``norm``
    "idnumber": ("id number", "numero de identificacao", "idnumber"),
    "email": ("email address", "endereco de email", "endereco de e-mail", "email", "e-mail"),
    "username": ("username", "identificacao de usuario", "nome de usuario", "usuario"),
}
_FIRST = ("first name", "firstname", "nome", "primeiro nome")
_LAST = ("last name", "surname", "lastname", "sobrenome", "ultimo nome")
_STATE = ("status", "state", "estado")
_FINISHED = ("finished", "finalizada", "finalizado")
_IMPORT_HEADERS = {"idnumber": "ID number", "email": "Email address", "username": "Username"}


@dataclasses.dataclass(frozen=True)
class Person:
    """A user: the id grades are reported under, a name and the fields Moodle knows them by."""

    id: str
    name: str = ""
    email: str = ""
    idnumber: str = ""
    username: str = ""


@dataclasses.dataclass
class _Table:
    header: list[str]
    rows: list[Record]      # the non-blank records after the header
    encoding: str
    delimiter: str


def _table(path, what: str) -> _Table:
    """The header and the non-blank records after it of a CSV file."""
    try:
        data = read_bytes(path, what)
    except FileError as exc:
        raise GradeInputError(str(exc)) from None
    text, encoding = decode(data)
    text, delimiter = sep_line(text)
    if not text.strip():
        raise GradeInputError(f"{path}: empty file")
    delimiter = delimiter or detect_delimiter(text)
    records = [r for r in split_records(text, delimiter)
               if r.fields and any(f.strip() for f in r.fields)]
    return _Table([strip_cell(f) for f in records[0].fields], records[1:], encoding, delimiter)


def _columns(header: list[str]) -> dict[str, int]:
    folded = [norm(h) for h in header]
    cols = {}
    for field, names in (*_IDENTITY.items(), ("first", _FIRST), ("last", _LAST),
                         ("state", _STATE)):
        hit = next((i for i, h in enumerate(folded) if h in names), None)
        if hit is not None:
            cols[field] = hit
    return cols


def _cell(row: list[str], col: int | None) -> str:
    return row[col] if col is not None and col < len(row) else ""


def _person(row: list[str], cols: dict[str, int]) -> Person:
    ident = {f: _cell(row, cols.get(f)) for f in _IDENTITY}
    pid = next((ident[f] for f in _IDENTITY if ident[f]), "")
    name = " ".join(x for x in (_cell(row, cols.get("first")), _cell(row, cols.get("last"))) if x)
    return Person(pid, name, ident["email"], ident["idnumber"], ident["username"])


def read_roster(path) -> list[Person]:
    """The users of a roster CSV (Moodle's participants export, en or pt: names and any of
    Email address, ID number, Username)."""
    table = _table(path, "roster")
    cols = _columns(table.header)
    if not any(f in cols for f in _IDENTITY):
        raise GradeInputError(f"{path}:1: the roster has no Email address, ID number or "
                              f"Username column (columns: {', '.join(table.header)})")
    people = [_person([strip_cell(f) for f in r.fields], cols) for r in table.rows]
    return [p for p in people if p.id]


class _Matcher:
    """Finds a person by any field the report and the roster share."""

    def __init__(self, people: list[Person]):
        self.by = {f: {} for f in _IDENTITY}
        for p in people:
            for f in _IDENTITY:
                value = getattr(p, f)
                if value:
                    self.by[f].setdefault(value if f == "idnumber" else value.casefold(), p)

    def find(self, who: Person) -> Person | None:
        for f in _IDENTITY:
            value = getattr(who, f)
            if value:
                hit = self.by[f].get(value if f == "idnumber" else value.casefold())
                if hit is not None:
                    return hit
        return None


def split_parts(summary: str, count: int) -> list[str] | None:
    """The responses to ``count`` Cloze fields from Moodle's summary ``part 1: a; part 2: b``
    (``parte N:`` in Portuguese), each trimmed ("" for a blank field); None when the summary
    is not one of ``count`` parts (a response may itself hold ``; ``: the known markers
    decide)."""
    text = summary.strip()
    for word in _PART_WORDS:
        first = f"{word} 1:"
        if not text.startswith(first):
            continue
        parts, pos = [], len(first)
        for i in range(2, count + 1):
            marker = f"; {word} {i}:"
            end = text.find(marker, pos)
            if end < 0:
                return None
            parts.append(text[pos:end].strip())
            pos = end + len(marker)
        parts.append(text[pos:].strip())
        return parts
    return [text] if count == 1 else None


@dataclasses.dataclass
class MoodleReport:
    """A Responses report read against a key: the students' key (an entry per matched person
    with the answers of the variants they drew), the responses' plan, the field tasks to
    grade and how to fold their verdicts into the questions' cells."""

    key: Key
    responses: Responses
    tasks: list                 # (person id, question id, field spec, response)
    cells: dict                 # (person id, question id) -> cell (as grading_tasks gives)
    weights: dict               # (person id, question id) -> [(task index or None, weight)]
    people: dict                # person id -> Person
    grade_max: float
    left_out: list              # lines of what the grade import leaves out, and why

    def fold(self, results: list[dict]) -> None:
        """Each graded question's verdict from its fields' verdicts (a blank field scores 0)."""
        for cell_key, fields in self.weights.items():
            cell = self.cells[cell_key]
            if cell["state"] != "graded":
                continue
            total = sum(w for _i, w in fields)
            got = [(results[i], w) for i, w in fields if i is not None]
            score = sum(r["score"] * w for r, w in got) / total
            feedback = "; ".join(f"({k}) {r['feedback']}" for k, (r, _w) in enumerate(got, 1)
                                 if r["feedback"] and not r["correct"])
            notes = [r["note"] for r, _w in got if r["note"]]
            cell["result"] = {
                "correct": len(got) == len(fields) and all(r["correct"] for r, _w in got),
                "score": score, "feedback": feedback,
                "note": next((n for n in notes if n.startswith("mistake:")), notes[0] if notes else ""),
                "understood": "; ".join(r["understood"] for r, _w in got if r["understood"])}

    def outputs(self, report: dict) -> dict[str, bytes]:
        """The grade-import file and the list of what it leaves out, from the graded report."""
        totals = {s["id"]: (s["total"], s["max"]) for s in report["students"] if s["known"]}
        data = self.grade_import(totals)
        header = (f"Grades on a scale of {self.grade_max:g} for {len(totals)} students in "
                  f"{IMPORT_FILE}; left out:\n")
        lines = "".join(f"- {line}\n" for line in self.left_out) or "- nobody\n"
        return {IMPORT_FILE: data, LEFT_OUT_FILE: (header + lines).encode("utf-8")}

    def grade_import(self, totals: dict) -> bytes:
        """The CSV for Moodle's grade import: a user column and the quiz grade."""
        people = [self.people[sid] for sid in sorted(totals)]
        field = next((f for f in _IDENTITY if people and all(getattr(p, f) for p in people)),
                     None)
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        if field is None:
            self.left_out.append("no identity field (ID number, email, username) that every "
                                 "graded student has: no grade import file")
            return b""
        writer.writerow([_IMPORT_HEADERS[field], "grade"])
        for p in people:
            total, maxi = totals[p.id]
            grade = total / maxi * self.grade_max if maxi else 0.0
            writer.writerow([getattr(p, field), f"{grade:.5f}".rstrip("0").rstrip(".")])
        return buf.getvalue().encode("utf-8")


def _number(text: str) -> float | None:
    try:
        return float(text.replace(",", "."))
    except ValueError:
        return None


def read_report(csv_path, key: Key, roster_path=None, lang: str | None = None,
                grade_max: float | None = None) -> MoodleReport:
    """Read a quiz Responses report against ``key``'s variant entries; GradeInputError (one
    line) when its responses match no variant or none of its users is known."""
    csv_path = Path(csv_path)
    table = _table(csv_path, "CSV file")
    header = table.header
    rows = [(r.line, [strip_cell(f) for f in r.fields], r) for r in table.rows]
    folded = [norm(h) for h in header]
    cols = _columns(header)
    responses = {int(m.group(1)): i for i, h in enumerate(folded) if (m := _RESPONSE.match(h))}
    questions = {int(m.group(1)): i for i, h in enumerate(folded) if (m := _QUESTION.match(h))}
    seen = ", ".join(repr(h) for h in header)
    if not responses:
        raise GradeInputError(f"{csv_path}: not a quiz Responses report (no 'Response N' "
                              f"column; columns: {seen})")
    if not questions:
        raise GradeInputError(f"{csv_path}: the report has no 'Question N' columns, so the "
                              "variant of each attempt cannot be told: download it with "
                              f"'Question text' included (columns: {seen})")
    variants = key.of_kind("variant")
    if lang in (None, "", "auto"):
        pt = any(h.startswith("resposta ") for h in folded)
        lang = "pt" if pt and "pt" in key.languages else key.languages[0]
        why = "the report's headers" if pt else "the key's first language"
    else:
        why = "--lang"
    if grade_max is None:
        grade_max = next((_number(m.group(1)) for h in folded if (m := _GRADE.match(h))), None)
    people_list = read_roster(roster_path) if roster_path else None
    matcher = _Matcher(people_list) if people_list is not None else None

    layout = Layout()
    layout.kind, layout.width, layout.min_width = "moodle", len(header), len(header)
    layout.student_col = next((cols[f] for f in _IDENTITY if f in cols), None)
    layout.question_cols = {i: f"response {n}" for n, i in responses.items()}
    layout.ignored_cols = {i: h for i, h in enumerate(header)
                           if i not in layout.question_cols and i != layout.student_col}
    if layout.student_col is None:
        raise GradeInputError(f"{csv_path}: no Email address, ID number or Username column "
                              f"to tell the students apart (columns: {seen})")
    plan = Plan()
    records = {line: rec for line, _row, rec in rows}
    chosen: dict[str, tuple[int, Person, dict]] = {}
    matched_slots = slots_total = 0
    for line, row, rec in rows:
        who = _person(row, cols)
        person = matcher.find(who) if matcher is not None else (who if who.id else None)
        state = norm(_cell(row, cols.get("state")))
        drawn = {}
        for n, rcol in sorted(responses.items()):
            slots_total += 1
            m = _MARKER.search(_cell(row, questions.get(n)))
            entry = variants.get(m.group(1)) if m else None
            if entry is not None:
                matched_slots += 1
                drawn[n] = (entry, _cell(row, rcol))
        if person is None:
            plan.row(rec, "unknown-student", student=who.id or None,
                     detail="not in the roster: not graded")
            if who.id:
                plan.unknown_student(who.id, line)
            continue
        if "state" in cols and state not in _FINISHED:
            plan.row(rec, "blank", student=person.id, detail=f"attempt not finished ({state})")
            continue
        if person.id in chosen:
            old_line = chosen[person.id][0]
            plan.rows[old_line].update(status="superseded", detail=f"superseded by line {line}")
            plan.reported.append(dict(plan.rows[old_line], contents=records[old_line].raw))
        chosen[person.id] = (line, person, drawn)
        plan.row(rec, "graded", student=person.id)
    if not matched_slots:
        raise GradeInputError(
            f"{csv_path}: no response matches a variant of the key ({len(variants)} variants; "
            "none of the 'Question N' cells holds an [exgen <id>] marker of the key; "
            f"columns: {seen})")
    if not chosen:
        raise GradeInputError(f"{csv_path}: no student of the report is in the roster "
                              f"({len(rows)} rows; matched by email, ID number or username; "
                              f"columns: {seen})")
    if matched_slots * 2 < slots_total:
        raise GradeInputError(f"{csv_path}: only {matched_slots} of {slots_total} responses "
                              "match a variant of the key: is it the key of this quiz?")

    entries, tasks, cells, weights_of, people = {}, [], {}, {}, {}
    for sid, (line, person, drawn) in sorted(chosen.items()):
        people[sid] = person
        answers = {}
        for _n, (entry, summary) in sorted(drawn.items()):
            qids = [q.id for q in key.questions if q.id in entry.answers]
            counts = [len(entry.fields[qid]) for qid in qids]
            parts = split_parts(summary, sum(counts)) if summary not in ("", "-") else None
            for qid in qids:
                answers[qid] = entry.answers[qid]
                fields = entry.fields[qid]
                mine = parts[:len(fields)] if parts is not None else [""] * len(fields)
                if parts is not None:
                    parts = parts[len(fields):]
                slots = []
                for f, text in zip(fields, mine):
                    if text:
                        slots.append((len(tasks), f["weight"]))
                        tasks.append((sid, qid, f["spec"], text))
                    else:
                        slots.append((None, f["weight"]))
                weights_of[(sid, qid)] = slots
                state = "graded" if any(t for t in mine) else "missing"
                cells[(sid, qid)] = {"state": state, "answer": "; ".join(mine), "line": line}
        entries[sid] = Entry(sid, answers, name=person.name, email=person.email)
        plan.seen_known.add(sid)
    for sid in entries:
        for q in key.questions:
            cells.setdefault((sid, q.id), {"state": "no-key"})
    students_key = Key(set=key.set, languages=key.languages, questions=key.questions,
                       entries=entries, version=key.version, source=key.source)
    if grade_max is None:
        grade_max = sum(q.points for q in key.questions)
    left_out = [f"line {info['lines'][0]}: {sid} is not in the roster"
                for sid, info in sorted(plan.unknown_students.items())]
    read = Responses(table.encoding, table.delimiter, [None, *records.values()], layout, plan,
                     lang, why, header, 1)
    return MoodleReport(students_key, read, tasks, cells, weights_of, people, grade_max,
                        left_out)
