"""The post-processing commands (`modelkit post ...`): each reads channels of a result file,
computes, writes its figure (PNG), the numbers behind it (CSV and the group /post/<tool>/<label>
of the result file) and returns what it wrote. The CLI (cli/post.py) only parses and prints."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.signal import find_peaks

from modelkit.kit.errors import KitError, Where
from modelkit.output_files import PLOT, checked_output
from modelkit.post import bands as band_tools
from modelkit.post import compare as compare_tools
from modelkit.post import orders as order_tools
from modelkit.post import spectra
from modelkit.post import transfer as transfer_tools
from modelkit.post.output import Column, write_csv, write_group
from modelkit.post.plots import Line, bar_plot, bode_plot, line_plot, map_plot
from modelkit.post.signal import Signal, load_signal


@dataclass
class Written:
    """What a tool wrote (figures, the CSV, the group in the result) and the headline numbers it prints."""

    plots: list[Path]
    csv: Path
    group: str
    summary: list[tuple[str, str]] = field(default_factory=list)


def _label(spec: str) -> str:
    """A file-name label of a channel spec: without the result's group prefix, safe characters only."""
    spec = re.sub(r"^(sensors|forces|bodies|operating|excitations)/", "", spec)
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", spec).strip("_")


def _outputs(result: Path, tool: str, spec: str, plot: Path | None, csv: Path | None) -> tuple[Path, Path, str]:
    checked_output(plot, "--plot", PLOT)
    checked_output(csv, "--csv", (".csv",))
    stem = result.with_suffix("")
    label = _label(spec)
    return (plot or Path(f"{stem}.{tool}.{label}.png"), csv or Path(f"{stem}.{tool}.{label}.csv"), label)


def _window(signal: Signal, start_s: float | None, stop_s: float | None, where: Path) -> Signal:
    t0 = signal.time[0] if start_s is None else start_s
    t1 = signal.time[-1] if stop_s is None else stop_s
    if not t1 > t0:
        raise KitError(f"empty time window {t0:g} .. {t1:g} s", Where(where))
    try:
        return spectra.time_slice(signal, t0, t1)
    except ValueError as exc:
        raise KitError(str(exc), Where(where)) from None


def _positive(result: Path, **options: float | None) -> None:
    """A KitError on the result file for an option (given as name=value) that must exceed zero."""
    for name, value in options.items():
        if value is not None and not value > 0:
            raise KitError(f"--{name.replace('_', '-')} must be greater than 0, not {value:g}", Where(result))


def _distinct(result: Path, what: str, names: Sequence[str]) -> None:
    """A KitError on the result file when a name is given twice (its columns would clash)."""
    twice = sorted({n for n in names if list(names).count(n) > 1})
    if twice:
        raise KitError(f"{what} named twice: {', '.join(twice)}", Where(result))


def _level_reference(unit: str) -> band_tools.Reference:
    """The dB reference of a colour map: ISO 1683's for the quantities it has, else 1 of the unit
    (e.g. rad/s^2), stated on the colour bar either way."""
    try:
        return band_tools.reference(unit)
    except ValueError:
        return band_tools.Reference(1.0, unit, "", "no standard reference: 1 of the unit")


def _checked(call, where: Path):
    """Run a computation; its ValueErrors (bad options) become one-line kit errors on the result file."""
    try:
        return call()
    except KitError:  # already placed (a measurement file's line)
        raise
    except ValueError as exc:
        raise KitError(str(exc), Where(where)) from None


