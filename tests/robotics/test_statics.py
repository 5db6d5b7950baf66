"""Tests of grader.robotics.statics (notes section 8.3; errata 26-28).

Independent routes: virtual work (tau^T dq = F^T J dq), moments of the tip force about
the joint axes (tau_i = z_{i-1} . ((p_E - p_{i-1}) x F)) for the planar 2R and the
anthropomorphic arm, images of unit joint velocities (points on / inside the velocity
ellipsoid), dense sampling of the unit circle for the extreme semi-axes, and
determinants computed directly.
"""

import math

import numpy as np
import pytest
import sympy

from grader.robotics.statics import (
    Ellipsoid,
    balancing_torques,
    force_ellipsoid,
    joint_torques,
    manipulability,
    null_space_forces,
    velocity_ellipsoid,
)


def jac_2r(q, l1, l2):
    s1, c1 = math.sin(q[0]), math.cos(q[0])
    s12, c12 = math.sin(q[0] + q[1]), math.cos(q[0] + q[1])
    return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])


def jac_anthro(q, d1, a2, a3):
    c1, s1 = math.cos(q[0]), math.sin(q[0])
    rho = a2 * math.cos(q[1]) + a3 * math.cos(q[1] + q[2])
    z = a2 * math.sin(q[1]) + a3 * math.sin(q[1] + q[2])
    z3, r3 = a3 * math.sin(q[1] + q[2]), a3 * math.cos(q[1] + q[2])
    return np.array([[-s1 * rho, -c1 * z, -c1 * z3], [c1 * rho, -s1 * z, -s1 * z3], [0.0, rho, r3]])


def random_matrix(rng, m, n, rank=None):
    rank = min(m, n) if rank is None else rank
    return rng.normal(size=(m, rank)) @ rng.normal(size=(rank, n))


def test_virtual_work():
    rng = np.random.default_rng(901)
    for _ in range(300):
        m, n = rng.integers(1, 7, 2)
        j, f, dq = rng.normal(size=(m, n)), rng.normal(size=m), rng.normal(size=n)
        tau = joint_torques(j, f)
        assert tau.shape == (n,)
        assert tau @ dq == pytest.approx(f @ (j @ dq), abs=1e-10)
        assert np.allclose(balancing_torques(j, f), -tau)


def test_planar_2r_torques_are_moments_of_the_tip_force():
    rng = np.random.default_rng(902)
    for _ in range(200):
        l1, l2 = rng.uniform(0.2, 2, 2)
        q = rng.uniform(-math.pi, math.pi, 2)
        f = rng.normal(size=2)
        elbow = l1 * np.array([math.cos(q[0]), math.sin(q[0])])
        tip = elbow + l2 * np.array([math.cos(q[0] + q[1]), math.sin(q[0] + q[1])])
        cross = lambda r, F: r[0] * F[1] - r[1] * F[0]
        moments = [cross(tip, f), cross(tip - elbow, f)]
        assert np.allclose(joint_torques(jac_2r(q, l1, l2), f), moments, atol=1e-12)
        # an external force F_ext is balanced by -moments (erratum 26)
        assert np.allclose(balancing_torques(jac_2r(q, l1, l2), f), -np.array(moments), atol=1e-12)


def test_anthropomorphic_torques_are_moments_about_the_joint_axes():
    rng = np.random.default_rng(903)
    for _ in range(200):
        d1, a2, a3 = rng.uniform(-1, 1), rng.uniform(0.2, 2), rng.uniform(0.2, 2)
        q = rng.uniform(-math.pi, math.pi, 3)
        f = rng.normal(size=3)
        c1, s1 = math.cos(q[0]), math.sin(q[0])
        p0 = np.zeros(3)
        p1 = np.array([0.0, 0.0, d1])
        p2 = p1 + a2 * np.array([c1 * math.cos(q[1]), s1 * math.cos(q[1]), math.sin(q[1])])
        pe = p2 + a3 * np.array([c1 * math.cos(q[1] + q[2]), s1 * math.cos(q[1] + q[2]), math.sin(q[1] + q[2])])
        z0, z1 = np.array([0.0, 0.0, 1.0]), np.array([s1, -c1, 0.0])   # z1 = z2 (alpha1 = pi/2)
        moments = [z0 @ np.cross(pe - p0, f), z1 @ np.cross(pe - p1, f), z1 @ np.cross(pe - p2, f)]
        assert np.allclose(joint_torques(jac_anthro(q, d1, a2, a3), f), moments, atol=1e-12)


