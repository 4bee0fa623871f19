"""rerun recordings as files: written atomically with an id made from their content, and read back
entity by entity (the tests' and the report's view of a recording)."""

from __future__ import annotations

import hashlib
import uuid
from pathlib import Path
from typing import Callable

from femodal.files import atomic_write

__all__ = ["write_rrd", "rrd_entities"]


def write_rrd(
    path: str | Path, log: Callable, application_id: str = "femodal", content: bytes = b""
) -> None:
    """Record ``log(rec)`` into ``path`` atomically (a failed recording leaves no file).

    The recording id is a UUID of ``application_id`` and ``content`` (what the recording is made
    from), so that the same input gives the same recording, and different inputs opened side by
    side in one viewer stay apart; no start-time property is written. Only rerun's row ids,
    which carry a timestamp, differ between two runs.

    Parameters
    ----------
    path : str or Path
        The .rrd file.
    log : callable
        ``log(rec)`` logs the content (m, s).
    application_id : str
        rerun's application id.
    content : bytes
        What the recording is made from (its id).
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    recording_id = uuid.uuid5(
        uuid.NAMESPACE_URL, f"femodal:{application_id}:" + hashlib.sha256(content).hexdigest()
    )

    def write(tmp):
        rec = rr.RecordingStream(application_id, recording_id=recording_id, send_properties=False)
        rec.save(tmp)
        log(rec)
        rec.flush()
        rec.disconnect()

    atomic_write(Path(path), write)


def rrd_entities(path: str | Path, static: bool = False) -> dict[str, int]:
    """Animation frames per entity path of an ``.rrd`` file: temporal rows (static rows with
    ``static=True``) that carry vertex positions or line strips (read back with rerun's own
    reader).

    Parameters
    ----------
    path : str or Path
        An .rrd file.
    static : bool
        Count static rows.

    Returns
    -------
    dict of str to int
        Entity path -> rows (no units).
    """
    from rerun.chunk import RrdReader  # lazy: rerun loads only when this runs (start-up time)

    rows: dict[str, int] = {}
    for chunk in RrdReader(str(path)).stream():
        if chunk.is_static != static:
            continue
        batch = chunk.to_record_batch()
        cols = [
            c for c in batch.schema.names if c.endswith("vertex_positions") or c.endswith("strips")
        ]
        n = sum(batch.num_rows - batch.column(c).null_count for c in cols)
        if n:
            rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + n
    return rows
