"""The instructor's week through the ``rob1`` command: the roster (names, blank lines,
semicolons) through to the gradebook (a row per student, absent ones too, and the
formats Moodle and Canvas import), which of two submissions of one student is graded,
links in a submission folder, who may read each file, a ``--force`` that deletes only
what rob1 wrote, and PDFs that are the same bytes every time."""

from __future__ import annotations

import csv
import io
import json
import os
import re
import stat
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from grader.cli import app
from grader.render.pdf import have_pdflatex

runner = CliRunner()
ROOT = Path(__file__).resolve().parent.parent


def run(*args) -> tuple[int, str, str]:
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(scope="module")
def exam(tmp_path_factory):
    """A midterm generated for a roster with a blank line, semicolons and a name with a
    separator in it, under the usual umask."""
    tmp = tmp_path_factory.mktemp("week")
    roster = tmp / "class.csv"
    roster.write_text('student;name\r\ns001;Ada Lovelace\r\n\r\ns002;"Turing; Alan"\r\ns003;Grace *Hopper*\r\n'
                      "s004;Edsger Dijkstra\r\n", encoding="utf-8")
    old = os.umask(0o022)
    try:
        code, _, err = run("generate", "sample-midterm", "--roster", roster, "--out", tmp / "exam", "--date",
                           "2027-01-20")
    finally:
        os.umask(old)
    assert code == 0, err
    return tmp / "exam"


def _entries(out: Path) -> dict[str, dict]:
    return {e["student"]: e for e in json.loads((out / "manifest.json").read_text())["variants"]}


def _answer_file(path: Path, entry: dict, right: bool = True, **extra) -> None:
    answers = {p["key"]: (repr(p["expected"]) if right else "12345") for q in entry["questions"] for p in q["parts"]}
    path.write_text(yaml.safe_dump({"student": entry["student"], "exam": "sample-midterm", "variant": entry["seed"],
                                    "answers": answers, **extra}))


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text())))


def test_names_from_the_roster_are_on_the_sheets_escaped(exam):
    entries = _entries(exam)
    assert [entries[s]["student_name"] for s in ("s001", "s002", "s003")] == ["Ada Lovelace", "Turing; Alan",
                                                                             "Grace *Hopper*"]
    assert "**Student:** Ada Lovelace (s001)" in (exam / "sheets" / "s001.md").read_text()
    assert r"Grace \*Hopper\* (s003)" in (exam / "sheets" / "s003.md").read_text()  # shown as typed, not emphasis
    assert "Ada Lovelace (s001)" in (exam / "keys" / "s001.md").read_text()


def test_the_roster_line_numbers_count_blank_lines_and_a_bad_roster_is_explained(tmp_path):
    roster = tmp_path / "r.csv"
    roster.write_text("student,name\ns1,Ada\n\n\ns2,Alan\ns1,Grace\n")
    code, _, err = run("generate", "sample-midterm", "--roster", roster, "--out", tmp_path / "x")
    assert code == 2 and "r.csv:6: the student 's1' is already on line 2" in err
    roster.write_text("student,name\ns1,Lovelace, Ada\n")
    code, _, err = run("generate", "sample-midterm", "--roster", roster, "--out", tmp_path / "x")
    assert code == 2 and "r.csv:2: 3 cells but the header has 2 columns" in err and "quote" in err
    roster.write_text("matricola|nome\n1|Ada\n")
    code, _, err = run("generate", "sample-midterm", "--roster", roster, "--out", tmp_path / "x")
    assert code == 2 and "needs a header line with a 'student' column" in err and "'matricola|nome'" in err


def test_the_class_lists_an_lms_exports_are_rosters(tmp_path):
    """Canvas's gradebook export (Student is the name, SIS User ID the id) and Moodle's
    user export (first name, surname, ID number), a quoted separator in the header."""
    from grader.bank.roster import read_roster

    canvas = tmp_path / "canvas.csv"
    canvas.write_text('Student,ID,SIS User ID,SIS Login ID,Section\n"Lovelace, Ada",1,s001,ada,A\n')
    moodle = tmp_path / "moodle.csv"
    moodle.write_text("First name;Surname;ID number;Email address\nAda;Lovelace;s001;ada@uni.edu\n")
    quoted = tmp_path / "quoted.csv"
    quoted.write_text('"Name, as printed";student\nAda Lovelace;s001\n')
    for roster in (canvas, moodle):
        assert [(s.id, s.name) for s in read_roster(roster)] in ([("s001", "Lovelace, Ada")],
                                                                 [("s001", "Ada Lovelace")])
    assert [s.id for s in read_roster(quoted)] == ["s001"]
    code, _, err = run("generate", "sample-midterm", "--roster", canvas, "--out", tmp_path / "x")
    assert code == 0, err
    assert "Lovelace, Ada (s001)" in (tmp_path / "x" / "sheets" / "s001.md").read_text()


