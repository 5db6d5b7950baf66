"""Cold start of the command line: `rob1 --help` and `python -m grader --help`.

Run by hand: python bench/cli_startup.py [repeats]
Prints the median and best wall time of each command over fresh processes, and
which heavy modules (sympy, numpy, jinja2, yaml) importing the CLI pulls in.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import time


def timed(cmd: list[str], repeats: int) -> tuple[float, float]:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times)


def main() -> None:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    rob1 = shutil.which("rob1") or f"{sys.prefix}/bin/rob1"
    rows = [
        ("python -c pass (interpreter floor)", [sys.executable, "-c", "pass"]),
        ("rob1 --help", [rob1, "--help"]),
        ("python -m grader --help", [sys.executable, "-m", "grader", "--help"]),
        ("rob1 list (reads the bank)", [rob1, "list"]),
    ]
    print(f"{'command':40s} {'median':>9s} {'best':>9s}   ({repeats} runs each)")
    for label, cmd in rows:
        med, best = timed(cmd, repeats)
        print(f"{label:40s} {med * 1000:7.1f}ms {best * 1000:7.1f}ms")
    probe = ("import sys, grader.cli\ntry:\n    grader.cli.app(['--help'])\nexcept SystemExit:\n    pass\n"
             "print(','.join(m for m in ('sympy', 'numpy', 'jinja2', 'yaml') if m in sys.modules) or 'none')")
    heavy = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True).stdout.strip().splitlines()[-1]
    print(f"heavy modules imported by `rob1 --help`: {heavy}")


if __name__ == "__main__":
    main()