def spectrum(result: Path, channel: str, start_s: float | None = None, stop_s: float | None = None,
             convention: str = "peak", window_name: str = "flattop", plot: Path | None = None,
             csv: Path | None = None, lines: int = 5, others: Sequence[Path] = ()) -> Written:
    """Amplitude spectrum of a channel over a time window (peak or RMS convention stated); with
    `others`, the same channel and window of other runs (variants) overlaid, and their level at
    each of the largest lines of the first run, in dB against it."""
    runs = [result, *others]
    found = []
    for run in runs:
        signal = _window(load_signal(run, channel), start_s, stop_s, run)
        found.append((signal, _checked(lambda signal=signal: spectra.amplitude_spectrum(signal, convention, window_name), run)))
    signal, s = found[0]
    for run, (_, other) in zip(runs[1:], found[1:]):
        if other.frequency.shape != s.frequency.shape or not np.allclose(other.frequency, s.frequency):
            raise KitError(f"{run}: the window gives other frequency lines than in {result} (different sample "
                           "rate or length); give the same --from/--to", Where(run))
    plot, csv, label = _outputs(result, "spectrum", channel, plot, csv)
    amplitude = f"{s.convention}_amplitude"
    names = [Path(run).stem for run in runs]
    columns = [Column("frequency", s.frequency, "Hz")]
    columns += [Column(amplitude if k == 0 else f"{amplitude}_{names[k]}", x.values, s.unit) for k, (_, x) in enumerate(found)]
    title = f"{signal.name}, {signal.time[0]:.3g} - {signal.time[-1]:.3g} s, {s.window} window, df = {s.resolution:.3g} Hz"
    curves = ([Column(s.label.split(",")[0], s.values, s.unit)] if not others
              else [Column(names[k], x.values, s.unit) for k, (_, x) in enumerate(found)])
    line_plot(plot, columns[0], curves, title, log_y=True)
    write_csv(csv, columns)
    group = write_group(result, "spectrum", label, columns, {"convention": s.convention, "window": s.window})
    peaks, _ = find_peaks(s.values, distance=max(1, int(round(3 * s.enbw / s.resolution))))
    top = peaks[np.argsort(s.values[peaks])[::-1][:lines]]
    rows = []
    for k in top:
        row = f"{s.values[k]:.4g} {s.unit}"
        for name, (_, x) in zip(names[1:], found[1:]):
            row += f", {name} {20 * np.log10(max(x.values[k], 1e-300) / s.values[k]):+.1f} dB"
        rows.append((f"{s.frequency[k]:.1f} Hz", row))
    return Written([plot], csv, group, rows)


def spectrogram(result: Path, channel: str, segment_s: float = 0.1, convention: str = "peak",
                plot: Path | None = None, csv: Path | None = None, f_max_hz: float | None = None) -> Written:
    """Short-time spectra over time, as a colour map in dB."""
    _positive(result, segment=segment_s, f_max=f_max_hz)
    signal = load_signal(result, channel)
    g = _checked(lambda: spectra.spectrogram(signal, segment_s, convention), result)
    ref = _level_reference(g.unit)
    keep = g.frequency <= (g.frequency[-1] if f_max_hz is None else f_max_hz)
    level = 20 * np.log10(np.maximum(g.values[keep], 1e-30) / ref.value)
    plot, csv, label = _outputs(result, "spectrogram", channel, plot, csv)
    map_plot(plot, Column("time", g.times, "s"), Column("frequency", g.frequency[keep], "Hz"), level,
             f"{ref.value:g} {ref.unit}", f"{signal.name}, {g.convention} amplitude, {g.window}, df = {g.resolution:.3g} Hz")
    columns = [Column("time", g.times, "s"), Column("frequency", g.frequency[keep], "Hz"),
               Column(f"{g.convention}_amplitude", g.values[keep], g.unit)]
    write_csv(csv, [Column("frequency", g.frequency[keep], "Hz"),
                    Column(f"max_{g.convention}_amplitude", g.values[keep].max(axis=1), g.unit)])
    group = write_group(result, "spectrogram", label, columns, {"convention": g.convention, "window": g.window})
    return Written([plot], csv, group, [("segments", str(g.times.size)), ("resolution", f"{g.resolution:.3g} Hz")])


