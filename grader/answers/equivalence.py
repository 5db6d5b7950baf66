"""Deciding whether two expressions are equal, numerically (as WeBWorK and Numbas do).

Both sides are evaluated at random points of the variables' domains, all points at
once. Points where either side is undefined are skipped and replaced by new ones;
the verdict needs ``points`` valid points. The points depend only on the expected
answer, so every student is checked at the same points and a re-run gives the same
verdict. An exact check with sympy is only a fallback, run in a child process with a
time limit, when too few points are valid.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .evaluate import evaluate
from .nodes import Node
from .parser import parse_tree

__all__ = ["Comparison", "Domains", "compare", "expected_function", "normalise_domains"]

DEFAULT_DOMAIN = (-3.0, 3.0)
Domains = Mapping[str, tuple[float, float]]


def normalise_domains(variables) -> dict[str, tuple[float, float]]:
    """``{"q1": (-pi, pi)}``, or a list of names (each on the default domain)."""
    if variables is None:
        return {}
    if isinstance(variables, Mapping):
        out = {}
        for name, dom in variables.items():
            lo, hi = (DEFAULT_DOMAIN if dom is None else (float(dom[0]), float(dom[1])))
            if not lo < hi:
                raise ValueError(f"Expected a domain (low, high) with low < high for {name}, got {dom!r}")
            out[str(name)] = (lo, hi)
        return out
    return {str(name): DEFAULT_DOMAIN for name in variables}


class _Compiled:
    """The expected answer as a vectorised function of the variables."""

    def __init__(self, fn, shape: tuple[int, ...]):
        self.fn, self.shape = fn, shape

    def __call__(self, env: dict[str, np.ndarray], k: int) -> np.ndarray:
        return np.broadcast_to(np.asarray(self.fn(env), dtype=float), (*self.shape, k)) if self.shape else \
            np.broadcast_to(np.asarray(self.fn(env), dtype=float), (k,))


@lru_cache(maxsize=4096)
def _lambdified(entries: tuple, names: tuple[str, ...]):
    import sympy as sp

    symbols = []
    by_name = {}
    for e in entries:
        for s in e.free_symbols:
            by_name.setdefault(s.name, set()).add(s)
    unknown = sorted(set(by_name) - set(names))
    if unknown:
        raise ValueError(f"Expected answer uses {unknown}, which are not among the declared variables {list(names)}")
    for n in names:
        symbols.append(sorted(by_name.get(n, {sp.Symbol(n)}), key=str)[0])
    # every assumption-variant of a symbol with the same name stands for the same variable
    subs = {s: symbols[names.index(n)] for n, group in by_name.items() for s in group}
    exprs = [e.xreplace(subs) for e in entries]
    return sp.lambdify(symbols, exprs, modules="numpy")


def _is_sympy(x) -> bool:
    return type(x).__module__.startswith("sympy")


def expected_function(expected, names: Sequence[str]) -> _Compiled:
    """Compile the expected answer: a sympy expression or Matrix, a string in answer
    syntax, a number, or a (nested) list of these. Only a sympy answer imports sympy
    (an answer key read back from a manifest holds formulas as text)."""
    names = tuple(names)
    if isinstance(expected, str):
        node = parse_tree(expected, names)
        return _Compiled(lambda env, node=node: evaluate(node, env, strict=False), ())
    if isinstance(expected, (list, tuple, np.ndarray)) or (_is_sympy(expected) and hasattr(expected, "tolist")):
        arr = expected.tolist() if hasattr(expected, "tolist") else expected
        flat, shape = _flatten(arr)
        parts = [expected_function(e, names) for e in flat]
        def fn(env, parts=parts, shape=shape):
            k = len(next(iter(env.values()))) if env else 1
            return np.stack([p(env, k) for p in parts]).reshape(*shape, k)
        return _Compiled(fn, shape)
    if _is_sympy(expected):
        f = _lambdified((expected,), names)
        return _Compiled(lambda env, f=f: f(*(env[n] for n in names))[0], ())
    value = float(expected)
    return _Compiled(lambda env, value=value: value, ())


def _flatten(arr) -> tuple[list, tuple[int, ...]]:
    if arr and isinstance(arr[0], (list, tuple)):
        rows = [list(r) for r in arr]
        return [x for r in rows for x in r], (len(rows), len(rows[0]))
    return list(arr), (len(arr),)


@dataclass(frozen=True)
class Comparison:
    equal: np.ndarray | bool
    """per entry (or one bool): equal at every valid point"""
    valid_points: int
    student_undefined: bool
    """the student's side is undefined at points where the expected side is defined"""
    factor: float | None = None
    """the constant ratio student/expected, when there is one"""
    witness: dict[str, float] | None = None
    """a point where they differ"""


