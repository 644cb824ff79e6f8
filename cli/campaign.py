"""`modelkit campaign`: run a campaign, show its summary, compare a response (thin over modelkit.campaign).

`modelkit campaign FILE.yaml [options]` is short for `modelkit campaign run FILE.yaml [options]`.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any, Optional

import typer
from rich.progress import BarColumn, Progress, TextColumn
from rich.table import Table
from rich.text import Text

from modelkit.kit.errors import display_path
from modelkit_cli import views


class _RunByDefault(typer.core.TyperGroup):
    """A group whose first argument, when it is no subcommand (a campaign file or name), runs it."""

    def resolve_command(self, ctx, args):  # type: ignore[no-untyped-def]
        if args and args[0] not in self.commands and not args[0].startswith("-"):
            args = ["run", *args]
        return super().resolve_command(ctx, args)


campaign_app = typer.Typer(cls=_RunByDefault, no_args_is_help=True,
                           help="Campaigns: many variants of a scenario, run, registered, summarised and checked "
                                "(`modelkit campaign FILE.yaml` = `modelkit campaign run FILE.yaml`).")


def _reports(command: Callable[..., Any]) -> Callable[..., Any]:
    @functools.wraps(command)
    def guarded(*args: Any, **kwargs: Any) -> Any:
        from modelkit_cli.app import reports_kit_errors

        return reports_kit_errors(command)(*args, **kwargs)

    return guarded


def _open(reference: str, kit: Optional[Path]):
    from modelkit_cli.app import OPTIONS, kit_folder
    from modelkit.kit.index import open_kit

    kit_dir = kit_folder(reference, kit)
    return open_kit(kit_dir, OPTIONS.db, [])[:2]


@contextmanager
def _progress(executor_name: str) -> Iterator[Callable]:
    bar = Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.fields[counts]}"),
                   TextColumn("ETA {task.fields[eta]}"), console=views.error_console, transient=False)
    task = None

    def update(counts, outcome) -> None:  # type: ignore[no-untyped-def]
        nonlocal task
        if task is None:
            bar.start()
            task = bar.add_task(f"campaign on {executor_name}", total=counts.total, counts="", eta="-")
        eta = "-" if counts.eta_s is None else f"{counts.eta_s:.0f} s"
        bar.update(task, completed=counts.done, eta=eta,
                   counts=f"done {counts.done - counts.failed}, running {counts.running}, failed {counts.failed}, "
                          f"remaining {counts.remaining - counts.running}")
        if outcome is not None and outcome.status != "complete":
            bar.console.print(f"variant {outcome.variant} failed: {outcome.message}")

    try:
        yield update
    finally:
        bar.stop()


def _table(title: str, header: list[str], rows: list[list[Any]]) -> Table:
    """A rich table whose cells are plain text (globs and units hold brackets, not markup)."""
    table = Table(title=Text(title), title_justify="left")
    for column in header:
        table.add_column(Text(column), overflow="fold")
    for row in rows:
        table.add_row(*(Text(str(cell)) for cell in row))
    return table


def _print_summary(summary, title: str) -> None:  # type: ignore[no-untyped-def]
    from modelkit.campaign.summary import effects, effects_reference, table_rows

    header, rows = table_rows(summary)
    views.console.print(_table(title, header, rows))
    found = effects(summary)
    if found:
        reference = effects_reference(summary)
        views.console.print(_table(f"factor effects (change of the mean against the {reference})",
                                   ["factor", "level", "variants", "response", "mean", "change"],
                                   [[e.factor, e.level, e.variants, e.response,
                                     f"{e.mean:.4g} {summary.responses[e.response]}".removesuffix(" 1"),
                                     f"{e.change_pct:+.1f} %"] for e in found]))


@campaign_app.command("run")
@_reports
def run(
    campaign: Annotated[str, typer.Argument(help="Campaign file or name.")],
    workers: Annotated[Optional[int], typer.Option("--workers", help="Local worker processes (default: the core count).")] = None,
    dask: Annotated[Optional[str], typer.Option("--dask", help="Dask scheduler address tcp://host:8786, or 'local' for a LocalCluster.")] = None,
    in_process: Annotated[bool, typer.Option("--in-process", help="Run the variants one by one in this process (debugging).")] = False,
    rerun: Annotated[bool, typer.Option("--rerun", help="Run every variant again, also those complete in the registry.")] = False,
    fail_fast: Annotated[bool, typer.Option("--fail-fast", help="Stop starting runs after the first failure.")] = False,
    check: Annotated[bool, typer.Option("--check", help="Evaluate the checks; exit 1 when one fails.")] = False,
    junit: Annotated[Optional[Path], typer.Option("--junit", help="Write JUnit XML (one test case per variant and check).")] = None,
    kit: Annotated[Optional[Path], typer.Option("--kit", help="Kit folder.")] = None,
) -> None:
    """Run the variants that are not complete in the registry yet (resume), then print the summary."""
    from modelkit.campaign.executors import executor_for
    from modelkit.campaign.junit import write_junit
    from modelkit.campaign.runner import campaign_entry, campaign_folder, check_results, plan_campaign, run_campaign
    from modelkit.campaign.summary import write_csv, write_hdf5
    from modelkit.output_files import checked_output

    checked_output(junit, "--junit", (".xml",))
    kit_obj, engine = _open(campaign, kit)
    plan = plan_campaign(kit_obj, campaign_entry(kit_obj, campaign))
    executor = executor_for(workers, dask, in_process)
    with _progress(executor.name) as progress:
        result = run_campaign(kit_obj, engine, plan, executor, rerun, fail_fast, progress)
    folder = campaign_folder(kit_obj, plan.name)
    summary = result.summary
    csv, h5 = write_csv(summary, folder / "summary.csv"), write_hdf5(summary, folder / "summary.h5")
    _print_summary(summary, f"campaign {plan.name}: {len(plan.variants)} variants, {len(result.outcomes)} run now, "
                            f"{result.reused} complete before")
    views.console.print(f"summary: {display_path(csv)}, {display_path(h5)}")
    results = check_results(plan, summary) if (check or junit) else []
    if check:
        for r in results:
            views.console.print(f"{'PASS' if r.passed else 'FAIL'} {r.variant}: {r.check}: {r.message}")
    if junit is not None:
        views.console.print(f"JUnit XML: {display_path(write_junit(summary, results, junit))}")
    if result.interrupted:
        views.error("interrupted (Ctrl-C): the finished runs are registered; run the campaign again to resume")
        raise typer.Exit(130)
    failed = [r.variant for r in summary.rows if r.status != "complete"]
    if failed or (check and not all(r.passed for r in results)):
        raise typer.Exit(1)


def _stored_summary(name: str, kit: Optional[Path]):
    from modelkit.campaign.runner import campaign_entry, load_summary, plan_campaign

    kit_obj, engine = _open(name, kit)
    plan = plan_campaign(kit_obj, campaign_entry(kit_obj, name))
    return kit_obj, plan, load_summary(engine, plan)


@campaign_app.command("show")
@_reports
def show(name: Annotated[str, typer.Argument(help="Campaign name or file.")],
         kit: Annotated[Optional[Path], typer.Option("--kit", help="Kit folder.")] = None) -> None:
    """The summary of a campaign from the registry (variants, status, responses, factor effects)."""
    _, plan, summary = _stored_summary(name, kit)
    _print_summary(summary, f"campaign {plan.name}")


@campaign_app.command("compare")
@_reports
def compare(name: Annotated[str, typer.Argument(help="Campaign name or file.")],
            response: Annotated[str, typer.Option("--response", help="The response to compare.")],
            factor: Annotated[Optional[str], typer.Option("--factor", help="Plot over this numeric factor (default: bars per variant).")] = None,
            output: Annotated[Optional[Path], typer.Option("-o", "--output", help="PNG (default results/campaigns/NAME/RESPONSE.png).")] = None,
            kit: Annotated[Optional[Path], typer.Option("--kit", help="Kit folder.")] = None) -> None:
    """A bar chart of one response over the variants, or the response over a factor's levels (PNG)."""
    from modelkit.campaign.plots import compare_plot
    from modelkit.campaign.runner import campaign_folder
    from modelkit.output_files import PLOT, checked_output

    checked_output(output, "-o", PLOT)
    kit_obj, plan, summary = _stored_summary(name, kit)
    path = compare_plot(summary, response, output or campaign_folder(kit_obj, plan.name) / f"{response}.png", factor)
    views.console.print(f"wrote {display_path(path)}")
