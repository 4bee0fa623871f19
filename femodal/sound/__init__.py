"""Sound radiation of axisymmetric bodies (SI units; time convention e^{iωt}).

Modules, in the order of the computation: :mod:`.kernels` (ring integrals of the Green's
function), :mod:`.surface` (the wetted surface in panels, CHIEF points, the axle baffle),
:mod:`.bem` (the axisymmetric BEM per harmonic: surface pressure, field and far-field
pressure), :mod:`.radiation` (σ(f) of a basis's modes), :mod:`.estimates` (the engineering
formulae beside it), :mod:`.tones` (a tone's power and microphone pressures),
:mod:`.microphones` (track-side positions in the wheel's frame), :mod:`.levels` (Lw, Lp,
⅓-octave bands, A-weighting), :mod:`.spec` (the ``[sound]`` of a job).
"""

from .bem import (
    HarmonicOperators,
    SurfaceSolution,
    assemble_operators,
    far_field,
    field_pressure,
    harmonic_weight,
    solve_surface,
)
from .estimates import KA_DISC, axial_mode_estimate, cylinder_efficiency, mode_estimate
from .levels import (
    P_REF,
    W_REF,
    BandSpectrum,
    band_spectrum,
    level_db,
    pressure_level_db,
    sound_power_level_db,
)
from .microphones import (
    ISO_3095_PASS_BY,
    TRACKSIDE_2_5M,
    WHEEL_LATERAL_M,
    Microphone,
    check_microphones,
    wheel_coordinates,
)
from .radiation import (
    AIR,
    PANELS_PER_WAVELENGTH,
    Medium,
    ModeRadiation,
    check_frequencies,
    mean_square_velocity,
    mode_far_field,
    mode_radiation,
    radiated_power,
    radiation_efficiency,
    solve_mode,
)
from .resample import resampled_surface, surface_at
from .spec import SoundSpec
from .surface import (
    NO_AXLE,
    RIGID_AXLE,
    AcousticSurface,
    AxleBaffle,
    polyline_surface,
    refine_surface,
    wetted_surface,
)
from .tones import ToneSound, radiate_tone

__all__ = [
    "AIR",
    "ISO_3095_PASS_BY",
    "KA_DISC",
    "NO_AXLE",
    "PANELS_PER_WAVELENGTH",
    "P_REF",
    "RIGID_AXLE",
    "TRACKSIDE_2_5M",
    "WHEEL_LATERAL_M",
    "W_REF",
    "AcousticSurface",
    "AxleBaffle",
    "BandSpectrum",
    "HarmonicOperators",
    "Medium",
    "Microphone",
    "ModeRadiation",
    "SoundSpec",
    "SurfaceSolution",
    "ToneSound",
    "assemble_operators",
    "axial_mode_estimate",
    "band_spectrum",
    "check_frequencies",
    "check_microphones",
    "cylinder_efficiency",
    "far_field",
    "field_pressure",
    "harmonic_weight",
    "level_db",
    "mean_square_velocity",
    "mode_estimate",
    "mode_far_field",
    "mode_radiation",
    "polyline_surface",
    "pressure_level_db",
    "radiate_tone",
    "radiated_power",
    "radiation_efficiency",
    "refine_surface",
    "resampled_surface",
    "solve_mode",
    "solve_surface",
    "sound_power_level_db",
    "surface_at",
    "wetted_surface",
    "wheel_coordinates",
]
