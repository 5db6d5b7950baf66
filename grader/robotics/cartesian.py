"""Cartesian trajectories: a path plus a timing law, orientation planning, peaks and
minimum time (section 10 of the notes, errata 40-42).

A trajectory is ``p(t) = p(s(t))`` with ``p(s)`` an arc-length path (:mod:`.paths`) and
``s(t)`` a timing law (:mod:`.trajectories`, e.g. ``quintic(0, L, T)``)::

    p_dot  = p'(s) s_dot                                  (eq. 70)
    p_ddot = p''(s) s_dot^2 + p'(s) s_ddot                (eq. 71)

Peaks are ``max`` over ``[0, T]``. On an arc-length path the speed is ``|s_dot|``, so the
peak speed is the timing law's peak velocity; on a line every peak is exact (the
timing law's peak times ``|direction_i|``). Other peaks come from :func:`peak_value`:
dense sampling (2000 points per smooth piece, the pieces split at the timing law's
switching times) then golden-section refinement of every sampled local maximum to
``1e-12 T``. This is exact to about ``1e-12`` relative as long as no two maxima of a
piece are closer than two sampling steps.

Orientation (section 10.4): :class:`AxisAngleOrientation` (``R(t) = R_A Rot(r, theta sigma(t))``,
``omega = theta sigma_dot r`` in frame A and ``R_A r theta sigma_dot`` in the base frame,
erratum 42) and :class:`EulerOrientation` (angles interpolated, ``omega = T(phi) phi_dot``).
Minimum time (:func:`minimum_time`): rest-to-rest cubic/quintic laws scale exactly
(``s(t) = L sigma(t/T)`` gives peaks ``P_v / T`` and ``P_a / T^2``), trapezoidal laws
are searched over their cruise speed and acceleration (see the function).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .paths import CircularArc, Helix, Line, Path
from .rotations import check_rotation, euler_rate_matrix, euler_to_rot, rot_to_axis_angle, rot_to_euler, skew
from .trajectories import cubic, quintic, trapezoidal

__all__ = [
    "AxisAngleOrientation",
    "CartesianTrajectory",
    "EulerOrientation",
    "MinimumTime",
    "minimum_time",
    "peak_value",
    "timing_knots",
]

_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
_SAMPLES = 2000


def timing_knots(timing) -> list[float]:
    """Switching times of a timing law in ``(0, T)``: ``[Ts, T - Ts]`` for a trapezoidal
    law (attribute ``Ts``), none for a polynomial.

    >>> class Law: T, Ts = 3.0, 1.0
    >>> timing_knots(Law())
    [1.0, 2.0]
    """
    T = float(timing.T)
    Ts = getattr(timing, "Ts", None)
    if Ts is None:
        return []
    return sorted({t for t in (float(Ts), T - float(Ts)) if 0.0 < t < T})


def peak_value(fun, T: float, knots=(), samples: int = _SAMPLES):
    """``max_{t in [0, T]} fun(t)`` for a vectorised ``fun: (N,) -> (N,) or (N, k)``.

    ``[0, T]`` is cut at ``knots`` (where ``fun`` may jump: each piece is sampled at the
    knot and up to ``1e-13 T`` from it, so one-sided limits count); each piece is sampled
    at ``samples + 1`` points and every local maximum is refined by golden section on its
    two neighbouring intervals. Returns a float, or a ``(k,)`` array (one max per column).

    >>> round(peak_value(lambda t: np.sin(t), 3.0), 12)
    1.0
    >>> print(peak_value(lambda t: np.stack([t * (1 - t), np.abs(t - 0.3)], -1), 1.0).round(12))
    [0.25 0.7 ]
    """
    T = float(T)
    if not (math.isfinite(T) and T > 0):
        raise ValueError(f"Expected a positive duration T, got {T!r}")
    inner = sorted({float(k) for k in knots if 0.0 < float(k) < T})
    edges = [0.0] + inner + [T]
    delta = 1e-13 * T
    best, lo_list, hi_list, col_list, scalar = None, [], [], [], True
    for i in range(len(edges) - 1):
        a, b = edges[i], edges[i + 1]
        t = np.linspace(a + (delta if i > 0 else 0.0), b - (delta if i < len(edges) - 2 else 0.0), samples + 1)
        t = np.concatenate([[a], t, [b]])  # the knots themselves are attained values too
        v = np.asarray(fun(t), dtype=float)
        scalar = v.ndim == 1
        v2 = v.reshape(v.shape[0], -1)
        top = v2.max(axis=0)
        best = top if best is None else np.maximum(best, top)
        padded = np.vstack([np.full((1, v2.shape[1]), -np.inf), v2, np.full((1, v2.shape[1]), -np.inf)])
        is_max = (padded[1:-1] >= padded[:-2]) & (padded[1:-1] >= padded[2:])
        for j in range(v2.shape[1]):
            idx = np.flatnonzero(is_max[:, j])
            idx = idx[np.argsort(v2[idx, j])[::-1][:8]]
            lo_list.append(t[np.maximum(idx - 1, 0)])
            hi_list.append(t[np.minimum(idx + 1, t.shape[0] - 1)])
            col_list.append(np.full(idx.shape, j))
    lo, hi, col = np.concatenate(lo_list), np.concatenate(hi_list), np.concatenate(col_list)
    rows = np.arange(lo.shape[0])

    def f(x):
        return np.asarray(fun(x), dtype=float).reshape(x.shape[0], -1)[rows, col]

    x1, x2 = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
    f1, f2 = f(x1), f(x2)
    for _ in range(80):
        if np.all(hi - lo <= 1e-12 * T):
            break
        left = f1 >= f2  # keep [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x2n = np.where(left, x1, lo + _GOLDEN * (hi - lo))
        x1n = np.where(left, hi - _GOLDEN * (hi - lo), x2)
        fx = f(np.where(left, x1n, x2n))
        f2, f1 = np.where(left, f1, fx), np.where(left, fx, f2)
        x1, x2 = x1n, x2n
    refined = np.maximum(f1, f2)
    np.maximum.at(best, col, refined)
    return float(best[0]) if scalar else best


def _check_time(t, T: float) -> np.ndarray:
    arr = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"Expected finite times, got {t!r}")
    tol = 1e-9 * max(T, 1.0)
    if arr.size and (arr.min() < -tol or arr.max() > T + tol):
        raise ValueError(f"Expected times in [0, T={T:g}], got values in [{arr.min():g}, {arr.max():g}]")
    return np.clip(arr, 0.0, T)


def _check_timing(timing) -> float:
    for name in ("position", "velocity", "acceleration", "T"):
        if not hasattr(timing, name):
            raise ValueError(f"Expected a timing law with position/velocity/acceleration(t) and T, got {timing!r}")
    T = float(timing.T)
    if not (math.isfinite(T) and T > 0):
        raise ValueError(f"Expected a timing law with a positive duration T, got T={timing.T!r}")
    return T


class CartesianTrajectory:
    """``p(t) = p(s(t))`` for an arc-length ``path`` and a timing law ``s(t)`` on ``[0, T]``.

    ``position``, ``velocity`` (eq. 70), ``acceleration`` (eq. 71): ``t`` of shape ``S``
    gives ``S + (dim,)``. Peaks (cached): ``peak_speed``, ``peak_acceleration`` (norms),
    ``peak_velocity_components``, ``peak_acceleration_components`` (``(dim,)``, max of
    ``|.|`` per axis). ``knots`` adds switching times of a custom timing law.

    >>> from grader.robotics.trajectories import cubic
    >>> from grader.robotics.paths import Circle
    >>> traj = CartesianTrajectory(Circle([0, 0], radius=1.0), cubic(0, 2 * np.pi, 2.0))
    >>> round(traj.peak_speed, 9)                # 1.5 L / T
    4.712388980
    >>> round(traj.peak_acceleration, 6)         # sqrt(s_ddot^2 + s_dot^4 / R)^max = (1.5 L/T)^2 / R
    22.206610
    """

    def __init__(self, path: Path, timing, knots=()):
        if not isinstance(path, Path):
            raise ValueError(f"Expected a path from grader.robotics.paths, got {path!r}")
        self.path, self.timing = path, timing
        self.T = _check_timing(timing)
        self.knots = sorted(set(timing_knots(timing)) | {float(k) for k in knots if 0 < float(k) < self.T})

    def _s(self, t):
        t = _check_time(t, self.T)
        return (np.asarray(self.timing.position(t), dtype=float), np.asarray(self.timing.velocity(t), dtype=float),
                np.asarray(self.timing.acceleration(t), dtype=float))

    def position(self, t) -> np.ndarray:
        """``p(s(t))`` [m]."""
        return self.path.position(self._s(t)[0])

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(p, p_dot, p_ddot)`` at ``t`` in one call."""
        s, sd, sdd = self._s(t)
        p, d1, d2 = self.path.evaluate(s)
        return p, d1 * sd[..., None], d2 * (sd * sd)[..., None] + d1 * sdd[..., None]

    def velocity(self, t) -> np.ndarray:
        """``p'(s) s_dot`` [m/s]."""
        s, sd, _ = self._s(t)
        return self.path.tangent(s) * sd[..., None]

    def acceleration(self, t) -> np.ndarray:
        """``p''(s) s_dot^2 + p'(s) s_ddot`` [m/s^2]."""
        return self.evaluate(t)[2]

    def speed(self, t) -> np.ndarray:
        """``||p_dot(t)||`` [m/s]."""
        return np.linalg.norm(self.velocity(t), axis=-1)

    def acceleration_norm(self, t) -> np.ndarray:
        """``||p_ddot(t)||`` [m/s^2]."""
        return np.linalg.norm(self.acceleration(t), axis=-1)

    def _peak(self, fun):
        return peak_value(fun, self.T, self.knots)

    @cached_property
    def peak_speed(self) -> float:
        """``max ||p_dot||`` = the timing law's peak ``|s_dot|`` (``||p'|| = 1``) [m/s]."""
        return float(self.timing.peak_velocity)

    @cached_property
    def peak_acceleration(self) -> float:
        """``max ||p_ddot||`` [m/s^2]; exact for a line (``max |s_ddot|``)."""
        if isinstance(self.path, Line):
            return float(self.timing.peak_acceleration)
        return self._peak(self.acceleration_norm)

    @cached_property
    def peak_velocity_components(self) -> np.ndarray:
        """``max |p_dot_i|`` per axis, shape ``(dim,)`` [m/s]."""
        if isinstance(self.path, Line):
            return np.abs(self.path.direction) * float(self.timing.peak_velocity)
        return self._peak(lambda t: np.abs(self.velocity(t)))

    @cached_property
    def peak_acceleration_components(self) -> np.ndarray:
        """``max |p_ddot_i|`` per axis, shape ``(dim,)`` [m/s^2]."""
        if isinstance(self.path, Line):
            return np.abs(self.path.direction) * float(self.timing.peak_acceleration)
        return self._peak(lambda t: np.abs(self.acceleration(t)))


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
        self.T = _check_timing(timing)
        self.length = _normaliser(timing, length)
        aa = rot_to_axis_angle(self.R_A.T @ self.R_B)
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
        t = _check_time(t, self.T)
        phi = self.angle * np.asarray(self.timing.position(t), dtype=float)[..., None, None] / self.length
        rel = np.eye(3) + np.sin(phi) * self._K + (1.0 - np.cos(phi)) * (self._K @ self._K)
        return self.R_A @ rel

    def angular_velocity(self, t, frame: str = "base") -> np.ndarray:
        """``omega(t)`` [rad/s] in ``frame``, shape ``S + (3,)``."""
        t = _check_time(t, self.T)
        rate = self.angle * np.asarray(self.timing.velocity(t), dtype=float) / self.length
        return rate[..., None] * self._frame_axis(frame)

    def angular_acceleration(self, t, frame: str = "base") -> np.ndarray:
        """``omega_dot(t)`` [rad/s^2] in ``frame``, shape ``S + (3,)``."""
        t = _check_time(t, self.T)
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
    to start from two matrices (solution 0 of :func:`.rotations.rot_to_euler` by default).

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
        euler_to_rot(seq, self.angles_A)  # validates the sequence name
        self.timing = timing
        self.T = _check_timing(timing)
        self.length = _normaliser(timing, length)
        self.delta = self.angles_B - self.angles_A
        self._order = [2, 1, 0] if seq == "RPY" else [0, 1, 2]

    @classmethod
    def from_rotations(cls, seq: str, R_A, R_B, timing, length=None, solution: int = 0):
        """Angles of ``R_A`` and ``R_B`` by :func:`.rotations.rot_to_euler` (``solution`` index)."""
        sa, sb = rot_to_euler(seq, R_A), rot_to_euler(seq, R_B)
        try:
            return cls(seq, sa.solutions[solution], sb.solutions[solution], timing, length)
        except IndexError:
            raise ValueError(f"Expected solution 0 or 1 (a singular rotation has only 0), got {solution!r}") from None

    def _sig(self, t):
        t = _check_time(t, self.T)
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
        return self._each(t, lambda phi, _d, _dd: euler_to_rot(self.seq, phi))

    def _omega_pair(self, phi, d, dd, frame):
        Tm = euler_rate_matrix(self.seq, phi)
        w = Tm @ d
        wd = Tm @ dd
        acc = np.zeros(3)
        for pos, k in enumerate(self._order):
            acc = acc + d[k] * np.cross(sum((d[j] * Tm[:, j] for j in self._order[:pos]), np.zeros(3)), Tm[:, k])
        wd = wd + acc
        if frame == "body":
            R = euler_to_rot(self.seq, phi)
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


