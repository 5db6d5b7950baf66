"""Practice for students: quiz sessions at the terminal (:mod:`.quiz`), hints by part
(:mod:`.hints`), the practice history in SQLite (:mod:`.history`), progress figures
(:mod:`.progress`) and the spaced-repetition choice of what to review (:mod:`.review`).
"""

from .quiz import Attempt, PartOutcome, PracticeSession, QuestionOutcome, choose_draws, choose_questions, part_help

__all__ = ["Attempt", "PartOutcome", "PracticeSession", "QuestionOutcome", "choose_draws", "choose_questions",
           "part_help"]
