"""The layout of a responses CSV, from its header: long (a student, a question and an answer
column) or wide (a student column and a column per question), and which column is what; and
the matching of CSV text to the key's entries and questions (ids, e-mails, titles, Moodle's
``Response N``)."""

from __future__ import annotations

import re
import unicodedata

from grader.batch.csvfile import Record, shorten, strip_cell
from grader.batch.errors import GradeInputError
from grader.key import Key

__all__ = ["Layout", "Matcher", "detect_layout", "norm", "PT_HEADER_WORDS"]


def norm(text: str) -> str:
    """Header comparison form: no accents, case-folded, single spaces, no outer punctuation."""
    text = unicodedata.normalize("NFKD", text)
    text = "".join(c for c in text if not unicodedata.combining(c))
    text = re.sub(r"\s+", " ", text.casefold()).strip()
    return text.strip(" :.*?")


STUDENT_HEADERS = [  # by priority when values do not decide
    "student id", "student", "id", "aluno", "estudante", "matricula", "numero de matricula",
    "ra", "id number", "numero de identificacao", "username", "nome de usuario", "usuario",
    "user", "login", "email", "e-mail", "email address", "endereco de email",
    "endereco de e-mail", "student_id", "student-id", "id do aluno", "codigo",
]
QUESTION_HEADERS = ["question", "question id", "question_id", "qid", "questao", "pergunta",
                     "item", "id da questao", "exercicio", "exercise"]
ANSWER_HEADERS = ["answer", "resposta", "response", "student answer", "resposta do aluno",
                   "valor", "value"]
TIMESTAMP_HEADERS = ["timestamp", "carimbo de data/hora", "data/hora", "date/time",
                      "submitted", "submitted on", "enviado em", "completed", "concluido",
                      "concluida", "concluido em", "concluida em", "finished", "completo",
                      "terminado", "terminado em", "finalizado em", "data", "date",
                      "time", "hora", "submission time"]
METADATA_HEADERS = ["name", "nome", "full name", "nome completo", "first name", "surname",
                     "last name", "sobrenome", "primeiro nome", "nome de usuario", "state",
                     "estado", "status", "started on", "iniciado em", "time taken",
                     "tempo utilizado", "tempo gasto", "institution", "instituicao",
                     "department", "departamento", "turma", "class", "section", "secao",
                     "score", "pontuacao", "grade", "nota", "total", "city", "cidade",
                     "ip address", "endereco ip", "group", "grupo", "attempt", "tentativa"]
METADATA_PREFIXES = ("grade/", "nota/", "avaliar/", "avaliacao/", "marks/", "notas/",
                      "right answer", "resposta correta", "question ", "questao ", "q. ",
                      "pergunta ")
PT_HEADER_WORDS = ("aluno", "matricula", "resposta", "questao", "pergunta", "carimbo",
                    "endereco de e", "nome", "estudante")
_RESPONSE_N = re.compile(r"^(?:response|resposta|answer)\s*(\d+)$")


class Layout:
    """What the header says: which column is what (indices are 0-based)."""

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
        """Each column's role, as report.json lists them."""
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


class Matcher:
    """Maps CSV text to the key's entries (students) and questions."""

    def __init__(self, key: Key):
        self.ids = set(key.entries)
        self.fold = {}
        for sid in key.entries:
            self.fold.setdefault(sid.casefold(), []).append(sid)
        self.emails = {}
        for sid, entry in key.entries.items():
            if entry.email:
                self.emails.setdefault(entry.email.strip().casefold(), []).append(sid)
        self.qids = [q.id for q in key.questions]
        self.qfold = {}
        for qid in self.qids:
            self.qfold.setdefault(qid.casefold(), []).append(qid)
        self.titles = {}
        for q in key.questions:
            for title in q.title.values():
                if isinstance(title, str) and title.strip():
                    self.titles.setdefault(norm(title), set()).add(q.id)

    def student(self, value: str):
        """(key id or None, the id to report under)."""
        value = strip_cell(value)
        if value in self.ids:
            return value, value
        folded = value.casefold()
        for table in (self.fold, self.emails):
            hits = table.get(folded, [])
            if len(hits) == 1:
                return hits[0], hits[0]
        return None, value

    def question(self, text: str):
        text = strip_cell(text)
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
        folded = norm(text)
        hits = self.titles.get(folded, set())
        if len(hits) == 1:
            return next(iter(hits))
        m = _RESPONSE_N.match(folded)
        if m and 1 <= int(m.group(1)) <= len(self.qids):
            return self.qids[int(m.group(1)) - 1]
        return None


def _find(header_norm: list, names: list) -> list:
    return [i for i, h in enumerate(header_norm) if h in names]


def detect_layout(records: list[Record], matcher: Matcher) -> Layout:
    """The layout of the header record (the first that is not blank); GradeInputError when it
    cannot be told."""
    layout = Layout()
    first = next((r for r in records if r.fields and any(f.strip() for f in r.fields)), None)
    if first is None:
        raise GradeInputError("no records")
    header = [strip_cell(f) for f in first.fields]
    folded = [norm(h) for h in header]
    layout.width = len(header)
    layout.min_width = max((i + 1 for i, h in enumerate(header) if h), default=0)
    students = _find(folded, STUDENT_HEADERS)
    questions = _find(folded, QUESTION_HEADERS)
    answers = _find(folded, ANSWER_HEADERS)
    stamps = _find(folded, TIMESTAMP_HEADERS)
    data = [r for r in records if r is not first and r.fields]

    def pick_student(candidates):
        if len(candidates) <= 1:
            return candidates[0] if candidates else None

        def score(i):
            hits = sum(1 for r in data if i < len(r.fields)
                       and matcher.student(r.fields[i])[0] is not None)
            priority = min(STUDENT_HEADERS.index(folded[i]), len(STUDENT_HEADERS))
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
                f"{shorten(first.raw, 80)!r})")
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
        n = folded[i]
        if layout.kind == "long" or n in METADATA_HEADERS or n in STUDENT_HEADERS \
                or n in TIMESTAMP_HEADERS or n.startswith(METADATA_PREFIXES) or not n:
            layout.ignored_cols[i] = h
        else:
            layout.unknown_cols[i] = h
    return layout
