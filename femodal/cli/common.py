"""Helpers shared by the CLI commands."""

from __future__ import annotations

import argparse
from typing import Callable, TypeVar

from ..errors import InputError

__all__ = ["job_from_args"]

Job = TypeVar("Job")


def job_from_args(args: argparse.Namespace, example: Callable[[], Job], load: Callable[..., Job]) -> tuple[Job, str]:
    """The job of a command and its name: the CONFIG file's or, with --example, the built-in one."""
    if args.example == (args.config is not None):
        raise InputError("give either a CONFIG file or --example (not both).")
    return (example(), "built-in example") if args.example else (load(args.config), args.config.name)