def test_torques_hand_checked_and_symbolic():
    # 2R, l1 = l2 = 1, q = (0, pi/2): tip (1, 1); F = (0, -1) (weight of 1 N at the tip):
    # tau1 = x_tip * Fy = -1, tau2 = (tip - elbow) x F = 0 (force along link 2)
    j = jac_2r([0.0, math.pi / 2], 1.0, 1.0)
    assert np.allclose(joint_torques(j, [0.0, -1.0]), [-1.0, 0.0])
    assert np.allclose(balancing_torques(j, [0.0, -1.0]), [1.0, 0.0])
    fx, fy, q2 = sympy.symbols("F_x F_y q2", real=True)
    js = sympy.Matrix([[-sympy.sin(q2), -sympy.sin(q2)], [1 + sympy.cos(q2), sympy.cos(q2)]])
    tau = joint_torques(js, [fx, fy])
    assert isinstance(tau, sympy.MatrixBase) and tau.shape == (2, 1)
    assert sympy.expand(tau[1] - (-sympy.sin(q2) * fx + sympy.cos(q2) * fy)) == 0
    assert (balancing_torques(js, sympy.Matrix([fx, fy])) + tau).expand() == sympy.zeros(2, 1)
    with pytest.raises(ValueError, match="Expected F with 2 entries"):
        joint_torques(js, [fx])
    with pytest.raises(ValueError, match="Expected a finite vector of length 2 for F"):
        joint_torques(j, [1.0, 2.0, 3.0])


def unit_rows(rng, k, n):
    x = rng.normal(size=(k, n))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def test_velocity_ellipsoid_points():
    rng = np.random.default_rng(904)
    for _ in range(150):
        m = int(rng.integers(1, 5))
        n = int(rng.integers(m, 7))
        j = random_matrix(rng, m, n)
        e = velocity_ellipsoid(j)
        assert isinstance(e, Ellipsoid) and e.kind == "velocity"
        assert np.allclose(e.axes.T @ e.axes, np.eye(m), atol=1e-12)
        assert np.all(np.diff(e.lengths) <= 0)
        jjt_inv = np.linalg.inv(j @ j.T)
        # qdot of unit norm in the row space maps onto the surface, v^T (J J^T)^-1 v = 1
        for w in unit_rows(rng, 5, m):
            qd = j.T @ w
            v = j @ (qd / np.linalg.norm(qd))
            assert e.level(v) == pytest.approx(1.0, abs=1e-8)
            assert v @ jjt_inv @ v == pytest.approx(1.0, abs=1e-8)
        # any unit qdot maps inside (redundant arms fill the ellipsoid)
        for qd in unit_rows(rng, 5, n):
            assert e.level(j @ qd) <= 1 + 1e-9
        for i in range(m):      # the tips of the axes: J qdot = sigma_i u_i
            assert e.level(e.lengths[i] * e.axes[:, i]) == pytest.approx(1.0)
            assert np.allclose(j @ j.T @ e.axes[:, i], e.lengths[i] ** 2 * e.axes[:, i], atol=1e-9)


def test_ellipsoid_axes_by_dense_sampling():
    rng = np.random.default_rng(905)
    angles = np.linspace(0, 2 * math.pi, 20000, endpoint=False)
    circle = np.stack([np.cos(angles), np.sin(angles)])
    for _ in range(60):
        n = int(rng.integers(2, 4))
        j = random_matrix(rng, 2, n)
        if np.linalg.cond(j) > 20:             # keep the sampled peaks resolvable
            continue
        basis = np.linalg.qr(j.T)[0]           # orthonormal basis of the row space (n x 2)
        v = j @ basis @ circle                 # images of unit qdot in the row space
        speeds = np.linalg.norm(v, axis=0)
        e = velocity_ellipsoid(j)
        assert speeds.max() == pytest.approx(e.lengths[0], rel=1e-5)
        assert speeds.min() == pytest.approx(e.lengths[1], rel=1e-5)
        best = v[:, np.argmax(speeds)] / speeds.max()
        assert abs(best @ e.axes[:, 0]) == pytest.approx(1.0, abs=1e-6)
        # force ellipsoid: F on the unit circle scaled so that ||J^T F|| = 1
        forces = circle / np.linalg.norm(j.T @ circle, axis=0)
        sizes = np.linalg.norm(forces, axis=0)
        fe = force_ellipsoid(j)
        assert fe.kind == "force" and np.allclose(fe.axes, e.axes)
        assert sizes.max() == pytest.approx(fe.lengths[1], rel=1e-5)   # 1 / sigma_min
        assert sizes.min() == pytest.approx(fe.lengths[0], rel=1e-5)   # 1 / sigma_max
        for k in range(0, 20000, 997):
            f = forces[:, k]
            assert f @ j @ j.T @ f == pytest.approx(1.0)
            assert fe.level(f) == pytest.approx(1.0)


