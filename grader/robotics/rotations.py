"""Rotation matrices and their parametrisations: elementary rotations, skew matrices,
Euler/RPY angles and axis-angle (sections 7.2-7.4 and 10.4 of the notes, errata 24, 41, 42).

Conventions (``docs/design.md``), angles in radians:

- ``rot_x(a)``, ``rot_y(a)``, ``rot_z(a)`` rotate *by* ``a`` about a coordinate axis
  (``Rz(a) = [[c, -s, 0], [s, c, 0], [0, 0, 1]]``).
- An Euler sequence is named by the axes of the **moving** frame:
  ``"ZYX"`` means ``R = Rz(phi1) Ry(phi2) Rx(phi3)``. The 12 sequences are the 6 proper
  ones (first axis = last axis: ZYZ, ZXZ, XYX, XZX, YXY, YZY) and the 6 Tait-Bryan ones
  (XYZ, XZY, YXZ, YZX, ZXY, ZYX). Names must be upper case (some libraries use lower
  case for *fixed* axes, so lower case is refused rather than guessed).
- ``"RPY"``: angles ``(roll, pitch, yaw)`` about the **fixed** x, y, z axes,
  ``R = Rz(yaw) Ry(pitch) Rx(roll)``, i.e. moving ``"ZYX"`` with angles (yaw, pitch, roll).
- Numeric inputs give numpy arrays; any sympy input gives a sympy ``Matrix``.

Inverse conversions (:func:`euler_from_matrix`, :func:`axis_angle_from_matrix`) return *all*
solutions with a flag for the singular cases, see :class:`EulerSolutions` and
:class:`AxisAngleSolutions`. Elementary rotations and sequence names come from
:mod:`.elementary_rotations`; the angular-velocity maps ``omega = T(phi) phi_dot`` live
in :mod:`.angular_rates`. Both are re-exported here.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from .angular_rates import (
    EulerRateSingularity,
    RepresentationSingularityError,
    euler_rate_determinant,
    euler_rate_matrix,
    euler_rate_singularities,
    euler_rates_from_omega,
    omega_from_euler_rates,
)
from .elementary_rotations import (
    AXIS_INDEX,
    EULER_SEQUENCES,
    as_sympy,
    check_angle,
    check_euler_sequence,
    check_vector3,
    exact_components,
    moving_axes,
    rot,
    rot_x,
    rot_y,
    rot_z,
)
from .solutions import Solutions

__all__ = [
    "EULER_SEQUENCES",
    "AxisAngleSolutions",
    "EulerSolutions",
    "axis_angle_from_matrix",
    "check_euler_sequence",
    "check_rotation",
    "euler_from_matrix",
    "is_rotation",
    "matrix_from_axis_angle",
    "matrix_from_euler",
    "matrix_from_rpy",
    "rot",
    "rot_angle_between",
    "rot_x",
    "rot_y",
    "rot_z",
    "rpy_from_matrix",
    "skew",
    "unskew",
]
# Re-exported from .angular_rates (which imports only .elementary_rotations, not this module).
__all__ += [
    "EulerRateSingularity",
    "RepresentationSingularityError",
    "euler_rate_determinant",
    "euler_rate_matrix",
    "euler_rate_singularities",
    "euler_rates_from_omega",
    "omega_from_euler_rates",
]

def skew(w):
    """Skew-symmetric matrix ``S(w)`` with ``S(w) v = w x v`` (eq. 36).

    ``S(w) = [[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]]``; numeric (3,) -> (3, 3) array,
    any sympy component -> sympy ``Matrix``.

    >>> print(skew([1.0, 2.0, 3.0]))
    [[ 0. -3.  2.]
     [ 3.  0. -1.]
     [-2.  1.  0.]]
    """
    w = check_vector3(w, "a vector w")
    M = sp.zeros(3, 3) if isinstance(w, list) else np.zeros((3, 3))
    M[0, 1], M[0, 2], M[1, 2] = -w[2], w[1], -w[0]
    M[1, 0], M[2, 0], M[2, 1] = w[2], -w[1], w[0]
    return M


def unskew(S, tol: float = 1e-9):
    """Vector ``w`` of a skew-symmetric matrix, ``S = S(w)`` ("vee"): ``w = (S32, S13, S21)``.

    Numeric ``S`` must satisfy ``max|S + S^T| <= tol`` (the antisymmetric part is used);
    a sympy ``S`` must have ``S + S^T`` simplify to zero and gives a sympy ``Matrix`` (3x1).

    >>> print(unskew(skew([1.0, 2.0, 3.0])))
    [1. 2. 3.]
    >>> unskew(np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: Expected a skew-symmetric 3x3 matrix (S + S^T = 0 within 1e-09), got max|S + S^T| = 2
    """
    if isinstance(S, sp.MatrixBase):
        if S.shape != (3, 3):
            raise ValueError(f"Expected a skew-symmetric 3x3 matrix, got shape {S.shape}")
        if any(sp.simplify(S[i, j] + S[j, i]) != 0 for i in range(3) for j in range(i, 3)):
            raise ValueError(f"Expected a skew-symmetric 3x3 matrix (S + S^T = 0), got {S}")
        return sp.Matrix([S[2, 1], S[0, 2], S[1, 0]])
    A = np.asarray(S, dtype=float)
    if A.shape != (3, 3):
        raise ValueError(f"Expected a skew-symmetric 3x3 matrix, got shape {A.shape}")
    err = float(np.max(np.abs(A + A.T)))
    if not err <= tol:
        raise ValueError(
            f"Expected a skew-symmetric 3x3 matrix (S + S^T = 0 within {tol:g}), "
            f"got max|S + S^T| = {err:.3g}"
        )
    return 0.5 * np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]])


# ------------------------------------------------------------------ rotation checks
def _numeric_matrix(R) -> np.ndarray:
    if isinstance(R, sp.MatrixBase):
        if R.free_symbols:
            names = ", ".join(sorted(map(str, R.free_symbols)))
            raise ValueError(f"Expected a numeric rotation matrix, got a symbolic one (symbols {names})")
        R = R.evalf()
    try:
        A = np.array(R, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a numeric 3x3 rotation matrix, got {R!r}") from None
    if A.shape != (3, 3):
        raise ValueError(f"Expected a 3x3 rotation matrix, got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError(f"Expected a 3x3 rotation matrix with finite entries, got {A.tolist()}")
    return A


def _rotation_defects(A: np.ndarray) -> tuple[float, float]:
    return float(np.max(np.abs(A.T @ A - np.eye(3)))), float(np.linalg.det(A))


def is_rotation(R, tol: float = 1e-6) -> bool:
    """True if ``R`` is 3x3 with ``max|R^T R - I| <= tol`` and ``|det R - 1| <= tol``.

    >>> is_rotation(rot_z(0.3)), is_rotation(np.diag([1.0, 1.0, -1.0])), is_rotation(np.eye(2))
    (True, False, False)
    """
    try:
        A = _numeric_matrix(R)
    except ValueError:
        return False
    orth, det = _rotation_defects(A)
    return orth <= tol and abs(det - 1.0) <= tol


def check_rotation(R, tol: float = 1e-6) -> np.ndarray:
    """Validate a rotation matrix and return it as a float (3, 3) array.

    Raises ``ValueError`` unless ``max|R^T R - I| <= tol`` and ``|det R - 1| <= tol``.
    Numeric sympy matrices (e.g. with ``sqrt(2)/2``) are accepted.

    >>> check_rotation(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    ValueError: Expected a rotation matrix (R^T R = I and det R = +1 within tol=1e-06),
    got max|R^T R - I| = 3 and det R = 8
    """
    A = _numeric_matrix(R)
    orth, det = _rotation_defects(A)
    if not (orth <= tol and abs(det - 1.0) <= tol):
        hint = " (a reflection: det R = -1)" if orth <= tol else ""
        raise ValueError(
            f"Expected a rotation matrix (R^T R = I and det R = +1 within tol={tol:g}), "
            f"got max|R^T R - I| = {orth:.3g} and det R = {det:.3g}{hint}"
        )
    return A


def _as_rotation(R, tol: float) -> np.ndarray:
    """check_rotation, then the nearest exact rotation (polar factor) if R is slightly off."""
    A = check_rotation(R, tol)
    if _rotation_defects(A)[0] > 1e-13:
        U, _, Vt = np.linalg.svd(A)
        A = U @ Vt
    return A


def _angle_about(M: np.ndarray, i: int) -> float:
    """Best-fit angle of ``M`` as a rotation about axis ``i``."""
    p, q = (i + 1) % 3, (i + 2) % 3
    return math.atan2(M[q, p] - M[p, q], M[p, p] + M[q, q])


def _wrap(a: float) -> float:
    """Angle in (-pi, pi]."""
    return math.pi - (math.pi - a) % (2.0 * math.pi)


# ------------------------------------------------------------------------ Euler / RPY
def matrix_from_euler(seq: str, angles):
    """Rotation matrix of Euler angles ``(phi1, phi2, phi3)`` of a moving-axis sequence.

    ``R = R_a1(phi1) R_a2(phi2) R_a3(phi3)`` for ``seq = "a1a2a3"`` (e.g. ``"ZYZ"``); for
    ``seq = "RPY"`` the angles are ``(roll, pitch, yaw)`` and ``R = Rz(yaw) Ry(pitch) Rx(roll)``.
    Numeric angles give a (3, 3) array; any sympy angle gives a sympy ``Matrix``.

    >>> R = matrix_from_euler("ZYZ", [0.1, 0.2, 0.3])
    >>> bool(np.allclose(R, rot_z(0.1) @ rot_y(0.2) @ rot_z(0.3)))
    True
    >>> bool(np.allclose(matrix_from_euler("RPY", [0.1, 0.2, 0.3]), matrix_from_euler("ZYX", [0.3, 0.2, 0.1])))
    True
    """
    seq = check_euler_sequence(seq)
    axes, phi = moving_axes(seq, check_vector3(angles, "angles"))
    R1, R2, R3 = (rot(a, p) for a, p in zip(axes, phi))
    return R1 * R2 * R3 if isinstance(R1, sp.MatrixBase) else R1 @ R2 @ R3


def matrix_from_rpy(roll, pitch, yaw):
    """``R = Rz(yaw) Ry(pitch) Rx(roll)``: roll, pitch, yaw [rad] about the fixed x, y, z axes.

    >>> print(matrix_from_rpy(0.0, 0.0, math.pi / 2).round(6) + 0.0)
    [[ 0. -1.  0.]
     [ 1.  0.  0.]
     [ 0.  0.  1.]]
    """
    return matrix_from_euler("RPY", [roll, pitch, yaw])


class EulerSolutions(Solutions):
    """All Euler (or RPY) angles of one rotation matrix, as returned by :func:`euler_from_matrix`:
    a :class:`~.solutions.Solutions` (a tuple of the solutions) with the attributes below.

    Attributes
    ----------
    seq : str
        The sequence, e.g. ``"ZYZ"`` or ``"RPY"``; angles are in the order of
        :func:`matrix_from_euler` (``(roll, pitch, yaw)`` for ``"RPY"``), radians in (-pi, pi].
    solutions : tuple of (3,) arrays
        Regular case: two distinct solutions. The first has the middle angle in [0, pi]
        (proper sequences) or [-pi/2, pi/2] (Tait-Bryan, RPY); the second is
        ``(phi1 + pi, -phi2, phi3 + pi)`` (proper) or ``(phi1 + pi, pi - phi2, phi3 + pi)``
        (Tait-Bryan), wrapped. Singular case: one representative, with third angle 0.
    singular : bool
        True when the middle angle is at a singularity (0 or pi for proper sequences,
        +-pi/2 for Tait-Bryan/RPY); then only ``angles[0] + sign * angles[2]`` is
        determined and every ``(value - sign*t, phi2, t)`` gives the same matrix.
    sign : int
        The ``sign`` above (+1 or -1); 0 when not singular.
    value : float or None
        ``angles[0] + sign * angles[2]`` (wrapped) when singular, else None.
    """

    seq: str
    singular: bool
    sign: int
    value: float | None

    def __new__(cls, seq: str, solutions, singular: bool, sign: int = 0, value: float | None = None):
        self = super().__new__(cls, solutions)
        for name, v in (("seq", seq), ("singular", singular), ("sign", sign), ("value", value)):
            object.__setattr__(self, name, v)
        return self

    def __getnewargs__(self):
        return (self.seq, tuple(self), self.singular, self.sign, self.value)

    def __repr__(self) -> str:
        return (f"EulerSolutions(seq={self.seq!r}, solutions={tuple(self)!r}, singular={self.singular!r}, "
                f"sign={self.sign!r}, value={self.value!r})")


def euler_from_matrix(seq: str, R, tol: float = 1e-9, rot_tol: float = 1e-6) -> EulerSolutions:
    """Euler (or RPY) angles of a rotation matrix: both solutions, singularity detected.

    Inverse of :func:`matrix_from_euler`. The middle angle comes from row ``a1`` of ``R``
    (``phi2 = atan2(+-R[a1,a3], hypot(...))`` for Tait-Bryan, ``atan2(hypot(...), R[a1,a1])``
    for proper sequences), the first from column ``a3``, the last from
    ``R_a2(phi2)^T R_a1(phi1)^T R``. Singular when ``|cos phi2|`` (Tait-Bryan) or
    ``|sin phi2|`` (proper) is below ``tol``; then phi2 is snapped to the singular value.
    ``R`` must be a rotation within ``rot_tol`` (see :func:`check_rotation`).

    >>> sol = euler_from_matrix("ZYZ", matrix_from_euler("ZYZ", [0.1, 0.2, 0.3]))
    >>> [s.round(6).tolist() for s in sol.solutions], sol.singular
    ([[0.1, 0.2, 0.3], [-3.041593, -0.2, -2.841593]], False)
    >>> sol = rpy_from_matrix(matrix_from_rpy(0.4, math.pi / 2, 0.1))   # roll - yaw is determined
    >>> sol.singular, sol.sign, round(sol.value, 6), sol.first.round(6).tolist()
    (True, -1, 0.3, [0.3, 1.570796, 0.0])
    """
    seq = check_euler_sequence(seq)
    A = _as_rotation(R, rot_tol)
    axes, _ = moving_axes(seq, [0, 0, 0])
    i, j, k = (AXIS_INDEX[c] for c in axes)
    if i == k:  # proper: R[i, i] = cos(phi2)
        m = 3 - i - j
        c2, s2 = A[i, i], math.hypot(A[i, j], A[i, m])
        singular = s2 < tol
    else:  # Tait-Bryan: R[i, k] = eps sin(phi2), eps = sign of the permutation (i, j, k)
        eps = 1 if j == (i + 1) % 3 else -1
        c2, s2 = math.hypot(A[i, i], A[i, j]), eps * A[i, k]
        singular = c2 < tol
    phi2 = math.atan2(s2, c2)
    if singular:
        phi2 = math.copysign(math.pi / 2, s2) if i != k else (0.0 if c2 > 0 else math.pi)
        # R = R_i(phi1 + sign*phi3) R_j(phi2): R_j(phi2) e_k = sign e_i
        sign = int(round(float(rot(axes[1], phi2)[:, k] @ np.eye(3)[i])))
        psi = _angle_about(A @ rot(axes[1], phi2).T, i)
        if seq == "RPY":  # phi1 = yaw, phi3 = roll; representative with yaw = 0
            sols = (np.array([_wrap(sign * psi), phi2, 0.0]),)
        else:
            sols = (np.array([_wrap(psi), phi2, 0.0]),)
        return _solutions(seq, sols, True, sign, float(sols[0][0]))
    p, q = (i + 1) % 3, (i + 2) % 3
    u = rot(axes[1], phi2)[:, k]  # column a3 of R = R_i(phi1) u
    phi1 = math.atan2(A[q, k], A[p, k]) - math.atan2(u[q], u[p])
    M = rot(axes[1], phi2).T @ rot(axes[0], phi1).T @ A
    phi3 = _angle_about(M, k)
    other2 = -phi2 if i == k else math.pi - phi2
    sols = [(phi1, phi2, phi3), (phi1 + math.pi, other2, phi3 + math.pi)]
    sols = [np.array([_wrap(a) for a in s]) for s in sols]
    if seq == "RPY":
        sols = [s[::-1].copy() for s in sols]
    return _solutions(seq, tuple(sols), False, 0, None)


def _solutions(seq, sols, singular, sign, value) -> EulerSolutions:
    for s in sols:
        s.setflags(write=False)
    return EulerSolutions(seq, sols, singular, sign, value)


def rpy_from_matrix(R, tol: float = 1e-9, rot_tol: float = 1e-6) -> EulerSolutions:
    """RPY angles ``(roll, pitch, yaw)`` of ``R = Rz(yaw) Ry(pitch) Rx(roll)``, both solutions.

    Same as ``euler_from_matrix("RPY", R)``. At ``pitch = +-pi/2`` only ``roll -+ yaw`` is
    determined (``sign = -+1``); the representative has ``yaw = 0``.

    >>> [s.round(6).tolist() for s in rpy_from_matrix(matrix_from_rpy(0.1, 0.2, 0.3)).solutions]
    [[0.1, 0.2, 0.3], [-3.041593, 2.941593, -2.841593]]
    """
    return euler_from_matrix("RPY", R, tol=tol, rot_tol=rot_tol)


# -------------------------------------------------------------------------- axis-angle
def matrix_from_axis_angle(axis, angle):
    """Rodrigues' formula: rotation by ``angle`` [rad] about the unit vector ``r = axis/|axis|``.

    ``R = cos(t) I + (1 - cos(t)) r r^T + sin(t) S(r)`` ``= I + sin(t) S(r) + (1 - cos(t)) S(r)^2``.
    The axis is normalised; a zero axis is refused. Any sympy input gives a sympy ``Matrix``.

    >>> print(matrix_from_axis_angle([0, 0, 2], math.pi / 2).round(6) + 0.0)
    [[ 0. -1.  0.]
     [ 1.  0.  0.]
     [ 0.  0.  1.]]
    >>> matrix_from_axis_angle([1, 1, 0], sp.pi)
    Matrix([
    [0, 1,  0],
    [1, 0,  0],
    [0, 0, -1]])
    """
    r = check_vector3(axis, "a rotation axis")
    t = check_angle(angle)
    if isinstance(r, list) or isinstance(t, sp.Basic):
        r = sp.Matrix(exact_components(list(axis)))
        n2 = sp.simplify(r.dot(r))
        if n2.is_zero:
            raise ValueError(f"Expected a non-zero rotation axis, got {list(r)}")
        r = (r / sp.sqrt(n2)).applyfunc(sp.simplify)
        t = as_sympy(t)
        return sp.cos(t) * sp.eye(3) + (1 - sp.cos(t)) * r * r.T + sp.sin(t) * skew(r)
    n = float(np.linalg.norm(r))
    if not n > 1e-12:
        raise ValueError(
            f"Expected a non-zero rotation axis, got {r.tolist()} (a zero vector has no direction)"
        )
    r = r / n
    K = skew(r)
    return np.eye(3) + math.sin(t) * K + (1.0 - math.cos(t)) * (K @ K)


class AxisAngleSolutions(Solutions):
    """All axis-angle pairs ``(r, theta)`` of one rotation, as returned by
    :func:`axis_angle_from_matrix`: a :class:`~.solutions.Solutions` (a tuple of the pairs)
    with the attributes below.

    Attributes
    ----------
    solutions : tuple of (axis (3,) unit array, angle float)
        ``0 < theta < pi``: ``((r, theta), (-r, -theta))`` with theta in (0, pi).
        ``theta = pi`` (``half_turn``): ``((r, pi), (-r, pi))``, both valid; r has its first
        non-zero component positive. ``theta = 0`` (``not axis_defined``): ``((e_z, 0.0),)``,
        any axis is valid.
    axis_defined : bool
        False for the identity (theta = 0).
    half_turn : bool
        True for theta = pi.
    """

    axis_defined: bool
    half_turn: bool

    def __new__(cls, solutions, axis_defined: bool, half_turn: bool):
        self = super().__new__(cls, solutions)
        object.__setattr__(self, "axis_defined", axis_defined)
        object.__setattr__(self, "half_turn", half_turn)
        return self

    def __getnewargs__(self):
        return (tuple(self), self.axis_defined, self.half_turn)

    def __repr__(self) -> str:
        return (f"AxisAngleSolutions(solutions={tuple(self)!r}, axis_defined={self.axis_defined!r}, "
                f"half_turn={self.half_turn!r})")

    @property
    def axis(self) -> np.ndarray:
        """Axis of the first solution (unit vector)."""
        return self.solutions[0][0]

    @property
    def angle(self) -> float:
        """Angle of the first solution, in [0, pi]."""
        return self.solutions[0][1]

    @property
    def rotation_vector(self) -> np.ndarray:
        """``theta r`` of the first solution (the vector whose skew matrix exponentiates to R)."""
        return self.angle * self.axis


def _rotation_angle(A: np.ndarray) -> float:
    """theta in [0, pi] from atan2(|vee(R - R^T)|/2, (tr R - 1)/2): accurate for every theta."""
    v = np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]])
    return math.atan2(0.5 * float(np.linalg.norm(v)), 0.5 * (np.trace(A) - 1.0))


def axis_angle_from_matrix(R, tol: float = 1e-9, rot_tol: float = 1e-6) -> AxisAngleSolutions:
    """Axis-angle pairs of a rotation matrix (inverse of :func:`matrix_from_axis_angle`).

    ``theta = atan2(|v|/2, (tr R - 1)/2)`` with ``v = vee(R - R^T) = 2 sin(theta) r``.
    For ``theta <= pi/2`` the axis is ``v/|v|``; beyond, it is a column of
    ``(R + R^T)/2 - cos(theta) I = (1 - cos(theta)) r r^T`` (``(R + I)/2 = r r^T`` at
    theta = pi), with the sign of ``v``. ``theta < tol`` is the identity (axis undefined),
    ``pi - theta < tol`` a half turn (theta snapped to pi). See :class:`AxisAngleSolutions`.

    >>> aa = axis_angle_from_matrix(matrix_from_axis_angle([1, 2, 2], 0.5))
    >>> (aa.axis * 3).round(6).tolist(), round(aa.angle, 6), aa.solutions[1][1]
    ([1.0, 2.0, 2.0], 0.5, -0.5)
    >>> aa = axis_angle_from_matrix(np.diag([-1.0, -1.0, 1.0]))
    >>> aa.half_turn, [(r.tolist(), t) for r, t in aa.solutions]
    (True, [([0.0, 0.0, 1.0], 3.141592653589793), ([0.0, 0.0, -1.0], 3.141592653589793)])
    """
    A = _as_rotation(R, rot_tol)
    theta = _rotation_angle(A)
    if theta < tol:
        z = np.array([0.0, 0.0, 1.0])
        z.setflags(write=False)
        return AxisAngleSolutions(((z, 0.0),), axis_defined=False, half_turn=False)
    v = np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]])
    if theta <= math.pi / 2:
        r = v / np.linalg.norm(v)
    else:
        B = 0.5 * (A + A.T) - math.cos(theta) * np.eye(3)
        col = B[:, int(np.argmax(np.diag(B)))]
        r = col / np.linalg.norm(col)
    half_turn = math.pi - theta < tol
    if half_turn:
        theta = math.pi
        lead = r[np.flatnonzero(np.abs(r) > 1e-9)[0]]
        r = r if lead > 0 else 0.0 - r
        sols = ((r, theta), (0.0 - r, theta))
    else:
        r = r if r @ v >= 0 else 0.0 - r
        sols = ((r, theta), (0.0 - r, -theta))
    for axis, _ in sols:
        axis.setflags(write=False)
    return AxisAngleSolutions(sols, axis_defined=True, half_turn=half_turn)


def rot_angle_between(R1, R2, rot_tol: float = 1e-6) -> float:
    """Angle [rad, in [0, pi]] of the relative rotation ``R1^T R2`` (geodesic distance).

    >>> round(rot_angle_between(rot_z(0.2), rot_z(0.5)), 12)
    0.3
    """
    A = check_rotation(R1, rot_tol).T @ check_rotation(R2, rot_tol)
    return _rotation_angle(A)
