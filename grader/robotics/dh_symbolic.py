"""The symbolic core of Denavit-Hartenberg kinematics (shared by :mod:`.dh` and
:mod:`.jacobians`): DH entries as sympy expressions, the tidy textbook form of an
entry, and structural poses in which consecutive rotations about parallel z axes
merge into one rotation by the sum of the angles.
"""

from __future__ import annotations

import numbers

import numpy as np
import sympy as sp

__all__ = ["StructuralPose", "as_expr", "is_numeric", "tidy"]


def as_expr(x, where: str) -> sp.Expr:
    """A DH entry as a sympy expression: integers exact, floats as ``Float`` (finite),
    sympy objects as they are; ``where`` names the entry in the error.

    >>> as_expr(2, "a of row 1"), as_expr(0.5, "d of row 2")
    (2, 0.500000000000000)
    >>> as_expr("1", "a of row 1")
    Traceback (most recent call last):
    ...
    ValueError: Expected a number or a sympy expression for a of row 1, got '1'
    """
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, bool) or isinstance(x, str):
        raise ValueError(f"Expected a number or a sympy expression for {where}, got {x!r}")
    if isinstance(x, numbers.Integral):
        return sp.Integer(int(x))
    if isinstance(x, numbers.Real):
        if not np.isfinite(float(x)):
            raise ValueError(f"Expected a finite number for {where}, got {x!r}")
        return sp.Float(float(x))
    raise ValueError(f"Expected a number or a sympy expression for {where}, got {x!r}")


def is_numeric(q) -> bool:
    """True if the joint values ``q`` hold no sympy object (then numpy evaluates them).

    >>> is_numeric([0.1, 2]), is_numeric([0.1, sp.pi])
    (True, False)
    """
    if isinstance(q, np.ndarray) and q.dtype.kind in "fiu":
        return True
    vals = np.asarray(q, dtype=object).reshape(-1)
    return not any(isinstance(v, sp.Basic) for v in vals)


def tidy(e):
    """Expand, then pull out common factors (skipped for long sums, where it costs much
    and gives little): the textbook form of a kinematics entry.

    >>> l, q = sp.symbols("l q")
    >>> tidy(l * sp.cos(q) + l * sp.sin(q))
    l*(sin(q) + cos(q))
    """
    e = sp.expand(e)
    if e.is_Add and len(e.args) > 24:
        return e
    return sp.factor_terms(e, sign=False)


class StructuralPose:
    """A pose built row by row as ``R = Rb Rz(phi)`` with origin ``p``: rotations about
    parallel z axes (``alpha = 0`` or ``pi`` between them) merge into one angle sum, so
    entries stay exact and in textbook form (``cos(q1 + q2)``).

    ``row(alpha, a, d, theta)`` right-multiplies ``A_i``, ``inverse_row`` its inverse;
    ``rotation()`` and ``transform()`` give the tidied matrices.

    >>> q1, q2, l = sp.symbols("q1 q2 l")
    >>> pose = StructuralPose()
    >>> pose.row(0, l, 0, q1); pose.row(0, l, 0, q2)
    >>> pose.transform()[0, 3]
    l*(cos(q1) + cos(q1 + q2))
    """

    __slots__ = ("Rb", "phi", "p")

    def __init__(self, phi=sp.S.Zero):
        self.Rb, self.phi, self.p = sp.eye(3), phi, sp.zeros(3, 1)

    def rot_z(self, theta):
        self.phi = self.phi + theta

    def translate(self, v):  # v in the current frame
        c, s = sp.cos(self.phi), sp.sin(self.phi)
        w = sp.Matrix([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])
        self.p = self.p + (self.Rb * w).applyfunc(sp.expand)

    def rot_x(self, alpha):
        k = alpha / sp.pi
        if alpha == 0 or (k.is_integer and k.is_even):
            return
        if k.is_integer and k.is_odd:  # Rz(phi) Rx(pi) = Rx(pi) Rz(-phi)
            self.Rb = self.Rb * sp.diag(1, -1, -1)
            self.phi = -self.phi
            return
        c, s = sp.cos(alpha), sp.sin(alpha)
        self.Rb = (self.Rb * self.rz() * sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])).applyfunc(sp.expand)
        self.phi = sp.S.Zero

    def row(self, alpha, a, d, theta):
        self.rot_z(theta)
        c, s = sp.cos(self.phi), sp.sin(self.phi)
        self.p = self.p + (self.Rb * sp.Matrix([a * c, a * s, d])).applyfunc(sp.expand)
        self.rot_x(alpha)

    def inverse_row(self, alpha, a, d, theta):  # A^-1 = Rx(-alpha) Tx(-a) Tz(-d) Rz(-theta)
        self.rot_x(-alpha)
        self.translate((-a, 0, -d))
        self.rot_z(-theta)

    def rz(self):
        c, s = sp.cos(self.phi), sp.sin(self.phi)
        return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])

    def rotation(self):
        return (self.Rb * self.rz()).applyfunc(tidy)

    def transform(self):
        T = sp.eye(4)
        T[:3, :3] = self.rotation()
        T[:3, 3] = self.p.applyfunc(tidy)
        return T
