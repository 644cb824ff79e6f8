"""Lie-group generalised-alpha integrator with modified Newton, the whole step loop compiled.

Arnold & Brüls (2007), "Convergence of the generalized-alpha scheme for constrained mechanical
systems", Multibody Syst. Dyn. 18; Brüls, Cardona & Arnold (2012), Mech. Mach. Theory 48. With
unknown accelerations w_{n+1} (and rates of the element states):
    (1 - a_m) a_{n+1} + a_m a_n = (1 - a_f) w_{n+1} + a_f w_n
    Delta = u_n + h (1/2 - beta) a_n + h beta a_{n+1}
    x_{n+1} = x_n + h Delta_x,  R_{n+1} = R_n exp(h Delta_theta)  (body-frame rotation increment)
    u_{n+1} = u_n + h (1 - gamma) a_n + h gamma a_{n+1}
and the residual M w_{n+1} - Q(t_{n+1}, x_{n+1}, u_{n+1}) = 0 (element states: w_z - z' = 0).
Coefficients from the spectral radius rho_inf (Chung & Hulbert 1993).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from modelkit.mbs.flexible import mass_times
from modelkit.mbs.forces import Model, Work, evaluate
from modelkit.mbs.rotations import JIT, quat_rotate_increment
from modelkit.solve.sparse_lu import column_update, solve as lu_solve


def coefficients(rho_inf: float) -> np.ndarray:
    """[alpha_m, alpha_f, gamma, beta] for spectral radius rho_inf in [0, 1]."""
    alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0)
    alpha_f = rho_inf / (rho_inf + 1.0)
    gamma = 0.5 + alpha_f - alpha_m
    beta = 0.25 * (gamma + 0.5) ** 2
    return np.array([alpha_m, alpha_f, gamma, beta])


def new_stats() -> np.ndarray:
    """The `stats` array of `integrate` before the first call: nothing counted, the contraction
    rate not known (theta = 1), no allowance of extra iterations set (infinite)."""
    stats = np.zeros(9)
    stats[5], stats[8] = 1.0, np.inf
    return stats


@nb.njit(**JIT)
def trial_state(w: np.ndarray, w_n: np.ndarray, a_n: np.ndarray, pos_n: np.ndarray, quat_n: np.ndarray,
                q_n: np.ndarray, u_n: np.ndarray, z_n: np.ndarray, c: np.ndarray, h: float, a: np.ndarray,
                pos: np.ndarray, quat: np.ndarray, q: np.ndarray, u: np.ndarray, z: np.ndarray) -> None:
    """State at t_{n+1} for the trial unknowns w (accelerations of bodies and modal coordinates,
    then element-state rates)."""
    alpha_m, alpha_f, gamma, beta = c[0], c[1], c[2], c[3]
    nu = u_n.shape[0]
    nb6 = nu - q_n.shape[0]
    for k in range(w.shape[0]):
        a[k] = (alpha_f * w_n[k] - alpha_m * a_n[k] + (1.0 - alpha_f) * w[k]) / (1.0 - alpha_m)
    for k in range(nu):
        u[k] = u_n[k] + h * ((1.0 - gamma) * a_n[k] + gamma * a[k])
    for k in range(z_n.shape[0]):
        z[k] = z_n[k] + h * ((1.0 - gamma) * a_n[nu + k] + gamma * a[nu + k])
    for k in range(q_n.shape[0]):
        i = nb6 + k
        q[k] = q_n[k] + h * (u_n[i] + h * ((0.5 - beta) * a_n[i] + beta * a[i]))
    for b in range(pos_n.shape[0]):
        k = 6 * b
        d0 = h * (u_n[k] + h * ((0.5 - beta) * a_n[k] + beta * a[k]))
        d1 = h * (u_n[k + 1] + h * ((0.5 - beta) * a_n[k + 1] + beta * a[k + 1]))
        d2 = h * (u_n[k + 2] + h * ((0.5 - beta) * a_n[k + 2] + beta * a[k + 2]))
        pos[b, 0] = pos_n[b, 0] + d0
        pos[b, 1] = pos_n[b, 1] + d1
        pos[b, 2] = pos_n[b, 2] + d2
        t0 = h * (u_n[k + 3] + h * ((0.5 - beta) * a_n[k + 3] + beta * a[k + 3]))
        t1 = h * (u_n[k + 4] + h * ((0.5 - beta) * a_n[k + 4] + beta * a[k + 4]))
        t2 = h * (u_n[k + 5] + h * ((0.5 - beta) * a_n[k + 5] + beta * a[k + 5]))
        quat_rotate_increment(quat_n[b], t0, t1, t2, quat[b])


@nb.njit(inline="always", **JIT)  # numba-IR inlined into step_residual: one library less to link and optimise
def residual(t: float, w: np.ndarray, pos: np.ndarray, quat: np.ndarray, q: np.ndarray, u: np.ndarray,
             z: np.ndarray, model: Model, work: Work, gen: np.ndarray, zdot: np.ndarray, out: np.ndarray) -> None:
    """out = M w - Q (bodies and modal coordinates) and w_z - z' (element states) at the state."""
    evaluate(t, pos, quat, q, u, z, model, work, gen, zdot)
    mass, inertia = model.mass, model.inertia
    for b in range(mass.shape[0]):
        k = 6 * b
        out[k] = mass[b] * w[k] - gen[k]
        out[k + 1] = mass[b] * w[k + 1] - gen[k + 1]
        out[k + 2] = mass[b] * w[k + 2] - gen[k + 2]
        j = inertia[b]
        for r in range(3):
            out[k + 3 + r] = j[r, 0] * w[k + 3] + j[r, 1] * w[k + 4] + j[r, 2] * w[k + 5] - gen[k + 3 + r]
    nu = gen.shape[0]
    nb6 = 6 * mass.shape[0]
    for k in range(nb6, nu):
        out[k] = -gen[k]
    if isinstance(model.flexible, tuple):  # ABSENT without flexible bodies (pruned at compile time)
        mass_times(model.flexible[0], q, work.bodies.rot, w, out, nb6)
    for k in range(zdot.shape[0]):
        out[nu + k] = w[nu + k] - zdot[k]


