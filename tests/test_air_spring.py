"""The thermodynamic air spring (family air_spring, modelkit/mbs/elements/air_spring.py).

Numbers from outside the code:
- sealed bag (no flow): the isentropic/polytropic gas spring k = n p A^2 / V1 + (p - p_atm) dA/dz
  (Oda & Nishimura, Bull. JSME 13 (1970); Docquier et al., Veh. Syst. Dyn. 52 (2014), eq. for the
  static stiffness); fully open pipe: the same with V1 + V2;
- the linearised two-volume model with a laminar pipe (Berg, Veh. Syst. Dyn. 32 (1999), the
  "orifice" branch as a linear restriction): K(w) = kappa1 A^2 (i w + kappa2 r) / (i w + (kappa1 +
  kappa2) r), kappa_i = n p0 / V_i, r = pi d^4 / (128 mu l) (Hagen-Poiseuille), derived in the
  element's docstring;
- the pipe's mass flow: Bernoulli's orifice dp = zeta rho v^2 / 2, i.e. m' = A_o sqrt(2 rho dp / zeta),
  and Hagen-Poiseuille Q = pi d^4 dp / (128 mu l), losses in series adding their pressure drops;
- an open pipe (equal pressures) conserves the gas mass rho (V1 + V2): the reservoir takes
  m' = V2 rho' = -rho0 A_e x' V2 / (V1 + V2), rho0 = p0 / (R T) (R = 287.05 J/(kg K), ISO 2533);
- seed 002, V: a sinusoidal motion of the cover plate at several frequencies, K_dyn and the damping
  coefficient C read from the force-displacement hysteresis ellipse (the in-phase and quadrature
  parts of the force over the displacement): K_dyn = Re(F / X), C = Im(F / X) / w.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from dynamics_helpers import body, diag, drive, element, harmonic_fit, marker, settings, system
from modelkit.mbs.assembly import assemble
from modelkit.mbs.elements import air_spring
from modelkit.solve.time_integration import integrator

P_ATM = 101325.0
A_E = 0.15  # m^2
V_BAG = 0.05  # m^3
V_RES = 0.08  # m^3
LOAD = 60e3  # N
N = 1.4
MU = 1.81e-5  # Pa s
P0 = P_ATM + LOAD / A_E  # design pressure, absolute


def _spring(**given) -> object:
    props = dict(effective_area=A_E, bag_volume=V_BAG, reservoir_volume=V_RES, static_load=LOAD,
                 polytropic_exponent=N, pipe_diameter=0.0)
    props.update(given)
    return element("spring", "air_spring", "seat", "plate", **props)


def _shake(spring, amplitude: float, frequency: float, periods: int = 6):
    """The cover plate (a driven body) moves z = amplitude sin(2 pi f t) over the seat on the ground;
    the force on the plate, its displacement and the element's values (p1 - p_atm, p2 - p_atm, the
    mass flow from the bag to the reservoir) over the last two periods."""
    bodies = [body("plate", 10.0, inertia=diag(1, 1, 1))]
    markers = [marker("seat", "ground"), marker("plate", "plate")]
    shaker = drive("shaker", "plate", "prescribed_translation", direction=(0, 0, 1), waveform="harmonic",
                   amplitude=amplitude, frequency=frequency)
    t_end = periods / frequency
    rate = 200 * frequency
    sys = system(bodies, markers, [spring], [shaker],
                 solver=settings(t_end=t_end, step=1.0 / (2 * rate), output_rate=rate, rho_inf=0.9))
    chunks = list(integrator(assemble(sys), sys.solver).chunks(t_end))
    t, force, values = (np.concatenate([getattr(c, name) for c in chunks]) for name in ("time", "force", "values"))
    late = t > t_end - 2.0 / frequency
    x = amplitude * np.sin(2 * math.pi * frequency * t[late])
    return t[late], x, force[late, 0, 2], values[late, 0]


def _dynamic_stiffness(t, x, f, frequency: float) -> complex:
    """Seed 002's ellipse reading: the complex stiffness -F / X (the force on the plate opposes it)."""
    w = 2 * math.pi * frequency
    return -harmonic_fit(t, f, w) / harmonic_fit(t, x, w)


