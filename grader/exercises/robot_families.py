"""Robots in exercises: the ``robot`` parameter of a template, exact lengths, the cached
tables and symbolic kinematics of a family, and the DH table as a sheet prints it.

The families are those of the one registry, :data:`grader.robotics.robots.FAMILIES`
(re-exported here as :data:`FAMILIES`, by the names templates use: ``planar-2r``,
``anthropomorphic``, ...). A drawn robot is a plain mapping
``{"family": name, "lengths": {symbol: metres}}``, so that it is data (JSON in
manifests, YAML in templates); :func:`dh_table` turns it into a
:class:`grader.robotics.dh.DHTable` for solvers. :func:`dh_table_markdown` is the one
printer of DH tables: the statement filter ``{{ arm | dh_table }}`` calls it with a
drawn robot, a solver of a named robot with its table.

Link lengths are kept as exact rationals on the 0.1 mm grid (:func:`exact_lengths`), so
that symbolic answers with numeric lengths are exact; the symbolic kinematics of a
family is built once with symbolic lengths and the numbers substituted
(:func:`symbolic_frames`, cached).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from typing import Any

import sympy as sp

from grader.robotics import dh
from grader.robotics.robots import FAMILIES, RobotFamily

from .format import plain_number

__all__ = [
    "FAMILIES",
    "dh_table",
    "dh_table_markdown",
    "exact_lengths",
    "family",
    "family_names",
    "family_table",
    "length_values",
    "symbolic_family",
    "symbolic_frames",
]


def family_names() -> list[str]:
    """The names a ``robot`` parameter may draw, sorted."""
    return sorted(FAMILIES)


def _family(name: str) -> RobotFamily:
    if name not in FAMILIES:
        raise ValueError(f"Expected a robot family among {family_names()}, got {name!r}")
    return FAMILIES[name]


def family(robot: Mapping[str, Any]) -> RobotFamily:
    """The family of a drawn robot."""
    return _family(robot.get("family") if isinstance(robot, Mapping) else None)


def exact_lengths(p, *names) -> tuple[sp.Rational, ...]:
    """Positive lengths from the parameters [m], as exact rationals on the 0.1 mm grid.

    >>> exact_lengths({"a2": 0.45, "a3": 0.3}, "a2", "a3")
    (9/20, 3/10)
    """
    out = []
    for k in names:
        x = float(p[k])
        if not (math.isfinite(x) and x > 0):
            raise ValueError(f"Expected a positive length {k} [m], got {p[k]!r}")
        out.append(sp.Rational(round(x * 10000), 10000))
    return tuple(out)


def length_values(robot: Mapping[str, Any]) -> tuple:
    """The drawn robot's lengths as exact rationals, in the order of its family's lengths."""
    return exact_lengths(robot["lengths"], *family(robot).lengths)


@functools.lru_cache(maxsize=256)
def family_table(name: str, values: tuple) -> dh.DHTable:
    """The DH table of the family ``name`` with the numeric lengths ``values`` (in the
    order of its :attr:`~grader.robotics.robots.RobotFamily.lengths`), cached."""
    return _family(name).table(values)


@functools.lru_cache(maxsize=None)
def symbolic_family(name: str):
    """``(table, length symbols, frames)`` of a family with symbolic lengths: the table,
    its length symbols in the order of the family's lengths, and ``0T_i``, i = 0..n."""
    table = _family(name).table()
    syms = {s.name: s for s in table.parameters}
    return table, tuple(syms[k] for k in FAMILIES[name].lengths), tuple(sp.ImmutableMatrix(F) for F in dh.frames(table))


@functools.lru_cache(maxsize=256)
def symbolic_frames(name: str, values: tuple) -> tuple[sp.ImmutableMatrix, ...]:
    """Symbolic ``0T_i(q)``, i = 0..n, of a family with numeric lengths: built once with
    symbolic lengths by :func:`grader.robotics.dh.frames`, then the lengths substituted."""
    family_table(name, values)  # validates
    _, syms, frames = symbolic_family(name)
    rep = dict(zip(syms, values))
    return tuple(sp.ImmutableMatrix(F.xreplace(rep)) for F in frames)


def dh_table(robot: Mapping[str, Any]) -> dh.DHTable:
    """The DH table of a drawn robot, with its lengths as exact numbers (cached).

    >>> t = dh_table({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}})
    >>> t.n, t.joint_types
    (2, ('R', 'R'))
    """
    return family_table(family(robot).name, length_values(robot))


def _cell(e) -> str:
    """One DH-table entry as Markdown: numbers plain, angles with pi, joint variables named."""
    if not isinstance(e, sp.Basic):  # a plain number of the table
        e = sp.Integer(e) if isinstance(e, int) else sp.Float(float(e))
    if not e.free_symbols:
        if e.has(sp.pi):
            return f"${sp.latex(e)}$"
        return plain_number(float(e), 6)
    (q,) = tuple(e.free_symbols)
    k, c = sp.diff(e, q), e.subs(q, 0)
    text = ("-" if k == -1 else "" if k == 1 else f"{sp.latex(k)}\\,") + sp.latex(q)
    if c != 0:
        text += (" - " if c < 0 else " + ") + (sp.latex(abs(c)) if c.has(sp.pi) else plain_number(abs(float(c)), 6))
    return f"${text}$"


def dh_table_markdown(robot: Mapping[str, Any] | dh.DHTable) -> str:
    """The DH table of a drawn robot (or a :class:`~grader.robotics.dh.DHTable`) as a
    Markdown table, one row per joint (lengths in m, angles in rad).

    >>> print(dh_table_markdown({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}}))
    | $i$ | $\\alpha_i$ [rad] | $a_i$ [m] | $d_i$ [m] | $\\theta_i$ [rad] |
    |---|---|---|---|---|
    | 1 | 0 | 0.5 | 0 | $q_{1}$ |
    | 2 | 0 | 0.3 | 0 | $q_{2}$ |
    >>> print(dh_table_markdown(family_table("prr", (sp.Rational(1, 2), sp.Rational(2, 5)))).splitlines()[2])
    | 1 | 0 | 0 | $q_{1}$ | 0 |
    """
    table = robot if isinstance(robot, dh.DHTable) else dh_table(robot)
    lines = [r"| $i$ | $\alpha_i$ [rad] | $a_i$ [m] | $d_i$ [m] | $\theta_i$ [rad] |", "|---|---|---|---|---|"]
    for i, row in enumerate(table.rows, start=1):
        lines.append(f"| {i} | " + " | ".join(_cell(e) for e in row) + " |")
    return "\n".join(lines)
