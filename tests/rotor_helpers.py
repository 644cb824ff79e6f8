"""Builders and a numerical linearisation for the rotordynamics check (tests/test_rotor.py).

The rotor is the shaft, disks and (made isotropic) bearings of ROSS's `rs.rotor_example()`
(ROSS 2.3.0): a solid steel shaft of 1.5 m, d = 50 mm, in 6 Timoshenko elements of 0.25 m, two
steel disks (width 70 mm, bore 50 mm, outer diameter 280 mm) at x = 0.5 m and 1.0 m, and two
bearings at the ends with k = 1e6 N/m in both radial directions and no damping. In modelkit the
shaft axis is x; the shaft is one flexible body (floating frame of reference, Craig-Bampton with
the two bearing nodes and the two disk nodes as interfaces), the disks are point masses of the FE
model and the bearings are `bushing` elements from ground markers to markers on the bearing
nodes.

Linearisation about the steadily spinning state
------------------------------------------------
The nominal motion is the undeformed shaft spinning at Omega about the global x axis: frame
rotation R0(t) = exp(Omega t e_x~), origin at rest, q = 0. The state is written in the frame
R0(t) that rotates with the nominal spin:
    x = [rho (3), theta (3), q (n), nu (3), dw (3), q' (n)]
with frame origin r = R0 rho, frame rotation R = R0 exp(theta~) (theta in the body frame), origin
velocity v = R0 nu, body-frame angular velocity w = Omega e_x + dw, and the modal coordinates and
velocities of the flexible body as they are (they live in the body frame). Because the rotor and
the bearings are axisymmetric, the equations in these coordinates do not depend on time, so one
Jacobian at t = 0 (R0 = I) describes the motion for all time. Its rates are
    rho'   = nu - Omega x rho
    theta' = dw - Omega x theta          (first order: w = Omega - theta x Omega + theta')
    q'     = q'
    nu'    = v' - Omega x nu             (v' global, from consistent_accelerations)
    dw'    = w'                          (body frame, from consistent_accelerations)
    q''    = q''
and A = d(rates)/dx by central differences. An eigenvalue i lambda (lambda > 0) of A is a whirl
in the rotating frame; its sense there (from the y, z translations of the stored nodes,
forward = from +y towards +z, the sense of the spin) gives the signed inertial frequency
s = sense * lambda + Omega: |s| is the natural frequency (rad/s) and its sign the whirl direction
(forward > 0, backward < 0), as ROSS reports them. Axial and torsional modes (no lateral motion)
and the free spin (lambda = 0) are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from modelkit.flex.beam import Material, PointMass, Segment, Shaft, ShaftSpec, build_shaft
from modelkit.flex.craig_bampton import craig_bampton, node_motion
from modelkit.flex.model import FlexibleBody
from modelkit.mbs.assembly import Assembly, assemble
from modelkit.mbs.rotations import quat_rotate_increment
from modelkit.mbs.system import Body, Element, FlexibleRef, Marker, SolverSettings, System
from modelkit.solve.time_integration import consistent_accelerations

I3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))

# ROSS's steel (ross.materials.steel): E = 211 GPa, G_s = 81.2 GPa, rho = 7810 kg/m^3, so that
# nu = E / (2 G) - 1 = 0.29926108...; Cowper's shear coefficient of a solid circle in both codes.
E_STEEL, G_STEEL, RHO_STEEL = 211e9, 81.2e9, 7810.0
STEEL = Material(E=E_STEEL, nu=E_STEEL / (2.0 * G_STEEL) - 1.0, rho=RHO_STEEL)
LENGTH, DIAMETER, N_ELEMENTS = 1.5, 0.05, 6
# ROSS DiskElement.from_geometry(n, material=steel, width=0.07, i_d=0.05, o_d=0.28), as printed by
# ROSS 2.3.0: m (kg), Id (diametral, kg m^2), Ip (polar, kg m^2)
DISK_MASS, DISK_ID, DISK_IP = 32.58972765304033, 0.17808928257067666, 0.32956362089137037
DISKS = {"disk0": 0.5, "disk1": 1.0}
BEARINGS = {"left": 0.0, "right": LENGTH}
BEARING_K = 1e6  # N/m, radial (y and z)
AXIAL_K = 1e6  # N/m per bearing: holds the axial rigid-body motion (ROSS: kzz = 0, a free axial mode)
CUTOFF_HZ = 1000.0  # fixed-interface modes kept: 6 at 903 Hz; checked frequencies <= 50 Hz


def rotor_shaft(disk0_iy_factor: float = 1.0) -> Shaft:
    """The FE model: 6 elements of 0.25 m (ROSS's mesh), disks as point masses at nodes 3 and 5
    (the first disk's diametral inertia about y scaled by disk0_iy_factor: 1, axisymmetric)."""
    return build_shaft(ShaftSpec(
        [Segment(LENGTH, DIAMETER, 0.0, N_ELEMENTS)], STEEL,
        point_masses=[PointMass(x, DISK_MASS, ix=DISK_IP, iy=DISK_ID * (disk0_iy_factor if name == "disk0" else 1.0),
                                iz=DISK_ID, name=name) for name, x in DISKS.items()],
        named_nodes=dict(BEARINGS),
        description="ROSS rotor_example with isotropic bearings"))


def interface_nodes(shaft: Shaft) -> list[int]:
    return [shaft.node(n) for n in ("left", "disk0", "disk1", "right")]


def rotor_body(shaft: Shaft, cutoff_hz: float = CUTOFF_HZ) -> FlexibleBody:
    """Craig-Bampton body with the bearing and disk nodes as interfaces (mean-axis frame)."""
    return craig_bampton(shaft.fe, interface_nodes(shaft), cutoff_hz=cutoff_hz)


def _bearings(body_path: str, nodes: dict[str, int | None], positions: dict[str, tuple],
              bearing_k_z: float = BEARING_K) -> tuple[list, list]:
    markers, elements = [], []
    for name, x in BEARINGS.items():
        markers.append(Marker(f"ground.{name}", "ground", (x, 0.0, 0.0), I3))
        markers.append(Marker(f"{body_path}.{name}", body_path, positions[name], I3, node=nodes[name]))
        elements.append(Element(f"bearing_{name}", "bushing", f"ground.{name}", f"{body_path}.{name}", {
            "stiffness": (AXIAL_K, BEARING_K, bearing_k_z, 0.0, 0.0, 0.0), "damping": (0.0,) * 6,
            "preload": (0.0,) * 6, "dynamic_factor": 1.0, "frame": "from"}))
    return markers, elements


def _system(body: Body, markers: list, elements: list) -> System:
    return System("rotor", "rotor", "spin", (), (body,), tuple(markers), tuple(elements), (), (), (0.0, 0.0, 0.0),
                  SolverSettings("gen-alpha", 0.1, 1e-4, 1000.0, 1e-6, 1e-9, 1.0, "rest"), ("*",), ("*",), ())


def flexible_rotor(shaft: Shaft, body_data: FlexibleBody, spin: float, bearing_k_z: float = BEARING_K) -> System:
    """The rotor as one FFRF body spinning at `spin` rad/s about x, no gravity; the bearings'
    stiffness along z (N/m) may differ from that along y (ROSS's rotor_example: 0.8e6 N/m)."""
    body = Body("shaft", body_data.mass, I3, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), I3,
                flexible=FlexibleRef("rotor.h5", body_data.n_modes), angular_velocity=(spin, 0.0, 0.0))
    markers, elements = _bearings("shaft", {n: shaft.node(n) for n in BEARINGS},
                                  {n: (x, 0.0, 0.0) for n, x in BEARINGS.items()}, bearing_k_z)
    return _system(body, markers, elements)


def rigid_rotor(mass: float, com_x: float, i_polar: float, i_diametral: float, spin: float) -> System:
    """A rigid body (centre of mass on the axis at com_x, inertia diag(Ip, Id, Id) about it) on
    the same two bearings."""
    inertia = ((i_polar, 0.0, 0.0), (0.0, i_diametral, 0.0), (0.0, 0.0, i_diametral))
    body = Body("rotor", mass, inertia, (com_x, 0.0, 0.0), (0.0, 0.0, 0.0), I3, angular_velocity=(spin, 0.0, 0.0))
    markers, elements = _bearings("rotor", {n: None for n in BEARINGS}, {n: (x, 0.0, 0.0) for n, x in BEARINGS.items()})
    return _system(body, markers, elements)


def linearise(assembly: Assembly, spin: float, step: float = 1e-6) -> np.ndarray:
    """State matrix A (2 (6 + n) square) about the steady spin, in the rotating coordinates of
    the module docstring, by central differences of consistent_accelerations."""
    assert assembly.n_bodies == 1 and assembly.n_states == 0
    n = assembly.n_modal
    ny = 6 + n
    omega = np.array([spin, 0.0, 0.0])
    work = assembly.new_work()
    pos0, quat0, z0 = assembly.pos0[0], assembly.quat0[0], assembly.z0

    def rates(x: np.ndarray) -> np.ndarray:
        rho, theta, q = x[0:3], x[3:6], x[6:ny]
        nu, dw, qd = x[ny:ny + 3], x[ny + 3:ny + 6], x[ny + 6:]
        quat = np.zeros((1, 4))
        quat_rotate_increment(quat0, theta[0], theta[1], theta[2], quat[0])
        u = np.concatenate([nu, omega + dw, qd])
        w = consistent_accelerations(assembly, 0.0, (pos0 + rho)[None].copy(), quat, q.copy(), u, z0.copy(), work)
        return np.concatenate([nu - np.cross(omega, rho), dw - np.cross(omega, theta), qd,
                               w[0:3] - np.cross(omega, nu), w[3:6], w[6:ny]])

    size = 2 * ny
    residual = rates(np.zeros(size))
    assert np.abs(residual).max() < 1e-9, f"the steady spin is not an equilibrium: {np.abs(residual).max():.3g}"
    A = np.empty((size, size))
    for j in range(size):
        e = np.zeros(size)
        e[j] = step
        A[:, j] = (rates(e) - rates(-e)) / (2.0 * step)
    return A


@dataclass(frozen=True)
class Whirl:
    frequency: float  # rad/s, inertial
    direction: str  # "forward" | "backward"
    circularity: float  # |sense| in the rotating frame: 1 for a circular orbit (axisymmetric rotor)


def whirl_modes(A: np.ndarray, spin: float, motion: np.ndarray) -> list[Whirl]:
    """Lateral modes of the state matrix A, ascending in inertial frequency.

    motion: (6 k, 6 + n) translations and small rotations of k points (rows x, y, z, rx, ry, rz
    per point) from the position part [rho, theta, q] of the state."""
    ny = motion.shape[1]
    lam, vectors = np.linalg.eig(A)
    out = []
    scale = max(float(np.abs(lam).max()), 1.0)
    for k in np.nonzero(lam.imag > 1e-9 * scale)[0]:
        d = (motion @ vectors[:ny, k]).reshape(-1, 6)
        lateral = float(np.sum(np.abs(d[:, 1:3]) ** 2))
        other = float(np.sum(np.abs(d[:, 0]) ** 2) + 0.1**2 * np.sum(np.abs(d[:, 3]) ** 2))  # axial, torsion
        if lateral <= other:
            continue
        sense = -2.0 * float(np.sum(np.imag(np.conj(d[:, 1]) * d[:, 2]))) / lateral  # +1: from +y to +z
        signed = math.copysign(lam[k].imag, sense) + spin
        out.append(Whirl(abs(signed), "forward" if signed > 0 else "backward", abs(sense)))
    return sorted(out, key=lambda w: w.frequency)


def flexible_motion(body_data: FlexibleBody) -> np.ndarray:
    """Motion of the stored nodes (bearings, disks) of the flexible body from [rho, theta, q]."""
    return np.vstack([node_motion(body_data, int(i)) for i in body_data.node_ids])


def rigid_motion(com_x: float) -> np.ndarray:
    """Motion of the bearing points of the rigid rotor from [rho, theta] (about the centre of mass)."""
    rows = []
    for x in BEARINGS.values():
        b = np.zeros((6, 6))
        b[:3, :3] = np.eye(3)
        b[:3, 3:] = -np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -(x - com_x)], [0.0, x - com_x, 0.0]])  # -skew(X)
        b[3:, 3:] = np.eye(3)
        rows.append(b)
    return np.vstack(rows)


def rpm(value: float) -> float:
    """rad/s of a speed in rpm."""
    return value * math.pi / 30.0


def flexible_whirl(shaft: Shaft, body_data: FlexibleBody, speed_rpm: float) -> list[Whirl]:
    spin = rpm(speed_rpm)
    assembly = assemble(flexible_rotor(shaft, body_data, spin), load_flexible=lambda s, b: body_data)
    return whirl_modes(linearise(assembly, spin), spin, flexible_motion(body_data))
