"""The files a grading run leaves: the gradebook, one feedback file per student, and
the run file (:mod:`.runs`), each written atomically."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from grader.bank import Variant
from grader.files import write_atomic

from .grade import GradedSubmission
from .gradebook import gradebook_csv, part_columns
from .report import feedback_filenames, feedback_markdown
from .runs import RunRecord, run_json

__all__ = ["FEEDBACK_MARK", "clear_old_feedback", "write_outputs"]

FEEDBACK_MARK = ".rob1-feedback"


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


def write_outputs(graded: Sequence[GradedSubmission], *, title: str, reference: Variant, gradebook: Path,
                  feedback: Path, run: RunRecord, run_file: Path) -> None:
    """Write the feedback files, then the gradebook, then the run file (last, so that a
    run file never describes files that were not written)."""
    names = feedback_filenames([g.student for g in graded])
    clear_old_feedback(feedback, set(names.values()))
    for g in graded:
        write_atomic(feedback / names[g.student], feedback_markdown(g, title))
    write_atomic(gradebook, gradebook_csv(graded, part_columns(graded, reference)))
    write_atomic(run_file, run_json(run))
