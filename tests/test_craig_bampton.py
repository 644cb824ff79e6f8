"""Craig-Bampton reduction with RBE3 and RBE2 interface nodes, and the inertia invariants.

FE model: the solid Hex27 cantilever of /work/shared/data/cantilever_hex27/ (1 m steel prism
0.04 x 0.04 m, 3075 DOF, written by bench/exudyn_ffrf.py; README of that folder). The
references are computed here independently of modelkit.flex: scipy eigsh / splu on the full FE
matrices, the RBE3 relation as the weighted least-squares pseudo-inverse of the patch's
rigid-body matrix, RBE3 supports by exact elimination of six DOF (pivoted QR), RBE2 patches by
an explicit rigid transformation of the full FE matrices, Craig-Bampton subspaces built by
elimination (Rayleigh-Ritz on the full matrices), and the published Exudyn 1.13.6
frequencies of the same FE model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.io
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from conftest import HEX27
from modelkit.flex.craig_bampton import (
    Rbe2,
    Rbe3,
    clamped_frequencies,
    craig_bampton,
    craig_bampton_basis,
    free_modes,
    linear_matrices,
    node_motion,
    reduction_checks,
)
from modelkit.flex.invariants import rigid_mass_matrix, volume_integrals
from modelkit.flex.model import FEModel

L, B, RHO = 1.0, 0.04, 7850.0  # README of HEX27
ROOT_ID, TIP_ID = 9001, 9002  # RBE3 node ids (the FE node ids are 0..1024)


def skew(v):
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@pytest.fixture(scope="module")
def cantilever():
    if HEX27 is None:
        pytest.skip("shared/data/cantilever_hex27 not found")
    M = sp.csr_matrix(scipy.io.mmread(HEX27 / "mass.mtx.gz"))
    K = sp.csr_matrix(scipy.io.mmread(HEX27 / "stiffness.mtx.gz"))
    xyz = np.loadtxt(HEX27 / "nodes.csv", delimiter=",", skiprows=1)
    root = np.loadtxt(HEX27 / "root_nodes.txt", dtype=int)
    tip = np.loadtxt(HEX27 / "tip_nodes.txt", dtype=int)
    fe = FEModel(M, K, np.arange(len(xyz)), xyz, 3, description="hex27 cantilever")
    return fe, root, tip


@pytest.fixture(scope="module")
def free_free_fe(cantilever):
    """First 10 elastic free-free frequencies (Hz) of the full FE model (eigsh, shift below 0)."""
    fe = cantilever[0]
    lam = spla.eigsh(fe.stiffness.tocsc(), k=16, M=fe.mass.tocsc(), sigma=-1e3, which="LM")[0]
    f = np.sqrt(np.abs(np.sort(lam))) / (2 * math.pi)
    assert np.all(f[:6] < 0.01) and f[6] > 100  # six rigid-body modes
    return f[6:]


def rbe3_reference(xyz, nodes, p, ndof, w=None):
    """RBE3 as the weighted least-squares fit of a rigid motion (t, theta) about p to the patch
    translations: G = (Rm^T W Rm)^-1 Rm^T W with Rm_i = [I, -skew(x_i - p)]."""
    w = np.ones(len(nodes)) if w is None else np.asarray(w, float)
    Rm = np.vstack([np.hstack([np.eye(3), -skew(xyz[i] - p)]) for i in nodes])
    W = np.repeat(w, 3)
    Gp = np.linalg.solve(Rm.T @ (W[:, None] * Rm), Rm.T * W)
    G = np.zeros((6, ndof))
    G[:, np.concatenate([3 * i + np.arange(3) for i in nodes])] = Gp
    return G


def eliminate(G):
    """T with G T = 0 (u = T u_ind): six DOF picked by pivoted QR expressed by the others."""
    n = G.shape[1]
    nz = np.nonzero(np.any(G != 0, axis=0))[0]
    piv = la.qr(G[:, nz], pivoting=True, mode="r")[1]
    dep = nz[piv[: G.shape[0]]]
    ind = np.setdiff1d(np.arange(n), dep)
    X = -np.linalg.solve(G[:, dep], G[:, ind])
    r, c = np.nonzero(X)
    rows = np.concatenate([ind, dep[r]])
    cols = np.concatenate([np.arange(ind.size), c])
    vals = np.concatenate([np.ones(ind.size), X[r, c]])
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, ind.size))


def rbe3_clamped_fe(fe, G, k):
    """Frequencies (Hz) of the full FE model with the RBE3 averages G u held at zero."""
    T = eliminate(G)
    lam = spla.eigsh((T.T @ fe.stiffness @ T).tocsc(), k=k, M=(T.T @ fe.mass @ T).tocsc(), sigma=0, which="LM")[0]
    return np.sqrt(np.sort(lam)) / (2 * math.pi)


def ends(root, tip):
    return [Rbe3(ROOT_ID, [0, 0, 0], list(root)), Rbe3(TIP_ID, [L, 0, 0], list(tip))]


def craig_bampton_ritz(fe, G, cutoff_hz, k=16):
    """Free-free elastic frequencies (Hz) of the Rayleigh-Ritz problem of the full K and M on the
    Craig-Bampton subspace of the RBE3 rows G, built here by elimination instead of Lagrange
    multipliers: static modes u = u_p + T w (G u_p = e_j by the minimum-norm u_p, T from
    `eliminate`, w minimising the strain energy) and the fixed-interface modes T phi (eigsh of
    T^T K T, T^T M T) up to cutoff_hz."""
    K, M = fe.stiffness, fe.mass
    T = eliminate(G)
    Kt, Mt = (T.T @ K @ T).tocsc(), (T.T @ M @ T).tocsc()
    up = G.T @ np.linalg.inv(G @ G.T)
    static = up + T @ spla.splu(Kt).solve(-(T.T @ (K @ up)))
    lam, phi = spla.eigsh(Kt, k=k, M=Mt, sigma=0, which="LM")
    f_fixed = np.sqrt(lam) / (2 * math.pi)
    assert f_fixed.max() > cutoff_hz  # every fixed-interface mode below the cut-off is found
    psi = np.hstack([static, T @ phi[:, f_fixed <= cutoff_hz]])
    lam_r = la.eigh(psi.T @ (K @ psi), psi.T @ (M @ psi), eigvals_only=True)
    return np.sqrt(np.abs(lam_r[6:])) / (2 * math.pi)  # six rigid-body modes first


# --------------------------------------------------------------------------- invariants


def test_point_masses_3dof_by_hand():
    # m1 = 2 kg at (1, 0, 0), m2 = 3 kg at (0, 2, 0); mode 1: mass 1 moves +z; mode 2: mass 1
    # moves +y and mass 2 +x. By hand: m = 5, m c = (2, 6, 0),
    # J = 2 (1 I - e_x e_x^T) + 3 (4 I - 4 e_y e_y^T) = diag(12, 2, 14);
    # ct = [(0,0,2), (3,2,0)]; cr_1 = 2 (1,0,0) x (0,0,1) = (0,-2,0),
    # cr_2 = 2 (1,0,0) x (0,1,0) + 3 (0,2,0) x (1,0,0) = (0,0,2) + (0,0,-6) = (0,0,-4);
    # g[a][0,1] = 2 (0,0,1).(e_a x (0,1,0)): a = x -> 2 (e_x x e_y = e_z), a = y, z -> 0;
    # dJ/dq = sum m (2 x.u I - x u^T - u x^T): mode 1: x = e_x, u = e_z: -2 (e_x e_z^T + e_z e_x^T);
    # mode 2 (x.u = 0 at both masses): -2 (e_x e_y^T + e_y e_x^T) - 3 (2 e_y e_x^T + 2 e_x e_y^T);
    # H_ab = sum m sym((e_a x u_k).(e_b x u_l)): mode 1 alone, H_xx[0,0] = 2 |e_x x e_z|^2 = 2,
    # H_zz[0,0] = 0, H_xz[0,0] = 2 (e_x x e_z).(e_z x e_z) = 0, H_xy = 0.
    xyz = np.array([[1.0, 0, 0], [0, 2.0, 0]])
    M = sp.diags([2.0] * 3 + [3.0] * 3)
    Phi = np.zeros((6, 2))
    Phi[2, 0] = 1.0
    Phi[1, 1] = 1.0
    Phi[3, 1] = 1.0
    inv = volume_integrals(M, xyz, 3, Phi)
    assert inv.mass == 5.0
    np.testing.assert_allclose(inv.first_moment, [2, 6, 0], atol=1e-15)
    np.testing.assert_allclose(inv.inertia, np.diag([12.0, 2.0, 14.0]), atol=1e-15)
    np.testing.assert_allclose(inv.ct, [[0, 3], [0, 2], [2, 0]], atol=1e-15)
    np.testing.assert_allclose(inv.cr, [[0, 0], [-2, 0], [0, -4]], atol=1e-15)
    g = np.zeros((3, 2, 2))
    g[0, 0, 1], g[0, 1, 0] = 2.0, -2.0
    np.testing.assert_allclose(inv.g, g, atol=1e-15)
    j1 = np.zeros((2, 3, 3))
    j1[0, 0, 2] = j1[0, 2, 0] = -2.0
    j1[1, 0, 1] = j1[1, 1, 0] = -2.0 - 6.0
    np.testing.assert_allclose(inv.inertia_gradient, j1, atol=1e-15)
    h = inv.spin_softening  # xx, yy, zz, xy, xz, yz
    assert (h[0, 0, 0], h[1, 0, 0], h[2, 0, 0], h[3, 0, 0], h[4, 0, 0]) == (2.0, 2.0, 0.0, 0.0, 0.0)
    np.testing.assert_allclose(h, h.transpose(0, 2, 1), atol=1e-15)


def test_point_mass_6dof_with_rotary_inertia_by_hand():
    # one node at (0, 0, 1) m, mass 2 kg, rotary inertia diag(0.1, 0.2, 0.3) kg m^2.
    # J = 2 (1 I - e_z e_z^T) + diag(0.1, 0.2, 0.3) = diag(2.1, 2.2, 0.3).
    # mode: rotation 1 rad about z (no translation): ct = 0, cr = J_node theta = (0, 0, 0.3);
    # the node inertia turned by theta about z: dJ = e_z~ J - J e_z~ -> dJ[0, 1] = 0.1 - 0.2 = -0.1.
    # mode 2: translation +x by 1: ct = (2,0,0), cr = 2 (0,0,1) x (1,0,0) = (0,2,0),
    # dJ = 2 (2 x.u I - x u^T - u x^T) = -2 (e_z e_x^T + e_x e_z^T).
    xyz = np.array([[0.0, 0.0, 1.0]])
    M = sp.diags([2.0, 2.0, 2.0, 0.1, 0.2, 0.3])
    Phi = np.zeros((6, 2))
    Phi[5, 0] = 1.0
    Phi[0, 1] = 1.0
    inv = volume_integrals(M, xyz, 6, Phi)
    assert inv.mass == 2.0
    np.testing.assert_allclose(inv.first_moment, [0, 0, 2], atol=1e-15)
    np.testing.assert_allclose(inv.inertia, np.diag([2.1, 2.2, 0.3]), atol=1e-15)
    np.testing.assert_allclose(inv.ct, [[0, 2], [0, 0], [0, 0]], atol=1e-15)
    np.testing.assert_allclose(inv.cr, [[0, 0], [0, 2], [0.3, 0]], atol=1e-15)
    j0 = np.zeros((3, 3))
    j0[1, 0] = j0[0, 1] = -0.1
    j1 = np.zeros((3, 3))
    j1[0, 2] = j1[2, 0] = -2.0
    np.testing.assert_allclose(inv.inertia_gradient, [j0, j1], atol=1e-15)
    # g[a][0, 1] = phi_0^T M E_a phi_1: E_z applied to translation (1,0,0) gives (0,1,0), which
    # meets no rotation of mode 0 -> 0; rotation rows of mode 1 are zero -> g = 0.
    np.testing.assert_allclose(inv.g, 0.0, atol=1e-15)
    # the same inertia declared as a rigid disk at the node changes nothing here: a single
    # rotation axis has no gyroscopic partner, and skew(e_a) skew(J e_b) on e_z is zero for
    # every a, b except the tilt terms below
    inv_disk = volume_integrals(M, xyz, 6, Phi, node_inertia=np.diag([0.1, 0.2, 0.3])[None])
    np.testing.assert_allclose(inv_disk.g, 0.0, atol=1e-15)
    np.testing.assert_allclose(inv_disk.inertia_gradient, inv.inertia_gradient, atol=1e-15)


def test_spinning_disk_gyroscopic_and_tilt_terms():
    """A disk (I_p about x, I_d about y and z) on a 6-DOF node at the origin, modes: tilt about y
    and about z (1 rad each). In a frame spinning at Omega about x its tilt obeys (any rotor
    dynamics text, e.g. Genta, Dynamics of Rotating Systems, 2005, eq. 4.13 in co-rotating form)
        I_d theta'' + (2 I_d - I_p) Omega e_x~ theta' + (I_p - I_d) Omega^2 theta = 0,
    so g_x - g_x^T = (2 I_d - I_p) e_x~ on the tilts and the spin term H_xx = -(I_p - I_d) I."""
    i_p, i_d = 0.33, 0.18
    J = np.diag([i_p, i_d, i_d])
    M = sp.diags([5.0, 5.0, 5.0, i_p, i_d, i_d])
    Phi = np.zeros((6, 2))
    Phi[4, 0] = Phi[5, 1] = 1.0
    inv = volume_integrals(M, np.zeros((1, 3)), 6, Phi, node_inertia=J[None])
    gyro = inv.g[0] - inv.g[0].T
    np.testing.assert_allclose(gyro, (2 * i_d - i_p) * np.array([[0.0, -1.0], [1.0, 0.0]]), atol=1e-15)
    np.testing.assert_allclose(inv.spin_softening[0], -(i_p - i_d) * np.eye(2), atol=1e-15)
    # without the disk declaration the mass matrix alone gives the wrong coupling 2 I_d
    plain = volume_integrals(M, np.zeros((1, 3)), 6, Phi)
    np.testing.assert_allclose(plain.g[0] - plain.g[0].T, 2 * i_d * np.array([[0.0, -1.0], [1.0, 0.0]]), atol=1e-15)


# --------------------------------------------------------------------------- the cantilever


def test_invariants_and_checks_of_the_cantilever(cantilever):
    fe, root, tip = cantilever
    body = craig_bampton(fe, ends(root, tip), cutoff_hz=2000.0)
    # prism 1 x 0.04 x 0.04 m, rho = 7850: m = rho L B^2 = 12.56 kg, c = (L/2, 0, 0),
    # about the origin Jxx = m (2 B^2)/12, Jyy = Jzz = m (L^2/3 + B^2/12) (the consistent Hex27
    # mass integrates these quadratics exactly)
    m = RHO * L * B * B
    assert body.mass == pytest.approx(12.56, rel=1e-12)
    np.testing.assert_allclose(body.first_moment, [m * L / 2, 0, 0], rtol=1e-12, atol=1e-14)
    J = np.diag([m * 2 * B * B / 12, m * (L * L / 3 + B * B / 12), m * (L * L / 3 + B * B / 12)])
    np.testing.assert_allclose(body.inertia, J, rtol=1e-12, atol=1e-14)
    c = body.provenance["checks"]
    assert c == reduction_checks(fe, body)
    assert c["n_rigid_modes"] == 6
    for key in ("mass_rel_error", "inertia_rel_error", "inertia_com_rel_error", "com_error_rel_size",
                "reduced_mass_rel_error", "reduced_inertia_rel_error", "reduced_com_error_rel_size"):
        assert c[key] < 1e-9, key
    np.testing.assert_allclose(c["fe_com_m"], [0.5, 0, 0], atol=1e-12)
    assert c["mean_axis_ct"] < 1e-9 and c["mean_axis_cr"] < 1e-9  # elastic modes carry no rigid motion
    assert c["cutoff_hz"] == 2000.0 and c["n_boundary_dofs"] == 12
    assert c["highest_fixed_interface_frequency_hz"] <= 2000.0
    assert c["highest_kept_frequency_hz"] == body.frequencies.max()
    # mass-normalised elastic modes; skew g for the isotropic solid mass
    n = body.n_modes
    assert n == 12 + c["n_fixed_interface_modes"] - 6
    np.testing.assert_array_equal(body.m_qq, np.eye(n))
    np.testing.assert_allclose(np.sqrt(np.diag(body.k_qq)) / (2 * np.pi), body.frequencies, rtol=1e-14)
    assert np.max(np.abs(body.g + body.g.transpose(0, 2, 1))) < 1e-12 * np.max(np.abs(body.g))
    assert body.provenance["reduction"]["orthonormality_error_m"] < 1e-10


def test_inertia_gradient_and_spin_softening_are_derivatives_of_the_inertia(cantilever):
    """The inertia tensor of the FE model with its nodes moved by eps phi_k (rigid_mass_matrix of the
    displaced mesh, the definition of J) is J + eps J1_k + eps^2 (H_ab[k, k])_ab exactly (quadratic
    in eps), so central differences of it give the invariants independently of their formulas."""
    fe, root, tip = cantilever
    basis = craig_bampton_basis(fe, ends(root, tip), n_modes=6)
    phi_full = basis.psi @ free_modes(basis)["V"]
    body = volume_integrals(fe.mass, fe.node_xyz, 3, phi_full)
    xyz = fe.node_xyz
    eps = 1e-3
    pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
    for k in range(phi_full.shape[1]):
        u = phi_full[:, k].reshape(-1, 3)
        J = {e: rigid_mass_matrix(fe.mass, xyz + e * u, 3)[3:, 3:] for e in (-eps, 0.0, eps)}
        np.testing.assert_allclose((J[eps] - J[-eps]) / (2 * eps), body.inertia_gradient[k], atol=1e-9)
        second = (J[eps] - 2 * J[0.0] + J[-eps]) / (2 * eps * eps)
        np.testing.assert_allclose([second[a, b] for a, b in pairs], body.spin_softening[:, k, k], atol=1e-6)


def test_free_free_frequencies_converge(cantilever, free_free_fe):
    fe, root, tip = cantilever
    ref = free_free_fe[:8]
    counts = [12, 24, 48]
    table = {}
    for nf in counts:
        body = craig_bampton(fe, ends(root, tip), n_modes=nf)
        assert body.provenance["checks"]["n_rigid_modes"] == 6
        table[nf] = body.frequencies[:8]
    cut = craig_bampton(fe, ends(root, tip), cutoff_hz=2000.0)
    n_cut = cut.provenance["reduction"]["n_fixed_interface_modes"]
    print("\nfree-free elastic frequencies: full FE (Hz) and Craig-Bampton with root + tip RBE3 and nf"
          " fixed-interface modes (error in %)")
    print(f"mode   full FE   2 kHz (nf={n_cut})" + "".join(f"     nf={nf:<4d}" for nf in counts))
    for i in range(8):
        cells = "".join(f" {100 * (f[i] / ref[i] - 1):+11.4f}" for f in [cut.frequencies] + [table[nf] for nf in counts])
        print(f"{i + 1:4d} {ref[i]:10.3f}  {cells}")
    for nf in counts:  # nested bases: Ritz values above the FE values and decreasing
        assert np.all(table[nf] >= ref * (1 - 1e-7))
    for a, b_ in zip(counts[:-1], counts[1:]):
        assert np.all(table[b_] <= table[a] * (1 + 1e-9))
    err48 = table[48] / ref - 1
    assert np.all(err48 < 2e-4)  # all eight (to 1812 Hz) within 0.02 % with 48 modes
    # modes well below the 2 kHz cut-off: bending 1, 2 (211, 577 Hz) within 0.5 %; the free-free
    # torsion (1484 Hz) needs the antisymmetric fixed-interface torsion mode (2.9 kHz): 10.6 %.
    # Exactly: the Ritz values of the full K, M on the same subspace, built here by elimination
    err = cut.frequencies[:8] / ref - 1
    assert np.all(err[:4] < 5e-3) and np.all(err > -1e-7)
    G = np.vstack([rbe3_reference(fe.node_xyz, root, np.zeros(3), fe.n_dofs),
                   rbe3_reference(fe.node_xyz, tip, np.array([L, 0, 0]), fe.n_dofs)])
    ritz = craig_bampton_ritz(fe, G, 2000.0)[:8]
    np.testing.assert_allclose(cut.frequencies[:8], ritz, rtol=1e-9)


def test_cutoff_selects_the_fixed_interface_modes(cantilever):
    fe, root, tip = cantilever
    G = rbe3_reference(fe.node_xyz, root, np.zeros(3), fe.n_dofs)
    ref = rbe3_clamped_fe(fe, G, 14)  # the fixed-interface problem with the root RBE3 held
    basis = craig_bampton_basis(fe, [Rbe3(ROOT_ID, [0, 0, 0], list(root))], cutoff_hz=2000.0)
    n_below = int(np.sum(ref <= 2000.0))
    assert basis.n_fixed == n_below == 12
    np.testing.assert_allclose(basis.fixed_frequencies, ref[:n_below], rtol=1e-9)
    both = craig_bampton_basis(fe, [Rbe3(ROOT_ID, [0, 0, 0], list(root))], n_modes=5, cutoff_hz=2000.0)
    assert both.n_fixed == 5
    low = craig_bampton_basis(fe, [Rbe3(ROOT_ID, [0, 0, 0], list(root))], cutoff_hz=500.0)
    assert low.n_fixed == int(np.sum(ref <= 500.0)) == 4


def test_exudyn_cantilever_reproduced_with_the_root_face_held(cantilever):
    """Exudyn (README of HEX27) clamps the root face through a rigid RBE2 interface: every root
    node is held. Attaching the 25 root nodes directly (75 boundary DOF) and holding them is the
    same condition: the 12 fixed-interface modes are Exudyn's."""
    fe, root, tip = cantilever
    exudyn = [33.514, 33.514, 208.539, 208.539, 577.474, 577.474, 742.746, 1114.187, 1114.187, 1295.721]
    body = craig_bampton(fe, [int(i) for i in root], n_modes=12)
    f = clamped_frequencies(body, [int(i) for i in root], dofs=(0, 1, 2))
    np.testing.assert_allclose(f[:10], exudyn, atol=6e-4)  # Exudyn prints 3 decimals
    fixed = np.zeros(fe.n_dofs, bool)
    fixed[np.concatenate([3 * root + a for a in range(3)])] = True
    free = np.nonzero(~fixed)[0]
    lam = spla.eigsh(fe.stiffness[free][:, free].tocsc(), k=10, M=fe.mass[free][:, free].tocsc(), sigma=0)[0]
    f_fe = np.sqrt(np.sort(lam)) / (2 * np.pi)
    fixed_modes = body.provenance["reduction"]["fixed_interface_frequencies_hz"]
    np.testing.assert_allclose(fixed_modes[:10], f_fe, rtol=1e-9)
    # through the floating-frame body (exactly zero rigid-body stiffness, see the static test)
    np.testing.assert_allclose(f[:10], f_fe, rtol=1e-8)


