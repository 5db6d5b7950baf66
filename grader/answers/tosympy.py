"""Parsed answers as sympy objects, built node by node (never by parsing text), for
LaTeX readings and exact checks."""

from __future__ import annotations

from fractions import Fraction

from .nodes import Call, ListNode, Name, Neg, Node, Num, SetNode, UnitSymbol

__all__ = ["to_sympy"]


def _functions():
    import sympy as sp

    return {
        "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "cot": sp.cot, "sec": sp.sec, "csc": sp.csc,
        "asin": sp.asin, "acos": sp.acos, "atan": sp.atan, "arcsin": sp.asin, "arccos": sp.acos,
        "arctan": sp.atan, "atan2": sp.atan2, "arctan2": sp.atan2, "sinh": sp.sinh, "cosh": sp.cosh,
        "tanh": sp.tanh, "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "ln": sp.log,
        "log10": lambda x: sp.log(x, 10), "log2": lambda x: sp.log(x, 2), "abs": sp.Abs, "sign": sp.sign,
    }


def unit_factor(node: UnitSymbol):
    """A unit's factor as an exact sympy number: ``pi/180`` for deg, ``1/1000`` for mm.

    >>> from grader.answers.parser import parse_tree
    >>> unit_factor(parse_tree("2 deg").right), unit_factor(parse_tree("2 mm").right)
    (pi/180, 1/1000)
    """
    import math

    import sympy as sp

    per_pi = Fraction(node.factor / math.pi).limit_denominator(10_000)
    if per_pi and abs(float(per_pi) * math.pi - node.factor) <= 1e-15 * node.factor:
        return sp.Rational(per_pi.numerator, per_pi.denominator) * sp.pi
    f = Fraction(repr(node.factor))
    return sp.Rational(f.numerator, f.denominator)


def to_sympy(node: Node, symbols: dict | None = None):
    """The sympy expression (or Matrix, or list for a set) of a tree.

    Decimal literals become exact rationals (``0.25`` -> ``1/4``).

    >>> from grader.answers.parser import parse_tree
    >>> to_sympy(parse_tree("2pi/4096 + 0.25"))
    pi/2048 + 1/4
    >>> to_sympy(parse_tree("c12", ["q1", "q2"]))
    cos(q1 + q2)
    """
    import sympy as sp

    funcs = _functions()
    symbols = dict(symbols or {})

    def conv(n: Node):
        if isinstance(n, Num):
            f = Fraction(n.text) if len(n.text) <= 40 else Fraction(n.value)
            return sp.Rational(f.numerator, f.denominator)
        if isinstance(n, Name):
            if n.name == "pi":
                return sp.pi
            if n.name == "e":
                return sp.E
            if n.name not in symbols:
                symbols[n.name] = sp.Symbol(n.name, real=True)
            return symbols[n.name]
        if isinstance(n, Neg):
            return -conv(n.operand)
        if isinstance(n, UnitSymbol):
            return unit_factor(n)
        if isinstance(n, Call):
            return funcs[n.func](*(conv(a) for a in n.args))
        if isinstance(n, ListNode):
            items = [conv(i) for i in n.items]
            if items and isinstance(items[0], sp.MatrixBase):
                return sp.Matrix([list(r) for r in items])
            return sp.Matrix(items)
        if isinstance(n, SetNode):
            return [conv(i) for i in n.items]
        a, b = conv(n.left), conv(n.right)
        return {"+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b, "/": lambda: a / b,
                "^": lambda: a**b}[n.op]()

    return conv(node)
