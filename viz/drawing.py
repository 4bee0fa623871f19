"""The dimensioned drawing of a parametric wheel: its section with every
:class:`~femodal.wheel.design.WheelDesign` parameter drawn as a dimension and named by its job key,
so
that a drawing's numbers can be read into a ``[wheel]`` table."""

from __future__ import annotations

import numpy as np

from femodal.wheel.design import WheelDesign, build_wheel_section, rim_faces_z, web_midline

from .plots import _figure

__all__ = ["wheel_drawing_figure", "DRAWN_PARAMETERS"]

DRAWN_PARAMETERS = (
    "nominal_radius_m",
    "profile",
    "profile_reference_y_m",
    "rim_width_m",
    "rim_depth_m",
    "web_thickness_m",
    "web_offset_m",
    "web_curvature_m",
    "hub_bore_radius_m",
    "hub_outer_radius_m",
    "hub_length_m",
    "hub_offset_m",
    "fillet_radius_m",
    "hollow_depth_m",
    "hollow_half_width_m",
)
"""The parameters the drawing names (every field of WheelDesign but the material)."""

INK, DIM, FILL = "0.1", "tab:blue", "0.85"


def _dimension(ax, a, b, text, offset=(0.0, 0.0), side="left"):
    """A dimension line between (z, r) points ``a`` and ``b`` (mm), arrows at both ends, and its
    label beside the middle."""
    ax.annotate("", xy=b, xytext=a, arrowprops={"arrowstyle": "<->", "color": DIM, "lw": 0.9})
    mid = 0.5 * (np.asarray(a) + np.asarray(b)) + np.asarray(offset)
    ax.text(
        *mid, text, color=DIM, fontsize=7.5, ha="right" if side == "left" else "left", va="center"
    )


def _leader(ax, point, text, at):
    """A leader from the label at ``at`` to ``point`` (z, r in mm)."""
    ax.annotate(
        text,
        xy=point,
        xytext=at,
        color=DIM,
        fontsize=7.5,
        arrowprops={"arrowstyle": "->", "color": DIM, "lw": 0.8},
    )


