"""Tests of modelkit.post.orders: computed order tracking and the Vold-Kalman filter.

Every expected value comes from the construction of the synthetic signals below, not from the
code under test:

* run-up: motor speed n(t) = 600 + 850 t rpm (600 -> 4000 rpm in 4 s), sampled at 8192 Hz; its
  angle is theta(t) = 2 pi / 60 (600 t + 425 t^2) rad (the integral of n). Order 25 with the peak
  amplitude A25(n) = 0.5 + (n - 600) / 3400 (linear in speed), order 6 with
  A6(n) = 0.3 + exp(-((n - 2200) / 300)^2 / 2) (a resonance bump at 2200 rpm), plus white
  Gaussian noise (seeded);
* crossing orders: order 6 of the motor speed above, order 40 of a wheel speed
  150 + 75 t rpm and a fixed line at 250 Hz (order 1 of a constant speed 2 pi 250 rad/s); the
  motor and wheel orders cross at t = 8 / 7 s (6 n_motor = 40 n_wheel), the fixed line is crossed
  by both;
* the -3 dB bandwidth: a constant tone B / 2 off the tracked frequency is passed at 1 / sqrt 2 by
  a filter of -3 dB bandwidth B (its definition);
* the named orders of a loadcase: /operating channels written like the result writer does
  (mesh_1 = 25 motor_speed / 2 pi, mesh_2 = 56 output_speed / 2 pi, docs/kit-format.md).
"""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from modelkit.post.orders import (
    Order,
    average_over_speed,
    harmonic_orders,
    load_orders,
    order_cuts,
    order_map,
    orders_from_result,
    resample_to_angle,
    select_orders,
    share_rms,
    vkf_weight,
    vold_kalman,
)
from modelkit.post.signal import Signal

FS = 8192.0  # Hz
T = 4.0  # s
N0, N1 = 600.0, 4000.0  # rpm
TWO_PI_60 = 2.0 * np.pi / 60.0  # rad/s per rpm


def a25(n: np.ndarray) -> np.ndarray:
    return 0.5 + (n - N0) / (N1 - N0)


def a6(n: np.ndarray) -> np.ndarray:
    return 0.3 + np.exp(-0.5 * ((n - 2200.0) / 300.0) ** 2)


def runup(noise_std: float, seed: int = 1) -> tuple[Signal, Signal, np.ndarray]:
    """(acceleration signal, motor speed signal rad/s, the added noise) of the run-up."""
    t = np.arange(int(T * FS)) / FS
    n = N0 + (N1 - N0) * t / T
    theta = TWO_PI_60 * (N0 * t + (N1 - N0) * t ** 2 / (2.0 * T))
    noise = noise_std * np.random.default_rng(seed).standard_normal(t.size)
    y = a25(n) * np.cos(25.0 * theta + 0.4) + a6(n) * np.cos(6.0 * theta + 1.1) + noise
    return Signal(t, y, "m/s^2", "sensors/housing/acceleration:z"), \
        Signal(t, n * TWO_PI_60, "rad/s", "operating/motor_speed"), noise


MOTOR_25 = Order("mesh_1", 25.0, "motor_speed")
MOTOR_6 = Order("el6", 6.0, "motor_speed")


def inner_speeds(speed_rpm: np.ndarray) -> np.ndarray:
    """Away from the ends: the middle 90 % of the speed range."""
    margin = 0.05 * (N1 - N0)
    return (speed_rpm > N0 + margin) & (speed_rpm < N1 - margin)


# --------------------------------------------------------------------------------------------------
# computed order tracking


