"""Wheel-rail contact (family wheel_rail) and running resistance (family running_resistance).

Numbers from outside the code:
- Hertz elliptical contact in Johnson's form (Contact Mechanics, 1985, ch. 3 and 4): for the
  gap A x^2 + B y^2 (A < B), e^2 = 1 - b^2/a^2 solves B/A = (E(e)/(1 - e^2) - K(e)) / (K(e) - E(e));
  then a^3 = 3 P (K - E) / (2 pi E* A e^2), b = a sqrt(1 - e^2), p0 = 3 P / (2 pi a b),
  delta = p0 b K(e) / E* (solved below with scipy's elliptic integrals, independently of the
  Harris-style formulation in modelkit.mbs.bearing_geometry);
- Hertz's coefficients m, n of a = m (3 pi P (k1 + k2) / (4 (A + B)))^(1/3), b = n (...)^(1/3),
  cos(theta) = (B - A) / (A + B), as tabulated by Timoshenko & Goodier, Theory of Elasticity,
  2nd ed. (1951), sec. 140: theta = 60 deg: 1.486, 0.717; 70 deg: 1.284, 0.802; 80 deg: 1.128, 0.893;
- circular contact a = (3 P R / (4 E*))^(1/3) (Johnson ch. 4), Kalker's coefficients at a/b = 1,
  nu = 0.25: C11 = 4.12, C22 = 3.67 (Kalker 1990, table E.3; also a/b = 0.5: 3.62, 3.01 and
  a/b = 2: 5.10, 4.90);
- Coulomb's limit mu N; Polach's small-creep slope (k_A + k_S) / 2 times Kalker's (Polach 2005);
  Polach's creep force law (Vehicle System Dynamics 33 (suppl.) (1999) 728) inverted for the creepage;
- Hertz's stiffness dN/ddelta = 1.5 N / delta and the damping 2 zeta sqrt(k m) of an oscillator;
- Newton for a driven wheelset carrying a mass; Davis's balance A + B v + C v^2 + m g i = F.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from dynamics_helpers import bushing, element, load, marker, rot_x, settings, system
from modelkit.kit.errors import KitError
from modelkit.mbs.assembly import assemble
from modelkit.mbs.elements import running_resistance as rr
from modelkit.mbs.elements import wheel_rail as wr
from modelkit.mbs.families import FAMILIES
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.system import Body
from modelkit.solve.time_integration import integrator

E_STEEL, NU_STEEL = 210e9, 0.3
R0 = 0.46  # m, rolling radius
G = 9.81
AXLE = rot_x(-math.pi / 2)  # marker z along the body's y axis (the axle)


def johnson_hertz(load_n: float, curv_a: float, curv_b: float, e_star: float) -> tuple[float, float, float]:
    """(a, b, delta) of the elliptical Hertz contact with the gap A x^2 + B y^2, A <= B (a along x)."""
    if curv_a == curv_b:
        a = (3 * load_n / (4 * e_star * 2 * curv_a)) ** (1 / 3)
        return a, a, a * a * 2 * curv_a
    def ratio(e2: float) -> float:
        k, e = ellipk(e2), ellipe(e2)
        return (e / (1 - e2) - k) / (k - e)
    e2 = brentq(lambda x: ratio(x) - curv_b / curv_a, 1e-12, 1 - 1e-15, xtol=1e-16)
    k, e = ellipk(e2), ellipe(e2)
    a = (3 * load_n * (k - e) / (2 * math.pi * e_star * curv_a * e2)) ** (1 / 3)
    b = a * math.sqrt(1 - e2)
    p0 = 3 * load_n / (2 * math.pi * a * b)
    return a, b, p0 * b * k / e_star


def e_star(e: float = E_STEEL, nu: float = NU_STEEL) -> float:
    return 1.0 / (2 * (1 - nu ** 2) / e)


def params(reduced_mass: float = math.inf, **given) -> np.ndarray:
    """A packed parameter row of one contact (family defaults, then `given`) between bodies of the
    reduced mass `reduced_mass` (inf: neither moves)."""
    props = {n: p.default for n, p in FAMILIES["wheel_rail"].properties.items() if not p.required}
    props.update(rolling_radius=R0, **given)
    return np.array(wr.pack(props, reduced_mass, lambda rows, strictly_increasing=False: (0.0, 0.0)))


def normal_force(p: np.ndarray, delta: float, rate: float) -> float:
    """N from the element kernel for a wheel (body row 0, not turning) whose centre lies r0 - delta
    above a ground rail (row 1) and moves down at `rate` (the approach rate delta')."""
    markers = Markers(np.array([0, 1]), np.zeros((2, 3)), np.array([AXLE, np.eye(3)]))
    bodies = BodyStates(np.array([[0.0, 0.0, R0 - delta], [0.0, 0.0, 0.0]]), np.array([np.eye(3)] * 2),
                        np.array([[0.0, 0.0, -rate], [0.0, 0.0, 0.0]]), np.zeros((2, 3)), np.zeros((2, 3)),
                        np.zeros((2, 3)))
    values = np.zeros((1, 4))
    wr.forces(np.array([1]), np.array([0]), p[None], np.array([0]), markers, bodies, np.zeros(1), np.zeros(1),
              np.zeros((1, 3)), np.zeros((1, 3)), values)
    return values[0, 0]


# --- contact law ---------------------------------------------------------------------------------


def test_hertz_approach_under_static_wheel_load() -> None:
    # 80 kN on r0 = 0.46 m, rail head 0.3 m, straight wheel profile, steel on steel
    a_ref, b_ref, delta_ref = johnson_hertz(80e3, 1 / (2 * R0), 1 / (2 * 0.3), e_star())
    c = wr.contact(R0, None, 0.3)
    assert c.approach(80e3) == pytest.approx(delta_ref, rel=5e-3)
    assert c.semi_axes(80e3) == pytest.approx((a_ref, b_ref), rel=5e-3)
    # the rail head is curved more across than the wheel along: the ellipse is longer along the track
    assert c.semi_axes(80e3)[0] > c.semi_axes(80e3)[1]
    # a hollow (worn) wheel profile widens the contact across the track and lowers the stiffness
    hollow = wr.contact(R0, -0.6, 0.3)
    assert hollow.semi_axes(80e3)[1] > c.semi_axes(80e3)[1]
    assert hollow.approach(80e3) < c.approach(80e3)


@pytest.mark.parametrize("theta_deg, m, n", [(60.0, 1.486, 0.717), (70.0, 1.284, 0.802), (80.0, 1.128, 0.893)])
def test_semi_axes_against_hertz_coefficient_table(theta_deg: float, m: float, n: float) -> None:
    # rail head radius chosen so that cos(theta) = (B - A) / (A + B) with A = 1/(2 r0), B = 1/(2 R_r)
    cos_t = math.cos(math.radians(theta_deg))
    rail = R0 * (1 - cos_t) / (1 + cos_t)
    curv_sum = 1 / (2 * R0) + 1 / (2 * rail)
    k = (1 - NU_STEEL ** 2) / (math.pi * E_STEEL)
    load_n = 100e3
    scale = (3 * math.pi * load_n * 2 * k / (4 * curv_sum)) ** (1 / 3)
    a, b = wr.contact(R0, None, rail).semi_axes(load_n)
    assert a == pytest.approx(m * scale, rel=2e-2)
    assert b == pytest.approx(n * scale, rel=2e-2)


def test_kalker_table_values() -> None:
    assert wr.kalker_coefficients(1.0, 0.25) == pytest.approx((4.12, 3.67), abs=1e-9)
    assert wr.kalker_coefficients(0.5, 0.25) == pytest.approx((3.62, 3.01), abs=1e-9)
    assert wr.kalker_coefficients(2.0, 0.25) == pytest.approx((5.10, 4.90), abs=1e-9)
    # between the rows (b/a = 0.6 and 0.7) and columns the coefficients lie between the neighbours
    c11, c22 = wr.kalker_coefficients(1.5, 0.3)
    lo, hi = wr.kalker_coefficients(1 / 0.7, 0.3), wr.kalker_coefficients(1 / 0.6, 0.3)
    assert lo[0] < c11 < hi[0] and lo[1] < c22 < hi[1]
    assert 4.54 < lo[0] < 5.58 and 4.78 < hi[0] < 5.80


def test_small_creep_gives_kalker_linear_slope() -> None:
    # circular contact: rail head radius = rolling radius, straight tread; nu = 0.25 (Kalker's table column)
    nu = 0.25
    p = params(rail_profile_radius=R0, wheel_poisson_ratio=nu, rail_poisson_ratio=nu)
    load_n = 60e3
    e_eff = 1.0 / (2 * (1 - nu ** 2) / E_STEEL)
    # crossed cylinders of equal radius: a sphere of radius R = r0 on a plane
    a = (3 * load_n * R0 / (4 * e_eff)) ** (1 / 3)
    c = wr.contact(R0, None, R0, E_STEEL, nu, E_STEEL, nu)
    assert c.semi_axes(load_n) == pytest.approx((a, a), rel=1e-3)
    shear = E_STEEL / (2 * (1 + nu))
    xi = 1e-6
    fx, fy = wr.creep_forces(xi, 0.0, load_n, a, a, 0.0, p)
    assert fy == 0.0
    assert -fx / xi == pytest.approx(shear * a * a * 4.12, rel=1e-2)
    _, fy = wr.creep_forces(0.0, xi, load_n, a, a, 0.0, p)
    assert -fy / xi == pytest.approx(shear * a * a * 3.67, rel=1e-2)
    # Polach's reduction factors scale the initial slope by (k_A + k_S) / 2
    reduced = params(rail_profile_radius=R0, wheel_poisson_ratio=nu, rail_poisson_ratio=nu,
                     adhesion_reduction=0.6, slip_reduction=0.2)
    fx_r, _ = wr.creep_forces(xi, 0.0, load_n, a, a, 0.0, reduced)
    assert fx_r / fx == pytest.approx(0.4, rel=1e-3)


def test_contact_damping_follows_the_hertz_stiffness_and_the_reduced_mass() -> None:
    # Hertz N = C_H delta^1.5 (Johnson, as above) is stiff by k = dN/ddelta = 1.5 N / delta; the
    # damping c = 2 zeta sqrt(k m) gives the contact oscillator of the two bodies vibrating against
    # each other (reduced mass m = m_w m_r / (m_w + m_r)) the damping ratio zeta (family default 0.05)
    load_n, m_wheel, m_rail, rate = 40e3, 1500.0, 200.0, 0.1
    _, _, delta = johnson_hertz(load_n, 1 / (2 * R0), 1 / (2 * 0.3), e_star())
    m = m_wheel * m_rail / (m_wheel + m_rail)
    c = 2 * 0.05 * math.sqrt(1.5 * load_n / delta * m)
    p = params(reduced_mass=m)
    assert normal_force(p, delta, 0.0) == pytest.approx(load_n, rel=1e-9)
    assert normal_force(p, delta, rate) == pytest.approx(load_n + c * rate, rel=1e-9)
    # c ~ k^(1/2) ~ delta^(1/4): at delta / 16 the spring carries N / 64 and the damping halves
    assert normal_force(p, delta / 16, rate) == pytest.approx(load_n / 64 + c / 2 * rate, rel=1e-9)
    # the contact never pulls: a fast separation leaves no force
    assert normal_force(p, delta, -10 * load_n / c) == 0.0
    # a constant `damping` replaces the ratio
    assert normal_force(params(reduced_mass=m, damping=2e5), delta, rate) == pytest.approx(load_n + 2e5 * rate,
                                                                                           rel=1e-9)


def test_creep_force_saturates_at_mu_n() -> None:
    p = params(friction=0.35)
    c = wr.contact(R0, None, 0.3)
    load_n = 80e3
    a, b = c.semi_axes(load_n)
    for xi_x, xi_y in ((0.5, 0.0), (-0.3, 0.3), (0.0, -0.5)):
        fx, fy = wr.creep_forces(xi_x, xi_y, load_n, a, b, 1.0, p)
        assert math.hypot(fx, fy) == pytest.approx(0.35 * load_n, rel=5e-3)
        assert fx * xi_x <= 0.0 and fy * xi_y <= 0.0  # the creep force opposes the slip
    # below saturation the force stays below the linear one and below mu N
    fx, _ = wr.creep_forces(1e-3, 0.0, load_n, a, b, 0.0, p)
    linear = c.shear_modulus * a * b * c.c11 * 1e-3
    assert 0.5 * linear < -fx < min(linear, 0.35 * load_n)
    # falling friction (Polach 2005): mu = mu_0 ((1 - A) exp(-B w) + A) at the slip speed w
    falling = params(friction=0.4, friction_limit_ratio=0.4, friction_decay=0.6)
    fx, _ = wr.creep_forces(0.5, 0.0, load_n, a, b, 2.0, falling)
    mu = 0.4 * (0.6 * math.exp(-1.2) + 0.4)
    assert -fx == pytest.approx(mu * load_n, rel=5e-3)


def test_contact_filter_attenuates_short_waves() -> None:
    # Hertz-weighted average over 2a of z = z0 sin(k s): gain 3 (sin(ka) - ka cos(ka)) / (ka)^3
    wavelength, amplitude, half = 0.01, 1e-5, 4e-3
    s_table = np.arange(0.0, 0.2 + 1e-9, 5e-5)
    rows = np.column_stack([s_table, amplitude * np.sin(2 * math.pi * s_table / wavelength)])
    p = params(contact_filter="hertz")
    p[wr.IRR_START], p[wr.IRR_COUNT] = 0.0, float(len(rows))
    xs, ys = rows[:, 0].copy(), rows[:, 1].copy()
    s = np.linspace(0.05, 0.15, 400)
    z = np.array([wr.rail_height(x, half, p, xs, ys)[0] for x in s])
    slope = np.array([wr.rail_height(x, half, p, xs, ys)[1] for x in s])
    k = 2 * math.pi / wavelength
    ka = k * half
    gain = 3 * (math.sin(ka) - ka * math.cos(ka)) / ka ** 3
    basis = np.column_stack([np.sin(k * s), np.cos(k * s)])
    coef, *_ = np.linalg.lstsq(basis, z, rcond=None)
    assert math.hypot(*coef) == pytest.approx(gain * amplitude, rel=1e-2)
    coef, *_ = np.linalg.lstsq(basis, slope, rcond=None)
    assert math.hypot(*coef) == pytest.approx(gain * amplitude * k, rel=1e-2)
    # without the filter the table is taken at the contact point
    p[wr.FILTER] = 0.0
    assert wr.rail_height(0.1025, half, p, xs, ys)[0] == pytest.approx(amplitude * math.sin(k * 0.1025), abs=1e-9)


# --- simulated systems ---------------------------------------------------------------------------

WS_MASS, WS_J, CAR_MASS, GAUGE = 1500.0, 100.0, 8000.0, 1.5


def simulate(sys) -> dict[str, np.ndarray]:
    assembly = assemble(sys)
    chunks = list(integrator(assembly, sys.solver).chunks(sys.solver.t_end))
    return {name: np.concatenate([getattr(c, name) for c in chunks]) for name in ("time", "pos", "u", "values")}


def wheelset(torque: float, car: bool = True, irregularity=None, velocity: float = 0.0, t_end: float = 1.5,
             output_rate: float = 500.0, method: str = "gen-alpha"):
    """A wheelset (axle along y) on two straight rails under gravity, a torque about its axle, and
    optionally a lumped mass on a stiff bushing at its centre."""
    bodies = [Body("ws", WS_MASS, ((800.0, 0, 0), (0, WS_J, 0), (0, 0, 800.0)), (0, 0, 0), (0, 0, R0),
                   ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0)), velocity=(velocity, 0, 0),
                   angular_velocity=(0, velocity / R0, 0))]
    markers = [marker("ws.c", "ws"), marker("ws.left", "ws", (0, GAUGE / 2, 0), AXLE),
               marker("ws.right", "ws", (0, -GAUGE / 2, 0), AXLE),
               marker("rail.left", "ground", (0, GAUGE / 2, 0)), marker("rail.right", "ground", (0, -GAUGE / 2, 0))]
    extra = {} if irregularity is None else {"irregularity": irregularity}
    elements = [element("contact_left", "wheel_rail", "rail.left", "ws.left", rolling_radius=R0, **extra),
                element("contact_right", "wheel_rail", "rail.right", "ws.right", rolling_radius=R0, **extra)]
    if car:
        bodies.append(Body("car", CAR_MASS, ((1e4, 0, 0), (0, 1e4, 0), (0, 0, 1e4)), (0, 0, 0), (0, 0, R0),
                           ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0))))
        markers.append(marker("car.c", "car"))
        # translation only: the wheelset turns freely in it
        elements.append(bushing("suspension", "car.c", "ws.c", (1e8, 1e8, 1e8, 0, 0, 0), (3e5, 3e5, 3e5, 0, 0, 0)))
    motor = load("motor", "ws.c", (0, 1, 0), family="torque", offset=torque, ramp_time=0.2)
    return system(bodies, markers, elements, [motor], gravity=(0, 0, -G),
                  solver=settings(method, t_end=t_end, step=2e-4, output_rate=output_rate, rtol=1e-6, atol=1e-9))


