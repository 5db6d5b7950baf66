"""Pseudo-inverse, weighted pseudo-inverse and damped least squares (section 8.2 of
the notes; erratum 16), and the inversion of a Jacobian that must be regular
(:func:`check_invertible`, :func:`right_inverse_times`, :class:`SingularJacobianError`,
shared by :mod:`.control`, :mod:`.simulation` and :mod:`.ik_numeric`).

``J^+ = J^T (J J^T)^{-1}`` for full row rank and ``(J^T J)^{-1} J^T`` for full column
rank; numerically the SVD, with singular values at rounding level treated as zero.
Damped least squares ``dq = J^T (J J^T + lambda I)^{-1} v`` minimises
``||J dq - v||^2 + lambda ||dq||^2`` (``damping`` is lambda, as in eq. 49).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import sympy

from .checks import check_matrix, check_real, check_sym_matrix, is_symbolic

__all__ = ["SingularJacobianError", "check_invertible", "dls", "pinv", "right_inverse_times", "weighted_pinv"]


class SingularJacobianError(ArithmeticError):
    """A Jacobian is singular (or too ill-conditioned) where it must be inverted.

    ``q`` and ``jacobian`` are the configuration and the matrix where it happened, when
    the code that raised knows them (else ``None``).
    """

    def __init__(self, message: str, q: Any = None, jacobian: Any = None):
        super().__init__(message)
        self.q = q
        self.jacobian = jacobian


def check_invertible(J: Any, rcond: float = 1e-10) -> np.ndarray:
    """A finite square or redundant (rows <= columns) Jacobian as a float array, or
    :class:`SingularJacobianError` if ``sigma_min <= rcond sigma_max``.

    >>> check_invertible([[1.0, 0.0], [0.0, 0.0]])
    Traceback (most recent call last):
    ...
    grader.robotics.pseudoinverse.SingularJacobianError: Expected a non-singular Jacobian, got sigma_min/sigma_max = 0 <= rcond = 1e-10
    """
    arr = np.asarray(J, dtype=float)
    if arr.ndim != 2 or not np.all(np.isfinite(arr)):
        raise ValueError(f"Expected a finite 2-D Jacobian matrix, got {J!r}")
    m, n = arr.shape
    if m > n:
        raise ValueError(f"Expected a square or redundant Jacobian (rows <= columns), got shape {arr.shape}")
    sv = np.linalg.svd(arr, compute_uv=False)
    if sv[0] == 0 or sv[-1] <= rcond * sv[0]:
        ratio = 0.0 if sv[0] == 0 else sv[-1] / sv[0]
        raise SingularJacobianError(
            f"Expected a non-singular Jacobian, got sigma_min/sigma_max = {ratio:.3g} <= rcond = {rcond:g}",
            jacobian=arr)
    return arr


def right_inverse_times(J: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``J^-1 v`` for a square ``J``, ``J^# v = J^T (J J^T)^-1 v`` for a redundant one
    (full row rank, erratum 16), by solving rather than inverting.

    >>> right_inverse_times(np.array([[1.0, 1.0]]), np.array([2.0]))
    array([1., 1.])
    """
    if J.shape[0] == J.shape[1]:
        return np.linalg.solve(J, v)
    return J.T @ np.linalg.solve(J @ J.T, v)

def pinv(J: Any, *, rtol: float | None = None, simplify: bool = False) -> Any:
    """Moore-Penrose pseudo-inverse ``J^+`` (eq. 22, erratum 16).

    ``J^+ = J^T (J J^T)^{-1}`` for full row rank (m <= n), ``(J^T J)^{-1} J^T`` for full
    column rank (m >= n), ``V Sigma^+ U^T`` (singular values ``<= rtol sigma_max``
    dropped, default ``rtol = max(m, n) eps``) otherwise. Numeric input gives a numpy
    array computed through the SVD (the same matrix as the closed forms without
    squaring the condition number); a sympy Matrix gives a sympy Matrix from the closed
    forms (``simplify=True`` simplifies the entries).

    Examples
    --------
    >>> np.round(pinv([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]), 6).tolist()
    [[1.0, 0.0], [0.0, 0.5], [0.0, 0.0]]
    >>> pinv(sympy.Matrix([[1, 1]]))
    Matrix([
    [1/2],
    [1/2]])
    """
    if is_symbolic(J):
        a = check_sym_matrix("J", J)
        m, n = a.shape
        rank = a.rank()
        if rank == m:
            out = a.T * (a * a.T).inv()
        elif rank == n:
            out = (a.T * a).inv() * a.T
        else:
            out = a.pinv()
        return out.applyfunc(sympy.simplify) if simplify else out
    a = check_matrix("J", J)
    m, n = a.shape
    if a.size == 0:
        return np.zeros((n, m))
    u, s, vt = np.linalg.svd(a, full_matrices=False)
    tol = (max(m, n) * np.finfo(float).eps if rtol is None else rtol) * s[0]
    keep = s > tol
    return (vt[keep].T / s[keep]) @ u[:, keep].T


