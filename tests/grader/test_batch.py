"""grader.batch: a class's CSV in, grades, feedback and a summary out; nothing dropped.

Most tests grade with ``fake_evaluate`` (a module-level function, so pool workers receive it by
reference) to exercise the CSV handling independently of the answer types; one test at the end
runs the real ``grader.evaluate``.
"""

import argparse
import csv
import io
import json
import os
import random
import re
import signal
import shutil
from dataclasses import dataclass

import pytest

from grader import files
from grader.batch import GradeInputError, command, grade_command, grade_file
from repo_paths import DATA as _DATA

DATA = _DATA / "batch"


# --------------------------------------------------------------------------------------------
# a fake grader: exact text comparison after the Brazilian decimal comma, plus hooks


@dataclass(frozen=True)
class FakeVerdict:
    correct: bool
    score: float
    feedback: str
    note: str
    understood: str


def _canon(value, lang):
    if isinstance(value, dict):
        return ",".join(f"{k}={v}" for k, v in sorted(value.items())).replace(" ", "")
    text = value.strip().replace(" ", "")
    if lang == "pt":
        text = re.sub(r"(\d),(\d)", r"\1.\2", text).replace(";", ",")
    return text


def fake_evaluate(spec, answer, lang="en"):
    text = answer.strip()
    if text == "HANG":
        while True:
            pass
    if text == "CRASH":
        os.kill(os.getpid(), signal.SIGKILL)
    if spec["type"] == "assignments" and "=" in text:
        pairs = [p.split("=") for p in re.split(r"[,;]\s*(?=[A-Za-z])", text)]
        got = _canon({k.strip(): v.strip() for k, v in pairs}, lang)
    else:
        got = _canon(text, lang)
    if "@@" in got:
        return FakeVerdict(False, 0.0, f"could not read ({lang})", "unparsable", "")
    if got == _canon(spec["expected"], lang):
        return FakeVerdict(True, 1.0, f"right ({lang})", "correct", got)
    for m in spec.get("mistakes", []):
        if got == _canon(m["expected"], lang):
            return FakeVerdict(False, m.get("score", 0.0), m["feedback"][lang], m["note"], got)
    if got.startswith("half:"):
        return FakeVerdict(False, 0.5, "half right", "missing-lower-bound", got)
    return FakeVerdict(False, 0.0, f"wrong ({lang})", "wrong", got)


# --------------------------------------------------------------------------------------------
# keys and CSVs generated from a seed

QIDS = ["q1.k", "q2.range", "q3.tf", "q4.gains", "q5.stable"]
TITLES = {
    "q1.k": {"pt": "Ganho crítico", "en": "Critical gain"},
    "q2.range": {"pt": "Faixa de estabilidade", "en": "Stability range"},
    "q3.tf": {"pt": "Função de transferência", "en": "Transfer function"},
    "q4.gains": {"pt": "Ganhos do PD", "en": "PD gains"},
    "q5.stable": {"pt": "O sistema é estável?", "en": "Is the system stable?"},
}


def student_specs(rng):
    a = rng.randint(2, 40)
    k = f"{a}.5"
    return {
        "q1.k": {"type": "number", "expected": k, "points": 2, "rtol": 1e-3,
                 "mistakes": [{"expected": str(2 * a + 1), "note": "mistake:doubled",
                               "score": 0, "feedback": {"pt": "dobrou", "en": "doubled"}}]},
        "q2.range": {"type": "set", "expected": f"({k}, oo)", "variable": "K", "points": 2,
                     "mistakes": [{"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                                   "score": 0, "feedback": {"pt": "só coeficientes positivos",
                                                            "en": "only positive coefficients"}}]},
        "q3.tf": {"type": "tf", "expected": f"{a}/(s^2+{a}s+1)", "variable": "s"},
        "q4.gains": {"type": "assignments", "expected": {"K_D": str(a % 7), "K_P": str(a)},
                     "names": ["K_P", "K_D"]},
        "q5.stable": {"type": "yesno", "expected": "yes" if a % 2 else "no"},
    }


def make_key(ids, seed=1, languages=("pt", "en"), emails=False):
    rng = random.Random(seed)
    students = {}
    for sid in ids:
        specs = student_specs(rng)
        students[sid] = {"name": f"Aluno {sid}", "variants": {"q": "v"}, "answers": specs}
        if emails:
            students[sid]["email"] = f"{sid}@example.edu"
    return {"format": "exgen-key", "version": 1, "set": "week-05",
            "languages": list(languages),
            "questions": [{"id": q, "exercise": q.split(".")[0], "points": 2 if q in
                           ("q1.k", "q2.range") else 1, "type": "x", "title": TITLES[q]}
                          for q in QIDS],
            "students": students}


def right_answer(spec, lang):
    e = spec["expected"]
    if isinstance(e, dict):
        return ", ".join(f"{k} = {v}" for k, v in sorted(e.items()))
    if lang == "pt":
        e = re.sub(r"(\d)\.(\d)", r"\1,\2", e)
        if e.startswith("("):
            e = e.replace(", ", "; ")
    return e


def answer_for(spec, kind, lang):
    """(text, expected category) of a generated answer."""
    if kind == "right":
        return right_answer(spec, lang), "right"
    if kind == "mistake" and spec.get("mistakes"):
        return right_answer({"expected": spec["mistakes"][0]["expected"]}, lang), "wrong"
    if kind == "unparsable":
        return "K > @@ ^^", "unparsable"
    if kind == "partial":
        return "half: K < 99", "partial"
    if kind == "blank":
        return "", "missing"
    return "s + 12345", "wrong"


def write_key(path, key):
    path.write_text(json.dumps(key, ensure_ascii=False, indent=1), encoding="utf-8")
    return path


