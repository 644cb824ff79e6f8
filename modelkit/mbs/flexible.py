"""Flexible bodies in the floating frame of reference (FFRF), with Craig-Bampton modes.

A point of a flexible body is at x_g = r + R (x + Phi(x) q) (seed 000, eq. 1-2). Generalised
velocities: the frame origin's velocity v (global), the frame's angular velocity w (body frame)
and the modal velocities q'. The kinetic energy and its invariants are those of
modelkit/flex/invariants.py (S = m c + C_t q, J(q) = J + sum_k q_k J1_k, C_r'(q) = C_r -
sum_k q_k g_k, H_ab the spin softening). Its Lagrange equations (Shabana, Dynamics of Multibody
Systems, 4th ed., ch. 5), kept to first order in q in the frame equations and to first order in
q in the modal equations (the spin softening is first order there although it comes from a
second-order term of the energy):

    m v'          - R S~ w'      + R C_t q''   = F                        - R (w x (w x S) + 2 w x C_t q')
    S~ R^T v'     + J(q) w'      + C_r' q''    = T_body + S x R^T g_m     - w x (J(q) w + C_r q') - sum_l q'_l J1_l w
    C_t^T R^T v'  + C_r'^T w'    + M_e q''     = Q_q - K_e q - D_e q'     + [1/2 w^T J1_k w]_k
                                                  - sum_a w_a (g_a - g_a^T) q' + sum_ab w_a w_b H_ab q

with F, T_body the loads of the markers on the body (a marker on an FE node moves with the node:
x_node = r + R (X + Phi_t q), frame R exp(Phi_r q)), Q_q = sum over nodes of Phi_t^T R^T F_node +
Phi_r^T R^T T_node, and gravity m g, S x R^T g m, C_t^T R^T g. The last two modal terms are the
gyroscopic coupling (with that of disks and beam sections) and the spin softening / stiffening
that a spinning rotor's whirl frequencies need.

`partial` inertia coupling (a body option, as ADAMS' "partial coupling" drops its invariants 5
and 9) leaves out the terms that are of second order in q and w together: the q-dependence of
C_r' (C_r' = C_r) and the last two modal terms. They cost n^2 per evaluation against n for the
rest, and on a body that does not spin they are of relative size |w| |g_a - g_a^T| / omega_1
against the elastic forces (3e-4 for the gear housing of the bundled ride: |w| < 0.05 rad/s,
|g| ~ 5, omega_1 = 2 pi 179 Hz). A rotor needs `full`.

Each FE node that carries a marker becomes a row of the shared body states (kinematics.py), so
the element kernels treat it like any other body; its loads are gathered into the flexible
body's generalised forces afterwards.
"""

from __future__ import annotations

from typing import NamedTuple

import numba as nb
import numpy as np

from modelkit.mbs.kinematics import BodyStates
from modelkit.mbs.rotations import JIT, exp_tuple, load3x3, mul, mul_tvec, mul_vec


class Flexible(NamedTuple):
    """Invariants of every flexible body, concatenated; body f owns q[qo[f]:qo[f] + n[f]]."""

    body: np.ndarray  # (nf,) free-body index of the floating frame
    qo: np.ndarray  # (nf,) offset of its modal coordinates
    n: np.ndarray  # (nf,) number of modal coordinates
    mo: np.ndarray  # (nf,) offset of its n x n matrices in `mats` and of its g in `g`
    mass: np.ndarray  # (nf,)
    first_moment: np.ndarray  # (nf, 3)
    inertia: np.ndarray  # (nf, 3, 3) about the frame origin
    ct: np.ndarray  # (3, nq)
    cr: np.ndarray  # (3, nq)
    j1: np.ndarray  # (6, nq) dJ/dq_k (symmetric): xx, yy, zz, xy, xz, yz, each a row over the modes
    m_qq: np.ndarray  # (sum n^2,) row-major blocks
    k_qq: np.ndarray
    d_qq: np.ndarray
    modal_diagonal: np.ndarray  # (3, nq) the diagonals of M_qq, K_qq, D_qq
    g: np.ndarray  # (3 sum n^2,) blocks g[a] row-major, a = 0, 1, 2
    rates: np.ndarray  # (9 sum n^2,) per (k, l) of a body: g_a - g_a^T (a = x, y, z), H_xx H_yy H_zz H_xy H_xz H_yz
    node_flex: np.ndarray  # (nn,) flexible body of each node row
    node_x: np.ndarray  # (nn, 3) node position in the body frame
    node_po: np.ndarray  # (nn,) offset of the node's 6 x n shape block in node_phi
    node_phi: np.ndarray  # (sum 6 n,) row-major 6 x n blocks: translation (3), rotation (3)
    node_rotates: np.ndarray  # (nn,) bool: the node has rotation shapes (not a 3-DOF solid node)
    node_row0: int  # body-state row of node 0
    full_coupling: np.ndarray  # (nf,) bool: keep the terms of second order in q and w (else `partial`)
    diagonal: np.ndarray  # (nf,) bool: M_qq, K_qq, D_qq diagonal (mass-normalised modes)


