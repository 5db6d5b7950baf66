"""Orientation planning between two rotations (section 10.4 of the notes, errata 41-42).

:class:`AxisAngleOrientation`: ``R(t) = R_A Rot(r, theta sigma(t))`` about the fixed
axis of ``R_A^T R_B``; ``omega = theta sigma_dot r`` in frame A, ``R_A r theta sigma_dot``
in the base frame (erratum 42). :class:`EulerOrientation`: each angle interpolated by
the timing law, ``omega = T(phi) phi_dot``. Peaks come from
:func:`.peaks.peak_value` (dense sampling and refinement).
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from .peaks import check_time, check_timing, peak_value, timing_knots
from .rotations import axis_angle_from_matrix, check_rotation, euler_from_matrix, euler_rate_matrix, matrix_from_euler, skew

__all__ = ["AxisAngleOrientation", "EulerOrientation"]


def _normaliser(timing, length) -> float:
    s0, sT = float(np.asarray(timing.position(0.0))), float(np.asarray(timing.position(float(timing.T))))
    if length is None:
        length = sT
    length = float(length)
    if not (math.isfinite(length) and length != 0):
        raise ValueError(f"Expected a non-zero normalising length (s(T) by default), got {length!r}")
    if abs(s0) > 1e-9 * abs(length):
        raise ValueError(f"Expected a timing law starting at s(0) = 0, got s(0) = {s0!r}")
    return length


class AxisAngleOrientation:
    """Orientation from ``R_A`` to ``R_B`` about a fixed axis (section 10.4.2, erratum 42)::

        R_A^T R_B = Rot(r, theta),   sigma(t) = s(t) / length,   R(t) = R_A Rot(r, theta sigma(t))
        omega = theta sigma_dot r (frame A)  =  theta sigma_dot R_A r (base frame)
        omega_dot = theta sigma_ddot r (frame A),   theta in [0, pi]

    ``length`` defaults to ``s(T)`` (pass the path length ``L`` when ``s`` is shared with a
    path, so that ``R(T) = R_B`` when ``s(T) = L``). ``frame`` is ``"base"`` or ``"A"``; the
    components in the rotating frame equal those in frame A (the axis is fixed).

    >>> from grader.robotics.trajectories import cubic
    >>> from grader.robotics.rotations import rot_z
    >>> o = AxisAngleOrientation(np.eye(3), rot_z(np.pi / 2), cubic(0, 1, 2.0))
    >>> print(np.round(o.angular_velocity(1.0), 6) + 0.0)      # theta * 1.5/T about z
    [0.       0.       1.178097]
    >>> round(o.peak_angular_acceleration, 12)                   # theta * 6 / T^2
    2.356194490192
    """

    def __init__(self, R_A, R_B, timing, length=None):
        self.R_A, self.R_B = check_rotation(R_A), check_rotation(R_B)
        self.timing = timing
        self.T = check_timing(timing)
        self.length = _normaliser(timing, length)
        aa = axis_angle_from_matrix(self.R_A.T @ self.R_B)
        self.axis, self.angle = np.array(aa.axis), float(aa.angle)
        self._K = skew(self.axis)

    def _frame_axis(self, frame) -> np.ndarray:
        if frame == "base":
            return self.R_A @ self.axis
        if frame == "A":
            return self.axis
        raise ValueError(f"Expected frame 'base' or 'A', got {frame!r}")

    def rotation(self, t) -> np.ndarray:
        """``R(t)``, shape ``S + (3, 3)``."""
        t = check_time(t, self.T)
        phi = self.angle * np.asarray(self.timing.position(t), dtype=float)[..., None, None] / self.length
        rel = np.eye(3) + np.sin(phi) * self._K + (1.0 - np.cos(phi)) * (self._K @ self._K)
        return self.R_A @ rel

    def angular_velocity(self, t, frame: str = "base") -> np.ndarray:
        """``omega(t)`` [rad/s] in ``frame``, shape ``S + (3,)``."""
        t = check_time(t, self.T)
        rate = self.angle * np.asarray(self.timing.velocity(t), dtype=float) / self.length
        return rate[..., None] * self._frame_axis(frame)

    def angular_acceleration(self, t, frame: str = "base") -> np.ndarray:
        """``omega_dot(t)`` [rad/s^2] in ``frame``, shape ``S + (3,)``."""
        t = check_time(t, self.T)
        acc = self.angle * np.asarray(self.timing.acceleration(t), dtype=float) / self.length
        return acc[..., None] * self._frame_axis(frame)

    @property
    def peak_angular_velocity(self) -> float:
        """``max ||omega|| = theta max|s_dot| / length`` [rad/s]."""
        return self.angle * float(self.timing.peak_velocity) / abs(self.length)

    @property
    def peak_angular_acceleration(self) -> float:
        """``max ||omega_dot|| = theta max|s_ddot| / length`` [rad/s^2]."""
        return self.angle * float(self.timing.peak_acceleration) / abs(self.length)

    def peak_angular_velocity_components(self, frame: str = "base") -> np.ndarray:
        """``max |omega_i|`` in ``frame``, shape ``(3,)``."""
        return np.abs(self._frame_axis(frame)) * self.peak_angular_velocity

    def peak_angular_acceleration_components(self, frame: str = "base") -> np.ndarray:
        """``max |omega_dot_i|`` in ``frame``, shape ``(3,)``."""
        return np.abs(self._frame_axis(frame)) * self.peak_angular_acceleration


class EulerOrientation:
    """Orientation by Euler (or RPY) angles, each interpolated by the same timing law::

        phi(t) = phi_A + (phi_B - phi_A) sigma(t),   sigma = s(t) / length
        omega = T(phi) phi_dot,   omega_dot = T(phi) phi_ddot + sum_{j<k} phi_dot_j phi_dot_k (a_j x a_k)

    with ``a_k`` the columns of the base-frame ``T(phi)`` taken in the order the rotations
    are applied (``a_k = R_1 ... R_{k-1} e_k``, whose derivative is ``omega_{<k} x a_k``).
    ``frame="body"`` gives ``R^T omega`` and ``R^T omega_dot``. Use :meth:`from_rotations`
    to start from two matrices (solution 0 of :func:`.rotations.euler_from_matrix` by default).

    >>> from grader.robotics.trajectories import quintic
    >>> o = EulerOrientation("ZYZ", [0, 0, 0], [np.pi / 2, 0, 0], quintic(0, 1, 1.0))
    >>> print(np.round(o.angular_velocity(0.5), 6) + 0.0)      # 15/8 * pi/2 about z
    [0.       0.       2.945243]
    """

    def __init__(self, seq: str, angles_A, angles_B, timing, length=None):
        self.seq = seq
        self.angles_A = np.asarray(angles_A, dtype=float).reshape(-1)
        self.angles_B = np.asarray(angles_B, dtype=float).reshape(-1)
        if self.angles_A.shape != (3,) or self.angles_B.shape != (3,):
            raise ValueError(f"Expected two sets of 3 Euler angles, got {angles_A!r} and {angles_B!r}")
        matrix_from_euler(seq, self.angles_A)  # validates the sequence name
        self.timing = timing
        self.T = check_timing(timing)
        self.length = _normaliser(timing, length)
        self.delta = self.angles_B - self.angles_A
        self._order = [2, 1, 0] if seq == "RPY" else [0, 1, 2]

    @classmethod
    def from_rotations(cls, seq: str, R_A, R_B, timing, length=None, solution: int = 0):
        """Angles of ``R_A`` and ``R_B`` by :func:`.rotations.euler_from_matrix` (``solution`` index)."""
        sa, sb = euler_from_matrix(seq, R_A), euler_from_matrix(seq, R_B)
        try:
            return cls(seq, sa.solutions[solution], sb.solutions[solution], timing, length)
        except IndexError:
            raise ValueError(f"Expected solution 0 or 1 (a singular rotation has only 0), got {solution!r}") from None

    def _sig(self, t):
        t = check_time(t, self.T)
        return tuple(np.asarray(f(t), dtype=float) / self.length
                     for f in (self.timing.position, self.timing.velocity, self.timing.acceleration))

    def angles(self, t) -> np.ndarray:
        """``phi(t)``, shape ``S + (3,)``."""
        return self.angles_A + self._sig(t)[0][..., None] * self.delta

    def angle_rates(self, t) -> np.ndarray:
        """``phi_dot(t)``, shape ``S + (3,)``."""
        return self._sig(t)[1][..., None] * self.delta

    def angle_accelerations(self, t) -> np.ndarray:
        """``phi_ddot(t)``, shape ``S + (3,)``."""
        return self._sig(t)[2][..., None] * self.delta

    def _each(self, t, fun):
        sig, sd, sdd = (x.reshape(-1) for x in self._sig(t))
        out = np.array([fun(self.angles_A + a * self.delta, b * self.delta, c * self.delta)
                        for a, b, c in zip(sig, sd, sdd)])
        return out.reshape(np.shape(t) + out.shape[1:])

    def rotation(self, t) -> np.ndarray:
        """``R(phi(t))``, shape ``S + (3, 3)``."""
        return self._each(t, lambda phi, _d, _dd: matrix_from_euler(self.seq, phi))

    def _omega_pair(self, phi, d, dd, frame):
        Tm = euler_rate_matrix(self.seq, phi)
        w = Tm @ d
        wd = Tm @ dd
        acc = np.zeros(3)
        for pos, k in enumerate(self._order):
            acc = acc + d[k] * np.cross(sum((d[j] * Tm[:, j] for j in self._order[:pos]), np.zeros(3)), Tm[:, k])
        wd = wd + acc
        if frame == "body":
            R = matrix_from_euler(self.seq, phi)
            return R.T @ w, R.T @ wd
        if frame != "base":
            raise ValueError(f"Expected frame 'base' or 'body', got {frame!r}")
        return w, wd

    def angular_velocity(self, t, frame: str = "base") -> np.ndarray:
        """``omega = T(phi) phi_dot`` [rad/s], shape ``S + (3,)``."""
        return self._each(t, lambda p, d, dd: self._omega_pair(p, d, dd, frame)[0])

    def angular_acceleration(self, t, frame: str = "base") -> np.ndarray:
        """``omega_dot`` [rad/s^2], shape ``S + (3,)``."""
        return self._each(t, lambda p, d, dd: self._omega_pair(p, d, dd, frame)[1])

    def _peak(self, fun):
        return peak_value(fun, self.T, timing_knots(self.timing), samples=300)

    @cached_property
    def peak_angular_velocity(self) -> float:
        """``max ||omega||`` [rad/s] (numeric, see :func:`peak_value`; 300 samples per piece)."""
        return self._peak(lambda t: np.linalg.norm(self.angular_velocity(t), axis=-1))

    @cached_property
    def peak_angular_acceleration(self) -> float:
        """``max ||omega_dot||`` [rad/s^2] (numeric)."""
        return self._peak(lambda t: np.linalg.norm(self.angular_acceleration(t), axis=-1))
