"""What each ``rob1`` command does, as one library call: solve a template, generate an
exam folder, grade submissions into a gradebook, regrade a stored run, show a variant.

Each call checks its inputs before it writes anything, and raises :class:`InputError`
for an input it cannot use (a missing file, a malformed overrides file, a folder where
a file goes; its ``__cause__`` is the error of the module that found it), or
:class:`grader.bank.UnknownId` for an id the bank does not have. The pieces are the
modules that own the files: the exam secret (:mod:`grader.bank.seeds`), the exam
folder and its manifest (:mod:`grader.render.folder`), the gradebook, feedback folder
and run file (:mod:`grader.grading`). The command line parses arguments, calls one of
these, and presents the result (the reports' ``to_dict`` is its ``--json``). For
example (run in ``tests/test_workflow.py``, which shares one bank across tests)::

    bank = Bank.bundled()
    q = solve_template(bank, "absolute-encoder-reduction", fixed={"bits": "12", "eta": "100", "L": "0.5"})
    report = grade_exam(bank, "sample-midterm", ["midterm/submissions"], gradebook="midterm/gradebook.csv",
                        secret_file="midterm/exam.secret")
    print(report.summary.mean_percent, [str(p) for p in report.problems])
"""

from __future__ import annotations

import datetime as _dt
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from grader.bank import TOPICS, Bank, Exam, Question, Template, Variant, template_variant
from grader.bank.params import ConstraintError
from grader.bank.roster import RosterError, read_roster
from grader.bank.seeds import ensure_secret, load_secret
from grader.grading import (AppliedOverride, GradedSubmission, OutputPathError, OutputPaths, OverrideOutcome,
                            OverridesError, PartChange, Problem, RunFileError, RunRecord, Summary, TotalChange,
                            apply_overrides, check_output_paths, grade_batch, load_overrides, output_paths,
                            record_run, regrade, score_changes, submission_files, summarise, unreadable_answers,
                            write_outputs)
from grader.grading.gradebook import GRADEBOOK_FORMATS, absent_students
from grader import __version__
from grader.bank.keys import manifest_keys
from grader.render.folder import (MANIFEST, SHEET_FORMATS, GeneratedVariant, ManifestError, manifest_students,
                                  prepare_exam_folder, read_manifest_entries, variant_names,
                                  write_exam_folder)

__all__ = ["ExportedQuiz", "GeneratedExam", "GradingReport", "InputError", "RegradingReport", "export_exam",
           "generate_exam", "grade_exam",
           "regrade_run", "solve_template", "templates_of", "variant_of"]

Progress = Callable[[int, int], None]


class InputError(ValueError):
    """An input of a command that cannot be used; nothing was written."""


# -- list, solve, show ----------------------------------------------------------------

def templates_of(bank: Bank, topic: str | None = None) -> list[Template]:
    """The templates of the bank (of one topic), by topic, section and id."""
    if topic is not None and topic not in TOPICS:
        raise InputError(f"unknown topic '{topic}'; topics: {', '.join(TOPICS)}")
    return sorted((t for t in bank.templates.values() if topic is None or t.topic == topic),
                  key=lambda t: (t.topic, t.section, t.id))


def solve_template(bank: Bank, template_id: str, seed: int = 0, fixed: Mapping[str, str] | None = None) -> Question:
    """A template solved: the parameters ``fixed`` (as text, ``{"bits": "12"}``), the
    others drawn from ``seed``."""
    template = bank.template(template_id)
    values = {}
    for name, text in (fixed or {}).items():
        try:
            spec = template.param(name)
        except KeyError as exc:
            raise InputError(exc.args[0]) from exc
        try:
            values[name] = spec.coerce(text)
        except ValueError as exc:
            raise InputError(str(exc)) from exc
    try:
        return template_variant(template, seed, values)
    except (ValueError, ArithmeticError) as exc:
        raise InputError(f"these parameters have no answer: {exc}") from exc


def variant_of(bank: Bank, ref: str, seed: int = 0) -> Variant:
    """The variant ``seed`` of a template (as a one-question variant) or of an exam (by
    id, or the path of an exam file)."""
    if bank.has_template(ref):
        q = template_variant(bank.template(ref), seed)
        return Variant(ref, q.template.title, seed, (q,))
    return bank.variant(bank.exam(ref), seed)


# -- generate -------------------------------------------------------------------------

