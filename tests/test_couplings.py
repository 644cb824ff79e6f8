"""Shaft couplings: rubber wedge coupling (seed 000, 5.2), torsionally flexible coupling with a torque
curve, viscous coupling (seed 003). Numbers from outside the code:

- wedge coupling, n linear wedges on the radius r: the sums over the wedge angles theta_k = 2 pi k / n
  (n >= 3) of cos^2 and sin^2 are n / 2, so torsion n k_t r^2, radial n (k_r + k_t) / 2, axial n k_a
  and tilt n k_a r^2 / 2 (statics of parallel springs), and the same sums of the wedge dampers;
- torsional coupling: the torque is M(phi) + c_t phi' (spring and damper in parallel, Kelvin-Voigt);
  under a static torque the twist is the inverse of the torque curve, and the small oscillation of a
  rotor of inertia J about a preloaded point has omega = sqrt(k_t / J), k_t the tangent (segment)
  slope of the curve there (linearised single-DOF oscillator);
- viscous coupling: a constant braking torque T gives the steady slip M^-1(T); two free inertias
  exchange angular momentum only, J1 w1 + J2 w2 = const, and end at the common speed
  (J1 w1 + J2 w2) / (J1 + J2).

All couplings are checked with both flanges spinning (300 rad/s, or at an arbitrary absolute angle):
only the relative motion of the flanges may load them. The last tests write the couplings in kit
documents (units converted to SI, bounds refused with the document line).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from conftest import BASE_KIT, write_kit
from dynamics_helpers import body, diag, drive, element, load, marker, settings, system
from modelkit.kit.errors import KitError
from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.mbs.elements.torsional_coupling import swing_twist
from modelkit.mbs.forces import evaluate
from modelkit.mbs.rotations import matrix_to_quat, rotation_exp
from modelkit.mbs.system import System
from modelkit.solve.static import static_equilibrium
from modelkit.solve.time_integration import integrator

SPIN = 300.0  # rad/s
WEDGES, RADIUS = 8, 0.12
K_WEDGE = (2.0e6, 1.0e6, 0.5e6)  # N/m radial, tangential, axial
TWIST = np.linspace(-0.12, 0.12, 25)  # rad
# progressive rubber coupling: M = k0 phi (1 + (phi / 0.08)^2), k0 = 2e4 N m/rad (engineering estimate)
CURVE = tuple((float(p), float(2e4 * p * (1 + (p / 0.08) ** 2))) for p in TWIST)
BEARING = (5e7, 2e7, 2e5)  # N/m radial, N/m axial, N m/rad tilt


def rot(vector) -> np.ndarray:
    out = np.zeros((3, 3))
    rotation_exp(*map(float, vector), out)
    return out


def flanges(family: str, spin: float = 0.0, **props):
    """Two free hubs on the common z axis, coupled from hub `a` to hub `b`, both spinning at `spin`."""
    bodies = [body(name, 10.0, inertia=diag(0.2, 0.2, 0.5), angular_velocity=(0.0, 0.0, spin)) for name in "ab"]
    markers = [marker("a.flange", "a"), marker("b.flange", "b")]
    return system(bodies, markers, [element("coupling", family, "a.flange", "b.flange", **props)])


def loads_at(sys, angle: float, offset, relative, spin: float, velocity=(0.0, 0.0, 0.0),
             angular_velocity=(0.0, 0.0, 0.0)):
    """Load on hub b's flange (in hub a's axes) and the element values when both hubs are turned by
    `angle` about z and hub b is displaced by `offset` and rotated by `relative` (a rotation vector or
    matrix), and moves at `velocity` and turns at `angular_velocity` against hub a's spinning axes,
    all in hub a's axes."""
    relative = np.asarray(relative, dtype=float)
    relative = rot(relative) if relative.shape == (3,) else relative
    a = assemble(sys)
    ra = rot((0.0, 0.0, angle))
    pos = np.array([np.zeros(3), ra @ np.asarray(offset, dtype=float)])
    quat = np.zeros((2, 4))
    matrix_to_quat(ra, quat[0])
    matrix_to_quat(ra @ relative, quat[1])
    u = np.zeros(12)
    u[5] = spin
    u[6:9] = ra @ np.asarray(velocity, dtype=float) + np.cross((0.0, 0.0, spin), pos[1])
    u[9:12] = relative.T @ (np.array([0.0, 0.0, spin]) + angular_velocity)  # b spins about a's axis too
    work = a.new_work()
    evaluate(0.0, pos, quat, a.q0, u, a.z0, a.model, work, np.zeros(12), np.zeros(0))
    return ra.T @ work.elem_force[0], ra.T @ work.elem_torque[0], work.elem_values[0].copy()


