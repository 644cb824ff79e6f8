"""Flexible bodies in the floating frame of reference against an exact discrete model.

A spring tetrahedron (four 1 kg point masses on the six edges, bars of k = 1e5 N/m) is modelled
twice: (a) as one flexible body, Craig-Bampton reduced with three nodes as interfaces and the
three fixed-interface modes of the fourth (a complete basis: 6 elastic modes), and (b) as four rigid bodies joined by six point-to-point springs, which is the
same mechanics without any modal approximation. Both spin at 5 rad/s and a 20 N harmonic force
at 40 Hz acts on one vertex; the vertex motions must agree, with the mean-axis frame (C_t = C_r
= 0) and with the frame attached to an interface node (C_t, C_r != 0, so the inertia coupling
R C_t q'', C_r q'' and the Coriolis term 2 w x C_t q' carry part of the motion). The FFRF
equations keep the centrifugal load, the gyroscopic coupling and the spin softening (first
order in q, modelkit/mbs/flexible.py); what they leave out is second order in q, of relative
size |q| / edge ~ 1e-4 here.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from conftest import HEX27, needs_hex27
from modelkit.flex.craig_bampton import Rbe3, craig_bampton
from modelkit.flex.model import FEModel
from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import Body, Element, Excitation, FlexibleRef, Marker, Sensor, SolverSettings, System
from modelkit.results.outputs import OutputPlan, sensor_channels
from modelkit.solve.time_integration import integrator

I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
K_BAR, MASS, SPIN = 1e5, 1.0, np.array([0.0, 0.0, 5.0])
VERTICES = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float) / np.sqrt(8)  # edge 1 m
EDGES = list(itertools.combinations(range(4), 2))
SETTINGS = SolverSettings("gen-alpha", 0.2, 5e-5, 2000.0, 1e-6, 1e-9, 1.0, "rest")
FORCE = {"direction": (0.3, 0.5, 0.8), "waveform": "harmonic", "amplitude": 20.0, "offset": 0.0, "frequency": 40.0,
         "sweep_rate": 0.0, "phase": 0.0, "frame": "global", "ramp_time": 0.0}


def tetrahedron_fe() -> FEModel:
    k = np.zeros((12, 12))
    for i, j in EDGES:
        e = VERTICES[j] - VERTICES[i]
        e /= np.linalg.norm(e)
        block = K_BAR * np.outer(e, e)
        for a, b, sign in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            k[3 * a:3 * a + 3, 3 * b:3 * b + 3] += sign * block
    return FEModel(sp.csr_matrix(np.eye(12) * MASS), sp.csr_matrix(k), np.arange(1, 5), VERTICES.copy(), 3)


def flexible_system() -> System:
    # mass and inertia come from the flexible-body data; the rigid values here are not used
    body = Body("tet", 4 * MASS, ((1, 0, 0), (0, 1, 0), (0, 0, 1)), (0, 0, 0), (0, 0, 0), I3,
                flexible=FlexibleRef("tetrahedron.h5", 6), angular_velocity=tuple(SPIN))
    markers = tuple(Marker(f"tet.v{i}", "tet", tuple(VERTICES[i]), I3, node=i + 1) for i in range(4))
    return System("ffrf", "m", "l", (), (body,), markers, (), (Excitation("push", "force", "tet.v0", None, FORCE),),
                  tuple(Sensor(f"v{i}", f"tet.v{i}", "global", ("position",)) for i in range(4)), (0, 0, 0), SETTINGS,
                  ("*",), ("*",), ())


def discrete_system() -> System:
    inertia = ((1e-3, 0, 0), (0, 1e-3, 0), (0, 0, 1e-3))
    bodies = tuple(Body(f"m{i}", MASS, inertia, (0, 0, 0), tuple(VERTICES[i]), I3, velocity=tuple(np.cross(SPIN, VERTICES[i])))
                   for i in range(4))
    markers = tuple(Marker(f"m{i}.c", f"m{i}", (0, 0, 0), I3) for i in range(4))
    springs = tuple(Element(f"bar{i}{j}", "spring_damper", f"m{i}.c", f"m{j}.c",
                            {"stiffness": K_BAR, "damping": 0.0, "free_length": None, "preload": 0.0})
                    for i, j in EDGES)
    return System("discrete", "m", "l", (), bodies, markers, springs, (Excitation("push", "force", "m0.c", None, FORCE),),
                  tuple(Sensor(f"v{i}", f"m{i}.c", "global", ("position",)) for i in range(4)), (0, 0, 0), SETTINGS,
                  ("*",), ("*",), ())


def vertex_paths(system: System, assembly) -> np.ndarray:
    chunks = list(integrator(assembly, system.solver).chunks(system.solver.t_end))
    plans = OutputPlan.of(assembly).sensors
    return np.stack([np.concatenate([sensor_channels(p, c)["position"] for c in chunks]) for p in plans])


def test_reduction_of_the_tetrahedron_is_complete() -> None:
    body = craig_bampton(tetrahedron_fe(), [1, 2, 3], n_modes=3, output_nodes=[4])
    assert body.n_modes == 6 and body.mass == pytest.approx(4 * MASS)
    # elastic frequencies of the tetrahedron: eigenvalues of M^-1 K without the 6 zero ones
    fe = tetrahedron_fe()
    omega2 = np.sort(np.linalg.eigvalsh(fe.stiffness.toarray() / MASS))[6:]
    np.testing.assert_allclose(np.sort(body.frequencies), np.sqrt(omega2) / (2 * np.pi), rtol=1e-9)


def tetrahedron_body(frame: str):
    """The complete reduction with the mean-axis frame, or with the frame attached to an RBE3
    node of vertices 1-3 (the Exudyn convention; the frame then follows three of the four
    masses, so the modes have C_t, C_r != 0 and the FFRF inertia coupling carries the motion)."""
    if frame == "mean_axis":
        return craig_bampton(tetrahedron_fe(), [1, 2, 3], n_modes=3, output_nodes=[4])
    body = craig_bampton(tetrahedron_fe(), [Rbe3(9, None, [1, 2, 3])], n_modes=6, output_nodes=[1, 2, 3, 4],
                         frame_node=9)
    assert body.n_modes == 6 and np.abs(body.ct).max() > 0.5 and np.abs(body.cr).max() > 0.3  # sqrt(kg), sqrt(kg) m
    return body


@pytest.mark.parametrize("frame", ["mean_axis", "attached"])
def test_ffrf_body_moves_like_the_discrete_model(frame: str) -> None:
    flexible = flexible_system()
    body = tetrahedron_body(frame)
    assembly = assemble(flexible, load_flexible=lambda system, b: body)
    ffrf = vertex_paths(flexible, assembly)
    discrete = discrete_system()
    exact = vertex_paths(discrete, assemble(discrete))
    assert np.abs(exact[:, -1] - VERTICES).max() > 0.1  # the spin turned it by 1 rad
    # elastic deformation: the changes of the six edge lengths (about 0.1 mm), free of rigid motion
    stretch = lambda p: np.stack([np.linalg.norm(p[j] - p[i], axis=1) - 1.0 for i, j in EDGES])  # noqa: E731
    s_ffrf, s_exact = stretch(ffrf), stretch(exact)
    assert np.abs(s_exact).max() > 1e-5
    assert np.abs(s_ffrf - s_exact).max() < 1e-2 * np.abs(s_exact).max()
    # and the vertices themselves follow the same path (rigid motion of 0.35 m, force-driven drift)
    assert np.abs(ffrf - exact).max() < 1e-3 * np.abs(exact - exact[:, :1]).max()


def test_spinning_flexible_shaft_precesses_like_a_free_axisymmetric_body() -> None:
    """A free steel shaft (1 m, d = 50 mm, Timoshenko beam, Craig-Bampton with both ends as
    interfaces and 6 fixed-interface modes) spinning at 300 rad/s about its axis with a small
    transverse angular velocity (0.5 rad/s): torque-free, axisymmetric, so by Euler's equations
    the spin component stays constant and the transverse one turns in the body frame at
    lambda = (J_p - J_d) / J_d * Omega with J_p = m d^2 / 8, J_d = m (L^2 / 12 + d^2 / 16) about
    the centre of mass (solid cylinder; Goldstein, Classical Mechanics, 3rd ed., sec. 5.6). The
    coning bends the shaft by < 1e-6 m, far too little to move lambda by 1e-4."""
    from modelkit.flex.beam import Material, Segment, ShaftSpec, build_shaft

    length, d, rho = 1.0, 0.05, 7850.0
    shaft = build_shaft(ShaftSpec([Segment(length, d, 0.0, 20)], Material(2.1e11, 0.3, rho),
                                  named_nodes={"left": 0.0, "right": length}))
    body_data = craig_bampton(shaft.fe, [shaft.named_nodes["left"], shaft.named_nodes["right"]], n_modes=6)
    spin, wobble = 300.0, 0.5
    body = Body("shaft", body_data.mass, I3, (0, 0, 0), (0, 0, 0), I3,
                flexible=FlexibleRef("shaft.h5", body_data.n_modes), angular_velocity=(spin, wobble, 0.0))
    system = System("spin", "m", "l", (), (body,), (), (), (), (), (0, 0, 0),
                    SolverSettings("gen-alpha", 0.05, 2e-5, 5000.0, 1e-6, 1e-9, 1.0, "rest"), ("*",), ("*",), ())
    assembly = assemble(system, load_flexible=lambda s, b: body_data)
    chunks = list(integrator(assembly, system.solver).chunks(system.solver.t_end))
    t = np.concatenate([c.time for c in chunks])
    omega = np.concatenate([c.u[:, 3:6] for c in chunks])  # body frame
    mass = rho * np.pi * d**2 / 4 * length
    j_p, j_d = mass * d**2 / 8, mass * (length**2 / 12 + d**2 / 16)
    precession = (j_p - j_d) / j_d * spin  # rad/s, -299 rad/s: 2.4 turns in 0.05 s
    np.testing.assert_allclose(omega[:, 0], spin, rtol=1e-6)
    np.testing.assert_allclose(np.hypot(omega[:, 1], omega[:, 2]), wobble, rtol=1e-4)
    rate = np.polyfit(t, np.unwrap(np.arctan2(omega[:, 2], omega[:, 1])), 1)[0]
    assert rate == pytest.approx(precession, rel=1e-4)


def test_elastic_frame_without_modes_is_the_rigid_frame() -> None:
    """The bundled elastic bogie frame (components/_data/bogie_frame.h5) with its modes removed
    must move exactly like a rigid body with the same mass, centre of mass and inertia: the FFRF
    rigid part (first moment, inertia about the frame origin) against the rigid-body equations."""
    from dataclasses import replace
    from pathlib import Path

    from modelkit.flex.body_file import read_flexible_body
    from modelkit.kit.folder import read_kit
    from modelkit.kit.resolve import resolve_scenario
    from modelkit.results.outputs import OutputPlan, sensor_channels

    kit_root = Path(__file__).resolve().parents[1]
    kit, problems = read_kit(kit_root)
    assert not problems
    elastic = resolve_scenario(kit, kit.scenarios["frame_shaker"], ["bogie_frame=elastic"], ["sweep_time=0.05 s"])
    elastic = replace(elastic, solver=replace(elastic.solver, t_end=0.05, initial="rest"))
    data = read_flexible_body(kit_root / "components/_data/bogie_frame.h5")
    rigid_data = replace(data, phi=data.phi[:, :, :0], ct=data.ct[:, :0], cr=data.cr[:, :0], g=data.g[:, :0, :0],
                         inertia_gradient=data.inertia_gradient[:0], spin_softening=data.spin_softening[:, :0, :0], m_qq=data.m_qq[:0, :0], k_qq=data.k_qq[:0, :0], frequencies=data.frequencies[:0],
                         modal_damping=None, rayleigh=(0.0, 0.0))
    no_modes = assemble(elastic, load_flexible=lambda s, b: rigid_data)
    # the same frame as a rigid body: inertia about the centre of mass c = m c / m
    c = data.first_moment / data.mass
    j_c = data.inertia - data.mass * (c @ c * np.eye(3) - np.outer(c, c))
    frame = next(b for b in elastic.bodies if b.path == "bogie_frame.frame")
    rigid_frame = replace(frame, mass=data.mass, inertia=tuple(map(tuple, j_c)), com=tuple(c), flexible=None)
    rigid = replace(elastic, bodies=tuple(rigid_frame if b.path == frame.path else b for b in elastic.bodies),
                    markers=tuple(replace(m, node=None) for m in elastic.markers))

    def run(system, assembly):
        chunks = list(integrator(assembly, system.solver).chunks(system.solver.t_end))
        plan = next(p for p in OutputPlan.of(assembly).sensors if p.name == "yaw_damper_left")
        return np.concatenate([sensor_channels(plan, ch)["acceleration"] for ch in chunks])

    a_flex, a_rigid = run(elastic, no_modes), run(rigid, assemble(rigid))
    assert np.abs(a_rigid).max() > 0.1  # the sweep moves it
    np.testing.assert_allclose(a_flex, a_rigid, atol=1e-6 * np.abs(a_rigid).max())


@needs_hex27
def test_attached_frame_cantilever_matches_exudyn() -> None:
    """Exudyn's FFRF dynamic reference (README of shared/data/cantilever_hex27, Exudyn 1.13.6):
    the solid Hex27 cantilever, Craig-Bampton with the root face as one RBE2 node and 12
    fixed-interface modes, the frame attached to that node (as Exudyn's ObjectFFRFreducedOrder),
    held by a 6-DOF spring K = 1e10 N/m, 1e9 N m/rad, D = 1e-4 s K; damping D = beta K with
    beta = 2 * 1 % / omega_1 (Euler-Bernoulli f1, exudyn_ffrf.py); Fz = 100 N sin(2 pi 50 t) spread
    over the 25 tip nodes; gen-alpha rho_inf = 0.9, h = 1e-4 s, from rest: mean tip deflection
    w(0.5 s) = -3.18949e-4 m, max |w| = 1.31909e-3 m. The frame's |C_t| is 3 sqrt(kg): the
    clamp force balances m a + R C_t q''."""
    import scipy.io

    from modelkit.flex.craig_bampton import Rbe2

    matrices = [sp.csr_matrix(scipy.io.mmread(HEX27 / f"{name}.mtx.gz")) for name in ("mass", "stiffness")]
    fe = FEModel(*matrices, np.arange(1025), np.loadtxt(HEX27 / "nodes.csv", delimiter=",", skiprows=1), 3)
    root = np.loadtxt(HEX27 / "root_nodes.txt", dtype=int)
    tip = [int(i) for i in np.loadtxt(HEX27 / "tip_nodes.txt", dtype=int)]
    body_data = craig_bampton(fe, [Rbe2(9001, (0.0, 0.0, 0.0), root)], n_modes=12, output_nodes=tip, frame_node=9001)
    assert np.abs(body_data.ct).max() > 1.0
    side, e_modulus, rho = 0.04, 2.1e11, 7850.0  # README
    omega_1 = 1.875104068711961**2 * np.sqrt(e_modulus * side**4 / 12 / (rho * side**2))  # rad/s, L = 1 m
    body_data.rayleigh, body_data.modal_damping = (0.0, 2 * 0.01 / omega_1), None
    body = Body("beam", body_data.mass, I3, (0.5, 0, 0), (0, 0, 0), I3, flexible=FlexibleRef("cantilever.h5", 12))
    markers = (Marker("ground.clamp", "ground", (0, 0, 0), I3), Marker("beam.root", "beam", (0, 0, 0), I3, node=9001),
               *(Marker(f"beam.tip{i}", "beam", tuple(fe.node_xyz[i]), I3, node=i) for i in tip))
    k_clamp = (1e10,) * 3 + (1e9,) * 3
    clamp = Element("clamp", "bushing", "ground.clamp", "beam.root",
                    {"stiffness": k_clamp, "damping": tuple(1e-4 * k for k in k_clamp), "preload": (0.0,) * 6,
                     "dynamic_factor": 1.0, "frame": "from"})
    force = dict(FORCE, direction=(0.0, 0.0, 1.0), amplitude=100.0 / len(tip), frequency=50.0)
    system = System("cantilever", "m", "l", (), (body,), markers, (clamp,),
                    tuple(Excitation(f"load{i}", "force", f"beam.tip{i}", None, force) for i in tip),
                    tuple(Sensor(f"tip{i}", f"beam.tip{i}", "global", ("position",)) for i in tip), (0, 0, 0),
                    SolverSettings("gen-alpha", 0.5, 1e-4, 1e4, 1e-6, 1e-9, 0.9, "rest"), ("*",), ("*",), ())
    z = vertex_paths(system, assemble(system, load_flexible=lambda s, b: body_data))[:, :, 2]
    w = (z - z[:, :1]).mean(axis=0)
    assert w[-1] == pytest.approx(-3.18949e-4, rel=1e-4)
    assert np.abs(w).max() == pytest.approx(1.31909e-3, rel=1e-4)
