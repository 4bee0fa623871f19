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
    permissions of an ordinary new one.

    Parameters
    ----------
    path : str or Path
        The file or folder.
    folder : bool
        A folder (mode 0777 less the umask) rather than a file (0666 less the umask); no units.
    """
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, (0o777 if folder else 0o666) & ~umask)


def atomic_write(path: str | Path, write: Callable[[str], None]) -> None:
    """Call ``write(tmp_path)`` and move the result to ``path`` only if it succeeds.

    A failed write leaves neither a partial ``path`` nor the temporary file.

    Parameters
    ----------
    path : str or Path
        The file to write.
    write : callable
        ``write(tmp_path)`` writes the whole file (its contents in SI units where it holds numbers).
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
    the path.

    Parameters
    ----------
    path : str or Path
        The HDF5 file.
    what : str
        What it should be (``"a basis"``), for the message.

    Returns
    -------
    h5py.File
        The file, open for reading (SI units in its datasets).
    """
    import h5py  # lazy: h5py loads only when this runs (start-up time)

    try:
        return h5py.File(path, "r")
    except OSError as exc:
        raise FileFormatError(f"{what} '{path}': cannot be opened as HDF5 ({exc}).") from exc


def schema_version(h, path: str | Path, what: str, current: int, command: str) -> int:
    """The ``schema_version`` attribute of an open file, which must be 1 or ``current``; otherwise
    a :class:`~femodal.errors.FileFormatError` naming ``what``, the path and the command that
    writes it again.

    Parameters
    ----------
    h : h5py.File
        The open file.
    path : str or Path
        Its path, for the message.
    what : str
        What it is, for the message.
    current : int
        The schema version this femodal writes.
    command : str
        The command that writes it again.

    Returns
    -------
    int
        The file's schema version (no units).
    """
    version = int(h.attrs.get("schema_version", -1))
    if version not in (1, current):
        raise FileFormatError(
            f"{what} '{path}': schema_version {version}, this femodal reads 1 and "
            f"{current}; write it again with {command}."
        )
    return version


def hdf5_strings(values) -> tuple[str, ...]:
    """A string dataset or attribute read back from HDF5 (bytes or str items) as a tuple of str.

    Parameters
    ----------
    values : array_like
        The dataset's or attribute's items (bytes or str).

    Returns
    -------
    tuple of str
        The strings (no units).
    """
    return tuple(v.decode() if isinstance(v, bytes) else str(v) for v in values)
