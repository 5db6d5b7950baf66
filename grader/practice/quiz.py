"""Practice at the terminal: a question, its parts asked one by one and graded at
once, then the worked solution; a summary by topic at the end.

The session reads lines through ``ask`` (None means the input ended; a
``KeyboardInterrupt`` from it, Ctrl-C, ends the session too, with ``interrupted``
set) and writes through ``say``, so it runs the same on a terminal, with piped input,
and in tests. At any prompt: ``hint`` (the next worked step of the current part),
``skip``, ``solution`` (the worked solution; the question's remaining parts are then
not asked, and score 0: each is recorded as ``revealed`` with an empty answer),
``help`` (how to write this part's answer), ``quit``.

Every answer is kept exactly as typed, with its verdict and message
(:class:`Attempt`); ``record`` (if given) is called with each one as it happens, so a
history (:mod:`grader.practice.history`) keeps what a session did even when it is cut
short.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from grader.answers import expected_plain
from grader.answers.syntax import syntax_help
from grader.bank import Bank, Question, template_variant
from grader.bank.rng import Stream
from grader.grading.grade import grade_part
from grader.render.terminal import latex_to_text, markdown_to_text

from .hints import part_steps

__all__ = ["Attempt", "PartOutcome", "PracticeSession", "QuestionOutcome", "choose_draws", "choose_questions",
           "part_help"]

COMMANDS = ("hint", "skip", "solution", "help", "quit")
NOT_ASKED = "not asked: the solution was shown"
"""the message recorded for a part not asked because ``solution`` showed its answer"""


@dataclass(frozen=True)
class Attempt:
    """One thing typed at a part's prompt that was answered or decided: an answer (as
    typed, with the verdict ``correct``, ``partial``, ``wrong`` or ``unreadable``), or
    ``skip`` / ``solution`` (verdict ``skipped`` / ``revealed``, the text as typed)."""

    part: str
    text: str
    verdict: str
    score: float
    message: str

    def to_dict(self) -> dict:
        """``{"part", "answer", "verdict", "score", "message"}`` (``answer`` exactly as typed)."""
        return {"part": self.part, "answer": self.text, "verdict": self.verdict, "score": self.score,
                "message": self.message}


@dataclass(frozen=True)
class PartOutcome:
    key: str
    points: float
    earned: float
    status: str  # "graded", "skipped", "revealed", "unanswered"
    attempts: tuple[Attempt, ...] = ()
    hints: int = 0

    def to_dict(self) -> dict:
        """``{"key", "earned", "points", "status", "hints", "answers"}``, the answers as
        :meth:`Attempt.to_dict` without the part."""
        return {"key": self.key, "earned": self.earned, "points": self.points, "status": self.status,
                "hints": self.hints,
                "answers": [{k: v for k, v in a.to_dict().items() if k != "part"} for a in self.attempts]}


@dataclass
class QuestionOutcome:
    template: str
    topic: str
    title: str
    seed: int | None = None
    parts: list[PartOutcome] = field(default_factory=list)
    size: int | None = None
    """how many parts the question has (also those never reached)"""

    @property
    def earned(self) -> float:
        return sum(p.earned for p in self.parts)

    @property
    def points(self) -> float:
        return sum(p.points for p in self.parts)

    def to_dict(self) -> dict:
        """``{"template", "topic", "seed", "earned", "points", "parts"}``, the parts as :meth:`PartOutcome.to_dict`."""
        return {"template": self.template, "topic": self.topic, "seed": self.seed, "earned": self.earned,
                "points": self.points, "parts": [p.to_dict() for p in self.parts]}


def choose_draws(bank: Bank, *, topic: str | None = None, template: str | None = None,
                 difficulty: int | None = None, count: int = 1, seed: int = 0) -> list[tuple[object, int]]:
    """(template, variant seed) for a session: ``count`` templates matching the filters
    (all different while there are enough), each with a seed derived from ``seed``.

    >>> [(t.id, s) for t, s in choose_draws(Bank.bundled(), template="multiturn-encoder-sizing", seed=1)]
    [('multiturn-encoder-sizing', 715611140061)]
    """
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
    for _ in range(count):
        if not remaining:
            remaining = list(pool)
        t = remaining.pop(stream.integer(0, len(remaining) - 1))
        chosen.append((t, stream.integer(0, 2**40)))
    return chosen


def choose_questions(bank: Bank, **filters) -> list[Question]:
    """The questions of :func:`choose_draws` (same arguments), drawn.

    >>> [q.template.id for q in choose_questions(Bank.bundled(), template="gray-code-multiturn", count=2)]
    ['gray-code-multiturn', 'gray-code-multiturn']
    """
    return [template_variant(t, s) for t, s in choose_draws(bank, **filters)]


def _pointer(text: str, variables) -> str:
    """The student's text with a caret under the column the parser stopped at."""
    from grader.answers import AnswerError, parse

    try:
        parse(text, variables)
    except AnswerError as exc:
        return exc.pointer()
    return ""


