"""The commands of rob1 as library calls (grader.workflow), and the pieces they are made
of, each in the module that owns its file: the exam secret, the exam folder and its
manifest, the grading outputs, the JSON shapes, the worked steps."""

import json
import os
import stat

import pytest
import yaml

from grader.bank import UnknownId
from grader.bank.seeds import ensure_secret
from grader.grading import OutputPathError, Problem, check_output_paths, feedback_folder, output_paths
from grader.render.folder import (ExamFolderError, FolderNotEmpty, ManifestError, manifest_students,
                                  prepare_exam_folder)
from grader.render.terminal import variant_text, worked_steps
from grader.workflow import (InputError, generate_exam, grade_exam, regrade_run, solve_template, templates_of,
                             variant_of)

SECRET = "0123456789abcdef0123456789abcdef"


# -- the pieces -----------------------------------------------------------------------

def test_a_new_secret_is_never_readable_by_others(tmp_path):
    old = os.umask(0)  # the most permissive umask: the file is still 0600
    try:
        secret, created = ensure_secret(tmp_path / "deep" / "exam.secret")
    finally:
        os.umask(old)
    assert created and len(secret) == 64
    assert stat.S_IMODE((tmp_path / "deep" / "exam.secret").stat().st_mode) == 0o600
    (tmp_path / "short.secret").write_text("abc\n")
    with pytest.raises(ValueError, match="at least 16 characters"):
        ensure_secret(tmp_path / "short.secret")
    with pytest.raises(ValueError, match="is a folder"):
        ensure_secret(tmp_path)


def test_an_exam_folder_is_prepared_without_losing_what_must_be_kept(tmp_path):
    out = tmp_path / "exam"
    prepare_exam_folder(out)  # created
    prepare_exam_folder(out)  # empty: fine
    for sub in ("sheets", "keys", "submissions"):
        (out / sub).mkdir()
        (out / sub / "old.md").write_text("x")
    (out / "exam.secret").write_text(SECRET)
    (out / "notes.txt").write_text("mine")
    with pytest.raises(FolderNotEmpty) as info:
        prepare_exam_folder(out)
    assert info.value.path == out and (out / "sheets" / "old.md").exists()
    # no manifest says rob1 wrote them: force keeps them, and refuses when the generation would write over one
    assert prepare_exam_folder(out, force=True, names=["new"]) == ["keys/old.md", "sheets/old.md",
                                                                   "submissions/old.md"]
    with pytest.raises(ExamFolderError, match="no readable manifest.json.*: keys/old.md, sheets/old.md"):
        prepare_exam_folder(out, force=True, names=["old"])
    (out / "sheets" / ".s1.md.k3j_9xq2.tmp").write_text("half a sheet")  # a killed run's temporary file
    prepare_exam_folder(out, force=True, names=["new"])
    assert not (out / "sheets" / ".s1.md.k3j_9xq2.tmp").exists() and (out / "sheets" / "old.md").exists()
    assert (out / "notes.txt").read_text() == "mine"
    with pytest.raises(ExamFolderError, match="is a file"):
        prepare_exam_folder(out / "notes.txt")


def test_the_manifest_is_read_where_it_is_written(tmp_path):
    path = tmp_path / "manifest.json"
    path.write_text(json.dumps({"variants": [{"student": "s1"}, {"student": "s2"}]}))
    assert set(manifest_students(path)) == {"s1", "s2"}
    path.write_text(json.dumps({"variants": [{"student": None}]}))
    assert manifest_students(path) is None  # anonymous variants: no roster
    for text in ("{", "[]", '{"variants": 3}', '{"variants": [7]}'):
        path.write_text(text)
        with pytest.raises(ManifestError, match="cannot read the manifest"):
            manifest_students(path)
    with pytest.raises(ManifestError):
        manifest_students(tmp_path / "none.json")


def test_grading_outputs_sit_beside_the_gradebook_and_are_checked_before_grading(tmp_path):
    paths = output_paths(tmp_path / "g.csv")
    assert (paths.feedback, paths.run_file) == (tmp_path / "g-feedback", tmp_path / "g.run.json")
    assert feedback_folder(tmp_path / "x" / "book.csv") == tmp_path / "x" / "book-feedback"
    check_output_paths(paths)  # nothing exists yet: fine
    (tmp_path / "file").write_text("")
    for bad, words in [(output_paths(tmp_path), "the gradebook .* is a folder"),
                       (output_paths(tmp_path / "file" / "g.csv"), "file is a file, not a folder"),
                       (output_paths(tmp_path / "g.csv", tmp_path / "file"), "feedback folder .* is a file")]:
        with pytest.raises(OutputPathError, match=words):
            check_output_paths(bad)


def test_a_problem_of_the_whole_batch_has_no_file():
    assert Problem(None, "wrong secret").to_dict() == {"file": None, "student": None, "message": "wrong secret"}


