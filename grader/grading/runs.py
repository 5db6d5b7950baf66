"""Stored grading runs, so that a batch can be regraded after a tolerance change, an
instructor's decision or a fix, and the scores that changed can be named.

``rob1 grade`` writes a run file next to its gradebook (``grades.csv`` ->
``grades.run.json``). It is JSON::

    {
      "rob1_run": 1,                          format version
      "exam": "sample-midterm",               exam id
      "exam_ref": "sample-midterm",           as given to rob1 grade (an exam .yaml is stored as an absolute path)
      "bank": "/abs/exercise_bank",           the bank graded against
      "secret_file": "/abs/exam.secret",      or null (the path only: never the secret)
      "manifest": "/abs/manifest.json",       or null
      "overrides": "/abs/overrides.yaml",     or null
      "gradebook": "/abs/grades.csv",
      "gradebook_format": "rob1",             or moodle, canvas (optional; rob1 when absent)
      "feedback": "/abs/grades-feedback",
      "roster": {"s001": "Ada Lovelace"},     the manifest's students, id -> name, or null (optional)
      "ungraded": ["s007"],                   students of the roster whose files could not be graded (optional)
      "submissions": [{
        "student": "s001", "exam": "sample-midterm", "seed": 149514531797921,
        "file": "/abs/subs/s001.yaml",
        "answers": {"1.a": "2*pi/2048"},      every answer exactly as typed (strings)
        "notes": [],                          what reading the file noted (unknown fields)
        "questions": [[2, 8812]],             (optional) questions taken from other variants (an LMS quiz by question)
        "total": 45, "max": 45,
        "parts": {"1.a": {"points": 2, "earned": 2, "automatic": 2, "override": null,
                          "mistake": null, "unreadable": false}}
      }]
    }

``earned`` is after the instructor's decision (``override``: points, accept, note),
``automatic`` before it. ``mistake`` is the feedback of the predicted mistake the
answer matched (null: none), ``unreadable`` whether the student wrote something that
could not be read; run files written before rob1 recorded them lack both fields, and
read back with None (unknown) there (``rob1 regrade`` writes them).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from grader.bank import Bank, Exam, Variant

from .grade import GradedSubmission, Problem, grade_submission, mixed_variant
from .gradebook import GRADEBOOK_FORMATS
from .submission import Submission

__all__ = ["FORMAT_VERSION", "PartChange", "RegradeResult", "RunEntry", "RunFileError", "RunRecord", "TotalChange",
           "load_run", "record_run", "regrade", "run_json", "run_path", "score_changes", "stored_exam_ref"]

FORMAT_VERSION = 1
MAX_RUN_BYTES = 200_000_000


class RunFileError(ValueError):
    """A run file that cannot be used; the message says what is wrong with it."""


@dataclass(frozen=True)
class PartRecord:
    points: float
    earned: float
    automatic: float
    override: dict | None = None
    """the decision applied: {"points", "accept", "note"}"""
    mistake: str | None = None
    """the feedback of the predicted mistake the answer matched (None: none, or not recorded)"""
    unreadable: bool | None = None
    """the answer could not be read (None: not recorded, a run file of an older rob1)"""


@dataclass(frozen=True)
class RunEntry:
    """One graded submission of a run: enough to grade it again."""

    student: str
    exam: str
    seed: int
    file: str | None
    answers: dict[str, str]
    notes: tuple[str, ...] = ()
    parts: dict[str, PartRecord] = field(default_factory=dict)
    questions: tuple[tuple[int, int], ...] = ()
    """(question number, seed) of questions drawn from other variants (an LMS quiz by question)"""

    @property
    def total(self) -> float:
        return round(sum(p.earned for p in self.parts.values()), 4)

    @property
    def max_points(self) -> float:
        return round(sum(p.points for p in self.parts.values()), 4)

    def submission(self) -> Submission:
        """The submission as it was read, to grade again."""
        return Submission(self.student, self.exam, dict(self.answers), self.seed,
                          Path(self.file) if self.file else None, self.notes, questions=self.questions)


@dataclass(frozen=True)
class RunRecord:
    """A grading run: what was graded, against what, and the points given."""

    exam: str
    exam_ref: str
    bank: str
    gradebook: str
    feedback: str
    submissions: tuple[RunEntry, ...]
    secret_file: str | None = None
    manifest: str | None = None
    overrides: str | None = None
    gradebook_format: str = "rob1"
    roster: dict[str, str] | None = None
    """the exam's students (id -> name) when the manifest gave them: each gets a row"""
    ungraded: tuple[str, ...] = ()
    """students of the roster who handed in files that could not be graded"""


