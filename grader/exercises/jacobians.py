"""Solvers of the Jacobian and mobility exercises (sections 5-6 of the notes, errata 19-23).

Analytic Jacobian ``J = dr/dq`` (eq. 24); geometric Jacobian, column i::

    revolute:  [z_{i-1} x (p_E - p_{i-1}); z_{i-1}]      prismatic:  [z_{i-1}; 0]

in base-frame components (errata 19-20); components in frame k are
``kJ = blockdiag(0R_k^T, 0R_k^T) 0J`` (erratum 21). Mobility at a configuration:
``det J`` (``det(J J^T)`` for m < n, erratum 22), the rank, ``R(J)`` (achievable task
velocities), ``N(J)`` (joint velocities without task motion, and the joint
accelerations giving ``r_ddot = J q_ddot = 0`` from rest), ``N(J^T)`` (task directions
along which no velocity is possible).

Symbolic Jacobians and singularity analyses are computed once per robot family with
symbolic lengths (cached) and the sampled lengths substituted; numeric answers come
from the numeric routines of :mod:`grader.robotics`.
"""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np
import sympy as sp

from grader.robotics import differential as dif
from grader.robotics import dh
from grader.robotics import jacobians as jac
from grader.robotics import mobility as mob

from .base import Solution, Step, solver
from .format import clean as _clean
from .format import latex_number as n
from .format import tex_matrix as _mat
from .format import tex_vector as _vec
from .helpers import at, clean_answers, configuration, tex_sym
from .robot_families import dh_table_markdown, exact_lengths, family_table, symbolic_family, symbolic_frames

__all__ = [
    "anthropomorphic_elbow_singularity",
    "anthropomorphic_geometric",
    "planar_3r_analytic",
    "planar_3r_position_mobility",
    "scara_geometric",
    "spherical_arm_mobility",
]

TWO_PI = 2.0 * math.pi
GEOMETRIC = (r"J_i = \begin{bmatrix} z_{i-1} \times (p_E - p_{i-1}) \\ z_{i-1} \end{bmatrix}\ \text{(revolute)},\quad "
             r"J_i = \begin{bmatrix} z_{i-1} \\ 0 \end{bmatrix}\ \text{(prismatic)}")


def _basis(B) -> list[list[float]]:
    """Columns of a basis matrix as a list of vectors; a single vector is scaled so its
    largest entry is +1 (any basis of the same span is graded right)."""
    B = np.asarray(B, dtype=float)
    vecs = [B[:, j] for j in range(B.shape[1])]
    if len(vecs) == 1:
        v = vecs[0]
        vecs = [v / v[np.argmax(np.abs(v))]]
    return [_clean(v).tolist() for v in vecs]


def _span_tex(vectors) -> str:
    if not vectors:
        return r"\{0\}"
    return r"\mathrm{span}\left\{" + ",\\ ".join(_vec(v) for v in vectors) + r"\right\}"


@functools.lru_cache(maxsize=None)
def _generic(family: str, rows: tuple | None, frame: int = 0):
    """Symbolic (lengths as symbols) geometric Jacobian rows of a family, its
    singularity condition and analysis (the analysis only for square or wide J)."""
    table, syms, _ = symbolic_family(family)
    J = jac.geometric_jacobian(table, frame=frame or None)
    J = J if rows is None else J[list(rows), :]
    return table, syms, sp.ImmutableMatrix(J)


@functools.lru_cache(maxsize=None)
def _analysis(family: str, rows: tuple) -> mob.SingularityAnalysis:
    table, _, J = _generic(family, rows)
    return mob.singular_configurations(sp.Matrix(J), table.joint_symbols, joint_types="".join(table.joint_types))


@functools.lru_cache(maxsize=None)
def _condition(family: str, rows: tuple):
    table, _, J = _generic(family, rows)
    return mob.singularity_condition(sp.Matrix(J), table.joint_symbols)


