"""Linearisation of an assembled system about an operating point by finite differences of the
generalised forces (the kernel modelkit.mbs.forces.evaluate that the time integration uses).

Coordinates x (LinearSystem's docstring): per free body the COM translation (global) and a
rotation increment theta in the body axes *of the operating instant*, applied as
R = R0 exp(theta) (`quat_rotate_increment`); then the modal coordinates. The axes of theta are
frozen at the operating instant, they do not turn with a spinning body, so a rotor is described
in non-rotating axes as in rotordynamics (Genta, Dynamics of Rotating Systems, ch. 4; ROSS).
With R = R0(t) exp(P(t) theta), P = R0(t)^T R0(t_op), the body-frame angular velocity is
omega = omega0 + P theta' to first order, so at the operating instant

    d(omega)/dt = omega0' + theta'' - omega0 x theta'.

The modal coordinates q of a flexible body live in its floating frame, which turns with the
spin; they are replaced by those of the deformation in the same frozen axes,
q = exp(-Omega t L) q~ (modelkit/linear/spin.py: L turns the mode shapes about the spin axis),
so that with T = Omega L on the modal columns of the spinning flexible bodies
q' = q~' - T q~ and q'' = q~'' - 2 T q~' + T^2 q~ at the operating instant. The Newton-Euler and
modal rows M u' = Q then read, with S = skew(omega0) on each body's rotation columns,

    M x'' + (D_u - M S - 2 M T) x' + (K - D_u T + M T^2) x + G z = B f,   z' = (E - F T) x + F x' + H z

(the kinematic terms folded exactly into D and K; element force outputs C_x - C_v T), and
`LinearSystem.state_space` and `dynamic_stiffness` need no extra term. The model is time
invariant, and its frequencies are those seen from the ground, for bodies that spin about an
axis of rotational symmetry (rigid rotors, Timoshenko shafts with their disks: the whirl of the
FFRF rotor of tests/test_rotor.py meets ROSS to 1e-5, tests/test_spin.py) with their elements
on the axis; for other spinning bodies it is the model of the operating instant
(`SpinningBody.axisymmetric` is False). Bodies at rest, and flexible bodies that do not spin (a
gear housing), are exact. Cyclic angles (a shaft free to turn) give zero columns of K:
rigid-body, zero-frequency modes.

    K = -dQ/dx, D_u = -dQ/du (with the gyroscopic terms of -omega x J omega), G = -dQ/dz,
    E = dz'/dx, F = dz'/du, H = dz'/dz, M the mass matrix of the time integration.

Central differences (error of order h^2), coloured over the body-element graph
(modelkit/solve/jacobian.py), with the step rule of modelkit/linear/probe.py. Inputs and
outputs: modelkit/linear/channels.py.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from modelkit.flex.invariants import skew
from modelkit.linear.channels import element_index, input_matrix, output_matrices
from modelkit.linear.linear_system import LinearSystem
from modelkit.linear.operating_point import OperatingPoint
from modelkit.linear.probe import KernelProbe
from modelkit.linear.spin import modal_turn_rate, spinning_bodies
from modelkit.mbs.assembly import KERNEL_GROUPS, Assembly
from modelkit.mbs.forces import ABSENT, Model
from modelkit.mbs.system import AnalysisInput, AnalysisOutput
from modelkit.solve.time_integration import mass_matrix_blocks

RIGID_NAMES = ("x", "y", "z", "rx", "ry", "rz")


def coordinate_names(assembly: Assembly) -> tuple[str, ...]:
    """"<body>.x|y|z|rx|ry|rz" of every free body, then "<body>.q<k>" of the modal coordinates."""
    names = [f"{path}.{c}" for path in assembly.body_paths for c in RIGID_NAMES]
    flex = assembly.flexible
    modal = [""] * assembly.n_modal
    for b, qo, n in zip(flex.body, flex.qo, flex.n):
        for k in range(int(n)):
            modal[int(qo) + k] = f"{assembly.body_paths[int(b)]}.q{k + 1}"
    return tuple(names + modal)


def _mass_matrix(kernel: KernelProbe) -> np.ndarray:
    kernel.at_position(kernel.x0)
    p = kernel.point
    m = np.zeros((kernel.n, kernel.n))
    for cols, block in mass_matrix_blocks(kernel.assembly, p.pos, p.quat, p.q, kernel.work):
        m[np.ix_(cols, cols)] = block
    return m


def _spin_matrix(point: OperatingPoint, n: int) -> np.ndarray:
    """S with d(u)/dt = x'' - S x' (skew(omega0) on each body's rotation columns)."""
    s = np.zeros((n, n))
    for b in range(point.pos.shape[0]):
        s[6 * b + 3:6 * b + 6, 6 * b + 3:6 * b + 6] = skew(point.u[6 * b + 3:6 * b + 6])
    return s


def linearize(assembly: Assembly, point: OperatingPoint, inputs: Sequence[AnalysisInput] = (),
              outputs: Sequence[AnalysisOutput] = ()) -> LinearSystem:
    """The linear model of `assembly` about `point` with the given inputs and outputs."""
    kernel = KernelProbe(assembly, point)
    n = kernel.n
    jx, jv = kernel.jacobians()
    mass = _mass_matrix(kernel)
    spinning = spinning_bodies(assembly, point)
    turn = modal_turn_rate(spinning, 6 * assembly.n_bodies, n)
    damping_u = -jv[:n, :n]
    cx, cv, ca, cz = output_matrices(kernel, outputs)
    element_rows = [k for k, o in enumerate(outputs) if o.element is not None]
    cx[element_rows] -= cv[element_rows] @ turn  # marker outputs are of the positions alone
    return LinearSystem(
        coordinates=coordinate_names(assembly), states=assembly.state_names(), mass=mass,
        damping=damping_u - mass @ (_spin_matrix(point, n) + 2.0 * turn),
        stiffness=-jx[:n, :n] - damping_u @ turn + mass @ turn @ turn, state_coupling=-jx[:n, n:],
        state_from_position=jx[n:, :n] - jv[n:, :n] @ turn, state_from_velocity=jv[n:, :n], state_rates=jx[n:, n:],
        inputs=tuple(i.name for i in inputs), input_matrix=input_matrix(kernel, inputs),
        outputs=tuple(o.name for o in outputs), output_position=cx, output_velocity=cv, output_acceleration=ca,
        output_state=cz, operating_point=point.label, spinning=spinning)


def without_element(model: Model, row: int) -> Model:
    """The model with element `row` taken out of its kernel group."""
    changes = {}
    for name in KERNEL_GROUPS:
        group = getattr(model, name)
        if group is ABSENT:
            continue
        keep = group[3] != row
        if not np.all(keep):
            changes[name] = tuple(arr[keep] for arr in group)
    return model._replace(**changes)


def element_stiffness(assembly: Assembly, point: OperatingPoint, element_path: str) -> np.ndarray:
    """The share (n, n) of one element in K (N/m, N/rad, N m/rad ...): K minus K without it, with
    the term -D_e T of its damping on the non-rotating modal coordinates of spinning flexible
    bodies (module docstring). The coupling of the element's own states (G, E, H) is not included."""
    e = element_index(assembly, element_path, "element stiffness")
    n = 6 * assembly.n_bodies + assembly.n_modal
    turn = modal_turn_rate(spinning_bodies(assembly, point), 6 * assembly.n_bodies, n)
    full_x, full_v = KernelProbe(assembly, point).jacobians()
    without_x, without_v = KernelProbe(assembly, point, without_element(assembly.model, e)).jacobians()
    return -(full_x[:n, :n] - without_x[:n, :n]) + (full_v[:n, :n] - without_v[:n, :n]) @ turn
