"""Tapered or cylindrical roller bearing: line contacts sliced along each roller (ISO/TS 16281:2008
= DIN 26281, seed 000, 5.2: sliced contact with clearance and a logarithmic roller profile;
Palmgren's line-contact law as quoted by Harris & Kotzalas, Rolling Bearing Analysis, 5th ed.,
ch. 6-7; seed 004: stiffness linearised by finite differences).

Frames, ring displacement q = (d, theta), cage state and load application as in
modelkit/mbs/elements/ball_bearing.py (seat frame A_o, `from` = shaft / inner ring, `to` = seat /
outer ring, z along the axis, the spin free).

Geometry (one effective contact angle a for both raceways; a = 0: cylindrical). Roller j at
psi_j = psi_c + 2 pi j / Z has the contact normal n = cos(a) e_r + sin(a) e_z and its inner
contact line through the point (d_m/2 - D/2 cos a) e_r - (D/2 sin a) e_z along
g = -sin(a) e_r + cos(a) e_z; slice k of n_s sits at t_k = -l/2 + (k + 1/2) l / n_s on that line
(point p_jk). Its approach is
    delta_jk = n . (d + theta x p_jk) - g_r cos(a) / 2 - c ln(1 / (1 - (2 t_k / l)^2)),
g_r the radial operating clearance (ISO 5753-1: the total radial play; negative: preload), c the
optional logarithmic crowning (Lundberg; ISO/TS 16281 reference profile c = 0.00035 D). A loaded
slice carries q_jk = k_s delta_jk^(10/9), k_s = K_n(l) / n_s, K_n Palmgren's roller constant
(modelkit/mbs/bearing_geometry.py), so that a uniformly compressed roller follows
delta = 2 * 3.84e-5 Q^0.9 / l^0.8 (mm, N). Damping: the bearing's `damping` split over the
loaded slices in proportion to their contact stiffness (as for the ball bearing).

With a > 0 the bearing carries the shaft's axial load toward +z only (the cone pushed along the
markers' z axis into the cup); its mirrored partner in an X or O arrangement has its markers
turned by 180 deg about x. The rib (flange) contact of a real tapered roller bearing and the
difference between cone and cup angle are not modelled: the load acts along n.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from modelkit.mbs import bearing_geometry as geo
from modelkit.mbs.elements.ball_bearing import NO_LOAD, apply_ring_load, ring_motion, ring_total
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.ninth_root import ninth_root
from modelkit.mbs.rotations import JIT

# params columns: Z, D, l, d_m, a, g_r, n_s, k_s, damping, cage ratio, crowning c, cos a, sin a,
# normal gap g_r cos(a) / 2, radial and axial position of the inner contact line centre
N_PARAMS = 16
INTERNAL_STATES = 1  # cage angle, rad, in the seat frame
# approach below which a slice has no contact (m): keeps zero and subnormal numbers out of
# ninth_root; such a slice would carry below 1e-330 N
CONTACT_FLOOR = 1e-300


def pack(properties: dict) -> list[float]:
    """Parameter row of one roller bearing from its family properties (SI)."""
    rollers = int(round(properties["rollers"]))
    d = properties["roller_diameter"]
    length = properties["roller_length"]
    dm = properties["pitch_diameter"]
    alpha = properties.get("contact_angle", 0.0)
    gr = properties.get("radial_clearance", 0.0)
    slices = int(round(properties.get("slices", 10)))
    crowning = properties.get("crowning", 0.0) or 0.0
    if rollers < 1 or slices < 1:
        raise ValueError("a roller bearing needs at least one roller and one slice")
    if not 0.0 < d < dm or length <= 0.0:
        raise ValueError("roller diameter and length must be positive, the diameter below the pitch diameter")
    if crowning < 0.0:
        raise ValueError("crowning must not be negative")
    ca, sa = math.cos(alpha), math.sin(alpha)
    return [float(rollers), d, length, dm, alpha, gr, float(slices), geo.slice_constant(length, slices),
            properties.get("damping", 0.0), geo.cage_ratio(d, dm, alpha), crowning, ca, sa, 0.5 * gr * ca,
            0.5 * dm - 0.5 * d * ca, -0.5 * d * sa]


@nb.njit(**JIT)
def ring_load(p: np.ndarray, dx: float, dy: float, dz: float, tx: float, ty: float, vx: float, vy: float, vz: float,
              wx: float, wy: float, cage: float) -> tuple:
    """Load of the rollers on the outer ring in the seat frame: (F, M), M about the inner-ring centre."""
    n = int(p[0])
    ns = int(p[6])
    length, ks, crown = p[2], p[7], p[10]
    nr, nz, gap, pr0, pz0 = p[11], p[12], p[13], p[14], p[15]
    step = 2.0 * math.pi / n
    cs, ss = math.cos(step), math.sin(step)
    cp, sp = math.cos(cage), math.sin(cage)
    w = length / ns
    half = 0.5 * length
    # the slice positions and their profile drop are the same for every roller: compute them once
    t_slice = np.empty(ns)
    drop = np.zeros(ns)
    for k in range(ns):
        t = -half + (k + 0.5) * w
        t_slice[k] = t
        if crown != 0.0:
            u = t / half
            drop[k] = crown * math.log(1.0 / (1.0 - u * u))
    lever0 = pr0 * nz - pz0 * nr
    acc = NO_LOAD
    for _ in range(n):
        tau = tx * sp - ty * cp
        tau_rate = wx * sp - wy * cp
        ur = dx * cp + dy * sp
        # approach without profile, linear along the roller: delta(t) = base + slope t
        base = nr * (ur - pz0 * tau) + nz * (dz + pr0 * tau) - gap
        slope = -tau  # (n_r^2 + n_z^2 = 1)
        if base + abs(slope) * half > 0.0:
            # sums over the loaded slices of load q, stiffness k and their first moments in t; the
            # lever about the ring centre is lever0 - t and the approach rate rate0 - t tau' along
            # the line, so one roller adds its slices in closed form
            s_q = s_qt = s_k = s_kt = s_ktt = 0.0
            for k in range(ns):  # without branches or calls, so that it vectorises
                t = t_slice[k]
                delta = base + slope * t - drop[k]
                loaded = delta > CONTACT_FLOOR
                r9 = ninth_root(delta if loaded else 1.0) if loaded else 0.0
                q = ks * delta * r9
                kk = (10.0 / 9.0) * ks * r9
                s_q += q
                s_qt += q * t
                s_k += kk
                s_kt += kk * t
                s_ktt += kk * t * t
            if s_k > 0.0:
                vr = vx * cp + vy * sp
                rate0 = nr * (vr - pz0 * tau_rate) + nz * (vz + pr0 * tau_rate)
                q_lever = lever0 * s_q - s_qt
                k_rate = rate0 * s_k - tau_rate * s_kt
                k_rate_lever = rate0 * lever0 * s_k - (rate0 + tau_rate * lever0) * s_kt + tau_rate * s_ktt
                fx, fy, fz, mx, my, gx, gy, gz, hx, hy, ksum = acc
                acc = (fx + s_q * nr * cp, fy + s_q * nr * sp, fz + s_q * nz, mx + q_lever * sp, my - q_lever * cp,
                       gx + k_rate * nr * cp, gy + k_rate * nr * sp, gz + k_rate * nz, hx + k_rate_lever * sp,
                       hy - k_rate_lever * cp, ksum + s_k)
        cp, sp = cp * cs - sp * ss, sp * cs + cp * ss
    return ring_total(acc, p[8])


@nb.njit(**JIT)
def forces(i_from: np.ndarray, i_to: np.ndarray, params: np.ndarray, out_row: np.ndarray, z_offset: np.ndarray,
           markers: Markers, bodies: BodyStates, z: np.ndarray, zdot: np.ndarray, elem_force: np.ndarray,
           elem_torque: np.ndarray) -> None:
    """Roller bearings from `from` (shaft, inner ring) to `to` (seat, outer ring); z[z_offset[e]] is
    the cage angle of bearing e, whose rate goes to zdot."""
    for e in range(i_from.shape[0]):
        i, j = i_from[e], i_to[e]
        p = params[e]
        (dx, dy, dz, tx, ty, vx, vy, vz, wx, wy, wz, ao, xi, yi, zi, xj, yj, zj) = ring_motion(i, j, markers, bodies)
        k = z_offset[e]
        zdot[k] = p[9] * wz
        f = ring_load(p, dx, dy, dz, tx, ty, vx, vy, vz, wx, wy, z[k])
        apply_ring_load(i, j, out_row[e], ao, f, xi, yi, zi, xj, yj, zj, markers, bodies, elem_force, elem_torque)


@nb.njit(**JIT)
def _roller_table(p: np.ndarray, dx: float, dy: float, dz: float, tx: float, ty: float, cage: float,
                  out: np.ndarray) -> None:
    n, ns = int(p[0]), int(p[6])
    length, ks, crown = p[2], p[7], p[10]
    nr, nz, gap, pr0, pz0 = p[11], p[12], p[13], p[14], p[15]
    w = length / ns
    for j in range(n):
        psi = cage + 2.0 * math.pi * j / n
        cp, sp = math.cos(psi), math.sin(psi)
        tau = tx * sp - ty * cp
        out[j, 0] = psi
        for k in range(ns):
            t = -0.5 * length + (k + 0.5) * w
            pr, pz = pr0 - t * nz, pz0 + t * nr
            u = 2.0 * t / length
            drop = gap + (crown * math.log(1.0 / (1.0 - u * u)) if crown != 0.0 else 0.0)
            delta = nr * (dx * cp + dy * sp - pz * tau) + nz * (dz + pr * tau) - drop
            if delta > 0.0:
                out[j, 1] += ks * delta ** (10.0 / 9.0)
            out[j, 2 + k] = delta


# --- Python API --------------------------------------------------------------------------------


def seat_load(params, displacement, velocity=None, cage_angle: float = 0.0) -> np.ndarray:
    """Load (F, M) of the bearing on the seat (outer ring) in the seat frame, M about the inner-ring
    centre, at the ring displacement q = (dx, dy, dz, tx, ty, tz) and its rate (default at rest)."""
    p = np.asarray(params, dtype=float)
    q = np.asarray(displacement, dtype=float)
    v = np.zeros(6) if velocity is None else np.asarray(velocity, dtype=float)
    return np.array(ring_load(p, q[0], q[1], q[2], q[3], q[4], v[0], v[1], v[2], v[3], v[4], float(cage_angle)))


def roller_loads(params, displacement, cage_angle: float = 0.0) -> np.ndarray:
    """Per roller (Z x (2 + n_s)): azimuth psi_j (rad), roller load Q_j (N), then the approach of
    each slice (m, negative: play)."""
    p = np.asarray(params, dtype=float)
    q = np.asarray(displacement, dtype=float)
    out = np.zeros((int(p[0]), 2 + int(p[6])))
    _roller_table(p, q[0], q[1], q[2], q[3], q[4], float(cage_angle), out)
    return out


def linearised_stiffness(params, displacement, cage_angle: float = 0.0,
                         steps: tuple[float, float] = geo.DEFAULT_STEPS) -> np.ndarray:
    """6x6 tangent stiffness dL/dq of the seat load by forward differences (see ball_bearing)."""
    return geo.forward_difference_stiffness(lambda q: seat_load(params, q, cage_angle=cage_angle), displacement, steps)