def test_sealed_bag_is_the_polytropic_gas_spring() -> None:
    """Orifice closed, 1 mm motion at 2 Hz: K = n p0 A^2 / V1 (+ (p0 - p_atm) dA/dz), no loss, and
    the mean force is the static load."""
    for gradient in (0.0, 0.2):
        t, x, f, _ = _shake(_spring(area_gradient=gradient), 1e-3, 2.0)
        k = _dynamic_stiffness(t, x, f, 2.0)
        expected = N * P0 * A_E ** 2 / V_BAG + (P0 - P_ATM) * gradient
        assert k.real == pytest.approx(expected, rel=5e-3)
        assert abs(k.imag) < 1e-3 * k.real
        assert f.mean() == pytest.approx(LOAD, rel=1e-3)


def test_open_pipe_gives_the_two_volume_stiffness() -> None:
    """A wide short pipe (laminar loss only): at 0.5 Hz the reservoir takes part fully,
    K = n p0 A^2 / (V1 + V2); the reservoir pressure follows the bag's, and the pipe carries the
    reservoir's share V2 / (V1 + V2) of the mass rate rho0 A_e x' the bag takes in."""
    spring = _spring(pipe_diameter=0.08, pipe_length=0.5)
    t, x, f, values = _shake(spring, 1e-3, 0.5)
    k = _dynamic_stiffness(t, x, f, 0.5)
    assert k.real == pytest.approx(N * P0 * A_E ** 2 / (V_BAG + V_RES), rel=5e-3)
    w = 2 * math.pi * 0.5
    bag, reservoir = harmonic_fit(t, values[:, 0], w), harmonic_fit(t, values[:, 1], w)
    assert abs(reservoir - bag) < 1e-3 * abs(bag)
    rho0 = P0 / (287.05 * 293.15)  # ideal gas at the design state (family default temperature 20 degC)
    flow = harmonic_fit(t, values[:, 2], w) / harmonic_fit(t, x, w)
    # linearised: the density varies by x A_e / (V1 + V2) ~ 1e-3
    assert flow == pytest.approx(-1j * w * rho0 * A_E * V_RES / (V_BAG + V_RES), rel=1e-3)
    # isothermal gas is softer by the factor 1 / 1.4
    t, x, f, _ = _shake(_spring(pipe_diameter=0.08, pipe_length=0.5, polytropic_exponent=1.0), 1e-3, 0.5)
    assert _dynamic_stiffness(t, x, f, 0.5).real == pytest.approx(P0 * A_E ** 2 / (V_BAG + V_RES), rel=5e-3)


def test_frequency_sweep_follows_the_linearised_complex_stiffness() -> None:
    """Seed 002's sweep at three frequencies around the transition of a narrow laminar pipe
    (d = 5 mm, l = 1 m: pole (kappa1 + kappa2) r = 2 pi x 3.1 Hz, zero kappa2 r = 2 pi x 1.2 Hz):
    K_dyn rises from the open towards the sealed value and the loss peaks between, both as the
    linearised formula (2 %)."""
    d, length = 5e-3, 1.0
    r_vol = math.pi * d ** 4 / (128 * MU * length)
    kappa1, kappa2 = N * P0 / V_BAG, N * P0 / V_RES
    loss = []
    for frequency in (0.3, 2.0, 30.0):
        w = 2 * math.pi * frequency
        t, x, f, _ = _shake(_spring(pipe_diameter=d, pipe_length=length), 2e-4, frequency, periods=8)
        k = _dynamic_stiffness(t, x, f, frequency)
        expected = kappa1 * A_E ** 2 * (1j * w + kappa2 * r_vol) / (1j * w + (kappa1 + kappa2) * r_vol)
        assert k.real == pytest.approx(expected.real, rel=2e-2)  # K_dyn, N/m
        assert k.imag / w == pytest.approx(expected.imag / w, rel=2e-2)  # C, N s/m
        loss.append(k.imag / k.real)
        if frequency == 0.3:
            assert k.real < 1.15 * N * P0 * A_E ** 2 / (V_BAG + V_RES)  # nearly the open spring
        if frequency == 30.0:
            assert k.real > 0.97 * N * P0 * A_E ** 2 / V_BAG  # nearly sealed
    assert loss[1] > 2 * loss[0] and loss[1] > 2 * loss[2]  # the loss angle peaks in the transition


