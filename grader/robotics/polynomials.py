"""Polynomial joint trajectories (section 9.1 of the notes, errata 29-32), on the
common :class:`.profiles.Profile` interface (re-exported here).

A polynomial profile of duration ``T`` is stored in the *time-normalised* variable
``tau = t / T`` as ``q(tau) = b_0 + b_1 tau + ... + b_n tau^n``; since ``d/dt =
(1/T) d/dtau``, the boundary conditions in ``tau`` are (errata 30-31)::

    q'(0) = v_0 T,   q''(0) = a_0 T^2,   q'(1) = v_f T,   q''(1) = a_f T^2

The notes' *doubly normalised* form divides by ``dq = q_f - q_0`` as well,
``q(tau) = q_0 + dq p(tau)`` with ``p(0) = 0, p(1) = 1``; rest to rest
``p = -2 tau^3 + 3 tau^2`` (cubic, eq. 56) and ``p = 6 tau^5 - 15 tau^4 + 10 tau^3``
(quintic, eq. 59). Peaks of ``|q^(m)|`` are exact: the roots of ``q^(m+1)`` inside
``[0, T]`` and the two ends are compared (erratum 32), nothing is sampled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property, lru_cache

import numpy as np
from numpy.polynomial import polynomial as npoly

from .profiles import (
    ORDERS,
    InfeasibleTrajectoryError,
    Peak,
    Profile,
    Samples,
    check_duration,
    check_finite,
    check_limit,
    check_order,
)

__all__ = [
    "CUBIC_REST_TO_REST",
    "QUINTIC_REST_TO_REST",
    "InfeasibleTrajectoryError",
    "Peak",
    "PolynomialProfile",
    "Profile",
    "Samples",
    "boundary_inverse",
    "check_duration",
    "check_limit",
    "cubic",
    "cubic_tau_coefficients",
    "polynomial_through",
    "quintic",
    "quintic_tau_coefficients",
    "tau_polynomial_peak",
]

#: Doubly normalised rest-to-rest cubic ``(a, b, c, d)`` of eq. (56), highest power first.
CUBIC_REST_TO_REST = (-2.0, 3.0, 0.0, 0.0)
#: Doubly normalised rest-to-rest quintic ``(a, b, c, d, e, f)`` of eq. (59).
QUINTIC_REST_TO_REST = (6.0, -15.0, 10.0, 0.0, 0.0, 0.0)

_TIE = 1e-12  # relative tolerance when several instants reach the same peak


# --------------------------------------------------------------------------- helpers


def _der(c, m: int = 1) -> list[float]:
    """Coefficients (ascending) of the m-th derivative of a polynomial."""
    c = [float(x) for x in c]
    for _ in range(m):
        c = [k * c[k] for k in range(1, len(c))] or [0.0]
    return c


def _horner(c, x: float) -> float:
    y = 0.0
    for ck in reversed(c):
        y = y * x + ck
    return y


def _real_roots_in_unit(c) -> list[float]:
    """Real roots in [0, 1] of the polynomial with ascending coefficients ``c``
    (closed form up to degree 2, companion matrix above, Newton-polished)."""
    c = [float(x) for x in c]
    scale = max((abs(x) for x in c), default=0.0)
    if scale == 0.0:
        return []
    while abs(c[-1]) <= 1e-14 * scale:
        c.pop()
    if len(c) < 2:
        return []
    if len(c) == 2:
        cands = [-c[0] / c[1]]
    elif len(c) == 3:
        r0, r1, r2 = c
        disc = r1 * r1 - 4 * r2 * r0
        if disc < 0:
            # a (numerically) double root has a tiny negative discriminant
            cands = [-r1 / (2 * r2)] if disc > -1e-12 * r1 * r1 else []
        else:
            w = -0.5 * (r1 + math.copysign(math.sqrt(disc), r1))
            cands = [w / r2] + ([r0 / w] if w != 0 else [])
    else:
        cands = [
            float(r.real)
            for r in npoly.polyroots(c)
            if abs(r.imag) <= 1e-6 * (1.0 + abs(r.real))
        ]
    dc = _der(c)
    out = []
    for x in cands:
        for _ in range(3):  # Newton polish (harmless at a double root: the step stays tiny)
            d = _horner(dc, x)
            if d == 0:
                break
            x -= _horner(c, x) / d
        if -1e-9 <= x <= 1 + 1e-9:
            out.append(float(min(max(x, 0.0), 1.0)))
    return out


def tau_polynomial_peak(b, T: float, order: int) -> tuple[float, float, float]:
    """``(|value|, value, tau)`` of the largest ``|q^(order)(t)|`` on [0, T] for the
    polynomial ``q(tau)`` with ascending coefficients ``b`` (exact: roots + ends).

    >>> [round(x, 6) for x in tau_polynomial_peak((0.0, 0.0, 3.0, -2.0), 2.0, 1)]  # 1.5 / T at tau = 1/2
    [0.75, 0.75, 0.5]
    """
    d = _der(b, order)
    taus = sorted({0.0, 1.0, *_real_roots_in_unit(_der(d))})
    scale = T**order
    vals = [_horner(d, x) / scale for x in taus]
    top = max(abs(v) for v in vals)
    # the earliest instant among (numerical) ties; the magnitude is the true maximum
    best = next(i for i, v in enumerate(vals) if abs(v) >= top * (1 - _TIE))
    return top, math.copysign(top, vals[best]), taus[best]


def _boundary_matrix(n_start: int, n_end: int) -> list[list[int]]:
    """Rows ``d^k/dtau^k`` at tau = 0 (k < n_start) then at tau = 1 (k < n_end)."""
    n = n_start + n_end
    rows = []
    for k in range(n_start):
        rows.append([math.factorial(k) if j == k else 0 for j in range(n)])
    for k in range(n_end):
        rows.append([math.perm(j, k) for j in range(n)])
    return rows


@lru_cache(maxsize=64)
def boundary_inverse(n_start: int, n_end: int) -> np.ndarray:
    """Inverse of the boundary-condition matrix of a polynomial in ``tau`` with
    ``n_start`` conditions ``d^k/dtau^k`` at tau = 0 and ``n_end`` at tau = 1 (rows
    ``k!`` at 0, ``j!/(j-k)!`` at 1), exact rationals rounded once; read-only.

    >>> boundary_inverse(2, 2) @ [0.0, 0.0, 1.0, 0.0]   # rest to rest: 3 tau^2 - 2 tau^3
    array([ 0.,  0.,  3., -2.])
    """
    inv = _exact_inverse(_boundary_matrix(n_start, n_end))
    inv.flags.writeable = False
    return inv


def _exact_inverse(rows: list[list[int]]) -> np.ndarray:
    """Inverse of a small integer matrix by exact rational Gauss-Jordan elimination."""
    n = len(rows)
    a = [[Fraction(x) for x in row] + [Fraction(int(i == j)) for j in range(n)]
         for i, row in enumerate(rows)]
    for col in range(n):
        piv = next(r for r in range(col, n) if a[r][col] != 0)
        a[col], a[piv] = a[piv], a[col]
        p = a[col][col]
        a[col] = [x / p for x in a[col]]
        for r in range(n):
            if r != col and a[r][col] != 0:
                f = a[r][col]
                a[r] = [x - f * y for x, y in zip(a[r], a[col])]
    return np.array([[float(x) for x in row[n:]] for row in a])


# -------------------------------------------------------------------------- profiles


@dataclass(frozen=True)
class PolynomialProfile(Profile):
    """``q(t) = sum_k b_k (t/T)^k`` on ``[0, T]``.

    Parameters
    ----------
    tau_coefficients : sequence of float
        ``b_0 .. b_n`` (ascending powers of ``tau = t/T``), in the unit of ``q``.
    T : float
        Duration [s], positive.

    Examples
    --------
    >>> p = PolynomialProfile((0.0, 0.0, 3.0, -2.0), 2.0)   # rest-to-rest cubic, dq = 1
    >>> p.position(1.0), p.velocity(1.0), p.peak_velocity    # 1.5 dq / T = 0.75
    (0.5, 0.75, 0.75)
    """

    tau_coefficients: tuple[float, ...]
    T: float

    def __post_init__(self):
        b = tuple(check_finite("a polynomial coefficient", c) for c in self.tau_coefficients)
        if not b:
            raise ValueError("Expected at least one polynomial coefficient, got none")
        object.__setattr__(self, "tau_coefficients", b)
        object.__setattr__(self, "T", check_duration(self.T))

    @cached_property
    def _derivatives(self) -> tuple[np.ndarray, ...]:
        b = np.array(self.tau_coefficients)
        return tuple(npoly.polyder(b, m) if m else b for m in ORDERS)

    def _evaluate(self, t, order):
        c = self._derivatives[order] / self.T**order
        tau = np.asarray(t, dtype=float) / self.T
        y = np.full_like(tau, c[-1])
        for ck in c[-2::-1]:  # Horner, in place
            y *= tau
            y += ck
        return y

    @cached_property
    def _peaks(self) -> dict:
        return {}

    def peak(self, order: int) -> Peak:
        """Exact peak of ``|q^(order)|``: roots of ``q^(order+1)`` in ``[0, T]`` and the ends.

        >>> p = quintic(0.0, 1.0, 1.0)
        >>> [round(x, 6) for x in p.peak(2)]   # 10/sqrt(3) at tau = 1/2 - sqrt(3)/6
        [5.773503, 5.773503, 0.211325]
        """
        check_order(order)
        if order not in self._peaks:
            mag, val, tau = tau_polynomial_peak(self.tau_coefficients, self.T, order)
            self._peaks[order] = Peak(mag, val, tau * self.T)
        return self._peaks[order]

    @property
    def degree(self) -> int:
        """Degree ``n`` of the polynomial (3 for a cubic, 5 for a quintic)."""
        return len(self.tau_coefficients) - 1

    def boundary_values(self, order: int) -> tuple[float, float]:
        """``(q^(order)(0), q^(order)(T))`` in real time.

        >>> cubic(0.0, 2.0, 1.0, v0=1.0, vf=-1.0).boundary_values(1)
        (1.0, -1.0)
        """
        d = self._derivatives[check_order(order)]
        s = self.T**order
        return float(d[0] / s), float(np.sum(d) / s)

    @property
    def time_coefficients(self) -> tuple[float, ...]:
        """``c_k = b_k / T^k``, so that ``q(t) = sum_k c_k t^k`` (ascending powers).

        >>> cubic(0.0, 1.0, 2.0).time_coefficients   # 3 t^2/4 - t^3/4
        (0.0, 0.0, 0.75, -0.25)
        """
        return tuple(b / self.T**k for k, b in enumerate(self.tau_coefficients))

    @property
    def normalized_coefficients(self) -> tuple[float, ...]:
        """Doubly normalised coefficients of eqs. (55)/(58), highest power first.

        ``q(tau) = q_0 + dq (a tau^3 + b tau^2 + c tau + d)`` for a cubic (``d = 0``,
        ``c = v_0 T / dq``, erratum 30); ``(a, b, c, d, e, f)`` for a quintic with
        ``e = v_0 T / dq`` and ``d = a_0 T^2 / (2 dq)`` (erratum 31). Needs ``dq != 0``.

        >>> cubic(1.0, 3.0, 1.0).normalized_coefficients
        (-2.0, 3.0, 0.0, 0.0)
        """
        b = self.tau_coefficients
        dq = float(sum(b[1:]))
        if dq == 0:
            raise ValueError(
                "Expected q_f != q_0 for the doubly normalised form (it divides by "
                "dq = q_f - q_0), got dq = 0"
            )
        return tuple(x / dq for x in reversed((0.0, *b[1:])))


def cubic_tau_coefficients(q0, qf, T, v0=0, vf=0) -> tuple:
    """Coefficients ``(b_0, b_1, b_2, b_3)`` of the cubic in ``tau = t/T``.

    With ``D = q_f - q_0 - v_0 T`` and ``E = (v_f - v_0) T``::

        b_0 = q_0,  b_1 = v_0 T,  b_2 = 3 D - E,  b_3 = E - 2 D

    Only ``+ - *`` are used, so sympy symbols give sympy expressions.

    >>> cubic_tau_coefficients(0, 1, 1)
    (0, 0, 3, -2)
    """
    D = qf - q0 - v0 * T
    E = (vf - v0) * T
    return (q0, v0 * T, 3 * D - E, E - 2 * D)


def quintic_tau_coefficients(q0, qf, T, v0=0, vf=0, a0=0, af=0) -> tuple:
    """Coefficients ``(b_0, ..., b_5)`` of the quintic in ``tau = t/T``.

    ``b_0 = q_0``, ``b_1 = v_0 T``, ``b_2 = a_0 T^2 / 2`` and, with the residuals
    ``h_0 = q_f - b_0 - b_1 - b_2``, ``h_1 = v_f T - b_1 - 2 b_2``,
    ``h_2 = a_f T^2 - 2 b_2``::

        b_3 = 10 h_0 - 4 h_1 + h_2/2
        b_4 = -15 h_0 + 7 h_1 - h_2
        b_5 = 6 h_0 - 3 h_1 + h_2/2

    >>> quintic_tau_coefficients(0, 1, 1)
    (0, 0, 0.0, 10.0, -15.0, 6.0)
    """
    b0, b1, b2 = q0, v0 * T, a0 * T**2 / 2
    h0 = qf - b0 - b1 - b2
    h1 = vf * T - b1 - 2 * b2
    h2 = af * T**2 - 2 * b2
    return (b0, b1, b2, 10 * h0 - 4 * h1 + h2 / 2, -15 * h0 + 7 * h1 - h2, 6 * h0 - 3 * h1 + h2 / 2)


def cubic(q0: float, qf: float, T: float, v0: float = 0.0, vf: float = 0.0) -> PolynomialProfile:
    """Cubic from ``(q_0, v_0)`` at ``t = 0`` to ``(q_f, v_f)`` at ``t = T`` (eq. 54).

    Rest to rest, ``q = q_0 + dq (3 tau^2 - 2 tau^3)`` with peak velocity
    ``1.5 |dq| / T`` at ``T/2`` and peak acceleration ``6 |dq| / T^2`` at the ends (the
    acceleration jumps there, erratum 29).

    >>> p = cubic(0.0, 1.0, 2.0)
    >>> round(p.peak_velocity, 12), round(p.peak_acceleration, 12)
    (0.75, 1.5)
    """
    T = check_duration(T)
    args = [check_finite(n, x) for n, x in (("q0", q0), ("qf", qf), ("v0", v0), ("vf", vf))]
    q0, qf, v0, vf = args
    return PolynomialProfile(cubic_tau_coefficients(q0, qf, T, v0, vf), T)


def quintic(
    q0: float,
    qf: float,
    T: float,
    v0: float = 0.0,
    vf: float = 0.0,
    a0: float = 0.0,
    af: float = 0.0,
) -> PolynomialProfile:
    """Quintic with given position, velocity and acceleration at both ends (eq. 57).

    Rest to rest, ``q = q_0 + dq (6 tau^5 - 15 tau^4 + 10 tau^3)``: peak velocity
    ``15 |dq| / (8 T)`` at ``T/2`` and peak acceleration ``10 |dq| / (sqrt(3) T^2)``
    at ``tau = 1/2 -+ sqrt(3)/6`` (erratum 32).

    >>> p = quintic(0.0, 1.0, 1.0)
    >>> round(p.peak_velocity, 12), round(p.peak(1).time, 12)
    (1.875, 0.5)
    """
    T = check_duration(T)
    names = ("q0", "qf", "v0", "vf", "a0", "af")
    q0, qf, v0, vf, a0, af = (check_finite(n, x) for n, x in zip(names, (q0, qf, v0, vf, a0, af)))
    return PolynomialProfile(quintic_tau_coefficients(q0, qf, T, v0, vf, a0, af), T)


def polynomial_through(start, end, T: float) -> PolynomialProfile:
    """Polynomial of least degree with given derivatives at both ends.

    ``start = (q_0, v_0, a_0, ...)`` and ``end = (q_f, v_f, a_f, ...)`` (at least the
    positions); degree ``len(start) + len(end) - 1``. The linear system
    ``d^k q/dtau^k (0) = start_k T^k``, ``d^k q/dtau^k (1) = end_k T^k`` is solved
    directly (a dense route independent of :func:`cubic` / :func:`quintic`).

    >>> p = polynomial_through((0.0, 0.0), (1.0, 0.0), 1.0)   # = rest-to-rest cubic
    >>> [round(b, 12) + 0.0 for b in p.tau_coefficients]
    [0.0, 0.0, 3.0, -2.0]
    """
    T = check_duration(T)
    start = [check_finite("a start condition", x) for x in np.atleast_1d(start)]
    end = [check_finite("an end condition", x) for x in np.atleast_1d(end)]
    if not start or not end:
        raise ValueError(
            f"Expected at least the positions at both ends, got start={start}, end={end}"
        )
    if len(start) + len(end) > 12:
        raise ValueError(f"Expected at most 12 boundary conditions, got {len(start) + len(end)}")
    rhs = [x * T**k for k, x in enumerate(start)] + [x * T**k for k, x in enumerate(end)]
    b = boundary_inverse(len(start), len(end)) @ np.array(rhs)
    return PolynomialProfile(tuple(b), T)
