"""A linear study of a scenario from kit to numbers: the scenario's `analysis:` with command-line
changes, the operating point, the linearisation, the frequency response and its blocked forces.
The commands `modelkit frf` and `modelkit linearize` (cli/linear.py) are thin layers over it."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from modelkit.kit.analysis import parse_at
from modelkit.kit.errors import KitError, Where, did_you_mean
from modelkit.kit.folder import Entry, Kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.kit.scenario_base import effective_scenario
from modelkit.kit.units import option_to_si
from modelkit.linear.frequency_response import blocked_forces, frequency_grid, response
from modelkit.linear.linear_system import LinearSystem
from modelkit.linear.channels import marker_displacements
from modelkit.linear.complex_stiffness import spectrum_elements, spectrum_outputs
from modelkit.linear.linearize import linearize
from modelkit.linear.operating_point import operating_point
from modelkit.mbs.system import System

UNITS = {"force": "N", "torque": "N*m", "displacement": "m", "velocity": "m/s", "acceleration": "m/s^2"}


@dataclass(frozen=True)
class Changes:
    """Command-line changes of the scenario's analysis (None: keep the scenario's)."""

    inputs: Sequence[str] = ()
    outputs: Sequence[str] = ()
    at: str | None = None
    fmin: str | None = None
    fmax: str | None = None
    df: str | None = None
    method: str | None = None



def _select(available: tuple, names: Sequence[str], what: str, where: Where) -> tuple:
    """The channels named (all when none is named); an unknown name is an error at `where`."""
    by_name = {c.name: c for c in available}
    if not available:
        raise KitError(f"the scenario's analysis defines no {what}s (analysis: {what}s)", where)
    for name in names:
        if name not in by_name:
            raise KitError(f"--{what}: unknown {what} '{name}'" + did_you_mean(name, by_name), where)
    return tuple(by_name[n] for n in names) if names else available


def analysis_system(kit: Kit, scenario: Entry, changes: Changes, impl: Sequence[str] = (),
                    set_: Sequence[str] = ()) -> tuple[System, Where]:
    """The resolved scenario with the command-line changes applied to its analysis, and where its
    operating point (`at`) was given (the scenario line, or the command line)."""
    system = resolve_scenario(kit, scenario, impl, set_)
    eff = effective_scenario(kit, scenario).analysis
    a = system.analysis
    inputs = _select(a.inputs, changes.inputs, "input", eff["inputs"].where)
    outputs = _select(a.outputs, changes.outputs, "output", eff["outputs"].where)
    at, at_value, at_unit = a.at, a.at_value, a.at_unit
    if changes.at is not None:
        at, at_value, at_unit = parse_at(changes.at, lambda text, unit: option_to_si("--at", text, unit), Where(None),
                                         "--at")
    fmin = a.fmin if changes.fmin is None else option_to_si("--fmin", changes.fmin, "Hz")
    fmax = a.fmax if changes.fmax is None else option_to_si("--fmax", changes.fmax, "Hz")
    df = a.df if changes.df is None else option_to_si("--df", changes.df, "Hz")
    if not 0 <= fmin < fmax or df <= 0:  # the scenario's own values are checked where they are written
        raise KitError(f"--fmin, --fmax, --df: the frequencies need 0 <= fmin < fmax and df > 0 (fmin {fmin:g} Hz, "
                       f"fmax {fmax:g} Hz, df {df:g} Hz)")
    method = a.method if changes.method is None else changes.method
    if method not in ("direct", "modal"):
        raise KitError(f"--method must be direct or modal, not '{method}'")
    system = replace(system, analysis=replace(a, inputs=inputs, outputs=outputs, at=at, at_value=at_value,
                                              at_unit=at_unit, fmin=fmin, fmax=fmax, df=df, method=method))
    return system, (Where(None) if changes.at is not None else eff["at"].where)


@dataclass
class LinearModel:
    system: System
    linear: LinearSystem
    blocked: np.ndarray  # (3 r, n) displacements of the blocked markers (global x, y, z)
    point_time_s: float  # wall time of the operating point
    linearize_time_s: float  # wall time of the linearisation


def linear_model(system: System, result_file: Path | None = None, at_where: Where | None = None) -> LinearModel:
    """Operating point and linearisation of the system's analysis (with its inputs and outputs);
    a failing operating point (no equilibrium, nothing to drive at the speed) is reported at
    `at_where`."""
    started = time.perf_counter()
    try:
        assembly, point = operating_point(system, result_file)
    except KitError as exc:
        if exc.where is not None or at_where is None:
            raise
        raise KitError(exc.message, at_where) from None
    point_time = time.perf_counter() - started
    started = time.perf_counter()
    a = system.analysis
    linear = linearize(assembly, point, a.inputs, a.outputs)
    # bushings with complex-stiffness tables enter exactly (seed 001 eq. 1-2, docs/linear-analyses.md)
    changes = spectrum_elements(assembly, linear.coordinates, point.quat)
    linear = replace(linear, frequency_dependent=changes,
                     frequency_dependent_outputs=spectrum_outputs(assembly, changes, a.outputs, point.quat))
    blocked = marker_displacements(assembly, point, a.blocked)
    return LinearModel(system, linear, blocked, point_time, time.perf_counter() - started)


@dataclass
class FrequencyResponse:
    frequency_hz: np.ndarray  # (nf,)
    h: np.ndarray  # (nf, n_out, n_in)
    inputs: tuple[str, ...]
    input_units: tuple[str, ...]
    outputs: tuple[str, ...]
    output_units: tuple[str, ...]
    blocked_names: tuple[str, ...]  # "<marker>.fx|fy|fz"
    blocked: np.ndarray  # (nf, 3 r, n_in) N per unit input
    model: LinearModel
    solve_time_s: float


def frequency_response(model: LinearModel) -> FrequencyResponse:
    """H over the analysis' frequency grid by its method, and the blocked forces."""
    a = model.system.analysis
    f = frequency_grid(a)
    started = time.perf_counter()
    try:
        h = response(model.linear, f, a.method, a.modes_fmax)
    except np.linalg.LinAlgError:
        raise KitError(f"the dynamic stiffness is singular on the grid {f[0]:g} .. {f[-1]:g} Hz: the model moves "
                       "freely at 0 Hz (a rigid-body mode) or has an undamped mode on a grid point; start fmin "
                       "above 0 or shift the grid") from None
    forces = blocked_forces(model.linear, model.blocked, f) if a.blocked else np.zeros((f.size, 0, len(a.inputs)))
    return FrequencyResponse(f, h, tuple(i.name for i in a.inputs), tuple(UNITS[i.quantity] for i in a.inputs),
                             tuple(o.name for o in a.outputs), tuple(UNITS[o.quantity] for o in a.outputs),
                             tuple(f"{m}.{c}" for m in a.blocked for c in ("fx", "fy", "fz")), forces, model,
                             time.perf_counter() - started)