def simulate(sys):
    """Time, body states u, element values of a run."""
    chunks = list(integrator(assemble(sys), sys.solver).chunks(sys.solver.t_end))
    return (np.concatenate([c.time for c in chunks]), np.concatenate([c.u for c in chunks]),
            np.concatenate([c.values for c in chunks]))


@pytest.mark.parametrize("twist", [0.0, 0.3, -1.9, 3.0, -3.1])
@pytest.mark.parametrize("tilt", [(0.0, 0.0), (0.02, -0.01), (0.4, 0.3)])
def test_swing_twist_recovers_twist_and_tilt(twist: float, tilt) -> None:
    """R = exp(tilt) R_z(twist) with the tilt axis in the flange plane gives back both, at any twist."""
    relative = rot((*tilt, 0.0)) @ rot((0.0, 0.0, twist))
    psi, tx, ty = swing_twist(tuple(relative.ravel()))
    assert psi == pytest.approx(twist, abs=1e-12)
    np.testing.assert_allclose((tx, ty), tilt, atol=1e-12)


def wedges(spin: float = 0.0, damping=(0.0, 0.0, 0.0)):
    return flanges("wedge_coupling", spin, wedges=float(WEDGES), radius=RADIUS, stiffness=K_WEDGE, damping=damping)


@pytest.mark.parametrize("angle, spin", [(0.0, 0.0), (1.234, SPIN), (-2.9, SPIN)])
def test_wedge_coupling_stiffness_closed_forms(angle: float, spin: float) -> None:
    k_r, k_t, k_a = K_WEDGE
    n, r, small = WEDGES, RADIUS, 1e-6
    sys = wedges(spin)
    force, torque, values = loads_at(sys, angle, (0, 0, 0), (0, 0, small), spin)
    assert -torque[2] / small == pytest.approx(n * k_t * r**2, rel=1e-3)
    assert values[0] == pytest.approx(-small, rel=1e-6)  # twist: lead of `a` over `b`
    assert values[1] == pytest.approx(torque[2], rel=1e-9)
    force, _, _ = loads_at(sys, angle, (small, 0, 0), (0, 0, 0), spin)
    assert -force[0] / small == pytest.approx(n * (k_r + k_t) / 2, rel=1e-3)
    assert abs(force[1]) < 1e-6 * abs(force[0])
    force, _, _ = loads_at(sys, angle, (0, small, 0), (0, 0, 0), spin)
    assert -force[1] / small == pytest.approx(n * (k_r + k_t) / 2, rel=1e-3)
    force, _, _ = loads_at(sys, angle, (0, 0, small), (0, 0, 0), spin)
    assert -force[2] / small == pytest.approx(n * k_a, rel=1e-3)
    _, torque, _ = loads_at(sys, angle, (0, 0, 0), (small, 0, 0), spin)
    assert -torque[0] / small == pytest.approx(n * k_a * r**2 / 2, rel=1e-3)
    _, torque, _ = loads_at(sys, angle, (0, 0, 0), (0, small, 0), spin)
    assert -torque[1] / small == pytest.approx(n * k_a * r**2 / 2, rel=1e-3)


