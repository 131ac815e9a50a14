"""What stands between the network and the page: the session cookie (HttpOnly, SameSite
Strict, an opaque random token looked up in SQLite), CSRF tokens on every form and every API
call, a limit on request bodies, per-student rate limits, and the one exception type the
routes raise to refuse a request with a clear message (never a traceback)."""

from __future__ import annotations

import collections
import hmac
import secrets
import threading
import time

from starlette.requests import Request

__all__ = [
    "CSRF_COOKIE",
    "MAX_ANSWER",
    "MAX_BODY",
    "SESSION_COOKIE",
    "BodyLimit",
    "RateLimiter",
    "Refused",
    "check_csrf",
    "cookie_options",
    "new_token",
]

SESSION_COOKIE = "exgen_session"
CSRF_COOKIE = "exgen_csrf"  # the CSRF token of a visitor not yet logged in (double submit)
MAX_BODY = 32 * 1024        # bytes of a request body
MAX_ANSWER = 2000           # characters of an answer (the grader reads no more)


class Refused(Exception):
    """A request the page refuses: the HTTP status and the key of the message in texts.yaml
    (with its parameters)."""

    def __init__(self, status: int, message: str, **params):
        super().__init__(message)
        self.status, self.message, self.params = status, message, params


def new_token() -> str:
    return secrets.token_urlsafe(32)


def cookie_options(request: Request) -> dict:
    """HttpOnly, SameSite=Strict; Secure when the page is reached over HTTPS (a reverse proxy
    that sets X-Forwarded-Proto, with uvicorn's --proxy-headers)."""
    return {"httponly": True, "samesite": "strict", "secure": request.url.scheme == "https",
            "path": "/"}


def check_csrf(expected: str | None, given: str | None) -> None:
    if not expected or not given or not hmac.compare_digest(expected.encode(), given.encode()):
        raise Refused(403, "csrf")


class BodyLimit:
    """ASGI middleware: a body over ``limit`` bytes is refused with 413 before it is read
    whole (by its Content-Length, or while it streams in)."""

    def __init__(self, app, limit: int = MAX_BODY):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        length = dict(scope.get("headers") or []).get(b"content-length")
        declared_too_large = length is not None and (not length.isdigit()
                                                     or int(length) > self.limit)
        seen = 0

        async def limited():
            # raised where a route reads its body, hence inside the app's error pages
            nonlocal seen
            if declared_too_large:
                raise Refused(413, "too-large", limit=self.limit // 1024)
            message = await receive()
            seen += len(message.get("body", b""))
            if seen > self.limit:
                raise Refused(413, "too-large", limit=self.limit // 1024)
            return message

        await self.app(scope, limited, send)


class RateLimiter:
    """At most ``count`` events per ``window`` seconds per student (a sliding window, in this
    process); ``count=0`` turns it off (the bench)."""

    def __init__(self, count: int, window: float = 60.0):
        self.count, self.window = count, window
        self._events: dict = collections.defaultdict(collections.deque)
        self._lock = threading.Lock()

    def allow(self, who: str) -> bool:
        if not self.count:
            return True
        now = time.monotonic()
        with self._lock:
            events = self._events[who]
            while events and events[0] <= now - self.window:
                events.popleft()
            if len(events) >= self.count:
                return False
            events.append(now)
            return True
