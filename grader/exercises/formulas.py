"""Template formulas: the safe evaluator of what a template computes.

A template says in YAML what it computes (``compute:``, part answers, predicted
mistakes, checks, degeneracies, constraints, derived parameters), as formulas in a
small subset of Python's expression syntax::

    compute:
      eta_opt: transmissions.optimal_ratio(J_m, J_l)
      acc: "tau_max / (2 * sqrt(J_m * J_l))"
      T: "fk(q)[0:3, 3] if ok else zeros(3)"

The text is parsed with :func:`ast.parse` (parsing only) and checked against a
whitelist of node types; it is then evaluated by walking the tree here. Nothing is
ever passed to ``eval``, ``exec`` or ``compile``. What a formula may contain:

- numbers, ``True``/``False``, ``'strings'``, names (parameters, values computed
  above, and the constants ``pi``, ``e``, ``inf``);
- ``+ - * / // % ** ^ @``: ``^`` is the power, as in answers (never exclusive or),
  ``@`` the matrix product; unary ``-``/``+``/``not``; comparisons, also chained
  (of arrays: true when true for every entry); ``and``/``or``; ``a if condition else b``;
- lists ``[a, b]`` (a numpy float array when every entry is a number or an array of
  one shape, so ``[[1, 0], [0, 1]]`` is a matrix), tuples, indexing and slices
  (``v[0]``, ``M[0, 1]``, ``M[:, 2]``);
- public fields of a library result (``profile.T``, ``M.T``) and calls of the
  functions in :data:`FUNCTIONS` and of every public function of every module of
  :mod:`grader.robotics`, through its module name (``encoders.counts_per_turn(p, 4)``),
  with positional and keyword arguments.

Limits: 2,000 characters, 400 nodes, integer powers up to 1,000, and arrays built
here (``zeros``, ``linspace``, ...) up to 100,000 entries. Template formulas are
written by instructors, not students, but the same rule holds for both: nothing in
a template is run as code.
"""

from __future__ import annotations

import ast
import importlib
import io
import math
import pkgutil
from pathlib import Path
import tokenize
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

__all__ = ["CONSTANTS", "FUNCTIONS", "Formula", "FormulaError", "library_modules", "parse_formula"]

MAX_LENGTH = 2000
MAX_NODES = 400
MAX_EXPONENT = 1000
MAX_ENTRIES = 100_000


class FormulaError(ValueError):
    """A formula that cannot be read, or has no value for the data it was given."""


# -- the whitelist ---------------------------------------------------------------------

def _bounded(n) -> int:
    n = int(n)
    if not 0 <= n <= MAX_ENTRIES:
        raise FormulaError(f"an array of {n} entries is outside 0..{MAX_ENTRIES}")
    return n


def _shape(shape) -> tuple[int, ...]:
    dims = (shape,) if np.ndim(shape) == 0 else tuple(shape)
    dims = tuple(int(d) for d in dims)
    if math.prod(dims) > MAX_ENTRIES or any(d < 0 for d in dims):
        raise FormulaError(f"an array of shape {dims} is too large (at most {MAX_ENTRIES} entries)")
    return dims


def _min(*args):
    return np.min(args[0]) if len(args) == 1 else min(args)


def _max(*args):
    return np.max(args[0]) if len(args) == 1 else max(args)


def _round(x, ndigits=0):
    return np.round(x, int(ndigits)) if isinstance(x, np.ndarray) else round(float(x), int(ndigits))


def _floor(x):
    return np.floor(x) if isinstance(x, np.ndarray) else math.floor(x)


def _ceil(x):
    return np.ceil(x) if isinstance(x, np.ndarray) else math.ceil(x)


def _arange(start, stop=None, step=1.0):
    if stop is None:
        start, stop = 0.0, start
    _bounded(math.ceil((stop - start) / step))
    return np.arange(start, stop, step, dtype=float)


