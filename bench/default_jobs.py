"""Is the default ``--jobs`` ever slower than ``--jobs 1``? Batch sizes around the point
where the default starts worker processes (:data:`grader.pool.WORTH`), for grading
and generating both bundled exams.

Run by hand (about 10 minutes on a 2-core machine):

    python bench/default_jobs.py [--repeat 3] [--write docs/benchmarks.md]

Each case runs ``rob1`` in fresh processes, ``--jobs 1`` and the default taken in
turns, ``--repeat`` times each; the table gives the best time of each and their
ratio (default / ``--jobs 1``: below 1 the default is faster). Submissions are filled
in from the manifest as in ``bench/workflows.py``. ``--write`` puts the table in the
Markdown file between the markers ``<!-- bench/default_jobs.py -->``.
"""

from __future__ import annotations

import argparse
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from workflows import fill, timed, write_block  # noqa: E402 -- the bench folder is not a package

MARK = "<!-- bench/default_jobs.py -->"
CASES = {  # exam -> (sizes graded, sizes generated)
    "sample-midterm": ((100, 1000, 3000), (100, 1000)),
    "sample-final": ((100, 200, 400, 1000), (20, 50)),
}


def best_of(repeat: int, *args: str) -> dict[str, float]:
    times: dict[str, list[float]] = {"1": [], "default": []}
    for _ in range(repeat):
        for jobs in ("1", "default"):
            extra = ["--jobs", "1"] if jobs == "1" else []
            times[jobs].append(timed(*args, *extra)[0])
    return {jobs: min(t) for jobs, t in times.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--write", type=Path, help="a Markdown file to put the table in (between the markers)")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="rob1-jobs-"))
    secret = work / "exam.secret"
    secret.write_text("0123456789abcdef0123456789abcdef\n")
    rows = []
    try:
        for exam, (graded, generated) in CASES.items():
            for n in generated:
                roster = work / f"gen-{exam}-{n}.csv"
                roster.write_text("student\n" + "".join(f"s{i:05d}\n" for i in range(n)))
                out = work / f"gen-{exam}-{n}"
                best = best_of(args.repeat, "generate", exam, "--roster", str(roster), "--out", str(out),
                               "--secret-file", str(secret), "--date", "2026-12-17", "--force")
                rows.append((exam, n, "generate", best))
                print(f"{exam:15s} {n:5d} generate {best['1']:7.2f} s  default {best['default']:7.2f} s  "
                      f"ratio {best['default'] / best['1']:.2f}", flush=True)
                shutil.rmtree(out)
            top = max(graded)
            roster = work / f"{exam}.csv"
            roster.write_text("student\n" + "".join(f"s{i:05d}\n" for i in range(top)))
            folder = work / exam
            timed("generate", exam, "--roster", str(roster), "--out", str(folder), "--secret-file", str(secret),
                  "--date", "2026-12-17")
            subs = work / f"{exam}-filled"
            fill(exam, folder, subs)
            names = sorted(subs.iterdir())
            for n in graded:
                part = work / f"{exam}-{n}"
                part.mkdir()
                for f in names[:n]:
                    shutil.copy(f, part / f.name)
                best = best_of(args.repeat, "grade", exam, str(part), "--secret-file", str(secret), "--manifest",
                               str(folder / "manifest.json"), "--out", str(work / "grades.csv"))
                rows.append((exam, n, "grade", best))
                print(f"{exam:15s} {n:5d} grade    {best['1']:7.2f} s  default {best['default']:7.2f} s  "
                      f"ratio {best['default'] / best['1']:.2f}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    lines = [MARK, "", f"{time.strftime('%Y-%m-%d')}, {platform.machine()}, Python {platform.python_version()}, "
             f"`python bench/default_jobs.py --repeat {args.repeat}` (best of {args.repeat}):", "",
             "| exam | students | work | --jobs 1 | default | default / --jobs 1 |", "|---|---|---|---|---|---|"]
    lines += [f"| {exam} | {n:,} | {work_} | {b['1']:.2f} s | {b['default']:.2f} s | {b['default'] / b['1']:.2f} |"
              for exam, n, work_, b in rows]
    worst = max(b["default"] / b["1"] for *_, b in rows)
    lines += ["", f"Worst ratio: {worst:.2f}.", "", MARK]
    text = "\n".join(lines)
    print(text)
    if args.write:
        write_block(args.write, MARK, text)


if __name__ == "__main__":
    main()
