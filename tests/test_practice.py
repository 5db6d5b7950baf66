"""Practice sessions: scripted through piped input, every command, and the summary."""

import json

from typer.testing import CliRunner

from grader.bank import Bank
from grader.cli import app
from grader.practice import PracticeSession, choose_questions

BANK = Bank.bundled()
runner = CliRunner()


def session(answers, **choose):
    questions = choose_questions(BANK, **choose)
    lines = iter(answers)
    said = []
    s = PracticeSession(questions, lambda prompt: next(lines, None), said.append)
    s.run()
    return s, questions, "\n".join(said)


def test_right_answers_score_full_marks_then_the_solution_is_shown():
    questions = choose_questions(BANK, template="multiturn-encoder-sizing", seed=4)
    answers = [str(p.expected) for p in questions[0].parts]
    s, _, text = session(answers, template="multiturn-encoder-sizing", seed=4)
    o = s.outcomes[0]
    assert o.earned == o.points == 7
    assert text.count("Correct.") == 4 and "Worked solution:" in text
    assert s.by_topic() == {"encoders": (7.0, 7.0)}


def test_commands_and_a_parse_error_that_asks_again():
    questions = choose_questions(BANK, template="absolute-encoder-reduction", seed=1)
    parts = questions[0].parts
    answers = ["help", "((", str(parts[0].expected), "hint", "skip", "0", "solution"]
    s, _, text = session(answers, template="absolute-encoder-reduction", seed=1)
    statuses = [p.status for p in s.outcomes[0].parts]
    assert statuses == ["graded", "skipped", "graded", "revealed"]
    assert s.outcomes[0].earned == parts[0].points
    assert "Write a number or an exact form" in text
    assert "Could not read that" in text and "Try again" in text
    assert "((\n  ^" in text  # the caret under the column
    assert "Hint 1 of " in text and "Skipped. The answer is" in text and "Expected: " in text


def test_quit_and_end_of_input_stop_the_session():
    s, _, _ = session(["quit"], topic="encoders", count=3, seed=2)
    assert len(s.outcomes) == 1 and s.stopped
    s, _, _ = session([], topic="transmissions", count=2, seed=2)
    assert s.stopped and all(p.status == "unanswered" for p in s.outcomes[0].parts)


def test_choice_of_questions():
    qs = choose_questions(BANK, topic="encoders", count=4, seed=9)
    assert len({q.template.id for q in qs}) == 4 and all(q.template.topic == "encoders" for q in qs)
    assert [q.params for q in qs] == [q.params for q in choose_questions(BANK, topic="encoders", count=4, seed=9)]
    assert all(q.template.difficulty == 1 for q in choose_questions(BANK, difficulty=1, count=5, seed=1))


def test_quiz_command_with_piped_input():
    questions = choose_questions(BANK, template="harmonic-drive-chain", seed=5)
    piped = "\n".join(str(p.expected) for p in questions[0].parts) + "\n"
    result = runner.invoke(app, ["quiz", "--template", "harmonic-drive-chain", "--seed", "5", "--json"], input=piped)
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["topics"]["transmissions"] == {"earned": 7.0, "points": 7.0}
    assert "Correct." in result.stderr
    result = runner.invoke(app, ["quiz", "--topic", "astrology"])
    assert result.exit_code == 2


def test_show_command():
    result = runner.invoke(app, ["show", "gray-code-multiturn", "--seed", "3", "--key"])
    assert result.exit_code == 0 and "answer:" in result.stdout and "Worked solution" in result.stdout
    result = runner.invoke(app, ["show", "sample-midterm", "--seed", "42", "--format", "tex"])
    assert result.exit_code == 0 and result.stdout.startswith("\\documentclass")
    data = json.loads(runner.invoke(app, ["show", "sample-midterm", "--json"]).stdout)
    assert len(data["questions"]) == 6 and "expected" not in data["questions"][0]["parts"][0]


def test_answers_with_units_and_decimal_commas_are_read_and_echoed():
    questions = choose_questions(BANK, template="absolute-encoder-reduction", seed=1)
    a, b, c, _ = questions[0].parts  # rad, deg, mm, bits
    answers = [f"{a.expected * 1000:.6g} mrad", f"{b.expected:.6g}°".replace(".", ","), f"{c.expected:.5g} s",
               f"{c.expected / 1000:.6g} m", f"{questions[0].parts[3].expected} bits"]
    s, _, text = session(answers, template="absolute-encoder-reduction", seed=1)
    assert [p.status for p in s.outcomes[0].parts] == ["graded"] * 4
    assert s.outcomes[0].earned == s.outcomes[0].points
    assert "Read as: " in text and " mrad = " in text  # the conversion is shown
    assert "but this part asks for a length in mm" in text  # the answer in s was asked again


def test_help_names_the_units_of_the_part():
    s, _, text = session(["help", "quit"], template="absolute-encoder-reduction", seed=1)
    assert "A plain number is in rad" in text


def test_a_class_that_writes_decimal_commas():
    questions = choose_questions(BANK, template="statics-2r-torques", seed=1)
    vector = next(p for p in questions[0].parts if p.kind == "vector")
    typed = "[" + "; ".join(f"{x:.6g}".replace(".", ",") for x in vector.expected) + "]"
    lines = iter(["skip"] * [p.label for p in questions[0].parts].index(vector.label) + [typed, "quit"])
    said = []
    PracticeSession(questions, lambda prompt: next(lines, None), said.append, decimal_comma=True).run()
    assert "Correct." in "\n".join(said), "\n".join(said)
