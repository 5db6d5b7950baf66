"""Read YAML safely and remember where every value came from.

Templates are data: they are read with PyYAML's safe constructors only, duplicate
keys are an error (plain PyYAML keeps the last one silently), and every mapping key
is mapped to its line so that schema errors can say ``file:line: field: problem``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

__all__ = ["Located", "SafeLoader", "SchemaError", "load_yaml", "safe_load"]

SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""PyYAML's safe loader, in C (libyaml) when PyYAML was built with it: ten times faster
than the pure-Python one (0.36 ms against 3.8 ms for a midterm submission), with the
same nodes, values and marks (line, column and character index), so nothing read
depends on which one a machine has; only the wording of syntax errors differs."""


def safe_load(text: str) -> Any:
    """``yaml.safe_load`` with :data:`SafeLoader`."""
    return yaml.load(text, Loader=SafeLoader)  # safe: SafeLoader builds plain data only (no tags, no objects)


class SchemaError(ValueError):
    """A template or exam file is wrong. The message names the file, the line and the
    field, and says how to fix it (it is written for the author, not for students)."""

    def __init__(self, path: str | Path | None, line: int | None, field: str, message: str):
        self.path, self.line, self.field, self.message = (str(path) if path else None), line, field, message
        where = f"{self.path or '<text>'}" + (f":{line}" if line else "")
        super().__init__(f"{where}: {field}: {message}" if field else f"{where}: {message}")

    def __reduce__(self):  # picklable (it is raised in worker processes too)
        return SchemaError, (self.path, self.line, self.field, self.message)


@dataclass
class Located:
    """A loaded document and the line of each field, keyed by dotted path."""

    data: Any
    path: Path | None
    lines: dict[str, int] = field(default_factory=dict)

    def line(self, dotted: str) -> int | None:
        """The line of ``dotted`` or of its nearest parent that has one."""
        while dotted:
            if dotted in self.lines:
                return self.lines[dotted]
            dotted = dotted.rpartition(".")[0]
        return self.lines.get("", 1)

    def error(self, dotted: str, message: str) -> SchemaError:
        return SchemaError(self.path, self.line(dotted), dotted, message)


def _convert(loader, node: yaml.Node, dotted: str, lines: dict[str, int], path) -> Any:
    lines.setdefault(dotted, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        loader.flatten_mapping(node)
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, (str, int, float, bool)):
                raise SchemaError(path, key_node.start_mark.line + 1, dotted, "keys must be plain text")
            key = str(key)
            child = f"{dotted}.{key}" if dotted else key
            if key in out:
                raise SchemaError(path, key_node.start_mark.line + 1, child,
                                  f"'{key}' appears twice; keep one")
            lines[child] = key_node.start_mark.line + 1
            out[key] = _convert(loader, value_node, child, lines, path)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_convert(loader, item, f"{dotted}.{i}" if dotted else str(i), lines, path)
                for i, item in enumerate(node.value)]
    return loader.construct_object(node, deep=True)


def load_yaml(text: str, path: str | Path | None = None) -> Located:
    """Parse one YAML document with safe constructors, rejecting duplicate keys.

    >>> doc = load_yaml("id: x\\nparts:\\n  a: {kind: number}\\n")
    >>> doc.data["parts"]["a"]["kind"], doc.line("parts.a.kind")
    ('number', 3)
    >>> load_yaml("a: 1\\na: 2\\n")
    Traceback (most recent call last):
    ...
    grader.bank.yamlsafe.SchemaError: <text>:2: a: 'a' appears twice; keep one
    """
    loader = SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise SchemaError(path, 1, "", "the file is empty")
        lines: dict[str, int] = {}
        return Located(_convert(loader, node, "", lines, path), Path(path) if path else None, lines)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        raise SchemaError(path, mark.line + 1 if mark else None, "", f"not valid YAML: {problem}") from None
    finally:
        loader.dispose()
