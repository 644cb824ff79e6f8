"""FE-matrix import (Matrix Market, Nastran DMIG), the hex mesher and the flex spec builder.

Numbers from outside the code: the hex27 cantilever of shared/data (Exudyn 1.13.6 on the same
matrices: clamped bending 33.514, 208.539, 577.474 Hz, torsion 742.746 Hz), Timoshenko and
Euler-Bernoulli beam theory for the same prism (33.379 / 33.421 Hz), rho V for the mass of a
prism, EA/L for a bar, the quarter-wave torsion frequency sqrt(G / rho) / (4 L) of a clamped
shaft, the definitions of the mm-t-s units, and the closed form of Rayleigh damping.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
import scipy.io
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from conftest import HEX27, needs_hex27
from modelkit.flex.beam import Material, Segment, ShaftSpec, build_shaft
from modelkit.flex.fe_import import (
    fe_mass_properties,
    read_dmig,
    read_matrix_market,
    read_nodes_csv,
    write_matrix_market,
)
from modelkit.flex.hex_mesh import Box, HexMeshSpec, build_hex_mesh, hex8_matrices
from modelkit.flex.model import FEModel
from modelkit.flex.spec import build_flexible_body, rayleigh_coefficients
from modelkit.kit.errors import KitError

STEEL = Material(210e9, 0.3, 7850.0)




def clamped_frequencies(fe: FEModel, fixed_nodes: np.ndarray, k: int = 6) -> np.ndarray:
    """Lowest natural frequencies (Hz) of the FE model with all DOF of `fixed_nodes` (row indices) held."""
    d = fe.dofs_per_node
    fixed = (d * np.asarray(fixed_nodes)[:, None] + np.arange(d)).ravel()
    free = np.setdiff1d(np.arange(fe.n_dofs), fixed)
    kk = fe.stiffness[free][:, free].tocsc()
    mm = fe.mass[free][:, free].tocsc()
    lam = sla.eigsh(kk, k=k, M=mm, sigma=0.0, which="LM", return_eigenvectors=False)
    return np.sort(np.sqrt(lam)) / (2 * math.pi)


def prism(nx: int, ny: int, nz: int, element: str = "hex8i") -> FEModel:
    """The 1 m x 0.04 m x 0.04 m steel prism of the hex27 cantilever, nx x ny x nz bricks."""
    spec = HexMeshSpec([Box((0.0, -0.02, -0.02), (1.0, 0.02, 0.02))], STEEL, element_size=1.0 / nx,
                       element=element, lines=((), tuple(np.linspace(-0.02, 0.02, ny + 1)), tuple(np.linspace(-0.02, 0.02, nz + 1))))
    return build_hex_mesh(spec).fe


# ----------------------------------------------------------------------------- Matrix Market


@needs_hex27
def test_hex27_cantilever_reads_with_its_mass_and_clamped_modes() -> None:
    fe = read_matrix_market(HEX27 / "mass.mtx.gz", HEX27 / "stiffness.mtx.gz", HEX27 / "nodes.csv")
    assert (fe.node_ids.size, fe.dofs_per_node, fe.n_dofs) == (1025, 3, 3075)
    assert fe.node_ids[0] == 0 and fe.node_ids[-1] == 1024  # x, y, z table: ids are the row numbers
    m, c, j = fe_mass_properties(fe)
    rho, length, a = 7850.0, 1.0, 0.04
    assert m == pytest.approx(rho * length * a * a, rel=1e-12)
    np.testing.assert_allclose(c, [0.5, 0.0, 0.0], atol=1e-12)
    assert j[0, 0] == pytest.approx(m * (a * a + a * a) / 12, rel=1e-9)
    assert j[1, 1] == pytest.approx(m * (length**2 + a * a) / 12, rel=1e-9)
    root = np.array([int(v) for v in (HEX27 / "root_nodes.txt").read_text().split()])
    f = clamped_frequencies(fe, root, k=7)
    # Exudyn on these matrices (12 fixed-interface modes = the exact clamped modes)
    np.testing.assert_allclose(f, [33.514, 33.514, 208.539, 208.539, 577.474, 577.474, 742.746], rtol=2e-5)


@needs_hex27
def test_hex27_cantilever_in_mm_t_s_reads_as_the_si_file(tmp_path: Path) -> None:
    # Nastran's mm-t-s: 1 N/m = 1e-3 N/mm, 1 kg = 1e-3 t, 1 m = 1e3 mm
    k_si = sp.csr_matrix(scipy.io.mmread(HEX27 / "stiffness.mtx.gz"))
    m_si = sp.csr_matrix(scipy.io.mmread(HEX27 / "mass.mtx.gz"))
    xyz = np.loadtxt(HEX27 / "nodes.csv", delimiter=",", skiprows=1)
    m_path, k_path, n_path = tmp_path / "m.mtx", tmp_path / "k.mtx", tmp_path / "nodes.csv"
    scipy.io.mmwrite(str(m_path), sp.tril(m_si * 1e-3), symmetry="symmetric", precision=17)
    scipy.io.mmwrite(str(k_path), sp.tril(k_si * 1e-3), symmetry="symmetric", precision=17)
    n_path.write_text("x,y,z\n" + "".join(f"{x!r},{y!r},{z!r}\n" for x, y, z in (xyz * 1e3).tolist()))
    fe = read_matrix_market(m_path, k_path, n_path, length_unit="mm", mass_unit="t")
    m, c, j = fe_mass_properties(fe)
    rho, length, a = 7850.0, 1.0, 0.04  # README of the data: m = rho L a^2 = 12.56 kg
    assert m == pytest.approx(rho * length * a * a, rel=1e-12)
    np.testing.assert_allclose(c, [0.5, 0.0, 0.0], atol=1e-12)
    assert j[1, 1] == pytest.approx(m * (length**2 + a * a) / 12, rel=1e-9)
    root = np.array([int(v) for v in (HEX27 / "root_nodes.txt").read_text().split()])
    # Exudyn 1.13.6 on the SI matrices: first bending 33.514 Hz (twice)
    np.testing.assert_allclose(clamped_frequencies(fe, root, k=2), [33.514, 33.514], rtol=2e-5)
    np.testing.assert_allclose(fe.node_xyz, xyz, rtol=1e-15, atol=1e-18)
    for back, si in ((fe.mass, m_si), (fe.stiffness, k_si)):
        scale = abs(si).max()
        assert abs(back - si).max() <= 1e-14 * scale


def test_dmig_six_dof_shaft_in_mm_t_s_scales_rotations_by_length_squared(tmp_path: Path) -> None:
    # a solid steel shaft, 0.5 m long, d = 40 mm, 6 DOF per node (ux, uy, uz, rx, ry, rz)
    length, d = 0.5, 0.04
    fe = build_shaft(ShaftSpec([Segment(length, d, n_elements=40)], STEEL)).fe
    # mm-t-s: energies in N mm = 1e3 J, displacements in mm = 1e3 m, rotations in rad as in SI,
    # so an entry coupling DOF i and j reads 1e3 c_i c_j times its SI value, c = 1e-3 on
    # translations and 1 on rotations (1 N/m = 1e-3 N/mm, 1 N m/rad = 1e3 N mm/rad,
    # 1 kg = 1e-3 t, 1 kg m^2 = 1e3 t mm^2, 1 N/rad and 1 kg m unchanged)
    c = sp.diags(np.tile([1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0], fe.node_ids.size))
    punch, nodes = tmp_path / "shaft.pch", tmp_path / "grids.csv"
    _write_dmig(punch, {"MAAX": 1e3 * c @ fe.mass @ c, "KAAX": 1e3 * c @ fe.stiffness @ c}, fe.node_ids, 6, "free")
    rows = zip(fe.node_ids.tolist(), (fe.node_xyz * 1e3).tolist())
    nodes.write_text("".join(f"{i} {x!r} {y!r} {z!r}\n" for i, (x, y, z) in rows))
    back = read_dmig(punch, nodes, length_unit="mm", mass_unit="t")
    assert back.dofs_per_node == 6
    m, _, j = fe_mass_properties(back)
    # solid circle: m = rho pi d^2 / 4 L; polar inertia m d^2 / 8 (from the rotational rx entries alone)
    assert m == pytest.approx(7850.0 * math.pi * d * d / 4 * length, rel=1e-12)
    assert j[0, 0] == pytest.approx(m * d * d / 8, rel=1e-12)
    # torsion of the shaft clamped at x = 0: f = sqrt(G / rho) / (4 L) = 1603.8 Hz (quarter wave;
    # 40 linear torsion elements are 6e-5 high); the fifth mode, after bending 1 and 2 in both
    # planes (115 and 708 Hz)
    f = clamped_frequencies(back, np.array([0]), k=5)
    assert f[4] == pytest.approx(math.sqrt(STEEL.G / STEEL.rho) / (4 * length), rel=2e-4)
    for a, b in ((back.mass, fe.mass), (back.stiffness, fe.stiffness)):
        scale = abs(b).max()
        assert abs(a - b).max() <= 1e-14 * scale


def test_matrix_market_round_trip_is_identical(tmp_path: Path) -> None:
    fe = prism(6, 1, 1)
    fe.node_ids = fe.node_ids + 500  # ids that are not row numbers
    for suffix in (".mtx", ".mtx.gz"):
        m, k, n = tmp_path / f"m{suffix}", tmp_path / f"k{suffix}", tmp_path / "nodes.csv"
        write_matrix_market(fe, m, k, n)
        back = read_matrix_market(m, k, n)
        assert back.dofs_per_node == fe.dofs_per_node
        np.testing.assert_array_equal(back.node_ids, fe.node_ids)
        np.testing.assert_array_equal(back.node_xyz, fe.node_xyz)
        for a, b in ((back.mass, fe.mass), (back.stiffness, fe.stiffness)):
            assert (a != b).nnz == 0 and a.shape == b.shape


def test_nodes_csv_header_and_columns(tmp_path: Path) -> None:
    path = tmp_path / "n.csv"
    path.write_text("# exported\nx, z, y, node\n1, 3, 2, 7\n4, 6, 5, 9\n")
    ids, xyz = read_nodes_csv(path)
    assert ids.tolist() == [7, 9]
    np.testing.assert_array_equal(xyz, [[1, 2, 3], [4, 5, 6]])
    path.write_text("7 1 2 3\n9 4 5 6\n")
    ids, xyz = read_nodes_csv(path, length_unit="mm")
    assert ids.tolist() == [7, 9] and xyz[1, 2] == pytest.approx(0.006)


def _write_mm(tmp_path: Path, m: sp.spmatrix, k: sp.spmatrix, ids, xyz) -> tuple[Path, Path, Path]:
    paths = tmp_path / "m.mtx", tmp_path / "k.mtx", tmp_path / "n.csv"
    scipy.io.mmwrite(str(paths[0]), sp.coo_matrix(m))
    scipy.io.mmwrite(str(paths[1]), sp.coo_matrix(k))
    paths[2].write_text("".join(f"{i},{x},{y},{z}\n" for i, (x, y, z) in zip(ids, xyz)))
    return paths


def _spring_model() -> tuple[np.ndarray, np.ndarray, list[int], list[list[float]]]:
    """Two nodes, 3 DOF each, joined by springs on every axis; 1 kg at each node."""
    k1 = np.array([[1.0, -1.0], [-1.0, 1.0]])
    k = np.kron(k1, np.eye(3)) * 1e6
    m = np.eye(6)
    return m, k, [1, 2], [[0, 0, 0], [1, 0, 0]]


@pytest.mark.parametrize(
    "case, message",
    [
        ("asymmetric", "k.mtx:"),
        ("size", "the mass matrix is 6 x 6 but the stiffness matrix is 3 x 3"),
        ("nodes", "neither 3 nor 6 DOF for each of the 4 nodes"),
        ("mass", "the total mass of the model is"),
        ("dead", "has neither mass nor stiffness"),
    ],
)
def test_matrix_market_checks_name_the_file(tmp_path: Path, case: str, message: str) -> None:
    m, k, ids, xyz = _spring_model()
    if case == "asymmetric":
        k[0, 3] *= 1.001
    elif case == "size":
        k = k[:3, :3]
    elif case == "nodes":
        ids, xyz = [1, 2, 3, 4], xyz * 2
    elif case == "mass":
        m = -m
    elif case == "dead":
        m[5, 5] = 0.0
        k[5, :] = k[:, 5] = 0.0
    paths = _write_mm(tmp_path, m, k, ids, xyz)
    with pytest.raises(KitError) as info:
        read_matrix_market(*paths)
    text = str(info.value)
    assert message in text
    if case == "asymmetric":
        # the reported line holds that entry: row 1, column 4 (1-based)
        line = int(text.split("k.mtx:")[1].split(":")[0])
        assert paths[1].read_text().splitlines()[line - 1].split()[:2] == ["1", "4"]
        assert "entry (1, 4)" in text


# ----------------------------------------------------------------------------- DMIG


def _field8(v) -> str:
    return f"{v:<8}"[:8] if not isinstance(v, float) else f"{v:8.2E}"[:8]


def _write_dmig(path: Path, matrices: dict[str, sp.spmatrix], ids: np.ndarray, d: int, form: str) -> None:
    """Write symmetric matrices as DMIG (IFO 6, upper triangle by columns) in one of three formats."""
    lines = ["$ written by tests/test_fe_import.py", "BEGIN BULK"]
    for name, matrix in matrices.items():
        upper = sp.triu(sp.csc_matrix(matrix)).tocsc()
        upper.sort_indices()
        n = upper.shape[0]
        if form == "free":
            lines.append(f"DMIG,{name},0,6,2,0,,,{n}")
        else:
            lines.append(f"{'DMIG':<8}{name:<8}{'0':>8}{'6':>8}{'2':>8}{'0':>8}{'':8}{'':8}{n:>8}")
        for col in range(n):
            rows = upper.indices[upper.indptr[col]:upper.indptr[col + 1]]
            vals = upper.data[upper.indptr[col]:upper.indptr[col + 1]]
            if rows.size == 0:
                continue
            gj, cj = int(ids[col // d]), col % d + 1
            entries = [(int(ids[r // d]), r % d + 1, float(v)) for r, v in zip(rows, vals)]
            if form == "large":
                lines.append(f"{'DMIG*':<8}{name:<16}{gj:>16}{cj:>16}{'':16}")
                for g, c, v in entries:
                    lines.append(f"{'*':<8}{g:>16}{c:>16}{v:>16.9E}{'':16}".replace("E", "D"))
            elif form == "small":
                # 8-column fields: values in Nastran's short exponent form where it fits ("1.5-3")
                def short(v: float) -> str:
                    text = f"{v:.2E}"
                    mant, exp = text.split("E")
                    return f"{mant}{int(exp):+d}"[:8]

                first = entries[0]
                lines.append(f"{'DMIG':<8}{name:<8}{gj:>8}{cj:>8}{'':8}{first[0]:>8}{first[1]:>8}{short(first[2]):>8}{'':8}+")
                rest = entries[1:]
                for i in range(0, len(rest), 2):
                    chunk = rest[i:i + 2]
                    text = "".join(f"{g:>8}{c:>8}{short(v):>8}{'':8}" for g, c, v in chunk)
                    lines.append(f"{'+':<8}{text}")
            else:
                head = f"DMIG,{name},{gj},{cj},,{entries[0][0]},{entries[0][1]},{entries[0][2]!r}"
                lines.append(head)
                for g, c, v in entries[1:]:
                    lines.append(f",{g},{c},{v!r}")
    lines.append("ENDDATA")
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("form", ["small", "large", "free"])
def test_dmig_reads_symmetric_storage_in_every_field_format(tmp_path: Path, form: str) -> None:
    fe = prism(3, 1, 1)
    ids = fe.node_ids * 10 + 3  # grid ids unlike row numbers
    nodes = tmp_path / "grids.csv"
    nodes.write_text("id,x,y,z\n" + "".join(f"{i},{x!r},{y!r},{z!r}\n" for i, (x, y, z) in zip(ids.tolist(), fe.node_xyz.tolist())))
    punch = tmp_path / "model.pch"
    _write_dmig(punch, {"MAAX": fe.mass, "KAAX": fe.stiffness}, ids, 3, form)
    back = read_dmig(punch, nodes)
    assert back.dofs_per_node == 3
    np.testing.assert_array_equal(back.node_ids, ids)
    rtol = 5e-3 if form == "small" else 1e-9  # small field holds three digits
    for a, b in ((back.mass, fe.mass), (back.stiffness, fe.stiffness)):
        scale = abs(b).max()
        assert abs(a - b).max() <= rtol * scale
        assert abs(a - a.T).max() == 0.0
    m, _, _ = fe_mass_properties(back)
    assert m == pytest.approx(7850 * 1.0 * 0.04 * 0.04, rel=rtol)


def test_dmig_hand_written_six_dof_grids_and_shorthand(tmp_path: Path) -> None:
    # two grids with a spring on component 2 and a rotational spring on component 6; IFO 1 (square)
    punch = tmp_path / "tiny.bdf"
    large_header = [
        f"{'DMIG*':<8}{'STIFF':<16}{'0':>16}{'1':>16}{'2':>16}",
        f"{'*':<8}{'0':>16}{'':16}{'':16}{'2':>16}",
    ]
    punch.write_text("\n".join([
        "$ mass and stiffness of two grids",
        "DMIG    MASS           0       1       2       0                       2",
        "DMIG    MASS          11       2              11       2     2.0",
        "DMIG    MASS          12       2              12       2     2.0",
        "DMIG    MASS          11       6              11       6  5.0-3",
        "DMIG    MASS          12       6              12       6 5.0D-03",
        *large_header,
        "DMIG,STIFF,11,2,,11,2,1.0+6",
        ",12,2,-1.0E6",
        "DMIG,STIFF,12,2,,11,2,-1.0E6",
        "+,12,2,1.0E6",
        "DMIG,STIFF,11,6,,11,6,3.0E3",
        "DMIG,STIFF,12,6,,12,6,3.0E3",
    ]) + "\n")
    nodes = tmp_path / "nodes.csv"
    nodes.write_text("11 0 0 0\n12 1 0 0\n13 2 0 0\n")  # grid 13 is not in the matrices: dropped
    with pytest.raises(KitError, match="has neither mass nor stiffness"):  # components 1, 3, 4, 5 are empty
        read_dmig(punch, nodes, "MASS", "STIFF")
    # the same with every component present
    text = punch.read_text()
    extra_m = "".join(f"DMIG,MASS,{g},{c},,{g},{c},1.0\n" for g in (11, 12) for c in (1, 3, 4, 5))
    extra_k = "".join(f"DMIG,STIFF,{g},{c},,{g},{c},1.0\n" for g in (11, 12) for c in (1, 3, 4, 5))
    punch.write_text(text + extra_m + extra_k)
    fe = read_dmig(punch, nodes, "MASS", "STIFF")
    assert fe.dofs_per_node == 6 and fe.node_ids.tolist() == [11, 12]
    k, m = fe.stiffness.toarray(), fe.mass.toarray()
    assert k[1, 1] == k[7, 7] == 1e6 and k[1, 7] == k[7, 1] == -1e6
    assert m[5, 5] == pytest.approx(5e-3) and m[11, 11] == pytest.approx(5e-3)
    assert k[5, 5] == 3e3


def test_dmig_mistakes_name_the_line(tmp_path: Path) -> None:
    punch = tmp_path / "bad.pch"
    base = ("DMIG,KAAX,0,1,2,0,,,2\nDMIG,MAAX,0,6,2,0,,,2\n"
            "DMIG,MAAX,1,1,,1,1,1.0\nDMIG,MAAX,2,1,,2,1,1.0\n")
    nodes = tmp_path / "n.csv"
    nodes.write_text("1,0,0,0\n2,1,0,0\n")
    punch.write_text(base + "DMIG,KAAX,1,1,,1,1,1.0\n,2,1,-1.0\nDMIG,KAAX,2,1,,1,1,-1.1\n,2,1,1.0\n")
    with pytest.raises(KitError) as info:
        read_dmig(punch, nodes)
    assert "bad.pch:" in str(info.value) and "is not symmetric" in str(info.value)
    punch.write_text(base + "DMIG,KAAX,1,1,,1,1,1.0\n,9,1,-1.0\n")
    with pytest.raises(KitError) as info:
        read_dmig(punch, nodes)
    assert "bad.pch:5: grid 9 is not in the node table n.csv" in str(info.value)
    punch.write_text(base)
    with pytest.raises(KitError, match="no DMIG matrix 'KAAY' for the stiffness"):
        read_dmig(punch, nodes, stiffness_matrix="KAAY")


# ----------------------------------------------------------------------------- hex mesher


def test_hex8_element_has_six_rigid_modes_and_exact_bar_stiffness() -> None:
    for element in ("hex8", "hex8i"):
        k, m = hex8_matrices((0.3, 0.1, 0.05), STEEL, element)
        lam = np.linalg.eigvalsh(k)
        assert np.sum(np.abs(lam) < 1e-8 * lam.max()) == 6
        assert m.sum() / 3 == pytest.approx(7850 * 0.3 * 0.1 * 0.05, rel=1e-12)
    # a bar of 5 bricks, one end held axially (and laterally free): EA/L under uniaxial stress
    spec = HexMeshSpec([Box((0, 0, 0), (1.0, 0.1, 0.1))], STEEL, element_size=0.2)
    fe = build_hex_mesh(spec).fe
    x = fe.node_xyz
    end = np.nonzero(np.isclose(x[:, 0], 1.0))[0]
    root = np.nonzero(np.isclose(x[:, 0], 0.0))[0]
    fixed = list(3 * root)  # ux = 0 on the root face
    fixed += [3 * root[np.argmin(np.linalg.norm(x[root] - [0, 0, 0], axis=1))] + c for c in (1, 2)]
    r0 = root[np.argmin(np.linalg.norm(x[root] - [0, 0.1, 0], axis=1))]
    fixed.append(3 * r0 + 2)
    free = np.setdiff1d(np.arange(fe.n_dofs), fixed)
    f = np.zeros(fe.n_dofs)
    f[3 * end] = 1000.0 / end.size
    u = np.zeros(fe.n_dofs)
    u[free] = sla.spsolve(fe.stiffness[free][:, free].tocsc(), f[free])
    assert np.mean(u[3 * end]) == pytest.approx(1000.0 * 1.0 / (210e9 * 0.01), rel=1e-9)


def test_hex8i_cantilever_bends_like_the_beam_and_plain_hex8_locks() -> None:
    f_i = clamped_frequencies(fe := prism(20, 1, 1), np.nonzero(fe.node_xyz[:, 0] == 0)[0], k=2)
    f_plain = clamped_frequencies(fe := prism(20, 1, 1, "hex8"), np.nonzero(fe.node_xyz[:, 0] == 0)[0], k=2)
    # Timoshenko 33.379 Hz, Euler-Bernoulli 33.421 Hz, hex27 (Exudyn) 33.514 Hz
    assert f_i[0] == pytest.approx(33.4, rel=0.01)
    assert f_plain[0] > 1.3 * 33.4  # shear locking of the trilinear brick, one element thick
    fe = prism(50, 2, 2)
    m, c, _ = fe_mass_properties(fe)
    assert m == pytest.approx(7850 * 0.04 * 0.04, rel=1e-12)
    f = clamped_frequencies(fe, np.nonzero(fe.node_xyz[:, 0] == 0)[0], k=4)
    np.testing.assert_allclose(f, [33.514, 33.514, 208.539, 208.539], rtol=0.005)


def test_hex_mesh_walls_voids_and_pieces() -> None:
    hollow = HexMeshSpec([Box((0, 0, 0), (1.0, 0.2, 0.3), wall=0.02)], STEEL, element_size=0.1)
    mesh = build_hex_mesh(hollow)
    assert mesh.volume == pytest.approx(1.0 * 0.2 * 0.3 - 0.96 * 0.16 * 0.26, rel=1e-12)
    cut = HexMeshSpec([Box((0, 0, 0), (1, 1, 0.1)), Box((0.4, 0.4, 0), (0.6, 0.6, 0.1), void=True)], STEEL, element_size=0.1)
    assert build_hex_mesh(cut).volume == pytest.approx(0.1 - 0.004, rel=1e-12)
    apart = HexMeshSpec([Box((0, 0, 0), (0.1, 0.1, 0.1)), Box((0.5, 0, 0), (0.6, 0.1, 0.1))], STEEL, element_size=0.1)
    with pytest.raises(ValueError, match="falls apart into 2 pieces"):
        build_hex_mesh(apart)


# ----------------------------------------------------------------------------- damping and specs


def test_rayleigh_coefficients_give_the_ratios_at_both_frequencies() -> None:
    alpha, beta = rayleigh_coefficients((0.01, 0.01), (100.0, 1000.0))
    w1, w2 = 2 * math.pi * 100.0, 2 * math.pi * 1000.0
    assert alpha == pytest.approx(2 * 0.01 * w1 * w2 / (w1 + w2), rel=1e-12)
    assert beta == pytest.approx(2 * 0.01 / (w1 + w2), rel=1e-12)
    for w in (w1, w2):
        assert alpha / (2 * w) + beta * w / 2 == pytest.approx(0.01, rel=1e-12)


def _spec(tmp_path: Path, text: str) -> Path:
    kit = tmp_path / "kit"
    (kit / "components" / "_data").mkdir(parents=True, exist_ok=True)
    path = kit / "components" / "_data" / "part.flex.yaml"
    path.write_text(textwrap.dedent(text).lstrip("\n"))
    return path


def test_beam_spec_builds_a_shaft_body_with_its_mass(tmp_path: Path) -> None:
    from modelkit.flex.body_file import read_flexible_body

    path = _spec(tmp_path, """
        kind: flexible_body
        schema: 1
        source:
          beam:
            material: {E: 210 GPa, nu: 0.3, rho: 7850 kg/m^3}
            segments:
              - {length: 400 mm, outer_diameter: 80 mm, inner_diameter: 40 mm, elements: 8}
              - {length: 200 mm, outer_diameter: 60 mm, elements: 4}
            point_masses: [{x: 300 mm, mass: 20 kg, ix: 0.2 kg*m^2, iy: 0.1 kg*m^2, iz: 0.1 kg*m^2, name: gear}]
            named_nodes: {bearing_a: 50 mm, bearing_b: 550 mm}
        interfaces:
          - node: bearing_a
          - node: bearing_b
          - node: gear
        modes: {cutoff: 3 kHz}
        damping: {modal: 0.02}
        output: shaft.h5
        """)
    body, report = build_flexible_body(path)
    rho = 7850.0
    mass = rho * math.pi / 4 * (0.4 * (0.08**2 - 0.04**2) + 0.2 * 0.06**2) + 20.0
    assert report.fe_mass == pytest.approx(mass, rel=1e-12)
    assert body.mass == pytest.approx(mass, rel=1e-9)
    assert report.rigid_body_modes == 6 and report.ok
    assert np.all(body.modal_damping == 0.02)
    back = read_flexible_body(path.parent / "shaft.h5")
    assert back.n_modes == body.n_modes and back.provenance["source_kind"] == "beam"
    np.testing.assert_allclose(back.node_xyz[:, 0], [0.05, 0.55, 0.3])


@needs_hex27
def test_matrix_market_spec_reproduces_exudyns_clamped_cantilever(tmp_path: Path) -> None:
    from modelkit.flex.craig_bampton import clamped_frequencies as body_clamped

    kit = tmp_path / "kit"
    data = kit / "components" / "_data" / "hex27"
    data.mkdir(parents=True)
    for name in ("mass.mtx.gz", "stiffness.mtx.gz", "nodes.csv"):
        (data / name).write_bytes((HEX27 / name).read_bytes())
    root = [int(v) for v in (HEX27 / "root_nodes.txt").read_text().split()]
    tip = [int(v) for v in (HEX27 / "tip_nodes.txt").read_text().split()]
    items = "\n".join(f"  - node: {n}" for n in root)
    path = _spec(tmp_path, textwrap.dedent(f"""
        kind: flexible_body
        schema: 1
        source:
          matrix_market: {{mass: hex27/mass.mtx.gz, stiffness: hex27/stiffness.mtx.gz, nodes: hex27/nodes.csv}}
        interfaces:
        {{items}}
        output_nodes: [{tip[12]}]
        modes: {{count: 12}}
        damping:
          rayleigh: {{ratios: [0.01, 0.01], frequencies: [100 Hz, 1000 Hz]}}
        output: cantilever.h5
        """).replace("{items}\n", items + "\n"))
    body, report = build_flexible_body(path)
    assert report.mass == pytest.approx(12.56, rel=1e-12)
    assert report.fixed_interface_modes == 12
    f = body_clamped(body, root, dofs=(0, 1, 2))[:10]
    expected = [33.514, 33.514, 208.539, 208.539, 577.474, 577.474, 742.746, 1114.187, 1114.187, 1295.721]
    np.testing.assert_allclose(f, expected, rtol=2e-5)
    assert body.rayleigh == pytest.approx(rayleigh_coefficients((0.01, 0.01), (100.0, 1000.0)))


def test_hex_mesh_spec_with_rbe3_patches(tmp_path: Path) -> None:
    path = _spec(tmp_path, """
        kind: flexible_body
        schema: 1
        source:
          hex_mesh:
            material: {E: 210 GPa, nu: 0.3, rho: 7850 kg/m^3}
            element_size: 100 mm
            first_node_id: 1001
            boxes: [{min: [0, 0, 0], max: [1 m, 200 mm, 300 mm], wall: 20 mm}]
        interfaces:
          - rbe3: {id: 1, position: [0, 0.1, 0.15], within: {centre: [0, 0.1, 0.15], axis: [1, 0, 0], radius: 0.3, width: 30 mm}}
          - rbe3: {id: 2, position: [1, 0.1, 0.15], within: {centre: [1, 0.1, 0.15], radius: 250 mm}}
        modes: {cutoff: 2 kHz}
        output: box.h5
        """)
    body, report = build_flexible_body(path)
    assert body.node_ids.tolist() == [1, 2]
    np.testing.assert_allclose(body.node_xyz, [[0, 0.1, 0.15], [1, 0.1, 0.15]])
    assert report.fe_mass == pytest.approx(7850 * (0.06 - 0.96 * 0.16 * 0.26), rel=1e-9)
    assert report.ok, report.checks
    assert body.rayleigh == (0.0, 0.0) and body.modal_damping is None
