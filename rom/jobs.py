"""ROM building jobs behind ``femodal rom``: wheel ROM with its report, rail ROM fits (SI units)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

import numpy as np

from femodal.basis import ModalBasis
from femodal.errors import FileFormatError
from femodal.files import atomic_write
from femodal.mobility import contact_shapes, mobility

from .exchange import save_state_space
from .rail_rom import RailFit, fit_rail_mobility
from .squeal.reduced import equivalent_wheel
from .statespace import combine, state_space
from .wheel_rom import ContactGeometry, WheelROM, wheel_rom

__all__ = ["wheel_rom_report", "rail_targets", "fit_rail_targets", "write_rom", "rail_model_of", "wheel_rom_for"]


def wheel_rom_report(basis: ModalBasis, rom: WheelROM, f_min_hz: float, f_max_hz: float, side: str = "right",
                     contact_angle_deg: float = 0.0) -> dict:
    """Kept modes, their equivalent single-DOF parameters (physics.md section 15) and the ROM's
    error against the full modal sum of the basis (point mobilities, 200 log-spaced frequencies)."""
    f = np.geomspace(max(f_min_hz, 20.0), f_max_hz, 200)
    full = mobility(basis, f, side=side, speed_m_s=rom.speed_m_s, contact_angle_deg=contact_angle_deg)
    Y = rom.model.mobility(f)[:, :4, :4]
    err = np.abs(Y - full).max(axis=(1, 2)) / np.abs(full).max(axis=(1, 2))
    psi = contact_shapes(basis, side, contact_angle_deg=contact_angle_deg)
    modes = []
    for i in rom.basis_modes:
        row = {"label": basis.label[i], "f_hz": float(basis.f_hz[i]), "damping_ratio": float(basis.damping_ratio[i])}
        if np.hypot(psi[i, 1], psi[i, 2]) > 1e-9:  # torsional modes do not move the contact plane
            eq = equivalent_wheel(basis.f_hz[i], basis.modal_mass_kg[i], psi[i, 1], psi[i, 2], basis.damping_ratio[i])
            row.update({"equivalent_mass_kg": float(eq.mass_kg), "equivalent_stiffness_n_per_m": float(eq.stiffness_n_per_m),
                        "equivalent_damping_n_s_per_m": float(eq.damping_n_s_per_m),
                        "theta_deg": float(np.degrees(eq.theta_rad))})
        modes.append(row)
    return {"outputs": list(rom.model.outputs), "n_states": 2 * rom.model.n_modes, "n_pseudo_modes": rom.n_pseudo,
            "speed_m_s": rom.speed_m_s, "side": side, "band_hz": [f_min_hz, f_max_hz],
            "max_relative_error_vs_modal_sum": float(err.max()), "median_relative_error": float(np.median(err)),
            "modes": modes}


def rail_targets(rail_h5: str | Path | None, f_hz: np.ndarray) -> dict[str, np.ndarray]:
    """Target point mobilities by direction: the analytical track models (None) or the SAFE
    result of ``femodal rail`` (rail.h5, first response point; x, y, z -> directions 1, 2, 3)."""
    if rail_h5 is None:
        from femodal.track import track_point_mobilities

        return track_point_mobilities(f_hz)
    import h5py

    try:
        with h5py.File(rail_h5, "r") as h:
            f, Y = h["f_hz"][()], h["mobility_m_per_s_n"][()][0]
    except (OSError, KeyError) as exc:
        raise FileFormatError(f"'{rail_h5}': not a femodal rail.h5 ({exc}).") from exc
    return {d: np.interp(f_hz, f, Y[:, k, k].real) + 1j * np.interp(f_hz, f, Y[:, k, k].imag)
            for d, k in (("1", 0), ("2", 1), ("3", 2))}


def fit_rail_targets(targets: dict[str, np.ndarray], f_hz: np.ndarray) -> dict[str, RailFit]:
    """One fit per direction."""
    return {d: fit_rail_mobility(f_hz, Y, direction=d) for d, Y in targets.items()}


def write_rom(model, report: dict, out_dir: str | Path, stem: str) -> tuple[Path, ...]:
    """Write ``stem.npz``, ``stem.mat`` (state space) and ``stem.json`` (report), atomically."""
    out = Path(out_dir)
    ss = state_space(model)
    paths = (out / f"{stem}.npz", out / f"{stem}.mat", out / f"{stem}.json")
    save_state_space(ss, paths[0])
    save_state_space(ss, paths[1])
    text = json.dumps(report, indent=1)
    atomic_write(paths[2], lambda tmp: Path(tmp).write_text(text))
    return paths


def rail_model_of(fits: dict[str, RailFit]):
    """The block-diagonal rail model of the fits."""
    return combine([fits[d].model() for d in ("1", "2", "3", "6") if d in fits])


def wheel_rom_for(basis: ModalBasis, f_min_hz: float, f_max_hz: float | None, side: str, speed_m_s: float,
                  contact_angle_deg: float, min_participation: float, contacts: Sequence[ContactGeometry] | None = None) -> WheelROM:
    """The wheel ROM of ``femodal rom wheel``."""
    contacts = contacts or (ContactGeometry(contact_angle_deg=contact_angle_deg),)
    return wheel_rom(basis, f_min_hz=f_min_hz, f_max_hz=f_max_hz, contacts=contacts, side=side, speed_m_s=speed_m_s,
                     min_participation=min_participation)
