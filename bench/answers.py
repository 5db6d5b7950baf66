"""Answer grading speed, and numeric equivalence against sympy.simplify.

Run by hand on one core:  taskset -c 0 python bench/answers.py

Prints: numeric answers graded per second; trigonometric expression answers in three
variables (Jacobian-entry size) graded per second; the same equivalence corpus
decided by ``sympy.simplify(a - b) == 0`` (10 s limit per pair), its rate, the ratio,
and every pair where simplify gave a wrong answer or none.
"""

from __future__ import annotations

import signal
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "answers"))

import sympy as sp  # noqa: E402

from corpus import IDENTITIES, NEAR_MISSES, VARIABLES  # noqa: E402
from grader.answers import grade_answer  # noqa: E402
from grader.answers.parser import parse_tree  # noqa: E402
from grader.answers.tosympy import to_sympy  # noqa: E402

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


def rate(fn, items, seconds=2.0) -> float:
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for item in items:
            fn(item)
        n += len(items)
    return n / (time.perf_counter() - start)


def main() -> None:
    numbers = rate(lambda t: grade_answer("number", 0.001534, t), NUMBERS)
    print(f"numbers:     {numbers:10,.0f} answers/s   (target 20,000)")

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