def test_order_tracking_recovers_both_amplitudes_over_speed():
    y, speed, _ = runup(noise_std=0.02)
    a = resample_to_angle(y, speed, max_order=40.0)
    assert a.samples_per_revolution == 103  # ceil(2.56 x 40)
    # 153 revolutions in 4 s: (600 + 4000) / 2 rpm x 4 s / 60
    assert a.values.size / a.samples_per_revolution == pytest.approx(153.33, abs=0.05)
    cut25, cut6 = order_cuts(a, [MOTOR_25, MOTOR_6], revolutions=8.0)
    inner = inner_speeds(cut25.speed_rpm)
    assert inner.sum() > 50
    assert np.max(np.abs(cut25.amplitude[inner] / a25(cut25.speed_rpm[inner]) - 1.0)) < 0.02
    assert np.max(np.abs(cut6.amplitude[inner] / a6(cut6.speed_rpm[inner]) - 1.0)) < 0.02
    # the bump: largest order-6 amplitude at 2200 rpm, peak 1.3
    assert cut6.speed_rpm[np.argmax(cut6.amplitude)] == pytest.approx(2200.0, abs=40.0)
    assert cut6.convention == "peak" and cut6.unit == "m/s^2"
    rms = order_cuts(a, [MOTOR_25], revolutions=8.0, convention="rms")[0]
    np.testing.assert_allclose(rms.amplitude, cut25.amplitude / np.sqrt(2.0))
    # in 200 rpm bins: the power average of A25 at the speeds of the blocks in each bin
    edges = np.arange(1000.0, 3801.0, 200.0)
    centre, binned = average_over_speed(cut25.speed_rpm, cut25.amplitude, edges)
    np.testing.assert_allclose(centre, edges[:-1] + 100.0)
    which = np.digitize(cut25.speed_rpm, edges) - 1
    expected = [np.sqrt(np.mean(a25(cut25.speed_rpm[which == i]) ** 2)) for i in range(edges.size - 1)]
    np.testing.assert_allclose(binned, expected, rtol=0.02)
    _, empty = average_over_speed(cut25.speed_rpm, cut25.amplitude, [0.0, 500.0, 1000.0])
    assert np.isnan(empty[0]) and np.isfinite(empty[1])


def test_order_cut_reads_an_order_between_two_bins_at_its_full_amplitude():
    # order 12.0625 (e.g. a motor's electrical order under slip) lies half way between the bins 12
    # and 12.125 of 8-revolution blocks; a Hann window reads a sinusoid half a bin off at
    # sin(pi / 2) / (pi / 2) / (1 - 1 / 4) = 0.849 of its amplitude (scalloping loss 1.42 dB, Harris
    # 1978, Table 1), so only an evaluation at the exact order reads the full amplitude
    y, speed, _ = runup(noise_std=0.02)
    t = y.time
    theta = TWO_PI_60 * (N0 * t + (N1 - N0) * t ** 2 / (2.0 * T))
    amplitude, order = 0.8, 12.0625
    between = Signal(t, y.values + amplitude * np.cos(order * theta + 0.7), y.unit, y.name)
    a = resample_to_angle(between, speed, max_order=40.0)
    cut = order_cuts(a, [Order("el", order, "motor_speed")], revolutions=8.0)[0]
    inner = inner_speeds(cut.speed_rpm)
    np.testing.assert_allclose(cut.amplitude[inner], amplitude, rtol=0.02)
    m = order_map(a, revolutions=8.0)
    for k in (12.0, 12.125):  # the neighbouring bins of the map read the scalloped amplitude
        np.testing.assert_allclose(m.amplitude[inner, np.argmin(np.abs(m.orders - k))],
                                   amplitude * np.sinc(0.5) / 0.75, rtol=0.02)


def test_order_map_holds_the_orders_on_their_bins():
    y, speed, _ = runup(noise_std=0.02)
    a = resample_to_angle(y, speed, max_order=40.0)
    m = order_map(a, revolutions=8.0)
    assert m.orders[1] == pytest.approx(1.0 / 8.0)  # order resolution 1 / revolutions
    assert m.orders[-1] <= 40.0
    assert m.amplitude.shape == (m.speed_rpm.size, m.orders.size)
    inner = inner_speeds(m.speed_rpm)
    i25, i6 = np.argmin(np.abs(m.orders - 25.0)), np.argmin(np.abs(m.orders - 6.0))
    np.testing.assert_allclose(m.amplitude[inner, i25], a25(m.speed_rpm[inner]), rtol=0.02)
    np.testing.assert_allclose(m.amplitude[inner, i6], a6(m.speed_rpm[inner]), rtol=0.02)
    # away from the two orders (and their Hann main lobes of +-2 bins) only the noise is left
    others = np.ones(m.orders.size, bool)
    others[[i - d for i in (i25, i6) for d in range(-2, 3)]] = False
    assert np.max(m.amplitude[inner][:, others]) < 0.05
    _, binned = average_over_speed(m.speed_rpm, m.amplitude, [1000.0, 2000.0, 3000.0])
    assert binned.shape == (2, m.orders.size)


def test_anti_alias_filter_keeps_a_high_order_from_folding_onto_order_25():
    # N = 103 samples per revolution: order 78 would fold onto 103 - 78 = 25 without the filter
    y, speed, _ = runup(noise_std=0.0)
    t = y.time
    theta = TWO_PI_60 * (N0 * t + (N1 - N0) * t ** 2 / (2.0 * T))
    # order 78 stays below the Nyquist frequency 4096 Hz up to 3150 rpm; beyond it is left out
    n = N0 + (N1 - N0) * t / T
    high = np.where(n < 3000.0, 1.0, 0.0) * np.cos(78.0 * theta)
    folded = Signal(t, y.values + high, y.unit, y.name)
    cut = order_cuts(resample_to_angle(folded, speed, max_order=40.0), [MOTOR_25], revolutions=8.0)[0]
    inner = inner_speeds(cut.speed_rpm) & (cut.speed_rpm < 2900.0)
    assert np.max(np.abs(cut.amplitude[inner] / a25(cut.speed_rpm[inner]) - 1.0)) < 0.01


