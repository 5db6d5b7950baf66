"""How students type answers: each habit read as a careful human reads it, and each
form with two plausible readings refused with a reason (one class per habit)."""

import math

import pytest

from grader.answers import AnswerError, grade_answer, parse
from grader.answers.nodes import to_text


def value(text, **kw):
    return parse(text, **kw).value()


class TestTypography:
    @pytest.mark.parametrize("text, expected", [
        ("7.67e\u221204", 7.67e-4), ("\u22120.5", -0.5), ("\u20132", -2.0), ("\u20143", -3.0),
        ("1.2\u00d710\u207b\u2075", 1.2e-5), ("1.2 \u00d7 10\u207b\u2075", 1.2e-5), ("1.2\u00b710^-5", 1.2e-5),
        ("1.2 x 10^-5", 1.2e-5), ("1.2x10^-5", 1.2e-5), ("1.2 X 10^-5", 1.2e-5), ("1.2 x 10\u207b\u2075", 1.2e-5),
        ("1.2 \u00d7 10\u22125", 1.2e-5), ("1.2\u00d710-5", 1.2e-5),  # as a PDF pastes 10^-5
        ("\uff11\uff0e\uff15", 1.5), ("0.5\u00a0", 0.5), ("\u20090.5", 0.5), ("1.5E-3", 1.5e-3),
        ("\u03c0/2", math.pi / 2), ("2\u03c0", 2 * math.pi), ("\u221a2", math.sqrt(2)), ("\u221a(2)/2", math.sqrt(2) / 2),
        ("2\u00b3", 8.0), ("10\u207b\u00b3", 1e-3), ("2e-3", 2e-3), ("2*e", 2 * math.e), ("e^2", math.e**2),
    ])
    def test_read_as_meant(self, text, expected):
        assert value(text) == pytest.approx(expected, rel=1e-12)

    @pytest.mark.parametrize("text, words", [
        ("1.5 e-3", "power of ten or Euler"), ("1.5e -3", "power of ten or Euler"), ("1.5 E3", "power of ten"),
        ("2 e - 3", "power of ten or Euler"), ("1.2*10-3", "power of ten or a subtraction"),
        ("1.2 * 10-3", "power of ten or a subtraction"),
    ])
    def test_two_readings_refused(self, text, words):
        with pytest.raises(AnswerError, match=words):
            parse(text)

    def test_x_is_a_variable_then_refused(self):
        with pytest.raises(AnswerError, match="variable"):
            parse("1.2 x 10^-5", ["x"])
        assert to_text(parse("2 x", ["x"]).node) == "2*x"


class TestGroupingAndTranspose:
    @pytest.mark.parametrize("text, expected", [
        ("18\u202f737", 18737), ("6\u2009759", 6759), ("1\u00a0234\u00a0567", 1234567), ("2\u202f029.25", 2029.25),
    ])
    def test_thin_spaces_group_digits(self, text, expected):
        assert value(text) == expected

    def test_not_inside_brackets(self):  # there a space separates entries, whatever space was pasted
        assert grade_answer("vector", [1, 234], "[1\u2009234]").correct
        assert grade_answer("vector", [1, 234], "[1\u00a0234]").correct
        assert value("2\u202f029 + 1") == 2030

    def test_an_ordinary_space_does_not(self):
        with pytest.raises(AnswerError, match="without the space"):
            parse("2 029")

    def test_transposes(self):
        assert grade_answer("vector", [1, 2, 3], "[1, 2, 3]^T").correct
        assert grade_answer("vector", [1, 2, 3], "[1 2 3]'").correct
        assert grade_answer("matrix", [[1, 3], [2, 4]], "[1 2; 3 4]'").correct
        assert grade_answer("matrix", [[1], [2]], "[1, 2]^T").correct
        assert not grade_answer("number", 2.0, "2'").readable

    def test_sec_is_a_unit_unless_called(self):
        assert grade_answer("number", 240.0, "240 rad/sec\u00b2", unit="rad/s^2").correct
        assert grade_answer("number", 1 / math.cos(1) ** 2, "sec^2(1)").correct
        assert grade_answer("number", 5400.0, "5400 RPM", unit="rpm").correct


