"""Input checks shared by the modules of :mod:`grader.robotics`: numbers, lengths,
vectors and matrices, numeric or symbolic.

Each ``check_*`` coerces its input (a float, a numpy array, a sympy object) and raises
``ValueError("Expected ..., got ...")`` naming the argument when it cannot.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy

__all__ = [
    "check_column",
    "check_gain",
    "check_length",
    "check_matrix",
    "check_real",
    "check_sym_matrix",
    "check_symbols",
    "check_vector",
    "is_symbolic",
]


def check_real(name: str, value: Any) -> float:
    """A finite real number as a float (booleans refused).

    >>> check_real("x", 2)
    2.0
    >>> check_real("x", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: Expected a finite real number for x, got nan
    """
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a real number for {name}, got {value!r}") from None
    if isinstance(value, bool) or not math.isfinite(x):
        raise ValueError(f"Expected a finite real number for {name}, got {value!r}")
    return x


def check_length(name: str, value: Any, allow_zero: bool = False) -> float:
    """A positive (or, with ``allow_zero``, non-negative) link length [m] as a float.

    >>> check_length("l1", 0)
    Traceback (most recent call last):
    ...
    ValueError: Expected a positive link length l1, got 0
    """
    x = check_real(name, value)
    if x < 0 or (x == 0 and not allow_zero):
        raise ValueError(f"Expected a {'non-negative' if allow_zero else 'positive'} link "
                         f"length {name}, got {value!r}")
    return x


def is_symbolic(x: Any) -> bool:
    """True if ``x`` is a sympy object or holds one (a list or object array of them).

    >>> is_symbolic([1.0, sympy.Symbol("q")]), is_symbolic(np.eye(2))
    (True, False)
    """
    if isinstance(x, sympy.MatrixBase | sympy.Basic):
        return True
    if isinstance(x, np.ndarray) and x.dtype != object:
        return False
    try:
        arr = np.asarray(x, dtype=object)
    except ValueError:
        return False
    return any(isinstance(e, sympy.Basic) for e in arr.flat)


def check_matrix(name: str, value: Any) -> np.ndarray:
    """A finite 2-D float array.

    >>> check_matrix("J", [[1, 0], [0, 1]]).dtype
    dtype('float64')
    """
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"Expected a numeric matrix for {name}, got {value!r}") from None
    if a.ndim != 2 or not np.all(np.isfinite(a)):
        raise ValueError(f"Expected a finite 2-D matrix for {name}, got shape {a.shape}: {value!r}")
    return a


def check_vector(name: str, value: Any, size: int | None = None) -> np.ndarray:
    """A finite 1-D float array (a row or column matrix is flattened), of ``size`` entries if given.

    >>> check_vector("p", [[1.0], [2.0]])
    array([1., 2.])
    >>> check_vector("p", [1.0, 2.0], 3)
    Traceback (most recent call last):
    ...
    ValueError: Expected a finite vector of length 3 for p, got shape (2,): [1.0, 2.0]
    """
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


def check_sym_matrix(name: str, value: Any) -> sympy.Matrix:
    """A non-empty (mutable) sympy ``Matrix``.

    >>> check_sym_matrix("J", [[1, sympy.Symbol("q")]])
    Matrix([[1, q]])
    """
    m = value if isinstance(value, sympy.MatrixBase) else sympy.Matrix(value)
    if m.rows == 0 and m.cols == 0:
        raise ValueError(f"Expected a non-empty matrix for {name}, got {value!r}")
    return sympy.Matrix(m)


def check_gain(name: str, K: Any, m: int) -> np.ndarray:
    """A gain as an ``(m, m)`` matrix from a scalar (``k I``), a diagonal vector or a matrix.

    >>> check_gain("K", [1.0, 2.0], 2)
    array([[1., 0.],
           [0., 2.]])
    """
    arr = np.asarray(K, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"Expected a finite gain {name}, got {K!r}")
    if arr.ndim == 0:
        return float(arr) * np.eye(m)
    if arr.shape == (m,):
        return np.diag(arr)
    if arr.shape == (m, m):
        return arr
    raise ValueError(f"Expected the gain {name} as a scalar, a length-{m} vector or a {m}x{m} matrix, got shape {arr.shape}")


def check_symbols(q_symbols: Any, what: str = "joint symbols", like: Any = None) -> tuple[sympy.Symbol, ...]:
    """A non-empty tuple of distinct sympy symbols, from symbols or their names.

    ``q_symbols`` is a symbol, a sequence of symbols or names, or one string of names
    (``"q1 q2"``, ``"q1, q2"``). With ``like`` (an expression or a matrix), each name is
    the symbol of that name in ``like``: sympy tells ``Symbol("q1")`` and
    ``Symbol("q1", real=True)`` apart, so a symbol made with other assumptions than
    those of the expression (``sp.symbols("q1 q2")`` for the real joint variables of
    :mod:`.robots`) would otherwise be a different variable, and every derivative in it
    zero. A name found nowhere in ``like`` gives a real symbol (or the symbol passed).

    >>> q1 = sympy.Symbol("q1", real=True)
    >>> check_symbols("q1 q2", like=sympy.Matrix([sympy.cos(q1)]))[0] == q1
    True
    >>> check_symbols([sympy.Symbol("q1")], like=sympy.cos(q1))[0].is_real
    True
    >>> check_symbols([1, 2])
    Traceback (most recent call last):
    ...
    ValueError: Expected a non-empty sequence of sympy symbols or their names as joint symbols, got [1, 2]
    """
    if isinstance(q_symbols, sympy.Symbol):
        q_symbols = (q_symbols,)
    elif isinstance(q_symbols, str):
        q_symbols = q_symbols.replace(",", " ").split()
    try:
        items = tuple(q_symbols)
    except TypeError:
        raise ValueError(f"Expected a sequence of sympy symbols or their names as {what}, got {q_symbols!r}") from None
    if not items or not all(isinstance(s, sympy.Symbol) or (isinstance(s, str) and s.strip()) for s in items):
        raise ValueError(f"Expected a non-empty sequence of sympy symbols or their names as {what}, got {q_symbols!r}")
    names = [s.name if isinstance(s, sympy.Symbol) else s.strip() for s in items]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ValueError(f"Expected distinct {what}, got {', '.join(twice)} more than once in {q_symbols!r}")
    present: dict[str, list[sympy.Symbol]] = {}
    if like is not None:
        for sym in getattr(like, "free_symbols", set()):
            if isinstance(sym, sympy.Symbol):
                present.setdefault(sym.name, []).append(sym)
    out = []
    for item, name in zip(items, names):
        found = present.get(name, [])
        if len(found) > 1:
            raise ValueError(f"Expected one symbol named {name} in the expression, got {len(found)} with different "
                             f"assumptions ({', '.join(sorted(str(f.assumptions0) for f in found))})")
        if found:
            out.append(found[0])
        else:
            out.append(item if isinstance(item, sympy.Symbol) else sympy.Symbol(name, real=True))
    return tuple(out)


def check_column(r: Any) -> sympy.Matrix:
    """A task vector as an ``(m, 1)`` sympy ``Matrix`` (a row is turned into a column).

    >>> check_column([sympy.Symbol("x"), 1]).shape
    (2, 1)
    """
    if isinstance(r, str):
        raise ValueError(f"Expected a sympy vector, got the string {r!r}")
    M = sympy.Matrix(r)
    if M.shape[1] != 1:
        M = M.reshape(M.shape[0] * M.shape[1], 1) if M.shape[0] == 1 else None
    if M is None:
        raise ValueError(f"Expected a task vector (m x 1), got shape {sympy.Matrix(r).shape}")
    return M
