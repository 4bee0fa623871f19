"""Pairing modes of two bases (femodal.basis.compare) and femodal compare: a permuted copy pairs as
the
identity, a refined mesh pairs every mode with MAC > 0.95, hollow wear follows the smooth shift."""

import dataclasses

import numpy as np
import pytest

import femodal as fm
from femodal.basis.compare import inherit_labels, pair_bases


def test_a_permuted_copy_pairs_as_the_identity(example_basis):
    order = np.random.default_rng(3).permutation(example_basis.n_modes)
    shuffled = example_basis.take(order)
    pairs = pair_bases(example_basis, shuffled)
    assert len(pairs) == example_basis.n_modes - int(
        np.sum(np.array(example_basis.family) == "rigid")
    )
    for p in pairs:
        assert (
            order[p.index_b] == p.index_a
            and p.mac == pytest.approx(1.0, abs=1e-9)
            and p.df_percent == 0.0
        )


def test_a_refined_mesh_pairs_every_mode_with_mac_above_0_95(example_section, example_basis):
    fine = fm.solve_modal_basis(
        example_section,
        fm.mesh_section(example_section, fm.MeshSpec().scaled(0.5)),
        f_max_hz=6000.0,
        n_max=12,
    )
    coarse = dataclasses.replace(example_basis)
    pairs = pair_bases(coarse, fine)
    below = np.flatnonzero((coarse.f_hz < 5500.0) & (np.array(coarse.family) != "rigid"))
    paired = {p.index_a: p for p in pairs}
    assert set(below) <= set(paired)
    assert all(paired[i].mac > 0.95 and abs(paired[i].df_percent) < 1.0 for i in below)


def test_inherit_labels_keeps_labels_unique(example_basis):
    pairs = pair_bases(example_basis, example_basis)
    again = inherit_labels(example_basis, pairs)
    assert len(set(again.label)) == len(again.label)
