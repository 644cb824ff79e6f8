"""Ball bearings inside a simulated system: a rigid shaft on two deep-groove ball bearings
(6216-like: 10 balls of 19.05 mm on a 110 mm pitch circle, zero clearance) under gravity.

By symmetry each bearing carries half the weight; the static sag must be the radial approach
at which one bearing's load equals m g / 2 (the element law alone, modelkit/mbs/elements/
ball_bearing.py, cross-checked against Harris and Stribeck in tests/test_bearings.py), and a
time run from that equilibrium must stay there while the shaft spins (the cage turns, the
varying compliance makes only a small ripple).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from modelkit.mbs.assembly import assemble
from modelkit.mbs.elements import ball_bearing as bb
from modelkit.mbs.families import FAMILIES
from modelkit.mbs.system import Body, Element, Marker, SolverSettings, System
from modelkit.solve.static import static_equilibrium
from modelkit.solve.time_integration import integrator

I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
MASS, G = 200.0, 9.81
# bearing axis = marker z: the shaft lies along global z, gravity along -x (radial)
PROPS = {"balls": 10, "ball_diameter": 19.05e-3, "pitch_diameter": 0.110, "contact_angle": 0.0,
         "radial_clearance": 0.0, "inner_conformity": 0.52, "outer_conformity": 0.53, "youngs_modulus": 2.08e11,
         "poisson_ratio": 0.3, "damping": 200.0}


def shaft_on_bearings(spin: float = 0.0) -> System:
    assert set(PROPS) == set(FAMILIES["ball_bearing"].properties)
    shaft = Body("shaft", MASS, ((4.0, 0, 0), (0, 4.0, 0), (0, 0, 0.3)), (0, 0, 0), (0, 0, 0), I3,
                 angular_velocity=(0.0, 0.0, spin))
    markers = (Marker("shaft.a", "shaft", (0, 0, -0.4), I3), Marker("shaft.b", "shaft", (0, 0, 0.4), I3),
               Marker("seat.a", "ground", (0, 0, -0.4), I3), Marker("seat.b", "ground", (0, 0, 0.4), I3))
    elements = (Element("bearing_a", "ball_bearing", "shaft.a", "seat.a", PROPS, 1),
                Element("bearing_b", "ball_bearing", "shaft.b", "seat.b", PROPS, 1))
    settings = SolverSettings("gen-alpha", 0.05, 2e-5, 5000.0, 1e-6, 1e-9, 0.9, "static")
    return System("b", "m", "l", (), (shaft,), markers, elements, (), (), (-G, 0.0, 0.0), settings, ("*",), ("*",), ())


def expected_sag() -> float:
    params = bb.pack(PROPS)
    # the shaft moves by -x against the seat; the seat then feels F_x < 0 ... solve |F_x| = m g / 2
    return brentq(lambda x: abs(bb.seat_load(params, [-x, 0, 0, 0, 0, 0])[0]) - MASS * G / 2, 1e-9, 1e-3,
                  xtol=1e-16, rtol=1e-13)


def test_static_sag_on_two_ball_bearings() -> None:
    assembly = assemble(shaft_on_bearings())
    pos, quat, q, z, iterations = static_equilibrium(assembly)
    sag = -pos[0, 0]
    assert sag == pytest.approx(expected_sag(), rel=1e-6)
    assert abs(pos[0, 1]) < 1e-9 * sag and abs(pos[0, 2]) < 1e-9 * sag


def test_spinning_shaft_stays_at_its_equilibrium() -> None:
    spin = 2 * math.pi * 25  # 1500 rpm
    system = shaft_on_bearings(spin)
    chunks = list(integrator(assemble(system), system.solver).chunks(system.solver.t_end))
    x = np.concatenate([c.pos[:, 0, 0] for c in chunks])
    # the ball-pass frequency Z (1 - gamma) / 2 f_spin modulates the sag by the 0.8 % stiffness ripple
    assert np.abs(-x / expected_sag() - 1).max() < 0.02
    # cage (ball-pass) rate without slip, outer ring at rest (Harris & Kotzalas ch. 8):
    # w_c = (1 - D cos(a) / d_m) / 2 w_i = 0.41341 w_i. The run starts at the equilibrium (cage
    # angle 0) with the full spin, which no bearing torque changes, and the shaft does not tilt, so
    # each cage turns through w_c t up to rounding; rel. 1e-6 leaves room (a tilt of 1.4e-3 rad,
    # cos = 1 - 1e-6, would use it up)
    ratio = 0.5 * (1.0 - PROPS["ball_diameter"] * math.cos(PROPS["contact_angle"]) / PROPS["pitch_diameter"])
    assert ratio == pytest.approx(0.41341, abs=1e-5)
    time = np.concatenate([c.time for c in chunks])
    cage = np.concatenate([c.z for c in chunks])
    assert cage[-1] == pytest.approx([ratio * spin * time[-1]] * 2, rel=1e-6)
