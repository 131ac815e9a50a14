"""The page's SQLite database, ``OUT/serve.sqlite3``: attempts, sessions and the instructor's
settings. WAL mode with ``synchronous=FULL``: a commit is on disk when it returns, and an
attempt is committed before its verdict is sent, so a crash loses nothing a student was told.
Keep OUT on a local disk (SQLite's locking is not safe on a network share).

One connection per thread; every write is one short ``BEGIN IMMEDIATE`` transaction taken
under a WriterLock (``serve.sqlite3-writer``), so that the threads and the server processes
on the file queue for it; ``busy_timeout`` stays for any other program that writes the file.
"""

from __future__ import annotations

import fcntl
import json
import os
import secrets
import sqlite3
import threading
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["DB_NAME", "NOT_GRADED", "UNCOUNTED", "UNREADABLE", "Attempt", "Session", "Settings", "Storage"]

DB_NAME = "serve.sqlite3"

SCHEMA = """
CREATE TABLE IF NOT EXISTS attempts (
    id INTEGER PRIMARY KEY,
    student TEXT NOT NULL,
    question TEXT NOT NULL,
    answer TEXT NOT NULL,
    lang TEXT NOT NULL,
    correct INTEGER NOT NULL,
    score REAL NOT NULL,
    note TEXT NOT NULL,
    feedback TEXT NOT NULL,
    understood TEXT NOT NULL,
    at REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS attempts_by_student ON attempts (student, question);
CREATE TABLE IF NOT EXISTS sessions (
    token TEXT PRIMARY KEY,
    student TEXT,          -- NULL for the instructor
    csrf TEXT NOT NULL,
    lang TEXT NOT NULL,
    at REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS settings (
    name TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
"""


@dataclass(frozen=True)
class Attempt:
    id: int
    student: str
    question: str
    answer: str
    lang: str
    correct: bool
    score: float
    note: str
    feedback: str
    understood: str
    at: float


@dataclass(frozen=True)
class Session:
    token: str
    student: str | None
    csrf: str
    lang: str

    @property
    def instructor(self) -> bool:
        return self.student is None


@dataclass(frozen=True)
class Settings:
    """What the instructor sets: the deadline (UNIX time, None for none), the attempts a
    student has per question (0: no cap; ``caps`` per question override ``max_attempts``)
    and whether the worked solutions appear after the deadline."""

    deadline: float | None = None
    max_attempts: int = 0
    caps: dict | None = None
    solutions_after_deadline: bool = True

    def cap(self, question: str) -> int:
        return int((self.caps or {}).get(question, self.max_attempts))

    def closed(self, now: float | None = None) -> bool:
        return self.deadline is not None and (now or time.time()) >= self.deadline

    def solutions_open(self, now: float | None = None) -> bool:
        return self.solutions_after_deadline and self.closed(now)


SESSION_TTL = 12 * 3600.0

#: the grader's notes of an attempt that was not graded: unreadable, or could not be graded
UNREADABLE = ("unparsable", "ambiguous")
NOT_GRADED = ("timeout", "worker-error", "internal-error")
UNCOUNTED = UNREADABLE + NOT_GRADED


class WriterLock:
    """One writer at a time: among this process's threads a lock, among the server processes
    on the file ``flock`` on a lock file beside it. A waiting writer wakes as soon as the other
    one commits; SQLite's busy handler would poll with sleeps of up to 100 ms, and a queue of
    writers turned those into the page's slowest replies (bench/README.md, serve). The kernel
    drops the lock of a process that dies holding it."""

    def __init__(self, path: Path):
        self._threads = threading.Lock()
        self._fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o600)

    def acquire(self) -> None:
        self._threads.acquire()
        try:
            fcntl.flock(self._fd, fcntl.LOCK_EX)
        except BaseException:
            self._threads.release()
            raise

    def release(self) -> None:
        try:
            fcntl.flock(self._fd, fcntl.LOCK_UN)
        finally:
            self._threads.release()


