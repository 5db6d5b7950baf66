"""An exam folder: everything an instructor prints, hands out and keeps.

::

    OUT/
      sheets/<name>.md|.tex|.pdf  hand out: one problem sheet per student or variant
      submissions/<name>.yaml     hand out: the answer file to fill in, keys pre-filled
      keys/<name>.md|.tex|.pdf    keep: answer keys with worked solutions
      manifest.json           keep: student, seed, parameters, expected answers
      exam.secret             keep: the exam secret, when it was created here

The same inputs (exam, students, secret, date) give the same files, byte for byte.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from grader.answers.syntax import conventions
from grader.bank import Bank, Exam, Variant, student_seed
from grader.bank.roster import Student
from grader.files import write_atomic, write_bytes_atomic

from . import render_key, render_sheet
from .pdf import compile_pdf

__all__ = ["GeneratedVariant", "blank_submission", "manifest_entry", "write_exam_folder"]


@dataclass(frozen=True)
class GeneratedVariant:
    name: str
    student: Student | None
    variant: Variant


def _filename(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("._") or "student"


def _jsonable(value: Any) -> Any:
    if hasattr(value, "tolist"):  # numpy arrays and sympy matrices (whose entries are sympy)
        return _jsonable(value.tolist())
    if isinstance(value, float | int | str | bool) or value is None:
        return value
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    return str(value)


def blank_submission(variant: Variant, student: str | None) -> str:
    """A submission file with every part key and an empty answer, for the student to fill in."""
    import textwrap

    lines = [
        f"# Answers to {variant.title}",
        "# Write each answer after its key, e.g.  \"1.a\": 2*pi/4096  (quote answers that hold a ':' or '#').",
        *("# " + line for line in textwrap.wrap(conventions(variant.decimal_comma), 86)),
        f"student: {json.dumps(student or '')}",
        f"exam: {variant.exam_id}",
        f"variant: {variant.seed}",
        "answers:",
    ]
    lines += [f'  "{p.key}": ""' for p in variant.parts]
    return "\n".join(lines) + "\n"


def manifest_entry(g: GeneratedVariant, formats: Sequence[str] = ("md",)) -> dict[str, Any]:
    v = g.variant
    return {
        "name": g.name,
        "student": g.student.id if g.student else None,
        "student_name": g.student.name if g.student else None,
        "seed": v.seed,
        "sheet": f"sheets/{g.name}.{formats[0]}",
        "key": f"keys/{g.name}.{formats[0]}",
        "files": {fmt: {"sheet": f"sheets/{g.name}.{fmt}", "key": f"keys/{g.name}.{fmt}"} for fmt in formats},
        "submission": f"submissions/{g.name}.yaml",
        "points": v.points,
        "questions": [
            {
                "number": q.number, "template": q.template.id, "params": _jsonable(q.params),
                "parts": [{"key": p.key, "kind": p.kind, "points": p.points, "unit": p.unit,
                           "expected": _jsonable(p.expected)} for p in q.parts],
            }
            for q in v.questions
        ],
    }


def write_exam_folder(
    bank: Bank, exam: Exam, out: Path, *, secret: bytes, students: Sequence[Student] | None = None,
    variants: int | None = None, date: str, progress: Callable[[int, int], None] | None = None,
    formats: Sequence[str] = ("md",),
) -> list[GeneratedVariant]:
    """Generate one variant per student (or ``variants`` anonymous ones named
    ``variant-01``...) and write the folder. Seeds follow DESIGN.md contract 2.

    ``formats``: any of ``md``, ``tex`` and ``pdf`` (LaTeX compiled by pdflatex).
    """
    if (students is None) == (variants is None):
        raise ValueError("Expected either students or a number of variants")
    unknown = [f for f in formats if f not in ("md", "tex", "pdf")]
    if unknown or not formats:
        raise ValueError(f"Expected formats among md, tex, pdf, got {list(formats)}")
    people: list[tuple[str, Student | None]]
    if students is not None:
        people = [(s.id, s) for s in students]
    else:
        width = max(2, len(str(variants)))
        people = [(f"variant-{i:0{width}d}", None) for i in range(1, variants + 1)]
    generated, names = [], set()
    for i, (sid, student) in enumerate(people):
        seed = student_seed(secret, exam.id, sid)
        variant = bank.variant(exam, seed, student.id if student else None)
        name = _filename(sid)
        while name in names:
            name += "_"
        names.add(name)
        g = GeneratedVariant(name, student, variant)
        for fmt in formats:
            for folder, render in (("sheets", render_sheet), ("keys", render_key)):
                if fmt == "md":
                    write_atomic(out / folder / f"{name}.md", render(variant, date))
                    continue
                tex = render(variant, date, fmt="tex")
                if fmt == "tex":
                    write_atomic(out / folder / f"{name}.tex", tex)
                else:
                    write_bytes_atomic(out / folder / f"{name}.pdf", compile_pdf(tex))
        write_atomic(out / "submissions" / f"{name}.yaml", blank_submission(variant, student.id if student else None))
        generated.append(g)
        if progress:
            progress(i + 1, len(people))
    manifest = {
        "exam": exam.id, "title": exam.title, "date": date,
        "variants": [manifest_entry(g, formats) for g in generated],
    }
    write_atomic(out / "manifest.json", json.dumps(manifest, indent=2, sort_keys=False) + "\n")
    return generated