LAWS = ("cubic", "quintic", "trapezoidal")


@dataclass(frozen=True)
class MinimumTime:
    """Result of :func:`minimum_time`.

    Attributes: ``T`` [s]; ``timing`` (the law ``s(t)``) and ``trajectory``
    (:class:`CartesianTrajectory`); ``active``: ``"velocity"``, ``"acceleration"`` or
    ``"both"`` (the bound(s) reached, within ``1e-9``); ``cruise_speed`` (the peak
    ``s_dot`` reached, ``sqrt(a L)`` for a bang-bang) and ``acceleration`` (``|s_ddot|``)
    of a trapezoidal law, else None.
    """

    T: float
    timing: object
    trajectory: CartesianTrajectory
    active: str
    cruise_speed: float | None = None
    acceleration: float | None = None


def _bound(name, value, dim, componentwise):
    if value is None:
        return None
    arr = np.asarray(value, dtype=float)
    if componentwise:
        arr = np.broadcast_to(arr, (dim,)) if arr.ndim == 0 else arr
        ok = arr.shape == (dim,)
    else:
        ok = arr.ndim == 0
    if not ok or not np.all(np.isfinite(arr)) or not np.all(arr > 0):
        want = f"a positive scalar or {dim} positive per-axis values" if componentwise else "a positive scalar (norm bound)"
        raise ValueError(f"Expected {name} as {want}, got {value!r}")
    return arr.copy() if componentwise else float(arr)


