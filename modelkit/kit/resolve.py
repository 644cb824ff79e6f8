"""Resolution: scenario + model tree + loadcase + swaps + overrides -> one flat `System` in SI.

Passes: build the instance tree; choose implementations (defaults < model instance < scenario
swaps < --impl); declare parameter scopes; apply every override layer; evaluate parameters;
compose placements; emit bodies, markers, elements (ports followed up the tree to the marker
they are connected to), excitations and sensors; hash the result.
"""

from __future__ import annotations

import hashlib
import json
import operator
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, fields, is_dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from modelkit.kit.analysis import resolve_analysis
from modelkit.kit.documents import BeamBodyDoc, InstanceDoc, ModelDoc, ScenarioDoc, Value
from modelkit.kit.errors import KitError, Where, did_you_mean
from modelkit.kit.globs import path_matches
from modelkit.kit.irregularity import apply_irregularity
from modelkit.kit.folder import ComponentEntry, DocumentFile, Entry, Kit, data_file, kit_relative, parse_file
from modelkit.kit.parameters import (
    RANK_COMMAND_LINE,
    RANK_DEFAULT,
    RANK_IMPLEMENTATION,
    RANK_LOADCASE,
    RANK_MODEL,
    RANK_SCENARIO,
    Evaluator,
    Scope,
    Setting,
    Slot,
)
from modelkit.kit.placement import Placement, cardan_matrix
from modelkit.kit.expressions import is_expression
from modelkit.kit.scenario_base import effective_scenario
from modelkit.kit.tables import check_increasing, read_table
from modelkit.kit.units import format_quantity
from modelkit.mbs import system as sysm
from modelkit.mbs.families import FAMILIES, FamilySpec, PropertySpec
from modelkit.flex.body_file import flexible_modes
from modelkit.flex.inline_beam import BeamBody, BeamDisk, BeamSegment, BuiltBeam, beam_body_file

COMMAND_LINE = Where(None)


@dataclass
class Assignment:
    """`glob=value` from the command line (`--impl`, `--set`) or from a document."""

    pattern: str
    value: Value
    where: Where


def parse_assignments(args: Sequence[str | Assignment], option: str) -> list[Assignment]:
    """Parse `--impl a=b` / `--set a=b` arguments (the value may itself start with '=').

    An `Assignment` is taken as it is: a campaign variant's swaps and overrides keep the file and
    line of the campaign document they were written in."""
    result = []
    for arg in args:
        if isinstance(arg, Assignment):
            result.append(arg)
            continue
        pattern, sep, value = arg.partition("=")
        if not sep or not pattern.strip() or not value.strip():
            raise KitError(f"{option} '{arg}' must have the form PATH=VALUE", COMMAND_LINE)
        result.append(Assignment(pattern.strip(), value.strip(), COMMAND_LINE))
    return result


@dataclass
class Node:
    name: str
    path: str
    kind: str  # "component" | "model"
    target: str
    parent: Node | None
    declared_in: Entry  # the model or loadcase that holds the instance (the scenario for the root)
    instance: InstanceDoc | None
    depth: int
    scope: Scope
    component: ComponentEntry | None = None
    model: Entry | None = None
    implementation: str | None = None
    implementation_source: str = ""
    children: dict[str, Node] = field(default_factory=dict)
    placement: Placement = field(default_factory=Placement.identity)

    def instance_where(self, *loc: str | int) -> Where:
        return self.declared_in.where("instances", self.name, *loc)


def _join(prefix: str, name: str) -> str:
    return f"{prefix}.{name}" if prefix else name


# PropertySpec's bounds: the field, the test a value must pass, the words of the message
_BOUNDS = (("min", operator.ge, "at least"), ("above", operator.gt, "greater than"), ("max", operator.le, "at most"),
           ("below", operator.lt, "below"))


def _check_bounds(prop: PropertySpec, value: float, unit: str, label: str, where: Where) -> None:
    """A KitError at `where` when the SI `value` breaks one of the property's bounds or is not whole."""
    for field_name, inside, relation in _BOUNDS:
        bound = getattr(prop, field_name)
        if bound is not None and not inside(value, bound):
            raise KitError(f"{label} = {format_quantity(value, unit)} must be {relation} "
                           f"{format_quantity(bound, unit)}", where)
    if prop.integer and value != round(value):
        raise KitError(f"{label} = {value:g} must be a whole number", where)


def _as_tuple(m: np.ndarray) -> tuple:
    return tuple(tuple(float(x) for x in row) for row in m) if m.ndim == 2 else tuple(float(x) for x in m)


