from pathlib import Path

import numpy as np
import pytest
from sample_wheels import resilient_wheel_job

import femodal as fm
from femodal.errors import InputError

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_example_mesh_is_quadratic_and_tagged(example_mesh):
    assert example_mesh.mesh.t.shape[0] == 3 and example_mesh.nodes.shape[1] == 2
    assert set(example_mesh.boundaries) == {"hub_bore", "tread", "flange", "faces"}
    boundary = example_mesh.mesh.boundary_facets()
    tagged = np.concatenate(list(example_mesh.boundaries.values()))
    # every outer facet in exactly one part
    assert np.array_equal(np.sort(tagged), np.sort(boundary))


def test_tread_is_refined(example_mesh):
    m = example_mesh.mesh
    length = np.linalg.norm(np.diff(m.p[:, m.facets], axis=1)[:, 0], axis=0)
    assert length[example_mesh.boundaries["tread"]].max() < 1.2 * fm.MeshSpec().tread_size_m
    assert length[example_mesh.boundaries["faces"]].max() > 2 * fm.MeshSpec().tread_size_m


def test_contact_point_is_a_node(example_section, example_mesh):
    d = np.min(np.linalg.norm(example_mesh.nodes - np.array(example_section.contact_point), axis=1))
    assert d < 1e-9


def test_msh_round_trip(example_section, tmp_path):
    path = tmp_path / "s.msh"
    written = fm.mesh_section(example_section, fm.MeshSpec(), path=path)
    read = fm.read_msh(path)
    assert np.allclose(written.nodes, read.nodes)
    for name in written.boundaries:
        assert np.array_equal(written.boundaries[name], read.boundaries[name])
    assert np.array_equal(written.regions["wheel"], read.regions["wheel"])


def test_multi_material_mesh_is_conforming():
    job = resilient_wheel_job()
    sm = fm.mesh_section(job.section, job.mesh)
    assert set(sm.regions) == {"tyre", "rubber", "centre"}
    assert "interface" in sm.boundaries and len(sm.boundaries["interface"]) > 0
    # a conforming mesh has no hanging nodes: interior facets have two elements
    f2t = sm.mesh.f2t
    assert np.all(f2t[1, sm.boundaries["interface"]] >= 0)
    assert sum(len(v) for v in sm.regions.values()) == sm.mesh.nelements


def test_bad_mesh_size_names_the_field(example_section):
    with pytest.raises(InputError, match="size_m"):
        fm.mesh_section(example_section, fm.MeshSpec(size_m=12.0))


@pytest.mark.parametrize("scale", [1.0, 0.5, 0.25])
def test_the_node_estimate_is_within_a_factor_of_three_of_gmsh(scale):
    """The estimate that refuses runaway meshes before gmsh starts (femodal.fe.mesh.MAX_NODES)."""
    from femodal.fe.mesh import estimated_nodes

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    spec = fm.MeshSpec().scaled(scale)
    nodes = len(fm.mesh_section(section, spec).nodes)
    assert 1 / 3 < estimated_nodes(section, spec) / nodes < 3
