"""Answers typed as real classes type them, graded through the whole path (issue 10):
generated exams -> submission files -> ``rob1 grade`` -> gradebook CSV, JSON report
and feedback files.

The four bundled exams are generated through the command line (a fixed secret, so
the variants and every text below are the same on every run). For each variant and
each habit of :mod:`typed_forms` (``tests/corpus/typed_forms.py``) one submission
file answers every part the habit applies to, in that habit; then the whole folder is
graded at once. Every RIGHT form must earn the part's full points; every WRONG form
none (graded wrong, or refused as unreadable with the reason).
"""

from __future__ import annotations

import csv
import json
import re
import sys
import warnings
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import pytest
from typer.testing import CliRunner

from grader.bank import Bank
from grader.cli import app

sys.path.insert(0, str(Path(__file__).parent / "corpus"))
import typed_forms as tf  # noqa: E402  (tests/corpus is not a package: tests/answers has a module named corpus)

runner = CliRunner()

SECRET = "7c1f0e8a5b2d4c6e9f1a3b5c7d9e0f2a"
UNITS_EXAM = "corpus-units"
VARIANTS = {"sample-midterm": 1, "motion-midterm": 1, "sample-final": 1, "practice-set": 1, UNITS_EXAM: 1}
# every unit the bank's templates ask in (issue 10): each must be met by RIGHT and WRONG forms; the
# four exams meet most of them, and an exam of one template per remaining unit the rest
BANK_UNITS = {p.unit for t in Bank.bundled().templates.values() for p in t.parts if p.unit}
KINDS = {"number", "integer", "vector", "matrix", "set", "expression"}

# RIGHT forms the answer engine does not read right yet: kept out of the asserted corpus
# (they are still written and graded) until the engine is fixed; then remove the entry.
# Each entry: the habit, a regular expression the typed text matches, and what rob1 says.
# Empty: the five found when the corpus was built (sec², RPM, thin-space digit groups,
# ^T and ' transposes) are read now.
KNOWN_MISREADINGS: list[dict[str, str]] = [
]


def _known(habit: str, text: str) -> dict | None:
    return next((k for k in KNOWN_MISREADINGS if k["habit"] == habit and re.search(k["text"], text)), None)


@dataclass(frozen=True)
class Entry:
    exam: str
    student: str
    part: tf.PartInfo
    typed: tf.Typed | None
    """None for a filler answer (the plain right one) that is not part of the corpus"""
    filler: str = ""


def run(*args: str):
    result = runner.invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


def parts_of(bank: Bank, entry: dict, ordinal: int) -> tuple[list[tf.PartInfo], dict[str, str]]:
    """The parts of a manifest entry (options from the bank's templates), and the carry
    links: dependent part key -> key of the part it builds on."""
    parts, carry = [], {}
    for q in entry["questions"]:
        specs = {s.key: s for s in bank.templates[q["template"]].parts}
        for p in q["parts"]:
            spec = specs[p["key"].split(".", 1)[1]]
            parts.append(tf.PartInfo(p["key"], p["kind"], p["expected"], p.get("unit", ""),
                                     dict(spec.options or {}), q["template"], ordinal))
            if spec.carry is not None:
                carry[p["key"]] = f"{q['number']}.{spec.carry.source}"
    return parts, carry


def submissions_for(exam: str, entry: dict, parts: list[tf.PartInfo], carry: dict[str, str]
                    ) -> list[tuple[str, dict, list[Entry]]]:
    """One submission per habit for this variant: (student, answers, corpus entries)."""
    out = []
    forms = {p.key: (tf.right_forms(p), tf.wrong_forms(p)) for p in parts}
    habits = [(h, 0) for h in tf.RIGHT] + [(h, 1) for h in tf.WRONG]
    for index, (habit, side) in enumerate(habits):
        student = f"{entry['name']}.{habit}"
        typed = {k: f[side].get(habit) for k, f in forms.items()}
        typed = {k: t for k, t in typed.items() if t is not None}
        if not typed:
            continue
        answers = {p.key: "" for p in parts}
        entries = []
        if side == 1:
            # a wrong answer to a part that a later part builds on would carry forward (and a later
            # part consistent with it earn points): answer the earlier part right, or leave the later one out
            for dependent, source in carry.items():
                if dependent in typed and source in typed:
                    if index % 2:
                        del typed[dependent]
                    else:
                        del typed[source]
            for dependent, source in carry.items():
                if dependent in typed and source not in typed and not answers[source]:
                    filler = tf.plain_right(next(p for p in parts if p.key == source))
                    if filler is not None:
                        answers[source] = filler
                        entries.append(Entry(exam, student, next(p for p in parts if p.key == source), None, filler))
        for p in parts:
            if p.key in typed:
                answers[p.key] = typed[p.key].text
                entries.append(Entry(exam, student, p, typed[p.key]))
        out.append((student, {"student": student, "exam": exam, "variant": entry["seed"], "answers": answers}, entries))
    return out


