"""Every command refuses bad input the same way: exit 2, one line on stderr naming the field,
nothing written, and an earlier run's output in the same folder left byte-identical (no
temporary folders either). Interrupted commands (SIGINT, SIGTERM) leave the same state."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from sample_jobs import COARSE_WHEEL as WHEEL
from sample_jobs import STUDY_BASE

from femodal.app.cli import main
from femodal.app.validate import KINDS as VALIDATE_KINDS

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"

RAIL = """
[rail]
outline = "60E1"
[pad]
stiffness_per_pad_n_per_m = 100e6
spacing_m = 0.6
[solve]
n_frequencies = 4
"""
SQUEAL = """
[wheel]
basis = "{basis}"
"""
STUDY = (
    """
[study]
kind = "screening"
n_variants = 0
"""
    + STUDY_BASE
    + """[[sweep]]
parameter = "web_thickness_m"
values = [0.02, 0.025, -0.03, 0.03]
"""
)


def _edit(text: str, old: str, new: str) -> str:
    assert old in text
    return text.replace(old, new)


# (id, command template, config text or None, the word the one-line message must name)
# {cfg}: the config file, {out}: the output folder (with an earlier run's files), {basis}, {rail}.
CASES = [
    (
        "sound negative f-min",
        ["sound", "{basis}", "--f-min", "-100", "--out", "{out}"],
        None,
        "--f-min",
    ),
    ("sound no basis file", ["sound", "nowhere.h5", "--out", "{out}"], None, "basis"),
    (
        "sound pressure of no mode",
        ["sound", "{basis}", "--pressure", "(9,9)", "--out", "{out}"],
        None,
        "--pressure",
    ),
    (
        "sound f-max below f-min",
        ["sound", "{basis}", "--f-min", "2000", "--f-max", "1000", "--out", "{out}"],
        None,
        "--f-max",
    ),
    (
        "sound no modes below",
        ["sound", "{basis}", "--modes-below", "10", "--out", "{out}"],
        None,
        "--modes-below",
    ),
    (
        "squeal sound microphone inside the wheel",
        ["squeal", "{cfg}", "--out", "{out}", "--time-domain", "0.01"],
        SQUEAL
        + "[sound]\n[[sound.microphones]]\nname = 'rim'\ndistance_m = 0.75\nheight_m = 0.2\n",
        "inside the wheel",
    ),
    (
        "squeal sound without time domain",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[sound]\n",
        "--time-domain",
    ),
    (
        "squeal sound unknown key",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[sound]\nloudness = 3\n",
        "loudness",
    ),
    (
        "squeal sound bands reversed",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[sound]\nf_min_hz = 5000.0\nf_max_hz = 100.0\n",
        "f_min_hz",
    ),
    (
        "export nastran-include with uff",
        ["export", "{basis}", "--to", "uff", "--nastran-include", "--out", "{out}/w.uff"],
        None,
        "--nastran-include",
    ),
    (
        "rom negative speed",
        ["rom", "wheel", "{basis}", "--speed", "-10", "--out", "{out}"],
        None,
        "--speed",
    ),
    (
        "squeal same two modes",
        ["squeal", "{cfg}", "--out", "{out}", "--two-mode", "(2,0)", "(2,0)"],
        SQUEAL,
        "--two-mode",
    ),
    (
        "squeal creepage",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[[contacts]]\ncreepage = [0.0, -2.5, 0.0]\n",
        "creepage",
    ),
    (
        "squeal contacts not an array",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[contacts]\nname = 'x'\n",
        "[[contacts]]",
    ),
    (
        "export f-max nan",
        [
            "export",
            "{basis}",
            "--to",
            "nastran",
            "--interface",
            "hub",
            "--f-max",
            "nan",
            "--out",
            "{out}/w.bdf",
        ],
        None,
        "--f-max",
    ),
    (
        "export f-max below every mode",
        [
            "export",
            "{basis}",
            "--to",
            "nastran",
            "--interface",
            "hub",
            "--f-max",
            "1",
            "--out",
            "{out}/w.bdf",
        ],
        None,
        "--f-max",
    ),
    (
        "study too many variants",
        ["study", "{cfg}", "--out", "{out}"],
        STUDY.replace("n_variants = 0", "n_variants = 100000000"),
        "n_variants",
    ),
    (
        "squeal sound microphone at NaN",
        ["squeal", "{cfg}", "--out", "{out}", "--time-domain", "0.01"],
        SQUEAL + "[sound]\n[[sound.microphones]]\nname = 'x'\ndistance_m = nan\nheight_m = 1.2\n",
        "[sound.microphones[0]] distance_m",
    ),
    (
        "squeal contact point off the section",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL
        + "[[contacts]]\nname = 'far'\npoint_rz = [0.9, 0.0]\ncontact_angle_deg = 0.0\n"
        + "normal_load_n = 60000.0\nsemi_axes_m = [0.006, 0.004]\n"
        + "k_hertz_n_per_m = 1.1e9\ncreepage = [0.0, -0.02, 0.0]\n",
        "[[contacts]] far point_rz",
    ),
    (
        "squeal basis is a rail result",
        ["squeal", "{cfg}", "--out", "{out}"],
        '[wheel]\nbasis = "{rail}"\n',
        "a rail result",
    ),
    (
        "study sweep of no values",
        ["study", "{cfg}", "--out", "{out}"],
        STUDY.replace("values = [0.02, 0.025, -0.03, 0.03]", "values = []"),
        "[sweep[0]] values",
    ),
    (
        "study sweep of a million states",
        ["study", "{cfg}", "--out", "{out}"],
        STUDY.replace("values = [0.02, 0.025, -0.03, 0.03]", "range = [0.02, 0.03]\nn = 1000000"),
        "[sweep[0]] n",
    ),
    (
        "sound f-max far above the band",
        ["sound", "{basis}", "--f-max", "1e9", "--out", "{out}"],
        None,
        "--f-max",
    ),
    (
        "sound a million panels per wavelength",
        ["sound", "{basis}", "--panels-per-wavelength", "1e6", "--out", "{out}"],
        None,
        "--panels-per-wavelength",
    ),
    (
        "sound a million frequencies",
        ["sound", "{basis}", "--count", "1000000", "--out", "{out}"],
        None,
        "--count",
    ),
    (
        "study no variants per task",
        ["study", "{cfg}", "--out", "{out}"],
        STUDY.replace("n_variants = 0", "n_variants = 2\nvariants_per_task = 0"),
        "variants_per_task",
    ),
    (
        "wheel binary job file",
        ["wheel", "{cfg}", "--out", "{out}"],
        "\udcff\udcfe binary",
        "not a text file",
    ),
    (
        "wheel damping label",
        ["wheel", "{cfg}", "--out", "{out}"],
        WHEEL + '[damping]\n"(2,x)" = 1e-3\n',
        "[damping]",
    ),
    (
        "wheel damping family",
        ["wheel", "{cfg}", "--out", "{out}"],
        WHEEL + "[damping]\naxail = 1e-3\n",
        "axail",
    ),
    (
        "wheel n_max huge",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "n_max = 4", "n_max = 100000"),
        "allow_high_harmonics",
    ),
    (
        "wheel n_max not whole",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "n_max = 4", "n_max = 2.5"),
        "n_max",
    ),
    (
        "wheel profile not a string",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "[mesh]", "profile = 3\n[mesh]"),
        "profile",
    ),
    (
        "wheel profile missing",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "[mesh]", 'profile = "nope.prw"\n[mesh]'),
        "profile",
    ),
    (
        "wheel contact point",
        ["wheel", "{cfg}", "--out", "{out}"],
        "[section]\noutline = [[0.1, 0.0], [0.46, 0.0], [0.46, 0.1], [0.1, 0.1]]\ncontact_point = "
        "[0.46]\n",
        "contact_point",
    ),
    (
        "wheel boundary",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "n_max = 4", 'n_max = 4\nboundary = "pinned"'),
        "boundary",
    ),
    (
        "wheel radius runaway",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "nominal_radius_m = 0.46", "nominal_radius_m = 4.6"),
        "--allow-unusual",
    ),
    (
        "wheel mesh runaway",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "size_m = 0.02\ntread_size_m = 0.008", "size_m = 1e-7\ntread_size_m = 1e-7"),
        "size_m",
    ),
    (
        "wheel f_max huge",
        ["wheel", "{cfg}", "--out", "{out}"],
        _edit(WHEEL, "f_max_hz = 3000.0", "f_max_hz = 1e9"),
        "f_max_hz",
    ),
    (
        "wheel outline repeated point",
        ["wheel", "{cfg}", "--out", "{out}"],
        "[section]\noutline = [[0.1, 0.0], [0.46, 0.0], [0.46, 0.1], [0.46, 0.1], [0.1, 0.1]]\n"
        "contact_point = [0.46, 0.05]\n",
        "repeats point 2",
    ),
    (
        "wheel outline gap",
        ["wheel", "{cfg}", "--out", "{out}"],
        "[section]\noutline = ["
        + ", ".join(f"[{0.1 + 0.01 * i:.2f}, 0.0]" for i in range(37))
        + ", [0.46, 0.1], [0.36, 0.1]]\ncontact_point = [0.46, 0.05]\n",
        "open",
    ),
    (
        "rail f_max huge",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, "n_frequencies = 4", "n_frequencies = 4\nf_max_hz = 1e9"),
        "f_max_hz",
    ),
    (
        "rail n_frequencies huge",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, "n_frequencies = 4", "n_frequencies = 10000000"),
        "n_frequencies",
    ),
    (
        "squeal f_max huge",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "f_max_hz = 1e9\n",
        "f_max_hz",
    ),
    (
        "squeal time domain memory",
        ["squeal", "{cfg}", "--out", "{out}", "--time-domain", "1e6"],
        SQUEAL,
        "--time-domain",
    ),
    (
        "export n-theta memory",
        ["export", "{basis}", "--to", "uff", "--n-theta", "10000000", "--out", "{out}/w.uff"],
        None,
        "--n-theta",
    ),
    (
        "view frames memory",
        ["view", "{basis}", "--out", "{out}", "--frames", "10000000"],
        None,
        "--frames",
    ),
    (
        "export nan basis",
        ["export", "{nan_basis}", "--to", "uff", "--out", "{out}/w.uff"],
        None,
        "NaN",
    ),
    (
        "study scheduler unreachable",
        ["study", "{cfg}", "--out", "{out}", "--scheduler", "tcp://127.0.0.1:9"],
        STUDY.replace("n_variants = 0", "n_variants = 2").replace("-0.03", "0.035"),
        "--scheduler",
    ),
    (
        "contact wheel radius names [wheels]",
        ["contact", "{cfg}", "--out", "{out}"],
        "[wheels]\nnominal_radius_m = -0.46\n",
        "[wheels] nominal_radius_m",
    ),
    (
        "squeal contact field unused",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[contact]\nlateral_shift_m = 0.003\n",
        "from_profiles",
    ),
    (
        "squeal lateral shift beyond flange climb",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[contact]\nfrom_profiles = true\nlateral_shift_m = 0.03\n",
        "[contact] lateral_shift_m",
    ),
    (
        "rail response point off the crown",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, 'outline = "60E1"', 'outline = "60E1"\nresponse_y_m = [0.045]'),
        "[rail] response_y_m",
    ),
    (
        "wheelset unknown table",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[wheel]\nnominal_radius_m = 0.46\n",
        "top level",
    ),
    (
        "wheelset negative bearing",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[bearings]\nradial_n_per_m = -1e6\n",
        "[bearings] radial_n_per_m",
    ),
    (
        "wheelset bearings not a table",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "bearings = 5\n",
        "[bearings] must be a table",
    ),
    (
        "wheelset table as an array of tables",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[[wheelset]]\nback_to_back_m = 1.36\n",
        "[wheelset] must be a table",
    ),
    (
        "wheelset axle as a list",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "axle = [1, 2]\n",
        "[axle] must be a table",
    ),
    (
        "wheelset bearings beyond rigid",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[bearings]\nradial_n_per_m = 1e300\naxial_n_per_m = 1e300\n",
        "[bearings] radial_n_per_m",
    ),
    (
        "wheelset bearing centres in millimetres",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[axle]\nbearing_centres_m = 50\n",
        "axle.bearing_centres_m",
    ),
    (
        "wheelset wheel radius in decimetres",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[wheels]\nnominal_radius_m = 5\n",
        "nominal_radius_m",
    ),
    (
        "wheelset fillet larger than the steps",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[axle]\nfillet_radius_m = 0.5\n",
        "axle.fillet_radius_m",
    ),
    (
        "wheelset disc ring of no width",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[[discs]]\nring_width_m = 0\n",
        "ring_width_m",
    ),
    (
        "wheelset disc hub longer than the body",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[[discs]]\nhub_length_m = 2.0\n",
        "hub_length_m",
    ),
    (
        "wheelset right hub of 1.5 m",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[right_wheel]\nhub_length_m = 1.5\n",
        "[right_wheel]) hub_length_m",
    ),
    (
        "wheelset disc ring beyond the rims",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[[discs]]\nring_outer_radius_m = 0.6\n",
        "ring_outer_radius_m",
    ),
    (
        "wheelset wheels overlapping",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[wheelset]\nback_to_back_m = -1.0\n",
        "[wheelset] back_to_back_m",
    ),
    (
        "wheelset hubs on the journals",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[wheelset]\nback_to_back_m = 2.2\n",
        "dust-guard seat",
    ),
    (
        "wheelset disc off the axle",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[[discs]]\nz_m = 0.6\n",
        "[[discs]] 0",
    ),
    (
        "wheelset journals not a flag",
        ["wheelset", "{cfg}", "--out", "{out}"],
        '[flexible_body]\njournals = "yes"\n',
        "[flexible_body] journals",
    ),
    (
        "wheelset axle body above the seat",
        ["wheelset", "{cfg}", "--out", "{out}"],
        "[axle]\nbody_radius_m = 0.1\n",
        "axle.body_radius_m",
    ),
    ("wheel out is a file", ["wheel", "{cfg}", "--out", "{out}/basis.h5"], WHEEL, "--out"),
    ("wheel out under a file", ["wheel", "{cfg}", "--out", "{out}/basis.h5/x"], WHEEL, "--out"),
    ("wheel spawn without view", ["wheel", "{cfg}", "--out", "{out}", "--spawn"], WHEEL, "--spawn"),
    (
        "rail pad loss factor",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, "spacing_m = 0.6", "spacing_m = 0.6\nloss_factor = -0.1"),
        "loss_factor",
    ),
    (
        "rail loss factor",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, 'outline = "60E1"', 'outline = "60E1"\nloss_factor = -1.0'),
        "loss_factor",
    ),
    (
        "rail frequencies",
        ["rail", "{cfg}", "--out", "{out}"],
        _edit(RAIL, "n_frequencies = 4", "n_frequencies = 1"),
        "n_frequencies",
    ),
    ("rail view frequency", ["rail", "{cfg}", "--out", "{out}", "--view", "-5"], RAIL, "--view"),
    (
        "rom wheel no modes",
        ["rom", "wheel", "{basis}", "--f-min", "20000", "--f-max", "20001", "--out", "{out}"],
        None,
        "no wheel mode",
    ),
    (
        "rom wheel band",
        ["rom", "wheel", "{basis}", "--f-min", "3000", "--f-max", "2000", "--out", "{out}"],
        None,
        "--f-min",
    ),
    ("rom wheel rail file", ["rom", "wheel", "{rail}", "--out", "{out}"], None, "rail.h5"),
    ("rom rail basis file", ["rom", "rail", "{basis}", "--out", "{out}"], None, "basis.h5"),
    (
        "export n-theta 0",
        ["export", "{basis}", "--to", "uff", "--out", "{out}/wheel.uff", "--n-theta", "0"],
        None,
        "--n-theta",
    ),
    (
        "export n-theta below n",
        ["export", "{basis}", "--to", "vtu", "--out", "{out}/wheel.vtu", "--n-theta", "12"],
        None,
        "--n-theta",
    ),
    (
        "export suffix",
        ["export", "{basis}", "--to", "vtu", "--out", "{out}/wheel.uff"],
        None,
        "--out",
    ),
    (
        "export rail file",
        ["export", "{rail}", "--to", "uff", "--out", "{out}/wheel.uff"],
        None,
        "basis.h5",
    ),
    (
        "squeal mu0",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[friction]\nmu0 = 1.5\n",
        "mu0",
    ),
    ("squeal side", ["squeal", "{cfg}", "--out", "{out}"], SQUEAL + "[wheel.x]\n", "wheel"),
    (
        "squeal bad side",
        ["squeal", "{cfg}", "--out", "{out}"],
        _edit(SQUEAL, 'basis = "{basis}"', 'basis = "{basis}"\nside = "middle"'),
        "side",
    ),
    (
        "squeal contact shape",
        ["squeal", "{cfg}", "--out", "{out}"],
        SQUEAL + "[[contacts]]\noffset_m = [0.0, 0.0]\n",
        "offset_m",
    ),
    (
        "squeal two-mode label",
        ["squeal", "{cfg}", "--out", "{out}", "--two-mode", "(99,0)", "(2,0)"],
        SQUEAL,
        "--two-mode",
    ),
    (
        "squeal time domain",
        ["squeal", "{cfg}", "--out", "{out}", "--time-domain", "-1"],
        SQUEAL,
        "--time-domain",
    ),
    (
        "squeal table shape",
        ["squeal", "{cfg}", "--out", "{out}"],
        "[[wheel.modes]]\nf_hz = 1000.0\ndamping = 0.001\nshapes = { tread = [0.0, 0.1, 0.0] }\n",
        "shapes.tread",
    ),
    (
        "squeal table mass",
        ["squeal", "{cfg}", "--out", "{out}"],
        "[[wheel.modes]]\nf_hz = 1000.0\ndamping = 0.001\nmodal_mass_kg = -1.0\nshapes = { tread = "
        "[0, 0.1, 0, 0, 0, 0] }\n",
        "modal_mass_kg",
    ),
    (
        "squeal table side",
        ["squeal", "{cfg}", "--out", "{out}"],
        '[[wheel.modes]]\nf_hz = 1000.0\ndamping = 0.001\nside = "middle"\nshapes = { tread = [0, '
        "0.1, 0, 0, 0, 0] }\n",
        "side",
    ),
    (
        "squeal rail as basis",
        ["squeal", "--example", "--basis", "{rail}", "--out", "{out}"],
        None,
        "basis.h5",
    ),
    ("view frames", ["view", "{basis}", "--out", "{out}", "--frames", "0"], None, "--frames"),
    (
        "view rolling n = 0",
        ["view", "{basis}", "--out", "{out}", "--rolling", "(0,0)"],
        None,
        "--rolling",
    ),
    (
        "view render label",
        ["view", "{basis}", "--out", "{out}", "--render", "(42,7)"],
        None,
        "--render",
    ),
    (
        "study bad design",
        ["study", "{cfg}", "--out", "{out}", "--serial"],
        STUDY,
        "web_thickness_m",
    ),
    ("report not a folder", ["report", "{out}/basis.h5"], None, "dir"),
    (
        "contact gauge in mm",
        ["contact", "{cfg}", "--out", "{out}"],
        "[track]\ngauge_m = 1435\n",
        "millimetres",
    ),
    (
        "contact radius in mm",
        ["contact", "{cfg}", "--out", "{out}"],
        "[wheels]\nnominal_radius_m = 460\n",
        "radius",
    ),
    (
        "contact no overlap",
        ["contact", "{cfg}", "--out", "{out}"],
        "[track]\ngauge_m = 1.75\n",
        "overlap",
    ),
    (
        "contact no contact",
        ["contact", "{cfg}", "--out", "{out}"],
        "[wheels]\nflange_back_m = 1.2\n",
        "overlap",
    ),
    (
        "contact beyond climb",
        ["contact", "{cfg}", "--out", "{out}"],
        "[sweep]\ny_max_m = 0.03\n",
        "flange climb",
    ),
    (
        "contact profile file",
        ["contact", "{cfg}", "--out", "{out}"],
        '[wheels]\nprofile = "nope.prw"\n',
        "profile",
    ),
    (
        "contact inclination",
        ["contact", "{cfg}", "--out", "{out}"],
        '[track]\ninclination = "1:30"\n',
        "inclination",
    ),
    ("usage error", ["export", "{basis}", "--to", "stl", "--out", "{out}/w.stl"], None, "--to"),
]


def _default_sigint() -> None:
    """In the child: SIGINT back to its default, so that Python turns it into KeyboardInterrupt
    also when the test runner was started in the background (a shell then ignores SIGINT for
    its children, and Python keeps an ignored SIGINT ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _earlier_run(folder: Path) -> dict[str, bytes]:
    """An output folder as an earlier run left it."""
    folder.mkdir(parents=True)
    files = {
        "basis.h5": b"earlier basis",
        "modes.json": b"[]",
        "figures/nyquist.png": b"earlier figure",
    }
    for name, data in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(data)
    return files


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


@pytest.mark.parametrize("argv, config, word", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_exits_2_with_one_line_and_leaves_earlier_output(
    argv, config, word, tmp_path, basis_file, rail_file, capsys
):
    out = tmp_path / "run"
    _earlier_run(out)
    before = _snapshot(out)
    cfg = tmp_path / "job.toml"
    if config is not None:
        text = config.replace("{basis}", str(basis_file)).replace("{rail}", str(rail_file))
        cfg.write_bytes(text.encode("utf-8", "surrogateescape"))
    nan_basis = _nan_basis(basis_file, tmp_path / "nan") if "{nan_basis}" in argv else None
    args = [
        a.format(cfg=cfg, out=out, basis=basis_file, rail=rail_file, nan_basis=nan_basis)
        for a in argv
    ]
    try:
        code = main(args)
    except SystemExit as exc:  # argparse usage errors
        code = exc.code
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and word in err, err
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["run"] + (["job.toml"] if config is not None else []) + (["nan"] if nan_basis else [])
    )


def _nan_basis(basis_file: Path, folder: Path) -> Path:
    """A copy of the basis with one NaN in a mode shape (a damaged file)."""
    import shutil

    import h5py

    folder.mkdir()
    path = shutil.copy(basis_file, folder / "basis.h5")
    with h5py.File(path, "r+") as h:
        shapes = h["modes/shapes"][()]
        shapes.flat[0] = np.nan
        h["modes/shapes"][...] = shapes
    return Path(path)


def test_plausibility_notes_unusual_wheels_and_refuses_radii_outside_the_railway_range():
    """A 4.6 m wheel and a 0.5 m mesh are possible but unusual: one line each. The radius is
    refused unless allowed (it solves for minutes); the coarse mesh is a warning only."""
    import dataclasses

    from femodal.errors import InputError
    from femodal.fe.mesh import MeshSpec
    from femodal.wheel.design import EXAMPLE_WHEEL, build_wheel_section
    from femodal.wheel.job import example_job, plausibility, refuse_unusual

    assert plausibility(example_job()) == []
    big = dataclasses.replace(EXAMPLE_WHEEL, nominal_radius_m=4.6)
    job = dataclasses.replace(
        example_job(), section=build_wheel_section(big), design=big, mesh=MeshSpec(size_m=0.5)
    )
    notes = plausibility(job)
    assert len(notes) == 2 and "4.6 m" in notes[0] and "size_m = 0.5" in notes[1]
    with pytest.raises(InputError, match="--allow-unusual"):
        refuse_unusual(job)
    refuse_unusual(example_job())


def test_warning_is_one_line_and_the_job_runs(tmp_path, capsys):
    config = tmp_path / "w.toml"
    config.write_text(_edit(WHEEL, "size_m = 0.02", "size_m = 0.05"))
    assert main(["wheel", str(config), "--out", str(tmp_path / "out")]) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if "WARNING" in line]
    assert len(warnings) == 1 and "[mesh] size_m" in warnings[0]
    assert main(["-q", "wheel", str(config), "--out", str(tmp_path / "out")]) == 0
    assert capsys.readouterr().err == ""  # -q: errors only


