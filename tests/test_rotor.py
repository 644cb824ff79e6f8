"""A flexible rotor on two bearings against ROSS: natural frequencies at rest and the
forward/backward whirl split at speed.

The rotor (tests/rotor_helpers.py) is ROSS's `rs.rotor_example()` with isotropic bearings: a
steel shaft of 1.5 m, d = 50 mm (6 Timoshenko elements of 0.25 m), two disks at 0.5 m and 1.0 m,
bearings k = 1e6 N/m at both ends. modelkit models it as ONE flexible body (FFRF, Craig-Bampton,
interfaces: the bearing and disk nodes, fixed-interface modes up to 1000 Hz: 24 modal
coordinates), the disks as point masses of the FE model, the bearings as bushings to ground,
and linearises numerically about the steady spin in coordinates rotating with it
(rotor_helpers.linearise): the check of the kernels. The product path (operating point at speed,
modelkit.linear.linearize in non-rotating coordinates, modal analysis, Campbell) meets the same
numbers in tests/test_spin.py.

Reference: ROSS (PyPI `ross-rotordynamics`) version 2.3.0, run once by hand (ROSS is not
needed to run this test); the model, exactly:

    import numpy as np, ross as rs
    st = rs.materials.steel                      # E = 2.11e11 Pa, G_s = 8.12e10 Pa, rho = 7810 kg/m^3
    shaft = [rs.ShaftElement(0.25, idl=0.0, odl=0.05, material=st, shear_effects=True,
                             rotary_inertia=True, gyroscopic=True) for _ in range(6)]
    # = DiskElement.from_geometry(n, material=st, width=0.07, i_d=0.05, o_d=0.28) of rotor_example
    disks = [rs.DiskElement(n=n, m=32.58972765304033, Id=0.17808928257067666,
                            Ip=0.32956362089137037) for n in (2, 4)]
    # rotor_example has kyy = 0.8e6; here both radial directions 1e6 N/m (isotropic), no damping
    bearings = [rs.BearingElement(n, kxx=1e6, kyy=1e6, cxx=0.0, cyy=0.0) for n in (0, 6)]
    rotor = rs.Rotor(shaft, disks, bearings)
    for rpm in (0, 2000, 5000):
        modal = rotor.run_modal(rpm * np.pi / 30, num_modes=12)
        print(rpm, modal.wd[:4], modal.whirl_direction()[:4])   # wn == wd (undamped)

(with plotly < 6: ROSS 2.3.0 does not import with plotly 6). Its axial and torsional DOF are
free (kzz = 0); modelkit holds the axial motion with 1e6 N/m per bearing (axial mode 150.5
rad/s, not lateral, left out) and leaves the torsion free (the free spin, left out).

Result, rad/s (modelkit as of this test's writing; direction from the whirl sense):

    speed     mode           ROSS 2.3.0     modelkit FFRF
    0 rpm     1st pair       96.28900 (2)   96.28900 (2)
              2nd pair      296.50049 (2)  296.50085 (2)
    2000 rpm  1st backward   95.82709       95.82709
              1st forward    96.73801       96.73800      split 0.91091 vs 0.91091
              2nd backward  289.54571      289.54561
              2nd forward   303.38328      303.38345      split 13.83757 vs 13.83784
    5000 rpm  1st backward   95.10937       95.10933
              1st forward    97.38805       97.38801      split 2.27868 vs 2.27867
              2nd backward  279.02770      279.02573
              2nd forward   313.52766      313.52620      split 34.49996 vs 34.50047

At rest the two agree to 1.2e-6 (the same Timoshenko element; the residue is the modal truncation
at 1000 Hz, 1e-10 with all fixed-interface modes); at speed to 7e-6 and the whirl splits to 2e-5.
The linearisation itself is checked on a rigid rotor (exact Euler equations in modelkit) against
the closed form, at speed.

What the split needs from the floating-frame formulation (modelkit/flex/invariants.py): the
disks' inertia turns with their nodes, which a mass matrix cannot express, so the disks are
declared as rigid inertias at their nodes (FEModel.node_inertia; beam.py does it for point masses
and beam sections): their co-rotating gyroscopic coupling is (2 I_d - I_p) Omega, not the
2 I_d Omega of the mass matrix alone (without it the first pair does not split at all); and the
spin softening Omega^2 H of the modal equations (first order in q there) raises or lowers the
pairs by 3.6 % at 2000 rpm and 17 % at 5000 rpm when left out.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotor_helpers import (
    BEARING_K,
    LENGTH,
    flexible_whirl,
    linearise,
    rigid_motion,
    rigid_rotor,
    rotor_body,
    rotor_shaft,
    rpm,
    whirl_modes,
)

from modelkit.mbs.assembly import assemble

# ROSS 2.3.0, run_modal(speed).wd of the model above, rad/s
ROSS_AT_REST = [96.28899977, 96.28899977, 296.50048532, 296.50048532]
ROSS_AT_SPEED = {  # rpm: ((1st backward, 1st forward), (2nd backward, 2nd forward))
    2000.0: ((95.82709422, 96.73800929), (289.54571275, 303.38328479)),
    5000.0: ((95.10936769, 97.38805427), (279.02770068, 313.52765545)),
}

@pytest.fixture(scope="module")
def rotor():
    shaft = rotor_shaft()
    return shaft, rotor_body(shaft)


def test_rotor_model_matches_the_ross_model(rotor) -> None:
    """The FE model is ROSS's: 7 nodes, disks at nodes 3 and 5, total mass of ROSS's rotor."""
    shaft, body = rotor
    assert shaft.fe.node_ids.size == 7 and (shaft.node("disk0"), shaft.node("disk1")) == (3, 5)
    assert body.mass == pytest.approx(88.18180401658343, rel=1e-12)  # ROSS 2.3.0 rotor.m
    assert body.n_modes == 24  # 24 boundary DOF + 6 fixed-interface modes - 6 rigid-body modes
    com = body.first_moment / body.mass
    np.testing.assert_allclose(com, [LENGTH / 2, 0.0, 0.0], atol=1e-12)


def test_natural_frequencies_at_rest_agree_with_ross(rotor) -> None:
    shaft, body = rotor
    modes = flexible_whirl(shaft, body, 0.0)
    frequencies = [m.frequency for m in modes[:4]]
    np.testing.assert_allclose(frequencies, ROSS_AT_REST, rtol=1e-5)
    # each pair is repeated by symmetry (whirl directions mean nothing at rest)
    assert frequencies[1] - frequencies[0] < 1e-6 * frequencies[0]
    assert frequencies[3] - frequencies[2] < 1e-6 * frequencies[2]


@pytest.mark.parametrize("speed_rpm", [2000.0, 5000.0])
def test_linearisation_reproduces_a_rigid_rotor(rotor, speed_rpm: float) -> None:
    """The same rotor with a rigid shaft (modelkit rigid body, exact Euler equations) on the same
    bearings: cylindrical whirl sqrt(2 k / m) (no gyroscopic effect) and conical whirl
    Id w^2 -/+ Ip Omega w - k L^2 / 2 = 0 (forward: -, backward: +), with the rotor's own mass,
    centre of mass and inertia. Checks the linearisation and the whirl directions at speed."""
    _, body = rotor
    mass = body.mass
    com = body.first_moment / body.mass
    j_c = body.inertia - mass * (com @ com * np.eye(3) - np.outer(com, com))
    i_p, i_d = j_c[0, 0], j_c[1, 1]
    spin = rpm(speed_rpm)
    assembly = assemble(rigid_rotor(mass, com[0], i_p, i_d, spin))
    modes = whirl_modes(linearise(assembly, spin), spin, rigid_motion(com[0]))
    # four whirls; the axial mode (sqrt(2 k_axial / m), the same frequency here) is not one of them
    assert len(modes) == 4 and all(m.circularity > 1 - 1e-6 for m in modes)
    cylindrical = math.sqrt(2 * BEARING_K / mass)
    root = math.sqrt((i_p * spin) ** 2 + 4 * i_d * BEARING_K * LENGTH**2 / 2)
    forward = sorted(m.frequency for m in modes if m.direction == "forward")
    backward = sorted(m.frequency for m in modes if m.direction == "backward")
    np.testing.assert_allclose(forward, [cylindrical, (i_p * spin + root) / (2 * i_d)], rtol=1e-7)
    np.testing.assert_allclose(backward, [cylindrical, (-i_p * spin + root) / (2 * i_d)], rtol=1e-7)


@pytest.mark.parametrize("speed_rpm", sorted(ROSS_AT_SPEED))
def test_whirl_split_at_speed_agrees_with_ross(rotor, speed_rpm: float) -> None:
    shaft, body = rotor
    modes = flexible_whirl(shaft, body, speed_rpm)
    assert all(m.circularity > 0.99 for m in modes[:4])  # circular orbits: an axisymmetric rotor
    for pair, (ross_backward, ross_forward) in enumerate(ROSS_AT_SPEED[speed_rpm]):
        backward = [m.frequency for m in modes if m.direction == "backward"][pair]
        forward = [m.frequency for m in modes if m.direction == "forward"][pair]
        assert backward == pytest.approx(ross_backward, rel=1e-4), (pair, backward, ross_backward)
        assert forward == pytest.approx(ross_forward, rel=1e-4), (pair, forward, ross_forward)
        assert forward - backward == pytest.approx(ross_forward - ross_backward, rel=1e-3), (
            pair, forward - backward, ross_forward - ross_backward)