def _rms(x: np.ndarray) -> np.ndarray:
    """Root mean square over the sample axis, without overflow (values near 1e200 square to inf)."""
    m = np.max(np.abs(x), axis=-1, keepdims=True)
    m = np.where((m > 0) & np.isfinite(m), m, 1.0)
    return m * np.sqrt(np.mean((x / m) ** 2, axis=-1, keepdims=True))


def _text(x) -> str:
    """The expected answer's text for the seed of its sample points: ``str`` of each
    entry, in the brackets Python prints for tuples and lists, so that a formula and its
    text (a key read back from a manifest) give the same points."""
    if isinstance(x, tuple):
        return "(" + ", ".join(map(_text, x)) + ("," if len(x) == 1 else "") + ")"
    if isinstance(x, list):
        return "[" + ", ".join(map(_text, x)) + "]"
    return str(x)


def _seed(expected, names) -> int:
    return int.from_bytes(hashlib.sha256(repr((_text(expected), tuple(names))).encode()).digest()[:8], "big")


@lru_cache(maxsize=4096)
def _prepared_cached(expected, names: tuple[str, ...]) -> tuple[_Compiled, int]:
    return expected_function(expected, names), _seed(expected, names)


def prepared(expected, names: tuple[str, ...]) -> tuple[_Compiled, int]:
    """The compiled expected answer and the seed of its sample points, built once per
    expected answer (printing a sympy expression for the seed costs more than grading)."""
    try:
        return _prepared_cached(expected, names)
    except TypeError:  # unhashable (a list, a mutable Matrix): build it each time
        return expected_function(expected, names), _seed(expected, names)


def compare(node: Node, expected, domains: Domains, *, rtol: float = 1e-6, atol: float = 1e-10, points: int = 12,
            mode: str = "equal", max_seconds: float = 0.5) -> Comparison:
    """Compare a student's tree with the expected answer at random points.

    ``mode``: ``"equal"``, ``"sign"`` (equal up to a sign) or ``"factor"`` (up to a
    non-zero constant factor).
    """
    with np.errstate(all="ignore"):
        return _compare(node, expected, domains, rtol, atol, points, mode, max_seconds)