class Resolver:
    """One resolution of one scenario; use `resolve_scenario`."""

    def __init__(self, kit: Kit, scenario: Entry, impl_args: Sequence[str | Assignment],
                 set_args: Sequence[str | Assignment]) -> None:
        self.kit = kit
        self.scenario = scenario
        self.doc: ScenarioDoc = scenario.doc
        self.effective = effective_scenario(kit, scenario)
        self.impl_args = parse_assignments(impl_args, "--impl")
        self.set_args = parse_assignments(set_args, "--set")
        self.evaluator = Evaluator(kit.root)
        self.nodes: list[Node] = []
        self.slots: dict[str, Slot] = {}
        self.bodies: dict[str, sysm.Body] = {}
        self.markers: dict[str, sysm.Marker] = {}

    # ---- tree -------------------------------------------------------------------------------
    def _model(self, name: str, where: Where) -> Entry:
        if name not in self.kit.models:
            raise KitError(f"unknown model '{name}'" + did_you_mean(name, self.kit.models), where)
        return self.kit.models[name]

    def build_tree(self) -> Node:
        eff = self.effective
        model_name, loadcase_name = str(eff.model.value), str(eff.loadcase.value)
        model = self._model(model_name, eff.model.where)
        if loadcase_name not in self.kit.loadcases:
            raise KitError(f"unknown loadcase '{loadcase_name}'" + did_you_mean(loadcase_name, self.kit.loadcases),
                           eff.loadcase.where)
        self.loadcase = self.kit.loadcases[loadcase_name]
        root = Node("", "", "model", model_name, None, self.scenario, None, 0, Scope("", None), model=model)
        self.root = root
        self._add_children(root, model.doc.instances, model)
        self._add_children(root, self.loadcase.doc.instances, self.loadcase, extra=True)
        return root

    def _add_children(self, node: Node, instances: dict[str, InstanceDoc], declared_in: Entry,
                      extra: bool = False) -> None:
        for name, inst in instances.items():
            where = declared_in.where("instances", name)
            if name in node.children:
                raise KitError(f"loadcase instance '{name}' has the same name as an instance of model "
                               f"'{node.target}'", where)
            if node.depth > 64:
                raise KitError("models are nested more than 64 levels deep (a cycle?)", where)
            path = _join(node.path, name)
            child = Node(name, path, "component" if inst.component else "model",
                         inst.component or inst.model or "", node, declared_in, inst, node.depth + 1,
                         Scope(path, node.scope))
            node.children[name] = child
            self.nodes.append(child)
            if inst.component is not None:
                if inst.component not in self.kit.components:
                    raise KitError(f"unknown component '{inst.component}'"
                                   + did_you_mean(inst.component, self.kit.components), where)
                child.component = self.kit.components[inst.component]
            else:
                child.model = self._model(inst.model or "", where)
                self._add_children(child, child.model.doc.instances, child.model)

    # ---- implementations --------------------------------------------------------------------
    def choose_implementations(self) -> None:
        components = [n for n in self.nodes if n.kind == "component"]
        for node in components:
            assert node.component is not None and node.instance is not None
            node.implementation = node.component.doc.default
            node.implementation_source = f"default {node.component.where('default').relative_to(self.kit.root)}"
            if node.instance.implementation is not None:
                self._set_implementation(node, node.instance.implementation, node.instance_where("implementation"), "model")
        swaps = [Assignment(p, v, where) for p, v, where in self.effective.swaps]
        for layer, assignments in (("scenario", swaps), ("command line", self.impl_args)):
            for swap in assignments:
                matched = [n for n in components if path_matches(n.path, swap.pattern)]
                if not matched:
                    raise KitError(f"swap '{swap.pattern}' matches no component instance"
                                   + did_you_mean(swap.pattern, [n.path for n in components]), swap.where)
                for node in matched:
                    self._set_implementation(node, str(swap.value), swap.where, layer)

    def _set_implementation(self, node: Node, name: str, where: Where, layer: str) -> None:
        assert node.component is not None
        if name not in node.component.implementations:
            raise KitError(f"unknown implementation '{name}' of component '{node.component.name}' "
                           f"(instance '{node.path}')" + did_you_mean(name, node.component.implementations), where)
        node.implementation = name
        node.implementation_source = layer if where.file is None else f"{layer} {where.relative_to(self.kit.root)}"

    def impl_entry(self, node: Node) -> Entry:
        assert node.component is not None and node.implementation is not None
        return node.component.implementations[node.implementation]

    # ---- parameters -------------------------------------------------------------------------
    def declare_parameters(self) -> None:
        root_model = self.root.model
        assert root_model is not None
        self._declare_from(self.root.scope, root_model, "parameters", RANK_DEFAULT)
        for name in self.loadcase.doc.parameters:
            if name in self.root.scope.slots:
                raise KitError(f"loadcase parameter '{name}' has the same name as a parameter of model "
                               f"'{self.root.target}'", self.loadcase.where("parameters", name))
        self._declare_from(self.root.scope, self.loadcase, "parameters", RANK_DEFAULT)
        for node in self.nodes:
            if node.kind == "model":
                assert node.model is not None
                self._declare_from(node.scope, node.model, "parameters", RANK_DEFAULT)
                continue
            assert node.component is not None
            impl = self.impl_entry(node)
            self._declare_from(node.scope, node.component, "parameters", RANK_DEFAULT)
            for name, raw in impl.doc.parameters.items():
                node.scope.slots[name].settings.append(
                    Setting(RANK_IMPLEMENTATION, (), raw, impl.where("parameters", name)))
            self._declare_from(node.scope, impl, "local_parameters", RANK_IMPLEMENTATION)
        for scope in [self.root.scope, *(n.scope for n in self.nodes)]:
            self.evaluator.register(scope)
            for slot in scope.slots.values():
                self.slots[slot.path] = slot

    def _declare_from(self, scope: Scope, entry: Entry, key: str, rank: int) -> None:
        for name, decl in getattr(entry.doc, key).items():
            slot = scope.declare(name, decl, entry.where(key, name))
            if decl.default is not None:
                slot.settings.append(Setting(rank, (), decl.default, entry.where(key, name, "default")))

    def apply_overrides(self) -> None:
        sequence = iter(range(1_000_000))
        for node in [self.root, *self.nodes]:
            if node.kind != "model":
                continue
            assert node.model is not None
            model: ModelDoc = node.model.doc
            for pattern, raw in model.overrides.items():
                self._override(_join(node.path, pattern), raw, node.model.where("overrides", pattern),
                               RANK_MODEL, (-node.depth, 0, next(sequence)), prefix=node.path)
            for child in node.children.values():
                if child.declared_in is self.loadcase:
                    continue
                for name, raw in (child.instance.parameters if child.instance else {}).items():
                    self._instance_parameter(child, name, raw, RANK_MODEL, (-node.depth, 1, next(sequence)))
        for pattern, raw in self.loadcase.doc.overrides.items():
            self._override(pattern, raw, self.loadcase.where("overrides", pattern), RANK_LOADCASE, (0, next(sequence)))
        for child in self.root.children.values():
            if child.declared_in is self.loadcase and child.instance is not None:
                for name, raw in child.instance.parameters.items():
                    self._instance_parameter(child, name, raw, RANK_LOADCASE, (1, next(sequence)))
        for pattern, raw, where in self.effective.overrides:
            self._override(pattern, raw, where, RANK_SCENARIO, (next(sequence),))
        for assignment in self.set_args:
            self._override(assignment.pattern, assignment.value, assignment.where, RANK_COMMAND_LINE, (next(sequence),))

    def _instance_parameter(self, node: Node, name: str, raw: Value, rank: int, order: tuple[int, ...]) -> None:
        slot = node.scope.slots.get(name)
        where = node.instance_where("parameters", name)
        if slot is None:
            impl = f" (implementation '{node.implementation}')" if node.implementation else ""
            raise KitError(f"instance '{node.path}'{impl} has no parameter '{name}'"
                           + did_you_mean(name, node.scope.slots), where)
        slot.settings.append(Setting(rank, order, raw, where))

    def _override(self, pattern: str, raw: Value, where: Where, rank: int, order: tuple[int, ...],
                  prefix: str = "") -> None:
        candidates = [p for p in self.slots if not prefix or p.startswith(prefix + ".")]
        matched = [p for p in candidates if path_matches(p, pattern)]
        if not matched:
            raise KitError(f"override '{pattern}' matches no parameter"
                           + did_you_mean(pattern, candidates), where)
        for path in matched:
            self.slots[path].settings.append(Setting(rank, order, raw, where))

    def evaluate_parameters(self) -> list[sysm.Parameter]:
        table = []
        for path in sorted(self.slots):
            slot = self.slots[path]
            if slot.decl.columns is not None:  # a table parameter: its row count (the rows are in the elements)
                rows = self.evaluator.table_slot_value(slot)
                table.append(sysm.Parameter(path, float(len(rows)), "1",
                                            f"{slot.winner().label(self.kit.root)} (table, {len(rows)} rows)"))
                continue
            value = self.evaluator.slot_value(slot)
            table.append(sysm.Parameter(path, value, slot.decl.unit, slot.winner().label(self.kit.root)))
        return table

    # ---- geometry ---------------------------------------------------------------------------
    def _vector(self, raw: Sequence[Value], unit: str, scope: Scope, where: Where, what: str) -> np.ndarray:
        return np.array([self.evaluator.value(v, unit, scope, where, f"{what}[{i}]") for i, v in enumerate(raw)])

    def place_instances(self) -> None:
        for node in self.nodes:  # parents come before their children
            assert node.parent is not None and node.instance is not None
            scope = node.parent.scope
            position = self._vector(node.instance.position, "m", scope, node.instance_where("position"),
                                    f"position of '{node.path}'")
            angles = self._vector(node.instance.rotation, "deg", scope, node.instance_where("rotation"),
                                  f"rotation of '{node.path}'")
            node.placement = node.parent.placement.child(position, cardan_matrix(angles), node.instance.mirror)

    def emit_bodies_and_markers(self) -> None:
        for node in self.nodes:
            if node.kind != "component":
                continue
            impl = self.impl_entry(node)
            frames: dict[str, tuple[np.ndarray, np.ndarray]] = {}
            beam_nodes: dict[str, dict[str, int]] = {}  # beam body -> node name -> FE node id
            for name, body in impl.doc.bodies.items():
                what = f"body '{_join(node.path, name)}'"
                mass = self.evaluator.value(body.mass, "kg", node.scope, impl.where("bodies", name, "mass"), f"{what} mass")
                if mass <= 0:
                    raise KitError(f"{what} has mass {mass} kg; a body needs a positive mass", impl.where("bodies", name, "mass"))
                j = self._vector(body.inertia, "kg*m^2", node.scope, impl.where("bodies", name, "inertia"), f"{what} inertia")
                inertia = np.diag(j[:3])
                if len(j) == 6:
                    inertia[0, 1] = inertia[1, 0] = j[3]
                    inertia[0, 2] = inertia[2, 0] = j[4]
                    inertia[1, 2] = inertia[2, 1] = j[5]
                elif len(j) != 3:
                    raise KitError(f"{what} inertia needs 3 or 6 values, not {len(j)}", impl.where("bodies", name, "inertia"))
                if np.any(np.linalg.eigvalsh(inertia) <= 0):
                    raise KitError(f"{what} inertia is not positive definite", impl.where("bodies", name, "inertia"))
                com = self._vector(body.com, "m", node.scope, impl.where("bodies", name, "com"), f"{what} com")
                origin = self._vector(body.position, "m", node.scope, impl.where("bodies", name, "position"), f"{what} position")
                angles = self._vector(body.rotation, "deg", node.scope, impl.where("bodies", name, "rotation"), f"{what} rotation")
                position = node.placement.point(origin)
                rotation = node.placement.frame(cardan_matrix(angles))
                flexible = None
                if body.flexible is not None and body.beam is not None:
                    raise KitError(f"{what} has both `flexible` and `beam`; give one", impl.where("bodies", name, "beam"))
                if body.flexible is not None:
                    file = data_file(impl, body.flexible, self.kit.root, "bodies", name, "flexible")
                    flexible = sysm.FlexibleRef(kit_relative(self.kit.root, file), flexible_modes(file),
                                                hashlib.sha256(file.read_bytes()).hexdigest() if file.is_file() else None,
                                                body.inertia_coupling)
                if body.beam is not None:
                    built = self._beam_body(impl, name, body.beam, node.scope, what)
                    flexible = sysm.FlexibleRef(built.file, built.modes, built.sha256, body.inertia_coupling)
                    beam_nodes[name] = built.node_ids
                if flexible is None and "inertia_coupling" in body.model_fields_set:
                    raise KitError("inertia_coupling applies to flexible bodies only (this body has no `flexible` "
                                   "file or `beam`)", impl.where("bodies", name, "inertia_coupling"))
                path = _join(node.path, name)
                self.bodies[path] = sysm.Body(
                    path, mass, _as_tuple(node.placement.body_tensor(inertia)),
                    _as_tuple(node.placement.body_vector(com)), _as_tuple(position), _as_tuple(rotation),
                    body.fixed, flexible)
                frames[name] = (position, rotation)
            for name, marker in impl.doc.markers.items():
                what = f"marker '{_join(node.path, name)}'"
                local = self._vector(marker.position, "m", node.scope, impl.where("markers", name, "position"), f"{what} position")
                angles = self._vector(marker.rotation, "deg", node.scope, impl.where("markers", name, "rotation"), f"{what} rotation")
                x = node.placement.point(local)
                q = node.placement.frame(cardan_matrix(angles))
                if marker.body == "ground":
                    body_path, bx, bq = "ground", np.zeros(3), np.eye(3)
                else:
                    body_path = _join(node.path, marker.body)
                    bx, bq = frames[marker.body]
                node_id = marker.node
                if isinstance(node_id, str):
                    names = beam_nodes.get(marker.body)
                    if names is None:
                        raise KitError(f"{what}: a node name ('{node_id}') needs a `beam` body; give an FE node id",
                                       impl.where("markers", name, "node"))
                    if node_id not in names:
                        raise KitError(f"{what}: the beam of body '{marker.body}' has no node '{node_id}'"
                                       + did_you_mean(node_id, names), impl.where("markers", name, "node"))
                    node_id = names[node_id]
                self.markers[_join(node.path, name)] = sysm.Marker(
                    _join(node.path, name), body_path, _as_tuple(bq.T @ (x - bx)), _as_tuple(bq.T @ q), node_id)

    def _beam_body(self, impl: Entry, name: str, doc: BeamBodyDoc, scope: Scope, what: str) -> BuiltBeam:
        """Evaluate an inline beam body for this instance and build (or reuse) its flexible-body file."""

        def v(raw, unit: str, *loc) -> float:
            return self.evaluator.value(raw, unit, scope, impl.where("bodies", name, "beam", *loc),
                                        f"{what} beam {'.'.join(map(str, loc))}")

        def count(raw, *loc) -> int:
            n = v(raw, "1", *loc)
            if n != round(n) or n < 1:
                raise KitError(f"{what} beam: the element count must be a whole number >= 1, not {n:g}",
                               impl.where("bodies", name, "beam", *loc))
            return int(round(n))

        segments = [BeamSegment(v(sg.length, "m", "segments", i, "length"),
                                v(sg.outer_diameter, "m", "segments", i, "outer_diameter"),
                                v(sg.inner_diameter, "m", "segments", i, "inner_diameter"),
                                count(sg.elements, "segments", i, "elements"))
                    for i, sg in enumerate(doc.segments)]
        disks = [BeamDisk(p.name, v(p.x, "m", "point_masses", i, "x"), v(p.mass, "kg", "point_masses", i, "mass"),
                          v(p.ix, "kg*m^2", "point_masses", i, "ix"), v(p.iy, "kg*m^2", "point_masses", i, "iy"),
                          v(p.iz, "kg*m^2", "point_masses", i, "iz"))
                 for i, p in enumerate(doc.point_masses)]
        beam = BeamBody(
            youngs_modulus=v(doc.material.E, "Pa", "material", "E"), poisson_ratio=v(doc.material.nu, "1", "material", "nu"),
            density=v(doc.material.rho, "kg/m^3", "material", "rho"), segments=segments,
            x0=v(doc.x0, "m", "x0"), disks=disks,
            nodes={k: v(x, "m", "nodes", k) for k, x in doc.nodes.items()},
            cutoff_hz=None if doc.modes.cutoff is None else v(doc.modes.cutoff, "Hz", "modes", "cutoff"),
            mode_count=doc.modes.count,
            damping_ratio=None if doc.damping_ratio is None else v(doc.damping_ratio, "1", "damping_ratio"),
            description=f"inline beam of {what}")
        try:
            return beam_body_file(Path(self.kit.root), beam)
        except KitError as exc:
            raise KitError(f"{what}: its beam cannot be built: {exc.message}",
                           impl.where("bodies", name, "beam")) from None

    # ---- connections ------------------------------------------------------------------------
    def marker_at(self, node: Node, reference: str, where: Where) -> str:
        """Marker path named by `reference` relative to model node `node` (root for full paths)."""
        child_name, _, rest = reference.partition(".")
        child = node.children.get(child_name)
        exported = node.model.doc.markers if node.model is not None else {}
        if child is None and not rest and reference in exported:
            return self.marker_at(node, exported[reference], node.model.where("markers", reference))
        if child is None:
            raise KitError(f"unknown instance '{_join(node.path, child_name)}' in marker reference '{reference}'"
                           + did_you_mean(child_name, node.children), where)
        if not rest:
            raise KitError(f"marker reference '{reference}' must be '<instance>.<marker>'", where)
        if child.kind == "component":
            assert child.component is not None
            if rest not in child.component.doc.markers:
                raise KitError(f"component '{child.component.name}' (instance '{child.path}') has no marker '{rest}'"
                               + did_you_mean(rest, child.component.doc.markers), where)
            return _join(child.path, rest)
        assert child.model is not None
        exported = child.model.doc.markers
        if rest in exported:
            return self.marker_at(child, exported[rest], child.model.where("markers", rest))
        if "." not in rest:
            raise KitError(f"model '{child.target}' (instance '{child.path}') exports no marker '{rest}'"
                           + did_you_mean(rest, [*exported, *child.children]), where)
        return self.marker_at(child, rest, where)

    def port_target(self, node: Node, port: str) -> str:
        """Follow the connection of `port` of component instance `node` up to a marker path."""
        current, name = node, port
        while True:
            parent = current.parent
            assert parent is not None
            key = f"{current.name}.{name}"
            if current.declared_in is self.loadcase:
                return self._loadcase_connection(key, f"port '{name}' of loadcase instance '{current.path}'")
            entry = parent.model
            assert entry is not None
            target = entry.doc.connections.get(key)
            if target is None:
                raise KitError(f"port '{name}' of instance '{current.path}' is not connected",
                               entry.where("instances", current.name))
            where = entry.where("connections", key)
            if not target.startswith("port."):
                return self.marker_at(parent, target, where)
            name = target.removeprefix("port.")
            if parent is self.root:
                return self._loadcase_connection(name, f"port '{name}' of model '{parent.target}'")
            current = parent

    def _loadcase_connection(self, key: str, what: str) -> str:
        target = self.loadcase.doc.connections.get(key)
        if target is None:
            raise KitError(f"{what} is not connected (add 'connections: {{{key}: <marker path>}}' to the loadcase)",
                           self.loadcase.where("connections"))
        return self.marker_at(self.root, target, self.loadcase.where("connections", key))

    def check_loadcase_connections(self) -> None:
        root_ports = set(self.kit.models[self.root.target].doc.ports)
        extra = {f"{n.name}.{p}" for n in self.root.children.values() if n.declared_in is self.loadcase
                 for p in (n.component.doc.ports if n.component else n.model.doc.ports if n.model else {})}
        for key in self.loadcase.doc.connections:
            if key not in root_ports | extra:
                raise KitError(f"loadcase connection '{key}' names no port of model '{self.root.target}' or of a "
                               "loadcase instance" + did_you_mean(key, root_ports | extra),
                               self.loadcase.where("connections", key))

    # ---- elements, excitations, sensors -------------------------------------------------------
    def _properties(self, spec: FamilySpec, given: dict, entry: Entry, loc: tuple, scope: Scope,
                    what: str) -> dict[str, sysm.PropertyValue]:
        for name in given:
            if name not in spec.properties:
                raise KitError(f"'{spec.name}' has no property '{name}'" + did_you_mean(name, spec.properties),
                               entry.where(*loc, "parameters", name))
        result: dict[str, sysm.PropertyValue] = {}
        for name, prop in spec.properties.items():
            where = entry.where(*loc, "parameters", name)
            if name not in given:
                if prop.required:
                    raise KitError(f"{what} ('{spec.name}') needs property '{name}'", entry.where(*loc, "parameters"))
                if prop.default is not None:
                    result[name] = prop.default
                continue
            raw = given[name]
            label = f"{what} property '{name}'"
            if prop.kind == "table":
                result[name] = self._table(raw, prop.unit, prop.min_rows, entry, (*loc, "parameters", name), scope,
                                           label)
            elif prop.kind == "choice":
                if raw not in prop.choices:
                    raise KitError(f"{label} must be one of {', '.join(prop.choices)}, not '{raw}'", where)
                result[name] = str(raw)
            elif prop.size == 1:
                if isinstance(raw, list):
                    raise KitError(f"{label} takes one value, not a list", where)
                result[name] = self.evaluator.value(raw, prop.unit_of(0), scope, where, label)
            else:
                if not isinstance(raw, list) or len(raw) != prop.size:
                    raise KitError(f"{label} needs a list of {prop.size} values", where)
                result[name] = tuple(self.evaluator.value(v, prop.unit_of(i), scope, where, f"{label}[{i}]")
                                     for i, v in enumerate(raw))
            if prop.kind == "quantity":
                values = result[name] if isinstance(result[name], tuple) else (result[name],)
                for i, v in enumerate(values):
                    _check_bounds(prop, v, prop.unit_of(i), label if len(values) == 1 else f"{label}[{i}]", where)
        for order in spec.order:
            low, high = result.get(order.lower), result.get(order.upper)
            if low is None or high is None or (low < high if order.strict else low <= high):  # type: ignore[operator]
                continue
            name = order.lower if order.lower in given or order.upper not in given else order.upper
            relation = "below" if order.strict else "at most"
            unit = spec.properties[order.lower].unit_of(0)
            raise KitError(f"{what} property '{order.lower}' ({format_quantity(low, unit)}) must be {relation} "
                           f"'{order.upper}' ({format_quantity(high, unit)})" + (f": {order.reason}" if order.reason
                                                                                  else ""),
                           entry.where(*loc, "parameters", name))
        return result

    def apply_initial_motion(self) -> None:
        """Initial velocities from the loadcase (`initial_motion`: body-path glob -> velocities)."""
        for pattern, motion in self.loadcase.doc.initial_motion.items():
            where = self.loadcase.where("initial_motion", pattern)
            matched = [p for p, b in self.bodies.items() if path_matches(p, pattern)]
            if not matched:
                raise KitError(f"initial motion '{pattern}' matches no body" + did_you_mean(pattern, self.bodies), where)
            v = self._vector(motion.velocity, "m/s", self.root.scope, where, f"initial velocity of '{pattern}'")
            w = self._vector(motion.angular_velocity, "rad/s", self.root.scope, where,
                             f"initial angular velocity of '{pattern}'")
            for path in matched:
                self.bodies[path] = replace(self.bodies[path], velocity=_as_tuple(v), angular_velocity=_as_tuple(w))

    def _table(self, raw, units: tuple[str, ...], min_rows: int, entry: Entry, loc: tuple, scope: Scope,
               label: str) -> tuple:
        """A table (one column per unit) from inline rows [[x, y, ...], ...] or a CSV file, in SI."""
        where = entry.where(*loc)
        columns = len(units)
        if is_expression(raw):  # over a table parameter, row by row
            return self.evaluator.table(raw, units, scope, where, label, min_rows)
        if isinstance(raw, str):
            file = data_file(entry, raw, self.kit.root, *loc)
            if not file.is_file():
                raise KitError(f"{label}: data file '{raw}' not found", where)
            rows = read_table(file, units)
            check_increasing(rows, f"{label} ({raw})", where, min_rows)
        elif isinstance(raw, list) and raw and all(isinstance(r, list) and len(r) == columns for r in raw):
            rows = [tuple(self.evaluator.value(v, u, scope, where, label) for v, u in zip(r, units)) for r in raw]
            check_increasing(rows, label, where, min_rows)
        else:
            row = "x, y" if columns == 2 else ", ".join(f"c{i + 1}" for i in range(columns))
            raise KitError(f"{label} needs rows [[{row}], ...] or the name of a CSV file", where)
        return tuple(rows)

    def emit_elements(self) -> list[sysm.Element]:
        elements = []
        for node in self.nodes:
            if node.kind != "component":
                continue
            impl = self.impl_entry(node)
            ports: dict[str, str] = {}
            for name, element in impl.doc.elements.items():
                spec = FAMILIES[element.type]
                ends = []
                for ref in (element.from_, element.to):
                    if ref.startswith("port."):
                        port = ref.removeprefix("port.")
                        if port not in ports:
                            ports[port] = self.port_target(node, port)
                        ends.append(ports[port])
                    else:
                        ends.append(_join(node.path, ref))
                path = _join(node.path, name)
                props = self._properties(spec, element.parameters, impl, ("elements", name), node.scope,
                                         f"element '{path}'")
                elements.append(sysm.Element(path, spec.name, ends[0], ends[1], props, spec.internal_states,
                                             impl.where("elements", name)))
        return elements

    def marker_pose(self, path: str) -> tuple[np.ndarray, np.ndarray]:
        """Initial global position and axes of the marker `path`."""
        m = self.markers[path]
        if m.body == "ground":
            return np.array(m.position), np.array(m.rotation)
        b = self.bodies[m.body]
        r = np.array(b.rotation)
        return np.array(b.position) + r @ np.array(m.position), r @ np.array(m.rotation)

    def apply_irregularity(self, elements: list[sysm.Element]) -> list[sysm.Element]:
        doc = self.loadcase.doc.irregularity

        def value(raw, unit: str, what: str, *loc) -> float:
            return self.evaluator.value(raw, unit, self.root.scope, self.loadcase.where("irregularity", *loc), what)

        return apply_irregularity(doc, elements, value, self.loadcase.where, self.marker_pose)

    def emit_excitations(self) -> list[sysm.Excitation]:
        result = []
        for name, exc in self.loadcase.doc.excitations.items():
            spec = FAMILIES[exc.type]
            marker = self.marker_at(self.root, exc.marker, self.loadcase.where("excitations", name, "marker"))
            reference = (self.marker_at(self.root, exc.reference, self.loadcase.where("excitations", name, "reference"))
                         if exc.reference else None)
            props = self._properties(spec, exc.parameters, self.loadcase, ("excitations", name), self.root.scope,
                                     f"excitation '{name}'")
            result.append(sysm.Excitation(name, spec.name, marker, reference, props,
                                          self.loadcase.where("excitations", name)))
        return result

    def _value_channel(self, name: str, op, elements: list[sysm.Element]) -> sysm.Operating:
        """An operating channel from an element's internal quantity (a frequency or angular speed)."""
        where = self.loadcase.where("operating", name, "value_of")
        by_path = {e.path: e for e in elements}
        element = by_path.get(op.value_of)
        if element is None:
            raise KitError(f"operating channel '{name}': no force element '{op.value_of}'"
                           + did_you_mean(op.value_of, by_path), where)
        values = {v[0]: v[1] for v in FAMILIES[element.family].values}
        if op.value not in values:
            raise KitError(f"operating channel '{name}': element '{op.value_of}' ({element.family}) has no value "
                           f"'{op.value}'" + did_you_mean(op.value or "", values), self.loadcase.where("operating", name))
        scale = {"Hz": 2.0 * np.pi, "rad/s": 1.0}.get(values[op.value])
        if scale is None:
            raise KitError(f"operating channel '{name}': value '{op.value}' is in {values[op.value]}, not a frequency "
                           "(Hz) or an angular speed (rad/s)", self.loadcase.where("operating", name, "value"))
        return sysm.Operating(name, "value", source=element.path, value=op.value, scale=scale,
                              display_unit=op.display_unit or "", description=op.description)

    def emit_operating(self, elements: list[sysm.Element]) -> list[sysm.Operating]:
        channels: list[sysm.Operating] = []
        docs = self.loadcase.doc.operating
        for name, op in docs.items():
            where = self.loadcase.where("operating", name)
            kinds = [k for k in ("speed_of", "velocity_of", "value_of", "order_of") if getattr(op, k) is not None]
            if len(kinds) != 1:
                raise KitError(f"operating channel '{name}' needs exactly one of speed_of, velocity_of, value_of, order_of"
                               + (f" (has {', '.join(kinds)})" if kinds else ""), where)
            unit = op.display_unit or ""
            if unit:
                expect = {"speed_of": "rad/s", "velocity_of": "m/s", "value_of": "rad/s", "order_of": "Hz"}[kinds[0]]
                self.evaluator.value(f"1 {unit}", expect, self.root.scope, self.loadcase.where("operating", name, "display_unit"),
                                     f"display_unit of operating channel '{name}'")
            if op.speed_of is not None:
                marker = self.marker_at(self.root, op.speed_of, self.loadcase.where("operating", name, "speed_of"))
                reference = (self.marker_at(self.root, op.relative_to, self.loadcase.where("operating", name, "relative_to"))
                             if op.relative_to else None)
                channels.append(sysm.Operating(name, "speed", marker, reference, display_unit=unit,
                                               description=op.description))
            elif op.velocity_of is not None:
                marker = self.marker_at(self.root, op.velocity_of, self.loadcase.where("operating", name, "velocity_of"))
                if op.direction is None:
                    raise KitError(f"operating channel '{name}' (velocity_of) needs a direction", where)
                d = self._vector(op.direction, "1", self.root.scope, self.loadcase.where("operating", name, "direction"),
                                 f"direction of operating channel '{name}'")
                if not np.linalg.norm(d) > 0:
                    raise KitError(f"the direction of operating channel '{name}' is zero", self.loadcase.where("operating", name, "direction"))
                channels.append(sysm.Operating(name, "velocity", marker, direction=_as_tuple(d / np.linalg.norm(d)),
                                               display_unit=unit, description=op.description))
            elif op.value_of is not None:
                channels.append(self._value_channel(name, op, elements))
            else:
                source = docs.get(op.order_of)
                speeds = [k for k, d in docs.items() if d.speed_of or d.value_of]
                if source is None or op.order_of not in speeds:
                    raise KitError(f"operating channel '{name}': order_of '{op.order_of}' must name a speed_of or value_of "
                                   "channel of this loadcase" + did_you_mean(op.order_of, speeds),
                                   self.loadcase.where("operating", name, "order_of"))
                if op.order is None:
                    raise KitError(f"operating channel '{name}' (order_of) needs an order", where)
                order = self.evaluator.value(op.order, "1", self.root.scope, self.loadcase.where("operating", name, "order"),
                                             f"order of operating channel '{name}'")
                channels.append(sysm.Operating(name, "order", source=op.order_of, order=order, display_unit=unit,
                                               description=op.description))
        return channels

    def emit_sensors(self) -> list[sysm.Sensor]:
        sensors = []
        source = self.effective.outputs_entry
        for name, sensor in self.effective.outputs.sensors.items():
            where = source.where("outputs", "sensors", name)
            marker = self.marker_at(self.root, sensor.marker, source.where("outputs", "sensors", name, "marker"))
            if sensor.frame != "global" and sensor.frame not in self.bodies:
                raise KitError(f"sensor frame '{sensor.frame}' is neither 'global' nor a body path"
                               + did_you_mean(sensor.frame, self.bodies), where)
            sensors.append(sysm.Sensor(name, marker, sensor.frame, tuple(sensor.quantities)))
        return sensors

    def _check_output_globs(self, key: str, patterns: Iterable[str], paths: Iterable[str]) -> tuple[str, ...]:
        paths = list(paths)
        for pattern in patterns:
            if pattern != "*" and not any(path_matches(p, pattern) for p in paths):
                raise KitError(f"output glob '{pattern}' matches no {key[:-1]}" + did_you_mean(pattern, paths),
                               self.effective.outputs_entry.where("outputs", key))
        return tuple(patterns)

    def solver_settings(self) -> sysm.SolverSettings:
        s = {key: layered.value for key, layered in self.effective.solver.items()}
        where = self.effective.solver_where
        scope = self.root.scope

        def value(key: str, unit: str) -> float:
            result = self.evaluator.value(s[key], unit, scope, where(key), f"solver {key}")
            if result <= 0:
                raise KitError(f"solver {key} must be positive", where(key))
            return result

        t_end, rate = value("t_end", "s"), value("output_rate", "Hz")
        if t_end * rate < 1.0:
            raise KitError(f"solver t_end = {t_end:g} s is shorter than one output sample (1 / {rate:g} Hz)",
                           where("t_end"))
        return sysm.SolverSettings(s["method"], t_end, value("step", "s"), rate, s["rtol"], s["atol"], s["rho_inf"],
                                   s["initial"])

    def tree(self, node: Node) -> tuple[sysm.InstanceNode, ...]:
        return tuple(
            sysm.InstanceNode(c.path, c.kind, c.target, c.implementation, c.implementation_source, self.tree(c))
            for c in node.children.values()
        )

    def run(self) -> sysm.System:
        self.build_tree()
        self.choose_implementations()
        self.declare_parameters()
        self.apply_overrides()
        parameters = self.evaluate_parameters()
        self.place_instances()
        self.emit_bodies_and_markers()
        self.apply_initial_motion()
        self.check_loadcase_connections()
        elements = self.emit_elements()
        if self.loadcase.doc.irregularity is not None:
            elements = self.apply_irregularity(elements)
        excitations = self.emit_excitations()
        sensors = self.emit_sensors()
        operating = self.emit_operating(elements)
        gravity = self._vector(self.loadcase.doc.gravity, "m/s^2", self.root.scope, self.loadcase.where("gravity"), "gravity")
        outputs = self.effective.outputs
        system = sysm.System(
            scenario=self.scenario.name,
            model=str(self.effective.model.value),
            loadcase=str(self.effective.loadcase.value),
            tree=self.tree(self.root),
            bodies=tuple(self.bodies.values()),
            markers=tuple(self.markers.values()),
            elements=tuple(elements),
            excitations=tuple(excitations),
            sensors=tuple(sensors),
            gravity=_as_tuple(gravity),
            solver=self.solver_settings(),
            output_forces=self._check_output_globs("forces", outputs.forces, (e.path for e in elements)),
            output_bodies=self._check_output_globs("bodies", outputs.bodies, self.bodies),
            parameters=tuple(parameters),
            operating=tuple(operating),
            analysis=resolve_analysis(self.effective, self.evaluator, self.root.scope,
                                      lambda ref, where: self.marker_at(self.root, ref, where),
                                      [e.path for e in elements]),
            kit_root=str(self.kit.root),
        )
        return replace(system, scenario_sha256=system_sha256(system))


