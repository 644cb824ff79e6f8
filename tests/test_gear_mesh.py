"""Gear mesh: ISO 21771 geometry, ISO 6336-1 stiffness and the sliced mesh kernel.

Reference numbers come from outside the code: a hand calculation of the ISO 6336-1 formula
chain (written out below), ISO/TR 6336-30:2017 example 1, the closed-form contact ratio of a
standard pair, the kit's documented centre distances (docs/kit-format.md) and closed forms of
the slice model (uniform or linear load over the face). Kernel checks build the marker and body
arrays by hand: two gear bodies (rows 0, 1) and the ground (row 2), pinion centre at the origin,
wheel centre at (a_w, 0, 0), both axes along global z unless a test turns them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from modelkit.mbs.forces import N_VALUES
from modelkit.mbs.elements import gear_mesh as gm
from modelkit.mbs.families import FAMILIES
from modelkit.mbs.gear_geometry import GearPair, basic_rack_factor, involute, inverse_involute
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.rotations import exp_tuple

DEG = math.pi / 180.0
E_T = np.array([0.0, 1.0, 0.0])  # e_t = z x e_c for e_c = x


# ---------------------------------------------------------------------------------------------
# Geometry and ISO 6336-1 stiffness
# ---------------------------------------------------------------------------------------------

def test_iso6336_single_and_mesh_stiffness_of_a_standard_spur_pair() -> None:
    """m = 4 mm, z = 20/40, alpha = 20 deg, b = 40 mm, x = 0, steel, by hand (ISO 6336-1 method B):

    z_n = z (beta = 0): 20, 40
    q' = 0.04723 + 0.15551/20 + 0.25791/40 = 0.04723 + 0.0077755 + 0.0064478 = 0.061453 mm um/N
    c'_th = 1/q' = 16.2725 N/(mm um)
    C_M = 0.8, C_R = 1, C_B = [1 + 0.5 (1.2 - 1.25)] [1 - 0.02 (20 - 20)] = 0.975, cos(beta) = 1
    c' = 16.2725 * 0.8 * 0.975 = 12.6926 N/(mm um)
    r_a = 44, 84 mm; r_b = 40 cos 20 = 37.5877, 80 cos 20 = 75.1754 mm; a = 120 mm
    g_alpha = sqrt(44^2 - 37.5877^2) + sqrt(84^2 - 75.1754^2) - 120 sin 20
            = 22.8727 + 37.4788 - 41.0424 = 19.3091 mm; p_bt = 4 pi cos 20 = 11.8085 mm
    eps_alpha = 1.63519; c_gamma = 12.6926 (0.75 * 1.63519 + 0.25) = 18.7392 N/(mm um)
    """
    g = GearPair(20, 40, 4e-3, 20 * DEG, 0.0, 40e-3)
    assert g.theoretical_single_stiffness() / 1e9 == pytest.approx(16.2725, rel=1e-4)
    assert basic_rack_factor(1.25, 20 * DEG) == pytest.approx(0.975, rel=1e-12)
    assert g.single_stiffness() / 1e9 == pytest.approx(12.6926, rel=1e-4)
    assert g.path_of_contact == pytest.approx(19.3091e-3, rel=1e-4)
    assert g.base_pitch == pytest.approx(11.8085e-3, rel=1e-4)
    assert g.transverse_contact_ratio == pytest.approx(1.63519, rel=1e-4)
    assert g.mesh_stiffness() / 1e9 == pytest.approx(18.7392, rel=1e-4)
    assert g.working_centre_distance == pytest.approx(0.120, rel=1e-12)


def test_iso6336_helical_example_of_iso_tr_6336_30() -> None:
    """ISO/TR 6336-30:2017, example 1 (values as tabulated in gfsReboucas/Drivetrain, MATISO_6336.m):
    m_n = 8 mm, alpha_n = 20 deg, z = 17/103, b = 100 mm, x = 0.145/0, beta = 15.8 deg,
    a_w = 500 mm, basic rack D (h_fP = 1.4 m_n): z_n1 = 18.905, z_n2 = 114.543,
    c'_th = 17.8558, c' = 12.3705, c_gamma_alpha = 17.4648 N/(mm um)."""
    g = GearPair(17, 103, 8e-3, 20 * DEG, 15.8 * DEG, 100e-3, 0.145, 0.0, dedendum_coefficient=1.4,
                 centre_distance=0.500)
    zn1, zn2 = g.virtual_teeth
    assert zn1 == pytest.approx(18.905, rel=1e-4)
    assert zn2 == pytest.approx(114.543, rel=1e-4)
    assert g.theoretical_single_stiffness() / 1e9 == pytest.approx(17.8558, rel=1e-4)
    assert g.single_stiffness() / 1e9 == pytest.approx(12.3705, rel=1e-4)
    assert g.mesh_stiffness() / 1e9 == pytest.approx(17.4648, rel=1e-3)
    # the profile shift x1 + x2 = 0.145 opens the centre distance to the example's 500 mm
    assert GearPair(17, 103, 8e-3, 20 * DEG, 15.8 * DEG, 100e-3, 0.145).working_centre_distance == \
        pytest.approx(0.500, abs=5e-6)


@pytest.mark.parametrize("z1, z2", [(12, 30), (20, 40), (25, 62), (40, 40)])
def test_contact_ratio_of_standard_spur_pairs_against_the_closed_form(z1: int, z2: int) -> None:
    """x = 0, h_a = m: eps_alpha = [sqrt((z1 + 2)^2 - (z1 cos a)^2) + sqrt((z2 + 2)^2 - (z2 cos a)^2)
    - (z1 + z2) sin a] / (2 pi cos a) (module-free, ISO 21771 with r_a = m (z + 2) / 2)."""
    a = 20 * DEG
    closed = (math.sqrt((z1 + 2) ** 2 - (z1 * math.cos(a)) ** 2) + math.sqrt((z2 + 2) ** 2 - (z2 * math.cos(a)) ** 2)
              - (z1 + z2) * math.sin(a)) / (2 * math.pi * math.cos(a))
    g = GearPair(z1, z2, 3e-3, a, 0.0, 30e-3)
    assert g.transverse_contact_ratio == pytest.approx(closed, rel=1e-12)
    assert g.overlap_ratio == 0.0


def test_helical_geometry_and_the_kit_centre_distances() -> None:
    """inv(20 deg) = 0.014904 (involute tables); eps_beta = b sin(beta) / (pi m_n); the drive unit's
    stages sit at 185.167 mm and 286.254 mm (docs/kit-format.md, "Conventions", to 1 um)."""
    assert involute(20 * DEG) == pytest.approx(0.014904, abs=5e-7)
    assert inverse_involute(involute(27.3 * DEG)) == pytest.approx(27.3 * DEG, rel=1e-13)
    g1 = GearPair(25, 62, 4e-3, 20 * DEG, 20 * DEG, 70e-3)
    g2 = GearPair(23, 56, 7e-3, 20 * DEG, 15 * DEG, 90e-3)
    assert g1.working_centre_distance == pytest.approx(0.185167, abs=1e-6)
    assert g2.working_centre_distance == pytest.approx(0.286254, abs=1e-6)
    assert g1.overlap_ratio == pytest.approx(0.070 * math.sin(20 * DEG) / (math.pi * 0.004), rel=1e-12)
    # tan(beta_b) / p_bt = sin(beta) / (pi m_n): the stagger over the face equals eps_beta
    assert 0.070 * math.tan(g1.base_helix_angle) / g1.base_pitch == pytest.approx(g1.overlap_ratio, rel=1e-12)


# ---------------------------------------------------------------------------------------------
# Kernel fixtures
# ---------------------------------------------------------------------------------------------

class Tables:
    def __init__(self) -> None:
        self.xs, self.ys = [0.0], [0.0]

    def add(self, rows, strictly_increasing: bool = False) -> tuple[float, float]:
        if rows is None:
            return 0.0, 0.0
        start = len(self.xs)
        self.xs += [float(r[0]) for r in rows]
        self.ys += [float(r[1]) for r in rows]
        return float(start), float(len(rows))


def properties(**given) -> dict:
    """Family defaults (what resolution fills in) and a spur pair m = 4 mm, z = 20/40, b = 40 mm."""
    spec = FAMILIES["gear_mesh"]
    p = {n: s.default for n, s in spec.properties.items() if not s.required and s.default is not None}
    p.update(teeth_pinion=20, teeth_wheel=40, normal_module=4e-3, face_width=40e-3, damping_ratio=0.0)
    p.update(given)
    return p


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def rot(axis, angle: float) -> np.ndarray:
    v = np.asarray(axis, dtype=float) * angle
    return np.array(exp_tuple(v[0], v[1], v[2])).reshape(3, 3)


class Mesh:
    """One gear mesh between two hand-built bodies; marker offsets from the COMs along the axes."""

    def __init__(self, props: dict, offsets=(0.0, 0.0), frame=np.eye(3), origin=np.zeros(3),
                 inertias=(None, None)) -> None:
        self.props = props
        self.g = gm.geometry(props)
        self.a = self.g.working_centre_distance
        self.frame, self.origin = np.asarray(frame, dtype=float), np.asarray(origin, dtype=float)
        self.offsets = offsets
        self.markers = Markers(np.array([0, 1]), np.array([[0, 0, offsets[0]], [0, 0, offsets[1]]], dtype=float),
                               np.tile(np.eye(3), (2, 1, 1)))
        tables = Tables()
        centres = [self.origin, self.origin + self.frame @ np.array([self.a, 0.0, 0.0])]
        self.params = np.array([gm.pack(props, (centres[0], self.frame), (centres[1], self.frame), tables.add,
                                        *inertias)])
        self.xs, self.ys = np.array(tables.xs), np.array(tables.ys)
        self.groups = (np.array([0]), np.array([1]), self.params, np.array([0]))

    def bodies(self, r1=np.eye(3), r2=np.eye(3), d2=np.zeros(3), d1=np.zeros(3), v=np.zeros((2, 3)),
               w=np.zeros((2, 3))) -> BodyStates:
        """Gear rotations r (in the mesh frame, about the gear centres), centre displacements d and
        velocities (of the marker points) v, angular velocities w, all in the mesh frame."""
        f, o = self.frame, self.origin
        rot_ = np.zeros((3, 3, 3))
        pos, vel, omega = np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3))
        for b, (r, c) in enumerate(((r1, np.zeros(3) + d1), (r2, np.array([self.a, 0.0, 0.0]) + d2))):
            r_g = f @ r  # body axes: the mesh frame turned by r (given in the mesh frame)
            rot_[b] = r_g
            pos[b] = o + f @ c - r_g @ np.array([0.0, 0.0, self.offsets[b]])  # COM below the marker
            omega[b] = f @ w[b]
            vel[b] = f @ v[b] - np.cross(omega[b], r_g @ np.array([0.0, 0.0, self.offsets[b]]))
        rot_[2] = np.eye(3)
        return BodyStates(pos, rot_, vel, omega, np.zeros((3, 3)), np.zeros((3, 3)))

    def load(self, bodies: BodyStates) -> tuple[np.ndarray, np.ndarray]:
        """(force, torque about the wheel marker) on the wheel, in the mesh frame."""
        ef, et, ev = np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, N_VALUES))
        gm.forces(*self.groups, self.markers, bodies, self.xs, self.ys, ef, et, ev)
        return self.frame.T @ ef[0], self.frame.T @ et[0]

    def state(self, bodies: BodyStates) -> tuple[float, float, float]:
        """(mesh stiffness N/m, transmission error m, mesh phase): the element's reported values."""
        ef, et, ev = np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, N_VALUES))
        gm.forces(*self.groups, self.markers, bodies, self.xs, self.ys, ef, et, ev)
        return ev[0, 0], ev[0, 1], ev[0, 2]

    def turned(self, theta1: float, extra1: float = 0.0, extra2: float = 0.0, **kw) -> BodyStates:
        """Pinion at theta1 + extra1, wheel following the rigid mesh (-z1/z2 theta1) + extra2."""
        z = np.array([0.0, 0.0, 1.0])
        ratio = self.g.teeth_pinion / self.g.teeth_wheel
        return self.bodies(rot(z, theta1 + extra1), rot(z, -ratio * theta1 + extra2), **kw)