def _scalar(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _either(on_numbers: Callable, on_arrays: Callable) -> Callable:
    """``on_numbers`` (:mod:`math`: exact to the last bit as Python computes it, and an
    error outside the domain, never a silent nan) for plain numbers, numpy for arrays."""
    def f(*args):
        return on_numbers(*args) if all(_scalar(a) for a in args) else on_arrays(*args)

    f.__name__ = on_numbers.__name__
    return f


def _sign(x):
    x = float(x)
    return float((x > 0) - (x < 0))


FUNCTIONS: dict[str, Callable[..., Any]] = {
    # maths, on numbers and arrays alike
    "sin": _either(math.sin, np.sin), "cos": _either(math.cos, np.cos), "tan": _either(math.tan, np.tan),
    "asin": _either(math.asin, np.arcsin), "acos": _either(math.acos, np.arccos),
    "atan": _either(math.atan, np.arctan), "atan2": _either(math.atan2, np.arctan2),
    "sinh": _either(math.sinh, np.sinh), "cosh": _either(math.cosh, np.cosh), "tanh": _either(math.tanh, np.tanh),
    "sqrt": _either(math.sqrt, np.sqrt), "exp": _either(math.exp, np.exp), "log": _either(math.log, np.log),
    "log10": _either(math.log10, np.log10), "log2": _either(math.log2, np.log2),
    "abs": _either(abs, np.abs), "sign": _either(_sign, np.sign), "hypot": _either(math.hypot, np.hypot),
    "floor": _floor, "ceil": _ceil, "round": _round,
    "min": _min, "max": _max, "sum": np.sum, "len": len, "int": int, "float": float, "bool": bool,
    "list": lambda x: list(np.asarray(x).tolist()) if isinstance(x, np.ndarray) else list(x),
    "radians": _either(math.radians, np.radians), "degrees": _either(math.degrees, np.degrees),
    "deg2rad": _either(math.radians, np.radians), "rad2deg": _either(math.degrees, np.degrees),
    # arrays and linear algebra
    "array": lambda x: np.asarray(x, dtype=float), "vector": lambda *x: np.asarray(x, dtype=float),
    "matrix": lambda x: np.atleast_2d(np.asarray(x, dtype=float)),
    "zeros": lambda shape: np.zeros(_shape(shape)), "ones": lambda shape: np.ones(_shape(shape)),
    "eye": lambda n: np.eye(_bounded(n)), "linspace": lambda a, b, n=50: np.linspace(a, b, _bounded(n)),
    "arange": _arange, "norm": np.linalg.norm, "det": np.linalg.det, "inv": np.linalg.inv,
    "pinv": np.linalg.pinv, "rank": np.linalg.matrix_rank, "solve": np.linalg.solve, "eigvals": np.linalg.eigvals,
    "transpose": np.transpose, "cross": np.cross, "dot": np.dot, "trace": np.trace, "diag": np.diag,
    "concat": lambda *xs: np.concatenate([np.atleast_1d(x) for x in xs]), "stack": lambda xs: np.stack(xs),
    "column": lambda x: np.reshape(np.asarray(x, dtype=float), (-1, 1)),
    "row": lambda x: np.reshape(np.asarray(x, dtype=float), (1, -1)),
    "reshape": lambda x, shape: np.reshape(x, _shape(shape)), "sort": np.sort, "unique": np.unique,
    "argmax": lambda x: int(np.argmax(x)), "argmin": lambda x: int(np.argmin(x)),
    "all": lambda x: bool(np.all(x)), "any": lambda x: bool(np.any(x)),
    "isclose": lambda a, b, tol=1e-9: bool(np.allclose(a, b, rtol=0, atol=tol)),
    "real": np.real, "imag": np.imag,
}
"""The functions any formula may call by name (the library's are called through
their module: :func:`library_modules`)."""

CONSTANTS: dict[str, Any] = {"pi": math.pi, "e": math.e, "inf": math.inf, "True": True, "False": False}

_ARRAY_FIELDS = {"T", "shape", "size", "ndim"}

_BINARY = {
    ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b, ast.FloorDiv: lambda a, b: a // b, ast.Mod: lambda a, b: a % b,
    ast.MatMult: lambda a, b: np.asarray(a) @ np.asarray(b),
}
_COMPARE = {
    ast.Lt: lambda a, b: a < b, ast.LtE: lambda a, b: a <= b, ast.Gt: lambda a, b: a > b,
    ast.GtE: lambda a, b: a >= b, ast.Eq: lambda a, b: a == b, ast.NotEq: lambda a, b: a != b,
}
_ALLOWED = (
    ast.Expression, ast.Constant, ast.Name, ast.Load, ast.BinOp, ast.UnaryOp, ast.BoolOp, ast.Compare,
    ast.IfExp, ast.Call, ast.keyword, ast.Subscript, ast.Slice, ast.Tuple, ast.List, ast.Attribute,
    ast.USub, ast.UAdd, ast.Not, ast.And, ast.Or, ast.Pow, *_BINARY, *_COMPARE,
)


@lru_cache(maxsize=1)
def library_modules() -> tuple[str, ...]:
    """The module names of :mod:`grader.robotics` a formula may call through."""
    import grader.robotics as pkg

    return tuple(sorted(m.name for m in pkgutil.iter_modules(pkg.__path__) if not m.name.startswith("_")))


@lru_cache(maxsize=None)
def public_names(module: str) -> tuple[str, ...]:
    """The ``__all__`` of a library module, read from its source without importing it
    (checking a bank's formulas would otherwise import every module, sympy with them).

    >>> "optimal_ratio" in public_names("transmissions")
    True
    """
    import ast as _ast
    from importlib.util import find_spec

    origin = find_spec(f"grader.robotics.{module}").origin
    tree = _ast.parse(Path(origin).read_text(encoding="utf-8"))
    names: list[str] = []
    for node in tree.body:  # __all__ = [...] and __all__ += [...], as the modules write it
        if isinstance(node, _ast.Assign) and any(isinstance(t, _ast.Name) and t.id == "__all__" for t in node.targets):
            names = list(_ast.literal_eval(node.value))
        elif isinstance(node, _ast.AugAssign) and isinstance(node.target, _ast.Name) and node.target.id == "__all__":
            names += list(_ast.literal_eval(node.value))
    return tuple(names)


def _check_public(module: str, name: str) -> None:
    public = public_names(module)
    if name not in public:
        close = [n for n in public if n.lower().startswith(name.lower()[:4])]
        hint = f"; did you mean {', '.join(close[:3])}?" if close else f"; it has {', '.join(public)}"
        raise FormulaError(f"grader.robotics.{module} has no public function {name!r}{hint}")


@lru_cache(maxsize=None)
def _library_function(module: str, name: str) -> Callable[..., Any]:
    mod = importlib.import_module(f"grader.robotics.{module}")
    public = getattr(mod, "__all__", ())
    if name not in public:
        close = [n for n in public if n.lower().startswith(name.lower()[:4])]
        hint = f"; did you mean {', '.join(close[:3])}?" if close else f"; it has {', '.join(public)}"
        raise FormulaError(f"grader.robotics.{module} has no public function {name!r}{hint}")
    return getattr(mod, name)


# -- parsing ---------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Formula:
    """A checked formula: its text, its tree and the names of values it reads.

    >>> f = parse_formula("2 * pi / 2^bits")
    >>> f.names
    frozenset({'bits'})
    >>> f({"bits": 12})
    0.0015339807878856412
    >>> parse_formula("encoders.counts_per_turn(500, counting=4)")({})
    2000
    >>> parse_formula("[[1, 2], [3, 4]] @ [1, 1]")({}).tolist()
    [3.0, 7.0]
    """

    text: str
    tree: ast.Expression
    names: frozenset[str]
    """the values it reads (parameters and computed names), not functions or constants"""

    def __call__(self, env: Mapping[str, Any]) -> Any:
        try:
            with np.errstate(all="ignore"):
                out = _Evaluator(env, self.text).run(self.tree.body)
            return out.item() if isinstance(out, np.generic) else out  # numpy scalars as Python numbers
        except FormulaError:
            raise
        except (ArithmeticError, ValueError, TypeError, IndexError, KeyError, np.linalg.LinAlgError) as exc:
            raise FormulaError(f"the formula {self.text!r} has no value here: {type(exc).__name__}: {exc}") from None

    @property
    def is_comparison(self) -> bool:
        """Whether the formula reads as a condition: a comparison, ``and``/``or``/``not``,
        or a call (``isclose(a, b)``, ``all(v > 0)``, a library predicate)."""
        body = self.tree.body
        return isinstance(body, (ast.Compare, ast.BoolOp, ast.Call)) or (isinstance(body, ast.UnaryOp)
                                                                         and isinstance(body.op, ast.Not))

    @property
    def may_be_truth(self) -> bool:
        """Whether it may give true or false: a condition, or a name or field that may
        hold one (not arithmetic, a number or a list)."""
        return self.is_comparison or isinstance(self.tree.body, (ast.Name, ast.Subscript, ast.Attribute))


def parse_formula(text: Any, known: set[str] | frozenset[str] | None = None) -> Formula:
    """Read and check a formula; with ``known``, every value it reads must be in it.

    Raises :class:`FormulaError` with the reason and the column.

    >>> parse_formula("__import__('os')")
    Traceback (most recent call last):
    ...
    grader.exercises.formulas.FormulaError: '__import__' is not a function formulas may call (column 1)
    >>> parse_formula("L + x", known={"L"})
    Traceback (most recent call last):
    ...
    grader.exercises.formulas.FormulaError: unknown name 'x' (column 5); the names defined above are L
    """
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise FormulaError(f"expected a formula (text or a number), got {type(text).__name__} {text!r}")
    text = " ".join(str(text).split("\n")).strip()  # a formula may run over lines of a YAML block
    if not text:
        raise FormulaError("the formula is empty")
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"the formula is {len(text)} characters long; at most {MAX_LENGTH}")
    try:
        tree = ast.parse(_caret_as_power(text), mode="eval")
    except SyntaxError as exc:
        hint = "; products are written with * (2*L, not 2 L)" if exc.msg.startswith("invalid syntax") else ""
        raise FormulaError(f"the formula {text!r} is not a valid expression: {exc.msg} (column {exc.offset}){hint}") \
            from None
    names: set[str] = set()
    count = 0
    callees: set[int] = set()  # the Name nodes called, and those whose field is read (one walk, not one per name)
    bases: set[int] = set()
    for node in ast.walk(tree):
        count += 1
        if isinstance(node, ast.Call):
            callees.add(id(node.func))
        elif isinstance(node, ast.Attribute):
            bases.add(id(node.value))
        if not isinstance(node, _ALLOWED):
            raise FormulaError(f"{_what(node)} cannot be used in a formula{_at(node)}")
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise FormulaError(f"the field {node.attr!r} is private{_at(node)}")
        if isinstance(node, ast.Call):
            _check_callee(node.func, known)
            if any(k.arg is None for k in node.keywords):
                raise FormulaError(f"'**' arguments cannot be used in a formula{_at(node)}")
        if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float, str, bool)):
            raise FormulaError(f"the constant {node.value!r} cannot be used in a formula{_at(node)}")
    if count > MAX_NODES:
        raise FormulaError(f"the formula has {count} parts; at most {MAX_NODES}")
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and id(node) not in callees and node.id not in CONSTANTS:
            if node.id.startswith("_"):
                raise FormulaError(f"the name {node.id!r} is private{_at(node)}")
            value = known is not None and node.id in known  # a value's name wins over a module's
            module_use = id(node) in bases and node.id in library_modules()
            if node.id in library_modules() and not value and not module_use:
                raise FormulaError(f"{node.id!r} is a module of the library: call its functions, as in "
                                   f"{node.id}.<function>(...){_at(node)}")
            if value or not module_use:
                names.add(node.id)
                if known is not None and node.id not in known:
                    listed = ", ".join(sorted(known)) or "none"
                    raise FormulaError(f"unknown name {node.id!r}{_at(node)}; the names defined above are {listed}")
    return Formula(text, tree, frozenset(names))


