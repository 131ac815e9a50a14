"""Batch grading: an answer key and a CSV of responses in, grades and feedback out.

``grader grade KEY.json RESPONSES.csv [--out DIR] [--lang pt|en] [--jobs N] [--timeout S]``
calls :func:`grade_command`; Python code calls :func:`grade_file`.

Input
-----
- The key is the JSON of ``docs/contracts.md`` (``"format": "exgen-key"``, version 1); a key that
  cannot be used is one line (``file:line:column`` for bad JSON) and exit code 2.
- The CSV comes from Moodle, Google Forms or a hand-made sheet:
  *long* (one answer a row: a student column, a question column, an answer column) or *wide*
  (one student a row: a student column and a column per question), detected from the header.
  Student columns: ``id``, ``student``, ``aluno``, ``matrícula``, ``RA``, ``username``, ``email``,
  ``Endereço de email``, ``ID number``…; when several are present, the one whose values match
  most students of the key wins. A question column is the question id itself, a header that
  starts with it (``ex1.range: Faixa de K``) or holds it in brackets, a question title of the
  key, or Moodle's ``Response N`` (the N-th question of the key).
- Delimiter ``,``, ``;`` or tab: the one that splits the header (and the rows after it)
  consistently; ``csv.Sniffer`` breaks ties. Encoding: a BOM decides (UTF-8, UTF-16), else
  strict UTF-8, else Windows-1252 (the superset of Latin-1 that Excel writes), else Latin-1.
- Language (decimal comma, feedback): ``--lang`` when given; otherwise Portuguese when the file
  looks Brazilian (``;`` delimiter, a Latin-1 file, or Portuguese headers) and the key has
  Portuguese; otherwise the key's first language.
- Duplicates (the same student twice in wide, the same student and question twice in long):
  the latest wins, by the timestamp column when there is one and every timestamp of the group
  reads (``Timestamp``, ``Carimbo de data/hora``, ``Completed``…), else by row order. The others
  are reported as superseded.
- Nothing is dropped: every CSV record gets a status in ``report.json`` (``graded``,
  ``superseded``, ``malformed``, ``unknown-student``, ``unknown-question``, ``repeated-header``,
  ``blank``) with its line number and its fields, and every record that is not plainly graded is
  listed, with its contents, at the end of ``summary.md``.

Output (in ``--out DIR``; default: ``<csv name>-grades/`` next to the CSV)
------------------------------------------------------------------------
- ``grades.csv``: a row per student of the key and per unknown student seen; a column per
  question (points earned; blank when the answer could not be graded), ``total``, ``max``,
  ``issues``.
- ``feedback/<student>.md``: per question the answer as typed, what was understood, the verdict,
  the feedback, in the grading language. Stale ``.md`` files of earlier runs are removed.
- ``summary.md``: per question the mean score and the counts of right / partial / wrong /
  unparsable / could not grade / missing, how often each note and each known mistake occurred,
  then the reported rows.
- ``report.json``: all of it, machine-readable.

Every file is written to a temporary file in the same directory and moved into place with
``os.replace``; nothing holds a timestamp or a path of the machine, and every list is sorted,
so a rerun gives byte-identical files (the one exception: an answer whose grading time sits
right at the deadline may time out on one run and not on another).

Grading runs ``grader.evaluate(spec, answer, lang=...)`` in a persistent
:class:`grader.sandbox.Pool` (``--jobs`` workers, ``--timeout`` seconds per answer); a timeout
or a dead worker is "could not grade", counted apart from wrong answers.
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import io
import json
import math
import os
import re
import sys
import tempfile
import unicodedata
from pathlib import Path

from grader.sandbox import Pool, Timeout, WorkerError

__all__ = ["GradeInputError", "Summary", "grade_file", "grade_command", "add_grade_arguments",
           "load_key", "read_responses", "warm_up", "DEFAULT_JOBS", "DEFAULT_TIMEOUT"]

DEFAULT_JOBS = 2
DEFAULT_TIMEOUT = 2.0
MEMORY_MB = 512

# notes that mean "the answer could not be read" (grader.parse's ParseError notes)
PARSE_NOTES = frozenset({"unparsable", "too-long", "too-deep", "too-large", "exponent-too-large",
                         "literal-too-large", "unknown-name", "unknown-function", "empty"})
COULD_NOT_GRADE = frozenset({"timeout", "worker-error", "error"})


class GradeInputError(Exception):
    """A user error (missing file, unusable key or CSV): one line, exit code 2."""


@dataclasses.dataclass
class Summary:
    """What :func:`grade_file` did (the same figures are in ``report.json``)."""

    out_dir: str
    layout: str
    delimiter: str
    encoding: str
    lang: str
    records: int            # CSV records after the header, each accounted for in report.json
    students: int           # rows of grades.csv
    unknown_students: int
    answers_graded: int     # answers sent to the grader
    could_not_grade: int    # timeouts and dead workers among them
    reported: int           # records listed as reported in summary.md
    files: list = dataclasses.field(repr=False)  # written, relative to out_dir, sorted


# --------------------------------------------------------------------------------------------
# texts of the output files


_LABELS = {
    "en": {
        "feedback": "Feedback", "set": "Set", "student": "Student", "total": "Total",
        "answer": "Answer (as typed)", "understood": "Understood", "verdict": "Verdict",
        "comment": "Feedback", "points": "Points", "right": "correct", "partial": "partial credit",
        "wrong": "not correct", "unparsable": "could not read the answer",
        "timeout": "could not grade (time limit) — try a simpler form",
        "worker-error": "could not grade — try a simpler form",
        "error": "could not grade (internal error)", "missing": "no answer",
        "no-key": "not in your answer key", "unknown": "You are not in the answer key: "
        "nothing was graded. Ask your instructor.", "none": "(none)",
        "could not grade": "could not grade", "_lang": "en",
    },
    "pt": {
        "feedback": "Devolutiva", "set": "Lista", "student": "Aluno", "total": "Total",
        "answer": "Resposta (como digitada)", "understood": "Entendido", "verdict": "Resultado",
        "comment": "Comentário", "points": "Pontos", "right": "correto",
        "partial": "crédito parcial", "wrong": "incorreto",
        "unparsable": "não foi possível ler a resposta",
        "timeout": "não foi possível corrigir (tempo esgotado) — tente uma forma mais simples",
        "worker-error": "não foi possível corrigir — tente uma forma mais simples",
        "error": "não foi possível corrigir (erro interno)", "missing": "sem resposta",
        "no-key": "não está no seu gabarito", "unknown": "Você não está no gabarito: nada foi "
        "corrigido. Fale com o professor.", "none": "(nenhuma)",
        "could not grade": "não foi possível corrigir", "_lang": "pt",
    },
}


def _timeout_feedback(lang: str, note: str) -> str:
    try:
        from grader import messages
        return messages.text(note, lang)
    except Exception:  # the messages module is another helper's; keep batch usable without it
        return {"en": "Could not grade — try a simpler form.",
                "pt": "Não foi possível corrigir — tente uma forma mais simples."}[lang]


# --------------------------------------------------------------------------------------------
# the key


@dataclasses.dataclass
class _Question:
    id: str
    points: float
    title: dict
    index: int


@dataclasses.dataclass
class _Key:
    path: Path
    set: str
    languages: list
    questions: list          # of _Question, in key order
    students: dict           # id -> {"name": str, "answers": {qid: spec}, "email": str}

    def question(self, qid):
        return self._by_id.get(qid)

    def __post_init__(self):
        self._by_id = {q.id: q for q in self.questions}


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def load_key(path) -> _Key:
    """Read and validate an answer key; GradeInputError (one line) when it cannot be used."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise GradeInputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise GradeInputError(f"{path}: is a directory, not a key file") from None
    except OSError as exc:
        raise GradeInputError(f"{path}: cannot read: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise GradeInputError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise GradeInputError(f"{path}:{exc.lineno}:{exc.colno}: invalid JSON: {exc.msg}") from None
    where = str(path)
    if not isinstance(data, dict) or data.get("format") != "exgen-key":
        raise GradeInputError(f'{where}: not an answer key (expected "format": "exgen-key")')
    if data.get("version") != 1:
        raise GradeInputError(f"{where}: unsupported key version {data.get('version')!r} "
                              "(this grader reads version 1)")
    languages = data.get("languages", ["en"])
    if (not isinstance(languages, list) or not languages
            or not all(isinstance(x, str) for x in languages)):
        raise GradeInputError(f'{where}: "languages" must be a non-empty list of strings')
    questions_raw = data.get("questions")
    if not isinstance(questions_raw, list) or not questions_raw:
        raise GradeInputError(f'{where}: "questions" must be a non-empty list')
    questions, seen = [], set()
    for i, q in enumerate(questions_raw):
        if not isinstance(q, dict) or not isinstance(q.get("id"), str) or not q["id"].strip():
            raise GradeInputError(f"{where}: question {i + 1} has no id")
        qid = q["id"]
        if qid in seen:
            raise GradeInputError(f"{where}: question id {qid!r} appears twice")
        seen.add(qid)
        points = q.get("points", 1)
        if not _is_number(points) or points < 0:
            raise GradeInputError(f"{where}: question {qid!r}: points must be a number >= 0")
        title = q.get("title") or {}
        if isinstance(title, str):
            title = {lang: title for lang in languages}
        if not isinstance(title, dict):
            raise GradeInputError(f"{where}: question {qid!r}: title must be text or "
                                  "an object language -> text")
        questions.append(_Question(qid, float(points), title, i))
    students_raw = data.get("students")
    if not isinstance(students_raw, dict) or not students_raw:
        raise GradeInputError(f'{where}: "students" must be a non-empty object id -> student')
    students = {}
    for sid, st in students_raw.items():
        if not sid.strip():
            raise GradeInputError(f"{where}: a student has an empty id")
        if not isinstance(st, dict) or not isinstance(st.get("answers"), dict):
            raise GradeInputError(f'{where}: student {sid!r} has no "answers" object')
        for qid, spec in st["answers"].items():
            if qid not in seen:
                raise GradeInputError(f"{where}: student {sid!r}: answer for unknown question "
                                      f"{qid!r}")
            if not isinstance(spec, dict) or not isinstance(spec.get("type"), str) \
                    or "expected" not in spec:
                raise GradeInputError(f'{where}: student {sid!r}, question {qid!r}: an answer '
                                      'spec needs "type" and "expected"')
            if "points" in spec and (not _is_number(spec["points"]) or spec["points"] < 0):
                raise GradeInputError(f"{where}: student {sid!r}, question {qid!r}: points must "
                                      "be a number >= 0")
        name = st.get("name", "")
        email = st.get("email", "")
        students[sid] = {"name": name if isinstance(name, str) else "",
                         "email": email if isinstance(email, str) else "",
                         "answers": st["answers"]}
    set_name = data.get("set", "")
    return _Key(path, set_name if isinstance(set_name, str) else str(set_name),
                list(languages), questions, students)


# --------------------------------------------------------------------------------------------
# reading the CSV


def _norm(text: str) -> str:
    """Header comparison form: no accents, case-folded, single spaces, no outer punctuation."""
    text = unicodedata.normalize("NFKD", text)
    text = "".join(c for c in text if not unicodedata.combining(c))
    text = re.sub(r"\s+", " ", text.casefold()).strip()
    return text.strip(" :.*?")


_STUDENT_HEADERS = [  # by priority when values do not decide
    "student id", "student", "id", "aluno", "estudante", "matricula", "numero de matricula",
    "ra", "id number", "numero de identificacao", "username", "nome de usuario", "usuario",
    "user", "login", "email", "e-mail", "email address", "endereco de email",
    "endereco de e-mail", "student_id", "student-id", "id do aluno", "codigo",
]
_QUESTION_HEADERS = ["question", "question id", "question_id", "qid", "questao", "pergunta",
                     "item", "id da questao", "exercicio", "exercise"]
_ANSWER_HEADERS = ["answer", "resposta", "response", "student answer", "resposta do aluno",
                   "valor", "value"]
_TIMESTAMP_HEADERS = ["timestamp", "carimbo de data/hora", "data/hora", "date/time",
                      "submitted", "submitted on", "enviado em", "completed", "concluido",
                      "concluida", "concluido em", "concluida em", "finished", "completo",
                      "terminado", "terminado em", "finalizado em", "data", "date",
                      "time", "hora", "submission time"]
_METADATA_HEADERS = ["name", "nome", "full name", "nome completo", "first name", "surname",
                     "last name", "sobrenome", "primeiro nome", "nome de usuario", "state",
                     "estado", "status", "started on", "iniciado em", "time taken",
                     "tempo utilizado", "tempo gasto", "institution", "instituicao",
                     "department", "departamento", "turma", "class", "section", "secao",
                     "score", "pontuacao", "grade", "nota", "total", "city", "cidade",
                     "ip address", "endereco ip", "group", "grupo", "attempt", "tentativa"]
_METADATA_PREFIXES = ("grade/", "nota/", "right answer", "resposta correta", "question ",
                      "questao ", "q. ", "pergunta ")
_PT_HEADER_WORDS = ("aluno", "matricula", "resposta", "questao", "pergunta", "carimbo",
                    "endereco de e", "nome", "estudante")
_RESPONSE_N = re.compile(r"^(?:response|resposta|answer)\s*(\d+)$")


def _decode(data: bytes) -> tuple[str, str]:
    if data.startswith(b"\xef\xbb\xbf"):
        try:
            return data[3:].decode("utf-8"), "utf-8-sig"
        except UnicodeDecodeError:
            pass
    elif data.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return data.decode("utf-16"), "utf-16"
        except UnicodeDecodeError:
            pass
    try:
        return data.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        pass
    try:
        return data.decode("cp1252"), "windows-1252"
    except UnicodeDecodeError:
        return data.decode("latin-1"), "latin-1"


def _detect_delimiter(text: str) -> str:
    sample = text[:65536]
    cut = sample.rfind("\n")
    if 0 < cut < len(sample) - 1 and len(text) > len(sample):
        sample = sample[:cut + 1]
    scores = {}
    for delim in (",", ";", "\t"):
        rows = []
        try:
            for row in csv.reader(io.StringIO(sample, newline=""), delimiter=delim):
                if row:
                    rows.append(len(row))
                if len(rows) >= 50:
                    break
        except csv.Error:
            pass
        if not rows or rows[0] < 2:
            scores[delim] = 0.0
            continue
        rest = rows[1:]
        consistent = (sum(1 for n in rest if n == rows[0]) / len(rest)) if rest else 1.0
        scores[delim] = rows[0] * consistent
    best = max(scores.values())
    if best <= 0:
        return ","
    tied = [d for d in (",", ";", "\t") if scores[d] == best]
    if len(tied) == 1:
        return tied[0]
    try:
        sniffed = csv.Sniffer().sniff(sample, delimiters="".join(tied)).delimiter
        if sniffed in tied:
            return sniffed
    except csv.Error:
        pass
    return tied[0]


@dataclasses.dataclass
class _Record:
    line: int               # first physical line of the record (1-based)
    fields: list
    raw: str                # the physical text of the record
    error: str = ""         # csv module error, if any


def _split_records(text: str, delimiter: str) -> list:
    lines = re.split(r"\r\n|\r|\n", text)
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    records, previous = [], 0
    # the csv module refuses fields over 128 KB and does not recover cleanly after that error;
    # a huge answer is the parser's to refuse (with its own message), so lift the limit while
    # this file is read
    old_limit = csv.field_size_limit()
    csv.field_size_limit(max(old_limit, len(text) + 1))
    try:
        while True:
            try:
                fields = next(reader)
                error = ""
            except StopIteration:
                break
            except csv.Error as exc:
                fields, error = [], str(exc)
            start, end = previous + 1, reader.line_num
            previous = end
            raw = "\n".join(lines[start - 1:end])
            records.append(_Record(start, fields, raw, error))
    finally:
        csv.field_size_limit(old_limit)
    return records


def _strip_cell(value: str) -> str:
    return value.strip().strip("\ufeff")


class _Layout:
    """What the header says: which column is what."""

    def __init__(self):
        self.kind = ""              # "wide" or "long"
        self.has_header = True
        self.width = 0
        self.min_width = 0          # without trailing empty header cells
        self.student_col = None
        self.question_col = None    # long
        self.answer_col = None      # long
        self.timestamp_col = None
        self.question_cols = {}     # wide: column index -> qid
        self.unknown_cols = {}      # wide: column index -> header (treated as unknown question)
        self.ignored_cols = {}      # column index -> header (metadata)
        self.notes = []             # how ambiguous headers were resolved

    def describe(self, header):
        roles = []
        for i, name in enumerate(header):
            if i == self.student_col:
                role = "student"
            elif i == self.question_col:
                role = "question"
            elif i == self.answer_col:
                role = "answer"
            elif i == self.timestamp_col:
                role = "timestamp"
            elif i in self.question_cols:
                role = f"question:{self.question_cols[i]}"
            elif i in self.unknown_cols:
                role = "unknown-question"
            else:
                role = "ignored"
            roles.append({"column": i + 1, "header": name, "role": role})
        return roles


class _Matcher:
    """Maps CSV text to the key's students and questions."""

    def __init__(self, key: _Key):
        self.key = key
        self.ids = set(key.students)
        self.fold = {}
        for sid in key.students:
            self.fold.setdefault(sid.casefold(), []).append(sid)
        self.emails = {}
        for sid, st in key.students.items():
            if st["email"]:
                self.emails.setdefault(st["email"].strip().casefold(), []).append(sid)
        self.qids = [q.id for q in key.questions]
        self.qfold = {}
        for qid in self.qids:
            self.qfold.setdefault(qid.casefold(), []).append(qid)
        self.titles = {}
        for q in key.questions:
            for title in q.title.values():
                if isinstance(title, str) and title.strip():
                    self.titles.setdefault(_norm(title), set()).add(q.id)

    def student(self, value: str):
        """(key id or None, the id to report under)."""
        value = _strip_cell(value)
        if value in self.ids:
            return value, value
        folded = value.casefold()
        for table in (self.fold, self.emails):
            hits = table.get(folded, [])
            if len(hits) == 1:
                return hits[0], hits[0]
        return None, value

    def question(self, text: str):
        text = _strip_cell(text)
        if not text:
            return None
        if text in self.qids:
            return text
        hits = self.qfold.get(text.casefold(), [])
        if len(hits) == 1:
            return hits[0]
        # a header that starts with the id ("ex1.range: ...") or holds it in brackets
        best = None
        for qid in self.qids:
            if (text.startswith(qid) and not re.match(r"[\w.]", text[len(qid):len(qid) + 1])) \
                    or f"[{qid}]" in text or f"({qid})" in text:
                if best is None or len(qid) > len(best):
                    best = qid
        if best:
            return best
        norm = _norm(text)
        hits = self.titles.get(norm, set())
        if len(hits) == 1:
            return next(iter(hits))
        m = _RESPONSE_N.match(norm)
        if m and 1 <= int(m.group(1)) <= len(self.qids):
            return self.qids[int(m.group(1)) - 1]
        return None


def _find(header_norm: list, names: list) -> list:
    return [i for i, h in enumerate(header_norm) if h in names]


def _detect_layout(records: list, matcher: _Matcher) -> _Layout:
    layout = _Layout()
    first = next((r for r in records if r.fields and any(f.strip() for f in r.fields)), None)
    if first is None:
        raise GradeInputError("no records")
    header = [_strip_cell(f) for f in first.fields]
    norm = [_norm(h) for h in header]
    layout.width = len(header)
    layout.min_width = max((i + 1 for i, h in enumerate(header) if h), default=0)
    students = _find(norm, _STUDENT_HEADERS)
    questions = _find(norm, _QUESTION_HEADERS)
    answers = _find(norm, _ANSWER_HEADERS)
    stamps = _find(norm, _TIMESTAMP_HEADERS)
    data = [r for r in records if r is not first and r.fields]

    def pick_student(candidates):
        if len(candidates) <= 1:
            return candidates[0] if candidates else None

        def score(i):
            hits = sum(1 for r in data if i < len(r.fields)
                       and matcher.student(r.fields[i])[0] is not None)
            priority = min(_STUDENT_HEADERS.index(norm[i]), len(_STUDENT_HEADERS))
            return (-hits, priority, i)

        chosen = min(candidates, key=score)
        layout.notes.append(f"student ids read from column {header[chosen]!r}")
        return chosen

    if questions and answers:
        # long needs a student column too; "id" alone may be the question's
        layout.kind = "long"
        layout.question_col = questions[0]
        layout.answer_col = answers[0]
        students = [i for i in students if i not in (layout.question_col, layout.answer_col)]
        if not students:
            raise GradeInputError("long layout (question and answer columns) but no student "
                                  "column (id, student, aluno, matricula, email, username…)")
        layout.student_col = pick_student(students)
    elif not students and len(header) == 3 and matcher.question(header[1]) is not None \
            and matcher.question(header[0]) is None:
        # a headerless long file: student, question, answer
        layout.kind, layout.has_header = "long", False
        layout.student_col, layout.question_col, layout.answer_col = 0, 1, 2
        layout.notes.append("no header: columns read as student, question, answer")
        return layout
    else:
        mapped = {i: matcher.question(h) for i, h in enumerate(header)}
        mapped = {i: q for i, q in mapped.items() if q is not None and i not in students}
        if not mapped:
            raise GradeInputError(
                "cannot tell the layout: the header has no column for a question of the key "
                "and no question/answer columns (first line: "
                f"{_shorten(first.raw, 80)!r})")
        if not students:
            raise GradeInputError("no student column in the header (id, student, aluno, "
                                  "matricula, email, username…)")
        layout.kind = "wide"
        layout.student_col = pick_student(students)
        seen = {}
        for i in sorted(mapped):
            qid = mapped[i]
            if qid in seen:
                layout.unknown_cols[i] = header[i]
                layout.notes.append(f"column {header[i]!r} is a second column for {qid}; "
                                    f"column {header[seen[qid]]!r} is graded")
            else:
                seen[qid] = i
                layout.question_cols[i] = qid
    stamps = [i for i in stamps if i not in (layout.student_col, layout.question_col,
                                             layout.answer_col) and i not in layout.question_cols]
    layout.timestamp_col = stamps[0] if stamps else None
    used = {layout.student_col, layout.question_col, layout.answer_col, layout.timestamp_col}
    for i, h in enumerate(header):
        if i in used or i in layout.question_cols or i in layout.unknown_cols:
            continue
        n = norm[i]
        if layout.kind == "long" or n in _METADATA_HEADERS or n in _STUDENT_HEADERS \
                or n in _TIMESTAMP_HEADERS or n.startswith(_METADATA_PREFIXES) or not n:
            layout.ignored_cols[i] = h
        else:
            layout.unknown_cols[i] = h
    return layout


# -- timestamps ------------------------------------------------------------------------------

_MONTHS = {}
for _n, _names in enumerate([
        "jan january janeiro", "feb fev february fevereiro", "mar march marco",
        "apr abr april abril", "may mai maio", "jun june junho", "jul july julho",
        "aug ago august agosto", "sep sept set september setembro", "oct out october outubro",
        "nov november novembro", "dec dez december dezembro"], start=1):
    for _name in _names.split():
        _MONTHS[_name] = _n

_ISO = re.compile(r"(\d{4})[-/.](\d{1,2})[-/.](\d{1,2})")
_DMY = re.compile(r"(\d{1,2})[-/.](\d{1,2})[-/.](\d{2,4})")
_D_MONTH_Y = re.compile(r"(\d{1,2})(?:\s+de)?\s+([a-z]+)\.?(?:\s+de)?,?\s+(\d{4})")
_MONTH_D_Y = re.compile(r"([a-z]+)\.?\s+(\d{1,2}),?\s+(\d{4})")
_TIME = re.compile(r"(\d{1,2}):(\d{2})(?::(\d{2}))?\s*(am|pm|a\.m\.|p\.m\.)?")


def _timestamp(text: str, dayfirst: bool):
    t = _norm(text)
    date, rest = None, t
    m = _ISO.search(t)
    if m:
        date = (int(m.group(1)), int(m.group(2)), int(m.group(3)))
    else:
        m = _DMY.search(t)
        if m:
            a, b, y = int(m.group(1)), int(m.group(2)), int(m.group(3))
            y += 2000 if y < 100 else 0
            date = (y, b, a) if dayfirst else (y, a, b)
        else:
            m = _D_MONTH_Y.search(t)
            if m and m.group(2) in _MONTHS:
                date = (int(m.group(3)), _MONTHS[m.group(2)], int(m.group(1)))
            else:
                m = _MONTH_D_Y.search(t)
                if m and m.group(1) in _MONTHS:
                    date = (int(m.group(3)), _MONTHS[m.group(1)], int(m.group(2)))
    if date is None:
        return None
    y, mo, d = date
    if not (1 <= mo <= 12 and 1 <= d <= 31):
        return None
    rest = t[m.end():]
    hh = mm = ss = 0
    tm = _TIME.search(rest)
    if tm:
        hh, mm, ss = int(tm.group(1)), int(tm.group(2)), int(tm.group(3) or 0)
        ampm = tm.group(4)
        if ampm:
            if not 1 <= hh <= 12:
                return None
            hh = hh % 12 + (12 if ampm.startswith("p") else 0)
        if hh > 23 or mm > 59 or ss > 60:
            return None
    return (y, mo, d, hh, mm, ss)


def _dayfirst(values: list, lang: str) -> bool:
    for v in values:
        m = _DMY.search(_norm(v))
        if m and not _ISO.search(_norm(v)):
            if int(m.group(1)) > 12:
                return True
            if int(m.group(2)) > 12:
                return False
    return lang == "pt"


# --------------------------------------------------------------------------------------------
# the grading plan: which answer of which student is graded, and what every record became


@dataclasses.dataclass
class _Entry:
    """One answer (long) or one student row (wide) that passed the malformed checks."""

    record: _Record
    student: str            # id to report under
    known: bool
    answers: dict           # qid -> text
    unknown: dict           # question text/header -> text
    stamp: object = None


def _shorten(text: str, limit: int = 300) -> str:
    if len(text) <= limit:
        return text
    return text[:limit] + f"… ({len(text)} characters)"


class _Plan:
    def __init__(self):
        self.rows = {}          # line -> row dict for report.json
        self.reported = []      # row dicts that are listed in summary.md
        self.student_issues = {}  # report id -> list of issue texts
        self.unknown_students = {}  # report id -> {"lines": [...], "answers": {...}}
        self.answers = {}       # known sid -> qid -> {"answer", "line"}
        self.seen_known = set()

    def row(self, record: _Record, status: str, student=None, detail="", question=None):
        entry = {"line": record.line, "status": status, "fields": list(record.fields)}
        if student is not None:
            entry["student"] = student
        if question is not None:
            entry["question"] = question
        if detail:
            entry["detail"] = detail
        if record.error:
            entry["csv_error"] = record.error
        self.rows[record.line] = entry
        if status not in ("graded", "blank"):
            self.reported.append(dict(entry, contents=record.raw))
        return entry

    def issue(self, student: str, text: str):
        self.student_issues.setdefault(student, []).append(text)


def _fit(fields: list, layout: _Layout):
    """The row's fields padded to the header's width, or None when the row does not fit.

    Tolerated, as spreadsheets write them: a row missing only cells under trailing empty header
    cells, and a row with extra cells that are all empty (a trailing delimiter)."""
    n = len(fields)
    if n == layout.width:
        return fields
    if layout.min_width <= n < layout.width:
        return fields + [""] * (layout.width - n)
    if n > layout.width and not any(f.strip() for f in fields[layout.width:]):
        return fields[:layout.width]
    return None


def _plan(records: list, layout: _Layout, matcher: _Matcher, lang: str) -> _Plan:
    plan = _Plan()
    data = records
    header_fields = None
    if layout.has_header:
        first = next(r for r in records if r.fields and any(f.strip() for f in r.fields))
        header_fields = [_strip_cell(f) for f in first.fields]
        data = [r for r in records if r is not first]
        for r in records:
            if r is first:
                break
            plan.row(r, "blank")  # blank lines before the header
    entries = []
    for rec in data:
        if rec.error:
            plan.row(rec, "malformed", detail=f"unreadable CSV record: {rec.error}")
            continue
        fields = rec.fields
        if not fields or not any(f.strip() for f in fields):
            plan.row(rec, "blank")
            continue
        if header_fields is not None and [_strip_cell(f) for f in fields] == header_fields:
            plan.row(rec, "repeated-header", detail="a copy of the header line")
            continue
        sid_raw = fields[layout.student_col] if layout.student_col < len(fields) else ""
        known_id, report_id = matcher.student(sid_raw) if sid_raw.strip() else (None, "")
        fitted = _fit(fields, layout)
        if fitted is None:
            detail = f"{len(fields)} fields, expected {layout.width}: not graded"
            plan.row(rec, "malformed", student=report_id or None, detail=detail)
            if report_id:
                plan.issue(report_id, f"line {rec.line}: malformed row ({len(fields)} fields, "
                                      f"expected {layout.width}), not graded")
                if known_id is None:
                    plan.unknown_students.setdefault(report_id, {"lines": [], "answers": {}})
                    plan.unknown_students[report_id]["lines"].append(rec.line)
            continue
        if not report_id:
            plan.row(rec, "malformed", detail="empty student id: not graded")
            continue
        fields = fitted
        stamp_text = fields[layout.timestamp_col] if layout.timestamp_col is not None else ""
        if layout.kind == "wide":
            answers = {qid: fields[i] for i, qid in layout.question_cols.items()}
            unknown = {layout.unknown_cols[i]: fields[i] for i in sorted(layout.unknown_cols)
                       if fields[i].strip()}
            entries.append(_Entry(rec, report_id, known_id is not None, answers, unknown,
                                  stamp_text))
        else:
            qtext = fields[layout.question_col]
            if not qtext.strip():
                plan.row(rec, "malformed", student=report_id, detail="empty question: not graded")
                plan.issue(report_id, f"line {rec.line}: empty question, not graded")
                if known_id is None:
                    plan.unknown_students.setdefault(report_id, {"lines": [], "answers": {}})
                    plan.unknown_students[report_id]["lines"].append(rec.line)
                continue
            qid = matcher.question(qtext)
            answer = fields[layout.answer_col]
            if qid is None:
                entries.append(_Entry(rec, report_id, known_id is not None, {},
                                      {_strip_cell(qtext): answer}, stamp_text))
            else:
                entries.append(_Entry(rec, report_id, known_id is not None, {qid: answer}, {},
                                      stamp_text))

    # duplicates: the group key is the student (wide) or the student and question (long)
    def group_key(e):
        if layout.kind == "wide":
            return (e.student,)
        question = next(iter(e.answers), None)
        return (e.student, "q", question) if question else (e.student, "u", next(iter(e.unknown)))

    groups = {}
    for e in entries:
        groups.setdefault(group_key(e), []).append(e)
    dayfirst = _dayfirst([e.stamp for e in entries if e.stamp], lang)
    winners = []
    for gkey in sorted(groups, key=lambda k: groups[k][0].record.line):
        group = groups[gkey]
        if len(group) == 1:
            winners.append(group[0])
            continue
        stamps = [_timestamp(e.stamp, dayfirst) if e.stamp else None for e in group]
        by = "row order"
        if layout.timestamp_col is not None and all(s is not None for s in stamps):
            order = sorted(range(len(group)), key=lambda i: (stamps[i], group[i].record.line))
            by = "timestamp"
        else:
            order = list(range(len(group)))
        win = group[order[-1]]
        winners.append(win)
        what = "" if layout.kind == "wide" else f" for {gkey[2]}"
        for i in order[:-1]:
            loser = group[i]
            detail = f"duplicate{what}: superseded by line {win.record.line} (latest by {by})"
            plan.row(loser.record, "superseded", student=loser.student, detail=detail,
                     question=gkey[2] if layout.kind == "long" else None)
            plan.issue(loser.student, f"line {loser.record.line} superseded by line "
                                      f"{win.record.line}{what} (duplicate; latest by {by})")
    for e in sorted(winners, key=lambda e: e.record.line):
        question = None
        if layout.kind == "long":
            question = next(iter(e.answers), None) or next(iter(e.unknown))
        if not e.known:
            info = plan.unknown_students.setdefault(e.student, {"lines": [], "answers": {}})
            info["lines"].append(e.record.line)
            for qid, text in e.answers.items():
                info["answers"][qid] = {"answer": text, "line": e.record.line}
            for qtext, text in e.unknown.items():
                info["answers"][qtext] = {"answer": text, "line": e.record.line,
                                          "unknown_question": True}
            plan.row(e.record, "unknown-student", student=e.student, question=question,
                     detail="student not in the key: not graded")
            continue
        plan.seen_known.add(e.student)
        store = plan.answers.setdefault(e.student, {})
        for qid, text in e.answers.items():
            store[qid] = {"answer": text, "line": e.record.line}
        if e.unknown and layout.kind == "long":
            qtext, text = next(iter(e.unknown.items()))
            plan.row(e.record, "unknown-question", student=e.student, question=qtext,
                     detail=f"question {qtext!r} is not in the key: not graded")
            plan.issue(e.student, f"line {e.record.line}: unknown question {qtext!r}, "
                                  "not graded")
            continue
        entry = plan.row(e.record, "graded", student=e.student, question=question)
        if e.unknown:  # wide: values in columns that are no question of the key
            cols = ", ".join(repr(h) for h in e.unknown)
            entry["detail"] = f"values in unknown question column(s) {cols}: not graded"
            plan.reported.append(dict(entry, status="unknown-question", contents=e.record.raw))
            plan.issue(e.student, f"line {e.record.line}: answer(s) under unknown column(s) "
                                  f"{cols}, not graded")
    return plan


# --------------------------------------------------------------------------------------------
# grading


def _verdict_dict(verdict) -> dict:
    if isinstance(verdict, dict):
        data = verdict
    elif hasattr(verdict, "to_json"):
        data = verdict.to_json()
        if isinstance(data, str):
            data = json.loads(data)
    else:
        data = {k: getattr(verdict, k, None) for k in
                ("correct", "score", "feedback", "note", "understood")}
    score = data.get("score")
    score = float(score) if _is_number(score) else (1.0 if data.get("correct") else 0.0)
    return {"correct": bool(data.get("correct")), "score": min(1.0, max(0.0, score)),
            "feedback": str(data.get("feedback") or ""), "note": str(data.get("note") or ""),
            "understood": str(data.get("understood") or "")}


def _grade_task(task):
    """Runs in a worker: one answer through ``evaluate``; a plain dict back."""
    evaluate, spec, answer, lang = task
    return _verdict_dict(evaluate(spec, answer, lang=lang))


def _default_evaluate():
    try:
        from grader.compare import evaluate
    except ImportError as exc:
        raise GradeInputError(f"grader.evaluate is not available: {exc}") from None
    return evaluate


def _validate_specs(key: _Key) -> None:
    """The structure of every spec, through grader.compare.validate_spec (no SymPy)."""
    try:
        from grader.compare import validate_spec
    except ImportError:
        return
    for sid in sorted(key.students):
        for qid, spec in key.students[sid]["answers"].items():
            try:
                validate_spec(spec)
            except Exception as exc:  # SpecError, one line
                text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                raise GradeInputError(f"{key.path}: student {sid!r}, question {qid!r}: "
                                      f"{text}") from None


def _expected_text(expected) -> str:
    if isinstance(expected, dict):
        return ", ".join(f"{k} = {v}" for k, v in expected.items())
    if isinstance(expected, list):
        return "\n".join(", ".join(str(x) for x in row) if isinstance(row, list) else str(row)
                         for row in expected)
    return str(expected)


def warm_up(specs, evaluate=None, lang: str = "en") -> int:
    """Grade each spec's own expected value once in this process, before workers are forked.

    SymPy imports many of its modules lazily, on first use, and fills caches; doing that once
    here means every forked worker (and every replacement) inherits it, instead of each paying
    it inside its first answers' deadlines (measured: 25-40% less time over a fresh worker's
    first 750 answers). Only the key's own text is graded here, never a student's. Errors are
    ignored (the real grading reports them). Returns how many specs were graded.
    """
    if evaluate is None:
        evaluate = _default_evaluate()
    done = 0
    for spec in specs:
        try:
            evaluate(spec, _expected_text(spec.get("expected", "")), lang=lang)
            done += 1
        except Exception:  # noqa: BLE001 - a warm-up only
            pass
    return done


def _warm_up_specs(key: _Key) -> list:
    """One spec per answer type of the key (the first student's, in key order)."""
    by_type = {}
    for sid in sorted(key.students):
        for q in key.questions:
            spec = key.students[sid]["answers"].get(q.id)
            if spec is not None and spec["type"] not in by_type:
                by_type[spec["type"]] = spec
    return [by_type[t] for t in sorted(by_type)]


def _could_not_grade(note: str, lang: str, detail: str = "") -> dict:
    feedback = _timeout_feedback(lang, "timeout" if note == "timeout" else "worker-error")
    return {"correct": False, "score": 0.0, "feedback": feedback, "note": note,
            "understood": "", **({"detail": detail} if detail else {})}


def _run_grading(tasks: list, evaluate, lang: str, jobs: int, timeout: float, pool=None,
                 preload=()):
    payload = [(evaluate, spec, answer, lang) for (_sid, _qid, spec, answer) in tasks]
    if not payload:
        return []
    if pool is not None:
        outcomes = pool.map(_grade_task, payload, timeout=timeout, errors="return")
    else:
        with Pool(workers=max(1, min(jobs, len(payload))), timeout=timeout,
                  memory_mb=MEMORY_MB, preload=preload) as own:
            outcomes = own.map(_grade_task, payload, errors="return")
    results = []
    for outcome in outcomes:
        if isinstance(outcome, Timeout):
            results.append(_could_not_grade("timeout", lang))
        elif isinstance(outcome, WorkerError):
            results.append(_could_not_grade("worker-error", lang, str(outcome)))
        elif isinstance(outcome, BaseException):
            results.append(_could_not_grade("error", lang,
                                            f"{type(outcome).__name__}: {outcome}"))
        else:
            results.append(outcome)
    return results


# --------------------------------------------------------------------------------------------
# output


def _fmt(x: float) -> str:
    text = f"{round(x, 4):.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _fmt_l(x: float, lang: str) -> str:
    """A number as the reader of a Markdown file writes it (decimal comma in Portuguese)."""
    text = _fmt(x)
    return text.replace(".", ",") if lang == "pt" else text


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u200b-\u200f\u202a-\u202e\u2066-\u2069\ufeff]")


