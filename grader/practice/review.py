"""Spaced review: which templates to practise next, by Leitner boxes.

Each template practised has a box, 1 to 5, replayed from its history: a question
answered right in every part (every part of the question decided and correct) moves
it up one box if it was due, any part wrong, skipped, revealed or never reached puts
it back in box 1. A template is due again :data:`INTERVALS` days after it was put in
its box: box 1 the same day, box 2 after 1 day, box 3 after 3, box 4 after 7, box 5
after 14, counted in the student's local calendar days. Answered right before it is
due (cramming), it stays in its box and keeps its due day: the spacing is what
moves it up. Answered wrongly, it comes back at once; answered right again and again,
less and less often.

``rob1 quiz --review`` asks, in this order:

1. the due templates, lowest box first, then the longest overdue, then the weakest topic;
2. templates never practised, those of the weakest topics first (a topic never
   practised counts as 50 % right);
3. the templates not due yet, the soonest due first.

Ties are broken by a seeded shuffle, so the choice is fixed by the history, the
time and ``--seed``. Each chosen template is asked with a new variant (new numbers).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from datetime import UTC, date, datetime, timedelta, tzinfo

from grader.bank.rng import Stream

from .results import local_day, part_results, question_results, topic_accuracy

__all__ = ["INTERVALS", "BOXES", "Card", "cards", "choose_review", "review_order"]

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
    """when it was last practised"""
    right: int
    wrong: int
    placed: datetime | None = None
    """when it was put in its box (default: ``last``)"""

    @property
    def due(self) -> datetime:
        """When it is due again: :data:`INTERVALS` days after it was put in its box."""
        return (self.placed or self.last) + timedelta(days=INTERVALS[self.box - 1])

    def due_day(self, tz: tzinfo | None = None) -> date:
        """The local calendar day it is due (``tz``: default the computer's)."""
        return local_day(self.due, tz)

    def is_due(self, today: date, tz: tzinfo | None = None) -> bool:
        """Due on the local day ``today`` (or overdue)."""
        return self.due_day(tz) <= today


def cards(records: Iterable, sizes: Mapping[str, int] | None = None, tz: tzinfo | None = None) -> dict[str, Card]:
    """Each practised template's card, replayed from the history (``sizes``: template ->
    number of parts, for records of a history that did not store it; ``tz``: the time
    zone of the days, default the computer's).

    >>> from grader.practice.history import Record
    >>> t = datetime(2026, 1, 5, 12, tzinfo=UTC)
    >>> def asked(when): return [Record(when, when.isoformat(), "enc", "encoders", 1, "a", "1", "correct", 1, 2, "", 1)]
    >>> c = cards(asked(t) + asked(t + timedelta(days=1)), tz=UTC)["enc"]; c.box, c.due_day(UTC).isoformat()
    (3, '2026-01-09')
    >>> cards(asked(t) + asked(t + timedelta(hours=1)), tz=UTC)["enc"].box   # crammed: not due yet, stays
    2
    """
    out: dict[str, Card] = {}
    for q in question_results(records, sizes):
        old = out.get(q.template)
        right = (old.right if old else 0) + q.right
        wrong = (old.wrong if old else 0) + (not q.right)
        if not q.right:
            box, placed = 1, q.at
        elif old is None or old.is_due(local_day(q.at, tz), tz):
            box, placed = min((old.box if old else 1) + 1, BOXES), q.at
        else:  # right before it was due: the box and its due day stay
            box, placed = old.box, old.placed or old.last
        out[q.template] = Card(q.template, q.topic, box, q.at, right, wrong, placed)
    return out


def review_order(templates: Sequence, records: Sequence, *, now: datetime | None = None,
                 seed: int = 0, tz: tzinfo | None = None) -> list[tuple[object, str]]:
    """The templates in the order the review asks them, each with the reason (dates are
    local calendar days, in ``tz``: default the computer's time zone).

    >>> from types import SimpleNamespace as N
    >>> from grader.practice.history import Record
    >>> ts = [N(id="a", topic="x", parts=[1]), N(id="b", topic="x", parts=[1]), N(id="c", topic="y", parts=[1])]
    >>> t = datetime(2026, 1, 5, 12, tzinfo=UTC)
    >>> rs = [Record(t, "s", "a", "x", 1, "a", "1", "correct", 1, 1), Record(t, "s", "b", "x", 1, "a", "0", "wrong", 0, 1)]
    >>> [(t.id, why) for t, why in review_order(ts, rs, now=t + timedelta(hours=1), tz=UTC)]
    [('b', 'due (box 1 of 5: answered wrongly last time)'), ('c', 'new (topic y)'), ('a', 'due 2026-01-06 (box 2 of 5)')]
    """
    now = now or datetime.now(UTC)
    today = local_day(now, tz)
    records = list(records)
    box_of = cards(records, {t.id: len(t.parts) for t in templates if getattr(t, "parts", None)}, tz)
    accuracy = topic_accuracy(part_results(records))

    def tiebreak(t) -> int:
        return Stream(f"rob1/v1/review/{seed}/{t.id}").integer(0, 2**40)

    def key(t):
        c = box_of.get(t.id)
        acc = accuracy.get(t.topic, UNKNOWN_TOPIC)
        if c is None:
            return (1, acc, 0, tiebreak(t))
        if c.is_due(today, tz):
            return (0, c.box, c.due.timestamp(), acc, tiebreak(t))
        return (2, c.due.timestamp(), acc, tiebreak(t))

    def reason(t) -> str:
        c = box_of.get(t.id)
        if c is None:
            return f"new (topic {t.topic})"
        if c.is_due(today, tz):
            last = ("answered wrongly last time" if c.box == 1 and c.wrong else
                    f"last practised {local_day(c.last, tz).isoformat()}")
            return f"due (box {c.box} of {BOXES}: {last})"
        return f"due {c.due_day(tz).isoformat()} (box {c.box} of {BOXES})"

    return [(t, reason(t)) for t in sorted(templates, key=key)]


def choose_review(bank, records: Sequence, *, topic: str | None = None, difficulty: int | None = None,
                  count: int = 1, seed: int = 0, now: datetime | None = None,
                  tz: tzinfo | None = None) -> list[tuple[object, int, str]]:
    """(template, variant seed, reason) for a review session of up to ``count`` questions
    over the bank's templates matching the filters (see the module's docstring): each
    template once, so fewer when fewer match.

    >>> from grader.bank import Bank
    >>> len(choose_review(Bank.bundled(), [], topic="encoders", count=50)) == len(
    ...     [t for t in Bank.bundled().templates.values() if t.topic == "encoders"])
    True
    """
    pool = [t for t in bank.templates.values()
            if (topic is None or t.topic == topic) and (difficulty is None or t.difficulty == difficulty)]
    if not pool:
        raise ValueError("no template matches the topic and difficulty asked for")
    order = review_order(sorted(pool, key=lambda t: t.id), records, now=now, seed=seed, tz=tz)
    stream = Stream(f"rob1/v1/review/{seed}")
    return [(t, stream.integer(0, 2**40), why) for t, why in order[:count]]