def _ratio(peak, bound) -> float:
    return 0.0 if bound is None else float(np.max(np.asarray(peak) / bound))


def _peaks(traj: CartesianTrajectory, componentwise: bool):
    if componentwise:
        return traj.peak_velocity_components, traj.peak_acceleration_components
    return traj.peak_speed, traj.peak_acceleration


def _active(rv: float, ra: float) -> str:
    v, a = rv >= 1 - 1e-9, ra >= 1 - 1e-9
    return "both" if v and a else ("velocity" if v else "acceleration")


def _trap_finish(path, v, a, V, A, componentwise) -> MinimumTime:
    """Build the law, then scale it uniformly (``v/k``, ``a/k^2``: the same shape, ``k``
    times slower) so that the binding bound is met exactly (up to the peaks' accuracy)."""
    for _ in range(2):
        timing = trapezoidal(path.L, v, a)
        traj = CartesianTrajectory(path, timing)
        pv, pa = _peaks(traj, componentwise)
        rv, ra = _ratio(pv, V), _ratio(pa, A)
        k = max(rv, math.sqrt(ra))
        if abs(k - 1.0) <= 1e-13:
            break
        v, a = v / k, a / k**2
    if k > 1 + 1e-9:
        raise ArithmeticError(f"Expected the scaled trapezoidal law to meet the bounds, got a peak ratio {k!r}")
    return MinimumTime(float(timing.T), timing, traj, _active(rv, ra), float(timing.v), float(timing.a))


