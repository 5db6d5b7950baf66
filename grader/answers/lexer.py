"""Tokenizer of student answers: a whitelist of characters, each token with its column.

Typography pasted from PDFs and word processors is read as what it plainly means
(a careful human reader's reading), before anything else:

- every minus sign and dash (``−``, ``–``, ``—``, ``‐``, ``﹣``) is ``-``; ``×``, ``·``,
  ``⋅``, ``∙`` and ``∗`` are ``*``, and so is a point between letters (``N.m``); ``÷`` and
  ``⁄`` are ``/``;
- fullwidth forms (``１．５``) are their ASCII letters; non-breaking, thin and other
  spaces are spaces;
- superscripts are powers: ``10⁻⁵`` is ``10^-5``, ``m²`` is ``m^2``;
- a thin or non-breaking space between groups of three digits groups them, as SI
  typography does: ``2 029.5`` (with U+2009 or U+202F) is 2029.5; an ordinary space
  does not (``2 029`` is refused with the advice to remove it);
- an apostrophe right after ``]`` or ``)`` is MATLAB's transpose (``[1 2 3]'``);
- ``π`` is ``pi``, ``√`` is ``sqrt``, ``°`` (and ``º``, ``˚``) is ``deg``, a few Greek
  letters are their names (``θ`` is ``theta``).

One character of the student's text is one character of the normalised text, so
columns in messages always point into what the student typed.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from .errors import AnswerError
from .limits import DEFAULT_LIMITS, Limits

__all__ = ["Token", "normalise", "tokenize"]

# One character for one character: columns stay those of the student's text.
_SAME_WIDTH = {
    **dict.fromkeys("\u2212\u2010\u2011\u2012\u2013\u2014\u2015\ufe63\u02d7", "-"),
    **dict.fromkeys("\u00d7\u22c5\u00b7\u2219\u2217\u2715", "*"),
    **dict.fromkeys("\u00f7\u2044\u2215", "/"),
    **dict.fromkeys("\u00a0\u2000\u2001\u2002\u2003\u2004\u2005\u2006\u2007\u2008\u2009\u200a\u202f\u205f\u3000"
                    "\u200b\u2060\ufeff", " "),
    "\u00ba": "\u00b0", "\u02da": "\u00b0",  # ordinal and ring above, typed for the degree sign
}
_SAME_WIDTH.update({chr(c): chr(c - 0xFEE0) for c in range(0xFF01, 0xFF5F)})  # fullwidth ASCII
_TABLE = str.maketrans(_SAME_WIDTH)
_DOT_PRODUCT = re.compile(r"(?<=[A-Za-z])\.(?=[A-Za-z])")  # N.m, kg.m^2: a product of units
# a thin or non-breaking space between groups of three digits, as SI and French typography group them
_GROUPING = re.compile(r"(?<=\d)[\u2009\u202f\u00a0](?=\d{3}(?!\d))")

# Characters read as a name (a token of their own).
_NAMES = {
    "\u03c0": "pi", "\u00b0": "deg", "\u221a": "sqrt",
    "\u03b8": "theta", "\u03c6": "phi", "\u03d5": "phi", "\u03c8": "psi", "\u03b1": "alpha", "\u03b2": "beta",
    "\u03b3": "gamma", "\u03c9": "omega", "\u03c4": "tau", "\u03bb": "lambda", "\u03b7": "eta",
}

_SUPERSCRIPTS = {"\u2070": "0", "\u00b9": "1", "\u00b2": "2", "\u00b3": "3", "\u2074": "4", "\u2075": "5",
                 "\u2076": "6", "\u2077": "7", "\u2078": "8", "\u2079": "9", "\u207b": "-", "\u207a": "+"}

_TOKEN = re.compile(
    r"""
    (?P<number>(?:\d+(?:\x1f\d{3})*\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[A-Za-z_\u00b5\u03bc][A-Za-z0-9_]*|%)
  | (?P<op>\*\*|[-+*/^(),\[\]{};]|(?<=[\])])')
  | (?P<space>[ \t\r\n]+)
    """,
    re.VERBOSE,
)


@dataclass(frozen=True, slots=True)
class Token:
    kind: str  # "number", "name", "op", "end"
    text: str
    column: int  # 1-based, in the student's original text
    space_before: bool = False  # white space separates it from the previous token
    newline_before: bool = False  # that white space holds a line break


def _describe(ch: str) -> str:
    if ch == "\x00":
        return "a NUL character"
    name = unicodedata.name(ch, "")
    code = f"U+{ord(ch):04X}"
    return f"the character {ch!r} ({name.lower() or 'unnamed'}, {code})" if ch.isprintable() else f"an invisible character ({code})"


def normalise(text: str) -> str:
    """The student's text with typography replaced one character for one.

    >>> normalise("7.67e\u221204"), normalise("\uff11\uff0e\uff15")
    ('7.67e-04', '1.5')
    """
    if text.isascii():
        return _DOT_PRODUCT.sub("*", text) if "." in text else text
    return _DOT_PRODUCT.sub("*", _group_digits(text).translate(_TABLE))


def _group_digits(text: str) -> str:
    """Digit-group spaces marked, outside brackets and braces only: inside them a space
    separates entries (``[1 234]`` is two entries, whatever space was pasted)."""
    if not _GROUPING.search(text):
        return text
    out, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "[{":
            if depth == 0:
                out.append(_GROUPING.sub("\x1f", text[start:i]))
                start = i
            depth += 1
        elif ch in "]}" and depth:
            depth -= 1
            if depth == 0:
                out.append(text[start:i + 1])
                start = i + 1
    tail = text[start:]
    out.append(tail if depth else _GROUPING.sub("\x1f", tail))
    return "".join(out)


def tokenize(text: str, limits: Limits = DEFAULT_LIMITS) -> list[Token]:
    """Split an answer into tokens, or raise :class:`AnswerError` at the first bad character.

    >>> [t.text for t in tokenize("2pi/4096")]
    ['2', 'pi', '/', '4096', '']
    >>> [t.text for t in tokenize("30\u00b0")]
    ['30', 'deg', '']
    >>> [t.text for t in tokenize("1.2\u00d710\u207b\u2075")]
    ['1.2', '*', '10', '^', '-', '5', '']
    """
    if not isinstance(text, str):
        raise AnswerError(f"Your answer must be text, got {type(text).__name__}")
    if len(text) > limits.max_length:
        raise AnswerError(
            f"Your answer is {len(text):,} characters long; the limit is {limits.max_length:,}"
        )
    plain = normalise(text)
    tokens: list[Token] = []
    pos, n = 0, len(plain)
    space = newline = False
    special = not plain.isascii()  # names and superscripts are not ASCII: skip their checks otherwise
    while pos < n:
        ch = plain[pos]
        if special and ch in _NAMES:
            tokens.append(Token("name", _NAMES[ch], pos + 1, space, newline))
            space = newline = False
            pos += 1
            continue
        if special and ch in _SUPERSCRIPTS:  # a run of superscripts is one power: ⁻¹² is ^(-12)
            end = pos
            while end < n and plain[end] in _SUPERSCRIPTS:
                end += 1
            run = "".join(_SUPERSCRIPTS[c] for c in plain[pos:end])
            m = re.fullmatch(r"([-+]*)(\d+)", run)
            if m is None:
                raise AnswerError("A superscript power must be a whole number, like 10\u207b\u00b3", pos + 1, text)
            tokens.append(Token("op", "^", pos + 1, space, newline))
            for k, sign in enumerate(m.group(1)):
                tokens.append(Token("op", sign, pos + 1 + k))
            tokens.append(Token("number", m.group(2), pos + 1 + len(m.group(1))))
            space = newline = False
            pos = end
            continue
        m = _TOKEN.match(plain, pos)
        if m is None:
            hint = ""
            if ch in "'\"":
                hint = "; answers are numbers or formulas, not quoted text"
            elif ch == "=":
                hint = "; write only the value, not an equation"
            elif ch in "._" or ch.isalpha():
                hint = "; names are plain letters and digits, like q1 or theta"
            raise AnswerError(f"Your answer contains {_describe(text[pos])}, which is not allowed{hint}", pos + 1, text)
        kind = m.lastgroup
        if kind == "space":
            space = True
            newline = newline or "\n" in m.group()
        else:
            value = m.group().replace("\x1f", "")  # 2 029.5 (a thin space between digit groups) is 2029.5
            if kind == "number" and len(value) > limits.max_literal_digits:
                raise AnswerError(
                    f"The number starting '{value[:12]}...' has {len(value)} characters; "
                    f"the limit is {limits.max_literal_digits}",
                    pos + 1, text,
                )
            tokens.append(Token(kind, value, pos + 1, space, newline))
            space = newline = False
        pos = m.end()
    tokens.append(Token("end", "", n + 1, space, newline))
    return tokens
