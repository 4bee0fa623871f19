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
from scipy.integrate import solve_ivp

from femodal.errors import InputError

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


def _require_positive(model, keys: tuple[str, ...]) -> None:
    """An InputError naming the model's class and the first field of ``keys`` that is not > 0."""
    for key in keys:
        if not getattr(model, key) > 0:
            raise InputError(
                f"{type(model).__name__} {key} = {getattr(model, key)!r} must be positive."
            )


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


def stribeck(
    mu_static: float, mu_dynamic: float, v_stribeck_m_s: float
) -> Callable[[np.ndarray], np.ndarray]:
    """The falling law mu(v) = mu_d + (mu_s - mu_d) exp(-|v| / v_s) (v_s = 0: Coulomb mu_d).

    Parameters
    ----------
    mu_static, mu_dynamic : float
        Friction coefficients, dimensionless.
    v_stribeck_m_s : float
        Stribeck velocity, m/s.

    Returns
    -------
    callable
        mu(v) for sliding velocities v in m/s (dimensionless).
    """
    if not 0 <= mu_dynamic <= mu_static:
        raise InputError(f"need 0 <= mu_dynamic ({mu_dynamic}) <= mu_static ({mu_static}).")
    if v_stribeck_m_s == 0:
        return lambda v: np.full_like(np.asarray(v, dtype=float), mu_dynamic)
    return lambda v: mu_dynamic + (mu_static - mu_dynamic) * np.exp(-np.abs(v) / v_stribeck_m_s)


@dataclass(frozen=True)
class StickSlipHistory:
    """A sampled stick-slip history.

    Attributes
    ----------
    t : numpy.ndarray
        Time, s.
    x : numpy.ndarray
        Displacement, m.
    v : numpy.ndarray
        Velocity, m/s.
    stick_intervals : tuple
        (start, end) of each stick, s.
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    stick_intervals: tuple[tuple[float, float], ...]

    def last_cycle(self) -> dict:
        """The last complete stick-slip cycle: stick duration (s), period (s), peak-to-peak x
        (m)."""
        if len(self.stick_intervals) < 3:
            raise InputError(
                "fewer than three stick phases: integrate longer to reach the limit cycle."
            )
        (a0, _), (a1, b1) = self.stick_intervals[-3], self.stick_intervals[-2]
        sel = (self.t >= a0) & (self.t <= a1)
        return {
            "stick_s": b1 - a1,
            "period_s": a1 - a0,
            "x_peak_to_peak_m": float(np.ptp(self.x[sel])),
        }


@dataclass(frozen=True, kw_only=True)
class MassOnBelt:
    """A mass on a belt moving at ``belt_speed_m_s`` (module docstring).

    Attributes
    ----------
    mass_kg : float
        Mass, kg.
    stiffness_n_per_m : float
        Spring, N/m.
    damping_n_s_per_m : float
        Damper, N s/m.
    normal_load_n : float
        Normal load, N.
    belt_speed_m_s : float
        Belt speed, m/s.
    mu_static, mu_dynamic : float
        Friction coefficients, dimensionless.
    v_stribeck_m_s : float
        Stribeck velocity, m/s.
    """

    mass_kg: float = 1.0
    stiffness_n_per_m: float = 1e4
    damping_n_s_per_m: float = 0.0
    normal_load_n: float = 100.0
    belt_speed_m_s: float = 0.1
    mu_static: float = 0.4
    mu_dynamic: float = 0.25
    v_stribeck_m_s: float = 0.05

    def __post_init__(self):
        _require_positive(self, ("mass_kg", "stiffness_n_per_m", "normal_load_n", "belt_speed_m_s"))

    def friction_slope(self) -> float:
        """D mu / d v_r of the law at the belt speed (s/m); 0 for Coulomb friction."""
        if self.v_stribeck_m_s == 0:
            return 0.0
        return float(
            -(self.mu_static - self.mu_dynamic)
            / self.v_stribeck_m_s
            * np.exp(-self.belt_speed_m_s / self.v_stribeck_m_s)
        )

    def eigenvalues(self) -> np.ndarray:
        """The two eigenvalues (1/s) of steady sliding, linearised (module docstring)."""
        c_eff = self.damping_n_s_per_m + self.normal_load_n * self.friction_slope()
        return np.roots([self.mass_kg, c_eff, self.stiffness_n_per_m])

    def growth_rate(self) -> float:
        """Largest real part of the steady-sliding eigenvalues (1/s)."""
        return float(self.eigenvalues().real.max())

    def critical_damping_n_s_per_m(self) -> float:
        """The damper that just stabilises steady sliding, c_crit = -N mu'(v_b) (N s/m)."""
        return -self.normal_load_n * self.friction_slope()

    def critical_belt_speed_m_s(self) -> float:
        """Belt speed below which steady sliding is unstable (m/s): inf undamped on a falling law,
        0 with Coulomb friction or where the damper outweighs the steepest slope."""
        drop = self.normal_load_n * (self.mu_static - self.mu_dynamic)
        if self.v_stribeck_m_s == 0 or drop == 0:
            return 0.0
        if self.damping_n_s_per_m == 0:
            return float("inf")
        return float(
            max(
                self.v_stribeck_m_s * np.log(drop / (self.v_stribeck_m_s * self.damping_n_s_per_m)),
                0.0,
            )
        )

    def simulate(
        self, t_end_s: float, sample_hz: float = 20e3, x0: float = 0.0, v0: float = 0.0
    ) -> StickSlipHistory:
        """Event-driven integration: slip phases with the law, stick phases moving with the belt,
        switching where the relative velocity vanishes (and the static limit holds) and where the
        spring and damper force reaches the static friction limit."""
        t, x, v = [0.0], [x0], [v0]
        intervals = []
        direction = 1.0 if self.belt_speed_m_s - v0 >= 0 else -1.0
        state = "slip"
        for _ in range(100000):
            if t[-1] >= t_end_s - 1e-12:
                break
            if state == "slip":
                direction, state = self._slip(t, x, v, direction, t_end_s, sample_hz)
                if state is None:
                    break
            else:
                direction, state = self._stick(t, x, v, intervals, t_end_s, sample_hz), "slip"
        return StickSlipHistory(
            t=np.array(t), x=np.array(x), v=np.array(v), stick_intervals=tuple(intervals)
        )

    def _slip(self, t, x, v, direction, t_end_s, sample_hz):
        """One slip phase (the friction direction is fixed: a smooth right-hand side), appended
        to the samples; returns the next direction and state ("stick", "slip" or None: done)."""
        m, k, c, N, vb = (
            self.mass_kg,
            self.stiffness_n_per_m,
            self.damping_n_s_per_m,
            self.normal_load_n,
            self.belt_speed_m_s,
        )
        mu = stribeck(self.mu_static, self.mu_dynamic, self.v_stribeck_m_s)

        def sticks(_t, y):
            return vb - y[1]

        sticks.terminal = True
        sol = solve_ivp(
            lambda _t, y: [y[1], (direction * mu(vb - y[1]) * N - k * y[0] - c * y[1]) / m],
            (t[-1], t_end_s),
            [x[-1], v[-1]],
            rtol=1e-10,
            atol=1e-13,
            events=sticks,
            max_step=1.0 / sample_hz,
            dense_output=True,
        )
        t_stop = sol.t[-1]
        grid = np.arange(t[-1], t_stop, 1.0 / sample_hz)[1:]
        if len(grid):
            t += list(grid)
            x += list(sol.sol(grid)[0])
            v += list(sol.sol(grid)[1])
        if sol.status != 1:
            return direction, None
        x_e = float(sol.y_events[0][0][0])
        t.append(t_stop)
        x.append(x_e)
        v.append(vb)
        if abs(k * x_e + c * vb) <= self.mu_static * N:
            return direction, "stick"
        v[-1] = vb + direction * 1e-12  # the spring holds more than static friction: slip back
        return -direction, "slip"

    def _stick(self, t, x, v, intervals, t_end_s, sample_hz) -> float:
        """One stick phase (moving with the belt until k x + c vb reaches +-mu_s N), appended to
        the samples; returns the direction of the slip that follows."""
        k, c, vb = self.stiffness_n_per_m, self.damping_n_s_per_m, self.belt_speed_m_s
        limit = self.mu_static * self.normal_load_n
        t_start, x_start = t[-1], x[-1]
        force = k * x_start + c * vb
        target = np.sign(force) * limit if force != 0 else limit
        t_stop = min(t_start + max((target - force) / (k * vb), 0.0), t_end_s)
        grid = np.arange(t_start, t_stop, 1.0 / sample_hz)[1:]
        t += list(grid) + [t_stop]
        x += list(x_start + vb * (grid - t_start)) + [x_start + vb * (t_stop - t_start)]
        v += [vb] * (len(grid) + 1)
        intervals.append((t_start, t_stop))
        # released: the mass falls behind the belt, friction drives it; just off the belt's
        # speed, so the phase starts in slip
        direction = float(np.sign(target))
        v[-1] = vb - direction * 1e-12
        return direction