def octave(result: Path, channel: str, fraction: int = 3, weighting: str = "Z", start_s: float | None = None,
           stop_s: float | None = None, segment_s: float = 0.1, f_min_hz: float = 20.0, f_max_hz: float | None = None,
           plot: Path | None = None, csv: Path | None = None) -> Written:
    """Octave or 1/3-octave band levels (IEC 61260-1, base 10) with A, C or Z weighting (IEC 61672-1)."""
    _positive(result, fraction=fraction, segment=segment_s, f_max=f_max_hz)
    signal = _window(load_signal(result, channel), start_s, stop_s, result)
    # default: the band one band-width below the Nyquist frequency, whose upper edge fits under it
    top = 0.5 * signal.rate / 10 ** (0.3 / fraction) if f_max_hz is None else f_max_hz
    band_set = _checked(lambda: band_tools.bands(fraction, f_min_hz, top), result)
    levels = _checked(lambda: band_tools.signal_band_levels(signal, band_set, segment_s, weighting), result)
    plot, csv, label = _outputs(result, f"octave{fraction}{weighting}", channel, plot, csv)
    db = Column(f"level_{weighting}", levels.levels, f"dB {levels.reference.label}")
    bar_plot(plot, list(band_set.labels), [db], f"{signal.name}, total {levels.total:.1f} dB {levels.reference.label}",
             levels.label)
    columns = [Column("mid_frequency", band_set.nominal, "Hz"), Column("lower", band_set.lower, "Hz"),
               Column("upper", band_set.upper, "Hz"), db]
    write_csv(csv, columns)
    group = write_group(result, "octave", label, columns, {"weighting": weighting, "fraction": fraction,
                                                            "reference": levels.reference.label})
    loudest = int(np.argmax(levels.levels))
    return Written([plot], csv, group, [("total", f"{levels.total:.1f} dB {levels.reference.label} ({weighting})"),
                                      ("loudest band", f"{band_set.labels[loudest]} Hz: {levels.levels[loudest]:.1f} dB")])


RPM_PER_RAD_S = 60.0 / (2.0 * np.pi)


def _orders(result: Path, names: list[str]) -> tuple[list, dict[str, Signal]]:
    """The named orders (all the loadcase declares when none are named) and their speed channels."""
    def load():
        chosen = names or sorted(order_tools.orders_from_result(result))
        if not chosen:
            raise ValueError("the result declares no orders (loadcase `operating:` with order_of); name orders")
        return order_tools.load_orders(result, chosen)
    return _checked(load, result)


def _sibling(plot: Path, suffix: str) -> Path:
    return plot.with_name(f"{plot.stem}.{suffix}{plot.suffix}")


