"""Wheel-rail rolling contact: Hertzian normal force, Kalker creep coefficients, Polach saturation.

Markers. `from` is the rail marker at the nominal contact point (on the ground or on a track
body): z the contact normal (up), x along the track, y across it. `to` is the wheel marker at the
wheel centre on the wheelset body, its z axis along the axle. The element travels along the
rail: the rail marker stays where it is and the contact point moves along its x axis.

Geometry (every evaluation). The tread is treated locally as a surface of revolution with the
rolling radius r0; the contact point P is the lowest point of the rolling circle (the circle of
radius r0 about the wheel centre c, normal to the axle e_a) below the centre with respect to the
rail normal n: P = c - r0 (n - (n . e_a) e_a) / |n - (n . e_a) e_a|. Its height above the rail
plane h = (P - x_rail) . n and its travel s = (P - x_rail) . e_x give the normal approach
delta = z(s) - h, z the vertical irregularity (rail top above nominal, a table over s). The
transverse profiles enter only through the curvatures of the Hertz contact; the contact point
does not move across the tread (no conicity, no flange contact, no spin creepage).

Normal force. Hertz point contact (Johnson, Contact Mechanics (1985), ch. 4; Harris & Kotzalas
(2007) ch. 6): principal relative curvatures 1/R_x = 1/r0 (rail straight along the track) and
1/R_y = 1/R_w + 1/R_r (wheel profile radius R_w, infinite for a straight tread, negative for a
hollow one; rail head radius R_r), E' = 2 / ((1 - nu_w^2) / E_w + (1 - nu_r^2) / E_r), and the
ellipticity and complete elliptic integrals of the exact Hertz relation
(modelkit.mbs.bearing_geometry, method "exact"), so N_H = C_H delta^1.5 and the semi-axes grow as
sqrt(delta): a = a_1 sqrt(delta) along the track, b = b_1 sqrt(delta) across it (the major axis
lies along the direction of the larger effective radius). Damping c(delta) delta' with
c = 2 zeta sqrt(k(delta) m) for the contact stiffness k = 1.5 C_H sqrt(delta) and the reduced
mass m of the bodies (it vanishes as delta^(1/4) at first contact, so the force is continuous),
or a constant `damping`; the contact never pulls (N >= 0). delta' includes the irregularity's
slope times the travel speed.

Creepages. Slip velocity Delta v = v_wheel(P) - v_rail(P) of the material points at P;
xi_x = Delta v . e_x / V, xi_y = Delta v . e_y / V with the rolling speed V = |(v_c - v_rail(P))
. e_x|, the forward speed of the wheel centre over the rail, regularised as max(V, v_min)
(`min_speed`): below v_min the creep law becomes a stiff viscous law
F = G a b C_11 Delta v / v_min, so a wheelset can start from rest.

Tangential forces. Kalker's linear theory F_lin = -G a b (C_11 xi_x, C_22 xi_y) (Kalker,
Three-dimensional Elastic Bodies in Rolling Contact (1990), table E.3; the coefficients for the
actual a/b and nu interpolated linearly), saturated after Polach (Polach, Vehicle System Dynamics
33 (suppl.) (1999) 728-739; with the reduction factors k_A, k_S and the falling friction of
Polach, Wear 258 (2005) 992-1000):
    F = 2 mu N / pi (k_A eps / (1 + (k_A eps)^2) + atan(k_S eps)),  eps = pi |F_lin| / (4 mu N),
(Polach's eps = 2/3 C pi a^2 b s / (mu N) with C = 3/8 G c_jj / a), mu = mu_0 ((1 - A) exp(-B w)
+ A) for the slip speed w = |Delta v|. F acts along F_lin, so that small creepage gives Kalker's
linear forces (k_A = k_S = 1) in every direction, and |F| -> mu N at large creepage. G and nu
are Kalker's combined values 2 / G = 1 / G_w + 1 / G_r, nu = G (nu_w / G_w + nu_r / G_r) / 2.

Contact filter (`contact_filter: hertz`). The irregularity is averaged over the contact length
2a, weighted by the Hertz line load of the patch (the pressure integrated across the width),
q(u) ~ 1 - u^2 / a^2 for a roughness uniform across the patch:
    z_f(s) = 3 / (4 a) int_{-a}^{a} (1 - u^2 / a^2) z(s + u) du,
integrated exactly over the piecewise-linear table (wavenumber response
3 (sin(ka) - ka cos(ka)) / (ka)^3); a is the semi-axis at the unfiltered approach.

Loads: N n + F_x e_x + F_y e_y on the wheel at P and its opposite on the rail. elem_force /
elem_torque: the load on the wheel, the torque about the wheel centre; elem_values: N, F_x, xi_x, a.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from modelkit.mbs import bearing_geometry as geo
from modelkit.mbs import curves
from modelkit.mbs.kinematics import BodyStates, Markers, apply_at, marker_state
from modelkit.mbs.rotations import JIT

# params columns
R0, C_H, A_1, B_1, SHEAR, C11, C22, MU, MU_RATIO, MU_DECAY, K_A, K_S, V_MIN = range(13)
DAMPING, DAMPING_ROOT, IRR_START, IRR_COUNT, FILTER = range(13, 18)
N_PARAMS = 18
FILTERS = {"none": 0.0, "hertz": 1.0}

# Kalker (1990), table E.3: rows g = 0.1, 0.2, ..., 1.0; C11 and C22 at nu = 0, 0.25, 0.5.
# Case a <= b (g = a/b) and case a >= b (g = b/a); a along the rolling direction.
KALKER_G = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
KALKER_NU = (0.0, 0.25, 0.5)
KALKER_C11_A_LE_B = ((2.51, 3.31, 4.85), (2.59, 3.37, 4.81), (2.68, 3.44, 4.80), (2.78, 3.53, 4.82),
                     (2.88, 3.62, 4.83), (2.98, 3.72, 4.91), (3.09, 3.81, 4.97), (3.19, 3.91, 5.05),
                     (3.29, 4.01, 5.12), (3.40, 4.12, 5.20))
KALKER_C22_A_LE_B = ((2.51, 2.52, 2.53), (2.59, 2.63, 2.66), (2.68, 2.75, 2.81), (2.78, 2.88, 2.98),
                     (2.88, 3.01, 3.14), (2.98, 3.14, 3.31), (3.09, 3.28, 3.48), (3.19, 3.41, 3.65),
                     (3.29, 3.54, 3.82), (3.40, 3.67, 3.98))
KALKER_C11_A_GE_B = ((10.7, 11.7, 12.9), (6.96, 7.78, 8.82), (5.57, 6.34, 7.34), (4.84, 5.57, 6.57),
                     (4.37, 5.10, 6.11), (4.06, 4.78, 5.80), (3.82, 4.54, 5.58), (3.65, 4.36, 5.42),
                     (3.51, 4.22, 5.30), (3.40, 4.12, 5.20))
KALKER_C22_A_GE_B = ((10.7, 12.8, 16.0), (6.96, 8.14, 9.79), (5.57, 6.40, 7.51), (4.84, 5.48, 6.31),
                     (4.37, 4.90, 5.56), (4.06, 4.50, 5.04), (3.82, 4.21, 4.67), (3.65, 3.99, 4.39),
                     (3.51, 3.81, 4.16), (3.40, 3.67, 3.98))


def _interpolate(table: tuple, g: float, nu: float) -> float:
    """Bilinear interpolation of a Kalker table at g (0.1..1) and nu (0..0.5)."""
    def lin(xs: tuple, x: float) -> tuple[int, float]:
        k = min(max(int((x - xs[0]) / (xs[1] - xs[0])), 0), len(xs) - 2)
        return k, (x - xs[k]) / (xs[k + 1] - xs[k])

    i, u = lin(KALKER_G, g)
    j, w = lin(KALKER_NU, nu)
    row = [(1.0 - u) * table[i][c] + u * table[i + 1][c] for c in (j, j + 1)]
    return (1.0 - w) * row[0] + w * row[1]


def kalker_coefficients(a_over_b: float, poisson_ratio: float) -> tuple[float, float]:
    """(C11, C22) of Kalker's linear theory for the semi-axis ratio a/b (a along the rolling
    direction) and Poisson's ratio nu, interpolated in Kalker's table E.3 (1990)."""
    if not 0.1 <= a_over_b <= 10.0:
        raise ValueError(f"the contact ellipse a/b = {a_over_b:.3g} lies outside Kalker's table (0.1 to 10)")
    if not 0.0 <= poisson_ratio <= 0.5:
        raise ValueError(f"Poisson's ratio {poisson_ratio:g} lies outside Kalker's table (0 to 0.5)")
    if a_over_b <= 1.0:
        return (_interpolate(KALKER_C11_A_LE_B, a_over_b, poisson_ratio),
                _interpolate(KALKER_C22_A_LE_B, a_over_b, poisson_ratio))
    return (_interpolate(KALKER_C11_A_GE_B, 1.0 / a_over_b, poisson_ratio),
            _interpolate(KALKER_C22_A_GE_B, 1.0 / a_over_b, poisson_ratio))


@dataclass(frozen=True)
class WheelRailContact:
    """Load-independent constants of a wheel-rail Hertz contact (SI)."""

    c_hertz: float  # N/m^1.5: N = c_hertz delta^1.5
    a_1: float  # m^0.5: semi-axis along the track a = a_1 sqrt(delta)
    b_1: float  # m^0.5: semi-axis across the track b = b_1 sqrt(delta)
    shear_modulus: float  # Pa, Kalker's combined G
    poisson_ratio: float  # Kalker's combined nu
    c11: float
    c22: float

    def approach(self, normal_force: float) -> float:
        """Normal approach delta (m) under the normal force N (N)."""
        return (normal_force / self.c_hertz) ** (2.0 / 3.0)

    def semi_axes(self, normal_force: float) -> tuple[float, float]:
        """(a, b) in m: along and across the track."""
        root = math.sqrt(self.approach(normal_force))
        return self.a_1 * root, self.b_1 * root


def contact(rolling_radius: float, wheel_profile_radius: float | None, rail_profile_radius: float,
            wheel_modulus: float = 210e9, wheel_poisson: float = 0.3, rail_modulus: float = 210e9,
            rail_poisson: float = 0.3) -> WheelRailContact:
    """Hertz and Kalker constants of a wheel (rolling radius r0, transverse profile radius R_w:
    None for a straight tread, < 0 hollow) on a rail (head radius R_r), radii in m, moduli in Pa."""
    if rolling_radius <= 0.0:
        raise ValueError("the rolling radius must be positive")
    if rail_profile_radius <= 0.0:
        raise ValueError("the rail profile radius must be positive (a convex rail head)")
    if wheel_profile_radius == 0.0:
        raise ValueError("the wheel profile radius must not be 0: leave it out for a straight tread")
    inv_x = 1.0 / rolling_radius
    inv_y = (0.0 if wheel_profile_radius is None else 1.0 / wheel_profile_radius) + 1.0 / rail_profile_radius
    if inv_y <= 0.0:
        raise ValueError(f"the hollow wheel profile (radius {wheel_profile_radius:g} m) is tighter than the rail "
                         f"head (radius {rail_profile_radius:g} m): the profiles conform, no Hertz point contact")
    if min(wheel_modulus, rail_modulus) <= 0.0:
        raise ValueError("Young's moduli must be positive")
    if not (0.0 <= wheel_poisson < 0.5 and 0.0 <= rail_poisson < 0.5):
        raise ValueError("Poisson's ratios must lie in [0, 0.5)")
    r_x, r_y = 1.0 / inv_x, 1.0 / inv_y
    small, big = min(r_x, r_y), max(r_x, r_y)
    sum_rho = inv_x + inv_y
    curvature = geo.Curvature(sum_rho, (1.0 / small - 1.0 / big) / sum_rho, small, big)
    hertz = geo.point_contact(curvature, geo.effective_modulus(wheel_modulus, wheel_poisson, rail_modulus,
                                                               rail_poisson), "exact")
    major, minor = hertz.semi_axes(1.0)
    scale = hertz.k ** (1.0 / 3.0)  # semi-axes grow as N^(1/3) = (C_H delta^1.5)^(1/3)
    a_1, b_1 = (major * scale, minor * scale) if r_x >= r_y else (minor * scale, major * scale)
    g_w = wheel_modulus / (2.0 * (1.0 + wheel_poisson))
    g_r = rail_modulus / (2.0 * (1.0 + rail_poisson))
    shear = 2.0 / (1.0 / g_w + 1.0 / g_r)
    nu = 0.5 * shear * (wheel_poisson / g_w + rail_poisson / g_r)
    c11, c22 = kalker_coefficients(a_1 / b_1, nu)
    return WheelRailContact(hertz.k, a_1, b_1, shear, nu, c11, c22)


def _check_table(rows) -> None:
    if rows is not None and any(b[0] <= a[0] for a, b in zip(rows, rows[1:])):
        raise ValueError("the irregularity table must have strictly increasing positions")


def pack(properties: dict, reduced_mass: float, add_table) -> list[float]:
    """Parameters of one contact. reduced_mass: 1 / (1/m_wheel + 1/m_rail) of the marker bodies (kg,
    math.inf when neither moves), for the damping from `damping_ratio`."""
    c = contact(properties["rolling_radius"], properties.get("wheel_profile_radius"),
                properties.get("rail_profile_radius", 0.3), properties.get("wheel_youngs_modulus", 210e9),
                properties.get("wheel_poisson_ratio", 0.3), properties.get("rail_youngs_modulus", 210e9),
                properties.get("rail_poisson_ratio", 0.3))
    mu = properties.get("friction", 0.35)
    ratio = properties.get("friction_limit_ratio", 1.0)
    k_a = properties.get("adhesion_reduction", 1.0)
    k_s = properties.get("slip_reduction", 1.0)
    v_min = properties.get("min_speed", 0.1)
    if mu <= 0.0:
        raise ValueError("the friction coefficient must be positive")
    if not 0.0 < ratio <= 1.0:
        raise ValueError("friction_limit_ratio (Polach's A = mu_inf / mu_0) must lie in (0, 1]")
    if not 0.0 < k_s <= k_a <= 1.0:
        raise ValueError(f"Polach's reduction factors need 0 < k_S <= k_A <= 1 (have k_A = {k_a:g}, k_S = {k_s:g})")
    if v_min <= 0.0:
        raise ValueError("min_speed must be positive (it regularises the creepages at standstill)")
    damping = properties.get("damping")
    zeta = properties.get("damping_ratio", 0.05)
    root = 0.0
    if damping is None:
        damping = 0.0
        if zeta > 0.0 and math.isfinite(reduced_mass):
            # c = 2 zeta sqrt(k m), k = 1.5 C_H sqrt(delta): c = root * delta^(1/4)
            root = 2.0 * zeta * math.sqrt(1.5 * c.c_hertz * reduced_mass)
    table = properties.get("irregularity")
    _check_table(table)
    start, count = add_table(table)
    return [properties["rolling_radius"], c.c_hertz, c.a_1, c.b_1, c.shear_modulus, c.c11, c.c22, mu, ratio,
            properties.get("friction_decay", 0.0), k_a, k_s, v_min, damping, root, start, count,
            FILTERS[properties.get("contact_filter", "none")]]


@nb.njit(**JIT)
def creep_forces(xi_x: float, xi_y: float, normal: float, a: float, b: float, slip_speed: float,
                 p: np.ndarray) -> tuple:
    """(F_x, F_y) in N on the wheel for the creepages, the normal force N (N), the semi-axes a, b (m)
    and the slip speed (m/s): Kalker's linear forces saturated after Polach."""
    if normal <= 0.0:
        return 0.0, 0.0
    gab = p[SHEAR] * a * b
    lx, ly = gab * p[C11] * xi_x, gab * p[C22] * xi_y
    linear = math.sqrt(lx * lx + ly * ly)
    mu = p[MU] * ((1.0 - p[MU_RATIO]) * math.exp(-p[MU_DECAY] * slip_speed) + p[MU_RATIO])
    eps = math.pi * linear / (4.0 * mu * normal)
    k_a, k_s = p[K_A], p[K_S]
    if eps < 1e-9:
        ratio = 0.5 * (k_a + k_s)
    else:
        # F / |F_lin| = (k_A eps / (1 + (k_A eps)^2) + atan(k_S eps)) / (2 eps)
        ratio = (k_a * eps / (1.0 + (k_a * eps) ** 2) + math.atan(k_s * eps)) / (2.0 * eps)
    return -ratio * lx, -ratio * ly


