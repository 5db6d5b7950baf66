"""A practice history read as results: each part's final verdict in each question
asked (an unreadable answer was asked again, so it is not a result), and each
question's outcome. Pure functions over :class:`grader.practice.history.Record`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime

__all__ = ["PartResult", "QuestionResult", "part_results", "question_results"]

DECISIVE = ("correct", "partial", "wrong", "skipped", "revealed")


@dataclass(frozen=True)
class PartResult:
    at: datetime
    session: str
    template: str
    topic: str
    seed: int | None
    part: str
    verdict: str
    score: float
    """the fraction of the part's points earned, 0 to 1"""


@dataclass(frozen=True)
class QuestionResult:
    at: datetime
    """when its last part was decided"""
    session: str
    template: str
    topic: str
    seed: int | None
    parts: tuple[PartResult, ...]

    @property
    def right(self) -> bool:
        """Every part answered and right (a skip or a shown solution is not)."""
        return all(p.verdict == "correct" for p in self.parts)


def part_results(records: Iterable) -> list[PartResult]:
    """The decided parts, oldest first: the last decisive attempt of each part of each
    question (a part answered twice in one question keeps the last).

    >>> from datetime import UTC
    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "((", "unreadable", 0, 2),
    ...       Record(t, "s", "enc", "encoders", 1, "a", "0.5", "wrong", 0, 2)]
    >>> [(p.part, p.verdict) for p in part_results(rs)]
    [('a', 'wrong')]
    """
    last: dict[tuple, PartResult] = {}
    for r in records:
        if r.verdict in DECISIVE:
            key = (r.session, r.template, r.seed, r.part)
            last.pop(key, None)
            last[key] = PartResult(r.at, r.session, r.template, r.topic, r.seed, r.part, r.verdict, float(r.score))
    return sorted(last.values(), key=lambda p: p.at)


def question_results(records: Iterable) -> list[QuestionResult]:
    """The questions asked (one per session, template and seed), oldest first.

    >>> from datetime import UTC
    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "1", "correct", 1, 2),
    ...       Record(t, "s", "enc", "encoders", 1, "b", "skip", "skipped", 0, 2)]
    >>> [(q.template, len(q.parts), q.right) for q in question_results(rs)]
    [('enc', 2, False)]
    """
    groups: dict[tuple, list[PartResult]] = {}
    for p in part_results(records):
        groups.setdefault((p.session, p.template, p.seed), []).append(p)
    out = [QuestionResult(max(p.at for p in ps), s, t, ps[0].topic, seed, tuple(ps))
           for (s, t, seed), ps in groups.items()]
    return sorted(out, key=lambda q: q.at)
