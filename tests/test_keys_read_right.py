"""Answer keys that read right (issue 14), through the rob1 command on the bundled exams:
each worked step shows its formula, then a relation and the substitution, in the
Markdown and LaTeX keys, the terminal and the quiz; the Markdown key says it is the
answer key; unit changes inside a step are shown; a step with several matrices puts one
a line; no line of a LaTeX key runs past the margin; part points are whole or half
points that add up to the question's and the exam's, and grading uses the same."""

from __future__ import annotations

import functools
import json
import os
import re
import time

import pytest
import yaml
from typer.testing import CliRunner

from grader.bank import Bank
from grader.cli import app
from grader.render.pdf import compile_pdf_and_log, have_pdflatex, overfull_boxes
from grader.render.steps import HENCE, starts_with_relation, step_math

pytestmark = pytest.mark.xdist_group("keys")  # one worker generates the exams once (so does --dist loadscope)
BANK = Bank.bundled()
EXAMS = sorted(BANK.exams)
runner = CliRunner()
needs_pdflatex = pytest.mark.skipif(
    not have_pdflatex() and not os.environ.get("ROB1_REQUIRE_PDFLATEX"),
    reason="pdflatex not installed (CI installs it and sets ROB1_REQUIRE_PDFLATEX)")
MATRIX = re.compile(r"\\begin\{bmatrix\}.*?\\end\{bmatrix\}")
SET = re.compile(r"\\left\\\{.*?\\right\\\}|\\\{.*?\\\}")
"""a set of vectors (a span's basis): one object, on one line"""


def rob1(*args: str, input: str | None = None) -> str:
    result = runner.invoke(app, list(args), input=input)
    assert result.exit_code == 0, result.stderr + result.stdout
    return result.stdout


@functools.lru_cache(maxsize=None)
def key(ref: str, seed: int, fmt: str) -> str:
    return rob1("show", ref, "--seed", str(seed), "--key", "--format", fmt)


SECRET = "0123456789abcdef0123456789abcdef\n"


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """Each bundled exam generated for two students (``rob1 generate --format md,tex``,
    a fixed secret): the folder and its manifest, by exam id."""
    root = tmp_path_factory.mktemp("keys")
    (root / "exam.secret").write_text(SECRET)
    (root / "class.csv").write_text("student\ns1\ns2\n")
    out = {}
    for exam in EXAMS:
        folder = root / exam
        rob1("generate", exam, "--roster", str(root / "class.csv"), "--out", str(folder), "--format", "md,tex",
             "--secret-file", str(root / "exam.secret"), "--date", "2026-12-13")
        out[exam] = (folder, json.loads((folder / "manifest.json").read_text()))
    return out


def keys_of(generated, exam: str, fmt: str) -> list[str]:
    folder, manifest = generated[exam]
    return [(folder / e["key"]).with_suffix(f".{fmt}").read_text() for e in manifest["variants"]]


def worked_solution(markdown: str) -> list[str]:
    """The lines of the worked solutions of a Markdown key."""
    blocks = re.findall(r"\*\*Worked solution\*\*\n(.*?)(?=\n## |\Z)", markdown, re.S)
    return [line for block in blocks for line in block.splitlines() if line.strip()]


def test_a_step_says_how_its_result_follows_in_the_markdown_key_the_terminal_and_the_quiz():
    md = key("harmonic-drive-chain", 1, "md")
    assert r"\frac{N_{FS}}{2} \;\Rightarrow\; N_{FS} = " in md  # was "\frac{N_{FS}}{2} N_{FS} = 200"
    assert re.search(r"\(N_FS\)/\(2\) ⇒ N_FS = \d+", key("harmonic-drive-chain", 1, "text"))
    steps = json.loads(rob1("solve", "harmonic-drive-chain", "--seed", "1", "--json"))["steps"]
    assert HENCE in steps[0]["math"] and steps[0]["math"].startswith(steps[0]["formula"])
    quiz = rob1("quiz", "--template", "harmonic-drive-chain", "--seed", "1", input="solution\nquit\n")
    assert "Worked solution:" in quiz and re.search(r"\(N_FS\)/\(2\) ⇒ N_FS = \d+", quiz)


def test_no_step_of_a_bundled_key_reads_as_a_product(generated):
    """Wherever a step's result starts without a relation, the key never shows the
    formula and the result side by side, but with the relation between them."""
    folder, manifest = generated["sample-final"]
    entry = manifest["variants"][0]
    md = (folder / entry["key"]).read_text()
    variant = BANK.variant(BANK.exam("sample-final"), entry["seed"], entry["student"])
    steps = [s for q in variant.questions for s in q.steps if s.formula and s.result]
    joined = [s for s in steps if not starts_with_relation(s.result)]
    assert steps and joined, "the exam should have steps of both kinds"
    for s in joined:
        assert f"{s.formula.strip()} {s.result.strip()}" not in md, s.title
        assert HENCE in step_math(s)
    assert md.count(HENCE) >= len(joined)


