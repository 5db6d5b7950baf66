"""Gradebooks and other output files, written atomically."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Mapping, Sequence

from grader.files import write_atomic, write_bytes_atomic

from .grade import GradedSubmission, variant_text
from .parts import part_order

__all__ = ["GRADEBOOK_FORMATS", "STATUSES", "absent_students", "gradebook_csv", "lms_gradebook_csv", "part_columns",
           "write_atomic", "write_bytes_atomic"]


def part_columns(graded: Sequence[GradedSubmission], reference: Iterable[str] = ()) -> list[str]:
    """Gradebook columns: every part key met, and the ``reference`` keys (those of the
    exam's variant 0, so that an empty batch still has its columns), in question then
    part order (questions drawn by topic may have different parts for different students)."""
    return sorted({p.key for g in graded for p in g.parts} | set(reference), key=part_order)


def _num(x: float) -> str:
    return f"{x:.4f}".rstrip("0").rstrip(".")


def _cell(text: str) -> str:
    """Text a spreadsheet will not run as a formula (=, +, @ or - then not a digit at the start)."""
    if text[:1] in ("=", "+", "@", "\t", "\r") or (text[:1] == "-" and not text[1:2].isdigit()):
        return "'" + text
    return text


GRADEBOOK_FORMATS = ("rob1", "moodle", "canvas")
"""``rob1``: every part, total, status; ``moodle`` and ``canvas``: one grade per student,
in the columns those LMSs import (:func:`lms_gradebook_csv`)"""

STATUSES = ("graded", "absent", "not graded")
"""a gradebook row's status: graded; on the roster with no file naming them; on the
roster, but no file of theirs could be graded (the problems say why)"""


def gradebook_csv(graded: Sequence[GradedSubmission], part_keys: Sequence[str],
                  roster: Mapping[str, str] | None = None, ungraded: Iterable[str] = ()) -> str:
    """CSV text: student, name, status, exam, variant, one column of points per part
    (blank where the student's variant has no such part), total, max, percent.

    With the exam's ``roster`` (id -> name, from the manifest) every student on it has
    a row: those without a graded submission have the status ``absent``, or ``not
    graded`` when they are among ``ungraded`` (a file of theirs could not be graded),
    and blank points. A student id that a spreadsheet would read as a formula is
    written with a leading apostrophe, the usual escape.

    >>> print(gradebook_csv([], ["1.a"], {"s1": "Ada"}), end="")
    student,name,status,exam,variant,1.a,total,max,percent
    s1,Ada,absent,,,,,,
    """
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["student", "name", "status", "exam", "variant", *part_keys, "total", "max", "percent"])
    roster = roster or {}
    rows = [(g.student, g) for g in graded]
    rows += [(sid, None) for sid in _missing(graded, roster)]
    ungraded = set(ungraded)
    for sid, g in sorted(rows, key=lambda r: r[0]):
        if g is None:
            status = "not graded" if sid in ungraded else "absent"
            w.writerow([_cell(sid), _cell(roster.get(sid, "")), status, "", "", *([""] * len(part_keys)), "", "", ""])
            continue
        earned = {p.key: p.earned for p in g.parts}
        w.writerow([_cell(g.student), _cell(roster.get(g.student, "")), "graded", g.exam, variant_text(g),
                    *(_num(earned[k]) if k in earned else "" for k in part_keys),
                    _num(g.total), _num(g.max_points), f"{g.percent:.2f}"])
    return buf.getvalue()


def _missing(graded: Sequence[GradedSubmission], roster: Mapping[str, str]) -> list[str]:
    have = {g.student for g in graded}
    return [sid for sid in roster if sid not in have]


def absent_students(graded: Sequence[GradedSubmission], roster: Mapping[str, str] | None,
                    ungraded: Iterable[str] = ()) -> list[dict[str, str]]:
    """The students of the roster without a graded submission, in roster order:
    ``{"student", "name", "status"}`` (``absent`` or ``not graded``).

    >>> absent_students([], {"s1": "Ada", "s2": ""}, ungraded=["s2"])
    [{'student': 's1', 'name': 'Ada', 'status': 'absent'}, {'student': 's2', 'name': '', 'status': 'not graded'}]
    """
    ungraded = set(ungraded)
    return [{"student": sid, "name": (roster or {}).get(sid, ""), "status": "not graded" if sid in ungraded else "absent"}
            for sid in _missing(graded, roster or {})]


def lms_gradebook_csv(graded: Sequence[GradedSubmission], fmt: str, *, title: str,
                      roster: Mapping[str, str] | None = None) -> str:
    """One grade per graded student, as an LMS imports it; students without a graded
    submission are left out, so that the import leaves their grade in the LMS as it is
    (Moodle would clear a grade given as blank).

    - ``moodle`` (Grades > Import > CSV file): ``ID number``, ``Full name``, then the
      total points and the percent; map "ID number" to the user's *ID number* and one
      of the grade columns to the exam's grade item (or a new one).
    - ``canvas`` (Grades > Import): ``Student``, ``ID``, ``SIS User ID``, ``SIS Login
      ID``, ``Section``, then one column named after the exam (Canvas makes it a new
      assignment), with a ``Points Possible`` row; students are matched by SIS User ID
      (the roster's id).

    >>> print(lms_gradebook_csv([], "canvas", title="Final"), end="")
    Student,ID,SIS User ID,SIS Login ID,Section,Final
    Points Possible,,,,,
    """
    roster = roster or {}
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    people = sorted(graded, key=lambda g: g.student)
    if fmt == "moodle":
        w.writerow(["ID number", "Full name", f"{title} (points)", f"{title} (percent)"])
        for g in people:
            w.writerow([_cell(g.student), _cell(roster.get(g.student, "")), _num(g.total), f"{g.percent:.2f}"])
    elif fmt == "canvas":
        w.writerow(["Student", "ID", "SIS User ID", "SIS Login ID", "Section", title])
        most = max((g.max_points for g in people), default=None)
        w.writerow(["Points Possible", "", "", "", "", "" if most is None else _num(most)])
        for g in people:
            w.writerow([_cell(roster.get(g.student) or g.student), "", _cell(g.student), "", "", _num(g.total)])
    else:
        raise ValueError(f"Expected a gradebook format among {', '.join(GRADEBOOK_FORMATS[1:])}, got {fmt!r}")
    return buf.getvalue()