@nb.njit(**JIT)
def step_residual(t: float, w: np.ndarray, w_n: np.ndarray, a_n: np.ndarray, pos_n: np.ndarray,
                  quat_n: np.ndarray, q_n: np.ndarray, u_n: np.ndarray, z_n: np.ndarray, c: np.ndarray, h: float,
                  model: Model, work: Work, scratch: tuple, out: np.ndarray) -> None:
    """Residual of one step as a function of the unknowns w (used for the iteration matrix)."""
    a, pos, quat, q, u, z, gen, zdot = scratch
    trial_state(w, w_n, a_n, pos_n, quat_n, q_n, u_n, z_n, c, h, a, pos, quat, q, u, z)
    residual(t, w, pos, quat, q, u, z, model, work, gen, zdot, out)


@nb.njit(**JIT)
def _norm(x: np.ndarray) -> float:
    total = 0.0
    for k in range(x.shape[0]):
        total += x[k] * x[k]
    return math.sqrt(total)


# Round-off floor of the residual relative to the element loads: a body at rest between stiff
# elements (a wheel on its rails, 1e9 N/m at offsets of 0.5 m) carries a residual of k eps L, about
# 1e-7 N, however small its net force, so the step is converged at 1e-10 of the element loads.
LOAD_ROUNDOFF = 1e-10
# A force computed from positions of magnitude |x| carries a round-off of about k |x| eps per
# element; a few elements meet on a body.
POSITION_ROUNDOFF = 4.0


@nb.njit(**JIT)
def _load_norm(loads: np.ndarray) -> float:
    total = 0.0
    for e in range(loads.shape[0]):
        for k in range(3):
            total += loads[e, k] * loads[e, k]
    return math.sqrt(total)


@nb.njit(**JIT)
def _store(out: np.ndarray, x: np.ndarray) -> None:
    """out[...] = x for C-contiguous arrays of the same size (a flat loop compiles faster than
    numpy's broadcasting assignment)."""
    flat_out, flat_x = out.reshape(-1), x.reshape(-1)
    for k in range(flat_x.shape[0]):
        flat_out[k] = flat_x[k]