class TestDecimalCommas:
    @pytest.mark.parametrize("text, expected", [
        ("0,0015", 0.0015), ("1,5e-3", 1.5e-3), ("-2,5", -2.5), ("(0,5)", 0.5), ("0,500", 0.5), ("12,34", 12.34),
        ("1,5 mm", 1.5e-3), ("2*0,5", 1.0), ("1,5\u00d710\u207b\u00b3", 1.5e-3),
    ])
    def test_single_numbers(self, text, expected):
        assert value(text) == pytest.approx(expected)

    @pytest.mark.parametrize("text, words", [
        ("1,500", "thousands separator"), ("12,345", "thousands separator"), ("1.500,25", "both a point and a comma"),
        ("1, 5", "one value"),
    ])
    def test_ambiguous_numbers_refused(self, text, words):
        with pytest.raises(AnswerError, match=words):
            parse(text)

    def test_inside_brackets_commas_separate(self):
        assert grade_answer("vector", [1, 5], "[1,5]").correct
        assert grade_answer("vector", [1, 5], "(1,5)").correct
        assert grade_answer("number", math.atan2(1, 5), "atan2(1,5)").correct
        v = grade_answer("vector", [1.5, 2.5], "[1,5, 2,5]")
        assert not v.readable and "decimal" in v.message

    def test_a_class_that_writes_decimal_commas(self):
        for text in ("[1,5; 2,5]", "[1,5 2,5]", "[1,5, 2,5]"):
            assert grade_answer("vector", [1.5, 2.5], text, decimal_comma=True).correct, text
        assert grade_answer("number", 1.5, "1,500", decimal_comma=True).correct
        assert grade_answer("number", math.atan2(0.5, 1), "atan2(0,5, 1)", decimal_comma=True).correct

    def test_a_lone_pair_in_a_set_part_is_refused(self):
        v = grade_answer("set", [0.0, 5.0], "0,5")
        assert not v.readable and "{0, 5}" in v.message
        assert grade_answer("set", [0.0, 5.0], "{0,5}").correct
        assert grade_answer("set", [0.5], "0,5", decimal_comma=True).correct


class TestVectors:
    @pytest.mark.parametrize("text", ["(1.5, -2)", "1.5, -2", "[1.5, -2]", "[1.5 -2]", "[1.5; -2]", "(1,5, -2)"[0:0] + "(1.5, \u22122)"])
    def test_vector_forms(self, text):
        assert grade_answer("vector", [1.5, -2.0], text).correct, text

    def test_matlab_sign_inside_commas_is_refused(self):
        v = grade_answer("vector", [1, -2, 3], "[1 -2, 3]")
        assert not v.readable and "new entry or subtract" in v.message
        assert grade_answer("vector", [-1, 3], "[1 - 2, 3]").correct
        assert grade_answer("vector", [1, -2, 3], "[1 -2 3]").correct

    def test_a_tuple_is_not_a_number(self):
        v = grade_answer("number", 1.0, "(1, 2)")
        assert not v.readable and "vector" in v.message


