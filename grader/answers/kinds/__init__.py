"""Answer kinds: how a student's text is compared with the expected answer.

One function per kind, ``grade_<kind>(expected, text, **options) -> Verdict``, and
:func:`grade_answer` to call one by name. The kinds know nothing of robotics.
Messages are for the student and never reveal the expected answer.
"""

from __future__ import annotations

from collections.abc import Callable

from ..verdict import Verdict
from .arrays import grade_matrix, grade_rotation, grade_vector
from .choices import grade_boolean, grade_choice
from .common import DEFAULT_RTOL
from .expressions import grade_expression, grade_symbolic_matrix
from .numbers import grade_integer, grade_number, is_close
from .sets import grade_set, grade_subspace, grade_vector_set

__all__ = ["DEFAULT_RTOL", "KINDS", "grade_answer", "is_close"]

KINDS: dict[str, Callable[..., Verdict]] = {
    "number": grade_number,
    "integer": grade_integer,
    "vector": grade_vector,
    "matrix": grade_matrix,
    "rotation": grade_rotation,
    "expression": grade_expression,
    "symbolic_matrix": grade_symbolic_matrix,
    "set": grade_set,
    "vector_set": grade_vector_set,
    "subspace": grade_subspace,
    "choice": grade_choice,
    "boolean": grade_boolean,
}


def grade_answer(kind: str, expected, text: object, **options) -> Verdict:
    """Grade ``text`` against ``expected`` with the answer kind named ``kind``.

    >>> grade_answer("integer", 4096, "2^12").correct
    True
    >>> grade_answer("vector", [1, 2, 3], "[1; 2; 3]").correct
    True
    """
    try:
        grade = KINDS[kind]
    except KeyError:
        raise ValueError(f"Expected an answer kind among {sorted(KINDS)}, got {kind!r}") from None
    return grade(expected, text, **options)