@nb.njit(**JIT)
def integrate(t0: float, n_steps: int, h: float, c: np.ndarray, pos: np.ndarray, quat: np.ndarray,
              q: np.ndarray, u: np.ndarray, z: np.ndarray, w: np.ndarray, a: np.ndarray, model: Model,
              work: Work, scratch: tuple, factors: tuple, tol: float, atol: float, max_iter: int, slow_iter: int, out_every: int,
              out_time: np.ndarray, out_pos: np.ndarray, out_quat: np.ndarray, out_q: np.ndarray,
              out_u: np.ndarray, out_w: np.ndarray, out_z: np.ndarray, out_force: np.ndarray,
              out_torque: np.ndarray, out_values: np.ndarray, out_exc: np.ndarray, stats: np.ndarray) -> int:
    """Take up to n_steps steps from t0, writing every out_every-th state into the out_ buffers.

    Returns the number of steps done (>= 0), or -(steps done + 1) when Newton did not converge in
    max_iter iterations with the present factors (the caller refreshes them and calls again).
    A step that converges but needs slow_iter iterations or more ends the call after it
    (stats[4] = 1), so that the caller refreshes the factors before they fail; so does the step at
    which the iterations beyond one per step, counted since the factors were made (stats[7]),
    reach the allowance stats[8]: the caller sets it to the cost of a refresh in iterations, so
    that the iterations an ageing matrix costs never exceed what a new one would have cost
    (the rule of renting skis until their price is spent).
    Newton starts from the linear extrapolation 2 w_n - w_{n-1} of the unknowns (from w_n in the
    first step of a call) and stops when |R| <= tol * max(|R_0|, |Q|), |R| <= LOAD_ROUNDOFF
    |element loads| or |R| <= atol sqrt(n) (atol per row: the caller's round-off floor).
    factors: the LU arrays of the iteration matrix (sparse_lu.Factors.arrays), the columns,
    Z and inverse capacitance matrix of a low-rank update of those columns (sparse_lu.column_update;
    no columns: none).
    Between output samples a step also ends after a correction whose residual, predicted from the
    contraction rate theta of the iteration matrix, is within the limit (theta |R_k| <= limit,
    the test of CVODE: Hindmarsh et al. 2005, ACM TOMS 31, sec. 2.1), without evaluating the
    residual again; theta is measured wherever a step takes two residuals, so at least at every
    output sample, whose state is always a checked one. theta = 1 (the caller's value after a
    refresh of the factors) turns the prediction off until it is measured.
    stats: [Newton iterations, steps, outputs written, last residual norm, slow-convergence flag,
    theta, steps ended by the prediction, extra iterations, their allowance].
    """
    lu, columns, z_update, capacitance_inv = factors
    n = w.shape[0]
    y_update, s_update = np.zeros(columns.shape[0]), np.zeros(columns.shape[0])
    # pos, quat, u, z and a hold the state at t_n during a step and are only overwritten once the
    # step has converged, so a failed step leaves them (and w, restored from w_n) at t_n.
    w_n = w.copy()
    w_prev = w.copy()  # the unknowns of the step before, for the linear predictor
    have_prev = False
    res = np.zeros(n)
    dw = np.zeros(n)
    tmp = np.zeros(n)
    a_new, pos_t, quat_t, q_t, u_t, z_t, gen, zdot = scratch
    elem_force, elem_torque, elem_values, exc_values = work.elem_force, work.elem_torque, work.elem_values, work.exc_values
    n_out = int(stats[2])
    for step in range(n_steps):
        t = t0 + (step + 1) * h
        _store(w_n, w)
        if have_prev:
            for k in range(n):
                w[k] = 2.0 * w_n[k] - w_prev[k]
        # One call site of the residual: each call site inlines the whole force evaluation into
        # this function, which doubles its compile time.
        iterations = -1
        limit = 0.0
        r_before = 0.0
        output_step = (int(stats[1]) + 1) % out_every == 0
        while True:
            step_residual(t, w, w_n, a, pos, quat, q, u, z, c, h, model, work, scratch, res)
            r = _norm(res)
            if iterations < 0:
                # Converged when the residual is small against the first residual of the step or
                # against the generalised forces themselves (a step that starts almost converged),
                # at the round-off floor of the element loads (a system at rest), or absolutely.
                limit = max(tol * max(r, _norm(gen)), LOAD_ROUNDOFF * _load_norm(elem_force))
                iterations = 0
            else:
                stats[5] = max(r / r_before, 0.3 * stats[5])
            if r <= limit or r <= atol * math.sqrt(n):
                break
            if iterations == max_iter or not math.isfinite(r):
                _store(w, w_n)
                stats[3] = r
                return -(step + 1)
            lu_solve(lu, res, dw, tmp)
            if columns.shape[0]:
                column_update(columns, z_update, capacitance_inv, dw, y_update, s_update)
            for k in range(n):
                w[k] -= dw[k]
            iterations += 1
            r_before = r
            if not output_step and stats[5] * r <= limit:
                trial_state(w, w_n, a, pos, quat, q, u, z, c, h, a_new, pos_t, quat_t, q_t, u_t, z_t)
                stats[6] += 1
                break
        stats[0] += iterations
        stats[1] += 1
        _store(w_prev, w_n)
        have_prev = True
        if iterations > 1:
            stats[7] += iterations - 1
        slow = iterations >= slow_iter or stats[7] >= stats[8]
        _store(pos, pos_t)
        _store(quat, quat_t)
        _store(q, q_t)
        _store(u, u_t)
        _store(z, z_t)
        _store(a, a_new)
        if (int(stats[1]) % out_every) == 0 and n_out < out_time.shape[0]:
            out_time[n_out] = t
            _store(out_pos[n_out], pos)
            _store(out_quat[n_out], quat)
            _store(out_force[n_out], elem_force)
            _store(out_torque[n_out], elem_torque)
            _store(out_values[n_out], elem_values)
            _store(out_q[n_out], q)
            _store(out_u[n_out], u)
            _store(out_w[n_out], w)
            _store(out_z[n_out], z)
            _store(out_exc[n_out], exc_values)
            n_out += 1
            stats[2] = n_out
            if n_out == out_time.shape[0]:
                stats[4] = 1.0 if slow else 0.0
                return step + 1
        if slow:
            stats[4] = 1.0
            return step + 1
    return n_steps
