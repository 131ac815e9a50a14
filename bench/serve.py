"""Load on `exgen serve` over loopback: N simulated students, C at a time, each logging in and
making K checks of mixed answer types (right, a known mistake, wrong, unreadable) against a
real uvicorn server started here with the rate limit off.

    python bench/serve.py [--students 200] [--concurrency 50] [--checks 10] [--out DIR]

Prints p50/p99 latency of a check and checks per second (the figures in bench/README.md).
Bounded: loopback only, a fixed count of requests, a deadline on the whole run. The functions
``start_server``, ``generate_out`` and ``student_run`` are shared with
tests/exgen/serve/test_crash.py.
"""

from __future__ import annotations

import argparse
import asyncio
import importlib.util
import json
import os
import re
import shutil
import signal
import socket
import ssl
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# the tree whose exgen this script imports: this checkout, or the older commit that
# bench/side_by_side.py puts first on PYTHONPATH (the server and `generate` run from it too)
ROOT = Path(importlib.util.find_spec("exgen").origin).resolve().parents[1]
LOOPBACK = "127.0.0.1"
DB_FILES = "serve.sqlite3*"  # exgen.serve.storage.DB_NAME and its WAL files


def generate_out(out: Path, students: int, banks=("banks/ess.yaml", "banks/routh.yaml")) -> Path:
    """`exgen generate --format md,json` of ``banks`` for ``students`` anonymous students."""
    subprocess.run([sys.executable, "-m", "exgen.cli", "generate", *[str(ROOT / b) for b in banks],
                    "--count", str(students), "--seed", "bench-course", "--lang", "pt,en",
                    "--format", "md,json", "--out", str(out)],
                   check=True, cwd=ROOT, env=_env(), stdout=subprocess.DEVNULL)
    return out


def _env() -> dict:
    return dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p]))


def free_port() -> int:
    with socket.socket() as s:
        s.bind((LOOPBACK, 0))
        return s.getsockname()[1]


def start_server(out: Path, port: int, token: str = "bench-token", rate_limit: bool = False,
                 extra: tuple = ()):
    """`exgen serve OUT` in a process of its own (a new session: its grading workers die with
    it); returns once it answers."""
    import httpx

    args = [sys.executable, "-m", "exgen.cli", "serve", str(out), "--host", LOOPBACK,
            "--port", str(port), "--token", token]
    if not rate_limit:
        args.append("--no-rate-limit")
    args += list(extra)
    proc = subprocess.Popen(args, cwd=ROOT, env=_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"exgen serve exited: {proc.stderr.read().decode()[-2000:]}")
        try:
            httpx.get(f"http://{LOOPBACK}:{port}/login", timeout=1.0)
            return proc
        except httpx.TransportError:
            time.sleep(0.1)
    stop_server(proc)
    raise RuntimeError("exgen serve did not start in 60 s")


def stop_server(proc, sig=signal.SIGTERM) -> None:
    """Signal the server's whole process group (the server and its grading workers)."""
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass
    proc.wait(timeout=30)


def answers_for(key: dict, student: str, count: int) -> list[tuple[str, str]]:
    """``count`` (question, answer) pairs of mixed kinds over the student's questions: the
    right answer as a student types it, a known mistake, a wrong number, unreadable text."""
    from grader.answers.registry import answer_type

    specs = key["students"][student]["answers"]
    out = []
    qids = sorted(specs)
    for i in range(count):
        qid = qids[i % len(qids)]
        spec = specs[qid]
        kind = i % 4
        if kind == 0:
            text = answer_type(spec["type"]).typed_text(spec, "en")
        elif kind == 1 and spec.get("mistakes") and isinstance(spec["mistakes"][0]["expected"], str):
            text = spec["mistakes"][0]["expected"]
        elif kind == 2:
            text = "12345/7"
        else:
            text = "((s+"
        out.append((qid, text))
    return out


