"""Deprecated alias of :mod:`femodal.rom.exchange.exudyn` (warns; removed in femodal 0.3)."""

from ._moved import moved
from .exchange.exudyn import *  # noqa: F403
from .exchange.exudyn import __all__  # noqa: F401

moved(__name__, "femodal.rom.exchange.exudyn")
