"""What ``femodal view`` and the ``--view`` flags write: recordings and figures of a run."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Sequence

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.rail import RailWaves

from .rerun_log import (
    check_recording_size,
    log_mode_atlas,
    log_rail_waves,
    log_travelling_waves,
    log_wheel_modes,
    write_rrd,
)

__all__ = ["view_wheel", "view_rail", "spawn_viewer"]


def view_wheel(
    basis: ModalBasis, out_dir: str | Path, rolling: Sequence[str] = (), n_frames: int = 12
) -> Path:
    """Write ``out_dir/wheel.rrd``: every mode animated, the mode atlas, and travelling waves.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz).
    out_dir : str or Path
        Folder of the recording.
    rolling : sequence of str
        Labels of the modes shown as travelling waves of the rolling wheel.
    n_frames : int
        Frames per period of each animated mode.

    Returns
    -------
    Path
        The recording (open it with ``rerun``).
    """
    check_recording_size(basis, n_frames, f"n_frames = {n_frames}")
    path = Path(out_dir) / "wheel.rrd"

    def log(rec):
        _, next_frame = log_wheel_modes(basis, rec, n_frames=n_frames)
        log_mode_atlas(basis, rec)
        if rolling:
            log_travelling_waves(basis, rec, rolling, start=next_frame)

    content = (
        b"".join(np.ascontiguousarray(a).tobytes() for a in (basis.f_hz, basis.shapes, basis.nodes))
        + repr((tuple(rolling), n_frames)).encode()
    )
    write_rrd(path, log, content=content)
    return path


def view_rail(waves: RailWaves, out_dir: str | Path) -> Path:
    """Write ``out_dir/rail.rrd``: the propagating waves of a rail at one frequency (Hz).

    Parameters
    ----------
    waves : RailWaves
        The waves of a rail at one frequency (wavenumbers in rad/m, section in m).
    out_dir : str or Path
        Folder of the recording.

    Returns
    -------
    Path
        The recording (open it with ``rerun``).
    """
    path = Path(out_dir) / "rail.rrd"
    content = b"".join(
        np.ascontiguousarray(v).tobytes()
        for v in vars(waves).values()
        if isinstance(v, np.ndarray) and v.dtype != object
    )
    write_rrd(path, lambda rec: log_rail_waves(waves, rec), content=content)
    return path


def spawn_viewer(path: str | Path) -> None:
    """Open a recording in the rerun viewer, when the user has one (never in tests).

    Parameters
    ----------
    path : str or Path
        An .rrd file (SI units in its data).
    """
    subprocess.Popen(["rerun", str(path)])
