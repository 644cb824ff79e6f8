"""Physics checks of the time-domain core: closed forms against generalised-alpha and BDF.

Every system is written as `modelkit.mbs.system` data in SI units (tests/dynamics_helpers.py) and
run through `assemble` + `integrator`, the path of `modelkit run`. Each test names its closed
form. Gravity is off unless the test needs it.

Spinning bodies get their initial angular velocity from `Body.angular_velocity` (global frame,
like `Body.velocity` for the centre of mass).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import least_squares

from modelkit.mbs.system import SolverSettings, System

from dynamics_helpers import (
    body,
    bushing,
    chung_hulbert_amplification,
    diag,
    drive,
    element,
    gen_alpha_sdof,
    harmonic_fit,
    load,
    marker,
    quat_to_matrix,
    rot_x,
    run,
    series_damper,
    settings,
    spring_damper,
    system,
    viscoelastic,
)

G = 9.81


def _peaks(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Local maxima of a sampled signal, refined by a parabola through the three samples."""
    i = np.nonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]))[0] + 1
    ym, y0, yp = y[i - 1], y[i], y[i + 1]
    p = 0.5 * (ym - yp) / (ym - 2 * y0 + yp)
    dt = t[1] - t[0]
    return t[i] + p * dt, y0 - 0.25 * (ym - yp) * p


def _step_factors(*samples: np.ndarray) -> np.ndarray:
    """Per-step factors of the modes of sampled signals from a linear one-step scheme with three
    state variables (Prony's method): by Cayley-Hamilton every state component obeys
    y_{n+3} = p1 y_{n+2} + p2 y_{n+1} + p3 y_n, fitted by least squares over all the signals;
    the factors are the roots of lambda^3 - p1 lambda^2 - p2 lambda - p3."""
    rows = np.concatenate([np.column_stack([y[2:-1], y[1:-2], y[:-3]]) for y in samples])
    rhs = np.concatenate([y[3:] for y in samples])
    p, *_ = np.linalg.lstsq(rows, rhs, rcond=None)
    return np.roots([1.0, -p[0], -p[1], -p[2]])


# ---------------------------------------------------------------------------------------------
# 1. Single-mass oscillator
# ---------------------------------------------------------------------------------------------

M1, FN1 = 1.0, 10.0  # kg, Hz (undamped)
K1 = (2 * math.pi * FN1) ** 2 * M1  # N/m


def test_single_mass_free_decay_frequency_and_log_decrement(record_property) -> None:
    """m x'' + c x' + k x = 0 released from x0 at rest (spring_damper to the ground).

    Closed form: f_d = sqrt(k/m) / (2 pi) sqrt(1 - zeta^2), zeta = c / (2 sqrt(k m)); successive
    maxima are one damped period apart with ratio exp(delta), delta = 2 pi zeta / sqrt(1 - zeta^2)
    (log decrement), so zeta = delta / sqrt(4 pi^2 + delta^2).

    Generalised-alpha at h = 1e-4 s, rho_inf = 0.9 (omega h = 6.3e-3): its own frequency and
    damping for this oscillator (amplification-matrix eigenvalues, dynamics_helpers.gen_alpha_sdof)
    differ from the exact ones by < 1e-4 relative, far below the 0.5 % tolerance; asserted below.
    """
    zeta = 0.02
    c = 2 * zeta * math.sqrt(K1 * M1)
    length, x0, h = 1.0, 0.01, 1e-4
    # the spring hangs from the ground marker along -z; released 10 mm longer than its free length
    sys = system([body("mass", M1, position=(0, 0, -length - x0))],
                 [marker("ground.top", "ground"), marker("mass.top", "mass")],
                 [spring_damper("spring", "ground.top", "mass.top", K1, c, free_length=length)],
                 solver=settings(t_end=1.0, step=h, output_rate=1.0 / h, rho_inf=0.9))
    res = run(sys)
    x = -(res.pos[:, 0, 2] + length)  # elongation, m
    assert x[0] == pytest.approx(x0, rel=1e-12)

    tp, xp = _peaks(res.t, x)
    assert len(tp) >= 8
    n = len(tp) - 1
    f_measured = n / (tp[-1] - tp[0])
    delta = math.log(xp[0] / xp[-1]) / n
    zeta_measured = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)

    omega_n = math.sqrt(K1 / M1)
    f_exact = omega_n / (2 * math.pi) * math.sqrt(1 - zeta ** 2)
    # the integrator's own error for this oscillator is negligible against the tolerance
    omega_num, zeta_num = gen_alpha_sdof(omega_n, zeta, res.integ.h, 0.9)
    assert abs(omega_num / omega_n - 1) < 1e-4 and abs(zeta_num / zeta - 1) < 1e-4

    record_property("frequency_error", f_measured / f_exact - 1)
    record_property("zeta_error", zeta_measured / zeta - 1)
    assert f_measured == pytest.approx(f_exact, rel=5e-3)
    assert zeta_measured == pytest.approx(zeta, rel=5e-3)


@pytest.mark.parametrize("omega_h", [1.0, 10.0, 100.0])
def test_single_mass_numerical_damping_per_step_is_the_chung_hulbert_spectral_radius(omega_h: float,
                                                                                    record_property) -> None:
    """Undamped mass on a bushing to the ground, released from x0 at rest, 12 steps of
    omega h = 1, 10 and 100 at rho_inf = 0.5.

    For a linear problem generalised-alpha is a linear one-step map of (x, v, a): the samples are
    sums of its modes, each multiplied per step by an eigenvalue of the amplification matrix,
    and the largest modulus (the spectral radius) is the amplitude ratio per step of the least
    damped mode. Measured from x and h v by Prony's method (_step_factors); reference: the
    spectral radius of the amplification matrix of Chung & Hulbert (1993)
    (dynamics_helpers.chung_hulbert_amplification), 0.9893, 0.6825 and 0.5372 here, which tends
    to rho_inf as omega h -> infinity (their design condition, checked at omega h = 1e6), and the
    moduli of the other two eigenvalues. Without numerical damping (rho_inf = 1) the spectral
    radius is 1 at every omega h. Tolerance 1e-6; the fit recovers them to 1e-9 at Newton rtol 1e-10.
    """
    rho_inf, x0 = 0.5, 0.01
    omega = math.sqrt(K1 / M1)
    h = omega_h / omega
    sys = system([body("mass", M1, position=(0, 0, x0))],
                 [marker("ground.seat", "ground"), marker("mass.seat", "mass")],
                 [bushing("mount", "ground.seat", "mass.seat", (K1,) * 3 + (50.0,) * 3)],
                 solver=settings(t_end=12 * h, step=h, output_rate=1.0 / h, rho_inf=rho_inf, rtol=1e-10))
    res = run(sys)
    assert res.integ.h == pytest.approx(h, rel=1e-12) and len(res.t) == 13
    measured = np.sort(np.abs(_step_factors(res.pos[:, 0, 2], h * res.u[:, 2])))

    exact = np.sort(np.abs(np.linalg.eigvals(chung_hulbert_amplification(omega_h, rho_inf))))
    assert np.max(np.abs(np.linalg.eigvals(chung_hulbert_amplification(1e6, rho_inf)))) == pytest.approx(
        rho_inf, abs=1e-3)
    record_property("spectral_radius_error", measured[-1] - exact[-1])
    assert measured[-1] == pytest.approx(exact[-1], abs=1e-6)
    np.testing.assert_allclose(measured, exact, rtol=0, atol=1e-6)  # the other modes' factors too


