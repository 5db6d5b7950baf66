"""Nothing silent in a batch (issue 10), through the command line: unreadable answers
listed for the instructor, instructor overrides applied and reported, and stored runs
regraded with the changed scores named."""

import csv
import json
import shutil
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

import grader.cli
from grader.cli import app
from grader.paths import data_dir

runner = CliRunner()


@pytest.fixture(autouse=True, scope="module")
def bank_read_once():
    """Every command reads its bank anew (most of its run time); in these tests each
    bank folder is read once, to keep them fast."""
    original, banks = grader.cli._bank, {}

    def cached(path):
        key = str(Path(path).resolve()) if path else None
        if key not in banks:
            banks[key] = original(path)
        return banks[key]

    patch = pytest.MonkeyPatch()
    patch.setattr(grader.cli, "_bank", cached)
    yield
    patch.undo()


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(scope="module")
def exam_dir(tmp_path_factory):
    """Three variants of the sample midterm, for students s001-s003."""
    root = tmp_path_factory.mktemp("exam")
    (root / "class.csv").write_text("student\ns001\ns002\ns003\n")
    code, _, stderr = run("generate", "sample-midterm", "--roster", root / "class.csv", "--out", root / "exam",
                          "--date", "2026-12-13")
    assert code == 0, stderr
    return root / "exam"


def key_answers(entry):
    return {p["key"]: repr(p["expected"]) for q in entry["questions"] for p in q["parts"]}


def submissions(exam_dir, folder, changes):
    """Key answers for every student, with ``changes[student][part]`` typed instead
    (a callable gets the expected value)."""
    manifest = json.loads((exam_dir / "manifest.json").read_text())
    folder.mkdir()
    for e in manifest["variants"]:
        answers = key_answers(e)
        expected = {p["key"]: p["expected"] for q in e["questions"] for p in q["parts"]}
        for part, typed in changes.get(e["student"], {}).items():
            answers[part] = typed(expected[part]) if callable(typed) else typed
        (folder / f"{e['student']}.yaml").write_text(yaml.safe_dump(
            {"student": e["student"], "exam": "sample-midterm", "variant": e["seed"], "answers": answers}))
    return folder


def grade(exam_dir, subs, book, *extra):
    return run("grade", "sample-midterm", subs, "--secret-file", exam_dir / "exam.secret", "--out", book, "-j", "1",
               *extra)


def rows(book):
    return {r["student"]: r for r in csv.DictReader(book.open())}


OVERRIDES = """\
- student: s001
  part: 1.a
  points: 1.5
  note: right method, slip in the last step
- student: s002
  part: 2.a
  accept: true
  note: the sign convention of the notes
- student: s999
  part: 1.a
  accept: true
"""


def test_unreadable_answers_are_listed_for_the_instructor(exam_dir, tmp_path):
    subs = submissions(exam_dir, tmp_path / "subs", {"s002": {"2.a": "2*(3"}})
    book = tmp_path / "g.csv"
    code, stdout, _ = grade(exam_dir, subs, book, "--json")
    assert code == 1  # an unreadable answer is a problem, as before
    report = json.loads(stdout)
    [u] = report["unreadable"]
    assert u["file"].endswith("s002.yaml") and u["student"] == "s002" and u["part"] == "2.a"
    assert u["answer"] == "2*(3" and "close the '('" in u["reason"]
    assert any(p["message"].startswith("2.a: the answer could not be read") for p in report["problems"])
    assert rows(book)["s002"]["2.a"] == "0"
    # piped, the summary prints it as a plain table: file, student, part, text as typed, reason
    code, stdout, _ = grade(exam_dir, subs, book)
    assert code == 1
    table = stdout.split("unreadable answer(s)", 1)[1].splitlines()
    assert table[1] == "file\tstudent\tpart\tanswer\treason"
    cells = table[2].split("\t")
    assert cells[0].endswith("s002.yaml") and cells[1:4] == ["s002", "2.a", "2*(3"] and "close the '('" in cells[4]


