"""Inverse kinematics: closed forms of textbook arms, Newton-Raphson and gradient
iterations, pseudo-inverse and damped least squares (sections 4 and 8.1-8.2 of the
notes; errata 15-18).

Closed forms return a tuple of joint vectors (numpy, radians wrapped to ``(-pi, pi]``)
and raise :class:`UnreachableError` outside the workspace and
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
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy

from .trig_equations import InfiniteSolutionsError, NoSolutionError, wrap_angle

__all__ = [
    "IKConvergenceError",
    "IKIterate",
    "IKResult",
    "InfiniteSolutionsError",
    "NoSolutionError",
    "SingularJacobianError",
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


# ----------------------------------------------------------------------------- helpers

def _real(name: str, value: Any) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a real number for {name}, got {value!r}") from None
    if isinstance(value, bool) or not math.isfinite(x):
        raise ValueError(f"Expected a finite real number for {name}, got {value!r}")
    return x


def _length(name: str, value: Any, allow_zero: bool = False) -> float:
    x = _real(name, value)
    if x < 0 or (x == 0 and not allow_zero):
        raise ValueError(f"Expected a {'non-negative' if allow_zero else 'positive'} link "
                         f"length {name}, got {value!r}")
    return x


def _is_symbolic(x: Any) -> bool:
    if isinstance(x, sympy.MatrixBase | sympy.Basic):
        return True
    if isinstance(x, np.ndarray) and x.dtype != object:
        return False
    try:
        arr = np.asarray(x, dtype=object)
    except ValueError:
        return False
    return any(isinstance(e, sympy.Basic) for e in arr.flat)


def _as_matrix(name: str, value: Any) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a numeric matrix for {name}, got {value!r}") from None
    if a.ndim != 2 or not np.all(np.isfinite(a)):
        raise ValueError(f"Expected a finite 2-D matrix for {name}, got shape {a.shape}: {value!r}")
    return a


def _as_vector(name: str, value: Any, size: int | None = None) -> np.ndarray:
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a numeric vector for {name}, got {value!r}") from None
    if v.ndim == 2 and 1 in v.shape:
        v = v.reshape(-1)
    if v.ndim != 1 or (size is not None and v.size != size) or not np.all(np.isfinite(v)):
        want = f"a finite vector of length {size}" if size is not None else "a finite 1-D vector"
        raise ValueError(f"Expected {want} for {name}, got shape {v.shape}: {value!r}")
    return v


def _as_sym_matrix(name: str, value: Any) -> sympy.Matrix:
    m = value if isinstance(value, sympy.MatrixBase) else sympy.Matrix(value)
    if m.rows == 0 and m.cols == 0:
        raise ValueError(f"Expected a non-empty matrix for {name}, got {value!r}")
    return sympy.Matrix(m)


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
            family=lambda q1: (np.array([wrap_angle(q1), math.pi]),))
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
                 ) -> tuple[np.ndarray, ...]:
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
    tuple of ndarray, shape (2,)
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
    x, y = _real("x", x), _real("y", y)
    l1, l2 = _length("l1", l1), _length("l2", l2)
    return tuple(np.array(s) for s in _planar_2r(x, y, l1, l2, tol))


def ik_planar_3r(x: float, y: float, phi: float, l1: float, l2: float, l3: float, *,
                 tol: float = 1e-12) -> tuple[np.ndarray, ...]:
    """Inverse kinematics of the planar 3R arm with end-effector orientation
    ``phi = q1 + q2 + q3``: ``x = l1 c1 + l2 c12 + l3 c123`` (same for ``y`` with sines).

    The wrist ``(x - l3 cos phi, y - l3 sin phi)`` is solved as a planar 2R
    (:func:`ik_planar_2r`), then ``q3 = phi - q1 - q2`` (wrapped).

    Returns
    -------
    tuple of ndarray, shape (3,)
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
    x, y, phi = _real("x", x), _real("y", y), _real("phi", phi)
    l1, l2, l3 = _length("l1", l1), _length("l2", l2), _length("l3", l3, allow_zero=True)
    wx, wy = x - l3 * math.cos(phi), y - l3 * math.sin(phi)
    try:
        pairs = _planar_2r(wx, wy, l1, l2, tol)
    except InfiniteSolutionsError as err:
        raise InfiniteSolutionsError(
            f"{err} (wrist point at the base); q3 = phi - q1 - pi", free="q1",
            family=lambda q1: (np.array([wrap_angle(q1), math.pi, wrap_angle(phi - q1 - math.pi)]),)
        ) from None
    except UnreachableError as err:
        raise UnreachableError(f"Wrist point (x - l3 cos phi, y - l3 sin phi) = ({wx!r}, {wy!r}) "
                               f"is unreachable: {err}") from None
    return tuple(np.array([q1, q2, wrap_angle(phi - q1 - q2)]) for q1, q2 in pairs)