def test_single_mass_harmonic_steady_state_amplitude_and_phase(record_property) -> None:
    """Mass on a 6-DOF bushing to the ground, harmonic force F sin(w t) along z.

    Closed form: X = F / (k - m w^2 + i c w), |X| = F / sqrt((k - m w^2)^2 + (c w)^2), phase lag
    atan2(c w, k - m w^2). zeta = 0.1 so that the start transient (decay rate zeta w_n = 6.3 /s)
    is below 1e-5 of itself after 2 s; fitted over the last 0.5 s (4 periods at 8 Hz).
    Generalised-alpha at h = 1e-4 s (w h = 5e-3): its amplitude error is O((w h)^2) ~ 1e-5.
    """
    zeta, force, f = 0.1, 10.0, 8.0
    c = 2 * zeta * math.sqrt(K1 * M1)
    w = 2 * math.pi * f
    sys = system([body("mass", M1)],
                 [marker("ground.seat", "ground"), marker("mass.seat", "mass")],
                 [bushing("mount", "ground.seat", "mass.seat", (K1,) * 3 + (50.0,) * 3, (c,) * 3 + (0.1,) * 3)],
                 [load("shaker", "mass.seat", (0, 0, 1), "harmonic", amplitude=force, frequency=f)],
                 solver=settings(t_end=2.5, step=1e-4, output_rate=2000.0, rho_inf=0.9))
    res = run(sys)
    window = res.t >= 2.0
    x_hat = harmonic_fit(res.t[window], res.pos[window, 0, 2], w)
    # F sin(wt) = Re(-i F e^{iwt}) -> X = -i F / (k - m w^2 + i c w)
    x_exact = -1j * force / (K1 - M1 * w ** 2 + 1j * c * w)
    record_property("amplitude_error", abs(x_hat) / abs(x_exact) - 1)
    record_property("phase_error_rad", float(np.angle(x_hat / x_exact)))
    assert abs(x_hat) == pytest.approx(force / math.hypot(K1 - M1 * w ** 2, c * w), rel=5e-3)
    assert abs(x_hat) == pytest.approx(abs(x_exact), rel=5e-3)
    assert abs(np.angle(x_hat / x_exact)) < 5e-3  # rad
    # the reported element load on the `to` marker is the bushing force -k x - c x'
    fz = res.force[:, 0, 2]
    vz = res.u[:, 2]
    expected = -K1 * res.pos[:, 0, 2] - c * vz
    assert np.max(np.abs(fz - expected)) < 1e-9 * np.max(np.abs(expected))
    # and the excitation value is the waveform F sin(w t)
    assert np.allclose(res.excitation[:, 0], force * np.sin(w * res.t), rtol=0, atol=1e-9 * force)


# ---------------------------------------------------------------------------------------------
# 2. Quarter car: sprung mass -- suspension -- unsprung mass -- tyre -- ground, vertical
# ---------------------------------------------------------------------------------------------

MS, MU, KS, KT = 250.0, 40.0, 2.0e4, 2.0e5  # kg, kg, N/m, N/m
Z_UNSPRUNG, Z_SPRUNG = 0.3, 0.8  # m, initial heights


def _quarter_car(cs: float, ct: float, tyre_free: float | None = None, susp_free: float | None = None,
                 excitations=(), solver=None):
    """Both springs are point-to-point along z; the markers sit at the centres of mass."""
    return system([body("unsprung", MU, position=(0, 0, Z_UNSPRUNG)), body("sprung", MS, position=(0, 0, Z_SPRUNG))],
                  [marker("road", "ground"), marker("unsprung.c", "unsprung"), marker("sprung.c", "sprung")],
                  [spring_damper("tyre", "road", "unsprung.c", KT, ct, free_length=tyre_free),
                   spring_damper("suspension", "unsprung.c", "sprung.c", KS, cs, free_length=susp_free)],
                  excitations, solver=solver)


def _quarter_car_matrices(cs: float, ct: float):
    """M, C, K of (z_sprung, z_unsprung)."""
    m = np.diag([MS, MU])
    k = np.array([[KS, -KS], [-KS, KS + KT]])
    c = np.array([[cs, -cs], [-cs, cs + ct]])
    return m, c, k


