"""Angular velocity and Euler/RPY angle rates, ``omega = T(phi) phi_dot``
(sections 7.1-7.4 of the notes, errata 25 and 41; conventions as in :mod:`.rotations`).

For a moving-axis sequence ``a1 a2 a3``, ``R = R_a1(phi1) R_a2(phi2) R_a3(phi3)`` and
``S(omega) = R_dot R^T`` (eq. 42) give::

    omega = e_a1 phi1_dot + R_a1(phi1) e_a2 phi2_dot + R_a1(phi1) R_a2(phi2) e_a3 phi3_dot

so the columns of ``T(phi)`` are the successive rotation axes, in base-frame components.
For ``"RPY"``, ``phi = (roll, pitch, yaw)`` and ``R = Rz(yaw) Ry(pitch) Rx(roll)``::

    omega = Rz(yaw) Ry(pitch) e_x roll_dot + Rz(yaw) e_y pitch_dot + e_z yaw_dot

which is eq. (41) of the notes. In the rotated (body) frame,
``omega_body = R^T omega = T_body phi_dot`` with
``T_body = [R_a3^T R_a2^T e_a1, R_a3^T e_a2, e_a3]``. Both have the same determinant::

    det T = -sin(phi2)        proper sequences (ZYZ, ZXZ, XYX, XZX, YXY, YZY)
    det T = +cos(phi2)        XYZ, YZX, ZXY   (cyclic axis order)
    det T = -cos(phi2)        XZY, YXZ, ZYX
    det T = cos(pitch)        RPY   (erratum 25: the notes' "det T_RPY = 0" is wrong)

so the representation singularities are ``phi2 in {0, pi}`` (proper) and
``phi2 in {-pi/2, pi/2}`` (Tait-Bryan, RPY), with period ``2 pi``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .elementary_rotations import (
    AXIS_INDEX,
    as_sympy,
    check_euler_sequence,
    check_vector3,
    exact_components,
    moving_axes,
    rot,
)

__all__ = [
    "EulerRateSingularity",
    "RepresentationSingularityError",
    "euler_rate_determinant",
    "euler_rate_matrix",
    "euler_rate_singularities",
    "euler_rates_from_omega",
    "omega_from_euler_rates",
]

FRAMES = ("base", "body")


class RepresentationSingularityError(ValueError, ArithmeticError):
    """``T(phi)`` is singular: the angle rates are not determined by ``omega``."""


def _check_frame(frame) -> str:
    if frame not in FRAMES:
        raise ValueError(f"Expected frame 'base' or 'body', got {frame!r}")
    return frame


def euler_rate_matrix(seq: str, angles, frame: str = "base"):
    """``T(phi)`` with ``omega = T(phi) phi_dot`` for an Euler sequence or ``"RPY"``.

    ``frame="base"`` (default): omega in base-frame components,
    ``T = [e_a1, R_a1(phi1) e_a2, R_a1(phi1) R_a2(phi2) e_a3]``; ``frame="body"``: omega
    in the rotated frame, ``T_body = R(phi)^T T``. For ``"RPY"`` the columns belong to
    ``(roll_dot, pitch_dot, yaw_dot)`` (eq. 41). Numeric angles give a (3, 3) array, any
    sympy angle a sympy ``Matrix``.

    >>> b, g = sp.symbols("beta gamma")
    >>> euler_rate_matrix("RPY", [0, b, g])
    Matrix([
    [cos(beta)*cos(gamma), -sin(gamma), 0],
    [sin(gamma)*cos(beta),  cos(gamma), 0],
    [          -sin(beta),           0, 1]])
    >>> print(euler_rate_matrix("ZYZ", [0.0, 0.5, 0.0]).round(6))
    [[0.       0.       0.479426]
     [0.       1.       0.      ]
     [1.       0.       0.877583]]
    """
    seq = check_euler_sequence(seq)
    frame = _check_frame(frame)
    phi = check_vector3(angles, "angles")
    sym = isinstance(phi, list)
    axes, mphi = moving_axes(seq, phi)
    E = sp.eye(3) if sym else np.eye(3)
    e1, e2, e3 = (E[:, AXIS_INDEX[a]] for a in axes)
    R1, R2, R3 = (rot(a, p) for a, p in zip(axes, mphi))
    if frame == "base":
        cols = [e1, R1 @ e2, R1 @ R2 @ e3]
    else:
        cols = [R3.T @ R2.T @ e1, R3.T @ e2, e3]
    if seq == "RPY":  # moving ZYX has angles (yaw, pitch, roll)
        cols = cols[::-1]
    return sp.Matrix.hstack(*cols) if sym else np.column_stack(cols)


def euler_rate_determinant(seq: str, angles):
    """``det T(phi)`` (the same in the base and the body frame), closed form.

    ``-sin(phi2)`` for proper sequences, ``+cos(phi2)`` for XYZ, YZX, ZXY, ``-cos(phi2)``
    for XZY, YXZ, ZYX, ``cos(pitch)`` for RPY (erratum 25). Only the middle angle matters.
    Numeric angles give a float, any sympy angle a sympy expression.

    >>> euler_rate_determinant("RPY", sp.symbols("r p y"))
    cos(p)
    >>> euler_rate_determinant("ZYZ", sp.symbols("phi theta psi"))
    -sin(theta)
    >>> round(euler_rate_determinant("ZYX", [0.0, 0.0, 0.0]), 12)
    -1.0
    """
    seq = check_euler_sequence(seq)
    mid = check_vector3(angles, "angles")[1]
    cos, sin = (sp.cos, sp.sin) if isinstance(mid, sp.Basic) else (math.cos, math.sin)
    if seq == "RPY":
        return cos(mid)
    i, j, k = (AXIS_INDEX[a] for a in seq)
    if i == k:
        return -sin(mid)
    return cos(mid) if j == (i + 1) % 3 else -cos(mid)


@dataclass(frozen=True)
class EulerRateSingularity:
    """Where ``T(phi)`` of a sequence is singular, as returned by :func:`euler_rate_singularities`.

    Attributes
    ----------
    seq : str
        The sequence.
    angle_index : int
        Index of the angle that decides (always 1: the middle angle, pitch for RPY).
    angle_name : str
        ``"phi2"`` or ``"pitch"``.
    condition : str
        ``"sin(phi2) = 0"``, ``"cos(phi2) = 0"`` or ``"cos(pitch) = 0"``.
    values : tuple of float
        The singular values in (-pi, pi], repeated with ``period``.
    exact : tuple of sympy expressions
        The same values, exact (``0, pi`` or ``-pi/2, pi/2``).
    period : float
        ``2 pi``.
    """

    seq: str
    angle_index: int
    angle_name: str
    condition: str
    values: tuple[float, ...]
    exact: tuple[sp.Expr, ...]
    period: float = 2.0 * math.pi

    def contains(self, angle: float, tol: float = 1e-9) -> bool:
        """True if ``angle`` [rad] is within ``tol`` of a singular value (modulo the period).

        >>> euler_rate_singularities("RPY").contains(-3 * math.pi / 2)
        True
        """
        a = float(angle)
        return any(abs(math.remainder(a - v, self.period)) <= tol for v in self.values)


def euler_rate_singularities(seq: str) -> EulerRateSingularity:
    """Singular middle angles of ``T(phi)``: ``{0, pi}`` (proper), ``{-pi/2, pi/2}`` (Tait-Bryan, RPY).

    They are the zeros of :func:`euler_rate_determinant`, with period ``2 pi``.

    >>> s = euler_rate_singularities("ZYZ")
    >>> s.condition, s.exact
    ('sin(phi2) = 0', (0, pi))
    >>> euler_rate_singularities("RPY").exact
    (-pi/2, pi/2)
    """
    seq = check_euler_sequence(seq)
    name = "pitch" if seq == "RPY" else "phi2"
    if seq[0] == seq[2]:
        return EulerRateSingularity(
            seq, 1, name, f"sin({name}) = 0", (0.0, math.pi), (sp.Integer(0), sp.pi)
        )
    return EulerRateSingularity(
        seq, 1, name, f"cos({name}) = 0", (-math.pi / 2, math.pi / 2), (-sp.pi / 2, sp.pi / 2)
    )


def omega_from_euler_rates(seq: str, angles, rates, frame: str = "base"):
    """Angular velocity ``omega = T(phi) phi_dot`` [rad/s] (base frame unless ``frame="body"``).

    Numeric inputs give a (3,) array; any sympy input a sympy ``Matrix`` (3x1).

    >>> print(omega_from_euler_rates("RPY", [0.0, 0.0, 0.0], [1.0, 2.0, 3.0]))
    [1. 2. 3.]
    """
    T = euler_rate_matrix(seq, angles, frame)
    d = check_vector3(rates, "Euler-angle rates")
    if isinstance(T, sp.MatrixBase) or isinstance(d, list):
        return sp.Matrix(T) * sp.Matrix(exact_components(list(rates)))
    return T @ d


def euler_rates_from_omega(seq: str, angles, omega, frame: str = "base", tol: float = 1e-9):
    """Angle rates ``phi_dot = T(phi)^-1 omega`` [rad/s] for a given angular velocity.

    Raises :class:`RepresentationSingularityError` (a ``ValueError``) when
    ``|det T(phi)| < tol`` (numeric, or sympy without symbols) or ``det T(phi)``
    simplifies to zero.
    Symbolic inputs give ``adj(T) omega / det T``, simplified, valid where ``det T != 0``.

    >>> print(euler_rates_from_omega("ZYZ", [0.0, 0.5, 0.0], [0.0, 1.0, 0.0]).round(6))
    [0. 1. 0.]
    >>> euler_rates_from_omega("RPY", [0.0, math.pi / 2, 0.0], [0.0, 0.0, 1.0])
    ... # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    grader...RepresentationSingularityError: Expected angles away from a representation
    singularity of RPY (cos(pitch) = 0), got pitch = 1.5708 rad where det T = 6.12e-17: ...
    """
    det = euler_rate_determinant(seq, angles)
    T = euler_rate_matrix(seq, angles, frame)
    w = check_vector3(omega, "an angular velocity omega")
    info = euler_rate_singularities(seq)
    mid = check_vector3(angles, "angles")[1]
    if isinstance(T, sp.MatrixBase) or isinstance(w, list):
        det = sp.simplify(as_sympy(det))
        if not (det.is_zero or (det.is_number and abs(complex(det)) < tol)):
            T, w = sp.Matrix(T), sp.Matrix(exact_components(list(omega)))
            return (T.adjugate() * w / det).applyfunc(sp.simplify)
        shown = f"{info.angle_name} = {mid}"
        det_shown = "0"
    elif abs(det) >= tol:
        return np.linalg.solve(T, w)
    else:
        shown, det_shown = f"{info.angle_name} = {mid:.6g} rad", f"{det:.3g}"
    raise RepresentationSingularityError(
        f"Expected angles away from a representation singularity of {info.seq} "
        f"({info.condition}), got {shown} where det T = {det_shown}: "
        "the angle rates are not determined by omega there"
    )
