"""The frame every command runs in: parse -> validate -> compute -> write.

Outputs are staged in a hidden temporary folder beside the target and moved into place only when
the whole command has succeeded (:func:`staged_output`); a failed or interrupted command leaves
earlier output byte-identical and no temporary folder. :func:`check_output` refuses an output path
that cannot be written before any work is done. Progress bars show on a terminal only.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import shutil
import tempfile
import textwrap
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator, Sequence, TypeVar

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from ..errors import InputError
from ..files import default_permissions
from .interrupts import Interrupted, held, unwinding

__all__ = [
    "add_command",
    "add_global_flags",
    "job_from_args",
    "add_job_arguments",
    "check_output",
    "refuse_overwriting_inputs",
    "staged_output",
    "progress_bar",
    "Stages",
    "stderr_console",
    "report_written",
    "add_wide_flag",
    "print_table",
    "Interrupted",
    "positive",
    "positive_int",
]

Job = TypeVar("Job")


def job_from_args(
    args: argparse.Namespace, example: Callable[[], Job], load: Callable[..., Job]
) -> tuple[Job, str]:
    """The job of a command and its name: the CONFIG file's or, with --example, the built-in one."""
    if args.example == (args.config is not None):
        raise InputError("give either a CONFIG file or --example (not both).")
    return (
        (example(), "built-in example") if args.example else (load(args.config), args.config.name)
    )


HELP_WIDTH = 80
_GAP = re.compile(r"\S(\s{2,})\S")


def _blocks(text: str) -> list[tuple[int, list[str]]]:
    """The description's blocks as (first-line indent, lines): a block is a paragraph at column
    0, or an indented item with its deeper-indented continuation lines; blank lines and
    underlines (``-----``) are blocks of their own."""
    blocks: list[tuple[int, list[str]]] = []
    for line in text.splitlines():
        indent = len(line) - len(line.lstrip())
        alone = not line.strip() or set(line.strip()) == {"-"} or line.lstrip()[:2] == "- "
        last = blocks[-1] if blocks else None
        joins = (
            last is not None
            and last[1][-1].strip()
            and set(last[1][-1].strip()) != {"-"}
            and not alone
            # a paragraph's lines stand at column 0; an item's continuation lines deeper than
            # its first: an indented line after a paragraph is an item of its own (a list)
            and (indent > last[0] > 0 or indent == last[0] == 0)
        )
        if joins:
            last[1].append(line)
        else:
            blocks.append((indent, [line]))
    # a heading is the line above an underline, not part of the paragraph before it
    out: list[tuple[int, list[str]]] = []
    for indent, lines in blocks:
        if out and set(lines[0].strip()) == {"-"} and len(out[-1][1]) > 1:
            head = out[-1][1].pop()
            out.append((0, [head]))
        out.append((indent, lines))
    return out


