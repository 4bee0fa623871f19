"""Deprecated alias of :mod:`femodal.rom.contact.fastsim` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .contact.fastsim import *  # noqa: F403
from .contact.fastsim import __all__  # noqa: F401

moved(__name__, "femodal.rom.contact.fastsim")
