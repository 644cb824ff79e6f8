"""`modelkit post`: spectra, spectrograms, band levels, orders and transfer paths of a result file,
each written as a PNG, a CSV and a group /post/<tool>/<label> of the result (modelkit/post/tools.py)."""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from modelkit.kit.errors import display_path
from modelkit_cli import views

post_app = typer.Typer(no_args_is_help=True, help="Post-processing of result files: spectra, orders, bands, transfer paths.")

ResultArg = Annotated[Path, typer.Argument(help="Result file (.h5).")]
ChannelArg = Annotated[str, typer.Argument(help="Channel: a dataset path with ':x|y|z|magnitude' for vectors, or "
                                                "the sensor short form NAME.QUANTITY.DIRECTION (housing.acceleration.z).")]
PlotOption = Annotated[Optional[Path], typer.Option("--plot", help="PNG to write (default: next to the result).")]
CsvOption = Annotated[Optional[Path], typer.Option("--csv", help="CSV to write (default: next to the result).")]
FromOption = Annotated[Optional[float], typer.Option("--from", help="Start of the time window, s.")]
ToOption = Annotated[Optional[float], typer.Option("--to", help="End of the time window, s.")]


def _reports(command: Callable[..., Any]) -> Callable[..., Any]:
    @functools.wraps(command)
    def guarded(*args: Any, **kwargs: Any) -> Any:
        from modelkit_cli.app import reports_kit_errors

        _warn_if_incomplete(kwargs.get("result"))
        return reports_kit_errors(command)(*args, **kwargs)

    return guarded


def _warn_if_incomplete(result: Path | None) -> None:
    """A warning when the result holds a run that did not end (interrupted, failed): its channels stop
    where the run stopped, and so does the analysis."""
    from modelkit.kit.errors import KitError
    from modelkit.results import open as open_result

    if result is None:
        return
    try:
        with open_result(result) as r:
            if r.status in ("complete", "unknown"):
                return
            time = r.time
    except KitError:  # not a time-domain result file: the command itself says so
        return
    reached = f", its channels end at t = {time[-1]:g} s" if time.size else ""
    views.warning(f"{display_path(result)} holds a run that is '{r.status}'{reached}")


def _show(title: str, written) -> None:
    rows = [*written.summary, *[("plot", display_path(p)) for p in written.plots],
            ("numbers", display_path(written.csv)), ("in the result", "/" + written.group)]
    views.console.print(views.table(title, ["", "value"], [list(r) for r in rows]))


