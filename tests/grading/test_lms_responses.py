"""Moodle's responses report read as submissions (grader/grading/lms.py): the Cloze
summary, the boxes put back together, and every row that cannot be read reported
with its row, never stopping the others."""

from __future__ import annotations

import pytest

from grader.grading.lms import MAX_CELL, answers_from_boxes, layouts_of, read_moodle_responses, split_cloze_summary

LAYOUT = [{"key": "1.a", "input": "numerical", "shape": [], "inputs": 1},
          {"key": "1.b", "input": "numerical", "shape": [3], "inputs": 3},
          {"key": "1.c", "input": "choice", "shape": [], "inputs": 1},
          {"key": "1.d", "input": "text", "shape": [], "inputs": 1}]
LAYOUTS = {42: LAYOUT, 43: LAYOUT}
HEADER = "Surname,First name,ID number,Email address,State,Grade/10.00,Question 1,Response 1\n"


def tag(seed=42, exam="quiz"):
    return f"Some text _____ [rob1 {exam} variant {seed}]"


def row(student="s1", state="Finished", question=None, response="part 1: 1; part 2: 1; part 3: 2; part 4: 3; "
        "part 5: a) up; part 6: q1 + q2", email=""):
    cells = ["Doe", "Jo", student, email, state, "5.00", question if question is not None else tag(), response]
    return ",".join('"' + c.replace('"', '""') + '"' for c in cells) + "\n"


def read(tmp_path, text, layouts=LAYOUTS, encoding="utf-8", **kw):
    path = tmp_path / "responses.csv"
    path.write_bytes(text.encode(encoding) if isinstance(text, str) else text)
    return read_moodle_responses(path, "quiz", layouts, **kw)


@pytest.mark.parametrize("summary, count, boxes", [
    ("part 1: 3.14; part 2: b) up", 2, ["3.14", "b) up"]),
    ("part 1: ; part 2: x", 2, ["", "x"]),                      # a blank box
    ("part 1: [1; 2]; part 2: {1; 2}", 2, ["[1; 2]", "{1; 2}"]),  # a response with '; ' inside
    ("part 1: a; part 3: b", 3, None),                          # a box missing
    ("part 1: a; part 2: b; part 3: c", 2, None),               # more boxes than the question has
    ("Teil 1: ja; Teil 2: nein", 2, ["ja", "nein"]),            # another language's word for "part"
    ("-", 3, ["", "", ""]),                                     # the question not answered at all
    ("", 1, [""]),
    ("just some words", 2, None),
])
def test_split_cloze_summary(summary, count, boxes):
    if boxes is None:
        with pytest.raises(ValueError):
            split_cloze_summary(summary, count)
    else:
        assert split_cloze_summary(summary, count) == boxes


def test_answers_from_boxes():
    assert answers_from_boxes(LAYOUT, ["2,5", "1,5", "", "3", "B) down", "x"]) == \
        {"1.a": "2,5", "1.b": "[1.5, , 3]", "1.c": "b", "1.d": "x"}  # a blank entry stays blank: rob1 says so
    # a number box is left to rob1's parser, which reads 2,5 as 2.5 (the entries of a vector are joined by commas)
    assert answers_from_boxes(LAYOUT, ["", "", "", "", "", ""]) == {"1.a": "", "1.b": "", "1.c": "", "1.d": ""}
    # an exam that writes decimal commas leaves them to rob1's reader
    assert answers_from_boxes(LAYOUT[:1], ["2,5"], decimal_comma=True) == {"1.a": "2,5"}
    assert answers_from_boxes(LAYOUT[2:3], ["something else"]) == {"1.c": "something else"}


def test_a_comma_that_may_be_a_thousands_separator_is_refused_never_guessed():
    """In an LMS box, 3,14 is a decimal comma; 1,500 could be 1.5 or 1500: rob1's parser
    refuses it with both readings, in a number box or in a vector's, as it does in a file."""
    from grader.answers import grade_answer

    layout = [{"key": "1.a", "input": "numerical", "shape": [], "inputs": 1},
              {"key": "1.b", "input": "numerical", "shape": [2], "inputs": 2}]
    answers = answers_from_boxes(layout, ["1,500", "1,500", "2,25"])
    number = grade_answer("number", 1.5, answers["1.a"], unit="")
    vector = grade_answer("vector", [1.5, 2.25], answers["1.b"], unit="")
    assert not number.readable and "could be 1.500" in number.message and "1500" in number.message
    assert not vector.readable and not vector.correct
    answers = answers_from_boxes(layout, ["3,14", "0,500", "2,25"])
    assert grade_answer("number", 3.14, answers["1.a"], unit="").correct
    assert grade_answer("vector", [0.5, 2.25], answers["1.b"], unit="").correct


