"""The ``[sound]`` table of a squeal job: microphones, bands, the axle and the air."""

from __future__ import annotations

from typing import Any, Mapping

from ...errors import InputError
from ...sound import AIR, RIGID_AXLE, AxleBaffle, Medium, Microphone, SoundSpec
from .tables import build_from_table, check_keys, table_array, typed_value

__all__ = ["parse_sound_table"]

KEYS = (
    "f_min_hz",
    "f_max_hz",
    "harmonics",
    "axle",
    "axle_inboard_m",
    "axle_outboard_m",
    "wheel_lateral_m",
    "density_kg_m3",
    "speed_m_s",
    "microphones",
)


def parse_sound_table(table: Mapping[str, Any]) -> SoundSpec:
    """A checked :class:`~femodal.sound.SoundSpec` from the ``[sound]`` table.

    Parameters
    ----------
    table : mapping
        The table's keys (the schema is in ``femodal squeal --help``).

    Returns
    -------
    SoundSpec
        The spec; an InputError naming the key otherwise.
    """
    check_keys(table, KEYS, "sound")
    default = SoundSpec()
    axle = table.get("axle", "rigid")
    if axle not in ("rigid", "none"):
        raise InputError(f'[sound] axle = {axle!r}: give "rigid" or "none".')
    baffle = AxleBaffle(
        present=axle == "rigid",
        inboard_m=typed_value(
            table.get("axle_inboard_m", RIGID_AXLE.inboard_m),
            RIGID_AXLE.inboard_m,
            "[sound] axle_inboard_m",
        ),
        outboard_m=typed_value(
            table.get("axle_outboard_m", RIGID_AXLE.outboard_m),
            RIGID_AXLE.outboard_m,
            "[sound] axle_outboard_m",
        ),
    )
    medium = Medium(
        **{
            key: typed_value(table.get(key, getattr(AIR, key)), getattr(AIR, key), f"[sound] {key}")
            for key in ("density_kg_m3", "speed_m_s")
        }
    )
    microphones = (
        tuple(
            build_from_table(Microphone, t, where)
            for where, t in table_array(
                table.get("microphones", []), "sound.microphones", "microphone"
            )
        )
        or default.microphones
    )
    values = {
        key: typed_value(table[key], getattr(default, key), f"[sound] {key}")
        for key in ("f_min_hz", "f_max_hz", "harmonics", "wheel_lateral_m")
        if key in table
    }
    return SoundSpec(microphones=microphones, axle=baffle, medium=medium, **values).check()
