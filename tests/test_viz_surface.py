"""The revolved wheel surface (femodal.viz.surface): watertight, Pappus volume, shapes at theta =
0."""

import numpy as np
import pytest

from femodal.viz.rerun_log import mode_frames
from femodal.viz.surface import (
    outline_loops,
    pappus_volume,
    revolved_surface,
    surface_displacement,
)


@pytest.mark.parametrize("n_theta", [32, 64])
def test_surface_is_watertight_with_pappus_volume(example_basis, n_theta):
    """Flat facets over angle steps d shrink the volume by sin(d)/d exactly (chords of the
    circle)."""
    mesh, _ = revolved_surface(example_basis, n_theta)
    assert mesh.is_watertight
    d = 2 * np.pi / n_theta
    assert mesh.volume == pytest.approx(pappus_volume(example_basis) * np.sin(d) / d, rel=2e-5)
    # the section's own mass check: Pappus volume times density is the body mass of
    # docs/theory/harmonic-fe.md#formulation
    assert pappus_volume(example_basis) * 7850 == pytest.approx(337.541, rel=1e-4)


def test_surface_displacement_at_theta_zero_is_the_basis_shape(example_basis):
    b = example_basis
    i = b.index("(4,0)")
    loops = outline_loops(b.triangles)
    assert b.contact_node in loops[0]
    U = surface_displacement(b, i, loops, 16)
    j = int(np.flatnonzero(loops[0] == b.contact_node)[0])  # angle 0 comes first
    np.testing.assert_allclose(
        U[j], [b.shapes[i, b.contact_node, 0], 0.0, b.shapes[i, b.contact_node, 2]], atol=1e-14
    )
    X = np.zeros((len(U), 3))
    frames = mode_frames(X, U, 8, 2.0)
    np.testing.assert_allclose(frames[0], 2.0 * U)  # frame 0: the shape at full amplitude
    np.testing.assert_allclose(frames[4], -2.0 * U, atol=1e-15)  # half a period later