@nb.njit(**JIT)
def _patch_integrals(s: float, a: float, xs: np.ndarray, ys: np.ndarray, start: int, count: int) -> tuple:
    """(z_f, dz_f/ds): the irregularity averaged over [s - a, s + a] with the weight 1 - u^2/a^2,
    and its slope (by parts: 3 / (2 a^3) int u z(s + u) du), exact for the piecewise-linear table
    (held constant beyond its ends)."""
    end = start + count
    k = curves.segment(s - a, xs, start, count)
    while k < end and xs[k] <= s - a:
        k += 1
    inv_a2 = 1.0 / (a * a)
    u0 = -a
    z0 = curves.value(s + u0, xs, ys, start, count, False)
    mean = moment = 0.0
    while u0 < a:
        u1 = a
        if k < end and xs[k] < s + a:
            u1 = xs[k] - s
            k += 1
        z1 = curves.value(s + u1, xs, ys, start, count, False)
        beta = (z1 - z0) / (u1 - u0) if u1 > u0 else 0.0
        alpha = z0 - beta * u0
        # z = alpha + beta u on [u0, u1]
        mean += (alpha * (u1 - u1 ** 3 * inv_a2 / 3.0) + beta * (0.5 * u1 * u1 - 0.25 * u1 ** 4 * inv_a2)
                 - alpha * (u0 - u0 ** 3 * inv_a2 / 3.0) - beta * (0.5 * u0 * u0 - 0.25 * u0 ** 4 * inv_a2))
        moment += 0.5 * alpha * (u1 * u1 - u0 * u0) + beta * (u1 ** 3 - u0 ** 3) / 3.0
        u0, z0 = u1, z1
    return 0.75 * mean / a, 1.5 * moment / a ** 3