def test_overrides_change_the_points_the_gradebook_and_the_feedback(exam_dir, tmp_path):
    subs = submissions(exam_dir, tmp_path / "subs", {"s001": {"1.a": "12345"}, "s002": {"2.a": "999"}})
    (tmp_path / "overrides.yaml").write_text(OVERRIDES)
    book = tmp_path / "g.csv"
    code, stdout, stderr = grade(exam_dir, subs, book, "--overrides", tmp_path / "overrides.yaml", "--json")
    report = json.loads(stdout)
    applied = {(a["student"], a["part"]): a for a in report["overrides"]["applied"]}
    assert set(applied) == {("s001", "1.a"), ("s002", "2.a")}
    assert (applied["s001", "1.a"]["automatic"], applied["s001", "1.a"]["earned"]) == (0, 1.5)
    assert (applied["s002", "2.a"]["automatic"], applied["s002", "2.a"]["earned"]) == (0, 2)
    # the decision on a student nobody graded is a problem, with the file and its line
    [unmatched] = report["overrides"]["unmatched"]
    assert unmatched["student"] == "s999" and unmatched["message"].startswith("line 9: no graded submission")
    assert code == 1 and any(p["student"] == "s999" for p in report["problems"])
    book_rows = rows(book)
    assert book_rows["s001"]["1.a"] == "1.5" and book_rows["s001"]["total"] == "44.5"
    assert book_rows["s002"]["2.a"] == "2" and book_rows["s002"]["total"] == "45"
    feedback = tmp_path / "g-feedback"
    assert "Instructor decision: 1.5 of 2 points (right method, slip in the last step)." in (
        feedback / "s001.md").read_text()
    assert "Instructor decision: accepted (the sign convention of the notes)." in (feedback / "s002.md").read_text()
    assert "Instructor decision" not in (feedback / "s003.md").read_text()
    # the text output lists them too, and the unmatched one as a problem naming the file and line
    code, stdout, stderr = grade(exam_dir, subs, book, "--overrides", tmp_path / "overrides.yaml")
    assert "2 instructor decision(s) applied" in stdout
    assert "overrides.yaml (s999): line 9: no graded submission of student 's999'" in stderr


def test_a_malformed_overrides_file_is_a_usage_error_naming_the_line(exam_dir, tmp_path):
    subs = submissions(exam_dir, tmp_path / "subs", {})
    bad = tmp_path / "overrides.yaml"
    bad.write_text("- student: s001\n  part: 1.a\n  points: many\n")
    book = tmp_path / "g.csv"
    code, _, stderr = grade(exam_dir, subs, book, "--overrides", bad)
    assert code == 2 and "overrides.yaml line 3: 'points' must be a number" in stderr
    bad.write_text("- student: s001\n  part: 1.a\n  points: 20\n")  # more than the part is worth
    code, _, stderr = grade(exam_dir, subs, book, "--overrides", bad)
    assert code == 2 and "line 1: 20 points for s001 1.a, which is worth 2" in stderr
    assert not book.exists()  # nothing written
    assert grade(exam_dir, subs, book, "--overrides", tmp_path / "none.yaml")[0] == 2


