"""Cubic splines through via points at given times (section 9 of the notes).

Knots ``(t_0, q_0), ..., (t_N, q_N)`` with ``t_0 < ... < t_N``; on segment ``i``
(``h_i = t_{i+1} - t_i``, ``x = t - t_i``) the spline is a cubic, and position,
velocity and acceleration are continuous at the interior knots. With the knot
accelerations ``M_i`` as unknowns (the "moment" form)::

    q(x) = q_i + b_i x + M_i x^2 / 2 + (M_{i+1} - M_i) x^3 / (6 h_i)
    b_i  = (q_{i+1} - q_i) / h_i - h_i (2 M_i + M_{i+1}) / 6

and continuity of the velocity at interior knot ``i`` gives the tridiagonal rows::

    h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
        = 6 ((q_{i+1} - q_i) / h_i - (q_i - q_{i-1}) / h_{i-1})

End conditions: *natural* (``M = 0``) or *clamped* at a given velocity ``v``:
``2 h_0 M_0 + h_0 M_1 = 6 ((q_1 - q_0)/h_0 - v_0)`` and
``h_{N-1} M_{N-1} + 2 h_{N-1} M_N = 6 (v_N - (q_N - q_{N-1})/h_{N-1})``. The system is
diagonally dominant, so the Thomas algorithm needs no pivoting.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .profiles import Peak, Profile, check_finite, check_order
from .trajectories import JointTrajectory

__all__ = ["CubicSpline", "cubic_spline", "solve_tridiagonal"]


def solve_tridiagonal(lower, diag, upper, rhs) -> np.ndarray:
    """Solve a tridiagonal system by the Thomas algorithm (no pivoting).

    ``lower[i]`` multiplies ``x[i-1]`` in row ``i`` (``lower[0]`` unused), ``upper[i]``
    multiplies ``x[i+1]`` (``upper[-1]`` unused). Meant for diagonally dominant
    systems such as the spline equations.

    >>> solve_tridiagonal([0, 1, 1], [4, 4, 4], [1, 1, 0], [5, 6, 5])
    array([1., 1., 1.])
    """
    a, b, c, d = (np.array(x, dtype=float) for x in (lower, diag, upper, rhs))
    n = b.size
    if not (a.size == c.size == d.size == n) or n == 0:
        raise ValueError(
            "Expected four arrays of the same non-zero length, got "
            f"{a.size}, {b.size}, {c.size}, {d.size}"
        )
    cp, dp = np.zeros(n), np.zeros(n)
    for i in range(n):
        den = b[i] - (a[i] * cp[i - 1] if i else 0.0)
        if den == 0:
            raise ValueError("Expected a non-singular (diagonally dominant) system, got a zero pivot")
        cp[i] = c[i] / den if i < n - 1 else 0.0
        dp[i] = (d[i] - (a[i] * dp[i - 1] if i else 0.0)) / den
    x = np.zeros(n)
    for i in range(n - 1, -1, -1):
        x[i] = dp[i] - (cp[i] * x[i + 1] if i < n - 1 else 0.0)
    return x


@dataclass(frozen=True)
class CubicSpline(Profile):
    """Cubic spline given by its knots and knot accelerations ``M_i`` (module docstring).

    Build it with :func:`cubic_spline`. ``t_start = times[0]``, ``T = times[-1] -
    times[0]``; before and after the knots the end states are held (boundary
    velocity, zero acceleration), like every :class:`Profile`.
    """

    times: tuple[float, ...]
    positions: tuple[float, ...]
    knot_accelerations: tuple[float, ...]

    def __post_init__(self):
        for name in ("times", "positions", "knot_accelerations"):
            object.__setattr__(self, name, tuple(check_finite(name, x) for x in getattr(self, name)))
        t = self.times
        if len(t) < 2 or not len(t) == len(self.positions) == len(self.knot_accelerations):
            raise ValueError(
                "Expected at least 2 knots and as many positions and accelerations as times, "
                f"got {len(t)}, {len(self.positions)}, {len(self.knot_accelerations)}"
            )
        if any(b <= a for a, b in zip(t, t[1:])):
            raise ValueError(f"Expected strictly increasing knot times, got {t}")

    @property
    def t_start(self) -> float:
        return self.times[0]

    @property
    def T(self) -> float:
        return self.times[-1] - self.times[0]

    @cached_property
    def coefficients(self) -> np.ndarray:
        """Per-segment coefficients ``(c0, c1, c2, c3)`` of ``q = sum c_k x^k``, shape (N, 4)."""
        t, q, M = (np.array(x) for x in (self.times, self.positions, self.knot_accelerations))
        h = np.diff(t)
        b = np.diff(q) / h - h * (2 * M[:-1] + M[1:]) / 6
        return np.column_stack([q[:-1], b, M[:-1] / 2, np.diff(M) / (6 * h)])

    @property
    def knot_velocities(self) -> np.ndarray:
        """Velocities at the knots (the clamped values at the ends, if clamped)."""
        c, h = self.coefficients, np.diff(self.times)
        last = c[-1, 1] + 2 * c[-1, 2] * h[-1] + 3 * c[-1, 3] * h[-1] ** 2
        return np.append(c[:, 1], last)

    @cached_property
    def _columns(self) -> tuple[np.ndarray, ...]:
        """Knot times and the four coefficient columns, contiguous (fast gathers)."""
        knots = np.asarray(self.times)
        return (knots, *(np.ascontiguousarray(col) for col in self.coefficients.T))

    def _segment(self, t: np.ndarray, lowest: int = 0):
        """Local ``x = t - t_i`` and the coefficients ``c_lowest..c_3`` of each sample's segment."""
        knots, *cols = self._columns
        # interior knots only: segment i holds [t_i, t_{i+1}), the last one also t_N
        i = np.searchsorted(knots[1:-1], t, side="right")
        return t - knots[i], [None] * lowest + [col[i] for col in cols[lowest:]]

    @staticmethod
    def _poly(c, x: np.ndarray, order: int) -> np.ndarray:
        """Derivative ``order`` of ``c0 + c1 x + c2 x^2 + c3 x^3`` (c: (..., 4) array or 4 arrays)."""
        c0, c1, c2, c3 = (c[..., k] for k in range(4)) if isinstance(c, np.ndarray) else c
        if order == 0:
            return c0 + x * (c1 + x * (c2 + x * c3))
        if order == 1:
            return c1 + x * (2 * c2 + 3 * x * c3)
        if order == 2:
            return 2 * c2 + 6 * x * c3
        return 6 * c3 + 0 * x

    def _evaluate(self, t, order):
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        if flat.size > 256 and np.all(flat[1:] >= flat[:-1]):
            # sorted samples (the usual case): evaluate each segment on a contiguous slice,
            # cutting where t reaches a knot -- the same segments as _segment, no gathers
            knots, *cols = self._columns
            cuts = [0, *np.searchsorted(flat, knots[1:-1], side="left"), flat.size]
            out = np.empty_like(flat)
            for i, (a, b) in enumerate(zip(cuts, cuts[1:])):
                if b > a:
                    c = [col[i] for col in cols]
                    out[a:b] = self._poly(c, flat[a:b] - knots[i], order)
            return out.reshape(t.shape)
        x, c = self._segment(t, lowest=order)
        return self._poly(c, x, order)

    def segment_peaks(self, order: int) -> list[Peak]:
        """Exact peak of ``|q^(order)|`` on each segment (ends and interior extremum).

        >>> s = cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], v0=0.0, vf=0.0)
        >>> [round(p.magnitude, 6) for p in s.segment_peaks(1)]
        [1.5, 1.5]
        """
        check_order(order)
        c, h = self.coefficients, np.diff(self.times)
        out = []
        for k in range(len(h)):
            d = np.polynomial.polynomial.polyder(c[k], order) if order else c[k]
            dd = np.polynomial.polynomial.polyder(d)
            xs = {0.0, float(h[k])}
            for r in np.polynomial.polynomial.polyroots(dd) if np.any(dd) else []:
                if abs(r.imag) < 1e-12 and 0 < r.real < h[k]:
                    xs.add(float(r.real))
            xs = sorted(xs)
            vals = np.polynomial.polynomial.polyval(np.array(xs), d)
            mags = np.abs(vals)
            top = float(mags.max())  # the true maximum, at the earliest of near-ties
            j = int(np.nonzero(mags >= top * (1 - 1e-12))[0][0])
            out.append(Peak(top, math.copysign(top, vals[j]), self.times[k] + xs[j]))
        return out

    def peak(self, order: int) -> Peak:
        """Largest of the :meth:`segment_peaks` (the first one on a tie)."""
        peaks = self.segment_peaks(order)
        top = max(p.magnitude for p in peaks)
        first = next(p for p in peaks if p.magnitude >= top * (1 - 1e-12))
        return Peak(top, math.copysign(top, first.value), first.time)