class TestUnits:
    @pytest.mark.parametrize("expected, text, unit", [
        (30.0, "30 deg", "deg"), (30.0, "30\u00b0", "deg"), (30.0, "0.5236 rad", "deg"), (30.0, "pi/6 rad", "deg"),
        (math.pi / 6, "30 deg", "rad"), (math.pi / 6, "0.5236", "rad"), (0.046, "46 mm", "m"), (46.0, "0.046 m", "mm"),
        (0.28, "280 ms", "s"), (282.74, "2700 rpm", "rad/s"), (2700.0, "282.74 rad/s", "rpm"), (0.2, "0.2 N m", "N m"),
        (0.2, "0.2 N\u00b7m", "N m"), (0.2, "0.2 Nm", "N m"), (0.2, "0.2 N-m", "N m"), (0.2, "0.2 N.m", "N m"),
        (0.01, "0.01 kg.m^2", "kg m^2"), (0.2, "200 mNm", "N m"), (240.0, "240 rad/s^2", "rad/s^2"),
        (240.0, "240 rad/s\u00b2", "rad/s^2"), (5.0, "5 1/s", "1/s"), (5.0, "5 s^-1", "1/s"), (5.0, "5 s\u207b\u00b9", "1/s"),
        (5.0, "5 Hz", "1/s"), (0.01, "0.01 kg m^2", "kg m^2"), (0.01, "0.01 kg\u00b7m\u00b2", "kg m^2"),
        (90.0, "1.5708 rad/s", "deg/s"), (2 * math.pi, "1 rev/s", "rad/s"), (0.5, "0,5 m", "m"),
        (0.5, "50 %", ""), (math.pi / 6, "30 deg", ""), (1.2e-5, "1.2\u00d710\u207b\u2075 m", "m"),
        (2.5, "2.5 V", "V"), (0.3, "300 mA", "A"), (12.0, "12 N", "N"),
    ])
    def test_converted(self, expected, text, unit):
        v = grade_answer("number", expected, text, unit=unit)
        assert v.correct, (text, unit, v.message)

    @pytest.mark.parametrize("text, unit, words", [
        ("46 mm", "s", "a length (in mm), but this part asks for a time in s"),
        ("5 Hz", "rad/s", "asks for an angular velocity"), ("0.5 rad", "bits", "asks for a number of bits"),
        ("0.2 N", "N m", "a force"), ("3 m", "", "plain number"), ("0.3 + 0.2 m", "m", "some terms and not to others"),
        ("[0.1 m, 0.2]", "m", "some entries and not to others"), ("sin(2 m)", "", "takes a plain number or an angle"),
        ("m^0.5", "m", "whole power"),
    ])
    def test_wrong_kind_of_unit_is_refused_with_the_reason(self, text, unit, words):
        kind = "vector" if text.startswith("[") else "number"
        v = grade_answer(kind, [0.1, 0.2] if kind == "vector" else 1.0, text, unit=unit)
        assert not v.readable and not v.correct and words in v.message, v.message

    def test_bare_numbers_are_in_the_parts_unit(self):
        assert grade_answer("number", 30.0, "30", unit="deg").correct
        v = grade_answer("number", 30.0, "0.5236", unit="deg")  # bare radians in a degree part
        assert not v.correct and "radians where degrees" in v.message
        v = grade_answer("number", math.pi / 6, "30", unit="rad")
        assert not v.correct and "degrees where radians" in v.message

    def test_vectors_sets_and_integers(self):
        assert grade_answer("vector", [0.1, 0.2], "[100, 200] mm", unit="m").correct
        assert grade_answer("vector", [0.1, 0.2], "[100 mm, 200 mm]", unit="m").correct
        assert grade_answer("vector", [0.1, 0.2], "[100 mm 200 mm]", unit="m").correct
        assert grade_answer("set", [0.0, 180.0], "{0, pi} rad", unit="deg").correct
        assert grade_answer("integer", 17, "17 bits", unit="bits").correct
        assert grade_answer("integer", 1024, "1024 ppr", unit="pulses/turn").correct
        assert not grade_answer("integer", 17, "17 pulses", unit="bits").readable

    def test_the_reading_shows_the_conversion(self):
        assert grade_answer("number", 0.046, "46 mm", unit="m").reading == "46 mm = 0.046 m"
        assert grade_answer("number", 30.0, "30 deg", unit="deg").reading == "30 deg"
        assert grade_answer("number", 1.0, "1", unit="m").reading == "1"

    def test_a_variable_named_like_a_unit_is_the_variable(self):
        assert grade_answer("expression", None or __import__("sympy").Symbol("m") * 2, "2 m",
                            variables=["m"]).correct


class TestExactIntegers:
    def test_above_2_53(self):
        assert grade_answer("integer", 2**60 + 1, "1152921504606846977").correct
        assert not grade_answer("integer", 2**60 + 1, "1152921504606846976").correct
        assert grade_answer("integer", 2**60 + 1, "2^60 + 1").correct
        assert not grade_answer("integer", 2**60 + 1, "2^60/1 + 1").readable


class TestLatexPaste:
    @pytest.mark.parametrize("text, expected", [
        (r"$1.534 \times 10^{-3}\ \mathrm{rad}$", 1.534e-3), (r"\frac{\sqrt{2}}{2}", math.sqrt(2) / 2),
        (r"30^\circ", math.pi / 6), (r"$$2\pi$$", 2 * math.pi), (r"0.2\,\mathrm{N\,m}", 0.2),
    ])
    def test_numbers(self, text, expected):
        assert value(text) == pytest.approx(expected)

    def test_matrices_and_formulas(self):
        import sympy as sp

        q1 = sp.Symbol("q1")
        assert grade_answer("matrix", [[1, 0], [0, 2]], r"\begin{bmatrix} 1 & 0 \\ 0 & 2 \end{bmatrix}").correct
        assert grade_answer("expression", -sp.sin(q1), r"- \sin{\left(q_{1} \right)}", variables=["q1"]).correct

    @pytest.mark.parametrize("text, words", [(r"\int x", r"\\int"), ("$1", "'$'"), (r"1 \pm 2", r"\\pm")])
    def test_refused(self, text, words):
        v = grade_answer("number", 1.0, text)
        assert not v.readable and (words.strip("\\") in v.message), v.message


