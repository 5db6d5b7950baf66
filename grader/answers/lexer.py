"""Tokenizer of student answers: a whitelist of characters, each token with its column."""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from .errors import AnswerError
from .limits import DEFAULT_LIMITS, Limits

# Typographic characters students paste from PDFs, read as what they obviously mean.
_ALIASES = {
    "\u2212": "-",  # minus sign
    "\u2013": "-",  # en dash
    "\u00d7": "*",  # multiplication sign
    "\u22c5": "*",  # dot operator
    "\u00b7": "*",  # middle dot
    "\u03c0": "pi",  # Greek small pi
    "\u00b0": "deg",  # degree sign
}

_TOKEN = re.compile(
    r"""
    (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>\*\*|[-+*/^(),\[\]{};])
  | (?P<space>[ \t\r\n\u00a0\u2009\u202f\ufeff]+)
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


def tokenize(text: str, limits: Limits = DEFAULT_LIMITS) -> list[Token]:
    """Split an answer into tokens, or raise :class:`AnswerError` at the first bad character.

    >>> [t.text for t in tokenize("2pi/4096")]
    ['2', 'pi', '/', '4096', '']
    >>> [t.text for t in tokenize("30\u00b0")]
    ['30', 'deg', '']
    """
    if not isinstance(text, str):
        raise AnswerError(f"Your answer must be text, got {type(text).__name__}")
    if len(text) > limits.max_length:
        raise AnswerError(
            f"Your answer is {len(text):,} characters long; the limit is {limits.max_length:,}"
        )
    tokens: list[Token] = []
    pos, n = 0, len(text)
    space = newline = False
    while pos < n:
        ch = text[pos]
        if ch in _ALIASES:
            alias = _ALIASES[ch]
            kind = "name" if alias.isalpha() else "op"
            tokens.append(Token(kind, alias, pos + 1, space, newline))
            space = newline = False
            pos += 1
            continue
        m = _TOKEN.match(text, pos)
        if m is None:
            hint = ""
            if ch in "'\"":
                hint = "; answers are numbers or formulas, not quoted text"
            elif ch == "=":
                hint = "; write only the value, not an equation"
            elif ch in "._" or ch.isalpha():
                hint = "; names are plain letters and digits, like q1 or theta"
            raise AnswerError(f"Your answer contains {_describe(ch)}, which is not allowed{hint}", pos + 1, text)
        kind = m.lastgroup
        if kind == "space":
            space = True
            newline = newline or "\n" in m.group()
        else:
            value = m.group()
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
