"""Shared fixtures: the example wheel solved once per test session, and files made from it; and
the validation record (``validation``), from which the docs' validation page is built."""

import fcntl
import json
import os
from pathlib import Path

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

import femodal as fm

if int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1")) > 1:
    # xdist runs a process per core: BLAS threads on top of them oversubscribe the cores, and
    # OpenBLAS's waiting threads spin (the default run took 209 s with them, 154 s without).
    # The variables reach the commands that tests start as subprocesses.
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"
    _ONE_BLAS_THREAD = threadpool_limits(1)

pytest_plugins = ["study_fixtures"]

VALIDATION_FILE = Path(__file__).resolve().parents[1] / "build" / "validation.json"
_RECORDS: dict[tuple[str, str], dict] = {}


@pytest.fixture
def validation():
    """``validation(case, quantity, reference, measured, tolerance, source)``: record one published
    comparison (case: the section anchor of docs/validation.md); returns the relative deviation.
    ``tolerance`` is relative unless given as a string (e.g. ``"0.02 abs"``)."""

    def record(
        case: str, quantity: str, reference: float, measured: float, tolerance, source: str
    ) -> float:
        deviation = float(measured) / float(reference) - 1 if reference else float(measured)
        if isinstance(tolerance, str):
            text, ok = tolerance, None
        else:
            text, ok = f"{100 * tolerance:g} %", abs(deviation) <= tolerance
        _RECORDS[(case, quantity)] = {
            "case": case,
            "quantity": quantity,
            "reference": float(reference),
            "measured": float(measured),
            "deviation": f"{100 * deviation:+.2f} %" if reference else f"{deviation:+.3g}",
            "tolerance": text,
            "within": ok,
            "source": source,
        }
        return deviation

    return record


def pytest_sessionfinish(session, exitstatus):
    """Merge this run's records into build/validation.json (a partial run keeps the others).

    Each pytest-xdist worker merges its own records; a lock file orders the workers, and the
    file is replaced atomically."""
    if not _RECORDS:
        return
    VALIDATION_FILE.parent.mkdir(exist_ok=True)
    with open(VALIDATION_FILE.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        old = json.loads(VALIDATION_FILE.read_text()) if VALIDATION_FILE.exists() else []
        merged = {(r["case"], r["quantity"]): r for r in old}
        merged.update(_RECORDS)
        records = sorted(merged.values(), key=lambda r: (r["case"], r["quantity"]))
        tmp = VALIDATION_FILE.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps(records, indent=1))
        os.replace(tmp, VALIDATION_FILE)


@pytest.fixture(scope="session")
def example_section():
    return fm.build_wheel_section(fm.EXAMPLE_WHEEL)


@pytest.fixture(scope="session")
def example_mesh(example_section):
    return fm.mesh_section(example_section, fm.MeshSpec())


@pytest.fixture(scope="session")
def example_basis(example_section, example_mesh):
    return fm.solve_modal_basis(example_section, example_mesh, f_max_hz=10000.0, n_max=12)


@pytest.fixture(scope="session")
def basis_file(example_basis, tmp_path_factory):
    path = tmp_path_factory.mktemp("basis") / "basis.h5"
    fm.save_basis(example_basis, path)
    return path


@pytest.fixture(scope="session")
def rail_file(tmp_path_factory):
    """A rail.h5 of the analytical track's point mobilities (no waveguide solve)."""
    from femodal.rail import RailResult, save_rail_result
    from femodal.rail.track import track_point_mobilities

    f = np.geomspace(20.0, 6000.0, 300)
    T = track_point_mobilities(f)
    Y = np.zeros((1, len(f), 3, 3), dtype=complex)
    for k, d in enumerate("123"):
        Y[0, :, k, k] = T[d]
    result = RailResult(
        f_hz=f,
        kappa=np.full((len(f), 1), np.nan + 0j),
        branches=[],
        cut_on_hz=np.zeros(0),
        cut_on_labels=[],
        points_m=np.zeros((1, 2)),
        mobility=Y,
        mobility_contact=Y,
        model=None,
    )
    folder = tmp_path_factory.mktemp("rail")
    save_rail_result(result, folder)
    return folder / "rail.h5"


@pytest.fixture(scope="session")
def on_pads():
    """60E1 on the example's pads, 20 mm mesh."""
    from reference_helpers import RAIL_PAD

    from femodal.fe.mesh import MeshSpec
    from femodal.rail import RailSpec, build_rail_model

    return build_rail_model(RailSpec(pad=RAIL_PAD), MeshSpec(size_m=0.02, tread_size_m=0.02))


@pytest.fixture(scope="session")
def free_rail():
    """60E1 without support, nearly undamped, 20 mm mesh."""
    from femodal.fe.mesh import MeshSpec
    from femodal.rail import RailSpec, build_rail_model

    return build_rail_model(
        RailSpec(pad=None, loss_factor=1e-4), MeshSpec(size_m=0.02, tread_size_m=0.02)
    )


@pytest.fixture(scope="session")
def coarse():
    """60E1 on pads on a coarse mesh (dense reference solutions stay affordable)."""
    from reference_helpers import RAIL_PAD

    from femodal.fe.mesh import MeshSpec
    from femodal.rail import RailSpec, build_rail_model

    return build_rail_model(
        RailSpec(pad=RAIL_PAD), MeshSpec(size_m=0.03, tread_size_m=0.01, tread_band_m=0.02)
    )


@pytest.fixture(scope="session")
def example_result():
    """The rail example solved (400 frequencies)."""
    from femodal.rail import example_rail_job

    return example_rail_job().run()


@pytest.fixture(scope="session")
def wheel(example_basis):
    """The example wheel's ROM between 300 Hz and 6 kHz at Ding's contact (mu = 0.3)."""
    from reference_helpers import ding_contact

    from femodal.rom.wheel_rom import wheel_rom

    return wheel_rom(
        example_basis, f_min_hz=300.0, f_max_hz=6000.0, contacts=[ding_contact(0.3)]
    ).model


@pytest.fixture(scope="session")
def coarse_wheelset():
    """The example wheelset on a coarse mesh to 2.5 kHz, n <= 3, with its journal reduction."""
    from femodal.wheelset.job import WheelsetJob

    job = WheelsetJob(mesh=fm.MeshSpec(size_m=0.03, tread_size_m=0.012), f_max_hz=2500.0, n_max=3)
    return job, job.solve()
