"""The bundled drive unit on its test bench (models/drive_unit_rig.yaml, loadcases/runup_sweep.yaml,
scenarios/drive_unit_runup.yaml): motor, two helical stages, six rolling bearings, the housing on
three mounts.

At a held speed under load the gear meshes excite the housing at their mesh frequencies
f_z = z n / 60 (seed 000, 5.1; Niemann & Winter, Maschinenelemente II, 2nd ed., 1989, ch. 21: the
tooth-mesh frequency and its harmonics dominate gearbox structure-borne sound), which is what the
run-up's order analysis reads; the stage ratios follow from the teeth counts alone.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.solve.time_integration import integrator
from test_bearings import exact_hertz

KIT = Path(__file__).resolve().parents[1]
MOTOR_RPM = 2000.0
Z1, Z2, Z3, Z4 = 25, 62, 23, 56  # teeth of models/drive_unit.yaml (stage 1 pinion/wheel, stage 2 pinion/wheel)
HOLD = [  # torque on in 0.1 s, output shaft to MOTOR_RPM / i in 0.3 s, held from 0.4 s; no ripple
    "ramp_time=0.1 s", "runup_time=0.3 s", "blend_time=0.1 s", "ripple=0 N*m",
    f"output_speed={MOTOR_RPM * Z1 * Z3 / (Z2 * Z4)} rpm",
]


def _bench(impl: list[str], t_end: float):
    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["drive_unit_runup"], impl, HOLD)
    system = replace(system, solver=replace(system.solver, t_end=t_end))
    assembly = assemble(system)
    chunks = list(integrator(assembly, system.solver).chunks(t_end))
    return assembly, {k: np.concatenate([getattr(c, k) for c in chunks]) for k in ("time", "u", "w", "values")}


@pytest.fixture(scope="module")
def held_run():
    return _bench([], 0.7)


def _spectrum(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x = x - x.mean()
    w = np.hanning(x.size)
    return np.fft.rfftfreq(x.size, t[1] - t[0]), 2 * np.abs(np.fft.rfft(x * w)) / w.sum()


def test_speeds_follow_the_teeth_counts(held_run) -> None:
    assembly, r = held_run
    index = {p: i for i, p in enumerate(assembly.body_paths)}
    late = r["time"] > 0.5
    spin = {name: r["u"][late, 6 * index[f"unit.{name}"] + 5].mean()
            for name in ("motor.rotor", "pinion_shaft.shaft", "wheel_shaft.shaft")}
    motor = MOTOR_RPM * 2 * np.pi / 60
    assert spin["motor.rotor"] == pytest.approx(motor, rel=2e-3)
    assert -spin["pinion_shaft.shaft"] == pytest.approx(motor * Z1 / Z2, rel=2e-3)  # external mesh: opposite sense
    assert spin["wheel_shaft.shaft"] == pytest.approx(motor * Z1 * Z3 / (Z2 * Z4), rel=2e-3)


def test_housing_acceleration_shows_both_mesh_frequencies(held_run) -> None:
    assembly, r = held_run
    housing = assembly.body_paths.index("unit.housing.housing")
    late = r["time"] > 0.45
    f, a = _spectrum(r["time"][late], r["w"][late, 6 * housing + 2])  # vertical, m/s^2
    band = (f > 50) & (f < 3000)
    floor = np.median(a[band])
    n = MOTOR_RPM / 60
    for f_mesh in (Z1 * n, Z3 * n * Z1 / Z2):
        near = np.abs(f - f_mesh) <= 1.5 * (f[1] - f[0])
        assert a[near].max() > 30 * floor, (f_mesh, a[near].max(), floor)


def test_housing_acceleration_shows_the_motor_orders(held_run) -> None:
    """The motor's torque ripple of the 6th and 12th electrical order (components/traction_motor) at
    6 f1 and 12 f1, f1 = p n / (1 - s) the electrical frequency the motor element reports
    (asynchronous machine: n = (1 - s) f1 / p, Fischer, Elektrische Maschinen, Asynchronmaschine)."""
    assembly, r = held_run
    housing = assembly.body_paths.index("unit.housing.housing")
    motor = assembly.element_paths.index("unit.motor.airgap")
    late = r["time"] > 0.45
    f1 = r["values"][late, motor, 2].mean()
    slip = r["values"][late, motor, 3].mean()
    assert f1 == pytest.approx(2 * MOTOR_RPM / 60 / (1 - slip), rel=1e-3) and 0.005 < slip < 0.012
    # the air-gap torque carries the tabulated ripple: 1 % and 0.5 % of the mean torque
    t, torque = r["time"][late], r["values"][late, motor, 0]
    for order, share in ((6, 0.01), (12, 0.005)):
        w = 2 * np.pi * order * f1
        basis = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
        mean, c, s_ = np.linalg.lstsq(basis, torque, rcond=None)[0]
        assert np.hypot(c, s_) == pytest.approx(share * mean, rel=0.05), order
    # and the 6th order is a clear line in the housing's vertical acceleration
    f, a = _spectrum(t, r["w"][late, 6 * housing + 2])
    floor = np.median(a[(f > 50) & (f < 3000)])
    near = np.abs(f - 6 * f1) <= 1.5 * (f[1] - f[0])
    assert a[near].max() > 10 * floor, (a[near].max(), floor)


def test_mesh_reports_load_and_stiffness(held_run) -> None:
    """Stage 1 under the motor's characteristic at 2000 rpm, above the corner speed
    P / T_max = 500 kW / 3.2 kN m (1492 rpm): T = P / omega. The transverse force on the pinion's
    base circle is T / r_b1 (r_b1 from ISO 21771: d = z m_n / cos(beta), tan(alpha_t) =
    tan(alpha_n) / cos(beta), r_b = d cos(alpha_t) / 2), the normal force along the helix
    F_bt / cos(beta_b). The stiffness over the mesh cycles averages to c_gamma_alpha b of
    ISO 6336-1:2019, clause 9 (method B; x = 0, h_fP = 1.25 m_n, solid steel blanks), by hand
    1.2997e9 N/m: z_n = z / (cos^2(beta_b) cos(beta)) = 29.67, 73.58; q' = C1 + C2 / z_n1 +
    C3 / z_n2 (C1..C3 of the standard's table for x = 0), c'_th = 1 / q' = 17.86 N/(mm um);
    c' = c'_th C_M C_R C_B cos(beta), C_M = 0.8, C_R = 1, C_B = [1 + 0.5 (1.2 - h_fP / m_n)]
    [1 - 0.02 (20 - alpha_n / deg)] = 0.975; c_gamma_alpha = c' (0.75 eps_alpha + 0.25) with
    eps_alpha = g_alpha / p_bt = 1.557 (ISO 21771: r_a = r + m_n, g_alpha = sum
    sqrt(r_a^2 - r_b^2) - a sin(alpha_t), p_bt = pi m_t cos(alpha_t))."""
    assembly, r = held_run
    e = assembly.element_paths.index("unit.gear_1.mesh")
    motor = assembly.element_paths.index("unit.motor.airgap")
    late = r["time"] > 0.45
    torque = 500e3 / (MOTOR_RPM * 2 * np.pi / 60)
    assert r["values"][late, motor, 0].mean() == pytest.approx(torque, rel=2e-3)  # the air-gap torque reported
    beta, alpha_n, m_n = np.radians(20.0), np.radians(20.0), 4e-3
    alpha_t = np.arctan(np.tan(alpha_n) / np.cos(beta))
    r_b = Z1 * m_n / np.cos(beta) * np.cos(alpha_t) / 2
    beta_b = np.arcsin(np.sin(beta) * np.cos(alpha_n))
    normal = torque / r_b / np.cos(beta_b)
    assert r["values"][late, e, 3].mean() == pytest.approx(normal, rel=0.03)
    z_n = np.array([Z1, Z2]) / (np.cos(beta_b) ** 2 * np.cos(beta))
    c_th = 1 / (0.04723 + 0.15551 / z_n[0] + 0.25791 / z_n[1])  # N/(mm um)
    c_single = c_th * 0.8 * 1.0 * (1 + 0.5 * (1.2 - 1.25)) * np.cos(beta)  # C_M, C_R, C_B at alpha_n = 20 deg
    r_ref = np.array([Z1, Z2]) * m_n / np.cos(beta) / 2
    path = np.sqrt((r_ref + m_n) ** 2 - (r_ref * np.cos(alpha_t)) ** 2).sum() - r_ref.sum() * np.sin(alpha_t)
    eps_alpha = path / (np.pi * m_n / np.cos(beta) * np.cos(alpha_t))
    c_gamma_b = c_single * (0.75 * eps_alpha + 0.25) * 1e9 * 70e-3  # N/m: 1 N/(mm um) = 1e9 N/m^2, b = 70 mm
    k = r["values"][late, e, 0]
    assert k.mean() == pytest.approx(c_gamma_b, rel=0.01)
    assert k.std() > 0.01 * k.mean()  # varying over the mesh cycle


def test_helical_stage_swaps_to_spur_in_the_same_housing() -> None:
    """The spur implementation takes the helical pair's transverse module, so the swap keeps the
    centre distance (it would otherwise be refused) and loses the overlap ratio."""
    assembly, r = _bench(["unit.gear_1=spur"], 0.05)
    assert r["time"][-1] == pytest.approx(0.05, abs=2e-4)


def test_operating_channels_of_the_loadcase(tmp_path: Path) -> None:
    """/operating of the run-up: the motor speed is the rotor's spin relative to the stator, the
    mesh frequencies are order x speed / 2 pi of their pinion's (wheel's) shaft (f_z = z n / 60)."""
    from modelkit.results import open as open_result
    from modelkit.results.writer import ResultWriter

    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["drive_unit_runup"], [], HOLD)
    system = replace(system, solver=replace(system.solver, t_end=0.3))
    assembly = assemble(system)
    writer = ResultWriter(tmp_path / "bench.h5", assembly, {})
    for chunk in integrator(assembly, system.solver).chunks(0.3):
        writer.append(chunk)
    writer.finish("complete")
    with open_result(tmp_path / "bench.h5") as r:
        motor = r["operating/motor_speed"]
        rotor = r["bodies/unit.motor.rotor/angular_velocity"].data[:, 2]
        stator = r["bodies/unit.housing.housing/angular_velocity"].data[:, 1]  # housing y = rotor axis
        assert motor.unit == "rad/s" and r["operating/mesh_1"].unit == "Hz"
        np.testing.assert_allclose(motor.data, rotor - stator, atol=1e-3 * np.abs(rotor).max())
        np.testing.assert_allclose(r["operating/mesh_1"].data, 25 * motor.data / (2 * np.pi), rtol=1e-12)
        output = r["operating/output_speed"].data
        np.testing.assert_allclose(r["operating/mesh_2"].data, 56 * output / (2 * np.pi), rtol=1e-12)
        # the dynamometer's profile in its linear part: v = a (t - ramp - blend / 2), a = v_end / (runup - blend)
        v_end = MOTOR_RPM * Z1 * Z3 / (Z2 * Z4) * 2 * np.pi / 60
        from modelkit.post.orders import Order, orders_from_result

        assert orders_from_result(r) == {"mesh_1": Order("mesh_1", 25.0, "motor_speed"),
                                         "mesh_2": Order("mesh_2", 56.0, "output_speed"),
                                         "motor_6": Order("motor_6", 6.0, "electrical_speed"),
                                         "motor_12": Order("motor_12", 12.0, "electrical_speed")}
        # the electrical orders follow f1 = p n / (1 - s) (seed 000, 5.1), with the slip the motor reports
        p = r.parameters()["unit.motor.pole_pairs"][0]
        slip = r["forces/unit.motor.airgap/slip"].data
        electrical = r["operating/electrical_speed"]
        assert electrical.unit == "rad/s"
        late = r.time > 0.2  # the torque is on: the rotor turns and slips
        np.testing.assert_allclose(electrical.data[late], p * motor.data[late] / (1 - slip[late]), rtol=1e-3)
        np.testing.assert_allclose(r["operating/motor_6"].data, 6 * electrical.data / (2 * np.pi), rtol=1e-12)
        t = r.time[-1]
        assert output[-1] == pytest.approx(v_end / (0.3 - 0.1) * (t - 0.1 - 0.05), rel=1e-9)


def _ring_displacement(assembly, system, path: str, pos: np.ndarray, quat: np.ndarray):
    """(d, theta) of the shaft marker of bearing `path` against its seat marker, in the seat frame:
    d = A_o^T (x_shaft - x_seat), theta = (-n_y, n_x, 0) the small tilt of the shaft axis n."""
    from modelkit.mbs.rotations import quat_to_matrix

    element = next(e for e in system.elements if e.path == path)
    markers = assembly.model.markers

    def pose(marker: str):
        m = assembly.marker_paths.index(marker)
        b, rot = int(markers.body[m]), np.zeros((3, 3))
        quat_to_matrix(quat[b], rot)
        return pos[b] + rot @ markers.position[m], rot @ markers.rotation[m]

    (x_shaft, a_shaft), (x_seat, a_seat) = pose(element.marker_from), pose(element.marker_to)
    axis = a_seat.T @ a_shaft[:, 2]
    return a_seat.T @ (x_shaft - x_seat), np.array([-axis[1], axis[0], 0.0])


def _rigid_ring_kxx(swap: str, d: np.ndarray, theta: np.ndarray, cage: float) -> float:
    """K_xx = sum over the loaded contacts of dQ/d delta (n . e_x)^2, rings rigid (Harris & Kotzalas,
    Rolling Bearing Analysis, 5th ed., ch. 7), at the ring displacement (d, theta) and cage angle.
    The SKF 32044 X envelope 220 x 340 x 76 mm, radial clearance P_d = 20 um (components/bearing);
    the rolling elements from the implementations' envelope rules: ball D = 0.3175 (340 - 220) mm =
    38.1 mm, Z = round(0.55 pi d_m / D) = 13 on d_m = 280 mm, conformities 0.52 / 0.53, Hertz point
    contact Q = K_n delta^1.5 (ch. 6: inner and outer contact in series, exact elliptic integrals);
    tapered roller 26 of 28.2 x 53.2 mm at 16 deg, 20 slices each of Palmgren's line contact
    delta = 3.84e-5 Q^0.9 / l^0.8 (mm, N) per raceway, so a roller has Q = 2^(-10/9) 8.06e4
    l^(8/9) delta^(10/9) (N, mm). The ball term Q / |s| of the turning contact normal (below 1 %
    here) is left out."""
    dm, pd, kxx = 0.280, 20e-6, 0.0
    if swap == "ball":
        ball, balls, fi, fo = 38.1e-3, 13, 0.52, 0.53
        gamma, e_eff = ball / dm, 2.08e11 / (1 - 0.3 ** 2)
        k_i = exact_hertz(1 / (2 / ball + 2 * gamma / (ball * (1 - gamma))), 1 / (2 / ball - 1 / (fi * ball)), e_eff)[3]
        k_o = exact_hertz(1 / (2 / ball - 2 * gamma / (ball * (1 + gamma))), 1 / (2 / ball - 1 / (fo * ball)), e_eff)[3]
        k_n = ((1 / k_i) ** (2 / 3) + (1 / k_o) ** (2 / 3)) ** -1.5
        groove = (fi + fo - 1) * ball  # A, the distance of the groove curvature centres
        for psi in cage + 2 * np.pi * np.arange(balls) / balls:
            e_r = np.array([np.cos(psi), np.sin(psi), 0.0])
            u = d + np.cross(theta, (dm / 2 + (fi - 0.5) * ball) * e_r)  # the inner groove centre
            s_r, s_a = groove - pd / 2 + u @ e_r, u[2]
            delta = np.hypot(s_r, s_a) - groove
            if delta > 0:
                kxx += 1.5 * k_n * delta ** 0.5 * (s_r / np.hypot(s_r, s_a) * e_r[0]) ** 2
        return kxx
    roller, length, rollers, alpha, slices = 28.2e-3, 53.2e-3, 26, np.radians(16.0), 20
    k_n = 2 ** (-10 / 9) * 8.06e4 * (length * 1e3) ** (8 / 9) * 1e3 ** (10 / 9)  # N/m^(10/9)
    for psi in cage + 2 * np.pi * np.arange(rollers) / rollers:
        e_r, e_z = np.array([np.cos(psi), np.sin(psi), 0.0]), np.array([0.0, 0.0, 1.0])
        n = np.cos(alpha) * e_r + np.sin(alpha) * e_z
        along = np.cos(alpha) * e_z - np.sin(alpha) * e_r  # the inner contact line
        for t in (np.arange(slices) + 0.5) / slices * length - length / 2:
            point = (dm - roller * np.cos(alpha)) / 2 * e_r - roller / 2 * np.sin(alpha) * e_z + t * along
            delta = n @ (d + np.cross(theta, point)) - pd / 2 * np.cos(alpha)
            if delta > 0:
                kxx += 10 / 9 * k_n / slices * delta ** (1 / 9) * n[0] ** 2
    return kxx


@pytest.mark.parametrize("swap", ["ball", "tapered_roller"])
def test_bearing_swap_changes_the_operating_stiffness(swap: str) -> None:
    """All six bearings of the unit swapped to one type, the same held operating point: the
    linearised radial stiffness K_xx of the hollow-shaft bearing A (SKF 32044 X envelope) equals
    the rigid-ring sum of its contacts' load-deflection laws at the ring displacement of the run
    (`_rigid_ring_kxx`) within 3 %. At this operating point (the helical stages also push the
    hollow shaft axially) K_xx is 5.95e8 N/m with balls and 9.80e9 N/m with tapered rollers: the
    line contacts are many times stiffer (Harris & Kotzalas, ch. 7)."""
    from modelkit.mbs.bearing_stiffness import bearing_stiffness
    from modelkit.solve.time_integration import integrator as make

    kit, problems = read_kit(KIT)
    system = resolve_scenario(kit, kit.scenarios["drive_unit_runup"], [f"unit.bearing_*={swap}"], HOLD)
    system = replace(system, solver=replace(system.solver, t_end=0.5))
    assembly = assemble(system)
    last = list(make(assembly, system.solver).chunks(0.5))[-1]
    k = bearing_stiffness(assembly, float(last.time[-1]), last.pos[-1], last.quat[-1], last.q[-1], last.u[-1],
                          last.z[-1])
    assert sorted(k) == sorted(f"unit.bearing_{n}.bearing" for n in
                               ("motor_nde", "motor_de", "pinion_a", "pinion_b", "wheel_a", "wheel_b"))
    path = "unit.bearing_wheel_a.bearing"
    d, theta = _ring_displacement(assembly, system, path, last.pos[-1], last.quat[-1])
    cage = last.z[-1][assembly.state_elements.index(assembly.element_paths.index(path))]
    assert k[path][0, 0] == pytest.approx(_rigid_ring_kxx(swap, d, theta, cage), rel=0.03)


def test_static_equilibrium_settles_the_rotors_on_their_bearings() -> None:
    """Static equilibrium of the bench at rest: every rotor starts centred in its bearings' radial
    clearance and the gears in their backlash, so nothing holds them at first (the singular
    directions that made plain Newton jump by 145 rad). Under gravity the motor rotor, held by its
    two ball bearings alone, must fall through the clearance onto its balls: by more than half the
    radial clearance (the play either way of centre); no journal moves by more than the clearance
    plus a Hertzian deflection of a few micrometres (ball and roller contacts under about 1.5 kN,
    Harris & Kotzalas, Rolling Bearing Analysis, 5th ed., ch. 6: 1-5 um). The gear shafts may also
    rest on the teeth of their mating gears."""
    from modelkit.mbs.rotations import quat_to_matrix
    from modelkit.solve.static import static_equilibrium

    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["quickstart"])
    assembly = assemble(system)
    pos, quat, _, _, iterations = static_equilibrium(assembly)
    assert iterations > 0
    markers, rot = assembly.model.markers, np.zeros((3, 3))
    down = np.asarray(system.gravity) / np.linalg.norm(system.gravity)

    def marker_drop(path: str) -> float:
        m = assembly.marker_paths.index(path)
        b = int(markers.body[m])
        quat_to_matrix(quat[b], rot)
        before = np.zeros((3, 3))
        quat_to_matrix(assembly.quat0[b], before)
        moved = pos[b] + rot @ markers.position[m] - (assembly.pos0[b] + before @ markers.position[m])
        return float(moved @ down)

    housing = assembly.body_paths.index("unit.housing.housing")
    assert (pos[housing] - assembly.pos0[housing]) @ down > 0.0  # the housing sinks on its mounts
    bearings = [e for e in system.elements if e.family in ("ball_bearing", "roller_bearing")]
    assert len(bearings) == 6
    for e in bearings:
        c = e.properties["radial_clearance"]
        drop = marker_drop(e.marker_from) - marker_drop(e.marker_to)  # journal relative to its seat
        assert abs(drop) < c + 10e-6, (e.path, drop, c)  # never through its rolling elements
        if e.marker_from.startswith("unit.motor."):  # the motor rotor hangs in its ball bearings alone
            assert 0.5 * c < drop, (e.path, drop, c)
