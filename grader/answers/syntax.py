"""How to write an answer of each kind: the help a practice session shows."""

from __future__ import annotations

__all__ = ["syntax_help"]

_COMMON = "Formulas: + - * / ^, sqrt(2), sin(pi/6), atan2(y, x), 2pi, 30 deg, 1.5e-3."

_HELP = {
    "number": ("a number or an exact form", ["0.001534", "2*pi/4096", "sqrt(2)/2", "30 deg"]),
    "integer": ("a whole number", ["7", "2^12", "4096"]),
    "vector": ("a vector in brackets", ["[1, 0, -2]", "[1 0 -2]", "[0.5; 1.2; 0]"]),
    "matrix": ("a matrix row by row", ["[[1, 0], [0, 1]]", "[1 0; 0 1]"]),
    "rotation": ("a 3x3 rotation matrix row by row", ["[0 -1 0; 1 0 0; 0 0 1]"]),
    "expression": ("a formula in the part's variables (c1 = cos(q1), s12 = sin(q1 + q2))",
                   ["-l1 s1 - l2 s12", "cos(q1 + q2)", "l1*l2*sin(q2)"]),
    "symbolic_matrix": ("a matrix of formulas, row by row", ["[-s1 -s12; c1 c12]", "[[-l1 s1, 0], [l1 c1, 1]]"]),
    "set": ("the values in braces, in any order", ["{0, pi}", "{pi/2, -pi/2}", "0, pi"]),
    "vector_set": ("the vectors in braces, in any order", ["{[0.5, 1.2], [1.7, -1.2]}"]),
    "subspace": ("basis vectors in braces ({} for the zero space)", ["{[1, 0, 0], [0, 1, 1]}", "[1, 1, 0]", "{}"]),
    "choice": ("the letter of your choice", ["b", "(b)"]),
    "boolean": ("yes or no", ["yes", "no"]),
}


def syntax_help(kind: str, variables=()) -> str:
    """Two or three lines saying how to write an answer of ``kind``.

    >>> print(syntax_help("vector"))
    Write a vector in brackets, for example: [1, 0, -2]   [1 0 -2]   [0.5; 1.2; 0]
    Formulas: + - * / ^, sqrt(2), sin(pi/6), atan2(y, x), 2pi, 30 deg, 1.5e-3.
    """
    what, examples = _HELP.get(kind, ("your answer", []))
    lines = [f"Write {what}, for example: " + "   ".join(examples)]
    if kind not in ("choice", "boolean"):
        lines.append(_COMMON)
    names = sorted(variables)
    if names:
        lines.append("You may use: " + ", ".join(names) + ".")
    return "\n".join(lines)
