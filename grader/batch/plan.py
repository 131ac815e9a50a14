"""The grading plan: what every CSV record became (graded, superseded, malformed, unknown
student or question, repeated header, blank), which answer of which entry is graded, and, per
entry and question of the key, what there is to grade."""

from __future__ import annotations

import dataclasses

from grader.batch.csvfile import Record, is_blank, strip_cell
from grader.batch.layout import Layout, Matcher
from grader.batch.timestamps import is_dayfirst, timestamp
from grader.key import Key

__all__ = ["Plan", "make_plan", "grading_tasks"]


@dataclasses.dataclass
class _Row:
    """One answer (long) or one student row (wide) that passed the malformed checks."""

    record: Record
    student: str            # id to report under
    known: bool
    answers: dict           # qid -> text
    unknown: dict           # question text/header -> text
    stamp: object = None


class Plan:
    """What the records became (``rows`` for report.json, ``reported`` for summary.md) and the
    answers to grade."""

    def __init__(self):
        self.rows = {}          # line -> row dict for report.json
        self.reported = []      # row dicts that are listed in summary.md
        self.student_issues = {}  # report id -> list of issue texts
        self.unknown_students = {}  # report id -> {"lines": [...], "answers": {...}}
        self.answers = {}       # known sid -> qid -> {"answer", "line"}
        self.seen_known = set()

    def row(self, record: Record, status: str, student=None, detail="", question=None):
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

    def unknown_student(self, student: str, line: int) -> dict:
        """The record of a student not in the key, with ``line`` added to its lines."""
        info = self.unknown_students.setdefault(student, {"lines": [], "answers": {}})
        info["lines"].append(line)
        return info


def _fit(fields: list, layout: Layout):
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


def make_plan(records: list[Record], layout: Layout, matcher: Matcher, lang: str) -> Plan:
    """Every record accounted for; of duplicates the latest wins (by the timestamp column when
    every timestamp of the group reads, else by row order)."""
    plan = Plan()
    answered = _answered(records, layout, matcher, plan)
    for row in sorted(_latest(answered, layout, lang, plan), key=lambda r: r.record.line):
        _place(row, layout, plan)
    return plan


def _answered(records: list[Record], layout: Layout, matcher: Matcher, plan: Plan) -> list[_Row]:
    """The rows with answers; the others get their status in the plan."""
    data = records
    header_fields = None
    if layout.has_header:
        first = next(r for r in records if r.fields and any(f.strip() for f in r.fields))
        header_fields = [strip_cell(f) for f in first.fields]
        data = [r for r in records if r is not first]
        for r in records:
            if r is first:
                break
            plan.row(r, "blank")  # blank lines before the header
    answered = []
    for rec in data:
        if rec.error:
            sid_raw = rec.fields[layout.student_col] if layout.student_col < len(rec.fields) \
                else ""
            known_id, report_id = matcher.student(sid_raw) if sid_raw.strip() else (None, "")
            detail = f"unreadable CSV record: {rec.error}"
            plan.row(rec, "malformed", student=report_id or None, detail=detail)
            if report_id:
                plan.issue(report_id, f"line {rec.line}: unreadable CSV record "
                                      f"({rec.error.split(':')[0]}), not graded")
                if known_id is None:
                    plan.unknown_student(report_id, rec.line)
            continue
        fields = rec.fields
        if not fields or not any(f.strip() for f in fields):
            plan.row(rec, "blank")
            continue
        if header_fields is not None and [strip_cell(f) for f in fields] == header_fields:
            plan.row(rec, "repeated-header", detail="a copy of the header line")
            continue
        sid_raw = fields[layout.student_col] if layout.student_col < len(fields) else ""
        known_id, report_id = matcher.student(sid_raw) if sid_raw.strip() else (None, "")
        known = known_id is not None
        fitted = _fit(fields, layout)
        if fitted is None:
            detail = f"{len(fields)} fields, expected {layout.width}: not graded"
            plan.row(rec, "malformed", student=report_id or None, detail=detail)
            if report_id:
                plan.issue(report_id, f"line {rec.line}: malformed row ({len(fields)} fields, "
                                      f"expected {layout.width}), not graded")
                if not known:
                    plan.unknown_student(report_id, rec.line)
            continue
        if not report_id:
            plan.row(rec, "malformed", detail="empty student id: not graded")
            continue
        fields = fitted
        stamp = fields[layout.timestamp_col] if layout.timestamp_col is not None else ""
        if layout.kind == "wide":
            answers = {qid: fields[i] for i, qid in layout.question_cols.items()}
            unknown = {layout.unknown_cols[i]: fields[i] for i in sorted(layout.unknown_cols)
                       if not is_blank(fields[i])}
            answered.append(_Row(rec, report_id, known, answers, unknown, stamp))
            continue
        qtext = fields[layout.question_col]
        if not qtext.strip():
            plan.row(rec, "malformed", student=report_id, detail="empty question: not graded")
            plan.issue(report_id, f"line {rec.line}: empty question, not graded")
            if not known:
                plan.unknown_student(report_id, rec.line)
            continue
        qid = matcher.question(qtext)
        answer = fields[layout.answer_col]
        if qid is None:
            answered.append(_Row(rec, report_id, known, {}, {strip_cell(qtext): answer}, stamp))
        else:
            answered.append(_Row(rec, report_id, known, {qid: answer}, {}, stamp))
    return answered


