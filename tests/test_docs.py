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


def test_every_option_has_help():
    for name, command in commands().items():
        for param in command.params:
            if param.param_type_name == "option" and param.name != "help":
                assert param.help, f"rob1 {name} {param.opts[0]} has no help"


def test_quick_start_is_two_commands_and_ci_runs_them():
    block = README.split("## Quick start", 1)[1].split("## Commands", 1)[0]
    commands_ = re.findall(r"```bash\n(.+?)\n```", block, re.S)
    assert len(commands_) == 2 and all("\n" not in c for c in commands_)
    run, test = commands_
    assert "pip install -e ." in run and "rob1 generate" in run
    assert "pip install -e '.[test]'" in test and test.endswith("pytest")
    ci = (ROOT / ".ci" / "run").read_text()
    assert "venv" in ci and "pip install --quiet -e '.[test]'" in ci and "\npytest\n" in ci
    assert "rob1 generate sample-midterm --variants 3" in ci