def write_submission(path: Path, sub: dict) -> None:
    """YAML with every answer a double-quoted string (JSON's quoting is YAML's), so that
    Unicode, backslashes and line breaks reach rob1 exactly as typed (checked in the report)."""
    lines = [f"student: {json.dumps(sub['student'])}", f"exam: {sub['exam']}", f"variant: {sub['variant']}", "answers:"]
    lines += [f"  {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)}" for k, v in sub["answers"].items()]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


@dataclass
class ExamRun:
    exam: str
    folder: Path
    entries: list[Entry]
    report: dict
    book: dict[str, dict[str, str]]
    feedback: Path
    units: set[str]


def write_units_exam(bank: Bank, path: Path) -> Path:
    """An exam of one template (the first by id) for each unit of the bank that no
    template of the bundled exams' fixed questions asks in, so the corpus meets every unit."""
    covered: set[str] = set()
    for exam in bank.exams.values():
        for q in exam.questions:
            if q.template:
                covered |= {p.unit for p in bank.template(q.template).parts if p.unit}
    chosen = []
    for unit in sorted(BANK_UNITS - covered):
        if unit in covered:
            continue
        template = min((t for t in bank.templates.values() if unit in {p.unit for p in t.parts}), key=lambda t: t.id)
        chosen.append(template.id)
        covered |= {p.unit for p in template.parts if p.unit}
    path.write_text(f"id: {UNITS_EXAM}\ntitle: One question per unit\nquestions:\n"
                    + "".join(f"  - template: {t}\n" for t in chosen), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def graded(tmp_path_factory) -> dict[str, ExamRun]:
    root = tmp_path_factory.mktemp("typed")
    secret = root / "corpus.secret"
    secret.write_text(SECRET + "\n")
    bank = Bank.bundled()
    runs = {}
    units_exam = write_units_exam(bank, root / f"{UNITS_EXAM}.yaml")
    for exam, n in VARIANTS.items():
        out = root / exam
        ref = str(units_exam) if exam == UNITS_EXAM else exam  # what generate and grade are given
        # a fixed secret: the same variants, hence the same typed texts, on every run
        code, _, stderr = run("generate", ref, "--variants", str(n), "--out", str(out), "--secret-file", str(secret),
                              "--date", "2027-01-20")
        assert code == 0, stderr
        manifest = json.loads((out / "manifest.json").read_text())
        subs = out / "submissions-typed"
        subs.mkdir()
        entries, units = [], set()
        for ordinal, variant in enumerate(manifest["variants"]):
            parts, carry = parts_of(bank, variant, ordinal)
            units |= {p.unit for p in parts if p.unit}
            for student, sub, es in submissions_for(exam, variant, parts, carry):
                write_submission(subs / f"{student}.yaml", sub)
                entries.extend(es)
        book = out / "gradebook.csv"
        # graded as anonymous practice: no secret, each file names its variant, graded against the
        # answer keys of the manifest; one process (a small batch)
        code, stdout, stderr = run("grade", ref, str(subs), "--out", str(book), "--json", "--jobs", "1",
                                   "--manifest", str(out / "manifest.json"))
        assert code in (0, 1), stderr
        report = json.loads(stdout)
        rows = {r["student"]: r for r in csv.DictReader(book.open(encoding="utf-8"))}
        runs[exam] = ExamRun(exam, out, entries, report, rows, out / "gradebook-feedback", units)
    return runs


def _results(graded):
    """(entry, graded part from the JSON report, gradebook cell) for every answer written."""
    for r in graded.values():
        by_student = {g["student"]: {p["key"]: p for p in g["parts"]} for g in r.report["graded"]}
        for e in r.entries:
            yield e, by_student[e.student][e.part.key], r.book[e.student][e.part.key], r


def _describe(e: Entry, got: dict) -> str:
    t = e.typed
    return (f"{t.habit}: {t.text!r} for {e.part.kind} {e.part.key} in {e.part.unit or '(no unit)'} "
            f"(expected {e.part.expected!r}, template {e.part.template}): {got['earned']}/{got['points']}, "
            f"{got['message']!r}")


def test_every_file_is_graded_and_read_as_written(graded):
    for r in graded.values():
        students = {e.student for e in r.entries}
        assert {g["student"] for g in r.report["graded"]} == students
        # the only problems are unreadable answers (the refused forms): no file, key or internal error
        assert all(re.match(r"\d+\.\w+: the answer could not be read: ", p["message"]) for p in r.report["problems"]), \
            [p for p in r.report["problems"] if "could not be read" not in p["message"]][:3]
    for e, got, _, _ in _results(graded):
        assert got["answer"] == (e.typed.text if e.typed else e.filler)


def test_every_right_form_earns_full_points(graded):
    misread, known = [], {}
    for e, got, cell, _ in _results(graded):
        if e.typed is None:  # filler: the plain right answer
            assert got["correct"] and got["earned"] == got["points"], (e.filler, got)
            continue
        if not e.typed.right:
            continue
        full = (got["correct"] and abs(got["earned"] - got["points"]) < 1e-9
                and float(cell) == pytest.approx(got["points"]))
        entry = _known(e.typed.habit, e.typed.text)
        if entry is not None:
            known.setdefault(id(entry), (entry, []))[1].append(full)
        elif not full:
            misread.append(_describe(e, got))
    assert not misread, f"{len(misread)} right answers not given full points:\n" + "\n".join(misread)
    for entry, outcomes in known.values():
        if all(outcomes):
            warnings.warn(f"every answer of the known misreading {entry['text']!r} ({entry['habit']}) is now read "
                          "right: remove it from KNOWN_MISREADINGS", stacklevel=1)


def test_every_wrong_form_earns_nothing(graded):
    bad = []
    listed = {(r.exam, u["student"], u["part"]): u["reason"] for r in graded.values() for u in r.report["unreadable"]}
    for e, got, cell, r in _results(graded):
        if e.typed is None or e.typed.right:
            continue
        reason = listed.get((e.exam, e.student, e.part.key), "").strip()
        ok = got["earned"] == 0 and not got["correct"] and float(cell) == 0
        if e.typed.expect == "refused":  # a form with two readings, or a unit of another dimension
            ok = ok and not got["readable"] and bool(reason)
        elif not got["readable"]:  # a wrong value may be refused too, as long as the reason is listed
            ok = ok and bool(reason)
        if not ok:
            bad.append(_describe(e, got))
    assert not bad, f"{len(bad)} wrong answers given points (or refused without a reason):\n" + "\n".join(bad)


def corpus(graded) -> tuple[list[Entry], list[Entry]]:
    """The asserted corpus: RIGHT entries (without the known misreadings) and WRONG ones."""
    entries = [e for r in graded.values() for e in r.entries if e.typed is not None]
    right = [e for e in entries if e.typed.right and not _known(e.typed.habit, e.typed.text)]
    wrong = [e for e in entries if not e.typed.right]
    return right, wrong


def test_the_corpus_is_large_and_covers_every_unit_and_kind(graded):
    right, wrong = corpus(graded)
    assert len(right) >= 400 and len(wrong) >= 150, (len(right), len(wrong))
    units = set().union(*(r.units for r in graded.values()))
    assert BANK_UNITS <= units, BANK_UNITS - units  # the generated variants ask in every unit of the bank
    assert units <= {e.part.unit for e in right}, units - {e.part.unit for e in right}
    assert BANK_UNITS <= {e.part.unit for e in wrong}, BANK_UNITS - {e.part.unit for e in wrong}
    assert KINDS <= {e.part.kind for e in right} and KINDS <= {e.part.kind for e in wrong}
    # every habit is written and graded (the asserted corpus leaves out only the known misreadings),
    # and answers are converted from every unit that has another of its dimension
    written = {e.typed.habit for r in graded.values() for e in r.entries if e.typed is not None}
    assert set(tf.RIGHT) | set(tf.WRONG) <= written, (set(tf.RIGHT) | set(tf.WRONG)) - written
    assert set(tf.WRONG) <= {e.typed.habit for e in wrong}, set(tf.WRONG) - {e.typed.habit for e in wrong}
    converted = {e.part.unit for e in right if e.typed.habit == "other_unit_same_dimension"}
    assert set(tf.SAME_DIMENSION) & units <= converted, (set(tf.SAME_DIMENSION) & units) - converted


def test_feedback_shows_how_a_converted_answer_was_read(graded):
    right, _ = corpus(graded)
    pick = next(e for unit in ("m", "s") for e in right
                if e.part.kind == "number" and e.part.unit == unit and e.typed.habit == "milli_prefix")
    text = (graded[pick.exam].feedback / f"{pick.student}.md").read_text(encoding="utf-8")
    section = text.split(f"## `{pick.part.key}`:", 1)[1].split("\n## ", 1)[0]
    assert f"- Your answer: `{pick.typed.text}`" in section
    m = re.search(rf"- Read as: `{re.escape(pick.typed.text)} = (\S+) {re.escape(pick.part.unit)}`", section)
    assert m, section  # e.g. 46 mm = 0.046 m
    assert float(m.group(1)) == pytest.approx(float(pick.part.expected), rel=1e-3)
    assert "(correct)" in text.split(f"## `{pick.part.key}`:", 1)[1].split("\n", 1)[0]


def corpus_counts(graded) -> dict[str, Counter]:
    """Counts of the asserted corpus by habit, unit and kind (for reports on the corpus)."""
    right, wrong = corpus(graded)
    return {f"{side}_by_{what}": Counter(f(e) for e in entries)
            for side, entries in (("right", right), ("wrong", wrong))
            for what, f in (("habit", lambda e: e.typed.habit), ("unit", lambda e: e.part.unit or "(none)"),
                            ("kind", lambda e: e.part.kind))}