def test_quarter_car_undamped_natural_frequencies(record_property) -> None:
    """Undamped 2x2 problem det(K - w^2 M) = 0 (closed form of the quadratic in w^2):
    w^2 = (b -+ sqrt(b^2 - 4 a d)) / (2 a), a = ms mu, b = ks (ms + mu) + kt ms, d = ks kt.

    Free vibration from rest with both springs pre-deflected (free lengths differ from the
    initial distances, no gravity), so both modes are excited. Peaks of the spectrum give the
    start values; a least-squares fit of the two-mode response (frequencies nonlinear,
    amplitudes linear) over 4 s gives the frequencies. Generalised-alpha h = 2.5e-4 s: the
    period error O((w h)^2 / 12) is 3e-6 for the wheel-hop mode.
    """
    h = 2.5e-4
    sys = _quarter_car(0.0, 0.0, tyre_free=Z_UNSPRUNG + 0.01, susp_free=(Z_SPRUNG - Z_UNSPRUNG) - 0.03,
                       solver=settings(t_end=4.0, step=h, output_rate=1000.0))
    res = run(sys)
    t = res.t
    ys = res.pos[:, 1, 2] - res.pos[:, 1, 2].mean()
    yu = res.pos[:, 0, 2] - res.pos[:, 0, 2].mean()

    # start values from the spectrum (Hann window, zero-padded)
    n_fft = 1 << 18
    freqs = np.fft.rfftfreq(n_fft, t[1] - t[0])
    win = np.hanning(len(t))
    spec = sum(np.abs(np.fft.rfft(y * win, n_fft)) / np.abs(y).max() for y in (ys, yu))
    local = np.nonzero((spec[1:-1] > spec[:-2]) & (spec[1:-1] >= spec[2:]))[0] + 1
    top = local[np.argsort(spec[local])[-2:]]
    guess = np.sort(freqs[top])

    def fit_residual(f: np.ndarray) -> np.ndarray:
        w1, w2 = 2 * math.pi * f
        basis = np.column_stack([np.ones_like(t), np.cos(w1 * t), np.sin(w1 * t), np.cos(w2 * t), np.sin(w2 * t)])
        out = []
        for y in (ys, yu):
            coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
            out.append((y - basis @ coef) / np.abs(y).max())
        return np.concatenate(out)

    fit = least_squares(fit_residual, guess, x_scale=guess, xtol=1e-14, ftol=1e-14)
    f_measured = np.sort(fit.x)

    a = MS * MU
    b = KS * (MS + MU) + KT * MS
    d = KS * KT
    w2 = np.array([(b - math.sqrt(b * b - 4 * a * d)) / (2 * a), (b + math.sqrt(b * b - 4 * a * d)) / (2 * a)])
    f_exact = np.sqrt(w2) / (2 * math.pi)
    # cross-check of the closed form with the generalised eigenvalue problem
    m, _, k = _quarter_car_matrices(0.0, 0.0)
    assert np.allclose(np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real), w2, rtol=1e-12)

    assert np.max(np.abs(fit_residual(fit.x))) < 1e-3  # the two-mode model describes the response
    record_property("frequency_errors", (f_measured / f_exact - 1).tolist())
    np.testing.assert_allclose(f_measured, f_exact, rtol=5e-3)


def test_quarter_car_harmonic_frf(record_property) -> None:
    """Harmonic force F sin(w t) on the unsprung mass; steady state against the complex FRF
    X = (K - w^2 M + i w C)^-1 (0, F) of the 2x2 system.

    The fit window starts when the slowest mode (eigenvalues of the damped system) has decayed
    to 1e-5 of its start value; the window holds whole forcing periods.
    """
    cs, ct, force, f = 1500.0, 100.0, 200.0, 6.0
    w = 2 * math.pi * f
    m, c, k = _quarter_car_matrices(cs, ct)
    a_matrix = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    decay = -np.max(np.linalg.eigvals(a_matrix).real)
    t_start = math.log(1e5) / decay
    t_end = t_start + 6.0 / f
    h = 2.5e-4
    sys = _quarter_car(cs, ct, excitations=[load("shaker", "unsprung.c", (0, 0, 1), "harmonic", amplitude=force,
                                                 frequency=f)],
                       solver=settings(t_end=t_end, step=h, output_rate=1000.0))
    res = run(sys)
    window = res.t >= t_start - 1e-9
    x_sprung = harmonic_fit(res.t[window], res.pos[window, 1, 2], w)
    x_unsprung = harmonic_fit(res.t[window], res.pos[window, 0, 2], w)
    x_exact = np.linalg.solve(k - w ** 2 * m + 1j * w * c, np.array([0.0, -1j * force]))  # F sin = Re(-iF e^{iwt})
    record_property("frf_errors", [abs(x_sprung / x_exact[0] - 1), abs(x_unsprung / x_exact[1] - 1)])
    for fitted, exact in ((x_sprung, x_exact[0]), (x_unsprung, x_exact[1])):
        assert abs(fitted) == pytest.approx(abs(exact), rel=5e-3)
        assert abs(fitted / exact - 1) < 5e-3  # amplitude and phase together


# ---------------------------------------------------------------------------------------------
# 3. Torque-free asymmetric rigid body (BDF)
# ---------------------------------------------------------------------------------------------


def test_torque_free_body_conserves_energy_and_angular_momentum_bdf(record_property) -> None:
    """J = diag(1, 2, 3) kg m^2, no gravity, no element, initial angular velocity
    (2, 0.1, 0.1) rad/s: mainly about the stable axis 1 (smallest inertia) with a perturbation.

    Euler's equations J omega' + omega x J omega = 0 conserve T = omega . J omega / 2 and the
    global angular momentum H = R J omega. BDF at rtol 1e-10, atol 1e-12 over 10 s: relative
    drift of both < 1e-6.
    """
    inertia = np.diag([1.0, 2.0, 3.0])
    omega0 = np.array([2.0, 0.1, 0.1])
    sys = system([body("block", 5.0, inertia=inertia, angular_velocity=omega0)], [marker("block.c", "block")], [],
                 solver=settings(method="bdf", t_end=10.0, output_rate=100.0, rtol=1e-10, atol=1e-12))
    res = run(sys)
    omega = res.u[:, 3:6]  # body frame
    rot = quat_to_matrix(res.quat[:, 0])
    h_global = np.einsum("nij,jk,nk->ni", rot, inertia, omega)
    energy = 0.5 * np.einsum("ni,ij,nj->n", omega, inertia, omega)
    h0, e0 = inertia @ omega0, 0.5 * omega0 @ inertia @ omega0

    record_property("h_drift", np.max(np.linalg.norm(h_global - h0, axis=1)) / np.linalg.norm(h0))
    record_property("energy_drift", np.max(np.abs(energy - e0)) / e0)
    assert np.allclose(omega[0], omega0, rtol=0, atol=1e-14)
    assert np.max(np.linalg.norm(h_global - h0, axis=1)) < 1e-6 * np.linalg.norm(h0)
    assert np.max(np.abs(energy - e0)) < 1e-6 * e0
    # a genuine wobble: omega_2, omega_3 oscillate at w1 sqrt((J1 - J2)(J1 - J3) / (J2 J3)) = 1.15 rad/s
    assert np.ptp(omega[:, 1]) > 0.1 and np.min(omega[:, 0]) > 1.9
    assert np.max(np.abs(res.pos)) < 1e-12  # no force: the COM stays put


