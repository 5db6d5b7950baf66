"""Figures in sheets and keys: an exam folder writes each figure beside the Markdown
(SVG) and LaTeX (PDF) sheets that reference it, hands out no figure of an answer,
draws a statement's figure once for its sheet and key; the terminal and the JSON say
where each one is; bad figure data stop the rendering with the question and figure
named; and the figure templates draw valid figures in every variant."""

from __future__ import annotations

import dataclasses
import json
import re

import pytest

from grader.bank import Exam, ExamQuestion
from grader.render import render_key, render_sheet, sheet_figures
from grader.render.data import variant_data
from grader.render.figures import check_figure
from grader.render.folder import write_exam_folder
from grader.render.terminal import variant_text
from helpers import BANK, question

# a statement's figure (the statics arm) and an answer's (the trapezoidal profile)
EXAM = Exam("figures", "Figures", (ExamQuestion("statics-2r-torques"), ExamQuestion("trapezoid-minimum-time")))
FIGURE_TEMPLATES = {"ik-planar-2r-closed-form": "planar-arm", "ik-planar-3r-orientation": "planar-arm",
                    "statics-2r-torques": "planar-arm", "trapezoid-minimum-time": "time-plot",
                    "joint-cubic-quintic-rest-to-rest": "time-plot", "cartesian-circle-trapezoidal": "path"}


def _references(text: str, fmt: str) -> list[str]:
    pattern = r"!\[[^\]]*\]\(([^)]+)\)" if fmt == "md" else r"\\includegraphics\{([^}]+)\}"
    return re.findall(pattern, text)


def test_an_exam_folder_writes_the_figures_beside_the_sheets_that_show_them(tmp_path):
    [g] = write_exam_folder(BANK, EXAM, tmp_path, secret=b"k" * 32, variants=1, date="2026-12-13",
                            formats=("md", "tex"))
    name = g.name
    expected = {("sheets", "md"): [f"{name}-q1-arm.svg"],
                ("keys", "md"): [f"{name}-q1-arm.svg", f"{name}-q2-profile.svg"],
                ("sheets", "tex"): [f"{name}-q1-arm.pdf"],
                ("keys", "tex"): [f"{name}-q1-arm.pdf", f"{name}-q2-profile.pdf"]}
    for (folder, fmt), files in expected.items():
        text = (tmp_path / folder / f"{name}.{fmt}").read_text(encoding="utf-8")
        assert _references(text, fmt) == files, (folder, fmt)
        for f in files:
            data = (tmp_path / folder / f).read_bytes()
            assert data.startswith(b"<?xml" if fmt == "md" else b"%PDF"), f
    # nothing else: no answer's figure among the sheets handed out
    assert sorted(p.name for p in (tmp_path / "sheets").iterdir()) == sorted(
        [f"{name}.md", f"{name}.tex", *expected["sheets", "md"], *expected["sheets", "tex"]])
    # the statement's figure is the same file in the sheet and in the key
    for ext in ("svg", "pdf"):
        arm = f"{name}-q1-arm.{ext}"
        assert (tmp_path / "sheets" / arm).read_bytes() == (tmp_path / "keys" / arm).read_bytes()
    files = json.loads((tmp_path / "manifest.json").read_text())["variants"][0]["files"]
    assert files["md"]["figures"] == [f"{folder}/{f}" for folder in ("sheets", "keys") for f in expected[folder, "md"]]
    assert files["tex"]["figures"] == [f"{folder}/{f}" for folder in ("sheets", "keys") for f in expected[folder, "tex"]]
    # the caption under the figure, and as its alternative text (math as text)
    sheet = (tmp_path / "sheets" / f"{name}.md").read_text(encoding="utf-8")
    caption = BANK.variant(EXAM, g.seed).questions[0].figures[0].caption
    assert f"\n\n*{caption}*\n" in sheet and "![The arm at q = (" in sheet and "](" + f"{name}-q1-arm.svg)" in sheet


