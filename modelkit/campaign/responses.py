"""Named scalar responses of a run, extracted from its result file, and their check against the
resolved system before anything runs (an unknown channel or order is a mistake in the campaign)."""

from __future__ import annotations

import numpy as np

from modelkit.kit.documents import CampaignDoc, ResponseDoc
from modelkit.kit.errors import KitError, Where, did_you_mean
from modelkit.kit.folder import Entry
from modelkit.kit.units import UnitError, check_unit, dimensionality, from_si, to_si
from modelkit.linear.study import UNITS as FRF_UNITS
from modelkit.mbs.system import System
from modelkit.post.orders import load_orders, vold_kalman
from modelkit.post.signal import Signal, channel_path, load_signal
from modelkit.post.spectra import amplitude_spectrum
from modelkit.results.frf import read_frf
from modelkit.results.reader import Result, open_result
from modelkit.results.writer import SENSOR_UNITS

ORDER_MEASURES = ("order_rms", "order_max", "resonance_speed")
FRF_MEASURES = ("frf_max", "frf_peak_frequency")
# The dimension each measure reports: that of the channel, a frequency or a rotational speed.
MEASURE_DIMENSION = {"peak_frequency": "Hz", "first_frequency": "Hz", "resonance_speed": "rad/s",
                     "frf_peak_frequency": "Hz"}


def _fail(name: str, message: str, where: Where) -> KitError:
    return KitError(f"response '{name}': {message}", where)


def _channel_unit(system: System, channel: str, name: str, where: Where) -> str | None:
    """The unit of a channel the run will write (None for force and operating channels, whose
    unit the result file tells); unknown sensors, quantities or elements are errors."""
    path, _ = channel_path(channel)
    group, _, rest = path.partition("/")
    if group == "sensors":
        sensor, _, quantity = rest.partition("/")
        sensors = {s.path: s for s in system.sensors}
        if sensor not in sensors:
            raise _fail(name, f"unknown sensor '{sensor}'" + did_you_mean(sensor, sensors), where)
        if quantity not in sensors[sensor].quantities:
            raise _fail(name, f"sensor '{sensor}' records no '{quantity}'" + did_you_mean(quantity, sensors[sensor].quantities), where)
        return SENSOR_UNITS[quantity]
    if group == "forces":
        element = rest.rpartition("/")[0]
        elements = [e.path for e in system.elements]
        if element not in elements:
            raise _fail(name, f"unknown force element '{element}'" + did_you_mean(element, elements), where)
        return None
    if group == "operating":
        operating = [o.name for o in system.operating]
        if rest not in operating:
            raise _fail(name, f"unknown operating channel '{rest}'" + did_you_mean(rest, operating), where)
        return None
    raise _fail(name, f"unknown channel '{channel}' (sensors/<sensor>/<quantity>[:x|y|z|magnitude], "
                      "forces/<element>/<quantity>, operating/<channel>)", where)


def _frf_pair(channel: str) -> tuple[str, str] | None:
    """(output, input) of a channel `frf/<output>/<input>`, else None."""
    group, _, rest = channel.partition("/")
    output, _, inp = rest.partition("/")
    return (output, inp) if group == "frf" and output and inp and "/" not in inp else None


def _frf_unit(system: System, channel: str, name: str, where: Where) -> str:
    """The unit of |H| of the pair `frf/<output>/<input>` of the system's analysis."""
    pair = _frf_pair(channel)
    if pair is None:
        raise _fail(name, f"'{channel}' is not a frequency response: frf/<output>/<input>", where)
    output, inp = pair
    outputs = {o.name: o for o in system.analysis.outputs}
    inputs = {i.name: i for i in system.analysis.inputs}
    if output not in outputs:
        raise _fail(name, f"unknown analysis output '{output}'" + did_you_mean(output, outputs), where)
    if inp not in inputs:
        raise _fail(name, f"unknown analysis input '{inp}'" + did_you_mean(inp, inputs), where)
    return f"{FRF_UNITS[outputs[output].quantity]}/{FRF_UNITS[inputs[inp].quantity]}"


