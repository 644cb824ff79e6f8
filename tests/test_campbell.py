"""Campbell data: mode tracking over speed and whirl directions, against closed forms."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from modal_helpers import matrix_system
from rotor_helpers import rigid_rotor, rpm

from modelkit.linear.campbell import campbell, write_campbell_plot
from modelkit.linear.linear_system import SpinningBody
from modelkit.linear.spin import rigid_body_generator
from modelkit.linear.linearize import linearize
from modelkit.linear.operating_point import static_point
from modelkit.mbs.assembly import assemble

RIGID = ("x", "y", "z", "rx", "ry", "rz")


def spinning_disk(spin_rad_s: float):
    """A rigid rotor spinning about x (polar inertia Ip, diametral Id) on a tilting stiffness
    k_t about y and z, its translations held far above the range of interest. Gyroscopic moments
    of the tilt (theta_y, theta_z): Id theta_y'' + Ip W theta_z' + k_t theta_y = 0,
    Id theta_z'' - Ip W theta_y' + k_t theta_z = 0 (from dH/dt = T with H = Ip W a + Id theta',
    spin axis a = (1, theta_z, -theta_y))."""
    mass, i_p, i_d, k_t = 20.0, 0.4, 0.25, 4.0e4
    m = np.diag([mass, mass, mass, i_p, i_d, i_d])
    k = np.diag([1e12, 1e12, 1.3e12, 0.0, k_t, k_t])
    d = np.zeros((6, 6))
    d[4, 5], d[5, 4] = i_p * spin_rad_s, -i_p * spin_rad_s
    system = matrix_system(m, d, k, tuple(f"rotor.{c}" for c in RIGID))
    x = np.array([1.0, 0.0, 0.0])
    spinning = (SpinningBody("rotor", spin_rad_s, (1.0, 0.0, 0.0), 0.0, rigid_body_generator(x, x), True),)
    return replace(system, spinning=spinning if spin_rad_s > 0 else ()), (i_p, i_d, k_t)


def test_gyroscopic_split_and_whirl_directions_against_closed_form(tmp_path):
    # Conical whirl of a rigid rotor (Genta, Dynamics of Rotating Systems, sec. 4.4; also
    # tests/test_rotor.py): Id w^2 -/+ Ip W w - k_t = 0, forward w = (Ip W + R) / (2 Id),
    # backward w = (-Ip W + R) / (2 Id), R = sqrt((Ip W)^2 + 4 Id k_t)
    speeds = np.array([0.0, 100.0, 300.0, 600.0])
    data = campbell(lambda w: spinning_disk(w)[0], speeds, 200.0)
    _, (i_p, i_d, k_t) = spinning_disk(0.0)
    root = np.sqrt((i_p * speeds) ** 2 + 4 * i_d * k_t)
    forward = (i_p * speeds + root) / (2 * i_d) / (2 * np.pi)
    backward = (-i_p * speeds + root) / (2 * i_d) / (2 * np.pi)
    # three tracks: the free spin (a rigid-body mode at 0 Hz, no whirl) and the two conical whirls
    assert data.frequencies_hz.shape == (4, 3)
    np.testing.assert_array_equal(data.frequencies_hz[:, 0], 0.0)
    np.testing.assert_array_equal(data.whirl[:, 0], 0)
    for s in range(1, speeds.size):
        by_direction = {int(d): f for d, f in zip(data.whirl[s], data.frequencies_hz[s])}
        assert by_direction[1] == pytest.approx(forward[s], rel=1e-9)
        assert by_direction[-1] == pytest.approx(backward[s], rel=1e-9)
    # the tracks keep their direction over speed (tracking by MAC, not by rank)
    assert all(len(set(data.whirl[1:, k])) == 1 for k in (1, 2))
    plot = write_campbell_plot(tmp_path / "campbell.png", data, [1.0], "rotor")
    assert plot.stat().st_size > 5000


def test_tracking_follows_a_mode_through_a_crossing():
    # two uncoupled oscillators: f_a = sqrt((k0 + c W^2) / m) / 2 pi rises with speed
    # (centrifugal stiffening), f_b stays; their frequencies cross at W = sqrt((k_b - k0) / c)
    # (here 50 rad/s). Tracking by MAC keeps each on its own track, sorting by frequency would swap.
    m, k0, c, k_b = 1.0, 1.0e4, 2.0, 1.5e4
    speeds = np.array([0.0, 20.0, 40.0, 60.0, 80.0])

    def system(w: float):
        return matrix_system(np.eye(2), np.diag([0.1, 0.1]), np.diag([k0 + c * w * w, k_b]), ("a.x", "b.x"))

    data = campbell(system, speeds, 40.0)
    f_a = np.sqrt((k0 + c * speeds ** 2) / m) / (2 * np.pi)
    f_b = np.sqrt(k_b / m) / (2 * np.pi)
    # damping 0.1 N s/m shifts |lambda| by nothing: |lambda| = sqrt(k/m) exactly for a SDOF
    np.testing.assert_allclose(data.frequencies_hz[:, 0], f_a, rtol=1e-9)
    np.testing.assert_allclose(data.frequencies_hz[:, 1], f_b, rtol=1e-9)
    # zeta = c / (2 sqrt(k m)) of each oscillator
    np.testing.assert_allclose(data.damping_ratios[:, 0], 0.1 / (2 * np.sqrt(k0 + c * speeds ** 2)), rtol=1e-8)


# ROSS 2.3.0 (PyPI ross-rotordynamics), run once by hand (importing ROSS takes ~15 s, so the
# numbers are kept here): a Jeffcott-like rotor, one disk (ROSS's rotor_example disk) at 0.5 m on
# a 1.5 m shaft made rigid and massless (E = 2.11e15 Pa, rho = 1 kg/m^3: 3 g, bending modes above
# 1e5 rad/s) on two isotropic bearings k = 1e6 N/m at its ends, no damping:
#
#     import numpy as np, ross as rs
#     mat = rs.Material(name="stiff_light", rho=1.0, E=2.11e15, G_s=8.12e14)
#     shaft = [rs.ShaftElement(0.25, idl=0.0, odl=0.05, material=mat, shear_effects=True,
#                              rotary_inertia=True, gyroscopic=True) for _ in range(6)]
#     disk = rs.DiskElement(n=2, m=32.58972765304033, Id=0.17808928257067666, Ip=0.32956362089137037)
#     bearings = [rs.BearingElement(n, kxx=1e6, kyy=1e6, cxx=0.0, cyy=0.0) for n in (0, 6)]
#     rotor = rs.Rotor(shaft, [disk], bearings)
#     for rpm in (0, 2000, 5000):
#         modal = rotor.run_modal(rpm * np.pi / 30, num_modes=12)
#         print(rpm, modal.wd[:4], modal.whirl_direction()[:4])
#
# wd (rad/s) of the cylindrical pair and the conical pair; at speed backward below forward
ROSS_JEFFCOTT = {
    0.0: ((234.884701, 234.884701), (2644.45305, 2644.45305)),
    2000.0: ((234.710730, 235.054312), (2458.67828, 2844.31906)),
    5000.0: ((234.441247, 235.300886), (2206.13465, 3170.23591)),
}


def test_campbell_of_a_rigid_rotor_against_ross():
    # modelkit: the disk as a rigid body (tests/rotor_helpers.rigid_rotor) on the same bearings
    # (plus an axial 1e6 N/m, whose mode at 247.7 rad/s has no lateral motion), spinning about x
    # at each speed, static point and linearisation of modelkit.linear, tracked by campbell()
    mass, i_p, i_d = 32.58972765304033, 0.32956362089137037, 0.17808928257067666

    def at(spin: float):
        assembly = assemble(rigid_rotor(mass, 0.5, i_p, i_d, spin))
        return linearize(assembly, static_point(assembly))

    speeds = sorted(ROSS_JEFFCOTT)
    data = campbell(at, [rpm(s) for s in speeds], 600.0)
    omega = 2 * np.pi * data.frequencies_hz
    for row, speed in enumerate(speeds):
        whirl = data.whirl[row]
        lateral = whirl != 0 if speed > 0 else np.abs(omega[row] - 247.7) > 1.0
        lateral &= omega[row] > 0
        found = np.sort(omega[row, lateral])
        (cyl_b, cyl_f), (con_b, con_f) = ROSS_JEFFCOTT[speed]
        np.testing.assert_allclose(found, [cyl_b, cyl_f, con_b, con_f], rtol=0.01)
        if speed > 0:  # each ROSS direction on the right track
            by_frequency = dict(zip(np.round(omega[row, lateral], 2), whirl[lateral]))
            for value, direction in ((cyl_b, -1), (cyl_f, 1), (con_b, -1), (con_f, 1)):
                nearest = min(by_frequency, key=lambda f: abs(f - value))
                assert by_frequency[nearest] == direction, (speed, value)


def test_modal_study_campbell_of_a_driven_rotor(tmp_path):
    # `analysis: campbell: speeds` through modelkit.linear.modal_study: a rigid rotor (m, jt, jp)
    # on two bearings k at +-l along its z axis, driven through a soft torsional coupling by a hub
    # with prescribed rotation; at each speed the operating point spins it up (at: speed=) and the
    # whirl of the conical pair follows the closed form (Genta, Dynamics of Rotating Systems,
    # sec. 4.4): jt w^2 -/+ jp W w - 2 k l^2 = 0, forward w = (R + jp W) / (2 jt), backward
    # (R - jp W) / (2 jt), R = sqrt((jp W)^2 + 8 k l^2 jt); the cylindrical modes sqrt(2 k / m).
    import math
    from dataclasses import replace

    import h5py
    from dynamics_helpers import body, bushing, diag, drive, marker, settings, system

    from modelkit.linear.modal_study import modal_study
    from modelkit.mbs.system import Analysis

    m, jt, jp, k, l = 10.0, 0.5, 0.2, 1.0e6, 0.3
    s = system([body("rotor", m, inertia=diag(jt, jt, jp)), body("hub", 1.0, (0, 0, 0.5), inertia=diag(1, 1, 1))],
               [marker("g1", "ground", (0, 0, l)), marker("g2", "ground", (0, 0, -l)),
                marker("r1", "rotor", (0, 0, l)), marker("r2", "rotor", (0, 0, -l)),
                marker("hub.axis", "hub", (0, 0, 0.5)), marker("rotor.end", "rotor", (0, 0, 0.5))],
               [bushing("b1", "g1", "r1", (k, k, k, 0, 0, 0)), bushing("b2", "g2", "r2", (k, k, k, 0, 0, 0)),
                bushing("coupling", "hub.axis", "rotor.end", (0, 0, 0, 0, 0, 1.0e4), (0, 0, 0, 0, 0, 40.0))],
               [drive("motor", "hub.axis", "prescribed_rotation", axis=(0.0, 0.0, 1.0), speed=0.0)],
               solver=settings(t_end=1.0, step=1e-4, output_rate=1000.0))
    speeds = [rpm(3000.0), rpm(7000.0)]
    s = replace(s, analysis=Analysis(type="modal", at="static", settle=0.3, campbell_speeds=tuple(speeds),
                                     campbell_unit="rad/s"))
    study = modal_study(s, tmp_path / "rotor.modes.h5", fmax_hz=500.0)
    data = study.campbell
    assert data is not None and (tmp_path / "rotor.modes.campbell.png").stat().st_size > 5000
    cylindrical = math.sqrt(2 * k / m)
    for row, spin in enumerate(speeds):
        root = math.sqrt((jp * spin) ** 2 + 8 * k * l * l * jt)
        omega = 2 * np.pi * data.frequencies_hz[row]
        forward = omega[data.whirl[row] > 0]
        backward = omega[data.whirl[row] < 0]
        assert np.min(np.abs(forward - (root + jp * spin) / (2 * jt))) < 5e-3 * root / (2 * jt)
        assert np.min(np.abs(backward - (root - jp * spin) / (2 * jt))) < 5e-3 * root / (2 * jt)
        assert np.min(np.abs(omega - cylindrical)) < 5e-3 * cylindrical
    with h5py.File(tmp_path / "rotor.modes.h5") as f:
        np.testing.assert_allclose(f["modes/campbell/speed"][:], speeds)
        assert f["modes/campbell/frequencies"].shape == data.frequencies_hz.shape
