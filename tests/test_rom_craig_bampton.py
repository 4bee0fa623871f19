"""The Craig-Bampton body of a clamped wheel basis (femodal.rom.craig_bampton) and its Nastran
bulk data (femodal.rom.exchange.nastran): fixed and free master node, rigid-body invariants, the
section
mass matrix, convergence, and the deck read back by independent readers."""

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh

import femodal as fm
from femodal.fe.assemble import assemble_operators
from femodal.geometry.section import rectangle_section
from femodal.materials import Material
from femodal.rom.craig_bampton import (
    craig_bampton,
    rigid_patterns,
    section_inertia,
    section_mass_matrix,
)

STEEL = Material(name="steel", E=2.1e11, nu=0.3, rho=7850.0)


@pytest.fixture(scope="module")
def body(example_basis):
    return craig_bampton(example_basis)


def test_master_fixed_gives_the_clamped_basis(example_basis, body):
    members = sorted(
        f
        for i, f in enumerate(example_basis.f_hz)
        for _ in range(1 if example_basis.n[i] == 0 else 2)
    )
    np.testing.assert_allclose(body.frequencies_hz("fixed"), members, rtol=1e-6)


def test_independent_section_mass_matrix_reproduces_the_normalisation(example_basis):
    """The basis's 1 kg modal masses with a mass matrix assembled here from the mesh and densities
    (7-point rule, exact for P2 x P2 x r), not the solver's operators, weighted 2 pi / pi."""
    M = section_mass_matrix(example_basis)
    for i in range(0, example_basis.n_modes, 7):
        u = example_basis.shapes[i].T.ravel()
        w = 2 * np.pi if example_basis.n[i] == 0 else np.pi
        assert w * u @ (M @ u) == pytest.approx(1.0, rel=1e-8)


def test_rigid_body_invariants_are_pappus_and_the_closed_form_of_a_tube():
    """A thick tube (a, b, L): m = rho pi (b^2 - a^2) L, I_axial = m (a^2 + b^2) / 2,
    I_transverse = m ((a^2 + b^2) / 4 + L^2 / 12), centre at mid-length: to 1e-9 (the quadrature
    is exact on straight-sided triangles)."""
    a, b, L = 0.1, 0.25, 0.4
    section = rectangle_section(a, b, -0.1, L - 0.1, STEEL)
    basis = fm.solve_modal_basis(
        section,
        fm.mesh_section(section, fm.MeshSpec(size_m=0.05, tread_size_m=0.05)),
        f_max_hz=3000.0,
        n_max=2,
        boundary="free",
    )
    m = STEEL.rho * np.pi * (b**2 - a**2) * L
    inertia = section_inertia(basis)
    assert inertia["mass_kg"] == pytest.approx(m, rel=1e-9)
    assert inertia["centre_of_mass_m"][2] == pytest.approx(L / 2 - 0.1, abs=1e-12)
    np.testing.assert_allclose(
        np.diag(inertia["inertia_kg_m2"]),
        [m * ((a**2 + b**2) / 4 + L**2 / 12)] * 2 + [m * (a**2 + b**2) / 2],
        rtol=1e-9,
    )


def test_reduced_mass_matrix_carries_the_wheels_mass_centre_and_inertia(example_basis, body):
    """From the rigid-body block of the reduced mass matrix (harmonic patterns and the section
    mass matrix) against the section integrals (Pappus): 1e-4."""
    ref = section_inertia(example_basis)
    assert body.mass_kg == pytest.approx(ref["mass_kg"], rel=1e-4)
    np.testing.assert_allclose(body.centre_of_mass_m, ref["centre_of_mass_m"], atol=1e-4 * 0.46)
    np.testing.assert_allclose(
        body.inertia_kg_m2, ref["inertia_kg_m2"], rtol=1e-4, atol=1e-4 * ref["inertia_kg_m2"].max()
    )
    Mbb = body.mass_matrix[:6, :6]
    np.testing.assert_allclose(Mbb, Mbb.T, atol=1e-12 * Mbb.max())
    assert np.all(np.linalg.eigvalsh(Mbb) > 0)
    # only n = 0 and n = 1 modes couple to the master node
    coupled = {body.modes[k][0] for k in np.flatnonzero(np.abs(body.coupling).max(axis=1) > 1e-9)}
    assert coupled and all(label.startswith(("(0,", "(1,")) for label in coupled)


