"""The scores of a graded exam, read for its item analysis (:mod:`.stats`): from the
run file ``rob1 grade`` stores beside its gradebook (points, maxima, answers, predicted
mistakes), or from a gradebook CSV alone (points only).

Absent students (a gradebook row with no submission: a ``status`` column saying so,
or no points in any part) are left out, and named.
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import replace
from pathlib import Path

from .runs import RunFileError, RunRecord, load_run, run_path

_POINTS = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
"""a number of points as a gradebook writes it (Python's float() also reads 1_0, inf and nan)"""
from .stats import ItemScore, ScoreSheet

__all__ = ["ABSENT", "MAX_GRADEBOOK_BYTES", "MAX_POINTS", "ScoresError", "find_sources", "read_scores",
           "sheet_from_gradebook", "sheet_from_run"]

MAX_GRADEBOOK_BYTES = 50_000_000
MAX_POINTS = 1e6
"""the largest points a gradebook cell may hold (beyond it, sums of squares lose all precision)"""
ABSENT = frozenset({"absent", "missing", "no submission", "not submitted", "no-submission", "excused", "no show",
                    "no-show"})
"""``status`` values (any case) of a gradebook row with no submission"""
_PART = re.compile(r"^\d+\.[A-Za-z0-9_]+$")
_RUN_SUFFIX = ".run.json"


class ScoresError(ValueError):
    """Scores that cannot be read; the message says what was given and what is needed."""


def find_sources(path: str | Path) -> tuple[Path | None, Path | None]:
    """The (gradebook, run file) to read for ``path``: a run file (its gradebook beside
    it), a gradebook CSV (its run file beside it, if there is one), or a folder holding
    one run file or one gradebook. A source that does not exist is None.

    >>> find_sources("nowhere/grades.csv")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    grader.grading.scores.ScoresError: no gradebook at nowhere/grades.csv; give the gradebook CSV that rob1 grade ...
    """
    path = Path(path)
    how = "give the gradebook CSV that rob1 grade wrote, its run file (<name>.run.json) or their folder"
    if path.is_dir():
        runs = sorted(p for p in path.iterdir() if p.name.endswith(_RUN_SUFFIX) and p.is_file())
        books = sorted(p for p in path.iterdir() if p.suffix.lower() == ".csv" and p.is_file())
        if len(runs) > 1 or (not runs and len(books) > 1):
            found = ", ".join(p.name for p in (runs if len(runs) > 1 else books))
            raise ScoresError(f"{path} holds several gradebooks ({found}); give one of them")
        if not runs and not books:
            raise ScoresError(f"{path} holds no gradebook (.csv) and no run file (.run.json); {how}")
        if runs:
            path = runs[0]
        else:
            path = books[0]
    if not path.is_file():
        what = "run file" if path.name.endswith(_RUN_SUFFIX) else "gradebook"
        raise ScoresError(f"no {what} at {path}; {how}")
    if path.name.endswith(_RUN_SUFFIX):
        book = path.with_name(path.name[:-len(_RUN_SUFFIX)] + ".csv")
        return (book if book.is_file() else None), path
    run = run_path(path)
    return path, (run if run.is_file() else None)


def read_scores(path: str | Path) -> ScoreSheet:
    """The scores at ``path`` (:func:`find_sources`): from the run file when there is
    one, else from the gradebook alone (then the part maxima, blank answers and
    predicted mistakes are not known, and a note says so). Students the gradebook marks
    absent are left out either way."""
    book, run_file = find_sources(path)
    if run_file is None:
        assert book is not None
        return sheet_from_gradebook(_read_text(book), str(book))
    try:
        run = load_run(run_file)
    except RunFileError as exc:
        raise ScoresError(str(exc)) from None
    if book is None and Path(run.gradebook).is_file():
        book = Path(run.gradebook)  # the run names its gradebook, whatever its name
    if run.gradebook_format != "rob1":
        book = None  # an LMS gradebook has graded students only: the run's roster says who was absent
    absent: tuple[str, ...] = ()
    notes: list[str] = []
    if book is not None:
        try:
            absent = sheet_from_gradebook(_read_text(book), str(book)).left_out
        except ScoresError as exc:  # the run has the scores: the gradebook only says who was absent
            notes.append(f"the gradebook beside the run file was not read ({exc}); absent students are those "
                         "the run file has no parts for")
    sheet = sheet_from_run(run, set(absent))
    return replace(sheet, notes=(*sheet.notes, *notes),
                   source={"exam": run.exam, "run_file": str(run_file),
                           "gradebook": None if book is None else str(book)})


def _read_text(path: Path) -> str:
    try:
        if path.stat().st_size > MAX_GRADEBOOK_BYTES:
            raise ScoresError(f"{path}: larger than {MAX_GRADEBOOK_BYTES:,} bytes; not a gradebook")
        return path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScoresError(f"cannot read the gradebook {path} ({exc})") from None


def sheet_from_run(run: RunRecord, absent: set[str] = frozenset()) -> ScoreSheet:
    """The scores of a stored run: each part's points, maximum, whether its answer was
    blank, and (in a run file of this rob1) unreadable answers and predicted mistakes.
    A stored submission with no parts, or a student in ``absent``, is left out."""
    students, rows, left_out, problems = [], [], [], []
    recorded = True
    handed_in = {e.student for e in run.submissions}
    absent = set(absent) | {s for s in (run.roster or {}) if s not in handed_in}  # on the roster, not graded
    for e in run.submissions:
        if not e.parts or e.student in absent:
            left_out.append(e.student)
            continue
        odd = next((k for k, p in e.parts.items() if not (abs(p.earned) <= MAX_POINTS and abs(p.points) <= MAX_POINTS)),
                   None)
        if odd is not None:
            problems.append(f"the run file's points for student {e.student!r}, part {odd}, are not a number of "
                            f"points (at most {MAX_POINTS:g}); the student was left out")
            continue
        row = {}
        for key, p in e.parts.items():
            text = e.answers.get(key)
            recorded = recorded and p.unreadable is not None
            row[key] = ItemScore(p.earned, p.points, text is None or not text.strip(), p.unreadable, p.mistake)
        students.append(e.student)
        rows.append(row)
    left_out.extend(sorted(absent - set(students) - set(left_out)))
    notes = [] if recorded or not rows else [
        "mistakes and unreadable answers unavailable: the run file was written by an older rob1 that did not "
        "record them; rob1 regrade RUN_FILE writes them"]
    return ScoreSheet(tuple(students), tuple(rows), mistakes_known=recorded and bool(rows), blanks_known=True,
                      left_out=tuple(left_out), notes=tuple(notes), problems=tuple(problems),
                      source={"exam": run.exam, "run_file": None, "gradebook": run.gradebook})


def _student(cell: str) -> str:
    """A student id as written before the gradebook's apostrophe escape of formula-like text."""
    if cell[:1] == "'" and (cell[1:2] in ("=", "+", "@", "\t", "\r") or (cell[1:2] == "-" and not cell[2:3].isdigit())):
        return cell[1:]
    return cell


def sheet_from_gradebook(text: str, source: str = "<gradebook>") -> ScoreSheet:
    """The scores of a gradebook CSV (``rob1 grade``'s: a ``student`` column, one
    column per part key such as ``1.a``, blank where a variant has no such part). Only
    the points are known. A row marked absent (``status``, see :data:`ABSENT`) or with
    no points at all is left out; a row with a cell that is not a number is skipped
    with a note naming the row and column.

    >>> sheet = sheet_from_gradebook("student,1.a,1.b,total\\ns1,2,0.5,2.5\\ns2,,,\\n")
    >>> sheet.students, sheet.rows[0]["1.b"].earned, sheet.left_out
    (('s1',), 0.5, ('s2',))
    """
    reader = csv.reader(io.StringIO(text))
    try:
        return _read_gradebook(reader, source)
    except csv.Error as exc:
        raise ScoresError(f"{source} is not a readable CSV file (line {reader.line_num}: {exc})") from None


def _read_gradebook(reader, source: str) -> ScoreSheet:
    header = next(reader, None)
    if not header or "student" not in (h.strip() for h in header):
        raise ScoresError(f"{source} is not a gradebook: its first row has no 'student' column")
    header = [h.strip() for h in header]
    who = header.index("student")
    status = header.index("status") if "status" in header else None
    exam_column = header.index("exam") if "exam" in header else None
    exam = None
    parts = [(i, h) for i, h in enumerate(header) if _PART.match(h)]
    if not parts:
        raise ScoresError(f"{source} is not a gradebook of parts: no column is a part key such as 1.a")
    students, rows, left_out, problems = [], [], [], []
    for line, cells in enumerate(reader, start=2):
        if not any(c.strip() for c in cells):
            continue
        cells += [""] * (len(header) - len(cells))
        student = _student(cells[who].strip())
        if exam is None and exam_column is not None:
            exam = cells[exam_column].strip() or None
        if status is not None and cells[status].strip().lower() in ABSENT:
            left_out.append(student)
            continue
        row, bad = {}, None
        for i, key in parts:
            cell = cells[i].strip()
            if not cell:
                continue
            value = float(cell) if _POINTS.fullmatch(cell) else float("nan")  # not 1_0, inf or nan
            if not abs(value) <= MAX_POINTS:  # NaN fails this too
                bad = (f"{source}, row {line}, column {key}: {cell[:40]!r} is not a number of points (at most "
                       f"{MAX_POINTS:g}); the row was skipped")
                break
            row[key] = ItemScore(value, None)
        if bad:
            problems.append(bad)
        elif not row:
            left_out.append(student)
        else:
            students.append(student)
            rows.append(row)
    notes = ("read from the gradebook alone (no run file beside it): the part maxima (so facility), blank "
             "answers and predicted mistakes are unavailable",)
    return ScoreSheet(tuple(students), tuple(rows), left_out=tuple(left_out), notes=notes, problems=tuple(problems),
                      source={"exam": exam, "run_file": None, "gradebook": source})
