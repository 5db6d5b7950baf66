"""Solvers of the rotation and angular-velocity exercises (sections 7.2-7.4 of the notes,
errata 24, 25 and 42): RPY angles to and from rotation matrices with the singular case,
the map ``omega = T(phi) phi_dot`` of an Euler sequence, and a rotation at constant
angular velocity about the axis of ``R_A^T R_B``.

Angles are given in degrees in the statements (parameters ``*_deg``) and answered in
radians; matrices printed in statements are rounded to four decimals.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from grader.robotics import angular_rates as ar
from grader.robotics import rotations as rt

from .base import Solution, Step, solver
from .format import latex_expr, latex_matrix
from .format import latex_number as n
from .format import tex_vector as _vec

PHI = sp.symbols("phi1 phi2 phi3", real=True)
"""Symbols of the Euler angles in symbolic answers (declared as phi1, phi2, phi3)."""

_AXIS_NAME = {"X": "x", "Y": "y", "Z": "z"}


def _rad(p, *names) -> list[float]:
    return [math.radians(float(p[k])) for k in names]


def _shown(M, decimals: int = 4) -> str:
    """A matrix as printed on the sheet: entries with ``decimals`` decimals (``0``, ``1``
    and ``-1`` written as such), never ``-0`` nor powers of ten."""
    A = np.round(np.asarray(M, dtype=float), decimals) + 0.0
    rows = [" & ".join(str(int(x)) if x.is_integer() else f"{x:.{decimals}f}" for x in row) for row in A.tolist()]
    return r"\begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"


def _angles(v) -> str:
    return r"\left(" + ",\\ ".join(n(float(x)) for x in v) + r"\right)"


# ----------------------------------------------------------------------- RPY <-> R
@solver(
    "rotations.rpy_conversions",
    inputs=("roll_deg", "pitch_deg", "yaw_deg", "roll2_deg", "pitch2_deg", "yaw2_deg",
            "roll3_deg", "yaw3_deg", "pitch3_sign"),
    outputs=("R", "rpy_solutions", "singular_combination", "singular_value",
             "R_xyz_order", "singular_negated_value"),
)
def rpy_conversions(p):
    """RPY angles to a rotation matrix and back (section 7.3, DESIGN conventions).

    ``R = Rz(yaw) Ry(pitch) Rx(roll)``; for a regular ``R`` (``cos pitch != 0``)::

        pitch = atan2(-r31, +-sqrt(r32^2 + r33^2)),
        roll = atan2(r32 / c_pitch, r33 / c_pitch),   yaw = atan2(r21 / c_pitch, r11 / c_pitch)

    two solutions ``(roll, pitch, yaw)`` and ``(roll + pi, pi - pitch, yaw + pi)``. At
    ``pitch = +pi/2`` only ``roll - yaw`` is determined, at ``-pi/2`` only ``roll + yaw``
    (``R = Rz(yaw -+ roll) Ry(+-pi/2)``).
    """
    roll, pitch, yaw = _rad(p, "roll_deg", "pitch_deg", "yaw_deg")
    R = rt.matrix_from_rpy(roll, pitch, yaw)
    rpy2 = _rad(p, "roll2_deg", "pitch2_deg", "yaw2_deg")
    R2 = rt.matrix_from_rpy(*rpy2)
    sol2 = rt.rpy_from_matrix(R2)
    if sol2.singular:
        raise ValueError(f"Expected a regular second orientation (|pitch2| < 90 deg), got pitch2 = {p['pitch2_deg']}")
    sign3 = int(p["pitch3_sign"])
    if sign3 not in (1, -1):
        raise ValueError(f"Expected pitch3_sign = 1 or -1, got {p['pitch3_sign']!r}")
    roll3, yaw3 = _rad(p, "roll3_deg", "yaw3_deg")
    R3 = rt.matrix_from_rpy(roll3, sign3 * math.pi / 2, yaw3)
    sol3 = rt.rpy_from_matrix(R3)
    if not sol3.singular:
        raise RuntimeError("the third orientation should be singular")
    combination = "a" if sol3.sign == 1 else "b"  # a) roll + yaw, b) roll - yaw
    value = float(sol3.value)
    other = rt.matrix_from_euler("XYZ", [roll, pitch, yaw])  # Rx Ry Rz: the product in the wrong order

    sols = [np.asarray(s, dtype=float) for s in sol2.solutions]
    c_first = math.cos(sols[0][1])
    which = "+" if sign3 == 1 else "-"
    steps = [
        Step("Rotation matrix from the RPY angles (fixed axes x, y, z = moving Z, Y', X'')",
             r"R = R_z(\gamma)R_y(\beta)R_x(\alpha) = \begin{bmatrix} c_\beta c_\gamma & c_\gamma s_\beta s_\alpha - s_\gamma c_\alpha"
             r" & c_\gamma s_\beta c_\alpha + s_\gamma s_\alpha \\ c_\beta s_\gamma & s_\gamma s_\beta s_\alpha + c_\gamma c_\alpha"
             r" & s_\gamma s_\beta c_\alpha - c_\gamma s_\alpha \\ -s_\beta & c_\beta s_\alpha & c_\beta c_\alpha \end{bmatrix}",
             rf"(\alpha, \beta, \gamma) = {_angles([roll, pitch, yaw])}:\ R = {_shown(R)}"),
        Step("Pitch of the second matrix (two signs of the square root)",
             r"\beta = \mathrm{atan2}\left(-r_{31}, \pm\sqrt{r_{32}^2 + r_{33}^2}\right)",
             rf"r_{{31}} = {n(R2[2, 0])}:\ \beta \in \{{{n(sols[0][1])},\ {n(sols[1][1])}\}}",
             note="cos(beta) != 0, so the representation is regular: exactly two solutions."),
        Step("Roll and yaw for each pitch",
             r"\alpha = \mathrm{atan2}\left(\frac{r_{32}}{c_\beta}, \frac{r_{33}}{c_\beta}\right),\quad"
             r"\gamma = \mathrm{atan2}\left(\frac{r_{21}}{c_\beta}, \frac{r_{11}}{c_\beta}\right)",
             rf"c_\beta = {n(c_first)}:\ {_angles(sols[0])};\quad c_\beta = {n(-c_first)}:\ {_angles(sols[1])}"),
        Step("Third matrix: r31 = -sin(beta) = " + ("-1" if sign3 == 1 else "+1") + ", a singular case",
             rf"\beta = {which}\frac{{\pi}}{{2}}:\ R = R_z(\gamma)R_y({which}\tfrac{{\pi}}{{2}})R_x(\alpha)"
             rf" = R_z(\gamma {'-' if sign3 == 1 else '+'} \alpha)R_y({which}\tfrac{{\pi}}{{2}})",
             rf"\text{{only }} \alpha {'-' if sign3 == 1 else '+'} \gamma \text{{ is determined}}:\ "
             rf"\alpha {'-' if sign3 == 1 else '+'} \gamma = \mathrm{{atan2}}({'' if sign3 == 1 else '-'}r_{{12}}, r_{{22}})"
             rf" = {n(value)}\ \mathrm{{rad}}",
             note="R_y(pi/2) R_x(a) = R_z(-a) R_y(pi/2) and R_y(-pi/2) R_x(a) = R_z(a) R_y(-pi/2)."),
    ]
    answers = {"R": R, "rpy_solutions": sols, "singular_combination": combination, "singular_value": value,
               # predicted mistakes
               "R_xyz_order": other, "singular_negated_value": -value}
    checks = {
        "both solutions give R2": all(np.allclose(rt.matrix_from_rpy(*s), R2, atol=1e-9) for s in sols),
        "the combination gives R3": bool(np.allclose(
            rt.matrix_from_rpy(value - sol3.sign * 0.3, sign3 * math.pi / 2, 0.3), R3, atol=1e-9)),
    }
    values = {"R2_tex": _shown(R2), "R3_tex": _shown(R3)}
    return Solution(answers, steps, values, checks)


# ------------------------------------------------------------- T(phi) of a sequence
def _product_tex(seq: str) -> str:
    return r"\,".join(rf"R_{_AXIS_NAME[a]}(\phi_{i + 1})" for i, a in enumerate(seq))


@solver(
    "rotations.euler_rate_mapping",
    inputs=("seq", "phi1_deg", "phi2_deg", "phi3_deg", "rate1", "rate2", "rate3", "w1", "w2", "w3"),
    outputs=("T", "det_T", "singular_phi2", "omega", "rates", "T_body", "det_zero"),
)
def euler_rate_mapping(p):
    """``omega = T(phi) phi_dot`` for a moving-axis Euler sequence ``a1 a2 a3`` (section 7.4).

    From ``S(omega) = R_dot R^T`` (eq. 42) with ``R = R_a1(phi1) R_a2(phi2) R_a3(phi3)``::

        T(phi) = [e_a1,  R_a1(phi1) e_a2,  R_a1(phi1) R_a2(phi2) e_a3]   (base frame)

    ``det T = -sin(phi2)`` (proper sequences) or ``+-cos(phi2)`` (Tait-Bryan); the
    representation is singular where it vanishes. ``phi_dot = T^{-1} omega`` elsewhere.
    """
    seq = rt.check_euler_sequence(str(p["seq"]))
    if seq == "RPY":
        raise ValueError("Expected a moving-axis Euler sequence such as ZYZ, got 'RPY' (see rpy-angular-velocity)")
    T_sym = ar.euler_rate_matrix(seq, list(PHI))
    det_sym = ar.euler_rate_determinant(seq, list(PHI))
    sing = ar.euler_rate_singularities(seq)
    angles = _rad(p, "phi1_deg", "phi2_deg", "phi3_deg")
    if sing.contains(angles[1], tol=math.radians(5)):
        raise ValueError(f"Expected phi2 away from the singular values of {seq}, got {p['phi2_deg']} deg")
    rates = np.array([float(p[k]) for k in ("rate1", "rate2", "rate3")])
    w_star = np.array([float(p[k]) for k in ("w1", "w2", "w3")])
    T_num = ar.euler_rate_matrix(seq, angles)
    omega = ar.omega_from_euler_rates(seq, angles, rates)
    back = ar.euler_rates_from_omega(seq, angles, w_star)
    a1, a2, a3 = (_AXIS_NAME[a] for a in seq)
    steps = [
        Step("Angular velocity as the sum of the rates about the successive (moving) axes",
             rf"S(\omega) = \dot R R^T,\ R = {_product_tex(seq)}\ \Rightarrow\ "
             rf"\omega = e_{a1}\dot\phi_1 + R_{a1}(\phi_1) e_{a2}\dot\phi_2 + R_{a1}(\phi_1)R_{a2}(\phi_2) e_{a3}\dot\phi_3",
             rf"T(\phi) = {latex_matrix(T_sym)}"),
        Step("Determinant and singularities", r"\det T(\phi) = 0",
             rf"\det T = {latex_expr(det_sym)} = 0 \iff \phi_2 \in \{{{', '.join(sp.latex(v) for v in sing.exact)}\}}"
             r" \pmod{2\pi}"),
        Step("Angular velocity at the given angles and rates", r"\omega = T(\phi)\dot\phi",
             rf"T = {_shown(T_num)},\ \omega = {_shown(T_num)}{_vec(rates)} = {_vec(omega)}\ \mathrm{{rad/s}}"),
        Step("Rates for the given angular velocity (det T != 0 here)", r"\dot\phi = T(\phi)^{-1}\omega",
             rf"\det T = {n(float(np.linalg.det(T_num)))},\ \dot\phi = {_vec(back)}\ \mathrm{{rad/s}}"),
    ]
    answers = {"T": T_sym, "det_T": det_sym, "singular_phi2": list(sing.values), "omega": omega, "rates": back,
               # predicted mistakes: omega in the rotated frame instead of the base frame; det T = 0
               "T_body": ar.euler_rate_matrix(seq, list(PHI), frame="body"), "det_zero": sp.Integer(0)}
    checks = {"T rates = omega": bool(np.allclose(T_num @ back, w_star, atol=1e-9))}
    values = {"product_tex": _product_tex(seq)}
    return Solution(answers, steps, values, checks)


# ------------------------------------------------------------------- RPY rates
@solver(
    "rotations.rpy_angular_velocity",
    inputs=("roll_deg", "pitch_deg", "yaw_deg", "roll_rate", "pitch_rate", "yaw_rate", "w1", "w2", "w3"),
    outputs=("T", "omega", "R_dot", "rates", "det_T", "omega_rates_only", "zero"),
)
def rpy_angular_velocity(p):
    """Angular velocity from RPY rates and back (eqs. 36, 40-41; erratum 25)::

        omega = T_RPY(beta, gamma) (alpha_dot, beta_dot, gamma_dot),
        T_RPY = [[c_b c_g, -s_g, 0], [c_b s_g, c_g, 0], [-s_b, 0, 1]],   det T_RPY = cos(beta)

    ``R_dot = S(omega) R``; ``(alpha_dot, beta_dot, gamma_dot) = T_RPY^{-1} omega`` for
    ``cos(beta) != 0``.
    """
    angles = _rad(p, "roll_deg", "pitch_deg", "yaw_deg")
    if abs(math.cos(angles[1])) < 0.2:
        raise ValueError(f"Expected a pitch away from +-90 deg, got {p['pitch_deg']} deg")
    rates = np.array([float(p[k]) for k in ("roll_rate", "pitch_rate", "yaw_rate")])
    w_star = np.array([float(p[k]) for k in ("w1", "w2", "w3")])
    T = ar.euler_rate_matrix("RPY", angles)
    omega = ar.omega_from_euler_rates("RPY", angles, rates)
    R = rt.matrix_from_rpy(*angles)
    R_dot = rt.skew(omega) @ R
    back = ar.euler_rates_from_omega("RPY", angles, w_star)
    det = float(ar.euler_rate_determinant("RPY", angles))
    steps = [
        Step("The map of the RPY rates (eq. 41)",
             r"T_{RPY}(\beta, \gamma) = \begin{bmatrix} c_\beta c_\gamma & -s_\gamma & 0 \\ c_\beta s_\gamma & c_\gamma & 0"
             r" \\ -s_\beta & 0 & 1 \end{bmatrix}",
             rf"\beta = {n(angles[1])},\ \gamma = {n(angles[2])}:\ T_{{RPY}} = {_shown(T, 6)}",
             note="Columns: R_z(gamma) R_y(beta) e_x, R_z(gamma) e_y, e_z, the axes of the three rotations in the base frame."),
        Step("Angular velocity", r"\omega = T_{RPY}\,(\dot\alpha, \dot\beta, \dot\gamma)^T",
             rf"= {_vec(omega)}\ \mathrm{{rad/s}}"),
        Step("Derivative of the rotation matrix (eq. 36)", r"\dot R = S(\omega) R",
             rf"R = {_shown(R, 6)},\ S(\omega) = {_shown(rt.skew(omega), 6)},\ \dot R = {_shown(R_dot, 6)}"),
        Step("Determinant (erratum 25: it is not identically zero)", r"\det T_{RPY} = \cos\beta",
             rf"= {n(det)}"),
        Step("Rates for the given angular velocity", r"(\dot\alpha, \dot\beta, \dot\gamma)^T = T_{RPY}^{-1}\omega",
             rf"= {_vec(back)}\ \mathrm{{rad/s}}"),
    ]
    answers = {"T": T, "omega": omega, "R_dot": R_dot, "rates": back, "det_T": det,
               # predicted mistakes: omega taken equal to the rate vector; det T = 0 (the notes)
               "omega_rates_only": rates, "zero": 0.0}
    checks = {"T rates = omega": bool(np.allclose(T @ back, w_star, atol=1e-9))}
    return Solution(answers, steps, {}, checks)


# ------------------------------------------------------------------ axis-angle motion
@solver(
    "rotations.axis_angle_motion",
    inputs=("rollA_deg", "pitchA_deg", "yawA_deg", "azimuth_deg", "elevation_deg", "theta_deg", "T"),
    outputs=("theta", "axis", "omega", "R_half", "omega_frame_A"),
)
def axis_angle_motion(p):
    """Rotation at constant angular velocity from ``R_A`` to ``R_B`` about a fixed axis
    (sections 7.2 and 10.4.2; errata 24 and 42).

    ``R_AB = R_A^T R_B = R(r, theta)``: ``theta = acos((tr R_AB - 1)/2)`` in ``(0, pi)``,
    ``r = (r32 - r23, r13 - r31, r21 - r12) / (2 sin theta)`` in frame A. With
    ``R(t) = R_A R(r, theta t / T)`` the angular velocity is ``omega = (theta / T) R_A r``
    in the base frame (``(theta / T) r`` in frame A).
    """
    RA = rt.matrix_from_rpy(*_rad(p, "rollA_deg", "pitchA_deg", "yawA_deg"))
    az, el, theta_in = _rad(p, "azimuth_deg", "elevation_deg", "theta_deg")
    T = float(p["T"])
    if not 0 < theta_in < math.pi or T <= 0:
        raise ValueError(f"Expected 0 < theta < 180 deg and T > 0, got theta = {p['theta_deg']} deg, T = {T}")
    r_in = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    RB = RA @ rt.matrix_from_axis_angle(r_in, theta_in)
    RAB = RA.T @ RB
    aa = rt.axis_angle_from_matrix(RAB)
    theta, r = float(aa.angle), np.asarray(aa.axis, dtype=float)
    omega_A = theta / T * r
    omega = RA @ omega_A
    R_half = RA @ rt.matrix_from_axis_angle(r, theta / 2)
    steps = [
        Step("Relative rotation", r"R_{AB} = R_A^T R_B", rf"= {_shown(RAB, 6)}"),
        Step("Angle", r"\theta = \arccos\frac{\mathrm{tr}\,R_{AB} - 1}{2} \in (0, \pi)",
             rf"= \arccos\frac{{{n(float(np.trace(RAB)))} - 1}}{{2}} = {n(theta)}\ \mathrm{{rad}}"),
        Step("Axis (in frame A)",
             r"r = \frac{1}{2\sin\theta}\begin{bmatrix} r_{32} - r_{23} \\ r_{13} - r_{31} \\ r_{21} - r_{12} \end{bmatrix}",
             rf"= {_vec(r)}"),
        Step("Angular velocity at constant speed (erratum 42: r is in frame A)",
             r"R(t) = R_A R(r, \theta t/T),\quad \omega = \frac{\theta}{T} R_A r",
             rf"= \frac{{{n(theta)}}}{{{n(T)}}} {_shown(RA, 6)} {_vec(r)} = {_vec(omega)}\ \mathrm{{rad/s}}",
             note="omega = theta_dot r holds here because the axis is fixed (erratum 24)."),
        Step("Orientation half-way", r"R(T/2) = R_A\,R(r, \theta/2)", rf"= {_shown(R_half, 6)}"),
    ]
    answers = {"theta": theta, "axis": r, "omega": omega, "R_half": R_half,
               # predicted mistake: omega left in frame A (erratum 42)
               "omega_frame_A": omega_A}
    checks = {"R(r, theta) = R_AB": bool(np.allclose(rt.matrix_from_axis_angle(r, theta), RAB, atol=1e-9)),
              "theta as drawn": abs(theta - theta_in) < 1e-9}
    values = {"RA_tex": _shown(RA), "RB_tex": _shown(RB)}
    return Solution(answers, steps, values, checks)
