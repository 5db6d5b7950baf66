"""Spaced review: which templates to practise next, by Leitner boxes.

Each template practised has a box, 1 to 5, replayed from its history: a question
answered right in every part moves it up one box, any part wrong, skipped or
revealed puts it back in box 1. A template is due again :data:`INTERVALS` days
after it was last practised: box 1 the same day, box 2 after 1 day, box 3 after 3,
box 4 after 7, box 5 after 14. Answered wrongly, it comes back at once; answered
right again and again, less and less often.

``rob1 quiz --review`` asks, in this order:

1. the due templates, lowest box first, then the longest overdue, then the weakest topic;
2. templates never practised, those of the weakest topics first (a topic never
   practised counts as 50 % right);
3. the templates not due yet, the soonest due first.

Ties are broken by a seeded shuffle, so the choice is fixed by the history, the
time and ``--seed``. Each chosen template is asked with a new variant (new numbers).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta

from grader.bank.rng import Stream

from .results import part_results, question_results

__all__ = ["INTERVALS", "BOXES", "Card", "cards", "choose_review", "review_order", "topic_accuracy"]

INTERVALS = (0, 1, 3, 7, 14)
"""days until a template in box 1, 2, ... 5 is due again"""
BOXES = len(INTERVALS)
UNKNOWN_TOPIC = 0.5


@dataclass(frozen=True)
class Card:
    """A template's place in the Leitner boxes."""

    template: str
    topic: str
    box: int
    last: datetime
    right: int
    wrong: int

    @property
    def due(self) -> datetime:
        return self.last + timedelta(days=INTERVALS[self.box - 1])


def cards(records: Iterable) -> dict[str, Card]:
    """Each practised template's card, replayed from the history.

    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s1", "enc", "encoders", 1, "a", "1", "correct", 1, 2),
    ...       Record(t + timedelta(days=1), "s2", "enc", "encoders", 2, "a", "1", "correct", 1, 2)]
    >>> c = cards(rs)["enc"]; c.box, c.due.date().isoformat()
    (3, '2026-01-09')
    """
    out: dict[str, Card] = {}
    for q in question_results(records):
        old = out.get(q.template)
        box = 1 if old is None else old.box
        right = (old.right if old else 0) + q.right
        wrong = (old.wrong if old else 0) + (not q.right)
        box = min(box + 1, BOXES) if q.right else 1
        out[q.template] = Card(q.template, q.topic, box, q.at, right, wrong)
    return out


def topic_accuracy(records: Iterable) -> dict[str, float]:
    """The mean score of the decided parts, by topic."""
    sums: dict[str, list[float]] = {}
    for p in part_results(records):
        s = sums.setdefault(p.topic, [0.0, 0])
        s[0] += p.score
        s[1] += 1
    return {k: v[0] / v[1] for k, v in sums.items()}


def review_order(templates: Sequence, records: Sequence, *, now: datetime | None = None,
                 seed: int = 0) -> list[tuple[object, str]]:
    """The templates in the order the review asks them, each with the reason.

    >>> from types import SimpleNamespace as N
    >>> from grader.practice.history import Record
    >>> ts = [N(id="a", topic="x"), N(id="b", topic="x"), N(id="c", topic="y")]
    >>> t = datetime(2026, 1, 5, tzinfo=UTC)
    >>> rs = [Record(t, "s", "a", "x", 1, "a", "1", "correct", 1, 1), Record(t, "s", "b", "x", 1, "a", "0", "wrong", 0, 1)]
    >>> [(t.id, why) for t, why in review_order(ts, rs, now=t + timedelta(hours=1))]
    [('b', 'due (box 1 of 5: answered wrongly last time)'), ('c', 'new (topic y)'), ('a', 'due 2026-01-06 (box 2 of 5)')]
    """
    now = now or datetime.now(UTC)
    records = list(records)
    box_of = cards(records)
    accuracy = topic_accuracy(records)

    def tiebreak(t) -> int:
        return Stream(f"rob1/v1/review/{seed}/{t.id}").integer(0, 2**40)

    def key(t):
        c = box_of.get(t.id)
        acc = accuracy.get(t.topic, UNKNOWN_TOPIC)
        if c is None:
            return (1, acc, 0, tiebreak(t))
        if c.due <= now:
            return (0, c.box, c.due.timestamp(), acc, tiebreak(t))
        return (2, c.due.timestamp(), acc, tiebreak(t))

    def reason(t) -> str:
        c = box_of.get(t.id)
        if c is None:
            return f"new (topic {t.topic})"
        if c.due <= now:
            last = "answered wrongly last time" if c.box == 1 else f"last practised {c.last.date().isoformat()}"
            return f"due (box {c.box} of {BOXES}: {last})"
        return f"due {c.due.date().isoformat()} (box {c.box} of {BOXES})"

    return [(t, reason(t)) for t in sorted(templates, key=key)]


def choose_review(bank, records: Sequence, *, topic: str | None = None, difficulty: int | None = None,
                  count: int = 1, seed: int = 0, now: datetime | None = None) -> list[tuple[object, int, str]]:
    """(template, variant seed, reason) for a review session of ``count`` questions
    over the bank's templates matching the filters (see the module's docstring)."""
    pool = [t for t in bank.templates.values()
            if (topic is None or t.topic == topic) and (difficulty is None or t.difficulty == difficulty)]
    if not pool:
        raise ValueError("no template matches the topic and difficulty asked for")
    order = review_order(sorted(pool, key=lambda t: t.id), records, now=now, seed=seed)
    stream = Stream(f"rob1/v1/review/{seed}")
    return [(t, stream.integer(0, 2**40), why) for t, why in order[:count]]