def test_clamped_through_the_root_rbe3(cantilever):
    """Holding only the six RBE3 averages of the root face lets the face warp and breathe: the
    cantilever is softer than Exudyn's fully held face (bending 1: 32.957 vs 33.514 Hz)."""
    fe, root, tip = cantilever
    G = rbe3_reference(fe.node_xyz, root, np.zeros(3), fe.n_dofs)
    ref = rbe3_clamped_fe(fe, G, 8)
    body = craig_bampton(fe, ends(root, tip), cutoff_hz=2000.0)
    f = clamped_frequencies(body, [ROOT_ID])[:8]
    print("\nclamped at the root RBE3: full FE", np.round(ref, 3), "\n                  reduced", np.round(f, 3))
    err = f / ref - 1
    assert np.all(err > -1e-7)
    assert np.all(err[:6] < 2e-3) and err[6] < 5e-3  # bending to 570 Hz, torsion 739 Hz
    assert ref[0] == pytest.approx(32.957, abs=1e-3) and ref[6] == pytest.approx(739.392, abs=1e-3)
    exudyn = np.array([33.514, 33.514, 208.539, 208.539, 577.474, 577.474, 742.746])
    assert np.all(ref[:7] < exudyn)  # softer than the rigid (RBE2) clamp, by 0.45 % to 1.7 %
    # with the root RBE3 as the only interface the held body is exactly the fixed-interface set
    only = craig_bampton(fe, [Rbe3(ROOT_ID, [0, 0, 0], list(root))], n_modes=8)
    np.testing.assert_allclose(only.provenance["reduction"]["fixed_interface_frequencies_hz"], ref, rtol=1e-9)
    np.testing.assert_allclose(clamped_frequencies(only, [ROOT_ID])[:8], ref, rtol=1e-8)


