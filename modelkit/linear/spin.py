"""Spinning bodies in non-rotating coordinates: the generator of a body's rotation about its spin
axis, and the whirl direction of a mode.

A body spins when its angular velocity w0 (body frame) at the operating point exceeds
SPINNING_RAD_S. Its spin axis a passes through its centre of mass c along the principal axis of
inertia (about c) that carries the largest part of w0 (the projection of w0 on that eigenspace:
the symmetry axis of a rotor, even when a little nutation of the settled state tilts w0), and
its speed is Omega = a . w0. Turning the body's displacement field u(x) about that axis by a
small angle phi changes it by phi G u with

    G u = a x u(x) - (grad u) (a x (x - c))

(the field is turned and carried round the axis). On the linear coordinates (linearize.py) of a
rigid body, u = rho + theta x x about its centre of mass, G is the generator
    rho -> a x rho,  theta -> a x theta;
on a flexible body (frame origin o, c relative to it) rho -> a x rho - (a x c) x theta as well,
and on its modal coordinates q (u = Phi q) the matrix L with Phi L = G Phi, which exists when the
body is axisymmetric about a (the turned mode shapes are again mode shapes). The floating frame
of a flexible body turns with the spin, so its modal coordinates do: q = exp(-Omega t L) q~ with
q~ the deformation in the non-rotating axes of the operating instant. In q~ the equations of an
axisymmetric body do not depend on time, like those of the frame increments in frozen axes, and
linearize.py writes the model in them (Genta, Dynamics of Rotating Systems, 2005:
the fixed-frame model of an axisymmetric rotor, as ROSS's finite elements).

Identification of L from the body's data (exact for an axisymmetric body): L is skew-symmetric
in the mass metric and commutes with M_qq^-1 K_qq, so in the free modes V (V^T M_qq V = I) it is
block-diagonal over groups of (nearly) equal frequency (pairs of bending modes; zero on single
axial and torsional modes, which turn into themselves). Within a group it follows from the rows
A of Phi that the body's data give: the translations and rotations of its marker nodes on the
axis (G turns them as vectors), and the integrals ct = int rho phi dV and
cr_c = int rho (x - c) x phi dV (turned as vectors too): A V_g X = (a x A) V_g by least squares,
X made skew. The residual relative to |A V_g| tells whether the body is axisymmetric
(AXISYMMETRIC; so must its inertia be about a). A body that is not, or whose groups the rows do
not determine, keeps its modal coordinates in its own turning axes (L = 0): its model is that of
the operating instant.

Whirl direction: for a mode shape v and the body's rows, Im(v^H M G v) is (up to the factor
omega / 2) the mean angular momentum about a of the mode's motion; its sign against the spin is
the whirl direction, +1 forward, -1 backward (ROSS's `whirl_direction`), 0 when the body does not
move round the axis in the mode (axial, torsional) or moves on a line.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from modelkit.flex.invariants import skew
from modelkit.linear import coordinates as coords
from modelkit.linear.linear_system import LinearSystem, SpinningBody
from modelkit.linear.operating_point import OperatingPoint
from modelkit.mbs.assembly import Assembly
from modelkit.mbs.rotations import quat_to_matrix

SPINNING_RAD_S = 1e-6  # angular speed (rad/s) above which a body spins
DEGENERATE = 1e-3  # free modes whose angular frequencies differ by less than this share form a group
AXISYMMETRIC = 1e-6  # relative residual of the identification (and asymmetry of the inertia) of an axisymmetric body
ON_AXIS = 1e-9  # distance of a node from the spin axis (relative to max(1 m, |x|)) below which it is on it
# share of a mode's kinetic energy below which the spinning body does not move round its axis,
# and |sense| / that motion below which its orbit is a line (no direction)
NO_WHIRL = 1e-3


def _rotation(quat: np.ndarray) -> np.ndarray:
    r = np.zeros((3, 3))
    quat_to_matrix(np.ascontiguousarray(quat, dtype=float), r)
    return r


def modal_generator(m_qq: np.ndarray, k_qq: np.ndarray, rows: np.ndarray,
                    turned: np.ndarray) -> tuple[np.ndarray, bool]:
    """L (n, n) with rows @ L = turned (module docstring), and whether the rows determine it
    exactly (every group of equal frequencies identified with a residual below AXISYMMETRIC).

    rows: (r, n) quantities of the modes that turn as vectors (node translations and rotations on
    the axis, ct, cr about the axis); turned: (r, n) the same quantities with a x applied."""
    n = m_qq.shape[0]
    lam, v = scipy.linalg.eigh(0.5 * (k_qq + k_qq.T), 0.5 * (m_qq + m_qq.T))
    omega = np.sqrt(np.clip(lam, 0.0, None))
    x = np.zeros((n, n))
    exact = True
    start = 0
    while start < n:
        stop = start + 1
        while stop < n and omega[stop] - omega[start] <= DEGENERATE * max(omega[stop], 1e-12):
            stop += 1
        group = slice(start, stop)
        start = stop
        a_g, b_g = rows @ v[:, group], turned @ v[:, group]
        solution, _, rank, _ = np.linalg.lstsq(a_g, b_g, rcond=1e-8)
        block = 0.5 * (solution - solution.T)
        scale = max(float(np.linalg.norm(a_g)), 1e-300)  # |b_g| <= |a_g|: a x turns, it does not stretch
        if rank < a_g.shape[1] or np.linalg.norm(a_g @ block - b_g) > AXISYMMETRIC * scale:
            exact = False
        x[group, group] = block
    return v @ x @ v.T @ m_qq, exact


def _inertia_axisymmetric(inertia_c: np.ndarray, axis: np.ndarray) -> bool:
    """The inertia about the centre of mass has `axis` as principal axis with equal transverse moments."""
    p = np.eye(3) - np.outer(axis, axis)
    transverse = p @ inertia_c @ p
    equal = 0.5 * np.trace(transverse) * p
    scale = max(float(np.linalg.norm(inertia_c)), 1e-300)
    return bool(np.linalg.norm(inertia_c @ axis - (axis @ inertia_c @ axis) * axis) <= AXISYMMETRIC * scale
                and np.linalg.norm(transverse - equal) <= AXISYMMETRIC * scale)


def spin_axis(inertia_c: np.ndarray, w0: np.ndarray) -> np.ndarray:
    """The unit spin axis (body frame) of a body with inertia `inertia_c` about its centre of mass
    turning at w0 (module docstring)."""
    moments, axes = np.linalg.eigh(0.5 * (inertia_c + inertia_c.T))
    scale = max(float(np.abs(moments).max()), 1e-300)
    best = np.zeros(3)
    for moment in moments:
        space = axes[:, np.abs(moments - moment) <= AXISYMMETRIC * scale]
        part = space @ (space.T @ w0)
        if np.linalg.norm(part) > np.linalg.norm(best):
            best = part
    return best / np.linalg.norm(best)


def _flexible_com(assembly: Assembly, f: int) -> tuple[np.ndarray, np.ndarray]:
    """Centre of mass (relative to the frame origin) and inertia about it of flexible body f."""
    flex = assembly.flexible
    mass = float(flex.mass[f])
    com = flex.first_moment[f] / mass
    return com, flex.inertia[f] - mass * (com @ com * np.eye(3) - np.outer(com, com))


def _flexible_generator(assembly: Assembly, f: int, axis: np.ndarray) -> tuple[np.ndarray, bool]:
    """(L, the rows determine it exactly) of flexible body f."""
    flex = assembly.flexible
    n, mo, qo = int(flex.n[f]), int(flex.mo[f]), int(flex.qo[f])
    m_qq = flex.m_qq[mo:mo + n * n].reshape(n, n)
    k_qq = flex.k_qq[mo:mo + n * n].reshape(n, n)
    com = _flexible_com(assembly, f)[0]
    ct = flex.ct[:, qo:qo + n]
    cr_com = flex.cr[:, qo:qo + n] - skew(com) @ ct  # int rho (x - c) x phi dV
    rows = [ct, cr_com]
    for j in np.flatnonzero(flex.node_flex == f):
        arm = flex.node_x[j] - com
        if np.linalg.norm(np.cross(arm, axis)) > ON_AXIS * max(1.0, float(np.linalg.norm(flex.node_x[j]))):
            continue  # a node off the axis goes round it: not a vector that turns in place
        phi = flex.node_phi[flex.node_po[j]:flex.node_po[j] + 6 * n].reshape(6, n)
        rows.append(phi[:3])
        if flex.node_rotates[j]:
            rows.append(phi[3:])
    a = skew(axis)
    return modal_generator(m_qq, k_qq, np.vstack(rows), np.vstack([a @ r for r in rows]))


def rigid_body_generator(axis_global: np.ndarray, axis_body: np.ndarray) -> np.ndarray:
    """(6, 6) G on [translation (global), rotation increment (body axes)] of a body turned about
    its spin axis through the point its translations are of."""
    g = np.zeros((6, 6))
    g[:3, :3] = skew(axis_global)
    g[3:, 3:] = skew(axis_body)
    return g


def _spin_angle(initial: np.ndarray, now: np.ndarray, axis: np.ndarray) -> float:
    """Angle (rad) about the body axis `axis` of the rotation from orientation `initial` to `now`."""
    relative = _rotation(initial).T @ _rotation(now)
    sine = 0.5 * axis @ np.array([relative[2, 1] - relative[1, 2], relative[0, 2] - relative[2, 0],
                                  relative[1, 0] - relative[0, 1]])
    return float(np.arctan2(sine, 0.5 * (np.trace(relative) - 1.0)))


def spinning_bodies(assembly: Assembly, point: OperatingPoint) -> tuple[SpinningBody, ...]:
    """The bodies spinning at `point`, fastest first, with their generators G over the
    coordinates of modelkit.linear.linearize (module docstring)."""
    nb = assembly.n_bodies
    n = 6 * nb + assembly.n_modal
    flex = assembly.flexible
    flexible = {int(b): f for f, b in enumerate(flex.body)}
    bodies = {b.path: b for b in assembly.system.bodies}
    found = []
    for b, path in enumerate(assembly.body_paths):
        w0 = point.u[6 * b + 3:6 * b + 6]
        if np.linalg.norm(w0) <= SPINNING_RAD_S:
            continue
        if b in flexible:
            com, inertia_c = _flexible_com(assembly, flexible[b])
        else:
            com, inertia_c = np.zeros(3), np.asarray(bodies[path].inertia, dtype=float)
        axis = spin_axis(inertia_c, w0)
        axisymmetric = _inertia_axisymmetric(inertia_c, axis)
        rot = _rotation(point.quat[b])
        g = np.zeros((n, n))
        t, r = slice(6 * b, 6 * b + 3), slice(6 * b + 3, 6 * b + 6)
        g[6 * b:6 * b + 6, 6 * b:6 * b + 6] = rigid_body_generator(rot @ axis, axis)
        if b in flexible:
            f = flexible[b]
            g[t, r] = -rot @ skew(np.cross(axis, com))
            q = slice(6 * nb + int(flex.qo[f]), 6 * nb + int(flex.qo[f]) + int(flex.n[f]))
            modal, exact = _flexible_generator(assembly, f, axis)
            axisymmetric = axisymmetric and exact
            if axisymmetric:  # else its modal coordinates stay in its own axes: the model of the instant
                g[q, q] = modal
        angle = _spin_angle(assembly.quat0[b], point.quat[b], axis)
        found.append(SpinningBody(path, float(axis @ w0), tuple(float(c) for c in rot @ axis), angle, g,
                                  axisymmetric))
    return tuple(sorted(found, key=lambda s: -s.speed))


def modal_turn_rate(spinning: tuple[SpinningBody, ...], n_rigid: int, n: int) -> np.ndarray:
    """T (n, n) = Omega L over the modal coordinates (from n_rigid on) of the spinning flexible
    bodies, zero elsewhere: their modal velocities are q' = q~' - T q~ in the non-rotating modal
    coordinates q~."""
    turn = np.zeros((n, n))
    for s in spinning:
        turn[n_rigid:, n_rigid:] += s.speed * s.generator[n_rigid:, n_rigid:]
    return turn


def body_rows(system: LinearSystem, body: str) -> np.ndarray:
    """Indices of the coordinates of `body` (rigid-body and modal)."""
    return np.array([i for i, c in enumerate(system.coordinates) if coords.split(c)[0] == body], dtype=int)


def in_initial_axes(system: LinearSystem, shapes: np.ndarray) -> np.ndarray:
    """The shapes (n, k) with the rotation increments and modal coordinates of each spinning body,
    which are in its axes of the operating instant, turned into its initial axes by
    exp(angle G): comparable between operating points (the MAC over speed). The translations
    are global already."""
    out = shapes.astype(complex)
    for spin in system.spinning:
        turning = [i for i in body_rows(system, spin.body)
                   if coords.split(system.coordinates[i])[1] not in coords.RIGID_KINDS[:3]]
        out[turning] = scipy.linalg.expm(spin.angle * spin.generator[np.ix_(turning, turning)]) @ shapes[turning]
    return out


def whirl_directions(system: LinearSystem, shapes: np.ndarray) -> np.ndarray:
    """(k,) +1 forward, -1 backward, 0 none: the whirl of the fastest spinning body of `system`
    in each mode shape (columns of `shapes`, of eigenvalues with Im > 0); all 0 without one."""
    direction = np.zeros(shapes.shape[1], dtype=int)
    if not system.spinning or shapes.shape[1] == 0:
        return direction
    spin = system.spinning[0]
    rows = body_rows(system, spin.body)
    m_b = system.mass[np.ix_(rows, rows)]
    v = shapes[rows]
    turned = spin.generator[np.ix_(rows, rows)] @ v
    sense = np.imag(np.einsum("ik,ij,jk->k", np.conj(v), m_b, turned))
    moving = np.real(np.einsum("ik,ij,jk->k", np.conj(turned), m_b, turned))
    total = np.real(np.einsum("ik,ij,jk->k", np.conj(shapes), system.mass, shapes))
    direction[:] = np.sign(sense).astype(int)
    direction[(moving <= NO_WHIRL * total) | (np.abs(sense) <= NO_WHIRL * moving)] = 0
    return direction
