"""Frequency-dependent complex stiffness (seed 001, eq. 1-2; modelkit/linear/complex_stiffness.py).

- eq. 1: k* = k' (1 + i eta) from the tables, interpolated linearly (hand values);
- eq. 2: the connecting spring k12 and the grounded springs k11 - k12, k22 - k12 add up to the
  two-port matrix; an asymmetric chain against its four-pole parameters (Molloy 1957), reciprocity
  (the chain built from the other port), springs in series and k11 = k22 = k12 for a massless element;
- a two-port from a mass-spring chain against closed forms: one internal mass (condensation by
  hand: d = k0 + k1 - w^2 m, k11 = k0 - k0^2 / d, k22 = k1 - k1^2 / d, k12 = k0 k1 / d) and, for
  many masses, the wave-bearing rod, the solution of the wave equation EA u'' + rho A w^2 u = 0
  between the ports (wave effects in isolators, Snowdon, Vibration and Shock in Damped Mechanical
  Systems (1968), ch. 4): k11 = EA kappa cot(kappa L), k12 = EA kappa / sin(kappa L),
  kappa = w sqrt(rho / E);
- an elastomer bushing's tables replace its Maxwell branches (element states) exactly;
- the mapping into the coordinates of a LinearSystem against the time-domain bushing kernel
  linearised by central differences (tests/linear_helpers.py) with the tabulated values put in
  as its stiffness and damping, for rotated markers off the centres of mass of two free bodies, and
  in the mid frame of markers turned against each other;
- the motion of a marker off an FE node of an elastic body against the kernel's node kinematics.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from dynamics_helpers import body, bushing, diag, marker, rot_x, system
from linear_helpers import stiffness_damping_mass
from modelkit.linear.complex_stiffness import (TwoPortStiffness, chain_two_port, complex_stiffness,
                                               spectrum_elements, spectrum_values)
from modelkit.mbs.assembly import assemble


def test_complex_stiffness_from_tables_eq_1() -> None:
    storage = np.array([[10.0, 1e6, 2e6, 3e6, 1e3, 2e3, 3e3], [110.0, 2e6, 2e6, 5e6, 1e3, 2e3, 5e3]])
    loss = np.array([[10.0] + [0.1] * 6, [110.0] + [0.3] * 6])
    k = complex_stiffness(spectrum_values(storage, 60.0), spectrum_values(loss, 60.0))
    # halfway: k' = 1.5e6, eta = 0.2 -> 1.5e6 + 0.3e6 i (x); 4e6 (1 + 0.2 i) (z)
    assert k[0] == pytest.approx(1.5e6 + 0.3e6j, rel=1e-12)
    assert k[2] == pytest.approx(4e6 + 0.8e6j, rel=1e-12)
    # held constant outside the table
    assert spectrum_values(storage, 1000.0)[2] == pytest.approx(5e6)


def test_two_port_springs_eq_2_and_reciprocity() -> None:
    k = TwoPortStiffness(np.array([3.0e6 + 1e5j]), np.array([2.5e6 + 2e5j]), np.array([1.0e6 + 5e4j]))
    connecting, grounded_1, grounded_2 = k.springs()
    total = (connecting[0] * np.array([[1, -1], [-1, 1]]) + np.diag([grounded_1[0], 0]) + np.diag([0, grounded_2[0]]))
    np.testing.assert_allclose(total, k.matrix(), rtol=1e-14)
    # an asymmetric two-mass chain against its four-pole parameters (Molloy, J. Acoust. Soc. Am. 29
    # (1957) 842; Snowdon (1968), ch. 4): (x, P) on the right = T (x, P) on the left with the spring
    # [[1, 1/k], [0, 1]] and the mass [[1, 0], [-w^2 m, 1]] (P the tension); F1 = -P_0, F2 = P_N give
    # k11 = A / B, k22 = D / B, k12 = 1 / B
    springs, masses, w = np.array([4e6, 1e6 * (1 + 0.1j), 7e6]), np.array([2.0, 5.0]), 2 * math.pi * 150
    four_pole = np.array([[1, 1 / springs[0]], [0, 1]])
    for m, kj in zip(masses, springs[1:]):
        four_pole = np.array([[1, 1 / kj], [0, 1]]) @ np.array([[1, 0], [-w ** 2 * m, 1]]) @ four_pole
    (a, b), (_, d) = four_pole
    chain = chain_two_port(springs, masses, w)
    assert chain.point_1 == pytest.approx(a / b, rel=1e-12)
    assert chain.point_2 == pytest.approx(d / b, rel=1e-12)
    assert chain.transfer == pytest.approx(1 / b, rel=1e-12)
    assert abs(chain.point_1 - chain.point_2) > 0.1 * abs(chain.point_1)
    # reciprocity: the chain built from port 2 has the point stiffnesses swapped and the same transfer
    turned = chain_two_port(springs[::-1], masses[::-1], w)
    assert (turned.point_1, turned.point_2) == pytest.approx((chain.point_2, chain.point_1), rel=1e-12)
    assert turned.transfer == pytest.approx(chain.transfer, rel=1e-12)
    # a massless inner node: two springs in series, k0 k1 / (k0 + k1) at every port and across
    series = chain_two_port(np.array([4e6, 1e6 * (1 + 0.1j)]), np.array([0.0]), w)
    in_series = 4e6 * 1e6 * (1 + 0.1j) / (4e6 + 1e6 * (1 + 0.1j))
    assert (series.point_1, series.point_2, series.transfer) == pytest.approx((in_series,) * 3, rel=1e-12)
    # a single spring is a massless two-port, k11 = k22 = k12
    spring = chain_two_port(np.array([3e6 + 3e5j]), np.array([]), 100.0)
    assert spring.point_1 == spring.point_2 == spring.transfer == 3e6 + 3e5j


@pytest.mark.parametrize("f", [50.0, 250.0, 700.0])
def test_one_mass_chain_against_its_condensation(f: float) -> None:
    k0, k1, m, w = 4e6 * (1 + 0.05j), 9e6 * (1 + 0.05j), 3.0, 2 * math.pi * f
    d = k0 + k1 - w ** 2 * m
    chain = chain_two_port(np.array([k0, k1]), np.array([m]), w)
    assert chain.point_1 == pytest.approx(k0 - k0 ** 2 / d, rel=1e-12)
    assert chain.point_2 == pytest.approx(k1 - k1 ** 2 / d, rel=1e-12)
    assert chain.transfer == pytest.approx(k0 * k1 / d, rel=1e-12)


@pytest.mark.parametrize("kappa_l", [0.5, 2.0, 2.8])
def test_lumped_chain_tends_to_the_wave_bearing_rod(kappa_l: float) -> None:
    # rubber rod: E* = 5 MPa (1 + 0.1 i), rho 1100 kg/m^3, A = 0.01 m^2, L = 0.05 m
    e_modulus, rho, area, length, n = 5e6 * (1 + 0.1j), 1100.0, 0.01, 0.05, 400
    c_real = math.sqrt(5e6 / rho)
    w = kappa_l * c_real / length
    kappa = w * np.sqrt(rho / e_modulus)
    ea = e_modulus * area
    rod_point, rod_transfer = ea * kappa / np.tan(kappa * length), ea * kappa / np.sin(kappa * length)
    h = length / n  # n springs EA / h, n - 1 inner masses rho A h, half masses at the ports left out
    chain = chain_two_port(np.full(n, ea / h), np.full(n - 1, rho * area * h), w)
    point_ports = chain.point_1 - w ** 2 * rho * area * h / 2  # the rod's end slices carry half a mass each
    assert abs(point_ports - rod_point) / abs(rod_point) < 1e-3
    assert abs(chain.transfer - rod_transfer) / abs(rod_transfer) < 1e-3


def _bushing_system(k, c, axes_from=rot_x(0.4), axes_to=rot_x(0.4), frame="from"):
    rubber = bushing("rubber", "a.m", "b.m", k, c)
    return system(
        [body("a", 10.0, position=(0.0, 0.0, 0.0), inertia=diag(0.5, 0.7, 0.9)),
         body("b", 6.0, position=(0.3, 0.1, 0.5), inertia=diag(0.3, 0.2, 0.4))],
        [marker("a.m", "a", (0.1, 0.2, 0.25), axes_from), marker("b.m", "b", (-0.2, 0.1, -0.25), axes_to),
         marker("g", "ground", (0.0, -0.3, 0.0))],
        [dataclasses.replace(rubber, properties={**rubber.properties, "frame": frame}),
         bushing("hold", "g", "a.m", (1e5,) * 3 + (1e3,) * 3)])


def _turn(axis, angle: float) -> np.ndarray:
    """Rodrigues' formula: the rotation by `angle` about the unit `axis`, I + sin a [n]x + (1 - cos a) [n]x^2."""
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cross = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