def test_the_gradebook_has_every_student_of_the_roster_and_the_newest_submission_counts(exam, tmp_path):
    entries = _entries(exam)
    subs = tmp_path / "subs"
    subs.mkdir()
    _answer_file(subs / "s001-first.yaml", entries["s001"], right=False)
    _answer_file(subs / "s001-second.yaml", entries["s001"], right=True)
    os.utime(subs / "s001-first.yaml", (2_000_000_000, 2_000_000_000))  # modified last, but...
    _answer_file(subs / "s002-a.yaml", entries["s002"], right=True, submitted="2027-01-20T10:00:00Z")
    _answer_file(subs / "s002-b.yaml", entries["s002"], right=False, submitted="2027-01-20T09:00:00+00:00")
    (subs / "s003.yaml").write_text("student: s003\nexam: sample-midterm\nvariant: 1\nanswers: {}\n")  # not theirs
    (subs / "typo.yaml").write_text("student: s0O4\nexam: sample-midterm\nanswers: {}\n")
    code, out, err = run("grade", "sample-midterm", subs, "--secret-file", exam / "exam.secret",
                         "--out", tmp_path / "grades.csv", "--jobs", "1", "--json")
    assert code == 1
    report = json.loads(out)
    rows = {r["student"]: r for r in _rows(tmp_path / "grades.csv")}
    assert list(rows) == ["s001", "s002", "s003", "s004"]  # the stranger s0O4 has no row
    assert [rows[s]["status"] for s in rows] == ["graded", "graded", "not graded", "absent"]
    assert rows["s001"]["name"] == "Ada Lovelace" and rows["s004"]["total"] == ""
    # s001: the newest by modification time is the wrong one; s002: the file's own time decides
    assert rows["s001"]["percent"] == "0.00" and rows["s002"]["percent"] == "100.00"
    problems = {Path(p["file"]).name: p["message"] for p in report["problems"]}
    assert "has 2 submissions; the newest was graded" in problems["s001-second.yaml"]
    assert "s001-first.yaml, modified 2033-05-18 03:33:20 UTC" in problems["s001-second.yaml"]
    assert "submitted 2027-01-20 10:00:00 UTC" in problems["s002-b.yaml"]
    assert "'s0O4' is not on this exam's roster" in problems["typo.yaml"]
    assert report["absent"] == [{"student": "s003", "name": "Grace *Hopper*", "status": "not graded"},
                                {"student": "s004", "name": "Edsger Dijkstra", "status": "absent"}]
    code, out, _ = run("grade", "sample-midterm", subs, "--secret-file", exam / "exam.secret",
                       "--out", tmp_path / "grades.csv", "--jobs", "1")
    assert "1 student(s) of the roster absent (no file): s004 (Edsger Dijkstra)" in _ + out
    # a regrade keeps the roster's rows
    code, _, err = run("regrade", tmp_path / "grades.run.json")
    assert code in (0, 1), err
    assert [r["status"] for r in _rows(tmp_path / "grades.csv")] == ["graded", "graded", "not graded", "absent"]