def ik_anthropomorphic(p: Any, d1: float = 0.0, a2: float | None = None,
                       a3: float | None = None, *, tol: float = 1e-12) -> tuple[np.ndarray, ...]:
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
    tuple of ndarray, shape (3,)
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
    p = _as_vector("p", p, 3)
    d1, a2, a3 = _real("d1", d1), _length("a2", a2), _length("a3", a3)
    px, py, z = float(p[0]), float(p[1]), float(p[2]) - d1
    r = math.hypot(px, py)
    if r <= tol * (a2 + a3):
        try:
            pairs = _planar_2r(0.0, z, a2, a3, tol)
        except InfiniteSolutionsError:
            raise InfiniteSolutionsError(
                "The point is the shoulder (on the z0 axis at height d1) and a2 = a3: q3 = pi, "
                "q1 and q2 are arbitrary", free="q1, q2",
                family=lambda q1, q2: (np.array([wrap_angle(q1), wrap_angle(q2), math.pi]),)
            ) from None
        raise InfiniteSolutionsError(
            f"The point ({px!r}, {py!r}, {p[2]!r}) is on the z0 axis (px = py = 0): shoulder "
            "singularity, q1 is arbitrary and infinitely many solutions exist", free="q1",
            family=lambda q1: tuple(np.array([wrap_angle(q1), q2, q3]) for q2, q3 in pairs))
    sols = []
    q1 = math.atan2(py, px)
    for shoulder, rho in ((q1, r), (wrap_angle(q1 + math.pi), -r)):
        pairs = _planar_2r(rho, z, a2, a3, tol)
        if len(pairs) == 2 and rho > 0:             # planar order is sin q3 > 0 first
            pairs = pairs[::-1]
        sols.extend(np.array([shoulder, q2, q3]) for q2, q3 in pairs)
    return tuple(sols)


# ----------------------------------------------------------------------- numeric IK

@dataclass(frozen=True)
class IKIterate:
    """One iterate: ``q_k``, ``f(q_k)``, ``e_k = r_d - f(q_k)``, ``||e_k||`` and the step
    ``q_{k+1} - q_k`` taken from it (``None`` for the last iterate)."""

    k: int
    q: np.ndarray
    f: np.ndarray
    error: np.ndarray
    error_norm: float
    step: np.ndarray | None


@dataclass(frozen=True)
class IKResult:
    """History and outcome of an iterative IK run.

    ``status`` is one of ``"converged"`` (``||e|| <= tol``), ``"max_iter"``,
    ``"small_step"`` (``||dq|| <= step_tol`` with ``||e|| > tol``), ``"stalled"``
    (gradient: ``e`` in ``N(J^T)``), ``"diverged"`` (non-finite values), and
    ``"singular"`` in the result carried by a :class:`SingularJacobianError`.
    """

    method: str
    history: tuple[IKIterate, ...]
    converged: bool
    status: str
    message: str

    @property
    def q(self) -> np.ndarray:
        """Last iterate."""
        return self.history[-1].q

    @property
    def qs(self) -> np.ndarray:
        """All iterates ``q_0 .. q_K``, shape (K + 1, n)."""
        return np.array([it.q for it in self.history])

    @property
    def errors(self) -> np.ndarray:
        """Error norms ``||e_0|| .. ||e_K||``, shape (K + 1,)."""
        return np.array([it.error_norm for it in self.history])

    @property
    def iterations(self) -> int:
        """Number of updates performed, ``K``."""
        return len(self.history) - 1


