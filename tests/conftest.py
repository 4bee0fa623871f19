"""Shared fixtures: the example wheel solved once per test session."""

from pathlib import Path

import pytest

import femodal as fm

DATA = Path(__file__).resolve().parent / "data"
SHARED = Path(__file__).resolve().parents[2] / "shared"


@pytest.fixture(scope="session")
def example_section():
    return fm.build_wheel_section(fm.EXAMPLE_WHEEL)


@pytest.fixture(scope="session")
def example_mesh(example_section):
    return fm.mesh_section(example_section, fm.MeshSpec())


@pytest.fixture(scope="session")
def example_basis(example_section, example_mesh):
    return fm.solve_modal_basis(example_section, example_mesh, f_max_hz=10000.0, n_max=12)
