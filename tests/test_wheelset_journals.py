"""The journals as a flexible body's interface (femodal.wheelset.journals, femodal.rom.craig_bampton
.journal_body): elastic constraint modes, the rigid-body invariants, the body with its masters
fixed and free against independent solves, and the Nastran deck."""

import dataclasses

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from femodal.fe.assemble import assemble_operators
from femodal.fe.mesh import mesh_section
from femodal.rom.craig_bampton import journal_body, section_inertia
from femodal.wheelset.design import build_wheelset_section


@pytest.fixture(scope="module")
def body(coarse_wheelset):
    return journal_body(coarse_wheelset[1].basis)


def test_the_constraint_modes_are_elastic_but_for_the_six_rigid_motions(coarse_wheelset):
    j = coarse_wheelset[1].basis.journals
    K = j.boundary_stiffness
    assert K.shape == (12, 12) and np.allclose(K, K.T, rtol=0, atol=1e-9 * np.abs(K).max())
    lam = np.linalg.eigvalsh(K)
    # six rigid-body motions of the two masters together cost nothing (to round-off); the six
    # relative ones bend, stretch and twist the axle between the bearings
    assert np.all(np.abs(lam[:6]) < 1e-9 * lam[-1])
    assert np.all(lam[6:] > 1e-4 * lam[-1])
    np.testing.assert_allclose(j.master_points_m[:, 2], [1.0, -1.0])


def test_the_body_has_the_wheelsets_mass_and_inertia(coarse_wheelset, body):
    exact = section_inertia(coarse_wheelset[1].basis)  # Pappus on the section, independent
    assert body.mass_kg == pytest.approx(exact["mass_kg"], rel=1e-9)
    np.testing.assert_allclose(body.centre_of_mass_m, exact["centre_of_mass_m"], atol=1e-9)
    np.testing.assert_allclose(body.inertia_kg_m2, exact["inertia_kg_m2"], rtol=1e-8, atol=1e-6)


def test_masters_fixed_give_the_fixed_journal_frequencies(body, coarse_wheelset):
    j = coarse_wheelset[1].basis.journals
    np.testing.assert_allclose(body.frequencies_hz("fixed"), np.sort(j.f_hz), rtol=1e-10)
    assert body.mass_matrix.shape == (12 + len(j.f_hz),) * 2


def _rigid_seat_frequencies(job, n: int, count: int) -> np.ndarray:
    """Harmonic n of the free wheelset with each bearing seat moving rigidly (multipoint
    constraints by a transformation, no Craig-Bampton): the body the masters-free reduction
    approximates, solved directly."""
    section = build_wheelset_section(job.design)
    mesh = mesh_section(section, job.mesh)
    ops = assemble_operators(mesh, section.materials, boundary="free")
    seats = {
        p: np.unique(ops.basis.get_dofs(mesh.boundaries[p]).flatten())
        for p in ("journal_right", "journal_left")
    }
    held = dataclasses.replace(ops, fixed_dofs=np.concatenate(list(seats.values())))
    r, z = mesh.nodes[:, 0], mesh.nodes[:, 1]
    columns = []
    for part, zc in zip(seats, (1.0, -1.0)):
        on = np.zeros(ops.basis.N)
        on[seats[part]] = 1.0
        dz = z - zc
        patterns = (
            {"Z": (0 * r, 0 * r, 1 + 0 * r), "RZ": (0 * r, r, 0 * r)}
            if n == 0
            else {"X": (1 + 0 * r, -1 - 0 * r, 0 * r), "RY": (dz, -dz, -r)}
        )
        for ur, ut, uz in patterns.values():
            u = np.zeros(ops.basis.N)
            for d, values in zip(ops.component_dofs, (ur, ut, uz)):
                u[d] = values
            columns.append(on * u)
    T = sp.hstack([held.constraint(n), sp.csr_matrix(np.array(columns).T)]).tocsc()
    K, M = (T.T @ A @ T for A in (ops.stiffness(n), ops.mass(n)))
    vals = sla.eigsh(
        K.tocsc(),
        k=count,
        M=M.tocsc(),
        sigma=-1e3,
        return_eigenvectors=False,
        v0=np.ones(K.shape[0]),
    )
    return np.sort(np.sqrt(np.clip(vals, 0, None)) / (2 * np.pi))


