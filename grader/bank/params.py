"""Parameter specifications of a template and their reproducible sampling.

Forms accepted in YAML (``docs/authoring.md``)::

    bits:  {integer: [10, 16]}            # uniform integer, both ends included; optional step
    eta:   {choice: [50, 80, 100, 160]}   # one of the listed values
    L:     {real: [0.3, 1.2], step: 0.05} # uniform on the grid low, low+step, ..., <= high
    J_m:   {real: [1.0e-5, 9.0e-5], round: 6}   # uniform, rounded to 6 decimals
    k:     {value: 0.05}                  # fixed (a bare scalar means the same)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .rng import Stream

__all__ = ["ParamSpec", "sample_params"]

PARAM_FORMS = ("integer", "real", "choice", "value")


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

    def sample(self, stream: Stream) -> Any:
        if self.form == "value":
            return self.value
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
        if self.form == "choice":
            return "choice " + ", ".join(str(c) for c in self.choices)
        step = f" step {self.step:g}" if self.step else ""
        return f"{self.form} {self.low:g}..{self.high:g}{step}"

    def coerce(self, text: str) -> Any:
        """A value given on the command line (``--set name=value``), typed like the spec."""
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
    try:
        return int(text) if integer else float(text)
    except ValueError:
        kind = "a whole number" if integer else "a number"
        raise ValueError(f"Expected {kind} for parameter {name}, got {text!r}") from None


def _clean(x: float) -> float:
    """Remove binary noise from grid values (0.1 + 2 * 0.05 -> 0.2)."""
    return float(f"{x:.12g}")


def sample_params(specs: tuple[ParamSpec, ...], stream: Stream, fixed: dict[str, Any] | None = None) -> dict[str, Any]:
    """Draw every parameter in order; values in ``fixed`` replace the drawn ones.

    Every parameter is drawn even when fixed, so fixing one leaves the others as
    they were for the same seed.
    """
    fixed = fixed or {}
    drawn = {s.name: s.sample(stream) for s in specs}
    return {name: fixed.get(name, value) for name, value in drawn.items()}
