"""Check a job file without computing anything: every table, field, path and limit that the
command itself checks before it meshes or solves, and nothing written.

  femodal validate COMMAND JOB.toml

COMMAND is the command the job is for (wheel, wheelset, rail, contact, squeal, study). Exit 0
and one line when the job is valid; exit 2 and the same one-line error the command would give
otherwise. The files a job names are opened and checked as the run does (a squeal job's basis,
its contacts' points on that basis, its rail file and microphones). The geometry is built and
the mesh's size estimated (no meshing); a wheel job also
prints the plausibility warnings of femodal wheel and is refused, as there, when its values are
unusual (--allow-unusual lets them through). What only the computation finds is not checked: a
profile pair that never touches, or a lateral shift past flange climb, shows in the contact
search itself.

Examples
--------
  femodal validate wheel examples/wheel_680_tram.toml
  femodal validate squeal examples/squeal_two_contacts.toml
  femodal validate study examples/study_wear.toml
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from ..errors import InputError
from .common import add_command, stderr_console

__all__ = ["add_parser", "run", "check_job", "KINDS"]

KINDS = ("wheel", "wheelset", "rail", "contact", "squeal", "study")

log = logging.getLogger(__name__)


def add_parser(subparsers) -> None:
    p = add_command(subparsers, "validate", "check a job file without computing", __doc__)
    p.add_argument("kind", choices=KINDS, metavar="COMMAND", help=f"one of {', '.join(KINDS)}")
    p.add_argument("job", type=Path, help="the job file (TOML)")
    p.add_argument(
        "--basis",
        type=Path,
        help="with squeal: the basis the run will take (--basis of femodal squeal), checked too",
    )
    p.add_argument(
        "--allow-unusual",
        action="store_true",
        help="with wheel: accept unusual values, as femodal wheel --allow-unusual",
    )


def check_job(
    kind: str,
    data: dict,
    base: Path = Path("."),
    allow_unusual: bool = False,
    basis: Path | None = None,
) -> str:
    """Parse and check the parsed TOML ``data`` of a ``kind`` job (paths relative to ``base``) as
    its command does; returns what it is, in a few words, or raises the command's InputError.
    ``basis``: a squeal run's --basis."""
    if kind == "wheel":
        from ..fe.mesh import check_mesh_size
        from ..wheel.job import plausibility, refuse_unusual
        from .jobs.wheel import parse_job

        job = parse_job(data, base)
        check_mesh_size(job.section, job.mesh)
        if not allow_unusual:
            refuse_unusual(job)
        for note in plausibility(job):
            log.warning(note)
        return f"a wheel job to {job.solve.f_max_hz:g} Hz, n <= {job.solve.n_max}"
    if kind == "wheelset":
        from ..fe.mesh import check_mesh_size
        from ..wheelset.design import build_wheelset_section
        from .jobs.wheelset import parse_wheelset_job

        ws = parse_wheelset_job(data, base)
        check_mesh_size(build_wheelset_section(ws.design), ws.mesh)
        return f"a wheelset job to {ws.f_max_hz:g} Hz, n <= {ws.n_max}"
    if kind == "rail":
        from ..fe.mesh import check_mesh_size
        from ..rail.section import build_rail_section
        from .jobs.rail import parse_rail_job

        rail = parse_rail_job(data, base)
        check_mesh_size(build_rail_section(rail.spec), rail.mesh)
        return "a rail job"
    if kind == "contact":
        from .jobs.contact import parse_contact_job

        parse_contact_job(data, base).check()
        return "a contact-geometry job"
    if kind == "squeal":
        from ..basis.files import load_basis
        from ..rom.squeal.preflight import check_scenario_files
        from .jobs.squeal import parse_squeal_job

        scenario = parse_squeal_job(data, base).check()
        check_scenario_files(scenario, load_basis(basis) if basis is not None else None)
        return f"a squeal job with {len(scenario.contacts)} contact(s)"
    from .study.config import parse_study

    study = parse_study(data, base)
    return f"a study ({study.kind}) of {len(study.states)} state(s)"


def run(args: argparse.Namespace) -> int:
    from .jobs.tables import read_toml

    if args.basis is not None and args.kind != "squeal":
        raise InputError(f"--basis: only a squeal job takes a basis, not a {args.kind} job.")
    what = check_job(
        args.kind, read_toml(args.job), args.job.parent, args.allow_unusual, args.basis
    )
    stderr_console().print(f"{args.job}: valid, {what}", soft_wrap=True, highlight=False)
    return 0
