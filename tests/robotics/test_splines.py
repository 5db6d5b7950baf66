"""Tests of grader.robotics.splines.

Independent routes: a dense 4N x 4N linear solve for the segment coefficients (no
tridiagonal reduction), np.linalg.solve for the Thomas algorithm, finite differences
for the derivatives, dense sampling for the peaks.
"""

from __future__ import annotations

import numpy as np
import pytest

from grader.robotics.splines import CubicSpline, cubic_spline, solve_tridiagonal
from grader.robotics.trajectories import JointTrajectory, cubic


def random_knots(rng):
    n = int(rng.integers(2, 9))
    times = np.cumsum(np.r_[rng.uniform(-1, 1), rng.uniform(0.2, 2, n - 1)])
    q = rng.uniform(-2, 2, n)
    v0 = None if rng.random() < 0.5 else rng.uniform(-1, 1)
    vf = None if rng.random() < 0.5 else rng.uniform(-1, 1)
    return times, q, v0, vf


def dense_spline(times, q, v0, vf):
    """Coefficients (N, 4) of x = t - t_i from the full 4N system: interpolation at both
    ends of each segment, C1 and C2 at interior knots, two end conditions."""
    N = len(times) - 1
    h = np.diff(times)
    M, r = np.zeros((4 * N, 4 * N)), np.zeros(4 * N)
    row = 0
    for i in range(N):
        M[row, 4 * i] = 1
        r[row] = q[i]
        row += 1
        M[row, 4 * i : 4 * i + 4] = [1, h[i], h[i] ** 2, h[i] ** 3]
        r[row] = q[i + 1]
        row += 1
    for i in range(N - 1):  # velocity and acceleration continuity at knot i+1
        M[row, 4 * i : 4 * i + 4] = [0, 1, 2 * h[i], 3 * h[i] ** 2]
        M[row, 4 * (i + 1) + 1] = -1
        row += 1
        M[row, 4 * i : 4 * i + 4] = [0, 0, 2, 6 * h[i]]
        M[row, 4 * (i + 1) + 2] = -2
        row += 1
    if v0 is None:
        M[row, 2] = 2
    else:
        M[row, 1], r[row] = 1, v0
    row += 1
    k = 4 * (N - 1)
    if vf is None:
        M[row, k : k + 4] = [0, 0, 2, 6 * h[-1]]
    else:
        M[row, k : k + 4], r[row] = [0, 1, 2 * h[-1], 3 * h[-1] ** 2], vf
    return np.linalg.solve(M, r).reshape(N, 4)


def test_matches_dense_linear_solve():
    rng = np.random.default_rng(40)
    for _ in range(300):
        times, q, v0, vf = random_knots(rng)
        s = cubic_spline(times, q, v0=v0, vf=vf)
        np.testing.assert_allclose(s.coefficients, dense_spline(times, q, v0, vf), atol=1e-9)


def test_interpolation_continuity_and_end_conditions():
    rng = np.random.default_rng(41)
    for _ in range(300):
        times, q, v0, vf = random_knots(rng)
        s = cubic_spline(times, q, v0=v0, vf=vf)
        np.testing.assert_allclose(s.position(times), q, atol=1e-12)
        eps = 1e-9
        for tk in times[1:-1]:
            for m in range(3):
                left, right = s.derivative(tk - eps, m), s.derivative(tk + eps, m)
                assert left == pytest.approx(right, abs=1e-6), (m, tk)
        # the cubic pieces on each side, evaluated exactly at the knot (no eps)
        c, h = s.coefficients, np.diff(times)
        for i in range(len(h) - 1):
            end_left = [c[i] @ h[i] ** np.arange(4), c[i, 1:] @ (np.arange(1, 4) * h[i] ** np.arange(3)),
                        2 * c[i, 2] + 6 * c[i, 3] * h[i]]
            np.testing.assert_allclose(end_left, [c[i + 1, 0], c[i + 1, 1], 2 * c[i + 1, 2]], atol=1e-9)
        for t, v in ((times[0], v0), (times[-1], vf)):
            if v is None:
                assert s.acceleration(t) == pytest.approx(0.0, abs=1e-9)
            else:
                assert s.velocity(t) == pytest.approx(v, abs=1e-9)
        np.testing.assert_allclose(s.knot_velocities, s.velocity(times), atol=1e-9)


def test_derivatives_are_finite_differences():
    rng = np.random.default_rng(42)
    for _ in range(100):
        times, q, v0, vf = random_knots(rng)
        s = cubic_spline(times, q, v0=v0, vf=vf)
        h = 1e-6
        t = rng.uniform(times[0], times[-1], 50)
        t = t[np.min(np.abs(t[:, None] - times[None, :]), axis=1) > 4 * h]  # not across a knot
        for m in range(3):
            fd = (s.derivative(t + h, m) - s.derivative(t - h, m)) / (2 * h)
            np.testing.assert_allclose(fd, s.derivative(t, m + 1), atol=1e-5 * (1 + np.abs(fd).max()))