def test_static_interface_loads_are_exact(cantilever):
    """Root RBE3 held, a force and moment on the tip RBE3 node and a force on the tip-centre FE
    node (attached directly, also a patch node of the tip RBE3)."""
    fe, root, tip = cantilever
    xyz = fe.node_xyz
    c = int([i for i in tip if abs(xyz[i, 1]) < 1e-12 and abs(xyz[i, 2]) < 1e-12][0])
    F6 = np.array([10.0, 20.0, 100.0, 1.0, 2.0, 3.0])  # N, N m
    Fc = np.array([-5.0, 7.0, -30.0])  # N
    Gr = rbe3_reference(xyz, root, np.zeros(3), fe.n_dofs)
    Gt = rbe3_reference(xyz, tip, np.array([L, 0, 0]), fe.n_dofs)
    f = Gt.T @ F6  # the RBE3 node load as the consistent patch load
    f[3 * c : 3 * c + 3] += Fc
    T = eliminate(Gr)
    u = T @ spla.splu((T.T @ fe.stiffness @ T).tocsc()).solve(T.T @ f)
    ref = np.concatenate([Gt @ u, u[3 * c : 3 * c + 3]])
    interfaces = ends(root, tip) + [c]
    for nf in (0, 12):
        # the Craig-Bampton reduced model itself (boundary coordinates [root 6, tip 6, centre 3])
        basis = craig_bampton_basis(fe, interfaces, n_modes=nf)
        k_held = basis.k_r[6:, 6:]
        y = np.linalg.solve(k_held, np.concatenate([F6, Fc, np.zeros(nf)]))[:9]
        assert np.max(np.abs(y - ref)) < 1e-9 * np.max(np.abs(ref))
        # the floating-frame body: z = [u0, theta, q], root node held
        body = craig_bampton(fe, interfaces, n_modes=nf)
        _, Kz = linear_matrices(body)
        Z = la.null_space(node_motion(body, ROOT_ID))
        fz = node_motion(body, TIP_ID).T @ F6 + node_motion(body, c)[:3].T @ Fc
        z = Z @ np.linalg.solve(Z.T @ Kz @ Z, Z.T @ fz)
        red = np.concatenate([node_motion(body, TIP_ID) @ z, node_motion(body, c)[:3] @ z])
        # 1e-8, not 1e-9: the body has exactly zero rigid-body stiffness while the FE K has
        # K [T R] = O(1e-16 |K|); that round-off alone moves this solution by ~4e-9 (measured by
        # projecting K onto an exact rigid null space), i.e. 1e-9 is below the conditioning of
        # the FE problem. The reduced matrices above keep the FE round-off and agree to 2e-11.
        assert np.max(np.abs(red - ref)) < 1e-8 * np.max(np.abs(ref))