def orders(result: Path, channel: str, names: list[str] = (), revolutions: float = 8.0, convention: str = "peak",
           max_order: float | None = None, plot: Path | None = None, csv: Path | None = None) -> Written:
    """Computed order tracking: the order map of a channel over the reference speed (dB) with the
    named orders marked, and the cuts of the named orders over speed."""
    _positive(result, revolutions=revolutions, max_order=max_order)
    _distinct(result, "orders", names)
    signal = load_signal(result, channel)
    chosen, speeds = _orders(result, list(names))
    reference = chosen[0].reference
    same = [o for o in chosen if o.reference == reference]
    top = 1.25 * max(o.order for o in same) if max_order is None else max_order
    angle = _checked(lambda: order_tools.resample_to_angle(signal, speeds[reference], top), result)
    omap = _checked(lambda: order_tools.order_map(angle, revolutions, convention=convention), result)
    cuts = _checked(lambda: order_tools.order_cuts(angle, same, revolutions, convention=convention), result)
    ref = _level_reference(signal.unit)
    plot, csv, label = _outputs(result, "orders", channel, plot, csv)
    level = 20 * np.log10(np.maximum(omap.amplitude.T, 1e-30) / ref.value)
    speed = Column(f"{reference}", omap.speed_rpm, "rpm")
    others = {o.name: _fixed_ratio(o, speeds, reference) for o in chosen if o.reference != reference}
    lines = [Line(o.name, omap.speed_rpm, np.full(omap.speed_rpm.shape, o.order)) for o in same]
    lines += [Line(f"{name} (~{r:.3g})", omap.speed_rpm, np.full(omap.speed_rpm.shape, r))
              for name, r in others.items() if r is not None]
    map_plot(plot, speed, Column("order", omap.orders, f"x {reference}"), level, f"{ref.value:g} {ref.unit}",
             f"{signal.name}: order map, {omap.convention} amplitude, {revolutions:g} revolutions per block", lines)
    cut_plot = _sibling(plot, "cuts")
    line_plot(cut_plot, speed, [Column(f"{c.name} (order {c.order:g})", c.amplitude, c.unit) for c in cuts],
              f"{signal.name}: order cuts", y_label=f"{convention} amplitude [{signal.unit}]")
    columns = [speed, Column("time", omap.time, "s"), *[Column(c.name, c.amplitude, c.unit) for c in cuts]]
    write_csv(csv, columns)
    group = write_group(result, "orders", label, [*columns, Column("order", omap.orders, "1"),
                                                  Column("map", omap.amplitude, signal.unit)],
                        {"convention": convention, "reference": reference, "revolutions": revolutions})
    summary = []
    for c in cuts:
        k = int(np.nanargmax(c.amplitude))
        summary.append((f"{c.name} max", f"{c.amplitude[k]:.4g} {c.unit} at {c.speed_rpm[k]:.0f} rpm ({reference})"))
    marked = [f"{name} ~{r:.4g}" for name, r in others.items() if r is not None]
    if marked:
        summary.append((f"marked as orders of {reference}", ", ".join(marked) + " (their shaft turns at a fixed ratio)"))
    skipped = [name for name, r in others.items() if r is None]
    if skipped:
        summary.append(("not tracked here", f"{', '.join(skipped)} (orders of another shaft: run them on their own)"))
    return Written([plot, cut_plot], csv, group, summary)


def _fixed_ratio(order, speeds: dict[str, Signal], reference: str, spread: float = 0.02) -> float | None:
    """The order of `reference` that `order` (of another shaft) is, when that shaft turns at a
    ratio to the reference that varies by less than `spread` over the run (a gear stage: exactly
    fixed; an asynchronous motor's electrical orders: within its slip), else None."""
    ref, other = np.abs(speeds[reference].values), np.abs(speeds[order.reference].values)
    turning = ref > 0.1 * ref.max()
    if not np.any(turning):
        return None
    ratio = order.order * other[turning] / ref[turning]
    low, mid, high = np.percentile(ratio, [5, 50, 95])
    return float(mid) if high - low < spread * mid else None


