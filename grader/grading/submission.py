"""Submission files (DESIGN.md, contract 3), read defensively.

A submission is YAML or JSON with ``student``, ``exam``, optionally ``variant`` (the
seed) and ``answers``: part key -> the student's answer. Answers are kept as the exact
text the student wrote: YAML scalars are not converted (``1:30`` stays ``1:30`` rather
than becoming 90, ``yes`` stays ``yes``), and JSON numbers keep their digits.
"""

from __future__ import annotations

import codecs
import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from grader.bank.yamlsafe import SafeLoader

__all__ = ["MAX_SUBMISSION_BYTES", "Submission", "SubmissionError", "decode_text", "load_submission", "parse_submission"]

MAX_SUBMISSION_BYTES = 256_000
MAX_ANSWERS = 500
_FIELDS = {"student", "exam", "variant", "answers", "submitted"}
_SEED = re.compile(r"^\d{1,20}$")
_YAML_NULLS = {"", "~", "null", "Null", "NULL"}


class SubmissionError(ValueError):
    """A submission file that cannot be graded; the message says why and how to fix it."""


@dataclass(frozen=True, slots=True)
class Submission:
    student: str
    exam: str
    answers: dict[str, str]
    variant: int | None = None
    path: Path | None = None
    notes: tuple[str, ...] = field(default=())
    """things worth telling the instructor that did not stop grading"""
    submitted: float | None = None
    """when it was handed in, as the file says (``submitted:``, ISO 8601; a time without
    a zone is taken as UTC), in seconds since 1970; None when it does not say"""
    questions: tuple[tuple[int, int], ...] = ()
    """(question number, seed) of each question that comes from another variant than
    ``variant``'s (an LMS quiz drawing each exam question from its own category); empty:
    every question is ``variant``'s"""


def _decode(raw: bytes) -> str:
    boms = ((codecs.BOM_UTF8, "utf-8-sig"), (codecs.BOM_UTF32_LE, "utf-32"), (codecs.BOM_UTF32_BE, "utf-32"),
            (codecs.BOM_UTF16_LE, "utf-16"), (codecs.BOM_UTF16_BE, "utf-16"))  # UTF-32 first: its BOM starts like UTF-16's
    for bom, encoding in boms:
        if raw.startswith(bom):
            try:
                return raw.decode(encoding)
            except UnicodeDecodeError:
                raise SubmissionError(f"the file starts like {encoding.upper()} text but is not; save it as UTF-8") from None
    if b"\x00" in raw:
        raise SubmissionError("the file contains NUL bytes (binary, or UTF-16/UTF-32 without a byte-order mark); "
                              "save it as UTF-8 text")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SubmissionError(
            f"the file is not UTF-8 text (byte {exc.start} cannot be read); save it as UTF-8"
        ) from None


def decode_text(raw: bytes) -> str:
    """The text of a file students or an LMS wrote: UTF-8 (with or without a byte-order
    mark), or UTF-16/32 with one; :class:`SubmissionError` saying how to save it otherwise.

    >>> decode_text(b"\\xef\\xbb\\xbfstudent: s1")
    'student: s1'
    """
    return _decode(raw)


