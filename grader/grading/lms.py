"""Moodle's responses report (Quiz > Results > Responses, downloaded as CSV), read as
submissions.

An exam exported by ``rob1 export --format moodle`` is one Cloze question per variant
(:mod:`grader.render.moodle`); the report has a row per attempt with the columns
``Surname, First name, [ID number, Username, Email address, ...] State, Started on,
Completed, Time taken, Grade/<max>`` and, per quiz slot ``N``, ``Question N`` (the
question's text as plain text: with "Question text" ticked in the report's options),
``Response N`` and optionally ``Right answer N``. What is read:

- the student: the first of ``ID number``, ``Username``, ``Email address`` that the row
  fills in;
- the variant: the tag ``[rob1 <exam> variant <seed>]`` that ends the question text,
  found in the first ``Question N`` that has one (when the report has no question
  text, only an export of a single variant can be graded); in an export by question
  each slot's tag is ``[rob1 <exam> variant <seed> question <n>]``, and the attempt is
  put together from the exam question of each slot, whatever variant each came from
  (:attr:`grader.grading.submission.Submission.questions`);
- the answers: Moodle summarises a Cloze response as ``part 1: 3.14; part 2: b) up;
  part 3: `` (the subquestions' responses in order, joined by ``"; "``, the word
  "part" in the report's language; a blank box is ``part k: `` and a question not
  answered at all is ``-``). Each box is matched with the part and entry it asks
  for by the manifest's ``lms`` layout (:func:`grader.render.lms.lms_layout`): the
  entries of a vector or a matrix are put back together as ``[a, b, c]`` and
  ``[a, b; c, d]``, a choice is its letter, a decimal comma (``3,14``) in a box of
  a vector or matrix is made a point, unless it could be a thousands separator
  (``1,500``, which the parser then refuses with both readings, never a guess);
- only attempts in the state ``Finished`` are graded; others (``In progress``,
  ``Overdue``, ``Never submitted``) are reported. The row ``Overall average`` is skipped.

Every part is then graded by rob1, those Moodle graded too, so that the gradebook is
complete and graded by one rule. A row that cannot be read is a problem that names
its row; it never stops the others. The file is read as UTF-8 (a byte-order mark is
allowed), with a comma, semicolon or tab between fields.
"""

from __future__ import annotations

import csv
import io
import json
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .grade import Problem
from .submission import Submission, SubmissionError, decode_text

__all__ = ["MAX_REPORT_BYTES", "LmsReport", "answers_from_boxes", "completed_time", "layouts_of", "read_moodle_responses",
           "split_cloze_summary"]

MAX_REPORT_BYTES = 50_000_000
MAX_CELL = 20_000
"""the longest response read (the answer parser reads at most 5,000 characters of an answer)"""
MAX_ROWS = 100_000
_TAG = re.compile(r"\[rob1\s+(\S+)\s+variant\s+(\d{1,20})(?:\s+question\s+(\d{1,4}))?\]")  # any white space: text may wrap
_STUDENT_COLUMNS = ("ID number", "Username", "Email address")
_DECIMAL_COMMA = re.compile(r"^[+-]?\d+,\d+(?:[eE][+-]?\d+)?$")
_THOUSANDS = re.compile(r"^[+-]?[1-9]\d{0,2},\d{3}$")
"""a comma that may be a decimal comma or a thousands separator: the parser's two readings"""
_CHOICE = re.compile(r"^\(?([a-z])\)")


@dataclass
class LmsReport:
    """What a responses report held: the finished attempts as submissions, and every
    row that could not be."""

    submissions: list[Submission]
    problems: list[Problem]
    rows: int = 0


def layouts_of(entries: Iterable[str | Mapping[str, Any]]) -> dict[int, list[dict[str, Any]]]:
    """The LMS layout of each exported variant by seed, from manifest entries (as
    objects, or as their JSON text); variants without one (a paper exam's) are left out.

    >>> layouts_of(['{"seed": 7, "lms": [{"key": "1.a", "input": "numerical", "shape": [], "inputs": 1}]}'])
    {7: [{'key': '1.a', 'input': 'numerical', 'shape': [], 'inputs': 1}]}
    """
    out = {}
    for item in entries:
        entry = json.loads(item) if isinstance(item, str) else item
        if isinstance(entry, dict) and isinstance(entry.get("seed"), int) and isinstance(entry.get("lms"), list):
            out[entry["seed"]] = entry["lms"]
    return out


