"""Frames and rotations shared by the wheel, the rail and the contact.

Components are ordered (1, 2, 3) = (x, y, z) = (longitudinal, lateral, normal/vertical) wherever
a 3-vector is stored. A contact angle turns the rail's (y, z) axes about the rail axis x into the
contact frame's (lateral, normal) axes; :func:`axial_rotation` is that passive rotation.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np

__all__ = ["Direction", "axial_rotation", "rotate_in_plane"]


class Direction(IntEnum):
    """The six contact directions (docs/theory/conventions.md#directions).

    1, 2, 3 are translations along the contact frame's e1 (longitudinal, rolling), e2 (lateral)
    and e3 (normal), in m; 4, 5, 6 rotations about them, in rad, 6 being spin. The values are the
    integers the mobility functions, the ROM signal names and the job files use.

    Attributes
    ----------
    LONGITUDINAL, LATERAL, NORMAL : Direction
        Translations 1, 2, 3 (m).
    ROLL, PITCH, SPIN : Direction
        Rotations 4, 5, 6 (rad).

    Examples
    --------
    >>> from femodal.frames import Direction
    >>> Direction.NORMAL, int(Direction.SPIN), Direction(2).name
    (<Direction.NORMAL: 3>, 6, 'LATERAL')
    """

    LONGITUDINAL = 1
    LATERAL = 2
    NORMAL = 3
    ROLL = 4
    PITCH = 5
    SPIN = 6

    @property
    def code(self) -> str:
        """The direction as the one-character code of signal names and rail fits (``"3"``)."""
        return str(int(self))


def axial_rotation(angle_deg: float) -> np.ndarray:
    """Passive rotation (3, 3) of (x, y, z) components by ``angle_deg`` about the x axis:
    the components of a vector in axes turned by the angle (x unchanged).

    Parameters
    ----------
    angle_deg : float
        The angle, degrees.

    Returns
    -------
    numpy.ndarray
        The rotation matrix (3, 3), dimensionless.
    """
    a = np.deg2rad(angle_deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def rotate_in_plane(y, z, angle_deg):
    """(y', z') of components (y, z) in axes turned by ``angle_deg`` about x (broadcasts).

    Parameters
    ----------
    y, z : array_like
        The components, any unit (m, m/s, N).
    angle_deg : array_like
        The angle, degrees.

    Returns
    -------
    tuple of numpy.ndarray
        (y', z'), the unit of (y, z).
    """
    a = np.deg2rad(angle_deg)
    c, s = np.cos(a), np.sin(a)
    return c * y + s * z, -s * y + c * z
