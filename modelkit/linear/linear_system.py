"""The linear model of a system about an operating point, and its frequency response.

Coordinates x (n): for every free body six pose increments - the COM translation (global, m) and
a rotation increment (body frame, rad) - then the modal coordinates of the flexible bodies. Element
states z (m): the first-order states of the elements (series dampers, motor currents, bearing
cages, elastomer branches, air-spring pressures). Inputs f are forces (N) or torques (N m):

    M x'' + D x' + K x + G z = B f
                          z' = E x + F x' + H z
                           y = C_x x + C_v x' + C_a x'' + C_z z

D contains the gyroscopic terms of spinning bodies. In the frequency domain (x = X e^{i w t}) the
states are eliminated exactly, z = (i w I - H)^-1 (E + i w F) x, so that every analysis sees one
dynamic stiffness

    S(w) = -w^2 M + i w D + K + G (i w I - H)^-1 (E + i w F) + sum_k dS_k(w)

where dS_k are the changes of frequency-dependent elements (complex stiffness tables, seed 001
eq. 1-2) over their values in K and D.

Every coordinate is in non-rotating axes (those of the operating instant, also for the modal
coordinates of a spinning flexible body: modelkit/linear/spin.py), so the frequencies of the
model are those seen from the ground (`frequency_frame`). `spinning` lists the bodies that spin
at the operating point, with the generator of their rotation about the spin axis (whirl
directions) and whether the model of the body is time invariant (axisymmetric about the axis).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, Protocol

import numpy as np
from scipy.sparse import coo_matrix, csc_matrix
from scipy.sparse.linalg import splu

# S(omega) is factored as a sparse matrix from this size on when at most this share of it is filled
SPARSE_MIN_SIZE = 150
SPARSE_MAX_DENSITY = 0.1


class FrequencyDependent(Protocol):
    """An element whose stiffness and damping depend on frequency."""

    def dynamic_stiffness_change(self, omega: float) -> np.ndarray:
        """(n, n) complex change of S(omega) over the element's share of K + i omega D."""


@dataclass(frozen=True)
class SpinningBody:
    """A body that spins at the operating point (modelkit/linear/spin.py)."""

    body: str  # body path
    speed: float  # rad/s about `axis`
    axis: tuple[float, float, float]  # unit spin axis, global, at the operating instant
    angle: float  # rad the body has turned about the axis from its initial orientation to the operating instant
    # (n, n): the change of the coordinates per radian when the body's motion is turned about its
    # spin axis (non-zero on the body's rows and columns only)
    generator: np.ndarray
    # the body turns into itself about the axis (axisymmetric): its linear model holds at every
    # instant, not only at the operating one
    axisymmetric: bool


class FrequencyDependentOutput(Protocol):
    """An output whose row of C depends on frequency beyond C_x + i omega C_v (the load in an
    element with complex-stiffness tables)."""

    output: str  # the output's name in LinearSystem.outputs

    def output_change(self, omega: float) -> np.ndarray:
        """(n,) complex change of the output's row of C(omega) over C_x + i omega C_v."""


