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
    eta:   {integer: [20, 200], domain: [1, 1000]}
                                          # drawn as whole numbers; may be GIVEN any real in [1, 1000]

and, at the template level, constraints that a draw must meet (drawn again until it
does, a bounded number of times)::

    constraints: ["l1 > l2", "L >= v_max^2 / a_max"]

Derived values and constraints are formulas (:mod:`grader.exercises.formulas`, the
project's own safe evaluator): nothing in a template is run as code.

A value can be *given* instead of drawn (``rob1 generate --set``, an exam's
``params:``): :meth:`ParamSpec.check` accepts it when it lies in the parameter's
domain: by default the values it is drawn from (whole numbers from low to high for
``integer``, reals from low to high for ``real``, the listed values for ``choice``);
``domain: [low, high]`` widens it to every real in that interval.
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
    domain: tuple[float, float] | None = None
    """the real values it may be given (``None``: the values it is drawn from)"""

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
            return f"= {self.formula.text}"
        if self.form == "robot":
            return f"robot {', '.join(self.choices)}, lengths {self.low:g}..{self.high:g} step {self.step:g}"
        if self.form == "choice":
            return "choice " + ", ".join(str(c) for c in self.choices)
        step = f" step {self.step:g}" if self.step else ""
        return f"{self.form} {self.low:g}..{self.high:g}{step}"

    def domain_text(self) -> str:
        """The values it may be given, in words."""
        if self.domain is not None:
            return f"any number from {self.domain[0]:g} to {self.domain[1]:g}"
        if self.form == "robot":
            return f"a robot {{family: ..., lengths: {{...}}}} of the families {', '.join(self.choices)}"
        if self.form == "choice":
            return "one of " + ", ".join(str(c) for c in self.choices)
        if self.form == "value":
            return f"a {_type_name(self.value)}"
        if self.form == "derived":
            return "any finite number"
        if self.form == "integer":
            return f"a whole number from {int(self.low)} to {int(self.high)}"
        return f"a number from {self.low:g} to {self.high:g}"

    def check(self, value: Any) -> Any:
        """``value`` given instead of drawn, typed like the drawn ones, or ``ValueError``
        saying what the parameter accepts.

        >>> ParamSpec("bits", "integer", low=10, high=16).check(12.0)
        12
        >>> ParamSpec("eta", "integer", low=50, high=400, domain=(1, 1000)).check(107.38)
        107.38
        >>> ParamSpec("bits", "integer", low=10, high=16).check(12.5)
        Traceback (most recent call last):
        ...
        ValueError: bits = 12.5 is not a whole number from 10 to 16
        """
        if self.form == "robot":
            return self._check_robot(value)
        if self.domain is not None or self.form in ("integer", "real", "derived"):
            try:
                x = _as_number(value, self.name)
            except ValueError:
                raise ValueError(f"{self.name} = {value!r} is not {self.domain_text()}") from None
            if self.domain is not None:
                ok = self.domain[0] <= x <= self.domain[1]
            elif self.form == "integer":
                ok = float(x).is_integer() and self.low <= x <= self.high
                x = int(x) if ok else x
            elif self.form == "real":
                ok = self.low - 1e-12 <= x <= self.high + 1e-12
            else:
                ok = True
            if not ok:
                raise ValueError(f"{self.name} = {value!r} is not {self.domain_text()}")
            return x
        if self.form == "choice":
            for option in self.choices:
                if value == option or str(option) == str(value):
                    return option
            raise ValueError(f"{self.name} = {value!r} is not {self.domain_text()}")
        if type(value) is not type(self.value) and not (_is_number(value) and _is_number(self.value)):
            raise ValueError(f"{self.name} = {value!r} is not {self.domain_text()}")
        return value

    def _check_robot(self, value: Any) -> dict[str, Any]:
        from grader.exercises.robot_families import FAMILIES

        if not (isinstance(value, dict) and set(value) == {"family", "lengths"}):
            raise ValueError(f"{self.name} is given as {{family: <name>, lengths: {{a1: ..., ...}}}}, got {value!r}")
        family = value["family"]
        if family not in self.choices:
            raise ValueError(f"{self.name}: the family {family!r} is not one of {', '.join(self.choices)}")
        needed = tuple(FAMILIES[family].lengths)
        lengths = value["lengths"]
        if not isinstance(lengths, dict) or set(lengths) != set(needed):
            raise ValueError(f"{self.name}: a {family} has the lengths {', '.join(needed)}, got {lengths!r}")
        out = {}
        for k in needed:
            x = _as_number(lengths[k], f"{self.name}.lengths.{k}")
            if not x > 0:
                raise ValueError(f"{self.name}.lengths.{k} = {x!r} is not a positive length")
            out[k] = x
        return {"family": family, "lengths": out}

    def coerce(self, text: str) -> Any:
        """A value given on the command line (``--set name=value``), read as YAML (a
        number, a word, a list or a mapping) and checked by :meth:`check`.

        >>> ParamSpec("eta", "choice", choices=(50, 80)).coerce("80")
        80
        """
        import yaml

        from .yamlsafe import safe_load

        try:
            value = safe_load(text) if text.strip() else text
        except yaml.YAMLError:
            value = text
        if self.form == "choice" and all(isinstance(c, str) for c in self.choices):
            value = text  # a word as written, even when it reads as a number
        return self.check(value)


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _type_name(x: Any) -> str:
    return "number" if _is_number(x) else type(x).__name__


def _as_number(value: Any, name: str) -> float | int:
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            raise ValueError(f"Expected a number for parameter {name}, got {value!r}") from None
    if not _is_number(value) or not math.isfinite(value):
        raise ValueError(f"Expected a finite number for parameter {name}, got {value!r}")
    return value


def _clean(x: float) -> float:
    """Remove binary noise from grid values (0.1 + 2 * 0.05 -> 0.2, -0.3 + 6 * 0.05 -> 0,
    not 5.55e-17, which a statement would print)."""
    return float(f"{round(x, 12) + 0.0:.12g}")


def evaluate_formula(formula, env: dict[str, Any]) -> float:
    """The value of a derived parameter's formula with the parameters bound."""
    value = formula(env)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"the formula {formula.text!r} gives {value!r}, not a number") from None


@dataclass(frozen=True)
class Constraint:
    """A condition a draw must meet, e.g. ``l1 > l2`` (a formula)."""

    text: str
    formula: Any

    def holds(self, env: dict[str, Any]) -> bool:
        return bool(self.formula(env))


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
        stuck = [c for c in broken if c.formula.names <= fixed.keys()]
        if stuck:  # no draw can help: the values given break it
            given = ", ".join(f"{k} = {fixed[k]!r}" for k in sorted(stuck[0].formula.names))
            raise ConstraintError(f"the given values ({given}) break the template's constraint '{stuck[0].text}'")
        for c in broken:
            failures[c.text] += 1
    worst = max(failures, key=failures.get)
    raise ConstraintError(f"no draw met the constraints in {MAX_DRAWS} tries ('{worst}' failed "
                          f"{failures[worst]} times); widen the parameter ranges or relax the constraint")