def _rigid_hub_free_reference(section, section_mesh, n_modes=8):
    """The free wheel whose hub bore moves rigidly, solved in the harmonic model with the bore's
    DOFs tied to the rigid patterns of harmonics 0 and 1 (an independent route to what the
    Craig-Bampton body must converge to)."""
    ops = assemble_operators(section_mesh, section.materials, boundary="free")
    nodes = section_mesh.nodes
    bore_dofs = np.unique(ops.basis.get_dofs(section_mesh.boundaries["hub_bore"]).flatten())
    bore_nodes = np.flatnonzero(np.isin(ops.component_dofs[0], bore_dofs))
    zm = float(np.mean(nodes[bore_nodes, 1]))
    patterns = rigid_patterns(nodes, zm)
    order = np.concatenate(ops.component_dofs)  # stacked (U_r, U_theta, U_z) order -> operator dofs
    stacked_bore = np.concatenate([bore_nodes + k * len(nodes) for k in range(3)])
    interior = np.setdiff1d(np.arange(3 * len(nodes)), stacked_bore)
    out = {}
    for n, dofs in ((0, ("Z", "RZ")), (1, ("X", "RY"))):
        R = np.column_stack([patterns[d][2][stacked_bore] for d in dofs])
        T = sp.lil_matrix((3 * len(nodes), len(interior) + 2))
        T[interior, np.arange(len(interior))] = 1.0
        T[stacked_bore, len(interior) :] = R
        P = sp.csr_matrix(
            (np.ones(len(order)), (order, np.arange(len(order)))), shape=(len(order), len(order))
        )
        T = (P @ T.tocsr()).tocsc()
        K, M = T.T @ ops.stiffness(n) @ T, T.T @ ops.mass(n) @ T
        # a fixed start vector: ARPACK's random one made this reference miss a mode once in a
        # parallel run (every frequency then 8 % off the same target)
        w2 = eigsh(
            K.tocsc(),
            k=n_modes + 2,
            M=M.tocsc(),
            sigma=-1.0,
            return_eigenvectors=False,
            v0=np.ones(K.shape[0]),
        )
        # drop the two rigid-body modes
        out[n] = np.sort(np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi))[2:]
    return out


def test_master_free_has_six_rigid_modes_and_the_free_rigid_hub_frequencies(
    example_section, example_mesh, example_basis, body
):
    """Six zeros; the flexible frequencies of n = 0 and 1 (n >= 2 do not couple to a rigid hub)
    equal the free wheel with a rigid hub bore within 0.5 % below 3 kHz."""
    free = body.frequencies_hz("free")
    assert np.all(free[:6] < 1e-3) and free[6] > 100.0
    reference = _rigid_hub_free_reference(example_section, example_mesh)
    clamped = [
        f for i, f in enumerate(example_basis.f_hz) if example_basis.n[i] >= 2 for _ in range(2)
    ]
    expected = np.sort(np.concatenate([reference[0], reference[1], reference[1], clamped]))
    expected = expected[expected < 3000.0]
    np.testing.assert_allclose(free[6 : 6 + len(expected)], expected, rtol=0.005)


def test_free_frequencies_converge_as_normal_modes_are_added(
    example_section, example_mesh, example_basis
):
    reference = _rigid_hub_free_reference(example_section, example_mesh)
    # the lowest coupled modes
    target = np.sort(np.concatenate([reference[0][:2], reference[1][:2]]))

    def error(f_max):
        free = craig_bampton(example_basis, f_max_hz=f_max).frequencies_hz("free")[6:]
        return max(np.min(np.abs(free / t - 1)) for t in target)

    errors = [error(f) for f in (2000.0, 5000.0, 10000.0)]
    assert errors[0] > errors[1] > errors[2] and errors[2] < 0.005, errors


def test_nastran_deck_reads_back_with_pyyeti_and_pynastran(body, tmp_path):
    import pandas as pd
    from pyyeti.nastran import bulk

    from femodal.rom.exchange.nastran import dof_index, write_nastran_dmig

    path = tmp_path / "wheel.bdf"
    write_nastran_dmig(body, path)
    index = dof_index(body)
    back = bulk.rddmig(str(path))
    for name, matrix in (
        ("kaax", body.stiffness_matrix),
        ("maax", body.mass_matrix),
        ("baax", body.damping_matrix),
    ):
        frame = back[name].reindex(
            index=pd.MultiIndex.from_tuples(index),
            columns=pd.MultiIndex.from_tuples(index),
            fill_value=0.0,
        )
        np.testing.assert_allclose(
            frame.to_numpy(), matrix, rtol=1e-9, atol=1e-12 * np.abs(matrix).max()
        )
    if not hasattr(np, "in1d"):  # pyNastran 1.4.1 still calls np.in1d, which NumPy 2.4 removed
        np.in1d = np.isin
    pynastran = pytest.importorskip(
        "pyNastran.bdf.bdf", reason="pyNastran is installed by .ci/run (it pins numpy < 2)"
    )
    # a complete SOL 103 deck: read without punch=True, its case control runs the DMIG
    deck = pynastran.read_bdf(str(path), debug=None, xref=False)
    assert deck.sol == 103 and "K2GG = 1.0*KAAX" in str(deck.case_control_deck)
    assert 1 in deck.methods
    assert sorted(deck.spoints) == [k for k, c in index if c == 0]
    np.testing.assert_allclose(deck.nodes[1].xyz, body.master_point_m)
    for name, matrix in (("KAAX", body.stiffness_matrix), ("MAAX", body.mass_matrix)):
        values, rows, cols = deck.dmig[name].get_matrix(is_sparse=False)
        pick = [index.index(tuple(rows[k])) for k in range(len(rows))]
        np.testing.assert_allclose(
            values, matrix[np.ix_(pick, pick)], rtol=1e-9, atol=1e-12 * np.abs(matrix).max()
        )