@pytest.mark.parametrize("angle, spin", [(0.0, 0.0), (-2.9, SPIN)])
def test_wedge_coupling_damping_closed_forms(angle: float, spin: float) -> None:
    """The wedge dampers add like the springs: a relative twist rate psi' of hub b gives the torque
    -n c_t r^2 psi', a radial rate v the force -n (c_r + c_t) / 2 v, an axial one -n c_a v, a tilt
    rate -n c_a r^2 / 2 (sums of cos^2 and sin^2 over the wedge angles, as for the stiffness)."""
    c_r, c_t, c_a = damping = (3e3, 1e3, 2e3)  # N s/m
    n, r, rate = WEDGES, RADIUS, 0.5  # rad/s or m/s
    sys = wedges(spin, damping)
    _, torque, _ = loads_at(sys, angle, (0, 0, 0), (0, 0, 0), spin, angular_velocity=(0, 0, rate))
    assert torque[2] == pytest.approx(-n * c_t * r**2 * rate, rel=1e-3)
    force, _, _ = loads_at(sys, angle, (0, 0, 0), (0, 0, 0), spin, velocity=(rate, 0, 0))
    assert force[0] == pytest.approx(-n * (c_r + c_t) / 2 * rate, rel=1e-3)
    assert abs(force[1]) < 1e-6 * abs(force[0])
    force, _, _ = loads_at(sys, angle, (0, 0, 0), (0, 0, 0), spin, velocity=(0, rate, 0))
    assert force[1] == pytest.approx(-n * (c_r + c_t) / 2 * rate, rel=1e-3)
    force, _, _ = loads_at(sys, angle, (0, 0, 0), (0, 0, 0), spin, velocity=(0, 0, rate))
    assert force[2] == pytest.approx(-n * c_a * rate, rel=1e-3)
    _, torque, _ = loads_at(sys, angle, (0, 0, 0), (0, 0, 0), spin, angular_velocity=(rate, 0, 0))
    assert torque[0] == pytest.approx(-n * c_a * r**2 / 2 * rate, rel=1e-3)


def test_wedge_damping_is_silent_when_the_flanges_turn_together() -> None:
    twist = 1e-3
    static = loads_at(wedges(0.0), 0.7, (0, 0, 0), (0, 0, twist), 0.0)[1]
    spinning = loads_at(wedges(SPIN, damping=(3e3, 3e3, 3e3)), 0.7, (0, 0, 0), (0, 0, twist), SPIN)[1]
    np.testing.assert_allclose(spinning, static, rtol=1e-9, atol=1e-9 * abs(static[2]))


def test_wedge_coupling_transmits_the_brake_torque_while_spinning() -> None:
    """Hub a driven at 300 rad/s, hub b braked by 500 N m: steady twist T / (n k_t r^2), torque T."""
    brake, inertia = 500.0, 0.5
    bodies = [body("a", 10.0), body("b", 10.0, inertia=diag(0.2, 0.2, inertia))]
    markers = [marker("a.flange", "a"), marker("b.flange", "b")]
    coupling = element("coupling", "wedge_coupling", "a.flange", "b.flange", wedges=float(WEDGES), radius=RADIUS,
                       stiffness=K_WEDGE, damping=(500.0, 1000.0, 500.0))
    excitations = [drive("motor", "a.flange", "prescribed_rotation", axis=(0, 0, 1), speed=SPIN, ramp_time=0.3),
                   load("brake", "b.flange", (0, 0, 1), family="torque", offset=-brake, ramp_time=0.3)]
    t, u, values = simulate(system(bodies, markers, [coupling], excitations, solver=settings(t_end=0.8, step=1e-4)))
    late = t > 0.6
    k_torsion = WEDGES * K_WEDGE[1] * RADIUS**2
    assert u[late, 5].mean() == pytest.approx(SPIN, rel=1e-4)
    assert values[late, 0, 0].mean() == pytest.approx(brake / k_torsion, rel=5e-3)
    assert values[late, 0, 1].mean() == pytest.approx(brake, rel=5e-3)


def torsional(spin: float = 0.0, torsional_damping: float = 0.0):
    return flanges("torsional_coupling", spin, torque_curve=CURVE, torsional_damping=torsional_damping,
                   stiffness=BEARING, damping=(0.0, 0.0, 0.0))


def curve_torque(phi: float) -> float:
    x, y = np.array(CURVE).T
    return float(np.interp(phi, x, y))


