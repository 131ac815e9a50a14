"""Bounded execution: worker processes with a wall-clock deadline and a memory limit.

Why processes: ``signal.alarm`` and thread timeouts cannot interrupt a long C call (a big-integer
power, a gmpy2 multiplication); only killing the process that runs it stops it. So everything
that may run long runs in a forked worker:

- each worker has ``RLIMIT_AS`` (address space: its size at start plus ``memory_mb``) and a CPU
  rlimit re-armed before every task (a backstop if the parent is itself stuck);
- a worker that overruns the deadline is killed with SIGKILL, reaped and replaced; the task
  gets :class:`Timeout`;
- a worker that dies (MemoryError, a segfault, a signal) gives :class:`WorkerError`, is
  replaced, and the pool goes on;
- workers are persistent and forked from the parent, so a task pays neither process start nor
  the SymPy import: it pays one pickle round trip through a pipe (about 0.1 ms; the figures are
  in ``bench/README.md``).

Public API::

    run_bounded(func, *args, timeout=2.0, memory_mb=512, **kwargs)   # one call, warm default pool
    with Pool(workers=2, timeout=2.0, memory_mb=512) as pool:
        results = pool.map(func, items)                # order kept
        outcomes = pool.map(func, items, errors="return")   # exceptions in place of results

``func`` must be picklable by reference (a module-level function) to run in a persistent
worker; ``run_bounded`` falls back to a one-shot forked process for a lambda or closure (it is
inherited through ``fork``, never pickled).

An exception raised by ``func`` is re-raised in the caller (its worker-side traceback text is
in ``exc.remote_traceback``); a ``MemoryError`` counts as the worker dying (WorkerError) and the
worker is recycled, since its heap is suspect afterwards.

Linux (fork start method) is the supported platform.
"""

from __future__ import annotations

import atexit
import collections
import faulthandler
import gc
import importlib
import math
import multiprocessing
import os
import pickle
import resource
import signal
import threading
import time
import traceback
import weakref
from multiprocessing.connection import wait as _wait_connections

__all__ = ["SandboxError", "Timeout", "WorkerError", "TaskError", "Pool", "run_bounded",
           "default_pool", "shutdown_default_pools"]

_CTX = multiprocessing.get_context("fork")
_MB = 1024 * 1024

# True inside a worker: nested run_bounded calls run inline (the outer bound already applies).
_IN_WORKER = False
# Parent-side ends of every worker pipe created in this process; a new worker closes its copies
# so that each worker sees EOF (and exits) when the parent goes away.
_PARENT_ENDS: "weakref.WeakSet" = weakref.WeakSet()


class SandboxError(Exception):
    """Base class of the errors the sandbox itself reports."""


class Timeout(SandboxError, TimeoutError):
    """The task overran its deadline; its worker was killed and replaced."""


class WorkerError(SandboxError):
    """The worker died while running the task (out of memory, a crash, a signal)."""


class TaskError(SandboxError):
    """The task failed in a way that cannot be re-raised as is (unpicklable exception or result)."""

    def __init__(self, message: str, remote_traceback: str = ""):
        super().__init__(message)
        self.remote_traceback = remote_traceback


# --------------------------------------------------------------------------------------------
# worker side


def _vm_size_bytes() -> int | None:
    try:
        with open("/proc/self/status", "rb") as fh:
            for line in fh:
                if line.startswith(b"VmSize:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        return None
    return None


def _limit_memory(memory_mb: int) -> None:
    base = _vm_size_bytes() or 0
    limit = base + int(memory_mb) * _MB
    _soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    try:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ValueError, OSError):  # pragma: no cover - platform without RLIMIT_AS
        pass


