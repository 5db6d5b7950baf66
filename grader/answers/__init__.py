"""The answer engine: a safe parser for what students type, and answer kinds that
decide whether it means the expected answer. It knows nothing of robotics.

Nothing here evaluates text as code: answers are tokenized against a whitelist,
parsed into a small tree (:mod:`.nodes`) and evaluated numerically (:mod:`.evaluate`).

>>> from grader.answers import grade_answer, parse
>>> parse("sqrt(2)/2").value()
0.7071067811865476
>>> grade_answer("number", 0.5236, "30 deg").correct
True
>>> expected_plain("vector", [0.5, -1.0], "m")
'[0.5, -1] m'
"""

from .errors import AnswerError
from .expression import Expression, parse
from .kinds import (DEFAULT_RTOL, KINDS, Kind, Option, expected_markdown, expected_plain, get_kind, grade_answer,
                    is_close)
from .limits import DEFAULT_LIMITS, Limits
from .verdict import Verdict

__all__ = [
    "AnswerError",
    "DEFAULT_LIMITS",
    "DEFAULT_RTOL",
    "Expression",
    "KINDS",
    "Kind",
    "Limits",
    "Option",
    "Verdict",
    "expected_markdown",
    "expected_plain",
    "get_kind",
    "grade_answer",
    "is_close",
    "parse",
]
