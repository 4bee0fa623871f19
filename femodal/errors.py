"""Exceptions raised by femodal.

Every message names the offending field, the value and the fix. The CLI turns a
:class:`FemodalError` into a one-line message on stderr and exit code 2.
"""

__all__ = ["FemodalError", "InputError", "MeshError", "ConvergenceError", "FileFormatError"]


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
