"""Instructor overrides: the file is checked strictly (every error names its line), and
decisions replace the automatic points of exactly the part they name."""

import pytest

from grader.bank import Bank
from grader.grading import (OverridesError, Submission, apply_overrides, feedback_markdown, grade_submission,
                            gradebook_csv, part_columns, summarise)
from grader.grading.overrides import load_overrides, parse_overrides


@pytest.fixture(scope="module")
def variant():
    bank = Bank.bundled()
    return bank.variant(bank.exam("sample-midterm"), 7)


def graded(variant, student="s1", **answers):
    """A graded submission: every part answered from the key, except those given."""
    typed = {p.key: repr(p.expected) for p in variant.parts}
    typed.update({k.replace("_", "."): v for k, v in answers.items()})
    return grade_submission(Submission(student, variant.exam_id, typed, variant.seed), variant)


# -- the file ------------------------------------------------------------------------

def test_a_file_of_decisions_is_read_with_lines_and_ids_kept_as_typed():
    overrides = parse_overrides("- student: 00123\n  part: 2.a\n  accept: true\n  note: sign convention\n"
                                "- {student: s2, part: 1.b, points: 1.5}\n")
    first, second = overrides
    assert (first.student, first.part, first.accept, first.points, first.note, first.line) == (
        "00123", "2.a", True, None, "sign convention", 1)
    assert (second.student, second.part, second.accept, second.points, second.line) == ("s2", "1.b", False, 1.5, 5)


def test_an_empty_file_is_no_decisions():
    assert parse_overrides("") == [] and parse_overrides("# nothing yet\n") == []


@pytest.mark.parametrize("text, line, words", [
    ("student: s1\n", 1, "must be a list"),
    ("- s1\n", 1, "each decision is a mapping"),
    ("- student: s1\n  part: 1.a\n  points: 1\n  grade: A\n", 4, "unknown field 'grade'"),
    ("- student: s1\n  points: 1\n", 1, "'part' is missing"),
    ("- student: s1\n  part: 1.a\n", 1, "either 'points: X' or 'accept: true'"),
    ("- student: s1\n  part: 1.a\n  points: 1\n  accept: true\n", 1, "not both"),
    ("- student: s1\n  part: 1.a\n  points: lots\n", 3, "'points' must be a number"),
    ("- student: s1\n  part: 1.a\n  points: .nan\n", 3, "'points' must be a number"),
    ("- student: s1\n  part: 1.a\n  points: -1\n", 3, "at least 0"),
    ("- student: s1\n  part: 1.a\n  accept: false\n", 3, "'accept' can only be true"),
    ("- student: [s1]\n  part: 1.a\n  accept: true\n", 1, "'student' must be one piece of text"),
    ("- student: s1\n  part: 1.a\n  accept: true\n- student: s1\n  part: 1.a\n  points: 0\n", 4,
     "second decision on s1 1.a (the first is on line 1)"),
    ("- student: s1\n  part: 1.a\n  points: [1\n", 4, "not valid YAML"),
])
def test_every_malformed_file_names_its_line(text, line, words):
    with pytest.raises(OverridesError) as exc:
        parse_overrides(text)
    message = str(exc.value)
    assert f"line {line}:" in message and words in message, message


def test_a_missing_or_binary_file_is_refused_clearly(tmp_path):
    with pytest.raises(OverridesError, match="no overrides file"):
        load_overrides(tmp_path / "none.yaml")
    (tmp_path / "bin.yaml").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(OverridesError, match="not UTF-8"):
        load_overrides(tmp_path / "bin.yaml")


# -- applying ------------------------------------------------------------------------

def test_points_and_accept_replace_exactly_the_parts_named(variant):
    a, b = graded(variant, "s1", **{"1_a": "12345"}), graded(variant, "s2", **{"2_a": "2*(3"})
    decisions = parse_overrides("- {student: s1, part: 1.a, points: 1.5, note: right method}\n"
                                "- {student: s2, part: 2.a, accept: true}\n")
    outcome = apply_overrides([a, b], decisions)
    s1, s2 = outcome.graded
    assert s1.total == a.total + 1.5 and s2.total == s2.max_points
    changed = {(g.student, p.key) for g, old in zip(outcome.graded, (a, b))
               for p, q in zip(g.parts, old.parts) if p.earned != q.earned}
    assert changed == {("s1", "1.a"), ("s2", "2.a")}
    assert [(x.override.student, x.automatic, x.earned) for x in outcome.applied] == [("s1", 0.0, 1.5),
                                                                                      ("s2", 0.0, 2.0)]
    assert outcome.unmatched == []
    # the gradebook, the summary and the feedback follow the decisions
    book = gradebook_csv(outcome.graded, part_columns(outcome.graded))
    assert ",1.5," in book.splitlines()[1]
    assert {p.key: p.right for p in summarise(outcome.graded).parts}["2.a"] == 2
    fb1, fb2 = (feedback_markdown(g) for g in outcome.graded)
    assert "Instructor decision: 1.5 of 2 points (right method)." in fb1
    assert "Instructor decision: accepted." in fb2 and "`2.a`: 2 / 2 (instructor's decision)" in fb2


def test_decisions_matching_nobody_are_reported_with_their_line(variant):
    decisions = parse_overrides("- {student: s1, part: 9.z, accept: true}\n- {student: ghost, part: 1.a, points: 0}\n")
    outcome = apply_overrides([graded(variant)], decisions)
    assert outcome.applied == [] and outcome.graded[0].total == outcome.graded[0].max_points
    messages = [str(p) for p in outcome.unmatched]
    assert "line 1: the variant of 's1' has no part 9.z" in messages[0]
    assert "line 2: no graded submission of student 'ghost'" in messages[1]


def test_more_points_than_the_part_is_worth_is_an_error(variant):
    with pytest.raises(OverridesError, match=r"line 1: 5 points for s1 1.a, which is worth 2"):
        apply_overrides([graded(variant)], parse_overrides("- {student: s1, part: 1.a, points: 5}\n"))
