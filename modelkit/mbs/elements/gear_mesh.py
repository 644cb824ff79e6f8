"""External spur/helical gear mesh: sliced line-of-action contact with ISO 6336-1 tooth stiffness.

Seed 000, 5.1: tooth stiffness per DIN 3990 / ISO 6336-1, calculated at every evaluation at 100
slices over the face width and summed; the fluctuating mesh stiffness excites the drive
(parameter excitation at the mesh frequency f_z = z n / 60, which appears by itself because the
mesh phase follows the gear rotation).

Markers (docs/kit-format.md, "Conventions"): `from` = pinion, `to` = wheel, both at the gear
centres in the face-width mid plane, z along the (parallel) shaft axes. Every evaluation builds
the mesh frame from the markers alone: z1 the pinion axis, e_c the unit centre line from the
pinion to the wheel (perpendicular to z1), e_t = z1 x e_c. The pinion turns about +z1; its drive
flank pushes the wheel along the transverse line of action t = sin(alpha_wt) e_c + cos(alpha_wt) e_t
(the separating force points away from the pinion), its back flank along
t_b = sin(alpha_wt) e_c - cos(alpha_wt) e_t, with the working pressure angle and pitch radii of the
present centre distance |d_perp| (cos alpha_wt = (r_b1 + r_b2) / |d_perp|, r_wi = r_bi / cos alpha_wt:
the line of action of involutes stays tangent to both base circles when the bearings deflect), so
that the torques about the axes are exactly r_b1 F and r_b2 F and the two forces are collinear.
Tooth normals (plane of action; beta_b signed, > 0 right-hand pinion, ISO 21771):

    n   = cos(beta_b) t   - sin(beta_b) z1        drive flank
    n_b = cos(beta_b) t_b + sin(beta_b) z1        back flank

Approach of slice k at the axial position zeta_k (from the mid plane, along z1), at its pitch
point P_k = x_pinion + r_w1 e_c + zeta_k z1, as the normal displacement of the pinion's
material point there minus the wheel's (small relative motion, rigid-motion invariant):

    rot  = r_b1 theta_1 + r_b2 theta_2                         (transverse, wrapped to one base pitch)
    open = (r_b1 + r_b2) (inv alpha_wt - inv alpha_wt,ref)     (centre distance |d_perp| against a_ref)
    u_k  = d_ax z1 + zeta_k w + r_w2 (z2 . e_c) z1
    delta_k   = cos(beta_b) (rot - open) - n . u_k             drive flank
    delta_b,k = -cos(beta_b) (rot + open) - n_b . u_k - j_bn   back flank (j_bn normal backlash)

(inv a = tan a - a; the opening is the exact involute one, d open / d|d_perp| = sin alpha_wt).

theta_i is the angle of marker i's x axis about z1 measured from e_c, less its value at the
reference pose (stored by `pack`), so the angles need no state: the mesh depends on the
rotations only modulo a base pitch (2 pi r_b = z p_bt), and rot is wrapped into one base
pitch centred in the backlash. d = x_wheel - x_pinion, d_ax = d . z1, d_perp = d - d_ax z1,
w = z2 - (z1 . z2) z1 (tilt of the wheel axis; the last term of u_k is the axial shift of the
wheel's pitch point when its axis tilts towards e_c). Rates: n . (v_pinion - v_wheel) of the
material points at P_k.

Tooth pairs: each slice is a transverse section of a spur pair with the phase
phase_k = phase_0 + (r_b1 theta_1 - rot / 2) / p_bt + zeta_k tan(beta_b) / p_bt (cycles; the last
term staggers the slices by the overlap ratio eps_beta over the face). The pairs in contact sit
at s_j = (frac(phase_k) + j) p_bt, j = 0, 1, ..., on the path of contact 0 <= s < g_alpha =
eps_alpha p_bt (A at s = 0: the wheel tip meets the pinion root). With n pairs in contact each
pair has the transverse stiffness c' (0.75 + 0.25 / n) per unit face width, so n pairs give
c' (0.75 n + 0.25) and the mean over a mesh cycle is c_gamma_alpha = c' (0.75 eps_alpha + 0.25)
(ISO 6336-1): for 1 < eps_alpha < 2 a rectangular mesh stiffness with the single-contact level
c' for (2 - eps_alpha) of the cycle and the double-contact level 1.75 c' for (eps_alpha - 1).
The slice spring acts along the tooth normal with k = c' (0.75 + 0.25 / n) (b / N) / cos^2(beta_b),
so that its transverse stiffness along t is c' (...) b / N.

Per pair the gap e (flank modifications, normal to the flank) is subtracted from the approach:
linear tip relief C_a over the length L_a at both ends of the path (wheel tip near A, pinion
tip near E), parabolic lead crowning C_b (2 zeta / b)^2, and a tabulated transmission error
TE(phase) at the face-centre mesh phase (one cycle, 0..1, repeated), common to all slices. A pair
pushes only (no tension): f = k (x + beta_d delta' min(1, x / x_d)) with x = delta - e if x > 0 and
the sum is positive, else 0 (contact loss inside the backlash); the back flank likewise. The
damping ramps in over the first x_d = DAMPING_ONSET of approach, so the force starts from zero.

Damping: stiffness-proportional per loaded pair, beta_d = c / (c_gamma b), so that the mean
damping along the transverse line of action is c = 2 zeta sqrt(c_gamma b m_red), with
m_red = 1 / (r_b1^2 / J1 + r_b2^2 / J2) from the polar inertias J of the gear bodies (or the
property `damping`, which gives c directly).

Loads: the slice forces F_k n (and F_b,k n_b) act on the wheel and their opposites on the
pinion at P_k; they are summed into one force at P_0 (the mid-plane pitch point) and the moment
of the slices about it (z1 x n sum(zeta_k F_k)), so an uneven load over the face gives the
tilting moment. elem_force/elem_torque: the load on the wheel (`to`) marker, the torque about
the wheel marker's point.

Reference pose and backlash: at the initial marker poses the drive flanks just touch (zero
load, zero TE); the back flanks are j_bn = backlash + 2 (a_ref - a_w) sin(alpha_wt) cos(beta_b)
apart, a_ref the initial marker distance and a_w the backlash-free centre distance of the
profile shifts (`pack` refuses a_ref more than 1 % off a_w, or closer than the backlash allows).
Geometry and contact ratio are evaluated at a_ref.

Simplifications: the forces act at the pitch points (no friction, no travel of the contact
point along the line of action); the back flank has the drive flank's stiffness over the mesh
cycle (a mirrored pair); ISO 6336's stiffness is load independent here (its reduction below
100 N/mm line load is not applied).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from modelkit.mbs import curves
from modelkit.mbs.gear_geometry import STEEL_MODULUS, GearPair
from modelkit.mbs.kinematics import BodyStates, Markers, apply_at, marker_state
from modelkit.mbs.rotations import JIT

# params columns
SLICES, WIDTH, RB1, RB2, COS_BB, SIN_BB = range(6)
PITCH, EPS, K_SLICE, BETA_D, BACKLASH, A_REF, PHI1, PHI2, PHASE0, PHASE_Z = range(6, 16)
TIP_RELIEF, TIP_LENGTH, CROWNING, TE_START, TE_COUNT, K_MEAN = range(16, 22)
N_PARAMS = 22

PARALLEL_TOLERANCE = math.cos(math.radians(1.0))  # the marker z axes must agree within 1 deg
CENTRE_TOLERANCE = 0.01  # relative deviation of the marker distance from the backlash-free a_w
# The damping of a pair grows with its approach up to DAMPING_ONSET and is full beyond: a tooth that
# meets its partner again after a contact loss starts at zero force, as in Hunt & Crossley's
# contact damping (ASME J. Appl. Mech. 42, 1975), instead of jumping to k beta_d delta' (a
# discontinuity the Newton iteration cannot follow). The bundled stage 1 deflects about 18 um at
# the motor's 2.5 kN m (32 kN on a 78 mm base radius, c_gamma b = 1.8e9 N/m), so loaded teeth keep
# the full damping.
DAMPING_ONSET = 1e-6  # m


def geometry(properties: dict, centre_distance: float | None = None) -> GearPair:
    """The pair of the family's properties (SI), at `centre_distance` (None: backlash-free)."""
    return GearPair(int(round(properties["teeth_pinion"])), int(round(properties["teeth_wheel"])),
                    properties["normal_module"], properties.get("pressure_angle", math.radians(20.0)),
                    properties.get("helix_angle", 0.0), properties["face_width"],
                    properties.get("profile_shift_pinion", 0.0), properties.get("profile_shift_wheel", 0.0),
                    properties.get("addendum_coefficient", 1.0), properties.get("dedendum_coefficient", 1.25),
                    centre_distance)


