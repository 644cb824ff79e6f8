"""Time integration of an assembled system: the compiled generalised-alpha path and the BDF path.

Both deliver the solution at a fixed output rate as `Chunk`s, so the writer and the progress
display do not care which integrator ran. Generalised-alpha shortens the step so that a whole
number of steps fits one output period; BDF (scipy solve_ivp, variable step) is interpolated
onto the output grid by its dense output.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from modelkit.mbs.assembly import Assembly
from modelkit.mbs.flexible import mass_times
from modelkit.mbs.forces import N_VALUES, evaluate
from modelkit.mbs.system import SolverSettings
from modelkit.solve import gen_alpha
from modelkit.solve.gen_alpha import POSITION_ROUNDOFF
from modelkit.solve.jacobian import build_graph, finite_difference
from modelkit.solve.sparse_lu import factor, lumped, smallest_entries, solve_columns, sparsest_ordering
from modelkit.solve.static import static_equilibrium


def no_update(n: int) -> tuple:
    """The column-update part of gen_alpha.integrate's factors for factors without an update."""
    return np.zeros(0, dtype=np.int64), np.zeros((n, 0)), np.zeros((0, 0))


class SolverFailure(RuntimeError):
    """The integrator could not continue: where (time) and why, with the elements to look at."""

    def __init__(self, message: str, time_s: float) -> None:
        super().__init__(message)
        self.time = time_s


@dataclass
class Chunk:
    """Output samples: time (k,), body states, accelerations, element loads, excitation values."""

    time: np.ndarray
    pos: np.ndarray  # (k, nb, 3) m: COM of rigid bodies, frame origin of flexible ones
    quat: np.ndarray  # (k, nb, 4)
    q: np.ndarray  # (k, nq) modal coordinates of the flexible bodies
    u: np.ndarray  # (k, 6 nb + nq): velocity (global), angular velocity (body frame); modal velocities
    w: np.ndarray  # (k, 6 nb + nq + nz): accelerations, then element state rates
    z: np.ndarray  # (k, nz)
    force: np.ndarray  # (k, ne, 3) N, global, on the `to` marker
    torque: np.ndarray  # (k, ne, 3) N m, global, on the `to` marker
    values: np.ndarray  # (k, ne, N_VALUES) internal quantities of the elements
    excitation: np.ndarray  # (k, nx)


@dataclass
class Statistics:
    steps: int = 0
    newton_iterations: int = 0
    predicted_steps: int = 0  # steps that ended on the predicted residual (gen_alpha.integrate)
    jacobian_updates: int = 0
    full_jacobian_updates: int = 0  # of those, with the modal columns of flexible bodies differenced too
    static_iterations: int = 0
    subdivided_steps: int = 0  # substep sizes tried where Newton failed on a full step
    step_size: float = 0.0
    compile_time: float = 0.0
    wall_time: float = 0.0
    extra: dict = field(default_factory=dict)


def initial_state(assembly: Assembly, settings: SolverSettings, stats: Statistics):
    """Initial pos, quat, q, u, z (static: the equilibrium poses, modal coordinates and states)."""
    if settings.initial == "static":
        pos, quat, q, z, stats.static_iterations = static_equilibrium(assembly)
        return pos, quat, q, assembly.u0.copy(), z
    return assembly.pos0.copy(), assembly.quat0.copy(), assembly.q0, assembly.u0.copy(), assembly.z0.copy()


def mass_matrix_blocks(assembly: Assembly, pos, quat, q, work) -> list[tuple[np.ndarray, np.ndarray]]:
    """(columns, dense M) of every free body at the state: 6 x 6 for rigid bodies, 6 + n for
    flexible ones (from the compiled M(q) w product)."""
    nb6 = 6 * assembly.n_bodies
    n = nb6 + assembly.n_modal
    model = assembly.model
    blocks = []
    flexible = set(int(b) for b in assembly.flexible.body)
    for b, cols in enumerate(assembly.node_columns()):
        if b not in flexible:
            m = np.zeros((6, 6))
            m[:3, :3] = model.mass[b] * np.eye(3)
            m[3:, 3:] = model.inertia[b]
            blocks.append((cols, m))
            continue
        m = np.zeros((cols.size, cols.size))
        for i, c in enumerate(cols):
            unit, out = np.zeros(n), np.zeros(n)
            unit[c] = 1.0
            mass_times(assembly.flexible, q, work.bodies.rot, unit, out, nb6)
            m[:, i] = out[cols]
        blocks.append((cols, m))
    return blocks


