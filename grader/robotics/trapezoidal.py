"""Bang-bang and bang-coast-bang (trapezoidal velocity) profiles (section 9.2 of the
notes, errata 33-38).

A rest-to-rest move of signed length ``dq`` (``L = |dq|``) with acceleration ``a``
and cruise speed ``v`` (both magnitudes), switch time ``T_s = v / a`` and duration
``T`` is, with ``s = sign(dq)``::

    q(t) = q_0 + s a t^2 / 2             0 <= t < T_s         qdot = s a t
    q(t) = q_0 + s v (t - T_s / 2)       T_s <= t < T - T_s   qdot = s v
    q(t) = q_f - s a (T - t)^2 / 2       T - T_s <= t <= T    qdot = s a (T - t)

(the third branch with ``(T - t)``, errata 34 and 36). The *minimum-time* profile for
``|qdot| <= V``, ``|qddot| <= A`` coasts iff ``L > V^2 / A`` (erratum 33); then
``T_s = V / A``, coast ``T_c = L/V - V/A`` and ``T = L/V + V/A`` (errata 37-38).
Otherwise it is a bang-bang, ``T = 2 sqrt(L/A)`` with peak speed ``sqrt(L A) <= V``
(erratum 35). The acceleration is right-continuous at the switches; the jerk is zero
between them (the acceleration jumps, so ``peak_jerk`` is infinite).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .profiles import InfeasibleTrajectoryError, Peak, Profile, check_duration, check_finite, check_limit, check_order

__all__ = [
    "TrapezoidalProfile",
    "bang_bang",
    "bang_bang_with_time",
    "has_coast_phase",
    "trapezoidal",
    "trapezoidal_minimum_time",
    "trapezoidal_with_time",
]

_REL = 1e-9  # relative slack of the consistency checks


@dataclass(frozen=True)
class TrapezoidalProfile(Profile):
    """Rest-to-rest bang-coast-bang profile (bang-bang when there is no coast).

    Parameters
    ----------
    q0 : float
        Start position.
    dq : float
        Signed displacement ``q_f - q_0`` (negative moves are fine).
    v, a : float
        Cruise speed and acceleration magnitudes (``v = a T_s``).
    Ts, T : float
        Switch (acceleration) time and total duration [s], ``0 <= Ts <= T/2`` and
        ``|dq| = v (T - Ts)``.

    Use the constructors :func:`trapezoidal`, :func:`bang_bang`,
    :func:`bang_bang_with_time` and :func:`trapezoidal_with_time`.

    Examples
    --------
    >>> p = trapezoidal(3.0, 1.0, 1.0)            # L > V^2/A: coast
    >>> p.has_coast, p.Ts, p.Tc, p.T
    (True, 1.0, 2.0, 4.0)
    >>> p.position(2.0), p.velocity(3.5), p.acceleration(3.5)
    (1.5, 0.5, -1.0)
    """

    q0: float
    dq: float
    v: float
    a: float
    Ts: float
    T: float

    def __post_init__(self):
        for name in ("q0", "dq", "v", "a", "Ts", "T"):
            object.__setattr__(self, name, check_finite(name, getattr(self, name)))
        L, v, a, Ts, T = abs(self.dq), self.v, self.a, self.Ts, self.T
        if min(v, a, Ts, T) < 0:
            raise ValueError(f"Expected v, a, Ts, T >= 0, got v={v}, a={a}, Ts={Ts}, T={T}")
        if Ts > T / 2 * (1 + _REL):
            raise ValueError(f"Expected Ts <= T/2, got Ts={Ts}, T={T}")
        if abs(v - a * Ts) > _REL * max(v, a * Ts) or abs(L - v * (T - Ts)) > _REL * max(L, v * T):
            raise ValueError(
                "Expected consistent values v = a Ts and |dq| = v (T - Ts), got "
                f"v={v}, a={a}, Ts={Ts}, T={T}, dq={self.dq}"
            )
        if L > 0 and T <= 0:
            raise ValueError(f"Expected a positive duration T for a motion, got T={T}")

    @property
    def L(self) -> float:
        """Distance ``|dq|``."""
        return abs(self.dq)

    @property
    def qf(self) -> float:
        """End position ``q_0 + dq``."""
        return self.q0 + self.dq

    @property
    def Tc(self) -> float:
        """Coast time ``T - 2 Ts`` (0 for a bang-bang)."""
        return max(self.T - 2 * self.Ts, 0.0)

    @property
    def has_coast(self) -> bool:
        """Whether a coast phase of positive length exists."""
        return self.Tc > 0 and self.v > 0

    @property
    def is_bang_bang(self) -> bool:
        """A motion without coast (peak speed reached at one instant, ``T/2``)."""
        return self.v > 0 and not self.has_coast

    def _evaluate(self, t, order):
        s = math.copysign(1.0, self.dq)
        a, v, Ts, T = self.a, self.v, self.Ts, self.T
        up, down = t < Ts, t >= T - Ts
        if order == 0:
            mid = v * (t - Ts / 2)
            q = np.where(up, a * t * t / 2, np.where(down, self.L - a * (T - t) ** 2 / 2, mid))
            if self.L == 0:
                q = np.zeros_like(q)
            return self.q0 + s * q
        if order == 1:
            return s * np.where(up, a * t, np.where(down, a * (T - t), v))
        if order == 2:
            return s * np.where(up, a, np.where(down, -a, 0.0))
        return np.zeros_like(t)

    def peak(self, order: int) -> Peak:
        """Peaks: speed ``v`` first reached at ``Ts``, acceleration ``a`` from ``t = 0``.

        >>> bang_bang(1.0, 4.0).peak(1)
        Peak(magnitude=2.0, value=2.0, time=0.5)
        """
        s = math.copysign(1.0, self.dq)
        if check_order(order) == 0:
            if abs(self.q0) >= abs(self.qf):
                return Peak(abs(self.q0), self.q0, 0.0)
            return Peak(abs(self.qf), self.qf, self.T)
        value = {1: self.v, 2: self.a, 3: math.inf if self.a > 0 else 0.0}[order]
        return Peak(value, s * value, self.Ts if order == 1 else 0.0)


def _distance(L: float) -> tuple[float, float]:
    dq = check_finite("displacement L", L)
    return dq, abs(dq)


def has_coast_phase(L: float, v_max: float, a_max: float) -> bool:
    """Coast test of the minimum-time profile: ``L > V^2 / A`` (eq. 61, erratum 33).

    At equality the speed ``V`` is reached at one instant only: a bang-bang.

    >>> has_coast_phase(1.0, 1.0, 1.0), has_coast_phase(1.5, 1.0, 1.0)
    (False, True)
    """
    L = _distance(L)[1]
    V, A = check_limit(v_max, "v_max", optional=False), check_limit(a_max, "a_max", optional=False)
    return L * A > V * V


def trapezoidal_minimum_time(L: float, v_max: float | None, a_max: float) -> float:
    """Minimum time of a rest-to-rest move of length ``|L|`` [s].

    ``T = L/V + V/A`` if ``L > V^2/A`` (bang-coast-bang), else ``T = 2 sqrt(L/A)``
    (bang-bang; errata 35, 38). ``v_max=None`` means no velocity bound.

    >>> trapezoidal_minimum_time(3.0, 1.0, 1.0), trapezoidal_minimum_time(1.0, 2.0, 1.0)
    (4.0, 2.0)
    """
    return trapezoidal(L, v_max, a_max).T


def trapezoidal(L: float, v_max: float | None, a_max: float, q0: float = 0.0) -> TrapezoidalProfile:
    """Minimum-time rest-to-rest profile of signed length ``L`` under ``|qdot| <= v_max``,
    ``|qddot| <= a_max``: bang-coast-bang if ``|L| > V^2/A``, else bang-bang.

    >>> p = trapezoidal(-1.0, 2.0, 1.0)            # bang-bang, backwards
    >>> p.is_bang_bang, p.T, p.peak_velocity, p.peak_velocity_signed
    (True, 2.0, 1.0, -1.0)
    """
    dq, L = _distance(L)
    A = check_limit(a_max, "a_max", optional=False)
    V = check_limit(v_max, "v_max")
    q0 = check_finite("q0", q0)
    if L == 0:
        return TrapezoidalProfile(q0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if V is not None and L * A > V * V:
        Ts = V / A
        return TrapezoidalProfile(q0, dq, V, A, Ts, L / V + Ts)
    Ts = math.sqrt(L / A)
    return TrapezoidalProfile(q0, dq, math.sqrt(L * A), A, Ts, 2 * Ts)


def bang_bang_with_time(L: float, T: float, q0: float = 0.0) -> TrapezoidalProfile:
    """Bang-bang of signed length ``L`` in the given time ``T``.

    ``A_1 = 4 L / T^2`` and peak speed ``V_1 = 2 L / T`` (reached at ``T/2``), which
    is the notes' ``A_1 = V_1^2 / L`` (section 9.2.2).

    >>> p = bang_bang_with_time(2.0, 4.0)
    >>> p.a, p.v, p.Ts
    (0.5, 1.0, 2.0)
    """
    dq, L = _distance(L)
    T = check_duration(T)
    return TrapezoidalProfile(check_finite("q0", q0), dq, 2 * L / T, 4 * L / T**2, T / 2, T)


def bang_bang(
    L: float, a_max: float, v_max: float | None = None, q0: float = 0.0
) -> TrapezoidalProfile:
    """Minimum-time *bang-bang* (no coast) of signed length ``L``.

    ``T = 2 sqrt(L/A)``; with a velocity bound as well, ``T = max(2 sqrt(L/A), 2 L/V)``
    (a bang-bang peaks at ``2 L / T``), so both bounds hold (erratum 35).

    >>> bang_bang(1.0, 1.0).T, bang_bang(4.0, 1.0, v_max=1.0).T
    (2.0, 8.0)
    """
    dq, L = _distance(L)
    A = check_limit(a_max, "a_max", optional=False)
    V = check_limit(v_max, "v_max")
    if L == 0:
        return TrapezoidalProfile(check_finite("q0", q0), 0.0, 0.0, 0.0, 0.0, 0.0)
    T = 2 * math.sqrt(L / A)
    if V is not None and 2 * L / V > T:
        return bang_bang_with_time(dq, 2 * L / V, q0)
    return trapezoidal(dq, None, A, q0)


def trapezoidal_with_time(
    L: float,
    T: float,
    *,
    a: float | None = None,
    v: float | None = None,
    Ts: float | None = None,
    q0: float = 0.0,
) -> TrapezoidalProfile:
    """Profile of signed length ``L`` lasting exactly ``T``, given one more quantity.

    - ``a`` given: ``v`` solves ``v^2 - a T v + a L = 0`` (``T = L/v + v/a``), the
      smaller root ``v = (a T - sqrt(a^2 T^2 - 4 a L)) / 2``; needs ``a >= 4 L / T^2``.
    - ``v`` given: ``a = v^2 / (v T - L)``, ``Ts = T - L/v``; needs ``L/T < v <= 2L/T``.
    - ``Ts`` given (``0 < Ts <= T/2``): ``v = L / (T - Ts)``, ``a = v / Ts``.

    At the ends of these ranges the profile is a bang-bang (``A_1 = 4L/T^2``,
    ``V_1 = 2L/T``). ``L = 0`` gives a joint at rest for ``T``.

    >>> p = trapezoidal_with_time(3.0, 4.0, a=1.0)
    >>> p.v, p.Ts
    (1.0, 1.0)
    >>> trapezoidal_with_time(3.0, 4.0, v=1.0).a, trapezoidal_with_time(3.0, 4.0, Ts=1.0).a
    (1.0, 1.0)
    """
    dq, L = _distance(L)
    T = check_duration(T)
    q0 = check_finite("q0", q0)
    given = [name for name, x in (("a", a), ("v", v), ("Ts", Ts)) if x is not None]
    if len(given) != 1:
        raise ValueError(f"Expected exactly one of a, v, Ts, got {given or 'none'}")
    if L == 0:
        return TrapezoidalProfile(q0, 0.0, 0.0, 0.0, 0.0, T)
    if a is not None:
        a = check_limit(a, "acceleration a", optional=False)
        disc = a * a * T * T - 4 * a * L
        if disc < -1e-12 * a * a * T * T:
            raise InfeasibleTrajectoryError(
                f"Expected a >= 4 L / T^2 = {4 * L / T**2!r} to cover L = {L!r} in "
                f"T = {T!r}, got a = {a!r}"
            )
        if disc <= 0:
            return bang_bang_with_time(dq, T, q0)
        v = 2 * a * L / (a * T + math.sqrt(disc))  # smaller root, without cancellation
        return TrapezoidalProfile(q0, dq, v, a, v / a, T)
    if v is not None:
        v = check_limit(v, "speed v", optional=False)
        if not L / T < v <= 2 * L / T * (1 + 1e-12):
            raise InfeasibleTrajectoryError(
                f"Expected L/T < v <= 2L/T, i.e. {L / T!r} < v <= {2 * L / T!r}, got v = {v!r}"
            )
        if v >= 2 * L / T:
            return bang_bang_with_time(dq, T, q0)
        Ts = T - L / v
        return TrapezoidalProfile(q0, dq, v, v / Ts, Ts, T)
    Ts = check_finite("Ts", Ts)
    if not 0 < Ts <= T / 2:
        raise ValueError(f"Expected 0 < Ts <= T/2 = {T / 2!r}, got Ts = {Ts!r}")
    if Ts == T / 2:
        return bang_bang_with_time(dq, T, q0)
    v = L / (T - Ts)
    return TrapezoidalProfile(q0, dq, v, v / Ts, Ts, T)
