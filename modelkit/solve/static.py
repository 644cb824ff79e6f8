"""Static equilibrium by Newton's method on the same kernels as the time integration.

Unknowns: body-pose increments (COM translation, body-frame rotation vector) and element states,
with all velocities zero; residual: the generalised forces Q and the state rates z'. Directions
that no element restrains (a shaft free to turn, a mass inside the gap of a stop, a rotor inside
its bearing clearance) make the Jacobian singular. Pseudo-transient continuation (Kelley & Keyes
1998, SIAM J. Numer. Anal. 35) adds M / tau^2 to it: for a small pseudo time step tau a body moves
as if released from rest under its load, so that it falls onto its stop or contact instead of
jumping through it; tau grows while the residual falls, which turns the iteration into Newton's
method near the equilibrium, and shrinks when a step runs into a stiff contact. Unknowns that nothing loads and nothing
restrains stay where they are.

Convergence: |residual| <= tolerance * scale, the scale being the larger of the weight of the bodies
and the norm of the element loads (forces in N and torques in N m of every element) at the start and
at the present iterate, as the time integration's round-off floor LOAD_ROUNDOFF * |element loads|
(modelkit/solve/gen_alpha.py): a body at rest between stiff elements carries a residual of about
k eps |x| however small its net force, so a fixed 1 N scale without gravity is below that floor.
Unloaded (no weight, springs at their free length) that scale is zero; then the iteration ends when
a Newton step moves no unknown by more than STEP_ROUNDOFF (|x|_max + 1 m), the round-off of the
positions, since the residual left is the round-off of the forces.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import spsolve

from modelkit.mbs.assembly import Assembly
from modelkit.mbs.forces import evaluate
from modelkit.mbs.rotations import quat_rotate_increment
from modelkit.solve.gen_alpha import LOAD_ROUNDOFF
from modelkit.solve.jacobian import build_graph, finite_difference


class EquilibriumError(RuntimeError):
    pass


FIRST_STEP = 1e-5  # m (rad) the first step moves the most loaded body under its load
GROWTH_LIMIT = 10.0  # a step may raise the residual by this factor before the pseudo time shrinks
STEP_ROUNDOFF = 100.0 * np.finfo(float).eps  # a Newton step below this times (|x| + 1 m) moves nothing


def static_equilibrium(assembly: Assembly, t: float = 0.0, max_iterations: int = 200,
                       tolerance: float = LOAD_ROUNDOFF) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """Positions, quaternions, modal coordinates and element states in equilibrium at time t;
    also the Newton iterations. `tolerance` is relative to the weight and the element loads
    (module docstring)."""
    nb_, nq = assembly.n_bodies, assembly.n_modal
    nu = 6 * nb_ + nq
    pos0, quat0, z0 = assembly.pos0.copy(), assembly.quat0.copy(), assembly.z0.copy()
    work = assembly.new_work()
    pos, quat = pos0.copy(), quat0.copy()
    u = np.zeros(nu)
    gen, zdot = np.zeros(nu), np.zeros(assembly.n_states)

    def apply(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rigid = x[: 6 * nb_].reshape(nb_, 6)
        pos[:] = pos0 + rigid[:, :3]
        for b in range(nb_):
            quat_rotate_increment(quat0[b], rigid[b, 3], rigid[b, 4], rigid[b, 5], quat[b])
        return x[6 * nb_:nu].copy(), z0 + x[nu:]

    def residual(x: np.ndarray, out: np.ndarray) -> None:
        q, z = apply(x)
        evaluate(t, pos, quat, q, u, z, assembly.model, work, gen, zdot)
        out[:nu] = gen
        out[nu:] = zdot

    def element_loads() -> float:
        """Norm of the element loads of the last evaluation (N and N m)."""
        return float(np.sqrt(np.sum(work.elem_force ** 2) + np.sum(work.elem_torque ** 2)))

    graph = build_graph(assembly)
    x = np.zeros(graph.n)
    r = np.zeros(graph.n)
    residual(x, r)
    start_loads = loads = element_loads()
    flex = assembly.flexible
    masses = assembly.model.mass.copy()
    inertias = assembly.model.inertia.copy()
    for f, b in enumerate(flex.body):
        masses[b], inertias[b] = flex.mass[f], flex.inertia[f]
    inertia_rows = np.concatenate([np.concatenate([[m, m, m], np.diag(j)]) for m, j in zip(masses, inertias)]
                                  + [np.ones(nq + assembly.n_states)])
    weight = float(np.abs(masses).sum() * np.linalg.norm(assembly.model.gravity))
    tau = 0.0  # s, pseudo time step: set from the first residual
    norm = float(np.linalg.norm(r))
    for iteration in range(max_iterations):
        scale = max(weight, start_loads, loads)
        if norm <= tolerance * scale:
            q, z = apply(x)
            return pos.copy(), quat.copy(), q, z, iteration
        jac = finite_difference(graph, x, residual, relative_step=1e-7).tocsc()
        magnitude = abs(jac)
        largest = float(magnitude.max()) if magnitude.nnz else 1.0
        if tau == 0.0:
            # the first step moves the most loaded body by about FIRST_STEP under its own load
            accel = np.abs(r) / inertia_rows
            tau = float(np.sqrt(FIRST_STEP / max(float(accel.max()), 1e-300)))
        # Unknowns that nothing loads and nothing restrains (a rotor's angle while its gears sit
        # in their backlash) stay where they are.
        idle = ((magnitude.max(axis=0).toarray().ravel() <= 1e-9 * largest)
                & (magnitude.max(axis=1).toarray().ravel() <= 1e-9 * largest)
                & (np.abs(r) <= tolerance * scale))
        free = np.nonzero(~idle)[0]
        trial = np.zeros_like(r)
        while True:
            shift = inertia_rows / tau ** 2 + 1e-9 * largest
            dx = np.zeros_like(r)
            dx[free] = spsolve((jac - sp.diags(shift))[free][:, free].tocsc(), r[free])
            if not np.all(np.isfinite(dx)):
                raise EquilibriumError("the static equilibrium has no solution: a body is not held by any element")
            residual(x - dx, trial)
            new_norm = float(np.linalg.norm(trial))
            if new_norm < GROWTH_LIMIT * norm or tau < 1e-12:
                break
            tau *= 0.25  # the step ran into a stiff contact: shorter pseudo time
        x -= dx
        r[:] = trial
        if new_norm <= norm and float(np.abs(dx).max()) <= STEP_ROUNDOFF * (float(np.abs(pos).max(initial=0.0)) + 1.0):
            # Newton no longer moves anything beyond the round-off of the positions: the residual
            # left is the round-off of the forces (an unloaded system, where the load scale is 0)
            q, z = apply(x)
            return pos.copy(), quat.copy(), q, z, iteration + 1
        loads = element_loads()  # the last evaluation was at the accepted x
        # the pseudo time doubles after each step that did not raise the residual (Newton's method in
        # the limit: the shift falls by 4 per step) and stays after one that raised it
        if new_norm <= norm:
            tau *= 2.0
        norm = new_norm
    raise EquilibriumError(f"no static equilibrium after {max_iterations} Newton iterations "
                           f"(residual {norm:.3g} N, tolerance {tolerance * max(weight, start_loads, loads):.3g} N)")
