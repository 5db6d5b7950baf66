"""Class rosters: a CSV file with a ``student`` (or ``id``) column and optionally ``name``."""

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
    """Students in file order. Ids must be unique and non-empty.

    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "r.csv")
    >>> _ = open(p, "w").write("student,name\\ns1,Ada\\ns2,Alan\\n")
    >>> [s.id for s in read_roster(p)]
    ['s1', 's2']
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise RosterError(f"{path}: the roster is not UTF-8 text; save it as UTF-8 CSV") from None
    reader = csv.DictReader(io.StringIO(text))
    fields = [f.strip().lower() for f in reader.fieldnames or []]
    if len(set(fields)) != len(fields):
        raise RosterError(f"{path}: the header names a column twice ({', '.join(fields)})")
    id_col = next((c for c in ("student", "id", "student_id") if c in fields), None)
    if id_col is None:
        raise RosterError(f"{path}: the roster needs a header with a 'student' column (and optionally 'name')")
    students, seen = [], {}
    for line, row in enumerate(reader, start=2):
        row = {(k or "").strip().lower(): (v or "").strip() for k, v in row.items()}
        sid = row.get(id_col, "")
        if not sid:
            if any(row.values()):
                raise RosterError(f"{path}:{line}: the student id is empty")
            continue
        if len(sid) > 100 or not sid.isprintable():
            raise RosterError(f"{path}:{line}: a student id must be at most 100 printable characters "
                              "(no tabs or line breaks)")
        if sid in seen:
            raise RosterError(f"{path}:{line}: the student '{sid}' is already on line {seen[sid]}")
        seen[sid] = line
        students.append(Student(sid, row.get("name", "")))
    if not students:
        raise RosterError(f"{path}: the roster lists no students")
    return students
