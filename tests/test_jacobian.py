"""The iteration matrix's partial refresh: only the columns of rigid bodies and element states are
differenced again, the modal columns of flexible bodies are kept (modelkit/solve/jacobian.py).

The model is the spring tetrahedron of tests/test_ffrf.py as one flexible body (six elastic
modes), spinning, with a point mass on a spring at one vertex: one rigid node next to the
flexible one.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from modelkit.flex.craig_bampton import craig_bampton
from modelkit.mbs.assembly import assemble
from modelkit.mbs.system import Body, Element, Marker, Sensor
from modelkit.solve import time_integration as ti
from modelkit.solve.gen_alpha import step_residual
from modelkit.solve.jacobian import build_graph, finite_difference

from test_ffrf import I3, VERTICES, flexible_system, tetrahedron_fe

TIP_MASS, TIP_STIFFNESS = 0.5, 2.0e5  # kg, N/m


def tetrahedron_with_tip():
    base = flexible_system()
    tip_at = tuple(1.5 * VERTICES[0])
    tip = Body("tip", TIP_MASS, ((1e-4, 0, 0), (0, 1e-4, 0), (0, 0, 1e-4)), (0, 0, 0), tip_at, I3,
               velocity=tuple(np.cross((0.0, 0.0, 5.0), tip_at)))
    spring = Element("tip_spring", "spring_damper", "tet.v0", "tip.c",
                     {"stiffness": TIP_STIFFNESS, "damping": 2.0, "free_length": None, "preload": 0.0})
    system = replace(base, bodies=base.bodies + (tip,), markers=base.markers + (Marker("tip.c", "tip", (0, 0, 0), I3),),
                     elements=base.elements + (spring,),
                     sensors=base.sensors + (Sensor("tip", "tip.c", "global", ("position",)),))
    body = craig_bampton(tetrahedron_fe(), [1, 2, 3], n_modes=3, output_nodes=[4])
    return system, assemble(system, load_flexible=lambda s, b: body)


def test_partial_difference_keeps_the_modal_columns() -> None:
    system, a = tetrahedron_with_tip()
    integ = ti.integrator(a, system.solver)
    state = (a.pos0.copy(), a.quat0.copy(), a.q0.copy(), a.u0.copy(), a.z0.copy())
    work, scratch = a.new_work(), integ._scratch()
    w = ti.consistent_accelerations(a, 0.0, *state, work)

    def f(x: np.ndarray, out: np.ndarray) -> None:
        step_residual(integ.h, x, w, w, *state, integ.c, integ.h, a.model, work, scratch, out)

    graph = build_graph(a)
    full = finite_difference(graph, w, f, minimum_step=1e-3)
    flexible_columns = graph.columns[int(a.flexible.body[0])]
    rigid_columns = np.setdiff1d(np.arange(graph.n), flexible_columns)
    assert graph.rigid_colours and rigid_columns.size == 6
    marker = full.copy()
    marker.data[:] = 7.0  # a previous matrix whose modal columns are recognisable
    partial = finite_difference(graph, w, f, minimum_step=1e-3, previous=marker).toarray()
    np.testing.assert_array_equal(partial[:, flexible_columns], marker.toarray()[:, flexible_columns])
    np.testing.assert_array_equal(partial[:, rigid_columns], full.toarray()[:, rigid_columns])
    assert np.abs(full.toarray()[:, rigid_columns]).max() > 0.1  # differenced (the tip mass, 0.5 kg), not zero


def test_partial_refresh_gives_the_same_motion(monkeypatch: pytest.MonkeyPatch) -> None:
    # Refreshed after every step that needs an iteration: with the modal columns kept (partial,
    # a full refresh every 10th) and with every refresh full, the motions agree to the Newton
    # tolerance; the matrix only changes the path of the iterations, not where they end.
    system, a = tetrahedron_with_tip()
    monkeypatch.setattr(ti.GenAlpha, "slow_iterations", 1)
    runs = {}
    for every in (1, 10):
        monkeypatch.setattr(ti.GenAlpha, "FULL_REFRESH", every)
        integ = ti.integrator(a, system.solver)
        chunks = list(integ.chunks(0.05))
        runs[every] = (np.concatenate([c.pos for c in chunks]), integ.stats)
    (full, s_full), (partial, s_partial) = runs[1], runs[10]
    assert s_full.jacobian_updates == s_full.full_jacobian_updates > 50
    assert s_partial.full_jacobian_updates < s_partial.jacobian_updates / 5
    motion = np.abs(full - full[:1]).max()
    assert motion > 0.1  # the spin turned it
    assert np.abs(partial - full).max() < 1e-7 * motion
