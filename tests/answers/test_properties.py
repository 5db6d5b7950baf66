"""Properties of the parser and of equivalence, with hypothesis and with corpora."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.answers import AnswerError, grade_answer, parse
from grader.answers.evaluate import evaluate
from grader.answers.nodes import to_text
from grader.answers.parser import parse_tree

from corpus import IDENTITIES, NEAR_MISSES, VARIABLES

NAMES = ["q1", "q2", "l1"]


@settings(max_examples=400, deadline=None)
@given(st.text(max_size=60))
def test_parser_raises_nothing_but_its_own_error(text):
    try:
        parse(text, NAMES)
    except AnswerError:
        pass


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="0123456789+-*/^()[]{},; .eqpilsncoatrd12", max_size=40))
def test_parser_on_formula_alphabet(text):
    try:
        parse(text, NAMES).evaluate({"q1": 0.3, "q2": -0.7, "l1": 1.1}, 0.5)
    except (AnswerError, ArithmeticError):
        pass


# random well-formed formulas, built as text
leaf = st.one_of(
    st.sampled_from(["q1", "q2", "l1", "pi", "e", "2", "0.5", "3", "1e-2", "30 deg"]),
    st.integers(0, 99).map(str),
)


def combine(children):
    return st.one_of(
        st.tuples(children, st.sampled_from(["+", "-", "*", "/", "^"]), children).map(
            lambda t: f"({t[0]}){t[1]}({t[2]})" if t[1] == "^" else f"{t[0]} {t[1]} {t[2]}"),
        st.tuples(st.sampled_from(["sin", "cos", "exp", "atan", "sqrt", "abs", "tanh"]), children).map(
            lambda t: f"{t[0]}({t[1]})"),
        children.map(lambda c: f"-({c})"),
        children.map(lambda c: f"({c})"),
        st.tuples(children, st.sampled_from(["q1", "pi", "(q2)"])).map(lambda t: f"{t[0]} {t[1]}" if t[0][-1].isdigit() else f"({t[0]}) {t[1]}"),
    )


formulas = st.recursive(leaf, combine, max_leaves=12)
POINT = {"q1": np.array([0.3, -1.2, 2.5]), "q2": np.array([-0.7, 0.4, 1.9]), "l1": np.array([1.1, 0.6, 1.7])}


@settings(max_examples=400, deadline=None)
@given(formulas)
def test_print_then_parse_keeps_the_meaning(text):
    try:
        tree = parse_tree(text, NAMES)
    except AnswerError:
        return
    printed = to_text(tree)
    again = parse_tree(printed, NAMES)
    assert to_text(again) == printed
    a = np.asarray(evaluate(tree, POINT, strict=False), dtype=float)
    b = np.asarray(evaluate(again, POINT, strict=False), dtype=float)
    both = np.isfinite(a) & np.isfinite(b)
    assert np.array_equal(np.isfinite(a), np.isfinite(b))
    assert np.allclose(a[both], b[both], rtol=1e-12, atol=1e-300)


@settings(max_examples=150, deadline=None)
@given(formulas, formulas)
def test_equivalence_is_reflexive_and_symmetric(a, b):
    opts = {"variables": {"q1": (-2, 2), "q2": (-2, 2), "l1": (0.5, 2)}}
    try:
        parse(a, NAMES), parse(b, NAMES)
    except AnswerError:
        return
    va = grade_answer("expression", a, a, **opts)
    if va.readable and "could not be checked" not in va.message and "undefined" not in va.message:
        assert va.correct
    ab = grade_answer("expression", a, b, **opts)
    ba = grade_answer("expression", b, a, **opts)
    decided = all("could not" not in v.message and "undefined" not in v.message for v in (ab, ba))
    if decided and ab.readable and ba.readable:
        assert ab.correct == ba.correct


@pytest.mark.parametrize("expected, text", IDENTITIES)
def test_true_identities_are_accepted(expected, text):
    v = grade_answer("expression", expected, text, variables=VARIABLES)
    assert v.correct, (text, v.message)
    assert grade_answer("expression", text, expected, variables=VARIABLES).correct  # symmetric


@pytest.mark.parametrize("expected, text", NEAR_MISSES)
def test_near_misses_are_rejected(expected, text):
    v = grade_answer("expression", expected, text, variables=VARIABLES)
    assert not v.correct and v.readable, text
    assert not grade_answer("expression", text, expected, variables=VARIABLES).correct


def test_sympy_expected_answers():
    import sympy as sp

    q1, q2 = sp.symbols("q1 q2", real=True)
    l1, l2 = sp.symbols("l1 l2", positive=True)
    J11 = -l1 * sp.sin(q1) - l2 * sp.sin(q1 + q2)
    assert grade_answer("expression", J11, "-l1 s1 - l2 s12", variables=VARIABLES).correct
    assert not grade_answer("expression", J11, "-l1 s1 - l2 s2", variables=VARIABLES).correct
    det = sp.simplify(l1 * l2 * sp.sin(q2))
    assert grade_answer("expression", det, "l1*l2*sin(q2)", variables=VARIABLES).correct


def test_points_where_either_side_is_undefined_are_replaced():
    # 1/q1 is undefined at q1 = 0 only; tan is undefined at pi/2: sampling still decides
    assert grade_answer("expression", "1/q1", "q1/q1^2", variables={"q1": (-1, 1)}).correct
    assert grade_answer("expression", "sqrt(q1)", "q1^0.5", variables={"q1": (-1, 1)}).correct  # half the domain
    v = grade_answer("expression", "q1", "sqrt(-1 - q1^2)", variables={"q1": (-1, 1)})
    assert not v.correct and "undefined" in v.message


def test_up_to_sign_and_factor():
    v = {"variables": {"q1": (-3, 3)}}
    assert grade_answer("expression", "sin(q1)", "-sin(q1)", up_to_sign=True, **v).correct
    assert not grade_answer("expression", "sin(q1)", "2 sin(q1)", up_to_sign=True, **v).correct
    assert grade_answer("expression", "sin(q1)", "-2.5 sin(q1)", up_to_factor=True, **v).correct
    assert not grade_answer("expression", "sin(q1)", "0 sin(q1)", up_to_factor=True, **v).correct
    assert not grade_answer("expression", "sin(q1)", "sin(q1) + 1", up_to_factor=True, **v).correct
    msg = grade_answer("expression", "sin(q1)", "-sin(q1)", **v).message
    assert "wrong sign" in msg


def test_huge_values_do_not_make_the_tolerance_infinite():
    # regression (found by hypothesis): the RMS of values near 1e170 overflowed to inf
    v = {"variables": {"q1": (-2, 2), "q2": (-2, 2)}}
    assert not grade_answer("expression", "q1", "exp(21^q2)", **v).correct
    assert not grade_answer("expression", "exp(21^q2)", "q1", **v).correct
    assert grade_answer("expression", "exp(21^q2)", "exp(21^q2)", **v).correct


def test_constant_expressions_and_exact_values():
    assert grade_answer("expression", "sqrt(2)/2", "1/sqrt(2)", variables=[]).correct
    assert grade_answer("number", math.sqrt(2) / 2, "sin(pi/4)").correct
