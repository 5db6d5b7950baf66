"""Closed-loop simulation of kinematic control laws with a fixed-step RK4 integrator.

A robot is given by its numeric forward kinematics ``f(q) -> p`` (shape ``(m,)``) and
Jacobian ``J(q) -> (m, n)``; references are callables of time. The simulators integrate
the laws of :mod:`.control`:

- :func:`simulate_joint_control`: ``q_dot = q_dot_d + K (q_d - q)``;
- :func:`simulate_kinematic_control`: ``q_dot = J^-1 (p_dot_d - S(w) e + K e)``,
  ``e = p_d - f(q)``, with ``K`` constant or a callable ``K(t)`` (e.g. ``R K_task R^T``)
  and the optional frame rate ``w(t)`` of the rotated-error law (erratum 47);
- :func:`simulate_second_order_control`: eq. (83) as corrected by erratum 45.

A singular Jacobian met during the run (``sigma_min <= rcond sigma_max``, or for a
square ``J`` a sign change of ``det J`` between two evaluations: a step across a
singularity) raises :class:`~grader.robotics.pseudoinverse.SingularJacobianError` naming
the time and ``q`` (also its attributes ``q`` and ``jacobian``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .checks import check_gain
from .control import cartesian_control_acceleration, skew_times
from .pseudoinverse import SingularJacobianError, check_invertible, right_inverse_times

__all__ = [
    "ControlRun",
    "rk4",
    "simulate_joint_control",
    "simulate_kinematic_control",
    "simulate_second_order_control",
]


def rk4(fun: Callable, x0, t_final: float, dt: float, t0: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Integrate ``x_dot = fun(t, x)`` from ``t0`` to ``t_final`` with classical RK4::

        k1 = f(t, x), k2 = f(t + h/2, x + h k1/2), k3 = f(t + h/2, x + h k2/2), k4 = f(t + h, x + h k3)
        x(t + h) = x + h (k1 + 2 k2 + 2 k3 + k4) / 6

    ``x0`` may be any array shape (a batch of states integrates in one call). The step
    is ``h = (t_final - t0) / N`` with ``N = ceil((t_final - t0) / dt)``, so the last
    time is exactly ``t_final``. Returns ``(t, x)`` of shapes ``(N+1,)`` and
    ``(N+1,) + x0.shape``; a non-finite state raises ``FloatingPointError``.

    >>> t, x = rk4(lambda t, x: -2.0 * x, [1.0], 1.0, 0.01)
    >>> bool(abs(x[-1, 0] - np.exp(-2.0)) < 1e-9)
    True
    """
    x = np.array(x0, dtype=float)
    span = float(t_final) - float(t0)
    if not (math.isfinite(span) and span > 0):
        raise ValueError(f"Expected t_final > t0, got t0={t0!r}, t_final={t_final!r}")
    if not (math.isfinite(float(dt)) and dt > 0):
        raise ValueError(f"Expected a positive time step dt, got {dt!r}")
    n = max(1, math.ceil(span / dt - 1e-9))
    h = span / n
    times = t0 + h * np.arange(n + 1)
    out = np.empty((n + 1,) + x.shape)
    out[0] = x
    for i in range(n):
        t = times[i]
        k1 = np.asarray(fun(t, x), dtype=float)
        k2 = np.asarray(fun(t + h / 2, x + h / 2 * k1), dtype=float)
        k3 = np.asarray(fun(t + h / 2, x + h / 2 * k2), dtype=float)
        k4 = np.asarray(fun(t + h, x + h * k3), dtype=float)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(x)):
            raise FloatingPointError(f"Expected a finite state, got {x!r} at t = {times[i + 1]:g}")
        out[i + 1] = x
    times[-1] = t_final
    return times, out


@dataclass(frozen=True)
class ControlRun:
    """Result of a simulation: ``t (N,)``, ``q (N, n)``, ``p (N, m)`` actual output,
    ``e (N, m)`` error ``p_d - p`` (joint space: ``p = q``), and for second-order runs
    ``q_dot (N, n)`` and ``e_dot (N, m)`` (else ``None``)."""

    t: np.ndarray
    q: np.ndarray
    p: np.ndarray
    e: np.ndarray
    q_dot: np.ndarray | None = None
    e_dot: np.ndarray | None = None


