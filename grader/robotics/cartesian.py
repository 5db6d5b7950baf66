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

Orientation (section 10.4) is planned in :mod:`.orientation` (re-exported here):
:class:`AxisAngleOrientation` and :class:`EulerOrientation`.
Minimum time (:func:`minimum_time`): rest-to-rest cubic/quintic laws scale exactly
(``s(t) = L sigma(t/T)`` gives peaks ``P_v / T`` and ``P_a / T^2``), trapezoidal laws
are searched over their cruise speed and acceleration (see the function).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .peaks import GOLDEN, check_time, check_timing, peak_value, timing_knots
from .orientation import AxisAngleOrientation, EulerOrientation
from .paths import CircularArc, Helix, Line, Path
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
        self.T = check_timing(timing)
        self.knots = sorted(set(timing_knots(timing)) | {float(k) for k in knots if 0 < float(k) < self.T})

    def _s(self, t):
        t = check_time(t, self.T)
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
    x1, x2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
    f1, f2 = fun(x1), fun(x2)
    for _ in range(iters):
        if f1 <= f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - GOLDEN * (hi - lo)
            f1 = fun(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + GOLDEN * (hi - lo)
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
