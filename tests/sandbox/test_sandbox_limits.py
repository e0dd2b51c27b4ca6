"""Which limits a program gets (keywords over the config) and which pool bounds how many run at once."""

from __future__ import annotations

import contextvars
import threading
import time

import pytest

from csp import sandbox
from csp.sandbox import SandboxConfig, SlotPool, bounded_by, current_pool

# The program reports the CPU-time limit it runs under: its supervisor kills it at the limit, and
# RLIMIT_CPU, the kernel's backstop, is one second above it.
PROBE = "import resource; print(resource.getrlimit(resource.RLIMIT_CPU)[0] - 1)"


def test_the_config_gives_the_limits_when_no_keyword_does():
    assert sandbox.run(PROBE, config=SandboxConfig(timeout_s=5, cpu_s=3)).stdout.strip() == "3"


def test_a_keyword_takes_precedence_over_the_config():
    assert sandbox.run(PROBE, cpu_s=2, config=SandboxConfig(timeout_s=5, cpu_s=3)).stdout.strip() == "2"


def test_the_configs_memory_limit_holds_and_a_keyword_overrides_it():
    """`memory_mb` of the config is the program's (it used to be replaced by the keyword's default)."""
    big = "data = b'x' * (300 << 20); print(len(data) >> 20)"
    small = SandboxConfig(timeout_s=20, memory_mb=64)
    assert not sandbox.run(big, config=small).ok
    assert sandbox.run(big, memory_mb=1024, config=small).stdout == "300\n"


def test_without_a_config_the_defaults_hold():
    # SandboxConfig's defaults: CPU time is the 50 s timeout plus one.
    assert sandbox.run(PROBE).stdout.strip() == "51"


def test_an_invalid_keyword_is_refused_like_an_invalid_config():
    with pytest.raises(ValueError):
        sandbox.run("print(1)", memory_mb=0)


def test_a_pool_holds_below_one_slot_nowhere():
    with pytest.raises(ValueError):
        SlotPool(0)
    with pytest.raises(ValueError):
        SlotPool(2).resize(0)


def test_bounded_by_sets_the_pool_for_this_context_only():
    process_pool = current_pool()
    own = SlotPool(1)
    seen_elsewhere: list[SlotPool] = []
    with bounded_by(own):
        assert current_pool() is own
        copied = contextvars.copy_context()
        plain = threading.Thread(target=lambda: seen_elsewhere.append(current_pool()))
        plain.start()
        plain.join()
        assert copied.run(current_pool) is own  # a thread started with the copied context keeps it
    assert seen_elsewhere == [process_pool]  # a thread with a fresh context sees the process's pool
    assert current_pool() is process_pool


def test_programs_run_inside_bounded_by_take_their_slots_from_that_pool():
    """Two programs under a pool of one run one after the other, whatever the process's bound."""
    program = "import time; print(time.time()); time.sleep(0.4); print(time.time())"
    spans: list[tuple[float, float]] = []

    def one() -> None:
        start, end = map(float, sandbox.run(program, timeout_s=10).stdout.split())
        spans.append((start, end))

    with bounded_by(SlotPool(1)):
        threads = [threading.Thread(target=contextvars.copy_context().run, args=(one,)) for _ in range(2)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    assert sandbox.concurrency() >= 1  # the process's bound is untouched
    first, second = sorted(spans)
    assert second[0] >= first[1], spans


def test_a_pool_bounds_the_programs_of_its_owner_alone():
    """A program outside the owner's context is not held up by the owner's full pool."""
    own = SlotPool(1)
    released = threading.Event()

    def hold() -> None:
        with own.slot():
            released.wait(10)

    holder = threading.Thread(target=hold)
    holder.start()
    try:
        time.sleep(0.05)
        assert sandbox.run("print(1)", timeout_s=10).stdout == "1\n"  # the process's pool serves it
    finally:
        released.set()
        holder.join()
