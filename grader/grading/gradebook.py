"""Gradebooks and other output files, written atomically."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Sequence

from grader.files import write_atomic, write_bytes_atomic

from .grade import GradedSubmission

__all__ = ["gradebook_csv", "part_columns", "write_atomic", "write_bytes_atomic"]


def part_columns(graded: Sequence[GradedSubmission], reference: Iterable[str] = ()) -> list[str]:
    """Gradebook columns: every part key met, and the ``reference`` keys (those of the
    exam's variant 0, so that an empty batch still has its columns), in question then
    part order (questions drawn by topic may have different parts for different students)."""
    keys = {p.key for g in graded for p in g.parts} | set(reference)

    def order(key: str):
        q, _, part = key.partition(".")
        return (int(q) if q.isdigit() else 0, part)

    return sorted(keys, key=order)


def _num(x: float) -> str:
    return f"{x:.4f}".rstrip("0").rstrip(".")


def _cell(text: str) -> str:
    """Text a spreadsheet will not run as a formula (=, +, @ or - then not a digit at the start)."""
    if text[:1] in ("=", "+", "@", "\t", "\r") or (text[:1] == "-" and not text[1:2].isdigit()):
        return "'" + text
    return text


def gradebook_csv(graded: Sequence[GradedSubmission], part_keys: Sequence[str]) -> str:
    """CSV text: student, exam, variant, one column of points per part (blank where the
    student's variant has no such part), total, max, percent.

    A student id that a spreadsheet would read as a formula is written with a leading
    apostrophe, the usual escape.
    """
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "exam", "variant", *part_keys, "total", "max", "percent"])
    for g in sorted(graded, key=lambda g: g.student):
        earned = {p.key: p.earned for p in g.parts}
        w.writerow([_cell(g.student), g.exam, g.seed, *(_num(earned[k]) if k in earned else "" for k in part_keys),
                    _num(g.total), _num(g.max_points), f"{g.percent:.2f}"])
    return buf.getvalue()