@pytest.mark.parametrize("method", ["gen-alpha", "bdf"])
def test_driven_wheelset_accelerates_as_newton_says(method: str) -> None:
    torque = 4000.0
    out = simulate(wheelset(torque, method=method))
    t, u = out["time"], out["u"]
    late = t > 0.6
    acc_car = np.polyfit(t[late], u[late, 6], 1)[0]  # car body: second free body
    acc_ws = np.polyfit(t[late], u[late, 0], 1)[0]
    expected = torque / R0 / (WS_MASS + CAR_MASS + WS_J / R0 ** 2)
    assert acc_car == pytest.approx(expected, rel=1e-2)
    assert acc_ws == pytest.approx(expected, rel=1e-2)
    # the wheels roll with the creepage xi = (v - r0 omega) / v, negative under traction (the wheel
    # turns faster than it rolls), that Polach's law (1999, k_A = k_S = 1) needs for the creep force
    # F = m a / 2 of each wheel at its load N = W / 2:
    #   F = 2 mu N / pi (eps / (1 + eps^2) + atan(eps)),  eps = pi G a b C11 |xi| / (4 mu N)
    # (Polach's eps = 2/3 C pi a^2 b |xi| / (mu N), C = 3/8 G C11 / a); a, b from Hertz (Johnson), C11
    # from Kalker's table E.3 (a > b: b/a = 0.7: 4.54 at nu = 0.25, 5.58 at 0.5; b/a = 0.8: 4.36, 5.42)
    mu, wheel_load = 0.35, (WS_MASS + CAR_MASS) * G / 2
    creep_force = (WS_MASS + CAR_MASS) * expected / 2
    a, b, _ = johnson_hertz(wheel_load, 1 / (2 * R0), 1 / (2 * 0.3), e_star())
    c11 = np.interp(b / a, (0.7, 0.8), [np.interp(NU_STEEL, (0.25, 0.5), row) for row in ((4.54, 5.58), (4.36, 5.42))])
    eps = brentq(lambda e: 2 * mu * wheel_load / math.pi * (e / (1 + e * e) + math.atan(e)) - creep_force, 0.0, 1.0)
    xi = -4 * mu * wheel_load * eps / (math.pi * E_STEEL / (2 * (1 + NU_STEEL)) * a * b * c11)
    rolling = (u[late, 0] - R0 * u[late, 4]) / u[late, 0]
    assert rolling.mean() == pytest.approx(xi, rel=2e-3)
    values = out["values"]
    assert values[late][:, 0, 2].mean() == pytest.approx(xi, rel=2e-3)  # the reported creepage
    # the load shared by both wheels
    normal = values[late][:, 0, 0] + values[late][:, 1, 0]
    assert normal.mean() == pytest.approx((WS_MASS + CAR_MASS) * G, rel=1e-3)
    traction = values[late][:, 0, 1] + values[late][:, 1, 1]
    assert traction.mean() == pytest.approx((WS_MASS + CAR_MASS) * expected, rel=1e-2)