def _latest(answered: list[_Row], layout: Layout, lang: str, plan: Plan) -> list[_Row]:
    """The latest row of each student (wide) or student and question (long); the others are
    superseded."""

    def group_key(e):
        if layout.kind == "wide":
            return (e.student,)
        question = next(iter(e.answers), None)
        return (e.student, "q", question) if question else (e.student, "u", next(iter(e.unknown)))

    groups = {}
    for e in answered:
        groups.setdefault(group_key(e), []).append(e)
    dayfirst = is_dayfirst([e.stamp for e in answered if e.stamp], lang)
    winners = []
    for gkey in sorted(groups, key=lambda k: groups[k][0].record.line):
        group = groups[gkey]
        if len(group) == 1:
            winners.append(group[0])
            continue
        stamps = [timestamp(e.stamp, dayfirst) if e.stamp else None for e in group]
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
    return winners


def _place(e: _Row, layout: Layout, plan: Plan) -> None:
    """A winning row: its answers stored for grading (or kept as an unknown student's)."""
    question = None
    if layout.kind == "long":
        question = next(iter(e.answers), None) or next(iter(e.unknown))
    if not e.known:
        info = plan.unknown_student(e.student, e.record.line)
        for qid, text in e.answers.items():
            info["answers"][qid] = {"answer": text, "line": e.record.line}
        for qtext, text in e.unknown.items():
            info["answers"][qtext] = {"answer": text, "line": e.record.line,
                                      "unknown_question": True}
        plan.row(e.record, "unknown-student", student=e.student, question=question,
                 detail="student not in the key: not graded")
        return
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
        return
    entry = plan.row(e.record, "graded", student=e.student, question=question)
    if e.unknown:  # wide: values in columns that are no question of the key
        cols = ", ".join(repr(h) for h in e.unknown)
        entry["detail"] = f"values in unknown question column(s) {cols}: not graded"
        plan.reported.append(dict(entry, status="unknown-question", contents=e.record.raw))
        plan.issue(e.student, f"line {e.record.line}: answer(s) under unknown column(s) "
                              f"{cols}, not graded")


def grading_tasks(key: Key, plan: Plan) -> tuple[dict, list]:
    """``cells``: per (entry id, question id) of the key, its state (``no-key``, ``missing`` or
    ``graded``) with the answer and line when there is one; ``tasks``: the (entry id, question
    id, spec, answer) to grade, in entry then question order."""
    tasks, cells = [], {}
    for sid in sorted(key.entries):
        specs = key.entries[sid].answers
        given = plan.answers.get(sid, {})
        for q in key.questions:
            spec = specs.get(q.id)
            got = given.get(q.id)
            if spec is None:
                cells[(sid, q.id)] = {"state": "no-key", **(got or {})}
            elif got is None or is_blank(got["answer"]):
                cells[(sid, q.id)] = {"state": "missing", **(got or {})}
            else:
                cells[(sid, q.id)] = {"state": "graded", **got}
                tasks.append((sid, q.id, spec, got["answer"]))
    return cells, tasks
