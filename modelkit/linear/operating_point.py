"""The state to linearise about (the scenario's `analysis: at`).

- `static`: the static equilibrium (modelkit/solve/static.py: poses, modal coordinates and element
  states) under the operating loads at their full value (`switched_on`: constant force and torque
  excitations and the traction motors' mean torque, without their switch-on ramps; harmonic,
  swept and tabulated excitations and the motors' torque ripple and radial-force orders are the
  dynamic excitation and are left out), with the scenario's initial velocities; a rotor given an
  initial spin keeps it. (The time integration's `initial: static` is the equilibrium under the
  loads at t = 0 instead, where a ramp has not yet switched them on.)
- `speed=<angular speed>`: a steady state at that speed. Every `prescribed_rotation` drive of the
  loadcase is set to the speed, reached by a linear ramp over the first half of the settle time
  and then held; the time integration runs for the settle time from rest and its last state is
  the point. A loadcase without drives (a powertrain started at its kinematic speeds) and
  `speed=<velocity>` (a train) scale the initial motion (velocities and angular velocities of
  all bodies) by speed / reference speed instead and let it settle as well; the reference is
  the first operating channel of the loadcase of that kind (`speed_of`, `velocity_of`) in the
  initial state, else the fastest body. The set point of every speed-controlled traction motor
  (`control: speed`, its `target_speed`) follows the speed by the same ratio: with drives its
  loadcase value at the end of its profile times speed / (the first drive's final speed), ramped
  in with the drives; without, its value at t = 0 times speed / reference speed, from t = 0 (the
  loadcase's initial motion belongs to its set point at t = 0). During the spin-up only the
  operating loads act (`operating_loads`: as for `static`, with the switch-on ramps). Settle rule: the second half of the settle time (default 0.5 s)
  must span several time constants of the least damped mode that the spin-up excites
  (t > 3 / (zeta omega)); the bench drive unit (scenario quickstart_frf) needs 1 s: its linear
  model from a 0.5 s run is 1 % off a time run with a small sine, from 1 s 0.3 %.
- `t=<time>`: the sample of the scenario's result file at that time (the bodies' states, modal
  coordinates and element states as written by `modelkit run`). The time must be one of the
  samples (to SAMPLE_TOLERANCE of the sample period): a state interpolated between two samples
  is not a state of the run - the deflections of stiff contacts (bearings and meshes at 1e8 -
  1e9 N/m) change by micrometres between samples at the mesh frequencies, so an interpolated
  pose carries contact forces and contact states (which rollers and teeth carry load) of neither
  sample, and element states (integrators, cage and rotor angles) interpolated on their own do
  not match it - and the nearest sample would silently move the point in time.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from modelkit.kit.errors import KitError, Where
from modelkit.mbs.assembly import Assembly, assemble
from modelkit.mbs.system import System
from modelkit.results.reader import open_result
from modelkit.solve.static import EquilibriumError, static_equilibrium
from modelkit.solve.time_integration import SolverFailure, integrator


# `at: t=` must lie on a sample to this fraction of the sample period
SAMPLE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class OperatingPoint:
    """A state of an assembled system (the arrays of modelkit.mbs.forces.evaluate)."""

    t: float  # s, the time the excitations and drives are evaluated at
    pos: np.ndarray  # (nb, 3) m, COM of rigid bodies, frame origin of flexible ones
    quat: np.ndarray  # (nb, 4) body to global
    q: np.ndarray  # (nq,) modal coordinates
    u: np.ndarray  # (6 nb + nq,) velocity (global), angular velocity (body frame), modal velocities
    z: np.ndarray  # (nz,) element states
    label: str = "static"


def static_point(assembly: Assembly, t: float = 0.0) -> OperatingPoint:
    """The static equilibrium at time t with the initial velocities of the system."""
    try:
        pos, quat, q, z, _ = static_equilibrium(assembly, t)
    except EquilibriumError as exc:
        raise KitError(f"at: static: {exc}; try `at: speed=0 rpm` (the state after settling from rest)") from None
    return OperatingPoint(t, pos, quat, q, assembly.u0.copy(), z, "static")


def reference_speed(system: System, unit: str) -> float:
    """The speed (rad/s or m/s) of the system's initial motion that `speed=` scales: the first
    operating channel of that kind (`speed_of`, `velocity_of`), else the fastest body."""
    bodies = {b.path: b for b in system.bodies}
    markers = {m.path: m for m in system.markers}

    def motion(path: str | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Angular velocity, velocity and z axis of a marker (global) in the initial state."""
        m = markers[path] if path else None
        body = bodies.get(m.body) if m else None
        if body is None:
            return np.zeros(3), np.zeros(3), np.array([0.0, 0.0, 1.0])
        r, w = np.array(body.rotation), np.array(body.angular_velocity)
        arm = r @ (np.array(m.position) - np.array(body.com))
        return w, np.array(body.velocity) + np.cross(w, arm), r @ np.array(m.rotation)[:, 2]

    kind = "speed" if unit == "rad/s" else "velocity"
    for op in system.operating:
        if op.kind == kind == "speed":
            w, _, axis = motion(op.marker)
            return float(axis @ w - axis @ motion(op.reference)[0])
        if op.kind == kind == "velocity":
            return float(np.array(op.direction) @ motion(op.marker)[1])
    field = "angular_velocity" if unit == "rad/s" else "velocity"
    return max((float(np.linalg.norm(getattr(b, field))) for b in system.bodies), default=0.0)