def _with_lengths(expr, family: str, values: tuple):
    _, syms, _ = symbolic_family(family)
    return expr.xreplace(dict(zip(syms, values)))


def _values_mod_2pi(eq: mob.JointEquation) -> list[float]:
    """All values in [0, 2 pi) of ``lhs = value + k period``."""
    v = float(eq.value)
    if eq.period is None:
        return [v % TWO_PI]
    P = float(eq.period)
    count = int(round(TWO_PI / P))
    if abs(count * P - TWO_PI) > 1e-9:
        raise ValueError(f"Expected a period dividing 2 pi, got {eq.period}")
    return sorted(((v + k * P) % TWO_PI) for k in range(count))


def _eq_tex(eq: mob.JointEquation) -> str:
    per = f" + k\\,{sp.latex(eq.period)}" if eq.period is not None else ""
    return f"{sp.latex(eq.lhs)} = {sp.latex(eq.value)}{per}"


# --------------------------------------------------------------------------- planar 3R (x, y, phi)
@functools.lru_cache(maxsize=None)
def _planar_3r_task():
    """r = (p_x, p_y, q1 + q2 + q3) and J = dr/dq with symbolic lengths."""
    table, _, frames = symbolic_family("planar-3r")
    r = sp.Matrix([frames[3][0, 3], frames[3][1, 3], sum(table.joint_symbols)])
    return sp.ImmutableMatrix(r), sp.ImmutableMatrix(jac.analytic_jacobian(r, table.joint_symbols))


@solver(
    "jacobians.planar_3r_analytic",
    inputs=("l1", "l2", "l3", "q1_deg", "q2_deg", "q3_deg", "dq1", "dq2", "dq3"),
    outputs=("J_sym", "J_num", "det_J", "J1_num", "r_dot", "J1_num_wrong_rotation"),
)
def planar_3r_analytic(p):
    """Planar 3R arm, task ``r = (x, y, phi)`` with ``phi = q1 + q2 + q3``::

        J = dr/dq = [[-l1 s1 - l2 s12 - l3 s123, -l2 s12 - l3 s123, -l3 s123],
                     [ l1 c1 + l2 c12 + l3 c123,  l2 c12 + l3 c123,  l3 c123],
                     [1, 1, 1]],   det J = l1 l2 s2,
        1J = blockdiag(0R_1^T (2x2), 1) J,   r_dot = J q_dot
    """
    L = exact_lengths(p, "l1", "l2", "l3")
    table = family_table("planar-3r", L)
    qs = table.joint_symbols
    q = configuration(p, ("q1_deg", "q2_deg", "q3_deg"), "RRR")
    qdot = np.array([float(p[k]) for k in ("dq1", "dq2", "dq3")])
    r_gen, J_gen = _planar_3r_task()
    r, J_sym = (sp.Matrix(_with_lengths(M, "planar-3r", L)) for M in (r_gen, J_gen))
    J_num = jac.geometric_jacobian(table, q)[[0, 1, 5], :]
    J1_num = jac.geometric_jacobian(table, q, frame=1)[[0, 1, 5], :]
    R1 = dh.frames(table, q)[1][:3, :3]
    wrong = np.vstack([R1[:2, :2] @ J_num[:2], J_num[2:]])  # 0R_1 J instead of 0R_1^T J (erratum 21)
    det_J = _with_lengths(_condition("planar-3r", (0, 1, 5)), "planar-3r", L)
    r_dot = dif.task_velocity(J_num, qdot)
    steps = [
        Step("Task vector from the direct kinematics",
             r"r(q) = \begin{bmatrix} p_x \\ p_y \\ \phi \end{bmatrix}\ (\phi = q_1 + q_2 + q_3)",
             "= " + tex_sym(r)),
        Step("Analytic Jacobian (eq. 24)", r"J(q) = \frac{\partial r}{\partial q}", "= " + tex_sym(J_sym)),
        Step("At the configuration", rf"\bar q = {_vec(q)}\ \mathrm{{rad}}", rf"J(\bar q) = {_mat(J_num)}"),
        Step("Determinant", r"\det J = l_1 l_2 s_2", "= " + tex_sym(det_J),
             note="It does not depend on q1 (a base rotation) nor on q3 (the last link only adds a rigid offset)."),
        Step("Components in frame 1 (erratum 21: multiply by the transpose)",
             r"{}^1J = \begin{bmatrix} {}^0R_1^T & 0 \\ 0 & 1 \end{bmatrix} J,\quad {}^0R_1 = R_z(q_1)",
             rf"{{}}^0R_1(\bar q) = {_mat(R1)},\quad {{}}^1J(\bar q) = {_mat(J1_num)}",
             note="phi_dot is a rotation rate about z, which R_z(q1) leaves unchanged."),
        Step("Task velocity", r"\dot r = J(\bar q)\,\dot q",
             rf"= {_mat(J_num)} {_vec(qdot)} = {_vec(r_dot)}\ (\mathrm{{m/s, m/s, rad/s}})"),
    ]
    answers = {"J_sym": J_sym, "J_num": J_num, "det_J": det_J, "J1_num": J1_num, "r_dot": r_dot,
               "J1_num_wrong_rotation": wrong}
    checks = {"symbolic and numeric Jacobians agree": bool(np.allclose(
        at(J_sym, qs, q), J_num))}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- anthropomorphic (geometric)
