"""One result shape for "all solutions": every such function of grader.robotics returns a
Solutions (a read-only tuple), and the ones with flags keep them through copies and pickles."""

import copy
import math
import pickle

import numpy as np
import pytest

from grader.robotics import ik, rotations, trig_equations
from grader.robotics.solutions import Solutions


def all_solution_results():
    R = rotations.rot_z(0.3) @ rotations.rot_y(0.4)
    return {
        "ik_planar_2r": ik.ik_planar_2r(1.0, 1.0, 1.0, 1.0),
        "ik_planar_3r": ik.ik_planar_3r(2.0, 1.0, math.pi / 2, 1.0, 1.0, 1.0),
        "ik_anthropomorphic": ik.ik_anthropomorphic([1.0, 0.0, 1.0], a2=1.0, a3=1.0),
        "solve_sin_cos": trig_equations.solve_sin_cos(1.0, 1.0, 1.0),
        "solve_sin_cos_symbolic": trig_equations.solve_sin_cos_symbolic(1, 1, 1),
        "euler_from_matrix": rotations.euler_from_matrix("ZYZ", R),
        "rpy_from_matrix": rotations.rpy_from_matrix(R),
        "axis_angle_from_matrix": rotations.axis_angle_from_matrix(R),
    }


def test_every_all_solutions_function_returns_a_read_only_tuple_of_solutions():
    for name, sols in all_solution_results().items():
        assert isinstance(sols, Solutions) and isinstance(sols, tuple), name
        assert len(sols) >= 1 and sols.first is sols[0] and sols.solutions == tuple(sols), name
        with pytest.raises(AttributeError, match="read-only"):
            sols.extra = 1
    assert trig_equations.solve_sin_cos(0, 2, -2) == (math.pi,)


def test_continuum_families_give_solutions_too():
    with pytest.raises(trig_equations.InfiniteSolutionsError) as info:
        ik.ik_planar_2r(0.0, 0.0, 0.7, 0.7)
    assert isinstance(info.value.family(0.3), Solutions)
    with pytest.raises(trig_equations.InfiniteSolutionsError) as info:
        trig_equations.solve_sin_cos(0.0, 0.0, 0.0)
    assert info.value.family(0.3) == Solutions([0.3])


def test_flags_survive_copies_and_pickles():
    R = rotations.matrix_from_rpy(0.4, math.pi / 2, 0.1)  # singular: only roll - yaw is determined
    sol = rotations.rpy_from_matrix(R)
    aa = rotations.axis_angle_from_matrix(np.diag([-1.0, -1.0, 1.0]))
    for original in (sol, aa):
        for twin in (copy.copy(original), copy.deepcopy(original), pickle.loads(pickle.dumps(original))):
            assert type(twin) is type(original) and len(twin) == len(original)
            assert all(np.allclose(np.hstack(a), np.hstack(b)) for a, b in zip(twin, original))
    twin = pickle.loads(pickle.dumps(sol))
    assert (twin.seq, twin.singular, twin.sign, twin.value) == (sol.seq, sol.singular, sol.sign, sol.value)
    twin = copy.deepcopy(aa)
    assert (twin.axis_defined, twin.half_turn) == (True, True) and "half_turn=True" in repr(twin)
