"""The shipped example wheels that the core tests solve, built with the library alone (the
command tests check that the job files in examples/ parse to these same objects)."""

import numpy as np

import femodal as fm
from femodal.basis.solve import SolveOptions
from femodal.wheel.job import WheelJob

RUBBER = fm.Material(name="rubber", E=36e6, nu=0.475, rho=1200.0)


def _region(name: str, material: str, points) -> fm.Region:
    return fm.Region(
        name=name, outline=fm.validate_outline([*points, points[0]]), material=material
    )


def resilient_wheel_job() -> WheelJob:
    """examples/resilient_wheel.toml: a steel tyre on a rubber ring on a steel wheel centre."""
    regions = (
        _region("tyre", "steel", [[0.29, -0.05], [0.33, -0.05], [0.33, 0.05], [0.29, 0.05]]),
        _region("rubber", "rubber", [[0.28, -0.035], [0.29, -0.035], [0.29, 0.035], [0.28, 0.035]]),
        _region(
            "centre",
            "steel",
            [
                [0.08, -0.05],
                [0.12, -0.05],
                [0.12, -0.012],
                [0.25, -0.012],
                [0.25, -0.035],
                [0.28, -0.035],
                [0.28, 0.035],
                [0.25, 0.035],
                [0.25, 0.012],
                [0.12, 0.012],
                [0.12, 0.05],
                [0.08, 0.05],
            ],
        ),
    )
    parts = [fm.BoundaryPart(name="tread", points=np.array([[0.33, -0.05], [0.33, 0.05]]))]
    parts.append(fm.geometry.hub_bore_part(regions))
    section = fm.Section(
        regions=regions,
        materials={"steel": fm.STEEL, "rubber": RUBBER},
        parts=tuple(parts),
        contact_point=(0.33, 0.0),
    )
    return WheelJob(
        section=fm.geometry.validate_section(section),
        mesh=fm.MeshSpec(size_m=0.008, tread_size_m=0.004, tread_band_m=0.02),
        solve=SolveOptions(f_max_hz=6000.0, n_max=8),
    )


def tram_wheel_job() -> WheelJob:
    """examples/wheel_680_tram.toml: a 680 mm solid wheel with a thin straight web."""
    design = fm.WheelDesign(
        nominal_radius_m=0.34,
        profile="S1002",
        rim_width_m=0.12,
        rim_depth_m=0.05,
        web_thickness_m=0.02,
        web_offset_m=-0.01,
        web_curvature_m=0.0,
        hub_bore_radius_m=0.075,
        hub_outer_radius_m=0.11,
        hub_length_m=0.13,
        hub_offset_m=-0.02,
        fillet_radius_m=0.015,
        material=fm.Material(name="steel", E=2.1e11, nu=0.3, rho=7850.0),
    )
    return WheelJob(
        section=fm.build_wheel_section(design),
        design=design,
        mesh=fm.MeshSpec(size_m=0.01, tread_size_m=0.004, tread_band_m=0.025),
        solve=SolveOptions(f_max_hz=10000.0, n_max=12, boundary="clamped"),
    )
