"""The resolved system: plain frozen data in SI units, the input of assembly and of every analysis.

Poses are global at the initial state; marker frames are given relative to their body's frame.
Rotation matrices have the frame's axes as columns (global = R @ local).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from modelkit.kit.errors import Where

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]
PropertyValue = float | tuple[float, ...] | tuple[tuple[float, ...], ...] | str


@dataclass(frozen=True)
class FlexibleRef:
    """A flexible-body file (kit-relative) referenced by a body; `modes` and `sha256` are None
    while the file is not built."""

    file: str
    modes: int | None
    sha256: str | None = None
    inertia_coupling: str = "full"  # full | partial (modelkit/mbs/flexible.py)


@dataclass(frozen=True)
class Body:
    path: str
    mass: float  # kg
    inertia: Mat3  # kg m^2, about the centre of mass, in the body frame
    com: Vec3  # m, centre of mass in the body frame
    position: Vec3  # m, origin of the body frame in the global frame
    rotation: Mat3  # body axes in the global frame
    fixed: bool = False
    flexible: FlexibleRef | None = None
    velocity: Vec3 = (0.0, 0.0, 0.0)  # m/s, initial velocity of the centre of mass, global
    angular_velocity: Vec3 = (0.0, 0.0, 0.0)  # rad/s, initial angular velocity, global frame


@dataclass(frozen=True)
class Marker:
    path: str
    body: str  # body path, or "ground"
    position: Vec3  # m, in the body frame
    rotation: Mat3  # marker axes in the body frame
    node: int | None = None


@dataclass(frozen=True)
class Element:
    """A force element of `family` acting between two markers (paths)."""

    path: str
    family: str
    marker_from: str
    marker_to: str
    properties: dict[str, PropertyValue]
    internal_states: int = 0
    where: Where | None = None  # its place in the kit (implementation file), for messages



@dataclass(frozen=True)
class Excitation:
    path: str
    family: str
    marker: str
    reference: str | None
    properties: dict[str, PropertyValue]
    where: Where | None = None  # its place in the kit (loadcase file), for messages


@dataclass(frozen=True)
class Operating:
    """An operating channel: kind "speed" (rad/s: marker's angular velocity about its z axis minus
    the reference marker's), "velocity" (m/s: marker velocity along a global direction), "value"
    (rad/s: `scale` x the internal quantity `value` of element `source`) or "order" (Hz: order x
    the speed channel `source` / 2 pi)."""

    name: str
    kind: str
    marker: str | None = None
    reference: str | None = None
    direction: Vec3 | None = None
    source: str | None = None
    order: float = 0.0
    display_unit: str = ""
    description: str = ""
    value: str | None = None
    scale: float = 1.0


@dataclass(frozen=True)
class Sensor:
    path: str
    marker: str
    frame: str  # "global" or a body path
    quantities: tuple[str, ...]


@dataclass(frozen=True)
class Parameter:
    """A resolved parameter: SI value, the unit it is declared and shown in, and where it was set."""

    path: str
    value: float  # SI
    unit: str
    source: str


@dataclass(frozen=True)
class SolverSettings:
    method: str
    t_end: float  # s
    step: float  # s
    output_rate: float  # Hz
    rtol: float
    atol: float
    rho_inf: float
    initial: str


@dataclass(frozen=True)
class AnalysisInput:
    """A unit load of a linear analysis: force (N) or torque (N m) at a marker along a direction
    (global, or in the marker's frame at the operating point); the reaction at `reference`."""

    name: str
    marker: str
    quantity: str = "force"  # force | torque
    direction: Vec3 = (0.0, 0.0, 1.0)
    frame: str = "global"  # global | marker
    reference: str | None = None


@dataclass(frozen=True)
class AnalysisOutput:
    """A response of a linear analysis: a marker's displacement, velocity or acceleration, or an
    element's force or torque on its `to` marker, along a direction (global or marker frame)."""

    name: str
    quantity: str  # displacement | velocity | acceleration (marker); force | torque (element)
    direction: Vec3 = (0.0, 0.0, 1.0)
    frame: str = "global"  # global | marker (the marker's, or the element's `to` marker's)
    marker: str | None = None
    element: str | None = None


@dataclass(frozen=True)
class Analysis:
    """The scenario's `analysis:` (docs/linear-analyses.md), SI units."""

    type: str = "time"  # time | modal | frf
    at: str = "static"  # static | speed | time
    at_value: float = 0.0  # rad/s or m/s (speed), s (time)
    at_unit: str = ""  # SI unit of at_value: rad/s or m/s (speed), s (time)
    settle: float = 0.5  # s, spin-up and settling time of at: speed
    fmin: float = 1.0  # Hz
    fmax: float = 2000.0  # Hz
    df: float = 0.5  # Hz (linear spacing unless points_per_decade)
    points_per_decade: int | None = None
    method: str = "direct"  # direct | modal
    modes_fmax: float | None = None  # Hz; default 2 fmax
    inputs: tuple[AnalysisInput, ...] = ()
    outputs: tuple[AnalysisOutput, ...] = ()
    blocked: tuple[str, ...] = ()  # interface markers grounded for blocked forces
    campbell_speeds: tuple[float, ...] = ()  # speeds of the Campbell diagram (modal analysis), SI
    campbell_unit: str = ""  # rad/s or m/s


@dataclass(frozen=True)
class InstanceNode:
    """One node of the instance tree: a component (with its chosen implementation) or a model."""

    path: str
    kind: str  # "component" | "model"
    target: str
    implementation: str | None = None
    implementation_source: str = ""
    children: tuple[InstanceNode, ...] = ()


@dataclass(frozen=True)
class DofCount:
    bodies: int  # 6 per free body
    modal: int  # modal coordinates of flexible bodies whose files exist
    internal: int  # internal states of force elements
    unbuilt_flexible: tuple[str, ...] = ()  # flexible-body files not built yet (modes unknown)

    @property
    def total(self) -> int:
        return self.bodies + self.modal + self.internal


@dataclass(frozen=True)
class System:
    scenario: str
    model: str
    loadcase: str
    tree: tuple[InstanceNode, ...]
    bodies: tuple[Body, ...]
    markers: tuple[Marker, ...]
    elements: tuple[Element, ...]
    excitations: tuple[Excitation, ...]
    sensors: tuple[Sensor, ...]
    gravity: Vec3  # m/s^2
    solver: SolverSettings
    output_forces: tuple[str, ...]
    output_bodies: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    operating: tuple[Operating, ...] = ()
    analysis: Analysis = field(default_factory=Analysis)
    scenario_sha256: str = field(default="")
    kit_root: str = ""  # folder the data-file paths are relative to (not part of the hash)

    @property
    def driven_bodies(self) -> set[str]:
        """Bodies whose motion a prescribed-motion excitation gives (they carry no DOF)."""
        marker_body = {m.path: m.body for m in self.markers}
        return {marker_body[x.marker] for x in self.excitations if x.family.startswith("prescribed_")}

    @property
    def dof(self) -> DofCount:
        driven = self.driven_bodies
        free = [b for b in self.bodies if not b.fixed and b.path not in driven]
        modal = sum(b.flexible.modes or 0 for b in free if b.flexible is not None)
        unbuilt = tuple(b.flexible.file for b in free if b.flexible is not None and b.flexible.modes is None)
        internal = sum(e.internal_states for e in self.elements)
        return DofCount(6 * len(free), modal, internal, unbuilt)
