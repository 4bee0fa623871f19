"""The rail: cross-section on pads, waveguide (SAFE) operators, waves, reduction, branches,
labels, the solve over frequency and rail.h5 (SI units; y lateral, z up, x along the rail).

Modules, in the order of the computation: :mod:`.section` (outline, pad, section properties),
:mod:`.operators` (K0, K1, K2, M), :mod:`.waves` (free waves at one frequency),
:mod:`.reduction` (Ritz-reduced waveguide), :mod:`.branches` (tracking across frequency),
:mod:`.labels` (wave types, physical receptances), :mod:`.solve` (the rail model over
frequency), :mod:`.store` (rail.h5 and CSV files), :mod:`.job` (the rail job of ``femodal rail``).
"""

from .branches import Branch, track_branches
from .labels import label_shapes, nodal_shapes, physical_receptance
from .operators import WaveguideOperators, assemble_waveguide
from .reduction import (NEAR_FIELD_KAPPAS, POINT_FORCE_KAPPAS, ReducedWaveguide, all_waves, enrich_waveguide,
                        reduce_waveguide)
from .section import (RAIL_STEEL, SHIPPED_RAILS, PadSpec, RailSpec, SectionProperties, build_rail_section, calibrate_pad,
                      check_pad, check_rail_spec,
                      crown_points, lateral_pad_stiffness_per_length, pad_stiffness_per_length, patch_loads,
                      rail_outline, section_properties, warping_properties)
from .solve import (RAIL_MESH, WAVE_RESIDUAL_TOLERANCE, RailModel, RailResult, RailSolve, RailWaves, build_rail_model,
                    check_rail_solve,
                    propagating_waves, sample_frequencies, solve_rail)
from .job import RailJob, example_rail_job
from .store import RAIL_FILES, RailData, load_rail_result, save_rail_result
from .waves import (WaveSet, axial_patterns, decay_rate_db_per_m, free_waves, nearest_waves, point_receptance, section_cut_ons,
                    unit_loads, wave_residuals, waves_from_pencil)

__all__ = [
    "Branch", "track_branches", "label_shapes", "nodal_shapes", "physical_receptance", "WaveguideOperators",
    "assemble_waveguide", "NEAR_FIELD_KAPPAS", "POINT_FORCE_KAPPAS", "ReducedWaveguide", "all_waves", "axial_patterns",
    "enrich_waveguide", "reduce_waveguide", "RAIL_STEEL", "SHIPPED_RAILS", "PadSpec", "RailSpec", "SectionProperties",
    "build_rail_section", "calibrate_pad", "check_pad", "check_rail_spec", "check_rail_solve", "crown_points", "lateral_pad_stiffness_per_length",
    "pad_stiffness_per_length", "patch_loads", "rail_outline", "section_properties", "warping_properties", "RAIL_MESH",
    "WAVE_RESIDUAL_TOLERANCE", "RailModel", "RailResult", "RailSolve", "RailWaves", "build_rail_model",
    "propagating_waves", "sample_frequencies", "solve_rail", "RAIL_FILES", "RailData", "load_rail_result",
    "save_rail_result", "WaveSet", "decay_rate_db_per_m", "free_waves", "nearest_waves", "point_receptance",
    "section_cut_ons", "unit_loads", "wave_residuals", "waves_from_pencil", "RailJob", "example_rail_job",
]
