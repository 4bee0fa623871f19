"""Names of wheelset modes: axle torsion and bending, and wheel modes with the wheel that carries
them (femodal.wheelset.modes, through femodal.wheelset.job.WheelsetJob)."""

import dataclasses

import numpy as np
import pytest

import femodal as fm
from femodal.basis.solve import SolveOptions
from femodal.wheel.job import WheelJob
from femodal.wheelset.design import EXAMPLE_WHEELSET
from femodal.wheelset.job import WheelsetJob

JOB = WheelsetJob(f_max_hz=2000.0, n_max=4)


@pytest.fixture(scope="module")
def modes():
    return JOB.run()


def test_the_lowest_modes_are_the_axle_torsion_and_bending(modes):
    """T1 and B1 of a passenger wheelset lie at 60-100 Hz (66 and 75 Hz here), with most of their
    strain energy in the axle and the wheels moving as rigid bodies."""
    assert [m.label for m in modes[:2]] == ["T1", "B1"]
    assert all(60 < m.f_hz < 100 and m.strain_share["axle"] > 0.7 for m in modes[:2])
    assert len({m.label for m in modes}) == len(modes)


def test_the_wheel_modes_of_n_2_and_up_are_the_lone_wheels(modes):
    """For n >= 2 the axle barely moves: each wheel mode is the lone wheel's (clamped at its bore),
    MAC above 0.95 and within 2 % in frequency (measured: 0.0 % for (n,0), 1.0 % for (2,1): on
    the axle the bore is not quite clamped), and comes once per wheel (the two a hair apart: the
    symmetric wheelset's pair, each wheel's motion its own)."""
    lone = WheelJob(
        section=fm.build_wheel_section(EXAMPLE_WHEELSET.right),
        design=EXAMPLE_WHEELSET.right,
        mesh=JOB.mesh,
        solve=SolveOptions(f_max_hz=3e3, n_max=JOB.n_max),
    ).run(workers=1)
    wheel = [m for m in modes if m.n >= 2 and m.carrier != "axle"]
    assert wheel and all(m.mac > 0.95 for m in wheel)
    for m in wheel:
        f_lone = lone.f_hz[lone.index(m.wheel_label)]
        assert m.f_hz == pytest.approx(f_lone, rel=2e-2), m.label
    for label in {m.wheel_label for m in wheel}:
        pair = sorted(m.f_hz for m in wheel if m.wheel_label == label)
        assert len(pair) == 2 and pair[1] / pair[0] - 1 < 1e-3, label


def test_the_n_0_and_1_wheel_modes_couple_through_the_axle_into_symmetric_pairs(modes):
    """(0,0) and (1,0) of the two wheels are split by the axle into symmetric and antisymmetric
    modes, both wheels moving (about half the wheels' kinetic energy each)."""
    for label in ("(0,0)", "(1,0)"):
        pair = [m for m in modes if m.wheel_label == label]
        assert sorted(m.symmetry for m in pair) == ["antisymmetric", "symmetric"]
        for m in pair:
            right, left = m.kinetic_share["wheel_right"], m.kinetic_share["wheel_left"]
            assert right / (right + left) == pytest.approx(0.5, abs=0.05)
        assert abs(pair[0].f_hz / pair[1].f_hz - 1) > 0.05  # the axle's coupling is strong


def test_a_worn_wheel_localises_the_wheel_modes():
    """With the left rim 10 mm thinner, every n >= 2 wheel mode lives on one wheel and says so
    (R or L), the left one lower."""
    worn = dataclasses.replace(
        EXAMPLE_WHEELSET, left=dataclasses.replace(EXAMPLE_WHEELSET.left, rim_depth_m=0.055)
    )
    modes = dataclasses.replace(JOB, design=worn, n_max=3).run()
    wheel = [m for m in modes if m.n >= 2 and m.carrier != "axle"]
    assert {m.carrier for m in wheel} == {"right", "left"}
    assert all(m.label.endswith(m.carrier[0].upper()) for m in wheel)
    f = {m.label: m.f_hz for m in wheel}
    assert f["(2,0)L"] < f["(2,0)R"] and np.isfinite(list(f.values())).all()