def test_wheelset_slips_above_the_adhesion_limit() -> None:
    torque = 20000.0  # T / r0 = 43 kN against mu N = 0.35 * 93 kN = 33 kN
    out = simulate(wheelset(torque))
    t, u, values = out["time"], out["u"], out["values"]
    late = t > 0.6
    ratio = values[late][:, :, 1].sum(axis=1) / values[late][:, :, 0].sum(axis=1)
    assert ratio.mean() == pytest.approx(0.35, rel=1e-2)
    acc_car = np.polyfit(t[late], u[late, 6], 1)[0]
    assert acc_car == pytest.approx(0.35 * G, rel=1e-2)
    # the wheels spin up: r0 omega - v grows at r0 (T - mu N r0) / J - mu g (Newton for the wheelset)
    slip = R0 * u[:, 4] - u[:, 0]
    expected = R0 * (torque - 0.35 * (WS_MASS + CAR_MASS) * G * R0) / WS_J - 0.35 * G
    assert np.polyfit(t[late], slip[late], 1)[0] == pytest.approx(expected, rel=1e-2)


def test_wheelset_follows_a_long_wave_irregularity() -> None:
    # 0.5 mm at 2 m wavelength, 10 m/s: 5 Hz, far below the contact resonance (~140 Hz), so the
    # wheelset follows the rail and the normal force varies by m w^2 z0 (Newton). The table is a
    # polygon: its kinks (every 1 ms) shake the contact at 1 kHz, so every step is sampled.
    amplitude, wavelength, speed = 5e-4, 2.0, 10.0
    s = np.linspace(-1.0, 30.0, 3101)
    table = tuple((float(x), float(amplitude * math.sin(2 * math.pi * x / wavelength))) for x in s)
    out = simulate(wheelset(0.0, car=False, irregularity=table, velocity=speed, t_end=1.2, output_rate=5000.0))
    t, pos, values = out["time"], out["pos"], out["values"]
    late = t > 0.2
    omega = 2 * math.pi * speed / wavelength
    basis = np.column_stack([np.ones(late.sum()), np.sin(omega * t[late]), np.cos(omega * t[late])])
    coef, *_ = np.linalg.lstsq(basis, pos[late, 0, 2], rcond=None)
    assert math.hypot(coef[1], coef[2]) == pytest.approx(amplitude, rel=2e-2)
    coef, *_ = np.linalg.lstsq(basis, values[late][:, :, 0].sum(axis=1), rcond=None)
    assert coef[0] == pytest.approx(WS_MASS * G, rel=1e-3)
    assert math.hypot(coef[1], coef[2]) == pytest.approx(WS_MASS * omega ** 2 * amplitude, rel=3e-2)


