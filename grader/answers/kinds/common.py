"""Helpers shared by the answer kinds."""

from __future__ import annotations

from collections.abc import Iterable

import math
import re
from functools import lru_cache

import numpy as np

from .. import units
from ..errors import AnswerError
from ..expression import Expression, parse
from ..latex import from_latex, looks_like_latex
from ..limits import DEFAULT_LIMITS, Limits
from ..structure import unit_text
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


def read(text: object, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS, *,
         context: str = "scalar", decimal_comma: bool = False) -> Expression:
    return parse(as_text(text), variables, limits, context=context, decimal_comma=decimal_comma)


_LONE_DECIMAL_COMMA = re.compile(r"^\s*[-+]?\d+,\d+\s*$")
_SPAN = re.compile(r"^\s*span\s*(?=[{(\[])", re.IGNORECASE)


def read_collection(text: object, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS, *,
                    decimal_comma: bool = False) -> Expression:
    """Read a list of values: ``{a, b}``, ``[a, b]``, ``span{a, b}`` or just ``a, b``.

    ``0,5`` alone is refused (two values, or 0.5 with a decimal comma?) unless the
    class writes decimal commas.
    """
    raw = as_text(text).strip()
    if looks_like_latex(raw):
        raw = from_latex(raw)
    raw = _SPAN.sub("", raw)
    if _LONE_DECIMAL_COMMA.match(raw):
        if decimal_comma:
            return parse(raw, variables, limits, decimal_comma=True)
        whole, frac = (x.strip() for x in raw.split(","))
        raise AnswerError(f"'{raw}' could be the two values {whole} and {frac}, or the number {whole}.{frac} (a "
                          f"decimal comma): write {{{whole}, {frac}}} or {whole}.{frac}", 1, raw)
    return parse(raw, variables, limits, context="collection", decimal_comma=decimal_comma)


_PLAIN_NUMBER = re.compile(r"[ \t\r\n]*([-+]?)((?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)"
                           r"(?:[ \t\r\n]*(\S+|[A-Za-z][A-Za-z ^/0-9]*))?[ \t\r\n]*")  # ASCII digits, plain spaces
# units as the parser prints them back (N m, rad/s^2, kg m^2): products, then one divisor
_CANONICAL_UNIT = re.compile(r"[A-Za-z]+(?:\^\d)?(?: [A-Za-z]+(?:\^\d)?)*(?:/[A-Za-z]+(?:\^\d)?)?")
_SYMBOL_TEXT = {"\u00b0": "deg"}


def quick_number(text: object, unit: str, max_digits: int = DEFAULT_LIMITS.max_literal_digits
                 ) -> tuple[float, str, str] | None:
    """The fast path of the commonest answers, a plain number with at most one unit
    symbol (``0.001534``, ``-2.5e-3``, ``46 mm``, ``30°``): (value in the part's unit,
    reading, the literal's digits), exactly as the full parser would give them; None
    for anything else (which the parser then reads).

    >>> quick_number("46 mm", "m"), quick_number("2*pi", "")
    ((0.046, '46 mm = 0.046 m', '46'), None)
    """
    if not isinstance(text, str) or len(text) > 60:
        return None
    m = _PLAIN_NUMBER.fullmatch(text)
    if m is None:
        return None
    sign, digits, symbol = m.groups()
    if len(digits) > max_digits:
        return None  # the parser says why
    number = float(digits) * (-1.0 if sign == "-" else 1.0)
    if not math.isfinite(number):
        return None  # the parser says why
    literal = f"-{digits}" if sign == "-" else digits
    if symbol is None:
        return number, literal, literal
    found = units.lookup(_SYMBOL_TEXT.get(symbol, symbol))
    if found is None and _CANONICAL_UNIT.fullmatch(symbol) and "sec" not in symbol.split():
        try:
            found = units.parse_unit(symbol)
        except units.UnitError:
            return None
    if found is None or found.text == "sec":
        return None
    try:
        scale = units.conversion(found.dims, units.parse_unit(unit))
    except units.UnitError:
        return None  # the parser says why
    value = number * found.factor * scale
    reading = f"{literal} {found.text}"
    if not (unit and reading.endswith(" " + unit)):
        if not unit and found.dims == units.BASE_ANGLE:
            unit = "rad"
        reading += f" = {shown(value)}{' ' + unit if unit else ''}"
    return value, reading, literal


_SPACE = "[ \t\r\n]"  # what the parser reads as space (Python's \s also takes \x0b, \x1c, \u2028: refused)
_ENTRY = rf"{_SPACE}*[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?{_SPACE}*"
_ROW = rf"{_ENTRY}(?:,{_ENTRY})*"
_FLAT = re.compile(rf"\[({_ROW}(?:;{_ROW})*)\]")
_DIGIT_COMMA_DIGIT = re.compile(r"[0-9.],[0-9.]")
_NESTED = re.compile(rf"\[{_SPACE}*(\[{_ROW}\](?:{_SPACE}*,{_SPACE}*\[{_ROW}\])*){_SPACE}*\]")
_EDGES = " \t\r\n"


def _literal(entry: str) -> tuple[float, str]:
    text = entry.strip(_EDGES)
    digits = text.lstrip("+-")
    return (-float(digits) if text.startswith("-") else float(digits)), (f"-{digits}" if text[0] == "-" else digits)


