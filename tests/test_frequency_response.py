"""Frequency responses (modelkit/linear/frequency_response.py, study.py) and the commands
`modelkit frf` / `modelkit linearize` on the tiny 2-DOF kit of tests/linear_kit.py, against the
closed-form receptance of the chain (Ewins, Modal Testing, 2nd ed., eq. 2.40)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import h5py
import numpy as np
import pytest
import scipy.io

from conftest import Cli, write_kit
from linear_kit import C1, C2, K1, K2, KIT, M1, M2, receptance
from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import scenario_entry
from modelkit.linear.frequency_response import amplitude_gain, random_response, response
from modelkit.linear.study import Changes, analysis_system, frequency_response, linear_model

FREQUENCIES = np.array([1.0, 7.5, 11.0, 16.0, 23.0, 40.0, 100.0])  # Hz, across both resonances (11 and 23 Hz)


@pytest.fixture
def kit(tmp_path: Path) -> Path:
    return write_kit(tmp_path / "kit", KIT)


def _model(kit: Path, **changes):
    kit_obj, problems = read_kit(kit)
    assert not problems
    system, _ = analysis_system(kit_obj, scenario_entry(kit_obj, "chain2"), Changes(**changes))
    return linear_model(system)


def _closed_form(f_hz: np.ndarray) -> np.ndarray:
    """Expected H (nf, 4 outputs x1 x2 a2 spring1, 2 inputs f1 f2) from the receptance."""
    out = np.zeros((f_hz.size, 4, 2), dtype=complex)
    for i, f in enumerate(f_hz):
        w = 2 * np.pi * f
        alpha = receptance(w)
        out[i, 0], out[i, 1] = alpha[0], alpha[1]
        out[i, 2] = -w * w * alpha[1]
        out[i, 3] = -(K1 + 1j * w * C1) * alpha[0]  # spring 1's force on m1 (its `to` end)
    return out


def test_direct_response_equals_the_closed_form_receptance(kit: Path) -> None:
    model = _model(kit)
    assert model.linear.outputs == ("x1", "x2", "a2", "spring1") and model.linear.inputs == ("f1", "f2")
    h = response(model.linear, FREQUENCIES, "direct")
    np.testing.assert_allclose(h, _closed_form(FREQUENCIES), rtol=1e-6, atol=0)


def test_modal_superposition_with_all_modes_equals_the_closed_form(kit: Path) -> None:
    # every mode of the 12 coordinates (rigid-body ones at 0 Hz included) is kept: exact
    model = _model(kit, method="modal")
    h = response(model.linear, FREQUENCIES, "modal", modes_fmax_hz=1e4)
    np.testing.assert_allclose(h, _closed_form(FREQUENCIES), rtol=1e-6, atol=0)
    # with only the modes below 15 Hz (one of the two z modes) the second resonance is missing
    truncated = response(model.linear, np.array([23.0]), "modal", modes_fmax_hz=15.0)
    assert abs(truncated[0, 1, 1] - _closed_form(np.array([23.0]))[0, 1, 1]) > 0.5 * abs(truncated[0, 1, 1])


def test_amplitude_gain_and_random_response(kit: Path) -> None:
    model = _model(kit)
    h = response(model.linear, FREQUENCIES, "direct")
    w = 2 * np.pi * FREQUENCIES
    # x1 / x2 for the force on m2, from m1's (unloaded) equation of motion:
    # x1 / x2 = (k2 + i w c2) / (k1 + k2 + i w (c1 + c2) - w^2 m1)
    gain = amplitude_gain(h, model.linear.outputs, "x1", "x2")[:, 1]
    np.testing.assert_allclose(gain, (K2 + 1j * w * C2) / (K1 + K2 + 1j * w * (C1 + C2) - w * w * M1), rtol=1e-6)
    # uncorrelated forces with PSDs S1, S2 (N^2/Hz): S_x2 = |alpha_21|^2 S1 + |alpha_22|^2 S2
    s1, s2 = 3.0, 0.5
    psd = random_response(h, np.array([s1, s2]))
    alpha = np.array([receptance(x) for x in w])
    np.testing.assert_allclose(psd[:, 1], np.abs(alpha[:, 1, 0]) ** 2 * s1 + np.abs(alpha[:, 1, 1]) ** 2 * s2,
                               rtol=1e-6)


def test_blocked_force_at_a_grounded_interface(kit: Path) -> None:
    # m1 held: m2 alone on spring 2, x2 = f / (k2 + i w c2 - w^2 m2); the structure pushes on the
    # ground at m1 with spring 2's force (k2 + i w c2) x2 along z, nothing else
    kit_obj, _ = read_kit(kit)
    system, _ = analysis_system(kit_obj, scenario_entry(kit_obj, "chain2"), Changes(inputs=["f2"]))
    system = replace(system, analysis=replace(system.analysis, blocked=("m1.centre",)))
    result = frequency_response(linear_model(system))
    assert result.blocked_names == ("m1.centre.fx", "m1.centre.fy", "m1.centre.fz")
    f = result.frequency_hz
    w = 2 * np.pi * f
    expected = (K2 + 1j * w * C2) / (K2 + 1j * w * C2 - w * w * M2)
    np.testing.assert_allclose(result.blocked[:, 2, 0], expected, rtol=1e-6)
    assert np.abs(result.blocked[:, :2, 0]).max() < 1e-9


def test_velocity_output_on_a_log_frequency_grid(kit: Path) -> None:
    # 20 points per decade from 1 to 100 Hz, both ends included: f_k = 10^(k / 20) Hz, k = 0 ... 40;
    # the velocity of m2 is i w times its receptance (x = X e^{i w t})
    path = kit / "scenarios" / "chain2.yaml"
    path.write_text(path.read_text().replace("df: 1 Hz", "points_per_decade: 20").replace(
        "  outputs:\n", "  outputs:\n    v2: {marker: m2.centre, quantity: velocity, direction: [0, 0, 1]}\n", 1))
    result = frequency_response(_model(kit))
    np.testing.assert_allclose(result.frequency_hz, 10.0 ** (np.arange(41) / 20), rtol=1e-12)
    assert result.outputs[0] == "v2" and result.output_units[0] == "m/s"
    expected = np.array([1j * w * receptance(w)[1] for w in 2 * np.pi * result.frequency_hz])
    np.testing.assert_allclose(result.h[:, 0, :], expected, rtol=1e-6)


def test_cli_frf_writes_the_group_and_bode_plots(kit: Path) -> None:
    cli = Cli(kit)
    result = cli("frf", "chain2", "--input", "f2", "--output", "x2", "--output", "spring1", "--fmax", "50 Hz",
                 "--df", "0.5 Hz", "--out", "out/chain.h5")
    assert result.exit_code == 0, result.stdout + result.stderr
    with h5py.File(kit / "out" / "chain.h5", "r") as f:
        frequency, h = f["frf/frequency"][()], f["frf/H"]
        assert f["frf/frequency"].attrs["unit"] == "Hz"
        assert json.loads(h.attrs["inputs"]) == ["f2"] and json.loads(h.attrs["outputs"]) == ["x2", "spring1"]
        assert json.loads(h.attrs["units"]) == [["m/N"], ["N/N"]]
        assert frequency[0] == pytest.approx(1.0) and frequency[-1] == pytest.approx(50.0) and frequency.size == 99
        expected = _closed_form(frequency)
        np.testing.assert_allclose(h[()][:, 0, 0], expected[:, 1, 1], rtol=1e-6)
        np.testing.assert_allclose(h[()][:, 1, 0], expected[:, 3, 1], rtol=1e-6)
    for png in ("chain_x2_f2.png", "chain_spring1_f2.png"):
        assert (kit / "out" / png).stat().st_size > 10_000
    # by modal superposition (modes to 2 fmax = 100 Hz: both z modes, 11 and 23 Hz): the same
    result = cli("frf", "chain2", "--input", "f2", "--output", "x2", "--fmax", "50 Hz", "--method", "modal",
                 "--out", "out/modal.h5")
    assert result.exit_code == 0, result.stdout + result.stderr
    with h5py.File(kit / "out" / "modal.h5", "r") as f:
        assert f.attrs["method"] == "modal"
        np.testing.assert_allclose(f["frf/H"][()][:, 0, 0], _closed_form(f["frf/frequency"][()])[:, 1, 1], rtol=1e-6)


def test_cli_linearize_export_reproduces_the_frequency_response(kit: Path) -> None:
    cli = Cli(kit)
    result = cli("linearize", "chain2", "--export", "ss.mat")
    assert result.exit_code == 0, result.stdout + result.stderr
    mat = scipy.io.loadmat(kit / "ss.mat")
    a, b, c, d = mat["A"], mat["B"], mat["C"], mat["D"]
    inputs = [str(x[0]) for x in mat["inputs"].ravel()]
    outputs = [str(x[0]) for x in mat["outputs"].ravel()]
    assert inputs == ["f1", "f2"] and outputs == ["x1", "x2", "a2", "spring1"]
    assert a.shape == (24, 24) and len(mat["states"].ravel()) == 24
    expected = _closed_form(FREQUENCIES)
    for k, f in enumerate(FREQUENCIES):
        s = 2j * np.pi * f
        h = c @ np.linalg.solve(s * np.eye(a.shape[0]) - a, b) + d  # H(s) = C (sI - A)^-1 B + D
        np.testing.assert_allclose(h, expected[k], rtol=1e-6)
    # the same in NumPy's format
    assert cli("linearize", "chain2", "--export", "ss.npz", "--input", "f2").exit_code == 0
    with np.load(kit / "ss.npz") as npz:
        assert list(npz["inputs"]) == ["f2"] and npz["states"][12] == "d/dt m1.body.x"
        np.testing.assert_allclose(npz["A"], a)
        np.testing.assert_allclose(npz["B"][:, 0], b[:, 1])


def _line(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), start=1) if text in line)


BAD = [
    # (what, replace in scenarios/chain2.yaml, the line's marker, message part, extra CLI arguments)
    ("unknown CLI input", None, "inputs:", "--input: unknown input 'f3' (have: f1, f2)", ["--input", "f3"]),
    ("unknown marker", ("marker: m2.centre, quantity: force", "marker: m2.centr, quantity: force"), "f2:",
     "has no marker 'centr'", []),
    ("unknown element", ("element: s1.spring", "element: s1.sprung"), "spring1:", "unknown element 's1.sprung'", []),
    ("marker output as force", ("x1: {marker: m1.centre, quantity: displacement",
                                "x1: {marker: m1.centre, quantity: force"), "x1:",
     "a marker output is a displacement", []),
    ("bad at", ("at: static", "at: speed 60"), "at:", "must be 'static', 'speed=<speed>'", []),
    ("at speed without unit", ("at: static", "at: speed=60"), "at:", "needs a unit", []),
    ("fmax below fmin", ("fmax: 100 Hz", "fmax: 0.5 Hz"), "fmin:", "fmin must be at least 0 and below fmax", []),
    ("fmax in metres", ("fmax: 100 Hz", "fmax: 100 m"), "fmax:", "dimension", []),
    ("speed in metres", ("at: static", "at: speed=3 m"), "at:", "neither an angular speed", []),
    ("negative time", ("at: static", "at: t=-1 s"), "at:", "must not be negative", []),
    ("zero direction", ("f1: {marker: m1.centre, quantity: force, direction: [0, 0, 1]}",
                        "f1: {marker: m1.centre, quantity: force, direction: [0, 0, 0]}"), "f1:",
     "direction must not be zero", []),
    ("marker and element", ("x1: {marker: m1.centre,", "x1: {element: s1.spring, marker: m1.centre,"), "x1:",
     "give either `marker` or `element`", []),
    ("element displacement", ("spring1: {element: s1.spring, quantity: force",
                              "spring1: {element: s1.spring, quantity: displacement"), "spring1:",
     "an element output is a force or torque", []),
    ("log grid from 0 Hz", ("fmin: 1 Hz", "fmin: 0 Hz\n  points_per_decade: 20"), "points_per_decade:",
     "needs fmin above 0 Hz", []),
    ("zero df", ("df: 1 Hz", "df: 0 Hz"), "df:", "df must be positive", []),
    ("unknown blocked marker", ("  inputs:\n", "  blocked: [m3.centre]\n  inputs:\n"), "blocked:",
     "unknown instance 'm3'", []),
    ("campbell mixes speeds", ("  inputs:\n", "  campbell: {speeds: [1000 rpm, 60 km/h]}\n  inputs:\n"),
     "campbell:", "mix angular speeds and velocities", []),
    ("no drive for the speed", ("at: static", "at: speed=600 rpm"), "at:", "no prescribed_rotation drive", []),
    ("no motion for the train speed", ("at: static", "at: speed=60 km/h"), "at:", "gives no body an initial velocity",
     []),
]


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_bad_analysis_names_the_scenario_line_and_exits_2(kit: Path, case: tuple) -> None:
    _, change, marker, message, extra = case
    path = kit / "scenarios" / "chain2.yaml"
    if change is not None:
        text = path.read_text()
        assert change[0] in text, change[0]
        path.write_text(text.replace(change[0], change[1], 1))
    result = Cli(kit)("frf", "chain2", *extra)
    assert result.exit_code == 2, result.stdout + result.stderr
    line = result.stderr.strip().splitlines()[0]
    assert line.startswith(f"error: scenarios/chain2.yaml:{_line(path, marker)}: "), line
    assert message in line, line
    assert not (kit / "results").exists()  # nothing written


@pytest.mark.parametrize("options, message", [
    (["--fmin", "5 Hz", "--fmax", "1 Hz"], "--fmin, --fmax, --df: the frequencies need 0 <= fmin < fmax"),
    (["--df", "0 Hz"], "--fmin, --fmax, --df: the frequencies need 0 <= fmin < fmax and df > 0"),
])
def test_bad_frequency_options_name_the_options_and_exit_2(kit: Path, options: list[str], message: str) -> None:
    result = Cli(kit)("frf", "chain2", *options)
    assert result.exit_code == 2, result.stdout + result.stderr
    assert result.stderr.strip().splitlines()[0].startswith(f"error: {message}"), result.stderr
    assert not (kit / "results").exists()


def test_a_grid_on_which_the_model_is_singular_exits_2(kit: Path) -> None:
    """The chain without its ground spring moves freely: its dynamic stiffness is singular at 0 Hz."""
    path = kit / "models" / "chain2.yaml"
    text = path.read_text()
    result = Cli(kit)("frf", "chain2", "--fmin", "0 Hz", "--set", "s1.k=0", "--set", "s1.c=0")
    assert result.exit_code == 2, result.stdout + result.stderr
    assert "the dynamic stiffness is singular on the grid 0 .." in result.stderr, result.stderr
    assert "Traceback" not in result.stderr and path.read_text() == text
    assert not (kit / "results").exists()


def test_scenario_without_analysis_channels_exits_2(kit: Path) -> None:
    (kit / "scenarios" / "plain.yaml").write_text("kind: scenario\nschema: 1\nmodel: chain2\nloadcase: free\n"
                                                 "solver: {t_end: 0.1 s}\n")
    result = Cli(kit)("frf", "plain")
    assert result.exit_code == 2, result.stdout + result.stderr
    assert result.stderr.startswith("error: scenarios/plain.yaml:1: the scenario's analysis defines no inputs")


def test_bad_command_line_values_exit_2(kit: Path) -> None:
    cli = Cli(kit)
    for args, message in ((["frf", "chain2", "--at", "t 3"], "--at"), (["frf", "chain2", "--fmin", "3 m"], "--fmin"),
                          (["frf", "chain2", "--method", "exact"], "--method"),
                          (["linearize", "chain2", "--export", "ss.txt"],
                           "--export ss.txt: the file must end in .mat or .npz")):
        result = cli(*args)
        assert result.exit_code == 2 and message in result.stderr, result.stderr
    assert not (kit / "results").exists() and not (kit / "ss.txt").exists()


def test_operating_point_at_an_instant_of_the_result_file(kit: Path) -> None:
    from modelkit.linear.operating_point import operating_point
    from modelkit.results import open as open_result

    cli = Cli(kit)
    assert cli("run", "chain2_shaken").exit_code == 0
    kit_obj, _ = read_kit(kit)
    system, _ = analysis_system(kit_obj, scenario_entry(kit_obj, "chain2_shaken"), Changes())
    # through `base: chain2`: `at` from chain2_shaken, inputs, outputs and frequencies from chain2
    a = system.analysis
    assert (a.at, a.at_value) == ("time", pytest.approx(0.123)) and a.fmax == 100.0
    assert [i.name for i in a.inputs] == ["f1", "f2"] and len(a.outputs) == 4
    path = kit / "results" / "chain2_shaken.h5"
    assembly, point = operating_point(system, path)
    with open_result(path) as r:
        i = int(np.argmin(np.abs(r.time - 0.123)))
        assert r.time[i] == pytest.approx(0.123, abs=1e-12)  # a sample at 1000 Hz
        np.testing.assert_array_equal(point.pos[assembly.body_paths.index("m2.body")],
                                      r["bodies/m2.body/position"].data[i])
        np.testing.assert_array_equal(point.u[6:9], r["bodies/m2.body/velocity"].data[i])
        assert np.abs(r["bodies/m2.body/velocity"].data[i]).max() > 1e-4  # a moving state, not the rest
    assert point.t == pytest.approx(0.123) and point.label == "t=0.123 s"
    # linear springs: the model at the instant is the one at rest
    h = response(linear_model(system, path).linear, FREQUENCIES, "direct")
    np.testing.assert_allclose(h, _closed_form(FREQUENCIES), rtol=1e-6)
    # an instant outside the run, and a result file of a changed scenario: exit 2, naming the file
    result = cli("frf", "chain2_shaken", "--at", "t=5 s")
    assert result.exit_code == 2 and "results/chain2_shaken.h5" in result.stderr and "outside" in result.stderr
    # an instant between two samples (1 ms apart): exit 2 naming the file and both neighbours, no
    # interpolated state (operating_point.py) and nothing written
    before = sorted((kit / "results").iterdir())
    result = cli("frf", "chain2_shaken", "--at", "t=0.1234 s")
    assert result.exit_code == 2, result.stderr
    assert "results/chain2_shaken.h5:" in result.stderr and "between the samples 0.123 s and 0.124 s" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and sorted((kit / "results").iterdir()) == before
    result = cli("frf", "chain2_shaken", "--set", "m2.m=1.5 kg")
    assert result.exit_code == 2 and "different version of the scenario" in result.stderr


def test_maxwell_masses_through_the_sparse_path() -> None:
    # 30 masses, each on its own Maxwell element to the ground (n = 180 coordinates: the sparse
    # solver path, with 30 element states): the point receptance of mass j is
    # 1 / (-w^2 m_j + k c i w / (k + c i w)) (closed form of the Maxwell element)
    from dynamics_helpers import body, marker, series_damper, system
    from modelkit.linear.linear_system import SPARSE_MIN_SIZE
    from modelkit.linear.linearize import linearize
    from modelkit.linear.operating_point import static_point
    from modelkit.mbs.assembly import assemble
    from modelkit.mbs.system import AnalysisInput, AnalysisOutput

    k, c, count = 2.0e4, 50.0, 30
    masses = [1.0 + 0.1 * j for j in range(count)]
    bodies, markers, elements = [], [], []
    for j, mass in enumerate(masses):
        bodies.append(body(f"b{j}", mass, (j, 0, -1)))
        markers += [marker(f"g{j}", "ground", (j, 0, 0)), marker(f"b{j}.p", f"b{j}")]
        elements.append(series_damper(f"sd{j}", f"g{j}", f"b{j}.p", k, c))
    a = assemble(system(bodies, markers, elements))
    probe = [0, 17, 29]
    ls = linearize(a, static_point(a), [AnalysisInput(f"f{j}", f"b{j}.p", "force", (0, 0, 1)) for j in probe],
                   [AnalysisOutput(f"z{j}", "displacement", (0, 0, 1), marker=f"b{j}.p") for j in probe])
    assert ls.n == 6 * count >= SPARSE_MIN_SIZE and ls.m == count
    f = np.array([0.5, 10.0, 63.7, 300.0])
    h = response(ls, f, "direct")
    w = 2 * np.pi * f
    maxwell = k * c * 1j * w / (k + c * 1j * w)
    for i, j in enumerate(probe):
        expected = 1.0 / (-w * w * masses[j] + maxwell)
        np.testing.assert_allclose(h[:, i, i], expected, rtol=1e-6)
        off = np.delete(h[:, i, :], i, axis=1)
        assert np.abs(off).max() < 1e-9 * np.abs(expected).min()
    # the three inputs to the one output z17: fewer outputs than inputs, the transposed solution S^T Y = C^T
    one = replace(ls, outputs=ls.outputs[1:2], **{name: getattr(ls, name)[1:2] for name in (
        "output_position", "output_velocity", "output_acceleration", "output_state")})
    h = response(one, f, "direct")[:, 0, :]
    expected = 1.0 / (-w * w * masses[17] + maxwell)
    np.testing.assert_allclose(h[:, 1], expected, rtol=1e-6)
    assert np.abs(h[:, [0, 2]]).max() < 1e-9 * np.abs(expected).min()


def test_spinning_disks_through_the_sparse_path_with_fewer_outputs_than_inputs() -> None:
    # 75 disks (transverse and polar inertia Jt, Jp), each tilting about x and y on a torsional
    # stiffness kt and spinning at Omega: n = 150 coordinates, the sparse solver path, and a
    # non-symmetric S through the gyroscopic coupling. Two inputs (the moments M_x, M_y on disk j)
    # and one output (its tilt theta_x): the transposed solution S^T Y = C^T. Closed form of the
    # disk (Genta, Dynamics of Rotating Systems, 2005, sec. 4.4): [a, g; -g, a] theta = M with
    # a = kt - Jt w^2, g = i w Jp Omega, so theta_x = (a M_x - g M_y) / (a^2 + g^2).
    from modelkit.linear.linear_system import SPARSE_MIN_SIZE, LinearSystem

    jt, jp, kt, spin, count, j = 0.5, 0.2, 2.0e4, 800.0, 75, 40
    n = 2 * count
    gyroscopic = np.kron(np.eye(count), [[0.0, jp * spin], [-jp * spin, 0.0]])
    b, c = np.zeros((n, 2)), np.zeros((1, n))
    b[2 * j, 0] = b[2 * j + 1, 1] = c[0, 2 * j] = 1.0
    ls = LinearSystem(tuple(f"disk{i}.{r}" for i in range(count) for r in ("rx", "ry")), (), jt * np.eye(n),
                      gyroscopic, kt * np.eye(n), np.zeros((n, 0)), np.zeros((0, n)), np.zeros((0, n)),
                      np.zeros((0, 0)), inputs=("mx", "my"), input_matrix=b, outputs=("rx",), output_position=c,
                      output_velocity=np.zeros((1, n)), output_acceleration=np.zeros((1, n)),
                      output_state=np.zeros((1, 0)))
    assert ls.n >= SPARSE_MIN_SIZE
    w = np.array([50.0, 200.0, 600.0])  # rad/s, across the whirls at 96 and 416 rad/s
    h = ls.frequency_response(w)[:, 0, :]
    a, g = kt - jt * w * w, 1j * w * jp * spin
    np.testing.assert_allclose(h[:, 0], a / (a * a + g * g), rtol=1e-9)
    np.testing.assert_allclose(h[:, 1], -g / (a * a + g * g), rtol=1e-9)


def test_blocked_markers_that_over_constrain_a_rigid_body_are_refused(kit: Path) -> None:
    # m1.centre blocked twice: six constraints of rank three, no unique blocked force
    path = kit / "scenarios" / "chain2.yaml"
    path.write_text(path.read_text().replace("  inputs:\n", "  blocked: [m1.centre, m1.centre]\n  inputs:\n", 1))
    result = Cli(kit)("frf", "chain2")
    assert result.exit_code == 2 and "over-constrain" in result.stderr, result.stderr
    assert not (kit / "results").exists()
