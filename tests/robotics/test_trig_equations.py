"""Tests of grader.robotics.trig_equations: a sin t + b cos t = c (notes 13.2, eqs. 121-122).

Independent routes: substitution into the equation, sign changes of the residual on a
dense grid (root count), and the tangent half-angle substitution u = tan(t/2), which
turns the equation into the quadratic (b + c) u^2 - 2 a u + (c - b) = 0.
"""

import math

import numpy as np
import pytest
import sympy

from grader.robotics.trig_equations import (
    InfiniteSolutionsError,
    NoSolutionError,
    solvability_condition,
    solve_sin_cos,
    solve_sin_cos_symbolic,
    wrap_angle,
)

GRID = np.linspace(-math.pi, math.pi, 20001)[:-1]  # periodic grid


def residual(a, b, c, t):
    return a * np.sin(t) + b * np.cos(t) - c


def sign_changes(a, b, c):
    g = residual(a, b, c, GRID)
    return int(np.sum(np.sign(g) != np.sign(np.roll(g, -1))))


def angle_diff(t, u):
    return abs(math.remainder(t - u, 2 * math.pi))


def half_angle_roots(a, b, c):
    """Roots by u = tan(t/2): (b + c) u^2 - 2 a u + (c - b) = 0 (requires b + c != 0)."""
    disc = 4 * a * a - 4 * (b + c) * (c - b)
    if disc < 0:
        return []
    us = [(2 * a + s * math.sqrt(disc)) / (2 * (b + c)) for s in (1, -1)]
    return [2 * math.atan(u) for u in us]


def random_cases(seed, count):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        a, b = rng.uniform(-3, 3, size=2)
        c = rng.uniform(-5, 5)
        if abs(a * a + b * b - c * c) < 1e-3 or abs(b + c) < 1e-3:
            continue
        yield float(a), float(b), float(c)


def test_random_solvable_and_unsolvable_cases():
    n_solvable = n_unsolvable = 0
    for a, b, c in random_cases(1201, 600):
        if a * a + b * b > c * c:
            sols = solve_sin_cos(a, b, c)
            assert len(sols) == 2
            assert angle_diff(*sols) > 1e-6
            for t in sols:
                assert -math.pi < t <= math.pi
                assert abs(residual(a, b, c, t)) < 1e-12 * (1 + abs(c))
            assert sign_changes(a, b, c) == 2          # exactly two roots per period
            ref = half_angle_roots(a, b, c)
            for t in ref:
                assert min(angle_diff(t, s) for s in sols) < 1e-9
            n_solvable += 1
        else:
            with pytest.raises(NoSolutionError, match="no real solution"):
                solve_sin_cos(a, b, c)
            assert sign_changes(a, b, c) == 0
            assert half_angle_roots(a, b, c) == []
            n_unsolvable += 1
    assert n_solvable > 150 and n_unsolvable > 150


def test_tangent_case_gives_one_solution_at_the_extremum():
    rng = np.random.default_rng(1202)
    for _ in range(200):
        a, b = rng.uniform(-3, 3, size=2)
        c = math.hypot(a, b) * rng.choice([-1.0, 1.0])
        sols = solve_sin_cos(a, b, c)
        assert len(sols) == 1
        t = sols[0]
        assert abs(residual(a, b, c, t)) < 1e-12
        assert abs(a * math.cos(t) - b * math.sin(t)) < 1e-9  # derivative vanishes there


def test_formula_branches_are_atan2_plus_minus():
    # t = atan2(a, b) +- atan2(sqrt(a^2 + b^2 - c^2), c), '+' branch first
    for a, b, c in list(random_cases(1203, 200)):
        if a * a + b * b <= c * c:
            continue
        d = math.atan2(math.sqrt(a * a + b * b - c * c), c)
        plus, minus = solve_sin_cos(a, b, c)
        assert angle_diff(plus, math.atan2(a, b) + d) < 1e-12
        assert angle_diff(minus, math.atan2(a, b) - d) < 1e-12


