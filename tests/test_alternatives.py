"""Parts that accept two honest readings (``alternatives:``), and the warnings of rob1
validate about prompts that leave a reading open (issue 15).

Through the command line: a class is generated from a bank whose exam holds
``control-single-link-torque``; the gravity torque of part b is accepted with either
sign (the negative one with its feedback), part c's link-only torque is a predicted
mistake, the key lists what else is accepted, and grading from the manifest's keys
gives what grading from the bank gives. Then the schema's checks, the verdicts, and
the validate warnings (sign, angle unit, a mistake the draws keep redrawing).
"""

from __future__ import annotations

import json
import shutil

import pytest
import yaml
from typer.testing import CliRunner

from grader.bank import Bank, SchemaError, template_variant
from grader.bank.readings import reading_warnings, sign_stated
from grader.cli import app
from grader.grading.grade import grade_part
from grader.paths import data_dir
from grader.validation import validate_bank

runner = CliRunner()
TEMPLATE = "control-single-link-torque"
EXAM = """id: torque-quiz
title: Torque quiz
questions:
  - template: control-single-link-torque
"""


def run(*args):
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def bank_with(tmp_path, templates, exam: str | None = None):
    """A bank with these templates of the bundled one (name -> text, or None: as bundled)."""
    root = tmp_path / "bank"
    (root / "templates").mkdir(parents=True)
    (root / "exams").mkdir()
    for name, text in templates.items():
        target = root / "templates" / f"{name}.yaml"
        if text is None:
            shutil.copy(data_dir("exercise_bank") / "templates" / f"{name}.yaml", target)
        else:
            target.write_text(text)
    if exam:
        (root / "exams" / "torque-quiz.yaml").write_text(exam)
    return root


def bundled_text(name: str) -> str:
    return (data_dir("exercise_bank") / "templates" / f"{name}.yaml").read_text()


# -- through the command line ------------------------------------------------------------

def test_both_readings_of_the_gravity_torque_are_graded_right(tmp_path):
    root = bank_with(tmp_path, {TEMPLATE: None}, EXAM)
    out = tmp_path / "out"
    code, _, stderr = run("generate", "torque-quiz", "--bank", root, "--out", out, "--variants", "1",
                          "--date", "2026-12-13")
    assert code == 0, stderr
    manifest = json.loads((out / "manifest.json").read_text())
    entry = manifest["variants"][0]
    seed, key = entry["seed"], entry["questions"][0]["key"]
    parts = {chr(ord("a") + i): p for i, p in enumerate(key["parts"])}
    g = parts["b"]["expected"]
    assert g > 0 and parts["b"]["alternatives"] == [[-g, parts["b"]["alternatives"][0][1], 1.0]]
    assert "alternatives" not in parts["c"]  # only a part that accepts other answers records them
    key_text = (out / entry["key"]).read_text()
    assert key_text.count("*Also accepted:*") == 1 and "torque gravity exerts on the link" in key_text
    assert "Also accepted" not in (out / entry["sheet"]).read_text()

    tau = parts["c"]["expected"]
    subs = tmp_path / "subs"
    subs.mkdir()
    rest = {f"1.{k}": repr(parts[k]["expected"]) for k in "ade"}
    answers = {"s-key": {"1.b": repr(g), "1.c": repr(tau), **rest},
               "s-other-sign": {"1.b": repr(-g), "1.c": repr(tau), **rest},
               "s-wrong": {"1.b": repr(2 * g), "1.c": repr(parts["c"]["mistakes"][0][0]), **rest}}
    for student, given in answers.items():
        (subs / f"{student}.yaml").write_text(yaml.safe_dump({"student": student, "exam": "torque-quiz",
                                                              "variant": seed, "answers": given}))
    for route in ([], ["--solve-again"]):  # from the manifest's keys, and solved again from the bank
        code, stdout, stderr = run("grade", "torque-quiz", subs, "--bank", root, "--manifest", out / "manifest.json",
                                   "--out", tmp_path / f"grades{len(route)}.csv", "--json", *route)
        assert code == 0, stderr
        report = json.loads(stdout)
        assert report["variants"]["from_keys"] == (0 if route else 1), report["variants"]
        graded = {s["student"]: {p["key"]: p for p in s["parts"]} for s in report["graded"]}
        right = graded["s-key"]["1.b"]
        assert right["correct"] and right["earned"] == right["points"] and right["message"] == "Correct."
        other = graded["s-other-sign"]["1.b"]
        assert other["correct"] and other["earned"] == other["points"] and other["mistake"] is None
        assert other["message"].startswith("Right, taking the torque gravity exerts on the link")
        wrong = graded["s-wrong"]
        assert not wrong["1.b"]["correct"] and wrong["1.b"]["earned"] == 0
        assert not wrong["1.c"]["correct"] and "torque on the link alone" in wrong["1.c"]["mistake"]


