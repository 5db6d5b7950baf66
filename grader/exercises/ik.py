"""Solvers of the inverse-kinematics exercises: Newton-Raphson and gradient iterations
(section 4 of the notes, errata 15-17), closed forms of the planar 2R and 3R arms, and
the equation ``a sin t + b cos t = c`` (section 13.2, eqs. 121-122).

The planar arms' direct kinematics and Jacobian are the closed forms of
:func:`grader.robotics.robots.planar_position` and :func:`~grader.robotics.robots.planar_jacobian`::

    p = (l1 c1 + l2 c12, l1 s1 + l2 s12),  J = [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]]

Targets printed on the sheet are rounded to the millimetre, and the answers are
computed from the printed (rounded) values.
"""

from __future__ import annotations

import math

import numpy as np

from grader.robotics import ik
from grader.robotics.robots import planar_jacobian, planar_position

from .base import Solution, Step, solver
from .format import latex_number as n
from .format import positive_lengths as _lengths
from .format import tex_matrix as _mat
from .format import tex_vector as _vec


def _sq(x: float) -> str:
    """``x^2`` in LaTeX, with parentheses around a negative ``x``."""
    return f"({n(x)})^2" if x < 0 else f"{n(x)}^2"


def _set_tex(values) -> str:
    return r"\left\{" + ",\\ ".join(_vec(v) if np.ndim(v) else n(float(v)) for v in values) + r"\right\}"


# ---------------------------------------------------------------- Newton and gradient
@solver(
    "ik.newton_gradient_2r",
    inputs=("l1", "l2", "qd1_deg", "qd2_deg", "dq1_deg", "dq2_deg", "alpha"),
    outputs=("q1", "q2", "e1_mm", "q1_gradient", "q1_gradient_minus"),
)
def newton_gradient_2r(p):
    """Two Newton-Raphson iterations and one gradient step for a planar 2R target (section 4)::

        q^{k+1} = q^k + J^{-1}(q^k) (p_d - f(q^k))           (eq. 21, erratum 15)
        q^{k+1} = q^k + alpha J^T(q^k) (p_d - f(q^k))        (eq. 23 with erratum 17)

    The target is ``f(q_d)`` rounded to the millimetre, the initial guess
    ``q^0 = q_d + dq`` (degrees in the statement, radians in the iterates).
    """
    l1, l2 = _lengths(p, "l1", "l2")
    alpha = float(p["alpha"])
    qd = np.radians([float(p["qd1_deg"]), float(p["qd2_deg"])])
    q0_deg = np.array([float(p["qd1_deg"]) + float(p["dq1_deg"]), float(p["qd2_deg"]) + float(p["dq2_deg"])])
    q0 = np.radians(q0_deg)
    pd = np.round(planar_position(qd, (l1, l2)), 3)

    def f(q):
        return planar_position(q, (l1, l2))

    def J(q):
        return planar_jacobian(q, (l1, l2))

    newton = ik.newton_raphson(f, J, pd, q0, max_iter=2, tol=0.0)
    if newton.iterations != 2:
        raise ValueError(f"Expected two Newton iterations, the method stopped: {newton.message}")
    it0, it1, it2 = newton.history
    grad = ik.gradient_method(f, J, pd, q0, alpha, max_iter=1, tol=0.0)
    q1g = grad.qs[1]
    J0, J1 = J(it0.q), J(it1.q)
    g0 = J0.T @ it0.error
    steps = [
        Step("Initial error (first-order model around q^k, erratum 15)",
             r"e^0 = p_d - f(q^0),\quad f(q) = \begin{bmatrix} l_1 c_1 + l_2 c_{12} \\ l_1 s_1 + l_2 s_{12} \end{bmatrix}",
             rf"q^0 = {_vec(q0)},\ f(q^0) = {_vec(it0.f)},\ e^0 = {_vec(it0.error)}\ \mathrm{{m}}"),
        Step("Jacobian at q^0", r"J = \begin{bmatrix} -l_1 s_1 - l_2 s_{12} & -l_2 s_{12} \\ l_1 c_1 + l_2 c_{12} & l_2 c_{12} \end{bmatrix}",
             rf"J(q^0) = {_mat(J0)},\ \det J = l_1 l_2 s_2 = {n(float(np.linalg.det(J0)))}"),
        Step("First Newton iteration", r"q^1 = q^0 + J^{-1}(q^0)\,e^0",
             rf"= {_vec(q0)} + {_vec(it0.step)} = {_vec(it1.q)}\ \mathrm{{rad}}"),
        Step("Error after the first iteration", r"e^1 = p_d - f(q^1)",
             rf"f(q^1) = {_vec(it1.f)},\ e^1 = {_vec(it1.error)},\ \|e^1\| = {n(it1.error_norm * 1e3)}\ \mathrm{{mm}}"),
        Step("Second Newton iteration", r"q^2 = q^1 + J^{-1}(q^1)\,e^1",
             rf"J(q^1) = {_mat(J1)},\ q^2 = {_vec(it1.q)} + {_vec(it1.step)} = {_vec(it2.q)}\ \mathrm{{rad}}"),
        Step("One gradient step instead (erratum 17: plus sign with e = p_d - f)",
             r"q^1 = q^0 + \alpha J^T(q^0)\,e^0",
             rf"= {_vec(q0)} + {n(alpha)} \cdot {_vec(g0)} = {_vec(q1g)}\ \mathrm{{rad}}"),
    ]
    answers = {"q1": it1.q, "q2": it2.q, "e1_mm": it1.error_norm * 1e3, "q1_gradient": q1g,
               # predicted mistake: the notes' minus sign with e = p_d - f (erratum 17)
               "q1_gradient_minus": q0 - alpha * g0}
    values = {"px": float(pd[0]), "py": float(pd[1]), "q01_deg": float(q0_deg[0]), "q02_deg": float(q0_deg[1])}
    checks = {"Newton approaches the target": it2.error_norm < it0.error_norm,
              "J(q^1) well conditioned": abs(math.sin(it1.q[1])) > 0.2}
    return Solution(answers, steps, values, checks)