def stick_slip_closed_form(model: MassOnBelt) -> dict:
    """The undamped Coulomb (mu_s, mu_d) limit cycle: stick duration (s), slip duration (s),
    period (s) and peak-to-peak displacement (m) (module docstring).

    Parameters
    ----------
    model : MassOnBelt
        The model (SI).

    Returns
    -------
    dict
        ``stick_s``, ``slip_s``, ``period_s`` and ``peak_to_peak_m``.
    """
    if model.damping_n_s_per_m != 0 or model.v_stribeck_m_s != 0:
        raise InputError(
            "the closed form is for the undamped model with constant kinetic friction (v_stribeck "
            "= 0)."
        )
    k, N, vb = model.stiffness_n_per_m, model.normal_load_n, model.belt_speed_m_s
    w = np.sqrt(k / model.mass_kg)
    A = (model.mu_static - model.mu_dynamic) * N / k
    R = np.hypot(A, vb / w)
    theta0 = np.arctan2(vb / w, A)
    stick, slip = 2 * A / vb, (np.pi + 2 * theta0) / w
    return {
        "stick_s": float(stick),
        "slip_s": float(slip),
        "period_s": float(stick + slip),
        "x_peak_to_peak_m": float(2 * R),
    }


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


def mass_on_belt_map(
    model: MassOnBelt, belt_speeds_m_s: Sequence[float], dampings_n_s_per_m: Sequence[float]
) -> np.ndarray:
    """Growth rate (1/s) of steady sliding over damping (rows) x belt speed (columns).

    Parameters
    ----------
    model : MassOnBelt
        The model (SI).
    belt_speeds_m_s : sequence of float
        Belt speeds, m/s.
    dampings_n_s_per_m : sequence of float
        Dampers, N s/m.

    Returns
    -------
    numpy.ndarray
        (n_dampings, n_speeds) growth rates, 1/s.
    """
    return np.array(
        [
            [
                replace(model, belt_speed_m_s=float(v), damping_n_s_per_m=float(c)).growth_rate()
                for v in belt_speeds_m_s
            ]
            for c in dampings_n_s_per_m
        ]
    )
