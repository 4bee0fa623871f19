"""femodal: railway wheel/rail squeal toolkit.

Commands:
  wheel   modal basis of an axisymmetric wheel (mesh, solve, classify, write files)
  rail    waveguide model of a rail on pads (dispersion, cut-ons, mobilities)
  rom     wheel and rail reduced-order models (state space, fit reports)
  export  a wheel basis as UFF, VTU, MATLAB or NumPy files
  squeal  squeal stability: unstable frequencies, mechanisms and responsible modes
  view    rerun recording, renders and plots of a wheel basis
  report  an HTML report of a run folder
  study   design screening, wear and squeal-occurrence studies (dask)
"""

from __future__ import annotations

import argparse
import logging
import sys

from .. import __version__
from ..errors import FemodalError

__all__ = ["main"]

from . import export, rail, report, rom, squeal, study, view, wheel

COMMANDS = {"wheel": wheel, "rail": rail, "rom": rom, "export": export, "squeal": squeal, "view": view,
            "report": report, "study": study}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="femodal", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"femodal {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress details")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMANDS.values():
        module.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (2 for input errors, no traceback)."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.WARNING)
    try:
        return COMMANDS[args.command].run(args)
    except FemodalError as exc:
        print(f"femodal {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
