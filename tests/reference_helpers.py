"""Reference helpers shared by several test files: the test rail's pads and coarse mesh, dense
rail waves (too slow for the library, exact enough for checks) and image statistics of rendered
PNGs."""

import numpy as np
import scipy.linalg as la

from femodal.fe.mesh import MeshSpec
from femodal.rail import EXAMPLE_PAD, WaveSet, waves_from_pencil

RAIL_PAD = EXAMPLE_PAD
"""Resilient pads of the test track (100 MN/m per pad every 0.6 m, loss factor 0.25)."""
COARSE_RAIL_MESH = MeshSpec(size_m=0.03, tread_size_m=0.03)


def dense_waves(ops, f_hz: float) -> WaveSet:
    """Every positive-going wave of the full model: dense eigen solution of the lambda = kappa^2
    pencil."""
    A, B = ops.pencil(2 * np.pi * f_hz)
    lam, W = la.eig(-la.solve(B.toarray(), A.toarray()))
    kappa, U = waves_from_pencil(lam, W, ops.axial_mask, ops.K1, ops.K2, ops.M)
    return WaveSet(f_hz=f_hz, kappa=kappa, shapes=U)


def png_stats(path) -> tuple[tuple[int, ...], float]:
    """Shape and colour spread of a PNG (a blank image has spread 0)."""
    from matplotlib.image import imread

    img = imread(path)
    return img.shape, float(img[..., :3].std())


K_H = 1.12e9
"""Ding's linearised Hertz stiffness (62 kN, a = 6.1 mm, b = 4.1 mm), N/m."""


def ding_contact(mu, angle=-1.5, slope=0.0, **kw):
    """Constant friction at Ding's reference contact (62 kN, 10 m/s), signed mu, angle in
    degrees."""
    from femodal.rom.contact.point import constant_friction

    return constant_friction(
        mu,
        k_hertz_n_per_m=K_H,
        normal_load_n=62e3,
        speed_m_s=10.0,
        contact_angle_deg=angle,
        friction_slope=slope,
        **kw,
    )