def test_rbe3_adds_no_stiffness_a_rigid_rbe2_does(cantilever, free_free_fe):
    """An interface node on the 0.2 m mid-span slab (225 FE nodes): as RBE3 the free-free body is
    the FE body (within the reduction error); as a rigid RBE2 it is 38 % stiffer in bending."""
    fe, root, tip = cantilever
    xyz, n = fe.node_xyz, fe.n_dofs
    ref = free_free_fe[:8]
    slab = np.nonzero((xyz[:, 0] > 0.4 - 1e-9) & (xyz[:, 0] < 0.6 + 1e-9))[0]
    p = np.array([0.5, 0.0, 0.0])
    body = craig_bampton(fe, [Rbe3(9077, p, list(slab))], cutoff_hz=4000.0)
    err3 = body.frequencies[:8] / ref - 1
    # RBE2 reference: the slab nodes follow the rigid motion (t, theta) of a master node at p
    keep = np.setdiff1d(np.arange(n), np.concatenate([3 * slab + a for a in range(3)]))
    rows = [keep]
    cols = [np.arange(keep.size)]
    vals = [np.ones(keep.size)]
    for i in slab:
        Rm = np.hstack([np.eye(3), -skew(xyz[i] - p)])
        r, cc = np.nonzero(Rm)
        rows.append(3 * i + r)
        cols.append(keep.size + cc)
        vals.append(Rm[r, cc])
    T = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, keep.size + 6))
    lam = spla.eigsh((T.T @ fe.stiffness @ T).tocsc(), k=14, M=(T.T @ fe.mass @ T).tocsc(), sigma=-1e3)[0]
    err2 = np.sqrt(np.abs(np.sort(lam)[6:])) / (2 * np.pi) / ref - 1
    print("\nfree-free with a mid-span interface node, relative change in %:\n  RBE3",
          np.round(100 * err3, 4), "\n  RBE2", np.round(100 * err2, 2))
    assert np.all(err3 > -1e-7) and np.all(err3[:7] < 5e-4) and err3[7] < 5e-3
    assert err2[0] > 0.3 and np.all(err2 > 0.04)