@solver(
    "jacobians.anthropomorphic_geometric",
    inputs=("d1", "a2", "a3", "q1_deg", "q2_deg", "q3_deg", "dq1", "dq2", "dq3"),
    outputs=("JA_sym", "JL_num", "JL1_sym", "det_JL", "v", "JA_shifted", "JL1_wrong_rotation"),
)
def anthropomorphic_geometric(p):
    """Geometric Jacobian of the anthropomorphic arm (all joints revolute)::

        J_A = [z0 z1 z2] = [[0, s1, s1], [0, -c1, -c1], [1, 0, 0]],
        J_L = [z0 x (p - p0), z1 x (p - p1), z2 x (p - p2)],
        1J_L = 0R_1^T J_L = [[0, -(a2 s2 + a3 s23), -a3 s23], [0, a2 c2 + a3 c23, a3 c23],
                             [-(a2 c2 + a3 c23), 0, 0]],
        det J_L = -a2 a3 s3 (a2 c2 + a3 c23),   v = J_L q_dot
    """
    L = exact_lengths(p, "d1", "a2", "a3")
    table = family_table("anthropomorphic", L)
    qs = table.joint_symbols
    q = configuration(p, ("q1_deg", "q2_deg", "q3_deg"), "RRR")
    qdot = np.array([float(p[k]) for k in ("dq1", "dq2", "dq3")])
    _, _, J6 = _generic("anthropomorphic", None)
    J_sym = sp.Matrix(_with_lengths(J6, "anthropomorphic", L))
    JA_sym = J_sym[3:, :]
    _, _, J1 = _generic("anthropomorphic", (0, 1, 2), 1)
    JL1_sym = sp.Matrix(_with_lengths(J1, "anthropomorphic", L))
    J_num = jac.geometric_jacobian(table, q)
    F = dh.frames(table, q)
    det_JL = _with_lengths(_condition("anthropomorphic", (0, 1, 2)), "anthropomorphic", L)
    v = dif.task_velocity(J_num[:3], qdot)
    Fs = symbolic_frames("anthropomorphic", L)
    JA_shifted = sp.Matrix.hstack(*(sp.Matrix(Fs[i][:3, 2]) for i in (1, 2, 3)))  # z1 z2 z3: off by one
    R1s = sp.Matrix(Fs[1][:3, :3])
    JL1_wrong = R1s * J_sym[:3, :]  # 0R_1 J instead of 0R_1^T J (erratum 21)
    steps = [
        Step("Geometric Jacobian, column by column (errata 19-20)", GEOMETRIC,
             ",\\ ".join(rf"z_{i} = {_vec(F[i][:3, 2])},\ p_{i} = {_vec(F[i][:3, 3])}" for i in range(3))
             + rf",\ p_E = {_vec(F[3][:3, 3])}\ \mathrm{{m}}"),
        Step("Angular part", r"J_A(q) = \begin{bmatrix} z_0 & z_1 & z_2 \end{bmatrix}", "= " + tex_sym(JA_sym),
             note="z1 and z2 are parallel (joints 2 and 3 are both horizontal), so the last two columns agree."),
        Step("Linear part at the configuration", r"J_L(\bar q) = \begin{bmatrix} z_0 \times (p_E - p_0) & "
             r"z_1 \times (p_E - p_1) & z_2 \times (p_E - p_2) \end{bmatrix}", rf"= {_mat(J_num[:3])}"),
        Step("Linear part in frame 1 (erratum 21)", r"{}^1J_L = {}^0R_1^T\,J_L(q)", "= " + tex_sym(JL1_sym),
             note="Rotating removes q1 from every entry: the determinant is easier in frame 1 and the same as in frame 0."),
        Step("Determinant", r"\det J_L = \det {}^1J_L = -a_2 a_3 s_3 (a_2 c_2 + a_3 c_{23})", "= " + tex_sym(det_JL)),
        Step("Linear velocity", r"v = J_L(\bar q)\,\dot q",
             rf"= {_mat(J_num[:3])} {_vec(qdot)} = {_vec(v)}\ \mathrm{{m/s}}"),
    ]
    answers = {"JA_sym": JA_sym, "JL_num": J_num[:3], "JL1_sym": JL1_sym, "det_JL": det_JL, "v": v,
               "JA_shifted": JA_shifted, "JL1_wrong_rotation": JL1_wrong}
    checks = {"frame-1 Jacobian rotates back": bool(np.allclose(
        F[1][:3, :3] @ at(JL1_sym, qs, q), J_num[:3]))}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- SCARA (geometric, prismatic joint)
