"""The job schemas on the command line and on disk: ``--help-schema``, ``--json-schema`` and
the committed JSON Schema files (``docs/schemas/``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["job_json_schema", "write_json_schemas", "add_schema_flags"]


def job_json_schema(kind: str) -> dict:
    """The JSON Schema of job ``kind``."""
    from .schema import json_schema
    from .schema_index import job_tables

    return json_schema(f"femodal {kind} job", job_tables(kind))


def write_json_schemas(folder) -> list:
    """Write ``<kind>.schema.json`` for every job into ``folder``; returns the paths."""
    from .schema_index import JOBS

    paths = []
    for kind in JOBS:
        path = Path(folder) / f"{kind}.schema.json"
        path.write_text(json.dumps(job_json_schema(kind), indent=1) + "\n")
        paths.append(path)
    return paths


class _SchemaAction(argparse.Action):
    """Print the job schema (text or JSON Schema) and exit 0, as --help does."""

    def __init__(self, option_strings, dest, kind: str, as_json: bool, **kwargs):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, **kwargs)
        self.kind, self.as_json = kind, as_json

    def __call__(self, parser, namespace, values, option_string=None):
        # the schemas import every job's dataclasses: only when asked, not on every start
        from .schema import schema_text
        from .schema_index import job_tables

        if self.as_json:
            text = json.dumps(job_json_schema(self.kind), indent=1) + "\n"
        else:
            title = f"The femodal {self.kind} job file (TOML, SI units)"
            text = schema_text(title, job_tables(self.kind))
        sys.stdout.write(text)
        parser.exit(0)


def add_schema_flags(parser: argparse.ArgumentParser, kind: str) -> None:
    """--help-schema (every table and key of the job file) and --json-schema (the same as a JSON
    Schema, for editors)."""
    parser.add_argument(
        "--help-schema",
        action=_SchemaAction,
        kind=kind,
        as_json=False,
        help="print every table and key of the job file (type, unit, default, range) and exit",
    )
    parser.add_argument(
        "--json-schema",
        action=_SchemaAction,
        kind=kind,
        as_json=True,
        help="print the job file's JSON Schema (for editors) and exit",
    )