def mesh_cycle(mesh: Mesh, n: int = 400) -> np.ndarray:
    """Pinion angles over one mesh cycle (2 pi / z1)."""
    return np.linspace(0.0, 2 * math.pi / mesh.g.teeth_pinion, n, endpoint=False)


# ---------------------------------------------------------------------------------------------
# (a) reference pose
# ---------------------------------------------------------------------------------------------

def test_no_load_at_the_reference_pose_and_in_rigid_mesh_motion() -> None:
    """Zero TE: nothing at the reference pose, nor after any number of rigid mesh revolutions, nor
    for the pair turned and moved as a whole (the mesh frame follows the markers)."""
    m = Mesh(properties(helix_angle=20 * DEG))
    f, t = m.load(m.bodies())
    assert np.abs(f).max() == 0.0 and np.abs(t).max() == 0.0
    for beta in (0.0, 20 * DEG):
        frame = rot(unit([0.3, -0.5, 0.8]), 1.1)
        for m in (Mesh(properties(helix_angle=beta)), Mesh(properties(helix_angle=beta), (0.05, -0.03), frame,
                                                           np.array([1.0, -2.0, 0.5]))):
            f, t = m.load(m.turned(0.0))
            assert np.abs(f).max() < 1e-6 and np.abs(t).max() < 1e-6  # the turned frame's rounding
            # rounding of the turned frames only: 1 mN ~ 1e-12 m of approach at K ~ 7.5e8 N/m
            for theta in (0.37, 1000.3 * 2 * math.pi):
                f, t = m.load(m.turned(theta))
                assert np.abs(f).max() < 1e-3 and np.abs(t).max() < 1e-3
    # the whole pair turned about an arbitrary axis and shifted: still unloaded
    m = Mesh(properties(helix_angle=15 * DEG))
    g = rot(unit([1.0, 2.0, -0.5]), 0.7)
    b = m.bodies(g, g, d2=g @ np.array([m.a, 0, 0]) - np.array([m.a, 0, 0]) + [0.1, 0.2, 0.3], d1=[0.1, 0.2, 0.3])
    assert np.abs(m.load(b)[0]).max() < 1e-3


