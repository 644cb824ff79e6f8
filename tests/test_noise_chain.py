"""Seed 001's chain on the bundled trailer bogie (scenarios/seed001_bogie_blocked.yaml,
loadcases/_data/seed001/seed001_bogie_noise.yaml; modelkit/linear/noise_chain.py).

- the contact-point loads of the chain (modelkit.linear.complex_stiffness.marker_motion with the
  offset r0 below the wheel centre) against the colleague's input matrix from unit loads through
  the excitation kernel (modelkit/linear/linearize.py): a vertical force at the contact point
  equals the vertical force at the wheel centre, a lateral one the lateral force plus the torque
  r0 F about x (statics of a rigid body);
- the static wheel loads: the weight of the bogie and the car-body share over four wheels;
- the modal route with the modal correction (seed 001 eq. 4-6, modes to twice the band top)
  against the direct solution at the chain's frequencies (< 1 % of each channel's peak);
- `modelkit noise` writes the band table and three PNGs; a mistake in the study exits 2 with
  file and line and writes nothing;
- the whole study (run_noise_study) on two identical wheels, each a mass on a vertical spring to
  the ground, on a rail of constant receptance, against the closed forms: the static wheel load
  (statics with the Hertz law), the filtered roughness at f = v / lambda, the contact force of
  eq. 7, the transmitted force and the interior noise of the two uncorrelated wheels (eq. 11-12:
  +3.01 dB over one wheel).
"""

from __future__ import annotations

import dataclasses
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from conftest import Cli, write_kit
from modelkit.kit.index import open_kit
from modelkit.linear.linearize import linearize
from modelkit.linear.frequency_response import response
from modelkit.linear.noise_chain import band_frequencies, run_noise_study, study_model
from modelkit.linear.noise_study import read_noise_study
from modelkit.linear.operating_point import operating_point
from modelkit.mbs.system import AnalysisInput

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "loadcases" / "_data" / "seed001" / "seed001_bogie_noise.yaml"
G = 9.80665


@pytest.fixture(scope="module")
def model():
    kit = open_kit(ROOT)[0]
    return kit, study_model(read_noise_study(STUDY), kit)


def test_contact_point_loads_match_the_excitation_kernel(model) -> None:
    kit, chain = model
    from modelkit.kit.resolve import resolve_scenario, scenario_entry

    system = resolve_scenario(kit, scenario_entry(kit, "seed001_bogie_blocked"))
    assembly, point = operating_point(system)
    marker = "bogie.wheelset_1.wheel_left"
    loads = [AnalysisInput("fz", marker, "force", (0.0, 0.0, 1.0)), AnalysisInput("fy", marker, "force", (0.0, 1.0, 0.0)),
             AnalysisInput("tx", marker, "torque", (1.0, 0.0, 0.0))]
    b = linearize(assembly, point, loads).input_matrix
    r0 = 0.46  # rolling radius, components/wheelset
    mine = chain.linear.input_matrix[:, :2]  # wheel_1_left: fz, fy at the contact point
    assert chain.linear.inputs[:2] == ("wheel_1_left.fz", "wheel_1_left.fy")
    np.testing.assert_allclose(mine[:, 0], b[:, 0], atol=1e-6)
    np.testing.assert_allclose(mine[:, 1], b[:, 1] + r0 * b[:, 2], atol=1e-6)


def test_static_wheel_loads(model) -> None:
    kit, chain = model
    # statics of the bogie: the wheel loads and the air springs' push on the frame carry the bogie's
    # weight (masses as the kernels use them: the elastic frame has its FE file's mass)
    from modelkit.kit.resolve import resolve_scenario, scenario_entry
    from modelkit.mbs.forces import evaluate

    system = resolve_scenario(kit, scenario_entry(kit, "seed001_bogie_blocked"))
    a, point = operating_point(system)
    work = a.new_work()
    evaluate(point.t, point.pos, point.quat, point.q, point.u, point.z.copy(), a.model, work,
             np.zeros(point.u.size), np.zeros(max(a.n_states, 1)))
    air = [a.element_paths.index(p) for p in a.element_paths if p.startswith("air_spring_")]
    on_frame = -sum(work.elem_force[e, 2] for e in air)  # elem_force: on the `to` marker (the car body)
    weight = (a.model.mass.sum() + a.flexible.mass.sum()) * G
    loads = [load for _, load, _ in chain.wheels]
    assert sum(loads) + on_frame == pytest.approx(weight, rel=1e-6)
    assert -on_frame == pytest.approx(18000 * G, rel=0.01)  # the car-body share, to the frame's sag
    assert max(loads) == pytest.approx(min(loads), rel=1e-4)  # symmetric bogie


