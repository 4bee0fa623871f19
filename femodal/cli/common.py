"""Helpers shared by the CLI commands."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError

__all__ = ["config_path"]


def config_path(args: argparse.Namespace, example: Path) -> Path:
    """The job file of a command: its CONFIG argument or, with --example, the built-in one."""
    if args.example == (args.config is not None):
        raise InputError("give either a CONFIG file or --example (not both).")
    return example if args.example else args.config
