"""Helpers of the solvers' worked steps: numbers (from :mod:`grader.formatting`), numeric
arrays without rounding residues, and checked link lengths."""

from __future__ import annotations

from grader.formatting import latex_expr, latex_matrix, latex_number, latex_vector, plain_number, points

__all__ = ["clean", "latex_expr", "latex_matrix", "latex_number", "latex_vector", "plain_number", "points",
           "positive_lengths", "tex_matrix", "tex_vector"]
# The number formatting lives in grader.formatting (a leaf every layer uses); its names
# are re-exported here because the solvers import them from this module.


def clean(a):
    """A numeric array rounded to 12 decimals, without -0.0 (``cos(pi/2)`` prints 0)."""
    import numpy as np

    return np.round(np.asarray(a, dtype=float), 12) + 0.0


def tex_vector(v, sig: int = 4) -> str:
    """A numeric vector as a LaTeX column, rounding residues away (see :func:`clean`)."""
    return latex_vector(clean(v), sig)


def tex_matrix(M, sig: int = 4) -> str:
    """A numeric matrix as a LaTeX ``bmatrix``, rounding residues away (see :func:`clean`)."""
    return latex_matrix(clean(M), sig)


def positive_lengths(p, *names) -> list[float]:
    """The parameters ``names`` as floats, all positive (link lengths) or a ValueError.

    >>> positive_lengths({"l1": 0.5, "l2": 0.3}, "l1", "l2")
    [0.5, 0.3]
    """
    out = [float(p[k]) for k in names]
    if any(not x > 0 for x in out):
        raise ValueError(f"Expected positive link lengths {names}, got {out}")
    return out
