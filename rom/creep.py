"""Deprecated alias of :mod:`femodal.rom.contact.creep` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .contact.creep import *  # noqa: F403
from .contact.creep import __all__  # noqa: F401

moved(__name__, "femodal.rom.contact.creep")