def wrap_description(text: str, width: int = HELP_WIDTH) -> str:
    """``text`` with every block that has a line wider than ``width`` re-wrapped: a paragraph
    to ``width``, an indented item with the hanging indent of its continuation lines (or of
    its text after a gap of two spaces), a shell command with a trailing backslash."""
    out = []
    for indent, lines in _blocks(text):
        if all(len(line) <= width for line in lines):
            out += lines
            continue
        words = " ".join(line.strip() for line in lines)
        alone = not _GAP.search(lines[0], indent) and len(lines[0]) <= width
        if len(lines) > 1 and indent > 0 and alone:
            # an item whose name stands alone on its first line: the name, then its text
            hang = len(lines[1]) - len(lines[1].lstrip())
            rest = " ".join(line.strip() for line in lines[1:])
            out += [lines[0]] + textwrap.wrap(
                rest,
                width,
                initial_indent=" " * hang,
                subsequent_indent=" " * hang,
                break_on_hyphens=False,
                break_long_words=False,
            )
            continue
        if len(lines) > 1:
            hang = len(lines[1]) - len(lines[1].lstrip())
        else:
            gap = _GAP.search(lines[0], indent)
            if gap and gap.end() - 1 < width // 2:
                hang = gap.end() - 1  # an item's text after its name
            else:
                hang = indent + 4 if indent else 0  # a paragraph wraps flush left
        first = " " * indent
        if words.startswith(("femodal ", "python")):
            wrapped = textwrap.wrap(
                words,
                width - 2,
                initial_indent=first,
                subsequent_indent=" " * hang,
                break_on_hyphens=False,
                break_long_words=False,
            )
            out += [f"{w} \\" for w in wrapped[:-1]] + wrapped[-1:]
            continue
        head = lines[0][:hang] if hang > indent and len(lines) == 1 else first
        body = words if head == first else lines[0][hang:].strip()
        out += textwrap.wrap(
            body,
            width,
            initial_indent=head,
            subsequent_indent=" " * hang,
            break_on_hyphens=False,
            break_long_words=False,
        )
    return "\n".join(out)


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """argparse help at most :data:`HELP_WIDTH` columns (fewer on a narrower terminal), the
    description's own layout kept where it fits (:func:`wrap_description`)."""

    def __init__(self, prog, indent_increment=2, max_help_position=24, width=None):
        columns = shutil.get_terminal_size((HELP_WIDTH, 24)).columns
        width = min(HELP_WIDTH, columns) if width is None else width
        super().__init__(prog, indent_increment, max_help_position, width)

    def _fill_text(self, text, width, indent):
        return wrap_description(text, width)


def add_command(subparsers, name: str, help_text: str, doc: str | None) -> argparse.ArgumentParser:
    """The parser of command ``name``: its one-line help, its module docstring as description,
    and the global flags, which may also follow the command."""
    parser = subparsers.add_parser(
        name, help=help_text, description=doc, formatter_class=HelpFormatter
    )
    add_global_flags(parser, default=argparse.SUPPRESS)
    return parser


def add_global_flags(parser: argparse.ArgumentParser, default=None) -> None:
    """-v, --debug and -q (``default``: SUPPRESS on a command's parser, so that the flag given
    before the command is not reset)."""
    kwargs = {} if default is None else {"default": default}
    parser.add_argument(
        "-v",
        "--verbose",
        action="store_true",
        help="show femodal's log lines (and dask's)",
        **kwargs,
    )
    parser.add_argument(
        "--debug", action="store_true", help="show the traceback of an internal error", **kwargs
    )
    parser.add_argument(
        "-q",
        "--quiet",
        action="store_true",
        help="print errors only (no tables, progress, warnings or 'wrote' lines)",
        **kwargs,
    )


def add_job_arguments(parser: argparse.ArgumentParser, example: str, out: str) -> None:
    """The arguments every job command takes: CONFIG or --example and --out DIR (the schema
    flags are :func:`femodal.app.jobs.schema_flags.add_schema_flags`)."""
    kind = parser.prog.split()[-1]
    parser.add_argument(
        "config",
        nargs="?",
        type=Path,
        help=f"job file (TOML, SI units); its tables: femodal {kind} --help-schema",
    )
    parser.add_argument("--example", action="store_true", help=example)
    parser.add_argument(
        "--out", type=Path, default=Path(out), help="output folder [default: %(default)s]"
    )


def positive(name: str, value: float | None) -> float | None:
    """``value`` if it is None or a finite number > 0, else an InputError naming option ``name``."""
    if value is not None and not (value > 0 and math.isfinite(value)):
        raise InputError(f"{name} = {value!r} must be a positive finite number.")
    return value


def positive_int(name: str, value: int | None, minimum: int = 1) -> int | None:
    """``value`` if it is None or an integer >= ``minimum``, else an InputError naming ``name``."""
    if value is not None and value < minimum:
        raise InputError(f"{name} = {value!r} must be at least {minimum}.")
    return value