# -- a property: any number, typed in any habit, in any unit of the part's dimension ----
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

SUPERSCRIPT = str.maketrans("0123456789-", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b")
# per part unit: other units of the same dimension and their size in the part's unit (written out by hand)
SAME_KIND = {
    "m": [("m", 1.0), ("mm", 1e-3), ("cm", 1e-2)], "s": [("s", 1.0), ("ms", 1e-3), ("min", 60.0)],
    "deg": [("deg", 1.0), ("\u00b0", 1.0), ("rad", 180 / math.pi)], "rad": [("rad", 1.0), ("deg", math.pi / 180)],
    "rad/s": [("rad/s", 1.0), ("deg/s", math.pi / 180), ("rpm", 2 * math.pi / 60)],
    "N m": [("N m", 1.0), ("N\u00b7m", 1.0), ("Nm", 1.0), ("mNm", 1e-3)],
}


def mantissa_exponent(x: float) -> tuple[str, int]:
    m, _, e = f"{x:.6e}".partition("e")
    return m, int(e)


HABITS = {
    "plain": lambda x: repr(x),
    "e": lambda x: f"{x:.6e}",
    "E": lambda x: f"{x:.6E}",
    "decimal comma": lambda x: f"{x:.6e}".replace(".", ","),
    "unicode minus": lambda x: f"{x:.6e}".replace("-", "\u2212"),
    "times ten superscript": lambda x: "{}\u00d710{}".format(*(lambda m, e: (m, str(e).translate(SUPERSCRIPT)))(
        *mantissa_exponent(x))),
    "x 10^": lambda x: "{} x 10^{}".format(*mantissa_exponent(x)),
    "pasted from a PDF": lambda x: "{} \u00d7 10{}".format(*(lambda m, e: (m, f"{e:+d}".replace("-", "\u2212")))(
        *mantissa_exponent(x))) if mantissa_exponent(x)[1] < 0 else repr(x),
}


@settings(max_examples=600, deadline=None)
@given(st.floats(1e-6, 1e6), st.booleans(), st.sampled_from(sorted(HABITS)), st.sampled_from(sorted(SAME_KIND)),
       st.data())
def test_any_number_in_any_habit_and_unit(x, negative, habit, part_unit, data):
    other, size = data.draw(st.sampled_from(SAME_KIND[part_unit]))
    expected = -x if negative else x
    written = HABITS[habit](expected / size)
    text = f"{written} {other}"
    v = grade_answer("number", expected, text, unit=part_unit, rtol=1e-5)
    assert v.correct, (text, part_unit, v.message)


def test_the_fast_path_reads_as_the_parser_does():
    """Plain numbers skip the parser (speed); they must be read exactly as it reads them."""
    from grader.answers.kinds.common import quick_number, read, unit_reading, unit_scale

    texts = ["0.001534", "-2.5e-3", "+0.5", "46 mm", "30\u00b0", "30 deg", "2700 rpm", "1E5", " 7 ", "17 bits",
             ".5", "5.", "280 ms", "0.5236 rad", "3 s", "12 N", "1e-300", "0.2 N m", "240 rad/s^2", "3 kg m^2",
             "2 m/s", "5 s^-1", "2 Hz", "1 rev/s", "3 sin", "2 pi", "2 e", "1.5 e-3", "4 m s", "3 N m/s^2",
             "0.5\x0b", "\uff11\uff12", "0.5\u2028", "\x1c3"]
    fast = 0
    for unit in ["", "m", "mm", "deg", "rad", "s", "rad/s", "bits", "N", "N m", "rad/s^2", "kg m^2", "m/s", "1/s"]:
        for text in texts:
            quick = quick_number(text, unit)
            try:
                expr = read(text)
                scale = unit_scale(expr, unit)
            except AnswerError:
                assert quick is None, (text, unit)
                continue
            value = expr.value() * scale
            if quick is None:  # read by the parser instead
                continue
            fast += 1
            assert quick[0] == pytest.approx(value, rel=1e-15) and quick[1] == unit_reading(expr, value, unit, scale), \
                (text, unit, quick, value)
    assert fast >= 60


def test_the_array_fast_path_reads_as_the_parser_does(monkeypatch):
    """Plain numbers in brackets skip the parser; they must be read exactly as it reads
    them (value and reading), and nothing the parser refuses may be read."""
    import random

    import numpy as np

    from grader.answers import DEFAULT_LIMITS
    from grader.answers.kinds.common import quick_array

    rng = random.Random(5)
    literals = ["0", "-0", "1", "+2", "-3.5", ".5", "5.", "1e-3", "-2.5E+4", "3.0000", "0.9232", "1234567",
                "1,500", "1e400", "12345678901234567890123456789012345678901234567890"]
    texts = ["[1,5]", "[1,500]", "[1, 2,]", "[, 1]", "[1; 2, 3]", "[[1, 2], [3]]", "[[1, 2]]", "[[1],[2]]", "[1;2;3]",
             "[ 1 ,2 ; 3, 4 ]", "[1 2]", "[1, 2] m", "(1, 2)", "[1, 2", "[[1, 2], [3, 4]", "[]", "[1e-3,2e-3]",
             "[1,\x0c2]", "[1, 2]\x0b", "[1.,2, 3]", "[\uff11, \uff12]", "[1, 2\u2028]", "[1,\t2]", "[1, 2]\n"]
    for _ in range(400):
        rows, cols = rng.choice([(1, 3), (1, 1), (2, 2), (3, 3), (3, 1), (1, 6), (2, 3)])
        cells = [[rng.choice(literals) for _ in range(cols)] for _ in range(rows)]
        sep = rng.choice([", ", ",", " , "])
        if rows == 1:
            texts.append("[" + sep.join(cells[0]) + "]")
        elif rng.random() < 0.5:
            texts.append("[" + rng.choice(["; ", ";", " ; "]).join(sep.join(r) for r in cells) + "]")
        else:
            texts.append("[" + ", ".join("[" + sep.join(r) + "]" for r in cells) + "]")
    import grader.answers.kinds.arrays as arrays
    from grader.answers.kinds.arrays import numeric_array

    units = ["", "m", "rad", "rad/s", "N m", "rad/s^2", "mm", "deg", "deg/s", "1/s", "pi", "N*m", "ms"]
    texts = [(t, "") for t in texts] + [(t + rng.choice([" ", ""]) + u, rng.choice([u, u, "m"]))
                                        for t, u in zip(texts, units * len(texts))]
    fast = 0
    for text, unit in texts:
        quick = quick_array(text, unit)
        with monkeypatch.context() as m:  # the parser's own reading
            m.setattr(arrays, "quick_array", lambda *args: None)
            try:
                value, reading = numeric_array(text, DEFAULT_LIMITS, unit)
            except AnswerError:
                assert quick is None, (text, unit)
                continue
        if quick is None:
            continue
        fast += 1
        assert quick[0].shape == value.shape and np.array_equal(quick[0], value), (text, unit)
        assert quick[1] == reading, (text, unit, quick[1], reading)
    assert fast >= 120  # the fast path is taken (the corpus has forms it leaves to the parser)


def test_whole_numbers_are_read_as_the_parser_reads_them(monkeypatch):
    """Digits alone skip the parser in integer parts: the same verdict either way."""
    import grader.answers.kinds.numbers as numbers

    texts = ["7", " 12 ", "-3", "+4", "007", "0", "4096", "18446744073709551617", "1" * 45, "12 bits", "7.0", "1,5",
             "7\x0b", "\uff17", "7\u2028", "\t7\n"]
    for expected in (7, 12, -3, 4, 0, 2**64 + 1):
        for text in texts:
            fast = numbers.grade_integer(expected, text, unit="bits")
            with monkeypatch.context() as m:
                m.setattr(numbers, "_WHOLE", __import__("re").compile(r"(?!)"))  # never matches: the parser reads
                slow = numbers.grade_integer(expected, text, unit="bits")
            assert fast == slow, (expected, text, fast, slow)
