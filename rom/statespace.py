"""Second-order modal models and their state-space form (docs/theory/squeal.md#time-domain), SI
units.

A :class:`ModalModel` is ``q'' + C q' + K q = Phi^T f``, ``u = Phi q`` in mass-normalised
modal coordinates: a wheel (standing or rolling), a fitted rail, or any other body seen at
named contact outputs. :func:`state_space` turns it into python-control's convention
``x' = A x + B u``, ``y = C x + D u`` with ``x = [q'; q]`` and velocity outputs, the form
the squeal solvers and users' own tools consume.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
from scipy.linalg import block_diag

from femodal.errors import InputError

from .signals import ContactFrame, ModeId

__all__ = [
    "ModeId",
    "ContactFrame",
    "ModalModel",
    "StateSpace",
    "modal_model",
    "state_space",
    "combine",
    "passivity_margin",
    "to_control",
    "first_order_matrix",
]


def first_order_matrix(damping: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """State matrix A of ``q'' + damping q' + stiffness q = 0`` for the state x = [q'; q]
    (the one first-order form of every solver), shape (2n, 2n).

    Parameters
    ----------
    damping : numpy.ndarray
        Modal damping (n, n), 1/s.
    stiffness : numpy.ndarray
        Modal stiffness (n, n), 1/s^2 (mass-normalised).

    Returns
    -------
    numpy.ndarray
        A (2n, 2n), 1/s.
    """
    n = stiffness.shape[0]
    return np.block([[-damping, -stiffness], [np.eye(n), np.zeros((n, n))]])


@dataclass(frozen=True, kw_only=True)
class ModalModel:
    """``q'' + damping q' + stiffness q = shapes^T f`` with contact outputs ``u = shapes q``.

    Attributes
    ----------
    stiffness, damping
        Modal stiffness and damping matrices, shape (n, n), 1/s^2 and 1/s (diagonal for a standing
        body; a rolling wheel adds gyroscopic and circulatory skew terms).
    shapes
        Output shapes, shape (n_outputs, n), kg^-1/2 (translations) or kg^-1/2 m^-1 (rotations).
    outputs
        Output names, e.g. ``("1", "2", "3", "6")`` or ``("tread.2", "tread.3", ...)``.
    modes
        Who each modal coordinate is (:class:`ModeId`: label, basis index, pair member).
    frames
        The contact frames the outputs are expressed in (:class:`ContactFrame`, set by
        ``wheel_rom`` and ``rail_at_contacts``); None: a user's model in the nominal frame, which
        the squeal solvers rotate to each contact's angle.
    """

    stiffness: np.ndarray
    damping: np.ndarray
    shapes: np.ndarray
    outputs: tuple[str, ...]
    modes: tuple[ModeId, ...]
    frames: tuple[ContactFrame, ...] | None = None

    def __post_init__(self):
        n = self.stiffness.shape[0]
        if self.stiffness.shape != (n, n) or self.damping.shape != (n, n):
            raise InputError(
                f"ModalModel stiffness {self.stiffness.shape} and damping {self.damping.shape} "
                f"must be square and equal."
            )
        if self.shapes.shape != (len(self.outputs), n):
            raise InputError(
                f"ModalModel.shapes has shape {self.shapes.shape}, expected ({len(self.outputs)}, "
                f"{n})."
            )
        if len(self.modes) != n or not all(isinstance(m, ModeId) for m in self.modes):
            raise InputError(
                f"ModalModel.modes needs one ModeId per coordinate ({n}), got {len(self.modes)} "
                f"entries."
            )

    @property
    def mode_labels(self) -> tuple[str, ...]:
        """Display names of the coordinates (``"(2,0) I"``); identity lives in :attr:`modes`."""
        return tuple(str(m) for m in self.modes)

    def mode_groups(self) -> dict[ModeId, list[int]]:
        """Coordinates of each mode (both members of a pair together), in coordinate order."""
        groups: dict[ModeId, list[int]] = {}
        for i, m in enumerate(self.modes):
            groups.setdefault(m.mode, []).append(i)
        return groups

    @property
    def n_modes(self) -> int:
        """Number of modal coordinates."""
        return self.stiffness.shape[0]

    def output_index(self, names: Sequence[str]) -> np.ndarray:
        """Rows of ``shapes`` for the output ``names``."""
        missing = [n for n in names if n not in self.outputs]
        if missing:
            raise InputError(
                f"outputs {missing} are not in this model; it has {list(self.outputs)}."
            )
        return np.array([self.outputs.index(n) for n in names], dtype=int)

    def mobility(self, f_hz, outputs: Sequence[str] | None = None) -> np.ndarray:
        """Mobility v_j / F_k between ``outputs`` (all by default), shape (n_f, n_out, n_out),
        s/kg."""
        rows = self.output_index(outputs) if outputs is not None else np.arange(len(self.outputs))
        Phi = self.shapes[rows]
        omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
        if np.allclose(self.stiffness, np.diag(np.diag(self.stiffness))) and np.allclose(
            self.damping, np.diag(np.diag(self.damping))
        ):
            d = 1.0 / (
                np.diag(self.stiffness)[None]
                - omega[:, None] ** 2
                + 1j * omega[:, None] * np.diag(self.damping)[None]
            )
            # sum over modes as one batched matrix product (BLAS), not an einsum loop
            return 1j * omega[:, None, None] * ((d[:, None, :] * Phi[None]) @ Phi.T)
        # general (e.g. gyroscopic) model: pole-residue form from one eigen-decomposition of A
        lam, V = np.linalg.eig(first_order_matrix(self.damping, self.stiffness))
        left = np.hstack([Phi, np.zeros_like(Phi)]) @ V  # C V, velocity outputs
        right = np.linalg.solve(V, np.vstack([Phi.T, np.zeros_like(Phi.T)]))  # V^-1 B
        poles = 1.0 / (1j * omega[:, None] - lam[None])
        return (poles[:, None, :] * left[None]) @ right

    def without(self, drop: Sequence[int]) -> "ModalModel":
        """The model with the modal coordinates ``drop`` removed (responsible-mode tests)."""
        keep = np.setdiff1d(np.arange(self.n_modes), np.asarray(drop, dtype=int))
        return ModalModel(
            stiffness=self.stiffness[np.ix_(keep, keep)],
            damping=self.damping[np.ix_(keep, keep)],
            shapes=self.shapes[:, keep],
            outputs=self.outputs,
            modes=tuple(self.modes[i] for i in keep),
            frames=self.frames,
        )


def modal_model(
    f_hz,
    damping_ratio,
    shapes,
    outputs: Sequence[str],
    mode_labels: Sequence[str] | None = None,
    modal_mass_kg=None,
) -> ModalModel:
    """A standing modal model from frequencies (Hz), viscous damping ratios and output shapes.

    With ``modal_mass_kg`` given, the columns of ``shapes`` are divided by sqrt(m_n) so that the
    model is mass-normalised (docs/theory/squeal.md#time-domain).

    Parameters
    ----------
    f_hz : array_like
        Natural frequencies, Hz.
    damping_ratio : array_like
        Viscous damping ratios (dimensionless).
    shapes : array_like
        Output shapes, shape (n_outputs, n_modes), kg^-1/2 (mass-normalised) or as given.
    outputs : sequence of str
        Output names (``contact.d``).
    mode_labels : sequence of str, optional
        A label per mode.
    modal_mass_kg : array_like, optional
        Modal masses, kg.

    Returns
    -------
    ModalModel
        The model (stiffness (2 pi f)^2 in 1/s^2, damping 4 pi zeta f in 1/s).
    """
    wn = 2 * np.pi * np.asarray(f_hz, dtype=float)
    zeta = np.broadcast_to(np.asarray(damping_ratio, dtype=float), wn.shape)
    Phi = np.atleast_2d(np.asarray(shapes, dtype=float))
    if modal_mass_kg is not None:
        mass = np.asarray(modal_mass_kg, dtype=float)
        if np.any(mass <= 0):
            raise InputError("modal_mass_kg must be positive (kg).")
        Phi = Phi / np.sqrt(mass)[None]
    if np.any(zeta < 0):
        raise InputError("damping_ratio must be non-negative.")
    labels = (
        tuple(mode_labels)
        if mode_labels is not None
        else tuple(f"{f:.1f} Hz" for f in wn / (2 * np.pi))
    )
    return ModalModel(
        stiffness=np.diag(wn**2),
        damping=np.diag(2 * zeta * wn),
        shapes=Phi,
        outputs=tuple(outputs),
        modes=tuple(ModeId(label) for label in labels),
    )


def combine(models: Sequence[ModalModel]) -> ModalModel:
    """Block-diagonal union of models with disjoint outputs (e.g. the four rail directions).

    Parameters
    ----------
    models : sequence of ModalModel
        The models (frequencies in Hz, shapes in kg^-1/2).

    Returns
    -------
    ModalModel
        One model with every mode and every output.
    """
    outputs = tuple(o for m in models for o in m.outputs)
    if len(set(outputs)) != len(outputs):
        raise InputError(f"combine needs disjoint outputs; got {list(outputs)}.")
    shapes = block_diag(*[m.shapes for m in models])
    return ModalModel(
        stiffness=block_diag(*[m.stiffness for m in models]),
        damping=block_diag(*[m.damping for m in models]),
        shapes=shapes,
        outputs=outputs,
        modes=tuple(mode for m in models for mode in m.modes),
    )


@dataclass(frozen=True, kw_only=True)
class StateSpace:
    """``x' = A x + B u``, ``y = C x + D u`` (python-control's convention), with named signals.

    For a :class:`ModalModel`, ``x = [q'; q]``, inputs are forces (N, N m) on the body at the
    outputs' points and outputs are velocities (m/s, rad/s).

    Attributes
    ----------
    A, B, C, D : ndarray
        The state-space matrices (SI: 1/s, and the signals' units).
    inputs, outputs : tuple of str
        Signal names, ``contact.d`` for contact direction d (forces in N or N m; velocities in m/s
        or rad/s).
    states : tuple of str
        State names (modal velocities then displacements).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    states: tuple[str, ...] = field(default=())

    def frequency_response(self, f_hz) -> np.ndarray:
        """C (i w I - A)^-1 B + D, shape (n_f, n_outputs, n_inputs)."""
        s = 2j * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
        n = self.A.shape[0]
        X = np.linalg.solve(
            s[:, None, None] * np.eye(n) - self.A[None],
            np.broadcast_to(self.B, (len(s),) + self.B.shape),
        )
        return self.C[None] @ X + self.D[None]

    def poles(self) -> np.ndarray:
        """Eigenvalues of A, 1/s."""
        return np.linalg.eigvals(self.A)

    def is_stable(self) -> bool:
        """True when every pole has a negative real part."""
        return bool(np.all(self.poles().real < 0))


def state_space(model: ModalModel) -> StateSpace:
    """The first-order form of a modal model.

    ``A = [[-C, -K], [I, 0]]``, ``B = [Phi^T; 0]``, ``C = [Phi, 0]``.

    Parameters
    ----------
    model : ModalModel
        The modal model (stiffness in 1/s^2, damping in 1/s, shapes in kg^-1/2).

    Returns
    -------
    StateSpace
        Forces (N) in, velocities (m/s) out.
    """
    n = model.n_modes
    A = first_order_matrix(model.damping, model.stiffness)
    B = np.vstack([model.shapes.T, np.zeros((n, len(model.outputs)))])
    C = np.hstack([model.shapes, np.zeros((len(model.outputs), n))])
    states = tuple(f"dq[{l}]" for l in model.mode_labels) + tuple(
        f"q[{l}]" for l in model.mode_labels
    )
    return StateSpace(
        A=A,
        B=B,
        C=C,
        D=np.zeros((len(model.outputs), len(model.outputs))),
        inputs=tuple(f"F{o}" for o in model.outputs),
        outputs=tuple(f"v{o}" for o in model.outputs),
        states=states,
    )


def passivity_margin(mobility: np.ndarray) -> float:
    """Smallest eigenvalue of the Hermitian part (Y + Y^H)/2 over all frequencies.

    A passive body has a non-negative margin: it cannot give energy to what it touches.

    Parameters
    ----------
    mobility : ndarray
        Mobility, shape (n_f, n, n) or (n_f,) for one direction, m/(s N).

    Returns
    -------
    float
        The margin, m/(s N).
    """
    Y = np.asarray(mobility, dtype=complex)
    if Y.ndim == 1:
        return float(Y.real.min())
    H = 0.5 * (Y + np.conj(np.swapaxes(Y, -1, -2)))
    return float(np.linalg.eigvalsh(H).min())


def to_control(ss: StateSpace):
    """A ``control.StateSpace`` with the same matrices and signal names.

    Parameters
    ----------
    ss : StateSpace
        The model (SI units).

    Returns
    -------
    control.StateSpace
        python-control's model (python-control must be installed).
    """
    try:
        import control  # lazy: python-control loads only when this runs (start-up time)
    except ImportError as exc:
        raise InputError("to_control needs python-control: pip install control") from exc
    return control.ss(
        ss.A,
        ss.B,
        ss.C,
        ss.D,
        inputs=list(ss.inputs),
        outputs=list(ss.outputs),
        states=list(ss.states) or None,
    )