def test_wheelset_on_an_elastic_track_sinks_by_both_compliances() -> None:
    # both rails on one track body (200 kg) on a bushing to the ground: in equilibrium the track
    # sinks by (W + m_t g) / k and the wheel centre by that plus the Hertz approach at W / 2
    # (Johnson, as above); the contact reaction acts on the track body. The run ends at rest, where
    # Newton converges at the round-off floor of the element loads (modelkit/solve/gen_alpha.py).
    k_track, m_track = 5e7, 200.0
    bodies = [Body("ws", WS_MASS, ((800.0, 0, 0), (0, WS_J, 0), (0, 0, 800.0)), (0, 0, 0), (0, 0, R0),
                   ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0))),
              Body("track", m_track, ((50.0, 0, 0), (0, 50.0, 0), (0, 0, 50.0)), (0, 0, 0), (0, 0, 0),
                   ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0)))]
    markers = [marker("ws.left", "ws", (0, GAUGE / 2, 0), AXLE), marker("ws.right", "ws", (0, -GAUGE / 2, 0), AXLE),
               marker("rail.left", "track", (0, GAUGE / 2, 0)), marker("rail.right", "track", (0, -GAUGE / 2, 0)),
               marker("track.c", "track"), marker("bed", "ground")]
    elements = [element("contact_left", "wheel_rail", "rail.left", "ws.left", rolling_radius=R0),
                element("contact_right", "wheel_rail", "rail.right", "ws.right", rolling_radius=R0),
                bushing("pads", "bed", "track.c", (k_track,) * 3 + (1e8,) * 3, (2e5,) * 3 + (1e5,) * 3)]
    out = simulate(system(bodies, markers, elements, [], gravity=(0, 0, -G),
                          solver=settings(t_end=0.4, step=2e-4, output_rate=500.0)))
    weight = WS_MASS * G
    sink = (weight + m_track * G) / k_track
    _, _, delta = johnson_hertz(weight / 2, 1 / (2 * R0), 1 / (2 * 0.3), e_star())
    assert out["pos"][-1, 1, 2] == pytest.approx(-sink, rel=5e-3)
    assert out["pos"][-1, 0, 2] - R0 == pytest.approx(-(sink + delta), rel=5e-3)
    assert out["values"][-1, :, 0].sum() == pytest.approx(weight, rel=1e-3)


