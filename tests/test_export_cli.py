"""``rob1 export`` and grading an LMS's responses, through the command line: export an
exam for Moodle and as QTI 2.1, grade the Moodle responses report fixture
(tests/fixtures/lms/: a UTF-8 BOM, decimal commas, a blank box, an unfinished attempt,
an unreadable row, a blank attempt, Moodle's "Overall average" row), a Moodle import
round trip, and the usage errors."""

from __future__ import annotations

import csv
import html
import io
import json
import re
import shutil
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest
from typer.testing import CliRunner

from grader.cli import app

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "lms"
EXAM = str(FIXTURES / "lms-quiz.yaml")
SECRET = FIXTURES / "exam.secret"
RESPONSES = FIXTURES / "moodle-responses.csv"
SEEDS = {"variant-01": 259188552793565, "variant-02": 249586933565052}
"""the seeds of the fixture's secret, which the responses fixture names"""

runner = CliRunner()


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(scope="module")
def moodle_export(tmp_path_factory):
    out = tmp_path_factory.mktemp("lms") / "quiz"
    code, stdout, stderr = run("export", EXAM, "--variants", 2, "--out", out, "--secret-file", SECRET,
                               "--date", "2026-12-17", "--questions", "variant", "--json")
    assert code == 0, stderr
    return out, json.loads(stdout)


def test_export_moodle_writes_the_quiz_and_the_manifest(moodle_export):
    out, report = moodle_export
    assert report["seeds"] == SEEDS and report["format"] == "moodle" and report["variants"] == 2
    assert sorted(p.name for p in out.iterdir()) == ["lms-quiz-moodle.xml", "manifest.json"]  # the secret is elsewhere
    root = ElementTree.parse(out / "lms-quiz-moodle.xml").getroot()
    assert [q.get("type") for q in root.findall("question")] == ["category", "cloze", "cloze"]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["export"] == "moodle" and [v["seed"] for v in manifest["variants"]] == list(SEEDS.values())
    assert sum(box["inputs"] for box in manifest["variants"][0]["lms"]) == 26
    assert "sheet" not in manifest["variants"][0]  # no paper files were written


def _gradebook(path: Path) -> dict[str, dict[str, str]]:
    return {row["student"]: row for row in csv.DictReader(path.open())}


def test_grade_moodle_responses_report(moodle_export, tmp_path):
    out, _ = moodle_export
    gradebook = tmp_path / "grades.csv"
    code, stdout, stderr = run("grade", EXAM, RESPONSES, "--manifest", out / "manifest.json", "--out", gradebook,
                               "--json")
    assert code == 1  # rows that could not be graded are problems
    report = json.loads(stdout)
    book = _gradebook(gradebook)
    assert sorted(book) == ["s1001", "s1002", "s1005"]
    assert book["s1001"]["total"] == "32" and book["s1001"]["variant"] == str(SEEDS["variant-01"])
    # every part graded by rob1: Moodle's numbers (one with a decimal comma, 1.a), its choices, and the free text
    assert [book["s1001"][k] for k in ("1.a", "2.a", "2.c", "3.a", "3.c", "3.e", "4.a", "4.d")] == \
        ["2", "3.5", "1", "2.5", "2.5", "1", "1.5", "1.5"]  # the part points in halves that add up
    luca = book["s1002"]  # a blank box (2.b), a wrong choice (2.c), a wrong formula, an unreadable basis
    assert [luca[k] for k in ("2.b", "2.c", "2.d", "3.a", "3.d", "4.a", "4.d")] == ["0", "0", "2.5", "0", "0", "1.5", "1.5"]
    assert luca["total"] == "25"
    assert book["s1005"]["total"] == "0"  # a finished attempt with nothing answered ('-')
    problems = [p["message"] for p in report["problems"]]
    assert any(m.startswith("row 4: the attempt is 'In progress'") for m in problems)
    assert any(m.startswith("row 5, Response 1: the response is not a Cloze summary") for m in problems)
    assert not any("Overall average" in m for m in problems)
    assert report["variants"]["from_keys"] == 2  # the export's answer keys, not solved again
    [unreadable] = report["unreadable"]
    assert unreadable["part"] == "3.d" and unreadable["student"] == "s1002"
    # the run is stored like any other, and regrades to the same gradebook
    code, _, stderr = run("regrade", gradebook.with_name("grades.run.json"), "--out", tmp_path / "again.csv")
    assert code in (0, 1), stderr
    assert _gradebook(tmp_path / "again.csv") == book


