"""Kinds ``expression`` and ``symbolic_matrix``: formulas in declared variables,
compared by evaluation at random points of their domains (:mod:`..equivalence`)."""

from __future__ import annotations

import numpy as np

from grader.formatting import latex_matrix

from ..equivalence import compare, describe_point, exact_difference_is_zero, normalise_domains
from ..errors import AnswerError
from ..limits import DEFAULT_LIMITS, Limits
from ..verdict import Verdict
from .base import Kind
from .common import listing, read, unit_scale, unreadable
from .display import plain_entry, plain_rows, tex_entry, tex_math
from .options import ATOL, RTOL, UP_TO_FACTOR, UP_TO_SIGN, VARIABLES

__all__ = ["EXPRESSION", "SYMBOLIC_MATRIX", "grade_expression", "grade_symbolic_matrix"]

_MODES = {(False, False): "equal", (True, False): "sign", (False, True): "factor", (True, True): "factor"}


def _no_units(expr, unit: str) -> None:
    """Formulas are compared as written: a unit in one is accepted only when it is the
    part's own (``l1*cos(q1) m`` in a part in m), never converted inside a formula."""
    if expr.dims is not None and unit_scale(expr, unit) != 1.0:
        raise AnswerError("Write the formula without units (it is in "
                          f"{unit or 'the units the question gives'})")


def _try_exact(expr, expected, names) -> bool | None:
    import sympy as sp

    if isinstance(expected, str):  # a key read back as text: its formula, through the safe parser
        from ..parser import parse_tree
        from ..tosympy import to_sympy

        try:
            expected = to_sympy(parse_tree(expected, tuple(names)))
        except (AnswerError, ValueError, TypeError):
            return None
    if not isinstance(expected, sp.Basic):
        return None
    return exact_difference_is_zero(expr.node, expected)


