"""Isotropic linear-elastic materials (SI units: Pa, kg/m^3)."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import InputError

__all__ = ["Material", "STEEL", "RUBBER", "validate_material", "lame_parameters"]


@dataclass(frozen=True, kw_only=True)
class Material:
    """Isotropic material.

    Parameters
    ----------
    name
        Label used in configs and files.
    E
        Young's modulus in Pa.
    nu
        Poisson's ratio, -1 < nu < 0.5.
    rho
        Density in kg/m^3.
    """

    name: str
    E: float
    nu: float
    rho: float


STEEL = Material(name="steel", E=2.1e11, nu=0.3, rho=7850.0)
"""Wheel steel, the values of docs/theory/data.md#wheels-and-tracks."""

RUBBER = Material(name="rubber", E=36e6, nu=0.475, rho=1200.0)
"""Equivalent rubber ring of a resilient tram wheel (Castellini et al.,
docs/theory/data.md#wheels-and-tracks)."""


def validate_material(
    material: Material, where: str = "material", massless_allowed: bool = False
) -> Material:
    """Check a material's values and units; return it unchanged or raise :class:`InputError`.

    ``massless_allowed`` admits rho = 0 (a massless resilient pad of a rail model).

    Parameters
    ----------
    material : Material
        The material (Pa, kg/m^3).
    where : str
        The job table, for the message.
    massless_allowed : bool
        Admit rho = 0.

    Returns
    -------
    Material
        ``material`` itself (Pa, kg/m^3).
    """
    m = material
    if not (m.E > 0):
        raise InputError(f"{where} '{m.name}': E = {m.E!r} Pa must be positive.")
    if m.E < 1e5:
        raise InputError(
            f"{where} '{m.name}': E = {m.E:g} looks like MPa or GPa; give Young's modulus in Pa "
            f"(steel is 2.1e11 Pa, rubber about 1e6-1e8 Pa)."
        )
    if not (-1.0 < m.nu < 0.5):
        raise InputError(
            f"{where} '{m.name}': Poisson's ratio nu = {m.nu!r} must satisfy -1 < nu < 0.5 "
            f"(nu >= 0.5 is incompressible, which this displacement formulation cannot represent; "
            f"use e.g. 0.49 for rubber)."
        )
    if massless_allowed and m.rho == 0.0:
        return m
    if not (100.0 <= m.rho <= 30000.0):
        raise InputError(
            f"{where} '{m.name}': density rho = {m.rho!r} is outside 100..30000 kg/m^3; "
            f"give it in kg/m^3 (steel 7850, rubber about 1200)."
        )
    return m


def lame_parameters(material: Material) -> tuple[float, float]:
    """Lamé's first parameter lambda and shear modulus G, both in Pa.

    Parameters
    ----------
    material : Material
        The material (E in Pa, nu).

    Returns
    -------
    tuple of 2 float
        lambda and G, Pa.
    """
    E, nu = material.E, material.nu
    return E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