class IKConvergenceError(ArithmeticError):
    """An iterative IK run failed; ``result`` holds the :class:`IKResult` with the history."""

    def __init__(self, message: str, result: IKResult):
        super().__init__(message)
        self.result = result


class SingularJacobianError(IKConvergenceError):
    """Newton's step is undefined: ``J(q_k)`` is rank deficient at the iterate ``q``."""

    def __init__(self, message: str, result: IKResult, q: np.ndarray, jacobian: np.ndarray):
        super().__init__(message, result)
        self.q = q
        self.jacobian = jacobian


class _Stop(Exception):
    def __init__(self, status: str, message: str):
        super().__init__(message)
        self.status, self.message = status, message


def _iterate(method: str, f: Callable, jac: Callable, r_d: Any, q0: Any, step_rule: Callable,
             tol: float, step_tol: float, max_iter: int, raise_on_failure: bool) -> IKResult:
    if not callable(f) or not callable(jac):
        raise ValueError(f"Expected callables f(q) and J(q), got {f!r} and {jac!r}")
    if int(max_iter) != max_iter or max_iter < 0:
        raise ValueError(f"Expected a whole max_iter >= 0, got {max_iter!r}")
    if not (tol >= 0 and step_tol >= 0):
        raise ValueError(f"Expected tolerances >= 0, got tol={tol!r}, step_tol={step_tol!r}")
    r_d = _as_vector("r_d", r_d)
    q = _as_vector("q0", q0).copy()
    m, n = r_d.size, q.size
    history: list[IKIterate] = []
    last_step = None
    while True:
        k = len(history)
        fq = np.asarray(f(q.copy()), dtype=float).reshape(-1)
        if fq.size != m:
            raise ValueError(f"Expected f(q) of length {m} (as r_d), got {fq.size}")
        e = r_d - fq
        en = float(np.linalg.norm(e))
        status = None
        if not (np.all(np.isfinite(fq)) and np.all(np.isfinite(q))):
            status, msg = "diverged", f"non-finite values at iteration {k}"
        elif en <= tol:
            status, msg = "converged", f"||e|| = {en:.3g} <= tol = {tol:.3g} after {k} iterations"
        elif last_step is not None and float(np.linalg.norm(last_step)) <= step_tol:
            status, msg = "small_step", (f"step norm <= step_tol = {step_tol:.3g} with "
                                         f"||e|| = {en:.3g} > tol after {k} iterations")
        elif k >= max_iter:
            status, msg = "max_iter", f"max_iter = {max_iter} reached with ||e|| = {en:.3g} > tol"
        if status is None:
            jq = np.asarray(jac(q.copy()), dtype=float)
            if jq.shape != (m, n):
                raise ValueError(f"Expected J(q) of shape ({m}, {n}), got {jq.shape}")
            try:
                dq = step_rule(jq, e)
            except _Stop as stop:
                history.append(IKIterate(k, q.copy(), fq, e, en, None))
                result = IKResult(method, tuple(history), False, stop.status,
                                  f"{stop.message} at iteration {k}, q = {q.tolist()}")
                if stop.status == "singular":
                    raise SingularJacobianError(f"{method}: {result.message}", result, q.copy(), jq)
                if raise_on_failure:
                    raise IKConvergenceError(f"{method} failed: {result.message}", result) from None
                return result
            history.append(IKIterate(k, q.copy(), fq, e, en, dq))
            q = q + dq
            last_step = dq
            continue
        history.append(IKIterate(k, q.copy(), fq, e, en, None))
        result = IKResult(method, tuple(history), status == "converged", status, msg)
        if raise_on_failure and not result.converged:
            raise IKConvergenceError(f"{method} failed: {msg}", result)
        return result