@post_app.command("spectrum")
@_reports
def spectrum(result: ResultArg, channel: ChannelArg, start: FromOption = None, stop: ToOption = None,
             convention: Annotated[str, typer.Option(help="peak | rms")] = "peak",
             window: Annotated[str, typer.Option(help="flattop | hann | rectangular")] = "flattop",
             with_: Annotated[list[Path], typer.Option("--with", help="Another run (a variant) to overlay, repeatable.")] = [],
             plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Amplitude spectrum of a channel over a time window (largest lines printed; with --with, the
    variants' levels at those lines in dB)."""
    from modelkit.post import tools

    _show(f"spectrum {channel}", tools.spectrum(result, channel, start, stop, convention, window, plot, csv,
                                                others=with_))


@post_app.command("spectrogram")
@_reports
def spectrogram(result: ResultArg, channel: ChannelArg,
                segment: Annotated[float, typer.Option(help="Segment length, s.")] = 0.1,
                convention: Annotated[str, typer.Option(help="peak | rms")] = "peak",
                f_max: Annotated[Optional[float], typer.Option("--f-max", help="Highest frequency shown, Hz.")] = None,
                plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Short-time spectra over time as a colour map in dB."""
    from modelkit.post import tools

    _show(f"spectrogram {channel}", tools.spectrogram(result, channel, segment, convention, plot, csv, f_max))


@post_app.command("octave")
@_reports
def octave(result: ResultArg, channel: ChannelArg,
           fraction: Annotated[int, typer.Option(help="1 (octaves) or 3 (1/3 octaves).")] = 3,
           weighting: Annotated[str, typer.Option(help="A | C | Z (IEC 61672-1).")] = "Z",
           start: FromOption = None, stop: ToOption = None,
           segment: Annotated[float, typer.Option(help="Welch segment length, s.")] = 0.1,
           plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Octave or 1/3-octave band levels (IEC 61260-1) in dB with their reference."""
    from modelkit.post import tools

    _show(f"band levels {channel}", tools.octave(result, channel, fraction, weighting, start, stop, segment,
                                                 plot=plot, csv=csv))


OrdersOption = Annotated[list[str], typer.Option("--order", help="A named order of the loadcase (repeatable; "
                                                                  "default: all it declares).")]


@post_app.command("orders")
@_reports
def orders(result: ResultArg, channel: ChannelArg, order: OrdersOption = [],
           revolutions: Annotated[float, typer.Option(help="Revolutions of the reference shaft per block.")] = 8.0,
           convention: Annotated[str, typer.Option(help="peak | rms")] = "peak",
           max_order: Annotated[Optional[float], typer.Option("--max-order", help="Highest order analysed.")] = None,
           plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Order map over the reference speed (computed order tracking) and cuts of the named orders."""
    from modelkit.post import tools

    _show(f"orders {channel}", tools.orders(result, channel, order, revolutions, convention, max_order, plot, csv))


@post_app.command("vkf")
@_reports
def vkf(result: ResultArg, channel: ChannelArg, order: OrdersOption = [],
        bandwidth: Annotated[float, typer.Option(help="-3 dB bandwidth of each order filter, Hz.")] = 20.0,
        bin_rpm: Annotated[float, typer.Option("--bin", help="Speed bins of the RMS shares, rpm.")] = 100.0,
        start: FromOption = None, stop: ToOption = None,
        plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Vold-Kalman filter: envelopes of the named orders and the RMS of each share over speed."""
    from modelkit.post import tools

    _show(f"Vold-Kalman {channel}", tools.vkf(result, channel, order, bandwidth, bin_rpm, plot, csv, start, stop))


@post_app.command("campbell")
@_reports
def campbell(result: ResultArg, channel: ChannelArg, order: OrdersOption = [],
             segment: Annotated[float, typer.Option(help="Segment length of the spectra, s.")] = 0.05,
             f_max: Annotated[Optional[float], typer.Option("--f-max", help="Highest frequency shown, Hz.")] = None,
             mode: Annotated[list[float], typer.Option("--mode", help="A natural frequency to mark, Hz (repeatable).")] = [],
             plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Spectra over speed with the order lines and natural frequencies (waterfall / Campbell map)."""
    from modelkit.post import tools

    _show(f"spectra over speed {channel}", tools.campbell(result, channel, order, segment, f_max, mode, plot, csv))


@post_app.command("transmissibility")
@_reports
def transmissibility(result: ResultArg,
                     reference: Annotated[str, typer.Argument(help="Input (reference) channel.")],
                     response: Annotated[str, typer.Argument(help="Output (response) channel.")],
                     resolution: Annotated[float, typer.Option(help="Frequency resolution, Hz.")] = 2.0,
                     estimator: Annotated[str, typer.Option(help="H1 | H2")] = "H1",
                     plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Frequency response (H1/H2 with coherence) or transmissibility between two channels."""
    from modelkit.post import tools

    _show(f"{estimator} {response} / {reference}",
          tools.transmissibility(result, reference, response, resolution, estimator, plot, csv))


@post_app.command("contributions")
@_reports
def contributions(result: ResultArg,
                  forces: Annotated[list[str], typer.Argument(help="Force channels (two or more), e.g. "
                                                                   "forces/unit.mount_lower.bushing/force:z.")],
                  resolution: Annotated[float, typer.Option(help="Frequency resolution, Hz.")] = 2.0,
                  plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Energy share of each force channel per 1/3-octave band."""
    from modelkit.post import tools

    _show("contributions", tools.contributions(result, forces, resolution, plot=plot, csv=csv))


@post_app.command("compare")
@_reports
def compare(result: ResultArg, channel: ChannelArg,
            measurement: Annotated[Path, typer.Argument(help="Measurement (CSV with units in the header, or HDF5).")],
            order: Annotated[str, typer.Option("--order", help="The named order to compare.")],
            measured: Annotated[str, typer.Option("--measured", help="Channel of the measurement to compare.")],
            measured_speed: Annotated[str, typer.Option("--measured-speed", help="Speed channel of the measurement.")],
            revolutions: Annotated[float, typer.Option(help="Revolutions per order-tracking block.")] = 8.0,
            plot: PlotOption = None, csv: CsvOption = None) -> None:
    """Computed vs measured order cut: overlay, resonance peaks and their differences."""
    from modelkit.post import tools

    _show(f"compare {order}", tools.compare(result, channel, order, measurement, measured, measured_speed,
                                            revolutions, plot, csv))