def test_sheets_figures_and_terminal_agree_on_the_file_names():
    variant = BANK.variant(EXAM, 11)
    for key, shown in ((False, ["q1-arm"]), (True, ["q1-arm", "q2-profile"])):
        for fmt, ext in (("md", "svg"), ("tex", "pdf")):
            files = [f.file for f in sheet_figures(variant, key, fmt, prefix="s1-")]
            assert files == [f"s1-{s}.{ext}" for s in shown]
            text = (render_key if key else render_sheet)(variant, "2026-12-13", fmt, figure_prefix="s1-")
            assert _references(text, fmt) == files
    text = variant_text(variant, key=False)
    assert "[Figure (a drawing of the arm; q1-arm.svg beside the Markdown sheet, " in text and "): The arm at q = (" in text
    assert "q2-profile" not in text and "q2-profile.svg beside" in variant_text(variant, key=True)
    data = variant_data(variant)
    assert [f["file"] for q in data["questions"] for f in q["figures"]] == ["q1-arm.svg"]
    assert data["questions"][0]["figures"][0]["data"]["force"] == list(variant.questions[0].figures[0].data["force"])
    assert [f["name"] for q in variant_data(variant, key=True)["questions"] for f in q["figures"]] == ["arm", "profile"]


def test_bad_figure_data_stop_the_rendering_naming_question_and_figure():
    variant = BANK.variant(EXAM, 11)
    q = variant.questions[0]
    broken = dataclasses.replace(q.figures[0], data={**q.figures[0].data, "q": [0.1]})
    variant = dataclasses.replace(variant, questions=(dataclasses.replace(q, figures=(broken,)),
                                                      *variant.questions[1:]))
    with pytest.raises(ValueError, match=r"Question 1: figure 'arm': q: expected 2 joint values"):
        render_sheet(variant, "2026-12-13")


def test_the_figure_templates_give_valid_figures_in_every_variant():
    """15 variants of each template with figures: the data check out, and the drawing
    shows what the statement says (the statics arm at its q with its force, the target
    at the point the statement prints) and what the key says (the trapezoid's profile
    lasts the minimum time, goes from q_i to q_f from rest to rest, and peaks at the
    part's peak speed)."""
    import math

    import numpy as np

    for template_id, kind in FIGURE_TEMPLATES.items():
        for seed in range(15):
            q = question(template_id, seed)
            [f] = q.figures
            assert f.kind == kind, template_id
            check_figure(f.kind, f.data)
            p = q.params
            if template_id == "statics-2r-torques":
                assert np.allclose(f.data["q"], [math.radians(p["q1_deg"]), math.radians(p["q2_deg"])])
                assert np.allclose(f.data["force"], [p["Fx"], p["Fy"]])
            if template_id in ("ik-planar-2r-closed-form", "ik-planar-3r-orientation"):
                x, y = (float(v) for v in re.findall(r"p = \((-?[\d.]+), (-?[\d.]+)\)", q.statement)[0])
                assert np.allclose(f.data["target"], [x, y], atol=6e-4), template_id  # the point the statement gives
            if template_id == "trapezoid-minimum-time":
                T, position, velocity = f.data["t"], f.data["position"], f.data["velocity"]
                q_f = p["q_i"] + p["direction"] * p["dq"]
                assert T[-1] == pytest.approx(q.parts[2].expected)  # part c: the minimum time
                assert position[0] == pytest.approx(p["q_i"]) and position[-1] == pytest.approx(q_f)
                assert abs(velocity[0]) < 1e-9 and abs(velocity[-1]) < 1e-9
                assert np.max(np.abs(velocity)) == pytest.approx(q.parts[4].expected, rel=1e-3)  # part e: peak speed


def test_show_writes_the_figures_its_markdown_names(tmp_path):
    import re

    from typer.testing import CliRunner

    from grader.cli import app

    out = tmp_path / "figs"
    result = CliRunner().invoke(app, ["show", "planar-2r-tip-position", "-f", "md", "--figures", str(out)])
    assert result.exit_code == 0, result.output
    named = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", result.stdout)
    assert named == ["q1-arm.svg"] and (out / "q1-arm.svg").read_bytes().startswith(b"<?xml")
