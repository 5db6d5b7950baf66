"""Item analysis of a graded exam: how each question and part worked (classical test
theory), as pure functions on plain data.

The input is a :class:`ScoreSheet`, one row of :class:`ItemScore` per student (read
from a run file or a gradebook by :mod:`.scores`). For each part and each question,
:func:`item_analysis` gives

- ``n``: the students whose variant has the item;
- ``mean`` and ``sd``: the mean points earned and their population standard deviation
  (as ``rob1 grade``'s summary prints its spread);
- ``facility``: the points earned over the points available (the mean as a fraction of
  the maximum; 1 means everybody got full points);
- discrimination, two ways: the Pearson correlation of the item's points with the
  student's total (``plain``, the point-biserial correlation when the item is scored
  right/wrong), and with the total minus the item (``corrected``, the item-rest
  correlation). Classical test theory recommends the corrected one, shown by default:
  the plain one counts the item on both sides and flatters it, the more so the fewer
  the items. Undefined (None, never NaN) when fewer than two students have the item or
  when the item's or the other side's points are all equal;
- the blank and unreadable answers, and the predicted mistakes most often made (the
  feedback the template gives for that mistake), counted over the answers;
- flags for an item worth a look (:func:`item_flags`).

:func:`cronbach_alpha` gives the internal consistency of the whole exam.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from .parts import part_order, question_of

__all__ = ["EASY", "HARD", "LOW_DISCRIMINATION", "MANY_BLANK", "ExamStats", "ItemScore", "ItemStats", "ScoreSheet",
           "correlation", "cronbach_alpha", "item_analysis", "item_flags", "mean_sd"]

LOW_DISCRIMINATION = 0.2
"""below this (corrected) discrimination an item tells strong and weak students apart poorly"""
EASY = 0.9
"""a facility at or above this: nearly everybody got the points"""
HARD = 0.1
"""a facility at or below this: nearly nobody got the points"""
MANY_BLANK = 0.25
"""a share of blank or unreadable answers at or above this"""
_EQUAL = 1e-9


@dataclass(frozen=True, slots=True)
class ItemScore:
    """One student's result on one part."""

    earned: float
    points: float | None
    """the part's maximum (None: not known, as from a gradebook alone)"""
    blank: bool | None = None
    """no answer, or only spaces (None: not known)"""
    unreadable: bool | None = None
    """something was written that could not be read (None: not known)"""
    mistake: str | None = None
    """the feedback of the predicted mistake the answer matched"""


@dataclass(frozen=True)
class ScoreSheet:
    """The scores of a graded exam: each student's parts by key ("<question>.<part>")."""

    students: tuple[str, ...]
    rows: tuple[dict[str, ItemScore], ...]
    """one mapping per student, in the order of ``students``"""
    mistakes_known: bool = False
    """the predicted mistakes and unreadable answers were recorded (a current run file)"""
    blanks_known: bool = False
    """the answers were recorded, so blank ones are known"""
    left_out: tuple[str, ...] = ()
    """students of the gradebook left out of the statistics (absent: no submission)"""
    notes: tuple[str, ...] = ()
    """what reading the scores noted (what is unavailable)"""
    problems: tuple[str, ...] = ()
    """rows that could not be read and were skipped, each with its row and column"""
    source: dict = field(default_factory=dict)
    """where the scores came from: {"exam", "run_file", "gradebook"} (an id, paths; None when not known)"""


def mean_sd(xs: Sequence[float]) -> tuple[float | None, float | None]:
    """The mean and the population standard deviation (None, None for no values).

    >>> mean_sd([1, 2, 3, 4])
    (2.5, 1.118033988749895)
    """
    if not xs:
        return None, None
    m = math.fsum(xs) / len(xs)
    return m, math.sqrt(math.fsum((x - m) ** 2 for x in xs) / len(xs))


def _constant(xs: Sequence[float]) -> bool:
    return max(xs) - min(xs) <= _EQUAL