@nb.njit(**JIT)
def shape_times(phi: np.ndarray, n: int, x: np.ndarray, y: np.ndarray, rotates: bool) -> tuple:
    """The six rows of a node's row-major 6 x n shape block times the n-vectors x and y
    (translation, then rotation, zero for a 3-DOF solid node): twelve independent sums over one
    pass of the block, which the compiler vectorises."""
    s0 = s1 = s2 = s3 = s4 = s5 = 0.0
    t0 = t1 = t2 = t3 = t4 = t5 = 0.0
    if rotates:
        for k in range(n):
            xk, yk = x[k], y[k]
            p0, p1, p2, p3, p4, p5 = phi[k], phi[n + k], phi[2 * n + k], phi[3 * n + k], phi[4 * n + k], phi[5 * n + k]
            s0 += p0 * xk
            s1 += p1 * xk
            s2 += p2 * xk
            s3 += p3 * xk
            s4 += p4 * xk
            s5 += p5 * xk
            t0 += p0 * yk
            t1 += p1 * yk
            t2 += p2 * yk
            t3 += p3 * yk
            t4 += p4 * yk
            t5 += p5 * yk
    else:
        for k in range(n):
            xk, yk = x[k], y[k]
            p0, p1, p2 = phi[k], phi[n + k], phi[2 * n + k]
            s0 += p0 * xk
            s1 += p1 * xk
            s2 += p2 * xk
            t0 += p0 * yk
            t1 += p1 * yk
            t2 += p2 * yk
    return (s0, s1, s2, s3, s4, s5), (t0, t1, t2, t3, t4, t5)


@nb.njit(**JIT)
def node_states(flex: Flexible, q: np.ndarray, u: np.ndarray, bodies: BodyStates) -> None:
    """Pose and velocity (global) of every FE node that carries a marker."""
    nb6 = u.shape[0] - q.shape[0]
    for j in range(flex.node_flex.shape[0]):
        f = flex.node_flex[j]
        b, qo, n, po = flex.body[f], flex.qo[f], flex.n[f], flex.node_po[j]
        phi, rotates = flex.node_phi[po:po + 6 * n], flex.node_rotates[j]
        (ux, uy, uz, tx, ty, tz), (vx, vy, vz, ox, oy, oz) = shape_times(phi, n, q[qo:qo + n], u[nb6 + qo:nb6 + qo + n],
                                                                          rotates)
        r = load3x3(bodies.rot, b)
        px, py, pz = flex.node_x[j, 0] + ux, flex.node_x[j, 1] + uy, flex.node_x[j, 2] + uz
        wx, wy, wz = u[6 * b + 3], u[6 * b + 4], u[6 * b + 5]
        # body-frame velocity of the node relative to the origin: w x p + Phi_t q'
        rvx, rvy, rvz = wy * pz - wz * py + vx, wz * px - wx * pz + vy, wx * py - wy * px + vz
        row = flex.node_row0 + j
        gx, gy, gz = mul_vec(r, px, py, pz)
        bodies.pos[row, 0] = bodies.pos[b, 0] + gx
        bodies.pos[row, 1] = bodies.pos[b, 1] + gy
        bodies.pos[row, 2] = bodies.pos[b, 2] + gz
        gx, gy, gz = mul_vec(r, rvx, rvy, rvz)
        bodies.vel[row, 0] = u[6 * b] + gx
        bodies.vel[row, 1] = u[6 * b + 1] + gy
        bodies.vel[row, 2] = u[6 * b + 2] + gz
        gx, gy, gz = mul_vec(r, wx + ox, wy + oy, wz + oz)
        bodies.omega[row, 0], bodies.omega[row, 1], bodies.omega[row, 2] = gx, gy, gz
        frame = mul(r, exp_tuple(tx, ty, tz)) if rotates else r
        for i in range(3):
            for c in range(3):
                bodies.rot[row, i, c] = frame[3 * i + c]


