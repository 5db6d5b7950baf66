r"""Problem sheets and answer keys of a variant, from the Jinja templates in
``templates/`` (``sheet.md.j2``; the key is the same sheet with answers and worked
solutions).

Figures (a question's ``figures``, see :mod:`.figures`) are files beside the sheet:
the Markdown references an SVG (``![caption](file.svg)``), the LaTeX includes a PDF
(``\includegraphics``). The text names them (:func:`sheet_figures` lists them, with
the bytes to write); the caller writes them, as :mod:`.folder` does. A sheet shows the
figures of the statements; a key shows those and the figures of the answers.
"""

from __future__ import annotations

import datetime as _dt
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import jinja2

from grader.answers import expected_markdown, expected_plain
from grader.answers.syntax import conventions
from grader.bank import Question, Variant
from grader.formatting import points, unit_tex

from .figures import FIGURE_FILE_TYPES, check_figure, figure_bytes, figure_file
from .latex import escape, markdown_to_latex
from .steps import answer_latex, step_latex, step_markdown

if TYPE_CHECKING:
    from grader.bank.solve import Figure

__all__ = ["FIGURE_FILE_TYPES", "FORMATS", "SheetFigure", "expected_markdown", "expected_plain", "figure_file",
           "md_text", "points", "render_key", "render_sheet", "sheet_figures", "unit_tex"]


@dataclass(frozen=True)
class SheetFigure:
    """A figure a sheet or key shows: the file it is drawn into, beside the sheet, and
    what it draws."""

    file: str
    """the file name, e.g. ``s123456-q1-arm.svg``"""
    question: int
    figure: Figure

    def draw(self) -> bytes:
        """The bytes of the file (:func:`.figures.figure_bytes`, reproducible)."""
        f = self.figure
        return figure_bytes(f.kind, f.data, self.file.rsplit(".", 1)[1], f.caption)


def _question_figures(q: Question, key: bool, fmt: str, prefix: str) -> list[SheetFigure]:
    return [SheetFigure(figure_file(q.number, f.name, fmt, prefix), q.number, f)
            for f in q.figures if key or f.where == "statement"]


def sheet_figures(variant: Variant, key: bool = False, fmt: str = "md", prefix: str = "") -> tuple[SheetFigure, ...]:
    """The figures the sheet (``key``: the answer key) of ``variant`` shows, in order,
    named as :func:`render_sheet` and :func:`render_key` reference them with the same
    ``prefix``; each one's :meth:`SheetFigure.draw` gives the file's bytes.

    >>> from types import SimpleNamespace
    >>> from grader.bank.solve import Figure
    >>> arm = Figure("arm", "planar-arm", "statement", "", {"lengths": [1.0], "q": [0.0]})
    >>> plot = Figure("plot", "time-plot", "key", "", {"t": [0, 1], "velocity": [0, 1]})
    >>> variant = SimpleNamespace(questions=[SimpleNamespace(number=2, figures=(arm, plot))])
    >>> [f.file for f in sheet_figures(variant, prefix="s1-")], [f.file for f in sheet_figures(variant, True, "tex")]
    (['s1-q2-arm.svg'], ['q2-arm.pdf', 'q2-plot.pdf'])
    """
    return tuple(f for q in variant.questions for f in _question_figures(q, key, fmt, prefix))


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
    env.filters["md_text"] = md_text
    env.filters["md_tex"] = markdown_to_latex
    env.filters["expected"] = lambda part: expected_markdown(part.kind, part.expected, part.unit, part.options)
    env.filters["also_accepted"] = also_accepted
    env.filters["conventions"] = lambda variant: conventions(variant.decimal_comma)
    env.filters["alt_text"] = _alt_text
    env.filters["step_md"] = step_markdown
    env.filters["step_tex"] = step_latex
    env.filters["tex_answer"] = answer_latex
    return env


def also_accepted(part) -> list[str]:
    r"""The alternative answers a part accepts, as the key lists them: each value
    (Markdown with LaTeX math), its feedback, and its credit when not full.

    >>> from types import SimpleNamespace
    >>> part = SimpleNamespace(kind="number", unit="N m", options={},
    ...                        alternatives=((-9.5, "taking the torque gravity exerts.", 1.0),))
    >>> also_accepted(part)
    ['$-9.5\\ \\mathrm{N\\,m}$ (taking the torque gravity exerts.)']
    """
    out = []
    for value, feedback, score in getattr(part, "alternatives", ()) or ():
        credit = "" if score >= 1 else f", {score:.0%} of the points"
        out.append(f"{expected_markdown(part.kind, value, part.unit, part.options)} ({feedback.strip()}{credit})")
    return out


def _alt_text(caption: str) -> str:
    """A caption as the alternative text of a Markdown image: math read as text, no
    brackets.

    >>> _alt_text("The arm at $q = (30^\\\\circ, 45^\\\\circ)$ [rad]")
    'The arm at q = (30°, 45°) (rad)'
    """
    from .terminal import markdown_to_text

    return markdown_to_text(caption).replace("[", "(").replace("]", ")").strip()


def md_text(text: object) -> str:
    """Plain text (a student's name or id from a roster) that Markdown shows as typed:
    its markup characters backslash-escaped, so a name cannot turn into emphasis, a
    link or an HTML tag.

    >>> print(md_text("Ada *Lovelace* <b>"))
    Ada \\*Lovelace\\* \\<b\\>
    """
    return re.sub(r"([\\`*_\[\]<>#|$])", r"\\\1", " ".join(str(text).split()))


def _render(name: str, variant: Variant, key: bool, date: str | None, prefix: str, student_name: str = "") -> str:
    fmt = name.split(".")[1]
    if fmt not in FORMATS:
        raise ValueError(f"Expected a sheet format among {FORMATS}, got {fmt!r}")
    date = date or _dt.date.today().isoformat()
    figures = {q.number: _question_figures(q, key, fmt, prefix) for q in variant.questions}
    for shown in figures.values():
        for f in shown:  # bad data fail here (rob1 validate renders each exam), not when the files are drawn
            try:
                check_figure(f.figure.kind, f.figure.data)
            except ValueError as exc:
                raise ValueError(f"Question {f.question}: figure {f.figure.name!r}: {exc}") from None
    text = _environment().get_template(name).render(variant=variant, key=key, date=date, figures=figures,
                                                      student_name=student_name)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return text.rstrip() + "\n"


FORMATS = ("md", "tex")


def render_sheet(variant: Variant, date: str | None = None, fmt: str = "md", figure_prefix: str = "",
                 student_name: str = "") -> str:
    """The problem sheet of a variant: ``fmt`` is ``"md"`` (Markdown with ``$...$``
    math) or ``"tex"`` (LaTeX, for pdflatex). Its figures are files beside it, named
    ``<figure_prefix>q<n>-<name>.svg`` (``.pdf`` for LaTeX): see :func:`sheet_figures`.
    ``student_name`` (from the roster) is printed before the student's id."""
    return _render(f"sheet.{fmt}.j2", variant, False, date, figure_prefix, student_name)


def render_key(variant: Variant, date: str | None = None, fmt: str = "md", figure_prefix: str = "",
               student_name: str = "") -> str:
    """The answer key: the sheet with each expected answer and the worked solutions,
    and the figures of the answers after the worked solution."""
    return _render(f"sheet.{fmt}.j2", variant, True, date, figure_prefix, student_name)
