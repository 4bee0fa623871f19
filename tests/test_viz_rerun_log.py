"""rerun recordings (femodal.viz.rerun_log): one entity per mode with its frames, rail waves."""

import shutil
import subprocess

from femodal.fe.mesh import MeshSpec
from femodal.rail import EXAMPLE_PAD, RailSpec, build_rail_model, propagating_waves
from femodal.viz.atlas import atlas_layout
from femodal.viz.rerun_log import (
    log_mode_atlas,
    log_rail_waves,
    log_travelling_waves,
    log_wheel_modes,
    mode_entity,
    rrd_entities,
    write_rrd,
)


def test_rrd_holds_one_entity_per_mode_with_its_frames(example_basis, tmp_path):
    path = tmp_path / "wheel.rrd"

    def log(rec):
        _, start = log_wheel_modes(example_basis, rec, n_frames=4, n_theta=12, max_loop_points=30)
        assert start == 4 * example_basis.n_modes  # the modes follow one another on the timeline
        log_travelling_waves(
            example_basis, rec, ["(3,0)"], n_frames=6, n_theta=12, max_loop_points=30, start=start
        )

    write_rrd(path, log)
    rows = rrd_entities(path)
    modes = {k: v for k, v in rows.items() if k.startswith("/wheel/modes/")}
    assert len(modes) == example_basis.n_modes and set(modes.values()) == {4}
    expected = "/" + mode_entity("(4,0)", example_basis.f_hz[example_basis.index("(4,0)")])
    assert expected in modes
    assert [v for k, v in rows.items() if k.startswith("/wheel/rolling/")] == [6, 6]
    rerun = shutil.which("rerun")
    if rerun:
        done = subprocess.run(
            [rerun, "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120
        )
        assert done.returncode == 0, done.stderr


def test_rrd_atlas_view_has_one_static_panel_per_atlas_mode(example_basis, tmp_path):
    path = tmp_path / "atlas.rrd"
    write_rrd(path, lambda rec: log_mode_atlas(example_basis, rec))
    static = rrd_entities(path, static=True)
    panels = {k for k in static if k.startswith("/atlas/") and not k.endswith("/section")}
    shown = atlas_layout(example_basis).values()
    assert panels == {
        "/" + mode_entity(example_basis.label[i], example_basis.f_hz[i], root="atlas")
        for i in shown
    }
    assert all(k + "/section" in static for k in panels)  # the undeformed outline beside each


def test_rail_waves_recording(tmp_path):
    pad = EXAMPLE_PAD
    model = build_rail_model(RailSpec(pad=pad), MeshSpec(size_m=0.02, tread_size_m=0.02))
    path = tmp_path / "rail.rrd"
    waves = propagating_waves(model, 1500.0)
    assert len(waves.kappa) == len(waves.labels) == waves.shapes.shape[2] and waves.shapes.shape[
        :2
    ] == (len(waves.outline_yz), 3)
    write_rrd(path, lambda rec: log_rail_waves(waves, rec, n_frames=3))
    rows = rrd_entities(path)
    assert any("vertical" in k for k in rows) and any("lateral" in k for k in rows)
    assert set(rows.values()) == {3}


def test_the_same_basis_gives_the_same_recording(example_basis, tmp_path):
    """Reproducible recordings: the recording id comes from the input, the entities and their
    frames are the same, and no start-time property is written; a different input gets another
    id (so two designs opened in one viewer stay apart). Only rerun's row ids carry time."""
    from rerun.chunk import RrdReader

    from femodal.viz.views import view_wheel

    paths = [
        view_wheel(example_basis, tmp_path / name, n_frames=n)
        for name, n in (("a", 4), ("b", 4), ("c", 5))
    ]
    ids = [RrdReader(str(p)).recordings()[0].recording_id for p in paths]
    assert ids[0] == ids[1] != ids[2]
    assert rrd_entities(paths[0]) == rrd_entities(paths[1])
    assert rrd_entities(paths[0], static=True) == rrd_entities(paths[1], static=True)