@nb.njit(**JIT)
def generalised_forces(flex: Flexible, q: np.ndarray, u: np.ndarray, gravity: np.ndarray, bodies: BodyStates,
                       q_out: np.ndarray) -> None:
    """Add the node loads, gravity, elastic, damping and quadratic-velocity terms of every
    flexible body to q_out (rigid part: force global, torque body frame; then modal forces)."""
    nb6 = u.shape[0] - q.shape[0]
    for j in range(flex.node_flex.shape[0]):  # node loads, gathered onto their bodies
        f = flex.node_flex[j]
        b, qo, n, po = flex.body[f], flex.qo[f], flex.n[f], flex.node_po[j]
        row = flex.node_row0 + j
        fx, fy, fz = bodies.force[row, 0], bodies.force[row, 1], bodies.force[row, 2]
        tx, ty, tz = bodies.torque[row, 0], bodies.torque[row, 1], bodies.torque[row, 2]
        r = load3x3(bodies.rot, b)
        bfx, bfy, bfz = mul_tvec(r, fx, fy, fz)
        btx, bty, btz = mul_tvec(r, tx, ty, tz)
        # the node's deformed position x + Phi_t q in the body frame, from its pose (node_states)
        px, py, pz = mul_tvec(r, bodies.pos[row, 0] - bodies.pos[b, 0], bodies.pos[row, 1] - bodies.pos[b, 1],
                              bodies.pos[row, 2] - bodies.pos[b, 2])
        k6 = 6 * b
        q_out[k6] += fx
        q_out[k6 + 1] += fy
        q_out[k6 + 2] += fz
        q_out[k6 + 3] += py * bfz - pz * bfy + btx
        q_out[k6 + 4] += pz * bfx - px * bfz + bty
        q_out[k6 + 5] += px * bfy - py * bfx + btz
        phi = flex.node_phi[po:po + 6 * n]
        modal = q_out[nb6 + qo:nb6 + qo + n]
        if flex.node_rotates[j]:
            for k in range(n):
                modal[k] += (phi[k] * bfx + phi[n + k] * bfy + phi[2 * n + k] * bfz
                             + phi[3 * n + k] * btx + phi[4 * n + k] * bty + phi[5 * n + k] * btz)
        else:  # a 3-DOF solid node: no rotation shapes
            for k in range(n):
                modal[k] += phi[k] * bfx + phi[n + k] * bfy + phi[2 * n + k] * bfz
    for f in range(flex.body.shape[0]):
        b, qo, n, mo = flex.body[f], flex.qo[f], flex.n[f], flex.mo[f]
        r = load3x3(bodies.rot, b)
        m = flex.mass[f]
        wx, wy, wz = u[6 * b + 3], u[6 * b + 4], u[6 * b + 5]
        # S = m c + C_t q, C_t q', C_r q', J1 q = sum_k q_k J1_k, J1 q' (body frame)
        (sx, sy, sz), (cvx, cvy, cvz), (crx, cry, crz), jq, jv = frame_sums(flex, f, q, u[nb6 + qo:nb6 + qo + n])
        gbx, gby, gbz = mul_tvec(r, gravity[0], gravity[1], gravity[2])
        # translation: m g - R (w x (w x S) + 2 w x C_t q')
        ax, ay, az = wy * sz - wz * sy, wz * sx - wx * sz, wx * sy - wy * sx  # w x S
        hx = wy * az - wz * ay + 2.0 * (wy * cvz - wz * cvy)
        hy = wz * ax - wx * az + 2.0 * (wz * cvx - wx * cvz)
        hz = wx * ay - wy * ax + 2.0 * (wx * cvy - wy * cvx)
        gx, gy, gz = mul_vec(r, hx, hy, hz)
        k6 = 6 * b
        q_out[k6] += m * gravity[0] - gx
        q_out[k6 + 1] += m * gravity[1] - gy
        q_out[k6 + 2] += m * gravity[2] - gz
        # rotation: S x (R^T g) - w x (J(q) w + C_r q') - (J1 q') w
        hx, hy, hz = inertia_times(flex, f, jq, wx, wy, wz)
        hx, hy, hz = hx + crx, hy + cry, hz + crz
        cx, cy, cz = symmetric_times(jv, wx, wy, wz)
        q_out[k6 + 3] += sy * gbz - sz * gby - (wy * hz - wz * hy) - cx
        q_out[k6 + 4] += sz * gbx - sx * gbz - (wz * hx - wx * hz) - cy
        q_out[k6 + 5] += sx * gby - sy * gbx - (wx * hy - wy * hx) - cz
        # modes: C_t^T R^T g - K q - D q' + 1/2 w^T J1_k w - sum_a w_a (g_a - g_a^T) q' + sum_ab w_a w_b H_ab q
        # (partial coupling drops the last two sums, the terms of second order in q and w)
        wxx, wyy, wzz = 0.5 * wx * wx, 0.5 * wy * wy, 0.5 * wz * wz
        wxy, wxz, wyz = wx * wy, wx * wz, wy * wz
        full, diagonal = flex.full_coupling[f], flex.diagonal[f]
        ct, j1, kd, dd = flex.ct, flex.j1, flex.modal_diagonal[1], flex.modal_diagonal[2]
        modal = q_out[nb6 + qo:nb6 + qo + n]
        for k in range(n):
            i = qo + k
            value = (ct[0, i] * gbx + ct[1, i] * gby + ct[2, i] * gbz
                     + j1[0, i] * wxx + j1[1, i] * wyy + j1[2, i] * wzz + j1[3, i] * wxy + j1[4, i] * wxz + j1[5, i] * wyz)
            if diagonal:
                value -= kd[i] * q[i] + dd[i] * u[nb6 + i]
            modal[k] += value
        if full or not diagonal:
            r9 = flex.rates
            wxx, wyy, wzz, wxy, wxz, wyz = 2.0 * wxx, 2.0 * wyy, 2.0 * wzz, 2.0 * wxy, 2.0 * wxz, 2.0 * wyz
            for k in range(n):
                value = 0.0
                for l in range(n):
                    kl = mo + k * n + l
                    ql, vl = q[qo + l], u[nb6 + qo + l]
                    if not diagonal:
                        value -= flex.k_qq[kl] * ql + flex.d_qq[kl] * vl
                    if full:
                        c = 9 * kl
                        gyro = wx * r9[c] + wy * r9[c + 1] + wz * r9[c + 2]
                        spin = (wxx * r9[c + 3] + wyy * r9[c + 4] + wzz * r9[c + 5]
                                + wxy * r9[c + 6] + wxz * r9[c + 7] + wyz * r9[c + 8])
                        value += spin * ql - gyro * vl
                modal[k] += value
        # the floating frame's own row carries the loads of markers not on FE nodes; the rigid
        # body loop of forces.evaluate adds them (with m g and w x J w for rigid bodies only).