def correlation(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    """Pearson's correlation r = Σ(x-x̄)(y-ȳ) / √(Σ(x-x̄)² Σ(y-ȳ)²); with x scored 0/1
    it is the point-biserial correlation. None when it is undefined: fewer than two
    pairs, or either side constant.

    >>> correlation([0, 0, 1, 1], [1, 2, 3, 4])
    0.8944271909999159
    >>> correlation([1, 1, 1], [1, 2, 3]) is None
    True
    """
    if len(xs) != len(ys):
        raise ValueError(f"Expected two sequences of the same length, got {len(xs)} and {len(ys)}")
    if len(xs) < 2 or _constant(xs) or _constant(ys):
        return None
    mx, my = math.fsum(xs) / len(xs), math.fsum(ys) / len(ys)
    sxy = math.fsum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = math.fsum((x - mx) ** 2 for x in xs)
    syy = math.fsum((y - my) ** 2 for y in ys)
    return max(-1.0, min(1.0, sxy / math.sqrt(sxx * syy)))


def cronbach_alpha(rows: Sequence[Sequence[float]]) -> float | None:
    """Cronbach's alpha of k items, one row of item scores per student:
    α = k/(k-1) · (1 - Σ var(item) / var(total)). None when undefined: fewer than two
    students or two items, or every total equal.

    >>> round(cronbach_alpha([[1, 1, 1], [1, 1, 0], [1, 0, 0], [0, 0, 0]]), 4)
    0.75
    """
    if len(rows) < 2:
        return None
    k = len(rows[0])
    if k < 2 or any(len(r) != k for r in rows):
        return None
    totals = [math.fsum(r) for r in rows]
    if _constant(totals):
        return None
    item_var = math.fsum(mean_sd([r[i] for r in rows])[1] ** 2 for i in range(k))
    return k / (k - 1) * (1 - item_var / mean_sd(totals)[1] ** 2)


@dataclass(frozen=True)
class ItemStats:
    """The statistics of one part ("1.a") or one question ("1")."""

    item: str
    level: str
    """"part" or "question\""""
    n: int
    points: float | None
    """the maximum (the largest when variants differ; None: not known)"""
    mean: float | None
    sd: float | None
    facility: float | None
    discrimination: float | None
    """corrected: correlation with the total minus the item"""
    point_biserial: float | None
    """plain: correlation with the total"""
    answers: int
    """the (student, part) answers the item counts (n for a part)"""
    blank: int | None
    unreadable: int | None
    mistakes: tuple[tuple[str, str, int], ...] = ()
    """(part key, feedback, students who made it), most frequent first; its share is of ``n``"""
    flags: tuple[str, ...] = ()

    def shown_discrimination(self, which: str = "corrected") -> float | None:
        return self.discrimination if which == "corrected" else self.point_biserial

    def to_dict(self) -> dict:
        share = (lambda c: None if c is None or not self.answers else _r(c / self.answers))
        missing = None if self.blank is None else self.blank + (self.unreadable or 0)
        return {
            "item": self.item, "level": self.level, "n": self.n, "points": self.points, "mean": _r(self.mean),
            "sd": _r(self.sd), "facility": _r(self.facility),
            "discrimination": {"corrected": _r(self.discrimination), "plain": _r(self.point_biserial)},
            "answers": self.answers, "blank": self.blank, "unreadable": self.unreadable,
            "blank_share": share(self.blank), "unreadable_share": share(self.unreadable),
            "blank_or_unreadable_share": share(missing),
            "mistakes": [{"part": k, "feedback": f, "count": c, "share": _r(c / self.n)} for k, f, c in self.mistakes],
            "flags": list(self.flags),
        }


@dataclass(frozen=True)
class ExamStats:
    """The item analysis of a graded exam (:func:`item_analysis`)."""

    students: int
    questions: tuple[ItemStats, ...]
    parts: tuple[ItemStats, ...]
    mean_total: float | None
    sd_total: float | None
    max_total: float | None
    alpha: float | None
    alpha_items: str
    """what alpha is over: "parts", "questions", or "" (undefined)"""
    alpha_k: int
    sheet: ScoreSheet

    @property
    def items(self) -> list[ItemStats]:
        """Every question, each followed by its parts."""
        return [i for q in self.questions for i in (q, *(p for p in self.parts if question_of(p.item) == q.item))]

    @property
    def flagged(self) -> list[ItemStats]:
        """The items worth a look, in the order of :attr:`items`."""
        return [i for i in self.items if i.flags]

    def to_dict(self, shown: str = "corrected") -> dict:
        return {
            "source": self.sheet.source, "students": self.students, "left_out": list(self.sheet.left_out),
            "mean_total": _r(self.mean_total), "sd_total": _r(self.sd_total), "max_total": self.max_total,
            "alpha": {"value": _r(self.alpha), "items": self.alpha_items or None, "k": self.alpha_k},
            "discrimination_shown": shown,
            "mistakes_available": self.sheet.mistakes_known, "blanks_available": self.sheet.blanks_known,
            "questions": [q.to_dict() for q in self.questions], "parts": [p.to_dict() for p in self.parts],
            "flagged": [{"item": i.item, "flags": list(i.flags)} for i in self.flagged],
            "notes": list(self.sheet.notes), "problems": list(self.sheet.problems),
        }


def _r(x: float | None) -> float | None:
    return None if x is None else round(x, 4)


def item_flags(item: ItemStats, shown: str = "corrected") -> tuple[str, ...]:
    """Why an item is worth a look: its discrimination (the ``shown`` one) negative or
    below :data:`LOW_DISCRIMINATION`, every student scoring the same, a facility at or
    beyond :data:`EASY` or :data:`HARD`, many blank or unreadable answers. Nothing for
    fewer than two students.

    >>> item_flags(ItemStats("1.a", "part", 10, 2.0, 1.9, 0.3, 0.95, -0.1, 0.1, 10, 0, 0))
    ('negative discrimination (-0.10): stronger students scored lower; check the key and its tolerance',
     'very easy (facility 0.95)')
    """
    if item.n < 2:
        return ()
    flags = []
    d = item.shown_discrimination(shown)
    if item.sd is not None and item.sd <= _EQUAL:
        flags.append("every student scored the same: it does not discriminate")
    elif d is not None and d < 0:
        flags.append(f"negative discrimination ({d:.2f}): stronger students scored lower; check the key and its "
                     "tolerance")
    elif d is not None and d < LOW_DISCRIMINATION:
        flags.append(f"low discrimination ({d:.2f} < {LOW_DISCRIMINATION})")
    if item.facility is not None and item.facility >= EASY:
        flags.append(f"very easy (facility {item.facility:.2f})")
    elif item.facility is not None and item.facility <= HARD:
        flags.append(f"very hard (facility {item.facility:.2f})")
    if item.blank is not None and item.answers:
        share = (item.blank + (item.unreadable or 0)) / item.answers
        if share >= MANY_BLANK:
            flags.append(f"{share:.0%} of the answers blank or unreadable")
    return tuple(flags)


def _item(key: str, level: str, scores: list[tuple[float, list[tuple[str, ItemScore]]]], sheet: ScoreSheet,
          top: int, shown: str) -> ItemStats:
    """``scores``: for each student with the item, (their total, their (part key, result)
    on the item's parts)."""
    earned = [math.fsum(s.earned for _, s in parts) for _, parts in scores]
    totals = [t for t, _ in scores]
    answers = [(k, s) for _, parts in scores for k, s in parts]
    maxima = [None if any(s.points is None for _, s in parts) else math.fsum(s.points for _, s in parts)
              for _, parts in scores]
    known = bool(maxima) and all(m is not None for m in maxima)
    available = math.fsum(maxima) if known else 0.0
    mean, sd = mean_sd(earned)
    mistakes = Counter((k, s.mistake) for k, s in answers if s.mistake) if sheet.mistakes_known else Counter()
    ranked = sorted(mistakes.items(), key=lambda kv: (-kv[1], part_order(kv[0][0]), kv[0][1]))[:top]
    item = ItemStats(
        key, level, len(scores), max(maxima) if known else None, mean, sd,
        math.fsum(earned) / available if available else None,
        correlation(earned, [t - e for t, e in zip(totals, earned)]), correlation(earned, totals), len(answers),
        sum(bool(s.blank) for _, s in answers) if sheet.blanks_known else None,
        sum(bool(s.unreadable) for _, s in answers) if sheet.mistakes_known else None,
        tuple((k, f, c) for (k, f), c in ranked))
    return replace(item, flags=item_flags(item, shown))


def item_analysis(sheet: ScoreSheet, *, top: int = 3, shown: str = "corrected") -> ExamStats:
    """The statistics of every question and part of ``sheet`` (see the module
    docstring), with the ``top`` predicted mistakes of each and flags computed on the
    ``shown`` discrimination ("corrected" or "plain").

    >>> sheet = ScoreSheet(("a", "b", "c"), ({"1.a": ItemScore(2, 2), "2.a": ItemScore(1, 1)},
    ...                                      {"1.a": ItemScore(2, 2), "2.a": ItemScore(0, 1)},
    ...                                      {"1.a": ItemScore(0, 2), "2.a": ItemScore(0, 1)}))
    >>> stats = item_analysis(sheet)
    >>> [(p.item, round(p.facility, 3), round(p.point_biserial, 3)) for p in stats.parts]
    [('1.a', 0.667, 0.945), ('2.a', 0.333, 0.756)]
    """
    if shown not in ("corrected", "plain"):
        raise ValueError(f"Expected shown to be 'corrected' or 'plain', got {shown!r}")
    totals = [math.fsum(s.earned for s in row.values()) for row in sheet.rows]
    part_keys = sorted({k for row in sheet.rows for k in row}, key=part_order)
    question_keys = sorted({question_of(k) for k in part_keys}, key=part_order)
    parts = [_item(key, "part", [(t, [(key, row[key])]) for t, row in zip(totals, sheet.rows) if key in row],
                   sheet, top, shown) for key in part_keys]
    questions = []
    for q in question_keys:
        keys = [k for k in part_keys if question_of(k) == q]
        scores = [(t, [(k, row[k]) for k in keys if k in row]) for t, row in zip(totals, sheet.rows)]
        questions.append(_item(q, "question", [(t, ps) for t, ps in scores if ps], sheet, top, shown))
    alpha, items, k = _exam_alpha(sheet, part_keys, question_keys)
    maxima = [None if any(s.points is None for s in row.values()) else math.fsum(s.points for s in row.values())
              for row in sheet.rows]
    mean, sd = mean_sd(totals)
    return ExamStats(len(sheet.rows), tuple(questions), tuple(parts), mean, sd,
                     max(maxima) if maxima and all(m is not None for m in maxima) else None, alpha, items, k, sheet)


def _exam_alpha(sheet: ScoreSheet, part_keys: list[str], question_keys: list[str]) -> tuple[float | None, str, int]:
    """Alpha over the parts when every student has the same parts, else over the
    questions when every student has the same questions (topic draws give different
    parts), else undefined."""
    if sheet.rows and all(set(row) == set(part_keys) for row in sheet.rows):
        rows = [[row[k].earned for k in part_keys] for row in sheet.rows]
        return cronbach_alpha(rows), "parts", len(part_keys)
    if sheet.rows and all({question_of(k) for k in row} == set(question_keys) for row in sheet.rows):
        rows = [[math.fsum(s.earned for k, s in row.items() if question_of(k) == q) for q in question_keys]
                for row in sheet.rows]
        return cronbach_alpha(rows), "questions", len(question_keys)
    return None, "", 0
