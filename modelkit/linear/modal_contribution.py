"""Modal contribution factors: how much each mode adds to one frequency response at one frequency.

Modal superposition with the complex modes of the first-order form of a LinearSystem, s = [x, x', z],
s' = A s + B f (LinearSystem.state_space): A = V diag(lambda) V^-1, so that at s = i w

    s(w) = sum_k v_k (w_k^T B f) / (i w - lambda_k),   w_k^T the rows of V^-1

(Ewins, Modal Testing, 2.7; exact for any damping - non-proportional, gyroscopic - and with the
element states). A mode r is a conjugate pair (lambda_r, conj lambda_r) with natural frequency
|lambda_r| / 2 pi and damping ratio -Re(lambda_r) / |lambda_r|; real eigenvalues (overdamped
motion, element-state relaxation, cage angles at 0) are modes of their own at 0 Hz. The output j
per unit input k is read from the displacement and state parts of s:
c_j = C_x + i w C_v - w^2 C_a on x and C_z on z, so

    H_jk(w) = sum_r H_jk^(r)(w),

and with every mode kept it equals the direct solution LinearSystem.frequency_response. The modal
contribution factor of mode r (seed 004, after its ref. 50) is the share of H^(r) along the response,

    MCF_r(w) = Re(H^(r) conj(H)) / |H|^2,   sum_r MCF_r = 1,

so that modes in phase with the response count positive and modes that cancel part of it negative.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from modelkit.kit.errors import KitError
from modelkit.linear.linear_system import LinearSystem


@dataclass(frozen=True)
class StateModes:
    """The modes of the state-space form: one entry per conjugate pair (Im > 0) or real eigenvalue."""

    frequency: np.ndarray  # (r,) Hz, natural frequency |lambda| / 2 pi
    damping_ratio: np.ndarray  # (r,) -Re(lambda) / |lambda| (1 for real eigenvalues, 0 at lambda = 0)
    eigenvalues: np.ndarray  # (r,) complex, 1/s; Im >= 0
    right: np.ndarray  # (2 n + m, r) complex v_r
    left: np.ndarray  # (r, 2 n + m) complex w_r^T (V^-1 rows), w_r^T v_r = 1
    paired: np.ndarray  # (r,) bool: a conjugate pair (its conjugate adds conj of the contribution)


def state_modes(system: LinearSystem, max_frequency: float | None = None) -> StateModes:
    """The eigenvalues and right/left eigenvectors of A up to max_frequency (Hz; all when None)."""
    lam, right = scipy.linalg.eig(system.state_space()[0])
    left = np.linalg.inv(right)
    scale = 1e-9 * max(1.0, float(np.max(np.abs(lam))))
    keep = lam.imag >= -scale  # one of each conjugate pair; real eigenvalues once
    paired = lam.imag > scale
    magnitude = np.abs(lam)
    if max_frequency is not None:
        keep &= magnitude / (2 * np.pi) <= max_frequency
    order = np.flatnonzero(keep)[np.argsort(magnitude[keep], kind="stable")]
    zeta = np.divide(-lam.real, magnitude, out=np.zeros(lam.size), where=magnitude > 0)
    return StateModes(magnitude[order] / (2 * np.pi), zeta[order], lam[order], right[:, order], left[order],
                      paired[order])


@dataclass(frozen=True)
class ModalContributions:
    """The modal contributions to H_jk at one frequency."""

    output: str
    input: str
    frequency: float  # Hz, where the response is taken
    modes: StateModes
    contributions: np.ndarray  # (r,) complex H_jk^(r), the unit of the output per unit of the input

    @property
    def response(self) -> complex:
        """H_jk by modal superposition over the kept modes."""
        return complex(np.sum(self.contributions))

    @property
    def factors(self) -> np.ndarray:
        """MCF_r = Re(H^(r) conj(H)) / |H|^2, summing to 1 over the kept modes."""
        h = self.response
        return (self.contributions * np.conj(h)).real / abs(h) ** 2

    def largest(self, count: int) -> np.ndarray:
        """Indices of the `count` modes with the largest |MCF|, largest first."""
        return np.argsort(-np.abs(self.factors))[:count]


def _index(names: tuple[str, ...], name: str, what: str) -> int:
    if name not in names:
        raise KitError(f"unknown {what} '{name}' of the linear system (have: {', '.join(names) or 'none'})")
    return names.index(name)


def modal_contributions(system: LinearSystem, output: str, input: str, frequency_hz: float,
                        modes: StateModes | None = None) -> ModalContributions:
    """H_jk^(r) of every mode in `modes` (default: all modes of `system`) at frequency_hz."""
    j, k = _index(system.outputs, output, "output"), _index(system.inputs, input, "input")
    if frequency_hz <= 0.0:
        raise KitError(f"modal contributions need a positive frequency, not {frequency_hz:g} Hz")
    modes = modes if modes is not None else state_modes(system)
    n = system.n
    w = 2 * np.pi * frequency_hz
    b = system.state_space()[1][:, k]
    row = system.output_position[j] + 1j * w * system.output_velocity[j] - w ** 2 * system.output_acceleration[j]
    seen = row @ modes.right[:n] + system.output_state[j] @ modes.right[2 * n:]  # output of each v_r
    participation = modes.left @ b
    term = seen * participation / (1j * w - modes.eigenvalues)
    # the conjugate eigenvalue of a pair: conj(v), conj(w^T b), conj(lambda), and the output row at +w
    seen_conj = row @ np.conj(modes.right[:n]) + system.output_state[j] @ np.conj(modes.right[2 * n:])
    term_conj = seen_conj * np.conj(participation) / (1j * w - np.conj(modes.eigenvalues))
    return ModalContributions(output, input, float(frequency_hz), modes, term + np.where(modes.paired, term_conj, 0))
