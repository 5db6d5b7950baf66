"""The whole path through the command line: generate variants, answer them from the
keys (right, wrong and hostile), grade, and check every score exactly."""

import csv
import json
import subprocess
import sys

import yaml
from typer.testing import CliRunner

from grader.cli import app

runner = CliRunner()


def run(*args):
    result = runner.invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


def generate(tmp_path, *extra):
    out = tmp_path / "exam"
    code, stdout, stderr = run("generate", "sample-midterm", "--out", str(out), "--date", "2026-12-13", *extra)
    assert code == 0, stderr
    return out, json.loads((out / "manifest.json").read_text())


def write(path, student, seed, answers):
    path.write_text(yaml.safe_dump({"student": student, "exam": "sample-midterm", "variant": seed, "answers": answers}))


def key_answers(entry):
    return {p["key"]: repr(p["expected"]) for q in entry["questions"] for p in q["parts"]}


def test_generate_answer_and_grade_exactly(tmp_path):
    roster = tmp_path / "class.csv"
    roster.write_text("student,name\ns001,Ada Lovelace\ns002,Alan Turing\ns003,Grace Hopper\ns004,Edsger Dijkstra\n")
    out, manifest = generate(tmp_path, "--roster", str(roster))
    entries = {e["student"]: e for e in manifest["variants"]}
    assert sorted(entries) == ["s001", "s002", "s003", "s004"]
    for e in entries.values():
        for f in ("sheet", "key", "submission"):
            assert (out / e[f]).is_file()
    sheet = (out / entries["s001"]["sheet"]).read_text()
    assert "s001" in sheet and str(entries["s001"]["seed"]) in sheet and "`1.a`" in sheet
    assert "**Answer:**" not in sheet and "Worked solution" in (out / entries["s001"]["key"]).read_text()
    assert (out / "exam.secret").read_text().strip() not in sheet

    subs = tmp_path / "subs"
    subs.mkdir()
    # s001: every answer from the key
    write(subs / "s001.yaml", "s001", entries["s001"]["seed"], key_answers(entries["s001"]))
    # s002: key answers but 1.a wrong, 2.a unreadable, 3.a missing
    a = key_answers(entries["s002"])
    a["1.a"], a["2.a"] = "12345", "2*(3"
    del a["3.a"]
    write(subs / "s002.yaml", "s002", entries["s002"]["seed"], a)
    # s003: tries s001's variant (with s001's answers): refused, not silently graded
    write(subs / "s003.yaml", "s003", entries["s001"]["seed"], key_answers(entries["s001"]))
    # s004: hostile answers everywhere, no variant (derived from the secret)
    (subs / "s004.json").write_text(json.dumps({"student": "s004", "exam": "sample-midterm", "answers": {
        k: "__import__('os').system('touch CANARY')" for k in key_answers(entries["s004"])}}))
    (subs / "broken.yaml").write_text("student: [\n")
    (subs / "other.yaml").write_text("student: s9\nexam: final\nanswers: {}\n")

    book = tmp_path / "grades.csv"
    code, stdout, stderr = run("grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"),
                               "--out", str(book), "--json")
    assert code == 1, stderr  # problems were found
    report = json.loads(stdout)
    graded = {g["student"]: g for g in report["graded"]}
    assert sorted(graded) == ["s001", "s002", "s004"]
    assert graded["s001"]["total"] == graded["s001"]["max"] == 45
    part_points = {p["key"]: p["points"] for p in graded["s002"]["parts"]}
    assert graded["s002"]["total"] == 45 - part_points["1.a"] - part_points["2.a"] - part_points["3.a"]
    assert graded["s004"]["total"] == 0
    problems = {(p["file"].rsplit("/", 1)[-1], p["message"].split(" ")[0]) for p in report["problems"]}
    files_with_problems = {f for f, _ in problems}
    assert {"s002.yaml", "s003.yaml", "s004.json", "broken.yaml", "other.yaml"} <= files_with_problems
    messages = " ".join(p["message"] for p in report["problems"])
    assert "not the one of student 's003'" in messages
    assert "for exam 'final'" in messages and "not valid YAML" in messages and "no entry for 3.a" in messages
    assert not (tmp_path / "CANARY").exists()

    rows = {r["student"]: r for r in csv.DictReader(book.open())}
    assert rows["s001"]["total"] == "45" and rows["s001"]["percent"] == "100.00"
    assert rows["s002"]["1.a"] == "0" and float(rows["s002"]["1.b"]) == part_points["1.b"]

    # feedback files: each part with the answer as written, the verdict, the expected answer and the message
    fb = (tmp_path / "grades-feedback" / "s002.md").read_text()
    assert "`1.a`: 0 / " in fb and "Your answer: `12345`" in fb and "Expected: `" in fb
    assert "no entry for 3.a" in fb and "*(no answer)*" in fb
    assert not (tmp_path / "grades-feedback" / "s003.md").exists()
    summary = report["summary"]
    assert summary["students"] == 3
    assert set(summary["most_wrong"][:3]) == {"1.a", "2.a", "3.a"}
    by_key = {p["key"]: p for p in summary["parts"]}
    assert by_key["1.a"]["right"] == 1 and by_key["1.b"]["right"] == 2

    # a re-run gives the same gradebook, byte for byte, whatever the number of workers
    before = book.read_bytes()
    for jobs in ("1", "2"):
        run("grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"), "--out", str(book),
            "--jobs", jobs)
        assert book.read_bytes() == before