@pytest.mark.parametrize("angle, spin", [(0.0, 0.0), (2.2, SPIN)])
def test_torsional_coupling_loads_do_not_depend_on_the_spin_angle(angle: float, spin: float) -> None:
    twist, tilt, offset = 0.05, 2e-4, (3e-5, -2e-5, 1e-5)
    # b lags by the twist (a rotation about z), then its axis tilts about a's x axis
    relative = rot((tilt, 0.0, 0.0)) @ rot((0.0, 0.0, -twist))
    force, torque, values = loads_at(torsional(spin), angle, offset, relative, spin)
    assert values[0] == pytest.approx(twist, rel=1e-9)
    assert values[1] == pytest.approx(curve_torque(twist), rel=1e-9)
    np.testing.assert_allclose(torque, [-BEARING[2] * tilt, 0.0, curve_torque(twist)], rtol=1e-9,
                               atol=1e-9 * BEARING[2] * tilt)
    np.testing.assert_allclose(force, [-BEARING[0] * offset[0], -BEARING[0] * offset[1], -BEARING[1] * offset[2]],
                               rtol=1e-9)
    assert values[2] == pytest.approx(tilt, rel=1e-9)
    assert values[3] == pytest.approx(math.hypot(offset[0], offset[1]), rel=1e-9)


@pytest.mark.parametrize("angle, spin", [(0.0, 0.0), (2.2, SPIN)])
def test_torsional_damping_adds_c_t_times_the_twist_rate(angle: float, spin: float) -> None:
    """Torque on hub b is M(phi) + c_t phi' (phi the lead of hub a over hub b): hub b lags by the twist
    and falls further behind at phi', a Kelvin-Voigt spring-damper in parallel."""
    twist, lead_rate, c_t = 0.05, 4.0, 50.0  # rad, rad/s, N m s/rad
    sys = torsional(spin, torsional_damping=c_t)
    _, torque, values = loads_at(sys, angle, (0, 0, 0), (0, 0, -twist), spin, angular_velocity=(0, 0, -lead_rate))
    expected = curve_torque(twist) + c_t * lead_rate
    assert torque[2] == pytest.approx(expected, rel=1e-9)
    assert values[1] == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("brake", [300.0, 2400.0, 5200.0])
def test_static_twist_is_the_inverse_of_the_torque_curve(brake: float) -> None:
    bodies = [body("b", 10.0, inertia=diag(0.2, 0.2, 0.5))]
    markers = [marker("seat", "ground"), marker("b.flange", "b")]
    coupling = element("coupling", "torsional_coupling", "seat", "b.flange", torque_curve=CURVE, stiffness=BEARING)
    sys = system(bodies, markers, [coupling], [load("brake", "b.flange", (0, 0, 1), family="torque", offset=-brake)])
    a = assemble(sys)
    pos, quat, q, z, _ = static_equilibrium(a)
    work = a.new_work()
    evaluate(0.0, pos, quat, q, np.zeros(6), z, a.model, work, np.zeros(6), np.zeros(0))
    x, y = np.array(CURVE).T
    assert work.elem_values[0, 0] == pytest.approx(np.interp(brake, y, x), rel=5e-3)
    # the body turned backwards by the twist about z
    assert 2 * math.atan2(quat[0, 3], quat[0, 0]) == pytest.approx(-np.interp(brake, y, x), rel=5e-3)


def test_small_oscillation_at_a_preload_while_spinning() -> None:
    """Hub a at a constant 300 rad/s, hub b braked by T0 and started at the equilibrium twist with a
    small extra speed: it oscillates at sqrt(k_t / J), k_t the curve's slope at the twist M^-1(T0)."""
    brake, inertia, kick = 2200.0, 0.5, 0.2  # N m, kg m^2, rad/s
    x, y = np.array(CURVE).T
    phi0 = float(np.interp(brake, y, x))
    segment = np.searchsorted(x, phi0) - 1
    k_tangent = (y[segment + 1] - y[segment]) / (x[segment + 1] - x[segment])
    omega_n = math.sqrt(k_tangent / inertia)
    assert kick / omega_n < 0.3 * min(phi0 - x[segment], x[segment + 1] - phi0)  # stays on one segment
    bodies = [body("a", 10.0),
              body("b", 10.0, inertia=diag(0.2, 0.2, inertia), rotation=rot((0, 0, -phi0)),
                   angular_velocity=(0.0, 0.0, SPIN + kick))]
    markers = [marker("a.flange", "a"), marker("b.flange", "b")]
    coupling = element("coupling", "torsional_coupling", "a.flange", "b.flange", torque_curve=CURVE, stiffness=BEARING,
                       damping=(2e3, 2e3, 20.0))
    excitations = [drive("motor", "a.flange", "prescribed_rotation", axis=(0, 0, 1), speed=SPIN),
                   load("brake", "b.flange", (0, 0, 1), family="torque", offset=-brake)]
    t, _, values = simulate(system(bodies, markers, [coupling], excitations,
                                   solver=settings(t_end=0.3, step=5e-5, output_rate=20000.0)))
    twist = values[:, 0, 0] - phi0
    assert np.abs(twist).max() == pytest.approx(kick / omega_n, rel=0.05)
    # frequency from the zero crossings (linear interpolation between samples)
    sign = np.signbit(twist)
    idx = np.nonzero(sign[1:] != sign[:-1])[0]
    crossings = t[idx] - twist[idx] * (t[idx + 1] - t[idx]) / (twist[idx + 1] - twist[idx])
    period = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    assert 2 * math.pi / period == pytest.approx(omega_n, rel=1e-2)


