"""The wheel modal basis: a value object, its HDF5 file and JSON summary.

Components of every 3-vector per mode are in cylindrical order (r, theta, z) = (radial,
circumferential, axial), as the shapes are.

HDF5 schema (``schema_version`` 2; every array's unit in its ``unit`` attribute)::

    /                      attrs: kind = "femodal basis", schema_version, boundary, f_max_hz, n_max, rotation_method,
                                  nominal_radius_m, normalisation
    /modes/f_hz            (n_modes,)            Hz
    /modes/n               (n_modes,)            nodal diameters
    /modes/m               (n_modes,)            nodal circles (-1: not an axial mode)
    /modes/family          (n_modes,) str        axial | radial | circumferential | layer | centre | rigid
    /modes/label           (n_modes,) str        "(2,0)", "(3,r)", "(0,c)", ...
    /modes/multiplicity    (n_modes,)            1 for n = 0, 2 for n >= 1
    /modes/modal_mass_kg   (n_modes,)            3D modal mass of each member (1: mass-normalised)
    /modes/damping_ratio   (n_modes,)            viscous modal damping ratio zeta
    /modes/energy_share    (n_modes, 3)          kinetic energy share (radial, circumferential, axial)
    /modes/contact_share   (n_modes, 3)          contact-point share (radial, circumferential, axial)
    /modes/label_confidence (n_modes,)           margin of the labelling rule, 0..1  (optional)
    /modes/label_reason    (n_modes,) str        energy | contact | torsion | layer | centre | ladder | repeat | rigid
                                                 (optional)
    /modes/region_kinetic_share (n_modes, n_regions) kinetic energy share of each region  (optional,
    /modes/region_strain_share  (n_modes, n_regions) strain energy share of each region    attrs region_names)
    /modes/label_evidence  (n_modes, n_evidence)  what the labels were decided from  (optional, attrs
                                                 evidence_names: nodal_circles_counted, rim_rigid_share,
                                                 rim_radial, rim_circumferential, rim_axial, rim_rotation)
    /modes/shapes          (n_modes, n_nodes, 3) S-family amplitudes (U_r, U_theta, U_z), kg^-1/2
    /mesh/nodes            (n_nodes, 2)          (r, z) in m
    /mesh/triangles        (n_elements, 6)       node indices (scikit-fem P2 order: 3 vertices, 3 edges)
    /mesh/element_properties (n_elements, 3)     (E Pa, nu, rho kg/m^3) of each triangle  (optional)
    /mesh/interface_nodes  (n_bore,)             nodes on the hub bore  (optional)
    /mesh/node_sets        (n_sets, n_nodes) bool   nodes on each boundary part of the section (hub_bore,
                                                 tread, flange, faces; optional, attrs names)
    /contact/point         (2,)                  (r, z) in m
    /contact/node          ()                    node index of the contact point
    /contact/psi           (n_modes, 6)          (u_r, u_theta, u_z, beta_r, beta_theta, beta_z) amplitudes,
                                                 kg^-1/2 and kg^-1/2 m^-1
    /contact/residual_flexibility (6, 6)         m/N in the same order (absent for free bodies)

Files without the confidence or region datasets (written before they existed) load with empty region fields.
Version 1 files (contact_share ordered (axial, radial, circumferential)) are read and reordered.

Normalisation: shapes satisfy U^T M_n U = 1 with M_n integrated over theta with weight
2 pi (n = 0) or pi (n >= 1), i.e. each 3D mode has a modal mass of 1 kg
(docs/theory/harmonic-fe.md#formulation).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from .classify import LOW_CONFIDENCE
from .errors import FileFormatError, InputError
from .files import atomic_write, hdf5_strings, open_hdf5, schema_version

__all__ = ["ModalBasis", "save_basis", "load_basis", "write_modes_json", "SCHEMA_VERSION"]

SCHEMA_VERSION = 2
BASIS_KIND = "femodal basis"
NORMALISATION = "3D modal mass 1 kg per member (weights 2pi for n=0, pi for n>=1)"

_MODE_FIELDS = ("f_hz", "n", "m", "family", "label", "multiplicity", "modal_mass_kg", "damping_ratio",
                "energy_share", "contact_share", "shapes")
_UNITS = {"f_hz": "Hz", "modal_mass_kg": "kg", "shapes": "kg^-1/2", "nodes": "m", "point": "m",
          "psi": "kg^-1/2 (translations), kg^-1/2 m^-1 (rotations)", "residual_flexibility": "m/N"}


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
        Contact-point share of squared displacement (axial, radial, circumferential), shape (n_modes, 3).
    shapes
        S-family amplitudes (U_r, U_theta, U_z) at the nodes, shape (n_modes, n_nodes, 3), kg^-1/2.
    label_confidence, label_reason
        Margin (0..1) of the rule that gave each label and the rule's name
        (:mod:`femodal.classify`); None and () when not recorded.
    region_names
        Names of the section's regions (empty when not recorded).
    region_kinetic_share, region_strain_share
        Kinetic and strain energy share of each region, shape (n_modes, n_regions); None when
        not recorded.
    element_properties
        (E, nu, rho) of each triangle, shape (n_elements, 3), Pa, -, kg/m^3; None when not recorded.
    interface_nodes
        Nodes on the hub bore (the interface of a flexible body); None when not recorded.
    node_set_names, node_sets
        Names of the section's boundary parts and which nodes lie on each, shape (n_sets,
        n_nodes), bool: the node sets of the exported flexible bodies; () and None when not recorded.
    evidence_names, label_evidence
        Names and values (shape (n_modes, n_evidence)) of the evidence the labels were decided
        from (:data:`femodal.classify.EVIDENCE`); () and None when not recorded.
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
    rotation_method: str = "fit"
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

    def __post_init__(self):
        k = len(self.f_hz)
        for name in ("n", "m", "multiplicity", "modal_mass_kg", "damping_ratio", "family", "label"):
            if len(getattr(self, name)) != k:
                raise InputError(f"ModalBasis.{name} has {len(getattr(self, name))} entries for {k} modes.")
        if self.shapes.shape != (k, len(self.nodes), 3):
            raise InputError(f"ModalBasis.shapes has shape {self.shapes.shape}, expected {(k, len(self.nodes), 3)}.")
        if self.contact_psi.shape != (k, 6):
            raise InputError(f"ModalBasis.contact_psi has shape {self.contact_psi.shape}, expected {(k, 6)}.")
        if self.label_confidence is not None and (len(self.label_confidence) != k or len(self.label_reason) != k):
            raise InputError(f"ModalBasis.label_confidence and label_reason need {k} entries each.")
        for name, columns in (("region_kinetic_share", self.region_names), ("region_strain_share", self.region_names),
                              ("label_evidence", self.evidence_names)):
            value = getattr(self, name)
            if value is not None and np.shape(value) != (k, len(columns)):
                raise InputError(f"ModalBasis.{name} has shape {np.shape(value)}, expected {(k, len(columns))}.")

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
            raise InputError(f"node set '{name}' is not in the basis; it has {list(self.node_set_names)}.")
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
        for name in (*_MODE_FIELDS, "contact_psi", "label_confidence", "label_reason", "region_kinetic_share",
                     "region_strain_share", "label_evidence"):
            value = getattr(self, name)
            if value is not None and len(value):
                per_mode[name] = tuple(value[i] for i in order) if isinstance(value, tuple) else np.asarray(value)[order]
        return replace(self, **per_mode)

    def to_dict(self) -> dict:
        """All fields as a dict of plain values and arrays."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def mode_table(self) -> list[dict]:
        """One dict per mode: the summary written to ``modes.json``."""
        rows = []
        for i in range(self.n_modes):
            rows.append({
                "index": i, "label": self.label[i], "n": int(self.n[i]), "m": int(self.m[i]),
                "family": self.family[i], "f_hz": float(self.f_hz[i]), "multiplicity": int(self.multiplicity[i]),
                "modal_mass_kg": float(self.modal_mass_kg[i]), "damping_ratio": float(self.damping_ratio[i]),
                "contact_share": {"radial": float(self.contact_share[i, 0]),
                                  "circumferential": float(self.contact_share[i, 1]), "axial": float(self.contact_share[i, 2])},
            })
            if self.label_confidence is not None:
                rows[-1].update(confidence=float(self.label_confidence[i]), reason=self.label_reason[i],
                                low_confidence=bool(self.label_confidence[i] < LOW_CONFIDENCE))
            if self.region_kinetic_share is not None and self.region_strain_share is not None:
                rows[-1]["region_energy"] = {
                    name: {"kinetic": float(self.region_kinetic_share[i, j]), "strain": float(self.region_strain_share[i, j])}
                    for j, name in enumerate(self.region_names)}
            if self.label_evidence is not None:
                rows[-1]["evidence"] = {name: _plain(name, self.label_evidence[i, j]) for j, name in enumerate(self.evidence_names)}
        return rows


