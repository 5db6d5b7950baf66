r"""What an LMS quiz makes of a variant's parts, shared by the Moodle and QTI exports.

An LMS grades a number within an absolute tolerance and a choice among options; it
cannot grade an expression, a symbolic matrix, a set, a subspace or a rotation. So
each part becomes one of three inputs (:func:`part_input`):

- ``numerical``: a number, integer, vector or matrix of numbers (one input per entry,
  row by row), with the absolute tolerance of :func:`absolute_tolerance`;
- ``choice``: a choice or yes/no part, one option right;
- ``text``: anything else, a free-text answer the LMS records and does not grade
  (rob1 grades it from the LMS's response export, :mod:`grader.grading.lms`).

The layout (:func:`lms_layout`) is written into the export's manifest, so that grading
knows which input of the LMS question holds which entry of which part. Text for the
LMS is HTML with MathJax delimiters ``\( \)`` (:func:`markdown_to_html`).
"""

from __future__ import annotations

import html
import math
import re
import string
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from grader.bank import Part, Variant

__all__ = ["LmsInput", "absolute_tolerance", "choice_labels", "figure_png", "inline_html", "lms_layout", "markdown_to_html",
           "figure_html", "number_text", "one_question", "part_input",
           "variant_tag"]

_NUMERIC = {"number", "integer", "vector", "matrix"}
_MATH = re.compile(r"(\$\$.+?\$\$|\$[^$\n]+\$)", re.S)
MAX_ENTRIES = 36
"""the most inputs a numeric part becomes (a 6x6 matrix); a bigger array is free text"""


@dataclass(frozen=True)
class LmsInput:
    """How one part is asked in the LMS."""

    key: str
    input: str
    """``numerical``, ``choice`` or ``text``"""
    shape: tuple[int, ...] = ()
    """the array shape of a numerical part (``()`` a number, ``(3,)`` a vector, ``(2, 2)`` a matrix)"""
    values: tuple[float, ...] = ()
    """the expected entries of a numerical part, row by row"""
    tolerances: tuple[float, ...] = ()
    """the absolute tolerance of each entry"""
    labels: tuple[str, ...] = ()
    """the options of a choice part, as text"""
    right: int = -1
    """the index of the right option"""
    others: tuple[tuple[float, float, float, str], ...] = ()
    """a number part's alternative answers (the other honest reading of its prompt):
    (value, absolute tolerance, score, feedback) each"""

    @property
    def inputs(self) -> int:
        """How many answer boxes (Cloze subquestions) the part takes."""
        return len(self.values) if self.input == "numerical" else 1

    def to_dict(self) -> dict[str, Any]:
        """The manifest's record (what :mod:`grader.grading.lms` reads back)."""
        return {"key": self.key, "input": self.input, "shape": list(self.shape), "inputs": self.inputs}


def number_text(x: float) -> str:
    """A number as an LMS reads it: plain decimal or ``e`` notation, 10 significant figures.

    >>> number_text(2 * math.pi / 4096), number_text(-3.0), number_text(1e-12)
    ('0.001533980788', '-3', '1e-12')
    """
    text = f"{x:.10g}"
    if "e" in text:
        mantissa, exp = text.split("e")
        text = f"{mantissa}e{int(exp)}"
    return text


def absolute_tolerance(kind: str, expected: float, options: dict[str, Any] | None) -> float:
    """The absolute tolerance an LMS applies to ``expected``, from the part's own rule:
    ``atol + rtol |expected|`` (the number and vector kinds' default ``rtol`` is 0.5 %),
    half a unit of the last figure when the part asks for ``sigfigs``, 0 for an integer.
    An LMS compares ``|answer - expected| <= tolerance``, as rob1 does, so the two agree
    except where rob1 also takes a period or a unit conversion into account.

    >>> absolute_tolerance("number", 2.0, {}), absolute_tolerance("number", 2.0, {"rtol": 0, "atol": 0.1})
    (0.01, 0.1)
    >>> absolute_tolerance("number", 0.0015339, {"sigfigs": 3}), absolute_tolerance("integer", 12, {})
    (5e-06, 0.0)
    """
    from grader.answers.kinds.common import DEFAULT_RTOL

    options = options or {}
    if kind == "integer":
        return 0.0
    if options.get("sigfigs") and expected != 0:
        return 0.5 * 10 ** (math.floor(math.log10(abs(expected))) - int(options["sigfigs"]) + 1)
    default_atol = 1e-9 if kind in ("vector", "matrix") else 0.0
    rtol = float(options.get("rtol", DEFAULT_RTOL))
    atol = float(options.get("atol", default_atol))
    return float(f"{atol + rtol * abs(expected):.3g}")


