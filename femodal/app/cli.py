"""femodal: railway wheel/rail squeal toolkit.

Commands:
  wheel   modal basis of an axisymmetric wheel (mesh, solve, classify, write files)
  rail    waveguide model of a rail on pads (dispersion, cut-ons, mobilities)
  contact wheel-rail contact geometry from profiles (contact points, Delta r, conicity)
  rom     wheel and rail reduced-order models (state space, fit reports)
  export  a wheel basis as UFF, VTU, MATLAB, NumPy or TOML files, or a flexible body
          (Nastran, OP4, EXUDYN)
  squeal  squeal stability: unstable frequencies, mechanisms and responsible modes
  view    rerun recording, renders and plots of a wheel basis
  report  an HTML report of a run folder
  study   design screening, wear and squeal-occurrence studies (dask)
  compare pair the modes of two bases by MAC (designs, wear states, meshes)

Exit codes: 0 done; 1 internal error (--debug shows the traceback); 2 bad input (one line naming
the field, nothing written); 3 a study finished with failed tasks (the others are written);
130 interrupted (Ctrl-C), 143 terminated (SIGTERM): earlier output is left as it was.
"""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import traceback

from .. import __version__
from ..errors import FemodalError
from . import compare, contact, export, rail, report, rom, squeal, study, view, wheel
from .common import Interrupted, raise_interrupted

__all__ = ["main", "build_parser", "EXIT_INPUT", "EXIT_PARTIAL", "EXIT_INTERNAL"]

COMMANDS = {
    "wheel": wheel,
    "rail": rail,
    "contact": contact,
    "rom": rom,
    "export": export,
    "squeal": squeal,
    "view": view,
    "report": report,
    "study": study,
    "compare": compare,
}
EXIT_INTERNAL, EXIT_INPUT, EXIT_PARTIAL, EXIT_SIGINT = 1, 2, 3, 130


class OneLineParser(argparse.ArgumentParser):
    """argparse with one-line usage errors (exit 2) that point at ``--help``."""

    def error(self, message: str):
        self.exit(EXIT_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="femodal", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--version", action="version", version=f"femodal {__version__}")
    parser.add_argument(
        "-v", "--verbose", action="store_true", help="show femodal's log lines (and dask's)"
    )
    parser.add_argument(
        "--debug", action="store_true", help="show the traceback of an internal error"
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMANDS.values():
        module.add_parser(sub)
    return parser


def _configure_logging(command: str, verbose: bool) -> None:
    """Femodal's own log lines on stderr (warnings always, INFO with -v); other libraries' stay
    at their defaults, dask's INFO lines only with -v."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter(f"femodal {command}: %(levelname)s: %(message)s"))
    log = logging.getLogger("femodal")
    log.handlers[:] = [handler]
    log.setLevel(logging.INFO if verbose else logging.WARNING)
    log.propagate = False
    for name in ("distributed", "dask"):
        logging.getLogger(name).setLevel(logging.INFO if verbose else logging.WARNING)


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (see the module docstring)."""
    args = build_parser().parse_args(argv)
    _configure_logging(args.command, args.verbose)
    previous = signal.signal(signal.SIGTERM, raise_interrupted)
    try:
        return COMMANDS[args.command].run(args)
    except FemodalError as exc:
        print(f"femodal {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except KeyboardInterrupt:
        print(f"femodal {args.command}: interrupted", file=sys.stderr)
        return EXIT_SIGINT
    except Interrupted as exc:
        print(f"femodal {args.command}: interrupted", file=sys.stderr)
        return exc.exit_code
    # noqa: BLE001 - the last line of defence: a short message, not a traceback
    except Exception as exc:
        if args.debug:
            traceback.print_exc()
        print(
            f"femodal {args.command}: internal error: {type(exc).__name__}: {exc}"
            + ("" if args.debug else " (run with --debug for the traceback)"),
            file=sys.stderr,
        )
        return EXIT_INTERNAL
    finally:
        signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
