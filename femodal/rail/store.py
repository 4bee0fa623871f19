"""rail.h5 and the rail CSV files: written atomically, read back with a schema check.

rail.h5 (attributes ``kind = "femodal rail"``, ``schema_version``; arrays in SI units)::

    f_hz (n_f,)                        frequencies, Hz
    kappa_rad_per_m (n_f, n_waves)     positive-going wavenumbers (NaN where fewer)
    decay_db_per_m (n_f, n_waves)      20 log10(e) |Im kappa|
    cut_on_hz, cut_on_labels           kappa = 0 section modes and their wave types
    points_m (n_points, 2)             response points (y, z) on the crown
    mobility_m_per_s_n (n_points, n_f, 3, 3)          rail axes x, y, z
    mobility_contact_m_per_s_n (n_points, n_f, 3, 3)  rotated by contact_angle_deg about x
    transfer_m_per_s_n (n_f, 3 n_points, 3 n_points)  mobility matrix between all points in one
                                       cross-section, point-major (x, y, z of point 0, ...);
                                       optional
                                       (files written before it have none; [rail] model = "safe"
                                       needs it)
    branches/NNN  label; f_hz, kappa_rad_per_m        tracked dispersion branches
    section       attributes: section properties (and pad_modulus_pa)

Files written before the ``kind`` attribute (schema 1) are read when they hold the arrays above.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import FileFormatError
from ..files import atomic_write, hdf5_strings, open_hdf5, schema_version
from .branches import Branch
from .solve import RailResult
from .waves import decay_rate_db_per_m

__all__ = ["RailData", "save_rail_result", "load_rail_result", "RAIL_SCHEMA_VERSION", "RAIL_FILES"]

RAIL_SCHEMA_VERSION = 2
RAIL_KIND = "femodal rail"
RAIL_FILES = ("rail.h5", "dispersion.csv", "cut_ons.csv", "mobility.csv")
_ARRAYS = (
    "f_hz",
    "kappa_rad_per_m",
    "cut_on_hz",
    "points_m",
    "mobility_m_per_s_n",
    "mobility_contact_m_per_s_n",
)


@dataclass(frozen=True, kw_only=True)
class RailData:
    """What rail.h5 holds (shapes as in the module docstring).

    Attributes
    ----------
    f_hz : numpy.ndarray
        Frequencies, Hz.
    kappa : numpy.ndarray
        Wavenumbers (n_f, n_waves), rad/m.
    cut_on_hz : numpy.ndarray
        Cut-on frequencies, Hz.
    cut_on_labels : tuple of str
        Their wave types.
    points_m : numpy.ndarray
        Response points (P, 2), m.
    mobility : numpy.ndarray
        Point mobilities in rail axes, m/(s N).
    mobility_contact : numpy.ndarray
        Point mobilities in the contact frame, m/(s N).
    contact_angle_deg : float
        The contact angle, degrees.
    branches : tuple of Branch
        The dispersion branches.
    schema_version : int
        The file's schema version.
    transfer : numpy.ndarray or None
        Transfer mobilities between the points (n_f, 3 P, 3 P), m/(s N).
    """

    f_hz: np.ndarray
    kappa: np.ndarray
    cut_on_hz: np.ndarray
    cut_on_labels: tuple[str, ...]
    points_m: np.ndarray
    mobility: np.ndarray
    mobility_contact: np.ndarray
    contact_angle_deg: float
    branches: tuple[Branch, ...]
    schema_version: int
    transfer: np.ndarray | None = None


def _csv(path: Path, rows: list[str]) -> None:
    path.write_text("\n".join(rows) + "\n")


def _write_h5(result: RailResult, tmp) -> None:
    import h5py  # lazy: h5py loads only when this runs (start-up time)

    with h5py.File(tmp, "w") as h:
        h.attrs.update(
            {
                "kind": RAIL_KIND,
                "schema_version": RAIL_SCHEMA_VERSION,
                "axes": "x along the rail, y lateral, z up; waves exp(i(w t - kappa x))",
                "contact_angle_deg": result.contact_angle_deg,
                "reduced_basis_size": result.basis_size,
                "max_wave_residual": result.max_wave_residual,
                "enriched_hz": np.asarray(result.enriched_hz, dtype=float),
            }
        )
        h["f_hz"] = result.f_hz
        h["kappa_rad_per_m"] = result.kappa
        h["decay_db_per_m"] = decay_rate_db_per_m(result.kappa)
        h["cut_on_hz"] = result.cut_on_hz
        h["cut_on_labels"] = np.asarray(result.cut_on_labels, dtype=h5py.string_dtype())
        h["points_m"] = result.points_m
        h["mobility_m_per_s_n"] = result.mobility
        h["mobility_contact_m_per_s_n"] = result.mobility_contact
        if result.transfer is not None:
            h["transfer_m_per_s_n"] = result.transfer
        for i, b in enumerate(result.branches):
            g = h.create_group(f"branches/{i:03d}")
            g.attrs["label"] = b.label
            g["f_hz"], g["kappa_rad_per_m"] = b.f_hz, b.kappa
        if result.model is None:  # a result assembled from elsewhere (e.g. measured mobilities)
            return
        props = dataclasses.asdict(result.model.properties)
        h.create_group("section").attrs.update({k: np.asarray(v) for k, v in props.items()})
        if result.model.pad_modulus_pa is not None:
            h["section"].attrs["pad_modulus_pa"] = result.model.pad_modulus_pa


def _dispersion_rows(result: RailResult) -> list[str]:
    rows = ["branch,label,f_hz,kappa_re_rad_per_m,kappa_im_rad_per_m,decay_db_per_m"]
    for i, b in enumerate(result.branches):
        rows += [
            f"{i},{b.label},{fr:.6g},{k.real:.6g},{k.imag:.6g},{d:.6g}"
            for fr, k, d in zip(b.f_hz, b.kappa, b.decay_db_per_m)
        ]
    return rows


def _mobility_rows(result: RailResult) -> list[str]:
    names = ["x", "y", "z"]
    header = ["point", "y_m", "z_m", "f_hz"] + [
        f"Y_{a}{b}_{part}" for a in names for b in names for part in ("re", "im")
    ]
    rows = [",".join(header)]
    for p, (y, z) in enumerate(result.points_m):
        for i, fr in enumerate(result.f_hz):
            values = [f"{v:.6e}" for c in result.mobility[p, i].ravel() for v in (c.real, c.imag)]
            rows.append(",".join([str(p), f"{y:.6g}", f"{z:.6g}", f"{fr:.6g}"] + values))
    return rows


def save_rail_result(result: RailResult, out_dir: str | Path) -> tuple[Path, ...]:
    """Write ``rail.h5``, ``dispersion.csv``, ``cut_ons.csv`` and ``mobility.csv`` into ``out_dir``.

    Parameters
    ----------
    result : RailResult
        The solved rail (Hz, rad/m, m/(s N)).
    out_dir : str or Path
        The folder; each file is written atomically.

    Returns
    -------
    tuple of Path
        The files written.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cut_ons = ["f_hz,label"] + [
        f"{f:.6g},{l}" for f, l in zip(result.cut_on_hz, result.cut_on_labels)
    ]
    writers = dict(
        zip(
            RAIL_FILES,
            (
                lambda tmp: _write_h5(result, tmp),
                lambda tmp: _csv(Path(tmp), _dispersion_rows(result)),
                lambda tmp: _csv(Path(tmp), cut_ons),
                lambda tmp: _csv(Path(tmp), _mobility_rows(result)),
            ),
        )
    )
    for name, writer in writers.items():
        atomic_write(out / name, writer)
    return tuple(out / n for n in writers)


