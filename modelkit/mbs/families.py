"""The contract of each element family: the properties it takes, with units, and its state size.

Kit documents name a family by `type:`; resolution checks every property against the family's
declaration and converts it to SI. The kernels that evaluate the families live beside this
module, one module per family.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

PropertyKind = Literal["quantity", "table", "choice"]


@dataclass(frozen=True)
class PropertySpec:
    """One property of a family.

    `unit` is one unit for a scalar or for every entry, or one unit per entry of a vector
    (`size` entries); for a table it is the unit of each column (two for a curve or a time
    series). A table is written inline as rows `[[x, y], ...]` or as the name of a CSV file
    (relative to the document; a header `deflection [mm], force [kN]` may give other column
    units); its first column increases strictly and it has at least `min_rows` rows.
    `default=None` with `required=False` means the family computes it or does without.
    """

    unit: str | tuple[str, ...] = "1"
    size: int = 1
    required: bool = True
    default: float | tuple[float, ...] | str | None = None
    kind: PropertyKind = "quantity"
    choices: tuple[str, ...] = ()
    # bounds in SI, each value checked at resolution: min <= v, above < v (above=0.0: a divisor,
    # e.g. a series damper's damping), v <= max, v < below (e.g. a Poisson ratio below 0.5)
    min: float | None = None
    above: float | None = None
    max: float | None = None
    below: float | None = None
    integer: bool = False  # a count (teeth, balls, slices, pole pairs): a whole number
    min_rows: int = 2  # tables: 2 for an interpolated curve, 1 for a list (e.g. excitation orders)
    description: str = ""

    def unit_of(self, index: int) -> str:
        return self.unit[index] if isinstance(self.unit, tuple) else self.unit


@dataclass(frozen=True)
class PropertyOrder:
    """Two scalar properties of a family in order: `lower` below `upper` (`strict`) or at most it,
    e.g. a ball diameter below the pitch diameter. Resolution checks it on the values (given or
    default; a property that is left out without a default is not checked) and names the place of
    `lower` (of `upper` when only that one is given)."""

    lower: str
    upper: str
    strict: bool = True
    reason: str = ""


# channels every element writes (results/writer.py); a family's values must use other names
ELEMENT_CHANNELS = frozenset({"force", "torque", "force_local", "torque_local"})


@dataclass(frozen=True)
class FamilySpec:
    """A force-element or excitation family: its properties and internal state count."""

    name: str
    role: Literal["element", "excitation"]
    description: str
    reference: str
    properties: dict[str, PropertySpec] = field(default_factory=dict)
    internal_states: int = 0
    # internal quantities the kernel writes to Work.elem_values[row, k] (k < forces.N_VALUES), in
    # this order, as (name, unit, description); the result file has forces/<element>/<name>
    values: tuple[tuple[str, str, str], ...] = ()
    order: tuple[PropertyOrder, ...] = ()  # relations between properties that bounds cannot express

    def __post_init__(self) -> None:
        clash = {v[0] for v in self.values} & ELEMENT_CHANNELS
        if clash:
            raise ValueError(f"family '{self.name}': value names {sorted(clash)} clash with the element channels")
        for o in self.order:
            for name in (o.lower, o.upper):
                prop = self.properties.get(name)
                if prop is None or prop.kind != "quantity" or prop.size != 1:
                    raise ValueError(f"family '{self.name}': order {o.lower} < {o.upper} needs scalar properties")


_HALF_PI = 1.5707963267948966  # rad, 90 deg
_TRANSLATION_ROTATION = ("N/m",) * 3 + ("N*m/rad",) * 3
_TRANSLATION_ROTATION_DAMPING = ("N*s/m",) * 3 + ("N*m*s/rad",) * 3
_FORCE_TORQUE = ("N",) * 3 + ("N*m",) * 3

def _spectrum_properties() -> dict[str, PropertySpec]:
    """Optional tables of a bushing's complex stiffness over frequency for the frequency-domain
    analyses (seed 001, eq. 1; modelkit/linear/complex_stiffness.py); the time domain ignores them."""
    return {
        "stiffness_spectrum": PropertySpec(("Hz", *_TRANSLATION_ROTATION), kind="table", required=False, min_rows=1,
                                           description="storage stiffness k'(f) of x y z rx ry rz in the element "
                                                       "frame (frequency-domain analyses only)"),
        "loss_factor_spectrum": PropertySpec(("Hz",) + ("1",) * 6, kind="table", required=False, min_rows=1,
                                             description="loss factor eta(f) of the six directions: k* = k' (1 + i "
                                                         "eta) (frequency-domain analyses only)"),
    }


def _waveform_properties(unit: str) -> dict[str, PropertySpec]:
    """Properties of a force or torque excitation whose value has `unit`."""
    return {
        "direction": PropertySpec("1", size=3, description="unit vector (normalised if not)"),
        "waveform": PropertySpec(kind="choice", required=False, default="constant",
                                 choices=("constant", "harmonic", "sweep", "table")),
        "amplitude": PropertySpec(unit, required=False, default=0.0),
        "offset": PropertySpec(unit, required=False, default=0.0),
        "frequency": PropertySpec("Hz", required=False, default=0.0, min=0.0,
                                  description="harmonic frequency, or start frequency of a sweep"),
        "sweep_rate": PropertySpec("Hz/s", required=False, default=0.0),
        "phase": PropertySpec("rad", required=False, default=0.0),
        "frame": PropertySpec(kind="choice", required=False, default="global", choices=("global", "marker"),
                              description="direction fixed in space or turning with the marker"),
        "ramp_time": PropertySpec("s", required=False, default=0.0, min=0.0,
                                  description="the value rises as (1 - cos(pi t / ramp_time)) / 2"),
        "table": PropertySpec(("s", unit), kind="table", required=False, description="value over time (waveform: table)"),
    }


FAMILIES: dict[str, FamilySpec] = {
    spec.name: spec
    for spec in [
        FamilySpec(
            "bushing",
            "element",
            "6-DOF linear bushing in the frame of the `from` marker (or the mid frame of both markers)",
            "seed 000, 5.2 (elastomer bushings with dynamic stiffening)",
            {
                "stiffness": PropertySpec(_TRANSLATION_ROTATION, size=6, min=0.0),
                "damping": PropertySpec(_TRANSLATION_ROTATION_DAMPING, size=6, required=False, default=(0.0,) * 6, min=0.0),
                "preload": PropertySpec(_FORCE_TORQUE, size=6, required=False, default=(0.0,) * 6),
                "dynamic_factor": PropertySpec("1", required=False, default=1.0, min=1.0,
                                               description="multiplies stiffness and damping (dynamic stiffening)"),
                "frame": PropertySpec(kind="choice", required=False, default="from", choices=("from", "mid"),
                                      description="element frame: the `from` marker, or the mid frame (symmetric)"),
                **_spectrum_properties(),
            },
        ),
        FamilySpec(
            "elastomer_bushing",
            "element",
            "6-DOF elastomer bushing with frequency-dependent stiffness: static spring parallel to up to three "
            "Maxwell branches (generalised Maxwell / Prony series), the same relaxation in every direction",
            "Tschoegl, The Phenomenological Theory of Linear Viscoelastic Behavior (1989), ch. 3; Berg, Vehicle "
            "System Dynamics 30 (1998) 197-212; Sjoberg & Kari, Nonlinear Dynamics 33 (2003) 323-336; "
            "modelkit/mbs/elements/elastomer_bushing.py",
            {
                "stiffness": PropertySpec(_TRANSLATION_ROTATION, size=6, min=0.0,
                                          description="static (omega -> 0) stiffness k per direction"),
                "relaxation_strength": PropertySpec("1", size=3, min=0.0,
                                                    description="g_j of the three Maxwell branches (branch stiffness "
                                                                "g_j k; 0 switches a branch off): k(omega -> inf) = "
                                                                "k (1 + sum g_j)"),
                "relaxation_time": PropertySpec("s", size=3, above=0.0,
                                                description="tau_j = c_j / k_j of the branches"),
                "damping": PropertySpec(_TRANSLATION_ROTATION_DAMPING, size=6, required=False, default=(0.0,) * 6,
                                        min=0.0, description="viscous damping parallel to the springs"),
                "preload": PropertySpec(_FORCE_TORQUE, size=6, required=False, default=(0.0,) * 6),
                "frame": PropertySpec(kind="choice", required=False, default="from", choices=("from", "mid"),
                                      description="element frame: the `from` marker, or the mid frame (symmetric)"),
                **_spectrum_properties(),
            },
            internal_states=18,
        ),
        FamilySpec(
            "spring_damper",
            "element",
            "point-to-point (bipolar) linear spring-damper along the line between the markers",
            "seed 002, III (bipolar force F(t, r, r'))",
            {
                "stiffness": PropertySpec("N/m", min=0.0),
                "damping": PropertySpec("N*s/m", required=False, default=0.0, min=0.0),
                "free_length": PropertySpec("m", required=False, default=None, min=0.0,
                                            description="default: the initial marker distance"),
                "preload": PropertySpec("N", required=False, default=0.0),
                "force_curve": PropertySpec(("m", "N"), kind="table", required=False,
                                            description="force over deflection, replaces stiffness"),
                "damping_curve": PropertySpec(("m/s", "N"), kind="table", required=False,
                                              description="force over deflection rate, replaces damping"),
            },
        ),
        FamilySpec(
            "series_damper",
            "element",
            "spring in series with a damper (Maxwell) along the line between the markers",
            "seed 002, III (series visco-elastic damper with an extra state x1)",
            {
                "stiffness": PropertySpec("N/m", min=0.0),
                "damping": PropertySpec("N*s/m", above=0.0),
                "force_curve": PropertySpec(("m", "N"), kind="table", required=False,
                                            description="spring force over spring deflection, replaces stiffness"),
                "damping_curve": PropertySpec(("m/s", "N"), kind="table", required=False,
                                              description="damper force over damper velocity (strictly increasing), "
                                                          "replaces damping"),
            },
            internal_states=1,
        ),
        FamilySpec(
            "stop",
            "element",
            "stop with a free gap along one axis of the `from` marker, nonlinear stiffness beyond the gap",
            "seed 002, I (lateral stop: rubber element with a free gap)",
            {
                "direction": PropertySpec("1", size=3, description="axis in the `from` marker frame"),
                "gap": PropertySpec("m", min=0.0, description="free travel on either side"),
                "stiffness": PropertySpec("N/m", required=False, default=0.0, min=0.0),
                "force_curve": PropertySpec(("m", "N"), kind="table", required=False,
                                            description="force over penetration beyond the gap, replaces stiffness"),
                "damping": PropertySpec("N*s/m", required=False, default=0.0, min=0.0,
                                        description="acts only in contact"),
            },
        ),
        FamilySpec(
            "air_spring",
            "element",
            "thermodynamic air spring: bag (effective area, volume) and auxiliary reservoir connected by a pipe "
            "with laminar and quadratic losses, polytropic gas law per volume, plus the linear bellows stiffness; "
            "vertical along the z axis of the `from` (lower seat) marker",
            "Docquier, Fisette & Jeanmart, Veh. Syst. Dyn. 52 (2014) 1535; Berg, Veh. Syst. Dyn. 32 (1999) 143; "
            "Oda & Nishimura, Bull. JSME 13 (1970) 1140; seed 002, V; modelkit/mbs/elements/air_spring.py",
            {
                "effective_area": PropertySpec("m^2", above=0.0, description="effective area A_e at the design "
                                                                                   "height"),
                "area_gradient": PropertySpec("m^2/m", required=False, default=0.0,
                                              description="dA_e / d(compression): growth of the effective area as "
                                                          "the bag is compressed (adds (p - p_atm) g to the stiffness)"),
                "bag_volume": PropertySpec("m^3", above=0.0, description="bag volume V1 at the design height"),
                "reservoir_volume": PropertySpec("m^3", above=0.0, description="auxiliary reservoir volume V2"),
                "static_load": PropertySpec("N", min=0.0, description="load carried at the design height: sets the "
                                                                        "design pressure p0 = p_atm + load / A_e"),
                "polytropic_exponent": PropertySpec("1", required=False, default=1.4, min=1.0, max=1.4,
                                                    description="n of p / rho^n = const: 1 isothermal, 1.4 adiabatic"),
                "pipe_diameter": PropertySpec("m", min=0.0, description="inner diameter d of the connecting pipe "
                                                                        "(orifice area pi d^2 / 4); 0 seals the bag"),
                "pipe_length": PropertySpec("m", required=False, default=0.0, min=0.0,
                                            description="length l of the pipe for the laminar loss 128 mu l / (pi d^4)"),
                "loss_coefficient": PropertySpec("1", required=False, default=0.0, min=0.0,
                                                 description="zeta of the quadratic loss dp = zeta rho v^2 / 2 "
                                                             "(orifice, pipe entry and exit)"),
                "viscosity": PropertySpec("Pa*s", required=False, default=1.81e-5, above=0.0,
                                          description="dynamic viscosity of air (1.81e-5 Pa s at 20 degC)"),
                "critical_reynolds": PropertySpec("1", required=False, default=2000.0, min=0.0,
                                                  description="below this Reynolds number of the pipe flow the "
                                                              "quadratic loss turns linear (laminar); 0: quadratic "
                                                              "down to zero flow"),
                "temperature": PropertySpec("K", required=False, default=293.15, above=0.0,
                                            description="gas temperature at the design state (for its density)"),
                "atmospheric_pressure": PropertySpec("Pa", required=False, default=101325.0, above=0.0),
                "stiffness": PropertySpec(_TRANSLATION_ROTATION, size=6, required=False, default=(0.0,) * 6, min=0.0,
                                          description="bellows: shear x, y, (z, added to the gas), tilt, tilt, torsion"),
                "damping": PropertySpec(_TRANSLATION_ROTATION_DAMPING, size=6, required=False, default=(0.0,) * 6,
                                        min=0.0),
            },
            internal_states=2,  # pressure deviations of bag and reservoir from the design pressure, times A_e (N)
            values=(("pressure", "Pa", "gauge pressure p1 - p_atm in the bag"),
                    ("reservoir_pressure", "Pa", "gauge pressure p2 - p_atm in the reservoir"),
                    ("orifice_flow", "kg/s", "mass flow through the pipe from the bag into the reservoir")),
        ),
        FamilySpec(
            "mount",
            "element",
            "elastomer mount from dynamic stiffness and loss angle at a reference frequency (a bushing)",
            "seed 003, eq. 2: c = c_dyn / sqrt(1 + tan^2 delta), d = c tan(delta) / (2 pi f)",
            {
                "dynamic_stiffness": PropertySpec(_TRANSLATION_ROTATION, size=6, min=0.0),
                "loss_angle": PropertySpec("rad", size=6, min=0.0, below=_HALF_PI,
                                           description="delta of tan(delta) = k'' / k', below 90 deg"),
                "frequency": PropertySpec("Hz", above=0.0, description="reference frequency of the data"),
            },
        ),
        FamilySpec(
            "viscoelastic",
            "element",
            "spring k1 in series with a spring k2 parallel to a damper c, along the line between the markers",
            "seed 002, IV (parallel visco-elastic damper model)",
            {
                "stiffness": PropertySpec("N/m", min=0.0, description="series spring k1"),
                "parallel_stiffness": PropertySpec("N/m", min=0.0, description="spring k2 parallel to the damper"),
                "damping": PropertySpec("N*s/m", above=0.0),
            },
            internal_states=1,
        ),
        FamilySpec(
            "ball_bearing",
            "element",
            "deep-groove / angular-contact ball bearing, Hertzian point contacts per ball, clearance, rotating cage",
            "Harris & Kotzalas, Rolling Bearing Analysis, 5th ed. (2007), ch. 2, 6, 7; Hamrock-Brewe (1977) "
            "ellipse approximations; ISO/TS 16281 (DIN 26281) clearance; modelkit/mbs/elements/ball_bearing.py",
            {
                "balls": PropertySpec("1", min=3.0, integer=True, description="number of balls Z"),
                "ball_diameter": PropertySpec("m", above=0.0, description="ball diameter D (below d_m)"),
                "pitch_diameter": PropertySpec("m", above=0.0, description="pitch circle diameter d_m"),
                "contact_angle": PropertySpec("rad", required=False, default=0.0, min=0.0, below=_HALF_PI,
                                              description="nominal (unloaded, zero-clearance) contact angle, below "
                                                          "90 deg; the loaded angle follows the groove centres"),
                "radial_clearance": PropertySpec("m", required=False, default=0.0, min=0.0,
                                                 description="operating radial internal clearance (ISO 5753-1: total "
                                                             "radial play = diametral clearance P_d; each ball has "
                                                             "P_d / 2 of play); no preload"),
                "inner_conformity": PropertySpec("1", required=False, default=0.52, above=0.5,
                                                 description="inner groove radius / ball diameter (> 0.5)"),
                "outer_conformity": PropertySpec("1", required=False, default=0.53, above=0.5,
                                                 description="outer groove radius / ball diameter (> 0.5)"),
                "youngs_modulus": PropertySpec("Pa", required=False, default=2.08e11, above=0.0),
                "poisson_ratio": PropertySpec("1", required=False, default=0.3, min=0.0, below=0.5),
                "damping": PropertySpec("N*s/m", required=False, default=0.0, min=0.0,
                                        description="bearing damping, split over the loaded contacts in proportion "
                                                    "to their contact stiffness"),
            },
            internal_states=1,  # cage angle
            order=(PropertyOrder("ball_diameter", "pitch_diameter", reason="the balls sit on the pitch circle"),),
        ),
        FamilySpec(
            "roller_bearing",
            "element",
            "tapered or cylindrical roller bearing, line contacts sliced along each roller, clearance, rotating cage",
            "ISO/TS 16281:2008 (DIN 26281) slicing and logarithmic profile; Palmgren, Ball and Roller Bearing "
            "Engineering (1959), line contact; modelkit/mbs/elements/roller_bearing.py",
            {
                "rollers": PropertySpec("1", min=3.0, integer=True, description="number of rollers Z"),
                "roller_diameter": PropertySpec("m", above=0.0, description="(mean) roller diameter D (below d_m)"),
                "roller_length": PropertySpec("m", above=0.0, description="effective contact length l"),
                "pitch_diameter": PropertySpec("m", above=0.0, description="pitch circle diameter d_m"),
                "contact_angle": PropertySpec("rad", required=False, default=0.0, min=0.0, max=_HALF_PI,
                                              description="contact angle (0: cylindrical); with a > 0 the bearing "
                                                          "carries the shaft's axial load toward +z of the markers"),
                "radial_clearance": PropertySpec("m", required=False, default=0.0,
                                                 description="operating radial clearance (ISO 5753-1: total radial "
                                                             "play); negative = preload"),
                "slices": PropertySpec("1", required=False, default=10.0, min=1.0, integer=True,
                                      description="slices per roller"),
                "crowning": PropertySpec("m", required=False, default=0.0, min=0.0,
                                         description="logarithmic profile c ln(1/(1 - (2x/l)^2)) (Lundberg); "
                                                     "ISO/TS 16281 reference c = 0.00035 D; 0: straight rollers"),
                "damping": PropertySpec("N*s/m", required=False, default=0.0, min=0.0,
                                        description="bearing damping, split over the loaded slices in proportion "
                                                    "to their contact stiffness"),
            },
            internal_states=1,  # cage angle
            order=(PropertyOrder("roller_diameter", "pitch_diameter", reason="the rollers sit on the pitch circle"),),
        ),
        FamilySpec(
            "gear_mesh",
            "element",
            "external spur/helical gear mesh from the pinion (`from`) to the wheel (`to`) marker: ISO 6336-1 "
            "tooth stiffness varying over the mesh cycle, sliced over the face width",
            "ISO 6336-1:2019 / DIN 3990-1 (c', c_gamma), ISO 21771 (geometry); seed 000, 5.1",
            {
                "teeth_pinion": PropertySpec("1", min=5.0, integer=True),
                "teeth_wheel": PropertySpec("1", min=5.0, integer=True),
                "normal_module": PropertySpec("m", above=0.0),
                "pressure_angle": PropertySpec("rad", required=False, default=0.349065850398866, above=0.0,
                                               below=_HALF_PI,
                                               description="normal pressure angle of the basic rack (0 to 90 deg)"),
                "helix_angle": PropertySpec("rad", required=False, default=0.0, above=-_HALF_PI, below=_HALF_PI,
                                            description="at the reference circle, |beta| < 90 deg; > 0 right-hand "
                                                        "pinion (ISO 21771)"),
                "face_width": PropertySpec("m", above=0.0),
                "profile_shift_pinion": PropertySpec("1", required=False, default=0.0),
                "profile_shift_wheel": PropertySpec("1", required=False, default=0.0),
                "addendum_coefficient": PropertySpec("1", required=False, default=1.0, min=0.0,
                                                     description="h_aP / m_n of the basic rack (ISO 53: 1)"),
                "dedendum_coefficient": PropertySpec("1", required=False, default=1.25, min=0.0,
                                                     description="h_fP / m_n of the basic rack (ISO 53 A: 1.25)"),
                "slices": PropertySpec("1", required=False, default=100.0, min=1.0, integer=True,
                                       description="slices over the face width (seed 000, 5.1: 100)"),
                "damping_ratio": PropertySpec("1", required=False, default=0.05, min=0.0,
                                              description="of the mesh: c = 2 zeta sqrt(c_gamma b m_red), m_red from "
                                                          "the polar inertias of the gear bodies"),
                "damping": PropertySpec("N*s/m", required=False, default=None, min=0.0,
                                        description="mesh damping along the line of action, replaces damping_ratio"),
                "pinion_inertia": PropertySpec("kg*m^2", required=False, default=None, above=0.0,
                                               description="polar inertia for m_red (default: the pinion body's)"),
                "wheel_inertia": PropertySpec("kg*m^2", required=False, default=None, above=0.0,
                                              description="polar inertia for m_red (default: the wheel body's)"),
                "backlash": PropertySpec("m", required=False, default=0.0, min=0.0,
                                         description="normal backlash j_bn at the initial pose (drive flanks touching)"),
                "mesh_phase": PropertySpec("1", required=False, default=0.0,
                                           description="mesh cycle fraction at the initial pose (0: a tooth pair "
                                                       "enters contact at the face centre)"),
                "tip_relief": PropertySpec("m", required=False, default=0.0, min=0.0,
                                           description="linear tip relief C_a at the tips of both gears"),
                "tip_relief_length": PropertySpec("m", required=False, default=None, min=0.0,
                                                  description="along the path of contact; default: long relief "
                                                              "(eps_alpha - 1) p_bt"),
                "lead_crowning": PropertySpec("m", required=False, default=0.0, min=0.0,
                                              description="parabolic, C_b at both face ends"),
                "transmission_error": PropertySpec(("1", "m"), kind="table", required=False,
                                                   description="flank gap over the mesh phase (0..1), "
                                                               "subtracted from the approach"),
                "youngs_modulus": PropertySpec("Pa", required=False, default=206e9, above=0.0,
                                               description="equivalent modulus 2 E1 E2 / (E1 + E2); c' scales with "
                                                           "E / 206 GPa"),
                "blank_factor": PropertySpec("1", required=False, default=1.0, above=0.0,
                                             description="ISO 6336 C_R (1: solid gear blanks)"),
            },
            values=(("mesh_stiffness", "N/m", "stiffness of the loaded tooth pairs along the transverse line of action"),
                    ("transmission_error", "m", "transverse approach of the flanks at the face centre (> 0: pinion ahead)"),
                    ("mesh_phase", "1", "position in the mesh cycle at the face centre, 0..1"),
                    ("normal_force", "N", "sum of the drive-flank slice forces (> 0) minus the back-flank ones")),
        ),
        FamilySpec(
            "traction_motor",
            "element",
            "traction motor from the stator (`from`) to the rotor (`to`) marker, z along the motor axis: "
            "air-gap torque from a motor characteristic, a torque table or a PI speed controller, torque "
            "ripple orders, a rotating radial force, EM torsional stiffness and damping; machine pmsm_dq: a dq "
            "PMSM model under decoupled PI current control whose air-gap torque follows the demand",
            "f1 = p n / (1 - s): Fischer, Elektrische Maschinen (Hanser), Asynchronmaschine; Boldea & Nasar, "
            "The Induction Machine Handbook (2002), ch. 1; seed 000, 5.1 (motor orders); seed 004 (EM "
            "stiffness); dq PMSM: Krause, Wasynczuk & Sudhoff, Analysis of Electric Machinery and Drive Systems, "
            "PM AC machines; current control: Schröder, Elektrische Antriebe - Regelung von Antriebssystemen; "
            "Harnefors & Nee, IEEE Trans. Ind. Appl. 34(1) 1998; modelkit/mbs/elements/traction_motor.py",
            {
                "machine": PropertySpec(kind="choice", required=False, default="asynchronous",
                                        choices=("asynchronous", "pmsm", "pmsm_dq"),
                                        description="asynchronous or pmsm: the air-gap torque is the demand; "
                                                    "pmsm_dq: a dq PMSM under PI current control produces it"),
                "pole_pairs": PropertySpec("1", min=1.0, integer=True, description="pole pairs p (a whole number)"),
                "sense": PropertySpec("1", required=False, default=1.0,
                                      description="1 or -1: the motor axis is +z or -z of the stator marker (torque, "
                                                  "speed and angles count about it; a drive unit turned by 180 deg "
                                                  "drives about -z)"),
                "rated_slip": PropertySpec("1", required=False, default=None, min=0.0, below=1.0,
                                           description="asynchronous: slip at max_torque, below 1; the slip is "
                                                       "proportional to the torque (linear part of the Kloss "
                                                       "curve), f1 = p n / (1 - s)"),
                "control": PropertySpec(kind="choice", required=False, default="max_torque",
                                        choices=("max_torque", "prescribed", "speed"),
                                        description="torque demand: the characteristic, a torque over time, or a "
                                                    "PI speed controller limited by the characteristic"),
                "max_torque": PropertySpec("N*m", required=False, default=None, above=0.0,
                                           description="T_max of the characteristic min(T_max, P_max / omega)"),
                "max_power": PropertySpec("W", required=False, default=None, above=0.0,
                                          description="P_max of the characteristic (default: no power limit)"),
                "torque_curve": PropertySpec(("rad/s", "N*m"), kind="table", required=False,
                                             description="torque limit over |speed|, replaces max_torque and "
                                                         "max_power as the characteristic (held beyond its ends)"),
                "torque": PropertySpec("N*m", required=False, default=0.0,
                                       description="control prescribed: constant torque"),
                "torque_table": PropertySpec(("s", "N*m"), kind="table", required=False,
                                             description="control prescribed: torque over time, replaces torque"),
                "target_speed": PropertySpec(("s", "rad/s"), kind="table", required=False,
                                             description="control speed: rotor speed over time (relative to the stator)"),
                "speed_gain_p": PropertySpec("N*m*s/rad", required=False, default=0.0, min=0.0,
                                             description="control speed: proportional gain K_p"),
                "speed_gain_i": PropertySpec("N*m/rad", required=False, default=0.0, min=0.0,
                                             description="control speed: integral gain K_i (anti-windup by clamping)"),
                "ramp_time": PropertySpec("s", required=False, default=0.0, min=0.0,
                                          description="the demand rises as (1 - cos(pi t / ramp_time)) / 2"),
                "torque_orders": PropertySpec(("1", "1", "rad"), kind="table", required=False, min_rows=1,
                                              description="rows (order k, amplitude a_k relative to the mean torque, "
                                                          "phase): ripple T_m sum a_k cos(k phi + phi_k)"),
                "order_basis": PropertySpec(kind="choice", required=False, default="mechanical",
                                            choices=("mechanical", "electrical"),
                                            description="phi of torque_orders: the rotor angle (lines at k n) or "
                                                        "the electrical angle (lines at k f1)"),
                "radial_force_orders": PropertySpec(("1", "N/(N*m)", "rad"), kind="table", required=False, min_rows=1,
                                                    description="rows (order k, amplitude b_k in N per N m of mean "
                                                                "torque, phase): a force rotating at k times the rotor "
                                                                "angle in the stator x-y plane (spatial order 1)"),
                "em_stiffness": PropertySpec("N*m/rad", required=False, default=0.0, min=0.0,
                                             description="EM torsional stiffness on the deviation of the rotor angle "
                                                         "from a reference that follows it (no resistance to "
                                                         "constant speed)"),
                "em_damping": PropertySpec("N*m*s/rad", required=False, default=0.0, min=0.0,
                                           description="EM torsional damping on the deviation of the speed from "
                                                       "its lagged value"),
                "em_corner_frequency": PropertySpec("Hz", required=False, default=1.0, above=0.0,
                                                    description="corner frequency of the reference angle and speed; "
                                                                "below it the EM coupling acts as an added inertia "
                                                                "k / (2 pi f_c)^2 + c / (2 pi f_c)"),
                "resistance": PropertySpec("ohm", required=False, default=None, min=0.0,
                                           description="pmsm_dq: stator phase resistance R"),
                "inductance_d": PropertySpec("H", required=False, default=None, above=0.0,
                                             description="pmsm_dq: d-axis inductance L_d"),
                "inductance_q": PropertySpec("H", required=False, default=None, above=0.0,
                                             description="pmsm_dq: q-axis inductance L_q"),
                "pm_flux_linkage": PropertySpec("Wb", required=False, default=None, above=0.0,
                                                description="pmsm_dq: magnet flux linkage psi_pm (amplitude-invariant "
                                                            "dq, T = 3/2 p psi_pm i_q at i_d = 0)"),
                "current_bandwidth": PropertySpec("Hz", required=False, default=None, above=0.0,
                                                  description="pmsm_dq: closed-loop bandwidth f_bw of the current "
                                                              "controllers, K_p = 2 pi f_bw L, K_i = 2 pi f_bw R"),
                "voltage_limit": PropertySpec("V", required=False, default=None, above=0.0,
                                              description="pmsm_dq: limit of the dq voltage amplitude "
                                                          "sqrt(u_d^2 + u_q^2) (e.g. u_dc / sqrt 3; default none), "
                                                          "anti-windup by clamping"),
            },
            # rotor angle, electrical angle, speed-error integral, lagged speed, reference angle,
            # then (pmsm_dq, else zero) i_d, i_q and the current-error integrals of the d and q controllers
            internal_states=9,
            values=(("airgap_torque", "N*m", "air-gap torque on the rotor about the motor axis (mean, ripple, EM)"),
                    ("speed", "rad/s", "rotor speed relative to the stator"),
                    ("electrical_frequency", "Hz", "electrical fundamental f1"),
                    ("slip", "1", "slip s (0 for pmsm and pmsm_dq)")),
        ),
        FamilySpec(
            "wedge_coupling",
            "element",
            "rubber wedge coupling between two flanges: one linear spring-damper per wedge on a radius, in the "
            "wedge's radial, tangential and axial axes; shafts may spin",
            "seed 000, 5.2 (spatially resolved linear force elements for each rubber wedge); "
            "modelkit/mbs/elements/wedge_coupling.py",
            {
                "wedges": PropertySpec("1", min=3.0, integer=True,
                                       description="number of wedges n, at the angles 2 pi k / n from the flange "
                                                   "markers' x axes"),
                "radius": PropertySpec("m", above=0.0, description="radius r of the wedge centres"),
                "stiffness": PropertySpec(("N/m",) * 3, size=3, min=0.0,
                                          description="of one wedge: radial, tangential, axial (torsion n k_t r^2, "
                                                      "radial n (k_r + k_t) / 2, axial n k_a, tilt n k_a r^2 / 2)"),
                "damping": PropertySpec(("N*s/m",) * 3, size=3, required=False, default=(0.0,) * 3, min=0.0,
                                        description="of one wedge: radial, tangential, axial"),
            },
            values=(("twist", "rad", "lead of the `from` flange over the `to` flange about the shaft axis"),
                    ("shaft_torque", "N*m", "torque on the `to` flange about the shaft axis")),
        ),
        FamilySpec(
            "torsional_coupling",
            "element",
            "torsionally flexible coupling between two flanges: torque over twist from a table (e.g. progressive "
            "rubber), torsional damping, linear radial/axial/tilt stiffness and damping; shafts may spin",
            "seed 000, 5.2 (rubber coupling); swing-twist decomposition of the relative rotation; "
            "modelkit/mbs/elements/torsional_coupling.py",
            {
                "torque_curve": PropertySpec(("rad", "N*m"), kind="table",
                                             description="torque on the `to` flange over the twist (lead of `from` "
                                                         "over `to`), never falling, extrapolated linearly"),
                "torsional_damping": PropertySpec("N*m*s/rad", required=False, default=0.0, min=0.0),
                "stiffness": PropertySpec(("N/m", "N/m", "N*m/rad"), size=3, required=False, default=(0.0,) * 3,
                                          min=0.0, description="radial, axial, tilt"),
                "damping": PropertySpec(("N*s/m", "N*s/m", "N*m*s/rad"), size=3, required=False, default=(0.0,) * 3,
                                        min=0.0, description="radial, axial, tilt"),
            },
            values=(("twist", "rad", "lead of the `from` flange over the `to` flange about the shaft axis"),
                    ("shaft_torque", "N*m", "torque on the `to` flange about the shaft axis (curve and damping)"),
                    ("tilt", "rad", "angle between the flange axes"),
                    ("radial_offset", "m", "offset of the `to` flange centre from the `from` axis")),
        ),
        FamilySpec(
            "viscous_coupling",
            "element",
            "viscous coupling between two flanges: torque over slip speed from a table, linear near zero slip; "
            "optional radial/axial/tilt stiffness and damping",
            "seed 003 (viscous coupling M = M(delta Omega)); modelkit/mbs/elements/viscous_coupling.py",
            {
                "torque_curve": PropertySpec(("rad/s", "N*m"), kind="table",
                                             description="torque on the `to` flange over the slip (omega_from - "
                                                         "omega_to) >= 0, never falling; odd in the slip"),
                "linear_slip": PropertySpec("rad/s", required=False, default=None, above=0.0,
                                            description="below this slip the torque is linear through zero "
                                                        "(default: the curve's first positive slip)"),
                "stiffness": PropertySpec(("N/m", "N/m", "N*m/rad"), size=3, required=False, default=(0.0,) * 3,
                                          min=0.0, description="radial, axial, tilt"),
                "damping": PropertySpec(("N*s/m", "N*s/m", "N*m*s/rad"), size=3, required=False, default=(0.0,) * 3,
                                        min=0.0, description="radial, axial, tilt"),
            },
            values=(("slip", "rad/s", "speed of the `from` flange less the `to` flange's, about the shaft axis"),
                    ("shaft_torque", "N*m", "torque on the `to` flange about the shaft axis")),
        ),
        FamilySpec(
            "imbalance",
            "element",
            "residual rotor imbalance: the force U omega^2 of a mass offset turning with the rotor marker (`to`, "
            "x axis = imbalance angle) plus -U omega' tangential; `from` is the stator (speed reference)",
            "ISO 1940-1:2003 (ISO 21940-11), eq. 2-3: U_per = 1000 G m / omega_max (g mm, G in mm/s); "
            "modelkit/mbs/elements/imbalance.py",
            {
                "imbalance": PropertySpec("kg*m", required=False, default=None, min=0.0,
                                          description="residual imbalance U (g*mm allowed); replaces the grade"),
                "balance_grade": PropertySpec("m/s", required=False, default=None, min=0.0,
                                              description="ISO 1940-1 balance grade G (e.g. 6.3 mm/s for G 6.3)"),
                "rotor_mass": PropertySpec("kg", required=False, default=None, above=0.0),
                "max_speed": PropertySpec("rad/s", required=False, default=None, above=0.0,
                                          description="maximum service speed (rpm allowed)"),
                "speed": PropertySpec(kind="choice", required=False, default="relative",
                                      choices=("relative", "absolute"),
                                      description="rotor speed about its axis relative to the `from` marker, or "
                                                  "absolute"),
            },
            values=(("imbalance", "kg*m", "residual imbalance U"),
                    ("force_magnitude", "N", "magnitude of the imbalance force"),
                    ("speed", "rad/s", "rotor speed about its axis"),
                    ("angular_acceleration", "rad/s^2", "rate of the rotor speed")),
        ),
        FamilySpec(
            "wheel_rail",
            "element",
            "wheel-rail rolling contact from the rail marker (`from`, z = contact normal up, x along the track) "
            "to the wheel marker (`to`, at the wheel centre, z along the axle): Hertz normal force, Kalker "
            "linear creep forces saturated after Polach, vertical track irregularity",
            "Johnson, Contact Mechanics (1985) ch. 4 (Hertz); Kalker (1990) table E.3 (C11, C22); Polach, Veh. Syst. "
            "Dyn. 33 suppl. (1999) 728 and Wear 258 (2005) 992; modelkit/mbs/elements/wheel_rail.py",
            {
                "rolling_radius": PropertySpec("m", above=0.0, description="wheel rolling radius r0"),
                "wheel_profile_radius": PropertySpec("m", required=False, default=None,
                                                     description="transverse radius of the tread at the contact "
                                                                 "(> 0 convex, < 0 hollow); default: straight tread"),
                "rail_profile_radius": PropertySpec("m", required=False, default=0.3, above=0.0,
                                                    description="transverse radius of the rail head (60E1 / UIC 60 "
                                                                "crown: 300 mm)"),
                "wheel_youngs_modulus": PropertySpec("Pa", required=False, default=210e9, above=0.0),
                "wheel_poisson_ratio": PropertySpec("1", required=False, default=0.3, min=0.0, below=0.5,
                                                    description="[0, 0.5): Kalker's table"),
                "rail_youngs_modulus": PropertySpec("Pa", required=False, default=210e9, above=0.0),
                "rail_poisson_ratio": PropertySpec("1", required=False, default=0.3, min=0.0, below=0.5,
                                                   description="[0, 0.5): Kalker's table"),
                "friction": PropertySpec("1", required=False, default=0.35, above=0.0,
                                         description="friction coefficient mu_0 (dry rail 0.3-0.4)"),
                "friction_limit_ratio": PropertySpec("1", required=False, default=1.0, above=0.0, max=1.0,
                                                     description="Polach's A = mu_inf / mu_0 (<= 1): mu = mu_0 "
                                                                 "((1 - A) exp(-B w) + A) over the slip speed w; 1: "
                                                                 "constant"),
                "friction_decay": PropertySpec("s/m", required=False, default=0.0, min=0.0,
                                               description="Polach's B, the decay of mu with the slip speed"),
                "adhesion_reduction": PropertySpec("1", required=False, default=1.0, above=0.0, max=1.0,
                                                   description="Polach's k_A (<= 1), reduces the initial slope"),
                "slip_reduction": PropertySpec("1", required=False, default=1.0, above=0.0,
                                               description="Polach's k_S (<= k_A), reduces the slope in the slip area"),
                "min_speed": PropertySpec("m/s", required=False, default=0.1, above=0.0,
                                          description="the rolling speed in the creepages is at least this "
                                                      "(regularised standstill: a viscous creep law below it)"),
                "damping_ratio": PropertySpec("1", required=False, default=0.05, min=0.0,
                                              description="normal damping c = 2 zeta sqrt(k m) with the contact "
                                                          "stiffness k = 1.5 C_H sqrt(delta) and the reduced mass "
                                                          "of the marker bodies"),
                "damping": PropertySpec("N*s/m", required=False, default=None, min=0.0,
                                        description="constant normal damping in contact, replaces damping_ratio"),
                "irregularity": PropertySpec(("m", "m"), kind="table", required=False,
                                             description="vertical rail irregularity (up) over the position along "
                                                         "the rail marker's x axis"),
                "contact_filter": PropertySpec(kind="choice", required=False, default="none", choices=("none", "hertz"),
                                               description="hertz: the irregularity averaged over the contact "
                                                           "length 2a, weighted by the Hertz line load 1 - u^2/a^2"),
            },
            order=(PropertyOrder("slip_reduction", "adhesion_reduction", strict=False,
                                 reason="Polach's k_S <= k_A"),),
            values=(("normal_force", "N", "normal contact force on the wheel"),
                    ("creep_force", "N", "longitudinal creep force on the wheel along the rail marker's x axis"),
                    ("creepage", "1", "longitudinal creepage: slip velocity along x over the rolling speed"),
                    ("semi_axis", "m", "semi-axis a of the contact ellipse along the track")),
        ),
        FamilySpec(
            "running_resistance",
            "element",
            "running resistance of a train on its lumped mass (`to`) along the x axis of a ground marker "
            "(`from`): Davis's A + B v + C v^2 and the grade resistance",
            "Davis, General Electric Review 29 (1926) 685; Rochard & Schmid, Proc. IMechE F 214 (2000) 185; "
            "modelkit/mbs/elements/running_resistance.py",
            {
                "davis_a": PropertySpec("N", min=0.0, description="speed-independent resistance A"),
                "davis_b": PropertySpec("N*s/m", required=False, default=0.0, min=0.0, description="B of B v"),
                "davis_c": PropertySpec("N*s^2/m^2", required=False, default=0.0, min=0.0,
                                        description="C of C v^2 (aerodynamic)"),
                "smoothing_speed": PropertySpec("m/s", required=False, default=0.01, above=0.0,
                                                description="sgn(v) regularised as tanh(v / smoothing_speed)"),
                "gradient": PropertySpec("permille", required=False, default=0.0,
                                         description="track gradient, > 0 uphill towards +x"),
                "mass": PropertySpec("kg", required=False, default=None, above=0.0,
                                     description="train mass of the grade resistance (default: the `to` body's)"),
            },
            values=(("resistance", "N", "total resistance, > 0 against motion towards +x"),
                    ("speed", "m/s", "speed of the `to` marker along x")),
        ),
        FamilySpec(
            "force",
            "excitation",
            "force at a marker: offset + amplitude * waveform (constant, harmonic, sweep) or a table over time",
            "seed 003, eq. 3 (sweep T0 + T1 sin(2 pi f_st t + pi s_f t^2))",
            _waveform_properties("N"),
        ),
        FamilySpec(
            "torque",
            "excitation",
            "torque at a marker: offset + amplitude * waveform (constant, harmonic, sweep) or a table over time",
            "seed 003, eq. 3 (sweep T0 + T1 sin(2 pi f_st t + pi s_f t^2))",
            _waveform_properties("N*m"),
        ),
        FamilySpec(
            "prescribed_rotation",
            "excitation",
            "drives the body of the marker: rotation about an axis through the marker at a speed over time",
            "kinematic drive of a rig or a motor at a given speed (seed 000, section 4: measured speed profile)",
            {
                "axis": PropertySpec("1", size=3, description="axis in the global frame"),
                "speed": PropertySpec("rad/s", required=False, default=0.0, description="constant speed (rpm allowed)"),
                "ramp_time": PropertySpec("s", required=False, default=0.0, min=0.0,
                                          description="the speed rises linearly from 0 to `speed` in this time"),
                "profile": PropertySpec(("s", "rad/s"), kind="table", required=False,
                                        description="speed over time, replaces speed and ramp_time"),
            },
        ),
        FamilySpec(
            "prescribed_translation",
            "excitation",
            "drives the body of the marker: displacement along a direction over time (a shaker or rig)",
            "kinematic excitation of a test rig",
            {
                "direction": PropertySpec("1", size=3, description="direction in the global frame"),
                "waveform": PropertySpec(kind="choice", required=False, default="harmonic", choices=("harmonic", "table")),
                "amplitude": PropertySpec("m", required=False, default=0.0),
                "frequency": PropertySpec("Hz", required=False, default=0.0, min=0.0),
                "table": PropertySpec(("s", "m"), kind="table", required=False, description="displacement over time"),
            },
        ),
    ]
}