def test_mode_shapes_at_the_stored_nodes(cantilever):
    fe, root, tip = cantilever
    xyz = fe.node_xyz
    outputs = [int(i) for i in tip]
    w = np.linspace(1.0, 3.0, 25)  # unequal weights, node away from the patch centroid
    p_off = np.array([L + 0.1, 0.02, -0.03])
    extra = [Rbe3(5000, None, list(tip)), Rbe3(5001, p_off, list(tip), weights=list(w))]
    body = craig_bampton(fe, ends(root, tip), n_modes=6, output_nodes=outputs + extra)
    assert list(body.node_ids[:2]) == [ROOT_ID, TIP_ID] and body.interface_nodes == 2
    assert body.phi.shape == (2 + 25 + 2, 6, body.n_modes)
    np.testing.assert_array_equal(body.phi[2:27, 3:, :], 0.0)  # 3-DOF FE nodes: no rotation rows
    Gt = rbe3_reference(xyz, tip, np.array([L, 0, 0]), fe.n_dofs)
    patch = body.phi[2:27, :3, :].reshape(75, -1)
    cols = np.concatenate([3 * i + np.arange(3) for i in tip])
    np.testing.assert_allclose(body.phi[1], Gt[:, cols] @ patch, atol=1e-12 * np.abs(body.phi).max())
    # Rbe3 with position None sits at the weighted centroid (here the tip-face centre)
    np.testing.assert_allclose(body.node_xyz[-2], [L, 0, 0], atol=1e-15)
    np.testing.assert_allclose(body.phi[-2], body.phi[1], atol=1e-12 * np.abs(body.phi).max())
    Gw = rbe3_reference(xyz, tip, p_off, fe.n_dofs, w)
    np.testing.assert_allclose(body.node_xyz[-1], p_off)
    np.testing.assert_allclose(body.phi[-1], Gw[:, cols] @ patch, atol=1e-12 * np.abs(body.phi).max())
    assert body.provenance["node_dofs"] == [6, 6] + [3] * 25 + [6, 6]


def test_bad_interfaces_are_refused(cantilever):
    fe, root, tip = cantilever
    with pytest.raises(ValueError, match="rigid-body motion"):
        craig_bampton(fe, [int(root[0])], n_modes=2)  # one 3-DOF node cannot hold the body
    line = [i for i in root if abs(fe.node_xyz[i, 2]) < 1e-12]  # 5 collinear nodes
    with pytest.raises(ValueError, match="collinear"):
        craig_bampton(fe, [Rbe3(ROOT_ID, None, line)], n_modes=2)
    with pytest.raises(ValueError, match="already an FE node id"):
        craig_bampton(fe, [Rbe3(3, None, list(root))], n_modes=2)
    with pytest.raises(ValueError, match="n_modes or cutoff_hz"):
        craig_bampton(fe, ends(root, tip))
    with pytest.raises(ValueError, match="not a node"):
        craig_bampton(fe, [99999], n_modes=2)