def choice_labels(part: Part) -> tuple[tuple[str, ...], int]:
    """The options of a choice or yes/no part as Markdown text, and the index of the right one.

    >>> from grader.bank import Part, Variant
    >>> choice_labels(Part("1.a", "a", "", "choice", "b", 1.0, options={"choices": ["up", "down"]}))
    (('a) up', 'b) down'), 1)
    >>> choice_labels(Part("1.b", "b", "", "boolean", False, 1.0))
    (('yes', 'no'), 1)
    """
    if part.kind == "boolean":
        return ("yes", "no"), 0 if part.expected else 1
    choices = list((part.options or {}).get("choices", ()))
    letters = string.ascii_lowercase
    expected = part.expected
    if isinstance(expected, int) and not isinstance(expected, bool):
        right = expected
    elif isinstance(expected, str) and len(expected) == 1 and expected.lower() in letters[:len(choices)]:
        right = letters.index(expected.lower())
    else:
        words = [" ".join(c.casefold().split()) for c in choices]
        right = words.index(" ".join(str(expected).casefold().split()))
    return tuple(f"{letters[i]}) {c}" for i, c in enumerate(choices)), right


def part_input(part: Part) -> LmsInput:
    """How ``part`` is asked in an LMS (see the module docstring).

    A numeric part whose expected value is not a finite array of numbers, a vector
    right up to scale, or an array of more than :data:`MAX_ENTRIES` entries is free text.

    >>> from grader.bank import Part, Variant
    >>> part_input(Part("1.a", "a", "", "number", 2.0, 1.0)).tolerances
    (0.01,)
    >>> part_input(Part("1.b", "b", "", "vector", [1.0, 0.0], 1.0)).shape
    (2,)
    >>> part_input(Part("1.c", "c", "", "expression", "q1 + q2", 1.0, options={"variables": ["q1", "q2"]})).input
    'text'
    """
    options = part.options or {}
    if part.kind in ("choice", "boolean"):
        try:
            labels, right = choice_labels(part)
        except (ValueError, IndexError):
            return LmsInput(part.key, "text")
        return LmsInput(part.key, "choice", labels=labels, right=right)
    if part.kind in _NUMERIC and not options.get("up_to_scale"):
        try:
            array = np.asarray(part.expected, dtype=float)
        except (TypeError, ValueError):
            return LmsInput(part.key, "text")
        if array.ndim > 2 or not np.all(np.isfinite(array)) or not 0 < array.size <= MAX_ENTRIES:
            return LmsInput(part.key, "text")
        if part.kind in ("number", "integer") and array.ndim != 0:
            return LmsInput(part.key, "text")
        values = tuple(float(x) for x in array.reshape(-1))
        others = []
        for value, feedback, score in getattr(part, "alternatives", ()) if array.ndim == 0 else ():
            try:
                other = float(value)
            except (TypeError, ValueError):
                continue  # an alternative that is not a number: rob1 grades it from the responses
            if math.isfinite(other):
                others.append((other, absolute_tolerance(part.kind, other, options), float(score), str(feedback)))
        return LmsInput(part.key, "numerical", tuple(array.shape), values,
                        tuple(absolute_tolerance(part.kind, v, options) for v in values), others=tuple(others))
    return LmsInput(part.key, "text")


def lms_layout(variant) -> list[dict[str, Any]]:
    """The inputs of a variant's LMS question, part by part, as the manifest records
    them: ``[{"key": "1.a", "input": "numerical", "shape": [], "inputs": 1}, ...]``;
    the LMS numbers its inputs (Moodle's "part 1", "part 2", ...) in this order."""
    return [part_input(p).to_dict() for p in variant.parts]


@lru_cache(maxsize=1)
def _markdown():
    from markdown_it import MarkdownIt

    return MarkdownIt("commonmark", {"html": False}).enable("table")


