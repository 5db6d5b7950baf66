"""Encoders: hand-checked values, minimality of sizing answers, Gray code round trips."""

import math

import numpy as np
import pytest

from grader.robotics import encoders as enc
from helpers import random_cases

TWO_PI = 2 * math.pi
SEED = 20261213


# -- hand-checked values (notes eq. 14, 16, errata 7-10) ------------------------------------

def test_absolute_resolution_values():
    assert enc.absolute_resolution(12) == TWO_PI / 4096
    assert enc.absolute_resolution(0) == TWO_PI
    assert math.isclose(math.degrees(enc.absolute_resolution(16)), 360 / 65536)


def test_incremental_resolution_counting_modes():
    assert enc.incremental_resolution(1000, 1) == pytest.approx(TWO_PI / 1000)
    assert enc.incremental_resolution(1000, 2) == pytest.approx(TWO_PI / 2000)
    assert enc.incremental_resolution(1000, 4) == pytest.approx(TWO_PI / 4000)  # erratum 7
    assert enc.counts_per_turn(500, 4) == 2000


def test_turn_bits_are_rounded_up():  # erratum 8: 80 turns need 7 bits, not 6.32
    assert enc.turn_bits(80) == 7
    assert [enc.turn_bits(n) for n in (1, 2, 3, 4, 5, 8, 9, 1024, 1025)] == [0, 1, 2, 2, 3, 3, 4, 10, 11]


def test_motor_turns_from_range():  # erratum 9
    assert enc.motor_turns(100, math.pi) == 50
    assert enc.motor_turns(100, 4.0) == 64
    assert enc.motor_turns(1, 0.1) == 1


def test_tip_resolution_small_angle():
    d = enc.tip_resolution(1e-4, 0.8)
    assert d == pytest.approx(8e-5)
    assert d == pytest.approx(2 * 0.8 * math.sin(1e-4 / 2), rel=1e-8)  # chord agrees


# -- minimality: the answer meets the requirement and one less does not --------------------------

@random_cases(300, seed=SEED)
def test_bits_for_resolution_is_minimal(rng):
    res = 10 ** rng.uniform(-7, -1)
    eta = float(rng.choice([1, 10, 50, 100, 160]))
    n = enc.bits_for_resolution(res, eta)
    assert TWO_PI / (2**n * eta) <= res * (1 + 1e-12)
    assert n == 0 or TWO_PI / (2 ** (n - 1) * eta) > res


@random_cases(300, seed=SEED + 1)
def test_pulses_for_resolution_is_minimal(rng):
    res = 10 ** rng.uniform(-6, -1)
    eta = float(rng.choice([1, 20, 100]))
    c = int(rng.choice([1, 2, 4]))
    n = enc.pulses_for_resolution(res, eta, c)
    assert TWO_PI / (c * n * eta) <= res * (1 + 1e-12)
    assert n == 1 or TWO_PI / (c * (n - 1) * eta) > res


def test_exact_requirement_is_met_without_an_extra_bit():
    for n in range(1, 30):
        assert enc.bits_for_resolution(TWO_PI / 2**n) == n
        assert enc.bits_for_resolution(TWO_PI / 2**n * 1.0000001) == n
        assert enc.bits_for_resolution(TWO_PI / 2**n * 0.9999999) == n + 1


def test_sizing_is_monotone():
    rng = np.random.default_rng(SEED + 2)
    res = np.sort(10 ** rng.uniform(-7, -1, 200))[::-1]  # coarser to finer
    bits = [enc.bits_for_resolution(r) for r in res]
    pulses = [enc.pulses_for_resolution(r) for r in res]
    assert bits == sorted(bits) and pulses == sorted(pulses)


def test_turn_bits_minimal_for_many_turns():
    for turns in range(1, 5000):
        b = enc.turn_bits(turns)
        assert 2**b >= turns and (b == 0 or 2 ** (b - 1) < turns)


# -- Gray code -----------------------------------------------------------------------------

def test_gray_round_trip_all_words_up_to_16_bits():
    for b in range(2**16):
        g = enc.gray_from_binary(b)
        assert enc.binary_from_gray(g) == b


def test_gray_neighbours_differ_in_one_bit():
    for b in range(2**12 - 1):
        assert bin(enc.gray_from_binary(b) ^ enc.gray_from_binary(b + 1)).count("1") == 1


def _binary_from_gray_bitwise(word: str) -> int:
    """Independent route: b_MSB = g_MSB, b_i = b_(i+1) XOR g_i, bit by bit (erratum 10)."""
    bits = [int(word[0])]
    for ch in word[1:]:
        bits.append(bits[-1] ^ int(ch))
    return int("".join(map(str, bits)), 2)


@random_cases(200, seed=SEED + 3)
def test_angle_from_gray_word_against_bitwise_decoding(rng):
    ns, nt = int(rng.integers(4, 14)), int(rng.integers(0, 7))
    word = "".join(rng.choice(["0", "1"], ns + nt))
    value = _binary_from_gray_bitwise(word)
    turns, pos = value >> ns, value % 2**ns
    assert enc.binary_from_gray(word) == value
    assert enc.angle_from_gray_word(word, ns) == pytest.approx(TWO_PI * turns + pos * TWO_PI / 2**ns)


def test_gray_word_read_directly_as_binary_is_wrong():
    # the notes' recipe (read the Gray word as binary) gives another angle: erratum 10
    word = "0110"
    assert enc.angle_from_gray_word(word) == pytest.approx(4 / 16 * TWO_PI)
    assert enc.angle_from_gray_word(word) != pytest.approx(int(word, 2) / 16 * TWO_PI)


# -- errors --------------------------------------------------------------------------------

@pytest.mark.parametrize("call, match", [
    (lambda: enc.absolute_resolution(-1), "whole number of bits"),
    (lambda: enc.absolute_resolution(2.5), "whole number of bits"),
    (lambda: enc.incremental_resolution(1000, 3), "counting mode of 1, 2 or 4"),
    (lambda: enc.bits_for_resolution(0), "positive required resolution"),
    (lambda: enc.pulses_for_resolution(1e-3, eta=-2), "positive reduction ratio"),
    (lambda: enc.turn_bits(0), "whole number of turns"),
    (lambda: enc.binary_from_gray("0120"), "0s and 1s"),
    (lambda: enc.angle_from_gray_word("0110", 5), "1 to 4 single-turn bits"),
])
def test_errors_say_what_was_expected(call, match):
    with pytest.raises(ValueError, match=match):
        call()