@nb.njit(**JIT)
def frame_sums(flex: Flexible, f: int, q: np.ndarray, v: np.ndarray) -> tuple:
    """One pass over the modes of body f: S = m c + C_t q, C_t v, C_r v and the six components
    (xx, yy, zz, xy, xz, yz) of sum_k q_k J1_k and of sum_k v_k J1_k (body frame), for the modal
    coordinates q (all bodies) and a modal vector v of body f (velocities or accelerations)."""
    qo = flex.qo[f]
    ct, cr, j1 = flex.ct, flex.cr, flex.j1
    s0, s1, s2 = flex.first_moment[f, 0], flex.first_moment[f, 1], flex.first_moment[f, 2]
    c0 = c1 = c2 = r0 = r1 = r2 = 0.0
    a0 = a1 = a2 = a3 = a4 = a5 = 0.0
    b0 = b1 = b2 = b3 = b4 = b5 = 0.0
    for k in range(flex.n[f]):
        i = qo + k
        qk, vk = q[i], v[k]
        s0 += ct[0, i] * qk
        s1 += ct[1, i] * qk
        s2 += ct[2, i] * qk
        c0 += ct[0, i] * vk
        c1 += ct[1, i] * vk
        c2 += ct[2, i] * vk
        r0 += cr[0, i] * vk
        r1 += cr[1, i] * vk
        r2 += cr[2, i] * vk
        a0 += j1[0, i] * qk
        a1 += j1[1, i] * qk
        a2 += j1[2, i] * qk
        a3 += j1[3, i] * qk
        a4 += j1[4, i] * qk
        a5 += j1[5, i] * qk
        b0 += j1[0, i] * vk
        b1 += j1[1, i] * vk
        b2 += j1[2, i] * vk
        b3 += j1[3, i] * vk
        b4 += j1[4, i] * vk
        b5 += j1[5, i] * vk
    return (s0, s1, s2), (c0, c1, c2), (r0, r1, r2), (a0, a1, a2, a3, a4, a5), (b0, b1, b2, b3, b4, b5)