def _call_vec(name: str, fun: Callable, arg, m: int | None = None) -> np.ndarray:
    out = np.atleast_1d(np.asarray(fun(arg), dtype=float))
    if out.ndim != 1 or (m is not None and out.shape[0] != m):
        raise ValueError(f"Expected {name} to return a vector of length {m}, got shape {out.shape}")
    return out


class _JacobianGuard:
    """Evaluates ``J(q)``; raises if it is singular or if ``det J`` (square ``J``) changed
    sign since the previous evaluation, i.e. the motion stepped across a singularity."""

    def __init__(self, J: Callable, rcond: float):
        self.J, self.rcond = J, rcond
        self.last: tuple[float, float] | None = None  # (t, sign of det J)

    def __call__(self, q: np.ndarray, t: float) -> np.ndarray:
        where = f"t = {t:.6g}, q = {np.round(q, 6).tolist()}"
        try:
            Jq = check_invertible(self.J(q), self.rcond)
        except SingularJacobianError as exc:
            raise SingularJacobianError(f"Singular Jacobian at {where}: {exc}", q.copy(), exc.jacobian) from exc
        if Jq.shape[0] == Jq.shape[1]:
            sign = float(np.sign(np.linalg.det(Jq)))
            if self.last is not None and sign != self.last[1]:
                raise SingularJacobianError(
                    f"Singular Jacobian crossed between t = {self.last[0]:.6g} and {where}: det J changed sign "
                    "(the reference leaves the reachable region or passes through a singularity)", q.copy(), Jq)
            self.last = (t, sign)
        return Jq


def simulate_joint_control(q_d: Callable, q_dot_d: Callable, K, q0, t_final: float, dt: float) -> ControlRun:
    """Simulate ``q_dot = q_dot_d(t) + K (q_d(t) - q)``; then ``e(t) = exp(-K t) e(0)``.

    >>> run = simulate_joint_control(lambda t: [1.0], lambda t: [0.0], 2.0, [0.0], 1.0, 0.01)
    >>> bool(abs(run.e[-1, 0] - np.exp(-2.0)) < 1e-9)
    True
    """
    q0 = np.atleast_1d(np.asarray(q0, dtype=float))
    n = q0.shape[0]
    Km = check_gain("K", K, n)

    def rhs(t, q):
        return _call_vec("q_dot_d", q_dot_d, t, n) + Km @ (_call_vec("q_d", q_d, t, n) - q)

    t, q = rk4(rhs, q0, t_final, dt)
    qd = np.array([_call_vec("q_d", q_d, ti, n) for ti in t])
    return ControlRun(t=t, q=q, p=q, e=qd - q)


