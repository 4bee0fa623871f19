"""Nonlinear time-domain integration of wheel + rail + contacts (docs/theory/squeal.md#time-domain),
SI units.

State x = [q'; q] of the wheel and rail modal models. At each contact: compression
d3 = u3_wheel - u3_rail, normal load N = N0 (1 + d3 / delta0)^(3/2) (Hertz, delta0 = 3 N0 / 2 k_H)
or N0 + k_H d3, zero on loss of contact; creepages gamma = gamma0 + (v_rail - v_wheel) / V0 in
directions 1, 2, 6; forces on the rail f_i = mu_i(gamma, N) N - mu_i(gamma0, N0) N0, f3 = N - N0
(tangential contact rigid, so no algebraic loop). A stiff integrator (LSODA by default) copes
with over-damped extra rail modes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from scipy.integrate import solve_ivp
from threadpoolctl import threadpool_limits

from femodal.errors import ConvergenceError, InputError
from femodal.limits import require_memory

from ..contact.point import ContactPoint
from ..statespace import ModalModel
from .cea import coupled_state_matrix, uncoupled_system
from .sources import in_contact_frames

__all__ = [
    "NonlinearContact",
    "TimeHistory",
    "LimitCycle",
    "SAMPLE_RATE_HZ",
    "history_bytes",
    "simulate",
    "limit_cycle",
]

SAMPLE_RATE_HZ = 20e3
"""The time history's default sample rate, Hz (the squeal band lies below 10 kHz)."""


@dataclass(frozen=True)
class NonlinearContact:
    """A contact point for the time domain.

    Attributes
    ----------
    contact : ContactPoint
        Its geometry, k_H (N/m), N0 (N) and V0 (m/s).
    law : callable
        ``law(gamma (3,), N) -> mu (3,)``, dimensionless.
    gamma0 : tuple of 3 float
        Steady creepages (gamma1, gamma2 dimensionless; gamma6 in 1/m).
    hertz : bool
        The normal spring is Hertzian (else linear).
    """

    contact: ContactPoint
    law: Callable[[np.ndarray, float], np.ndarray]
    gamma0: tuple[float, float, float]
    hertz: bool = True


@dataclass(frozen=True)
class TimeHistory:
    """Samples of a time integration.

    Attributes
    ----------
    t : numpy.ndarray
        Times, s.
    relative_velocity : numpy.ndarray
        Wheel minus rail at each contact (n_t, 4C), directions (1, 2, 3, 6), m/s.
    relative_displacement : numpy.ndarray
        The same for displacements, m.
    normal_load : numpy.ndarray
        Normal loads (n_t, C), N.
    wheel_velocity : numpy.ndarray
        The wheel's contact velocities (n_t, 4C), m/s.
    wheel_displacement : numpy.ndarray
        Its contact displacements, m.
    wheel_modal_velocity : numpy.ndarray or None
        Modal velocities (n_t, n_modes), m/s kg^1/2.
    wheel_modes : tuple
        Who each modal coordinate is (ModeId).
    """

    t: np.ndarray
    relative_velocity: np.ndarray
    relative_displacement: np.ndarray
    normal_load: np.ndarray
    wheel_velocity: np.ndarray
    wheel_displacement: np.ndarray
    wheel_modal_velocity: np.ndarray | None = None
    wheel_modes: tuple = ()


@dataclass(frozen=True)
class LimitCycle:
    """The limit cycle at one contact.

    Attributes
    ----------
    f_hz : float
        Dominant frequency, Hz.
    lateral_amplitude, normal_amplitude : float
        Wheel contact velocity amplitudes, m/s.
    phase_deg : float
        Phase of the normal relative to the lateral displacement, degrees.
    growth_ratio : float
        Envelope growth: last window's rms over the first's, dimensionless.
    contact_loss_fraction : float
        Fraction of time in loss of contact, dimensionless.
    """

    f_hz: float
    lateral_amplitude: float
    normal_amplitude: float
    phase_deg: float
    growth_ratio: float
    contact_loss_fraction: float


