"""Every template of the bank, end to end, with the checks every template must pass
(template-specific answer checks by independent routes live in the other files here):

- each variant renders (no Jinja left, no nan), has worked steps, passes the solver's
  own checks, and has finite answers; the variants vary;
- the worked steps show every number answer (to the 4 significant digits a key
  prints): read back from the steps' text, not formatted again here;
- each expected answer, printed the way a student would type it (as feedback files
  print it), is read back and graded correct: this ties the answer formatting to the
  parser for every kind in use;
- every variant is fair (``q.unfair == ()``: the draw found one within its redraws),
  and each predicted mistake has a value and a feedback text and, typed back as a
  student would type it, is graded wrong in EVERY variant: a variant where a mistake
  grades as right cannot tell the right method from that mistake (the draw redraws
  such variants; ``rob1 validate`` counts how often, templates keep it rare: here at
  most one redraw for four variants, a bound loose enough for chance, tight enough to
  catch a template whose mistake equals its key over a large part of its ranges).
"""

import re

import pytest

from grader.answers import grade_answer
from grader.answers import expected_plain
from grader import validation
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
    redraws = []
    for seed in SEEDS:
        q = question(template_id, seed)
        assert q.unfair == (), f"seed {seed}: no fair draw: {q.unfair}"
        redraws += q.redraws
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
                verdict = grade_answer(part.kind, part.expected, typed(part, wrong), **options)
                assert not verdict.correct, \
                    f"seed {seed}: part {part.label}: predicted mistake {i + 1} ({typed(part, wrong)}) grades as right"
    assert len(statements) >= len(SEEDS) // 2, f"only {len(statements)} distinct variants in {len(SEEDS)} seeds"
    assert len(redraws) <= len(SEEDS) // 4, f"{len(redraws)} redraws for {len(SEEDS)} variants: {sorted(set(redraws))}"


SAMPLES = 20


@pytest.mark.parametrize("template_id", sorted(BANK.templates))
def test_every_template_gives_varied_valid_variants(template_id, monkeypatch):
    """20 variants of each template: what ``rob1 validate`` checks (answers finite and
    within their declared ranges, the checks, fairness, variety), and no template syntax
    left in a statement. The variants validation draws are the shared ones of
    :mod:`helpers`, built once in this module for both tests here. The full
    sweep, 200 draws of every template, is ``rob1 validate`` (run by hand and before a
    release: docs/benchmarks.md has its time and result), not part of the suite."""
    built = {}

    def build(template, seed, fixed=None):
        assert template.id == template_id and fixed is None
        built[seed] = question(template_id, seed)
        return built[seed]

    monkeypatch.setattr(validation, "template_variant", build)
    report = validation.validate_template(BANK.template(template_id), SAMPLES)
    assert report.ok, report.problems
    # the bank is warning-free: every prompt states its sign convention, frame and unit (docs/readings.md)
    assert report.warnings == [], report.warnings
    assert report.samples == SAMPLES and sorted(built) == list(range(SAMPLES))
    seen = set()
    for seed, q in built.items():
        for p in q.parts:
            assert finite_answer(p.expected), (seed, p.key, p.expected)
        seen.add(repr(sorted(q.params.items())))
        assert "{{" not in q.statement and "{%" not in q.statement, seed
    assert len(seen) > SAMPLES // 4
