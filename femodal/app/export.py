"""Export a wheel modal basis to the formats other tools read.

  --to uff   universal file: nodes (2411), mode shapes (55) with modal mass and damping, and
             the contact-point mobilities (58, function type 4: FRF); for test-analysis software
  --to vtu   the revolved 3D wheel with one point-data field per mode (binary, compressed,
             single precision, on the section's corner nodes), for ParaView
  --to mat   MATLAB file of the wheel ROM's state space (A, B, C, D, signal names)
  --to npz   the same as NumPy .npz
  --to toml  the modes as a table ([[wheel.modes]] of a squeal job: frequency, damping, modal mass
             and the contact-point shapes in directions 1 ... 6; --labels picks modes)
  --to nastran (or bdf)
             a Nastran SOL 103 deck (.bdf; --nastran-include: the bulk data alone, to INCLUDE)
             of the Craig-Bampton body with --interface hub: the master
             GRID at
             the wheel centre, one SPOINT per fixed-interface mode, DMIG KAAX, MAAX, BAAX, and the
             revolved solid (GRIDs, CPENTA15, MAT1, PSOLID, the hub RBE2; --n-theta angles)
  --to op4   the same three matrices as a binary OP4 file (coordinates: master X, Y, Z, RX, RY, RZ,
             then the fixed-interface modes in the order femodal export --to nastran lists them)
  --interface hub (a wheel clamped at its bore; the default for a wheel basis) or journals (a
             wheelset basis from femodal wheelset; its default): the masters of the flexible body.
             journals: two master GRIDs at the bearing centres (1 right, 2 left), each bearing seat
             rigid to its master, so 12 boundary DOFs with elastic constraint modes, then the
             fixed-interface modes (both seats clamped); for exudyn the frame is the right
             journal's master and the modes are the left journal's constraint modes and the
             fixed-interface modes (examples/exudyn_wheelset.py)
  --to exudyn  an EXUDYN flexible body (.npz, ObjectFFRFreducedOrderInterface.LoadFromFile) with
             --interface hub: the clamped modes on the revolved 18-node wedge ring (--n-theta
             sectors, default 2 n_max + 4), its 3D mass matrix and the floating-frame invariants,
             streamed one angle row at a time; see examples/exudyn_wheel.py

Examples
--------
  femodal export out/example/basis.h5 --to uff --out out/example/wheel.uff
  femodal export out/example/basis.h5 --to vtu --out out/example/wheel.vtu --n-theta 32
  femodal export out/example/basis.h5 --to nastran --interface hub --out out/example/wheel.bdf
  femodal export out/example/basis.h5 --to exudyn --interface hub --out out/example/wheel_exudyn.npz
  femodal export out/wheelset/basis.h5 --to nastran --interface journals --out out/wheelset/ws.bdf
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from ..basis.files import load_basis
from ..basis.mobility import contact_shapes, mobility
from ..basis.revolve import default_angles, min_angles
from ..errors import InputError
from ..frames import Direction
from ..limits import require_memory
from ..rom.craig_bampton import (
    craig_bampton,
    journal_body,
    require_hub_interface,
    require_journal_interface,
)
from ..rom.exchange import save_state_space, write_uff, write_vtu
from ..rom.exchange.exudyn import write_exudyn_body
from ..rom.exchange.nastran import revolved_geometry, write_nastran_dmig
from ..rom.exchange.op4 import write_op4
from ..rom.statespace import state_space
from ..rom.tabulated import TABLE_DIRECTIONS, TabulatedMode
from ..rom.wheel_rom import wheel_rom
from .common import (
    add_command,
    check_output,
    positive,
    positive_int,
    report_written,
    staged_output,
    stderr_console,
)
from .jobs.modes_table import write_modes_table

FLEXIBLE = ("bdf", "op4", "exudyn")
"""Formats that are a flexible body (Craig-Bampton or EXUDYN): they need ``--interface hub``."""

__all__ = ["add_parser", "run", "DEFAULT_N_THETA", "MIN_N_THETA"]

DEFAULT_N_THETA = {"uff": 16}
MIN_N_THETA = 8
"""Fewer angles than this cannot show even an n = 2 mode as more than a polygon."""


def _modes_toml(basis, labels, side: str) -> str:
    """The basis's modes (or ``labels``) as squeal-job mode tables at the nominal contact
    'tread'."""
    psi = contact_shapes(basis, side)
    flexible = [i for i in range(basis.n_modes) if basis.family[i] != "rigid"]
    picked = [basis.index(label) for label in labels] if labels else flexible
    modes = [
        TabulatedMode(
            label=basis.label[i],
            f_hz=float(basis.f_hz[i]),
            damping=float(basis.damping_ratio[i]),
            modal_mass_kg=float(basis.modal_mass_kg[i]),
            side=side,
            shapes={"tread": {d: float(psi[i, d - 1]) for d in TABLE_DIRECTIONS}},
        )
        for i in picked
    ]
    return (
        "# wheel modes written by femodal export --to toml (nominal contact frame, SI units)\n"
        + write_modes_table(modes, "tread")
    )


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers,
        "export",
        "write a basis as UFF, VTU, MATLAB, NumPy or TOML files, or as "
        "a flexible body (Nastran, OP4, EXUDYN)",
        __doc__,
    )
    p.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel or femodal wheelset")
    p.add_argument(
        "--to",
        choices=("uff", "vtu", "mat", "npz", "toml", "nastran", "bdf", "op4", "exudyn"),
        required=True,
        help="output format",
    )
    p.add_argument(
        "--nastran-include",
        action="store_true",
        help="with --to nastran: write the bulk data alone (no SOL 103 executive and case "
        "control), for INCLUDE in your own deck",
    )
    p.add_argument(
        "--interface",
        choices=("hub", "journals"),
        default=None,
        help="with --to nastran, op4 or exudyn: the flexible body's interface, the hub bore "
        "or a wheelset's two bearing seats, each rigid to a master node [hub for a wheel "
        "basis, journals for a wheelset basis]",
    )
    p.add_argument(
        "--f-max",
        type=float,
        default=None,
        help="with --to nastran, op4 or exudyn: highest fixed-interface mode kept, Hz [all]",
    )
    p.add_argument(
        "--labels",
        nargs="*",
        default=None,
        metavar="LABEL",
        help="with --to toml: the modes to write [all]",
    )
    p.add_argument(
        "--side",
        choices=("right", "left"),
        default="right",
        help="with --to toml: wheel side [right]",
    )
    p.add_argument("--out", type=Path, required=True, help="output file")
    p.add_argument(
        "--n-theta",
        type=int,
        default=None,
        help=f"angles of the revolved grid, at least {MIN_N_THETA} [uff: 16; vtu, "
        f"nastran, exudyn: 2 n_max + 4, at least 2 n_max + 1]",
    )


def _check_options(args: argparse.Namespace, to: str) -> None:
    ending = {"exudyn": ".npz"}.get(to, f".{to}")
    if args.out.suffix.lower() != ending:
        raise InputError(f"--out {args.out} should end in {ending} for --to {args.to}.")
    positive_int("--n-theta", args.n_theta, MIN_N_THETA)
    positive("--f-max", args.f_max)
    if args.n_theta is not None and to in ("mat", "npz", "toml", "op4"):
        raise InputError(
            f"--n-theta applies to uff, vtu, nastran and exudyn, not to --to {args.to}."
        )
    if args.interface is not None and to not in FLEXIBLE:
        raise InputError(
            f"--interface {args.interface} goes with --to nastran, op4 or exudyn (a flexible body "
            "needs its interface); drop it for other formats."
        )
    if args.nastran_include and to != "bdf":
        raise InputError(f"--nastran-include goes with --to nastran, not --to {args.to}.")


def _angles(args: argparse.Namespace, to: str, basis) -> int | None:
    """The angles of the revolved ring or the UFF grid (a ring must resolve the highest
    harmonic; a UFF grid is a test grid, coarse on purpose)."""
    revolved = to in ("vtu", "bdf", "exudyn")
    n_theta = args.n_theta or (default_angles(basis.n_max) if revolved else DEFAULT_N_THETA.get(to))
    if revolved and n_theta < min_angles(basis.n_max):
        raise InputError(
            f"--n-theta {n_theta}: the basis has harmonics up to n = {basis.n_max}; give at least "
            f"{min_angles(basis.n_max)} angles."
        )
    return n_theta


def _interface(args: argparse.Namespace, basis) -> str:
    """The flexible body's interface: as asked, else the one the basis has."""
    if args.interface is not None:
        return args.interface
    return "journals" if basis.journals is not None else "hub"