@solver(
    "jacobians.scara_geometric",
    inputs=("a1", "a2", "d1", "d4", "q1_deg", "q2_deg", "q3", "q4_deg", "dq1", "dq2", "dq3", "dq4"),
    outputs=("J_sym", "J_num", "twist", "det_task", "J_sym_prismatic_angular"),
)
def scara_geometric(p):
    """Geometric Jacobian of the SCARA arm (RRPR, z_2 = z_3 = -z_0)::

        J = [[-a1 s1 - a2 s12, -a2 s12, 0, 0], [a1 c1 + a2 c12, a2 c12, 0, 0], [0, 0, -1, 0],
             [0, 0, 0, 0], [0, 0, 0, 0], [1, 1, 0, -1]],
        (v, omega) = J q_dot,  det J_(x, y, z, phi) = a1 a2 s2
    """
    L = exact_lengths(p, "a1", "a2", "d1", "d4")
    table = family_table("scara", L)
    q = configuration(p, ("q1_deg", "q2_deg", "q3", "q4_deg"), "RRPR")
    qdot = np.array([float(p[k]) for k in ("dq1", "dq2", "dq3", "dq4")])
    _, _, J6 = _generic("scara", None)
    J_sym = sp.Matrix(_with_lengths(J6, "scara", L))
    J_num = jac.geometric_jacobian(table, q)
    twist = dif.task_velocity(J_num, qdot)
    det_task = _with_lengths(_condition("scara", (0, 1, 2, 5)), "scara", L)
    F = dh.frames(table, q)
    wrong = J_sym.copy()
    wrong[3:, 2] = sp.Matrix([0, 0, -1])  # a prismatic joint given an angular column (erratum 20)
    steps = [
        Step("Geometric Jacobian, column by column (errata 19-20)", GEOMETRIC,
             ",\\ ".join(rf"z_{i} = {_vec(F[i][:3, 2])}" for i in range(4))
             + r":\ z_2 = z_3 = -z_0 \text{ because } \alpha_2 = \pi"),
        Step("Symbolic Jacobian", r"J(q)", "= " + tex_sym(J_sym),
             note="Column 3 (prismatic) is [z_2; 0]; column 4 moves only the orientation: its axis passes through p_E."),
        Step("At the configuration", r"J(\bar q)", rf"= {_mat(J_num)}"),
        Step("End-effector twist", r"\begin{bmatrix} v \\ \omega \end{bmatrix} = J(\bar q)\,\dot q",
             rf"= {_vec(twist)}\ (\mathrm{{m/s}};\ \mathrm{{rad/s}})"),
        Step("Task Jacobian of (x, y, z, phi): rows 1, 2, 3, 6",
             r"\det J_r = a_1 a_2 s_2", "= " + tex_sym(det_task),
             note="Expanding along the last column leaves -1 times -1 times the planar 2R determinant."),
    ]
    answers = {"J_sym": J_sym, "J_num": J_num, "twist": twist, "det_task": det_task,
               "J_sym_prismatic_angular": wrong}
    checks = {"symbolic and numeric Jacobians agree": bool(np.allclose(
        at(J_sym, table.joint_symbols, q), J_num))}
    return Solution(clean_answers(answers), steps, {"dh_table": dh_table_markdown(table)}, checks)


