"""The page through Starlette's TestClient (no browser): logging in, only one's own variant,
preview and check, attempts committed, caps, deadline and solutions, the instructor's view
and grades.csv, and hostile requests refused in one clear line."""

from __future__ import annotations

import csv
import io
import json
import re
import sqlite3
import time

import pytest
import yaml
from repo_paths import DATA
from starlette.testclient import TestClient

from exgen.model.access import access_code
from exgen.serve.app import build_app
from exgen.serve.course import load_course
from exgen.serve.storage import DB_NAME
from grader.answers.registry import answer_type

TOKEN = "instructor-secret"


@pytest.fixture
def course(out):
    return load_course(out)


@pytest.fixture
def client(course):
    with TestClient(build_app(course, TOKEN, workers=1, rate_limit=False)) as c:
        yield c


def _form_token(page: str) -> str:
    return re.search(r'name="csrf" value="([^"]+)"', page).group(1)


def login(client, course, student="s001", lang="en", code=None):
    page = client.get("/login")
    return client.post("/login", follow_redirects=False, data={
        "csrf": _form_token(page.text), "student": student, "lang": lang,
        "code": code if code is not None else access_code(course.secret, student)})


def api_token(client, student="s001") -> str:
    return re.search(r'name="csrf-token" content="([^"]+)"', client.get(f"/s/{student}").text).group(1)


def right_answer(spec, lang="en") -> str:
    return answer_type(spec["type"]).typed_text(spec, lang)


def check(client, qid, answer, token, action="check", student="s001"):
    return client.post(f"/s/{student}/api/{action}", json={"question": qid, "answer": answer},
                       headers={"x-csrf-token": token})


def test_the_code_on_the_sheet_logs_in_and_a_wrong_code_does_not(client, course, out):
    sheet = (out / "en" / "problems" / "s001.md").read_text(encoding="utf-8")
    printed = re.search(r"\*\*Access code:\*\* `([A-Z2-7-]+)`", sheet).group(1)
    assert printed == access_code(course.secret, "s001")
    assert printed in (out / "pt" / "problems" / "s001.md").read_text(encoding="utf-8")
    wrong = login(client, course, code="AAAAA-AAAAA")
    assert wrong.status_code == 401 and "Wrong student id or access code." in wrong.text
    assert login(client, course, student="nobody", code=printed).status_code == 401
    assert login(client, course, student="s002", code=printed).status_code == 401
    ok = login(client, course, code=printed.lower().replace("-", " "))
    assert ok.status_code == 303 and ok.headers["location"] == "/s/s001"
    cookie = ok.headers["set-cookie"]
    assert "HttpOnly" in cookie and "SameSite=strict" in cookie


def test_a_student_sees_only_their_own_variant(client, course):
    login(client, course)
    mine = client.get("/s/s001")
    assert mine.status_code == 200 and "<math" in mine.text
    other = client.get("/s/s002")
    assert other.status_code == 403 and "not yours" in other.text
    assert client.get("/s/nobody").text == other.text.replace("s002", "nobody") or \
        client.get("/s/nobody").status_code == 403
    assert client.get("/s/s002/solutions").status_code == 403
    spec = course.key.entry("s002").answers
    qid = min(spec)
    assert check(client, qid, "1", api_token(client), student="s002").status_code == 403


def test_check_gives_verdict_and_feedback_never_the_expected_value(client, course, out):
    login(client, course)
    token = api_token(client)
    specs = course.key.entry("s001").answers
    for qid, spec in sorted(specs.items()):
        right = check(client, qid, right_answer(spec), token).json()
        assert right["correct"] is True and right["outcome"] == "right"
        assert right["feedback"] == "Correct."
        wrong = check(client, qid, "98765", token).json()
        assert wrong["correct"] is False
        assert "expected" not in json.dumps(wrong)
        assert spec["expected"] not in (wrong["feedback"], wrong["understood"])
    with sqlite3.connect(out / DB_NAME) as db:
        assert db.execute("SELECT COUNT(*) FROM attempts").fetchone()[0] == 2 * len(specs)
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    page = client.get("/s/s001").text
    assert page.count('<li class="right">') == len(specs)


