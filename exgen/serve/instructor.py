"""The instructor's side (a token from the command line or the config file): per question
the attempts, how many were right, partial or wrong, and the most frequent grader notes, as
inline SVG charts; the settings (deadline, attempts per question, solutions after the
deadline); and the grades as ``grader grade`` writes them (``grades.csv``), from each
student's best attempt per question, regraded by ``grader grade`` itself."""

from __future__ import annotations

import calendar
import collections
import csv
import hmac
import tempfile
import time
from pathlib import Path

from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import RedirectResponse, Response
from starlette.routing import Route

from exgen.serve.pages import read_form, render, server, session_of
from exgen.serve.security import SESSION_COOKIE, Refused, cookie_options
from exgen.serve.storage import Settings
from exgen.serve.student import outcome
from grader.batch.command import grade_file

__all__ = ["ROUTES", "grades_csv", "question_stats"]

OUTCOMES = ("right", "partial", "wrong", "unreadable", "could-not-grade")
TOP_NOTES = 5


def _instructor(request: Request):
    session = session_of(request)
    if session is None or not session.instructor:
        raise Refused(401, "instructor-only")
    return session


def question_stats(key, attempts) -> list[dict]:
    """Per question of the key: attempts, students who tried, counts of each outcome and the
    most frequent grader notes (``mistake:…`` included) of the answers that were not right."""
    by_question = collections.defaultdict(list)
    for a in attempts:
        by_question[a.question].append(a)
    out = []
    for q in key.questions:
        rows = by_question.get(q.id, [])
        counts = collections.Counter(outcome(a.score, a.correct, a.note) for a in rows)
        notes = collections.Counter(a.note for a in rows if not a.correct and a.note)
        out.append({"id": q.id, "type": q.type, "attempts": len(rows),
                    "students": len({a.student for a in rows}),
                    "counts": {k: counts.get(k, 0) for k in OUTCOMES},
                    "notes": sorted(notes.items(), key=lambda kv: (-kv[1], kv[0]))[:TOP_NOTES]})
    return out


async def dashboard(request: Request) -> Response:
    session = session_of(request)
    if session is None or not session.instructor:
        return render(request, "login.html", instructor=True)
    srv = server(request)
    stats = await run_in_threadpool(question_stats, srv.course.key, srv.storage.attempts())
    settings = srv.storage.settings()
    deadline = (time.strftime("%Y-%m-%dT%H:%M", time.gmtime(settings.deadline))
                if settings.deadline else "")
    return render(request, "instructor.html", stats=stats, settings=settings,
                  deadline=deadline, students=len(srv.course.key.entries),
                  widest=max([s["attempts"] for s in stats] + [1]))


async def login(request: Request) -> Response:
    fields = await read_form(request)
    srv = server(request)
    srv.allow_login(request)
    given = fields.get("token", "")[:200].encode("utf-8", "replace")
    if not hmac.compare_digest(srv.token.encode("utf-8"), given):
        return render(request, "login.html", status=401, message="wrong-token", instructor=True)
    session = await run_in_threadpool(srv.storage.new_session, None,
                                      srv.course.lang_or_default(fields.get("lang")))
    response = RedirectResponse("/instructor", 303)
    response.set_cookie(SESSION_COOKIE, session.token, **cookie_options(request))
    return response


def _settings_from(fields: dict, key) -> Settings:
    """The settings a form posted; Refused(400) with what is wrong."""
    deadline = None
    if fields.get("deadline", "").strip():
        try:
            deadline = float(calendar.timegm(time.strptime(fields["deadline"].strip(),
                                                           "%Y-%m-%dT%H:%M")))
        except ValueError:
            raise Refused(400, "bad-deadline") from None

    def count(name: str) -> int:
        text = fields.get(name, "").strip() or "0"
        if not text.isdigit() or int(text) > 1000:
            raise Refused(400, "bad-cap")
        return int(text)

    caps = {q.id: count(f"cap:{q.id}") for q in key.questions if fields.get(f"cap:{q.id}", "").strip()}
    return Settings(deadline=deadline, max_attempts=count("max_attempts"), caps=caps,
                    solutions_after_deadline=fields.get("solutions") == "on")


async def save_settings(request: Request) -> Response:
    _instructor(request)
    fields = await read_form(request)
    srv = server(request)
    await run_in_threadpool(srv.storage.save_settings, _settings_from(fields, srv.course.key))
    return RedirectResponse("/instructor", 303)


def grades_csv(srv, lang: str) -> bytes:
    """grades.csv of ``grader grade`` over each student's best attempt per question (the
    highest score, the earliest of equals), written as a responses CSV and graded by
    ``grader.batch.command.grade_file`` with one of the page's pools."""
    best: dict = {}
    for a in srv.storage.attempts():
        held = best.get((a.student, a.question))
        if held is None or a.score > held.score:
            best[(a.student, a.question)] = a
    questions = [q.id for q in srv.course.key.questions]
    with tempfile.TemporaryDirectory(prefix="exgen-serve-") as tmp:
        responses = Path(tmp) / "responses.csv"
        with responses.open("w", encoding="utf-8", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(["student", *questions])
            for student in sorted(srv.course.key.entries):
                writer.writerow([student, *[best[(student, q)].answer if (student, q) in best
                                            else "" for q in questions]])
        srv.grading.run_batch(lambda pool: grade_file(srv.course.out / "key.json", responses,
                                                      Path(tmp) / "grades", lang=lang,
                                                      jobs=1, pool=pool))
        return (Path(tmp) / "grades" / "grades.csv").read_bytes()


async def download(request: Request) -> Response:
    session = _instructor(request)
    data = await run_in_threadpool(grades_csv, server(request), session.lang)
    return Response(data, media_type="text/csv; charset=utf-8",
                    headers={"Content-Disposition": 'attachment; filename="grades.csv"'})


ROUTES = [
    Route("/instructor", dashboard, methods=["GET"]),
    Route("/instructor/login", login, methods=["POST"]),
    Route("/instructor/settings", save_settings, methods=["POST"]),
    Route("/instructor/grades.csv", download, methods=["GET"]),
]
