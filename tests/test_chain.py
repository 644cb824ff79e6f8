"""The bundled hanging-chain scenario against Exudyn's published result and the exact solution.

Model: ../shared/bench/exudyn_chain.py (docstring) — 10 steel cubes (62.8 kg, J = m a^2/6,
a = 0.2 m) hanging at 0.25 m spacing on 6-DOF spring-dampers (K = 1e7 N/m, 1e5 N m/rad;
D = 1e3 N s/m, 10 N m s/rad), gravity 9.81 m/s^2, F = 1000 N sin(2 pi 50 t) axially on the last
body, 1 s from the static equilibrium, generalised-alpha rho_inf = 0.9 at h = 1e-4 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.solve.time_integration import integrator

KIT = Path(__file__).resolve().parents[1]
N, SPACING, MASS, KT, DT = 10, 0.25, 7850 * 0.2**3, 1e7, 1e3

# ../shared/bench/README.md, table "z of last body at t = 1 s (axial, total)", N = 10, Exudyn 1.13.6
EXUDYN_Z_LAST = -3.405445669e-3


def exact_axial_displacement(t: float) -> float:
    """z displacement of the last body at t, exact solution of the (exactly linear) axial chain.

    Axial motion only stretches the springs, so the chain is N masses in series, x'' = -M^-1
    (K x + D x') + g + F(t) e_N / m; solved by the matrix exponential of the system augmented
    with the harmonic oscillator that generates sin(w t) (as baseline_scipy_chain.py does).
    """
    k = np.zeros((N, N))
    for j in range(N):  # spring j between body j-1 (or the ground) and body j
        k[j, j] += KT
        if j > 0:
            k[j - 1, j - 1] += KT
            k[j - 1, j] -= KT
            k[j, j - 1] -= KT
    d = k * (DT / KT)
    w = 2 * math.pi * 50.0
    # state: [x (N), v (N), s, c] with s = sin(w t), c = cos(w t); x measured from the static sag
    a = np.zeros((2 * N + 2, 2 * N + 2))
    a[:N, N:2 * N] = np.eye(N)
    a[N:2 * N, :N] = -k / MASS
    a[N:2 * N, N:2 * N] = -d / MASS
    a[2 * N - 1, 2 * N] = 1000.0 / MASS
    a[2 * N, 2 * N + 1] = w
    a[2 * N + 1, 2 * N] = -w
    z0 = np.zeros(2 * N + 2)
    z0[2 * N + 1] = 1.0
    dynamic = (sla.expm(a * t) @ z0)[N - 1]
    static = -(MASS * 9.81 / KT) * sum(N - j for j in range(N))  # sag of the last body
    return static + dynamic


@pytest.fixture(scope="module")
def axial_run():
    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios["chain_axial"])
    assembly = assemble(system)
    integ = integrator(assembly, system.solver)
    chunks = list(integ.chunks(system.solver.t_end))
    t = np.concatenate([c.time for c in chunks])
    z = np.concatenate([c.pos[:, N - 1, 2] for c in chunks]) + N * SPACING
    return t, z, integ.stats


def test_chain_agrees_with_exudyn_and_the_exact_solution(axial_run) -> None:
    t, z, stats = axial_run
    assert t[-1] == pytest.approx(1.0)
    # the static sag is 3.39 mm of the 3.41 mm: the dynamic part alone (17 um at 1 s) agrees with
    # Exudyn's (same scheme and step) within 1e-5 of itself
    static = exact_axial_displacement(0.0)
    assert z[-1] - static == pytest.approx(EXUDYN_Z_LAST - static, rel=1e-5)
    assert z[-1] == pytest.approx(exact_axial_displacement(1.0), rel=1e-3)
    # and with the exact solution within 1 % at a few instants
    for instant in (0.25, 0.5, 0.75):
        k = int(round(instant * 1e4))
        assert z[k] - static == pytest.approx(exact_axial_displacement(t[k]) - static, rel=1e-2, abs=1e-7)
    # a linear problem: modified Newton with one iteration matrix converges in one iteration
    assert stats.newton_iterations == stats.steps and stats.jacobian_updates == 1
