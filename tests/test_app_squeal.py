"""femodal squeal (femodal.app.squeal): the example, options, two contacts, bad jobs."""

import json
from pathlib import Path

import numpy as np
import pytest

from femodal.app.cli import main


def test_squeal_example_finds_the_falling_friction_doublets(basis_file, tmp_path, capsys):
    assert main(["squeal", "--example", "--basis", str(basis_file), "--out", str(tmp_path)]) == 0
    result = json.loads((tmp_path / "squeal.json").read_text())
    cea = result["cea"]["unstable"]
    assert cea and all(u["mechanism"] == "falling friction" for u in cea)
    assert any(list(u["wheel_participation"])[0] == "(2,0)" for u in cea)
    nyq = [u["f_hz"] for u in result["nyquist"]["unstable"]]
    for u in cea:
        assert min(abs(f / u["f_hz"] - 1) for f in nyq) < 0.01
    assert "unstable frequencies" in capsys.readouterr().out


def test_squeal_bad_job(tmp_path, capsys):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("[friction]\nlaw = 'coulomb'\n")
    assert main(["squeal", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert "constant" in capsys.readouterr().err and not (tmp_path / "o").exists()
    cfg.write_text("[[contacts]]\nsemi_axes_m = [6.1, 4.1]\n[wheel]\nbasis = 'nowhere.h5'\n")
    assert main(["squeal", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert "semi_axes_m" in capsys.readouterr().err


def test_squeal_two_mode_and_time_domain_options(basis_file, tmp_path, capsys):
    assert (
        main(
            [
                "squeal",
                "--example",
                "--basis",
                str(basis_file),
                "--out",
                str(tmp_path),
                "--two-mode",
                "(6,0)",
                "(3,2)",
                "--time-domain",
                "0.01",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert (
        "two-mode (6,0) + (3,2), mu negative: unstable from |mu| = 0.3" in out
        and "time domain:" in out
    )
    for name in ("nyquist.png", "two_mode_map.svg", "time_history.png"):
        assert (tmp_path / "figures" / name).exists(), name
    result = json.loads((tmp_path / "squeal.json").read_text())
    assert result["two_mode"]["critical"]["negative"]["mu"] == pytest.approx(0.344, abs=0.001)
    assert (
        result["time_domain"]["t_end_s"] == 0.01
        and result["time_domain"]["contact_loss_fraction"] == 0.0
    )


def test_squeal_with_tread_and_flange_contacts(basis_file, tmp_path):
    """The shipped two-contact example: both contacts enter the loop; squeal of high-n axial
    modes."""
    from pathlib import Path

    config = Path(__file__).resolve().parents[1] / "examples" / "squeal_two_contacts.toml"
    assert (
        main(["squeal", str(config), "--basis", str(basis_file), "--out", str(tmp_path), "--quiet"])
        == 0
    )
    result = json.loads((tmp_path / "squeal.json").read_text())
    assert [c["name"] for c in result["contacts"]] == ["tread", "flange"]
    assert result["cea"]["contacts"] == ["tread", "flange"]
    unstable = result["cea"]["unstable"]
    assert any(list(u["wheel_participation"])[0] == "(7,0)" for u in unstable)
    nyq = [u["f_hz"] for u in result["nyquist"]["unstable"]]
    for u in unstable:
        assert min(abs(f / u["f_hz"] - 1) for f in nyq) < 0.01


def test_contacts_from_profiles_follow_the_wheel_profile(tmp_path):
    """[contact] from_profiles: the shipped worn wheel meets the rail elsewhere and at another
    angle than S1002 at the same lateral shift; its squeal job takes its own contact (position on
    the section's boundary, angle, Hertz stiffness), and the result differs from the same worn
    wheel analysed with S1002's contact. A profile that is not the meshed one is refused."""
    import dataclasses
    from pathlib import Path

    from femodal.app.jobs.wheel import parse_job
    from femodal.errors import InputError
    from femodal.rom import ProfileContactInput, SquealScenario

    worn_file = str(
        Path(__file__).resolve().parents[1] / "meshes" / "profiles" / "worn_high_mileage.prw"
    )
    bases = {}
    for name, profile, ref in (("new", "S1002", 0.0), ("worn", worn_file, 0.07)):
        job = parse_job(
            {
                "wheel": {"profile": profile, "profile_reference_y_m": ref},
                "mesh": {"size_m": 0.02, "tread_size_m": 0.005},
                "solve": {"f_max_hz": 5000.0, "n_max": 6},
            }
        )
        bases[name] = (job.run(), profile, ref)
    shift = 0.003
    resolved = {}
    for name, (basis, profile, ref) in bases.items():
        job = SquealScenario(
            contact=ProfileContactInput(
                from_profiles=True,
                profile=profile,
                profile_reference_y_m=ref,
                lateral_shift_m=shift,
            )
        )
        resolved[name] = job.resolved(basis)
    new, worn = resolved["new"].contacts[0], resolved["worn"].contacts[0]
    assert (
        abs(new.point_rz[1] - worn.point_rz[1]) > 1e-3
        or abs(new.contact_angle_deg - worn.contact_angle_deg) > 0.5
    )
    worn_basis = bases["worn"][0]
    own = resolved["worn"].run(worn_basis)
    typed = dataclasses.replace(
        resolved["worn"],
        contact=ProfileContactInput(),
        contacts=(dataclasses.replace(new, point_rz=None),),
    )
    with_new_contact = typed.run(worn_basis)
    assert own.contacts[0].point_rz == worn.point_rz

    def in_band(result):  # the oscillating roots below 6 kHz, sorted
        s = result.cea.eigenvalues
        return np.sort_complex(s[(s.imag > 0) & (s.imag < 2 * np.pi * 6000.0)])

    a, b = in_band(own), in_band(with_new_contact)
    assert len(a) == len(b) and np.abs(a - b).max() > 1e-4 * np.abs(a).max()
    mismatched = SquealScenario(
        contact=ProfileContactInput(
            from_profiles=True, profile=worn_file, profile_reference_y_m=0.07
        )
    )
    with pytest.raises(InputError, match="meshed boundary"):
        mismatched.run(bases["new"][0])


def test_mode_table_route_equals_the_basis_route_and_the_two_mode_model(basis_file, tmp_path):
    """Two modes of the example wheel written as a table by femodal itself: femodal squeal on the
    table, the same job on the basis, and the Python TwoModeModel give one critical friction
    (1e-9)."""
    from femodal.basis.files import load_basis
    from femodal.rom.squeal import TwoModeModel, modes_from_basis

    table = tmp_path / "modes.toml"
    assert (
        main(
            [
                "export",
                str(basis_file),
                "--to",
                "toml",
                "--labels",
                "(6,0)",
                "(3,2)",
                "--out",
                str(table),
            ]
        )
        == 0
    )
    head = (
        '[wheel]\nside = "right"\nf_min_hz = 3000.0\nf_max_hz = 4200.0\n[rail]\nmodel = '
        '"rigid"\n[friction]\n'
        'law = "constant"\n[[contacts]]\nname = "tread"\ncontact_angle_deg = '
        "-1.5\nk_hertz_n_per_m = 1.12e9\n"
    )
    (tmp_path / "table.toml").write_text(head + table.read_text().split("\n", 1)[1])
    (tmp_path / "basis.toml").write_text(
        head.replace("[wheel]\n", f'[wheel]\nbasis = "{basis_file}"\n')
    )
    results = {}
    for name in ("table", "basis"):
        assert (
            main(
                [
                    "squeal",
                    str(tmp_path / f"{name}.toml"),
                    "--two-mode",
                    "(6,0)",
                    "(3,2)",
                    "--out",
                    str(tmp_path / name),
                    "--quiet",
                ]
            )
            == 0
        )
        results[name] = json.loads((tmp_path / name / "squeal.json").read_text())["two_mode"][
            "critical"
        ]["negative"]
    python = TwoModeModel(
        modes_from_basis(load_basis(basis_file), ["(6,0)", "(3,2)"]), 1.12e9
    ).critical_friction(-1.5)
    assert results["table"]["mu"] == pytest.approx(results["basis"]["mu"], rel=1e-9)
    assert results["table"]["mu"] == pytest.approx(python.mu, rel=1e-9) and python.sign == -1.0


def test_a_table_mirrors_to_the_other_side(example_basis):
    """mirror_side turns the right wheel's table into the left's: the same as the basis's left
    shapes."""
    from femodal.basis.mobility import contact_shapes
    from femodal.rom.tabulated import TABLE_DIRECTIONS, TabulatedMode, mirror_side

    i = example_basis.index("(4,0)")
    psi = {s: contact_shapes(example_basis, s)[i] for s in ("right", "left")}
    right = TabulatedMode(
        label="(4,0)",
        f_hz=1.0,
        damping=0.0,
        shapes={"tread": {d: psi["right"][d - 1] for d in TABLE_DIRECTIONS}},
    )
    (left,) = mirror_side([right])
    assert left.side == "left"
    np.testing.assert_allclose(
        [left.shapes["tread"][d] for d in TABLE_DIRECTIONS], psi["left"], atol=1e-14
    )


def test_measured_modes_from_a_uff_calibrate_the_squeal_job(basis_file, tmp_path, capsys):
    """A measured-mode UFF made here: the exported (2,0) and (3,0) shapes with frequencies 2 % up
    and damping 5e-4. The squeal job pairs them by MAC, runs on the calibrated basis, and the
    falling-friction roots of (2,0) move up with its measured frequency."""
    import pyuff

    uff = tmp_path / "wheel.uff"
    assert main(["export", str(basis_file), "--to", "uff", "--out", str(uff)]) == 0
    measured = tmp_path / "measured.uff"
    sets = pyuff.UFF(str(uff)).read_sets()
    keep = []
    for s in sets:
        if s["type"] == 55 and s["id1"].split()[1] in ("(2,0)", "(3,0)"):
            s["freq"] *= 1.02
            s["modal_damp_vis"] = 5e-4
            keep.append(s)
    assert len(keep) == 4  # two members each
    pyuff.UFF(str(measured)).write_sets(keep, mode="overwrite")
    job = (
        Path(__file__).resolve().parents[1] / "examples" / "squeal_measured_modes.toml"
    ).read_text()
    (tmp_path / "job.toml").write_text(
        job.replace('"../out/example/measured.uff"', '"measured.uff"')
    )
    assert (
        main(
            [
                "squeal",
                str(tmp_path / "job.toml"),
                "--basis",
                str(basis_file),
                "--out",
                str(tmp_path / "cal"),
            ]
        )
        == 0
    )
    assert "calibrated with" in capsys.readouterr().out
    result = json.loads((tmp_path / "cal" / "squeal.json").read_text())
    labels = sorted(c["label"] for c in result["calibration"])
    assert labels == ["(2,0)", "(3,0)"] and all(
        c["mac"] > 0.99 and c["df"] == pytest.approx(0.02, abs=1e-5) for c in result["calibration"]
    )
    (tmp_path / "plain.toml").write_text(job.replace('ema = "../out/example/measured.uff"\n', ""))
    assert (
        main(
            [
                "squeal",
                str(tmp_path / "plain.toml"),
                "--basis",
                str(basis_file),
                "--out",
                str(tmp_path / "fe"),
                "--quiet",
            ]
        )
        == 0
    )
    plain = json.loads((tmp_path / "fe" / "squeal.json").read_text())

    def roots(r, label):
        return sorted(
            u["f_hz"] for u in r["cea"]["unstable"] if list(u["wheel_participation"])[0] == label
        )

    # the (2,0) doublet's falling-friction roots move up with the measured frequency; the (3,0)
    # roots, five times more damped as measured than the FE default, are gone
    assert len(roots(result, "(2,0)")) == 2
    np.testing.assert_allclose(
        np.divide(roots(result, "(2,0)"), roots(plain, "(2,0)")), 1.02, atol=0.002
    )
    assert roots(plain, "(3,0)") and not roots(result, "(3,0)")


def test_measured_modes_bad_input_gives_one_line_and_no_output(basis_file, tmp_path, capsys):
    job = tmp_path / "job.toml"
    job.write_text('[wheel]\nema = "missing.uff"\n')
    assert main(["squeal", str(job), "--basis", str(basis_file), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "[wheel] ema" in err and "no such file" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()
    job.write_text(
        '[wheel]\nema = "m.csv"\n[[wheel.modes]]\nlabel = "(2,0)"\nf_hz = 300.0\ndamping = 0.001\n'
    )
    assert main(["squeal", str(job), "--out", str(tmp_path / "o")]) == 2
    assert "ema" in capsys.readouterr().err and not (tmp_path / "o").exists()


@pytest.mark.parametrize("case", ["tread (Case 1)", "flange (Case 5)"])
def test_inner_wheel_of_a_left_hand_curve_maps_onto_the_right_wheel_frame(basis_file, case):
    """The thesis's Case 1 is the inner (left) wheel of the leading axle in a left-hand curve at
    the tread; Case 5 the same wheel in flange contact. In femodal's frame the left wheel has
    alpha > 0 and l2 > 0 towards the flange, and a left-hand curve gives gamma2 > 0. Mirrored
    (right wheel, alpha, l2 and gamma2 negated, shapes by mirror rules) it is the same physical
    problem: the same unstable roots."""
    from femodal.app.jobs.squeal import parse_squeal_job
    from femodal.basis.files import load_basis

    basis = load_basis(basis_file)
    angle, offset = (1.5, 0.002) if case.startswith("tread") else (70.0, 0.02)

    def job(side, sign):
        return parse_squeal_job(
            {
                "wheel": {"side": side, "f_min_hz": 300.0, "f_max_hz": 5000.0},
                "contacts": [
                    {
                        "name": "contact",
                        "contact_angle_deg": sign * angle,
                        "offset_m": [0.0, sign * offset, 0.0],
                        "creepage": [0.0, sign * 0.025, 0.0],
                    }
                ],
            }
        )

    left, right = (job(side, sign).run(basis) for side, sign in (("left", 1.0), ("right", -1.0)))
    roots = [sorted((u.f_hz, u.growth_rate) for u in r.cea.unstable) for r in (left, right)]
    assert roots[0], "the case must be unstable for the check to mean something"
    np.testing.assert_allclose(roots[0], roots[1], rtol=1e-9)


@pytest.fixture(scope="module")
def waveguide_rail_file(tmp_path_factory):
    from reference_helpers import COARSE_RAIL_MESH, RAIL_PAD

    from femodal.rail import RailSolve, save_rail_result, solve_rail
    from femodal.rail.section import RailSpec

    result = solve_rail(
        RailSpec(pad=RAIL_PAD, response_y_m=(0.0, 0.0185)),
        COARSE_RAIL_MESH,
        RailSolve(f_min_hz=40.0, f_max_hz=6000.0, n_frequencies=150),
    )
    folder = tmp_path_factory.mktemp("safe")
    save_rail_result(result, folder)
    return folder / "rail.h5", result


def _safe_job(tmp_path, basis_file, rail_h5, contacts, cross_terms=True):
    text = (
        f'[wheel]\nbasis = "{basis_file}"\nf_min_hz = 200.0\nf_max_hz = 5000.0\n[rail]\nmodel = '
        f'"safe"\nfile = "{rail_h5}"\n'
        f"cross_terms = {'true' if cross_terms else 'false'}\n"
    )
    for name, offset, angle in contacts:
        text += (
            f'[[contacts]]\nname = "{name}"\noffset_m = [0.0, {offset}, 0.0]\ncontact_angle_deg = '
            f"{angle}\n"
        )
    path = tmp_path / f"safe_{len(contacts)}_{cross_terms}.toml"
    path.write_text(text)
    return path


@pytest.mark.slow  # over 20 s on the 2-core CI machine
def test_waveguide_rail_in_the_loop_keeps_cross_and_transfer_terms(
    basis_file, waveguide_rail_file, tmp_path
):
    """[rail] model = "safe": the rail at two contacts of one wheel (head centre and 18.5 mm towards
    the flange of the right wheel) from the waveguide's matrix. Its mobility at the contacts is the
    waveguide's, turned to each contact frame: the lateral-vertical term of the off-centre contact
    and the transfer terms between the contacts are there, the centre's lateral-vertical term is
    zero, and cross_terms = false removes them. CEA and Nyquist run on it."""
    from femodal.app.jobs.squeal import load_squeal_job

    rail_h5, result = waveguide_rail_file
    contacts = [("tread", 0.0, 0.0), ("off", -0.0185, 0.0)]
    job = load_squeal_job(_safe_job(tmp_path, basis_file, rail_h5, contacts))
    from femodal.basis.files import load_basis

    basis = load_basis(basis_file)
    _, _, rail, notes = job.coupled_models(basis)
    band = (result.f_hz >= 100.0) & (result.f_hz <= 5000.0)
    f = result.f_hz[band]
    Y = rail.mobility(f)
    names = list(rail.outputs)
    i = {n: names.index(n) for n in names}
    T = result.transfer[band]
    # rms over 100 Hz - 5 kHz within 2.5 dB on this coarse test rail (1 dB on the example rail,
    # tests/test_rom_rail_mimo.py);
    # rail axes: z z at the centre, y z off centre (mirrored: e2 = -y), z z transfer (e3 = -z)
    for model, rail_value in (
        (Y[:, i["tread.3"], i["tread.3"]], T[:, 2, 2]),
        (Y[:, i["off.2"], i["off.3"]], T[:, 4, 5]),
        (Y[:, i["tread.3"], i["off.3"]], T[:, 2, 5]),
    ):
        assert np.sqrt(np.mean((20 * np.log10(np.abs(model) / np.abs(rail_value))) ** 2)) < 2.5
    assert np.all(Y[:, i["tread.2"], i["tread.3"]] == 0) and "dB rms" in notes[1]
    plain = load_squeal_job(_safe_job(tmp_path, basis_file, rail_h5, contacts, cross_terms=False))
    Yd = plain.coupled_models(basis)[2].mobility(f[::10])
    assert np.all(Yd[:, i["off.2"], i["off.3"]] == 0) and np.all(
        Yd[:, i["tread.3"], i["off.3"]] == 0
    )
    result_full = job.run(basis)
    assert result_full.nyquist is not None and result_full.cea is not None


def test_waveguide_rail_bad_inputs_exit_2_with_one_line(
    basis_file, waveguide_rail_file, tmp_path, capsys
):
    import shutil

    import h5py

    rail_h5, _ = waveguide_rail_file
    future = tmp_path / "future.h5"
    shutil.copy(rail_h5, future)
    with h5py.File(future, "a") as h:
        h.attrs["schema_version"] = 99
    cases = [
        ('[rail]\nmodel = "safe"\n', "needs file"),
        (f'[rail]\nmodel = "ding"\nfile = "{rail_h5}"\n', "goes with model = 'safe'"),
        (
            f'[rail]\nmodel = "safe"\nfile = "{rail_h5}"\n[[contacts]]\nname = "t"\noffset_m '
            f"= [0.0, -0.01, 0.0]\n",
            "no rail.h5 response point",
        ),
        (f'[rail]\nmodel = "safe"\nfile = "{basis_file}"\n', "rail file"),
        (f'[rail]\nmodel = "safe"\nfile = "{future}"\n', "schema"),
    ]
    for k, (text, word) in enumerate(cases):
        job = tmp_path / f"bad{k}.toml"
        job.write_text(f'[wheel]\nbasis = "{basis_file}"\n' + text)
        assert main(["squeal", str(job), "--out", str(tmp_path / f"o{k}")]) == 2
        err = capsys.readouterr().err
        assert word in err and len(err.strip().splitlines()) == 1, err
        assert not (tmp_path / f"o{k}").exists()


def test_a_hollow_worn_wheels_contact_from_the_profiles_lies_on_its_meshed_tread():
    """The basis's contact node of a hollow-worn wheel lies at the bottom of the hollow; the
    scenario rebuilds the tread from the design's tape-circle radius, one hollow deep (it had
    hollowed the worn radius again: the contact lay 1.9 mm off the mesh and boundary_psi
    refused it). Within the 25 um the boundary search allows."""
    from femodal.app.jobs.wheel import parse_job
    from femodal.basis.boundary import locate_on_boundary
    from femodal.rom import ProfileContactInput, SquealScenario
    from femodal.rom.wheel_rom import point_shapes

    worn = {"nominal_radius_m": 0.46, "hollow_depth_m": 0.002}
    basis = parse_job(
        {
            "wheel": worn,
            "mesh": {"size_m": 0.03, "tread_size_m": 0.008},
            "solve": {"f_max_hz": 2000.0, "n_max": 2},
        }
    ).run()
    scenario = SquealScenario(
        contact=ProfileContactInput(from_profiles=True, hollow_depth_m=0.002, lateral_shift_m=0.002)
    )
    contact = scenario.resolved(basis).contacts[0]
    assert locate_on_boundary(basis, contact.point_rz, 25e-6) is not None
    assert point_shapes(basis, contact).shape == (basis.n_modes, 6)
