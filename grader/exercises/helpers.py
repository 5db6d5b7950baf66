"""Helpers shared by the solver modules, so that no solver module imports another: the
layout of worked steps, numeric answers without round-off residue, vectors and sympy
expressions as statements print them, joint configurations from parameters, and data
rounded for a statement. Robots (the ``robot`` parameter, DH tables, exact lengths)
are in :mod:`.robot_families`; numbers as text in :mod:`.format`.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from grader.robotics.jacobians import shorthand_latex

from .format import clean, plain_number

__all__ = [
    "DEG",
    "at",
    "clean_answers",
    "configuration",
    "row_text",
    "tex_sym",
    "without_residue",
]

DEG = math.pi / 180.0
"""One degree [rad]."""


def without_residue(v) -> np.ndarray:
    """A float array with round-off noise (``|x| < 1e-12``) set to an exact zero, every
    other entry kept to full precision (:func:`.format.clean` rounds to 12 decimals).

    >>> without_residue([6.123233995736766e-17, -0.5, -0.0])
    array([ 0. , -0.5,  0. ])
    """
    arr = np.array(v, dtype=float)
    arr[np.abs(arr) < 1e-12] = 0.0
    return arr + 0.0


def row_text(v, sig: int = 4) -> str:
    """A vector as a LaTeX row ``(a,\\ b)`` for statements, ``sig`` significant figures.

    >>> row_text([0.5, 1e-17, 2.0 / 3.0])
    '(0.5,\\\\ 0,\\\\ 0.6667)'
    """
    return "(" + r",\ ".join(plain_number(float(x), sig) for x in without_residue(v)) + ")"


def clean_answers(answers: dict) -> dict:
    """Numeric arrays rounded to 12 decimals (no -0.0 and no 1e-17 residues of
    cos(pi/2) in the keys, :func:`.format.clean`); everything else unchanged."""
    return {k: (clean(v) if isinstance(v, np.ndarray) else v) for k, v in answers.items()}


def configuration(p, names, joint_types: str) -> np.ndarray:
    """Joint values from parameters: revolute ones given in degrees (``q1_deg``) become
    radians, prismatic ones are metres.

    >>> configuration({"q1_deg": 90, "q2": 0.25}, ("q1_deg", "q2"), "RP").round(6)
    array([1.570796, 0.25    ])
    """
    out = []
    for k, t in zip(names, joint_types):
        x = float(p[k])
        out.append(math.radians(x) if t == "R" else x)
    return np.array(out)


def at(expr, symbols, values) -> np.ndarray:
    """A sympy expression or matrix evaluated at numeric values of ``symbols`` (float array).

    >>> q = sp.Symbol("q")
    >>> at(sp.Matrix([sp.cos(q), 2 * q]), [q], [0.0]).ravel()
    array([1., 0.])
    """
    rep = {sym: sp.Float(float(v)) for sym, v in zip(symbols, values)}
    out = expr.xreplace(rep)
    return np.array(out.evalf() if isinstance(out, sp.MatrixBase) else [out.evalf()], dtype=float)


def _decimals(expr):
    """Non-integer rationals as decimals, for display."""
    return expr.xreplace({r: sp.Float(float(r), 6) for r in expr.atoms(sp.Rational) if not r.is_Integer})


def tex_sym(expr, joints=None) -> str:
    """LaTeX with the c1/s12 shorthand and decimal lengths.

    >>> q1, q2, q4 = sp.symbols("q1 q2 q4")
    >>> print(tex_sym(sp.Rational(9, 20) * sp.cos(q1) + sp.cos(q1 + q2 - q4)))
    0.45 c_{1} + \\cos{\\left(q_{1} + q_{2} - q_{4} \\right)}
    """
    if isinstance(expr, sp.MatrixBase):
        rows = [" & ".join(tex_sym(e, joints) for e in expr.row(i)) for i in range(expr.rows)]
        return r"\begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"
    expr = expr if isinstance(expr, sp.Basic) else sp.Float(float(expr))
    return shorthand_latex(_decimals(expr), joints)
