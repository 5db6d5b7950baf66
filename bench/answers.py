"""Answer grading speed, and numeric equivalence against sympy.simplify.

Run by hand on one core:  taskset -c 0 python bench/answers.py   (about 30 s)

Rates are the best of four timing windows of 0.5 s each (see :func:`rate`).

Prints: numeric answers graded per second, bare and with units (``46 mm`` in an m
part, ``30 deg`` in a rad part, vectors ``[0.1, 0.2] m``, a unit of the wrong
dimension refused); trigonometric expression answers in three variables
(Jacobian-entry size) graded per second; the same equivalence corpus decided by
``sympy.simplify(a - b) == 0`` (10 s limit per pair), its rate, the ratio, and every
pair where simplify gave a wrong answer or none.

Also what pint would have cost had it read the units (it is not used in grading; the
figures record why a table of our own was chosen): its import and registry time in a
fresh process, and the rate of ``ureg.Quantity("46 mm").to("m")``.
"""

from __future__ import annotations

import os
import platform
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "answers"))

import sympy as sp  # noqa: E402

from corpus import IDENTITIES, NEAR_MISSES, VARIABLES  # noqa: E402
from grader.answers import grade_answer  # noqa: E402
from grader.answers.parser import parse_tree  # noqa: E402
from grader.answers.tosympy import to_sympy  # noqa: E402

# (kind, expected, text, unit): bare numbers in a part with a unit, then the same quantities with units
BARE = [
    ("number", 0.046, "0.046", "m"), ("number", 0.5236, "0.5236", "rad"), ("number", 282.74, "282.74", "rad/s"),
    ("number", 0.2, "0.2", "N m"), ("number", 240.0, "240", "rad/s^2"), ("number", 0.28, "0.28", "s"),
    ("integer", 17, "17", "bits"), ("number", 0.046, "4.6e-2", "m"),
]
WITH_UNITS = [
    ("number", 0.046, "46 mm", "m"), ("number", 0.5236, "30 deg", "rad"), ("number", 282.74, "2700 rpm", "rad/s"),
    ("number", 0.2, "0.2 N m", "N m"), ("number", 240.0, "240 rad/s^2", "rad/s^2"), ("number", 0.28, "280 ms", "s"),
    ("integer", 17, "17 bits", "bits"), ("number", 0.046, "4.6 cm", "m"),
]
VECTORS_BARE = [("vector", [0.1, 0.2], "[0.1, 0.2]", "m"), ("vector", [0.1, 0.2, 0.3], "[0.1; 0.2; 0.3]", "m")]
VECTORS_UNITS = [("vector", [0.1, 0.2], "[0.1, 0.2] m", "m"), ("vector", [0.1, 0.2, 0.3], "[100; 200; 300] mm", "m")]
WRONG_DIMENSION = [("number", 0.046, "46 s", "m"), ("number", 0.5236, "30 mm", "rad"), ("number", 0.2, "0.2 N", "N m")]

PINT_TEXTS = ["46 mm", "4.6 cm", "0.046 m", "46.5 mm", "1200 um", "0.5 km", "12 mm", "3.3 cm"]

NUMBERS = ["0.001534", "2*pi/4096", "3.5e-3", "sqrt(2)/2", "30 deg", "12", "-0.25", "1.2e3", "1/3", "2^-10"]

# Jacobian entries of the anthropomorphic arm (a2 = 0.5, a3 = 0.4) as students write them
JACOBIAN = [
    ("-sin(q1)*(0.5*cos(q2) + 0.4*cos(q2 + q3))", "-s1 (0.5 c2 + 0.4 c23)", True),
    ("-sin(q1)*(0.5*cos(q2) + 0.4*cos(q2 + q3))", "-0.5 s1 c2 - 0.4 s1 (c2 c3 - s2 s3)", True),
    ("cos(q1)*(0.5*cos(q2) + 0.4*cos(q2 + q3))", "0.5 c1 c2 + 0.4 c1 c23", True),
    ("-cos(q1)*(0.5*sin(q2) + 0.4*sin(q2 + q3))", "-c1 (0.5 s2 + 0.4 (s2 c3 + c2 s3))", True),
    ("-sin(q1)*(0.5*sin(q2) + 0.4*sin(q2 + q3))", "-s1 (0.5 s2 + 0.4 s23)", True),
    ("0.5*cos(q2) + 0.4*cos(q2 + q3)", "0.5 c2 + 0.4 c23", True),
    ("-0.4*sin(q1)*sin(q2 + q3)", "-0.4 s1 s23", True),
    ("-sin(q1)*(0.5*cos(q2) + 0.4*cos(q2 + q3))", "-s1 (0.5 c2 + 0.4 c3)", False),
    ("cos(q1)*(0.5*cos(q2) + 0.4*cos(q2 + q3))", "0.5 c1 c2 - 0.4 c1 c23", False),
    ("-cos(q1)*(0.5*sin(q2) + 0.4*sin(q2 + q3))", "-c1 (0.5 s2 + 0.4 (s2 c3 - c2 s3))", False),
    ("-0.4*sin(q1)*sin(q2 + q3)", "-0.4 c1 s23", False),
    ("0.5*cos(q2) + 0.4*cos(q2 + q3)", "0.5 c2 + 0.4 c2 c3", False),
]

CORPUS = [(a, b, True) for a, b in IDENTITIES] + [(a, b, False) for a, b in NEAR_MISSES] + JACOBIAN
NAMES = list(VARIABLES)


