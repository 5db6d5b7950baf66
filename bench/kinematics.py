"""Speed of symbolic and numeric kinematics (grader.robotics.dh / .jacobians).

Run by hand on one core:  taskset -c 0 python bench/kinematics.py

For textbook robots (symbolic lengths) and random general tables (numeric, arbitrary
twist angles: the worst case for sympy) with 2 to 6 joints, prints the time of the
simplified symbolic direct kinematics, of the simplified geometric Jacobian, and the
numeric time per configuration of FK, of the geometric Jacobian and of its derivative.
"""

from __future__ import annotations

import sys
import time
import timeit
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np  # noqa: E402

from grader.robotics import dh, jacobians  # noqa: E402
from grader.robotics.dh import DHTable, forward_kinematics, numeric_chain  # noqa: E402
from grader.robotics.jacobians import geometric_jacobian, geometric_jacobian_derivative  # noqa: E402
from grader.robotics.robots import (  # noqa: E402
    anthropomorphic_arm,
    anthropomorphic_with_wrist,
    planar_2r,
    random_table,
    scara,
    stanford_arm,
)


def robots():
    five = anthropomorphic_with_wrist()
    yield "planar 2R", planar_2r()
    yield "anthropomorphic RRR", anthropomorphic_arm()
    yield "SCARA RRPR", scara()
    yield "anthropomorphic + 2 wrist", DHTable(five.rows[:5])
    yield "Stanford RRP+wrist", stanford_arm()
    yield "anthropomorphic + wrist", anthropomorphic_with_wrist()
    rng = np.random.default_rng(0)
    for n in range(2, 7):
        yield f"random general {n}", random_table(rng, n, special=0.0)


def per_call_us(f, number=2000):
    return min(timeit.repeat(f, number=number, repeat=3)) / number * 1e6


def main() -> None:
    head = f"{'robot':<28}{'n':>2}{'FK sym [s]':>12}{'J sym [s]':>11}{'FK num [us]':>13}{'J num [us]':>12}{'Jdot [us]':>11}"
    print(head)
    print("-" * len(head))
    rng = np.random.default_rng(1)
    for name, table in robots():
        dh._symbolic_frames.cache_clear()
        jacobians._symbolic_jacobian.cache_clear()
        t0 = time.perf_counter()
        forward_kinematics(table)
        t1 = time.perf_counter()
        geometric_jacobian(table)
        t2 = time.perf_counter()
        par = {p.name: 0.5 + 0.1 * i for i, p in enumerate(table.parameters)}
        num = table.subs(par)
        numeric_chain(num)  # compile once
        q, qd = rng.uniform(-np.pi, np.pi, table.n), rng.normal(size=table.n)
        fk = per_call_us(lambda: forward_kinematics(num, q))
        jn = per_call_us(lambda: geometric_jacobian(num, q))
        jd = per_call_us(lambda: geometric_jacobian_derivative(num, q, qd), number=500)
        print(f"{name:<28}{table.n:>2}{t1 - t0:>12.3f}{t2 - t1:>11.3f}{fk:>13.1f}{jn:>12.1f}{jd:>11.1f}")


if __name__ == "__main__":
    main()
