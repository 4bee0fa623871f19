"""The Nyquist loop (femodal.rom.squeal.nyquist) against CEA; responsible modes; the analytical
rail."""

import numpy as np
import pytest
from reference_helpers import ding_contact

from femodal.rom.rail_rom import track_rom
from femodal.rom.squeal import (
    complex_eigenvalues,
    nyquist,
    rail_at_contacts,
    responsible_modes,
)


def _pairs(result):
    return sorted(u.f_hz for u in result.unstable)


@pytest.mark.parametrize("mu,slope", [(-0.3, 0.0), (0.3, 1.0)])
def test_cea_and_nyquist_find_the_same_unstable_frequencies(wheel, mu, slope):
    """Weakly unstable roots (sigma << w): the Nyquist crossing on the imaginary axis and the CEA
    root agree to 1 %.

    With a slope of 3 the (2,0) root grows at 157 1/s and its crossing sits
    5 % away from it: the two methods answer different questions for strong instabilities."""
    c = ding_contact(mu, slope=slope)
    rail = rail_at_contacts(track_rom(), [c])
    cea = complex_eigenvalues(wheel, rail, [c], f_max_hz=6000.0)
    nyq = nyquist(wheel, rail, [c], 200.0, 6000.0)
    f_cea = [u.f_hz for u in cea.unstable if u.f_hz > 200.0]
    f_nyq = [x.f_hz for x in nyq.unstable]
    assert len(f_cea) >= 3
    for f in f_cea:  # every CEA root is seen by Nyquist within 1 %
        assert min(abs(g / f - 1) for g in f_nyq) < 0.01
    for g in f_nyq:
        assert min(abs(g / f - 1) for f in f_cea) < 0.01
    assert nyq.n_unstable_roots == 2 * len(f_cea)  # det(I - Q) encircles the origin once per root


def test_responsible_mode_removal(wheel):
    c = ding_contact(-0.3)
    rail = rail_at_contacts(track_rom(), [c])
    res = nyquist(wheel, rail, [c], 900.0, 1100.0)
    assert len(res.unstable) == 1
    found = responsible_modes(res, wheel, rail)
    (crossing,) = found.unstable
    assert [m.label for m in crossing.responsible] == ["(3,0)"]
    assert crossing.responsible[0].member == ""  # the whole pair, not one member
    index = crossing.responsible[0].basis_index
    assert (
        index is not None
        and wheel.modes[[m.basis_index for m in wheel.modes].index(index)].label == "(3,0)"
    )
    assert found.to_dict()["unstable"][0]["responsible_modes"] == ["(3,0)"]
    assert found.to_dict()["unstable"][0]["responsible_basis_modes"] == [index]


def test_nyquist_with_analytical_rail_matches_its_fitted_rom(wheel):
    """The frequency-domain model takes the hysteretic analytical track directly; its fitted
    equivalent modal track (within 1 dB) gives the same unstable frequencies within 1 %."""
    from femodal.rail.track import track_point_mobilities
    from femodal.rom.rail_rom import fit_rail_mobility
    from femodal.rom.squeal import AnalyticRail
    from femodal.rom.statespace import combine

    c = ding_contact(-0.3)
    directions = ("1", "2", "3", "6")
    analytic = AnalyticRail(
        {int(d): (lambda f, d=d: track_point_mobilities(f)[d]) for d in directions}, [c]
    )
    f = np.geomspace(50.0, 6000.0, 400)
    fits = {d: fit_rail_mobility(f, Y, direction=d) for d, Y in track_point_mobilities(f).items()}
    rom = rail_at_contacts(combine([fits[d].model() for d in directions]), [c])
    a = nyquist(wheel, analytic, [c], 300.0, 6000.0)
    r = nyquist(wheel, rom, [c], 300.0, 6000.0)
    assert a.unstable and len(a.unstable) == len(r.unstable)
    for x, y in zip(a.unstable, r.unstable):
        assert y.f_hz == pytest.approx(x.f_hz, rel=0.01)
