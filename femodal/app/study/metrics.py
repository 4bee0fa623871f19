"""Per-wheel metrics of a study: mode tracking across states (label and MAC, not sorting),
coupling-prone mode pairs with their two-mode critical friction, and the propensity score."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ...basis.compare import pair_bases
from ...basis.mobility import contact_shapes
from ...basis.modal import ModalBasis
from ...rom.squeal.twomode import TwoModeModel, modes_from_basis

__all__ = ["sample_points", "track_modes", "coupling_pairs", "propensity_score"]


def sample_points(basis: ModalBasis, below_radius_m: float, max_points: int = 300) -> np.ndarray:
    """Vertex nodes (r, z) of ``basis`` below a radius (inside every worn state), at most
    ``max_points``."""
    vertices = np.unique(basis.triangles[:, :3])
    pts = basis.nodes[vertices]
    pts = pts[pts[:, 0] < below_radius_m]
    if len(pts) > max_points:
        pts = pts[np.linspace(0, len(pts) - 1, max_points).round().astype(int)]
    return pts


def track_modes(
    bases: Sequence[ModalBasis], points: Sequence[np.ndarray], min_mac: float = 0.5
) -> list[np.ndarray]:
    """Track id of every mode of every state: modes of the reference (state 0) keep their index;
    each later state is paired with the previous one by :func:`femodal.basis.compare.pair_bases` at
    corresponding points (``points[k]`` for state k: the same material points, scaled with a scaled
    section) (-1: no partner with MAC >= ``min_mac``)."""
    ids = [np.arange(bases[0].n_modes)]
    for k, (b_prev, b) in enumerate(zip(bases[:-1], bases[1:]), start=1):
        track = np.full(b.n_modes, -1)
        for p in pair_bases(b_prev, b, points=points[k - 1], points_b=points[k], min_mac=min_mac):
            track[p.index_b] = ids[-1][p.index_a]
        ids.append(track)
    return ids


def coupling_pairs(
    basis: ModalBasis,
    k_hertz: float,
    contact_angle_deg: float,
    side: str = "right",
    f_tolerance: float = 0.02,
    f_min_hz: float = 300.0,
    psi: np.ndarray | None = None,
) -> list[dict]:
    """Pairs of modes within ``f_tolerance`` (relative) of each other whose contact shapes move
    the contact point in different directions (mode-coupling candidates), with the two-mode
    critical friction (either sign of mu, |mu| <= 1) at the contact angle; ``psi``: the
    cylindrical shapes at the contact's own point (default the basis's contact node)."""
    shapes = contact_shapes(basis, side, psi=psi)[:, 1:3]
    norm = np.linalg.norm(shapes, axis=1)
    keep = np.flatnonzero((basis.f_hz >= f_min_hz) & (norm > 1e-6))
    out = []
    for a_, i in enumerate(keep):
        for j in keep[a_ + 1 :]:
            if abs(basis.f_hz[j] / basis.f_hz[i] - 1) > f_tolerance:
                continue
            sine = abs(shapes[i, 0] * shapes[j, 1] - shapes[i, 1] * shapes[j, 0])
            sine /= norm[i] * norm[j]
            if sine < 0.1:  # parallel contact shapes cannot couple through the contact
                continue
            model = TwoModeModel(
                modes_from_basis(basis, [basis.label[i], basis.label[j]], side, psi=psi),
                k_hertz,
            )
            crit = [
                c
                for c in (
                    model.critical_friction(contact_angle_deg, mu_sign=s) for s in (1.0, -1.0)
                )
                if c is not None
            ]
            best = min(crit, key=lambda c: c.mu) if crit else None
            out.append(
                {
                    "modes": [basis.label[i], basis.label[j]],
                    "f_hz": [float(basis.f_hz[i]), float(basis.f_hz[j])],
                    "shape_angle_sine": float(sine),
                    "critical_mu": None if best is None else best.mu,
                    "flutter_hz": None if best is None else best.f_hz,
                }
            )
    return out


def propensity_score(
    occurrence_percent: Sequence[float], pairs: Sequence[dict], mu_limit: float = 0.6
) -> float:
    """Squeal propensity of a wheel: the expected number of squealing one-third-octave bands per
    variant (sum of P_b / 100 over the bands) plus 0.1 for every coupling-prone pair that
    flutters below |mu| = ``mu_limit`` on a rigid rail. Higher is worse."""
    prone = sum(1 for p in pairs if p["critical_mu"] is not None and p["critical_mu"] <= mu_limit)
    return float(np.sum(occurrence_percent) / 100.0 + 0.1 * prone)