# ---------------------------------------------------------------------------------------------
# (b) static transmission: force ~ c_gamma b r_b1 dtheta along the line of action
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("beta", [0.0, 20 * DEG])
def test_pinion_rotation_gives_c_gamma_b_rb1_dtheta_along_the_line_of_action(beta: float) -> None:
    """Time average over a mesh cycle of the transverse force for a pinion rotation dtheta relative
    to the rigid mesh: c_gamma_alpha b r_b1 dtheta (ISO 6336-1 mean mesh stiffness). Direction:
    radial/tangential = tan(alpha_wt) (separating force away from the pinion), and for the helical
    pair axial/tangential = tan(beta) at x = 0 (F_a = F_t tan beta). Thrust direction by the hand
    rule for the driver (right-hand pinion turning about +z: thrust on the pinion along +z,
    KHK / Boston Gear thrust charts): the wheel is pushed along -z."""
    m = Mesh(properties(helix_angle=beta))
    g = m.g
    rb1, rb2 = g.base_radii
    dtheta = 10e-6 / rb1  # 10 um along the line of action
    forces = np.array([m.load(m.turned(t, dtheta))[0] for t in mesh_cycle(m)])
    c_gamma_b = g.mesh_stiffness() * g.face_width
    alpha_wt = g.working_pressure_angle
    transverse = forces[:, 0] * math.sin(alpha_wt) + forces[:, 1] * math.cos(alpha_wt)
    assert transverse.mean() == pytest.approx(c_gamma_b * rb1 * dtheta, rel=5e-3)
    assert forces[:, 0] / forces[:, 1] == pytest.approx(math.tan(alpha_wt), rel=1e-9)  # radial / tangential
    if beta == 0.0:
        assert np.abs(forces[:, 2]).max() == 0.0
    else:
        assert -forces[:, 2] / forces[:, 1] == pytest.approx(math.tan(beta), rel=1e-9)
        assert (forces[:, 2] < 0.0).all()  # on the wheel; the driving pinion is pushed along +z
    # torques about the gear axes balance with the base radii (wheel driven about -z)
    b = m.turned(0.1, dtheta)
    f, t = m.load(b)
    assert t[2] == pytest.approx(-rb2 * (f[0] * math.sin(alpha_wt) + f[1] * math.cos(alpha_wt)), rel=1e-9)
    assert b.torque[0, 2] == pytest.approx(t[2] * rb1 / rb2, rel=1e-9)  # pinion, about its centre = COM
    assert b.force[0] == pytest.approx(-b.force[1], abs=1e-9)


