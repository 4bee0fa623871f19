"""The rail's waves in a rerun recording: each propagating wave on a rail segment of a few
wavelengths, animated over one period."""

from __future__ import annotations

import numpy as np

from femodal.rail import RailWaves

__all__ = ["log_rail_waves"]


def log_rail_waves(
    waves: RailWaves,
    rec,
    *,
    n_wavelengths: float = 3.0,
    n_frames: int = 12,
    n_x: int = 60,
    amplitude: float = 0.15,
) -> list[str]:
    """Each wave of ``waves`` (:func:`femodal.rail.propagating_waves`) on a rail segment of a few
    wavelengths: the section outline nodes displaced by Re(U e^{i(phase - kappa x)}).

    Parameters
    ----------
    waves : RailWaves
        The waves (rad/m, m).
    rec : rerun.RecordingStream
        The recording.
    n_wavelengths : float
        Segment length in wavelengths.
    n_frames : int
        Frames per period.
    n_x : int
        Sections along the segment.
    amplitude : float
        Largest displacement as a share of the section, dimensionless.

    Returns
    -------
    list of str
        The entity paths.
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    yz, U, f_hz = waves.outline_yz, waves.shapes, waves.f_hz
    height = float(np.ptp(yz[:, 1]))
    paths, start = [], 0
    for j, (k, label) in enumerate(zip(waves.kappa, waves.labels)):
        length = n_wavelengths * 2 * np.pi / abs(k.real)
        x = np.linspace(0.0, length, n_x)
        scale = amplitude * height / np.abs(U[:, :, j]).max()
        path = f"rail/waves/{rr.escape_entity_path_part(f'{label} {f_hz:.0f} Hz')}"
        for frame in range(n_frames):
            wave = np.exp(1j * (2 * np.pi * frame / n_frames - k * x))  # (n_x,)
            u = np.real(U[None, :, :, j] * wave[:, None, None]) * scale  # (n_x, n_outline, 3)
            strips = [
                np.column_stack(
                    [
                        np.full(len(yz), xi) + u[i, :, 0],
                        yz[:, 0] + u[i, :, 1],
                        yz[:, 1] + u[i, :, 2],
                    ]
                )
                for i, xi in enumerate(x[::6])
            ]
            rec.set_time("frame", sequence=start + frame)
            rec.log(path, rr.LineStrips3D([np.vstack([s, s[:1]]) for s in strips]))
        start += n_frames
        rec.set_time("frame", sequence=start)
        rec.log(path, rr.Clear(recursive=False))
        rec.reset_time()
        paths.append(path)
    return paths
