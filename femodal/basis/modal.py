"""The wheel modal basis: a value object, its HDF5 file and JSON summary.

Components of every 3-vector per mode are in cylindrical order (r, theta, z) = (radial,
circumferential, axial), as the shapes are.

Its file, basis.h5, and the modes.json summary: :mod:`femodal.basis.files`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Literal, Sequence

import numpy as np

from ..deprecation import moved_names
from ..errors import InputError
from ..modes.classify import LOW_CONFIDENCE

__all__ = ["ModalBasis", "JournalReduction", "MODE_FIELDS", "json_value"]

__getattr__ = moved_names(
    __name__,
    ("save_basis", "load_basis", "write_modes_json", "SCHEMA_VERSION"),
    "femodal.basis.files",
)


MODE_FIELDS = (
    "f_hz",
    "n",
    "m",
    "family",
    "label",
    "multiplicity",
    "modal_mass_kg",
    "damping_ratio",
    "energy_share",
    "contact_share",
    "shapes",
)


@dataclass(frozen=True, kw_only=True)
class JournalReduction:
    """The journals of a wheelset as a flexible body's interface: its Craig-Bampton ingredients
    (:mod:`femodal.wheelset.journals`).

    Attributes
    ----------
    master_names : tuple of str
        The interfaces, in order (``journal_right``, ``journal_left``).
    master_points_m : ndarray
        Master points (0, 0, z), shape (n_masters, 3), m.
    boundary_stiffness, boundary_mass : ndarray
        K_bb (N/m, N/rad, N m/rad) and M_bb (kg, kg m, kg m^2), shape (6 n_masters, 6 n_masters),
        coordinates (X, Y, Z, RX, RY, RZ) of each master in turn.
    f_hz : ndarray
        Fixed-interface frequencies, one per 3D mode member, shape (n_modes,), Hz, ascending.
    n : ndarray
        Harmonic of each modal coordinate, shape (n_modes,).
    member : tuple of str
        ``S`` or ``A`` of each modal coordinate.
    coupling : ndarray
        M_qb, shape (n_modes, 6 n_masters), kg^1/2 (m).
    entry_shapes : ndarray
        The fixed-interface modes' section amplitudes (U_r, U_theta, U_z), one per eigenpair
        (both members of an n >= 1 pair share it), shape (n_entries, n_nodes, 3), kg^-1/2.
    entry : ndarray
        The entry of each modal coordinate, shape (n_modes,).
    constraint_shapes : ndarray
        The constraint mode of each master DOF, (U_r, U_theta, U_z) at the nodes, shape
        (6 n_masters, n_nodes, 3), m per m or per rad (the member of each:
        :func:`femodal.wheelset.journals.master_patterns`).
    seat : str
        How each seat meets its master: ``rigid`` (RBE2) or ``distributing`` (RBE3)
        (:data:`femodal.wheelset.journals.SEATS`).
    """

    master_names: tuple[str, ...]
    master_points_m: np.ndarray
    boundary_stiffness: np.ndarray
    boundary_mass: np.ndarray
    f_hz: np.ndarray
    n: np.ndarray
    member: tuple[str, ...]
    coupling: np.ndarray
    entry_shapes: np.ndarray
    entry: np.ndarray
    constraint_shapes: np.ndarray
    seat: str = "rigid"

    @property
    def n_boundary(self) -> int:
        """Number of master coordinates (six per master)."""
        return 6 * len(self.master_names)


@dataclass(frozen=True, kw_only=True)
class ModalBasis:
    """Modes of an axisymmetric wheel, one entry per cross-section eigenpair.

    Attributes
    ----------
    f_hz
        Natural frequencies, shape (n_modes,), Hz, sorted ascending.
    n, m, multiplicity
        Nodal diameters, nodal circles (-1 where not axial) and multiplicity, shape (n_modes,).
    family, label
        Family and label of each mode (tuples of str).
    modal_mass_kg
        3D modal mass of each member, shape (n_modes,), kg.
    damping_ratio
        Viscous modal damping ratio of each mode, shape (n_modes,).
    energy_share
        Kinetic energy share (radial, circumferential, axial), shape (n_modes, 3).
    contact_share
        Contact-point share of squared displacement (axial, radial, circumferential), shape
        (n_modes, 3).
    shapes
        S-family amplitudes (U_r, U_theta, U_z) at the nodes, shape (n_modes, n_nodes, 3), kg^-1/2.
    label_confidence, label_reason
        Margin (0..1) of the rule that gave each label and the rule's name
        (:mod:`femodal.modes.classify`); None and () when not recorded.
    region_names
        Names of the section's regions (empty when not recorded).
    region_kinetic_share, region_strain_share
        Kinetic and strain energy share of each region, shape (n_modes, n_regions); None when
        not recorded.
    element_properties
        (E, nu, rho) of each triangle, shape (n_elements, 3), Pa, -, kg/m^3; None when not recorded.
    interface_nodes
        Nodes on the hub bore (the interface of a flexible body); None when not recorded.
    journals
        The journals' Craig-Bampton ingredients of a wheelset basis (:class:`JournalReduction`);
        None otherwise.
    node_set_names, node_sets
        Names of the section's boundary parts and which nodes lie on each, shape (n_sets,
        n_nodes), bool: the node sets of the exported flexible bodies; () and None when not
        recorded.
    evidence_names, label_evidence
        Names and values (shape (n_modes, n_evidence)) of the evidence the labels were decided
        from (:data:`femodal.modes.classify.EVIDENCE`); () and None when not recorded.
    nodes
        Node coordinates (r, z), shape (n_nodes, 2), m.
    triangles
        Quadratic triangles, shape (n_elements, 6), node indices.
    contact_point
        Nominal contact point (r, z), shape (2,), m.
    contact_node
        Index of the contact point's node.
    contact_psi
        Six-DOF amplitude vector at the contact point in cylindrical order
        (u_r, u_theta, u_z, beta_r, beta_theta, beta_z), shape (n_modes, 6).
    residual_flexibility
        Static flexibility of the harmonics 0..n_max not captured by the modes, in the
        same order, shape (6, 6), m/N; None for free bodies.
    boundary, f_max_hz, n_max, rotation_method
        How the basis was computed.
    """

    f_hz: np.ndarray
    n: np.ndarray
    m: np.ndarray
    family: tuple[str, ...]
    label: tuple[str, ...]
    multiplicity: np.ndarray
    modal_mass_kg: np.ndarray
    damping_ratio: np.ndarray
    energy_share: np.ndarray
    contact_share: np.ndarray
    shapes: np.ndarray
    nodes: np.ndarray
    triangles: np.ndarray
    contact_point: np.ndarray
    contact_node: int
    contact_psi: np.ndarray
    residual_flexibility: np.ndarray | None
    boundary: str
    f_max_hz: float
    n_max: int
    rotation_method: Literal["fit", "curl"] = "fit"
    label_confidence: np.ndarray | None = None
    label_reason: tuple[str, ...] = ()
    region_names: tuple[str, ...] = ()
    region_kinetic_share: np.ndarray | None = None
    region_strain_share: np.ndarray | None = None
    evidence_names: tuple[str, ...] = ()
    label_evidence: np.ndarray | None = None
    element_properties: np.ndarray | None = None
    interface_nodes: np.ndarray | None = None
    node_set_names: tuple[str, ...] = ()
    node_sets: np.ndarray | None = None
    journals: JournalReduction | None = None

    def __post_init__(self):
        k = len(self.f_hz)
        for name in ("n", "m", "multiplicity", "modal_mass_kg", "damping_ratio", "family", "label"):
            if len(getattr(self, name)) != k:
                raise InputError(
                    f"ModalBasis.{name} has {len(getattr(self, name))} entries for {k} modes."
                )
        if self.shapes.shape != (k, len(self.nodes), 3):
            raise InputError(
                f"ModalBasis.shapes has shape {self.shapes.shape}, expected "
                f"{(k, len(self.nodes), 3)}."
            )
        if self.contact_psi.shape != (k, 6):
            raise InputError(
                f"ModalBasis.contact_psi has shape {self.contact_psi.shape}, expected {(k, 6)}."
            )
        if self.label_confidence is not None and (
            len(self.label_confidence) != k or len(self.label_reason) != k
        ):
            raise InputError(f"ModalBasis.label_confidence and label_reason need {k} entries each.")
        for name, columns in (
            ("region_kinetic_share", self.region_names),
            ("region_strain_share", self.region_names),
            ("label_evidence", self.evidence_names),
        ):
            value = getattr(self, name)
            if value is not None and np.shape(value) != (k, len(columns)):
                raise InputError(
                    f"ModalBasis.{name} has shape {np.shape(value)}, expected {(k, len(columns))}."
                )

    @property
    def n_modes(self) -> int:
        """Number of cross-section eigenpairs (a pair counts once)."""
        return len(self.f_hz)

    @property
    def nominal_radius_m(self) -> float:
        """Radius of the contact point, m."""
        return float(self.contact_point[0])

    def node_set(self, name: str) -> np.ndarray:
        """Indices of the section nodes on boundary part ``name`` (``node_set_names``)."""
        if name not in self.node_set_names:
            raise InputError(
                f"node set '{name}' is not in the basis; it has {list(self.node_set_names)}."
            )
        return np.flatnonzero(self.node_sets[self.node_set_names.index(name)])

    def index(self, label: str) -> int:
        """Position of the mode called ``label``."""
        try:
            return self.label.index(label)
        except ValueError:
            raise InputError(f"no mode labelled '{label}'; labels: {list(self.label)}.") from None

    def take(self, order: Sequence[int] | np.ndarray) -> ModalBasis:
        """The basis with its modes in ``order`` (indices into this basis; a subset is allowed)."""
        order = np.asarray(order, dtype=np.int64)
        per_mode = {}
        for name in (
            *MODE_FIELDS,
            "contact_psi",
            "label_confidence",
            "label_reason",
            "region_kinetic_share",
            "region_strain_share",
            "label_evidence",
        ):
            value = getattr(self, name)
            if value is not None and len(value):
                per_mode[name] = (
                    tuple(value[i] for i in order)
                    if isinstance(value, tuple)
                    else np.asarray(value)[order]
                )
        return replace(self, **per_mode)

    def to_dict(self) -> dict:
        """All fields as a dict of plain values and arrays."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def mode_table(self) -> list[dict]:
        """One dict per mode: the summary written to ``modes.json``."""
        rows = []
        for i in range(self.n_modes):
            rows.append(
                {
                    "index": i,
                    "label": self.label[i],
                    "n": int(self.n[i]),
                    "m": int(self.m[i]),
                    "family": self.family[i],
                    "f_hz": float(self.f_hz[i]),
                    "multiplicity": int(self.multiplicity[i]),
                    "modal_mass_kg": float(self.modal_mass_kg[i]),
                    "damping_ratio": float(self.damping_ratio[i]),
                    "contact_share": {
                        "radial": float(self.contact_share[i, 0]),
                        "circumferential": float(self.contact_share[i, 1]),
                        "axial": float(self.contact_share[i, 2]),
                    },
                }
            )
            if self.label_confidence is not None:
                rows[-1].update(
                    confidence=float(self.label_confidence[i]),
                    reason=self.label_reason[i],
                    low_confidence=bool(self.label_confidence[i] < LOW_CONFIDENCE),
                )
            if self.region_kinetic_share is not None and self.region_strain_share is not None:
                rows[-1]["region_energy"] = {
                    name: {
                        "kinetic": float(self.region_kinetic_share[i, j]),
                        "strain": float(self.region_strain_share[i, j]),
                    }
                    for j, name in enumerate(self.region_names)
                }
            if self.label_evidence is not None:
                rows[-1]["evidence"] = {
                    name: json_value(name, self.label_evidence[i, j])
                    for j, name in enumerate(self.evidence_names)
                }
        return rows


def json_value(name: str, value: float) -> float | int | None:
    """A JSON-safe evidence value: counts as int, NaN (not measured) as null.

    Parameters
    ----------
    name : str
        The evidence column's name (:data:`~femodal.modes.classify.EVIDENCE`).
    value : float
        Its value (a count or a dimensionless share).

    Returns
    -------
    float, int or None
        The value for modes.json.
    """
    if not np.isfinite(value):
        return None
    return int(value) if name.endswith("_counted") else float(value)
