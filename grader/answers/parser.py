"""A recursive-descent parser for answers, written for hostile input.

Grammar (``^`` and ``**`` are the same operator)::

    expr    := term (("+" | "-") term)*
    term    := unary (("*" | "/") unary | <implicit> unary)*
    unary   := ("-" | "+") unary | power
    power   := primary (("^" | "**") unary)?
    primary := number | constant | variable | function "(" expr ("," expr)* ")"
             | function "^" number "(" expr ")"            -- sin^2(x) = sin(x)^2
             | unit                                          -- 30 deg is 30*deg (units.py)
             | "(" expr ")" | "(" expr ("," expr)+ ")"    -- a vector written (1.5, -2)
             | "[" items "]"                               -- vector; matrix if items are rows
             | "{" items "}"                               -- set

Implicit multiplication is read only where it is unambiguous: before a name or an
opening parenthesis (``2pi``, ``3(q1+q2)``, ``2 q1``, ``(a)(b)``, ``l2 (q1 + q2)``),
never between two numbers, and not in ``q1(q2)``, which could mean a function. Brackets with commas separate items by commas (``[[1, 2], [3, 4]]``); brackets
with semicolons or without commas follow MATLAB: rows end at ``;`` or at a line
break, and white space separates items (``[1 2; 3 4]``, ``[1 -2]`` is two items,
``[1 - 2]`` one).
When the variables include ``q1, q2, ...``, the course shorthands ``c1 = cos(q1)``,
``s23 = sin(q2 + q3)`` are read as what they stand for (unless declared themselves). Names come from a whitelist (:mod:`.functions`), the part's declared
variables and the units of :mod:`.units`; anything else is an error that says what
was expected and where. The parser bounds length, nesting depth, tree depth and
node count.

Where a text has two plausible readings, it is refused with both, never guessed:

- ``1.5 e-3`` (``1.5e-3`` or ``1.5*e - 3``?), ``1.2*10-3`` (``1.2e-3`` or ``12 - 3``?);
- decimal commas: in a single value ``0,0015`` is 0.0015, but ``1,500`` (1.5 or
  1500?) is refused; inside brackets commas separate entries, and a bracket that
  mixes ``1,5`` with ``, `` is refused (unless the exam declares ``decimal_comma``,
  when a comma between digits is decimal everywhere and entries are separated by
  ``;``, spaces or a comma followed by a space);
- ``[1 -2, 3]``: one entry ``1 - 2`` or two?
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from .errors import AnswerError
from . import units
from .functions import CONSTANTS, FUNCTIONS, MISTAKEN_NAMES
from .lexer import Token, tokenize
from .limits import DEFAULT_LIMITS, Limits
from .nodes import NODE_TYPES, BinOp, Call, ListNode, Name, Neg, Node, Num, SetNode, UnitSymbol, is_unit

__all__ = ["parse_tree"]

_MAX_TREE_DEPTH = 200
_SHORTHAND = re.compile(r"^([cs])([1-9]+)$")
_UNIT_POWER = re.compile(r"^([A-Za-z]+)([23])$")  # m2, s2: a power flattened by a PDF copy
_OPENERS, _CLOSERS = "([{", ")]}"
_TIMES_SIGNS = "\u00d7\u22c5\u00b7\u2219"  # a typographic times before 10: scientific notation
_CONTEXTS = ("scalar", "array", "collection")
_EXPONENT_NAME = re.compile(r"^[eE]\d+$")


def _is_call(rest: list[Token]) -> bool:
    """The tokens after a function name open its call: ``(``, or ``^2 (`` as in sin^2(x)."""
    if rest and rest[0].kind == "op" and rest[0].text == "(":
        return True
    return (len(rest) >= 3 and rest[0].kind == "op" and rest[0].text in ("^", "**") and rest[1].kind == "number"
            and rest[2].kind == "op" and rest[2].text == "(")


def _digits(tok: Token) -> bool:
    return tok.kind == "number" and tok.text.isdigit()


class _Parser:
    def __init__(self, text: str, variables: frozenset[str], limits: Limits, context: str = "scalar",
                 decimal_comma: bool = False):
        self.text = text
        self.variables = variables
        self.limits = limits
        self.decimal_comma = decimal_comma
        self.tokens = self.rewrite(tokenize(text, limits), context)
        self.i = 0
        self.nesting = 0
        self.nodes = 0
        self.matlab = False  # inside [...] where white space separates items
        self.in_commas = False  # inside [...] (or a tuple) where commas separate items
        self.context = context
        self.term_start = -1  # index of the token a term starts at
        self.has_units = False  # a unit was read (else the answer's dimension is None)

    # -- token rewriting: readings that need a look at the neighbours ------------
    def rewrite(self, tokens: list[Token], context: str) -> list[Token]:
        """Decimal commas, ``x 10^``, pasted ``× 10−3``, and the refusals of readings
        with two plausible meanings."""
        out: list[Token] = []
        stack: list[str] = []  # what each open bracket is: "[", "{", "f(" (arguments), "(" (grouping)
        level_commas: list[list[str]] = [[]]  # per open level: "tight" (1,5) or "spaced" (1, 5) commas
        i = 0
        while i < len(tokens):
            tok = tokens[i]
            prev = out[-1] if out else None
            nxt = tokens[i + 1] if i + 1 < len(tokens) else tok
            if tok.kind == "op" and tok.text in _OPENERS:
                if tok.text == "(" and prev is not None and prev.kind == "name" and prev.text in FUNCTIONS:
                    stack.append("f(")
                else:
                    stack.append(tok.text)
                level_commas.append([])
            elif tok.kind == "op" and tok.text in _CLOSERS:
                self.check_commas(level_commas.pop() if len(level_commas) > 1 else [], tok)
                if stack:
                    stack.pop()
            elif tok.kind == "op" and tok.text == "," and prev is not None:
                tight = (prev.kind == "number" and "e" not in prev.text.lower() and not tok.space_before
                         and nxt.kind == "number" and not nxt.space_before and nxt.text[:1].isdigit())
                top = stack[-1] if stack else ("(" if context == "scalar" else "[")
                separating = top in ("[", "{", "f(") or (top == "(" and context != "scalar")
                if tight and (self.decimal_comma or not separating):
                    merged = self.decimal(prev, nxt, tok)
                    out[-1] = merged
                    i += 2
                    continue
                level_commas[-1].append(("tight" if tight else "spaced" if nxt.space_before else "plain", tok))
            elif (tok.kind == "op" and tok.text == "-" and prev is not None and nxt.kind == "name"
                  and not tok.space_before and not nxt.space_before and self.is_unit(prev, tokens[i:i + 3])
                  and self.is_unit(nxt, tokens[i + 2:i + 5])):
                out.append(Token("op", "*", tok.column))  # N-m: a hyphenated unit is a product
                i += 1
                continue
            elif tok.kind == "name" and tok.text in ("x", "X", "x10", "X10") and prev is not None \
                    and prev.kind == "number":
                rewritten = self.times_ten(tokens, i, tok)
                if rewritten is not None:
                    out.extend(rewritten)
                    i += 1
                    continue
            elif tok.kind == "number" and tok.text == "10" and prev is not None and prev.kind == "op" \
                    and prev.text == "*" and nxt.kind == "op" and nxt.text in "+-" and not nxt.space_before:
                after = tokens[i + 2] if i + 2 < len(tokens) else nxt
                if _digits(after) and not after.space_before:
                    if self.text[prev.column - 1] in _TIMES_SIGNS:  # 1.2 × 10−3 pasted from a PDF: 10^-3
                        out.append(tok)
                        out.append(Token("op", "^", nxt.column))
                        i += 1
                        continue
                    start = out[-2].column if len(out) > 1 else prev.column
                    written = self.text[start - 1:after.column - 1 + len(after.text)].strip()
                    raise AnswerError(
                        f"'{written}' could mean a power of ten or a subtraction: write *10^{nxt.text}{after.text} "
                        f"(or e{nxt.text}{after.text}) for the power, or put spaces around '{nxt.text}' to subtract",
                        nxt.column, self.text)
            out.append(tok)
            i += 1
        self.check_commas(level_commas[0], out[-1])
        return out

    def decimal(self, whole: Token, fraction: Token, comma: Token) -> Token:
        """``1,5`` read as 1.5 (a decimal comma); ``1,500`` refused (1.5 or 1500?)."""
        if "." in whole.text:
            raise AnswerError(f"The number '{whole.text},{fraction.text}' has both a point and a comma; "
                              "write it with one decimal point and no thousands separator, like 1500.25",
                              whole.column, self.text)
        digits = re.match(r"\d+", fraction.text).group()
        if (not self.decimal_comma and len(digits) == 3 and digits == fraction.text and 1 <= len(whole.text) <= 3
                and not whole.text.startswith("0")):
            raise AnswerError(f"'{whole.text},{fraction.text}' could be {whole.text}.{fraction.text} (a decimal "
                              f"comma) or {whole.text}{fraction.text} (a thousands separator): write "
                              f"{whole.text}.{fraction.text} or {whole.text}{fraction.text}", whole.column, self.text)
        return Token("number", f"{whole.text}.{fraction.text}", whole.column, whole.space_before,
                     whole.newline_before)

    def check_commas(self, commas: list, at: Token) -> None:
        kinds = {k for k, _ in commas}
        if "tight" in kinds and "spaced" in kinds and not self.decimal_comma:
            tok = next(t for k, t in commas if k == "tight")
            raise AnswerError("Your answer mixes commas between digits (like 1,5) with commas that separate "
                              "entries or arguments: if you write decimal commas, use decimal points here "
                              "([1.5, 2.5], atan2(0.5, 1)), or separate entries with ';' or spaces", tok.column, self.text)

    def times_ten(self, tokens: list[Token], i: int, tok: Token) -> list[Token] | None:
        """``1.2 x 10^-5`` is ``1.2*10^-5`` (when no variable is called x)."""
        split = tok.text in ("x10", "X10")
        follow = tokens[i + 1] if i + 1 < len(tokens) else tok
        if split:
            ok = follow.kind == "op" and follow.text in ("^", "**")
        else:
            after = tokens[i + 2] if i + 2 < len(tokens) else follow
            ok = follow.kind == "number" and follow.text == "10" and after.kind == "op" and after.text in ("^", "**")
        if not ok:
            return None
        if tok.text[0] in self.variables:
            raise AnswerError(f"'{tok.text[0]}' is a variable of this part: write * for a product, as in 1.2*10^-5",
                              tok.column, self.text)
        times = Token("op", "*", tok.column, tok.space_before, tok.newline_before)
        return [times, Token("number", "10", tok.column + 1)] if split else [times]

    # -- helpers -----------------------------------------------------------------
    def peek(self) -> Token:
        return self.tokens[self.i]

    def advance(self) -> Token:
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def error(self, message: str, tok: Token) -> AnswerError:
        return AnswerError(message, tok.column, self.text)

    def make(self, cls, *fields, column: int):
        self.nodes += 1
        if self.nodes > self.limits.max_nodes:
            raise AnswerError(
                f"Your answer is too long: more than {self.limits.max_nodes} numbers, names "
                "and operations", column, self.text,
            )
        deepest = 0
        for f in fields:
            if isinstance(f, NODE_TYPES):
                deepest = max(deepest, f.depth)
            elif type(f) is tuple and f and isinstance(f[0], NODE_TYPES):  # items and arguments
                deepest = max(deepest, *(a.depth for a in f))
        depth = 1 + deepest
        if depth > _MAX_TREE_DEPTH:
            raise AnswerError(
                f"Your answer chains more than {_MAX_TREE_DEPTH} operations; simplify it",
                column, self.text,
            )
        return cls(*fields, column=column, depth=depth)

    def enter(self, tok: Token) -> None:
        self.nesting += 1
        if self.nesting > self.limits.max_depth:
            raise self.error(
                f"Your answer is nested more than {self.limits.max_depth} levels deep", tok
            )

    def leave(self) -> None:
        self.nesting -= 1

    def expect(self, text: str, opening: Token | None = None) -> Token:
        tok = self.peek()
        if tok.kind == "op" and tok.text == text:
            return self.advance()
        where = f" to close the '{opening.text}' at column {opening.column}" if opening else ""
        found = "the end of your answer" if tok.kind == "end" else f"'{tok.text}'"
        raise self.error(f"Expected '{text}'{where}, found {found}", tok)

    # -- grammar -----------------------------------------------------------------
    def parse(self) -> Node:
        if self.peek().kind == "end":
            raise AnswerError("Your answer is empty", None, self.text)
        first = self.peek()
        node = self.expr()
        tok = self.peek()
        if tok.kind == "op" and tok.text == "," and self.context == "array":  # 1.5, -2 : a vector
            node = self.tuple_items(node, first)
            tok = self.peek()
        elif tok.kind == "op" and tok.text == "," and self.context == "collection":  # 0, pi : a set
            items = self.tuple_items(node, first).items
            node = self.make(SetNode, items, column=first.column)
            tok = self.peek()
        if tok.kind != "end":
            if tok.text in ")]}":
                raise self.error(f"Unexpected '{tok.text}': it closes nothing", tok)
            if tok.text == ",":
                raise self.error("Unexpected ',': this part asks for one value (for a decimal comma, write "
                                 "the digits on both sides without spaces, like 0,5)", tok)
            raise self.error(f"Unexpected '{tok.text}'", tok)
        return node

    def tuple_items(self, first: Node, opening: Token) -> Node:
        """``(1.5, -2)``: the items after the first, as a vector (or a matrix of rows)."""
        items = [first]
        saved, self.in_commas = self.in_commas, True
        while self.peek().kind == "op" and self.peek().text == ",":
            self.advance()
            items.append(self.expr())
        self.in_commas = saved
        return self.make(ListNode, tuple(items), column=opening.column)

    def expr(self) -> Node:
        node = self.term()
        while (tok := self.peek()).kind == "op" and tok.text in "+-":
            if tok.space_before and not self.tokens[self.i + 1].space_before:
                if self.matlab:
                    return node  # [1 -2]: a new item that starts with a sign
                if self.in_commas:
                    nxt = self.tokens[self.i + 1]
                    raise self.error(
                        f"Inside brackets '{tok.text}{nxt.text}' after a space could start a new entry or "
                        f"subtract: write '{tok.text} {nxt.text}' to subtract, or a comma before it for a "
                        "new entry", tok)
            self.advance()
            node = self.make(BinOp, tok.text, node, self.term(), column=tok.column)
        return node

    def term(self) -> Node:
        saved, self.term_start = self.term_start, self.i
        node = self.unary()
        self.term_start = saved
        while True:
            tok = self.peek()
            if tok.kind == "op" and tok.text in ("*", "/"):
                self.advance()
                node = self.product(tok.text, node, self.unary(), tok.column)
            elif tok.kind == "name" or (tok.kind == "op" and tok.text in "(["):
                if tok.kind == "name" and tok.text in ("e", "E") or _EXPONENT_NAME.match(tok.text):
                    self.euler_or_exponent(tok)
                if self.matlab and tok.space_before and not self.is_unit(tok, self.tokens[self.i + 1:self.i + 4]):
                    return node  # [a b]: the next item
                node = self.product("*", node, self.unary(), tok.column)
            elif tok.kind == "number":
                if tok.text == "1" and self.is_per_unit():  # 5 1/s
                    self.advance()
                    continue
                if self.matlab and tok.space_before:
                    return node
                before = self.tokens[self.i - 1]
                if before.kind == "number" and tok.space_before and len(tok.text) == 3 and tok.text.isdigit():
                    raise self.error(f"'{before.text} {tok.text}': if this is one number, write it without the "
                                     f"space ({before.text}{tok.text}); otherwise put an operator between them", tok)
                raise self.error(
                    f"Put an operator before the number '{tok.text}' (for example '*')", tok
                )
            else:
                return node

    def product(self, op: str, left: Node, right: Node, column: int) -> Node:
        """``left op right``; a unit after a set applies to each element (``{0, pi} rad``)."""
        if isinstance(left, SetNode) and is_unit(right):
            return self.make(SetNode, tuple(self.make(BinOp, op, item, right, column=column) for item in left.items),
                             column=left.column)
        return self.make(BinOp, op, left, right, column=column)

    def transposes(self, base: Node) -> bool:
        """A transpose follows: ``'`` or ``^T`` (when T is not a variable) after brackets."""
        tok = self.peek()
        if tok.kind == "op" and tok.text == "'":
            return True
        if tok.kind == "op" and tok.text in ("^", "**") and isinstance(base, ListNode):
            after = self.tokens[self.i + 1]
            if after.kind == "name" and after.text == "T" and "T" not in self.variables:
                self.advance()  # the ^; the T is taken by the caller
                return True
        return False

    def transpose(self, node: Node, tok: Token) -> Node:
        """``[a b; c d]'`` and ``[a, b]^T``: rows become columns (a vector's
        orientation does not matter to grading, a matrix's does)."""
        if not isinstance(node, ListNode):
            raise self.error("Only a vector or matrix in brackets can be transposed", tok)
        items = node.items
        if items and all(isinstance(r, ListNode) for r in items):
            width = len(items[0].items)
            if any(len(r.items) != width for r in items):
                return node  # shape_of names the rows of different lengths
            columns = [tuple(r.items[j] for r in items) for j in range(width)]
            if width == 1:
                return self.make(ListNode, columns[0], column=node.column)
            return self.make(ListNode, tuple(self.make(ListNode, c, column=node.column) for c in columns),
                             column=node.column)
        return self.make(ListNode, tuple(self.make(ListNode, (x,), column=node.column) for x in items),
                         column=node.column)

    def euler_or_exponent(self, tok: Token) -> None:
        """Refuse ``1.5 e-3`` and ``1.5 E3``: a power of ten, or Euler's number?"""
        before = self.tokens[self.i - 1] if self.i else None
        if before is None or before.kind != "number":
            return
        after = self.tokens[self.i + 1]
        signed = (after.kind == "op" and after.text in "+-" and self.i + 2 < len(self.tokens)
                  and self.tokens[self.i + 2].kind == "number")
        if not (signed or after.kind == "number" or _EXPONENT_NAME.match(tok.text)):
            return
        raise self.error(
            f"'{before.text} {tok.text}...' could be a power of ten or Euler's number e: write "
            f"{before.text}e-3 style with no spaces for a power of ten, or {before.text}*e for e", tok)

    def is_unit(self, tok: Token, rest: list[Token]) -> bool:
        """``tok`` names a unit here (not a variable, constant, function or shorthand);
        ``rest`` are the tokens after it (``sec(x)`` and ``sec^2(x)`` are the secant,
        ``3 sec`` and ``rad/sec²`` a time)."""
        if tok.kind != "name":
            return False
        text = tok.text
        if not units.is_unit_symbol(text):  # the common case, a variable or a function: one look-up
            m = _UNIT_POWER.match(text)
            if not (m and units.is_unit_symbol(m.group(1))):
                return False
        if text in self.variables or text in CONSTANTS:
            return False
        if text in FUNCTIONS and not (text == "sec" and not _is_call(rest)):
            return False
        return self.shorthand_names(text) is None

    def is_per_unit(self) -> bool:
        """``1/s`` after a value: ``5 1/s``."""
        if self.i + 3 >= len(self.tokens):
            return False
        nxt, after = self.tokens[self.i + 1], self.tokens[self.i + 2]
        return nxt.kind == "op" and nxt.text == "/" and self.is_unit(after, self.tokens[self.i + 3:self.i + 6])

    def unary(self) -> Node:
        tok = self.peek()
        if tok.kind == "op" and tok.text in "+-":
            self.advance()
            self.enter(tok)
            operand = self.unary()
            self.leave()
            return operand if tok.text == "+" else self.make(Neg, operand, column=tok.column)
        return self.power()

    def power(self) -> Node:
        base = self.primary()
        while self.transposes(base):
            base = self.transpose(base, self.advance())
        tok = self.peek()
        if tok.kind == "op" and tok.text in ("^", "**"):
            self.advance()
            self.enter(tok)
            exponent = self.unary()
            self.leave()
            if isinstance(exponent, Num) and abs(exponent.value) > self.limits.max_exponent:
                raise self.error(
                    f"The exponent {exponent.text} is too large (the limit is "
                    f"{self.limits.max_exponent:g})", tok,
                )
            return self.make(BinOp, "^", base, exponent, column=tok.column)
        return base

    def primary(self) -> Node:
        tok = self.advance()
        if tok.kind == "number":
            return self.make(Num, float(tok.text), tok.text, column=tok.column)
        if tok.kind == "name":
            return self.name(tok)
        if tok.kind == "op" and tok.text == "(":
            self.enter(tok)
            saved, self.matlab = self.matlab, False
            saved_commas, self.in_commas = self.in_commas, False
            inner = self.expr()
            if self.peek().kind == "op" and self.peek().text == ",":  # (1.5, -2): a vector
                inner = self.tuple_items(inner, tok)
            self.expect(")", tok)
            self.matlab, self.in_commas = saved, saved_commas
            self.leave()
            return inner
        if tok.kind == "op" and tok.text == "[":
            return self.bracket(tok)
        if tok.kind == "op" and tok.text == "{":
            return self.braces(tok)
        if tok.kind == "end":
            raise self.error("Your answer ends too early: a number or a name is missing", tok)
        if tok.text in ")]}":
            raise self.error(f"Unexpected '{tok.text}': a number or a name is missing before it", tok)
        raise self.error(f"Unexpected '{tok.text}': a number or a name is missing before it", tok)

    def separators(self) -> set[str]:
        """The separators at the top level of the bracket that starts at the current token."""
        found, depth = set(), 0
        for tok in self.tokens[self.i:]:
            if tok.kind == "end":
                break
            if tok.kind == "op":
                if tok.text in _OPENERS:
                    depth += 1
                elif tok.text in _CLOSERS:
                    if depth == 0:
                        break
                    depth -= 1
                elif depth == 0 and tok.text in ",;":
                    found.add(tok.text)
        return found

    def bracket(self, opening: Token) -> Node:
        self.enter(opening)
        saved = self.matlab
        if self.peek().kind == "op" and self.peek().text == "]":
            self.advance()
            self.leave()
            return self.make(ListNode, (), column=opening.column)
        seps = self.separators()
        self.matlab = ";" in seps or "," not in seps
        saved_commas, self.in_commas = self.in_commas, not self.matlab
        rows: list[list[Node]] = [[]]
        while True:
            rows[-1].append(self.expr())
            tok = self.peek()
            if tok.kind == "op" and tok.text == ",":
                self.advance()
            elif tok.kind == "op" and tok.text == ";" and self.matlab:
                self.advance()
                rows.append([])
            elif tok.kind == "op" and tok.text == "]":
                break
            elif self.matlab and tok.space_before and tok.kind != "end":
                if tok.newline_before:  # a line break ends a row, as in MATLAB
                    rows.append([])
                continue
            else:
                self.expect("]", opening)
        self.advance()
        self.matlab, self.in_commas = saved, saved_commas
        self.leave()
        if len(rows) == 1 and ";" not in seps:
            return self.make(ListNode, tuple(rows[0]), column=opening.column)
        # [[1 2]; [3 4]]: rows written as bracketed lists are those rows
        rows = [list(r[0].items) if len(r) == 1 and isinstance(r[0], ListNode) else r for r in rows]
        return self.make(ListNode, tuple(self.make(ListNode, tuple(r), column=opening.column) for r in rows),
                         column=opening.column)

    def braces(self, opening: Token) -> Node:
        self.enter(opening)
        saved, self.matlab = self.matlab, False
        saved_commas, self.in_commas = self.in_commas, True
        items: list[Node] = []
        if not (self.peek().kind == "op" and self.peek().text == "}"):
            items.append(self.expr())
            while self.peek().kind == "op" and self.peek().text == ",":
                self.advance()
                items.append(self.expr())
        self.expect("}", opening)
        self.matlab, self.in_commas = saved, saved_commas
        self.leave()
        return self.make(SetNode, tuple(items), column=opening.column)

    def shorthand(self, tok: Token) -> Node | None:
        """``c12`` -> ``cos(q1 + q2)`` when q1 and q2 are declared."""
        names = self.shorthand_names(tok.text)
        if names is None:
            return None
        arg: Node = self.make(Name, names[0], column=tok.column)
        for n in names[1:]:
            arg = self.make(BinOp, "+", arg, self.make(Name, n, column=tok.column), column=tok.column)
        func = "cos" if tok.text[0] == "c" else "sin"
        return self.make(Call, func, (arg,), column=tok.column)

    def shorthand_names(self, text: str) -> list[str] | None:
        m = _SHORTHAND.match(text)
        if not m:
            return None
        names = [f"q{d}" for d in m.group(2)]
        if len(set(names)) != len(names) or not all(n in self.variables for n in names):
            return None  # c11 is not a shorthand of the course
        return names

    def unit(self, tok: Token) -> Node:
        self.has_units = True
        unit = units.lookup(tok.text)
        if unit is not None:
            return self.make(UnitSymbol, unit.text, unit.factor, unit.dims, column=tok.column)
        m = _UNIT_POWER.match(tok.text)  # s2 pasted from a PDF's s²
        base = units.lookup(m.group(1))
        leaf = self.make(UnitSymbol, base.text, base.factor, base.dims, column=tok.column)
        exponent = self.make(Num, float(m.group(2)), m.group(2), column=tok.column + len(m.group(1)))
        return self.make(BinOp, "^", leaf, exponent, column=tok.column)

    def name(self, tok: Token) -> Node:
        name = tok.text
        nxt = self.peek()
        if self.is_unit(tok, self.tokens[self.i:self.i + 3]):
            if self.i - 1 == self.term_start and not (nxt.kind == "op" and nxt.text in "/^*"):
                raise self.error(f"'{name}' is a unit: it must follow a number, as in 30 {name}", tok)
            return self.unit(tok)
        if name in FUNCTIONS:
            return self.call(tok)
        if name in self.variables or name in CONSTANTS:
            if nxt.kind == "op" and nxt.text == "(" and not nxt.space_before:  # q1(q2): a call or a product?
                kind = "a constant" if name in CONSTANTS else "a variable"
                raise self.error(f"'{name}' is {kind}, not a function: write {name}*(...)", nxt)
            return self.make(Name, name, column=tok.column)
        expanded = self.shorthand(tok)
        if expanded is not None:
            return expanded
        raise self.error(self.unknown_name(name), tok)

    def unknown_name(self, name: str) -> str:
        if name in MISTAKEN_NAMES:
            return f"Your answer uses '{name}': {MISTAKEN_NAMES[name]}"
        if name.startswith("_"):
            return f"'{name}' is not allowed in an answer"
        allowed = sorted(self.variables)
        if allowed:
            listed = ", ".join(allowed[:12]) + (", ..." if len(allowed) > 12 else "")
            return f"Unknown name '{name}'; this answer may use {listed}, pi, e and functions like sin(...)"
        return f"Unknown name '{name}'; this answer is a number (you may use pi, e and functions like sqrt(...))"

    def call(self, tok: Token) -> Node:
        func, arity = tok.text, FUNCTIONS[tok.text]
        power: Node | None = None
        nxt = self.peek()
        if nxt.kind == "op" and nxt.text in ("^", "**"):  # sin^2(x)
            self.advance()
            exp_tok = self.advance()
            if exp_tok.kind != "number":
                raise self.error(f"After '{func}^' write a number, as in {func}^2(x)", exp_tok)
            power = self.make(Num, float(exp_tok.text), exp_tok.text, column=exp_tok.column)
            nxt = self.peek()
        if not (nxt.kind == "op" and nxt.text == "("):
            if func == "sqrt" and power is None and self.text[tok.column - 1] == "\u221a" and nxt.kind in ("number", "name"):
                return self.make(Call, func, (self.primary(),), column=tok.column)  # √2
            raise self.error(f"Put the argument of {func} in parentheses, as in {func}(x)", nxt)
        opening = self.advance()
        self.enter(opening)
        saved, self.matlab = self.matlab, False
        args = [self.expr()]
        while (sep := self.peek()).kind == "op" and sep.text == ",":
            self.advance()
            args.append(self.expr())
        self.expect(")", opening)
        self.matlab = saved
        self.leave()
        if len(args) != arity:
            hint = (" (inside a function, commas separate the arguments: write decimal points, like 0.5)"
                    if len(args) > arity else "")
            raise self.error(
                f"{func} takes {arity} argument{'s' if arity > 1 else ''}, got {len(args)}{hint}", tok
            )
        node = self.make(Call, func, tuple(args), column=tok.column)
        if power is not None:
            node = self.make(BinOp, "^", node, power, column=power.column)
        return node


def parse_tree(text: str, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS, *,
               context: str = "scalar", decimal_comma: bool = False) -> Node:
    """Parse a student's text into an expression tree, or raise :class:`AnswerError`.

    ``context`` is what the part asks for: ``"scalar"`` (a comma between digits at the
    top level is a decimal comma), ``"array"`` (``1.5, -2`` is a vector) or
    ``"collection"``. ``decimal_comma``: the class writes decimal commas (the exam
    says so), so a comma between digits is decimal everywhere.

    >>> from grader.answers.nodes import to_text
    >>> to_text(parse_tree("30 deg")), to_text(parse_tree("0,0015")), to_text(parse_tree("(1.5, -2)"))
    ('30 deg', '0.0015', '[1.5, -2]')
    >>> parse_tree("2*(3))")
    Traceback (most recent call last):
    ...
    grader.answers.errors.AnswerError: Unexpected ')': it closes nothing (at column 6)
    """
    names = frozenset(variables)
    clash = names & FUNCTIONS.keys()
    if clash:
        raise ValueError(f"Expected variable names that are not function names, got {sorted(clash)}")
    return parse_with_units(text, names, limits, context=context, decimal_comma=decimal_comma)[0]


def parse_with_units(text: str, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS, *,
                     context: str = "scalar", decimal_comma: bool = False) -> tuple[Node, bool]:
    """:func:`parse_tree`, and whether the answer names any unit (when it does not,
    its dimension need not be worked out)."""
    if context not in _CONTEXTS:
        raise ValueError(f"Expected a context among {_CONTEXTS}, got {context!r}")
    parser = _Parser(text, frozenset(variables), limits, context, decimal_comma)
    return parser.parse(), parser.has_units
