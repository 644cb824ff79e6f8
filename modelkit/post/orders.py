"""Orders of a run: computed order tracking and the Vold-Kalman order filter.

An order is a multiple of a shaft's rotation frequency: order k of a speed channel omega (rad/s)
has the frequency f = k omega / (2 pi), Hz, and the phase k theta with theta = integral omega dt,
rad. Orders are named (`mesh_1`), not numbered: `orders_from_result` reads the orders a loadcase
declares in its `operating:` channels, `harmonic_orders` defines further ones (a motor's
electrical orders).

Two analyses, both on a Signal (modelkit.post.signal) and the speed channels (rad/s) of the run:

* computed order tracking (Fyfe & Munck 1997; Brandt, Noise and Vibration Analysis, 2011,
  ch. 12): `resample_to_angle` samples the signal uniformly in the angle of one reference shaft,
  `order_map` gives windowed spectra of blocks of revolutions (speed x order), `order_cuts`
  the amplitude of chosen orders over speed, `average_over_speed` both in speed bins;
* the second-generation Vold-Kalman filter (Vold & Leuridan 1993; Tůma 2005; Pan & Lin 2006):
  `vold_kalman` solves for the complex envelopes of several orders at once (of one or several
  reference shafts, so crossing orders are separated) and returns their waveforms, amplitudes
  and the rest of the signal; `share_rms` gives the RMS of each share per speed bin.

Amplitude convention: `amplitude` is the peak amplitude A of the order's sinusoid
A cos(k theta + phi) unless a function is asked for RMS (A / sqrt 2); every result says which.
Speeds on plot axes are in rpm (`speed_rpm`, the magnitude of the reference speed); all inputs
are SI (rad/s, s, Hz).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from scipy import sparse
from scipy.integrate import cumulative_trapezoid
from scipy.interpolate import CubicSpline
from scipy.signal import firwin, get_window, kaiserord, resample_poly
from scipy.sparse.linalg import spsolve

from modelkit.kit.errors import did_you_mean
from modelkit.post.signal import Signal, load_signal
from modelkit.results.reader import Result, open_result

RPM = 60.0 / (2.0 * np.pi)  # rpm per rad/s
Convention = Literal["peak", "rms"]

# Computed order tracking: angle-domain samples per revolution = OVERSAMPLING x the highest order
# analysed, the 2.56 of FFT analysers (Brandt 2011, ch. 12), so the band up to max_order stays
# clear of the images folded about N/2; the anti-alias filter attenuates them by STOPBAND_DB.
OVERSAMPLING = 2.56
STOPBAND_DB = 60.0
# Band-limited interpolation of the time signal before it is read at the instants of the angle
# grid: upsampled by this factor (polyphase FIR), then a cubic spline; the spline alone would lose
# about 0.7 % at 0.2 x the sample rate, after upsampling the error stays below 0.05 %.
UPSAMPLING = 4
# Largest angle grid of the first (fine) resampling stage before the anti-alias filter, samples.
MAX_FINE_SAMPLES = 50_000_000


@dataclass(frozen=True)
class Order:
    """Order `order` (multiples of the shaft's rotation frequency) of the speed channel `reference`
    (an /operating channel, rad/s); `name` labels it (`mesh_1`)."""

    name: str
    order: float
    reference: str

    def frequency(self, speed: np.ndarray) -> np.ndarray:
        """Frequency of the order, Hz, at the reference speeds `speed` (rad/s): f = k omega / (2 pi)."""
        return self.order * np.asarray(speed, dtype=float) / (2.0 * np.pi)


def harmonic_orders(reference: str, fundamental: float, harmonics: Iterable[float], prefix: str) -> dict[str, Order]:
    """Orders h x `fundamental` of the speed channel `reference` for each h of `harmonics`, named
    f"{prefix}{h:g}": the electrical orders of a motor with p pole pairs are
    harmonic_orders("motor_speed", p, (6, 12), "el") -> el6 = order 6 p, el12 = order 12 p (the
    electrical frequency is p times the mechanical one)."""
    if not np.isfinite(fundamental) or fundamental <= 0:
        raise ValueError(f"the fundamental order must be a positive number (got {fundamental})")
    out: dict[str, Order] = {}
    for h in harmonics:
        if not np.isfinite(h) or h <= 0:
            raise ValueError(f"harmonic numbers must be positive (got {h})")
        name = f"{prefix}{h:g}"
        out[name] = Order(name, float(h) * float(fundamental), reference)
    return out


def orders_from_result(result: Result | str | Path) -> dict[str, Order]:
    """The named orders a run's loadcase declares: every /operating channel written for
    `order_of: <speed channel>` + `order: k` (docs/kit-format.md), read from its attributes
    `order` and `order_of`."""
    if not isinstance(result, Result):
        with open_result(result) as r:
            return orders_from_result(r)
    orders: dict[str, Order] = {}
    for path, *_ in result.channels():
        group, _, name = path.partition("/")
        if group == "operating" and "order_of" in (attrs := result.attributes(path)):
            orders[name] = Order(name, float(attrs["order"]), str(attrs["order_of"]))
    return orders


def select_orders(available: Mapping[str, Order], names: Sequence[str]) -> list[Order]:
    """The orders `names` of `available` (e.g. orders_from_result(r) | harmonic_orders(...)), in that
    order; an unknown name is a ValueError that lists the known ones."""
    if not names:
        raise ValueError("no orders chosen")
    missing = [n for n in names if n not in available]
    if missing:
        raise ValueError(f"unknown order '{missing[0]}'" + did_you_mean(missing[0], available))
    return [available[n] for n in names]


def load_orders(result: Result | str | Path, names: Sequence[str],
                extra: Mapping[str, Order] | None = None) -> tuple[list[Order], dict[str, Signal]]:
    """The orders `names` (declared by the loadcase, see orders_from_result, or in `extra`) and the
    /operating speed channels they refer to, as Signals keyed by channel name."""
    if not isinstance(result, Result):
        with open_result(result) as r:
            return load_orders(r, names, extra)
    available = {**orders_from_result(result), **(extra or {})}
    chosen = select_orders(available, names)
    speed_names = {path.split("/", 1)[1] for path, unit, _, _ in result.channels()
                   if path.startswith("operating/") and unit == "rad/s"}
    speeds: dict[str, Signal] = {}
    for o in chosen:
        if o.reference not in speed_names:
            raise ValueError(f"order '{o.name}' refers to '{o.reference}', no speed channel (rad/s) of /operating"
                             + did_you_mean(o.reference, speed_names))
        speeds[o.reference] = load_signal(result, f"operating/{o.reference}")
    return chosen, speeds


def _reference_name(speed: Signal) -> str:
    return speed.name.removeprefix("operating/")


def _check_speed(signal: Signal, speed: Signal) -> np.ndarray:
    """The values of `speed` (rad/s) after checking they are sampled like `signal`."""
    if speed.unit != "rad/s":
        raise ValueError(f"speed channel '{speed.name}' has unit '{speed.unit}'; a reference speed is in rad/s")
    if speed.values.shape != signal.values.shape:
        raise ValueError(f"speed channel '{speed.name}' has {speed.values.size} samples, the signal "
                         f"'{signal.name}' {signal.values.size}: both must come from the same run")
    if not np.allclose(speed.time, signal.time, rtol=0.0, atol=1e-9 * max(1.0, float(np.max(np.abs(signal.time))))):
        raise ValueError(f"speed channel '{speed.name}' and signal '{signal.name}' have different sample times")
    return np.asarray(speed.values, dtype=float)


def _check_signal(signal: Signal) -> None:
    if signal.values.ndim != 1 or signal.values.size < 16 or signal.time.shape != signal.values.shape:
        raise ValueError(f"signal '{signal.name}' must be one channel of at least 16 samples with a time each")
    if not np.all(np.isfinite(signal.values)):
        raise ValueError(f"signal '{signal.name}' has non-finite values")
    dt = np.diff(signal.time)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * np.mean(dt):
        raise ValueError(f"signal '{signal.name}' is not sampled uniformly in time")


# --------------------------------------------------------------------------------------------------
# Computed order tracking


@dataclass(frozen=True)
class AngleSignal:
    """A signal sampled uniformly in the angle of a reference shaft.

    angle (m,) rad from the start of the analysed range, step 2 pi / samples_per_revolution;
    values (m,) in `unit`; time (m,) s and speed (m,) rad/s (magnitude) at each angle sample.
    Orders up to `max_order` are free of aliasing."""

    angle: np.ndarray
    values: np.ndarray
    time: np.ndarray
    speed: np.ndarray
    samples_per_revolution: int
    max_order: float
    reference: str
    unit: str
    name: str


def resample_to_angle(signal: Signal, speed: Signal, max_order: float, min_speed: float | None = None) -> AngleSignal:
    """`signal` sampled uniformly in the angle of the shaft turning at `speed` (rad/s; its rotation
    sense is that of its largest magnitude), for orders up to `max_order`.

    The analysed range runs from the first to the last sample where the shaft turns at least at
    `min_speed` (rad/s; default 5 % of the largest speed) in that sense; within it the speed must
    not reverse. Steps (computed order tracking, Fyfe & Munck 1997; Brandt 2011, ch. 12):

    1. angle theta(t) = integral of the speed, trapezoidal rule;
    2. the signal is read at the instants t(theta) of a fine angle grid of q N samples per
       revolution, N = ceil(2.56 max_order); q is chosen so that this grid samples faster than the
       time signal (q N omega_min / (2 pi) >= sample rate) at the lowest speed, so reading the
       band-limited signal there is an interpolation without aliasing (band-limited: upsampled x4
       by a polyphase FIR, then a cubic spline);
    3. anti-alias low-pass in the angle domain (a Kaiser-window FIR, passband to max_order,
       stopband from N - max_order, 60 dB) and decimation by q to N samples per revolution: orders
       above N - max_order, which would fold onto 0..max_order, are removed at every speed.
    """
    _check_signal(signal)
    w = _check_speed(signal, speed)
    if not np.isfinite(max_order) or max_order <= 0:
        raise ValueError(f"max_order must be positive (got {max_order})")
    sense = 1.0 if w[np.argmax(np.abs(w))] >= 0 else -1.0
    w = sense * w
    top = float(np.max(w))
    if top <= 0:
        raise ValueError(f"speed channel '{speed.name}' never turns: no angle to resample on")
    floor = 0.05 * top if min_speed is None else float(min_speed)
    if not 0 < floor < top:
        raise ValueError(f"min_speed must lie between 0 and the largest speed {top:.6g} rad/s (got {floor:.6g})")
    turning = np.flatnonzero(w >= floor)
    i0, i1 = int(turning[0]), int(turning[-1]) + 1
    if i1 - i0 < 16:
        raise ValueError(f"speed channel '{speed.name}' stays above min_speed for fewer than 16 samples")
    t, ws = signal.time[i0:i1], w[i0:i1]
    if np.any(ws <= 0):
        raise ValueError(f"speed channel '{speed.name}' reverses or stops within the analysed range "
                         f"({t[0]:.4g} s to {t[-1]:.4g} s), where the speed exceeds 5 % of its largest value; an "
                         f"order analysis needs a shaft turning one way")
    theta = cumulative_trapezoid(ws, t, initial=0.0)
    fs = signal.rate
    n_rev = int(np.ceil(OVERSAMPLING * max_order))
    q = int(np.ceil(2.0 * np.pi * fs / (float(np.min(ws)) * n_rev)))
    n_fine = int(theta[-1] / (2.0 * np.pi) * n_rev * q)
    if n_fine > MAX_FINE_SAMPLES:
        raise ValueError(f"resampling '{signal.name}' needs {n_fine} angle samples; the speed range is too wide "
                         "(choose a larger min_speed) or max_order too high")
    fine = np.arange(n_fine) * (2.0 * np.pi / (n_rev * q))
    t_fine = np.interp(fine, theta, t)
    # band-limited interpolation of the time signal at the instants of the fine angle grid
    up = resample_poly(signal.values, UPSAMPLING, 1)
    t_up = signal.time[0] + np.arange(up.size) / (UPSAMPLING * fs)
    x_fine = CubicSpline(t_up, up)(t_fine)
    # anti-alias FIR in the order domain (kaiserord: transition width relative to the fine grid's
    # Nyquist order q N / 2), then keep every q-th sample
    width = (n_rev - 2.0 * max_order) / (n_rev * q / 2.0)
    taps, beta = kaiserord(STOPBAND_DB, width)
    taps += 1 - taps % 2  # odd: linear phase with a whole-sample delay that resample_poly removes
    h = firwin(taps, 1.0 / q, window=("kaiser", beta))
    x = resample_poly(x_fine, 1, q, window=h)
    angle = fine[::q][:x.size]
    t_out = t_fine[::q][:x.size]
    return AngleSignal(angle, x, t_out, np.interp(t_out, t, ws), n_rev, float(max_order), _reference_name(speed),
                       signal.unit, signal.name)


@dataclass(frozen=True)
class OrderMap:
    """Order spectra over speed: amplitude (blocks, orders) of each order (orders, multiples of the
    reference shaft's rotation frequency, step 1 / revolutions) in each block of `revolutions`
    revolutions (Hann window); speed_rpm and time (blocks,) are the window-weighted mean reference
    speed (rpm) and time (s) of each block; `convention` 'peak' (A of A cos) or 'rms' (A / sqrt 2)."""

    speed_rpm: np.ndarray
    time: np.ndarray
    orders: np.ndarray
    amplitude: np.ndarray
    unit: str
    convention: str
    reference: str
    revolutions: float
    name: str


@dataclass(frozen=True)
class OrderCut:
    """Amplitude (blocks,) of order `order` over the reference speed speed_rpm (blocks,) at block
    times time (s); `convention` 'peak' or 'rms' as in OrderMap."""

    name: str
    order: float
    reference: str
    speed_rpm: np.ndarray
    time: np.ndarray
    amplitude: np.ndarray
    unit: str
    convention: str


def _blocks(a: AngleSignal, revolutions: float, overlap: float) -> tuple[np.ndarray, np.ndarray]:
    """(first sample of each block, Hann window (L,)) for blocks of L = revolutions x N samples."""
    if not np.isfinite(revolutions) or revolutions <= 0:
        raise ValueError(f"revolutions per block must be positive (got {revolutions})")
    if not 0 <= overlap < 1:
        raise ValueError(f"overlap must be in [0, 1) (got {overlap})")
    length = int(round(revolutions * a.samples_per_revolution))
    if length < 8 or length > a.values.size:
        raise ValueError(f"{revolutions:g} revolutions per block do not fit the {a.values.size} angle samples "
                         f"({a.values.size / a.samples_per_revolution:.1f} revolutions)")
    step = max(1, int(round(length * (1.0 - overlap))))
    starts = np.arange(0, a.values.size - length + 1, step)
    return starts, get_window("hann", length)  # periodic Hann: 0.5 - 0.5 cos(2 pi j / L)


def _block_axes(a: AngleSignal, starts: np.ndarray, window: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Window-weighted mean speed (rpm) and time (s) of each block: the spectrum of a block estimates
    the window-weighted mean of the order's amplitude over the block."""
    idx = starts[:, None] + np.arange(window.size)[None, :]
    weight = window / window.sum()
    return (a.speed[idx] @ weight) * RPM, a.time[idx] @ weight


def _scale(convention: Convention) -> float:
    """Factor from the peak amplitude to the asked convention."""
    if convention not in ("peak", "rms"):
        raise ValueError(f"amplitude convention must be 'peak' or 'rms' (got '{convention}')")
    return 1.0 if convention == "peak" else 1.0 / np.sqrt(2.0)


def average_over_speed(speed_rpm: np.ndarray, amplitude: np.ndarray,
                       edges_rpm: Sequence[float] | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Block amplitudes (blocks,) or (blocks, orders) of an OrderCut or OrderMap averaged into speed
    bins [edges_rpm[i], edges_rpm[i+1]) of their block speeds speed_rpm (rpm): (bin centres rpm,
    the power average sqrt(mean A^2) of the blocks in each bin, NaN where a bin has none). The
    convention (peak or RMS) stays that of the amplitudes."""
    edges = np.asarray(edges_rpm, dtype=float)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError("speed bin edges (rpm) must be at least two increasing values")
    values = np.asarray(amplitude, dtype=float)
    if values.shape[0] != np.size(speed_rpm):
        raise ValueError(f"{values.shape[0]} block amplitudes for {np.size(speed_rpm)} block speeds")
    which = np.digitize(speed_rpm, edges) - 1
    out = np.full((edges.size - 1, *values.shape[1:]), np.nan)
    for i in range(edges.size - 1):
        if np.any(which == i):
            out[i] = np.sqrt(np.mean(values[which == i] ** 2, axis=0))
    return 0.5 * (edges[1:] + edges[:-1]), out


def order_map(a: AngleSignal, revolutions: float = 8.0, overlap: float = 0.75,
              convention: Convention = "peak") -> OrderMap:
    """Order spectra of blocks of `revolutions` revolutions of an angle-domain signal, overlapping by
    `overlap`, Hann window, orders 0..max_order in steps of 1 / revolutions.

    Amplitude of order bin m: A_m = 2 |X_m| / sum(w) with X = DFT(w x) (the peak amplitude of a
    sinusoid on the bin; DC without the factor 2), x 1/sqrt 2 for 'rms'. An order between bins
    reads low (Hann scalloping, up to 15 %); order_cuts evaluates exact orders."""
    starts, window = _blocks(a, revolutions, overlap)
    scale = _scale(convention)
    idx = starts[:, None] + np.arange(window.size)[None, :]
    spectra = np.fft.rfft(a.values[idx] * window, axis=1)
    orders = np.arange(spectra.shape[1]) * a.samples_per_revolution / float(window.size)
    keep = orders <= a.max_order
    amplitude = scale * 2.0 * np.abs(spectra[:, keep]) / window.sum()
    amplitude[:, 0] = np.abs(spectra[:, 0]) / window.sum()  # the mean: neither 2 nor 1 / sqrt 2
    speed_rpm, time = _block_axes(a, starts, window)
    return OrderMap(speed_rpm, time, orders[keep], amplitude, a.unit, convention, a.reference,
                    float(revolutions), a.name)


def order_cuts(a: AngleSignal, orders: Sequence[Order], revolutions: float = 8.0, overlap: float = 0.75,
               convention: Convention = "peak") -> list[OrderCut]:
    """The amplitude of each of `orders` (of the shaft `a` was resampled on) over speed, in the blocks
    of order_map, evaluated at the exact order k (no scalloping): A = 2 |sum_j w_j x_j
    exp(-i k theta_j)| / sum(w), the DFT of the windowed block at k (peak; x 1/sqrt 2 for 'rms')."""
    starts, window = _blocks(a, revolutions, overlap)
    scale = _scale(convention)
    idx = starts[:, None] + np.arange(window.size)[None, :]
    blocks = a.values[idx] * window
    speed_rpm, time = _block_axes(a, starts, window)
    cuts = []
    for o in orders:
        if o.reference != a.reference:
            raise ValueError(f"order '{o.name}' is an order of '{o.reference}'; this signal is resampled on the "
                             f"angle of '{a.reference}' (resample on '{o.reference}' for it)")
        if not 0 < o.order <= a.max_order:
            raise ValueError(f"order '{o.name}' ({o.order:g}) lies outside the alias-free band 0..{a.max_order:g} "
                             "of the resampled signal (raise max_order)")
        amplitude = 2.0 * np.abs(np.sum(blocks * np.exp(-1j * o.order * a.angle[idx]), axis=1)) / window.sum()
        cuts.append(OrderCut(o.name, o.order, o.reference, speed_rpm, time, scale * amplitude, a.unit, convention))
    return cuts


# --------------------------------------------------------------------------------------------------
# Vold-Kalman order filter, second generation


def vkf_weight(bandwidth_hz: float, rate: float) -> float:
    """Weighting factor r of the structural equation of the 2-pole Vold-Kalman filter with the -3 dB
    bandwidth `bandwidth_hz` (full width, Hz) at the sample rate `rate` (Hz).

    For a component of constant frequency the least-squares solution is the filter
    H(f) = 1 / (1 + r^2 |1 - exp(-i 2 pi df / rate)|^4) of the offset df from the tracked frequency
    (the second difference, squared), with |1 - exp(-i phi)|^2 = 4 sin^2(phi / 2). H = 1/sqrt 2 at
    df = B / 2 gives, as Tůma (2005) sets the passband from this response,
    r^2 = (sqrt 2 - 1) / (4 sin^2(pi B / (2 rate)))^2, about (sqrt 2 - 1) (rate / (pi B))^4."""
    if not np.isfinite(bandwidth_hz) or not 0 < bandwidth_hz < rate / 2:
        raise ValueError(f"Vold-Kalman bandwidth must lie between 0 and half the sample rate {rate / 2:g} Hz "
                         f"(got {bandwidth_hz} Hz)")
    return float(np.sqrt((np.sqrt(2.0) - 1.0)) / (4.0 * np.sin(np.pi * bandwidth_hz / (2.0 * rate)) ** 2))


@dataclass(frozen=True)
class VoldKalman:
    """Orders extracted by the Vold-Kalman filter from a signal of `unit`.

    time (n,) s; names, order numbers and references (K,) of the orders; frequency (K, n) Hz;
    envelope (K, n) complex x_k of the data equation y = sum_k x_k exp(i k theta_k) + noise;
    amplitude (K, n) = 2 |x_k|, the peak amplitude of the order (its waveform is
    amplitude cos(k theta + arg x_k)); waveform (K, n) = 2 Re(x_k exp(i k theta_k)) in `unit`;
    rest (n,) = signal - sum of the waveforms; bandwidth_hz (K,) -3 dB bandwidths and weight (K,)
    the weighting factors r used (vkf_weight)."""

    time: np.ndarray
    names: tuple[str, ...]
    orders: tuple[float, ...]
    references: tuple[str, ...]
    frequency: np.ndarray
    envelope: np.ndarray
    amplitude: np.ndarray
    waveform: np.ndarray
    rest: np.ndarray
    bandwidth_hz: np.ndarray
    weight: np.ndarray
    unit: str
    name: str


def vold_kalman(signal: Signal, orders: Sequence[Order], speeds: Mapping[str, Signal],
                bandwidth_hz: float | Sequence[float]) -> VoldKalman:
    """Extract the orders `orders` of `signal` at once with the second-generation Vold-Kalman filter.

    `speeds` holds the reference speed channels (rad/s, sampled like the signal) by name (the
    orders' `reference`); a component of fixed frequency f is an order 1 of a constant speed
    2 pi f. `bandwidth_hz`: the -3 dB bandwidth of each order's filter, Hz (one for all or one per
    order).

    With the phases Theta_k(n) = k_k integral omega_ref dt and c_k(n) = exp(i Theta_k(n)), the
    envelopes x_k (complex) minimise (Vold & Leuridan 1993; Pan & Lin 2006)

        sum_k r_k^2 |A x_k|^2 + |y - sum_k C_k x_k|^2,

    A the (n-2, n) second difference (structural equation x(n) - 2 x(n+1) + x(n+2) = eps,
    2-pole filter), C_k = diag(c_k) (data equation), r_k = vkf_weight(B_k): the least-squares
    problem min |b - M x|^2 with M = [C_1 ... C_K; blockdiag(r_k A)], b = [y; 0], one sparse
    banded system in all K envelopes. Its normal equations

        (r_k^2 A^T A + I) x_k + sum_{j != k} C_k^H C_j x_j = C_k^H y,   k = 1..K,

    lose the data term I to rounding next to r_k^2 A^T A once r_k^2 reaches ~1e14 (bandwidths
    below ~1e-4 x the sample rate: 11 % error at 0.5 Hz and 8192 Hz); so the augmented system
    of the same problem (Björck, Numerical Methods for Least Squares Problems, 1996: augmented system)

        [I  M; M^H  0] [rho; x] = [b; 0],   rho = b - M x,

    whose condition is that of M, not of M^H M, is solved directly (scipy.sparse.linalg.spsolve).
    Solving for all orders at once shares the signal between orders whose frequencies cross
    instead of counting it twice.

    The real signal holds each order at +f and -f; x_k takes the +f part, so the amplitude is
    2 |x_k|. Where an order's frequency comes within about the bandwidth of 0 Hz (a shaft near
    standstill) the -f part falls into its band and the envelope is not reliable."""
    _check_signal(signal)
    if not orders:
        raise ValueError("no orders to extract")
    names = [o.name for o in orders]
    if len(set(names)) != len(names):
        raise ValueError(f"orders named twice: {sorted({n for n in names if names.count(n) > 1})}")
    k_orders = len(orders)
    rate = signal.rate
    bw = np.asarray(bandwidth_hz, dtype=float).ravel()
    if bw.size == 1:
        bw = np.full(k_orders, float(bw[0]))
    elif bw.size != k_orders:
        raise ValueError(f"{bw.size} bandwidths for {k_orders} orders: give one, or one per order")
    r = np.array([vkf_weight(b, rate) for b in bw])
    n = signal.values.size
    y = np.asarray(signal.values, dtype=float)
    phase = np.empty((k_orders, n))
    frequency = np.empty((k_orders, n))
    for k, o in enumerate(orders):
        if o.reference not in speeds:
            raise ValueError(f"order '{o.name}' needs the speed channel '{o.reference}'"
                             + did_you_mean(o.reference, speeds))
        w = _check_speed(signal, speeds[o.reference])
        phase[k] = o.order * cumulative_trapezoid(w, signal.time, initial=0.0)
        frequency[k] = o.frequency(w)
    c = np.exp(1j * phase)
    second = sparse.diags([np.ones(n - 2), -2.0 * np.ones(n - 2), np.ones(n - 2)], [0, 1, 2], shape=(n - 2, n))
    m = sparse.vstack([sparse.hstack([sparse.diags(ck) for ck in c]),
                       sparse.block_diag([rk * second for rk in r])]).tocsr()
    rows = m.shape[0]
    augmented = sparse.bmat([[sparse.identity(rows), m], [m.conj().T, None]]).tocsc()
    rhs = np.zeros(rows + n * k_orders, dtype=complex)
    rhs[:n] = y
    x = spsolve(augmented, rhs)[rows:].reshape(k_orders, n)
    waveform = 2.0 * np.real(x * c)
    return VoldKalman(signal.time, tuple(names), tuple(float(o.order) for o in orders),
                      tuple(o.reference for o in orders), frequency, x, 2.0 * np.abs(x), waveform,
                      y - waveform.sum(axis=0), bw, r, signal.unit, signal.name)


@dataclass(frozen=True)
class ShareRMS:
    """RMS of each share of a signal per speed bin (seed 000, Fig. 3): speed_rpm (m,) bin centres
    and edges_rpm (m + 1,) of the reference `reference` (magnitude of its speed); rms (K, m) of the
    order waveforms `names`, rest (m,) of the rest of the signal, total (m,) of the signal, all in
    `unit` (RMS over the samples in the bin; NaN where a bin has none); samples (m,) per bin."""

    speed_rpm: np.ndarray
    edges_rpm: np.ndarray
    names: tuple[str, ...]
    rms: np.ndarray
    rest: np.ndarray
    total: np.ndarray
    samples: np.ndarray
    reference: str
    unit: str


def share_rms(vk: VoldKalman, speed: Signal, edges_rpm: Sequence[float] | np.ndarray) -> ShareRMS:
    """RMS of each extracted order, of the rest and of the whole signal over the samples whose
    reference speed |speed| (rad/s, sampled like the signal) falls into each bin [edges_rpm[i],
    edges_rpm[i+1]), rpm. The mean squares add up: total^2 = sum rms^2 + rest^2 up to the
    cross terms of the shares within the bin."""
    if speed.values.shape != vk.time.shape:
        raise ValueError(f"speed channel '{speed.name}' has {speed.values.size} samples, the filtered signal "
                         f"{vk.time.size}: both must come from the same run")
    if speed.unit != "rad/s":
        raise ValueError(f"speed channel '{speed.name}' has unit '{speed.unit}'; a reference speed is in rad/s")
    edges = np.asarray(edges_rpm, dtype=float)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError("speed bin edges (rpm) must be at least two increasing values")
    rpm = np.abs(np.asarray(speed.values, dtype=float)) * RPM
    which = np.digitize(rpm, edges) - 1
    inside = (which >= 0) & (which < edges.size - 1)
    m = edges.size - 1
    counts = np.bincount(which[inside], minlength=m).astype(float)
    total = vk.waveform.sum(axis=0) + vk.rest

    def rms(values: np.ndarray) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.sqrt(np.bincount(which[inside], weights=values[inside] ** 2, minlength=m) / counts)

    return ShareRMS(0.5 * (edges[1:] + edges[:-1]), edges, vk.names, np.array([rms(w) for w in vk.waveform]),
                    rms(vk.rest), rms(total), counts.astype(int), _reference_name(speed), vk.unit)