def consistent_accelerations(assembly: Assembly, t: float, pos, quat, q, u, z, work) -> np.ndarray:
    """w with M w = Q and w_z = z' at the given state (M block-diagonal per body)."""
    nb6, nz = 6 * assembly.n_bodies, assembly.n_states
    gen, zdot = np.zeros(nb6 + assembly.n_modal), np.zeros(nz)
    evaluate(t, pos, quat, q, u, z, assembly.model, work, gen, zdot)
    w = np.zeros(gen.size + nz)
    for cols, m in mass_matrix_blocks(assembly, pos, quat, q, work):
        w[cols] = np.linalg.solve(m, gen[cols])
    w[gen.size:] = zdot
    return w


def _blame(assembly: Assembly, res: np.ndarray) -> str:
    """The body with the largest residual and the elements attached to it."""
    if assembly.n_bodies == 0:
        return "no free body"
    per_body = [float(np.abs(res[cols]).max()) for cols in assembly.node_columns()]
    b = int(np.argmax(per_body))
    attached = [p for p, ends in zip(assembly.element_paths, assembly.element_bodies) if b in ends]
    near = f"; elements on it: {', '.join(attached[:6])}" if attached else ""
    return f"largest residual at body '{assembly.body_paths[b]}'{near}"


class GenAlpha:
    """Fixed-step generalised-alpha with modified Newton; factors refreshed only when needed."""

    max_iterations = 8
    # Newton iterations of a converged step after which the factors are refreshed
    slow_iterations = 6
    # Forward differences for the iteration matrix: the bundled runs need exactly as many Newton
    # iterations and updates as with central ones (drive_unit_runup: 4.15 per step, 44 updates)
    # at half the evaluations per update.
    central_differences = False
    # Off-diagonal entries of the iteration matrix dropped before factoring, as a fraction of the
    # diagonal per row (sparse_lu.smallest_entries, lumped), when its full factors hold more than
    # DENSE_FACTORS entries per row (flexible bodies' dense modal blocks; decided at the first
    # factorisation; the entries to drop are chosen at each full refresh and kept for the partial
    # ones, and the factors' ordering is chosen anew when they change). Only couplings between
    # modal coordinates are dropped: those of rigid bodies to the modes of the body they sit on (a
    # shaft's bearings on a housing) are small entry by entry but act together. Once all couplings
    # among a body's modes are dropped, its modes are independent columns of the factors, which
    # the solve takes as dense blocks (sparse_lu). Measured on the elastic ride 0.05 s after the
    # start (frame and housings elastic, 496 unknowns, full torque; spectral radius of
    # I - A A~^-1, which bounds the contraction of modified Newton): dropped within 0.03 of the
    # diagonal, values in L + U 62k, radius 0.015; within 0.3, every modal coupling dropped, 45k
    # (36k of them in dense blocks), 0.08; the ride's steps take 1.03-1.08 Newton iterations either
    # way, the solve is 3x faster. Couplings larger than that (a spinning flexible rotor's
    # gyroscopic ones) stay. The rigid ride (27 entries per row) and a linear chain (3 per row)
    # keep their exact matrix.
    drop_tolerance = 0.3
    DENSE_FACTORS = 50
    # A refresh after slow convergence differences only the columns of the rigid bodies and
    # element states (where gear meshes and bearings make the matrix stale) and keeps the modal
    # columns of the flexible bodies (their modal mass and stiffness are constant): a few dozen
    # evaluations instead of one per modal coordinate. Every FULL_REFRESH-th refresh, after a
    # failure with partly fresh factors and for substeps, all columns are differenced.
    FULL_REFRESH = 10
    # Between those refreshes, up to COLUMN_UPDATES updates of only the columns of the bodies that
    # carry gear meshes and rolling bearings (`_column_update`: a third of a partial refresh's
    # cost), where the matrix ages fastest (docs/solver-accuracy.md).
    COLUMN_UPDATES = 8

    def __init__(self, assembly: Assembly, settings: SolverSettings, newton_atol: float = 1e-10) -> None:
        self.assembly = assembly
        self.settings = settings
        period = 1.0 / settings.output_rate
        self.steps_per_output = max(1, math.ceil(period / settings.step - 1e-9))
        self.h = period / self.steps_per_output
        self.c = gen_alpha.coefficients(settings.rho_inf)
        self.tol, self.atol = settings.rtol, newton_atol  # Newton: |R| <= rtol max(|R_0|, |Q|)
        self.stats = Statistics(step_size=self.h)
        self.ordering: np.ndarray | None = None  # column permutation of the LU factors, chosen at the first factorisation
        self.sparsify = False  # factor the sparsified iteration matrix (decided at the first factorisation)
        a = assembly
        nb6 = 6 * a.n_bodies
        # diagonal of the mass matrix on the rows of the rigid bodies (0 elsewhere: there the
        # stiffness estimate below is not taken)
        self._mass_diagonal = np.zeros(nb6 + a.n_modal + a.n_states)
        for b in range(a.n_bodies):
            if a.model.mass[b] > 0.0:
                self._mass_diagonal[6 * b:6 * b + 3] = a.model.mass[b]
                self._mass_diagonal[6 * b + 3:6 * b + 6] = np.diag(a.model.inertia[b])
        self._stiffness_scale = 0.0  # N/m: the largest stiffness on a body row, from the last iteration matrix
        self._matrix: sp.csc_matrix | None = None  # the last iteration matrix for the step h (before sparsifying)
        self._partial_updates = 0  # since the last full one
        self._loop_seconds = 0.0  # wall time in the compiled step loop
        self._refresh_seconds: dict[str, float] = {}  # wall time of the last refresh of each kind
        self._ordering_seconds = 0.0  # of the present refresh: choosing the factors' ordering (once per pattern)
        self._column_updates = 0  # since the last refresh of the whole matrix
        self._varying_columns = np.zeros(0, dtype=np.int64)  # of the bodies with gear meshes and rolling bearings
        self._lu: tuple = ()  # LU arrays of the last factored matrix for the step h, and that matrix
        self._factored: sp.csc_matrix | None = None
        self._dropped = np.zeros(0, dtype=bool)  # entries of the iteration matrix left out of its factors
        self._modal_rows = np.zeros(nb6 + a.n_modal + a.n_states, dtype=bool)  # where entries may be dropped
        self._modal_rows[nb6:nb6 + a.n_modal] = True

    def _scratch(self) -> tuple:
        a = self.assembly
        nu = 6 * a.n_bodies + a.n_modal
        return (np.zeros(nu + a.n_states), np.zeros((a.n_bodies, 3)), np.zeros((a.n_bodies, 4)), np.zeros(a.n_modal),
                np.zeros(nu), np.zeros(a.n_states), np.zeros(nu), np.zeros(a.n_states))

    def _new_factors(self, stats_arr: np.ndarray, kind: str, *args, **kwargs) -> tuple:
        """New factors (`kind`: "columns" - `_column_update` -, "partial" or "full" - `_factors`),
        and the step loop's account of them (gen_alpha.integrate, stats): the contraction rate not
        known yet, no extra iterations so far, and as their allowance the cost of the next
        refresh in Newton iterations of this run."""
        started = time.perf_counter()
        self._ordering_seconds = 0.0
        factors = self._column_update(*args) if kind == "columns" else self._factors(*args, partial=kind == "partial", **kwargs)
        # the refreshes after this one reuse its ordering: its price is left out of theirs
        self._refresh_seconds[kind] = time.perf_counter() - started - self._ordering_seconds
        self._column_updates = self._column_updates + 1 if kind == "columns" else 0
        stats_arr[5], stats_arr[7] = 1.0, 0.0
        stats_arr[8] = self._allowance(kind)
        return factors

    def _allowance(self, kind: str) -> float:
        """The price of the next refresh in Newton iterations of this run (after a refresh of
        `kind`); infinite until the step loop has timed an iteration."""
        cost = self._refresh_seconds.get(self._next_refresh(), self._refresh_seconds[kind])
        iterations = self.stats.newton_iterations
        return cost / (self._loop_seconds / iterations) if iterations and self._loop_seconds > 0.0 else np.inf

    def _next_refresh(self) -> str:
        """The kind of refresh that slow convergence calls for next."""
        if self._varying_columns.size and self._column_updates < self.COLUMN_UPDATES:
            return "columns"
        return "partial" if self._partial_updates + 1 < self.FULL_REFRESH else "full"

    def _residual(self, t, w, a_n, state, work, scratch, h: float):
        """The step residual as a function of the unknowns (f(x, out)) and the smallest finite-
        difference step of the iteration matrix."""
        c, model = self.c, self.assembly.model
        w_n = w.copy()
        pos, quat, q, u, z = state

        def f(x: np.ndarray, out: np.ndarray) -> None:
            gen_alpha.step_residual(t + h, x, w_n, a_n, pos, quat, q, u, z, c, h, model, work, scratch, out)

        # Perturb the accelerations so that positions move by about 1e-8 m (h^2 beta c dw): small
        # against any deformation, large against round-off of the forces.
        alpha_m, alpha_f, _, beta = self.c
        return f, 1e-8 / (h * h * beta * (1.0 - alpha_f) / (1.0 - alpha_m)) * 1e6

    def _column_update(self, t, w, a_n, state, work, scratch, graph) -> tuple:
        """The factors of the last refresh with a low-rank update of the columns of the bodies that
        carry gear meshes and rolling bearings, differenced anew at the state (sparse_lu.column_update):
        their stiffness changes within a revolution, the rest of the matrix ages slowly."""
        f, minimum_step = self._residual(t, w, a_n, state, work, scratch, self.h)
        matrix = finite_difference(graph, w, f, relative_step=1e-6, central=self.central_differences,
                                   minimum_step=minimum_step, previous=self._matrix, colours=graph.varying_colours)
        self.stats.jacobian_updates += 1
        cols = self._varying_columns
        change = np.ascontiguousarray((matrix[:, cols] - self._factored[:, cols]).toarray())
        z = np.zeros_like(change)
        solve_columns(self._lu, change, z)
        return (self._lu, cols, z, np.linalg.inv(np.eye(cols.size) + z[cols, :]))

    def _factors(self, t, w, a_n, state, work, scratch, graph, h: float | None = None, partial: bool = False) -> tuple:
        """LU factors of the iteration matrix d(step residual)/d(w) at the state, for step h;
        `partial`: keep the modal columns of the last matrix for the step h (FULL_REFRESH)."""
        h = self.h if h is None else h
        previous = self._matrix if partial and h == self.h and graph.rigid_colours != graph.colours else None
        f, minimum_step = self._residual(t, w, a_n, state, work, scratch, h)
        alpha_m, alpha_f, _, beta = self.c
        matrix = finite_difference(graph, w, f, relative_step=1e-6, central=self.central_differences,
                                   minimum_step=minimum_step, previous=previous)
        self.stats.jacobian_updates += 1
        if previous is None:
            self.stats.full_jacobian_updates += 1
        self._partial_updates = 0 if previous is None else self._partial_updates + 1
        if h == self.h:
            self._matrix = matrix
        rows = self._mass_diagonal > 0.0
        position_per_w = h * h * beta * (1.0 - alpha_f) / (1.0 - alpha_m)
        if np.any(rows):
            diagonal = matrix.diagonal()[rows]
            self._stiffness_scale = float(np.max(np.abs(diagonal - self._mass_diagonal[rows]))) / position_per_w
        try:
            reorder = self.ordering is None
            if reorder:  # once per run: whether the factors of the whole matrix are too dense
                started = time.perf_counter()
                full = factor(matrix)
                self.sparsify = full.entries > self.DENSE_FACTORS * matrix.shape[0]
                self._ordering_seconds += time.perf_counter() - started
            if self.sparsify:
                if previous is None:  # the entries to drop, chosen anew at each full refresh
                    dropped = smallest_entries(matrix, self.drop_tolerance, self._modal_rows)
                    reorder = reorder or not np.array_equal(dropped, self._dropped)
                    self._dropped = dropped
                matrix = lumped(matrix, self._dropped)
            if reorder:
                # the column permutation serves every matrix of this pattern, until the entries
                # to drop change
                started = time.perf_counter()
                ordering = sparsest_ordering(matrix)
                self._ordering_seconds += time.perf_counter() - started
                factors = factor(matrix, ordering)
                self.ordering = factors.perm_c
            else:
                factors = factor(matrix, self.ordering)
        except RuntimeError as exc:
            raise SolverFailure(f"the iteration matrix is singular at t = {t:.6g} s ({exc}); a body may have "
                                "zero mass or inertia", t) from None
        arrays = factors.arrays()
        if h == self.h:  # the base of later column updates
            self._lu, self._factored = arrays, sp.csc_matrix(matrix)
        return (arrays, *no_update(matrix.shape[0]))

    def _atol(self, pos: np.ndarray) -> float:
        """Absolute Newton tolerance per row: the given one, or the round-off of the forces of the
        stiffest element where positions are far from the origin (a train 700 m down the track:
        700 m x 2.2e-16 x 1e10 N/m = 1.5e-3 N in every bearing), whichever is larger; below it the
        residual is noise and Newton cannot reduce it."""
        noise = POSITION_ROUNDOFF * np.finfo(float).eps * self._stiffness_scale * (float(np.max(np.abs(pos), initial=0.0)) + 1.0)
        return max(self.atol, noise)

    def chunks(self, t_end: float, chunk_outputs: int = 512) -> Iterator[Chunk]:
        a = self.assembly
        nb_, nq, nz = a.n_bodies, a.n_modal, a.n_states
        ne, nx = max(len(a.element_paths), 1), max(len(a.excitation_paths), 1)
        work, scratch = a.new_work(), self._scratch()
        stats_arr = gen_alpha.new_stats()

        def new_buffers() -> list[np.ndarray]:
            # fresh (untouched) buffers for every chunk: handing them out costs no copy
            k = chunk_outputs
            return [np.empty(k), np.empty((k, nb_, 3)), np.empty((k, nb_, 4)), np.empty((k, nq)),
                    np.empty((k, 6 * nb_ + nq)), np.empty((k, 6 * nb_ + nq + nz)), np.empty((k, nz)),
                    np.empty((k, ne, 3)), np.empty((k, ne, 3)), np.empty((k, ne, N_VALUES)), np.empty((k, nx))]

        buffers = new_buffers()
        compile_start = time.perf_counter()
        state = (a.pos0.copy(), a.quat0.copy(), a.q0, a.u0.copy(), a.z0.copy())
        w = consistent_accelerations(a, 0.0, *state, work)  # compiles the force kernels
        gen_alpha.integrate(0.0, 0, self.h, self.c, *state, w, w.copy(), a.model, work, scratch,
                            (factor(sp.eye(w.shape[0], format="csc")).arrays(), *no_update(w.shape[0])), self.tol, self.atol,
                            self.max_iterations, self.slow_iterations, self.steps_per_output, *buffers, stats_arr)
        self.stats.compile_time = time.perf_counter() - compile_start
        state = initial_state(a, self.settings, self.stats)
        t = 0.0
        w = consistent_accelerations(a, t, *state, work)
        acc = w.copy()
        yield self._sample(t, state, w, work)
        graph = build_graph(a)
        self._varying_columns = (np.concatenate([graph.columns[v] for group in graph.varying_colours for v in group])
                                 if graph.varying_colours else np.zeros(0, dtype=np.int64))
        factors = self._new_factors(stats_arr, "full", t, w, acc, state, work, scratch, graph)
        n_total = int(round(t_end / self.h))
        done = 0
        fresh = "full"  # the factors were made at the present state ("partial": their rigid-body columns)
        n_out = 0  # samples in the present buffers: a chunk is handed out when they are full
        while done < n_total:
            stats_arr[2] = n_out
            stats_arr[4] = 0.0
            started = time.perf_counter()
            ret = gen_alpha.integrate(t, n_total - done, self.h, self.c, *state, w, acc, a.model, work,
                                      scratch, factors, self.tol, self._atol(state[0]), self.max_iterations, self.slow_iterations,
                                      self.steps_per_output, *buffers, stats_arr)
            self._loop_seconds += time.perf_counter() - started
            steps = ret if ret >= 0 else -ret - 1
            done += steps
            t = done * self.h
            n_out = int(stats_arr[2])
            self.stats.steps = int(stats_arr[1])
            self.stats.newton_iterations = int(stats_arr[0])
            self.stats.predicted_steps = int(stats_arr[6])
            if math.isinf(stats_arr[8]):  # the first refresh of a run: now an iteration's time is known
                stats_arr[8] = self._allowance(fresh or "full")
            if n_out == chunk_outputs:
                yield Chunk(*buffers)
                buffers, n_out = new_buffers(), 0
            if steps > 0:
                fresh = ""
            if ret >= 0 and not stats_arr[4]:
                continue
            if ret >= 0 or fresh != "full":
                # slow convergence, or a failure with factors from earlier steps: refresh them (a
                # failure right after a column update or a partial refresh: all columns)
                kind = self._next_refresh() if fresh == "" else "full"
                factors = self._new_factors(stats_arr, kind, t, w, acc, state, work, scratch, graph)
                fresh = kind
                continue
            # Newton fails on this step even with fresh factors (a contact closing, a stick-slip
            # transition): take it in halves, quarters, ... down to 1/64 of the step (the samples
            # so far are handed out first, so that a failure there leaves them in the result).
            if n_out:
                yield Chunk(*(b[:n_out] for b in buffers))
                buffers, n_out = new_buffers(), 0
            self._subdivide(t, state, w, acc, work, scratch, graph, stats_arr, buffers)
            done += 1
            t = done * self.h
            if done % self.steps_per_output == 0:
                yield self._sample(t, state, w, work)
            factors = self._new_factors(stats_arr, "full", t, w, acc, state, work, scratch, graph)
            fresh = "full"
        if n_out:
            yield Chunk(*(b[:n_out] for b in buffers))

    def _subdivide(self, t: float, state, w, acc, work, scratch, graph, stats_arr, buffers) -> None:
        """Advance the state from t to t + h in substeps of h / 2, h / 4, ... (no outputs)."""
        a = self.assembly
        steps_taken = stats_arr[1]
        sub_h, remaining, t_sub = 0.5 * self.h, 2, t
        while remaining:
            self.stats.subdivided_steps += 1
            factors = self._new_factors(stats_arr, "full", t_sub, w, acc, state, work, scratch, graph, sub_h)
            stats_arr[1] = 0
            stats_arr[2] = 0
            ret = gen_alpha.integrate(t_sub, remaining, sub_h, self.c, *state, w, acc, a.model, work, scratch,
                                      factors, self.tol, self._atol(state[0]), self.max_iterations, self.slow_iterations, remaining + 1,
                                      *buffers, stats_arr)
            steps = ret if ret >= 0 else -ret - 1
            t_sub += steps * sub_h
            remaining -= steps
            self.stats.newton_iterations = int(stats_arr[0])
            if ret < 0 and steps == 0:
                if sub_h < self.h / 64 * 1.5:
                    res = np.zeros(w.shape[0])
                    gen_alpha.step_residual(t_sub + sub_h, w, w.copy(), acc, *state, self.c, sub_h, a.model,
                                            work, scratch, res)
                    raise SolverFailure(
                        f"Newton did not converge at t = {t_sub + sub_h:.6g} s (residual {stats_arr[3]:.3g}) even "
                        f"with the step cut to {sub_h:.3g} s; {_blame(a, res)}. Hint: a smaller step, or an "
                        "element that is unstable (negative stiffness, a gap closing too fast)", t_sub + sub_h)
                sub_h, remaining = 0.5 * sub_h, 2 * remaining
        stats_arr[1] = steps_taken + 1
        self.stats.steps = int(stats_arr[1])

    @staticmethod
    def _sample(t, state, w, work) -> Chunk:
        pos, quat, q, u, z = state
        return Chunk(np.array([t]), pos[None].copy(), quat[None].copy(), q[None].copy(), u[None].copy(),
                     w[None].copy(), z[None].copy(), work.elem_force[None].copy(), work.elem_torque[None].copy(),
                     work.elem_values[None].copy(), work.exc_values[None].copy())


