"""The dimensioned drawing of a parametric wheel: its section with every
:class:`~femodal.wheel.design.WheelDesign` parameter drawn as a dimension and named by its job key,
so
that a drawing's numbers can be read into a ``[wheel]`` table."""

from __future__ import annotations

from typing import NamedTuple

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
    g = _Drawn(
        d=d,
        section=section,
        R=R,
        r_rim=r_rim,
        r_bore=r_bore,
        r_hub=r_hub,
        z_back=z_back,
        z_field=z_field,
        z_rc=z_rc,
        z_h=z_h,
        z_lo=z_lo,
        z_hi=z_hi,
        r_top=r_top,
        z_left=z_left,
        ext=ext,
    )
    for draw in (_draw_radii, _draw_rim_and_hub, _draw_web, _draw_tread):
        draw(ax, g)

    ax.set_xlim(z_left, z_right)
    ax.set_ylim(-20, r_top + 70)
    ax.set_aspect("equal")
    ax.set_xlabel("z along the axle, mm (+ towards the field side)")
    ax.set_ylabel("r, mm")
    ax.set_title("Parametric wheel: the [wheel] keys of a job file (values in metres)", fontsize=9)
    return fig


class _Drawn(NamedTuple):
    """The drawing's anchors, mm (r from the axis, z along the axle)."""

    d: WheelDesign
    section: object
    R: float
    r_rim: float
    r_bore: float
    r_hub: float
    z_back: float
    z_field: float
    z_rc: float
    z_h: float
    z_lo: float
    z_hi: float
    r_top: float
    z_left: float
    ext: dict


def _draw_radii(ax, g: _Drawn) -> None:
    """Radii from the axis, dimensioned left and right of the section."""
    z_r = g.z_back - 30
    ax.plot([z_r - 3, 0.0], [g.R, g.R], **g.ext)
    _dimension(
        ax, (z_r, 0.0), (z_r, g.R), f"nominal_radius_m\n= {g.d.nominal_radius_m:g}", offset=(-3, 60)
    )
    _dimension(
        ax,
        (g.z_lo - 25, 0.0),
        (g.z_lo - 25, g.r_bore),
        f"hub_bore_radius_m\n= {g.d.hub_bore_radius_m:g}",
        offset=(-3, 0),
    )
    ax.plot([g.z_lo - 28, g.z_lo], [g.r_bore, g.r_bore], **g.ext)
    _dimension(
        ax,
        (g.z_hi + 25, 0.0),
        (g.z_hi + 25, g.r_hub),
        f"hub_outer_radius_m\n= {g.d.hub_outer_radius_m:g}",
        offset=(3, 0),
        side="right",
    )
    ax.plot([g.z_hi, g.z_hi + 28], [g.r_hub, g.r_hub], **g.ext)


def _draw_rim_and_hub(ax, g: _Drawn) -> None:
    """The rim's width and depth, the hub's length and offset."""
    # the rim
    _dimension(
        ax,
        (g.z_back, g.r_top + 18),
        (g.z_field, g.r_top + 18),
        f"rim_width_m = {g.d.rim_width_m:g}",
        offset=(-40, 9),
        side="right",
    )
    _dimension(
        ax,
        (g.z_field + 18, g.r_rim),
        (g.z_field + 18, g.R),
        f"rim_depth_m\n= {g.d.rim_depth_m:g}",
        offset=(3, 0),
        side="right",
    )
    ax.plot([g.z_field - 5, g.z_field + 21], [g.r_rim, g.r_rim], **g.ext)
    # the hub
    _dimension(
        ax,
        (g.z_lo, g.r_bore - 14),
        (g.z_hi, g.r_bore - 14),
        f"hub_length_m = {g.d.hub_length_m:g}",
        offset=(-40, -8),
        side="right",
    )
    _dimension(
        ax,
        (g.z_rc, g.r_bore - 40),
        (g.z_h, g.r_bore - 40),
        f"hub_offset_m = {g.d.hub_offset_m:g}\n(hub centre to rim centre)",
        offset=(4, -10),
        side="right",
    )
    ax.plot([g.z_h, g.z_h], [g.r_bore - 44, g.r_bore], **g.ext)


def _draw_web(ax, g: _Drawn) -> None:
    """The web: its mid-line, offset at the hub, sagitta halfway, thickness normal to it, and the
    fillets."""
    mm = 1e3
    line = web_midline(g.d, np.linspace(0.0, 1.0, 41), g.z_rc / mm) * mm
    ax.plot(line[:, 1], line[:, 0], color=DIM, lw=0.7, ls="--")
    root = line[0]
    _dimension(
        ax,
        (g.z_rc, root[0] + 40),
        (root[1], root[0] + 40),
        f"web_offset_m = {g.d.web_offset_m:g}\n(mid-line at the hub)",
        offset=(-6, 0),
    )
    chord = 0.5 * (line[0] + line[-1])
    half = web_midline(g.d, [0.5], g.z_rc / mm)[0] * mm
    ax.plot([line[0][1], line[-1][1]], [line[0][0], line[-1][0]], color=DIM, lw=0.5, ls=":")
    _dimension(
        ax,
        (chord[1], half[0]),
        (half[1], half[0]),
        f"web_curvature_m = {g.d.web_curvature_m:g}\n(sagitta of the mid-line)",
        offset=(14, 0),
        side="right",
    )
    k = 12
    tangent = line[k + 1] - line[k - 1]
    normal = np.array([tangent[0], -tangent[1]]) / np.hypot(*tangent)  # (z, r) normal
    t = g.d.web_thickness_m * mm / 2
    centre = line[k][::-1]
    _dimension(
        ax,
        centre - t * normal,
        centre + t * normal,
        f"web_thickness_m\n= {g.d.web_thickness_m:g}",
        offset=(-t - 4, 0),
    )
    # the fillets: a leader to the concave corner between web and hub
    corner = np.array(
        [
            root[1] + (g.d.web_thickness_m / 2 + g.d.fillet_radius_m / 2) * mm,
            g.r_hub + g.d.fillet_radius_m * mm / 3,
        ]
    )
    _leader(
        ax,
        corner,
        f"fillet_radius_m = {g.d.fillet_radius_m:g}\n(every concave corner)",
        (g.z_hi + 30, g.r_hub + 80),
    )


def _draw_tread(ax, g: _Drawn) -> None:
    """The tread: profile, tape circle, hollow wear."""
    mm, section = 1e3, g.section
    _leader(
        ax,
        (0.0, g.R),
        f"tape circle z = 0\nprofile_reference_y_m = "
        f"{g.d.profile_reference_y_m:g}\n(its y in the profile file)",
        (g.z_left + 5, g.R + 45),
    )
    tread = section.part("tread").points * mm
    z_t = 0.6 * g.z_field
    r_t = float(np.interp(z_t, *tread[np.argsort(tread[:, 1])][:, ::-1].T))
    _leader(
        ax,
        (z_t, r_t),
        f"profile = {g.d.profile!r}\n(tread and flange)",
        (g.z_field - 10, g.r_top + 50),
    )
    w = g.d.hollow_half_width_m * mm
    _dimension(ax, (-w, g.R - 22), (w, g.R - 22), "", offset=(0, 0))
    ax.text(
        0.0,
        g.R - 30,
        f"hollow_depth_m = {g.d.hollow_depth_m:g}\nover +-hollow_half_width_m\n"
        f"= {g.d.hollow_half_width_m:g}",
        color=DIM,
        fontsize=6.5,
        ha="center",
        va="top",
    )
