"""A practice history read as results: each part's final verdict in each question
asked (an unreadable answer was asked again, so it is not a result), each question's
outcome, and accuracy (the mean score of decided parts, the one definition
``rob1 progress`` and the review share). Days are the student's local calendar days
(:func:`local_day`). Pure functions over :class:`grader.practice.history.Record`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from datetime import date, datetime, tzinfo

from .history import Record

__all__ = ["QuestionResult", "local_day", "mean_score", "part_results", "question_results",
           "topic_accuracy"]

DECISIVE = ("correct", "partial", "wrong", "skipped", "revealed")


@dataclass(frozen=True)
class QuestionResult:
    at: datetime
    """when its last part was decided"""
    session: str
    template: str
    topic: str
    seed: int | None
    parts: tuple[Record, ...]
    size: int | None = None
    """how many parts the question has (None: unknown, in an old history)"""

    @property
    def complete(self) -> bool:
        """Every part of the question decided (a question left with quit or Ctrl-C is not);
        with the size unknown, the parts recorded are taken as all."""
        return self.size is None or len({p.part for p in self.parts}) >= self.size

    @property
    def right(self) -> bool:
        """Every part decided and right (a skip, a shown solution or a part never reached
        is not)."""
        return self.complete and all(p.verdict == "correct" for p in self.parts)


def local_day(when: datetime, tz: tzinfo | None = None) -> date:
    """The calendar day of ``when`` in ``tz`` (default: the computer's local time zone).

    >>> from datetime import UTC, timedelta, timezone
    >>> local_day(datetime(2026, 1, 5, 23, 30, tzinfo=UTC), timezone(timedelta(hours=1))).isoformat()
    '2026-01-06'
    """
    return when.astimezone(tz).date()


def mean_score(parts: Iterable[Record]) -> float | None:
    """The accuracy of decided parts: their mean score (None for none).

    >>> mean_score([]) is None
    True
    """
    scores = [p.score for p in parts]
    return sum(scores) / len(scores) if scores else None


def topic_accuracy(parts: Iterable[Record]) -> dict[str, float]:
    """:func:`mean_score` of the decided parts, by topic.

    >>> from datetime import UTC
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> topic_accuracy([Record(t, "s", "enc", "encoders", 1, "a", "1", "correct", 1.0, 2.0),
    ...                 Record(t, "s", "enc", "encoders", 1, "b", "0.3", "partial", 0.5, 2.0)])
    {'encoders': 0.75}
    """
    by: dict[str, list[Record]] = {}
    for p in parts:
        by.setdefault(p.topic, []).append(p)
    return {topic: mean_score(ps) for topic, ps in sorted(by.items())}


def part_results(records: Iterable) -> list[Record]:
    """The decided parts, oldest first: the last decisive attempt (the record itself) of
    each part of each question (a part answered twice in one question keeps the last).

    >>> from datetime import UTC
    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "((", "unreadable", 0, 2),
    ...       Record(t, "s", "enc", "encoders", 1, "a", "0.5", "wrong", 0, 2)]
    >>> [(p.part, p.verdict) for p in part_results(rs)]
    [('a', 'wrong')]
    """
    last: dict[tuple, Record] = {}
    for r in records:
        if r.verdict in DECISIVE:
            key = (r.session, r.template, r.seed, r.part)
            last.pop(key, None)
            last[key] = r
    return sorted(last.values(), key=lambda p: p.at)


def question_results(records: Iterable, sizes: Mapping[str, int] | None = None) -> list[QuestionResult]:
    """The questions asked (one per session, template and seed), oldest first, each with
    its number of parts as recorded, else as ``sizes`` (template -> parts) says.

    >>> from datetime import UTC
    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "1", "correct", 1, 2),
    ...       Record(t, "s", "enc", "encoders", 1, "b", "skip", "skipped", 0, 2)]
    >>> [(q.template, len(q.parts), q.right) for q in question_results(rs)]
    [('enc', 2, False)]
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "1", "correct", 1, 2, "", 2)]   # then quit
    >>> [(len(q.parts), q.size, q.right) for q in question_results(rs)]
    [(1, 2, False)]
    """
    records = list(records)
    recorded: dict[tuple, int] = {}
    for r in records:
        if getattr(r, "parts", None):
            recorded[(r.session, r.template, r.seed)] = r.parts
    groups: dict[tuple, list[Record]] = {}
    for p in part_results(records):
        groups.setdefault((p.session, p.template, p.seed), []).append(p)
    out = [QuestionResult(max(p.at for p in ps), s, t, ps[0].topic, seed, tuple(ps),
                          recorded.get((s, t, seed), (sizes or {}).get(t)))
           for (s, t, seed), ps in groups.items()]
    return sorted(out, key=lambda q: q.at)