def test_a_wrong_secret_is_named_as_such(tmp_path):
    roster = tmp_path / "class.csv"
    roster.write_text("student\na1\na2\na3\n")
    out, manifest = generate(tmp_path, "--roster", str(roster))
    subs = tmp_path / "subs"
    subs.mkdir()
    for e in manifest["variants"]:
        write(subs / f"{e['student']}.yaml", e["student"], e["seed"], key_answers(e))
    wrong = tmp_path / "wrong.secret"
    wrong.write_text("0123456789abcdef0123456789abcdef\n")
    code, stdout, stderr = run("grade", "sample-midterm", str(subs), "--secret-file", str(wrong), "--out",
                               str(tmp_path / "g.csv"), "--json")
    report = json.loads(stdout)
    assert code == 1 and report["graded"] == []
    assert "probably not the secret" in report["problems"][0]["message"]
    code, stdout, _ = run("grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"), "--out",
                          str(tmp_path / "g.csv"), "--json")
    assert code == 0 and len(json.loads(stdout)["graded"]) == 3


def test_generation_is_reproducible_and_refuses_to_overwrite(tmp_path):
    out, manifest = generate(tmp_path, "--variants", "3")
    code, _, stderr = run("generate", "sample-midterm", "--out", str(out), "--variants", "3")
    assert code == 2 and "--force" in stderr
    first = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    code, _, _ = run("generate", "sample-midterm", "--out", str(out), "--variants", "3", "--force", "--date", "2026-12-13")
    assert code == 0
    again = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert again == first


def test_solve_and_list_json():
    code, stdout, _ = run("solve", "absolute-encoder-reduction", "--set", "bits=12", "--set", "eta=100",
                          "--set", "L=0.5", "--json")
    assert code == 0
    data = json.loads(stdout)
    assert data["params"] == {"bits": 12, "eta": 100, "L": 0.5}
    expected = {p["key"]: p["expected"] for p in data["parts"]}
    assert expected["a"] == 2 * 3.141592653589793 / 4096 and expected["d"] == 19
    code, stdout, _ = run("list", "--json", "--topic", "encoders")
    assert code == 0 and {t["topic"] for t in json.loads(stdout)} == {"encoders"}


def test_usage_errors_exit_2():
    assert run("solve", "no-such-template")[0] == 2
    assert run("solve", "absolute-encoder-reduction", "--set", "bits")[0] == 2
    assert run("solve", "absolute-encoder-reduction", "--set", "bits=many")[0] == 2
    assert run("solve", "absolute-encoder-reduction", "--set", "nope=1")[0] == 2
    assert run("grade", "sample-midterm", "/no/such/folder")[0] == 2
    assert run("generate", "sample-midterm", "--out", "x")[0] == 2  # neither --variants nor --roster
    assert run("list", "--topic", "astrology")[0] == 2
    assert run("frobnicate")[0] == 2


def test_help_does_not_import_sympy_or_numpy():
    code = ("import sys, grader.cli\n"
            "try:\n    grader.cli.app(['--help'])\nexcept SystemExit:\n    pass\n"
            "print(sorted(m for m in ('sympy', 'numpy', 'jinja2', 'yaml') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().endswith("[]")


def test_python_m_grader_runs_the_same_app():
    out = subprocess.run([sys.executable, "-m", "grader", "--help"], capture_output=True, text=True, check=True)
    assert "generate" in out.stdout and "grade" in out.stdout


def test_review_findings_on_the_grading_workflow(tmp_path):
    """Defects found by fuzzing rob1 grade, kept as regressions."""
    roster = tmp_path / "class.csv"
    roster.write_text('student\na/b\na_b\na b\n=HYPERLINK("x")\n')
    out, manifest = generate(tmp_path, "--roster", str(roster))
    subs = tmp_path / "subs"
    subs.mkdir()
    for i, e in enumerate(manifest["variants"]):
        write(subs / f"{i}.yaml", e["student"], e["seed"], key_answers(e))
    (subs / "typo.json").write_text(json.dumps({"student": "A/B", "exam": "sample-midterm", "answers": {}}))
    book = tmp_path / "g.csv"
    code, stdout, _ = run("grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"),
                          "--out", str(book), "--json")
    report = json.loads(stdout)
    # every student graded, each with their own feedback file
    assert sorted(g["student"] for g in report["graded"]) == sorted(e["student"] for e in manifest["variants"])
    assert len(list((tmp_path / "g-feedback").glob("*.md"))) == 4
    # a student not on the roster is reported and not graded
    assert code == 1 and any("not on this exam's roster" in p["message"] for p in report["problems"])
    # a spreadsheet does not run a student id as a formula
    assert "'=HYPERLINK" in book.read_text()
    # a re-run with fewer files leaves no feedback of the previous run behind
    (subs / "0.yaml").unlink()
    run("grade", "sample-midterm", str(subs), "--secret-file", str(out / "exam.secret"), "--out", str(book))
    assert len(list((tmp_path / "g-feedback").glob("*.md"))) == 3
    # output paths are checked before grading (exit 2, no traceback)
    assert run("grade", "sample-midterm", str(subs), "--out", str(tmp_path))[0] == 2
    assert run("grade", "sample-midterm", str(subs), "--out", str(book / "x.csv"))[0] == 2
    assert run("generate", "sample-midterm", "--variants", "1", "--out", str(book))[0] == 2


def test_rosters_and_parameters_are_checked_like_submissions(tmp_path):
    long_id = tmp_path / "long.csv"
    long_id.write_text("student\n" + "x" * 300 + "\n")
    code, _, stderr = run("generate", "sample-midterm", "--roster", str(long_id), "--out", str(tmp_path / "o"))
    assert code == 2 and "at most 100 printable characters" in stderr
    twice = tmp_path / "twice.csv"
    twice.write_text("student,student\na,b\n")
    assert run("generate", "sample-midterm", "--roster", str(twice), "--out", str(tmp_path / "o2"))[0] == 2
    assert run("solve", "absolute-encoder-reduction", "--set", "L=inf")[0] == 2