def run_path(gradebook: str | Path) -> Path:
    """Where the run of a gradebook is stored: ``grades.csv`` -> ``grades.run.json``."""
    gradebook = Path(gradebook)
    return gradebook.with_name(gradebook.stem + ".run.json")


def stored_exam_ref(ref: str | Path) -> str:
    """The exam reference to store: an exam file as an absolute path (so that the run can
    be regraded from another folder), an exam id as it is."""
    path = Path(ref)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        return str(path.resolve())
    return str(ref)


def _abs(path: str | Path | None) -> str | None:
    return None if path is None else str(Path(path).resolve())


def _decision(part) -> dict | None:
    o = part.override
    return None if o is None else {"points": o.points, "accept": o.accept, "note": o.note}


def _entry(g: GradedSubmission) -> RunEntry:
    sub = g.submission
    answers = dict(sub.answers) if sub is not None else {p.key: p.answer for p in g.parts if p.answer is not None}
    notes = tuple(sub.notes) if sub is not None else ()
    parts = {p.key: PartRecord(p.points, p.earned, p.earned if p.override is None else (p.automatic or 0.0),
                               _decision(p), p.mistake, p.unreadable) for p in g.parts}
    return RunEntry(g.student, g.exam, g.seed, _abs(g.path), answers, notes, parts,
                    tuple(sub.questions) if sub is not None else ())


def record_run(graded: Sequence[GradedSubmission], *, exam: Exam, exam_ref: str | Path, bank: Bank,
               gradebook: str | Path, feedback: str | Path, secret_file: str | Path | None = None,
               manifest: str | Path | None = None, overrides: str | Path | None = None,
               gradebook_format: str = "rob1", roster: dict[str, str] | None = None,
               ungraded: Sequence[str] = ()) -> RunRecord:
    """The record of a grading run (``graded`` after any overrides)."""
    return RunRecord(exam.id, stored_exam_ref(exam_ref), _abs(bank.root), _abs(gradebook), _abs(feedback),
                     tuple(_entry(g) for g in sorted(graded, key=lambda g: g.student)),
                     _abs(secret_file), _abs(manifest), _abs(overrides), gradebook_format,
                     dict(roster) if roster else None, tuple(sorted(set(ungraded))))


def run_json(run: RunRecord) -> str:
    """The run file's text (see the module docstring): the header indented, then one
    line of compact JSON per submission (an indented file needs Python's slow JSON
    encoder: 5 s for 5,000 students, against 0.3 s)."""
    head = {
        "rob1_run": FORMAT_VERSION, "exam": run.exam, "exam_ref": run.exam_ref, "bank": run.bank,
        "secret_file": run.secret_file, "manifest": run.manifest, "overrides": run.overrides,
        "gradebook": run.gradebook, "gradebook_format": run.gradebook_format, "feedback": run.feedback,
        "roster": run.roster, "ungraded": list(run.ungraded), "submissions": [],
    }
    lines = [json.dumps({
        "student": e.student, "exam": e.exam, "seed": e.seed, "file": e.file, "answers": e.answers,
        "notes": list(e.notes), "total": e.total, "max": e.max_points,
        "parts": {k: {"points": p.points, "earned": p.earned, "automatic": p.automatic, "override": p.override,
                      "mistake": p.mistake, "unreadable": p.unreadable}
                  for k, p in e.parts.items()},
        **({"questions": [list(q) for q in e.questions]} if e.questions else {}),
    }, ensure_ascii=False) for e in run.submissions]
    text = json.dumps(head, indent=1, ensure_ascii=False)
    body = "[\n  " + ",\n  ".join(lines) + "\n ]" if lines else "[]"
    return text[:text.rindex("[")] + body + "\n}\n"


# -- reading -------------------------------------------------------------------------