@nb.njit(**JIT)
def rail_height(s: float, half_length: float, p: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> tuple:
    """(z, dz/ds) of the rail top at the travel s (m): the irregularity table, averaged over the
    contact length 2 * half_length when the contact filter is on; (0, 0) without a table."""
    count = int(p[IRR_COUNT])
    if count == 0:
        return 0.0, 0.0
    start = int(p[IRR_START])
    if p[FILTER] == 1.0 and half_length > 0.0:
        return _patch_integrals(s, half_length, xs, ys, start, count)
    z = curves.value(s, xs, ys, start, count, False)
    if s <= xs[start] or s >= xs[start + count - 1]:
        return z, 0.0
    return z, curves.slope(s, xs, ys, start, count)


@nb.njit(**JIT)
def forces(i_from: np.ndarray, i_to: np.ndarray, params: np.ndarray, out_row: np.ndarray, markers: Markers,
           bodies: BodyStates, xs: np.ndarray, ys: np.ndarray, elem_force: np.ndarray, elem_torque: np.ndarray,
           elem_values: np.ndarray) -> None:
    for e in range(i_from.shape[0]):
        i, j = i_from[e], i_to[e]
        p = params[e]
        o = out_row[e]
        xr, yr, zr, rr, vxr, vyr, vzr, wxr, wyr, wzr = marker_state(i, markers, bodies)
        xw, yw, zw, rw, vxw, vyw, vzw, wxw, wyw, wzw = marker_state(j, markers, bodies)
        exx, exy, exz = rr[0], rr[3], rr[6]
        eyx, eyy, eyz = rr[1], rr[4], rr[7]
        nx, ny, nz = rr[2], rr[5], rr[8]
        ax, ay, az = rw[2], rw[5], rw[8]
        # lowest point of the rolling circle: along -(n - (n . e_a) e_a)
        na = nx * ax + ny * ay + nz * az
        dx, dy, dz = nx - na * ax, ny - na * ay, nz - na * az
        dn = math.sqrt(dx * dx + dy * dy + dz * dz)
        elem_force[o, 0] = elem_force[o, 1] = elem_force[o, 2] = 0.0
        elem_torque[o, 0] = elem_torque[o, 1] = elem_torque[o, 2] = 0.0
        elem_values[o, 0] = elem_values[o, 1] = elem_values[o, 2] = elem_values[o, 3] = 0.0
        if dn < 1e-9:
            continue  # axle along the rail normal: no rolling contact
        r0 = p[R0]
        px, py, pz = xw - r0 * dx / dn, yw - r0 * dy / dn, zw - r0 * dz / dn
        height = (px - xr) * nx + (py - yr) * ny + (pz - zr) * nz
        s = (px - xr) * exx + (py - yr) * exy + (pz - zr) * exz
        z, slope = rail_height(s, 0.0, p, xs, ys)
        if p[FILTER] == 1.0 and z - height > 0.0:
            z, slope = rail_height(s, p[A_1] * math.sqrt(z - height), p, xs, ys)
        delta = z - height
        if delta <= 0.0:
            continue
        # material-point velocities at P
        sx, sy, sz = px - xw, py - yw, pz - zw
        uwx, uwy, uwz = vxw + wyw * sz - wzw * sy, vyw + wzw * sx - wxw * sz, vzw + wxw * sy - wyw * sx
        tx, ty, tz = px - xr, py - yr, pz - zr
        urx, ury, urz = vxr + wyr * tz - wzr * ty, vyr + wzr * tx - wxr * tz, vzr + wxr * ty - wyr * tx
        slip_x, slip_y, slip_z = uwx - urx, uwy - ury, uwz - urz
        travel = (vxw - urx) * exx + (vyw - ury) * exy + (vzw - urz) * exz
        rate = slope * travel - (slip_x * nx + slip_y * ny + slip_z * nz)
        root = math.sqrt(delta)
        damping = p[DAMPING] + p[DAMPING_ROOT] * math.sqrt(root)
        normal = max(p[C_H] * delta * root + damping * rate, 0.0)
        speed = max(abs(travel), p[V_MIN])
        vx = slip_x * exx + slip_y * exy + slip_z * exz
        vy = slip_x * eyx + slip_y * eyy + slip_z * eyz
        xi_x, xi_y = vx / speed, vy / speed
        a = p[A_1] * root
        fx, fy = creep_forces(xi_x, xi_y, normal, a, p[B_1] * root, math.sqrt(vx * vx + vy * vy), p)
        gx = normal * nx + fx * exx + fy * eyx
        gy = normal * ny + fx * exy + fy * eyy
        gz = normal * nz + fx * exz + fy * eyz
        apply_at(j, 1.0, px, py, pz, gx, gy, gz, 0.0, 0.0, 0.0, markers, bodies)
        apply_at(i, -1.0, px, py, pz, gx, gy, gz, 0.0, 0.0, 0.0, markers, bodies)
        elem_force[o, 0], elem_force[o, 1], elem_force[o, 2] = gx, gy, gz
        elem_torque[o, 0] = sy * gz - sz * gy
        elem_torque[o, 1] = sz * gx - sx * gz
        elem_torque[o, 2] = sx * gy - sy * gx
        elem_values[o, 0], elem_values[o, 1], elem_values[o, 2], elem_values[o, 3] = normal, fx, xi_x, a