def polar_inertia(inertia: np.ndarray, body_rotation: np.ndarray, axis: np.ndarray) -> float:
    """Moment of inertia (kg m^2) of a body (inertia tensor in its frame, about its COM) about a
    global axis through the COM: e^T R J R^T e."""
    e = np.asarray(axis, dtype=float)
    e = e / np.linalg.norm(e)
    r = np.asarray(body_rotation, dtype=float)
    return float(e @ r @ np.asarray(inertia, dtype=float) @ r.T @ e)


def _reduced_mass(j1: float, j2: float, rb1: float, rb2: float) -> float:
    """m_red = 1 / (r_b1^2 / J1 + r_b2^2 / J2) (kg): the gears' masses along the line of action."""
    if j1 <= 0.0 or j2 <= 0.0:
        return 0.0
    inv = (0.0 if math.isinf(j1) else rb1 * rb1 / j1) + (0.0 if math.isinf(j2) else rb2 * rb2 / j2)
    return math.inf if inv == 0.0 else 1.0 / inv


def pack(properties: dict, pose_from: tuple, pose_to: tuple, add_table, inertia_from: float | None = None,
         inertia_to: float | None = None) -> list[float]:
    """Parameters of one mesh.

    pose_from, pose_to: (position (3,), rotation (3, 3), columns = marker axes) of the pinion and
    wheel markers in the global frame at the reference (initial) pose, where the drive flanks just
    touch (zero load). add_table: `Tables.add`. inertia_from, inertia_to: polar moments (kg m^2)
    of the pinion's and the wheel's bodies about their marker z axes (`polar_inertia`; math.inf
    for the ground or a driven body), used for the damping unless the properties give
    `pinion_inertia`/`wheel_inertia` or `damping`.
    """
    p1, r1 = np.asarray(pose_from[0], dtype=float), np.asarray(pose_from[1], dtype=float)
    p2, r2 = np.asarray(pose_to[0], dtype=float), np.asarray(pose_to[1], dtype=float)
    z1, x1, z2, x2 = r1[:, 2], r1[:, 0], r2[:, 2], r2[:, 0]
    if float(z1 @ z2) < PARALLEL_TOLERANCE:
        raise ValueError("the z axes of the pinion and wheel markers must be parallel (same direction)")
    d = p2 - p1
    d_perp = d - float(d @ z1) * z1
    a_ref = float(np.linalg.norm(d_perp))
    g0 = geometry(properties)
    if a_ref == 0.0 or abs(a_ref - g0.working_centre_distance) > CENTRE_TOLERANCE * g0.working_centre_distance:
        raise ValueError(f"the marker distance {a_ref * 1e3:.3f} mm (perpendicular to the axes) differs from the "
                         f"working centre distance {g0.working_centre_distance * 1e3:.3f} mm of the gears")
    if abs(float(d @ z1)) > 0.1 * properties["face_width"]:
        raise ValueError("the gear centres are offset along the axes by more than 10 % of the face width")
    g = geometry(properties, a_ref)
    eps = g.transverse_contact_ratio
    if eps < 1.0:
        raise ValueError(f"transverse contact ratio {eps:.3f} below 1: no continuous mesh")
    if g.start_of_contact < 0.0:
        raise ValueError("the wheel tip reaches below the pinion base circle (interference)")
    e_c = d_perp / a_ref
    e_t = np.cross(z1, e_c)
    phi1 = math.atan2(float(x1 @ e_t), float(x1 @ e_c))
    phi2 = math.atan2(float(x2 @ e_t), float(x2 @ e_c))
    rb1, rb2 = g.base_radii
    alpha_wt = g.working_pressure_angle
    beta_b = math.copysign(g.base_helix_angle, properties.get("helix_angle", 0.0))
    cos_bb = math.cos(beta_b)
    pbt = g.base_pitch
    width = properties["face_width"]
    slices = int(round(properties.get("slices", 100.0)))
    if slices < 1:
        raise ValueError("a gear mesh needs at least one slice")
    modulus = properties.get("youngs_modulus", STEEL_MODULUS)
    c_r = properties.get("blank_factor", 1.0)
    c_single = g.single_stiffness(0.8, c_r, modulus)
    c_gamma = g.mesh_stiffness(0.8, c_r, modulus)
    scale = c_gamma / (c_single * (0.75 * eps + 0.25))  # 0.9 for eps_alpha < 1.2
    k_slice = scale * c_single * width / slices / (cos_bb * cos_bb)
    k_mean = c_gamma * width
    # backlash: the given normal backlash plus the opening of a centre distance above the backlash-free one
    opening = a_ref - g0.working_centre_distance
    backlash = properties.get("backlash", 0.0) + 2.0 * opening * math.sin(alpha_wt) * cos_bb
    if backlash < -1e-6:
        raise ValueError(f"the gears are {-backlash * 1e6:.1f} um too close for their backlash: the teeth interfere")
    backlash = max(backlash, 0.0)
    if backlash >= 0.5 * pbt * cos_bb:
        raise ValueError("the backlash must stay below half a base pitch")
    damping = properties.get("damping")
    if damping is None:
        zeta = properties.get("damping_ratio", 0.0)
        if zeta == 0.0:
            damping = 0.0
        else:
            j1 = properties.get("pinion_inertia")
            j2 = properties.get("wheel_inertia")
            j1 = inertia_from if j1 is None else j1
            j2 = inertia_to if j2 is None else j2
            if j1 is None or j2 is None:
                raise ValueError("the mesh damping from damping_ratio needs the polar inertias of both gears "
                                 "(properties pinion_inertia and wheel_inertia) or the property damping")
            m_red = _reduced_mass(float(j1), float(j2), rb1, rb2)
            damping = 0.0 if math.isinf(m_red) else 2.0 * zeta * math.sqrt(k_mean * m_red)
    tip_relief = properties.get("tip_relief", 0.0)
    tip_length = properties.get("tip_relief_length")
    if tip_length is None:
        tip_length = max(eps - 1.0, 0.0) * pbt  # long relief: to the end of the double-contact zone
    table = properties.get("transmission_error")
    if table is not None and (table[0][0] > 0.0 or table[-1][0] < 1.0):
        raise ValueError("the transmission_error table must cover one mesh cycle, phase 0 to 1")
    start, count = add_table(table)
    return [float(slices), width, rb1, rb2, cos_bb, math.sin(beta_b), pbt, eps, k_slice, damping / k_mean, backlash, a_ref, phi1, phi2,
            properties.get("mesh_phase", 0.0), math.tan(beta_b) / pbt, tip_relief, tip_length,
            properties.get("lead_crowning", 0.0), start, count, k_mean]