def test_regrade_after_an_override_changes_exactly_that_score(exam_dir, tmp_path):
    subs = submissions(exam_dir, tmp_path / "subs", {"s003": {"3.a": "0"}})
    book = tmp_path / "g.csv"
    assert grade(exam_dir, subs, book)[0] == 0
    runfile = tmp_path / "g.run.json"
    stored = json.loads(runfile.read_text())
    assert [s["student"] for s in stored["submissions"]] == ["s001", "s002", "s003"]
    assert stored["submissions"][2]["answers"]["3.a"] == "0" and stored["overrides"] is None
    assert "exam.secret" in stored["secret_file"] and (exam_dir / "exam.secret").read_text().strip() not in (
        runfile.read_text())
    # nothing changed: nothing to report, and the gradebook is the same
    before = book.read_bytes()
    code, stdout, _ = run("regrade", runfile)
    assert code == 0 and stdout.startswith("no scores changed: 3 submission(s) graded again")
    assert book.read_bytes() == before
    # a decision on s003's 3.a: that score, and only that one, changes
    (tmp_path / "overrides.yaml").write_text("- {student: s003, part: 3.a, accept: true, note: ok}\n")
    code, stdout, _ = run("regrade", runfile, "--overrides", tmp_path / "overrides.yaml", "--json")
    assert code == 0
    report = json.loads(stdout)
    points = report["changes"][0]["new"]
    assert report["changes"] == [{"student": "s003", "part": "3.a", "old": 0, "new": points, "why": "override",
                                  "note": "ok"}]
    assert [(t["student"], t["new"] - t["old"]) for t in report["totals"]] == [("s003", points)]
    assert rows(book)["s003"]["3.a"] == f"{points:g}" and rows(book)["s001"] == rows(book)["s001"]
    assert "Instructor decision: accepted (ok)." in (tmp_path / "g-feedback" / "s003.md").read_text()
    assert json.loads(runfile.read_text())["overrides"].endswith("overrides.yaml")
    # the run now remembers the overrides: regrading again changes nothing
    code, stdout, _ = run("regrade", runfile)
    assert code == 0 and stdout.startswith("no scores changed")
    # removing the decision is a change too, printed as a table
    (tmp_path / "overrides.yaml").write_text("")
    code, stdout, _ = run("regrade", runfile)
    assert code == 0
    assert "student\tpart\told\tnew\twhy" in stdout and f"s003\t3.a\t{points:g}\t0\toverride" in stdout


def test_regrade_after_a_tolerance_change_in_the_bank(exam_dir, tmp_path):
    # s001 is 1% off on 1.a: wrong with the default tolerance (0.5%), right with 2%
    subs = submissions(exam_dir, tmp_path / "subs", {"s001": {"1.a": lambda x: repr(x * 1.01)}})
    book = tmp_path / "g.csv"
    assert grade(exam_dir, subs, book)[0] == 0
    assert rows(book)["s001"]["1.a"] == "0"
    bank = tmp_path / "bank"
    shutil.copytree(data_dir("exercise_bank"), bank)
    template = bank / "templates" / "absolute-encoder-reduction.yaml"
    text = template.read_text()
    assert "    unit: rad\n    points: 2\n" in text
    template.write_text(text.replace("    unit: rad\n    points: 2\n", "    unit: rad\n    points: 2\n    rtol: 0.02\n",
                                     1))
    out = tmp_path / "after" / "g2.csv"
    code, stdout, stderr = run("regrade", tmp_path / "g.run.json", "--bank", bank, "--out", out, "--json")
    assert code == 0, stderr
    report = json.loads(stdout)
    assert [(c["student"], c["part"], c["old"], c["new"], c["why"]) for c in report["changes"]] == [
        ("s001", "1.a", 0, 2, "regraded")]
    assert report["totals"][0]["student"] == "s001" and report["totals"][0]["new"] == 45
    # --out writes a new gradebook, feedback and run file; the original run is untouched
    assert rows(out)["s001"]["1.a"] == "2" and rows(book)["s001"]["1.a"] == "0"
    assert (tmp_path / "after" / "g2-feedback" / "s001.md").is_file()
    assert json.loads((tmp_path / "after" / "g2.run.json").read_text())["bank"] == str(bank.resolve())


def test_regrade_usage_errors_exit_2(exam_dir, tmp_path):
    assert run("regrade", tmp_path / "none.run.json")[0] == 2
    (tmp_path / "bad.run.json").write_text("{}")
    code, _, stderr = run("regrade", tmp_path / "bad.run.json")
    assert code == 2 and "not a usable run file" in stderr
    subs = submissions(exam_dir, tmp_path / "subs", {})
    assert grade(exam_dir, subs, tmp_path / "g.csv")[0] == 0
    (tmp_path / "o.yaml").write_text("- {student: s001, part: 1.a}\n")
    code, _, stderr = run("regrade", tmp_path / "g.run.json", "--overrides", tmp_path / "o.yaml")
    assert code == 2 and "o.yaml line 1: give either 'points: X' or 'accept: true'" in stderr
