"""Progress over a practice history: accuracy by topic (overall, in the last 7 days,
and by ISO week), the streak of days practised, and the recent attempts.

Accuracy is the mean score of the decided parts (a skipped or revealed part counts 0,
an unreadable answer that was asked again does not count). Days are the student's
local calendar days. The streak is the number of consecutive days practised up to
today, or up to yesterday when today has no practice yet (it is still alive).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, date, datetime, timedelta, tzinfo

from .results import local_day, mean_score, part_results

__all__ = ["Progress", "TopicProgress", "progress", "streaks"]


@dataclass(frozen=True)
class TopicProgress:
    topic: str
    parts: int
    correct: int
    accuracy: float
    last_week: float | None
    weeks: dict[str, float]
    """ISO week (``2026-W51``) -> accuracy"""

    def to_dict(self) -> dict:
        return {"topic": self.topic, "parts": self.parts, "correct": self.correct, "accuracy": round(self.accuracy, 4),
                "last_7_days": None if self.last_week is None else round(self.last_week, 4),
                "weeks": {k: round(v, 4) for k, v in self.weeks.items()}}


@dataclass(frozen=True)
class Progress:
    topics: tuple[TopicProgress, ...]
    streak: int
    longest_streak: int
    days: int
    sessions: int
    last_day: date | None
    recent: tuple
    """the last attempts (:class:`grader.practice.history.Record`), newest first"""

    def to_dict(self) -> dict:
        """``rob1 progress --json``."""
        return {"topics": [t.to_dict() for t in self.topics], "streak": self.streak,
                "longest_streak": self.longest_streak, "days_practised": self.days, "sessions": self.sessions,
                "last_day": self.last_day.isoformat() if self.last_day else None,
                "recent": [r.to_dict() for r in self.recent]}


def _week(day: date) -> str:
    year, week, _ = day.isocalendar()
    return f"{year}-W{week:02d}"


def streaks(days: set[date], today: date) -> tuple[int, int]:
    """(current streak, longest streak) of consecutive days in ``days``.

    >>> d = date(2026, 3, 10)
    >>> streaks({d, d - timedelta(1), d - timedelta(2), d - timedelta(5)}, d)
    (3, 3)
    >>> streaks({d - timedelta(1)}, d), streaks({d - timedelta(2)}, d), streaks(set(), d)
    ((1, 1), (0, 1), (0, 0))
    """
    longest = run = 0
    previous = None
    for day in sorted(days):
        run = run + 1 if previous is not None and day - previous == timedelta(days=1) else 1
        longest = max(longest, run)
        previous = day
    current = 0
    day = today if today in days else today - timedelta(days=1)
    while day in days:
        current += 1
        day -= timedelta(days=1)
    return current, longest


def progress(records: Sequence, *, now: datetime | None = None, recent: int = 10,
             topic: str | None = None, tz: tzinfo | None = None) -> Progress:
    """The figures of ``rob1 progress`` (``topic``: only that topic; ``tz``: the time zone
    of the days, default the computer's).

    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, 12, tzinfo=UTC)
    >>> rs = [Record(t, "s", "enc", "encoders", 1, "a", "1", "correct", 1, 2),
    ...       Record(t, "s", "enc", "encoders", 1, "b", "7", "wrong", 0, 2)]
    >>> p = progress(rs, now=t, tz=UTC); p.topics[0].accuracy, p.streak, [r.answer for r in p.recent]
    (0.5, 1, ['7', '1'])
    """
    now = now or datetime.now(UTC)
    records = [r for r in records if topic is None or r.topic == topic]
    results = part_results(records)
    by_topic: dict[str, list] = {}
    for p in results:
        by_topic.setdefault(p.topic, []).append(p)
    week_ago = now - timedelta(days=7)
    topics = []
    for name, ps in sorted(by_topic.items()):
        weeks: dict[str, list] = {}
        for p in ps:
            weeks.setdefault(_week(local_day(p.at, tz)), []).append(p)
        topics.append(TopicProgress(
            name, len(ps), sum(1 for p in ps if p.verdict == "correct"), mean_score(ps),
            mean_score(p for p in ps if p.at >= week_ago),
            {k: mean_score(v) for k, v in sorted(weeks.items())}))
    days = {local_day(r.at, tz) for r in records}
    current, longest = streaks(days, local_day(now, tz))
    return Progress(tuple(topics), current, longest, len(days), len({r.session for r in records}),
                    max(days) if days else None, tuple(reversed(records[-recent:])) if recent else ())
