"""The bundled acceleration ride (models/emu.yaml, loadcases/accel_ride_80kmh.yaml, scenarios/accel_ride.yaml):
the motor car with its motor bogie (two drive units on two wheelsets), trailer bogie and car body on
the rails, the rest of the train as a lumped mass with its running resistance.

Numbers from outside the code:
- statics: the rails carry the weight of everything that stands on the wheels, g_n times the sum of
  the body masses except the lumped train mass (which runs on its own frictionless guide); over a
  window the mean of sum m_i a_z,i vanishes, so the mean wheel loads sum to that weight;
- Newton for the train with its rotating parts referred to the rim ("rotating mass factor" of train
  dynamics, e.g. Wende, Fahrdynamik des Schienenverkehrs (2003), ch. 2; tests/test_traction_drive.py):
  m_eff dv/dt = sum_k i T_k / r - F_res(v), m_eff = sum m + sum J_spin (omega_spin / v)^2 with, for
  rolling wheels (omega_w = v / r), the wheelsets J_w / r^2, the rotors J_m i^2 / r^2, the
  intermediate shafts J_p (z_4 / z_3)^2 / r^2 and the hollow shafts J_h / r^2 (ideal gear ratios from
  the teeth counts 25/62 x 23/56 of models/drive_unit.yaml);
- Davis A + B v + C v^2 for the resistance (the train_mass component's coefficients).
The train is simulated exactly as `modelkit run scenarios/accel_ride.yaml --t-end ...` runs it.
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

KIT = Path(__file__).resolve().parents[1]
G_N = 9.80665  # m/s^2, ISO 80000-3
R0 = 0.46  # m, rolling radius (components/wheelset)
Z1, Z2, Z3, Z4 = 25, 62, 23, 56  # teeth of models/drive_unit.yaml
RATIO = Z2 * Z4 / (Z1 * Z3)  # 6.038
TORQUE = 0  # traction_motor value: air-gap torque
NORMAL = 0  # wheel_rail value: normal force
RESISTANCE = 0  # running_resistance value


def _ride(t_end: float, settings: list[str] | None = None):
    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["accel_ride"], [], settings or [])
    system = replace(system, solver=replace(system.solver, t_end=t_end))
    assembly = assemble(system)
    chunks = list(integrator(assembly, system.solver).chunks(t_end))
    return assembly, {k: np.concatenate([getattr(c, k) for c in chunks]) for k in ("time", "u", "values")}


def _elements(assembly, family: str) -> list[int]:
    return [k for k, f in enumerate(assembly.element_families) if f == family]


def test_kit_resolves_and_the_wheels_carry_the_car() -> None:
    """A short run with the motors holding zero speed: the mean wheel loads over the last 0.2 s sum to
    the car's weight within 1 %."""
    assembly, r = _ride(0.4, ["target_speed=0 km/h"])
    paths = assembly.body_paths
    assert len(paths) == 24 and "train_mass.mass" in paths
    contacts = _elements(assembly, "wheel_rail")
    assert len(contacts) == 8  # four wheelsets
    masses = np.asarray(assembly.model.mass)
    on_wheels = sum(m for p, m in zip(paths, masses) if not p.startswith("train_mass."))
    # 36 t body + motor bogie 9.05 t + trailer bogie 4.78 t
    assert on_wheels == pytest.approx(36000 + 9048 + 4780, rel=1e-3)
    late = r["time"] > 0.2
    total = r["values"][late][:, contacts, NORMAL].sum(axis=1).mean()
    assert total == pytest.approx(on_wheels * G_N, rel=1e-2)
    # and each bogie carries half the body plus itself (the preloaded springs start it level)
    motor = [k for k in contacts if assembly.element_paths[k].startswith("car.motor_bogie.")]
    share = r["values"][late][:, motor, NORMAL].sum(axis=1).mean()
    assert share == pytest.approx((18000 + 9048) * G_N, rel=2e-2)


