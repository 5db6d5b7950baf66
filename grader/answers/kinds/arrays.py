"""Kinds ``vector``, ``matrix`` and ``rotation``: numeric arrays, entry by entry."""

from __future__ import annotations

import math

import numpy as np

from grader.formatting import latex_matrix, latex_vector

from ..errors import AnswerError
from ..limits import DEFAULT_LIMITS, Limits
from ..verdict import Verdict
from .base import Kind
from .common import DEFAULT_RTOL, listing, quick_array, read, tolerance_text, unit_reading, unit_scale, unreadable
from .display import plain_entry, plain_rows, plain_vector, tex_math
from .options import ATOL, ORTHONORMAL_TOL, PERIOD, RTOL, UP_TO_SCALE

__all__ = ["MATRIX", "ROTATION", "VECTOR", "grade_matrix", "grade_rotation", "grade_vector", "numeric_array"]


def numeric_array(text: object, limits: Limits, unit: str = "", decimal_comma: bool = False
                  ) -> tuple[np.ndarray, str]:
    """A student's numeric vector or matrix (in the part's ``unit``) and its reading;
    :class:`AnswerError` otherwise. ``(1.5, -2)`` and ``1.5, -2`` are vectors too.
    Plain numbers in brackets take the fast path (:func:`.common.quick_array`)."""
    if not decimal_comma:
        quick = quick_array(text, unit, limits)
        if quick is not None:
            return quick
    expr = read(text, (), limits, context="array", decimal_comma=decimal_comma)
    if expr.names:
        raise AnswerError(f"Your answer should contain only numbers, but it uses {', '.join(sorted(expr.names))}")
    if expr.shape.kind not in ("vector", "matrix"):
        raise AnswerError(f"Your answer should be a vector or a matrix in brackets, like [1, 2, 3]; "
                          f"it is {expr.shape.describe()}")
    from ..evaluate import Undefined

    scale = unit_scale(expr, unit)
    try:
        value = np.asarray(expr.evaluate(None, limits.max_seconds), dtype=float) * scale
    except Undefined as exc:
        raise AnswerError(f"Your answer has no value: {exc.reason}", exc.node.column, expr.text) from None
    return value, unit_reading(expr, value, unit, scale)


def _entry_ok(value: np.ndarray, expected: np.ndarray, rtol: float, atol: float, period: float | None) -> np.ndarray:
    diff = value - expected
    if period:
        diff = (diff + period / 2) % period - period / 2
    return np.abs(diff) <= atol + rtol * np.abs(expected)


def _as_vector(a: np.ndarray) -> np.ndarray | None:
    if a.ndim == 1:
        return a
    if a.ndim == 2 and 1 in a.shape:
        return a.reshape(-1)
    return None


