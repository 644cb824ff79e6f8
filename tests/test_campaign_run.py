"""Running campaigns on the CI oscillator kit: physics of the responses, resume, failures, checks
and JUnit, the process pool against Dask, and bad campaign input."""

from __future__ import annotations

import csv
import math
import sqlite3
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from campaign_helpers import GRID, MASS_KG, oscillator_kit, steady_velocity_rms
from conftest import Cli
from modelkit.campaign.executors import InProcess
from modelkit.campaign.runner import campaign_entry, plan_campaign, run_campaign
from modelkit.kit.index import open_kit


@pytest.fixture
def kit(tmp_path: Path) -> Path:
    return oscillator_kit(tmp_path / "kit", {"grid": GRID})


def _csv(kit: Path, name: str) -> list[list[str]]:
    with (kit / "results/campaigns" / name / "summary.csv").open(newline="") as f:
        return list(csv.reader(f))


def test_responses_match_the_closed_form_steady_state(kit: Path) -> None:
    result = Cli(kit)("campaign", "campaigns/grid.yaml", "--in-process")
    assert result.exit_code == 0, result.stdout + result.stderr
    rows = {r[0]: r for r in _csv(kit, "grid")[1:]}
    header = _csv(kit, "grid")[0]
    assert header == ["variant", "joint.stiffness_z", "joint.damping_z", "status", "velocity_rms [m/s]",
                      "response_frequency [Hz]", "run_id"]
    for name, k, c in (("grid_1", 2.2e6, 2400), ("grid_2", 2.2e6, 3400), ("grid_3", 4.4e6, 2400), ("grid_4", 4.4e6, 3400)):
        assert rows[name][3] == "complete"
        # single-degree-of-freedom steady state (Inman, eq. 2.36); the start transient decays below 1 %
        assert float(rows[name][4]) == pytest.approx(steady_velocity_rms(k, c), rel=0.01)
        # the response is at the force's 50 Hz (one bin of a 0.2 s record is 5 Hz)
        assert abs(float(rows[name][5]) - 50.0) < 2.5
    assert "factor effects" in result.stdout and "joint.stiffness_z" in result.stdout


def test_interrupted_campaign_resumes_with_the_rest_only_and_the_same_summary(kit: Path, tmp_path: Path) -> None:
    kit_obj, engine, _ = open_kit(kit)
    plan = plan_campaign(kit_obj, campaign_entry(kit_obj, "grid"))
    finished = []

    def ctrl_c_after_two(counts, outcome) -> None:
        if outcome is not None:
            finished.append(outcome.variant)
            if len(finished) == 2:
                raise KeyboardInterrupt

    first = run_campaign(kit_obj, engine, plan, InProcess(), progress=ctrl_c_after_two)
    assert first.interrupted and [r.status for r in first.summary.rows] == ["complete", "complete", "pending", "pending"]
    second = run_campaign(kit_obj, engine, plan, InProcess())
    assert second.reused == 2 and [o.variant for o in second.outcomes] == ["grid_3", "grid_4"]
    resumed = Cli(kit)("campaign", "campaigns/grid.yaml", "--in-process")
    assert resumed.exit_code == 0 and "0 run now, 4 complete before" in resumed.stdout
    fresh = oscillator_kit(tmp_path / "fresh", {"grid": GRID})
    assert Cli(fresh)("campaign", "campaigns/grid.yaml", "--in-process").exit_code == 0
    assert _csv(kit, "grid") == _csv(fresh, "grid")


def test_a_failing_variant_is_recorded_and_the_others_complete(kit: Path) -> None:
    # grid_2 cannot write its result file (a folder is in the way): its worker fails with an OSError
    (kit / "results/campaigns/grid/grid_2.h5").mkdir(parents=True)
    result = Cli(kit)("campaign", "campaigns/grid.yaml", "--in-process")
    assert result.exit_code == 1 and "variant grid_2 failed" in result.stderr
    with sqlite3.connect(kit / ".modelkit/index.db") as db:
        rows = db.execute("select v.variant, r.status, r.message, r.traceback_path, r.host, r.wall_time from "
                          "campaign_variants v join runs r on r.id = v.run_id order by v.position").fetchall()
    assert [r[:2] for r in rows] == [("grid_1", "complete"), ("grid_2", "failed"), ("grid_3", "complete"),
                                     ("grid_4", "complete")]
    assert "grid_2.h5" in rows[1][2] and "Traceback" in Path(rows[1][3]).read_text()
    assert all(r[4] and r[5] > 0 for r in rows)
    assert [r[3] for r in rows if r[0] != "grid_2"] == [None, None, None]
    # --fail-fast: the runs after the first failure are not started
    stopped = Cli(kit)("campaign", "campaigns/grid.yaml", "--in-process", "--rerun", "--fail-fast")
    assert stopped.exit_code == 1 and "2 run now" in stopped.stdout


