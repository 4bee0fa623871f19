"""The resilient pad under the rail foot: its stiffness per unit length, the checks, and the
modulus of the elastic layer that gives that stiffness on the meshed foot (SI units;
docs/theory/rail-waveguide.md#formulation).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as sla
from skfem import Basis, ElementTriP2, MeshTri1

from ..errors import InputError, require_number
from ..fe.mesh import SectionMesh
from ..materials import Material

__all__ = [
    "PadSpec",
    "pad_stiffness_per_length",
    "check_pad",
    "lateral_pad_stiffness_per_length",
    "calibrate_pad",
]


@dataclass(frozen=True, kw_only=True)
class PadSpec:
    """A resilient pad as an elastic layer under the foot.

    Attributes
    ----------
    stiffness_n_per_m2
        Vertical stiffness per unit length of rail, N/m per m. Alternatively give
        ``stiffness_per_pad_n_per_m`` and ``spacing_m``.
    thickness_m
        Layer thickness, m.
    loss_factor
        Hysteretic loss factor eta of the pad modulus E (1 + i eta).
    nu
        Poisson's ratio of the pad material (ignored when a lateral stiffness is given).
    rho
        Density in kg/m^3 (0: massless).
    lateral_stiffness_n_per_m2, lateral_stiffness_per_pad_n_per_m
        Optional lateral (shear) stiffness per length, or per pad with ``spacing_m``: the layer's
        Poisson's ratio is then chosen so that the FE layer has both stiffnesses (an isotropic
        layer needs lateral < about half the vertical).
    """

    stiffness_n_per_m2: float | None = None
    stiffness_per_pad_n_per_m: float | None = None
    spacing_m: float | None = None
    thickness_m: float = 0.01
    loss_factor: float = 0.25
    nu: float = 0.45
    rho: float = 0.0
    lateral_stiffness_n_per_m2: float | None = None
    lateral_stiffness_per_pad_n_per_m: float | None = None

    @property
    def stiffness_per_length(self) -> float:
        """Vertical stiffness per unit length, N/m^2."""
        return pad_stiffness_per_length(self)


def pad_stiffness_per_length(pad: PadSpec) -> float:
    """Support stiffness per unit length (N/m^2) from either form of :class:`PadSpec`.

    Parameters
    ----------
    pad : PadSpec
        The pad: a stiffness per length (N/m^2), or a stiffness per pad (N/m) and a spacing (m).

    Returns
    -------
    float
        k', N/m^2.
    """
    if pad.stiffness_n_per_m2 is not None:
        if pad.stiffness_per_pad_n_per_m is not None:
            raise InputError(
                "pad: give stiffness_n_per_m2 or stiffness_per_pad_n_per_m with spacing_m, not "
                "both."
            )
        value = pad.stiffness_n_per_m2
    elif pad.stiffness_per_pad_n_per_m is not None and pad.spacing_m:
        value = pad.stiffness_per_pad_n_per_m / pad.spacing_m
    else:
        raise InputError(
            "pad: give stiffness_n_per_m2 (N/m per m of rail) or stiffness_per_pad_n_per_m and "
            "spacing_m."
        )
    if not value > 0:
        raise InputError(f"pad stiffness {value!r} N/m^2 must be positive.")
    return float(value)


def check_pad(pad: PadSpec, where: str = "pad") -> PadSpec:
    """``pad`` if its values are plausible, else an InputError naming ``[where] field`` and the
    fix.

    Parameters
    ----------
    pad : PadSpec
        The pad (N/m^2 or N/m, m).
    where : str
        The job table, for the message.

    Returns
    -------
    PadSpec
        ``pad`` itself (SI units unchanged).
    """
    for key, value in dataclasses.asdict(pad).items():
        if value is not None:
            require_number(value, f"[{where}] {key}")
    if not 0 <= pad.loss_factor < 2:
        raise InputError(
            f"[{where}] loss_factor = {pad.loss_factor!r} must be >= 0 (a hysteretic loss factor, "
            f"about 0.25)."
        )
    if not 0 < pad.thickness_m < 0.1:
        raise InputError(
            f"[{where}] thickness_m = {pad.thickness_m!r} must be a positive thickness in metres "
            f"(about 0.01)."
        )
    if pad.spacing_m is not None and not 0.1 <= pad.spacing_m <= 2.0:
        raise InputError(
            f"[{where}] spacing_m = {pad.spacing_m!r} must be a sleeper spacing in metres (about "
            f"0.6)."
        )
    if not pad.rho >= 0:
        raise InputError(
            f"[{where}] rho = {pad.rho!r} must be a density >= 0 in kg/m^3 (0: massless)."
        )
    if not -1 < pad.nu < 0.5:
        raise InputError(f"[{where}] nu = {pad.nu!r} must satisfy -1 < nu < 0.5.")
    pad_stiffness_per_length(pad)
    return pad


def lateral_pad_stiffness_per_length(pad: PadSpec) -> float | None:
    """The optional lateral stiffness per length (N/m^2) of :class:`PadSpec`, or None.

    Parameters
    ----------
    pad : PadSpec
        The pad (N/m^2 or N/m, m).

    Returns
    -------
    float or None
        The lateral k', N/m^2; None where the pad gives none.
    """
    if pad.lateral_stiffness_n_per_m2 is not None:
        return float(pad.lateral_stiffness_n_per_m2)
    if pad.lateral_stiffness_per_pad_n_per_m is not None:
        if not pad.spacing_m:
            raise InputError("pad.lateral_stiffness_per_pad_n_per_m needs pad.spacing_m (m).")
        return pad.lateral_stiffness_per_pad_n_per_m / pad.spacing_m
    return None


def calibrate_pad(section_mesh: SectionMesh, pad: PadSpec, trial: Material) -> Material:
    """The pad material whose layer has the vertical (and, if given, lateral) stiffness per length
    of ``pad`` (N/m^2).

    A unit displacement of the layer's top (base fixed, plane strain along the rail as for
    kappa = 0) gives the reaction per unit length; the modulus is linear in it
    (docs/theory/rail-waveguide.md#formulation: calibrate E_p so that k' = k_pad / d). The
    lateral-to-vertical ratio depends on
    Poisson's ratio only, which is then found first (root of the FE ratio in nu).

    Parameters
    ----------
    section_mesh : SectionMesh
        The meshed rail and pad, m.
    pad : PadSpec
        The stiffness to match (N/m^2).
    trial : Material
        The pad's trial material (Pa, kg/m^3); its density is kept.

    Returns
    -------
    Material
        The calibrated pad material (E in Pa, nu, rho in kg/m^3).
    """
    from scipy.optimize import brentq

    lateral = lateral_pad_stiffness_per_length(pad)
    vertical = pad.stiffness_per_length
    if lateral is not None:
        target = lateral / vertical
        ratio = lambda nu: (
            _layer_reaction(section_mesh, dataclasses.replace(trial, nu=nu), 1)
            / _layer_reaction(section_mesh, dataclasses.replace(trial, nu=nu), 2)
        )
        lo, hi = 0.0, 0.499
        if not ratio(hi) < target < ratio(lo):
            raise InputError(
                f"pad: lateral/vertical stiffness {target:.3f} is outside what an isotropic layer "
                f"of this "
                f"shape gives ({ratio(hi):.3f} .. {ratio(lo):.3f}); lower the lateral "
                f"stiffness."
            )
        trial = dataclasses.replace(
            trial, nu=brentq(lambda nu: ratio(nu) - target, lo, hi, xtol=1e-12)
        )
    return dataclasses.replace(
        trial, E=trial.E * vertical / _layer_reaction(section_mesh, trial, 2)
    )


def _layer_reaction(section_mesh: SectionMesh, material: Material, component: int) -> float:
    """Reaction per unit length (N/m^2) of the pad layer to a unit top displacement in
    ``component`` (1: lateral y, 2: vertical z), base fixed."""
    from skfem import ElementVector

    from ..fe.forms import waveguide_stiffness_forms
    from ..materials import lame_parameters

    mesh = section_mesh.mesh
    elements = section_mesh.regions["pad"]
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementVector(ElementTriP2(), 3), intorder=4)
    K = waveguide_stiffness_forms(*lame_parameters(material))[0].assemble(basis)
    z = basis.doflocs[1]
    uz = np.asarray(basis.split_indices()[component])
    top, bottom = z.max(), z.min()
    on_top = np.nonzero(np.isclose(z, top, atol=1e-9))[0]
    on_base = np.nonzero(np.isclose(z, bottom, atol=1e-9))[0]
    u = np.zeros(basis.N)
    u[np.intersect1d(on_top, uz)] = 1.0
    prescribed = np.union1d(on_top, on_base)
    free = np.setdiff1d(np.arange(basis.N), prescribed)
    u[free] = sla.spsolve(K[free][:, free].tocsc(), -K[free][:, prescribed] @ u[prescribed])
    return float((K @ u)[np.intersect1d(on_top, uz)].sum())
