"""The modal analysis of a scenario (`modelkit modal`): operating point, linearisation, modes,
Campbell data over the scenario's `analysis: campbell: speeds`, the HDF5 file and the figures."""

from __future__ import annotations

from dataclasses import dataclass, replace
from fnmatch import fnmatchcase
from pathlib import Path
from typing import Sequence

import numpy as np

from modelkit.kit.analysis import parse_at
from modelkit.kit.errors import KitError, Where
from modelkit.kit.units import to_si
from modelkit.linear.campbell import CampbellData, campbell, write_campbell_plot
from modelkit.linear.linear_system import LinearSystem
from modelkit.linear.channels import marker_displacements
from modelkit.linear.linearize import element_stiffness, linearize
from modelkit.linear.mac import common_rows, mac_between, pair_modes
from modelkit.linear.modal import MarkerRows
from modelkit.linear.modal_analysis import ModalAnalysis, modal_analysis
from modelkit.linear.modal_plots import coupling_plot, energy_plots
from modelkit.linear.modes_file import Comparison, Sensitivities, StoredModes, read_modes, write_modes
from modelkit.linear.operating_point import OperatingPoint, operating_point
from modelkit.linear.sensitivity import frequency_sensitivities
from modelkit.mbs.assembly import Assembly
from modelkit.mbs.system import System

ORDERS = (1.0, 2.0)  # order lines of the Campbell diagram (1x: unbalance, 2x)


@dataclass(frozen=True)
class ModalStudy:
    analysis: ModalAnalysis
    campbell: CampbellData | None
    sensitivities: Sensitivities | None
    comparison: Comparison | None
    result: Path
    plots: list[Path]


def with_operating_point(system: System, at: str | None) -> System:
    """The system with `--at` (static | speed=<speed> | t=<time>) replacing the scenario's `at`."""
    if at is None:
        return system

    def evaluate(value: str | float, unit: str) -> float:
        try:
            return to_si(value, unit)
        except ValueError as exc:
            raise KitError(f"--at: {exc}") from None

    kind, value, unit = parse_at(at, evaluate, Where(None), "--at")
    return replace(system, analysis=replace(system.analysis, at=kind, at_value=value, at_unit=unit))


def matching_markers(assembly: Assembly, globs: Sequence[str]) -> list[str]:
    """The markers of free bodies matching the globs, in the assembly's order."""
    free = set(assembly.body_paths)
    body_of = {m.path: m.body for m in assembly.system.markers}
    found: list[str] = []
    for glob in globs:
        matches = [m for m in assembly.marker_paths if fnmatchcase(m, glob) and body_of.get(m) in free]
        if not matches:
            raise KitError(f"--markers: '{glob}' matches no marker of a free body")
        found += [m for m in matches if m not in found]
    return found


def _linear(system: System, result_file: Path | None) -> tuple[LinearSystem, Assembly, OperatingPoint]:
    assembly, point = operating_point(system, result_file)
    return linearize(assembly, point), assembly, point


def matching_elements(assembly: Assembly, globs: Sequence[str]) -> list[str]:
    """The element paths matching the globs, in the assembly's order."""
    found: list[str] = []
    for glob in globs:
        matches = [e for e in assembly.element_paths if fnmatchcase(e, glob)]
        if not matches:
            raise KitError(f"--sensitivity: '{glob}' matches no element")
        found += [e for e in matches if e not in found]
    return found


def _compare(analysis: ModalAnalysis, markers: MarkerRows | None, other: StoredModes) -> Comparison:
    """MAC against another file's complex modes: on common marker rows if both have any, else on
    the common coordinates."""
    if markers is not None and other.marker_names and common_rows(markers.names, other.marker_names)[0]:
        mac = mac_between(markers.shapes(analysis.modes.shapes), markers.names, other.marker_shapes, other.marker_names)
        rows = "markers"
    else:
        if not common_rows(analysis.system.coordinates, other.coordinates)[0]:
            raise KitError("--compare: the two mode sets share no coordinate; write both with the same --markers",
                           Where(other.path))
        mac = mac_between(analysis.modes.shapes, analysis.system.coordinates, other.shapes, other.coordinates)
        rows = "coordinates"
    return Comparison(other.path, rows, mac, pair_modes(mac))