def _plain(name: str, value: float) -> float | int | None:
    """A JSON-safe evidence value: counts as int, NaN (not measured) as null."""
    if not np.isfinite(value):
        return None
    return int(value) if name.endswith("_counted") else float(value)


def save_basis(basis: ModalBasis, path: str | Path) -> None:
    """Write ``basis`` to an HDF5 file (schema in this module's docstring), atomically."""
    import h5py

    def write(tmp):
        with h5py.File(tmp, "w") as h:
            h.attrs.update({"kind": BASIS_KIND, "schema_version": SCHEMA_VERSION, "boundary": basis.boundary, "f_max_hz": basis.f_max_hz,
                            "n_max": basis.n_max, "rotation_method": basis.rotation_method,
                            "nominal_radius_m": basis.nominal_radius_m, "normalisation": NORMALISATION})
            g = h.create_group("modes")
            for name in _MODE_FIELDS:
                value = getattr(basis, name)
                data = np.asarray(value, dtype=h5py.string_dtype()) if name in ("family", "label") else np.asarray(value)
                ds = g.create_dataset(name, data=data)
                if name in _UNITS:
                    ds.attrs["unit"] = _UNITS[name]
            h.create_dataset("mesh/nodes", data=basis.nodes).attrs["unit"] = "m"
            h.create_dataset("mesh/triangles", data=basis.triangles)
            h.create_dataset("contact/point", data=basis.contact_point).attrs["unit"] = "m"
            h.create_dataset("contact/node", data=basis.contact_node)
            h.create_dataset("contact/psi", data=basis.contact_psi).attrs["unit"] = _UNITS["psi"]
            if basis.label_confidence is not None:
                g.create_dataset("label_confidence", data=basis.label_confidence)
                g.create_dataset("label_reason", data=np.asarray(basis.label_reason, dtype=h5py.string_dtype()))
            if basis.region_kinetic_share is not None and basis.region_strain_share is not None:
                g.attrs["region_names"] = np.asarray(basis.region_names, dtype=h5py.string_dtype())
                g.create_dataset("region_kinetic_share", data=basis.region_kinetic_share)
                g.create_dataset("region_strain_share", data=basis.region_strain_share)
            for name in ("element_properties", "interface_nodes"):
                if getattr(basis, name) is not None:
                    h.create_dataset(f"mesh/{name}", data=getattr(basis, name))
            if basis.node_sets is not None:
                ds = h.create_dataset("mesh/node_sets", data=basis.node_sets)
                ds.attrs["names"] = np.asarray(basis.node_set_names, dtype=h5py.string_dtype())
            if basis.label_evidence is not None:
                ds = g.create_dataset("label_evidence", data=basis.label_evidence)
                ds.attrs["evidence_names"] = np.asarray(basis.evidence_names, dtype=h5py.string_dtype())
            if basis.residual_flexibility is not None:
                h.create_dataset("contact/residual_flexibility", data=basis.residual_flexibility).attrs["unit"] = "m/N"

    atomic_write(Path(path), write)