def _summary_of_right_answers(question: ElementTree.Element, layout: list[dict], entry: dict) -> str:
    """What Moodle's responses report shows for an attempt that typed each right answer:
    the right alternative of each Cloze box (a choice's text as Moodle's html_to_text
    gives it), and for the free-text boxes the key in the syntax students type."""
    from grader.answers import expected_plain
    from moodle_cloze import cloze_subquestions

    parts = {p["key"]: p for q in entry["questions"] for p in q["parts"]}
    subs = iter(cloze_subquestions(question.findtext("questiontext/text")))
    responses = []
    for box in layout:
        for _ in range(box["inputs"]):
            sub = next(subs)
            right = next(a["answer"] for a in sub["alternatives"] if a["fraction"] == 1.0)
            if box["input"] == "text":
                p = parts[box["key"]]
                right = expected_plain(p["kind"], p["expected"], "", {})
            responses.append(html.unescape(re.sub(r"<[^>]+>", "", right)))
    return "; ".join(f"part {i}: {r}" for i, r in enumerate(responses, start=1))


def test_moodle_import_round_trip_grades_the_right_answers_right(moodle_export, tmp_path):
    """Read the exported file as Moodle's importer reads it, answer every box with the
    answer Moodle holds as right, write the responses report Moodle would, and grade it."""
    out, _ = moodle_export
    manifest = json.loads((out / "manifest.json").read_text())
    questions = ElementTree.parse(out / "lms-quiz-moodle.xml").getroot().findall("question")[1:]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["Surname", "First name", "Email address", "State", "Grade/32.00", "Question 1", "Response 1"])
    for n, (question, entry) in enumerate(zip(questions, manifest["variants"]), start=1):
        text = re.sub(r"<[^>]+>", " ", question.findtext("questiontext/text"))
        w.writerow([f"Student{n}", "Test", f"st{n}@example.edu", "Finished", "32.00", html.unescape(text),
                    _summary_of_right_answers(question, entry["lms"], entry)])
    report_file = tmp_path / "responses.csv"
    report_file.write_text(buf.getvalue(), encoding="utf-8")
    code, stdout, stderr = run("grade", EXAM, report_file, "--manifest", out / "manifest.json",
                               "--out", tmp_path / "g.csv", "--json")
    report = json.loads(stdout)
    assert code == 0, report["problems"]
    assert [(g["student"], g["percent"]) for g in report["graded"]] == [("st1@example.edu", 100.0),
                                                                         ("st2@example.edu", 100.0)]


def test_export_by_question_mixes_variants_and_grades_them_back_together(tmp_path):
    """The default export: a category per exam question, each with that question of
    every variant (as R/exams does); a quiz of one random question per category gives
    a student questions of different variants, which grading puts together again."""
    out = tmp_path / "quiz"
    code, stdout, stderr = run("export", EXAM, "--variants", 3, "--out", out, "--secret-file", SECRET,
                               "--date", "2026-12-17", "--json")
    assert code == 0, stderr
    assert json.loads(stdout)["questions"] == "question"
    manifest = json.loads((out / "manifest.json").read_text())
    numbers = [q["number"] for q in manifest["variants"][0]["questions"]]
    root = ElementTree.parse(out / "lms-quiz-moodle.xml").getroot()
    elements = root.findall("question")
    categories = [q.findtext("category/text") for q in elements if q.get("type") == "category"]
    assert categories == [f"$course$/top/rob1/lms-quiz/question-{n}" for n in numbers]
    clozes = [q for q in elements if q.get("type") == "cloze"]
    assert len(clozes) == 3 * len(numbers)
    by_tag = {}
    for q in clozes:
        m = re.search(r"\[rob1 lms-quiz variant (\d+) question (\d+)\]", q.findtext("questiontext/text"))
        by_tag[int(m.group(1)), int(m.group(2))] = q
    points = {q["number"]: sum(p["points"] for p in q["parts"]) for q in manifest["variants"][0]["questions"]}
    assert all(float(q.findtext("defaultgrade")) == points[n] for (_, n), q in by_tag.items())
    # a student gets question n from variant n mod 3: answered right, box by box, as Moodle holds the answers
    entries = manifest["variants"]
    header = ["Surname", "First name", "ID number", "State", "Completed"]
    row = ["Mix", "Ed", "s7", "Finished", "17 December 2026, 10:15 AM"]
    for slot, n in enumerate(numbers, start=1):
        entry = entries[slot % 3]
        question = by_tag[entry["seed"], n]
        layout = [b for b in entry["lms"] if b["key"].split(".")[0] == str(n)]
        header += [f"Question {slot}", f"Response {slot}"]
        row += [html.unescape(re.sub(r"<[^>]+>", " ", question.findtext("questiontext/text"))),
                _summary_of_right_answers(question, layout, entry)]
    buf = io.StringIO()
    csv.writer(buf).writerows([header, row])
    (tmp_path / "responses.csv").write_text(buf.getvalue(), encoding="utf-8")
    code, stdout, stderr = run("grade", EXAM, tmp_path / "responses.csv", "--manifest", out / "manifest.json",
                               "--out", tmp_path / "g.csv", "--json")
    report = json.loads(stdout)
    assert code == 0, report["problems"]
    [graded] = report["graded"]
    assert graded["percent"] == 100.0
    mixed = " ".join(f"{n}:{entries[slot % 3]['seed']}" for slot, n in enumerate(numbers, start=1))
    assert _gradebook(tmp_path / "g.csv")["s7"]["variant"] == mixed
    code, _, stderr = run("regrade", tmp_path / "g.run.json", "--out", tmp_path / "again.csv")
    assert code == 0, stderr
    assert _gradebook(tmp_path / "again.csv") == _gradebook(tmp_path / "g.csv")