def test_modal_correction_on_the_bogie_matches_direct(model) -> None:
    _, chain = model
    study = read_noise_study(STUDY)
    f = band_frequencies(study.band_set, 2).ravel()
    direct = response(chain.linear, f)
    modal = response(chain.linear, f, "modal", 2 * f[-1])
    scale = np.max(np.abs(direct), axis=0)
    error = np.max(np.abs(modal - direct), axis=0) / np.where(scale > 0, scale, 1.0)
    assert np.max(error) < 0.01
    # without the correction (eq. 3 alone: the bushings at their time-domain values) the traction bars differ
    plain = response(dataclasses.replace(chain.linear, frequency_dependent=(), frequency_dependent_outputs=()), f,
                     "modal", 2 * f[-1])
    traction = chain.linear.outputs.index("traction_bar_left_x")
    assert np.max(np.abs(plain[:, traction] - direct[:, traction])) > 0.05 * np.max(np.abs(direct[:, traction]))


def test_cli_noise_writes_the_table_and_plots(tmp_path: Path) -> None:
    out = tmp_path / "noise"
    result = Cli(ROOT)("noise", str(STUDY), "-o", str(out))
    assert result.exit_code == 0, result.stdout + result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["bands.csv", "blocked_forces.png", "contact_forces.png",
                                                    "interior_noise.png"]
    header = (out / "bands.csv").read_text().splitlines()[0]
    assert "level_a [dB(A) re 20 uPa]" in header and "lateral_damper_y.blocked_force [N]" in header


def test_cli_noise_mistake_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    folder = tmp_path / "study"
    shutil.copytree(STUDY.parent, folder)
    study = folder / "seed001_bogie_noise.yaml"
    text = study.read_text().replace("bogie.wheelset_2.contact_right", "bogie.wheelset_2.contact_rigth")
    study.write_text(text)
    line = next(n for n, t in enumerate(text.splitlines(), 1) if "contact_rigth" in t)
    out = tmp_path / "noise"
    result = Cli(ROOT)("noise", str(study), "-o", str(out), "--kit", str(ROOT))
    assert result.exit_code == 2
    assert f"seed001_bogie_noise.yaml:{line}: wheel 'wheel_2_right'" in result.stderr
    assert "did you mean 'bogie.wheelset_2.contact_right'" in result.stderr
    assert not out.exists()


def test_frf_analyses_use_the_bushing_tables(model) -> None:
    # modelkit frf's linear model (modelkit/linear/study.py) carries the traction bars' spectra, in
    # the dynamic stiffness and in the bars' force outputs: at 200 and 500 Hz (above 100 Hz the
    # bars' viscous 20 kN s/m dominates their time-domain stiffness, the table's eta k' does not)
    # the transmitted forces are several times smaller than with the time-domain values
    from modelkit.kit.resolve import resolve_scenario, scenario_entry
    from modelkit.linear.study import linear_model

    kit, _ = model
    linear = linear_model(resolve_scenario(kit, scenario_entry(kit, "seed001_bogie_blocked"))).linear
    assert sorted(e.path for e in linear.frequency_dependent) == ["traction_bar_left.link", "traction_bar_right.link"]
    f = np.array([200.0, 500.0])
    with_tables = response(linear, f)[:, 0]
    without = response(dataclasses.replace(linear, frequency_dependent=(), frequency_dependent_outputs=()), f)[:, 0]
    assert len(linear.frequency_dependent_outputs) == 2  # the traction-bar force outputs
    # the bars' damping: 20 kN s/m in the time domain, eta k' from the table: |k| about 6 times smaller at 200 Hz
    assert np.all(np.abs(with_tables) < 0.4 * np.abs(without))