# --------------------------------------------------------------------------- 6-DOF beam model

E_S, NU_S = 210e9, 0.3


def beam_model(n_el=20, length=1.0, b=0.04):
    """Straight 3D Euler-Bernoulli beam along x, square b x b steel, 6-DOF nodes, consistent
    mass (Przemieniecki, Theory of Matrix Structural Analysis, 1968, eq. 5.116 / 11.xx)."""
    A, I = b * b, b**4 / 12
    J = 0.1406 * b**4  # torsion constant of a square (same as bench/exudyn_ffrf.py)
    Ip = b**4 / 6
    G = E_S / (2 * (1 + NU_S))
    le = length / n_el
    k = np.zeros((12, 12))
    m = np.zeros((12, 12))
    ea, gj = E_S * A / le, G * J / le
    k[np.ix_([0, 6], [0, 6])] = ea * np.array([[1, -1], [-1, 1]])
    k[np.ix_([3, 9], [3, 9])] = gj * np.array([[1, -1], [-1, 1]])
    kb = E_S * I / le**3 * np.array(
        [[12, 6 * le, -12, 6 * le], [6 * le, 4 * le**2, -6 * le, 2 * le**2],
         [-12, -6 * le, 12, -6 * le], [6 * le, 2 * le**2, -6 * le, 4 * le**2]]
    )
    mb = RHO * A * le / 420 * np.array(
        [[156, 22 * le, 54, -13 * le], [22 * le, 4 * le**2, 13 * le, -3 * le**2],
         [54, 13 * le, 156, -22 * le], [-13 * le, -3 * le**2, -22 * le, 4 * le**2]]
    )
    sgn = np.diag([1, -1, 1, -1])  # bending in x-z: w, -theta_y
    for dofs, S in (([1, 5, 7, 11], np.eye(4)), ([2, 4, 8, 10], sgn)):
        k[np.ix_(dofs, dofs)] = S @ kb @ S
        m[np.ix_(dofs, dofs)] = S @ mb @ S
    m[np.ix_([0, 6], [0, 6])] = RHO * A * le / 6 * np.array([[2, 1], [1, 2]])
    m[np.ix_([3, 9], [3, 9])] = RHO * Ip * le / 6 * np.array([[2, 1], [1, 2]])
    nn = n_el + 1
    K = sp.lil_matrix((6 * nn, 6 * nn))
    M = sp.lil_matrix((6 * nn, 6 * nn))
    for e in range(n_el):
        d = np.arange(6 * e, 6 * e + 12)
        K[np.ix_(d, d)] += k
        M[np.ix_(d, d)] += m
    xyz = np.column_stack([np.linspace(0, length, nn), np.zeros(nn), np.zeros(nn)])
    return FEModel(sp.csr_matrix(M), sp.csr_matrix(K), np.arange(1, nn + 1), xyz, 6), A, Ip


def test_six_dof_beam_nodes():
    fe, A, Ip = beam_model()
    m = RHO * A
    # mass properties of the rigid beam (consistent Hermite mass reproduces rigid motion
    # exactly): m = rho A L, c = L/2, Jxx = rho Ip L (torsion mass), Jyy = Jzz = rho A L^3/3
    body = craig_bampton(fe, [1, 21], n_modes=10)
    assert body.mass == pytest.approx(m, rel=1e-12)
    np.testing.assert_allclose(body.first_moment, [m / 2, 0, 0], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(body.inertia, np.diag([RHO * Ip, m / 3, m / 3]), rtol=1e-12, atol=1e-15)
    c = body.provenance["checks"]
    assert c["n_rigid_modes"] == 6 and c["reduced_inertia_rel_error"] < 1e-9
    assert c["mean_axis_ct"] < 1e-9 and c["mean_axis_cr"] < 1e-9
    np.testing.assert_array_equal(body.inertia_gradient, body.inertia_gradient.transpose(0, 2, 1))
    assert body.n_modes == 12 + 10 - 6
    # free-free against the full FE (dense) and Euler-Bernoulli: (4.7300408 / L)^2 sqrt(EI/rho A)
    lam = la.eigh(fe.stiffness.toarray(), fe.mass.toarray(), eigvals_only=True)
    f_fe = np.sqrt(np.abs(lam[6:])) / (2 * np.pi)
    f_eb = 4.730040745**2 / (2 * np.pi) * math.sqrt(E_S * B**4 / 12 / (RHO * A))
    assert f_fe[0] == pytest.approx(f_eb, rel=1e-5)
    np.testing.assert_allclose(body.frequencies[:2], f_fe[:2], rtol=1e-3)
    assert np.all(body.frequencies[:6] >= f_fe[:6] * (1 - 1e-9))
    # clamped at node 1 (a 6-DOF interface: the fixed-interface set of [1] alone is exact)
    only = craig_bampton(fe, [1], n_modes=6)
    fc = clamped_frequencies(only, [1])[:6]
    lam_c = la.eigh(fe.stiffness.toarray()[6:, 6:], fe.mass.toarray()[6:, 6:], eigvals_only=True)
    np.testing.assert_allclose(fc, np.sqrt(lam_c[:6]) / (2 * np.pi), rtol=1e-9)
    f_cl = 1.875104069**2 / (2 * np.pi) * math.sqrt(E_S * B**4 / 12 / (RHO * A))  # 33.421 Hz
    assert fc[0] == pytest.approx(f_cl, rel=1e-5)
    assert np.max(np.abs(only.phi[0, 3:])) > 0.1 * np.max(np.abs(only.phi[0, :3]))  # 6-DOF rotations stored


def test_exactly_six_rigid_body_modes_are_required():
    """Two beams that do not touch, each held by its own interface node: the interfaces hold the
    rigid-body motion, but the reduced free body has 12 zero-frequency modes (a mechanism)."""
    fe, _, _ = beam_model(n_el=6)
    nn = fe.node_ids.size
    two = FEModel(
        sp.block_diag([fe.mass, fe.mass], format="csr"),
        sp.block_diag([fe.stiffness, fe.stiffness], format="csr"),
        np.arange(1, 2 * nn + 1),
        np.vstack([fe.node_xyz, fe.node_xyz + [0, 0.5, 0]]),
        6,
    )
    with pytest.raises(ValueError, match="12 zero-frequency modes instead of 6"):
        craig_bampton(two, [1, nn + 1], n_modes=4)
    assert craig_bampton(fe, [1], n_modes=4).provenance["checks"]["n_rigid_modes"] == 6


# --------------------------------------------------------------------------- RBE2 (rigid) interfaces

EXUDYN_HZ = [33.514, 33.514, 208.539, 208.539, 577.474, 577.474, 742.746, 1114.187, 1114.187, 1295.721]


def rbe2_transform(fe, patches):
    """u = T v for rigid patches: `patches` is a list of (nodes, master position, held); the DOF of
    a patch are replaced by the six master DOF (dropped when held), all other DOF kept."""
    xyz, n = fe.node_xyz, fe.n_dofs
    dep = np.concatenate([3 * np.asarray(nodes)[:, None] + np.arange(3) for nodes, _, _ in patches]).ravel()
    keep = np.setdiff1d(np.arange(n), dep)
    rows, cols, vals = [keep], [np.arange(keep.size)], [np.ones(keep.size)]
    col = keep.size
    for nodes, p, held in patches:
        if held:
            continue
        for i in nodes:
            Rm = np.hstack([np.eye(3), -skew(xyz[i] - p)])
            r, cc = np.nonzero(Rm)
            rows.append(3 * i + r)
            cols.append(col + cc)
            vals.append(Rm[r, cc])
        col += 6
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, col))


