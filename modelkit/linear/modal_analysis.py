"""One modal analysis of a linear system: complex modes (frequencies, damping ratios, shapes incl.
element states), real modes, the energy distribution of the complex modes and the whirl direction
of the fastest spinning body in them, numbered from 1 in ascending natural frequency. The
frequencies are those seen from the ground (LinearSystem.frequency_frame)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from modelkit.linear.linear_system import LinearSystem
from modelkit.linear.modal import ComplexModes, complex_modes, real_modes
from modelkit.linear.modal_energy import EnergyDistribution, energy_distribution
from modelkit.linear.spin import whirl_directions


@dataclass(frozen=True)
class ModalAnalysis:
    system: LinearSystem
    fmax_hz: float
    modes: ComplexModes  # the table: mode k is column k - 1
    real_frequencies_hz: np.ndarray  # (k_r,) undamped, rigid-body modes at 0 Hz
    real_shapes: np.ndarray  # (n, k_r) mass-normalised
    energy: EnergyDistribution  # of the complex modes' displacement shapes
    whirl: np.ndarray  # (k,) int of the complex modes: +1 forward, -1 backward, 0 none (modelkit.linear.spin)

    @property
    def numbers(self) -> np.ndarray:
        return np.arange(1, self.modes.count + 1)

    @property
    def rigid_body_modes(self) -> int:
        return int(np.count_nonzero(self.real_frequencies_hz == 0.0))


@dataclass(frozen=True)
class ModeRow:
    """One line of the mode table."""

    number: int
    frequency_hz: float  # natural frequency |lambda| / 2 pi
    damping_ratio: float
    dominant_body: str  # by mean kinetic and potential energy share
    dominant_coordinate: str
    share: float  # that coordinate's mean energy share (1)
    whirl: int  # +1 forward, -1 backward, 0 no whirl of the fastest spinning body


def modal_analysis(system: LinearSystem, fmax_hz: float) -> ModalAnalysis:
    """Complex and real modes up to fmax_hz, the energy distribution and the whirl directions of
    the complex modes."""
    modes = complex_modes(system, fmax_hz)
    frequencies, shapes = real_modes(system, fmax_hz)
    return ModalAnalysis(system, fmax_hz, modes, frequencies, shapes, energy_distribution(system, modes.shapes),
                         whirl_directions(system, modes.shapes))


def mode_table(analysis: ModalAnalysis) -> list[ModeRow]:
    """A row per complex mode: number, frequency, damping ratio, dominant body and coordinate,
    whirl direction."""
    return [ModeRow(int(number), float(analysis.modes.natural_frequencies_hz[k]),
                    float(analysis.modes.damping_ratios[k]), *analysis.energy.dominant(k), int(analysis.whirl[k]))
            for k, number in enumerate(analysis.numbers)]
