"""A corpus of hostile inputs: each is rejected (or graded) with a clear message, within
its time bound, and nothing is executed (a canary that would create a file if run)."""

import os
import time

import numpy as np
import pytest
import sympy as sp

from grader.answers import AnswerError, grade_answer, parse

CANARY = "CANARY_FILE"

HOSTILE = [
    # code and attribute access
    f"__import__('os').system('touch {CANARY}')", f"open('{CANARY}', 'w')", "exec('x=1')", "eval('1+1')",
    "compile('1','','eval')", "().__class__.__bases__[0].__subclasses__()", "q1.__class__", "__builtins__",
    "globals()", "locals()", "vars()", "getattr(q1, 'real')", "print(1)", "input()", "import os", "os.system",
    "lambda: 0", "lambda x: x", "[x for x in (1, 2)]", "(x for x in ())", "{k: 1 for k in ()}", "{1: 2}",
    "1 if 1 else 2", "x := 1", "q1 = 1", "q1 == 1", "1 < 2", "not 1", "1 and 2", "1 or 2", "1 | 2", "1 & 2",
    "~1", "1 // 2", "1 % 2", "1 @ 2", "1 << 2", "a[0]", "q1[0]", "f'{1}'", "b'1'", "'1'", '"1"', "`1`", "$1",
    "#1", "\\1", "1;2", "...", "None", "True", "self", "sympy.pi", "np.pi", "math.pi", "sp.sin(1)",
    # sizes and depths
    "9**9**9", "10**10**10", "9^9^9^9", "2^2^2^2^2^2^2", "2**100000", "(2**1000)**1000", "1e999", "1e308*1e308",
    "(" * 100000, ")" * 100000, "(" * 60 + "1" + ")" * 60, "[" * 60 + "1" + "]" * 60, "{" * 60 + "}" * 60,
    "sin(" * 60 + "1" + ")" * 60, "-" * 4000 + "1", "1" * 1_000_000, "1+" * 3000 + "1", "q1*" * 1500 + "q1",
    "[" + ",".join(["1"] * 2000) + "]", "x" * 5001, " " * 6000, "1" + " " * 10000,
    # special values
    "nan", "NaN", "inf", "-inf", "infinity", "1/0", "0/0", "0^-1", "log(0)", "sqrt(-1)", "(-8)^(1/3)", "acos(2)",
    "exp(1e5)", "tan(pi/2)*1e300*1e300",
    # encodings and look-alikes
    "\x00", "1\x00", "\x001", "\u202e1+1", "\ufeff1", "1\u200b+1", "ｓｑｒｔ(2)", "sqrt\u200b(2)", "𝟐", "٣", "½",
    "²", "2²", "q₁", "θ1", "\u0430", "е", "\r\n", "\t", "\x1b[31m1", "\ud800" if False else "\uffff",
    # malformed
    "", " ", "()", "[]", "{}", "[,]", "[1,,2]", "[1;;2]", "[1 2; 3]", "[[1, 2], [3]]", "(1, 2)", "sin()", "sin(1, 2)",
    "atan2(1)", "1 +", "+", "* 2", "2 3", "pi(2)", "e(1)", "deg", "30 deg deg", "sin^(2)(1)", "sin^x(1)",
]


def test_the_corpus_has_more_than_100_entries():
    assert len(HOSTILE) >= 100


@pytest.mark.parametrize("kind, expected, options", [
    ("number", 1.0, {}),
    ("expression", sp.Symbol("q1"), {"variables": {"q1": (-1, 1)}}),
    ("matrix", np.eye(2), {}),
    ("vector_set", [[1.0, 2.0]], {}),
    ("subspace", [[1.0, 0.0]], {}),
    ("set", [1.0], {}),
])
def test_hostile_inputs(kind, expected, options, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for text in HOSTILE:
        start = time.perf_counter()
        verdict = grade_answer(kind, expected, text, **options)
        elapsed = time.perf_counter() - start
        assert elapsed < 0.5, (text[:40], elapsed)
        assert verdict.message and isinstance(verdict.message, str), text[:40]
        assert verdict.score <= 1.0
        if verdict.correct:  # only the plain number 1 (or the vector (1, 2), written as a tuple) is an answer
            plain = text.strip(" \t\r\n\ufeff")
            assert (kind in ("number", "set") and plain == "1") or (kind == "vector_set" and plain == "(1, 2)"), \
                (kind, text[:40])
    assert not os.path.exists(CANARY)


@pytest.mark.parametrize("text", HOSTILE)
def test_parse_raises_only_its_own_error(text):
    try:
        parse(text, ["q1"]).evaluate({"q1": 0.5})
    except AnswerError as exc:
        assert exc.message
    except ArithmeticError:  # Undefined: a value with no finite result, reported by the kinds
        pass


def test_messages_point_at_the_column():
    for text, column in [("1 + @", 5), ("[1,,2]", 4), ("sin(1, 2)", 1), ("2 3", 3), ("q1.x", 3)]:
        with pytest.raises(AnswerError) as info:
            parse(text, ["q1"])
        assert info.value.column == column, text