class BDF:
    """Variable-step BDF (or Radau) from scipy with a sparse finite-difference Jacobian: the reference.

    State y = [positions, quaternions, modal coordinates, velocities u, element states]; the
    quaternion obeys p' = p (0, omega) / 2 + k (1 - |p|^2) p, a stabilised kinematic equation that
    pulls |p| back to one (k = 10 / s), and is normalised on output.
    """

    stabilisation = 10.0  # 1/s

    def __init__(self, assembly: Assembly, settings: SolverSettings) -> None:
        self.assembly = assembly
        self.settings = settings
        self.stats = Statistics()
        self.work = assembly.new_work()

    def _split(self, y: np.ndarray):
        nb_, nq = self.assembly.n_bodies, self.assembly.n_modal
        pos = y[: 3 * nb_].reshape(nb_, 3)
        quat = y[3 * nb_: 7 * nb_].reshape(nb_, 4)
        q = y[7 * nb_: 7 * nb_ + nq]
        u = y[7 * nb_ + nq: 13 * nb_ + 2 * nq]
        z = y[13 * nb_ + 2 * nq:]
        return pos, quat, q, u, z

    def _rates(self, t: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a = self.assembly
        pos, quat, q, u, z = self._split(y)
        unit = quat / np.linalg.norm(quat, axis=1)[:, None]
        w = consistent_accelerations(a, t, np.ascontiguousarray(pos), np.ascontiguousarray(unit), q.copy(), u.copy(),
                                     z.copy(), self.work)
        nb_ = a.n_bodies
        omega = u[: 6 * nb_].reshape(nb_, 6)[:, 3:]
        pw, px, py, pz = quat.T
        ox, oy, oz = omega.T
        qdot = 0.5 * np.stack([-px * ox - py * oy - pz * oz, pw * ox + py * oz - pz * oy,
                               pw * oy - px * oz + pz * ox, pw * oz + px * oy - py * ox], axis=1)
        qdot += self.stabilisation * (1.0 - np.sum(quat * quat, axis=1))[:, None] * quat
        nu = 6 * nb_ + a.n_modal
        dydt = np.concatenate([u[: 6 * nb_].reshape(nb_, 6)[:, :3].ravel(), qdot.ravel(), u[6 * nb_:], w[:nu], w[nu:]])
        return dydt, w

    def _sparsity(self):
        a = self.assembly
        nb_, nq, nz = a.n_bodies, a.n_modal, a.n_states
        graph = build_graph(a)
        flex = a.flexible
        modal = {int(b): (int(o), int(n)) for b, o, n in zip(flex.body, flex.qo, flex.n)}
        node_cols = []
        for b in range(nb_):
            cols = [np.arange(3 * b, 3 * b + 3), 3 * nb_ + np.arange(4 * b, 4 * b + 4),
                    7 * nb_ + nq + np.arange(6 * b, 6 * b + 6)]
            if b in modal:
                o, n = modal[b]
                cols += [7 * nb_ + o + np.arange(n), 13 * nb_ + nq + o + np.arange(n)]
            node_cols.append(np.concatenate(cols))
        node_cols += [13 * nb_ + 2 * nq + np.array([k]) for k in range(nz)]
        n = 13 * nb_ + 2 * nq + nz
        pattern = sp.lil_matrix((n, n), dtype=bool)
        for v, cols in enumerate(node_cols):
            for r in graph.neighbourhood[v]:
                for row in node_cols[r]:
                    pattern[row, cols] = True
        return pattern.tocsr()

    def chunks(self, t_end: float, chunk_outputs: int = 512) -> Iterator[Chunk]:
        from scipy.integrate import BDF as ScipyBDF, Radau

        a = self.assembly
        compile_start = time.perf_counter()
        consistent_accelerations(a, 0.0, a.pos0.copy(), a.quat0.copy(), a.q0, a.u0.copy(), a.z0.copy(), self.work)
        self.stats.compile_time = time.perf_counter() - compile_start
        pos, quat, q, u, z = initial_state(a, self.settings, self.stats)
        y0 = np.concatenate([pos.ravel(), quat.ravel(), q, u, z])
        method = ScipyBDF if self.settings.method == "bdf" else Radau
        solver = method(lambda t, y: self._rates(t, y)[0], 0.0, y0, t_end, rtol=self.settings.rtol,
                        atol=self.settings.atol, jac_sparsity=self._sparsity(), first_step=min(1e-5, t_end))
        period = 1.0 / self.settings.output_rate
        n_out = int(math.floor(t_end / period + 1e-9)) + 1
        next_out = 0
        pending: list[tuple] = []
        while next_out < n_out:
            if next_out * period <= solver.t + 1e-15 * max(1.0, solver.t):
                times = []
                while next_out < n_out and next_out * period <= solver.t + 1e-15 * max(1.0, solver.t):
                    times.append(next_out * period)
                    next_out += 1
                dense = solver.dense_output() if solver.t_old is not None else None
                for t in times:
                    y = dense(t) if dense is not None else solver.y
                    pending.append(self._sample(t, y))
                if len(pending) >= chunk_outputs or next_out == n_out:
                    yield self._join(pending)
                    pending = []
                continue
            message = solver.step()
            if solver.status == "failed":
                raise SolverFailure(f"{self.settings.method} failed at t = {solver.t:.6g} s: {message}", solver.t)
            self.stats.steps += 1
        self.stats.extra = {"rhs_evaluations": solver.nfev, "jacobian_evaluations": solver.njev, "lu_decompositions": solver.nlu}
        self.stats.jacobian_updates = solver.njev

    def _sample(self, t: float, y: np.ndarray) -> tuple:
        pos, quat, q, u, z = self._split(y)
        unit = quat / np.linalg.norm(quat, axis=1)[:, None]
        y = np.concatenate([pos.ravel(), unit.ravel(), q, u, z])
        _, w = self._rates(t, y)
        return (t, pos.copy(), unit, q.copy(), u.copy(), w, z.copy(), self.work.elem_force.copy(),
                self.work.elem_torque.copy(), self.work.elem_values.copy(), self.work.exc_values.copy())

    @staticmethod
    def _join(samples: list[tuple]) -> Chunk:
        columns = list(zip(*samples))
        return Chunk(np.array(columns[0]), *(np.stack(c) for c in columns[1:]))


def integrator(assembly: Assembly, settings: SolverSettings):
    """The integrator the settings ask for."""
    if settings.method == "gen-alpha":
        return GenAlpha(assembly, settings)
    return BDF(assembly, settings)
