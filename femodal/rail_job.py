"""The rail job: config (TOML, SI units) -> waveguide model -> dispersion, cut-ons, mobilities -> files.

Config schema (unknown keys are errors)::

    [rail]      outline ("60E1" or a CSV path of (y, z) in m), loss_factor,
                response_y_m (lateral positions on the crown, m), load_half_width_m (force patch, m),
                [rail.material] E, nu, rho
    [pad]       stiffness_n_per_m2 | (stiffness_per_pad_n_per_m, spacing_m), thickness_m,
                loss_factor, nu, rho (omit the table for a free rail)
    [mesh]      size_m, tread_size_m (on the crown), tread_band_m
    [solve]     f_min_hz, f_max_hz, n_frequencies, n_waves, max_decay_db_per_m, contact_angle_deg
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
from scipy.spatial import cKDTree

from .config import _material, build_from_table, check_keys, read_toml
from .errors import InputError
from .files import atomic_write
from .mesh import MeshSpec, SectionMesh, mesh_section
from .rail import (
    PadSpec, RailSpec, RAIL_STEEL, SHIPPED_RAILS, SectionProperties, build_rail_section, calibrate_pad, crown_points,
    patch_loads, section_properties,
)
from .rail_waves import contact_rotation, label_shapes, physical_receptance
from .waveguide import (
    Branch, WaveSet, WaveguideOperators, all_waves, assemble_waveguide, axial_patterns, decay_rate_db_per_m, enrich_waveguide,
    nearest_waves, reduce_waveguide, section_cut_ons, track_branches, wave_residuals,
)

__all__ = ["RailSolve", "RailJob", "RailModel", "RailResult", "parse_rail_job", "load_rail_job", "build_rail_model",
           "solve_rail", "write_rail_results", "example_rail_job", "EXAMPLE_RAIL_CONFIG", "sample_frequencies",
           "WAVE_RESIDUAL_TOLERANCE"]

EXAMPLE_RAIL_CONFIG = Path(__file__).resolve().parent.parent / "examples" / "rail_60e1_pads.toml"
"""The example's TOML twin in a source checkout (not installed; :func:`example_rail_job` is the built-in job)."""


@dataclass(frozen=True, kw_only=True)
class RailSolve:
    """Frequency range (Hz), number of frequencies and waves, tracking threshold (dB/m), contact angle (deg)."""

    f_min_hz: float = 10.0
    f_max_hz: float = 6000.0
    n_frequencies: int = 400
    n_waves: int = 12
    max_decay_db_per_m: float = 30.0
    contact_angle_deg: float = 0.0


@dataclass(frozen=True, kw_only=True)
class RailJob:
    spec: RailSpec = RailSpec()
    mesh: MeshSpec = MeshSpec(size_m=0.02, tread_size_m=0.005, tread_band_m=0.02)
    solve: RailSolve = RailSolve()


@dataclass(frozen=True, kw_only=True)
class RailModel:
    """A meshed rail with its (calibrated) materials and waveguide operators."""

    spec: RailSpec
    section_mesh: SectionMesh
    operators: WaveguideOperators
    properties: SectionProperties
    pad_modulus_pa: float | None
    points_m: np.ndarray
    point_nodes: np.ndarray
    rail_nodes: np.ndarray
    outline: np.ndarray


@dataclass(frozen=True, kw_only=True)
class RailResult:
    """Dispersion, tracked branches, cut-ons and point mobilities of a rail.

    Attributes
    ----------
    f_hz
        Frequencies, shape (n_f,), Hz.
    kappa
        Positive-going wavenumbers per frequency, shape (n_f, n_waves), rad/m (NaN where fewer).
    branches
        Waves tracked across frequency with their labels.
    cut_on_hz, cut_on_labels
        Cut-on frequencies (kappa = 0 section modes) and their wave types.
    points_m
        Response points (y, z), shape (n_points, 2), m.
    mobility
        Point mobility in rail axes (x along the rail, y lateral, z up), shape (n_points, n_f, 3, 3),
        m/(s N); cross terms included.
    mobility_contact
        The same rotated by the contact angle about x (passive rotation of the (y, z) block).
    basis_size
        Columns of the reduced basis the frequencies were solved on.
    enriched_hz
        Frequencies (Hz) whose full-model waves were added to the basis because a reduced wave
        failed the check against the full model (usually none).
    max_wave_residual
        Largest backward error in the full model of a tracked wave (after any enrichment).
    """

    f_hz: np.ndarray
    kappa: np.ndarray
    branches: list[Branch]
    cut_on_hz: np.ndarray
    cut_on_labels: list[str]
    points_m: np.ndarray
    mobility: np.ndarray
    mobility_contact: np.ndarray
    model: RailModel = field(repr=False)
    basis_size: int = 0
    enriched_hz: tuple[float, ...] = ()
    max_wave_residual: float = 0.0


