"""Where generating and grading a variant spend their time, stage by stage, in one process.

Run by hand:  python bench/stages.py [exam] [n]      (default: sample-final 40)

Generation of ``n`` variants (Markdown) is timed by stage: solving the questions
(Python solvers, then the templates' formulas; each draw is also checked for fairness),
rendering the worked steps, drawing the figures (matplotlib), rendering the sheet and
the key, recording the answer keys, and writing the files. Then their submissions
(every answer right, typed as rob1 prints it) are graded, timed by stage: reading the
files, rebuilding the variants from the keys, grading the answers, writing the
feedback, gradebook and run. Each stage is the sum of the wall time of its calls
(nested calls are counted in their own stage only where named).
"""

from __future__ import annotations

import json
import shutil
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

TIMES: dict[str, float] = defaultdict(float)


def timed(module, name: str, stage: str) -> None:
    fn = getattr(module, name)

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            TIMES[stage] += time.perf_counter() - start

    setattr(module, name, wrapper)


def main() -> None:
    exam_id = sys.argv[1] if len(sys.argv) > 1 else "sample-final"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    import grader.bank.solve as solve
    import grader.bank.variants as variants
    import grader.bank.keys as keys
    import grader.render.folder as folder
    import grader.grading.grade as grade
    import grader.grading.outputs as outputs
    import grader.workflow as workflow
    from grader.bank import Bank

    bank = Bank.bundled()
    exam = bank.exam(exam_id)
    timed(variants, "solve", "generate: solve (solvers and formulas, fair draws)")
    timed(variants, "fairness", "generate: fairness of each draw")
    timed(variants, "presented", "generate: worked steps and figure data")
    timed(folder, "_write_variant", "generate: sheet, key, figures, files")
    timed(folder, "render_sheet", "generate:   of which sheet text")
    timed(folder, "render_key", "generate:   of which key text")
    timed(folder, "compile_pdf", "generate:   of which pdf")
    timed(folder, "answer_key", "generate: answer keys for the manifest")
    import grader.render as render

    real_draw = render.SheetFigure.draw

    def draw(self):
        start = time.perf_counter()
        try:
            return real_draw(self)
        finally:
            TIMES["generate:   of which figures (matplotlib)"] += time.perf_counter() - start

    render.SheetFigure.draw = draw
    timed(grade, "load_submission", "grade: read the submission files")
    timed(keys, "keyed_variant", "grade: variants from their keys")
    timed(grade, "grade_submission", "grade: grade the answers")
    timed(workflow, "write_outputs", "grade: feedback, gradebook, run file")
    timed(workflow, "record_run", "grade: record the run")
    work = Path(tempfile.mkdtemp(prefix="rob1-stages-"))
    try:
        (work / "exam.secret").write_text("0123456789abcdef0123456789abcdef\n")
        start = time.perf_counter()
        workflow.generate_exam(bank, exam_id, work / "exam", variants=n, secret_file=work / "exam.secret",
                               date="2026-12-17", jobs=1)
        gen = time.perf_counter() - start
        from grader.answers import expected_plain
        from grader.bank.keys import decode

        subs = work / "filled"
        subs.mkdir()
        for entry in json.loads((work / "exam" / "manifest.json").read_text())["variants"]:
            answers = {}
            for q in entry["questions"]:
                specs = {f"{q['number']}.{p.key}": p for p in bank.template(q["template"]).parts}
                for part, rec in zip(q["parts"], q["key"]["parts"]):
                    spec = specs[part["key"]]
                    answers[part["key"]] = expected_plain(spec.kind, decode(rec["expected"]), spec.unit, spec.options)
            (subs / f"{entry['name']}.json").write_text(json.dumps(
                {"student": entry["name"], "exam": exam_id, "variant": entry["seed"], "answers": answers}))
        start = time.perf_counter()
        report = workflow.grade_exam(bank, exam_id, [subs], gradebook=work / "grades.csv",
                                     manifest=work / "exam" / "manifest.json", jobs=1)
        grading = time.perf_counter() - start
        assert len(report.graded) == n and all(g.percent == 100 for g in report.graded), \
            "a right answer typed back was not right"
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"{exam.id}, {n} variants, one process: generate {gen:.2f} s ({gen / n * 1000:.1f} ms a variant), "
          f"grade {grading:.2f} s ({grading / n * 1000:.1f} ms a submission)")
    for stage, t in TIMES.items():
        print(f"  {stage:55s} {t / n * 1000:8.1f} ms a variant")


if __name__ == "__main__":
    main()