@nb.njit(**JIT)
def _tip_relief(s: float, g_alpha: float, amount: float, length: float) -> float:
    """Linear tip relief at path position s: wheel tip near A (s = 0), pinion tip near E (s = g_alpha)."""
    if amount == 0.0 or length <= 0.0:
        return 0.0
    e = 0.0
    if s < length:
        e += amount * (length - s) / length
    if s > g_alpha - length:
        e += amount * (s - (g_alpha - length)) / length
    return e


@nb.njit(**JIT)
def _mesh(i: int, j: int, p: np.ndarray, markers: Markers, bodies: BodyStates, xs: np.ndarray,
          ys: np.ndarray) -> tuple:
    """Slice sums of one mesh: (F drive, sum zeta F drive, F back, sum zeta F back, stiffness of the
    loaded pairs (transverse, N/m), TE (transverse approach at the face centre, m), mesh phase,
    n, n_b, z1, P0, wheel marker point)."""
    xi, yi, zi, a0, vxi, vyi, vzi, wxi, wyi, wzi = marker_state(i, markers, bodies)
    xj, yj, zj, a1, vxj, vyj, vzj, wxj, wyj, wzj = marker_state(j, markers, bodies)
    z1x, z1y, z1z = a0[2], a0[5], a0[8]
    dx, dy, dz = xj - xi, yj - yi, zj - zi
    d_ax = dx * z1x + dy * z1y + dz * z1z
    px, py, pz = dx - d_ax * z1x, dy - d_ax * z1y, dz - d_ax * z1z
    dist = math.sqrt(px * px + py * py + pz * pz)
    ecx, ecy, ecz = px / dist, py / dist, pz / dist
    etx, ety, etz = z1y * ecz - z1z * ecy, z1z * ecx - z1x * ecz, z1x * ecy - z1y * ecx
    th1 = math.atan2(a0[0] * etx + a0[3] * ety + a0[6] * etz, a0[0] * ecx + a0[3] * ecy + a0[6] * ecz) - p[PHI1]
    th2 = math.atan2(a1[0] * etx + a1[3] * ety + a1[6] * etz, a1[0] * ecx + a1[3] * ecy + a1[6] * ecz) - p[PHI2]
    rb1, rb2, pbt = p[RB1], p[RB2], p[PITCH]
    cbb, sbb = p[COS_BB], p[SIN_BB]
    # working pressure angle and pitch radii at the present centre distance (involutes: the line
    # of action stays tangent to both base circles), so that the pair's torques are exactly
    # r_b1 F and r_b2 F and the forces are collinear, whatever the bearings' deflection
    ca = min((rb1 + rb2) / dist, 1.0)
    sa = math.sqrt(1.0 - ca * ca)
    rw1, rw2 = rb1 / ca, rb2 / ca
    # the flanks' separation along the line of action grows with the centre distance as
    # (r_b1 + r_b2) inv(alpha_wt) (its derivative is sin(alpha_wt): the force law is conservative)
    alpha, alpha_ref = math.acos(ca), math.acos(min((rb1 + rb2) / p[A_REF], 1.0))
    opening = (rb1 + rb2) * ((math.tan(alpha) - alpha) - (math.tan(alpha_ref) - alpha_ref))
    backlash = p[BACKLASH]
    # transverse relative rotation, wrapped into the base pitch centred in the backlash
    half_gap = 0.5 * backlash / cbb
    rot = rb1 * th1 + rb2 * th2 + half_gap
    rot = rot - pbt * math.floor(rot / pbt + 0.5) - half_gap
    phase = p[PHASE0] + (rb1 * th1 - 0.5 * rot) / pbt
    # tilt of the wheel axis and the wheel's displacement relative to the pinion
    c12 = z1x * a1[2] + z1y * a1[5] + z1z * a1[8]
    wx, wy, wz = a1[2] - c12 * z1x, a1[5] - c12 * z1y, a1[8] - c12 * z1z
    w_c = wx * ecx + wy * ecy + wz * ecz
    w_t = wx * etx + wy * ety + wz * etz
    axial = d_ax + rw2 * w_c
    d0 = cbb * rot - cbb * opening + sbb * axial
    d1 = -cbb * (sa * w_c + ca * w_t)
    db0 = -cbb * rot - cbb * opening - sbb * axial - backlash
    db1 = -cbb * (sa * w_c - ca * w_t)
    # normals and rates at the pitch points
    tx, ty, tz = sa * ecx + ca * etx, sa * ecy + ca * ety, sa * ecz + ca * etz
    bx, by, bz = sa * ecx - ca * etx, sa * ecy - ca * ety, sa * ecz - ca * etz
    nx, ny, nz = cbb * tx - sbb * z1x, cbb * ty - sbb * z1y, cbb * tz - sbb * z1z
    mx, my, mz = cbb * bx + sbb * z1x, cbb * by + sbb * z1y, cbb * bz + sbb * z1z
    p0x, p0y, p0z = xi + rw1 * ecx, yi + rw1 * ecy, zi + rw1 * ecz
    sx, sy, sz = p0x - xi, p0y - yi, p0z - zi
    ux, uy, uz = p0x - xj, p0y - yj, p0z - zj
    dvx = vxi + wyi * sz - wzi * sy - (vxj + wyj * uz - wzj * uy)
    dvy = vyi + wzi * sx - wxi * sz - (vyj + wzj * ux - wxj * uz)
    dvz = vzi + wxi * sy - wyi * sx - (vzj + wxj * uy - wyj * ux)
    dwx, dwy, dwz = wxi - wxj, wyi - wyj, wzi - wzj
    cx, cy, cz = dwy * z1z - dwz * z1y, dwz * z1x - dwx * z1z, dwx * z1y - dwy * z1x
    r0 = nx * dvx + ny * dvy + nz * dvz
    r1 = nx * cx + ny * cy + nz * cz
    rb0 = mx * dvx + my * dvy + mz * dvz
    rbz = mx * cx + my * cy + mz * cz
    # transmission error input at the face-centre phase (periodic over one mesh cycle)
    te = 0.0
    if p[TE_COUNT] > 0.0:
        te = curves.value(phase - math.floor(phase), xs, ys, int(p[TE_START]), int(p[TE_COUNT]), False)
    n_slices = int(p[SLICES])
    width = p[WIDTH]
    dzeta = width / n_slices
    eps = p[EPS]
    g_alpha = eps * pbt
    k_unit, beta_d = p[K_SLICE], p[BETA_D]
    relief, relief_length, crowning, phase_z = p[TIP_RELIEF], p[TIP_LENGTH], p[CROWNING], p[PHASE_Z]
    f_d = m_d = f_b = m_b = k_loaded = 0.0
    for k in range(n_slices):
        zeta = (k + 0.5) * dzeta - 0.5 * width
        u = 2.0 * zeta / width
        e_slice = te + crowning * u * u
        app = d0 + zeta * d1 - e_slice
        app_b = db0 + zeta * db1 - e_slice
        if app <= 0.0 and app_b <= 0.0:
            continue  # tip relief only widens the gap
        ph = phase + zeta * phase_z
        frac = ph - math.floor(ph)
        pairs = 0
        while frac + pairs < eps:
            pairs += 1
        kp = k_unit * (0.75 + 0.25 / pairs)
        rate = r0 + zeta * r1
        rate_b = rb0 + zeta * rbz
        for q in range(pairs):
            e_tip = _tip_relief((frac + q) * pbt, g_alpha, relief, relief_length)
            x = app - e_tip
            if x > 0.0:
                f = kp * (x + beta_d * rate * min(1.0, x / DAMPING_ONSET))
                k_loaded += kp
                if f > 0.0:
                    f_d += f
                    m_d += zeta * f
            x = app_b - e_tip
            if x > 0.0:
                f = kp * (x + beta_d * rate_b * min(1.0, x / DAMPING_ONSET))
                k_loaded += kp
                if f > 0.0:
                    f_b += f
                    m_b += zeta * f
    return (f_d, m_d, f_b, m_b, k_loaded * cbb * cbb, d0 / cbb, phase - math.floor(phase), (nx, ny, nz),
            (mx, my, mz), (z1x, z1y, z1z), (p0x, p0y, p0z), (xj, yj, zj))


