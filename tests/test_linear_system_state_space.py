"""LinearSystem.state_space() checked against closed forms: the damped two-mass oscillator (built
with the default, empty input and output matrices), and a mass on a Maxwell element, whose element
state enters the output rows C and D."""

from __future__ import annotations

import math

import numpy as np

from modelkit.linear.linear_system import LinearSystem


def _two_masses(**extra) -> LinearSystem:
    # m1 on k1, c1 to ground, m2 on k2, c2 to m1 (Ewins, Modal Testing, sec. 2.3)
    m1, m2, k1, k2, c1, c2 = 2.0, 1.0, 4.0e4, 1.0e4, 8.0, 2.0
    return LinearSystem(("m1.z", "m2.z"), (), np.diag([m1, m2]), np.array([[c1 + c2, -c2], [-c2, c2]]),
                        np.array([[k1 + k2, -k2], [-k2, k2]]), np.zeros((2, 0)), np.zeros((0, 2)),
                        np.zeros((0, 2)), np.zeros((0, 0)), **extra)


def test_state_space_without_inputs_and_outputs() -> None:
    a, b, c, d = _two_masses().state_space()
    assert a.shape == (4, 4) and b.shape == (4, 0) and c.shape == (0, 4) and d.shape == (0, 0)
    # stiffness-proportional damping C = 2e-4 K: zeta_r = 1e-4 omega_r (Rayleigh damping, beta = 2e-4 s);
    # undamped omega^2 from det(K - omega^2 M) = 0: 2 w^4 - (5e4 + 2e4) w^2 + 4e4 * 1e4 = 0
    w2 = np.roots([2.0, -7.0e4, 4.0e8]).real
    expected = []
    for omega in np.sqrt(np.sort(w2)):
        zeta = 1e-4 * omega
        expected += [complex(-zeta * omega, s * omega * math.sqrt(1 - zeta ** 2)) for s in (1, -1)]
    eigen = np.linalg.eigvals(a)
    np.testing.assert_allclose(np.sort_complex(eigen), np.sort_complex(np.array(expected)), rtol=1e-10)


def test_state_space_with_an_input_and_an_acceleration_output() -> None:
    system = _two_masses(inputs=("f2",), input_matrix=np.array([[0.0], [1.0]]), outputs=("a2",),
                         output_position=np.zeros((1, 2)), output_velocity=np.zeros((1, 2)),
                         output_acceleration=np.array([[0.0, 1.0]]), output_state=np.zeros((1, 0)))
    a, b, c, d = system.state_space()
    omega = 2 * math.pi * 30.0
    # H = C (i w I - A)^-1 B + D against the direct solution -w^2 S(w)^-1 B of the same oscillator
    h = c @ np.linalg.solve(1j * omega * np.eye(4) - a, b) + d
    direct = -omega ** 2 * np.linalg.solve(system.dynamic_stiffness(omega), system.input_matrix)[1]
    np.testing.assert_allclose(h[0], direct, rtol=1e-10)
    # the acceleration of m2 under a force on m2 jumps by 1 / m2 (D = C_a M^-1 B)
    np.testing.assert_allclose(d, [[1.0]])


def test_state_space_of_a_maxwell_element_with_state_outputs() -> None:
    # A mass m on a spring k in series with a damper c (series_damper, one element state) to the
    # ground: the element's dynamic stiffness is S_e = k c i w / (k + c i w) (closed form of the
    # Maxwell element, e.g. Tschoegl, The Phenomenological Theory of Linear Viscoelastic Behavior,
    # 1989, ch. 3), so per force on the mass x = 1 / (S_e - w^2 m), its acceleration is -w^2 x and
    # the element's force on the mass (its `to` marker) is -S_e x. The acceleration and force
    # rows of C and D carry the element state (C_z - C_a M^-1 G).
    from dynamics_helpers import maxwell_oscillator
    from modelkit.linear.linearize import linearize
    from modelkit.linear.operating_point import static_point
    from modelkit.mbs.assembly import assemble
    from modelkit.mbs.system import AnalysisInput, AnalysisOutput

    k, c, mass = 2.0e4, 50.0, 1.0
    assembly = assemble(maxwell_oscillator(k, c, mass))
    linear = linearize(assembly, static_point(assembly), [AnalysisInput("f", "m.p", "force", (0, 0, 1))],
                       [AnalysisOutput("z", "displacement", (0, 0, 1), marker="m.p"),
                        AnalysisOutput("a", "acceleration", (0, 0, 1), marker="m.p"),
                        AnalysisOutput("F", "force", (0, 0, 1), element="sd")])
    assert linear.states == ("sd.z1",)
    a, b, c_out, d = linear.state_space()
    for omega in (1.0, 30.0, k / c, 1.0e4):
        element = k * c * 1j * omega / (k + c * 1j * omega)
        x = 1.0 / (element - omega ** 2 * mass)
        h = c_out @ np.linalg.solve(1j * omega * np.eye(a.shape[0]) - a, b) + d  # C (i w I - A)^-1 B + D
        np.testing.assert_allclose(h[:, 0], [x, -omega ** 2 * x, -element * x], rtol=1e-6)