@dataclass(frozen=True)
class LinearSystem:
    """M, D, K, the element-state blocks, inputs and outputs of a linearised system."""

    coordinates: tuple[str, ...]  # "<body path>.x|y|z|rx|ry|rz" or "<body path>.q<k>" (mode k, from 1)
    states: tuple[str, ...]  # "<element path>.z<k>" (from 1)
    mass: np.ndarray  # (n, n) kg and kg m^2
    damping: np.ndarray  # (n, n) N s/m ... incl. gyroscopic terms
    stiffness: np.ndarray  # (n, n) N/m ...
    state_coupling: np.ndarray  # G (n, m)
    state_from_position: np.ndarray  # E (m, n)
    state_from_velocity: np.ndarray  # F (m, n)
    state_rates: np.ndarray  # H (m, m) 1/s
    inputs: tuple[str, ...] = ()
    input_matrix: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # B (n, n_in)
    outputs: tuple[str, ...] = ()
    output_position: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # C_x (n_out, n)
    output_velocity: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # C_v (n_out, n)
    output_acceleration: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # C_a (n_out, n)
    output_state: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # C_z (n_out, m)
    frequency_dependent: tuple[FrequencyDependent, ...] = ()
    operating_point: str = "static"
    frequency_dependent_outputs: tuple[FrequencyDependentOutput, ...] = ()
    spinning: tuple[SpinningBody, ...] = ()  # fastest first

    # the frame of the frequencies (and whirl directions): non-rotating coordinates (module docstring)
    frequency_frame: ClassVar[str] = "inertial"

    @property
    def n(self) -> int:
        return len(self.coordinates)

    @property
    def m(self) -> int:
        return len(self.states)

    def _state_solution(self, omega: float) -> np.ndarray:
        """(m, n) complex Z with z = Z x at angular frequency omega (rad/s)."""
        lhs = 1j * omega * np.eye(self.m) - self.state_rates
        return np.linalg.solve(lhs, self.state_from_position + 1j * omega * self.state_from_velocity)

    def dynamic_stiffness(self, omega: float) -> np.ndarray:
        """S(omega), (n, n) complex, omega in rad/s."""
        s = -omega ** 2 * self.mass + 1j * omega * self.damping + self.stiffness.astype(complex)
        if self.m:
            s += self.state_coupling @ self._state_solution(omega)
        for element in self.frequency_dependent:
            s += element.dynamic_stiffness_change(omega)
        return s

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """H (n_freq, n_out, n_in) complex from the inputs to the outputs, by direct solution.

        One factorisation of S(omega) per frequency, solved for the inputs or, when there are
        fewer outputs, for the transposed system S^T Y = C^T (H = Y^T B); sparse LU (SuperLU)
        when S is large and sparse, dense LAPACK otherwise. The element states enter as the
        block G Z(omega) on the rows where G and the columns where E or F are non-zero."""
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        n_out, n_in = len(self.outputs), len(self.inputs)
        h = np.zeros((omega.size, n_out, n_in), dtype=complex)
        if n_out == 0 or n_in == 0:
            return h
        b = self.input_matrix.astype(complex)
        filled = np.count_nonzero(self.stiffness) + np.count_nonzero(self.mass) + np.count_nonzero(self.damping)
        sparse = self.n >= SPARSE_MIN_SIZE and filled < SPARSE_MAX_DENSITY * self.n ** 2
        m_, d_, k_ = ((csc_matrix(a) for a in (self.mass, self.damping, self.stiffness)) if sparse
                      else (self.mass, self.damping, self.stiffness))
        rows = np.flatnonzero(np.any(self.state_coupling != 0.0, axis=1))
        cols = np.flatnonzero(np.any((self.state_from_position != 0.0) | (self.state_from_velocity != 0.0), axis=0))
        for i, w in enumerate(omega):
            s = k_ + 1j * w * d_ - w ** 2 * m_
            c = self.output_position + 1j * w * self.output_velocity - w ** 2 * self.output_acceleration
            if self.m:
                lhs = 1j * w * np.eye(self.m) - self.state_rates
                z = np.linalg.solve(lhs, self.state_from_position[:, cols] + 1j * w * self.state_from_velocity[:, cols])
                block = self.state_coupling[rows] @ z
                if sparse:
                    r, q = np.meshgrid(rows, cols, indexing="ij")
                    s = s + coo_matrix((block.ravel(), (r.ravel(), q.ravel())), shape=s.shape)
                else:
                    s[np.ix_(rows, cols)] += block
                c[:, cols] += self.output_state @ z
            for element in self.frequency_dependent:
                s = s + element.dynamic_stiffness_change(w)
            for output in self.frequency_dependent_outputs:
                c[self.outputs.index(output.output)] += output.output_change(w)
            if sparse:
                lu = splu(csc_matrix(s))
                h[i] = c @ lu.solve(b) if n_in <= n_out else lu.solve(np.ascontiguousarray(c.T), trans="T").T @ b
            else:
                h[i] = c @ np.linalg.solve(s, b) if n_in <= n_out else np.linalg.solve(s.T, c.T).T @ b
        return h

    def _block(self, matrix: np.ndarray, rows: int, columns: int) -> np.ndarray:
        """An input or output matrix as (rows, columns); the empty default (0, 0) of a system
        without inputs or outputs becomes the zero-width block of its size."""
        if matrix.size == 0:
            return np.zeros((rows, columns))
        return matrix

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """A, B, C, D over the state [x, x', z] (M must be regular); B has a column per input and C
        a row per output (none: zero-width blocks)."""
        n, m = self.n, self.m
        n_in, n_out = len(self.inputs), len(self.outputs)
        b_in = self._block(self.input_matrix, n, n_in)
        cx, cv = self._block(self.output_position, n_out, n), self._block(self.output_velocity, n_out, n)
        ca, cz = self._block(self.output_acceleration, n_out, n), self._block(self.output_state, n_out, m)
        minv = np.linalg.inv(self.mass)
        a = np.zeros((2 * n + m, 2 * n + m))
        a[:n, n:2 * n] = np.eye(n)
        a[n:2 * n, :n] = -minv @ self.stiffness
        a[n:2 * n, n:2 * n] = -minv @ self.damping
        a[n:2 * n, 2 * n:] = -minv @ self.state_coupling
        a[2 * n:, :n] = self.state_from_position
        a[2 * n:, n:2 * n] = self.state_from_velocity
        a[2 * n:, 2 * n:] = self.state_rates
        b = np.zeros((2 * n + m, n_in))
        b[n:2 * n] = minv @ b_in
        c = np.hstack([cx - ca @ minv @ self.stiffness, cv - ca @ minv @ self.damping,
                       cz - ca @ minv @ self.state_coupling])
        d = ca @ minv @ b_in
        return a, b, c, d