# --------------------------------------------------------------------------------------------------
# Vold-Kalman filter


def test_vold_kalman_recovers_both_envelopes_and_leaves_the_noise():
    y, speed, noise = runup(noise_std=0.05)
    vk = vold_kalman(y, [MOTOR_25, MOTOR_6], {"motor_speed": speed}, bandwidth_hz=5.0)
    n = speed.values / TWO_PI_60
    inner = (y.time > 0.05 * T) & (y.time < 0.95 * T)
    assert np.max(np.abs(vk.amplitude[0][inner] / a25(n[inner]) - 1.0)) < 0.02
    assert np.max(np.abs(vk.amplitude[1][inner] / a6(n[inner]) - 1.0)) < 0.02
    # the waveforms are the orders themselves (peak amplitude x cos of the order's phase)
    theta = TWO_PI_60 * (N0 * y.time + (N1 - N0) * y.time ** 2 / (2.0 * T))
    exact = a25(n) * np.cos(25.0 * theta + 0.4)
    assert np.sqrt(np.mean((vk.waveform[0][inner] - exact[inner]) ** 2)) < 0.01 * np.sqrt(np.mean(exact ** 2))
    np.testing.assert_allclose(vk.frequency[0], 25.0 * n / 60.0)
    # rest of the signal = the added noise
    assert np.mean(vk.rest ** 2) == pytest.approx(np.mean(noise ** 2), rel=0.05)
    np.testing.assert_allclose(vk.rest + vk.waveform.sum(axis=0), y.values)


def test_multi_order_filter_separates_crossing_orders():
    t = np.arange(int(T * FS)) / FS
    n_motor, n_wheel, f_line = 600.0 + 850.0 * t, 150.0 + 75.0 * t, 250.0
    th_motor = TWO_PI_60 * (600.0 * t + 425.0 * t ** 2)
    th_wheel = TWO_PI_60 * (150.0 * t + 37.5 * t ** 2)
    truth = [1.0 + 0.5 * t / T, 0.8 - 0.3 * t / T, np.full(t.size, 0.5)]
    noise = 0.05 * np.random.default_rng(2).standard_normal(t.size)
    y = truth[0] * np.cos(6.0 * th_motor + 0.2) + truth[1] * np.cos(40.0 * th_wheel + 2.0) \
        + truth[2] * np.cos(2.0 * np.pi * f_line * t + 1.0) + noise
    signal = Signal(t, y, "m/s^2", "acc")
    speeds = {"motor_speed": Signal(t, n_motor * TWO_PI_60, "rad/s", "operating/motor_speed"),
              "wheel_speed": Signal(t, n_wheel * TWO_PI_60, "rad/s", "operating/wheel_speed"),
              "line": Signal(t, np.full(t.size, 2.0 * np.pi * f_line), "rad/s", "line")}
    orders = [Order("motor6", 6.0, "motor_speed"), Order("wheel40", 40.0, "wheel_speed"), Order("line", 1.0, "line")]
    bandwidth = 5.0  # Hz
    vk = vold_kalman(signal, orders, speeds, bandwidth)
    # the three crossings: 6 n_motor = 40 n_wheel at t = 8/7 s; 6 n_motor / 60 = 250 Hz at 2500 rpm
    # (t = 2.235 s); 40 n_wheel / 60 = 250 Hz at 375 rpm (t = 3 s)
    df = np.abs(vk.frequency[:, None, :] - vk.frequency[None, :, :]) + np.eye(3)[:, :, None] * 1e9
    assert np.min(df[0, 1, :]) < 0.05 and t[np.argmin(df[0, 1, :])] == pytest.approx(8.0 / 7.0, abs=1e-3)
    inner = (t > 0.05 * T) & (t < 0.95 * T)
    near = np.min(df.reshape(9, -1), axis=0) < bandwidth  # stated window: within one bandwidth of a crossing
    assert 0.02 < near.mean() < 0.2
    for k in range(3):
        assert np.max(np.abs(vk.amplitude[k][inner & ~near] / truth[k][inner & ~near] - 1.0)) < 0.02, orders[k].name
        # separated right through the crossings too, within 5 %
        assert np.max(np.abs(vk.amplitude[k][inner] / truth[k][inner] - 1.0)) < 0.05, orders[k].name
    assert np.mean(vk.rest ** 2) == pytest.approx(np.mean(noise ** 2), rel=0.05)
    # one order at a time counts the crossing order twice: the motor order alone is off by far more
    alone = vold_kalman(signal, orders[:1], speeds, bandwidth)
    assert np.max(np.abs(alone.amplitude[0][inner] / truth[0][inner] - 1.0)) > 0.2


