"""Classic friction-instability models, built in: Hoffmann's two-degree-of-freedom model (mode
coupling) and the mass on a moving belt (falling friction, stick-slip). SI units.

Hoffmann's model (Hoffmann, Fischer & Gaul, J. Sound Vib. 2002; Hoffmann & Gaul, ZAMM 2003): a
mass m pressed against a belt, tangential x and normal y, held by two springs k1, k2 at angles
alpha1, alpha2 from the belt plane and by the contact spring k3 in the normal direction. The
friction force mu N with N = -k3 y enters the tangential equation:

    m x'' + c1 x' + k11 x + (k12 - mu k3) y = 0,   m y'' + c2 y' + k21 x + k22 y = 0,

k11 = k1 cos^2 a1 + k2 cos^2 a2, k12 = k21 = k1 sin a1 cos a1 - k2 sin a2 cos a2,
k22 = k1 sin^2 a1 + k2 sin^2 a2 + k3. Undamped, the two modes coalesce (flutter) at

    mu_c = ((k11 - k22)^2 + 4 k12 k21) / (4 k21 k3),

and with damping the threshold moves: equal damping in both directions raises it, damping in one
direction only lowers it below mu_c even in the limit of vanishing damping (the destabilisation
paradox of non-conservative systems).

Mass on a belt (e.g. Popp & Stelter, Phil. Trans. R. Soc. A 1990): m x'' + c x' + k x = F, the belt
moving at v_b, the normal load N; in slip F = mu(v_r) N sign(v_r) with v_r = v_b - x' and a
falling (Stribeck) law mu(v) = mu_d + (mu_s - mu_d) exp(-|v| / v_s); in stick x' = v_b while
|k x + c v_b| <= mu_s N. Undamped with a constant kinetic friction mu_d (v_s -> 0) the limit cycle
is closed-form: slip on a circle about x_d = mu_d N / k of radius R = sqrt(A^2 + (v_b / w)^2),
A = (mu_s - mu_d) N / k, w = sqrt(k / m); stick from x_d - A to x_d + A, for 2 A / v_b.

Steady sliding of the mass on the belt (x = mu(v_b) N / k, x' = 0) linearises to
m x'' + (c + N mu'(v_b)) x' + k x = 0: a falling law (mu' < 0) is negative damping, and steady
sliding is unstable where c < c_crit = -N mu'(v_b) = N (mu_s - mu_d) exp(-v_b / v_s) / v_s, i.e.
below the belt speed v_crit = v_s ln(N (mu_s - mu_d) / (v_s c)) (Popp & Stelter 1990); from
there it grows into the stick-slip cycle. The maps of both models are the largest real part of
their eigenvalues over a grid (:func:`hoffmann_map`, :func:`mass_on_belt_map`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Sequence

import numpy as np

from femodal.errors import InputError

from .stick_slip import (
    MassOnBelt,
    StickSlipHistory,
    _require_positive,
    mass_on_belt_map,
    stick_slip_closed_form,
    stribeck,
)
from .twomode import CriticalFriction, hurwitz_quartic

__all__ = [
    "HoffmannModel",
    "MassOnBelt",
    "StickSlipHistory",
    "stribeck",
    "critical_friction_scan",
    "stick_slip_closed_form",
    "hoffmann_map",
    "mass_on_belt_map",
]


def critical_friction_scan(
    is_unstable: Callable,
    frequency: Callable,
    mu_max: float = 1.0,
    mu_sign: float | None = None,
    n_grid: int = 2001,
) -> CriticalFriction | None:
    """Lowest |mu| <= ``mu_max`` at which ``is_unstable(mu)`` holds (grid, then bisection to
    machine precision), with ``frequency(mu)`` (Hz) of the unstable root; both signs unless
    ``mu_sign`` is given; None when stable.

    Parameters
    ----------
    is_unstable : callable
        ``is_unstable(mu)`` -> bool.
    frequency : callable
        ``frequency(mu)`` -> the unstable root's frequency, Hz.
    mu_max : float
        The largest |mu| looked at, dimensionless.
    mu_sign : float, optional
        Only this sign of mu.
    n_grid : int
        Grid points.

    Returns
    -------
    CriticalFriction or None
        mu (dimensionless) and f (Hz).
    """
    if mu_sign is None:
        found = [
            c
            for c in (
                critical_friction_scan(is_unstable, frequency, mu_max, s, n_grid)
                for s in (1.0, -1.0)
            )
            if c is not None
        ]
        return min(found, key=lambda c: c.mu) if found else None
    sign = float(np.sign(mu_sign))
    grid = np.linspace(0.0, mu_max, n_grid) * sign
    unstable = np.asarray(is_unstable(grid))
    if not np.any(unstable):
        return None
    k = int(np.argmax(unstable))
    lo, hi = (grid[0], grid[0]) if k == 0 else (grid[k - 1], grid[k])
    for _ in range(60 if k else 0):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if bool(is_unstable(mid)) else (mid, hi)
    return CriticalFriction(mu=float(abs(hi)), f_hz=float(frequency(hi)), sign=sign)


@dataclass(frozen=True, kw_only=True)
class HoffmannModel:
    """Hoffmann's two-degree-of-freedom friction model (module docstring).

    Attributes
    ----------
    mass_kg : float
        Mass, kg.
    k1_n_per_m, k2_n_per_m, k3_n_per_m : float
        Springs, N/m.
    alpha1_deg, alpha2_deg : float
        Angles of springs 1 and 2 from the belt plane, degrees.
    c1_n_s_per_m, c2_n_s_per_m : float
        Tangential and normal dampers, N s/m.
    """

    mass_kg: float = 1.0
    k1_n_per_m: float = 1.0
    k2_n_per_m: float = 0.5
    k3_n_per_m: float = 1.0
    alpha1_deg: float = 150.0
    alpha2_deg: float = 30.0
    c1_n_s_per_m: float = 0.0
    c2_n_s_per_m: float = 0.0

    def __post_init__(self):
        _require_positive(self, ("mass_kg", "k1_n_per_m", "k2_n_per_m", "k3_n_per_m"))
        if self.c1_n_s_per_m < 0 or self.c2_n_s_per_m < 0:
            raise InputError("HoffmannModel dampers must be >= 0 (N s/m).")

    @property
    def stiffness_terms(self) -> tuple[float, float, float, float]:
        """(k11, k12, k21, k22) of the frictionless stiffness, N/m."""
        a1, a2 = np.radians(self.alpha1_deg), np.radians(self.alpha2_deg)
        k1, k2, k3 = self.k1_n_per_m, self.k2_n_per_m, self.k3_n_per_m
        k11 = k1 * np.cos(a1) ** 2 + k2 * np.cos(a2) ** 2
        k12 = k1 * np.sin(a1) * np.cos(a1) - k2 * np.sin(a2) * np.cos(a2)
        k22 = k1 * np.sin(a1) ** 2 + k2 * np.sin(a2) ** 2 + k3
        return float(k11), float(k12), float(k12), float(k22)

    def matrices(self, mu):
        """(K, C) divided by the mass, shape (..., 2, 2), 1/s^2 and 1/s, broadcast over mu."""
        k11, k12, k21, k22 = self.stiffness_terms
        mu = np.asarray(mu, dtype=float)
        K = np.empty(mu.shape + (2, 2))
        K[..., 0, 0], K[..., 0, 1] = k11, k12 - mu * self.k3_n_per_m
        K[..., 1, 0], K[..., 1, 1] = k21, k22
        C = np.broadcast_to(np.diag([self.c1_n_s_per_m, self.c2_n_s_per_m]), K.shape)
        return K / self.mass_kg, C / self.mass_kg

    def eigenvalues(self, mu) -> np.ndarray:
        """Eigenvalues s (1/s), shape (..., 4)."""
        K, C = self.matrices(mu)
        A = np.zeros(K.shape[:-2] + (4, 4))
        A[..., :2, :2], A[..., :2, 2:], A[..., 2:, :2] = -C, -K, np.eye(2)
        return np.linalg.eigvals(A)

    def undamped_critical_mu(self) -> float:
        """Closed-form flutter threshold of the undamped model (module docstring)."""
        k11, k12, k21, k22 = self.stiffness_terms
        return float(((k11 - k22) ** 2 + 4 * k12 * k21) / (4 * k21 * self.k3_n_per_m))

    def is_unstable(self, mu) -> np.ndarray:
        """Routh-Hurwitz on the quartic (undamped: flutter once the roots of s^2 coalesce)."""
        K, C = self.matrices(mu)
        k11, k12, k21, k22 = K[..., 0, 0], K[..., 0, 1], K[..., 1, 0], K[..., 1, 1]
        c1, c2 = C[..., 0, 0], C[..., 1, 1]
        a3, a2 = c1 + c2, k11 + k22 + c1 * c2
        a1, a0 = c1 * k22 + c2 * k11, k11 * k22 - k12 * k21
        H = hurwitz_quartic(a3, a2, a1, a0)
        if self.c1_n_s_per_m == 0 and self.c2_n_s_per_m == 0:
            return ~((a2 > 0) & (a0 > 0) & (a2**2 - 4 * a0 >= 0))
        return ~((H[0] > 0) & (H[1] > 0) & (H[2] > 0) & (H[3] > 0))

    def growth_rate(self, mu) -> np.ndarray:
        """Largest real part of the eigenvalues (1/s), broadcast over mu."""
        return self.eigenvalues(mu).real.max(axis=-1)

    def critical_friction(
        self, mu_max: float = 2.0, mu_sign: float | None = None
    ) -> CriticalFriction | None:
        """Lowest |mu| at which the model is unstable (both signs by default)."""

        def frequency(mu):
            s = self.eigenvalues(mu)
            return abs(s[np.argmax(s.real)].imag) / (2 * np.pi)

        return critical_friction_scan(self.is_unstable, frequency, mu_max, mu_sign)


def hoffmann_map(model: HoffmannModel, mu, field: str, values: Sequence[float]) -> np.ndarray:
    """Growth rate (1/s) of ``model`` with ``field`` (e.g. ``"c2_n_s_per_m"``) set to each of
    ``values``, over ``mu``: shape (len(values), len(mu)); positive is unstable.

    Parameters
    ----------
    model : HoffmannModel
        The model (SI).
    mu : array_like
        Friction coefficients, dimensionless.
    field : str
        The field varied.
    values : sequence of float
        Its values (the field's unit).

    Returns
    -------
    numpy.ndarray
        (len(values), len(mu)) growth rates, 1/s.
    """
    return np.array([replace(model, **{field: float(v)}).growth_rate(mu) for v in values])
