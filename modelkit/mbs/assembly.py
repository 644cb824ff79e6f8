"""Assembly: a resolved `System` becomes struct-of-arrays for the compiled kernels.

Free bodies carry the state; bodies with prescribed motion follow their drive; fixed bodies and
the ground carry none, so markers on them are stored with their global pose on the ground row
(modelkit/mbs/kinematics.py). Body states refer to the centre of mass.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from modelkit.kit.errors import KitError, Where
from modelkit.mbs import excitations as exc_module
from modelkit.mbs import prescribed
from modelkit.mbs.elements import (air_spring, ball_bearing, bushing, elastomer_bushing, gear_mesh, imbalance,
                                   roller_bearing, running_resistance, series_damper, spring_damper, stop,
                                   torsional_coupling, traction_motor, viscous_coupling, wedge_coupling, wheel_rail)
from modelkit.mbs.forces import ABSENT, N_VALUES, Model, Work
from modelkit.mbs.kinematics import BodyStates, Markers
from modelkit.mbs.rotations import matrix_to_quat
from modelkit.flex.model import FlexibleBody
from modelkit.mbs.flexible import Flexible
from modelkit.mbs.system import System

# Families evaluated by the compiled core: family -> (kernel group, packing of one element).
KERNEL_GROUPS = ("bushing", "spring_damper", "series_damper", "stop", "ball_bearing", "roller_bearing", "gear_mesh",
                 "traction_motor", "wedge_coupling", "torsional_coupling", "viscous_coupling", "imbalance",
                 "wheel_rail", "running_resistance", "elastomer_bushing", "air_spring")
N_PARAMS = {"bushing": bushing.N_PARAMS, "spring_damper": spring_damper.N_PARAMS,
            "series_damper": series_damper.N_PARAMS, "stop": stop.N_PARAMS,
            "ball_bearing": ball_bearing.N_PARAMS, "roller_bearing": roller_bearing.N_PARAMS,
            "gear_mesh": gear_mesh.N_PARAMS, "traction_motor": traction_motor.N_PARAMS,
            "wedge_coupling": wedge_coupling.N_PARAMS, "torsional_coupling": torsional_coupling.N_PARAMS,
            "viscous_coupling": viscous_coupling.N_PARAMS, "imbalance": imbalance.N_PARAMS,
            "wheel_rail": wheel_rail.N_PARAMS, "running_resistance": running_resistance.N_PARAMS,
            "elastomer_bushing": elastomer_bushing.N_PARAMS, "air_spring": air_spring.N_PARAMS}


class Tables:
    """All tables of a system in two concatenated arrays; a table is referred to by (start, count)."""

    def __init__(self) -> None:
        self.xs: list[float] = [0.0]
        self.ys: list[float] = [0.0]

    def add(self, rows, strictly_increasing: bool = False) -> tuple[float, float]:
        if rows is None:
            return 0.0, 0.0
        if strictly_increasing and any(b[1] <= a[1] for a, b in zip(rows, rows[1:])):
            raise ValueError("the curve must increase strictly (it is inverted)")
        start = len(self.xs)
        self.xs.extend(r[0] for r in rows)
        self.ys.extend(r[1] for r in rows)
        return float(start), float(len(rows))


SIMULATED = ("bushing", "mount", "spring_damper", "series_damper", "viscoelastic", "stop", "ball_bearing",
             "roller_bearing", "gear_mesh", "traction_motor", "wedge_coupling", "torsional_coupling", "viscous_coupling",
             "imbalance", "wheel_rail", "running_resistance", "elastomer_bushing", "air_spring")


def _pack(family: str, properties: dict, length: float, tables: Tables) -> tuple[str, list[float]]:
    if family == "bushing":
        return "bushing", bushing.pack(properties)
    if family == "mount":
        return "bushing", bushing.pack_mount(properties)
    if family == "spring_damper":
        return "spring_damper", spring_damper.pack(properties, length, tables.add)
    if family in ("series_damper", "viscoelastic"):
        return "series_damper", series_damper.pack(properties, length, tables.add)
    if family == "stop":
        return "stop", stop.pack(properties, tables.add)
    if family == "traction_motor":
        return "traction_motor", traction_motor.pack(properties, tables.add)
    if family == "wedge_coupling":
        return family, wedge_coupling.pack(properties)
    if family == "torsional_coupling":
        return family, torsional_coupling.pack(properties, tables.add)
    if family == "viscous_coupling":
        return family, viscous_coupling.pack(properties, tables.add)
    if family == "imbalance":
        return family, imbalance.pack(properties)
    if family == "elastomer_bushing":
        return family, elastomer_bushing.pack(properties)
    if family == "air_spring":
        return family, air_spring.pack(properties)
    module = ball_bearing if family == "ball_bearing" else roller_bearing
    return family, module.pack(properties)


@dataclass
class Assembly:
    """Arrays of one system. `model` and `work` are the tuples the kernels take."""

    system: System
    body_paths: list[str]
    driven_paths: list[str]
    element_paths: list[str]
    element_families: list[str]
    excitation_paths: list[str]
    marker_paths: list[str]
    flexible_paths: list[str]  # free bodies that are flexible (FFRF)
    n_modal: int  # modal coordinates of all flexible bodies
    n_nodes: int  # FE-node rows (nodes that carry markers)
    pos0: np.ndarray
    quat0: np.ndarray
    u0: np.ndarray
    z0: np.ndarray
    model: Model
    flexible: Flexible  # FFRF arrays of the flexible bodies (empty without; the model has ABSENT then)
    neighbours: list[set[int]] = field(default_factory=list)  # bodies coupled by an element
    element_bodies: list[tuple[int, int]] = field(default_factory=list)  # body rows of each element's markers
    state_bodies: list[tuple[int, ...]] = field(default_factory=list)  # free bodies of each element state
    state_elements: list[int] = field(default_factory=list)  # element row of each element state

    @property
    def n_bodies(self) -> int:
        return len(self.body_paths)

    @property
    def n_states(self) -> int:
        return self.z0.shape[0]

    def new_work(self) -> Work:
        """Scratch for one evaluation; the ground row stays at rest in the identity frame."""
        ground = self.n_bodies + len(self.driven_paths)
        n = ground + 1 + self.n_nodes
        rot = np.zeros((n, 3, 3))
        rot[ground] = np.eye(3)
        bodies = BodyStates(np.zeros((n, 3)), rot, np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3)))
        nk, ne = len(self.driven_paths), max(len(self.element_paths), 1)
        return Work(bodies, np.zeros((ne, 3)), np.zeros((ne, 3)), np.zeros((ne, N_VALUES)),
                    np.zeros(max(len(self.excitation_paths), 1)),
                    (np.zeros((nk, 3)), np.zeros((nk, 3))), np.zeros((3, 3)))

    def body_row(self, row: int) -> tuple[str, int]:
        """("free", b), ("driven", k), ("ground", 0) or ("node", j) for a body row of the markers."""
        if row < self.n_bodies:
            return "free", row
        if row < self.n_bodies + len(self.driven_paths):
            return "driven", row - self.n_bodies
        if row == self.n_bodies + len(self.driven_paths):
            return "ground", 0
        return "node", row - self.n_bodies - len(self.driven_paths) - 1

    def state_names(self) -> tuple[str, ...]:
        """"<element path>.z<k>" (k from 1) of every element state, in the order of z."""
        names, count = [], {}
        for e in self.state_elements:
            count[e] = count.get(e, 0) + 1
            names.append(f"{self.element_paths[e]}.z{count[e]}")
        return tuple(names)

    @property
    def q0(self) -> np.ndarray:
        return np.zeros(self.n_modal)

    def node_columns(self) -> list[np.ndarray]:
        """Unknowns (columns) of each free body: 6 rigid, then its modal coordinates."""
        nb6 = 6 * self.n_bodies
        flex = self.flexible
        extra = {int(b): (int(o), int(n)) for b, o, n in zip(flex.body, flex.qo, flex.n)}
        cols = []
        for b in range(self.n_bodies):
            rigid = np.arange(6 * b, 6 * b + 6)
            if b in extra:
                o, n = extra[b]
                rigid = np.concatenate([rigid, nb6 + o + np.arange(n)])
            cols.append(rigid)
        return cols


def _unit(v: tuple[float, ...], what: str, where: Where | None) -> list[float]:
    n = float(np.linalg.norm(v))
    if n == 0.0:
        raise KitError(f"{what}: direction must not be zero", where)
    return [x / n for x in v]


DRIVES = ("prescribed_rotation", "prescribed_translation")


def _check_imbalance_markers(e, system: System, flexible: dict) -> None:
    """The imbalance kernel takes angular accelerations of rigid bodies only (Newton-Euler)."""
    marker_body = {m.path: m.body for m in system.markers}
    markers = (e.marker_to, e.marker_from) if e.properties["speed"] == "relative" else (e.marker_to,)
    for path in markers:
        if marker_body[path] in flexible:
            raise KitError(f"element '{e.path}': marker '{path}' is on the flexible body '{marker_body[path]}'; "
                           "an imbalance needs its rotor (and a relative speed's stator) on rigid bodies", e.where)


def _symmetric_rows(j1: np.ndarray) -> np.ndarray:
    """(n, 3, 3) symmetric matrices as the (6, n) rows xx, yy, zz, xy, xz, yz (of their symmetric part)."""
    sym = 0.5 * (j1 + j1.transpose(0, 2, 1))
    return np.ascontiguousarray(np.stack([sym[:, 0, 0], sym[:, 1, 1], sym[:, 2, 2], sym[:, 0, 1], sym[:, 0, 2],
                                          sym[:, 1, 2]]).reshape(6, j1.shape[0]))


def _flexible_arrays(free: list, flexible: dict[str, FlexibleBody], node_rows: dict[tuple[str, int], int],
                     index: dict[str, int], node_row0: int) -> Flexible:
    """Concatenated invariants of the flexible bodies and the shapes of their node rows."""
    full_coupling = {b.path: b.flexible.inertia_coupling == "full" for b in free if b.path in flexible}
    order = [b.path for b in free if b.path in flexible]
    qo, mo, blocks = {}, {}, {"m": [], "k": [], "d": [], "m_diagonal": [], "k_diagonal": [], "d_diagonal": [],
                             "g": [[], [], []], "rates": []}
    n_q = n_m = 0
    for path in order:
        fb = flexible[path]
        n = fb.n_modes
        qo[path], mo[path] = n_q, n_m
        n_q += n
        n_m += n * n
        if fb.modal_damping is not None:
            # mass-normalised modes: D = diag(2 zeta_k omega_k) m_qq
            omega = 2 * np.pi * fb.frequencies
            d = np.diag(2 * np.asarray(fb.modal_damping) * omega) @ fb.m_qq
        else:
            alpha, beta = fb.rayleigh
            d = alpha * fb.m_qq + beta * fb.k_qq
        for name, matrix in (("m", fb.m_qq), ("k", fb.k_qq), ("d", np.asarray(d))):
            blocks[name].append(matrix.ravel())
            blocks[name + "_diagonal"].append(np.diag(matrix))
        for a in range(3):
            blocks["g"][a].append(fb.g[a].ravel())
        # per (k, l), contiguous: g_a - g_a^T (a = x, y, z), then H_xx H_yy H_zz H_xy H_xz H_yz
        skew_g = [fb.g[a] - fb.g[a].T for a in range(3)]
        blocks["rates"].append(np.stack([*skew_g, *fb.spin_softening], axis=-1).ravel())
    cat = lambda parts, shape: np.concatenate(parts) if parts else np.zeros(shape)  # noqa: E731
    nodes = sorted(node_rows.items(), key=lambda item: item[1])
    node_flex = np.array([order.index(path) for (path, _), _ in nodes], dtype=np.int64)
    node_x = np.array([flexible[path].node_xyz[node] for (path, node), _ in nodes], dtype=float).reshape(len(nodes), 3)
    node_phi, node_po, offset = [], [], 0
    for (path, node), _ in nodes:
        block = flexible[path].phi[node]
        node_po.append(offset)
        node_phi.append(block.ravel())
        offset += block.size
    def diagonal(fb: FlexibleBody) -> bool:
        """M, K (and so the modal or Rayleigh D) diagonal: the usual mass-normalised modes."""
        off = ~np.eye(fb.n_modes, dtype=bool)
        return not (np.any(fb.k_qq[off]) or np.any(fb.m_qq[off]))

    return Flexible(
        np.array([index[p] for p in order], dtype=np.int64), np.array([qo[p] for p in order], dtype=np.int64),
        np.array([flexible[p].n_modes for p in order], dtype=np.int64), np.array([mo[p] for p in order], dtype=np.int64),
        np.array([flexible[p].mass for p in order], dtype=float),
        np.array([flexible[p].first_moment for p in order], dtype=float).reshape(len(order), 3),
        np.array([flexible[p].inertia for p in order], dtype=float).reshape(len(order), 3, 3),
        np.concatenate([flexible[p].ct for p in order], axis=1) if order else np.zeros((3, 0)),
        np.concatenate([flexible[p].cr for p in order], axis=1) if order else np.zeros((3, 0)),
        _symmetric_rows(cat([flexible[p].inertia_gradient for p in order], (0, 3, 3)).reshape(-1, 3, 3)),
        cat(blocks["m"], (0,)), cat(blocks["k"], (0,)), cat(blocks["d"], (0,)),
        np.array([cat(blocks[name + "_diagonal"], (0,)) for name in "mkd"]).reshape(3, n_q),
        np.concatenate([cat(blocks["g"][a], (0,)) for a in range(3)]),
        cat(blocks["rates"], (0,)),
        node_flex, node_x, np.array(node_po, dtype=np.int64), cat(node_phi, (0,)),
        np.array([bool(np.any(flexible[path].phi[node][3:])) for (path, node), _ in nodes], dtype=np.bool_),
        node_row0,
        np.array([full_coupling[p] for p in order], dtype=np.bool_),
        np.array([diagonal(flexible[p]) for p in order], dtype=np.bool_),
    )


def driven_bodies(system: System) -> dict[str, object]:
    """Body path -> the prescribed-motion excitation that drives it."""
    marker_body = {m.path: m.body for m in system.markers}
    fixed = {b.path for b in system.bodies if b.fixed}
    driven: dict[str, object] = {}
    for x in system.excitations:
        if x.family not in DRIVES:
            continue
        body = marker_body[x.marker]
        if body == "ground" or body in fixed:
            raise KitError(f"excitation '{x.path}' drives marker '{x.marker}' on a fixed body; drive a free body",
                           x.where)
        if body in driven:
            raise KitError(f"body '{body}' is driven twice (excitations '{driven[body].path}' and '{x.path}')",
                           x.where)
        driven[body] = x
    return driven


def _load_flexible(system: System, body) -> FlexibleBody:
    from modelkit.flex.body_file import read_flexible_body

    ref = body.flexible
    if ref.modes is None:
        raise KitError(f"body '{body.path}': its flexible-body file {ref.file} is not built yet "
                       "(build it with `modelkit flex build`)")
    return read_flexible_body(Path(system.kit_root) / ref.file)


def assemble(system: System, load_flexible: Callable | None = None) -> Assembly:
    """Struct-of-arrays of `system`. Flexible bodies are read from their files (or given by
    `load_flexible(system, body) -> FlexibleBody`); tables are part of the system."""
    driven = driven_bodies(system)
    free = [b for b in system.bodies if not b.fixed and b.path not in driven]
    kinematic = [b for b in system.bodies if b.path in driven]
    loader = load_flexible or _load_flexible
    flexible = {b.path: loader(system, b) for b in free if b.flexible is not None}
    index = {b.path: i for i, b in enumerate(free)}
    index.update({b.path: len(free) + k for k, b in enumerate(kinematic)})
    ground = len(free) + len(kinematic)
    fixed = {b.path: b for b in system.bodies if b.fixed}
    bodies = {b.path: b for b in system.bodies}
    nb_ = len(free)
    mass = np.array([0.0 if b.path in flexible else b.mass for b in free], dtype=float)
    inertia = np.array([np.zeros((3, 3)) if b.path in flexible else b.inertia for b in free],
                       dtype=float).reshape(nb_, 3, 3)
    pos0 = np.zeros((nb_, 3))
    quat0 = np.zeros((nb_, 4))
    nq = sum(f.n_modes for f in flexible.values())
    u0 = np.zeros(6 * nb_ + nq)
    for i, b in enumerate(free):
        r = np.array(b.rotation)
        # rigid bodies are referred to their centre of mass, flexible ones to their frame origin
        pos0[i] = np.array(b.position) + (0.0 if b.path in flexible else r @ np.array(b.com))
        matrix_to_quat(r, quat0[i])
        u0[6 * i:6 * i + 3] = b.velocity
        u0[6 * i + 3:6 * i + 6] = r.T @ np.array(b.angular_velocity)

    marker_paths = [m.path for m in system.markers]
    marker_index = {p: i for i, p in enumerate(marker_paths)}
    nm = len(marker_paths)
    marker_body = np.full(nm, ground, dtype=np.int64)
    marker_pos = np.zeros((nm, 3))
    marker_rot = np.zeros((nm, 3, 3))
    marker_global = np.zeros((nm, 3))
    pivots: dict[str, np.ndarray] = {}
    node_rows: dict[tuple[str, int], int] = {}  # (flexible body, FE node id) -> node row
    node_owner: list[int] = []  # free-body index of each node row
    for k, m in enumerate(system.markers):
        local, local_rot = np.array(m.position), np.array(m.rotation)
        if m.body == "ground" or m.body in fixed:
            if m.body == "ground":
                x, r = local, local_rot
            else:
                body = fixed[m.body]
                x = np.array(body.position) + np.array(body.rotation) @ local
                r = np.array(body.rotation) @ local_rot
            marker_pos[k], marker_rot[k], marker_global[k] = x, r, x
            continue
        body = bodies[m.body]
        marker_global[k] = np.array(body.position) + np.array(body.rotation) @ local
        marker_rot[k] = local_rot
        if m.body in driven and m.path == driven[m.body].marker:
            pivots[m.body] = marker_global[k]
        if m.body in flexible and m.node is not None:
            fb = flexible[m.body]
            try:
                node = fb.node_index(m.node)
            except KeyError:
                raise KitError(f"marker '{m.path}' is on node {m.node}, which the flexible-body file of "
                               f"'{m.body}' does not hold (it has {', '.join(map(str, fb.node_ids[:12]))} ...)") from None
            key = (m.body, node)
            if key not in node_rows:
                node_rows[key] = len(node_rows)
                node_owner.append(index[m.body])
            marker_body[k] = -3 - node_rows[key]  # node rows follow the ground; fixed below
            marker_pos[k] = local - fb.node_xyz[node]
        else:
            marker_body[k] = index[m.body]
            marker_pos[k] = local - (0.0 if m.body in flexible else np.array(body.com))
    node_row0 = ground + 1
    marker_body = np.where(marker_body <= -3, node_row0 + (-3 - marker_body), marker_body)

    def marker_pose(k: int) -> tuple[np.ndarray, np.ndarray]:
        """Global position and axes of marker k in the initial pose."""
        m = system.markers[k]
        if m.body == "ground" or m.body in fixed:
            return marker_global[k], marker_rot[k]
        return marker_global[k], np.array(bodies[m.body].rotation) @ marker_rot[k]

    def polar_inertia(k: int) -> float:
        """Inertia of marker k's body about the marker's z axis (inf for bodies that do not turn freely)."""
        m = system.markers[k]
        if m.body == "ground" or m.body in fixed or m.body in driven:
            return math.inf
        body = bodies[m.body]
        axis = marker_pose(k)[1][:, 2]
        if m.body in flexible:
            fb = flexible[m.body]
            c = fb.first_moment / fb.mass
            j_c = fb.inertia - fb.mass * (c @ c * np.eye(3) - np.outer(c, c))
            return gear_mesh.polar_inertia(j_c, np.array(body.rotation), axis)
        return gear_mesh.polar_inertia(np.array(body.inertia), np.array(body.rotation), axis)

    def body_mass(k: int) -> float:
        """Mass (kg) of marker k's body (inf for bodies that do not move freely)."""
        m = system.markers[k]
        if m.body == "ground" or m.body in fixed or m.body in driven:
            return math.inf
        return flexible[m.body].mass if m.body in flexible else bodies[m.body].mass

    tables = Tables()
    groups: dict[str, dict[str, list]] = {g: {"from": [], "to": [], "params": [], "row": [], "z": []} for g in KERNEL_GROUPS}
    element_paths, element_families, z0 = [], [], []
    neighbours: list[set[int]] = [set() for _ in range(nb_)]
    state_bodies: list[tuple[int, ...]] = []
    state_elements: list[int] = []
    element_bodies: list[tuple[int, int]] = []
    for e in system.elements:
        i, j = marker_index[e.marker_from], marker_index[e.marker_to]
        if e.family not in SIMULATED:
            raise KitError(f"element '{e.path}' is of family '{e.family}', which this version cannot simulate yet",
                           e.where)
        if e.family == "imbalance":
            _check_imbalance_markers(e, system, flexible)
        try:
            if e.family == "gear_mesh":
                group, params = "gear_mesh", gear_mesh.pack(e.properties, marker_pose(i), marker_pose(j), tables.add,
                                                            polar_inertia(i), polar_inertia(j))
            elif e.family == "wheel_rail":
                inverse = 1.0 / body_mass(i) + 1.0 / body_mass(j)  # reduced mass of the wheel and the rail
                reduced = math.inf if inverse == 0.0 else 1.0 / inverse
                group, params = "wheel_rail", wheel_rail.pack(e.properties, reduced, tables.add)
            elif e.family == "running_resistance":
                group, params = "running_resistance", running_resistance.pack(e.properties, body_mass(j))
            else:
                group, params = _pack(e.family, e.properties,
                                      float(np.linalg.norm(marker_global[j] - marker_global[i])), tables)
        except ValueError as exc:
            raise KitError(f"element '{e.path}': {exc}", e.where) from None
        g = groups[group]
        g["from"].append(i)
        g["to"].append(j)
        g["params"].append(params)
        g["row"].append(len(element_paths))
        bi, bj = (node_owner[r - node_row0] if r >= node_row0 else r for r in (marker_body[i], marker_body[j]))
        if e.internal_states:
            g["z"].append(len(z0))
            z0.extend([0.0] * e.internal_states)
            state_bodies.extend([tuple(int(b) for b in {bi, bj} if b < nb_)] * e.internal_states)
            state_elements.extend([len(element_paths)] * e.internal_states)
        element_paths.append(e.path)
        element_families.append(e.family)
        element_bodies.append((int(bi), int(bj)))
        if bi < nb_ and bj < nb_ and bi != bj:
            neighbours[bi].add(int(bj))
            neighbours[bj].add(int(bi))
    # an imbalance takes the angular acceleration of its stator, which the stator's neighbours load
    for (bi, bj), family in zip(element_bodies, element_families):
        if family == "imbalance" and bi < nb_ and bj < nb_:
            for other in neighbours[bi] - {bj}:
                neighbours[bj].add(other)
                neighbours[other].add(bj)

    def family_pack(name: str, with_states: bool = False) -> tuple | int:
        g = groups[name]
        if not g["from"]:
            return ABSENT
        arrays = (np.array(g["from"], dtype=np.int64), np.array(g["to"], dtype=np.int64),
                  np.array(g["params"], dtype=float).reshape(len(g["from"]), N_PARAMS[name]),
                  np.array(g["row"], dtype=np.int64))
        return arrays + (np.array(g["z"], dtype=np.int64),) if with_states else arrays

    exc_marker, exc_reference, exc_params, exc_paths = [], [], [], []
    for x in system.excitations:
        p = x.properties
        what = f"excitation '{x.path}'"
        if x.family in DRIVES:
            continue
        if x.family not in ("force", "torque"):
            raise KitError(f"{what} is of family '{x.family}', which this version cannot simulate yet", x.where)
        if p["waveform"] == "table" and "table" not in p:
            raise KitError(f"{what}: waveform 'table' needs the property 'table'", x.where)
        start, count = tables.add(p.get("table"))
        exc_marker.append(marker_index[x.marker])
        exc_reference.append(marker_index[x.reference] if x.reference else -1)
        exc_params.append([*_unit(p["direction"], what, x.where), exc_module.WAVEFORMS[p["waveform"]], p["amplitude"],
                           p["offset"], p["frequency"], p["sweep_rate"], p["phase"], exc_module.FRAMES[p["frame"]],
                           start, count, 1.0 if x.family == "torque" else 0.0, p["ramp_time"]])
        exc_paths.append(x.path)
    kin_params, kin_rot0 = [], []
    for b in kinematic:
        x = driven[b.path]
        p = x.properties
        r0 = np.array(b.rotation)
        c0 = np.array(b.position) + r0 @ np.array(b.com)
        if x.family == "prescribed_rotation":
            rows = p.get("profile")
            if rows is None:
                speed, ramp = p["speed"], p["ramp_time"]
                rows = ((0.0, 0.0), (ramp, speed)) if ramp > 0 else ((0.0, speed), (1.0, speed))
            start, count = tables.add(rows)
            angle_start, _ = tables.add(prescribed.angle_table(list(rows)))
            kin_params.append([prescribed.ROTATION, *_unit(p["axis"], f"excitation '{x.path}'", x.where),
                               *pivots[b.path], *c0, start, count, angle_start, 0.0, 0.0, 0.0, 0.0])
        else:
            start, count = tables.add(p.get("table"))
            if p["waveform"] == "table" and count == 0:
                raise KitError(f"excitation '{x.path}': waveform 'table' needs the property 'table'", x.where)
            waveform = prescribed.TABLE if p["waveform"] == "table" else prescribed.HARMONIC
            kin_params.append([prescribed.TRANSLATION, *_unit(p["direction"], f"excitation '{x.path}'", x.where),
                               0.0, 0.0, 0.0, *c0, start, count, 0.0, waveform, p["amplitude"], p["frequency"], 0.0])
        kin_rot0.append(r0)
    flex = _flexible_arrays(free, flexible, node_rows, index, node_row0)
    model = Model(
        mass, inertia, np.array(system.gravity, dtype=float), Markers(marker_body, marker_pos, marker_rot),
        (np.array(tables.xs), np.array(tables.ys)),
        family_pack("bushing"), family_pack("spring_damper"), family_pack("series_damper", True), family_pack("stop"),
        family_pack("ball_bearing", True), family_pack("roller_bearing", True), family_pack("gear_mesh"),
        family_pack("traction_motor", True),
        family_pack("wedge_coupling"), family_pack("torsional_coupling"), family_pack("viscous_coupling"),
        family_pack("imbalance"),
        family_pack("wheel_rail"), family_pack("running_resistance"), family_pack("elastomer_bushing", True),
        family_pack("air_spring", True),
        (np.array(exc_marker, dtype=np.int64), np.array(exc_reference, dtype=np.int64),
         np.array(exc_params, dtype=float).reshape(len(exc_marker), exc_module.N_PARAMS)) if exc_marker else ABSENT,
        (np.array(kin_params, dtype=float).reshape(len(kinematic), prescribed.N_PARAMS),
         np.array(kin_rot0, dtype=float).reshape(len(kinematic), 3, 3)),
        (flex,) if flexible else ABSENT,
    )
    return Assembly(system, [b.path for b in free], [b.path for b in kinematic], element_paths, element_families,
                    exc_paths, marker_paths, [p for p in flexible], nq, len(node_rows),
                    pos0, quat0, u0, np.array(z0, dtype=float), model, flex, neighbours, element_bodies, state_bodies,
                    state_elements)
