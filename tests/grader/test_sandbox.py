"""grader.sandbox: deadlines that stop C calls, memory limits, a pool that survives, no zombies."""

import os
import resource
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from grader import sandbox
from grader.sandbox import Pool, TaskError, Timeout, WorkerError, run_bounded


# module-level task functions: a persistent worker receives them by reference

def square(x):
    return x * x


def busy_loop(_=None):
    while True:
        pass


def big_power(_=None):
    # one C call (long_pow) that runs for minutes: no signal handler can run inside it
    return pow(3, 10**8).bit_length()


def blow_memory(_=None):
    return len(bytearray(4 * 1024**3))


def segfault(_=None):
    os.kill(os.getpid(), signal.SIGSEGV)
    time.sleep(5)


def fail(x):
    raise ValueError(f"bad item {x}")


def sleepy(x):
    time.sleep(x)
    return x


def pid(_=None):
    return os.getpid()


def limits(_=None):
    return resource.getrlimit(resource.RLIMIT_AS), resource.getrlimit(resource.RLIMIT_CPU)


def nested(x):
    return run_bounded(square, x, timeout=1.0), sandbox._IN_WORKER


def mixed(x):
    if x == "loop":
        return busy_loop()
    if x == "pow":
        return big_power()
    if x == "mem":
        return blow_memory()
    if x == "segv":
        return segfault()
    if x == "raise":
        return fail(x)
    return x


def state_of(process_id):
    """The state letter of a process from /proc, or None when it no longer exists."""
    try:
        with open(f"/proc/{process_id}/stat") as fh:
            text = fh.read()
    except OSError:
        return None
    return text.rsplit(")", 1)[1].split()[0]


def zombie_children():
    me = os.getpid()
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] == "Z" and int(fields[1]) == me:
            found.append(int(entry))
    return found


@pytest.fixture
def pool():
    with Pool(workers=2, timeout=0.5, memory_mb=256) as p:
        yield p


def test_map_keeps_order(pool):
    assert pool.map(square, range(50)) == [x * x for x in range(50)]
    # later items finish first; the result order is still the item order
    assert pool.map(sleepy, [0.2, 0.1, 0.0, 0.05]) == [0.2, 0.1, 0.0, 0.05]


def test_busy_python_loop_times_out(pool):
    start = time.monotonic()
    with pytest.raises(Timeout):
        pool.run(busy_loop, timeout=0.3)
    assert time.monotonic() - start < 2.0
    assert pool.run(square, 4) == 16


def test_long_c_call_is_stopped_at_the_deadline(pool):
    # signal.alarm would not fire until long_pow returned (minutes); a killed process stops
    start = time.monotonic()
    with pytest.raises(Timeout):
        pool.run(big_power, timeout=0.4)
    assert time.monotonic() - start < 2.0


def test_memory_blowup_is_a_worker_error_and_the_pool_goes_on(pool):
    with pytest.raises(WorkerError, match="memory"):
        pool.run(blow_memory)
    assert pool.map(square, [1, 2, 3]) == [1, 4, 9]


def test_crash_is_a_worker_error(pool):
    with pytest.raises(WorkerError, match="SIGSEGV"):
        pool.run(segfault)
    assert pool.run(square, 5) == 25


def test_task_exception_is_reraised_with_its_traceback(pool):
    with pytest.raises(ValueError, match="bad item 7") as info:
        pool.run(fail, 7)
    assert "fail" in info.value.remote_traceback
    assert pool.run(square, 2) == 4


def test_map_returns_each_outcome_in_place(pool):
    items = [1, "loop", 2, "mem", 3, "segv", 4, "raise", "pow", 5]
    out = pool.map(mixed, items, timeout=0.4, errors="return")
    assert [out[i] for i in (0, 2, 4, 6, 9)] == [1, 2, 3, 4, 5]
    assert isinstance(out[1], Timeout)
    assert isinstance(out[3], WorkerError)
    assert isinstance(out[5], WorkerError)
    assert isinstance(out[7], ValueError)
    assert isinstance(out[8], Timeout)
    with pytest.raises(Timeout):  # errors="raise": the first failure in item order
        pool.map(mixed, [1, "loop", "raise"], timeout=0.3)


