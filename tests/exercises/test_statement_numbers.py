"""Every number a statement prints on the terminal can be pasted back as an answer:
three seeds of every template, each number the rendered statement shows (with its
unit, ×10⁻ⁿ, π, unicode minus, thin spaces) read by the answer parser, to the value
printed.

In the variants' group of files (tests/conftest.py), so the questions are drawn once
for the whole run."""

import math
import re

import pytest

import helpers
from grader.answers import AnswerError, parse
from grader.practice.hints import numbers_in
from grader.render.terminal import markdown_to_text

SEEDS = (0, 1, 2)
NO_NUMBERS = {"euler-rate-mapping"}
"""templates whose statement prints no number (the answers are symbolic in the angles)"""
_SUP = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


def printed_value(text: str) -> float | None:
    """The plain value of a printed number without a unit, read independently of the
    parser (mantissa × 10^exponent), or None for a form with π or a fraction."""
    m = re.fullmatch(r"([−-]?)(\d[\d\u2009\u202f]*(?:\.\d+)?)(?:\s?[×·]\s?10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+))?", text)
    if not m:
        return None
    value = float(m.group(2).replace("\u2009", "").replace("\u202f", ""))
    if m.group(3):
        value *= 10.0 ** int(m.group(3).translate(_SUP))
    return -value if m.group(1) else value


@pytest.mark.parametrize("template_id", sorted(helpers.BANK.templates))
def test_every_number_of_the_statement_parses(template_id):
    problems, seen = [], 0
    for seed in SEEDS:
        text = markdown_to_text(helpers.question(template_id, seed).statement)
        for number in numbers_in(text):
            seen += 1
            try:
                value = parse(number).value()
            except AnswerError as exc:
                problems.append(f"seed {seed}: {number!r}: {exc}")
                continue
            expected = printed_value(number)
            if expected is not None and not math.isclose(float(value), expected, rel_tol=1e-12):
                problems.append(f"seed {seed}: {number!r} read as {value}, printed {expected}")
    assert not problems, "\n".join(problems)
    # a statement gives its data: at least one number in each seed's statement (else
    # numbers_in found nothing, and nothing was checked), none where none is printed
    if template_id in NO_NUMBERS:
        assert seen == 0, f"{template_id} now prints numbers: take it out of NO_NUMBERS"
    else:
        assert seen >= len(SEEDS), f"only {seen} number(s) found in {len(SEEDS)} statements of {template_id}"


def test_the_numbers_of_a_known_statement_are_found():
    """multiturn-encoder-sizing, seed 1: the reduction ratio, the range and the
    resolution it prints, found as printed (units included), in order."""
    q = helpers.question("multiturn-encoder-sizing", 1)
    text = markdown_to_text(q.statement)
    p = q.params
    assert numbers_in(text) == [f"{p['eta']:g}", f"{p['range_deg']:g}°", f"{p['res_link_deg']:g}°"]
    assert (p["eta"], p["range_deg"], p["res_link_deg"]) == (80, 300, 0.001)  # the variant the test was written on


def test_the_forms_a_statement_prints_are_found_and_read():
    text = "I_m = 1.2 × 10⁻³ kg m², L = 0.5 m, α = −(π)/(4), q = (−90°, 30°), N = 12\u2009000 pulses, v = 135°/s."
    numbers = numbers_in(text)
    assert numbers == ["1.2 × 10⁻³ kg m²", "0.5 m", "−(π)/(4)", "−90°", "30°", "12\u2009000 pulses", "135°/s"]
    values = [parse(n).value() for n in numbers]
    assert values == pytest.approx([1.2e-3, 0.5, -math.pi / 4, -math.pi / 2, math.pi / 6, 12000, 0.75 * math.pi])
