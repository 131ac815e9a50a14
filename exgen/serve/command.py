"""``exgen serve OUT [--host 127.0.0.1] [--port 8000] [--token T | --config FILE]``: read what
`exgen generate` wrote to OUT, open its database and grading pools, and serve the page with
uvicorn. Without a token (option or config file) one is made and printed.

With ``--processes N`` uvicorn runs N server processes on the one port, each building the app
from the environment (``EXGEN_SERVE``, set here) with its own grading pools; they share the
SQLite file."""

from __future__ import annotations

import json
import os
import secrets
import sys
import tomllib
from pathlib import Path

from exgen.model.errors import UserError
from exgen.serve.course import load_course

__all__ = ["read_config", "serve_command"]


def read_config(path) -> dict:
    """The config file (TOML): ``token``, ``host``, ``port``, ``workers``, ``processes``."""
    try:
        data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise UserError(f"{path}: cannot read the config file ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"{path}: not TOML: {exc}") from None
    unknown = sorted(set(data) - {"token", "host", "port", "workers", "processes"})
    if unknown:
        raise UserError(f"{path}: unknown setting {unknown[0]!r} "
                        "(token, host, port, workers, processes)")
    return data


def serve_command(args) -> int:
    config = read_config(args.config) if args.config else {}
    course = load_course(args.out)
    token = args.token or config.get("token")
    if not token:
        token = secrets.token_urlsafe(16)
        print(f"exgen serve: instructor token {token}", file=sys.stderr)
    import uvicorn

    settings = {"out": str(args.out), "token": str(token),
                "workers": int(args.workers or config.get("workers", 2)),
                "rate_limit": not args.no_rate_limit}
    processes = int(args.processes or config.get("processes", 1))
    host = args.host or config.get("host", "127.0.0.1")
    port = int(args.port or config.get("port", 8000))
    print(f"exgen serve: http://{host}:{port}/ ({len(course.key.entries)} students)",
          file=sys.stderr)
    options = {"host": host, "port": port, "log_level": "warning", "proxy_headers": True,
               "server_header": False, "timeout_graceful_shutdown": 5}
    if processes > 1:
        os.environ[ENVIRONMENT] = json.dumps(settings)
        uvicorn.run("exgen.serve.command:app_from_environment", factory=True,
                    workers=processes, **options)
    else:
        uvicorn.run(_app(course, settings), **options)
    return 0


ENVIRONMENT = "EXGEN_SERVE"


def _app(course, settings: dict):
    from exgen.serve.app import build_app

    return build_app(course, settings["token"], workers=settings["workers"],
                     rate_limit=settings["rate_limit"])


def app_from_environment():
    """The app of one of ``--processes`` server processes."""
    settings = json.loads(os.environ[ENVIRONMENT])
    return _app(load_course(settings["out"]), settings)
