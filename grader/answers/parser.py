"""A recursive-descent parser for answers, written for hostile input.

Grammar (``^`` and ``**`` are the same operator; ``deg`` and ``°`` mark degrees)::

    expr    := term (("+" | "-") term)*
    term    := unary (("*" | "/") unary | <implicit> unary | "deg")*
    unary   := ("-" | "+") unary | power
    power   := primary (("^" | "**") unary)?
    primary := number | constant | variable | function "(" expr ("," expr)* ")"
             | function "^" number "(" expr ")"            -- sin^2(x) = sin(x)^2
             | "(" expr ")"
             | "[" items "]"                               -- vector; matrix if items are rows
             | "{" items "}"                               -- set

Implicit multiplication is read only where it is unambiguous: before a name or an
opening parenthesis (``2pi``, ``3(q1+q2)``, ``2 q1``, ``(a)(b)``, ``l2 (q1 + q2)``),
never between two numbers, and not in ``q1(q2)``, which could mean a function. Brackets with commas separate items by commas (``[[1, 2], [3, 4]]``); brackets
with semicolons or without commas follow MATLAB: rows end at ``;`` or at a line
break, and white space separates items (``[1 2; 3 4]``, ``[1 -2]`` is two items,
``[1 - 2]`` one).
When the variables include ``q1, q2, ...``, the course shorthands ``c1 = cos(q1)``,
``s23 = sin(q2 + q3)`` are read as what they stand for (unless declared themselves). Names come from a whitelist (:mod:`.functions`) and the part's declared
variables; anything else is an error that says what was expected and where.
The parser bounds length, nesting depth, tree depth and node count.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from .errors import AnswerError
from .functions import CONSTANTS, FUNCTIONS, MISTAKEN_NAMES
from .lexer import Token, tokenize
from .limits import DEFAULT_LIMITS, Limits
from .nodes import NODE_TYPES, BinOp, Call, Degrees, ListNode, Name, Neg, Node, Num, SetNode

__all__ = ["parse_tree"]

_MAX_TREE_DEPTH = 200
_SHORTHAND = re.compile(r"^([cs])([1-9]+)$")
_OPENERS, _CLOSERS = "([{", ")]}"


class _Parser:
    def __init__(self, text: str, variables: frozenset[str], limits: Limits):
        self.text = text
        self.tokens = tokenize(text, limits)
        self.i = 0
        self.variables = variables
        self.limits = limits
        self.nesting = 0
        self.nodes = 0
        self.matlab = False  # inside [...] where white space separates items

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
        children = [f for f in fields if isinstance(f, NODE_TYPES)]
        children += [a for f in fields if isinstance(f, tuple) for a in f]
        depth = 1 + max((c.depth for c in children), default=0)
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
        node = self.expr()
        tok = self.peek()
        if tok.kind != "end":
            if tok.text in ")]}":
                raise self.error(f"Unexpected '{tok.text}': it closes nothing", tok)
            raise self.error(f"Unexpected '{tok.text}'", tok)
        return node

    def expr(self) -> Node:
        node = self.term()
        while (tok := self.peek()).kind == "op" and tok.text in "+-":
            if self.matlab and tok.space_before and not self.tokens[self.i + 1].space_before:
                return node  # [1 -2]: a new item that starts with a sign
            self.advance()
            node = self.make(BinOp, tok.text, node, self.term(), column=tok.column)
        return node

    def term(self) -> Node:
        node = self.unary()
        while True:
            tok = self.peek()
            if tok.kind == "op" and tok.text in ("*", "/"):
                self.advance()
                node = self.make(BinOp, tok.text, node, self.unary(), column=tok.column)
            elif tok.kind == "name" and tok.text == "deg":
                self.advance()
                node = self.make(Degrees, node, column=tok.column)
            elif tok.kind == "name" or (tok.kind == "op" and tok.text in "(["):
                if self.matlab and tok.space_before:
                    return node  # [a b]: the next item
                node = self.make(BinOp, "*", node, self.unary(), column=tok.column)
            elif tok.kind == "number":
                if self.matlab and tok.space_before:
                    return node
                raise self.error(
                    f"Put an operator before the number '{tok.text}' (for example '*')", tok
                )
            else:
                return node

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
            inner = self.expr()
            self.expect(")", tok)
            self.matlab = saved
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
        self.matlab = saved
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
        items: list[Node] = []
        if not (self.peek().kind == "op" and self.peek().text == "}"):
            items.append(self.expr())
            while self.peek().kind == "op" and self.peek().text == ",":
                self.advance()
                items.append(self.expr())
        self.expect("}", opening)
        self.matlab = saved
        self.leave()
        return self.make(SetNode, tuple(items), column=opening.column)

    def shorthand(self, tok: Token) -> Node | None:
        """``c12`` -> ``cos(q1 + q2)`` when q1 and q2 are declared."""
        m = _SHORTHAND.match(tok.text)
        if not m:
            return None
        names = [f"q{d}" for d in m.group(2)]
        if len(set(names)) != len(names) or not all(n in self.variables for n in names):
            return None  # c11 is not a shorthand of the course
        arg: Node = self.make(Name, names[0], column=tok.column)
        for n in names[1:]:
            arg = self.make(BinOp, "+", arg, self.make(Name, n, column=tok.column), column=tok.column)
        func = "cos" if m.group(1) == "c" else "sin"
        return self.make(Call, func, (arg,), column=tok.column)

    def name(self, tok: Token) -> Node:
        name = tok.text
        nxt = self.peek()
        if name in FUNCTIONS:
            return self.call(tok)
        if name == "deg":
            raise self.error("'deg' must follow a number, as in 30 deg", tok)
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
            raise self.error(
                f"{func} takes {arity} argument{'s' if arity > 1 else ''}, got {len(args)}", tok
            )
        node = self.make(Call, func, tuple(args), column=tok.column)
        if power is not None:
            node = self.make(BinOp, "^", node, power, column=power.column)
        return node


def parse_tree(text: str, variables: Iterable[str] = (), limits: Limits = DEFAULT_LIMITS) -> Node:
    """Parse a student's text into an expression tree, or raise :class:`AnswerError`.

    >>> parse_tree("30 deg")
    Degrees(operand=Num(value=30.0, text='30', column=1, depth=1), column=4, depth=2)
    >>> parse_tree("2*(3))")
    Traceback (most recent call last):
    ...
    grader.answers.errors.AnswerError: Unexpected ')': it closes nothing (at column 6)
    """
    names = frozenset(variables)
    clash = names & (FUNCTIONS.keys() | {"deg"})
    if clash:
        raise ValueError(f"Expected variable names that are not function names, got {sorted(clash)}")
    return _Parser(text, names, limits).parse()