def _visible(text: str) -> str:
    """Control and bidi characters shown as \\uXXXX (they could disguise a feedback file)."""
    return _CONTROL.sub(lambda m: f"\\u{ord(m.group()):04x}", text)


def _md_code(text: str) -> str:
    text = _visible(text).replace("\r\n", "\n").replace("\r", "\n").replace("\n", " ⏎ ")
    if not text.strip():
        return "(—)"
    ticks = max((len(m) for m in re.findall(r"`+", text)), default=0)
    fence = "`" * (ticks + 1)
    pad = " " if text.startswith("`") or text.endswith("`") or ticks else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def _md_text(text: str) -> str:
    """Text from a verdict or the key, on one markdown line."""
    return _visible(text).replace("\r", " ").replace("\n", " ").strip()


def _md_cell(text: str) -> str:
    return _md_text(text).replace("|", "\\|")


def _csv_safe(text: str) -> str:
    """No spreadsheet formula from a cell we did not write ourselves."""
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


_SAFE_NAME = re.compile(r"[^A-Za-z0-9._@+-]")


def _feedback_names(ids: list) -> dict:
    names, used = {}, set()
    for sid in ids:
        base = _SAFE_NAME.sub("_", sid).lstrip(".")[:80] or "_"
        name = base
        if base != sid or base.casefold() in used:
            name = f"{base}-{hashlib.sha256(sid.encode('utf-8')).hexdigest()[:8]}"
        used.add(name.casefold())
        names[sid] = name + ".md"
    return names


