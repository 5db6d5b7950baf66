"""The answer parser: a table of (input, value) cases, then one class per failure mode."""

import math
import os
import time

import pytest

from grader.answers import AnswerError, grade_answer, parse

VALUES = [
    ("3.5e-3", 3.5e-3), ("2*pi/4096", 2 * math.pi / 4096), ("2pi/4096", 2 * math.pi / 4096),
    ("sqrt(2)/2", math.sqrt(2) / 2), ("30 deg", math.pi / 6), ("30°", math.pi / 6), ("-30deg", -math.pi / 6),
    ("pi/6 deg", math.pi / 6 * math.pi / 180), ("1/3", 1 / 3), ("2^10", 1024), ("2**10", 1024),
    ("-2^2", -4), ("2^-1", 0.5), ("2^3^2", 512), ("3(1+2)", 9), ("(1+2)(3+4)", 21), ("2 pi", 2 * math.pi),
    ("e", math.e), ("exp(1)", math.e), ("ln(e)", 1), ("log(e^2)", 2), ("log10(1000)", 3),
    ("atan2(1, 1)", math.pi / 4), ("abs(-3)", 3), ("sin^2(0.3)+cos^2(0.3)", 1), ("+5", 5), ("--5", 5),
    (" 7 ", 7), ("0.5", 0.5), (".5", 0.5), ("5.", 5), ("1e3", 1000), ("1E-3", 1e-3),
    ("2\u22123", -1), ("2\u00d73", 6), ("\u03c0", math.pi), ("2\u00b73", 6), ("cos(pi)", -1),
]


@pytest.mark.parametrize("text, value", VALUES)
def test_values(text, value):
    assert parse(text).value() == pytest.approx(value, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("text, value", VALUES)
def test_reading_reparses_to_the_same_value(text, value):
    reading = parse(text).reading
    assert parse(reading).value() == pytest.approx(value, rel=1e-12, abs=1e-15)
    assert parse(reading).reading == reading


def test_reading_makes_multiplication_explicit():
    assert parse("2pi").reading == "2*pi"
    assert parse("3(1+2)").reading == "3*(1 + 2)"
    assert parse("sin^2(1)").reading == "sin(1)^2"


def test_variables_are_declared():
    expr = parse("2 q1 + c", variables=["q1", "c"])
    assert expr.names == {"q1", "c"}
    assert float(expr.evaluate({"q1": 1.0, "c": 3.0})) == 5.0


class TestSyntaxErrors:
    @pytest.mark.parametrize("text, column, words", [
        ("2*(3))", 6, "closes nothing"),
        ("(1+2", 5, "to close the '(' at column 1"),
        ("2 3", 3, "operator before the number"),
        ("sin 2", 5, "in parentheses"),
        ("1 +", 4, "ends too early"),
        ("*2", 1, "missing before it"),
        ("atan2(1)", 1, "takes 2 arguments"),
        ("sqrt(1, 2)", 1, "takes 1 argument"),
        ("deg", 1, "must follow a number"),
        ("mm + 2", 1, "must follow a number"),
        ("pi(2)", 3, "not a function"),
        ("-{1, 2}", 1, "cannot be negated"),  # found by hypothesis: it reached the evaluator
    ])
    def test_message_and_column(self, text, column, words):
        with pytest.raises(AnswerError) as info:
            parse(text)
        assert info.value.column == column
        assert words in str(info.value)

    def test_empty(self):
        with pytest.raises(AnswerError, match="empty"):
            parse("   ")


class TestNames:
    @pytest.mark.parametrize("text, words", [
        ("x", "Unknown name 'x'"), ("q1", "this answer is a number"), ("Pi", "lower case"),
        ("inf", "infinity"), ("nan", "not a number"), ("__import__", "not allowed"),
        ("os", "Unknown name"), ("eval", "Unknown name"), ("exec", "Unknown name"),
    ])
    def test_unknown_names(self, text, words):
        with pytest.raises(AnswerError, match=words):
            parse(text)


class TestUndefined:
    @pytest.mark.parametrize("text, words", [
        ("1/0", "divides by zero"), ("sqrt(-1)", "sqrt"), ("log(0)", "log"), ("1e308*10", "overflows"),
        ("9**9**9", "power"), ("exp(1000)", "exp"), ("acos(2)", "acos"), ("1e308+1e308", "too large"),
    ])
    def test_no_finite_value(self, text, words):
        with pytest.raises(AnswerError, match=words):
            parse(text).value()


class TestLimits:
    def test_length(self):
        with pytest.raises(AnswerError, match="characters long"):
            parse("1" + "+1" * 5000)

    def test_nesting(self):
        with pytest.raises(AnswerError, match="nested more than"):
            parse("(" * 100 + "1" + ")" * 100)

    def test_long_chain(self):
        with pytest.raises(AnswerError, match="chains more than"):
            parse("+".join(["1"] * 400))

    def test_literal(self):
        with pytest.raises(AnswerError, match="the limit is 40"):
            parse("1" * 41)

    def test_exponent(self):
        with pytest.raises(AnswerError, match="exponent"):
            parse("2^100000")


HOSTILE = [
    "__import__('os').system('touch CANARY')", "open('CANARY','w')", "exec('1')", "eval('1')",
    "().__class__.__bases__[0].__subclasses__()", "lambda: 0", "[x for x in ()]", "{1: 2}", "'a'", '"a"',
    "1; import os", "a.b", "x=1", "1 if 1 else 2", "f'{1}'", "\\x00", "\x00", "1\x00", "\u202e1",
    "9**9**9**9", "10**10**10", "(" * 100000, ")" * 100000, "1" * 1_000_000, "-" * 3000 + "1",
    "sin(" * 50 + "1" + ")" * 50, "2^2^2^2^2^2^2^2", "1e999", "nan", "inf", "-inf", "NaN", "1/0", "0/0",
    "ｓｑｒｔ(2)", "sqrt\u200b(2)", "𝟐", "٣", "½", "²", "2²", "\t\n", "#", "$", "%", "&", "|", "~1", "!1",
    "`1`", "@", "?", "\\", "1 // 2", "1 % 2", "a[0]", "print(1)", "globals()", "__builtins__",
]


@pytest.mark.parametrize("text", HOSTILE)
def test_hostile_inputs_are_rejected_quickly_and_execute_nothing(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    start = time.perf_counter()
    verdict = grade_answer("number", 1.0, text)
    assert time.perf_counter() - start < 0.5
    assert not verdict.correct
    assert verdict.message
    assert not os.path.exists("CANARY")