def test_masters_free_converge_to_the_wheelset_with_rigid_seats(body, coarse_wheelset, validation):
    job, result = coarse_wheelset
    free = body.frequencies_hz("free")
    # six rigid-body modes, no more: their eigenvalues are round-off of the reduced pencil
    # (measured 1.3e-3 Hz; 1e-2 Hz is an eigenvalue 2e-8 of the first elastic mode's at 66 Hz)
    assert np.all(free[:6] < 1e-2) and free[6] > 10.0
    fewer = journal_body(result.basis, f_max_hz=1500.0).frequencies_hz("free")[6:]
    # harmonic 1's bending modes and harmonic 0's axial and torsion modes below 1 kHz: with
    # fixed-interface modes to 2.5 kHz the reduction is within 0.5 % (measured 0.32 % on A1 and
    # 0.27 % on B3; 0.05 % on the default mesh with modes to 4.5 kHz), converging from above as
    # modes are added
    for n in (0, 1):
        exact = _rigid_seat_frequencies(job, n, 16)
        exact = exact[(exact > 1.0) & (exact < 1000.0)]
        error, coarser = (
            np.array([f[np.argmin(np.abs(f - x))] for x in exact]) / exact - 1
            for f in (free[6:], fewer)
        )
        assert np.all(error > -1e-6) and np.all(error < 5e-3), (n, exact, error)
        assert np.all(coarser >= error - 1e-9)
        validation(
            "journal-body",
            f"n = {n}: masters free vs rigid-seat FE, worst below 1 kHz",
            1.0,
            1 + float(np.abs(error).max()),
            0.005,
            "the same wheelset solved with rigid seats by multipoint constraints",
        )


def test_rigid_seats_only_stiffen_the_free_wheelset(body, coarse_wheelset, validation):
    """Rigid seats are constraints: every frequency of the masters-free body lies at or above
    the free-free wheelset's of the same rank (Rayleigh's minimax), and the axle's bending
    modes move most."""
    basis = coarse_wheelset[1].basis
    members = np.sort(np.repeat(basis.f_hz, np.where(basis.n == 0, 1, 2)))
    band = members < 2000.0
    cb = body.frequencies_hz("free")[: band.sum()]
    rise = cb[6:] / members[band][6:] - 1
    assert np.all(rise > -1e-4)
    b2 = basis.f_hz[basis.index("B2")]
    near = body.frequencies_hz("free")
    measured = near[np.argmin(np.abs(near - b2 * 1.01))]
    validation(
        "journal-body",
        "B2: masters free (rigid seats) vs free-free wheelset",
        b2,
        measured,
        "reported",
        "femodal wheelset, free-free",
    )


def test_the_nastran_deck_holds_both_masters_and_reads_back(coarse_wheelset, body, tmp_path):
    from femodal.rom.exchange.nastran import (
        MASTER_GRID,
        RBE2_ID,
        dof_index,
        revolved_geometry,
        write_nastran_dmig,
    )

    if not hasattr(np, "in1d"):  # pyNastran 1.4.1 still calls np.in1d, which NumPy 2.4 removed
        np.in1d = np.isin
    reader = pytest.importorskip("pyNastran.bdf.bdf", reason="pyNastran is installed by .ci/run")

    basis = coarse_wheelset[1].basis
    path = tmp_path / "ws.bdf"
    write_nastran_dmig(body, path, geometry=revolved_geometry(basis, 8, "journals"))
    model = reader.read_bdf(str(path), debug=None, xref=False)
    assert model.nodes[MASTER_GRID].xyz[2] == pytest.approx(1.0)
    assert model.nodes[MASTER_GRID + 1].xyz[2] == pytest.approx(-1.0)
    rbe = [model.rigid_elements[RBE2_ID + k] for k in range(2)]
    assert [e.gn for e in rbe] == [MASTER_GRID, MASTER_GRID + 1]
    seat_z = [np.mean([model.nodes[g].xyz[2] for g in e.Gmi]) for e in rbe]
    assert seat_z[0] > 0.9 and seat_z[1] < -0.9
    index = dof_index(body)
    assert index[:12] == [(MASTER_GRID + k, c) for k in range(2) for c in range(1, 7)]
    for name, matrix in (("KAAX", body.stiffness_matrix), ("MAAX", body.mass_matrix)):
        values, rows, cols = model.dmig[name].get_matrix(is_sparse=False)
        pick = [index.index(tuple(rows[k])) for k in range(len(rows))]
        np.testing.assert_allclose(
            values, matrix[np.ix_(pick, pick)], rtol=1e-9, atol=1e-12 * np.abs(matrix).max()
        )