def test_rbe2_root_gives_exudyns_frequencies(cantilever):
    """The issue's acceptance criterion: the hex27 cantilever with the root face as an RBE2 held
    fixed and 12 fixed-interface modes gives Exudyn's frequencies (same FE model, Exudyn's
    ComputeHurtyCraigBamptonModes with computationMode=RBE2) within 0.1 %; in fact to Exudyn's
    printed 3 decimals, and to 1e-8 of the full FE model with the root face held."""
    fe, root, tip = cantilever
    body = craig_bampton(fe, [Rbe2(ROOT_ID, [0, 0, 0], list(root))], n_modes=12)
    red = body.provenance["reduction"]
    assert red["n_boundary_dofs"] == 6 and red["n_fixed_interface_modes"] == 12
    assert body.n_modes == 12 and body.provenance["checks"]["n_rigid_modes"] == 6
    f = clamped_frequencies(body, [ROOT_ID])
    np.testing.assert_allclose(f[:10], EXUDYN_HZ, rtol=1e-3)
    np.testing.assert_allclose(f[:10], EXUDYN_HZ, atol=6e-4)  # Exudyn prints 3 decimals
    fixed = np.zeros(fe.n_dofs, bool)
    fixed[np.concatenate([3 * root + a for a in range(3)])] = True
    free = np.nonzero(~fixed)[0]
    lam = spla.eigsh(fe.stiffness[free][:, free].tocsc(), k=12, M=fe.mass[free][:, free].tocsc(), sigma=0)[0]
    f_fe = np.sqrt(np.sort(lam)) / (2 * np.pi)
    np.testing.assert_allclose(red["fixed_interface_frequencies_hz"], f_fe, rtol=1e-9)
    np.testing.assert_allclose(f, f_fe, rtol=1e-8)
    # rigid-body properties are those of the FE model; elastic modes satisfy the mean-axis condition
    c = body.provenance["checks"]
    assert c["mass_rel_error"] < 1e-12 and c["inertia_rel_error"] < 1e-12
    assert c["reduced_mass_rel_error"] < 1e-8 and c["mean_axis_ct"] < 1e-9 and c["mean_axis_cr"] < 1e-9


def test_rbe2_patch_moves_rigidly_with_its_master(cantilever):
    """Every mode moves the patch as the rigid body of its master: u_i = u_m + theta_m x (x_i - x_m),
    with the master off the patch centroid."""
    fe, root, tip = cantilever
    p = np.array([-0.05, 0.01, 0.0])  # master 5 cm behind the root face, off-centre
    body = craig_bampton(fe, [Rbe2(ROOT_ID, p, list(root)), Rbe3(TIP_ID, [L, 0, 0], list(tip))], n_modes=6,
                         output_nodes=[int(i) for i in root])
    np.testing.assert_allclose(body.node_xyz[0], p)
    master = body.phi[0]
    scale = np.abs(body.phi).max()
    assert np.abs(master[3:]).max() > 1e-3 * scale  # the master rotates in the elastic modes
    for k, i in enumerate(root):
        Rm = np.hstack([np.eye(3), -skew(fe.node_xyz[i] - p)])
        np.testing.assert_allclose(body.phi[2 + k, :3], Rm @ master, atol=1e-12 * scale)
    assert body.provenance["reduction"]["interfaces"][0]["type"] == "rbe2"
    assert body.provenance["node_dofs"][:2] == [6, 6]
    # position None: the centroid of the patch
    centred = craig_bampton(fe, [Rbe2(ROOT_ID, None, list(root))], n_modes=2)
    np.testing.assert_allclose(centred.node_xyz[0], [0, 0, 0], atol=1e-15)


def test_rbe2_static_interface_loads_are_exact(cantilever):
    """Root face RBE2 held, a force and moment on a tip-face RBE2 master: the Craig-Bampton body
    (static modes only, and with 12 fixed-interface modes) gives the master motion of the full FE
    model with both faces made rigid by an explicit transformation."""
    fe, root, tip = cantilever
    pt = np.array([L, 0.0, 0.0])
    T = rbe2_transform(fe, [(root, np.zeros(3), True), (tip, pt, False)])
    F6 = np.array([10.0, 20.0, 100.0, 1.0, 2.0, 3.0])
    f = np.zeros(T.shape[1])
    f[-6:] = F6
    v = spla.splu((T.T @ fe.stiffness @ T).tocsc()).solve(f)
    ref = v[-6:]
    for nf in (0, 12):
        basis = craig_bampton_basis(fe, [Rbe2(ROOT_ID, [0, 0, 0], list(root)), Rbe2(TIP_ID, pt, list(tip))],
                                    n_modes=nf)
        y = np.linalg.solve(basis.k_r[6:, 6:], np.concatenate([F6, np.zeros(nf)]))[:6]
        assert np.max(np.abs(y - ref)) < 1e-9 * np.max(np.abs(ref))
        body = craig_bampton(fe, [Rbe2(ROOT_ID, [0, 0, 0], list(root)), Rbe2(TIP_ID, pt, list(tip))], n_modes=nf)
        _, Kz = linear_matrices(body)
        Z = la.null_space(node_motion(body, ROOT_ID))
        z = Z @ np.linalg.solve(Z.T @ Kz @ Z, Z.T @ (node_motion(body, TIP_ID).T @ F6))
        assert np.max(np.abs(node_motion(body, TIP_ID) @ z - ref)) < 1e-8 * np.max(np.abs(ref))