def _nearest_existing(path: Path) -> Path:
    path = path.absolute()
    while not path.exists():
        path = path.parent
    return path


def check_output(path: Path, *, is_file: bool = False, option: str = "--out") -> Path:
    """Refuse an output ``path`` that cannot be written, before any work is done.

    A folder output must not be an existing file, a file output not an existing folder, and the
    nearest existing folder above it must be a writable folder.
    """
    path = Path(path)
    if is_file and path.is_dir():
        raise InputError(f"{option} {path}: is a folder; give a file name.")
    if not is_file and path.exists() and not path.is_dir():
        raise InputError(f"{option} {path}: is a file; give a folder (existing or new).")
    base = _nearest_existing(path.parent if is_file or not path.exists() else path)
    if not base.is_dir():
        raise InputError(
            f"{option} {path}: '{base}' is a file, not a folder; choose another output path."
        )
    if not os.access(base, os.W_OK | os.X_OK):
        raise InputError(
            f"{option} {path}: folder '{base}' is not writable; choose another output path."
        )
    return path


_INPUTS: set[Path] = set()
"""The files this command reads (set by the CLI before it runs): no output may replace one."""


def refuse_overwriting_inputs(
    out: Path, writes: Sequence[str], inputs: Sequence[Path] | None = None, option: str = "--out"
) -> None:
    """Refuse an output folder where a file the command ``writes`` is one of its ``inputs``
    (an output must never replace an input).

    Parameters
    ----------
    out : Path
        The output folder.
    writes : sequence of str
        The names the command writes into it (a name ending in ``/``: a folder it writes
        anything into).
    inputs : sequence of Path, optional
        The files the command reads; default those the CLI named (:func:`set_inputs`).
    option : str
        The option named in the message.
    """
    read = _INPUTS if inputs is None else {Path(p).resolve() for p in inputs}
    for name in writes:
        target = (Path(out) / name).resolve()
        folder = name.endswith("/")  # a folder the command writes anything into
        if target in read or (folder and any(p.is_relative_to(target) for p in read)):
            raise InputError(
                f"{option} {out}: its {name} is an input of this job and would be replaced by "
                "the output of that name; choose another output folder or move the input."
            )


def set_inputs(paths) -> None:
    """Name the files the command reads (its job file, the files the job names, every file on
    its command line): :func:`staged_output` refuses to move an output over any of them.

    Parameters
    ----------
    paths : iterable of path-like
        The input files (no units).
    """
    _INPUTS.clear()
    _INPUTS.update(Path(p).resolve() for p in paths)


def refuse_replacing_an_input(dest: Path, option: str = "--out") -> None:
    """An InputError when writing ``dest`` would replace one of the command's inputs.

    Parameters
    ----------
    dest : Path
        A file about to be written (no units).
    option : str
        The option that chose the output, for the message.
    """
    if Path(dest).resolve() in _INPUTS:
        raise InputError(
            f"{option}: the output {dest} is an input of this command and would be replaced; "
            "choose another output folder or move the input."
        )


def _commit(tmp: Path, path: Path, is_file: bool) -> None:
    """Move the staged files into place (held against interruption by the caller), after
    checking that none of them replaces an input (then nothing is moved)."""
    if is_file:
        refuse_replacing_an_input(path)
        os.replace(tmp / path.name, path)
        return
    staged = sorted(p for p in tmp.rglob("*") if p.is_file())
    for src in staged:
        refuse_replacing_an_input(path / src.relative_to(tmp))
    path.mkdir(parents=True, exist_ok=True)
    for src in staged:
        dest = path / src.relative_to(tmp)
        dest.parent.mkdir(parents=True, exist_ok=True)
        os.replace(src, dest)


