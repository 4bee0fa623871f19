"""The wheel basis's files: basis.h5 (HDF5, every array's unit in its ``unit`` attribute) and
the modes.json summary.

HDF5 schema (``schema_version`` 2)::

    /  attrs: kind = "femodal basis", schema_version, boundary, f_max_hz, n_max,
              rotation_method, nominal_radius_m, normalisation
    /modes/f_hz             (n_modes,)         Hz
    /modes/n                (n_modes,)         nodal diameters
    /modes/m                (n_modes,)         nodal circles (-1: not an axial mode)
    /modes/family           (n_modes,) str     axial | radial | circumferential | layer |
                                               centre | rigid
    /modes/label            (n_modes,) str     "(2,0)", "(3,r)", "(0,c)", ...
    /modes/multiplicity     (n_modes,)         1 for n = 0, 2 for n >= 1
    /modes/modal_mass_kg    (n_modes,)         3D modal mass of each member (1: normalised)
    /modes/damping_ratio    (n_modes,)         viscous modal damping ratio zeta
    /modes/energy_share     (n_modes, 3)       kinetic energy share (radial, circ., axial)
    /modes/contact_share    (n_modes, 3)       contact-point share (radial, circ., axial)
    /modes/label_confidence (n_modes,)         margin of the labelling rule, 0..1  (optional)
    /modes/label_reason     (n_modes,) str     energy | contact | torsion | layer | centre |
                                               ladder | repeat | rigid  (optional)
    /modes/region_kinetic_share (n_modes, n_regions)  kinetic energy share of each region
    /modes/region_strain_share  (n_modes, n_regions)  strain energy share of each region
                                               (optional, attrs region_names)
    /modes/label_evidence   (n_modes, n_evid.) what the labels were decided from (optional,
                                               attrs evidence_names: nodal_circles_counted,
                                               rim_rigid_share, rim_radial, rim_circumferential,
                                               rim_axial, rim_rotation, ...)
    /modes/shapes           (n_modes, n_nodes, 3)  S-family amplitudes (U_r, U_theta, U_z),
                                               kg^-1/2
    /mesh/nodes             (n_nodes, 2)       (r, z) in m
    /mesh/triangles         (n_elements, 6)    node indices (scikit-fem P2 order: 3 vertices,
                                               3 edges)
    /mesh/element_properties (n_elements, 3)   (E Pa, nu, rho kg/m^3) of each triangle (optional)
    /mesh/interface_nodes   (n_bore,)          nodes on the hub bore  (optional)
    /mesh/node_sets         (n_sets, n_nodes) bool  nodes on each boundary part of the section
                                               (hub_bore, tread, flange, faces; optional,
                                               attrs names)
    /contact/point          (2,)               (r, z) in m
    /contact/node           ()                 node index of the contact point
    /contact/psi            (n_modes, 6)       (u_r, u_theta, u_z, beta_r, beta_theta, beta_z)
                                               amplitudes, kg^-1/2 and kg^-1/2 m^-1
    /contact/residual_flexibility (6, 6)       m/N in the same order (absent for free bodies)
    /journals/...                               a wheelset's journal interface (optional, attrs
                                               master_names, seat; femodal.wheelset.journals):
                                               master_points_m (n_masters, 3) m,
                                               boundary_stiffness and
                                               boundary_mass (6 n_masters square), f_hz, n,
                                               member (S/A), coupling (n_modes, 6 n_masters)
                                               and entry of the fixed-interface modes,
                                               entry_shapes (n_entries, n_nodes, 3) kg^-1/2,
                                               constraint_shapes (6 n_masters, n_nodes, 3)

Files without the confidence or region datasets (written before they existed) load with empty
region fields. Version 1 files (contact_share ordered (axial, radial, circumferential)) are read
and reordered.

Normalisation: shapes satisfy U^T M_n U = 1 with M_n integrated over theta with weight
2 pi (n = 0) or pi (n >= 1), i.e. each 3D mode has a modal mass of 1 kg
(docs/theory/harmonic-fe.md#formulation).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import FileFormatError
from ..files import atomic_write, hdf5_strings, open_hdf5, schema_version
from .file_checks import check_basis_datasets
from .modal import MODE_FIELDS, JournalReduction, ModalBasis

__all__ = ["save_basis", "load_basis", "write_modes_json", "SCHEMA_VERSION"]

SCHEMA_VERSION = 2


BASIS_KIND = "femodal basis"


NORMALISATION = "3D modal mass 1 kg per member (weights 2pi for n=0, pi for n>=1)"


_UNITS = {
    "f_hz": "Hz",
    "modal_mass_kg": "kg",
    "shapes": "kg^-1/2",
    "nodes": "m",
    "point": "m",
    "psi": "kg^-1/2 (translations), kg^-1/2 m^-1 (rotations)",
    "residual_flexibility": "m/N",
}


def save_basis(basis: ModalBasis, path: str | Path) -> None:
    """Write ``basis`` to an HDF5 file (schema in this module's docstring), atomically.

    Parameters
    ----------
    basis : ModalBasis
        The basis (SI units; each array's unit is written as its ``unit`` attribute).
    path : str or Path
        The basis.h5 to write.
    """
    import h5py

    def write(tmp):
        with h5py.File(tmp, "w") as h:
            _write_modes(h, basis)
            _write_optional(h, h["modes"], basis)

    atomic_write(Path(path), write)


def _write_modes(h, basis: ModalBasis) -> None:
    """The file's attributes, every mode field, the mesh and the contact point."""
    import h5py

    h.attrs.update(
        {
            "kind": BASIS_KIND,
            "schema_version": SCHEMA_VERSION,
            "boundary": basis.boundary,
            "f_max_hz": basis.f_max_hz,
            "n_max": basis.n_max,
            "rotation_method": basis.rotation_method,
            "nominal_radius_m": basis.nominal_radius_m,
            "normalisation": NORMALISATION,
        }
    )
    g = h.create_group("modes")
    for name in MODE_FIELDS:
        value = getattr(basis, name)
        data = (
            np.asarray(value, dtype=h5py.string_dtype())
            if name in ("family", "label")
            else np.asarray(value)
        )
        ds = g.create_dataset(name, data=data)
        if name in _UNITS:
            ds.attrs["unit"] = _UNITS[name]
    h.create_dataset("mesh/nodes", data=basis.nodes).attrs["unit"] = "m"
    h.create_dataset("mesh/triangles", data=basis.triangles)
    h.create_dataset("contact/point", data=basis.contact_point).attrs["unit"] = "m"
    h.create_dataset("contact/node", data=basis.contact_node)
    h.create_dataset("contact/psi", data=basis.contact_psi).attrs["unit"] = _UNITS["psi"]


def _write_optional(h, g, basis: ModalBasis) -> None:
    """What a basis may lack: the labels' confidence and evidence, energies by region, element
    properties, node sets, journals and the residual flexibility."""
    import h5py

    if basis.label_confidence is not None:
        g.create_dataset("label_confidence", data=basis.label_confidence)
        g.create_dataset(
            "label_reason", data=np.asarray(basis.label_reason, dtype=h5py.string_dtype())
        )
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
    if basis.journals is not None:
        _write_journals(h.create_group("journals"), basis.journals)
    if basis.residual_flexibility is not None:
        h.create_dataset("contact/residual_flexibility", data=basis.residual_flexibility).attrs[
            "unit"
        ] = "m/N"


_JOURNAL_ARRAYS = (
    "master_points_m",
    "boundary_stiffness",
    "boundary_mass",
    "f_hz",
    "n",
    "coupling",
    "entry_shapes",
    "entry",
    "constraint_shapes",
)
_JOURNAL_UNITS = {
    "entry_shapes": "kg^-1/2",
    "master_points_m": "m",
    "boundary_stiffness": "N/m, N/rad, N m/rad",
    "boundary_mass": "kg, kg m, kg m^2",
    "f_hz": "Hz",
    "coupling": "kg^1/2, kg^1/2 m",
}


def _write_journals(g, journals: JournalReduction) -> None:
    import h5py

    g.attrs["master_names"] = np.asarray(journals.master_names, dtype=h5py.string_dtype())
    g.attrs["seat"] = journals.seat
    for name in _JOURNAL_ARRAYS:
        ds = g.create_dataset(name, data=getattr(journals, name))
        if name in _JOURNAL_UNITS:
            ds.attrs["unit"] = _JOURNAL_UNITS[name]
    g.create_dataset("member", data=np.asarray(journals.member, dtype=h5py.string_dtype()))


def _read_journals(g) -> JournalReduction:
    return JournalReduction(
        master_names=hdf5_strings(g.attrs["master_names"]),
        member=hdf5_strings(g["member"][()]),
        **{name: g[name][()] for name in _JOURNAL_ARRAYS if name != "coupling"},
        coupling=g["coupling"][()].reshape(len(g["f_hz"]), -1),
        seat=str(g.attrs.get("seat", "rigid")),  # files before the attribute: rigid seats
    )


def _read_optional(h, modes: dict) -> None:
    """Into ``modes``: what a basis file may lack (labels' confidence and evidence, energies by
    region, element properties, node sets, journals)."""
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
    if "journals" in h:
        modes["journals"] = _read_journals(h["journals"])


def load_basis(path: str | Path) -> ModalBasis:
    """Read a basis written by :func:`save_basis`.

    Parameters
    ----------
    path : str or Path
        The basis.h5 file.

    Returns
    -------
    ModalBasis
        Frequencies in Hz, mass-normalised shapes in kg^-1/2, lengths in m; a
        :class:`~femodal.errors.FileFormatError` for a file of another kind or schema.
    """
    try:
        return _read_basis(path)
    except KeyError as exc:
        raise FileFormatError(
            f"basis file '{path}': a dataset is missing ({exc}); the file is damaged or truncated: "
            "write it again with femodal wheel."
        ) from None


def _read_basis(path: str | Path) -> ModalBasis:
    with open_hdf5(path, "basis file") as h:
        if "modes" not in h:
            what = (
                "a rail result (rail.h5)"
                if "mobility_m_per_s_n" in h
                else "not a femodal basis file"
            )
            raise FileFormatError(
                f"basis file '{path}': {what}; give the basis.h5 written by femodal wheel."
            )
        version = schema_version(h, path, "basis file", SCHEMA_VERSION, "femodal wheel")
        modes = {}
        for name in MODE_FIELDS:
            data = h["modes"][name][()]
            modes[name] = hdf5_strings(data) if name in ("family", "label") else data
        if version == 1:  # (axial, radial, circumferential) -> (radial, circumferential, axial)
            modes["contact_share"] = modes["contact_share"][:, [1, 2, 0]]
        residual = (
            h["contact/residual_flexibility"][()] if "contact/residual_flexibility" in h else None
        )
        _read_optional(h, modes)
        nodes = h["mesh/nodes"][()]
        for name, data in (("f_hz", modes["f_hz"]), ("shapes", modes["shapes"]), ("nodes", nodes)):
            if not np.all(np.isfinite(data)):
                raise FileFormatError(
                    f"basis file '{path}': {name} holds NaN or inf values; the file is damaged: "
                    "write it again with femodal wheel."
                )
        triangles, node = h["mesh/triangles"][()], int(h["contact/node"][()])
        check_basis_datasets(path, modes, nodes, triangles, node, h["contact/psi"][()])
        return ModalBasis(
            **modes,
            nodes=nodes,
            triangles=triangles,
            contact_point=h["contact/point"][()],
            contact_node=node,
            contact_psi=h["contact/psi"][()],
            residual_flexibility=residual,
            boundary=str(h.attrs["boundary"]),
            f_max_hz=float(h.attrs["f_max_hz"]),
            n_max=int(h.attrs["n_max"]),
            rotation_method=str(h.attrs["rotation_method"]),
        )


def write_modes_json(basis: ModalBasis, path: str | Path) -> None:
    """Write the mode table (a list of objects) as JSON, atomically.

    Parameters
    ----------
    basis : ModalBasis
        The basis.
    path : str or Path
        The modes.json to write: per mode its label, n, m, family, f_hz (Hz), multiplicity,
        damping ratio (dimensionless), shares and label confidence.
    """
    text = json.dumps(basis.mode_table(), indent=1)
    atomic_write(Path(path), lambda tmp: Path(tmp).write_text(text))
