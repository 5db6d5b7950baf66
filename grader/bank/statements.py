"""Statements and prompts are Jinja2 text, rendered in a sandbox with strict names.

A statement may use the template's parameters and the extra values its solver
returns (e.g. a Gray word to read); an unknown name is an error, never a blank.
Numbers print with :func:`~grader.exercises.format.plain_number` (6 significant
figures) unless a filter says otherwise: ``{{ J_m | tex }}`` gives LaTeX
(``1.5 \\times 10^{-5}``), ``{{ x | sig(3) }}`` three significant figures; for a
``robot`` parameter, ``{{ arm | dh_table }}`` prints its DH table and
``{{ arm | robot_name }}`` its family.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import jinja2
from jinja2.sandbox import ImmutableSandboxedEnvironment

from grader.exercises.format import latex_number, plain_number

__all__ = ["compile_statement", "render_statement"]


def _finalize(value: Any) -> Any:
    if isinstance(value, float):
        return plain_number(value, 6)
    return value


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
    env.filters["tex"] = lambda x, sig=4: latex_number(x, sig)
    env.filters["sig"] = lambda x, sig=4: plain_number(x, sig)
    env.filters["dh_table"] = _dh_table
    env.filters["robot_name"] = _robot_name
    return env


@lru_cache(maxsize=512)
def compile_statement(text: str) -> jinja2.Template:
    """Compile once; raises ``jinja2.TemplateSyntaxError`` on bad syntax."""
    return _environment().from_string(text)


def render_statement(text: str, context: dict[str, Any]) -> str:
    """Render a statement or prompt; ``jinja2.UndefinedError`` names a missing value.

    >>> render_statement("N = {{ bits }} bits, J = ${{ J | tex }}$", {"bits": 12, "J": 1.5e-5})
    'N = 12 bits, J = $1.5 \\\\times 10^{-5}$'
    """
    return compile_statement(text).render(**context).strip()
