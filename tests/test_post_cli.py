"""The post-processing commands on a real (short) result of the bundled drive-unit bench run-up:
every command writes its PNG, CSV and /post group, and bad channels exit with code 2.

The comparison check uses the run itself as the 'measurement', played 1.1 times faster (time
divided and speed multiplied by 1.1): every frequency, the structure's resonances included, is
1.1 times higher, so the measured order cut is the computed one stretched in speed, each measured
resonance peak sits at 1.1 times the computed speed with the same amplitude, and the reported
difference must be -1/11 of the measured peak speed at 0 dB (a relation of the construction, not
of the code)."""

from __future__ import annotations

import csv
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.results import open as open_result
from modelkit.results.writer import ResultWriter
from modelkit.solve.time_integration import integrator
from modelkit_cli.app import app

KIT = Path(__file__).resolve().parents[1]
RUNUP = ["ramp_time=0.05 s", "runup_time=0.5 s", "blend_time=0.05 s", "output_speed=400 rpm"]
T_END = 0.55


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["drive_unit_runup"], [], RUNUP)
    system = replace(system, solver=replace(system.solver, t_end=T_END))
    assembly = assemble(system)
    path = tmp_path_factory.mktemp("post") / "runup.h5"
    writer = ResultWriter(path, assembly, {})
    for chunk in integrator(assembly, system.solver).chunks(T_END):
        writer.append(chunk)
    writer.finish("complete")
    return path


def post(*args: str):
    return CliRunner().invoke(app, ["post", *args], catch_exceptions=False)


@pytest.mark.parametrize("command, group", [
    (["spectrum", "housing.acceleration.z", "--from", "0.4"], "spectrum/housing.acceleration.z"),
    (["spectrogram", "housing.acceleration.z", "--segment", "0.05"], "spectrogram/housing.acceleration.z"),
    (["octave", "housing.acceleration.z", "--weighting", "A"], "octave/housing.acceleration.z"),
    (["orders", "housing.acceleration.z", "--order", "mesh_1", "--revolutions", "2"], "orders/housing.acceleration.z"),
    (["vkf", "housing.acceleration.z", "--order", "mesh_1", "--order", "mesh_2", "--bandwidth", "40"],
     "vkf/housing.acceleration.z"),
    (["campbell", "housing.acceleration.z", "--mode", "1300"], "campbell/housing.acceleration.z"),
    (["transmissibility", "forces/unit.mount_lower.bushing/force:z", "housing.acceleration.z"],
     "transmissibility/unit.mount_lower.bushing_force_z-housing.acceleration.z"),
    (["contributions", "forces/unit.mount_lower.bushing/force:z", "forces/unit.mount_gear_side.bushing/force:z"],
     "contributions/2_forces"),
])
def test_every_command_writes_its_figure_numbers_and_group(run: Path, command: list[str], group: str,
                                                           tmp_path: Path) -> None:
    """The group is /post/<tool>/<label> (modelkit/post/tools.py): the label is the channel without
    its group prefix, characters other than A-Z a-z 0-9 _ . - as _ (<reference>-<response> for a
    transmissibility, <n>_forces for contributions); it holds the CSV's columns with their units."""
    result_file = tmp_path / "runup.h5"
    shutil.copy(run, result_file)  # a fresh copy: no group of another command in it
    png, table = tmp_path / "out.png", tmp_path / "out.csv"
    result = post(command[0], str(result_file), *command[1:], "--plot", str(png), "--csv", str(table))
    assert result.exit_code == 0, result.output
    assert png.stat().st_size > 10_000 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    header, *rows = list(csv.reader(table.open()))
    with open_result(result_file) as r:
        held = {p.rpartition("/")[2] for p, *_ in r.channels() if p.startswith(f"post/{group}/")}
        assert held, f"no group /post/{group}"
        for title, column in zip(header, np.array(rows, dtype=float).T):
            name, unit = title.removesuffix("]").split(" [")  # every column states its unit: `name [unit]`
            # the spectrogram's CSV holds the largest amplitude over time of the map in its group
            stored = r[f"post/{group}/{name if name in held else name.removeprefix('max_')}"]
            assert unit == stored.unit
            np.testing.assert_allclose(column, stored.data if stored.data.ndim == 1 else stored.data.max(axis=1),
                                       rtol=1e-8)  # the CSV keeps 9 digits


