"""Every job's tables by job kind: the wheel, wheelset and rail jobs (:mod:`.job_schemas`) and the
contact, squeal and study jobs (:mod:`.schema_rom`)."""

from __future__ import annotations

from .job_schemas import rail_tables, wheel_tables, wheelset_tables
from .schema import Table

__all__ = ["JOBS", "job_tables"]
from .schema_rom import contact_tables, squeal_tables, study_tables

JOBS = ("wheel", "wheelset", "rail", "contact", "squeal", "study")


def job_tables(kind: str) -> tuple[Table, ...]:
    """The tables of job ``kind`` (one of :data:`JOBS`)."""
    return {
        "wheel": wheel_tables,
        "wheelset": wheelset_tables,
        "rail": rail_tables,
        "contact": contact_tables,
        "squeal": squeal_tables,
        "study": study_tables,
    }[kind]()
