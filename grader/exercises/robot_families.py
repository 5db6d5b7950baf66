"""Robot families a template can draw a DH table from (the ``robot`` parameter form).

A drawn robot is a plain mapping ``{"family": name, "lengths": {symbol: metres}}``, so
that it is data (JSON in manifests, YAML in templates); :func:`dh_table` turns it into
a :class:`grader.robotics.dh.DHTable` for solvers, and :func:`dh_table_markdown` into
the table printed on the sheet.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

__all__ = ["FAMILIES", "Family", "dh_table", "dh_table_markdown", "family_names"]


@dataclass(frozen=True)
class Family:
    title: str
    factory: str
    """name of the function of :mod:`grader.robotics.robots`"""
    lengths: tuple[str, ...]
    """its constant lengths, drawn from the parameter's range"""


FAMILIES: dict[str, Family] = {
    "planar-2r": Family("planar 2R arm", "planar_2r", ("l1", "l2")),
    "planar-3r": Family("planar 3R arm", "planar_3r", ("l1", "l2", "l3")),
    "prr": Family("PRR arm (vertical column carrying a planar 2R arm)", "prr_arm", ("a2", "a3")),
    "cylindrical": Family("cylindrical RPP arm", "cylindrical_rpp", ("d1",)),
    "scara": Family("SCARA RRPR arm", "scara", ("a1", "a2", "d1", "d4")),
    "anthropomorphic": Family("anthropomorphic RRR arm", "anthropomorphic_arm", ("a2", "a3")),
    "spherical-arm": Family("spherical RRP arm", "spherical_arm", ("d2",)),
    "stanford": Family("Stanford arm (RRP + spherical wrist)", "stanford_arm", ("d2", "d6")),
}


def family_names() -> list[str]:
    return sorted(FAMILIES)


def _key(robot: Mapping[str, Any]) -> tuple:
    return robot["family"], tuple(sorted(robot["lengths"].items()))


@lru_cache(maxsize=256)
def _table(key: tuple):
    from grader.robotics import robots

    family, lengths = key
    return getattr(robots, FAMILIES[family].factory)(**dict(lengths))


def dh_table(robot: Mapping[str, Any]):
    """The DH table of a drawn robot, with its lengths as numbers (cached).

    >>> t = dh_table({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}})
    >>> t.n, t.joint_types
    (2, ('R', 'R'))
    """
    if robot.get("family") not in FAMILIES:
        raise ValueError(f"Expected a robot family among {family_names()}, got {robot.get('family')!r}")
    return _table(_key(robot))


def dh_table_markdown(robot: Mapping[str, Any]) -> str:
    """The DH table as a Markdown table with LaTeX cells, one row per joint.

    >>> print(dh_table_markdown({"family": "planar-2r", "lengths": {"l1": 0.5, "l2": 0.3}}))
    | $i$ | $\\alpha_i$ | $a_i$ [m] | $d_i$ [m] | $\\theta_i$ |
    |---|---|---|---|---|
    | 1 | $0$ | $0.5$ | $0$ | $q_{1}$ |
    | 2 | $0$ | $0.3$ | $0$ | $q_{2}$ |
    """
    import sympy as sp

    def cell(x) -> str:
        x = sp.nsimplify(x) if isinstance(x, float) else x
        if isinstance(x, sp.Float):
            return f"${sp.latex(sp.Float(round(float(x), 6)))}$"
        text = sp.latex(x)
        return f"${text}$"

    table = dh_table(robot)
    lines = [r"| $i$ | $\alpha_i$ | $a_i$ [m] | $d_i$ [m] | $\theta_i$ |", "|---|---|---|---|---|"]
    for i, (alpha, a, d, theta) in enumerate(table.rows, start=1):
        lines.append(f"| {i} | {cell(alpha)} | {cell(a)} | {cell(d)} | {cell(theta)} |")
    return "\n".join(lines)
