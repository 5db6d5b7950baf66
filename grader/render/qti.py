r"""An IMS QTI 2.1 content package of exam variants (for Canvas, Blackboard, ILIAS and
other LMSs that import QTI 2.1): one assessment item per exam question of each variant
(the default of ``rob1 export``), or per whole variant.

The zip holds ``imsmanifest.xml`` (IMS Content Packaging 1.1, one resource of type
``imsqti_item_xmlv2p1`` per item), ``items/<id>.xml`` and the items' figures
(``items/images/<id>-q<n>-<name>.png``). In an item each part is asked as
:mod:`.lms` decides:

- a number, integer, vector or matrix: one ``textEntryInteraction`` of base type
  float per entry, right when ``equal`` with ``toleranceMode="absolute"`` and the
  tolerance of :func:`.lms.absolute_tolerance`, the unit written after the box;
- a choice or yes/no part: an ``inlineChoiceInteraction`` (its options as plain text);
- anything else: a ``textEntryInteraction`` of base type string that the response
  processing leaves out of the score (rob1 grades it).

``SCORE`` adds each right box's weight (the part's points shared over its boxes),
``MAXSCORE`` is the exam's points, free-text parts included (the LMS's score is then
at most the share it can grade). The worked solution and the expected answers are a
``modalFeedback`` shown after the attempt. Math is LaTeX between ``\( \)`` in the
text, for players with MathJax (a player without it shows the LaTeX source).
"""

from __future__ import annotations

import html
import io
import re
import zipfile
from collections.abc import Callable, Sequence

from grader.answers import expected_markdown
from grader.bank import Question, Variant
from grader.formatting import points as points_text

from .lms import (LmsInput, figure_html, figure_png, inline_html, markdown_to_html, number_text, one_question,
                  part_input, variant_tag)
from .steps import step_math

__all__ = ["QTI_NS", "item_identifier", "qti_item", "qti_manifest", "qti_package", "qti_zip"]

QTI_NS = "http://www.imsglobal.org/xsd/imsqti_v2p1"
CP_NS = "http://www.imsglobal.org/xsd/imscp_v1p1"
_XSI = "http://www.w3.org/2001/XMLSchema-instance"
_ZIP_DATE = (2020, 1, 1, 0, 0, 0)
"""every file in the zip has this time, so that the same variants give the same bytes"""


def item_identifier(exam_id: str, seed: int, question: int | None = None) -> str:
    """The item's identifier (an XML name: letters, digits, ``-``, ``_``, ``.``).

    >>> item_identifier("sample-midterm", 42), item_identifier("sample-midterm", 42, 3)
    ('rob1-sample-midterm-42', 'rob1-sample-midterm-42-q3')
    """
    return "rob1-" + re.sub(r"[^A-Za-z0-9_.-]", "_", exam_id) + f"-{seed}" + (f"-q{question}" if question else "")


def _xhtml(text: str) -> str:
    """markdown-it's HTML made XHTML that QTI's itemBody takes: void elements closed, no
    ``style`` attributes (QTI has none; table alignment is dropped)."""
    text = re.sub(r'\s+style="[^"]*"', "", text)
    return re.sub(r"<(br|hr|img)([^>]*?)\s*/?>", r"<\1\2/>", text)


def _plain(html_text: str) -> str:
    return html.escape(html.unescape(re.sub(r"<[^>]+>", "", html_text)), quote=False)


def _response_id(key: str, index: int | None = None) -> str:
    base = "R_" + re.sub(r"[^A-Za-z0-9]", "_", key)
    return base if index is None else f"{base}_{index + 1}"


def _declarations(inp: LmsInput) -> list[str]:
    if inp.input == "numerical":
        return [f'<responseDeclaration identifier="{_response_id(inp.key, i)}" cardinality="single" baseType="float">'
                f"<correctResponse><value>{number_text(v)}</value></correctResponse></responseDeclaration>"
                for i, v in enumerate(inp.values)]
    if inp.input == "choice":
        return [f'<responseDeclaration identifier="{_response_id(inp.key)}" cardinality="single" baseType="identifier">'
                f"<correctResponse><value>C{inp.right + 1}</value></correctResponse></responseDeclaration>"]
    return [f'<responseDeclaration identifier="{_response_id(inp.key)}" cardinality="single" baseType="string"/>']


def _add(weight: float) -> str:
    return ('<setOutcomeValue identifier="SCORE"><sum><variable identifier="SCORE"/>'
            f'<baseValue baseType="float">{number_text(weight)}</baseValue></sum></setOutcomeValue>')


