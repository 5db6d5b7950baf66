"""The record that defines an answer kind, and the options a template may set on it.

Everything about a kind is in its :class:`Kind`: how an answer is graded, which
options a part of that kind takes (and how a template's value is checked), the help
a student gets, and how the expected answer prints, in plain text (the syntax a
student types: terminals, feedback, CSV) and in Markdown with LaTeX math (keys). The
registry :data:`grader.answers.KINDS` holds one per kind; the bank's schema, the
practice session's help, sheets, keys and feedback all read it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..verdict import Verdict

__all__ = ["Kind", "Option"]


@dataclass(frozen=True)
class Option:
    """An option a template may set on a part (``rtol: 0.01``)."""

    name: str
    read: Callable[[Any], Any]
    """checks the value a template gives and returns it as the kind takes it; raises
    ValueError saying what was expected"""
    what: str
    """what the option takes, in words, for template authors"""
    required: bool = False


@dataclass(frozen=True)
class Kind:
    """An answer kind: grading, options, help and display in one place.

    ``grade(expected, text, **options) -> Verdict`` takes the options below as keyword
    arguments (their defaults are its own), and also ``unit`` and ``decimal_comma``.
    ``plain(value, options)`` is the expected answer as a student would type it, without
    the unit (:meth:`show_plain` adds it); ``markdown(value, unit, options)`` is the
    expected answer in an answer key, math in ``$...$`` with the unit where the kind
    shows one.
    """

    name: str
    grade: Callable[..., Verdict]
    plain: Callable[[Any, Mapping[str, Any]], str]
    markdown: Callable[[Any, str, Mapping[str, Any]], str]
    help: str
    """what to write, completing "Write ...", e.g. "a vector in brackets\""""
    examples: tuple[str, ...]
    options: tuple[Option, ...] = ()
    units: bool = False
    """a plain number is in the part's unit, and another unit of its dimension is converted"""
    formulas: bool = True
    """answers are formulas (``sqrt(2)/2``), not words"""
    ranged: bool = False
    """a part may declare the ``range`` its numbers lie in (checked by ``rob1 validate``)"""

    def __post_init__(self) -> None:
        keywords = inspect.signature(self.grade).parameters
        missing = [o.name for o in self.options if o.name not in keywords]
        if missing:
            raise TypeError(f"the answer kind {self.name!r} has options {missing} that its grade function does not take")

    def __call__(self, expected: Any, text: object, **options: Any) -> Verdict:
        return self.grade(expected, text, **options)

    @property
    def option_names(self) -> tuple[str, ...]:
        return tuple(o.name for o in self.options)

    @property
    def required_options(self) -> frozenset[str]:
        return frozenset(o.name for o in self.options if o.required)

    def option(self, name: str) -> Option:
        for o in self.options:
            if o.name == name:
                return o
        raise ValueError(f"Expected an option of the kind {self.name} among {list(self.option_names)}, got {name!r}")

    def default(self, name: str) -> Any:
        """The value an option takes when a part does not set it (``inspect.Parameter.empty``
        for a required one): the grade function's own default."""
        self.option(name)
        return inspect.signature(self.grade).parameters[name].default

    def show_plain(self, value: Any, unit: str = "", options: Mapping[str, Any] | None = None) -> str:
        """The expected answer in plain text, with its unit."""
        return f"{self.plain(value, options or {})} {unit}".strip()

    def show_markdown(self, value: Any, unit: str = "", options: Mapping[str, Any] | None = None) -> str:
        """The expected answer as Markdown with LaTeX math."""
        return self.markdown(value, unit, options or {})
