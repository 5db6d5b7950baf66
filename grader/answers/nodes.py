"""The expression tree a student's answer is parsed into, and its canonical printing.

Nodes are small immutable records. Each knows its 1-based ``column`` in the student's
text (for messages) and its ``depth`` (the parser bounds it, so that walking a tree
never meets Python's recursion limit).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Num:
    value: float
    text: str
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class Name:
    """A constant (``pi``, ``e``) or one of the part's declared variables."""

    name: str
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class Neg:
    operand: Node
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class BinOp:
    op: str  # one of + - * / ^
    left: Node
    right: Node
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class Call:
    func: str
    args: tuple[Node, ...]
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class UnitSymbol:
    """A unit (``deg``, ``mm``, ``N``): ``30 deg`` is ``30 * deg``, worth ``factor`` base
    units each (:mod:`.units`); its dimension is checked against the part's unit."""

    symbol: str
    factor: float
    dims: tuple[int, ...]
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class ListNode:
    """``[a, b, c]``: a vector, or a matrix when its items are lists (rows)."""

    items: tuple[Node, ...]
    column: int
    depth: int = 1


@dataclass(frozen=True, slots=True)
class SetNode:
    """``{a, b}``: values whose order does not matter."""

    items: tuple[Node, ...]
    column: int
    depth: int = 1


Node = Num | Name | UnitSymbol | Neg | BinOp | Call | ListNode | SetNode
NODE_TYPES = (Num, Name, UnitSymbol, Neg, BinOp, Call, ListNode, SetNode)


def children(node: Node) -> tuple[Node, ...]:
    """The direct sub-trees of a node."""
    if isinstance(node, Neg):
        return (node.operand,)
    if isinstance(node, BinOp):
        return (node.left, node.right)
    if isinstance(node, (Call, ListNode, SetNode)):
        return tuple(node.args if isinstance(node, Call) else node.items)
    return ()

_PREC = {"+": 1, "-": 1, "*": 2, "/": 2, "^": 4}
_NEG_PREC = 3
_ATOM = 5


def _prec(node: Node) -> int:
    if isinstance(node, BinOp):
        return _PREC[node.op]
    if isinstance(node, Neg):
        return _NEG_PREC
    if isinstance(node, Num) and node.value < 0:
        return _NEG_PREC
    return _ATOM


def is_unit(node: Node) -> bool:
    """``node`` is made of units only (``N m``, ``rad/s^2``): printed after a space."""
    if isinstance(node, UnitSymbol):
        return True
    if isinstance(node, BinOp):
        if node.op == "^":
            return is_unit(node.left) and isinstance(node.right, (Num, Neg))
        return node.op in "*/" and is_unit(node.left) and is_unit(node.right)
    return False


def _wrap(node: Node, at_least: int) -> str:
    text = to_text(node)
    return f"({text})" if _prec(node) < at_least else text


def to_text(node: Node) -> str:
    """Print a tree back in the canonical syntax, with every multiplication explicit
    and only the parentheses that are needed. Parsing the result gives the same tree.

    >>> from grader.answers.parser import parse_tree
    >>> to_text(parse_tree("2pi/ (4096)"))
    '2*pi/4096'
    >>> to_text(parse_tree("-(q1+q2)^2 sin(q1)", variables=["q1", "q2"]))
    '-(q1 + q2)^2*sin(q1)'
    >>> to_text(parse_tree("240 rad/s²")), to_text(parse_tree("0.2 N·m"))
    ('240 rad/s^2', '0.2 N m')
    """
    if isinstance(node, Num):
        return node.text
    if isinstance(node, Name):
        return node.name
    if isinstance(node, UnitSymbol):
        return node.symbol
    if isinstance(node, Neg):
        return "-" + _wrap(node.operand, _NEG_PREC)
    if isinstance(node, Call):
        return f"{node.func}({', '.join(to_text(a) for a in node.args)})"
    if isinstance(node, ListNode):
        return "[" + ", ".join(to_text(a) for a in node.items) + "]"
    if isinstance(node, SetNode):
        return "{" + ", ".join(to_text(a) for a in node.items) + "}"
    p = _PREC[node.op]
    if node.op == "*" and is_unit(node.right) and not is_unit(node.left):  # 30 deg, [1, 2] m
        return f"{_wrap(node.left, p)} {to_text(node.right)}"
    if node.op == "*" and is_unit(node):  # N m
        return f"{to_text(node.left)} {_wrap(node.right, p + 1)}"
    if node.op == "^":  # right-associative
        return f"{_wrap(node.left, p + 1)}^{_wrap(node.right, p)}"
    left = _wrap(node.left, p)
    right = _wrap(node.right, p + 1)
    return f"{left} {node.op} {right}" if p == 1 else f"{left}{node.op}{right}"
