"""Robot families a template can draw a DH table from (the ``robot`` parameter form).

A drawn robot is a plain mapping ``{"family": name, "lengths": {symbol: metres}}``, so
that it is data (JSON in manifests, YAML in templates); :func:`dh_table` turns it into
a :class:`grader.robotics.dh.DHTable` for solvers, and :func:`dh_table_markdown` into
the table printed on the sheet. The tables themselves are those of
:mod:`grader.exercises.kinematics` (imported only when a table is needed, so that
loading a bank stays light).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

__all__ = ["FAMILIES", "Family", "dh_table", "dh_table_markdown", "family_names"]


@dataclass(frozen=True)
class Family:
    title: str
    key: str
    """the family's name in :data:`grader.exercises.kinematics.FAMILIES`"""
    lengths: tuple[str, ...]
    """its constant lengths, drawn from the parameter's range (the order of the factory)"""


FAMILIES: dict[str, Family] = {
    "planar-2r": Family("planar 2R arm", "planar2r", ("l1", "l2")),
    "planar-3r": Family("planar 3R arm", "planar3r", ("l1", "l2", "l3")),
    "prr": Family("PRR arm (a vertical column carrying a planar 2R arm)", "prr", ("a2", "a3")),
    "cylindrical": Family("cylindrical RPP arm", "cylindrical", ("d1",)),
    "scara": Family("SCARA RRPR arm", "scara", ("a1", "a2", "d1", "d4")),
    "anthropomorphic": Family("anthropomorphic RRR arm on a column", "anthropomorphic", ("d1", "a2", "a3")),
    "spherical-arm": Family("spherical RRP arm", "spherical", ("d2",)),
    "stanford": Family("Stanford arm (RRP + spherical wrist)", "stanford", ("d2", "d6")),
}


def family_names() -> list[str]:
    return sorted(FAMILIES)


def family(robot: Mapping[str, Any]) -> Family:
    name = robot.get("family") if isinstance(robot, Mapping) else None
    if name not in FAMILIES:
        raise ValueError(f"Expected a robot family among {family_names()}, got {name!r}")
    return FAMILIES[name]


def length_values(robot: Mapping[str, Any]) -> tuple:
    """The robot's lengths as exact rationals, in the order of its factory."""
    from . import kinematics

    return kinematics.lengths(robot["lengths"], *family(robot).lengths)


def dh_table(robot: Mapping[str, Any]):
    """The DH table of a drawn robot, with its lengths as exact numbers (cached).

    >>> t = dh_table({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}})
    >>> t.n, t.joint_types
    (2, ('R', 'R'))
    """
    from . import kinematics

    return kinematics.family_table(family(robot).key, length_values(robot))


def dh_table_markdown(robot: Mapping[str, Any]) -> str:
    """The DH table as a Markdown table, one row per joint (lengths in m, angles in rad).

    >>> print(dh_table_markdown({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}}))
    | $i$ | $\\alpha_i$ [rad] | $a_i$ [m] | $d_i$ [m] | $\\theta_i$ [rad] |
    |---|---|---|---|---|
    | 1 | 0 | 0.5 | 0 | $q_{1}$ |
    | 2 | 0 | 0.3 | 0 | $q_{2}$ |
    """
    from . import kinematics

    return kinematics.dh_markdown(dh_table(robot))
