"""Hand-written transfer-matrix method (TMM) for free-free stepped shafts with rigid disks, as an
independent check of the FE beam builder (modelkit.flex.beam) and the bundled beam bodies.

Bending: a Timoshenko beam (Timoshenko 1921; e.g. Han, Benaroya & Wei, "Dynamics of transversely
vibrating beams using four engineering theories", J. Sound Vib. 225 (1999) 935-988), state
(w, theta, M, Q) with w' = theta - Q / (k G A), theta' = M / EI, M' = Q - rho I w^2 theta,
Q' = mu w^2 w (Q = -k G A (w' - theta) in this sign convention; k G A = inf gives the Rayleigh
beam: Euler-Bernoulli stiffness plus the sections' rotary inertia); a disk of mass m and diametral
inertia J adds m w^2 w to Q and -J w^2 theta to M; free ends: M = Q = 0. (The same field matrix with
w = M = 0 at both ends gives 1030.04 Hz for a simply supported 410 x 90 mm steel shaft with
Cowper's k, the root of Timoshenko's closed-form frequency equation for sin(pi x / L).)
Torsion: state (phi, T) with phi' = T / (G J), T' = -rho Ip w^2 phi; a disk of polar inertia J adds
-J w^2 phi to T; free ends: T = 0. Field matrices are matrix exponentials of the uniform pieces
(exact), so only the root search approximates. See e.g. Pestel & Leckie, Matrix Methods in
Elastomechanics (1963), or for wheelsets P. Liu, H. Liu, Q. Wu, "Estimation of wheelset natural
vibration characteristics based on transfer matrix method with various elastic beam models",
Shock and Vibration 2021, 9973421.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sl
from scipy.optimize import brentq


@dataclass(frozen=True)
class Piece:
    """A uniform piece: length (m), EI (N m^2), GJ (N m^2), mu (kg/m), rotary inertia per length
    about a diameter and about the axis (kg m), shear stiffness k G A (N; inf: no shear deformation)."""

    length: float
    ei: float
    gj: float
    mu: float
    rho_i: float
    rho_ip: float
    kga: float = math.inf


@dataclass(frozen=True)
class Disk:
    """A rigid disk at x (m): mass (kg), diametral and polar inertia (kg m^2)."""

    x: float
    mass: float
    diametral: float
    polar: float


def _split(pieces: Sequence[Piece], x0: float, disks: Sequence[Disk]) -> list[tuple[str, object]]:
    """The pieces cut at the disks, in axial order: ("piece", Piece) and ("disk", Disk) items."""
    items: list[tuple[str, object]] = []
    todo = sorted(disks, key=lambda d: d.x)
    x = x0
    for p in pieces:
        end = x + p.length
        start = x
        while todo and todo[0].x <= end + 1e-12:
            d = todo.pop(0)
            if d.x - start > 1e-12:
                items.append(("piece", replace(p, length=d.x - start)))
            items.append(("disk", d))
            start = d.x
        if end - start > 1e-12:
            items.append(("piece", replace(p, length=end - start)))
        x = end
    return items


def _bending_det(omega: float, items) -> float:
    z = np.eye(4)[:, :2]  # start: (w, theta) free, M = Q = 0
    w2 = omega * omega
    for kind, it in items:
        if kind == "piece":
            a = np.array([[0, 1, 0, -1 / it.kga], [0, 0, 1 / it.ei, 0], [0, -it.rho_i * w2, 0, 1],
                          [it.mu * w2, 0, 0, 0]])
            z = sl.expm(a * it.length) @ z
        else:
            p = np.eye(4)
            p[3, 0] = it.mass * w2
            p[2, 1] = -it.diametral * w2
            z = p @ z
        z = z / np.max(np.abs(z))
    return float(np.linalg.det(z[2:, :]))


def _torsion_end(omega: float, items) -> float:
    z = np.array([1.0, 0.0])
    w2 = omega * omega
    for kind, it in items:
        if kind == "piece":
            a = np.array([[0, 1 / it.gj], [-it.rho_ip * w2, 0]])
            z = sl.expm(a * it.length) @ z
        else:
            z = np.array([z[0], z[1] - it.polar * w2 * z[0]])
    return float(z[1])


def _roots(f, f_max_hz: float, step_hz: float) -> list[float]:
    grid = np.arange(step_hz, f_max_hz, step_hz)
    values = [f(2 * math.pi * h) for h in grid]
    out = []
    for a, b, fa, fb in zip(grid, grid[1:], values, values[1:]):
        if fa == 0.0 or fa * fb < 0:
            out.append(brentq(lambda h: f(2 * math.pi * h), a, b, xtol=1e-9) if fa != 0.0 else a)
    return out


def bending_frequencies(pieces: Sequence[Piece], x0: float, disks: Sequence[Disk], f_max_hz: float,
                        step_hz: float = 0.5) -> list[float]:
    """Free-free bending natural frequencies (Hz) below f_max_hz."""
    items = _split(pieces, x0, disks)
    return _roots(lambda w: _bending_det(w, items), f_max_hz, step_hz)


def torsion_frequencies(pieces: Sequence[Piece], x0: float, disks: Sequence[Disk], f_max_hz: float,
                        step_hz: float = 0.5) -> list[float]:
    """Free-free torsional natural frequencies (Hz) below f_max_hz."""
    items = _split(pieces, x0, disks)
    return _roots(lambda w: _torsion_end(w, items), f_max_hz, step_hz)