def _arm_cpu_limit(timeout: float) -> None:
    """Allow this task about ``timeout`` seconds of CPU (plus slack) on top of what was used."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    used = usage.ru_utime + usage.ru_stime
    soft = int(math.ceil(used + timeout)) + 2
    _old_soft, hard = resource.getrlimit(resource.RLIMIT_CPU)
    if hard != resource.RLIM_INFINITY:
        soft = min(soft, hard)
    try:
        resource.setrlimit(resource.RLIMIT_CPU, (soft, hard))
    except (ValueError, OSError):  # pragma: no cover
        pass


def _enter_worker(memory_mb: int) -> None:
    global _IN_WORKER
    _IN_WORKER = True
    _DEFAULT_POOLS.clear()  # the parent's pools are not ours to use
    for end in list(_PARENT_ENDS):
        try:
            end.close()
        except OSError:
            pass
    try:  # a crash (or SIGXCPU) must not leave a core file in the user's directory
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    except (ValueError, OSError):  # pragma: no cover
        pass
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's business
    faulthandler.disable()  # a crash is reported to the parent as WorkerError, not dumped
    _limit_memory(memory_mb)


def _call(func, args, kwargs):
    """Run one task; return the message to send back."""
    try:
        return ("ok", func(*args, **kwargs))
    except MemoryError:
        return ("memory", "MemoryError")
    except BaseException as exc:  # noqa: BLE001 - reported to the caller, never swallowed
        return ("exc", exc, traceback.format_exc())


def _send_reply(conn, reply) -> None:
    try:
        conn.send(reply)
    except MemoryError:
        conn.send(("memory", "MemoryError while sending the result"))
    except Exception as exc:  # unpicklable result or exception
        if reply[0] == "exc":
            text = f"{type(reply[1]).__name__}: {reply[1]}"
            conn.send(("exc", TaskError(f"task raised an unpicklable exception: {text}",
                                        reply[2]), reply[2]))
        else:
            conn.send(("exc", TaskError(f"task result could not be sent back: {exc!r}"), ""))


def _worker_main(conn, parent_end, memory_mb: int) -> None:
    _enter_worker(memory_mb)
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            break
        except Exception as exc:  # a task that does not unpickle here
            _send_reply(conn, ("exc", TaskError(f"task could not be received: {exc!r}"), ""))
            continue
        if message is None:
            break
        func, args, kwargs, timeout = message
        _arm_cpu_limit(timeout)
        reply = _call(func, args, kwargs)
        del message, func, args, kwargs
        try:
            _send_reply(conn, reply)
        except (OSError, EOFError):
            break
        if reply[0] == "memory":
            break  # recycle: the heap of a worker that ran out of memory is suspect
    try:
        conn.close()
    except OSError:
        pass


def _oneshot_main(conn, parent_end, memory_mb: int, func, args, kwargs, timeout) -> None:
    _enter_worker(memory_mb)
    _arm_cpu_limit(timeout)
    reply = _call(func, args, kwargs)
    try:
        _send_reply(conn, reply)
    except (OSError, EOFError):
        pass


# --------------------------------------------------------------------------------------------
# parent side


def _describe_exit(proc) -> str:
    code = proc.exitcode
    if code is None:
        return "worker died"
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        if -code == signal.SIGXCPU:
            return f"worker killed by {name} (CPU limit)"
        return f"worker killed by {name}"
    return f"worker exited with code {code}"


def _raise_outcome(outcome):
    kind = outcome[0]
    if kind == "ok":
        return outcome[1]
    raise outcome[1]


class _Worker:
    """One forked process and the parent's end of its pipe."""

    def __init__(self, memory_mb: int):
        self.memory_mb = memory_mb
        self.proc = None
        self.conn = None
        self.owner = os.getpid()

    @property
    def alive(self) -> bool:
        return self.proc is not None

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    def start(self) -> None:
        parent_end, child_end = _CTX.Pipe(duplex=True)
        _PARENT_ENDS.add(parent_end)
        proc = _CTX.Process(target=_worker_main, args=(child_end, parent_end, self.memory_mb),
                            name="grader-sandbox", daemon=True)
        # objects inherited from the parent go to the child's permanent GC generation: a full
        # collection in the worker then does not touch (and copy-on-write) the whole inherited
        # heap; about 40% fewer page faults over a worker's first 1,500 answers
        frozen_here = gc.get_freeze_count() == 0
        if frozen_here:
            gc.freeze()
        try:
            proc.start()
        finally:
            if frozen_here:
                gc.unfreeze()
            child_end.close()
        self.proc, self.conn = proc, parent_end

    def kill(self) -> None:
        """SIGKILL the process, reap it, close the pipe."""
        proc, conn = self.proc, self.conn
        self.proc = self.conn = None
        if os.getpid() != self.owner:  # a forked copy of this object: not our process to kill
            return
        if proc is not None:
            try:
                proc.kill()
            except (OSError, AttributeError):
                pass
            proc.join()
            try:
                proc.close()
            except ValueError:
                pass
        if conn is not None:
            _PARENT_ENDS.discard(conn)
            conn.close()

    def reaped(self) -> str:
        """The process died on its own: reap it, describe how it died."""
        proc = self.proc
        if proc is not None and os.getpid() == self.owner:
            proc.join(5.0)
            if proc.exitcode is None:  # pipe closed but process still there: make sure
                proc.kill()
                proc.join()
        text = _describe_exit(proc) if proc is not None else "worker died"
        self.kill()
        return text

    def stop(self, deadline: float) -> None:
        """Polite shutdown (sentinel, then SIGKILL after ``deadline``)."""
        if self.proc is None or os.getpid() != self.owner:
            return
        try:
            self.conn.send(None)
        except (OSError, ValueError):
            pass
        self.proc.join(max(0.0, deadline - time.monotonic()))
        self.kill()