def markdown_to_html(text: str) -> str:
    r"""Markdown with ``$...$`` math as HTML for an LMS: the math as MathJax-ready
    LaTeX between ``\( \)`` (``$$...$$`` between ``\[ \]``), HTML-escaped, and kept
    out of the Markdown reading (an ``_`` in math is no emphasis).

    >>> markdown_to_html("An encoder with $N = 12$ **bits** and $\\theta_{1} < \\pi$.")
    '<p>An encoder with \\(N = 12\\) <strong>bits</strong> and \\(\\theta_{1} &lt; \\pi\\).</p>'
    """
    maths: list[str] = []

    def hold(m: re.Match) -> str:
        maths.append(m.group(0))
        return f"rob1math{len(maths) - 1}x"

    held = _MATH.sub(hold, text)
    rendered = _markdown().render(held).strip()

    def give(m: re.Match) -> str:
        math_text = maths[int(m.group(1))]
        if math_text.startswith("$$"):
            return r"\[" + html.escape(math_text[2:-2].strip(), quote=False) + r"\]"
        return r"\(" + html.escape(math_text[1:-1].strip(), quote=False) + r"\)"

    return re.sub(r"rob1math(\d+)x", give, rendered)


def inline_html(markdown: str) -> str:
    """:func:`markdown_to_html` of one paragraph without its ``<p>`` (a prompt, a
    caption, a step's title), for inside a list item or a sentence.

    >>> inline_html("The angle $q_1$.")
    'The angle \\\\(q_1\\\\).'
    """
    text = markdown_to_html(markdown)
    if text.startswith("<p>") and text.endswith("</p>") and text.count("<p>") == 1:
        text = text[3:-4]
    return text


def figure_png(figure) -> bytes:
    """A question's figure as PNG bytes, as an LMS file holds it (reproducible:
    :func:`.figures.figure_bytes`)."""
    from .figures import figure_bytes

    return figure_bytes(figure.kind, figure.data, "png", figure.caption)


def variant_tag(exam_id: str, seed: int, question: int | None = None) -> str:
    """The tag that ends each question's text, which grading finds in the responses
    report: the variant, and the exam question when an LMS question holds one.

    >>> variant_tag("sample-midterm", 42), variant_tag("sample-midterm", 42, 3)
    ('[rob1 sample-midterm variant 42]', '[rob1 sample-midterm variant 42 question 3]')
    """
    return f"[rob1 {exam_id} variant {seed}" + (f" question {question}]" if question is not None else "]")


def one_question(variant: Variant, number: int) -> Variant:
    """The variant with its question ``number`` alone (no exam instructions): what an LMS
    question of one exam question holds.

    >>> from grader.bank import Bank
    >>> bank = Bank.bundled()
    >>> v = bank.variant(bank.exam("sample-midterm"), 1)
    >>> [q.number for q in one_question(v, 2).questions]
    [2]
    """
    from dataclasses import replace

    chosen = tuple(q for q in variant.questions if q.number == number)
    if not chosen:
        raise ValueError(f"Expected a question number of the variant, got {number}")
    return replace(variant, questions=chosen, instructions="")


def figure_html(files: dict[str, bytes], question, where: str, draw, src: str = "{name}", prefix: str = "",
                xhtml: bool = False) -> str:
    """The figures of ``question`` shown ``where`` (``statement`` or ``key``) as HTML
    paragraphs for an LMS: each drawn as PNG by ``draw`` into ``files`` under
    ``<prefix>q<n>-<name>.png``, shown by ``src`` (Moodle: ``@@PLUGINFILE@@/{name}``), its
    caption below (``xhtml``: void elements closed, as QTI's XHTML needs).

    >>> from types import SimpleNamespace as N
    >>> q = N(number=2, figures=[N(where="statement", name="arm", caption="The arm")])
    >>> files = {}
    >>> figure_html(files, q, "statement", lambda f: b"png", src="@@PLUGINFILE@@/{name}")
    '<p><img src="@@PLUGINFILE@@/q2-arm.png" alt="The arm"><br><em>The arm</em></p>'
    >>> list(files)
    ['q2-arm.png']
    """
    out = []
    br, close = ("<br/>", "/>") if xhtml else ("<br>", ">")
    for f in question.figures:
        if f.where != where:
            continue
        name = f"{prefix}q{question.number}-{re.sub(r'[^A-Za-z0-9_-]+', '_', f.name)}.png"
        files[name] = draw(f)
        alt = html.escape(re.sub(r"[$\\{}]", "", f.caption or f.name))
        caption = inline_html(f.caption) if f.caption else ""
        if xhtml:
            caption = re.sub(r"<(br|hr|img)([^>]*?)\s*/?>", r"<\1\2/>", caption)
        caption = f"{br}<em>{caption}</em>" if f.caption else ""
        out.append(f'<p><img src="{src.format(name=name)}" alt="{alt}"{close}{caption}</p>')
    return "".join(out)
