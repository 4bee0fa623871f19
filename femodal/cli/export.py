"""Export a wheel modal basis to the formats other tools read.

  --to uff   universal file: nodes (2411), mode shapes (55) with modal mass and damping, and
             the contact-point mobilities (58); for test-analysis software
  --to vtu   the revolved 3D wheel with one point-data field per mode, for ParaView
  --to mat   MATLAB file of the wheel ROM's state space (A, B, C, D, signal names)
  --to npz   the same as NumPy .npz

Examples:
  femodal export out/example/basis.h5 --to uff --out out/example/wheel.uff
  femodal export out/example/basis.h5 --to vtu --out out/example/wheel.vtu
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from rich.console import Console

from rom.exchange import save_state_space, write_uff, write_vtu
from rom.statespace import state_space
from rom.wheel_rom import wheel_rom

from ..basis import load_basis
from ..errors import InputError
from ..mobility import mobility

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("export", help="write a basis as UFF, VTU, MATLAB or NumPy files",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel")
    p.add_argument("--to", choices=("uff", "vtu", "mat", "npz"), required=True, help="output format")
    p.add_argument("--out", type=Path, required=True, help="output file")
    p.add_argument("--n-theta", type=int, default=None, help="angles of the revolved grid [uff: 16, vtu: 48]")


def run(args: argparse.Namespace) -> int:
    if args.out.suffix.lower() != f".{args.to}":
        raise InputError(f"--out {args.out} should end in .{args.to} for --to {args.to}.")
    basis = load_basis(args.basis)
    if args.to == "uff":
        f = np.geomspace(20.0, basis.f_max_hz, 400)
        directions = ("1", "2", "3")
        write_uff(basis, args.out, n_theta=args.n_theta or 16, frf=(f, mobility(basis, f, directions=(1, 2, 3)), directions))
    elif args.to == "vtu":
        write_vtu(basis, args.out, n_theta=args.n_theta or 48)
    else:
        save_state_space(state_space(wheel_rom(basis).model), args.out)
    Console(stderr=True).print(f"wrote {args.out}")
    return 0
