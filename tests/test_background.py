"""Items produced on a second thread: order, errors at their place, an early stop of the consumer."""

from __future__ import annotations

import threading
import time

import pytest

from modelkit.background import produced_in_background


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
