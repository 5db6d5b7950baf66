"""Hard limits on what a student may type: every one has its own message."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Bounds on an answer's size and cost. The defaults fit every answer of the course
    (a 6x6 symbolic Jacobian written out in full is about 3,000 characters)."""

    max_length: int = 5000
    """characters in the answer"""
    max_depth: int = 40
    """nesting of parentheses, brackets and function calls"""
    max_nodes: int = 3000
    """numbers, names and operations in the parsed answer"""
    max_literal_digits: int = 40
    """characters in one number literal"""
    max_exponent: float = 1000.0
    """largest power a literal exponent may ask for (``x^1000``)"""
    max_seconds: float = 0.5
    """wall-clock time for parsing and evaluating one answer"""


DEFAULT_LIMITS = Limits()