# shear-thinning silicone coupling M = 40 s^0.8 N m (s in rad/s; engineering estimate)
SLIP = np.array([0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0])
VISCOUS = tuple((float(s), float(40.0 * s**0.8)) for s in SLIP)


def test_viscous_coupling_steady_slip_is_the_inverse_of_its_curve() -> None:
    speed, inertia = 100.0, 0.05
    for brake in (150.0, 12.0):  # on the curve, and in the linear region below 0.5 rad/s
        bodies = [body("a", 10.0),
                  body("b", 10.0, inertia=diag(0.02, 0.02, inertia), angular_velocity=(0.0, 0.0, speed))]
        markers = [marker("a.flange", "a"), marker("b.flange", "b")]
        coupling = element("coupling", "viscous_coupling", "a.flange", "b.flange", torque_curve=VISCOUS,
                           stiffness=BEARING, damping=(1e3, 1e3, 10.0))
        excitations = [drive("motor", "a.flange", "prescribed_rotation", axis=(0, 0, 1), speed=speed),
                       load("brake", "b.flange", (0, 0, 1), family="torque", offset=-brake)]
        t, u, values = simulate(system(bodies, markers, [coupling], excitations, solver=settings(t_end=0.6)))
        s, m = np.array(VISCOUS).T
        expected = np.interp(brake, m, s) if brake > m[1] else brake * s[1] / m[1]
        late = t > 0.5
        assert values[late, 0, 0].mean() == pytest.approx(expected, rel=5e-3)
        assert u[late, 5].mean() == pytest.approx(speed - expected, rel=1e-4)
        assert values[late, 0, 1].mean() == pytest.approx(brake, rel=5e-3)


def test_two_inertias_on_a_viscous_coupling_reach_a_common_speed() -> None:
    j1, j2, w1, w2 = 0.3, 0.1, 250.0, 150.0
    bodies = [body("a", 10.0, inertia=diag(0.1, 0.1, j1), angular_velocity=(0, 0, w1)),
              body("b", 10.0, inertia=diag(0.05, 0.05, j2), angular_velocity=(0, 0, w2))]
    markers = [marker("a.flange", "a"), marker("b.flange", "b")]
    coupling = element("coupling", "viscous_coupling", "a.flange", "b.flange", torque_curve=VISCOUS, stiffness=BEARING,
                       damping=(1e3, 1e3, 10.0))
    t, u, values = simulate(system(bodies, markers, [coupling], solver=settings(t_end=1.0)))
    momentum = j1 * u[:, 5] + j2 * u[:, 11]
    common = (j1 * w1 + j2 * w2) / (j1 + j2)
    np.testing.assert_allclose(momentum, j1 * w1 + j2 * w2, rtol=1e-6)
    assert u[-1, 5] == pytest.approx(common, rel=1e-4)
    assert u[-1, 11] == pytest.approx(common, rel=1e-4)
    slip = values[:, 0, 0]
    assert slip[0] == pytest.approx(w1 - w2)
    assert np.all(np.diff(slip) <= 1e-9)  # the slip only decreases


