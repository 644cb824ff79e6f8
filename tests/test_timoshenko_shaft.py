"""The Timoshenko shaft implementation (components/shaft/timoshenko): a beam body built from the
instance's parameters when the scenario is resolved (modelkit/flex/inline_beam.py).

Numbers from outside the code:
- free-free Euler-Bernoulli beam: f_1 = (beta_1 L)^2 / (2 pi L^2) sqrt(E I / (rho A)),
  beta_1 L = 4.7300 (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1); for a
  slender shaft (L / d = 40) shear and rotary inertia lower it by about 3 (r / L)^2 ... 0.1 %
  (Timoshenko's correction), so the beam body must meet it within 0.5 %;
- free-free torsion of a uniform shaft: f_n = n / (2 L) sqrt(G / rho), whatever the section (the
  linear torsion elements with consistent mass are stiff by about (pi h / L)^2 / 12 = 0.3 % for
  16 elements, so within 0.5 %);
- the bundled pinion shaft with its two gears: a hand-written transfer-matrix Timoshenko beam
  (tests/beam_tmm.py, Cowper's shear coefficient) and the torsion TMM must agree within 0.5 %
  (shear deformation lowers the first bending by 1.4 % against the shear-rigid Rayleigh beam);
- mass, centre of mass and inertia: the rigid shaft implementation's closed-form expressions.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from beam_tmm import Disk, Piece, bending_frequencies, torsion_frequencies
from modelkit.flex.body_file import read_flexible_body
from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario

KIT = Path(__file__).resolve().parents[1]
E, NU, RHO = 210e9, 0.3, 7850.0
G = E / (2 * (1 + NU))
BETA_L = 4.730040745


def _resolve(impl: list[str], settings: list[str]):
    kit, problems = read_kit(KIT)
    assert not problems
    return resolve_scenario(kit, kit.scenarios["drive_unit_runup"], impl, settings)


def _body(system, path: str):
    body = next(b for b in system.bodies if b.path == path)
    assert body.flexible is not None and body.flexible.modes is not None
    return body, read_flexible_body(KIT / body.flexible.file)


def _pairs(frequencies: np.ndarray) -> list[float]:
    """Frequencies that occur twice (bending of an axisymmetric shaft in two planes)."""
    f = np.asarray(frequencies)
    return sorted({float(x) for x in f if np.sum(np.abs(f - x) < 1e-6 * x) == 2})


def _singles(frequencies: np.ndarray) -> list[float]:
    f = np.asarray(frequencies)
    return sorted(float(x) for x in f if np.sum(np.abs(f - x) < 1e-6 * x) == 1)


@pytest.mark.parametrize("bore_mm", [0.0, 30.0])
def test_slender_shaft_bending_and_torsion_against_closed_forms(bore_mm: float) -> None:
    length, d, di = 2.0, 0.05, bore_mm / 1000
    seats = [f"unit.pinion_shaft.seat_{s}_{q}=0" for s in "ab"
             for q in ("mass", "polar_inertia", "diametral_inertia")]
    system = _resolve(["unit.*shaft=timoshenko"],
                      [f"unit.pinion_shaft.length={length * 1000} mm", f"unit.pinion_shaft.diameter={d * 1000} mm",
                       f"unit.pinion_shaft.bore={bore_mm} mm", *seats])
    _, body = _body(system, "unit.pinion_shaft.shaft")
    area = math.pi / 4 * (d**2 - di**2)
    inertia = math.pi / 64 * (d**4 - di**4)
    f_bending = BETA_L**2 / (2 * math.pi * length**2) * math.sqrt(E * inertia / (RHO * area))
    f_torsion = 1 / (2 * length) * math.sqrt(G / RHO)
    assert _pairs(body.frequencies)[0] == pytest.approx(f_bending, rel=5e-3)
    singles = np.array(_singles(body.frequencies))
    assert singles[np.argmin(np.abs(singles - f_torsion))] == pytest.approx(f_torsion, rel=5e-3)
    assert body.mass == pytest.approx(RHO * area * length, rel=1e-9)


def test_bundled_shafts_keep_the_rigid_mass_and_inertia() -> None:
    """Both shafts of the drive unit: the beam body's mass, centre of mass and inertia equal the
    rigid implementation's (cylinder plus seat packages) to 1e-6."""
    rigid = _resolve([], [])
    elastic = _resolve(["unit.*shaft=timoshenko"], [])
    for path in ("unit.pinion_shaft.shaft", "unit.wheel_shaft.shaft"):
        r = next(b for b in rigid.bodies if b.path == path)
        body, flex = _body(elastic, path)
        assert flex.mass == pytest.approx(r.mass, rel=1e-6)
        c = flex.first_moment / flex.mass
        # rigid: axis along component z; beam: along body x (rotation [0, -90, 0])
        assert c[0] == pytest.approx(r.com[2], rel=1e-6)
        j = flex.inertia - flex.mass * (c @ c * np.eye(3) - np.outer(c, c))
        jr = np.asarray(r.inertia)
        assert j[0, 0] == pytest.approx(jr[2, 2], rel=1e-6)  # polar
        assert j[1, 1] == pytest.approx(jr[0, 0], rel=1e-6)  # diametral
        # the global placement of the beam body's axis is the rigid shaft's
        assert np.allclose(np.asarray(body.rotation)[:, 0], np.asarray(r.rotation)[:, 2], atol=1e-12)