@contextmanager
def staged_output(path: str | Path, *, is_file: bool = False) -> Iterator[Path]:
    """A temporary folder beside ``path`` to write into; moved into place when the block succeeds.

    For a folder output every staged file replaces its namesake in ``path`` (other files there
    stay: several commands may write into one run folder). For a file output (``is_file``) the
    block writes ``tmp / path.name``. On any error or interruption the temporary folder, and the
    parent folders this call created, are removed and ``path`` is left as it was.
    """
    path = Path(path)
    created: list[Path] = []
    tmp = None
    try:
        # made under held(): a signal that arrives while the folder is being made is raised
        # inside this try, so that the folder is removed (a CI run once left it behind)
        with held():
            parent = path.parent.absolute()
            while not parent.exists():
                created.append(parent)
                parent = parent.parent
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"))
            default_permissions(tmp, folder=True)
        yield tmp
        with held():  # an interruption cannot leave a mix of old and new files
            _commit(tmp, path, is_file)
    except BaseException as exc:
        with held():
            if isinstance(exc, (KeyboardInterrupt, Interrupted)):
                unwinding()
            if tmp is not None:
                shutil.rmtree(tmp, ignore_errors=True)
            for folder in created:
                try:
                    folder.rmdir()
                except OSError:
                    break
        raise
    with held():
        shutil.rmtree(tmp, ignore_errors=True)


WIDE_COLUMNS = 160


def add_wide_flag(parser: argparse.ArgumentParser, columns: str) -> None:
    """--wide: the table with the ``columns`` that 80 columns leave out."""
    parser.add_argument(
        "--wide",
        action="store_true",
        help=f"print the table with {columns} (lines up to {WIDE_COLUMNS} columns)",
    )


def print_table(table, wide: bool = False) -> None:
    """Print a result table on stdout: within the terminal (80 columns in a pipe), or up to
    :data:`WIDE_COLUMNS` with ``wide``."""
    Console(width=WIDE_COLUMNS if wide else None, quiet=_QUIET[0]).print(table)


_QUIET = [False]
"""Whether the command runs with -q: set once by the CLI before the command runs."""


def set_quiet(quiet: bool) -> None:
    """``-q``: the commands print errors only (no tables, progress, notes or 'wrote' lines)."""
    _QUIET[0] = bool(quiet)


def stderr_console() -> Console:
    """The console for progress and 'wrote ...' lines (stderr; results go to stdout); silent
    under ``-q``."""
    return Console(stderr=True, quiet=_QUIET[0])


def stdout_console() -> Console:
    """The console for a command's results (tables, summaries) on stdout; silent under ``-q``."""
    return Console(quiet=_QUIET[0])


def report_written(console: Console, paths) -> None:
    """Print ``wrote PATH`` for each file written, one per line (a path is never split)."""
    for path in paths:
        console.print(f"wrote {path}", soft_wrap=True, highlight=False)


class Stages:
    """A command's stages as the tasks of one progress bar (meshing, solving, writing, ...),
    each started when the one before it is done, so the bar shows where the time goes.

    Parameters
    ----------
    progress : Progress
        The bar (:func:`progress_bar`).
    stages : sequence of (str, int)
        Each stage's description and number of steps, in order.
    """

    def __init__(self, progress: Progress, stages: Sequence[tuple[str, int]]):
        self.progress = progress
        self.tasks = {
            name: progress.add_task(name, total=total, start=k == 0)
            for k, (name, total) in enumerate(stages)
        }
        self.order = [name for name, _ in stages]
        self.totals = dict(stages)

    def advance(self, name: str) -> None:
        """One step of stage ``name`` done (the stages before it are finished, it is started)."""
        for earlier in self.order[: self.order.index(name)]:
            self.progress.start_task(self.tasks[earlier])
            self.progress.update(self.tasks[earlier], completed=self.totals[earlier])
        self.progress.start_task(self.tasks[name])
        self.progress.update(self.tasks[name], advance=1)


def progress_bar(console: Console) -> Progress:
    """A rich progress bar shown only when ``console`` is a terminal (quiet in pipes and CI)."""
    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
        disable=not console.is_terminal,
    )