# ---------------------------------------------------------------------------------------------
# 4. Heavy symmetric top
# ---------------------------------------------------------------------------------------------


def test_heavy_top_precession_rate(record_property) -> None:
    """Symmetric top (m = 1 kg, J3 = 5e-3, J1 = J2 = 2.5e-3 kg m^2 about the COM, COM l = 0.1 m
    from the tip) on a stiff ball joint to the ground (bushing: 1e6 N/m in translation, nothing
    in rotation), axis tilted 30 deg, released spinning at 3000 rpm about its axis.

    Gyroscopic approximation of the mean precession of a fast top: Omega_p = m g l / (J3 w_s)
    (Goldstein, Classical Mechanics, 3rd ed., 5.7); the neglected terms are of order
    (J1 + m l^2) Omega_p cos(theta) / (J3 w_s) = 0.4 %, the nutation (20 Hz, 5 mrad) averages
    out of the fitted slope. Tolerance 2 %. Generalised-alpha h = 1e-4 s (31 mrad spin per step).
    """
    m, l, j3, j1 = 1.0, 0.1, 5e-3, 2.5e-3
    spin = 3000 * 2 * math.pi / 60  # rad/s
    tilt = math.radians(30.0)
    rotation = rot_x(tilt)
    axis0 = np.array(rotation)[:, 2]
    k, c = 1e6, 400.0
    sys = system([body("top", m, com=(0, 0, l), inertia=diag(j1, j1, j3), rotation=rotation,
                       angular_velocity=spin * axis0)],  # about the axis through tip and COM: COM at rest
                 [marker("pivot", "ground"), marker("top.tip", "top")],
                 [bushing("joint", "pivot", "top.tip", (k, k, k, 0, 0, 0), (c, c, c, 0, 0, 0))],
                 gravity=(0, 0, -G), solver=settings(t_end=2.0, step=1e-4, output_rate=500.0))
    res = run(sys)
    omega3 = res.u[:, 5]
    # gravity and the joint exert no torque about the figure axis: J3 w_3 stays
    assert np.allclose(omega3, spin, rtol=1e-4)
    axis = quat_to_matrix(res.quat[:, 0])[:, :, 2]
    azimuth = np.unwrap(np.arctan2(axis[:, 1], axis[:, 0]))
    rate = np.polyfit(res.t, azimuth, 1)[0]
    omega_p = m * G * l / (j3 * spin)
    record_property("precession_error", rate / omega_p - 1)
    assert rate == pytest.approx(omega_p, rel=2e-2)
    # the axis keeps its tilt (nutation of a few mrad), and the tip stays on the pivot (m g / k = 1e-5 m)
    assert np.max(np.abs(np.arccos(axis[:, 2]) - tilt)) < 0.02
    tip = res.pos[:, 0] - l * axis
    assert np.max(np.linalg.norm(tip, axis=1)) < 1e-4


# ---------------------------------------------------------------------------------------------
# 5. Fast spin about a skew axis: unit quaternion
# ---------------------------------------------------------------------------------------------


def test_fast_skew_spin_keeps_unit_quaternion_gen_alpha(record_property) -> None:
    """A body with products of inertia, turned 40 deg about (1, 1, 0), spinning at 3000 rpm
    about the skew global axis (1, 2, 3) (not a principal axis: it wobbles), free for 10 s
    (generalised-alpha, h = 2e-4 s, 63 mrad per step).

    | |q| - 1 | < 1e-9 at every output. Also H = R J omega = R0 J R0^T omega0 at t = 0 (the
    initial angular velocity is global), and H and the kinetic energy stay constant: the scheme
    is not exactly conservative, its drift is the second-order global error (measured 9e-5 for H
    and 2.7e-5 for the energy at h = 2e-4 s, a quarter of that at h = 1e-4 s, the same with
    rho_inf = 1); bounds 3e-4 and 1e-4.
    """
    inertia = np.array([[0.02, 0.001, -0.0005], [0.001, 0.025, 0.0008], [-0.0005, 0.0008, 0.03]])
    n = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    spin = 3000 * 2 * math.pi / 60
    r0 = _rotation_about(np.array([1.0, 1.0, 0.0]), math.radians(40.0))
    omega0 = spin * n
    sys = system([body("rotor", 3.0, inertia=inertia, rotation=r0, angular_velocity=omega0)],
                 [marker("rotor.c", "rotor")], [], solver=settings(t_end=10.0, step=2e-4, output_rate=200.0))
    res = run(sys)
    norm = np.linalg.norm(res.quat[:, 0], axis=1)
    record_property("quat_norm_error", np.max(np.abs(norm - 1.0)))
    assert np.max(np.abs(norm - 1.0)) < 1e-9
    omega = res.u[:, 3:6]
    rot = quat_to_matrix(res.quat[:, 0])
    h_global = np.einsum("nij,jk,nk->ni", rot, inertia, omega)
    energy = 0.5 * np.einsum("ni,ij,nj->n", omega, inertia, omega)
    h0 = r0 @ inertia @ r0.T @ omega0
    record_property("h_drift", np.max(np.linalg.norm(h_global - h0, axis=1)) / np.linalg.norm(h0))
    record_property("energy_drift", np.max(np.abs(energy - energy[0])) / energy[0])
    assert np.allclose(rot[0], r0, atol=1e-14)
    assert np.allclose(rot[0] @ omega[0], omega0, rtol=1e-13)
    assert np.max(np.linalg.norm(h_global - h0, axis=1)) < 3e-4 * np.linalg.norm(h0)
    assert np.max(np.abs(energy - energy[0])) < 1e-4 * energy[0]
    # it wobbles: the angular velocity leaves the initial axis in space
    assert np.max(np.linalg.norm(np.einsum("nij,nj->ni", rot, omega) - omega0, axis=1)) > 0.01 * spin