def test_spectrum_change_in_linear_coordinates_matches_the_kernel() -> None:
    k_ref = (1e6, 2e6, 3e6, 4e3, 5e3, 6e3)
    d_ref = (100.0, 200.0, 300.0, 1.0, 2.0, 3.0)
    f = 80.0
    w = 2 * math.pi * f
    storage = np.array([[10.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3], [150.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3]])
    loss = np.array([[10.0, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3], [150.0, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3]])
    sys = _bushing_system(k_ref, d_ref)
    rubber = sys.elements[0]
    props = {**rubber.properties, "stiffness_spectrum": tuple(map(tuple, storage)),
             "loss_factor_spectrum": tuple(map(tuple, loss))}
    sys = system(sys.bodies, sys.markers, (type(rubber)(rubber.path, rubber.family, rubber.marker_from,
                                                        rubber.marker_to, props, 0), sys.elements[1]))
    a = assemble(sys)
    coordinates = tuple(f"{p}.{d}" for p in a.body_paths for d in ("x", "y", "z", "rx", "ry", "rz"))
    (change,) = spectrum_elements(a, coordinates)
    k, c, _ = stiffness_damping_mass(a)
    mapped = k + 1j * w * c + change.dynamic_stiffness_change(w)
    # the kernel with the table's values as its own stiffness and damping: k', d = eta k' / w
    k_table = storage[0, 1:]
    k2, c2, _ = stiffness_damping_mass(assemble(_bushing_system(k_table, loss[0, 1:] * k_table / w)))
    expected = k2 + 1j * w * c2
    scale = np.max(np.abs(expected))
    assert np.max(np.abs(mapped - expected)) < 1e-6 * scale
    # and the change is not trivially zero
    assert np.max(np.abs(change.dynamic_stiffness_change(w))) > 0.1 * scale


