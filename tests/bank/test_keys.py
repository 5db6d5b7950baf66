"""Answer keys recorded at generation (grader.bank.keys): exact, and graded exactly as
the variants they were made from.

The question built from a key must be indistinguishable by grading from the question
solved from the bank: for every template, the same parameters, parts and feedback,
and the same verdict (message, score, reading) on the key typed back, on predicted
mistakes typed back and on a wrong number, and each mistake recognised alike.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp

from grader.answers import expected_plain, grade_answer
from grader.answers.equivalence import _seed
from grader.bank import template_variant
from grader.bank.keys import (ConstantText, Unrecorded, answer_key, decode, encode, key_is_current,
                              question_from_key)

import helpers


def _round_trip(value, variables=()):
    return decode(json.loads(json.dumps(encode(value, variables))))


def test_values_come_back_exactly_and_typed():
    q1, q2 = sp.symbols("q1 q2")
    cases = [0.1 + 0.2, 1e-300, -0.0, 7, True, None, "b", [1, 2.5], (0.5, "x"), {"family": "scara", "lengths": {"a1": 0.3}},
             np.array([[1.0, 2.0], [3.0, 1 / 3]]), np.array([1, 2]), np.float64(0.25), np.int64(3), float("nan"),
             [np.array([0.5, 1.0]), np.array([2.0, 3.0])], (np.array([1.0]),)]
    for value in cases:
        back = _round_trip(value)
        assert type(back) is type(value), value
        assert repr(back) == repr(value), value
    assert _round_trip(float("inf")) == float("inf")
    assert _round_trip(np.array([1.0, 2.0])).dtype == np.float64
    # formulas as their text; exact constants as text that knows its number
    assert _round_trip(-sp.sin(q1) / 5 + q2 ** 2, ("q1", "q2")) == str(-sp.sin(q1) / 5 + q2 ** 2)
    quarter = _round_trip(sp.Rational(1, 4))
    assert isinstance(quarter, ConstantText) and str(quarter) == "1/4" and float(quarter) == 0.25
    m = _round_trip(sp.Matrix([[sp.sqrt(2) / 2, q1], [0, 1]]), ("q1",))
    assert m == [["sqrt(2)/2", "q1"], ["0", "1"]] and float(m[0][0]) == float(sp.sqrt(2) / 2)


def test_what_a_key_cannot_hold_exactly_is_refused():
    q1 = sp.Symbol("q1")
    for value, words in [(sp.Abs(q1), "does not read it"), (object(), "type object"), ({"$x": 1}, "keys"),
                         (np.array(["a"]), "type ndarray"), (sp.Symbol("q9"), "does not read it")]:
        with pytest.raises(Unrecorded, match=words):
            encode(value, ("q1",))


def _typed(part, value) -> list[str]:
    try:
        return [expected_plain(part.kind, value, part.unit, part.options)]
    except Exception:  # noqa: BLE001 -- a value that cannot be shown is not typed
        return []


def _verdict(part, expected, text):
    v = grade_answer(part.kind, expected, text, **{**(part.options or {}), "unit": part.unit})
    return v.correct, v.score, v.message, v.reading, v.readable


def test_a_question_from_its_key_grades_as_the_question_solved(bank):
    """Every template, and a second seed of those whose answers are not plain numbers:
    the keyed question is the solved one, for grading."""
    checked = alternatives = 0
    for template in bank.templates.values():
        textual = any(p.kind in ("expression", "symbolic_matrix", "set", "vector_set", "subspace", "choice")
                      for p in template.parts)
        for seed in range(2 if textual else 1):
            solved = helpers.question(template.id, seed)  # built once in the run, shared with other tests
            key = json.loads(json.dumps(answer_key(solved)))
            assert key is not None, f"{template.id} seed {seed}: a value the key cannot record"
            keyed = question_from_key(key, template, 1, None)
            assert repr(keyed.params) == repr(solved.params), template.id
            for a, b in zip(solved.parts, keyed.parts):
                where = f"{template.id} seed {seed} part {a.key}"
                assert (a.key, a.label, a.kind, a.points, a.unit, a.options, a.carry, a.answer) == \
                       (b.key, b.label, b.kind, b.points, b.unit, b.options, b.carry, b.answer), where
                assert [f for _, f in a.mistakes] == [f for _, f in b.mistakes], where
                assert _typed(a, a.expected) == _typed(b, b.expected), where
                assert _seed(a.expected, ("q1",)) == _seed(b.expected, ("q1",)) or a.kind != "expression", where
                typed = [t for m, _ in a.mistakes for t in _typed(a, m)]
                for text in _typed(a, a.expected) + typed[:2] + ["12345"]:  # right, predicted mistakes, wrong
                    assert _verdict(a, a.expected, text) == _verdict(b, b.expected, text), (where, text)
                for (wa, _), (wb, _), text in zip(a.mistakes, b.mistakes, typed):  # how a mistake is recognised
                    assert _verdict(a, wa, text) == _verdict(b, wb, text), (where, text, "mistake")
                # alternative answers: the same feedback and credit, each recognised alike
                assert [(f, s) for _, f, s in a.alternatives] == [(f, s) for _, f, s in b.alternatives], where
                for (va, _, _), (vb, _, _) in zip(a.alternatives, b.alternatives):
                    for text in _typed(a, va):
                        assert _verdict(a, va, text) == _verdict(b, vb, text), (where, text, "alternative")
                alternatives += len(a.alternatives)
                checked += 1
    assert checked > 350
    assert alternatives >= 1  # the bank has parts that accept two readings, and their keys hold them


def test_a_key_is_current_only_for_the_template_text_it_was_made_from(bank):
    template = bank.template("absolute-encoder-reduction")
    key = answer_key(template_variant(template, 3))
    assert key_is_current(key, template)
    import dataclasses

    assert not key_is_current(key, dataclasses.replace(template, digest="0" * 16))
    assert not key_is_current(None, template)
