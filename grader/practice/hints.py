"""Which worked steps belong to which part (``hint`` gives the next step *of the
current part*), and the numbers a printed text shows (what a student may paste back).

A template's worked solution is one list of steps for the whole question; a step
belongs to the first part whose expected answer its result shows (read as a student
would type it, so units convert), and the steps before it with no answer of their own
belong to that part too. Steps after the last answer found go to the last part.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from grader.answers import grade_answer
from grader.grading.grade import answer_options
from grader.render.terminal import latex_to_text

__all__ = ["numbers_in", "part_steps"]

_SUPERSCRIPT = "⁰¹²³⁴⁵⁶⁷⁸⁹"
_MANTISSA = r"(?:\d(?:[\d\u2009\u202f]*\d)?(?:[.,]\d+)?)"
_ATOM = rf"(?:{_MANTISSA}\s?π?|π|\({_MANTISSA}\)|\({_MANTISSA}?\s?π\))"
_SCIENTIFIC = rf"(?:\s?[×·]\s?10[⁻⁺]?[{_SUPERSCRIPT}]+|[eE][-+]?\d+)"
_SYMBOL = r"(?:mm|cm|km|m|mrad|rad|deg|ms|s|kg|N|V|A|W|Hz|rpm|bits|bit|pulses|counts)(?:[²³]|⁻[¹²³])?(?![\w])"
_UNIT = rf"(?:°/s²|°/s|°|\s?{_SYMBOL}(?:(?: |/|·){_SYMBOL})*)"
_NUMBER = re.compile(rf"(?<![\w.)^_\u0307\u0308\u0304])[−-]?{_ATOM}{_SCIENTIFIC}?(?:\s?/\s?{_ATOM})?{_UNIT}?(?![\w(])")


def numbers_in(text: str) -> list[str]:
    """The numbers a plain-text statement shows, each as printed, with its unit when one
    follows (what a student may copy and paste back as an answer).

    >>> numbers_in("L = 0.5 m, I = 1.2 × 10⁻³ kg m², q = (π)/(2), v = −2 rad/s at 30°, k = 0.1 N m/A.")
    ['0.5 m', '1.2 × 10⁻³ kg m²', '(π)/(2)', '−2 rad/s', '30°', '0.1 N m/A']
    >>> numbers_in("q_1 and J⁻¹ and s⁻¹ are not numbers; 12 bits is.")
    ['12 bits']
    """
    return [m.group(0).strip() for m in _NUMBER.finditer(text)]


def _shows(step_text: str, part) -> bool:
    """Whether a step's printed result shows ``part``'s expected answer."""
    candidates = numbers_in(step_text)
    if "=" in step_text:
        candidates.append(step_text.rsplit("=", 1)[1].strip())
    for text in candidates:
        try:
            if grade_answer(part.kind, part.expected, text, **answer_options(part)).correct:
                return True
        except Exception:  # noqa: BLE001 -- a step that cannot be read as this part's answer does not show it
            continue
    return False


def part_steps(steps: Sequence, parts: Sequence) -> dict[str, tuple]:
    """The worked steps of each part, by part label, in order.

    >>> from types import SimpleNamespace as N
    >>> from grader.exercises import Step
    >>> parts = [N(label="a", kind="number", expected=2.0, unit="", options={}),
    ...          N(label="b", kind="number", expected=6.0, unit="", options={})]
    >>> steps = [Step("Setup", "x = 1"), Step("Double", "y = 2x", "= 2"), Step("Triple", "z = 3y", "= 6")]
    >>> {k: [s.title for s in v] for k, v in part_steps(steps, parts).items()}
    {'a': ['Setup', 'Double'], 'b': ['Triple']}
    """
    out: dict[str, list] = {p.label: [] for p in parts}
    if not parts:
        return {}
    current = 0
    for step in steps:
        text = latex_to_text(f"{step.formula} {step.result}".strip())
        found = next((j for j in range(current, len(parts)) if _shows(text, parts[j])), None)
        owner = parts[min(current, len(parts) - 1)] if found is None else parts[found]
        out[owner.label].append(step)
        if found is not None:
            current = found + 1
    return {k: tuple(v) for k, v in out.items()}
