"""Transcendental equations ``a sin(t) + b cos(t) = c`` (section 13.2 of the notes,
eqs. 121-122), the building block of closed-form inverse kinematics.

With ``R = sqrt(a^2 + b^2) > 0`` and ``phi = atan2(a, b)`` the left side is
``R cos(t - phi)`` (since ``R cos(phi) = b`` and ``R sin(phi) = a``), so::

    cos(t - phi) = c / R     =>     t = atan2(a, b) +- atan2(sqrt(a^2 + b^2 - c^2), c)

Real solutions exist iff ``a^2 + b^2 >= c^2`` (eq. 121); at equality the two coincide.
If ``a = b = 0`` the equation reads ``0 = c``: no solution for ``c != 0``, every ``t``
for ``c = 0``.

Failures raise: :class:`NoSolutionError` (a ``ValueError``) when nothing solves the
problem and :class:`InfiniteSolutionsError` (an ``ArithmeticError``) when a continuum
does; the latter carries the free variable's name and a ``family`` callable that
returns the solutions for a chosen value of it. :mod:`.ik` uses the same two classes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from numbers import Real
from typing import Any

import sympy

from .solutions import Solutions

__all__ = [
    "InfiniteSolutionsError",
    "NoSolutionError",
    "solvability_condition",
    "solve_sin_cos",
    "solve_sin_cos_symbolic",
    "wrap_angle",
]


class NoSolutionError(ValueError):
    """The problem has no (real) solution; the message says why."""


class InfiniteSolutionsError(ArithmeticError):
    """The problem has a continuum of solutions.

    Attributes
    ----------
    free : str
        Name of the variable that can be chosen freely (e.g. ``"t"`` or ``"q1"``).
    family : callable or None
        ``family(value)`` returns the solutions (a :class:`~.solutions.Solutions`, as the
        function that raised) with the free variable set to ``value``.
    """

    def __init__(self, message: str, free: str, family: Callable[[float], Any] | None = None):
        super().__init__(message)
        self.free = free
        self.family = family


def wrap_angle(t: float) -> float:
    """Angle wrapped to ``(-pi, pi]`` [rad].

    >>> round(wrap_angle(3 * math.pi / 2), 6), round(wrap_angle(-math.pi), 6)
    (-1.570796, 3.141593)
    """
    w = math.remainder(float(t), 2.0 * math.pi)  # in [-pi, pi]
    return math.pi if w <= -math.pi else w


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, Real) or not math.isfinite(value):
        raise ValueError(f"Expected a finite real number for {name}, got {value!r}")
    return float(value)


def solve_sin_cos(a: float, b: float, c: float, *, rtol: float = 1e-12, atol: float = 1e-12
                  ) -> Solutions:
    """Real solutions ``t`` [rad] of ``a sin(t) + b cos(t) = c`` (eqs. 121-122).

    ``t = atan2(a, b) +- atan2(sqrt(a^2 + b^2 - c^2), c)``, wrapped to ``(-pi, pi]``,
    the ``+`` branch first. Two solutions if ``a^2 + b^2 > c^2``, one if equal.

    Parameters
    ----------
    a, b, c : float
        Coefficients.
    rtol : float
        ``|a^2 + b^2 - c^2| <= rtol (a^2 + b^2)`` counts as equality (one solution);
        below ``-rtol (a^2 + b^2)`` there is no solution.
    atol : float
        ``sqrt(a^2 + b^2) <= atol`` counts as the degenerate case ``a = b = 0``
        (and then ``|c| <= atol`` as ``c = 0``).

    Returns
    -------
    Solutions of float
        One or two angles in ``(-pi, pi]`` (a tuple, :class:`~.solutions.Solutions`).

    Raises
    ------
    NoSolutionError
        If ``a^2 + b^2 < c^2`` (including ``a = b = 0 != c``).
    InfiniteSolutionsError
        If ``a = b = c = 0`` (every ``t`` solves it); ``family(t)`` returns ``(t,)``.

    Examples
    --------
    >>> [round(t, 6) for t in solve_sin_cos(1.0, 1.0, 1.0)]   # sin t + cos t = 1
    [1.570796, 0.0]
    >>> [round(t, 6) for t in solve_sin_cos(0.0, 2.0, -2.0)]  # 2 cos t = -2: tangent case
    [3.141593]
    """
    a, b, c = _real("a", a), _real("b", b), _real("c", c)
    r2 = a * a + b * b
    if math.sqrt(r2) <= atol:
        if abs(c) <= atol:
            raise InfiniteSolutionsError(
                "a = b = c = 0: the equation reads 0 = 0 and every t is a solution",
                free="t", family=lambda t: Solutions((float(t),)))
        raise NoSolutionError(f"a = b = 0 but c = {c!r} != 0: the equation reads 0 = c, "
                              "no t solves it")
    disc = r2 - c * c
    if disc < -rtol * r2:
        raise NoSolutionError(f"a^2 + b^2 = {r2!r} < c^2 = {c * c!r}: |a sin t + b cos t| <= "
                              f"sqrt(a^2 + b^2) = {math.sqrt(r2)!r} < |c|, no real solution")
    phi = math.atan2(a, b)
    if disc <= rtol * r2:
        return Solutions((wrap_angle(phi + math.atan2(0.0, c)),))
    delta = math.atan2(math.sqrt(disc), c)
    return Solutions((wrap_angle(phi + delta), wrap_angle(phi - delta)))


def _sym(name: str, value: Any) -> sympy.Expr:
    if isinstance(value, sympy.Basic):
        return value
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"Expected a sympy expression or a real number for {name}, got {value!r}")
    if isinstance(value, int) or float(value).is_integer() and abs(value) < 2**53:
        return sympy.Integer(int(value))
    return sympy.Float(float(value))


def solvability_condition(a: Any, b: Any, c: Any, *, simplify: bool = False) -> sympy.Basic:
    """Condition for real solutions of ``a sin(t) + b cos(t) = c`` as a sympy relational,
    ``a^2 + b^2 >= c^2`` (eq. 121).

    With ``a, b, c`` depending on another angle (say ``theta2``) this is the answer to
    "for which theta2 does theta1 have real solutions". ``simplify=True`` returns
    ``trigsimp(expand(a^2 + b^2 - c^2)) >= 0`` instead. Numbers give ``sympy.true`` or
    ``sympy.false``. (Note: sympy 1.14's ``solveset`` on ``Interval(-pi, pi)`` drops the
    negative half of symmetric answers such as ``cos(t2) >= 1/4``; do not trust it
    for the set of ``theta2``.)

    Examples
    --------
    >>> t2 = sympy.Symbol("theta2", real=True)
    >>> solvability_condition(2 + 3 * sympy.cos(t2), 3 * sympy.sin(t2), 4, simplify=True)
    12*cos(theta2) - 3 >= 0
    >>> solvability_condition(1, 1, 2)
    False
    """
    a, b, c = _sym("a", a), _sym("b", b), _sym("c", c)
    if simplify:
        return sympy.Ge(sympy.trigsimp(sympy.expand(a**2 + b**2 - c**2)), 0)
    return sympy.Ge(a**2 + b**2, c**2)


def solve_sin_cos_symbolic(a: Any, b: Any, c: Any) -> Solutions:
    """The two solution branches of ``a sin(t) + b cos(t) = c`` as sympy expressions,
    ``atan2(a, b) + atan2(sqrt(a^2 + b^2 - c^2), c)`` and the one with ``-``.

    They are real exactly where :func:`solvability_condition` holds.

    >>> solve_sin_cos_symbolic(1, 1, 1)        # sin t + cos t = 1
    (pi/2, 0)
    >>> a, b, c = sympy.symbols("a b c", real=True)
    >>> solve_sin_cos_symbolic(a, b, c)[0]
    atan2(a, b) + atan2(sqrt(a**2 + b**2 - c**2), c)
    """
    a, b, c = _sym("a", a), _sym("b", b), _sym("c", c)
    phi = sympy.atan2(a, b)
    delta = sympy.atan2(sympy.sqrt(a**2 + b**2 - c**2), c)
    return Solutions((phi + delta, phi - delta))