def load_run(path: str | Path) -> RunRecord:
    """Read a run file written by ``rob1 grade`` or ``rob1 regrade``, checked."""
    path = Path(path)
    if not path.is_file():
        raise RunFileError(f"no run file at {path} (rob1 grade writes <gradebook>.run.json beside the gradebook)")
    try:
        if path.stat().st_size > MAX_RUN_BYTES:
            raise RunFileError(f"{path}: larger than {MAX_RUN_BYTES:,} bytes; not a run file")
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise RunFileError(f"cannot read the run file {path} ({exc})") from None
    except json.JSONDecodeError as exc:
        raise RunFileError(f"{path} is not a run file: not valid JSON (line {exc.lineno}: {exc.msg})") from None
    try:
        return _record(data)
    except (KeyError, TypeError, ValueError) as exc:
        what = f"the field {exc.args[0]!r} is missing" if isinstance(exc, KeyError) else str(exc)
        raise RunFileError(f"{path} is not a usable run file: {what}") from None


def _check(value: Any, kind: type | tuple[type, ...], what: str, optional: bool = False) -> Any:
    if value is None and optional:
        return None
    if not isinstance(value, kind) or isinstance(value, bool) and kind is not bool:
        raise ValueError(f"'{what}' has the wrong type")
    return value


def _record(data: Any) -> RunRecord:
    _check(data, dict, "the file")
    if data.get("rob1_run") != FORMAT_VERSION:
        raise ValueError(f"format version {data.get('rob1_run')!r}, this rob1 reads version {FORMAT_VERSION}")
    text = {k: _check(data[k], str, k) for k in ("exam", "exam_ref", "bank", "gradebook", "feedback")}
    optional = {k: _check(data.get(k), str, k, optional=True) for k in ("secret_file", "manifest", "overrides")}
    entries = tuple(_run_entry(e, i) for i, e in enumerate(_check(data["submissions"], list, "submissions")))
    fmt = _check(data.get("gradebook_format", "rob1"), str, "gradebook_format")
    if fmt not in GRADEBOOK_FORMATS:
        raise ValueError(f"'gradebook_format' is {fmt!r}, not one of {', '.join(GRADEBOOK_FORMATS)}")
    roster = _check(data.get("roster"), dict, "roster", optional=True)
    for k, v in (roster or {}).items():
        _check(v, str, f"roster.{k}")
    ungraded = tuple(_check(s, str, "ungraded") for s in _check(data.get("ungraded", []), list, "ungraded"))
    return RunRecord(**text, submissions=entries, **optional, gradebook_format=fmt, roster=roster, ungraded=ungraded)


def _run_entry(e: Any, i: int) -> RunEntry:
    where = f"submissions[{i}]"
    _check(e, dict, where)
    answers = _check(e["answers"], dict, f"{where}.answers")
    for k, v in answers.items():
        _check(v, str, f"{where}.answers.{k}")
    parts = {}
    for k, p in _check(e["parts"], dict, f"{where}.parts").items():
        _check(p, dict, f"{where}.parts.{k}")
        nums = [float(_check(p[n], (int, float), f"{where}.parts.{k}.{n}")) for n in ("points", "earned", "automatic")]
        parts[k] = PartRecord(*nums, _check(p.get("override"), dict, f"{where}.parts.{k}.override", optional=True),
                              _check(p.get("mistake"), str, f"{where}.parts.{k}.mistake", optional=True),
                              _check(p.get("unreadable"), bool, f"{where}.parts.{k}.unreadable", optional=True))
    notes = tuple(_check(n, str, f"{where}.notes") for n in _check(e.get("notes", []), list, f"{where}.notes"))
    questions = []
    for q in _check(e.get("questions", []), list, f"{where}.questions"):
        pair = _check(q, list, f"{where}.questions")
        if len(pair) != 2:
            raise ValueError(f"'{where}.questions' must hold [question number, seed] pairs")
        questions.append((_check(pair[0], int, f"{where}.questions"), _check(pair[1], int, f"{where}.questions")))
    return RunEntry(_check(e["student"], str, f"{where}.student"), _check(e["exam"], str, f"{where}.exam"),
                    _check(e["seed"], int, f"{where}.seed"), _check(e.get("file"), str, f"{where}.file", True),
                    dict(answers), notes, parts, tuple(questions))


