"""An exam folder: everything an instructor prints, hands out and keeps.

::

    OUT/
      sheets/<name>.md|.tex|.pdf  hand out: one problem sheet per student or variant
      sheets/<name>-q<n>-<figure>.svg|.pdf   the figures of the statements, beside the
                                  Markdown (SVG) or LaTeX (PDF) sheets; a PDF sheet has them inside
      submissions/<name>.yaml     hand out: the answer file to fill in, keys pre-filled
      keys/<name>.md|.tex|.pdf    keep: answer keys with worked solutions
      keys/<name>-q<n>-<figure>.svg|.pdf     the figures of the keys (statements' and answers')
      manifest.json           keep: student, seed, parameters, expected answers
      exam.secret             keep: the exam secret, when it was created here

The same inputs (exam, students, secret, date) give the same files, byte for byte.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tempfile
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from grader.answers.syntax import conventions
from grader.bank import Bank, Exam, Variant, student_seed
from grader.bank.roster import Student
from grader import __version__
from grader.bank.keys import KEY_FORMAT, answer_key
from grader.files import PRIVATE, PUBLIC, sync_all, write_bytes_atomic
from grader.pool import ordered_map

from . import FIGURE_FILE_TYPES, SheetFigure, render_key, render_sheet, sheet_figures
from .data import jsonable
from .pdf import compile_pdf

__all__ = ["MANIFEST", "SHEET_FORMATS", "ExamFolderError", "FolderNotEmpty", "GeneratedVariant", "ManifestError",
           "blank_submission", "manifest_entry", "manifest_students", "prepare_exam_folder", "read_manifest",
           "read_manifest_entries",
           "variant_names", "write_exam_folder"]

MANIFEST = "manifest.json"
"""the manifest's name in an exam folder"""
SHEET_FORMATS = ("md", "tex", "pdf")
"""the formats sheets and keys can be written in (pdf: LaTeX compiled by pdflatex)"""
HANDED_OUT = ("sheets", "keys", "submissions")
"""the folders a generation writes (and ``force`` replaces)"""


class ExamFolderError(ValueError):
    """The exam folder cannot be written where it was asked for."""


class FolderNotEmpty(ExamFolderError):
    """The exam folder exists with files in it, and replacing them was not asked for."""

    def __init__(self, path: Path):
        super().__init__(f"{path} exists and is not empty; choose another folder, or replace its sheets, keys and "
                         "submissions (force)")
        self.path = path


class ManifestError(ValueError):
    """A manifest that cannot be read; the message names the file."""


@dataclass(frozen=True)
class GeneratedVariant:
    """What a generation tells of each variant it wrote (the variant itself is in the
    files and the manifest: a class of a thousand is never held in memory)."""

    name: str
    student: Student | None
    seed: int
    unfair: tuple[str, ...] = ()
    """``"question <n> (<template>): <reason>"`` for each question that does not test what
    it should (its data were given, so no fair draw was possible)"""