def test_hand_checked_values():
    # sin t + cos t = 1: t = 0 or pi/2 (sqrt(2) sin(t + pi/4) = 1)
    assert sorted(round(t, 12) for t in solve_sin_cos(1, 1, 1)) == [0.0, round(math.pi / 2, 12)]
    # 2 cos t = -2: t = pi only
    assert solve_sin_cos(0, 2, -2) == (math.pi,)
    # sin t = 0.5: pi/6 and 5 pi/6
    assert sorted(solve_sin_cos(1, 0, 0.5)) == pytest.approx([math.pi / 6, 5 * math.pi / 6])
    # 3 sin t + 4 cos t = 5 (R = 5): single t = atan2(3, 4)
    assert solve_sin_cos(3, 4, 5) == pytest.approx((math.atan2(3, 4),))


def test_degenerate_a_b_zero():
    with pytest.raises(NoSolutionError, match="0 = c"):
        solve_sin_cos(0.0, 0.0, 1.0)
    with pytest.raises(InfiniteSolutionsError, match="every t") as info:
        solve_sin_cos(0.0, 0.0, 0.0)
    assert info.value.free == "t"
    assert info.value.family(0.3) == (0.3,)


def test_invalid_input_messages():
    for bad in (float("nan"), float("inf"), "1", None, True):
        with pytest.raises(ValueError, match="Expected a finite real number"):
            solve_sin_cos(bad, 1.0, 0.0)
    with pytest.raises(ValueError, match="Expected a sympy expression or a real number"):
        solvability_condition("a", 1, 1)


def test_wrap_angle():
    rng = np.random.default_rng(1204)
    for t in rng.uniform(-50, 50, 300):
        w = wrap_angle(t)
        assert -math.pi < w <= math.pi
        k = (t - w) / (2 * math.pi)
        assert abs(k - round(k)) < 1e-9
    assert wrap_angle(-math.pi) == math.pi
    assert wrap_angle(math.pi) == math.pi


def test_symbolic_condition_matches_numeric_solvability():
    a, b, c = sympy.symbols("a b c", real=True)
    cond = solvability_condition(a, b, c)
    assert isinstance(cond, sympy.GreaterThan)
    assert cond == sympy.Ge(a**2 + b**2, c**2)
    for av, bv, cv in list(random_cases(1205, 60)):
        truth = bool(cond.subs({a: av, b: bv, c: cv}))
        try:
            solve_sin_cos(av, bv, cv)
            solvable = True
        except NoSolutionError:
            solvable = False
        assert truth == solvable


def test_condition_in_another_angle():
    # exercise shape: (2 + 3 cos t2) sin t1 + (3 sin t2) cos t1 = 4, real t1 iff 12 cos t2 >= 3
    t2 = sympy.Symbol("theta2", real=True)
    cond = solvability_condition(2 + 3 * sympy.cos(t2), 3 * sympy.sin(t2), 4, simplify=True)
    assert sympy.simplify(cond.lhs - (12 * sympy.cos(t2) - 3)) == 0
    rng = np.random.default_rng(1206)
    for v in rng.uniform(-math.pi, math.pi, 50):
        if abs(12 * math.cos(v) - 3) < 1e-6:
            continue
        holds = bool(cond.subs(t2, v))
        try:
            solve_sin_cos(2 + 3 * math.cos(v), 3 * math.sin(v), 4)
            assert holds
        except NoSolutionError:
            assert not holds
    assert solvability_condition(1, 1, 2) == sympy.false
    assert solvability_condition(3, 4, 5) == sympy.true


def test_symbolic_solutions_agree_with_numeric():
    a, b, c = sympy.symbols("a b c", real=True)
    plus, minus = solve_sin_cos_symbolic(a, b, c)
    for av, bv, cv in list(random_cases(1207, 40))[:15]:
        subs = {a: av, b: bv, c: cv}
        if av * av + bv * bv > cv * cv:
            num = solve_sin_cos(av, bv, cv)
            assert angle_diff(float(plus.subs(subs)), num[0]) < 1e-12
            assert angle_diff(float(minus.subs(subs)), num[1]) < 1e-12
        else:
            assert not plus.subs(subs).evalf().is_real
