"""Static equilibrium (modelkit/solve/static.py) against closed forms, and the operating points
of the linear analyses that build on it (modelkit/linear/operating_point.py)."""

from __future__ import annotations

import numpy as np
import pytest

from dynamics_helpers import body, bushing, marker, spring_damper, system
from modelkit.mbs.assembly import assemble
from modelkit.solve.static import static_equilibrium


def test_gravity_free_equilibrium_converges_at_the_round_off_of_its_loads() -> None:
    # Body a hangs on a spring to ground (k1, free length L0 = its initial length, preload P in
    # tension: T = k1 (L - L0) + P); body b is joined to a by a bushing and nothing else. Without
    # gravity the equilibrium is T = 0: L = L0 - P / k1, and b follows a with the bushing unloaded
    # (Hooke's law of each element). 10 m from the origin with k = 1e9 N/m the residual of the
    # equilibrium is k eps |x| ~ 2e-6 N, far above a fixed 1e-10 N.
    k1, k2, preload, l0 = 1.0e9, 1.0e9, 1.0e6, 1.0
    s = system([body("a", 5.0, position=(10.0, 0, 0)), body("b", 2.0, position=(10.5, 0, 0))],
               [marker("anchor", "ground", (10.0 - l0, 0, 0)), marker("a.c", "a"), marker("a.joint", "a", (0.5, 0, 0)),
                marker("b.c", "b")],
               [spring_damper("spring", "anchor", "a.c", k1, free_length=l0, preload=preload),
                bushing("joint", "a.joint", "b.c", (k2,) * 3 + (1e6,) * 3)])
    pos, quat, _, _, iterations = static_equilibrium(assemble(s))
    shift = preload / k1  # 1 mm towards the anchor
    np.testing.assert_allclose(pos[0], [10.0 - shift, 0.0, 0.0], rtol=0, atol=1e-9 * shift)
    np.testing.assert_allclose(pos[1], [10.5 - shift, 0.0, 0.0], rtol=0, atol=1e-9 * shift)
    np.testing.assert_allclose(np.abs(quat[:, 0]), 1.0, atol=1e-12)
    assert iterations < 50


def test_speed_controlled_motor_reaches_the_asked_speed() -> None:
    # A rotor (polar inertia J) under a speed-controlled motor against a constant brake torque,
    # started at the loadcase's set point of 100 rad/s. A PI speed loop has no steady-state error
    # under a constant load, and its integral carries the load, K_i integral(e) = T_load (Astrom &
    # Murray, Feedback Systems, 2008, sec. 10.3), so at `speed=300 rad/s` the rotor must end at
    # 300 rad/s with the motor torque equal to the brake's, not back at the old set point.
    # J s^2 + K_p s + K_i = 0 with K_p = 20 N m s/rad, K_i = 200 N m/rad: omega_n = 10 rad/s,
    # zeta = 0.5, so 2 s of settling leave e^(-10) of the disturbance.
    from dynamics_helpers import diag, element, load, settings
    from modelkit.linear.operating_point import steady_state_point
    from modelkit.mbs.elements import traction_motor

    j, set_point, brake_torque, gain_i = 2.0, 100.0, 200.0, 200.0
    motor = {"machine": "pmsm", "pole_pairs": 4.0, "control": "speed", "max_torque": 1000.0, "max_power": 500e3,
             "target_speed": ((0.0, set_point), (1.0, set_point)), "speed_gain_p": 20.0, "speed_gain_i": gain_i}
    s = system([body("rotor", 50.0, inertia=diag(1.0, 1.0, j), angular_velocity=(0, 0, set_point))],
               [marker("rotor.airgap", "rotor"), marker("stator", "ground")],
               [element("motor", "traction_motor", "stator", "rotor.airgap", **motor)],
               [load("brake", "rotor.airgap", (0, 0, 1), family="torque", offset=-brake_torque)],
               solver=settings(step=5e-4))
    assembly, point = steady_state_point(s, 300.0, "rad/s", settle=2.0)
    assert point.u[5] == pytest.approx(300.0, rel=1e-4)
    integral = point.z[list(assembly.state_names()).index("motor.z3")]
    assert traction_motor.SPEED_INTEGRAL == 2
    assert gain_i * integral == pytest.approx(brake_torque, rel=1e-3)


