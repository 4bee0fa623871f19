"""Deprecated alias of :mod:`femodal.rom.contact.inputs` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .contact.inputs import *  # noqa: F403
from .contact.inputs import __all__  # noqa: F401

moved(__name__, "femodal.rom.contact.inputs")