def _plain(value: Any) -> Any:
    """dataclasses.asdict without its deep copies (seconds for a vehicle's system): dataclasses
    as dicts, lists and tuples as lists, dicts by value, everything else as it is."""
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: _plain(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def system_sha256(system: sysm.System) -> str:
    """Hash of the resolved physics and settings; independent of where values were written."""
    data = _plain(system)
    data.pop("scenario_sha256")
    data.pop("scenario")
    data.pop("kit_root")
    data.pop("analysis")  # the linear analyses read the system; the time-domain run does not depend on them
    data["parameters"] = [(p["path"], p["value"]) for p in data["parameters"]]
    for item in data["elements"] + data["excitations"]:
        item.pop("where")

    def strip_sources(tree: list) -> list:
        return [{k: (strip_sources(v) if k == "children" else v) for k, v in n.items() if k != "implementation_source"}
                for n in tree]

    data["tree"] = strip_sources(data["tree"])
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def resolve_scenario(kit: Kit, scenario: Entry, impl: Sequence[str | Assignment] = (),
                     set_: Sequence[str | Assignment] = ()) -> sysm.System:
    """Resolve a scenario of `kit` with command-line swaps (`glob=impl`) and overrides (`path=value`)."""
    return Resolver(kit, scenario, impl, set_).run()


def scenario_entry(kit: Kit, reference: str) -> Entry:
    """A scenario by name (`quickstart`) or by file path (`scenarios/quickstart.yaml`)."""
    path = Path(reference)
    if path.suffix in (".yaml", ".yml"):
        if not path.is_file():
            raise KitError("scenario file not found", Where(path))
        for entry in kit.scenarios.values():
            if entry.path.resolve() == path.resolve():
                return entry
        return parse_file(DocumentFile("scenario", path.stem, path), path.read_text(encoding="utf-8"))
    if reference not in kit.scenarios:
        raise KitError(f"unknown scenario '{reference}'" + did_you_mean(reference, kit.scenarios))
    return kit.scenarios[reference]
