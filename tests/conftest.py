"""Shared fixtures and settings of the test suite: the ``bank`` fixture, templates
parsed once per process, and the files that draw variants kept on one xdist worker.

Helpers that test files import (a variant by template and seed, many cases in one
test, elementary rotations) live in ``tests/helpers.py``: pytest's default
``prepend`` import mode puts this folder (which has no ``__init__.py``) on
``sys.path`` when it loads this file, so every test file can ``import helpers``.
Test file names stay unique across folders, for the same reason.
"""

from __future__ import annotations

import functools
import os
import shutil
import sys
import tempfile
from pathlib import Path

# Bytecode caches are written even where the environment says not to
# (PYTHONDONTWRITEBYTECODE, set on this machine): without them every xdist worker, and
# every rob1 process a test starts, compiles the project and rewrites the asserts of
# every test module from source again: collection took 13 s a worker, against 4.7 s
# (docs/benchmarks.md, issue 14). Set before the project is imported; the caches go to
# __pycache__/, which git ignores.
sys.dont_write_bytecode = False
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)

import pytest  # noqa: E402 -- after the bytecode setting, which must come first

import grader.bank  # noqa: E402
import helpers  # noqa: E402


@pytest.fixture(scope="session")
def bank():
    """The bundled exercise bank (one instance, shared with :mod:`helpers`)."""
    return helpers.BANK


_PATCH = pytest.MonkeyPatch()
_HISTORY_DIR: list[str] = []


def pytest_configure(config):
    """Every ``Bank`` parses each template file's text once per test process.

    The command-line tests run ``rob1`` in-process some fifty times, and each run loads
    the bank afresh: parsing its 49 templates took more than half of their time.
    ``parse_template`` is a pure function of the file's text and path (the solver and
    answer-kind registries it checks against are fixed), so its result is kept for
    the same (text, path); a changed or broken file is parsed (and refused) as usual.
    Tests that import ``parse_template`` themselves call the real function. Set from
    the start, so the bank the test files load while being collected counts too.
    """
    # rob1 quiz records every attempt: never in the real home folder (each test process
    # has a history of its own; the history tests give their own --history)
    _HISTORY_DIR.append(tempfile.mkdtemp(prefix="rob1-test-history-"))
    os.environ["ROB1_HISTORY"] = str(Path(_HISTORY_DIR[0]) / "history.sqlite3")
    real = grader.bank.parse_template

    @functools.lru_cache(maxsize=None)
    def parsed(text, path):
        return real(text, path)

    def parse_template(text, path=None, kinds=None):
        if kinds is not None:
            return real(text, path, kinds)
        return parsed(text, path)

    _PATCH.setattr(grader.bank, "parse_template", parse_template)


def pytest_unconfigure(config):
    _PATCH.undo()
    for folder in _HISTORY_DIR:
        shutil.rmtree(folder, ignore_errors=True)


# The files that draw variants of the bank's templates by seed run on one worker, so that
# helpers.question builds each (template, seed) once in the whole run: test_variants
# draws seeds 0-199 of every template first, and the others reuse seeds 0-119 of them.
_DRAW_VARIANTS = ("tests/bank/test_variants.py", "tests/bank/test_keys.py", "tests/exercises/")


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """``--dist loadscope`` (the default in pyproject.toml), with the files above one scope."""
    if config.getoption("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class Scheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            if nodeid.startswith(_DRAW_VARIANTS):
                return "variants of the bank"
            return super()._split_scope(nodeid)

    return Scheduling(config, log)