async def student_run(client, student: str, code: str, answers, lang: str, record: list):
    """Log in, then check each answer; ``record`` gets (seconds, attempt id, student,
    question, answer, correct) per verdict received."""
    page = await client.get("/login")
    csrf = re.search(r'name="csrf" value="([^"]+)"', page.text).group(1)
    await client.post("/login", data={"csrf": csrf, "student": student, "code": code,
                                      "lang": lang})
    sheet = await client.get(f"/s/{student}")
    token = re.search(r'name="csrf-token" content="([^"]+)"', sheet.text).group(1)
    for qid, text in answers:
        start = time.perf_counter()
        response = await client.post(f"/s/{student}/api/check",
                                     json={"question": qid, "answer": text},
                                     headers={"x-csrf-token": token})
        elapsed = time.perf_counter() - start
        response.raise_for_status()
        verdict = response.json()
        record.append((elapsed, verdict["attempt"], student, qid, text, verdict["correct"]))


async def load(port: int, out: Path, students: int, concurrency: int, checks: int,
               record: list, deadline: float = 300.0, stop_on_error: bool = True) -> float:
    """Every student's run, ``concurrency`` at a time; the wall time in seconds. With
    ``stop_on_error=False`` a run that fails (the server killed under it) just ends."""
    import httpx

    from exgen.model.access import access_code

    key = json.loads((out / "key.json").read_text(encoding="utf-8"))
    secret = json.loads((out / "access.json").read_text(encoding="utf-8"))["secret"]
    ids = sorted(key["students"])[:students]
    gate = asyncio.Semaphore(concurrency)
    # one TLS context for every client: httpx loads the CA bundle for each new client (30 ms
    # of CPU that blocks the client's event loop), even one that only speaks plain HTTP
    tls = ssl.create_default_context()

    async def one(i: int, sid: str):
        async with gate, httpx.AsyncClient(base_url=f"http://{LOOPBACK}:{port}",
                                           timeout=30.0, verify=tls) as client:
            await student_run(client, sid, access_code(secret, sid),
                              answers_for(key, sid, checks), ("pt", "en")[i % 2], record)

    start = time.perf_counter()
    await asyncio.wait_for(asyncio.gather(*(one(i, sid) for i, sid in enumerate(ids)),
                                          return_exceptions=not stop_on_error), deadline)
    return time.perf_counter() - start


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def server_cpu(proc) -> float:
    """CPU seconds used so far by the server's process group (the server, its grading and
    sheet workers), read from /proc."""
    total = 0.0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == proc.pid:  # the process group: the server started a session
            total += (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    return total


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=200)
    parser.add_argument("--concurrency", type=int, default=50)
    parser.add_argument("--checks", type=int, default=10)
    parser.add_argument("--processes", type=int, default=1, help="exgen serve --processes")
    parser.add_argument("--workers", type=int, default=2, help="exgen serve --workers")
    parser.add_argument("--out", help="an OUT folder that `exgen generate` wrote, copied for the "
                        "run (default: one generated in a temporary folder)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="exgen-bench-serve-") as tmp:
        out = Path(tmp) / "out"
        if args.out:  # a copy: each run starts from an empty database
            shutil.copytree(args.out, out, ignore=shutil.ignore_patterns(DB_FILES))
        else:
            generate_out(out, args.students)
        port = free_port()
        proc = start_server(out, port, extra=("--processes", str(args.processes),
                                              "--workers", str(args.workers)))
        load_before = os.getloadavg()[0]
        record: list = []
        client_before, server_before = time.process_time(), server_cpu(proc)
        try:
            wall = asyncio.run(load(port, out, args.students, args.concurrency, args.checks,
                                    record))
            client, served = time.process_time() - client_before, server_cpu(proc) - server_before
        finally:
            stop_server(proc)
        times = [row[0] for row in record]
        print(f"{len(times)} checks by {args.students} students, {args.concurrency} at a time, "
              f"{args.processes} server process(es) x {args.workers} grading workers: "
              f"p50 {percentile(times, 0.5) * 1000:.0f} ms, p99 {percentile(times, 0.99) * 1000:.0f} ms, "
              f"{len(times) / wall:.0f} checks/s ({wall:.1f} s); CPU: server {served:.1f} s, "
              f"client {client:.1f} s; {os.cpu_count()} CPUs, load average {load_before:.1f} "
              f"at the start, {os.getloadavg()[0]:.1f} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
