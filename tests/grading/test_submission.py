"""Submission files are hostile: every failure mode has a clear reason, and nothing the
student wrote is changed on the way in."""

import codecs
import json
import re

import pytest

from grader.grading import SubmissionError, load_submission, parse_submission

BASE = "student: s1\nexam: sample-midterm\nvariant: 42\nanswers:\n"


def test_yaml_answers_are_kept_as_typed():
    sub = parse_submission(BASE + '  "1.a": 1:30\n  "1.b": yes\n  "1.c": 0x10\n  "1.d": 2*pi/4096\n  "2.a": 1e3\n', "yaml")
    assert sub.answers == {"1.a": "1:30", "1.b": "yes", "1.c": "0x10", "1.d": "2*pi/4096", "2.a": "1e3"}
    assert (sub.student, sub.exam, sub.variant) == ("s1", "sample-midterm", 42)


def test_student_ids_keep_leading_zeros():
    sub = parse_submission("student: 00123\nexam: e\nanswers: {}\n", "yaml")
    assert sub.student == "00123"


def test_json_numbers_keep_their_digits():
    sub = parse_submission(json.dumps({"student": "s1", "exam": "e", "answers": {"1.a": 0.10, "1.b": 7}})
                           .replace("0.1", "0.100"), "json")
    assert sub.answers == {"1.a": "0.100", "1.b": "7"}


def test_lists_and_sets_are_kept_as_written():
    sub = parse_submission(BASE + '  "1.a": [1, 2,   3]\n  "1.b": {0, pi}\n  "1.c": {[0.5, 1], [1.2, -1]}\n'
                           '  "1.d": [1 2; 3 4]\n', "yaml")
    assert sub.answers == {"1.a": "[1, 2, 3]", "1.b": "{0, pi}", "1.c": "{[0.5, 1], [1.2, -1]}", "1.d": "[1 2; 3 4]"}


def test_keys_differing_only_by_spaces_are_refused():
    with pytest.raises(SubmissionError, match="appears twice"):
        parse_submission('{"student": "s", "exam": "e", "answers": {"1.b": "1", "1.b ": "2"}}', "json")


def test_deep_nesting_inside_an_answer():
    with pytest.raises(SubmissionError, match="nested too deeply"):
        parse_submission(BASE + '  "1.a": ' + "[" * 1000 + "]" * 1000 + "\n", "yaml")
    deep = '{"student": "s", "exam": "e", "answers": {"1.a": ' + "[" * 900 + "]" * 900 + "}}"
    with pytest.raises(SubmissionError, match="nested too deeply"):
        parse_submission(deep, "json")


def test_unknown_fields_are_noted_not_fatal():
    sub = parse_submission(BASE + '  "1.a": "1"\nname: Ada\n', "yaml")
    assert "name" in sub.notes[0]


@pytest.mark.parametrize("text, fmt, words", [
    ("", "yaml", "empty"), ("   \n", "yaml", "empty"), ("- a\n- b\n", "yaml", "must hold a mapping"),
    ("student: s\nanswers: {}\n", "yaml", "'exam' is missing"),
    ("student: ''\nexam: e\nanswers: {}\n", "yaml", "'student' is empty"),
    ("student: s\nexam: e\nanswers: [1, 2]\n", "yaml", "must map part keys"),
    ("student: s\nexam: e\nvariant: abc\nanswers: {}\n", "yaml", "variant must be the number"),
    ("student: s\nexam: e\nanswers: {a: 1, a: 2}\n", "yaml", "appears twice"),
    ('{"student": "s", "exam": "e", "answers": {"a": {"b": 1}}}', "json", "not a mapping"),
    ("student: [a, b]\nexam: e\nanswers: {}\n", "yaml", "one piece of text"),
    ("student: [s\n", "yaml", "not valid YAML (line"),
    ("student: s\nexam: e\nanswers: {a: &x [1], b: *x}\n", "yaml", "aliases"),
    ("a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
     "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n", "yaml", "aliases"),
    ('{"student": "s", "exam": "e", "answers": {"a": NaN}}', "json", "not valid JSON"),
    ('{"student": "s", "exam": "e", "answers": {}, "student": "t"}', "json", "appears twice"),
    ('{"student": "s", ', "json", "not valid JSON (line 1"),
    ("[" * 100000, "json", "nested too deeply"),
])
def test_rejections_say_why(text, fmt, words):
    with pytest.raises(SubmissionError, match=re.escape(words)):
        parse_submission(text, fmt)


def test_files(tmp_path):
    good = tmp_path / "a.yaml"
    good.write_text(BASE + '  "1.a": "1"\n')
    assert load_submission(good).path == good

    bom = tmp_path / "bom.yaml"
    bom.write_bytes(codecs.BOM_UTF8 + (BASE + '  "1.a": "π/2"\n').encode())
    assert load_submission(bom).answers["1.a"] == "π/2"

    utf16 = tmp_path / "notepad.yaml"
    utf16.write_bytes((BASE + '  "1.a": "1"\n').encode("utf-16"))
    assert load_submission(utf16).answers["1.a"] == "1"

    latin = tmp_path / "latin.yaml"
    latin.write_bytes((BASE + '  "1.a": "30°"\n').encode("latin-1"))
    with pytest.raises(SubmissionError, match="not UTF-8"):
        load_submission(latin)

    huge = tmp_path / "huge.json"
    huge.write_text(" " * 300_000)
    with pytest.raises(SubmissionError, match="larger than 256,000 bytes"):
        load_submission(huge)

    with pytest.raises(SubmissionError, match=".yaml, .yml or .json"):
        load_submission(tmp_path / "notes.txt")
    with pytest.raises(SubmissionError, match="does not exist"):
        load_submission(tmp_path / "missing.yaml")
    import os

    os.mkfifo(tmp_path / "pipe.yaml")  # would block a reader forever
    with pytest.raises(SubmissionError, match="not a regular file"):
        load_submission(tmp_path / "pipe.yaml")
    (tmp_path / "dangling.json").symlink_to(tmp_path / "nowhere.json")
    with pytest.raises(SubmissionError, match="symbolic link to .*nowhere.json; rob1 does not follow links"):
        load_submission(tmp_path / "dangling.json")
    (tmp_path / "real.yaml").write_text(BASE)
    (tmp_path / "link.yaml").symlink_to(tmp_path / "real.yaml")  # a good file behind it: still not followed
    with pytest.raises(SubmissionError, match="symbolic link .*copy the file itself"):
        load_submission(tmp_path / "link.yaml")


@pytest.mark.parametrize("value", ["~", "null", "Null", "NULL", ""])
def test_a_yaml_null_student_is_no_student(value):
    with pytest.raises(SubmissionError, match="'student' is empty"):
        parse_submission(f"student: {value}\nexam: e\nanswers: {{}}\n", "yaml")
    sub = parse_submission(f'student: "{value or "x"}"\nexam: e\nanswers: {{}}\n', "yaml")  # quoted: text
    assert sub.student == (value or "x")


def test_a_yaml_null_answer_is_no_answer():
    sub = parse_submission(BASE + '  "1.a": ~\n  "1.b": null\n  "1.c": "~"\n', "yaml")
    assert sub.answers == {"1.a": "", "1.b": "", "1.c": "~"}