@nb.njit(**JIT)
def forces(i_from: np.ndarray, i_to: np.ndarray, params: np.ndarray, out_row: np.ndarray, markers: Markers,
           bodies: BodyStates, xs: np.ndarray, ys: np.ndarray, elem_force: np.ndarray,
           elem_torque: np.ndarray, elem_values: np.ndarray) -> None:
    for e in range(i_from.shape[0]):
        i, j = i_from[e], i_to[e]
        f_d, m_d, f_b, m_b, stiffness, te, phase, n, nb_, z1, p0, pj = _mesh(i, j, params[e], markers, bodies, xs, ys)
        fx = f_d * n[0] + f_b * nb_[0]
        fy = f_d * n[1] + f_b * nb_[1]
        fz = f_d * n[2] + f_b * nb_[2]
        # moment of the slice forces about P0: z1 x n sum(zeta F) + z1 x n_b sum(zeta F_b)
        tx = m_d * (z1[1] * n[2] - z1[2] * n[1]) + m_b * (z1[1] * nb_[2] - z1[2] * nb_[1])
        ty = m_d * (z1[2] * n[0] - z1[0] * n[2]) + m_b * (z1[2] * nb_[0] - z1[0] * nb_[2])
        tz = m_d * (z1[0] * n[1] - z1[1] * n[0]) + m_b * (z1[0] * nb_[1] - z1[1] * nb_[0])
        apply_at(j, 1.0, p0[0], p0[1], p0[2], fx, fy, fz, tx, ty, tz, markers, bodies)
        apply_at(i, -1.0, p0[0], p0[1], p0[2], fx, fy, fz, tx, ty, tz, markers, bodies)
        rx, ry, rz = p0[0] - pj[0], p0[1] - pj[1], p0[2] - pj[2]
        o = out_row[e]
        elem_force[o, 0], elem_force[o, 1], elem_force[o, 2] = fx, fy, fz
        elem_torque[o, 0] = tx + ry * fz - rz * fy
        elem_torque[o, 1] = ty + rz * fx - rx * fz
        elem_torque[o, 2] = tz + rx * fy - ry * fx
        elem_values[o, 0], elem_values[o, 1], elem_values[o, 2], elem_values[o, 3] = stiffness, te, phase, f_d - f_b