def _scale_to(value: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """``value`` times the factor that best matches ``expected`` (least squares)."""
    denom = float(value @ value)
    return value * (float(value @ expected) / denom) if denom else value


def grade_vector(expected, text: object, *, rtol: float = DEFAULT_RTOL, atol: float = 1e-9,
                 period: float | None = None, up_to_scale: bool = False, unit: str = "", decimal_comma: bool = False,
                 limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A numeric vector, entry by entry; partial credit for the share of right entries.

    Row and column forms are both accepted (``[1, 2, 3]``, ``[1; 2; 3]``). With
    ``up_to_scale`` any non-zero multiple is right (a direction, a null-space vector).

    >>> grade_vector([1.0, 0.0, -2.0], "[1 0 -2]").correct
    True
    >>> v = grade_vector([1.0, 0.0, -2.0], "[1, 0, 2]")
    >>> v.score, v.message
    (0.6666666666666666, 'Entry 3 is not right (tolerance 0.5%).')
    """
    exp = np.asarray(expected, dtype=float).reshape(-1)
    try:
        value, reading = numeric_array(text, limits, unit, decimal_comma)
    except AnswerError as exc:
        return unreadable(exc)
    vec = _as_vector(value)
    if vec is None:
        return Verdict(False, 0.0, f"Your answer is a {value.shape[0]}x{value.shape[1]} matrix; "
                       f"a vector of {exp.size} entries is expected.", reading, value)
    if vec.size != exp.size:
        return Verdict(False, 0.0, f"Your vector has {vec.size} entries; {exp.size} are expected.", reading, vec)
    if up_to_scale:
        if not np.any(vec):
            return Verdict(False, 0.0, "Your vector is zero; a direction needs a non-zero vector.", reading, vec)
        vec_cmp = _scale_to(vec, exp)
    else:
        vec_cmp = vec
    ok = _entry_ok(vec_cmp, exp, rtol, atol, period)
    if ok.all():
        return Verdict(True, 1.0, "Correct.", reading, vec)
    wrong = [str(i + 1) for i in np.flatnonzero(~ok)]
    what = "Entry" if len(wrong) == 1 else "Entries"
    verb = "is" if len(wrong) == 1 else "are"
    hint = ""
    if not up_to_scale and np.all(_entry_ok(-vec, exp, rtol, atol, period)):
        hint = " The whole vector has the wrong sign."
    elif up_to_scale:
        hint = " (Any non-zero multiple would do.)"
    return Verdict(False, float(ok.mean()) if not up_to_scale else 0.0,
                   f"{what} {listing(wrong)} {verb} not right (tolerance {tolerance_text(rtol, atol)}).{hint}",
                   reading, vec)


def grade_matrix(expected, text: object, *, rtol: float = DEFAULT_RTOL, atol: float = 1e-9, unit: str = "",
                 decimal_comma: bool = False, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A numeric matrix, entry by entry; partial credit for the share of right entries.

    >>> grade_matrix([[1, 2], [3, 4]], "[1 2; 3 4]").correct
    True
    >>> grade_matrix([[1, 2], [3, 4]], "[[1, 2], [3, 5]]").message
    'Entry (2, 2) is not right (tolerance 0.5%).'
    """
    exp = np.asarray(expected, dtype=float)
    if exp.ndim == 1:
        exp = exp.reshape(-1, 1)
    try:
        value, reading = numeric_array(text, limits, unit, decimal_comma)
    except AnswerError as exc:
        return unreadable(exc)
    if value.ndim == 1:
        value = value.reshape(1, -1) if exp.shape[0] == 1 else value.reshape(-1, 1)
    if value.shape != exp.shape:
        return Verdict(False, 0.0, f"Your matrix is {value.shape[0]}x{value.shape[1]}; a {exp.shape[0]}x{exp.shape[1]} "
                       "matrix is expected (rows x columns).", reading, value)
    ok = _entry_ok(value, exp, rtol, atol, None)
    if ok.all():
        return Verdict(True, 1.0, "Correct.", reading, value)
    if value.shape[0] == value.shape[1] and np.all(_entry_ok(value.T, exp, rtol, atol, None)):
        return Verdict(False, 0.0, "Your matrix is the transpose of the expected one.", reading, value)
    wrong = [f"({i + 1}, {j + 1})" for i, j in zip(*np.nonzero(~ok))]
    shown = wrong[:6] + (["..."] if len(wrong) > 6 else [])
    what = "Entry" if len(wrong) == 1 else "Entries"
    verb = "is" if len(wrong) == 1 else "are"
    return Verdict(False, float(ok.mean()), f"{what} {listing(shown)} {verb} not right "
                   f"(tolerance {tolerance_text(rtol, atol)}).", reading, value)


def _nearest_rotation(R: np.ndarray) -> np.ndarray:
    U, _, Vt = np.linalg.svd(R)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    return U @ D @ Vt


def grade_rotation(expected, text: object, *, atol: float = 0.01, orthonormal_tol: float = 0.02, unit: str = "",
                   decimal_comma: bool = False, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A 3x3 rotation matrix: checked for orthonormality and ``det = +1`` (within
    ``orthonormal_tol``, so three-figure entries pass), then compared by the angle of
    ``R_ref^T R``, which must be at most ``atol`` radians.

    >>> grade_rotation(np.eye(3), "[0 -1 0; 1 0 0; 0 0 1]").message
    'Your rotation differs from the expected one by 90 degrees.'
    >>> grade_rotation(np.eye(3), "[1 0 0; 0 1 0; 0 0 -1]").message
    'Your matrix has determinant -1: it is a reflection, not a rotation.'
    """
    ref = np.asarray(expected, dtype=float)
    try:
        value, reading = numeric_array(text, limits, unit, decimal_comma)
    except AnswerError as exc:
        return unreadable(exc)
    if value.shape != (3, 3):
        shape = "x".join(map(str, value.shape)) if value.ndim == 2 else f"{value.size}-vector"
        return Verdict(False, 0.0, f"A rotation is a 3x3 matrix; your answer is {shape}.", reading, value)
    err = float(np.abs(value.T @ value - np.eye(3)).max())
    if err > orthonormal_tol:
        return Verdict(False, 0.0, "Your matrix is not a rotation: its columns are not orthonormal "
                       f"(R^T R differs from I by {err:.3g}).", reading, value)
    det = float(np.linalg.det(value))
    if det < 0:
        return Verdict(False, 0.0, "Your matrix has determinant -1: it is a reflection, not a rotation.", reading, value)
    R = _nearest_rotation(value)
    cos_angle = (np.trace(ref.T @ R) - 1.0) / 2.0
    angle = math.acos(max(-1.0, min(1.0, cos_angle)))
    if angle <= atol:
        return Verdict(True, 1.0, "Correct.", reading, value)
    if np.allclose(R.T, ref, atol=max(atol, 1e-6) * 2):
        return Verdict(False, 0.0, "Your matrix is the transpose (the inverse) of the expected rotation.", reading, value)
    return Verdict(False, 0.0, f"Your rotation differs from the expected one by {math.degrees(angle):.3g} degrees.",
                   reading, value)


# -- the kinds ---------------------------------------------------------------------------

def _plain_vector(value, options) -> str:
    return plain_vector(value)


def _markdown_vector(value, unit, options) -> str:
    return tex_math(latex_vector(value), unit)


def _plain_matrix(value, options) -> str:
    return "[" + "; ".join(" ".join(plain_entry(x) for x in r) for r in plain_rows(value)) + "]"


def _markdown_matrix(value, unit, options) -> str:
    return tex_math(latex_matrix(value), unit)


VECTOR = Kind(
    "vector", grade_vector, _plain_vector, _markdown_vector,
    help="a vector in brackets", examples=("[1, 0, -2]", "[1 0 -2]", "[0.5; 1.2; 0]", "(1, 0, -2)"),
    options=(RTOL, ATOL, PERIOD, UP_TO_SCALE), units=True, ranged=True)
"""A numeric vector: every entry as for numbers, partial credit per entry."""

MATRIX = Kind(
    "matrix", grade_matrix, _plain_matrix, _markdown_matrix,
    help="a matrix row by row", examples=("[[1, 0], [0, 1]]", "[1 0; 0 1]"),
    options=(RTOL, ATOL), units=True, ranged=True)
"""A numeric matrix: every entry, partial credit per entry, transposes named."""

ROTATION = Kind(
    "rotation", grade_rotation, _plain_matrix, _markdown_matrix,
    help="a 3x3 rotation matrix row by row", examples=("[0 -1 0; 1 0 0; 0 0 1]",),
    options=(ATOL, ORTHONORMAL_TOL))
"""A rotation matrix, compared by the angle of ``R_ref^T R``."""