def test_peaks_per_segment_against_dense_sampling():
    rng = np.random.default_rng(43)
    for _ in range(100):
        times, q, v0, vf = random_knots(rng)
        s = cubic_spline(times, q, v0=v0, vf=vf)
        for m in (1, 2, 3):
            peaks = s.segment_peaks(m)
            assert len(peaks) == len(times) - 1
            for i, pk in enumerate(peaks):
                # sample the segment's own cubic (right-continuous evaluation would use the
                # next segment's jerk at the right knot)
                x = np.linspace(0, times[i + 1] - times[i], 20_001)
                f = np.abs(CubicSpline._poly(s.coefficients[i], x, m))
                assert f.max() <= pk.magnitude * (1 + 1e-12) + 1e-12
                assert pk.magnitude - f.max() <= 1e-8 * max(1, pk.magnitude)
                assert times[i] - 1e-12 <= pk.time <= times[i + 1] + 1e-12
            overall = s.peak(m)
            assert overall.magnitude == pytest.approx(max(p.magnitude for p in peaks), rel=1e-12)
            t = np.linspace(times[0], times[-1], 100_001)
            assert np.abs(s.derivative(t, m)).max() <= overall.magnitude * (1 + 1e-12) + 1e-12


def test_sorted_and_unsorted_evaluation_agree():
    # sorted inputs take a per-segment slicing path, others a gather path
    rng = np.random.default_rng(46)
    for _ in range(30):
        times, q, v0, vf = random_knots(rng)
        s = cubic_spline(times, q, v0=v0, vf=vf)
        t = np.sort(np.r_[rng.uniform(times[0], times[-1], 997), times])
        perm = rng.permutation(t.size)
        for m in range(4):
            np.testing.assert_allclose(s.derivative(t, m)[perm], s.derivative(t[perm], m), atol=1e-12)
        grid = t[: t.size // 2 * 2].reshape(-1, 2)
        np.testing.assert_allclose(s.position(grid), s.position(grid.ravel()).reshape(grid.shape), atol=1e-12)


def test_hand_checked_values():
    # natural spline through (0,0), (1,1), (2,0): 2(h0+h1) M1 = 6((0-1)/1 - (1-0)/1)
    # -> M1 = -3; b0 = 1 - h0 (2 M0 + M1)/6 = 1.5: qdot(0) = 1.5, qddot(1) = -3
    s = cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0, 0.0])
    assert s.knot_accelerations == (0.0, -3.0, 0.0)
    assert s.velocity(0.0) == pytest.approx(1.5) and s.velocity(1.0) == pytest.approx(0.0)
    assert s.acceleration(1.0) == pytest.approx(-3.0)
    # two knots, clamped at rest: the rest-to-rest cubic of eq. (56)
    two = cubic_spline([0.0, 2.0], [1.0, 3.0], v0=0.0, vf=0.0)
    ref = cubic(1.0, 3.0, 2.0)
    t = np.linspace(0, 2, 9)
    np.testing.assert_allclose(two.position(t), ref.position(t), atol=1e-12)
    # two knots, natural: a straight line
    line = cubic_spline([0.0, 2.0], [1.0, 3.0])
    np.testing.assert_allclose(line.velocity(t), 1.0)


def test_thomas_against_dense_solve():
    rng = np.random.default_rng(44)
    for _ in range(100):
        n = int(rng.integers(1, 12))
        lo, up = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
        diag = np.abs(lo) + np.abs(up) + rng.uniform(0.5, 2, n)
        d = rng.uniform(-3, 3, n)
        A = np.diag(diag) + np.diag(lo[1:], -1) + np.diag(up[:-1], 1)
        np.testing.assert_allclose(solve_tridiagonal(lo, diag, up, d), np.linalg.solve(A, d), atol=1e-10)


def test_multi_joint_and_outside_interval():
    rng = np.random.default_rng(45)
    times = np.array([0.0, 1.0, 2.5, 3.0])
    q = rng.uniform(-1, 1, (4, 3))
    traj = cubic_spline(times, q, v0=0.0, vf=[0.0, 1.0, 0.5])
    assert isinstance(traj, JointTrajectory) and traj.n_joints == 3
    np.testing.assert_allclose(traj.position(times), q, atol=1e-12)
    np.testing.assert_allclose(traj.velocity(3.0), [0.0, 1.0, 0.5], atol=1e-12)
    mixed = cubic_spline(times, q, v0=[0.0, 0.0, 0.0])  # natural end
    np.testing.assert_allclose(mixed.acceleration(3.0), 0.0, atol=1e-12)
    s = traj.profiles[1]
    assert s.t_start == 0.0 and s.T == 3.0
    assert s.position(4.0) == pytest.approx(q[-1, 1] + 1.0)  # boundary velocity kept
    assert s.acceleration(4.0) == 0.0 and s.velocity(-1.0) == pytest.approx(0.0)
    pos, vel, acc = s.evaluate(np.array([-1.0, 0.5, 4.0]))
    np.testing.assert_allclose(pos, s.position(np.array([-1.0, 0.5, 4.0])))
    np.testing.assert_allclose(acc, s.acceleration(np.array([-1.0, 0.5, 4.0])))


def test_errors():
    with pytest.raises(ValueError, match="strictly increasing knot times"):
        cubic_spline([0.0, 1.0, 1.0], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="same length"):
        cubic_spline([0.0, 1.0, 2.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="at least 2 knot"):
        cubic_spline([0.0], [0.0])
    with pytest.raises(ValueError, match="finite number for v0"):
        cubic_spline([0.0, 1.0], [0.0, 1.0], v0=float("nan"))
    with pytest.raises(ValueError, match="same non-zero length"):
        solve_tridiagonal([0, 1], [1, 1, 1], [0, 1, 0], [1, 1, 1])
    with pytest.raises(ValueError, match="strictly increasing"):
        CubicSpline((0.0, -1.0), (0.0, 1.0), (0.0, 0.0))
