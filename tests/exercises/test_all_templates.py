"""Every template of the bank, end to end, with the checks every template must pass
(template-specific answer checks by independent routes live in the other files here):

- each variant renders (no Jinja left, no nan), has worked steps, passes the solver's
  own checks, and has finite answers; the variants vary;
- the worked steps show every number answer (to the 4 significant digits a key
  prints): read back from the steps' text, not formatted again here;
- each expected answer, printed the way a student would type it (as feedback files
  print it), is read back and graded correct: this ties the answer formatting to the
  parser for every kind in use;
- each predicted mistake has a value and a feedback text in every variant, differs
  from the right answer in some variant (a mistake that always equals the answer
  could never give its feedback), and where it differs it is graded wrong.
"""

import re

import pytest

from grader.answers import grade_answer
from grader.answers import expected_plain
from grader.validation import finite_answer
from helpers import BANK, question

SEEDS = range(20)


NUMBER = re.compile(r"(-?\d+(?:\.\d+)?)(?:\s*(?:\\times|\\cdot)\s*10\^\{?(-?\d+)\}?)?")


def shown_numbers(steps) -> list[float]:
    """Every number the steps' results print (``1.534 \\times 10^{-3}`` read as one)."""
    return [float(m.group(1)) * 10 ** int(m.group(2) or 0) for s in steps for m in NUMBER.finditer(s.result)]


def typed(part, value=None) -> str:
    return expected_plain(part.kind, part.expected if value is None else value, "", part.options)


@pytest.mark.parametrize("template_id", sorted(BANK.templates))
def test_every_template(template_id):
    statements = set()
    mistake_differs = {}
    for seed in SEEDS:
        q = question(template_id, seed)
        statements.add(q.statement + "\n".join(p.prompt for p in q.parts))  # what the student reads
        assert "{{" not in q.statement and "nan" not in q.statement.lower(), seed
        assert len(q.steps) >= 2 and all(s.title and (s.formula or s.result) for s in q.steps), seed
        assert all((q.checks or {}).values()), (seed, q.checks)
        shown = shown_numbers(q.steps)
        for part in q.parts:
            assert finite_answer(part.expected), (seed, part.label, part.expected)
            if part.kind in ("number", "integer"):
                v = float(part.expected)
                assert any(abs(x - v) <= 5.01e-4 * abs(v) + 1e-12 for x in shown), \
                    f"seed {seed}: the worked steps do not show {part.label} = {v:.6g} (they show {shown})"
            options = part.options or {}
            verdict = grade_answer(part.kind, part.expected, typed(part), **options)
            assert verdict.correct, (seed, part.label, part.kind, typed(part), verdict.message)
            for i, (wrong, feedback) in enumerate(part.mistakes):
                assert wrong is not None and feedback.strip(), (seed, part.label, i)
                differs = not grade_answer(part.kind, part.expected, typed(part, wrong), **options).correct
                mistake_differs[(part.label, i)] = mistake_differs.get((part.label, i), False) or differs
    assert len(statements) >= len(SEEDS) // 2, f"only {len(statements)} distinct variants in {len(SEEDS)} seeds"
    never = [k for k, d in mistake_differs.items() if not d]
    assert not never, f"predicted mistakes equal to the right answer in every variant: {never}"