def _raw_yaml(node: yaml.Node, depth: int = 0, seen: set[int] | None = None, source: str = "") -> Any:
    """YAML nodes to Python with every scalar kept as its text.

    Below the answers mapping (depth 2 and more), a list or mapping is kept as the
    exact text the student wrote (``{0, pi}`` unquoted is a YAML mapping, but it is the
    set the student meant). Aliases are refused: the composer shares aliased nodes, so a few lines of
    ``&a``/``*a`` could otherwise expand into billions of values.
    """
    seen = set() if seen is None else seen
    if depth > 20:
        raise SubmissionError("the file is nested too deeply")
    if id(node) in seen:
        raise SubmissionError("YAML aliases (& and *) are not allowed in submissions; write each answer out")
    seen.add(id(node))
    if isinstance(node, yaml.ScalarNode):
        if not node.style and node.value in _YAML_NULLS:  # plain (style None, or "" from libyaml): ~ is no student, not the id "~"
            return None
        return node.value
    if depth >= 2 and source and isinstance(node, (yaml.SequenceNode, yaml.MappingNode)):
        return " ".join(source[node.start_mark.index:node.end_mark.index].split())
    if isinstance(node, yaml.SequenceNode):
        return [_raw_yaml(n, depth + 1, seen, source) for n in node.value]
    if isinstance(node, yaml.MappingNode):
        out: dict[str, Any] = {}
        for k, v in node.value:
            if not isinstance(k, yaml.ScalarNode):
                raise SubmissionError(f"line {k.start_mark.line + 1}: a key must be plain text")
            if k.value in out:
                raise SubmissionError(f"line {k.start_mark.line + 1}: the key '{k.value}' appears twice; keep one")
            out[k.value] = _raw_yaml(v, depth + 1, seen, source)
        return out
    raise SubmissionError("the file holds YAML this tool does not read (aliases or tags)")


def _load_yaml(text: str) -> Any:
    try:
        loader = SafeLoader(text)
        try:
            node = loader.get_single_node()
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or "it cannot be read"
        if "nesting depth" in problem:  # libyaml's own limit (the C loader)
            raise SubmissionError("the file is nested too deeply") from None
        raise SubmissionError(f"not valid YAML ({where}{problem})") from None
    except RecursionError:
        raise SubmissionError("the file is nested too deeply") from None
    if node is None:
        raise SubmissionError("the file is empty")
    try:
        return _raw_yaml(node, source=text)
    except RecursionError:
        raise SubmissionError("the file is nested too deeply") from None


def _load_json(text: str) -> Any:
    def pairs(items):
        out = {}
        for k, v in items:
            if k in out:
                raise SubmissionError(f"the key '{k}' appears twice; keep one")
            out[k] = v
        return out

    def constant(name):
        raise SubmissionError(f"'{name}' is not valid JSON; write it as a string")

    try:
        return json.loads(text, parse_float=str, parse_int=str, parse_constant=constant, object_pairs_hook=pairs)
    except json.JSONDecodeError as exc:
        raise SubmissionError(f"not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})") from None
    except RecursionError:
        raise SubmissionError("the file is nested too deeply") from None


def _text(value: Any, what: str) -> str:
    if isinstance(value, bool):  # JSON true/false
        return "true" if value else "false"
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    if isinstance(value, list):
        return "[" + ", ".join(_text(v, what) for v in value) + "]"
    raise SubmissionError(f"{what} must be a single value or a list, not a mapping")