def sym(text: str):
    return to_sympy(parse_tree(text, NAMES))


class Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise Timeout


def rate(fn, items, seconds=2.0, windows=4) -> float:
    """Items per second: the best of ``windows`` timing windows (``seconds`` in all), so
    that a burst of other work on a shared machine lowers one window, not the figure."""
    best = 0.0
    for _ in range(windows):
        n, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds / windows:
            for item in items:
                fn(item)
            n += len(items)
        best = max(best, n / (time.perf_counter() - start))
    return best


def grade(case):
    kind, expected, text, unit = case
    return grade_answer(kind, expected, text, unit=unit)


def pint_costs() -> None:
    """What pint would have cost: import and registry in fresh processes, then conversions."""
    probe = ("import time; t0 = time.perf_counter(); import pint; t1 = time.perf_counter(); "
             "pint.UnitRegistry(); t2 = time.perf_counter(); print(t1 - t0, t2 - t1)")
    try:
        import pint
    except ImportError:
        print("pint:        not installed (pip install -e '.[test]')")
        return
    runs = [tuple(map(float, subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                                            check=True).stdout.split())) for _ in range(7)]
    imp = statistics.median(r[0] for r in runs)
    reg = statistics.median(r[1] for r in runs)
    print(f"pint {pint.__version__}:  import {imp * 1e3:6.1f} ms, UnitRegistry() {reg * 1e3:6.1f} ms  "
          f"(median of 7 fresh processes)")
    ureg = pint.UnitRegistry()
    one = rate(lambda t: ureg.Quantity(t).to("m"), ["46 mm"])
    many = rate(lambda t: ureg.Quantity(t).to("m"), PINT_TEXTS)
    print(f"             {one:10,.0f} conversions/s  ureg.Quantity(\"46 mm\").to(\"m\") "
          f"({1e6 / one:.0f} us each)")
    print(f"             {many:10,.0f} conversions/s  {len(PINT_TEXTS)} different length texts")


def main() -> None:
    print(f"python {platform.python_version()}, {platform.machine()}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.2f}, affinity {sorted(os.sched_getaffinity(0))}")
    numbers = rate(lambda t: grade_answer("number", 0.001534, t), NUMBERS)
    print(f"numbers:     {numbers:10,.0f} answers/s   (target 20,000)")

    for case in BARE + WITH_UNITS + VECTORS_BARE + VECTORS_UNITS:
        v = grade(case)
        assert v.correct, (case, v.message)
    for case in WRONG_DIMENSION:
        v = grade(case)
        assert not v.readable and "this part asks for" in v.message, (case, v.message)
    rates = {}
    for key, label, cases in [("bare", "bare numbers in a part with a unit", BARE),
                              ("units", "numbers with units (46 mm in m, 30 deg in rad, ...)", WITH_UNITS),
                              ("vbare", "vectors, bare", VECTORS_BARE),
                              ("vunits", "vectors with units ([0.1, 0.2] m, [100; 200; 300] mm)", VECTORS_UNITS),
                              ("wrong", "a unit of the wrong dimension, refused", WRONG_DIMENSION)]:
        rates[key] = rate(grade, cases)
        print(f"             {rates[key]:10,.0f} answers/s   ({label})")
    print(f"             reading the unit costs {1e6 / rates['units'] - 1e6 / rates['bare']:.0f} us per number, "
          f"{1e6 / rates['vunits'] - 1e6 / rates['vbare']:.0f} us per vector")
    pint_costs()

    expected = {a: sym(a) for a, _, _ in CORPUS}
    for a, b, truth in CORPUS:  # warm the per-variant cache of compiled expected answers; check verdicts
        v = grade_answer("expression", expected[a], b, variables=VARIABLES)
        assert v.correct == truth, (a, b, v.message)
    jac = rate(lambda ab: grade_answer("expression", expected[ab[0]], ab[1], variables=VARIABLES), JACOBIAN)
    allx = rate(lambda ab: grade_answer("expression", expected[ab[0]], ab[1], variables=VARIABLES), CORPUS)
    print(f"expressions: {jac:10,.0f} answers/s   (Jacobian entries, 3 variables; target 2,000)")
    print(f"             {allx:10,.0f} answers/s   (whole corpus, {len(CORPUS)} pairs)")
    print("numeric verdicts: all", len(CORPUS), "right")

    signal.signal(signal.SIGALRM, _alarm)
    wrong, none, start = [], [], time.perf_counter()
    for a, b, truth in CORPUS:
        signal.alarm(10)
        try:
            verdict = sp.simplify(expected[a] - sym(b)) == 0
        except Timeout:
            none.append((a, b))
            continue
        finally:
            signal.alarm(0)
        if verdict != truth:
            wrong.append((a, b, truth, verdict))
    simp = len(CORPUS) / (time.perf_counter() - start)
    print(f"simplify:    {simp:10,.2f} answers/s   ratio numeric/simplify = {allx / simp:,.0f}x (target 50x)")
    print(f"simplify wrong on {len(wrong)} of {len(CORPUS)} pairs, no answer (10 s) on {len(none)}:")
    for a, b, truth, verdict in wrong:
        print(f"  {'identity' if truth else 'near miss'}: {a}  vs  {b}  -> simplify said {verdict}")
    for a, b in none:
        print(f"  no answer: {a}  vs  {b}")


if __name__ == "__main__":
    main()