def _rotation_about(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues rotation matrix."""
    e = axis / np.linalg.norm(axis)
    k = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


# ---------------------------------------------------------------------------------------------
# Initial velocities and gravity: ballistic flight
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["gen-alpha", "bdf"])
def test_ballistic_flight_from_initial_velocity(method: str, record_property) -> None:
    """No element; initial COM velocity v0 and gravity g: x(t) = x0 + v0 t + g t^2 / 2 (the COM
    motion of a free body does not depend on its spin, given here too). Generalised-alpha
    integrates constant accelerations exactly (Newmark update with a = w = g); BDF to its tolerance.
    """
    x0, v0, g = np.array([0.5, -1.0, 2.0]), np.array([3.0, 1.0, 12.0]), np.array([0.0, 0.0, -G])
    solver = (settings(t_end=2.0, step=1e-3, output_rate=50.0) if method == "gen-alpha"
              else settings(method="bdf", t_end=2.0, output_rate=50.0, rtol=1e-10, atol=1e-12))
    sys = system([body("stone", 0.3, position=x0, inertia=diag(1e-3, 2e-3, 3e-3), velocity=v0,
                       angular_velocity=(5.0, -3.0, 8.0))], [marker("stone.c", "stone")], [], gravity=g, solver=solver)
    res = run(sys)
    exact = x0 + v0 * res.t[:, None] + 0.5 * g * res.t[:, None] ** 2
    tol = 1e-10 if method == "gen-alpha" else 1e-7
    record_property("position_error", np.max(np.abs(res.pos[:, 0] - exact)) / np.max(np.abs(exact)))
    assert np.max(np.abs(res.pos[:, 0] - exact)) < tol * np.max(np.abs(exact))
    assert np.allclose(res.u[:, :3], v0 + g * res.t[:, None], rtol=0, atol=tol * np.linalg.norm(v0))


# ---------------------------------------------------------------------------------------------
# 6. Series spring-damper (Maxwell) and the viscoelastic variant: dynamic stiffness
# ---------------------------------------------------------------------------------------------

K_SERIES, C_SERIES, K_PARALLEL = 1.0e4, 100.0, 3.0e3  # N/m, N s/m, N/m (corner k/c = 100 rad/s)


@pytest.mark.parametrize("method", ["gen-alpha", "bdf"])
@pytest.mark.parametrize("family", ["series_damper", "viscoelastic"])
@pytest.mark.parametrize("f", [8.0, 25.0])
def test_series_damper_dynamic_stiffness(family: str, method: str, f: float, record_property) -> None:
    """A 0.1 kg mass on the element (ground to mass, along z) and a parallel spring that holds it,
    driven by F sin(w t). The element's tension T (reported load on the `to` marker, -T e_z) over
    its elongation x gives the dynamic stiffness, compared with the closed forms
        Maxwell (series_damper):  k c i w / (k + c i w)
        k1 in series with k2 || c (viscoelastic):  k1 (k2 + c i w) / (k1 + k2 + c i w)
    in amplitude and phase within 1 %. The transient decays with the slowest eigenvalue of the
    3-state system (mass, velocity, damper state); the fit window starts at 1e-6 of it.
    """
    m, force = 0.1, 5.0
    w = 2 * math.pi * f
    k2 = 0.4 * K_SERIES if family == "viscoelastic" else 0.0
    damper = (viscoelastic("damper", "base", "mass.c", K_SERIES, k2, C_SERIES) if family == "viscoelastic"
              else series_damper("damper", "base", "mass.c", K_SERIES, C_SERIES))
    # slowest decay: x'' m = -kp x - k1 (x - x1); c x1' = k1 (x - x1) - k2 x1
    a_matrix = np.array([[0, 1, 0], [-(K_PARALLEL + K_SERIES) / m, 0, K_SERIES / m],
                         [K_SERIES / C_SERIES, 0, -(K_SERIES + k2) / C_SERIES]])
    decay = -np.max(np.linalg.eigvals(a_matrix).real)
    t_start = math.log(1e6) / decay
    t_end = t_start + 4.0 / f
    solver = (settings(t_end=t_end, step=2e-5, output_rate=5000.0) if method == "gen-alpha"
              else settings(method="bdf", t_end=t_end, output_rate=5000.0, rtol=1e-9, atol=1e-13))
    sys = system([body("mass", m, position=(0, 0, 0.1))], [marker("base", "ground"), marker("mass.c", "mass")],
                 [damper, spring_damper("holder", "base", "mass.c", K_PARALLEL)],
                 [load("shaker", "mass.c", (0, 0, 1), "harmonic", amplitude=force, frequency=f)], solver=solver)
    res = run(sys)
    window = res.t >= t_start
    elongation = res.pos[window, 0, 2] - 0.1
    tension = -res.force[window, 0, 2]
    x_hat = harmonic_fit(res.t[window], elongation, w)
    t_hat = harmonic_fit(res.t[window], tension, w)
    measured = t_hat / x_hat
    iw = 1j * w
    exact = K_SERIES * (k2 + C_SERIES * iw) / (K_SERIES + k2 + C_SERIES * iw)
    record_property("amplitude_error", abs(measured) / abs(exact) - 1)
    record_property("phase_error_rad", float(np.angle(measured / exact)))
    assert abs(measured) == pytest.approx(abs(exact), rel=1e-2)
    assert abs(np.angle(measured / exact)) < 1e-2  # rad
    # and the mass obeys m x'' = F - T - kp x: X = F / (K(iw) + kp - m w^2)
    x_exact = -1j * force / (exact + K_PARALLEL - m * w ** 2)
    assert abs(x_hat / x_exact - 1) < 1e-2


# ---------------------------------------------------------------------------------------------
# 7. BDF and generalised-alpha on the same scenario
# ---------------------------------------------------------------------------------------------


def test_bdf_and_gen_alpha_agree_on_swept_quarter_car(record_property) -> None:
    """Quarter car (damped) under a swept force 0.5 -> 20.5 Hz in 2 s on the unsprung mass
    (sweep after seed 003 eq. 3). Generalised-alpha (h = 2.5e-4 s) and BDF (rtol 1e-8) must give
    the same displacements: max deviation < 1 % of the displacement's range, for both masses.
    """
    exc = [load("shaker", "unsprung.c", (0, 0, 1), "sweep", amplitude=500.0, frequency=0.5, sweep_rate=10.0)]
    runs = {}
    for method, solver in (("gen-alpha", settings(t_end=2.0, step=2.5e-4, output_rate=1000.0)),
                           ("bdf", settings(method="bdf", t_end=2.0, output_rate=1000.0, rtol=1e-8, atol=1e-11))):
        runs[method] = run(_quarter_car(1500.0, 100.0, excitations=exc, solver=solver))
    ga, bdf = runs["gen-alpha"], runs["bdf"]
    assert ga.t.shape == bdf.t.shape and np.allclose(ga.t, bdf.t, rtol=0, atol=1e-9)
    for b in (0, 1):
        za, zb = ga.pos[:, b, 2], bdf.pos[:, b, 2]
        assert np.ptp(zb) > 1e-4
        record_property(f"deviation_body{b}", np.max(np.abs(za - zb)) / np.ptp(zb))
        assert np.max(np.abs(za - zb)) < 1e-2 * np.ptp(zb)
    # both report the same excitation
    assert np.allclose(ga.excitation, bdf.excitation, rtol=0, atol=1e-9)


# ---------------------------------------------------------------------------------------------
# More element and excitation paths: offsets, rotated frames, drives, mounts, reactions
# ---------------------------------------------------------------------------------------------


PENDULUM = (1.0, 0.05, 1e-3)  # mass kg, COM below the joint m, J_x kg m^2


def _pendulum(theta0: float, solver: SolverSettings) -> System:
    """A body hanging from a ball joint (bushing: stiff in translation, free in rotation) with its
    COM PENDULUM[1] below the joint, released theta0 (rad) from the vertical about x."""
    m, l, jx = PENDULUM
    k, c = 1e7, 600.0
    return system([body("bob", m, com=(0, 0, -l), inertia=diag(jx, 2e-3, 3e-3), rotation=rot_x(theta0))],
                  [marker("pivot", "ground"), marker("bob.eye", "bob")],
                  [bushing("joint", "pivot", "bob.eye", (k, k, k, 0, 0, 0), (c, c, c, 0, 0, 0))],
                  gravity=(0, 0, -G), solver=solver)


def _swing_angle(res) -> np.ndarray:
    """Rotation about x of the pendulum's body axis z (rad)."""
    axis = quat_to_matrix(res.quat[:, 0])[:, :, 2]
    return np.arctan2(axis[:, 1], axis[:, 2])


def test_physical_pendulum_on_ball_joint(record_property) -> None:
    """Body hanging from a ball joint (bushing: stiff in translation, free in rotation) with its
    COM l = 0.05 m below the joint, released 0.02 rad from the vertical about x.

    Small-amplitude frequency f = sqrt(m g l / (J_x + m l^2)) / (2 pi) (parallel-axis theorem);
    the amplitude correction (1 + theta0^2 / 16) is 2.5e-5 and the joint's compliance
    (m g / k = 1e-6 m against l) 2e-5. Exercises a marker away from the COM (force -> r x F torque)
    and gravity. Tolerance 0.5 %.
    """
    m, l, jx = PENDULUM
    theta0 = 0.02
    res = run(_pendulum(theta0, settings(t_end=2.5, step=2e-4, output_rate=1000.0)))
    angle = _swing_angle(res)
    tp, _ = _peaks(res.t, angle)
    f_measured = (len(tp) - 1) / (tp[-1] - tp[0])
    f_exact = math.sqrt(m * G * l / (jx + m * l * l)) / (2 * math.pi)
    record_property("frequency_error", f_measured / f_exact - 1)
    assert len(tp) >= 4
    assert f_measured == pytest.approx(f_exact, rel=5e-3)
    assert np.max(np.abs(angle)) == pytest.approx(theta0, rel=1e-2)  # no energy gained or lost to speak of


@pytest.mark.parametrize("output_rate", [250.0, 1000.0])
def test_large_swing_pendulum_period_with_predicted_newton_convergence(output_rate: float, record_property) -> None:
    """The pendulum above released from theta0 = 1.5 rad, h = 1e-3 s, Newton rtol 1e-6. Closed
    form of the large-swing period (e.g. Landau & Lifshitz, Mechanics, sec. 11, problem 1a):
    T = 4 sqrt(J_p / (m g l)) K(sin^2(theta0 / 2)), K the complete elliptic integral of the first
    kind in the parameter m = k^2, J_p = J_x + m l^2; 1.16 times the small-amplitude period here.
    Generalised-alpha's own period error is (omega h)^2 / 12 = 1.2e-5; measured 4.7e-5 with the
    joint's compliance and the peak interpolation.

    With four steps per output sample (250 Hz) the steps between samples may end on the residual
    predicted from the contraction rate (gen_alpha.integrate) and those on a sample are checked;
    with one (1000 Hz) every step is checked. Both periods within 1e-4 of the closed form, within
    2e-6 of each other, the amplitude within 1e-5. (Steps that ended on a residual 1000 times the
    limit - Newton at rtol 1e-3 - give a period error of 2.3e-4 here.)
    """
    from scipy.special import ellipk

    m, l, jx = PENDULUM
    theta0 = 1.5
    sys = _pendulum(theta0, settings(t_end=2.2, step=1e-3, output_rate=output_rate, rtol=1e-6))

    def period_and_peaks(res) -> tuple[float, np.ndarray]:
        tp, peaks = _peaks(res.t, _swing_angle(res))
        assert len(tp) >= 3
        return (tp[-1] - tp[0]) / (len(tp) - 1), peaks

    res = run(sys)
    period, peaks = period_and_peaks(res)
    exact = 4 * math.sqrt((jx + m * l * l) / (m * G * l)) * ellipk(math.sin(theta0 / 2) ** 2)
    stats = res.integ.stats
    record_property("period_error", period / exact - 1)
    record_property("predicted_fraction", stats.predicted_steps / stats.steps)
    assert period == pytest.approx(exact, rel=1e-4)
    assert np.max(np.abs(peaks / theta0 - 1)) < 1e-5
    if output_rate == 250.0:
        assert stats.predicted_steps > 0.3 * stats.steps
        period_checked, _ = period_and_peaks(run(replace(sys, solver=replace(sys.solver, output_rate=1000.0))))
        record_property("period_difference_to_checked_steps", period / period_checked - 1)
        assert period == pytest.approx(period_checked, rel=2e-6)
    else:
        assert stats.predicted_steps == 0


def test_base_excitation_transmissibility(record_property) -> None:
    """Mass on a spring-damper to a shaker table whose motion is prescribed (prescribed_translation,
    y(t) = Y sin(w t) along z). Closed form: X / Y = (k + i c w) / (k - m w^2 + i c w).
    Checks the velocity of markers on driven bodies (it enters the damper). Tolerance 0.5 %.
    """
    m, fn, zeta, amp, f = 1.0, 10.0, 0.1, 1e-3, 14.0
    k = (2 * math.pi * fn) ** 2 * m
    c = 2 * zeta * math.sqrt(k * m)
    w = 2 * math.pi * f
    t_start = math.log(1e5) / (zeta * 2 * math.pi * fn)
    sys = system([body("table", 10.0), body("mass", m, position=(0, 0, 0.5))],
                 [marker("table.top", "table"), marker("mass.c", "mass")],
                 [spring_damper("spring", "table.top", "mass.c", k, c)],
                 [drive("shaker", "table.top", "prescribed_translation", direction=(0, 0, 1), waveform="harmonic",
                        amplitude=amp, frequency=f)],
                 solver=settings(t_end=t_start + 6 / f, step=1e-4, output_rate=2000.0))
    res = run(sys)
    assert res.pos.shape[1] == 1  # the driven table carries no state
    window = res.t >= t_start
    x_hat = harmonic_fit(res.t[window], res.pos[window, 0, 2] - 0.5, w)
    y_hat = -1j * amp  # Y sin(wt) = Re(-i Y e^{iwt})
    exact = (k + 1j * c * w) / (k - m * w * w + 1j * c * w)
    record_property("transmissibility_error", abs(x_hat / y_hat / exact - 1))
    assert abs(x_hat / y_hat) == pytest.approx(abs(exact), rel=5e-3)
    assert abs(x_hat / y_hat / exact - 1) < 5e-3


def test_mount_dynamic_stiffness_at_reference_frequency(record_property) -> None:
    """Mount family (seed 003, eq. 2): stiffness c_dyn cos(delta) and damping c_dyn sin(delta) /
    (2 pi f_ref), so at f_ref the complex stiffness k + i w d = c_dyn e^{i delta}: magnitude c_dyn,
    loss angle delta. Measured from the reported element force over the displacement of a
    harmonically forced mass on the mount. Tolerance 0.5 % and 5 mrad.
    """
    c_dyn, delta, f_ref, m = 2.0e5, 0.15, 30.0, 2.0
    w = 2 * math.pi * f_ref
    mount = element("mount", "mount", "base", "mass.c", dynamic_stiffness=(c_dyn,) * 6, loss_angle=(delta,) * 6,
                    frequency=f_ref)
    k = c_dyn * math.cos(delta)
    decay = c_dyn * math.sin(delta) / (2 * math.pi * f_ref) / (2 * m)
    t_start = math.log(1e6) / decay
    sys = system([body("mass", m, inertia=diag(0.01, 0.01, 0.01))],
                 [marker("base", "ground"), marker("mass.c", "mass")],
                 [mount], [load("shaker", "mass.c", (0, 0, 1), "harmonic", amplitude=100.0, frequency=f_ref)],
                 solver=settings(t_end=t_start + 6 / f_ref, step=5e-5, output_rate=5000.0))
    res = run(sys)
    window = res.t >= t_start
    x_hat = harmonic_fit(res.t[window], res.pos[window, 0, 2], w)
    f_hat = harmonic_fit(res.t[window], -res.force[window, 0, 2], w)  # element force on the mass is -K x
    stiffness = f_hat / x_hat
    record_property("magnitude_error", abs(stiffness) / c_dyn - 1)
    record_property("loss_angle_error_rad", float(np.angle(stiffness)) - delta)
    assert abs(stiffness) == pytest.approx(c_dyn, rel=5e-3)
    assert float(np.angle(stiffness)) == pytest.approx(delta, abs=5e-3)
    assert k < c_dyn


def test_excitation_reaction_and_ramp() -> None:
    """A force between two free masses (excitation with a reference marker: +F on one, -F on the
    other, seed docs "reactions") leaves the total momentum zero, so the common COM stays put;
    the ramp multiplies the value by (1 - cos(pi t / t_ramp)) / 2 until t_ramp.
    """
    m1, m2, t_ramp, amp, f = 2.0, 3.0, 0.05, 40.0, 12.0
    sys = system([body("a", m1, position=(0, 0, 0)), body("b", m2, position=(0.2, 0, 0))],
                 [marker("a.c", "a"), marker("b.c", "b")],
                 [spring_damper("link", "a.c", "b.c", 2e4, 5.0)],
                 [load("actuator", "b.c", (1, 0, 0), "harmonic", reference="a.c", amplitude=amp, frequency=f,
                       ramp_time=t_ramp)],
                 solver=settings(t_end=0.3, step=1e-4, output_rate=1000.0))
    res = run(sys)
    com = (m1 * res.pos[:, 0] + m2 * res.pos[:, 1]) / (m1 + m2)
    assert np.max(np.abs(com - com[0])) < 1e-12
    momentum = m1 * res.u[:, 0:3] + m2 * res.u[:, 6:9]
    assert np.max(np.abs(momentum)) < 1e-10
    assert np.ptp(res.pos[:, 1, 0]) > 1e-4  # it did move
    ramp = np.where(res.t < t_ramp, 0.5 * (1 - np.cos(np.pi * res.t / t_ramp)), 1.0)
    assert np.allclose(res.excitation[:, 0], ramp * amp * np.sin(2 * np.pi * f * res.t), rtol=0, atol=1e-9 * amp)


def test_anisotropic_bearing_bushing_does_not_turn_with_the_shaft(record_property) -> None:
    """A shaft spinning at 3000 rpm about x on a bushing to the housing (ground) with no torsional
    stiffness about x and k_y = 1e6, k_z = 4e6 N/m, starting in static equilibrium under gravity
    (-z). The support frame is the housing's (families.py: "in the frame of the `from` marker"),
    the load m g does not turn and the shaft spins about a principal axis: the sag stays
    m g / k_z (the spin changes nothing; a transient of 1e-9 of it at most).
    """
    m, ky, kz = 2.0, 1e6, 4e6
    spin = 3000 * 2 * math.pi / 60
    sys = system([body("shaft", m, inertia=diag(1e-3, 2e-3, 2e-3), angular_velocity=(spin, 0, 0))],
                 [marker("housing", "ground"), marker("shaft.c", "shaft")],
                 [bushing("bearing", "housing", "shaft.c", (1e6, ky, kz, 0, 1e3, 1e3), (10, 10, 10, 0, 0.1, 0.1))],
                 gravity=(0, 0, -G), solver=settings(t_end=0.05, step=1e-5, output_rate=10000.0, initial="static"))
    res = run(sys)
    sag = -res.pos[:, 0, 2]
    record_property("sag_over_mg_kz", [float(sag.min() / (m * G / kz)), float(sag.max() / (m * G / kz))])
    assert np.max(np.abs(sag / (m * G / kz) - 1)) < 1e-3


def test_bushing_damping_is_objective_between_corotating_bodies(record_property) -> None:
    """A mass on a bushing to an arm of a rotor that a drive turns at 100 rad/s (prescribed_rotation),
    released co-rotating. In steady state the bushing's deflection is constant in the rotating frame,
    so its damping carries nothing (its deflection rate is zero) and the bushing force is the
    centripetal force alone: radial deflection m w^2 R / (k - m w^2), no tangential deflection.
    A damping force on the rigid co-rotation (c w |d|) would make the mass lag by c w / k = 0.25.
    """
    m, radius, w, k, c = 0.5, 0.1, 100.0, 1e5, 250.0
    sys = system([body("rotor", 5.0, inertia=diag(1, 1, 1)),
                  body("mass", m, position=(radius, 0, 0), velocity=(0, w * radius, 0), angular_velocity=(0, 0, w))],
                 [marker("rotor.axis", "rotor"), marker("rotor.arm", "rotor", (radius, 0, 0)),
                  marker("mass.c", "mass")],
                 [bushing("hub", "rotor.arm", "mass.c", (k, k, k, 1e3, 1e3, 1e3), (c, c, c, 1.0, 1.0, 1.0))],
                 [drive("drive", "rotor.axis", "prescribed_rotation", axis=(0, 0, 1), speed=w)],
                 solver=settings(t_end=0.3, step=2e-5, output_rate=2000.0))
    res = run(sys)
    phi = w * res.t[-1]
    radial, tangential = np.array([math.cos(phi), math.sin(phi)]), np.array([-math.sin(phi), math.cos(phi)])
    d = res.pos[-1, 0, :2] - radius * radial
    d_radial, d_tangential = float(d @ radial), float(d @ tangential)
    expected = m * w * w * radius / (k - m * w * w)
    record_property("tangential_over_radial", d_tangential / d_radial)
    assert d_radial == pytest.approx(expected, rel=5e-3)
    assert abs(d_tangential) < 1e-3 * d_radial


# ---------------------------------------------------------------------------------------------
# 8. Static equilibrium
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", ["spring", "spring-preload", "spring-curve", "bushing", "bushing-rotated", "stop",
                                  "stop-alone"])
