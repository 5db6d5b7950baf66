"""Peaks of trajectory quantities over ``[0, T]``: dense sampling split at the timing
law's switching times, then golden-section refinement, and the checks of times and
timing laws (shared by :mod:`.cartesian` and :mod:`.orientation`)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["GOLDEN", "check_time", "check_timing", "peak_value", "timing_knots"]

GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
"""The golden-section ratio ``(sqrt 5 - 1) / 2`` of the refinement."""
_SAMPLES = 2000


def timing_knots(timing) -> list[float]:
    """Switching times of a timing law in ``(0, T)``: ``[Ts, T - Ts]`` for a trapezoidal
    law (attribute ``Ts``), none for a polynomial.

    >>> class Law: T, Ts = 3.0, 1.0
    >>> timing_knots(Law())
    [1.0, 2.0]
    """
    T = float(timing.T)
    Ts = getattr(timing, "Ts", None)
    if Ts is None:
        return []
    return sorted({t for t in (float(Ts), T - float(Ts)) if 0.0 < t < T})


def peak_value(fun, T: float, knots=(), samples: int = _SAMPLES):
    """``max_{t in [0, T]} fun(t)`` for a vectorised ``fun: (N,) -> (N,) or (N, k)``.

    ``[0, T]`` is cut at ``knots`` (where ``fun`` may jump: each piece is sampled at the
    knot and up to ``1e-13 T`` from it, so one-sided limits count); each piece is sampled
    at ``samples + 1`` points and every local maximum is refined by golden section on its
    two neighbouring intervals. Returns a float, or a ``(k,)`` array (one max per column).

    >>> round(peak_value(lambda t: np.sin(t), 3.0), 12)
    1.0
    >>> print(peak_value(lambda t: np.stack([t * (1 - t), np.abs(t - 0.3)], -1), 1.0).round(12))
    [0.25 0.7 ]
    """
    T = float(T)
    if not (math.isfinite(T) and T > 0):
        raise ValueError(f"Expected a positive duration T, got {T!r}")
    inner = sorted({float(k) for k in knots if 0.0 < float(k) < T})
    edges = [0.0] + inner + [T]
    delta = 1e-13 * T
    best, lo_list, hi_list, col_list, scalar = None, [], [], [], True
    for i in range(len(edges) - 1):
        a, b = edges[i], edges[i + 1]
        t = np.linspace(a + (delta if i > 0 else 0.0), b - (delta if i < len(edges) - 2 else 0.0), samples + 1)
        t = np.concatenate([[a], t, [b]])  # the knots themselves are attained values too
        v = np.asarray(fun(t), dtype=float)
        scalar = v.ndim == 1
        v2 = v.reshape(v.shape[0], -1)
        top = v2.max(axis=0)
        best = top if best is None else np.maximum(best, top)
        padded = np.vstack([np.full((1, v2.shape[1]), -np.inf), v2, np.full((1, v2.shape[1]), -np.inf)])
        is_max = (padded[1:-1] >= padded[:-2]) & (padded[1:-1] >= padded[2:])
        for j in range(v2.shape[1]):
            idx = np.flatnonzero(is_max[:, j])
            idx = idx[np.argsort(v2[idx, j])[::-1][:8]]
            lo_list.append(t[np.maximum(idx - 1, 0)])
            hi_list.append(t[np.minimum(idx + 1, t.shape[0] - 1)])
            col_list.append(np.full(idx.shape, j))
    lo, hi, col = np.concatenate(lo_list), np.concatenate(hi_list), np.concatenate(col_list)
    rows = np.arange(lo.shape[0])

    def f(x):
        return np.asarray(fun(x), dtype=float).reshape(x.shape[0], -1)[rows, col]

    x1, x2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
    f1, f2 = f(x1), f(x2)
    for _ in range(80):
        if np.all(hi - lo <= 1e-12 * T):
            break
        left = f1 >= f2  # keep [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x2n = np.where(left, x1, lo + GOLDEN * (hi - lo))
        x1n = np.where(left, hi - GOLDEN * (hi - lo), x2)
        fx = f(np.where(left, x1n, x2n))
        f2, f1 = np.where(left, f1, fx), np.where(left, fx, f2)
        x1, x2 = x1n, x2n
    refined = np.maximum(f1, f2)
    np.maximum.at(best, col, refined)
    return float(best[0]) if scalar else best


def check_time(t, T: float) -> np.ndarray:
    """Times (float or array) in ``[0, T]``, up to rounding (then clipped into it).

    >>> check_time([0.0, 1.0 + 1e-12], 1.0).tolist()
    [0.0, 1.0]
    """
    arr = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"Expected finite times, got {t!r}")
    tol = 1e-9 * max(T, 1.0)
    if arr.size and (arr.min() < -tol or arr.max() > T + tol):
        raise ValueError(f"Expected times in [0, T={T:g}], got values in [{arr.min():g}, {arr.max():g}]")
    return np.clip(arr, 0.0, T)


def check_timing(timing) -> float:
    """The duration ``T`` of a timing law: an object with ``position``, ``velocity``,
    ``acceleration`` (of ``t``) and a positive ``T``."""
    for name in ("position", "velocity", "acceleration", "T"):
        if not hasattr(timing, name):
            raise ValueError(f"Expected a timing law with position/velocity/acceleration(t) and T, got {timing!r}")
    T = float(timing.T)
    if not (math.isfinite(T) and T > 0):
        raise ValueError(f"Expected a timing law with a positive duration T, got T={timing.T!r}")
    return T
