"""Static equilibrium (modelkit/solve/static.py) against closed forms, and the operating points
of the linear analyses that build on it (modelkit/linear/operating_point.py)."""

from __future__ import annotations

import numpy as np
import pytest

from dynamics_helpers import body, bushing, marker, spring_damper, system
from modelkit.mbs.assembly import assemble
from modelkit.solve.static import static_equilibrium


def test_gravity_free_equilibrium_converges_at_the_round_off_of_its_loads() -> None:
    # Body a hangs on a spring to ground (k1, free length L0 = its initial length, preload P in
    # tension: T = k1 (L - L0) + P); body b is joined to a by a bushing and nothing else. Without
    # gravity the equilibrium is T = 0: L = L0 - P / k1, and b follows a with the bushing unloaded
    # (Hooke's law of each element). 10 m from the origin with k = 1e9 N/m the residual of the
    # equilibrium is k eps |x| ~ 2e-6 N, far above a fixed 1e-10 N.
    k1, k2, preload, l0 = 1.0e9, 1.0e9, 1.0e6, 1.0
    s = system([body("a", 5.0, position=(10.0, 0, 0)), body("b", 2.0, position=(10.5, 0, 0))],
               [marker("anchor", "ground", (10.0 - l0, 0, 0)), marker("a.c", "a"), marker("a.joint", "a", (0.5, 0, 0)),
                marker("b.c", "b")],
               [spring_damper("spring", "anchor", "a.c", k1, free_length=l0, preload=preload),
                bushing("joint", "a.joint", "b.c", (k2,) * 3 + (1e6,) * 3)])
    pos, quat, _, _, iterations = static_equilibrium(assemble(s))
    shift = preload / k1  # 1 mm towards the anchor
    np.testing.assert_allclose(pos[0], [10.0 - shift, 0.0, 0.0], rtol=0, atol=1e-9 * shift)
    np.testing.assert_allclose(pos[1], [10.5 - shift, 0.0, 0.0], rtol=0, atol=1e-9 * shift)
    np.testing.assert_allclose(np.abs(quat[:, 0]), 1.0, atol=1e-12)
    assert iterations < 50
