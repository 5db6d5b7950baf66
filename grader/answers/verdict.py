"""What grading one answer returns."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True, slots=True)
class Verdict:
    """The outcome of comparing a student's answer with the expected one.

    ``readable`` is False when the text could not be read at all (a parse error):
    a practice session then asks again instead of counting the attempt.
    """

    correct: bool
    score: float
    message: str
    reading: str | None = None
    """the answer as understood (canonical form), or None if it could not be read"""
    value: Any = None
    """the numeric value the answer was read as, when it has one"""
    readable: bool = True

    def to_dict(self) -> dict[str, Any]:
        value = self.value
        if hasattr(value, "tolist"):
            value = value.tolist()
        return {
            "correct": self.correct, "score": self.score, "message": self.message,
            "reading": self.reading, "value": value, "readable": self.readable,
        }