def train(force: float, gradient: float = 0.0, t_end: float = 25.0):
    mass = 1000.0
    bodies = [Body("train", mass, ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0)), (0, 0, 0), (0, 0, 0),
                   ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0)))]
    markers = [marker("train.c", "train"), marker("track", "ground")]
    elements = [element("resistance", "running_resistance", "track", "train.c", davis_a=1000.0, davis_b=100.0,
                        davis_c=20.0, gradient=gradient)]
    traction = load("traction", "train.c", (1, 0, 0), offset=force)
    return system(bodies, markers, elements, [traction], solver=settings(t_end=t_end, step=5e-3, output_rate=20.0))


@pytest.mark.parametrize("gradient", [0.0, 0.02])
def test_running_resistance_balances_traction(gradient: float) -> None:
    force = 5000.0
    out = simulate(train(force, gradient))
    grade = 1000.0 * 9.80665 * math.sin(math.atan(gradient))
    # Davis: A + B v + C v^2 + grade = F
    a, b, c = 1000.0 + grade - force, 100.0, 20.0
    v_star = (-b + math.sqrt(b * b - 4 * c * a)) / (2 * c)
    assert out["u"][-1, 0] == pytest.approx(v_star, rel=5e-3)
    assert out["values"][-1, 0, 0] == pytest.approx(force, rel=5e-3)
    assert out["values"][-1, 0, 1] == pytest.approx(v_star, rel=5e-3)


