"""The documentation stays true: README examples run, every command is documented in
the README and has help with an example, and the quick start is what CI runs."""

import doctest
import re
from pathlib import Path

import typer

from grader.cli import app

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()


def test_readme_python_examples_run():
    result = doctest.testfile(str(ROOT / "README.md"), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


def commands():
    return typer.main.get_command(app).commands


def test_every_command_has_help_with_an_example_and_a_readme_section():
    for name, command in commands().items():
        assert command.help and "Example: rob1 " + name in command.help, name
        assert f"### `rob1 {name}`" in README, f"README has no section for rob1 {name}"
        assert re.search(rf"^rob1 {name}\b", README, re.M), f"README has no example of rob1 {name}"


def test_every_rob1_line_of_the_readme_is_a_command_line_rob1_accepts():
    """Each ``rob1 ...`` line of the README's shell blocks names a command and options
    that exist, with values of the right type (parsed as rob1 would, not run)."""
    import shlex

    usage_error = typer.BadParameter.__mro__[1]  # click's UsageError (typer vendors click)
    lines = [line.strip() for block in re.findall(r"```bash\n(.+?)\n```", README, re.S)
             for line in block.splitlines() if line.strip().startswith("rob1 ")]
    assert len(lines) > 20
    for line in lines:
        words = shlex.split(line.split(" | ")[0].split(" > ")[0])[1:]
        if words[0].startswith("-"):
            continue  # rob1 --help
        command = commands()[words[0]]
        try:
            command.make_context(words[0], words[1:])
        except usage_error as exc:
            raise AssertionError(f"README: {line!r}: {exc}") from None


def test_every_option_has_help():
    for name, command in commands().items():
        for param in command.params:
            if param.param_type_name == "option" and param.name != "help":
                assert param.help, f"rob1 {name} {param.opts[0]} has no help"


def test_quick_start_is_two_commands_and_ci_runs_them():
    block = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    commands_ = re.findall(r"```bash\n(.+?)\n```", block, re.S)
    assert len(commands_) == 2 and all("\n" not in c for c in commands_)
    run, test = commands_
    assert "pip install -e ." in run and "rob1 generate" in run
    assert "pip install -e '.[test]'" in test and test.endswith("pytest")
    ci = (ROOT / ".ci" / "run").read_text()
    assert "venv" in ci and "pip install --quiet -e '.[test]'" in ci and "\npytest\n" in ci
    assert "rob1 generate sample-midterm --variants 3" in ci


def test_the_authoring_tutorial_builds_the_bundled_template_it_describes():
    """Every YAML block of the tutorial in docs/authoring.md is, verbatim, part of
    exercise_bank/templates/planar-2r-tip-position.yaml (which the bank's tests
    validate), and the past paper's data give the paper's numbers."""
    from grader.bank import Bank

    doc = (ROOT / "docs" / "authoring.md").read_text()
    tutorial = doc.split("## Tutorial", 1)[1].split("## A complete template", 1)[0]
    blocks = re.findall(r"```yaml\n(.*?)```", tutorial, re.S)
    template_file = (ROOT / "exercise_bank" / "templates" / "planar-2r-tip-position.yaml").read_text()
    assert len(blocks) >= 6
    for block in blocks:
        if not block.startswith("questions:"):
            assert block in template_file, block[:80]
    template = Bank.bundled().template("planar-2r-tip-position")
    assert template.solver is None and template.compute and template.solution
    from grader.bank import template_variant

    q = template_variant(template, 0, {"l1": 0.5, "l2": 0.4, "q1_deg": 30, "q2_deg": 45})
    import math

    x = 0.5 * math.cos(math.radians(30)) + 0.4 * math.cos(math.radians(75))
    y = 0.5 * math.sin(math.radians(30)) + 0.4 * math.sin(math.radians(75))
    import pytest

    assert [p.expected for p in q.parts] == pytest.approx([x, y, math.hypot(x, y)], rel=1e-12)
