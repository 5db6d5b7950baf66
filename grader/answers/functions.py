"""The whitelist: the only functions and constants an answer may use."""

from __future__ import annotations

import math

# name -> number of arguments. The numeric implementations live in evaluate.py.
FUNCTIONS: dict[str, int] = {
    "sin": 1, "cos": 1, "tan": 1, "cot": 1, "sec": 1, "csc": 1,
    "asin": 1, "acos": 1, "atan": 1, "arcsin": 1, "arccos": 1, "arctan": 1,
    "atan2": 2, "arctan2": 2,
    "sinh": 1, "cosh": 1, "tanh": 1,
    "sqrt": 1, "exp": 1, "log": 1, "ln": 1, "log10": 1, "log2": 1,
    "abs": 1, "sign": 1,
}

CONSTANTS: dict[str, float] = {"pi": math.pi, "e": math.e}

# Words students try that mean something else here, with the advice to give.
MISTAKEN_NAMES: dict[str, str] = {
    "inf": "infinity is not an answer here; give a finite value",
    "infinity": "infinity is not an answer here; give a finite value",
    "nan": "'nan' is not a number; give a value",
    "Pi": "write pi in lower case",
    "PI": "write pi in lower case",
    "E": "write e in lower case for Euler's number, or 1e-3 style for powers of ten",
}