def vkf(result: Path, channel: str, names: list[str] = (), bandwidth_hz: float = 20.0, bin_rpm: float = 100.0,
        plot: Path | None = None, csv: Path | None = None, start_s: float | None = None,
        stop_s: float | None = None) -> Written:
    """Vold-Kalman order extraction of several orders at once: their envelopes over the reference
    speed and the RMS of each share and of the rest of the signal per speed bin (seed 000, Fig. 3),
    over a time window (e.g. after the start-up transient of a run from rest)."""
    _positive(result, bandwidth=bandwidth_hz, bin=bin_rpm)
    signal = _window(load_signal(result, channel), start_s, stop_s, result)
    chosen, speeds = _orders(result, list(names))
    speeds = {name: _window(s, signal.time[0], signal.time[-1], result) for name, s in speeds.items()}
    vk = _checked(lambda: order_tools.vold_kalman(signal, chosen, speeds, bandwidth_hz), result)
    reference = chosen[0].reference
    speed = speeds[reference]
    n_rpm = np.abs(speed.values) * RPM_PER_RAD_S
    edges = np.arange(0.0, n_rpm.max() + bin_rpm, bin_rpm)
    shares = _checked(lambda: order_tools.share_rms(vk, speed, edges), result)
    # bins where an order's frequency is below twice the filter bandwidth hold no order (near standstill)
    where = np.digitize(n_rpm, edges) - 1
    for k, f in enumerate(vk.frequency):
        for b in range(shares.speed_rpm.size):
            in_bin = where == b
            if not np.any(in_bin) or np.abs(f[in_bin]).mean() < 2 * bandwidth_hz:
                shares.rms[k, b] = np.nan
    plot, csv, label = _outputs(result, "vkf", channel, plot, csv)
    # near standstill an envelope is no order (the filter is wider than the order's frequency)
    valid = np.abs(np.asarray(vk.frequency)) > 2 * bandwidth_hz
    shown = np.where(valid, vk.amplitude, np.nan)
    line_plot(plot, Column(reference, n_rpm, "rpm"),
              [Column(f"{n} (order {k:g} of {r})", a, vk.unit) for n, k, r, a in zip(vk.names, vk.orders, vk.references, shown)],
              f"{signal.name}: Vold-Kalman envelopes, bandwidth {bandwidth_hz:g} Hz", y_label=f"peak amplitude [{vk.unit}]",
              log_y=True)
    share_plot = _sibling(plot, "shares")
    line_plot(share_plot, Column(reference, shares.speed_rpm, "rpm"),
              [*[Column(n, r, vk.unit) for n, r in zip(shares.names, shares.rms)], Column("rest", shares.rest, vk.unit),
               Column("total", shares.total, vk.unit)],
              f"{signal.name}: RMS shares over speed ({bin_rpm:g} rpm bins)", y_label=f"RMS [{vk.unit}]", log_y=True)
    columns = [Column("speed", shares.speed_rpm, "rpm"), *[Column(f"{n}_rms", r, vk.unit) for n, r in zip(shares.names, shares.rms)],
               Column("rest_rms", shares.rest, vk.unit), Column("total_rms", shares.total, vk.unit)]
    write_csv(csv, columns)
    group = write_group(result, "vkf", label, [*columns, Column("time", vk.time, "s"),
                                               Column("amplitude", vk.amplitude, vk.unit),
                                               Column("rest", vk.rest, vk.unit)],
                        {"bandwidth_hz": bandwidth_hz, "orders": ",".join(vk.names), "reference": reference})
    summary = []
    for n, a, ok in zip(vk.names, vk.amplitude, valid):
        if np.any(ok):
            k = int(np.argmax(np.where(ok, a, -np.inf)))
            summary.append((f"{n} max", f"{a[k]:.4g} {vk.unit} at {n_rpm[k]:.0f} rpm ({reference})"))
    return Written([plot, share_plot], csv, group, summary)


