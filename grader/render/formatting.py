"""How expected answers and points print on sheets and keys."""

from __future__ import annotations

from typing import Any

from grader.exercises.format import latex_number, plain_number

_UNITS_TEX = {"deg": r"{}^\circ", "rad/s^2": r"\mathrm{rad/s^2}", "kg m^2": r"\mathrm{kg\,m^2}", "N m": r"\mathrm{N\,m}"}


def unit_tex(unit: str) -> str:
    """LaTeX for a unit written plainly in a template.

    >>> unit_tex("deg"), unit_tex("mm")
    ('{}^\\\\circ', '\\\\ \\\\mathrm{mm}')
    """
    if not unit:
        return ""
    if unit in _UNITS_TEX and unit == "deg":
        return _UNITS_TEX[unit]
    return r"\ " + _UNITS_TEX.get(unit, rf"\mathrm{{{unit}}}")


def expected_markdown(kind: str, value: Any, unit: str = "") -> str:
    """The expected answer as Markdown with LaTeX math.

    >>> expected_markdown("number", 0.0015339807878856412, "rad")
    '$1.534 \\\\times 10^{-3}\\\\ \\\\mathrm{rad}$'
    """
    if kind == "integer":
        return f"${int(value)}{unit_tex(unit)}$"
    return f"${latex_number(float(value), 4)}{unit_tex(unit)}$"


def expected_plain(kind: str, value: Any, unit: str = "") -> str:
    """The expected answer as plain text, for terminals and CSV files.

    >>> expected_plain("number", 0.0015339807878856412, "rad")
    '0.001534 rad'
    """
    text = str(int(value)) if kind == "integer" else plain_number(float(value), 4)
    return f"{text} {unit}".strip()


def points(x: float) -> str:
    """Points without a spurious decimal part: 2.0 -> '2', 1.5 -> '1.5'.

    >>> points(2.0), points(1.25)
    ('2', '1.25')
    """
    return plain_number(round(float(x), 2), 6)