@dataclass(frozen=True)
class GeneratedExam:
    exam: Exam
    out: Path
    variants: list[GeneratedVariant]
    secret_file: Path
    secret_created: bool
    """the secret was created by this generation (keep it: grading needs it)"""
    kept: list[str] = field(default_factory=list)
    """files ``force`` left in the folder: rob1 did not write them, or they were changed since"""

    @property
    def manifest(self) -> Path:
        return self.out / MANIFEST

    @property
    def unfair(self) -> list[str]:
        """Questions that do not test what they should (their data were given, so the
        draw could not redraw them): ``"<variant> question <n>: <reason>"``."""
        return [f"{g.name} {reason}" for g in self.variants for reason in g.unfair]

    def to_dict(self) -> dict[str, Any]:
        return {"exam": self.exam.id, "out": str(self.out), "variants": len(self.variants),
                "secret": str(self.secret_file), "secret_created": self.secret_created,
                "manifest": str(self.manifest), "seeds": {g.name: g.seed for g in self.variants},
                "unfair": self.unfair, "kept": self.kept}


def generate_exam(bank: Bank, exam_ref: str | Path, out: str | Path, *, roster: str | Path | None = None,
                  variants: int | None = None, secret_file: str | Path | None = None, date: str | None = None,
                  force: bool = False, formats: Sequence[str] = ("md",),
                  progress: Progress | None = None, jobs: int | None = None) -> GeneratedExam:
    """Generate one variant per student of ``roster`` (a CSV file), or ``variants``
    anonymous ones, into the exam folder ``out`` (:mod:`grader.render.folder`).

    The secret is read from ``secret_file`` (default ``out/exam.secret``), or created
    there. An existing folder must be empty unless ``force``. ``date`` (default today)
    is printed on the sheets.
    """
    out = Path(out)
    if (variants is None) == (roster is None):
        raise InputError("give either a roster or a number of variants")
    unknown = [f for f in formats if f not in SHEET_FORMATS]
    if unknown or not formats:
        raise InputError(f"sheet formats are {', '.join(SHEET_FORMATS)}; got {', '.join(formats) or 'none'}")
    if "pdf" in formats:
        from grader.render.pdf import have_pdflatex

        if not have_pdflatex():
            raise InputError("pdf sheets need pdflatex (Debian: apt-get install texlive-latex-base "
                             "texlive-latex-recommended lmodern)")
    exam = bank.exam(exam_ref)
    students = None
    if roster is not None:
        if not Path(roster).is_file():
            raise InputError(f"no roster file at {roster}")
        try:
            students = read_roster(roster)
        except RosterError as exc:
            raise InputError(str(exc)) from exc
    secret_path = Path(secret_file) if secret_file is not None else out / "exam.secret"
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} is a file; give a folder for the exam")
    if secret_path.is_dir():
        raise InputError(f"the secret file {secret_path} is a folder; give a file")
    try:
        if secret_path.exists():
            load_secret(secret_path)  # a secret that cannot be used fails before the folder is touched
        kept = prepare_exam_folder(out, force=force, names=[n for n, _, _ in variant_names(students, variants)])
        secret, created = ensure_secret(secret_path)
    except ValueError as exc:  # FolderNotEmpty, ExamFolderError, a secret too short
        raise InputError(str(exc)) from exc
    try:
        generated = write_exam_folder(bank, exam, out, secret=secret, students=students, variants=variants,
                                      date=date or _dt.date.today().isoformat(), progress=progress, formats=formats,
                                      jobs=jobs)
    except ConstraintError as exc:  # data an exam fixes leave no draw that meets a constraint
        raise InputError(f"the exam's data cannot be used: {exc}") from exc
    return GeneratedExam(exam, out, generated, secret_path, created, kept)


@dataclass(frozen=True)
class ExportedQuiz:
    """What :func:`export_exam` wrote."""

    exam: Exam
    out: Path
    format: str
    file: Path
    seeds: dict[str, int]
    secret_file: Path
    secret_created: bool
    by_question: bool = True
    """one LMS question per exam question (in a category per exam question), else per variant"""

    @property
    def manifest(self) -> Path:
        return self.out / MANIFEST

    def to_dict(self) -> dict[str, Any]:
        """``rob1 export --json``."""
        return {"exam": self.exam.id, "format": self.format, "out": str(self.out), "file": str(self.file),
                "manifest": str(self.manifest), "variants": len(self.seeds), "seeds": self.seeds,
                "secret": str(self.secret_file), "secret_created": self.secret_created,
                "questions": "question" if self.by_question else "variant"}


