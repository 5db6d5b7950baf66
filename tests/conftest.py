"""Shared fixtures of the test suite.

Helpers that test files import (a variant by template and seed, many cases in one
test, elementary rotations) live in ``tests/helpers.py``: pytest's default
``prepend`` import mode puts this folder (which has no ``__init__.py``) on
``sys.path`` when it loads this file, so every test file can ``import helpers``.
Test file names stay unique across folders, for the same reason.
"""

from __future__ import annotations

import pytest

import helpers


@pytest.fixture(scope="session")
def bank():
    """The bundled exercise bank (one instance, shared with :mod:`helpers`)."""
    return helpers.BANK