def test_check_exits_non_zero_and_the_junit_xml_names_the_variant(kit: Path) -> None:
    strict = GRID.replace('"velocity_rms < 0.2 m/s"', '"velocity_rms < 0.1 m/s"')
    (kit / "campaigns/strict.yaml").write_text(textwrap.dedent(strict).lstrip("\n"))
    result = Cli(kit)("campaign", "campaigns/strict.yaml", "--in-process", "--check", "--junit", "out/junit.xml")
    assert result.exit_code == 1
    # grid_3 and grid_4 (k = 4.4e6 N/m, f_n = 42 Hz, closer to 50 Hz) exceed 0.1 m/s
    assert "FAIL grid_3: velocity_rms < 0.1 m/s: 0.11" in result.stdout
    suite = ET.parse(kit / "out/junit.xml").getroot().find("testsuite")
    failed = {(c.get("classname"), c.get("name")) for c in suite.iter("testcase") if c.find("failure") is not None}
    assert failed == {("strict.grid_3", "velocity_rms < 0.1 m/s"), ("strict.grid_4", "velocity_rms < 0.1 m/s")}
    assert suite.get("tests") == str(4 + 4 * 2) and suite.get("failures") == "2"
    passing = Cli(kit)("campaign", "campaigns/grid.yaml", "--in-process", "--check")
    assert passing.exit_code == 0 and "FAIL" not in passing.stdout


def test_dask_local_cluster_gives_the_responses_of_the_process_pool(kit: Path, tmp_path: Path) -> None:
    pool = Cli(kit)("campaign", "campaigns/grid.yaml", "--workers", "2")
    assert pool.exit_code == 0, pool.stdout + pool.stderr
    other = oscillator_kit(tmp_path / "dask", {"grid": GRID})
    dask = Cli(other)("campaign", "campaigns/grid.yaml", "--dask", "local", "--workers", "2")
    assert dask.exit_code == 0, dask.stdout + dask.stderr
    assert _csv(kit, "grid") == _csv(other, "grid")
    with sqlite3.connect(other / ".modelkit/index.db") as db:
        assert db.execute("select count(*) from runs where status = 'complete'").fetchone() == (4,)


def test_a_dask_address_that_is_no_scheduler_exits_2(kit: Path) -> None:
    result = Cli(kit)("campaign", "campaigns/grid.yaml", "--dask", "bogus://x")
    assert result.exit_code == 2, result.stdout + result.stderr
    assert result.stderr.strip().startswith("error: --dask bogus://x: cannot reach the scheduler"), result.stderr
    assert "Traceback" not in result.stderr


