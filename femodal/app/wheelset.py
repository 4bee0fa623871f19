"""The modes of a wheelset: the axle and two wheels as one axisymmetric body, down to the axis.

Meshes the axle with both wheels pressed on (the press fits tied), solves every harmonic
n = 0..n_max free-free or on the axle boxes' springs, and names every mode below f_max_hz: axle
torsion T1, T2, ..., bending B1, ..., axial A1, ..., and wheel modes by the lone wheel's label
with the wheel that carries them: R or L (one wheel), s or a (both, symmetric or
antisymmetric about the mid-plane). Writes into DIR:
  basis.h5              the wheelset's basis (rigid-body modes first), for femodal export
                        (--interface journals: the Craig-Bampton body on both bearing centres),
                        femodal squeal (contacts on either wheel) and femodal view
  modes.json            its mode table
  wheelset_modes.json, wheelset_modes.csv
                        each elastic mode's carrier, symmetry, lone-wheel label and energy shares
  mass.json             mass (kg), centre of mass (m) and inertia tensor (kg m^2) of the wheelset
  figures/mode_atlas.png
                        the deformed section of every mode

Job file (TOML, SI units; every table optional):
  [wheelset]    back_to_back_m (1.360)
  [axle]        bearing_centres_m, journal_radius_m, journal_length_m, dust_guard_radius_m,
                dust_guard_length_m, body_radius_m, fillet_radius_m
  [wheels]      the [wheel] fields of femodal wheel, for both wheels
  [right_wheel], [left_wheel]
                overrides of [wheels] for one side (e.g. a worn profile, a thinner rim)
  [mesh]        size_m, tread_size_m, tread_band_m
  [solve]       f_max_hz (3000), n_max (8)
  [bearings]    radial_n_per_m, axial_n_per_m, tilting_nm_per_rad (per axle box; without
                this table the wheelset is free-free)
  [flexible_body]
                journals (true): also reduce the free wheelset to its two journals
  [[discs]]     one table per axle-mounted brake disc: z_m (its mid-plane, + towards the right
                wheel), hub_outer_radius_m, hub_length_m, web_thickness_m, ring_inner_radius_m,
                ring_outer_radius_m, ring_width_m, and [discs.material] (E, nu, rho; default
                grey cast iron); its own modes are (n,disc)

Examples
--------
  femodal wheelset --example --out out/wheelset
  femodal wheelset examples/wheelset_worn.toml --out out/wheelset_worn
  femodal export out/wheelset/basis.h5 --to nastran --interface journals --out out/wheelset/ws.bdf
"""

from __future__ import annotations

import argparse
import csv
import json
from dataclasses import asdict
from pathlib import Path

from rich import box
from rich.table import Table

from ..basis.files import save_basis, write_modes_json
from ..rom.craig_bampton import section_inertia
from ..wheelset.job import WheelsetJob
from .common import (
    add_command,
    add_job_arguments,
    add_wide_flag,
    check_output,
    job_from_args,
    print_table,
    progress_bar,
    refuse_overwriting_inputs,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)
from .jobs.schema_flags import add_schema_flags
from .jobs.wheelset import load_wheelset_job

__all__ = ["add_parser", "run", "OUTPUT_FILES", "mass_summary"]

OUTPUT_FILES = (
    "basis.h5",
    "modes.json",
    "wheelset_modes.json",
    "wheelset_modes.csv",
    "mass.json",
    "figures/mode_atlas.png",
)
COLUMNS = ("label", "n", "f_hz", "carrier", "symmetry", "wheel_label", "mac", "coupled_with")


def add_parser(subparsers) -> None:
    p = add_command(subparsers, "wheelset", "modes of a wheelset (axle and two wheels)", __doc__)
    add_job_arguments(p, "the example wheels on the default passenger axle", "out/wheelset")
    add_wide_flag(p, "the symmetry and each wheel's strain share")
    add_schema_flags(p, "wheelset")


