"""The student's side: logging in with id and access code, their sheet with one answer field
per question (Preview and Check buttons that work without JavaScript, and a JSON API the
page's script calls while the student types), their figures, and the worked solutions once
the deadline has passed. Every route under ``/s/{id}`` serves only the logged-in student."""

from __future__ import annotations

import json
import time
from urllib.parse import quote

from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, RedirectResponse, Response
from starlette.routing import Route

from exgen.model.access import codes_match
from exgen.serve import texts
from exgen.serve.pages import lang_of, read_form, render, server, session_of
from exgen.serve.security import (
    MAX_ANSWER,
    SESSION_COOKIE,
    Refused,
    check_csrf,
    cookie_options,
)
from exgen.serve.storage import NOT_GRADED, UNCOUNTED, UNREADABLE, Attempt

__all__ = ["ROUTES", "student_url"]


def student_url(student: str, tail: str = "") -> str:
    return f"/s/{quote(student, safe='')}{tail}"


def _own(request: Request, student: str):
    """The session of the student whose page this is; another student's (or no such
    student) is refused alike, so the answer says nothing of who exists."""
    session = session_of(request)
    if session is None or session.instructor:
        raise Refused(401, "log-in-first")
    if session.student != student:
        raise Refused(403, "not-yours")
    return session


def _spec(request: Request, student: str, question: str) -> dict:
    entry = server(request).course.key.entry(student)
    spec = entry.answers.get(question) if entry else None
    if spec is None:
        raise Refused(404, "no-question")
    return spec


# -- logging in -------------------------------------------------------------------------------


async def home(request: Request) -> Response:
    session = session_of(request)
    if session is None:
        return RedirectResponse("/login", 303)
    return RedirectResponse("/instructor" if session.instructor else student_url(session.student),
                            303)


async def login_page(request: Request) -> Response:
    session_of(request)
    message = "session-expired" if request.state.forged else None
    return render(request, "login.html", message=message)


async def login(request: Request) -> Response:
    fields = await read_form(request)
    srv = server(request)
    srv.allow_login(request)
    student, code = fields.get("student", "").strip(), fields.get("code", "")
    lang = srv.course.lang_or_default(fields.get("lang"))
    entry = srv.course.key.entry(student) if len(student) <= 200 else None
    # the code is computed and compared for an unknown id too: the time says nothing
    known = codes_match(srv.course.secret, student if entry else "\x00unknown", code[:64])
    if entry is None or not known:
        return render(request, "login.html", status=401, message="wrong-code", lang=lang)
    session = await run_in_threadpool(srv.storage.new_session, student, lang)
    response = RedirectResponse(student_url(student), 303)
    response.set_cookie(SESSION_COOKIE, session.token, **cookie_options(request))
    return response


async def logout(request: Request) -> Response:
    await read_form(request)
    session = session_of(request)
    if session is not None:
        await run_in_threadpool(server(request).storage.end_session, session.token)
    response = RedirectResponse("/login", 303)
    response.delete_cookie(SESSION_COOKIE, path="/")
    return response


async def set_lang(request: Request) -> Response:
    fields = await read_form(request)
    session = session_of(request)
    lang = server(request).course.lang_or_default(fields.get("lang"))
    if session is not None:
        await run_in_threadpool(server(request).storage.set_session_lang, session.token, lang)
    back = fields.get("back", "/")
    # only a path of this site ("//host" and "/\\host" name another one to a browser)
    inside = back.startswith("/") and not back.startswith(("//", "/\\"))
    return RedirectResponse(back if inside else "/", 303)


# -- the sheet --------------------------------------------------------------------------------


def _attempts_by_question(attempts: list[Attempt]) -> dict[str, list[Attempt]]:
    out: dict[str, list[Attempt]] = {}
    for a in attempts:
        out.setdefault(a.question, []).append(a)
    return out


def outcome(score: float, correct: bool, note: str) -> str:
    """right, partial, wrong, unreadable (another form is asked for) or could-not-grade (a
    timeout is never wrong); the last two use up no attempt."""
    if note in NOT_GRADED:
        return "could-not-grade"
    if note in UNREADABLE:
        return "unreadable"
    if correct:
        return "right"
    return "partial" if score > 0 else "wrong"


def _sheet_page(request: Request, student: str, status: int = 200, focus: str = "",
                typed: str = "", result: dict | None = None, message: str = "") -> Response:
    srv = server(request)
    lang = lang_of(request)
    sheet = srv.sheets.get(srv.course.sheet_text(student, lang, "problems"),
                           student_url(student, "/figures/"))
    settings = srv.storage.settings()
    attempts = _attempts_by_question(srv.storage.attempts(student))
    return render(request, "sheet.html", status=status, student=student, sheet=sheet,
                  settings=settings, attempts=attempts, focus=focus, typed=typed,
                  result=result, message=message, outcome=outcome,
                  deadline=_deadline_text(settings.deadline), closed=settings.closed(),
                  solutions=settings.solutions_open(), url=lambda tail="": student_url(student, tail))


