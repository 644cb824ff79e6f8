"""Physics checks of the rolling-bearing force elements (ball: Hertzian point contacts; tapered and
cylindrical roller: sliced line contacts) against textbook numbers and formulas recomputed here.

Sources:
- [H] Harris & Kotzalas, Rolling Bearing Analysis, 5th ed. (2007), vol. 1: ch. 2 curvature sums
  (worked example of the 209 deep-groove ball bearing), ch. 6 Hertz contact and Palmgren's line
  contact, ch. 7 load distribution (Stribeck, Sjovall integrals).
- [NSK] NSK technical catalogue E728, "Bearing internal load distribution and displacement":
  Q_max = 4.37 F_r / (Z cos a) for point contact and 4.08 F_r / (Z cos a) for line contact at
  zero clearance; there (load zone eps = 0.5) F_a = 1.216 F_r tan a (point), 1.260 F_r tan a (line).
- Hertz's exact relation for the ellipse, F(rho) = ((k^2 + 1) E - 2 F) / ((k^2 - 1) E), solved
  here with scipy's complete elliptic integrals (independent of the Hamrock-Brewe fits the
  module uses).

The kernels are evaluated on hand-built Markers/BodyStates arrays (a shaft body row displaced
against the ground row), the seat-load functions on ring displacements q = (dx, dy, dz, tx, ty, tz)
of the shaft against the seat, in the seat frame.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from modelkit.mbs import bearing_geometry as geo
from modelkit.mbs.elements import ball_bearing as bb
from modelkit.mbs.elements import roller_bearing as rb
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.rotations import exp_tuple

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------


def ball_params(z=10, d=19.05e-3, dm=0.110, alpha=0.0, pd=0.0, fi=0.52, fo=0.53, e=2.08e11, nu=0.3, damping=0.0):
    return bb.pack(dict(balls=z, ball_diameter=d, pitch_diameter=dm, contact_angle=alpha, radial_clearance=pd,
                        inner_conformity=fi, outer_conformity=fo, youngs_modulus=e, poisson_ratio=nu,
                        damping=damping))


def roller_params(z=20, d=14.1e-3, length=24.675e-3, dm=0.110, alpha=math.radians(16.0), gr=0.0, slices=20,
                  crowning=0.0, damping=0.0):
    return rb.pack(dict(rollers=z, roller_diameter=d, roller_length=length, pitch_diameter=dm, contact_angle=alpha,
                        radial_clearance=gr, slices=slices, crowning=crowning, damping=damping))


def radial_displacement(module, params, force: float) -> float:
    """dx with F_x = force, all other ring DOF held at zero."""
    return brentq(lambda x: module.seat_load(params, [x, 0, 0, 0, 0, 0])[0] - force, 0.0, 2e-3, xtol=1e-18,
                  rtol=1e-14)


def radial_stiffness(module, params, force: float) -> float:
    x = radial_displacement(module, params, force)
    return module.linearised_stiffness(params, [x, 0, 0, 0, 0, 0])[0, 0]


def exact_hertz(r_x: float, r_y: float, e_eff: float):
    """(kappa, E, F, K) of a point contact from Hertz's exact relation (Q = K delta^1.5, [H] ch. 6:
    delta = F [9 / (2 E R) (Q / (pi kappa E'))^2]^(1/3))."""
    f_rho = (r_y - r_x) / (r_y + r_x)

    def residual(kappa):
        m = 1.0 - 1.0 / kappa ** 2
        return ((kappa ** 2 + 1) * ellipe(m) - 2 * ellipk(m)) / ((kappa ** 2 - 1) * ellipe(m)) - f_rho

    kappa = brentq(residual, 1.0 + 1e-9, 1e3, xtol=1e-14)
    m = 1.0 - 1.0 / kappa ** 2
    ell_e, ell_f = ellipe(m), ellipk(m)
    r = 1.0 / (1.0 / r_x + 1.0 / r_y)
    # Q = K delta^1.5 from delta^3 = F^3 9 Q^2 / (2 E R pi^2 kappa^2 E'^2)
    k = math.sqrt(2.0 * ell_e * r * math.pi ** 2 * kappa ** 2 * e_eff ** 2 / (9.0 * ell_f ** 3))
    return kappa, ell_e, ell_f, k


def skew(p):
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def ring_map(p):
    """G = [I, -skew(p)]: displacement u = d + theta x p of a point p of the inner ring."""
    return np.hstack([np.eye(3), -skew(p)])


def tuple_matrix(t) -> np.ndarray:
    return np.array(t, dtype=float).reshape(3, 3)


def rz(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def kernel_state(q, seat_rotation, spin=0.0, velocity=(0.0, 0.0, 0.0), spin_rate=0.0):
    """Markers/BodyStates of a shaft body (row 0) against the ground (row 1): marker 0 on the shaft
    (`from`), marker 1 on the ground (`to`) at the bearing centre c with frame A_o = seat_rotation.
    The shaft marker sits at c + A_o d with the frame A_o exp(theta) Rz(spin); the shaft's COM lies
    0.2 m along its axis from the marker, its body axes are turned against the marker frame.
    velocity: the shaft's COM velocity (global); spin_rate: its angular velocity about its own axis."""
    centre = np.array([0.3, -0.2, 1.1])
    a_o = np.asarray(seat_rotation, dtype=float)
    d, theta = np.asarray(q[:3], float), np.asarray(q[3:5], float)
    a_i = a_o @ tuple_matrix(exp_tuple(theta[0], theta[1], 0.0)) @ rz(spin)
    x_i = centre + a_o @ d
    body_rot = a_i @ tuple_matrix(exp_tuple(0.3, -0.2, 0.5))  # body axes = marker frame turned
    com = x_i - a_i @ np.array([0.0, 0.0, 0.2])
    omega = a_i @ np.array([0.0, 0.0, spin_rate])
    markers = Markers(np.array([0, 1], dtype=np.int64),
                      np.array([body_rot.T @ (x_i - com), centre]),
                      np.array([body_rot.T @ a_i, a_o]))
    bodies = BodyStates(np.array([com, np.zeros(3)]), np.array([body_rot, np.eye(3)]),
                        np.array([velocity, np.zeros(3)], dtype=float), np.array([omega, np.zeros(3)], dtype=float),
                        np.zeros((2, 3)), np.zeros((2, 3)))
    return markers, bodies, com, x_i, centre


def run_kernel(module, params, markers, bodies, cage=0.0):
    elem_force, elem_torque = np.zeros((1, 3)), np.zeros((1, 3))
    z, zdot = np.array([cage]), np.zeros(1)
    module.forces(np.array([0]), np.array([1]), np.array([params], dtype=float), np.array([0]), np.array([0]),
                  markers, bodies, z, zdot, elem_force, elem_torque)
    return elem_force[0], elem_torque[0], zdot[0]


SEAT = tuple_matrix(exp_tuple(0.4, -1.1, 0.7))  # an arbitrary seat frame: the bearing axis is not global z


# ---------------------------------------------------------------------------------------------
# 1. Hertzian point contact of one ball
# ---------------------------------------------------------------------------------------------


def test_curvature_sums_of_the_209_bearing_against_harris_example() -> None:
    """[H] ch. 2 worked example, 209 deep-groove ball bearing: D = 12.7 mm, d_m = 65 mm,
    f_i = f_o = 0.52: sum_rho_i = 0.2018 /mm, F(rho)_i = 0.9399, sum_rho_o = 0.1378 /mm,
    F(rho)_o = 0.9120."""
    inner = geo.ball_raceway_curvature(12.7e-3, 65e-3, 0.0, 0.52, "inner")
    outer = geo.ball_raceway_curvature(12.7e-3, 65e-3, 0.0, 0.52, "outer")
    assert inner.sum_rho * 1e-3 == pytest.approx(0.2018, abs=2e-4)
    assert inner.f_rho == pytest.approx(0.9399, abs=2e-4)
    assert outer.sum_rho * 1e-3 == pytest.approx(0.1378, abs=2e-4)
    assert outer.f_rho == pytest.approx(0.9120, abs=2e-4)


def test_hertz_constants_against_the_exact_elliptic_solution_and_harris_steel_formula() -> None:
    """K of each raceway contact and K_n of the ball within 2 % of Hertz's exact chain; the
    deflection within 2 % of Harris's steel formula delta = 2.79e-4 delta* Q^(2/3) sum_rho^(1/3)
    (mm, N; E = 2.075e5 N/mm^2, nu = 0.3), delta* from the exact kappa, E, F."""
    d, dm = 12.7e-3, 65e-3  # the 209 bearing of [H]
    balls = geo.ball_set(d, dm, 0.0, 0.52, 0.52, youngs_modulus=2.075e11, poisson_ratio=0.3)
    e_eff = 2.075e11 / (1 - 0.3 ** 2)
    gamma = d / dm
    ks = []
    for contact, rho_x, f in ((balls.inner, 2 * gamma / (d * (1 - gamma)), 0.52),
                              (balls.outer, -2 * gamma / (d * (1 + gamma)), 0.52)):
        r_x = 1.0 / (2.0 / d + rho_x)
        r_y = 1.0 / (2.0 / d - 1.0 / (f * d))
        kappa, ell_e, ell_f, k = exact_hertz(r_x, r_y, e_eff)
        assert contact.kappa == pytest.approx(kappa, rel=0.02)
        assert contact.k == pytest.approx(k, rel=0.02)
        delta_star = 2 * ell_f / math.pi * (math.pi / (2 * kappa ** 2 * ell_e)) ** (1 / 3)
        sum_rho_mm = 1e-3 * (1 / r_x + 1 / r_y)
        load = 5000.0
        harris_mm = 2.79e-4 * delta_star * load ** (2 / 3) * sum_rho_mm ** (1 / 3)
        assert contact.deflection(load) * 1e3 == pytest.approx(harris_mm, rel=0.02)
        ks.append(k)
    k_n = 1.0 / ((1 / ks[0]) ** (2 / 3) + (1 / ks[1]) ** (2 / 3)) ** 1.5
    assert balls.k_n == pytest.approx(k_n, rel=0.02)


def test_single_ball_deflection_and_stiffness_from_the_kernel() -> None:
    """Four balls, zero clearance, the inner ring pushed toward the ball at psi = 0: only that ball
    carries, so F = Q and the approach is delta_i(Q) + delta_o(Q) of the exact Hertz chain (within
    2 %), the stiffness dQ/d delta = 1.5 Q / delta."""
    d, dm, fi, fo = 19.05e-3, 0.110, 0.52, 0.53
    p = ball_params(z=4, d=d, dm=dm, fi=fi, fo=fo)
    e_eff = 2.08e11 / (1 - 0.3 ** 2)
    gamma = d / dm
    k_i = exact_hertz(1 / (2 / d + 2 * gamma / (d * (1 - gamma))), 1 / (2 / d - 1 / (fi * d)), e_eff)[3]
    k_o = exact_hertz(1 / (2 / d - 2 * gamma / (d * (1 + gamma))), 1 / (2 / d - 1 / (fo * d)), e_eff)[3]
    for delta in (5e-6, 20e-6):
        load = bb.seat_load(p, [delta, 0, 0, 0, 0, 0])
        q = load[0]
        assert np.allclose(load[1:], 0.0, atol=1e-9 * q)
        approach = (q / k_i) ** (2 / 3) + (q / k_o) ** (2 / 3)
        assert delta == pytest.approx(approach, rel=0.02)
        k = bb.linearised_stiffness(p, [delta, 0, 0, 0, 0, 0])[0, 0]
        assert k == pytest.approx(1.5 * q / approach, rel=0.02)


# ---------------------------------------------------------------------------------------------
# 2. Load distribution: Stribeck and Sjovall
# ---------------------------------------------------------------------------------------------


def test_stribeck_maximum_ball_load_at_zero_clearance() -> None:
    """Q_max = 4.37 F_r / Z (Stribeck; [H] ch. 7; [NSK] eq. 4) within 2 %, 6216-like set, 10 kN."""
    p = ball_params()
    x = radial_displacement(bb, p, 10e3)
    q_max = bb.ball_loads(p, [x, 0, 0, 0, 0, 0])[:, 1].max()
    assert q_max * 10 / 10e3 == pytest.approx(4.37, rel=0.02)


def test_stribeck_maximum_roller_load_and_induced_axial_force_at_zero_clearance() -> None:
    """Line contact, zero clearance, axially located (dz = 0, load zone eps = 0.5):
    Q_max = 4.08 F_r / (Z cos a) and F_a = 1.260 F_r tan a ([NSK] eq. 5 and its eps = 0.5 case),
    each within 2 %; 32216-like set."""
    alpha = math.radians(16.0)
    p = roller_params(alpha=alpha)
    x = radial_displacement(rb, p, 10e3)
    q_max = rb.roller_loads(p, [x, 0, 0, 0, 0, 0])[:, 1].max()
    load = rb.seat_load(p, [x, 0, 0, 0, 0, 0])
    assert q_max * 20 * math.cos(alpha) / 10e3 == pytest.approx(4.08, rel=0.02)
    assert load[2] / (10e3 * math.tan(alpha)) == pytest.approx(1.260, rel=0.02)


def sjovall_jr(eps: float, exponent: float) -> float:
    """J_r(eps) = 1/(2 pi) int [1 - (1 - cos psi) / (2 eps)]^n cos psi dpsi over the load zone ([H] ch. 7)."""
    limit = math.acos(max(-1.0, 1.0 - 2.0 * eps))
    f = lambda psi: max(0.0, 1.0 - (1.0 - math.cos(psi)) / (2.0 * eps)) ** exponent * math.cos(psi)
    return quad(f, -limit, limit, limit=200)[0] / (2.0 * math.pi)


@pytest.mark.parametrize("pd, force", [(20e-6, 10e3), (40e-6, 5e3), (20e-6, 2e3)])
def test_load_distribution_with_clearance_against_sjovall(pd: float, force: float) -> None:
    """With clearance P_d the load zone shrinks to eps = (1 - P_d / (2 delta_r)) / 2 and
    F_r = Z Q_max J_r(eps) ([H] ch. 7), Q_max = K_n (delta_r - P_d/2)^1.5: within 2 % for a set of
    40 balls (close to the integral). Stribeck's rule of thumb Q_max = 5 F_r / Z covers the usual
    clearances: 5.0 +- 12 % for the 10-ball 6216-like set at 20 um and 10 kN."""
    p = ball_params(z=40, pd=pd)
    x = radial_displacement(bb, p, force)
    eps = 0.5 * (1.0 - pd / (2.0 * x))
    q_max = p[5] * (x - 0.5 * pd) ** 1.5
    assert force == pytest.approx(40 * q_max * sjovall_jr(eps, 1.5), rel=0.02)
    assert bb.ball_loads(p, [x, 0, 0, 0, 0, 0])[:, 1].max() == pytest.approx(q_max, rel=1e-9)
    p10 = ball_params(pd=20e-6)
    x10 = radial_displacement(bb, p10, 10e3)
    ratio = bb.ball_loads(p10, [x10, 0, 0, 0, 0, 0])[:, 1].max() * 10 / 10e3
    assert 4.4 < ratio < 5.6


# ---------------------------------------------------------------------------------------------
# 3. Load-dependent stiffness and clearance
# ---------------------------------------------------------------------------------------------


def test_ball_bearing_radial_stiffness_grows_as_the_cube_root_of_the_load() -> None:
    """Zero clearance: delta_r ~ F^(2/3), so K_r = dF/d delta_r ~ F^(1/3) (log-log slope within 2 %)."""
    p = ball_params()
    k1, k2 = radial_stiffness(bb, p, 2e3), radial_stiffness(bb, p, 20e3)
    assert math.log(k2 / k1) / math.log(10.0) == pytest.approx(1 / 3, rel=0.02)


def test_roller_bearing_radial_stiffness_grows_as_the_tenth_root_of_the_load() -> None:
    """Straight rollers, zero clearance: q ~ delta^(10/9) per slice, so K_r ~ delta^(1/9) ~ F^(1/10)
    (slope within 2 %); logarithmic crowning (ISO/TS 16281 profile) makes it stiffen faster at
    light load (the contact length grows), with a slope between 1/10 and 1/3."""
    p = roller_params()
    k1, k2 = radial_stiffness(rb, p, 2e3), radial_stiffness(rb, p, 20e3)
    assert math.log(k2 / k1) / math.log(10.0) == pytest.approx(0.1, rel=0.02)
    crowned = roller_params(crowning=geo.ISO_CROWNING_FACTOR * 14.1e-3)
    slope = math.log(radial_stiffness(rb, crowned, 20e3) / radial_stiffness(rb, crowned, 2e3)) / math.log(10.0)
    assert 0.11 < slope < 1 / 3


def test_ball_bearing_with_clearance_has_no_stiffness_until_contact() -> None:
    """P_d = 20 um: no load and zero stiffness while the shaft moves less than P_d / 2 radially
    or, axially, less than A sin(a_f), cos(a_f) = 1 - P_d / (2 A), A = (f_i + f_o - 1) D (the axial
    play of a deep-groove bearing, [H] ch. 2); load and stiffness just beyond."""
    pd, d = 20e-6, 19.05e-3
    p = ball_params(pd=pd, d=d)
    assert np.all(bb.linearised_stiffness(p, np.zeros(6)) == 0.0)
    assert np.all(bb.seat_load(p, [0.99 * pd / 2, 0, 0, 0, 0, 0]) == 0.0)
    assert np.all(bb.linearised_stiffness(p, [0.99 * pd / 2, 0, 0, 0, 0, 0]) == 0.0)
    assert bb.seat_load(p, [1.01 * pd / 2, 0, 0, 0, 0, 0])[0] > 0.0
    assert bb.linearised_stiffness(p, [1.01 * pd / 2, 0, 0, 0, 0, 0])[0, 0] > 1e6
    a = (0.52 + 0.53 - 1.0) * d
    axial_half_play = a * math.sin(math.acos(1.0 - pd / (2.0 * a)))
    assert axial_half_play == pytest.approx(0.1377e-3, rel=1e-3)  # 0.275 mm axial play
    assert np.all(bb.seat_load(p, [0, 0, 0.999 * axial_half_play, 0, 0, 0]) == 0.0)
    assert bb.seat_load(p, [0, 0, 1.001 * axial_half_play, 0, 0, 0])[2] > 0.0
    assert bb.seat_load(p, [0, 0, -1.001 * axial_half_play, 0, 0, 0])[2] < 0.0  # both shoulders
    with pytest.raises(ValueError):
        ball_params(pd=-5e-6)


def test_roller_bearing_clearance_and_preload() -> None:
    """Cylindrical: no stiffness within g_r / 2. Tapered with preload (g_r = -10 um): at rest every
    slice is compressed by |g_r| cos(a) / 2, the bearing pushes the cone back with
    F_a = Z n_s k_s (|g_r| cos(a) / 2)^(10/9) sin(a) and is stiff at q = 0."""
    cyl = roller_params(alpha=0.0, gr=20e-6)
    assert np.all(rb.linearised_stiffness(cyl, [0.99e-5, 0, 0, 0, 0, 0]) == 0.0)
    assert rb.linearised_stiffness(cyl, [1.01e-5, 0, 0, 0, 0, 0])[0, 0] > 1e6
    alpha = math.radians(16.0)
    pre = roller_params(gr=-10e-6, alpha=alpha)
    load = rb.seat_load(pre, np.zeros(6))
    expected = 20 * 20 * pre[7] * (5e-6 * math.cos(alpha)) ** (10 / 9) * math.sin(alpha)
    assert load[2] == pytest.approx(expected, rel=1e-9)
    assert np.allclose(load[[0, 1, 3, 4]], 0.0, atol=1e-9 * expected)
    assert rb.linearised_stiffness(pre, np.zeros(6))[0, 0] > 1e8


# ---------------------------------------------------------------------------------------------
# 4. Line contact against Palmgren
# ---------------------------------------------------------------------------------------------


def test_palmgren_constant_in_harris_units() -> None:
    """Inverting delta = 3.84e-5 Q^0.9 / l^0.8 gives K = 8.06e4 l^(8/9) N/mm^(10/9) ([H] ch. 6)."""
    length_mm = 20.0
    k_si = geo.line_contact_constant(length_mm * 1e-3)
    assert k_si / 1e3 ** (10 / 9) == pytest.approx(8.06e4 * length_mm ** (8 / 9), rel=2e-3)


@pytest.mark.parametrize("alpha_deg, slices", [(0.0, 1), (0.0, 20), (16.0, 20)])
def test_single_roller_deflection_against_palmgren(alpha_deg: float, slices: int) -> None:
    """Four rollers, zero clearance, straight profile, the cone pushed radially toward the roller
    at psi = 0: its normal approach dx cos(a) equals Palmgren's inner + outer deflection
    2 * 3.84e-5 Q^0.9 / l^0.8 (mm, N) within 2 %, and F_z / F_x = tan(a)."""
    alpha, length = math.radians(alpha_deg), 24.675e-3
    p = roller_params(z=4, alpha=alpha, slices=slices, length=length)
    for dx in (3e-6, 15e-6):
        load = rb.seat_load(p, [dx, 0, 0, 0, 0, 0])
        q = load[0] / math.cos(alpha)
        palmgren_mm = 2 * 3.84e-5 * q ** 0.9 / (length * 1e3) ** 0.8
        assert dx * math.cos(alpha) * 1e3 == pytest.approx(palmgren_mm, rel=0.02)
        assert load[2] == pytest.approx(load[0] * math.tan(alpha), rel=1e-9, abs=1e-9 * load[0])


# ---------------------------------------------------------------------------------------------
# 5. Finite-difference stiffness against the analytic derivative
# ---------------------------------------------------------------------------------------------


def ball_analytic(p, q, cage):
    """Load and stiffness of the ball set, recomputed from the groove-centre geometry ([H] ch. 7):
    per ball s = (s_r0 + u.e_r) e_r + (s_a0 + u.e_z) e_z, Q = K_n (|s| - A)^1.5 along s/|s|,
    u = G q; K = sum G^T [Q' n n^T + Q/|s| (P - n n^T)] G with P the projection on (e_r, e_z)."""
    z, kn, a, sr0, sa0, ri, zi = int(p[0]), p[5], p[6], p[7], p[8], p[9], p[10]
    load, k = np.zeros(6), np.zeros((6, 6))
    for j in range(z):
        psi = cage + 2 * math.pi * j / z
        e_r, e_z = np.array([math.cos(psi), math.sin(psi), 0.0]), np.array([0.0, 0.0, 1.0])
        g = ring_map(ri * e_r + zi * e_z)
        u = g @ q
        s = (sr0 + u @ e_r) * e_r + (sa0 + u @ e_z) * e_z
        dist = np.linalg.norm(s)
        delta = dist - a
        if delta <= 0:
            continue
        n = s / dist
        qj, dq = kn * delta ** 1.5, 1.5 * kn * delta ** 0.5
        proj = np.outer(e_r, e_r) + np.outer(e_z, e_z)
        h = dq * np.outer(n, n) + qj / dist * (proj - np.outer(n, n))
        load += g.T @ (qj * n)
        k += g.T @ h @ g
    return load, k


def roller_analytic(p, q, cage):
    """Per slice: q = k_s delta^(10/9) along the fixed normal n at p_jk; K = sum k' G^T n n^T G."""
    z, length, ns, ks = int(p[0]), p[2], int(p[6]), p[7]
    alpha, gr, d, dm = p[4], p[5], p[1], p[3]
    load, k = np.zeros(6), np.zeros((6, 6))
    for j in range(z):
        psi = cage + 2 * math.pi * j / z
        e_r, e_z = np.array([math.cos(psi), math.sin(psi), 0.0]), np.array([0.0, 0.0, 1.0])
        n = math.cos(alpha) * e_r + math.sin(alpha) * e_z
        gen = -math.sin(alpha) * e_r + math.cos(alpha) * e_z
        for t in geo.slice_positions(length, ns):
            point = 0.5 * dm * e_r - 0.5 * d * n + t * gen
            g = ring_map(point)
            delta = n @ (g @ q) - 0.5 * gr * math.cos(alpha)
            if delta <= 0:
                continue
            load += g.T @ (ks * delta ** (10 / 9) * n)
            k += (10 / 9) * ks * delta ** (1 / 9) * g.T @ np.outer(n, n) @ g
    return load, k


def test_ball_bearing_finite_difference_stiffness_against_analytic_derivative() -> None:
    """Angular-contact-like set with clearance under radial + axial + tilt displacement at an odd
    cage angle: the load equals the recomputed one (1e-9) and the forward-difference 6x6 matrix the
    analytic tangent within 1e-4 of its largest entry (rows/columns in N/m, N, N m)."""
    p = ball_params(alpha=math.radians(15.0), pd=10e-6)
    q = np.array([25e-6, -12e-6, 30e-6, 2e-4, -1.5e-4, 0.3])
    cage = 0.37
    load, k = ball_analytic(p, q, cage)
    assert np.allclose(bb.seat_load(p, q, cage_angle=cage), load, rtol=1e-9, atol=1e-9 * np.abs(load).max())
    kfd = bb.linearised_stiffness(p, q, cage_angle=cage)
    scale = np.abs(k).max()
    assert np.abs(kfd - k).max() < 1e-4 * scale
    assert np.abs(kfd[:, 5]).max() == 0.0 and np.abs(kfd[5, :]).max() == 0.0  # the spin is free
    assert np.abs(k - k.T).max() < 1e-9 * scale  # conservative: symmetric


def test_roller_bearing_finite_difference_stiffness_against_analytic_derivative() -> None:
    p = roller_params(gr=10e-6, slices=8)
    q = np.array([20e-6, 8e-6, 6e-6, 1e-4, 2e-4, 0.0])
    cage = 0.21
    load, k = roller_analytic(p, q, cage)
    assert np.allclose(rb.seat_load(p, q, cage_angle=cage), load, rtol=1e-9, atol=1e-9 * np.abs(load).max())
    kfd = rb.linearised_stiffness(p, q, cage_angle=cage)
    assert np.abs(kfd - k).max() < 1e-4 * np.abs(k).max()


# ---------------------------------------------------------------------------------------------
# 6. The compiled kernels on marker and body arrays
# ---------------------------------------------------------------------------------------------


# cage speed over inner-ring speed, rolling without slip, outer ring at rest ([H] ch. 8):
# w_c / w_i = (1 - D cos(a) / d_m) / 2 (for the tapered bearing with its one effective angle)
BALL_CAGE_RATIO = 0.5 * (1.0 - 19.05e-3 * math.cos(math.radians(10.0)) / 0.110)
ROLLER_CAGE_RATIO = 0.5 * (1.0 - 14.1e-3 * math.cos(math.radians(16.0)) / 0.110)


@pytest.mark.parametrize("module, params, cage_ratio", [
    (bb, ball_params(alpha=math.radians(10.0), pd=10e-6, damping=500.0), BALL_CAGE_RATIO),
    (rb, roller_params(gr=10e-6, slices=6, damping=500.0), ROLLER_CAGE_RATIO)])
def test_kernel_on_markers_matches_the_seat_load_and_balances(module, params, cage_ratio) -> None:
    """Seat frame turned arbitrarily, the shaft displaced, tilted and spinning about its axis: the
    kernel's load on the `to` marker is A_o (F, M + d x F) of the seat-load function, the shaft body
    gets the opposite force, the total moment about the origin vanishes, a spin about the axis adds
    no damping, and the cage angle turns at (1 - D cos(a) / d_m) / 2 of the relative spin about the
    seat axis (the spin about the tilted shaft axis times cos |theta|) to 1e-9."""
    q = np.array([30e-6, 10e-6, 15e-6, 1.5e-4, -1e-4, 0.0])
    spin_rate = 150.0
    markers, bodies, com, x_i, centre = kernel_state(q, SEAT, spin=1.3, spin_rate=spin_rate)
    force, torque, zdot = run_kernel(module, params, markers, bodies, cage=0.4)
    ref = module.seat_load(params, q, cage_angle=0.4)
    f_ref = SEAT @ ref[:3]
    m_ref = SEAT @ ref[3:] + np.cross(x_i - centre, f_ref)
    scale = np.abs(f_ref).max()
    assert scale > 100.0
    assert np.allclose(force, f_ref, atol=1e-7 * scale)
    assert np.allclose(torque, m_ref, atol=1e-7 * scale)
    assert np.allclose(bodies.force[0], -force, atol=1e-9 * scale) and np.allclose(bodies.force[1], force)
    moment = sum(bodies.torque[b] + np.cross(bodies.pos[b], bodies.force[b]) for b in range(2))
    assert np.abs(moment).max() < 1e-9 * scale
    assert zdot == pytest.approx(cage_ratio * spin_rate * math.cos(math.hypot(q[3], q[4])), rel=1e-9)


def test_kernel_damping_along_a_single_loaded_contact() -> None:
    """Four balls, only the one at psi = 0 loaded: the shaft moving along its normal at v adds the
    whole bearing damping c v (a single contact takes the full share)."""
    c, v, dx = 800.0, 0.02, 10e-6
    p = ball_params(z=4, damping=c)
    q = np.array([dx, 0, 0, 0, 0, 0])
    markers, bodies, *_ = kernel_state(q, SEAT, velocity=SEAT @ np.array([v, 0.0, 0.0]))
    force, _, _ = run_kernel(bb, p, markers, bodies)
    static = bb.seat_load(p, q)[0]
    # (the balls at +-90 deg just touch at zero clearance and take a share of order 1e-7)
    assert SEAT.T @ force == pytest.approx([static + c * v, 0.0, 0.0], abs=1e-6 * static)


# The roller bearing's damping law, as documented in modelkit/mbs/elements/roller_bearing.py ("as
# for the ball bearing", docs/kit-format.md): a convention of the kit, no standard gives one. The
# bearing's `damping` c is split over the loaded slices in proportion to their contact stiffness
# k_jk = dq/d delta = (10/9) k_s delta_jk^(1/9), each share acting along the roller's normal n_j on
# its slice's approach rate: f = c sum k_jk delta_jk' n_j / sum k_jk.


def test_roller_kernel_damping_along_a_single_loaded_roller() -> None:
    """Tapered (a = 16 deg), four rollers, g_r = 20 um: the cone displaced along the normal n of the
    roller at psi = 0 so that this roller is compressed by 10 um (the rollers at +-90 deg, approach
    sin^2(a) u - g_r cos(a) / 2, stay free) and moving along n at v. Its slices take the whole
    damping, F = (Q + c v) n, Q from Palmgren's 10 um = 2 * 3.84e-5 Q^0.9 / l^0.8 (mm, N), rel 1e-6."""
    c, v, approach, alpha, gr, length = 800.0, 0.02, 10e-6, math.radians(16.0), 20e-6, 24.675e-3
    p = roller_params(z=4, alpha=alpha, gr=gr, length=length, slices=6, damping=c)
    n = np.array([math.cos(alpha), 0.0, math.sin(alpha)])
    u = 0.5 * gr * math.cos(alpha) + approach
    assert math.sin(alpha) ** 2 * u < 0.5 * gr * math.cos(alpha)
    markers, bodies, *_ = kernel_state(np.concatenate([u * n, np.zeros(3)]), SEAT, velocity=SEAT @ (v * n))
    force, _, _ = run_kernel(rb, p, markers, bodies)
    q = (approach * 1e3 * (length * 1e3) ** 0.8 / (2 * 3.84e-5)) ** (1 / 0.9)
    assert c * v > 1e-3 * q
    assert SEAT.T @ force == pytest.approx((q + c * v) * n, rel=1e-6, abs=1e-6 * q)


def test_roller_damping_of_a_tilting_cone_against_the_slice_sum() -> None:
    """Tapered set with clearance, displaced and tilted so that the rollers carry unevenly along
    their length (the roller at the edge of the load zone only partly), the cone moving and tilting
    at q': the damping load seat_load(q, q') - seat_load(q) equals c sum k_jk delta_jk' (n_j,
    p_jk x n_j) / sum k_jk over the loaded slices, delta_jk = n_j . G_jk q - g_r cos(a) / 2 and
    delta_jk' = n_j . G_jk q' (G_jk: u = d + theta x p_jk), force and moment each within 1e-9."""
    c, z, d, length, dm, alpha, gr, ns = 500.0, 20, 14.1e-3, 24.675e-3, 0.110, math.radians(16.0), 10e-6, 8
    p = roller_params(z=z, d=d, length=length, dm=dm, alpha=alpha, gr=gr, slices=ns, damping=c)
    q = np.array([20e-6, 8e-6, 6e-6, 4e-4, 6e-4, 0.0])
    rate = np.array([0.01, -0.004, 0.002, 0.8, -0.5, 0.0])
    cage = 0.21
    weighted, k_sum, partly_loaded = np.zeros(6), 0.0, 0
    for j in range(z):
        psi = cage + 2 * math.pi * j / z
        e_r, e_z = np.array([math.cos(psi), math.sin(psi), 0.0]), np.array([0.0, 0.0, 1.0])
        n = math.cos(alpha) * e_r + math.sin(alpha) * e_z
        line = -math.sin(alpha) * e_r + math.cos(alpha) * e_z
        loaded = 0
        for k in range(ns):
            g = ring_map(0.5 * dm * e_r - 0.5 * d * n + (-0.5 * length + (k + 0.5) * length / ns) * line)
            delta = n @ (g @ q) - 0.5 * gr * math.cos(alpha)
            if delta <= 0:
                continue
            loaded += 1
            k_jk = delta ** (1 / 9)  # (10/9) k_s cancels in the split
            weighted += k_jk * (n @ (g @ rate)) * (g.T @ n)
            k_sum += k_jk
        partly_loaded += 0 < loaded < ns
    assert partly_loaded > 0
    expected = c * weighted / k_sum
    damping_load = rb.seat_load(p, q, velocity=rate, cage_angle=cage) - rb.seat_load(p, q, cage_angle=cage)
    for part in (slice(0, 3), slice(3, 6)):  # force (N) and moment (N m) each on its own scale
        assert np.abs(damping_load[part] - expected[part]).max() < 1e-9 * np.abs(expected[part]).max()


# ---------------------------------------------------------------------------------------------
# 7. The bundled bearings: SKF 6216-like ball bearing against a 32216-like tapered roller bearing
# ---------------------------------------------------------------------------------------------


def implementation_geometry(name: str) -> dict:
    """Local parameters of components/bearing/<name> evaluated from their formulas (mm, deg)."""
    doc = yaml.safe_load((ROOT / "components" / "bearing" / name / "implementation.yaml").read_text())
    component = yaml.safe_load((ROOT / "components" / "bearing" / "component.yaml").read_text())
    values = {k: float(str(v).split()[0]) for k, v in doc["parameters"].items()}
    values["radial_clearance"] = float(component["parameters"]["radial_clearance"]["default"])  # um
    for key, spec in doc["local_parameters"].items():
        default = spec["default"]
        values[key] = float(eval(default[1:], {"pi": math.pi, "round": round}, dict(values))  # noqa: S307
                            if isinstance(default, str) else default)
    return values


def test_ball_against_tapered_roller_radial_stiffness_at_10_kN(record_property) -> None:
    """Linearised radial stiffness at F_r = 10 kN, axially located (dz = 0) and without tilt, with
    the kit's geometry and its default clearance of 20 um (and at zero clearance). Reported for the
    issue note; the tapered roller bearing's line contacts make it several times stiffer."""
    g = implementation_geometry("ball")
    assert (round(g["balls"]), g["ball_diameter"]) == (10, pytest.approx(19.05))
    t = implementation_geometry("tapered_roller")
    assert (round(t["rollers"]), t["roller_diameter"], t["roller_length"]) == (20, pytest.approx(14.1),
                                                                               pytest.approx(24.675))
    results = {}
    for clearance in (g["radial_clearance"], 0.0):
        ball = ball_params(z=round(g["balls"]), d=g["ball_diameter"] * 1e-3, dm=g["pitch_diameter"] * 1e-3,
                           alpha=math.radians(g["contact_angle"]), pd=clearance * 1e-6)
        roller = roller_params(z=round(t["rollers"]), d=t["roller_diameter"] * 1e-3, length=t["roller_length"] * 1e-3,
                               dm=t["pitch_diameter"] * 1e-3, alpha=math.radians(t["contact_angle"]),
                               gr=clearance * 1e-6, slices=round(t["slices"]))
        for name, module, params in (("6216", bb, ball), ("32216", rb, roller)):
            x = radial_displacement(module, params, 10e3)
            k = module.linearised_stiffness(params, [x, 0, 0, 0, 0, 0])
            results[(name, clearance)] = (k[0, 0], x, module.seat_load(params, [x, 0, 0, 0, 0, 0])[2])
    for (name, clearance), (k, x, fz) in results.items():
        print(f"{name}-like, clearance {clearance:g} um, F_r = 10 kN: K_rr = {k:.4g} N/m, "
              f"delta_r = {x * 1e6:.2f} um, induced F_a = {fz:.4g} N")
        record_property(f"K_rr {name} {clearance:g}um [N/m]", float(k))
    k_ball, k_roller = results[("6216", 20.0)][0], results[("32216", 20.0)][0]
    assert 1e8 < k_ball < 1e9 and 1e9 < k_roller < 5e9
    assert k_roller > 3 * k_ball