def export_exam(bank: Bank, exam_ref: str | Path, out: str | Path, *, fmt: str, variants: int,
                secret_file: str | Path | None = None, date: str | None = None, force: bool = False,
                progress: Progress | None = None, jobs: int | None = None, by_question: bool = True) -> ExportedQuiz:
    """Export ``variants`` variants of an exam for an LMS (``fmt``: ``moodle`` or
    ``qti``) into the folder ``out``, with the manifest ``rob1 grade`` reads the LMS's
    responses report with (:mod:`grader.render.export`): one LMS question per exam
    question of each variant, in a category per exam question (``by_question``), or one
    per whole variant. The secret is read from
    ``secret_file`` (default ``out/exam.secret``), or created there. An existing folder
    must be empty unless ``force`` (which replaces the quiz file and the manifest).
    ``jobs``: worker processes (:func:`grader.render.export.write_export`)."""
    from grader.render.export import EXPORT_FORMATS, write_export

    if fmt not in EXPORT_FORMATS:
        raise InputError(f"export formats are {', '.join(EXPORT_FORMATS)}; got {fmt!r}")
    if not 1 <= variants <= 5000:
        raise InputError(f"--variants must be between 1 and 5000, got {variants}")
    exam = bank.exam(exam_ref)
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out} is a file; give a folder for the export")
    secret_path = Path(secret_file) if secret_file is not None else out / "exam.secret"
    if secret_path.is_dir():
        raise InputError(f"the secret file {secret_path} is a folder; give a file")
    if out.is_dir() and not force and any(p.name != secret_path.name for p in out.iterdir()):
        raise InputError(f"{out} exists and is not empty; choose another folder, or replace its quiz file and "
                         "manifest (--force)")
    if (out / MANIFEST).is_file():
        try:
            header, _ = read_manifest_entries(out / MANIFEST)
        except ManifestError:
            header = {}
        if "export" not in header:  # a paper exam's manifest: its keys grade the paper submissions
            raise InputError(f"{out / MANIFEST} is not the manifest of an export (rob1 generate wrote it, or it "
                             "cannot be read); export into another folder")
    try:
        if secret_path.exists():
            load_secret(secret_path)
        out.mkdir(parents=True, exist_ok=True)
        secret, created = ensure_secret(secret_path)
    except ValueError as exc:
        raise InputError(str(exc)) from exc
    try:
        written = write_export(bank, exam, out, secret=secret, variants=variants, fmt=fmt,
                               date=date or _dt.date.today().isoformat(), progress=progress, jobs=jobs,
                               by_question=by_question)
    except ConstraintError as exc:
        raise InputError(f"the exam's data cannot be used: {exc}") from exc
    return ExportedQuiz(exam, out, fmt, written.file, written.seeds, secret_path, created, by_question)


# -- grade ----------------------------------------------------------------------------

def _read_overrides(path: str | Path | None) -> list:
    if path is None:
        return []
    try:
        return load_overrides(path)
    except OverridesError as exc:
        raise InputError(f"overrides: {exc}") from exc


def _decide(graded: Sequence[GradedSubmission], decisions: list) -> OverrideOutcome:
    try:
        return apply_overrides(graded, decisions)
    except OverridesError as exc:  # more points than a part is worth: nothing is written
        raise InputError(f"overrides: {exc}") from exc


def _checked(paths: OutputPaths) -> OutputPaths:
    try:
        check_output_paths(paths)
    except OutputPathError as exc:
        raise InputError(str(exc)) from exc
    return paths


def _problems_data(problems: Sequence[Problem]) -> list[dict]:
    return [p.to_dict() for p in problems]


@dataclass(frozen=True)
class GradingReport:
    """What :func:`grade_exam` graded and wrote."""

    exam: Exam
    files: list[Path]
    paths: OutputPaths
    outcome: OverrideOutcome
    """the graded submissions (after the instructor's decisions), the decisions applied and unmatched"""
    problems: list[Problem]
    """every file that could not be graded or had problems, and every decision that matched nothing"""
    summary: Summary
    overrides: Path | None = None
    variants: dict[str, Any] = field(default_factory=dict)
    """how the variants graded against were had (:attr:`grader.grading.BatchResult.variants`),
    and ``keys_unused``: why the manifest's answer keys could not be used, if so"""
    absent: list[dict[str, str]] = field(default_factory=list)
    """students of the roster without a graded submission: ``{"student", "name", "status"}``"""

    @property
    def graded(self) -> list[GradedSubmission]:
        return self.outcome.graded

    @property
    def applied(self) -> list[AppliedOverride]:
        return self.outcome.applied

    def to_dict(self) -> dict[str, Any]:
        """``rob1 grade --json``."""
        return {
            "exam": self.exam.id, "gradebook": str(self.paths.gradebook), "feedback": str(self.paths.feedback),
            "run": str(self.paths.run_file), "files": len(self.files),
            "graded": [g.to_dict() for g in self.graded], "problems": _problems_data(self.problems),
            "unreadable": [u.to_dict() for u in unreadable_answers(self.graded)],
            "overrides": self.outcome.to_dict(self.overrides), "summary": self.summary.to_dict(),
            "variants": self.variants, "absent": self.absent,
        }


