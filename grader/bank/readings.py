"""Statements with two honest readings: the checks ``rob1 validate`` warns with.

A part is read two ways when its prompt leaves a convention open: the sign of a torque
(the one that balances gravity, or the one gravity exerts), the frame a vector is
expressed in, degrees or radians. These are heuristics over the template's text and
the answers of drawn variants, documented in ``docs/authoring.md`` ("Sign conventions,
frames and units"); they warn, they never fail a bank:

- **sign**: a `number` part with a unit (a physical quantity: a speed, an angle)
  whose answer is negative in some drawn variant must say what its sign means. The template's statement or the part's prompt must name a sign, a direction
  (:data:`SIGN_CUES`: "with its sign", "positive counterclockwise", "towards", "in the
  base frame", "components", ...), or the prompt ask for a coordinate
  (:data:`COORDINATE_CUES`: "position", "coordinate", "height"). A
  torque or a force (unit `N m`, `N`, ...; also a vector of them), whatever the sign of
  its answer (the other reading is its opposite), must say in the prompt itself who
  acts on what, or give the sign (:data:`ACTION_CUES`: "exerts", "applies", "balance",
  "hold", "reads", "must deliver", ...), since two parts of one statement may ask for
  opposite ones. A part that accepts the other reading (``alternatives:``) has
  said it. A quantity with no unit is defined by its formula (a cosine, a ratio, a
  coefficient) and a vector's entries by its components: neither is checked.
- **angle unit**: a part with no unit that asks for an angle (:data:`ANGLE_WORDS`; not
  for its cosine, its axis or a coefficient, :data:`NOT_ANGLES`) must say radians or
  degrees in its prompt or the statement.
- **alternatives**: an alternative answer that equals the key in a drawn variant
  (the two readings agree there: harmless, but the part then does not tell them apart).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from .schema import PartSpec, Template
from .solve import graded_right

__all__ = ["ACTION_CUES", "ANGLE_UNITS", "ANGLE_WORDS", "COORDINATE_CUES", "NOT_ANGLES", "SIGN_CUES", "angle_unit_stated", "asks_for_angle",
           "can_be_negative", "is_torque_or_force", "reading_warnings", "sign_stated"]

SIGN_CUES = re.compile(
    r"\bsign(?:ed|s)?\b|\bpositive\b|\bnegative\b|clockwise|right-hand|\bdirections?\b|\btowards?\b"
    r"|\bframes?\b|\bcomponents?\b|\baxis\b|\baxes\b|\bmeasured from\b|\bfrom the \$?[xyz]",
    re.IGNORECASE)
"""Words that state a sign convention, a direction or the frame of a vector."""

COORDINATE_CUES = re.compile(r"\bpositions?\b|\bcoordinates?\b|\bheight\b", re.IGNORECASE)
"""Words of a prompt that ask for a coordinate, which has the sign of its axis."""

ACTION_CUES = re.compile(
    r"\bsign(?:ed|s)?\b|\bpositive\b|\bnegative\b|clockwise|\bexert(?:s|ed)?\b|\bappl(?:y|ies|ied)\b"
    r"|\bpush(?:es)?\b|\bbalanc(?:e|es|ing)\b|\bhold(?:s)?\b|\bkeeps?\b|\bmust deliver\b|\brequired\b"
    r"|\bneeded\b|\bon the\b|\breads?\b|\bmeasures?\b|\bgives?\b|\bmagnitudes?\b",
    re.IGNORECASE)
"""Words that say, in a prompt, which body's torque or force is asked for (or its sign)."""

ANGLE_WORDS = re.compile(r"\bangles?\b|\\theta|\\varphi|\\phi\b|\\psi|\\alpha|\\beta|\\gamma|\biterate\b"
                         r"|solutions? \$?\(q_1", re.IGNORECASE)
"""Words of a prompt that asks for an angle."""

NOT_ANGLES = re.compile(r"\bcosine\b|\bsine\b|\\cos\b|\\sin\b|\baxis\b|\bcoefficients?\b|\bdeterminant\b",
                        re.IGNORECASE)
"""Words of a prompt that asks for something of an angle that has no angle unit."""

ANGLE_UNITS = re.compile(r"\bradians?\b|\bdegrees?\b|\brad\b|\\mathrm\{rad|\bdeg\b", re.IGNORECASE)
"""Words that state the unit of an angle."""

_FORCE_UNIT = re.compile(r"^(?:[kmM]?N)(?: ?m)?$")


