"""Parameter specifications of a template and their reproducible sampling.

Forms accepted in YAML (``docs/authoring.md``)::

    bits:  {integer: [10, 16]}            # uniform integer, both ends included; optional step
    eta:   {choice: [50, 80, 100, 160]}   # one of the listed values
    L:     {real: [0.3, 1.2], step: 0.05} # uniform on the grid low, low+step, ..., <= high
    J_m:   {real: [1.0e-5, 9.0e-5], round: 6}   # uniform, rounded to 6 decimals
    k:     {value: 0.05}                  # fixed (a bare scalar means the same)
    L:     {derived: "l1 + l2", round: 3} # computed from the parameters before it
    arm:   {robot: [planar-3r, scara], lengths: [0.2, 0.8], step: 0.05}
                                          # a robot family and its lengths (a DH table)

and, at the template level, constraints that a draw must meet (drawn again until it
does, a bounded number of times)::

    constraints: ["l1 > l2", "L >= v_max^2 / a_max"]

Derived values and constraints are written in answer syntax and evaluated by the
project's own parser (:mod:`grader.answers`): nothing in a template is run as code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .rng import Stream

__all__ = ["ParamSpec", "sample_params"]

PARAM_FORMS = ("integer", "real", "choice", "value", "derived", "robot")
MAX_DRAWS = 1000


class ConstraintError(ValueError):
    """No draw met the template's constraints in :data:`MAX_DRAWS` tries."""


@dataclass(frozen=True)
class ParamSpec:
    name: str
    form: str
    low: float | None = None
    high: float | None = None
    step: float | None = None
    round: int | None = None
    choices: tuple[Any, ...] = ()
    value: Any = None
    formula: Any = None
    """for ``derived``: the parsed expression"""

    def sample(self, stream: Stream, env: dict[str, Any] | None = None) -> Any:
        if self.form == "value":
            return self.value
        if self.form == "robot":
            from grader.exercises.robot_families import FAMILIES

            family = stream.choice(self.choices)
            lengths = {}
            for name in FAMILIES[family].lengths:
                k = stream.integer(0, self.grid_size() - 1)
                lengths[name] = _clean(self.low + k * self.step)
            return {"family": family, "lengths": lengths}
        if self.form == "derived":
            x = evaluate_formula(self.formula, env or {})
            return round(x, self.round) if self.round is not None else x
        if self.form == "choice":
            return stream.choice(self.choices)
        if self.form == "integer":
            step = int(self.step or 1)
            k = stream.integer(0, (int(self.high) - int(self.low)) // step)
            return int(self.low) + k * step
        if self.step:
            k = stream.integer(0, self.grid_size() - 1)
            return _clean(self.low + k * self.step)
        x = self.low + (self.high - self.low) * stream.uniform()
        return round(x, self.round) if self.round is not None else x

    def grid_size(self) -> int:
        return int(math.floor((self.high - self.low) / self.step + 1e-9)) + 1

    def describe(self) -> str:
        """One line for listings, e.g. ``integer 10..16`` or ``choice 50, 80``."""
        if self.form == "value":
            return f"fixed {self.value}"
        if self.form == "derived":
            return f"= {self.formula.reading}"
        if self.form == "robot":
            return f"robot {', '.join(self.choices)}, lengths {self.low:g}..{self.high:g} step {self.step:g}"
        if self.form == "choice":
            return "choice " + ", ".join(str(c) for c in self.choices)
        step = f" step {self.step:g}" if self.step else ""
        return f"{self.form} {self.low:g}..{self.high:g}{step}"

    def coerce(self, text: str) -> Any:
        """A value given on the command line (``--set name=value``), typed like the spec."""
        if self.form == "robot":
            raise ValueError(f"the robot parameter {self.name} cannot be set with --set; choose a --seed instead")
        if self.form == "choice" or self.form == "value":
            options = self.choices or (self.value,)
            for option in options:
                if str(option) == text:
                    return option
            kinds = {type(o) for o in options}
            if kinds <= {int, float}:
                return _number(text, self.name, integer=kinds == {int})
            return text
        return _number(text, self.name, integer=self.form == "integer")


def _number(text: str, name: str, integer: bool) -> int | float:
    kind = "a whole number" if integer else "a finite number"
    try:
        value = int(text) if integer else float(text)
    except ValueError:
        raise ValueError(f"Expected {kind} for parameter {name}, got {text!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"Expected {kind} for parameter {name}, got {text!r}")
    return value


def _clean(x: float) -> float:
    """Remove binary noise from grid values (0.1 + 2 * 0.05 -> 0.2)."""
    return float(f"{x:.12g}")


def numeric_env(values: dict[str, Any]) -> dict[str, float]:
    """The parameters that are numbers, as floats (the variables of formulas)."""
    return {k: float(v) for k, v in values.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}


def evaluate_formula(expr, env: dict[str, Any]) -> float:
    """The value of a parsed formula with the parameters bound."""
    from grader.answers import AnswerError
    from grader.answers.evaluate import Undefined

    try:
        return float(expr.evaluate(numeric_env(env)))
    except (AnswerError, Undefined) as exc:
        raise ValueError(f"the formula {expr.text!r} has no value for {numeric_env(env)}: {exc}") from None


@dataclass(frozen=True)
class Constraint:
    """``left OP right`` with OP one of ``<= >= < > !=``, both sides formulas."""

    text: str
    left: Any
    op: str
    right: Any

    def holds(self, env: dict[str, Any]) -> bool:
        a, b = evaluate_formula(self.left, env), evaluate_formula(self.right, env)
        return {"<=": a <= b, ">=": a >= b, "<": a < b, ">": a > b, "!=": a != b}[self.op]


def _draw(specs, stream: Stream, fixed: dict[str, Any]) -> dict[str, Any]:
    values: dict[str, Any] = {}
    for s in specs:
        drawn = s.sample(stream, values)  # drawn even when fixed: the others stay as they were
        values[s.name] = fixed.get(s.name, drawn)
    return values


def sample_params(specs: tuple[ParamSpec, ...], stream: Stream, fixed: dict[str, Any] | None = None,
                  constraints: tuple[Constraint, ...] = ()) -> dict[str, Any]:
    """Draw every parameter in order; values in ``fixed`` replace the drawn ones.

    Every parameter is drawn even when fixed, so fixing one leaves the others as
    they were for the same seed. Draws that break a constraint are thrown away and
    drawn again, at most :data:`MAX_DRAWS` times.
    """
    fixed = fixed or {}
    failures = dict.fromkeys((c.text for c in constraints), 0)
    for _ in range(MAX_DRAWS):
        values = _draw(specs, stream, fixed)
        broken = [c for c in constraints if not c.holds(values)]
        if not broken:
            return values
        for c in broken:
            failures[c.text] += 1
    worst = max(failures, key=failures.get)
    raise ConstraintError(f"no draw met the constraints in {MAX_DRAWS} tries ('{worst}' failed "
                          f"{failures[worst]} times); widen the parameter ranges or relax the constraint")