def _trap_time(L, v, a) -> float:
    return 2.0 * math.sqrt(L / a) if v * v >= a * L else L / v + v / a


def _golden_min(fun, lo, hi, iters=100):
    x1, x2 = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
    f1, f2 = fun(x1), fun(x2)
    for _ in range(iters):
        if f1 <= f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - _GOLDEN * (hi - lo)
            f1 = fun(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + _GOLDEN * (hi - lo)
            f2 = fun(x2)
    return (x1, f1) if f1 <= f2 else (x2, f2)


def _trap_constant_curvature(L, kappa, V, A):
    """(v, a) minimising T for ``||p_ddot||^2 = s_ddot^2 + kappa^2 s_dot^4``: the peak is
    ``a^2 + kappa^2 v^4`` at the end of the acceleration phase, so ``a(v) = sqrt(A^2 - kappa^2 v^4)``
    and ``T(v) = L/v + v/a(v)`` is convex on ``v^4 (1 + kappa^2 L^2) <= L^2 A^2`` (coast exists)."""
    v_bb = (L * L * A * A / (1.0 + (kappa * L) ** 2)) ** 0.25
    v_cap = v_bb if V is None else min(V, v_bb)

    def a_of(v):
        return math.sqrt(max(A * A - (kappa * v * v) ** 2, 0.0))

    def T_of(v):
        av = a_of(v)
        return math.inf if av <= 0 else L / v + v / av

    v, _ = _golden_min(T_of, 1e-9 * v_cap, v_cap)
    if T_of(v_cap) <= T_of(v):
        v = v_cap
    return v, a_of(v)


def _trap_numeric(path, V, A, componentwise, n=2000):
    """Search ``v`` (grid then golden section), with ``a*(v)`` the largest feasible ``a``
    (safeguarded regula falsi in ``log a``, assuming feasibility is monotone in ``a``);
    peaks from the closed-form ``s_dot^2(s) = min(2 a s, v^2, 2 a (L - s))`` on ``n + 1``
    points of ``s`` plus both sides of the switching points (``p'``, ``p''`` interpolated)."""
    L = path.L
    sg = np.linspace(0.0, L, n + 1)
    _, P1, P2 = path.evaluate(sg)
    measure = (lambda x: np.abs(x)) if componentwise else (lambda x: np.sqrt(np.sum(x * x, axis=-1)))

    def at(P, sb):
        return np.stack([np.interp(sb, sg, P[:, i]) for i in range(P.shape[1])], axis=-1)

    def ratio(v, a):
        s1 = min(v * v / (2 * a), L / 2)
        sd2 = np.minimum(np.minimum(2 * a * sg, v * v), 2 * a * (L - sg))
        sdd = np.where(sg < s1, a, np.where(sg > L - s1, -a, 0.0))
        if s1 < L / 2:
            sb, sddb = np.array([s1, s1, L - s1, L - s1]), np.array([a, 0.0, 0.0, -a])
        else:
            sb, sddb = np.array([s1, s1]), np.array([a, -a])
        sd2b = np.full(sb.shape, 2 * a * s1)
        B1, B2 = at(P1, sb), at(P2, sb)
        vel = np.concatenate([P1 * np.sqrt(sd2)[:, None], B1 * np.sqrt(sd2b)[:, None]])
        acc = np.concatenate([P2 * sd2[:, None] + P1 * sdd[:, None], B2 * sd2b[:, None] + B1 * sddb[:, None]])
        return max(_ratio(measure(vel).max(axis=0), V), _ratio(measure(acc).max(axis=0), A))

    a_hi = float(np.linalg.norm(np.atleast_1d(A)))
    v_hi = float(np.linalg.norm(np.atleast_1d(V))) if V is not None else math.sqrt(a_hi * L)

    def best_a(v):
        if ratio(v, a_hi) <= 1:
            return a_hi
        hi = math.log(a_hi)
        fhi = ratio(v, a_hi) - 1
        lo = hi - 2.0 * math.log1p(fhi) - 0.1  # the peaks grow at least like sqrt(a)
        flo = ratio(v, math.exp(lo)) - 1
        while flo > 0:
            hi, fhi, lo = lo, flo, lo - 2.0 * math.log1p(flo) - 0.1
            flo = ratio(v, math.exp(lo)) - 1
        side = 0
        for it in range(200):
            if hi - lo <= 1e-11 or flo >= -1e-11:
                break
            x = (lo + hi) / 2 if it % 4 == 3 else (lo * fhi - hi * flo) / (fhi - flo)
            fx = ratio(v, math.exp(x)) - 1
            if fx <= 0:
                lo, flo = x, fx
                if side == -1:
                    fhi /= 2
                side = -1
            else:
                hi, fhi = x, fx
                if side == 1:
                    flo /= 2
                side = 1
        return math.exp(lo)

    def T_of(v):
        return _trap_time(L, v, best_a(v))

    grid = v_hi * np.geomspace(1e-4, 1.0, 29)
    times = [T_of(v) for v in grid]
    k = int(np.argmin(times))
    v, Tv = _golden_min(T_of, grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)], iters=32)
    if times[k] < Tv:
        v = grid[k]
    return v, best_a(v)