@pytest.mark.parametrize("beta", [0.0, 20 * DEG])
def test_torques_keep_the_base_radius_ratio_when_the_centres_move_apart(beta: float) -> None:
    """Bearings deflect under the tooth load: with the wheel centre 40 um further away (and
    10 um sideways) the line of action of involutes is still tangent to both base circles
    (cos alpha_wt' = (r_b1 + r_b2) / a'), so the torques about the gear axes are r_b1 F and
    r_b2 F exactly and the two forces are collinear (no net moment on the pair). With the
    reference line of action the torque ratio is off by 40 um / r_w2 (1.7e-4 here), which a
    gearbox held only by its side shafts cannot balance."""
    m = Mesh(properties(helix_angle=beta))
    rb1, rb2 = m.g.base_radii
    shift = np.array([40e-6, 10e-6, 0.0])
    b = m.turned(0.1, 30e-6 / rb1, d2=shift)  # 30 um along the line of action, 14 um of it taken by the shift
    m.load(b)
    t_pinion, t_wheel = b.torque[0, 2], b.torque[1, 2]  # about the COMs = gear centres
    assert abs(t_pinion) > 10.0
    assert t_wheel / t_pinion == pytest.approx(rb2 / rb1, rel=1e-12)
    # momentum: equal and opposite forces; angular momentum: no net moment about the origin
    np.testing.assert_allclose(b.force[0], -b.force[1], atol=1e-9 * np.abs(b.force).max())
    centres = b.pos[:2]
    moment = sum(np.cross(centres[k], b.force[k]) + b.torque[k] for k in range(2))
    assert np.abs(moment).max() < 1e-9 * abs(t_pinion)


