"""Solvers of the Denavit-Hartenberg and direct-kinematics exercises (section 3 of the
notes, errata 11-14).

Standard DH convention: row i is ``(alpha_i, a_i, d_i, theta_i)`` and::

    A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
        = [[c_t, -s_t c_a,  s_t s_a, a c_t],
           [s_t,  c_t c_a, -c_t s_a, a s_t],
           [  0,      s_a,      c_a,     d],
           [  0,        0,        0,     1]],      0T_n = A_1 A_2 ... A_n

The robots are the families of :data:`grader.robotics.robots.FAMILIES`, through
:mod:`.robot_families`: link lengths sampled on a 0.1 mm grid and kept as exact
rationals, so the symbolic answers (``p(q)`` with numeric lengths) are exact; symbolic
kinematics built once per family with symbolic lengths and the numbers substituted.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp

from grader.robotics import dh

from .base import Solution, Step, solver
from .format import latex_number as n
from .format import plain_number
from .format import tex_matrix as _mat
from .format import tex_vector as _vec
from .helpers import at, clean_answers, configuration, tex_sym
from .robot_families import (
    dh_table,
    dh_table_markdown,
    exact_lengths,
    family,
    family_table,
    length_values,
    symbolic_family,
    symbolic_frames,
)

__all__ = [
    "anthropomorphic_dk",
    "family_pose",
    "scara_dk",
    "stanford_dk",
    "which_dh_table",
]

DH_FORMULA = (r"A_i = R_z(\theta_i) T_z(d_i) T_x(a_i) R_x(\alpha_i) = "
              r"\begin{bmatrix} c_{\theta_i} & -s_{\theta_i} c_{\alpha_i} & s_{\theta_i} s_{\alpha_i} & a_i c_{\theta_i} \\ "
              r"s_{\theta_i} & c_{\theta_i} c_{\alpha_i} & -c_{\theta_i} s_{\alpha_i} & a_i s_{\theta_i} \\ "
              r"0 & s_{\alpha_i} & c_{\alpha_i} & d_i \\ 0 & 0 & 0 & 1 \end{bmatrix}")


def _q_tex(q, joint_types: str) -> str:
    parts = [(f"{n(math.degrees(x))}^\\circ" if t == "R" else rf"{n(x)}\ \mathrm{{m}}") for x, t in zip(q, joint_types)]
    return r"\bar q = (" + ",\\ ".join(parts) + ")"


def _product_steps(table: dh.DHTable, q: np.ndarray, upto: int) -> list[Step]:
    A = dh.numeric_chain(table).transforms(q)
    steps = [Step("Homogeneous transform of each DH row (standard convention)", DH_FORMULA,
                  _q_tex(q, "".join(table.joint_types)) + ":\\ "
                  + ",\\ ".join(f"A_{i + 1} = {_mat(A[i])}" for i in range(upto)))]
    return steps


# --------------------------------------------------------------------------- anthropomorphic
@solver(
    "kinematics.anthropomorphic_dk",
    inputs=("d1", "a2", "a3", "q1_deg", "q2_deg", "q3_deg"),
    outputs=("p_elbow", "p_tip", "R_tip", "p_sym", "p_tip_reversed"),
)
def anthropomorphic_dk(p):
    """Direct kinematics of an anthropomorphic arm on a column of height d1::

        0T_2 = A_1 A_2,  0T_3 = A_1 A_2 A_3,
        p(q) = (c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23), d1 + a2 s2 + a3 s23)
    """
    L = exact_lengths(p, "d1", "a2", "a3")
    table = family_table("anthropomorphic", L)
    q = configuration(p, ("q1_deg", "q2_deg", "q3_deg"), "RRR")
    F = dh.frames(table, q)
    A = dh.numeric_chain(table).transforms(q)
    p_sym = sp.Matrix(symbolic_frames("anthropomorphic", L)[3][:3, 3])
    reversed_T = A[2] @ A[1] @ A[0]
    steps = _product_steps(table, q, 3) + [
        Step("Elbow frame", r"{}^0T_2 = A_1 A_2", rf"= {_mat(F[2])},\quad {{}}^0p_2 = {_vec(F[2][:3, 3])}\ \mathrm{{m}}"),
        Step("End-effector frame", r"{}^0T_3 = {}^0T_2 A_3",
             rf"= {_mat(F[3])},\quad {{}}^0p_3 = {_vec(F[3][:3, 3])}\ \mathrm{{m}}",
             note="The orientation 0R_3 is the upper-left 3x3 block, the position the last column."),
        Step("Position as a function of q", r"p(q) = {}^0T_3(q)[1{:}3, 4]", "= " + tex_sym(p_sym)),
    ]
    answers = {"p_elbow": F[2][:3, 3], "p_tip": F[3][:3, 3], "R_tip": F[3][:3, :3], "p_sym": p_sym,
               # predicted mistake: the product taken from the tip to the base
               "p_tip_reversed": reversed_T[:3, 3]}
    checks = {"symbolic and numeric positions agree": bool(np.allclose(
        at(p_sym, table.joint_symbols, q).ravel(), F[3][:3, 3]))}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- SCARA
@solver(
    "kinematics.scara_dk",
    inputs=("a1", "a2", "d1", "d4", "q1_deg", "q2_deg", "q3", "q4_deg"),
    outputs=("T_tip", "p_sym", "r11", "A2", "T_tip_reversed", "r11_plus"),
)
def scara_dk(p):
    """Direct kinematics of a SCARA arm (RRPR, alpha_2 = pi)::

        p(q) = (a1 c1 + a2 c12, a1 s1 + a2 s12, d1 - q3 - d4),
        0R_4 = [[c, s, 0], [s, -c, 0], [0, 0, -1]],  c, s of q1 + q2 - q4
    """
    L = exact_lengths(p, "a1", "a2", "d1", "d4")
    table = family_table("scara", L)
    q = configuration(p, ("q1_deg", "q2_deg", "q3", "q4_deg"), "RRPR")
    T = dh.forward_kinematics(table, q)
    A = dh.numeric_chain(table).transforms(q)
    F = symbolic_frames("scara", L)
    p_sym, r11 = sp.Matrix(F[4][:3, 3]), F[4][0, 0]
    q1, q2, q3, q4 = table.joint_symbols
    A2 = dh.dh_transform(*table.rows[1])
    steps = _product_steps(table, q, 4) + [
        Step("Direct kinematics", r"{}^0T_4 = A_1 A_2 A_3 A_4", rf"= {_mat(T)}"),
        Step("Symbolic position", r"p(q) = {}^0T_4(q)[1{:}3, 4]", "= " + tex_sym(p_sym),
             note="z_2 points down (alpha_2 = pi), so increasing q3 lowers the end-effector."),
        Step("Symbolic orientation",
             r"{}^0R_4 = R_z(q_1 + q_2)\,R_x(\pi)\,R_z(q_4) = \begin{bmatrix} c & s & 0 \\ s & -c & 0 \\ 0 & 0 & -1 \end{bmatrix}",
             rf"c = \cos(q_1 + q_2 - q_4),\quad r_{{11}} = {tex_sym(r11)}"),
        Step("Second DH row with alpha_2 = pi", r"A_2(q_2) = R_z(q_2) T_x(a_2) R_x(\pi)", "= " + tex_sym(A2)),
    ]
    answers = {"T_tip": T, "p_sym": p_sym, "r11": r11, "A2": A2,
               # predicted mistakes: reversed product; the flipped z axis ignored
               "T_tip_reversed": A[3] @ A[2] @ A[1] @ A[0], "r11_plus": sp.cos(q1 + q2 + q4)}
    checks = {"r11 matches the numeric transform": abs(float(at(r11, table.joint_symbols, q)[0]) - T[0, 0]) < 1e-9}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- Stanford arm
@solver(
    "kinematics.stanford_dk",
    inputs=("d2", "d6", "q1_deg", "q2_deg", "q3", "q4_deg", "q5_deg", "q6_deg"),
    outputs=("p_wrist", "R36", "R06", "p_tip", "p_wrist_sym", "R36_transposed"),
)
def stanford_dk(p):
    """Direct kinematics of the Stanford arm (RRP + spherical wrist)::

        p_W = 0p_3 = (c1 s2 q3 - s1 d2, s1 s2 q3 + c1 d2, c2 q3),
        3R_6 = [[c4c5c6 - s4s6, -c4c5s6 - s4c6, c4s5], [s4c5c6 + c4s6, -s4c5s6 + c4c6, s4s5], [-s5c6, s5s6, c5]],
        0R_6 = 0R_3 3R_6,  0p_6 = p_W + d6 0R_6 (0, 0, 1)
    """
    L = exact_lengths(p, "d2", "d6")
    table = family_table("stanford", L)
    q = configuration(p, ("q1_deg", "q2_deg", "q3", "q4_deg", "q5_deg", "q6_deg"), "RRPRRR")
    if q[2] <= 0:
        raise ValueError(f"Expected a positive extension q3 [m], got {q[2]}")
    F = dh.frames(table, q)
    R36 = F[3][:3, :3].T @ F[6][:3, :3]
    pw_sym = sp.Matrix(symbolic_frames("stanford", L)[3][:3, 3])
    steps = _product_steps(table, q, 6) + [
        Step("Wrist centre (origin of frames 3, 4, 5)", r"{}^0T_3 = A_1 A_2 A_3",
             rf"= {_mat(F[3])},\quad p_W = {_vec(F[3][:3, 3])}\ \mathrm{{m}}"),
        Step("Symbolic wrist centre", r"p_W(q) = {}^0T_3(q)[1{:}3, 4]", "= " + tex_sym(pw_sym)),
        Step("Spherical wrist orientation", r"{}^3R_6 = \left(A_4 A_5 A_6\right)[1{:}3, 1{:}3]", rf"= {_mat(R36)}"),
        Step("End-effector", r"{}^0T_6 = {}^0T_3\,A_4 A_5 A_6",
             rf"= {_mat(F[6])},\quad {{}}^0R_6 = {{}}^0R_3\,{{}}^3R_6",
             note="0p_6 = p_W + d6 z_6: the tool sits d6 beyond the wrist centre along the approach axis."),
    ]
    answers = {"p_wrist": F[3][:3, 3], "R36": R36, "R06": F[6][:3, :3], "p_tip": F[6][:3, 3], "p_wrist_sym": pw_sym,
               "R36_transposed": R36.T}
    checks = {"tip is d6 beyond the wrist centre": bool(np.allclose(F[6][:3, 3] - F[3][:3, 3],
                                                                   float(L[1]) * F[6][:3, 2]))}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- which table?
_WHICH = {
    # family: (lengths taken from the parameters La, Lb, Lc, joint types)
    "cylindrical": (("La",), "RPP"),
    "prr": (("La", "Lb"), "PRR"),
    "spherical-arm": (("Lb",), "RRP"),
    "anthropomorphic": (("Lc", "La", "Lb"), "RRR"),
}
LETTERS = "ABCD"


def _mutations(table: dh.DHTable) -> list[tuple[str, dh.DHTable]]:
    """Plausible wrong tables: each changes one thing a student gets wrong."""
    rows = [list(r) for r in table.rows]
    joints = set(table.joint_symbols)
    out = []

    def make(what, new_rows):
        try:
            out.append((what, dh.DHTable([tuple(r) for r in new_rows], table.joint_types, table.joint_symbols)))
        except ValueError:
            pass

    for i, (alpha, a, d, theta) in enumerate(rows):
        if alpha != 0 and alpha != sp.pi:
            make(f"alpha_{i + 1} sign", [r if j != i else [-alpha, a, d, theta] for j, r in enumerate(rows)])
        if alpha == 0:
            make(f"alpha_{i + 1} = pi/2", [r if j != i else [sp.pi / 2, a, d, theta] for j, r in enumerate(rows)])
        if (a != 0) != (d != 0) and not ((a.free_symbols | d.free_symbols) & joints):
            make(f"a_{i + 1} <-> d_{i + 1}", [r if j != i else [alpha, d, a, theta] for j, r in enumerate(rows)])
        make(f"theta_{i + 1} + pi/2", [r if j != i else [alpha, a, d, theta + sp.pi / 2] for j, r in enumerate(rows)])
    for i in range(len(rows) - 1):  # alpha written on the neighbouring row
        if rows[i][0] != rows[i + 1][0]:
            new = [list(r) for r in rows]
            new[i][0], new[i + 1][0] = rows[i + 1][0], rows[i][0]
            make(f"alpha_{i + 1} <-> alpha_{i + 2}", new)
    return out


def _differs(f, g, lengths_values, joint_types: str, rng: np.random.Generator, samples: int = 12) -> bool:
    """Do two compiled positions ``f(q1, q2, q3, *lengths)`` differ somewhere?"""
    for _ in range(samples):
        q = [rng.uniform(-np.pi, np.pi) if t == "R" else rng.uniform(0.1, 1.0) for t in joint_types]
        if not np.allclose(np.asarray(f(*q, *lengths_values), dtype=float).ravel(),
                           np.asarray(g(*q, *lengths_values), dtype=float).ravel(), atol=1e-9):
            return True
    return False


@functools.lru_cache(maxsize=None)
def _symbolic_candidates(name: str):
    """The family's table with symbolic lengths and its p(q) compiled, then each mutation
    with its p(q) (symbolic and compiled): ``(syms, f_target, [(what, table, p, f)])``."""
    table, syms, frames = symbolic_family(name)
    args = [*table.joint_symbols, *syms]
    f_target = sp.lambdify(args, sp.Matrix(frames[-1][:3, 3]), "numpy")
    muts = []
    for what, t in _mutations(table):
        pos = sp.ImmutableMatrix(dh.end_effector_position(t))
        muts.append((what, t, pos, sp.lambdify(args, sp.Matrix(pos), "numpy")))
    return syms, f_target, tuple(muts)


@solver(
    "kinematics.which_dh_table",
    inputs=("robot", "La", "Lb", "Lc", "shuffle", "qa_deg", "qb_deg", "qc_deg", "da", "db"),
    outputs=("letter", "R_tip", "A2", "R_tip_transposed"),
)
def which_dh_table(p):
    """Which of four DH tables reproduces a given direct kinematics p(q)?

    The right table is the family's textbook one; each wrong table changes one entry
    (an alpha's sign, a and d swapped, a theta offset, an alpha on the wrong row) and is
    kept only if its position ``0T_3(q)[1:3, 4]`` differs from the target's (checked
    numerically with the sampled lengths at random configurations). Then ``0R_3`` at a
    configuration and ``A_2(q_2)`` of the right table.
    """
    name = str(p["robot"])
    if name not in _WHICH:
        raise ValueError(f"Expected robot among {sorted(_WHICH)}, got {name!r}")
    names, types = _WHICH[name]
    L = exact_lengths(p, *names)
    table = family_table(name, L)
    syms, f_target, muts = _symbolic_candidates(name)
    rep = dict(zip(syms, L))
    Lf = [float(x) for x in L]
    rng = np.random.default_rng(int(p["shuffle"]))
    picked = []
    for k in rng.permutation(len(muts)):
        w, t_sym, pos, f = muts[int(k)]
        if not _differs(f, f_target, Lf, types, rng):
            continue
        t = t_sym.subs({s.name: v for s, v in rep.items()})
        if any(t.rows == u.rows for _, u, _ in picked):
            continue
        picked.append((w, t, sp.Matrix(pos.xreplace(rep))))
        if len(picked) == 3:
            break
    if len(picked) < 3:
        raise ValueError(f"Expected at least three wrong tables for {name}, got {len(picked)}")
    slot = int(rng.integers(4))
    p_sym = sp.Matrix(symbolic_frames(name, L)[3][:3, 3])
    tables = [t for _, t, _ in picked]
    tables.insert(slot, table)
    positions = [pos for _, _, pos in picked]
    positions.insert(slot, p_sym)
    letter = LETTERS[slot].lower()
    angles = iter(float(p[k]) for k in ("qa_deg", "qb_deg", "qc_deg"))
    extensions = iter(float(p[k]) for k in ("da", "db"))
    raw = [next(angles) if t == "R" else next(extensions) for t in types]
    q = np.array([math.radians(x) if t == "R" else x for x, t in zip(raw, types)])
    T = dh.forward_kinematics(table, q)
    A2 = dh.dh_transform(*table.rows[1])
    steps = [
        Step("Position of each candidate", r"p(q) = \left(A_1 A_2 A_3\right)[1{:}3, 4]",
             ",\\ ".join(rf"\text{{{LETTERS[i]}}}: p(q) = {tex_sym(pos)}" for i, pos in enumerate(positions))),
        Step("The table that reproduces the given kinematics", "", rf"\text{{Table {LETTERS[slot]}}}",
             note="Wrong tables: " + "; ".join(w for w, _, _ in picked) + "."),
        Step("Orientation at the configuration", r"{}^0R_3 = \left(A_1 A_2 A_3\right)[1{:}3, 1{:}3]",
             _q_tex(q, types) + rf":\ {_mat(T[:3, :3])}"),
        Step("Second row", r"A_2(q_2)", "= " + tex_sym(A2)),
    ]
    values = {f"table_{LETTERS[i].lower()}": dh_table_markdown(t) for i, t in enumerate(tables)}
    values.update({"p_tex": tex_sym(p_sym), "joint_types": types,
                   "q_text": ", ".join((f"{plain_number(x)}°" if t == "R" else f"{plain_number(x)} m")
                                       for x, t in zip(raw, types))})
    rng_check = np.random.default_rng(7)
    chains = [dh.numeric_chain(t) for t in tables]
    same = [not _differs(lambda *x, c=c: c(x[:3])[:3, 3], f_target, Lf, types, rng_check) for c in chains]
    checks = {"exactly one table matches": sum(same) == 1 and same[slot]}
    answers = {"letter": letter, "R_tip": T[:3, :3], "A2": A2, "R_tip_transposed": T[:3, :3].T}
    return Solution(clean_answers(answers), steps, values, checks)


# --------------------------------------------------------------------------- any robot family
_REVOLUTE_DEG = tuple(range(-150, 151, 15))
_PRISMATIC_M = tuple(round(0.1 + 0.05 * k, 2) for k in range(9))


def _pick(seed: int, i: int, choices: tuple):
    """The i-th joint value of a configuration, from its integer seed (SHA-256, so the
    same on every machine)."""
    import hashlib

    digest = hashlib.sha256(f"rob1/config/{int(seed)}/{i}".encode()).digest()
    return choices[int.from_bytes(digest[:8], "big") % len(choices)]


@solver(
    "kinematics.family_pose",
    inputs=("arm", "config"),
    outputs=("p_frame2", "p_tip", "R_tip", "z_sym", "p_tip_reversed"),
)
def family_pose(p):
    """Direct kinematics of a robot drawn from a family (the ``robot`` parameter): the
    origin of frame 2 and the end-effector pose at a configuration, and the height of
    the end effector as a function of the joint variables."""
    robot = p["arm"]
    key, values = family(robot).name, length_values(robot)
    table = dh_table(robot)
    types = "".join(table.joint_types)
    q = np.array([math.radians(_pick(p["config"], i, _REVOLUTE_DEG)) if t == "R" else _pick(p["config"], i, _PRISMATIC_M)
                  for i, t in enumerate(types)])
    A = dh.numeric_chain(table).transforms(q)
    T = np.eye(4)
    frames = []
    for Ai in A:
        T = T @ Ai
        frames.append(T)
    reversed_T = np.eye(4)
    for Ai in A:
        reversed_T = Ai @ reversed_T  # A_n ... A_1: the classic wrong order
    z = symbolic_frames(key, values)[-1][2, 3]
    z_at = float(at(z, table.joint_symbols, q)[0])
    steps = _product_steps(table, q, len(A)) + [
        Step("Origin of frame 2", r"{}^0T_2 = A_1 A_2,\quad {}^0p_2 = {}^0T_2[1{:}3, 4]", rf"= {_vec(frames[1][:3, 3])}\ \mathrm{{m}}"),
        Step(f"End-effector pose: the product of all {len(A)} transforms, in order",
             rf"{{}}^0T_{len(A)} = A_1 \cdots A_{len(A)}", rf"= {_mat(frames[-1])}"),
        Step("Height of the end effector as a function of q", rf"z(q) = {{}}^0T_{len(A)}[3, 4]", rf"= {tex_sym(z)}"),
    ]
    answers = clean_answers({
        "p_frame2": frames[1][:3, 3], "p_tip": frames[-1][:3, 3], "R_tip": frames[-1][:3, :3], "z_sym": z,
        "p_tip_reversed": reversed_T[:3, 3],
    })
    checks = {"z(q) at the configuration is the height of the end effector": abs(z_at - frames[-1][2, 3]) < 1e-9}
    q_text = ",\\ ".join(f"{math.degrees(x):g}^\\circ" if t == "R" else f"{x:g}\\ \\mathrm{{m}}" for x, t in zip(q, types))
    return Solution(answers, steps, values={"q_text": q_text, "n": len(A), "joint_types": types}, checks=checks)