# traction_motor properties that are the motor's dynamic excitation, not its operating load: the
# torque ripple and the radial-force orders (at standstill their angle stays where it starts, so
# a ripple of a few per cent would stay on the mean torque as an unbalanced constant torque)
MOTOR_ORDERS = ("torque_orders", "radial_force_orders")


def operating_loads(system: System) -> System:
    """The system under its operating loads only: force and torque excitations with a `constant`
    waveform (harmonic, swept and tabulated ones are the dynamic excitation) and the traction
    motors' mean air-gap torque (no torque ripple or radial-force orders)."""
    excitations = tuple(x for x in system.excitations if x.family not in ("force", "torque")
                        or x.properties["waveform"] == "constant")
    elements = tuple(replace(e, properties={k: v for k, v in e.properties.items() if k not in MOTOR_ORDERS})
                     if e.family == "traction_motor" else e for e in system.elements)
    return replace(system, excitations=excitations, elements=elements)


def switched_on(system: System) -> System:
    """The system with its operating loads at their full value from t = 0: the switch-on ramps
    (`ramp_time`) of the force and torque excitations and of the traction motors' torque removed.
    Drives keep theirs (a static point has its drives at their speed at t = 0)."""
    loads = operating_loads(system)

    def at_once(x):
        return replace(x, properties={**x.properties, "ramp_time": 0.0}) if "ramp_time" in x.properties else x

    return replace(loads, excitations=tuple(at_once(x) if x.family in ("force", "torque") else x for x in loads.excitations),
                   elements=tuple(at_once(e) if e.family == "traction_motor" else e for e in loads.elements))


def _final_speed(drive) -> float:
    """The speed (rad/s) a prescribed_rotation drive of the loadcase ends at (its profile's last row
    or its constant speed)."""
    profile = drive.properties.get("profile")
    return float(profile[-1][1]) if profile else float(drive.properties["speed"])


def _with_set_points(system: System, ratio: float | None, at_end: bool, ramp: float, settle: float,
                     what: str) -> tuple:
    """The elements with every speed-controlled traction motor's set point (`target_speed`) scaled
    by `ratio`: its loadcase value at the end of its profile (`at_end`, matching a drive's final
    speed) or at t = 0 (matching the initial motion), reached by a linear ramp over `ramp` s and
    held to `settle` s. `what` names the reference in the error when there is no ratio."""
    elements = []
    for e in system.elements:
        if e.family != "traction_motor" or e.properties.get("control") != "speed":
            elements.append(e)
            continue
        if ratio is None:
            raise KitError(f"at: speed=: the set point of the speed-controlled motor '{e.path}' cannot follow the "
                           f"speed: {what}")
        table = e.properties["target_speed"]
        target = ratio * float(table[-1][1] if at_end else table[0][1])
        rows = ((0.0, 0.0), (ramp, target), (settle, target)) if ramp > 0.0 else ((0.0, target), (settle, target))
        elements.append(replace(e, properties={**e.properties, "target_speed": rows}))
    return tuple(elements)


def spin_up_system(system: System, speed: float, unit: str, settle: float) -> System:
    """The system at `speed` (rad/s or m/s) with its operating loads only, integrated over
    `settle` s: an angular speed sets the prescribed_rotation drives where the loadcase has any;
    otherwise the initial motion is scaled by speed / reference_speed. The set points of
    speed-controlled motors follow: scaled by speed / (the first drive's final speed), reached
    with the drives, or by speed / reference_speed from t = 0 (module docstring)."""
    system = operating_loads(system)
    excitations = system.excitations
    bodies = system.bodies
    drives = [x for x in excitations if x.family == "prescribed_rotation"]
    if unit == "rad/s" and drives:
        excitations = tuple(
            replace(x, properties={**{k: v for k, v in x.properties.items() if k != "profile"}, "speed": speed,
                                   "ramp_time": 0.5 * settle}) if x.family == "prescribed_rotation" else x
            for x in excitations)
        final = _final_speed(drives[0])
        elements = _with_set_points(system, speed / final if final else None, True, 0.5 * settle, settle,
                                    f"the drive '{drives[0].path}' of loadcase '{system.loadcase}' ends at rest")
    else:
        reference = reference_speed(system, unit)
        if reference == 0.0:
            what = "no prescribed_rotation drive and no initial angular velocity" if unit == "rad/s" else \
                "no body an initial velocity"
            raise KitError(f"at: speed={speed:g} {unit}: the loadcase '{system.loadcase}' gives {what} "
                           "(initial_motion) to set to that speed")
        ratio = speed / reference
        bodies = tuple(replace(b, velocity=tuple(ratio * v for v in b.velocity),
                               angular_velocity=tuple(ratio * w for w in b.angular_velocity)) for b in bodies)
        elements = _with_set_points(system, ratio, False, 0.0, settle, "")
    solver = replace(system.solver, t_end=settle, initial="rest")
    return replace(system, bodies=bodies, elements=elements, excitations=excitations, solver=solver)


