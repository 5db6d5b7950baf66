"""Instructor overrides: decisions on single answers that replace the automatic points.

An overrides file is YAML: a list of decisions, each on one part of one student's
submission, giving either the points to award or ``accept: true`` (full points)::

    - student: s002
      part: 2.a
      accept: true
      note: the sign convention of the course notes is also right
    - student: s004
      part: 1.c
      points: 1.5
      note: right method, slip in the last step

``student`` and ``part`` are read as the text written (``00123`` stays ``00123``).
``note`` is optional and is shown to the student in the feedback. The file is checked
strictly (:func:`parse_overrides`); every error names its line. Decisions are applied
after grading (:func:`apply_overrides`): one that matches no graded student or no part
of that student's variant is reported, never dropped in silence.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import yaml

from grader.bank.yamlsafe import SafeLoader

from .grade import GradedSubmission, PartResult, Problem

__all__ = ["AppliedOverride", "Override", "OverrideOutcome", "OverridesError", "apply_overrides", "load_overrides",
           "parse_overrides"]

MAX_OVERRIDES_BYTES = 1_000_000
_FIELDS = ("student", "part", "points", "accept", "note")
_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")


class OverridesError(ValueError):
    """An overrides file that cannot be used; the message names the file and the line."""


@dataclass(frozen=True)
class Override:
    """One instructor decision: ``points`` for the part, or ``accept`` (full points)."""

    student: str
    part: str
    points: float | None = None
    accept: bool = False
    note: str = ""
    line: int = 0
    """the line of the file where the decision starts (1-based)"""
    source: Path | None = None

    def where(self) -> str:
        """``FILE line N``, for messages to the instructor."""
        return f"{self.source or '<overrides>'} line {self.line}"

    def awarded(self, part_points: float) -> float:
        """The points this decision gives a part worth ``part_points``."""
        return part_points if self.accept else float(self.points or 0.0)

    def to_dict(self) -> dict:
        return {"student": self.student, "part": self.part, "points": self.points, "accept": self.accept,
                "note": self.note, "line": self.line}


@dataclass(frozen=True)
class AppliedOverride:
    override: Override
    automatic: float
    """the points the automatic grading gave"""
    earned: float
    """the points after the decision"""

    def to_dict(self) -> dict:
        return {**self.override.to_dict(), "automatic": self.automatic, "earned": self.earned}


@dataclass
class OverrideOutcome:
    graded: list[GradedSubmission]
    """the graded submissions with every matching decision applied"""
    applied: list[AppliedOverride] = field(default_factory=list)
    unmatched: list[Problem] = field(default_factory=list)
    """decisions that matched no graded student, or no part of the student's variant"""

    def to_dict(self, file: str | Path | None = None) -> dict:
        """The decisions applied and those that matched nothing, with the overrides file
        they came from (``"overrides"`` in ``rob1 grade --json``)."""
        return {"file": str(file) if file else None, "applied": [a.to_dict() for a in self.applied],
                "unmatched": [p.to_dict() for p in self.unmatched]}


# -- reading -------------------------------------------------------------------------

def load_overrides(path: str | Path) -> list[Override]:
    """Read and check an overrides file (see the module docstring for the format)."""
    path = Path(path)
    try:
        if not path.is_file():
            raise OverridesError(f"no overrides file at {path}")
        raw = path.read_bytes()
    except OSError as exc:
        raise OverridesError(f"cannot read the overrides file {path} ({exc.strerror or exc})") from None
    if len(raw) > MAX_OVERRIDES_BYTES:
        raise OverridesError(f"{path}: the file is larger than {MAX_OVERRIDES_BYTES:,} bytes")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise OverridesError(f"{path}: the file is not UTF-8 text (byte {exc.start})") from None
    return parse_overrides(text, path)


def parse_overrides(text: str, source: Path | None = None) -> list[Override]:
    """The decisions in ``text``, checked strictly; an empty file is no decisions.

    Raises :class:`OverridesError` naming the line of the first error: not a list,
    an entry that is not a mapping, an unknown or missing field, both or neither of
    ``points`` and ``accept``, points that are not a number of at least 0,
    ``accept`` other than ``true``, or two decisions on the same student and part.
    """
    name = str(source or "<overrides>")
    root = _compose(text, name)
    if root is None:
        return []
    if not isinstance(root, yaml.SequenceNode):
        raise OverridesError(f"{name} line {_line(root)}: the file must be a list of decisions "
                             "(each '- student: ..., part: ..., points: ... or accept: true')")
    overrides: list[Override] = []
    seen: dict[tuple[str, str], int] = {}
    for node in root.value:
        o = _override(node, name, source)
        first = seen.setdefault((o.student, o.part), o.line)
        if first != o.line:
            raise OverridesError(f"{name} line {o.line}: a second decision on {o.student} {o.part} "
                                 f"(the first is on line {first}); keep one")
        overrides.append(o)
    return overrides


def _compose(text: str, name: str) -> yaml.Node | None:
    try:
        loader = SafeLoader(text)
        try:
            return loader.get_single_node()
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or "it cannot be read"
        raise OverridesError(f"{name}{where}: not valid YAML ({problem})") from None
    except RecursionError:
        raise OverridesError(f"{name}: the file is nested too deeply") from None


