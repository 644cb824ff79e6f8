"""Modal analysis of linear systems made from matrices, against closed forms and scipy."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg

from modal_helpers import fixed_free_chain, matrix_system

from modelkit.flex.spec import rayleigh_coefficients
from modelkit.linear.modal import complex_modes, real_modes


@pytest.mark.parametrize("n_masses", [1, 2, 7])
def test_fixed_free_chain_against_closed_form(n_masses):
    # Rao, Mechanical Vibrations (5th ed.), chain of N equal masses m and springs k, fixed-free:
    # f_j = (1/pi) sqrt(k/m) sin((2j - 1) pi / (2 (2N + 1))), j = 1..N
    m, k = 3.0, 2.0e5
    mass, stiffness = fixed_free_chain(n_masses, m, k)
    frequencies, shapes = real_modes(matrix_system(mass, np.zeros_like(mass), stiffness), 1e6)
    j = np.arange(1, n_masses + 1)
    expected = np.sqrt(k / m) / np.pi * np.sin((2 * j - 1) * np.pi / (2 * (2 * n_masses + 1)))
    np.testing.assert_allclose(frequencies, expected, rtol=1e-10)
    np.testing.assert_allclose(shapes.T @ mass @ shapes, np.eye(n_masses), atol=1e-10)


def test_two_masses_three_springs_against_closed_form():
    # Rao, Mechanical Vibrations, Example 5.1 type: m1 = m2 = m, springs k1, k2, k3 with k1 = k3 = k,
    # k2 = kc: w1 = sqrt(k/m) (in-phase), w2 = sqrt((k + 2 kc)/m) (anti-phase)
    m, k, kc = 10.0, 4.0e4, 1.5e4
    mass = np.eye(2) * m
    stiffness = np.array([[k + kc, -kc], [-kc, k + kc]])
    frequencies, shapes = real_modes(matrix_system(mass, np.zeros((2, 2)), stiffness), 1e6)
    np.testing.assert_allclose(frequencies, [np.sqrt(k / m) / (2 * np.pi), np.sqrt((k + 2 * kc) / m) / (2 * np.pi)],
                               rtol=1e-12)
    assert shapes[0, 0] * shapes[1, 0] > 0 > shapes[0, 1] * shapes[1, 1]


def test_random_system_against_scipy_eigh_and_fmax():
    # peer: scipy.linalg.eigh of the same (K, M); the state-space eigenvalues of the undamped
    # system are +-i w of the same w
    rng = np.random.default_rng(3)
    a = rng.normal(size=(6, 6))
    stiffness = a @ a.T * 1e4 + np.eye(6) * 1e3
    b = rng.normal(size=(6, 6))
    mass = b @ b.T + np.eye(6)
    reference = np.sqrt(scipy.linalg.eigvalsh(stiffness, mass)) / (2 * np.pi)
    system = matrix_system(mass, np.zeros((6, 6)), stiffness)
    frequencies, shapes = real_modes(system, 1e6)
    np.testing.assert_allclose(frequencies, reference, rtol=1e-10)
    np.testing.assert_allclose(stiffness @ shapes, mass @ shapes * (2 * np.pi * frequencies) ** 2, atol=1e-6)
    fmax = 0.5 * (reference[2] + reference[3])
    assert real_modes(system, fmax)[0].size == 3
    np.testing.assert_allclose(complex_modes(system, 1e6).natural_frequencies_hz, reference, rtol=1e-8)


def test_free_free_chain_has_one_rigid_body_mode_at_zero():
    # two masses joined by one spring: f = 0 and f = (1/2pi) sqrt(k (m1 + m2) / (m1 m2)) (Rao)
    m1, m2, k = 2.0, 5.0, 3.0e4
    mass = np.diag([m1, m2])
    stiffness = k * np.array([[1.0, -1.0], [-1.0, 1.0]])
    system = matrix_system(mass, np.zeros((2, 2)), stiffness)
    frequencies, _ = real_modes(system, 1e6)
    expected = np.sqrt(k * (m1 + m2) / (m1 * m2)) / (2 * np.pi)
    assert frequencies[0] == 0.0
    np.testing.assert_allclose(frequencies[1], expected, rtol=1e-10)
    modes = complex_modes(system, 1e6)
    np.testing.assert_allclose(modes.natural_frequencies_hz, [0.0, expected], rtol=1e-8, atol=1e-12)


def test_damping_ratios_of_proportional_damping():
    # Rayleigh damping D = alpha M + beta K: zeta_i = alpha / (2 w_i) + beta w_i / 2 (Chopra,
    # Dynamics of Structures, eq. 11.4.3), w_i of the undamped system
    mass, stiffness = fixed_free_chain(5, 1.5, 8.0e5)
    alpha, beta = 4.0, 2.0e-5
    system = matrix_system(mass, alpha * mass + beta * stiffness, stiffness)
    omega = 2 * np.pi * real_modes(system, 1e6)[0]
    modes = complex_modes(system, 1e6)
    np.testing.assert_allclose(modes.natural_frequencies_hz, omega / (2 * np.pi), rtol=1e-9)
    np.testing.assert_allclose(modes.damping_ratios, alpha / (2 * omega) + beta * omega / 2, rtol=1e-8)
    zeta = modes.damping_ratios
    np.testing.assert_allclose(modes.damped_frequencies_hz, omega * np.sqrt(1 - zeta ** 2) / (2 * np.pi), rtol=1e-9)


def test_rayleigh_coefficients_against_closed_form_and_modal_damping():
    # Chopra, Dynamics of Structures (4th ed.), eq. 11.4.8: from zeta_i at w_i and zeta_j at w_j
    #   alpha = 2 w_i w_j (zeta_i w_j - zeta_j w_i) / (w_j^2 - w_i^2),
    #   beta  = 2 (zeta_j w_j - zeta_i w_i) / (w_j^2 - w_i^2)
    # seed 004: zeta = 0.01 at 100 Hz and 1000 Hz; a second pair with different ratios
    for ratios, frequencies in (((0.01, 0.01), (100.0, 1000.0)), ((0.02, 0.05), (8.0, 60.0))):
        alpha, beta = rayleigh_coefficients(ratios, frequencies)
        wi, wj = (2 * np.pi * f for f in frequencies)
        zi, zj = ratios
        assert alpha == pytest.approx(2 * wi * wj * (zi * wj - zj * wi) / (wj ** 2 - wi ** 2), rel=1e-12)
        assert beta == pytest.approx(2 * (zj * wj - zi * wi) / (wj ** 2 - wi ** 2), rel=1e-12)
    # a 2-DOF system tuned to have its modes at exactly 8 Hz and 60 Hz gets those ratios there
    w = 2 * np.pi * np.array([8.0, 60.0])
    mass = np.diag([2.0, 3.0])
    rotation = np.array([[np.cos(0.4), -np.sin(0.4)], [np.sin(0.4), np.cos(0.4)]])
    root = np.diag(np.sqrt(np.diag(mass)))
    stiffness = root @ rotation @ np.diag(w ** 2) @ rotation.T @ root
    modes = complex_modes(matrix_system(mass, alpha * mass + beta * stiffness, stiffness), 1e3)
    np.testing.assert_allclose(modes.natural_frequencies_hz, [8.0, 60.0], rtol=1e-9)
    np.testing.assert_allclose(modes.damping_ratios, [0.02, 0.05], rtol=1e-9)


@pytest.mark.parametrize("mass_ratio", [0.02, 0.05])
def test_den_hartog_absorber_gives_equal_peaks(mass_ratio):
    # Den Hartog, Mechanical Vibrations (1956), sec. 3.3: absorber m = mu M on a SDOF (M, K),
    # optimum tuning f_a / f_n = 1 / (1 + mu), optimum damping c / c_c = sqrt(3 mu / (8 (1 + mu)^3))
    # with c_c = 2 m Omega_n, Omega_n the main system's natural frequency (his eq. 3.23); then the
    # two resonance peaks of the main mass are equal and near the fixed-point height
    # |x K / F| = sqrt(1 + 2 / mu)
    big_mass, big_k = 40.0, 4.0e5
    m = mass_ratio * big_mass
    w_n = np.sqrt(big_k / big_mass)
    w_a = w_n / (1 + mass_ratio)
    k = m * w_a ** 2
    c = 2 * np.sqrt(3 * mass_ratio / (8 * (1 + mass_ratio) ** 3)) * m * w_n
    mass = np.diag([big_mass, m])
    stiffness = np.array([[big_k + k, -k], [-k, k]])
    damping = np.array([[c, -c], [-c, c]])
    system = dataclasses.replace(matrix_system(mass, damping, stiffness), inputs=("force",),
                                 input_matrix=np.array([[1.0], [0.0]]), outputs=("x",),
                                 output_position=np.array([[1.0, 0.0]]), output_velocity=np.zeros((1, 2)),
                                 output_acceleration=np.zeros((1, 2)), output_state=np.zeros((1, 0)))
    omega = w_n * np.linspace(0.7, 1.3, 6001)
    gain = np.abs(system.frequency_response(omega)[:, 0, 0]) * big_k
    peaks = [i for i in range(1, omega.size - 1) if gain[i - 1] < gain[i] > gain[i + 1]]
    assert len(peaks) == 2
    low, high = gain[peaks]
    assert high == pytest.approx(low, rel=0.01)
    assert max(low, high) == pytest.approx(np.sqrt(1 + 2 / mass_ratio), rel=0.01)
    # the two complex modes lie on either side of f_n, as the peaks do
    modes = complex_modes(system, 1e3)
    assert modes.natural_frequencies_hz[0] < w_n / (2 * np.pi) < modes.natural_frequencies_hz[1]
