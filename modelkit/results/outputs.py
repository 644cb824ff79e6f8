"""What a run writes: sensors (marker motions), element loads, body states, from integrator chunks.

Sensor kinematics of a marker at offset s from its body's COM (vectors in the global frame):
x = r + R s, v = v_c + w x R s, a = a_c + alpha x R s + w x (w x R s); the marker frame is R A
(A its frame in the body). Sensors in a body frame resolve the same vectors and the marker frame
in that body's axes (position relative to its COM).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from modelkit.kit.globs import path_matches
from modelkit.mbs import prescribed
from modelkit.mbs.rotations import rotation_exps
from modelkit.mbs.assembly import Assembly
from modelkit.mbs.families import FAMILIES
from modelkit.solve.time_integration import Chunk


def rotations(quat: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotation matrices of (..., 4) unit quaternions (w, x, y, z)."""
    w, x, y, z = np.moveaxis(quat, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def driven_marker_motion(plan: SensorPlan, times: np.ndarray) -> tuple[np.ndarray, ...]:
    """Marker motion on a body with prescribed motion: x, v, a, body rotation, omega, alpha."""
    kin, tables, _ = plan.kinematics
    n = kin[0].shape[0]
    state = [np.zeros((n, 3)), np.zeros((n, 3, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))]
    work = np.zeros((3, 3))
    k = plan.body
    x, v, a, omega, alpha = (np.zeros((times.size, 3)) for _ in range(5))
    rot = np.zeros((times.size, 3, 3))
    for i, t in enumerate(times):
        prescribed.states(float(t), kin[0], kin[1], tables[0], tables[1], *state, work)
        x[i], rot[i], v[i], omega[i], a[i], alpha[i] = (s[k] for s in state)
    s = rot @ plan.offset
    x += s
    v += np.cross(omega, s)
    a += np.cross(alpha, s) + np.cross(omega, np.cross(omega, s))
    return x, v, a, rot, omega, alpha


def node_frame(plan: SensorPlan, chunk: Chunk) -> np.ndarray:
    """(k, 3, 3) axes of the FE node of a marker (global): the floating frame's rotation times
    the node's small rotation exp(Phi_r q)."""
    flex = plan.flexible
    j = plan.body
    f = int(flex.node_flex[j])
    b, qo, n, po = int(flex.body[f]), int(flex.qo[f]), int(flex.n[f]), int(flex.node_po[j])
    phi_r = flex.node_phi[po + 3 * n:po + 6 * n].reshape(3, n)
    small = np.zeros((chunk.time.shape[0], 3, 3))
    rotation_exps(np.ascontiguousarray(chunk.q[:, qo:qo + n] @ phi_r.T), small)
    return rotations(chunk.quat[:, b]) @ small


def node_marker_motion(plan: SensorPlan, chunk: Chunk) -> tuple[np.ndarray, ...]:
    """Motion of a marker on an FE node of a flexible body: the node moves by Phi q in the
    floating frame (x = r + R (X + Phi_t q + s'), s' the marker offset turned by the node's small
    rotation Phi_r q); returns x, v, a, node frame, omega, alpha (global)."""
    flex, nb6 = plan.flexible, plan.kinematics[2]
    j = plan.body
    f = int(flex.node_flex[j])
    b, qo, n, po = int(flex.body[f]), int(flex.qo[f]), int(flex.n[f]), int(flex.node_po[j])
    phi = flex.node_phi[po:po + 6 * n].reshape(6, n)
    q, qd, qdd = chunk.q[:, qo:qo + n], chunk.u[:, nb6 + qo:nb6 + qo + n], chunk.w[:, nb6 + qo:nb6 + qo + n]
    ut, th = q @ phi[:3].T, q @ phi[3:].T
    vt, wr = qd @ phi[:3].T, qd @ phi[3:].T
    at, ar = qdd @ phi[:3].T, qdd @ phi[3:].T
    r = rotations(chunk.quat[:, b])
    w_b, al_b = chunk.u[:, 6 * b + 3:6 * b + 6], chunk.w[:, 6 * b + 3:6 * b + 6]
    offset = plan.offset + np.cross(th, plan.offset)
    p = flex.node_x[j] + ut + offset
    rel_v = np.cross(w_b, p) + vt + np.cross(wr, offset)
    rel_a = (np.cross(al_b, p) + np.cross(w_b, np.cross(w_b, p)) + 2 * np.cross(w_b, vt + np.cross(wr, offset)) + at
             + np.cross(ar, offset))
    rot = lambda v: np.einsum("kij,kj->ki", r, v)  # noqa: E731
    x = chunk.pos[:, b] + rot(p)
    v = chunk.u[:, 6 * b:6 * b + 3] + rot(rel_v)
    a = chunk.w[:, 6 * b:6 * b + 3] + rot(rel_a)
    return x, v, a, node_frame(plan, chunk), rot(w_b + wr), rot(al_b + ar + np.cross(w_b, wr))


def quaternions(rot: np.ndarray) -> np.ndarray:
    """(k, 4) unit quaternions (w, x, y, z; w >= 0) of (k, 3, 3) rotation matrices."""
    w = 0.5 * np.sqrt(np.maximum(0.0, 1.0 + rot[:, 0, 0] + rot[:, 1, 1] + rot[:, 2, 2]))
    x = 0.5 * np.sqrt(np.maximum(0.0, 1.0 + rot[:, 0, 0] - rot[:, 1, 1] - rot[:, 2, 2]))
    y = 0.5 * np.sqrt(np.maximum(0.0, 1.0 - rot[:, 0, 0] + rot[:, 1, 1] - rot[:, 2, 2]))
    z = 0.5 * np.sqrt(np.maximum(0.0, 1.0 - rot[:, 0, 0] - rot[:, 1, 1] + rot[:, 2, 2]))
    x = np.copysign(x, rot[:, 2, 1] - rot[:, 1, 2])
    y = np.copysign(y, rot[:, 0, 2] - rot[:, 2, 0])
    z = np.copysign(z, rot[:, 1, 0] - rot[:, 0, 1])
    q = np.stack([w, x, y, z], axis=1)
    return q / np.linalg.norm(q, axis=1)[:, None]


@dataclass(frozen=True)
class SensorPlan:
    name: str
    marker: str
    kind: str  # "free", "driven" (prescribed motion), "ground" (also fixed bodies) or "node" (FE node)
    body: int  # index among the free bodies, the driven bodies or the node rows
    offset: np.ndarray  # from the COM, body frame (or global position for ground markers)
    rotation: np.ndarray  # marker frame in the body frame (global for ground markers)
    frame: str
    frame_body: int  # -1: global
    quantities: tuple[str, ...]
    kinematics: tuple  # (prescribed-motion arrays, tables, 6 nb) of the model
    flexible: object = None  # the model's Flexible arrays, for markers on FE nodes


@dataclass(frozen=True)
class OperatingPlan:
    """How to compute one /operating channel from the samples (system.Operating)."""

    name: str
    kind: str
    marker: SensorPlan | None
    reference: SensorPlan | None
    direction: np.ndarray | None
    source: str | None
    order: float
    unit: str
    display_unit: str
    description: str
    value_column: tuple[int, int, float] | None = None  # kind "value": element row, value index, scale


OPERATING_UNITS = {"speed": "rad/s", "velocity": "m/s", "value": "rad/s", "order": "Hz"}


@dataclass(frozen=True)
class OutputPlan:
    sensors: list[SensorPlan]
    bodies: list[int]
    elements: list[int]
    operating: list[OperatingPlan]

    @staticmethod
    def of(assembly: Assembly) -> OutputPlan:
        system = assembly.system
        body_index = {p: i for i, p in enumerate(assembly.body_paths)}
        marker_index = {p: i for i, p in enumerate(assembly.marker_paths)}
        markers = assembly.model.markers

        def plan(name: str, marker: str, frame: str, quantities: tuple[str, ...]) -> SensorPlan:
            m = marker_index[marker]
            kind, row = assembly.body_row(int(markers.body[m]))
            return SensorPlan(name, marker, kind, row, markers.position[m].copy(), markers.rotation[m].copy(), frame,
                              body_index.get(frame, -1), quantities,
                              (assembly.model.prescribed, assembly.model.tables, 6 * assembly.n_bodies),
                              assembly.flexible)

        sensors = [plan(s.path, s.marker, s.frame, s.quantities) for s in system.sensors]
        operating = []
        element_row = {p: i for i, p in enumerate(assembly.element_paths)}
        for op in system.operating:
            quantities = ("angular_velocity", "orientation") if op.kind == "speed" else ("velocity",)
            column = None
            if op.kind == "value":
                family = next(e.family for e in system.elements if e.path == op.source)
                names = [v[0] for v in FAMILIES[family].values]
                column = (element_row[op.source], names.index(op.value), op.scale)
            operating.append(OperatingPlan(
                op.name, op.kind, plan(op.name, op.marker, "global", quantities) if op.marker else None,
                plan(op.name, op.reference, "global", ("angular_velocity",)) if op.reference else None,
                None if op.direction is None else np.asarray(op.direction, dtype=float), op.source, op.order,
                OPERATING_UNITS[op.kind], op.display_unit, op.description, column))
        bodies = [i for i, p in enumerate(assembly.body_paths)
                  if any(path_matches(p, g) for g in system.output_bodies)]
        elements = [i for i, p in enumerate(assembly.element_paths)
                    if any(path_matches(p, g) for g in system.output_forces)]
        return OutputPlan(sensors, bodies, elements, operating)


def sensor_channels(plan: SensorPlan, chunk: Chunk) -> dict[str, np.ndarray]:
    """The quantities of one sensor for the samples of a chunk: position, velocity, acceleration
    (k, 3), orientation (k, 4) quaternion of the marker frame, angular_velocity and
    angular_acceleration (k, 3)."""
    k = chunk.time.shape[0]
    local = plan.rotation
    if plan.kind == "ground":
        x = np.broadcast_to(plan.offset, (k, 3)).copy()
        v, a, omega, alpha = (np.zeros((k, 3)) for _ in range(4))
        frame = np.broadcast_to(local, (k, 3, 3))
    elif plan.kind == "driven":
        x, v, a, r, omega, alpha = driven_marker_motion(plan, chunk.time)
        frame = r @ local
    elif plan.kind == "node":
        x, v, a, frame, omega, alpha = node_marker_motion(plan, chunk)
        frame = frame @ local
    else:
        b = plan.body
        r = rotations(chunk.quat[:, b])
        s = np.einsum("kij,j->ki", r, plan.offset)
        omega = np.einsum("kij,kj->ki", r, chunk.u[:, 6 * b + 3:6 * b + 6])
        alpha = np.einsum("kij,kj->ki", r, chunk.w[:, 6 * b + 3:6 * b + 6])
        x = chunk.pos[:, b] + s
        v = chunk.u[:, 6 * b:6 * b + 3] + np.cross(omega, s)
        a = chunk.w[:, 6 * b:6 * b + 3] + np.cross(alpha, s) + np.cross(omega, np.cross(omega, s))
        frame = r @ local
    if plan.frame_body >= 0:
        f = plan.frame_body
        rt = np.swapaxes(rotations(chunk.quat[:, f]), 1, 2)
        x = np.einsum("kij,kj->ki", rt, x - chunk.pos[:, f])
        v, a, omega, alpha = (np.einsum("kij,kj->ki", rt, y) for y in (v, a, omega, alpha))
        frame = rt @ frame
    values = {"position": x, "velocity": v, "acceleration": a, "angular_velocity": omega, "angular_acceleration": alpha}
    return {q: quaternions(np.ascontiguousarray(frame)) if q == "orientation" else values[q] for q in plan.quantities}


def operating_channels(plans: list[OperatingPlan], chunk: Chunk) -> dict[str, np.ndarray]:
    """Every /operating channel (k,) for the samples of a chunk, SI (rad/s, m/s, Hz)."""
    out: dict[str, np.ndarray] = {}
    for p in plans:
        if p.kind == "speed":
            m = sensor_channels(p.marker, chunk)
            omega = m["angular_velocity"]
            if p.reference is not None:
                omega = omega - sensor_channels(p.reference, chunk)["angular_velocity"]
            axis = rotations(m["orientation"])[:, :, 2]
            out[p.name] = np.einsum("ki,ki->k", omega, axis)
        elif p.kind == "velocity":
            out[p.name] = sensor_channels(p.marker, chunk)["velocity"] @ p.direction
        elif p.kind == "value":
            row, k, scale = p.value_column
            out[p.name] = scale * chunk.values[:, row, k]
    for p in plans:
        if p.kind == "order":
            out[p.name] = p.order * out[p.source] / (2.0 * np.pi)
    return out
