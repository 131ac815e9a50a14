"""The database under writers that race: threads of one server process and several server
processes on the same file (``--processes N``). An attempt cap holds exactly and every attempt
that was stored is there once."""

from __future__ import annotations

import multiprocessing
import threading

from exgen.serve.storage import Storage

VERDICT = {"correct": False, "score": 0.0, "note": "", "feedback": "", "understood": ""}
CAP = 7
THREADS = 8
TRIES = 5  # per thread: 2 processes x 8 threads x 5 = 80 tries at a cap of 7


def _race(out, student: str, stored) -> None:
    """THREADS threads of one process record attempts at one question up to the cap; the
    ids they were given go to ``stored``."""
    storage = Storage(out)
    got = []

    def one():
        for _ in range(TRIES):
            attempt = storage.record_attempt(student, "q", "1", "pt", VERDICT, CAP)
            if attempt is not None:
                got.append(attempt.id)

    threads = [threading.Thread(target=one) for _ in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    stored.extend(got)


def test_a_cap_holds_across_threads_and_server_processes(tmp_path):
    Storage(tmp_path)  # the schema, before the writers start
    ctx = multiprocessing.get_context("fork")
    with ctx.Manager() as manager:
        stored = manager.list()
        processes = [ctx.Process(target=_race, args=(tmp_path, "ana", stored)) for _ in range(2)]
        for p in processes:
            p.start()
        for p in processes:
            p.join(60)
        assert [p.exitcode for p in processes] == [0, 0]
        ids = sorted(stored)
    in_database = [a.id for a in Storage(tmp_path).attempts("ana")]
    assert len(ids) == CAP and ids == in_database


def test_a_cap_of_zero_stores_every_attempt_once(tmp_path):
    storage = Storage(tmp_path)
    got = []

    def one():
        for _ in range(TRIES):
            got.append(storage.record_attempt("bia", "q", "1", "en", VERDICT, 0).id)

    threads = [threading.Thread(target=one) for _ in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(got) == [a.id for a in storage.attempts("bia")]
    assert len(set(got)) == THREADS * TRIES
