"""Geometric paths parameterised by arc length (section 10.2 of the notes, erratum 39).

A path is a curve ``p(s)`` for ``s in [0, L]``, with ``s`` the arc length [m], so that
``||p'(s)|| = 1``; ``p'(s)`` is the unit tangent and ``p''(s)`` the curvature vector
(``||p''(s)|| = 1/radius of curvature``, orthogonal to ``p'``). A timing law ``s(t)``
turns a path into a trajectory (:mod:`.cartesian`). Every path has

- ``position(s)``, ``tangent(s)`` (``p'``), ``curvature_vector(s)`` (``p''``), or all
  three at once with ``evaluate(s)``:
  vectorised, a scalar ``s`` gives shape ``(dim,)``, an array of shape ``S`` gives
  ``S + (dim,)``; ``s`` outside ``[0, L]`` (beyond a ``1e-9`` relative slack) raises;
- ``frame(s)``: orthonormal path frame ``R = [t n]`` (2-D, ``n`` the left normal) or
  ``[t n b]`` (3-D Frenet frame, ``n = p''/||p''||``, ``b = t x n``), shape ``S + (dim, dim)``;
- ``frame_rate(s)``: angular velocity of that frame per unit arc length (the Darboux
  vector ``tau t + kappa b`` in 3-D, the signed curvature in 2-D); times ``s_dot`` it is
  the frame's angular velocity ``omega`` used by the rotated-error law (erratum 47);
- ``L`` (length) and ``dim`` (2 or 3).

Circles, arcs and helices turn counter-clockwise about their axis (right-hand rule);
a negative sweep angle turns the other way. The circle of eq. (74), as corrected by
erratum 39, is ``p(s) = c + R (cos(s/R + phi), sin(s/R + phi))``.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["CircularArc", "Circle", "Ellipse", "Helix", "Line", "Path"]

_SLACK = 1e-9  # relative slack on the parameter range and on geometric consistency


def _vector(name: str, value, dims=(2, 3)) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 1 or arr.shape[0] not in dims or not np.all(np.isfinite(arr)):
        raise ValueError(f"Expected {name} as a finite vector of length {' or '.join(map(str, dims))}, got {value!r}")
    return arr


def _positive(name: str, value) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"Expected a positive {name}, got {value!r}")
    return v


def _unit(name: str, value, dim: int) -> np.ndarray:
    arr = _vector(name, value, (dim,))
    norm = np.linalg.norm(arr)
    if norm == 0:
        raise ValueError(f"Expected a non-zero {name}, got {value!r}")
    return arr / norm


def _sweep(value) -> float:
    v = float(value)
    if not math.isfinite(v) or v == 0:
        raise ValueError(f"Expected a non-zero finite sweep angle [rad], got {value!r}")
    return v


def _in_plane_basis(center, axis, start, radius):
    """(u, v, n, R) with u pointing from ``center`` to ``start``, v = n x u."""
    n = _unit("axis", axis, 3)
    w = _vector("start point", start, (3,)) - center
    r = float(np.linalg.norm(w))
    if r == 0:
        raise ValueError("Expected a start point different from the centre, got the centre")
    if abs(w @ n) > _SLACK * 10 * r:
        raise ValueError(f"Expected the start point in the plane through the centre orthogonal to the axis, "
                         f"got an out-of-plane offset of {float(w @ n)!r}")
    if radius is not None and abs(_positive("radius", radius) - r) > _SLACK * 10 * r:
        raise ValueError(f"Expected the start point at distance radius={radius!r} from the centre, got {r!r}")
    u = (w - (w @ n) * n) / r
    return u, np.cross(n, u), n, r


class Path:
    """Base class of arc-length paths; subclasses implement ``_eval(s) -> (p, p', p'')``
    on a 1-D array of parameters, each result of shape ``(N, dim)``."""

    L: float
    dim: int

    def _eval(self, s: np.ndarray):  # pragma: no cover - abstract
        raise TypeError(f"{type(self).__name__} does not implement _eval")

    def _check(self, s) -> tuple[np.ndarray, tuple]:
        arr = np.asarray(s, dtype=float)
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"Expected finite path parameters s, got {s!r}")
        tol = _SLACK * max(self.L, 1.0)
        if arr.size and (arr.min() < -tol or arr.max() > self.L + tol):
            raise ValueError(f"Expected the arc length s in [0, L={self.L:g}], got values in "
                             f"[{arr.min():g}, {arr.max():g}]")
        return np.clip(arr, 0.0, self.L).reshape(-1), arr.shape

    def _out(self, index: int, s):
        flat, shape = self._check(s)
        return self._eval(flat)[index].reshape(shape + (self.dim,))

    def evaluate(self, s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(p(s), p'(s), p''(s))`` in one call (one arc-length inversion for an ellipse)."""
        flat, shape = self._check(s)
        return tuple(x.reshape(shape + (self.dim,)) for x in self._eval(flat))

    def position(self, s) -> np.ndarray:
        """Point ``p(s)`` [m], shape ``S + (dim,)``."""
        return self._out(0, s)

    def tangent(self, s) -> np.ndarray:
        """Unit tangent ``p'(s) = dp/ds`` [-], shape ``S + (dim,)``."""
        return self._out(1, s)

    def curvature_vector(self, s) -> np.ndarray:
        """Curvature vector ``p''(s) = d^2p/ds^2`` [1/m], shape ``S + (dim,)``."""
        return self._out(2, s)

    def _reference_normal(self, t: np.ndarray, c: np.ndarray) -> np.ndarray:
        k = np.linalg.norm(c, axis=-1)
        if np.any(k <= 1e-12):
            raise ValueError("Expected a non-zero curvature for the Frenet frame of a 3-D path, got a "
                             "straight point (give a Line a normal= to fix its frame)")
        return c / k[:, None]

    def frame(self, s) -> np.ndarray:
        """Path frame ``R(s)`` with columns ``[t n]`` (2-D) or ``[t n b]`` (3-D), shape ``S + (dim, dim)``.

        In 2-D ``n`` is ``t`` turned by +90 deg; in 3-D ``n = p''/||p''||`` (Frenet normal,
        towards the centre of curvature) and ``b = t x n``.
        """
        flat, shape = self._check(s)
        _, t, c = self._eval(flat)
        if self.dim == 2:
            n = np.stack([-t[:, 1], t[:, 0]], axis=-1)
            R = np.stack([t, n], axis=-1)
        else:
            n = self._reference_normal(t, c)
            R = np.stack([t, n, np.cross(t, n)], axis=-1)
        return R.reshape(shape + (self.dim, self.dim))

    def frame_rate(self, s) -> np.ndarray:
        """Angular velocity of :meth:`frame` per unit arc length, ``dR/ds = S(w_s) R``.

        3-D: ``w_s = t x p''`` (= ``kappa b``, exact for planar curves; the helix adds its
        torsion term), shape ``S + (3,)``. 2-D: the signed curvature ``t_x p''_y - t_y p''_x``
        [1/m], shape ``S``. The frame's angular velocity along a trajectory is ``w_s s_dot``.
        """
        flat, shape = self._check(s)
        _, t, c = self._eval(flat)
        if self.dim == 2:
            return (t[:, 0] * c[:, 1] - t[:, 1] * c[:, 0]).reshape(shape)
        return np.cross(t, c).reshape(shape + (3,))


class Line(Path):
    """Segment from ``p0`` to ``pf``: ``p(s) = p0 + s (pf - p0)/L``, ``L = ||pf - p0||`` (eq. 73).

    ``normal`` (3-D only, optional) fixes the frame ``[t n b]``, which a line's zero
    curvature leaves undefined; it is projected orthogonally to the line.

    >>> line = Line([0, 0, 0], [3, 4, 0])
    >>> line.L
    5.0
    >>> print(line.position(2.5), line.tangent(2.5))
    [1.5 2.  0. ] [0.6 0.8 0. ]
    """

    def __init__(self, p0, pf, normal=None):
        self.p0 = _vector("start point p0", p0)
        self.pf = _vector("end point pf", pf, (self.p0.shape[0],))
        self.dim = self.p0.shape[0]
        self.L = float(np.linalg.norm(self.pf - self.p0))
        if self.L == 0:
            raise ValueError(f"Expected distinct end points, got p0 = pf = {p0!r}")
        self.direction = (self.pf - self.p0) / self.L
        self.normal = None
        if normal is not None:
            if self.dim != 3:
                raise ValueError(f"Expected normal= only for a 3-D line, got a {self.dim}-D line")
            nv = _vector("normal", normal, (3,))
            nv = nv - (nv @ self.direction) * self.direction
            if np.linalg.norm(nv) <= 1e-12:
                raise ValueError(f"Expected a normal not parallel to the line, got {normal!r}")
            self.normal = nv / np.linalg.norm(nv)

    def _eval(self, s):
        ones = np.ones((s.shape[0], 1))
        return self.p0 + s[:, None] * self.direction, ones * self.direction, np.zeros((s.shape[0], self.dim))

    def _reference_normal(self, t, c):
        if self.normal is None:
            raise ValueError("Expected normal= on a 3-D Line to define its frame, got none")
        return np.ones((t.shape[0], 1)) * self.normal


class CircularArc(Path):
    """Arc of a circle: ``p(s) = c + R (cos(s/R) u + sin(s/R) v)`` with ``v = n x u``, turning
    by ``angle`` [rad] (``L = R |angle|``; a negative angle turns clockwise about ``n``).

    2-D: give ``radius`` and either ``phase`` (``u = (cos phi, sin phi)``, erratum 39) or a
    ``start`` point. 3-D: give ``axis`` (normal ``n``, normalised) and ``start`` (on the
    circle; ``radius``, if given, is checked against it).

    >>> arc = CircularArc([0, 0], radius=2.0, angle=np.pi / 2)
    >>> print(np.round(arc.position([0, arc.L]), 12) + 0.0)
    [[2. 0.]
     [0. 2.]]
    >>> arc3 = CircularArc([0, 0, 1], axis=[0, 0, 1], start=[1, 0, 1], angle=np.pi)
    >>> print(np.round(arc3.position(arc3.L / 2), 12) + 0.0, round(arc3.L, 12))
    [0. 1. 1.] 3.141592653590
    """

    def __init__(self, center, radius=None, *, axis=None, start=None, phase=None, angle=2 * math.pi):
        self.center = _vector("centre", center)
        self.dim = self.center.shape[0]
        self.angle = _sweep(angle)
        if self.dim == 2:
            if axis is not None:
                raise ValueError(f"Expected no axis for a 2-D circle (it turns about +z), got {axis!r}")
            if start is not None:
                if phase is not None:
                    raise ValueError("Expected either start= or phase= for a 2-D circle, got both")
                w = _vector("start point", start, (2,)) - self.center
                r = float(np.linalg.norm(w))
                if r == 0:
                    raise ValueError("Expected a start point different from the centre, got the centre")
                if radius is not None and abs(_positive("radius", radius) - r) > _SLACK * 10 * r:
                    raise ValueError(f"Expected the start point at distance radius={radius!r} from the centre, got {r!r}")
                self.radius, self.u = r, w / r
            else:
                if radius is None:
                    raise ValueError("Expected radius= (with phase=) or start= for a 2-D circle, got neither")
                self.radius = _positive("radius", radius)
                ph = 0.0 if phase is None else float(phase)
                self.u = np.array([math.cos(ph), math.sin(ph)])
            self.v = np.array([-self.u[1], self.u[0]])
            self.axis = None
        else:
            if axis is None or start is None:
                raise ValueError("Expected axis= and start= for a 3-D circle, got "
                                 f"axis={axis!r}, start={start!r}")
            if phase is not None:
                raise ValueError("Expected no phase= for a 3-D circle (the start point fixes it), got one")
            self.u, self.v, self.axis, self.radius = _in_plane_basis(self.center, axis, start, radius)
        self.sense = 1.0 if self.angle > 0 else -1.0
        self.L = self.radius * abs(self.angle)

    def _eval(self, s):
        R, k = self.radius, self.sense
        phi = k * s[:, None] / R
        c, sn = np.cos(phi), np.sin(phi)
        p = self.center + R * (c * self.u + sn * self.v)
        dp = k * (-sn * self.u + c * self.v)
        ddp = -(c * self.u + sn * self.v) / R
        return p, dp, ddp


class Circle(CircularArc):
    """Full circle (``L = 2 pi R``), counter-clockwise about its axis unless ``clockwise``.

    >>> circle = Circle([1, 1], radius=1.0, phase=np.pi / 2)
    >>> print(np.round(circle.position(np.pi / 2), 12) + 0.0)
    [0. 1.]
    """

    def __init__(self, center, radius=None, *, axis=None, start=None, phase=None, clockwise=False):
        super().__init__(center, radius, axis=axis, start=start, phase=phase,
                         angle=-2 * math.pi if clockwise else 2 * math.pi)


class Helix(Path):
    """Helix about ``axis`` through ``center``, starting at ``start`` (radius ``R = ||start - c||``)::

        p(phi) = c + R (cos phi u + sin phi v) + (pitch / 2 pi) phi n,   phi = s / rho,
        rho = sqrt(R^2 + (pitch / 2 pi)^2),   L = 2 pi rho turns

    ``pitch`` [m] is the rise along ``n`` per turn (negative: a left-handed helix), ``turns > 0``.

    >>> h = Helix([0, 0, 0], axis=[0, 0, 1], start=[1, 0, 0], pitch=0.5, turns=2)
    >>> print(np.round(h.position(h.L), 12) + 0.0)
    [1. 0. 1.]
    """

    def __init__(self, center, *, axis, start, pitch, turns=1.0):
        self.center = _vector("centre", center, (3,))
        self.dim = 3
        self.u, self.v, self.axis, self.radius = _in_plane_basis(self.center, axis, start, None)
        self.pitch = float(pitch)
        if not math.isfinite(self.pitch):
            raise ValueError(f"Expected a finite pitch [m], got {pitch!r}")
        self.turns = _positive("number of turns", turns)
        self.rise = self.pitch / (2 * math.pi)
        self.rho = math.hypot(self.radius, self.rise)
        self.L = 2 * math.pi * self.rho * self.turns

    def _eval(self, s):
        phi = s[:, None] / self.rho
        c, sn = np.cos(phi), np.sin(phi)
        R, h, rho = self.radius, self.rise, self.rho
        p = self.center + R * (c * self.u + sn * self.v) + h * phi * self.axis
        dp = (R * (-sn * self.u + c * self.v) + h * self.axis) / rho
        ddp = -R * (c * self.u + sn * self.v) / rho**2
        return p, dp, ddp

    def frame_rate(self, s) -> np.ndarray:
        """Darboux vector ``tau t + kappa b = n / rho`` (constant), shape ``S + (3,)``.

        >>> h = Helix([0, 0, 0], axis=[0, 0, 1], start=[3, 0, 0], pitch=8 * np.pi)
        >>> print(h.frame_rate(0.0))
        [0.  0.  0.2]
        """
        _, shape = self._check(s)
        return np.broadcast_to(self.axis / self.rho, shape + (3,)).copy()


class Ellipse(Path):
    """Ellipse (or elliptic arc) parameterised by arc length through a numeric table.

    By the eccentric angle ``theta`` in ``[0, angle]`` (eqs. 75-76)::

        q(theta) = c + a cos(phase + theta) u + b sin(phase + theta) v

    2-D: ``u = (cos psi, sin psi)`` with ``psi = orientation`` and ``v`` = ``u`` turned by
    +90 deg; 3-D: ``axes=(u, v)``, two orthonormal vectors (``u`` along ``a``). A negative
    ``angle`` turns from ``u`` towards ``-v``. The arc length ``s(theta) = int ||q'||`` has no
    closed form: it is tabulated with 10-point Gauss-Legendre panels (relative error
    below ``1e-13`` of ``L``) and inverted by Newton's method, so ``position(s)`` is
    ``q(theta(s))``, ``tangent = q'/||q'||`` (exactly unit) and
    ``curvature_vector = q''/||q'||^2 - q' (q'.q'')/||q'||^4``.
    ``position_by_angle``, ``angle_at`` and ``arc_length_at`` expose the angle route.

    >>> e = Ellipse([0, 0], 2.0, 1.0)
    >>> round(e.L, 10)  # 4 a E(1 - b^2/a^2)
    9.6884482205
    >>> print(np.round(e.position(e.arc_length_at(np.pi / 2)), 10) + 0.0)
    [0. 1.]
    """

    def __init__(self, center, a, b, *, orientation=0.0, phase=0.0, angle=2 * math.pi, axes=None):
        self.center = _vector("centre", center)
        self.dim = self.center.shape[0]
        self.a, self.b = _positive("semi-axis a", a), _positive("semi-axis b", b)
        self.angle, self.phase = _sweep(angle), float(phase)
        if self.dim == 2:
            if axes is not None:
                raise ValueError("Expected orientation= (not axes=) for a 2-D ellipse, got axes=")
            psi = float(orientation)
            self.u = np.array([math.cos(psi), math.sin(psi)])
            self.v = np.array([-self.u[1], self.u[0]])
        else:
            if axes is None or len(axes) != 2:
                raise ValueError(f"Expected axes=(u, v) for a 3-D ellipse, got {axes!r}")
            self.u, self.v = _unit("axis u", axes[0], 3), _unit("axis v", axes[1], 3)
            if abs(self.u @ self.v) > 1e-8:
                raise ValueError(f"Expected orthogonal ellipse axes u and v, got u.v = {float(self.u @ self.v)!r}")
        self.sense = 1.0 if self.angle > 0 else -1.0
        span = abs(self.angle)
        panels = int(min(200_000, max(64, math.ceil(64 * span / (2 * math.pi) * max(a, b) / min(a, b)))))
        self._h = span / panels
        self._nodes, self._weights = np.polynomial.legendre.leggauss(10)
        self._grid = np.linspace(0.0, span, panels + 1)
        pieces = self._integral(self._grid[:-1], self._grid[1:])
        self._table = np.concatenate([[0.0], np.cumsum(pieces)])
        self.L = float(self._table[-1])

    def _derivs(self, theta):
        """q, dq/dtheta, d2q/dtheta2 at (unsigned) angles theta, each (N, dim)."""
        phi = self.phase + self.sense * theta[:, None]
        c, sn = np.cos(phi), np.sin(phi)
        q = self.center + self.a * c * self.u + self.b * sn * self.v
        dq = self.sense * (-self.a * sn * self.u + self.b * c * self.v)
        ddq = -(self.a * c * self.u + self.b * sn * self.v)
        return q, dq, ddq

    def _speed(self, theta):
        phi = self.phase + self.sense * theta
        return np.hypot(self.a * np.sin(phi), self.b * np.cos(phi))

    def _integral(self, lo, hi):
        half = (hi - lo) / 2
        x = (lo + hi)[:, None] / 2 + half[:, None] * self._nodes
        return half * (self._speed(x) @ self._weights)

    def _check_theta(self, theta):
        arr = np.asarray(theta, dtype=float)
        span = abs(self.angle)
        if not np.all(np.isfinite(arr)) or (arr.size and (arr.min() < -_SLACK * span or arr.max() > span * (1 + _SLACK))):
            raise ValueError(f"Expected the angle theta in [0, {span:g}] rad, got {theta!r}")
        return np.clip(arr, 0.0, span)

    def _arc(self, theta):
        k = np.minimum((theta / self._h).astype(int), self._grid.shape[0] - 2)
        return self._table[k] + self._integral(self._grid[k], theta)

    def arc_length_at(self, theta):
        """Arc length ``s(theta)`` [m] from the start to the angle ``theta`` (unsigned, in ``[0, |angle|]``)."""
        th = self._check_theta(theta)
        return self._arc(th.reshape(-1)).reshape(th.shape)

    def angle_at(self, s):
        """Angle ``theta(s)`` [rad] of the point at arc length ``s`` (Newton on ``s(theta) = s``)."""
        flat, shape = self._check(s)
        return self._angle(flat).reshape(shape)

    def _angle(self, s):
        theta = np.interp(s, self._table, self._grid)
        span = abs(self.angle)
        for _ in range(50):
            step = (self._arc(theta) - s) / self._speed(theta)
            theta = np.clip(theta - step, 0.0, span)
            if np.all(np.abs(step) <= 1e-11 * max(span, 1.0)):
                break
        return theta

    def position_by_angle(self, theta) -> np.ndarray:
        """Point ``q(theta)`` at the eccentric angle ``theta`` (not the arc length), shape ``S + (dim,)``."""
        th = self._check_theta(theta)
        return self._derivs(th.reshape(-1))[0].reshape(th.shape + (self.dim,))

    def _eval(self, s):
        q, dq, ddq = self._derivs(self._angle(s))
        sig2 = np.sum(dq * dq, axis=1)[:, None]
        t = dq / np.sqrt(sig2)
        curv = ddq / sig2 - dq * np.sum(dq * ddq, axis=1)[:, None] / sig2**2
        return q, t, curv