class Storage:
    def __init__(self, out: Path):
        self.path = Path(out) / DB_NAME
        self._local = threading.local()
        self._writer = WriterLock(self.path.with_name(DB_NAME + "-writer"))
        self._db().executescript(SCHEMA)

    def _db(self) -> sqlite3.Connection:
        db = getattr(self._local, "db", None)
        if db is None:
            db = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
            db.execute("PRAGMA busy_timeout=30000")  # first: another process may hold a lock
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL")
            self._local.db = db
        return db

    class _Transaction:
        def __init__(self, db, lock):
            self.db, self.lock = db, lock

        def __enter__(self):
            self.lock.acquire()
            try:
                self.db.execute("BEGIN IMMEDIATE")
            except BaseException:
                self.lock.release()
                raise
            return self.db

        def __exit__(self, kind, _value, _tb):
            try:
                self.db.execute("COMMIT" if kind is None else "ROLLBACK")
            finally:
                self.lock.release()

    def _write(self):
        return self._Transaction(self._db(), self._writer)

    # -- sessions -----------------------------------------------------------------------------

    def new_session(self, student: str | None, lang: str) -> Session:
        session = Session(secrets.token_urlsafe(32), student, secrets.token_urlsafe(32), lang)
        with self._write() as db:
            db.execute("DELETE FROM sessions WHERE at < ?", (time.time() - SESSION_TTL,))
            db.execute("INSERT INTO sessions VALUES (?, ?, ?, ?, ?)",
                       (session.token, student, session.csrf, lang, time.time()))
        return session

    def session(self, token: str) -> Session | None:
        row = self._db().execute("SELECT token, student, csrf, lang, at FROM sessions "
                                 "WHERE token = ?", (token,)).fetchone()
        if row is None or row[4] < time.time() - SESSION_TTL:
            return None
        return Session(*row[:4])

    def set_session_lang(self, token: str, lang: str) -> None:
        with self._write() as db:
            db.execute("UPDATE sessions SET lang = ? WHERE token = ?", (lang, token))

    def end_session(self, token: str) -> None:
        with self._write() as db:
            db.execute("DELETE FROM sessions WHERE token = ?", (token,))

    # -- attempts ------------------------------------------------------------------------------

    def record_attempt(self, student: str, question: str, answer: str, lang: str, verdict: dict,
                       cap: int) -> Attempt | None:
        """Store a graded attempt, committed before this returns; None (nothing stored) when
        the student has already used the ``cap`` attempts of the question (0: no cap)."""
        now = time.time()
        with self._write() as db:
            if cap and self.count(student, question) >= cap:
                return None
            cursor = db.execute(
                "INSERT INTO attempts (student, question, answer, lang, correct, score, note, "
                "feedback, understood, at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (student, question, answer, lang, int(verdict["correct"]), verdict["score"],
                 verdict["note"], verdict["feedback"], verdict["understood"], now))
            return Attempt(cursor.lastrowid, student, question, answer, lang,
                           bool(verdict["correct"]), verdict["score"], verdict["note"],
                           verdict["feedback"], verdict["understood"], now)

    def count(self, student: str, question: str) -> int:
        """How many of the student's attempts at the question use up one of its cap: an answer
        the grader could not read (it asks for another form) or could not grade (a timeout)
        is stored, and shown, but not counted."""
        marks = ", ".join("?" * len(UNCOUNTED))
        (used,) = self._db().execute(
            f"SELECT COUNT(*) FROM attempts WHERE student = ? AND question = ? AND note NOT IN "
            f"({marks})", (student, question, *UNCOUNTED)).fetchone()
        return used

    def attempts(self, student: str | None = None) -> list[Attempt]:
        """Every attempt (of one student), oldest first."""
        query = ("SELECT id, student, question, answer, lang, correct, score, note, feedback, "
                 "understood, at FROM attempts")
        rows = (self._db().execute(query + " WHERE student = ? ORDER BY id", (student,))
                if student is not None else self._db().execute(query + " ORDER BY id"))
        return [Attempt(r[0], r[1], r[2], r[3], r[4], bool(r[5]), r[6], r[7], r[8], r[9], r[10])
                for r in rows]

    # -- settings ------------------------------------------------------------------------------

    def settings(self) -> Settings:
        values = dict(self._db().execute("SELECT name, value FROM settings"))
        return Settings(**{k: json.loads(v) for k, v in values.items()})

    def save_settings(self, settings: Settings) -> None:
        with self._write() as db:
            for name in Settings.__dataclass_fields__:
                db.execute("INSERT OR REPLACE INTO settings VALUES (?, ?)",
                           (name, json.dumps(getattr(settings, name), sort_keys=True)))