def grade_exam(bank: Bank, exam_ref: str | Path, paths: Sequence[str | Path], *, gradebook: str | Path,
               feedback: str | Path | None = None, secret_file: str | Path | None = None,
               manifest: str | Path | None = None, overrides: str | Path | None = None, jobs: int | None = None,
               progress: Progress | None = None, use_keys: bool = True,
               gradebook_format: str = "rob1") -> GradingReport:
    """Grade the submission files among ``paths`` (folders searched recursively) and
    write the gradebook, a feedback file per student (default folder beside the
    gradebook) and the run file (for :func:`regrade_run`).

    With ``secret_file`` each student's variant is derived from the secret; with the
    exam's ``manifest`` (default: the one beside the secret file, if any) a student not
    on it is a problem and is not graded. ``overrides`` is the instructor's decisions
    file. A bad submission never stops the batch: it is one of the report's problems.
    ``jobs`` worker processes grade (default: one per core when the batch is large
    enough for them to pay, measured on its first files: :func:`grader.pool.ordered_map`);
    the result is the same. With the manifest's
    answer keys (when they are of this exam, its secret and this version of rob1) the
    variants are not solved again; ``use_keys=False`` solves every one from the bank
    (after a fix to a solver: the gradebook is the same when nothing changed).

    With a manifest of named students, the gradebook has a row for every one of them:
    those with no gradable file are ``absent`` (or ``not graded`` when their files had
    problems), and :attr:`GradingReport.absent` lists them. ``gradebook_format``:
    ``rob1`` (every part), or ``moodle`` / ``canvas`` (one grade per student, as those
    LMSs import it: :func:`grader.grading.gradebook.lms_gradebook_csv`).
    """
    if gradebook_format not in GRADEBOOK_FORMATS:
        raise InputError(f"gradebook formats are {', '.join(GRADEBOOK_FORMATS)}; got {gradebook_format!r}")
    decisions = _read_overrides(overrides)  # first: a malformed file fails at once
    exam = bank.exam(exam_ref)
    missing = [str(p) for p in paths if not Path(p).exists()]
    if missing:
        raise InputError(f"no such file or folder: {', '.join(missing)}")
    secret = None
    if secret_file is not None:
        secret_file = Path(secret_file)
        if not secret_file.is_file():
            raise InputError(f"no secret file at {secret_file}")
        try:
            secret = load_secret(secret_file)
        except ValueError as exc:
            raise InputError(str(exc)) from exc
    outputs = _checked(output_paths(gradebook, feedback))
    if manifest is None and secret_file is not None and (secret_file.parent / MANIFEST).is_file():
        manifest = secret_file.parent / MANIFEST
    roster, keys, keys_unused, entries = None, None, None, None
    if manifest is not None:
        try:
            header, entries = read_manifest_entries(Path(manifest))
            roster = manifest_students({"variants": entries})
        except ManifestError as exc:
            raise InputError(str(exc)) from exc
        if use_keys:
            keys, keys_unused = manifest_keys({**header, "variants": entries}, exam, secret, __version__)
    files = all_files = submission_files(paths)
    reports = [f for f in files if f.suffix.lower() == ".csv"]  # an LMS's responses report, given by name
    lms = _lms_submissions(reports, exam, entries, secret is not None)
    files = [f for f in files if f.suffix.lower() != ".csv"]
    result = grade_batch(bank, exam, files, secret, jobs=jobs, progress=progress, roster=roster, keys=keys,
                         submissions=lms.submissions)
    result.problems[:0] = lms.problems
    decided = _decide(result.graded, decisions)
    graded_ids = {g.student for g in decided.graded}
    ungraded = sorted({p.student for p in result.problems if p.student in (roster or {}) and p.student not in graded_ids})
    run = record_run(decided.graded, exam=exam, exam_ref=exam_ref, bank=bank, gradebook=outputs.gradebook,
                     feedback=outputs.feedback, secret_file=secret_file, manifest=manifest, overrides=overrides,
                     gradebook_format=gradebook_format, roster=roster, ungraded=ungraded)
    write_outputs(decided.graded, title=exam.title, reference=bank.part_keys(exam, 0),
                  gradebook=outputs.gradebook, feedback=outputs.feedback, run=run, run_file=outputs.run_file)
    return GradingReport(exam, all_files, outputs, decided, result.problems + decided.unmatched,
                         summarise(decided.graded), Path(overrides) if overrides is not None else None,
                         {**result.variants, "keys_unused": keys_unused},
                         absent_students(decided.graded, roster, ungraded))