def test_export_qti_package(tmp_path):
    out = tmp_path / "qti"
    shutil.copy(SECRET, tmp_path / "exam.secret")
    code, stdout, stderr = run("export", "sample-midterm", "--format", "qti", "--variants", 2, "--out", out,
                               "--secret-file", tmp_path / "exam.secret", "--questions", "variant")
    assert code == 0, stderr
    assert "sample-midterm-qti.zip" in stdout and "rob1 grade" in stdout
    with zipfile.ZipFile(out / "sample-midterm-qti.zip") as z:
        names = sorted(z.namelist())
        assert names[0] == "imsmanifest.xml" and len([n for n in names if n.startswith("items/")]) == 2
        item = ElementTree.fromstring(z.read(names[1]))
        assert item.tag == "{http://www.imsglobal.org/xsd/imsqti_v2p1}assessmentItem"
    assert json.loads((out / "manifest.json").read_text())["export"] == "qti"


def test_export_and_grade_usage_errors(moodle_export, tmp_path):
    out, _ = moodle_export
    code, _, stderr = run("export", "sample-midterm", "--format", "pdf", "--out", tmp_path / "x")
    assert code == 2 and "--format takes moodle or qti" in stderr
    code, _, stderr = run("export", EXAM, "--out", out, "--secret-file", SECRET)
    assert code == 2 and "not empty" in stderr and "--force" in stderr
    code, _, stderr = run("export", "no-such-exam", "--out", tmp_path / "y")
    assert code == 2
    paper = tmp_path / "paper"
    paper.mkdir()
    (paper / "manifest.json").write_text('{"exam": "sample-midterm", "variants": []}')
    code, _, stderr = run("export", "sample-midterm", "--out", paper, "--force")
    assert code == 2 and "not the manifest of an export" in stderr  # --force never replaces a paper exam's keys
    code, _, stderr = run("export", EXAM, "--out", out, "--secret-file", SECRET, "--force", "--variants", 2,
                          "--date", "2026-12-17", "--questions", "variant")
    assert code == 0, stderr  # an export is replaced
    code, _, stderr = run("grade", EXAM, RESPONSES, "--out", tmp_path / "g.csv")
    assert code == 2 and "--manifest" in stderr
    code, _, stderr = run("grade", EXAM, RESPONSES, "--manifest", out / "manifest.json", "--secret-file", SECRET,
                          "--out", tmp_path / "g.csv")
    assert code == 2 and "without --secret-file" in stderr
    assert not (tmp_path / "g.csv").exists()


def test_a_csv_that_is_not_a_responses_report_is_a_problem(moodle_export, tmp_path):
    out, _ = moodle_export
    wrong = tmp_path / "gradebook.csv"
    wrong.write_text("student,exam,total\ns1,lms-quiz,3\n")
    code, stdout, _ = run("grade", EXAM, wrong, "--manifest", out / "manifest.json", "--out", tmp_path / "g.csv",
                          "--json")
    assert code == 1
    [problem] = json.loads(stdout)["problems"]
    assert "not a Moodle responses report" in problem["message"] and "Response 1" in problem["message"]


def test_overrides_apply_to_lms_attempts(moodle_export, tmp_path):
    """The instructor's decisions work on a responses report as on submission files."""
    out, _ = moodle_export
    decisions = tmp_path / "overrides.yaml"
    decisions.write_text('- student: s1002\n  part: "3.d"\n  accept: true\n  note: the span is right\n')
    code, stdout, _ = run("grade", EXAM, RESPONSES, "--manifest", out / "manifest.json", "--out", tmp_path / "g.csv",
                          "--overrides", decisions, "--json")
    assert code == 1  # the unfinished and unreadable rows are still problems
    book = _gradebook(tmp_path / "g.csv")
    assert book["s1002"]["3.d"] == "2.5" and book["s1002"]["total"] == "27.5"