def test_show_lists_what_else_is_accepted():
    code, stdout, stderr = run("show", TEMPLATE, "--seed", "0", "--key")
    assert code == 0, stderr
    assert "also accepted: -9.365 N m (taking the torque gravity exerts on the link" in stdout
    code, stdout, _ = run("solve", TEMPLATE, "--seed", "0", "--json")
    parts = {p["key"]: p for p in json.loads(stdout)["parts"]}
    assert parts["b"]["alternatives"][0]["value"] == pytest.approx(-parts["b"]["expected"])
    assert parts["b"]["alternatives"][0]["score"] == 1.0 and "alternatives" not in parts["a"]


def test_validate_warns_about_an_unstated_sign_and_a_mistake_the_draws_keep_redrawing(tmp_path):
    # the prompt of part b as it was (no sign, no alternative), and the helix before its ranges were fixed
    old = bundled_text(TEMPLATE)
    start, end = old.index("  b:\n"), old.index("  c:\n")
    old = old[:start] + ('  b:\n    prompt: "The gravity torque at $q = {{ q_deg }}^\\\\circ$."\n    answer: g_q\n'
                         "    kind: number\n    unit: N m\n    points: 1\n") + old[end:]
    helix = (bundled_text("cartesian-helix-quintic")
             .replace("radius: {real: [0.08, 0.2], step: 0.02}", "radius: {real: [0.1, 0.3], step: 0.05}")
             .replace("pitch: {real: [0.2, 0.4], step: 0.05}", "pitch: {real: [0.05, 0.2], step: 0.05}"))
    root = bank_with(tmp_path, {TEMPLATE: old, "cartesian-helix-quintic": helix})
    code, stdout, stderr = run("validate", root, "--samples", "30", "--jobs", "1", "--json")
    assert code == 0, stderr  # warnings are not errors
    report = json.loads(stdout)
    assert report["ok"] and report["warnings"] == 2
    by_id = {t["id"]: t for t in report["templates"]}
    (sign,) = by_id[TEMPLATE]["warnings"]
    assert sign.startswith("part b: a torque or force whose prompt does not say who exerts it") and "alternatives:" in sign
    (share,) = by_id["cartesian-helix-quintic"]["warnings"]
    assert share.startswith("part a: predicted mistake 1 (L_flat) equals the key in ") and "do not make" in share
    code, stdout, stderr = run("validate", root, "--samples", "30", "--jobs", "1")
    assert code == 0 and "warning: part b: a torque or force" in stderr and "2 warning(s)" in stdout


def test_the_bundled_templates_read_this_way_are_warning_free(tmp_path):
    names = [TEMPLATE, "spline-via-points", "two-stage-transmission", "harmonic-drive-chain", "gray-code-multiturn",
             "cartesian-helix-quintic"]
    report = validate_bank(Bank(bank_with(tmp_path, dict.fromkeys(names))), samples=30, jobs=1)
    assert report.ok and {t.id: t.warnings for t in report.templates} == dict.fromkeys(names, [])


# -- the schema ---------------------------------------------------------------------------

