"""The four reports of a graded class, as bytes to write: ``grades.csv`` (a row per student:
points per question, total, max, issues), ``feedback/<student>.md`` (per question the answer
as typed, what was understood, the verdict and the feedback, in the grading language),
``summary.md`` (per question the mean and the counts of each outcome, the notes and known
mistakes, then the reported rows) and ``report.json`` (all of it, machine-readable).

Nothing holds a timestamp or a path of the machine and every list is sorted, so a rerun gives
the same bytes. Text that came from a student or the key is escaped where it lands: control
and bidi characters shown as ``\\uXXXX``, Markdown code fenced, no spreadsheet formulas.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import re
from pathlib import Path

from grader import messages
from grader.batch.csvfile import shorten
from grader.batch.responses import Responses
from grader.files import read_texts
from grader.key import Key

__all__ = ["build"]

# notes that mean "the answer could not be read" (grader.parse's ParseError notes)
PARSE_NOTES = frozenset({"unparsable", "too-long", "too-deep", "too-large", "exponent-too-large",
                         "literal-too-large", "unknown-name", "unknown-function", "empty", "ambiguous"})
COULD_NOT_GRADE = frozenset({"timeout", "worker-error", "error"})


def build(key: Key, responses: Responses, cells: dict, answers_graded: int, timeout: float,
          csv_name: str) -> tuple[dict[str, bytes], dict]:
    """(files, report): the bytes of every report by its path relative to the output folder,
    and report.json's content. ``cells`` are :func:`grader.batch.plan.grading_tasks`' with
    each graded cell's verdict dict under ``"result"``."""
    lang, plan, layout = responses.lang, responses.plan, responses.layout
    labels = _texts("feedback", lang)
    students_out, grade_rows, q_stats, could_not = _students(key, plan, cells, labels)

    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["student", "name", *[q.id for q in key.questions], "total", "max",
                     "issues"])
    writer.writerows(grade_rows)
    files = {"grades.csv": buf.getvalue().encode("utf-8")}
    for st in students_out:
        files[st["feedback_file"]] = _feedback_md(st, key, labels, lang).encode("utf-8")

    questions_out = []
    for q in key.questions:
        st = q_stats[q.id]
        scores = st.pop("scores")
        questions_out.append({
            "id": q.id, "title": q.title_in(lang), "points": q.points,
            "answers": len(scores),
            "mean": round(sum(scores) / len(scores), 6) if scores else None,
            "counts": {k: st[k] for k in ("right", "partial", "wrong", "unparsable", "timeout",
                                          "missing")},
            "notes": dict(sorted(st["notes"].items(), key=lambda kv: (-kv[1], kv[0]))),
            "mistakes": dict(sorted(st["mistakes"].items(), key=lambda kv: (-kv[1], kv[0]))),
        })
    rows = [_capped_row(plan.rows[line]) for line in sorted(plan.rows)]
    reported = [_capped_row(r) for r in sorted(plan.reported,
                                               key=lambda r: (r["line"], r["status"]))]
    data_records = len(responses.records) - (1 if layout.has_header else 0)
    report = {
        "format": "grader-report", "version": 1,
        "key": {"file": Path(key.source).name, "set": key.set, "languages": key.languages,
                "questions": [q.id for q in key.questions], "students": len(key.entries)},
        "input": {"file": csv_name, "encoding": responses.encoding,
                  "delimiter": responses.delimiter, "layout": layout.kind,
                  "header_line": responses.header_line, "records": data_records,
                  "columns": layout.describe(responses.header) if responses.header else None,
                  "notes": layout.notes},
        "lang": lang, "lang_reason": responses.lang_reason, "timeout": float(timeout),
        "totals": {"students": len(students_out),
                   "unknown_students": sum(1 for s in students_out if not s["known"]),
                   "answers_graded": answers_graded, "could_not_grade": could_not,
                   "reported_rows": len(reported),
                   "rows_by_status": _count(r["status"] for r in rows)},
        "questions": questions_out,
        "students": students_out,
        "rows": rows,
        "reported": reported,
    }
    files["summary.md"] = _summary_md(report, key, lang).encode("utf-8")
    files["report.json"] = (json.dumps(report, ensure_ascii=False, indent=1, sort_keys=True)
                            + "\n").encode("utf-8")
    return files, report


