"""Inverse kinematics: closed forms of textbook arms (sections 4 and 13.2 of the
notes), and the public face of the numerical methods (:mod:`.ik_numeric`:
Newton-Raphson and gradient iterations) and of :mod:`.pseudoinverse` (pseudo-inverse
and damped least squares), re-exported here.

Closed forms return all solutions as a :class:`~.solutions.Solutions` (a tuple of joint
vectors: numpy, radians wrapped to ``(-pi, pi]``) and raise :class:`UnreachableError` outside the workspace and
:class:`InfiniteSolutionsError` on a continuum of solutions (its ``family`` callable
gives the solutions for chosen free joints). A target within ``tol (l1 + l2)`` of a
workspace boundary counts as on it (one elbow solution).

The numeric methods solve ``f(q) = r_d`` from the first-order model around the
current iterate (erratum 15), ``r_d ~ f(q_k) + J(q_k)(q - q_k)``::

    Newton:    q_{k+1} = q_k + J^{-1}(q_k) e_k      (J^+ if J is not square, erratum 16)
    gradient:  q_{k+1} = q_k + alpha J^T(q_k) e_k   (erratum 17)        e_k = r_d - f(q_k)

The gradient step descends ``||e||^2 / 2`` and stalls where ``J^T e = 0, e != 0``
(``e`` in ``N(J^T)``, erratum 18). Failure design: both return an :class:`IKResult`
with the whole history and ``converged``/``status``; ``raise_on_failure=True`` raises
:class:`IKConvergenceError` (carrying that result) instead of returning a
non-converged one. A singular Jacobian in Newton's method always raises
:class:`SingularJacobianError` (the step is undefined), also carrying the history.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .checks import check_length, check_real, check_vector
from .ik_numeric import (
    IKConvergenceError,
    IKIterate,
    IKResult,
    IKSingularJacobianError,
    SingularJacobianError,
    gradient_method,
    newton_raphson,
)
from .pseudoinverse import dls, pinv, weighted_pinv
from .solutions import Solutions
from .trig_equations import InfiniteSolutionsError, NoSolutionError, wrap_angle

__all__ = [
    "IKConvergenceError",
    "IKIterate",
    "IKResult",
    "IKSingularJacobianError",
    "InfiniteSolutionsError",
    "NoSolutionError",
    "SingularJacobianError",
    "Solutions",
    "UnreachableError",
    "dls",
    "gradient_method",
    "ik_anthropomorphic",
    "ik_planar_2r",
    "ik_planar_3r",
    "newton_raphson",
    "pinv",
    "weighted_pinv",
]


class UnreachableError(NoSolutionError):
    """The target lies outside the workspace of the arm."""



# ------------------------------------------------------------------------ closed forms

def _planar_2r(x: float, y: float, l1: float, l2: float, tol: float) -> list[tuple[float, float]]:
    """(q1, q2) pairs of the planar 2R; raises on unreachable / continuum."""
    r = math.hypot(x, y)
    r_max, r_min = l1 + l2, abs(l1 - l2)
    eps = tol * r_max
    if r > r_max + eps or r < r_min - eps:
        raise UnreachableError(
            f"Target (x, y) = ({x!r}, {y!r}) at distance {r!r} from the base is outside the "
            f"workspace annulus |l1 - l2| = {r_min!r} <= r <= l1 + l2 = {r_max!r}")
    if r <= eps and r_min <= eps:
        raise InfiniteSolutionsError(
            "Target at the base with l1 = l2: q2 = pi (arm folded) and q1 is arbitrary, "
            "infinitely many solutions", free="q1",
            family=lambda q1: Solutions((np.array([wrap_angle(q1), math.pi]),)))
    theta = math.atan2(y, x)
    if abs(r - r_max) <= eps:                       # outer boundary: stretched arm
        return [(wrap_angle(theta), 0.0)]
    if abs(r - r_min) <= eps:                       # inner boundary: folded arm
        return [(wrap_angle(theta if l1 >= l2 else theta + math.pi), math.pi)]
    c2 = (r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    c2 = min(1.0, max(-1.0, c2))
    sols = []
    for s2 in (math.sqrt((1.0 - c2) * (1.0 + c2)), -math.sqrt((1.0 - c2) * (1.0 + c2))):
        q1 = theta - math.atan2(l2 * s2, l1 + l2 * c2)
        sols.append((wrap_angle(q1), wrap_angle(math.atan2(s2, c2))))
    return sols


def ik_planar_2r(x: float, y: float, l1: float, l2: float, *, tol: float = 1e-12
                 ) -> Solutions:
    """Inverse kinematics of the planar 2R arm, ``x = l1 c1 + l2 c12, y = l1 s1 + l2 s12``.

    ``c2 = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2)``, ``s2 = +-sqrt(1 - c2^2)``,
    ``q2 = atan2(s2, c2)``, ``q1 = atan2(y, x) - atan2(l2 s2, l1 + l2 c2)``.

    Parameters
    ----------
    x, y : float
        Target position [m]; ``l1, l2 > 0`` the link lengths [m].
    tol : float
        Relative tolerance: distances within ``tol (l1 + l2)`` of a boundary count as on it.

    Returns
    -------
    Solutions of ndarray, shape (2,)
        ``(q1, q2)`` [rad]: two solutions, ``sin q2 > 0`` first (elbow on the clockwise
        side of the base-target line, "elbow down" in Siciliano et al. 2.12.1), then
        ``sin q2 < 0``; one on the boundary ``r = l1 + l2`` or ``r = |l1 - l2|``.

    Raises
    ------
    UnreachableError
        If ``r = ||(x, y)||`` is outside ``[|l1 - l2|, l1 + l2]``.
    InfiniteSolutionsError
        At the base with ``l1 = l2``: ``q2 = pi``, ``q1`` free (``family(q1)``).

    Examples
    --------
    >>> [np.round(q, 6).tolist() for q in ik_planar_2r(1.0, 1.0, 1.0, 1.0)]
    [[0.0, 1.570796], [1.570796, -1.570796]]
    >>> len(ik_planar_2r(2.0, 0.0, 1.0, 1.0))  # stretched: one solution
    1
    """
    x, y = check_real("x", x), check_real("y", y)
    l1, l2 = check_length("l1", l1), check_length("l2", l2)
    return Solutions(np.array(s) for s in _planar_2r(x, y, l1, l2, tol))


def ik_planar_3r(x: float, y: float, phi: float, l1: float, l2: float, l3: float, *,
                 tol: float = 1e-12) -> Solutions:
    """Inverse kinematics of the planar 3R arm with end-effector orientation
    ``phi = q1 + q2 + q3``: ``x = l1 c1 + l2 c12 + l3 c123`` (same for ``y`` with sines).

    The wrist ``(x - l3 cos phi, y - l3 sin phi)`` is solved as a planar 2R
    (:func:`ik_planar_2r`), then ``q3 = phi - q1 - q2`` (wrapped).

    Returns
    -------
    Solutions of ndarray, shape (3,)
        ``(q1, q2, q3)`` [rad]; two solutions (``sin q2 > 0`` first), one on the boundary.

    Raises
    ------
    UnreachableError
        If the wrist point is outside the 2R annulus.
    InfiniteSolutionsError
        If the wrist is at the base and ``l1 = l2`` (``family(q1)``).

    Examples
    --------
    >>> sols = ik_planar_3r(2.0, 1.0, math.pi / 2, 1.0, 1.0, 1.0)
    >>> [np.round(q, 6).tolist() for q in sols]
    [[0.0, 0.0, 1.570796]]
    """
    x, y, phi = check_real("x", x), check_real("y", y), check_real("phi", phi)
    l1, l2, l3 = check_length("l1", l1), check_length("l2", l2), check_length("l3", l3, allow_zero=True)
    wx, wy = x - l3 * math.cos(phi), y - l3 * math.sin(phi)
    try:
        pairs = _planar_2r(wx, wy, l1, l2, tol)
    except InfiniteSolutionsError as err:
        raise InfiniteSolutionsError(
            f"{err} (wrist point at the base); q3 = phi - q1 - pi", free="q1",
            family=lambda q1: Solutions((np.array([wrap_angle(q1), math.pi, wrap_angle(phi - q1 - math.pi)]),))
        ) from None
    except UnreachableError as err:
        raise UnreachableError(f"Wrist point (x - l3 cos phi, y - l3 sin phi) = ({wx!r}, {wy!r}) "
                               f"is unreachable: {err}") from None
    return Solutions(np.array([q1, q2, wrap_angle(phi - q1 - q2)]) for q1, q2 in pairs)


def ik_anthropomorphic(p: Any, d1: float = 0.0, a2: float | None = None,
                       a3: float | None = None, *, tol: float = 1e-12) -> Solutions:
    """Inverse kinematics of the anthropomorphic 3R arm (Siciliano et al., sec. 2.9.4,
    2.12.4): DH rows ``(alpha, a, d, theta) = (pi/2, 0, d1, q1), (0, a2, 0, q2), (0, a3, 0, q3)``,
    so that ``p = (c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23), d1 + a2 s2 + a3 s23)``.

    ``q1 = atan2(py, px)`` (shoulder front) or ``q1 + pi`` (shoulder back); with
    ``rho = c1 px + s1 py = +-sqrt(px^2 + py^2)`` the pair ``(q2, q3)`` solves the planar
    2R ``rho = a2 c2 + a3 c23, pz - d1 = a2 s2 + a3 s23`` (:func:`ik_planar_2r`).

    Parameters
    ----------
    p : array_like, shape (3,)
        Target position of the wrist (end of link 3) [m].
    d1 : float
        Base height [m], default 0; ``a2, a3 > 0`` link lengths [m] (required; call as
        ``ik_anthropomorphic(p, d1, a2, a3)`` or ``ik_anthropomorphic(p, a2=.., a3=..)``).

    Returns
    -------
    Solutions of ndarray, shape (3,)
        Four solutions in the order (front, elbow up), (front, elbow down),
        (back, elbow up), (back, elbow down) — Siciliano's shoulder right/left x elbow
        up/down; "elbow up" means the elbow lies above the shoulder-wrist line
        (``sin q3 < 0`` in front, ``> 0`` at the back). Two (front, back) when the point
        is on the sphere boundary ``|a2 - a3|`` or ``a2 + a3`` around the shoulder.

    Raises
    ------
    UnreachableError
        If ``||(px, py, pz - d1)||`` is outside ``[|a2 - a3|, a2 + a3]``.
    InfiniteSolutionsError
        If ``px = py = 0`` (point on the z0 axis, a shoulder singularity): ``q1`` is
        arbitrary and ``family(q1)`` gives the elbow solutions; if moreover the point
        is the shoulder with ``a2 = a3``, ``q2`` is free too (``family(q1, q2)``).

    Examples
    --------
    >>> sols = ik_anthropomorphic([1.0, 0.0, 1.0], a2=1.0, a3=1.0)
    >>> [np.round(q, 6).tolist() for q in sols[:2]]
    [[0.0, 1.570796, -1.570796], [0.0, 0.0, 1.570796]]
    >>> len(sols)
    4
    """
    if a2 is None or a3 is None:
        raise ValueError(f"Expected link lengths a2 and a3, got a2={a2!r}, a3={a3!r}")
    p = check_vector("p", p, 3)
    d1, a2, a3 = check_real("d1", d1), check_length("a2", a2), check_length("a3", a3)
    px, py, z = float(p[0]), float(p[1]), float(p[2]) - d1
    r = math.hypot(px, py)
    if r <= tol * (a2 + a3):
        try:
            pairs = _planar_2r(0.0, z, a2, a3, tol)
        except InfiniteSolutionsError:
            raise InfiniteSolutionsError(
                "The point is the shoulder (on the z0 axis at height d1) and a2 = a3: q3 = pi, "
                "q1 and q2 are arbitrary", free="q1, q2",
                family=lambda q1, q2: Solutions((np.array([wrap_angle(q1), wrap_angle(q2), math.pi]),))
            ) from None
        raise InfiniteSolutionsError(
            f"The point ({px!r}, {py!r}, {p[2]!r}) is on the z0 axis (px = py = 0): shoulder "
            "singularity, q1 is arbitrary and infinitely many solutions exist", free="q1",
            family=lambda q1: Solutions(np.array([wrap_angle(q1), q2, q3]) for q2, q3 in pairs))
    sols = []
    q1 = math.atan2(py, px)
    for shoulder, rho in ((q1, r), (wrap_angle(q1 + math.pi), -r)):
        pairs = _planar_2r(rho, z, a2, a3, tol)
        if len(pairs) == 2 and rho > 0:             # planar order is sin q3 > 0 first
            pairs = pairs[::-1]
        sols.extend(np.array([shoulder, q2, q3]) for q2, q3 in pairs)
    return Solutions(sols)
