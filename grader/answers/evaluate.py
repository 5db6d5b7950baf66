"""Numeric evaluation of a parsed answer, with a time bound.

Two paths share one walk of the tree:

- **scalar** (no variables, or variables bound to floats): Python floats and :mod:`math`,
  the fastest way to grade a number;
- **vectorised** (variables bound to equal-length numpy arrays): every sample point at
  once, as the expression kinds need.

Lists evaluate to numpy arrays with the sample axis last: a vector of ``n`` entries at
``k`` points has shape ``(n, k)``. In strict mode a node whose value is not finite where
its inputs were (``1/0``, ``sqrt(-1)``, an overflow) raises :class:`Undefined` naming
the node; with ``strict=False`` such points come back as ``nan`` for the caller to skip.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping

import numpy as np

from .errors import AnswerError
from .functions import CONSTANTS
from .nodes import BinOp, Call, ListNode, Name, Neg, Node, Num, SetNode, UnitSymbol

__all__ = ["Undefined", "evaluate", "scalar_value"]


class Undefined(ArithmeticError):
    """The expression has no finite value at (some of) the points."""

    def __init__(self, node: Node, reason: str):
        super().__init__(reason)
        self.node = node
        self.reason = reason


def _cot(x):
    return 1.0 / math.tan(x)


def _sign(x):
    return float((x > 0) - (x < 0))


_MATH = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan,
    "cot": _cot, "sec": lambda x: 1.0 / math.cos(x), "csc": lambda x: 1.0 / math.sin(x),
    "asin": math.asin, "acos": math.acos, "atan": math.atan,
    "arcsin": math.asin, "arccos": math.acos, "arctan": math.atan,
    "atan2": math.atan2, "arctan2": math.atan2,
    "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh,
    "sqrt": math.sqrt, "exp": math.exp, "log": math.log, "ln": math.log, "log10": math.log10, "log2": math.log2,
    "abs": abs, "sign": _sign,
}

_NUMPY = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan,
    "cot": lambda x: 1.0 / np.tan(x), "sec": lambda x: 1.0 / np.cos(x), "csc": lambda x: 1.0 / np.sin(x),
    "asin": np.arcsin, "acos": np.arccos, "atan": np.arctan,
    "arcsin": np.arcsin, "arccos": np.arccos, "arctan": np.arctan,
    "atan2": np.arctan2, "arctan2": np.arctan2,
    "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh,
    "sqrt": np.sqrt, "exp": np.exp, "log": np.log, "ln": np.log, "log10": np.log10, "log2": np.log2,
    "abs": np.abs, "sign": np.sign,
}

_REASONS = {"+": "the sum is too large", "-": "the difference is too large", "*": "the product overflows",
            "/": "it divides by zero", "^": "the power is undefined or too large"}


class _Evaluator:
    def __init__(self, env: Mapping[str, object], deadline: float, strict: bool):
        self.env = env
        self.deadline = deadline
        self.strict = strict
        self.steps = 0
        sizes = {np.shape(v)[0] for v in env.values() if isinstance(v, np.ndarray) and np.ndim(v) == 1}
        self.points = sizes.pop() if len(sizes) == 1 else None
        """the number of sample points in vectorised mode (None: scalar mode)"""

    def run(self, node: Node):
        self.steps += 1
        if self.steps & 255 == 0 and time.perf_counter() > self.deadline:
            raise AnswerError("Your answer takes too long to evaluate")
        if isinstance(node, Num):
            return node.value
        if isinstance(node, Name):
            value = self.env.get(node.name)
            return CONSTANTS[node.name] if value is None else value
        if isinstance(node, BinOp):
            return self.binop(node, self.run(node.left), self.run(node.right))
        if isinstance(node, Call):
            return self.call(node, [self.run(a) for a in node.args])
        if isinstance(node, Neg):
            return -self.run(node.operand)
        if isinstance(node, UnitSymbol):
            return node.factor
        if isinstance(node, ListNode):
            return self.stack(node)
        if isinstance(node, SetNode):
            return tuple(self.run(item) for item in node.items)
        raise TypeError(f"unknown node {node!r}")

    def stack(self, node: ListNode):
        values = [np.asarray(self.run(item), dtype=float) for item in node.items]
        if not values:
            return np.zeros((0,))
        if self.points is not None:  # every entry on the sample axis, constants included
            values = [v if isinstance(item, ListNode) else np.broadcast_to(v, (self.points,))
                      for item, v in zip(node.items, values)]
        if isinstance(node.items[0], ListNode):
            lengths = {v.shape[0] if v.ndim else 1 for v in values}
            if len(lengths) > 1:
                raise AnswerError("The rows of your matrix have different lengths "
                                  f"({', '.join(str(len(r.items)) for r in node.items)})", node.column)
        try:
            return np.stack(np.broadcast_arrays(*values))
        except ValueError:
            raise AnswerError("The entries of your vector or matrix do not fit together", node.column) from None

    def call(self, node: Call, args):
        if any(isinstance(a, np.ndarray) for a in args):
            out = _NUMPY[node.func](*args)
            return self.check(node, out, args, f"{node.func}(...) has no finite value there")
        try:
            out = _MATH[node.func](*args)
        except (ValueError, OverflowError, ZeroDivisionError):
            if self.strict:
                raise Undefined(node, f"{node.func}(...) has no finite value there") from None
            return math.nan
        if self.strict and not math.isfinite(out):
            raise Undefined(node, f"{node.func}(...) has no finite value there")
        return out

    def binop(self, node: BinOp, left, right):
        op = node.op
        if isinstance(left, float) and isinstance(right, float):
            try:
                if op == "+":
                    out = left + right
                elif op == "-":
                    out = left - right
                elif op == "*":
                    out = left * right
                elif op == "/":
                    out = left / right
                else:
                    out = math.pow(left, right)
            except (ValueError, OverflowError, ZeroDivisionError):
                if self.strict:
                    raise Undefined(node, _REASONS[op]) from None
                return math.nan
            if self.strict and not math.isfinite(out):
                raise Undefined(node, _REASONS[op])
            return out
        if op == "+":
            out = np.add(left, right)
        elif op == "-":
            out = np.subtract(left, right)
        elif op == "*":
            out = np.multiply(left, right)
        elif op == "/":
            out = np.divide(left, right)
        else:
            out = np.power(left, right)
        return self.check(node, out, (left, right), _REASONS[op])

    def check(self, node: Node, out, inputs, reason: str):
        if not self.strict or np.all(np.isfinite(out)):
            return out
        finite_in = np.ones(np.shape(out), dtype=bool)
        for x in inputs:
            finite_in &= np.isfinite(x)
        if np.any(finite_in & ~np.isfinite(out)):
            raise Undefined(node, reason)
        return out


def evaluate(node: Node, env: Mapping[str, object] | None = None, max_seconds: float = 0.5, strict: bool = True):
    """Evaluate a tree with variables bound in ``env`` (floats, or equal-length arrays).

    >>> from grader.answers.parser import parse_tree
    >>> evaluate(parse_tree("2*pi/4096"))
    0.0015339807878856412
    >>> evaluate(parse_tree("2*q1", ["q1"]), {"q1": np.array([1.0, 2.0])})
    array([2., 4.])
    >>> evaluate(parse_tree("[1, 2] * 3"))
    array([3., 6.])
    >>> evaluate(parse_tree("1/q", ["q"]), {"q": np.array([0.0, 2.0])}, strict=False)
    array([inf, 0.5])
    >>> evaluate(parse_tree("[q 1; 0 2]", ["q"]), {"q": np.array([3.0, 4.0])}).shape  # (rows, columns, points)
    (2, 2, 2)
    """
    with np.errstate(all="ignore"):
        env = {k: (float(v) if isinstance(v, int) else v) for k, v in (env or {}).items()}
        out = _Evaluator(env, time.perf_counter() + max_seconds, strict).run(node)
        if strict and not isinstance(out, tuple) and not np.all(np.isfinite(out)):
            raise Undefined(node, "the value is too large")
        return out


def scalar_value(node: Node, max_seconds: float = 0.5) -> float:
    """The value of a tree that holds no vector, matrix, set or variable, with Python
    floats alone (no numpy state to set up: the fast path of number answers).

    >>> from grader.answers.parser import parse_tree
    >>> scalar_value(parse_tree("2*pi/4096"))
    0.0015339807878856412
    """
    out = float(_Evaluator({}, time.perf_counter() + max_seconds, True).run(node))
    if not math.isfinite(out):
        raise Undefined(node, "the value is too large")
    return out