def _caret_as_power(text: str) -> str:
    """``^`` written as ``**``, outside strings, so it binds as a power does
    (``2 * pi / 2^bits`` is ``2 * pi / 2**bits``, not Python's exclusive or), on every
    line of a formula that runs over several.

    >>> _caret_as_power("[a^2, b^2] if s == 'x^y' else 0")
    "[a**2, b**2] if s == 'x^y' else 0"
    """
    if "^" not in text:
        return text
    starts = [0]
    for line in text.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))
    try:
        carets = [starts[tok.start[0] - 1] + tok.start[1]
                  for tok in tokenize.generate_tokens(io.StringIO(text).readline)
                  if tok.type == tokenize.OP and tok.string == "^"]
    except (tokenize.TokenError, SyntaxError, IndentationError):
        return text  # ast.parse reports the error
    for at in reversed(carets):
        text = text[:at] + "**" + text[at + 1:]
    return text


def _what(node: ast.AST) -> str:
    names = {ast.Lambda: "'lambda'", ast.ListComp: "a list comprehension", ast.Dict: "a dictionary",
             ast.NamedExpr: "':='", ast.Starred: "'*'", ast.JoinedStr: "an f-string", ast.Await: "'await'"}
    return names.get(type(node), f"'{type(node).__name__}'")