def _texts(prefix: str, lang: str) -> dict[str, str]:
    """The texts of grader/texts/batch.yaml whose key starts with ``prefix-``, in ``lang``, by
    the rest of their key."""
    start = prefix + "-"
    return {key[len(start):]: by_lang[lang] for key, by_lang in read_texts("batch").items()
            if key.startswith(start)}


def _students(key: Key, plan, cells: dict, labels: dict):
    """Per student of the key (then per unknown student seen): report.json's entry and
    grades.csv's row; per question the counts of outcomes; how many could not be graded."""
    known_ids = sorted(key.entries)
    all_ids = known_ids + sorted(set(plan.unknown_students) - set(key.entries))
    names = _feedback_names(all_ids)
    students_out, grade_rows = [], []
    q_stats = {q.id: {"right": 0, "partial": 0, "wrong": 0, "unparsable": 0, "timeout": 0,
                      "missing": 0, "scores": [], "notes": {}, "mistakes": {}}
               for q in key.questions}
    could_not = 0
    for sid in all_ids:
        entry = key.entry(sid)
        issues = list(plan.student_issues.get(sid, []))
        answers_out, row_cells = {}, []
        total = maxi = 0.0
        if entry is not None:
            if sid not in plan.seen_known:
                issues.insert(0, "no responses found")
            for q in key.questions:
                cell = cells[(sid, q.id)]
                spec = entry.answers.get(q.id)
                points = float(spec.get("points", q.points)) if spec else 0.0
                result = cell.get("result")
                cat = _category(result, cell["state"])
                earned = result["score"] * points if result and cat != "timeout" else 0.0
                out = {"state": cell["state"], "category": cat, "points": points,
                       "earned": round(earned, 6)}
                if "answer" in cell:
                    out.update(_echo(cell["answer"]), line=cell["line"])
                if result:
                    out.update({k: result[k] for k in ("correct", "score", "note",
                                                       "feedback", "understood")})
                    out["understood"] = shorten(out["understood"], ECHO_LIMIT)
                    out["feedback"] = shorten(out["feedback"], ECHO_LIMIT)
                    if "detail" in result:
                        out["detail"] = result["detail"]
                answers_out[q.id] = out
                if spec:
                    maxi += points
                    total += earned
                st = q_stats[q.id]
                if cat in st:
                    st[cat] += 1
                if cat == "timeout":
                    could_not += 1
                    issues.append(f"{q.id}: {labels['could-not-grade']} ({result['note']})")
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
            grade_rows.append([_csv_safe(sid), _csv_safe(entry.name), *row_cells,
                               _fmt(total), _fmt(maxi), _csv_safe("; ".join(issues))])
        else:
            info = plan.unknown_students[sid]
            seen_lines = sorted(set(info["lines"]))
            plural = "s" if len(seen_lines) > 1 else ""
            issues.insert(0, f"not in the key: not graded (line{plural} "
                             + ", ".join(str(x) for x in seen_lines) + ")")
            answers_out = {shorten(k, ECHO_LIMIT): dict(v, **_echo(v["answer"]))
                           for k, v in sorted(info["answers"].items())}
            grade_rows.append([_csv_safe(sid), "", *[""] * len(key.questions), "", "",
                               _csv_safe("; ".join(issues))])
        students_out.append({"id": sid, "known": entry is not None,
                             "name": entry.name if entry is not None else "",
                             "feedback_file": f"feedback/{names[sid]}",
                             "total": round(total, 6) if entry is not None else None,
                             "max": round(maxi, 6) if entry is not None else None,
                             "issues": issues, "answers": answers_out})
    return students_out, grade_rows, q_stats, could_not


# what the reports echo of a student's text: a 5 MB answer is not copied whole into the
# feedback file and report.json; what is cut says so
ECHO_LIMIT = 2000


def _echo(answer: str) -> dict:
    """An answer as report.json keeps it: ``answer`` (at most ECHO_LIMIT characters) and, when
    it was cut, ``answer_chars`` (its length) and ``answer_cut``."""
    if len(answer) <= ECHO_LIMIT:
        return {"answer": answer}
    return {"answer": answer[:ECHO_LIMIT], "answer_chars": len(answer), "answer_cut": True}


def _capped_row(row: dict) -> dict:
    """A row of report.json with each field and its contents cut to ECHO_LIMIT characters."""
    row = dict(row, fields=[shorten(f, ECHO_LIMIT) for f in row["fields"]])
    if "contents" in row and len(row["contents"]) > ECHO_LIMIT:
        row["contents_chars"] = len(row["contents"])
        row["contents"] = shorten(row["contents"], ECHO_LIMIT)
    return row