def modal_study(system: System, output: Path, fmax_hz: float | None = None, coupling: Sequence[str] = (),
                markers: Sequence[str] = (), sensitivity: Sequence[str] = (), compare: Path | None = None,
                result_file: Path | None = None) -> ModalStudy:
    """Modes up to fmax_hz (default the scenario's modes_fmax, else its fmax) at the system's
    operating point; Campbell data when the scenario gives campbell speeds; `coupling` bodies get
    the plot of their rigid-body motions in the modes they dominate (seed 003, Fig. 2); the
    shapes at the markers matching the `markers` globs are written beside the coordinates, and
    the sensitivities df/ds of the real modes to the stiffness of the elements matching the
    `sensitivity` globs (seed 004, Fig. 20); with `compare` (another modes file) the MAC against its
    modes, on the markers both files have, else on the common coordinates."""
    settings = system.analysis
    fmax = fmax_hz if fmax_hz is not None else (settings.modes_fmax or settings.fmax)
    if fmax <= 0:
        raise KitError(f"--fmax must be positive, not {fmax:g} Hz")
    linear, assembly, point = _linear(system, result_file)
    analysis = modal_analysis(linear, fmax)
    names = matching_markers(assembly, markers)
    marker_rows = MarkerRows(tuple(f"{m}.{axis}" for m in names for axis in "xyz"),
                             marker_displacements(assembly, point, names)) if names else None
    comparison = _compare(analysis, marker_rows, read_modes(compare)) if compare is not None else None
    elements = matching_elements(assembly, sensitivity)
    sensitivities = Sensitivities(*frequency_sensitivities(
        analysis.real_frequencies_hz, analysis.real_shapes,
        {e: element_stiffness(assembly, point, e) for e in elements})) if elements else None
    bodies = analysis.energy.bodies
    coupled: dict[str, np.ndarray] = {}
    for body in coupling:  # checked before anything is written
        if body not in bodies:
            raise KitError(f"--coupling: unknown body '{body}' (have: {', '.join(bodies)})")
        coupled[body] = np.array([k for k in range(analysis.modes.count) if analysis.energy.dominant(k)[0] == body
                                  and analysis.modes.natural_frequencies_hz[k] > 0], dtype=int)
        if coupled[body].size == 0:
            raise KitError(f"--coupling: body '{body}' dominates none of the modes below {fmax:g} Hz")
    tracked = None
    if settings.campbell_speeds:
        def at_speed(speed: float) -> LinearSystem:
            moved = replace(settings, at="speed", at_value=speed, at_unit=settings.campbell_unit or "rad/s")
            return _linear(replace(system, analysis=moved), None)[0]

        tracked = campbell(at_speed, settings.campbell_speeds, fmax, settings.campbell_unit or "rad/s")
    write_modes(output, analysis, {"scenario": system.scenario, "model": system.model, "loadcase": system.loadcase,
                                   "scenario_sha256": system.scenario_sha256}, tracked, marker_rows, sensitivities,
                comparison)
    stem = output.with_suffix("")
    plots = energy_plots(stem, analysis)
    for body, columns in coupled.items():
        plots.append(coupling_plot(stem.with_name(f"{stem.name}.coupling.{body}.png"), analysis, body, columns))
    if tracked is not None:
        plots.append(write_campbell_plot(stem.with_name(stem.name + ".campbell.png"), tracked, ORDERS,
                                         f"{system.scenario}: natural frequencies over speed"))
    return ModalStudy(analysis, tracked, sensitivities, comparison, output, plots)