def newton_raphson(f: Callable, J: Callable, r_d: Any, q0: Any, *, tol: float = 1e-10,
                   step_tol: float = 1e-14, max_iter: int = 100, singular_tol: float = 1e-12,
                   raise_on_failure: bool = False) -> IKResult:
    """Newton-Raphson inverse kinematics (eqs. 20-22, errata 15-16)::

        q_{k+1} = q_k + J^{-1}(q_k) (r_d - f(q_k))     (J^+ when J is m x n, m != n)

    Parameters
    ----------
    f : callable
        Direct kinematics ``q (n,) -> r (m,)``.
    J : callable
        Its Jacobian ``q -> (m, n)`` (analytic Jacobian ``df/dq``).
    r_d, q0 : array_like
        Desired task vector (m,) and initial guess (n,).
    tol, step_tol : float
        Stop when ``||e_k|| <= tol`` (converged) or ``||q_k - q_{k-1}|| <= step_tol``.
    max_iter : int
        Number of updates at most: ``max_iter=2`` returns ``q_0, q_1, q_2``.
    singular_tol : float
        ``J`` counts as singular if ``sigma_min <= singular_tol sigma_max``.
    raise_on_failure : bool
        Raise :class:`IKConvergenceError` instead of returning ``converged=False``.

    Returns
    -------
    IKResult
        History of ``(q_k, f(q_k), e_k, ||e_k||)``, ``converged`` and ``status``.

    Raises
    ------
    SingularJacobianError
        If ``J(q_k)`` is rank deficient (carries ``q``, ``jacobian`` and the history).

    Examples
    --------
    >>> f = lambda q: np.array([math.cos(q[0]) + math.cos(q[0] + q[1]),
    ...                         math.sin(q[0]) + math.sin(q[0] + q[1])])
    >>> J = lambda q: np.array([[-math.sin(q[0]) - math.sin(q[0] + q[1]), -math.sin(q[0] + q[1])],
    ...                         [math.cos(q[0]) + math.cos(q[0] + q[1]), math.cos(q[0] + q[1])]])
    >>> res = newton_raphson(f, J, [0.5, 1.5], [0.0, math.pi / 2], max_iter=1)
    >>> np.round(res.qs, 6).tolist()       # J(q0) = [[-1, -1], [1, 0]], e0 = (-0.5, 0.5)
    [[0.0, 1.570796], [0.5, 1.570796]]
    >>> newton_raphson(f, J, [0.5, 1.5], [0.0, math.pi / 2]).converged
    True
    """
    if not singular_tol >= 0:
        raise ValueError(f"Expected singular_tol >= 0, got {singular_tol!r}")

    def step(jq: np.ndarray, e: np.ndarray) -> np.ndarray:
        s = np.linalg.svd(jq, compute_uv=False)
        if s.size == 0 or s[0] == 0 or s[-1] <= singular_tol * s[0]:
            smin = float(s[-1]) if s.size else 0.0
            raise _Stop("singular", f"singular Jacobian (sigma_min = {smin:.3g}, rank < "
                                    f"{min(jq.shape)}): the Newton step is undefined")
        if jq.shape[0] == jq.shape[1]:
            return np.linalg.solve(jq, e)
        return pinv(jq) @ e

    return _iterate("Newton-Raphson", f, J, r_d, q0, step, tol, step_tol, max_iter,
                    raise_on_failure)


