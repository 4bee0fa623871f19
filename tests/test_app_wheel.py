"""femodal wheel (femodal.app.wheel): outputs, bad input, the examples on disk."""

import json

import pytest
from sample_jobs import COARSE_WHEEL as COARSE

from femodal.app.cli import main


def test_wheel_job_writes_all_outputs(tmp_path, capsys):
    config = tmp_path / "w.toml"
    config.write_text(COARSE)
    out = tmp_path / "out"
    assert main(["wheel", str(config), "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "basis.h5",
        "modes.json",
        "outline.csv",
        "section.msh",
    ]
    rows = json.loads((out / "modes.json").read_text())
    assert any(r["label"] == "(2,0)" for r in rows)
    assert "(3,0)" in capsys.readouterr().out


def test_the_mode_table_is_one_line_per_mode_in_80_columns_and_wider_with_wide(
    tmp_path, capsys, monkeypatch
):
    monkeypatch.setenv("COLUMNS", "80")
    config = tmp_path / "w.toml"
    config.write_text(COARSE)
    n_modes = {}
    for flags in ([], ["--wide"]):
        assert main(["wheel", str(config), "--out", str(tmp_path / "out"), *flags]) == 0
        lines = capsys.readouterr().out.splitlines()
        rows = [line for line in lines if line.startswith(" (")]
        n_modes[bool(flags)] = len(rows)
        assert n_modes[bool(flags)] == len(
            json.loads((tmp_path / "out" / "modes.json").read_text())
        )
        width = max(len(line) for line in lines)
        assert (width > 80 and "modal mass [kg]" in "\n".join(lines)) if flags else width <= 80


BAD = {
    "unknown key": ("[wheel]\nnominal_radius_m = 0.46\nrim_widht_m = 0.1\n", "rim_widht_m"),
    "poisson": ("[wheel]\n[wheel.material]\nE = 2.1e11\nnu = 0.5\nrho = 7850\n", "Poisson"),
    "millimetres": ("[wheel]\nnominal_radius_m = 460\n", "millimetres"),
    "open outline": (
        "[section]\ncontact_point = [0.3, 0.0]\noutline = "
        + str([[0.1 + 0.02 * i, 0.0] for i in range(11)] + [[0.3, 0.02 * i] for i in range(1, 11)])
        + "\n",
        "open",
    ),
    "self-intersecting": (
        "[section]\ncontact_point = [0.2, 0.0]\noutline = [[0.1, 0.0], [0.2, 0.1], [0.2, 0.0], "
        "[0.1, 0.1], [0.1, 0.0]]\n",
        "self-intersecting",
    ),
    "mm outline": (
        "[section]\ncontact_point = [300, 0]\noutline = [[100, 0], [300, 0], [300, 50], [100, 50], "
        "[100, 0]]\n",
        "millimetres",
    ),
    "missing material keys": (
        "[section]\ncontact_point = [0.3, 0.0]\nmaterial = 'x'\noutline = [[0.1, 0.0], [0.3, 0.0], "
        "[0.3, 0.05], [0.1, 0.05]]\n[materials.x]\nE = 2e11\n",
        "missing",
    ),
    "unknown table": ("[wheel]\n[solver]\nf_max_hz = 1\n", "solver"),
    "bad boundary": ("[wheel]\n[solve]\nboundary = 'pinned'\n", "pinned"),
    "part with points and ends": (
        "[section]\ncontact_point = [0.3, 0.05]\noutline = [[0.1, 0.0], [0.3, 0.0], [0.3, 0.05], "
        "[0.1, 0.05]]\n[[section.parts]]\nname = 'tread'\npoints = [[0.3, 0.0], [0.3, 0.05]]\n"
        "between = [[0.3, 0.0], [0.3, 0.05]]\n",
        "'points' (the part's chain) or 'between'",
    ),
    "part with three ends": (
        "[section]\ncontact_point = [0.3, 0.05]\noutline = [[0.1, 0.0], [0.3, 0.0], [0.3, 0.05], "
        "[0.1, 0.05]]\n[[section.parts]]\nname = 'tread'\n"
        "between = [[0.3, 0.0], [0.3, 0.02], [0.3, 0.05]]\n",
        "two [r, z] points",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_exits_2_with_a_message_and_no_output(tmp_path, capsys, case):
    text, words = BAD[case]
    config = tmp_path / "bad.toml"
    config.write_text(text)
    out = tmp_path / "out"
    assert main(["wheel", str(config), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())
    assert [p.name for p in tmp_path.iterdir()] == ["bad.toml"]  # no temporary leftovers


def test_examples_on_disk_are_the_built_in_jobs():
    """`--example` needs no file (examples/ is not installed); the TOML twins must stay
    identical."""
    from femodal.app.jobs.rail import EXAMPLE_RAIL_CONFIG, load_rail_job
    from femodal.app.jobs.squeal import load_squeal_job
    from femodal.app.jobs.wheel import EXAMPLE_CONFIG, load_job
    from femodal.rail import example_rail_job
    from femodal.rom import SquealScenario
    from femodal.wheel.job import example_job

    wheel, built_in = load_job(EXAMPLE_CONFIG), example_job()
    assert (wheel.design, wheel.mesh, wheel.solve, dict(wheel.damping)) == (
        built_in.design,
        built_in.mesh,
        built_in.solve,
        {},
    )
    assert load_rail_job(EXAMPLE_RAIL_CONFIG) == example_rail_job()
    assert load_squeal_job(EXAMPLE_RAIL_CONFIG.parent / "squeal_reference.toml") == SquealScenario()


@pytest.mark.parametrize("name", ["resilient_wheel", "wheel_680_tram"])
def test_example_job_files_are_the_wheels_the_core_tests_build(name):
    """The core tests build the shipped example wheels with the library (tests/sample_wheels.py);
    the job files in examples/ must parse to the same jobs."""
    import numpy as np
    from sample_wheels import resilient_wheel_job, tram_wheel_job

    from femodal.app.jobs.wheel import EXAMPLE_CONFIG, load_job

    built = {"resilient_wheel": resilient_wheel_job, "wheel_680_tram": tram_wheel_job}[name]()
    parsed = load_job(EXAMPLE_CONFIG.parent / f"{name}.toml")
    assert (parsed.mesh, parsed.solve, parsed.design) == (built.mesh, built.solve, built.design)
    a, b = parsed.section, built.section
    assert a.contact_point == b.contact_point and dict(a.materials) == dict(b.materials)
    assert [r.name for r in a.regions] == [r.name for r in b.regions]
    assert all(np.array_equal(x.outline, y.outline) for x, y in zip(a.regions, b.regions))
    assert [p.name for p in a.parts] == [p.name for p in b.parts]
    assert all(np.array_equal(x.points, y.points) for x, y in zip(a.parts, b.parts))