def test_the_markdown_key_says_answer_key_and_the_sheet_does_not(generated):
    for exam in EXAMS:
        title = BANK.exam(exam).title
        folder, manifest = generated[exam]
        for entry in manifest["variants"]:
            assert (folder / entry["key"]).read_text().startswith(f"# {title} — Answer key\n")
            assert (folder / entry["sheet"]).read_text().startswith(f"# {title}\n")
        assert all("--- Answer key" in tex for tex in keys_of(generated, exam, "tex"))
    assert key("sample-midterm", 5, "md").startswith("# Robotics 1 - Midterm")
    assert "— Answer key" in key("sample-midterm", 5, "md").splitlines()[0]


def test_unit_changes_inside_a_step_are_shown():
    """A resolution computed in metres and given in micrometres or millimetres shows the
    value in metres first (it read "0.02 / (2^17 * 2) = 0.07629 um")."""
    text = key("encoder-multiturn-range", 2, "text")
    assert re.search(r"Linear resolution: .*\([\d.]+ m\)/\(2\S+ · \d+\) = [\d.]+ × 10⁻\S+ m = [\d.]+ μ m", text)
    assert re.search(r"Range of the screw .*turns = \S+ turns = [\d.]+ turns", text)  # no 2π dropped on the way
    md = key("incremental-encoder-sizing", 2, "md")
    assert re.search(r"\\ \\mathrm\{m\} = [\d.]+( \\times 10\^\{-?\d+\})?\\ \\mathrm\{mm\}\$", md)
    for ref in ("absolute-encoder-reduction", "encoder-compare-setups"):
        assert re.search(r"\\mathrm\{rad\} = [^$]*\\ \\mathrm\{m\} = ", key(ref, 2, "md")), ref


@pytest.mark.parametrize("exam", ["sample-final", "practice-set"])
def test_a_step_with_several_matrices_puts_one_a_line(generated, exam):
    lines = [line for md in keys_of(generated, exam, "md") for line in worked_solution(md)]
    assert any(line.startswith("   $") for line in lines), "some step should go on over several lines"
    crowded = [line for line in lines if _two_values(SET.sub(r"\\begin{bmatrix}S\\end{bmatrix}", line))]
    assert not crowded, crowded[0]
    # the terminal too: the geometric Jacobian's seven vectors, one a line
    text = key("jacobian-anthropomorphic-geometric", 1, "text").splitlines()
    first = next(i for i, line in enumerate(text) if "1. Geometric Jacobian" in line)
    shown = [line.strip() for line in text[first:first + 10]]
    assert all(sum(line.count(f"{v} = [") for v in ("z_0", "z_1", "z_2", "p_0", "p_1", "p_2", "p_E")) <= 1
               for line in shown)
    assert sum(line.count(" = [") for line in shown) >= 7


def _two_values(line: str) -> bool:
    """Whether a line shows two matrices as two values (``= [..] = [..]``, ``[..],\\ [..]``,
    ``[..] and [..]``), not as one sum or product."""
    between = MATRIX.split(line)[1:-1]
    return any(re.search(r"=|,|\\text\{(and|or)\}|\\q?quad|\\Rightarrow", b) for b in between)


def _keys_document(generated, exam: str) -> tuple[str, dict[str, bytes], list[tuple[int, str]]]:
    """The LaTeX keys ``rob1 generate`` wrote for ``exam`` as one document, the figures
    they include, and where each question starts: (line, "student s1, question 3")."""
    folder, manifest = generated[exam]
    preamble, bodies, starts = "", [], []
    for entry, tex in zip(manifest["variants"], keys_of(generated, exam, "tex")):
        head, _, rest = tex.partition("\\begin{document}")
        preamble = head
        bodies.append((entry["student"], rest.rpartition("\\end{document}")[0] + "\\clearpage\n"))
    document = preamble + "\\begin{document}\n"
    for student, body in bodies:
        for line in body.splitlines(keepends=True):
            m = re.match(r"\\section\*\{Question (\d+)", line)
            if m:
                starts.append((document.count("\n") + 1, f"student {student}, question {m.group(1)}"))
            document += line
    document += "\\end{document}\n"
    files = {f.name: f.read_bytes() for f in (folder / "keys").glob("*.pdf")}
    return document, files, starts


