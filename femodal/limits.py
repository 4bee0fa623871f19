"""Bounds on what one run may ask of the machine: memory estimated before allocating.

A size option (angles of a revolved grid, frames of an animation, simulated seconds) multiplies
the arrays a command allocates. The estimate is checked before any work, so an absurd value is
a one-line :class:`~femodal.errors.InputError` naming the option, not a ``MemoryError`` after
minutes.
"""

import os
from pathlib import Path

from .errors import InputError

__all__ = [
    "MAX_FREQUENCY_HZ",
    "MAX_FREQUENCIES",
    "MEMORY_SHARE",
    "machine_memory_bytes",
    "require_band",
    "require_memory",
]

MAX_FREQUENCY_HZ = 50e3
"""The highest frequency limit a job may ask for, Hz: squeal and rolling noise lie below
20 kHz, and the element sizes that resolve the wheel's modes there are the ones users give."""

MAX_FREQUENCIES = 100_000
"""The most frequency points of one response (each is one solve of the rail)."""

MEMORY_SHARE = 0.5
"""The share of the machine's memory one estimated allocation may take (the rest is the
process's other arrays, the operating system and the other workers)."""

_CGROUP_LIMITS = ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes")


def machine_memory_bytes() -> int:
    """The memory this process may use, bytes: the physical memory, or a smaller container
    (cgroup) limit.

    Returns
    -------
    int
        The bound, bytes (no SI prefix; dimensionless count).
    """
    total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    for path in _CGROUP_LIMITS:
        try:
            text = Path(path).read_text().strip()
        except OSError:
            continue
        if text.isdigit():
            total = min(total, int(text))
    return total


def require_memory(n_bytes: float, field: str, fix: str) -> None:
    """Refuse a run whose estimated allocation exceeds :data:`MEMORY_SHARE` of the machine.

    Parameters
    ----------
    n_bytes : float
        The estimated peak allocation, bytes (dimensionless count).
    field : str
        The option or job field that sets the size, e.g. ``"--n-theta 10000000"``.
    fix : str
        What to do instead, e.g. ``"give fewer angles"``.

    Raises
    ------
    InputError
        When the estimate is above the bound.
    """
    available = machine_memory_bytes()
    if n_bytes > MEMORY_SHARE * available:
        raise InputError(
            f"{field} needs about {n_bytes / 2**30:.3g} GiB, more than {MEMORY_SHARE:.0%} of "
            f"this machine's {available / 2**30:.3g} GiB; {fix}."
        )


def require_band(f_max_hz: float, field: str) -> None:
    """Refuse a frequency limit above :data:`MAX_FREQUENCY_HZ`.

    Parameters
    ----------
    f_max_hz : float
        The limit asked for, Hz.
    field : str
        The job field, e.g. ``"[solve] f_max_hz"``.

    Raises
    ------
    InputError
        When the limit is above the bound (the solve would run for hours).
    """
    if f_max_hz > MAX_FREQUENCY_HZ:
        raise InputError(
            f"{field} = {f_max_hz:g} Hz is above {MAX_FREQUENCY_HZ:g} Hz (squeal lies below "
            "20 kHz; above it the solve runs for hours); lower it."
        )
