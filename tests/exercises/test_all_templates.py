"""Every template of the bank, end to end: each expected answer, printed the way a
student would type it (as the feedback files print it), is read back and graded
correct. This ties the answer formatting to the parser for every kind in use."""

import pytest

from grader.answers import grade_answer
from grader.bank import Bank, template_variant
from grader.exercises.answer_format import expected_plain

BANK = Bank.bundled()


def typed(part) -> str:
    if part.kind == "choice":
        return expected_plain(part.kind, part.expected, "", part.options)  # "b) label"
    return expected_plain(part.kind, part.expected, "", part.options)


@pytest.mark.parametrize("template_id", sorted(BANK.templates))
def test_expected_answers_typed_back_are_correct(template_id):
    t = BANK.template(template_id)
    for seed in range(6):
        q = template_variant(t, seed)
        for part in q.parts:
            text = typed(part)
            verdict = grade_answer(part.kind, part.expected, text, **(part.options or {}))
            assert verdict.correct, (template_id, seed, part.label, part.kind, text, verdict.message)
