"""Stored runs: what is stored comes back unchanged, a run regrades to the same scores,
and the changes between two runs are named with their cause."""

import json
from dataclasses import replace

import pytest

from grader.bank import Bank
from grader.grading import (RunFileError, Submission, apply_overrides, grade_submission, load_run, record_run,
                            regrade, run_path, score_changes, unreadable_answers)
from grader.grading.overrides import parse_overrides
from grader.grading.runs import run_json


@pytest.fixture(scope="module")
def bank():
    return Bank.bundled()


@pytest.fixture(scope="module")
def exam(bank):
    return bank.exam("sample-midterm")


def graded(bank, exam, student, seed, **answers):
    variant = bank.variant(exam, seed)
    typed = {p.key: repr(p.expected) for p in variant.parts}
    typed.update({k.replace("_", "."): v for k, v in answers.items()})
    return grade_submission(Submission(student, exam.id, typed, seed, notes=("unknown field(s) x ignored",)),
                            variant)


def stored(tmp_path, bank, exam, graded_, **extra):
    run = record_run(graded_, exam=exam, exam_ref=exam.id, bank=bank, gradebook=tmp_path / "g.csv",
                     feedback=tmp_path / "g-feedback", **extra)
    path = run_path(tmp_path / "g.csv")
    path.write_text(run_json(run))
    return run, path


def test_the_run_file_sits_beside_the_gradebook():
    assert run_path("out/grades.csv").as_posix() == "out/grades.run.json"


def test_a_stored_run_comes_back_as_it_was(tmp_path, bank, exam):
    g = graded(bank, exam, "s1", 3, **{"1_a": " 1:30 ", "2_a": "2*(3"})
    (tmp_path / "exam.secret").write_text("0123456789abcdef0123456789abcdef\n")
    run, path = stored(tmp_path, bank, exam, [g], secret_file=tmp_path / "exam.secret")
    back = load_run(path)
    assert back == run
    entry = back.submissions[0]
    assert entry.answers["1.a"] == " 1:30 " and entry.answers["2.a"] == "2*(3" and entry.seed == 3
    assert entry.notes == ("unknown field(s) x ignored",)
    assert back.secret_file == str((tmp_path / "exam.secret").resolve()) and back.overrides is None
    data = json.loads(path.read_text())
    assert data["submissions"][0]["total"] == g.total and "0123456789abcdef" not in path.read_text()


def test_the_run_records_each_parts_predicted_mistake_and_whether_it_was_readable(tmp_path, bank, exam):
    variant = bank.variant(exam, 3)
    part = next(p for p in variant.parts if p.mistakes)
    g = graded(bank, exam, "s1", 3, **{part.key.replace(".", "_"): repr(part.mistakes[0][0]), "2_a": "2*(3"})
    _, path = stored(tmp_path, bank, exam, [g])
    parts = load_run(path).submissions[0].parts
    assert parts[part.key].mistake == part.mistakes[0][1] and parts[part.key].unreadable is False
    assert parts["2.a"].unreadable is True and parts["2.a"].mistake is None
    # a run file of an older rob1 has neither field: unknown, not "no mistake"
    data = json.loads(path.read_text())
    for p in data["submissions"][0]["parts"].values():
        del p["mistake"], p["unreadable"]
    path.write_text(json.dumps(data))
    old = load_run(path).submissions[0].parts[part.key]
    assert old.mistake is None and old.unreadable is None


def test_regrading_an_unchanged_run_changes_nothing(tmp_path, bank, exam):
    gs = [graded(bank, exam, "s1", 3, **{"2_a": "2*(3"}), graded(bank, exam, "s2", 4, **{"1_a": "0"})]
    run, path = stored(tmp_path, bank, exam, gs)
    again = regrade(load_run(path), bank, exam)
    assert again.failures == [] and [g.total for g in again.graded] == [g.total for g in gs]
    assert score_changes(run, again.graded) == ([], [])
    assert [(u.student, u.part, u.answer) for u in unreadable_answers(again.graded)] == [("s1", "2.a", "2*(3")]
    assert any("2.a: the answer could not be read" in p.message for p in again.notes)


def test_changes_name_their_cause(tmp_path, bank, exam):
    g = graded(bank, exam, "s1", 3, **{"1_a": "0", "2_a": "0"})
    run, _ = stored(tmp_path, bank, exam, [g])
    decided = apply_overrides([g], parse_overrides("- {student: s1, part: 1.a, accept: true, note: ok}\n")).graded
    parts, totals = score_changes(run, decided)
    assert [(c.part, c.old, c.new, c.why, c.note) for c in parts] == [("1.a", 0.0, 2.0, "override", "ok")]
    assert [(t.old, t.new) for t in totals] == [(g.total, g.total + 2)]
    # the automatic grading gives other points (as after a tolerance change)
    regraded = replace(g, parts=tuple(replace(p, earned=p.points) if p.key == "2.a" else p for p in g.parts))
    parts, _ = score_changes(run, [regraded])
    assert [(c.part, c.why) for c in parts] == [("2.a", "regraded")]


def test_a_run_of_another_exam_is_refused(tmp_path, bank, exam):
    run, _ = stored(tmp_path, bank, exam, [graded(bank, exam, "s1", 3)])
    with pytest.raises(RunFileError, match="the run is of exam 'sample-midterm'"):
        regrade(run, bank, bank.exam("practice-set"))


@pytest.mark.parametrize("text, words", [
    ("{", "not valid JSON"),
    ("[]", "wrong type"),
    ('{"rob1_run": 99}', "format version 99"),
    ('{"rob1_run": 1, "exam": "e"}', "'exam_ref' is missing"),
])
def test_a_damaged_run_file_is_refused_clearly(tmp_path, text, words):
    path = tmp_path / "g.run.json"
    path.write_text(text)
    with pytest.raises(RunFileError, match=words):
        load_run(path)
    with pytest.raises(RunFileError, match="no run file"):
        load_run(tmp_path / "none.run.json")