def test_mesh_phase_advances_z1_cycles_per_pinion_revolution() -> None:
    """f_z = z n / 60: the mesh phase at the face centre is z1 theta1 / (2 pi) mod 1."""
    m = Mesh(properties(mesh_phase=0.25))
    for theta in (0.01, 0.2, 2.0, 50.0):
        expected = (0.25 + 20 * theta / (2 * math.pi)) % 1.0
        assert m.state(m.turned(theta))[2] == pytest.approx(expected, abs=1e-9)


# ---------------------------------------------------------------------------------------------
# (c) mesh stiffness over the mesh cycle
# ---------------------------------------------------------------------------------------------

def test_spur_mesh_stiffness_has_the_base_pitch_period_and_the_iso_mean() -> None:
    """Spur (one phase over the face): single-contact level c' b for (2 - eps_alpha) of the cycle,
    double-contact level 1.75 c' b for (eps_alpha - 1); mean c' (0.75 eps_alpha + 0.25) b =
    c_gamma b; period 2 pi / z1 of the pinion = one base pitch along the line of action."""
    m = Mesh(properties())
    g = m.g
    n = 2000
    cycle = mesh_cycle(m, n)
    dtheta = 10e-6 / g.base_radii[0]
    k = np.array([m.state(m.turned(t, dtheta))[0] for t in cycle])
    c1b = g.single_stiffness() * g.face_width
    assert np.unique(np.round(k / c1b, 9)).tolist() == [1.0, 1.75]
    assert np.mean(np.isclose(k, 1.75 * c1b)) == pytest.approx(g.transverse_contact_ratio - 1.0, abs=2.0 / n)
    assert k.mean() == pytest.approx(g.mesh_stiffness() * g.face_width, rel=2e-3)
    shifted = np.array([m.state(m.turned(t + 2 * math.pi / 20, dtheta))[0] for t in cycle[::50]])
    assert shifted == pytest.approx(k[::50], rel=1e-12)


def test_helical_mesh_stiffness_is_smoothed_by_the_overlap() -> None:
    """Slices staggered by b tan(beta_b) / p_bt = eps_beta over the face: for eps_beta = 1 the slices
    sample one whole mesh cycle, so the total stiffness stays at its mean within one slice's level
    step 0.75 c' b / N (rectangular shape); the mean is c_gamma b for any eps_beta."""
    p = properties()
    g0 = gm.geometry(p)
    beta = math.asin(math.pi * 4e-3 / 40e-3)  # eps_beta = b sin(beta) / (pi m_n) = 1
    m = Mesh(properties(helix_angle=beta, teeth_wheel=41))
    g = m.g
    assert g.overlap_ratio == pytest.approx(1.0, rel=1e-12)
    k = np.array([m.state(m.turned(t, 10e-6 / g.base_radii[0]))[0] for t in mesh_cycle(m)])
    c1b = g.single_stiffness() * g.face_width
    assert k.mean() == pytest.approx(g.mesh_stiffness() * g.face_width, rel=2e-3)
    assert k.max() - k.min() <= 0.75 * c1b / 100 * 1.001
    assert g0.overlap_ratio == 0.0


# ---------------------------------------------------------------------------------------------
# (d) misalignment: uneven load over the face, tilting moment
# ---------------------------------------------------------------------------------------------

def _face_load(d0: float, d1: float, k_per_length: float, width: float) -> tuple[float, float]:
    """Force and moment about the face centre of a linear approach d0 + zeta d1 on an elastic
    foundation k per unit length, only where positive (closed form)."""
    lo, hi = -0.5 * width, 0.5 * width
    if d1 != 0.0:
        zero = -d0 / d1
        if d1 > 0:
            lo = max(lo, zero)
        else:
            hi = min(hi, zero)
    if hi <= lo:
        return 0.0, 0.0
    f = k_per_length * (d0 * (hi - lo) + 0.5 * d1 * (hi ** 2 - lo ** 2))
    moment = k_per_length * (0.5 * d0 * (hi ** 2 - lo ** 2) + d1 * (hi ** 3 - lo ** 3) / 3.0)
    return f, moment


