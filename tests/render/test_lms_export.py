"""The LMS exports (grader/render/lms.py, moodle.py, qti.py): tolerances, escaping,
Moodle XML checked against what Moodle's import requires, and QTI 2.1 packages
validated against the published IMS schemas (tests/schemas/README.md)."""

from __future__ import annotations

import base64
import dataclasses
import html
import io
import re
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

from grader.bank import Part
from grader.render.lms import absolute_tolerance, lms_layout, markdown_to_html, number_text, part_input
from grader.render.moodle import cloze_answer_text, moodle_xml, variant_tag
from grader.render.qti import qti_item, qti_package
from moodle_cloze import cloze_subquestions

SCHEMAS = Path(__file__).resolve().parent.parent / "schemas" / "qti21"
FIXTURE_EXAM = Path(__file__).resolve().parent.parent / "fixtures" / "lms" / "lms-quiz.yaml"


@pytest.fixture(scope="module")
def fixture_variants(bank):
    from grader.bank.schema import parse_exam

    exam = bank.exam(str(FIXTURE_EXAM))
    return exam, [bank.variant(exam, seed) for seed in (11, 12)]


@pytest.fixture(scope="module")
def midterm_variant(bank):
    return bank.variant(bank.exam("sample-midterm"), 3)


def _no_figure(figure) -> bytes:
    return b"\x89PNG\r\n\x1a\n" + figure.name.encode()


# -- tolerances and what each part becomes ------------------------------------------------------------

@pytest.mark.parametrize("kind, expected, options, tolerance", [
    ("number", 2.0, {}, 0.01),                            # default rtol 0.5 %
    ("number", -400.0, {"rtol": 0.01}, 4.0),
    ("number", 3.0, {"rtol": 0, "atol": 0.05}, 0.05),
    ("number", 0.0, {}, 0.0),                             # rtol of zero is zero: Moodle needs the exact 0
    ("number", 123.456, {"sigfigs": 3}, 0.5),
    ("integer", 4096, {}, 0.0),
    ("vector", 0.0, {}, 1e-9),                            # the vector kind's own atol
])
def test_absolute_tolerance_is_the_parts_rule(kind, expected, options, tolerance):
    assert absolute_tolerance(kind, expected, options) == pytest.approx(tolerance)


def test_tolerance_agrees_with_rob1_at_the_edges(bank):
    """An answer just inside Moodle's tolerance is right for rob1 too; just outside, wrong."""
    from grader.answers import grade_answer

    for expected, options in ((0.0015339807878856412, {}), (254.3, {"rtol": 0.02}), (-7.25, {"atol": 0.1, "rtol": 0})):
        tol = absolute_tolerance("number", expected, options)
        assert grade_answer("number", expected, repr(expected + 0.98 * tol), **options).correct
        assert not grade_answer("number", expected, repr(expected + 1.05 * tol), **options).correct


def test_what_each_kind_becomes():
    def part(kind, expected, **options):
        return Part("1.a", "a", "", kind, expected, 1.0, options=options)

    assert part_input(part("matrix", [[1.0, 2.0], [3.0, 4.0]])).values == (1.0, 2.0, 3.0, 4.0)
    assert part_input(part("vector", [1.0, 2.0], up_to_scale=True)).input == "text"  # no LMS grades a direction
    assert part_input(part("vector", [float("nan"), 1.0])).input == "text"
    assert part_input(part("matrix", [[0.0] * 7] * 7)).input == "text"  # more boxes than anyone types
    assert part_input(part("choice", "b", choices=["up", "down"])).right == 1
    for kind in ("expression", "symbolic_matrix", "set", "vector_set", "subspace", "rotation"):
        assert part_input(part(kind, "x")).input == "text"


def test_markdown_to_html_keeps_math_out_of_markdown_and_escapes_it():
    text = markdown_to_html("Let $a_1 < b_2$ and $$x^{2}_{*}$$ with *emphasis* & <script>")
    assert r"\(a_1 &lt; b_2\)" in text and r"\[x^{2}_{*}\]" in text
    assert "<em>emphasis</em>" in text and "<script>" not in text and "&amp;" in text


def test_cloze_answer_text_is_read_back_whole_by_moodle():
    label = r'a) \(\{x \mid x^{2} = 1\}\) #1 ~ "q" / done'
    marker = "{1:MULTICHOICE:=" + cloze_answer_text(label) + "~b) other}"
    (sub,) = cloze_subquestions(marker)
    assert [a["answer"] for a in sub["alternatives"]] == [label, "b) other"]
    assert [a["fraction"] for a in sub["alternatives"]] == [1.0, 0.0]