def _flexible_body(args: argparse.Namespace, to: str, basis):
    """The checked interface and, but for EXUDYN, the Craig-Bampton body on it."""
    if _interface(args, basis) == "journals":
        require_journal_interface(basis)
        return None if to == "exudyn" else journal_body(basis, f_max_hz=args.f_max)
    require_hub_interface(basis)
    return None if to == "exudyn" else craig_bampton(basis, f_max_hz=args.f_max)


def _write(to: str, target: Path, basis, body, n_theta, args: argparse.Namespace) -> None:
    if to == "uff":
        f = np.geomspace(20.0, basis.f_max_hz, 400)
        directions = (Direction.LONGITUDINAL, Direction.LATERAL, Direction.NORMAL)
        frf = (f, mobility(basis, f, directions=directions), tuple(d.code for d in directions))
        write_uff(basis, target, n_theta=n_theta, frf=frf)
    elif to == "vtu":
        write_vtu(basis, target, n_theta=n_theta)
    elif to == "toml":
        target.write_text(_modes_toml(basis, args.labels, args.side))
    elif to == "bdf":
        write_nastran_dmig(
            body,
            target,
            title=args.basis.parent.name or "wheel",
            geometry=revolved_geometry(basis, n_theta, _interface(args, basis)),
            include=args.nastran_include,
        )
    elif to == "op4":
        write_op4(body, target)
    elif to == "exudyn":
        write_exudyn_body(basis, target, n_theta, args.f_max, _interface(args, basis))
    else:
        save_state_space(state_space(wheel_rom(basis).model), target)


