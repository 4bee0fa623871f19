"""A passive multi-point rail model fitted to the waveguide's mobility matrix (rail.h5 transfer).

Y_ij(w) = sum_k i w phi_ik phi_jk / (w_k^2 - w^2 + 2 i zeta_k w_k w): common poles, real rank-1
residues. Every term is the mobility of a mass-normalised mode with positive damping, so the model
is passive and stable by construction (:func:`rom.statespace.passivity_margin` checks it anyway).

The fit is a bounded nonlinear least-squares problem in (log w_k, log zeta_k, phi_k) with an
analytic Jacobian, on the relative error of the entries that are not negligible. The along-rail
direction (x) decouples from the cross-section (y, z) at x = 0 and is fitted on its own. On a
symmetric rail the modes are symmetric (no lateral motion at the head centre) or antisymmetric (no
vertical motion there): ``masks`` says which shape components of each mode are free, so that the
lateral-vertical cross term at the centre is exactly zero.

``[rail] model = "safe"`` of the squeal jobs uses it (:func:`waveguide_rail_model`); the fit's
accuracy on the example rail is in docs/theory/rail-waveguide.md#in-the-loop. A starting
damping of 0.1 is far more robust than 0.3.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import block_diag

from femodal.errors import InputError

from .rail_matrix_fit import (
    RailMatrixFit,
    default_seeds,
    fit_rail_matrix,
    matrix_mobility,
    symmetric_masks,
)
from .squeal.sources import contact_outputs, rail_rotation
from .statespace import ContactFrame, ModalModel, ModeId

__all__ = [
    "RailMatrixFit",
    "fit_rail_matrix",
    "matrix_mobility",
    "symmetric_masks",
    "default_seeds",
    "rail_points_for",
    "waveguide_rail_model",
]


def rail_points_for(
    points_y_m: np.ndarray, lateral_m: np.ndarray, tolerance_m: float = 5e-4
) -> tuple[np.ndarray, float]:
    """Indices of the stored crown points at the contacts' lateral positions on the rail head and
    the mirror sign (+1, or -1 when every position is on the negative side of a symmetric rail).

    Parameters
    ----------
    points_y_m : numpy.ndarray
        The stored crown points' lateral positions, m.
    lateral_m : numpy.ndarray
        The contacts' lateral positions, m.
    tolerance_m : float
        Largest distance of a match, m.

    Returns
    -------
    tuple of (numpy.ndarray, float)
        The point indices and the mirror sign (dimensionless).
    """
    lateral = np.asarray(lateral_m, dtype=float)
    if np.any(lateral > tolerance_m) and np.any(lateral < -tolerance_m):
        raise InputError(
            "[rail] model = 'safe': the contacts lie on both sides of the head centre; give points "
            "on one side "
            "(the rail is mirrored for the other)."
        )
    sign = -1.0 if np.any(lateral < -tolerance_m) else 1.0
    index = []
    for y in sign * lateral:
        k = int(np.argmin(np.abs(points_y_m - y)))
        if abs(points_y_m[k] - y) > tolerance_m:
            raise InputError(
                f"[rail] model = 'safe': no rail.h5 response point at y = {y * 1e3:.1f} mm (it has "
                f"{[round(v * 1e3, 1) for v in points_y_m]} mm); add it to [rail] "
                f"response_y_m of the rail job."
            )
        index.append(k)
    return np.array(index), sign


def waveguide_rail_model(
    f_hz,
    transfer,
    points_y_m,
    contacts,
    side: str,
    spin=None,
    seeds_base: int = 6,
    cross_terms: bool = True,
    cut_on_hz=(),
):
    """A passive rail model at the ``contacts`` (outputs ``name.1 .2 .3 .6``, each contact's frame)
    from the waveguide's mobility matrix ``transfer`` (n_f, 3 P, 3 P, rail axes x, y, z of the
    points ``points_y_m``): the x block and the (y, z) block fitted with :func:`fit_rail_matrix`
    (symmetric/antisymmetric masks when a contact is at the head centre; the section's cut-on
    frequencies ``cut_on_hz`` join the starting poles: the sharp cut-on peaks need a pole each), the
    spin from ``spin``
    (a one-output ModalModel ``"6"``, e.g. the analytical beam's fit, shared by every contact).

    The rail's section y points to the field side: e2 of the right wheel's contact frame is +y and
    the left's -y; e3 (into the rail) is -z. ``cross_terms=False`` keeps the point mobilities of
    each direction only (no lateral-vertical and no transfer terms), for comparison. Returns (model,
    fits).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    transfer : numpy.ndarray
        Mobility matrix (n_f, 3 P, 3 P), m/(s N).
    points_y_m : numpy.ndarray
        The points' (y, z), m.
    contacts : sequence of ContactPoint
        The contacts.
    side : {"right", "left"}
        The wheel.
    spin : ModalModel, optional
        The spin model (rad/(s N m)).
    seeds_base : int
        Log-spaced seeds per fit.
    cross_terms : bool
        Keep the lateral-vertical and transfer terms.
    cut_on_hz : array_like
        The section's cut-on frequencies, Hz.

    Returns
    -------
    tuple of (ModalModel, tuple of RailMatrixFit)
        The rail model (1/s^2, 1/s, kg^-1/2) and the two fits.
    """
    lateral = np.array([(1.0 if side == "right" else -1.0) * c.offset_m[1] for c in contacts])
    index, mirror = rail_points_for(np.asarray(points_y_m)[:, 0], lateral)
    points = np.unique(index)
    # the head centre first, if there
    points = points[np.argsort(np.abs(np.asarray(points_y_m)[points, 0]))]
    at_centre = abs(np.asarray(points_y_m)[points[0], 0]) < 5e-4
    flip = np.array([1.0, mirror, 1.0])  # y of mirrored points
    rows_x = [3 * p for p in points]
    rows_yz = [3 * p + k for p in points for k in (1, 2)]
    signs_yz = np.array([flip[k] for _ in points for k in (1, 2)])
    T = np.asarray(transfer)
    Yx = T[:, rows_x][:, :, rows_x]
    Yyz = T[:, rows_yz][:, :, rows_yz] * np.outer(signs_yz, signs_yz)[None]
    if cross_terms:
        fit_x = fit_rail_matrix(
            f_hz, Yx, np.append(default_seeds(f_hz, Yx[:, 0, 0], max(seeds_base // 2, 3)), 20e3)
        )
        fit_yz = _cross_section_fit(
            f_hz, Yyz, len(points), at_centre, np.asarray(cut_on_hz, dtype=float), seeds_base
        )
    else:
        fit_x, fit_yz = (_diagonal_fit(f_hz, Y, seeds_base) for Y in (Yx, Yyz))
    shapes = _contact_shapes(contacts, index, points, side, fit_x, fit_yz, spin)
    n_x = len(fit_x.f_hz)
    f_n = np.concatenate([fit_x.f_hz, fit_yz.f_hz])
    zeta = np.concatenate([fit_x.zeta, fit_yz.zeta])
    w = 2 * np.pi * f_n
    K = np.diag(w**2)
    C = np.diag(2 * zeta * w)
    if spin is not None:
        K, C = block_diag(K, spin.stiffness), block_diag(C, spin.damping)
    modes = tuple(
        ModeId(label=f"rail {'x' if k < n_x else 'yz'} {k}: {f:.0f} Hz") for k, f in enumerate(f_n)
    ) + (tuple(spin.modes) if spin is not None else ())
    model = ModalModel(
        stiffness=K,
        damping=C,
        shapes=shapes,
        outputs=contact_outputs(contacts),
        modes=modes,
        frames=tuple(ContactFrame.of(c) for c in contacts),
    )
    return model, (fit_x, fit_yz)


def _contact_shapes(contacts, index, points, side: str, fit_x, fit_yz, spin) -> np.ndarray:
    """The fitted modes' shapes at each contact's outputs (1, 2, 3, 6 in its frame): the x fit,
    the (y, z) fit with e2 toward the field side and e3 into the rail, and the spin."""
    e2 = 1.0 if side == "right" else -1.0
    n_x, n_yz = len(fit_x.f_hz), len(fit_yz.f_hz)
    n_spin = 0 if spin is None else spin.n_modes
    shapes = np.zeros((4 * len(contacts), n_x + n_yz + n_spin))
    for c_i, (contact, p) in enumerate(zip(contacts, index)):
        local = int(np.flatnonzero(points == p)[0])
        block = np.zeros((4, shapes.shape[1]))
        block[0, :n_x] = fit_x.phi[:, local]
        block[1, n_x : n_x + n_yz] = e2 * fit_yz.phi[:, 2 * local]
        block[2, n_x : n_x + n_yz] = -fit_yz.phi[:, 2 * local + 1]
        if spin is not None:
            block[3, n_x + n_yz :] = spin.shapes[spin.outputs.index("6")]
        shapes[4 * c_i : 4 * c_i + 4] = rail_rotation(contact.contact_angle_deg) @ block
    return shapes


def _diagonal_fit(f_hz, Y, seeds_base: int) -> RailMatrixFit:
    """Each diagonal entry fitted by modes that move only its own component (no coupling at all)."""
    n = Y.shape[1]
    diagonal = np.zeros_like(Y)
    diagonal[:, np.arange(n), np.arange(n)] = Y[:, np.arange(n), np.arange(n)]
    seeds = [np.append(default_seeds(f_hz, Y[:, k, k], seeds_base), 20e3) for k in range(n)]
    masks = np.vstack([np.tile(np.arange(n) == k, (len(s), 1)) for k, s in enumerate(seeds)])
    return fit_rail_matrix(f_hz, diagonal, np.concatenate(seeds), masks)


def _cross_section_fit(
    f_hz, Y, n_points: int, at_centre: bool, cut_on_hz: np.ndarray, seeds_base: int
) -> RailMatrixFit:
    """The (y, z) block from two starts, the more promising first and the other only when the
    first leaves an entry above 1 dB rms: with the section's cut-on frequencies among the starting
    poles (best when the head centre is a point: its sharp cut-on peaks need a pole each) and
    without them (best off centre, where they can trap the fit); the better fit is kept."""
    cut = cut_on_hz[(cut_on_hz > 100.0) & (cut_on_hz < 6000.0)]

    def start(with_cut: bool) -> RailMatrixFit:
        extra = cut if with_cut else np.zeros(0)
        base = seeds_base if with_cut else seeds_base + 2
        sy, sz = (
            np.append(np.union1d(default_seeds(f_hz, Y[:, k, k], base), extra), 20e3)
            for k in (0, 1)
        )
        # symmetric (vertical-type) modes start from the vertical peaks, antisymmetric from the
        # lateral
        masks = symmetric_masks(n_points - 1, len(sz), len(sy)) if at_centre else None
        return fit_rail_matrix(
            f_hz,
            Y,
            np.concatenate([sz, sy]),
            masks,
            n_fit=120 if with_cut else 160,
            max_nfev=150 if with_cut else 200,
        )

    first = start(at_centre and len(cut) > 0)
    if first.rms_error_db.max() <= 1.0 or not len(cut):
        return first
    second = start(not (at_centre and len(cut) > 0))
    return min((first, second), key=lambda fit: fit.rms_error_db.max())
