"""The contact-geometry job (femodal.rom.wheelrail.job): the library twin of femodal contact."""

import dataclasses

import pytest

from femodal.errors import InputError
from femodal.rom.wheelrail import ContactGeometryJob, TrackSetup, example_contact_job


@pytest.fixture(scope="module")
def example():
    return example_contact_job().run()


def test_the_example_gives_conicity_onsets_and_hertz(example):
    lam = example.lambda_eq_3mm
    assert set(lam) == {"harmonic", "regression"} and 0.1 < lam["harmonic"] < 0.3
    assert example.flange_onset_y_m["right"] == pytest.approx(-example.flange_onset_y_m["left"])
    assert {"a_m", "b_m", "k_hertz_n_per_m"} <= set(example.hertz_at_centre["right"])
    summary = example.summary()
    assert summary["inputs"]["setup"]["gauge_m"] == 1.435 and summary["lambda_eq_3mm"] == lam


def test_conicity_amplitudes_are_a_parameter(example):
    job = dataclasses.replace(example_contact_job(), conicity_amplitudes_m=(0.002, 0.004))
    rows = job.run().conicity
    assert sorted({r["amplitude_m"] for r in rows}) == [0.002, 0.004]
    at4 = {r["method"]: r["lambda_eq"] for r in rows if r["amplitude_m"] == 0.004}
    default = {r["method"]: r["lambda_eq"] for r in example.conicity if r["amplitude_m"] == 0.004}
    assert at4 == default


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(n=2), "[sweep] n"),
        (dict(y_min_m=0.01, y_max_m=-0.01), "[sweep] need"),
        (dict(yaw_rad=0.2), "[sweep] yaw_rad"),
        (dict(normal_load_n=-1.0), "[contact] normal_load_n"),
        (dict(conicity_amplitudes_m=(0.02,)), "[sweep] conicity amplitude"),
        (dict(setup=TrackSetup(gauge_m=1435.0)), "[track] gauge_m"),
        (dict(rail_canted="maybe"), "[track] rail_canted"),
    ],
)
def test_bad_fields_are_named(change, field):
    with pytest.raises(InputError, match=field.replace("[", r"\[").replace("]", r"\]")):
        ContactGeometryJob(**change).check()
