"""The kit's documents as pydantic models: what a user may write in each YAML file.

Every document has a `kind` and a `schema` version. Names come from the file layout
(`components/<component>/<implementation>/implementation.yaml`, `models/<model>.yaml`, ...),
so a document does not repeat its own name. Values are numbers (taken in the declared unit),
strings with a unit (`"80 km/h"`) or expressions (`"=2 * pi * f"`); see docs/kit-format.md.
"""

from __future__ import annotations

import re
import types
import typing
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from modelkit.kit.errors import KitError, did_you_mean
from modelkit.kit.yaml_source import SourceMap

SCHEMA_VERSION = 1
NAME_PATTERN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def _refuse_bool(value: Any) -> Any:
    if isinstance(value, bool):
        raise ValueError("a yes/no value is not a number or a quantity")
    return value


# A scalar as written by the user: a number in the declared unit, "80 km/h", or "=expression".
Value = Annotated[Union[int, float, str], BeforeValidator(_refuse_bool)]
Vector3 = Annotated[list[Value], Field(min_length=3, max_length=3)]
# Element and excitation properties may also be vectors or tables (lists of lists).
PropertyValue = Union[Value, list[Value], list[list[Value]]]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True, frozen=True)


class ParameterDecl(Strict):
    """A declared parameter: SI conversion via `unit`; `min`/`max` are checked after resolution.

    With `columns` (one unit per column) it is a table parameter: its value is a CSV file name
    (relative to the document that sets it), inline rows, or an expression over one other table
    parameter (evaluated row by row, e.g. "=speed_profile * ratio / wheel_radius")."""

    unit: str = "1"
    columns: list[str] | None = None
    default: Value | list[list[Value]] | None = None
    min: Value | None = None
    max: Value | None = None
    description: str = ""


class PortDecl(Strict):
    """A port: a marker the component needs from elsewhere (connected in the model)."""

    description: str = ""


class MarkerDecl(Strict):
    """A marker the component provides to others."""

    description: str = ""


class Document(Strict):
    schema_version: int = Field(alias="schema")
    description: str = ""


class ComponentDoc(Document):
    kind: Literal["component"]
    default: str
    ports: dict[str, PortDecl] = {}
    markers: dict[str, MarkerDecl] = {}
    parameters: dict[str, ParameterDecl] = {}


class BeamMaterialDoc(Strict):
    """Material of an inline beam body: Young's modulus (Pa), Poisson's ratio, density (kg/m^3)."""

    E: Value
    nu: Value
    rho: Value


class BeamSegmentDoc(Strict):
    """A uniform circular piece of an inline beam body (m)."""

    length: Value
    outer_diameter: Value
    inner_diameter: Value = 0
    elements: Value = 1


class BeamPointMassDoc(Strict):
    """A rigid disk on an inline beam body: axial position x (m), mass (kg), polar inertia ix and
    diametral inertias iy, iz about its own centre (kg m^2). Its name is a node name."""

    name: str
    x: Value
    mass: Value = 0
    ix: Value = 0
    iy: Value = 0
    iz: Value = 0


class BeamModesDoc(Strict):
    cutoff: Value | None = None
    count: int | None = Field(None, ge=0)


class BeamBodyDoc(Strict):
    """A Timoshenko beam along the body x axis, built from these values when the scenario is
    resolved (modelkit.flex.inline_beam): every named node (`nodes` and the point masses) is a
    Craig-Bampton interface node that markers name with `node: <name>`."""

    material: BeamMaterialDoc
    segments: Annotated[list[BeamSegmentDoc], Field(min_length=1)]
    x0: Value = 0
    point_masses: list[BeamPointMassDoc] = []
    nodes: dict[str, Value] = {}
    modes: BeamModesDoc
    damping_ratio: Value | None = None