def _at(node: ast.AST) -> str:
    col = getattr(node, "col_offset", None)
    return f" (column {col + 1})" if col is not None else ""


def _check_callee(func: ast.AST, known) -> None:
    if isinstance(func, ast.Name):
        if func.id not in FUNCTIONS:
            raise FormulaError(f"'{func.id}' is not a function formulas may call{_at(func)}")
    elif (isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) and func.value.id in library_modules()
          and not (known and func.value.id in known)):
        _check_public(func.value.id, func.attr)  # raises if it is not public; imported when first called
    elif not isinstance(func, ast.Attribute):  # a method of a library result is checked when called
        raise FormulaError(f"only named functions can be called{_at(func)}")


# -- evaluation ------------------------------------------------------------------------

class _Evaluator:
    def __init__(self, env: Mapping[str, Any], text: str):
        self.env = env
        self.text = text

    def run(self, node: ast.AST) -> Any:
        method = getattr(self, type(node).__name__)
        return method(node)

    def Constant(self, node):
        return node.value

    def Name(self, node):
        if node.id in self.env:
            return self.env[node.id]
        if node.id in CONSTANTS:
            return CONSTANTS[node.id]
        raise FormulaError(f"the formula {self.text!r} reads {node.id!r}, which has no value here")

    def BinOp(self, node):
        left, right = self.run(node.left), self.run(node.right)
        if isinstance(node.op, ast.Pow):
            return _power(left, right)
        return _BINARY[type(node.op)](left, right)

    def UnaryOp(self, node):
        value = self.run(node.operand)
        if isinstance(node.op, ast.Not):
            return not value
        return -value if isinstance(node.op, ast.USub) else +value

    def BoolOp(self, node):
        value = None
        for item in node.values:
            value = self.run(item)
            if isinstance(node.op, ast.And) and not value:
                return value
            if isinstance(node.op, ast.Or) and value:
                return value
        return value

    def Compare(self, node):
        """``a < b`` of arrays holds when it holds for every entry (``all(a < b)``)."""
        left = self.run(node.left)
        for op, comparator in zip(node.ops, node.comparators):
            right = self.run(comparator)
            if not bool(np.all(_COMPARE[type(op)](left, right))):
                return False
            left = right
        return True

    def IfExp(self, node):
        return self.run(node.body) if self.run(node.test) else self.run(node.orelse)

    def Call(self, node):
        func = self.callee(node.func)
        args = [self.run(a) for a in node.args]
        kwargs = {k.arg: self.run(k.value) for k in node.keywords}
        return func(*args, **kwargs)

    def callee(self, func):
        if isinstance(func, ast.Name):
            return FUNCTIONS[func.id]
        if isinstance(func.value, ast.Name) and func.value.id in library_modules() and func.value.id not in self.env:
            return _library_function(func.value.id, func.attr)
        owner = self.run(func.value)
        method = getattr(owner, func.attr, None)
        if not (callable(method) and type(owner).__module__.startswith("grader.robotics")):
            raise FormulaError(f"{func.attr!r} is not a method of a library result that formulas may call")
        return method

    def Attribute(self, node):
        owner = self.run(node.value)
        if isinstance(owner, np.ndarray) and node.attr in _ARRAY_FIELDS:
            return getattr(owner, node.attr)
        if type(owner).__module__.startswith("grader.robotics") and hasattr(owner, node.attr):
            value = getattr(owner, node.attr)
            if not callable(value):
                return value
        raise FormulaError(f"the formula {self.text!r} reads the field {node.attr!r} of a "
                           f"{type(owner).__name__}, which has no such public field")

    def Subscript(self, node):
        return self.run(node.value)[self.index(node.slice)]

    def index(self, node):
        if isinstance(node, ast.Slice):
            return slice(*(None if part is None else int(self.run(part)) for part in (node.lower, node.upper, node.step)))
        if isinstance(node, ast.Tuple):
            return tuple(self.index(item) for item in node.elts)
        value = self.run(node)
        return int(value) if isinstance(value, (float, np.floating)) and float(value).is_integer() else value

    def Tuple(self, node):
        return tuple(self.run(item) for item in node.elts)

    def List(self, node):
        items = [self.run(item) for item in node.elts]
        if items and all(_numeric(x) for x in items):
            try:
                return np.asarray(items, dtype=float)
            except ValueError:  # entries of different shapes: a plain list
                pass
        return items


def _numeric(x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return False
    return isinstance(x, (int, float, np.number)) or (isinstance(x, np.ndarray) and x.dtype.kind in "fiu")


def _power(base, exponent):
    if isinstance(exponent, (int, np.integer)) and not isinstance(exponent, bool) and abs(int(exponent)) > MAX_EXPONENT:
        raise FormulaError(f"the exponent {exponent} is larger than {MAX_EXPONENT}")
    if isinstance(base, int) and isinstance(exponent, int) and (exponent < 0 or base.bit_length() * exponent > 4096):
        return float(base) ** exponent  # a float (or an overflow), never a huge integer
    return base ** exponent