def part_help(part, decimal_comma: bool = False) -> str:
    """What ``help`` says at a part's prompt: what this part asks for (its kind, its
    unit, its choices), then how to write it (:func:`grader.answers.syntax.syntax_help`).

    >>> from types import SimpleNamespace as N
    >>> print(part_help(N(label="b", kind="choice", unit="", options={"choices": ("Table A", "Table B")})))
    Part b asks for one of the choices: a) Table A, b) Table B.
    Write the letter of your choice, for example: b   (b)
    """
    from grader.answers import get_kind
    from grader.answers.units import describe_dims, parse_unit

    options = part.options or {}
    kind = get_kind(part.kind)
    what = f"Part {part.label} asks for {kind.help if kind else 'an answer'}"
    if part.unit:
        try:
            what += f", {describe_dims(parse_unit(part.unit).dims)} in {part.unit}"
        except Exception:  # noqa: BLE001 -- an odd unit is still named
            what += f" in {part.unit}"
    if options.get("choices"):
        what = f"Part {part.label} asks for one of the choices: " + ", ".join(
            f"{chr(ord('a') + i)}) {c}" for i, c in enumerate(options["choices"]))
    if options.get("period"):
        what += f"; angles that differ by {options['period']:.4g} count as the same"
    lines = [what + ".", syntax_help(part.kind, options.get("variables", ()), part.unit)]
    if decimal_comma:
        lines.append("This session reads decimal commas (1,5 is 1.5): separate entries with ';' or spaces.")
    return "\n".join(lines)


def _verdict_word(verdict) -> str:
    if not verdict.readable:
        return "unreadable"
    return "correct" if verdict.correct else "partial" if verdict.score > 0 else "wrong"