def _force(nc: NonlinearContact, du: np.ndarray, dv: np.ndarray, mu0N0: np.ndarray) -> np.ndarray:
    c = nc.contact
    N0 = c.normal_load_n
    if nc.hertz:
        delta0 = 1.5 * N0 / c.k_hertz_n_per_m
        N = N0 * max(1.0 + du[2] / delta0, 0.0) ** 1.5
    else:
        N = max(N0 + c.k_hertz_n_per_m * du[2], 0.0)
    F = np.empty(4)
    if N <= 0.0:
        F[[0, 1, 3]] = -mu0N0
    else:
        gamma = np.asarray(nc.gamma0) - dv[[0, 1, 3]] / c.speed_m_s
        F[[0, 1, 3]] = np.asarray(nc.law(gamma, N)) * N - mu0N0
    F[2] = N - N0
    return F


def history_bytes(
    n_modes: int, n_contacts: int, t_end_s: float, sample_rate_hz: float = SAMPLE_RATE_HZ
) -> float:
    """The memory a time integration holds, bytes: the solver's states (velocities and
    displacements of ``n_modes`` coupled modes) at every sample, and the history's copy with
    the contact forces.

    Parameters
    ----------
    n_modes : int
        Coupled modes.
    n_contacts : int
        Contacts.
    t_end_s : float
        Simulated time, s.
    sample_rate_hz : float
        Sample rate, Hz.

    Returns
    -------
    float
        Bytes (a count, dimensionless).
    """
    return t_end_s * sample_rate_hz * (2 * n_modes + 8 * n_contacts) * 8 * 2


def simulate(
    wheel: ModalModel,
    rail: ModalModel | None,
    contacts: Sequence[NonlinearContact],
    t_end_s: float,
    *,
    initial_velocity: float = 1e-4,
    sample_rate_hz: float = SAMPLE_RATE_HZ,
    method: str = "LSODA",
    rtol: float = 1e-7,
    atol: float = 1e-13,
    progress: Callable[[float], None] | None = None,
) -> TimeHistory:
    """Integrate from rest with an initial modal velocity ``initial_velocity`` (same on every wheel
    coordinate, m/s per kg^1/2) and sample at ``sample_rate_hz``.

    ``progress(t)`` is called with the simulated time (s) each time it advances by 1 % of
    ``t_end_s``. The integration runs on one BLAS thread: its matrices are small, and threads
    only contend.

    Parameters
    ----------
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : ModalModel or None
        The rail's; None for a rigid rail.
    contacts : sequence of NonlinearContact
        The contacts.
    t_end_s : float
        Simulated time, s.
    initial_velocity : float
        Initial modal velocity, m/s kg^1/2.
    sample_rate_hz : float
        Sample rate, Hz.
    method : str
        scipy's integrator.
    rtol, atol : float
        Its tolerances (dimensionless, state units).
    progress : callable, optional
        Called with the simulated time, s.

    Returns
    -------
    TimeHistory
        The samples (s, m/s, m, N).
    """
    if not t_end_s > 0:
        raise InputError(f"t_end_s = {t_end_s} must be positive (s).")
    linear = [nc.contact for nc in contacts]
    wheel = in_contact_frames(wheel, linear, "wheel")
    rail = None if rail is None else in_contact_frames(rail, linear, "rail")
    nw = wheel.n_modes
    nr = rail.n_modes if rail is not None else 0
    n = nw + nr
    K, C, P = uncoupled_system(wheel, rail, linear)
    mu0N0 = [
        np.asarray(nc.law(np.asarray(nc.gamma0, dtype=float), nc.contact.normal_load_n))
        * nc.contact.normal_load_n
        for nc in contacts
    ]

    require_memory(
        history_bytes(n, len(contacts), t_end_s, sample_rate_hz),
        f"t_end_s = {t_end_s:g}",
        "simulate a shorter time (a limit cycle settles in well under a second)",
    )
    rhs = _right_hand_side(K, C, P, contacts, mu0N0, t_end_s, progress)
    x0 = np.zeros(2 * n)
    x0[:nw] = initial_velocity
    t_eval = np.arange(0.0, t_end_s, 1.0 / sample_rate_hz)
    # the linearised system's state matrix is the Jacobian about the steady state: the stiff
    # solvers then need no finite-difference Jacobians (one per step of hundreds of RHS calls)
    jac = coupled_state_matrix(wheel, rail, linear)
    with threadpool_limits(1):
        sol = solve_ivp(
            rhs,
            (0.0, t_end_s),
            x0,
            method=method,
            t_eval=t_eval,
            rtol=rtol,
            atol=atol,
            max_step=1.0 / sample_rate_hz,
            jac=lambda _t, _x: jac,
        )
    if not sol.success:
        raise ConvergenceError(
            f"time integration failed: {sol.message} (try a shorter --time-domain or a "
            "smaller initial velocity)"
        )
    return _history(sol, n, nw, P, contacts, mu0N0, wheel.modes)