# --------------------------------------------------------------------------- mobility: anthropomorphic elbow
@solver(
    "jacobians.anthropomorphic_elbow_singularity",
    inputs=("d1", "a2", "a3", "q1_deg", "q2_deg", "elbow_deg", "v_feasible", "dqa", "dqb", "v_off"),
    outputs=("det_JL", "rank", "null", "comp", "feasible", "det_JL_negated"),
)
def anthropomorphic_elbow_singularity(p):
    """Mobility of the anthropomorphic arm (task: the position p) at an elbow singularity
    ``q3 in {0, pi}`` with ``a2 c2 + a3 c23 != 0``::

        det J_L = -a2 a3 s3 (a2 c2 + a3 c23),  rank J_L = 2,
        N(J_L) = span{(0, a3 c3, -(a2 + a3 c3))},  N(J_L^T) = span{(c1 c2, s1 c2, s2)} (along the arm)

    The velocity offered is ``v = J_L qdot* (+ v_off * n)`` rounded to the millimetre per
    second; it is feasible iff it lies in R(J_L) = N(J_L^T)^perp (within that rounding).
    """
    L = exact_lengths(p, "d1", "a2", "a3")
    table = family_table("anthropomorphic", L)
    elbow = float(p["elbow_deg"])
    if elbow not in (0.0, 180.0):
        raise ValueError(f"Expected elbow_deg 0 or 180 (an elbow singularity), got {elbow}")
    q = np.radians([float(p["q1_deg"]), float(p["q2_deg"]), elbow])
    J = jac.geometric_jacobian(table, q)[:3]
    a2, a3 = float(L[1]), float(L[2])
    shoulder = a2 * math.cos(q[1]) + a3 * math.cos(q[1] + q[2])
    if abs(shoulder) < 0.04:
        raise ValueError(f"Expected the wrist away from the z0 axis (|a2 c2 + a3 c23| >= 0.04 m), got {shoulder:.3g} m")
    rank = mob.rank(J)
    null = _basis(mob.null_space_basis(J))
    comp = _basis(mob.complementary_basis(J))
    n_dir = np.array(comp[0]) / np.linalg.norm(comp[0])
    qdot_star = np.array([float(p["dqa"]), float(p["dqb"]), 0.0])
    v_raw = J @ qdot_star + (0.0 if int(p["v_feasible"]) else float(p["v_off"])) * n_dir
    v = np.round(v_raw, 3) + 0.0
    residual = abs(float(n_dir @ v)) / float(np.linalg.norm(v))
    feasible = residual < 0.05
    det_JL = _with_lengths(_condition("anthropomorphic", (0, 1, 2)), "anthropomorphic", L)
    steps = [
        Step("Determinant of the linear Jacobian", r"\det J_L = -a_2 a_3 s_3 (a_2 c_2 + a_3 c_{23})", "= " + tex_sym(det_JL),
             note="Zero for s3 = 0 (elbow stretched or folded) or a2 c2 + a3 c23 = 0 (wrist on the z0 axis)."),
        Step("Jacobian at the configuration",
             rf"\bar q = ({n(math.degrees(q[0]))}^\circ, {n(math.degrees(q[1]))}^\circ, {n(elbow)}^\circ)",
             rf"J_L(\bar q) = {_mat(J)},"
             rf"\ a_2 c_2 + a_3 c_{{23}} = {n(shoulder)} \ne 0"),
        Step("Rank", r"\rho(J_L) = \text{number of independent columns}", rf"= {rank}",
             note="Columns 2 and 3 are parallel at s3 = 0; column 1 is orthogonal to both."),
        Step("Null space: joint velocities without end-effector motion", r"N(J_L) = \{\dot q : J_L \dot q = 0\}",
             "= " + _span_tex(null),
             note="Joints 2 and 3 turn in the proportion that keeps the tip still (the first column is independent)."),
        Step("Complementary space: directions with no possible velocity", r"N(J_L^T) = R(J_L)^\perp",
             "= " + _span_tex(comp), note="The direction of the arm from the shoulder: the tip cannot move along it."),
        Step("Is v in the range?", r"v \in R(J_L) \iff n^T v = 0,\ n \in N(J_L^T)",
             rf"v = {_vec(v)},\ \frac{{|n^T v|}}{{\|v\|}} = {n(residual)}:\ \text{{{'yes' if feasible else 'no'}}}"),
    ]
    values = {"dh_table": dh_table_markdown(table), "v1": float(v[0]), "v2": float(v[1]), "v3": float(v[2]),
              "pose_word": "fully stretched" if elbow == 0.0 else "folded back onto the upper arm"}
    checks = {"configuration singular with rank 2": rank == 2,
              "feasibility clear-cut": residual < 0.02 or residual > 0.1}
    answers = {"det_JL": det_JL, "rank": rank, "null": null, "comp": comp, "feasible": feasible,
               "det_JL_negated": -det_JL}
    return Solution(clean_answers(answers), steps, values, checks)


