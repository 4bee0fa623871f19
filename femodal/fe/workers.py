"""The harmonics on threads: how many workers a solve may use, and the map that solves harmonics
0..n_max a few at a time, each on one BLAS thread, so that the result does not depend on the
count."""

from __future__ import annotations

import os
import sys
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, TypeVar

from threadpoolctl import threadpool_limits

from ..errors import InputError

__all__ = ["default_workers", "resolve_workers", "map_harmonics"]


T = TypeVar("T")


def default_workers() -> int:
    """The cores this process may use, or 1 inside a dask worker.

    A study runs one task per thread; more threads per task would oversubscribe the cores.

    Returns
    -------
    int
        Threads, a count (no units).
    """
    distributed = sys.modules.get("distributed")  # a dask worker has it loaded; importing costs 1 s
    if distributed is not None:
        try:
            distributed.get_worker()
            return 1
        except ValueError:  # loaded, but not running inside a worker
            pass
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


def resolve_workers(workers: int | None) -> int:
    """``workers`` as a count of threads.

    Parameters
    ----------
    workers : int or None
        Threads asked for; None for :func:`default_workers`.

    Returns
    -------
    int
        At least 1 (no units); an InputError otherwise.
    """
    workers = default_workers() if workers is None else int(workers)
    if workers < 1:
        raise InputError(f"workers = {workers} must be at least 1.")
    return workers


def map_harmonics(
    solve: Callable[[int], T],
    n_max: int,
    *,
    workers: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> list[T]:
    """``solve(n)`` for n = 0..n_max, ``workers`` at a time in threads, each on one BLAS thread
    (so that the result does not depend on ``workers``), in n order.

    Parameters
    ----------
    solve : callable
        One harmonic's solve.
    n_max : int
        Highest harmonic.
    workers : int, optional
        Threads; default :func:`default_workers`.
    progress : callable, optional
        Called with each harmonic as it completes, in n order.

    Returns
    -------
    list
        ``solve(n)`` at index n.
    """
    workers = resolve_workers(workers)
    done = []
    with threadpool_limits(1), ThreadPoolExecutor(max_workers=min(workers, n_max + 1)) as pool:
        for n, result in enumerate(pool.map(solve, range(n_max + 1))):
            done.append(result)
            if progress is not None:
                progress(n)
    return done