def minimum_time(path: Path, law: str, v_max=None, a_max=None, *, componentwise: bool = False) -> MinimumTime:
    """Shortest rest-to-rest traversal of ``path`` with a given kind of timing law under
    ``||p_dot|| <= v_max`` and ``||p_ddot|| <= a_max`` (or ``|p_dot_i| <= v_max_i``,
    ``|p_ddot_i| <= a_max_i`` with ``componentwise=True``; a scalar applies to every axis).

    - ``"cubic"``, ``"quintic"``: ``s = L sigma(t/T)``, so with the peaks ``P_v, P_a`` of
      the ``T = 1`` trajectory, ``T = max(P_v / v_max, sqrt(P_a / a_max))`` (exact up to
      the peaks' accuracy; either bound may be None).
    - ``"trapezoidal"`` (``a_max`` required): the law ``trapezoidal(L, v, a)`` with the
      shortest time over its cruise speed ``v`` and acceleration ``a``. A line gives
      ``v = v_max``, ``a = a_max`` (per axis: ``min_i v_max_i/|u_i|``). Constant
      curvature ``kappa`` (circle, arc, helix) with norm bounds: the peak is
      ``sqrt(a^2 + kappa^2 v^4)`` at the end of the acceleration phase and the convex
      ``T(v) = L/v + v/a(v)`` is minimised by golden section. Other cases: a numeric
      search (relative accuracy about ``1e-6`` on ``T``). In every case the final law is
      uniformly scaled so that the binding bound is met exactly.

    >>> from grader.robotics.paths import Line, Circle
    >>> round(minimum_time(Line([0, 0], [1, 0]), "quintic", v_max=1.0, a_max=10.0).T, 12)  # 15/8 L/V
    1.875
    >>> r = minimum_time(Circle([0, 0], radius=1.0), "trapezoidal", v_max=1.0, a_max=2.0)
    >>> round(r.cruise_speed, 6), round(r.acceleration, 6), round(r.T, 6)  # a = sqrt(A^2 - V^4/R^2)
    (1.0, 1.732051, 6.860536)
    """
    if not isinstance(path, Path):
        raise ValueError(f"Expected a path from grader.robotics.paths, got {path!r}")
    if law not in LAWS:
        raise ValueError(f"Expected law in {LAWS}, got {law!r}")
    V = _bound("v_max", v_max, path.dim, componentwise)
    A = _bound("a_max", a_max, path.dim, componentwise)
    if V is None and A is None:
        raise ValueError("Expected at least one of v_max and a_max, got neither")
    L = path.L
    if law in ("cubic", "quintic"):
        make = cubic if law == "cubic" else quintic
        pv, pa = _peaks(CartesianTrajectory(path, make(0.0, L, 1.0)), componentwise)
        T = max(_ratio(pv, V), math.sqrt(_ratio(pa, A)))
        timing = make(0.0, L, T)
        return MinimumTime(T, timing, CartesianTrajectory(path, timing), _active(_ratio(pv, V) / T, _ratio(pa, A) / T**2))
    if A is None:
        raise ValueError("Expected a_max for a trapezoidal law (without it the time tends to L / v_max), got None")
    if isinstance(path, Line):
        u = np.abs(path.direction)
        if componentwise:
            nz = u > 0
            Ve = None if V is None else float(np.min(V[nz] / u[nz]))
            Ae = float(np.min(A[nz] / u[nz]))
        else:
            Ve, Ae = V, A
        v, a = (math.sqrt(Ae * L) if Ve is None else Ve), Ae
    elif isinstance(path, (CircularArc, Helix)) and not componentwise:
        kappa = float(np.linalg.norm(path.curvature_vector(0.0)))
        v, a = _trap_constant_curvature(L, kappa, V, A)
    else:
        v, a = _trap_numeric(path, V, A, componentwise)
    return _trap_finish(path, v, a, V, A, componentwise)
