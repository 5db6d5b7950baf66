"""Number and integer kinds: tolerances, messages, hints."""

import math

import numpy as np

import pytest

from grader.answers import grade_answer, is_close


class TestNumber:
    @pytest.mark.parametrize("text", ["0.001534", "1.534e-3", "2*pi/4096", "2pi/2^12", "0.0015339807878856412"])
    def test_accepts_equal_forms(self, text):
        assert grade_answer("number", 2 * math.pi / 4096, text).correct

    def test_default_tolerance_is_three_significant_figures(self):
        assert grade_answer("number", 1.2345, "1.23").correct
        assert not grade_answer("number", 1.2345, "1.2").correct

    def test_options(self):
        assert grade_answer("number", 100.0, "101", rtol=0.02).correct
        assert not grade_answer("number", 100.0, "101", rtol=0.001).correct
        assert grade_answer("number", 0.0, "1e-7", rtol=0, atol=1e-6).correct
        assert grade_answer("number", math.pi, "-pi", rtol=0, atol=1e-9, period=2 * math.pi).correct

    def test_verdict_fields(self):
        v = grade_answer("number", 0.5236, "30 deg")
        assert (v.correct, v.score, v.reading, v.readable) == (True, 1.0, "30 deg = 0.523599 rad", True)
        assert v.value == pytest.approx(math.pi / 6)

    @pytest.mark.parametrize("text, hint", [
        ("-0.5", "Check the sign"), ("500", "factor of 10^3"), ("0.497", "It is close"),
    ])
    def test_hints_for_near_misses(self, text, hint):
        v = grade_answer("number", 0.5, text)
        assert not v.correct and hint in v.message

    def test_message_does_not_reveal_the_answer(self):
        v = grade_answer("number", 0.123456, "7")
        assert "0.123" not in v.message

    def test_unreadable(self):
        v = grade_answer("number", 1.0, "2*(3")
        assert not v.correct and not v.readable and "column" in v.message

    def test_numbers_from_json_are_accepted(self):
        assert grade_answer("number", 0.25, 0.25).correct
        assert grade_answer("integer", 7, 7).correct

    def test_is_close_symmetric_in_period(self):
        assert is_close(0.0, 2 * math.pi, atol=1e-9, period=2 * math.pi)


class TestInteger:
    @pytest.mark.parametrize("text", ["7", "7.0", "14/2", "2^3-1"])
    def test_accepts(self, text):
        assert grade_answer("integer", 7, text).correct

    def test_rejects_non_integers_with_reason(self):
        v = grade_answer("integer", 7, "6.32")
        assert not v.correct and "not a whole number" in v.message

    def test_wrong_integer(self):
        v = grade_answer("integer", 7, "6")
        assert not v.correct and v.readable


def test_unknown_kind_is_an_author_error():
    with pytest.raises(ValueError, match="Expected an answer kind"):
        grade_answer("numbr", 1, "1")


class TestSigfigs:
    def test_requires_the_figures(self):
        assert grade_answer("number", 0.0015339, "0.00153", sigfigs=3).correct
        v = grade_answer("number", 0.0015339, "0.0015", sigfigs=3, rtol=0.05)
        assert not v.correct and "3 significant figures" in v.message

    def test_degrees_for_radians_hint(self):
        v = grade_answer("number", math.pi / 6, "30")
        assert "degrees where radians" in v.message


class TestVector:
    def test_forms(self):
        for text in ["[1, 2, 3]", "[1 2 3]", "[1; 2; 3]", "[[1], [2], [3]]", "[1,2,3]", "[2/2, 4/2, 3]"]:
            assert grade_answer("vector", [1, 2, 3], text).correct, text

    def test_shape_and_partial_credit(self):
        assert "3 are expected" in grade_answer("vector", [1, 2, 3], "[1, 2]").message
        v = grade_answer("vector", [1, 2, 3], "[1, 2, 4]")
        assert v.score == pytest.approx(2 / 3) and "Entry 3" in v.message
        assert "wrong sign" in grade_answer("vector", [1, 2, 3], "[-1, -2, -3]").message

    def test_up_to_scale(self):
        assert grade_answer("vector", [1, 1, 0], "[-2, -2, 0]", up_to_scale=True).correct
        assert not grade_answer("vector", [1, 1, 0], "[1, 0, 0]", up_to_scale=True).correct
        assert "zero" in grade_answer("vector", [1, 1, 0], "[0, 0, 0]", up_to_scale=True).message

    def test_not_a_vector(self):
        v = grade_answer("vector", [1, 2], "3")
        assert not v.readable and "brackets" in v.message
        assert not grade_answer("vector", [1, 2], "[q1, 2]").readable

    def test_zero_entries_use_atol(self):
        assert grade_answer("vector", [1.0, 0.0], "[1, 1e-12]").correct
        assert not grade_answer("vector", [1.0, 0.0], "[1, 1e-3]").correct