# ----------------------------------------------------------------- closed-form 2R
@solver(
    "ik.planar_2r",
    inputs=("l1", "l2", "q1_deg", "q2_deg", "k2", "beta2_deg"),
    outputs=("c2", "solutions", "reachable2", "solutions_deg"),
)
def planar_2r(p):
    """All inverse-kinematics solutions of a planar 2R arm, and whether a second point is
    reachable (the annulus ``|l1 - l2| <= ||p|| <= l1 + l2``, erratum 51)::

        c2 = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2),  s2 = +-sqrt(1 - c2^2),
        q2 = atan2(s2, c2),  q1 = atan2(y, x) - atan2(l2 s2, l1 + l2 c2)
    """
    l1, l2 = _lengths(p, "l1", "l2")
    q = np.radians([float(p["q1_deg"]), float(p["q2_deg"])])
    x, y = np.round(planar_position(q, (l1, l2)), 3)
    sols = ik.ik_planar_2r(x, y, l1, l2)
    if len(sols) != 2:
        raise ValueError("Expected a target inside the workspace (two solutions), got one on its boundary")
    c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    beta = math.radians(float(p["beta2_deg"]))
    r2 = float(p["k2"]) * (l1 + l2)
    x2, y2 = round(r2 * math.cos(beta), 3), round(r2 * math.sin(beta), 3)
    try:
        ik.ik_planar_2r(x2, y2, l1, l2)
        reachable = True
    except ik.UnreachableError:
        reachable = False
    d2 = math.hypot(x2, y2)
    steps = [
        Step("Cosine of the elbow angle", r"c_2 = \frac{x^2 + y^2 - l_1^2 - l_2^2}{2 l_1 l_2}",
             rf"= \frac{{{_sq(x)} + {_sq(y)} - {_sq(l1)} - {_sq(l2)}}}{{2 \cdot {n(l1)} \cdot {n(l2)}}} = {n(c2)}"),
        Step("Both elbow solutions", r"s_2 = \pm\sqrt{1 - c_2^2},\ q_2 = \mathrm{atan2}(s_2, c_2),\ "
             r"q_1 = \mathrm{atan2}(y, x) - \mathrm{atan2}(l_2 s_2, l_1 + l_2 c_2)",
             rf"{_set_tex(sols)}\ \mathrm{{rad}}"),
        Step("Second point: inside the annulus?", r"|l_1 - l_2| \le \|p'\| \le l_1 + l_2",
             rf"{n(abs(l1 - l2))} \le {n(d2)} \le {n(l1 + l2)}:\ \text{{{'yes' if reachable else 'no'}}}"),
    ]
    answers = {"c2": c2, "solutions": list(sols), "reachable2": reachable,
               # predicted mistake: solutions in degrees
               "solutions_deg": [np.degrees(s) for s in sols]}
    values = {"x": float(x), "y": float(y), "x2": x2, "y2": y2}
    checks = {"solutions reproduce the target": all(np.allclose(planar_position(s, (l1, l2)), [x, y], atol=1e-9) for s in sols),
              "second point not on the boundary": min(abs(d2 - (l1 + l2)), abs(d2 - abs(l1 - l2))) > 0.02 * (l1 + l2)}
    return Solution(answers, steps, values, checks)


