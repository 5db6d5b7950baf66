"""Golden files pin the rendering of fixed variants: a change to sampling, solving or
rendering that alters what students see shows up here, on purpose or not.

To accept an intended change: ROB1_UPDATE_GOLDEN=1 pytest tests/test_golden.py, then
read the diff of tests/golden/ before committing it.
"""

import os
from pathlib import Path

import pytest

from grader.bank import Bank
from grader.render import render_key, render_sheet

GOLDEN = Path(__file__).parent / "golden"
BANK = Bank.bundled()
CASES = [
    ("sample-midterm", 42, "s123456", "md", render_sheet),
    ("sample-midterm", 42, "s123456", "md", render_key),
    ("sample-midterm", 7, None, "tex", render_key),
]


@pytest.mark.parametrize("exam, seed, student, fmt, render", CASES,
                         ids=[f"{c[0]}-{c[1]}-{c[4].__name__}.{c[3]}" for c in CASES])
def test_rendering_is_pinned(exam, seed, student, fmt, render):
    text = render(BANK.variant(BANK.exam(exam), seed, student), "2026-12-13", fmt=fmt)
    path = GOLDEN / f"{exam}-{seed}-{render.__name__.split('_')[1]}.{fmt}"
    if os.environ.get("ROB1_UPDATE_GOLDEN"):
        path.write_text(text, encoding="utf-8")
    assert path.exists(), f"missing golden file {path}; create it with ROB1_UPDATE_GOLDEN=1"
    assert text == path.read_text(encoding="utf-8")
