"""Grading against the answer keys a generation recorded gives the same gradebook,
feedback and run as solving every variant again, for every bundled exam; keys that
are not of this exam, secret or template text are not used; a grading killed half-way
never leaves half a gradebook, and a generation that stops leaves no manifest."""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from grader.answers import expected_plain
from grader.bank import Bank
from grader.bank.keys import decode
from grader.workflow import generate_exam, grade_exam

SECRET = "0123456789abcdef0123456789abcdef"


def _answers(entry: dict, bank: Bank) -> dict[str, str]:
    """Right answers, wrong numbers, predicted mistakes, unreadable text and blanks, by part."""
    answers, i = {}, 0
    for q in entry["questions"]:
        for rec, part in zip(q["key"]["parts"], q["parts"]):
            kind, unit = part["kind"], part["unit"]
            options = dict(next(p for p in bank.template(q["template"]).parts if f"{q['number']}.{p.key}" == part["key"]).options)
            mistakes = [decode(m) for m, _ in rec["mistakes"]]
            choice = i % 5
            if choice == 0 or (choice == 2 and not mistakes):
                answers[part["key"]] = expected_plain(kind, decode(rec["expected"]), unit, options)
            elif choice == 1:
                answers[part["key"]] = "12345"
            elif choice == 2:
                answers[part["key"]] = expected_plain(kind, mistakes[0], unit, options)
            elif choice == 3:
                answers[part["key"]] = "2*(3"
            i += 1
    return answers


def _class(bank: Bank, exam: str, folder: Path, students: int = 2, **kw) -> Path:
    roster = folder / "class.csv"
    folder.mkdir(parents=True, exist_ok=True)
    roster.write_text("student,name\n" + "".join(f"s{i},S {i}\n" for i in range(students)))
    (folder / "exam.secret").write_text(SECRET)
    generated = generate_exam(bank, exam, folder / "exam", roster=roster, secret_file=folder / "exam.secret",
                              date="2026-12-17", **kw)
    subs = folder / "filled"
    subs.mkdir()
    for entry in json.loads(generated.manifest.read_text())["variants"]:
        (subs / f"{entry['name']}.json").write_text(json.dumps(
            {"student": entry["student"], "exam": exam, "answers": _answers(entry, bank)}))
    return subs


def _outputs(book: Path) -> tuple:
    run = json.loads(book.with_name(book.stem + ".run.json").read_text())
    feedback = {p.name: p.read_text() for p in sorted(book.with_name(book.stem + "-feedback").glob("*.md"))}
    return book.read_text(), feedback, run["submissions"]


@pytest.mark.parametrize("exam", ["sample-midterm", "sample-final", "motion-midterm", "practice-set",
                                  "fixed-data-midterm"])
def test_keys_grade_exactly_as_solving_again(bank, tmp_path, exam):
    assert exam in bank.exams
    students = 1 if exam in ("sample-final", "practice-set") else 2  # their questions are the slowest to draw
    subs = _class(bank, exam, tmp_path, students)
    manifest = tmp_path / "exam" / "manifest.json"
    common = dict(secret_file=tmp_path / "exam.secret", manifest=manifest, jobs=1)
    keyed = grade_exam(bank, exam, [subs], gradebook=tmp_path / "keyed.csv", **common)
    solved = grade_exam(bank, exam, [subs], gradebook=tmp_path / "solved.csv", use_keys=False, **common)
    assert keyed.variants == {"from_keys": students, "built": 0, "questions_solved": 0, "keys_unused": None}
    assert solved.variants["built"] == students and solved.variants["from_keys"] == 0
    assert _outputs(tmp_path / "keyed.csv") == _outputs(tmp_path / "solved.csv")
    assert [p.to_dict() for p in keyed.problems] == [p.to_dict() for p in solved.problems]
    totals = [g.total for g in keyed.graded]
    assert all(0 < t < g.max_points for t, g in zip(totals, keyed.graded))  # right and wrong answers both met
    if exam == "sample-midterm":  # in worker processes: the same outputs
        grade_exam(bank, exam, [subs], gradebook=tmp_path / "pool.csv", **{**common, "jobs": 2})
        assert _outputs(tmp_path / "pool.csv") == _outputs(tmp_path / "keyed.csv")


