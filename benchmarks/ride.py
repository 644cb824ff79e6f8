#!/usr/bin/env python3
"""The bundled EMU with the elastic frame and housings against the rigid one, in one process.

    python benchmarks/ride.py [--scenario emu_60kmh|accel_ride] [--t-end 0.6] [--json out.json]

Scenario `emu_60kmh` (the regional EMU at a constant 60 km/h on an irregular track; the motors
nearly unloaded) or `accel_ride` (its first --t-end seconds: from rest at the full motor torque,
the gears and bearings loaded as in most of the ride), once as
bundled (rigid frame and housings, 178 DOF) and once with `car.motor_bogie.bogie_frame=elastic`
and `*.housing=elastic` (496 DOF, 318 of them modal), integrated for --t-end seconds after a
short warm-up run of each (so numba's cache is loaded and the kernels are hot). Printed for both:
CPU time per step (process time: the machines are shared), Newton iterations per step, iteration
matrix updates (all, and those that differenced the modal columns too), the CPU time in the
finite differences, in the LU factorisations and inside the compiled step loop, the entries of
L + U, and the ratio elastic / rigid. The ride's speed target (issue 7) is about the elastic
variant; the window of 0.6 s includes the start transient (irregularity fading in), the later
part of it is the steady state.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path

from modelkit.kit.folder import read_kit
from modelkit.kit.resolve import resolve_scenario
from modelkit.mbs.assembly import assemble
from modelkit.solve import gen_alpha
from modelkit.solve import time_integration as ti

KIT = Path(__file__).resolve().parents[1]
ELASTIC = ("car.motor_bogie.bogie_frame=elastic", "*.housing=elastic")


@dataclass
class Timers:
    """CPU seconds in the three parts of a run that are not Python glue."""

    differences: float = 0.0
    factors: float = 0.0
    step_loop: float = 0.0
    entries: int = 0  # of L + U at the last factorisation


def _timed(timers: Timers) -> None:
    """Wrap the integrator's finite differences, factorisations and step loop to count CPU time."""
    fd, factor, integrate = ti.finite_difference, ti.factor, gen_alpha.integrate

    def differences(*args, **kw):
        t0 = time.process_time()
        try:
            return fd(*args, **kw)
        finally:
            timers.differences += time.process_time() - t0

    def factors(*args, **kw):
        t0 = time.process_time()
        try:
            result = factor(*args, **kw)
            timers.entries = result.entries
            return result
        finally:
            timers.factors += time.process_time() - t0

    def step_loop(*args):
        t0 = time.process_time()
        try:
            return integrate(*args)
        finally:
            timers.step_loop += time.process_time() - t0

    ti.finite_difference, ti.factor, gen_alpha.integrate = differences, factors, step_loop


def run(scenario: str, impl: tuple[str, ...], t_end: float, timers: Timers) -> dict:
    kit, _ = read_kit(KIT)
    system = resolve_scenario(kit, kit.scenarios[scenario], list(impl))
    system = replace(system, solver=replace(system.solver, t_end=t_end))
    assembly = assemble(system)
    for _ in ti.integrator(assembly, system.solver).chunks(0.002):  # warm-up: cache load, hot kernels
        pass
    for name in ("differences", "factors", "step_loop"):
        setattr(timers, name, 0.0)
    integrator = ti.integrator(assembly, system.solver)
    started = time.process_time()
    for _ in integrator.chunks(t_end):
        pass
    cpu = time.process_time() - started
    s = integrator.stats
    return {"dof": system.dof.total, "steps": s.steps, "cpu_s": cpu, "us_per_step": cpu / s.steps * 1e6,
            "newton_per_step": s.newton_iterations / s.steps, "jacobian_updates": s.jacobian_updates,
            "full_jacobian_updates": s.full_jacobian_updates, "differences_s": timers.differences,
            "factors_s": timers.factors, "step_loop_s": timers.step_loop, "lu_entries": timers.entries}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", choices=["emu_60kmh", "accel_ride"], default="emu_60kmh")
    parser.add_argument("--t-end", type=float, default=0.6, help="simulated seconds (default 0.6)")
    parser.add_argument("--json", type=Path, help="write the figures to this file")
    args = parser.parse_args()
    timers = Timers()
    _timed(timers)
    results = {"rigid": run(args.scenario, (), args.t_end, timers),
               "elastic": run(args.scenario, ELASTIC, args.t_end, timers)}
    print(f"{args.scenario}, {args.t_end:g} s, CPU time")
    print("| variant | DOF | us/step | Newton/step | updates (full) | differences s | factors s | step loop s | L + U |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, r in results.items():
        print(f"| {name} | {r['dof']} | {r['us_per_step']:.0f} | {r['newton_per_step']:.2f} | {r['jacobian_updates']} "
              f"({r['full_jacobian_updates']}) | {r['differences_s']:.2f} | {r['factors_s']:.2f} | "
              f"{r['step_loop_s']:.2f} | {r['lu_entries']} |")
    print(f"elastic / rigid time per step: {results['elastic']['us_per_step'] / results['rigid']['us_per_step']:.2f}")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
