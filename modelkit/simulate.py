"""A time-domain run from scenario to result file: resolve, assemble, integrate, write, register.

The command line (`modelkit run`) is a thin layer over `run_scenario`.
"""

from __future__ import annotations

import socket
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from datetime import datetime, timezone
from pathlib import Path

from sqlalchemy.engine import Engine

from modelkit.background import produced_in_background
from modelkit.interrupt import interrupt_checked
from modelkit.kit.errors import KitError
from modelkit.kit.folder import Entry, Kit
from modelkit.kit.index import RunRow, kit_sha256, record_run
from modelkit.kit.resolve import Assignment, resolve_scenario, system_sha256
from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import System
from modelkit.results.writer import ResultWriter
from modelkit.solve.time_integration import SolverFailure, Statistics, integrator


@dataclass
class RunSummary:
    """What a run did: where its result is, how it ended, and its figures."""

    result: Path
    status: str  # complete | failed
    message: str
    dof: int
    samples: int
    stats: Statistics
    system: System


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def prepare(kit: Kit, scenario: Entry, impl: Sequence[str | Assignment] = (), set_: Sequence[str | Assignment] = (),
            t_end: float | None = None, method: str | None = None) -> System:
    """The resolved system of a scenario with command-line swaps, overrides and solver choices."""
    system = resolve_scenario(kit, scenario, impl, set_)
    solver = system.solver
    if t_end is not None:
        if t_end * solver.output_rate < 1.0:
            raise KitError(f"--t-end {t_end:g} s must be at least one output sample (1 / {solver.output_rate:g} Hz)")
        solver = replace(solver, t_end=t_end)
    if method is not None:
        if method not in ("bdf", "radau", "gen-alpha"):
            raise KitError(f"--solver must be bdf, radau or gen-alpha, not '{method}'")
        solver = replace(solver, method=method)
    system = replace(system, solver=solver)
    return replace(system, scenario_sha256=system_sha256(system))


def run_scenario(kit: Kit, engine: Engine, system: System, output: Path | None = None,
                 progress: Callable[[float, float], None] | None = None) -> RunSummary:
    """Integrate `system` and write its HDF5 file; solver failures end as status 'failed' (file kept)."""
    assembly = assemble(system)
    path = output or kit.root / "results" / f"{system.scenario}.h5"
    started = time.perf_counter()
    run = RunRow(id=system.scenario_sha256, scenario=system.scenario, scenario_sha256=system.scenario_sha256,
                 status="running", host=socket.gethostname(), started=_now(), result_path=str(path))
    record_run(engine, run)
    writer = ResultWriter(path, assembly, {"kit_sha256": kit_sha256(engine), "kit": str(kit.root)})
    integ = integrator(assembly, system.solver)
    status, message = "complete", ""

    def counted():
        """The chunks with the solver's counts when each was made (the writer lags behind)."""
        for chunk in integ.chunks(system.solver.t_end):
            s = integ.stats
            yield chunk, {"steps": s.steps, "newton_iterations": s.newton_iterations,
                          "jacobian_updates": s.jacobian_updates, "subdivided_steps": s.subdivided_steps}

    try:
        with interrupt_checked() as interrupt:
            for chunk, counts in produced_in_background(counted(), check=interrupt.check):
                writer.append(chunk)
                writer.solver_progress(float(chunk.time[-1]), time.perf_counter() - started, counts)
                if progress is not None:
                    progress(float(chunk.time[-1]), time.perf_counter() - started)
    except SolverFailure as exc:
        status, message = "failed", str(exc)
    except KeyboardInterrupt:
        status, message = "failed", "interrupted by the user (Ctrl-C)"
        raise
    except Exception as exc:
        status, message = "failed", f"{type(exc).__name__}: {exc}"
        raise
    finally:
        stats = integ.stats
        stats.wall_time = time.perf_counter() - started
        writer.finish(status, message, {"wall_time_s": stats.wall_time, "compile_time_s": stats.compile_time,
                                        "steps": stats.steps, "newton_iterations": stats.newton_iterations,
                                        "predicted_steps": stats.predicted_steps,
                                        "jacobian_updates": stats.jacobian_updates,
                                        "full_jacobian_updates": stats.full_jacobian_updates, "step_size_s": stats.step_size,
                                        "subdivided_steps": stats.subdivided_steps})
        run.status, run.message, run.finished, run.wall_time = status, message or None, _now(), stats.wall_time
        record_run(engine, run)
    return RunSummary(path, status, message, system.dof.total, writer.samples, integ.stats, system)