def grade_expression(expected, text: object, *, variables=None, rtol: float = 1e-6, atol: float = 1e-10,
                     up_to_sign: bool = False, up_to_factor: bool = False, points: int = 12, unit: str = "",
                     decimal_comma: bool = False, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A formula in the declared ``variables`` (name -> (low, high) domain, or a list of
    names), right when it equals ``expected`` at random points of the domains.

    The course shorthands are understood when ``q1, q2, ...`` are declared
    (``c12 = cos(q1 + q2)``). ``up_to_sign`` also accepts ``-expected``; ``up_to_factor``
    any non-zero constant multiple.

    >>> import sympy as sp
    >>> q1, q2 = sp.symbols("q1 q2")
    >>> grade_expression(-sp.sin(q1) - sp.sin(q1 + q2), "-s1 - s12", variables=["q1", "q2"]).correct
    True
    >>> grade_expression(sp.cos(q1), "sin(q1)", variables=["q1"]).message
    'Your expression is not equivalent to the expected one (it differs at q1 = 1.32, for example).'
    """
    domains = normalise_domains(variables)
    try:
        expr = read(text, domains, limits, decimal_comma=decimal_comma)
        _no_units(expr, unit)
        if expr.shape.kind != "scalar":
            raise AnswerError(f"Your answer should be one expression, but it is {expr.shape.describe()}")
    except AnswerError as exc:
        return unreadable(exc)
    mode = _MODES[(up_to_sign, up_to_factor)]
    try:
        cmp = compare(expr.node, expected, domains, rtol=rtol, atol=atol, points=points, mode=mode,
                      max_seconds=limits.max_seconds)
    except AnswerError as exc:
        return unreadable(exc)
    if cmp.valid_points < max(3, points // 2):
        # Too few points: exact check only when the expected side is what is undefined
        if not cmp.student_undefined and _try_exact(expr, expected, domains):
            return Verdict(True, 1.0, "Correct.", expr.reading)
        if cmp.student_undefined:
            return Verdict(False, 0.0, "Your expression is undefined at most points where the expected one is "
                           "defined: check divisions, square roots and logarithms.", expr.reading)
        return Verdict(False, 0.0, "Your expression could not be checked at enough points of the domain; "
                       "write it another way.", expr.reading)
    if cmp.equal and cmp.student_undefined:
        return Verdict(False, 0.0, "Your expression is undefined at points where the expected one is defined "
                       "(a square root or a logarithm of a negative number, or a division by zero): it is not the "
                       "same function on the whole domain.", expr.reading)
    if cmp.equal:
        return Verdict(True, 1.0, "Correct.", expr.reading)
    hint = ""
    if cmp.factor is not None and abs(cmp.factor + 1) < 1e-6:
        hint = " It has the wrong sign."
    elif cmp.factor is not None and cmp.factor != 0:
        hint = f" It is off by a constant factor (about {cmp.factor:.3g})."
    where = f" (it differs at {describe_point(cmp.witness)}, for example)" if cmp.witness else ""
    return Verdict(False, 0.0, f"Your expression is not equivalent to the expected one{where}.{hint}", expr.reading)


def grade_symbolic_matrix(expected, text: object, *, variables=None, rtol: float = 1e-6, atol: float = 1e-10,
                          points: int = 12, unit: str = "", decimal_comma: bool = False,
                          limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A matrix (or vector) of formulas, entry by entry, with partial credit.

    >>> import sympy as sp
    >>> q1 = sp.Symbol("q1")
    >>> J = sp.Matrix([[-sp.sin(q1)], [sp.cos(q1)]])
    >>> grade_symbolic_matrix(J, "[-s1; c1]", variables=["q1"]).correct
    True
    """
    domains = normalise_domains(variables)
    exp = expected.tolist() if hasattr(expected, "tolist") else expected  # a sympy Matrix, an array
    if exp and not isinstance(exp[0], (list, tuple)):
        exp = [[e] for e in exp]
    rows, cols = len(exp), len(exp[0]) if exp else 0
    try:
        expr = read(text, domains, limits, context="array", decimal_comma=decimal_comma)
        _no_units(expr, unit)
        shape = expr.shape
        if shape.kind == "vector":
            got = (shape.dims[0], 1) if cols == 1 else (1, shape.dims[0])
        elif shape.kind == "matrix":
            got = shape.dims
        else:
            raise AnswerError(f"Your answer should be a matrix in brackets, like [a b; c d]; it is {shape.describe()}")
    except AnswerError as exc:
        return unreadable(exc)
    if got != (rows, cols):
        return Verdict(False, 0.0, f"Your matrix is {got[0]}x{got[1]}; a {rows}x{cols} matrix is expected "
                       "(rows x columns).", expr.reading)
    # tuples, so that the compiled expected matrix is cached per variant
    target = (tuple(tuple(r) for r in exp) if shape.kind == "matrix"
              else tuple(e[0] for e in exp) if cols == 1 else tuple(exp[0]))
    try:
        cmp = compare(expr.node, target, domains, rtol=rtol, atol=atol, points=points, max_seconds=limits.max_seconds)
    except AnswerError as exc:
        return unreadable(exc)
    if cmp.valid_points < max(3, points // 2):
        return Verdict(False, 0.0, "Your matrix is undefined at most points of the domain: check divisions and "
                       "square roots.", expr.reading)
    ok = np.asarray(cmp.equal, dtype=bool).reshape(rows, cols)
    if ok.all():
        return Verdict(True, 1.0, "Correct.", expr.reading)
    wrong = [f"({i + 1}, {j + 1})" for i, j in zip(*np.nonzero(~ok))]
    shown = wrong[:6] + (["..."] if len(wrong) > 6 else [])
    what = "Entry" if len(wrong) == 1 else "Entries"
    tail = "is not equivalent to the expected entry" if len(wrong) == 1 else "are not equivalent to the expected entries"
    return Verdict(False, float(ok.mean()), f"{what} {listing(shown)} {tail}.", expr.reading)


# -- the kinds ---------------------------------------------------------------------------

def _plain_expression(value, options) -> str:
    return plain_entry(value)


def _markdown_expression(value, unit, options) -> str:
    return tex_math(tex_entry(value), unit)


def _plain_symbolic_matrix(value, options) -> str:
    # commas: inside brackets a space would separate entries
    return "[" + ", ".join("[" + ", ".join(plain_entry(x) for x in r) + "]" for r in plain_rows(value)) + "]"


def _markdown_symbolic_matrix(value, unit, options) -> str:
    return tex_math(latex_matrix(value), unit)


EXPRESSION = Kind(
    "expression", grade_expression, _plain_expression, _markdown_expression,
    help="a formula in the part's variables (c1 = cos(q1), s12 = sin(q1 + q2))",
    examples=("-l1 s1 - l2 s12", "cos(q1 + q2)", "l1*l2*sin(q2)"),
    options=(VARIABLES, RTOL, ATOL, UP_TO_SIGN, UP_TO_FACTOR))
"""A formula in declared variables, equal at random points of their domains."""

SYMBOLIC_MATRIX = Kind(
    "symbolic_matrix", grade_symbolic_matrix, _plain_symbolic_matrix, _markdown_symbolic_matrix,
    help="a matrix of formulas, row by row", examples=("[-s1 -s12; c1 c12]", "[[-l1 s1, 0], [l1 c1, 1]]"),
    options=(VARIABLES, RTOL, ATOL))
"""A matrix of formulas: every entry as for expressions, partial credit."""