def test_choices_with_math_are_radio_buttons():
    from grader.render.moodle import moodle_question

    math = Part("1.a", "a", "", "choice", "a", 1.0, options={"choices": ["$x_S$", "$y_S$"]})
    words = Part("1.b", "b", "", "boolean", True, 1.0)
    text = moodle_question(_one_question_variant(math, words))
    assert "{1:MULTICHOICE_V:=a) &#92;(x_S&#92;)~b) &#92;(y_S&#92;)}" in text
    assert "{1:MULTICHOICE:=yes~no}" in text


def _one_question_variant(*parts):
    from types import SimpleNamespace

    from grader.bank import Question, Variant

    template = SimpleNamespace(title="T", id="t")
    return Variant("quiz", "Quiz", 1, (Question(1, template, {}, "A statement.", parts, ()),))


def test_a_number_part_s_other_reading_is_accepted_by_the_lms_too(schemas):
    """A part with an alternative answer (the other honest reading: issue 15) gives the
    LMS the same choice: a second NUMERICAL answer with its share of the points and its
    feedback in Moodle, a responseElseIf in QTI."""
    key = Part("1.a", "a", "", "number", 9.365, 2.0)
    key = dataclasses.replace(key, alternatives=((-9.365, "the torque gravity exerts", 1.0), (4.0, "half", 0.5)))
    variant = _one_question_variant(key)
    [sub] = cloze_subquestions(ElementTree.fromstring(moodle_xml("quiz", "Quiz", [variant])).findall(
        "question")[1].findtext("questiontext/text"))
    assert [(float(a["answer"]), a["fraction"]) for a in sub["alternatives"]] == [(9.365, 1.0), (-9.365, 1.0),
                                                                                (4.0, 0.5)]
    assert "the torque gravity exerts" in sub["alternatives"][1]["feedback"]
    lxml, qti, _ = schemas
    text = qti_item(variant, draw=_no_figure)[0]
    assert _valid(qti, lxml, text.encode())
    item = ElementTree.fromstring(text.encode())
    rid = next(d.get("identifier") for d in item.iter("{http://www.imsglobal.org/xsd/imsqti_v2p1}responseDeclaration"))
    assert [qti_score(item, {rid: x}) for x in ("9.365", "-9.365", "4", "1")] == [2.0, 2.0, 1.0, 0.0]


# -- Moodle XML -----------------------------------------------------------------------------------

def check_moodle_xml(text: str, variants) -> list[list[dict]]:
    """What Moodle's "Moodle XML format" import requires of a file of Cloze questions
    (docs.moodle.org/en/Moodle_XML_format, /Embedded_Answers_(Cloze)_question_type),
    checked; the subquestions of each question as Moodle's importer reads them."""
    root = ElementTree.fromstring(text.encode("utf-8"))
    assert root.tag == "quiz"
    questions = root.findall("question")
    assert questions[0].get("type") == "category"
    assert questions[0].findtext("category/text").startswith("$course$/top/rob1/")
    clozes = questions[1:]
    assert [q.get("type") for q in clozes] == ["cloze"] * len(variants)
    names, ids, parsed = set(), set(), []
    for q, v in zip(clozes, variants):
        assert q.findtext("name/text") and q.findtext("name/text") not in names
        names.add(q.findtext("name/text"))
        assert q.findtext("idnumber") not in ids
        ids.add(q.findtext("idnumber"))
        body = q.find("questiontext")
        assert body.get("format") == "html"
        text_html = body.findtext("text")
        assert variant_tag(v.exam_id, v.seed) in text_html
        for where in (body, q.find("generalfeedback")):
            files = {f.get("name"): f for f in where.findall("file")}
            for f in files.values():
                assert f.get("path") == "/" and f.get("encoding") == "base64"
                assert base64.b64decode(f.text, validate=True).startswith(b"\x89PNG")
            assert set(re.findall(r"@@PLUGINFILE@@/([^\"]+)", where.findtext("text"))) == set(files)
        subs = cloze_subquestions(text_html)
        layout = lms_layout(v)
        assert len(subs) == sum(p["inputs"] for p in layout)
        assert any(s["weight"] > 0 for s in subs)  # Moodle divides by the sum of the weights
        boxes = iter(subs)
        for part, box in zip(v.parts, layout):
            for i in range(box["inputs"]):
                sub = next(boxes)
                alternatives = sub["alternatives"]
                right = 1 + sum(score == 1 for _, _, score in part.alternatives)  # the key, and full-credit readings
                assert sum(a["fraction"] == 1.0 for a in alternatives) == right, part.key
                if box["input"] == "numerical":
                    assert sub["type"] == "numerical" and alternatives[0]["tolerance"] is not None
                    assert float(alternatives[0]["answer"]) == pytest.approx(part_input(part).values[i], rel=1e-9)
                elif box["input"] == "choice":
                    assert sub["type"] == "multichoice" and len(alternatives) >= 2
                else:
                    assert (sub["type"], sub["weight"], alternatives[0]["answer"]) == ("shortanswer", 0, "*")
        parsed.append(subs)
    return parsed


