"""What a graded batch tells people: a feedback file per student, and a summary for
the instructor (mean and spread per part, the parts most often wrong, the predicted
mistakes most often made)."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from grader.answers import expected_plain

from .grade import GradedSubmission, PartResult, variant_text
from .stats import mean_sd

__all__ = ["PartSummary", "Summary", "UnreadableAnswer", "feedback_filenames", "feedback_markdown", "summarise",
           "unreadable_answers"]


def feedback_filenames(students: Sequence[str]) -> dict[str, str]:
    """A distinct, safe file name for each student's feedback. An id that is not already
    safe gets a short hash of itself, so 'a/b', 'a b' and 'a_b' never share a file.

    >>> feedback_filenames(["s1", "a/b", "a_b"])["a/b"] != feedback_filenames(["s1", "a/b", "a_b"])["a_b"]
    True
    """
    import hashlib
    import re

    out: dict[str, str] = {}
    for sid in students:
        safe = re.sub(r"[^A-Za-z0-9._-]+", "_", sid).strip("._")[:80] or "student"
        if safe != sid:
            safe += "-" + hashlib.sha256(sid.encode()).hexdigest()[:8]
        out[sid] = safe + ".md"
    return out


def feedback_markdown(g: GradedSubmission, title: str = "") -> str:
    """A student's feedback: for each part, their answer as written and as understood,
    the verdict, the expected answer and the message."""
    lines = [f"# Feedback: {title or g.exam}", "",
             f"**Student:** {g.student} · **Variant:** {variant_text(g)} · **Score:** {g.total:g} / {g.max_points:g} "
             f"({g.percent:.1f}%)", ""]
    for p in g.parts:
        lines.append(f"## `{p.key}`: {p.earned:g} / {p.points:g} ({_mark(p)})")
        lines.append("")
        answer = "*(no answer)*" if p.answer is None or not p.answer.strip() else f"`{p.answer.strip()}`"
        lines.append(f"- Your answer: {answer}")
        if p.verdict.reading and p.verdict.reading != (p.answer or "").strip():
            lines.append(f"- Read as: `{p.verdict.reading}`")
        lines.append(f"- Expected: `{expected_plain(p.kind, p.expected, p.unit)}`")
        lines.append(f"- {p.verdict.message}")
        if p.override is not None:
            lines.append(f"- {decision_text(p)}")
        lines.append("")
    if g.notes:
        lines.append("## Notes on the file")
        lines.append("")
        lines.extend(f"- {n}" for n in g.notes)
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def _mark(p: PartResult) -> str:
    if p.override is not None:
        return "instructor's decision"
    return "correct" if p.verdict.correct else ("partly right" if p.earned > 0 else "not right")


def decision_text(p: PartResult) -> str:
    """The instructor's decision on a part, as the student reads it in the feedback."""
    o = p.override
    if o is None:
        return ""
    what = "accepted" if o.accept else f"{p.earned:g} of {p.points:g} points"
    return f"Instructor decision: {what}" + (f" ({o.note})" if o.note else "") + "."


@dataclass(frozen=True)
class UnreadableAnswer:
    """An answer that could not be read (it scores 0), for the instructor to look at."""

    file: Path | None
    student: str
    part: str
    answer: str
    """the text exactly as the student typed it"""
    reason: str

    def to_dict(self) -> dict:
        return {"file": str(self.file) if self.file else None, "student": self.student, "part": self.part,
                "answer": self.answer, "reason": self.reason}


def unreadable_answers(graded: Sequence[GradedSubmission]) -> list[UnreadableAnswer]:
    """Every answer of the batch that could not be read, by student then part order."""
    return [UnreadableAnswer(g.path, g.student, p.key, p.answer or "", p.verdict.message)
            for g in sorted(graded, key=lambda g: g.student) for p in g.parts if p.unreadable]


@dataclass(frozen=True)
class PartSummary:
    key: str
    points: float
    mean: float
    spread: float
    """standard deviation of the points earned"""
    right: int
    answered: int
    count: int

    @property
    def wrong(self) -> int:
        return self.count - self.right


@dataclass(frozen=True)
class Summary:
    students: int
    mean_percent: float
    spread_percent: float
    parts: tuple[PartSummary, ...]
    mistakes: tuple[tuple[str, str, int], ...]
    """(part key, feedback, how many students) for each predicted mistake made, most frequent first"""

    def most_wrong(self, n: int = 5) -> list[PartSummary]:
        return sorted((p for p in self.parts if p.wrong), key=lambda p: (-p.wrong, p.key))[:n]

    def to_dict(self) -> dict:
        return {
            "students": self.students, "mean_percent": self.mean_percent, "spread_percent": self.spread_percent,
            "parts": [{"key": p.key, "points": p.points, "mean": p.mean, "spread": p.spread, "right": p.right,
                       "answered": p.answered, "count": p.count} for p in self.parts],
            "most_wrong": [p.key for p in self.most_wrong()],
            "mistakes": [{"part": k, "feedback": f, "students": n} for k, f, n in self.mistakes],
        }


def _mean_sd0(xs: Sequence[float]) -> tuple[float, float]:
    m, sd = mean_sd(xs)
    return (m or 0.0, sd or 0.0)


def summarise(graded: Sequence[GradedSubmission]) -> Summary:
    """Statistics of a graded batch (population standard deviations)."""
    by_key: dict[str, list] = {}
    mistakes: Counter = Counter()
    for g in graded:
        for p in g.parts:
            by_key.setdefault(p.key, []).append(p)
            if p.mistake:
                mistakes[(p.key, p.mistake)] += 1
    parts = []
    for key, results in by_key.items():
        mean, sd = _mean_sd0([r.earned for r in results])
        parts.append(PartSummary(key, results[0].points, round(mean, 4), round(sd, 4),
                                 sum(r.right for r in results), sum(r.answered for r in results), len(results)))
    m, sd = _mean_sd0([g.percent for g in graded])
    top = tuple((k, f, n) for (k, f), n in sorted(mistakes.items(), key=lambda kv: (-kv[1], kv[0])))
    return Summary(len(graded), round(m, 2), round(sd, 2), tuple(parts), top)