@pytest.mark.parametrize("gamma", [50e-6, 1.5e-3])
def test_wheel_tilt_gives_an_uneven_face_load_and_a_tilting_moment(gamma: float) -> None:
    """Spur pair, wheel axis turned by gamma about the centre line e_c (an axis deviation in the
    plane of action): the approach varies as delta(zeta) = delta_0 + zeta cos(alpha_wt) sin(gamma)
    over the face; the face load and its moment about the face centre follow the elastic
    foundation with k = K / b (K the mesh stiffness at that phase). gamma = 50 urad keeps the whole
    face loaded (moment K d1 b^2 (N^2 - 1) / (12 N^2) for N slices); 1.5 mrad unloads part of it
    (with 0.1 mm backlash, so that the other face end does not reach the back flank)."""
    m = Mesh(properties(backlash=0.1e-3))
    g = m.g
    rb1 = g.base_radii[0]
    theta = 0.3 * 2 * math.pi / 20  # inside a zone of the mesh cycle
    delta0 = 10e-6
    straight = m.turned(theta, delta0 / rb1)
    k_total = m.state(straight)[0]
    z = np.array([0.0, 0.0, 1.0])
    tilted = m.bodies(rot(z, theta + delta0 / rb1), rot([1.0, 0.0, 0.0], gamma) @ rot(z, -0.5 * theta))
    f, t = m.load(tilted)
    alpha_wt = g.working_pressure_angle
    n_dir = np.array([math.sin(alpha_wt), math.cos(alpha_wt), 0.0])
    d1 = math.cos(alpha_wt) * math.sin(gamma)
    expected_f, expected_m = _face_load(delta0, d1, k_total / g.face_width, g.face_width)
    assert f == pytest.approx(expected_f * n_dir, rel=2e-3 if gamma < 1e-4 else 2e-2, abs=1e-9)
    rw1 = g.working_pitch_radii[0]
    p0 = np.array([rw1, 0.0, 0.0])
    wheel_marker = np.array([m.a, 0.0, 0.0])
    moment_p0 = t - np.cross(p0 - wheel_marker, f)
    axis = np.cross([0.0, 0.0, 1.0], n_dir)
    assert moment_p0 @ axis == pytest.approx(expected_m, rel=2e-3 if gamma < 1e-4 else 2e-2)
    assert np.linalg.norm(moment_p0 - (moment_p0 @ axis) * axis) < 1e-9 * abs(expected_m)
    if gamma < 1e-4:
        n = 100
        assert moment_p0 @ axis == pytest.approx(k_total * d1 * g.face_width ** 2 * (n * n - 1) / (12 * n * n),
                                                 rel=1e-9)
    else:
        assert -delta0 / d1 > -0.5 * g.face_width  # part of the face is out of contact


# ---------------------------------------------------------------------------------------------
# (e) backlash and back-flank contact
# ---------------------------------------------------------------------------------------------

def test_backlash_gap_and_back_flank_contact() -> None:
    """Normal backlash j = 0.2 mm (spur: along the line of action). A pinion lag smaller than j
    carries nothing; beyond it the back flanks touch and push the wheel along
    t_b = (sin alpha_wt, -cos alpha_wt, 0) with K (lag - j). A radial opening of the centre
    distance by da takes da sin(alpha_wt) off each flank's approach."""
    j = 0.2e-3
    m = Mesh(properties(backlash=j))
    g = m.g
    rb1 = g.base_radii[0]
    alpha_wt = g.working_pressure_angle
    theta = 0.3 * 2 * math.pi / 20
    for lag in (1e-6, 0.5 * j, j - 1e-7):
        assert np.abs(m.load(m.turned(theta, -lag / rb1))[0]).max() == 0.0
    lag = j + 15e-6
    b = m.turned(theta, -lag / rb1)
    f, _ = m.load(b)
    k = m.state(b)[0]
    tb = np.array([math.sin(alpha_wt), -math.cos(alpha_wt), 0.0])
    assert f == pytest.approx(k * 15e-6 * tb, rel=1e-6)
    # the pinion one tooth ahead of the wheel (one base pitch plus 5 um): the next tooth's drive flank
    z = np.array([0.0, 0.0, 1.0])
    ahead = m.load(m.bodies(rot(z, theta + 2 * math.pi / 20 + 5e-6 / rb1), rot(z, -0.5 * theta)))[0]
    assert ahead == pytest.approx(m.load(m.turned(theta, 5e-6 / rb1))[0], rel=1e-6)
    # a centre distance opened by 5 um: the involutes' line of action turns to the working
    # pressure angle of a + da, cos(alpha') = (r_b1 + r_b2) / (a + da), and both flanks are
    # (r_b1 + r_b2) (inv alpha' - inv alpha_wt) further apart (about da sin(alpha_wt))
    da = 5e-6
    f_open, _ = m.load(m.turned(theta, 10e-6 / rb1, d2=np.array([da, 0.0, 0.0])))
    rb = sum(g.base_radii)
    alpha_open = math.acos(rb / (m.a + da))
    opening = rb * (involute(alpha_open) - involute(alpha_wt))
    assert opening == pytest.approx(da * math.sin(alpha_wt), rel=1e-3)
    f_ref, _ = m.load(m.turned(theta, (10e-6 - opening) / rb1))
    assert f_open == pytest.approx(np.linalg.norm(f_ref) * np.array([math.sin(alpha_open), math.cos(alpha_open), 0.0]),
                                   rel=1e-6)