def _line(node: yaml.Node) -> int:
    return node.start_mark.line + 1


def _override(node: yaml.Node, name: str, source: Path | None) -> Override:
    """One entry of the list, checked."""
    line = _line(node)
    if not isinstance(node, yaml.MappingNode):
        raise OverridesError(f"{name} line {line}: each decision is a mapping with student, part, "
                             "and points or accept")
    fields: dict[str, yaml.Node] = {}
    for key, value in node.value:
        if not isinstance(key, yaml.ScalarNode):
            raise OverridesError(f"{name} line {_line(key)}: a field name must be plain text")
        k = key.value
        if k not in _FIELDS:
            raise OverridesError(f"{name} line {_line(key)}: unknown field {k!r}; the fields are "
                                 f"{', '.join(_FIELDS)}")
        if k in fields:
            raise OverridesError(f"{name} line {_line(key)}: the field '{k}' appears twice")
        fields[k] = value
    for required in ("student", "part"):
        if required not in fields:
            raise OverridesError(f"{name} line {line}: the field '{required}' is missing")
    student = _text(fields["student"], "student", name)
    part = _text(fields["part"], "part", name)
    note = _text(fields["note"], "note", name, allow_empty=True) if "note" in fields else ""
    if ("points" in fields) == ("accept" in fields):
        raise OverridesError(f"{name} line {line}: give either 'points: X' or 'accept: true' "
                             f"for {student} {part}, {'not both' if 'points' in fields else 'one of them'}")
    points = _points(fields["points"], name) if "points" in fields else None
    if "accept" in fields:
        _accept(fields["accept"], name)
    return Override(student, part, points, "accept" in fields, note, line, source)


def _text(node: yaml.Node, what: str, name: str, allow_empty: bool = False) -> str:
    if not isinstance(node, yaml.ScalarNode):
        raise OverridesError(f"{name} line {_line(node)}: '{what}' must be one piece of text")
    value = "" if node.tag == "tag:yaml.org,2002:null" else node.value.strip()
    if not value and not allow_empty:
        raise OverridesError(f"{name} line {_line(node)}: '{what}' is empty")
    return value


def _points(node: yaml.Node, name: str) -> float:
    text = node.value.strip() if isinstance(node, yaml.ScalarNode) else ""
    if not _NUMBER.match(text) or not math.isfinite(float(text)):
        raise OverridesError(f"{name} line {_line(node)}: 'points' must be a number, got "
                             f"{text[:40] or 'a list or mapping'!r}")
    value = float(text)
    if value < 0:
        raise OverridesError(f"{name} line {_line(node)}: 'points' must be at least 0, got {text}")
    return value


def _accept(node: yaml.Node, name: str) -> None:
    text = node.value.strip().lower() if isinstance(node, yaml.ScalarNode) else ""
    if text != "true":
        raise OverridesError(f"{name} line {_line(node)}: 'accept' can only be true (to keep the automatic "
                             f"points, remove the decision), got {text[:40] or 'a list or mapping'!r}")


# -- applying ------------------------------------------------------------------------

def apply_overrides(graded: Sequence[GradedSubmission], overrides: Sequence[Override]) -> OverrideOutcome:
    """Every decision applied to the graded submission and part it names.

    The part's earned points become the decision's (full points for ``accept``), so
    totals, gradebooks and feedback follow. A decision that names no graded student,
    or a part the student's variant does not have, is returned in ``unmatched`` as a
    :class:`Problem` with its line. Raises :class:`OverridesError` when a decision
    gives more points than its part is worth.
    """
    by_student = {g.student: g for g in graded}
    decisions: dict[str, dict[str, Override]] = {}
    outcome = OverrideOutcome([])
    for o in overrides:
        g = by_student.get(o.student)
        if g is None:
            outcome.unmatched.append(Problem(o.source, f"line {o.line}: no graded submission of student "
                                             f"'{o.student}'; the decision on {o.part} was not applied", o.student))
            continue
        part = next((p for p in g.parts if p.key == o.part), None)
        if part is None:
            keys = ", ".join(p.key for p in g.parts)
            outcome.unmatched.append(Problem(o.source, f"line {o.line}: the variant of '{o.student}' has no part "
                                             f"{o.part} (its parts are {keys}); the decision was not applied",
                                             o.student))
            continue
        if o.points is not None and o.points > part.points + 1e-9:
            raise OverridesError(f"{o.where()}: {o.points:g} points for {o.student} {o.part}, which is worth "
                                 f"{part.points:g}; give at most {part.points:g}")
        decisions.setdefault(o.student, {})[o.part] = o
    for g in graded:
        mine = decisions.get(g.student)
        if not mine:
            outcome.graded.append(g)
            continue
        parts = []
        for p in g.parts:
            o = mine.get(p.key)
            if o is None:
                parts.append(p)
                continue
            earned = round(o.awarded(p.points), 4)
            outcome.applied.append(AppliedOverride(o, p.earned, earned))
            parts.append(_decided(p, o, earned))
        outcome.graded.append(replace(g, parts=tuple(parts)))
    return outcome


def _decided(part: PartResult, override: Override, earned: float) -> PartResult:
    automatic = part.earned if part.override is None else part.automatic
    return replace(part, earned=earned, override=override, automatic=automatic)