def test_running_resistance_holds_a_train_below_the_breakaway_force() -> None:
    # the regularised sign: a force F < A leaves the creep speed v_eps atanh(F / A) (documented law)
    out = simulate(train(500.0, t_end=2.0))
    assert out["u"][-1, 0] == pytest.approx(0.01 * math.atanh(0.5), rel=1e-2)


def test_resistance_law_is_odd_in_speed() -> None:
    p = np.array(rr.pack({"davis_a": 1000.0, "davis_b": 100.0, "davis_c": 20.0}, math.inf))
    assert rr.resistance(20.0, p) == pytest.approx(1000.0 + 2000.0 + 8000.0)
    assert rr.resistance(-20.0, p) == pytest.approx(-(1000.0 + 2000.0 + 8000.0))


# --- bad input -----------------------------------------------------------------------------------


def contact_system(**given):
    bodies = [Body("ws", WS_MASS, ((800.0, 0, 0), (0, WS_J, 0), (0, 0, 800.0)), (0, 0, 0), (0, 0, R0),
                   ((1.0, 0, 0), (0, 1.0, 0), (0, 0, 1.0)))]
    markers = [marker("ws.left", "ws", (0, 0, 0), AXLE), marker("rail.left", "ground")]
    props = {"rolling_radius": R0, **given}
    return system(bodies, markers, [element("contact", "wheel_rail", "rail.left", "ws.left", **props)], [])