@nb.njit(**JIT)
def symmetric_times(j: tuple, x: float, y: float, z: float) -> tuple:
    """A symmetric 3 x 3 matrix given by (xx, yy, zz, xy, xz, yz) times the vector (x, y, z)."""
    return (j[0] * x + j[3] * y + j[4] * z, j[3] * x + j[1] * y + j[5] * z, j[4] * x + j[5] * y + j[2] * z)


@nb.njit(**JIT)
def inertia_times(flex: Flexible, f: int, jq: tuple, wx: float, wy: float, wz: float) -> tuple:
    """J(q) w with J(q) = J + J1 q, J1 q = sum_k q_k J1_k given by its six components (frame_sums)."""
    j = flex.inertia[f]
    dx, dy, dz = symmetric_times(jq, wx, wy, wz)
    return (j[0, 0] * wx + j[0, 1] * wy + j[0, 2] * wz + dx, j[1, 0] * wx + j[1, 1] * wy + j[1, 2] * wz + dy,
            j[2, 0] * wx + j[2, 1] * wy + j[2, 2] * wz + dz)


@nb.njit(**JIT)
def mass_times(flex: Flexible, q: np.ndarray, quat_rot: np.ndarray, w: np.ndarray, out: np.ndarray,
               nb6: int) -> None:
    """out += M(q) w for the rows of every flexible body (rigid part and modes)."""
    for f in range(flex.body.shape[0]):
        b, qo, n, mo = flex.body[f], flex.qo[f], flex.n[f], flex.mo[f]
        r = load3x3(quat_rot, b)
        k6 = 6 * b
        ax, ay, az = w[k6], w[k6 + 1], w[k6 + 2]
        alx, aly, alz = w[k6 + 3], w[k6 + 4], w[k6 + 5]
        wq = w[nb6 + qo:nb6 + qo + n]
        # S = m c + C_t q, C_t q'', C_r q'', J1 q
        (sx, sy, sz), (cqx, cqy, cqz), (crx, cry, crz), jq, _ = frame_sums(flex, f, q, wq)
        full = flex.full_coupling[f]
        # C_r' = C_r - sum_k q_k g_k: column l of row a is C_r[a, l] - p_a[l], p_a = g_a^T q
        # (partial coupling: C_r' = C_r)
        p = np.zeros((3, n if full else 0))
        if full:
            nn = flex.m_qq.shape[0]
            for k in range(n):
                qk = q[qo + k]
                for l in range(n):
                    kl = mo + k * n + l
                    p[0, l] += qk * flex.g[kl]
                    p[1, l] += qk * flex.g[nn + kl]
                    p[2, l] += qk * flex.g[2 * nn + kl]
            for l in range(n):
                crx -= p[0, l] * wq[l]
                cry -= p[1, l] * wq[l]
                crz -= p[2, l] * wq[l]
        # translation: m a - R S~ alpha + R C_t q''
        bx = -(sy * alz - sz * aly) + cqx
        by = -(sz * alx - sx * alz) + cqy
        bz = -(sx * aly - sy * alx) + cqz
        gx, gy, gz = mul_vec(r, bx, by, bz)
        m = flex.mass[f]
        out[k6] += m * ax + gx
        out[k6 + 1] += m * ay + gy
        out[k6 + 2] += m * az + gz
        # rotation: S~ R^T a + J(q) alpha + C_r' q''
        lx, ly, lz = mul_tvec(r, ax, ay, az)
        jx, jy, jz = inertia_times(flex, f, jq, alx, aly, alz)
        out[k6 + 3] += sy * lz - sz * ly + jx + crx
        out[k6 + 4] += sz * lx - sx * lz + jy + cry
        out[k6 + 5] += sx * ly - sy * lx + jz + crz
        # modes: C_t^T R^T a + C_r'^T alpha + M_e q''
        diagonal = flex.diagonal[f]
        ct, cr, md = flex.ct, flex.cr, flex.modal_diagonal[0]
        modal = out[nb6 + qo:nb6 + qo + n]
        for k in range(n):
            i = qo + k
            value = ct[0, i] * lx + ct[1, i] * ly + ct[2, i] * lz + cr[0, i] * alx + cr[1, i] * aly + cr[2, i] * alz
            if diagonal:
                value += md[i] * wq[k]
            modal[k] += value
        if full or not diagonal:
            for k in range(n):
                value = 0.0
                if full:
                    value -= p[0, k] * alx + p[1, k] * aly + p[2, k] * alz
                if not diagonal:
                    for l in range(n):
                        value += flex.m_qq[mo + k * n + l] * wq[l]
                modal[k] += value
