"""Tests of grader.robotics.angular_rates: T(phi), its determinant and singularities.

Independent routes: omega from S(omega) = R_dot R^T (base) and S(omega_body) = R^T R_dot
with R_dot by central differences of explicit products of elementary rotations written
here; numpy determinants and ranks; textbook T matrices (notes eq. 41, verified correct in
ERRATA; Siciliano et al., Robotics: Modelling, Planning and Control, eq. 3.64 for ZYZ);
symbolic matrices evaluated at random points.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from grader.robotics.angular_rates import (
    EulerRateSingularity,
    RepresentationSingularityError,
    euler_rate_determinant,
    euler_rate_matrix,
    euler_rate_singularities,
    euler_rates_from_omega,
    omega_from_euler_rates,
)

from elementary import ALL, PI, PROPER, explicit


def vee(S):
    return np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2


def fd_omegas(seq, phi, rates, h=1e-6):
    """(omega_base, omega_body) from central differences along phi(t) = phi + t rates."""
    R = explicit(seq, phi)
    Rdot = (explicit(seq, phi + h * rates) - explicit(seq, phi - h * rates)) / (2 * h)
    return vee(Rdot @ R.T), vee(R.T @ Rdot)


def singular_middles(seq):
    return (0.0, PI) if seq in PROPER else (-PI / 2, PI / 2)


# ------------------------------------------------------------------ textbook values
def test_t_rpy_is_eq_41_of_the_notes():
    rng = np.random.default_rng(20)
    for roll, b, g in rng.uniform(-PI, PI, size=(100, 3)):
        eq41 = np.array([
            [math.cos(b) * math.cos(g), -math.sin(g), 0],
            [math.cos(b) * math.sin(g), math.cos(g), 0],
            [-math.sin(b), 0, 1],
        ])
        np.testing.assert_allclose(euler_rate_matrix("RPY", [roll, b, g]), eq41, atol=1e-15)
        # erratum 25: det T_RPY = cos(pitch), not 0
        assert euler_rate_determinant("RPY", [roll, b, g]) == pytest.approx(math.cos(b))


def test_t_zyz_textbook():
    # Siciliano eq. 3.64: T = [[0, -s_phi, c_phi s_theta], [0, c_phi, s_phi s_theta], [1, 0, c_theta]]
    f, t, p = sp.symbols("phi theta psi")
    T = euler_rate_matrix("ZYZ", [f, t, p])
    expected = sp.Matrix([[0, -sp.sin(f), sp.cos(f) * sp.sin(t)],
                          [0, sp.cos(f), sp.sin(f) * sp.sin(t)],
                          [1, 0, sp.cos(t)]])
    assert sp.simplify(T - expected) == sp.zeros(3, 3)
    assert euler_rate_determinant("ZYZ", [f, t, p]) == -sp.sin(t)


# --------------------------------------------------------------- finite differences
@pytest.mark.parametrize("seq", ALL)
def test_t_against_finite_differences(seq):
    rng = np.random.default_rng(21)
    for _ in range(150):
        phi = rng.uniform(-PI, PI, 3)
        rates = rng.normal(size=3)
        w_base, w_body = fd_omegas(seq, phi, rates)
        T, Tb = euler_rate_matrix(seq, phi), euler_rate_matrix(seq, phi, frame="body")
        np.testing.assert_allclose(T @ rates, w_base, atol=1e-8)
        np.testing.assert_allclose(Tb @ rates, w_body, atol=1e-8)
        np.testing.assert_allclose(omega_from_euler_rates(seq, phi, rates), w_base, atol=1e-8)
        np.testing.assert_allclose(
            omega_from_euler_rates(seq, phi, rates, frame="body"), w_body, atol=1e-8)
        np.testing.assert_allclose(Tb, explicit(seq, phi).T @ T, atol=1e-14)


@pytest.mark.parametrize("seq", ALL)
def test_t_at_singular_configurations_still_maps_rates(seq):
    rng = np.random.default_rng(22)
    for mid in singular_middles(seq):
        for a, c in rng.uniform(-PI, PI, size=(20, 2)):
            phi, rates = np.array([a, mid, c]), rng.normal(size=3)
            w_base, _ = fd_omegas(seq, phi, rates)
            T = euler_rate_matrix(seq, phi)
            np.testing.assert_allclose(T @ rates, w_base, atol=1e-8)
            assert np.linalg.matrix_rank(T, tol=1e-9) == 2
            assert abs(np.linalg.det(T)) < 1e-15
            assert abs(euler_rate_determinant(seq, phi)) < 1e-15


# ---------------------------------------------------------------------- determinant
@pytest.mark.parametrize("seq", ALL)
def test_determinant_formula_vs_numeric(seq):
    rng = np.random.default_rng(23)
    for phi in rng.uniform(-2 * PI, 2 * PI, size=(200, 3)):
        d = euler_rate_determinant(seq, phi)
        assert d == pytest.approx(np.linalg.det(euler_rate_matrix(seq, phi)), abs=1e-13)
        assert d == pytest.approx(np.linalg.det(euler_rate_matrix(seq, phi, "body")), abs=1e-13)
        sing = euler_rate_singularities(seq)
        assert sing.contains(phi[1], tol=1e-6) == (abs(d) < 1e-6)  # d ~ distance, slope 1


def test_determinant_signs():
    z = [0.3, 0.0, -0.2]
    for seq in ("XYZ", "YZX", "ZXY", "RPY"):
        assert euler_rate_determinant(seq, z) == pytest.approx(1.0)
    for seq in ("XZY", "YXZ", "ZYX"):
        assert euler_rate_determinant(seq, z) == pytest.approx(-1.0)
    for seq in PROPER:
        assert euler_rate_determinant(seq, [0.3, PI / 2, -0.2]) == pytest.approx(-1.0)


@pytest.mark.parametrize("seq", ("ZYZ", "XZX", "XZY", "ZXY", "RPY"))
def test_symbolic_determinant_simplifies_to_formula(seq):
    q = sp.symbols("q1:4")
    T = euler_rate_matrix(seq, q)
    assert sp.simplify(T.det() - euler_rate_determinant(seq, q)) == 0


@pytest.mark.parametrize("seq", ALL)
def test_singularities_description(seq):
    s = euler_rate_singularities(seq)
    assert isinstance(s, EulerRateSingularity) and s.angle_index == 1
    assert s.period == pytest.approx(2 * PI)
    assert s.values == pytest.approx(sorted(singular_middles(seq)))
    assert [float(v) for v in s.exact] == pytest.approx(list(s.values))
    assert s.angle_name == ("pitch" if seq == "RPY" else "phi2")
    assert ("sin" if seq in PROPER else "cos") in s.condition
    q = sp.symbols("q1:4")
    for v in s.exact:  # the exact singular values make the symbolic determinant vanish
        assert euler_rate_determinant(seq, [q[0], v, q[2]]) == 0
        for k in (-1, 1):
            assert s.contains(float(v) + 2 * PI * k)
    assert not s.contains(float(s.exact[0]) + 0.01)


# ----------------------------------------------------------------- symbolic vs numeric
@pytest.mark.parametrize("seq", ALL)
def test_symbolic_t_equals_numeric(seq):
    rng = np.random.default_rng(24)
    q = sp.symbols("q1:4")
    for frame in ("base", "body"):
        S = euler_rate_matrix(seq, q, frame)
        assert isinstance(S, sp.MatrixBase)
        for phi in rng.uniform(-PI, PI, size=(2, 3)):
            num = np.array(S.subs(dict(zip(q, phi))), dtype=float)
            np.testing.assert_allclose(num, euler_rate_matrix(seq, phi, frame), atol=1e-14)


# ------------------------------------------------------------------- inverse map
@pytest.mark.parametrize("seq", ALL)
def test_rates_from_omega_round_trip(seq):
    rng = np.random.default_rng(25)
    for _ in range(100):
        phi = rng.uniform(-PI, PI, 3)
        if euler_rate_singularities(seq).contains(phi[1], tol=1e-3):
            continue
        rates = rng.normal(size=3)
        w_base, w_body = fd_omegas(seq, phi, rates)
        np.testing.assert_allclose(euler_rates_from_omega(seq, phi, w_base), rates, atol=1e-5)
        np.testing.assert_allclose(
            euler_rates_from_omega(seq, phi, w_body, frame="body"), rates, atol=1e-5)


@pytest.mark.parametrize("seq", ALL)
def test_rates_from_omega_raises_at_singularity(seq):
    s = euler_rate_singularities(seq)
    for v, exact in zip(s.values, s.exact):
        with pytest.raises(RepresentationSingularityError, match=s.condition.replace("(", r"\(")
                           .replace(")", r"\)")):
            euler_rates_from_omega(seq, [0.2, v, -0.4], [0.1, 0.2, 0.3])
        with pytest.raises(ValueError, match="representation singularity"):
            euler_rates_from_omega(seq, [sp.Symbol("a"), exact, 0], [1, 0, 0])
        with pytest.raises(RepresentationSingularityError):  # float angle, symbolic omega
            euler_rates_from_omega(seq, [0.2, v, -0.4], sp.symbols("w1:4"))
    with pytest.raises(ArithmeticError):
        euler_rates_from_omega(seq, [0.2, s.values[0] + 1e-12, -0.4], [0.1, 0.2, 0.3])


def test_symbolic_inverse_equals_numeric():
    rng = np.random.default_rng(26)
    q, w = sp.symbols("q1:4"), sp.symbols("w1:4")
    for seq in ("ZYZ", "RPY", "YXZ"):
        sol = euler_rates_from_omega(seq, q, w)
        assert isinstance(sol, sp.MatrixBase)
        phi, om = rng.uniform(0.2, 1.2, 3), rng.normal(size=3)
        num = np.array(sol.subs(dict(zip(q + w, [*phi, *om]))), dtype=float).ravel()
        np.testing.assert_allclose(num, euler_rates_from_omega(seq, phi, om), atol=1e-12)
    omega = omega_from_euler_rates("RPY", [0, q[1], q[2]], [1, 0, 0])
    assert omega == sp.Matrix([sp.cos(q[1]) * sp.cos(q[2]), sp.sin(q[2]) * sp.cos(q[1]),
                               -sp.sin(q[1])])


def test_errors():
    with pytest.raises(ValueError, match="Expected frame 'base' or 'body', got 'world'"):
        euler_rate_matrix("ZYZ", [0, 0, 0], frame="world")
    for bad in ("ZZY", "abc", "zyx"):
        with pytest.raises(ValueError, match="Expected an Euler sequence"):
            euler_rate_matrix(bad, [0, 0, 0])
        with pytest.raises(ValueError, match="Expected an Euler sequence"):
            euler_rate_singularities(bad)
    with pytest.raises(ValueError, match="3 components"):
        euler_rate_matrix("ZYZ", [0, 0])
    with pytest.raises(ValueError, match="Euler-angle rates with 3 components"):
        omega_from_euler_rates("ZYZ", [0, 0.5, 0], [1, 2])
    with pytest.raises(ValueError, match="angular velocity omega with 3 components"):
        euler_rates_from_omega("ZYZ", [0, 0.5, 0], [1, 2, 3, 4])