def dls(J: Any, v: Any, damping: float) -> Any:
    """Damped least-squares solution ``dq = J^T (J J^T + lambda I)^{-1} v`` (eq. 49).

    ``damping`` is ``lambda`` itself (not ``lambda^2``): ``dq`` minimises
    ``||J dq - v||^2 + lambda ||dq||^2`` and equals ``(J^T J + lambda I)^{-1} J^T v``;
    ``dq -> J^+ v`` as ``lambda -> 0``. ``v`` may be (m,) or (m, k). Numeric input is
    evaluated through the SVD, ``V diag(sigma_i / (sigma_i^2 + lambda)) U^T v`` (the same
    matrix, stable for rank-deficient ``J`` and tiny ``lambda``; singular values at
    rounding level, ``<= max(m, n) eps sigma_max``, count as zero as in :func:`pinv`).
    A sympy ``J`` (or a symbolic ``lambda``) gives a sympy Matrix.

    Examples
    --------
    >>> np.round(dls([[1.0, 1.0]], [2.0], 0.0), 6).tolist()   # = pinv: minimum norm
    [1.0, 1.0]
    >>> np.round(dls([[1.0, 1.0]], [2.0], 2.0), 6).tolist()   # 2 / (2 + 2) each
    [0.5, 0.5]
    """
    if is_symbolic(J) or is_symbolic(damping) or is_symbolic(v):
        a = check_sym_matrix("J", J)
        vv = check_sym_matrix("v", v)
        if vv.rows != a.rows:
            raise ValueError(f"Expected v with {a.rows} rows (rows of J), got shape {vv.shape}")
        return a.T * (a * a.T + damping * sympy.eye(a.rows)).inv() * vv
    a = check_matrix("J", J)
    lam = check_real("damping", damping)
    if lam < 0:
        raise ValueError(f"Expected damping lambda >= 0, got {damping!r}")
    vv = np.asarray(v, dtype=float)
    if vv.shape[:1] != (a.shape[0],) or vv.ndim > 2 or not np.all(np.isfinite(vv)):
        raise ValueError(f"Expected a finite v of shape ({a.shape[0]},) or ({a.shape[0]}, k), "
                         f"got shape {vv.shape}")
    if lam == 0 and np.linalg.matrix_rank(a) < a.shape[0]:
        raise ValueError("Expected J of full row rank for damping = 0 (J J^T is singular); "
                         "use damping > 0 or pinv")
    # same matrix through the SVD J = U S V^T: J^T (J J^T + lambda I)^{-1} = V S (S^2 + lambda)^{-1} U^T
    u, sv, vt = np.linalg.svd(a, full_matrices=False)
    if sv.size:                                     # rounding-level sigmas are zeros (as in pinv)
        sv = np.where(sv > max(a.shape) * np.finfo(float).eps * sv[0], sv, 0.0)
    gain = sv / (sv**2 + lam)
    coeff = u.T @ vv
    return vt.T @ (gain[:, None] * coeff if coeff.ndim == 2 else gain * coeff)


def weighted_pinv(J: Any, W: Any) -> np.ndarray:
    """Weighted pseudo-inverse ``J_W^+ = W^{-1} J^T (J W^{-1} J^T)^{-1}`` for full row rank
    ``J`` (m x n) and symmetric positive definite ``W`` (n x n): ``dq = J_W^+ v`` is the
    solution of ``J dq = v`` with least ``dq^T W dq``.

    >>> np.round(weighted_pinv([[1.0, 1.0]], np.diag([1.0, 3.0])), 6).tolist()
    [[0.75], [0.25]]
    """
    a = check_matrix("J", J)
    w = check_matrix("W", W)
    m, n = a.shape
    if w.shape != (n, n) or not np.allclose(w, w.T) or np.any(np.linalg.eigvalsh(w) <= 0):
        raise ValueError(f"Expected a symmetric positive definite W of shape ({n}, {n}), "
                         f"got {w.tolist()}")
    if np.linalg.matrix_rank(a) < m:
        raise ValueError(f"Expected J of full row rank {m}, got rank {np.linalg.matrix_rank(a)}")
    wi_jt = np.linalg.solve(w, a.T)
    return wi_jt @ np.linalg.inv(a @ wi_jt)