class TestMatrix:
    def test_forms(self):
        for text in ["[[1, 2], [3, 4]]", "[1 2; 3 4]", "[1, 2; 3, 4]"]:
            assert grade_answer("matrix", [[1, 2], [3, 4]], text).correct, text

    def test_messages(self):
        assert "transpose" in grade_answer("matrix", [[1, 2], [3, 4]], "[1 3; 2 4]").message
        assert "3x2 matrix is expected" in grade_answer("matrix", [[1, 2], [3, 4], [5, 6]], "[1 2; 3 4]").message
        v = grade_answer("matrix", [[1, 2], [3, 4]], "[1 2; 3 5]")
        assert v.score == 0.75 and "(2, 2)" in v.message
        assert "different lengths" in grade_answer("matrix", [[1, 2], [3, 4]], "[1 2; 3]").message


class TestRotation:
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])

    def test_three_figures_pass(self):
        c, s = math.cos(0.3), math.sin(0.3)
        assert grade_answer("rotation", [[c, -s, 0], [s, c, 0], [0, 0, 1]], "[0.955 -0.296 0; 0.296 0.955 0; 0 0 1]").correct

    def test_messages(self):
        assert "not orthonormal" in grade_answer("rotation", self.R, "[1 1 0; 0 1 0; 0 0 1]").message
        assert "reflection" in grade_answer("rotation", self.R, "[0 1 0; 1 0 0; 0 0 1]").message
        assert "transpose" in grade_answer("rotation", self.R, "[0 1 0; -1 0 0; 0 0 1]").message
        assert "3x3" in grade_answer("rotation", self.R, "[1 0; 0 1]").message


class TestSets:
    def test_order_duplicates_period(self):
        assert grade_answer("set", [1.0, 2.0], "{2, 1, 2}").correct
        assert grade_answer("set", [1.0, 2.0], "2, 1").correct
        assert grade_answer("set", [0.0, math.pi], "{2pi, -pi}", period=2 * math.pi).correct
        assert not grade_answer("set", [0.0, math.pi], "{2pi, -pi}").correct

    def test_partial_credit(self):
        v = grade_answer("set", [1.0, 2.0], "{1, 3}")
        assert not v.correct and v.score == 0 and "1 of yours is not right" in v.message
        assert grade_answer("set", [1.0, 2.0, 3.0], "{1, 2}").score == pytest.approx(2 / 3)

    def test_vector_set(self):
        sols = [[0.5, 1.0], [1.2, -1.0]]
        assert grade_answer("vector_set", sols, "{[1.2, -1], [0.5, 1]}").correct
        assert grade_answer("vector_set", sols, "[0.5 1; 1.2 -1]").correct
        v = grade_answer("vector_set", sols, "{[0.5, 1]}")
        assert v.score == 0.5 and "1 of the 2 expected solutions is missing" in v.message
        assert grade_answer("vector_set", [[0.0, 3.0]], "{[2pi, 3]}", period=2 * math.pi).correct
        assert "2 entries" in grade_answer("vector_set", sols, "{[1, 2, 3]}").message


class TestSubspace:
    def test_any_basis(self):
        basis = [[1, 0, 0], [0, 1, 0]]
        assert grade_answer("subspace", basis, "{[1, 1, 0], [1, -1, 0]}").correct
        assert grade_answer("subspace", basis, "[[2, 0, 0], [0, 3, 0]]").correct

    def test_failures(self):
        basis = [[1, 0, 0], [0, 1, 0]]
        assert "dimension 1" in grade_answer("subspace", basis, "[1, 0, 0]").message
        assert "not the expected one" in grade_answer("subspace", basis, "{[1, 0, 0], [0, 0, 1]}").message
        v = grade_answer("subspace", basis, "{[1, 0, 0], [0, 1, 0], [1, 1, 0]}")
        assert v.score == 0.5 and "not independent" in v.message

    def test_zero_subspace(self):
        for text in ["{}", "[]", "0"]:
            assert grade_answer("subspace", [], text).correct
        assert not grade_answer("subspace", [], "[1, 0]").correct


class TestChoiceBoolean:
    def test_boolean(self):
        for t in ["yes", "Yes", "TRUE", "y", "1"]:
            assert grade_answer("boolean", True, t).correct
        assert not grade_answer("boolean", True, "no").correct
        assert not grade_answer("boolean", True, "maybe").readable

    def test_choice(self):
        opts = ["the motor side", "the link side"]
        for t in ["b", "B", "(b)", "b)", "the link side", "The Link  Side"]:
            assert grade_answer("choice", "b", t, choices=opts).correct, t
        assert not grade_answer("choice", "b", "a", choices=opts).correct
        assert not grade_answer("choice", "b", "c", choices=opts).readable


