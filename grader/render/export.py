"""An LMS export folder: the quiz file an LMS imports, and the manifest grading reads.

::

    OUT/
      <exam>-moodle.xml      import in Moodle (Question bank > Import > Moodle XML format)
      <exam>-qti.zip         or: import in Canvas, Blackboard, ILIAS... (IMS QTI 2.1 package)
      manifest.json          keep: seeds, answer keys, and each variant's LMS inputs (``lms``)
      exam.secret            keep: the exam secret, when it was created here

The variants are anonymous, ``variant-01``..., seeded from the exam secret as
``rob1 generate --variants`` seeds them (the same secret and count give the same
variants as a paper exam). ``by_question`` (the default of ``rob1 export``) makes one
LMS question of each exam question of each variant, in one category per exam
question, as R/exams does: a quiz of one random question per category gives each
student a mix of variants, which grading puts together again from the question tags
of the responses report. Otherwise each LMS question is a whole variant. The manifest
has the layout of :mod:`.folder`'s, so that ``rob1 grade`` takes its answer keys; each entry adds ``lms``, the inputs of the
variant's LMS question in order (:func:`.lms.lms_layout`).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from grader import __version__
from grader.bank import Bank, Exam, student_seed
from grader.bank.keys import KEY_FORMAT
from grader.files import write_atomic, write_bytes_atomic

from .folder import MANIFEST, manifest_entry
from .lms import lms_layout

__all__ = ["EXPORT_FORMATS", "ExportedExam", "export_file_name", "write_export"]

EXPORT_FORMATS = ("moodle", "qti")
"""``moodle``: Moodle XML; ``qti``: an IMS QTI 2.1 content package (zip)"""


@dataclass(frozen=True)
class ExportedExam:
    """What :func:`write_export` wrote."""

    file: Path
    manifest: Path
    seeds: dict[str, int]
    """variant name -> seed"""


def export_file_name(exam_id: str, fmt: str) -> str:
    """The quiz file's name in the export folder.

    >>> export_file_name("sample-midterm", "moodle"), export_file_name("sample-midterm", "qti")
    ('sample-midterm-moodle.xml', 'sample-midterm-qti.zip')
    """
    return f"{exam_id}-moodle.xml" if fmt == "moodle" else f"{exam_id}-qti.zip"


def _manifest_text(header: dict, lines: list[str]) -> str:
    """The manifest in :mod:`.folder`'s layout: the header indented, one variant a line."""
    head = json.dumps({**header, "variants": []}, indent=2)
    head = head[:head.rindex("[") + 1]
    if not lines:
        return head + "]\n}\n"
    return head + ",".join("\n    " + line for line in lines) + "\n  ]\n}\n"


def write_export(bank: Bank, exam: Exam, out: Path, *, secret: bytes, variants: int, fmt: str, date: str,
                 progress: Callable[[int, int], None] | None = None, jobs: int | None = None,
                 by_question: bool = True) -> ExportedExam:
    """Draw ``variants`` anonymous variants of ``exam`` and write the LMS file of format
    ``fmt`` (:data:`EXPORT_FORMATS`) and the manifest into ``out`` (see the module
    docstring). ``jobs`` worker processes draw and render the variants (None: when the
    first ones show that they pay, :func:`grader.pool.ordered_map`); the files are the
    same whatever their number. Both files are written atomically, the manifest last."""
    from grader.pool import ordered_map

    if fmt not in EXPORT_FORMATS:
        raise ValueError(f"Expected a format among {', '.join(EXPORT_FORMATS)}, got {fmt!r}")
    width = max(2, len(str(variants)))
    names = [f"variant-{i:0{width}d}" for i in range(1, variants + 1)]
    pieces, lines, seeds = [], [], {}
    job = _Export(bank, exam, secret, fmt, by_question)
    for name, seed, line, piece in ordered_map(_export_one, names, state=job, jobs=jobs):
        seeds[name] = seed
        lines.append(line)
        pieces.extend(piece)  # (question number or None, the Moodle question or QTI item)
        if progress:
            progress(len(seeds), variants)
    out.mkdir(parents=True, exist_ok=True)
    path = out / export_file_name(exam.id, fmt)
    if fmt == "moodle":
        from .moodle import moodle_file

        if by_question:
            groups: dict[int, list[str]] = {}
            for number, text in pieces:
                groups.setdefault(number, []).append(text)
            write_atomic(path, moodle_file(exam.id, exam.title, dict(sorted(groups.items()))))
        else:
            write_atomic(path, moodle_file(exam.id, exam.title, [text for _, text in pieces]))
    else:
        from .qti import qti_zip

        write_bytes_atomic(path, qti_zip(exam.id, exam.title, [item for _, item in pieces]))
    header = {"exam": exam.id, "title": exam.title, "date": date, "rob1": __version__, "key_format": KEY_FORMAT,
              "exam_digest": exam.digest, "export": fmt, "lms_questions": "question" if by_question else "variant"}
    write_atomic(out / MANIFEST, _manifest_text(header, lines))
    return ExportedExam(path, out / MANIFEST, seeds)


@dataclass(frozen=True)
class _Export:
    bank: Bank
    exam: Exam
    secret: bytes
    fmt: str
    by_question: bool = True


def _export_one(job: _Export, name: str) -> tuple[str, int, str, list[tuple[int | None, Any]]]:
    """One variant drawn: its name, seed, manifest line, and its Moodle questions (XML
    text) or QTI items (identifier, XML text, files), one per exam question or one for
    the whole variant, each with its question number (None: the whole variant), in a
    worker when there are several."""
    seed = student_seed(job.secret, job.exam.id, name)
    variant = job.bank.variant(job.exam, seed)
    entry = manifest_entry(name, None, variant)
    for gone in ("sheet", "key", "files", "submission"):  # no paper files are written
        entry.pop(gone, None)
    entry["lms"] = lms_layout(variant)
    numbers: list[int | None] = [q.number for q in variant.questions] if job.by_question else [None]
    pieces: list[tuple[int | None, Any]] = []
    for number in numbers:
        if job.fmt == "moodle":
            from .moodle import moodle_question

            pieces.append((number, moodle_question(variant, question=number)))
        else:
            from .qti import item_identifier, qti_item

            pieces.append((number, (item_identifier(job.exam.id, seed, number), *qti_item(variant, question=number))))
    return name, seed, json.dumps(entry, separators=(",", ":")), pieces