def parse_rail_job(data, base: Path = Path(".")) -> RailJob:
    """A :class:`RailJob` from a parsed TOML mapping."""
    check_keys(data, ["rail", "pad", "mesh", "solve"], "top level")
    table = dict(data.get("rail", {}))
    material = _material(table.pop("material"), "rail_steel", "rail.material") if "material" in table else RAIL_STEEL
    if "outline" in table and table["outline"] not in SHIPPED_RAILS:
        table["outline"] = str((base / table["outline"]).resolve())
    if "response_y_m" in table:
        table["response_y_m"] = tuple(float(v) for v in table["response_y_m"])
    pad = build_from_table(PadSpec, data["pad"], "pad") if "pad" in data else None
    spec = dataclasses.replace(build_from_table(RailSpec, table, "rail", skip=("material", "pad")), material=material, pad=pad)
    mesh = build_from_table(MeshSpec, {"size_m": 0.02, "tread_size_m": 0.005, "tread_band_m": 0.02, **data.get("mesh", {})}, "mesh")
    return RailJob(spec=spec, mesh=mesh, solve=build_from_table(RailSolve, data.get("solve", {}), "solve"))


def example_rail_job() -> RailJob:
    """The built-in example: 60E1 on 100 MN/m pads every 0.6 m, contact angle 3.5 degrees."""
    pad = PadSpec(stiffness_per_pad_n_per_m=100e6, spacing_m=0.6, thickness_m=0.01, loss_factor=0.25, nu=0.45, rho=0.0)
    return RailJob(spec=RailSpec(pad=pad), solve=RailSolve(contact_angle_deg=3.5))


def load_rail_job(path: str | Path) -> RailJob:
    """Read and parse a rail job TOML file."""
    return parse_rail_job(read_toml(path), base=Path(path).parent)


def build_rail_model(spec: RailSpec, mesh: MeshSpec = MeshSpec(size_m=0.02, tread_size_m=0.02)) -> RailModel:
    """Mesh the rail (and pad), calibrate the pad modulus and assemble the waveguide operators."""
    section = build_rail_section(spec)
    section_mesh = mesh_section(section, mesh)
    materials = dict(section.materials)
    losses = {spec.material.name: spec.loss_factor}
    pad_modulus = None
    if spec.pad is not None:
        materials["pad"] = calibrate_pad(section_mesh, spec.pad, materials["pad"])
        losses["pad"] = spec.pad.loss_factor
        pad_modulus = materials["pad"].E
    ops = assemble_waveguide(section_mesh, materials, losses, fixed_part="pad_base" if spec.pad else None)
    outline = section.regions[0].outline
    points = crown_points(outline, spec.response_y_m)
    distance, nodes = cKDTree(section_mesh.nodes).query(points)
    if np.any(distance > 1e-9):
        raise InputError("response points are not mesh nodes; check rail.response_y_m.")
    elem_nodes = ops.basis.element_dofs[0::3][:, section_mesh.regions["rail"]] // 3
    return RailModel(spec=spec, section_mesh=section_mesh, operators=ops,
                     properties=section_properties(section_mesh, spec.material), pad_modulus_pa=pad_modulus,
                     points_m=points, point_nodes=nodes, rail_nodes=np.unique(elem_nodes), outline=outline)