def simulate_kinematic_control(f: Callable, J: Callable, p_d: Callable, p_dot_d: Callable, K, q0,
                               t_final: float, dt: float, *, frame_rate: Callable | None = None,
                               rcond: float = 1e-10) -> ControlRun:
    """Simulate ``q_dot = J(q)^-1 (p_dot_d(t) - S(w(t)) e + K e)`` with ``e = p_d(t) - f(q)``.

    ``K``: scalar, ``(m,)``, ``(m, m)`` or a callable ``K(t)`` returning one of these
    (for a moving frame pass ``lambda t: rotated_gain(R(t), K_task)`` and
    ``frame_rate=w``, a callable giving the frame's angular velocity, scalar in 2-D).
    With ``frame_rate=None`` this is eq. (82): ``e_dot = -K e``.

    >>> f = lambda q: np.array([np.cos(q[0]) + np.cos(q[0] + q[1]), np.sin(q[0]) + np.sin(q[0] + q[1])])
    >>> J = lambda q: np.array([[-np.sin(q[0]) - np.sin(q[0] + q[1]), -np.sin(q[0] + q[1])],
    ...                         [np.cos(q[0]) + np.cos(q[0] + q[1]), np.cos(q[0] + q[1])]])
    >>> run = simulate_kinematic_control(f, J, lambda t: [1.0, 1.0], lambda t: [0.0, 0.0], 3.0,
    ...                                  [0.2, 1.2], 2.0, 0.01)
    >>> bool(np.allclose(run.e[-1], run.e[0] * np.exp(-6.0), atol=1e-8))
    True
    """
    q0 = np.atleast_1d(np.asarray(q0, dtype=float))
    m = _call_vec("f", f, q0).shape[0]
    gain = K if callable(K) else (lambda t, _K=check_gain("K", K, m): _K)
    guard = _JacobianGuard(J, rcond)

    def rhs(t, q):
        Jq = guard(q, t)
        e = _call_vec("p_d", p_d, t, m) - _call_vec("f", f, q, m)
        v = _call_vec("p_dot_d", p_dot_d, t, m) + check_gain("K", gain(t), m) @ e
        if frame_rate is not None:
            v = v - skew_times(frame_rate(t), e)
        return right_inverse_times(Jq, v)

    t, q = rk4(rhs, q0, t_final, dt)
    p = np.array([_call_vec("f", f, qi, m) for qi in q])
    pd = np.array([_call_vec("p_d", p_d, ti, m) for ti in t])
    return ControlRun(t=t, q=q, p=p, e=pd - p)


def simulate_second_order_control(f: Callable, J: Callable, J_dot: Callable, p_d: Callable, p_dot_d: Callable,
                                  p_ddot_d: Callable, K_P, K_D, q0, q_dot0, t_final: float, dt: float,
                                  *, rcond: float = 1e-10) -> ControlRun:
    """Simulate the acceleration law (eq. 83, erratum 45) with state ``(q, q_dot)``::

        q_ddot = J^-1 (p_ddot_d + K_D (p_dot_d - J q_dot) + K_P (p_d - f(q)) - J_dot(q, q_dot) q_dot)

    so that ``e_ddot + K_D e_dot + K_P e = 0``. ``J_dot(q, q_dot)`` returns ``(m, n)``.

    >>> run = simulate_second_order_control(lambda q: q, lambda q: np.eye(1), lambda q, qd: np.zeros((1, 1)),
    ...     lambda t: [1.0], lambda t: [0.0], lambda t: [0.0], 4.0, 4.0, [0.0], [0.0], 1.0, 0.01)
    >>> bool(abs(run.e[-1, 0] - 3 * np.exp(-2.0)) < 1e-8)   # (1 + 2t) e^-2t
    True
    """
    q0 = np.atleast_1d(np.asarray(q0, dtype=float))
    n = q0.shape[0]
    qd0 = np.atleast_1d(np.asarray(q_dot0, dtype=float))
    if qd0.shape != q0.shape:
        raise ValueError(f"Expected q_dot0 of the shape of q0 {q0.shape}, got {qd0.shape}")
    m = _call_vec("f", f, q0).shape[0]
    guard = _JacobianGuard(J, rcond)

    def rhs(t, x):
        q, qd = x[:n], x[n:]
        Jq = guard(q, t)
        qdd = cartesian_control_acceleration(Jq, J_dot(q, qd), qd, _call_vec("f", f, q, m), p_d(t), p_dot_d(t),
                                             p_ddot_d(t), K_P, K_D, rcond=rcond)
        return np.concatenate([qd, qdd])

    t, x = rk4(rhs, np.concatenate([q0, qd0]), t_final, dt)
    q, q_dot = x[:, :n], x[:, n:]
    p = np.array([_call_vec("f", f, qi, m) for qi in q])
    pd = np.array([_call_vec("p_d", p_d, ti, m) for ti in t])
    pdd = np.array([_call_vec("p_dot_d", p_dot_d, ti, m) for ti in t])
    p_dot = np.array([np.asarray(J(qi), dtype=float) @ vi for qi, vi in zip(q, q_dot)])
    return ControlRun(t=t, q=q, p=p, e=pd - p, q_dot=q_dot, e_dot=pdd - p_dot)
