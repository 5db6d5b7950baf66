"""The layers of docs/design.md, checked on the source of every module of ``grader``:

- every module belongs to exactly one layer of the design's table, and imports from the
  project only its own layer and the layers the table names for it (imports inside
  functions count: a lazy import is still a dependency);
- no import circle between modules (imports under ``if TYPE_CHECKING:`` are left out:
  they never run);
- no module uses a ``_private`` name of another project module (``from m import _x``,
  ``m._x``), and a private module (``robotics/_shared.py``) is used only inside its
  own package.

The table is read from docs/design.md, so the document and this test cannot drift
apart. Every violation is reported with its file and line.
"""

from __future__ import annotations

import ast
import functools
import re
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GRADER = ROOT / "grader"
DESIGN = ROOT / "docs" / "design.md"

# Private names still used across modules: known debts, each "file:name" (such as
# "robotics/jacobians.py:_tidy"). The list may only shrink: the test names an entry that
# is no longer needed, and any private cross-import not listed fails it. Empty since
# issue 11 gave the robotics and exercises modules public shared helpers.
KNOWN_PRIVATE_IMPORTS: set[str] = set()


# ----------------------------------------------------------------------------- the design


def layer_table() -> dict[str, tuple[list[str], set[str] | None]]:
    """layer -> (module paths relative to grader/, layers it may import; None: every layer),
    from the table between the two ``<!-- layers -->`` markers of docs/design.md."""
    text = DESIGN.read_text(encoding="utf-8")
    block = text.split("<!-- layers -->", 2)
    assert len(block) == 3, "docs/design.md has no table between two <!-- layers --> markers"
    layers = {}
    for line in block[1].splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3 or cells[0] in ("layer", "") or set(cells[0]) <= set("-: "):
            continue
        name, modules, may = cells
        paths = re.findall(r"`grader/([^`]*)`", modules)
        assert paths, f"layer {name} names no module"
        if may in ("everything", "every layer"):
            allowed = None
        else:
            allowed = {m.strip() for m in may.split(",") if m.strip() not in ("", "—", "-", "nothing")}
        layers[name] = (paths, allowed)
    for name, (_, allowed) in layers.items():
        unknown = (allowed or set()) - set(layers)
        assert not unknown, f"layer {name} may import unknown layers {unknown}"
    return layers


def layer_of(module: str, layers) -> list[str]:
    path = rel(module).removeprefix("grader/")
    return [name for name, (paths, _) in layers.items()
            if any(path == p or (p.endswith("/") and path.startswith(p)) for p in paths)]


# ----------------------------------------------------------------------------- the source


@dataclass(frozen=True)
class Import:
    line: int
    target: str  # the module imported, dotted (the deepest one that exists)
    name: str | None  # the name taken from it (from-imports), if it is no module
    type_only: bool  # under `if TYPE_CHECKING:`, never run


