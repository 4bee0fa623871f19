"""Exchange with other tools (SI units): state-space files (.npz, MATLAB .mat), universal files
(pyuff), VTU (meshio), measured modes (pairing and calibration), Nastran bulk data and OP4, and
EXUDYN flexible bodies.

Modules: :mod:`.statespace_files`, :mod:`.uff`, :mod:`.vtu`, :mod:`.measured`, :mod:`.nastran`
(Craig-Bampton DMIG and the revolved solid), :mod:`.op4`, :mod:`.exudyn`.
"""

from femodal.modes.tracking import mac

from .measured import (
    MeasuredModes,
    ModePair,
    calibrate_basis,
    calibrate_with_file,
    pair_modes,
    read_modes_csv,
    read_uff_modes,
)
from .statespace_files import load_state_space, save_state_space
from .uff import fe_member_shapes, uff_points, write_uff
from .vtu import write_vtu

__all__ = [
    "save_state_space",
    "load_state_space",
    "uff_points",
    "fe_member_shapes",
    "write_uff",
    "read_uff_modes",
    "read_modes_csv",
    "MeasuredModes",
    "ModePair",
    "pair_modes",
    "calibrate_basis",
    "calibrate_with_file",
    "write_vtu",
    "mac",
]
