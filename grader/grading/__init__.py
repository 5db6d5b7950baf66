"""Grading: submission files in, verdicts per part and gradebooks out; instructor
overrides, and stored runs that can be regraded."""

from .grade import BatchResult, GradedSubmission, PartResult, Problem, grade_batch, grade_submission, submission_files
from .gradebook import gradebook_csv, part_columns, write_atomic
from .outputs import (OutputPathError, OutputPaths, check_output_paths, feedback_folder, output_paths,
                      write_outputs)
from .overrides import AppliedOverride, Override, OverrideOutcome, OverridesError, apply_overrides, load_overrides
from .report import (Summary, UnreadableAnswer, feedback_filenames, feedback_markdown, summarise,
                     unreadable_answers)
from .runs import (PartChange, RunFileError, RunRecord, TotalChange, load_run, record_run, regrade, run_path,
                   score_changes)
from .submission import Submission, SubmissionError, load_submission, parse_submission

__all__ = [
    "BatchResult", "GradedSubmission", "PartResult", "Problem", "Submission", "SubmissionError",
    "grade_batch", "grade_submission", "gradebook_csv", "part_columns", "load_submission", "parse_submission",
    "submission_files", "write_atomic", "Summary", "feedback_filenames", "feedback_markdown", "summarise",
    "UnreadableAnswer", "unreadable_answers", "write_outputs",
    "OutputPathError", "OutputPaths", "check_output_paths", "feedback_folder", "output_paths",
    "AppliedOverride", "Override", "OverrideOutcome", "OverridesError", "apply_overrides", "load_overrides",
    "PartChange", "RunFileError", "RunRecord", "TotalChange", "load_run", "record_run", "regrade", "run_path",
    "score_changes",
]
