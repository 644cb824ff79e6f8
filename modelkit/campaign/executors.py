"""Where the runs of a campaign execute: in this process, in a local process pool, or on Dask.

All three take RunTasks and yield RunOutcomes as runs finish. Workers of the pool and of Dask are
long-lived processes: each compiles (or loads from numba's on-disk cache) the kernels once and
reuses them for every variant it runs. A failed run does not stop the others unless `fail_fast`;
on Ctrl-C (KeyboardInterrupt) the runs not started are cancelled, and every run that finished is
already registered by its worker.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass

from modelkit.campaign.runs import RunOutcome, RunTask, execute_run
from modelkit.kit.errors import KitError


@dataclass
class Counts:
    """Progress of a campaign: runs done (complete or failed), running, failed, remaining; ETA, s."""

    total: int
    done: int = 0
    running: int = 0
    failed: int = 0
    started: float = 0.0

    @property
    def remaining(self) -> int:
        return self.total - self.done

    @property
    def eta_s(self) -> float | None:
        """Time to finish at the mean rate so far (None before the first run ends)."""
        if self.done == 0:
            return None
        return (time.perf_counter() - self.started) / self.done * self.remaining


Progress = Callable[[Counts, RunOutcome | None], None]


class InProcess:
    """Run the variants one after the other in this process (for debugging: breakpoints work)."""

    name = "in-process"

    def run(self, tasks: Sequence[RunTask], fail_fast: bool, progress: Progress) -> Iterator[RunOutcome]:
        counts = Counts(len(tasks), started=time.perf_counter())
        for task in tasks:
            counts.running = 1
            progress(counts, None)
            outcome = execute_run(task)
            _count(counts, outcome, 0)
            progress(counts, outcome)
            yield outcome
            if fail_fast and outcome.status != "complete":
                return


def _count(counts: Counts, outcome: RunOutcome, running: int) -> None:
    counts.done += 1
    counts.failed += outcome.status != "complete"
    counts.running = running


def _drive(submit: Callable[[RunTask], Future], tasks: Sequence[RunTask], workers: int, fail_fast: bool,
           progress: Progress, cancel: Callable[[list[Future]], None]) -> Iterator[RunOutcome]:
    """Keep at most `workers` runs submitted, yield each outcome as it arrives."""
    counts = Counts(len(tasks), started=time.perf_counter())
    queue = list(tasks)
    pending: set[Future] = set()
    try:
        while queue or pending:
            while queue and len(pending) < workers:
                pending.add(submit(queue.pop(0)))
            counts.running = len(pending)
            progress(counts, None)
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                outcome = future.result()
                _count(counts, outcome, len(pending))
                progress(counts, outcome)
                yield outcome
                if fail_fast and outcome.status != "complete":
                    queue.clear()
            if fail_fast and counts.failed:
                queue.clear()
    finally:
        if pending:
            cancel(list(pending))


class ProcessPool:
    """A pool of `workers` local processes started with the spawn method (as on Windows and macOS)."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = workers if workers is not None else os.cpu_count() or 1
        if self.workers < 1:
            raise KitError(f"--workers must be at least 1, not {self.workers}")
        self.name = f"process pool ({self.workers} workers)"

    def run(self, tasks: Sequence[RunTask], fail_fast: bool, progress: Progress) -> Iterator[RunOutcome]:
        pool = ProcessPoolExecutor(max_workers=min(self.workers, max(1, len(tasks))),
                                   mp_context=multiprocessing.get_context("spawn"))
        try:
            yield from _drive(lambda t: pool.submit(execute_run, t), tasks, self.workers, fail_fast, progress,
                              lambda futures: [f.cancel() for f in futures])
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


class Dask:
    """Dask distributed: a running scheduler (`tcp://host:8786`) or `local` for a LocalCluster of
    `workers` single-threaded worker processes. Workers must see the kit folder and the index
    database at the same paths (a shared file system on a cluster)."""

    def __init__(self, address: str, workers: int | None = None) -> None:
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise KitError("--dask needs Dask distributed: pip install 'modelkit[cluster]'") from None
        if workers is not None and workers < 1:
            raise KitError(f"--workers must be at least 1, not {workers}")
        self.address = address
        self.workers = workers if workers is not None else os.cpu_count() or 1
        self.name = f"Dask {'LocalCluster' if address == 'local' else address}"

    def run(self, tasks: Sequence[RunTask], fail_fast: bool, progress: Progress) -> Iterator[RunOutcome]:
        from distributed import Client, LocalCluster

        cluster = None
        if self.address == "local":
            cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        else:
            try:
                client = Client(self.address, timeout=10)
            except (OSError, TimeoutError, ValueError) as exc:  # ValueError: not a scheduler address
                raise KitError(f"--dask {self.address}: cannot reach the scheduler ({exc})") from None
        slots = max(1, sum(client.nthreads().values()))
        try:
            # Dask futures are concurrent.futures-compatible only through their own wait; adapt them.
            yield from _drive(lambda t: _as_future(client.submit(execute_run, t, pure=False)), tasks, slots,
                              fail_fast, progress, lambda futures: [f.dask_future.cancel() for f in futures])
        finally:
            client.close()
            if cluster is not None:
                cluster.close()


def _as_future(dask_future) -> Future:
    """A concurrent.futures.Future completed by a Dask future's callback."""
    future: Future = Future()
    future.set_running_or_notify_cancel()

    def done(f) -> None:
        try:
            future.set_result(f.result())
        except BaseException as exc:  # the worker died or the task was cancelled
            future.set_exception(exc)

    dask_future.add_done_callback(done)
    future.dask_future = dask_future  # type: ignore[attr-defined]
    return future


def executor_for(workers: int | None, dask: str | None, in_process: bool = False) -> InProcess | ProcessPool | Dask:
    """The executor the command line asks for."""
    if dask is not None:
        return Dask(dask, workers)
    if in_process:
        return InProcess()
    return ProcessPool(workers)
