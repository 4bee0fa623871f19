"""Deprecated alias of :mod:`femodal.rom.contact.point` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .contact.point import *  # noqa: F403
from .contact.point import __all__  # noqa: F401

moved(__name__, "femodal.rom.contact.point")
