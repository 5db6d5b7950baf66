"""Statements and prompts are Jinja2 text, rendered in a sandbox with strict names.

A statement may use the template's parameters and the extra values its solver
returns (e.g. a Gray word to read); an unknown name is an error, never a blank.
Numbers print with :func:`~grader.exercises.format.plain_number` (6 significant
figures) unless a filter says otherwise: ``{{ J_m | tex }}`` gives LaTeX
(``1.5 \\times 10^{-5}``; a vector or matrix as a ``bmatrix``), ``{{ x | sig(3) }}``
three significant figures, ``{{ q | deg }}`` an angle in radians in degrees; for a
``robot`` parameter, ``{{ arm | dh_table }}`` prints its DH table and
``{{ arm | robot_name }}`` its family. The worked solutions of templates (their
``solution:`` steps) are rendered the same way.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import jinja2
from jinja2.sandbox import ImmutableSandboxedEnvironment

import numpy as np

from grader.exercises.format import latex_matrix, latex_number, plain_number

__all__ = ["check_statement", "compile_statement", "render_statement", "undeclared_names"]


def _finalize(value: Any) -> Any:
    if isinstance(value, float):
        return plain_number(value, 6)
    if isinstance(value, np.ndarray):
        return "[" + ", ".join(str(_finalize(v)) for v in value.tolist()) + "]"
    if isinstance(value, list):
        return "[" + ", ".join(str(_finalize(v)) for v in value) + "]"
    return value


def _tex(x: Any, sig: int = 4) -> str:
    """A number, vector or matrix in LaTeX."""
    if isinstance(x, (np.ndarray, list, tuple)) and not isinstance(x, str):
        return latex_matrix(np.asarray(x, dtype=float), sig)
    if isinstance(x, (bool, str)) or x is None:
        return str(x)
    return latex_number(float(x), sig)


def _deg(x: Any) -> Any:
    """An angle (or array of angles) in radians, in degrees."""
    return np.degrees(np.asarray(x, dtype=float)) if isinstance(x, (np.ndarray, list, tuple)) else float(np.degrees(x))


def _sig(x: Any, sig: int = 4) -> str:
    if isinstance(x, (np.ndarray, list, tuple)):
        return "[" + ", ".join(plain_number(float(v), sig) for v in np.ravel(np.asarray(x, dtype=float))) + "]"
    return plain_number(x, sig)


def _dh_table(robot) -> str:
    from grader.exercises.robot_families import dh_table_markdown

    return dh_table_markdown(robot)


def _robot_name(robot) -> str:
    from grader.exercises.robot_families import FAMILIES

    return FAMILIES[robot["family"]].title


@lru_cache(maxsize=1)
def _environment() -> ImmutableSandboxedEnvironment:
    env = ImmutableSandboxedEnvironment(
        undefined=jinja2.StrictUndefined, autoescape=False, keep_trailing_newline=False, finalize=_finalize,
    )
    env.filters["tex"] = _tex
    env.filters["sig"] = _sig
    env.filters["deg"] = _deg
    env.filters["dh_table"] = _dh_table
    env.filters["robot_name"] = _robot_name
    return env


@lru_cache(maxsize=8192)
def compile_statement(text: str) -> jinja2.Template:
    """Compile once; raises ``jinja2.TemplateSyntaxError`` on bad syntax.

    The cache holds every text of a large bank (the bundled one has about 1,300:
    statements, prompts, steps, feedback, captions): with a smaller one, generating
    an exam recompiled most texts for every variant (Jinja compiling is ~1 ms a text)."""
    return _environment().from_string(text)


def render_statement(text: str, context: dict[str, Any]) -> str:
    """Render a statement or prompt; ``jinja2.UndefinedError`` names a missing value.

    >>> render_statement("N = {{ bits }} bits, J = ${{ J | tex }}$", {"bits": 12, "J": 1.5e-5})
    'N = 12 bits, J = $1.5 \\\\times 10^{-5}$'
    """
    return compile_statement(text).render(**context).strip()


@lru_cache(maxsize=8192)
def _parsed(text: str):
    return _environment().parse(text)


def check_statement(text: str) -> None:
    """Raise ``jinja2.TemplateSyntaxError`` for a text that would not render: bad
    syntax, or a filter or test that does not exist. It is parsed, not compiled (a
    bank loads four times faster; a text is compiled when it is first rendered).

    >>> check_statement("{{ x | tex }}")
    >>> check_statement("{{ x | texx }}")
    Traceback (most recent call last):
    ...
    jinja2.exceptions.TemplateSyntaxError: no filter named 'texx'
      line 1
    """
    from jinja2 import nodes

    env = _environment()
    tree = _parsed(text)
    for node in tree.find_all((nodes.Filter, nodes.Test)):
        known, what = (env.filters, "filter") if isinstance(node, nodes.Filter) else (env.tests, "test")
        if node.name not in known:
            raise jinja2.TemplateSyntaxError(f"no {what} named {node.name!r}", node.lineno)


def undeclared_names(text: str) -> set[str]:
    """The names a text reads (``{{ x }}``, ``{% if y %}``), the names it sets (loop
    variables, ``{% set %}``) and ``loop`` excepted. A walk of the parsed text: four
    times faster than ``jinja2.meta`` (which generates the code), and the same for the
    texts of templates, which read values and loop over them.

    >>> sorted(undeclared_names("{{ a | tex }} {% for k in ks %}{{ k }}{% endfor %}"))
    ['a', 'ks']
    """
    from jinja2 import nodes

    tree = _parsed(text)
    stored = {n.name for n in tree.find_all(nodes.Name) if n.ctx in ("store", "param")}
    return {n.name for n in tree.find_all(nodes.Name) if n.ctx == "load"} - stored - {"loop"}