def test_a_known_mistake_gets_its_feedback_in_each_language(client, course):
    specs = course.key.entry("s001").answers
    qid, spec = next((q, s) for q, s in sorted(specs.items()) if s.get("mistakes"))
    mistake = spec["mistakes"][0]
    for lang in ("en", "pt"):
        login(client, course, lang=lang)
        verdict = check(client, qid, mistake["expected"], api_token(client)).json()
        assert verdict["note"] == mistake["note"]
        assert mistake["feedback"][lang] in verdict["feedback"]


def test_preview_says_what_was_understood_without_grading(client, course, out):
    login(client, course, lang="pt")
    token = api_token(client)
    qid = next(q for q, s in sorted(course.key.entry("s001").answers.items())
               if s["type"] == "number")
    seen = check(client, qid, "7,5", token, action="preview").json()
    assert seen == {"readable": True, "understood": "Entendi: 7,5", "message": ""} or \
        seen["understood"].startswith("Entendi:")
    unread = check(client, qid, "((", token, action="preview").json()
    assert unread["readable"] is False and unread["message"]
    with sqlite3.connect(out / DB_NAME) as db:
        assert db.execute("SELECT COUNT(*) FROM attempts").fetchone()[0] == 0


def test_without_javascript_the_buttons_post_the_form(client, course):
    login(client, course)
    page = client.get("/s/s001").text
    qid = re.search(r'data-question="([^"]+)"', page).group(1)
    spec = course.key.entry("s001").answers[qid]
    form = {"csrf": _form_token(page), "question": qid, "answer": right_answer(spec)}
    previewed = client.post("/s/s001/answer", data=dict(form, action="preview"))
    assert previewed.status_code == 200 and "Understood:" in previewed.text
    checked = client.post("/s/s001/answer", data=dict(form, action="check"))
    assert '<p class="outcome right"><strong>right</strong> Correct.' in checked.text


def instructor_login(client, token=TOKEN):
    page = client.get("/instructor")
    return client.post("/instructor/login", data={"csrf": _form_token(page.text), "token": token},
                       follow_redirects=False)


def save_settings(client, **fields):
    """Post the settings form as the browser does: every field of the page, some changed."""
    page = client.get("/instructor").text
    posted = {name: "" for name in re.findall(r'name="(cap:[^"]+)"', page)}
    posted.update(fields, csrf=_form_token(page))
    return client.post("/instructor/settings", data=posted, follow_redirects=False)


def test_caps_deadline_and_solutions_after_it(course, out):
    with TestClient(build_app(course, TOKEN, workers=1)) as teacher, \
            TestClient(teacher.app) as student:
        assert instructor_login(teacher, "wrong").status_code == 401
        assert instructor_login(teacher).status_code == 303
        qid = min(course.key.entry("s001").answers)
        assert save_settings(teacher, max_attempts="5", **{f"cap:{qid}": "2"},
                             solutions="on").status_code == 303
        login(student, course)
        token = api_token(student)
        assert student.get("/s/s001/solutions").status_code == 403
        assert [check(student, qid, "1", token).status_code for _ in range(3)] == [200, 200, 403]
        assert "No attempts left" in check(student, qid, "1", token).json()["error"]
        past = time.strftime("%Y-%m-%dT%H:%M", time.gmtime(time.time() - 120))
        save_settings(teacher, deadline=past, solutions="on")
        assert check(student, qid, "1", token).status_code == 403
        solutions = student.get("/s/s001/solutions")
        assert solutions.status_code == 200 and "Answer:" in solutions.text
        save_settings(teacher, deadline=past)  # solutions switched off
        assert student.get("/s/s001/solutions").status_code == 403


def test_an_answer_the_grader_cannot_read_uses_up_no_attempt(course):
    with TestClient(build_app(course, TOKEN, workers=1)) as teacher, \
            TestClient(teacher.app) as student:
        instructor_login(teacher)
        qid = min(course.key.entry("s001").answers)
        save_settings(teacher, max_attempts="1")
        login(student, course)
        token = api_token(student)
        unread = [check(student, qid, "((s+", token).json() for _ in range(3)]
        assert [(v["outcome"], v["attempts"]) for v in unread] == \
            [("unreadable", "Attempts · 0 of 1 attempts used")] * 3
        assert check(student, qid, "1", token).status_code == 200
        assert check(student, qid, "1", token).status_code == 403  # the one attempt is used
        stats = teacher.get("/instructor").text
        assert "não lida (não conta como tentativa) 3" in stats