# Two identical wheels, each a mass on a vertical spring to the ground (stiff laterally and in
# rotation), standing on a ground rail marker; a rail of constant receptance; one noise transfer
# function for both springs. SI units.
M, K_S, C_S = 600.0, 1.2e6, 2e3  # wheel mass, its suspension's vertical stiffness and damping
R0 = 0.3  # rolling radius of the straight tread = rail head radius: a circular Hertz contact
SPEED = 60 / 3.6  # 60 km/h
ROUGHNESS = ((0.08, 0.0), (0.1, 20.0), (0.125, 0.0))  # wavelength, level dB re 1 um: a peak at 0.1 m
RAIL = 1 / (0.8e9 * (1 + 0.5j))  # m/N: a rail spring of 0.8 GN/m with loss factor 0.5
NTF = 0.02 + 0.01j  # Pa/N
BAND_NUMBERS = np.arange(-10, -5)  # 100 Hz .. 250 Hz
SPRUNG_WHEELS = {
    "components/sprung_wheel/component.yaml": """
        kind: component
        schema: 1
        default: rigid
        markers:
          centre: {description: wheel centre}
        """,
    "components/sprung_wheel/rigid/implementation.yaml": f"""
        kind: implementation
        schema: 1
        bodies:
          wheel:
            mass: {M}
            inertia: [20, 40, 20]
        markers:
          centre: {{body: wheel}}
          axle: {{body: wheel, rotation: [-90, 0, 0]}}
          seat: {{body: ground}}
          rail: {{body: ground, position: [0, 0, {-R0}]}}
        elements:
          suspension:
            type: bushing
            from: seat
            to: centre
            parameters:
              stiffness: [1e7, 1e7, {K_S}, 1e6, 1e6, 1e6]
              damping: [0, 0, {C_S}, 0, 0, 0]
          contact:
            type: wheel_rail
            from: rail
            to: axle
            parameters: {{rolling_radius: {R0}, rail_profile_radius: {R0}}}
        """,
    "models/two_wheels.yaml": f"""
        kind: model
        schema: 1
        instances:
          w1: {{component: sprung_wheel, position: [0, 0.75, {R0}]}}
          w2: {{component: sprung_wheel, position: [0, -0.75, {R0}]}}
        """,
    "loadcases/dead_weight.yaml": f"""
        kind: loadcase
        schema: 1
        gravity: [0, 0, -{G}]
        """,
    "scenarios/two_wheels.yaml": """
        kind: scenario
        schema: 1
        model: two_wheels
        loadcase: dead_weight
        solver: {t_end: 0.1 s}
        analysis:
          type: frf
          at: static
          outputs:
            w1_z: {element: w1.suspension, quantity: force, direction: [0, 0, 1]}
            w2_z: {element: w2.suspension, quantity: force, direction: [0, 0, 1]}
        """,
    "study/study.yaml": """
        kind: noise_study
        schema: 1
        scenario: two_wheels
        speed: 60 km/h
        fmin: 100 Hz
        fmax: 250 Hz
        points_per_band: 1
        roughness: roughness.csv
        rail: {model: table, vertical_receptance: rail.csv, lateral_receptance: rail.csv}
        wheels: {w1: w1.contact, w2: w2.contact}
        transfer_functions: {w1_z: ntf.csv, w2_z: ntf.csv}
        """,
    "study/roughness.csv": "wavelength [m], level\n" + "".join(f"{w}, {L}\n" for w, L in ROUGHNESS),
    "study/rail.csv": f"frequency [Hz], real [m/N], imag [m/N]\n1, {RAIL.real}, {RAIL.imag}\n"
                      f"1e4, {RAIL.real}, {RAIL.imag}\n",
    "study/ntf.csv": f"frequency [Hz], real [Pa/N], imag [Pa/N]\n1, {NTF.real}, {NTF.imag}\n"
                     f"1e4, {NTF.real}, {NTF.imag}\n",
}


@pytest.fixture(scope="module")
def sprung_wheels(tmp_path_factory):
    root = write_kit(tmp_path_factory.mktemp("sprung_wheels"), SPRUNG_WHEELS)
    return run_noise_study(read_noise_study(root / "study" / "study.yaml"), open_kit(root)[0])


