"""Answer kinds: how a student's text is compared with the expected answer, and how
the expected answer prints.

Each kind is one :class:`Kind` record, defined beside its grade function
(``grade_<kind>(expected, text, **options) -> Verdict``): its options (checked when a
template is loaded), the help a student gets, and its display in plain text and in
Markdown with LaTeX math. :data:`KINDS` holds them by name; :func:`grade_answer`,
:func:`expected_plain` and :func:`expected_markdown` call one by name. The kinds know
nothing of robotics. Messages are for the student and never reveal the expected answer.
"""

from __future__ import annotations

from typing import Any

from ..verdict import Verdict
from .arrays import MATRIX, ROTATION, VECTOR
from .base import Kind, Option
from .choices import BOOLEAN, CHOICE
from .common import DEFAULT_RTOL
from .expressions import EXPRESSION, SYMBOLIC_MATRIX
from .numbers import INTEGER, NUMBER, is_close
from .sets import SET, SUBSPACE, VECTOR_SET

__all__ = ["DEFAULT_RTOL", "KINDS", "Kind", "Option", "expected_markdown", "expected_plain", "get_kind",
           "grade_answer", "is_close"]

KINDS: dict[str, Kind] = {k.name: k for k in (
    NUMBER, INTEGER, VECTOR, MATRIX, ROTATION, EXPRESSION, SYMBOLIC_MATRIX, SET, VECTOR_SET, SUBSPACE, CHOICE,
    BOOLEAN)}
"""Every answer kind, by name."""


def get_kind(name: str) -> Kind:
    """The answer kind named ``name``, or a ValueError naming the kinds there are.

    >>> get_kind("vector").option_names
    ('rtol', 'atol', 'period', 'up_to_scale')
    """
    try:
        return KINDS[name]
    except (KeyError, TypeError):
        raise ValueError(f"Expected an answer kind among {sorted(KINDS)}, got {name!r}") from None


def grade_answer(kind: str, expected, text: object, **options) -> Verdict:
    """Grade ``text`` against ``expected`` with the answer kind named ``kind``.

    >>> grade_answer("integer", 4096, "2^12").correct
    True
    >>> grade_answer("vector", [1, 2, 3], "[1; 2; 3]").correct
    True
    """
    return get_kind(kind).grade(expected, text, **options)


def expected_plain(kind: str, value: Any, unit: str = "", options: dict | None = None) -> str:
    """The expected answer as plain text, for terminals, feedback and CSV files, in the
    syntax a student would type.

    >>> expected_plain("number", 0.0015339807878856412, "rad")
    '0.001534 rad'
    >>> expected_plain("matrix", [[1.0, 0.5], [0.0, 2.0]])
    '[1 0.5; 0 2]'
    """
    return get_kind(kind).show_plain(value, unit, options)


def expected_markdown(kind: str, value: Any, unit: str = "", options: dict | None = None) -> str:
    """The expected answer as Markdown with LaTeX math, for answer keys.

    >>> expected_markdown("number", 0.0015339807878856412, "rad")
    '$1.534 \\\\times 10^{-3}\\\\ \\\\mathrm{rad}$'
    >>> expected_markdown("vector", [1.0, -0.5])
    '$\\\\begin{bmatrix} 1 \\\\\\\\ -0.5 \\\\end{bmatrix}$'
    """
    return get_kind(kind).show_markdown(value, unit, options)