class TestSymbolicMatrix:
    def test_rows_of_constants_beside_rows_of_formulas(self):
        # regression: a constant row could not be stacked with rows evaluated at sample points
        import sympy as sp

        q = sp.Symbol("q2")
        T = sp.Matrix([[sp.cos(q), sp.sin(q), 0, sp.cos(q) / 4], [0, 0, -1, 0], [0, 0, 0, 1]])
        v = grade_answer("symbolic_matrix", T, "[c2 s2 0 c2/4; 0 0 -1 0; 0 0 0 1]", variables=["q2"])
        assert v.correct, v.message
        v = grade_answer("symbolic_matrix", T, "[c2 s2 0 c2/4; 0 0 1 0; 0 0 0 1]", variables=["q2"])
        assert not v.correct and "(2, 3)" in v.message and v.score == pytest.approx(11 / 12)

    def test_shape(self):
        import sympy as sp

        q = sp.Symbol("q1")
        v = grade_answer("symbolic_matrix", sp.Matrix([[q, 1], [0, q]]), "[q1 1 0; 0 q1 0]", variables=["q1"])
        assert not v.correct and "2x3" in v.message


class TestReviewFindings:
    """Defects found by review, kept as regressions."""

    def test_symbolic_matrix_undefined_everywhere_is_a_verdict_not_a_crash(self):
        import sympy as sp

        q1 = sp.Symbol("q1")
        v = grade_answer("symbolic_matrix", sp.Matrix([[q1, 0], [0, 1]]), "[log(-1-q1^2) 0; 0 1]", variables=["q1"])
        assert not v.correct and "undefined" in v.message

    def test_subspace_does_not_depend_on_vector_sizes(self):
        assert not grade_answer("subspace", [[1, 0, 0]], "[0, 10000, 0]").correct
        assert not grade_answer("subspace", [[1, 0, 0]], "[0, 0.001, 0]").correct
        assert grade_answer("subspace", [[1, 0, 0]], "[0.001, 0, 0]").correct
        assert grade_answer("subspace", [[1, 0, 0], [0, 1, 0]], "{[1000, 0, 0], [0, 0.5, 0]}").correct

    def test_matlab_rows_written_as_brackets(self):
        for text in ["[[1 2]; [3 4]]", "[[1, 2]; [3, 4]]"]:
            assert grade_answer("matrix", [[1, 2], [3, 4]], text).correct, text

    def test_large_constant_factor(self):
        import sympy as sp

        q1 = sp.Symbol("q1")
        assert grade_answer("expression", sp.sin(q1), "2000*sin(q1)", variables=["q1"], up_to_factor=True).correct

    def test_undefined_where_the_expected_answer_is_defined(self):
        import sympy as sp

        q1 = sp.Symbol("q1")
        assert not grade_answer("expression", sp.log(q1**2) / 2, "log(q1)", variables=["q1"]).correct
        assert not grade_answer("expression", sp.Abs(q1), "sqrt(q1)^2", variables=["q1"]).correct

    def test_exact_fallback_matches_symbols_by_name(self):
        import sympy as sp

        q1 = sp.Symbol("q1")  # no assumptions, unlike the symbols of a student's answer
        assert grade_answer("expression", sp.sqrt(q1 - sp.Rational(299, 100)), "sqrt(q1-2.99)", variables=["q1"]).correct

    def test_sets_are_bounded(self):
        v = grade_answer("set", [1.0], "{" + ", ".join(str(i) for i in range(500)) + "}")
        assert not v.readable and "limit is 100" in v.message

    def test_set_matching_is_one_to_one_and_keeps_close_values_apart(self):
        assert grade_answer("set", [1.0, 1.009], "{1.004, 1.0}", rtol=0.01).correct
        assert not grade_answer("set", [1.0, 1.004], "{1}", rtol=0.01).correct
        assert grade_answer("set", [1.0, 1.0], "{1}").correct  # a true repeat counts once

    def test_line_breaks_end_rows_in_matlab_brackets(self):
        for text in ["[1 2\n3 4]", "[1 2;\n 3 4]", "[[1, 2],\n [3, 4]]", "[1 2\n 3 4\n]"]:
            assert grade_answer("matrix", [[1, 2], [3, 4]], text).correct, repr(text)

    def test_pasted_spaces_and_unknown_shorthands(self):
        assert grade_answer("number", 0.5, "\ufeff1/2\u00a0").correct
        import sympy as sp

        v = grade_answer("expression", sp.cos(2 * sp.Symbol("q1")), "c11", variables=["q1"])
        assert not v.readable and "c11" in v.message

    def test_spaces_in_matlab_rows_are_explained(self):
        v = grade_answer("matrix", [[1, 2], [3, 4]], "[1 2 3; 4 5]")
        assert "a space separates entries" in v.message
