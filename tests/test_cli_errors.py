"""The command line maps the library's errors to exit codes, and nothing else: an
unknown id or an unusable input is a usage error (2), a bug is an internal error
named as such (1, with its traceback), never "unknown id"."""

import subprocess
import sys

from typer.testing import CliRunner

import grader.workflow
from grader.cli import app

runner = CliRunner()


def test_an_unknown_id_is_a_usage_error_naming_the_closest_ids():
    result = runner.invoke(app, ["solve", "absolute-encoder-reductio"])
    assert result.exit_code == 2
    assert result.stderr.startswith("rob1: error: no template 'absolute-encoder-reductio'")
    assert "did you mean absolute-encoder-reduction" in result.stderr and "'no template" not in result.stderr
    assert runner.invoke(app, ["show", "no-such-exam"]).exit_code == 2


def test_a_key_error_from_a_bug_is_an_internal_error_not_an_unknown_id(monkeypatch):
    def broken(*args, **kwargs):
        raise KeyError("q3")  # as a solver reading a parameter it does not have

    monkeypatch.setattr(grader.workflow, "template_variant", broken)
    result = runner.invoke(app, ["solve", "absolute-encoder-reduction"])
    assert result.exit_code == 1
    assert "rob1: error: internal error (KeyError: 'q3'); this is a bug in rob1" in result.stderr
    assert "Traceback" in result.stderr


def test_a_folder_in_use_names_the_flags_to_use(tmp_path):
    (tmp_path / "e").mkdir()
    (tmp_path / "e" / "notes.txt").write_text("mine")
    result = runner.invoke(app, ["generate", "sample-midterm", "--variants", "1", "--out", str(tmp_path / "e")])
    assert result.exit_code == 2 and "choose another --out or add --force" in result.stderr


def test_importing_the_command_line_imports_no_heavy_module():
    code = ("import sys, grader.cli\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'numpy', 'jinja2', 'yaml')"
            " or m.startswith('grader.') and m != 'grader.cli'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