class PracticeSession:
    def __init__(self, questions: Sequence[Question], ask: Callable[[str], str | None], say: Callable[[str], None],
                 show: Callable[[str, str], None] | None = None, *, decimal_comma: bool = False,
                 seeds: Sequence[int] | None = None,
                 record: Callable[[QuestionOutcome, Attempt, object], None] | None = None):
        """``show(title, text)`` displays a statement (a terminal may draw a panel);
        by default it is said like everything else. ``decimal_comma``: the student
        writes decimal commas, also inside brackets. ``seeds``: each question's variant
        seed (recorded with its outcome). ``record(question, attempt, part)`` is called
        with every attempt as it is made."""
        self.decimal_comma = decimal_comma
        self.questions = list(questions)
        self.seeds = list(seeds) if seeds is not None else [None] * len(self.questions)
        self.ask, self.say = ask, say
        self.show = show or (lambda title, text: (say(title), say(""), say(text)))
        self.record = record
        self.outcomes: list[QuestionOutcome] = []
        self.stopped = False
        self.interrupted = False

    def run(self) -> list[QuestionOutcome]:
        """Ask every question (until quit, the end of the input or Ctrl-C)."""
        self.say("Answer each part; type help for how to write it, or hint, skip, solution, quit.")
        for number, q in enumerate(self.questions, start=1):
            if self.stopped:
                break
            try:
                self.question(number, q)
            except KeyboardInterrupt:  # Ctrl-C while an answer was graded or the solution shown
                self.stopped = self.interrupted = True
                if len(self.outcomes) == number:
                    self._close(q)
        self.say("")
        if self.interrupted:
            self.say("Interrupted: the session ends here.")
        return self.outcomes

    def _close(self, q: Question) -> None:
        """Mark the parts of the current question not reached as unanswered."""
        outcome = self.outcomes[-1]
        done = {p.key for p in outcome.parts}
        outcome.parts.extend(PartOutcome(p.label, p.points, 0.0, "unanswered") for p in q.parts if p.label not in done)

    def question(self, number: int, q: Question) -> None:
        t = q.template
        self.say("")
        self.show(f"Question {number} of {len(self.questions)}: {t.title}  [{t.id}, {t.topic}, section {t.section}]",
                  markdown_to_text(q.statement))
        outcome = QuestionOutcome(t.id, t.topic, t.title, self.seeds[number - 1], size=len(q.parts))
        self.outcomes.append(outcome)
        steps: dict = {}  # the steps of each part, found at the first hint
        revealed = False
        for i, part in enumerate(q.parts):
            if self.stopped:
                outcome.parts.append(PartOutcome(part.label, part.points, 0.0, "unanswered"))
                continue
            if revealed:  # the solution was shown: the rest is not asked, and scores 0 (in the history too)
                outcome.parts.append(PartOutcome(part.label, part.points, 0.0, "revealed"))
                if self.record is not None:
                    self.record(outcome, Attempt(part.label, "", "revealed", 0.0, NOT_ASKED), part)
                continue
            result = self.part(q, part, lambda i=i: self._hints_for(steps, q, i), outcome)
            revealed = result.status == "revealed"
            outcome.parts.append(result)
            if revealed and i + 1 < len(q.parts):
                rest = ", ".join(p.label for p in q.parts[i + 1:])
                self.say(f"The solution is shown, so part(s) {rest} of this question are not asked (they score 0).")
        if not self.stopped and not revealed:
            self.solution(q)
        self.say(f"Score: {outcome.earned:g} / {outcome.points:g}")

    @staticmethod
    def _hints_for(steps: dict, q: Question, i: int) -> list:
        """The steps of part ``i`` (``steps`` caches :func:`part_steps`); for a part with
        none of its own (its answer is shown in a step of an earlier part), the last step
        before it."""
        if not steps:
            steps.update(part_steps(q.steps, q.parts))
        parts = q.parts
        own = list(steps.get(parts[i].label, ()))
        if own:
            return own
        for j in range(i - 1, -1, -1):
            if steps.get(parts[j].label):
                return [steps[parts[j].label][-1]]
        return []

    def part(self, q: Question, part, hints_of: Callable[[], list], outcome: QuestionOutcome) -> PartOutcome:
        unit = f" [{part.unit}]" if part.unit else ""
        self.say("")
        self.say(f"{part.label}) ({part.points:g} points) {markdown_to_text(part.prompt)}{unit}")
        attempts: list[Attempt] = []
        given = 0

        def done(status: str, earned: float) -> PartOutcome:
            return PartOutcome(part.label, part.points, earned, status, tuple(attempts), given)

        def keep(attempt: Attempt) -> None:
            attempts.append(attempt)
            if self.record is not None:
                self.record(outcome, attempt, part)

        while True:
            try:
                line = self.ask(f"{part.label}> ")
            except KeyboardInterrupt:
                self.interrupted, line = True, None
            if line is None or line.strip().lower() == "quit":
                self.stopped = True
                return done("unanswered", 0.0)
            text = line.strip()
            word = text.lower()
            if not text:
                continue
            if word == "help":
                self.say(part_help(part, self.decimal_comma))
                continue
            if word == "hint":
                hints = hints_of()
                if given < len(hints):
                    step = hints[given]
                    given += 1
                    shown = latex_to_text(step.formula) if step.formula else ""
                    self.say(f"Hint {given} of {len(hints)} for part {part.label}: {markdown_to_text(step.title)}"
                             + (f": {shown}" if shown else ""))
                else:
                    self.say(f"No more hints for part {part.label}: type solution for the worked solution.")
                continue
            expected = expected_plain(part.kind, part.expected, part.unit, part.options)
            if word == "skip":
                self.say(f"Skipped. The answer is {expected}.")
                keep(Attempt(part.label, line, "skipped", 0.0, f"The answer is {expected}."))
                return done("skipped", 0.0)
            if word == "solution":
                self.solution(q)
                keep(Attempt(part.label, line, "revealed", 0.0, "The worked solution was shown."))
                return done("revealed", 0.0)
            verdict, _ = grade_part(part, text, self.decimal_comma)
            if not verdict.readable:
                keep(Attempt(part.label, line, "unreadable", 0.0, verdict.message))
                self.say(f"Could not read that: {verdict.message}")
                pointer = _pointer(text, (part.options or {}).get("variables", ()))
                if pointer:
                    self.say(pointer)
                self.say("Try again (help shows how to write this answer).")
                continue
            if verdict.reading and verdict.reading != text:
                self.say(f"Read as: {verdict.reading}")
            self.say(verdict.message)
            message = verdict.message
            if not verdict.correct:
                self.say(f"Expected: {expected}")
                message += f" Expected: {expected}"
            keep(Attempt(part.label, line, _verdict_word(verdict), round(verdict.score, 4), message))
            return done("graded", round(part.points * verdict.score, 4))

    def solution(self, q: Question) -> None:
        from grader.render.terminal import worked_steps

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
        points, status and every answer as typed with its verdict and message, the
        score by topic, and whether Ctrl-C ended it."""
        return {"questions": [o.to_dict() for o in self.outcomes],
                "topics": {k: {"earned": e, "points": p} for k, (e, p) in self.by_topic().items()},
                "interrupted": self.interrupted}