def gen_brazilian_class(tmp_path, n=300, seed=7):
    """A Google-Forms-like wide export: ';', Latin-1, decimal commas, and every kind of trouble.

    Returns (key_path, csv_path, status, expect, key, kinds): status maps each record's first
    line to its status; expect maps (student, question) to the category the fake grader gives;
    kinds maps it to the kind of answer generated (right, wrong, mistake, ...).
    """
    rng = random.Random(seed)
    ids = [f"s{i:03d}" for i in range(1, n + 1)]
    key = make_key(ids, seed=seed)
    header = ["Carimbo de data/hora", "Nome", "Matrícula", *QIDS]
    lines = [";".join(header)]
    status = {}           # first line of the record -> status
    expect = {}           # (sid, qid) -> category for the winning rows (fake grader)
    generated = {}        # (sid, qid) -> kind of answer generated
    line_no = 1

    def emit(text, st):
        nonlocal line_no
        line_no += 1
        status[line_no] = st
        lines.append(text)
        line_no += text.count("\n")

    def row_text(fields):
        buf = io.StringIO()
        csv.writer(buf, delimiter=";", lineterminator="\r\n").writerow(fields)
        return buf.getvalue()[:-2]

    kinds = ["right"] * 12 + ["wrong", "mistake", "mistake", "unparsable", "blank", "partial"]
    duplicated = set(rng.sample(ids[10:], 12))
    for i, sid in enumerate(ids):
        specs = key["students"][sid]["answers"]
        day = 1 + i % 28
        answers, cats = [], {}
        for q in QIDS:
            kind = rng.choice(kinds)
            if kind == "partial" and q != "q2.range":
                kind = "wrong"
            text, cat = answer_for(specs[q], kind, "pt")
            answers.append(text)
            cats[q] = cat
            generated[(sid, q)] = kind
        shown_id = sid.upper() if i == 5 else sid  # case differs from the key: still matched
        stamp = f"{day:02d}/03/2024 10:{i % 60:02d}:00"
        if sid in duplicated:
            # an earlier, all-wrong submission; for half of them it comes later in the file
            early = f"{day:02d}/03/2024 09:00:00"
            old = row_text([early, f"Aluno {sid}", sid, *["0"] * len(QIDS)])
            if len(duplicated) % 2 == 0 and (i % 2 == 0):
                emit(row_text([stamp, f"João {sid}", shown_id, *answers]), "graded")
                emit(old, "superseded")  # later in the file, earlier in time: loses
            else:
                emit(old, "superseded")
                emit(row_text([stamp, f"João {sid}", shown_id, *answers]), "graded")
        else:
            emit(row_text([stamp, f"Conceição {sid}", shown_id, *answers]), "graded")
        for q in QIDS:
            expect[(sid, q)] = cats[q]
    # trouble, kept and reported
    emit("01/03/2024 11:00:00;Ana;s900;7,5;]7,5; +oo[;x;K_P=1;sim", "malformed")  # ';' unquoted
    emit("01/03/2024 11:00:00;Beto;s002;7,5", "malformed")                       # truncated
    emit(row_text(["01/03/2024 11:00:00", "Sem Id", "", "1", "2", "3", "4", "5"]), "malformed")
    emit(";".join(header), "repeated-header")
    emit("", "blank")
    emit(row_text(["02/03/2024 08:00:00", "Intruso", "x999", "7,5", "", "", "", "sim"]),
         "unknown-student")
    emit(row_text(["02/03/2024 08:00:00", "Outro", "=HYPERLINK(\"http://x\")", "1", "", "", "",
                   ""]), "unknown-student")
    emit(row_text(["02/03/2024 08:00:00", "Longo", "s998", "9" * 150_000, "", "", "", ""]),
         "unknown-student")  # a field over the csv module's default limit
    emit(row_text(["02/03/2024 08:00:00", "Quebra", "s997", "linha 1\nlinha 2", "", "", "", ""]),
         "unknown-student")  # a quoted newline: one record over two lines
    text = "\r\n".join(lines) + "\r\n"
    key_path = write_key(tmp_path / "key.json", key)
    csv_path = tmp_path / "respostas.csv"
    csv_path.write_bytes(text.encode("latin-1"))
    return key_path, csv_path, status, expect, key, generated