def test_order_cut_of_the_mesh_order_peaks_where_the_housing_resonates(run: Path, tmp_path: Path) -> None:
    """mesh_1 = 25 x motor speed: the order cut's CSV lies on the motor-speed axis up to the run-up's end."""
    table = tmp_path / "cut.csv"
    assert post("orders", str(run), "housing.acceleration.z", "--order", "mesh_1", "--revolutions", "2",
                "--csv", str(table), "--plot", str(tmp_path / "cut.png")).exit_code == 0
    rows = list(csv.reader(table.open()))
    assert rows[0][0] == "motor_speed [rpm]" and rows[0][2] == "mesh_1 [m/s^2]"
    speed = np.array([float(r[0]) for r in rows[1:]])
    top = 400 * 62 * 56 / (25 * 23)  # the motor speed at the end of the run-up, rpm
    assert speed.max() == pytest.approx(top, rel=0.02)


def test_compare_reports_the_speed_shift_of_a_stretched_measurement(run: Path, tmp_path: Path) -> None:
    with open_result(run) as r:
        t = r.time
        a = r["sensors/housing/acceleration"].data[:, 2]
        n = r["operating/motor_speed"].data
    measurement = tmp_path / "measured.csv"
    with measurement.open("w") as f:
        f.write("time [s], housing_z [m/s^2], motor_speed [rad/s]\n")
        for row in zip(t / 1.1, a, 1.1 * n):
            f.write(", ".join(repr(float(v)) for v in row) + "\n")
    result = post("compare", str(run), "housing.acceleration.z", str(measurement), "--order", "mesh_1",
                  "--measured", "housing_z", "--measured-speed", "motor_speed", "--revolutions", "2",
                  "--plot", str(tmp_path / "c.png"), "--csv", str(tmp_path / "c.csv"))
    assert result.exit_code == 0, result.output
    same = []  # the pairs of the same resonance (0 dB); peaks that cross other orders may pair otherwise
    for line in result.output.splitlines():
        if "measured" in line and "computed" in line and "dB" in line:
            measured = float(line.split("measured")[1].split("rpm")[0])
            shift, level = line.split(":")[-1].split(",")[:2]
            if abs(float(level.split("dB")[0])) < 0.5:
                same.append((measured, float(shift.split("rpm")[0])))
    assert len(same) >= 2, result.output
    for measured, shift in same:
        assert shift == pytest.approx(-measured / 11, abs=0.01 * measured + 5)


def test_compare_refuses_a_measured_channel_of_another_quantity(run: Path, tmp_path: Path) -> None:
    with open_result(run) as r:
        t, n = r.time, r["operating/motor_speed"].data
    measurement = tmp_path / "measured.csv"
    rows = "".join(f"{float(a)!r}, {float(b)!r}\n" for a, b in zip(t, n))
    measurement.write_text("time [s], motor_speed [rad/s]\n" + rows)
    result = CliRunner().invoke(app, ["post", "compare", str(run), "housing.acceleration.z", str(measurement),
                                      "--order", "mesh_1", "--measured", "motor_speed", "--measured-speed",
                                      "motor_speed", "--plot", str(tmp_path / "c.png")])
    assert result.exit_code == 2, result.output
    assert ("--measured motor_speed is in rad/s, the computed housing.acceleration.z in m/s^2: compare the same "
            "quantity") in result.output
    assert not (tmp_path / "c.png").exists()
    # a mistake in the file: its line, named once
    measurement.write_text("time [s], motor_speed [rad/s]\n0.0, 1.0\nabc, 2.0\n")
    result = CliRunner().invoke(app, ["post", "compare", str(run), "housing.acceleration.z", str(measurement),
                                      "--order", "mesh_1", "--measured", "motor_speed", "--measured-speed",
                                      "motor_speed"])
    assert result.exit_code == 2 and result.output.count("measured.csv") == 1, result.output
    assert "measured.csv:3:" in result.output, result.output


