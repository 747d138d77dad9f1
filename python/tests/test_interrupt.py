"""Ctrl-C stops a computation, and the GIL is free while exactdq computes
(python/tests/test_interrupt.py)."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

import exactdq as dq

# takes minutes (the time budget stops it after 30 s in test_errors at 0.5 s)
SLOW = "cos(pi/9)*sqrt(2+cos(pi/14))*sqrt(3+cos(pi/11))"


@pytest.mark.skipif(os.name != "posix", reason="sends SIGINT")
def test_ctrl_c_raises_keyboard_interrupt_quickly() -> None:
    sent = []

    def interrupt() -> None:
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    # Python's own Ctrl-C handler, which raises KeyboardInterrupt: a process started in the
    # background by a shell (as CI may start this one) inherits SIGINT ignored, and Python then
    # installs no handler
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.5, interrupt)
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            dq.eval(SLOW, limits=dq.Limits(time=60))
        stopped = time.perf_counter()
    finally:
        timer.join()
        signal.signal(signal.SIGINT, previous)
    assert sent, "the timer did not fire"
    # stopped within a fraction of a second of the signal, not at the 60 s budget
    assert stopped - sent[0] < 2.0, f"took {stopped - sent[0]:.2f} s after Ctrl-C"
    assert stopped - start < 10
    # measured, for the record: printed with -s
    print(f"KeyboardInterrupt {1000 * (stopped - sent[0]):.0f} ms after SIGINT")
    # and exactdq works again afterwards
    assert dq.eval("1 + 1") == 2


def test_the_gil_is_released_while_computing() -> None:
    ticks = 0
    done = threading.Event()

    def count() -> None:
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        with pytest.raises(dq.LimitError):
            dq.eval(SLOW, limits=dq.Limits(time=1))
    finally:
        done.set()
        counter.join()
    # a thread holding the GIL for the whole second would leave the counter near 0
    assert ticks > 100, ticks


def test_threads_compute_at_once() -> None:
    results: list[str] = []

    def work() -> None:
        results.append(dq.eval("cos(2*pi/17)").plain())

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == ["cos(2*pi/17)"] * 4