def _right_hand_side(K, C, P, contacts, mu0N0, t_end_s, progress):
    """d/dt [v; q] of the coupled system with the contacts' nonlinear forces; calls
    ``progress(t)`` each time the simulated time advances by 1 % of ``t_end_s``."""
    n = K.shape[0]
    reported = [0.0]

    def rhs(t, x):
        if progress is not None and t - reported[0] >= 0.01 * t_end_s:
            reported[0] = t
            progress(t)
        v, q = x[:n], x[n:]
        acc = -C @ v - K @ q
        for Pc, nc, m0 in zip(P, contacts, mu0N0):
            acc -= Pc.T @ _force(nc, Pc @ q, Pc @ v, m0)
        return np.concatenate([acc, v])

    return rhs


def _history(sol, n, nw, P, contacts, mu0N0, wheel_modes=()) -> TimeHistory:
    """The sampled solution as relative motions, normal loads and wheel motions per contact."""
    v, q = sol.y[:n].T, sol.y[n:].T
    Pw = [Pc[:, :nw] for Pc in P]
    normal = np.column_stack(
        [
            [(_force(nc, u, np.zeros(4), m0)[2] + nc.contact.normal_load_n) for u in q @ Pc.T]
            for Pc, nc, m0 in zip(P, contacts, mu0N0)
        ]
    )
    return TimeHistory(
        t=sol.t,
        relative_velocity=np.hstack([v @ Pc.T for Pc in P]),
        relative_displacement=np.hstack([q @ Pc.T for Pc in P]),
        normal_load=normal,
        wheel_velocity=np.hstack([v[:, :nw] @ W.T for W in Pw]),
        wheel_displacement=np.hstack([q[:, :nw] @ W.T for W in Pw]),
        wheel_modal_velocity=v[:, :nw],
        wheel_modes=tuple(wheel_modes),
    )


def limit_cycle(
    history: TimeHistory, window_s: float | None = None, contact: int = 0
) -> LimitCycle:
    """Dominant frequency, amplitudes and lateral/normal phase over the last ``window_s`` seconds
    (default: the last half) at ``contact``; growth ratio against the first window.

    Parameters
    ----------
    history : TimeHistory
        A history (s, m/s).
    window_s : float, optional
        The window, s.
    contact : int
        The contact.

    Returns
    -------
    LimitCycle
        Hz, m/s, degrees.
    """
    t = history.t
    dt = t[1] - t[0]
    n = int(round((window_s if window_s is not None else 0.5 * (t[-1] - t[0])) / dt))
    if n < 16 or n > len(t):
        raise InputError("limit_cycle needs a window of at least 16 samples inside the history.")
    lat = history.wheel_velocity[-n:, 4 * contact + 1]
    nor = history.wheel_velocity[-n:, 4 * contact + 2]
    w = np.hanning(n)
    spec_l, spec_n = np.fft.rfft(lat * w), np.fft.rfft(nor * w)
    power = np.abs(spec_l) ** 2 + np.abs(spec_n) ** 2
    k = int(np.argmax(power[1:]) + 1)
    if 0 < k < len(power) - 1:
        a, b, c = np.log(power[k - 1 : k + 2] + 1e-300)
        shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    else:
        shift = 0.0
    f = (k + shift) / (n * dt)
    both = abs(spec_l[k]) > 0 and abs(spec_n[k]) > 1e-9 * abs(spec_l[k])
    phase = np.degrees(np.angle(spec_n[k] / spec_l[k])) if both else float("nan")
    first = history.relative_velocity[:n, 4 * contact : 4 * contact + 4]
    last = history.relative_velocity[-n:, 4 * contact : 4 * contact + 4]
    growth = float(np.sqrt(np.mean(last**2)) / max(np.sqrt(np.mean(first**2)), 1e-300))
    return LimitCycle(
        f_hz=float(f),
        lateral_amplitude=float(np.sqrt(2) * lat.std()),
        normal_amplitude=float(np.sqrt(2) * nor.std()),
        phase_deg=float(phase),
        growth_ratio=growth,
        contact_loss_fraction=float(np.mean(history.normal_load[:, contact] <= 0)),
    )