# ----------------------------------------------------------------- closed-form 3R
@solver(
    "ik.planar_3r",
    inputs=("l1", "l2", "l3", "q1_deg", "q2_deg", "q3_deg"),
    outputs=("wrist", "c2", "solutions", "wrist_plus"),
)
def planar_3r(p):
    """Planar 3R arm with the end-effector orientation ``phi = q1 + q2 + q3`` given::

        W = (x - l3 cos phi, y - l3 sin phi),  (q1, q2) = 2R IK of W,  q3 = phi - q1 - q2
    """
    l1, l2, l3 = _lengths(p, "l1", "l2", "l3")
    q = np.radians([float(p[k]) for k in ("q1_deg", "q2_deg", "q3_deg")])
    phi_deg = math.remainder(float(p["q1_deg"]) + float(p["q2_deg"]) + float(p["q3_deg"]), 360.0)
    phi = math.radians(phi_deg)
    link2_end = planar_position(q[:2], (l1, l2))  # the tip is l3 further, along phi
    x = round(float(link2_end[0]) + l3 * math.cos(phi), 3)
    y = round(float(link2_end[1]) + l3 * math.sin(phi), 3)
    sols = ik.ik_planar_3r(x, y, phi, l1, l2, l3)
    if len(sols) != 2:
        raise ValueError("Expected a wrist point inside the 2R workspace (two solutions)")
    wrist = np.array([x - l3 * math.cos(phi), y - l3 * math.sin(phi)])
    c2 = (wrist @ wrist - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    steps = [
        Step("Wrist point (back along the last link)", r"W = \begin{bmatrix} x - l_3\cos\phi \\ y - l_3\sin\phi \end{bmatrix}",
             rf"= \begin{{bmatrix}} {n(x)} - {n(l3)}\cos({n(phi)}) \\ {n(y)} - {n(l3)}\sin({n(phi)}) \end{{bmatrix}} = {_vec(wrist)}\ \mathrm{{m}}"),
        Step("Planar 2R for the wrist", r"c_2 = \frac{W_x^2 + W_y^2 - l_1^2 - l_2^2}{2 l_1 l_2}", rf"= {n(c2)}"),
        Step("All solutions", r"q_2 = \mathrm{atan2}(\pm\sqrt{1 - c_2^2}, c_2),\ "
             r"q_1 = \mathrm{atan2}(W_y, W_x) - \mathrm{atan2}(l_2 s_2, l_1 + l_2 c_2),\ q_3 = \phi - q_1 - q_2",
             rf"{_set_tex(sols)}\ \mathrm{{rad}}"),
    ]

    answers = {"wrist": wrist, "c2": c2, "solutions": list(sols),
               # predicted mistake: stepping forward along the last link instead of back
               "wrist_plus": np.array([x + l3 * math.cos(phi), y + l3 * math.sin(phi)])}
    values = {"x": x, "y": y, "phi_deg": phi_deg}
    checks = {"solutions reproduce the pose": all(
        np.allclose(planar_position(s, (l1, l2, l3)), [x, y], atol=1e-9) and abs(math.remainder(sum(s) - phi, 2 * math.pi)) < 1e-9 for s in sols)}
    return Solution(answers, steps, values, checks)