def gradient_method(f: Callable, J: Callable, r_d: Any, q0: Any, alpha: float, *,
                    tol: float = 1e-10, step_tol: float = 1e-14, max_iter: int = 1000,
                    stall_tol: float = 1e-10, raise_on_failure: bool = False) -> IKResult:
    """Gradient (Jacobian-transpose) inverse kinematics (eq. 23 with erratum 17)::

        q_{k+1} = q_k + alpha J^T(q_k) (r_d - f(q_k))

    a descent step on ``||r_d - f(q)||^2 / 2``. Arguments as in :func:`newton_raphson`;
    ``alpha > 0`` is the step size. It stalls (``status="stalled"``) when
    ``||J^T e|| <= stall_tol ||J|| ||e||`` with ``||e|| > tol``: ``e`` lies in ``N(J^T)``
    (erratum 18) — a local minimum of the error, e.g. an unreachable target, or a
    singular configuration with the error along the lost direction.

    Examples
    --------
    >>> f = lambda q: np.array([math.cos(q[0]) + math.cos(q[0] + q[1]),
    ...                         math.sin(q[0]) + math.sin(q[0] + q[1])])
    >>> J = lambda q: np.array([[-math.sin(q[0]) - math.sin(q[0] + q[1]), -math.sin(q[0] + q[1])],
    ...                         [math.cos(q[0]) + math.cos(q[0] + q[1]), math.cos(q[0] + q[1])]])
    >>> res = gradient_method(f, J, [0.5, 1.5], [0.0, math.pi / 2], alpha=0.5, max_iter=1)
    >>> np.round(res.q, 6).tolist()        # q0 + 0.5 J^T e0 = q0 + 0.5 (1, 0.5)
    [0.5, 1.820796]
    >>> gradient_method(f, J, [0.5, 0.0], [0.0, 0.0], alpha=0.5).status  # e in N(J^T)
    'stalled'
    """
    a = _real("alpha", alpha)
    if a <= 0:
        raise ValueError(f"Expected a positive step size alpha, got {alpha!r}")
    if not stall_tol >= 0:
        raise ValueError(f"Expected stall_tol >= 0, got {stall_tol!r}")

    def step(jq: np.ndarray, e: np.ndarray) -> np.ndarray:
        g = jq.T @ e
        gn, scale = float(np.linalg.norm(g)), float(np.linalg.norm(jq, 2) * np.linalg.norm(e))
        if gn <= stall_tol * scale or gn == 0.0:
            raise _Stop("stalled", f"stalled: e (||e|| = {float(np.linalg.norm(e)):.3g}) lies "
                                   f"in the null space of J^T (||J^T e|| = {gn:.3g}), the step "
                                   "alpha J^T e vanishes")
        return a * g

    return _iterate("gradient method", f, J, r_d, q0, step, tol, step_tol, max_iter,
                    raise_on_failure)


# ------------------------------------------------------------ pseudo-inverse and DLS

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
    if _is_symbolic(J):
        a = _as_sym_matrix("J", J)
        m, n = a.shape
        rank = a.rank()
        if rank == m:
            out = a.T * (a * a.T).inv()
        elif rank == n:
            out = (a.T * a).inv() * a.T
        else:
            out = a.pinv()
        return out.applyfunc(sympy.simplify) if simplify else out
    a = _as_matrix("J", J)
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
    if _is_symbolic(J) or _is_symbolic(damping) or _is_symbolic(v):
        a = _as_sym_matrix("J", J)
        vv = _as_sym_matrix("v", v)
        if vv.rows != a.rows:
            raise ValueError(f"Expected v with {a.rows} rows (rows of J), got shape {vv.shape}")
        return a.T * (a * a.T + damping * sympy.eye(a.rows)).inv() * vv
    a = _as_matrix("J", J)
    lam = _real("damping", damping)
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
    a = _as_matrix("J", J)
    w = _as_matrix("W", W)
    m, n = a.shape
    if w.shape != (n, n) or not np.allclose(w, w.T) or np.any(np.linalg.eigvalsh(w) <= 0):
        raise ValueError(f"Expected a symmetric positive definite W of shape ({n}, {n}), "
                         f"got {w.tolist()}")
    if np.linalg.matrix_rank(a) < m:
        raise ValueError(f"Expected J of full row rank {m}, got rank {np.linalg.matrix_rank(a)}")
    wi_jt = np.linalg.solve(w, a.T)
    return wi_jt @ np.linalg.inv(a @ wi_jt)