def _compare(node, expected, domains, rtol, atol, points, mode, max_seconds) -> Comparison:
    names = tuple(domains)
    want, seed = prepared(expected, names)
    rng = np.random.default_rng(seed)
    lo = np.array([domains[n][0] for n in names])
    hi = np.array([domains[n][1] for n in names])
    got_a, got_b, envs = [], [], []
    defined_b = undefined_a = 0
    total = 0
    for _ in range(6):
        k = 2 * points
        x = lo[:, None] + (hi - lo)[:, None] * rng.random((len(names), k)) if names else np.zeros((0, k))
        env = {n: x[i] for i, n in enumerate(names)}
        b = want(env, k)
        a = evaluate(node, env if names else {}, max_seconds, strict=False)
        a = np.broadcast_to(np.asarray(a, dtype=float), b.shape)
        ok_b = np.isfinite(b).reshape(-1, k).all(axis=0)
        ok_a = np.isfinite(a).reshape(-1, k).all(axis=0)
        defined_b += int(ok_b.sum())
        undefined_a += int((ok_b & ~ok_a).sum())
        keep = ok_a & ok_b
        got_a.append(a[..., keep])
        got_b.append(b[..., keep])
        envs.append(x[:, keep])
        total += int(keep.sum())
        if total >= points or not names:
            break
    # the student's side undefined at more than 1 in 10 of the points where the expected
    # side is defined (log(q1) for log(q1^2)/2) is another function, not a rounding issue
    student_undefined = defined_b > 0 and undefined_a > 0.1 * defined_b
    a = np.concatenate(got_a, axis=-1)[..., :points]
    b = np.concatenate(got_b, axis=-1)[..., :points]
    xs = np.concatenate(envs, axis=-1)[:, :points]
    n = a.shape[-1]
    if n == 0:
        return Comparison(False, 0, student_undefined)
    # symmetric in the two sides: the scale of a point is the larger of |a| and |b|,
    # floored at 1% of the RMS value so that zero crossings do not demand exactness
    scale = np.maximum(_rms(a), _rms(b))
    tol = atol + rtol * np.maximum(np.maximum(np.abs(a), np.abs(b)), 1e-2 * scale)
    tol = np.where(np.isfinite(tol), tol, 0.0)  # an infinite tolerance would accept anything
    factor = None
    scale_b = _rms(b)  # ratios are taken where the expected side is not near zero
    if mode == "factor":
        big = np.abs(b) > 1e-3 * scale_b
        ratios = a[big] / b[big]
        if ratios.size and np.all(np.isfinite(ratios)):
            factor = float(np.median(ratios))
        c = factor if factor not in (None, 0.0) else 1.0
        close = np.abs(a - c * b) <= np.abs(c) * tol
        if factor == 0.0:
            close = np.zeros_like(close)
    elif mode == "sign":
        plus = np.abs(a - b) <= tol
        minus = np.abs(a + b) <= tol
        close = plus if plus.all() else minus
    else:
        close = np.abs(a - b) <= tol
    per_entry = close.all(axis=-1)
    witness = None
    bad = np.flatnonzero(~close.reshape(-1, n).all(axis=0))
    if bad.size and names:
        witness = {nm: float(xs[i, bad[0]]) for i, nm in enumerate(names)}
    if mode != "factor":
        big = np.abs(b) > 1e-3 * scale_b
        ratios = a[big] / b[big] if big.any() else np.array([])
        if ratios.size and np.all(np.isfinite(ratios)) and np.ptp(ratios) <= 1e-6 * max(1.0, abs(np.median(ratios))):
            factor = float(np.median(ratios))
    return Comparison(per_entry if per_entry.shape else bool(per_entry), n, student_undefined, factor, witness)


def exact_difference_is_zero(node: Node, expected, seconds: float = 2.0) -> bool | None:
    """``simplify(student - expected) == 0`` in a child process with a time limit:
    True, False, or None when it did not finish (the bounded CAS fallback).

    The student's tree is turned into sympy inside the child, so that even building
    it (``9^9^9`` is an exact integer for sympy) is under the time limit.
    """
    import multiprocessing as mp

    from .tosympy import to_sympy

    ctx = mp.get_context("fork")
    queue = ctx.Queue()

    def work(q):
        import sympy as sp

        try:
            by_name = {s.name: s for s in expected.free_symbols}  # the expected answer's own symbols
            student = to_sympy(node)
            student = student.xreplace({s: by_name[s.name] for s in student.free_symbols if s.name in by_name})
            q.put(bool(sp.simplify(student - expected) == 0))
        except Exception:  # noqa: BLE001 -- any failure means "no answer"
            q.put(None)

    proc = ctx.Process(target=work, args=(queue,), daemon=True)
    proc.start()
    proc.join(seconds)
    if proc.is_alive():
        proc.kill()
        proc.join()
        return None
    try:
        return queue.get_nowait()
    except Exception:  # noqa: BLE001
        return None


def describe_point(point: Mapping[str, float]) -> str:
    return ", ".join(f"{k} = {v:.3g}" for k, v in point.items())