class BodyDoc(Strict):
    """A body of an implementation; position/rotation place its frame in the component frame.

    `inertia` is about the centre of mass in the body frame: three principal values
    [Ixx, Iyy, Izz] or six [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2). `com` is the centre of mass
    in the body frame (m). `rotation` holds Cardan angles x-y'-z'' (bare numbers in degrees).
    `flexible` names a flexible-body file (.h5) relative to this document, `beam` describes a
    Timoshenko beam body built at resolution (at most one of the two); `fixed` welds the
    body to the ground. `inertia_coupling` of a flexible body: `full` keeps every inertia term
    of the floating frame; `partial` drops those of second order in the modal coordinates and
    the angular velocity (modelkit/mbs/flexible.py), as ADAMS' partial coupling does.
    """

    mass: Value
    inertia: Annotated[list[Value], Field(min_length=3, max_length=6)]
    com: Vector3 = [0, 0, 0]
    position: Vector3 = [0, 0, 0]
    rotation: Vector3 = [0, 0, 0]
    flexible: str | None = None
    inertia_coupling: Literal["full", "partial"] = "full"
    beam: BeamBodyDoc | None = None
    fixed: bool = False
    description: str = ""


class MarkerDoc(Strict):
    """A body-fixed frame; `position` and `rotation` are given in the component frame."""

    body: str
    position: Vector3 = [0, 0, 0]
    rotation: Vector3 = [0, 0, 0]
    node: int | str | None = None
    description: str = ""


class ElementDoc(Strict):
    """A force element of family `type` acting from marker `from_` on marker `to`.

    Marker references are the implementation's own markers or `port.<name>`.
    """

    type: str
    from_: str = Field(alias="from")
    to: str
    parameters: dict[str, PropertyValue] = {}
    description: str = ""


class ImplementationDoc(Document):
    kind: Literal["implementation"]
    parameters: dict[str, Value] = {}
    local_parameters: dict[str, ParameterDecl] = {}
    bodies: dict[str, BodyDoc] = {}
    markers: dict[str, MarkerDoc] = {}
    elements: dict[str, ElementDoc] = {}


class InstanceDoc(Strict):
    """An instance of a component or of a model, placed in the parent frame.

    `mirror` reflects the instance about a plane of its own frame (`xz` swaps left and right)
    before it is placed; frames stay right-handed.
    """

    component: str | None = None
    model: str | None = None
    implementation: str | None = None
    position: Vector3 = [0, 0, 0]
    rotation: Vector3 = [0, 0, 0]
    mirror: Literal["xy", "xz", "yz"] | None = None
    parameters: dict[str, Value] = {}
    description: str = ""


class ModelDoc(Document):
    kind: Literal["model"]
    parameters: dict[str, ParameterDecl] = {}
    ports: dict[str, PortDecl] = {}
    markers: dict[str, str] = {}
    instances: dict[str, InstanceDoc]
    connections: dict[str, str] = {}
    overrides: dict[str, Value] = {}


class ExcitationDoc(Strict):
    """A drive or excitation of family `type` applied at `marker` (an instance path)."""

    type: str
    marker: str
    reference: str | None = None
    parameters: dict[str, PropertyValue] = {}
    description: str = ""


class OperatingDoc(Strict):
    """An operating channel of the loadcase (written to /operating): exactly one of
    `speed_of` (angular speed of a marker about its z axis, minus that of `relative_to`),
    `velocity_of` (velocity of a marker along `direction`, global), `value_of` (an element's
    internal quantity `value` that is a frequency or an angular speed, as an angular speed: the
    motor's electrical frequency f1 -> 2 pi f1) or `order_of` (the frequency of order `order` of
    another operating channel that is a speed: order x speed / 2 pi)."""

    speed_of: str | None = None
    relative_to: str | None = None
    velocity_of: str | None = None
    direction: Vector3 | None = None
    value_of: str | None = None
    value: str | None = None
    order_of: str | None = None
    order: Value | None = None
    display_unit: str | None = None
    description: str = ""


class InitialMotionDoc(Strict):
    """Initial velocity of the centre of mass (m/s) and angular velocity (rad/s), global frame."""

    velocity: Vector3 = [0, 0, 0]
    angular_velocity: Vector3 = [0, 0, 0]


class IrregularityDoc(Strict):
    """Random vertical track irregularity under the wheel_rail contacts, generated from a standard
    spectrum (modelkit/mbs/track_irregularity.py) with random phases from `seed`."""

    spectrum: str
    seed: int = 0
    wavelengths: list[Value] = Field(min_length=2, max_length=2)
    length: Value = "500 m"
    step: Value | None = None
    fade_in: Value = "5 m"
    scale: Value = 1
    elements: list[str] = ["*"]


