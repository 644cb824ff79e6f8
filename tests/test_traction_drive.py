"""The drives of an acceleration ride, end to end: traction motor -> gear mesh -> wheelset -> rails,
the train mass with its running resistance (the system of tests/traction_drive_helpers.py).

Numbers from outside the code:
- Newton for the train with its rotating parts referred to the rim (the "rotating mass factor" of
  train dynamics: the kinetic energy J_w w^2 / 2 + J_m (i w)^2 / 2 with w = v / r written as m v^2 / 2):
  m_eff dv/dt = i T / r - F_res(v), m_eff = M + m_w + (J_w + i^2 J_m) / r^2, with the ideal gear
  ratio i = z_2 / z_1 (the mesh force acts on the base circles r_b2 / r_b1 = z_2 / z_1) and
  omega_m = i v / r for rolling wheels;
- the motor characteristic min(T_max, P_max / omega) (the corner omega_c = P_max / T_max);
- in the constant-power phase m_eff dv/dt = P_max / v - F_res(v), integrated with scipy;
- at constant speed T = r F_res(v) / i (statics of the wheelset and the gear);
- the PI speed loop of the drive referred to the motor shaft, J_eff omega' = T - r F_res(r omega / i) / i,
  J_eff = m_eff r^2 / i^2, T = K_p e + K_i int(e): characteristic polynomial J_eff s^2 + K_p s + K_i,
  and its tracking error to a smooth speed profile e ~ (J_eff / K_i) d(alpha_ref)/dt (the loop is of
  type 2: no error to a constant acceleration), integrated as an ODE with scipy for the comparison.
- Davis resistance A + B v + C v^2 per driven axle of a regional EMU: engineering estimate
  (traction_drive_helpers.DAVIS_*).

The train mass is scaled down (2.3 t per driven axle instead of ~40 t) so the ride to 80 km/h takes
five seconds of simulated time; every closed form above takes the same masses.

The speed record (item 2 of issue 5, 7) is read with modelkit.kit.tables.read_table, the reader the
kit uses for table files, so its header units ([s], [km/h]) convert the same way as in a kit.

The adhesion limit itself (creep force saturating at mu N, the train accelerating at mu N / M) is
checked by tests/test_wheel_rail.py::test_wheelset_slips_above_the_adhesion_limit with a torque on
the axle; here only what the drive adds: the wheel spin-up through the gear, (J_w + i^2 J_m) omega_w'
= i T - mu N r, the train accelerating at (mu N - F_res) / (M + m_w) without the rotating masses, and
the wheel load raised by the separating force of the mesh above the axle,
N = L + sin(alpha_wt) (T - i J_m omega_w') / r_b1 (statics of the gear: the transverse mesh force
along the line of action, tangent to the base circles).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import traction_drive_helpers as h
from modelkit.kit.tables import read_table

DATA = Path(__file__).parent / "data"
V_TARGET = 80.0 / 3.6  # m/s
# PI gains on the motor speed: J_eff = m_eff r^2 / i^2 = 38.5 kg m^2 at the rotor, so
# J_eff s^2 + K_p s + K_i has omega_n = sqrt(K_i / J_eff) = 5.3 rad/s and zeta = K_p / (2 sqrt(J_eff K_i))
# = 0.97: (nearly) critically damped, no overshoot to speak of when the output leaves the limit
GAIN_P, GAIN_I = 400.0, 1100.0
J_EFF = h.effective_mass() * h.R0 ** 2 / h.RATIO ** 2


def speed_motor(table) -> dict:
    return {"control": "speed", "target_speed": table, "speed_gain_p": GAIN_P, "speed_gain_i": GAIN_I}


@pytest.fixture(scope="module")
def ride():
    """Full demand from t = 0: 80 km/h asked for at once, so the PI saturates and the motor runs on its
    characteristic until close to the target, then holds it."""
    target = h.motor_speed(V_TARGET)  # 241.5 rad/s
    motor = {**speed_motor(((0.0, target), (10.0, target))), "ramp_time": 0.05}
    start = time.perf_counter()
    out = h.simulate(h.drive_system(motor, t_end=7.0))
    out["wall"] = time.perf_counter() - start
    return out


def test_constant_torque_phase_accelerates_as_newton_says(ride) -> None:
    t, v, torque = ride["time"], ride["u"][:, 6 * h.CAR], ride["values"][:, h.E_MOTOR, h.TORQUE]
    window = (t > 0.2) & (t < 1.8)  # after the 50 ms switch-on, below the corner speed
    assert np.all(torque[window] == pytest.approx(h.T_MAX, rel=1e-12))
    acc = np.polyfit(t[window], v[window], 1)[0]
    m_eff = h.effective_mass()  # 4544 kg, of which (J_w + i^2 J_m) / r^2 = 744 kg
    expected = (h.RATIO * h.T_MAX / h.R0 - h.resistance(v[window].mean())) / m_eff  # 5.81 m/s^2
    assert acc == pytest.approx(expected, rel=1e-2)
    # the rotor inertia counts i^2 times: with J_m alone the train would accelerate 3.9 % faster
    wrong = (h.RATIO * h.T_MAX / h.R0 - h.resistance(v[window].mean())) / (m_eff - (h.RATIO ** 2 - 1) * h.ROTOR_J
                                                                          / h.R0 ** 2)
    assert abs(acc / wrong - 1.0) > 3e-2
    # the rotor turns i times faster than the axle on average, and the wheels roll (creepage below 1e-3);
    # on top, the mesh stiffness switching between one and two tooth pairs shakes the rotor against the
    # axle (torsional mode ~200 Hz, +-0.5 rad/s): the structure-borne sound the kit is for
    omega_motor = ride["values"][window, h.E_MOTOR, h.SPEED]
    spin, v_ws = ride["u"][window, 6 * h.WS + 4], ride["u"][window, 6 * h.WS]
    assert np.mean(omega_motor) / np.mean(spin) == pytest.approx(h.RATIO, rel=1e-3)
    assert np.max(np.abs(omega_motor - h.RATIO * spin)) > 0.05  # the mesh does vibrate
    np.testing.assert_allclose(h.R0 * spin, v_ws, rtol=2e-3)


def test_corner_speed_is_passed_where_the_motor_reaches_p_over_t(ride) -> None:
    t, v = ride["time"], ride["u"][:, 6 * h.CAR]
    torque, omega = ride["values"][:, h.E_MOTOR, h.TORQUE], ride["values"][:, h.E_MOTOR, h.SPEED]
    omega_c = h.P_MAX / h.T_MAX  # 120.8 rad/s
    k = np.nonzero((t > 0.1) & (torque < h.T_MAX * (1.0 - 1e-9)))[0][0]  # first sample below T_max
    assert omega[k - 1] <= omega_c < omega[k]
    # at v = r omega_c / i = 11.11 m/s (40 km/h), within one output interval (0.03 m/s)
    v_c = h.R0 * omega_c / h.RATIO
    assert v[k - 1] - 0.005 < v_c < v[k] + 0.005
    assert v[k] == pytest.approx(v_c, rel=5e-3)


def test_constant_power_phase_follows_the_integrated_ode(ride) -> None:
    t, v = ride["time"], ride["u"][:, 6 * h.CAR]
    torque, omega = ride["values"][:, h.E_MOTOR, h.TORQUE], ride["values"][:, h.E_MOTOR, h.SPEED]
    k = np.nonzero((t > 0.1) & (torque < h.T_MAX * (1.0 - 1e-9)))[0][0]
    # on the characteristic until the PI leaves its limit close to the target
    limit = np.minimum(h.T_MAX, h.P_MAX / np.maximum(np.abs(omega), 1e-9))
    end = k + np.nonzero(np.abs(torque[k:] - limit[k:]) > 1e-9 * limit[k:])[0][0]
    assert omega[end] > 0.97 * h.motor_speed(V_TARGET)  # 4.85 s, 238.5 rad/s
    phase = slice(k + 10, end)  # from 50 ms after the corner
    np.testing.assert_allclose(torque[phase] * omega[phase], h.P_MAX, rtol=1e-9)
    m_eff = h.effective_mass()
    t0 = t[phase][0]
    sol = solve_ivp(lambda _, y: [(h.P_MAX / y[0] - h.resistance(y[0])) / m_eff], (t0, t[phase][-1]),
                    [v[phase][0]], dense_output=True, rtol=1e-10, atol=1e-12)
    reference = sol.sol(t[phase])[0]  # 11.4 -> 21.9 m/s
    assert reference[-1] - reference[0] > 10.0
    # 1 % of v; the simulated ride lies within 0.1 % (creepage ~5e-4 costs that much power)
    np.testing.assert_allclose(v[phase], reference, rtol=5e-3)


def test_train_holds_the_target_speed_against_the_resistance(ride) -> None:
    t, v = ride["time"], ride["u"][:, 6 * h.CAR]
    torque, omega = ride["values"][:, h.E_MOTOR, h.TORQUE], ride["values"][:, h.E_MOTOR, h.SPEED]
    target = h.motor_speed(V_TARGET)
    # settles without overshoot above 1 % (0.1 % here)
    assert omega.max() < 1.01 * target
    assert v.max() < 1.01 * V_TARGET
    hold = t >= 6.5
    assert np.max(np.abs(v[hold] / V_TARGET - 1.0)) < 2e-3
    # the integral of the PI carries the load: T = r F_res(v) / i = 150.6 N m (Davis at 80 km/h:
    # 600 + 20 * 22.2 + 1.2 * 22.2^2 = 1637 N); averaged over the mesh-frequency ripple
    expected = h.R0 * h.resistance(V_TARGET) / h.RATIO
    assert torque[hold].mean() == pytest.approx(expected, rel=1e-2)
    assert np.mean(omega[hold]) == pytest.approx(target, rel=1e-4)
    # the resistance element sees the same speed and force
    assert ride["values"][hold, h.E_RES, 0].mean() == pytest.approx(h.resistance(V_TARGET), rel=2e-3)
    print(f"\nride of 7 s simulated: wall time {ride['wall']:.1f} s")


# --- speed profile from a measured file -------------------------------------------------------


def _record() -> np.ndarray:
    rows = read_table(DATA / "speed_record.csv", ("s", "m/s"))  # header in s and km/h
    return np.array(rows)


def test_drive_follows_a_speed_record() -> None:
    record = _record()
    assert record[-1, 0] == 7.0 and record[:, 1].max() == pytest.approx(10.0)  # 36 km/h = 10 m/s
    table = tuple((float(a), float(h.motor_speed(b))) for a, b in record)  # target rotor speed i v / r
    out = h.simulate(h.drive_system(speed_motor(table), t_end=7.0))
    t, v = out["time"], out["u"][:, 6 * h.CAR]
    torque, omega = out["values"][:, h.E_MOTOR, h.TORQUE], out["values"][:, h.E_MOTOR, h.SPEED]
    v_ref = np.interp(t, record[:, 0], record[:, 1])
    # the profile stays inside the characteristic and the adhesion: a linear loop
    limit = np.minimum(h.T_MAX, h.P_MAX / np.maximum(np.abs(omega), 1e-9))
    assert np.max(np.abs(torque) / limit) < 0.9
    assert torque.min() < -100.0  # it brakes electrically from 36 to 25 km/h

    # the lumped drive, referred to the motor shaft, with the same PI and Davis's resistance
    def lumped(time_s, y):
        w, integral = y
        speed = h.R0 * w / h.RATIO
        load = h.R0 * h.resistance(abs(speed)) * math.tanh(speed / 0.01) / h.RATIO  # element's regularised sign
        e = np.interp(time_s, record[:, 0], h.motor_speed(record[:, 1])) - w
        return [(GAIN_P * e + GAIN_I * integral - load) / J_EFF, e]

    sol = solve_ivp(lumped, (0.0, t[-1]), [0.0, 0.0], t_eval=t, rtol=1e-9, atol=1e-9, max_step=0.01)
    # the rotor speed follows the lumped loop within 0.08 rad/s (0.07 % at 36 km/h), both averaged over
    # 0.1 s (the simulated one carries the mesh-excited torsional vibration, +-0.5 rad/s)
    def mean_01(y):
        return np.convolve(y, np.ones(21) / 21, mode="valid")

    np.testing.assert_allclose(mean_01(omega), mean_01(sol.y[0]), atol=0.08)

    # tracking error after the loop's settling time 4 / (zeta omega_n) = 0.8 s: the type-2 loop lags by
    # (J_eff / K_i) d(alpha_ref)/dt; the steepest change of acceleration of the record is the braking's
    # V pi^2 / (2 T^2) = 3.06 m/s * pi^2 / (2 (1.5 s)^2) = 6.7 m/s^3 -> 2.5 rad/s at the rotor = 0.84 km/h
    jerk = (11.0 / 3.6) * math.pi ** 2 / (2 * 1.5 ** 2)  # m/s^3, from the profile written into the record
    bound = J_EFF / GAIN_I * h.motor_speed(jerk) * h.R0 / h.RATIO  # m/s at the rim
    settled = t > 0.8
    error = v[settled] - v_ref[settled]
    assert np.max(np.abs(error)) < 1.2 * bound  # 0.28 m/s, 1.0 km/h
    # and where the record is flat (hold at 36 km/h, 4.5-5.0 s; at 25 km/h from 6.9 s) it is much smaller
    flat = (t > 4.5) & (t <= 5.0)
    assert np.max(np.abs(v[flat] - 10.0)) < 0.2 * bound


# --- adhesion limit through the drive ---------------------------------------------------------


def test_wheelset_slips_when_the_motor_torque_exceeds_the_adhesion() -> None:
    light = 3e3 * h.G  # a light axle load L: mu N r / i = 0.35 * 46 kN * 0.46 m / 5 = 1.5 kN m < T_max
    out = h.simulate(h.drive_system({"control": "max_torque", "ramp_time": 0.05}, t_end=0.7, axle_load=light))
    t, u, values = out["time"], out["u"], out["values"]
    window = t > 0.15  # below the corner speed throughout (118 rad/s at 0.7 s)
    torque = values[window, h.E_MOTOR, h.TORQUE]
    np.testing.assert_allclose(torque, h.T_MAX, rtol=1e-12)
    normal = values[window, h.E_LEFT, h.NORMAL] + values[window, h.E_RIGHT, h.NORMAL]
    creep = values[window, h.E_LEFT, h.CREEP_FORCE] + values[window, h.E_RIGHT, h.CREEP_FORCE]
    np.testing.assert_allclose(creep / normal, h.MU, rtol=1e-3)  # saturated
    assert np.all(values[window, h.E_LEFT, h.CREEPAGE] < -0.5)  # the wheels spin (traction: xi < 0)
    # closed form: unknowns omega_w' and N from the wheel and pinion equations and the mesh statics
    r_b1 = h.PAIR.base_radii[0]
    s_a = math.sin(h.PAIR.working_pressure_angle)
    inertia = h.WS_J + h.RATIO ** 2 * h.ROTOR_J
    lhs = np.array([[inertia, h.MU * h.R0], [s_a * h.RATIO * h.ROTOR_J / r_b1, 1.0]])
    rhs = np.array([h.RATIO * h.T_MAX, light + s_a * h.T_MAX / r_b1])
    spin_up, load = np.linalg.solve(lhs, rhs)  # 32.9 rad/s^2, 45.5 kN
    # the wheel load rings (std 4 - 6 kN) while the slipping wheelset spins up, settled from 0.6 s
    # (std 1 kN)
    settled = t[window] > 0.6
    assert normal[settled].mean() == pytest.approx(load, rel=1e-2)
    spin = u[window, 6 * h.WS + 4]
    assert np.polyfit(t[window], spin, 1)[0] == pytest.approx(spin_up, rel=1e-2)
    # (with J_m instead of i^2 J_m the wheels would spin up 24 % faster)
    v = u[window, 6 * h.CAR]
    acc = (h.MU * load - h.resistance(v.mean())) / (h.TRAIN_MASS + h.WS_MASS)  # 4.02 m/s^2
    assert np.polyfit(t[window], v, 1)[0] == pytest.approx(acc, rel=1e-2)