def load_basis(path: str | Path) -> ModalBasis:
    """Read a basis written by :func:`save_basis`."""

    with open_hdf5(path, "basis file") as h:
        if "modes" not in h:
            what = "a rail result (rail.h5)" if "mobility_m_per_s_n" in h else "not a femodal basis file"
            raise FileFormatError(f"basis file '{path}': {what}; give the basis.h5 written by femodal wheel.")
        version = schema_version(h, path, "basis file", SCHEMA_VERSION, "femodal wheel")
        modes = {}
        for name in _MODE_FIELDS:
            data = h["modes"][name][()]
            modes[name] = hdf5_strings(data) if name in ("family", "label") else data
        if version == 1:  # (axial, radial, circumferential) -> (radial, circumferential, axial)
            modes["contact_share"] = modes["contact_share"][:, [1, 2, 0]]
        residual = h["contact/residual_flexibility"][()] if "contact/residual_flexibility" in h else None
        if "label_confidence" in h["modes"]:
            modes["label_confidence"] = h["modes/label_confidence"][()]
            modes["label_reason"] = hdf5_strings(h["modes/label_reason"][()])
        if "region_kinetic_share" in h["modes"]:
            modes["region_names"] = hdf5_strings(h["modes"].attrs["region_names"])
            modes["region_kinetic_share"] = h["modes/region_kinetic_share"][()]
            modes["region_strain_share"] = h["modes/region_strain_share"][()]
        if "label_evidence" in h["modes"]:
            ds = h["modes/label_evidence"]
            modes["evidence_names"] = hdf5_strings(ds.attrs["evidence_names"])
            modes["label_evidence"] = ds[()]
        for name in ("element_properties", "interface_nodes"):
            if f"mesh/{name}" in h:
                modes[name] = h[f"mesh/{name}"][()]
        if "mesh/node_sets" in h:
            modes["node_sets"] = h["mesh/node_sets"][()]
            modes["node_set_names"] = hdf5_strings(h["mesh/node_sets"].attrs["names"])
        return ModalBasis(
            **modes, nodes=h["mesh/nodes"][()], triangles=h["mesh/triangles"][()],
            contact_point=h["contact/point"][()], contact_node=int(h["contact/node"][()]),
            contact_psi=h["contact/psi"][()], residual_flexibility=residual,
            boundary=str(h.attrs["boundary"]), f_max_hz=float(h.attrs["f_max_hz"]), n_max=int(h.attrs["n_max"]),
            rotation_method=str(h.attrs["rotation_method"]),
        )


def write_modes_json(basis: ModalBasis, path: str | Path) -> None:
    """Write the mode table (a list of objects) as JSON, atomically."""
    text = json.dumps(basis.mode_table(), indent=1)
    atomic_write(Path(path), lambda tmp: Path(tmp).write_text(text))