def test_bandwidth_is_the_minus_3_db_width():
    t = np.arange(int(2.0 * FS)) / FS
    bandwidth, f0 = 8.0, 300.0  # Hz
    tone = Signal(t, np.cos(2.0 * np.pi * (f0 + bandwidth / 2.0) * t), "1", "tone")
    track = {"fixed": Signal(t, np.full(t.size, 2.0 * np.pi * f0), "rad/s", "fixed")}
    vk = vold_kalman(tone, [Order("f0", 1.0, "fixed")], track, bandwidth)
    inner = (t > 0.25) & (t < 1.75)
    np.testing.assert_allclose(vk.amplitude[0][inner], 1.0 / np.sqrt(2.0), rtol=0.01)
    on = Signal(t, np.cos(2.0 * np.pi * f0 * t), "1", "tone")
    np.testing.assert_allclose(vold_kalman(on, [Order("f0", 1.0, "fixed")], track, bandwidth).amplitude[0][inner],
                               1.0, rtol=1e-3)
    # a narrow band (r^2 = 3e14, where the normal equations lose the data term to rounding): a
    # linear envelope has no second difference, so it passes unchanged
    ramp = Signal(t, (1.0 + 0.5 * t) * np.cos(2.0 * np.pi * f0 * t), "1", "ramp")
    narrow = vold_kalman(ramp, [Order("f0", 1.0, "fixed")], track, 0.5)
    assert narrow.weight[0] ** 2 > 1e14
    np.testing.assert_allclose(narrow.amplitude[0][inner], 1.0 + 0.5 * t[inner], rtol=1e-3)
    # small angles: r ~ sqrt(sqrt 2 - 1) / (pi B / fs)^2
    assert vkf_weight(bandwidth, FS) == pytest.approx(np.sqrt(np.sqrt(2.0) - 1.0) / (np.pi * bandwidth / FS) ** 2,
                                                      rel=1e-5)


def test_share_rms_per_speed_bin():
    y, speed, noise = runup(noise_std=0.05)
    vk = vold_kalman(y, [MOTOR_25, MOTOR_6], {"motor_speed": speed}, bandwidth_hz=5.0)
    edges = np.arange(800.0, 3801.0, 200.0)
    shares = share_rms(vk, speed, edges)
    assert shares.names == ("mesh_1", "el6") and shares.rms.shape == (2, edges.size - 1)
    # a sinusoid of peak amplitude A has the RMS A / sqrt 2; A25 is linear in speed, so the mean
    # square over a bin is that of the mean amplitude plus (bin width)^2 / 12 x slope^2
    centre = 0.5 * (edges[1:] + edges[:-1])
    slope = 1.0 / (N1 - N0)
    expected = np.sqrt((a25(centre) ** 2 + (200.0 * slope) ** 2 / 12.0) / 2.0)
    np.testing.assert_allclose(shares.rms[0], expected, rtol=0.01)
    np.testing.assert_allclose(shares.rest, 0.05, rtol=0.1)  # noise std 0.05 in every bin
    n = speed.values / TWO_PI_60
    in_bin = (n >= edges[3]) & (n < edges[4])
    assert shares.total[3] == pytest.approx(np.sqrt(np.mean(y.values[in_bin] ** 2)))
    assert shares.samples[3] == in_bin.sum()
    assert shares.reference == "motor_speed"


# --------------------------------------------------------------------------------------------------
# named orders


