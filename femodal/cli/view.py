"""Recordings, renders and plots of a wheel basis.

Writes DIR/wheel.rrd (every mode animated over one period, entity paths that name the mode,
the section, the contact point and the mode table; travelling waves for --rolling labels),
DIR/figures/wheel_mobility.png|svg and, with --render, pyvista PNGs of chosen modes. Nothing
opens a window unless --spawn is given.

Examples:
  femodal view out/example/basis.h5 --out out/example
  femodal view out/example/basis.h5 --rolling "(4,0)" "(2,r)" --render "(3,0)" --out out/view
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console

from ..basis import load_basis

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("view", help="rerun recording, renders and plots of a wheel basis",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel")
    p.add_argument("--out", type=Path, default=Path("out/view"), help="output folder [default: %(default)s]")
    p.add_argument("--rolling", nargs="*", default=[], metavar="LABEL", help="modes to show as travelling waves")
    p.add_argument("--render", nargs="*", default=[], metavar="LABEL", help="modes to render to PNG with pyvista")
    p.add_argument("--frames", type=int, default=12, help="frames per period [default: %(default)s]")
    p.add_argument("--spawn", action="store_true", help="open the rerun viewer on the recording")


def run(args: argparse.Namespace) -> int:
    from viz.plots import save_figure, wheel_mobility_figure
    from viz.views import spawn_viewer, view_wheel

    basis = load_basis(args.basis)
    console = Console(stderr=True)
    with console.status("recording modes"):
        rrd = view_wheel(basis, args.out, args.rolling, args.frames)
    files = [rrd] + save_figure(wheel_mobility_figure(basis), args.out / "figures" / "wheel_mobility")
    if args.render:
        from viz.render import render_mode

        files += [render_mode(basis, label, args.out / "figures" / f"mode {label}.png") for label in args.render]
    console.print(f"wrote {', '.join(str(p) for p in files)}")
    if args.spawn:
        spawn_viewer(rrd)
    return 0