def run(args: argparse.Namespace) -> int:
    """Run ``femodal export``: every option checked before the basis is read and a file written."""
    to = "bdf" if args.to == "nastran" else args.to  # one format, two names
    _check_options(args, to)
    check_output(args.out, is_file=True)
    basis = load_basis(args.basis)
    if args.labels:
        missing = [label for label in args.labels if label not in basis.label]
        if missing:
            raise InputError(
                f"--labels: {missing} not in the basis; its labels are {sorted(set(basis.label))}."
            )
    n_theta = _angles(args, to, basis)
    if n_theta is not None:
        # the revolved mode shapes (every node at every angle), and a body's matrices beside them
        per_point = 3 * 8 * (basis.n_modes + 8) * (3 if to in FLEXIBLE else 1)
        require_memory(
            n_theta * len(basis.nodes) * per_point, f"--n-theta {n_theta}", "give fewer angles"
        )
    elastic = basis.f_hz[np.array(basis.family) != "rigid"]
    if args.f_max is not None and to in FLEXIBLE and not np.any(elastic <= args.f_max):
        raise InputError(
            f"--f-max {args.f_max:g}: no mode of the basis lies below it (the lowest is "
            f"{elastic.min():.1f} Hz); raise it or leave it out."
        )
    body = _flexible_body(args, to, basis) if to in FLEXIBLE else None
    console = stderr_console()
    with staged_output(args.out, is_file=True) as tmp, console.status(f"writing {args.out.name}"):
        _write(to, tmp / args.out.name, basis, body, n_theta, args)
    report_written(console, [args.out])
    return 0
