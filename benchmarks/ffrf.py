#!/usr/bin/env python3
"""Flexible-body (FFRF) benchmark: a Craig-Bampton reduced solid cantilever, modelkit against Exudyn.

    python benchmarks/ffrf.py [--runs 3] [--modes 12] [--variants attached:nodes mean-axis:nodes ...]
                              [--json out.json] [--no-profile]

The model is the one of the Exudyn reference script exudyn_ffrf.py (its docstring is the complete
definition; the peer scripts live outside the repository, by default in /work/shared/bench, else
--peer-dir or MODELKIT_BENCH_PEERS). The FE model is the one that script exported to
shared/data/cantilever_hex27 (--data or MODELKIT_BENCH_DATA): a 1 m steel prism 0.04 x 0.04 m,
20 x 2 x 2 Hex27 elements, 1025 nodes, 3075 DOF. This script

* imports it (modelkit.flex.fe_import.read_matrix_market, scipy.io.mmread as a fallback) and
  reduces it with modelkit.flex.craig_bampton: the root face x = 0 as one RBE2 interface node
  (9001, at the origin) and 12 fixed-interface modes, as Exudyn's ComputeHurtyCraigBamptonModes
  (computationMode RBE2, excludeRigidBodyMotion) does; the 25 tip-face nodes are stored as
  output nodes (the load acts on them). Variants (--variants frame:tip-load): the floating frame
  `attached` to the root RBE2 node (craig_bampton(..., frame_node=9001): the elastic coordinates
  are the 12 fixed-interface modes, zero at the root, as in Exudyn's ObjectFFRFreducedOrder) or
  the `mean-axis` frame (craig_bampton's default: free-free modes M-orthogonal to the rigid
  motion) -- both span the same 18-dimensional subspace, so they are the same mechanics; and the
  tip load on the 25 tip `nodes` (the model's definition, the headline) or on one `rbe3` node of
  the tip face (equal weights at its centroid: its load is exactly 1/25 of the force on every
  node and its motion is the node mean, so it is the same model with one marker instead of 25);
* builds the modelkit System of Exudyn's dynamic reference: the flexible body (frame at the
  origin, stiffness-proportional modal damping D = beta K, beta = 2 zeta / omega with zeta = 1 %
  at the Euler-Bernoulli f1 = 33.42 Hz, taken from the peer script), a `bushing` from a ground
  marker to a marker on the root RBE2 node (K = 1e10 N/m, 1e9 N m/rad, D = 1e-4 s x K), 25
  `force` excitations Fz = 4 N sin(2 pi 50 t) on markers on the 25 tip nodes (100 N spread
  evenly), 25 position sensors on them; generalised-alpha rho_inf = 0.9, h = 1e-4 s, 0.5 s, from
  rest, output every step;
* runs Exudyn's script on the same model in the same process (build_fem / build_mbs /
  sim_settings of exudyn_ffrf.py; the time is that of SolveDynamic) and modelkit (the whole
  integration: initial accelerations, iteration matrix, step loop, output every step; `loop`
  without what precedes the first sample), one warm-up and --runs timed runs each, median;
* prints time per step and the ratio, the first ten frequencies of both (modelkit: the reduced
  body clamped rigidly at the root node, `clamped_frequencies`, and with the bushing clamp;
  Exudyn: its Hurty-Craig-Bampton frequencies and the eigenvalues of its assembled system),
  and the tip response (mean tip-face w at 0.5 s and max |w| over the run) with its deviation;
* profiles where modelkit's time goes (one residual evaluation, one step loop at a fixed number
  of Newton iterations, the iteration matrix), unless --no-profile.

This is a benchmark, not a test: it asserts nothing. Targets (the issue): time ratio <= 0.5,
frequencies within 0.1 %, tip response within 1 %.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from report import revision, rel, table
import scipy.io
import scipy.linalg as la
import scipy.sparse as sp

KIT = Path(__file__).resolve().parents[1]
DEFAULT_PEERS = Path(os.environ.get("MODELKIT_BENCH_PEERS", "/work/shared/bench"))
DEFAULT_DATA = Path(os.environ.get("MODELKIT_BENCH_DATA", "/work/shared/data/cantilever_hex27"))
ROOT_ID = 9001  # the RBE2 master node of the root face (FE node ids are 0..1024)
TIP_ID = 9002  # the RBE3 node of the tip face (variant --tip-loads rbe3)
I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
# the model (docstring of exudyn_ffrf.py; README of the data folder)
F_AMP, F_FREQ = 100.0, 50.0  # N, Hz; Fz at the tip face
T_END, H_STEP, RHO_INF = 0.5, 1e-4, 0.9
K_CLAMP = (1e10, 1e10, 1e10, 1e9, 1e9, 1e9)  # N/m, N m/rad
D_CLAMP_S = 1e-4  # s: D = 1e-4 K
REFERENCE = {"w_end": -3.18949e-4, "max_abs_w": 1.31909e-3}  # README of the data folder (Exudyn 1.13.6)


# ----------------------------------------------------------------------------------- modelkit
def load_fe(data: Path):
    """The FE model and its root and tip nodes."""
    from modelkit.flex.model import FEModel

    root = np.loadtxt(data / "root_nodes.txt", dtype=int)
    tip = np.loadtxt(data / "tip_nodes.txt", dtype=int)
    try:
        from modelkit.flex.fe_import import read_matrix_market

        fe = read_matrix_market(data / "mass.mtx.gz", data / "stiffness.mtx.gz", data / "nodes.csv", 3,
                                description="hex27 cantilever (shared/data/cantilever_hex27)")
        how = "modelkit.flex.fe_import.read_matrix_market"
    except Exception as exc:  # noqa: BLE001 - fe_import is optional here (work in progress elsewhere)
        print(f"note: modelkit.flex.fe_import not usable ({type(exc).__name__}: {exc}); using scipy.io.mmread",
              file=sys.stderr)
        M = sp.csr_matrix(scipy.io.mmread(data / "mass.mtx.gz"))
        K = sp.csr_matrix(scipy.io.mmread(data / "stiffness.mtx.gz"))
        xyz = np.loadtxt(data / "nodes.csv", delimiter=",", skiprows=1)
        fe = FEModel(M, K, np.arange(len(xyz)), xyz, 3, description="hex27 cantilever")
        how = "scipy.io.mmread"
    return fe, [int(i) for i in root], [int(i) for i in tip], how


FRAMES = {"attached": "frame attached to the root RBE2 node (Exudyn's convention)",
          "mean-axis": "mean-axis frame (craig_bampton's default)"}


TIP_LOADS = {"nodes": "25 markers on the tip FE nodes, 4 N each (the model's definition)",
             "rbe3": "one marker on an RBE3 node of the tip face (equal weights, at its centroid), 100 N"}


def reduce(fe, root, tip, n_modes: int, frame: str, tip_load: str = "nodes"):
    """The root face as one RBE2 node, n_modes fixed-interface modes, the tip nodes stored (or one
    RBE3 node of the tip face); the floating frame attached to the root node ("attached") or the
    mean axes ("mean-axis")."""
    from modelkit.flex.craig_bampton import Rbe2, Rbe3, craig_bampton

    outputs = tip if tip_load == "nodes" else [Rbe3(TIP_ID, None, tip, name="tip")]
    t0 = time.perf_counter()
    body = craig_bampton(fe, [Rbe2(ROOT_ID, (0.0, 0.0, 0.0), root, name="root")], n_modes=n_modes,
                         output_nodes=outputs, frame_node=ROOT_ID if frame == "attached" else None)
    return body, time.perf_counter() - t0


def ffrf_system(body, tip, beta: float):
    """The modelkit System of Exudyn's dynamic reference (see the module docstring); `tip`: the
    FE nodes (or the one RBE3 node) the load is spread over, with a position sensor on each."""
    from modelkit.mbs.system import Body, Element, Excitation, FlexibleRef, Marker, Sensor, SolverSettings, System

    body.rayleigh = (0.0, beta)
    body.modal_damping = None
    xyz = {int(i): body.node_xyz[body.node_index(i)] for i in tip}
    # mass and inertia come from the flexible-body data; the rigid values here are not used
    beam = Body("beam", body.mass, I3, (0.5, 0.0, 0.0), (0.0, 0.0, 0.0), I3,
                flexible=FlexibleRef("cantilever.h5", body.n_modes))
    markers = [Marker("ground.clamp", "ground", (0.0, 0.0, 0.0), I3),
               Marker("beam.root", "beam", (0.0, 0.0, 0.0), I3, node=ROOT_ID)]
    markers += [Marker(f"beam.tip{i}", "beam", tuple(float(v) for v in xyz[i]), I3, node=i) for i in tip]
    clamp = Element("clamp", "bushing", "ground.clamp", "beam.root",
                    {"stiffness": K_CLAMP, "damping": tuple(D_CLAMP_S * k for k in K_CLAMP), "preload": (0.0,) * 6,
                     "dynamic_factor": 1.0, "frame": "from"})
    share = F_AMP / len(tip)
    force = {"direction": (0.0, 0.0, 1.0), "waveform": "harmonic", "amplitude": share, "offset": 0.0,
             "frequency": F_FREQ, "sweep_rate": 0.0, "phase": 0.0, "frame": "global", "ramp_time": 0.0}
    excitations = tuple(Excitation(f"load{i}", "force", f"beam.tip{i}", None, force) for i in tip)
    sensors = tuple(Sensor(f"tip{i}", f"beam.tip{i}", "global", ("position",)) for i in tip)
    settings = SolverSettings("gen-alpha", T_END, H_STEP, 1.0 / H_STEP, 1e-6, 1e-9, RHO_INF, "rest")
    return System("ffrf_cantilever", "cantilever", "tip_sine", (), (beam,), tuple(markers), (clamp,), excitations,
                  sensors, (0.0, 0.0, 0.0), settings, ("*",), ("*",), ())


def modelkit_run(assembly, settings, plans, z0: np.ndarray) -> dict:
    """One integration: wall times, statistics and the mean tip-face w(t)."""
    from modelkit.results.outputs import sensor_channels
    from modelkit.solve.time_integration import integrator

    integ = integrator(assembly, settings)
    start = time.perf_counter()
    chunks = integ.chunks(settings.t_end)
    first = next(chunks)  # after the initial accelerations
    setup = time.perf_counter() - start
    rest = list(chunks)
    total = time.perf_counter() - start
    all_chunks = [first, *rest]
    z = np.stack([np.concatenate([sensor_channels(p, c)["position"][:, 2] for c in all_chunks]) for p in plans])
    w = (z - z0[:, None]).mean(axis=0)
    s = integ.stats
    return {"total_s": total, "setup_s": setup, "steps": s.steps, "newton": s.newton_iterations,
            "jacobians": s.jacobian_updates, "h": s.step_size, "compile_s": s.compile_time,
            "time": np.concatenate([c.time for c in all_chunks]), "w": w}


class ModelkitCase:
    """One modelkit variant: the reduced body, its system and assembly, and its timed runs."""

    def __init__(self, fe, root, tip, n_modes: int, beta: float, frame: str, tip_load: str = "nodes") -> None:
        from modelkit.mbs.assembly import assemble
        from modelkit.results.outputs import OutputPlan

        self.frame = f"{frame}, {'25 tip nodes' if tip_load == 'nodes' else 'tip RBE3'}"
        self.body, self.reduce_s = reduce(fe, root, tip, n_modes, frame, tip_load)
        tip = tip if tip_load == "nodes" else [TIP_ID]
        self.system = ffrf_system(self.body, tip, beta)
        t0 = time.perf_counter()
        self.assembly = assemble(self.system, load_flexible=lambda s, b: self.body)
        self.assemble_s = time.perf_counter() - t0
        self.plans = OutputPlan.of(self.assembly).sensors
        self.z0 = np.array([self.body.node_xyz[self.body.node_index(i), 2] for i in tip])
        self.runs: list[dict] = []
        self.first_run_s = float("nan")

    def run(self, timed: bool = True) -> dict:
        r = modelkit_run(self.assembly, self.system.solver, self.plans, self.z0)
        if timed:
            self.runs.append(r)
        else:
            self.first_run_s = r["total_s"]
        return r

    def result(self) -> dict:
        from modelkit.flex.craig_bampton import clamped_frequencies

        r = self.runs[0]
        steps = r["steps"]
        total = statistics.median(x["total_s"] for x in self.runs)
        loop = statistics.median(x["total_s"] - x["setup_s"] for x in self.runs)
        return {
            "frame": self.frame, "body": self.body, "assembly": self.assembly, "system": self.system,
            "reduce_s": self.reduce_s, "assemble_s": self.assemble_s, "first_run_s": self.first_run_s,
            "us_per_step": total / steps * 1e6, "loop_us_per_step": loop / steps * 1e6,
            "all_total_s": [x["total_s"] for x in self.runs], "steps": steps, "h": r["h"],
            "newton_per_step": r["newton"] / steps, "jacobians": r["jacobians"],
            "t_last": float(r["time"][-1]), "w_end": float(r["w"][-1]), "max_abs_w": float(np.max(np.abs(r["w"]))),
            "time": r["time"], "w": r["w"],
            "f_clamped": clamped_frequencies(self.body, [ROOT_ID]),
            "f_bushing": bushing_clamped_frequencies(self.body),
            "f_body": self.body.frequencies,
            "checks": self.body.provenance["checks"],
        }


def bushing_clamped_frequencies(body) -> np.ndarray:
    """Frequencies (Hz) of the reduced body held by the clamp bushing (linearised about rest)."""
    from modelkit.flex.craig_bampton import linear_matrices, node_motion

    M, K = linear_matrices(body)
    B = node_motion(body, ROOT_ID)
    K = K + B.T @ np.diag(K_CLAMP) @ B
    lam = la.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.maximum(lam, 0.0)) / (2 * math.pi)


# ------------------------------------------------------------------------------------ Exudyn
def import_peer(peer_dir: Path):
    if not (peer_dir / "exudyn_ffrf.py").is_file():
        raise SystemExit(f"the peer script exudyn_ffrf.py is not in {peer_dir} "
                         "(use --peer-dir or MODELKIT_BENCH_PEERS)")
    sys.path.insert(0, str(peer_dir))
    import exudyn_ffrf  # noqa: PLC0415

    return exudyn_ffrf


def exudyn_run(peer, fem, cms, tip) -> dict:
    import exudyn as exu

    SC, mbs, s_tip, beta = peer.build_mbs(fem, cms, tip, "spring")
    s = peer.sim_settings()
    t0 = time.perf_counter()
    mbs.SolveDynamic(s, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    solve = time.perf_counter() - t0
    d = mbs.GetSensorStoredData(s_tip)
    it = mbs.sys["dynamicSolver"].it
    steps = s.timeIntegration.numberOfSteps
    return {"solve_s": solve, "us_per_step": solve / steps * 1e6, "steps": steps, "newton": it.newtonStepsCount,
            "jacobians": it.newtonJacobiCount, "time": d[:, 0].copy(), "w": d[:, 3].copy(), "beta": beta}


class ExudynCase:
    def __init__(self, peer, n_modes: int) -> None:
        self.peer = peer
        t0 = time.perf_counter()
        self.fem, self.cms, self.nodes, self.root, self.tip, self.info = peer.build_fem(tuple(peer.NE), n_modes)
        self.build_s = time.perf_counter() - t0
        self.runs: list[dict] = []

    def run(self, timed: bool = True) -> dict:
        r = exudyn_run(self.peer, self.fem, self.cms, self.tip)
        if timed:
            self.runs.append(r)
        return r

    def result(self) -> dict:
        return exudyn_result(self.peer, self.fem, self.cms, self.nodes, self.root, self.tip, self.info, self.build_s,
                             self.runs)


def exudyn_result(peer, fem, cms, nodes, root, tip, info, t_build, timed) -> dict:
    r = timed[0]
    SC, mbs, _, _ = peer.build_mbs(fem, cms, tip, "spring")
    try:
        ev = mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=False, useAbsoluteValues=True)[0]
        f_mbs = np.sqrt(np.sort(np.abs(ev))) / (2 * math.pi)
    except Exception as exc:  # pragma: no cover - depends on the Exudyn build
        print(f"warning: Exudyn ComputeODE2Eigenvalues failed: {exc}", file=sys.stderr)
        f_mbs = np.full(10, np.nan)
    return {
        "fem": fem, "nodes": nodes, "root": root, "tip": tip, "build_fem_s": t_build, "hcb_s": info["hcb_s"],
        "us_per_step": statistics.median(x["us_per_step"] for x in timed),
        "all_us_per_step": [x["us_per_step"] for x in timed], "steps": r["steps"],
        "newton_per_step": r["newton"] / r["steps"], "jacobians": r["jacobians"], "beta": r["beta"],
        "t_last": float(r["time"][-1]), "w_end": float(r["w"][-1]), "max_abs_w": float(np.max(np.abs(r["w"]))),
        "time": r["time"], "w": r["w"],
        "f_hcb": np.asarray(fem.GetEigenFrequenciesHz(), dtype=float),
        "f_mbs": f_mbs,
    }


def same_fe_model(fe, root, tip, ex) -> dict:
    """Exudyn builds its mesh itself: is it the FE model of the data folder?"""
    fem = ex["fem"]
    dk = abs(sp.csr_matrix(fem.stiffnessMatrix) - fe.stiffness).max() / abs(fe.stiffness).max()
    dm = abs(sp.csr_matrix(fem.massMatrix) - fe.mass).max() / abs(fe.mass).max()
    dx = float(np.max(np.abs(np.asarray(ex["nodes"]) - fe.node_xyz)))
    return {"K_rel": float(dk), "M_rel": float(dm), "xyz_m": dx,
            "root_same": sorted(ex["root"]) == sorted(root), "tip_same": sorted(ex["tip"]) == sorted(tip)}


# ----------------------------------------------------------------------------------- profile
_REPEATERS: dict = {}


def _repeaters() -> dict:
    """Compiled loops that call one kernel k times, so that a call is timed without the cost of
    calling a numba function from Python (several us for the model's tuples of arrays)."""
    if _REPEATERS:
        return _REPEATERS
    import numba as nb

    from modelkit.mbs import excitations
    from modelkit.mbs.elements import bushing
    from modelkit.mbs.flexible import generalised_forces, mass_times, node_states
    from modelkit.mbs.forces import evaluate
    from modelkit.mbs.kinematics import free_body_states
    from modelkit.solve import gen_alpha
    from modelkit.solve.sparse_lu import solve as lu_solve

    @nb.njit
    def step_residual(k, t, w, w_n, a_n, pos, quat, q, u, z, c, h, model, work, scratch, out):
        for _ in range(k):
            gen_alpha.step_residual(t, w, w_n, a_n, pos, quat, q, u, z, c, h, model, work, scratch, out)

    @nb.njit
    def evaluate_k(k, t, pos, quat, q, u, z, model, work, gen, zdot):
        for _ in range(k):
            evaluate(t, pos, quat, q, u, z, model, work, gen, zdot)

    @nb.njit
    def rigid_rows(k, pos, quat, u, bodies):
        for _ in range(k):
            free_body_states(pos, quat, u, bodies)

    @nb.njit
    def nodes_k(k, flex, q, u, bodies):
        for _ in range(k):
            node_states(flex, q, u, bodies)

    @nb.njit
    def bushing_k(k, model, work):
        g = model.bushing
        for _ in range(k):
            bushing.forces(g[0], g[1], g[2], g[3], model.markers, work.bodies, work.elem_force, work.elem_torque)

    @nb.njit
    def excitations_k(k, t, model, work):
        g, (xs, ys) = model.excitations, model.tables
        for _ in range(k):
            excitations.forces(t, g[0], g[1], g[2], xs, ys, model.markers, work.bodies, work.exc_values)

    @nb.njit
    def ffrf_forces_k(k, flex, q, u, gravity, bodies, out):
        for _ in range(k):
            generalised_forces(flex, q, u, gravity, bodies, out)

    @nb.njit
    def mass_k(k, flex, q, rot, w, out, nb6):
        for _ in range(k):
            mass_times(flex, q, rot, w, out, nb6)

    @nb.njit
    def solve_k(k, lu, b, x, tmp):
        for _ in range(k):
            lu_solve(lu, b, x, tmp)

    _REPEATERS.update(locals())
    return _REPEATERS


def profile(mk: dict, repeats: int = 20000) -> dict:
    """Where modelkit's time goes, per call inside compiled code (us): the step residual (trial
    state, all forces, M w) and its parts, the triangular solves; the iteration matrix (ms); and
    the compiled step loop alone with the run's Newton iterations."""
    from modelkit.mbs.forces import N_VALUES
    from modelkit.solve import gen_alpha
    from modelkit.solve.jacobian import build_graph
    from modelkit.solve.time_integration import GenAlpha, consistent_accelerations

    rep = _repeaters()
    a = mk["assembly"]
    settings = mk["system"].solver
    model, flex = a.model, a.flexible
    g = GenAlpha(a, settings)
    work, scratch = a.new_work(), g._scratch()
    # a representative state: the end of a short run (deformed, moving)
    state = (a.pos0.copy(), a.quat0.copy(), a.q0.copy(), a.u0.copy(), a.z0.copy())
    w = consistent_accelerations(a, 0.0, *state, work)
    acc = w.copy()
    graph = build_graph(a)
    t0 = time.perf_counter()
    factors = g._factors(0.0, w, acc, state, work, scratch, graph)
    res = {"iteration_matrix_ms": (time.perf_counter() - t0) * 1e3}
    n = w.shape[0]
    nu = n - a.n_states
    steps = int(round(settings.t_end / g.h))
    nb_, nq, nz = a.n_bodies, a.n_modal, a.n_states
    ne, nx = max(len(a.element_paths), 1), max(len(a.excitation_paths), 1)
    buffers = [np.empty(steps), np.empty((steps, nb_, 3)), np.empty((steps, nb_, 4)), np.empty((steps, nq)),
               np.empty((steps, 6 * nb_ + nq)), np.empty((steps, 6 * nb_ + nq + nz)), np.empty((steps, nz)),
               np.empty((steps, ne, 3)), np.empty((steps, ne, 3)), np.empty((steps, ne, N_VALUES)), np.empty((steps, nx))]
    stats = gen_alpha.new_stats()
    gen_alpha.integrate(0.0, 0, g.h, g.c, *state, w, acc, model, work, scratch, factors, g.tol, g.atol,
                        g.max_iterations, g.slow_iterations, 1, *buffers, stats)  # compiled already; no step
    t0 = time.perf_counter()
    gen_alpha.integrate(0.0, steps, g.h, g.c, *state, w, acc, model, work, scratch, factors, g.tol, g.atol,
                        g.max_iterations, g.slow_iterations, 1, *buffers, stats)
    loop = time.perf_counter() - t0
    done = max(stats[1], 1)
    res["loop_us_per_step"] = loop / done * 1e6
    res["residuals_per_step"] = (stats[0] + stats[1]) / done
    res["solves_per_step"] = stats[0] / done
    pos, quat, q, u, z = state  # the state at t = 0.5 s
    gen, zdot, out = np.zeros(nu), np.zeros(a.n_states), np.zeros(n)
    t, k = 0.5, repeats
    calls = {
        "step_residual": lambda k: rep["step_residual"](k, t, w, w.copy(), acc, pos, quat, q, u, z, g.c, g.h, model,
                                                        work, scratch, out),
        "evaluate": lambda k: rep["evaluate_k"](k, t, pos, quat, q, u, z, model, work, gen, zdot),
        "rigid_rows": lambda k: rep["rigid_rows"](k, pos, quat, u, work.bodies),
        "node_states": lambda k: rep["nodes_k"](k, flex, q, u, work.bodies),
        "bushing": lambda k: rep["bushing_k"](k, model, work),
        "excitations": lambda k: rep["excitations_k"](k, t, model, work),
        "ffrf_forces": lambda k: rep["ffrf_forces_k"](k, flex, q, u, model.gravity, work.bodies, gen),
        "mass_times": lambda k: rep["mass_k"](k, flex, q, work.bodies.rot, w, out, 6 * nb_),
        "lu_solve": lambda k: rep["solve_k"](k, factors[0], out.copy(), np.zeros(n), np.zeros(n)),  # the LU arrays
    }
    for name, fn in calls.items():
        fn(1)  # compile
        t0 = time.perf_counter()
        fn(k)
        res[name + "_us"] = (time.perf_counter() - t0) / k * 1e6
    res["n_unknowns"] = n
    from modelkit.solve.sparse_lu import stored_entries

    res["lu_nnz"] = stored_entries(factors[0])
    res["node_rows"] = int(flex.node_flex.shape[0])
    res["n_modes"] = int(nq)
    return res


# ------------------------------------------------------------------------------------ report




def response_deviation(mk: dict, ex: dict) -> float:
    """Largest |w_mk(t) - w_Exudyn(t)| over the common samples, relative to Exudyn's max |w|."""
    n = min(mk["w"].size, ex["w"].size)
    if not np.allclose(mk["time"][-n:], ex["time"][-n:], atol=1e-9):
        return float("nan")
    return float(np.max(np.abs(mk["w"][-n:] - ex["w"][-n:])) / ex["max_abs_w"])


def report(mks: list[dict], ex: dict, same: dict, profs: dict, runs: int) -> str:
    rows = []
    for mk in mks:
        rows.append([f"modelkit, {mk['frame']}", f"{mk['us_per_step']:.1f}", f"{mk['loop_us_per_step']:.1f}",
                     f"{mk['us_per_step'] / ex['us_per_step']:.2f}", f"{mk['newton_per_step']:.3f}",
                     str(mk["jacobians"]),
                     " ".join(f"{x / mk['steps'] * 1e6:.1f}" for x in mk["all_total_s"])])
    rows.append(["Exudyn", f"{ex['us_per_step']:.1f}", "-", "1", f"{ex['newton_per_step']:.3f}", str(ex["jacobians"]),
                 " ".join(f"{x:.1f}" for x in ex["all_us_per_step"])])
    timing = table(["", "us/step", "loop us/step", "/ Exudyn", "Newton/step", "Jacobians", f"runs (us/step)"], rows)
    fh, fm = ex["f_hcb"], ex["f_mbs"]
    by_frame: dict[str, dict] = {}  # one reduced body per frame (the tip variants share its modes)
    for mk in mks:
        by_frame.setdefault(mk["frame"].split(",")[0], mk)
    freq_rows = []
    for i in range(10):
        row = [str(i + 1), f"{fh[i]:.4f}"]
        for mk in by_frame.values():
            row += [f"{mk['f_clamped'][i]:.4f}", f"{rel(mk['f_clamped'][i], fh[i]):+.1e}"]
        row += [f"{fm[i]:.4f}"]
        for mk in by_frame.values():
            row += [f"{mk['f_bushing'][i]:.4f}", f"{rel(mk['f_bushing'][i], fm[i]):+.1e}"]
        freq_rows.append(row)
    heads = ["mode", "Exudyn HCB Hz"]
    for frame in by_frame:
        heads += [f"mk {frame} Hz", "rel dev"]
    heads += ["Exudyn MBS Hz"]
    for frame in by_frame:
        heads += [f"mk {frame} bushing Hz", "rel dev"]
    freqs = table(heads, freq_rows)
    resp_rows = []
    for mk in mks:
        resp_rows.append([f"modelkit, {mk['frame']}", f"{mk['w_end']:.6e}", f"{mk['max_abs_w']:.6e}",
                          f"{rel(mk['w_end'], ex['w_end']):+.1e}", f"{rel(mk['max_abs_w'], ex['max_abs_w']):+.1e}",
                          f"{response_deviation(mk, ex):.1e}"])
    resp_rows.append(["Exudyn", f"{ex['w_end']:.6e}", f"{ex['max_abs_w']:.6e}", "", "", ""])
    resp_rows.append(["Exudyn (data README)", f"{REFERENCE['w_end']:.5e}", f"{REFERENCE['max_abs_w']:.5e}",
                      f"{rel(REFERENCE['w_end'], ex['w_end']):+.1e}",
                      f"{rel(REFERENCE['max_abs_w'], ex['max_abs_w']):+.1e}",
                      ""])
    resp = table(["", "w(0.5 s) m", "max |w| m", "rel dev w(0.5)", "rel dev max|w|", "max |dw(t)| / max|w|"], resp_rows)
    lines = [timing, "", freqs, "", resp, ""]
    for mk in mks:
        ratio = mk["us_per_step"] / ex["us_per_step"]
        fdev = float(np.max(np.abs(mk["f_clamped"][:10] / fh[:10] - 1)))
        wdev = max(abs(rel(mk["w_end"], ex["w_end"])), abs(rel(mk["max_abs_w"], ex["max_abs_w"])))
        verdict = lambda ok: "met" if ok else "MISSED"  # noqa: E731
        lines.append(f"targets, {mk['frame']}: ratio <= 0.5: {ratio:.2f} {verdict(ratio <= 0.5)}; frequencies within "
                     f"0.1 %: {fdev:.1e} {verdict(fdev <= 1e-3)}; tip response within 1 %: {wdev:.1e} "
                     f"{verdict(wdev <= 1e-2)}")
    mk = mks[0]
    lines += [
        f"same FE model: max |K_Exudyn - K_file| / max |K| = {same['K_rel']:.1e}, M: {same['M_rel']:.1e}, nodes "
        f"{same['xyz_m']:.1e} m, root/tip node sets equal: {same['root_same']}/{same['tip_same']}",
        f"reduction: modelkit craig_bampton {mk['reduce_s']:.2f} s ({mk['body'].n_modes} modes), Exudyn HCB "
        f"{ex['hcb_s']:.2f} s; modelkit assemble {mk['assemble_s'] * 1e3:.0f} ms; first modelkit run (numba cache "
        f"load) {mk['first_run_s']:.2f} s; beta = {ex['beta']:.6e} s",
        "free frequencies of the reduced body (Hz; mean axes): "
        + str(np.round(next((m for m in mks if m["frame"].startswith("mean-axis")), mk)["f_body"][:6], 3).tolist())
        + " ...",
        "",
        f"us/step: whole modelkit integration (initial accelerations, iteration matrix by finite differences, step\n"
        f"loop, output of every state every step) / steps, median of {runs} after one warm-up, runs interleaved with\n"
        "Exudyn's; loop: without what precedes the first sample. Exudyn: SolveDynamic / steps (sensor every step).\n"
        "w: z displacement of the tip-face node mean. Exudyn HCB: fem.GetEigenFrequenciesHz() (fixed-interface\n"
        "modes, root face rigid and held); mk: clamped_frequencies of the reduced body with its root RBE2 node held;\n"
        "Exudyn MBS / bushing: the assembled system with the 1e10 N/m, 1e9 N m/rad spring clamp (undamped)."]
    for frame, prof in profs.items():
        parts = ", ".join(f"{k[:-3]} {v:.2f}" for k, v in prof.items() if k.endswith("_us"))
        lines += ["", f"modelkit profile, {frame} (per call in compiled code, us): {parts}",
                  f"  compiled step loop alone {prof['loop_us_per_step']:.2f} us/step with "
                  f"{prof['residuals_per_step']:.2f} step residuals and {prof['solves_per_step']:.2f} solves per step; "
                  "iteration matrix (finite "
                  f"differences, {prof['n_unknowns']} unknowns, LU nnz {prof['lu_nnz']}) "
                  f"{prof['iteration_matrix_ms']:.1f} ms; "
                  f"{prof['node_rows']} FE-node rows, {prof['n_modes']} modes"]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--modes", type=int, default=12)
    parser.add_argument("--variants", nargs="+", default=["attached:nodes", "mean-axis:nodes", "attached:rbe3"],
                        help="modelkit variants frame:tip-load, frame in attached|mean-axis, tip-load in nodes|rbe3")
    parser.add_argument("--peer-dir", type=Path, default=DEFAULT_PEERS)
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--no-profile", action="store_true")
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()

    peer = import_peer(args.peer_dir)
    import exudyn
    import numba

    print("Exudyn: building and reducing ...", file=sys.stderr, flush=True)
    exc = ExudynCase(peer, args.modes)
    fe, root, tip, how = load_fe(args.data)
    same = same_fe_model(fe, root, tip, {"fem": exc.fem, "nodes": exc.nodes, "root": exc.root, "tip": exc.tip})
    beta = float(peer.build_mbs(exc.fem, exc.cms, exc.tip, "spring")[3])  # Exudyn's beta, the same formula
    print("modelkit: reducing and assembling ...", file=sys.stderr, flush=True)
    variants = [v.split(":") for v in args.variants]
    for v in variants:
        if len(v) != 2 or v[0] not in FRAMES or v[1] not in TIP_LOADS:
            raise SystemExit(f"--variants: {':'.join(v)} is not frame:tip-load "
                             f"({'|'.join(FRAMES)}:{'|'.join(TIP_LOADS)})")
    cases = [ModelkitCase(fe, root, tip, args.modes, beta, frame, load) for frame, load in variants]
    print("warm-up ...", file=sys.stderr, flush=True)
    exc.run(timed=False)
    for c in cases:
        c.run(timed=False)
    for r in range(args.runs):  # interleaved, so that load on the machine hits both alike
        print(f"run {r + 1}/{args.runs} ...", file=sys.stderr, flush=True)
        exc.run()
        for c in cases:
            c.run()
    ex = exc.result()
    mks = [c.result() for c in cases]
    profs = {}
    if not args.no_profile:
        print("profile ...", file=sys.stderr, flush=True)
        profs = {mk["frame"]: profile(mk) for mk in mks}
    print(f"modelkit FFRF benchmark ({revision()}): hex27 cantilever {fe.n_dofs} DOF read by {how}, root face as one "
          f"RBE2 + {args.modes} fixed-interface modes; runs={args.runs} (median, after one warm-up), numba "
          f"{numba.__version__}, exudyn {exudyn.config.Version()}, {os.cpu_count()} CPUs\n")
    print(report(mks, ex, same, profs, args.runs))
    if args.json:
        drop = ("body", "assembly", "system", "fem", "nodes")
        keep = lambda d: {k: v for k, v in d.items() if k not in drop}  # noqa: E731
        args.json.write_text(json.dumps({"modelkit": [keep(m) for m in mks], "exudyn": keep(ex), "same_fe": same,
                                         "profile": profs},
                                        indent=1, default=lambda o: o.tolist() if hasattr(o, "tolist") else float(o)))


if __name__ == "__main__":
    main()