def _atomic_write(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        if path.is_file() and path.read_bytes() == data:
            return
    except OSError:
        pass
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _category(result: dict | None, state: str) -> str:
    if state != "graded":
        return state
    note = result["note"]
    if note in COULD_NOT_GRADE:
        return "timeout"
    if note in PARSE_NOTES:
        return "unparsable"
    if result["correct"]:
        return "right"
    return "partial" if result["score"] > 0 else "wrong"


def _verdict_label(cat: str, result: dict | None, labels: dict) -> str:
    if cat == "timeout":
        return labels.get(result["note"], labels["could not grade"])
    if cat == "partial":
        return f"{labels['partial']} ({_fmt_l(result['score'], labels['_lang'])})"
    return labels[cat]


def _title(q: _Question, lang: str) -> str:
    for candidate in (lang, "en", "pt"):
        t = q.title.get(candidate)
        if isinstance(t, str) and t.strip():
            return t
    return next((t for t in q.title.values() if isinstance(t, str) and t.strip()), "")


# --------------------------------------------------------------------------------------------
# the entry points


def read_responses(csv_path, key: _Key, lang: str | None = None):
    """Decode, split and plan a responses CSV (no grading). Returns a dict of what was read."""
    csv_path = Path(csv_path)
    try:
        data = csv_path.read_bytes()
    except FileNotFoundError:
        raise GradeInputError(f"{csv_path}: no such file") from None
    except IsADirectoryError:
        raise GradeInputError(f"{csv_path}: is a directory, not a CSV file") from None
    except OSError as exc:
        raise GradeInputError(f"{csv_path}: cannot read: {exc.strerror or exc}") from None
    text, encoding = _decode(data)
    if not text.strip():
        raise GradeInputError(f"{csv_path}: empty file")
    delimiter = _detect_delimiter(text)
    records = _split_records(text, delimiter)
    matcher = _Matcher(key)
    try:
        layout = _detect_layout(records, matcher)
    except GradeInputError as exc:
        raise GradeInputError(f"{csv_path}: {exc}") from None
    first = next(r for r in records if r.fields and any(f.strip() for f in r.fields))
    header_norm = " ".join(_norm(f) for f in first.fields)
    brazilian = (delimiter == ";" or encoding in ("windows-1252", "latin-1")
                 or any(w in header_norm for w in _PT_HEADER_WORDS))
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
    plan = _plan(records, layout, matcher, lang)
    return {"encoding": encoding, "delimiter": delimiter, "records": records,
            "layout": layout, "plan": plan, "lang": lang, "lang_reason": why,
            "header": [_strip_cell(f) for f in first.fields] if layout.has_header else None,
            "header_line": first.line if layout.has_header else None}


def grade_file(key_path, csv_path, out_dir=None, lang=None, jobs: int = DEFAULT_JOBS,
               timeout: float = DEFAULT_TIMEOUT, *, evaluate=None, pool=None) -> Summary:
    """Grade a CSV of responses against a key; write the output files; return a Summary.

    ``evaluate(spec, answer, lang=...)`` defaults to ``grader.evaluate`` (pass another module
    level function to test); ``pool`` lets a caller reuse a :class:`grader.sandbox.Pool`.
    """
    if jobs is None or int(jobs) < 1:
        raise GradeInputError("--jobs must be at least 1")
    if timeout is None or not (float(timeout) > 0):
        raise GradeInputError("--timeout must be a positive number of seconds")
    key = load_key(key_path)
    preload = ()
    if evaluate is None:
        evaluate = _default_evaluate()
        _validate_specs(key)
        preload = ("grader.answers",)  # SymPy imported once here, not in every worker
    csv_path = Path(csv_path)
    read = read_responses(csv_path, key, lang)
    lang = read["lang"]
    plan, layout = read["plan"], read["layout"]
    out = Path(out_dir) if out_dir else csv_path.parent / f"{csv_path.stem}-grades"
    if out.exists() and not out.is_dir():
        raise GradeInputError(f"{out}: exists and is not a directory")

    known_ids = sorted(key.students)
    tasks, cells = [], {}
    for sid in known_ids:
        specs = key.students[sid]["answers"]
        given = plan.answers.get(sid, {})
        for q in key.questions:
            spec = specs.get(q.id)
            got = given.get(q.id)
            if spec is None:
                cells[(sid, q.id)] = {"state": "no-key", **(got or {})}
            elif got is None or not got["answer"].strip():
                cells[(sid, q.id)] = {"state": "missing", **(got or {})}
            else:
                cells[(sid, q.id)] = {"state": "graded", **got}
                tasks.append((sid, q.id, spec, got["answer"]))
    if preload and tasks and pool is None:
        warm_up(_warm_up_specs(key), evaluate)  # the key's text is in the grader's (en) syntax
    results = _run_grading(tasks, evaluate, lang, int(jobs), float(timeout), pool, preload)
    for (sid, qid, _spec, _answer), result in zip(tasks, results):
        cells[(sid, qid)]["result"] = result

    labels = _LABELS[lang]
    all_ids = known_ids + sorted(set(plan.unknown_students) - set(key.students))
    names = _feedback_names(all_ids)
    students_out, grade_rows = [], []
    q_stats = {q.id: {"right": 0, "partial": 0, "wrong": 0, "unparsable": 0, "timeout": 0,
                      "missing": 0, "scores": [], "notes": {}, "mistakes": {}}
               for q in key.questions}
    could_not = 0
    for sid in all_ids:
        known = sid in key.students
        issues = list(plan.student_issues.get(sid, []))
        answers_out, row_cells = {}, []
        total = maxi = 0.0
        if known:
            specs = key.students[sid]["answers"]
            if sid not in plan.seen_known:
                issues.insert(0, "no responses found")
            for q in key.questions:
                cell = cells[(sid, q.id)]
                spec = specs.get(q.id)
                points = float(spec.get("points", q.points)) if spec else 0.0
                result = cell.get("result")
                cat = _category(result, cell["state"])
                earned = result["score"] * points if result and cat != "timeout" else 0.0
                entry = {"state": cell["state"], "category": cat, "points": points,
                         "earned": round(earned, 6)}
                if "answer" in cell:
                    entry.update(answer=cell["answer"], line=cell["line"])
                if result:
                    entry.update({k: result[k] for k in ("correct", "score", "note",
                                                         "feedback", "understood")})
                    if "detail" in result:
                        entry["detail"] = result["detail"]
                answers_out[q.id] = entry
                if spec:
                    maxi += points
                    total += earned
                st = q_stats[q.id]
                if cat in st:
                    st[cat] += 1
                if cat == "timeout":
                    could_not += 1
                    issues.append(f"{q.id}: {labels['could not grade']} ({result['note']})")
                    row_cells.append("")
                elif cat == "no-key":
                    row_cells.append("")
                else:
                    st["scores"].append(result["score"] if result else 0.0)
                    row_cells.append(_fmt(earned))
                if result and cat != "timeout":
                    note = result["note"] or "(none)"
                    table = st["mistakes"] if note.startswith("mistake:") else st["notes"]
                    table[note] = table.get(note, 0) + 1
            grade_rows.append([_csv_safe(sid), _csv_safe(key.students[sid]["name"]), *row_cells,
                               _fmt(total), _fmt(maxi), _csv_safe("; ".join(issues))])
        else:
            info = plan.unknown_students[sid]
            seen_lines = sorted(set(info["lines"]))
            plural = "s" if len(seen_lines) > 1 else ""
            issues.insert(0, f"not in the key: not graded (line{plural} "
                             + ", ".join(str(x) for x in seen_lines) + ")")
            answers_out = {k: dict(v) for k, v in sorted(info["answers"].items())}
            grade_rows.append([_csv_safe(sid), "", *[""] * len(key.questions), "", "",
                               _csv_safe("; ".join(issues))])
        students_out.append({"id": sid, "known": known,
                             "name": key.students[sid]["name"] if known else "",
                             "feedback_file": f"feedback/{names[sid]}",
                             "total": round(total, 6) if known else None,
                             "max": round(maxi, 6) if known else None,
                             "issues": issues, "answers": answers_out})

    # --- grades.csv
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["student", "name", *[q.id for q in key.questions], "total", "max",
                     "issues"])
    writer.writerows(grade_rows)
    files = {"grades.csv": buf.getvalue().encode("utf-8")}

    # --- feedback/<student>.md
    for st in students_out:
        files[st["feedback_file"]] = _feedback_md(st, key, labels, lang).encode("utf-8")

    # --- summary and report
    questions_out = []
    for q in key.questions:
        st = q_stats[q.id]
        scores = st.pop("scores")
        questions_out.append({
            "id": q.id, "title": _title(q, lang), "points": q.points,
            "answers": len(scores),
            "mean": round(sum(scores) / len(scores), 6) if scores else None,
            "counts": {k: st[k] for k in ("right", "partial", "wrong", "unparsable", "timeout",
                                          "missing")},
            "notes": dict(sorted(st["notes"].items(), key=lambda kv: (-kv[1], kv[0]))),
            "mistakes": dict(sorted(st["mistakes"].items(), key=lambda kv: (-kv[1], kv[0]))),
        })
    rows = [plan.rows[line] for line in sorted(plan.rows)]
    reported = sorted(plan.reported, key=lambda r: (r["line"], r["status"]))
    data_records = len(read["records"]) - (1 if layout.has_header else 0)
    report = {
        "format": "grader-report", "version": 1,
        "key": {"file": key.path.name, "set": key.set, "languages": key.languages,
                "questions": [q.id for q in key.questions], "students": len(key.students)},
        "input": {"file": csv_path.name, "encoding": read["encoding"],
                  "delimiter": read["delimiter"], "layout": layout.kind,
                  "header_line": read["header_line"], "records": data_records,
                  "columns": layout.describe(read["header"]) if read["header"] else None,
                  "notes": layout.notes},
        "lang": lang, "lang_reason": read["lang_reason"], "timeout": float(timeout),
        "totals": {"students": len(students_out),
                   "unknown_students": sum(1 for s in students_out if not s["known"]),
                   "answers_graded": len(tasks), "could_not_grade": could_not,
                   "reported_rows": len(reported),
                   "rows_by_status": _count(r["status"] for r in rows)},
        "questions": questions_out,
        "students": students_out,
        "rows": rows,
        "reported": reported,
    }
    files["summary.md"] = _summary_md(report, key, labels, lang).encode("utf-8")
    files["report.json"] = (json.dumps(report, ensure_ascii=False, indent=1, sort_keys=True)
                            + "\n").encode("utf-8")
    try:
        out.mkdir(parents=True, exist_ok=True)
        order = sorted(f for f in files if f.startswith("feedback/")) + \
            ["grades.csv", "summary.md", "report.json"]
        for name in order:
            _atomic_write(out / name, files[name])
        keep = {Path(f).name for f in files if f.startswith("feedback/")}
        for stale in sorted((out / "feedback").glob("*.md")):
            if stale.name not in keep:
                stale.unlink()
    except OSError as exc:
        raise GradeInputError(f"{out}: cannot write: {exc.strerror or exc}") from None
    return Summary(out_dir=str(out), layout=layout.kind, delimiter=read["delimiter"],
                   encoding=read["encoding"], lang=lang, records=data_records,
                   students=len(students_out),
                   unknown_students=report["totals"]["unknown_students"],
                   answers_graded=len(tasks), could_not_grade=could_not,
                   reported=len(reported), files=sorted(files))


