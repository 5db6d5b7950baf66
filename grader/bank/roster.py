"""Class rosters: a CSV file with a ``student`` (or ``id``) column and optionally ``name``
(comma- or semicolon-separated)."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

__all__ = ["ID_COLUMNS", "RosterError", "Student", "read_roster"]


ID_COLUMNS = ("sis user id", "student", "id", "student_id", "student id", "id number", "username")
"""the header names taken for the student id, first found first (case and spaces aside):
rob1's own, and those of Canvas's ("SIS User ID", beside its "Student" that is the
name) and Moodle's ("ID number", "Username") exports"""


class RosterError(ValueError):
    pass


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""


def read_roster(path: str | Path) -> list[Student]:
    """Students in file order, from a CSV file with a header naming a ``student`` (or
    ``id``, ``student_id``, or an LMS export's id column: :data:`ID_COLUMNS`) column and
    optionally ``name`` (or ``full name``; Canvas's ``Student`` is the name when ``SIS
    User ID`` is the id; Moodle's ``First name`` and ``Surname`` are joined). Ids must be unique and
    non-empty; blank lines are skipped, and errors give the line of the file.

    The separator is a comma, or what a spreadsheet with decimal commas writes: a
    semicolon (or a tab) when the header line has one and no comma.

    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "r.csv")
    >>> _ = open(p, "w").write("student,name\\ns1,Ada\\n\\ns2,Alan\\n")
    >>> [(s.id, s.name) for s in read_roster(p)]
    [('s1', 'Ada'), ('s2', 'Alan')]
    >>> _ = open(p, "w").write("student;name\\ns1;Lovelace, Ada\\n")
    >>> read_roster(p)[0].name
    'Lovelace, Ada'
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise RosterError(f"{path}: the roster is not UTF-8 text; save it as UTF-8 CSV") from None
    header = next((line for line in text.splitlines() if line.strip()), "")
    # the separator that splits the header into the most cells (quotes respected: "Name, first";id)
    delimiter = max((",", ";", "\t"), key=lambda d: len(next(csv.reader([header], delimiter=d), [])))
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    fields: list[str] = []
    for row in reader:
        if any(cell.strip() for cell in row):
            fields = [" ".join(f.split()).lower() for f in row]
            break
    if len(set(fields)) != len(fields):
        raise RosterError(f"{path}: the header names a column twice ({', '.join(fields)})")
    id_col = next((c for c in ID_COLUMNS if c in fields), None)
    if id_col is None:
        found = f" (found {', '.join(repr(f) for f in fields)})" if fields else ""
        raise RosterError(f"{path}: the roster needs a header line with a 'student' column and optionally 'name'"
                          f"{found}; columns are separated by commas (or semicolons)")
    students, seen = [], {}
    at = fields.index(id_col)
    name_at = [fields.index(c) for c in ("name", "full name", "student") if c in fields and c != id_col][:1]
    if not name_at:  # Moodle's export: first name and surname
        name_at = [fields.index(c) for c in ("first name", "surname", "last name") if c in fields]
    for row in reader:
        line = reader.line_num  # the file's own line (a quoted cell may span lines: its last one)
        if not any(cell.strip() for cell in row):
            continue
        if any(cell.strip() for cell in row[len(fields):]):
            raise RosterError(f"{path}:{line}: {len(row)} cells but the header has {len(fields)} columns; quote a "
                              f"cell that holds a '{delimiter}' (\"Lovelace{delimiter} Ada\")")
        sid = row[at].strip() if at < len(row) else ""
        name = " ".join(row[i].strip() for i in name_at if i < len(row) and row[i].strip())
        if not sid:
            raise RosterError(f"{path}:{line}: the student id is empty")
        if len(sid) > 100 or not sid.isprintable():
            raise RosterError(f"{path}:{line}: a student id must be at most 100 printable characters "
                              "(no tabs or line breaks)")
        if len(name) > 200 or not name.isprintable():
            raise RosterError(f"{path}:{line}: a name must be at most 200 printable characters")
        if sid in seen:
            raise RosterError(f"{path}:{line}: the student '{sid}' is already on line {seen[sid]}")
        seen[sid] = line
        students.append(Student(sid, name))
    if not students:
        raise RosterError(f"{path}: the roster lists no students")
    return students