def test_pinion_shaft_against_the_transfer_matrix_method() -> None:
    system = _resolve(["unit.*shaft=timoshenko"], [])
    _, body = _body(system, "unit.pinion_shaft.shaft")
    # models/drive_unit.yaml: 410 mm x 90 mm, gears at 110 mm (26.6 kg, 0.258 / 0.140 kg m^2) and
    # 310 mm (12.1 kg, 0.054 / 0.037 kg m^2)
    d = 0.09
    i = math.pi / 64 * d**4
    area = math.pi / 4 * d**2
    # shear coefficient of a solid circle: k = 6 (1 + nu) / (7 + 6 nu) (Cowper, "The shear coefficient
    # in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340)
    kga = 6 * (1 + NU) / (7 + 6 * NU) * G * area
    piece = Piece(0.41, E * i, G * 2 * i, RHO * area, RHO * i, RHO * 2 * i, kga)
    disks = [Disk(0.11, 26.6, 0.140, 0.258), Disk(0.31, 12.1, 0.037, 0.054)]
    f_timoshenko = bending_frequencies([piece], 0.0, disks, 5000.0, step_hz=2.0)[0]
    f_torsion = torsion_frequencies([piece], 0.0, disks, 5000.0, step_hz=2.0)[0]
    assert _pairs(body.frequencies)[0] == pytest.approx(f_timoshenko, rel=5e-3)
    singles = np.array(_singles(body.frequencies))
    assert singles[np.argmin(np.abs(singles - f_torsion))] == pytest.approx(f_torsion, rel=5e-3)


def _kit_copy(tmp_path: Path) -> Path:
    import shutil

    for folder in ("components", "models", "loadcases", "scenarios"):
        shutil.copytree(KIT / folder, tmp_path / folder, ignore=shutil.ignore_patterns("*.h5"))
    return tmp_path


@pytest.mark.parametrize("old, new, message", [
    ("node: bearing_b}", "node: bearing_c}", "has no node 'bearing_c' (did you mean 'bearing_b'?)"),
    ('bearing_b: "=bearing_b_position"', 'bearing_b: "=length + bearing_b_position"', "its beam cannot be built"),
])
def test_beam_mistakes_name_the_line(tmp_path: Path, old: str, new: str, message: str) -> None:
    from modelkit.kit.errors import KitError

    kit_root = _kit_copy(tmp_path)
    impl = kit_root / "components" / "shaft" / "timoshenko" / "implementation.yaml"
    text = impl.read_text()
    assert text.count(old) == 1
    impl.write_text(text.replace(old, new))
    kit, problems = read_kit(kit_root)
    assert not problems
    with pytest.raises(KitError) as err:
        resolve_scenario(kit, kit.scenarios["drive_unit_runup"], ["unit.*shaft=timoshenko"], [])
    assert message in str(err.value)
    line = next(i for i, row in enumerate(impl.read_text().splitlines(), 1)
                if (new in row if "node:" in new else row.strip() == "beam:"))
    assert f"implementation.yaml:{line}:" in str(err.value)
