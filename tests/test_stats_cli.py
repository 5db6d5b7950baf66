"""rob1 stats through the command line, on an exam generated, answered and graded here:
every statistic checked against numpy on the gradebook CSV and against what the
submissions were written to contain (blanks, unreadable answers, predicted mistakes)."""

import csv
import json
import random
import shutil
from collections import Counter

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from grader.cli import app

runner = CliRunner()
STUDENTS = 14


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The exam folder, the gradebook, and what each answer was written to be:
    {(student, part): "right" | "blank" | "unreadable" | "wrong" | the mistake's feedback}."""
    tmp = tmp_path_factory.mktemp("stats")
    code, _, stderr = run("generate", "sample-midterm", "--variants", STUDENTS, "--out", tmp / "exam",
                          "--date", "2026-12-13")
    assert code == 0, stderr
    manifest = json.loads((tmp / "exam" / "manifest.json").read_text())
    rng = random.Random(14)
    written, points = {}, {}
    subs = tmp / "subs"
    subs.mkdir()
    for i, entry in enumerate(manifest["variants"]):
        student, ability, answers = f"s{i:02d}", i / (STUDENTS - 1), {}
        for q in entry["questions"]:
            for part, key in zip(q["parts"], q["key"]["parts"]):
                k = part["key"]
                points[k] = part["points"]
                r = rng.random()
                if r < 0.08:
                    written[student, k] = "blank"
                    answers[k] = "  " if r < 0.04 else None
                elif r < 0.13:
                    written[student, k], answers[k] = "unreadable", "2*(3"
                elif rng.random() < ability:
                    written[student, k], answers[k] = "right", repr(part["expected"])
                elif key["mistakes"] and rng.random() < 0.7:
                    wrong, feedback = key["mistakes"][0]
                    written[student, k], answers[k] = feedback, repr(wrong)
                else:
                    written[student, k], answers[k] = "wrong", "12345"
        (subs / f"{student}.yaml").write_text(yaml.safe_dump({
            "student": student, "exam": "sample-midterm", "variant": entry["seed"],
            "answers": {k: v for k, v in answers.items() if v is not None}}))
    book = tmp / "out" / "grades.csv"
    code, _, stderr = run("grade", "sample-midterm", subs, "--out", book)
    assert code == 1 and "could not be read" in stderr  # the unreadable answers are problems of grading
    return tmp, book, written, points


def gradebook(book):
    with open(book, newline="") as f:
        rows = list(csv.DictReader(f))
    parts = [h for h in rows[0] if "." in h]
    return rows, parts, np.array([[float(r[k]) for k in parts] for r in rows])


def test_every_statistic_agrees_with_an_independent_computation(graded):
    tmp, book, written, points = graded
    code, stdout, stderr = run("stats", book, "--json")
    assert code == 0, stderr
    data = json.loads(stdout)
    rows, parts, x = gradebook(book)
    total = x.sum(axis=1)
    assert data["students"] == STUDENTS and data["left_out"] == [] and data["mistakes_available"]
    assert data["source"] == {"exam": "sample-midterm", "run_file": str(book.with_name("grades.run.json")),
                              "gradebook": str(book)}
    assert data["mean_total"] == pytest.approx(total.mean(), abs=1e-4)
    assert data["sd_total"] == pytest.approx(total.std(), abs=1e-4) and data["max_total"] == sum(points.values())
    assert [p["item"] for p in data["parts"]] == parts
    students = [r["student"] for r in rows]
    for j, (k, p) in enumerate(zip(parts, data["parts"])):
        item = x[:, j]
        assert (p["n"], p["points"]) == (STUDENTS, points[k])
        assert p["mean"] == pytest.approx(item.mean(), abs=1e-4) and p["sd"] == pytest.approx(item.std(), abs=1e-4)
        assert p["facility"] == pytest.approx(item.mean() / points[k], abs=1e-4)
        if item.std() == 0:
            assert p["discrimination"] == {"corrected": None, "plain": None}
        else:
            assert p["discrimination"]["plain"] == pytest.approx(np.corrcoef(item, total)[0, 1], abs=1e-4)
            assert p["discrimination"]["corrected"] == pytest.approx(np.corrcoef(item, total - item)[0, 1], abs=1e-4)
        what = Counter(written[s, k] for s in students)
        assert (p["blank"], p["unreadable"]) == (what["blank"], what["unreadable"])
        made = Counter({f: c for f, c in what.items() if f not in ("right", "blank", "unreadable", "wrong")})
        assert [(m["part"], m["feedback"], m["count"]) for m in p["mistakes"]] == \
            [(k, f, c) for f, c in made.most_common(3)]
    for q in data["questions"]:
        cols = [j for j, k in enumerate(parts) if k.split(".")[0] == q["item"]]
        item = x[:, cols].sum(axis=1)
        assert q["points"] == sum(points[parts[j]] for j in cols) and q["answers"] == STUDENTS * len(cols)
        assert q["discrimination"]["corrected"] == pytest.approx(np.corrcoef(item, total - item)[0, 1], abs=1e-4)
    # alpha from the covariance matrix: k / (k - 1) * (1 - trace / sum)
    cov = np.cov(x, rowvar=False)
    alpha = len(parts) / (len(parts) - 1) * (1 - np.trace(cov) / cov.sum())
    assert data["alpha"] == {"value": pytest.approx(alpha, abs=1e-4), "items": "parts", "k": len(parts)}
    flagged = {f["item"] for f in data["flagged"]}
    low = {p["item"] for p in data["parts"] if p["discrimination"]["corrected"] is not None
           and p["discrimination"]["corrected"] < 0.2}
    assert low <= flagged
    assert sum(len(p["mistakes"]) for p in data["parts"]) > 0 and sum(p["blank"] for p in data["parts"]) > 0


def test_the_table_names_what_it_shows(graded):
    tmp, book, _, _ = graded
    code, stdout, stderr = run("stats", book.parent)  # the folder: its run file is found
    assert code == 0, stderr
    lines = stdout.splitlines()
    assert lines[0] == (f"# item analysis of sample-midterm: {STUDENTS} student(s), "
                        f"from {book.parent / 'grades.run.json'}")
    assert lines[1].split("\t") == ["item", "n", "points", "mean", "sd", "facility", "disc (item-rest)", "blank",
                                    "unreadable", "look"]
    assert lines[2].startswith("1\t") and lines[3].startswith("  1.a\t")
    assert "Cronbach's alpha" in stdout and "# predicted mistakes most often made" in stdout
    code, stdout, _ = run("stats", book, "--discrimination", "plain")
    assert code == 0 and "disc (item-total)" in stdout


def test_absent_students_are_left_out(graded, tmp_path):
    tmp, book, _, _ = graded
    rows, _, _ = gradebook(book)
    header = [*rows[0], "status"]
    with open(tmp_path / "grades.csv", "w", newline="") as f:
        w = csv.DictWriter(f, header)
        w.writeheader()
        for r in rows:
            w.writerow({**r, "status": "absent" if r["student"] == "s03" else "graded"})
        w.writerow({"student": "s99", "exam": "sample-midterm", "status": "absent"})
    shutil.copy(book.with_name("grades.run.json"), tmp_path)
    code, stdout, stderr = run("stats", tmp_path / "grades.csv", "--json")
    assert code == 0, stderr
    data = json.loads(stdout)
    assert data["students"] == STUDENTS - 1 and data["left_out"] == ["s03", "s99"]
    (tmp_path / "grades.run.json").unlink()  # the gradebook alone: points only, the same students
    code, stdout, stderr = run("stats", tmp_path / "grades.csv", "--json")
    alone = json.loads(stdout)
    assert code == 0 and alone["students"] == STUDENTS - 1 and alone["left_out"] == ["s03", "s99"]
    assert [p["mean"] for p in alone["parts"]] == [p["mean"] for p in data["parts"]]
    assert [p["discrimination"] for p in alone["parts"]] == [p["discrimination"] for p in data["parts"]]
    assert all(p["facility"] is None and p["blank"] is None and p["mistakes"] == [] for p in alone["parts"])
    assert not alone["mistakes_available"] and "gradebook alone" in alone["notes"][0]
    code, stdout, stderr = run("stats", tmp_path / "grades.csv")
    assert code == 0 and "—" in stdout and "gradebook alone" in stderr


def test_a_run_file_of_an_older_rob1_says_mistakes_are_unavailable(graded, tmp_path):
    _, book, _, _ = graded
    data = json.loads(book.with_name("grades.run.json").read_text())
    for sub in data["submissions"]:
        for p in sub["parts"].values():
            del p["mistake"], p["unreadable"]
    (tmp_path / "old.run.json").write_text(json.dumps(data))
    code, stdout, stderr = run("stats", tmp_path / "old.run.json")
    assert code == 0 and "mistakes and unreadable answers unavailable" in stderr and "rob1 regrade" in stderr
    assert "predicted mistakes most often made" not in stdout
    code, _, stderr = run("regrade", tmp_path / "old.run.json", "--out", tmp_path / "new.csv")
    assert code == 0, stderr
    code, stdout, _ = run("stats", tmp_path / "new.csv", "--json")
    assert code == 0 and json.loads(stdout)["mistakes_available"]  # rob1 regrade recorded them


def test_unusable_input_is_a_usage_error_and_a_bad_row_a_problem(tmp_path):
    code, _, stderr = run("stats", tmp_path / "nope.csv")
    assert code == 2 and "no gradebook at" in stderr and "run file" in stderr
    (tmp_path / "g.csv").write_text("student,1.a,1.b\ns1,2,1\ns2,x,0\ns3,0,0\n")
    code, _, stderr = run("stats", tmp_path / "g.csv", "--discrimination", "best")
    assert code == 2 and "corrected or plain" in stderr
    code, stdout, stderr = run("stats", tmp_path / "g.csv", "--json")
    assert code == 1 and json.loads(stdout)["students"] == 2
    assert "row 3, column 1.a: 'x' is not a number of points" in json.loads(stdout)["problems"][0]
    (tmp_path / "empty.csv").write_text("student,1.a\ns1,\n")
    code, _, stderr = run("stats", tmp_path / "empty.csv")
    assert code == 2 and "no graded student" in stderr and "1 left out" in stderr
