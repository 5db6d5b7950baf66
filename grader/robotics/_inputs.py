"""Input checks shared by the inverse-kinematics modules: numbers, lengths, vectors and
matrices, numeric or symbolic. Each raises ``ValueError("Expected ..., got ...")``."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy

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
