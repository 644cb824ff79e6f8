"""Producing the items of an iterator on a second thread, so that their consumer works meanwhile.

A time-domain run is a producer (the compiled integrator, which releases the GIL: its kernels
are `nogil`) and a consumer (sensor channels, element loads in marker axes, gzip and HDF5 in
the writer) that together load one core; on a second thread the integrator steps on while
the writer compresses the previous chunk, and the run takes the longer of the two instead of
their sum.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Iterable, Iterator
from typing import TypeVar

T = TypeVar("T")

_DONE = object()


class _Failed:
    def __init__(self, error: BaseException) -> None:
        self.error = error


def produced_in_background(items: Iterable[T], depth: int = 4,
                           check: Callable[[], None] = lambda: None) -> Iterator[T]:
    """The items of `items`, produced on a daemon thread up to `depth` ahead of the consumer.

    An exception of the producer is raised here, at the item where it happened (the items
    before it are delivered first). `check` is called at every item and every 0.1 s while
    waiting for one; what it raises ends the iteration (`Interrupt.check` for Ctrl-C). When the
    consumer stops early (an exception of its own, Ctrl-C, or `close()`), the producer stops
    after its current item."""
    buffer: queue.Queue = queue.Queue(maxsize=depth)
    stop = threading.Event()

    def put(item: object) -> bool:
        while not stop.is_set():
            try:
                buffer.put(item, timeout=0.1)
                return True
            except queue.Full:
                continue
        return False

    def produce() -> None:
        try:
            for item in items:
                if not put(item):
                    return
        except BaseException as exc:  # noqa: BLE001 - handed to the consumer, raised there
            put(_Failed(exc))
            return
        put(_DONE)

    worker = threading.Thread(target=produce, name="producer", daemon=True)
    worker.start()
    try:
        while True:
            check()
            try:
                item = buffer.get(timeout=0.1)  # a timeout keeps Ctrl-C responsive in the consumer
            except queue.Empty:
                continue
            if item is _DONE:
                return
            if isinstance(item, _Failed):
                raise item.error
            yield item
    finally:
        stop.set()
        worker.join()