# ---------------------------------------------------------------------------------------------
# Modifications, damping, consistency
# ---------------------------------------------------------------------------------------------

def test_flank_modifications_and_transmission_error_table() -> None:
    """Spur, phase in the double-contact zone: pairs at s0 = phi p_bt (near A) and s1 = s0 + p_bt
    (near E), each 0.875 c' b. Long tip relief C_a over L_a = (eps_alpha - 1) p_bt takes
    C_a (1 - s0 / L_a) off pair 0 and C_a (s1 - p_bt) / L_a off pair 1. Lead crowning C_b (2 zeta/b)^2
    averages (N^2 - 1) / (3 N^2) C_b over N slices. A TE table subtracts its value."""
    g = gm.geometry(properties())
    eps, pbt = g.transverse_contact_ratio, g.base_pitch
    phi = 0.1 * (eps - 1.0)
    c_a = 8e-6
    m = Mesh(properties(tip_relief=c_a, mesh_phase=phi))
    kp = 0.875 * g.single_stiffness() * g.face_width
    la = (eps - 1.0) * pbt
    rb1 = g.base_radii[0]
    for delta in (0.5 * c_a, 1.2 * c_a):
        b = m.turned(0.0, delta / rb1)
        f, _ = m.load(b)
        s0 = m.state(b)[2] * pbt  # the rotation moves the phase by delta / (2 p_bt)
        e0, e1 = c_a * (1.0 - s0 / la), c_a * s0 / la
        expected = kp * (max(delta - e0, 0.0) + max(delta - e1, 0.0))
        assert np.linalg.norm(f) == pytest.approx(expected, rel=1e-9)
    c_b = 6e-6
    m = Mesh(properties(lead_crowning=c_b, mesh_phase=0.8))  # single contact (eps_alpha - 1 < 0.8): c' b
    delta = 10e-6
    n = 100
    f, _ = m.load(m.turned(0.0, delta / rb1))
    assert np.linalg.norm(f) == pytest.approx(g.single_stiffness() * g.face_width
                                              * (delta - c_b * (n * n - 1) / (3 * n * n)), rel=1e-9)
    m = Mesh(properties(mesh_phase=0.8, transmission_error=((0.0, 3e-6), (1.0, 3e-6))))
    f, _ = m.load(m.turned(0.0, delta / rb1))
    assert np.linalg.norm(f) == pytest.approx(g.single_stiffness() * g.face_width * (delta - 3e-6), rel=1e-9)


def test_damping_from_the_damping_ratio_and_no_damping_in_rigid_mesh_rotation() -> None:
    """c = 2 zeta sqrt(c_gamma b m_red), m_red = J1 J2 / (J1 r_b2^2 + J2 r_b1^2) (the gears' masses
    along the line of action, as for ISO 6336-1's resonance speed), stiffness-proportional over the
    loaded pairs: at phase phi the damping force is c K(phi) / (c_gamma b) v for a relative
    line-of-action velocity v. A pair spinning in rigid mesh at speed sees no damping."""
    j1, j2, zeta = 0.02, 0.3, 0.07
    p = properties(damping_ratio=zeta, pinion_inertia=None, wheel_inertia=None)  # None: from the bodies
    m = Mesh(p, inertias=(j1, j2))
    g = m.g
    rb1, rb2 = g.base_radii
    c_gamma_b = g.mesh_stiffness() * g.face_width
    m_red = j1 * j2 / (j1 * rb2 ** 2 + j2 * rb1 ** 2)
    c = 2 * zeta * math.sqrt(c_gamma_b * m_red)
    theta, delta = 0.3 * 2 * math.pi / 20, 10e-6
    static = m.turned(theta, delta / rb1)
    f0, _ = m.load(static)
    k = m.state(static)[0]
    v = 0.01  # m/s along the line of action: pinion slightly faster than the rigid mesh
    w = np.zeros((2, 3))
    w[0, 2] = v / rb1
    f1, _ = m.load(m.turned(theta, delta / rb1, w=w))
    alpha_wt = g.working_pressure_angle
    t = np.array([math.sin(alpha_wt), math.cos(alpha_wt), 0.0])
    assert (f1 - f0) @ t == pytest.approx(c * k / c_gamma_b * v, rel=1e-9)
    # rigid mesh rotation at 3000 rpm of the pinion
    omega = 3000 * 2 * math.pi / 60
    w = np.array([[0.0, 0.0, omega], [0.0, 0.0, -omega * 20 / 40]])
    assert m.load(m.turned(theta, delta / rb1, w=w))[0] == pytest.approx(f0, rel=1e-12)
    # inertias as properties, or the damping itself, replace the bodies' inertias
    given = Mesh(properties(damping_ratio=zeta, pinion_inertia=j1, wheel_inertia=j2))
    assert given.params[0, gm.BETA_D] == pytest.approx(m.params[0, gm.BETA_D], rel=1e-12)
    assert Mesh(properties(damping=c)).params[0, gm.BETA_D] == pytest.approx(m.params[0, gm.BETA_D], rel=1e-12)
    with pytest.raises(ValueError, match="inertia"):
        Mesh(p)