@lru_cache(maxsize=256)
def _plain_suffix(unit: str) -> bool:
    """Whether the parser reads ``[a, b] unit`` as exactly ``[a, b]``, printed back with
    ``unit`` as written (the part's own unit, with a conversion factor of exactly 1):
    asked of the parser itself, once per unit."""
    try:
        expr = read(f"[0.1, 30, 7e-3] {unit}", (), DEFAULT_LIMITS, context="array")
        scale = unit_scale(expr, unit)
        value = np.asarray(expr.evaluate(None), dtype=float) * scale
    except (AnswerError, ArithmeticError, ValueError, TypeError):
        return False
    return value.tolist() == [0.1, 30.0, 7e-3] and unit_reading(expr, value, unit, scale) == f"[0.1, 30, 7e-3] {unit}"


def quick_array(text: object, unit: str = "", limits: Limits = DEFAULT_LIMITS) -> tuple[np.ndarray, str] | None:
    """The fast path of the commonest array answers, plain numbers in brackets with
    commas between entries (``[1.185, -0.3232, 1.5]``, ``[1, 0; 0, 1]``,
    ``[[1, 2], [3, 4]]``), bare or followed by the part's own ``unit`` when the parser
    reads that unit with a factor of exactly 1 (``[0.5, -1] m``): (value, reading),
    exactly as the full parser gives them (``tests/answers/test_typed_forms.py``); None
    for anything else, which the parser then reads (spaces between entries, other
    units, formulas, decimal commas, a comma between two digits, characters other than
    ASCII digits and plain spaces).

    >>> quick_array("[1, +2; .5, 3e-2]")
    (array([[1.  , 2.  ],
           [0.5 , 0.03]]), '[[1, 2], [.5, 3e-2]]')
    """
    if not isinstance(text, str) or len(text) > min(2000, limits.max_length) or _DIGIT_COMMA_DIGIT.search(text):
        return None  # 1,500: the parser decides (thousands, or two entries?)
    text = text.strip(_EDGES)
    suffix = ""
    if unit and text.endswith(unit) and text[:-len(unit)].endswith(("] ", "]")):
        if not _plain_suffix(unit):
            return None
        text, suffix = text[:-len(unit)].rstrip(_EDGES), " " + unit
    nested = _NESTED.fullmatch(text)
    if nested:
        rows = [r.strip(_EDGES)[1:-1] for r in re.findall(r"\[[^\[\]]*\]", nested.group(1))]
        matrix = True
    else:
        flat = _FLAT.fullmatch(text)
        if flat is None:
            return None
        rows = flat.group(1).split(";")
        matrix = len(rows) > 1
    cells = [[_literal(e) for e in row.split(",")] for row in rows]
    if (len({len(r) for r in cells}) != 1 or 3 * sum(map(len, cells)) > limits.max_nodes
            or any(len(lit.lstrip("-")) > limits.max_literal_digits for r in cells for _, lit in r)):
        return None  # the parser says why
    values = [[v for v, _ in r] for r in cells]
    if not all(math.isfinite(v) for r in values for v in r):
        return None
    texts = ["[" + ", ".join(lit for _, lit in r) + "]" for r in cells]
    if matrix:
        return np.array(values, dtype=float), "[" + ", ".join(texts) + "]" + suffix
    return np.array(values[0], dtype=float), texts[0] + suffix


def unit_scale(expr: Expression, unit: str) -> float:
    """The factor that takes ``expr``'s value to the part's ``unit``: 1 for a bare
    answer (it is in that unit), a conversion when the answer names units of the same
    dimension, and :class:`AnswerError` (the reason, for the student) otherwise.

    >>> unit_scale(read("46 mm"), "m"), unit_scale(read("0.046"), "m")
    (1.0, 1.0)
    >>> unit_scale(read("280 ms"), "mm")
    Traceback (most recent call last):
    ...
    grader.answers.errors.AnswerError: Your answer is a time (in ms), but this part asks for a length in mm
    """
    dims = expr.dims
    if dims is None:
        return 1.0
    part = units.parse_unit(unit)
    try:
        return units.conversion(dims, part)
    except units.UnitError as exc:
        hint = ""
        if units.combine(dims, units.BASE_ANGLE) == part.dims and not part.is_label:
            hint = " (Hz and 1/s count cycles, not angles: write rev/s, rpm or rad/s)"
        raise AnswerError(f"Your answer is {units.describe_dims(dims)} (in {unit_text(expr.node)}), "
                          f"but {exc}{hint}") from None


def shown(value) -> str:
    """A value for a reading: ``0.046``, ``[0.1, 0.2]``."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(shown(v) for v in value) + "]"
    return f"{float(value):.6g}"


def unit_reading(expr: Expression, value, unit: str, scale: float) -> str:
    """How the answer was read, with the conversion when it named another unit:
    ``46 mm = 0.046 m``."""
    if expr.dims is None or (unit and expr.reading.endswith(" " + unit)):  # already in the part's unit
        return expr.reading
    if not unit and expr.dims == units.BASE_ANGLE:
        unit = "rad"
    return f"{expr.reading} = {shown(value)}{' ' + unit if unit else ''}"


def percent(rtol: float) -> str:
    return f"{rtol * 100:.3g}%"


def tolerance_text(rtol: float, atol: float) -> str:
    return percent(rtol) if rtol else f"{atol:g}"


def listing(items: list[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]
