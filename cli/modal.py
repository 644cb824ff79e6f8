"""`modelkit modal`: the modes of a scenario at an operating point, as a table, HDF5 and PNGs."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Optional

import typer
from rich.markup import escape
from rich.table import Table

from modelkit_cli import views


def modal(
    scenario: Annotated[str, typer.Argument(help="Scenario file or name.")],
    at: Annotated[Optional[str], typer.Option("--at", help="static | speed=60km/h | t=12.5s (default: the scenario's analysis: at).")] = None,
    fmax: Annotated[Optional[str], typer.Option("--fmax", help="Highest natural frequency, e.g. 2kHz (default: the scenario's modes_fmax).")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", help="HDF5 file (default results/<scenario>.modes.h5); PNGs beside it.")] = None,
    coupling: Annotated[list[str], typer.Option("--coupling", help="Body path: plot its six rigid-body motions in the modes it dominates (seed 003, Fig. 2; repeatable).")] = [],
    markers: Annotated[list[str], typer.Option("--markers", help="Glob over marker paths: write the mode shapes there too (repeatable).")] = [],
    sensitivity: Annotated[list[str], typer.Option("--sensitivity", help="Glob over element paths: df/ds of each real mode to the element's stiffness (repeatable).")] = [],
    compare: Annotated[Optional[Path], typer.Option("--compare", help="Another modes file: MAC against its modes and the pairing.")] = None,
    impl: Annotated[list[str], typer.Option("--impl", help="Swap: 'GLOB=implementation' (repeatable).")] = [],
    set_: Annotated[list[str], typer.Option("--set", help="Override: 'PATH=value' with unit or '=expression' (repeatable).")] = [],
    kit: Annotated[Optional[Path], typer.Option("--kit", help="Kit folder (default: the nearest folder with components/).")] = None,
) -> None:
    """Modal analysis: natural frequencies, damping ratios, dominant body and coordinate by energy."""
    from modelkit.kit.resolve import scenario_entry
    from modelkit.kit.units import option_to_si
    from modelkit.linear.modal_analysis import mode_table
    from modelkit.linear.modal_study import modal_study, with_operating_point
    from modelkit.linear.modes_file import read_modes
    from modelkit.output_files import RESULT, checked_output
    from modelkit.simulate import prepare
    from modelkit_cli.app import _open, kit_folder

    kit_dir = kit_folder(scenario, kit)
    kit_obj, _, _ = _open(kit_dir)
    fmax_hz = option_to_si("--fmax", fmax, "Hz") if fmax is not None else None
    system = with_operating_point(prepare(kit_obj, scenario_entry(kit_obj, scenario), impl, set_), at)
    output = checked_output(out, "--out", RESULT) or kit_obj.root / "results" / f"{system.scenario}.modes.h5"
    with views.console.status("linearising and solving the eigenproblem"):
        study = modal_study(system, output, fmax_hz, coupling, markers, sensitivity, compare,
                            kit_obj.root / "results" / f"{system.scenario}.h5")
    a = study.analysis
    spin = a.system.spinning[0] if a.system.spinning else None
    whirl = {1: "forward", -1: "backward", 0: "-"}
    rows = [[r.number, f"{r.frequency_hz:.4g}", f"{r.damping_ratio:.4f}", r.dominant_body,
             r.dominant_coordinate.rpartition(".")[2], f"{100 * r.share:.0f} %", *([whirl[r.whirl]] if spin else [])]
            for r in mode_table(a)]
    spinning = ""
    if spin:
        spinning = f"; frequencies seen from the ground, whirl of {spin.body} at {spin.speed * 30 / math.pi:.6g} rpm"
        if not spin.axisymmetric:
            spinning += " (not axisymmetric: the model of the operating instant)"
    views.console.print(views.table(
        escape(f"{system.scenario} at {a.system.operating_point}: {a.modes.count} modes up to {a.fmax_hz:g} Hz "
               f"({a.rigid_body_modes} rigid-body), {a.system.n} coordinates, {a.system.m} element states{spinning}"),
        ["mode", "f [Hz]", "damping ratio", "dominant body", "coordinate", "energy share", *(["whirl"] if spin else [])],
        rows))
    if study.sensitivities is not None:
        s = study.sensitivities
        table = Table(title="df/ds [Hz] of the real modes, element stiffness scaled by (1 + s)", title_justify="left")
        for column in ("mode", "f [Hz]", *s.elements):
            table.add_column(escape(column))
        for k, f in enumerate(a.real_frequencies_hz):
            table.add_row(str(k + 1), f"{f:.4g}", *(f"{v:.3g}" for v in s.table[k]))
        views.console.print(table)
    if study.comparison is not None:
        c = study.comparison
        other = read_modes(c.other).frequencies_hz
        f = a.modes.natural_frequencies_hz
        views.console.print(views.table(
            escape(f"MAC against {c.other} (on the common {c.rows}), pairs with MAC >= 0.5"),
            ["mode", "f [Hz]", "other mode", "other f [Hz]", "MAC", "df [%]"],
            [[p.first + 1, f"{f[p.first]:.4g}", p.second + 1, f"{other[p.second]:.4g}", f"{p.mac:.3f}",
              f"{100 * (f[p.first] - other[p.second]) / other[p.second]:+.2f}" if other[p.second] else "-"]
             for p in c.pairs]))
    views.console.print(escape(f"wrote {study.result}"))
    for plot in study.plots:
        views.console.print(escape(f"wrote {plot}"))