def split_cloze_summary(text: str, count: int) -> list[str]:
    """The ``count`` responses of Moodle's summary of a Cloze response, in order
    (``""`` for a blank box).

    The summary is ``<word> 1: r1; <word> 2: r2; ...`` with ``<word>`` the report
    language's word for "part" (read from the start): each ``"; <word> k:"`` is looked
    for after the previous one, so a response that holds ``;`` stays whole.

    >>> split_cloze_summary("part 1: 3,14; part 2: ; part 3: [1; 2]", 3)
    ['3,14', '', '[1; 2]']
    >>> split_cloze_summary("-", 2)
    ['', '']
    >>> split_cloze_summary("partie 1 : oui; partie 2 : b) x", 2)
    ['oui', 'b) x']
    """
    text = text.strip()
    if text in ("", "-"):
        return [""] * count
    first = re.match(r"^(\D{0,30}?)\s*1\s*:\s?", text)
    if first is None:
        raise ValueError("the response is not a Cloze summary ('part 1: ...; part 2: ...')")
    word = first.group(1)
    starts = [first.end()]
    ends = []
    position = first.end()
    for k in range(2, count + 1):
        m = re.compile("; " + re.escape(word) + rf"\s*{k}\s*:\s?").search(text, position)
        if m is None:
            raise ValueError(f"the response has no '{word} {k}:' (the question has {count} answer boxes)")
        ends.append(m.start())
        starts.append(m.end())
        position = m.end()
    ends.append(len(text))
    rest = re.search("; " + re.escape(word) + rf"\s*{count + 1}\s*:", text[starts[-1]:])
    if rest is not None:
        raise ValueError(f"the response has more than the {count} answer boxes of the question")
    return [text[a:b].strip() for a, b in zip(starts, ends)]


def _number(text: str, decimal_comma: bool, entry: bool) -> str:
    """A number box's response as rob1's parser should read it. A box of a vector or a
    matrix (``entry``) with a decimal comma (``3,14``) has it made a point, since the
    entries are joined with commas; unless the comma could also be a thousands
    separator (``1,500``: left as it is, so that the parser refuses the entry rather
    than rob1 guessing), or the exam writes decimal commas (the parser then reads them
    all). A box of a number part is left as typed: the parser reads ``3,14`` and refuses
    ``1,500`` with both readings, as it does in a submission file.

    >>> _number("3,14", False, True), _number("1,500", False, True), _number("1,500", False, False)
    ('3.14', '1,500', '1,500')
    """
    if entry and not decimal_comma and _DECIMAL_COMMA.match(text) and not _THOUSANDS.match(text):
        return text.replace(",", ".")
    return text


def answers_from_boxes(layout: list[dict[str, Any]], boxes: list[str], decimal_comma: bool = False
                       ) -> dict[str, str]:
    """The answers by part key from the responses of the boxes, in layout order.

    >>> layout = [{"key": "1.a", "input": "numerical", "shape": [], "inputs": 1},
    ...           {"key": "1.b", "input": "numerical", "shape": [2, 2], "inputs": 4},
    ...           {"key": "1.c", "input": "choice", "shape": [], "inputs": 1}]
    >>> answers_from_boxes(layout, ["2,5", "1", "0,5", "0", "1", "b) elbow down"])
    {'1.a': '2,5', '1.b': '[1, 0.5; 0, 1]', '1.c': 'b'}
    """
    answers: dict[str, str] = {}
    at = 0
    for part in layout:
        key, kind, count = part["key"], part["input"], int(part["inputs"])
        got = boxes[at:at + count]
        at += count
        if kind == "numerical":
            shape = part.get("shape") or []
            entries = [_number(g, decimal_comma, bool(shape)) for g in got]
            if not any(entries):
                answers[key] = ""
            elif len(shape) == 0:
                answers[key] = entries[0]
            elif len(shape) == 1:
                answers[key] = "[" + ", ".join(entries) + "]"
            else:
                cols = int(shape[1])
                answers[key] = "[" + "; ".join(", ".join(entries[r:r + cols]) for r in range(0, len(entries), cols)) + "]"
        elif kind == "choice":
            m = _CHOICE.match(got[0].strip().casefold())
            answers[key] = m.group(1) if m else got[0]
        else:
            answers[key] = got[0]
    return answers


