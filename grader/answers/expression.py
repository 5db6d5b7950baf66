"""A parsed answer: the tree, the student's text, and how it was understood."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cached_property

from .errors import AnswerError
from .evaluate import Undefined, evaluate, scalar_value
from .latex import from_latex, looks_like_latex
from .limits import DEFAULT_LIMITS, Limits
from .nodes import Name, Node, children, to_text
from .parser import parse_with_units
from .structure import Shape, dims_of, shape_of

__all__ = ["Expression", "parse"]


@dataclass(frozen=True)
class Expression:
    """A student's answer read as a formula."""

    node: Node
    text: str
    """exactly what the student typed"""
    has_units: bool = True
    """the answer names a unit (False: its dimension is None without a walk of the tree)"""

    @cached_property
    def reading(self) -> str:
        """The canonical form, echoed back so the student sees how it was read."""
        return to_text(self.node)

    @cached_property
    def names(self) -> frozenset[str]:
        """The declared variables the answer uses."""
        found: set[str] = set()
        stack = [self.node]
        while stack:
            n = stack.pop()
            if isinstance(n, Name):
                found.add(n.name)
            stack.extend(children(n))
        return frozenset(found) - {"pi", "e"}

    @cached_property
    def dims(self) -> tuple[int, ...] | None:
        """The dimension of the units the answer names, or None for a bare answer
        (checked when the answer is parsed); see :func:`.structure.dims_of`."""
        return dims_of(self.node, self.text) if self.has_units else None

    @cached_property
    def shape(self) -> Shape:
        """Number, vector, matrix or set (checked when the answer is parsed)."""
        return shape_of(self.node, self.text)

    def evaluate(self, env: Mapping[str, object] | None = None, max_seconds: float = 0.5):
        """Numeric value(s); see :func:`grader.answers.evaluate.evaluate`."""
        return evaluate(self.node, env, max_seconds)

    def value(self, max_seconds: float = 0.5) -> float:
        """The value of an answer without variables, as a float.

        >>> parse("sqrt(2)/2").value()
        0.7071067811865476
        """
        if self.names:
            raise AnswerError(f"Your answer should be a number, but it uses {', '.join(sorted(self.names))}")
        if self.shape.kind != "scalar":
            raise AnswerError(f"Your answer should be a number, but it is {self.shape.describe()}")
        try:
            return scalar_value(self.node, max_seconds)
        except Undefined as exc:
            raise AnswerError(f"Your answer has no value: {exc.reason}", exc.node.column, self.text) from None


def parse(text: str, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS, *,
          context: str = "scalar", decimal_comma: bool = False) -> Expression:
    """Parse a student's answer, or raise :class:`AnswerError` with a message and a column.

    ``context`` and ``decimal_comma``: see :func:`.parser.parse_tree`. Units are
    evaluated in base units (``30 deg`` is 0.5236, ``46 mm`` is 0.046); ``dims`` says
    which, for conversion to a part's unit.

    >>> parse("2pi/4096").reading
    '2*pi/4096'
    >>> round(parse("30 deg").value(), 6)
    0.523599
    >>> parse(r"$1.534 \\times 10^{-3}$").value()
    0.001534
    """
    source = text
    if isinstance(text, str) and looks_like_latex(text):  # pasted from a key's LaTeX source
        if len(text) > limits.max_length:
            raise AnswerError(f"Your answer is {len(text):,} characters long; the limit is {limits.max_length:,}")
        source = from_latex(text)
    try:
        tree, has_units = parse_with_units(source, variables, limits, context=context, decimal_comma=decimal_comma)
    except AnswerError as exc:
        if source is text:
            raise
        raise AnswerError(f"{exc.message} (your LaTeX was read as '{source}')", exc.column, source) from None
    expr = Expression(tree, text, has_units)
    expr.shape  # noqa: B018 -- checks that vectors and matrices are combined sensibly
    expr.dims  # noqa: B018 -- and that units are combined sensibly
    return expr