def _shutdown_workers(workers: list, owner: int, grace: float = 1.0) -> None:
    if os.getpid() != owner:  # finalizer of a copy inherited by a forked worker: not ours
        return
    deadline = time.monotonic() + grace
    for worker in workers:
        if worker.alive:
            try:
                worker.conn.send(None)
            except (OSError, ValueError):
                pass
    for worker in workers:
        worker.stop(deadline)


class Pool:
    """Persistent forked workers, each bounded in wall time (per task) and memory.

    ``Pool(workers, timeout, memory_mb, preload=())``; ``timeout`` is the default per-task
    deadline in seconds (wall clock from the moment the task is handed to a worker);
    ``memory_mb`` is the address space a worker may take beyond its size when forked;
    ``preload`` names modules imported in this process before forking, so that no worker (nor
    a replacement) pays their import inside a task's deadline. Use as a context
    manager, or call :meth:`close`; an unclosed pool is shut down when garbage-collected or at
    interpreter exit. Calls from several threads are serialized.
    """

    def __init__(self, workers: int = 2, timeout: float = 2.0, memory_mb: int = 512,
                 preload: tuple = ()):
        if int(workers) < 1:
            raise ValueError("Pool needs at least one worker")
        if not timeout or timeout <= 0:
            raise ValueError("timeout must be positive")
        if int(memory_mb) < 16:
            raise ValueError("memory_mb must be at least 16")
        self.timeout = float(timeout)
        self.memory_mb = int(memory_mb)
        for module in preload:  # imported here, so that every fork (replacements too) is warm
            try:
                importlib.import_module(module)
            except ImportError:
                pass
        self._lock = threading.Lock()
        self._closed = False
        self._owner = os.getpid()
        self._workers = [_Worker(self.memory_mb) for _ in range(int(workers))]
        self._finalizer = weakref.finalize(self, _shutdown_workers, self._workers, os.getpid())
        self.restarts = 0  # workers replaced after a timeout or a death
        try:
            for worker in self._workers:
                worker.start()
        except BaseException:
            self._finalizer()
            raise

    # -- public ------------------------------------------------------------------------------

    @property
    def workers(self) -> int:
        return len(self._workers)

    def pids(self) -> list[int]:
        """Process ids of the live workers (for tests and diagnostics)."""
        return [w.pid for w in self._workers if w.alive]

    def run(self, func, *args, timeout: float | None = None, **kwargs):
        """Run ``func(*args, **kwargs)`` in a worker; return its result or raise."""
        (outcome,) = self._execute([(func, args, kwargs)], timeout)
        return _raise_outcome(outcome)

    def map(self, func, items, *, timeout: float | None = None, errors: str = "raise") -> list:
        """``[func(item) for item in items]`` across the workers, in the order of ``items``.

        ``errors="raise"`` raises the first failure (in item order) once every task is done;
        ``errors="return"`` puts the exception (Timeout, WorkerError, or what ``func`` raised)
        in the list in place of the result.
        """
        if errors not in ("raise", "return"):
            raise ValueError("errors must be 'raise' or 'return'")
        outcomes = self._execute([(func, (item,), {}) for item in items], timeout)
        if errors == "return":
            return [o[1] for o in outcomes]
        return [_raise_outcome(o) for o in outcomes]

    def close(self) -> None:
        """Stop every worker (sentinel, then SIGKILL) and reap them. Idempotent."""
        with self._lock:
            self._closed = True
            self._finalizer()

    def __enter__(self) -> "Pool":
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    # -- dispatch ------------------------------------------------------------------------------

    def _execute(self, tasks: list, timeout: float | None) -> list:
        limit = self.timeout if timeout is None else float(timeout)
        if limit <= 0:
            raise ValueError("timeout must be positive")
        if os.getpid() != self._owner:
            raise RuntimeError("a Pool cannot be used from a forked child of its owner")
        with self._lock:
            if self._closed:
                raise ValueError("Pool is closed")
            return self._dispatch(tasks, limit)

    def _replace(self, worker: _Worker) -> None:
        self.restarts += 1
        worker.start()

    def _dispatch(self, tasks: list, limit: float) -> list:
        results: list = [None] * len(tasks)
        pending = collections.deque(range(len(tasks)))
        idle = list(reversed(self._workers))
        busy: dict = {}  # conn -> (worker, index, deadline)
        try:
            while pending or busy:
                while pending and idle:
                    worker = idle.pop()
                    index = pending.popleft()
                    func, args, kwargs = tasks[index]
                    if not self._send(worker, (func, args, kwargs, limit), results, index):
                        idle.append(worker)
                        continue
                    busy[worker.conn] = (worker, index, time.monotonic() + limit)
                if not busy:
                    continue
                wait_for = max(0.0, min(d for _w, _i, d in busy.values()) - time.monotonic())
                ready = _wait_connections(list(busy), timeout=wait_for)
                for conn in ready:
                    worker, index, _deadline = busy.pop(conn)
                    results[index] = self._receive(worker)
                    idle.append(worker)
                now = time.monotonic()
                for conn in [c for c, (_w, _i, d) in busy.items() if d <= now]:
                    worker, index, _deadline = busy.pop(conn)
                    worker.kill()
                    results[index] = ("exc", Timeout(
                        f"task exceeded its {limit:g} s deadline; worker killed"))
                    self._replace(worker)
                    idle.append(worker)
        except BaseException:
            # interrupted (Ctrl-C, an error of ours): results still in flight would be read as
            # answers to the next task, so those workers go; they are replaced on next use
            for worker, _index, _deadline in busy.values():
                worker.kill()
            raise
        return results

    def _send(self, worker: _Worker, message, results: list, index: int) -> bool:
        for attempt in (0, 1):
            if not worker.alive:
                self._replace(worker)
            try:
                worker.conn.send(message)
                return True
            except (pickle.PicklingError, AttributeError, TypeError) as exc:
                results[index] = ("exc", TaskError(
                    f"task cannot be sent to a worker (not picklable): {exc}"))
                return False
            except (OSError, ValueError):  # the worker died while idle
                worker.reaped()
                if attempt:
                    results[index] = ("exc", WorkerError("could not start a working worker"))
                    return False
        return False  # pragma: no cover

    def _receive(self, worker: _Worker):
        try:
            message = worker.conn.recv()
        except (EOFError, OSError):
            text = worker.reaped()
            self._replace(worker)
            return ("exc", WorkerError(text))
        except Exception as exc:  # the reply arrived whole but does not unpickle
            return ("exc", TaskError(f"task result could not be read: {exc!r}"))
        kind = message[0]
        if kind == "ok":
            return message
        if kind == "memory":
            worker.reaped()
            self._replace(worker)
            return ("exc", WorkerError(f"worker ran out of memory ({self.memory_mb} MB limit)"))
        exc, remote_tb = message[1], message[2]
        try:
            exc.remote_traceback = remote_tb
        except (AttributeError, TypeError):
            pass
        return ("exc", exc)