# --------------------------------------------------------------------------- mobility: planar 3R position
def _singular_pairs(analysis: mob.SingularityAnalysis, joints) -> list[list[float]]:
    """The singular (q2, q3) pairs in [0, 2 pi)^2 of a condition in q2, q3 only."""
    if not analysis.complete or analysis.always_singular:
        raise ValueError("Expected a complete singularity analysis, got unsolved factors")
    q2, q3 = joints[1], joints[2]
    out = set()
    for case in analysis.cases:
        vals = {}
        for eq in case:
            if eq.lhs not in (q2, q3):
                raise ValueError(f"Expected conditions on q2 and q3 alone, got {eq}")
            vals[eq.lhs] = _values_mod_2pi(eq)
        if set(vals) != {q2, q3}:
            raise ValueError(f"Expected each singular case to fix q2 and q3, got {[str(e) for e in case]}")
        out |= set(itertools.product(vals[q2], vals[q3]))
    return [list(v) for v in sorted(out)]


@solver(
    "jacobians.planar_3r_position_mobility",
    inputs=("l1", "l2", "l3", "q1_deg", "q2_deg", "q3_deg", "qs1_deg", "qs2_deg", "qs3_deg"),
    outputs=("singular_pairs", "qdd_regular", "rank_s", "null_s", "comp_s"),
)
def planar_3r_position_mobility(p):
    """Planar 3R arm with the task ``r = (x, y)`` only (J is 2 x 3, redundant)::

        J singular  <=>  det(J J^T) = sum of the squared 2x2 minors = 0
                    <=>  l1 l2 s2 + l1 l3 s23 = l3 (l1 s23 + l2 s3) = l2 l3 s3 = 0
                    <=>  s2 = s3 = 0

    At a regular configuration N(J) is one-dimensional: with q_dot = 0,
    ``r_ddot = J q_ddot``, so any q_ddot in N(J) gives zero task acceleration.
    """
    L = exact_lengths(p, "l1", "l2", "l3")
    table = family_table("planar-3r", L)
    qs = table.joint_symbols
    q = configuration(p, ("q1_deg", "q2_deg", "q3_deg"), "RRR")
    qs_bar = configuration(p, ("qs1_deg", "qs2_deg", "qs3_deg"), "RRR")
    analysis = _analysis("planar-3r", (0, 1))
    pairs = _singular_pairs(analysis, qs)
    J = jac.geometric_jacobian(table, q)[:2]
    Js = jac.geometric_jacobian(table, qs_bar)[:2]
    rank_r, rank_s = mob.rank(J), mob.rank(Js)
    qdd = _basis(mob.zero_task_acceleration(J))
    null_s, comp_s = _basis(mob.null_space_basis(Js)), _basis(mob.complementary_basis(Js))
    cond = _with_lengths(_condition("planar-3r", (0, 1)), "planar-3r", L)
    _, _, Jg = _generic("planar-3r", (0, 1))
    J_sym = sp.Matrix(_with_lengths(Jg, "planar-3r", L))
    steps = [
        Step("Position Jacobian (2 x 3)", r"J(q) = \frac{\partial (p_x, p_y)}{\partial q}", "= " + tex_sym(J_sym)),
        Step("Singularity condition for m < n (erratum 22)",
             r"\det(J J^T) = \sum (\text{2x2 minors})^2", "= " + tex_sym(cond),
             note="All three minors must vanish together: l2 l3 s3 = 0 and then l1 (l2 + l3 c3) s2 = 0."),
        Step("Singular configurations", ",\\ ".join(_eq_tex(e) for c in analysis.cases for e in c),
             r"(q_2, q_3) \in \{0, \pi\}^2 \text{ for any } q_1"),
        Step("Zero task acceleration from rest (regular configuration)",
             r"\dot q = 0 \Rightarrow \ddot r = J \ddot q + \dot J \dot q = J \ddot q = 0 \iff \ddot q \in N(J)",
             rf"J(\bar q) = {_mat(J)},\ \rho = {rank_r},\ \ddot q \in {_span_tex(qdd)}"),
        Step("At the singular configuration", r"J(\bar q_s)",
             rf"= {_mat(Js)},\ \rho(J) = {rank_s}"),
        Step("Null space and complementary space there", r"N(J),\ N(J^T)",
             rf"N(J) = {_span_tex(null_s)},\ N(J^T) = {_span_tex(comp_s)}",
             note="N(J^T) is the direction of the (stretched or folded) arm: no velocity along it."),
    ]
    values = {"dh_table": dh_table_markdown(table)}
    checks = {"regular configuration has rank 2": rank_r == 2, "singular configuration has rank 1": rank_s == 1,
              "four singular pairs": len(pairs) == 4}
    answers = {"singular_pairs": pairs, "qdd_regular": qdd[0], "rank_s": rank_s, "null_s": null_s, "comp_s": comp_s}
    return Solution(clean_answers(answers), steps, values, checks)