def write_operating(path, kinematic: bool) -> None:
    """A result file with the /operating channels of the bench run-up loadcase, written as the
    result writer does (dataset per channel with unit, frame and description attributes; order
    channels with `order` and `order_of`)."""
    t = np.arange(2048) / 1024.0
    motor = 2.0 * np.pi * (1.0 + 60.0 * t)  # rad/s, a run-up from 60 rpm
    output = motor / 6.038 if kinematic else motor / 6.038 * (1.0 + 1e-4 * np.sin(2 * np.pi * 11.0 * t))
    channels = {"time": (t, "s"), "operating/motor_speed": (motor, "rad/s"),
                "operating/output_speed": (output, "rad/s"),
                "operating/mesh_1": (25.0 * motor / (2.0 * np.pi), "Hz"),
                "operating/mesh_2": (56.0 * output / (2.0 * np.pi), "Hz"),
                "operating/train_speed": (0.1 * output, "m/s")}
    with h5py.File(path, "w") as f:
        f.attrs["status"] = "complete"
        for name, (data, unit) in channels.items():
            ds = f.create_dataset(name, data=data)
            ds.attrs["unit"] = unit
            ds.attrs["frame"] = ""
            ds.attrs["description"] = "test"
        for name, order, source in (("mesh_1", 25.0, "motor_speed"), ("mesh_2", 56.0, "output_speed")):
            f[f"operating/{name}"].attrs["order"] = order
            f[f"operating/{name}"].attrs["order_of"] = source


@pytest.mark.parametrize("kinematic", [False, True])
def test_orders_from_result_reads_the_declared_orders(tmp_path, kinematic):
    path = tmp_path / "run.h5"
    write_operating(path, kinematic)
    orders = orders_from_result(path)
    assert orders == {"mesh_1": Order("mesh_1", 25.0, "motor_speed"), "mesh_2": Order("mesh_2", 56.0, "output_speed")}
    chosen, speeds = load_orders(path, ["mesh_2", "el6"], extra=harmonic_orders("motor_speed", 4.0, (6,), "el"))
    assert chosen == [Order("mesh_2", 56.0, "output_speed"), Order("el6", 24.0, "motor_speed")]
    assert sorted(speeds) == ["motor_speed", "output_speed"] and speeds["motor_speed"].unit == "rad/s"


def test_harmonic_orders():
    orders = harmonic_orders("motor_speed", 3.0, (6, 12), "el")
    assert orders == {"el6": Order("el6", 18.0, "motor_speed"), "el12": Order("el12", 36.0, "motor_speed")}
    assert orders["el6"].frequency(np.array([2.0 * np.pi * 50.0])) == pytest.approx([900.0])  # 18 x 50 Hz


# --------------------------------------------------------------------------------------------------
# bad input


def test_bad_input(tmp_path):
    y, speed, _ = runup(noise_std=0.0)
    short = Signal(speed.time[:-10], speed.values[:-10], "rad/s", "operating/motor_speed")
    with pytest.raises(ValueError, match="'operating/motor_speed' has 32758 samples, the signal .* 32768"):
        resample_to_angle(y, short, max_order=40.0)
    with pytest.raises(ValueError, match="32758 samples"):
        vold_kalman(y, [MOTOR_25], {"motor_speed": short}, 5.0)
    with pytest.raises(ValueError, match="unit 'rpm'; a reference speed is in rad/s"):
        vold_kalman(y, [MOTOR_25], {"motor_speed": Signal(y.time, speed.values * 9.55, "rpm", "rpm")}, 5.0)
    with pytest.raises(ValueError, match=r"bandwidth must lie between 0 and half the sample rate 4096 Hz \(got 0.0"):
        vold_kalman(y, [MOTOR_25], {"motor_speed": speed}, 0.0)
    with pytest.raises(ValueError, match="order 'mesh_1' needs the speed channel 'motor_speed'"):
        vold_kalman(y, [MOTOR_25], {"output_speed": speed}, 5.0)
    with pytest.raises(ValueError, match="2 bandwidths for 1 orders"):
        vold_kalman(y, [MOTOR_25], {"motor_speed": speed}, [5.0, 6.0])
    path = tmp_path / "run.h5"
    write_operating(path, kinematic=False)
    with pytest.raises(ValueError, match="unknown order 'mesh1' \\(did you mean 'mesh_1'\\?\\)"):
        load_orders(path, ["mesh1"])
    with pytest.raises(ValueError, match="unknown order 'gear'"):
        select_orders(orders_from_result(path), ["gear"])
    a = resample_to_angle(y, speed, max_order=40.0)
    with pytest.raises(ValueError, match="order 'wheel' is an order of 'output_speed'"):
        order_cuts(a, [Order("wheel", 3.0, "output_speed")])
    with pytest.raises(ValueError, match="outside the alias-free band"):
        order_cuts(a, [Order("high", 50.0, "motor_speed")])
    with pytest.raises(ValueError, match="reverses or stops"):
        resample_to_angle(y, Signal(y.time, np.cos(2 * np.pi * y.time) * 300.0, "rad/s", "osc"), 40.0, min_speed=1.0)
    with pytest.raises(ValueError, match="amplitude convention must be 'peak' or 'rms'"):
        order_map(a, convention="dB")