def parse_submission(text: str, fmt: str, path: Path | None = None) -> Submission:
    """Read a submission from text (``fmt`` is ``"yaml"`` or ``"json"``)."""
    if not text.strip():
        raise SubmissionError("the file is empty")
    data = _load_json(text) if fmt == "json" else _load_yaml(text)
    if not isinstance(data, dict):
        raise SubmissionError("the file must hold a mapping with student, exam and answers")
    notes = []
    unknown = sorted(set(data) - _FIELDS)
    if unknown:
        notes.append(f"unknown field(s) {', '.join(unknown)} ignored; the fields are student, exam, variant, answers "
                     "and submitted")
    for required in ("student", "exam", "answers"):
        if required not in data:
            raise SubmissionError(f"the field '{required}' is missing")
    for required in ("student", "exam"):
        if data[required] is None:
            raise SubmissionError(f"the field '{required}' is empty; write the {required} id")
    if not isinstance(data["student"], str) or not isinstance(data["exam"], str):
        raise SubmissionError("the fields 'student' and 'exam' must each be one piece of text")
    student = _text(data["student"], "student").strip()
    exam = _text(data["exam"], "exam").strip()
    if not student:
        raise SubmissionError("the field 'student' is empty; write the student id")
    if len(student) > 100 or not student.isprintable():
        raise SubmissionError("the student id must be at most 100 printable characters")
    variant = None
    raw_variant = data.get("variant")
    if raw_variant not in (None, ""):
        seed = _text(raw_variant, "variant").strip()
        if not _SEED.match(seed):
            raise SubmissionError(f"the variant must be the number printed on the sheet, got {seed[:40]!r}")
        variant = int(seed)
    raw_answers = data["answers"]
    if raw_answers in (None, ""):
        raw_answers = {}
    if not isinstance(raw_answers, dict):
        raise SubmissionError("'answers' must map part keys (like 1.a) to answers")
    if len(raw_answers) > MAX_ANSWERS:
        raise SubmissionError(f"'answers' has {len(raw_answers)} entries; at most {MAX_ANSWERS} are read")
    answers: dict[str, str] = {}
    try:
        for k, v in raw_answers.items():
            key = str(k).strip()
            if key in answers:
                raise SubmissionError(f"the part key '{key}' appears twice (once with extra spaces); keep one")
            answers[key] = _text(v, f"the answer to {key}")
    except RecursionError:
        raise SubmissionError("an answer is nested too deeply") from None
    submitted = _submitted(data.get("submitted"), notes)
    return Submission(student, exam, answers, variant, path, tuple(notes), submitted)


def _submitted(value: Any, notes: list[str]) -> float | None:
    """The ``submitted`` field as seconds since 1970, or None (absent, blank, or not a
    date and time that can be read: then a note says so, and the file's modification
    time decides, as for a file without the field)."""
    import datetime as dt

    if value in (None, ""):
        return None
    try:
        text = _text(value, "submitted").strip()
        when = dt.datetime.fromisoformat(text[:40])
        if when.tzinfo is None:
            when = when.replace(tzinfo=dt.timezone.utc)
        stamp = when.timestamp()
        dt.datetime.fromtimestamp(stamp, dt.timezone.utc)  # a time that can be shown again (years 1 to 9999 in UTC)
    except (ValueError, OverflowError, OSError, SubmissionError):
        notes.append(f"'submitted' ({str(value)[:40]!r}) is not a date and time like 2027-01-20T10:15:00Z: the "
                     "file's modification time is used")
        return None
    return stamp


def load_submission(path: str | Path) -> Submission:
    """Read a ``.yaml``, ``.yml`` or ``.json`` submission file, or raise
    :class:`SubmissionError` saying what is wrong with it."""
    path = Path(path)
    fmt = {".yaml": "yaml", ".yml": "yaml", ".json": "json"}.get(path.suffix.lower())
    if fmt is None and not path.is_symlink():
        raise SubmissionError("submissions are .yaml, .yml or .json files")
    try:
        if path.is_symlink():  # never followed: a folder of submissions cannot reach outside itself
            try:
                target = f" to {path.readlink()}"
            except OSError:
                target = ""
            what = "folder" if path.is_dir() else "file"
            raise SubmissionError(f"the path is a symbolic link{target}; rob1 does not follow links: copy the {what} "
                                  "itself here, or name the one it points to")
        if not path.exists():
            raise SubmissionError("the file does not exist")
        if not path.is_file():  # a pipe, a device, a dangling link: never opened (a pipe would block)
            raise SubmissionError("the path is not a regular file; submissions are plain files")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))  # a link put in its place since: refused
        with os.fdopen(fd, "rb") as f:
            raw = f.read(MAX_SUBMISSION_BYTES + 1)  # never more than the limit, whatever stat says
        if len(raw) > MAX_SUBMISSION_BYTES:
            raise SubmissionError(f"the file is larger than {MAX_SUBMISSION_BYTES:,} bytes, the limit for a submission")
    except OSError as exc:
        raise SubmissionError(f"the file cannot be read ({exc.strerror or exc})") from None
    return parse_submission(_decode(raw), fmt, path)
