"""Thermodynamic air spring: bag and auxiliary reservoir connected by a pipe (seed 002, V).

The model of Docquier, Fisette & Jeanmart, Vehicle System Dynamics 52 (2014) 1535 ("Multiphysic
modelling of railway vehicles equipped with pneumatic suspensions"), in the polytropic form of
Berg, Vehicle System Dynamics 32 (1999) 143 and Oda & Nishimura, Bull. JSME 13 (1970) 1140:

- the `from` marker is the lower seat, the `to` marker the upper seat, coincident at the design
  height; deflections d, rates v and the relative rotation theta are taken in the axes of the
  `from` marker (as the bushing family, frame `from`); x = d_z is the extension of the bag;
- bag volume V1(x) = V10 + A_e x - g x^2 / 2 with the effective area A(x) = A_e - g x
  (g = dA/d(compression) >= 0: the area grows as the bag is compressed), dV1/dx = A(x);
  reservoir volume V2 constant;
- each volume follows the polytropic law p / rho^n = const (p V^n = const for its own gas), so
  with the mass flow m' into it: p_i' = n p_i (m_i' / m_i - V_i' / V_i), rho_i = rho_0 (p_i / p_0)^(1/n);
- the pipe between them loses dp = (R_l + R_q |m'|) m', laminar Hagen-Poiseuille
  R_l = 128 mu l / (pi d^4 rho) plus the quadratic (turbulent, orifice) loss
  dp = zeta rho / 2 v^2 with v = m' / (rho A_o), A_o = pi d^2 / 4, i.e. R_q = zeta / (2 rho A_o^2),
  rho the mean density of both volumes; solved for m' = 2 dp / (R_l + sqrt(R_l^2 + 4 R_q |dp|)),
  where |dp| is sqrt(dp^2 + dp_c^2) with dp_c = zeta rho v_c^2 / 2 the quadratic loss at the
  critical Reynolds number Re_c = rho v_c d / mu (2000): below it the orifice loss is linear in
  the flow (laminar), continuous with the quadratic law above (without it the flow would grow as
  sqrt(dp) from zero, an infinite slope that no real orifice has); `pipe_diameter` 0 seals the bag;
- the force on the `to` marker along the `from` z axis is (p1 - p_atm) A(x); the bellows add a
  linear 6-DOF stiffness and damping (shear, tilt, torsion; the z entry adds to the gas).

Internal states: the pressure deviations p1 - p0 and p2 - p0 from the design pressure
p0 = p_atm + static_load / A_e (the level valve sets it, so the spring carries static_load at
the design height), each times A_e (N), so that their rates compare with the forces in the
solver's convergence test (in Pa/s they would sit below its round-off floor). Linearised (small x, laminar pipe), the vertical dynamic stiffness is
    K(w) = kappa_1 A^2 (i w + kappa_2 r) / (i w + (kappa_1 + kappa_2) r) + (p0 - p_atm) g,
    kappa_i = n p0 / V_i,  r = pi d^4 / (128 mu l)  (volume flow per pressure difference),
from n p0 A^2 / (V1 + V2) at low frequency to n p0 A^2 / V1 at high frequency (tests/test_air_spring.py).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from modelkit.mbs.elements.bushing import apply_pair, relative_motion
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.rotations import JIT, mul_vec

GAS_CONSTANT_AIR = 287.05  # J/(kg K), dry air (ISO 2533)

# params columns: K (6), D (6), A_e, g, V10, V2, p0, p_atm, n, rho0, c_l, c_q, sealed, dp_c rho
N_PARAMS = 24
AREA, GRADIENT, V1, V2, P0, P_ATM, EXPONENT, RHO0, C_LAM, C_QUAD, SEALED, DP_CRIT = range(12, 24)


def design_pressure(static_load: float, area: float, atmospheric: float) -> float:
    """Absolute bag pressure p0 (Pa) that carries `static_load` (N) on the effective area (m^2)."""
    return atmospheric + static_load / area


def pack(properties: dict) -> list[float]:
    area = properties["effective_area"]
    p_atm = properties["atmospheric_pressure"]
    p0 = design_pressure(properties["static_load"], area, p_atm)
    rho0 = p0 / (GAS_CONSTANT_AIR * properties["temperature"])
    n = properties["polytropic_exponent"]
    if not 1.0 <= n <= 1.4:
        raise ValueError(f"polytropic_exponent must lie in [1, 1.4] (isothermal .. adiabatic air), not {n:g}")
    d, length, zeta = properties["pipe_diameter"], properties["pipe_length"], properties["loss_coefficient"]
    sealed = d == 0.0
    c_lam = c_quad = crit = 0.0
    if not sealed:
        if length == 0.0 and zeta == 0.0:
            raise ValueError("an open pipe needs a pipe_length or a loss_coefficient (else it has no loss)")
        c_lam = 128.0 * properties["viscosity"] * length / (math.pi * d ** 4)  # times 1 / rho: R_l
        orifice = math.pi * d * d / 4.0
        c_quad = zeta / (2.0 * orifice * orifice)  # times 1 / rho: R_q
        # the quadratic law's pressure drop at the critical Reynolds number, times rho:
        # dp_c rho = zeta (Re_c mu / d)^2 / 2 (v_c = Re_c mu / (rho d))
        crit = 0.5 * zeta * (properties["critical_reynolds"] * properties["viscosity"] / d) ** 2
    return [*properties["stiffness"], *properties["damping"], area, properties["area_gradient"],
            properties["bag_volume"], properties["reservoir_volume"], p0, p_atm, n, rho0, c_lam, c_quad,
            1.0 if sealed else 0.0, crit]


@nb.njit(**JIT)
def mass_flow(dp: float, rho: float, c_lam: float, c_quad: float, crit: float) -> float:
    """Mass flow (kg/s) through the pipe under the pressure difference dp (Pa), mean density rho;
    |dp| in the quadratic loss is sqrt(dp^2 + dp_c^2), dp_c = crit / rho the quadratic law's drop
    at the critical Reynolds number: below it the orifice loss turns linear (laminar)."""
    r_l = c_lam / rho
    r_q = c_quad / rho
    dp_c = crit / rho
    return 2.0 * dp / (r_l + math.sqrt(r_l * r_l + 4.0 * r_q * math.sqrt(dp * dp + dp_c * dp_c)))


@nb.njit(**JIT)
def forces(i_from: np.ndarray, i_to: np.ndarray, params: np.ndarray, out_row: np.ndarray, z_offset: np.ndarray,
           markers: Markers, bodies: BodyStates, z: np.ndarray, zdot: np.ndarray, elem_force: np.ndarray,
           elem_torque: np.ndarray, elem_values: np.ndarray) -> None:
    for e in range(i_from.shape[0]):
        i, j = i_from[e], i_to[e]
        p = params[e]
        a0, dx, dy, dz, vx, vy, vz, tx, ty, tz, wx, wy, wz, xi, yi, zi, xj, yj, zj = relative_motion(
            i, j, markers, bodies, False)
        k = z_offset[e]
        p0, n = p[P0], p[EXPONENT]
        scale = p[AREA]  # states are pressure deviations times A_e (N): rates of the order of the forces
        p1 = p0 + z[k] / scale
        p2 = p0 + z[k + 1] / scale
        area = p[AREA] - p[GRADIENT] * dz
        v1 = p[V1] + p[AREA] * dz - 0.5 * p[GRADIENT] * dz * dz
        if v1 < 1e-3 * p[V1]:
            v1 = 1e-3 * p[V1]  # bag pressed flat: keep the gas law finite (far outside any valid travel)
        rho1 = p[RHO0] * (max(p1, 1.0) / p0) ** (1.0 / n)
        rho2 = p[RHO0] * (max(p2, 1.0) / p0) ** (1.0 / n)
        flow = 0.0
        if p[SEALED] == 0.0:
            flow = mass_flow(p1 - p2, 0.5 * (rho1 + rho2), p[C_LAM], p[C_QUAD], p[DP_CRIT])
        zdot[k] = scale * n * p1 * (-flow / (rho1 * v1) - area * vz / v1)
        zdot[k + 1] = scale * n * p2 * flow / (rho2 * p[V2])
        lift = (p1 - p[P_ATM]) * area
        fx, fy, fz = mul_vec(a0, -(p[0] * dx + p[6] * vx), -(p[1] * dy + p[7] * vy),
                             lift - (p[2] * dz + p[8] * vz))
        mx, my, mz = mul_vec(a0, -(p[3] * tx + p[9] * wx), -(p[4] * ty + p[10] * wy), -(p[5] * tz + p[11] * wz))
        o = out_row[e]
        apply_pair(i, j, o, xi, yi, zi, xj, yj, zj, fx, fy, fz, mx, my, mz, markers, bodies, elem_force, elem_torque)
        elem_values[o, 0] = p1 - p[P_ATM]
        elem_values[o, 1] = p2 - p[P_ATM]
        elem_values[o, 2] = flow