def test_gradebooks_that_moodle_and_canvas_import(exam, tmp_path):
    entries = _entries(exam)
    subs = tmp_path / "subs"
    subs.mkdir()
    _answer_file(subs / "s001.yaml", entries["s001"])
    _answer_file(subs / "s002.yaml", entries["s002"], right=False)
    for fmt in ("moodle", "canvas"):
        book = tmp_path / f"{fmt}.csv"
        code, _, err = run("grade", "sample-midterm", subs, "--secret-file", exam / "exam.secret", "--out", book,
                           "--gradebook-format", fmt, "--jobs", "1")
        assert code == 0, err
        rows = list(csv.reader(io.StringIO(book.read_text())))
        if fmt == "moodle":
            assert rows == [["ID number", "Full name", f"{_title()} (points)", f"{_title()} (percent)"],
                            ["s001", "Ada Lovelace", "45", "100.00"], ["s002", "Turing; Alan", "0", "0.00"]]
        else:
            assert rows == [["Student", "ID", "SIS User ID", "SIS Login ID", "Section", _title()],
                            ["Points Possible", "", "", "", "", "45"],
                            ["Ada Lovelace", "", "s001", "", "", "45"], ["Turing; Alan", "", "s002", "", "", "0"]]
        code, _, _ = run("regrade", tmp_path / f"{fmt}.run.json")  # the run remembers the format
        assert code == 0 and list(csv.reader(io.StringIO(book.read_text()))) == rows
        code, out, err = run("stats", book, "--json")  # from the run file: the roster names who was absent
        assert code == 0, err
        assert json.loads(out)["students"] == 2 and json.loads(out)["left_out"] == ["s003", "s004"]
    code, _, err = run("grade", "sample-midterm", subs, "--gradebook-format", "blackboard")
    assert code == 2 and "--gradebook-format takes rob1, moodle, canvas" in err


def _title() -> str:
    return "Robotics 1 - Midterm (motors, transmissions, encoders)"


def test_links_in_a_submission_folder_are_reported_not_followed(exam, tmp_path):
    entries = _entries(exam)
    outside = tmp_path / "outside"
    outside.mkdir()
    _answer_file(outside / "s001.yaml", entries["s001"])
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "s001.yaml").symlink_to(outside / "s001.yaml")
    (subs / "more").symlink_to(outside, target_is_directory=True)
    code, out, _ = run("grade", "sample-midterm", subs, "--secret-file", exam / "exam.secret",
                       "--out", tmp_path / "g.csv", "--json", "--jobs", "1")
    report = json.loads(out)
    assert code == 1 and report["graded"] == []
    messages = sorted(p["message"] for p in report["problems"])
    assert len(messages) == 2 and all("symbolic link" in m and "does not follow links" in m for m in messages)
    assert "copy the folder itself" in messages[0] + messages[1]


def test_hand_outs_are_readable_by_all_and_keys_grades_and_secrets_are_private(exam, tmp_path):
    def mode(p: Path) -> int:
        return stat.S_IMODE(p.stat().st_mode)

    assert {mode(p) for p in (exam / "sheets").iterdir()} == {0o644}
    assert {mode(p) for p in (exam / "submissions").iterdir()} == {0o644}
    assert {mode(p) for p in (exam / "keys").iterdir()} == {0o600}
    assert mode(exam / "manifest.json") == 0o600 and mode(exam / "exam.secret") == 0o600
    entries = _entries(exam)
    subs = tmp_path / "subs"
    subs.mkdir()
    _answer_file(subs / "s001.yaml", entries["s001"])
    code, _, err = run("grade", "sample-midterm", subs, "--secret-file", exam / "exam.secret",
                       "--out", tmp_path / "g.csv", "--jobs", "1")
    assert code == 0, err
    private = [tmp_path / "g.csv", tmp_path / "g.run.json", *(tmp_path / "g-feedback").glob("*.md")]
    assert {mode(p) for p in private} == {0o600}
    old = os.umask(0o077)  # an instructor who keeps everything to themselves: sheets too
    try:
        code, _, err = run("generate", "sample-midterm", "--variants", "1", "--out", tmp_path / "closed")
    finally:
        os.umask(old)
    assert code == 0, err
    assert {mode(p) for p in (tmp_path / "closed" / "sheets").iterdir()} == {0o600}