@pytest.mark.slow
def test_the_exudyn_body_on_axle_box_springs_matches_femodals(coarse_wheelset, tmp_path):
    """The shipped example: EXUDYN's eigenvalue analysis of the exported wheelset hung on a
    spring at each bearing seat, against femodal's journal body on the same springs (bounce,
    pitch, axial on the springs, then the elastic modes): within 1e-5 measured, 1e-4 asked."""
    pytest.importorskip("exudyn")
    import runpy
    from pathlib import Path

    from femodal.basis.files import save_basis
    from femodal.rom.exchange.exudyn import write_exudyn_body

    save_basis(coarse_wheelset[1].basis, tmp_path / "basis.h5")
    write_exudyn_body(coarse_wheelset[1].basis, tmp_path / "ws.npz", interface="journals")
    example = runpy.run_path(
        str(Path(__file__).resolve().parents[1] / "examples" / "exudyn_wheelset.py")
    )
    assert example["main"](str(tmp_path / "ws.npz"), str(tmp_path / "basis.h5")) < 1e-4
    springs = example["femodal_frequencies"](str(tmp_path / "ws.npz"), str(tmp_path / "basis.h5"))
    # bounce and sway on 2 x 1.2 MN/m and the axial mode on 2 x 5 MN/m: the rigid-body values,
    # the axle's flexibility lowering them by under 1 % (0.6 % for the bounce, whose B1 lies only
    # ten times higher)
    mass = section_inertia(coarse_wheelset[1].basis)["mass_kg"]
    rigid = np.sqrt(np.array([2.4e6, 2.4e6, 1e7]) / mass) / (2 * np.pi)
    np.testing.assert_allclose(springs[[1, 2, 5]], rigid, rtol=1e-2)


def test_the_op4_of_the_journal_body_reads_back_with_pyyeti(coarse_wheelset, body, tmp_path):
    from pyyeti.nastran import op4

    from femodal.rom.exchange.op4 import write_op4

    write_op4(body, tmp_path / "ws.op4")
    back = op4.read(str(tmp_path / "ws.op4"))
    for name, matrix in (("kaax", body.stiffness_matrix), ("maax", body.mass_matrix)):
        np.testing.assert_allclose(
            back[name], matrix, rtol=1e-12, atol=1e-14 * np.abs(matrix).max()
        )


@pytest.fixture(scope="module")
def distributing():
    """The coarse example wheelset to 2.5 kHz, n <= 3, its seats distributing (RBE3)."""
    from femodal.fe.mesh import MeshSpec
    from femodal.wheelset.job import WheelsetJob

    job = WheelsetJob(
        mesh=MeshSpec(size_m=0.03, tread_size_m=0.012),
        f_max_hz=2500.0,
        n_max=3,
        seat="distributing",
    )
    return job, job.solve().basis


def test_distributing_seats_free_the_body_to_the_free_free_wheelset(distributing, validation):
    """Distributing seats add no stiffness: with the masters free the body has six rigid-body
    zeros and then the free-free wheelset's frequencies, approached from above (Rayleigh: the
    reduction's space lies in the full one). Fixed-interface modes to 2.5 kHz give 0.28 % at
    worst below 1.5 kHz (rigid seats: 3.2 %); on the default mesh with modes to 4.5 kHz, 0.28 %
    below 3 kHz (the guide). Held to 0.5 %, the issue's criterion."""
    _check_free_free(
        distributing[1],
        1500.0,
        validation,
        "distributing seats, masters free vs the free-free wheelset, worst below 1.5 kHz",
    )


def _check_free_free(basis, f_below_hz: float, validation, quantity: str) -> None:
    """Masters free: six rigid-body zeros, then the free-free wheelset's frequencies below
    ``f_below_hz`` from above and within 0.5 %; recorded for the validation page."""
    free = journal_body(basis).frequencies_hz("free")
    members = np.sort(np.repeat(basis.f_hz, np.where(basis.n == 0, 1, 2)))
    band = members < f_below_hz
    assert np.all(free[:6] < 1e-2) and free[6] > 10.0
    rise = free[: band.sum()][6:] / members[band][6:] - 1
    assert np.all(rise > -1e-6) and np.all(rise < 5e-3), rise
    validation(
        "journal-body",
        quantity,
        1.0,
        1 + float(np.abs(rise).max()),
        0.005,
        "the free-free wheelset solved whole (same mesh)",
    )


