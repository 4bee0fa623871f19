"""Elastic load sharing between contact points (femodal.rom.wheelrail.loads)."""

import dataclasses

import numpy as np
import pytest

from femodal.rom.wheelrail.loads import share_load


class _Pair:
    """Stands in for a placed pair: point_hertz is patched to give each point a Hertz constant."""


def _points(gaps, angles):
    from femodal.rom.wheelrail.search import ContactPointGeometry

    base = ContactPointGeometry(
        side="right",
        point=0,
        y_wheel_m=0.0,
        y_rail_m=0.0,
        u_m=0.75,
        contact_angle_deg=0.0,
        wheel_angle_deg=0.0,
        rail_angle_deg=0.0,
        alpha_deg=0.0,
        rolling_radius_m=0.46,
        gap_m=0.0,
        normal_gap_m=0.0,
        s_wheel_m=0.0,
        s_rail_m=0.0,
    )
    return [
        dataclasses.replace(base, gap_m=g, contact_angle_deg=a, point=int(a > 40))
        for g, a in zip(gaps, angles)
    ]


@pytest.fixture
def hertz_constant(monkeypatch):
    """Each point's Hertz approach at 62 kN from a constant C (N = C d^1.5): 80 um for C0."""
    from types import SimpleNamespace

    import femodal.rom.wheelrail.loads as loads

    def fake(pair, p, load):
        c = 62e3 / (80e-6) ** 1.5 * (2.0 if p.point == 1 else 1.0)
        return SimpleNamespace(approach_m=(load / c) ** (2 / 3))

    monkeypatch.setattr(loads, "point_hertz", fake)


def test_equal_points_share_equally(hertz_constant):
    n = share_load(_Pair(), _points([0.0, 0.0], [2.0, 2.0]), 62e3)
    assert n[0] == pytest.approx(n[1], rel=1e-12)
    assert sum(v * np.cos(np.radians(2.0)) for v in n) == pytest.approx(62e3, rel=1e-10)


def test_a_gap_larger_than_the_approach_leaves_the_point_unloaded(hertz_constant):
    n = share_load(_Pair(), _points([0.0, 5e-4], [2.0, 65.0]), 62e3)
    assert n[1] == 0.0 and n[0] * np.cos(np.radians(2.0)) == pytest.approx(62e3, rel=1e-10)


def test_flange_takes_load_continuously_as_its_gap_closes(hertz_constant):
    """Sum N_j cos delta_j = Q at every gap; the flange's share grows continuously from 0 as its
    vertical gap falls below the approach (70 degrees: its normal gap is a third of the
    vertical)."""
    gaps = np.linspace(2e-4, 0.0, 41)
    shares = []
    for g in gaps:
        n = share_load(_Pair(), _points([0.0, g], [2.0, 70.0]), 62e3)
        total = n[0] * np.cos(np.radians(2.0)) + n[1] * np.cos(np.radians(70.0))
        assert total == pytest.approx(62e3, rel=1e-10)
        shares.append(n[1])
    shares = np.array(shares)
    assert shares[0] == 0.0 and shares[-1] > 0 and np.all(np.diff(shares) >= -1e-9)
    assert np.abs(np.diff(shares)).max() < 0.2 * shares[-1]