WAVE_RESIDUAL_TOLERANCE = 1e-2
"""Largest backward error (:func:`~femodal.waveguide.wave_residuals`) of a reduced-model wave in the
full model before the full model's waves at that frequency join the reduced basis. Eigenvalue
errors are of its square (complex-symmetric Rayleigh quotient): 1e-2 keeps kappa to about 1e-4."""

SAMPLE_SPACING_HZ = 1500.0
"""At least one full-model wave sample per this much of the frequency range (four for 10 Hz-6 kHz)."""


def sample_frequencies(solve: RailSolve) -> np.ndarray:
    """Frequencies (Hz) whose full-model waves build the reduced basis: the centres of equal bands."""
    n = max(2, int(np.ceil((solve.f_max_hz - solve.f_min_hz) / SAMPLE_SPACING_HZ)))
    edges = np.linspace(solve.f_min_hz, solve.f_max_hz, n + 1)
    return 0.5 * (edges[:-1] + edges[1:])


def solve_rail(job: RailJob, progress: Callable[[int], None] | None = None) -> RailResult:
    """Dispersion over the frequency range, tracked branches, cut-ons and point mobilities.

    Every frequency is solved on one reduced model (:func:`~femodal.waveguide.reduce_waveguide`):
    its waves give the dispersion and, all of them with their near field, the point mobilities.
    The full model's waves at :func:`sample_frequencies` span the basis; each frequency's tracked
    waves are checked against the full model (:data:`WAVE_RESIDUAL_TOLERANCE`), and where a check
    fails the full model's waves there join the basis and the frequency is solved again.
    """
    from threadpoolctl import threadpool_limits

    s = job.solve
    if not (0 < s.f_min_hz < s.f_max_hz) or s.n_frequencies < 2:
        raise InputError(f"[solve]: need 0 < f_min_hz < f_max_hz and n_frequencies >= 2, got {s.f_min_hz}, {s.f_max_hz}, {s.n_frequencies}.")
    model = build_rail_model(job.spec, job.mesh)
    ops = model.operators
    f = np.linspace(s.f_min_hz, s.f_max_hz, s.n_frequencies)
    wavesets = []
    kappa = np.full((len(f), s.n_waves), np.nan + 0j)
    mobility = np.zeros((len(model.point_nodes), len(f), 3, 3), dtype=complex)
    patches = [patch_loads(ops, model.section_mesh, y, job.spec.load_half_width_m) for y, _ in model.points_m]
    axial = [axial_patterns(ops, L) for L in patches]
    reduced = reduce_waveguide(ops, np.hstack(patches), sample_frequencies(s), s.n_waves + 4)
    projected = [reduced.V.T @ L for L in patches]
    enriched, max_residual = [], 0.0

    def solve_at(fr):
        everything = all_waves(reduced, fr, expand=False)
        near = nearest_waves(everything, s.n_waves)
        near = WaveSet(f_hz=near.f_hz, kappa=near.kappa, shapes=reduced.V @ near.shapes)
        tracked = decay_rate_db_per_m(near.kappa) <= s.max_decay_db_per_m
        worst = float(np.max(wave_residuals(ops, near)[tracked], initial=0.0))
        return everything, near, worst

    with threadpool_limits(1):  # small dense eigen solutions run fastest on one BLAS thread
        for i, fr in enumerate(f):
            everything, near, worst = solve_at(fr)
            if worst > WAVE_RESIDUAL_TOLERANCE:
                reduced = enrich_waveguide(ops, reduced, fr, s.n_waves + 4)
                projected = [reduced.V.T @ L for L in patches]
                enriched.append(float(fr))
                everything, near, worst = solve_at(fr)
            max_residual = max(max_residual, worst)
            wavesets.append(near)
            kappa[i, : len(near.kappa)] = near.kappa
            for p, L in enumerate(projected):  # loads in the reduced coordinates: no shape expansion
                mobility[p, i] = 2j * np.pi * fr * physical_receptance(ops, everything, L, axial=axial[p])
            if progress is not None:
                progress(i)
    labels_of = lambda shapes: label_shapes(ops, shapes, model.rail_nodes, model.outline)
    branches = track_branches(ops, wavesets, labels_of, s.max_decay_db_per_m)
    cut_on, shapes = section_cut_ons(ops, s.f_max_hz)
    cut_labels = labels_of(shapes.astype(complex))
    R = contact_rotation(s.contact_angle_deg)
    rotated = np.einsum("ij,pfjk,lk->pfil", R, mobility, R)
    return RailResult(f_hz=f, kappa=kappa, branches=branches, cut_on_hz=cut_on, cut_on_labels=cut_labels,
                      points_m=model.points_m, mobility=mobility, mobility_contact=rotated, model=model,
                      basis_size=reduced.V.shape[1], enriched_hz=tuple(enriched), max_wave_residual=max_residual)


