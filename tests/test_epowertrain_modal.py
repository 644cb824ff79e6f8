"""Seed 004's modal analyses of the e-powertrain with and without the virtual EM spring
(scenarios/epowertrain_modal*.yaml), on the rigid housing and a short settling for speed.

- The swap adds exactly a torsional spring k_EM between rotor and stator: its share of the
  linearised stiffness is k_EM (e e^T) on the twist e = (rotor rotation about the motor axis) -
  (housing rotation about it) (the linear torsional spring law M = k_EM twist, seed 004 Fig. 13).
- With it the drive line can no longer turn against the stator: the shaft-line mode of the bench
  (the drive line on the side shaft to the dynamometer, sqrt(k_s / J_out) / 2 pi with J_out the drive
  line's inertia referred to the output) leaves its place.
- With every real mode kept, the modal method is a regular change of coordinates x = Phi q and gives
  the direct FRF, also through the element states, whose rates here depend on the velocities (F != 0).
- The modal contributions of all complex modes to the inverter-cover acceleration per unit motor
  torque sum to the direct FRF (Ewins, Modal Testing, 2.7).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.linear.frequency_response import response
from modelkit.linear.linearize import element_stiffness, linearize
from modelkit.linear.modal import real_modes
from modelkit.linear.modal_contribution import modal_contributions, state_modes
from modelkit.linear.operating_point import operating_point

KIT = Path(__file__).resolve().parents[1]
K_EM = 80.5e3  # N m/rad, scenarios/epowertrain_modal_em.yaml
K_SIDE_SHAFT = 5e3  # N m/rad, the bench side shaft, loadcases/epowertrain_bench.yaml
I_STAGE_1, I_FINAL = 55 / 22, 97 / 28  # teeth of stage 1 and of the final drive, models/epowertrain.yaml


def linear(scenario: str):
    kit, problems = read_kit(KIT)
    assert not problems
    system = resolve_scenario(kit, kit.scenarios[scenario], ["housing=rigid"], [])
    system = replace(system, analysis=replace(system.analysis, settle=0.1))
    assembly, point = operating_point(system)
    a = system.analysis
    return assembly, point, linearize(assembly, point, a.inputs, a.outputs)


def shaft_polar_inertia(length: float, diameter: float, *packages: float) -> float:
    """kg m^2 of a solid steel shaft (7850 kg/m^3, components/shaft) about its axis, with its seat packages."""
    mass = 7850 * math.pi * diameter ** 2 / 4 * length
    return mass * diameter ** 2 / 8 + sum(packages)


def test_the_em_spring_adds_k_em_on_the_twist_and_the_contributions_sum_to_the_direct_frf() -> None:
    assembly, point, with_em = linear("epowertrain_modal_em")
    share = element_stiffness(assembly, point, "em_spring.spring")
    names = with_em.coordinates
    # the rotor's z axis is the motor axis (global +y), the housing's axes are the global ones
    e = np.zeros(len(names))
    e[names.index("motor.rotor.rz")], e[names.index("housing.housing.ry")] = 1.0, -1.0
    np.testing.assert_allclose(share, K_EM * np.outer(e, e), atol=1e-4 * K_EM)
    for f in (150.0, 577.0, 1200.0):
        mcf = modal_contributions(with_em, "inverter_cover_z", "motor_torque", f, state_modes(with_em))
        direct = with_em.frequency_response(2 * math.pi * f)[0, 0, 0]
        assert mcf.response == pytest.approx(direct, rel=1e-6)
        assert np.sum(mcf.factors) == pytest.approx(1.0, abs=1e-6)


def test_the_shaft_line_mode_of_the_bench_leaves_its_place_with_the_em_spring() -> None:
    # the drive line's inertias from models/epowertrain.yaml (rotor_polar_inertia, the shafts' lengths,
    # diameters and seat_*_polar_inertia)
    rotor_and_input = 0.03 + shaft_polar_inertia(0.27, 0.030, 6e-4)
    intermediate = shaft_polar_inertia(0.27, 0.035, 0.011, 0.0015)
    output = shaft_polar_inertia(0.30, 0.050, 0.1, 0.02)
    j_out = rotor_and_input * (I_STAGE_1 * I_FINAL) ** 2 + intermediate * I_FINAL ** 2 + output
    # one torsional oscillator, the drive line on the side shaft (the dynamometer holds its end): 7.0 Hz
    # (the geared inertias referred to the output by the squared ratio: equal kinetic energy)
    shaft_line = math.sqrt(K_SIDE_SHAFT / j_out) / (2 * math.pi)
    without_em, with_em = (real_modes(linear(s)[2], 60.0)[0] for s in ("epowertrain_modal", "epowertrain_modal_em"))
    assert np.count_nonzero(np.isclose(without_em, shaft_line, rtol=0.02, atol=0.0)) == 1
    assert not np.any(np.isclose(with_em, shaft_line, rtol=0.02, atol=0.0))


def test_the_modal_method_with_every_mode_is_the_direct_frf_through_the_element_states() -> None:
    _, _, with_em = linear("epowertrain_modal_em")
    assert np.any(with_em.state_from_velocity)  # the rates of the motor's and bearings' states depend on x'
    every_mode = 1e5  # Hz, above the model's highest mode (8.5 kHz on the rigid housing)
    assert real_modes(with_em, every_mode)[0].size == with_em.n
    band = np.arange(500.0, 601.0, 25.0)
    np.testing.assert_allclose(response(with_em, band, "modal", every_mode), response(with_em, band), rtol=1e-6)
