"""`modelkit` command line: thin wrappers over `modelkit.kit` that parse, call and print."""

from __future__ import annotations

import functools
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from modelkit.kit.errors import KitError, KitErrors
from modelkit_cli import gain, linear, modal, views
from modelkit_cli.campaign import campaign_app
from modelkit_cli.flex import flex_app
from modelkit_cli.noise import noise
from modelkit_cli.post import post_app

app = typer.Typer(no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
db_app = typer.Typer(no_args_is_help=True, help="The kit's SQLite index.")
app.add_typer(db_app, name="db")
app.add_typer(flex_app, name="flex")
app.add_typer(post_app, name="post")
app.add_typer(campaign_app, name="campaign")


class Options:
    kit: Optional[Path] = None
    db: Optional[str] = None
    debug: bool = False


OPTIONS = Options()


def reports_kit_errors(command: Callable[..., Any]) -> Callable[..., Any]:
    """Turn a KitError, or an OSError of a file the command reads or writes, into its one-line
    message(s) on stderr and exit code 2 (traceback with --debug)."""

    @functools.wraps(command)
    def guarded(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except KitError as exc:
            if OPTIONS.debug:
                traceback.print_exc()
            for error in exc.errors if isinstance(exc, KitErrors) else [exc]:
                views.error(str(error))
            raise typer.Exit(exc.exit_code) from None
        except OSError as exc:  # a file or folder that cannot be read or written
            if OPTIONS.debug:
                traceback.print_exc()
            views.error(f"{exc.filename}: {exc.strerror}" if exc.filename else str(exc))
            raise typer.Exit(KitError.exit_code) from None

    return guarded

app.command("noise")(reports_kit_errors(noise))

KitOption = Annotated[Optional[Path], typer.Option("--kit", help="Kit folder (default: the nearest folder with components/).")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]
ImplOption = Annotated[list[str], typer.Option("--impl", help="Swap: 'GLOB=implementation' (repeatable).")]
SetOption = Annotated[list[str], typer.Option("--set", help="Override: 'PATH=value' with unit or '=expression' (repeatable).")]


@app.callback()
def main_options(
    kit: KitOption = None,
    db: Annotated[Optional[str], typer.Option("--db", envvar="MODELKIT_DB", help="Index database URL (any SQLAlchemy URL).")] = None,
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks.")] = False,
) -> None:
    """modelkit: elastic multi-body simulation model-kit for drive-related structure-borne sound."""
    OPTIONS.kit, OPTIONS.db, OPTIONS.debug = kit, db, debug


def kit_folder(reference: str, kit: Optional[Path] = None) -> Optional[Path]:
    """The kit a command works in: --kit, the global option, or the folder of the scenario or
    campaign file named (None: search from the working directory)."""
    return kit or OPTIONS.kit or (Path(reference).parent if reference.endswith((".yaml", ".yml")) else None)


def _open(kit: Optional[Path] = None, scenario: Optional[str] = None):
    """The kit and its index; the check resolves `scenario` only, or every scenario when None."""
    from modelkit.kit.index import open_kit

    return open_kit(kit or OPTIONS.kit, OPTIONS.db, None if scenario is None else [scenario])


@app.command("list")
@reports_kit_errors
def list_(
    what: Annotated[str, typer.Argument(help="components | implementations | models | loadcases | scenarios | campaigns | runs")],
    component: Annotated[Optional[str], typer.Option("--component", help="Only this component.")] = None,
    where: Annotated[list[str], typer.Option("--where", help="Filter FIELD=PATTERN (fnmatch).")] = [],
    json_: JsonOption = False,
    kit: KitOption = None,
) -> None:
    """List what the kit holds."""
    from modelkit.kit.catalog import list_rows, parse_where

    _, engine, _ = _open(kit)
    rows = list_rows(engine, what, component, parse_where(where))
    views.rows(what, rows, json_)


@app.command()
@reports_kit_errors
def show(
    what: Annotated[str, typer.Argument(help="component | model | loadcase | scenario")],
    name: Annotated[str, typer.Argument(help="Its name.")],
    json_: JsonOption = False,
    kit: KitOption = None,
) -> None:
    """Show one component (interface, implementations, parameters), model, loadcase or scenario."""
    kit_obj, engine, _ = _open(kit)
    views.show(kit_obj, engine, what, name, json_)


@app.command()
@reports_kit_errors
def resolve(
    scenario: Annotated[str, typer.Argument(help="Scenario file or name.")],
    impl: ImplOption = [],
    set_: SetOption = [],
    params: Annotated[bool, typer.Option("--params", help="List every resolved parameter with its source.")] = False,
    json_: JsonOption = False,
    kit: KitOption = None,
) -> None:
    """Resolve a scenario: instance tree with implementations, DOF count, parameters."""
    from modelkit.kit.resolve import resolve_scenario, scenario_entry

    kit_dir = kit_folder(scenario, kit)
    kit_obj, _, _ = _open(kit_dir, scenario)
    system = resolve_scenario(kit_obj, scenario_entry(kit_obj, scenario), impl, set_)
    views.system(system, params, json_)


@app.command()
@reports_kit_errors
def run(
    scenario: Annotated[str, typer.Argument(help="Scenario file or name.")],
    impl: ImplOption = [],
    set_: SetOption = [],
    output: Annotated[Optional[Path], typer.Option("-o", "--output", help="Result file (default results/<scenario>.h5).")] = None,
    t_end: Annotated[Optional[str], typer.Option("--t-end", help="End time, e.g. '0.5 s' (overrides the scenario).")] = None,
    solver: Annotated[Optional[str], typer.Option("--solver", help="bdf | radau | gen-alpha (overrides the scenario).")] = None,
    kit: KitOption = None,
) -> None:
    """Run a scenario in the time domain and write its HDF5 result (exit 1 when the solver fails)."""
    from modelkit.kit.resolve import scenario_entry
    from modelkit.kit.units import option_to_si
    from modelkit.output_files import RESULT, checked_output
    from modelkit.simulate import prepare, run_scenario

    checked_output(output, "-o", RESULT)
    kit_dir = kit_folder(scenario, kit)
    kit_obj, engine, _ = _open(kit_dir, scenario)
    end = option_to_si("--t-end", t_end, "s") if t_end is not None else None
    system = prepare(kit_obj, scenario_entry(kit_obj, scenario), impl, set_, end, solver)
    with views.run_progress(system.solver.t_end) as progress:
        summary = run_scenario(kit_obj, engine, system, output, progress)
    views.run_summary(summary)
    if summary.status != "complete":
        raise typer.Exit(1)


@app.command("em-stiffness")
@reports_kit_errors
def em_stiffness(
    scenario: Annotated[str, typer.Argument(help="Scenario file or name (operating point and impulse excitation).")],
    motor: Annotated[str, typer.Option("--motor", help="Element path of the traction motor, e.g. motor.airgap.")],
    impulse: Annotated[str, typer.Option("--impulse", help="Name of the torque-pulse excitation on the rotor.")],
    at: Annotated[list[str], typer.Option("--at", help="Frequency to report, e.g. '537 Hz' (repeatable).")] = [],
    resolution: Annotated[str, typer.Option("--resolution", help="Coarsest frequency step accepted.")] = "5 Hz",
    speed: Annotated[Optional[str], typer.Option("--speed", help="Also scale to this rotor speed at constant flux, e.g. '3000 rpm'.")] = None,
    t_end: Annotated[Optional[str], typer.Option("--t-end", help="End time of both runs, e.g. '0.5 s' (overrides the scenario).")] = None,
    impl: ImplOption = [],
    set_: SetOption = [],
    kit: KitOption = None,
) -> None:
    """EM torsional stiffness k_EM = -Re(dT/dtheta) of a motor by the FRF method of seed 004 (two time runs)."""
    from modelkit.kit.resolve import scenario_entry
    from modelkit.kit.units import option_to_si
    from modelkit.linear.em_stiffness import em_stiffness_by_frf
    from modelkit.simulate import prepare

    kit_dir = kit_folder(scenario, kit)
    kit_obj, _, _ = _open(kit_dir)
    entry = scenario_entry(kit_obj, scenario)
    frequencies = [option_to_si("--at", f, "Hz") for f in at]
    end = option_to_si("--t-end", t_end, "s") if t_end is not None else None
    result = em_stiffness_by_frf(prepare(kit_obj, entry, impl, set_, end), motor, impulse,
                                 option_to_si("--resolution", resolution, "Hz"), where=entry.where(),
                                 where_t_end=entry.where("solver", "t_end"))
    scaled = result.scaled_to(option_to_si("--speed", speed, "rad/s")) if speed is not None else None
    views.em_stiffness(result, frequencies, scaled)


@app.command()
@reports_kit_errors
def results(result: Annotated[Path, typer.Argument(help="Result file (.h5).")]) -> None:
    """List the channels of a result file with their units and frames."""
    from modelkit.results import open as open_result

    with open_result(result) as r:
        views.result_channels(r)


@app.command("report")
@reports_kit_errors
def report(result: Annotated[Path, typer.Argument(help="Result file (.h5).")],
           output: Annotated[Optional[Path], typer.Option("-o", "--output", help="HTML page (default: next to the result).")] = None) -> None:
    """Write an HTML page with the standard plots of a run (speeds, order maps, RMS shares, forces)."""
    from modelkit.output_files import checked_output
    from modelkit.post.report import write_report

    checked_output(output, "-o", (".html",))
    views.console.print(f"wrote {write_report(result, output)}")


@db_app.command("sync")
@reports_kit_errors
def db_sync(kit: KitOption = None) -> None:
    """Rebuild the index from the kit folder (only changed files are read)."""
    _, engine, report = _open(kit)
    views.sync_report(report, engine.url.render_as_string(hide_password=True))


@db_app.command("check")
@reports_kit_errors
def db_check(kit: KitOption = None) -> None:
    """Validate the whole kit without writing; list every problem with file and line."""
    from modelkit.kit.check import check_kit
    from modelkit.kit.folder import find_kit_root, read_kit

    root = find_kit_root(kit or OPTIONS.kit or Path.cwd())
    kit_obj, problems = read_kit(root)
    problems += check_kit(kit_obj)
    if problems:
        raise KitErrors(problems)
    views.console.print(f"kit {root}: no problems in {sum(1 for _ in kit_obj.entries())} documents")


@app.command()
@reports_kit_errors
def init(folder: Annotated[Path, typer.Argument(help="Folder for the new kit.")]) -> None:
    """Create an empty kit skeleton."""
    from modelkit.kit.skeleton import init_kit

    for path in init_kit(folder):
        views.console.print(f"created {path}")


app.command("frf")(reports_kit_errors(linear.frf))
app.command("linearize")(reports_kit_errors(linear.linearize))
app.command("modal")(reports_kit_errors(modal.modal))
app.command("gain")(reports_kit_errors(gain.gain))


def main() -> None:
    app()
