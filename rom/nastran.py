"""Deprecated alias of :mod:`femodal.rom.exchange.nastran` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .exchange.nastran import *  # noqa: F403
from .exchange.nastran import __all__  # noqa: F401

moved(__name__, "femodal.rom.exchange.nastran")
