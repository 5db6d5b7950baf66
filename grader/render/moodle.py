r"""Moodle XML of exam variants: Embedded answers (Cloze) questions.

By exam question (what ``rob1 export`` does by default, as R/exams does): one category
per exam question (``$course$/top/rob1/<exam id>/question-<n>``), each holding that
question of every variant as a ``<question type="cloze">``; a quiz slot "random
question from this category" per category gives each student a mix of variants,
which grading puts back together (:func:`grader.grading.grade.mixed_variant`). By
variant: one category (``$course$/top/rob1/<exam id>``) with one question per whole
variant. Each question's default grade is its points. Within a question, each part
is a Cloze subquestion (:mod:`.lms` decides which):

- a number, integer, vector or matrix of numbers: ``{w:NUMERICAL:=value:tolerance}``,
  one per entry, the tolerance absolute (:func:`.lms.absolute_tolerance`), the part's
  unit written after the box;
- a choice or yes/no part: ``{w:MULTICHOICE:=right~wrong}`` with the options as text
  (a drop-down menu; ``MULTICHOICE_V``, radio buttons, when an option has math or
  markup, which a menu cannot show);
- anything else (expressions, symbolic matrices, sets, subspaces, rotations):
  ``{0:SHORTANSWER:=*#...}``, a box whose answer Moodle records and accepts with
  weight 0, so that it neither counts in Moodle's grade nor is marked wrong; rob1 grades
  it from the responses report (:mod:`grader.grading.lms`).

Weights ``w`` are the parts' points shared over their boxes, as small integers in the
same proportion. Text is HTML in CDATA, math MathJax-ready between ``\( \)``; answer
texts inside Cloze markers have ``\ { } # ~ / "`` as HTML character references, which
Moodle's Cloze parser passes over and decodes. The worked solution and expected
answers are the general feedback. Figures are PNG files inside the XML, base64, shown
through ``@@PLUGINFILE@@``. The question text ends with ``[rob1 <exam> variant <seed>]``
(``... question <n>]`` for one exam question: :func:`.lms.variant_tag`), which Moodle's
responses report shows in its "Question" column: grading reads the variant from it.
"""

from __future__ import annotations

import base64
import html
import math
import re
from collections.abc import Callable, Mapping, Sequence
from functools import reduce

from grader.answers import KINDS, expected_markdown
from grader.bank import Question, Variant
from grader.formatting import points as points_text

from .lms import (LmsInput, figure_html, figure_png, inline_html, markdown_to_html, number_text, one_question,
                  part_input, variant_tag)
from .steps import step_math

__all__ = ["FREE_TEXT_FEEDBACK", "cdata", "cloze_answer_text", "moodle_file", "moodle_question", "moodle_xml"]

_PLUGINFILE = "@@PLUGINFILE@@/{name}"
"""how a file of the question is shown in Moodle XML"""
FREE_TEXT_FEEDBACK = "Recorded. Your instructor grades this answer after the quiz."
_CLOZE_SPECIAL = {"\\": "&#92;", "{": "&#123;", "}": "&#125;", "#": "&#35;", "~": "&#126;", "/": "&#47;",
                  '"': "&quot;"}


def cdata(text: str) -> str:
    """``text`` as XML CDATA, a ``]]>`` inside split across two sections.

    >>> cdata("a ]]> b")
    '<![CDATA[a ]]]]><![CDATA[> b]]>'
    """
    return "<![CDATA[" + text.replace("]]>", "]]]]><![CDATA[>") + "]]>"


def cloze_answer_text(html_text: str) -> str:
    r"""HTML for inside a Cloze marker: the characters that end or escape an answer
    there (``\ { } # ~``, and ``/ "``) as character references, which Moodle decodes
    after reading the marker (its reader does not stop at a ``#`` after ``&``).

    Moodle then turns ``\}`` and ``\#`` into ``}`` and ``#``: a backslash right before
    them (LaTeX's ``\}``) is doubled, so that one is left.

    >>> cloze_answer_text(r"a) \(x^{2}\) #1")
    'a) &#92;(x^&#123;2&#125;&#92;) &#35;1'
    >>> cloze_answer_text(r"\{1\}")
    '&#92;&#123;1&#92;&#92;&#125;'
    """
    html_text = re.sub(r"\\(?=[}#])", r"\\\\", html_text)
    return re.sub(r'[\\{}#~/"]', lambda m: _CLOZE_SPECIAL[m.group(0)], html_text)