def test_nastran_include_file_is_bulk_data_only(body, tmp_path):
    from femodal.rom.exchange.nastran import write_nastran_dmig

    path = tmp_path / "wheel_bulk.bdf"
    write_nastran_dmig(body, path, include=True)
    text = path.read_text()
    assert "SOL 103" not in text and "BEGIN BULK" not in text and "ENDDATA" not in text
    assert "DMIG    KAAX" in text or "DMIG,KAAX" in text or "DMIG*   KAAX" in text


def _orthogonality(b, members, Phi, M):
    """Largest |cos| between expanded shapes (n_members, n_points, 3) under the scalar 3D mass M,
    for pairs of one (harmonic, member) and for the others; and the largest |modal mass - 1|."""
    G = sum(Phi[:, :, x] @ (M @ Phi[:, :, x].T) for x in range(3))
    d = np.sqrt(np.diag(G))
    C = np.abs(G / np.outer(d, d) - np.eye(len(members)))
    key = [(int(b.n[i]), m) for i, m in members]
    same = np.array([[key[a] == key[c] for c in range(len(key))] for a in range(len(key))])
    return C[same].max(), C[~same].max(), np.abs(d**2 - 1).max()


@pytest.mark.slow  # over 20 s on the 2-core CI machine
def test_revolved_wedges_expand_the_modes_exactly_at_theta_zero_and_orthogonally(example_basis):
    """The expanded shapes on the 18-node wedge ring (28 sectors, the default for n_max = 12).

    - at theta = 0 they are the section's (U_r, U_z) (S) and -U_theta (A);
    - the 3D mass matrix is assembled element by element from the wedges' own geometry (the
      Jacobian of the revolved 18-node map, no harmonic weight pi or 2 pi), with a 3-point
      Gauss-Lobatto rule in the angle: it gives the body's mass, centre and inertia to 1e-4 and
      couples no two angle rows;
    - under it all modes are mass-orthogonal to 1e-9 (measured 5e-11: the section solve's own
      orthogonality) and mass-normalised to 1e-4 (measured 5e-6);
    - under the consistent (Gauss) matrix modes of one harmonic are orthogonal only to the
      circumferential interpolation error of the quadratic line, about 1e-4, falling like
      (2 pi / n_theta)^4; other pairs stay orthogonal by the ring's symmetry.
    """
    from femodal.basis.revolve import (
        member_displacements,
        member_list,
        revolved_wedge18,
        ring_angles,
    )
    from femodal.fe.wedge import wedge_mass_matrix

    b = example_basis.take(np.flatnonzero(example_basis.f_hz < 4000.0))
    members = member_list(b)
    n_sec = len(b.nodes)
    consistent = {}
    for n_theta in (28, 56):
        points, cells = revolved_wedge18(b.nodes, b.triangles, n_theta)
        Phi = np.concatenate(
            [member_displacements(b, members, t) for t in ring_angles(n_theta)]
        ).transpose(2, 0, 1)
        rho = np.tile(b.element_properties[:, 2], n_theta)
        if n_theta == 28:
            M, volume = wedge_mass_matrix(points, cells, rho, rule="lobatto")
            pappus = section_inertia(b)
            assert np.all(volume > 0) and M.sum() == pytest.approx(pappus["mass_kg"], rel=1e-4)
            x, y, z = points.T
            zc = (M @ z).sum() / M.sum()
            assert zc == pytest.approx(pappus["centre_of_mass_m"][2], abs=1e-4 * 0.46)
            axial = x @ (M @ x) + y @ (M @ y)
            transverse = y @ (M @ y) + (z - zc) @ (M @ (z - zc))
            assert (transverse, transverse, axial) == pytest.approx(
                tuple(np.diag(pappus["inertia_kg_m2"])), rel=1e-4
            )
            coo = M.tocoo()
            assert np.all(coo.row // n_sec == coo.col // n_sec)
            for k, (i, m) in enumerate(members):
                U = b.shapes[i]
                expected = (
                    np.column_stack([U[:, 0], 0 * U[:, 1], U[:, 2]])
                    if m == "S"
                    else np.column_stack([0 * U[:, 0], -U[:, 1], 0 * U[:, 2]])
                )
                if b.n[i] == 0:
                    expected = np.column_stack([U[:, 0], U[:, 1], U[:, 2]])
                np.testing.assert_allclose(Phi[k, :n_sec], expected, atol=1e-14)
            same, other, normalisation = _orthogonality(b, members, Phi, M)
            assert same < 1e-9 and other < 1e-12 and normalisation < 1e-4
        M, _ = wedge_mass_matrix(points, cells, rho, rule="gauss")
        same, other, _ = _orthogonality(b, members, Phi, M)
        assert other < 1e-12
        consistent[n_theta] = same
    assert 1e-6 < consistent[28] < 1e-3 and consistent[28] / consistent[56] > 12  # (56 / 28)^4 = 16


def test_streamed_exudyn_body_file_equals_exudyns_own_construction(tmp_path):
    """write_exudyn_body streams the ring row by row and forms every floating-frame invariant from
    one Gram matrix; EXUDYN's own FEMinterface construction of the same ring (dense, three times
    the mode basis) gives the same arrays to 1e-12 of each one's largest entry."""
    pytest.importorskip("exudyn")
    from exudyn.FEM import ObjectFFRFreducedOrderInterface

    from femodal.rom.exchange.exudyn import exudyn_body, write_exudyn_body

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    basis = fm.solve_modal_basis(
        section, fm.mesh_section(section, fm.MeshSpec().scaled(2.0)), f_max_hz=2500.0, n_max=4
    )
    reference = exudyn_body(basis, n_theta=12).GetDictionary()
    write_exudyn_body(basis, tmp_path / "w.npz", n_theta=12)
    loaded = ObjectFFRFreducedOrderInterface()
    loaded.LoadFromFile(str(tmp_path / "w.npz"))
    streamed = loaded.GetDictionary()
    assert set(streamed) == set(reference)
    for key, value in reference.items():
        value, got = np.asarray(value), np.asarray(streamed[key])
        assert got.shape == value.shape, key
        if value.dtype.kind == "f" and value.size:
            assert np.abs(got - value).max() <= 1e-12 * np.abs(value).max(), key
        else:
            assert repr(got) == repr(value), key
    assert [f.name for f in tmp_path.iterdir()] == ["w.npz"]
    with np.load(tmp_path / "w.npz") as archive:  # femodal's node sets beside EXUDYN's arrays
        tread = archive["nodeSet_tread"]
    xyz = np.asarray(streamed["xRef"]).reshape(-1, 3)[tread]
    rz = np.column_stack([np.hypot(xyz[:, 0], xyz[:, 1]), xyz[:, 2]])
    np.testing.assert_allclose(
        rz, np.tile(basis.nodes[basis.node_set("tread")], (24, 1)), atol=1e-15
    )


def test_nastran_solid_model_reads_back_in_pynastran_with_the_wheels_mass(example_basis, tmp_path):
    """The deck's revolved solid (GRIDs, CPENTA15, MAT1, PSOLID, hub RBE2) read by pyNastran: node
    and element counts of the documented numbering, positive volumes, and pyNastran's own mass
    properties against Pappus: mass within 0.5 %, inertia within 2 % (pyNastran integrates the
    wedges with straight circumferential edges: at 28 angles the chords lose about
    (2 pi / 28)^2 / 6 of r^2), centre of mass within 0.1 mm."""
    from femodal.basis.revolve import default_angles
    from femodal.rom.exchange.nastran import (
        GEOMETRY_GRID,
        MASTER_GRID,
        RBE2_ID,
        revolved_geometry,
        write_nastran_dmig,
    )

    out = tmp_path / "wheel.bdf"
    geometry = revolved_geometry(example_basis, default_angles(example_basis.n_max))
    write_nastran_dmig(craig_bampton(example_basis), out, geometry=geometry)
    if not hasattr(np, "in1d"):
        np.in1d = np.isin
    reader = pytest.importorskip("pyNastran.bdf.bdf", reason="pyNastran is installed by .ci/run")
    from pyNastran.bdf.mesh_utils.mass_properties import mass_properties

    deck = reader.read_bdf(str(out), debug=None, xref=True)
    n_theta = 2 * example_basis.n_max + 4
    n_corners = len(np.unique(example_basis.triangles[:, :3]))
    assert len(deck.nodes) == 1 + n_theta * (len(example_basis.nodes) + n_corners)
    assert len(deck.elements) == n_theta * len(example_basis.triangles)
    assert all(
        e.type == "CPENTA" and len(e.node_ids) == 15 and e.Volume() > 0
        for e in list(deck.elements.values())[::97]
    )
    rbe2 = deck.rigid_elements[RBE2_ID]
    assert rbe2.gn == MASTER_GRID and len(rbe2.Gmi) == n_theta * (
        len(example_basis.interface_nodes)
        + np.isin(np.unique(example_basis.triangles[:, :3]), example_basis.interface_nodes).sum()
    )
    np.testing.assert_allclose(
        deck.nodes[GEOMETRY_GRID].xyz, [example_basis.nodes[0, 0], 0.0, example_basis.nodes[0, 1]]
    )
    mass, cg, inertia = mass_properties(deck)
    ref = section_inertia(example_basis)
    assert mass == pytest.approx(ref["mass_kg"], rel=0.005)
    np.testing.assert_allclose(cg, ref["centre_of_mass_m"], atol=1e-4)
    np.testing.assert_allclose(inertia[:3], np.diag(ref["inertia_kg_m2"]), rtol=0.02)
    assert example_basis.node_set_names == ("faces", "flange", "hub_bore", "tread")
    for sid, name in enumerate(example_basis.node_set_names, start=1):  # one SET1 per boundary part
        section = example_basis.nodes[example_basis.node_set(name)]
        ids = deck.sets[sid].ids
        xyz = np.array([deck.nodes[i].xyz for i in ids])
        rz = np.column_stack([np.hypot(xyz[:, 0], xyz[:, 1]), xyz[:, 2]])
        # on the part's nodes (8-character GRID fields)
        assert np.abs(rz[:, None] - section[None]).max(axis=2).min(axis=1).max() < 1e-8
        on_corners = np.isin(
            np.unique(example_basis.triangles[:, :3]), example_basis.node_set(name)
        ).sum()
        assert len(ids) == n_theta * (len(section) + on_corners)


def test_vectorised_skew_matrix_is_exudyns():
    exudyn = pytest.importorskip("exudyn.rigidBodyUtilities")
    from femodal.rom.exchange.exudyn import skew_matrix

    rng = np.random.default_rng(3)
    for v in (rng.normal(size=15), rng.normal(size=(15, 4))):
        assert np.array_equal(skew_matrix(v), exudyn.ComputeSkewMatrix(v))


def test_free_interface_body_keeps_the_free_modes_and_the_static_flexibility(body):
    """Free modes plus residual attachment modes (a change of coordinates within the body): its six
    rigid and first 20 flexible frequencies are the body's free ones (1e-9); below the first free
    frequency its master-node receptance equals the body's (1e-6) - without the residual
    attachment modes it would be off by far more."""
    from scipy.linalg import eigh

    from femodal.rom.free_interface import free_interface_body

    fi = free_interface_body(body, 20)
    f = np.sqrt(np.clip(eigh(fi.stiffness_matrix, fi.mass_matrix, eigvals_only=True), 0, None)) / (
        2 * np.pi
    )
    free = body.frequencies_hz("free")
    assert np.all(f[:6] < 1e-3)
    np.testing.assert_allclose(f[6:26], free[6:26], rtol=1e-9)
    np.testing.assert_allclose(fi.free_hz, free[6:26], rtol=1e-9)

    def receptance(M, K, C, f_hz):
        w = 2 * np.pi * f_hz
        return C @ np.linalg.solve(K - w**2 * M, C.T)

    cb = receptance(
        body.mass_matrix, body.stiffness_matrix, np.eye(len(body.mass_matrix))[:6], 150.0
    )
    with_residual = receptance(fi.mass_matrix, fi.stiffness_matrix, fi.master, 150.0)
    k = 6 + 20  # the same body without its residual attachment modes
    without = receptance(
        fi.mass_matrix[:k, :k], fi.stiffness_matrix[:k, :k], fi.master[:, :k], 150.0
    )
    scale = np.abs(cb).max()
    assert np.abs(with_residual - cb).max() < 1e-6 * scale
    assert np.abs(without - cb).max() > 100 * np.abs(with_residual - cb).max()
    with pytest.raises(fm.InputError, match="n_free"):
        free_interface_body(body, 0)
