"""Linear differential kinematics: task velocities and accelerations (section 7.1 of
the notes, eqs. 30-34).

::

    r_dot  = J(q) q_dot                                  (eq. 30)
    r_ddot = J(q) q_ddot + J_dot(q, q_dot) q_dot         (eq. 34)

For a geometric Jacobian the task vector is the twist ``(v, omega)`` of the
end-effector [m/s, rad/s] and its derivative ``(a, omega_dot)`` [m/s^2, rad/s^2].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from .checks import check_column, check_symbols
from .dh import DHTable
from .jacobians import (
    analytic_jacobian,
    geometric_jacobian,
    geometric_jacobian_derivative,
    jacobian_derivative,
    joint_rate_symbols,
)

__all__ = [
    "end_effector_acceleration",
    "end_effector_twist",
    "joint_acceleration_symbols",
    "task_acceleration",
    "task_derivatives",
    "task_velocity",
]


def _pair(J, x, name):
    if isinstance(J, sp.MatrixBase) or isinstance(x, sp.MatrixBase) or any(
            isinstance(v, sp.Basic) for v in np.asarray(x, dtype=object).reshape(-1)):
        Jm, xm = sp.Matrix(J), sp.Matrix(np.asarray(x, dtype=object).reshape(-1).tolist())
        if Jm.shape[1] != xm.shape[0]:
            raise ValueError(f"Expected {name} of length {Jm.shape[1]}, got {xm.shape[0]}")
        return Jm, xm, True
    Jm, xm = np.asarray(J, dtype=float), np.asarray(x, dtype=float).reshape(-1)
    if Jm.ndim != 2 or Jm.shape[1] != xm.shape[0]:
        raise ValueError(f"Expected {name} of length {Jm.shape[1] if Jm.ndim == 2 else '?'}, got {xm.shape[0]}")
    return Jm, xm, False


def task_velocity(J, qdot):
    """``r_dot = J q_dot`` (eq. 30): numpy (m,) for numeric input, sympy column otherwise.

    >>> task_velocity(np.array([[1.0, 2.0], [0.0, 1.0]]), [1.0, 1.0])
    array([3., 1.])
    """
    Jm, qd, sym = _pair(J, qdot, "q_dot")
    return (Jm * qd).applyfunc(sp.expand) if sym else Jm @ qd


def task_acceleration(J, Jdot, qdot, qddot):
    """``r_ddot = J q_ddot + J_dot q_dot`` (eq. 34).

    >>> task_acceleration(np.eye(2), np.array([[0.0, 1.0], [0.0, 0.0]]), [0.0, 2.0], [1.0, 0.0])
    array([3., 0.])
    """
    Jm, qdd, sym = _pair(J, qddot, "q_ddot")
    Jd, qd, sym2 = _pair(Jdot, qdot, "q_dot")
    if tuple(Jd.shape) != tuple(Jm.shape):
        raise ValueError(f"Expected J_dot of the shape of J {tuple(Jm.shape)}, got {tuple(Jd.shape)}")
    if sym or sym2:
        return (sp.Matrix(Jm) * sp.Matrix(qdd) + sp.Matrix(Jd) * sp.Matrix(qd)).applyfunc(sp.expand)
    return Jm @ qdd + Jd @ qd


def joint_acceleration_symbols(q_symbols: Sequence[sp.Symbol]) -> tuple[sp.Symbol, ...]:
    """Joint-acceleration symbols ``ddq1, ddq2, ...`` (real).

    >>> joint_acceleration_symbols(sp.symbols("q1 q2"))
    (ddq1, ddq2)
    """
    return tuple(sp.Symbol(f"dd{s.name}", real=True) for s in check_symbols(q_symbols))


def task_derivatives(r, q_symbols, qdot_symbols=None, qddot_symbols=None):
    """Symbolic ``(r_dot, r_ddot)`` of a task vector ``r(q)`` along a joint motion.

    ``r_dot = J q_dot``, ``r_ddot = J q_ddot + J_dot q_dot`` with ``J = dr/dq``;
    rate symbols default to ``dq_i`` and ``ddq_i``; joint symbols are matched to those of
    ``r`` by name, as in :func:`.jacobians.analytic_jacobian`.

    >>> q = sp.Symbol("q")
    >>> rd, rdd = task_derivatives([sp.cos(q)], [q])
    >>> rd[0], rdd[0]
    (-dq*sin(q), -ddq*sin(q) - dq**2*cos(q))
    """
    r = check_column(r)
    qs = check_symbols(q_symbols, like=r)
    qd = joint_rate_symbols(qs) if qdot_symbols is None else check_symbols(qdot_symbols, "joint-rate symbols")
    qdd = joint_acceleration_symbols(qs) if qddot_symbols is None else check_symbols(qddot_symbols, "acceleration symbols")
    if not len(qs) == len(qd) == len(qdd):
        raise ValueError(f"Expected {len(qs)} rate and acceleration symbols, got {len(qd)} and {len(qdd)}")
    J = analytic_jacobian(r, qs)
    Jd = jacobian_derivative(J, qs, qd)
    return task_velocity(J, sp.Matrix(qd)), task_acceleration(J, Jd, sp.Matrix(qd), sp.Matrix(qdd))


def end_effector_twist(table: DHTable, q, qdot, *, frame: int | None = None, point=None) -> np.ndarray:
    """End-effector twist ``(v, omega) = J(q) q_dot`` (6,), numeric, base frame unless
    ``frame`` is given; ``point`` in frame n as in :func:`.jacobians.geometric_jacobian`.

    >>> from grader.robotics.robots import planar_2r
    >>> np.round(end_effector_twist(planar_2r(1, 1), [0, 0], [1, 0]), 6)
    array([0., 2., 0., 0., 0., 1.])
    """
    J = geometric_jacobian(table, np.asarray(q, dtype=float), frame=frame, point=point)
    return task_velocity(J, qdot)


def end_effector_acceleration(table: DHTable, q, qdot, qddot, *, point=None) -> np.ndarray:
    """End-effector ``(a, omega_dot) = J q_ddot + J_dot q_dot`` (6,), numeric, base frame.

    >>> from grader.robotics.robots import planar_2r
    >>> np.round(end_effector_acceleration(planar_2r(1, 1), [0, 0], [1, 0], [0, 0]), 6)
    array([-2.,  0.,  0.,  0.,  0.,  0.])
    """
    q = np.asarray(q, dtype=float)
    J = geometric_jacobian(table, q, point=point)
    Jd = geometric_jacobian_derivative(table, q, qdot, point=point)
    return task_acceleration(J, Jd, qdot, qddot)
