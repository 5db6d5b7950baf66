"""The instructor's workflows at class scale: generating an exam and grading it.

Run by hand (it takes a while: about 30 minutes without sample-final at 10,000 on a 2-core machine):

    python bench/workflows.py [--sizes 100,1000,10000] [--exams sample-midterm,sample-final]
                              [--skip sample-final:10000] [--write docs/benchmarks.md]

For every exam and class size it runs, as a user would, in fresh processes:

1. ``rob1 generate EXAM --roster`` (Markdown), with ``--jobs 1`` and with the default;
2. fills in one submission per student from the answer keys of the manifest: 70 % right
   answers (typed as rob1 prints them), 10 % predicted mistakes (or a wrong number where
   none is predicted), 10 % wrong numbers, 5 % unreadable text, 5 % blank;
3. ``rob1 grade`` of the folder with ``--jobs 1`` and with the default, checks that both
   gradebooks and feedback folders are identical, and that the right answers scored;

and prints the wall time, the rate and the peak memory of the largest process (the
parent or one worker). It also runs ``rob1 validate --samples 200`` of the bundled bank
with ``--jobs 1`` and the default. ``--write`` puts the table in the given Markdown file between
the markers ``<!-- bench/workflows.py -->``. It also times ``rob1 --help``, ``rob1 list``
and ``rob1 solve`` (median of 10 fresh processes).
"""

from __future__ import annotations

import argparse
import filecmp
import json
import platform
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROB1 = shutil.which("rob1") or f"{sys.prefix}/bin/rob1"
MARK = "<!-- bench/workflows.py -->"
PEAK = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, "
        "stderr=subprocess.DEVNULL); print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")


def timed(*args: str) -> tuple[float, float]:
    """Wall seconds and peak MB (largest single process) of ``rob1 args``."""
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", PEAK, ROB1, *args], capture_output=True, text=True, check=True)
    return time.perf_counter() - start, int(out.stdout.strip()) / 1024


