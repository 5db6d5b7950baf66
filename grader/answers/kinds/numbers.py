"""Kinds ``number`` and ``integer``."""

from __future__ import annotations

import math
import re

from grader.formatting import latex_number, plain_number, unit_tex

from ..errors import AnswerError
from ..limits import DEFAULT_LIMITS, Limits
from ..nodes import BinOp, Neg, Node, Num, UnitSymbol
from ..verdict import Verdict
from .base import Kind
from .common import DEFAULT_RTOL, quick_number, read, tolerance_text, unit_reading, unit_scale, unreadable
from .display import tex_math
from .options import ATOL, PERIOD, RTOL, SIGFIGS

__all__ = ["INTEGER", "NUMBER", "grade_integer", "grade_number", "is_close", "near_miss_hint"]


def is_close(value: float, expected: float, rtol: float = DEFAULT_RTOL, atol: float = 0.0,
             period: float | None = None) -> bool:
    """``|value - expected| <= atol + rtol |expected|``, the difference taken modulo
    ``period`` (into ``[-period/2, period/2)``) when one is given.

    >>> is_close(0.001534, 2 * math.pi / 4096)
    True
    >>> is_close(-math.pi, math.pi, atol=1e-9, period=2 * math.pi)
    True
    """
    diff = value - expected
    if period:
        diff = (diff + period / 2) % period - period / 2
    return abs(diff) <= atol + rtol * abs(expected)


def agrees_to_sigfigs(value: float, expected: float, sigfigs: int) -> bool:
    """``value`` is ``expected`` rounded to ``sigfigs`` significant figures, within half a
    unit of the last figure.

    >>> agrees_to_sigfigs(0.00153, 0.0015339, 3), agrees_to_sigfigs(0.0015, 0.0015339, 3)
    (True, False)
    """
    if expected == 0:
        return value == 0
    unit = 10 ** (math.floor(math.log10(abs(expected))) - sigfigs + 1)
    return abs(value - expected) <= 0.5 * unit * (1 + 1e-9)


def near_miss_hint(value: float, expected: float, rtol: float, atol: float, period: float | None) -> str:
    """A generic hint for a wrong number: sign, power of ten, rounding."""
    if expected != 0 and is_close(-value, expected, rtol, atol, period):
        return " Check the sign."
    if value != 0 and expected != 0 and value * expected > 0:
        ratio = math.log10(abs(value / expected))
        k = round(ratio)
        if k != 0 and abs(ratio - k) < 1e-3 and abs(k) <= 9:
            return f" It is off by a factor of 10^{k}: check the units."
        if abs(abs(value / expected) - 180 / math.pi) < 1e-2 * 180 / math.pi:
            return " It looks like degrees where radians were asked."
        if abs(abs(expected / value) - 180 / math.pi) < 1e-2 * 180 / math.pi:
            return " It looks like radians where degrees were asked."
    if is_close(value, expected, 10 * rtol, 10 * atol, period):
        return " It is close: check your rounding and use more significant figures."
    return ""


