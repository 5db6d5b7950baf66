"""Variants: a template or an exam with its parameters drawn, solved and rendered.

A variant is fully determined by (exam or template id, seed): the random stream of
each question is keyed by exam id, seed, question number and template id
(:mod:`.seeds`), and drawn with the portable generator of :mod:`.rng`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from grader.exercises import Step

from .params import sample_params
from .rng import Stream
from .schema import Exam, Template
from .seeds import question_key, template_key
from .solve import Figure, fairness, presented, solve
from .statements import render_statement

__all__ = ["Part", "Question", "Variant", "build_question", "build_variant", "make_part", "picked_templates",
           "scaled_points", "template_variant"]

MAX_FAIR_DRAWS = 50
"""How many draws a question may take to be fair before it keeps the last one (and
says why it is not: :attr:`Question.unfair`)."""


@dataclass(frozen=True)
class Part:
    key: str
    """the key a submission uses, ``"<question>.<part>"``"""
    label: str
    prompt: str
    kind: str
    expected: Any
    points: float
    unit: str = ""
    options: dict[str, Any] | None = None
    mistakes: tuple[tuple[Any, str], ...] = ()
    """predicted wrong answers of this variant, with the feedback for each"""
    carry: tuple[str, str, float] | None = None
    """(key of the earlier part, its solver output, credit) for error carried forward"""
    answer: str = ""
    """the formula of the answer (a named value, for a part others carry forward from)"""
    alternatives: tuple[tuple[Any, str, float], ...] = ()
    """other answers this variant accepts (the other standard reading of the prompt):
    (value, feedback, share of the points), in the template's order; an exporter may
    offer them as further right answers"""


@dataclass(frozen=True)
class Question:
    number: int
    template: Template
    params: dict[str, Any]
    statement: str
    parts: tuple[Part, ...]
    steps: tuple[Step, ...]
    checks: dict[str, bool] | None = None
    """the solver's self-checks on this variant"""
    figures: tuple[Figure, ...] = ()
    redraws: tuple[str, ...] = ()
    """why earlier draws of this question were rejected (one reason per rejected draw)"""
    unfair: tuple[str, ...] = ()
    """why this variant does not test what it should, when no fair draw was found in
    :data:`MAX_FAIR_DRAWS` (or the given values leave none)"""

    @property
    def points(self) -> float:
        return sum(p.points for p in self.parts)


@dataclass(frozen=True)
class Variant:
    exam_id: str
    title: str
    seed: int
    questions: tuple[Question, ...]
    student: str | None = None
    instructions: str = ""
    course: str = "Robotics 1"
    decimal_comma: bool = False
    """the class writes decimal commas (the exam says so): answers are read that way"""

    @property
    def parts(self) -> tuple[Part, ...]:
        return tuple(p for q in self.questions for p in q.parts)

    @property
    def points(self) -> float:
        return sum(q.points for q in self.questions)

    def part(self, key: str) -> Part:
        for p in self.parts:
            if p.key == key:
                return p
        raise KeyError(key)


def build_question(template: Template, stream: Stream, number: int = 1, points: float | None = None,
                   fixed: dict[str, Any] | None = None, render: bool = True) -> Question:
    """Draw, solve and render one question from ``stream``.

    A draw whose variant is not fair (:func:`~grader.bank.solve.fairness`: a predicted
    mistake grades as right, a declared degeneracy holds) is rejected and drawn again
    from the same stream, at most :data:`MAX_FAIR_DRAWS` times.

    ``render=False`` leaves out what only a sheet or a key shows (the statement, the
    prompts, the worked steps and figures): what grading needs, for a fraction of the
    work. The parameters, answers and mistakes are the same.
    """
    redraws: list[str] = []
    drawn = [s.name for s in template.params if s.form not in ("value", "derived")]
    locked = bool(fixed) and all(name in fixed for name in drawn)  # nothing left to draw again
    for _ in range(1 if locked else MAX_FAIR_DRAWS):
        params = sample_params(template.params, stream, fixed, template.constraints)
        solved = solve(template, params, steps=False)
        unfair = fairness(template, solved)
        if not unfair:
            break
        redraws.append("; ".join(unfair))
    if unfair:
        redraws.pop()
    if render:
        solved = presented(template, solved)  # the fair draw's steps and figures; not solved again
    context = solved.values
    shares = scaled_points([spec.points for spec in template.parts], points)
    parts = tuple(
        make_part(template, spec, number, share, solved.answers[spec.key],
                  tuple(zip(solved.mistakes[spec.key], (render_statement(m.feedback, context) for m in spec.mistakes))),
                  render_statement(spec.prompt, context) if render else "",
                  tuple((value, render_statement(a.feedback, context), a.score)
                        for value, a in zip(solved.alternatives.get(spec.key, ()), spec.alternatives)))
        for spec, share in zip(template.parts, shares)
    )
    statement = render_statement(template.statement, context) if render else ""
    return Question(number, template, params, statement, parts, solved.steps, dict(solved.checks), solved.figures,
                    tuple(redraws), tuple(unfair))


