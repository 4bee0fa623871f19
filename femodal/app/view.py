"""Recordings, renders and plots of a wheel basis.

Writes DIR/wheel.rrd (every mode animated over one period, entity paths that name the mode,
the section, the contact point and the mode table; travelling waves for --rolling labels),
DIR/figures/wheel_mobility.png|svg, the mode atlas DIR/figures/mode_atlas.png|svg (every mode's
deformed section: columns n, rows family and nodal circles) and, with --render, pyvista PNGs.
Nothing
opens a window unless --spawn is given.

Examples
--------
  femodal view out/example/basis.h5 --out out/example
  femodal view out/example/basis.h5 --rolling "(4,0)" "(2,r)" --render "(3,0)" --out out/view
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..basis.files import load_basis
from ..errors import InputError
from .common import (
    add_command,
    check_output,
    positive_int,
    progress_bar,
    report_written,
    staged_output,
    stderr_console,
)

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers, "view", "rerun recording, renders and plots of a wheel basis", __doc__
    )
    p.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel")
    p.add_argument(
        "--out", type=Path, default=Path("out/view"), help="output folder [default: %(default)s]"
    )
    p.add_argument(
        "--rolling",
        nargs="*",
        default=[],
        metavar="LABEL",
        help="modes to show as travelling waves",
    )
    p.add_argument(
        "--render",
        nargs="*",
        default=[],
        metavar="LABEL",
        help="modes to render to PNG with pyvista",
    )
    p.add_argument(
        "--frames",
        type=int,
        default=12,
        help="frames per period, at least 2 [default: %(default)s]",
    )
    p.add_argument("--spawn", action="store_true", help="open the rerun viewer on the recording")


def run(args: argparse.Namespace) -> int:
    positive_int("--frames", args.frames, 2)
    check_output(args.out)
    basis = load_basis(args.basis)
    for option, labels in (("--rolling", args.rolling), ("--render", args.render)):
        missing = [label for label in labels if label not in basis.label]
        if missing:
            raise InputError(
                f"{option}: {missing} not in the basis; its labels are {sorted(set(basis.label))}."
            )
    standing = [label for label in args.rolling if basis.n[basis.index(label)] == 0]
    if standing:
        raise InputError(
            f"--rolling: {standing} have n = 0 (no doublet, no travelling wave); pick n >= 1 modes."
        )
    from ..viz.atlas import mode_atlas_figure  # lazy: plotting loads only when a command draws
    from ..viz.plots import (  # lazy: plotting loads only when a command draws
        save_figure,
        wheel_mobility_figure,
    )
    from ..viz.rerun_log import check_recording_size
    from ..viz.views import (  # lazy: plotting loads only when a command draws
        spawn_viewer,
        view_wheel,
    )

    check_recording_size(basis, args.frames, f"--frames {args.frames}")

    console = stderr_console()
    with staged_output(args.out) as tmp:
        with console.status("recording modes"):
            view_wheel(basis, tmp, args.rolling, args.frames)
        files = ["wheel.rrd"] + [
            f"figures/{p.name}"
            for p in save_figure(wheel_mobility_figure(basis), tmp / "figures" / "wheel_mobility")
        ]
        atlas = mode_atlas_figure(basis, title=f"{args.basis.parent.name or 'wheel'}: mode atlas")
        files += [f"figures/{p.name}" for p in save_figure(atlas, tmp / "figures" / "mode_atlas")]
        if args.render:
            from ..viz.render import render_mode  # lazy: plotting loads only when a command draws

            with progress_bar(console) as progress:
                bar = progress.add_task("rendering", total=len(args.render))
                for label in args.render:
                    picture = render_mode(basis, label, tmp / "figures" / f"mode {label}.png")
                    files.append(f"figures/{picture.name}")
                    progress.update(bar, advance=1)
    report_written(console, [args.out / f for f in files])
    if args.spawn:
        spawn_viewer(args.out / "wheel.rrd")
    return 0