# --------------------------------------------------------------------------- mobility: spherical arm
@solver(
    "jacobians.spherical_arm_mobility",
    inputs=("d2", "q1_deg", "q2s_deg", "q3"),
    outputs=("det_JP", "q2_singular", "rank", "range", "qdd", "det_JP_negated"),
)
def spherical_arm_mobility(p):
    """Spherical (Stanford) arm RRP, task: the position p::

        det J_P = -q3^2 s2:  singular for q3 = 0 or q2 in {0, pi} (arm along z0),
        at q2 = 0: R(J_P) = span{(c1, s1, 0), (0, 0, 1)},  N(J_P) = span{(q3, d2, 0)}

    From rest, ``r_ddot = J q_ddot``: every q_ddot in N(J_P) gives zero task acceleration.
    """
    (d2,) = exact_lengths(p, "d2")
    table = family_table("spherical-arm", (d2,))
    qs = table.joint_symbols
    q2s = float(p["q2s_deg"])
    if q2s not in (0.0, 180.0):
        raise ValueError(f"Expected q2s_deg 0 or 180 (a singular configuration), got {q2s}")
    q = np.array([math.radians(float(p["q1_deg"])), math.radians(q2s), float(p["q3"])])
    if q[2] <= 0:
        raise ValueError(f"Expected a positive extension q3 [m], got {q[2]}")
    J = jac.geometric_jacobian(table, q)[:3]
    analysis = _analysis("spherical-arm", (0, 1, 2))
    q2 = qs[1]
    q2_cases = [c for c in analysis.cases if len(c) == 1 and c[0].lhs == q2]
    if not analysis.complete or len(q2_cases) != 1:
        raise ValueError("Expected the singularity analysis to give q2 = k pi")
    q2_set = _values_mod_2pi(q2_cases[0][0])
    det_JP = _with_lengths(_condition("spherical-arm", (0, 1, 2)), "spherical-arm", (d2,))
    _, _, Jg = _generic("spherical-arm", (0, 1, 2))
    J_sym = sp.Matrix(_with_lengths(Jg, "spherical-arm", (d2,)))
    rank = mob.rank(J)
    rng_b = _basis(mob.range_basis(J))
    qdd = _basis(mob.zero_task_acceleration(J))
    steps = [
        Step("Position Jacobian", r"J_P(q) = \frac{\partial p}{\partial q}", "= " + tex_sym(J_sym)),
        Step("Determinant", r"\det J_P", "= " + tex_sym(det_JP),
             note="Singular for q3 = 0 (the prismatic joint retracted) or s2 = 0 (the arm along z0)."),
        Step("Values of q2 (for q3 > 0)", ",\\ ".join(_eq_tex(e) for c in analysis.cases for e in c),
             r"q_2 \in \{" + ", ".join(sp.latex(sp.nsimplify(v / math.pi) * sp.pi) for v in q2_set) + r"\}"),
        Step("Jacobian at the singular configuration", r"J_P(\bar q)", rf"= {_mat(J)},\ \rho(J_P) = {rank}"),
        Step("Range: achievable velocities", r"R(J_P)", "= " + _span_tex(rng_b),
             note="Horizontal velocities along (c1, s1) and vertical ones; the horizontal direction (-s1, c1) is lost."),
        Step("Zero task acceleration from rest", r"\ddot r = J_P \ddot q = 0 \iff \ddot q \in N(J_P)",
             "= " + _span_tex(qdd), note="At a regular configuration N(J_P) = {0}: the singular one is needed."),
    ]
    values = {"dh_table": dh_table_markdown(table)}
    checks = {"singular with rank 2": rank == 2, "q2 values 0 and pi": np.allclose(q2_set, [0.0, math.pi])}
    answers = {"det_JP": det_JP, "q2_singular": q2_set, "rank": rank, "range": rng_b, "qdd": qdd[0],
               "det_JP_negated": -det_JP}
    return Solution(clean_answers(answers), steps, values, checks)
