"""A tiny kit for the linear analyses: two masses in a chain along z on linear springs
(ground -k1- m1 -k2- m2), no gravity, so that M and K are the textbook 2-DOF matrices
(Ewins, Modal Testing: Theory, Practice and Application, 2nd ed., sec. 2.3). Scenario `chain2`
asks for the FRF of both masses per force on either mass, and for a spring force;
`chain2_shaken` is the same chain shaken at m2 in a time run, linearised at an instant of it."""

from __future__ import annotations

import numpy as np

from conftest import BASE_KIT  # the linear spring implementation, shared

M1, M2 = 2.0, 1.0  # kg
K1, K2 = 2.0e4, 1.0e4  # N/m
C1, C2 = 4.0, 2.0  # N s/m

KIT = {
    "components/mass/component.yaml": """
        kind: component
        schema: 1
        default: point
        markers:
          centre: {description: centre of mass}
        parameters:
          m: {unit: kg, default: 1 kg, min: 0.01 kg}
        """,
    "components/mass/point/implementation.yaml": """
        kind: implementation
        schema: 1
        bodies:
          body: {mass: =m, inertia: ["0.01 kg*m^2", "0.01 kg*m^2", "0.01 kg*m^2"]}
        markers:
          centre: {body: body}
        """,
    "components/spring/component.yaml": """
        kind: component
        schema: 1
        default: linear
        ports:
          a: {description: first end}
          b: {description: second end}
        parameters:
          k: {unit: N/m, default: 1000 N/m, min: 0 N/m}
          c: {unit: N*s/m, default: 0}
        """,
    "components/spring/linear/implementation.yaml": BASE_KIT["components/spring/linear/implementation.yaml"],
    "components/anchor/component.yaml": BASE_KIT["components/anchor/component.yaml"],
    "components/anchor/fixed/implementation.yaml": BASE_KIT["components/anchor/fixed/implementation.yaml"],
    "models/chain2.yaml": f"""
        kind: model
        schema: 1
        instances:
          anchor: {{component: anchor}}
          m1: {{component: mass, position: [0, 0, 1 m], parameters: {{m: {M1} kg}}}}
          m2: {{component: mass, position: [0, 0, 2 m], parameters: {{m: {M2} kg}}}}
          s1: {{component: spring, parameters: {{k: {K1} N/m, c: {C1} N*s/m}}}}
          s2: {{component: spring, parameters: {{k: {K2} N/m, c: {C2} N*s/m}}}}
        connections:
          s1.a: anchor.point
          s1.b: m1.centre
          s2.a: m1.centre
          s2.b: m2.centre
        """,
    "loadcases/free.yaml": """
        kind: loadcase
        schema: 1
        gravity: [0, 0, 0]
        """,
    "loadcases/shaken.yaml": """
        kind: loadcase
        schema: 1
        gravity: [0, 0, 0]
        excitations:
          shake:
            type: force
            marker: m2.centre
            parameters: {direction: [0, 0, 1], waveform: harmonic, amplitude: 10 N, frequency: 15 Hz}
        """,
    "scenarios/chain2_shaken.yaml": """
        kind: scenario
        schema: 1
        base: chain2
        loadcase: shaken
        solver: {t_end: 0.2 s, output_rate: 1000 Hz}
        analysis: {at: t=0.123 s}
        """,
    "scenarios/chain2.yaml": """
        kind: scenario
        schema: 1
        model: chain2
        loadcase: free
        solver: {t_end: 0.1 s}
        analysis:
          type: frf
          at: static
          fmin: 1 Hz
          fmax: 100 Hz
          df: 1 Hz
          inputs:
            f1: {marker: m1.centre, quantity: force, direction: [0, 0, 1]}
            f2: {marker: m2.centre, quantity: force, direction: [0, 0, 1]}
          outputs:
            x1: {marker: m1.centre, quantity: displacement, direction: [0, 0, 1]}
            x2: {marker: m2.centre, quantity: displacement, direction: [0, 0, 1]}
            a2: {marker: m2.centre, quantity: acceleration, direction: [0, 0, 1]}
            spring1: {element: s1.spring, quantity: force, direction: [0, 0, 1]}
        """,
}


def receptance(omega: float) -> np.ndarray:
    """The 2 x 2 receptance (m/N) of the chain with its viscous dampers: (K + i w C - w^2 M)^-1
    with K = [[k1 + k2, -k2], [-k2, k2]], C likewise, M = diag(m1, m2) (Ewins, eq. 2.40)."""
    k = np.array([[K1 + K2, -K2], [-K2, K2]])
    c = np.array([[C1 + C2, -C2], [-C2, C2]])
    m = np.diag([M1, M2])
    return np.linalg.inv(k + 1j * omega * c - omega ** 2 * m)