def find_modules() -> dict[str, Path]:
    found = {}
    for path in sorted(GRADER.rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


MODULES = find_modules()


def rel(module: str) -> str:
    path = MODULES.get(module)
    return path.relative_to(ROOT).as_posix() if path else module.replace(".", "/") + ".py"


def package_of(module: str, path: Path) -> str:
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def parse(module: str, path: Path) -> tuple[list[Import], dict[str, str], ast.AST]:
    """The project imports of a module, the local names bound to project modules, the tree."""
    return _parse(module, path, path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=None)
def _parse(module: str, path: Path, mtime: int) -> tuple[list[Import], dict[str, str], ast.AST]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    type_only = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for child in node.body:
                type_only.update(range(child.lineno, (child.end_lineno or child.lineno) + 1))
    found, bound = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "grader":
                    found.append(Import(node.lineno, alias.name, None, node.lineno in type_only))
                    if alias.asname:
                        bound[alias.asname] = alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package_of(module, path).split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "grader":
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in MODULES:  # a submodule: from grader.robotics import dh
                    found.append(Import(node.lineno, sub, None, node.lineno in type_only))
                    bound[alias.asname or alias.name] = sub
                else:
                    found.append(Import(node.lineno, target, alias.name, node.lineno in type_only))
    return found, bound, tree


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _within(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def layer_violations(module: str, path: Path, layers) -> list[str]:
    if len(layer_of(module, layers)) != 1:
        return []  # reported by the test that every module is in one layer
    (mine,) = layer_of(module, layers)
    allowed = layers[mine][1]
    if allowed is None:
        return []
    bad = []
    for imp in parse(module, path)[0]:
        target = imp.target
        while target not in MODULES and "." in target:
            target = target.rpartition(".")[0]
        if target == "grader":  # the package itself (its __init__ imports nothing)
            continue
        theirs = layer_of(target, layers)
        theirs = theirs[0] if len(theirs) == 1 else "no layer"
        if theirs != mine and theirs not in allowed:
            bad.append(f"{rel(module)}:{imp.line}: {mine} imports {imp.target} ({theirs}); "
                       f"{mine} may import {', '.join(sorted(allowed)) or 'nothing of the project'}")
    return list(dict.fromkeys(bad))  # one line per import statement, however many names it takes


def private_uses(module: str, path: Path) -> dict[str, str]:
    """'file:name' -> 'file:line: what', for every private name this module takes from another."""
    imps, bound, tree = parse(module, path)
    key = rel(module).removeprefix("grader/")
    found = {}
    for imp in imps:
        # a private name taken from another module: from grader.robotics.dh import _expr
        if imp.name is not None and _private(imp.name) and imp.target != module:
            found.setdefault(f"{key}:{imp.name}", f"{rel(module)}:{imp.line}: imports {imp.name} from {imp.target}")
        # a private module used outside its own package: grader.robotics._shared from grader.exercises
        parts = imp.target.split(".") + ([imp.name] if imp.name else [])
        for i, part in enumerate(parts):
            owner = ".".join(parts[:i])
            if _private(part) and i < len(parts) - (imp.name is not None) and not _within(module, owner):
                found.setdefault(f"{key}:{part}",
                                 f"{rel(module)}:{imp.line}: imports {imp.target} from outside {owner}")
    # a private attribute of an imported project module: dh._expr
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in bound
                and _private(node.attr) and bound[node.value.id] != module):
            found.setdefault(f"{key}:{node.attr}",
                             f"{rel(module)}:{node.lineno}: uses {node.value.id}.{node.attr} of {bound[node.value.id]}")
    return found


def circles(graph: dict[str, dict[str, int]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def import_graph() -> dict[str, dict[str, int]]:
    """module -> {module it imports: line}, the imports that run (TYPE_CHECKING ones left out)."""
    graph = {}
    for module, path in MODULES.items():
        for imp in parse(module, path)[0]:
            if not imp.type_only and imp.target in MODULES and imp.target != module:
                graph.setdefault(module, {}).setdefault(imp.target, imp.line)
    return graph


# ----------------------------------------------------------------------------- the tree


def test_every_module_is_in_exactly_one_layer_and_the_layers_do_not_loop():
    layers = layer_table()
    bad = [f"{rel(m)} is in layers {layer_of(m, layers) or 'none'}" for m in MODULES if len(layer_of(m, layers)) != 1]
    assert not bad, "every module of grader/ must be in one layer of docs/design.md:\n" + "\n".join(bad)
    arrows = {name: {n: 0 for n in (set(layers) - {name} if allowed is None else allowed)}
              for name, (_, allowed) in layers.items()}
    # cli may import every layer; no other layer may reach back to it
    assert not circles(arrows), f"the layers of docs/design.md loop: {circles(arrows)}"


def test_modules_import_only_the_layers_the_design_allows():
    layers = layer_table()
    bad = [v for module, path in MODULES.items() for v in layer_violations(module, path, layers)]
    assert not bad, "imports the design does not draw (docs/design.md, Layers):\n" + "\n".join(bad)


def test_no_import_circles():
    graph = import_graph()
    report = []
    for comp in circles(graph):
        edges = [f"  {rel(a)}:{line} imports {b}" for a in comp for b, line in graph.get(a, {}).items() if b in comp]
        report.append(f"circle of {', '.join(comp)}:\n" + "\n".join(edges))
    assert not report, "import circles (move what both need into a module of its own):\n" + "\n".join(report)


def test_no_private_names_across_modules():
    found = {k: v for module, path in MODULES.items() for k, v in private_uses(module, path).items()}
    new = sorted(v for k, v in found.items() if k not in KNOWN_PRIVATE_IMPORTS)
    assert not new, ("private names used across modules (make the name public, or move it to a module "
                     "of its own):\n" + "\n".join(new))
    stale = sorted(KNOWN_PRIVATE_IMPORTS - set(found))
    assert not stale, "no longer used across modules: remove from KNOWN_PRIVATE_IMPORTS:\n" + "\n".join(stale)


def test_cli_is_the_only_user_of_output():
    users = sorted(m for m, path in MODULES.items() if any(i.target == "grader.output" for i in parse(m, path)[0]))
    assert users == ["grader.cli"]


# ----------------------------------------------------------------------------- the checks themselves


@pytest.mark.parametrize("source, expected", [
    ("from grader.robotics.dh import _expr, DHTable\n", ["exercises/x.py:_expr"]),
    ("from grader.robotics import dh\n\n\ndef f():\n    return dh._tidy(1)\n", ["exercises/x.py:_tidy"]),
    ("from grader.robotics._shared import as_vector\n", ["exercises/x.py:_shared"]),
    ("from grader.robotics import _shared\n", ["exercises/x.py:_shared"]),
    ("import grader.robotics.dh as d\nd._expr\n", ["exercises/x.py:_expr"]),
    ("from .base import _helper\n", ["exercises/x.py:_helper"]),
    ("from grader.robotics.dh import __doc__, DHTable\nfrom . import base\nbase.__name__\n", []),
])
def test_the_private_name_check_sees_each_form(source, expected, tmp_path, monkeypatch):
    monkeypatch.setitem(MODULES, "grader.robotics._shared", tmp_path / "_shared.py")  # a private module
    path = tmp_path / "x.py"
    path.write_text(source)
    assert sorted(private_uses("grader.exercises.x", path)) == expected


def test_a_private_module_may_be_used_inside_its_package(tmp_path, monkeypatch):
    monkeypatch.setitem(MODULES, "grader.robotics._shared", tmp_path / "_shared.py")
    path = tmp_path / "x.py"
    path.write_text("from grader.robotics._shared import as_vector\nfrom . import _shared\n_shared.as_vector\n")
    assert private_uses("grader.robotics.x", path) == {}


def test_the_layer_check_names_file_and_line(tmp_path):
    layers = layer_table()
    path = tmp_path / "x.py"
    path.write_text("import math\n\n\ndef f():\n    from grader.bank import Bank\n    from grader.robotics import dh\n")
    assert layer_violations("grader.robotics.x", path, layers) == [
        "grader/robotics/x.py:5: robotics imports grader.bank (bank); robotics may import leaves"]
    assert layer_violations("grader.exercises.x", path, layers)[0].startswith("grader/exercises/x.py:5: exercises")
    assert layer_violations("grader.render.x", path, layers) == [
        "grader/render/x.py:6: render imports grader.robotics.dh (robotics); render may import answers, bank, "
        "exercises, leaves"]
    assert layer_violations("grader.cli", path, layers) == []


def test_the_circle_check_finds_a_loop():
    graph = {"a": {"b": 1}, "b": {"c": 2}, "c": {"a": 3, "d": 4}, "d": {}}
    assert circles(graph) == [["a", "b", "c"]]
    assert circles({"a": {"b": 1}, "b": {}}) == []
