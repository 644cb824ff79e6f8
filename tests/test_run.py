"""`modelkit run` and `modelkit results` on the test kit: complete, failed and interrupted runs."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import Cli
from modelkit.results import open as open_result

UNSTABLE = """
kind: component
schema: 1
default: soft
ports:
  a: {}
  b: {}
"""
# A force curve with a negative slope of -1e12 N/m: the element pushes harder the more it is
# compressed, so the hanging masses run away and Newton cannot converge.
UNSTABLE_IMPL = """
kind: implementation
schema: 1
elements:
  spring:
    type: spring_damper
    from: port.a
    to: port.b
    parameters:
      stiffness: 0
      force_curve: [[0, 0], [1e-3, -1e9]]
"""


def test_run_writes_a_complete_result(cli: Cli, kit_dir: Path) -> None:
    result = cli("run", "scenarios/sc.yaml", "--t-end", "50 ms", "-o", "out/sc.h5")
    assert result.exit_code == 0, result.stdout + result.stderr
    assert "complete" in result.stdout
    with open_result(kit_dir / "out/sc.h5") as r:
        assert r.status == "complete"
        t = r.time
        # output grid of the scenario's default rate, 8192 Hz, from 0 to t_end
        np.testing.assert_allclose(np.diff(t), 1 / 8192, rtol=1e-9)
        assert t[-1] <= 0.05 + 1e-12 and t[-1] > 0.05 - 1 / 8192
        tip = r["sensors/tip/acceleration"]
        assert tip.unit == "m/s^2" and tip.data.shape == (t.size, 3)
        assert r["forces/st.pair.s.spring/force"].unit == "N"
        assert r.parameters()["st.p.m"][0] == 10.0
        assert r.attrs["scenario_sha256"]
        # the solver's progress per chunk: cumulative, ending at the run's totals and at t_end
        steps, newton = r["solver/steps"].data, r["solver/newton_iterations"].data
        assert np.all(np.diff(steps) >= 0) and np.all(np.diff(r["solver/wall_time"].data) >= 0)
        assert steps[-1] == r.attrs["steps"] and newton[-1] == r.attrs["newton_iterations"]
        assert r["solver/time"].data[-1] == pytest.approx(t[-1])
        from modelkit.results.progress import solver_phases

        phases = solver_phases(r, phases=4)
        assert phases[0].start_s == 0.0 and phases[-1].end_s == pytest.approx(t[-1])
        assert sum(p.steps for p in phases) == r.attrs["steps"]
        assert sum(p.newton_iterations for p in phases) == r.attrs["newton_iterations"]
    listed = cli("results", "out/sc.h5")
    assert listed.exit_code == 0 and "sensors/tip/acceleration" in listed.stdout
    with sqlite3.connect(kit_dir / ".modelkit/index.db") as db:
        assert db.execute("select status from runs").fetchall() == [("complete",)]


def test_solver_failure_exits_1_and_keeps_a_failed_file(cli: Cli, kit_dir: Path) -> None:
    (kit_dir / "components/spring/unstable").mkdir()
    (kit_dir / "components/spring/unstable/implementation.yaml").write_text(UNSTABLE_IMPL)
    result = cli("run", "scenarios/sc.yaml", "--impl", "st.pair.s=unstable", "--t-end", "0.5 s")
    assert result.exit_code == 1, result.stdout + result.stderr
    assert "did not converge at t =" in result.stdout
    with open_result(kit_dir / "results/sc.h5") as r:
        assert r.status == "failed" and "did not converge" in r.attrs["message"]
        assert r.time.size >= 1


def test_bad_run_options_exit_2(cli: Cli) -> None:
    assert cli("run", "scenarios/sc.yaml", "--t-end", "5 m").exit_code == 2
    short = cli("run", "scenarios/sc.yaml", "--t-end", "1e-9 s")  # a result needs one output sample at least
    assert short.exit_code == 2 and "--t-end 1e-09 s must be at least one output sample" in short.stderr
    bad = cli("run", "scenarios/sc.yaml", "--solver", "euler")
    assert bad.exit_code == 2 and "--solver must be" in bad.stderr


def test_results_of_a_file_without_time_exit_2(cli: Cli, kit_dir: Path) -> None:
    import h5py

    with h5py.File(kit_dir / "modes.h5", "w") as f:
        f.attrs["kind"] = "modes"
    listed = cli("results", "modes.h5")
    assert listed.exit_code == 2
    assert listed.stderr.strip() == "error: modes.h5: not a time-domain result (no /time; a modes file)"


def test_ctrl_c_leaves_a_readable_partial_file(kit_dir: Path) -> None:
    modelkit = Path(sys.executable).with_name("modelkit")
    # a short run first, so that the kernels are compiled and cached: Ctrl-C during numba's
    # compilation is only seen when it returns, which on a loaded 2-core machine takes minutes
    subprocess.run([str(modelkit), "run", "scenarios/sc.yaml", "--t-end", "0.01 s", "-o", "results/warm.h5"],
                   cwd=kit_dir, check=True, capture_output=True)
    # the child must see Ctrl-C even when the tests run in a background job (where the shell
    # ignores SIGINT, and an ignored signal stays ignored across exec)
    process = subprocess.Popen([str(modelkit), "run", "scenarios/sc.yaml", "--t-end", "600 s"],
                               cwd=kit_dir, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               env={**os.environ, "PYTHONUNBUFFERED": "1"},
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    result_file = kit_dir / "results/sc.h5"
    deadline = time.monotonic() + 60
    while not result_file.exists() and time.monotonic() < deadline:
        time.sleep(0.2)
    time.sleep(2.0)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=300)  # a hang guard, not a timing
    assert process.returncode == 130, (process.returncode, out.decode()[-2000:], err.decode()[-2000:])
    with open_result(result_file) as r:
        assert r.status == "failed" and "interrupted" in r.attrs["message"]
        assert r.time.size > 1
