"""Each answer kind is one record (grader.answers.KINDS): its options, help and
display are the kind's own, and everything that needs them reads them from there."""

import inspect
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from grader.answers import KINDS, Kind, Option, expected_markdown, expected_plain, get_kind, grade_answer
from grader.answers.syntax import syntax_help

ROOT = Path(__file__).resolve().parents[2]
q1, l1 = sp.symbols("q1 l1")
ELBOW = {"choices": ("elbow up", "elbow down")}

# (kind, expected value, unit, options, plain text, Markdown): pinned, byte for byte,
# to what keys, terminals and feedback files printed before the kinds became records.
DISPLAY = [
    ("number", 0.0015339807878856412, "rad", None, "0.001534 rad", r"$1.534 \times 10^{-3}\ \mathrm{rad}$"),
    ("number", 12.5, "deg", None, "12.5 deg", r"$12.5{}^\circ$"),
    ("integer", 12, "bits", None, "12 bits", r"$12\ \mathrm{bits}$"),
    ("vector", np.array([0.5, -1.25e-5, 3.0]), "m", None, "[0.5, -1.25e-05, 3] m",
     r"$\begin{bmatrix} 0.5 \\ -1.25 \times 10^{-5} \\ 3 \end{bmatrix}\ \mathrm{m}$"),
    ("matrix", np.array([[1.0, 0.5], [0.0, 2.0]]), "N m", None, "[1 0.5; 0 2] N m",
     r"$\begin{bmatrix} 1 & 0.5 \\ 0 & 2 \end{bmatrix}\ \mathrm{N\,m}$"),
    ("rotation", np.eye(3), "", None, "[1 0 0; 0 1 0; 0 0 1]",
     r"$\begin{bmatrix} 1 & 0 & 0 \\ 0 & 1 & 0 \\ 0 & 0 & 1 \end{bmatrix}$"),
    ("expression", -l1 * sp.sin(q1), "", {"variables": {"q1": (-3, 3), "l1": (0.1, 2)}}, "-l1*sin(q1)",
     r"$- l_{1} \sin{\left(q_{1} \right)}$"),
    ("symbolic_matrix", sp.Matrix([[-l1 * sp.sin(q1), 0], [l1 * sp.cos(q1), 1]]), "",
     {"variables": {"q1": (-3, 3), "l1": (0.1, 2)}}, "[[-l1*sin(q1), 0], [l1*cos(q1), 1]]",
     r"$\begin{bmatrix} - l_{1} \sin{\left(q_{1} \right)} & 0 \\ l_{1} \cos{\left(q_{1} \right)} & 1 \end{bmatrix}$"),
    ("set", [0.0, 3.0], "rad", None, "{0, 3} rad", r"$\left\{0, 3\right\}\ \mathrm{rad}$"),
    ("vector_set", [[0.5, 1.2], [1.7, -1.2]], "rad", None, "{[0.5, 1.2], [1.7, -1.2]} rad",
     r"$\left\{\begin{bmatrix} 0.5 \\ 1.2 \end{bmatrix},\ \begin{bmatrix} 1.7 \\ -1.2 \end{bmatrix}\right\}"
     r"\ \mathrm{rad}$"),
    ("subspace", [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]], "", None, "{[1, 0, 0], [0, 1, 1]}",
     r"$\mathrm{span}\left\{\begin{bmatrix} 1 \\ 0 \\ 0 \end{bmatrix}, \begin{bmatrix} 0 \\ 1 \\ 1 \end{bmatrix}"
     r"\right\}$"),
    ("subspace", [], "", None, "{}", r"$\{0\}$"),
    ("choice", "b", "", ELBOW, "b) elbow down", "b) elbow down"),
    ("choice", 0, "", ELBOW, "a) elbow up", "a) elbow up"),
    ("boolean", False, "", None, "no", "no"),
]


