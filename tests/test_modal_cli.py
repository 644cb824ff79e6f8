"""`modelkit modal` and `modelkit gain` on the bundled kit: files written, and bad input as one
line with exit code 2."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import pytest

from conftest import Cli

KIT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cli() -> Cli:
    return Cli(KIT)


def test_modal_writes_modes_and_plots(cli: Cli, tmp_path: Path):
    out = tmp_path / "stutter.modes.h5"
    result = cli("modal", "engine_stutter_modal", "--coupling", "engine.engine", "--markers", "engine.mount_*",
                 "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "16 modes up to 50 Hz" in " ".join(result.output.split())  # the table title may wrap
    with h5py.File(out) as f:
        g = f["modes"]
        k = g["frequencies"].shape[0]
        assert k == 16 and g["complex_shapes"].shape == (36, 16) and g["real/shapes"].shape[0] == 36
        assert g["frequencies"].attrs["unit"] == "Hz" and np.all(np.diff(g["frequencies"][:]) >= 0)
        assert g["energy/kinetic_by_body"].shape == (6, 16)
        np.testing.assert_allclose(g["energy/kinetic_by_body"][:].sum(axis=0), 1.0, rtol=1e-9)
        assert [n.decode() for n in g["markers/names"][:3]] == ["engine.mount_1.x", "engine.mount_1.y",
                                                                 "engine.mount_1.z"]
        assert g["markers/complex_shapes"].shape == (9, 16)
    for suffix in ("energy_bodies", "energy_kinds", "coupling.engine.engine"):
        png = tmp_path / f"stutter.modes.{suffix}.png"
        assert png.stat().st_size > 10_000, suffix


def test_modal_of_a_spinning_drive_unit_has_the_whirl_column(cli: Cli, tmp_path: Path):
    # The Quickstart's drive unit at 1000 rpm of the output: the motor rotor spins fastest
    # (the gear ratio 62 / 25 x 56 / 23 = 6.04 of models/drive_unit.yaml less the slip), the
    # table names it with its speed and gets a whirl column that /modes/whirl holds per mode.
    out = tmp_path / "spinning.modes.h5"
    result = cli("modal", "quickstart", "--at", "speed=1000 rpm", "--fmax", "300 Hz", "--out", str(out))
    assert result.exit_code == 0, result.output
    text = " ".join(result.output.split())
    assert "whirl of unit.motor.rotor at" in text and "frequencies seen from the ground" in text
    with h5py.File(out) as f:
        g = f["modes"]
        whirl = g["whirl"][:]
        assert g.attrs["spinning_body"] == "unit.motor.rotor"
        assert 5500 < g.attrs["spin_speed"] * 30 / np.pi < 6040  # rpm: 6038 x (1 - slip)
        assert whirl.shape == g["frequencies"].shape and set(whirl.tolist()) <= {-1, 0, 1}
    rows = [line for line in result.output.splitlines() if line.startswith("│ ") and "Hz" not in line]
    words = {1: "forward", -1: "backward", 0: "-"}
    assert [row.split("│")[-2].strip() for row in rows] == [words[int(w)] for w in whirl]


@pytest.mark.parametrize("args, message", [
    (["quickstart", "--at", "speed=60"], "--at: speed: '60' needs a unit"),
    (["quickstart", "--at", "rest"], "--at: 'rest' must be 'static', 'speed=<speed>'"),
    (["quickstart", "--fmax", "2 kV"], "--fmax:"),
    (["no_such_scenario"], "no_such_scenario"),
    (["engine_stutter_modal", "--coupling", "engine"], "--coupling: unknown body 'engine'"),
    (["engine_stutter_modal", "--markers", "nowhere.*"], "--markers: 'nowhere.*' matches no marker"),
])
def test_modal_bad_input_is_one_line_and_exit_2(cli: Cli, tmp_path: Path, args, message):
    out = tmp_path / "bad.modes.h5"
    result = cli("modal", *args, "--out", str(out))
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], result.output
    assert not out.exists()


def test_modal_sensitivity_table(cli: Cli, tmp_path: Path):
    # the sensitivities of all modes to all elements sum to f / 2 when the elements make up the
    # whole stiffness (Euler's theorem, tests/test_sensitivity.py); here every element is chosen
    out = tmp_path / "s.modes.h5"
    result = cli("modal", "engine_stutter_modal", "--fmax", "20 Hz", "--sensitivity", "*", "--out", str(out))
    assert result.exit_code == 0, result.output
    with h5py.File(out) as f:
        table, frequencies = f["modes/real/sensitivity"][:], f["modes/real/frequencies"][:]
        assert len(f["modes/real/elements"]) == 11
    np.testing.assert_allclose(table.sum(axis=1), frequencies / 2, rtol=2e-3)


def test_modal_compare_pairs_modes_by_mac(cli: Cli, tmp_path: Path):
    # the basis against itself: every mode pairs with itself at MAC 1 (Allemang); against the
    # model with mount M3 50 % stiffer: the engine modes M3 takes part in move up, and every
    # mode still finds its partner (MAC > 0.5), the body and wheel modes at nearly 1
    basis = tmp_path / "basis.modes.h5"
    assert cli("modal", "engine_stutter_modal", "--out", str(basis)).exit_code == 0
    same = tmp_path / "same.modes.h5"
    result = cli("modal", "engine_stutter_modal", "--compare", str(basis), "--out", str(same))
    assert result.exit_code == 0, result.output
    with h5py.File(same) as f:
        np.testing.assert_allclose(np.diag(f["modes/mac/matrix"][:]), 1.0, rtol=1e-9)
        np.testing.assert_array_equal(f["modes/mac/pairs"][:], np.column_stack([np.arange(1, 17)] * 2))
    stiff = tmp_path / "stiff.modes.h5"
    result = cli("modal", "engine_stutter_modal", "--compare", str(basis), "--out", str(stiff),
                 "--set", "mount_3.dynamic_stiffness_z=240 N/mm", "--set", "mount_3.dynamic_stiffness_x=150 N/mm")
    assert result.exit_code == 0, result.output
    with h5py.File(stiff) as f, h5py.File(basis) as g:
        pairs = f["modes/mac/pairs"][:] - 1
        mac = f["modes/mac/matrix"][:]
        assert len(pairs) == 16 and min(mac[i, j] for i, j in pairs) > 0.5
        shift = [f["modes/frequencies"][i] / g["modes/frequencies"][j] - 1 for i, j in pairs]
        assert max(shift) > 0.05 and abs(min(shift)) < 0.01  # the modes with M3 move up


def test_modal_compare_with_a_bad_file(cli: Cli, tmp_path: Path):
    bad = tmp_path / "bad.h5"
    bad.write_text("not hdf5")
    out = tmp_path / "x.modes.h5"
    result = cli("modal", "engine_stutter_modal", "--compare", str(bad), "--out", str(out))
    assert result.exit_code == 2 and "not a modes file" in result.output and not out.exists()


def test_modal_on_the_quickstart(cli: Cli, tmp_path: Path):
    # the bench drive unit at its static point (the scenario has no analysis key: at static,
    # fmax 2 kHz by default; here 1 kHz): 24 coordinates (4 bodies), 15 element states; every
    # mode is damped (mounts, bearings, gear mesh), its energy shares sum to 1
    out = tmp_path / "qs.modes.h5"
    result = cli("modal", "quickstart", "--fmax", "1 kHz", "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "quickstart at static" in " ".join(result.output.split())
    with h5py.File(out) as f:
        g = f["modes"]
        assert g.attrs["operating_point"] == "static" and g["coordinates"].shape == (24,)
        k = g["frequencies"].shape[0]
        assert k > 5 and g["state_shapes"].shape == (15, k) and g["frequencies"][-1] <= 1000.0
        np.testing.assert_allclose(g["energy/kinetic"][:].sum(axis=0), 1.0, rtol=1e-9)
        assert np.all((g["damping_ratio"][:] > 0) & (g["damping_ratio"][:] < 1))
    for suffix in ("energy_bodies", "energy_kinds"):
        assert (tmp_path / f"qs.modes.{suffix}.png").stat().st_size > 10_000