def campbell(result: Path, channel: str, names: list[str] = (), segment_s: float = 0.05, f_max_hz: float | None = None,
             modes_hz: list[float] = (), plot: Path | None = None, csv: Path | None = None) -> Written:
    """Spectra over the reference speed (a colour map in dB, the waterfall of a run-up) with the
    named order lines f = k n / 60 and, when given, natural frequencies (horizontal lines) with
    their crossings with the orders marked in the summary."""
    _positive(result, segment=segment_s, f_max=f_max_hz)
    signal = load_signal(result, channel)
    chosen, speeds = _orders(result, list(names))
    reference = chosen[0].reference
    g = _checked(lambda: spectra.spectrogram(signal, segment_s, "peak"), result)
    ref = _level_reference(g.unit)
    n_rpm = np.interp(g.times, speeds[reference].time, np.abs(speeds[reference].values)) * RPM_PER_RAD_S
    keep = g.frequency <= (g.frequency[-1] if f_max_hz is None else f_max_hz)
    order = np.argsort(n_rpm, kind="stable")
    level = 20 * np.log10(np.maximum(g.values[keep][:, order], 1e-30) / ref.value)
    lines = []
    for o in chosen:
        n_o = np.interp(g.times, speeds[o.reference].time, np.abs(speeds[o.reference].values))[order]
        lines.append(Line(o.name, n_rpm[order], o.order * n_o / (2 * np.pi)))
    lines += [Line(f"{f:g} Hz", n_rpm[order], np.full(order.shape, f)) for f in modes_hz]
    crossings = []  # (order line, natural frequency, speed rpm) where an order line passes a natural frequency
    for f in modes_hz:
        for line in lines[:len(chosen)]:
            for k in np.nonzero(np.diff(np.sign(line.y - f)))[0][:3]:
                crossings.append((line.label, f, float(line.x[k])))
    plot, csv, label = _outputs(result, "campbell", channel, plot, csv)
    map_plot(plot, Column(reference, n_rpm[order], "rpm"), Column("frequency", g.frequency[keep], "Hz"), level,
             f"{ref.value:g} {ref.unit}", f"{signal.name}: spectra over speed, peak amplitude, df = {g.resolution:.3g} Hz",
             lines, points=[(x, f) for _, f, x in crossings])
    columns = [Column(reference, n_rpm[order], "rpm"), Column("time", g.times[order], "s")]
    write_csv(csv, columns)
    write_group(result, "campbell", label, [*columns, Column("frequency", g.frequency[keep], "Hz"),
                                            Column("peak_amplitude", g.values[keep][:, order], g.unit)])
    summary = [(f"{name} x {f:g} Hz", f"{x:.0f} rpm ({reference})") for name, f, x in crossings]
    return Written([plot], csv, f"post/campbell/{label}", summary)


def transmissibility(result: Path, reference: str, response: str, resolution_hz: float = 2.0, estimator: str = "H1",
                     plot: Path | None = None, csv: Path | None = None) -> Written:
    """Frequency response between two channels (H1 or H2 with coherence; between two responses of
    one kind it is their transmissibility, e.g. axle box -> frame), as a Bode plot."""
    x, y = load_signal(result, reference), load_signal(result, response)
    h = _checked(lambda: transfer_tools.frf(x, y, resolution_hz=resolution_hz, estimator=estimator), result)
    plot, csv, label = _outputs(result, "transmissibility", f"{_label(reference)}-{_label(response)}", plot, csv)
    f = Column("frequency", h.frequency, "Hz")
    bode_plot(plot, f, h.values, h.unit, f"{h.estimator}: {y.name} / {x.name}, df = {resolution_hz:g} Hz, "
              f"{h.averages} averages", h.coherence)
    columns = [f, Column("magnitude", h.magnitude, h.unit), Column("phase", h.phase, "rad"),
               Column("coherence", h.coherence, "1")]
    write_csv(csv, columns)
    group = write_group(result, "transmissibility", label, columns, {"estimator": h.estimator})
    good = h.coherence > 0.9
    return Written([plot], csv, group, [("averages", str(h.averages)),
                                        ("coherence > 0.9", f"{100 * good.mean():.0f} % of the bins"),
                                        ("largest |H|", f"{h.magnitude.max():.4g} {h.unit} at "
                                                        f"{h.frequency[int(np.argmax(h.magnitude))]:.1f} Hz")])


