"""Class rosters: a CSV file with a ``student`` (or ``id``) column and optionally ``name``
(comma- or semicolon-separated)."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

__all__ = ["RosterError", "Student", "read_roster"]


class RosterError(ValueError):
    pass


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""


def read_roster(path: str | Path) -> list[Student]:
    """Students in file order, from a CSV file with a header naming a ``student`` (or
    ``id``, ``student_id``) column and optionally ``name``. Ids must be unique and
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
    delimiter = ","
    if "," not in header:
        delimiter = next((d for d in (";", "\t") if d in header), ",")
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    fields: list[str] = []
    for row in reader:
        if any(cell.strip() for cell in row):
            fields = [f.strip().lower() for f in row]
            break
    if len(set(fields)) != len(fields):
        raise RosterError(f"{path}: the header names a column twice ({', '.join(fields)})")
    id_col = next((c for c in ("student", "id", "student_id") if c in fields), None)
    if id_col is None:
        found = f" (found {', '.join(repr(f) for f in fields)})" if fields else ""
        raise RosterError(f"{path}: the roster needs a header line with a 'student' column and optionally 'name'"
                          f"{found}; columns are separated by commas (or semicolons)")
    students, seen = [], {}
    at, name_at = fields.index(id_col), (fields.index("name") if "name" in fields else None)
    for row in reader:
        line = reader.line_num  # the file's own line (a quoted cell may span lines: its last one)
        if not any(cell.strip() for cell in row):
            continue
        if any(cell.strip() for cell in row[len(fields):]):
            raise RosterError(f"{path}:{line}: {len(row)} cells but the header has {len(fields)} columns; quote a "
                              f"cell that holds a '{delimiter}' (\"Lovelace{delimiter} Ada\")")
        sid = row[at].strip() if at < len(row) else ""
        name = row[name_at].strip() if name_at is not None and name_at < len(row) else ""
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
