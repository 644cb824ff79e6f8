"""Printing for the command line: rich tables and trees, or JSON."""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table
from rich.tree import Tree

from modelkit.kit.errors import KitError, did_you_mean, display_path

# The kit and the solver load on demand, in the functions that use them: commands on result files
# start in 0.2 s instead of 1.5 s.
if TYPE_CHECKING:
    from modelkit.kit.folder import Kit
    from modelkit.kit.index import SyncReport
    from modelkit.mbs.system import InstanceNode, System

console = Console(highlight=False, soft_wrap=False, width=160)
error_console = Console(stderr=True, highlight=False, soft_wrap=True)

COLUMNS = {
    "components": ["name", "implementations", "default_implementation", "description"],
    "implementations": ["component", "name", "bodies", "elements", "description"],
    "models": ["name", "description"],
    "loadcases": ["name", "excitations", "description"],
    "scenarios": ["name", "model", "loadcase", "swaps", "description"],
    "campaigns": ["name", "scenario", "description"],
    "runs": ["id", "scenario", "status", "started", "wall_time", "result_path"],
}


def error(message: str) -> None:
    error_console.print(f"error: {message}", markup=False)


def warning(message: str) -> None:
    error_console.print(f"warning: {message}", markup=False)


def _cell(value: Any) -> str:
    if isinstance(value, list):
        return ", ".join(str(v) for v in value)
    return "" if value is None else str(value)


def _table(title: str | None, columns: list[str], rows: list[list[Any]]) -> Table:
    table = Table(title=title, title_justify="left", show_lines=False)
    for column in columns:
        table.add_column(column.replace("_", " "), overflow="fold")
    for row in rows:
        table.add_row(*(_cell(v) for v in row))
    return table


def table(title: str | None, columns: list[str], rows_: list[list[Any]]) -> Table:
    """A rich table of rows (cells turned into text)."""
    return _table(title, columns, rows_)


def to_json(data: Any) -> str:
    return json.dumps(data, indent=2, default=lambda o: str(o) if isinstance(o, Path) else repr(o))


def rows(what: str, data: list[dict[str, Any]], as_json: bool) -> None:
    if as_json:
        console.print_json(to_json(data)) if data else console.print("[]")
        return
    columns = COLUMNS[what]
    console.print(_table(f"{what} ({len(data)})", columns, [[r.get(c) for c in columns] for r in data]))


def _parameter_table(title: str, params: list[dict[str, Any]]) -> Table:
    return _table(title, ["name", "unit", "default", "min", "max", "description"],
                  [[p["name"], p["unit"], p["default"], p["minimum"], p["maximum"], p["description"]] for p in params])


def show(kit: Kit, engine: Any, what: str, name: str, as_json: bool) -> None:
    from modelkit.kit.catalog import component_details, model_instances

    if what == "component":
        details = component_details(engine, name)
        if as_json:
            console.print_json(to_json(details))
            return
        console.print(f"[bold]component {name}[/bold]: {details['description']}")
        console.print(f"default implementation: {details['default_implementation']}   file: {details['path']}")
        console.print(_table("implementations", ["name", "bodies", "elements", "description"],
                             [[i["name"], i["bodies"], i["elements"], i["description"]] for i in details["implementations"]]))
        console.print(_table("ports", ["name", "description"],
                             [[p["name"], p["description"]] for p in details["ports"]]))
        console.print(_table("markers", ["name", "description"],
                             [[m["name"], m["description"]] for m in details["markers"]]))
        console.print(_parameter_table("parameters", details["parameters"]))
        by_impl: dict[str, list[dict[str, Any]]] = {}
        for p in details["local_parameters"]:
            by_impl.setdefault(p["implementation"], []).append(p)
        for impl, params in sorted(by_impl.items()):
            console.print(_parameter_table(f"local parameters of implementation '{impl}'", params))
        return
    tables = {"model": kit.models, "loadcase": kit.loadcases, "scenario": kit.scenarios}
    if what not in tables:
        raise KitError(f"cannot show '{what}'" + did_you_mean(what, ["component", *tables]))
    if name not in tables[what]:
        raise KitError(f"unknown {what} '{name}'" + did_you_mean(name, tables[what]))
    entry = tables[what][name]
    if as_json:
        console.print_json(to_json(entry.doc.model_dump(mode="json", by_alias=True)))
        return
    console.print(f"[bold]{what} {name}[/bold]: {entry.doc.description}   file: {display_path(entry.path)}")
    doc = entry.doc
    if what == "model":
        tree = Tree(f"[bold]{name}[/bold]")
        _model_tree(tree, name, model_instances(engine), kit, depth=0)
        console.print(tree)
        if doc.ports:
            console.print(_table("ports", ["name", "description"], [[k, v.description] for k, v in doc.ports.items()]))
        if doc.markers:
            console.print(_table("exported markers", ["name", "is"], [[k, v] for k, v in doc.markers.items()]))
    if what in ("model", "loadcase") and doc.parameters:
        console.print(_table("parameters", ["name", "unit", "default", "min", "max", "description"],
                             [[k, p.unit, p.default, p.min, p.max, p.description] for k, p in doc.parameters.items()]))
    if what == "loadcase":
        console.print(f"gravity: {doc.gravity}")
        console.print(_table("excitations", ["name", "type", "marker", "parameters"],
                             [[k, e.type, e.marker, e.parameters] for k, e in doc.excitations.items()]))
        if doc.instances:
            console.print(_table("extra instances", ["name", "of"],
                                 [[k, i.component or i.model] for k, i in doc.instances.items()]))
    if what == "loadcase" and doc.overrides:
        console.print(_table("overrides", ["path", "value"], [[k, v] for k, v in doc.overrides.items()]))
    if what == "scenario":
        from modelkit.kit.scenario_base import effective_scenario

        eff = effective_scenario(kit, kit.scenarios[name])
        if doc.base:
            console.print("bases: " + " -> ".join(e.name for e in eff.chain))
        console.print(f"model: {eff.model.value}   loadcase: {eff.loadcase.value}")
        console.print(_table("swaps", ["instances", "implementation", "from"],
                             [[p, v, str(w)] for p, v, w in eff.swaps]))
        if eff.overrides:
            console.print(_table("overrides", ["path", "value", "from"], [[p, v, str(w)] for p, v, w in eff.overrides]))
        console.print(_table("solver", ["setting", "value"], [[k, v.value] for k, v in eff.solver.items()]))
        console.print(_table("sensors", ["name", "marker", "frame", "quantities"],
                             [[k, s.marker, s.frame, s.quantities] for k, s in eff.outputs.sensors.items()]))