def test_rate_limits_on_checks_and_logins(course):
    with TestClient(build_app(course, TOKEN, workers=1)) as client:
        tries = [login(client, course, code="AAAAA-AAAAA").status_code for _ in range(30)]
        assert tries == [401] * 30
        refused = login(client, course)  # the right code too, for a minute
        assert refused.status_code == 429 and "Muitas tentativas de entrada" in refused.text
        client.app.state.server.logins.count = 0
        login(client, course)
        token = api_token(client)
        qid = min(course.key.entry("s001").answers)
        codes = [check(client, qid, "1", token).status_code for _ in range(21)]
        assert codes[:20] == [200] * 20 and codes[20] == 429


def test_the_instructor_sees_outcomes_and_downloads_grader_grades_csv(client, course):
    login(client, course)
    token = api_token(client)
    specs = course.key.entry("s001").answers
    qid = min(specs)
    check(client, qid, "98765", token)
    check(client, qid, right_answer(specs[qid]), token)
    assert client.get("/instructor/grades.csv").status_code == 401
    instructor_login(client)
    board = client.get("/instructor?lang=en").text
    assert f'id="stat-{qid}"' in board and "<svg" in board and "right 1" in board
    grades = client.get("/instructor/grades.csv")
    rows = list(csv.reader(io.StringIO(grades.text)))
    assert rows[0] == ["student", "name", *[q.id for q in course.key.questions], "total", "max",
                       "issues"]
    s001 = dict(zip(rows[0], rows[1]))
    assert s001["student"] == "s001" and float(s001[qid]) == float(specs[qid]["points"])


@pytest.mark.slow
def test_the_attack_corpus_through_the_page_is_answered_without_a_traceback(client, course):
    """The grader's hostile corpus (tests/data/corpus/B-hostile.yaml), previewed and checked
    through the page: a verdict or a one-line refusal each time."""
    corpus = yaml.safe_load((DATA / "corpus" / "B-hostile.yaml").read_text(encoding="utf-8"))
    login(client, course)
    token = api_token(client)
    qids = sorted(course.key.entry("s001").answers)
    for i, item in enumerate(corpus["items"]):
        for action in ("preview", "check"):
            response = check(client, qids[i % len(qids)], item["answer"], token, action=action)
            assert response.status_code in (200, 413), item["id"]
            data = response.json()
            assert set(data) & {"understood", "error", "message"}, item["id"]
            assert "Traceback" not in response.text


def test_bad_requests_are_refused_in_one_clear_line(client, course):
    login(client, course)
    token = api_token(client)
    qids = sorted(course.key.entry("s001").answers)
    assert check(client, qids[0], "1" * 5000, token).json()["error"].startswith(
        "The answer is too long")
    huge = client.post("/s/s001/api/check", content=b"x" * 100_000,
                       headers={"x-csrf-token": token, "content-type": "application/json"})
    assert huge.status_code == 413 and "too large" in huge.json()["error"]
    page = client.get("/s/s001").text
    no_csrf = client.post("/s/s001/answer", data={"question": qids[0], "answer": "1",
                                                  "action": "check"})
    assert no_csrf.status_code == 403 and "CSRF" in no_csrf.text
    assert check(client, qids[0], "1", "forged").status_code == 403
    assert client.post("/s/s001/api/check", content=b"{not json",
                       headers={"x-csrf-token": token}).status_code == 400
    assert _form_token(page)
    for elsewhere in ("//evil.example/", "/\\evil.example/", "https://evil.example/"):
        moved = client.post("/lang", data={"csrf": token, "lang": "en", "back": elsewhere},
                            follow_redirects=False)
        assert moved.status_code == 303 and moved.headers["location"] == "/"
    client.cookies.clear()
    client.cookies.set("exgen_session", "forged-session-token")
    forged = client.get("/s/s001?lang=en")
    assert forged.status_code == 401 and "Log in first." in forged.text
    assert "no longer valid" in client.get("/login?lang=en").text
    for response in (forged, no_csrf, huge):
        assert "Traceback" not in response.text and "File \"" not in response.text


def test_serve_on_a_folder_without_a_set_is_one_line_and_exit_2(tmp_path, capsys):
    from exgen.cli import main

    assert main(["serve", str(tmp_path / "missing")]) == 2
    assert main(["serve", str(tmp_path)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and all(line.startswith("exgen: error: ") for line in err)
    assert "key.json" in err[1]
