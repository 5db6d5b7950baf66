"""Numeric evaluation of a parsed answer, vectorised over points, with a time bound.

Values are numpy float arrays (or 0-d), so one walk of the tree evaluates an
expression at many sample points at once. A node whose result is not finite where its
inputs were (``1/0``, ``sqrt(-1)``, ``log(0)``, an overflow) raises :class:`Undefined`
naming the node, so that callers can either report it ("Your answer divides by zero
at column 3") or skip that sample point.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping

import numpy as np

from .errors import AnswerError
from .functions import CONSTANTS
from .nodes import BinOp, Call, Degrees, Name, Neg, Node, Num

__all__ = ["Undefined", "evaluate"]


class Undefined(ArithmeticError):
    """The expression has no finite value at (some of) the points."""

    def __init__(self, node: Node, reason: str):
        super().__init__(reason)
        self.node = node
        self.reason = reason


def _sign(x):
    return np.sign(x)


_FUNCS = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan,
    "cot": lambda x: 1.0 / np.tan(x), "sec": lambda x: 1.0 / np.cos(x), "csc": lambda x: 1.0 / np.sin(x),
    "asin": np.arcsin, "acos": np.arccos, "atan": np.arctan,
    "arcsin": np.arcsin, "arccos": np.arccos, "arctan": np.arctan,
    "atan2": np.arctan2, "arctan2": np.arctan2,
    "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh,
    "sqrt": np.sqrt, "exp": np.exp, "log": np.log, "ln": np.log, "log10": np.log10, "log2": np.log2,
    "abs": np.abs, "sign": _sign,
}

_DEG = math.pi / 180.0


class _Evaluator:
    def __init__(self, env: Mapping[str, object], deadline: float):
        self.env = env
        self.deadline = deadline
        self.steps = 0

    def tick(self) -> None:
        self.steps += 1
        if self.steps & 63 == 0 and time.perf_counter() > self.deadline:
            raise AnswerError("Your answer takes too long to evaluate")

    def run(self, node: Node):
        self.tick()
        if isinstance(node, Num):
            return np.float64(node.value)
        if isinstance(node, Name):
            if node.name in self.env:
                return self.env[node.name]
            return np.float64(CONSTANTS[node.name])
        if isinstance(node, Neg):
            return -self.run(node.operand)
        if isinstance(node, Degrees):
            return self.run(node.operand) * _DEG
        if isinstance(node, Call):
            args = [self.run(a) for a in node.args]
            out = _FUNCS[node.func](*args)
            return self.check(node, out, args, f"{node.func}(...) has no finite value there")
        left, right = self.run(node.left), self.run(node.right)
        op = node.op
        if op == "+":
            return left + right
        if op == "-":
            return left - right
        if op == "*":
            return self.check(node, left * right, (left, right), "the product overflows")
        if op == "/":
            return self.check(node, left / right, (left, right), "it divides by zero")
        return self.check(node, np.power(left, right), (left, right), "the power is undefined or too large")

    @staticmethod
    def check(node: Node, out, inputs, reason: str):
        if np.all(np.isfinite(out)):
            return out
        finite_in = np.ones(np.shape(out), dtype=bool)
        for x in inputs:
            finite_in &= np.isfinite(x)
        if np.any(finite_in & ~np.isfinite(out)):
            raise Undefined(node, reason)
        return out


def evaluate(node: Node, env: Mapping[str, object] | None = None, max_seconds: float = 0.5):
    """Evaluate a tree with variables bound in ``env`` (floats or equal-shape arrays).

    Raises :class:`Undefined` where the result is not finite, and :class:`AnswerError`
    when evaluation exceeds ``max_seconds``.

    >>> from grader.answers.parser import parse_tree
    >>> float(evaluate(parse_tree("2*pi/4096")))
    0.0015339807878856412
    >>> evaluate(parse_tree("2*q1", ["q1"]), {"q1": np.array([1.0, 2.0])})
    array([2., 4.])
    """
    with np.errstate(all="ignore"):
        ev = _Evaluator(env or {}, time.perf_counter() + max_seconds)
        out = ev.run(node)
        if not np.all(np.isfinite(out)):  # e.g. 1e308 + 1e308
            raise Undefined(node, "the value is too large")
        return out