def grade_number(expected: float, text: object, *, rtol: float = DEFAULT_RTOL, atol: float = 0.0,
                 period: float | None = None, sigfigs: int | None = None, unit: str = "",
                 decimal_comma: bool = False, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A real number in the part's ``unit``; exact forms accepted (``pi/4``,
    ``2*pi/4096``), and units of the same dimension converted (``30 deg`` where the
    part asks for rad, ``46 mm`` where it asks for m).

    Correct when ``|x - expected| <= atol + rtol |expected|`` (modulo ``period`` if given);
    with ``sigfigs`` the answer must also be right to that many significant figures.

    >>> grade_number(2 * math.pi / 4096, "2pi/4096").correct
    True
    >>> grade_number(0.5, "-0.5").message
    'Your answer -0.5 is not the expected value (tolerance 0.5%). Check the sign.'
    >>> v = grade_number(30.0, "0.5236 rad", unit="deg")
    >>> v.correct, v.reading
    (True, '0.5236 rad = 30.0001 deg')
    """
    quick = quick_number(text, unit, limits.max_literal_digits)
    if quick is not None:
        value, reading, _ = quick
    else:
        try:
            _, value, reading, _ = read_quantity(text, unit, decimal_comma, limits)
        except AnswerError as exc:
            return unreadable(exc)
    expected = float(expected)
    close = is_close(value, expected, rtol, atol, period)
    if close and sigfigs is not None and not period and not agrees_to_sigfigs(value, expected, sigfigs):
        return Verdict(False, 0.0, f"Your answer {value:.6g} is near the expected value but not right to "
                       f"{sigfigs} significant figures.", reading, value)
    if close:
        return Verdict(True, 1.0, "Correct.", reading, value)
    hint = near_miss_hint(value, expected, rtol, atol, period)
    return Verdict(False, 0.0, f"Your answer {value:.6g} is not the expected value "
                   f"(tolerance {tolerance_text(rtol, atol)}).{hint}", reading, value)


def read_quantity(text: object, unit: str, decimal_comma: bool, limits: Limits):
    """A one-value answer read by the parser: (expression, value in the part's ``unit``,
    reading, unit scale), or :class:`AnswerError`."""
    expr = read(text, (), limits, decimal_comma=decimal_comma)
    scale = unit_scale(expr, unit)
    value = expr.value(limits.max_seconds) * scale
    return expr, value, unit_reading(expr, value, unit, scale), scale


_EXACT_BITS = 4096
"""Largest exact integer (in bits) :func:`exact_integer` builds."""


def exact_integer(node: Node) -> int | None:
    """The exact value of an integer answer (``2^60 + 1``, ``17 bits``), or None when it
    is not whole-number arithmetic. Floats lose exactness above 2^53; this does not.

    >>> exact_integer(read("2^60 + 1").node) - 2**60, exact_integer(read("1/2").node)
    (1, None)
    """
    if isinstance(node, Num):
        return int(node.text) if node.text.isdigit() else None
    if isinstance(node, Neg):
        inner = exact_integer(node.operand)
        return None if inner is None else -inner
    if isinstance(node, BinOp) and isinstance(node.right, UnitSymbol) and node.op == "*" \
            and node.right.factor == 1.0:
        return exact_integer(node.left)  # 17 bits
    if not isinstance(node, BinOp) or node.op not in "+-*^":
        return None
    left, right = exact_integer(node.left), exact_integer(node.right)
    if left is None or right is None:
        return None
    if node.op == "^":
        if right < 0 or abs(left).bit_length() * right > _EXACT_BITS:
            return None
        return left**right
    out = left + right if node.op == "+" else left - right if node.op == "-" else left * right
    return out if out.bit_length() <= _EXACT_BITS else None


_WHOLE = re.compile(r"[ \t\r\n]*([-+]?)([0-9]+)[ \t\r\n]*")  # ASCII digits and plain spaces only, as the parser


def grade_integer(expected: int, text: object, *, unit: str = "", decimal_comma: bool = False,
                  limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A whole number (bits, pulses, teeth, turns), compared exactly, also above 2^53.

    >>> grade_integer(7, "7").correct, grade_integer(17, "17 bits", unit="bits").correct
    (True, True)
    >>> grade_integer(7, "6.32").message
    'Your answer 6.32 is not a whole number; this part asks for an integer.'
    >>> grade_integer(2**60 + 1, "2^60").correct
    False
    """
    quick = _WHOLE.fullmatch(text) if isinstance(text, str) else None
    if quick is not None and len(quick.group(2)) <= limits.max_literal_digits:  # the commonest: digits alone
        sign, digits = quick.groups()
        exact = -int(digits) if sign == "-" else int(digits)
        value, reading = float(exact), f"-{digits}" if sign == "-" else digits
    else:
        try:
            expr, value, reading, scale = read_quantity(text, unit, decimal_comma, limits)
        except AnswerError as exc:
            return unreadable(exc)
        exact = exact_integer(expr.node) if scale == 1.0 else None
    if exact is None and abs(value) >= 2**53:
        return unreadable(AnswerError("Your answer is too large to compare exactly unless it is written as a whole "
                                      "number (digits, +, -, * and powers)"))
    nearest = exact if exact is not None else round(value)
    if exact is None and abs(value - nearest) > 1e-9 * max(1.0, abs(value)):
        return Verdict(False, 0.0, f"Your answer {value:.6g} is not a whole number; this part asks for an integer.",
                       reading, value)
    if nearest == int(expected):
        return Verdict(True, 1.0, "Correct.", reading, nearest)
    return Verdict(False, 0.0, f"Your answer {nearest} is not the expected value.", reading, nearest)


# -- the kinds ---------------------------------------------------------------------------

def _plain_number(value, options) -> str:
    return plain_number(float(value), 4)


def _markdown_number(value, unit, options) -> str:
    return tex_math(latex_number(float(value), 4), unit)


def _plain_integer(value, options) -> str:
    return str(int(value))


def _markdown_integer(value, unit, options) -> str:
    return f"${int(value)}{unit_tex(unit)}$"


NUMBER = Kind(
    "number", grade_number, _plain_number, _markdown_number,
    help="a number or an exact form", examples=("0.001534", "2*pi/4096", "sqrt(2)/2", "1.534e-3"),
    options=(RTOL, ATOL, PERIOD, SIGFIGS), units=True, ranged=True)
"""A real number: ``|x - e| <= atol + rtol |e|``, modulo ``period``."""

INTEGER = Kind(
    "integer", grade_integer, _plain_integer, _markdown_integer,
    help="a whole number", examples=("7", "2^12", "4096", "12 bits"), units=True, ranged=True)
"""A whole number, equal exactly (also above 2^53)."""