def _count(items) -> dict:
    out = {}
    for item in items:
        out[item] = out.get(item, 0) + 1
    return dict(sorted(out.items()))


def _understood_line(text: str, labels: dict, lang: str) -> str:
    """The grader's "understood" text, which may already carry its label ("Entendi: ...")."""
    text = _md_text(text)
    prefixes = [f"{labels['understood']}:"]
    try:
        from grader import messages
        prefixes.append(messages.text("understood", lang, value="").strip())
    except Exception:
        pass
    if any(p and text.startswith(p) for p in prefixes):
        return text
    return f"{labels['understood']}: {text}"


def _feedback_md(st: dict, key: _Key, labels: dict, lang: str) -> str:
    head = st["id"] + (f" — {st['name']}" if st["name"] else "")
    lines = [f"# {labels['feedback']}: {_md_text(head)}", ""]
    if key.set:
        lines.append(f"{labels['set']}: {_md_text(key.set)}  ")
    if not st["known"]:
        lines += ["", labels["unknown"], ""]
        for qtext, a in st["answers"].items():
            lines.append(f"- {_md_text(qtext)}: {_md_code(a['answer'])}")
        return "\n".join(lines).rstrip() + "\n"
    lines += [f"{labels['total']}: {_fmt_l(st['total'], lang)} / {_fmt_l(st['max'], lang)}", ""]
    for q in key.questions:
        a = st["answers"][q.id]
        title = _title(q, lang)
        lines.append(f"## {_md_text(q.id)}" + (f" — {_md_text(title)}" if title else ""))
        lines.append("")
        cat = a["category"]
        if cat == "no-key":
            lines += [f"- {labels['verdict']}: {labels['no-key']}", ""]
            continue
        lines.append(f"- {labels['answer']}: {_md_code(a.get('answer', ''))}")
        if a.get("understood"):
            lines.append(f"- {_understood_line(a['understood'], labels, lang)}")
        lines.append(f"- {labels['verdict']}: {_verdict_label(cat, a, labels)}")
        if a.get("feedback"):
            lines.append(f"- {labels['comment']}: {_md_text(a['feedback'])}")
        if cat != "timeout":
            lines.append(f"- {labels['points']}: {_fmt_l(a['earned'], lang)} / "
                         f"{_fmt_l(a['points'], lang)}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


_SUMMARY = {
    "en": {"title": "Summary", "file": "Responses", "questions": "Questions",
           "question": "question", "points": "points", "mean": "mean score", "answers": "answers",
           "right": "right", "partial": "partial", "wrong": "wrong", "unparsable": "unparsable",
           "timeout": "could not grade", "missing": "missing", "notes": "Notes",
           "mistakes": "Known mistakes", "note": "note", "count": "count", "share": "share",
           "reported": "Reported rows", "line": "line", "status": "status",
           "student": "student", "detail": "detail", "contents": "contents",
           "none": "None.", "mean_def": "Mean score: over the students who have the question "
           "in their key, a missing answer counting 0 and an answer that could not be graded "
           "left out; 1 = full marks.",
           "students": "students in the key", "unknown": "unknown students",
           "graded": "answers graded", "records": "records", "lang": "language",
           "failures": "Answers that could not be graded (not timeouts)"},
    "pt": {"title": "Resumo", "file": "Respostas", "questions": "Questões",
           "question": "questão", "points": "pontos", "mean": "nota média",
           "answers": "respostas",
           "right": "certas", "partial": "parciais", "wrong": "erradas",
           "unparsable": "ilegíveis", "timeout": "não corrigidas", "missing": "em branco",
           "notes": "Notas", "mistakes": "Erros conhecidos", "note": "nota", "count": "vezes",
           "share": "fração", "reported": "Linhas relatadas", "line": "linha",
           "status": "situação", "student": "aluno", "detail": "detalhe",
           "contents": "conteúdo", "none": "Nenhuma.",
           "mean_def": "Nota média: entre os alunos que têm a questão no gabarito, resposta em "
           "branco conta 0 e resposta não corrigida fica de fora; 1 = nota máxima.",
           "students": "alunos no gabarito", "unknown": "alunos desconhecidos",
           "graded": "respostas corrigidas", "records": "registros", "lang": "idioma",
           "failures": "Respostas que não puderam ser corrigidas (sem ser por tempo)"},
}


def _summary_md(report: dict, key: _Key, labels: dict, lang: str) -> str:
    t = _SUMMARY[lang]
    inp, tot = report["input"], report["totals"]
    delim = {"\t": "tab"}.get(inp["delimiter"], inp["delimiter"])
    lines = [f"# {t['title']}" + (f" — {_md_text(key.set)}" if key.set else ""), ""]
    lines.append(f"{t['file']}: `{_md_text(inp['file'])}` — {inp['records']} {t['records']}, "
                 f"{inp['layout']}, `{delim}`, {inp['encoding']}; {t['lang']}: {report['lang']}  ")
    lines.append(f"{t['students']}: {len(key.students)}; {t['unknown']}: "
                 f"{tot['unknown_students']}; {t['graded']}: {tot['answers_graded']}; "
                 f"{t['timeout']}: {tot['could_not_grade']}; {t['reported']}: "
                 f"{tot['reported_rows']}")
    lines += ["", f"## {t['questions']}", "",
              f"| {t['question']} | {t['points']} | {t['mean']} | {t['right']} | "
              f"{t['partial']} | {t['wrong']} | {t['unparsable']} | {t['timeout']} | "
              f"{t['missing']} |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for q in report["questions"]:
        c = q["counts"]
        mean = "—" if q["mean"] is None else f"{q['mean']:.2f}"
        if lang == "pt":
            mean = mean.replace(".", ",")
        lines.append(f"| {_md_cell(q['id'])} | {_fmt_l(q['points'], lang)} | {mean} | "
                     f"{c['right']} | {c['partial']} | {c['wrong']} | {c['unparsable']} | "
                     f"{c['timeout']} | {c['missing']} |")
    lines += ["", t["mean_def"], ""]
    for q in report["questions"]:
        title = f" — {_md_text(q['title'])}" if q["title"] else ""
        lines += [f"### {_md_text(q['id'])}{title}", ""]
        graded = q["answers"] - q["counts"]["missing"]
        for table_name in ("mistakes", "notes"):
            table = q[table_name]
            if not table:
                continue
            lines += [f"{t[table_name]}:", "", f"| {t['note']} | {t['count']} | {t['share']} |",
                      "|---|---:|---:|"]
            for note, n in table.items():
                share = f"{n / graded:.0%}" if graded else "—"
                lines.append(f"| {_md_cell(note)} | {n} | {share} |")
            lines.append("")
        if not q["mistakes"] and not q["notes"]:
            lines += [t["none"], ""]
    failures = [(s["id"], qid, a) for s in report["students"] if s["known"]
                for qid, a in s["answers"].items()
                if a.get("category") == "timeout" and a.get("note") != "timeout"]
    if failures:
        lines += [f"## {t['failures']}", "", f"| {t['student']} | {t['question']} | "
                  f"{t['note']} | {t['detail']} |", "|---|---|---|---|"]
        for sid, qid, a in failures:
            lines.append(f"| {_md_cell(sid)} | {_md_cell(qid)} | {_md_cell(a['note'])} | "
                         f"{_md_cell(a.get('detail', ''))} |")
        lines.append("")
    lines += [f"## {t['reported']}", ""]
    if not report["reported"]:
        lines += [t["none"]]
    else:
        lines += [f"| {t['line']} | {t['status']} | {t['student']} | {t['detail']} | "
                  f"{t['contents']} |", "|---:|---|---|---|---|"]
        for r in report["reported"]:
            lines.append(f"| {r['line']} | {r['status']} | {_md_cell(r.get('student', ''))} | "
                         f"{_md_cell(r.get('detail', ''))} | "
                         f"{_md_code(_shorten(r['contents'])).replace('|', chr(92) + '|')} |")
    return "\n".join(lines).rstrip() + "\n"


def add_grade_arguments(parser) -> None:
    """The arguments of ``grader grade`` (for cli.py, if it wants them)."""
    parser.add_argument("key", help="answer key JSON written by exgen")
    parser.add_argument("responses", help="CSV of responses (Moodle, Google Forms, long/wide)")
    parser.add_argument("--out", default=None,
                        help="output directory (default: <csv name>-grades next to the CSV)")
    parser.add_argument("--lang", choices=["pt", "en"], default=None,
                        help="language of the answers and feedback (default: from key and file)")
    parser.add_argument("--jobs", type=int, default=DEFAULT_JOBS,
                        help=f"worker processes (default {DEFAULT_JOBS})")
    parser.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT,
                        help=f"seconds per answer (default {DEFAULT_TIMEOUT:g})")


def grade_command(args) -> int:
    """``grader grade``: 0 when graded (even with reported rows), 2 on a user error."""
    try:
        summary = grade_file(args.key, args.responses, getattr(args, "out", None),
                             lang=getattr(args, "lang", None),
                             jobs=getattr(args, "jobs", None) or DEFAULT_JOBS,
                             timeout=getattr(args, "timeout", None) or DEFAULT_TIMEOUT)
    except GradeInputError as exc:
        print(f"grader: error: {exc}", file=sys.stderr)
        return 2
    print(f"graded {summary.students} students ({summary.answers_graded} answers, "
          f"{summary.could_not_grade} could not be graded, {summary.reported} rows reported) "
          f"-> {summary.out_dir}")
    return 0