@pytest.mark.parametrize("alternative, words", [
    ("{answer: -g_q, feedback: x, score: 0}", "parts.b.alternatives.0.score: expected a share of the points in (0, 1]"),
    ("{answer: -g_q}", "parts.b.alternatives.0: the field 'feedback' is missing"),
    ("{answer: -g_q, feedback: x, credit: 1}", "alternatives.0.credit: unknown field 'credit'; allowed fields are answer, feedback, score"),
    ("{answer: g_q, feedback: x}", "the alternative is the part's own answer"),
    ("{answer: -g_qq, feedback: x}", "parts.b.alternatives.0.answer"),
    ("{answer: -g_q, feedback: 'x {{ nope }}'}", "parts.b.alternatives.0.feedback: the text prints 'nope'"),
])
def test_the_schema_checks_alternatives(tmp_path, alternative, words):
    text = bundled_text(TEMPLATE)
    start = text.index("    alternatives:\n")
    end = text.index("  c:\n")
    broken = text[:start] + f"    alternatives:\n      - {alternative}\n" + text[end:]
    root = bank_with(tmp_path, {TEMPLATE: broken})
    with pytest.raises(SchemaError, match=None) as info:
        Bank(root).template(TEMPLATE)
    assert words in str(info.value) and f"{TEMPLATE}.yaml:" in str(info.value)


# -- verdicts -------------------------------------------------------------------------------

def test_a_partial_alternative_and_the_order_of_key_alternatives_and_mistakes():
    q = template_variant(Bank.bundled().template(TEMPLATE), 0)
    part = next(p for p in q.parts if p.label == "b")
    g = part.expected
    verdict, mistake = grade_part(part, f"{-g:.4g} N m")
    assert verdict.correct and verdict.score == 1 and mistake is None
    assert verdict.message.startswith("Right, taking the torque gravity exerts on the link")
    import dataclasses

    half = dataclasses.replace(part, alternatives=((-g, "with the sign of the torque gravity exerts.", 0.5),),
                               mistakes=((-g, "never shown: the alternative comes first"),))
    verdict, mistake = grade_part(half, f"{-g:.4g}")
    assert (verdict.correct, verdict.score, mistake) == (False, 0.5, None)
    assert verdict.message == "Partly right (50% of the points), with the sign of the torque gravity exerts."
    assert grade_part(half, f"{g:.4g}")[0].message != verdict.message  # the key is the key
    assert grade_part(half, "2*(3")[0].readable is False  # unreadable stays unreadable


def test_sign_heuristic_on_the_words_of_the_bank():
    # a torque needs its convention in the prompt; another quantity may have it in the statement
    assert not sign_stated("The gravity torque at $q$.", "The angle q is measured from the downward vertical.", "N m")
    assert sign_stated("The joint torques that keep the arm still.", "", "N m")
    assert sign_stated("The acceleration at $t = 0$.", "Speeds are positive counterclockwise.", "deg/s^2")
    assert not sign_stated("The acceleration at $t = 0$.", "position, velocity and acceleration continuous", "deg/s^2")
    assert sign_stated("The joint position at $t_1$.", "", "deg")
    # a part whose alternatives accept the other sign has said it
    template = Bank.bundled().template(TEMPLATE)
    assert reading_warnings(template, [template_variant(template, s) for s in range(3)]) == []


def test_a_mistake_equal_to_an_alternative_is_unfair_and_an_alternative_equal_to_the_key_is_named(tmp_path):
    text = bundled_text(TEMPLATE)
    at = text.index("  c:\n")
    # part b: a predicted mistake that is the accepted other reading (a student making it would be marked right)
    unfair = text[:at] + "    mistakes:\n      - answer: -g_q\n        feedback: the sign.\n" + text[at:]
    # and an alternative that is the key within the tolerance: the part cannot tell the two readings apart
    same = text.replace("      - answer: -g_q\n", "      - answer: g_q * 1.001\n", 1)
    report = validate_bank(Bank(bank_with(tmp_path, {TEMPLATE: unfair})), samples=5, jobs=1)
    (problem,) = report.templates[0].problems
    assert "part b: predicted mistake 1 (-g_q) equals alternative 1 (-g_q)" in problem
    (tmp_path / "bank").rename(tmp_path / "first")
    report = validate_bank(Bank(bank_with(tmp_path, {TEMPLATE: same})), samples=5, jobs=1)
    assert report.ok and report.templates[0].warnings == [
        "part b: alternative 1 (g_q * 1.001) equals the key (first at seed 0): the two readings agree there, so the "
        "part does not tell them apart"]
