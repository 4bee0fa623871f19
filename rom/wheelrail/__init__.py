"""Wheel-rail contact geometry from profile pairs: profiles in the contact frame, placement on
track, rigid contact search with the axle's roll, equivalent conicity, curvatures and Hertz."""

from .conicity import equivalent_conicity, harmonic_conicity, regression_conicity
from .job import ContactGeometryJob, ContactGeometryResult, example_contact_job, placed_pair
from .profiles import (
    ContactProfile,
    curvature,
    incline,
    rail_contact_profile,
    rail_head_from_outline,
    wheel_contact_profile,
    wheel_profile_from_tread,
)
from .search import ContactPointGeometry, PlacedPair, TrackSetup, WheelsetContact, contact_at, place
from .setup import FLANGE_BACK_M, GAUGE_M, INCLINATIONS, TAPE_OFFSET_M, WHEEL_LOAD_N, check_setup
from .sweep import ContactTable, contact_table, flange_onset

__all__ = [
    "equivalent_conicity",
    "harmonic_conicity",
    "regression_conicity",
    "ContactProfile",
    "curvature",
    "incline",
    "rail_contact_profile",
    "rail_head_from_outline",
    "wheel_contact_profile",
    "wheel_profile_from_tread",
    "ContactPointGeometry",
    "PlacedPair",
    "TrackSetup",
    "WheelsetContact",
    "contact_at",
    "place",
    "ContactTable",
    "contact_table",
    "flange_onset",
    "FLANGE_BACK_M",
    "GAUGE_M",
    "INCLINATIONS",
    "TAPE_OFFSET_M",
    "WHEEL_LOAD_N",
    "check_setup",
    "ContactGeometryJob",
    "ContactGeometryResult",
    "example_contact_job",
    "placed_pair",
]