def test_unpicklable_argument_is_reported_not_fatal(pool):
    out = pool.map(square, [2, lambda: 1, 3], errors="return")
    assert out[0] == 4 and out[2] == 9
    assert isinstance(out[1], TaskError)


def test_workers_are_persistent_and_replaced_after_a_kill(pool):
    before = set(pool.pids())
    assert set(pool.map(pid, range(20))) <= before
    with pytest.raises(Timeout):
        pool.run(busy_loop, timeout=0.2)
    after = set(pool.pids())
    assert len(after) == 2 and after != before
    assert pool.restarts == 1


def test_limits_are_set_in_the_worker(pool):
    (as_soft, _as_hard), (cpu_soft, _cpu_hard) = pool.run(limits)
    assert as_soft != resource.RLIM_INFINITY
    assert cpu_soft != resource.RLIM_INFINITY
    assert resource.getrlimit(resource.RLIMIT_AS) != (as_soft, _as_hard)  # parent untouched


def test_no_zombies_after_kills_crashes_and_close():
    p = Pool(workers=2, timeout=0.3, memory_mb=256)
    seen = set(p.pids())
    p.map(mixed, ["loop", "segv", "mem", 1], errors="return")
    seen |= set(p.pids())
    assert zombie_children() == []
    p.close()
    p.close()  # idempotent
    assert zombie_children() == []
    assert all(state_of(x) is None for x in seen)
    with pytest.raises(ValueError):
        p.run(square, 1)


def test_workers_exit_when_the_parent_is_killed(tmp_path):
    script = textwrap.dedent("""
        import sys, time
        from grader.sandbox import Pool
        p = Pool(workers=2, timeout=1.0, memory_mb=128)
        print(*p.pids(), flush=True)
        time.sleep(60)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        workers = [int(x) for x in proc.stdout.readline().split()]
        assert len(workers) == 2
    finally:
        proc.kill()
        proc.wait()
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and any(state_of(w) not in (None, "Z") for w in workers):
        time.sleep(0.05)
    assert all(state_of(w) in (None, "Z") for w in workers)


def test_run_bounded_reuses_a_warm_worker_and_survives_timeouts():
    first = run_bounded(pid, timeout=1.0)
    assert first != os.getpid()
    assert run_bounded(pid, timeout=1.0) == first
    with pytest.raises(Timeout):
        run_bounded(big_power, timeout=0.3)
    again = run_bounded(pid, timeout=1.0)
    assert again not in (first, os.getpid())
    assert run_bounded(square, 9, timeout=1.0) == 81


def test_run_bounded_runs_a_closure_in_a_one_shot_process():
    base = 10
    assert run_bounded(lambda x: x + base, 5, timeout=1.0) == 15
    with pytest.raises(Timeout):
        run_bounded(lambda: pow(3, 10**8), timeout=0.3)
    assert zombie_children() == []


def test_nested_run_bounded_runs_inline_in_the_worker():
    assert run_bounded(nested, 6, timeout=1.0) == (36, True)


def test_bad_arguments():
    with pytest.raises(ValueError):
        Pool(workers=0)
    with pytest.raises(ValueError):
        run_bounded(square, 1, timeout=0)


def test_a_forked_child_gets_its_own_default_pool():
    parent_worker = run_bounded(pid, timeout=1.0)
    read_end, write_end = os.pipe()
    child = os.fork()
    if child == 0:  # pragma: no cover - runs in the child
        code = 1
        try:
            mine = run_bounded(pid, timeout=2.0)
            code = 0 if mine not in (parent_worker, os.getpid()) else 3
            os.write(write_end, str(mine).encode())
            sandbox.shutdown_default_pools()
        finally:
            os._exit(code)
    os.close(write_end)
    _, status = os.waitpid(child, 0)
    child_worker = int(os.read(read_end, 32) or 0)
    os.close(read_end)
    assert os.waitstatus_to_exitcode(status) == 0
    assert child_worker not in (0, parent_worker)
    assert run_bounded(pid, timeout=1.0) == parent_worker  # the parent's pool is untouched


def test_a_crash_leaves_no_core_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with Pool(workers=1, timeout=1.0) as p:
        with pytest.raises(WorkerError):
            p.run(segfault)
    assert list(tmp_path.iterdir()) == []