class LoadcaseDoc(Document):
    kind: Literal["loadcase"]
    parameters: dict[str, ParameterDecl] = {}
    overrides: dict[str, Value] = {}
    gravity: Vector3 = [0, 0, "-9.80665 m/s^2"]
    initial_motion: dict[str, InitialMotionDoc] = {}
    irregularity: IrregularityDoc | None = None
    instances: dict[str, InstanceDoc] = {}
    connections: dict[str, str] = {}
    excitations: dict[str, ExcitationDoc] = {}
    operating: dict[str, OperatingDoc] = {}


class SolverDoc(Strict):
    method: Literal["bdf", "radau", "gen-alpha"] = "gen-alpha"
    t_end: Value | None = None  # required, here or in a base scenario
    step: Value = "1e-4 s"
    output_rate: Value = "8192 Hz"
    rtol: float = 1e-6
    atol: float = 1e-9
    rho_inf: float = Field(0.9, ge=0.0, le=1.0)
    initial: Literal["rest", "static"] = "rest"


class SensorDoc(Strict):
    """Motion of a marker, expressed in the global frame or in the frame of a body (its path)."""

    marker: str
    frame: str = "global"
    quantities: list[Literal["position", "velocity", "acceleration", "orientation", "angular_velocity",
                             "angular_acceleration"]] = [
        "position",
        "velocity",
        "acceleration",
    ]


class OutputsDoc(Strict):
    sensors: dict[str, SensorDoc] = {}
    forces: list[str] = ["*"]
    bodies: list[str] = ["*"]


class AnalysisInputDoc(Strict):
    """A unit load of a linear analysis (docs/linear-analyses.md)."""

    marker: str
    quantity: Literal["force", "torque"] = "force"
    direction: Vector3 = [0, 0, 1]
    frame: Literal["global", "marker"] = "global"
    reference: str | None = None


class AnalysisOutputDoc(Strict):
    """A response of a linear analysis: a marker motion or an element load."""

    marker: str | None = None
    element: str | None = None
    quantity: Literal["displacement", "velocity", "acceleration", "force", "torque"]
    direction: Vector3 = [0, 0, 1]
    frame: Literal["global", "marker"] = "global"


class CampbellDoc(Strict):
    speeds: list[Value]


class AnalysisDoc(Strict):
    """The linear analysis of a scenario (modelkit/kit/analysis.py resolves it)."""

    type: Literal["time", "modal", "frf"] = "time"
    at: str = "static"  # static | speed=<speed> | t=<time>
    settle: Value = "0.5 s"
    fmin: Value = "1 Hz"
    fmax: Value = "2 kHz"
    df: Value = "0.5 Hz"
    points_per_decade: int | None = Field(None, ge=1)
    method: Literal["direct", "modal"] = "direct"
    modes_fmax: Value | None = None
    inputs: dict[str, AnalysisInputDoc] = {}
    outputs: dict[str, AnalysisOutputDoc] = {}
    blocked: list[str] = []
    campbell: CampbellDoc | None = None


class ScenarioDoc(Document):
    kind: Literal["scenario"]
    base: str | None = None  # a scenario this one refines (modelkit/kit/scenario_base.py)
    model: str | None = None  # required, here or in the base
    loadcase: str | None = None
    swaps: dict[str, str] = {}
    overrides: dict[str, Value] = {}
    solver: SolverDoc | None = None
    outputs: OutputsDoc = OutputsDoc()
    analysis: AnalysisDoc | None = None


class VariationDoc(Strict):
    """Factors of a grid or zip: implementation swaps (glob -> implementations) and parameter
    overrides (glob -> values with units), each with its list of levels."""

    swaps: dict[str, list[str]] = {}
    overrides: dict[str, list[Value]] = {}


class VariantDoc(Strict):
    """One named variant: its swaps (glob -> implementation) and overrides (glob -> value)."""

    swaps: dict[str, str] = {}
    overrides: dict[str, Value] = {}


class DesignDoc(Strict):
    """A design of experiments (modelkit/campaign/design.py).

    `factors`: parameter glob -> levels (full factorial, one at a time) or [low, high] bounds
    (Latin hypercube, `samples` points drawn with `seed`); `swaps`: component glob ->
    implementations (full factorial and one at a time only)."""

    method: Literal["full_factorial", "latin_hypercube", "one_at_a_time"]
    samples: int | None = Field(None, ge=1)
    seed: int = 0
    factors: dict[str, list[Value]] = {}
    swaps: dict[str, list[str]] = {}


