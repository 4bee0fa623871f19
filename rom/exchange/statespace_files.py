"""State-space models as files: NumPy ``.npz`` or MATLAB ``.mat`` (scipy.io), written atomically."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
from scipy.io import loadmat, savemat

from femodal.errors import InputError
from femodal.files import atomic_write

from ..statespace import StateSpace

__all__ = ["save_state_space", "load_state_space"]


def _suffix(path: Path, allowed: Sequence[str]) -> str:
    s = path.suffix.lower()
    if s not in allowed:
        raise InputError(f"'{path}': unknown file type '{s}'; use one of {', '.join(allowed)}.")
    return s


def save_state_space(ss: StateSpace, path: str | Path) -> None:
    """Write A, B, C, D and the signal names to ``.npz`` or MATLAB ``.mat`` (scipy.io),
    atomically.

    Parameters
    ----------
    ss : StateSpace
        The model (SI: A in 1/s, outputs in m/s or m, inputs in N).
    path : str or Path
        A ``.npz`` or ``.mat`` file.
    """
    path = Path(path)
    kind = _suffix(path, (".npz", ".mat"))
    data = {
        "A": ss.A,
        "B": ss.B,
        "C": ss.C,
        "D": ss.D,
        "inputs": np.array(ss.inputs, dtype=object),
        "outputs": np.array(ss.outputs, dtype=object),
        "states": np.array(ss.states, dtype=object),
    }

    def write(tmp):
        if kind == ".npz":
            with open(tmp, "wb") as fh:
                np.savez(
                    fh, **{k: (v.astype(str) if v.dtype == object else v) for k, v in data.items()}
                )
        else:
            savemat(tmp, data)

    atomic_write(path, write)


def load_state_space(path: str | Path) -> StateSpace:
    """Read a file written by :func:`save_state_space`.

    Parameters
    ----------
    path : str or Path
        A ``.npz`` or ``.mat`` file.

    Returns
    -------
    StateSpace
        The model (SI).
    """
    path = Path(path)
    kind = _suffix(path, (".npz", ".mat"))
    if kind == ".npz":
        d = np.load(path, allow_pickle=False)
        names = {k: tuple(str(x) for x in d[k]) for k in ("inputs", "outputs", "states")}
        return StateSpace(A=d["A"], B=d["B"], C=d["C"], D=d["D"], **names)
    d = loadmat(path)
    names = {
        k: tuple(str(np.ravel(x)[0]).strip() if np.size(x) else "" for x in np.ravel(d[k]))
        for k in ("inputs", "outputs", "states")
    }
    return StateSpace(A=d["A"], B=d["B"], C=d["C"], D=d["D"], **names)