def test_internal_error_is_short_and_debug_shows_the_traceback(
    basis_file, tmp_path, monkeypatch, capsys
):
    import femodal.app.view as view

    def broken(*args, **kwargs):
        raise ZeroDivisionError("deliberately")

    monkeypatch.setattr("femodal.basis.modal.ModalBasis.index", broken)
    assert main(["view", str(basis_file), "--out", str(tmp_path / "v"), "--rolling", "(2,0)"]) == 1
    err = capsys.readouterr().err
    assert err.strip().splitlines() == [
        "femodal view: internal error: ZeroDivisionError: deliberately (run with --debug for the "
        "traceback)"
    ]
    assert (
        main(
            ["--debug", "view", str(basis_file), "--out", str(tmp_path / "v"), "--rolling", "(2,0)"]
        )
        == 1
    )
    assert "Traceback" in capsys.readouterr().err
    assert not (tmp_path / "v").exists() and view is not None


@pytest.mark.parametrize(
    "sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"]
)
def test_interrupted_job_leaves_earlier_output_and_no_temporary_folder(tmp_path, sig, code):
    """A rail job of 20 000 frequencies solves for minutes, so that the signal lands mid-solve
    however loaded the machine is; interrupted, it prints one line and leaves the earlier folder
    as it was."""
    out = tmp_path / "run"
    _earlier_run(out)
    before = _snapshot(out)
    example = (ROOT / "examples" / "rail_60e1_pads.toml").read_text()
    job = tmp_path / "long_rail.toml"
    job.write_text(example.replace("n_frequencies = 400", "n_frequencies = 20000"))
    proc = subprocess.Popen(
        [sys.executable, "-m", "femodal.app", "rail", str(job), "--out", str(out), "--quiet"],
        preexec_fn=_default_sigint,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 120
    # the staging folder: solving
    while not any(p.name.startswith(".run.") for p in tmp_path.iterdir()):
        assert proc.poll() is None and time.time() < deadline, proc.communicate()
        time.sleep(0.05)  # polling an observed state, not a fixed wait
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert err.strip().splitlines()[-1] == "femodal rail: interrupted"
    assert len(err.strip().splitlines()) == 1, err
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long_rail.toml", "run"]


@pytest.mark.parametrize(
    "sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"]
)
def test_interrupt_while_the_command_imports_prints_one_line(tmp_path, sig, code):
    """An interrupt while the command's numerical libraries load (observed: -X importtime has
    reported a scipy module) is handled like one mid-solve: one line, 130/143, nothing
    written."""
    proc = subprocess.Popen(
        [sys.executable, "-X", "importtime", "-m", "femodal.app", "wheel", "--example"]
        + ["--out", str(tmp_path / "o"), "--quiet"],
        preexec_fn=_default_sigint,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    for line in proc.stderr:
        if "scipy" in line:
            break
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    lines = [line for line in err.splitlines() if not line.startswith("import time:")]
    assert proc.returncode == code and lines == ["femodal wheel: interrupted"], err[-2000:]
    assert list(tmp_path.iterdir()) == []


def test_an_output_never_replaces_an_input(tmp_path, capsys):
    """A job whose outline_csv is the outline.csv that femodal wheel writes into --out is
    refused before any work (it used to be overwritten, and the next run failed)."""
    folder = tmp_path / "job"
    folder.mkdir()
    outline = "r_m,z_m\n0.1,0.0\n0.46,0.0\n0.46,0.1\n0.1,0.1\n0.1,0.0\n"
    (folder / "outline.csv").write_text(outline)
    (folder / "job.toml").write_text(
        '[section]\noutline_csv = "outline.csv"\ncontact_point = [0.46, 0.05]\n'
    )
    before = _snapshot(folder)
    assert main(["wheel", str(folder / "job.toml"), "--out", str(folder)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "outline.csv is an input" in err, err
    assert _snapshot(folder) == before
    # a rail outline that happens to be called like one of the rail's outputs
    (folder / "mobility.csv").write_text((ROOT / "meshes" / "rails" / "60E1.csv").read_text())
    (folder / "rail.toml").write_text(_edit(RAIL, 'outline = "60E1"', 'outline = "mobility.csv"'))
    before = _snapshot(folder)
    assert main(["rail", str(folder / "rail.toml"), "--out", str(folder)]) == 2
    assert "mobility.csv is an input" in capsys.readouterr().err
    assert _snapshot(folder) == before


def test_verbose_shows_femodal_lines_only(tmp_path, capsys):
    config = tmp_path / "w.toml"
    config.write_text(WHEEL)
    assert main(["-v", "wheel", str(config), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    info = [line for line in lines if line.startswith("femodal wheel: INFO:")]
    assert info, lines
    assert not any("matplotlib" in line or "font" in line.lower() for line in lines)


def test_console_is_quiet_without_a_terminal(tmp_path):
    """Progress bars only on a terminal: a pipe gets the result lines and nothing else; with -q
    nothing at all (errors only)."""
    config = tmp_path / "w.toml"
    config.write_text(WHEEL)

    def run(*flags):
        return subprocess.run(
            [sys.executable, "-m", "femodal.app", *flags, "wheel", str(config)]
            + ["--out", str(tmp_path / "o")],
            capture_output=True,
            text=True,
            timeout=300,
            env={**os.environ, "TERM": "dumb"},
        )

    done = run()
    assert done.returncode == 0, done.stderr
    assert "solving harmonics" not in done.stderr and done.stderr.strip().startswith("wrote")
    assert "(2,0)" in done.stdout
    quiet = run("-q")
    assert quiet.returncode == 0, quiet.stderr
    assert quiet.stdout == "" and quiet.stderr == ""
    assert (tmp_path / "o" / "basis.h5").is_file()


def test_quiet_still_prints_an_error(tmp_path, capsys):
    assert main(["-q", "wheel", str(tmp_path / "missing.toml"), "--out", str(tmp_path / "o")]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("femodal wheel: error:")


FOUND_BY_COMPUTING = {
    "contact no overlap",
    "contact no contact",
    "contact beyond climb",
    "contact profile file",
    "squeal lateral shift beyond flange climb",
    "squeal sound without time domain",
}
"""Bad jobs that only the contact search finds (validate builds no contact), or whose fault is
the command line's (a [sound] without --time-domain)."""
JOB_CASES = [
    c
    for c in CASES
    if c[1][0] in VALIDATE_KINDS
    and c[1][1:] == ["{cfg}", "--out", "{out}"]
    and c[0] not in FOUND_BY_COMPUTING
]
"""The bad-input cases whose error is in the job file itself (no option, no other file)."""


@pytest.mark.parametrize(
    "argv, config, word", [c[1:] for c in JOB_CASES], ids=[c[0] for c in JOB_CASES]
)
def test_validate_refuses_each_bad_job_as_its_command_does(
    argv, config, word, tmp_path, basis_file, rail_file, capsys
):
    """Validate opens the files the job names (the basis, the rail) as the run does."""
    cfg = tmp_path / "job.toml"
    text = config.replace("{basis}", str(basis_file)).replace("{rail}", str(rail_file))
    cfg.write_bytes(text.encode("utf-8", "surrogateescape"))
    code = main(["validate", argv[0], str(cfg)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and word in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["job.toml"]


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_validate_accepts_every_example(path, capsys):
    words = re.search(rf"femodal (\w+) examples/{re.escape(path.name)}", path.read_text())
    assert main(["validate", words.group(1), str(path)]) == 0
    assert "valid" in capsys.readouterr().err


def test_stages_finish_each_stage_before_the_next_and_count_its_steps():
    import io

    from rich.console import Console
    from rich.progress import Progress

    from femodal.app.common import Stages

    console = Console(file=io.StringIO(), force_terminal=True, width=80)
    with Progress(console=console) as progress:
        stages = Stages(progress, [("meshing", 1), ("solving harmonics", 3), ("writing", 2)])
        started = {t.description: t.started for t in progress.tasks}
        assert started == {"meshing": True, "solving harmonics": False, "writing": False}
        stages.advance("solving harmonics")  # the mesh is done once a harmonic is solved
        done = {t.description: (t.completed, t.started) for t in progress.tasks}
        assert done == {
            "meshing": (1, True),
            "solving harmonics": (1, True),
            "writing": (0, False),
        }
        for _ in range(2):
            stages.advance("writing")
        assert all(t.finished for t in progress.tasks)
    assert "solving harmonics" in console.file.getvalue()


def test_a_signal_while_the_staging_folder_is_made_leaves_no_folder(tmp_path, monkeypatch):
    """Ctrl-C in the moment the staging folder is being made (the moment the interrupt test
    watches for) is raised once the folder exists, inside the cleanup's reach: no folder is
    left. Before, it was raised before the cleanup began, and a CI run left the folder."""
    import femodal.app.common as common
    from femodal.app.interrupts import handled

    made = common.default_permissions

    def interrupted_while_made(path, folder=False):
        made(path, folder=folder)
        os.kill(os.getpid(), signal.SIGINT)  # its handler runs at the next bytecode, here

    monkeypatch.setattr(common, "default_permissions", interrupted_while_made)
    with handled(), pytest.raises(KeyboardInterrupt):
        with common.staged_output(tmp_path / "run"):
            pytest.fail("the block must not run")
    assert list(tmp_path.iterdir()) == []


def test_no_output_replaces_an_input_whatever_its_name(tmp_path):
    """The last guard of every command: staged files are not moved over a file the command
    reads; then nothing is moved and the staging folder goes."""
    from femodal.app.common import set_inputs, staged_output
    from femodal.errors import InputError

    out = tmp_path / "out"
    out.mkdir()
    job = out / "anything.csv"
    job.write_text("the input")
    set_inputs([job])
    try:
        with pytest.raises(InputError, match="is an input of this command"):
            with staged_output(out) as tmp:
                (tmp / "other.csv").write_text("new")
                (tmp / "anything.csv").write_text("an output of that name")
    finally:
        set_inputs([])
    assert job.read_text() == "the input"
    assert sorted(p.name for p in out.iterdir()) == ["anything.csv"]
    assert not list(tmp_path.glob(".out.*"))


def test_export_over_its_own_basis_is_refused(basis_file, tmp_path, capsys):
    target = tmp_path / "b.uff"
    target.write_bytes(Path(basis_file).read_bytes())
    before = target.read_bytes()
    assert main(["export", str(target), "--to", "uff", "--out", str(target)]) == 2
    assert "is an input of this command" in capsys.readouterr().err
    assert target.read_bytes() == before


def test_a_study_whose_job_is_named_as_its_output_is_refused(tmp_path, capsys):
    folder = tmp_path / "inp"
    folder.mkdir()
    job = folder / "study.json"
    job.write_text(STUDY_BASE)
    assert main(["study", str(job), "--out", str(folder)]) == 2
    err = capsys.readouterr().err
    assert "study.json is an input" in err and err.count("\n") == 1
    assert job.read_text() == STUDY_BASE and sorted(p.name for p in folder.iterdir()) == [
        "study.json"
    ]


def _damaged_basis(basis_file: Path, folder: Path, damage: str) -> Path:
    """A copy of the basis damaged in one dataset."""
    import shutil

    import h5py

    folder.mkdir()
    path = Path(shutil.copy(basis_file, folder / "basis.h5"))
    with h5py.File(path, "r+") as h:
        if damage == "triangles":
            tri = h["mesh/triangles"][()]
            tri.flat[0] = 10**7
            h["mesh/triangles"][...] = tri
        elif damage == "f_hz":
            f = h["modes/f_hz"][()][:12]
            del h["modes/f_hz"]
            h["modes/f_hz"] = f
        elif damage == "negative":
            h["modes/f_hz"][...] = -np.abs(h["modes/f_hz"][()]) - 10.0
    return path


@pytest.mark.parametrize(
    "damage, dataset",
    [("triangles", "mesh/triangles"), ("f_hz", "modes/n"), ("negative", "modes/f_hz")],
)
@pytest.mark.parametrize("command", ["sound", "export"])
def test_a_damaged_basis_is_bad_input_naming_file_and_dataset(
    basis_file, tmp_path, capsys, damage, dataset, command
):
    path = _damaged_basis(basis_file, tmp_path / "damaged", damage)
    out = tmp_path / "out"
    argv = {
        "sound": ["sound", str(path), "--out", str(out)],
        "export": ["export", str(path), "--to", "uff", "--out", str(out / "w.uff")],
    }[command]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err and dataset in err, err
    assert not out.exists()


def test_journals_with_nan_are_a_damaged_file():
    from types import SimpleNamespace

    from femodal.basis.file_checks import check_basis_datasets
    from femodal.errors import FileFormatError

    k, n_nodes = 2, 4
    modes = {
        "f_hz": np.array([0.0, 100.0]),
        **{name: [0] * k for name in ("n", "m", "family", "label", "multiplicity")},
        "modal_mass_kg": np.ones(k),
        "damping_ratio": np.zeros(k),
        "energy_share": np.zeros((k, 3)),
        "contact_share": np.zeros((k, 3)),
        "shapes": np.zeros((k, n_nodes, 3)),
    }
    args = (modes, np.zeros((n_nodes, 2)), np.zeros((1, 6), int), 0, np.zeros((k, 6)))
    check_basis_datasets("b.h5", *args)  # a sound file passes
    stiffness = np.array([[1.0, np.nan]])
    names = ("boundary_mass", "f_hz", "coupling", "entry_shapes")
    modes["journals"] = SimpleNamespace(
        boundary_stiffness=stiffness, **{n: np.ones(1) for n in names}
    )
    with pytest.raises(FileFormatError, match="journals/boundary_stiffness"):
        check_basis_datasets("b.h5", *args)


def test_validate_checks_a_squeal_job_against_the_basis_it_will_take(
    coarse_wheelset, rail_file, tmp_path, capsys
):
    """Validate --basis: the run's checks against the basis of --basis, a wheelset's here: a
    waveguide rail is one rail's, and validate says so as the run does."""
    from femodal.basis.files import save_basis

    basis = tmp_path / "ws.h5"
    save_basis(coarse_wheelset[1].basis, basis)
    job = tmp_path / "job.toml"
    job.write_text(f'[rail]\nmodel = "safe"\nfile = "{rail_file}"\n')
    assert main(["validate", "squeal", str(job), "--basis", str(basis)]) == 2
    assert "[rail] model = 'safe'" in capsys.readouterr().err
    assert main(["validate", "wheel", str(job), "--basis", str(basis)]) == 2
    assert "--basis" in capsys.readouterr().err
