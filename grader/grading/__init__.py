"""Grading: submission files in, verdicts per part and gradebooks out."""

from .grade import BatchResult, GradedSubmission, PartResult, Problem, grade_batch, grade_submission, submission_files
from .gradebook import gradebook_csv, part_columns, write_atomic
from .report import Summary, feedback_filenames, feedback_markdown, summarise
from .submission import Submission, SubmissionError, load_submission, parse_submission

__all__ = [
    "BatchResult", "GradedSubmission", "PartResult", "Problem", "Submission", "SubmissionError",
    "grade_batch", "grade_submission", "gradebook_csv", "part_columns", "load_submission", "parse_submission",
    "submission_files", "write_atomic", "Summary", "feedback_filenames", "feedback_markdown", "summarise",
]
