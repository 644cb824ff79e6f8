"""Linearisation (modelkit/linear/linearize.py) checked against closed forms: the 2-DOF chain's
matrices, a spinning rigid rotor's whirl frequencies, the Maxwell element's dynamic stiffness,
and a time-domain run with a small sine."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from conftest import write_kit
from dynamics_helpers import (body, bushing, diag, drive, harmonic_fit, load, marker, maxwell_oscillator,
                              quat_to_matrix, run, settings, system)
from linear_kit import C1, C2, K1, K2, KIT, M1, M2
from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario, scenario_entry
from modelkit.linear.linearize import element_stiffness, linearize
from modelkit.linear.modal_analysis import modal_analysis
from modelkit.linear.operating_point import operating_point, static_point
from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import Analysis, AnalysisInput, AnalysisOutput, Operating


def _chain(tmp_path: Path):
    root = write_kit(tmp_path / "kit", KIT)
    kit, problems = read_kit(root)
    assert not problems
    system = resolve_scenario(kit, scenario_entry(kit, "chain2"))
    assembly, point = operating_point(system)
    return system, assembly, linearize(assembly, point, system.analysis.inputs, system.analysis.outputs), point


def test_two_mass_chain_matrices(tmp_path: Path) -> None:
    # Ewins, Modal Testing, sec. 2.3: K = [[k1 + k2, -k2], [-k2, k2]], C alike, M = diag(m1, m2)
    system, assembly, ls, point = _chain(tmp_path)
    z = [ls.coordinates.index("m1.body.z"), ls.coordinates.index("m2.body.z")]
    np.testing.assert_allclose(ls.stiffness[np.ix_(z, z)], [[K1 + K2, -K2], [-K2, K2]], rtol=1e-6)
    np.testing.assert_allclose(ls.damping[np.ix_(z, z)], [[C1 + C2, -C2], [-C2, C2]], rtol=1e-6)
    np.testing.assert_allclose(ls.mass[np.ix_(z, z)], np.diag([M1, M2]))
    # unloaded springs along z: no stiffness in any other direction (no preload, no geometric stiffness)
    others = np.setdiff1d(np.arange(ls.n), z)
    assert np.abs(ls.stiffness[others]).max() < 1e-6 * K2
    # B: the unit forces on m1 and m2 along z; element output: the force of s1 on m1 (its `to` marker), -k1 x1 - c1 x1'
    np.testing.assert_allclose(ls.input_matrix[z], [[1.0, 0.0], [0.0, 1.0]], atol=1e-9)
    out = ls.outputs.index("spring1")
    np.testing.assert_allclose(ls.output_position[out, z], [-K1, 0.0], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(ls.output_velocity[out, z], [-C1, 0.0], rtol=1e-6, atol=1e-6)
    # the element's own share of K (for the modal sensitivities): k2 on the z coordinates
    share = element_stiffness(assembly, point, "s2.spring")
    np.testing.assert_allclose(share[np.ix_(z, z)], [[K2, -K2], [-K2, K2]], rtol=1e-6)
    assert np.abs(np.delete(share, z, axis=0)).max() < 1e-6 * K2


def _rigid_rotor(m: float, jt: float, jp: float, k: float, l: float, spin: float, solver=None):
    """A rigid rotor (mass m, transverse and polar inertia Jt, Jp) spinning at `spin` about its z
    axis on two isotropic bearings of stiffness k at z = +-l (markers r1, r2)."""
    return system([body("rotor", m, inertia=diag(jt, jt, jp), angular_velocity=(0, 0, spin))],
                  [marker("g1", "ground", (0, 0, l)), marker("g2", "ground", (0, 0, -l)),
                   marker("r1", "rotor", (0, 0, l)), marker("r2", "rotor", (0, 0, -l))],
                  [bushing("b1", "g1", "r1", (k, k, k, 0, 0, 0)), bushing("b2", "g2", "r2", (k, k, k, 0, 0, 0))],
                  solver=solver)


def test_spinning_rotor_whirl_frequencies() -> None:
    # Rigid rotor (mass m, transverse and polar inertia Jt, Jp) on two isotropic bearings of
    # stiffness k at +-l, spinning at Omega: the cylindrical modes at sqrt(2 k / m) do not feel the
    # spin; the conical modes solve Jt w^2 -+ Jp Omega w - 2 k l^2 = 0 (Genta, Dynamics of Rotating
    # Systems, 2005, sec. 4.4; Lalanne & Ferraris, Rotordynamics Prediction in Engineering, ch. 2).
    m, jt, jp, k, l, spin = 10.0, 0.5, 0.2, 1.0e6, 0.3, 800.0
    a = assemble(_rigid_rotor(m, jt, jp, k, l, spin))
    analysis = modal_analysis(linearize(a, static_point(a)), 200.0)
    omega = 2 * np.pi * analysis.modes.natural_frequencies_hz  # rad/s, ascending
    root = math.sqrt((jp * spin) ** 2 + 8 * k * l * l * jt)
    backward, forward = (root - jp * spin) / (2 * jt), (root + jp * spin) / (2 * jt)
    cylindrical, axial = math.sqrt(2 * k / m), math.sqrt(2 * k / m)
    # the free spin (0), the cylindrical pair and the axial mode, then the conical pair (here both
    # above sqrt(2 k / m))
    np.testing.assert_allclose(omega, [0.0, cylindrical, cylindrical, axial, backward, forward], rtol=1e-9, atol=1e-9)
    # the lower conical mode whirls against the spin, the higher one with it (forward)
    np.testing.assert_array_equal(analysis.whirl[-2:], [-1, 1])
    # the spin splits the conical pair by Jp Omega / Jt (the wrong kinematics of body-axes
    # increments would put it at (2 Jt - Jp) Omega / Jt instead)
    assert omega[-1] - omega[-2] == pytest.approx(jp * spin / jt, rel=1e-9)


def test_spinning_rotor_frequency_response_with_fewer_outputs_than_inputs() -> None:
    # The rotor of the whirl test pushed along x and along y at r1 (z = l), the y displacement of
    # r2 (z = -l) measured: two inputs, one output (the transposed solution S^T Y = C^T of
    # LinearSystem.frequency_response) with a non-symmetric, gyroscopic S. Closed form (Genta,
    # sec. 4.4, the 4-DOF rigid rotor): y = F_y / (2 k - m w^2); the tilts solve
    # [a, b; -b, a] [theta_x, theta_y] = [M_x, M_y], a = 2 k l^2 - Jt w^2, b = i w Jp Omega, with
    # the moments (M_x, M_y) = (-l F_y, l F_x) of the force at z = l; r2 moves by u_y = y + l theta_x:
    #     u_y / F_x = -b l^2 / (a^2 + b^2)  (the gyroscopic cross response, zero without spin)
    #     u_y / F_y = 1 / (2 k - m w^2) - a l^2 / (a^2 + b^2)
    m, jt, jp, k, l, spin = 10.0, 0.5, 0.2, 1.0e6, 0.3, 800.0
    a = assemble(_rigid_rotor(m, jt, jp, k, l, spin))
    ls = linearize(a, static_point(a), [AnalysisInput("fx", "r1", "force", (1, 0, 0)),
                                        AnalysisInput("fy", "r1", "force", (0, 1, 0))],
                   [AnalysisOutput("uy", "displacement", (0, 1, 0), marker="r2")])
    w = np.array([200.0, 600.0, 1200.0])  # rad/s: below, between and above the conical modes (461, 781)
    h = ls.frequency_response(w)
    tilt, gyro = 2 * k * l * l - jt * w * w, 1j * w * jp * spin
    np.testing.assert_allclose(h[:, 0, 0], -gyro * l * l / (tilt ** 2 + gyro ** 2), rtol=1e-9)
    np.testing.assert_allclose(h[:, 0, 1], 1 / (2 * k - m * w * w) - tilt * l * l / (tilt ** 2 + gyro ** 2), rtol=1e-9)


def test_maxwell_element_dynamic_stiffness() -> None:
    # Spring k in series with a damper c (the series_damper family): the eliminated state gives
    # the dynamic stiffness k c i w / (k + c i w) (closed form of the Maxwell element, e.g.
    # Tschoegl, The Phenomenological Theory of Linear Viscoelastic Behavior, 1989, ch. 3).
    k, c, mass = 2.0e4, 50.0, 1.0
    a = assemble(maxwell_oscillator(k, c, mass))
    ls = linearize(a, static_point(a), [AnalysisInput("f", "m.p", "force", (0, 0, 1))],
                   [AnalysisOutput("z", "displacement", (0, 0, 1), marker="m.p"),
                    AnalysisOutput("F", "force", (0, 0, 1), element="sd")])
    assert ls.states == ("sd.z1",)
    z = ls.coordinates.index("m.z")
    omegas = np.array([1.0, 30.0, k / c, 1.0e4])
    h = ls.frequency_response(omegas)
    for i, omega in enumerate(omegas):
        exact = k * c * 1j * omega / (k + c * 1j * omega)
        element = ls.dynamic_stiffness(omega)[z, z] + omega ** 2 * mass
        assert abs(element - exact) <= 1e-6 * abs(exact)
        # the element's force on the mass per displacement (its output through C_x and C_z): -S_e
        assert abs(h[i, 1, 0] / h[i, 0, 0] + exact) <= 1e-6 * abs(exact)


def test_small_sine_reproduces_the_frequency_response() -> None:
    # A body on three offset, damped bushings under gravity, pushed at an off-centre marker in an
    # oblique direction by a small harmonic force: the steady-state amplitude and phase of a
    # time run (generalised-alpha, harmonic fit over whole periods) against the FRF of the
    # linearisation at the static point (the check of issue 8); translations and rotations couple.
    mass, inertia, k, c = 20.0, diag(0.4, 0.6, 0.8), 2.0e5, 400.0
    freq, amplitude = 17.0, 1.0
    direction = (0.3, -0.2, 1.0)
    mounts = [(0.3, 0.2, -0.1), (-0.3, 0.2, -0.1), (0.0, -0.3, -0.1)]
    markers = [marker("p", "box", (0.25, -0.1, 0.15)), marker("s", "box", (-0.2, 0.15, 0.1))]
    elements = []
    for i, xyz in enumerate(mounts):
        markers += [marker(f"g{i}", "ground", xyz), marker(f"b{i}", "box", xyz)]
        elements.append(bushing(f"mount{i}", f"g{i}", f"b{i}", (k, 1.3 * k, 0.8 * k, 50.0, 50.0, 50.0),
                                (c, c, c, 0.5, 0.5, 0.5)))
    push = load("push", "p", direction, waveform="harmonic", amplitude=amplitude, frequency=freq, ramp_time=0.05)
    s = system([body("box", mass, inertia=inertia)], markers, elements, [push], gravity=(0, 0, -9.81),
               solver=settings(t_end=1.5, step=1e-4, output_rate=2000.0, rho_inf=1.0, initial="static"))
    a = assemble(s)
    point = static_point(a)
    ls = linearize(a, point, [AnalysisInput("push", "p", "force", direction)],
                   [AnalysisOutput("s_y", "displacement", (0.0, 1.0, 0.0), marker="s"),
                    AnalysisOutput("s_z", "displacement", (0.0, 0.0, 1.0), marker="s")])
    # B of a force f at a marker r off the centre of mass: (f, R^T (r x f)) in the body's rows
    f = np.array(direction) / np.linalg.norm(direction)
    rot = _matrix(point.quat[0])
    arm = rot @ np.array([0.25, -0.1, 0.15])
    np.testing.assert_allclose(ls.input_matrix[:, 0], np.concatenate([f, rot.T @ np.cross(arm, f)]), atol=1e-12)
    h = ls.frequency_response(np.array([2 * math.pi * freq]))[0, :, 0] * amplitude  # per N along the unit direction
    r = run(s)
    rot = np.array([_matrix(q) for q in r.quat[:, 0]])
    offset = np.array([-0.2, 0.15, 0.1])
    position = r.pos[:, 0] + np.einsum("nij,j->ni", rot, offset)
    periods = 10  # the last 10 whole periods; the free response (zeta about 0.1 at 16 Hz) has decayed by e^-10
    window = r.t >= r.t[-1] - periods / freq - 1e-9
    for axis, expected in zip((1, 2), h):
        # Re(H e^{i w t}) with the force amplitude sin(w t) = Re(-i e^{i w t})
        measured = harmonic_fit(r.t[window], position[window, axis], 2 * math.pi * freq)
        assert abs(measured - (-1j) * expected) <= 0.01 * abs(expected)


def _matrix(q: np.ndarray) -> np.ndarray:
    return quat_to_matrix(q[None])[0]


def test_steady_state_at_speed_of_a_driven_rotor() -> None:
    # The rotor of the whirl test, now driven through a torsionally stiff, damped coupling by a
    # hub with prescribed rotation: `at: speed=` spins it up and linearises the settled state;
    # the whirl frequencies are those of the closed form at that speed (Genta, sec. 4.4).
    m, jt, jp, k, l = 10.0, 0.5, 0.2, 1.0e6, 0.3
    speed = 2 * math.pi * 7000 / 60  # 7000 rpm
    hub_axis = marker("hub.axis", "hub", (0, 0, 0.5))
    s = system([body("rotor", m, inertia=diag(jt, jt, jp)), body("hub", 1.0, (0, 0, 0.5), inertia=diag(1, 1, 1))],
               [marker("g1", "ground", (0, 0, l)), marker("g2", "ground", (0, 0, -l)),
                marker("r1", "rotor", (0, 0, l)), marker("r2", "rotor", (0, 0, -l)), hub_axis,
                marker("rotor.end", "rotor", (0, 0, 0.5))],
               [bushing("b1", "g1", "r1", (k, k, k, 0, 0, 0)), bushing("b2", "g2", "r2", (k, k, k, 0, 0, 0)),
                bushing("coupling", "hub.axis", "rotor.end", (0, 0, 0, 0, 0, 1.0e4), (0, 0, 0, 0, 0, 40.0))],
               [drive("motor", "hub.axis", "prescribed_rotation", axis=(0.0, 0.0, 1.0), speed=0.0)],
               solver=settings(t_end=1.0, step=1e-4, output_rate=1000.0))
    s = replace(s, analysis=Analysis(at="speed", at_value=speed, at_unit="rad/s", settle=0.3))
    a, point = operating_point(s)
    assert point.t == pytest.approx(0.3)
    spin = point.u[5]  # body-frame angular velocity of the rotor about its axis
    assert spin == pytest.approx(speed, rel=1e-3)
    ls = linearize(a, point)
    eigen = np.linalg.eigvals(ls.state_space()[0])
    frequencies = np.sort(eigen.imag[eigen.imag > 1.0])
    root = math.sqrt((jp * spin) ** 2 + 8 * k * l * l * jt)
    conical = [(root - jp * spin) / (2 * jt), (root + jp * spin) / (2 * jt)]
    torsion = math.sqrt(1.0e4 / jp) * math.sqrt(1 - (40.0 / (2 * math.sqrt(1.0e4 * jp))) ** 2)
    expected = np.sort([math.sqrt(2 * k / m)] * 3 + conical + [torsion])
    np.testing.assert_allclose(frequencies, expected, rtol=5e-3)
    # the conical pair (the two highest modes): the lower whirls against the spin, the higher with it
    np.testing.assert_array_equal(modal_analysis(ls, 200.0).whirl[-2:], [-1, 1])


def test_steady_state_at_a_train_speed_scales_the_initial_motion() -> None:
    # A body gliding along x at 2 m/s (initial motion), held in y and z by a bushing whose x
    # stiffness is zero: `at: speed=18 km/h` scales the motion to 5 m/s; after the settle time
    # the body has moved 5 m/s x 0.2 s further and the vertical mode is sqrt(k / m).
    m, k = 4.0, 1.0e4
    s = system([body("sled", m, velocity=(2.0, 0, 0), inertia=diag(0.1, 0.1, 0.1))],
               [marker("g", "ground"), marker("sled.c", "sled")],
               [bushing("guide", "g", "sled.c", (0, k, k, 100.0, 100.0, 100.0), (0, 1.0, 1.0, 0.1, 0.1, 0.1))],
               solver=settings(t_end=1.0, step=1e-3, output_rate=100.0))
    s = replace(s, analysis=Analysis(at="speed", at_value=5.0, at_unit="m/s", settle=0.2))
    a, point = operating_point(s)
    assert point.label == "speed=18 km/h"
    assert point.u[0] == pytest.approx(5.0, rel=1e-9) and point.pos[0, 0] == pytest.approx(1.0, rel=1e-6)
    ls = linearize(a, point)
    zz = ls.coordinates.index("sled.z")
    assert ls.stiffness[zz, zz] / ls.mass[zz, zz] == pytest.approx(k / m, rel=1e-6)


def test_flexible_rotor_at_rest_against_ross() -> None:
    # The flexible rotor of tests/test_rotor.py (ROSS's rotor_example with isotropic bearings, one
    # FFRF body with 24 Craig-Bampton coordinates): at rest, its first two lateral pairs from ROSS
    # 2.3.0 run_modal are 96.28900 and 296.50049 rad/s (tests/test_rotor.py; modelkit's FFRF meets
    # them to 1.2e-6, the modal truncation). linearize() must see the same modal stiffness, mass
    # and frame-mode coupling.
    from rotor_helpers import flexible_rotor, rotor_body, rotor_shaft

    shaft = rotor_shaft()
    data = rotor_body(shaft)
    a = assemble(flexible_rotor(shaft, data, 0.0), load_flexible=lambda s, b: data)
    ls = linearize(a, static_point(a))
    assert ls.n == 6 + data.n_modes and ls.coordinates[6] == "shaft.q1"
    eigen = np.linalg.eigvals(ls.state_space()[0])
    frequencies = np.sort(eigen.imag[eigen.imag > 1.0])
    for ross in (96.28900, 296.50049):
        close = frequencies[np.abs(frequencies - ross) < 1e-5 * ross]
        assert close.size == 2, (ross, frequencies[:8])


def test_steady_state_at_speed_scales_the_initial_spin() -> None:
    # No drive: the rotor of the whirl test starts spinning at 400 rad/s, which the loadcase's
    # operating channel (speed_of the rotor's marker) reports; `at: speed=` scales the initial
    # motion to 800 rad/s, lets it run and linearises: the whirl frequencies of the closed form
    # at 800 rad/s (Genta, sec. 4.4).
    m, jt, jp, k, l, spin = 10.0, 0.5, 0.2, 1.0e6, 0.3, 800.0
    s = _rigid_rotor(m, jt, jp, k, l, 400.0, solver=settings(t_end=1.0, step=1e-4, output_rate=1000.0))
    s = replace(s, operating=(Operating("rotor_speed", "speed", marker="r1"),),
                analysis=Analysis(at="speed", at_value=spin, at_unit="rad/s", settle=0.05))
    a, point = operating_point(s)
    assert point.u[5] == pytest.approx(spin, rel=1e-9)
    ls = linearize(a, point)
    eigen = np.linalg.eigvals(ls.state_space()[0])
    frequencies = np.sort(eigen.imag[eigen.imag > 1.0])
    root = math.sqrt((jp * spin) ** 2 + 8 * k * l * l * jt)
    expected = np.sort([math.sqrt(2 * k / m)] * 3 + [(root - jp * spin) / (2 * jt), (root + jp * spin) / (2 * jt)])
    np.testing.assert_allclose(frequencies, expected, rtol=5e-3)
    # the conical pair (the two highest modes): the lower whirls against the spin, the higher with it
    np.testing.assert_array_equal(modal_analysis(ls, 200.0).whirl[-2:], [-1, 1])
