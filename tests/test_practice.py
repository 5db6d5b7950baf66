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


# -- the quiz fixes of issue 14, each through the rob1 command ------------------------

import io  # noqa: E402
import re  # noqa: E402
import shlex  # noqa: E402

import typer.testing  # noqa: E402

from grader.practice.hints import numbers_in, part_steps  # noqa: E402
from grader.render.terminal import latex_to_text, markdown_to_text  # noqa: E402


def quiz(args, piped, history=None):
    extra = ["--history", str(history)] if history else ["--no-history"]
    return runner.invoke(app, ["quiz", *args, *extra], input=piped)


def test_hint_gives_the_next_step_of_the_current_part():
    q = choose_questions(BANK, template="absolute-encoder-reduction", seed=1)[0]
    steps = part_steps(q.steps, q.parts)
    assert [len(steps[p.label]) for p in q.parts] == [1, 1, 1, 1]
    result = quiz(["--template", "absolute-encoder-reduction", "--seed", "1"], "skip\nhint\nhint\nquit\n")
    assert result.exit_code == 0, result.output
    own = steps["b"][0]
    assert f"Hint 1 of 1 for part b: {markdown_to_text(own.title)}: {latex_to_text(own.formula)}" in result.stdout
    assert "No more hints for part b" in result.stdout
    assert markdown_to_text(steps["a"][0].title) not in result.stdout.split("b> hint")[1]  # not part a's step again


def test_after_the_solution_the_remaining_parts_are_not_asked_or_scored():
    q = choose_questions(BANK, template="multiturn-encoder-sizing", seed=1)[0]
    right = str(q.parts[0].expected)
    result = runner.invoke(app, ["quiz", "--template", "multiturn-encoder-sizing", "--seed", "1", "--no-history",
                                 "--json"], input=f"{right}\nsolution\n{right}\n{right}\n")
    assert result.exit_code == 0, result.stderr
    parts = json.loads(result.stdout)["questions"][0]["parts"]
    assert [p["status"] for p in parts] == ["graded", "revealed", "revealed", "revealed"]
    assert [p["earned"] for p in parts] == [q.parts[0].points, 0, 0, 0]
    assert "c>" not in result.stderr and "part(s) c, d of this question are not asked" in result.stderr


def test_json_holds_every_answer_as_typed_with_its_verdict_and_message():
    q = choose_questions(BANK, template="absolute-encoder-reduction", seed=1)[0]
    typed = ["  ((  ", f"{q.parts[0].expected}", "0.5", "skip", "quit"]
    result = runner.invoke(app, ["quiz", "--template", "absolute-encoder-reduction", "--seed", "1", "--no-history",
                                 "--json"], input="\n".join(typed) + "\n")
    data = json.loads(result.stdout)
    a, b, c, d = data["questions"][0]["parts"]
    assert [x["answer"] for x in a["answers"]] == ["  ((  ", typed[1]]  # exactly as typed, spaces kept
    assert [x["verdict"] for x in a["answers"]] == ["unreadable", "correct"]
    assert a["answers"][0]["message"] and a["answers"][1]["message"] == "Correct."
    assert b["answers"][0]["verdict"] == "wrong" and "Expected: " in b["answers"][0]["message"]
    assert c["answers"] == [{"answer": "skip", "verdict": "skipped", "score": 0.0,
                             "message": c["answers"][0]["message"]}] and c["status"] == "skipped"
    assert d["status"] == "unanswered" and data["interrupted"] is False


def test_help_is_specific_to_the_part_kind_and_unit():
    result = quiz(["--template", "absolute-encoder-reduction", "--seed", "1"], "help\n0\nhelp\n0\n0\nhelp\nquit\n")
    out = result.stdout
    assert "Part a asks for a number or an exact form, an angle in rad." in out
    assert "Part b asks for a number or an exact form, an angle in deg." in out
    assert "Part d asks for a whole number" in out and "A plain number is in bits" in out
    result = quiz(["--template", "dh-which-table", "--seed", "1"], "help\nquit\n")
    assert "asks for one of the choices: a) Table A, b) Table B" in result.stdout
    result = runner.invoke(app, ["quiz", "--template", "absolute-encoder-reduction", "--seed", "1", "--no-history",
                                 "--decimal-comma"], input="help\nquit\n")
    assert "This session reads decimal commas" in result.stdout


class _InterruptAfter(io.BytesIO):
    """Standard input that gives its lines, then raises KeyboardInterrupt (Ctrl-C)."""

    def _check(self):
        if self.tell() >= len(self.getbuffer()):
            raise KeyboardInterrupt

    def read(self, *a):
        self._check()
        return super().read(*a)

    def read1(self, *a):
        self._check()
        return super().read1(*a)

    def readline(self, *a):
        self._check()
        return super().readline(*a)


def test_ctrl_c_shows_the_summary_and_exits_130(monkeypatch):
    q = choose_questions(BANK, template="multiturn-encoder-sizing", seed=1)[0]
    monkeypatch.setattr(typer.testing, "make_input_stream",
                        lambda data, charset: _InterruptAfter((data or "").encode(charset)))
    result = runner.invoke(app, ["quiz", "--template", "multiturn-encoder-sizing", "--seed", "1", "--no-history"],
                           input=f"{q.parts[0].expected}\n")
    assert result.exit_code == 130, result.output
    assert "Interrupted: the session ends here." in result.stdout
    assert "Summary" in result.stdout and "encoders\t2\t7\t29%" in result.stdout
    result = runner.invoke(app, ["quiz", "--template", "multiturn-encoder-sizing", "--seed", "1", "--no-history",
                                 "--json"], input=f"{q.parts[0].expected}\n")
    data = json.loads(result.stdout)
    assert result.exit_code == 130 and data["interrupted"] is True
    assert [p["status"] for p in data["questions"][0]["parts"]] == ["graded"] + ["unanswered"] * 3
    # the end of the input is not an interruption
    monkeypatch.undo()
    result = quiz(["--template", "multiturn-encoder-sizing", "--seed", "1"], f"{q.parts[0].expected}\n")
    assert result.exit_code == 0 and "Interrupted" not in result.stdout


def test_the_help_example_of_quiz_works():
    text = runner.invoke(app, ["quiz", "--help"]).stdout
    line = next(x.strip() for x in text.splitlines() if x.strip().startswith("printf "))
    printf, pipe, command = line.partition(" | ")
    piped = shlex.split(printf)[1].replace("\\n", "\n")
    args = shlex.split(command)
    assert args[:2] == ["rob1", "quiz"]
    result = runner.invoke(app, [*args[1:], "--json"], input=piped)
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert all(p["status"] == "graded" and p["earned"] == p["points"] for p in data["questions"][0]["parts"])


def test_statement_numbers_pasted_back_are_read():
    q = choose_questions(BANK, template="control-single-link-torque", seed=2)[0]
    numbers = numbers_in(markdown_to_text(q.statement))
    assert "2 × 10⁻⁵ kg m²" in numbers and "9.81 m/s²" in numbers
    piped = ["2 × 10⁻⁵ kg m²"] + ["−2 × 10⁻⁵"] * (len(q.parts) - 1)  # as printed: ×, superscripts, unicode minus
    result = quiz(["--template", "control-single-link-torque", "--seed", "2"], "\n".join(piped) + "\n")
    assert result.exit_code == 0, result.output
    assert "Could not read that" not in result.stdout, result.stdout
    assert result.stdout.count("Read as: ") == len(q.parts)