def _filename(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("._") or "student"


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


def manifest_entry(name: str, student: Student | None, v: Variant, formats: Sequence[str] = ("md",)) -> dict[str, Any]:
    """The manifest's record of one variant: its files, and per question the template,
    the parameters, the parts with their expected answers (JSON types, for people and
    scripts) and the exact answer key grading reads (:mod:`grader.bank.keys`)."""
    return {
        "name": name,
        "student": student.id if student else None,
        "student_name": student.name if student else None,
        "seed": v.seed,
        "sheet": f"sheets/{name}.{formats[0]}",
        "key": f"keys/{name}.{formats[0]}",
        "files": {fmt: {"sheet": f"sheets/{name}.{fmt}", "key": f"keys/{name}.{fmt}",
                        **({"figures": [f"{folder}/{f.file}" for folder, key in (("sheets", False), ("keys", True))
                                        for f in sheet_figures(v, key, fmt, f"{name}-")]}
                           if fmt in FIGURE_FILE_TYPES else {})}
                  for fmt in formats},
        "submission": f"submissions/{name}.yaml",
        "points": v.points,
        "questions": [
            {
                "number": q.number, "template": q.template.id, "params": jsonable(q.params),
                "parts": [{"key": p.key, "kind": p.kind, "points": p.points, "unit": p.unit,
                           "expected": jsonable(p.expected)} for p in q.parts],
                "key": answer_key(q),
            }
            for q in v.questions
        ],
    }


def prepare_exam_folder(out: Path, *, force: bool = False, names: Collection[str] = ()) -> list[str]:
    """Make ``out`` ready for a generation that writes the variants ``names``: created if
    need be; an existing folder must be empty, unless ``force``.

    ``force`` removes the files an earlier generation wrote in ``sheets/``, ``keys/`` and
    ``submissions/`` and nobody changed since (the manifest records each file's SHA-256),
    and the temporary files a killed run left there; nothing else. Returns the files
    kept (paths in the folder): files rob1 did not write, or that were changed (a
    filled-in submission). When one of them is where this generation would write (a
    file of one of ``names``) nothing is touched and :class:`ExamFolderError` says which.
    The manifest is rewritten; the secret and any other file are kept.

    Raises :class:`FolderNotEmpty`, or :class:`ExamFolderError` when ``out`` is a file.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ExamFolderError(f"{out} is a file; give a folder for the exam")
    kept: list[str] = []
    if out.exists() and any(out.iterdir()):
        if not force:
            raise FolderNotEmpty(out)
        ours = _written_before(out)
        remove = []
        for sub in HANDED_OUT:
            for f in sorted((out / sub).rglob("*")):
                if f.is_dir() and not f.is_symlink():
                    continue
                rel = f.relative_to(out).as_posix()
                if _leftover(f) or _unchanged(f, rel, ours):
                    remove.append(f)
                else:
                    kept.append(rel)
        remove += [f for f in out.glob(f".{MANIFEST}.*.tmp") if _leftover(f)]  # a killed generation's, read above
        kept.sort()
        clash = [rel for rel in kept if _would_write(rel, names)]
        if clash:
            shown = ", ".join(clash[:5]) + (f" and {len(clash) - 5} more" if len(clash) > 5 else "")
            why = ("" if ours else " (there is no readable manifest.json saying which files an earlier generation "
                   "wrote)")
            raise ExamFolderError(
                f"{out}: --force replaces only the files an earlier generation wrote and nobody changed since, and "
                f"these were not written by rob1 or were changed after (a filled-in submission?){why}: {shown}; "
                "move them out of the folder, or delete them yourself, then generate again")
        for f in remove:
            f.unlink()
    out.mkdir(parents=True, exist_ok=True)
    return kept


def _would_write(rel: str, names: Collection[str]) -> bool:
    """Whether a generation of the variants ``names`` writes the file ``rel`` (a path in
    the exam folder): ``<folder>/<name>.<ext>`` or a figure ``<folder>/<name>-q<n>-...``.

    >>> _would_write("sheets/s1.md", ["s1"]), _would_write("sheets/s1-q2-arm.svg", ["s1"])
    (True, True)
    >>> _would_write("sheets/old/s1.md", ["s1"]), _would_write("submissions/s1-b.yaml", ["s1"])
    (False, False)
    """
    folder, _, file = rel.partition("/")
    if folder not in HANDED_OUT or "/" in file:
        return False
    for name in names:
        if file.startswith(name + ".") and "." not in file[len(name) + 1:]:
            return True
        if re.fullmatch(re.escape(name) + r"-q\d+-.+", file):
            return True
    return False


def _written_before(out: Path) -> dict[str, str]:
    """The files the folder's manifest says rob1 wrote, with their SHA-256; also those
    of a generation killed before its manifest was complete (its temporary manifest,
    read entry by entry). Empty when there is none that can be read."""
    ours: dict[str, str] = {}
    for path in [out / MANIFEST, *sorted(out.glob(f".{MANIFEST}.*.tmp"))]:
        try:
            with path.open(encoding="utf-8") as f:
                lines = list(f)
        except OSError:
            continue
        for line in lines:
            text = line.strip().rstrip(",")
            if not (text.startswith("{") and text.endswith("}")):
                continue
            try:
                entry = json.loads(text)
                if isinstance(entry, dict) and isinstance(entry.get("written"), dict):
                    ours.update({str(k): str(v) for k, v in entry["written"].items()})
            except ValueError:
                continue  # an entry that cannot be read (cut off by a kill) names no file: its files are kept
    return ours


def _unchanged(f: Path, rel: str, ours: dict[str, str]) -> bool:
    """``f`` is a regular file an earlier generation wrote, as it wrote it (its SHA-256
    is the one recorded; a manifest from before digests were recorded proves nothing,
    and its files are kept)."""
    if rel not in ours or f.is_symlink() or not f.is_file():
        return False
    digest = ours[rel]
    h = hashlib.sha256()
    with f.open("rb") as data:
        for block in iter(lambda: data.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest() == digest


def _leftover(f: Path) -> bool:
    """A temporary file of :func:`grader.files.write_bytes_atomic` that a killed run left."""
    return f.is_file() and not f.is_symlink() and re.fullmatch(r"\..+\.[a-z0-9_]{8}\.tmp", f.name) is not None


def read_manifest(path: Path) -> dict[str, Any]:
    """The manifest :func:`write_exam_folder` wrote (see the module docstring), checked
    to have its list of variants; :class:`ManifestError` otherwise."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if not isinstance(data, dict) or not isinstance(data["variants"], list):
            raise TypeError("expected an object with a list of variants")
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ManifestError(f"cannot read the manifest {path}: {exc}") from None
    return data


def read_manifest_entries(path: Path) -> tuple[dict[str, Any], list[str]]:
    """The manifest's header (everything but the variants) and each variant's entry as
    its JSON text, without holding the whole manifest as Python objects: a class of ten
    thousand is 30 MB of text, and ten times that parsed. A manifest of rob1's layout
    (one entry a line) is read line by line; any other is parsed whole.
    :class:`ManifestError` when it cannot be read."""
    try:
        with Path(path).open(encoding="utf-8") as f:
            head: list[str] = []
            for line in f:
                head.append(line)
                if line.rstrip().endswith('"variants": ['):
                    break
            else:
                return _entries_of(read_manifest(path))
            texts = []
            for line in f:
                text = line.strip()
                if text in ("]", "]}", "}", ""):
                    continue
                texts.append(text[:-1] if text.endswith(",") else text)
        header = json.loads("".join(head) + "]}")
        if not all(t.startswith("{") and t.endswith("}") for t in texts):
            return _entries_of(read_manifest(path))
        return header, texts
    except (OSError, ValueError) as exc:
        raise ManifestError(f"cannot read the manifest {path}: {exc}") from None


def _entries_of(data: dict[str, Any]) -> tuple[dict[str, Any], list[str]]:
    header = {k: v for k, v in data.items() if k != "variants"}
    return header, [json.dumps(v) for v in data["variants"]]


def manifest_students(manifest: Path | dict[str, Any]) -> dict[str, str] | None:
    """The students of a generated exam, from its manifest (a file, or one read by
    :func:`read_manifest`): id -> name ("" when the roster gave none), in the roster's
    order; None for an exam of anonymous variants (no roster to check submissions
    against).

    >>> manifest_students({"variants": [{"student": "s1", "student_name": "Ada"}, {"student": None}]})
    {'s1': 'Ada'}
    """
    path = manifest if isinstance(manifest, Path) else "the manifest"
    try:
        data = read_manifest(manifest) if isinstance(manifest, Path) else manifest
        variants = data["variants"]
        if any(isinstance(v, str) for v in variants):  # entries as text (read_manifest_entries)
            variants = [json.loads(v) for v in variants]
        students = {v["student"]: str(v.get("student_name") or "") for v in variants if v.get("student")}
    except (KeyError, TypeError, AttributeError, ValueError) as exc:
        raise ManifestError(f"cannot read the manifest {path}: {exc}") from None
    return students or None


def variant_names(students: Sequence[Student] | None, variants: int | None) -> list[tuple[str, str, Student | None]]:
    """(file name, seed id, student) of each variant a generation writes: a student's
    id made a safe file name (``_`` appended until it is unique), or ``variant-01``...

    >>> [n for n, _, _ in variant_names([Student("a/b"), Student("a:b")], None)]
    ['a_b', 'a_b_']
    >>> variant_names(None, 2)
    [('variant-01', 'variant-01', None), ('variant-02', 'variant-02', None)]
    """
    people: list[tuple[str, Student | None]]
    if students is not None:
        people = [(s.id, s) for s in students]
    else:
        width = max(2, len(str(variants)))
        people = [(f"variant-{i:0{width}d}", None) for i in range(1, (variants or 0) + 1)]
    named, names = [], set()
    for sid, student in people:
        name = _filename(sid)
        while name in names:
            name += "_"
        names.add(name)
        named.append((name, sid, student))
    return named


def write_exam_folder(
    bank: Bank, exam: Exam, out: Path, *, secret: bytes, students: Sequence[Student] | None = None,
    variants: int | None = None, date: str, progress: Callable[[int, int], None] | None = None,
    formats: Sequence[str] = ("md",), jobs: int | None = None,
) -> list[GeneratedVariant]:
    """Generate one variant per student (or ``variants`` anonymous ones named
    ``variant-01``...) and write the folder. Seeds follow DESIGN.md contract 2.

    ``formats``: any of ``md``, ``tex`` and ``pdf`` (LaTeX compiled by pdflatex).
    ``jobs`` worker processes draw and write the variants (None: one per core when the
    first variants, timed, show that they pay: :func:`grader.pool.ordered_map`); the
    files are the same whatever their number. Variants are written as they are made and not kept: the
    memory a generation needs does not grow with the class.
    """
    if (students is None) == (variants is None):
        raise ValueError("Expected either students or a number of variants")
    unknown = [f for f in formats if f not in SHEET_FORMATS]
    if unknown or not formats:
        raise ValueError(f"Expected formats among {', '.join(SHEET_FORMATS)}, got {list(formats)}")
    named = variant_names(students, variants)
    header = {"exam": exam.id, "title": exam.title, "date": date, "rob1": __version__, "key_format": KEY_FORMAT,
              "exam_digest": exam.digest}
    job = _Generation(bank, exam, out, secret, date, tuple(formats))
    generated = []
    with _ManifestWriter(out / MANIFEST, header) as manifest:
        for g, line in ordered_map(_generate_one, named, state=job, jobs=jobs, chunk=2):
            manifest.add_line(line)
            generated.append(g)
            if progress:
                progress(len(generated), len(named))
        sync_all()  # the sheets, keys and submissions durable before the manifest that lists them
    return generated


@dataclass(frozen=True)
class _Generation:
    bank: Bank
    exam: Exam
    out: Path
    secret: bytes
    date: str
    formats: tuple[str, ...]


def _generate_one(job: _Generation, item: tuple[str, str, Student | None]) -> tuple[GeneratedVariant, str]:
    """One variant drawn, its files written, and its manifest line (in a worker process
    when generation runs in several)."""
    name, sid, student = item
    seed = student_seed(job.secret, job.exam.id, sid)
    variant = job.bank.variant(job.exam, seed, student.id if student else None)
    written = _write_variant(job.out, name, student, variant, job.date, job.formats)
    line = json.dumps({**manifest_entry(name, student, variant, job.formats), "written": written},
                      separators=(",", ":"))
    unfair = tuple(f"question {q.number} ({q.template.id}): {reason}" for q in variant.questions for reason in q.unfair)
    return GeneratedVariant(name, student, seed, unfair), line


def _write_variant(out: Path, name: str, student: Student | None, variant: Variant, date: str,
                   formats: Sequence[str]) -> dict[str, str]:
    """The sheet, key, figures and blank submission of one variant; returns the SHA-256
    of each file written, by its path in the folder (the manifest records them, so that
    a later ``force`` removes only files rob1 wrote and nobody changed since).

    Hand-outs (sheets, their figures, the blank submission) are readable by others
    (:data:`~grader.files.PUBLIC`); keys and their figures are private."""
    drawn: dict[tuple[int, str, str], bytes] = {}  # a statement's figure is drawn once for sheet and key
    written: dict[str, str] = {}

    def draw(f: SheetFigure) -> bytes:
        at = (f.question, f.figure.name, f.file.rsplit(".", 1)[1])
        if at not in drawn:
            drawn[at] = f.draw()
        return drawn[at]

    def put(rel: str, data: bytes, public: bool) -> None:
        write_bytes_atomic(out / rel, data, durable=False, mode=PUBLIC if public else PRIVATE)
        written[rel] = hashlib.sha256(data).hexdigest()

    prefix = f"{name}-"
    person = student.name if student else ""
    for fmt in formats:
        for folder, render, key in (("sheets", render_sheet, False), ("keys", render_key, True)):
            source = "md" if fmt == "md" else "tex"
            text = render(variant, date, fmt=source, figure_prefix=prefix, student_name=person)
            figures = sheet_figures(variant, key, source, prefix)
            if fmt == "pdf":
                put(f"{folder}/{name}.pdf", compile_pdf(text, files={f.file: draw(f) for f in figures}, date=date),
                    not key)
                continue
            put(f"{folder}/{name}.{fmt}", text.encode("utf-8"), not key)
            for f in figures:
                put(f"{folder}/{f.file}", draw(f), not key)
    put(f"submissions/{name}.yaml", blank_submission(variant, student.id if student else None).encode("utf-8"), True)
    return written


class _ManifestWriter:
    """The manifest written as the variants are made, one entry at a time, into a
    temporary file renamed into place at the end (a generation that stops half-way
    leaves no manifest, or the previous one). A generation that fails or is killed
    leaves the temporary file (hidden, ``.manifest.json.*.tmp``): it records the files
    written so far, which a later ``force`` may then remove (:func:`prepare_exam_folder`
    reads it, then deletes it). Each entry is flushed as it is added, so that a kill
    loses at most the variants in progress. The header is indented; each variant is
    one line of compact JSON (a final's entry with its answer keys is about 17 kB on one
    line, 40 kB indented), so that ``grep s00042 manifest.json`` finds a student's."""

    def __init__(self, path: Path, header: dict[str, Any]):
        self.path, self.header, self.count = path, header, 0

    def __enter__(self) -> _ManifestWriter:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, self.tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=".tmp", dir=self.path.parent)
        self.file = os.fdopen(fd, "w", encoding="utf-8")
        head = json.dumps({**self.header, "variants": []}, indent=2)
        self.file.write(head[:head.rindex("[") + 1])
        return self

    def add_line(self, text: str) -> None:
        """One variant's entry, as compact JSON text."""
        self.file.write(("," if self.count else "") + "\n    " + text)
        self.file.flush()
        self.count += 1

    def __exit__(self, kind, exc, tb) -> None:
        try:
            if kind is None:
                self.file.write("\n  ]\n}\n" if self.count else "]\n}\n")
                self.file.flush()
                os.fsync(self.file.fileno())
            self.file.close()
            if kind is None:
                os.replace(self.tmp, self.path)
        except BaseException:
            Path(self.tmp).unlink(missing_ok=True)
            raise
