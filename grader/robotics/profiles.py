"""The interface every joint trajectory of the package implements (:class:`Profile`),
its peaks and samples, and the checks of durations, bounds and derivative orders
shared by :mod:`.polynomials`, :mod:`.trapezoidal`, :mod:`.splines`,
:mod:`.trajectories` and :mod:`.time_scaling`.

Every profile evaluates ``position``, ``velocity``, ``acceleration`` and ``jerk`` on
floats (giving floats) or arrays (giving arrays of the same shape). Outside
``[t_start, t_end]`` the end states are held: the joint keeps its boundary velocity
with zero acceleration, ``q(t) = q(t_end) + v(t_end) (t - t_end)`` after the end
(likewise before the start) -- for a rest-to-rest profile this simply holds the end
position at rest.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import NamedTuple

import numpy as np

__all__ = [
    "ORDERS",
    "InfeasibleTrajectoryError",
    "Peak",
    "Profile",
    "Samples",
    "check_duration",
    "check_finite",
    "check_limit",
    "check_order",
]

ORDERS = (0, 1, 2, 3)
"""The derivative orders a profile evaluates: position, velocity, acceleration, jerk."""


class InfeasibleTrajectoryError(ValueError):
    """The requested motion cannot meet its bounds (or its duration is too short)."""


class Peak(NamedTuple):
    """Largest ``|f|`` of one derivative over the profile's time interval.

    ``magnitude = |value|``; ``value`` is signed; ``time`` is the first instant [s]
    at which it is reached.
    """

    magnitude: float
    value: float
    time: float


class Samples(NamedTuple):
    """Evenly spaced samples of a trajectory (arrays of equal length)."""

    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


def check_duration(T: float, name: str = "duration T") -> float:
    """Coerce ``T`` to a float and check that it is positive and finite.

    >>> check_duration(2)
    2.0
    >>> check_duration(-1)
    Traceback (most recent call last):
    ...
    ValueError: Expected a positive, finite duration T [s], got -1
    """
    try:
        value = float(T)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a positive, finite {name} [s], got {T!r}") from None
    if not (value > 0 and math.isfinite(value)):
        raise ValueError(f"Expected a positive, finite {name} [s], got {T!r}")
    return value


def check_limit(value: float | None, name: str, *, optional: bool = True) -> float | None:
    """Coerce a bound such as ``v_max`` to a positive float (``None`` = no bound).

    >>> check_limit(2, "v_max")
    2.0
    >>> check_limit(0, "a_max")
    Traceback (most recent call last):
    ...
    ValueError: Expected a positive a_max, got 0
    """
    if value is None and optional:
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a positive {name}, got {value!r}") from None
    if not (x > 0 and not math.isnan(x)):
        raise ValueError(f"Expected a positive {name}, got {value!r}")
    return x


def check_finite(name: str, value: float) -> float:
    """A finite number as a float.

    >>> check_finite("q0", "inf")
    Traceback (most recent call last):
    ...
    ValueError: Expected a finite number for q0, got 'inf'
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a finite number for {name}, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"Expected a finite number for {name}, got {value!r}")
    return x


def check_order(order: int) -> int:
    """A derivative order: 0 (position), 1, 2 or 3 (jerk)."""
    if order not in ORDERS:
        raise ValueError(f"Expected a derivative order 0, 1, 2 or 3, got {order!r}")
    return order


class Profile(ABC):
    """Interface of a one-joint trajectory ``q(t)`` on ``[t_start, t_start + T]``.

    Subclasses give the duration ``T``, the derivatives inside the interval
    (``_evaluate``) and exact peaks (``peak``). Outside the interval the end states
    are held (boundary velocity kept, zero acceleration and jerk), see the module
    docstring.
    """

    __slots__ = ()
    T: float

    @property
    def t_start(self) -> float:
        """Start time [s] (0 unless the profile says otherwise)."""
        return 0.0

    @property
    def t_end(self) -> float:
        """End time ``t_start + T`` [s]."""
        return self.t_start + self.T

    @abstractmethod
    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        """Derivative ``order`` at times already clipped into ``[t_start, t_end]``."""

    @abstractmethod
    def peak(self, order: int) -> Peak:
        """Exact peak of ``|d^order q / dt^order|`` over ``[t_start, t_end]``."""

    def derivative(self, t, order: int = 0):
        """``d^order q/dt^order`` at ``t`` (float or array), end states held outside."""
        check_order(order)
        arr = np.asarray(t, dtype=float)
        t0, t1 = self.t_start, self.t_end
        if arr.size == 0 or (arr.min() >= t0 and arr.max() <= t1):  # fast path: all inside
            out = np.asarray(self._evaluate(arr, order), dtype=float)
            return float(out) if out.ndim == 0 else out
        out = np.asarray(self._evaluate(np.clip(arr, t0, t1), order), dtype=float)
        before, after = arr < t0, arr > t1
        if order >= 2 and (before.any() or after.any()):
            out = np.where(before | after, 0.0, out)
        elif order == 0:
            if before.any():
                v0 = float(self._evaluate(np.asarray(t0), 1))
                out = np.where(before, out + v0 * (arr - t0), out)
            if after.any():
                v1 = float(self._evaluate(np.asarray(t1), 1))
                out = np.where(after, out + v1 * (arr - t1), out)
        return float(out) if out.ndim == 0 else out

    def position(self, t):
        """Position ``q(t)`` [rad or m]."""
        return self.derivative(t, 0)

    def velocity(self, t):
        """Velocity ``dq/dt`` [unit/s]."""
        return self.derivative(t, 1)

    def acceleration(self, t):
        """Acceleration ``d^2q/dt^2`` [unit/s^2]."""
        return self.derivative(t, 2)

    def jerk(self, t):
        """Jerk ``d^3q/dt^3`` [unit/s^3] (zero between the switches of a piecewise profile)."""
        return self.derivative(t, 3)

    def evaluate(self, t):
        """``(position, velocity, acceleration)`` at ``t`` in one call."""
        return self.position(t), self.velocity(t), self.acceleration(t)

    def sample(self, n: int = 101) -> Samples:
        """``n >= 2`` evenly spaced samples over ``[t_start, t_end]``."""
        if int(n) != n or n < 2:
            raise ValueError(f"Expected a whole number of samples n >= 2, got {n!r}")
        t = np.linspace(self.t_start, self.t_end, int(n))
        return Samples(t, *self.evaluate(t))

    @property
    def displacement(self) -> float:
        """``q(t_end) - q(t_start)`` (signed)."""
        return self.position(self.t_end) - self.position(self.t_start)

    @property
    def peak_velocity(self) -> float:
        """Largest ``|qdot|`` over the motion."""
        return self.peak(1).magnitude

    @property
    def peak_acceleration(self) -> float:
        """Largest ``|qddot|`` over the motion."""
        return self.peak(2).magnitude

    @property
    def peak_jerk(self) -> float:
        """Largest ``|jerk|`` over the motion (``inf`` where the acceleration jumps)."""
        return self.peak(3).magnitude

    @property
    def peak_velocity_signed(self) -> float:
        """The velocity, with its sign, where ``|qdot|`` is largest."""
        return self.peak(1).value

    @property
    def peak_acceleration_signed(self) -> float:
        """The acceleration, with its sign, where ``|qddot|`` is largest."""
        return self.peak(2).value