# -- regrading -----------------------------------------------------------------------

@dataclass
class RegradeResult:
    graded: list[GradedSubmission] = field(default_factory=list)
    """every stored submission graded again (before overrides)"""
    failures: list[Problem] = field(default_factory=list)
    """stored submissions that could not be graded again"""
    notes: list[Problem] = field(default_factory=list)
    """what grading noted on the submissions (unreadable answers, unknown or missing part keys), as in a batch"""


def regrade(run: RunRecord, bank: Bank, exam: Exam) -> RegradeResult:
    """Grade every submission of ``run`` again: its variant rebuilt from the current bank
    by seed, and its stored answers graded by :func:`grade_submission`."""
    if exam.id != run.exam:
        raise RunFileError(f"the run is of exam '{run.exam}', not '{exam.id}'")
    variants: dict[int, Variant] = {}
    result = RegradeResult()
    for entry in run.submissions:
        try:
            def variant_of(seed: int) -> Variant:
                if seed not in variants:
                    variants[seed] = bank.variant(exam, seed, render=False)
                return variants[seed]

            g = grade_submission(entry.submission(), mixed_variant(variant_of, entry.seed, entry.questions))
        except Exception as exc:  # noqa: BLE001 -- reported with the student, never a traceback mid-run
            result.failures.append(Problem(Path(entry.file) if entry.file else None,
                                           f"cannot be graded again ({type(exc).__name__}: {exc})", entry.student))
            continue
        result.graded.append(g)
        result.notes.extend(Problem(g.path, note, g.student) for note in g.notes)
    return result


@dataclass(frozen=True)
class PartChange:
    student: str
    part: str
    old: float | None
    """None: the part is new (the bank changed the variant's parts)"""
    new: float | None
    """None: the part is gone"""
    why: str
    """"override" (an instructor's decision was added, changed or removed), "regraded" (the
    automatic grading gave other points), or both"""
    note: str = ""

    def to_dict(self) -> dict:
        return {"student": self.student, "part": self.part, "old": self.old, "new": self.new, "why": self.why,
                "note": self.note}


@dataclass(frozen=True)
class TotalChange:
    student: str
    old: float
    new: float
    old_max: float
    new_max: float

    def to_dict(self) -> dict:
        return {"student": self.student, "old": self.old, "new": self.new, "old_max": self.old_max,
                "new_max": self.new_max}


def _differ(a: float | None, b: float | None) -> bool:
    return (a is None) != (b is None) or (a is not None and b is not None and abs(a - b) > 1e-9)


def _earned(p: PartRecord | None) -> float | None:
    return None if p is None else p.earned


def _why(old: PartRecord | None, new: PartRecord | None) -> str:
    if old is None or new is None:
        return "regraded"
    reasons = []
    if old.override != new.override:
        reasons.append("override")
    if _differ(old.automatic, new.automatic) or _differ(old.points, new.points):
        reasons.append("regraded")
    return " + ".join(reasons) or "regraded"


def score_changes(old: RunRecord, new: Sequence[GradedSubmission]) -> tuple[list[PartChange], list[TotalChange]]:
    """The parts whose points differ between a stored run and its regrading (after
    overrides), and the totals that changed, by student then part."""
    before = {e.student: e for e in old.submissions}
    parts: list[PartChange] = []
    totals: list[TotalChange] = []
    for g in sorted(new, key=lambda g: g.student):
        entry = _entry(g)
        was = before.get(g.student)
        old_parts = was.parts if was else {}
        for key in list(entry.parts) + [k for k in old_parts if k not in entry.parts]:
            o, n = old_parts.get(key), entry.parts.get(key)
            if _differ(_earned(o), _earned(n)):
                note = (n.override or {}).get("note", "") if n else ""
                parts.append(PartChange(g.student, key, _earned(o), _earned(n), _why(o, n), note))
        old_total = was.total if was else 0.0
        old_max = was.max_points if was else 0.0
        if _differ(old_total, entry.total) or _differ(old_max, entry.max_points):
            totals.append(TotalChange(g.student, old_total, entry.total, old_max, entry.max_points))
    return parts, totals