def _columns(header: list[str], name: str) -> dict[int, int]:
    """Slot number -> column index of ``<name> N`` columns."""
    out = {}
    for i, h in enumerate(header):
        m = re.fullmatch(re.escape(name) + r"\s*(\d+)", h.strip())
        if m:
            out[int(m.group(1))] = i
    return out


def _dialect(text: str) -> str:
    first = text.split("\n", 1)[0]
    return max((",", ";", "\t"), key=first.count)


def read_moodle_responses(path: str | Path, exam_id: str, layouts: Mapping[int, list[dict[str, Any]]],
                          decimal_comma: bool = False) -> LmsReport:
    """The finished attempts of Moodle's responses report ``path`` as submissions of
    ``exam_id`` (see the module docstring); ``layouts``: the exported variants' LMS
    inputs by seed (:func:`layouts_of`). A file that cannot be read at all is one
    problem; a row that cannot be read is a problem naming its row."""
    path = Path(path)
    report = LmsReport([], [])
    try:
        with path.open("rb") as f:
            raw = f.read(MAX_REPORT_BYTES + 1)
        if len(raw) > MAX_REPORT_BYTES:
            raise SubmissionError(f"the report is larger than {MAX_REPORT_BYTES:,} bytes")
        text = decode_text(raw)
    except OSError as exc:
        report.problems.append(Problem(path, f"the responses report cannot be read ({exc.strerror or exc})"))
        return report
    except SubmissionError as exc:
        report.problems.append(Problem(path, f"the responses report cannot be read: {exc}"))
        return report
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=_dialect(text))
    try:
        header = next(reader)
    except (StopIteration, csv.Error):
        report.problems.append(Problem(path, "the responses report is empty; download it from Quiz > Results > "
                                             "Responses as CSV"))
        return report
    header = [h.strip() for h in header]
    responses, questions = _columns(header, "Response"), _columns(header, "Question")
    student_columns = [header.index(c) for c in _STUDENT_COLUMNS if c in header]
    state_column = header.index("State") if "State" in header else None
    completed_column = header.index("Completed") if "Completed" in header else None
    missing = [what for what, ok in (("Response 1", bool(responses)), (" / ".join(_STUDENT_COLUMNS),
                                                                         bool(student_columns))) if not ok]
    if missing:
        report.problems.append(Problem(path, f"this is not a Moodle responses report: no column {' or '.join(missing)} "
                                             "(download Quiz > Results > Responses as CSV, with the students' ID "
                                             "number or email among the user fields)"))
        return report
    number = 1
    while True:
        number += 1
        try:
            row = next(reader)
        except StopIteration:
            break
        except csv.Error as exc:
            report.problems.append(Problem(path, f"row {number}: cannot be read as CSV ({exc})"))
            continue
        if number > MAX_ROWS + 1:
            report.problems.append(Problem(path, f"only the first {MAX_ROWS:,} attempts were read"))
            break
        if not any(cell.strip() for cell in row) or (row and row[0].strip() == "Overall average"):
            continue
        report.rows += 1
        outcome = _attempt(path, number, row, exam_id, layouts, decimal_comma, responses, questions,
                           student_columns, state_column, completed_column)
        (report.problems if isinstance(outcome, Problem) else report.submissions).append(outcome)
    return report


def _cell(row: list[str], i: int | None) -> str:
    return row[i].strip() if i is not None and i < len(row) else ""