def _deadline_text(deadline: float | None) -> str:
    return time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(deadline)) if deadline else ""


async def sheet(request: Request) -> Response:
    student = request.path_params["student"]
    _own(request, student)
    return await run_in_threadpool(_sheet_page, request, student)


def _grade(request: Request, student: str, question: str, answer: str, lang: str) -> dict:
    """Check one answer: refused when the set is closed, the answer too long, the student too
    quick or out of attempts; else graded, stored (committed) and returned."""
    srv = server(request)
    spec = _spec(request, student, question)
    settings = srv.storage.settings()
    if settings.closed():
        raise Refused(403, "closed")
    if len(answer) > MAX_ANSWER:
        raise Refused(413, "answer-too-long", limit=MAX_ANSWER)
    cap = settings.cap(question)
    used = srv.storage.count(student, question)
    if cap and used >= cap:
        raise Refused(403, "no-attempts-left", cap=cap)
    if not srv.checks.allow(student):
        raise Refused(429, "slow-down")
    verdict = srv.grading.check(spec, answer, lang)
    attempt = srv.storage.record_attempt(student, question, answer, lang, verdict, cap)
    if attempt is None:
        raise Refused(403, "no-attempts-left", cap=cap)
    result = outcome(verdict["score"], verdict["correct"], verdict["note"])
    used += verdict["note"] not in UNCOUNTED
    count = texts.text("attempts-used", lang, used=used, cap=cap) if cap else str(used)
    return dict(verdict, outcome=result, label=texts.text(f"outcome-{result}", lang),
                attempt=attempt.id, attempts=f"{texts.text('attempts', lang)} · {count}")


def _preview(request: Request, student: str, question: str, answer: str, lang: str) -> dict:
    srv = server(request)
    spec = _spec(request, student, question)
    if len(answer) > MAX_ANSWER:
        raise Refused(413, "answer-too-long", limit=MAX_ANSWER)
    if not srv.previews.allow(student):
        raise Refused(429, "slow-down")
    return srv.grading.preview(spec, answer, lang)


async def answer_form(request: Request) -> Response:
    """The page without JavaScript: the Preview or the Check button posted the form."""
    student = request.path_params["student"]
    _own(request, student)
    fields = await read_form(request)
    question, answer = fields.get("question", ""), fields.get("answer", "")
    lang = lang_of(request)
    action = _preview if fields.get("action") == "preview" else _grade
    try:
        result = await run_in_threadpool(action, request, student, question, answer, lang)
    except Refused as exc:
        return await run_in_threadpool(
            _sheet_page, request, student, exc.status, question, answer[:MAX_ANSWER], None,
            texts.text(exc.message, lang, **exc.params))
    return await run_in_threadpool(_sheet_page, request, student, 200, question, answer,
                                   dict(result, kind=fields.get("action", "check")))


async def _api(request: Request, action) -> Response:
    student = request.path_params["student"]
    session = _own(request, student)
    check_csrf(session.csrf, request.headers.get("x-csrf-token"))
    try:
        data = json.loads(await request.body())
        question, answer = data["question"], data["answer"]
        if not isinstance(question, str) or not isinstance(answer, str):
            raise TypeError
    except (ValueError, KeyError, TypeError):
        raise Refused(400, "bad-form") from None
    result = await run_in_threadpool(action, request, student, question, answer,
                                     lang_of(request))
    return JSONResponse(result)


async def api_preview(request: Request) -> Response:
    return await _api(request, _preview)


async def api_check(request: Request) -> Response:
    return await _api(request, _grade)


async def figure(request: Request) -> Response:
    student = request.path_params["student"]
    _own(request, student)
    path = server(request).course.figure(student, request.path_params["name"])
    if path is None:
        raise Refused(404, "no-figure")
    return FileResponse(path, media_type="image/png", headers={"Cache-Control": "private"})


async def solutions(request: Request) -> Response:
    student = request.path_params["student"]
    _own(request, student)
    srv = server(request)
    if not srv.storage.settings().solutions_open():
        raise Refused(403, "solutions-later")
    lang = lang_of(request)
    sheet = await run_in_threadpool(srv.sheets.get,
                                    srv.course.sheet_text(student, lang, "solutions"),
                                    student_url(student, "/figures/"))
    return render(request, "solutions.html", student=student, sheet=sheet,
                  url=lambda tail="": student_url(student, tail))


ROUTES = [
    Route("/", home),
    Route("/login", login_page, methods=["GET"]),
    Route("/login", login, methods=["POST"]),
    Route("/logout", logout, methods=["POST"]),
    Route("/lang", set_lang, methods=["POST"]),
    Route("/s/{student}", sheet, methods=["GET"]),
    Route("/s/{student}/answer", answer_form, methods=["POST"]),
    Route("/s/{student}/api/preview", api_preview, methods=["POST"]),
    Route("/s/{student}/api/check", api_check, methods=["POST"]),
    Route("/s/{student}/figures/{name}", figure, methods=["GET"]),
    Route("/s/{student}/solutions", solutions, methods=["GET"]),
]