def test_singular_ellipsoids_and_null_space_forces():
    rng = np.random.default_rng(906)
    for _ in range(100):
        l1, l2 = rng.uniform(0.2, 2, 2)
        q = [rng.uniform(-math.pi, math.pi), 0.0]            # stretched: singular
        j = jac_2r(q, l1, l2)
        radial = np.array([math.cos(q[0]), math.sin(q[0])])
        fe, ve = force_ellipsoid(j), velocity_ellipsoid(j)
        assert math.isinf(fe.lengths[1]) and ve.lengths[1] == 0
        assert abs(fe.degenerate_axes[:, 0] @ radial) == pytest.approx(1.0)
        assert fe.level(5.0 * radial) == pytest.approx(0.0, abs=1e-20)                  # unbounded along the arm
        assert ve.level(radial) == math.inf and ve.level(j @ [0.3, -0.2]) < math.inf
        n = null_space_forces(j)
        assert n.shape == (2, 1)
        assert np.allclose(j.T @ n, 0, atol=1e-12) and np.allclose(abs(n[:, 0] @ radial), 1.0)
        assert np.allclose(joint_torques(j, 7.0 * n[:, 0]), 0, atol=1e-11)
    for _ in range(100):
        m, n_ = rng.integers(1, 7, 2)
        rank = int(rng.integers(1, min(m, n_) + 1))
        j = random_matrix(rng, m, n_, rank)
        basis = null_space_forces(j)
        assert basis.shape == (m, m - rank)
        assert np.allclose(j.T @ basis, 0, atol=1e-9)
        assert np.allclose(basis.T @ basis, np.eye(m - rank), atol=1e-9)
        assert np.sum(np.isinf(force_ellipsoid(j).lengths)) == m - rank
        assert np.sum(velocity_ellipsoid(j).lengths == 0) == m - rank
    tall = velocity_ellipsoid([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])   # m > n: flat in 3-D
    assert tall.lengths.shape == (3,) and tall.lengths[2] == 0


def test_null_space_forces_symbolic():
    q1 = sympy.Symbol("q1", real=True)
    j = sympy.Matrix([[-2 * sympy.sin(q1), -sympy.sin(q1)], [2 * sympy.cos(q1), sympy.cos(q1)]])  # q2 = 0
    basis = null_space_forces(j)
    assert basis.shape == (2, 1)
    assert (j.T * basis).applyfunc(sympy.simplify) == sympy.zeros(2, 1)
    assert null_space_forces(sympy.Matrix([[1, 0], [0, 1]])).shape == (2, 0)


def test_manipulability():
    rng = np.random.default_rng(907)
    for _ in range(300):
        m = int(rng.integers(1, 5))
        n = int(rng.integers(m, 7))
        j = rng.normal(size=(m, n))
        assert manipulability(j) == pytest.approx(math.sqrt(max(np.linalg.det(j @ j.T), 0.0)), rel=1e-9)
    for _ in range(100):
        l1, l2 = rng.uniform(0.2, 2, 2)
        q = rng.uniform(-math.pi, math.pi, 2)
        # planar 2R: w = l1 l2 |sin q2| (Siciliano et al., sec. 3.9)
        assert manipulability(jac_2r(q, l1, l2)) == pytest.approx(l1 * l2 * abs(math.sin(q[1])), abs=1e-12)
    q2 = sympy.Symbol("q2", real=True)
    l1, l2 = sympy.symbols("l1 l2", positive=True)
    s2, c2 = sympy.sin(q2), sympy.cos(q2)
    js = sympy.Matrix([[-l2 * s2, -l2 * s2], [l1 + l2 * c2, l2 * c2]])   # 2R Jacobian at q1 = 0
    assert sympy.simplify(manipulability(js) - l1 * l2 * sympy.Abs(sympy.sin(q2))) == 0
    wide = sympy.Matrix([[1, 0, 0], [0, 2, 0]])
    assert manipulability(wide) == 2
    with pytest.raises(ValueError, match="m <= n rows, got 3 x 2"):
        manipulability(np.ones((3, 2)))
    with pytest.raises(ValueError, match="m <= n rows"):
        manipulability(sympy.ones(3, 2))
    with pytest.raises(ValueError, match="finite 2-D matrix for J"):
        manipulability([[1.0, float("nan")]])