class ResponseDoc(Strict):
    """A named scalar extracted from each run (modelkit/campaign/responses.py).

    `channel` is a result channel with a direction for vectors (`sensors/housing/acceleration:z`),
    or `frf/<output>/<input>` of a frequency response (`frf_max`, `frf_peak_frequency`);
    `order` names an order the loadcase declares (`mesh_1`) for `order_rms`, `order_max` and
    `resonance_speed`; `start` skips the start of the record (s); `bandwidth` is the Vold-Kalman
    filter bandwidth; `unit` the unit the value is reported in."""

    channel: str | None = None
    measure: Literal["max", "min", "mean", "rms", "order_rms", "order_max", "peak_frequency",
                     "resonance_speed", "first_frequency", "frf_max", "frf_peak_frequency"]
    order: str | None = None
    start: Value = "0 s"
    bandwidth: Value = "20 Hz"
    unit: str = "1"


class CampaignDoc(Document):
    kind: Literal["campaign"]
    scenario: str
    analysis: Literal["time", "modal", "frf"] = "time"
    t_end: Value | None = None  # end time of every run (overrides the scenario's solver t_end)
    baseline: str | None = None  # the variant that `<response>_baseline` in checks refers to
    grid: VariationDoc | None = None
    zip: VariationDoc | None = None
    variants: dict[str, VariantDoc] = {}
    design: DesignDoc | None = None
    responses: dict[str, ResponseDoc] = {}
    checks: list[str] = []


DOCUMENT_KINDS: dict[str, type[Document]] = {
    "component": ComponentDoc,
    "implementation": ImplementationDoc,
    "model": ModelDoc,
    "loadcase": LoadcaseDoc,
    "scenario": ScenarioDoc,
    "campaign": CampaignDoc,
}


def _model_class(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    return None


def _fields_at(cls: type[BaseModel], loc: tuple[str | int, ...]) -> list[str]:
    """Field names valid at `loc` inside document class `cls` (for 'did you mean')."""
    annotation: Any = cls
    for part in loc:
        model = _model_class(annotation)
        if model is not None:
            field = next(
                (f for n, f in model.model_fields.items() if part in (n, f.alias)), None
            )
            if field is None:
                return []
            annotation = field.annotation
            continue
        annotation = _strip_optional(annotation)
        args = typing.get_args(annotation)
        if typing.get_origin(annotation) in (dict, list) and args:
            annotation = args[-1]
        else:
            return []
    model = _model_class(_strip_optional(annotation))
    if model is None:
        return []
    return [f.alias or n for n, f in model.model_fields.items()]


def _strip_optional(annotation: Any) -> Any:
    if typing.get_origin(annotation) in (Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        if len(args) == 1:
            return args[0]
    return annotation


def _describe(error: dict[str, Any], cls: type[BaseModel]) -> str:
    loc = tuple(error["loc"])
    kind = error["type"]
    where = ".".join(str(p) for p in loc)
    if kind == "extra_forbidden":
        return f"unknown field '{loc[-1]}'" + did_you_mean(str(loc[-1]), _fields_at(cls, loc[:-1]))
    if kind == "missing":
        return f"missing required field '{where}'"
    if kind == "literal_error":
        return f"'{where}' must be one of {error['ctx']['expected']}, not {error['input']!r}"
    message = str(error["msg"])
    message = message.removeprefix("Value error, ")
    return f"'{where}': {message} (got {error['input']!r})"


def parse_document(
    data: dict[str, Any], smap: SourceMap, expected_kind: str, name: str
) -> Document:
    """Validate raw YAML data as a document of `expected_kind`; errors carry file and line."""
    if not NAME_PATTERN.match(name):
        raise KitError(
            f"'{name}' is not a valid name: use letters, digits and '_', not starting with a digit",
            smap.where(),
        )
    kind = data.get("kind")
    if kind != expected_kind:
        shown = "missing" if kind is None else repr(kind)
        raise KitError(
            f"this file must have 'kind: {expected_kind}' (kind is {shown})",
            smap.where("kind"),
        )
    if data.get("schema") != SCHEMA_VERSION:
        raise KitError(
            f"unsupported or missing 'schema: {data.get('schema')}' (this modelkit reads schema {SCHEMA_VERSION})",
            smap.where("schema"),
        )
    cls = DOCUMENT_KINDS[expected_kind]
    try:
        return cls.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        raise KitError(_describe(first, cls), smap.where(*first["loc"])) from None