def _attempt(path: Path, number: int, row: list[str], exam_id: str, layouts: Mapping[int, list[dict[str, Any]]],
             decimal_comma: bool, responses: dict[int, int], questions: dict[int, int], student_columns: list[int],
             state_column: int | None, completed_column: int | None = None) -> Submission | Problem:
    student = next((_cell(row, i) for i in student_columns if _cell(row, i)), "")
    where = f"row {number}"
    if not student:
        return Problem(path, f"{where}: no student id ({' / '.join(_STUDENT_COLUMNS)} are all empty)")
    if len(student) > 100 or not student.isprintable():
        return Problem(path, f"{where}: the student id must be at most 100 printable characters")
    state = _cell(row, state_column)
    if state_column is not None and state.casefold() != "finished":
        return Problem(path, f"{where}: the attempt is '{state or 'empty'}', not finished: not graded", student)
    if any(len(cell) > MAX_CELL for cell in row):
        return Problem(path, f"{where}: a cell is longer than {MAX_CELL:,} characters", student)
    tags = {}
    for n in sorted(questions):
        m = _TAG.search(_cell(row, questions[n]))
        if m:
            if m.group(1) != exam_id:
                return Problem(path, f"{where}: the question is of exam '{m.group(1)}', not '{exam_id}'", student)
            tags[n] = (int(m.group(2)), None if m.group(3) is None else int(m.group(3)))
    submitted = completed_time(_cell(row, completed_column))
    if any(number is not None for _, number in tags.values()):
        return _mixed_attempt(path, where, row, student, exam_id, layouts, decimal_comma, responses, tags, submitted)
    slot, seed = (min(tags), tags[min(tags)][0]) if tags else (None, None)
    if seed is None:
        if len(layouts) != 1 or questions:
            return Problem(path, f"{where}: no question text with a '[rob1 {exam_id} variant ...]' tag; download the "
                                 "report with 'Question text' ticked, so that the variant of each attempt is known",
                           student)
        seed = next(iter(layouts))
    if seed not in layouts:
        return Problem(path, f"{where}: variant {seed} is not in the export's manifest (is it this exam's manifest?)",
                       student)
    slot = slot if slot is not None else min(responses)
    if slot not in responses:
        return Problem(path, f"{where}: no column 'Response {slot}'", student)
    layout = layouts[seed]
    try:
        boxes = split_cloze_summary(_cell(row, responses[slot]), sum(int(p["inputs"]) for p in layout))
    except ValueError as exc:
        return Problem(path, f"{where}, Response {slot}: {exc}", student)
    return Submission(student, exam_id, answers_from_boxes(layout, boxes, decimal_comma), seed, path,
                      submitted=submitted)


def _mixed_attempt(path: Path, where: str, row: list[str], student: str, exam_id: str,
                   layouts: Mapping[int, list[dict[str, Any]]], decimal_comma: bool, responses: dict[int, int],
                   tags: dict[int, tuple[int, int | None]], submitted: float | None) -> Submission | Problem:
    """An attempt whose quiz slots each hold one exam question of some variant (an export
    by question): the answers of every slot, and which variant each question came from."""
    answers: dict[str, str] = {}
    chosen: dict[int, int] = {}
    for slot, (seed, number) in sorted(tags.items()):
        if number is None:
            return Problem(path, f"{where}: the quiz mixes whole variants and single questions (slot {slot}); "
                                 "build it from one export", student)
        if seed not in layouts:
            return Problem(path, f"{where}: variant {seed} is not in the export's manifest (is it this exam's "
                                 "manifest?)", student)
        if number in chosen:
            return Problem(path, f"{where}: question {number} is asked twice (slots of the same category); add one "
                                 "random question from each category", student)
        layout = [p for p in layouts[seed] if str(p["key"]).split(".")[0] == str(number)]
        if not layout:
            return Problem(path, f"{where}: variant {seed} has no question {number}", student)
        if slot not in responses:
            return Problem(path, f"{where}: no column 'Response {slot}'", student)
        try:
            boxes = split_cloze_summary(_cell(row, responses[slot]), sum(int(p["inputs"]) for p in layout))
        except ValueError as exc:
            return Problem(path, f"{where}, Response {slot}: {exc}", student)
        answers.update(answers_from_boxes(layout, boxes, decimal_comma))
        chosen[number] = seed
    first = chosen[min(chosen)]
    return Submission(student, exam_id, answers, first, path, submitted=submitted,
                      questions=tuple(sorted(chosen.items())))

_COMPLETED = ("%d %B %Y, %I:%M %p", "%d %B %Y %I:%M %p", "%d %B %Y, %H:%M", "%d %B %Y %H:%M", "%Y-%m-%d %H:%M:%S",
              "%Y-%m-%d %H:%M")


def completed_time(text: str) -> float | None:
    """When an attempt was finished, from the report's ``Completed`` cell as Moodle's
    English format writes it (``17 December 2026, 10:15 AM``; the report gives no time
    zone: taken as UTC, which orders one report's attempts correctly), in seconds since
    1970; None when the cell is empty or in another language. Of two attempts of one
    student the newer is graded (:func:`grader.grading.grade.handed_in`).

    >>> completed_time("17 December 2026, 10:15 AM") - completed_time("17 December 2026, 9:15 AM")
    3600.0
    >>> completed_time("-") is None
    True
    """
    import datetime as dt

    text = " ".join(text.split())
    for fmt in _COMPLETED:
        try:
            return dt.datetime.strptime(text, fmt).replace(tzinfo=dt.timezone.utc).timestamp()
        except ValueError:
            continue
    return None
