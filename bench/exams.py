"""Time to generate 100 variants of each bundled exam, in Markdown and in LaTeX.

Run by hand:  python bench/exams.py [n_variants]

Each run builds the variants (sampling, solving, rendering statements) and writes the
sheets, keys, blank submissions and manifest, as `rob1 generate` does, in one process.
Target (issue 6): under 20 s for a six-question exam on this machine.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

from grader.bank import Bank
from grader.render.folder import write_exam_folder


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    bank = Bank.bundled()
    _ = bank.templates  # load once, as a command does
    print(f"{'exam':28s} {'questions':>9s} {'parts':>6s} {'md [s]':>8s} {'tex [s]':>8s}   ({n} variants)")
    for exam in sorted(bank.exams.values(), key=lambda e: e.id):
        row = []
        for fmt in ("md", "tex"):
            out = Path(tempfile.mkdtemp(prefix="rob1-exam-"))
            start = time.perf_counter()
            write_exam_folder(bank, exam, out, secret=b"benchmark-secret-0123456789", variants=n,
                              date="2026-12-13", formats=(fmt,))
            row.append(time.perf_counter() - start)
            shutil.rmtree(out, ignore_errors=True)
        parts = len(bank.variant(exam, 1).parts)
        print(f"{exam.id:28s} {len(exam.questions):9d} {parts:6d} {row[0]:8.2f} {row[1]:8.2f}")


if __name__ == "__main__":
    main()