def contributions(result: Path, forces: list[str], resolution_hz: float = 2.0, f_min_hz: float = 20.0,
                  f_max_hz: float | None = None, plot: Path | None = None, csv: Path | None = None) -> Written:
    """Energy share of each force channel per 1/3-octave band (the direct force-channel energy of
    seed 002), as grouped bars, and each force's share of the whole."""
    if len(forces) < 2:
        raise KitError("contributions need at least two force channels", Where(result))
    _distinct(result, "force channels", forces)
    _positive(result, resolution=resolution_hz, f_max=f_max_hz)
    signals = [load_signal(result, c) for c in forces]
    top = 0.5 * signals[0].rate / 10 ** 0.1 if f_max_hz is None else f_max_hz
    shares = _checked(lambda: transfer_tools.force_band_shares(signals, resolution_hz=resolution_hz,
                                                               f_min_hz=f_min_hz, f_max_hz=top), result)
    plot, csv, label = _outputs(result, "contributions", f"{len(forces)}_forces", plot, csv)
    labels = [f"{c:.3g}" for c in shares.centre]
    series = [Column(name, 100 * shares.share[k], "%") for k, name in enumerate(shares.names)]
    bar_plot(plot, labels, series, "energy share per 1/3-octave band (mid-band frequency, Hz)", "share [%]")
    columns = [Column("mid_frequency", shares.centre, "Hz"),
               *[Column(f"{n}_energy", e, shares.unit) for n, e in zip(shares.names, shares.energy)]]
    write_csv(csv, columns)
    group = write_group(result, "contributions", label, columns)
    return Written([plot], csv, group, [(n, f"{100 * s:.1f} % of all bands")
                                        for n, s in zip(shares.names, shares.overall_share)])


def compare(result: Path, channel: str, order_name: str, measurement: Path, measured_channel: str,
            measured_speed: str, revolutions: float = 8.0, plot: Path | None = None, csv: Path | None = None) -> Written:
    """Overlay the computed and the measured cut of one order over speed; find their resonance
    peaks and report the differences in speed and level (seed 000: measured 400 rpm, computed 360 rpm)."""
    chosen, speeds = _orders(result, [order_name])
    order = chosen[0]
    signal = load_signal(result, channel)

    def cut(sig: Signal, speed: Signal):
        angle = order_tools.resample_to_angle(sig, speed, 1.25 * order.order)
        return order_tools.order_cuts(angle, [order], revolutions)[0]

    computed = _checked(lambda: cut(signal, speeds[order.reference]), result)
    m = _checked(lambda: compare_tools.read_measurement(measurement), measurement)
    # the measured speed channel stands for the order's reference shaft
    speed = _checked(lambda: m.signal(measured_speed), measurement)
    speed = Signal(speed.time, speed.values, speed.unit, f"operating/{order.reference}")
    measured_signal = _checked(lambda: m.signal(measured_channel), measurement)
    if measured_signal.unit != signal.unit:  # both in SI: a different unit is a different quantity
        raise KitError(f"--measured {measured_channel} is in {measured_signal.unit}, the computed {channel} in "
                       f"{signal.unit}: compare the same quantity", Where(measurement))
    measured = _checked(lambda: cut(measured_signal, speed), measurement)
    c = _checked(lambda: compare_tools.compare_order_cuts(measured.speed_rpm / RPM_PER_RAD_S, measured.amplitude,
                                                          computed.speed_rpm / RPM_PER_RAD_S, computed.amplitude,
                                                          unit=signal.unit), result)
    plot, csv, label = _outputs(result, "compare", f"{channel}-{order_name}", plot, csv)
    fig_x = Column(order.reference, computed.speed_rpm, "rpm")
    line_plot(plot, fig_x, [Column("computed", computed.amplitude, signal.unit),
                            Column("measured", np.interp(computed.speed_rpm, measured.speed_rpm, measured.amplitude),
                                   signal.unit)],
              f"order {order.name} ({order.order:g} x {order.reference}): computed vs measured",
              y_label=f"peak amplitude [{signal.unit}]")
    columns = [fig_x, Column("computed", computed.amplitude, signal.unit),
               Column("measured", np.interp(computed.speed_rpm, measured.speed_rpm, measured.amplitude), signal.unit)]
    write_csv(csv, columns)
    group = write_group(result, "compare", label, columns, {"measurement": str(measurement)})
    summary = [(f"peak {k + 1}", f"measured {p.measured.speed_rpm:.0f} rpm, computed {p.computed.speed_rpm:.0f} rpm: "
                                 f"{p.speed_difference_rpm:+.0f} rpm, {p.level_difference_db:+.1f} dB")
               for k, p in enumerate(c.pairs)]
    return Written([plot], csv, group, summary or [("peaks", "no pair of resonance peaks found")])