def test_the_epowertrain_on_its_bench_reaches_the_asked_speed() -> None:
    # Seed 004's drive unit on the bench (scenario epowertrain_5000rpm, rigid housing for speed): the
    # speed-controlled PMSM holds 5000 rpm against the brake, every shaft started at its kinematic
    # speed. At `speed=3000 rpm` the motor's set point must follow (PI control: no steady-state
    # error, Astrom & Murray, Feedback Systems, sec. 10.3); kept at 5000 rpm, the 300 N m limit
    # against the brake's 150 N m would take the rotor past 4000 rpm within the 0.1 s of settling.
    import math
    from dataclasses import replace
    from pathlib import Path

    from modelkit.kit.folder import read_kit
    from modelkit.kit.resolve import resolve_scenario
    from modelkit.linear.operating_point import operating_point

    kit, problems = read_kit(Path(__file__).resolve().parents[1])
    assert not problems
    s = resolve_scenario(kit, kit.scenarios["epowertrain_5000rpm"], ["housing=rigid"], [])
    asked = 3000.0 * math.pi / 30.0  # rad/s
    s = replace(s, analysis=replace(s.analysis, at="speed", at_value=asked, at_unit="rad/s", settle=0.1))
    assembly, point = operating_point(s)
    rotor, housing = assembly.body_paths.index("motor.rotor"), assembly.body_paths.index("housing.housing")
    # the rotor's z axis is the motor axis (body-frame angular velocity); the housing turns about global y
    relative = point.u[6 * rotor + 5] - point.u[6 * housing + 4]
    assert relative == pytest.approx(asked, rel=2e-3)
    assert point.label == "speed=3000 rpm"


def test_the_loaded_standstill_of_seed_004_is_a_static_equilibrium() -> None:
    # scenarios/epowertrain_modal.yaml, `at: static`: the e-powertrain on the bench under 150 N m and
    # the brake's 150 N m x 55/22 x 97/28 at their full value (no switch-on ramp), the motor at its
    # mean torque (its 1 % + 0.5 % torque ripple is dynamic excitation: at the standstill angle it
    # would add 2.25 N m that the brake does not balance). Checks from the free-body diagram of the
    # whole bench (Newton's laws): the mounts and the side shaft carry the weight of the free bodies,
    # the air-gap torque is the motor torque and the output wheel carries it times the ratio.
    from pathlib import Path

    from modelkit.kit.folder import read_kit
    from modelkit.kit.resolve import resolve_scenario
    from modelkit.linear.operating_point import operating_point
    from modelkit.mbs.forces import evaluate

    kit, problems = read_kit(Path(__file__).resolve().parents[1])
    assert not problems
    s = resolve_scenario(kit, kit.scenarios["epowertrain_modal"], [], [])
    assert s.analysis.at == "static"
    assembly, point = operating_point(s)
    work = assembly.new_work()
    gen, zdot = np.zeros(assembly.u0.size), np.zeros(assembly.n_states)
    evaluate(point.t, point.pos, point.quat, point.q, point.u, point.z, assembly.model, work, gen, zdot)
    loads = float(np.sqrt(np.sum(work.elem_force ** 2) + np.sum(work.elem_torque ** 2)))
    assert np.linalg.norm(np.concatenate([gen, zdot])) <= 1e-10 * loads  # the converged residual
    row = {p: k for k, p in enumerate(assembly.element_paths)}
    masses = assembly.model.mass.copy()
    for f, b in enumerate(assembly.flexible.body):
        masses[b] = assembly.flexible.mass[f]
    weight = float(masses.sum()) * 9.80665
    to_ground = ["mount_motor.bushing", "mount_gearbox.bushing", "mount_lower.bushing", "side_shaft.bushing"]
    # elem_force is the load on the element's `to` marker: the bench brackets and the dynamometer
    # flange take the weight downwards
    assert sum(work.elem_force[row[p], 2] for p in to_ground) == pytest.approx(-weight, rel=1e-6)
    assert work.elem_values[row["motor.airgap"], 0] == pytest.approx(150.0, rel=1e-12)
    # the side shaft takes only a parasitic remainder, 0.04 % of the brake torque (0.13 % while the
    # gear meshes' line of action ignored the loaded centre distances, 40 um longer); the ripple at
    # the standstill angle would be 1.5 %
    brake = 150.0 * 55 / 22 * 97 / 28
    assert abs(work.elem_torque[row["side_shaft.bushing"], 1]) < 1e-3 * brake
