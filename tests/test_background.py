"""Items produced on a second thread: order, errors at their place, an early stop of the consumer, Ctrl-C."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

from modelkit.background import produced_in_background
from modelkit.interrupt import interrupt_checked


def _counted(n: int, made: list[int]):
    """0 .. n-1, each appended to `made` when it is produced."""
    for k in range(n):
        made.append(k)
        yield k


def test_items_arrive_in_order_and_the_producer_works_ahead() -> None:
    made: list[int] = []
    got = []
    for item in produced_in_background(_counted(50, made), depth=3):
        if item == 0:
            time.sleep(0.2)  # the producer fills the buffer meanwhile, but no further than its depth
            assert 3 <= len(made) <= 5
        got.append(item)
    assert got == list(range(50))


def test_an_error_of_the_producer_is_raised_after_the_items_before_it() -> None:
    def items():
        yield 1
        yield 2
        raise RuntimeError("solver failed at t = 0.5 s")

    got = []
    with pytest.raises(RuntimeError, match="t = 0.5 s"):
        for item in produced_in_background(items()):
            got.append(item)
    assert got == [1, 2]


def test_the_producer_stops_when_the_consumer_stops() -> None:
    made: list[int] = []
    stream = produced_in_background(_counted(10_000, made), depth=2)
    assert next(stream) == 0
    stream.close()  # as a `for` loop does on an exception of its body
    count = len(made)
    time.sleep(0.3)
    assert len(made) == count < 10
    assert not any(t.name == "producer" and t.is_alive() for t in threading.enumerate())


@pytest.fixture
def python_sigint_handler():
    """Python's own SIGINT handler for the test (a background job starts with SIGINT ignored)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def test_a_ctrl_c_is_raised_by_the_check_even_while_the_consumer_waits(python_sigint_handler) -> None:
    def slow():
        for k in range(100):
            yield k
            time.sleep(1.0)  # the consumer waits for the next item when Ctrl-C comes

    got = []
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt), interrupt_checked() as interrupt:
        for item in produced_in_background(slow(), check=interrupt.check):
            got.append(item)
            threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
    assert got == [0] and time.monotonic() - started < 5
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # Python's handler is back


def test_a_ctrl_c_inside_a_finaliser_is_not_lost(python_sigint_handler) -> None:
    # Python's own handler raises KeyboardInterrupt in whatever runs next; inside __del__ it is
    # printed as "ignored" and the run would go on. With the check, the flag outlives it.
    class Finalised:
        def __del__(self) -> None:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.01)  # the handler runs here, inside __del__

    with pytest.raises(KeyboardInterrupt), interrupt_checked() as interrupt:
        Finalised()
        interrupt.check()


def test_an_ignored_sigint_stays_ignored() -> None:
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with interrupt_checked() as interrupt:
            assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
            interrupt.check()  # does not raise
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)