BAD = {
    "unknown factor path": ("grid:\n  overrides:\n    joint.stifness_z: [1e6 N/m]\n", 6,
                            "override 'joint.stifness_z' matches no parameter (did you mean 'joint.stiffness_z'?)"),
    "unknown implementation": ("variants:\n  v:\n    swaps: {joint: linaer}\n", 6,
                               "unknown implementation 'linaer' of component 'joint_6dof'"),
    "bad unit": ("grid:\n  overrides:\n    joint.stiffness_z: [1e6 N/s]\n", 6, "needs [mass] / [time] ** 2"),
    "empty design": ("design:\n  method: one_at_a_time\n", 4, "the design has no factors"),
    "unknown response channel": ("variants:\n  v: {}\nresponses:\n  r:\n    channel: sensors/mas/velocity:z\n"
                                 "    measure: rms\n    unit: m/s\n", 8, "response 'r': unknown sensor 'mas' (did you mean 'mass'?)"),
    "bad check": ("variants:\n  v: {}\nchecks:\n  - \"nothing < 1\"\n", 7, "unknown response 'nothing'"),
    "bad t_end": ("t_end: 5 m\nvariants:\n  v: {}\n", 4, "'t_end': \"5 m\" has dimension [length]"),
    "response unit of another dimension": ("variants:\n  v: {}\nresponses:\n  r:\n    channel: sensors/mass/velocity:z\n"
                                           "    measure: rms\n    unit: Hz\n", 10, "unit 'Hz' does not fit measure 'rms'"),
    "unknown order": ("variants:\n  v: {}\nresponses:\n  r:\n    channel: sensors/mass/velocity:z\n"
                      "    measure: order_rms\n    order: mesh_1\n    unit: m/s\n", 10,
                      "response 'r': unknown order 'mesh_1' (there are none)"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_campaign_input_is_one_line_exit_2_and_writes_nothing(kit: Path, case: str) -> None:
    body, line, message = BAD[case]
    (kit / "campaigns/bad.yaml").write_text("kind: campaign\nschema: 1\nscenario: ci_oscillator\n" + body)
    result = Cli(kit)("campaign", "campaigns/bad.yaml", "--in-process")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: campaigns/bad.yaml:{line}: ") and message in lines[0], lines
    assert not (kit / "results").exists()
    with sqlite3.connect(kit / ".modelkit/index.db") as db:
        assert db.execute("select count(*) from runs").fetchone() == (0,)
        assert db.execute("select count(*) from campaign_variants").fetchone() == (0,)


def test_show_and_compare_read_the_registry(kit: Path) -> None:
    cli = Cli(kit)
    assert cli("campaign", "campaigns/grid.yaml", "--in-process").exit_code == 0
    shown = cli("campaign", "show", "grid")
    assert shown.exit_code == 0 and shown.stdout.count("complete") == 4
    bars = cli("campaign", "compare", "grid", "--response", "velocity_rms")
    assert bars.exit_code == 0 and (kit / "results/campaigns/grid/velocity_rms.png").stat().st_size > 1000
    over = cli("campaign", "compare", "grid", "--response", "velocity_rms", "--factor", "joint.stiffness_z", "-o", "k.png")
    assert over.exit_code == 0 and (kit / "k.png").is_file()
    unknown = cli("campaign", "compare", "grid", "--response", "velocity")
    assert unknown.exit_code == 2 and "unknown response 'velocity'" in unknown.stderr
    import json

    runs = json.loads(cli("list", "runs", "--json").stdout)  # the run ids are the frozen scenarios' hashes
    with sqlite3.connect(kit / ".modelkit/index.db") as db:
        ids = {row[0] for row in db.execute("select id from runs")}
    assert len(runs) == 4 and {r["id"] for r in runs} == ids and all(len(i) == 64 for i in ids)


def test_ctrl_c_stops_the_pool_and_a_second_run_resumes(kit: Path) -> None:
    import os
    import signal
    import subprocess
    import sys
    import time

    longer = GRID.replace("baseline: grid_1", "baseline: grid_1\n    t_end: 2 s")
    (kit / "campaigns/long.yaml").write_text(textwrap.dedent(longer).lstrip("\n"))
    command = [sys.executable, "-c", "from modelkit_cli.app import main; main()", "campaign", "campaigns/long.yaml",
               "--workers", "1"]
    # the child must see Ctrl-C even when the tests run in a background job (see test_run.py)
    process = subprocess.Popen(command, cwd=kit, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), env=os.environ.copy())
    database, deadline, done = kit / ".modelkit/index.db", time.monotonic() + 120, 0
    while done == 0 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.1)
        if database.exists():
            try:
                with sqlite3.connect(database) as db:
                    done = db.execute("select count(*) from runs where status = 'complete'").fetchone()[0]
            except sqlite3.OperationalError:
                pass  # the tables are being created
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)  # a hang guard, not a timing
    assert process.returncode == 130, stderr.decode()
    assert "interrupted (Ctrl-C): the finished runs are registered" in stderr.decode()
    with sqlite3.connect(database) as db:
        complete = db.execute("select count(*) from runs where status = 'complete'").fetchone()[0]
    assert 1 <= complete < 4
    resumed = Cli(kit)("campaign", "campaigns/long.yaml", "--in-process")
    assert resumed.exit_code == 0 and f"{4 - complete} run now, {complete} complete before" in resumed.stdout


