"""The one result shape of "all solutions of an inverse problem": :class:`Solutions`,
a tuple of the solutions (best first), read-only.

Every function of :mod:`grader.robotics` that returns all solutions returns one: the
closed-form inverse kinematics of :mod:`.ik`, ``a sin t + b cos t = c`` of
:mod:`.trig_equations`, the Euler angles and axis-angle pairs of a rotation in
:mod:`.rotations` (whose subclasses :class:`~.rotations.EulerSolutions` and
:class:`~.rotations.AxisAngleSolutions` add what is known about the set, such as a
singularity). Index it, iterate over it, take its ``len``, compare it with a tuple.
No solution raises :class:`~.trig_equations.NoSolutionError`; a continuum raises
:class:`~.trig_equations.InfiniteSolutionsError`, whose ``family`` gives
:class:`Solutions` too.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

__all__ = ["Solutions"]


class Solutions(tuple):
    """All solutions, best first: a tuple (subclasses add read-only attributes, set in
    their ``__new__`` with ``object.__setattr__``).

    >>> s = Solutions([0.5, 2.5])
    >>> len(s), s.first, s == (0.5, 2.5), s.solutions
    (2, 0.5, True, (0.5, 2.5))
    """

    __slots__ = ()

    def __new__(cls, solutions: Iterable[Any] = ()):
        return super().__new__(cls, solutions)

    def __getnewargs__(self):
        return (tuple(self),)

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __delattr__(self, name):
        raise AttributeError(f"{type(self).__name__} is read-only")

    @property
    def solutions(self) -> tuple:
        """The solutions as a plain tuple."""
        return tuple(self)

    @property
    def first(self) -> Any:
        """The first (best) solution."""
        return self[0]
