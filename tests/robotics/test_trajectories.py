"""Tests of grader.robotics.trajectories (polynomials, trapezoidal profiles, minimum
times, coordinated motions).

Independent routes: finite differences for the derivatives, dense sampling (1e5
points) for the peaks, a dense linear solve (polynomial_through) against the closed
forms, reachable-distance bounds and grid scans for the minimum times, numerical
integration of the velocity for distances, sympy for the symbolic coefficients.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from grader.robotics.trajectories import (
    CUBIC_REST_TO_REST,
    QUINTIC_REST_TO_REST,
    CoordinatedMotion,
    InfeasibleTrajectoryError,
    JointTrajectory,
    PolynomialProfile,
    Profile,
    TrapezoidalProfile,
    bang_bang,
    bang_bang_with_time,
    coordinated,
    cubic,
    cubic_tau_coefficients,
    has_coast_phase,
    minimum_time_cubic,
    minimum_time_polynomial,
    minimum_time_quintic,
    polynomial_through,
    quintic,
    quintic_tau_coefficients,
    trapezoidal,
    trapezoidal_minimum_time,
    trapezoidal_with_time,
)

N_DENSE = 100_001


# ----------------------------------------------------------------------- helpers


def random_polynomial(rng, kind=None):
    kind = kind or rng.choice(["cubic", "quintic"])
    q0, qf = rng.uniform(-3, 3, 2)
    T = rng.uniform(0.2, 5)
    v0, vf = rng.uniform(-2, 2, 2) * rng.choice([0.0, 1.0])
    if kind == "cubic":
        return cubic(q0, qf, T, v0, vf), (q0, v0, None), (qf, vf, None)
    a0, af = rng.uniform(-3, 3, 2) * rng.choice([0.0, 1.0])
    return quintic(q0, qf, T, v0, vf, a0, af), (q0, v0, a0), (qf, vf, af)


def random_trapezoid(rng):
    L = rng.uniform(-5, 5)
    V, A = rng.uniform(0.2, 3), rng.uniform(0.2, 3)
    return trapezoidal(L, V, A, q0=rng.uniform(-1, 1)), L, V, A


def fd_check(profile, rng, avoid=(), n=40):
    """Central differences of order m against the analytic order m+1."""
    h = 1e-6 * max(profile.T, 1.0)
    t = rng.uniform(profile.t_start + 2 * h, profile.t_end - 2 * h, n)
    for s in avoid:  # keep away from switch instants
        t = t[np.abs(t - s) > 4 * h]
    for m in range(3):
        fd = (profile.derivative(t + h, m) - profile.derivative(t - h, m)) / (2 * h)
        exact = profile.derivative(t, m + 1)
        scale = max(1.0, np.abs(exact).max(), np.abs(profile.derivative(t, m)).max() / profile.T)
        np.testing.assert_allclose(fd, exact, atol=1e-5 * scale)


def check_peaks(profile, orders=(1, 2, 3), n=N_DENSE):
    t = np.linspace(profile.t_start, profile.t_end, n)
    for m in orders:
        pk = profile.peak(m)
        f = np.abs(profile.derivative(t, m))
        sampled = f.max()
        assert sampled <= pk.magnitude * (1 + 1e-12) + 1e-12, (m, sampled, pk)
        assert pk.magnitude - sampled <= 1e-7 * max(pk.magnitude, 1e-3), (m, sampled, pk)
        assert pk.magnitude == pytest.approx(abs(pk.value))
        assert profile.t_start - 1e-12 <= pk.time <= profile.t_end + 1e-12
        assert abs(profile.derivative(pk.time, m)) == pytest.approx(pk.magnitude, rel=1e-9, abs=1e-12)
        if pk.magnitude > 0:
            assert np.sign(profile.derivative(pk.time, m)) == np.sign(pk.value)


def sampled_excess(profile, limits, n=20_001):
    t = np.linspace(0, profile.T, n)
    return max(np.abs(profile.derivative(t, m)).max() / L - 1 for m, L in limits.items())


# -------------------------------------------------------------- polynomial profiles


def test_boundary_conditions_random():
    rng = np.random.default_rng(1)
    for _ in range(300):
        p, start, end = random_polynomial(rng)
        for t, cond in ((0.0, start), (p.T, end)):
            for m, value in enumerate(cond):
                if value is not None:
                    assert p.derivative(t, m) == pytest.approx(value, abs=1e-9)
        # the cubic's end accelerations are free: jump to zero outside (documented)
        assert p.acceleration(p.T + 1.0) == 0.0


def test_closed_forms_match_dense_linear_solve():
    rng = np.random.default_rng(2)
    for _ in range(300):
        p, start, end = random_polynomial(rng)
        s = [x for x in start if x is not None]
        e = [x for x in end if x is not None]
        dense = polynomial_through(s, e, p.T)
        np.testing.assert_allclose(p.tau_coefficients, dense.tau_coefficients, atol=1e-9)


def test_polynomial_through_higher_orders():
    rng = np.random.default_rng(3)
    for _ in range(60):
        ns, ne = rng.integers(1, 5, 2)
        start, end, T = rng.uniform(-2, 2, ns), rng.uniform(-2, 2, ne), rng.uniform(0.5, 3)
        p = polynomial_through(start, end, T)
        assert p.degree == ns + ne - 1
        for m in range(min(max(ns, ne), 4)):
            if m < ns:
                assert p.derivative(0.0, m) == pytest.approx(start[m], abs=1e-8)
            if m < ne:
                assert p.derivative(T, m) == pytest.approx(end[m], abs=1e-8)


def test_derivatives_are_finite_differences():
    rng = np.random.default_rng(4)
    for _ in range(150):
        fd_check(random_polynomial(rng)[0], rng)


def test_peaks_against_dense_sampling():
    rng = np.random.default_rng(5)
    for _ in range(150):
        check_peaks(random_polynomial(rng)[0])


def test_time_and_normalized_coefficients():
    rng = np.random.default_rng(6)
    for _ in range(200):
        p, (q0, v0, a0), _ = random_polynomial(rng)
        t = rng.uniform(0, p.T, 7)
        c = p.time_coefficients
        np.testing.assert_allclose(np.polyval(c[::-1], t), p.position(t), atol=1e-9)
        dq = p.position(p.T) - q0
        norm = p.normalized_coefficients
        np.testing.assert_allclose(q0 + dq * np.polyval(norm, t / p.T), p.position(t), atol=1e-9)
        assert norm[-1] == 0  # d = 0 (cubic) / f = 0 (quintic)
        assert norm[-2] == pytest.approx(v0 * p.T / dq)  # erratum 30: c = v_in T / dq
        if a0 is not None:  # erratum 31: q''(0) = a0 T^2 in tau, d = a0 T^2 / (2 dq)
            assert norm[-3] == pytest.approx(a0 * p.T**2 / (2 * dq))
        assert sum(norm) == pytest.approx(1.0)  # p(1) = 1


def test_rest_to_rest_normalized_forms():
    # eqs. (56) and (59) of the notes, for any q0, qf, T
    rng = np.random.default_rng(7)
    for _ in range(50):
        q0, qf, T = rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.1, 4)
        np.testing.assert_allclose(cubic(q0, qf, T).normalized_coefficients, CUBIC_REST_TO_REST, atol=1e-12)
        np.testing.assert_allclose(quintic(q0, qf, T).normalized_coefficients, QUINTIC_REST_TO_REST, atol=1e-12)


def test_hand_checked_rest_to_rest_peaks():
    # Erratum 32 / eq. (59): p = 6 tau^5 - 15 tau^4 + 10 tau^3, p' = 30 tau^2 (1 - tau)^2
    # peaks at tau = 1/2 (15/8), p'' = 60 tau (2 tau - 1)(tau - 1) peaks at
    # tau = 1/2 -+ sqrt(3)/6 with 10/sqrt(3) = 5.7735; p''' = 60 (6 tau^2 - 6 tau + 1) -> 60.
    dq, T = -2.0, 1.5
    p = quintic(1.0, 1.0 + dq, T)
    assert p.peak_velocity == pytest.approx(15 * abs(dq) / (8 * T), rel=1e-14)
    assert p.peak(1).time == pytest.approx(T / 2, rel=1e-14)
    assert p.peak_velocity_signed < 0
    assert p.peak_acceleration == pytest.approx(10 * abs(dq) / (math.sqrt(3) * T**2), rel=1e-14)
    assert 10 / math.sqrt(3) == pytest.approx(5.7735, abs=1e-4)
    assert p.peak(2).time == pytest.approx(T * (0.5 - math.sqrt(3) / 6), rel=1e-12)
    assert p.peak_jerk == pytest.approx(60 * abs(dq) / T**3, rel=1e-14)
    # eq. (56): p = 3 tau^2 - 2 tau^3: peak v 1.5 dq / T at T/2, |a| = 6 dq/T^2 at the ends
    c = cubic(0.0, dq, T)
    assert c.peak_velocity == pytest.approx(1.5 * abs(dq) / T, rel=1e-14)
    assert c.peak(1).time == pytest.approx(T / 2)
    assert c.peak_acceleration == pytest.approx(6 * abs(dq) / T**2, rel=1e-14)
    assert c.peak(2).time == 0.0
    assert c.peak_jerk == pytest.approx(12 * abs(dq) / T**3, rel=1e-14)


def test_symbolic_coefficients_meet_boundary_conditions():
    q0, qf, T, v0, vf, a0, af, tau = sp.symbols("q0 qf T v0 vf a0 af tau")
    q = sum(b * tau**k for k, b in enumerate(cubic_tau_coefficients(q0, qf, T, v0, vf)))
    d = lambda e, x: sp.diff(e, tau).subs(tau, x) / T  # noqa: E731  d/dt = (1/T) d/dtau
    assert sp.simplify(q.subs(tau, 0) - q0) == 0 and sp.simplify(q.subs(tau, 1) - qf) == 0
    assert sp.simplify(d(q, 0) - v0) == 0 and sp.simplify(d(q, 1) - vf) == 0
    q = sum(b * tau**k for k, b in enumerate(quintic_tau_coefficients(q0, qf, T, v0, vf, a0, af)))
    dd = lambda e, x: sp.diff(e, tau, 2).subs(tau, x) / T**2  # noqa: E731
    checks = [q.subs(tau, 0) - q0, q.subs(tau, 1) - qf, d(q, 0) - v0, d(q, 1) - vf,
              dd(q, 0) - a0, dd(q, 1) - af]
    assert all(sp.expand(c) == 0 for c in checks)
    # rest to rest, normalised: eq. (59)
    q = sum(b * tau**k for k, b in enumerate(quintic_tau_coefficients(0, 1, T)))
    assert sp.expand(q - (6 * tau**5 - 15 * tau**4 + 10 * tau**3)) == 0


def test_outside_interval_holds_end_states():
    rng = np.random.default_rng(8)
    for _ in range(100):
        p, (q0, v0, _), (qf, vf, _) = random_polynomial(rng)
        dt = rng.uniform(0.01, 2)
        assert p.position(-dt) == pytest.approx(q0 - v0 * dt)
        assert p.position(p.T + dt) == pytest.approx(qf + vf * dt)
        assert p.velocity(-dt) == pytest.approx(v0) and p.velocity(p.T + dt) == pytest.approx(vf)
        assert p.acceleration(p.T + dt) == 0.0 and p.jerk(-dt) == 0.0
    rest = cubic(1.0, 2.0, 1.0)
    np.testing.assert_allclose(rest.position(np.array([-5.0, 7.0])), [1.0, 2.0])


def test_scalar_and_array_evaluation():
    p = quintic(0.0, 1.0, 2.0)
    assert isinstance(p.position(0.3), float)
    assert p.position(np.zeros((2, 3))).shape == (2, 3)
    s = p.sample(11)
    assert s.t.shape == s.position.shape == s.velocity.shape == s.acceleration.shape == (11,)
    assert isinstance(p, Profile) and isinstance(trapezoidal(1, 1, 1), Profile)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.T = 3.0


def test_polynomial_errors():
    with pytest.raises(ValueError, match="Expected a positive, finite duration T"):
        cubic(0, 1, -1.0)
    with pytest.raises(ValueError, match="Expected a positive, finite duration T"):
        quintic(0, 1, 0.0)
    with pytest.raises(ValueError, match="Expected a positive, finite duration T"):
        cubic(0, 1, float("inf"))
    with pytest.raises(ValueError, match="Expected a finite number for qf"):
        cubic(0, float("nan"), 1.0)
    with pytest.raises(ValueError, match="dq = 0"):
        _ = cubic(1.0, 1.0, 1.0, v0=1.0).normalized_coefficients
    with pytest.raises(ValueError, match="derivative order"):
        cubic(0, 1, 1).derivative(0.5, 4)
    with pytest.raises(ValueError, match="at least the positions"):
        polynomial_through([], [1.0], 1.0)
    with pytest.raises(ValueError, match="n >= 2"):
        cubic(0, 1, 1).sample(1)
    with pytest.raises(ValueError, match="at least one polynomial coefficient"):
        PolynomialProfile((), 1.0)


# ------------------------------------------------------------------ minimum times


def test_minimum_time_rest_to_rest_closed_forms_match_general_search():
    rng = np.random.default_rng(10)
    for _ in range(60):
        dq = rng.uniform(-3, 3)
        V, A, J = rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.5, 10)
        use_j = J if rng.random() < 0.5 else None
        Tc = minimum_time_cubic(0.0, dq, V, A, j_max=use_j)
        Tq = minimum_time_quintic(1.0, 1.0 + dq, V, A, j_max=use_j)
        assert Tc == pytest.approx(minimum_time_polynomial([0, 0], [dq, 0], V, A, j_max=use_j), rel=1e-12)
        assert Tq == pytest.approx(minimum_time_polynomial([0, 0, 0], [dq, 0, 0], V, A, j_max=use_j), rel=1e-12)
        lims = {1: V, 2: A} | ({3: use_j} if use_j else {})
        for make, T in ((lambda T: cubic(0, dq, T), Tc), (lambda T: quintic(0, dq, T), Tq)):
            p = make(T)
            assert max(p.peak(m).magnitude / L for m, L in lims.items()) == pytest.approx(1.0, rel=1e-12)
            assert sampled_excess(make(T * (1 - 1e-6)), lims, 100_001) > 0


def test_minimum_time_hand_checked():
    # cubic rest to rest: T = max(1.5 dq / V, sqrt(6 dq / A)) (eq. 56): dq=2, V=1, A=3 -> max(3, 2)
    assert minimum_time_cubic(0, 2, 1.0, 3.0) == 3.0
    # quintic: dq = 1, V = 1, A = 1: max(15/8, sqrt(10/sqrt 3) = 2.4028) -> acceleration-bound
    assert minimum_time_quintic(0, 1, 1.0, 1.0) == pytest.approx(math.sqrt(10 / math.sqrt(3)), rel=1e-14)
    # cubic dq = 1, v0 = vf = 1 (A = 1, V = 10): a(0) = (6 dq / T - 6 v0) / T must stay <= 1 in
    # magnitude -> 6 s^2 - 6 s - 1 = 0 with s = 1/T -> T = 12 / (6 + sqrt(60)) = 0.87298...
    assert minimum_time_cubic(0, 1, 10.0, 1.0, v0=1.0, vf=1.0) == pytest.approx(12 / (6 + math.sqrt(60)), rel=1e-12)
    # and the feasible durations have a hole: 1.5 is infeasible, 5 is feasible again
    assert cubic(0, 1, 1.5, 1, 1).peak_acceleration > 1 and cubic(0, 1, 5.0, 1, 1).peak_acceleration <= 1
    # dq = 0, v0 = vf = 1: a(0) = -6 v0 / T, so T = 6 / A; longer moves overshoot farther
    assert minimum_time_cubic(0, 0, 1.5, 1.0, v0=1.0, vf=1.0) == pytest.approx(6.0, rel=1e-13)
    assert minimum_time_cubic(0, 0, 1.5, None, v0=1.0, vf=1.0) == 0.0  # velocity-only: any T
    assert minimum_time_cubic(0, 0, 1.0, 1.0) == 0.0  # no motion


@pytest.mark.parametrize("kind", ["cubic", "quintic"])
def test_minimum_time_with_boundary_velocities(kind):
    rng = np.random.default_rng(11 if kind == "cubic" else 12)
    done = 0
    while done < 50:
        dq = rng.uniform(-2, 2)
        V, A = rng.uniform(0.5, 2), rng.uniform(0.5, 3)
        J = rng.uniform(2, 10) if rng.random() < 0.3 else None
        v0, vf = rng.uniform(-V, V, 2) * rng.choice([0.5, 1.0])
        a0, af = (rng.uniform(-A, A, 2) * rng.choice([0.0, 0.5])) if kind == "quintic" else (0.0, 0.0)
        lims = {1: V, 2: A} | ({3: J} if J else {})
        if kind == "cubic":
            make = lambda T: cubic(0, dq, T, v0, vf)  # noqa: E731
            f = lambda: minimum_time_cubic(0, dq, V, A, v0=v0, vf=vf, j_max=J)  # noqa: E731
        else:
            make = lambda T: quintic(0, dq, T, v0, vf, a0, af)  # noqa: E731
            f = lambda: minimum_time_quintic(0, dq, V, A, v0=v0, vf=vf, a0=a0, af=af, j_max=J)  # noqa: E731
        try:
            T = f()
        except InfeasibleTrajectoryError:
            # independent check: no duration on a wide grid is feasible
            grid = np.geomspace(1e-2, 1e2, 200)
            assert min(sampled_excess(make(x), lims, 2001) for x in grid) > 0
            continue
        done += 1
        p = make(T)
        assert max(p.peak(m).magnitude / L for m, L in lims.items()) <= 1 + 1e-12
        assert sampled_excess(p, lims) <= 1e-12
        assert sampled_excess(make(T * (1 - 1e-6)), lims, 100_001) > 0
        # no shorter feasible duration (grid scan below T)
        for x in np.geomspace(T * 1e-2, T * (1 - 1e-3), 40):
            assert sampled_excess(make(x), lims, 2001) > 0


def test_minimum_time_with_boundary_values_at_their_bounds():
    # |v0| = V exactly: the velocity bound is active at t = 0 for every T, so the feasible
    # boundary is where the motion stops leaving the bound inwards (a higher-order contact)
    rng = np.random.default_rng(13)
    found = 0
    for _ in range(40):
        V, A = rng.uniform(0.5, 2), rng.uniform(0.5, 3)
        dq = rng.uniform(-2, 2)
        v0, vf, af = rng.choice([-V, V]), rng.uniform(-V, V), rng.uniform(-A, A)
        lims = {1: V, 2: A}
        make = lambda T: quintic(0, dq, T, v0, vf, 0.0, af)  # noqa: E731
        exact = lambda T: max(make(T).peak(m).magnitude / L for m, L in lims.items()) - 1  # noqa: E731
        try:
            T = minimum_time_quintic(0, dq, V, A, v0=v0, vf=vf, af=af)
        except InfeasibleTrajectoryError:
            assert min(exact(x) for x in np.geomspace(1e-2, 1e2, 400)) > 1e-12
            continue
        found += 1
        assert exact(T) <= 1e-12
        assert all(exact(x) > 1e-12 for x in np.geomspace(T * 1e-2, T * (1 - 1e-3), 100))
    assert found >= 10
    # hand-checked contact: v(0) = V and v'(0) = a0 = 0 for every T, so the velocity stays
    # below V near t = 0 iff jerk(0) = 6 b_3 / T^3 <= 0, with b_3 = 10 h0 - 4 h1 + h2/2:
    # (af/2) T^2 - (6 v0 + 4 vf) T + 10 dq <= 0 -> T >= the smaller root (the other bounds
    # are slack there)
    dq, V, A, vf, af = 0.8292615440983768, 0.8332953278408965, 0.98887294834212, -0.05697044464707557, 0.35222
    T = minimum_time_quintic(0, dq, V, A, v0=V, vf=vf, af=af)
    b, c = -(6 * V + 4 * vf), 10 * dq
    assert T == pytest.approx((-b - math.sqrt(b * b - 2 * af * c)) / af, rel=1e-9)


def test_minimum_time_errors():
    with pytest.raises(ValueError, match="Expected a positive v_max, got 0"):
        minimum_time_cubic(0, 1, 0.0, 1.0)
    with pytest.raises(ValueError, match="Expected a positive a_max, got -1"):
        minimum_time_quintic(0, 1, 1.0, -1)
    with pytest.raises(ValueError, match="at least one bound"):
        minimum_time_cubic(0, 1)
    with pytest.raises(InfeasibleTrajectoryError, match="start derivative of order 1"):
        minimum_time_cubic(0, 1, 1.0, 1.0, v0=2.0)
    with pytest.raises(InfeasibleTrajectoryError, match="no duration is feasible"):
        minimum_time_quintic(0, 0.698, 0.594, 2.59, v0=0.2, vf=-0.29, a0=0.46, af=2.01)


# ---------------------------------------------------------------- trapezoidal


def reachable_distance(T, V, A):
    """Largest rest-to-rest distance in time T with |v| <= V, |a| <= A (accelerate
    as hard as possible, then brake): bang-bang A T^2 / 4 until V is reached."""
    return A * T * T / 4 if T <= 2 * V / A else V * T - V * V / A


def test_trapezoidal_minimum_time_random():
    rng = np.random.default_rng(20)
    for _ in range(300):
        p, L, V, A = random_trapezoid(rng)
        absL = abs(L)
        coast = absL > V * V / A  # erratum 33
        assert p.has_coast == coast == has_coast_phase(L, V, A)
        expected = absL / V + V / A if coast else 2 * math.sqrt(absL / A)  # errata 37-38, 35
        assert p.T == pytest.approx(expected, rel=1e-14) == trapezoidal_minimum_time(L, V, A)
        assert p.Ts == pytest.approx(V / A if coast else p.T / 2, rel=1e-14)
        assert p.Tc == pytest.approx(absL / V - V / A if coast else 0.0, abs=1e-12)
        assert p.peak_velocity <= V * (1 + 1e-15) and p.peak_acceleration <= A
        # the shorter time cannot cover L within the bounds
        assert reachable_distance(p.T * (1 - 1e-6), V, A) < absL
        assert reachable_distance(p.T, V, A) == pytest.approx(absL, rel=1e-12)


def test_trapezoid_integral_continuity_and_fd():
    rng = np.random.default_rng(21)
    for _ in range(120):
        p, L, V, A = random_trapezoid(rng)
        t = np.union1d(np.linspace(0, p.T, 2001), [p.Ts, p.T - p.Ts])
        v = p.velocity(t)
        integral = np.sum((v[1:] + v[:-1]) / 2 * np.diff(t))  # exact: v is piecewise linear
        assert integral == pytest.approx(L, abs=1e-9 * max(1, abs(L)))
        assert p.position(p.T) == pytest.approx(p.q0 + L, abs=1e-12)
        for ts in (p.Ts, p.T - p.Ts):  # continuity of q and qdot at the switches
            eps = 1e-9 * p.T
            for m in (0, 1):
                assert p.derivative(ts - eps, m) == pytest.approx(p.derivative(ts + eps, m), abs=1e-7)
        fd_check(p, rng, avoid=(p.Ts, p.T - p.Ts))
        check_peaks(p, orders=(1, 2))


def test_trapezoid_piecewise_formulas_hand_checked():
    # L = 3, V = 1, A = 1: coast (3 > 1), Ts = 1, Tc = 2, T = 4 (eqs. 65-69, errata 36-37)
    p = trapezoidal(3.0, 1.0, 1.0, q0=1.0)
    assert (p.Ts, p.Tc, p.T) == (1.0, 2.0, 4.0)
    assert p.position(0.5) == 1.0 + 0.125  # A t^2 / 2
    assert p.position(2.0) == 1.0 + 1.5  # V t - V^2 / (2A)
    assert p.position(3.5) == 4.0 - 0.125  # q_f - A (T - t)^2 / 2 (erratum 36)
    assert p.velocity(3.5) == 0.5  # A (T - t)
    # equality L = V^2 / A: bang-bang reaching V at one instant (erratum 33)
    b = trapezoidal(1.0, 1.0, 1.0)
    assert not b.has_coast and b.is_bang_bang and b.T == 2.0 and b.peak_velocity == 1.0
    # negative motion: peaks are magnitudes, signed values available
    n = trapezoidal(-3.0, 1.0, 1.0)
    assert n.peak_velocity == 1.0 and n.peak_velocity_signed == -1.0 and n.position(4.0) == -3.0
    assert n.peak_acceleration_signed == -1.0 and n.acceleration(3.5) == 1.0


def test_bang_bang_with_time_and_given_time_variants():
    rng = np.random.default_rng(22)
    for _ in range(200):
        L, T = rng.uniform(-4, 4), rng.uniform(0.3, 5)
        b = bang_bang_with_time(L, T)
        assert b.a == pytest.approx(4 * abs(L) / T**2) and b.v == pytest.approx(2 * abs(L) / T)
        assert b.a == pytest.approx(b.v**2 / abs(L))  # the notes' A_1 = V_1^2 / dq
        assert b.T == T and b.position(T) == pytest.approx(L, abs=1e-12) and not b.has_coast
        a = rng.uniform(4 * abs(L) / T**2, 10 * abs(L) / T**2 + 1)
        pa = trapezoidal_with_time(L, T, a=a)
        v = rng.uniform(abs(L) / T * 1.001, 2 * abs(L) / T)
        pv = trapezoidal_with_time(L, T, v=v)
        ts = rng.uniform(1e-3, 0.5) * T
        pt = trapezoidal_with_time(L, T, Ts=ts)
        for p in (pa, pv, pt):
            assert p.T == pytest.approx(T, rel=1e-14)
            assert p.position(T) == pytest.approx(L, abs=1e-9)
            assert p.velocity(T) == 0.0 and p.velocity(0.0) == 0.0
            tt = np.union1d(np.linspace(0, T, 2001), [p.Ts, T - p.Ts])  # kinks on the grid
            vv = p.velocity(tt)  # piecewise linear: the trapezoid rule is exact
            assert np.sum((vv[1:] + vv[:-1]) / 2 * np.diff(tt)) == pytest.approx(L, abs=1e-9)
        assert pa.a == pytest.approx(a) and pv.v == pytest.approx(v) and pt.Ts == pytest.approx(ts)


def test_bang_bang_minimum_time():
    rng = np.random.default_rng(23)
    for _ in range(100):
        L, V, A = rng.uniform(-4, 4), rng.uniform(0.2, 3), rng.uniform(0.2, 3)
        p = bang_bang(L, A, V)
        assert p.T == pytest.approx(max(2 * math.sqrt(abs(L) / A), 2 * abs(L) / V))
        assert p.peak_velocity <= V * (1 + 1e-12) and p.peak_acceleration <= A * (1 + 1e-12)
        assert max(p.peak_velocity / V, p.peak_acceleration / A) == pytest.approx(1.0)
        assert not p.has_coast


def test_trapezoidal_errors():
    with pytest.raises(ValueError, match="Expected a positive a_max, got 0"):
        trapezoidal(1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="Expected a positive v_max, got -2"):
        trapezoidal(1.0, -2, 1.0)
    with pytest.raises(ValueError, match="Expected a positive, finite duration T"):
        bang_bang_with_time(1.0, -1.0)
    with pytest.raises(InfeasibleTrajectoryError, match="a >= 4 L / T"):
        trapezoidal_with_time(4.0, 2.0, a=3.0)
    with pytest.raises(InfeasibleTrajectoryError, match="L/T < v <= 2L/T"):
        trapezoidal_with_time(4.0, 2.0, v=2.0)
    with pytest.raises(InfeasibleTrajectoryError, match="L/T < v <= 2L/T"):
        trapezoidal_with_time(4.0, 2.0, v=4.5)
    with pytest.raises(ValueError, match="0 < Ts <= T/2"):
        trapezoidal_with_time(4.0, 2.0, Ts=1.5)
    with pytest.raises(ValueError, match="exactly one of a, v, Ts"):
        trapezoidal_with_time(4.0, 2.0, a=3.0, v=1.0)
    with pytest.raises(ValueError, match="consistent values"):
        TrapezoidalProfile(0.0, 1.0, 1.0, 1.0, 1.0, 5.0)
    with pytest.raises(ValueError, match="finite number for displacement"):
        trapezoidal(float("inf"), 1.0, 1.0)


# ------------------------------------------------------------------ coordination


@pytest.mark.parametrize("profile", ["trapezoidal", "bang-bang", "cubic", "quintic"])
def test_coordinated_random(profile):
    rng = np.random.default_rng({"trapezoidal": 30, "bang-bang": 31, "cubic": 32, "quintic": 33}[profile])
    for _ in range(60):
        n = int(rng.integers(1, 6))
        dq = rng.uniform(-3, 3, n) * (rng.random(n) > 0.1)
        if not dq.any():
            dq[0] = 1.0
        V, A = rng.uniform(0.3, 3, n), rng.uniform(0.3, 3, n)
        q0 = rng.uniform(-1, 1, n)
        m = coordinated(dq, V, A, profile, q0=q0)
        assert isinstance(m, CoordinatedMotion) and isinstance(m, JointTrajectory)
        own = []
        for i in range(n):
            if profile == "trapezoidal":
                own.append(trapezoidal(dq[i], V[i], A[i]).T)
            elif profile == "bang-bang":
                own.append(max(2 * math.sqrt(abs(dq[i]) / A[i]), 2 * abs(dq[i]) / V[i]))
            elif profile == "cubic":
                own.append(max(1.5 * abs(dq[i]) / V[i], math.sqrt(6 * abs(dq[i]) / A[i])))
            else:
                own.append(max(15 * abs(dq[i]) / (8 * V[i]), math.sqrt(10 * abs(dq[i]) / (math.sqrt(3) * A[i]))))
        T = max(own)
        assert m.T == pytest.approx(T, rel=1e-12) and m.slowest == int(np.argmax(own))
        np.testing.assert_allclose(m.minimum_times, own, rtol=1e-12)
        for i, p in enumerate(m.profiles):
            assert p.T == pytest.approx(T, rel=1e-12)
            assert p.position(p.T) == pytest.approx(q0[i] + dq[i], abs=1e-9)
            assert p.peak_velocity <= V[i] * (1 + 1e-9) and p.peak_acceleration <= A[i] * (1 + 1e-9)
        s = m.sample(2001)
        assert s.position.shape == (2001, n)
        assert np.all(np.abs(s.velocity) <= V * (1 + 1e-9)) and np.all(np.abs(s.acceleration) <= A * (1 + 1e-9))
        np.testing.assert_allclose(s.position[-1], q0 + dq, atol=1e-9)
        if profile == "bang-bang":
            np.testing.assert_allclose([p.a for p in m.profiles], 4 * np.abs(dq) / T**2, rtol=1e-12)


def test_coordinated_synchronized_is_a_joint_space_line():
    rng = np.random.default_rng(34)
    for _ in range(80):
        n = int(rng.integers(2, 6))
        dq = rng.uniform(-3, 3, n)
        V, A = rng.uniform(0.3, 3, n), rng.uniform(0.3, 3, n)
        m = coordinated(dq, V, A, "trapezoidal", rule="synchronized")
        fast = coordinated(dq, V, A, "trapezoidal")
        assert m.T >= fast.T * (1 - 1e-12)  # synchronised switching can only take longer
        t = np.linspace(0, m.T, 501)
        s = m.position(t) / dq  # (q_i(t) - q_0i) / L_i is one and the same s(t)
        np.testing.assert_allclose(s, np.repeat(s[:, :1], n, axis=1), atol=1e-9)
        assert np.all(m.peak_velocity <= V * (1 + 1e-9)) and np.all(m.peak_acceleration <= A * (1 + 1e-9))
        # it is tight: some joint reaches a bound
        assert max(np.max(m.peak_velocity / V), np.max(m.peak_acceleration / A)) == pytest.approx(1.0)


def test_coordinated_hand_checked_and_errors():
    # notes 9.2.2: joint 0 (L=2, A=1) needs 2 sqrt(2) s; joint 1 (L=0.5) is slowed to
    # A_1 = 4 L / T^2 = 2 / 8 = 0.25, V_1 = 2 L / T = 1 / (2 sqrt 2)
    m = coordinated([2.0, 0.5], None, 1.0, "bang-bang")
    assert m.T == pytest.approx(2 * math.sqrt(2))
    assert m.profiles[1].a == pytest.approx(0.25) and m.profiles[1].v == pytest.approx(1 / (2 * math.sqrt(2)))
    with pytest.raises(ValueError, match="at least one non-zero displacement"):
        coordinated([0.0, 0.0], 1.0, 1.0)
    with pytest.raises(ValueError, match="Expected profile in"):
        coordinated([1.0], 1.0, 1.0, "sinusoidal")
    with pytest.raises(ValueError, match="Expected a positive a_max"):
        coordinated([1.0, 2.0], 1.0, [1.0, 0.0])
    with pytest.raises(ValueError, match="one number or 2 numbers"):
        coordinated([1.0, 2.0], [1.0, 1.0, 1.0], 1.0)
    with pytest.raises(ValueError, match="Expected a_max"):
        coordinated([1.0, 2.0], 1.0, None, "trapezoidal")
    with pytest.raises(ValueError, match="non-empty sequence of Profile"):
        JointTrajectory(())
