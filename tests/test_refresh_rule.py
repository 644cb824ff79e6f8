"""The iteration matrix's refresh by price: when the Newton iterations beyond one per step since
the last refresh have cost as much as a refresh would, the step loop stops for one (the
ski-rental rule, modelkit/solve/time_integration.py GenAlpha._allowance).

The bundled drive unit's run-up (gear meshes and rolling bearings whose stiffness changes with
the load) ages its iteration matrix within milliseconds. With the other trigger switched off
(a step that needs `slow_iterations` iterations), the rule alone must keep refreshing it from
the first refresh of the run on: before an iteration of the run had been timed its price was
unknown, and the matrix of t = 0 stayed for the whole run (1 refresh, 5.0 iterations per step
over 0.2 s, against about 40 refreshes and 2.9 iterations per step).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.solve import time_integration as ti

KIT = Path(__file__).resolve().parents[1]


def test_the_price_rule_refreshes_an_ageing_matrix_from_the_start(monkeypatch: pytest.MonkeyPatch) -> None:
    kit, _ = read_kit(KIT)
    system = resolve_scenario(kit, kit.scenarios["drive_unit_runup"], [])
    system = replace(system, solver=replace(system.solver, t_end=0.2))
    monkeypatch.setattr(ti.GenAlpha, "slow_iterations", 10**6)  # the price rule alone
    integ = ti.integrator(assemble(system), system.solver)
    for _ in integ.chunks(system.solver.t_end):
        pass
    s = integ.stats
    assert s.jacobian_updates >= 10
    assert s.newton_iterations / s.steps < 4.0
