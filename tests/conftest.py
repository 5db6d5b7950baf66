"""Shared fixtures of the test suite.

Helpers that test files import (a variant by template and seed, many cases in one
test, elementary rotations) live in ``tests/helpers.py``: pytest's default
``prepend`` import mode puts this folder (which has no ``__init__.py``) on
``sys.path`` when it loads this file, so every test file can ``import helpers``.
Test file names stay unique across folders, for the same reason.
"""

from __future__ import annotations

import functools

import pytest

import grader.bank
import helpers


@pytest.fixture(scope="session")
def bank():
    """The bundled exercise bank (one instance, shared with :mod:`helpers`)."""
    return helpers.BANK


@pytest.fixture(autouse=True, scope="session")
def _templates_parsed_once():
    """Every ``Bank`` parses each template file's text once per test process.

    The command-line tests run ``rob1`` in-process some fifty times, and each run loads
    the bank afresh: parsing its 49 templates took more than half of their time.
    ``parse_template`` is a pure function of the file's text and path (the solver and
    answer-kind registries it checks against are fixed), so its result is kept for
    the same (text, path); a changed or broken file is parsed (and refused) as usual.
    Tests that call ``parse_template`` themselves call the real function.
    """
    real = grader.bank.parse_template

    @functools.lru_cache(maxsize=None)
    def parsed(text, path):
        return real(text, path)

    def parse_template(text, path=None, kinds=None):
        if kinds is not None:
            return real(text, path, kinds)
        return parsed(text, path)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(grader.bank, "parse_template", parse_template)
        yield