def read_grades(out):
    with open(out / "grades.csv", newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def snapshot(out):
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


# --------------------------------------------------------------------------------------------
# the acceptance case


@pytest.fixture(scope="module")
def brazilian(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("br")
    key_path, csv_path, status, expect, key, _kinds = gen_brazilian_class(tmp)
    out = tmp / "out"
    summary = grade_file(key_path, csv_path, out, jobs=2, timeout=2.0, evaluate=fake_evaluate)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    return dict(key_path=key_path, csv_path=csv_path, status=status, expect=expect, key=key,
                out=out, summary=summary, report=report)


def test_every_record_is_accounted_for(brazilian):
    report, status = brazilian["report"], brazilian["status"]
    rows = {r["line"]: r["status"] for r in report["rows"]}
    assert len(report["rows"]) == len(status) == brazilian["summary"].records
    assert rows == status
    reported_lines = {r["line"] for r in report["reported"]}
    assert reported_lines == {line for line, st in status.items()
                              if st not in ("graded", "blank")}
    summary_md = (brazilian["out"] / "summary.md").read_text(encoding="utf-8")
    for line in reported_lines:
        assert re.search(rf"^\| {line} \|", summary_md, re.M), line


def test_file_is_read_as_brazilian(brazilian):
    s = brazilian["summary"]
    assert (s.layout, s.delimiter, s.encoding, s.lang) == ("wide", ";", "windows-1252", "pt")
    cols = {c["header"]: c["role"] for c in brazilian["report"]["input"]["columns"]}
    assert cols["Matrícula"] == "student" and cols["Carimbo de data/hora"] == "timestamp"
    assert cols["q2.range"] == "question:q2.range" and cols["Nome"] == "ignored"


def test_grades_have_a_row_per_student_and_unknown_student(brazilian):
    rows = read_grades(brazilian["out"])
    ids = [r["student"] for r in rows]
    key_ids = sorted(brazilian["key"]["students"])
    assert ids[:300] == key_ids
    assert set(ids[300:]) == {"x999", "'=HYPERLINK(\"http://x\")", "s997", "s998", "s900"}
    assert list(rows[0]) == ["student", "name", *QIDS, "total", "max", "issues"]
    by_id = {r["student"]: r for r in rows}
    assert "not in the key" in by_id["x999"]["issues"]
    assert "malformed" in by_id["s002"]["issues"]
    assert by_id["x999"]["total"] == ""


def test_decimal_commas_and_categories(brazilian):
    report = brazilian["report"]
    students = {s["id"]: s for s in report["students"]}
    expect = brazilian["expect"]
    for (sid, qid), cat in expect.items():
        assert students[sid]["answers"][qid]["category"] == cat, (sid, qid)
    # counts per question in the summary agree with the answers
    for q in report["questions"]:
        cats = [expect[(sid, q["id"])] for sid in brazilian["key"]["students"]]
        for name in ("right", "partial", "wrong", "unparsable", "missing"):
            assert q["counts"][name] == cats.count(name), (q["id"], name)
        assert q["counts"]["timeout"] == 0
    q1 = next(q for q in report["questions"] if q["id"] == "q1.k")
    assert q1["mistakes"]["mistake:doubled"] == sum(
        1 for (sid, qid), c in expect.items() if qid == "q1.k" and
        students[sid]["answers"][qid].get("note") == "mistake:doubled")


def test_duplicates_latest_by_timestamp(brazilian):
    report = brazilian["report"]
    superseded = [r for r in report["rows"] if r["status"] == "superseded"]
    assert len(superseded) == 12
    for r in superseded:
        assert "latest by timestamp" in r["detail"]
        assert r["fields"][3:] == ["0"] * 5  # the early submission lost, wherever it was


def test_totals_and_feedback(brazilian):
    out, report = brazilian["out"], brazilian["report"]
    s = next(s for s in report["students"] if s["id"] == "s001")
    earned = sum(a["earned"] for a in s["answers"].values())
    assert s["total"] == pytest.approx(earned) and s["max"] == 7
    md = (out / "feedback" / "s001.md").read_text(encoding="utf-8")
    assert md.startswith("# Devolutiva: s001")
    for qid in QIDS:
        assert f"## {qid} — {TITLES[qid]['pt']}" in md
    assert "Resposta (como digitada)" in md
    files = sorted(p.name for p in (out / "feedback").iterdir())
    assert len(files) == 305 and "s001.md" in files
    assert all(not name.startswith("=") and "/" not in name for name in files)


def test_summary_is_what_an_instructor_reads(brazilian):
    md = (brazilian["out"] / "summary.md").read_text(encoding="utf-8")
    assert md.startswith("# Resumo — week-05")
    assert "| questão | pontos | nota média | certas |" in md
    assert "mistake:positive-coefficients" in md and "Erros conhecidos" in md
    assert "## Linhas relatadas" in md
    assert re.search(r"… \(150\d\d\d characters\)", md)  # a huge row is shortened here
    full = next(r for r in brazilian["report"]["reported"] if r.get("student") == "s998")
    # report.json keeps its first 2,000 characters and its length (issue 11: cap the echo)
    assert full["contents_chars"] > 150_000 and len(full["contents"]) < 2100


def test_rerun_is_byte_identical(brazilian, tmp_path):
    first = snapshot(brazilian["out"])
    again = grade_file(brazilian["key_path"], brazilian["csv_path"], brazilian["out"],
                       jobs=1, timeout=2.0, evaluate=fake_evaluate)
    assert snapshot(brazilian["out"]) == first
    elsewhere = tmp_path / "other"
    grade_file(brazilian["key_path"], brazilian["csv_path"], elsewhere, jobs=2,
               evaluate=fake_evaluate)
    assert snapshot(elsewhere) == first
    assert again.files == sorted(first)
    assert not [p for p in brazilian["out"].rglob("*.tmp")]


# --------------------------------------------------------------------------------------------
# other shapes


def test_long_format_utf8_bom_comma(tmp_path):
    key = make_key(["ana", "bia", "caio"], languages=("en", "pt"))
    specs = {sid: key["students"][sid]["answers"] for sid in key["students"]}
    rows = [
        ("ana", "q1.k", right_answer(specs["ana"]["q1.k"], "en"), "graded"),
        ("ana", "q2.range", "(0, oo)", "superseded"),
        ("bia", "q1.k", "1", "graded"),
        ("ana", "q2.range", right_answer(specs["ana"]["q2.range"], "en"), "graded"),  # latest
        ("ana", "q9.extra", "42", "unknown-question"),
        ("zed", "q1.k", "3", "unknown-student"),
        ("caio", "", "3", "malformed"),
        ("caio", "Critical gain", right_answer(specs["caio"]["q1.k"], "en"), "graded"),  # title
    ]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["Student", "Question", "Answer"])
    for r in rows:
        w.writerow(r[:3])
    buf.write("bia,q1.k\n")  # too few fields
    path = tmp_path / "long.csv"
    path.write_bytes(b"\xef\xbb\xbf" + buf.getvalue().encode("utf-8"))
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    assert (s.layout, s.delimiter, s.encoding, s.lang) == ("long", ",", "utf-8-sig", "en")
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    got = {r["line"]: r["status"] for r in report["rows"]}
    assert got == {i + 2: r[3] for i, r in enumerate(rows)} | {len(rows) + 2: "malformed"}
    st = {x["id"]: x for x in report["students"]}
    assert st["ana"]["answers"]["q2.range"]["category"] == "right"
    assert st["ana"]["answers"]["q2.range"]["line"] == 5
    assert "latest by row order" in next(r for r in report["rows"] if r["line"] == 3)["detail"]
    assert st["caio"]["answers"]["q1.k"]["category"] == "right"
    assert st["caio"]["answers"]["q3.tf"]["category"] == "missing"
    assert any("q9.extra" in i for i in st["ana"]["issues"])
    assert not st["zed"]["known"] and st["zed"]["answers"]["q1.k"]["answer"] == "3"
    md = (out / "feedback" / "ana.md").read_text(encoding="utf-8")
    assert md.startswith("# Feedback: ana") and "Answer (as typed)" in md


def test_long_format_without_header(tmp_path):
    key = make_key(["ana", "bia"], languages=("en",))
    spec = key["students"]["ana"]["answers"]["q1.k"]
    path = tmp_path / "plain.csv"
    path.write_text(f"ana;q1.k;{right_answer(spec, 'en')}\nbia;q1.k;0\nana;q2.range;\n",
                    encoding="utf-8")
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    assert (s.layout, s.delimiter, s.records) == ("long", ";", 3)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert [r["status"] for r in report["rows"]] == ["graded"] * 3
    st = {x["id"]: x["answers"] for x in report["students"]}
    assert st["ana"]["q1.k"]["category"] == "right" and st["bia"]["q1.k"]["category"] == "wrong"
    assert st["ana"]["q2.range"]["category"] == "missing"


def test_trailing_delimiters_are_not_malformed(tmp_path):
    key = make_key(["ana", "bia", "caio"], languages=("en",))
    path = tmp_path / "r.csv"
    path.write_text("id;q1.k;q5.stable;\nana;1;yes;\nbia;2;no\ncaio;3;no;;;\nana;1;2;3;4\n",
                    encoding="utf-8")
    out = tmp_path / "out"
    grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert [r["status"] for r in report["rows"]] == ["graded"] * 3 + ["malformed"]


def test_google_forms_wide_with_titles_and_emails(tmp_path):
    ids = ["s001", "s002"]
    key = make_key(ids, languages=("en",), emails=True)
    specs = {sid: key["students"][sid]["answers"] for sid in ids}
    header = ["Timestamp", "Email Address", *[TITLES[q]["en"] for q in QIDS], "Comments"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    w.writerow(header)
    w.writerow(["2024/03/15 10:00:00 AM GMT-3", "S001@example.edu",
                *[right_answer(specs["s001"][q], "en") for q in QIDS], ""])
    w.writerow(["2024/03/15 9:00:00 AM GMT-3", "s002@example.edu",
                *["0"] * 5, "first try"])
    w.writerow(["2024/03/15 1:00:00 PM GMT-3", "s002@example.edu",
                *[right_answer(specs["s002"][q], "en") for q in QIDS], "second try"])
    path = tmp_path / "forms.csv"
    path.write_text(buf.getvalue(), encoding="utf-8")
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    assert s.layout == "wide" and s.lang == "en"
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    st = {x["id"]: x for x in report["students"]}
    assert st["s001"]["total"] == st["s001"]["max"] == 7
    assert st["s002"]["total"] == 7  # 1:00 PM beats 9:00 AM
    comments = next(r for r in report["reported"] if r["status"] == "unknown-question")
    assert comments["line"] == 4 and "Comments" in comments["detail"]
    superseded = next(r for r in report["rows"] if r["status"] == "superseded")
    assert superseded["line"] == 3 and "latest by timestamp" in superseded["detail"]


def test_moodle_export_picks_the_matching_id_column(tmp_path):
    ids = ["s001", "s002", "s003"]
    key = make_key(ids, languages=("en",))
    specs = {sid: key["students"][sid]["answers"] for sid in ids}
    header = ["Surname", "First name", "Email address", "ID number", "State", "Started on",
              "Completed", "Time taken", "Grade/10.00"]
    for n, q in enumerate(QIDS, 1):
        header += [f"Question {n}", f"Response {n}", f"Right answer {n}"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for sid in ids:
        row = ["Silva", sid, f"{sid}@mail.com", sid, "Finished", "15 March 2024  10:00 AM",
               "15 March 2024  10:20 AM", "20 mins", "7.00"]
        for q in QIDS:
            row += ["text", right_answer(specs[sid][q], "en"), "right"]
        w.writerow(row)
    w.writerow(["Overall average", "", "", "", "", "", "", "", "7.00"] + [""] * 15)
    path = tmp_path / "moodle.csv"
    path.write_text(buf.getvalue(), encoding="utf-8")
    out = tmp_path / "out"
    grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    roles = {c["header"]: c["role"] for c in report["input"]["columns"]}
    assert roles["ID number"] == "student" and roles["Response 2"] == "question:q2.range"
    assert roles["Right answer 2"] == "ignored" and roles["Question 2"] == "ignored"
    assert all(s["total"] == 7 for s in report["students"])
    assert report["reported"][0]["detail"].startswith("empty student id")


def test_timeout_and_crash_are_could_not_grade(tmp_path):
    key = make_key(["a", "b"], languages=("en",))
    specs = key["students"]["a"]["answers"]
    path = tmp_path / "r.csv"
    path.write_text("id,q1.k,q2.range,q3.tf\n"
                    f"a,HANG,CRASH,{specs['q3.tf']['expected']}\n"
                    "b,1,2,3\n", encoding="utf-8")
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, jobs=2, timeout=0.5,
                   evaluate=fake_evaluate)
    assert s.could_not_grade == 2
    rows = {r["student"]: r for r in read_grades(out)}
    assert rows["a"]["q1.k"] == "" and rows["a"]["q2.range"] == "" and rows["a"]["q3.tf"] == "1"
    assert "could not grade (timeout)" in rows["a"]["issues"]
    assert "could not grade (worker-error)" in rows["a"]["issues"]
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    q1 = report["questions"][0]
    assert q1["counts"]["timeout"] == 1 and q1["counts"]["wrong"] == 1
    md = (out / "feedback" / "a.md").read_text(encoding="utf-8")
    assert "could not grade" in md.lower()


def test_hostile_text_is_escaped_in_outputs(tmp_path):
    key = make_key(["a"], languages=("en",))
    path = tmp_path / "r.csv"
    path.write_text('student,q1.k\n'
                    'a,"``x`` \u202egnp.exe | y"\n'
                    '../../etc/passwd,1\n', encoding="utf-8")
    out = tmp_path / "out"
    grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    md = (out / "feedback" / "a.md").read_text(encoding="utf-8")
    assert "\u202e" not in md and "\\u202e" in md
    assert "```" in md  # the answer is fenced with more backticks than it holds
    names = [p.name for p in (out / "feedback").iterdir()]
    assert all("/" not in n and not n.startswith(".") for n in names)
    assert (out / "feedback").resolve() == next((out / "feedback").iterdir()).parent.resolve()
    assert not (tmp_path / "etc").exists()


def graded_once(tmp_path, csv_text):
    """Students a and b (English), a CSV of responses graded once: (key, CSV, out folder)."""
    key_path = write_key(tmp_path / "k.json", make_key(["a", "b"], languages=("en",)))
    path = tmp_path / "r.csv"
    path.write_text(csv_text, encoding="utf-8")
    out = tmp_path / "out"
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    return key_path, path, out


def test_writes_are_atomic(tmp_path, monkeypatch):
    key_path, path, out = graded_once(tmp_path, "id,q1.k\na,1\nb,2\n")
    before = snapshot(out)
    path.write_text("id,q1.k\na,3\nb,4\n", encoding="utf-8")  # new answers: every file changes
    real_replace, calls = os.replace, []

    def failing_replace(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", failing_replace)
    with pytest.raises(GradeInputError, match="No space left"):
        grade_file(key_path, path, out, evaluate=fake_evaluate)
    monkeypatch.undo()
    after = snapshot(out)
    assert set(after) == set(before)  # no temporary file left behind
    changed = [name for name in before if after[name] != before[name]]
    assert changed == ["feedback/a.md"]  # the one replaced whole; the rest untouched
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert (out / "report.json").read_bytes() != before["report.json"]


def test_stale_feedback_files_are_removed(tmp_path):
    key_path, path, out = graded_once(tmp_path, "id,q1.k\na,1\nzz,2\n")
    assert (out / "feedback" / "zz.md").exists()
    path.write_text("id,q1.k\na,1\n", encoding="utf-8")
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert sorted(p.name for p in (out / "feedback").iterdir()) == ["a.md", "b.md"]


def test_fixture_files(tmp_path):
    """Small hand-written exports kept in tests/data/batch."""
    out = tmp_path / "out"
    s = grade_file(DATA / "key-small.json", DATA / "moodle-semicolon-latin1.csv", out,
                   evaluate=fake_evaluate)
    assert (s.delimiter, s.encoding, s.lang, s.layout) == (";", "windows-1252", "pt", "wide")
    rows = {r["student"]: r for r in read_grades(out)}
    assert rows["s001"]["total"] == "3" and rows["s002"]["total"] == "1"
    s = grade_file(DATA / "key-small.json", DATA / "long-bom.csv", tmp_path / "o2",
                   evaluate=fake_evaluate)
    assert (s.delimiter, s.encoding, s.layout) == (",", "utf-8-sig", "long")
    report = json.loads((tmp_path / "o2" / "report.json").read_text(encoding="utf-8"))
    assert report["totals"]["rows_by_status"] == {"graded": 3, "superseded": 1,
                                                  "unknown-student": 1}


# --------------------------------------------------------------------------------------------
# user errors: one line, exit code 2


def run_cli(capsys, key, csv_path, out=None, **kw):
    args = argparse.Namespace(key=str(key), responses=str(csv_path), out=out, lang=None,
                              jobs=None, timeout=None, **kw)
    code = grade_command(args)
    cap = capsys.readouterr()
    return code, cap.out, cap.err


@pytest.mark.parametrize("content, message", [
    (None, "no such file"),
    ("{", "k.json:1:2: invalid JSON"),
    ('{"format": "other"}', "not an answer key"),
    ('{"format": "exgen-key", "version": 3}', "unsupported key version 3"),
    ('{"format": "exgen-key", "version": 1, "questions": []}', "non-empty list"),
    ('{"format": "exgen-key", "version": 1, "questions": [{"id": "a"}], "students": '
     '{"s": {"answers": {"b": {"type": "number", "expected": "1"}}}}}', "unknown question 'b'"),
])
def test_bad_key_is_one_line_and_exit_2(tmp_path, capsys, content, message):
    key = tmp_path / "k.json"
    if content is not None:
        key.write_text(content, encoding="utf-8")
    (tmp_path / "r.csv").write_text("id,a\ns,1\n", encoding="utf-8")
    code, out, err = run_cli(capsys, key, tmp_path / "r.csv")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("grader: error: ") and message in err


def test_bad_csv_is_one_line_and_exit_2(tmp_path, capsys):
    key = write_key(tmp_path / "k.json", make_key(["a"], languages=("en",)))
    for name, text, message in [
        ("missing.csv", None, "no such file"),
        ("empty.csv", "", "empty file"),
        ("nolayout.csv", "foo,bar\n1,2\n", "cannot tell the layout"),
        ("noid.csv", "q1.k,q2.range\n1,2\n", "no student column"),
    ]:
        path = tmp_path / name
        if text is not None:
            path.write_text(text, encoding="utf-8")
        code, out, err = run_cli(capsys, key, path)
        assert code == 2, name
        assert err.count("\n") == 1 and message in err and name in err, err


def test_cli_success_is_exit_0_with_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(command, "_default_evaluate", lambda: fake_evaluate)
    monkeypatch.setattr(command, "_validate_specs", lambda key: None)
    key = write_key(tmp_path / "k.json", make_key(["a"], languages=("en",)))
    path = tmp_path / "r.csv"
    path.write_text("id,q1.k\na,1\n,2\n", encoding="utf-8")
    code, out, err = run_cli(capsys, key, path)
    assert code == 0 and err == ""
    assert out.startswith("graded 1 students") and "1 rows reported" in out
    assert (tmp_path / "r-grades" / "grades.csv").exists()  # default: <csv name>-grades/


# --------------------------------------------------------------------------------------------
# the real grader


def test_with_the_real_evaluate(tmp_path):
    pytest.importorskip("grader.answers", exc_type=ImportError)  # until parse/text land
    answers = {
        "n": {"type": "number", "expected": "15/2"},
        "r": {"type": "set", "expected": "(15/2, oo)", "variable": "K", "names": ["K"],
              "mistakes": [{"expected": "(0, oo)", "note": "mistake:positive-coefficients",
                            "score": 0, "feedback": {"pt": "só coef.", "en": "only"}}]},
        "g": {"type": "assignments", "expected": {"K_P": "9", "K_D": "2"},
              "names": ["K_P", "K_D"]},
        "y": {"type": "yesno", "expected": "yes"},
        "t": {"type": "tf", "expected": "1/(s+1)", "variable": "s", "names": ["s"]},
    }
    key = {"format": "exgen-key", "version": 1, "set": "real", "languages": ["pt", "en"],
           "questions": [{"id": q, "points": 1} for q in ("n", "r", "g", "y", "t")],
           "students": {"s1": {"name": "A", "answers": answers},
                        "s2": {"name": "B", "answers": answers}}}
    key_path = write_key(tmp_path / "k.json", key)
    path = tmp_path / "r.csv"
    # fields holding ';' are quoted by the csv module, as a spreadsheet would
    rows = [["aluno", "n", "r", "g", "y", "t"],
            ["s1", "7,5", "]7,5; +∞[", "K_P = 9; K_D = 2", "sim", "1/(s+1)"],
            ["s2", "8", "K > 0", "K_P = 2; K_D = 9", "não", "(s+2)/((s+1)(s+2))"]]
    buf = io.StringIO()
    csv.writer(buf, delimiter=";", lineterminator="\n").writerows(rows)
    path.write_bytes(buf.getvalue().encode("utf-8"))
    out = tmp_path / "out"
    s = grade_file(key_path, path, out, jobs=2, timeout=5.0)
    assert s.lang == "pt" and s.could_not_grade == 0
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    st = {x["id"]: x["answers"] for x in report["students"]}
    assert {q: a["category"] for q, a in st["s1"].items()} == dict.fromkeys("nrgyt", "right")
    assert st["s2"]["n"]["category"] == "wrong"
    assert st["s2"]["r"]["note"] == "mistake:positive-coefficients"
    assert st["s2"]["y"]["category"] == "wrong"


def test_brazilian_class_with_the_real_grader(tmp_path):
    """The acceptance case end to end: 300 students, ';', Latin-1, decimal commas."""
    pytest.importorskip("grader.answers", exc_type=ImportError)
    key_path, csv_path, status, _expect, _key, kinds = gen_brazilian_class(tmp_path)
    out = tmp_path / "out"
    s = grade_file(key_path, csv_path, out, jobs=2, timeout=5.0)
    assert (s.lang, s.could_not_grade) == ("pt", 0)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert {r["line"]: r["status"] for r in report["rows"]} == status
    answers = {x["id"]: x["answers"] for x in report["students"] if x["known"]}
    for (sid, qid), kind in kinds.items():
        a = answers[sid][qid]
        if kind == "right":
            assert a["category"] == "right", (sid, qid, a)
        elif kind == "mistake" and qid in ("q1.k", "q2.range"):
            assert a["note"].startswith("mistake:"), (sid, qid, a)
        elif kind == "blank":
            assert a["category"] == "missing"
        elif kind == "unparsable":
            assert a["category"] == "unparsable"
        else:
            assert not a["correct"]
    assert len(read_grades(out)) == 305


def test_cli_grade_end_to_end(tmp_path):
    pytest.importorskip("grader.answers", exc_type=ImportError)
    from grader.cli import main

    for name in ("key-small.json", "moodle-semicolon-latin1.csv"):
        shutil.copy(DATA / name, tmp_path / name)
    code = main(["grade", str(tmp_path / "key-small.json"),
                 str(tmp_path / "moodle-semicolon-latin1.csv"), "--jobs", "1"])
    assert code == 0
    rows = {r["student"]: r for r in read_grades(tmp_path / "moodle-semicolon-latin1-grades")}
    assert rows["s001"]["total"] == "3" and rows["s002"]["total"] == "1"


@pytest.mark.parametrize("lang, header", [
    ("en", ["Surname", "First name", "Email address", "ID number", "State", "Started on",
            "Completed", "Time taken", "Grade/34.00"]),
    ("pt", ["Sobrenome", "Nome", "Endereço de email", "Número de identificação", "Estado",
            "Iniciado em", "Concluído", "Tempo utilizado", "Avaliar/34,00"]),
])
def test_moodle_dash_is_blank_and_its_columns_are_not_questions(tmp_path, lang, header):
    """Moodle writes "-" for a question not answered: missing, never unparsable; its own
    columns (state, dates, time taken, grade out of N) are no unknown question."""
    ids = ["s001", "s002"]
    key = make_key(ids, languages=(lang,))
    specs = {sid: key["students"][sid]["answers"] for sid in ids}
    header = list(header)
    for n, q in enumerate(QIDS, 1):
        header += [f"Resposta {n}" if lang == "pt" else f"Response {n}"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n", delimiter=";" if lang == "pt" else ",")
    w.writerow(header)
    for sid in ids:
        row = ["Silva", sid, f"{sid}@mail.com", sid, "Finalizada" if lang == "pt" else
               "Finished", "15 março 2024 10:00", "15 março 2024 10:20", "20 minutos", "7,00"]
        row += [right_answer(specs[sid][q], lang) for q in QIDS[:3]] + ["-", " - "]
        w.writerow(row)
    path = tmp_path / "moodle.csv"
    path.write_text(buf.getvalue(), encoding="utf-8")
    out = tmp_path / "out"
    grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    roles = {c["header"]: c["role"] for c in report["input"]["columns"]}
    assert "unknown-question" not in roles.values(), roles
    assert not [r for r in report["reported"] if r["status"] == "unknown-question"]
    for q in report["questions"][3:]:
        assert q["counts"]["missing"] == 2 and q["counts"]["unparsable"] == 0
    rows = {r["student"]: r for r in read_grades(out)}
    assert rows["s001"]["q4.gains"] == "0" and "unparsable" not in rows["s001"]["issues"]


@pytest.mark.parametrize("row", ['a,"K > 7,5,1', 'a,1,"K > 7', 'a,"K > 7,5'])
def test_unclosed_quote_is_reported_and_reading_resumes(tmp_path, row):
    """An unclosed quote swallows no later line: its record is reported (kept, with its
    student) and the next line is the next record, also when a later quote closes it."""
    key = make_key(["a", "b", "c"], languages=("en",))
    specs = {sid: key["students"][sid]["answers"] for sid in "abc"}
    right = {sid: right_answer(specs[sid]["q1.k"], "en") for sid in "abc"}
    text = (f"id,q1.k,q5.stable\n{row}\nb,{right['b']},x\n"
            f'c,"{right["c"]}",x\n')
    path = tmp_path / "r.csv"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert s.records == 3 and len(report["rows"]) == 3  # the rows after the header
    bad = next(r for r in report["reported"] if r["line"] == 2)
    assert bad["status"] == "malformed" and "unclosed quote" in bad["detail"]
    assert bad["contents"] == row and bad["student"] == "a"
    rows = {r["student"]: r for r in read_grades(out)}
    assert rows["b"]["q1.k"] == rows["c"]["q1.k"] == "2"
    assert "unreadable" in rows["a"]["issues"]


@pytest.mark.parametrize("encoding, sep", [
    ("utf-8", "sep=;\r\n"), ("cp1252", "SEP=;\n"), ("utf-16-le", ""), ("utf-16-be", ""),
    ("utf-16-le", "sep=;\r\n"),
])
def test_excel_sep_line_and_utf16_without_bom(tmp_path, encoding, sep):
    """Excel's ``sep=;`` first line names the delimiter (the header is the next line, line
    numbers stay the file's); UTF-16 without a BOM is read as UTF-16."""
    key = make_key(["s001", "s002"], languages=("pt", "en"))
    specs = {sid: key["students"][sid]["answers"] for sid in ("s001", "s002")}
    # every cell holds commas, so only the sep line tells the delimiter
    lines = ["Matrícula;Observação, ou nota;q1.k;q2.range"]
    for sid in ("s001", "s002"):
        lines.append(f"{sid};ok, sim, João;{right_answer(specs[sid]['q1.k'], 'pt')};"
                     f"\"{right_answer(specs[sid]['q2.range'], 'pt')}\"")
    text = sep + "\r\n".join(lines) + "\r\n"
    path = tmp_path / "r.csv"
    path.write_bytes(text.encode(encoding))
    out = tmp_path / "out"
    s = grade_file(write_key(tmp_path / "k.json", key), path, out, evaluate=fake_evaluate)
    assert s.delimiter == ";" and s.lang == "pt" and s.layout == "wide"
    assert s.encoding == {"utf-8": "utf-8", "cp1252": "windows-1252"}.get(encoding, encoding)
    rows = {r["student"]: r for r in read_grades(out)}
    assert rows["s001"]["total"] == rows["s002"]["total"] == "4"
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    first = 3 if sep else 2
    assert sorted(r["line"] for r in report["rows"] if r["status"] == "graded") == \
        [first, first + 1]


def test_sep_line_overrides_the_detected_delimiter():
    from grader.batch.csvfile import detect_delimiter, sep_line
    text = "Nome, sobrenome;Resposta, texto\nSilva, Ana;1,2\nSouza, Rui;4,5\n"
    assert detect_delimiter(text) == ","  # what the cells alone suggest
    assert sep_line("sep=;\r\n" + text) == ("\r\n" + text, ";")
    assert sep_line("sep=\t\n" + text)[1] == "\t"
    assert sep_line(text) == (text, "")


def test_feedback_linked_out_of_the_out_folder_is_never_touched(tmp_path):
    """A notes folder linked as ``feedback``: grade refuses to write or delete through the
    link (run twice, before and after a normal run), and the notes folder is untouched."""
    notes = tmp_path / "notes"
    notes.mkdir()
    (notes / "zz.md").write_text("my notes", encoding="utf-8")
    (notes / "a.md").write_text("about a", encoding="utf-8")
    before = snapshot(notes)
    key_path = write_key(tmp_path / "k.json", make_key(["a", "b"], languages=("en",)))
    path = tmp_path / "r.csv"
    path.write_text("id,q1.k\na,1\nzz,2\n", encoding="utf-8")
    out = tmp_path / "out"
    out.mkdir()
    (out / "feedback").symlink_to(notes, target_is_directory=True)
    for _ in range(2):
        with pytest.raises(GradeInputError, match="link to a folder outside"):
            grade_file(key_path, path, out, evaluate=fake_evaluate)
        assert snapshot(notes) == before
    # a normal run wrote feedback/zz.md; the folder is then replaced by the link
    (out / "feedback").unlink()
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert "feedback/zz.md" in json.loads((out / "manifest.json").read_text())["files"]
    shutil.rmtree(out / "feedback")
    (out / "feedback").symlink_to(notes, target_is_directory=True)
    path.write_text("id,q1.k\na,1\n", encoding="utf-8")
    for _ in range(2):
        with pytest.raises(GradeInputError, match="link to a folder outside"):
            grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert snapshot(notes) == before


def test_only_files_of_an_earlier_run_are_removed(tmp_path):
    """A file of the instructor's in ``feedback`` stays; a student gone from the CSV loses
    the feedback file an earlier run wrote (the manifest lists it)."""
    key_path, path, out = graded_once(tmp_path, "id,q1.k\na,1\nzz,2\n")
    (out / "feedback" / "notes.md").write_text("mine", encoding="utf-8")
    manifest = json.loads((out / "manifest.json").read_text(encoding="utf-8"))
    assert "feedback/zz.md" in manifest["files"] and "feedback/notes.md" not in manifest["files"]
    path.write_text("id,q1.k\na,1\n", encoding="utf-8")
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert sorted(p.name for p in (out / "feedback").iterdir()) == ["a.md", "b.md", "notes.md"]
    # a manifest edited to name a file outside the folder is not followed
    outside = tmp_path / "outside.md"
    outside.write_text("keep", encoding="utf-8")
    (out / "manifest.json").write_text(json.dumps({
        "format": "grader-grade-manifest", "version": 1,
        "files": ["../outside.md", str(outside), "feedback/../../outside.md"]}))
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert outside.read_text(encoding="utf-8") == "keep"


@pytest.mark.parametrize("lang, note", [("en", "(cut: the first 2000 of its"),
                                        ("pt", "(cortada: mostrados os primeiros 2000 de")])
def test_a_huge_answer_is_not_echoed_whole(tmp_path, lang, note):
    """A 5 MB answer: the feedback file and report.json keep its first 2,000 characters and
    say it was cut; the grade is unchanged."""
    key_path = write_key(tmp_path / "k.json", make_key(["a", "b"], languages=(lang,)))
    huge = "K > 7" + "9" * (5 * 1024 * 1024)
    path = tmp_path / "r.csv"
    path.write_text(f"id,q1.k,zz\na,{huge},{huge}\nb,1,\nnobody,{huge},\n", encoding="utf-8")
    out = tmp_path / "out"
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    md = (out / "feedback" / "a.md").read_text(encoding="utf-8")
    assert len(md) < 10_000 and note in md and f"{len(huge)}" in md
    assert len((out / "feedback" / "nobody.md").read_bytes()) < 10_000
    report_bytes = (out / "report.json").read_bytes()
    assert len(report_bytes) < 40_000
    report = json.loads(report_bytes)
    a = next(s for s in report["students"] if s["id"] == "a")["answers"]["q1.k"]
    assert a["answer"] == huge[:2000] and a["answer_cut"] and a["answer_chars"] == len(huge)
    assert a["category"] == "wrong"
    assert all(len(f) < 2100 for r in report["rows"] for f in r["fields"])
    assert len((out / "summary.md").read_bytes()) < 20_000


def test_a_run_is_synced_once_and_renamed_into_place(tmp_path, monkeypatch):
    """No fsync per file (90,005 of them made 100,000 rows take 343 s): the changed files are
    written into a new folder, synced once, renamed into place; nothing is left of that folder,
    also after a run killed while writing."""
    ids = [f"s{i:03d}" for i in range(60)]
    key_path = write_key(tmp_path / "k.json", make_key(ids, languages=("en",)))
    path = tmp_path / "r.csv"
    path.write_text("id,q1.k\n" + "".join(f"{sid},1\n" for sid in ids), encoding="utf-8")
    out = tmp_path / "out"
    (out / ".grader-run-killed" / "feedback").mkdir(parents=True)
    (out / ".grader-run-killed" / "feedback" / "s001.md").write_text("half")
    calls = {"fsync": 0, "sync": 0}
    real_fsync, real_sync = os.fsync, os.sync

    def fsync(fd):
        calls["fsync"] += 1
        return real_fsync(fd)

    def sync():
        calls["sync"] += 1
        return real_sync()

    monkeypatch.setattr(files.os, "fsync", fsync)
    monkeypatch.setattr(files.os, "sync", sync)
    grade_file(key_path, path, out, evaluate=fake_evaluate)
    assert calls == {"fsync": 0, "sync": 1}
    assert sorted(p.name for p in out.iterdir()) == ["feedback", "grades.csv", "manifest.json",
                                                     "report.json", "summary.md"]
    assert len(list((out / "feedback").iterdir())) == 60
    first = snapshot(out)
    grade_file(key_path, path, out, evaluate=fake_evaluate)  # nothing changed: nothing written
    assert calls == {"fsync": 0, "sync": 1} and snapshot(out) == first


def test_a_spec_and_answer_many_students_share_are_graded_once():
    """Grading is deterministic: the batch grades each distinct (spec, answer) pair once and
    gives every task its pair's verdict (2,000 students of the weekly set: 56,390 answers,
    25,587 pairs)."""
    from grader.batch.run import unique_tasks

    spec = {"type": "integer", "expected": "2"}
    other = {"expected": "2", "type": "integer", "points": 1}
    tasks = [("s1", "q", spec, "2"), ("s2", "q", dict(spec), "2"), ("s3", "q", spec, "3"),
             ("s4", "q", other, "2")]
    pairs, index = unique_tasks(tasks)
    assert pairs == [(spec, "2"), (spec, "3"), (other, "2")]
    assert index == [0, 0, 1, 2]