def test_mesh_stiffness_matrix_is_symmetric() -> None:
    """The slice forces are the gradient of sum k_k delta_k^2 / 2 (a conservative element): the
    stiffness matrix of both bodies' 12 coordinates (translations, rotations scaled by 0.05 m) by
    central differences is symmetric, for a helical pair with tilted wheel and markers off the
    centres of mass (a wrong lever arm of the axial force component breaks this)."""
    m = Mesh(properties(helix_angle=18 * DEG), offsets=(0.04, -0.07))
    rb1 = m.g.base_radii[0]
    theta = 0.013
    r1 = rot([0, 0, 1.0], theta + 12e-6 / rb1)
    r2 = rot([1.0, 0.3, 0], 40e-6) @ rot([0, 0, 1.0], -0.5 * theta)
    scale = 0.05

    base = m.bodies(r1, r2)

    def generalised(q: np.ndarray) -> np.ndarray:
        # q: COM displacement and rotation vector about the COM (times `scale`) of each body
        b = BodyStates(base.pos.copy(), base.rot.copy(), base.vel, base.omega, np.zeros((3, 3)), np.zeros((3, 3)))
        for k in range(2):
            b.pos[k] += q[6 * k:6 * k + 3]
            b.rot[k] = rot_vec(q[6 * k + 3:6 * k + 6] / scale) @ base.rot[k]
        m.load(b)
        return np.concatenate([b.force[0], b.torque[0] / scale, b.force[1], b.torque[1] / scale])

    h = 1e-8
    k = np.zeros((12, 12))
    for c in range(12):
        dq = np.zeros(12)
        dq[c] = h
        k[:, c] = -(generalised(dq) - generalised(-dq)) / (2 * h)
    assert np.abs(k).max() > 1e8
    assert np.abs(k - k.T).max() < 1e-3 * np.abs(k).max()
    # rigid motions carry no stiffness: translations together, rotation together about z
    assert np.abs(k[:, 0:3] + k[:, 6:9]).max() < 1e-3 * np.abs(k).max()


def rot_vec(v: np.ndarray) -> np.ndarray:
    return np.array(exp_tuple(v[0], v[1], v[2])).reshape(3, 3)


def test_pack_rejects_misplaced_markers() -> None:
    p = properties()
    a = gm.geometry(p).working_centre_distance
    with pytest.raises(ValueError, match="centre distance"):
        gm.pack(p, (np.zeros(3), np.eye(3)), (np.array([1.05 * a, 0, 0]), np.eye(3)), Tables().add)
    with pytest.raises(ValueError, match="parallel"):
        gm.pack(p, (np.zeros(3), np.eye(3)), (np.array([a, 0, 0]), rot([1.0, 0, 0], 0.1)), Tables().add)
    with pytest.raises(ValueError, match="interfere"):
        gm.pack(p, (np.zeros(3), np.eye(3)), (np.array([a - 20e-6, 0, 0]), np.eye(3)), Tables().add)
    # 20 um further apart: 2 * 20 um * sin(alpha_wt) of extra backlash
    params = gm.pack(p, (np.zeros(3), np.eye(3)), (np.array([a + 20e-6, 0, 0]), np.eye(3)), Tables().add)
    assert params[gm.BACKLASH] == pytest.approx(2 * 20e-6 * math.sin(20 * DEG), rel=3e-3)