def _knot_accelerations(t: np.ndarray, q: np.ndarray, v0, vf) -> np.ndarray:
    h = np.diff(t)
    s = np.diff(q) / h  # secant slopes
    n = t.size
    lower, diag, upper, rhs = np.zeros(n), np.ones(n), np.zeros(n), np.zeros(n)
    lower[1:-1], diag[1:-1], upper[1:-1] = h[:-1], 2 * (h[:-1] + h[1:]), h[1:]
    rhs[1:-1] = 6 * np.diff(s)
    if v0 is not None:
        diag[0], upper[0], rhs[0] = 2 * h[0], h[0], 6 * (s[0] - v0)
    if vf is not None:
        lower[-1], diag[-1], rhs[-1] = h[-1], 2 * h[-1], 6 * (vf - s[-1])
    return solve_tridiagonal(lower, diag, upper, rhs)


def cubic_spline(times, positions, *, v0=None, vf=None) -> CubicSpline | JointTrajectory:
    """Interpolating cubic spline with continuous ``q, qdot, qddot`` at interior knots.

    Parameters
    ----------
    times : (N+1,) array_like
        Strictly increasing knot times [s].
    positions : (N+1,) or (N+1, n) array_like
        Via points; a 2-D array gives one spline per column (a
        :class:`~.trajectories.JointTrajectory`).
    v0, vf : float, array_like or None
        End velocities: ``None`` for a *natural* end (``qddot = 0``), a number (or one
        per joint) for a *clamped* end.

    Examples
    --------
    >>> s = cubic_spline([0.0, 1.0, 3.0], [0.0, 1.0, 2.0], v0=0.0, vf=0.0)
    >>> round(s.position(1.0), 12), round(s.velocity(0.0), 12), round(s.velocity(3.0), 12)
    (1.0, 0.0, 0.0)
    """
    t = np.array([check_finite("a knot time", x) for x in np.atleast_1d(times)])
    q = np.asarray(positions, dtype=float)
    if q.ndim == 2:
        n = q.shape[1]
        starts, stops = ([None] * n if v is None else np.broadcast_to(np.asarray(v, float), (n,))
                         for v in (v0, vf))
        return JointTrajectory(tuple(
            cubic_spline(t, q[:, j], v0=starts[j], vf=stops[j]) for j in range(n)
        ))
    if q.ndim != 1 or q.shape != t.shape or t.size < 2:
        raise ValueError(
            "Expected at least 2 knot times and positions of the same length, got shapes "
            f"{t.shape}, {q.shape}"
        )
    if np.any(np.diff(t) <= 0):
        raise ValueError(f"Expected strictly increasing knot times, got {t.tolist()}")
    v0 = None if v0 is None else check_finite("v0", v0)
    vf = None if vf is None else check_finite("vf", vf)
    M = _knot_accelerations(t, np.array([check_finite("a position", x) for x in q]), v0, vf)
    return CubicSpline(tuple(t), tuple(q), tuple(M))
