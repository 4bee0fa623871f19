"""Atomic file output: write to a temporary file beside the target, then rename."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable

from .errors import FileFormatError

__all__ = ["atomic_write", "default_permissions", "open_hdf5", "schema_version", "hdf5_strings"]


def default_permissions(path: str | Path, folder: bool = False) -> None:
    """Give a file (or ``folder``) made by ``mkstemp``/``mkdtemp`` (mode 0600/0700) the
    permissions of an ordinary new one."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, (0o777 if folder else 0o666) & ~umask)


def atomic_write(path: str | Path, write: Callable[[str], None]) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeds.

    A failed write leaves neither a partial ``path`` nor the temporary file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        default_permissions(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def open_hdf5(path: str | Path, what: str):
    """``h5py.File(path, "r")``, or a :class:`~femodal.errors.FileFormatError` naming ``what`` and
    the path."""
    import h5py  # lazy: h5py loads only when this runs (start-up time)

    try:
        return h5py.File(path, "r")
    except OSError as exc:
        raise FileFormatError(f"{what} '{path}': cannot be opened as HDF5 ({exc}).") from exc


def schema_version(h, path: str | Path, what: str, current: int, command: str) -> int:
    """The ``schema_version`` attribute of an open file, which must be 1 or ``current``; otherwise
    a :class:`~femodal.errors.FileFormatError` naming ``what``, the path and the command that
    writes it again."""
    version = int(h.attrs.get("schema_version", -1))
    if version not in (1, current):
        raise FileFormatError(
            f"{what} '{path}': schema_version {version}, this femodal reads 1 and "
            f"{current}; write it again with {command}."
        )
    return version


def hdf5_strings(values) -> tuple[str, ...]:
    """A string dataset or attribute read back from HDF5 (bytes or str items) as a tuple of str."""
    return tuple(v.decode() if isinstance(v, bytes) else str(v) for v in values)