def test_spectrum_change_of_turned_markers_in_the_mid_frame() -> None:
    # frame: mid is the rotation halfway between the marker frames, A_1 exp(log(A_1^T A_2) / 2)
    # (modelkit/mbs/elements/bushing.py; Exudyn's ObjectConnectorRigidBodySpringDamper): the `to`
    # marker turned by 0.9 rad about n against the `from` marker puts the element axes at A_1 R(n, 0.45).
    # The change is then the kernel's with both markers on those axes (no relative rotation): the
    # table values as stiffness and damping minus the reference values
    k_ref, d_ref = (1e6, 2e6, 3e6, 4e3, 5e3, 6e3), (100.0, 200.0, 300.0, 1.0, 2.0, 3.0)
    w = 2 * math.pi * 80.0
    storage = ((10.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3), (150.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3))
    loss = ((10.0, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3),)
    axes_from, n = np.array(rot_x(0.4)), (0.3, -0.5, 0.8)
    sys = _bushing_system(k_ref, d_ref, axes_from, axes_from @ _turn(n, 0.9), "mid")
    rubber = sys.elements[0]
    props = {**rubber.properties, "stiffness_spectrum": storage, "loss_factor_spectrum": loss}
    sys = system(sys.bodies, sys.markers, (dataclasses.replace(rubber, properties=props), sys.elements[1]))
    a = assemble(sys)
    coordinates = tuple(f"{p}.{d}" for p in a.body_paths for d in ("x", "y", "z", "rx", "ry", "rz"))
    (change,) = spectrum_elements(a, coordinates)
    mid = axes_from @ _turn(n, 0.45)
    np.testing.assert_allclose(change.frame, mid, atol=1e-12)
    k_table = np.array(storage[0][1:])
    k1, c1, _ = stiffness_damping_mass(assemble(_bushing_system(k_ref, d_ref, mid, mid)))
    d_table = np.array(loss[0][1:]) * k_table / w
    k2, c2, _ = stiffness_damping_mass(assemble(_bushing_system(k_table, d_table, mid, mid)))
    expected = k2 + 1j * w * c2 - (k1 + 1j * w * c1)
    scale = np.max(np.abs(expected))
    assert np.max(np.abs(change.dynamic_stiffness_change(w) - expected)) < 1e-6 * scale


BUSHING = "components/spring/bushing/implementation.yaml"
SPECTRUM = """              stiffness: [=k, =k, =k, =k_rot, =k_rot, =k_rot]
              stiffness_spectrum:
                - [10 Hz, 1 kN/mm, 1 kN/mm, 2 kN/mm, 500, 500, 500]
                - [{f2}, 2 kN/mm, 2 kN/mm, 4 kN/mm, 500, 500, 500]
              loss_factor_spectrum: [[10 Hz, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]]
"""