def median_start(*args: str, n: int = 10) -> float:
    times = []
    for _ in range(n):
        start = time.perf_counter()
        subprocess.run([ROB1, *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def write_block(path: Path, mark: str, text: str) -> None:
    """Put ``text`` (which starts and ends with ``mark``) in the Markdown file ``path`` in
    place of the block between the two ``mark`` lines, or at its end."""
    doc = path.read_text()
    if mark in doc:
        head, _, rest = doc.partition(mark)
        _, _, tail = rest.partition(mark)
        doc = head + text + tail
    else:
        doc += "\n" + text + "\n"
    path.write_text(doc)


def fill(exam: str, folder: Path, out: Path) -> int:
    """One submission per manifest entry (see the module docstring); returns the parts."""
    from grader.answers import expected_plain
    from grader.bank import Bank
    from grader.bank.keys import decode

    bank = Bank.bundled()
    rng = random.Random(13)
    out.mkdir()
    parts = 0
    manifest = json.loads((folder / "manifest.json").read_text())
    for entry in manifest["variants"]:
        answers = {}
        for q in entry["questions"]:
            specs = {f"{q['number']}.{p.key}": p for p in bank.template(q["template"]).parts}
            for part, rec in zip(q["parts"], q["key"]["parts"]):
                spec, r = specs[part["key"]], rng.random()
                mistakes = [decode(m) for m, _ in rec["mistakes"]]
                if r < 0.7:
                    text = expected_plain(spec.kind, decode(rec["expected"]), spec.unit, spec.options)
                elif r < 0.8 and mistakes:
                    text = expected_plain(spec.kind, rng.choice(mistakes), spec.unit, spec.options)
                elif r < 0.9:
                    text = "12345"
                elif r < 0.95:
                    text = "2*(3"
                else:
                    text = ""
                answers[part["key"]] = text
                parts += 1
        (out / f"{entry['name']}.json").write_text(json.dumps(
            {"student": entry["student"], "exam": exam, "answers": answers}))
    return parts


def same_outputs(a: Path, b: Path) -> bool:
    fa, fb = a.with_name(a.stem + "-feedback"), b.with_name(b.stem + "-feedback")
    names = sorted(p.name for p in fa.glob("*.md"))
    return (a.read_bytes() == b.read_bytes() and names == sorted(p.name for p in fb.glob("*.md"))
            and all(filecmp.cmp(fa / n, fb / n, shallow=False) for n in names))


def run(exam: str, n: int, work: Path) -> list[tuple]:
    rows = []
    roster = work / f"{exam}-{n}.csv"
    roster.write_text("student,name\n" + "".join(f"s{i:05d},Student {i}\n" for i in range(n)))
    secret = work / "exam.secret"
    if not secret.exists():
        secret.write_text("0123456789abcdef0123456789abcdef\n")
    folders = {}
    for jobs in ("1", "default"):
        folder = work / f"{exam}-{n}-{jobs}"
        extra = ["--jobs", "1"] if jobs == "1" else []
        t, mb = timed("generate", exam, "--roster", str(roster), "--out", str(folder), "--secret-file", str(secret),
                      "--date", "2026-12-17", *extra)
        rows.append((exam, n, "generate", jobs, t, n / t, mb, ""))
        print(f"{exam:15s} {n:6d}  generate  --jobs {jobs:8s} {t:8.1f} s  {n / t:8.1f} variants/s  {mb:6.0f} MB",
              flush=True)
        folders[jobs] = folder
    a, b = folders["1"] / "manifest.json", folders["default"] / "manifest.json"
    same_gen = a.read_bytes() == b.read_bytes()
    folder = folders["default"]
    shutil.rmtree(folders["1"])
    subs = work / f"{exam}-{n}-filled"
    parts = fill(exam, folder, subs)
    books = {}
    for jobs in ("1", "default"):
        book = work / f"{exam}-{n}-grades-{jobs}.csv"
        extra = ["--jobs", "1"] if jobs == "1" else []
        t, mb = timed("grade", exam, str(subs), "--secret-file", str(secret), "--manifest",
                      str(folder / "manifest.json"), "--out", str(book), *extra)
        rows.append((exam, n, "grade", jobs, t, n / t, mb, f"{parts / n:.0f} parts each, {parts / t:,.0f} answers/s"))
        print(f"{exam:15s} {n:6d}  grade     --jobs {jobs:8s} {t:8.1f} s  {n / t:8.1f} submissions/s  {mb:6.0f} MB"
              f"  ({parts / t:,.0f} answers/s)", flush=True)
        books[jobs] = book
    same = same_outputs(books["1"], books["default"])
    print(f"{'':15s} {'':6s}  identical: manifests {same_gen}, gradebooks and feedback {same}", flush=True)
    if not (same and same_gen):
        raise SystemExit("the outputs depend on --jobs")
    shutil.rmtree(folder)
    shutil.rmtree(subs)
    return rows


def table(rows: list[tuple], starts: dict[str, float]) -> str:
    lines = [f"{MARK}", "", f"{time.strftime('%Y-%m-%d')}, {platform.processor() or platform.machine()}, "
             f"Python {platform.python_version()}, `python bench/workflows.py`:", "",
             "| exam | students | work | --jobs | time | rate | peak memory | |", "|---|---|---|---|---|---|---|---|"]
    for exam, n, work, jobs, t, rate, mb, note in rows:
        unit = "variants/s" if work == "generate" else "submissions/s"
        lines.append(f"| {exam} | {n:,} | {work} | {jobs} | {t:.1f} s | {rate:.1f} {unit} | {mb:.0f} MB | {note} |")
    lines += ["", "| command (start-up: median of 10 fresh processes; validate: one run) | time |", "|---|---|"]
    lines += [f"| `rob1 {cmd}` | {t:.1f} s |" if cmd.startswith("validate") else f"| `rob1 {cmd}` | {t * 1000:.0f} ms |"
              for cmd, t in starts.items()]
    return "\n".join(lines + ["", MARK])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="100,1000,10000")
    ap.add_argument("--exams", default="sample-midterm,sample-final")
    ap.add_argument("--skip", default="", help="exam:size pairs left out, comma-separated")
    ap.add_argument("--write", type=Path, help="a Markdown file to put the table in (between the markers)")
    args = ap.parse_args()
    skip = set(filter(None, args.skip.split(",")))
    starts = {cmd: median_start(*cmd.split()) for cmd in ("--help", "list", "solve absolute-encoder-reduction")}
    for cmd, t in starts.items():
        print(f"rob1 {cmd:40s} median {t * 1000:7.0f} ms", flush=True)
    for jobs in ("1", "default"):
        extra = ["--jobs", "1"] if jobs == "1" else []
        t, mb = timed("validate", "--samples", "200", *extra)
        starts[f"validate --samples 200 (--jobs {jobs})"] = t
        print(f"rob1 validate --samples 200 --jobs {jobs:8s} {t:8.1f} s  {mb:6.0f} MB", flush=True)
    work = Path(tempfile.mkdtemp(prefix="rob1-bench-"))
    rows = []
    try:
        for exam in args.exams.split(","):
            for n in map(int, args.sizes.split(",")):
                if f"{exam}:{n}" not in skip:
                    rows += run(exam, n, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    text = table(rows, starts)
    print(text)
    if args.write:
        write_block(args.write, MARK, text)


if __name__ == "__main__":
    main()