# --------------------------------------------------------------------------------------------
# module-level default pool


# what grader.check runs in a worker: importing it (and SymPy) once in the caller keeps every
# worker warm, including one that replaces a worker killed at a deadline
DEFAULT_PRELOAD = ("grader.answers",)
_DEFAULT_POOLS: dict = {}
_DEFAULT_LOCK = threading.Lock()


def default_pool(memory_mb: int = 512) -> Pool:
    """The lazily created one-worker pool ``run_bounded`` uses (one per memory limit).

    Creating it imports ``DEFAULT_PRELOAD`` (grader.answers, hence SymPy) in this process."""
    with _DEFAULT_LOCK:
        pool = _DEFAULT_POOLS.get(memory_mb)
        if pool is None or pool._closed:
            pool = Pool(workers=1, timeout=2.0, memory_mb=memory_mb, preload=DEFAULT_PRELOAD)
            _DEFAULT_POOLS[memory_mb] = pool
        return pool


def shutdown_default_pools() -> None:
    """Stop the default pools' workers (registered with atexit; safe to call any time)."""
    with _DEFAULT_LOCK:
        pools = list(_DEFAULT_POOLS.values())
        _DEFAULT_POOLS.clear()
    for pool in pools:
        pool.close()


atexit.register(shutdown_default_pools)
# a process forked by the user's code starts without the default pools (their workers are not
# its children); it creates its own on first use
os.register_at_fork(after_in_child=_DEFAULT_POOLS.clear)