@pytest.mark.parametrize("method", ["gen-alpha", "bdf"])
def test_static_equilibrium_of_hanging_mass(case: str, method: str, record_property) -> None:
    """A 2 kg mass hanging below a ground marker (gravity -z), initial = "static".

    Spring (T = k (L - L0) + c L' + preload, T = m g at rest): sag = (m g - preload) / k below the
    free length (L0 = initial distance 0.5 m unless set); with a force-over-deflection curve the
    sag is its inverse at m g (first segment: 0.01 m per 100 N). Bushing along z: sag = m g / k_z;
    with the `from` marker turned 90 deg about x its axis y is vertical: sag = m g / k_y
    (family: "in the frame of the `from` marker"). Stop (gap g, stiffness k) in parallel with a soft
    spring k_s: k_s s + k (s - g) = m g, s = (m g + k g) / (k_s + k); a stop alone: s = g + m g / k.
    Exact to 1e-9 relative, and the run that starts there stays there.
    """
    m, k = 2.0, 5000.0
    z0 = -0.5
    hook_below = [marker("hook", "ground", (0, 0, z0)), marker("mass.c", "mass")]  # coincident markers
    hook_above = [marker("hook", "ground"), marker("mass.c", "mass")]  # 0.5 m apart
    if case == "bushing":
        elem = bushing("mount", "hook", "mass.c", (2e4, 2e4, k, 100, 100, 100), (10.0,) * 6)
        markers, sag = hook_below, m * G / k
    elif case == "bushing-rotated":
        elem = bushing("mount", "hook", "mass.c", (2e4, k, 3 * k, 100, 100, 100), (10.0,) * 6)
        markers = [marker("hook", "ground", (0, 0, z0), rot_x(math.pi / 2)), marker("mass.c", "mass")]
        sag = m * G / k  # the hook's y axis is the global z axis
    elif case in ("stop", "stop-alone"):
        gap, k_soft = 0.004, 500.0  # the soft spring alone would sag m g / k_soft = 39 mm > gap
        elem = [element("stop", "stop", "hook", "mass.c", direction=(0, 0, 1), gap=gap, stiffness=k)]
        if case == "stop":
            elem.append(spring_damper("soft", "hook.top", "mass.c", k_soft, 5.0))
            sag = (m * G + k * gap) / (k_soft + k)
        else:
            sag = gap + m * G / k
        markers = hook_below + [marker("hook.top", "ground")]
    elif case == "spring-curve":
        curve = ((-0.1, -1.0e4), (0.0, 0.0), (0.01, 100.0), (0.1, 1.0e4))
        elem = element("spring", "spring_damper", "hook", "mass.c", stiffness=0.0, damping=20.0, force_curve=curve)
        markers, sag = hook_above, m * G * 0.01 / 100.0
    elif case == "spring":
        elem, markers, sag = spring_damper("spring", "hook", "mass.c", k, 20.0), hook_above, m * G / k
    else:
        preload = 4.0
        elem = spring_damper("spring", "hook", "mass.c", k, 20.0, free_length=0.49, preload=preload)
        markers = hook_above
        sag = (m * G - preload) / k - 0.01  # the spring starts 10 mm longer than its free length
    solver = (settings(t_end=0.2, step=1e-3, output_rate=100.0, initial="static") if method == "gen-alpha"
              else settings(method="bdf", t_end=0.2, output_rate=100.0, rtol=1e-8, atol=1e-12, initial="static"))
    elems = elem if isinstance(elem, list) else [elem]
    sys = system([body("mass", m, position=(0, 0, z0))], markers, elems, gravity=(0, 0, -G), solver=solver)
    res = run(sys)
    deflection = z0 - res.pos[:, 0, 2]
    record_property("sag_error", deflection[0] / sag - 1)
    record_property("drift", np.max(np.abs(deflection - sag)) / abs(sag))
    assert deflection[0] == pytest.approx(sag, rel=1e-9)
    assert np.max(np.abs(deflection - sag)) < 1e-9 * abs(sag)
    assert np.max(np.abs(res.pos[:, 0, :2])) < 1e-12
