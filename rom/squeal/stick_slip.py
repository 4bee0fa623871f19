"""Stick-slip of a mass on a moving belt (SI units): the falling Stribeck law, the model, its
sampled history, the undamped Coulomb limit cycle in closed form, and the growth rate of steady
sliding over damping and belt speed."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp

from femodal.errors import InputError

__all__ = [
    "stribeck",
    "StickSlipHistory",
    "MassOnBelt",
    "stick_slip_closed_form",
    "mass_on_belt_map",
]


def _require_positive(model, keys: tuple[str, ...]) -> None:
    """An InputError naming the model's class and the first field of ``keys`` that is not > 0."""
    for key in keys:
        if not getattr(model, key) > 0:
            raise InputError(
                f"{type(model).__name__} {key} = {getattr(model, key)!r} must be positive."
            )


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
