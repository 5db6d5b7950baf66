"""Layers import only downward (docs/design.md): checked on the source of every module."""

import ast
from pathlib import Path

GRADER = Path(__file__).resolve().parent.parent / "grader"

# what each package may import from the project (besides itself)
ALLOWED = {
    "robotics": set(),
    "answers": set(),
    "exercises": {"robotics"},
    "bank": {"exercises", "answers", "paths"},
    "render": {"bank", "exercises", "answers", "files", "paths"},
    "grading": {"bank", "answers", "exercises", "files"},
}


def imports(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0 and node.module.startswith("grader"):
            found.add(node.module.split(".")[1] if "." in node.module else "")
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("grader."):
                    found.add(alias.name.split(".")[1])
    return found


def test_layers_import_only_downward():
    bad = []
    for package, allowed in ALLOWED.items():
        for path in (GRADER / package).rglob("*.py"):
            extra = imports(path) - allowed - {package}
            if extra:
                bad.append(f"{path.relative_to(GRADER)} imports grader.{', grader.'.join(sorted(extra))}")
    assert not bad, "\n".join(bad)


def test_cli_is_the_only_user_of_output():
    users = [p.name for p in GRADER.rglob("*.py") if "output" in imports(p)]
    assert users == ["cli.py"]
