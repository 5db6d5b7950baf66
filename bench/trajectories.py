"""Benchmark: evaluate 10^6 samples of position, velocity and acceleration of each
joint-trajectory profile (target: < 50 ms per profile, vectorised).

Run from the repository root:  python bench/trajectories.py [--n 1000000] [--repeat 5]
Prints a plain-text table: the best of ``repeat`` runs of the three separate calls
``position(t)``, ``velocity(t)``, ``acceleration(t)`` and of one ``evaluate(t)``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from grader.robotics.splines import cubic_spline
from grader.robotics.time_scaling import time_scaled
from grader.robotics.trajectories import bang_bang, cubic, quintic, trapezoidal

TARGET_MS = 50.0


def profiles():
    spline = cubic_spline([0.0, 1.0, 2.5, 3.0, 4.5, 6.0], [0.0, 1.0, -0.5, 0.3, 2.0, 1.0], v0=0.0, vf=0.0)
    return {
        "cubic": cubic(0.0, 1.0, 2.0, 0.5, -0.2),
        "quintic": quintic(0.0, 1.0, 2.0, 0.5, -0.2, 0.1, 0.3),
        "trapezoidal": trapezoidal(3.0, 1.0, 1.0),
        "bang-bang": bang_bang(1.0, 1.0),
        "spline (5 segments)": spline,
        "scaled quintic (k=1.7)": time_scaled(quintic(0.0, 1.0, 2.0), 1.7),
        "scaled spline (k=0.6)": time_scaled(spline, 0.6),
    }


def best_ms(fn, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return 1e3 * best


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print(f"{args.n} samples, best of {args.repeat}; target < {TARGET_MS:.0f} ms")
    print(f"{'profile':<24}{'q+qd+qdd [ms]':>15}{'evaluate [ms]':>15}  ok")
    slow = 0
    for name, p in profiles().items():
        t = np.linspace(p.t_start, p.t_end, args.n)
        sep = best_ms(lambda: (p.position(t), p.velocity(t), p.acceleration(t)), args.repeat)
        one = best_ms(lambda: p.evaluate(t), args.repeat)
        ok = min(sep, one) < TARGET_MS
        slow += not ok
        print(f"{name:<24}{sep:>15.1f}{one:>15.1f}  {'yes' if ok else 'NO'}")
    return 1 if slow else 0


if __name__ == "__main__":
    raise SystemExit(main())