def speed_label(speed: float, unit: str) -> str:
    """`speed=3000 rpm` or `speed=60 km/h` of an SI speed (rad/s or m/s)."""
    return f"speed={speed * 30.0 / math.pi:.6g} rpm" if unit == "rad/s" else f"speed={speed * 3.6:.6g} km/h"


def steady_state_point(system: System, speed: float, unit: str, settle: float) -> tuple[Assembly, OperatingPoint]:
    """The assembly driven at the speed and its last state after `settle` s (module docstring)."""
    spun = spin_up_system(system, speed, unit, settle)
    assembly = assemble(spun)
    integ = integrator(assembly, spun.solver)
    last = None
    try:
        for chunk in integ.chunks(settle):
            last = chunk
    except SolverFailure as exc:
        raise KitError(f"at: speed: the spin-up failed: {exc}") from None
    assert last is not None
    return assembly, OperatingPoint(float(last.time[-1]), last.pos[-1].copy(), last.quat[-1].copy(),
                                    last.q[-1].copy(), last.u[-1].copy(), last.z[-1].copy(),
                                    speed_label(speed, unit))


def result_point(assembly: Assembly, path: Path, t: float) -> OperatingPoint:
    """The sample of result file `path` at time t (s); a time between samples is an error
    (module docstring)."""
    where = Where(Path(path))
    with open_result(path) as result:
        if result.attrs.get("scenario_sha256") != assembly.system.scenario_sha256:
            raise KitError("the result file was written by a different version of the scenario (its hash differs); "
                           "run it again", where)
        time = result.time
        if time.size == 0:
            raise KitError("the result file has no samples", where)
        i = int(np.argmin(np.abs(time - t)))
        period = float(time[1] - time[0]) if time.size > 1 else 0.0
        tolerance = SAMPLE_TOLERANCE * period + 1e-12
        if t < time[0] - tolerance or t > time[-1] + tolerance:
            raise KitError(f"at: t={t:g} s is outside the result ({time[0]:g} s to {time[-1]:g} s)", where)
        if abs(time[i] - t) > tolerance:
            before, after = time[time < t][-1], time[time > t][0]
            raise KitError(f"at: t={t:.10g} s lies between the samples {before:.10g} s and {after:.10g} s of the "
                           f"result (every {period:.6g} s); the linearisation point must be a sample, not a state "
                           "interpolated between two", where)
        nb_ = assembly.n_bodies
        pos, quat, u = np.zeros((nb_, 3)), np.zeros((nb_, 4)), np.zeros(6 * nb_ + assembly.n_modal)
        q = np.zeros(assembly.n_modal)
        channels = {c[0] for c in result.channels()}
        flex = assembly.flexible
        modal = {int(b): (int(o), int(n)) for b, o, n in zip(flex.body, flex.qo, flex.n)}
        for b, body in enumerate(assembly.body_paths):
            g = f"bodies/{body}"
            if f"{g}/position" not in channels:
                raise KitError(f"the result file has no states of body '{body}' (the scenario's `outputs: bodies` "
                               "must include every body for a linearisation at t=)", where)
            pos[b] = result[f"{g}/position"].data[i]
            quat[b] = result[f"{g}/quaternion"].data[i]
            u[6 * b:6 * b + 3] = result[f"{g}/velocity"].data[i]
            u[6 * b + 3:6 * b + 6] = result[f"{g}/angular_velocity"].data[i]
            if b in modal:
                o, n = modal[b]
                q[o:o + n] = result[f"{g}/modal"].data[i]
                u[6 * nb_ + o:6 * nb_ + o + n] = result[f"{g}/modal_velocity"].data[i]
        z = np.zeros(assembly.n_states)
        if assembly.n_states:
            if "states" not in channels:
                raise KitError("the result file has no element states (/states); run the scenario again", where)
            names = json.loads(result.attributes("states")["names"])
            if tuple(names) != assembly.state_names():
                raise KitError("the element states of the result file do not match the scenario", where)
            z = result["states"].data[i]
        return OperatingPoint(float(time[i]), pos, quat / np.linalg.norm(quat, axis=1)[:, None], q, u, z,
                              f"t={float(time[i]):g} s")


def operating_point(system: System, result_file: Path | None = None) -> tuple[Assembly, OperatingPoint]:
    """The assembly and the point of `system.analysis` (at, settle); `result_file` for at: t=."""
    analysis = system.analysis
    if analysis.at == "speed":
        return steady_state_point(system, analysis.at_value, analysis.at_unit, analysis.settle)
    if analysis.at == "time":
        if result_file is None:
            raise KitError("at: t= needs the scenario's result file")
        assembly = assemble(system)
        return assembly, result_point(assembly, result_file, analysis.at_value)
    assembly = assemble(switched_on(system))
    return assembly, static_point(assembly)