def wheel_drawing_figure(design: WheelDesign):
    """The design's section (r up, z along the axle, millimetres) with every parameter of
    :data:`DRAWN_PARAMETERS` as a dimension or a leader, named by its job key and value.

    Parameters
    ----------
    design : WheelDesign
        The wheel (m).

    Returns
    -------
    matplotlib.figure.Figure
        The drawing.
    """
    d = design
    mm = 1e3
    section = build_wheel_section(d)
    outline = section.regions[0].outline * mm  # (r, z)
    z_back, z_field = (z * mm for z in rim_faces_z(d))
    z_rc = 0.5 * (z_back + z_field)
    R, r_rim = d.nominal_radius_m * mm, (d.nominal_radius_m - d.rim_depth_m) * mm
    r_bore, r_hub = d.hub_bore_radius_m * mm, d.hub_outer_radius_m * mm
    z_h = z_rc + d.hub_offset_m * mm
    z_lo, z_hi = z_h - d.hub_length_m * mm / 2, z_h + d.hub_length_m * mm / 2
    r_top = outline[:, 0].max()

    fig, ax = _figure(size=(7.5, 9.5))
    ax.fill(outline[:, 1], outline[:, 0], color=FILL, ec=INK, lw=1.0)
    z_left, z_right = min(outline[:, 1].min(), z_lo) - 95, max(outline[:, 1].max(), z_hi) + 95
    ax.axhline(0.0, color=INK, lw=0.7, ls="-.")
    ax.text(z_right - 2, 4, "axle axis r = 0", fontsize=7.5, ha="right", va="bottom")
    ax.axvline(z_rc, color="0.5", lw=0.6, ls="--")
    ax.text(z_rc, r_top + 62, "rim centre plane", fontsize=7, color="0.4", ha="center", va="top")
    ext = {"color": "0.6", "lw": 0.5}

    # radii from the axis, dimensioned left and right of the section
    z_r = z_back - 30
    ax.plot([z_r - 3, 0.0], [R, R], **ext)
    _dimension(
        ax, (z_r, 0.0), (z_r, R), f"nominal_radius_m\n= {d.nominal_radius_m:g}", offset=(-3, 60)
    )
    _dimension(
        ax,
        (z_lo - 25, 0.0),
        (z_lo - 25, r_bore),
        f"hub_bore_radius_m\n= {d.hub_bore_radius_m:g}",
        offset=(-3, 0),
    )
    ax.plot([z_lo - 28, z_lo], [r_bore, r_bore], **ext)
    _dimension(
        ax,
        (z_hi + 25, 0.0),
        (z_hi + 25, r_hub),
        f"hub_outer_radius_m\n= {d.hub_outer_radius_m:g}",
        offset=(3, 0),
        side="right",
    )
    ax.plot([z_hi, z_hi + 28], [r_hub, r_hub], **ext)
    # the rim
    _dimension(
        ax,
        (z_back, r_top + 18),
        (z_field, r_top + 18),
        f"rim_width_m = {d.rim_width_m:g}",
        offset=(-40, 9),
        side="right",
    )
    _dimension(
        ax,
        (z_field + 18, r_rim),
        (z_field + 18, R),
        f"rim_depth_m\n= {d.rim_depth_m:g}",
        offset=(3, 0),
        side="right",
    )
    ax.plot([z_field - 5, z_field + 21], [r_rim, r_rim], **ext)
    # the hub
    _dimension(
        ax,
        (z_lo, r_bore - 14),
        (z_hi, r_bore - 14),
        f"hub_length_m = {d.hub_length_m:g}",
        offset=(-40, -8),
        side="right",
    )
    _dimension(
        ax,
        (z_rc, r_bore - 40),
        (z_h, r_bore - 40),
        f"hub_offset_m = {d.hub_offset_m:g}\n(hub centre to rim centre)",
        offset=(4, -10),
        side="right",
    )
    ax.plot([z_h, z_h], [r_bore - 44, r_bore], **ext)
    # the web: its mid-line, offset at the hub, sagitta halfway, thickness normal to it
    line = web_midline(d, np.linspace(0.0, 1.0, 41), z_rc / mm) * mm
    ax.plot(line[:, 1], line[:, 0], color=DIM, lw=0.7, ls="--")
    root = line[0]
    _dimension(
        ax,
        (z_rc, root[0] + 40),
        (root[1], root[0] + 40),
        f"web_offset_m = {d.web_offset_m:g}\n(mid-line at the hub)",
        offset=(-6, 0),
    )
    chord = 0.5 * (line[0] + line[-1])
    half = web_midline(d, [0.5], z_rc / mm)[0] * mm
    ax.plot([line[0][1], line[-1][1]], [line[0][0], line[-1][0]], color=DIM, lw=0.5, ls=":")
    _dimension(
        ax,
        (chord[1], half[0]),
        (half[1], half[0]),
        f"web_curvature_m = {d.web_curvature_m:g}\n(sagitta of the mid-line)",
        offset=(14, 0),
        side="right",
    )
    k = 12
    tangent = line[k + 1] - line[k - 1]
    normal = np.array([tangent[0], -tangent[1]]) / np.hypot(*tangent)  # (z, r) normal
    t = d.web_thickness_m * mm / 2
    centre = line[k][::-1]
    _dimension(
        ax,
        centre - t * normal,
        centre + t * normal,
        f"web_thickness_m\n= {d.web_thickness_m:g}",
        offset=(-t - 4, 0),
    )
    # the fillets: a leader to the concave corner between web and hub
    corner = np.array(
        [
            root[1] + (d.web_thickness_m / 2 + d.fillet_radius_m / 2) * mm,
            r_hub + d.fillet_radius_m * mm / 3,
        ]
    )
    _leader(
        ax,
        corner,
        f"fillet_radius_m = {d.fillet_radius_m:g}\n(every concave corner)",
        (z_hi + 30, r_hub + 80),
    )
    # the tread: profile, tape circle, hollow wear
    _leader(
        ax,
        (0.0, R),
        f"tape circle z = 0\nprofile_reference_y_m = "
        f"{d.profile_reference_y_m:g}\n(its y in the profile file)",
        (z_left + 5, R + 45),
    )
    tread = section.part("tread").points * mm
    z_t = 0.6 * z_field
    r_t = float(np.interp(z_t, *tread[np.argsort(tread[:, 1])][:, ::-1].T))
    _leader(
        ax, (z_t, r_t), f"profile = {d.profile!r}\n(tread and flange)", (z_field - 10, r_top + 50)
    )
    w = d.hollow_half_width_m * mm
    _dimension(ax, (-w, R - 22), (w, R - 22), "", offset=(0, 0))
    ax.text(
        0.0,
        R - 30,
        f"hollow_depth_m = {d.hollow_depth_m:g}\nover +-hollow_half_width_m\n"
        f"= {d.hollow_half_width_m:g}",
        color=DIM,
        fontsize=6.5,
        ha="center",
        va="top",
    )
    ax.set_xlim(z_left, z_right)
    ax.set_ylim(-20, r_top + 70)
    ax.set_aspect("equal")
    ax.set_xlabel("z along the axle, mm (+ towards the field side)")
    ax.set_ylabel("r, mm")
    ax.set_title("Parametric wheel: the [wheel] keys of a job file (values in metres)", fontsize=9)
    return fig