@pytest.mark.parametrize("args, message", [
    (["spectrum", "housing.acceleration"], "no channel 'housing.acceleration'"),
    (["spectrum", "sensors/housing/acceleration"], "is a vector (3 components): give a direction"),
    (["spectrum", "sensors/housing/acceleration:w"], "unknown direction 'w'"),
    (["orders", "housing.acceleration.z", "--order", "mesh1"], "unknown order 'mesh1' (did you mean 'mesh_1'?)"),
    (["octave", "housing.acceleration.z", "--weighting", "B"], "weighting"),
    (["octave", "housing.acceleration.z", "--fraction", "0"], "--fraction must be greater than 0, not 0"),
    (["spectrogram", "housing.acceleration.z", "--f-max", "-10"], "--f-max must be greater than 0, not -10"),
    (["campbell", "housing.acceleration.z", "--f-max", "0"], "--f-max must be greater than 0, not 0"),
    (["vkf", "housing.acceleration.z", "--order", "mesh_1", "--bin", "0"], "--bin must be greater than 0, not 0"),
    (["orders", "housing.acceleration.z", "--max-order", "0"], "--max-order must be greater than 0, not 0"),
    (["orders", "housing.acceleration.z", "--order", "mesh_1", "--order", "mesh_1"], "orders named twice: mesh_1"),
    (["contributions", "forces/unit.mount_lower.bushing/force:z", "forces/unit.mount_lower.bushing/force:z"],
     "force channels named twice: forces/unit.mount_lower.bushing/force:z"),
])
def test_bad_channels_and_options_exit_2_with_one_line(run: Path, args: list[str], message: str) -> None:
    result = CliRunner().invoke(app, ["post", args[0], str(run), *args[1:]])
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert result.output.count("error:") == 1


@pytest.mark.parametrize("command, option, message", [
    (["post", "spectrum", "{run}", "housing.acceleration.z", "--csv", "{run}"], "--csv", "the file must end in .csv"),
    (["post", "spectrum", "{run}", "housing.acceleration.z", "--plot", "{run}/x.png"], "--plot", "is not a folder"),
    (["post", "spectrum", "{run}", "housing.acceleration.z", "--plot", "{tmp}"], "--plot", "must end in .png"),
    (["report", "{run}", "-o", "{run}"], "-o", "the file must end in .html"),
])
def test_outputs_that_would_overwrite_an_input_or_fail_are_refused_first(run: Path, tmp_path: Path, command: list[str],
                                                                         option: str, message: str) -> None:
    """A wrong suffix (the result named as the CSV or the page), a file under a file, a folder: one
    line naming the option, exit 2, before anything is written; the result file is untouched."""
    before = run.read_bytes()
    args = [a.format(run=run, tmp=tmp_path) for a in command]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"error: {option} ") and message in lines[0], result.output
    assert run.read_bytes() == before
    assert not list(tmp_path.iterdir())


def test_post_on_an_interrupted_run_warns(run: Path, tmp_path: Path) -> None:
    import h5py

    partial = tmp_path / "partial.h5"
    shutil.copy(run, partial)
    with h5py.File(partial, "r+") as f:
        f.attrs["status"] = "interrupted"
        end = float(f["time"][-1])
    result = CliRunner().invoke(app, ["post", "spectrum", str(partial), "housing.acceleration.z", "--plot",
                                      str(tmp_path / "s.png"), "--csv", str(tmp_path / "s.csv")])
    assert result.exit_code == 0, result.output
    assert f"warning: {partial} holds a run that is 'interrupted', its channels end at t = {end:g} s" in result.output