def make_part(template: Template, spec, number: int, points: float, expected: Any,
              mistakes: tuple[tuple[Any, str], ...], prompt: str = "",
              alternatives: tuple[tuple[Any, str, float], ...] = ()) -> Part:
    """Part ``spec`` of question ``number`` with its expected answer, predicted
    mistakes (value, feedback) and alternative answers (value, feedback, score) of one
    variant."""
    carry = None if spec.carry is None else (f"{number}.{spec.carry.source}",
                                             template_part(template, spec.carry.source).answer, spec.carry.credit)
    return Part(key=f"{number}.{spec.key}", label=spec.key, prompt=prompt, kind=spec.kind, expected=expected,
                points=points, unit=spec.unit, options=dict(spec.options), mistakes=mistakes, carry=carry,
                answer=spec.answer, alternatives=tuple(alternatives))


def scaled_points(weights: list[float], total: float | None) -> list[float]:
    """Part points scaled to a question total, in whole or half points, summing to it
    exactly (the sheet shows them, and grading and the gradebook use them).

    Largest-remainder (Hamilton) rounding in half points: each part first gets the
    whole half points of its exact share ``w * total / sum(weights)``; the half points
    left over go one each to the parts with the largest remainders (a tie goes to the
    heavier part, then to the earlier one). A part whose share rounds to nothing gets
    half a point from the part rounded up the most, while the total leaves half a point
    for every part. ``total=None`` keeps the template's own points. A total that is not
    whole or half points (the schema refuses it in an exam) is kept in hundredths.

    >>> scaled_points([1, 2, 2, 2, 1], 5)
    [0.5, 1.5, 1.5, 1.0, 0.5]
    >>> scaled_points([1, 2, 2, 1, 2], 3), scaled_points([2, 1], None)
    ([0.5, 1.0, 0.5, 0.5, 0.5], [2.0, 1.0])
    """
    if total is None:
        return [float(w) for w in weights]
    halves = total * 2
    if halves != int(halves):
        return _hundredths(weights, total)
    units, weight = int(halves), float(sum(weights))
    quotas = [w * units / weight for w in weights]
    shares = [int(q + 1e-9) for q in quotas]  # floor, forgiving the rounding of an exact quota
    order = sorted(range(len(weights)), key=lambda i: (-(quotas[i] - shares[i]), -weights[i], i))
    for i in order[:units - sum(shares)]:
        shares[i] += 1
    if units >= len(shares):
        for i in [k for k in range(len(shares)) if shares[k] == 0]:
            donor = max((k for k in range(len(shares)) if shares[k] > 1), key=lambda k: (shares[k] - quotas[k], -k))
            shares[donor] -= 1
            shares[i] = 1
    return [s / 2 for s in shares]


def _hundredths(weights: list[float], total: float) -> list[float]:
    """Part points in hundredths summing to ``total`` (the remainder to the heaviest part)."""
    shares = [round(w * total / sum(weights), 2) for w in weights]
    heaviest = max(range(len(shares)), key=lambda i: weights[i])
    shares[heaviest] = round(shares[heaviest] + total - sum(shares), 2)
    return shares


def template_part(template: Template, key: str):
    return next(p for p in template.parts if p.key == key)


def template_variant(template: Template, seed: int = 0, fixed: dict[str, Any] | None = None) -> Question:
    """One question drawn from a template on its own (``rob1 solve``, ``rob1 show``)."""
    return build_question(template, Stream(template_key(template.id, seed)), 1, None, fixed)


def picked_templates(exam: Exam, candidates: list[list[Template]], seed: int) -> list[Template]:
    """The template of each question of variant ``seed``: the question's own, or one
    drawn from its topic's ``candidates`` (not a template the exam already has, while
    others remain), from the variant's stream. Nothing is solved: the part keys of a
    variant are known from this alone."""
    fixed = {pool[0].id for q, pool in zip(exam.questions, candidates) if q.template is not None}
    used: set[str] = set()
    out = []
    for number, pool in enumerate(candidates, start=1):
        if len(pool) == 1:
            template = pool[0]
        else:
            fresh = [t for t in pool if t.id not in fixed | used] or pool
            pick = Stream(f"rob1/v1/exam/{exam.id}/{int(seed)}/{number}/pick")
            template = fresh[pick.integer(0, len(fresh) - 1)]
        used.add(template.id)
        out.append(template)
    return out


def build_variant(exam: Exam, candidates: list[list[Template]], seed: int, student: str | None = None,
                  render: bool = True) -> Variant:
    """The variant of ``exam`` for ``seed`` (and the student it belongs to, if any).

    ``candidates[i]`` are the templates question ``i`` may be (one, for a question by
    id); which one is drawn from the variant's stream too. ``render=False``: without
    statements, prompts, steps and figures (:func:`build_question`).
    """
    questions = []
    for number, (q, template) in enumerate(zip(exam.questions, picked_templates(exam, candidates, seed)), start=1):
        stream = Stream(question_key(exam.id, seed, number, template.id))
        questions.append(build_question(template, stream, number, q.points, q.params or None, render))
    return Variant(exam.id, exam.title, int(seed), tuple(questions), student, exam.instructions, exam.course,
                   exam.decimal_comma)
