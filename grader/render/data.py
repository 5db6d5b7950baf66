"""Templates, solved questions and variants as plain data, ready for JSON: what
``rob1 list``, ``rob1 solve`` and ``rob1 show`` print with ``--json``, for scripts
(figures as their data and the name of their file beside a Markdown sheet).

Values are JSON types only (:func:`jsonable`): arrays become lists, and sympy
expressions their text.
"""

from __future__ import annotations

from typing import Any

from grader.bank import Question, Template, Variant

from .figures import figure_file
from .steps import step_math

__all__ = ["figure_data", "jsonable", "question_data", "template_data", "variant_data"]


def jsonable(value: Any) -> Any:
    """``value`` with JSON types only: arrays (and sympy matrices) as lists, other
    objects as their text.

    >>> import numpy as np
    >>> jsonable({"q": np.array([0.5, 1.0]), 1: (True, None)})
    {'q': [0.5, 1.0], '1': [True, None]}
    """
    if hasattr(value, "tolist"):  # numpy arrays and sympy matrices (whose entries are sympy)
        return jsonable(value.tolist())
    if isinstance(value, float | int | str | bool) or value is None:
        return value
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    return str(value)


def figure_data(question: int, figure) -> dict[str, Any]:
    """A figure of a question: its name, kind, place (``statement`` or ``key``), caption,
    the file name beside a Markdown sheet, and its data (JSON types).

    >>> from grader.bank.solve import Figure
    >>> figure_data(1, Figure("arm", "planar-arm", "statement", "", {"lengths": [1.0], "q": [0.5]}))["file"]
    'q1-arm.svg'
    """
    return jsonable({"name": figure.name, "kind": figure.kind, "where": figure.where, "caption": figure.caption,
                     "file": figure_file(question, figure.name, "md"), "data": figure.data})


def template_data(t: Template) -> dict[str, Any]:
    """A template of the bank: id, title, topic, section, difficulty, points, part keys
    and each parameter described (``rob1 list --json``)."""
    return jsonable({
        "id": t.id, "title": t.title, "topic": t.topic, "section": t.section, "difficulty": t.difficulty,
        "points": t.points, "parts": [p.key for p in t.parts],
        "params": {p.name: p.describe() for p in t.params},
    })


def _alternatives(part) -> dict[str, Any]:
    """``{"alternatives": [{"value", "feedback", "score"}, ...]}`` for a part that accepts
    other answers, else nothing (the JSON of other parts is unchanged)."""
    if not part.alternatives:
        return {}
    return {"alternatives": [{"value": v, "feedback": f, "score": s} for v, f, s in part.alternatives]}


def question_data(q: Question, seed: int) -> dict[str, Any]:
    """A template solved: parameters, statement, every part with its expected answer,
    and the worked steps (``rob1 solve --json``; ``math`` is the step as keys print it,
    :func:`.steps.step_math`)."""
    return jsonable({
        "template": q.template.id, "seed": seed, "params": q.params, "statement": q.statement,
        "parts": [{"key": p.label, "prompt": p.prompt, "kind": p.kind, "expected": p.expected, "unit": p.unit,
                   "points": p.points, **_alternatives(p)} for p in q.parts],
        "steps": [{"title": s.title, "formula": s.formula, "result": s.result, "note": s.note, "math": step_math(s)}
                  for s in q.steps],
        "figures": [figure_data(q.number, f) for f in q.figures],
    })


def variant_data(variant: Variant, key: bool = False) -> dict[str, Any]:
    """A variant as a student sees it: questions, statements, parameters and parts, with
    the expected answers when ``key`` (``rob1 show --json``)."""
    return jsonable({"id": variant.exam_id, "seed": variant.seed, "questions": [{
        "number": q.number, "template": q.template.id, "statement": q.statement, "params": q.params,
        "parts": [{"key": p.key, "prompt": p.prompt, "kind": p.kind, "unit": p.unit, "points": p.points,
                   **({"expected": p.expected, **_alternatives(p)} if key else {})} for p in q.parts],
        "figures": [figure_data(q.number, f) for f in q.figures if key or f.where == "statement"],
    } for q in variant.questions]})
