"""Elementary rotations about the coordinate axes, the Euler sequences named by those
axes, and the checks of angles and 3-vectors: the base that :mod:`.rotations` and
:mod:`.angular_rates` share (both re-exported by :mod:`.rotations`).

``rot_x(a)``, ``rot_y(a)``, ``rot_z(a)`` rotate *by* ``a`` [rad] about a coordinate
axis (``Rz(a) = [[c, -s, 0], [s, c, 0], [0, 0, 1]]``); numeric inputs give numpy
arrays, any sympy input a sympy ``Matrix``. Sequences are named by the axes of the
moving frame (``"ZYX"`` is ``Rz Ry Rx``); ``"RPY"`` is ``(roll, pitch, yaw)`` about the
fixed x, y, z axes.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

__all__ = [
    "AXIS_INDEX",
    "EULER_SEQUENCES",
    "PROPER_SEQUENCES",
    "TAIT_BRYAN_SEQUENCES",
    "as_sympy",
    "check_angle",
    "check_euler_sequence",
    "check_vector3",
    "exact_components",
    "moving_axes",
    "rot",
    "rot_x",
    "rot_y",
    "rot_z",
]

PROPER_SEQUENCES = ("ZYZ", "ZXZ", "XYX", "XZX", "YXY", "YZY")
TAIT_BRYAN_SEQUENCES = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
EULER_SEQUENCES = PROPER_SEQUENCES + TAIT_BRYAN_SEQUENCES + ("RPY",)
AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}
"""Index of each coordinate axis (upper-case name)."""


# --------------------------------------------------------------------------- inputs


def _is_sym(x) -> bool:
    return isinstance(x, (sp.Basic, sp.MatrixBase))


def as_sympy(x):
    """A number as a sympy number (integers exact), a sympy object as it is."""
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, (int, np.integer)):
        return sp.Integer(int(x))
    return sp.Float(float(x))


def check_angle(a, name: str = "angle"):
    """A finite real number (-> float) or a sympy expression (returned as is)."""
    if isinstance(a, sp.Basic):
        return a
    if isinstance(a, (bool, np.bool_, str, bytes)) or np.ndim(a) != 0:
        raise ValueError(f"Expected a real {name} in radians (number or sympy expression), got {a!r}")
    try:
        x = float(a)
    except (TypeError, ValueError):
        raise ValueError(
            f"Expected a real {name} in radians (number or sympy expression), got {a!r}"
        ) from None
    if not math.isfinite(x):
        raise ValueError(f"Expected a finite {name} in radians, got {a!r}")
    return x


def check_vector3(v, name: str):
    """Three components: a float array (3,), or a list of sympy objects if any is symbolic."""
    items = list(v) if isinstance(v, sp.MatrixBase) else v
    if isinstance(items, (str, bytes)) or np.ndim(items) != 1 or len(items) != 3:
        raise ValueError(f"Expected {name} with 3 components, got {v!r}")
    comps = [check_angle(c, f"component of {name}") for c in items]
    if any(_is_sym(c) for c in comps):
        return exact_components(items)
    return np.array(comps, dtype=float)


def exact_components(items) -> list:
    """Validated components as sympy objects, integers kept exact."""
    return [as_sympy(c) for c in items]


def check_euler_sequence(seq) -> str:
    """Validate an Euler sequence name and return it.

    Accepted: the 12 moving-axis sequences of :data:`EULER_SEQUENCES` and ``"RPY"``.

    >>> check_euler_sequence("ZYZ")
    'ZYZ'
    >>> check_euler_sequence("ZZY")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: Expected an Euler sequence among ZYZ, ..., ZYX or 'RPY', got 'ZZY' (two consecutive...
    """
    if isinstance(seq, str) and seq in EULER_SEQUENCES:
        return seq
    why = ""
    if not isinstance(seq, str):
        why = f" (type {type(seq).__name__}, not a string)"
    elif seq.upper() in EULER_SEQUENCES:
        why = " (names are upper case; lower case is refused because some libraries use it for fixed axes)"
    elif len(seq) != 3 or any(c not in AXIS_INDEX for c in seq):
        why = " (three letters among X, Y, Z)"
    else:
        why = " (two consecutive axes are equal)"
    raise ValueError(
        f"Expected an Euler sequence among {', '.join(EULER_SEQUENCES[:-1])} or 'RPY', "
        f"got {seq!r}{why}"
    )


# ----------------------------------------------------------------- elementary rotations
def rot(axis: str, a):
    """Elementary rotation by ``a`` [rad] about the coordinate axis ``'x'``, ``'y'`` or ``'z'``.

    ``Rx = [[1,0,0],[0,c,-s],[0,s,c]]``, ``Ry = [[c,0,s],[0,1,0],[-s,0,c]]``,
    ``Rz = [[c,-s,0],[s,c,0],[0,0,1]]``. A number gives a (3, 3) array, a sympy
    expression a sympy ``Matrix``. Upper-case axis names are accepted too.

    >>> rot("z", math.pi / 2).round(6) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> rot("x", sp.Symbol("q"))
    Matrix([
    [1,      0,       0],
    [0, cos(q), -sin(q)],
    [0, sin(q),  cos(q)]])
    """
    if not isinstance(axis, str) or axis.upper() not in AXIS_INDEX:
        raise ValueError(f"Expected a rotation axis 'x', 'y' or 'z', got {axis!r}")
    i = AXIS_INDEX[axis.upper()]
    a = check_angle(a)
    if _is_sym(a):
        c, s, M = sp.cos(a), sp.sin(a), sp.eye(3)
    else:
        c, s, M = math.cos(a), math.sin(a), np.eye(3)
    p, q = (i + 1) % 3, (i + 2) % 3  # (i, p, q) is a cyclic permutation of (0, 1, 2)
    M[p, p], M[p, q], M[q, p], M[q, q] = c, -s, s, c
    return M


def rot_x(a):
    """Rotation by ``a`` [rad] about x: ``[[1,0,0],[0,c,-s],[0,s,c]]`` (see :func:`rot`).

    >>> rot_x(math.pi).round(6) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0., -1., -0.],
           [ 0.,  0., -1.]])
    """
    return rot("x", a)


def rot_y(a):
    """Rotation by ``a`` [rad] about y: ``[[c,0,s],[0,1,0],[-s,0,c]]`` (see :func:`rot`).

    >>> rot_y(sp.pi / 2)
    Matrix([
    [ 0, 0, 1],
    [ 0, 1, 0],
    [-1, 0, 0]])
    """
    return rot("y", a)


def rot_z(a):
    """Rotation by ``a`` [rad] about z: ``[[c,-s,0],[s,c,0],[0,0,1]]`` (see :func:`rot`).

    >>> print(rot_z(0.5) @ [1.0, 0.0, 0.0])
    [0.87758256 0.47942554 0.        ]
    """
    return rot("z", a)


def moving_axes(seq: str, angles):
    """(axes, angles) of the moving-axis product equal to ``seq`` with ``angles``:
    ``"RPY"`` with (roll, pitch, yaw) is ``"ZYX"`` with (yaw, pitch, roll).

    >>> moving_axes("RPY", [1, 2, 3])
    ('ZYX', [3, 2, 1])
    """
    if seq == "RPY":
        return "ZYX", [angles[2], angles[1], angles[0]]
    return seq, list(angles)
