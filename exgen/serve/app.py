"""The Starlette application: the student's and the instructor's routes, the static files,
the body limit, and error pages that say in one line why a request was refused (never a
traceback, never another student's data)."""

from __future__ import annotations

import contextlib
import gc
import logging
from pathlib import Path

from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.requests import Request
from starlette.responses import JSONResponse, Response
from starlette.routing import Mount
from starlette.staticfiles import StaticFiles

from exgen.serve import instructor, student, texts
from exgen.serve.course import Course
from exgen.serve.grading import Grading
from exgen.serve.pages import Server, lang_of, render
from exgen.serve.security import BodyLimit, RateLimiter, Refused
from exgen.serve.sheets import Sheets
from exgen.serve.storage import Storage

__all__ = ["CHECKS_PER_MINUTE", "PREVIEWS_PER_MINUTE", "build_app"]

CHECKS_PER_MINUTE = 20
PREVIEWS_PER_MINUTE = 240
LOGINS_PER_MINUTE = 30

log = logging.getLogger("exgen.serve")


def _wants_json(request: Request) -> bool:
    return "/api/" in request.url.path


def _refusal(request: Request, status: int, message: str, **params) -> Response:
    lang = lang_of(request)
    text = texts.text(message, lang, **params)
    if _wants_json(request):
        return JSONResponse({"error": text}, status_code=status)
    return render(request, "error.html", status=status, message=text)


async def refused(request: Request, exc: Refused) -> Response:
    return _refusal(request, exc.status, exc.message, **exc.params)


async def http_error(request: Request, exc: HTTPException) -> Response:
    messages = {404: "not-found", 405: "not-allowed"}
    return _refusal(request, exc.status_code, messages.get(exc.status_code, "bad-form"))


async def server_error(request: Request, exc: Exception) -> Response:
    log.exception("error while serving %s", request.url.path)  # the server's log, not the page
    return _refusal(request, 500, "internal")


def build_app(course: Course, token: str, *, workers: int = 2, rate_limit: bool = True,
              grading: Grading | None = None) -> Starlette:
    """The page for ``course``; ``rate_limit=False`` lifts the per-student limits (the bench)."""
    srv = Server(course=course, storage=Storage(course.out),
                 grading=grading or Grading(course.key, workers=workers), sheets=Sheets(),
                 token=token,
                 checks=RateLimiter(CHECKS_PER_MINUTE if rate_limit else 0),
                 previews=RateLimiter(PREVIEWS_PER_MINUTE if rate_limit else 0),
                 logins=RateLimiter(LOGINS_PER_MINUTE if rate_limit else 0))
    static = StaticFiles(directory=Path(__file__).with_name("static"))

    @contextlib.asynccontextmanager
    async def lifespan(_app):
        # what the server loaded (the key, SymPy, the warmed-up grader) lives as long as it
        # does: frozen, it is out of the collector's walks, whose full ones paused every reply
        # for 60-70 ms under load (bench/README.md, serve)
        gc.collect()
        gc.freeze()
        yield
        srv.sheets.close()
        srv.grading.close()

    app = Starlette(routes=[*student.ROUTES, *instructor.ROUTES, Mount("/static", static)],
                    middleware=[Middleware(BodyLimit)],
                    exception_handlers={Refused: refused, HTTPException: http_error,
                                        Exception: server_error}, lifespan=lifespan)
    app.state.server = srv
    return app
