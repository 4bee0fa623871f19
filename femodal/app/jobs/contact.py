"""The ``femodal contact`` job file: TOML tables to a checked
:class:`~femodal.rom.wheelrail.ContactGeometryJob` (SI units; schema in ``femodal contact
--help``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

from ...errors import InputError, require_number
from ...rail.section import SHIPPED_RAILS
from ...rom.wheelrail.job import ContactGeometryJob
from ...rom.wheelrail.setup import (
    FLANGE_BACK_M,
    GAUGE_DEPTH_M,
    GAUGE_M,
    INCLINATIONS,
    TAPE_OFFSET_M,
    TrackSetup,
    check_setup,
)
from ...wheel.design import SHIPPED_PROFILES
from .tables import check_keys, load_job_file, shipped_or_path

__all__ = ["parse_contact_job", "load_contact_job"]

KEYS = {
    "wheels": [
        "profile",
        "right_profile",
        "left_profile",
        "profile_reference_y_m",
        "right_profile_reference_y_m",
        "left_profile_reference_y_m",
        "nominal_radius_m",
        "right_radius_m",
        "left_radius_m",
        "flange_back_m",
        "tape_offset_m",
    ],
    "track": [
        "rail",
        "right_rail",
        "left_rail",
        "rail_canted",
        "inclination",
        "gauge_m",
        "gauge_depth_m",
    ],
    "sweep": ["y_min_m", "y_max_m", "n", "roll", "yaw_rad", "conicity_amplitudes_m"],
    "contact": ["two_point_gap_m", "normal_load_n"],
}


def _number(table: Mapping, key: str, default: float, where: str) -> float:
    return require_number(table.get(key, default), f"[{where}] {key}")


def _setup(w: Mapping, t: Mapping, c: Mapping) -> TrackSetup:
    inclination = str(t.get("inclination", "1:40"))
    if inclination not in INCLINATIONS:
        raise InputError(
            f"[track] inclination = {inclination!r} must be one of {', '.join(INCLINATIONS)}."
        )
    radius = _number(w, "nominal_radius_m", TrackSetup().radius_right_m, "wheels")
    setup = TrackSetup(
        gauge_m=_number(t, "gauge_m", GAUGE_M, "track"),
        gauge_depth_m=_number(t, "gauge_depth_m", GAUGE_DEPTH_M, "track"),
        inclination_rad=INCLINATIONS[inclination],
        flange_back_m=_number(w, "flange_back_m", FLANGE_BACK_M, "wheels"),
        tape_offset_m=_number(w, "tape_offset_m", TAPE_OFFSET_M, "wheels"),
        radius_right_m=_number(w, "right_radius_m", radius, "wheels"),
        radius_left_m=_number(w, "left_radius_m", radius, "wheels"),
        two_point_gap_m=_number(c, "two_point_gap_m", 1e-5, "contact"),
    )
    side_radius = {
        side: f"{side}_radius_m" if f"{side}_radius_m" in w else "nominal_radius_m"
        for side in ("right", "left")
    }
    return check_setup(
        setup,
        names={
            "radius_right_m": f"[wheels] {side_radius['right']}",
            "radius_left_m": f"[wheels] {side_radius['left']}",
            "flange_back_m": "[wheels] flange_back_m",
            "tape_offset_m": "[wheels] tape_offset_m",
            "two_point_gap_m": "[contact] two_point_gap_m",
        },
    )


def _amplitudes(s: Mapping) -> tuple[float, ...] | None:
    if "conicity_amplitudes_m" not in s:
        return None
    value = s["conicity_amplitudes_m"]
    if not isinstance(value, list) or not value:
        raise InputError(
            f"[sweep] conicity_amplitudes_m = {value!r} must be a list of amplitudes in metres."
        )
    return tuple(_number({"a": a}, "a", 0.0, "sweep conicity_amplitudes_m") for a in value)


def parse_contact_job(data: Mapping[str, Any], base: Path = Path(".")) -> ContactGeometryJob:
    """A checked contact-geometry job from a parsed TOML mapping.

    Parameters
    ----------
    data : mapping
        The TOML tables ``[wheels]``, ``[track]``, ``[sweep]``, ``[contact]``.
    base : Path
        Folder that relative profile paths are resolved against.

    Returns
    -------
    ContactGeometryJob
        The job; an :class:`~femodal.errors.InputError` naming the field otherwise.
    """
    check_keys(data, list(KEYS), "top level")
    w, t, s, c = (dict(data.get(k, {})) for k in KEYS)
    for name, table in zip(KEYS, (w, t, s, c)):
        check_keys(table, KEYS[name], name)
    both = w.get("profile", "S1002")
    profiles = {
        side: shipped_or_path(
            w.get(f"{side}_profile", both), SHIPPED_PROFILES, base, f"[wheels] {side}_profile"
        )
        for side in ("right", "left")
    }
    ref = _number(w, "profile_reference_y_m", 0.0, "wheels")
    refs = {
        side: _number(w, f"{side}_profile_reference_y_m", ref, "wheels")
        for side in ("right", "left")
    }
    rail = t.get("rail", "60E1")
    rails = {
        side: shipped_or_path(
            t.get(f"{side}_rail", rail), SHIPPED_RAILS, base, f"[track] {side}_rail"
        )
        for side in ("right", "left")
    }
    job = ContactGeometryJob(
        wheel_profiles=profiles,
        wheel_references_m=refs,
        rails=rails,
        rail_canted=t.get("rail_canted", "auto"),
        setup=_setup(w, t, c),
        y_min_m=_number(s, "y_min_m", -0.01, "sweep"),
        y_max_m=_number(s, "y_max_m", 0.01, "sweep"),
        n=s.get("n", 401),
        roll=s.get("roll", True),
        yaw_rad=_number(s, "yaw_rad", 0.0, "sweep"),
        normal_load_n=_number(c, "normal_load_n", 0.0, "contact"),
        conicity_amplitudes_m=_amplitudes(s),
    )
    return job.check()


def load_contact_job(path: str | Path) -> ContactGeometryJob:
    """Read and parse a contact job TOML file (paths relative to the file)."""
    return load_job_file(parse_contact_job, path)