def test_a_changed_template_is_solved_again_and_other_keys_are_not_used(bank, tmp_path):
    root = tmp_path / "bank"
    shutil.copytree(bank.root, root)
    subs = _class(Bank(root), "sample-midterm", tmp_path)
    manifest = tmp_path / "exam" / "manifest.json"
    common = dict(secret_file=tmp_path / "exam.secret", manifest=manifest, jobs=1)
    grade_exam(Bank(root), "sample-midterm", [subs], gradebook=tmp_path / "ref.csv", use_keys=False, **common)
    first = json.loads(manifest.read_text())["variants"][0]["questions"][0]["template"]
    path = root / "templates" / f"{first}.yaml"
    path.write_text(path.read_text() + "# edited after the exam was generated\n")
    report = grade_exam(Bank(root), "sample-midterm", [subs], gradebook=tmp_path / "keyed.csv", **common)
    assert report.variants["from_keys"] == 2 and report.variants["questions_solved"] == 2
    assert _outputs(tmp_path / "keyed.csv")[0] == _outputs(tmp_path / "ref.csv")[0]
    # a manifest of another exam, or of another secret: graded from the bank, and said so
    data = json.loads(manifest.read_text())
    other = tmp_path / "other.json"
    other.write_text(json.dumps({**data, "exam": "motion-midterm"}))
    report = grade_exam(Bank(root), "sample-midterm", [subs], gradebook=tmp_path / "o.csv",
                        secret_file=tmp_path / "exam.secret", manifest=other, jobs=1)
    assert report.variants["built"] == 2 and "of exam 'motion-midterm'" in report.variants["keys_unused"]
    (tmp_path / "other.secret").write_text("f" * 32)
    report = grade_exam(Bank(root), "sample-midterm", [subs], gradebook=tmp_path / "s.csv",
                        secret_file=tmp_path / "other.secret", manifest=manifest, jobs=1)
    assert report.variants["keys_unused"] == "no entry of the manifest belongs to this exam secret"


def _kill_when(proc: subprocess.Popen, ready, timeout: float = 60.0) -> None:
    end = time.monotonic() + timeout
    while not ready() and proc.poll() is None and time.monotonic() < end:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


def test_a_run_killed_half_way_leaves_whole_files_or_none(bank, tmp_path):
    subs = tmp_path / "subs"
    subs.mkdir()
    for i in range(15):  # any answers: each student's variant is solved from the bank, slowly enough to be killed
        (subs / f"s{i}.yaml").write_text(f"student: s{i}\nexam: sample-midterm\nanswers: {{1.a: '12'}}\n")
    (tmp_path / "exam.secret").write_text(SECRET)
    book = tmp_path / "grades.csv"
    book.write_text("the previous gradebook\n")
    rob1 = [sys.executable, "-m", "grader"]
    feedback = tmp_path / "grades-feedback"
    proc = subprocess.Popen([*rob1, "grade", "sample-midterm", str(subs), "--secret-file", str(tmp_path / "exam.secret"),
                             "--out", str(book), "--jobs", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _kill_when(proc, lambda: feedback.is_dir() and any(feedback.glob("*.md")))  # writing the outputs
    assert book.read_text() == "the previous gradebook\n" or book.read_text().count("\n") == 16
    for f in feedback.glob("*.md"):
        assert f.read_text().endswith("\n") and f.read_text().startswith("# Feedback")


def test_a_generation_that_stops_half_way_leaves_no_manifest(bank, tmp_path, monkeypatch):
    """The manifest is written as the variants are made, into a temporary file renamed
    into place at the end: a generation that fails (or is killed) leaves none."""
    import grader.render.folder as folder

    made = []
    real = folder._write_variant

    def write_then_fail(out, name, *args):
        if len(made) == 2:
            raise RuntimeError("stopped")
        made.append(name)
        real(out, name, *args)

    monkeypatch.setattr(folder, "_write_variant", write_then_fail)
    with pytest.raises(RuntimeError, match="stopped"):
        generate_exam(bank, "sample-midterm", tmp_path / "gen", variants=4, date="2026-12-17", jobs=1)
    assert len(list((tmp_path / "gen" / "sheets").glob("*.md"))) == 2
    assert sorted(p.name for p in (tmp_path / "gen").iterdir() if not p.name.startswith(".")) == \
        ["exam.secret", "keys", "sheets", "submissions"]
    # what was written is recorded, hidden, for a later --force (which reads it and removes it)
    [partial] = (tmp_path / "gen").glob(".manifest.json.*.tmp")
    assert partial.read_text().count('"written"') == 2