def _weights(inputs: Sequence[LmsInput], part_points: Sequence[float]) -> list[int]:
    """Integer weights per box in proportion to the points, free-text boxes 0 (unless
    nothing else is graded: a Cloze question needs a weight above 0)."""
    graded = [inp.input != "text" for inp in inputs]
    raw = [max(1, round(100 * pts / inp.inputs)) if (g or not any(graded)) else 0
           for inp, pts, g in zip(inputs, part_points, graded)]
    common = reduce(math.gcd, [w for w in raw if w], 0) or 1
    return [w // common for w in raw]


def _marker(inp: LmsInput, weight: int, index: int = 0) -> str:
    if inp.input == "numerical":
        also = "".join(f"~%{number_text(round(100 * score, 5))}%{number_text(value)}:{number_text(tol)}"
                       f"#{cloze_answer_text(html.escape(feedback))}" for value, tol, score, feedback in inp.others)
        return f"{{{weight}:NUMERICAL:={number_text(inp.values[index])}:{number_text(inp.tolerances[index])}{also}}}"
    if inp.input == "choice":
        labels = [inline_html(label) for label in inp.labels]
        options = [("=" if i == inp.right else "") + cloze_answer_text(label) for i, label in enumerate(labels)]
        # a drop-down menu shows text only: options with math are radio buttons, which MathJax renders
        menu = "MULTICHOICE_V" if any("\\(" in label or "<" in label for label in labels) else "MULTICHOICE"
        return f"{{{weight}:{menu}:{'~'.join(options)}}}"
    return f"{{{weight}:SHORTANSWER:=*#{FREE_TEXT_FEEDBACK}}}"


def _boxes(inp: LmsInput, weight: int) -> str:
    """The Cloze markers of one part, laid out as its value is: a row for a vector, a
    table for a matrix."""
    if inp.input != "numerical" or not inp.shape:
        return _marker(inp, weight)
    if len(inp.shape) == 1:
        return "[ " + ", ".join(_marker(inp, weight, i) for i in range(inp.inputs)) + " ]"
    rows, cols = inp.shape
    cells = "".join("<tr>" + "".join(f"<td>{_marker(inp, weight, r * cols + c)}</td>" for c in range(cols)) + "</tr>"
                    for r in range(rows))
    return f'<table class="rob1-matrix">{cells}</table>'


def _file_elements(files: dict[str, bytes]) -> str:
    return "".join(f'<file name="{html.escape(name)}" path="/" encoding="base64">'
                   f"{base64.b64encode(data).decode('ascii')}</file>" for name, data in files.items())


def moodle_question(variant: Variant, draw: Callable | None = None, question: int | None = None) -> str:
    """One variant as a ``<question type="cloze">`` element (see the module docstring),
    or with ``question`` its exam question of that number alone (:func:`one_question`).
    ``draw`` turns a figure into PNG bytes (default: :func:`.lms.figure_png`). Its
    default grade is its points, so that a quiz of such questions adds up as the exam."""
    draw = draw or figure_png
    if question is not None:
        variant = one_question(variant, question)
    parts = list(variant.parts)
    inputs = [part_input(p) for p in parts]
    weights = dict(zip((p.key for p in parts), _weights(inputs, [p.points for p in parts])))
    by_key = dict(zip((p.key for p in parts), inputs))
    text_files: dict[str, bytes] = {}
    key_files: dict[str, bytes] = {}
    body = [f"<p><strong>{html.escape(variant.title)}</strong> ({points_text(variant.points)} points)</p>"]
    if variant.instructions:
        body.append(markdown_to_html(variant.instructions))
    feedback = []
    for q in variant.questions:
        body.append(f"<h4>Question {q.number}: {html.escape(q.template.title)} ({points_text(q.points)} points)</h4>")
        body.append(markdown_to_html(q.statement))
        body.append(figure_html(text_files, q, "statement", draw, src=_PLUGINFILE))
        items = []
        answers = []
        for p in q.parts:
            inp = by_key[p.key]
            unit = f" {html.escape(p.unit)}" if p.unit and inp.input == "numerical" else ""
            hint = ""
            if inp.input == "text":
                kind = KINDS[p.kind]
                hint = f" <small>(type {html.escape(kind.help)}{', in ' + html.escape(p.unit) if p.unit else ''})</small>"
            items.append(f"<li><strong>{p.key}</strong> ({points_text(p.points)}) {inline_html(p.prompt)}<br>"
                         f"{_boxes(inp, weights[p.key])}{unit}{hint}</li>")
            answers.append(f"<li><strong>{p.key}</strong>: "
                           f"{inline_html(expected_markdown(p.kind, p.expected, p.unit, p.options))}</li>")
        body.append("<ul>" + "".join(items) + "</ul>")
        steps = "".join(
            f"<li>{inline_html(s.title)}"
            + (": \\(" + html.escape(step_math(s), quote=False) + "\\)"
               if (s.formula or s.result) else "")
            + (f" <em>{inline_html(s.note)}</em>" if s.note else "") + "</li>"
            for s in q.steps)
        feedback.append(f"<h4>Question {q.number}</h4><ul>{''.join(answers)}</ul>"
                        + (f"<p><strong>Worked solution</strong></p><ol>{steps}</ol>" if steps else "")
                        + figure_html(key_files, q, "key", draw, src=_PLUGINFILE))
    body.append(f"<p><small>{html.escape(variant_tag(variant.exam_id, variant.seed, question))}</small></p>")
    name = f"{variant.exam_id} variant {variant.seed}" + (f" question {question}" if question is not None else "")
    ident = f"rob1-{variant.exam_id}-{variant.seed}" + (f"-q{question}" if question is not None else "")
    return (
        '  <question type="cloze">\n'
        f"    <name><text>{html.escape(name)}</text></name>\n"
        f'    <questiontext format="html"><text>{cdata("".join(body))}</text>{_file_elements(text_files)}'
        "</questiontext>\n"
        f'    <generalfeedback format="html"><text>{cdata("".join(feedback))}</text>{_file_elements(key_files)}'
        "</generalfeedback>\n"
        f"    <defaultgrade>{number_text(variant.points)}</defaultgrade>\n"
        "    <penalty>0</penalty>\n"
        "    <hidden>0</hidden>\n"
        f"    <idnumber>{html.escape(ident)}</idnumber>\n"
        "  </question>\n"
    )


def moodle_file(exam_id: str, title: str, questions: Sequence[str] | Mapping[int, Sequence[str]]) -> str:
    """The Moodle XML file of one exam's ``questions`` (each a :func:`moodle_question`):
    a list of whole variants in the category ``$course$/top/rob1/<exam_id>``, or, by
    exam question number, one category per exam question
    (``$course$/top/rob1/<exam_id>/question-<n>``, as R/exams does), each with that
    question of every variant."""
    groups = {None: list(questions)} if not isinstance(questions, Mapping) else dict(questions)
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n<quiz>\n']
    for number, items in groups.items():
        category = f"$course$/top/rob1/{exam_id}" + (f"/question-{number}" if number is not None else "")
        if number is None:
            info = (f"<p>{html.escape(title)}: {len(items)} variants generated by rob1. Add one random question "
                    "from this category to a quiz: each student gets one whole variant.</p>")
        else:
            info = (f"<p>{html.escape(title)}, question {number}: {len(items)} variants generated by rob1. Add one "
                    "random question from each question's category to a quiz, in order.</p>")
        out.append(
            '  <question type="category">\n'
            f"    <category><text>{html.escape(category)}</text></category>\n"
            f'    <info format="html"><text>{cdata(info)}</text></info>\n'
            "  </question>\n")
        out.extend(items)
    return "".join(out) + "</quiz>\n"


def moodle_xml(exam_id: str, title: str, variants: Sequence[Variant], draw: Callable | None = None) -> str:
    """The Moodle XML file of ``variants`` of one exam (:func:`moodle_file`). Import it
    in Moodle under Question bank > Import, format "Moodle XML format"."""
    return moodle_file(exam_id, title, [moodle_question(v, draw) for v in variants])