def write_rail_results(result: RailResult, out_dir: str | Path) -> tuple[Path, ...]:
    """Write ``rail.h5``, ``dispersion.csv``, ``cut_ons.csv`` and ``mobility.csv`` (each atomically)."""
    import h5py

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)

    def h5(tmp):
        with h5py.File(tmp, "w") as h:
            h.attrs.update({"schema_version": 1, "axes": "x along the rail, y lateral, z up; waves exp(i(w t - kappa x))",
                            "reduced_basis_size": result.basis_size, "max_wave_residual": result.max_wave_residual,
                            "enriched_hz": np.asarray(result.enriched_hz, dtype=float)})
            h["f_hz"] = result.f_hz
            h["kappa_rad_per_m"] = result.kappa
            h["decay_db_per_m"] = decay_rate_db_per_m(result.kappa)
            h["cut_on_hz"] = result.cut_on_hz
            h["cut_on_labels"] = np.asarray(result.cut_on_labels, dtype=h5py.string_dtype())
            h["points_m"] = result.points_m
            h["mobility_m_per_s_n"] = result.mobility
            h["mobility_contact_m_per_s_n"] = result.mobility_contact
            for i, b in enumerate(result.branches):
                g = h.create_group(f"branches/{i:03d}")
                g.attrs["label"] = b.label
                g["f_hz"], g["kappa_rad_per_m"] = b.f_hz, b.kappa
            props = dataclasses.asdict(result.model.properties)
            h.create_group("section").attrs.update({k: np.asarray(v) for k, v in props.items()})
            if result.model.pad_modulus_pa is not None:
                h["section"].attrs["pad_modulus_pa"] = result.model.pad_modulus_pa

    def dispersion(tmp):
        rows = ["branch,label,f_hz,kappa_re_rad_per_m,kappa_im_rad_per_m,decay_db_per_m"]
        for i, b in enumerate(result.branches):
            rows += [f"{i},{b.label},{fr:.6g},{k.real:.6g},{k.imag:.6g},{d:.6g}" for fr, k, d in zip(b.f_hz, b.kappa, b.decay_db_per_m)]
        Path(tmp).write_text("\n".join(rows) + "\n")

    def cut_ons(tmp):
        rows = ["f_hz,label"] + [f"{f:.6g},{l}" for f, l in zip(result.cut_on_hz, result.cut_on_labels)]
        Path(tmp).write_text("\n".join(rows) + "\n")

    def mobility(tmp):
        names = ["x", "y", "z"]
        header = ["point", "y_m", "z_m", "f_hz"] + [f"Y_{a}{b}_{part}" for a in names for b in names for part in ("re", "im")]
        rows = [",".join(header)]
        for p, (y, z) in enumerate(result.points_m):
            for i, fr in enumerate(result.f_hz):
                Y = result.mobility[p, i]
                rows.append(",".join([str(p), f"{y:.6g}", f"{z:.6g}", f"{fr:.6g}"] + [f"{v:.6e}" for c in Y.ravel() for v in (c.real, c.imag)]))
        Path(tmp).write_text("\n".join(rows) + "\n")

    files = {"rail.h5": h5, "dispersion.csv": dispersion, "cut_ons.csv": cut_ons, "mobility.csv": mobility}
    for name, writer in files.items():
        atomic_write(out / name, writer)
    return tuple(out / n for n in files)
