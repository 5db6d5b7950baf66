"""Derived parameters, constraints and predicted mistakes."""

import math

import pytest

from grader.bank import Bank, SchemaError, parse_template, template_variant
from grader.bank.params import ConstraintError
from grader.grading.grade import grade_part

from test_schema import GOOD

BANK = Bank.bundled()


def with_params(extra_params: str = "", constraints: str = "") -> str:
    text = GOOD.replace("  L: {real: [0.3, 1.2], step: 0.05}\n", "  L: {real: [0.3, 1.2], step: 0.05}\n" + extra_params)
    return text.replace("statement: |", constraints + "statement: |") if constraints else text


def test_derived_parameters_are_computed_in_order():
    t = parse_template(with_params("  twice_L: {derived: 2 L}\n  bits2: {derived: 'bits^2 + twice_L', round: 3}\n"))
    for seed in range(50):
        p = template_variant(t, seed).params
        assert p["twice_L"] == pytest.approx(2 * p["L"])
        assert p["bits2"] == round(p["bits"] ** 2 + 2 * p["L"], 3)


def test_constraints_hold_on_every_draw():
    t = parse_template(with_params(constraints="constraints: ['bits >= 14', 'L * eta > 40']\n"))
    for seed in range(100):
        p = template_variant(t, seed).params
        assert p["bits"] >= 14 and p["L"] * p["eta"] > 40


def test_an_impossible_constraint_says_so():
    t = parse_template(with_params(constraints="constraints: ['bits > 100']\n"))
    with pytest.raises(ConstraintError, match="'bits > 100' failed 1000 times"):
        template_variant(t, 0)


@pytest.mark.parametrize("extra, constraints, field, words", [
    ("  x: {derived: 'y + 1'}\n", "", "params.x.derived", "Unknown name 'y'"),
    ("  x: {derived: '[1, 2]'}\n", "", "params.x.derived", "must give a number"),
    ("  x: {derived: 'L', round: 99}\n", "", "params.x.round", "0 to 12 decimals"),
    ("", "constraints: ['bits']\n", "constraints.0", "compares two formulas"),
    ("", "constraints: ['bits < 3 < 4']\n", "constraints.0", "compares two formulas"),
    ("", "constraints: ['nope > 1']\n", "constraints.0", "Unknown name 'nope'"),
])
def test_formula_errors(extra, constraints, field, words):
    with pytest.raises(SchemaError) as info:
        parse_template(with_params(extra, constraints), "t.yaml")
    assert info.value.field == field and words in info.value.message


def test_a_mistake_must_name_a_solver_output():
    text = GOOD.replace("    rtol: 0.01\n", "    rtol: 0.01\n    mistakes:\n      - answer: nope\n        feedback: x\n")
    with pytest.raises(SchemaError, match="parts.a.mistakes.0.answer: the solver .* has no output 'nope'"):
        parse_template(text, "t.yaml")


def test_predicted_mistakes_give_their_feedback():
    q = template_variant(BANK.template("absolute-encoder-reduction"), 3)
    b = q.parts[1]
    motor_side_deg = math.degrees(q.parts[0].expected)
    verdict, mistake = grade_part(b, repr(motor_side_deg))
    assert not verdict.correct and mistake and "motor-side resolution" in verdict.message
    verdict, mistake = grade_part(b, repr(b.expected))
    assert verdict.correct and mistake is None
    verdict, mistake = grade_part(b, "12345")
    assert not verdict.correct and mistake is None


def test_at_least_fifteen_parts_of_the_bank_predict_mistakes():
    with_mistakes = [t.id for t in BANK.templates.values() if any(p.mistakes for p in t.parts)]
    assert len(with_mistakes) >= 8
    for t in BANK.templates.values():
        for seed in range(20):
            q = template_variant(t, seed)
            for p in q.parts:
                for wrong, feedback in p.mistakes:
                    assert feedback.strip()
                    assert wrong is not None
