"""`modelkit frf` and `modelkit linearize`: the linear analyses of a scenario (modelkit/linear/study.py)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from modelkit.kit.errors import display_path
from modelkit_cli import views

ScenarioArg = Annotated[str, typer.Argument(help="Scenario file or name.")]
InputOption = Annotated[list[str], typer.Option("--input", help="Input of the scenario's analysis (repeatable).")]
OutputOption = Annotated[list[str], typer.Option("--output", help="Output of the scenario's analysis (repeatable).")]
AtOption = Annotated[Optional[str], typer.Option("--at", help="Operating point: static | speed=60km/h | t=12.5s.")]
ResultOption = Annotated[Optional[Path], typer.Option("--result", help="Result file for --at t=... "
                                                                       "(default results/<scenario>.h5).")]
ImplOption = Annotated[list[str], typer.Option("--impl", help="Swap: 'GLOB=implementation' (repeatable).")]
SetOption = Annotated[list[str], typer.Option("--set", help="Override: 'PATH=value' (repeatable).")]
KitOption = Annotated[Optional[Path], typer.Option("--kit", help="Kit folder.")]


def _model(scenario: str, changes, impl, set_, result: Optional[Path], kit: Optional[Path]):
    from modelkit.kit.resolve import scenario_entry
    from modelkit.linear.study import analysis_system, linear_model
    from modelkit_cli.app import _open, kit_folder

    kit_dir = kit_folder(scenario, kit)
    kit_obj, _, _ = _open(kit_dir)
    system, at_where = analysis_system(kit_obj, scenario_entry(kit_obj, scenario), changes, impl, set_)
    return linear_model(system, result or kit_obj.root / "results" / f"{system.scenario}.h5", at_where), kit_obj


def frf(
    scenario: ScenarioArg,
    input_: InputOption = [],
    output: OutputOption = [],
    fmin: Annotated[Optional[str], typer.Option("--fmin", help="Lowest frequency, e.g. '1 Hz'.")] = None,
    fmax: Annotated[Optional[str], typer.Option("--fmax", help="Highest frequency, e.g. '2 kHz'.")] = None,
    df: Annotated[Optional[str], typer.Option("--df", help="Frequency step, e.g. '0.5 Hz'.")] = None,
    at: AtOption = None,
    method: Annotated[Optional[str], typer.Option("--method", help="direct | modal.")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", help="HDF5 file (default results/<scenario>_frf.h5).")] = None,
    result: ResultOption = None,
    impl: ImplOption = [],
    set_: SetOption = [],
    kit: KitOption = None,
) -> None:
    """Frequency response of a scenario's analysis inputs to its outputs: HDF5 /frf and Bode PNGs."""
    from modelkit.linear.study import Changes, frequency_response, write_frequency_response
    from modelkit.output_files import RESULT, checked_output

    checked_output(out, "--out", RESULT)
    model, kit_obj = _model(scenario, Changes(input_, output, at, fmin, fmax, df, method), impl, set_, result, kit)
    response = frequency_response(model)
    path = out or kit_obj.root / "results" / f"{model.system.scenario}_frf.h5"
    written = write_frequency_response(response, path)
    rows = [["coordinates n", model.linear.n], ["element states m", model.linear.m],
            ["operating point", model.linear.operating_point], ["frequencies", len(response.frequency_hz)],
            ["inputs", ", ".join(response.inputs)], ["outputs", ", ".join(response.outputs)],
            ["time: operating point", f"{model.point_time_s:.2f} s"],
            ["time: linearisation", f"{model.linearize_time_s:.2f} s"],
            ["time: frequency response", f"{response.solve_time_s:.2f} s"],
            *[["wrote", display_path(p)] for p in written]]
    views.console.print(views.table(f"frf {model.system.scenario}", ["", "value"], rows))


def linearize(
    scenario: ScenarioArg,
    export: Annotated[Path, typer.Option("--export", help="State space to write: FILE.mat or FILE.npz.")],
    input_: InputOption = [],
    output: OutputOption = [],
    at: AtOption = None,
    result: ResultOption = None,
    impl: ImplOption = [],
    set_: SetOption = [],
    kit: KitOption = None,
) -> None:
    """Linearise a scenario about its operating point and export A, B, C, D with the names."""
    from modelkit.linear.frequency_response import export_state_space
    from modelkit.linear.study import Changes
    from modelkit.output_files import checked_output

    checked_output(export, "--export", (".mat", ".npz"))

    model, _ = _model(scenario, Changes(input_, output, at), impl, set_, result, kit)
    path = export_state_space(model.linear, export)
    ls = model.linear
    rows = [["coordinates n", ls.n], ["element states m", ls.m], ["state-space order", 2 * ls.n + ls.m],
            ["operating point", ls.operating_point], ["inputs", ", ".join(ls.inputs)],
            ["outputs", ", ".join(ls.outputs)], ["time: linearisation", f"{model.linearize_time_s:.2f} s"],
            ["wrote", display_path(path)]]
    views.console.print(views.table(f"linearize {model.system.scenario}", ["", "value"], rows))