def test_worked_steps_are_one_numbered_line_each_with_the_note(bank):
    q = solve_template(bank, "absolute-encoder-reduction", fixed={"bits": "12", "eta": "100", "L": "0.5"})
    assert q.params == {"bits": 12, "eta": 100, "L": 0.5} and q.parts[-1].expected == 19
    lines = worked_steps(q.steps, "  ")
    assert len(lines) == len(q.steps) and lines[0].startswith("  1. ")
    noted = [s for s in q.steps if s.note]
    assert noted and all(any(line.endswith(f"  ({s.note})") for line in lines) for s in noted)
    text = variant_text(variant_of(bank, "absolute-encoder-reduction", 0), key=True)
    assert "Worked solution:" in text and "answer: " in text
    assert "answer: " not in variant_text(variant_of(bank, "absolute-encoder-reduction", 0))


# -- the calls ------------------------------------------------------------------------

def test_unknown_ids_and_unusable_inputs_have_their_own_errors(bank):
    with pytest.raises(UnknownId) as info:
        solve_template(bank, "no-such-template")
    assert isinstance(info.value, KeyError) and str(info.value).startswith("no template 'no-such-template'")
    with pytest.raises(UnknownId, match="no exam 'nope'"):
        variant_of(bank, "nope")
    for fixed, words in [({"nope": "1"}, "has no parameter 'nope'"), ({"bits": "many"}, "is not a whole number from 10"),
                         ({"bits": "12.5"}, "is not a whole number"), ({"L": "inf"}, "is not a number from 0.3"),
                         ({"L": "7"}, "is not a number from 0.3 to 1.2")]:
        with pytest.raises(InputError, match=words):
            solve_template(bank, "absolute-encoder-reduction", fixed=fixed)
    with pytest.raises(InputError, match="unknown topic 'astrology'"):
        templates_of(bank, "astrology")
    assert {t.topic for t in templates_of(bank, "encoders")} == {"encoders"}


def test_generate_grade_and_regrade_as_library_calls(bank, tmp_path):
    roster = tmp_path / "class.csv"
    roster.write_text("student\ns1\ns2\n")
    out = tmp_path / "exam"
    generated = generate_exam(bank, "sample-midterm", out, roster=roster, date="2026-12-13")
    assert generated.secret_created and generated.secret_file == out / "exam.secret"
    data = generated.to_dict()
    assert data["variants"] == 2 and set(data["seeds"]) == {"s1", "s2"} and data["manifest"] == str(out / "manifest.json")
    # a folder in use is refused, naming why (the cause is the folder module's own error)
    with pytest.raises(InputError) as info:
        generate_exam(bank, "sample-midterm", out, variants=1)
    assert isinstance(info.value.__cause__, FolderNotEmpty)
    # a secret that cannot be used fails before the folder is touched
    (tmp_path / "short.secret").write_text("abc")
    with pytest.raises(InputError, match="at least 16"):
        generate_exam(bank, "sample-midterm", out, variants=1, force=True, secret_file=tmp_path / "short.secret")
    assert (out / "sheets" / "s1.md").exists()

    manifest = json.loads((out / "manifest.json").read_text())
    subs = tmp_path / "subs"
    subs.mkdir()
    for e in manifest["variants"]:
        answers = {p["key"]: repr(p["expected"]) for q in e["questions"] for p in q["parts"]}
        (subs / f"{e['student']}.yaml").write_text(yaml.safe_dump(
            {"student": e["student"], "exam": "sample-midterm", "variant": e["seed"], "answers": answers}))
    (subs / "stranger.yaml").write_text("student: s9\nexam: sample-midterm\nanswers: {}\n")
    with pytest.raises(InputError, match="no such file or folder"):
        grade_exam(bank, "sample-midterm", [tmp_path / "none"], gradebook=tmp_path / "g.csv")
    report = grade_exam(bank, "sample-midterm", [subs], gradebook=tmp_path / "g.csv",
                        secret_file=out / "exam.secret", jobs=1)
    # the manifest beside the secret is the roster: the stranger is a problem, not graded
    assert [g.student for g in report.graded] == ["s1", "s2"] and all(g.percent == 100 for g in report.graded)
    assert [p.student for p in report.problems] == ["s9"] and "not on this exam's roster" in report.problems[0].message
    data = json.loads(json.dumps(report.to_dict()))
    assert list(data) == ["exam", "gradebook", "feedback", "run", "files", "graded", "problems", "unreadable",
                          "overrides", "summary", "variants", "absent"]
    # graded against the answer keys of the manifest beside the secret: no variant solved again
    assert data["variants"] == {"from_keys": 2, "built": 0, "questions_solved": 0, "keys_unused": None}
    assert data["files"] == 3 and data["overrides"] == {"file": None, "applied": [], "unmatched": []}
    assert (tmp_path / "g-feedback" / "s1.md").is_file() and report.paths.run_file.is_file()

    from grader.grading import load_run

    run = load_run(report.paths.run_file)
    again = regrade_run(run, bank, run_file=report.paths.run_file, out=tmp_path / "v2" / "g.csv")
    assert not again.failures and not again.changes and not again.totals
    assert (tmp_path / "v2" / "g-feedback" / "s2.md").is_file()
    assert json.loads(json.dumps(again.to_dict()))["students"] == 2
    (tmp_path / "bad.yaml").write_text("- {student: s1, part: 1.a}\n")
    with pytest.raises(InputError, match="^overrides: .*bad.yaml line 1"):
        regrade_run(run, bank, run_file=report.paths.run_file, overrides=tmp_path / "bad.yaml")