def test_pipe_flow_is_the_orifice_and_the_hagen_poiseuille_flow() -> None:
    """The kernel's mass flow under dp: Bernoulli's orifice, Hagen-Poiseuille, both in series, and
    below the critical Reynolds number Re_c the orifice loss linear in the flow, dp = zeta rho v_c v / 2
    with v_c = Re_c mu / (rho d): the quadratic law's drop at Re_c (the documented law)."""
    d, rho, zeta, length = 0.02, 6.0, 2.0, 1.0
    orifice = math.pi * d * d / 4

    def flow(dp: float, **given) -> float:
        p = air_spring.pack(_spring(pipe_diameter=d, **given).properties)
        return air_spring.mass_flow(dp, rho, p[air_spring.C_LAM], p[air_spring.C_QUAD], p[air_spring.DP_CRIT])

    # Bernoulli: dp = zeta rho v^2 / 2, m' = rho A_o v (Re_c = 0: the quadratic law down to dp = 0)
    assert flow(300.0, loss_coefficient=zeta, critical_reynolds=0.0) == pytest.approx(
        orifice * math.sqrt(2 * rho * 300.0 / zeta), rel=1e-12)
    # Hagen-Poiseuille: m' = rho Q, Q = pi d^4 dp / (128 mu l)
    assert flow(300.0, pipe_length=length) == pytest.approx(rho * math.pi * d ** 4 * 300.0 / (128 * MU * length),
                                                            rel=1e-12)
    # in series the pressure drops add up to dp
    q = flow(300.0, pipe_length=length, loss_coefficient=zeta, critical_reynolds=0.0) / rho
    assert 128 * MU * length * q / (math.pi * d ** 4) + zeta * rho * (q / orifice) ** 2 / 2 == pytest.approx(
        300.0, rel=1e-12)
    # far below dp_c = zeta rho v_c^2 / 2 the loss is dp = zeta rho v_c v / 2 (family default Re_c = 2000)
    v_c = 2000.0 * MU / (rho * d)
    dp = 1e-4 * zeta * rho * v_c ** 2 / 2
    assert flow(dp, loss_coefficient=zeta) / dp == pytest.approx(rho * orifice * 2 / (zeta * rho * v_c), rel=1e-6)
    assert flow(-dp, loss_coefficient=zeta) == -flow(dp, loss_coefficient=zeta)


def test_quadratic_loss_stiffens_with_amplitude() -> None:
    """With an orifice loss (zeta = 2, d = 20 mm) the pipe chokes at large flow: at 5 Hz a 10 mm
    motion is stiffer than a 0.1 mm one (amplitude dependence of seed 002's nonlinear air spring)."""
    spring = _spring(pipe_diameter=0.02, pipe_length=0.2, loss_coefficient=2.0)
    small = _dynamic_stiffness(*_shake(spring, 1e-4, 5.0)[:3], 5.0)
    t, x, f, _ = _shake(spring, 1e-2, 5.0)
    large = _dynamic_stiffness(t, x, f, 5.0)
    assert large.real > 1.3 * small.real
    assert small.real == pytest.approx(N * P0 * A_E ** 2 / (V_BAG + V_RES), rel=0.1)
