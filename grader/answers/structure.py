"""What shape an answer has (number, vector, matrix, set), and the operations between
shapes that make sense: a number times a vector, a vector plus a vector of the same
length; never a vector times a vector or the sine of a matrix."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import AnswerError
from .nodes import Call, Degrees, ListNode, Name, Neg, Node, Num, SetNode

__all__ = ["Shape", "shape_of"]


@dataclass(frozen=True)
class Shape:
    kind: str  # "scalar", "vector", "matrix", "set"
    dims: tuple[int, ...] = ()

    def describe(self) -> str:
        if self.kind == "scalar":
            return "a number"
        if self.kind == "vector":
            return f"a vector of {self.dims[0]} entries"
        if self.kind == "matrix":
            return f"a {self.dims[0]}x{self.dims[1]} matrix"
        return f"a set of {self.dims[0]} values"


SCALAR = Shape("scalar")


def _err(message: str, node: Node, text: str | None) -> AnswerError:
    return AnswerError(message, node.column, text)


def shape_of(node: Node, text: str | None = None) -> Shape:
    """The shape of ``node``; raises :class:`AnswerError` where shapes do not fit.

    >>> from grader.answers.parser import parse_tree
    >>> shape_of(parse_tree("[[1, 2], [3, 4]] / 2")).describe()
    'a 2x2 matrix'
    >>> shape_of(parse_tree("[1, 2] * [3, 4]"))
    Traceback (most recent call last):
    ...
    grader.answers.errors.AnswerError: Your answer multiplies two vectors or matrices; write each entry out instead (at column 8)
    """
    if isinstance(node, (Num, Name)):
        return SCALAR
    if isinstance(node, (Neg, Degrees)):
        return shape_of(node.operand, text)
    if isinstance(node, Call):
        for arg in node.args:
            if shape_of(arg, text) != SCALAR:
                raise _err(f"{node.func}(...) applies to numbers, not to {shape_of(arg, text).describe()}", node, text)
        return SCALAR
    if isinstance(node, SetNode):
        for item in node.items:
            shape_of(item, text)
        return Shape("set", (len(node.items),))
    if isinstance(node, ListNode):
        shapes = [shape_of(item, text) for item in node.items]
        if not shapes:
            return Shape("vector", (0,))
        if all(s == SCALAR for s in shapes):
            return Shape("vector", (len(shapes),))
        if all(s.kind == "vector" for s in shapes):
            lengths = {s.dims[0] for s in shapes}
            if len(lengths) > 1:
                raise _err("The rows of your matrix have different lengths "
                           f"({', '.join(str(s.dims[0]) for s in shapes)}); inside brackets without commas a space "
                           "separates entries (as in MATLAB): write 2*q1, or separate entries with commas", node, text)
            return Shape("matrix", (len(shapes), shapes[0].dims[0]))
        raise _err("Each entry of a vector must be a number, and each row of a matrix a list of numbers", node, text)
    left, right = shape_of(node.left, text), shape_of(node.right, text)
    if "set" in (left.kind, right.kind):
        raise _err("A set {...} cannot be combined with other values; list the values inside the braces", node, text)
    if left == SCALAR and right == SCALAR:
        return SCALAR
    if node.op in "+-":
        if left != right:
            raise _err(f"Your answer adds {left.describe()} and {right.describe()}", node, text)
        return left
    if node.op == "*":
        if left != SCALAR and right != SCALAR:
            raise _err("Your answer multiplies two vectors or matrices; write each entry out instead", node, text)
        return left if right == SCALAR else right
    if node.op == "/" and right == SCALAR:
        return left
    raise _err(f"Your answer uses '{node.op}' with {left.describe()} and {right.describe()}", node, text)
