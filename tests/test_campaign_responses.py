"""Order responses of a campaign (order_rms, order_max, resonance_speed) on a result file with a
known order: a run-up whose 25th order has a resonance bump of known height at a known speed, on
top of a fixed 50 Hz line (below the order's lowest frequency, 125 Hz) and white noise."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import pytest

from modelkit.campaign.responses import extract
from modelkit.kit.documents import ResponseDoc

RATE_HZ, DURATION_S = 4096.0, 4.0
ORDER = 25.0
PEAK_RPM, WIDTH_RPM, A0, A1 = 1500.0, 150.0, 0.2, 1.0  # m/s^2
LINE_HZ, LINE, NOISE = 50.0, 0.5, 0.1  # the fixed line's frequency and peak amplitude, the noise's std (m/s^2)


def _speed_rad_s(t: np.ndarray) -> np.ndarray:
    return 2 * np.pi * (300.0 + 600.0 * t) / 60.0  # a run-up from 300 to 2700 rpm in 4 s


def _amplitude(rpm: np.ndarray) -> np.ndarray:
    return A0 + A1 * np.exp(-0.5 * ((rpm - PEAK_RPM) / WIDTH_RPM) ** 2)


def _result(path: Path) -> Path:
    t = np.arange(0.0, DURATION_S, 1.0 / RATE_HZ)
    omega = _speed_rad_s(t)
    angle = 2 * np.pi * (300.0 * t + 300.0 * t**2) / 60.0  # integral of omega dt
    accel = np.zeros((t.size, 3))
    order = _amplitude(omega * 60 / (2 * np.pi)) * np.cos(ORDER * angle)
    noise = NOISE * np.random.default_rng(3).standard_normal(t.size)
    accel[:, 2] = order + LINE * np.cos(2 * np.pi * LINE_HZ * t) + noise
    with h5py.File(path, "w") as f:
        f["time"] = t
        for name, data, unit in (("operating/motor_speed", omega, "rad/s"), ("operating/mesh_1", ORDER * omega / (2 * np.pi), "Hz"),
                                 ("sensors/housing/acceleration", accel, "m/s^2")):
            f[name] = data
            f[name].attrs["unit"], f[name].attrs["frame"] = unit, "global"
        f["operating/mesh_1"].attrs["order"], f["operating/mesh_1"].attrs["order_of"] = ORDER, "motor_speed"
    return path


def test_order_responses_give_the_known_amplitude_and_resonance_speed(tmp_path: Path) -> None:
    result = _result(tmp_path / "r.h5")
    spec = dict(channel="sensors/housing/acceleration:z", order="mesh_1", bandwidth="10 Hz")
    values = extract(str(result), {
        "rms": ResponseDoc(measure="order_rms", unit="m/s^2", **spec),
        "largest": ResponseDoc(measure="order_max", unit="m/s^2", **spec),
        "speed": ResponseDoc(measure="resonance_speed", unit="rpm", **spec),
        "overall": ResponseDoc(channel="sensors/housing/acceleration:z", measure="rms", unit="m/s^2"),
    })
    # the RMS of a cosine of slowly varying amplitude A(t) is sqrt(mean(A^2) / 2): the order's alone,
    # without the line and the noise (the 10 Hz filter follows the order from 125 Hz up)
    t = np.arange(0.0, DURATION_S, 1.0 / RATE_HZ)
    expected_rms = np.sqrt(np.mean(_amplitude(_speed_rad_s(t) * 60 / (2 * np.pi)) ** 2) / 2)
    assert values["rms"] == pytest.approx(expected_rms, rel=0.02)
    # uncorrelated parts add in mean square: the order's, the line's A^2 / 2 and the noise's std^2
    assert values["overall"] == pytest.approx(np.sqrt(expected_rms**2 + LINE**2 / 2 + NOISE**2), rel=0.01)
    # the largest RMS of the order: (A0 + A1) / sqrt(2), at 1500 rpm
    assert values["largest"] == pytest.approx((A0 + A1) / np.sqrt(2), rel=0.02)
    assert values["speed"] == pytest.approx(PEAK_RPM, abs=15.0)