def test_a_modal_campaign_gives_the_first_natural_frequency(kit: Path) -> None:
    # analysis: modal runs modelkit.linear.modal.run_modal per variant; the first natural
    # frequency of the CI oscillator (62.8 kg on k_z, rotations held far stiffer) is the
    # closed form sqrt(k / m) / 2 pi: |lambda| of a damped SDOF is sqrt(k / m) for any damping
    (kit / "campaigns/modal.yaml").write_text(textwrap.dedent("""
        kind: campaign
        schema: 1
        scenario: ci_oscillator
        analysis: modal
        grid:
          overrides:
            joint.stiffness_z: [1.0e6 N/m, 2.2e6 N/m]
        responses:
          f1: {measure: first_frequency, unit: Hz}
        """).lstrip("\n"))
    result = Cli(kit)("campaign", "campaigns/modal.yaml", "--in-process")
    assert result.exit_code == 0, result.stdout + result.stderr
    rows = _csv(kit, "modal")
    column = rows[0].index("f1 [Hz]")
    for row, k in zip(rows[1:], (1.0e6, 2.2e6)):
        assert float(row[column]) == pytest.approx((k / MASS_KG) ** 0.5 / (2 * 3.141592653589793), rel=1e-3)


# the receptance of the CI oscillator's mass along z, 20 - 60 Hz (both natural frequencies of the
# grid below inside)
FRF_SCENARIO = textwrap.dedent("""
    kind: scenario
    schema: 1
    base: ci_oscillator
    analysis:
      type: frf
      at: static
      fmin: 20 Hz
      fmax: 60 Hz
      df: 0.005 Hz
      inputs:
        push: {marker: load_point, quantity: force, direction: [0, 0, 1]}
      outputs:
        lift: {marker: load_point, quantity: displacement, direction: [0, 0, 1]}
    """).lstrip("\n")
FRF_CAMPAIGN = "kind: campaign\nschema: 1\nscenario: ci_oscillator_frf\nanalysis: frf\n"


def test_an_frf_campaign_gives_the_resonance_peak_of_the_oscillator(kit: Path) -> None:
    # analysis: frf writes /frf per variant; for the CI oscillator (m on k_z, c_z; the other
    # directions of the joint far stiffer) the receptance z/F_z peaks at w_d = w_n sqrt(1 - 2 zeta^2)
    # with |H| = 1 / (2 zeta k sqrt(1 - zeta^2)) (Inman, Engineering Vibration, eq. 2.39 - 2.40)
    (kit / "scenarios/ci_oscillator_frf.yaml").write_text(FRF_SCENARIO)
    (kit / "campaigns/frf.yaml").write_text(FRF_CAMPAIGN + textwrap.dedent("""
        grid:
          overrides:
            joint.stiffness_z: [2.2e6 N/m, 4.4e6 N/m]
        responses:
          peak: {channel: frf/lift/push, measure: frf_max, unit: um/N}
          at: {channel: frf/lift/push, measure: frf_peak_frequency, unit: Hz}
        """).lstrip("\n"))
    result = Cli(kit)("campaign", "campaigns/frf.yaml", "--in-process")
    assert result.exit_code == 0, result.stdout + result.stderr
    rows = _csv(kit, "frf")
    peak, at = rows[0].index("peak [um/N]"), rows[0].index("at [Hz]")
    c = 2400.0  # N s/m, joint.damping_z of models/ci_oscillator.yaml
    for row, k in zip(rows[1:], (2.2e6, 4.4e6)):
        zeta = c / (2 * (k * MASS_KG) ** 0.5)
        f_peak = (k / MASS_KG) ** 0.5 * (1 - 2 * zeta**2) ** 0.5 / (2 * math.pi)
        assert float(row[at]) == pytest.approx(f_peak, abs=0.01)
        assert float(row[peak]) == pytest.approx(1e6 / (2 * zeta * k * (1 - zeta**2) ** 0.5), rel=1e-3)


def test_an_frf_response_names_a_pair_of_the_analysis(kit: Path) -> None:
    (kit / "scenarios/ci_oscillator_frf.yaml").write_text(FRF_SCENARIO)
    (kit / "campaigns/frf.yaml").write_text(FRF_CAMPAIGN + textwrap.dedent("""
        grid:
          overrides:
            joint.stiffness_z: [2.2e6 N/m]
        responses:
          peak:
            channel: frf/lfit/push
            measure: frf_max
            unit: m/N
        """).lstrip("\n"))
    result = Cli(kit)("campaign", "campaigns/frf.yaml", "--in-process")
    assert result.exit_code == 2
    assert result.stderr.strip() == ("error: campaigns/frf.yaml:10: response 'peak': unknown analysis output 'lfit' "
                                     "(did you mean 'lift'?)")
    assert not (kit / "results/campaigns/frf").exists()
