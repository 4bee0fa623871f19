"""femodal: railway wheel/rail squeal toolkit (SI units: m, kg, s, Pa, N, Hz).

Exit codes: 0 done; 1 internal error (--debug shows the traceback);
2 bad input (one line naming the field, nothing written); 3 a study finished
with failed tasks (the others are written); 130 interrupted (Ctrl-C),
143 terminated (SIGTERM): earlier output is left as it was.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
import traceback
from pathlib import Path

from .. import __version__
from ..errors import FemodalError

# only what the signal handlers need loads before they are installed (main): rich and the
# command modules come after, so that an early Ctrl-C or SIGTERM still ends in one line
from .interrupts import Interrupted, handled, unwinding

__all__ = ["main", "build_parser", "EXIT_INPUT", "EXIT_PARTIAL", "EXIT_INTERNAL"]

COMMANDS = {
    "wheel": "modal basis of a wheel section (mesh, solve, label)",
    "wheelset": "modes of a wheelset: the axle and two wheels",
    "rail": "waveguide rail on pads: dispersion, cut-ons, mobilities",
    "contact": "wheel-rail contact geometry of a profile pair",
    "rom": "wheel and rail reduced-order models (state space)",
    "export": "a basis as UFF, VTU, MATLAB, TOML or a flexible body",
    "squeal": "squeal stability: frequencies, mechanisms, modes",
    "sound": "sound radiation of a basis's modes (BEM)",
    "view": "rerun recording, renders and plots of a basis",
    "report": "an HTML report of a run folder",
    "study": "design, wear and squeal-occurrence studies (dask)",
    "compare": "pair the modes of two bases by MAC",
    "validate": "check a job file without computing",
}
"""Every command and its one-line help; a command's module (``femodal.app.<name>``) is imported
only when that command runs, so ``femodal --help`` loads no numerical library."""
EXIT_INTERNAL, EXIT_INPUT, EXIT_PARTIAL, EXIT_SIGINT = 1, 2, 3, 130
_GLOBAL_FLAGS = ("-v", "--verbose", "--debug", "-q", "--quiet")


class OneLineParser(argparse.ArgumentParser):
    """argparse with one-line usage errors (exit 2) that point at ``--help``."""

    def error(self, message: str):
        self.exit(EXIT_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser(commands=None) -> argparse.ArgumentParser:
    """The ``femodal`` parser.

    Parameters
    ----------
    commands : iterable of str, optional
        The commands whose modules are imported and whose options are parsed; the others are
        listed by name and help only. None: every command (the full reference).

    Returns
    -------
    argparse.ArgumentParser
        The parser.
    """
    from .common import HelpFormatter, add_global_flags  # lazy: after the signal handlers

    parser = OneLineParser(prog="femodal", description=__doc__, formatter_class=HelpFormatter)
    parser.add_argument("--version", action="version", version=f"femodal {__version__}")
    add_global_flags(parser)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    full = set(COMMANDS) if commands is None else set(commands)
    for name, summary in COMMANDS.items():
        if name in full:
            _module(name).add_parser(sub)
        else:
            sub.add_parser(name, help=summary, add_help=False)
    return parser


def _module(name: str):
    return importlib.import_module(f".{name}", __package__)


def _command_in(argv: list[str]) -> str | None:
    """The command named in ``argv`` (the first word that is not a global flag), if any."""
    for word in argv:
        if word not in _GLOBAL_FLAGS:
            return word if word in COMMANDS else None
    return None


def _configure_logging(command: str, verbose: bool, quiet: bool = False) -> None:
    """Femodal's own log lines on stderr (warnings unless -q, INFO with -v); other libraries' stay
    at their defaults, dask's INFO lines only with -v."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter(f"femodal {command}: %(levelname)s: %(message)s"))
    log = logging.getLogger("femodal")
    log.handlers[:] = [handler]
    log.setLevel(logging.INFO if verbose else logging.ERROR if quiet else logging.WARNING)
    log.propagate = False
    for name in ("distributed", "dask"):
        logging.getLogger(name).setLevel(logging.INFO if verbose else logging.WARNING)


def _inputs(args: argparse.Namespace) -> list[Path]:
    """Every file the command reads: each existing file named on its command line (but --out)
    and, for a job file, every file the job names."""
    from .jobs.tables import job_files  # lazy: the job parsers load with the command

    found = []
    for name, value in vars(args).items():
        values = value if isinstance(value, list) else [value]
        for v in values:
            if name not in ("out", "dir") and isinstance(v, (str, Path)) and Path(v).is_file():
                found.append(Path(v))
    config = getattr(args, "config", None)
    if isinstance(config, Path) and config.is_file():
        try:
            found += job_files(config)
        except FemodalError:
            pass  # the command's own parse names the error
    return found


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (see the module docstring).

    The signal handlers come first, before the command's module (and its numerical libraries)
    is imported: an interrupt at any moment prints one line and exits 130 or 143.
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    command = _command_in(argv) or "command"
    with handled():
        return _run(command, argv)


def _run(command: str, argv: list[str]) -> int:
    debug = "--debug" in argv
    try:
        args = build_parser([command] if command in COMMANDS else ()).parse_args(argv)
        debug = args.debug
        _configure_logging(args.command, args.verbose, args.quiet)
        from .common import set_inputs, set_quiet  # lazy: after the signal handlers

        set_quiet(args.quiet)
        set_inputs(_inputs(args))
        return _module(args.command).run(args)
    except FemodalError as exc:
        print(f"femodal {command}: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except (KeyboardInterrupt, Interrupted) as exc:
        unwinding()
        print(f"femodal {command}: interrupted", file=sys.stderr)
        return getattr(exc, "exit_code", EXIT_SIGINT)
    # noqa: BLE001 - the last line of defence: a short message, not a traceback
    except Exception as exc:
        if debug:
            traceback.print_exc()
        print(
            f"femodal {command}: internal error: {type(exc).__name__}: {exc}"
            + ("" if debug else " (run with --debug for the traceback)"),
            file=sys.stderr,
        )
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