def test_report_of_a_file_without_time_writes_nothing(tmp_path: Path) -> None:
    import h5py

    modes = tmp_path / "modes.h5"
    with h5py.File(modes, "w") as f:
        f.attrs["kind"] = "modes"
    result = CliRunner().invoke(app, ["report", str(modes)])
    assert result.exit_code == 2, result.output
    assert "not a time-domain result (no /time; a modes file)" in result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["modes.h5"]


def test_a_post_group_is_replaced_only_when_its_successor_is_complete(run: Path, tmp_path: Path) -> None:
    result_file = tmp_path / "runup.h5"
    shutil.copy(run, result_file)
    args = ["orders", str(result_file), "housing.acceleration.z", "--order", "mesh_1", "--revolutions", "2",
            "--plot", str(tmp_path / "o.png"), "--csv", str(tmp_path / "o.csv")]
    assert post(*args).exit_code == 0
    with open_result(result_file) as r:
        kept = r["post/orders/housing.acceleration.z/mesh_1"].data.copy()
    assert post(*args).exit_code == 0  # written again: the same group, nothing left beside it
    with open_result(result_file) as r:
        groups = {p.split("/")[2] for p, *_ in r.channels() if p.startswith("post/orders/")}
        assert groups == {"housing.acceleration.z"}
        np.testing.assert_array_equal(r["post/orders/housing.acceleration.z/mesh_1"].data, kept)


def test_report_writes_a_page_with_its_figures(run: Path, tmp_path: Path) -> None:
    page = tmp_path / "report.html"
    result = CliRunner().invoke(app, ["report", str(run), "-o", str(page)], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    text = page.read_text()
    assert "Order map at housing" in text and "RMS shares over speed" in text and "Operating speeds" in text
    for name in ("speeds.png", "housing.orders.png", "housing.vkf.shares.png"):
        assert (tmp_path / "report" / name).is_file(), name


def test_spectrum_overlays_a_variant_and_states_its_level_difference(run: Path, tmp_path: Path) -> None:
    """A variant whose housing moves twice as much is 20 lg 2 = +6.0 dB at every line."""
    import h5py

    variant = tmp_path / "doubled.h5"
    shutil.copy(run, variant)
    with h5py.File(variant, "r+") as f:
        f["sensors/housing/acceleration"][...] *= 2.0
    table = tmp_path / "s.csv"
    result = post("spectrum", str(run), "housing.acceleration.z", "--from", "0.4", "--with", str(variant),
                  "--plot", str(tmp_path / "s.png"), "--csv", str(table))
    assert result.exit_code == 0, result.output
    assert result.output.count("doubled +6.0 dB") == 5
    rows = np.array([[float(v) for v in r] for r in list(csv.reader(table.open()))[1:]])
    np.testing.assert_allclose(rows[:, 2], 2.0 * rows[:, 1], rtol=1e-5)  # the CSV keeps 9 digits


def test_order_map_marks_the_orders_of_a_shaft_at_a_fixed_ratio(run: Path, tmp_path: Path) -> None:
    """The motor's 6th electrical order is 6 f1 = 6 p n / (1 - s): order 12 / (1 - s) of the rotor
    speed for the four-pole motor, between 12 (no slip) and 12 / (1 - rated slip) under load, so
    the map over motor speed marks it there (its ratio varies by less than 2 %)."""
    result = post("orders", str(run), "housing.acceleration.z", "--revolutions", "2",
                  "--plot", str(tmp_path / "o.png"), "--csv", str(tmp_path / "o.csv"))
    assert result.exit_code == 0, result.output
    with open_result(run) as r:
        p = r.parameters()["unit.motor.pole_pairs"][0]
        rated_slip = r.parameters()["unit.motor.rated_slip"][0]
    marked = float(result.output.split("motor_6 ~")[1].split(",")[0].split()[0])
    assert 6 * p <= marked <= 6 * p / (1 - rated_slip) + 0.005  # printed to 4 digits
