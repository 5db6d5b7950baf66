"""The options a template may set on a part, each with the check of its value.

A check takes what the template's YAML gives and returns the value the answer kind
takes, or raises ValueError saying what was expected (the bank's schema adds the file,
line and field). Numbers may be written in answer syntax (``2*pi``, ``pi/2``).
"""

from __future__ import annotations

import re
from typing import Any

from ..errors import AnswerError
from ..expression import parse
from .base import Option

__all__ = ["ATOL", "CHOICES", "ORTHONORMAL_TOL", "PERIOD", "RTOL", "SIGFIGS", "UP_TO_FACTOR", "UP_TO_SCALE",
           "UP_TO_SIGN", "VARIABLES", "constant"]

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,31}$")


def constant(value: Any) -> float:
    """A number, or a constant written in answer syntax.

    >>> constant(0.5), constant("pi/2")
    (0.5, 1.5707963267948966)
    """
    if isinstance(value, bool):
        raise ValueError(f"expected a number, got {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return parse(value).value()
        except AnswerError as exc:
            raise ValueError(f"expected a number or a constant like 2*pi, got {value!r} ({exc})") from None
    raise ValueError(f"expected a number, got {type(value).__name__} {value!r}")


def tolerance(value: Any) -> float:
    x = constant(value)
    if x < 0:
        raise ValueError(f"expected a tolerance >= 0, got {value!r}")
    return x


def period(value: Any) -> float:
    x = constant(value)
    if x <= 0:
        raise ValueError(f"expected a positive period such as 2*pi, got {value!r}")
    return x


def flag(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {value!r}")
    return value


def sigfigs(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 10:
        raise ValueError(f"expected a whole number of significant figures (1 to 10), got {value!r}")
    return value


def variables(value: Any) -> dict[str, tuple[float, float]]:
    """Variables and their domains; a plain list of names gets the domain [-3, 3].

    >>> variables({"q1": ["-pi", "pi"]})["q1"][1]
    3.141592653589793
    >>> variables(["l1"])
    {'l1': (-3.0, 3.0)}
    """
    if isinstance(value, list):
        value = {name: None for name in value}
    if not isinstance(value, dict) or not value:
        raise ValueError("expected the variables and their domains, like {q1: [-pi, pi], q2: [-pi, pi]}")
    out = {}
    for name, dom in value.items():
        if not _NAME.match(str(name)):
            raise ValueError(f"variable names are letters, digits and _, got {name!r}")
        if dom is None:
            out[str(name)] = (-3.0, 3.0)
            continue
        if not (isinstance(dom, list) and len(dom) == 2):
            raise ValueError(f"the domain of {name} must be [low, high], got {dom!r}")
        lo, hi = constant(dom[0]), constant(dom[1])
        if not lo < hi:
            raise ValueError(f"the domain of {name} must have low < high, got {dom!r}")
        out[str(name)] = (lo, hi)
    return out


def choices(value: Any) -> tuple[str, ...]:
    if not (isinstance(value, list) and len(value) >= 2 and all(isinstance(c, str) and c.strip() for c in value)):
        raise ValueError("expected a list of at least two choices (text)")
    return tuple(value)


RTOL = Option("rtol", tolerance, "a relative tolerance >= 0")
ATOL = Option("atol", tolerance, "an absolute tolerance >= 0, in the part's unit")
PERIOD = Option("period", period, "a positive period such as 2*pi: values are compared modulo it")
SIGFIGS = Option("sigfigs", sigfigs, "1 to 10: the answer must agree to this many significant figures")
UP_TO_SCALE = Option("up_to_scale", flag, "true: any nonzero multiple of the vector is right")
ORTHONORMAL_TOL = Option("orthonormal_tol", tolerance, "how far from orthonormal (det +1) the matrix may be")
VARIABLES = Option("variables", variables, "the variables and their domains, {q1: [-pi, pi], l1: [0.1, 2]}",
                   required=True)
UP_TO_SIGN = Option("up_to_sign", flag, "true: the negated expression is right too")
UP_TO_FACTOR = Option("up_to_factor", flag, "true: any constant nonzero multiple is right")
CHOICES = Option("choices", choices, "the list of choices (at least two), lettered a, b, c... on the sheet",
                 required=True)
