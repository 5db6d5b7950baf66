"""Helpers shared by the answer kinds."""

from __future__ import annotations

from collections.abc import Iterable

from ..errors import AnswerError
from ..expression import Expression, parse
from ..limits import DEFAULT_LIMITS, Limits
from ..verdict import Verdict

DEFAULT_RTOL = 5e-3
"""Default relative tolerance of numeric kinds: an answer right to three significant figures passes."""


def as_text(text: object) -> str:
    """The student's answer as text (numbers from JSON or YAML kept as written)."""
    if isinstance(text, bool) or text is None:
        raise AnswerError("Your answer is empty" if text is None else "Your answer should not be true/false here")
    if isinstance(text, (int, float)):
        return repr(text)
    if not isinstance(text, str):
        raise AnswerError(f"Your answer must be text, got {type(text).__name__}")
    return text


def unreadable(exc: AnswerError) -> Verdict:
    """The verdict for an answer that could not be read: 0 points, asked again in practice."""
    return Verdict(False, 0.0, str(exc), None, None, readable=False)


def read(text: object, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS) -> Expression:
    return parse(as_text(text), variables, limits)


def read_collection(text: object, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS) -> Expression:
    """Read a list of values: ``{a, b}``, ``[a, b]`` or just ``a, b``."""
    raw = as_text(text).strip()
    if raw[:1] in "[{" or "," not in raw:
        return parse(raw, variables, limits)
    try:
        return parse("{" + raw + "}", variables, limits)
    except AnswerError as exc:  # point at the student's own column, not the added brace
        column = None if exc.column is None else max(1, exc.column - 1)
        raise AnswerError(exc.message, column, raw) from None


def percent(rtol: float) -> str:
    return f"{rtol * 100:.3g}%"


def tolerance_text(rtol: float, atol: float) -> str:
    return percent(rtol) if rtol else f"{atol:g}"


def listing(items: list[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]
