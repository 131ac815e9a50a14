"""What every route shares: the server's state, who is asking (their session, or none), the
language, the CSRF token of a form, reading a form, and rendering a Jinja2 template."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from jinja2 import Environment, FileSystemLoader, select_autoescape
from starlette.requests import Request
from starlette.responses import HTMLResponse

from exgen.serve import texts
from exgen.serve.course import Course
from exgen.serve.grading import Grading
from exgen.serve.security import (
    CSRF_COOKIE,
    SESSION_COOKIE,
    RateLimiter,
    Refused,
    check_csrf,
    cookie_options,
    new_token,
)
from exgen.serve.sheets import Sheets
from exgen.serve.storage import Session, Storage

__all__ = ["Server", "csrf_token", "lang_of", "read_form", "render", "server", "session_of"]

TEMPLATES = Environment(loader=FileSystemLoader(Path(__file__).with_name("templates")),
                        autoescape=select_autoescape(default=True), trim_blocks=True,
                        lstrip_blocks=True)


@dataclass
class Server:
    course: Course
    storage: Storage
    grading: Grading
    sheets: Sheets
    token: str                # the instructor's
    checks: RateLimiter       # per student
    previews: RateLimiter     # per student
    logins: RateLimiter       # per client address (guessing codes or the token)

    def allow_login(self, request: Request) -> None:
        if not self.logins.allow(request.client.host if request.client else ""):
            raise Refused(429, "too-many-logins")


def server(request: Request) -> Server:
    return request.app.state.server


def session_of(request: Request) -> Session | None:
    """The visitor's session; a cookie that names no session is noted (``request.state.
    forged``) so that the login page can say the session is no longer valid."""
    if not hasattr(request.state, "session"):
        token = request.cookies.get(SESSION_COOKIE)
        found = server(request).storage.session(token) if token and len(token) < 100 else None
        request.state.forged = bool(token) and found is None
        request.state.session = found
    return request.state.session


def lang_of(request: Request) -> str:
    session = session_of(request)
    course = server(request).course
    wanted = request.query_params.get("lang")
    return course.lang_or_default(wanted or (session.lang if session else None))


def csrf_token(request: Request) -> str:
    """The token a form of this page carries: the session's, or (not logged in) the visitor's
    CSRF cookie, made when missing."""
    session = session_of(request)
    if session is not None:
        return session.csrf
    if not hasattr(request.state, "csrf"):
        request.state.csrf = request.cookies.get(CSRF_COOKIE) or new_token()
    return request.state.csrf


async def read_form(request: Request) -> dict[str, str]:
    """The form's fields (text only), once its CSRF token matched."""
    try:
        form = await request.form(max_files=0, max_fields=1000, max_part_size=8 * 1024)
    except Refused:
        raise
    except Exception:  # noqa: BLE001 - a malformed body is the client's error, said in one line
        raise Refused(400, "bad-form") from None
    fields = {k: v for k, v in form.items() if isinstance(v, str)}
    session = session_of(request)
    expected = session.csrf if session else request.cookies.get(CSRF_COOKIE)
    check_csrf(expected, fields.get("csrf"))
    return fields


def render(request: Request, template: str, status: int = 200, **values) -> HTMLResponse:
    lang = values.pop("lang", None) or lang_of(request)
    page = TEMPLATES.get_template(template).render(
        t=lambda key, **params: texts.text(key, lang, **params), lang=lang,
        langs=server(request).course.languages, csrf=csrf_token(request),
        session=session_of(request), **values)
    response = HTMLResponse(page, status_code=status)
    if session_of(request) is None and request.cookies.get(CSRF_COOKIE) != csrf_token(request):
        response.set_cookie(CSRF_COOKIE, csrf_token(request), **cookie_options(request))
    # inline styles are allowed for latex2mathml's style attributes; scripts only from /static
    response.headers["Content-Security-Policy"] = (
        "default-src 'none'; img-src 'self'; style-src 'self' 'unsafe-inline'; script-src 'self'; "
        "connect-src 'self'; form-action 'self'; frame-ancestors 'none'; base-uri 'none'")
    response.headers["X-Content-Type-Options"] = "nosniff"
    response.headers["Referrer-Policy"] = "no-referrer"
    return response