def _kit_with_spectrum(tmp_path, f2: str):
    from conftest import BASE_KIT, Cli, write_kit

    files = dict(BASE_KIT)
    files[BUSHING] = files[BUSHING].replace("              stiffness: [=k, =k, =k, =k_rot, =k_rot, =k_rot]\n",
                                            SPECTRUM.format(f2=f2))
    kit = write_kit(tmp_path / "kit", files)
    return kit, Cli(kit)


def test_spectrum_tables_resolve_in_si(tmp_path) -> None:
    from modelkit.kit.index import open_kit
    from modelkit.kit.resolve import resolve_scenario, scenario_entry

    kit, _ = _kit_with_spectrum(tmp_path, "1 kHz")
    kit_obj = open_kit(kit)[0]
    system = resolve_scenario(kit_obj, scenario_entry(kit_obj, "sc"))
    bush = next(e for e in system.elements if e.family == "bushing")
    assert bush.properties["stiffness_spectrum"][1][:4] == pytest.approx((1000.0, 2e6, 2e6, 4e6))
    assert bush.properties["loss_factor_spectrum"] == ((10.0, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1),)


def test_non_increasing_spectrum_names_file_and_line(tmp_path) -> None:
    kit, cli = _kit_with_spectrum(tmp_path, "5 Hz")
    result = cli("resolve", "scenarios/sc.yaml")
    assert result.exit_code == 2
    line = next(n for n, text in enumerate((kit / BUSHING).read_text().splitlines(), 1) if "stiffness_spectrum" in text)
    assert result.stderr.strip().startswith(f"error: {BUSHING}:{line}: ")
    assert "must increase strictly" in result.stderr


def test_node_marker_motion_matches_the_linearised_marker_output() -> None:
    # an FE node of the elastic bogie frame (Craig-Bampton body, components/_data/bogie_frame.h5)
    # with a marker d off the node (a damper eye on an arm): the analytic motion R (Phi_t - [d]x Phi_r)
    # against central differences of the marker position through the force kernel's kinematics
    # (modelkit/mbs/flexible.py node_states; modelkit/linear/linearize.py, marker displacement
    # outputs), at the undeformed drawing position; the same point as `offset` from the node's marker
    from pathlib import Path

    from modelkit.kit.index import open_kit
    from modelkit.kit.resolve import resolve_scenario, scenario_entry
    from modelkit.linear.complex_stiffness import marker_motion
    from modelkit.linear.linearize import linearize
    from modelkit.linear.operating_point import OperatingPoint
    from modelkit.mbs.system import AnalysisOutput

    kit = open_kit(Path(__file__).resolve().parents[1])[0]
    system = resolve_scenario(kit, scenario_entry(kit, "frame_shaker"), ["bogie_frame=elastic"])
    node_marker, arm = "bogie_frame.yaw_damper_left", np.array([0.12, -0.08, 0.15])
    on_node = next(m for m in system.markers if m.path == node_marker)
    eye = dataclasses.replace(on_node, path="bogie_frame.damper_eye", position=tuple(np.add(on_node.position, arm)))
    a = assemble(dataclasses.replace(system, markers=system.markers + (eye,)))
    point = OperatingPoint(0.0, a.pos0.copy(), a.quat0.copy(), a.q0, a.u0.copy(), a.z0.copy())
    outputs = [AnalysisOutput(f"{m}.{i}", "displacement", tuple(np.eye(3)[i]), "global", m)
               for m in (node_marker, eye.path) for i in range(3)]
    linear = linearize(a, point, (), outputs)
    modal = [c.split(".")[-1].startswith("q") for c in linear.coordinates]
    assert sum(modal) > 10  # modal coordinates
    on_node_fd, eye_fd = linear.output_position[:3], linear.output_position[3:]
    # the arm matters: the node's rotation shapes move the eye by as much as the node itself
    assert np.max(np.abs((eye_fd - on_node_fd)[:, modal])) > 0.3 * np.max(np.abs(eye_fd[:, modal]))
    frame_axes = np.array(next(b for b in system.bodies if b.path == on_node.body).rotation)
    for mine in (marker_motion(a, eye.path, linear.coordinates, point.quat)[0][:3],
                 marker_motion(a, node_marker, linear.coordinates, point.quat, offset=frame_axes @ arm)[0][:3]):
        np.testing.assert_allclose(mine, eye_fd, atol=1e-6 * np.max(np.abs(eye_fd)))


