"""Number and integer kinds: tolerances, messages, hints."""

import math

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
        assert (v.correct, v.score, v.reading, v.readable) == (True, 1.0, "30 deg", True)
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
