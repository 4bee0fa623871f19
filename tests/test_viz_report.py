"""The HTML report (femodal.viz.report)."""

import json

import pytest

from femodal.basis.files import save_basis, write_modes_json
from femodal.errors import InputError


def test_report_gathers_tables_and_figures(example_basis, tmp_path):
    from femodal.viz.report import write_report

    save_basis(example_basis, tmp_path / "basis.h5")
    write_modes_json(example_basis, tmp_path / "modes.json")
    (tmp_path / "squeal.json").write_text(
        json.dumps(
            {
                "cea": {
                    "unstable": [
                        {
                            "f_hz": 355.7,
                            "growth_rate_per_s": 2.6,
                            "mechanism": "falling friction",
                            "wheel_participation": {"(2,0)": 1.0},
                        }
                    ]
                },
                "nyquist": {
                    "unstable": [{"f_hz": 355.7, "loop_gain": 11.6, "responsible_modes": ["(2,0)"]}]
                },
            }
        )
    )
    page = write_report(tmp_path, command="femodal report out/example").read_text()
    assert "(4,0)" in page and "falling friction" in page and page.count("<img") >= 2
    # provenance and the full mode table: m, multiplicity, contact shares, label confidence
    assert "femodal 0." in page and " UTC; from " in page and "modes.json" in page
    assert "<code>femodal report out/example</code>" in page
    assert "contact r / c / z" in page and "mult." in page and "energy" in page
    assert (tmp_path / "figures" / "wheel_mobility.svg").exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(InputError, match="no femodal results"):
        write_report(empty)