def test_moodle_xml_of_a_bundled_exam_is_what_moodle_imports(midterm_variant):
    text = moodle_xml("sample-midterm", "Midterm", [midterm_variant])
    (subs,) = check_moodle_xml(text, [midterm_variant])
    assert [s["type"] for s in subs] == ["numerical"] * 24
    integer = subs[3]["alternatives"][0]  # 1.d, an integer: exact
    assert integer["tolerance"] == 0.0


def test_moodle_xml_of_every_answer_form_with_figures_and_hostile_text(fixture_variants):
    exam, variants = fixture_variants
    hostile = [dataclasses.replace(v, title='A "title" with ]]> & <tags>') for v in variants]
    text = moodle_xml(exam.id, 'Quiz ]]> "x"', hostile)
    subs = check_moodle_xml(text, hostile)
    assert "with ]]&gt; &amp; &lt;tags&gt;" in text  # escaped inside CDATA: no CDATA end in the text
    assert {s["type"] for s in subs[0]} == {"numerical", "multichoice", "shortanswer"}
    assert "@@PLUGINFILE@@/q4-arm.png" in text  # the statics question's arm, inside the file
    inputs = [(box["key"], box["input"], box["inputs"]) for box in lms_layout(variants[0])]
    assert inputs[4:] == [("2.a", "numerical", 3), ("2.b", "numerical", 1), ("2.c", "choice", 1),
                          ("2.d", "numerical", 3), ("3.a", "text", 1), ("3.b", "numerical", 1), ("3.c", "text", 1),
                          ("3.d", "text", 1), ("3.e", "choice", 1), ("4.a", "numerical", 4), ("4.b", "numerical", 2),
                          ("4.c", "numerical", 2), ("4.d", "text", 1)]  # 4.d: a direction, right up to scale


# -- QTI 2.1 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def schemas():
    lxml = pytest.importorskip("lxml.etree")

    class Local(lxml.Resolver):
        def resolve(self, url, pubid, context):
            if url.endswith("/xml.xsd"):  # the W3C xml namespace, which the schemas name by URL
                return self.resolve_filename(str(SCHEMAS / "xsd" / "xml.xsd"), context)
            return None

    def load(name):
        parser = lxml.XMLParser(no_network=True)
        parser.resolvers.add(Local())
        return lxml.XMLSchema(lxml.parse(str(SCHEMAS / name), parser))

    return lxml, load("imsqti_v2p1p2.xsd"), load("imscp_v1p1.xsd")


def _valid(schema, lxml, data: bytes) -> bool:
    ok = schema.validate(lxml.fromstring(data))
    assert ok, "\n".join(f"{e.line}: {e.message}" for e in list(schema.error_log)[:5])
    return ok


def test_qti_package_validates_against_the_ims_schemas(schemas, fixture_variants, midterm_variant):
    lxml, qti, cp = schemas
    exam, variants = fixture_variants
    data = qti_package(exam.id, exam.title, [*variants, midterm_variant])
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        names = z.namelist()
        assert _valid(cp, lxml, z.read("imsmanifest.xml"))
        items = [n for n in names if n.endswith(".xml") and n != "imsmanifest.xml"]
        assert len(items) == 3
        for n in items:
            assert _valid(qti, lxml, z.read(n))
        manifest = z.read("imsmanifest.xml").decode()
        for n in names:  # every file is listed, and every listed file is there
            if n != "imsmanifest.xml":
                assert f'href="{n}"' in manifest
        assert any(n.endswith("-q4-arm.png") for n in names)
    assert qti_package(exam.id, exam.title, variants, draw=_no_figure) == \
        qti_package(exam.id, exam.title, variants, draw=_no_figure)  # the same bytes


