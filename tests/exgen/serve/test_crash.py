"""A server killed with SIGKILL in the middle of a load run loses no attempt whose verdict a
student received: each is in the database when the server is started again (not timed)."""

from __future__ import annotations

import asyncio
import shutil
import signal
import sqlite3
import threading
import time

import pytest
from serve_live import bench

from exgen.serve.storage import DB_NAME

pytestmark = pytest.mark.slow


def test_sigkill_mid_run_loses_no_attempt_that_got_a_verdict(generated, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(generated, out)
    port = bench.free_port()
    proc = bench.start_server(out, port)
    record: list = []
    runner = threading.Thread(target=lambda: asyncio.run(
        bench.load(port, out, students=2, concurrency=2, checks=200, record=record,
                   deadline=120, stop_on_error=False)))
    runner.start()
    try:
        deadline = time.monotonic() + 120
        while len(record) < 40 and runner.is_alive() and time.monotonic() < deadline:
            time.sleep(0.01)
        assert len(record) >= 40, "the load run did not get going"
    finally:
        bench.stop_server(proc, signal.SIGKILL)  # the server and its grading workers, at once
    runner.join(60)
    told = list(record)
    assert len(told) < 2 * 200, "the server was killed after the run had ended"

    proc = bench.start_server(out, port)  # opens the database again (WAL recovery)
    try:
        with sqlite3.connect(out / DB_NAME) as db:
            stored = {row[0]: row[1:] for row in db.execute(
                "SELECT id, student, question, answer, correct FROM attempts")}
        for _elapsed, attempt, student, question, answer, correct in told:
            assert stored.get(attempt) == (student, question, answer, int(correct))
        after: list = []
        asyncio.run(bench.load(port, out, students=1, concurrency=1, checks=2, record=after))
        assert len(after) == 2 and all(row[1] > max(stored) for row in after)
    finally:
        bench.stop_server(proc)