@needs_pdflatex
@pytest.mark.parametrize("exam", EXAMS)
def test_no_line_of_a_bundled_key_runs_past_the_margin(generated, exam):
    """The LaTeX keys of each bundled exam (``rob1 generate --format tex``), compiled as
    one document: no Overfull hbox over 3 pt, each named by its question (before,
    DH products and symbolic Jacobians ran past the margin by up to 520 pt)."""
    document, files, starts = _keys_document(generated, exam)
    started = time.perf_counter()
    _, log = compile_pdf_and_log(document, files=files)
    lines = document.splitlines()
    wide = [f"{max((s for s in starts if s[0] <= line), default=(0, 'the header'))[1]}: {width:g} pt too wide "
            f"(line {line}: {lines[line - 1][:80]})" for width, line in overfull_boxes(log) if width > 3]
    assert not wide, f"{exam}: " + "; ".join(wide)
    assert time.perf_counter() - started < 20  # one pdflatex run for the exam's keys


def _sheet_points(sheet: str) -> tuple[float, list[tuple[float, list[float]]]]:
    total = float(re.search(r"\*\*Total:\*\* ([\d.]+) points", sheet).group(1))
    questions = []
    for block in re.split(r"\n## Question \d+: ", sheet)[1:]:
        points = float(re.search(r"\(([\d.]+) points\)\n", block).group(1))
        parts = [float(x) for x in re.findall(r"^- \*\*`\d+\.\w+`\*\* \(([\d.]+) points?\)", block, re.M)]
        questions.append((points, parts))
    return total, questions


def test_part_points_are_whole_or_half_points_that_add_up_and_grading_uses_them(generated, tmp_path):
    folder, manifest = generated["sample-final"]
    exam_points = [q["points"] for q in yaml.safe_load(BANK.exam("sample-final").source.read_text())["questions"]]
    for entry in manifest["variants"]:
        total, questions = _sheet_points((folder / entry["sheet"]).read_text())
        assert total == sum(exam_points) == 55
        assert [q for q, _ in questions] == exam_points
        for points, parts in questions:
            assert all(p > 0 and (2 * p).is_integer() for p in parts), parts
            assert sum(parts) == points
        assert _sheet_points((folder / entry["key"]).read_text()) == (total, questions)
        assert re.search(r"\(\d+(\.5)? points?\) ", (folder / entry["key"]).with_suffix(".tex").read_text())
    entry = manifest["variants"][0]
    subs = tmp_path / "subs"
    subs.mkdir()
    answers = {p["key"]: repr(p["expected"]) for q in entry["questions"] for p in q["parts"]}
    (subs / "a.yaml").write_text(yaml.safe_dump({"student": entry["student"], "exam": "sample-final",
                                                 "variant": entry["seed"], "answers": answers}))
    graded_run = runner.invoke(app, ["grade", "sample-final", str(subs), "--secret-file",
                                     str(folder.parent / "exam.secret"), "--out", str(tmp_path / "book.csv"), "--json"])
    assert graded_run.exit_code in (0, 1), graded_run.stderr  # 1: some answers of the key's text grade wrong
    report = json.loads(graded_run.stdout)
    assert report["graded"], report["problems"]
    graded = report["graded"][0]
    _, questions = _sheet_points((folder / entry["sheet"]).read_text())
    assert [p["points"] for p in graded["parts"]] == [p for _, parts in questions for p in parts]
    assert graded["max"] == 55 and graded["total"] > 0


def test_an_exam_whose_points_are_not_whole_or_half_points_is_refused(tmp_path):
    exam = tmp_path / "odd.yaml"
    exam.write_text("id: odd\ntitle: Odd\nquestions:\n  - template: harmonic-drive-chain\n    points: 4.3\n")
    result = runner.invoke(app, ["show", str(exam)])
    assert result.exit_code == 1
    assert "odd.yaml:5: questions.0.points" in result.stderr
    assert "expected whole or half points (such as 5 or 4.5), got 4.3" in result.stderr
    exam.write_text("id: odd\ntitle: Odd\nquestions:\n  - template: harmonic-drive-chain\n    points: 4.5\n")
    parts = re.findall(r"^  \d\.\w\) \(([\d.]+)\)", rob1("show", str(exam)), re.M)
    assert sum(map(float, parts)) == 4.5 and all((2 * float(p)).is_integer() for p in parts)


def test_no_template_puts_a_degree_sign_on_a_power_of_ten():
    r"""``{{ x | tex }}^\circ`` is a double superscript in LaTeX when x prints as
    ``3.273 \times 10^{-3}``: pdflatex stops (encoder-compare-setups at seed 1 did);
    ``{}^\circ`` is the safe form."""
    from grader.paths import data_dir

    bad = [f"{path.name}:{number}" for path in sorted(data_dir("exercise_bank").glob("templates/*.yaml"))
           for number, line in enumerate(path.read_text().splitlines(), start=1)
           if re.search(r"\|\s*(tex|sig)\b[^}]*\}\}\^\\circ", line)]
    assert not bad, bad