def _model_tree(tree: Tree, model: str, instances: dict[str, list[dict[str, Any]]], kit: Kit, depth: int) -> None:
    for inst in instances.get(model, []):
        if inst["target_kind"] == "component":
            impl = inst["implementation"] or kit.components[inst["target"]].doc.default
            mirror = f" mirror {inst['mirror']}" if inst["mirror"] else ""
            tree.add(f"{inst['instance']}: {inst['target']} " + escape(f"[{impl}]") + mirror)
        else:
            branch = tree.add(f"[bold]{inst['instance']}[/bold]: model {inst['target']}")
            if depth < 64:
                _model_tree(branch, inst["target"], instances, kit, depth + 1)


def _instance_tree(parent: Tree, nodes: tuple[InstanceNode, ...], show_sources: bool) -> None:
    for node in nodes:
        name = node.path.rsplit(".", 1)[-1]
        if node.kind == "component":
            source = f"  [dim]({node.implementation_source})[/dim]" if show_sources else ""
            parent.add(f"{name}: {node.target} [bold]{node.implementation}[/bold]{source}")
        else:
            _instance_tree(parent.add(f"[bold]{name}[/bold]: model {node.target}"), node.children, show_sources)


def system(sys_: System, params: bool, as_json: bool) -> None:
    from modelkit.kit.units import format_quantity

    dof = sys_.dof
    if as_json:
        data = asdict(sys_)
        data["dof"] = {**asdict(dof), "total": dof.total}
        if not params:
            data.pop("parameters")
        console.print_json(to_json(data))
        return
    tree = Tree(f"[bold]{sys_.scenario}[/bold]: model {sys_.model}, loadcase {sys_.loadcase}")
    _instance_tree(tree, sys_.tree, show_sources=True)
    console.print(tree)
    free = sum(1 for b in sys_.bodies if not b.fixed)
    console.print(f"bodies: {len(sys_.bodies)} ({free} free)   markers: {len(sys_.markers)}   "
                  f"force elements: {len(sys_.elements)}   excitations: {len(sys_.excitations)}   sensors: {len(sys_.sensors)}")
    console.print(f"DOF: {dof.total} = {dof.bodies} rigid-body + {dof.modal} modal + {dof.internal} internal element states")
    for file in dof.unbuilt_flexible:
        console.print(f"[yellow]note[/yellow]: flexible-body file {file} is not built yet, "
                      "so its modal coordinates are not counted")
    console.print(f"scenario_sha256: {sys_.scenario_sha256}")
    if params:
        console.print(_table(f"parameters ({len(sys_.parameters)})", ["path", "value", "source"],
                             [[p.path, format_quantity(p.value, p.unit), p.source] for p in sys_.parameters]))


