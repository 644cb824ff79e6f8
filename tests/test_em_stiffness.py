"""EM stiffness by the FRF method (modelkit/linear/em_stiffness.py) on a linear test machine.

The machine: a free rotor J spinning at 300 rad/s on a traction motor (pmsm_dq) whose PI speed
controller holds the speed against a viscous load c_m (viscous_coupling to the stator), the speed
PI feeding the PI current loop of bandwidth w_bw. For a rotor angle deviation the air-gap torque
answers (docs/kit-format.md, traction_motor; tests/test_pmsm_dq.py derives it)

    dT / dtheta = -(K_i + s K_p) w_bw / (s + w_bw),  s = i w,

so -Re(dT / dtheta) = w_bw (K_i w_bw + K_p w^2) / (w_bw^2 + w^2), and with K_p = K_i / w_bw the
coupling is a pure torsional spring k = K_i between rotor and stator at every frequency (the
current-loop lag cancels the phase lead of K_p): "a linear test machine with a known torsional
spring recovered by the FRF method" (issue 8), k_EM = -Re(FRF) (seed 004: "the EM stiffness is given
by the real part of the FRF"). The viscous load is not in the air-gap torque and must not appear.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from dynamics_helpers import body, diag, element, load, marker, settings, system
from modelkit.kit.errors import KitError
from modelkit.linear.em_stiffness import em_stiffness_by_frf

SPEED, J, C_LOAD = 300.0, 0.05, 5.0  # rad/s, kg m^2, N m s/rad (load 1.5 kN m at speed)
T0, T_END = 0.2, 0.7  # s: impulse at T0, run end
# a ~500 kW traction PMSM (tests/test_pmsm_dq.py): p, R (ohm), L_d, L_q (H), psi_pm (Wb)
PMSM = {"machine": "pmsm_dq", "pole_pairs": 3.0, "resistance": 0.02, "inductance_d": 1.2e-3, "inductance_q": 1.8e-3,
        "pm_flux_linkage": 1.1}


def machine(k_i: float, k_p: float, f_bw: float, sense: float = 1.0, kick: bool = True, t_end: float = T_END,
            c_load: float = C_LOAD, kick_at: str = "rotor.airgap"):
    axis = (0.0, 0.0, sense)
    bodies = [body("rotor", 20.0, inertia=diag(0.03, 0.03, J), angular_velocity=(0.0, 0.0, sense * SPEED))]
    markers = [marker("rotor.airgap", "rotor"), marker("stator", "ground"), marker("stand", "ground")]
    motor = {**PMSM, "current_bandwidth": f_bw, "control": "speed", "max_torque": 4000.0, "sense": sense,
             "target_speed": ((0.0, SPEED), (10.0, SPEED)), "speed_gain_p": k_p, "speed_gain_i": k_i}
    slip = ((0.0, 0.0), (1000.0, 1000.0 * c_load))  # N m over rad/s: a linear viscous load
    elements = [element("motor", "traction_motor", "stator", "rotor.airgap", **motor),
                element("load", "viscous_coupling", "rotor.airgap", "stator", torque_curve=slip)]
    excitations = []
    if kick:  # 400 N m for 0.5 ms (triangle): 0.1 N m s, a speed step of 2 rad/s on J
        pulse = ((0.0, 0.0), (T0, 0.0), (T0 + 2.5e-4, 400.0), (T0 + 5e-4, 0.0), (10.0, 0.0))
        excitations.append(load("kick", kick_at, axis, waveform="table", family="torque", table=pulse))
    return system(bodies, markers, elements, excitations,
                  solver=settings(t_end=t_end, step=1.25e-4, output_rate=4000.0, rtol=1e-9))


def exact_frf(freq: np.ndarray, k_i: float, k_p: float, f_bw: float) -> np.ndarray:
    s, w_bw = 2j * math.pi * freq, 2 * math.pi * f_bw
    return -(k_i + s * k_p) * w_bw / (s + w_bw)


K_I, F_BW = 2e4, 500.0  # N m/rad (sqrt(K_i / J) = 100 Hz), Hz
K_P = K_I / (2 * math.pi * F_BW)  # 6.4 N m s/rad: the pure spring


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_a_known_spring_is_recovered_within_one_percent(sense: float) -> None:
    result = em_stiffness_by_frf(machine(K_I, K_P, F_BW, sense=sense), "motor", "kick", resolution=2.0)
    assert result.speed == pytest.approx(SPEED, rel=0.01)  # about the motor axis, whatever its sense
    band = (result.frequency >= 2.0) & (result.frequency <= 400.0)
    np.testing.assert_allclose(result.stiffness[band], K_I, rtol=0.01)
    assert result.stiffness_at(100.0) == pytest.approx(K_I, rel=0.01)
    # sign convention: a restoring spring has Re(dT / dtheta) < 0 and k_EM > 0, for either motor sense
    assert np.all(result.frf.real[band] < 0.0)
    # a pure spring: no EM damping (|c_EM| below 1 % of the load's c_m, which is not in the air-gap torque)
    assert np.max(np.abs(result.damping[band])) < 0.01 * C_LOAD


def test_the_frf_follows_the_closed_form_of_the_cascade() -> None:
    k_p, f_bw = 100.0, 50.0  # a slow current loop: k_EM rises from K_i to K_p w_bw over the band
    result = em_stiffness_by_frf(machine(K_I, k_p, f_bw), "motor", "kick", resolution=2.0)
    band = (result.frequency >= 2.0) & (result.frequency <= 300.0)
    expected = exact_frf(result.frequency[band], K_I, k_p, f_bw)
    np.testing.assert_allclose(result.stiffness[band], -expected.real, rtol=0.01)
    np.testing.assert_allclose(result.damping[band], -expected.imag / (2 * math.pi * result.frequency[band]),
                               rtol=0.01)
    assert result.stiffness_at(200.0) > 1.3 * K_I  # K_p w_bw = 3.1e4 N m/rad at high frequency


def test_speed_scaling_at_constant_flux_stretches_the_frequency_axis() -> None:
    # seed 004, eq. 15 (Holopainen et al., eq. 4): k_EM(f; n) = k_EM(f n_ref / n; n_ref) at constant flux
    k_p, f_bw = 100.0, 50.0
    reference = em_stiffness_by_frf(machine(K_I, k_p, f_bw), "motor", "kick", resolution=2.0)
    doubled = reference.scaled_to(2.0 * reference.speed)
    assert doubled.speed == pytest.approx(2.0 * SPEED, rel=0.01)
    f = np.array([8.0, 20.0, 60.0, 100.0, 300.0])  # Hz at the doubled speed
    expected = -exact_frf(f / 2.0, K_I, k_p, f_bw).real  # the reference operating point at f n_ref / n
    np.testing.assert_allclose(doubled.stiffness_at(f), expected, rtol=0.01)
    assert not np.allclose(doubled.stiffness_at(f), -exact_frf(f, K_I, k_p, f_bw).real, rtol=0.05)
    halved = reference.scaled_to(0.5 * reference.speed)
    np.testing.assert_allclose(halved.stiffness_at(f / 4.0), expected, rtol=0.01)
    with pytest.raises(KitError, match="EM stiffness of 'motor' is known from"):
        halved.stiffness_at(1500.0)  # beyond half the Nyquist frequency (2 kHz) of the reference


def test_bad_requests_are_refused_with_a_clear_message() -> None:
    sys = machine(K_I, K_P, F_BW)
    with pytest.raises(KitError, match=r"no impulse excitation 'pulse'.*table excitations: kick"):
        em_stiffness_by_frf(sys, "motor", "pulse")
    with pytest.raises(KitError, match=r"no impulse excitation 'kick'.*table excitations: none"):
        em_stiffness_by_frf(machine(K_I, K_P, F_BW, kick=False), "motor", "kick")
    hum = load("hum", "rotor.airgap", (0.0, 0.0, 1.0), waveform="harmonic", family="torque", amplitude=1.0,
               frequency=50.0)
    with pytest.raises(KitError, match=r"impulse 'hum' must be a torque excitation with waveform table"):
        em_stiffness_by_frf(replace(sys, excitations=sys.excitations + (hum,)), "motor", "hum")
    silent = load("silent", "rotor.airgap", (0.0, 0.0, 1.0), waveform="table", family="torque",
                  table=((0.0, 0.0), (1.0, 0.0)))
    with pytest.raises(KitError, match=r"impulse 'silent' is zero at all times"):
        em_stiffness_by_frf(replace(sys, excitations=sys.excitations + (silent,)), "motor", "silent")
    with pytest.raises(KitError, match=r"no element 'rotor_motor'.*traction motors: motor"):
        em_stiffness_by_frf(sys, "rotor_motor", "kick")
    with pytest.raises(KitError, match=r"element 'load' is a viscous_coupling, not a traction_motor"):
        em_stiffness_by_frf(sys, "load", "kick")
    with pytest.raises(KitError,
                       match=r"the frequency resolution \(--resolution\) must be greater than 0 Hz, not 0 Hz"):
        em_stiffness_by_frf(sys, "motor", "kick", resolution=0.0)
    # 0.2 s after the impulse resolve 5 Hz, not 2 Hz
    with pytest.raises(KitError, match=r"ends 0.2 s after the impulse at 0.2 s, too short for a frequency "
                                       r"resolution of 2 Hz.*t_end to at least 0.7 s"):
        em_stiffness_by_frf(machine(K_I, K_P, F_BW, t_end=0.4), "motor", "kick", resolution=2.0)


def test_records_that_do_not_decay_or_do_not_move_are_refused() -> None:
    # the pure spring K_i without the viscous load rings on: the transform of the record would leak
    with pytest.raises(KitError, match=r"the rotor-angle difference has not decayed by t_end \(\d+\.\d% of its peak"):
        em_stiffness_by_frf(machine(K_I, K_P, F_BW, c_load=0.0), "motor", "kick")
    with pytest.raises(KitError, match=r"impulse 'kick' does not move the rotor of 'motor'"):
        em_stiffness_by_frf(machine(K_I, K_P, F_BW, kick_at="stand"), "motor", "kick")
