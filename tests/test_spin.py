"""Spinning flexible bodies through the product path (operating point `at: speed=`, linearize,
modal analysis, Campbell over speed): inertial whirl frequencies and whirl directions of the FFRF
rotor of tests/rotor_helpers.py against ROSS 2.3.0, and the rotation generator of its modes.

Reference: ROSS 2.3.0 `run_modal(speed).wd` and `whirl_direction()` of ROSS's rotor_example with
isotropic bearings, the script and the table in tests/test_rotor.py's docstring (ROSS_AT_REST,
ROSS_AT_SPEED there; modelkit's own rotating-frame linearisation of that test meets them to 7e-6).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import h5py
import numpy as np
import pytest

from rotor_helpers import DISKS, flexible_rotor, rotor_body, rotor_shaft, rpm
from test_rotor import ROSS_AT_REST, ROSS_AT_SPEED

from modelkit.flex.body_file import write_flexible_body
from modelkit.flex.invariants import skew
from modelkit.linear.frequency_response import export_state_space
from modelkit.linear.linearize import coordinate_names, linearize
from modelkit.linear.modal_analysis import modal_analysis
from modelkit.linear.modal_study import modal_study
from modelkit.linear.operating_point import operating_point, static_point
from modelkit.linear.spin import spinning_bodies
from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import Analysis

# ROSS 2.3.0, the model of tests/test_rotor.py's docstring with ROSS's own rotor_example bearings
# (kxx = 1e6, kyy = 0.8e6 N/m: anisotropic), run once by hand:
#     bearings = [rs.BearingElement(n, kxx=1e6, kyy=0.8e6, cxx=0.0, cyy=0.0) for n in (0, 6)]
#     modal = rs.Rotor(shaft, disks, bearings).run_modal(rpm * np.pi / 30, num_modes=12)
#     print(modal.wd[:4], modal.whirl_direction()[:4])
# wd (rad/s) of the first four lateral modes; whirl of the first two: Backward, Forward at speed
# (the next two are 'Mixed' in ROSS: elliptic orbits whose sense changes along the shaft)
ROSS_ANISOTROPIC = {
    0.0: (91.79655318, 96.28899977, 274.56594513, 296.50048532),
    2000.0: (91.75386174, 96.31965975, 272.48956918, 298.52249305),
    5000.0: (91.53837345, 96.47199347, 264.73277433, 305.9973867),
}
FMAX_HZ = 60.0  # the first two lateral pairs (<= 314 rad/s = 50 Hz)
AXIAL = 150.52  # rad/s: the axial mode on the 1e6 N/m axial bearing springs (no lateral motion; ROSS has none)
SETTLE_S = 0.0215  # no damping, no load: the rotor started at its spin stays in its steady state; it has
# turned by 4.50 rad at 2000 rpm and 11.26 rad at 5000 rpm (other angles: the Campbell tracking must align them)


@pytest.fixture(scope="module")
def rotor(tmp_path_factory):
    """The FFRF rotor as a scenario would give it: its body file in a kit folder, an initial
    spin of 1 rad/s about x that `at: speed=` scales."""
    shaft = rotor_shaft()
    body = rotor_body(shaft)
    kit = tmp_path_factory.mktemp("rotor_kit")
    write_flexible_body(kit / "rotor.h5", body)
    return shaft, body, replace(flexible_rotor(shaft, body, 1.0), kit_root=str(kit))


def _at_speed(system, speed_rpm: float):
    analysis = Analysis(type="modal", at="speed", at_value=rpm(speed_rpm), at_unit="rad/s", settle=SETTLE_S)
    assembly, point = operating_point(replace(system, analysis=analysis))
    return linearize(assembly, point)


def _lateral(omega: np.ndarray, whirl: np.ndarray, direction: int) -> np.ndarray:
    return np.sort(omega[(whirl == direction) & (omega > 1.0) & (np.abs(omega - AXIAL) > 1.0)])


def test_at_rest_the_pairs_of_ross(rotor) -> None:
    _, _, system = rotor
    linear = _at_speed(system, 0.0)
    analysis = modal_analysis(linear, FMAX_HZ)
    omega = 2 * np.pi * analysis.modes.natural_frequencies_hz
    assert linear.spinning == () and np.all(analysis.whirl == 0)
    np.testing.assert_allclose(_lateral(omega, analysis.whirl, 0), ROSS_AT_REST, rtol=2e-5)


@pytest.mark.parametrize("speed_rpm", sorted(ROSS_AT_SPEED))
def test_whirl_at_speed_through_the_product_path_agrees_with_ross(rotor, speed_rpm: float, tmp_path: Path) -> None:
    # operating point at: speed= (the initial spin scaled, settled by the time integration, the
    # shaft turned by 4 to 10 rad at the operating instant), linearize, complex modes
    _, _, system = rotor
    linear = _at_speed(system, speed_rpm)
    assert linear.frequency_frame == "inertial"
    (spin,) = linear.spinning
    assert spin.body == "shaft" and spin.axisymmetric
    assert spin.speed == pytest.approx(rpm(speed_rpm), rel=1e-9)
    np.testing.assert_allclose(spin.axis, [1.0, 0.0, 0.0], atol=1e-9)
    analysis = modal_analysis(linear, FMAX_HZ)
    omega = 2 * np.pi * analysis.modes.natural_frequencies_hz
    (first_b, first_f), (second_b, second_f) = ROSS_AT_SPEED[speed_rpm]
    # each ROSS frequency with ROSS's whirl direction; modelkit's modal truncation: 7e-6
    np.testing.assert_allclose(_lateral(omega, analysis.whirl, -1), [first_b, second_b], rtol=2e-5)
    np.testing.assert_allclose(_lateral(omega, analysis.whirl, +1), [first_f, second_f], rtol=2e-5)
    # the axial mode and the free spin do not whirl
    assert np.all(analysis.whirl[(omega < 1.0) | (np.abs(omega - AXIAL) < 1.0)] == 0)
    # the split (forward - backward) of the first pair, 0.911 rad/s at 2000 rpm, to 1e-3
    forward, backward = _lateral(omega, analysis.whirl, +1), _lateral(omega, analysis.whirl, -1)
    assert forward[0] - backward[0] == pytest.approx(first_f - first_b, rel=1e-3)
    # the exported state space (`modelkit linearize --export`) says so and has the same eigenvalues
    exported = np.load(export_state_space(linear, tmp_path / "ss.npz"))
    assert str(exported["frequency_frame"]) == "inertial"
    eigen = np.linalg.eigvals(exported["A"]).imag
    for ross in (first_b, first_f, second_b, second_f):
        assert np.min(np.abs(eigen - ross)) < 2e-5 * ross


@pytest.mark.parametrize("speed_rpm", sorted(ROSS_ANISOTROPIC))
def test_anisotropic_bearings_at_speed_agree_with_ross(rotor, speed_rpm: float) -> None:
    # the rotor in non-rotating coordinates takes any supports: with ROSS's own bearings (0.8e6 N/m
    # along one direction) the model is still time invariant (a rotating frame would not be)
    shaft, body, system = rotor
    linear = _at_speed(replace(flexible_rotor(shaft, body, 1.0, bearing_k_z=0.8e6), kit_root=system.kit_root),
                       speed_rpm)
    analysis = modal_analysis(linear, FMAX_HZ)
    omega = 2 * np.pi * analysis.modes.natural_frequencies_hz
    lateral = (omega > 1.0) & (np.abs(omega - AXIAL) > 1.0)
    np.testing.assert_allclose(omega[lateral], ROSS_ANISOTROPIC[speed_rpm], rtol=2e-5)
    if speed_rpm > 0:
        assert list(analysis.whirl[lateral][:2]) == [-1, 1]


def test_campbell_over_speed_tracks_the_ross_whirls(rotor, tmp_path: Path) -> None:
    # `analysis: campbell: speeds` through the modal study: an operating point at each speed,
    # the modes tracked by MAC from speed to speed, the whirl directions, the file and the PNG
    _, _, system = rotor
    speeds_rpm = (0.0, 2000.0, 5000.0)
    analysis = Analysis(type="modal", at="speed", at_value=0.0, at_unit="rad/s", settle=SETTLE_S,
                        campbell_speeds=tuple(rpm(s) for s in speeds_rpm), campbell_unit="rad/s")
    study = modal_study(replace(system, analysis=analysis), tmp_path / "rotor.modes.h5", fmax_hz=FMAX_HZ)
    data = study.campbell
    assert (tmp_path / "rotor.modes.campbell.png").stat().st_size > 5000
    omega = 2 * np.pi * data.frequencies_hz
    lateral = [k for k in range(omega.shape[1]) if np.all(omega[:, k] > 1.0) and abs(omega[0, k] - AXIAL) > 1.0]
    assert len(lateral) == 4
    np.testing.assert_allclose(np.sort(omega[0, lateral]), ROSS_AT_REST, rtol=2e-5)
    for row, speed in enumerate(speeds_rpm[1:], start=1):
        (first_b, first_f), (second_b, second_f) = ROSS_AT_SPEED[speed]
        for k in lateral:
            expected = {-1: (first_b, second_b), 1: (first_f, second_f)}[int(data.whirl[row, k])]
            assert min(abs(omega[row, k] - e) / e for e in expected) < 2e-5, (speed, omega[row, k])
        assert sorted(data.whirl[row, lateral]) == [-1, -1, 1, 1]
    # each track keeps its shape from 2000 to 5000 rpm: its direction, and its frequency moves
    # the way ROSS's does (backward down, forward up)
    for k in lateral:
        assert data.whirl[1, k] == data.whirl[2, k]
        assert np.sign(omega[2, k] - omega[1, k]) == data.whirl[1, k]
    with h5py.File(tmp_path / "rotor.modes.h5") as f:
        np.testing.assert_array_equal(f["modes/campbell/whirl"][:], data.whirl)
        assert f["modes"].attrs["frequency_frame"] == "inertial"


def test_the_generator_turns_the_mode_shapes(rotor) -> None:
    # L is identified from the bearing nodes (the marker nodes) alone; turned about the shaft
    # axis, the shapes of the disk nodes, which it never saw, must turn as vectors: phi L = a x phi
    # (the rotor is axisymmetric). L is skew in the mass metric and keeps the
    # modal stiffness (a turned mode is a mode of the same frequency).
    shaft, body, system = rotor
    assembly = assemble(flexible_rotor(shaft, body, 300.0), load_flexible=lambda s, b: body)
    (spin,) = spinning_bodies(assembly, static_point(assembly))
    modal = spin.generator[6:, 6:]
    a = skew(np.array([1.0, 0.0, 0.0]))
    for name in DISKS:
        phi = body.phi[body.node_index(shaft.node(name))]
        np.testing.assert_allclose(phi[:3] @ modal, a @ phi[:3], atol=1e-9 * np.abs(phi).max())
        np.testing.assert_allclose(phi[3:] @ modal, a @ phi[3:], atol=1e-9 * np.abs(phi).max())
    np.testing.assert_allclose(body.m_qq @ modal, -(body.m_qq @ modal).T, atol=1e-12)
    np.testing.assert_allclose(body.k_qq @ modal, -(body.k_qq @ modal).T, atol=1e-9 * np.abs(body.k_qq).max())


def test_a_disk_of_unequal_diametral_inertias_is_not_axisymmetric() -> None:
    # one disk with I_y = 1.3 I_z: the bending pairs split and the body does not turn into itself
    # about its axis, so its model is that of the operating instant (flagged)
    shaft = rotor_shaft(disk0_iy_factor=1.3)
    body = rotor_body(shaft)
    assembly = assemble(flexible_rotor(shaft, body, 300.0), load_flexible=lambda s, b: body)
    (spin,) = spinning_bodies(assembly, static_point(assembly))
    assert not spin.axisymmetric
    # the same rotor with equal inertias is
    shaft = rotor_shaft()
    body = rotor_body(shaft)
    assembly = assemble(flexible_rotor(shaft, body, 300.0), load_flexible=lambda s, b: body)
    assert spinning_bodies(assembly, static_point(assembly))[0].axisymmetric


def test_whirl_directions_of_a_rigid_rotor_whose_axis_is_the_global_y() -> None:
    # A rigid rotor (m, Jt, Jp about its body z) on two isotropic bearings k at +s1 and -s2 from its
    # centre of mass, its body z turned onto the global y (as the drive unit's shafts): the
    # translations of the linear model are global, its rotation increments in the body axes. Its
    # circular whirls at w solve, with the stiffness of the bearings k_tt = 2 k, k_tr = k (s1 - s2),
    # k_rr = k (s1^2 + s2^2) (Lalanne & Ferraris, Rotordynamics Prediction in Engineering, 1998,
    # ch. 2; Genta, Dynamics of Rotating Systems, 2005, ch. 4, the 4-DOF rigid rotor):
    #     (k_tt - m w^2) (k_rr - Jt w^2 + sigma Jp Omega w) - k_tr^2 = 0,
    # sigma = +1 for a forward whirl, -1 for a backward one (w > 0). With s1 != s2 translation and
    # tilt couple, so all four whirls split with the speed and each has one direction.
    from dynamics_helpers import body, bushing, diag, marker, system

    m, jt, jp, k, s1, s2, spin = 12.0, 0.4, 0.25, 1.0e6, 0.3, 0.15, 900.0
    turn = ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, -1.0, 0.0))  # body z -> global y
    rotor = body("rotor", m, inertia=diag(jt, jt, jp), rotation=turn, angular_velocity=(0.0, spin, 0.0))
    stiffness = (k, 1.7 * k, k, 0.0, 0.0, 0.0)  # global x, y (axial), z
    s = system([rotor], [marker("g1", "ground", (0, s1, 0)), marker("g2", "ground", (0, -s2, 0)),
                         marker("r1", "rotor", (0, 0, s1)), marker("r2", "rotor", (0, 0, -s2))],
               [bushing("b1", "g1", "r1", stiffness), bushing("b2", "g2", "r2", stiffness)])
    assembly = assemble(s)
    linear = linearize(assembly, static_point(assembly))
    (spun,) = linear.spinning
    np.testing.assert_allclose(spun.axis, [0.0, 1.0, 0.0], atol=1e-12)
    assert spun.speed == pytest.approx(spin, rel=1e-12) and spun.axisymmetric
    analysis = modal_analysis(linear, 1000.0)
    omega = 2 * np.pi * analysis.modes.natural_frequencies_hz
    k_tt, k_tr, k_rr = 2 * k, k * (s1 - s2), k * (s1 ** 2 + s2 ** 2)
    for sigma in (1, -1):
        # (k_tt - m w^2)(k_rr - Jt w^2 + sigma Jp W w) - k_tr^2 as a polynomial in w
        poly = np.polymul([-m, 0.0, k_tt], [-jt, sigma * jp * spin, k_rr]) - np.array([0, 0, 0, 0, k_tr ** 2])
        roots = np.sort([r.real for r in np.roots(poly) if abs(r.imag) < 1e-9 * abs(r) and r.real > 0])
        assert len(roots) == 2
        np.testing.assert_allclose(np.sort(omega[analysis.whirl == sigma]), roots, rtol=1e-6)
    # the axial mode sqrt(2 1.7 k / m) and the free spin have none
    assert np.sort(omega[analysis.whirl == 0]) == pytest.approx([0.0, math.sqrt(3.4 * k / m)], rel=1e-6, abs=1e-9)


def test_the_bundled_timoshenko_shafts_spin_as_axisymmetric_bodies() -> None:
    # The drive unit's pinion and wheel shafts as Timoshenko beams (components/shaft/timoshenko:
    # seat packages as rigid disks on the beam's nodes, Craig-Bampton), spinning about their beam
    # axis (body x, the global y of the drive unit): each is found axisymmetric, so its modal
    # coordinates are turned into non-rotating ones, and its mode generator turns the shapes of
    # every stored node on the axis as vectors (Phi L = a x Phi) and is skew in the modal mass
    from test_timoshenko_shaft import _body, _resolve

    from modelkit.linear.operating_point import OperatingPoint

    system = _resolve(["unit.*shaft=timoshenko"], [])
    assembly = assemble(system)
    u = np.zeros(6 * assembly.n_bodies + assembly.n_modal)
    paths = ("unit.pinion_shaft.shaft", "unit.wheel_shaft.shaft")
    for path, speed in zip(paths, (400.0, 120.0)):
        u[6 * assembly.body_paths.index(path) + 3] = speed  # body x: the beam axis
    point = OperatingPoint(0.0, assembly.pos0, assembly.quat0, np.zeros(assembly.n_modal), u, assembly.z0)
    spinning = {s.body: s for s in spinning_bodies(assembly, point)}
    assert sorted(spinning) == sorted(paths)
    a = skew(np.array([1.0, 0.0, 0.0]))
    for path in paths:
        spin = spinning[path]
        assert spin.axisymmetric
        np.testing.assert_allclose(np.abs(spin.axis), [0.0, 1.0, 0.0], atol=1e-12)
        _, body = _body(system, path)
        rows = np.flatnonzero([c.startswith(path + ".q") for c in coordinate_names(assembly)])
        modal = spin.generator[np.ix_(rows, rows)]
        for phi in body.phi:
            np.testing.assert_allclose(phi[:3] @ modal, a @ phi[:3], atol=1e-8 * np.abs(body.phi).max())
            np.testing.assert_allclose(phi[3:] @ modal, a @ phi[3:], atol=1e-8 * np.abs(body.phi).max())
        np.testing.assert_allclose(body.m_qq @ modal, -(body.m_qq @ modal).T, atol=1e-10)
