"""Problem sheets and answer keys of a variant, from the Jinja templates in
``templates/`` (``sheet.md.j2``; the key is the same sheet with answers and worked
solutions)."""

from __future__ import annotations

import datetime as _dt
from functools import lru_cache

import jinja2

from grader.answers import expected_markdown, expected_plain
from grader.answers.syntax import conventions
from grader.bank import Variant
from grader.formatting import points, unit_tex

from .latex import escape, markdown_to_latex

__all__ = ["FORMATS", "expected_markdown", "expected_plain", "points", "render_key", "render_sheet", "unit_tex"]


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    from grader.paths import data_dir

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(data_dir("templates"))),
        undefined=jinja2.StrictUndefined, autoescape=False, trim_blocks=True, lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["points"] = points
    env.filters["tex_text"] = lambda x: escape(str(x))
    env.filters["md_tex"] = markdown_to_latex
    env.filters["expected"] = lambda part: expected_markdown(part.kind, part.expected, part.unit, part.options)
    env.filters["conventions"] = lambda variant: conventions(variant.decimal_comma)
    return env


def _render(name: str, variant: Variant, key: bool, date: str | None) -> str:
    if name.split(".")[1] not in FORMATS:
        raise ValueError(f"Expected a sheet format among {FORMATS}, got {name.split('.')[1]!r}")
    date = date or _dt.date.today().isoformat()
    text = _environment().get_template(name).render(variant=variant, key=key, date=date)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return text.rstrip() + "\n"


FORMATS = ("md", "tex")


def render_sheet(variant: Variant, date: str | None = None, fmt: str = "md") -> str:
    """The problem sheet of a variant: ``fmt`` is ``"md"`` (Markdown with ``$...$``
    math) or ``"tex"`` (LaTeX, for pdflatex)."""
    return _render(f"sheet.{fmt}.j2", variant, False, date)


def render_key(variant: Variant, date: str | None = None, fmt: str = "md") -> str:
    """The answer key: the sheet with each expected answer and the worked solutions."""
    return _render(f"sheet.{fmt}.j2", variant, True, date)