def load_rail_result(path: str | Path) -> RailData:
    """Read a rail.h5 written by :func:`save_rail_result`; a file of another kind or version is a
    :class:`~femodal.errors.FileFormatError` naming what it is.

    Parameters
    ----------
    path : str or Path
        The rail.h5 file.

    Returns
    -------
    RailData
        Its contents (SI).
    """
    with open_hdf5(path, "rail file") as h:
        kind = h.attrs.get("kind", RAIL_KIND if "mobility_m_per_s_n" in h else "")
        kind = kind.decode() if isinstance(kind, bytes) else str(kind)
        if kind != RAIL_KIND:
            what = "a wheel basis (basis.h5)" if "modes" in h else "not a femodal rail file"
            raise FileFormatError(
                f"rail file '{path}': {what}; give the rail.h5 written by femodal rail."
            )
        version = schema_version(h, path, "rail file", RAIL_SCHEMA_VERSION, "femodal rail")
        missing = [k for k in _ARRAYS if k not in h]
        if missing:
            raise FileFormatError(
                f"rail file '{path}': missing {missing}; write it again with femodal rail."
            )
        branches = tuple(
            Branch(label=str(g.attrs["label"]), f_hz=g["f_hz"][()], kappa=g["kappa_rad_per_m"][()])
            for _, g in sorted(h.get("branches", {}).items())
        )
        return RailData(
            f_hz=h["f_hz"][()],
            kappa=h["kappa_rad_per_m"][()],
            cut_on_hz=h["cut_on_hz"][()],
            cut_on_labels=hdf5_strings(h["cut_on_labels"][()]),
            points_m=h["points_m"][()],
            mobility=h["mobility_m_per_s_n"][()],
            mobility_contact=h["mobility_contact_m_per_s_n"][()],
            contact_angle_deg=float(h.attrs.get("contact_angle_deg", np.nan)),
            branches=branches,
            schema_version=version,
            transfer=h["transfer_m_per_s_n"][()] if "transfer_m_per_s_n" in h else None,
        )