def test_qti_schema_check_is_real(schemas, fixture_variants):
    """A broken item fails the same validation (the test above can fail)."""
    lxml, qti, _ = schemas
    text, _ = qti_item(fixture_variants[1][0], draw=_no_figure)
    broken = text.replace("<itemBody>", "<itemBody><blink>no</blink>", 1)
    assert not qti.validate(lxml.fromstring(broken.encode()))
    unnamed = text.replace(' identifier="R_1_a_1"', "", 1)  # a responseDeclaration must have its identifier
    assert not qti.validate(lxml.fromstring(unnamed.encode()))


def test_qti_scores_numbers_with_the_absolute_tolerance(fixture_variants):
    text, _ = qti_item(fixture_variants[1][0], draw=_no_figure)
    part = fixture_variants[1][0].part("1.a")
    tol = part_input(part).tolerances[0]
    assert f'<equal toleranceMode="absolute" tolerance="{number_text(tol)} {number_text(tol)}">' in text
    root = ElementTree.fromstring(text.encode())
    ns = {"q": "http://www.imsglobal.org/xsd/imsqti_v2p1"}
    maximum = root.find("q:outcomeDeclaration[@identifier='MAXSCORE']/q:defaultValue/q:value", ns).text
    assert float(maximum) == fixture_variants[1][0].points


def qti_score(item: ElementTree.Element, responses: dict[str, str]) -> float:
    """SCORE after the item's responseProcessing on ``responses`` (by identifier), for
    the QTI operators rob1 writes: responseCondition/responseIf, equal with an absolute
    tolerance, match, sum, variable, correct, baseValue, setOutcomeValue."""
    q = "{http://www.imsglobal.org/xsd/imsqti_v2p1}"
    correct = {d.get("identifier"): d.findtext(f"{q}correctResponse/{q}value") for d in item.iter(f"{q}responseDeclaration")}
    outcomes = {"SCORE": 0.0}

    def value(e):
        tag = e.tag.removeprefix(q)
        if tag == "variable":
            return outcomes.get(e.get("identifier"), responses.get(e.get("identifier")))
        if tag == "correct":
            return correct[e.get("identifier")]
        if tag == "baseValue":
            return e.text
        if tag == "sum":
            return sum(float(value(c)) for c in e)
        if tag == "equal":
            a, b = (value(c) for c in e)
            low, high = (float(t) for t in e.get("tolerance").split())
            return a is not None and float(b) - low <= float(a) <= float(b) + high
        if tag == "match":
            a, b = (value(c) for c in e)
            return a is not None and a == b
        raise AssertionError(f"operator {tag} is not read here")

    for rule in item.find(f"{q}responseProcessing"):
        if rule.tag == f"{q}responseCondition":
            for branch in rule:  # responseIf, then each responseElseIf: the first that holds
                condition, *actions = list(branch)
                if value(condition):
                    for action in actions:
                        outcomes[action.get("identifier")] = value(action[0])
                    break
        else:
            outcomes[rule.get("identifier")] = value(rule[0])
    return outcomes["SCORE"]


def test_qti_response_processing_scores_what_an_lms_can_grade(fixture_variants):
    variant = fixture_variants[1][0]
    item = ElementTree.fromstring(qti_item(variant, draw=_no_figure)[0].encode())
    q = "{http://www.imsglobal.org/xsd/imsqti_v2p1}"
    right = {d.get("identifier"): d.findtext(f"{q}correctResponse/{q}value") for d in item.iter(f"{q}responseDeclaration")}
    right = {k: v for k, v in right.items() if v is not None}
    gradable = sum(p.points for p in variant.parts if part_input(p).input != "text")
    assert qti_score(item, right) == pytest.approx(gradable)
    assert qti_score(item, {}) == 0.0  # nothing answered: nothing scored
    a = part_input(variant.part("1.a"))
    near = {**right, "R_1_a_1": repr(a.values[0] + 0.5 * a.tolerances[0])}
    far = {**right, "R_1_a_1": repr(a.values[0] + 2 * a.tolerances[0])}
    assert qti_score(item, near) == pytest.approx(gradable)
    assert qti_score(item, far) == pytest.approx(gradable - variant.part("1.a").points)
    wrong_choice = {**right, "R_2_c": "C1" if right["R_2_c"] != "C1" else "C2"}
    assert qti_score(item, wrong_choice) == pytest.approx(gradable - variant.part("2.c").points)