def _run_oneshot(func, args, kwargs, timeout: float, memory_mb: int):
    parent_end, child_end = _CTX.Pipe(duplex=True)
    _PARENT_ENDS.add(parent_end)
    proc = _CTX.Process(target=_oneshot_main, daemon=True, name="grader-sandbox-oneshot",
                        args=(child_end, parent_end, memory_mb, func, args, kwargs, timeout))
    worker = _Worker(memory_mb)
    try:
        proc.start()
    finally:
        child_end.close()
    worker.proc, worker.conn = proc, parent_end
    try:
        if not parent_end.poll(timeout):
            worker.kill()
            raise Timeout(f"task exceeded its {timeout:g} s deadline; worker killed")
        try:
            message = parent_end.recv()
        except (EOFError, OSError):
            raise WorkerError(worker.reaped()) from None
        if message[0] == "memory":
            raise WorkerError(f"worker ran out of memory ({memory_mb} MB limit)")
        if message[0] == "exc":
            try:
                message[1].remote_traceback = message[2]
            except (AttributeError, TypeError):
                pass
            raise message[1]
        return message[1]
    finally:
        worker.kill()


def run_bounded(func, *args, timeout: float, memory_mb: int = 512, **kwargs):
    """Run ``func(*args, **kwargs)`` in a warm worker with a deadline and a memory limit.

    Returns the result; raises :class:`Timeout` past ``timeout`` seconds (the worker is killed
    and replaced), :class:`WorkerError` if the worker dies, or whatever ``func`` raised. Inside
    a worker (a nested call) it runs ``func`` inline: the outer bound applies.
    """
    if timeout is None or timeout <= 0:
        raise ValueError("timeout must be positive")
    if _IN_WORKER:
        return func(*args, **kwargs)
    try:
        pickle.dumps(func)
    except Exception:  # a lambda or closure: inherit it through fork instead
        return _run_oneshot(func, args, kwargs, float(timeout), int(memory_mb))
    pool = default_pool(int(memory_mb))
    try:
        return pool.run(func, *args, timeout=timeout, **kwargs)
    except TaskError as exc:
        if "not picklable" in str(exc):  # the arguments, not func, did not pickle
            return _run_oneshot(func, args, kwargs, float(timeout), int(memory_mb))
        raise