def _by_hand() -> dict[str, np.ndarray | float]:
    """One wheel of SPRUNG_WHEELS at the band centres, from the inputs."""
    # Hertz, a circular contact (equal radii R0 along and across): the sphere-on-plane law
    # P = 4/3 E* sqrt(R0) delta^1.5, a = sqrt(R0 delta), E* = E / (2 (1 - nu^2)), steel 210 GPa, 0.3
    # (Johnson, Contact Mechanics (1985), eq. 4.22-4.23)
    c_h = 4 / 3 * 210e9 / (2 * (1 - 0.3 ** 2)) * math.sqrt(R0)
    # statics: the wheel centre starts R0 above the rail with the spring relaxed and sinks by delta,
    # M g = C_H delta^1.5 + K_S delta
    delta = brentq(lambda d: c_h * d ** 1.5 + K_S * d - M * G, 0.0, 1e-3, xtol=1e-18, rtol=1e-14)
    k_h = 1.5 * c_h * math.sqrt(delta)  # dP / d delta
    # one point per band, at the exact mid-band frequency f_m = 1 kHz 10^(x/10) (IEC 61260-1, base 10)
    f = 1000.0 * 10.0 ** (BAND_NUMBERS / 10)
    omega = 2 * np.pi * f
    # roughness at the wavelength v / f, its level interpolated in log wavelength, times the Hertz
    # contact filter 3 |sin ka - ka cos ka| / (ka)^3 (docs/linear-analyses.md; Thompson, Railway Noise
    # and Vibration (2009), ch. 5)
    wavelength = SPEED / f
    level = np.interp(np.log(wavelength), np.log([w for w, _ in ROUGHNESS]), [L for _, L in ROUGHNESS])
    ka = 2 * np.pi / wavelength * math.sqrt(R0 * delta)
    r = 1e-6 * 10 ** (level / 20) * 3 * np.abs(np.sin(ka) - ka * np.cos(ka)) / ka ** 3
    # seed 001 eq. 7 with scalar receptances (the vertical motion of a mass on a spring at its centre
    # of mass is uncoupled from the lateral and roll motion): the wheel 1 / d, d = K_S + i w C_S - w^2 M,
    # the rail RAIL, the contact 1 / k_H (for a rigid rail F = k_H r d / (d + k_H),
    # tests/test_wheel_rail_receptance.py)
    d = K_S + 1j * omega * C_S - omega ** 2 * M
    contact = r / (1 / d + RAIL + 1 / k_h)
    # the spring passes (K_S + i w C_S) x to the ground, x = F / d
    transmitted = (K_S + 1j * omega * C_S) * contact / d
    return {"load": c_h * delta ** 1.5, "roughness": r, "contact": contact, "transmitted": transmitted}


def test_noise_study_contact_force_against_eq_7(sprung_wheels) -> None:
    hand = _by_hand()
    assert sprung_wheels.wheel_loads == pytest.approx({"w1": hand["load"], "w2": hand["load"]}, rel=1e-6)
    for wheel in ("w1", "w2"):
        force = sprung_wheels.contact_force[wheel]
        np.testing.assert_allclose(force[:, 0], np.abs(hand["contact"]), rtol=1e-6)
        assert np.all(force[:, 1] < 1e-9 * force[:, 0])  # no vertical-lateral coupling, no lateral roughness
        np.testing.assert_allclose(sprung_wheels.blocked_force[f"{wheel}_z"], np.abs(hand["transmitted"]), rtol=1e-6)


def test_noise_study_roughness_band_at_speed_over_wavelength(sprung_wheels) -> None:
    np.testing.assert_allclose(sprung_wheels.roughness, _by_hand()["roughness"], rtol=1e-6)
    # the roughness peak at 0.1 m lies at v / lambda = 166.7 Hz: in the 160 Hz band (141-178 Hz)
    assert sprung_wheels.band_set.mid[np.argmax(sprung_wheels.roughness)] == pytest.approx(158.5, abs=0.1)


def test_noise_study_uncorrelated_wheels_add_in_power(sprung_wheels) -> None:
    one_wheel = np.abs(NTF * _by_hand()["transmitted"])  # seed 001 eq. 11, one path
    for wheel in ("w1", "w2"):
        np.testing.assert_allclose(sprung_wheels.wheel_pressure[wheel], one_wheel, rtol=1e-6)
    np.testing.assert_allclose(sprung_wheels.pressure, math.sqrt(2) * one_wheel, rtol=1e-6)  # eq. 12
    # two equal uncorrelated sources: +10 lg 2 = 3.01 dB (tests/test_interior_noise.py)
    gain = 20 * np.log10(sprung_wheels.pressure / sprung_wheels.wheel_pressure["w1"])
    np.testing.assert_allclose(gain, 3.01, atol=0.01)