def test_layouts_of_leaves_out_entries_without_one():
    assert layouts_of([{"seed": 1}, '{"seed": 2, "lms": []}', "[]"]) == {2: []}


def test_reader_reads_a_good_report_with_bom_and_semicolons(tmp_path):
    text = "\ufeff" + (HEADER + row()).replace(",", ";").replace("part 1: 1; part 2: 1; part 3: 2; part 4: 3; "
                                                                  "part 5: a) up; part 6: q1 + q2", "x")
    report = read(tmp_path, "\ufeff" + HEADER + row() + row("s2", question=tag(43)))
    assert report.problems == [] and report.rows == 2
    first = report.submissions[0]
    assert (first.student, first.exam, first.variant) == ("s1", "quiz", 42)
    assert first.answers == {"1.a": "1", "1.b": "[1, 2, 3]", "1.c": "a", "1.d": "q1 + q2"}
    assert report.submissions[1].variant == 43
    wrapped = read(tmp_path, HEADER + row(question="text [rob1 quiz\nvariant 43] more"))
    assert wrapped.submissions[0].variant == 43  # the question text's summary wrapped inside the tag
    semicolons = read(tmp_path, text.replace('"', ""))
    assert semicolons.rows == 1 and "Response 1" in semicolons.problems[0].message  # 'x' is no summary


def test_every_bad_row_is_reported_with_its_row(tmp_path):
    rows = [
        row(),                                               # 2: fine
        row("", email=""),                                   # 3: no student id
        row("s3", state="Overdue"),                          # 4: not finished
        row("s4", question=tag(exam="other")),               # 5: another exam's question
        row("s5", question=tag(seed=99)),                    # 6: a variant the export does not have
        row("s6", question="no tag here"),                   # 7: no variant tag
        row("s7", response="part 1: 1"),                     # 8: too few boxes
        row("s8", response="part 1: " + "1" * (MAX_CELL + 1)),  # 9: a cell too long
        row("s\x079"),                                       # 10: an id that is not printable
        row("s10", email="s10@example.edu"),                 # 11: fine
    ]
    report = read(tmp_path, HEADER + "".join(rows))
    assert [s.student for s in report.submissions] == ["s1", "s10"]
    messages = [p.message for p in report.problems]
    assert [m.split(":")[0].split(",")[0] for m in messages] == [f"row {n}" for n in range(3, 11)]
    assert "not finished" in messages[1] and "exam 'other'" in messages[2] and "variant 99" in messages[3]
    assert "Question text" in messages[4] and "answer boxes" in messages[5] and "longer than" in messages[6]


def test_the_email_is_the_student_without_an_id_number(tmp_path):
    report = read(tmp_path, HEADER + row("", email="jo@example.edu"))
    assert report.submissions[0].student == "jo@example.edu"


def test_a_report_without_question_text_grades_an_export_of_one_variant(tmp_path):
    header = "Surname,First name,Email address,State,Response 1\n"
    line = 'Doe,Jo,jo@example.edu,Finished,"part 1: 1; part 2: 1; part 3: 2; part 4: 3; part 5: b; part 6: x"\n'
    assert read(tmp_path, header + line, layouts={42: LAYOUT}).submissions[0].variant == 42
    report = read(tmp_path, header + line)  # two variants: which one is not known
    assert report.submissions == [] and "Question text" in report.problems[0].message


@pytest.mark.parametrize("content, says", [
    (b"", "empty"),
    (b"\xff\xfe\x00\x00garbage", "cannot be read"),
    (b"Surname,First name\nDoe,Jo\n", "not a Moodle responses report"),
    ("Nachname,Vorname,ID number,Antwort 1\n", "Response 1"),
    (b"\x80\x81 not utf-8", "not UTF-8"),
])
def test_a_report_that_cannot_be_read_is_one_problem(tmp_path, content, says):
    report = read(tmp_path, content)
    assert report.submissions == [] and len(report.problems) == 1 and says in report.problems[0].message
