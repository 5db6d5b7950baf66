"""Presentation helpers of the command line: rich tables on a terminal, plain text when
piped, JSON on request. Imported only by :mod:`grader.cli`."""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from typing import Any


def is_terminal() -> bool:
    return sys.stdout.isatty()


def emit_json(data: Any) -> None:
    """``data`` as JSON on standard output: strict JSON (``allow_nan=False``), so a NaN
    or an infinity is a ``ValueError`` here, a bug to fix where it came from, never a
    ``NaN`` that other programs' JSON readers refuse."""
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False, default=_default, allow_nan=False) + "\n")


def _default(value: Any) -> Any:
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def _plain_cell(value: Any) -> str:
    """A cell of tab-separated output: tabs and line breaks written as \\t and \\n."""
    return str(value).replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n").replace("\r", "\\r")


def table(headers: Sequence[str], rows: Sequence[Sequence[Any]], title: str | None = None) -> None:
    """A table: boxed with rich on a terminal, tab-separated with a header row otherwise.

    Cells are shown as text, never as rich markup: a student's ``[b]`` stays ``[b]``.
    """
    if is_terminal():
        from rich.console import Console
        from rich.table import Table
        from rich.text import Text

        t = Table(title=title, show_lines=False)
        for h in headers:
            t.add_column(h)
        for r in rows:
            t.add_row(*(Text(str(c)) for c in r))
        Console().print(t)
        return
    if title:
        print(f"# {title}")
    print("\t".join(headers))
    for r in rows:
        print("\t".join(_plain_cell(c) for c in r))


def error(message: str) -> None:
    sys.stderr.write(f"rob1: error: {message}\n")


def warn(message: str) -> None:
    sys.stderr.write(f"rob1: {message}\n")


class Progress:
    """A progress bar on a terminal's stderr; silent otherwise, and for a single item.
    The total may be given on each call (the library's callbacks pass it)."""

    def __init__(self, label: str, total: int = 0):
        self.enabled = sys.stderr.isatty()
        self.label, self.total = label, total

    def __call__(self, done: int, total: int | None = None) -> None:
        total = total or self.total
        if not self.enabled or total <= 1:
            return
        width = 30
        filled = int(width * done / total)
        sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}")
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()