def test_the_distributing_masters_are_the_seats_mean_motion(distributing):
    """Each constraint mode moves its own master by one unit (its seat's weighted mean rigid
    motion) and the other master not at all; every fixed-interface mode leaves both means at
    rest (the constraints G u = 0 by elimination, to round-off)."""
    from femodal.wheelset.journals import JOURNALS, MASTER_DOFS, distributing_rows, master_patterns

    job, basis = distributing
    section = build_wheelset_section(job.design)
    section_mesh = mesh_section(section, job.mesh)
    ops = assemble_operators(section_mesh, section.materials, boundary="free")
    j = basis.journals
    assert j.seat == "distributing"
    rows = [distributing_rows(ops, section_mesh, p, z) for p, z in zip(JOURNALS, (1.0, -1.0))]

    def dofs(shape):  # (n_nodes, 3) section amplitudes -> a dof vector
        u = np.zeros(ops.basis.N)
        for k, d in enumerate(ops.component_dofs):
            u[np.asarray(d)] = shape[:, k]
        return u

    means = {n: np.vstack([r[n] for r in rows]) for n in (0, 1)}
    patterns = master_patterns(section_mesh.nodes, 0.0)
    for c, shape in enumerate(j.constraint_shapes):
        master, name = divmod(c, 6)
        n, member, _ = patterns[MASTER_DOFS[name]]
        got = means[n] @ dofs(shape)
        # the row of this DOF: (Z, RZ) or (X, RY); Y is X's and RX is -RY's (A member)
        row = {"Z": 0, "RZ": 1, "X": 0, "Y": 0, "RY": 1, "RX": 1}[MASTER_DOFS[name]]
        want = np.zeros(4)
        want[2 * master + row] = -1.0 if MASTER_DOFS[name] == "RX" else 1.0
        np.testing.assert_allclose(got, want, atol=1e-9)
    for e, shape in enumerate(j.entry_shapes):
        n = int(j.n[np.flatnonzero(j.entry == e)[0]])
        if n <= 1:
            assert np.abs(means[n] @ dofs(shape)).max() < 1e-9 * np.abs(shape).max()


def test_distributing_seats_write_rbe3s_and_read_back(distributing, tmp_path):
    from femodal.basis.files import load_basis, save_basis
    from femodal.rom.exchange.nastran import RBE2_ID, revolved_geometry, write_nastran_dmig

    if not hasattr(np, "in1d"):
        np.in1d = np.isin
    reader = pytest.importorskip("pyNastran.bdf.bdf", reason="pyNastran is installed by .ci/run")
    _, basis = distributing
    save_basis(basis, tmp_path / "basis.h5")
    assert load_basis(tmp_path / "basis.h5").journals.seat == "distributing"
    path = tmp_path / "ws.bdf"
    write_nastran_dmig(journal_body(basis), path, geometry=revolved_geometry(basis, 8, "journals"))
    model = reader.read_bdf(str(path), debug=None, xref=False)
    assert [model.rigid_elements[RBE2_ID + k].type for k in range(2)] == ["RBE3", "RBE3"]


def test_the_free_interface_journal_body_keeps_its_free_modes_and_flexibility(body):
    """The free-interface form of the two-journal body (six rigid-body motions, 20 free modes,
    twelve residual attachment modes): its frequencies are the body's free ones (1e-9), and at
    40 Hz, below the first elastic mode (66 Hz), the receptance between the twelve master DOFs
    is the body's (1e-6 of its largest entry); without the residual modes it is far off."""
    from scipy.linalg import eigh

    from femodal.rom.free_interface import free_interface_body

    fi = free_interface_body(body, 20)
    f = np.sqrt(np.clip(eigh(fi.stiffness_matrix, fi.mass_matrix, eigvals_only=True), 0, None))
    f /= 2 * np.pi
    free = body.frequencies_hz("free")
    assert np.all(f[:6] < 1e-2) and fi.master.shape[0] == 12
    np.testing.assert_allclose(f[6:26], free[6:26], rtol=1e-9)

    def receptance(M, K, C, w):
        return C @ np.linalg.solve(K - w**2 * M, C.T)

    w = 2 * np.pi * 40.0
    cb = receptance(body.mass_matrix, body.stiffness_matrix, np.eye(len(body.mass_matrix))[:12], w)
    with_residual = receptance(fi.mass_matrix, fi.stiffness_matrix, fi.master, w)
    k = 6 + 20
    without = receptance(fi.mass_matrix[:k, :k], fi.stiffness_matrix[:k, :k], fi.master[:, :k], w)
    error = np.abs(with_residual - cb).max()
    assert error < 1e-6 * np.abs(cb).max()
    assert np.abs(without - cb).max() > 100 * error


@pytest.mark.slow  # the example's mesh and band: a 7 s solve
def test_on_the_example_distributing_seats_hold_the_free_free_wheelset_to_half_a_percent(
    validation,
):
    """The issue's criterion on the example wheelset (default mesh), fixed-interface modes to
    4.5 kHz: with the masters free, six zeros and then every frequency below 3 kHz within 0.5 %
    of the free-free wheelset's, from above (measured 0.28 % at worst, 0.02 % on average)."""
    from femodal.wheelset.job import WheelsetJob

    basis = WheelsetJob(f_max_hz=4500.0, n_max=8, seat="distributing").solve().basis
    _check_free_free(
        basis,
        3000.0,
        validation,
        "distributing seats on the example, masters free vs free-free, worst below 3 kHz",
    )