def _contents_md(row: dict) -> str:
    """A reported record's contents as summary.md shows them: the first 300 characters and
    the length of the whole record."""
    contents = row["contents"]
    if "contents_chars" in row:
        return contents[:300] + f"… ({row['contents_chars']} characters)"
    return shorten(contents)


def _answer_md(a: dict, labels: dict) -> str:
    """The answer as typed, with a note when the report keeps only its beginning."""
    text = _md_code(a.get("answer", ""))
    if a.get("answer_cut"):
        text += " " + labels["answer-cut"].format(shown=ECHO_LIMIT, total=a["answer_chars"])
    return text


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


def _category(result: dict | None, state: str) -> str:
    """right, partial, wrong, unparsable, timeout (could not grade), missing or no-key."""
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


def _verdict_label(cat: str, result: dict | None, labels: dict, lang: str) -> str:
    if cat == "timeout":
        return labels.get(result["note"], labels["could-not-grade"])
    if cat == "partial":
        return f"{labels['partial']} ({_fmt_l(result['score'], lang)})"
    return labels[cat]


def _count(items) -> dict:
    out = {}
    for item in items:
        out[item] = out.get(item, 0) + 1
    return dict(sorted(out.items()))


def _understood_line(text: str, labels: dict, lang: str) -> str:
    """The grader's "understood" text, which may already carry its label ("Entendi: ...")."""
    text = _md_text(text)
    prefixes = [f"{labels['understood']}:", messages.text("understood", lang, value="").strip()]
    if any(p and text.startswith(p) for p in prefixes):
        return text
    return f"{labels['understood']}: {text}"


def _feedback_md(st: dict, key: Key, labels: dict, lang: str) -> str:
    head = st["id"] + (f" — {st['name']}" if st["name"] else "")
    lines = [f"# {labels['heading']}: {_md_text(head)}", ""]
    if key.set:
        lines.append(f"{labels['set']}: {_md_text(key.set)}  ")
    if not st["known"]:
        lines += ["", labels["unknown"], ""]
        for qtext, a in st["answers"].items():
            lines.append(f"- {_md_text(qtext)}: {_answer_md(a, labels)}")
        return "\n".join(lines).rstrip() + "\n"
    lines += [f"{labels['total']}: {_fmt_l(st['total'], lang)} / {_fmt_l(st['max'], lang)}", ""]
    for q in key.questions:
        a = st["answers"][q.id]
        title = q.title_in(lang)
        lines.append(f"## {_md_text(q.id)}" + (f" — {_md_text(title)}" if title else ""))
        lines.append("")
        cat = a["category"]
        if cat == "no-key":
            lines += [f"- {labels['verdict']}: {labels['no-key']}", ""]
            continue
        lines.append(f"- {labels['answer']}: {_answer_md(a, labels)}")
        if a.get("understood"):
            lines.append(f"- {_understood_line(a['understood'], labels, lang)}")
        lines.append(f"- {labels['verdict']}: {_verdict_label(cat, a, labels, lang)}")
        if a.get("feedback"):
            lines.append(f"- {labels['comment']}: {_md_text(a['feedback'])}")
        if cat != "timeout":
            lines.append(f"- {labels['points']}: {_fmt_l(a['earned'], lang)} / "
                         f"{_fmt_l(a['points'], lang)}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def _summary_md(report: dict, key: Key, lang: str) -> str:
    t = _texts("summary", lang)
    inp, tot = report["input"], report["totals"]
    delim = {"\t": "tab"}.get(inp["delimiter"], inp["delimiter"])
    lines = [f"# {t['title']}" + (f" — {_md_text(key.set)}" if key.set else ""), ""]
    lines.append(f"{t['file']}: `{_md_text(inp['file'])}` — {inp['records']} {t['records']}, "
                 f"{inp['layout']}, `{delim}`, {inp['encoding']}; {t['lang']}: {report['lang']}  ")
    lines.append(f"{t['students']}: {len(key.entries)}; {t['unknown']}: "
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
    lines += ["", t["mean-def"], ""]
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
                         f"{_md_code(_contents_md(r)).replace('|', chr(92) + '|')} |")
    return "\n".join(lines).rstrip() + "\n"


