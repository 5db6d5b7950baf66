"""The robot-family template, checked against DH products written out here from the
numbers of the printed table (an independent route from grader.robotics.dh)."""

import math
import re

import numpy as np
import pytest
import sympy as sp

from grader.answers import grade_answer
from grader.answers import expected_plain
from grader.exercises.robot_families import FAMILIES, dh_table
from helpers import cases, question

TEMPLATE = "dh-robot-family-pose"


def A(alpha, a, d, theta):
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])


def fk(rows, q, types):
    T, frames = np.eye(4), []
    for (alpha, a, d, theta), qi, t in zip(rows, q, types):
        T = T @ (A(alpha, a, d, theta + qi) if t == "R" else A(alpha, a, d + qi, theta))
        frames.append(T)
    return frames


def numeric_rows(robot):
    """The table's constants with the joint variable set to zero (the table's own offsets kept)."""
    table = dh_table(robot)
    zero = {s: 0 for s in table.joint_symbols}
    return [tuple(float(sp.sympify(e).subs(zero)) for e in row) for row in table.rows], "".join(table.joint_types)


def configuration(statement: str, types: str) -> list[float]:
    inside = re.search(r"\\bar q = \((.*?)\)\$", statement).group(1)
    values = [float(re.match(r"\s*(-?[\d.]+)", v).group(1)) for v in inside.split(",\\ ")]
    return [math.radians(v) if t == "R" else v for v, t in zip(values, types)]


@cases("seed", range(80))
def test_family_pose(seed):
    q = question(TEMPLATE, seed)
    robot = q.params["arm"]
    rows, types = numeric_rows(robot)
    qbar = configuration(q.statement, types)
    frames = fk(rows, qbar, types)
    a = {p.label: p.expected for p in q.parts}
    assert np.allclose(a["a"], frames[1][:3, 3], atol=1e-9)
    assert np.allclose(a["b"], frames[-1][:3, 3], atol=1e-9)
    assert np.allclose(a["c"], frames[-1][:3, :3], atol=1e-9)
    rng = np.random.default_rng(seed)
    qs = sp.symbols(f"q1:{len(types) + 1}")
    for _ in range(5):
        qr = rng.uniform(-2, 2, len(types))
        z = float(a["d"].subs({s: v for s, v in zip(qs, qr)} | {sp.Symbol(s.name, real=True): v for s, v in zip(qs, qr)}))
        assert z == pytest.approx(fk(rows, qr, types)[-1][2, 3], abs=1e-9)
    for part in q.parts:
        text = expected_plain(part.kind, part.expected, "", part.options)
        assert grade_answer(part.kind, part.expected, text, **part.options).correct


def test_every_family_is_drawn_and_lengths_match_the_factories():
    drawn = {question(TEMPLATE, s).params["arm"]["family"] for s in range(120)}
    assert drawn == {"planar-3r", "prr", "cylindrical", "scara", "anthropomorphic", "spherical-arm", "stanford"}
    for name, fam in FAMILIES.items():
        robot = {"family": name, "lengths": {k: 0.3 for k in fam.lengths}}
        assert dh_table(robot).n >= 2