def check_responses(entry: Entry[CampaignDoc], system: System) -> None:
    """Refuse responses that name a channel, order or unit the runs of `system` will not have."""
    orders = [o.name for o in system.operating if o.kind == "order"]
    for name, response in entry.doc.responses.items():
        where = entry.where("responses", name)
        try:
            check_unit(response.unit)
            to_si(response.start, "s")
            to_si(response.bandwidth, "Hz")
        except UnitError as exc:
            raise _fail(name, str(exc), where) from None
        if response.measure == "first_frequency":
            if entry.doc.analysis != "modal":
                raise _fail(name, "first_frequency needs `analysis: modal`", where)
        elif response.channel is None:
            raise _fail(name, f"measure '{response.measure}' needs a `channel`", where)
        else:
            channel_where = entry.where("responses", name, "channel")
            if response.measure in FRF_MEASURES:
                if entry.doc.analysis != "frf":
                    raise _fail(name, f"{response.measure} needs `analysis: frf`", where)
                unit = _frf_unit(system, response.channel, name, channel_where)
            else:
                unit = _channel_unit(system, response.channel, name, channel_where)
            expected = MEASURE_DIMENSION.get(response.measure, unit)
            if expected is not None and dimensionality(expected) != dimensionality(response.unit):
                raise _fail(name, f"unit '{response.unit}' does not fit measure '{response.measure}' of "
                                  f"'{response.channel}' (a quantity like '{expected}')", entry.where("responses", name, "unit"))
        if response.measure in ORDER_MEASURES:
            if response.order is None:
                raise _fail(name, f"measure '{response.measure}' needs an `order`", where)
            if response.order not in orders:
                raise _fail(name, f"unknown order '{response.order}'" + did_you_mean(response.order, orders),
                            entry.where("responses", name, "order"))


def _windowed(signal: Signal, start_s: float) -> Signal:
    keep = signal.time >= start_s
    return Signal(signal.time[keep], signal.values[keep], signal.unit, signal.name)


def _order_measure(result: Result, signal: Signal, response: ResponseDoc) -> tuple[float, str]:
    """RMS over the record, largest RMS over speed, or the reference speed at that largest value, of
    the order's Vold-Kalman component; samples where the order's frequency is below twice the
    filter bandwidth (near standstill) hold no order and are left out."""
    bandwidth = to_si(response.bandwidth, "Hz")
    (order,), speeds = load_orders(result, [str(response.order)])
    speed = _windowed(speeds[order.reference], float(signal.time[0]))
    vk = vold_kalman(signal, [order], {order.reference: speed}, bandwidth)
    valid = np.abs(vk.frequency[0]) > 2 * bandwidth
    if not np.any(valid):
        raise ValueError(f"order '{order.name}' stays below {2 * bandwidth:g} Hz over the whole record")
    if response.measure == "order_rms":
        return float(np.sqrt(np.mean(vk.waveform[0][valid] ** 2))), signal.unit
    amplitude = np.where(valid, vk.amplitude[0], -np.inf)
    k = int(np.argmax(amplitude))
    if response.measure == "order_max":
        return float(amplitude[k] / np.sqrt(2.0)), signal.unit  # peak amplitude -> RMS of a sine
    return float(abs(speed.values[k])), "rad/s"


def _frf_measure(result: Result, response: ResponseDoc) -> tuple[float, str]:
    """Largest |H| of the pair over the analysed frequencies, or the frequency where it is."""
    frf = read_frf(result.path)
    output, inp = _frf_pair(str(response.channel)) or ("", "")
    if output not in frf.outputs or inp not in frf.inputs:
        raise ValueError(f"the frequency response has no pair '{response.channel}'")
    o, i = frf.outputs.index(output), frf.inputs.index(inp)
    magnitude = np.abs(frf.h[:, o, i])
    k = int(np.argmax(magnitude))
    if response.measure == "frf_max":
        return float(magnitude[k]), f"{frf.output_units[o]}/{frf.input_units[i]}"
    return float(frf.frequency_hz[k]), "Hz"


def measure(result: Result, response: ResponseDoc) -> float:
    """The value of one response in its `unit`."""
    if response.measure == "first_frequency":
        frequencies = result["modes/frequencies"].data
        return from_si(float(np.min(frequencies[frequencies > 0])), response.unit)
    if response.measure in FRF_MEASURES:
        value, unit = _frf_measure(result, response)
        return from_si(to_si(value, unit), response.unit)
    signal = _windowed(load_signal(result, str(response.channel)), to_si(response.start, "s"))
    if signal.time.size < 2:
        raise ValueError(f"the record of '{response.channel}' is shorter than `start`")
    values = signal.values
    if response.measure in ORDER_MEASURES:
        value, unit = _order_measure(result, signal, response)
    elif response.measure == "peak_frequency":
        spectrum = amplitude_spectrum(signal, "peak", "hann")
        above_dc = spectrum.frequency > 0
        value, unit = float(spectrum.frequency[above_dc][np.argmax(spectrum.values[above_dc])]), "Hz"
    else:
        reduce = {"max": np.max, "min": np.min, "mean": np.mean, "rms": lambda v: np.sqrt(np.mean(v**2))}
        value, unit = float(reduce[response.measure](values)), signal.unit
    if dimensionality(unit) != dimensionality(response.unit):
        raise ValueError(f"response unit '{response.unit}' does not fit '{response.channel}' in {unit}")
    return from_si(to_si(value, unit), response.unit)


def extract(result_path: str, responses: dict[str, ResponseDoc]) -> dict[str, float]:
    """Every response of a run's result file, each in its unit."""
    with open_result(result_path) as result:
        return {name: measure(result, response) for name, response in responses.items()}
