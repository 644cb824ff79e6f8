"""Bodies with prescribed motion: kinematics of a driven body, and a free body dragged along."""

from __future__ import annotations

import math

import numpy as np

from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import Body, Element, Excitation, Marker, Sensor, SolverSettings, System
from modelkit.results.outputs import OutputPlan, sensor_channels
from modelkit.solve.time_integration import integrator

I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
J = ((0.02, 0.0, 0.0), (0.0, 0.02, 0.0), (0.0, 0.0, 0.04))
RADIUS = 0.2  # m, sensor radius on the driven disc
SPEED = 2 * math.pi * 50  # rad/s (3000 rpm)
RAMP = 0.1  # s
K_TWIST, C_TWIST = 2000.0, 2.0  # N m/rad, N m s/rad: the coupling's torsional stiffness and damping


def _system(second_disc: bool) -> System:
    bodies = [Body("drive", 5.0, J, (0, 0, 0), (0, 0, 0), I3)]
    markers = [Marker("drive.axis", "drive", (0, 0, 0), I3), Marker("drive.rim", "drive", (RADIUS, 0, 0), I3)]
    elements = []
    if second_disc:
        bodies.append(Body("disc", 5.0, J, (0, 0, 0), (0, 0, 0), I3))
        markers.append(Marker("disc.axis", "disc", (0, 0, 0), I3))
        # a torsionally soft but otherwise stiff coupling
        elements.append(Element("coupling", "bushing", "drive.axis", "disc.axis",
                                {"stiffness": (1e8, 1e8, 1e8, 1e6, 1e6, K_TWIST),
                                 "damping": (1e3, 1e3, 1e3, 10.0, 10.0, C_TWIST),
                                 "preload": (0.0,) * 6, "dynamic_factor": 1.0, "frame": "from"}))
    excitation = Excitation("motor", "prescribed_rotation", "drive.axis", None,
                            {"axis": (0.0, 0.0, 1.0), "speed": SPEED, "ramp_time": RAMP})
    settings = SolverSettings("gen-alpha", 0.3, 1e-4, 5000.0, 1e-6, 1e-9, 0.9, "rest")
    return System("s", "m", "l", (), tuple(bodies), tuple(markers), tuple(elements), (excitation,),
                  (Sensor("rim", "drive.rim", "global", ("position", "velocity", "acceleration")),), (0, 0, 0),
                  settings, ("*",), ("*",), ())


def test_driven_body_follows_its_speed_profile() -> None:
    system = _system(second_disc=False)
    assert system.dof.total == 0
    assembly = assemble(system)
    chunks = list(integrator(assembly, system.solver).chunks(system.solver.t_end))
    plan = OutputPlan.of(assembly).sensors[0]
    t = np.concatenate([c.time for c in chunks])
    x = np.concatenate([sensor_channels(plan, c)["position"] for c in chunks])
    v = np.concatenate([sensor_channels(plan, c)["velocity"] for c in chunks])
    a = np.concatenate([sensor_channels(plan, c)["acceleration"] for c in chunks])
    # angle of a linear ramp to SPEED in RAMP, then constant speed: phi = w t^2 / (2 T), then
    # w T / 2 + w (t - T) (closed form of the integral)
    phi = np.where(t < RAMP, SPEED * t**2 / (2 * RAMP), SPEED * RAMP / 2 + SPEED * (t - RAMP))
    np.testing.assert_allclose(x[:, 0], RADIUS * np.cos(phi), atol=1e-9)
    np.testing.assert_allclose(x[:, 1], RADIUS * np.sin(phi), atol=1e-9)
    late = t > RAMP + 0.01
    np.testing.assert_allclose(np.linalg.norm(v[late], axis=1), SPEED * RADIUS, rtol=1e-9)
    # centripetal acceleration w^2 r at constant speed; during the ramp also the tangential w' r
    np.testing.assert_allclose(np.linalg.norm(a[late], axis=1), SPEED**2 * RADIUS, rtol=1e-9)
    ramp = (t > 0.01) & (t < RAMP - 0.01)
    w = SPEED * t[ramp] / RAMP
    np.testing.assert_allclose(np.linalg.norm(a[ramp], axis=1), RADIUS * np.hypot(w**2, SPEED / RAMP), rtol=1e-9)


def test_free_disc_is_dragged_through_a_coupling() -> None:
    system = _system(second_disc=True)
    assert system.dof.total == 6
    assembly = assemble(system)
    chunks = list(integrator(assembly, system.solver).chunks(system.solver.t_end))
    t = np.concatenate([c.time for c in chunks])
    quat = np.concatenate([c.quat[:, 0] for c in chunks])  # the disc, (w, x, y, z)
    drive = np.where(t < RAMP, SPEED * t**2 / (2 * RAMP), SPEED * RAMP / 2 + SPEED * (t - RAMP))
    twist = np.angle(np.exp(1j * (2 * np.arctan2(quat[:, 3], quat[:, 0]) - drive)))  # disc minus drive
    # Torsional oscillator J theta'' + c theta' + k theta = -J alpha(t), alpha = SPEED / RAMP during the
    # ramp and 0 after it, at rest at t = 0: theta = -(J alpha / k) (s(t) - s(t - RAMP)) with the unit
    # step response s(t) = 1 - exp(-zeta w_n t) (cos w_d t + zeta w_n / w_d sin w_d t), w_n = sqrt(k / J),
    # zeta = c / (2 sqrt(k J)), w_d = w_n sqrt(1 - zeta^2) (step response of the damped oscillator,
    # e.g. Thomson, Theory of Vibration with Applications): a quasi-steady twist J alpha / k = 0.0628 rad
    # during the ramp, then a ring-down at f_d = 35.37 Hz (f_n = 35.59 Hz) with zeta = 0.112.
    j = J[2][2]
    w_n = math.sqrt(K_TWIST / j)
    zeta = C_TWIST / (2 * math.sqrt(K_TWIST * j))
    w_d = w_n * math.sqrt(1 - zeta**2)

    def step(time: np.ndarray) -> np.ndarray:
        time = np.maximum(time, 0.0)
        return 1 - np.exp(-zeta * w_n * time) * (np.cos(w_d * time) + zeta * w_n / w_d * np.sin(w_d * time))

    quasi_steady = j * SPEED / RAMP / K_TWIST
    expected = -quasi_steady * (step(t) - step(t - RAMP))
    # 0.1 % off in f_n or 1 % off in zeta moves the twist by about 5e-3 J alpha / k (measured: 2e-4)
    np.testing.assert_allclose(twist, expected, rtol=0, atol=1e-3 * quasi_steady)
