"""The mode atlas (femodal.viz.atlas): every non-rigid mode once, in its n column and family row."""

from femodal.viz.atlas import atlas_layout, mode_atlas_figure
from femodal.viz.plots import save_figure


def test_every_mode_has_one_panel_in_its_column(example_basis, tmp_path):
    b = example_basis
    layout = atlas_layout(b, 6000.0)
    shown = sorted(layout.values())
    expected = [i for i in range(b.n_modes) if b.f_hz[i] <= 6000.0 and b.family[i] != "rigid"]
    assert shown == expected
    for (row, n), i in layout.items():
        assert b.n[i] == n
    rows_of = {b.family[i]: [] for i in shown}
    for (row, _), i in layout.items():
        rows_of[b.family[i]].append(row)
    assert (
        max(rows_of["axial"])
        < min(rows_of["radial"])
        <= max(rows_of["radial"])
        < min(rows_of["circumferential"])
    )
    png, svg = save_figure(mode_atlas_figure(b, 6000.0), tmp_path / "atlas")
    assert svg.stat().st_size < 1e6 and png.stat().st_size > 1e4
    axial = [(row, i) for (row, n), i in layout.items() if n == 3 and b.family[i] == "axial"]
    # (3,0) above (3,1) above ...
    assert [b.m[i] for _, i in sorted(axial)] == sorted(b.m[i] for _, i in axial)