def _processing(inp: LmsInput, points: float) -> list[str]:
    if inp.input == "numerical":
        weight = points / inp.inputs
        out = []
        for i, tol in enumerate(inp.tolerances):
            rid = _response_id(inp.key, i)
            also = "".join(  # the other honest readings of a number part, with their share of the points
                f'<responseElseIf><equal toleranceMode="absolute" tolerance="{number_text(t)} {number_text(t)}">'
                f'<variable identifier="{rid}"/><baseValue baseType="float">{number_text(value)}</baseValue></equal>'
                f"{_add(weight * score)}</responseElseIf>" for value, t, score, _ in inp.others)
            out.append(f'<responseCondition><responseIf><equal toleranceMode="absolute" '
                       f'tolerance="{number_text(tol)} {number_text(tol)}"><variable identifier="{rid}"/>'
                       f'<correct identifier="{rid}"/></equal>{_add(weight)}</responseIf>{also}</responseCondition>')
        return out
    if inp.input == "choice":
        rid = _response_id(inp.key)
        return [f'<responseCondition><responseIf><match><variable identifier="{rid}"/><correct identifier="{rid}"/>'
                f"</match>{_add(points)}</responseIf></responseCondition>"]
    return []


def _interactions(inp: LmsInput) -> str:
    if inp.input == "numerical":
        boxes = [f'<textEntryInteraction responseIdentifier="{_response_id(inp.key, i)}" expectedLength="12"/>'
                 for i in range(inp.inputs)]
        if len(inp.shape) == 2:
            rows, cols = inp.shape
            cells = "".join("<tr>" + "".join(f"<td>{boxes[r * cols + c]}</td>" for c in range(cols)) + "</tr>"
                            for r in range(rows))
            return f"<table><tbody>{cells}</tbody></table>"
        return ("[ " + ", ".join(boxes) + " ]") if inp.shape else boxes[0]
    if inp.input == "choice":
        options = "".join(f'<inlineChoice identifier="C{i + 1}">{_plain(inline_html(label))}</inlineChoice>'
                          for i, label in enumerate(inp.labels))
        return f'<inlineChoiceInteraction responseIdentifier="{_response_id(inp.key)}" shuffle="false">{options}' \
               "</inlineChoiceInteraction>"
    return f'<textEntryInteraction responseIdentifier="{_response_id(inp.key)}" expectedLength="40"/>'


