"""What shape an answer has (number, vector, matrix, set), and the operations between
shapes that make sense: a number times a vector, a vector plus a vector of the same
length; never a vector times a vector or the sine of a matrix."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import AnswerError
from .nodes import BinOp, Call, ListNode, Name, Neg, Node, Num, SetNode, UnitSymbol, children, is_unit

__all__ = ["Shape", "dims_of", "shape_of", "unit_text"]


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
    if isinstance(node, (Num, Name, UnitSymbol)):
        return SCALAR
    if isinstance(node, Neg):
        inner = shape_of(node.operand, text)
        if inner.kind == "set":
            raise _err("A set {...} cannot be negated; put the signs inside the braces", node, text)
        return inner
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


_TRIG = {"sin", "cos", "tan", "cot", "sec", "csc"}
_PASS_THROUGH = {"abs"}


def _unit_names(node: Node) -> list[str]:
    found: list[str] = []
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, UnitSymbol) and n.symbol not in found:
            found.append(n.symbol)
        stack.extend(reversed(children(n)))
    return found


def dims_of(node: Node, text: str | None = None) -> tuple[int, ...] | None:
    """The dimension of an answer over :data:`grader.answers.units.BASE`, or None when
    it carries no unit at all (a bare number is in the part's unit).

    Sums need terms of one dimension; a sum of a bare number and a quantity with a
    unit (``0.3 + 0.2 m``) is refused rather than guessed. Trigonometric functions
    take angles (``sin(30 deg)``); other functions take plain numbers.

    >>> from grader.answers.parser import parse_tree
    >>> dims_of(parse_tree("2 m / 4 s")) is not None, dims_of(parse_tree("pi/4"))
    (True, None)
    >>> dims_of(parse_tree("0.3 + 0.2 m"))
    Traceback (most recent call last):
    ...
    grader.answers.errors.AnswerError: Your answer gives a unit to some terms and not to others: write the unit after every term, or after the whole sum in parentheses, like (0.3 + 0.2) m (at column 5)
    """
    from . import units

    if isinstance(node, (Num, Name)):
        return None
    if isinstance(node, UnitSymbol):
        return node.dims
    if isinstance(node, Neg):
        return dims_of(node.operand, text)
    if isinstance(node, Call):
        args = [dims_of(a, text) for a in node.args]
        if node.func in _TRIG and args[0] in (None, units.DIMENSIONLESS, units.BASE_ANGLE):
            return None
        if node.func in _PASS_THROUGH:
            return args[0]
        if node.func == "sqrt" and args[0] is not None and all(e % 2 == 0 for e in args[0]):
            return tuple(e // 2 for e in args[0])
        if node.func in ("atan2", "arctan2") and args[0] == args[1]:
            return None
        if all(a in (None, units.DIMENSIONLESS) for a in args):
            return None
        raise _err(f"{node.func}(...) takes a plain number{' or an angle' if node.func in _TRIG else ''}, "
                   f"not a quantity in {', '.join(_unit_names(node))}", node, text)
    if isinstance(node, (ListNode, SetNode)):
        found = [dims_of(item, text) for item in node.items]
        kinds = set(found)
        if len(kinds) <= 1:
            return found[0] if found else None
        if None in kinds:
            raise _err("Your answer gives a unit to some entries and not to others: write the unit after every "
                       "entry, or once after the closing bracket", node, text)
        raise _err("The entries of your answer have units of different kinds "
                   f"({', '.join(units.describe_dims(k) for k in found if k is not None)})", node, text)
    left, right = dims_of(node.left, text), dims_of(node.right, text)
    if node.op in "+-":
        if left == right:
            return left
        if left is None or right is None:
            raise _err("Your answer gives a unit to some terms and not to others: write the unit after every term, "
                       "or after the whole sum in parentheses, like (0.3 + 0.2) m", node, text)
        raise _err(f"Your answer {'adds' if node.op == '+' else 'subtracts'} {units.describe_dims(left)} and "
                   f"{units.describe_dims(right)}", node, text)
    if node.op == "^":
        if right is not None:
            raise _err("A power cannot have a unit", node, text)
        if left is None:
            return None
        k = _integer_exponent(node.right)
        if k is None:
            raise _err("A unit can only be raised to a whole power, like m^2 or s^-1", node, text)
        return units.power(left, k)
    if left is None and right is None:
        return None
    left = units.DIMENSIONLESS if left is None else left
    right = units.DIMENSIONLESS if right is None else right
    return units.combine(left, right, 1 if node.op == "*" else -1)


def _integer_exponent(node: Node) -> int | None:
    sign = 1
    while isinstance(node, Neg):
        sign, node = -sign, node.operand
    if isinstance(node, Num) and float(node.value).is_integer() and abs(node.value) <= 12:
        return sign * int(node.value)
    return None


def unit_text(node: Node) -> str:
    """The units an answer names, as written in canonical form: ``rad/s^2`` for
    ``3 rad/s^2``, ``mm, s`` for ``2 mm + 3 s``.

    >>> from grader.answers.parser import parse_tree
    >>> unit_text(parse_tree("3 rad/s^2")), unit_text(parse_tree("3 kg m^2")), unit_text(parse_tree("2 1/s"))
    ('rad/s^2', 'kg m^2', '1/s')
    """
    from .nodes import to_text

    found: list[str] = []

    def peel(n: Node) -> tuple[Node | None, str]:
        """``n`` as (what the units apply to, the units after it)."""
        if is_unit(n):
            return None, to_text(n)
        if isinstance(n, BinOp) and n.op in "*/" and is_unit(n.right):
            value, units_before = peel(n.left)
            right = to_text(n.right)
            if n.op == "/" and isinstance(n.right, BinOp) and n.right.op != "^":
                right = f"({right})"
            if units_before:
                return value, f"{units_before} {right}" if n.op == "*" else f"{units_before}/{right}"
            return value, right if n.op == "*" else f"1/{right}"
        return n, ""

    def walk(n: Node) -> None:
        value, text = peel(n)
        if text and text not in found:
            found.append(text)
        if value is not None:
            for c in children(value):
                walk(c)

    walk(node)
    return ", ".join(found)