def test_rbe2_stiffens_the_free_body_like_an_explicit_rigid_patch(cantilever, free_free_fe):
    """A mid-span RBE2 on the 0.2 m slab (225 FE nodes): the reduced free-free frequencies are Ritz
    values of the full FE model with the slab made rigid, and converge to them."""
    fe, root, tip = cantilever
    xyz = fe.node_xyz
    slab = np.nonzero((xyz[:, 0] > 0.4 - 1e-9) & (xyz[:, 0] < 0.6 + 1e-9))[0]
    p = np.array([0.5, 0.0, 0.0])
    T = rbe2_transform(fe, [(slab, p, False)])
    lam = spla.eigsh((T.T @ fe.stiffness @ T).tocsc(), k=14, M=(T.T @ fe.mass @ T).tocsc(), sigma=-1e3)[0]
    ref = np.sqrt(np.abs(np.sort(lam)[6:])) / (2 * np.pi)
    body = craig_bampton(fe, [Rbe2(9077, p, list(slab))], n_modes=60)
    err = body.frequencies[:8] / ref - 1
    assert np.all(err > -1e-7) and np.all(err < 1e-4)
    assert np.all(ref / free_free_fe[:8] - 1 > 0.04)  # and it is much stiffer than the FE body


def test_rbe2_of_one_six_dof_node():
    """A 6-DOF FE node as the whole patch: the master (here 0.1 m off the node) carries node 1
    rigidly, so holding it is holding node 1 (the beam's clamped frequencies)."""
    fe, _, _ = beam_model()
    direct = craig_bampton(fe, [1], n_modes=6)
    rigid = craig_bampton(fe, [Rbe2(100, [0.0, 0.1, 0.0], [1])], n_modes=6)
    np.testing.assert_allclose(clamped_frequencies(rigid, [100]), clamped_frequencies(direct, [1]), rtol=1e-9)
    np.testing.assert_allclose(rigid.frequencies, direct.frequencies, rtol=1e-9)


def test_bad_rbe2_are_refused(cantilever):
    fe, root, tip = cantilever
    line = [i for i in root if abs(fe.node_xyz[i, 2]) < 1e-12]  # 5 collinear nodes
    with pytest.raises(ValueError, match="collinear"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, line)], n_modes=2)
    with pytest.raises(ValueError, match="already an FE node id"):
        craig_bampton(fe, [Rbe2(3, None, list(root))], n_modes=2)
    with pytest.raises(ValueError, match="held by two interfaces"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, list(root)), int(root[0])], n_modes=2)
    with pytest.raises(ValueError, match="held by two interfaces"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, list(root)), Rbe2(TIP_ID, None, [int(root[0])] + list(tip))],
                      n_modes=2)
    with pytest.raises(ValueError, match="listed twice"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, [int(root[0])] + list(root))], n_modes=2)
    with pytest.raises(ValueError, match="whole patch is held"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, list(root)), Rbe3(TIP_ID, None, list(root))], n_modes=2)
    with pytest.raises(ValueError, match="only an interface"):
        craig_bampton(fe, [Rbe2(ROOT_ID, None, list(root))], n_modes=2, output_nodes=[Rbe2(TIP_ID, None, list(tip))])


def test_frame_attached_to_the_root_rbe2(cantilever):
    """frame_node: the floating frame follows the root RBE2 node (Exudyn's convention for one
    interface): the elastic modes are the body's modes with the root held (Exudyn's 12
    fixed-interface modes), zero at the root node, with inertia coupling (ct != 0); it is the same
    subspace as the mean-axis body, so the linearised free-free and clamped frequencies agree."""
    fe, root, tip = cantilever
    ifc = [Rbe2(ROOT_ID, [0, 0, 0], list(root))]
    mean = craig_bampton(fe, ifc, n_modes=12, output_nodes=[int(i) for i in tip])
    att = craig_bampton(fe, ifc, n_modes=12, output_nodes=[int(i) for i in tip], frame_node=ROOT_ID)
    assert att.provenance["reduction"]["frame"] == {"type": "attached", "node": ROOT_ID}
    assert mean.provenance["reduction"]["frame"] == {"type": "mean_axis"}
    np.testing.assert_allclose(att.frequencies[:10], EXUDYN_HZ, atol=6e-4)
    np.testing.assert_allclose(att.frequencies, att.provenance["reduction"]["fixed_interface_frequencies_hz"],
                               rtol=1e-8)
    np.testing.assert_array_equal(att.phi[0], 0.0)
    assert np.abs(att.ct).max() > 0.1 * math.sqrt(att.mass)  # not mean axes
    np.testing.assert_array_equal(att.m_qq, np.eye(12))
    assert att.provenance["reduction"]["orthonormality_error_m"] < 1e-10
    np.testing.assert_allclose(clamped_frequencies(att, [ROOT_ID]), clamped_frequencies(mean, [ROOT_ID]), rtol=1e-8)
    M, K = linear_matrices(att)
    lam = la.eigh(K, M, eigvals_only=True)
    f_free = np.sqrt(np.abs(lam)) / (2 * np.pi)
    assert np.all(f_free[:6] < 1e-3)
    np.testing.assert_allclose(f_free[6:], mean.frequencies, rtol=1e-8)
    # a tip node moves the same in both bodies for the same physical motion: the static tip
    # deflection under a tip force with the root held
    F = np.array([0.0, 0.0, 100.0])
    tip_mid = int([i for i in tip if abs(fe.node_xyz[i, 1]) < 1e-12 and abs(fe.node_xyz[i, 2]) < 1e-12][0])

    def tip_deflection(body):
        _, Kz = linear_matrices(body)
        Z = la.null_space(node_motion(body, ROOT_ID))
        Bt = node_motion(body, tip_mid)[:3]
        z = Z @ np.linalg.solve(Z.T @ Kz @ Z, Z.T @ (Bt.T @ F))
        return float((Bt @ z)[2])

    assert tip_deflection(att) == pytest.approx(tip_deflection(mean), rel=1e-8)
    with pytest.raises(ValueError, match="6-DOF interface node"):
        craig_bampton(fe, ifc, n_modes=2, output_nodes=[int(tip[0])], frame_node=int(tip[0]))
    with pytest.raises(ValueError, match="6-DOF interface node"):
        craig_bampton(fe, [int(i) for i in root], n_modes=2, frame_node=int(root[0]))
