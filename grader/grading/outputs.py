"""The files a grading run leaves: the gradebook, one feedback file per student, and
the run file (:mod:`.runs`), each written atomically."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from grader.files import sync_all, write_atomic

from .grade import GradedSubmission
from .gradebook import gradebook_csv, lms_gradebook_csv, part_columns
from .report import feedback_filenames, feedback_markdown
from .runs import RunRecord, run_json, run_path

__all__ = ["FEEDBACK_MARK", "OutputPathError", "OutputPaths", "check_output_paths", "clear_old_feedback",
           "feedback_folder", "output_paths", "write_outputs"]

FEEDBACK_MARK = ".rob1-feedback"


class OutputPathError(ValueError):
    """An output of a grading run cannot be written where it was asked for (checked
    before grading, so that nothing is graded in vain)."""


@dataclass(frozen=True)
class OutputPaths:
    """Where a grading run writes: the gradebook, the feedback folder, the run file."""

    gradebook: Path
    feedback: Path
    run_file: Path


def feedback_folder(gradebook: str | Path) -> Path:
    """The default feedback folder of a gradebook, beside it: ``grades.csv`` -> ``grades-feedback/``.

    >>> feedback_folder("out/grades.csv").as_posix()
    'out/grades-feedback'
    """
    gradebook = Path(gradebook)
    return gradebook.with_name(gradebook.stem + "-feedback")


def output_paths(gradebook: str | Path, feedback: str | Path | None = None,
                 run_file: str | Path | None = None) -> OutputPaths:
    """The outputs of a run writing ``gradebook``: the feedback folder and the run file
    beside it unless given (:func:`feedback_folder`, :func:`~grader.grading.runs.run_path`)."""
    gradebook = Path(gradebook)
    return OutputPaths(gradebook, Path(feedback) if feedback is not None else feedback_folder(gradebook),
                       Path(run_file) if run_file is not None else run_path(gradebook))


def _check_file(path: Path, what: str) -> None:
    if path.is_dir():
        raise OutputPathError(f"the {what} {path} is a folder; give a file name")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputPathError(f"the {what} {path} cannot be written: {parent} is a file, not a folder")
            break


def check_output_paths(paths: OutputPaths) -> None:
    """Raise :class:`OutputPathError` when an output cannot be written: a folder where
    the gradebook or the run file goes, a file where the feedback folder goes, or a file
    where a folder above them would have to be."""
    _check_file(paths.gradebook, "gradebook")
    _check_file(paths.run_file, "run file")
    if paths.feedback.exists() and not paths.feedback.is_dir():
        raise OutputPathError(f"the feedback folder {paths.feedback} is a file; give a folder")
    _check_file(paths.feedback / "x", "feedback folder")


def clear_old_feedback(folder: Path, keep: set[str]) -> None:
    """Remove feedback files a previous grading run left (only in a folder rob1 made
    for feedback, marked by a hidden file), so the folder matches this gradebook."""
    mark = folder / FEEDBACK_MARK
    if folder.is_dir() and mark.is_file():
        for old in folder.glob("*.md"):
            if old.name not in keep:
                old.unlink()
    folder.mkdir(parents=True, exist_ok=True)
    if not any(p for p in folder.iterdir() if p.name != FEEDBACK_MARK) or mark.is_file():
        mark.write_text("feedback files written by rob1 grade; files here not from the last run are removed\n")


def write_outputs(graded: Sequence[GradedSubmission], *, title: str, reference: Sequence[str], gradebook: Path,
                  feedback: Path, run: RunRecord, run_file: Path) -> None:
    """Write the feedback files, then the gradebook (in the run's gradebook format, with
    a row for each student of its roster), then the run file (last, so that a run file
    never describes files that were not written). Each file is replaced atomically and
    is private (grades are personal); the feedback files are synced to disk together,
    before the gradebook."""
    names = feedback_filenames([g.student for g in graded])
    clear_old_feedback(feedback, set(names.values()))
    for g in graded:
        write_atomic(feedback / names[g.student], feedback_markdown(g, title), durable=False)
    sync_all()
    if run.gradebook_format == "rob1":
        book = gradebook_csv(graded, part_columns(graded, reference), run.roster, run.ungraded)
    else:
        book = lms_gradebook_csv(graded, run.gradebook_format, title=title, roster=run.roster)
    write_atomic(gradebook, book)
    write_atomic(run_file, run_json(run))
