"""`modelkit flex`: build flexible-body files from flex specs, and show what a file holds."""

from __future__ import annotations

import functools
import json
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, Optional

import numpy as np
import typer
from rich.markup import escape
from rich.table import Table

from modelkit.kit.errors import KitError, Where, display_path
from modelkit_cli import views

flex_app = typer.Typer(no_args_is_help=True, help="Flexible bodies: build files from flex specs, show a file.")

STATUS_STYLE = {"ok": "[green]ok[/green]", "warn": "[yellow]warn[/yellow]", "info": ""}


def _reports_kit_errors(command: Callable[..., Any]) -> Callable[..., Any]:
    """The app's `reports_kit_errors`, looked up when the command runs (no import cycle)."""

    @functools.wraps(command)
    def guarded(*args: Any, **kwargs: Any) -> Any:
        from modelkit_cli.app import reports_kit_errors

        return reports_kit_errors(command)(*args, **kwargs)

    return guarded


@flex_app.command("build")
@_reports_kit_errors
def build(
    spec: Annotated[Path, typer.Argument(help="Flex spec (YAML, kind: flexible_body).")],
    output: Annotated[Optional[Path], typer.Option("-o", "--output", help="Write here instead of the spec's `output`.")] = None,
    json_: Annotated[bool, typer.Option("--json", help="Print the build report as JSON.")] = False,
) -> None:
    """Build the FE model of a flex spec, reduce it (Craig-Bampton) and write the flexible-body file."""
    from modelkit.flex.spec import build_flexible_body
    from modelkit.output_files import RESULT, checked_output

    checked_output(output, "-o", RESULT)
    if json_:
        _, report = build_flexible_body(spec, output)
        views.console.print_json(json.dumps(report.as_dict()))
        return
    with views.console.status("building") as status:
        _, report = build_flexible_body(spec, output, lambda msg: status.update(escape(msg)))
    table = Table(title=f"flexible body {display_path(spec)}", title_justify="left")
    for column in ("check", "body", "reference", ""):
        table.add_column(column, overflow="fold")
    for check in report.checks:
        table.add_row(escape(check.name), escape(check.value), escape(check.reference), STATUS_STYLE.get(check.status, ""))
    views.console.print(escape(f"source: {report.source}"))
    views.console.print(f"FE model: {report.fe_nodes} nodes, {report.fe_dofs} DOF; interfaces: {report.interfaces}")
    views.console.print(table)
    size = report.file_size / 1024
    views.console.print(escape(f"wrote {display_path(report.output)} ({size:.0f} KiB, {report.n_modes} modal coordinates)"))
    if not report.ok:
        views.console.print("[yellow]some checks warn: see the table[/yellow]")


def _read(path: Path):
    from modelkit.flex.body_file import read_flexible_body

    if not path.is_file():
        raise KitError("file not found", Where(path, 0))
    try:
        return read_flexible_body(path)
    except (OSError, ValueError, KeyError) as exc:
        raise KitError(f"not a readable flexible-body file: {exc}", Where(path, 0)) from None


@flex_app.command("show")
@_reports_kit_errors
def show(
    file: Annotated[Path, typer.Argument(help="Flexible-body file (.h5).")],
    json_: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False,
    modes: Annotated[int, typer.Option("--modes", help="Show at most this many modes (0: all).")] = 0,
) -> None:
    """Nodes with coordinates, modes with frequencies and damping, and the provenance of a file."""
    body = _read(file)
    zeta = _damping_ratios(body)
    names = {int(i.get("node", -1)): i.get("name", "") for i in
             body.provenance.get("reduction", {}).get("interfaces", []) if isinstance(i, dict)}
    if json_:
        views.console.print_json(json.dumps({
            "file": str(file),
            "mass": body.mass,
            "centre_of_mass": (body.first_moment / body.mass).tolist(),
            "nodes": [{"id": int(n), "xyz": x.tolist(), "interface": i < body.interface_nodes, "name": names.get(int(n), "")}
                      for i, (n, x) in enumerate(zip(body.node_ids, body.node_xyz))],
            "frequencies_hz": body.frequencies.tolist(),
            "damping_ratios": zeta.tolist(),
            "rayleigh": list(body.rayleigh),
            "provenance": body.provenance,
        }))
        return
    c = body.first_moment / body.mass
    views.console.print(escape(
        f"{display_path(file)}: {body.n_modes} modal coordinates, {body.node_ids.size} nodes "
        f"({body.interface_nodes} interface), mass {body.mass:.6g} kg, centre of mass "
        f"[{c[0]:.4g}, {c[1]:.4g}, {c[2]:.4g}] m"
    ))
    nodes = Table(title="nodes", title_justify="left")
    for column in ("id", "name", "kind", "x m", "y m", "z m"):
        nodes.add_column(column, justify="right" if column.endswith(" m") or column == "id" else "left")
    for i, (node, xyz) in enumerate(zip(body.node_ids, body.node_xyz)):
        nodes.add_row(str(int(node)), escape(names.get(int(node), "")), "interface" if i < body.interface_nodes else "output",
                      *(f"{v:.6g}" for v in xyz))
    views.console.print(nodes)
    table = Table(title="modes", title_justify="left")
    for column in ("mode", "frequency Hz", "damping ratio"):
        table.add_column(column, justify="right")
    count = body.n_modes if modes <= 0 else min(modes, body.n_modes)
    for k in range(count):
        table.add_row(str(k + 1), f"{body.frequencies[k]:.6g}", f"{zeta[k]:.4g}")
    views.console.print(table)
    if count < body.n_modes:
        views.console.print(f"... {body.n_modes - count} more (--modes 0 shows all)")
    if body.modal_damping is not None:
        views.console.print("damping: modal ratios (per mode, above)")
    else:
        alpha, beta = body.rayleigh
        views.console.print(f"damping: Rayleigh D = alpha M + beta K, alpha {alpha:.6g} 1/s, beta {beta:.6g} s")
    views.console.print("provenance:")
    for key in sorted(body.provenance):
        value = body.provenance[key]
        text = value if isinstance(value, str) else json.dumps(value, sort_keys=True)
        if len(text) > 300:
            text = text[:297] + "..."
        views.console.print(escape(f"  {key}: {text}"))


def _damping_ratios(body) -> np.ndarray:
    if body.modal_damping is not None:
        return np.asarray(body.modal_damping, float)
    alpha, beta = body.rayleigh
    w = 2.0 * np.pi * np.asarray(body.frequencies, float)
    with np.errstate(divide="ignore"):
        return np.where(w > 0, alpha / (2.0 * np.where(w > 0, w, 1.0)) + beta * w / 2.0, np.inf)
