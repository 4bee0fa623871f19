"""Labels across a family of solid wheels, 600 to 1000 mm: the (n,0)/(n,1) ladder for every n
from 0 to 12, no repeat label below 6 kHz, low-confidence labels below 5 %.

The small wheels are where the energy rule alone guessed: at n = 0 and 1 their hub and web move
in plane while the rim rocks out of it, so the (0,1) and (1,1) modes split their energy evenly
and were labelled radial or circumferential ((0,r), then the true (0,r) became (0,r)#2). The
corners of the family run by default, the whole grid in the slow run.
"""

import itertools

import numpy as np
import pytest

import femodal as fm
from femodal.basis.solve import SolveOptions
from femodal.wheel.job import WheelJob

RADII_M = (0.30, 0.34, 0.40, 0.46, 0.50)
WEBS_M = (0.018, 0.028)
OFFSETS_M = (-0.02, 0.0, 0.015)
CORNERS = {(0.30, 0.018, -0.02), (0.30, 0.028, 0.015), (0.50, 0.018, 0.015), (0.50, 0.028, -0.02)}


def _design(radius: float, web: float, offset: float) -> fm.WheelDesign:
    """A solid wheel of the family: tram-like proportions below 0.4 m radius, main-line above."""
    small = radius < 0.4
    return fm.WheelDesign(
        nominal_radius_m=radius,
        web_thickness_m=web,
        web_offset_m=offset,
        web_curvature_m=0.0 if small else 0.01,
        rim_width_m=0.12 if small else 0.135,
        rim_depth_m=0.05 if small else 0.065,
        hub_bore_radius_m=0.075 if small else 0.095,
        hub_outer_radius_m=0.11 if small else 0.14,
        hub_length_m=0.13 if small else 0.175,
        hub_offset_m=-0.02 if small else -0.03,
        fillet_radius_m=0.015 if small else 0.02,
    )


def _cases():
    for key in itertools.product(RADII_M, WEBS_M, OFFSETS_M):
        marks = () if key in CORNERS else (pytest.mark.slow,)
        yield pytest.param(*key, marks=marks, id="r{}-web{}-off{}".format(*key))


def _ladder_faults(basis: fm.ModalBasis) -> list[str]:
    faults = []
    for n in range(13):
        axial = sorted(
            (f, label)
            for f, label, nn, family in zip(basis.f_hz, basis.label, basis.n, basis.family)
            if nn == n and family == "axial"
        )
        if not axial:
            continue  # (n,0) above the band
        if axial[0][1] != f"({n},0)":
            faults.append(f"n = {n}: lowest axial mode is {axial[0][1]}")
        if len(axial) > 1 and axial[1][1] != f"({n},1)":
            faults.append(f"n = {n}: second axial mode is {axial[1][1]}")
    return faults


@pytest.mark.parametrize("radius, web, offset", _cases())
def test_labels_of_the_solid_wheel_family(radius, web, offset):
    design = _design(radius, web, offset)
    job = WheelJob(
        section=fm.build_wheel_section(design),
        design=design,
        solve=SolveOptions(f_max_hz=10e3, n_max=12),
    )
    basis = job.run(workers=2)
    assert _ladder_faults(basis) == []
    # a second torsional mode of n = 0 (u_theta alone, exactly uncoupled from the meridional
    # motion at n = 0) is a true higher member of (0,c): the one repeat the rules may give
    repeats = [
        label
        for label, f, n, share in zip(basis.label, basis.f_hz, basis.n, basis.contact_share)
        if "#" in label and f < 6e3 and not (n == 0 and share[1] > 0.999)
    ]
    assert repeats == []
    low = [row["label"] for row in basis.mode_table() if row["low_confidence"]]
    assert len(low) < 0.05 * basis.n_modes, low
    # the n = 0 and n = 1 axial rungs of the small wheels sit where the energy rule guessed
    assert {"(0,1)", "(1,1)"} <= set(basis.label)
    assert np.all(np.diff([basis.f_hz[basis.index(f"(0,{m})")] for m in (0, 1)]) > 0)