def can_be_negative(values: Iterable[Any]) -> bool:
    """Whether some entry of some drawn answer is negative (numbers, vectors).

    >>> can_be_negative([1.0, [0.5, -2.0]]), can_be_negative([0.0, 3]), can_be_negative(["x"])
    (True, False, False)
    """
    for value in values:
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            continue
        if arr.size and np.nanmin(arr) < 0:
            return True
    return False


def is_torque_or_force(unit: str) -> bool:
    """Whether a part's unit is that of a torque or a force.

    >>> is_torque_or_force("N m"), is_torque_or_force("N"), is_torque_or_force("m/s")
    (True, True, False)
    """
    return bool(_FORCE_UNIT.match(unit.strip()))


def sign_stated(prompt: str, statement: str, unit: str = "") -> bool:
    """Whether a part says what the sign of its answer means: for a torque or force, in
    its prompt (:data:`ACTION_CUES`); otherwise in its prompt or the statement
    (:data:`SIGN_CUES`).

    >>> sign_stated("The gravity torque at $q$.", "q from the downward vertical", "N m")
    False
    >>> sign_stated("The torque the joint applies to hold the link.", "", "N m")
    True
    >>> sign_stated("The velocity at $t_1$ (with its sign).", "", "deg/s")
    True
    """
    if is_torque_or_force(unit):
        return bool(ACTION_CUES.search(prompt))
    return bool(SIGN_CUES.search(prompt) or SIGN_CUES.search(statement) or COORDINATE_CUES.search(prompt))


def asks_for_angle(prompt: str) -> bool:
    """Whether a prompt asks for an angle (:data:`ANGLE_WORDS`).

    >>> asks_for_angle("The angle $\\\\theta$ of $R_1$."), asks_for_angle("The cosine of the second joint angle.")
    (True, False)
    """
    return bool(ANGLE_WORDS.search(prompt)) and not NOT_ANGLES.search(prompt)


def angle_unit_stated(prompt: str, statement: str) -> bool:
    """Whether the prompt or the statement says radians or degrees.

    >>> angle_unit_stated("The first iterate.", "Work in radians."), angle_unit_stated("The angle.", "")
    (True, False)
    """
    return bool(ANGLE_UNITS.search(prompt) or ANGLE_UNITS.search(statement))


def _part_warnings(template: Template, spec: PartSpec, answers: Sequence[Any],
                   agreeing: dict[int, int]) -> list[str]:
    out = []
    where = f"part {spec.key}"
    force = spec.kind in ("number", "vector") and is_torque_or_force(spec.unit)
    if force and not spec.alternatives and not sign_stated(spec.prompt, template.statement, spec.unit):
        out.append(f"{where}: a torque or force whose prompt does not say who exerts it on what, or its sign (e.g. "
                   "'the torque the joint applies to balance gravity', 'with its sign'); its opposite is another "
                   "reading: state it, or accept the other sign with alternatives:")
    elif not force and spec.kind == "number" and spec.unit and not spec.alternatives and can_be_negative(answers) \
            and not sign_stated(spec.prompt, template.statement, spec.unit):
        out.append(f"{where}: the answer can be negative and neither the prompt nor the statement states a sign "
                   "convention, direction or frame (e.g. 'with its sign', 'positive counterclockwise', "
                   "'in the base frame'); state it")
    if not spec.unit and spec.kind in ("number", "vector", "set", "vector_set") and asks_for_angle(spec.prompt) \
            and not angle_unit_stated(spec.prompt, template.statement):
        out.append(f"{where}: it asks for an angle with no unit, and neither the prompt nor the statement says "
                   "radians or degrees; give the part a unit: (rad or deg) or say it")
    for i, seed in sorted(agreeing.items()):
        alt = spec.alternatives[i]
        out.append(f"{where}: alternative {i + 1} ({alt.answer}) equals the key (first at seed {seed}): the two "
                   "readings agree there, so the part does not tell them apart")
    return out


def reading_warnings(template: Template, questions: Sequence[Any], seeds: Sequence[int] | None = None) -> list[str]:
    """The warnings of :mod:`this module <grader.bank.readings>` for ``template``, from
    its drawn ``questions`` (:class:`~grader.bank.variants.Question`; ``seeds``: their
    seeds, for the messages)."""
    seeds = list(seeds) if seeds is not None else list(range(len(questions)))
    out = []
    for index, spec in enumerate(template.parts):
        answers, agreeing = [], {}
        for q, seed in zip(questions, seeds):
            part = q.parts[index]
            answers.append(part.expected)
            for i, (value, _, _) in enumerate(part.alternatives):
                if i not in agreeing and graded_right(part, value, part.expected):
                    agreeing[i] = seed
        out += _part_warnings(template, spec, answers, agreeing)
    return out