def test_every_kind_is_displayed_as_before_and_its_plain_text_grades_right():
    assert {row[0] for row in DISPLAY} == set(KINDS)
    for kind, value, unit, options, plain, markdown in DISPLAY:
        assert expected_plain(kind, value, unit, options) == plain, kind
        assert expected_markdown(kind, value, unit, options) == markdown, kind
        verdict = grade_answer(kind, value, plain, unit=unit, **(options or {}))
        assert verdict.correct, (kind, plain, verdict.message)


def test_the_registry_is_by_name_and_an_unknown_kind_is_named():
    assert all(isinstance(k, Kind) and KINDS[name] is k and k.name == name for name, k in KINDS.items())
    with pytest.raises(ValueError, match="Expected an answer kind among .*'number'.*, got 'numbr'"):
        get_kind("numbr")
    with pytest.raises(ValueError, match="answer kind"):
        expected_plain("numbr", 1.0)
    assert KINDS["integer"](4096, "2^12").correct  # a record grades when called


def test_options_are_keywords_of_the_grade_function_with_its_defaults():
    for kind in KINDS.values():
        keywords = inspect.signature(kind.grade).parameters
        assert {"unit", "decimal_comma"} <= set(keywords), kind.name
        for option in kind.options:
            assert keywords[option.name].kind is inspect.Parameter.KEYWORD_ONLY, (kind.name, option.name)
            if not option.required:  # a template may leave it out: the grade function has a default
                assert kind.default(option.name) is not inspect.Parameter.empty, (kind.name, option.name)
    assert KINDS["number"].default("rtol") == 0.005 and KINDS["expression"].default("rtol") == 1e-6
    assert KINDS["choice"].required_options == {"choices"}
    assert KINDS["choice"].default("choices") is inspect.Parameter.empty
    with pytest.raises(ValueError, match="among \\['rtol'\\]"):
        KINDS["subspace"].option("atol")


def test_a_record_refuses_an_option_its_grade_function_does_not_take():
    def grade(expected, text, *, unit="", decimal_comma=False):
        raise AssertionError("not called")

    with pytest.raises(TypeError, match="'odd' has options \\['rtol'\\]"):
        Kind("odd", grade, str, str, "x", (), options=(Option("rtol", float, "a number"),))


def test_option_checks_say_what_was_expected():
    number = KINDS["number"]
    assert number.option("rtol").read("1/100") == 0.01 and number.option("period").read("2*pi") == 2 * np.pi
    for name, value, words in [("rtol", -1, "tolerance >= 0"), ("period", 0, "positive period"),
                               ("sigfigs", 11, "1 to 10"), ("rtol", "2*(", "constant like 2*pi")]:
        with pytest.raises(ValueError, match=re.escape(words)):
            number.option(name).read(value)
    with pytest.raises(ValueError, match="low < high"):
        KINDS["expression"].option("variables").read({"q1": [1, 0]})
    with pytest.raises(ValueError, match="at least two choices"):
        KINDS["choice"].option("choices").read(["only"])


def test_help_comes_from_the_record():
    for kind in KINDS.values():
        text = syntax_help(kind.name, unit="m")
        assert text.startswith(f"Write {kind.help}, for example: " + "   ".join(kind.examples))
        assert ("A plain number is in m" in text) == kind.units, kind.name
        assert ("Formulas:" in text) == kind.formulas, kind.name


def test_docs_table_of_kinds_lists_exactly_each_kinds_options():
    """docs/answers.md, for template authors: one row per kind, naming its options."""
    text = (ROOT / "docs" / "answers.md").read_text().split("## Answer kinds (for template authors)", 1)[1]
    rows = {m.group(1): m.group(2) for m in re.finditer(r"^\| `(\w+)` \|.*\|.*\|(.*)\|$", text, re.M)}
    assert set(rows) == set(KINDS)
    for name, cell in rows.items():
        assert set(re.findall(r"`(\w+)`", cell)) == set(KINDS[name].option_names), name
