"""The robot-family template, checked by two routes independent of grader.robotics and
grader.exercises:

- the DH table as the sheet prints it, read back from the statement and multiplied out
  here (so the answers are those of the table the student reads);
- the textbook closed form of each family's tip position (Siciliano et al., Robotics,
  2009, sec. 2.9: eqs. 2.63, 2.65, 2.66, 2.68, and the SCARA, PRR and cylindrical arms
  of figs. 2.26-2.35) with the drawn lengths (so that table is the family's).
"""

import math
import re

import numpy as np
import pytest
import sympy as sp

from grader.answers import expected_plain, grade_answer
from helpers import cases, dh_cell, dh_matrix, question

TEMPLATE = "dh-robot-family-pose"
FAMILIES = {"planar-3r", "prr", "cylindrical", "scara", "anthropomorphic", "spherical-arm", "stanford"}


def printed_table(statement: str) -> tuple[list[list[tuple]], str]:
    """The DH rows (alpha, a, d, theta) as printed, and the joint types the statement names."""
    types = re.search(r"joint types ([RP]+)\)", statement).group(1)
    lines = [ln for ln in statement.splitlines() if re.match(r"\|\s*\d+\s*\|", ln)]
    rows = [[dh_cell(c) for c in ln.strip().strip("|").split("|")[1:]] for ln in lines]
    assert len(rows) == len(types) and all(len(r) == 4 for r in rows), statement
    for i, (row, t) in enumerate(zip(rows, types), start=1):  # joint i's variable in theta (R) or d (P)
        variables = [k for k, c in enumerate(row) if c[0] == "q"]
        assert variables == [3 if t == "R" else 2] and row[variables[0]][1] == i, (i, row)
    return rows, types


def fk(rows, q):
    """Every frame 0T1 ... 0Tn of the printed table at q."""
    T, frames = np.eye(4), []
    for row in rows:
        values = [q[c[1] - 1] + c[2] if c[0] == "q" else c[1] for c in row]
        T = T @ dh_matrix(*values)
        frames.append(T)
    return frames


def textbook_tip(family: str, L: dict, q) -> np.ndarray:
    """The tip position of each family in closed form, from the textbook, not from a table."""
    c, s = math.cos, math.sin
    if family == "planar-3r":  # eq. 2.63
        q1, q2, q3 = q
        return np.array([L["l1"] * c(q1) + L["l2"] * c(q1 + q2) + L["l3"] * c(q1 + q2 + q3),
                         L["l1"] * s(q1) + L["l2"] * s(q1 + q2) + L["l3"] * s(q1 + q2 + q3), 0.0])
    if family == "prr":  # a prismatic column carrying a planar 2R arm
        q1, q2, q3 = q
        return np.array([L["a2"] * c(q2) + L["a3"] * c(q2 + q3), L["a2"] * s(q2) + L["a3"] * s(q2 + q3), q1])
    if family == "cylindrical":
        q1, q2, q3 = q
        return np.array([-s(q1) * q3, c(q1) * q3, L["d1"] + q2])
    if family == "scara":
        q1, q2, q3, _ = q
        return np.array([L["a1"] * c(q1) + L["a2"] * c(q1 + q2), L["a1"] * s(q1) + L["a2"] * s(q1 + q2),
                         L["d1"] - q3 - L["d4"]])
    if family == "anthropomorphic":  # eq. 2.66 on a column of height d1
        q1, q2, q3 = q
        r = L["a2"] * c(q2) + L["a3"] * c(q2 + q3)
        return np.array([c(q1) * r, s(q1) * r, L["d1"] + L["a2"] * s(q2) + L["a3"] * s(q2 + q3)])
    if family == "spherical-arm":  # eq. 2.65
        q1, q2, q3 = q
        return np.array([c(q1) * s(q2) * q3 - s(q1) * L["d2"], s(q1) * s(q2) * q3 + c(q1) * L["d2"], c(q2) * q3])
    if family == "stanford":  # eq. 2.68
        q1, q2, q3, q4, q5, _ = q
        d2, d6 = L["d2"], L["d6"]
        return np.array([
            c(q1) * s(q2) * q3 - s(q1) * d2 + (c(q1) * (c(q2) * c(q4) * s(q5) + s(q2) * c(q5)) - s(q1) * s(q4) * s(q5)) * d6,
            s(q1) * s(q2) * q3 + c(q1) * d2 + (s(q1) * (c(q2) * c(q4) * s(q5) + s(q2) * c(q5)) + c(q1) * s(q4) * s(q5)) * d6,
            c(q2) * q3 + (-s(q2) * c(q4) * s(q5) + c(q2) * c(q5)) * d6])
    raise AssertionError(f"no closed form written for {family}")


def configuration(statement: str, types: str) -> list[float]:
    inside = re.search(r"\\bar q = \((.*?)\)\$", statement).group(1)
    values = [float(re.match(r"\s*(-?[\d.]+)", v).group(1)) for v in inside.split(",\\ ")]
    return [math.radians(v) if t == "R" else v for v, t in zip(values, types)]


@cases("seed", range(80))
def test_family_pose(seed):
    q = question(TEMPLATE, seed)
    arm = q.params["arm"]
    rows, types = printed_table(q.statement)
    qbar = configuration(q.statement, types)
    frames = fk(rows, qbar)
    a = {p.label: p.expected for p in q.parts}
    assert np.allclose(a["a"], frames[1][:3, 3], atol=1e-9)
    assert np.allclose(a["b"], frames[-1][:3, 3], atol=1e-9)
    assert np.allclose(a["b"], textbook_tip(arm["family"], arm["lengths"], qbar), atol=1e-9)
    assert np.allclose(a["c"], frames[-1][:3, :3], atol=1e-9)
    rng = np.random.default_rng(seed)
    qs = sp.symbols(f"q1:{len(types) + 1}")
    for _ in range(5):
        qr = rng.uniform(-2, 2, len(types))
        z = float(a["d"].subs({s: v for s, v in zip(qs, qr)} | {sp.Symbol(s.name, real=True): v for s, v in zip(qs, qr)}))
        assert z == pytest.approx(fk(rows, qr)[-1][2, 3], abs=1e-9)
        assert z == pytest.approx(textbook_tip(arm["family"], arm["lengths"], qr)[2], abs=1e-9)
    for part in q.parts:
        text = expected_plain(part.kind, part.expected, "", part.options)
        assert grade_answer(part.kind, part.expected, text, **part.options).correct


def test_every_family_is_drawn_with_its_lengths():
    drawn = {}
    for s in range(120):
        arm = question(TEMPLATE, s).params["arm"]
        drawn.setdefault(arm["family"], set()).add(tuple(sorted(arm["lengths"])))
    assert set(drawn) == FAMILIES
    # each family always draws the lengths of its closed form (and the 80 seeds above meet every family)
    names = {"planar-3r": ("l1", "l2", "l3"), "prr": ("a2", "a3"), "cylindrical": ("d1",),
             "scara": ("a1", "a2", "d1", "d4"), "anthropomorphic": ("a2", "a3", "d1"), "spherical-arm": ("d2",),
             "stanford": ("d2", "d6")}
    assert drawn == {f: {names[f]} for f in FAMILIES}
    assert {question(TEMPLATE, s).params["arm"]["family"] for s in range(80)} == FAMILIES
