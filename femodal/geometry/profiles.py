"""Wheel tread profiles: SIMPACK ``.prw`` files and placing a profile on a wheel.

A profile is a curve (y, z) in the profile's own frame: y lateral, z the height of
the tread above the profile's reference point (SIMPACK writes z positive towards
the rail for wheels, so the flange tip has the largest z). Lengths are converted to
metres with the file's ``units.len.f`` factor (length in file units per metre).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import FileFormatError, InputError

__all__ = [
    "Profile",
    "read_prw",
    "read_simpack",
    "read_ban",
    "read_ban_points",
    "read_profile",
    "tread_on_wheel",
]


@dataclass(frozen=True, kw_only=True)
class Profile:
    """A measured or design wheel profile.

    Attributes
    ----------
    y_m, z_m
        Profile points in metres, shape (n_points,), in the file's own order.
    name
        File name or label.
    comment
        The file's comment line, if any.
    """

    y_m: np.ndarray
    z_m: np.ndarray
    name: str = ""
    comment: str = ""


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _header_value(text: str, key: str) -> str | None:
    match = re.search(rf"^\s*{re.escape(key)}\s*=\s*([^!\n]*)", text, flags=re.MULTILINE)
    return match.group(1).strip() if match else None


def _flag(text: str, key: str, default: float = 0.0) -> float:
    value = _header_value(text, key)
    found = re.findall(_NUMBER, value) if value else []
    return float(found[0]) if found else default


def read_simpack(path: str | Path) -> Profile:
    """Read a SIMPACK profile, wheel (``.prw``) or rail (``.prr``), applying its processing flags.

    Points come from the ``point.begin`` ... ``point.end`` block (``!`` starts a comment). The
    header's steps are applied in their numbered order: 1 ``point.dist.min`` (on arc length, so
    vertical segments survive), 2 ``shift.y``/``shift.z``, 3 ``rotate`` (about x, ``units.ang.f``
    per radian), 4 the ``bound.y`` window (ignored when min > max, as in the Manchester benchmark
    files), 5 ``mirror.y``/``mirror.z``, 6 ``inversion``, 7 ``units.len.f`` (file length per metre:
    1000 for millimetres). Missing flags mean 0 (the short header variant).

    Parameters
    ----------
    path : str or Path
        The ``.prw`` or ``.prr`` file.

    Returns
    -------
    Profile
        Lateral y and height z, m, in the file's order after its processing steps.
    """
    path = Path(path)
    try:
        text = path.read_text(errors="replace")
    except OSError as exc:
        raise InputError(f"profile file '{path}': cannot be read ({exc.strerror}).") from exc
    block = re.search(r"point\.begin(.*?)point\.end", text, flags=re.DOTALL)
    if block is None:
        raise FileFormatError(
            f"profile file '{path}': no 'point.begin' ... 'point.end' block; is it a SIMPACK file?"
        )
    header = text[: block.start()]
    rows = []
    for line in block.group(1).splitlines():
        line = line.split("!", 1)[0].strip()
        if not line:
            continue
        values = re.findall(_NUMBER, line)
        if len(values) < 2:
            raise FileFormatError(
                f"profile file '{path}': point line '{line}' has fewer than two numbers."
            )
        rows.append((float(values[0]), float(values[1])))
    if len(rows) < 3:
        raise FileFormatError(
            f"profile file '{path}': only {len(rows)} points; a profile needs at least 3."
        )
    pts = np.asarray(rows)
    d_min = _flag(header, "point.dist.min")
    if d_min > 0:
        keep = [0]
        for k in range(1, len(pts)):
            if np.hypot(*(pts[k] - pts[keep[-1]])) >= d_min:
                keep.append(k)
        pts = pts[keep]
    pts = pts + [_flag(header, "shift.y"), _flag(header, "shift.z")]
    angle = _flag(header, "rotate") / _flag(header, "units.ang.f", 1.0)
    if angle:
        c, s = np.cos(angle), np.sin(angle)
        pts = pts @ np.array([[c, -s], [s, c]])
    lo, hi = _flag(header, "bound.y.min", 1.0), _flag(header, "bound.y.max", 0.0)
    if lo <= hi:
        pts = pts[(pts[:, 0] >= lo) & (pts[:, 0] <= hi)]
    if _flag(header, "mirror.y"):
        pts[:, 0] = -pts[:, 0]
    if _flag(header, "mirror.z"):
        pts[:, 1] = -pts[:, 1]
    if _flag(header, "inversion"):
        pts = pts[::-1]
    factor = _flag(header, "units.len.f", 1.0)
    if factor <= 0:
        raise FileFormatError(f"profile file '{path}': units.len.f = {factor} must be positive.")
    pts = pts / factor
    comment = (_header_value(header, "comment") or "").strip("'\" ")
    return Profile(y_m=pts[:, 0].copy(), z_m=pts[:, 1].copy(), name=path.name, comment=comment)


def read_prw(path: str | Path) -> Profile:
    """Read a SIMPACK wheel profile (``.prw``): :func:`read_simpack`.

    Parameters
    ----------
    path : str or Path
        The .prw file.

    Returns
    -------
    Profile
        Lateral y and height z of the profile, m.
    """
    return read_simpack(path)


def read_ban_points(path: str | Path) -> np.ndarray:
    """The (X, Y) rows of a MiniProf text profile (``.ban``), metres, in file order: the leading
    two numbers of every data line (``key=value`` header lines and free text after them ignored).

    Parameters
    ----------
    path : str or Path
        The ``.ban`` file.

    Returns
    -------
    numpy.ndarray
        (n, 2) points (X, Y), m.
    """
    path = Path(path)
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError as exc:
        raise InputError(f"profile file '{path}': cannot be read ({exc.strerror}).") from exc
    rows = []
    for line in lines:
        if "=" in line or not line.strip():
            continue
        values = re.findall(_NUMBER, line)
        if len(values) >= 2:
            rows.append((float(values[0]), float(values[1])))
    if len(rows) < 3:
        raise FileFormatError(
            f"profile file '{path}': only {len(rows)} points; is it a MiniProf .ban file?"
        )
    return np.asarray(rows) / 1000.0


def read_ban(path: str | Path) -> Profile:
    """Read a MiniProf text profile (``.ban``): ``key=value`` header lines, then points
    ``X,Y[,A]`` in millimetres (``ColumnDef`` names the columns). The height is signed so that
    the largest excursion from the median height (the flange of a wheel) is positive, the
    convention of :func:`tread_on_wheel`.

    Parameters
    ----------
    path : str or Path
        The ``.ban`` file.

    Returns
    -------
    Profile
        Lateral y and signed height z, m.
    """
    points = read_ban_points(path)
    z = points[:, 1]
    dev = z - np.median(z)
    sign = 1.0 if dev.max() >= -dev.min() else -1.0
    return Profile(y_m=points[:, 0], z_m=sign * z, name=Path(path).name)


def read_profile(path: str | Path) -> Profile:
    """Read a wheel profile, choosing the reader from the file ending (``.prw``, ``.ban``).

    Parameters
    ----------
    path : str or Path
        The profile file.

    Returns
    -------
    Profile
        Lateral y and height z of the profile, m, in the file's own frame.
    """
    suffix = Path(path).suffix.lower()
    readers = {".prw": read_prw, ".prr": read_simpack, ".ban": read_ban}
    if suffix not in readers:
        raise InputError(
            f"profile file '{path}': unknown ending '{suffix}'; supported: {sorted(readers)}."
        )
    return readers[suffix](path)


def tread_on_wheel(
    profile: Profile, nominal_radius_m: float, reference_y_m: float = 0.0
) -> np.ndarray:
    """Place a profile on a wheel of nominal rolling radius ``nominal_radius_m`` (m).

    The profile point at ``y = reference_y_m`` (profile frame, metres; the tape
    circle, y = 0 for S1002) is put at radius ``nominal_radius_m`` and at axial
    position z = 0. The axial coordinate z of the wheel points to the field side
    (docs/theory/conventions.md#directions), so the flange lies at z < 0, whatever the file's own
    y direction: the flange is found as the highest point of the profile.

    Parameters
    ----------
    profile : Profile
        The profile (m).
    nominal_radius_m : float
        Rolling radius at the tape circle, m.
    reference_y_m : float
        The tape circle's lateral position in the profile's frame, m.

    Returns
    -------
    numpy.ndarray
        Shape (n_points, 2), columns (r, z) in metres, ordered from the flange-side
        end to the field-side end.
    """
    y, z = profile.y_m, profile.z_m
    if not (y.min() <= reference_y_m <= y.max()):
        raise InputError(
            f"profile '{profile.name}': reference_y_m = {reference_y_m} m lies outside the "
            f"profile's "
            f"lateral range {y.min():.4f} .. {y.max():.4f} m; set the wheel's "
            f"profile_reference_y_m to "
            f"the tape-circle position in the profile's own frame."
        )
    dy = np.diff(y)
    if not (np.all(dy > 0) or np.all(dy < 0)):
        raise InputError(
            f"profile '{profile.name}': y must be strictly monotonic (no undercut or repeated "
            f"points)."
        )
    order = np.argsort(y)
    z_ref = float(np.interp(reference_y_m, y[order], z[order]))
    flange_y = y[np.argmax(z)]
    direction = -1.0 if flange_y > reference_y_m else 1.0
    axial = direction * (y - reference_y_m)
    radius = nominal_radius_m + (z - z_ref)
    points = np.column_stack([radius, axial])
    return points[np.argsort(axial)]