def test_force_deletes_only_what_rob1_wrote_and_nobody_changed(tmp_path):
    out = tmp_path / "exam"
    code, _, err = run("generate", "sample-midterm", "--variants", "3", "--out", out)
    assert code == 0, err
    (out / "sheets" / "my-notes.txt").write_text("mine")
    filled = out / "submissions" / "variant-02.yaml"
    filled.write_text(filled.read_text().replace('"1.a": ""', '"1.a": "2*pi/4096"'))  # a student filled it in
    code, _, err = run("generate", "sample-midterm", "--variants", "3", "--out", out, "--force")
    assert code == 2 and "submissions/variant-02.yaml" in err and "changed after" in err
    assert '"1.a": "2*pi/4096"' in filled.read_text() and (out / "sheets" / "variant-01.md").exists()  # untouched
    filled.rename(tmp_path / "collected.yaml")
    code, out_text, err = run("generate", "sample-midterm", "--variants", "2", "--out", out, "--force")
    assert code == 0, err
    assert (out / "sheets" / "my-notes.txt").read_text() == "mine"  # not rob1's: kept, and said
    assert "kept 1 file(s)" in err + out_text and "sheets/my-notes.txt" in err + out_text
    assert not (out / "sheets" / "variant-03.md").exists()  # rob1's, unchanged: removed with its variant
    assert sorted(p.name for p in (out / "submissions").iterdir()) == ["variant-01.yaml", "variant-02.yaml"]


def test_force_after_a_killed_generation_and_beside_files_it_would_not_write(tmp_path):
    out = tmp_path / "exam"
    (tmp_path / "r.csv").write_text("student\n" + "".join(f"s{i}\n" for i in range(4)))
    code, _, err = run("generate", "sample-midterm", "--roster", tmp_path / "r.csv", "--out", out)
    assert code == 0, err
    # the state a SIGKILL leaves: the temporary manifest, its last entry cut off, not yet renamed
    lines = (out / "manifest.json").read_text().splitlines(keepends=True)
    last = next(i for i in range(len(lines) - 1, -1, -1) if lines[i].lstrip().startswith("{"))
    (out / ".manifest.json.k1ll3d_x.tmp").write_text("".join(lines[:last]) + lines[last][:500])
    (out / "manifest.json").unlink()
    (out / "sheets" / "old").mkdir()
    (out / "sheets" / "old" / "s1.md").write_text("last year's sheet")  # not where this generation writes
    (out / "submissions" / "s1-b.yaml").write_text("another file of s1")
    code, _, err = run("generate", "sample-midterm", "--roster", tmp_path / "r.csv", "--out", out, "--force")
    assert code == 2 and "keys/s3.md, sheets/s3.md, submissions/s3.yaml" in err  # the cut-off entry's files
    for f in ("keys/s3.md", "sheets/s3.md", "submissions/s3.yaml"):
        (out / f).unlink()
    code, _, err = run("generate", "sample-midterm", "--roster", tmp_path / "r.csv", "--out", out, "--force")
    assert code == 0, err  # the rest the killed run wrote is rob1's: its temporary manifest said so
    assert (out / "sheets" / "old" / "s1.md").read_text() == "last year's sheet"
    assert (out / "submissions" / "s1-b.yaml").exists() and not list(out.glob(".manifest.json.*.tmp"))
    assert len(list(out.glob("sheets/*.md"))) == 4


def test_the_quick_start_output_folder_is_ignored_by_git():
    readme = (ROOT / "README.md").read_text()
    folder = re.search(r"rob1 generate \S+ --variants \d+ --out (\S+)", readme).group(1)
    assert f"/{folder}/" in (ROOT / ".gitignore").read_text().split()


needs_pdflatex = pytest.mark.skipif(not have_pdflatex() and not os.environ.get("ROB1_REQUIRE_PDFLATEX"),
                                    reason="pdflatex not installed (CI installs it and sets ROB1_REQUIRE_PDFLATEX)")


@needs_pdflatex
def test_pdf_sheets_are_the_same_bytes_every_time_and_carry_the_exam_date(tmp_path):
    (tmp_path / "exam.secret").write_text("0123456789abcdef0123456789abcdef")
    made = []
    for name in ("one", "two"):
        code, _, err = run("generate", "sample-midterm", "--variants", "1", "--out", tmp_path / name, "--format",
                           "pdf", "--date", "2027-01-20", "--secret-file", tmp_path / "exam.secret")
        assert code == 0, err
        made.append([(tmp_path / name / f).read_bytes() for f in ("sheets/variant-01.pdf", "keys/variant-01.pdf")])
    assert made[0] == made[1]
    for pdf in made[0]:
        assert b"/CreationDate (D:20270120000000Z)" in pdf and b"/ModDate (D:20270120000000Z)" in pdf