def qti_item(variant: Variant, draw: Callable | None = None,
             question: int | None = None) -> tuple[str, dict[str, bytes]]:
    """One variant as a QTI 2.1 ``assessmentItem`` (the XML text), or with ``question``
    its exam question of that number alone, and its figures' files by their path beside
    the item (see the module docstring)."""
    draw = draw or figure_png
    ident = item_identifier(variant.exam_id, variant.seed, question)
    if question is not None:
        variant = one_question(variant, question)
    files: dict[str, bytes] = {}
    declarations, processing, body, feedback = [], [], [], []
    body.append(f"<p><strong>{html.escape(variant.title)}</strong> ({points_text(variant.points)} points)</p>")
    if variant.instructions:
        body.append(_xhtml(markdown_to_html(variant.instructions)))
    for q in variant.questions:
        body.append(f"<h4>Question {q.number}: {html.escape(q.template.title)} ({points_text(q.points)} points)</h4>")
        body.append(_xhtml(markdown_to_html(q.statement)))
        body.append(figure_html(files, q, "statement", draw, src="{name}", prefix=f"images/{ident}-", xhtml=True))
        items, answers = [], []
        for p in q.parts:
            inp = part_input(p)
            declarations += _declarations(inp)
            processing += _processing(inp, p.points)
            unit = f" {html.escape(p.unit)}" if p.unit and inp.input == "numerical" else ""
            note = " <em>(graded by your instructor)</em>" if inp.input == "text" else ""
            items.append(f"<li><strong>{p.key}</strong> ({points_text(p.points)}) {_xhtml(inline_html(p.prompt))}"
                         f"<br/>{_interactions(inp)}{unit}{note}</li>")
            answers.append(f"<li><strong>{p.key}</strong>: "
                           f"{_xhtml(inline_html(expected_markdown(p.kind, p.expected, p.unit, p.options)))}</li>")
        body.append("<ul>" + "".join(items) + "</ul>")
        steps = "".join(f"<li>{_xhtml(inline_html(s.title))}"
                        + (": \\(" + html.escape(step_math(s), quote=False) + "\\)"
                           if (s.formula or s.result) else "")
                        + (f" <em>{_xhtml(inline_html(s.note))}</em>" if s.note else "") + "</li>" for s in q.steps)
        feedback.append(f"<h4>Question {q.number}</h4><ul>{''.join(answers)}</ul>"
                        + (f"<p><strong>Worked solution</strong></p><ol>{steps}</ol>" if steps else "")
                        + figure_html(files, q, "key", draw, src="{name}", prefix=f"images/{ident}-", xhtml=True))
    processing.append('<setOutcomeValue identifier="FEEDBACK"><baseValue baseType="identifier">SOLUTION</baseValue>'
                      "</setOutcomeValue>")
    title = html.escape(f"{variant.title} (variant {variant.seed}"
                        + (f", question {question})" if question is not None else ")"), quote=True)
    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<assessmentItem xmlns="{QTI_NS}" xmlns:xsi="{_XSI}" '
        f'xsi:schemaLocation="{QTI_NS} http://www.imsglobal.org/xsd/qti/qtiv2p1/imsqti_v2p1p2.xsd" '
        f'identifier="{ident}" title="{title}" adaptive="false" timeDependent="false">\n'
        + "\n".join(declarations) + "\n"
        '<outcomeDeclaration identifier="SCORE" cardinality="single" baseType="float">'
        "<defaultValue><value>0</value></defaultValue></outcomeDeclaration>\n"
        '<outcomeDeclaration identifier="MAXSCORE" cardinality="single" baseType="float">'
        f"<defaultValue><value>{number_text(variant.points)}</value></defaultValue></outcomeDeclaration>\n"
        '<outcomeDeclaration identifier="FEEDBACK" cardinality="single" baseType="identifier"/>\n'
        f"<itemBody>{''.join(body)}"
        f"<p><small>{html.escape(variant_tag(variant.exam_id, variant.seed, question))}</small></p>"
        "</itemBody>\n"
        f"<responseProcessing>{''.join(processing)}</responseProcessing>\n"
        f'<modalFeedback outcomeIdentifier="FEEDBACK" identifier="SOLUTION" showHide="show" title="Solution">'
        f"<div>{''.join(feedback)}</div></modalFeedback>\n"
        "</assessmentItem>\n"
    )
    return text, files


def qti_manifest(exam_id: str, title: str, items: Sequence[tuple[str, Sequence[str]]]) -> str:
    """The package's ``imsmanifest.xml``: one item resource per ``(identifier, files)``,
    the item's own file first."""
    resources = "".join(
        f'<resource identifier="res-{ident}" type="imsqti_item_xmlv2p1" href="items/{ident}.xml">'
        + "".join(f'<file href="{html.escape(f)}"/>' for f in files) + "</resource>"
        for ident, files in items)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<manifest xmlns="{CP_NS}" xmlns:xsi="{_XSI}" '
        f'xsi:schemaLocation="{CP_NS} http://www.imsglobal.org/xsd/imscp_v1p1.xsd" '
        f'identifier="{item_identifier(exam_id, 0)[:-2]}-package">'
        f"<metadata><schema>QTIv2.1 Package</schema><schemaversion>1.0.0</schemaversion></metadata>"
        f"<organizations/><resources>{resources}</resources></manifest>\n"
    )


def qti_package(exam_id: str, title: str, variants: Sequence[Variant], draw: Callable | None = None) -> bytes:
    """The zip of a QTI 2.1 content package of ``variants`` (see the module docstring),
    the same bytes for the same variants."""
    return qti_zip(exam_id, title, [(item_identifier(v.exam_id, v.seed), *qti_item(v, draw)) for v in variants])


def qti_zip(exam_id: str, title: str, items: Sequence[tuple[str, str, dict[str, bytes]]]) -> bytes:
    """The package of ``items``, each ``(identifier, item XML, its files)`` as
    :func:`item_identifier` and :func:`qti_item` give them."""
    buf = io.BytesIO()
    listed = []
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        def put(name: str, data: bytes) -> None:
            info = zipfile.ZipInfo(name, _ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)

        for ident, text, files in items:
            put(f"items/{ident}.xml", text.encode("utf-8"))
            for name, data in files.items():
                put(f"items/{name}", data)
            listed.append((ident, [f"items/{ident}.xml", *(f"items/{n}" for n in files)]))
        put("imsmanifest.xml", qti_manifest(exam_id, title, listed).encode("utf-8"))
    return buf.getvalue()