def write_frequency_response(result: FrequencyResponse, path: Path) -> list[Path]:
    """The HDF5 file (/frf) and a Bode plot (magnitude in dB, phase) of every output/input pair
    next to it (`<stem>_<output>_<input>.png`)."""
    from modelkit.post.output import Column
    from modelkit.post.plots import bode_plot
    from modelkit.results.frf import FrfData, write_frf

    system, linear = result.model.system, result.model.linear
    a = system.analysis
    attributes = {"scenario": system.scenario, "scenario_sha256": system.scenario_sha256,
                  "operating_point": linear.operating_point, "method": a.method, "coordinates": linear.n,
                  "element_states": linear.m, "status": "complete"}
    written = [write_frf(path, FrfData(result.frequency_hz, result.h, result.inputs, result.input_units,
                                       result.outputs, result.output_units, result.blocked_names, result.blocked,
                                       attributes))]
    frequency = Column("frequency", result.frequency_hz, "Hz")
    for o, (output, out_unit) in enumerate(zip(result.outputs, result.output_units)):
        for i, (inp, in_unit) in enumerate(zip(result.inputs, result.input_units)):
            png = path.with_name(f"{path.stem}_{output}_{inp}.png")
            written.append(bode_plot(png, frequency, result.h[:, o, i], f"{out_unit}/{in_unit}",
                                     f"{system.scenario}: {output} / {inp} at {linear.operating_point} ({a.method})",
                                     decibels=True, log_frequency=a.points_per_decade is not None))
    return written
