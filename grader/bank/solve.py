"""Solving a template for drawn parameters: its solver, its formulas, its worked steps.

A template computes its answers in up to two stages: the Python solver it names (if
any), then its ``compute:`` formulas, in order, over the parameters and the solver's
outputs. Part answers, predicted mistakes, checks, degeneracies and figure data are
formulas over all of these; the worked solution is the template's ``solution:`` steps
rendered with them (or, when it has none, the solver's steps).

:func:`fairness` says whether a solved variant tests what it should: no predicted
mistake grades as right, no declared degeneracy holds.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from grader.exercises import Step, get_solver

from .schema import Template
from .statements import render_statement

__all__ = ["Figure", "Solved", "fairness", "graded_right", "presented", "solve"]


@dataclass(frozen=True)
class Figure:
    """A figure of one variant: its kind and data evaluated (``grader.render`` draws it)."""

    name: str
    kind: str
    where: str
    """``statement`` or ``key``"""
    caption: str
    data: dict[str, Any]


@dataclass(frozen=True)
class Solved:
    values: dict[str, Any]
    """every named value: parameters, solver outputs and values, computed names"""
    answers: dict[str, Any]
    """part key -> expected answer"""
    mistakes: dict[str, tuple[Any, ...]]
    """part key -> the predicted wrong answers, in the template's order"""
    steps: tuple[Step, ...]
    alternatives: dict[str, tuple[Any, ...]] = field(default_factory=dict)
    """part key -> the other answers it accepts (``alternatives:``), in the template's order"""
    checks: dict[str, bool] = field(default_factory=dict)
    degenerate: tuple[str, ...] = ()
    """the names of the declared degeneracies that hold"""
    figures: tuple[Figure, ...] = ()


def solve(template: Template, params: Mapping[str, Any], given: Mapping[str, Any] | None = None,
          steps: bool = True) -> Solved:
    """Solve ``template`` for ``params``.

    ``given`` replaces named values (a solver output it carries, or a computed name)
    with a student's earlier answers, for error carried forward: everything computed
    after them is computed again from them. ``steps=False`` skips rendering the
    template's worked steps and figures (grading needs only the answers);
    :func:`presented` adds them later without solving again.
    """
    given = dict(given or {})
    values: dict[str, Any] = dict(params)
    solver_steps: tuple[Step, ...] = ()
    checks: dict[str, bool] = {}
    if template.solver is not None:
        spec = get_solver(template.solver)
        carried = {k: v for k, v in given.items() if k in spec.outputs}
        solution = spec(params, given=carried) if carried else spec(params)
        values.update(solution.values)
        values.update(solution.answers)
        solver_steps = tuple(solution.steps)
        checks.update(solution.checks)
    for name, formula in template.compute:
        values[name] = given[name] if name in given else formula(values)
    answers = {p.key: values[p.answer] if p.answer in values else p.formula(values) for p in template.parts}
    mistakes = {p.key: tuple(_mistake_value(m, values) for m in p.mistakes) for p in template.parts}
    alternatives = {p.key: tuple(_mistake_value(a, values) for a in p.alternatives) for p in template.parts}
    for name, formula in template.checks:
        checks[name] = _truth(formula, values)
    degenerate = tuple(name for name, formula in template.degenerate if _truth(formula, values))
    solved = Solved(values, answers, mistakes, () if template.solution else solver_steps, alternatives, checks,
                    degenerate)
    return presented(template, solved) if steps else solved


def presented(template: Template, solved: Solved) -> Solved:
    """``solved`` with the template's worked steps and figures rendered (what a sheet
    and a key show), from its values: nothing is solved again."""
    values = solved.values
    shown = _steps(template, values) if template.solution else solved.steps
    figures = tuple(Figure(f.name, f.kind, f.where, render_statement(f.caption, values) if f.caption else "",
                           {k: formula(values) for k, formula in f.data}) for f in template.figures)
    return replace(solved, steps=shown, figures=figures)


def _mistake_value(mistake, values: dict[str, Any]) -> Any:
    """The value of a predicted mistake (or of an alternative answer) in this variant."""
    if mistake.answer in values:
        return values[mistake.answer]
    return mistake.formula(values)


def _truth(formula, values: dict[str, Any]) -> bool:
    """Whether a condition holds; a condition that has no value is an error of the
    template (raised, naming the formula), never a silent false."""
    return bool(formula(values))


def _steps(template: Template, values: dict[str, Any]) -> tuple[Step, ...]:
    out = []
    for spec in template.solution:
        if spec.when is not None and not _truth(spec.when, values):
            continue
        out.append(Step(*(render_statement(t, values) if t else "" for t in
                          (spec.title, spec.formula, spec.result, spec.note))))
    return tuple(out)


def fairness(template: Template, solved: Solved) -> list[str]:
    """Why this variant does not test what the template should (empty: it is fair).

    A predicted mistake is unfair when its value, typed as a student would type it,
    grades as right (it equals the key, or an alternative answer the part accepts,
    within the part's tolerance); a declared degeneracy is unfair when it holds.
    """
    problems = [f"degenerate: {name}" for name in solved.degenerate]
    for part in template.parts:
        expected = solved.answers[part.key]
        accepted = solved.alternatives.get(part.key, ())
        for i, wrong in enumerate(solved.mistakes[part.key]):
            if graded_right(part, wrong, expected):
                problems.append(f"part {part.key}: predicted mistake {i + 1} ({part.mistakes[i].answer}) "
                                "equals the key")
            else:
                for j, other in enumerate(accepted):
                    if graded_right(part, wrong, other):
                        problems.append(f"part {part.key}: predicted mistake {i + 1} ({part.mistakes[i].answer}) "
                                        f"equals alternative {j + 1} ({part.alternatives[j].answer})")
                        break
    return problems


def graded_right(part, value: Any, expected: Any) -> bool:
    """Whether ``value``, typed as a student would type it (four significant figures),
    grades as right against ``expected`` with the part's kind and options: a value that
    cannot be shown or read counts as different.

    >>> from types import SimpleNamespace
    >>> part = SimpleNamespace(kind="number", options={})
    >>> graded_right(part, 1.004, 1.0), graded_right(part, 1.01, 1.0)
    (True, False)
    """
    from grader.answers import expected_plain, grade_answer

    try:
        typed = expected_plain(part.kind, value, "", part.options)
        return grade_answer(part.kind, expected, typed, **part.options).correct
    except Exception:  # noqa: BLE001 -- a value that cannot be shown or read differs from the key
        return False
