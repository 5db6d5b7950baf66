"""The instructor's workflows, timed: cold start, generating variants, batch grading.

Run by hand:  python bench/workflows.py [n_submissions]

1. cold start of `rob1 --help` (median of 20 fresh processes; target < 0.2 s);
2. `rob1 generate sample-midterm` for 100 variants, Markdown and LaTeX;
3. `rob1 grade` of 1,000 submissions of the sample midterm (24 parts each), a mix of
   right, wrong and unreadable answers, with --jobs 2 (target < 30 s on 2 cores) and
   the peak memory of the grading processes (target < 1 GB).
"""

from __future__ import annotations

import json
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROB1 = shutil.which("rob1") or f"{sys.prefix}/bin/rob1"


def run(*args: str) -> float:
    start = time.perf_counter()
    subprocess.run([ROB1, *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - start


def main() -> None:
    n_subs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    work = Path(tempfile.mkdtemp(prefix="rob1-bench-"))
    try:
        starts = [run("--help") for _ in range(20)]
        print(f"cold start  rob1 --help                 median {statistics.median(starts) * 1000:7.1f} ms"
              f"   (best {min(starts) * 1000:.1f} ms; target 200 ms)")

        for fmt in ("md", "tex"):
            t = run("generate", "sample-midterm", "--variants", "100", "--out", str(work / f"gen-{fmt}"),
                    "--format", fmt, "--date", "2026-12-13")
            print(f"generate    100 variants, {fmt:3s}          {t:7.2f} s")

        roster = work / "class.csv"
        roster.write_text("student,name\n" + "".join(f"s{i:05d},Student {i}\n" for i in range(n_subs)))
        out = work / "exam"
        t = run("generate", "sample-midterm", "--roster", str(roster), "--out", str(out), "--date", "2026-12-13")
        print(f"generate    {n_subs} roster variants, md    {t:7.2f} s")

        manifest = json.loads((out / "manifest.json").read_text())
        rng = random.Random(1)
        subs = out / "filled"
        subs.mkdir()
        parts = 0
        for entry in manifest["variants"]:
            answers = {}
            for q in entry["questions"]:
                for p in q["parts"]:
                    r = rng.random()
                    answers[p["key"]] = (repr(p["expected"]) if r < 0.7 else "12345" if r < 0.9
                                         else "2*(3" if r < 0.95 else "")
                    parts += 1
            (subs / f"{entry['name']}.json").write_text(json.dumps(
                {"student": entry["student"], "exam": "sample-midterm", "variant": entry["seed"], "answers": answers}))
        before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
        start = time.perf_counter()
        proc = subprocess.run([ROB1, "grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"),
                               "--out", str(work / "gradebook.csv"), "--jobs", "2", "--json"],
                              capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        peak_kb = max(before, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
        report = json.loads(proc.stdout)
        print(f"grade       {len(report['graded'])} submissions, {parts / n_subs:.0f} parts each, --jobs 2"
              f"   {elapsed:7.2f} s   ({parts / elapsed:,.0f} answers/s; target 30 s)")
        print(f"            peak memory of one grading process: {peak_kb / 1024:.0f} MB   (target 1024 MB)")
        print(f"            problems reported: {len(report['problems'])} (unreadable and blank answers)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