def mass_summary(basis) -> dict:
    """Mass (kg), centre of mass (m) and inertia tensor about it (kg m^2) of the wheelset, by
    Pappus on its section (:func:`femodal.rom.craig_bampton.section_inertia`)."""
    whole = section_inertia(basis)
    return {
        "mass_kg": float(whole["mass_kg"]),
        "centre_of_mass_m": [float(v) for v in whole["centre_of_mass_m"]],
        "inertia_kg_m2": [[float(v) for v in row] for row in whole["inertia_kg_m2"]],
        "frame": "z along the axle towards the right wheel, origin at the mid-plane",
    }


def _write(result, folder: Path, title: str) -> None:
    from ..viz.atlas import mode_atlas_figure  # lazy: plotting loads only when a command draws
    from ..viz.plots import save_figure

    modes, basis = result.modes, result.basis
    save_basis(basis, folder / "basis.h5")
    write_modes_json(basis, folder / "modes.json")
    (folder / "mass.json").write_text(json.dumps(mass_summary(basis), indent=1))
    (folder / "figures").mkdir()
    save_figure(mode_atlas_figure(basis, title=title), folder / "figures" / "mode_atlas", ("png",))
    rows = [asdict(m) for m in modes]
    (folder / "wheelset_modes.json").write_text(json.dumps(rows, indent=1))
    with open(folder / "wheelset_modes.csv", "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(
            [*COLUMNS, "axle_strain_share", "right_kinetic_share", "left_kinetic_share"]
        )
        for m in modes:
            writer.writerow(
                [getattr(m, c) for c in COLUMNS]
                + [
                    m.strain_share["axle"],
                    m.kinetic_share["wheel_right"],
                    m.kinetic_share["wheel_left"],
                ]
            )


def run(args: argparse.Namespace) -> int:
    job, name = job_from_args(args, WheelsetJob, load_wheelset_job)
    check_output(args.out)
    refuse_overwriting_inputs(args.out, OUTPUT_FILES)
    console = stderr_console()
    with staged_output(args.out) as tmp:
        with progress_bar(console) as progress:
            total = (job.n_max + 1) * (2 if job.journals else 1)
            task = progress.add_task("solving harmonics", total=total)
            result = job.solve(progress=lambda n: progress.update(task, advance=1))
        with console.status("writing the basis and the atlas"):
            _write(result, tmp, f"{name}: mode atlas")
    modes = result.modes
    if not args.quiet:
        # one line per mode within 80 columns: the symmetry is the label's s or a
        table = Table(
            title=f"{name}: {len(modes)} modes below {job.f_max_hz:g} Hz",
            box=box.SIMPLE_HEAD,
            pad_edge=False,
        )
        wide = ("symmetry", "right strain", "left strain") if args.wide else ()
        columns = ("label", "n", "f [Hz]", "carrier", "wheel mode (MAC)", "axle strain", *wide)
        for col in columns:
            table.add_column(
                col,
                justify="left"
                if col in ("label", "carrier", "wheel mode (MAC)", "symmetry")
                else "right",
                no_wrap=True,
            )
        for m in modes:
            extra = (
                (
                    m.symmetry,
                    f"{m.strain_share['wheel_right']:.2f}",
                    f"{m.strain_share['wheel_left']:.2f}",
                )
                if args.wide
                else ()
            )
            table.add_row(
                m.label,
                str(m.n),
                f"{m.f_hz:.1f}",
                m.carrier,
                f"{m.wheel_label} ({m.mac:.2f})" if m.wheel_label else "",
                f"{m.strain_share['axle']:.2f}",
                *extra,
            )
        print_table(table, wide=args.wide)
        mass = mass_summary(result.basis)
        stdout_console().print(
            f"mass {mass['mass_kg']:.1f} kg; inertia {mass['inertia_kg_m2'][2][2]:.2f} kg m^2 "
            f"about the axle, {mass['inertia_kg_m2'][0][0]:.1f} kg m^2 about a diameter"
        )
    report_written(console, [args.out / f for f in OUTPUT_FILES])
    return 0