def _effective_mass(assembly) -> float:
    """sum m + the spinning parts referred to the rim (module docstring), from the resolved bodies."""
    paths = assembly.body_paths
    masses = np.asarray(assembly.model.mass)
    polar = {p: float(np.asarray(j)[2, 2]) if "wheelset" not in p else float(np.asarray(j)[1, 1])
             for p, j in zip(paths, assembly.model.inertia)}
    factor = {".motor.rotor": RATIO ** 2, ".pinion_shaft.shaft": (Z4 / Z3) ** 2, ".wheel_shaft.shaft": 1.0,
              ".wheelset": 1.0}
    rotating = 0.0
    for p in paths:
        for suffix, f in factor.items():
            if p.endswith(suffix):
                rotating += polar[p] * f / R0 ** 2
    # 4 wheelsets (2 x 120 + 2 x 110 kg m^2), 2 rotors (4 kg m^2), 2 intermediate and 2 hollow shafts
    assert rotating == pytest.approx((460 + 2 * 4 * RATIO ** 2 + 2 * 0.3327 * (Z4 / Z3) ** 2 + 2 * 3.078) / R0 ** 2,
                                     rel=1e-3)
    return float(masses.sum()) + rotating


def test_train_accelerates_as_tractive_effort_over_mass() -> None:
    """1.5 s of the ride: both motors on their torque limit (below the corner speed); the train's
    acceleration is (sum i T / r - F_res) / m_eff within 0.2 %, tight enough to weigh the spinning
    parts: the rotors' i^2 J_m / r^2 are 1.3 % of m_eff, the wheelsets' J_w / r^2 2.1 %."""
    assembly, r = _ride(1.5)
    t = r["time"]
    paths = assembly.body_paths
    train = paths.index("train_mass.mass")
    motors = _elements(assembly, "traction_motor")
    assert len(motors) == 2
    window = t > 0.5  # after the 0.1 s torque ramp and the first coupler oscillations (~4.5 Hz)
    torque = np.abs(r["values"][window][:, motors, TORQUE]).mean(axis=0)
    # the loadcase's adhesion limit: 0.25 x 13.52 t x g_n x r / i = 2525 N m (ripple of 1 % averages out)
    limit = 0.25 * 13.52e3 * G_N * R0 / RATIO
    np.testing.assert_allclose(torque, limit, rtol=5e-3)
    # the centre of mass of the whole train: internal forces cancel
    masses = np.asarray(assembly.model.mass)
    v_com = (r["u"][:, 0:6 * len(paths):6] * masses).sum(axis=1) / masses.sum()
    acc = np.polyfit(t[window], v_com[window], 1)[0]
    resistance = r["values"][window][:, _elements(assembly, "running_resistance")[0], RESISTANCE].mean()
    v = v_com[window].mean()
    assert resistance == pytest.approx(1500 + 30 * v + 5 * v * v, rel=1e-3)  # Davis of components/train_mass
    m_eff = _effective_mass(assembly)  # 99.8 t + 3.6 t
    expected = (RATIO * torque.sum() / R0 - resistance) / m_eff  # 0.62 m/s^2
    assert acc == pytest.approx(expected, rel=2e-3)
    # without the rotors (2 x 4 kg m^2) or the wheelsets (460 kg m^2) referred to the rim, Newton misses by over 1 %
    for spinning in (2 * 4 * RATIO ** 2 / R0 ** 2, 460 / R0 ** 2):
        assert abs(acc * (m_eff - spinning) / (expected * m_eff) - 1.0) > 1e-2
    # the lumped mass follows the car (coupler), and nothing slips: every wheel rolls
    np.testing.assert_allclose(r["u"][window, 6 * train], v_com[window], atol=0.02)
    for name in ("car.motor_bogie.wheelset_1.wheelset", "car.motor_bogie.wheelset_2.wheelset"):
        b = paths.index(name)
        spin = np.abs(r["u"][window, 6 * b + 4])  # body-frame y: the axle
        np.testing.assert_allclose(R0 * spin[-100:], r["u"][window, 6 * b][-100:], rtol=2e-2)