@pytest.mark.parametrize("family, props, message", [
    ("wedge_coupling", {"wedges": 7.5, "radius": 0.1, "stiffness": K_WEDGE}, "whole number"),
    ("torsional_coupling", {"torque_curve": ((-0.1, 10.0), (0.0, 0.0), (0.1, 10.0))}, "must not fall"),
    ("viscous_coupling", {"torque_curve": ((-1.0, -5.0), (0.0, 0.0), (1.0, 5.0))}, "must not be negative"),
    ("viscous_coupling", {"torque_curve": ((0.0, 0.0), (1.0, 5.0), (2.0, 4.0))}, "must not fall"),
])
def test_bad_coupling_properties_are_named(family: str, props: dict, message: str) -> None:
    with pytest.raises(KitError, match=f"element 'coupling': .*{message}"):
        assemble(flanges(family, **props))


SHAFT_KIT = {
    "components/coupling/component.yaml": """
        kind: component
        schema: 1
        default: wedge
        ports:
          a: {description: driving flange}
          b: {description: driven flange}
        parameters:
          wedges: {unit: "1", default: 8, description: number of rubber wedges (engineering estimate)}
        """,
    "components/coupling/wedge/implementation.yaml": """
        kind: implementation
        schema: 1
        elements:
          wedges:
            type: wedge_coupling
            from: port.a
            to: port.b
            parameters: {wedges: =wedges, radius: 120 mm, stiffness: [2 kN/mm, 1 kN/mm, 0.5 kN/mm]}
        """,
    "components/coupling/rubber/implementation.yaml": """
        kind: implementation
        schema: 1
        elements:
          rubber:
            type: torsional_coupling
            from: port.a
            to: port.b
            parameters:
              torque_curve: [[-0.1, -3000], [0, 0], [0.1, 3000]]
              torsional_damping: 5 N*m*s/rad
              stiffness: [50 kN/mm, 20 kN/mm, 200 kN*m/rad]
          unbalance:
            type: imbalance
            from: port.a
            to: port.b
            parameters: {balance_grade: 6.3 mm/s, rotor_mass: 100 kg, max_speed: 3000 rpm}
        """,
    "models/shafts.yaml": """
        kind: model
        schema: 1
        instances:
          m1: {component: mass}
          m2: {component: mass}
          c: {component: coupling}
        connections:
          c.a: m1.centre
          c.b: m2.centre
        """,
    "loadcases/still.yaml": """
        kind: loadcase
        schema: 1
        """,
    "scenarios/shafts.yaml": """
        kind: scenario
        schema: 1
        model: shafts
        loadcase: still
        solver: {t_end: 0.1 s}
        """,
}


def resolve_shafts(tmp_path: Path, impl=(), set_=()) -> System:
    """The test kit of tests/conftest.py with two masses joined by a coupling (SHAFT_KIT)."""
    kit, problems = read_kit(write_kit(tmp_path / "kit", {**BASE_KIT, **SHAFT_KIT}))
    assert not problems
    return resolve_scenario(kit, kit.scenarios["shafts"], impl, set_)


def test_couplings_from_kit_documents_in_si_units(tmp_path: Path) -> None:
    wedge = resolve_shafts(tmp_path).elements[0]
    assert (wedge.family, wedge.properties["wedges"], wedge.properties["radius"]) == ("wedge_coupling", 8.0, 0.12)
    assert wedge.properties["stiffness"] == pytest.approx((2e6, 1e6, 0.5e6))
    rubber, unbalance = resolve_shafts(tmp_path / "b", impl=("c=rubber",)).elements
    assert rubber.properties["stiffness"] == pytest.approx((5e7, 2e7, 2e5))
    assert unbalance.properties["balance_grade"] == pytest.approx(6.3e-3)
    assert unbalance.properties["max_speed"] == pytest.approx(100 * math.pi)
    assemble(resolve_shafts(tmp_path / "c", impl=("c=rubber",)))


def test_too_few_wedges_are_refused_where_they_are_set(tmp_path: Path) -> None:
    with pytest.raises(KitError,
                       match="wedge/implementation.yaml:8: element .c.wedges. property .wedges. = 2 must be at least 3"):
        resolve_shafts(tmp_path, set_=("c.wedges=2",))