def test_elastomer_bushing_table_replaces_its_maxwell_branches() -> None:
    # a 5 kg body on an elastomer bushing to the ground (generalised Maxwell model with element
    # states, linearised by modelkit/linear/linearize.py): with the tables the dynamic stiffness
    # along z is -w^2 m + k'(f) (1 + i eta(f)) exactly, the branches' own k*(w) taken out
    from modelkit.linear.linearize import linearize
    from modelkit.linear.operating_point import static_point
    from dynamics_helpers import element

    f, w = 120.0, 2 * math.pi * 120.0
    storage = ((10.0, 1e6, 1e6, 3e6, 1e3, 1e3, 1e3), (1000.0, 1e6, 1e6, 5e6, 1e3, 1e3, 1e3))
    loss = ((10.0,) + (0.2,) * 6,)
    rubber = element("rubber", "elastomer_bushing", "g", "b.m", stiffness=(1e6, 1e6, 2e6, 1e3, 1e3, 1e3),
                     relaxation_strength=(0.5, 0.3, 0.0), relaxation_time=(1e-3, 1e-2, 1e-1),
                     stiffness_spectrum=storage, loss_factor_spectrum=loss)
    sys = system([body("b", 5.0, inertia=diag(0.1, 0.1, 0.1))], [marker("b.m", "b"), marker("g", "ground")], [rubber])
    a = assemble(sys)
    point = static_point(a)
    linear = linearize(a, point)
    assert linear.m == 18  # the Maxwell branches are element states
    with_tables = dataclasses.replace(linear, frequency_dependent=spectrum_elements(a, linear.coordinates))
    z = linear.coordinates.index("b.z")
    k_table = 3e6 + 2e6 * (f - 10.0) / 990.0
    assert with_tables.dynamic_stiffness(w)[z, z] == pytest.approx(-w ** 2 * 5.0 + k_table * (1 + 0.2j), rel=1e-6)
    # without the tables: the Maxwell closed form (modelkit/mbs/elements/elastomer_bushing.py)
    maxwell = 2e6 * (1 + 0.5 * 1j * w * 1e-3 / (1 + 1j * w * 1e-3) + 0.3 * 1j * w * 1e-2 / (1 + 1j * w * 1e-2))
    assert linear.dynamic_stiffness(w)[z, z] == pytest.approx(-w ** 2 * 5.0 + maxwell, rel=1e-6)


def test_element_force_output_with_tables_matches_the_kernel() -> None:
    # the force on the bushing's `to` marker as an output (modelkit/linear/linearize.py: central
    # differences of the kernel's element loads): the kernel with the reference values plus the
    # tables' output change equals the kernel with the table values as its stiffness and damping
    from modelkit.linear.complex_stiffness import spectrum_outputs
    from modelkit.linear.linearize import linearize
    from modelkit.linear.operating_point import OperatingPoint

    def initial(a):  # the unloaded drawing position is the equilibrium
        return OperatingPoint(0.0, a.pos0.copy(), a.quat0.copy(), a.q0, a.u0.copy(), a.z0.copy())
    from modelkit.mbs.system import AnalysisOutput

    k_ref, d_ref = (1e6, 2e6, 3e6, 4e3, 5e3, 6e3), (100.0, 200.0, 300.0, 1.0, 2.0, 3.0)
    w = 2 * math.pi * 80.0
    storage = ((10.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3), (150.0, 2e6, 3e6, 1e6, 8e3, 4e3, 9e3))
    loss = ((10.0, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3),)
    outputs = [AnalysisOutput("f", "force", (0.3, -0.5, 0.8), "global", element="rubber"),
               AnalysisOutput("t", "torque", (0.0, 1.0, 0.0), "marker", element="rubber")]
    sys = _bushing_system(k_ref, d_ref)
    rubber = sys.elements[0]
    props = {**rubber.properties, "stiffness_spectrum": storage, "loss_factor_spectrum": loss}
    sys = system(sys.bodies, sys.markers, (dataclasses.replace(rubber, properties=props), sys.elements[1]))
    a = assemble(sys)
    linear = linearize(a, initial(a), (), outputs)
    changes = spectrum_elements(a, linear.coordinates)
    extra = spectrum_outputs(a, changes, outputs)
    mine = np.array([linear.output_position[i] + 1j * w * linear.output_velocity[i] + o.output_change(w)
                     for i, o in enumerate(extra)])
    k_table = np.array(storage[0][1:])
    b = assemble(_bushing_system(k_table, np.array(loss[0][1:]) * k_table / w))
    reference = linearize(b, initial(b), (), outputs)
    expected = reference.output_position + 1j * w * reference.output_velocity
    assert np.max(np.abs(mine - expected)) < 1e-5 * np.max(np.abs(expected))
    assert np.max(np.abs(extra[0].output_change(w))) > 0.1 * np.max(np.abs(expected[0]))
