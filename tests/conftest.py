"""A small kit written into a temporary folder, and a way to run the CLI on it.

The kit nests three levels (tower > stack > pair), mirrors one instance, swaps a spring
implementation, and sets one parameter at every override layer.
"""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from modelkit_cli.app import OPTIONS, app


def _shared_data(name: str) -> Path | None:
    """A data set of the project's shared folder (FE models written by other codes): in
    $MODELKIT_SHARED_DATA, in ../shared/data beside the repository, or in /work/shared/data."""
    root = Path(__file__).resolve().parents[1]
    for folder in (os.environ.get("MODELKIT_SHARED_DATA", ""), root.parent / "shared" / "data", "/work/shared/data"):
        if folder and (Path(folder) / name / "mass.mtx.gz").is_file():
            return Path(folder) / name
    return None


HEX27 = _shared_data("cantilever_hex27")  # the solid Hex27 cantilever and its Exudyn figures (README)
needs_hex27 = pytest.mark.skipif(HEX27 is None, reason="shared/data/cantilever_hex27 not found")

BASE_KIT = {
    "components/mass/component.yaml": """
        kind: component
        schema: 1
        description: a point-like rigid mass
        default: point
        markers:
          centre: {description: centre of mass}
          top: {description: top face}
          side: {description: "left face, rotated 30 deg about z"}
        parameters:
          m: {unit: kg, default: 10 kg, min: 0.1 kg, description: mass}
          size: {unit: mm, default: 100 mm, min: 0 mm}
          layer: {unit: N, description: set at every override layer}
        """,
    "components/mass/point/implementation.yaml": """
        kind: implementation
        schema: 1
        parameters:
          layer: 1 N
        bodies:
          body:
            mass: =m
            inertia: [=m * size**2 / 6, =m * size**2 / 6, =m * size**2 / 6, "0.01 kg*m^2", 0, 0]
        markers:
          centre: {body: body}
          top: {body: body, position: [0, 0, =size / 2]}
          side: {body: body, position: [0, =2 * size, 0], rotation: [0, 0, 30]}
        """,
    "components/spring/component.yaml": """
        kind: component
        schema: 1
        default: linear
        ports:
          a: {description: first end}
          b: {description: second end}
        parameters:
          k: {unit: N/mm, default: 100 N/mm, min: 0 N/mm}
          c: {unit: N*s/m, default: 10}
        """,
    "components/spring/linear/implementation.yaml": """
        kind: implementation
        schema: 1
        elements:
          spring:
            type: spring_damper
            from: port.a
            to: port.b
            parameters: {stiffness: =k, damping: =c}
        """,
    "components/spring/bushing/implementation.yaml": """
        kind: implementation
        schema: 1
        local_parameters:
          k_rot: {unit: N*m/rad, default: 500 N*m/rad}
        elements:
          bush:
            type: bushing
            from: port.a
            to: port.b
            parameters:
              stiffness: [=k, =k, =k, =k_rot, =k_rot, =k_rot]
        """,
    "components/anchor/component.yaml": """
        kind: component
        schema: 1
        default: fixed
        markers:
          point: {description: a point of the ground}
        """,
    "components/anchor/fixed/implementation.yaml": """
        kind: implementation
        schema: 1
        markers:
          point: {body: ground}
        """,
    "models/pair.yaml": """
        kind: model
        schema: 1
        instances:
          m1: {component: mass}
          m2: {component: mass, position: [0, 0, 1 m]}
          s: {component: spring}
        connections:
          s.a: m1.top
          s.b: m2.centre
        markers:
          top: m2.top
        """,
    "models/stack.yaml": """
        kind: model
        schema: 1
        parameters:
          height: {unit: m, default: 1 m}
        ports:
          base: {description: where the stack stands}
        instances:
          p: {component: mass, position: [0, 0, =height]}
          pair: {model: pair, position: [1 m, 0, 0], rotation: [0, 0, 90]}
          s0: {component: spring}
        connections:
          s0.a: port.base
          s0.b: pair.m1.centre
        overrides:
          "pair.m*.layer": 3 N
        """,
    "models/tower.yaml": """
        kind: model
        schema: 1
        instances:
          anchor: {component: anchor, position: [1 m, 2 m, 0]}
          st: {model: stack, position: [0, 2 m, 0], rotation: [90, 0, 0]}
          left: {model: pair, position: [0, -3 m, 0], mirror: xz}
        connections:
          st.base: anchor.point
        overrides:
          "st.pair.m1.layer": 4 N
        """,
    "loadcases/lc.yaml": """
        kind: loadcase
        schema: 1
        parameters:
          F0: {unit: N, default: 100 N}
        overrides:
          "st.pair.m1.layer": 5 N
          "left.m2.layer": 5 N
        excitations:
          push:
            type: force
            marker: st.pair.top
            parameters: {direction: [0, 0, 1], waveform: harmonic, amplitude: =F0, frequency: 50 Hz}
        """,
    "scenarios/sc.yaml": """
        kind: scenario
        schema: 1
        model: tower
        loadcase: lc
        swaps:
          "st.s0": bushing
        overrides:
          "left.m2.layer": 6 N
        solver: {t_end: 1 s}
        outputs:
          sensors:
            tip: {marker: st.pair.top}
        """,
}


def write_kit(root: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
    return root


@pytest.fixture
def kit_dir(tmp_path: Path) -> Path:
    return write_kit(tmp_path / "kit", BASE_KIT)


class Cli:
    """Runs `modelkit ARGS` in-process inside a kit folder and keeps the result."""

    def __init__(self, cwd: Path) -> None:
        self.cwd = cwd
        self.runner = CliRunner()

    def __call__(self, *args: str):
        import os

        OPTIONS.kit = OPTIONS.db = None
        OPTIONS.debug = False
        old = os.getcwd()
        os.chdir(self.cwd)
        try:
            return self.runner.invoke(app, list(args), catch_exceptions=False)
        finally:
            os.chdir(old)


@pytest.fixture
def cli(kit_dir: Path) -> Cli:
    return Cli(kit_dir)