@pytest.mark.parametrize("given, message", [
    ({"wheel_profile_radius": -0.2}, "the profiles conform"),
    ({"wheel_profile_radius": 0.0}, "must not be 0: leave it out for a straight tread"),
    ({"adhesion_reduction": 0.5, "slip_reduction": 0.8}, "0 < k_S <= k_A <= 1"),
    ({"irregularity": ((0.0, 0.0), (1.0, 1e-4), (1.0, 2e-4))}, "strictly increasing positions"),
    ({"rolling_radius": 0.0}, "rolling radius must be positive"),
    ({"friction_limit_ratio": 1.5}, "friction_limit_ratio"),
])
def test_bad_wheel_rail_properties_are_refused(given: dict, message: str) -> None:
    with pytest.raises(KitError, match="element 'contact': .*" + message.replace("(", r"\(")):
        assemble(contact_system(**given))


def test_grade_resistance_needs_a_mass() -> None:
    markers = [marker("a", "ground"), marker("b", "ground", (1.0, 0, 0))]
    sys = system([], markers, [element("r", "running_resistance", "a", "b", davis_a=10.0, gradient=0.005)], [])
    with pytest.raises(KitError, match="element 'r': the grade resistance needs the train mass"):
        assemble(sys)


# --- through the kit ----------------------------------------------------------------------------

