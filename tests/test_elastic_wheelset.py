"""The elastic wheelset (components/wheelset/elastic, components/_data/wheelset.flex.yaml).

Numbers from outside the code: the free-free bending and torsion frequencies of the same stepped
axle with the same rigid disks from a hand-written transfer-matrix method (tests/beam_tmm.py:
exact field matrices of the uniform pieces). The FE model rebuilt with Euler-Bernoulli sections
(no shear deformation) must meet the TMM's Rayleigh beam within 0.5 %, the bundled Timoshenko body
its Timoshenko beam (Cowper's shear coefficient) within 0.5 % in the first two bending pairs:
shear deformation lowers the first bending (dominated by the 500 kg wheels on the 180-200 mm axle)
by only 0.09 % (92.62 against 92.71 Hz), the second by 1.5 % (191.5 against 194.4 Hz). Published
free-free wheelset first-bending frequencies are of the same order (Liu, Liu & Wu, Shock and
Vibration 2021, 9973421, transfer matrix and FE of a multi-diameter wheelset axle). Statics: in the
ride with both motors holding zero speed the wheel loads of the motor bogie with the elastic
wheelsets equal those with the rigid ones within 1 %.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

from beam_tmm import Disk, Piece, bending_frequencies, torsion_frequencies
from ride_helpers import mean_wheel_loads
from modelkit.flex.beam import ShaftSpec, Section, Segment, build_shaft, circular
from modelkit.flex.body_file import read_flexible_body
from modelkit.flex.spec import build_fe_model, load_flex_spec

KIT = Path(__file__).resolve().parents[1]
SPEC = KIT / "components" / "_data" / "wheelset.flex.yaml"
FILE = KIT / "components" / "_data" / "wheelset.h5"


def _shaft_spec(euler_bernoulli: bool) -> tuple[ShaftSpec, list[Piece], list[Disk]]:
    """The spec's axle as a ShaftSpec and as TMM pieces, both optionally without shear deformation."""
    spec = load_flex_spec(SPEC)
    beam = spec.doc.source.beam
    loc = ("source", "beam")
    e = spec.quantity(beam.material.E, "Pa", *loc, "material", "E")
    rho = spec.quantity(beam.material.rho, "kg/m^3", *loc, "material", "rho")
    nu = float(beam.material.nu)
    g = e / (2 * (1 + nu))
    # shear coefficient of a solid circle: k = 6 (1 + nu) / (7 + 6 nu) (Cowper, "The shear coefficient
    # in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340)
    k = np.inf if euler_bernoulli else 6 * (1 + nu) / (7 + 6 * nu)
    segments, pieces = [], []
    for s in beam.segments:
        length = spec.quantity(s.length, "m")
        d = spec.quantity(s.outer_diameter, "m")
        sec = circular(d, 0.0, nu)
        if euler_bernoulli:
            sec = Section(sec.area, sec.iy, sec.iz, sec.torsion, np.inf, np.inf)
        segments.append(Segment(length, d, 0.0, s.elements, section=sec))
        i = np.pi * d**4 / 64
        area = np.pi * d**2 / 4
        pieces.append(Piece(length, e * i, g * 2 * i, rho * area, rho * i, rho * 2 * i, k * g * area))
    disks = [Disk(spec.quantity(p.x, "m"), spec.quantity(p.mass, "kg"), spec.quantity(p.iy, "kg*m^2"),
                  spec.quantity(p.ix, "kg*m^2")) for p in beam.point_masses]
    from modelkit.flex.beam import Material, PointMass

    shaft = ShaftSpec(segments=segments, material=Material(e, nu, rho), x0=spec.quantity(beam.x0, "m"),
                      point_masses=[PointMass(d.x, d.mass, d.polar, d.diametral, d.diametral) for d in disks])
    return shaft, pieces, disks


def _fe_frequencies(fe) -> np.ndarray:
    lam = sl.eigh(fe.stiffness.toarray(), fe.mass.toarray(), eigvals_only=True)
    return np.sqrt(np.clip(lam[6:], 0, None)) / (2 * np.pi)


def test_axle_frequencies_against_the_transfer_matrix_method() -> None:
    shaft, pieces, disks = _shaft_spec(euler_bernoulli=True)
    x0 = shaft.x0
    bending = bending_frequencies(pieces, x0, disks, 600.0)
    torsion = torsion_frequencies(pieces, x0, disks, 600.0)
    assert len(bending) >= 2 and len(torsion) >= 1
    f_eb = _fe_frequencies(build_shaft(shaft).fe)
    for f in bending[:2] + torsion[:2]:
        nearest = f_eb[np.argmin(np.abs(f_eb - f))]
        assert nearest == pytest.approx(f, rel=5e-3), (f, nearest)
    # the bundled (Timoshenko) body: bending as the TMM's Timoshenko beam, the first torsion (not
    # affected by shear) as before
    _, timoshenko_pieces, _ = _shaft_spec(euler_bernoulli=False)
    timoshenko = bending_frequencies(timoshenko_pieces, x0, disks, 600.0)
    body = read_flexible_body(FILE)
    f_body = np.asarray(body.frequencies)
    torsion_body = f_body[np.argmin(np.abs(f_body - torsion[0]))]
    assert torsion_body == pytest.approx(torsion[0], rel=5e-3)
    pairs = sorted(f for f in f_body if np.sum(np.abs(f_body - f) < 1e-6 * f) == 2)  # bending in y and z
    first_bending, second_bending = pairs[0], pairs[2]
    assert first_bending == pytest.approx(timoshenko[0], rel=5e-3)
    assert second_bending == pytest.approx(timoshenko[1], rel=5e-3)
    # and the full FE model it came from
    fe = build_fe_model(load_flex_spec(SPEC)).fe
    f_fe = _fe_frequencies(fe)
    assert f_fe[np.argmin(np.abs(f_fe - first_bending))] == pytest.approx(first_bending, rel=5e-3)


def test_mass_and_inertia_against_the_rigid_wheelset() -> None:
    """Mass and inertia of the file within 1 % (mass) and 5 % (inertia) of the rigid wheelset's
    estimates in components/wheelset/component.yaml (1500 kg, 120 and 800 kg m^2)."""
    body = read_flexible_body(FILE)
    c = body.first_moment / body.mass
    j = body.inertia - body.mass * (c @ c * np.eye(3) - np.outer(c, c))
    assert body.mass == pytest.approx(1500, rel=1e-2)
    assert j[0, 0] == pytest.approx(120, rel=5e-2)  # polar (body x = axle)
    assert j[1, 1] == pytest.approx(800, rel=5e-2)
    assert j[2, 2] == pytest.approx(800, rel=5e-2)


def test_static_wheel_loads_equal_the_rigid_wheelsets() -> None:
    rigid = mean_wheel_loads([])
    elastic = mean_wheel_loads(["car.motor_bogie.wheelset_*=elastic"])
    assert len(rigid) == 8 and set(rigid) == set(elastic)
    for path, load in rigid.items():
        if path.startswith("car.motor_bogie."):
            assert elastic[path] == pytest.approx(load, rel=1e-2), path
