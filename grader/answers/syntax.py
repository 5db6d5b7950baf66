"""How to write answers: the help a practice session shows for a part (from its
kind's record in :data:`~grader.answers.KINDS`), and the conventions sheets and
submission files state."""

from __future__ import annotations

from .kinds import KINDS

__all__ = ["conventions", "syntax_help", "unit_help"]

_COMMON = "Formulas: + - * / ^, sqrt(2), sin(pi/6), atan2(y, x), 2pi, 1.5e-3 (or 1.5×10⁻³), 0,5 (decimal comma)."

_UNIT_EXAMPLES = {
    "rad": "0.5236 rad or 30 deg", "deg": "30 deg, 30° or 0.5236 rad", "m": "0.046 m or 46 mm",
    "mm": "46 mm or 0.046 m", "s": "0.28 s or 280 ms", "rad/s": "3.2 rad/s, 183 deg/s or 30.6 rpm",
    "rpm": "2700 rpm or 282.7 rad/s", "N m": "0.2 N m, 0.2 N·m or 0.2 Nm", "rad/s^2": "240 rad/s^2",
    "deg/s": "90 deg/s or 1.571 rad/s", "deg/s^2": "90 deg/s^2 or 1.571 rad/s^2", "1/s": "5 1/s or 5 s^-1",
}


def unit_help(unit: str) -> str:
    """The line about units for a part in ``unit``.

    >>> unit_help("mm")
    'A plain number is in mm; you may also write a unit of the same kind: 46 mm or 0.046 m.'
    """
    if not unit:
        return "A plain number, in the units the question gives (angles in rad, or write 30 deg)."
    example = _UNIT_EXAMPLES.get(unit, f"1.5 {unit}")
    return f"A plain number is in {unit}; you may also write a unit of the same kind: {example}."


def syntax_help(kind: str, variables=(), unit: str = "") -> str:
    """Two to four lines saying how to write an answer of ``kind`` (in ``unit``).

    >>> print(syntax_help("vector", unit="m"))
    Write a vector in brackets, for example: [1, 0, -2]   [1 0 -2]   [0.5; 1.2; 0]   (1, 0, -2)
    A plain number is in m; you may also write a unit of the same kind: 0.046 m or 46 mm.
    Formulas: + - * / ^, sqrt(2), sin(pi/6), atan2(y, x), 2pi, 1.5e-3 (or 1.5×10⁻³), 0,5 (decimal comma).
    """
    k = KINDS.get(kind)
    what, examples = (k.help, k.examples) if k else ("your answer", ())
    lines = [f"Write {what}, for example: " + "   ".join(examples)]
    if k is not None and k.units:
        lines.append(unit_help(unit))
    if k is None or k.formulas:
        lines.append(_COMMON)
    names = sorted(variables)
    if names:
        lines.append("You may use: " + ", ".join(names) + ".")
    return "\n".join(lines)


def conventions(decimal_comma: bool = False) -> str:
    """What a sheet and a submission file tell students about writing answers (one
    sentence each; every form named here is read as said, and tested).

    >>> print(conventions())
    A plain number is in the unit shown in brackets; you may write another unit of the same kind (46 mm, 30°, 2700 rpm, 0.2 N m). Formulas are fine (2*pi/4096, sqrt(2)/2, 1.5e-3); a decimal comma works in a single number (0,5) but inside brackets commas separate entries ([0.5, 1.2]).
    """
    units = ("A plain number is in the unit shown in brackets; you may write another unit of the same kind "
             "(46 mm, 30°, 2700 rpm, 0.2 N m).")
    if decimal_comma:
        commas = ("Formulas are fine (2*pi/4096, sqrt(2)/2, 1,5e-3); this class writes decimal commas (0,5), so "
                  "separate entries with ';', spaces or a comma and a space ([0,5; 1,2] or [0,5 1,2]).")
    else:
        commas = ("Formulas are fine (2*pi/4096, sqrt(2)/2, 1.5e-3); a decimal comma works in a single number "
                  "(0,5) but inside brackets commas separate entries ([0.5, 1.2]).")
    return f"{units} {commas}"
