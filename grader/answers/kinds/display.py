"""Helpers of the kinds' display of expected answers: entries in plain text (as a
student types them) and in LaTeX, numbers through :mod:`grader.formatting`."""

from __future__ import annotations

from typing import Any

from grader.formatting import latex_expr, latex_number, plain_number, unit_tex

__all__ = ["as_list", "plain_entry", "plain_rows", "plain_vector", "tex_entry", "tex_math"]


def as_list(value: Any) -> list:
    return value.tolist() if hasattr(value, "tolist") else list(value)


def plain_entry(x: Any) -> str:
    """A number to 4 significant figures, or a formula in typed syntax (``^`` for powers).

    >>> plain_entry(0.70710678), plain_entry("l1**2")
    ('0.7071', 'l1^2')
    """
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return plain_number(x, 4)
    try:
        return plain_number(float(x), 4)
    except (TypeError, ValueError):
        return str(x).replace("**", "^")


def plain_vector(value: Any) -> str:
    """``[1, -0.5]``"""
    return "[" + ", ".join(plain_entry(v) for v in as_list(value)) + "]"


def plain_rows(value: Any) -> list[list]:
    """The rows of a matrix (a flat list is a column)."""
    return [r if isinstance(r, (list, tuple)) else [r] for r in as_list(value)]


def tex_entry(value: Any) -> str:
    """A number (4 significant figures) or a sympy expression in LaTeX."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return latex_number(value, 4)
    if hasattr(value, "shape") and getattr(value, "shape", ()) == ():
        return latex_number(float(value), 4)
    return latex_expr(value)


def tex_math(body: str, unit: str) -> str:
    """LaTeX math for Markdown, the unit after the value: ``$0.5\\ \\mathrm{m}$``."""
    return f"${body}{unit_tex(unit)}$"
