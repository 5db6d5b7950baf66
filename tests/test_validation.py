"""rob1 validate: a good bank passes; each kind of defect is reported with its template."""

import json
import shutil

from typer.testing import CliRunner

from grader.bank import Bank
from grader.validation import validate_bank
from grader.cli import app
from grader.paths import data_dir

runner = CliRunner()


def copy_bank(tmp_path, templates):
    """A bank with only these templates of the bundled one (and no exams)."""
    root = tmp_path / "bank"
    (root / "templates").mkdir(parents=True)
    for name in templates:
        shutil.copy(data_dir("exercise_bank") / "templates" / f"{name}.yaml", root / "templates")
    return root


def test_bundled_bank_validates():
    # the command on the whole bank, its exams and its JSON report; every template's own sweep
    # (what validate checks, on 200 samples) runs in tests/bank/test_variants.py
    result = runner.invoke(app, ["validate", "--samples", "4", "--json"])
    assert result.exit_code == 0, result.stdout + result.stderr
    report = json.loads(result.stdout)
    assert report["ok"] and len(report["templates"]) == len(Bank.bundled().templates)


def test_defects_are_reported(tmp_path):
    # the templates the defects go into, and one left good (validating the whole bank adds only time)
    root = copy_bank(tmp_path, ["optimal-reduction-ratio", "dc-motor-steady-state", "harmonic-drive-chain",
                                "absolute-encoder-reduction"])
    t = root / "templates"
    # a solver that fails for part of the range
    (t / "optimal-reduction-ratio.yaml").write_text(
        (t / "optimal-reduction-ratio.yaml").read_text().replace("J_l: {real: [0.5, 4.0], step: 0.25}",
                                                                  "J_l: {real: [-1.0, 4.0], step: 0.25}"))
    # no variety
    (t / "dc-motor-steady-state.yaml").write_text(
        (t / "dc-motor-steady-state.yaml").read_text()
        .replace("V: {choice: [12, 24, 36, 48]}", "V: {choice: [24]}")
        .replace("R: {real: [0.5, 3.0], step: 0.1}", "R: {value: 2.0}")
        .replace("k: {real: [0.05, 0.2], step: 0.01}", "k: {value: 0.1}")
        .replace("tau_load: {real: [0.05, 0.4], step: 0.05}", "tau_load: {choice: [0.1, 0.2]}"))
    # an answer outside its declared range
    (t / "harmonic-drive-chain.yaml").write_text(
        (t / "harmonic-drive-chain.yaml").read_text().replace("    answer: eta_hd\n", "    answer: eta_hd\n    range: [60, 1000]\n"))
    # a schema error
    (t / "broken.yaml").write_text("id: broken\n")
    report = validate_bank(Bank(root), samples=60)
    assert not report.ok
    by_id = {r.id: r for r in report.templates}
    assert any("positive link inertia" in p and "first at seed" in p for p in by_id["optimal-reduction-ratio"].problems)
    assert any("distinct variants" in p for p in by_id["dc-motor-steady-state"].problems)
    assert by_id["absolute-encoder-reduction"].ok
    assert any("outside its declared range [60, 1000]" in p for p in by_id["harmonic-drive-chain"].problems)
    assert any("broken.yaml" in e for e in report.errors)
    result = runner.invoke(app, ["validate", str(root), "--samples", "30"])
    assert result.exit_code == 1 and "bank has problems" in result.stdout
