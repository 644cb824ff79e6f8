"""Modal analysis of a linear system: real (undamped) modes from (K, M) and complex modes from the
state space [x, x', z] including the element states.

Real modes solve K phi = w^2 M phi with the symmetric parts of K and M (scipy.linalg.eigh), are
mass-normalised (phi^T M phi = I) and include the rigid-body modes at 0 Hz. Complex modes are the
eigenvalues lambda = -zeta w_n +- i w_n sqrt(1 - zeta^2) of the state matrix A (gyroscopic terms,
non-proportional damping and element states included); natural frequency f_n = |lambda| / (2 pi),
damping ratio zeta = -Re(lambda) / |lambda|.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.linalg

from modelkit.linear.linear_system import LinearSystem
from modelkit.mbs.system import System

# |lambda| (rad/s) below which an eigenvalue counts as a rigid-body mode (0 Hz)
RIGID_BODY_OMEGA = 1e-3 * 2 * np.pi
# relative imaginary part below which a state-space eigenvalue does not oscillate
OSCILLATION_TOLERANCE = 1e-9


def _symmetric(a: np.ndarray) -> np.ndarray:
    return 0.5 * (a + a.T)


def real_modes(system: LinearSystem, fmax_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Undamped modes up to fmax_hz: frequencies (k,) in Hz ascending (rigid-body modes at 0 Hz)
    and mass-normalised shapes (n, k) over system.coordinates. A direction in which K_s is not
    positive (negative eigenvalue: an unstable, e.g. buckling, direction) is listed at 0 Hz too."""
    top = (2 * np.pi * fmax_hz) ** 2
    omega_squared, shapes = scipy.linalg.eigh(_symmetric(system.stiffness), _symmetric(system.mass),
                                              subset_by_value=(-np.inf, top))
    frequencies = np.sqrt(np.clip(omega_squared, 0.0, None)) / (2 * np.pi)
    frequencies[frequencies < RIGID_BODY_OMEGA / (2 * np.pi)] = 0.0
    return frequencies, shapes


@dataclass(frozen=True)
class ComplexModes:
    """Oscillating eigenvalues of the state space (one of each conjugate pair, Im > 0) and the
    rigid-body modes, sorted by natural frequency."""

    natural_frequencies_hz: np.ndarray  # (k,) |lambda| / 2 pi
    damped_frequencies_hz: np.ndarray  # (k,) Im(lambda) / 2 pi
    damping_ratios: np.ndarray  # (k,) -Re(lambda) / |lambda| (0 for rigid-body modes)
    eigenvalues: np.ndarray  # (k,) complex, 1/s
    shapes: np.ndarray  # (n, k) complex displacement part, largest component 1
    state_shapes: np.ndarray  # (m, k) complex element-state part, same scaling

    @property
    def count(self) -> int:
        return self.eigenvalues.size


def complex_modes(system: LinearSystem, fmax_hz: float) -> ComplexModes:
    """Complex modes up to the natural frequency fmax_hz from the eigenvalues of A = state_space()[0].

    Non-oscillating real eigenvalues (overdamped modes, relaxation of element states) are left out;
    the rigid-body modes (|lambda| < RIGID_BODY_OMEGA) are kept once each, with zeta = 0, as the
    null space of K in the real modes.
    """
    n = system.n
    a = system.state_space()[0]
    eigenvalues, vectors = scipy.linalg.eig(a)
    magnitude = np.abs(eigenvalues)
    oscillating = (eigenvalues.imag > OSCILLATION_TOLERANCE * np.maximum(magnitude, 1.0)) & (
        magnitude >= RIGID_BODY_OMEGA) & (magnitude <= 2 * np.pi * fmax_hz)
    lam = eigenvalues[oscillating]
    shapes = vectors[:n, oscillating]
    states = vectors[2 * n:, oscillating]
    rigid_frequencies, rigid_shapes = real_modes(system, RIGID_BODY_OMEGA / (2 * np.pi))
    rigid_shapes = rigid_shapes[:, rigid_frequencies == 0.0]
    n_rigid = rigid_shapes.shape[1]
    lam = np.concatenate([np.zeros(n_rigid, dtype=complex), lam])
    shapes = np.hstack([rigid_shapes.astype(complex), shapes])
    states = np.hstack([np.zeros((system.m, n_rigid), dtype=complex), states])
    order = np.argsort(np.abs(lam), kind="stable")
    lam, shapes, states = lam[order], shapes[:, order], states[:, order]
    scale = shapes[np.argmax(np.abs(shapes), axis=0), np.arange(shapes.shape[1])] if lam.size else np.ones(0)
    scale = np.where(scale == 0, 1.0, scale)
    magnitude = np.abs(lam)
    zeta = np.divide(-lam.real, magnitude, out=np.zeros_like(magnitude), where=magnitude > 0)
    return ComplexModes(natural_frequencies_hz=magnitude / (2 * np.pi),
                        damped_frequencies_hz=lam.imag / (2 * np.pi),
                        damping_ratios=zeta, eigenvalues=lam,
                        shapes=shapes / scale, state_shapes=states / scale)


@dataclass(frozen=True)
class MarkerRows:
    """Rows that turn the coordinates into marker displacements (the linearised marker motion,
    C_x of the markers' global x, y, z): shapes at markers = rows @ shapes."""

    names: tuple[str, ...]  # "<marker path>.x|y|z"
    rows: np.ndarray  # (len(names), n)

    def shapes(self, shapes: np.ndarray) -> np.ndarray:
        return self.rows @ shapes


def run_modal(system: System, result_path: Path) -> Path:
    """The campaign's `analysis: modal` (modelkit/campaign/analyses.py): the modal study of
    `system` at its analysis' operating point, written to result_path (/modes/frequencies, Hz)."""
    from modelkit.linear.modal_study import modal_study  # the study builds on this module

    return modal_study(system, result_path).result
