"""Answer kinds: how a student's text is compared with the expected answer.

One function per kind, ``grade_<kind>(expected, text, **options) -> Verdict``, and
:func:`grade_answer` to call one by name. The kinds know nothing of robotics.
Messages are for the student and never reveal the expected answer.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from .errors import AnswerError
from .expression import parse
from .limits import DEFAULT_LIMITS, Limits
from .verdict import Verdict

__all__ = ["DEFAULT_RTOL", "KINDS", "grade_answer", "grade_integer", "grade_number", "is_close"]

DEFAULT_RTOL = 5e-3
"""Default relative tolerance of ``number``: an answer right to three significant figures passes."""


def _as_text(text: object) -> str:
    if isinstance(text, bool) or text is None:
        raise AnswerError("Your answer should be a number")
    if isinstance(text, (int, float)):
        return repr(text)
    if not isinstance(text, str):
        raise AnswerError(f"Your answer must be text, got {type(text).__name__}")
    return text


def _unreadable(exc: AnswerError) -> Verdict:
    return Verdict(False, 0.0, str(exc), None, None, readable=False)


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


def _percent(rtol: float) -> str:
    return f"{rtol * 100:.3g}%"


def _near_miss_hint(value: float, expected: float, rtol: float, atol: float, period: float | None) -> str:
    """A generic hint for a wrong number: sign, power of ten, rounding."""
    if expected != 0 and is_close(-value, expected, rtol, atol, period):
        return " Check the sign."
    if value != 0 and expected != 0 and value * expected > 0:
        ratio = math.log10(abs(value / expected))
        k = round(ratio)
        if k != 0 and abs(ratio - k) < 1e-3 and abs(k) <= 9:
            return f" It is off by a factor of 10^{k}: check the units."
    if is_close(value, expected, 10 * rtol, 10 * atol, period):
        return " It is close: check your rounding and use more significant figures."
    return ""


def grade_number(expected: float, text: object, *, rtol: float = DEFAULT_RTOL, atol: float = 0.0,
                 period: float | None = None, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A real number, exact forms accepted (``pi/4``, ``2*pi/4096``, ``30 deg``).

    Correct when ``|x - expected| <= atol + rtol |expected|`` (modulo ``period`` if given).

    >>> grade_number(2 * math.pi / 4096, "2pi/4096").correct
    True
    >>> grade_number(0.5, "-0.5").message
    'Your answer -0.5 is not the expected value (tolerance 0.5%). Check the sign.'
    """
    try:
        expr = parse(_as_text(text), (), limits)
        value = expr.value(limits.max_seconds)
    except AnswerError as exc:
        return _unreadable(exc)
    expected = float(expected)
    if is_close(value, expected, rtol, atol, period):
        return Verdict(True, 1.0, "Correct.", expr.reading, value)
    tol = _percent(rtol) if rtol else f"{atol:g}"
    hint = _near_miss_hint(value, expected, rtol, atol, period)
    return Verdict(False, 0.0, f"Your answer {value:.6g} is not the expected value (tolerance {tol}).{hint}",
                   expr.reading, value)


def grade_integer(expected: int, text: object, *, limits: Limits = DEFAULT_LIMITS) -> Verdict:
    """A whole number (bits, pulses, teeth, turns), compared exactly.

    >>> grade_integer(7, "7").correct
    True
    >>> grade_integer(7, "6.32").message
    'Your answer 6.32 is not a whole number; this part asks for an integer.'
    """
    try:
        expr = parse(_as_text(text), (), limits)
        value = expr.value(limits.max_seconds)
    except AnswerError as exc:
        return _unreadable(exc)
    nearest = round(value)
    if abs(value - nearest) > 1e-9 * max(1.0, abs(value)):
        return Verdict(False, 0.0, f"Your answer {value:.6g} is not a whole number; this part asks for an integer.",
                       expr.reading, value)
    if nearest == int(expected):
        return Verdict(True, 1.0, "Correct.", expr.reading, nearest)
    return Verdict(False, 0.0, f"Your answer {nearest} is not the expected value.", expr.reading, nearest)


KINDS: dict[str, Callable[..., Verdict]] = {
    "number": grade_number,
    "integer": grade_integer,
}


def grade_answer(kind: str, expected, text: object, **options) -> Verdict:
    """Grade ``text`` against ``expected`` with the answer kind named ``kind``.

    >>> grade_answer("integer", 4096, "2^12").correct
    True
    """
    try:
        grade = KINDS[kind]
    except KeyError:
        raise ValueError(f"Expected an answer kind among {sorted(KINDS)}, got {kind!r}") from None
    return grade(expected, text, **options)
