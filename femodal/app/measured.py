"""Measured (EMA) modes on an FE basis: read a UFF 55 or CSV file, pair it with the basis by MAC
and frequency, and give the basis the measured frequencies and damping of the paired modes.

Used by ``femodal rom wheel --ema`` and by squeal jobs with ``[wheel] ema = "measured.uff"``.
"""

from __future__ import annotations

from pathlib import Path

from ..basis import ModalBasis
from ..errors import FileFormatError, InputError
from ..rom.exchange import calibrate_basis, pair_modes, read_modes_csv, read_uff_modes

__all__ = ["calibrate_with_measured"]


def calibrate_with_measured(basis: ModalBasis, path: str | Path, where: str = "--ema") -> tuple[ModalBasis, list[dict]]:
    """The calibrated basis and one dict per pair (fe_mode, label, measured, mac, df); an
    InputError naming ``where`` if the file cannot be read or no measured mode pairs."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{where} '{path}': no such file; give a UFF (dataset 55) or a CSV of measured modes.")
    try:
        measured = read_modes_csv(path) if path.suffix.lower() == ".csv" else read_uff_modes(path)
    except FileFormatError as exc:
        raise InputError(f"{where}: {exc}") from exc
    pairs = pair_modes(basis, measured)
    if not pairs:
        raise InputError(f"{where} '{path}': none of its {len(measured.f_hz)} modes pairs with a mode of the basis "
                         "(MAC >= 0.8, |df| <= 15 %); are the shapes at the exported UFF nodes of this basis?")
    report = [{"fe_mode": p.fe_mode, "label": basis.label[p.fe_mode], "measured": p.measured, "mac": p.mac, "df": p.df}
              for p in pairs]
    return calibrate_basis(basis, measured, pairs), report