WHEELSET_KIT = {
    "components/wheelset/component.yaml": """
        kind: component
        schema: 1
        default: rigid
        markers:
          centre: {description: wheelset centre}
        parameters:
          r0: {unit: mm, default: 460 mm, min: 100 mm, description: rolling radius}
          m: {unit: kg, default: 1500 kg, min: 1 kg}
        """,
    "components/wheelset/rigid/implementation.yaml": """
        kind: implementation
        schema: 1
        bodies:
          axle: {mass: =m, inertia: [800, 100, 800]}
        markers:
          centre: {body: axle}
          left: {body: axle, position: [0, 0.75, 0], rotation: [-90, 0, 0]}
          right: {body: axle, position: [0, -0.75, 0], rotation: [-90, 0, 0]}
          rail_left: {body: ground, position: [0, 0.75, =-r0]}
          rail_right: {body: ground, position: [0, -0.75, =-r0]}
        elements:
          contact_left:
            type: wheel_rail
            from: rail_left
            to: left
            parameters: {rolling_radius: =r0, rail_profile_radius: 300 mm, contact_filter: hertz,
                         irregularity: [[0 m, 0 mm], [100 m, 0.1 mm]]}
          contact_right:
            type: wheel_rail
            from: rail_right
            to: right
            parameters: {rolling_radius: =r0, rail_profile_radius: 300 mm}
          resistance:
            type: running_resistance
            from: rail_left
            to: centre
            parameters: {davis_a: 100 N, davis_b: "10 N*s/m", gradient: 5}
        """,
    "models/axle.yaml": """
        kind: model
        schema: 1
        instances:
          ws: {component: wheelset}
        markers:
          centre: ws.centre
        """,
    "loadcases/standing.yaml": """
        kind: loadcase
        schema: 1
        gravity: [0, 0, "-9.81 m/s^2"]
        """,
    "scenarios/stand.yaml": """
        kind: scenario
        schema: 1
        model: axle
        loadcase: standing
        solver: {method: gen-alpha, t_end: 0.3 s, step: 2e-4 s, output_rate: 500 Hz}
        outputs:
          forces: ["*"]
        """,
}


def test_wheel_rail_and_resistance_from_a_kit(tmp_path) -> None:
    from conftest import Cli, write_kit
    from modelkit.kit.folder import read_kit
    from modelkit.kit.resolve import resolve_scenario
    from modelkit.results import open as open_result

    kit_dir = write_kit(tmp_path / "kit", WHEELSET_KIT)
    kit, problems = read_kit(kit_dir)
    assert not problems
    resolved = resolve_scenario(kit, kit.scenarios["stand"], (), ())
    props = {e.path: e.properties for e in resolved.elements}
    assert props["ws.contact_left"]["rolling_radius"] == pytest.approx(0.46)
    assert props["ws.contact_left"]["irregularity"][-1] == pytest.approx((100.0, 1e-4))
    assert props["ws.resistance"]["gradient"] == pytest.approx(0.005)  # 5 per mille
    result = Cli(kit_dir)("run", "scenarios/stand.yaml", "-o", "out/stand.h5")
    assert result.exit_code == 0, result.stdout + result.stderr
    with open_result(kit_dir / "out/stand.h5") as r:
        normal = r["forces/ws.contact_left/normal_force"]
        assert normal.unit == "N"
        assert r["forces/ws.contact_left/semi_axis"].unit == "m"
        total = normal.data[-1] + r["forces/ws.contact_right/normal_force"].data[-1]
        assert total == pytest.approx(1500.0 * G, rel=1e-3)
        # the grade (5 per mille uphill towards +x) pulls the wheelset back
        assert r["forces/ws.resistance/speed"].data[-1] < 0.0
        assert r["forces/ws.resistance/resistance"].unit == "N"
