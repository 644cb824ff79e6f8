"""Campbell data: the complex modes over a speed, tracked by MAC between neighbouring speeds, with
the whirl direction of the fastest spinning body, and its diagram with order lines.

Tracking: the modes up to fmax at the first speed open the tracks; at each next speed the modes up
to TRACKING_MARGIN * fmax are paired with the previous speed's by the largest summed MAC
(modelkit.linear.mac.pair_modes), so a track follows its shape through crossings instead of its
rank in frequency. A track whose mode is lost (MAC below the threshold) ends (NaN). The shapes of
a spinning body are compared in its initial axes (modelkit.linear.spin.in_initial_axes): at each
speed the operating instant finds it turned by another angle.

Frequencies are those seen from the ground (the linear models are in non-rotating coordinates,
modelkit/linear/linearize.py) and the whirl directions those of modelkit.linear.spin.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from modelkit.linear.linear_system import LinearSystem
from modelkit.linear.mac import mac_matrix, pair_modes
from modelkit.linear.modal import complex_modes
from modelkit.linear.spin import in_initial_axes, whirl_directions
from modelkit.post.plots import Line, campbell_plot

TRACKING_MARGIN = 1.5
TRACKING_THRESHOLD = 0.3


@dataclass(frozen=True)
class CampbellData:
    """Tracked natural frequencies (Hz) and damping ratios over speed; NaN where a track is
    lost. whirl: +1 forward, -1 backward, 0 no whirl of the spinning body."""

    speeds: np.ndarray  # (s,) in speed_unit
    speed_unit: str  # rad/s (a drive's angular speed) or m/s (a vehicle's speed)
    frequencies_hz: np.ndarray  # (s, k)
    damping_ratios: np.ndarray  # (s, k)
    whirl: np.ndarray  # (s, k) int


def campbell(linearise_at: Callable[[float], LinearSystem], speeds: Sequence[float], fmax_hz: float,
             speed_unit: str = "rad/s") -> CampbellData:
    """Linearise at each speed (rad/s or m/s) and track the complex modes by MAC; the whirl
    directions are those of the fastest spinning body of each system (LinearSystem.spinning)."""
    speeds = np.asarray(speeds, dtype=float)
    previous: np.ndarray | None = None
    for step, speed in enumerate(speeds):
        system = linearise_at(float(speed))
        modes = complex_modes(system, fmax_hz if step == 0 else TRACKING_MARGIN * fmax_hz)
        whirl = whirl_directions(system, modes.shapes)
        aligned = in_initial_axes(system, modes.shapes)
        if previous is None:
            order = np.arange(modes.count)
            frequencies = np.full((speeds.size, modes.count), np.nan)
            damping = np.full_like(frequencies, np.nan)
            directions = np.zeros(frequencies.shape, dtype=int)
            shapes = aligned
        else:
            order = np.full(previous.shape[1], -1)
            for pair in pair_modes(mac_matrix(previous, aligned), TRACKING_THRESHOLD):
                order[pair.first] = pair.second
            shapes = previous.copy()
        found = order >= 0
        frequencies[step, found] = modes.natural_frequencies_hz[order[found]]
        damping[step, found] = modes.damping_ratios[order[found]]
        directions[step, found] = whirl[order[found]]
        shapes[:, found] = aligned[:, order[found]]
        previous = shapes
    return CampbellData(speeds, speed_unit, frequencies, damping, directions)


def write_campbell_plot(path: Path, data: CampbellData, orders: Sequence[float], title: str) -> Path:
    """The tracked modes over speed (rpm for angular speeds with the order lines f = k n / 60,
    km/h for velocities), forward whirl solid, backward dashed."""
    angular = data.speed_unit == "rad/s"
    x = data.speeds * (30 / np.pi if angular else 3.6)
    modes = [Line(f"mode {k + 1}", x, data.frequencies_hz[:, k]) for k in range(data.frequencies_hz.shape[1])]
    order_lines = [Line(f"{k:g}x", x, k * x / 60) for k in orders] if angular else []
    backward = [bool(np.any(data.whirl[:, k] < 0) and not np.any(data.whirl[:, k] > 0))
                for k in range(data.frequencies_hz.shape[1])]
    return campbell_plot(path, modes, backward, order_lines, title, "speed [rpm]" if angular else "speed [km/h]")
