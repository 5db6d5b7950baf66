"""Statics and manipulability: joint torques from end-effector forces, the velocity and
force ellipsoids, the manipulability measure (section 8.3 of the notes; errata 26-28).

By virtual work (``tau^T dq = F^T dx`` with ``dx = J dq``)::

    tau = J^T F          torques with which the robot APPLIES the force F (eq. 51)
    tau = -J^T F_ext     torques that BALANCE an external force F_ext on the tip (erratum 26)

Ellipsoids, with the SVD ``J = U Sigma V^T`` (``J`` is m x n)::

    velocity  {v = J qdot : ||qdot|| = 1}:  v^T (J J^T)^{-1} v = 1    axes U, lengths sigma_i   (erratum 27)
    force     {F : ||J^T F|| = 1}:          F^T J J^T F = 1           axes U, lengths 1/sigma_i (erratum 28)

Along a singular direction (``sigma_i = 0``, a column of ``U`` in ``N(J^T)``) the
velocity ellipsoid is flat (length ``0``) and the force ellipsoid unbounded (length
``inf``): such forces are balanced by the structure with zero torque.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy

from .checks import check_matrix, check_sym_matrix, check_vector, is_symbolic

__all__ = [
    "Ellipsoid",
    "balancing_torques",
    "force_ellipsoid",
    "joint_torques",
    "manipulability",
    "null_space_forces",
    "velocity_ellipsoid",
]


def _transpose_times(J: Any, F: Any, sign: int) -> Any:
    if is_symbolic(J) or is_symbolic(F):
        a = check_sym_matrix("J", J)
        f = check_sym_matrix("F", F)
        if f.shape != (a.rows, 1):
            raise ValueError(f"Expected F with {a.rows} entries (rows of J), got shape {f.shape}")
        return sign * a.T * f
    a = check_matrix("J", J)
    f = check_vector("F", F, a.shape[0])
    return sign * (a.T @ f)


def joint_torques(J: Any, F: Any) -> Any:
    """Joint torques ``tau = J^T F`` (n,) with which the robot applies the wrench ``F`` (m,)
    at the end effector (eq. 51) [N m for revolute joints, N for prismatic ones].

    Sympy input gives an n x 1 sympy Matrix.

    >>> joint_torques([[0.0, -1.0], [2.0, 1.0]], [1.0, 2.0]).tolist()   # J^T F
    [4.0, 1.0]
    """
    return _transpose_times(J, F, 1)


def balancing_torques(J: Any, F_ext: Any) -> Any:
    """Joint torques ``tau = -J^T F_ext`` that keep the robot still against an external
    wrench ``F_ext`` acting on the end effector (erratum 26).

    >>> balancing_torques([[0.0, -1.0], [2.0, 1.0]], [1.0, 2.0]).tolist()
    [-4.0, -1.0]
    """
    return _transpose_times(J, F_ext, -1)


@dataclass(frozen=True)
class Ellipsoid:
    """Centred ellipsoid in task space given by principal axes and semi-axis lengths.

    Attributes
    ----------
    axes : ndarray, shape (m, m)
        Orthonormal columns ``u_i`` (left singular vectors of ``J``).
    lengths : ndarray, shape (m,)
        Semi-axis length along ``u_i``: ``0`` means flat, ``inf`` unbounded along ``u_i``.
    kind : str
        ``"velocity"`` or ``"force"``.
    """

    axes: np.ndarray
    lengths: np.ndarray
    kind: str

    def level(self, x: Any, atol: float = 1e-9) -> float:
        """``sum_i (u_i^T x / l_i)^2``: 1 on the surface, < 1 inside. An infinite length
        contributes 0; a zero length contributes 0 if ``|u_i^T x| <= atol`` else ``inf``."""
        c = self.axes.T @ check_vector("x", x, self.axes.shape[0])
        total = 0.0
        for ci, li in zip(c, self.lengths):
            if math.isinf(li):
                continue
            if li == 0:
                if abs(ci) > atol:
                    return math.inf
                continue
            total += (ci / li) ** 2
        return total

    @property
    def degenerate_axes(self) -> np.ndarray:
        """Columns of ``axes`` along singular directions (length 0 or inf), shape (m, k)."""
        bad = (self.lengths == 0) | np.isinf(self.lengths)
        return self.axes[:, bad]


def _svd(J: Any, rtol: float | None) -> tuple[np.ndarray, np.ndarray]:
    a = check_matrix("J", J)
    m, n = a.shape
    u, s, _ = np.linalg.svd(a, full_matrices=True)
    sig = np.zeros(m)
    sig[: s.size] = s
    tol = (max(m, n) * np.finfo(float).eps if rtol is None else rtol) * (s[0] if s.size else 0.0)
    sig[sig <= tol] = 0.0
    return u, sig


def velocity_ellipsoid(J: Any, *, rtol: float | None = None) -> Ellipsoid:
    """Velocity manipulability ellipsoid ``v^T (J J^T)^{-1} v = 1`` (eq. 52, erratum 27):
    the image ``{J qdot : ||qdot|| = 1}``; principal axes the left singular vectors of
    ``J``, semi-axes the singular values (descending; ``0`` below ``rtol sigma_max`` and
    for the ``m - n`` missing ones when ``m > n``).

    >>> e = velocity_ellipsoid([[2.0, 0.0], [0.0, 0.5]])
    >>> e.lengths.tolist(), np.abs(e.axes).tolist()
    ([2.0, 0.5], [[1.0, 0.0], [0.0, 1.0]])
    """
    u, sig = _svd(J, rtol)
    return Ellipsoid(u, sig, "velocity")


def force_ellipsoid(J: Any, *, rtol: float | None = None) -> Ellipsoid:
    """Force manipulability ellipsoid ``F^T J J^T F = 1`` (eq. 53, erratum 28): the forces
    needing unit joint torque ``||J^T F|| = 1``; same axes as :func:`velocity_ellipsoid`,
    semi-axes ``1 / sigma_i`` (``inf`` along singular directions, ``N(J^T)``).

    >>> force_ellipsoid([[2.0, 0.0], [0.0, 0.5]]).lengths.tolist()
    [0.5, 2.0]
    >>> force_ellipsoid([[1.0, 1.0], [0.0, 0.0]]).lengths.tolist()   # singular J
    [0.7071067811865475, inf]
    """
    u, sig = _svd(J, rtol)
    with np.errstate(divide="ignore"):
        lengths = np.where(sig > 0, 1.0 / np.where(sig > 0, sig, 1.0), np.inf)
    return Ellipsoid(u, lengths, "force")


def manipulability(J: Any, *, simplify: bool = False) -> Any:
    """Manipulability measure ``w = sqrt(det(J J^T))`` (= product of the singular values,
    = ``|det J|`` for square ``J``) for an m x n ``J`` with ``m <= n`` (erratum 22).

    Sympy input gives a sympy expression (``Abs(det J)`` when square).

    Raises
    ------
    ValueError
        If ``m > n``: then ``J J^T`` is always singular and ``w`` identically 0; use the
        task rows the arm controls (or ``sqrt(det(J^T J))`` explicitly).

    >>> round(manipulability([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]), 6)
    2.0
    >>> q2 = sympy.Symbol("q2", real=True)   # planar 2R, l1 = l2 = 1: w = |sin q2|
    >>> J = sympy.Matrix([[-sympy.sin(q2), -sympy.sin(q2)], [1 + sympy.cos(q2), sympy.cos(q2)]])
    >>> manipulability(J, simplify=True)
    Abs(sin(q2))
    """
    if is_symbolic(J):
        a = check_sym_matrix("J", J)
        m, n = a.shape
        if m > n:
            raise ValueError(f"Expected J with m <= n rows, got {m} x {n}: det(J J^T) = 0 always")
        w = sympy.Abs(a.det()) if m == n else sympy.sqrt((a * a.T).det())
        return sympy.simplify(w) if simplify else w
    a = check_matrix("J", J)
    m, n = a.shape
    if m > n:
        raise ValueError(f"Expected J with m <= n rows, got {m} x {n}: det(J J^T) = 0 always; "
                         "use the task rows the arm controls or sqrt(det(J^T J))")
    return float(np.prod(np.linalg.svd(a, compute_uv=False)))


def null_space_forces(J: Any, *, rtol: float | None = None) -> Any:
    """Orthonormal basis (m, k) of ``N(J^T)``: end-effector forces ``F`` with
    ``J^T F = 0``, balanced by the structure with zero joint torque (``k = m - rank J``).

    Sympy input gives a sympy Matrix whose columns span ``N(J^T)`` (not normalised).

    >>> np.round(null_space_forces([[1.0, 1.0], [0.0, 0.0]]), 6).tolist()
    [[0.0], [1.0]]
    """
    if is_symbolic(J):
        a = check_sym_matrix("J", J)
        basis = a.T.nullspace()
        return sympy.Matrix.hstack(*basis) if basis else sympy.zeros(a.rows, 0)
    u, sig = _svd(J, rtol)
    basis = u[:, sig == 0]
    for j in range(basis.shape[1]):                 # fix the sign: first large entry > 0
        col = basis[:, j]
        i = int(np.argmax(np.abs(col) > 1e-12))
        if col[i] < 0:
            basis[:, j] = -col
    return basis
