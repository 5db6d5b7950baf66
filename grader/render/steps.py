r"""How a worked step reads, in every output (Markdown and LaTeX keys, the terminal,
the quiz): its formula, a relation, and the numbers substituted.

A step's ``formula`` is the general relation (``\eta = \frac{N_{FS}}{2}``) and its
``result`` the substitution (``= \frac{200}{2} = 100``, or a new relation such as
``N_{FS} = 200``). Written side by side the two read as a product
(``\frac{N_{FS}}{2} N_{FS} = 200``), so :func:`step_math` puts a relation between
them when the result does not start with one: ``\;\Rightarrow\;`` ("hence").

A step that shows several matrices is cut into lines, one matrix per line
(:func:`step_lines`): the cuts are at the separators of the math (``,\ ``,
``,\quad``, ``;\quad``, ``:\ ``, ``\quad``) and at ``\Rightarrow``, outside any
braces, ``\left ... \right`` pair or environment; a piece that itself holds several
matrices is cut before its relations (``v = J\dot q = [..][..]`` / ``= [..]``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator

__all__ = ["HENCE", "answer_latex", "fit_matrices", "matrix_count", "starts_with_relation", "step_latex", "step_lines",
           "step_markdown", "step_math"]

HENCE = r"\;\Rightarrow\;"
"""The relation put between a formula and a result that does not start with one."""

_SPACE = re.compile(r"(?:\s|\\[ ,;:!]|\\q?quad(?![A-Za-z]))*")
_RELATION = re.compile(r"(?:=|<|>|:|\\(?:Rightarrow|Longrightarrow|implies|iff|approx|simeq|equiv|le|leq|ge|geq|"
                       r"ne|neq|in|to|mapsto|propto|sim|parallel|perp)(?![A-Za-z]))")
_SEPARATOR = re.compile(r"(?:[,;:]\s*(?:\\[ ;,]|\\q?quad(?![A-Za-z]))|\\q?quad(?![A-Za-z]))\s*")
_HENCE_AT = re.compile(r"(?:\s|\\[ ,;]|\\q?quad(?![A-Za-z]))*\\(?:Rightarrow|implies)(?![A-Za-z])")
_AND_AT = re.compile(r"(?:\s|\\[ ,;]|\\q?quad(?![A-Za-z]))*\\text\{\s*(?:and|or)\s*\}")
_REL_AT = re.compile(r"(?:\s|\\[ ,;]|\\q?quad(?![A-Za-z]))*(?:=|\\(?:approx|le|leq|ge|geq|ne|iff)(?![A-Za-z]))")
_BEGIN = re.compile(r"\\begin\{([a-zA-Z*]+)\}")
_END = re.compile(r"\\end\{([a-zA-Z*]+)\}")


def starts_with_relation(math: str) -> bool:
    r"""Whether ``math`` starts with a relation (after spacing): ``= 2``, ``\quad\Rightarrow\quad x``.

    >>> starts_with_relation(r"= 2"), starts_with_relation(r"\quad\Rightarrow\quad u = 1")
    (True, True)
    >>> starts_with_relation("x = 1")
    False
    >>> starts_with_relation(r"\left(1\right)"), starts_with_relation(r"\le 3")
    (False, True)
    """
    return bool(_RELATION.match(math, _SPACE.match(math).end()))


def _ends_with_relation(math: str) -> bool:
    tail = re.sub(r"(?:\s|\\[ ,;:!]|\\q?quad)+$", "", math)
    return bool(re.search(r"(?:=|:|\\(?:Rightarrow|implies|iff|approx|le|ge|in))$", tail))


def step_math(step) -> str:
    r"""The math of a worked step: its formula, then its result, with
    :data:`HENCE` between them when the result starts with no relation of its own.

    >>> from grader.exercises import Step
    >>> step_math(Step("Ratio", r"\eta = \frac{N_{FS}}{2}", "N_{FS} = 200"))
    '\\eta = \\frac{N_{FS}}{2} \\;\\Rightarrow\\; N_{FS} = 200'
    >>> step_math(Step("Resolution", r"\Delta = 2\pi / 2^{N}", "= 1.5")), step_math(Step("Only", "", "x = 1"))
    ('\\Delta = 2\\pi / 2^{N} = 1.5', 'x = 1')
    """
    formula, result = step.formula.strip(), step.result.strip()
    if not formula or not result:
        return formula or result
    if starts_with_relation(result) or _ends_with_relation(formula):
        return f"{formula} {result}"
    return f"{formula} {HENCE} {result[_SPACE.match(result).end():]}"  # its own leading \quad is the relation's


def _top_level(math: str) -> Iterator[int]:
    """The positions of ``math`` outside braces (``{}`` and set braces ``\\{ \\}``), environments
    and ``\\left ... \\right``."""
    depth = 0
    i, n = 0, len(math)
    while i < n:
        c = math[i]
        if c == "\\":
            m = _BEGIN.match(math, i) or _END.match(math, i)
            if m:
                if depth == 0 and m.re is _BEGIN:
                    yield i
                depth += 1 if m.re is _BEGIN else -1
                i = m.end()
                continue
            word = re.match(r"\\(left|right)(?![A-Za-z])", math[i:])
            if word:
                if depth == 0 and word.group(1) == "left":
                    yield i
                depth += 1 if word.group(1) == "left" else -1
                i += len(word.group(0))
                continue  # the delimiter that follows (\{, ., |) is read as a plain character next
            if depth == 0:
                yield i
            depth += {"\\{": 1, "\\}": -1}.get(math[i:i + 2], 0)  # set braces group as \left\{ does
            i += 2  # a control symbol (\{, \,) or the start of a control word
            continue
        if c == "{":
            if depth == 0:
                yield i
            depth += 1
        elif c == "}":
            depth -= 1
        elif depth == 0:
            yield i
        i += 1


def matrix_count(math: str) -> int:
    r"""How many matrices ``math`` shows (matrix environments not inside another).

    >>> matrix_count(r"A = \begin{bmatrix} 1 & 0 \\ 0 & 1 \end{bmatrix},\ b = \begin{bmatrix} 1 \\ 2 \end{bmatrix}")
    2
    """
    count, depth = 0, 0
    for m in re.finditer(r"\\(begin|end)\{([a-zA-Z*]*matrix\*?)\}", math):
        if m.group(1) == "begin":
            count += depth == 0
            depth += 1
        else:
            depth -= 1
    return count


def _cuts(math: str, pattern: re.Pattern, after: bool) -> list[str]:
    """``math`` cut at the top-level matches of ``pattern``: each match ends the piece
    before it (``after``) or starts the next one."""
    pieces, start, skip = [], 0, -1
    for i in _top_level(math):
        if i < skip:
            continue
        m = pattern.match(math, i)
        if m and m.end() > i and 0 < i and m.end() < len(math):
            cut = m.end() if after else i
            if cut > start:
                pieces.append(math[start:cut])
                start = cut
            skip = m.end()
    pieces.append(math[start:])
    return [p for p in pieces if p.strip()]


def _chunks(math: str) -> list[str]:
    """Separator-delimited pieces, each cut again before ``\\Rightarrow``; a piece with
    several matrices is cut before its relations and before ``\\text{and}``,
    ``\\text{or}`` too (a sum or product of matrices stays whole)."""
    out = []
    for piece in _cuts(math, _SEPARATOR, after=True):
        for sub in _cuts(piece, _HENCE_AT, after=False):
            if matrix_count(sub) > 1:  # two values (x = [..] and [..]; v = J q = [..]): cut before and, or, =
                out += [rel for alt in _cuts(sub, _AND_AT, after=False) for rel in _cuts(alt, _REL_AT, after=False)]
            else:
                out.append(sub)
    return out


def step_lines(step) -> list[str]:
    r"""The math of a step (:func:`step_math`) as lines: one line unless it shows
    several matrices, then a new line before each piece that holds a matrix when the
    line so far already has one.

    >>> from grader.exercises import Step
    >>> M = r"\begin{bmatrix} 1 \\ 2 \end{bmatrix}"
    >>> for line in step_lines(Step("Vectors", "z_i = R_i e_3", rf"z_0 = {M},\ z_1 = {M},\ n = 2")):
    ...     print(line)
    z_i = R_i e_3 \;\Rightarrow\; z_0 = \begin{bmatrix} 1 \\ 2 \end{bmatrix},
    z_1 = \begin{bmatrix} 1 \\ 2 \end{bmatrix},\ n = 2
    >>> step_lines(Step("One", "x = 1", "= 1"))
    ['x = 1 = 1']
    """
    math = step_math(step)
    if matrix_count(math) < 2:
        return [math] if math else []
    lines: list[str] = []
    current, has_matrix = "", False
    for chunk in _chunks(math):
        holds = matrix_count(chunk) > 0
        if holds and has_matrix:
            lines.append(_trim(current))
            current, has_matrix = "", False
        current += chunk
        has_matrix = has_matrix or holds
    if current.strip():
        lines.append(_trim(current))
    return lines


def _trim(line: str) -> str:
    """A line without the spacing at its ends (``\\ ``, ``\\quad``: a line ends there)."""
    return re.sub(r"(?:\s|(?<!\\)\\[ ,;]|\\q?quad(?![A-Za-z]))+$", "", line).strip()


def fit_matrices(math: str, command: str = r"\keyfit") -> str:
    r"""``math`` with each outermost matrix environment passed to ``command`` (the keys'
    LaTeX macro that shrinks a matrix wider than the line to the line, and leaves the
    others as they are).

    >>> fit_matrices(r"A = \begin{bmatrix} 1 \end{bmatrix} + \left\{\begin{pmatrix} 2 \end{pmatrix}\right\}")
    'A = \\keyfit{\\begin{bmatrix} 1 \\end{bmatrix}} + \\left\\{\\keyfit{\\begin{pmatrix} 2 \\end{pmatrix}}\\right\\}'
    """
    out, depth, last = [], 0, 0
    for m in re.finditer(r"\\(begin|end)\{([a-zA-Z]*matrix\*?)\}", math):
        if m.group(1) == "begin":
            if depth == 0:
                out.append(math[last:m.start()] + command + "{")
                last = m.start()
            depth += 1
        else:
            depth -= 1
            if depth == 0:
                out.append(math[last:m.end()] + "}")
                last = m.end()
    if depth:  # unbalanced: left as written
        return math
    return "".join(out) + math[last:]


def _breakable(math: str) -> str:
    """``math`` with a permitted line break after each top-level separator (TeX breaks
    after relations and operators on its own, not after a comma)."""
    return r"\allowbreak ".join(_cuts(math, _SEPARATOR, after=True))


def step_latex(step) -> str:
    r"""The math of a step for a LaTeX key: each line of :func:`step_lines` a paragraph
    of display-style math that TeX may break after a relation, an operator or a
    separator, continued lines indented (by ``\leftskip``: a list item sets
    ``\parshape``, which overrides ``\hangindent``), matrices wider than what is left
    of the line shrunk to it (``\keyfit``, defined in the key's preamble).

    >>> from grader.exercises import Step
    >>> print(step_latex(Step("Sum", "s = a + b", r"= 1 + 2,\ t = 3")))
    {\raggedright\leftskip=2em\parindent=-2em $\displaystyle s = a + b = 1 + 2,\ \allowbreak t = 3$\par}
    """
    paragraph = r"{\raggedright\leftskip=2em\parindent=-2em $\displaystyle %s$\par}"
    return "\n".join(paragraph % _breakable(fit_matrices(line)) for line in step_lines(step))


def step_markdown(step) -> str:
    r"""A step for a Markdown key, after its number: the title, then the math of
    :func:`step_lines` (a hard line break, ``\`` at the end of the line, between two
    lines, the next indented under the title), then the note in italics.

    >>> from grader.exercises import Step
    >>> step_markdown(Step("Ratio", r"\eta = \frac{N_{FS}}{2}", "N_{FS} = 200", "exact"))
    'Ratio: $\\eta = \\frac{N_{FS}}{2} \\;\\Rightarrow\\; N_{FS} = 200$ *exact*'
    """
    lines = step_lines(step)
    text = step.title + (": " + "\\\n   ".join(f"${line}$" for line in lines) if lines else "")
    return text + (f" *{step.note}*" if step.note else "")


def answer_latex(text: str) -> str:
    r"""An expected answer (Markdown with ``$...$`` math, as keys show it) for a LaTeX
    key: an answer that is one formula holding a matrix goes through ``\keyanswer``
    (the key's macro that starts a line for it when it is too wide to follow its
    label), its matrices through ``\keyfit``; any other answer is left as it is.

    >>> answer_latex(r"$\begin{bmatrix} 1 \\ 2 \end{bmatrix}\ \mathrm{m}$")
    '\\keyanswer{\\keyfit{\\begin{bmatrix} 1 \\\\ 2 \\end{bmatrix}}\\ \\mathrm{m}}'
    >>> answer_latex("$2$")
    '$2$'
    """
    inner = text[1:-1] if len(text) > 2 and text[0] == text[-1] == "$" and "$" not in text[1:-1] else None
    if inner is None or not matrix_count(inner):
        return text
    return r"\keyanswer{" + fit_matrices(inner) + "}"