@contextmanager
def run_progress(t_end: float) -> Iterator:
    """A progress bar over simulated time with the real-time factor (wall / simulated time),
    shown from the first update on; yields the update callback."""
    columns = [TextColumn("{task.description}"), BarColumn(), TextColumn("{task.fields[sim]}"),
               TextColumn("RTF {task.fields[rtf]}"), TimeRemainingColumn()]
    bar = Progress(*columns, console=error_console, transient=False)
    task = None

    def update(t: float, wall: float) -> None:
        nonlocal task
        if task is None:
            bar.start()
            task = bar.add_task("simulating", total=t_end, sim="", rtf="-")
        rtf = f"{wall / t:.3g}" if t > 0 else "-"
        bar.update(task, completed=t, sim=f"{t:.4g} / {t_end:g} s", rtf=rtf)

    try:
        yield update
    finally:
        bar.stop()


def run_summary(summary: Any) -> None:
    s = summary.stats
    steps = max(s.steps, 1)
    rows = [
        ["status", summary.status + (f": {summary.message}" if summary.message else "")],
        ["DOF", summary.dof],
        ["method", f"{summary.system.solver.method}, step {s.step_size:.4g} s" if s.step_size else summary.system.solver.method],
        ["steps", s.steps],
        ["Newton iterations", f"{s.newton_iterations} ({s.newton_iterations / steps:.2f} per step; "
                              f"{s.predicted_steps / steps:.0%} of the steps ended on the predicted residual)"],
        ["Jacobian updates", s.jacobian_updates if s.full_jacobian_updates in (0, s.jacobian_updates) else
         f"{s.jacobian_updates} ({s.full_jacobian_updates} with the modal columns of the flexible bodies)"],
        ["step subdivisions", f"{s.subdivided_steps} (steps re-taken in halves where Newton failed)"],
        ["static equilibrium", f"{s.static_iterations} Newton iterations" if summary.system.solver.initial == "static" else "-"],
        ["wall time", f"{s.wall_time:.3f} s (compile / cache load {s.compile_time:.3f} s)"],
        ["samples written", summary.samples],
        ["result", display_path(summary.result)],
    ]
    console.print(_table(f"run {summary.system.scenario}", ["", "value"], rows))


def result_channels(result: Any) -> None:
    attrs = result.attrs
    console.print(f"[bold]{display_path(result.path)}[/bold]: scenario {attrs.get('scenario')}, status "
                  f"{result.status}{': ' + str(attrs.get('message')) if attrs.get('message') else ''}")
    time = result.time
    if time.size:
        console.print(f"time: {time.size} samples, {time[0]:g} .. {time[-1]:g} s")
    rows = [[path, unit, frame, "x".join(str(d) for d in shape)] for path, unit, frame, shape in result.channels()]
    console.print(_table("channels", ["path", "unit", "frame", "shape"], rows))
    from modelkit.results.progress import solver_phases

    phases = solver_phases(result)
    if phases:
        console.print(_table("where the wall time went", ["simulated [s]", "wall [s]", "wall per simulated s",
                                                         "Newton iterations per step", "Jacobian updates",
                                                         "step subdivisions"],
                             [[f"{p.start_s:.3g} - {p.end_s:.3g}", f"{p.wall_s:.1f}", f"{p.wall_per_simulated_second:.3g}",
                               f"{p.newton_iterations / max(p.steps, 1):.2f}", p.jacobian_updates, p.subdivided_steps]
                              for p in phases]))


def sync_report(report: SyncReport, url: str) -> None:
    state = "updated" if report.written else "up to date"
    console.print(f"index {url}: {state}; read {len(report.read)} file(s), parsed {len(report.parsed)}, "
                  f"unchanged {len(report.unchanged)}, removed {len(report.removed)}")


def em_stiffness(result: Any, frequencies: list[float], scaled: Any = None) -> None:
    """k_EM and c_EM at the asked frequencies (default: a few spread over the band), and scaled to another speed."""
    import math

    import numpy as np

    band = result.frequency
    shown = frequencies or [float(f) for f in np.geomspace(band[0], band[-1] / 4, 6)]
    columns = ["frequency (Hz)", "stiffness (N m/rad)", "damping (N m s/rad)"]
    rpm = result.speed * 60 / (2 * math.pi)
    rows_ = [[f"{f:g}", f"{float(result.stiffness_at(f)):.4g}", f"{float(np.interp(f, band, result.damping)):.4g}"]
             for f in shown]
    if scaled is not None:
        columns.append(f"stiffness at {scaled.speed * 60 / (2 * math.pi):.0f} rpm (N m/rad)")
        for row, f in zip(rows_, shown):
            inside = scaled.frequency[0] <= f <= scaled.frequency[-1]
            row.append(f"{float(scaled.stiffness_at(f)):.4g}" if inside else "-")
    console.print(table(f"EM stiffness of {result.motor} at {rpm:.0f} rpm (FRF method, seed 004; "
                        f"resolution {band[0]:g} Hz)", columns, rows_))
