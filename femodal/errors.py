"""Exceptions raised by femodal.

Every message names the offending field, the value and the fix. The CLI turns a
:class:`FemodalError` into a one-line message on stderr and exit code 2.
"""

import math

__all__ = [
    "FemodalError",
    "InputError",
    "MeshError",
    "ConvergenceError",
    "FileFormatError",
    "require_number",
]


class FemodalError(Exception):
    """Base class of all errors femodal raises on purpose."""


class InputError(FemodalError, ValueError):
    """A user input (config value, outline, material) is invalid."""


class MeshError(FemodalError, RuntimeError):
    """Meshing failed or produced an unusable mesh."""


class ConvergenceError(FemodalError, RuntimeError):
    """An iterative solver did not reach the requested result."""


class FileFormatError(FemodalError, ValueError):
    """A file does not follow the format it claims to have."""


def require_number(value, name: str) -> float:
    """``value`` as a float, or an :class:`InputError` naming the field.

    Parameters
    ----------
    value : object
        A value read from a job file or given to a constructor.
    name : str
        The field's name in the message, e.g. ``"[pad] thickness_m"``.

    Returns
    -------
    float
        The finite number (booleans are refused); its unit is the field's, SI.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{name} = {value!r} must be a number (SI units).")
    return float(value)
