"""Characteristic curves and time series: CSV with units, inline rows, extrapolation, mistakes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import BASE_KIT, Cli, write_kit
from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs import curves

CURVED = """
kind: implementation
schema: 1
elements:
  spring:
    type: spring_damper
    from: port.a
    to: port.b
    parameters:
      stiffness: 0
      force_curve: ../../_data/progressive.csv
      damping_curve: [[-1 m/s, -2 kN], [0, 0], [1 m/s, 2 kN]]
"""
CSV = """# progressive rubber spring, engineering estimate
deflection [mm], force [kN]
-10, -20
0, 0
5, 5
10, 20
"""


@pytest.fixture
def curved_kit(tmp_path: Path) -> Path:
    kit = write_kit(tmp_path / "kit", {**BASE_KIT, "components/spring/curved/implementation.yaml": CURVED})
    (kit / "components/_data").mkdir(parents=True)
    (kit / "components/_data/progressive.csv").write_text(CSV)
    return kit


def _spring(kit: Path):
    k, problems = read_kit(kit)
    assert not problems
    system = resolve_scenario(k, k.scenarios["sc"], ["st.pair.s=curved"])
    return next(e for e in system.elements if e.path == "st.pair.s.spring")


def test_csv_units_from_the_header_and_inline_rows(curved_kit: Path) -> None:
    spring = _spring(curved_kit)
    # header units: mm -> m, kN -> N (1 mm = 1e-3 m and 1 kN = 1e3 N by definition)
    assert spring.properties["force_curve"] == ((-0.01, -20000.0), (0.0, 0.0), (0.005, 5000.0), (0.01, 20000.0))
    assert spring.properties["damping_curve"] == ((-1.0, -2000.0), (0.0, 0.0), (1.0, 2000.0))


def test_curves_extrapolate_with_their_end_slopes() -> None:
    xs, ys = np.array([0.0, 1.0, 2.0]), np.array([0.0, 1.0, 4.0])
    # beyond the last row the end slope (4 - 1) / (2 - 1) = 3 continues: y(3) = 4 + 3 = 7
    assert curves.value(3.0, xs, ys, 0, 3, True) == pytest.approx(7.0)
    assert curves.value(-1.0, xs, ys, 0, 3, True) == pytest.approx(-1.0)
    assert curves.value(1.5, xs, ys, 0, 3, True) == pytest.approx(2.5)
    # time series hold their end values
    assert curves.value(3.0, xs, ys, 0, 3, False) == 4.0
    # inverse of a strictly increasing curve, also beyond its ends
    assert curves.inverse(7.0, xs, ys, 0, 3) == pytest.approx(3.0)
    assert curves.inverse(2.5, xs, ys, 0, 3) == pytest.approx(1.5)


@pytest.mark.parametrize("text, line, message", [
    ("deflection [mm], force [kN]\n0, 0\n1, x\n", 3, "not a number"),
    ("deflection [s], force [kN]\n0, 0\n1, 1\n", 1, "dimension"),
    ("0, 0\n2, 1\n1, 2\n", 0, "must increase strictly"),
    ("deflection [mm], force [kN]\n0, 0\n1, 1, 5\n", 3, "a table row needs 2 columns (m, N), found 3"),
    ("deflection [mm], force [kN]\n0, 0\n1\n", 3, "a table row needs 2 columns (m, N), found 1"),
])
def test_bad_tables_name_file_and_line(curved_kit: Path, text: str, line: int, message: str) -> None:
    (curved_kit / "components/_data/progressive.csv").write_text(text)
    result = Cli(curved_kit)("resolve", "scenarios/sc.yaml", "--impl", "st.pair.s=curved")
    assert result.exit_code == 2
    first = result.stderr.strip().splitlines()[0]
    assert message in first, first
    if line:
        assert f"components/_data/progressive.csv:{line}:" in first, first
    else:
        assert "components/spring/curved/implementation.yaml:" in first, first
