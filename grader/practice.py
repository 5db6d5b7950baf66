"""Practice at the terminal: a question, its parts asked one by one and graded at
once, then the worked solution; a summary by topic at the end.

The session reads lines through ``ask`` (None means the input ended) and writes
through ``say``, so it runs the same on a terminal, with piped input, and in tests.
At any prompt: ``hint``, ``skip``, ``solution``, ``help``, ``quit``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from grader.answers import expected_plain
from grader.answers.syntax import syntax_help
from grader.bank import Bank, Question, template_variant
from grader.bank.rng import Stream
from grader.grading.grade import grade_part
from grader.render.terminal import latex_to_text, markdown_to_text, worked_steps

__all__ = ["PartOutcome", "PracticeSession", "QuestionOutcome", "choose_questions"]

COMMANDS = ("hint", "skip", "solution", "help", "quit")


@dataclass(frozen=True)
class PartOutcome:
    key: str
    points: float
    earned: float
    status: str  # "graded", "skipped", "revealed", "unanswered"

    def to_dict(self) -> dict:
        """``{"key", "earned", "points", "status"}``."""
        return {"key": self.key, "earned": self.earned, "points": self.points, "status": self.status}


@dataclass
class QuestionOutcome:
    template: str
    topic: str
    title: str
    parts: list[PartOutcome] = field(default_factory=list)

    @property
    def earned(self) -> float:
        return sum(p.earned for p in self.parts)

    @property
    def points(self) -> float:
        return sum(p.points for p in self.parts)

    def to_dict(self) -> dict:
        """``{"template", "topic", "earned", "points", "parts"}``, the parts as :meth:`PartOutcome.to_dict`."""
        return {"template": self.template, "topic": self.topic, "earned": self.earned, "points": self.points,
                "parts": [p.to_dict() for p in self.parts]}


def choose_questions(bank: Bank, *, topic: str | None = None, template: str | None = None,
                     difficulty: int | None = None, count: int = 1, seed: int = 0) -> list[Question]:
    """Questions for a session: ``count`` templates matching the filters (all different
    while there are enough), each drawn with a seed derived from ``seed``."""
    if template:
        pool = [bank.template(template)]
    else:
        pool = sorted((t for t in bank.templates.values()
                       if (topic is None or t.topic == topic) and (difficulty is None or t.difficulty == difficulty)),
                      key=lambda t: t.id)
    if not pool:
        raise ValueError("no template matches the topic and difficulty asked for")
    stream = Stream(f"rob1/v1/practice/{seed}")
    chosen, remaining = [], []
    for i in range(count):
        if not remaining:
            remaining = list(pool)
        t = remaining.pop(stream.integer(0, len(remaining) - 1))
        chosen.append(template_variant(t, stream.integer(0, 2**40)))
        del i
    return chosen


def _pointer(text: str, variables) -> str:
    """The student's text with a caret under the column the parser stopped at."""
    from grader.answers import AnswerError, parse

    try:
        parse(text, variables)
    except AnswerError as exc:
        return exc.pointer()
    return ""


class PracticeSession:
    def __init__(self, questions: Sequence[Question], ask: Callable[[str], str | None], say: Callable[[str], None],
                 show: Callable[[str, str], None] | None = None, *, decimal_comma: bool = False):
        """``show(title, text)`` displays a statement (a terminal may draw a panel);
        by default it is said like everything else. ``decimal_comma``: the student
        writes decimal commas, also inside brackets."""
        self.decimal_comma = decimal_comma
        self.questions = list(questions)
        self.ask, self.say = ask, say
        self.show = show or (lambda title, text: (say(title), say(""), say(text)))
        self.outcomes: list[QuestionOutcome] = []
        self.stopped = False

    def run(self) -> list[QuestionOutcome]:
        self.say("Answer each part; type help for how to write it, or hint, skip, solution, quit.")
        for number, q in enumerate(self.questions, start=1):
            if self.stopped:
                break
            self.question(number, q)
        self.say("")
        return self.outcomes

    def question(self, number: int, q: Question) -> None:
        t = q.template
        self.say("")
        self.show(f"Question {number} of {len(self.questions)}: {t.title}  [{t.id}, {t.topic}, section {t.section}]",
                  markdown_to_text(q.statement))
        outcome = QuestionOutcome(t.id, t.topic, t.title)
        self.outcomes.append(outcome)
        revealed = False
        for part in q.parts:
            if self.stopped:
                outcome.parts.append(PartOutcome(part.label, part.points, 0.0, "unanswered"))
                continue
            status, earned = self.part(q, part, revealed)
            revealed = revealed or status == "revealed"
            outcome.parts.append(PartOutcome(part.label, part.points, earned, status))
        if not self.stopped and not revealed:
            self.solution(q)
        self.say(f"Score: {outcome.earned:g} / {outcome.points:g}")

    def part(self, q: Question, part, revealed: bool) -> tuple[str, float]:
        unit = f" [{part.unit}]" if part.unit else ""
        self.say("")
        self.say(f"{part.label}) ({part.points:g} points) {markdown_to_text(part.prompt)}{unit}")
        hints = iter(q.steps)
        while True:
            line = self.ask(f"{part.label}> ")
            if line is None or line.strip().lower() == "quit":
                self.stopped = True
                return "unanswered", 0.0
            text = line.strip()
            word = text.lower()
            if not text:
                continue
            if word == "help":
                variables = (part.options or {}).get("variables", ())
                self.say(syntax_help(part.kind, variables, part.unit))
                continue
            if word == "hint":
                step = next(hints, None)
                self.say(f"Hint: {step.title}: {latex_to_text(step.formula)}" if step and step.formula
                         else "No more hints: try the solution command.")
                continue
            if word == "skip":
                self.say(f"Skipped. The answer is {expected_plain(part.kind, part.expected, part.unit, part.options)}.")
                return "skipped", 0.0
            if word == "solution":
                self.solution(q)
                return "revealed", 0.0
            verdict, _ = grade_part(part, text, self.decimal_comma)
            if not verdict.readable:
                self.say(f"Could not read that: {verdict.message}")
                pointer = _pointer(text, (part.options or {}).get("variables", ()))
                if pointer:
                    self.say(pointer)
                self.say("Try again (help shows how to write this answer).")
                continue
            if verdict.reading and verdict.reading != text:
                self.say(f"Read as: {verdict.reading}")
            self.say(verdict.message)
            if not verdict.correct:
                self.say(f"Expected: {expected_plain(part.kind, part.expected, part.unit, part.options)}")
            return "graded", round(part.points * verdict.score, 4)

    def solution(self, q: Question) -> None:
        self.say("")
        self.say("Worked solution:")
        for line in worked_steps(q.steps, "  "):
            self.say(line)
        for p in q.parts:
            self.say(f"  {p.label}) {expected_plain(p.kind, p.expected, p.unit, p.options)}")

    def by_topic(self) -> dict[str, tuple[float, float]]:
        totals: dict[str, list[float]] = {}
        for o in self.outcomes:
            earned, points = totals.setdefault(o.topic, [0.0, 0.0])
            totals[o.topic] = [earned + o.earned, points + o.points]
        return {k: (round(v[0], 4), round(v[1], 4)) for k, v in sorted(totals.items())}

    def to_dict(self) -> dict:
        """The session so far (``rob1 quiz --json``): each question's parts with their
        points and status, and the score by topic."""
        return {"questions": [o.to_dict() for o in self.outcomes],
                "topics": {k: {"earned": e, "points": p} for k, (e, p) in self.by_topic().items()}}
