"""How expected answers and points print: LaTeX for sheets and keys, plain text (in the
syntax a student types) for terminals, feedback files and CSV."""

from __future__ import annotations

from typing import Any

from .format import latex_expr, latex_matrix, latex_number, latex_vector, plain_number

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


def _tex(value: Any) -> str:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return latex_number(value, 4)
    if hasattr(value, "shape") and getattr(value, "shape", ()) == ():
        return latex_number(float(value), 4)
    return latex_expr(value)


def expected_markdown(kind: str, value: Any, unit: str = "", options: dict | None = None) -> str:
    """The expected answer as Markdown with LaTeX math, for answer keys.

    >>> expected_markdown("number", 0.0015339807878856412, "rad")
    '$1.534 \\\\times 10^{-3}\\\\ \\\\mathrm{rad}$'
    >>> expected_markdown("vector", [1.0, -0.5])
    '$\\\\begin{bmatrix} 1 \\\\\\\\ -0.5 \\\\end{bmatrix}$'
    """
    u = unit_tex(unit)
    if kind == "integer":
        return f"${int(value)}{u}$"
    if kind == "number":
        return f"${latex_number(float(value), 4)}{u}$"
    if kind == "vector":
        return f"${latex_vector(value)}{u}$"
    if kind in ("matrix", "rotation", "symbolic_matrix"):
        return f"${latex_matrix(value)}{u}$"
    if kind == "expression":
        return f"${_tex(value)}{u}$"
    if kind == "set":
        return r"$\left\{" + ", ".join(_tex(v) for v in value) + r"\right\}" + f"{u}$"
    if kind == "vector_set":
        return r"$\left\{" + ",\\ ".join(latex_vector(v) for v in value) + r"\right\}" + f"{u}$"
    if kind == "subspace":
        if len(value) == 0:
            return r"$\{0\}$"
        return r"$\mathrm{span}\left\{" + ", ".join(latex_vector(v) for v in value) + r"\right\}$"
    if kind == "boolean":
        return "yes" if value else "no"
    if kind == "choice":
        choices = (options or {}).get("choices", ())
        index = "abcdefghijklmnopqrstuvwxyz".index(value) if isinstance(value, str) and len(value) == 1 else value
        label = choices[index] if isinstance(index, int) and index < len(choices) else ""
        letter = "abcdefghijklmnopqrstuvwxyz"[index] if isinstance(index, int) else str(value)
        return f"{letter}) {label}".strip()
    return str(value)


def expected_plain(kind: str, value: Any, unit: str = "", options: dict | None = None) -> str:
    """The expected answer as plain text, for terminals, feedback and CSV files, in the
    syntax a student would type.

    >>> expected_plain("number", 0.0015339807878856412, "rad")
    '0.001534 rad'
    >>> expected_plain("matrix", [[1.0, 0.5], [0.0, 2.0]])
    '[1 0.5; 0 2]'
    """
    if kind == "integer":
        text = str(int(value))
    elif kind == "number":
        text = plain_number(float(value), 4)
    elif kind == "vector":
        text = "[" + ", ".join(_plain(v) for v in _list(value)) + "]"
    elif kind in ("matrix", "rotation"):
        rows = _list(value)
        rows = [r if isinstance(r, (list, tuple)) else [r] for r in rows]
        text = "[" + "; ".join(" ".join(_plain(x) for x in r) for r in rows) + "]"
    elif kind == "symbolic_matrix":  # commas: inside brackets a space would separate entries
        rows = _list(value)
        rows = [r if isinstance(r, (list, tuple)) else [r] for r in rows]
        text = "[" + ", ".join("[" + ", ".join(_plain(x) for x in r) + "]" for r in rows) + "]"
    elif kind in ("set", "vector_set", "subspace"):
        items = [expected_plain("vector", v) if kind != "set" else _plain(v) for v in _list(value)]
        text = "{" + ", ".join(items) + "}"
    elif kind == "boolean":
        text = "yes" if value else "no"
    elif kind == "choice":
        text = expected_markdown(kind, value, "", options)
    else:
        text = _plain(value)
    return f"{text} {unit}".strip()


def _list(value: Any) -> list:
    return value.tolist() if hasattr(value, "tolist") else list(value)


def _plain(x: Any) -> str:
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return plain_number(x, 4)
    try:
        return plain_number(float(x), 4)
    except (TypeError, ValueError):
        return str(x).replace("**", "^")


def points(x: float) -> str:
    """Points without a spurious decimal part: 2.0 -> '2', 1.5 -> '1.5'.

    >>> points(2.0), points(1.25)
    ('2', '1.25')
    """
    return plain_number(round(float(x), 2), 6)
