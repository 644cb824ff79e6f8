"""Ctrl-C seen at safe points of a run instead of wherever the interpreter happens to be.

Python's own SIGINT handler raises KeyboardInterrupt at the next bytecode the main thread
runs. During a run that may be inside an object's `__del__` or a library callback, where the
exception is printed as "ignored" and lost: the run would go on to its end and exit 0. While
`interrupt_checked()` is active, SIGINT only sets a flag, and `check()` raises
KeyboardInterrupt where the caller asks for it (between result chunks, and while waiting for
one), so that every Ctrl-C ends the run as interrupted.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager


class Interrupt:
    """The flag set by SIGINT; `check()` raises KeyboardInterrupt once it is set."""

    def __init__(self) -> None:
        self.requested = threading.Event()

    def check(self) -> None:
        if self.requested.is_set():
            raise KeyboardInterrupt


@contextmanager
def interrupt_checked() -> Iterator[Interrupt]:
    """An `Interrupt` whose flag SIGINT sets while the block runs (Python's handler is restored after).

    Outside the main thread, or where SIGINT is ignored or handled by someone else (an embedding
    program), the handler is left alone and `check()` never raises."""
    interrupt = Interrupt()
    if threading.current_thread() is not threading.main_thread() \
            or signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        yield interrupt
        return
    previous = signal.signal(signal.SIGINT, lambda number, frame: interrupt.requested.set())
    try:
        yield interrupt
    finally:
        signal.signal(signal.SIGINT, previous)
