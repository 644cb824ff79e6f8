"""Frequency responses of a linear system: direct and by modal superposition, amplitude gain,
random response, blocked forces, and the export of the state space.

Modal superposition projects the whole model on the real modes Phi up to `modes_fmax`
(modelkit.linear.modal.real_modes, Phi^T M Phi = I): M_r = I, D_r = Phi^T D Phi (full, not only
its diagonal, so non-proportional and gyroscopic damping stay), K_r = Phi^T K Phi, the element
states with G Phi-projected and the frequency-dependent elements by the modal correction
dk = Phi^T dS(omega) Phi (seed 001, eq. 4-6). Its error is that of the truncated modes above
modes_fmax (default twice fmax).

Blocked forces: the interface markers are held at zero displacement (three translations each)
by Lagrange multipliers, exact (no penalty stiffness):

    [S(w)  C^T] [x     ]   [B f]
    [C     0  ] [lambda] = [ 0 ]

where C x are the marker displacements (global x, y, z); lambda is the force (N, global) the
structure exerts on the rigid ground at each marker, per unit input.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.io

from modelkit.kit.errors import KitError, Where, did_you_mean
from modelkit.linear.linear_system import FrequencyDependent, FrequencyDependentOutput, LinearSystem
from modelkit.linear import modal
from modelkit.mbs.system import Analysis


def frequency_grid(analysis: Analysis) -> np.ndarray:
    """Hz: fmin to fmax by df, or points_per_decade log-spaced (both ends included)."""
    if analysis.points_per_decade:
        decades = np.log10(analysis.fmax / analysis.fmin)
        count = max(2, int(np.ceil(decades * analysis.points_per_decade)) + 1)
        return np.logspace(np.log10(analysis.fmin), np.log10(analysis.fmax), count)
    count = int(np.floor((analysis.fmax - analysis.fmin) / analysis.df + 1e-9)) + 1
    return analysis.fmin + analysis.df * np.arange(count)


@dataclass(frozen=True)
class _Projected:
    """A frequency-dependent element seen in modal coordinates: Phi^T dS(omega) Phi."""

    element: FrequencyDependent
    shapes: np.ndarray

    def dynamic_stiffness_change(self, omega: float) -> np.ndarray:
        return self.shapes.T @ self.element.dynamic_stiffness_change(omega) @ self.shapes


@dataclass(frozen=True)
class _ProjectedOutput:
    """A frequency-dependent output row seen in modal coordinates: dc(omega) Phi."""

    element: FrequencyDependentOutput
    shapes: np.ndarray

    @property
    def output(self) -> str:
        return self.element.output

    def output_change(self, omega: float) -> np.ndarray:
        return self.element.output_change(omega) @ self.shapes


def modal_system(system: LinearSystem, modes_fmax_hz: float) -> LinearSystem:
    """The system in the coordinates of its real modes up to modes_fmax_hz."""
    frequencies, phi = modal.real_modes(system, modes_fmax_hz)
    if phi.shape[1] == 0:
        raise KitError(f"no mode below modes_fmax = {modes_fmax_hz:g} Hz for the modal superposition")
    project = lambda a: phi.T @ a @ phi  # noqa: E731
    return LinearSystem(
        coordinates=tuple(f"mode {k + 1} ({f:.4g} Hz)" for k, f in enumerate(frequencies)), states=system.states,
        mass=project(system.mass), damping=project(system.damping), stiffness=project(system.stiffness),
        state_coupling=phi.T @ system.state_coupling, state_from_position=system.state_from_position @ phi,
        state_from_velocity=system.state_from_velocity @ phi, state_rates=system.state_rates,
        inputs=system.inputs, input_matrix=phi.T @ system.input_matrix, outputs=system.outputs,
        output_position=system.output_position @ phi, output_velocity=system.output_velocity @ phi,
        output_acceleration=system.output_acceleration @ phi, output_state=system.output_state,
        frequency_dependent=tuple(_Projected(e, phi) for e in system.frequency_dependent),
        operating_point=system.operating_point,
        frequency_dependent_outputs=tuple(_ProjectedOutput(o, phi) for o in system.frequency_dependent_outputs))


def response(system: LinearSystem, frequencies_hz: np.ndarray, method: str = "direct",
             modes_fmax_hz: float | None = None) -> np.ndarray:
    """H (n_freq, n_out, n_in): `direct` or `modal` (modes up to modes_fmax_hz, default 2 f_max)."""
    frequencies_hz = np.asarray(frequencies_hz, dtype=float)
    if method == "direct":
        return system.frequency_response(2.0 * np.pi * frequencies_hz)
    if method == "modal":
        top = modes_fmax_hz if modes_fmax_hz is not None else 2.0 * float(frequencies_hz.max())
        return modal_system(system, top).frequency_response(2.0 * np.pi * frequencies_hz)
    raise KitError(f"method must be 'direct' or 'modal', not '{method}'")


def _index(names: tuple[str, ...], name: str, what: str) -> int:
    if name not in names:
        raise KitError(f"unknown {what} '{name}'" + did_you_mean(name, names))
    return names.index(name)


def amplitude_gain(h: np.ndarray, outputs: tuple[str, ...], numerator: str, denominator: str) -> np.ndarray:
    """H_a / H_b (n_freq, n_in): output `numerator` over output `denominator` for each input
    (seed 003, Fig. 3: mount force over wheel force)."""
    a, b = _index(outputs, numerator, "output"), _index(outputs, denominator, "output")
    return h[:, a, :] / h[:, b, :]


def random_response(h: np.ndarray, input_psd: np.ndarray) -> np.ndarray:
    """Output power spectral densities (n_freq, n_out) for uncorrelated inputs with the PSDs
    input_psd (n_freq, n_in) or (n_in,): S_yy = sum_j |H_yj|^2 S_jj (Newland, An Introduction to
    Random Vibrations, eq. 7.30 with a diagonal input spectral matrix)."""
    psd = np.broadcast_to(np.asarray(input_psd, dtype=float), (h.shape[0], h.shape[2]))
    return np.einsum("fij,fj->fi", np.abs(h) ** 2, psd)


def blocked_forces(system: LinearSystem, constraint: np.ndarray, frequencies_hz: np.ndarray) -> np.ndarray:
    """Forces (n_freq, r, n_in) on the ground at the constrained displacements C x = 0 (module
    docstring), per unit input."""
    r, n = constraint.shape
    if r and np.linalg.matrix_rank(constraint) < r:
        raise KitError("the blocked markers over-constrain the model (their displacements are not independent, e.g. "
                       "three points of one rigid body): the blocked forces would be statically indeterminate")
    out = np.zeros((len(frequencies_hz), r, len(system.inputs)), dtype=complex)
    rhs = np.zeros((n + r, len(system.inputs)), dtype=complex)
    rhs[:n] = system.input_matrix
    for i, f in enumerate(np.asarray(frequencies_hz, dtype=float)):
        lhs = np.zeros((n + r, n + r), dtype=complex)
        lhs[:n, :n] = system.dynamic_stiffness(2.0 * np.pi * f)
        lhs[:n, n:] = constraint.T
        lhs[n:, :n] = constraint
        out[i] = np.linalg.solve(lhs, rhs)[n:]
    return out


def state_names(system: LinearSystem) -> tuple[str, ...]:
    """Names of the state-space state [x, x', z]."""
    return system.coordinates + tuple(f"d/dt {c}" for c in system.coordinates) + system.states


def export_state_space(system: LinearSystem, path: Path) -> Path:
    """A, B, C, D with the names of states, inputs and outputs to `.npz` or MATLAB `.mat`."""
    path = Path(path)
    if path.suffix not in (".npz", ".mat"):
        raise KitError("the state-space export must end in .npz or .mat", Where(path))
    a, b, c, d = system.state_space()
    names = {"states": state_names(system), "coordinates": system.coordinates, "inputs": system.inputs,
             "outputs": system.outputs}
    data = {"A": a, "B": b, "C": c, "D": d, "operating_point": system.operating_point,
            "frequency_frame": system.frequency_frame,
            **{key: np.array(value, dtype=object) for key, value in names.items()}}  # cell arrays in MATLAB
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".npz":
        np.savez(path, **{k: (v.astype(str) if isinstance(v, np.ndarray) and v.dtype == object else v)
                          for k, v in data.items()})
    else:
        scipy.io.savemat(path, data)
    return path