def _lms_submissions(reports: Sequence[Path], exam: Exam, entries: list[str] | None, secret: bool):
    """The attempts of Moodle responses reports, as submissions (:mod:`grader.grading.lms`)."""
    from grader.grading.lms import LmsReport, layouts_of, read_moodle_responses

    out = LmsReport([], [])
    if not reports:
        return out
    if secret:
        raise InputError(f"{reports[0]} is read as an LMS responses report: its variants were drawn by the LMS, not "
                         "derived from the secret; grade it without --secret-file, with --manifest EXPORT/manifest.json")
    layouts = layouts_of(entries) if entries is not None else {}
    if not layouts:
        raise InputError(f"{reports[0]} is read as an LMS responses report, which needs the manifest of "
                         "'rob1 export' (--manifest EXPORT/manifest.json)")
    for report in reports:
        read = read_moodle_responses(report, exam.id, layouts, exam.decimal_comma)
        out.submissions += read.submissions
        out.problems += read.problems
    return out


# -- regrade --------------------------------------------------------------------------

@dataclass(frozen=True)
class RegradingReport:
    """What :func:`regrade_run` graded again, and what changed. When ``failures`` is not
    empty nothing was written (and nothing was compared)."""

    exam: Exam
    bank: Bank
    paths: OutputPaths
    outcome: OverrideOutcome
    changes: list[PartChange] = field(default_factory=list)
    totals: list[TotalChange] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)
    failures: list[Problem] = field(default_factory=list)
    """stored submissions that could not be graded again"""
    overrides: Path | None = None

    @property
    def graded(self) -> list[GradedSubmission]:
        return self.outcome.graded

    def to_dict(self) -> dict[str, Any]:
        """``rob1 regrade --json``."""
        return {
            "exam": self.exam.id, "bank": str(self.bank.root), "gradebook": str(self.paths.gradebook),
            "feedback": str(self.paths.feedback), "run": str(self.paths.run_file), "students": len(self.graded),
            "changes": [c.to_dict() for c in self.changes], "totals": [t.to_dict() for t in self.totals],
            "problems": _problems_data(self.problems),
            "unreadable": [u.to_dict() for u in unreadable_answers(self.graded)],
            "overrides": self.outcome.to_dict(self.overrides),
            **({"failures": _problems_data(self.failures)} if self.failures else {}),
        }


def regrade_run(run: RunRecord, bank: Bank, *, run_file: str | Path, overrides: str | Path | None = None,
                out: str | Path | None = None) -> RegradingReport:
    """Grade the stored ``run`` (read from ``run_file``) again against ``bank``, apply the
    instructor's decisions (``overrides``, default: the run's own overrides file, read
    again), and rewrite the gradebook, feedback and run file; or write new ones beside
    the gradebook ``out``."""
    if overrides is None and run.overrides is not None:
        overrides = Path(run.overrides)
    decisions = _read_overrides(overrides)
    exam = bank.exam(run.exam_ref)
    if out is not None:
        outputs = output_paths(out)
    else:
        outputs = output_paths(run.gradebook, run.feedback, run_file)
    _checked(outputs)
    try:
        result = regrade(run, bank, exam)
    except RunFileError as exc:
        raise InputError(str(exc)) from exc
    overrides = Path(overrides) if overrides is not None else None
    if result.failures:
        return RegradingReport(exam, bank, outputs, OverrideOutcome(result.graded), failures=result.failures,
                               overrides=overrides)
    decided = _decide(result.graded, decisions)
    new_run = record_run(decided.graded, exam=exam, exam_ref=run.exam_ref, bank=bank, gradebook=outputs.gradebook,
                         feedback=outputs.feedback, secret_file=run.secret_file, manifest=run.manifest,
                         overrides=overrides, gradebook_format=run.gradebook_format, roster=run.roster,
                         ungraded=run.ungraded)
    changes, totals = score_changes(run, decided.graded)
    write_outputs(decided.graded, title=exam.title, reference=bank.part_keys(exam, 0),
                  gradebook=outputs.gradebook, feedback=outputs.feedback, run=new_run, run_file=outputs.run_file)
    return RegradingReport(exam, bank, outputs, decided, changes, totals, result.notes + decided.unmatched,
                           overrides=overrides)

