"""The whole basis (femodal.basis.solve): the harmonics solved in parallel threads give the serial
result bit for bit, and the worker count is checked."""

import numpy as np
import pytest

import femodal as fm
from femodal.basis.solve import solve_harmonics
from femodal.errors import InputError


@pytest.fixture(scope="module")
def coarse():
    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    return section, fm.mesh_section(section, fm.MeshSpec().scaled(2.0))


def test_parallel_harmonics_are_bit_identical_to_the_serial_path(coarse):
    section, mesh = coarse
    serial = fm.solve_modal_basis(section, mesh, f_max_hz=4000.0, n_max=6, workers=1)
    parallel = fm.solve_modal_basis(section, mesh, f_max_hz=4000.0, n_max=6, workers=3)
    assert serial.label == parallel.label and serial.family == parallel.family
    for name in ("f_hz", "shapes", "contact_psi", "residual_flexibility", "label_evidence"):
        assert np.array_equal(getattr(serial, name), getattr(parallel, name), equal_nan=True), name


def test_progress_reports_each_harmonic_in_order(coarse):
    section, mesh = coarse
    seen = []
    fm.solve_modal_basis(section, mesh, f_max_hz=3000.0, n_max=4, workers=2, progress=seen.append)
    assert seen == [0, 1, 2, 3, 4]


def test_workers_must_be_positive(coarse):
    from femodal.fe.harmonics import harmonic_context

    section, mesh = coarse
    ctx = harmonic_context(
        section,
        mesh,
        boundary="clamped",
        rotation_method="fit",
        fit_radius_m=0.02,
    )
    with pytest.raises(InputError, match="workers"):
        solve_harmonics(ctx, 2, 3000.0, workers=0)
