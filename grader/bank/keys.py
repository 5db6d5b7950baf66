"""Answer keys as data: what grading needs of a question, recorded in the manifest at
generation and read back, so that grading a class never solves its variants again.

A generated exam's manifest gives each question a ``key``::

    "key": {"digest": "52b881e6cd7cfd15",        the template's fingerprint when it was generated
            "params": {"bits": 12, ...},         the parameters, exactly (for error carried forward)
            "parts": [{"expected": ..., "mistakes": [[<value>, "<feedback>"], ...],
                       "alternatives": [[<value>, "<feedback>", <score>], ...]}, ...]}

(``alternatives`` only for a part that accepts other answers: the other reading of its
prompt, with the feedback and the share of the points each earns.)

Values are written exactly and typed (:func:`encode`): numbers as JSON numbers (which
read back to the same float), numpy arrays as ``{"$array": [...], "dtype": "float64"}``,
tuples as ``{"$tuple": [...]}``, formulas (sympy) as their text ``{"$expr": "l1*cos(q1)"}``
an exact constant as ``{"$const": "1/4", "value": 0.25}`` (shown as its number, compared
by its text, as the formula is), and symbolic matrices as ``{"$matrix": [[...]]}``. A
formula is recorded only when the answer parser reads its text back (so grading it as
text is grading it as a formula); a question with a value the format
cannot hold exactly gets ``"key": null`` and is solved again when graded.

:func:`question_from_key` rebuilds a :class:`~grader.bank.variants.Question` for
grading (no statement, prompts, steps or figures) from a key and its template. A key
is used only while it is current (:func:`key_is_current`): the template's text has
the digest recorded with it, and the manifest was written by this version of rob1.

>>> import numpy as np
>>> decode(encode({"v": np.array([0.5, 1.0]), "t": (1, 2.5)}))["v"]
array([0.5, 1. ])
"""

from __future__ import annotations

import json
import math
from typing import Any

from .rng import Stream
from .schema import Exam, Template
from .seeds import question_key
from .variants import Question, Variant, scaled_points, build_question, make_part

__all__ = ["KEY_FORMAT", "Unrecorded", "answer_key", "decode", "encode", "key_is_current", "keyed_variant",
           "manifest_fits", "manifest_keys", "question_from_key"]

KEY_FORMAT = 1
"""the version of the key format (the manifest's ``key_format``)"""


class Unrecorded(ValueError):
    """A value an answer key cannot hold exactly (its question is solved again when graded)."""


def encode(value: Any, variables: tuple[str, ...] = ()) -> Any:
    """``value`` as exact JSON data (see the module docstring); ``variables``: the names a
    formula may use. Raises :class:`Unrecorded` for what the format cannot hold exactly.

    >>> encode([1, 0.1, (True, "b")])
    [1, 0.1, {'$tuple': [True, 'b']}]
    """
    if type(value).__module__ == "numpy":  # first: a numpy float is also a float
        return _numpy(value)
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else {"$float": repr(value)}
    if isinstance(value, list):
        return [encode(v, variables) for v in value]
    if isinstance(value, tuple):
        return {"$tuple": [encode(v, variables) for v in value]}
    if isinstance(value, dict):
        if not all(isinstance(k, str) and not k.startswith("$") for k in value):
            raise Unrecorded(f"a mapping with keys {list(value)!r}")
        return {k: encode(v, variables) for k, v in value.items()}
    if type(value).__module__.startswith("sympy"):
        if hasattr(value, "tolist"):
            return {"$matrix": [[_formula(e, variables) for e in row] for row in value.tolist()]}
        text = _formula(value, variables)
        return {"$expr": text} if isinstance(text, str) else text
    raise Unrecorded(f"a value of type {type(value).__name__}")


class ConstantText(str):
    """The text of an exact constant of a formula (``1/4``, ``sqrt(2)/2``) that also
    knows its number: shown as a number (``float()`` of it), compared by its text."""

    __slots__ = ("number",)

    def __new__(cls, text: str, number: float):
        self = super().__new__(cls, text)
        self.number = float(number)
        return self

    def __float__(self) -> float:
        return self.number

    def __reduce__(self):
        return ConstantText, (str(self), self.number)


def _numpy(value: Any) -> dict[str, Any]:
    import numpy as np

    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
        return {"$array": encode(value.tolist()), "dtype": value.dtype.name}
    if isinstance(value, np.generic) and value.dtype.kind in "biuf":
        return {"$number": encode(value.item()), "dtype": value.dtype.name}
    raise Unrecorded(f"a value of type {type(value).__name__} ({value.dtype})")


def _formula(expr: Any, variables: tuple[str, ...]) -> str | dict[str, Any]:
    """The text of a sympy formula, when grading the text is grading the formula: the
    answer parser reads it (and, for a constant, reads it as its number)."""
    from grader.answers import AnswerError
    from grader.answers.parser import parse_tree

    text = str(expr)
    try:
        tree = parse_tree(text, tuple(variables))
    except AnswerError as exc:
        raise Unrecorded(f"the formula {text} (the answer parser does not read it: {exc})") from None
    if getattr(expr, "free_symbols", None):
        return text
    from grader.answers.evaluate import evaluate

    number = float(expr)
    value = float(evaluate(tree, {}, strict=False))  # as grading evaluates the text
    if not math.isclose(value, number, rel_tol=1e-14, abs_tol=1e-300):
        raise Unrecorded(f"the constant {text} (read back as {value!r}, not {number!r})")
    return text if text == repr(number) or _plain_number(text, number) else {"$const": text, "value": number}


def _plain_number(text: str, number: float) -> bool:
    try:
        return float(text) == number
    except ValueError:
        return False


def decode(data: Any) -> Any:
    """The value :func:`encode` wrote (formulas as their text)."""
    if isinstance(data, list):
        return [decode(v) for v in data]
    if not isinstance(data, dict):
        return data
    if "$tuple" in data:
        return tuple(decode(v) for v in data["$tuple"])
    if "$array" in data:
        import numpy as np

        return np.array(decode(data["$array"]), dtype=data["dtype"])
    if "$number" in data:
        import numpy as np

        return np.dtype(data["dtype"]).type(decode(data["$number"]))
    if "$float" in data:
        return float(data["$float"])
    if "$expr" in data:
        return str(data["$expr"])
    if "$const" in data:
        return ConstantText(data["$const"], data["value"])
    if "$matrix" in data:
        return [[decode(e) for e in row] for row in data["$matrix"]]
    return {k: decode(v) for k, v in data.items()}


def answer_key(question: Question) -> dict[str, Any] | None:
    """The answer key of a generated question, or None when a value cannot be recorded
    exactly (the question is then solved again when graded)."""
    try:
        parts = []
        for part in question.parts:
            variables = tuple((part.options or {}).get("variables") or ())
            record = {"expected": encode(part.expected, variables),
                      "mistakes": [[encode(value, variables), feedback] for value, feedback in part.mistakes]}
            if part.alternatives:
                record["alternatives"] = [[encode(value, variables), feedback, score]
                                          for value, feedback, score in part.alternatives]
            parts.append(record)
        return {"digest": question.template.digest, "params": encode(question.params), "parts": parts}
    except Unrecorded:
        return None


def key_is_current(key: Any, template: Template) -> bool:
    """Whether a recorded key was made from this template as it is now."""
    return isinstance(key, dict) and bool(template.digest) and key.get("digest") == template.digest


def question_from_key(key: dict[str, Any], template: Template, number: int, points: float | None) -> Question:
    """Question ``number`` rebuilt from its recorded key, for grading: parameters,
    parts, expected answers, predicted mistakes and alternative answers as generated; no statement, prompts,
    steps or figures. ``points``: the exam's points for the question (None: the
    template's). Raises ``ValueError`` when the key does not fit the template."""
    specs = template.parts
    recorded = key["parts"]
    if not isinstance(recorded, list) or len(recorded) != len(specs):
        raise ValueError(f"the key of question {number} has {len(recorded)} parts; {template.id} has {len(specs)}")
    shares = scaled_points([spec.points for spec in specs], points)
    parts = []
    for spec, share, rec in zip(specs, shares, recorded):
        mistakes = tuple((decode(value), str(feedback)) for value, feedback in rec["mistakes"])
        if len(mistakes) != len(spec.mistakes):
            raise ValueError(f"the key of part {number}.{spec.key} has {len(mistakes)} mistakes; "
                             f"{template.id} has {len(spec.mistakes)}")
        alternatives = tuple((decode(value), str(feedback), float(score))
                             for value, feedback, score in rec.get("alternatives", []))
        if len(alternatives) != len(spec.alternatives):
            raise ValueError(f"the key of part {number}.{spec.key} has {len(alternatives)} alternative answers; "
                             f"{template.id} has {len(spec.alternatives)}")
        parts.append(make_part(template, spec, number, share, decode(rec["expected"]), mistakes, "", alternatives))
    return Question(number, template, decode(key["params"]), "", tuple(parts), ())


def manifest_fits(manifest: dict[str, Any], exam: Exam, version: str) -> str | None:
    """Why the keys of a manifest cannot be used to grade ``exam`` (None: they can): it
    is of another exam, the exam file changed since, or another version of rob1 (or
    of the key format) wrote it."""
    if manifest.get("exam") != exam.id:
        return f"the manifest is of exam '{manifest.get('exam')}', not '{exam.id}'"
    if manifest.get("key_format") != KEY_FORMAT:
        return "the manifest has no answer keys of this format (written by another version of rob1)"
    if manifest.get("rob1") != version:
        return f"the manifest was written by rob1 {manifest.get('rob1')}, this is {version}"
    if not exam.digest or manifest.get("exam_digest") != exam.digest:
        return "the exam file changed since the manifest was written"
    return None


def keyed_variant(exam: Exam, entry: dict[str, Any] | str, candidates: list[list[Template]],
                  student: str | None = None) -> tuple[Variant, int]:
    """The variant of a manifest entry for grading, and how many of its questions had to
    be solved again: each question comes from its recorded key when that is current
    (:func:`key_is_current`), else it is drawn again from its seed and template, exactly
    as :func:`~grader.bank.variants.build_variant` draws it.

    Raises ``ValueError`` (or ``KeyError``, ``TypeError``) for an entry that does not fit
    the exam; the caller then builds the whole variant from the bank.
    """
    if isinstance(entry, str):
        entry = json.loads(entry)
    seed = int(entry["seed"])
    recorded = entry["questions"]
    if len(recorded) != len(exam.questions):
        raise ValueError(f"the entry has {len(recorded)} questions; the exam has {len(exam.questions)}")
    questions, solved = [], 0
    for number, (q, pool, rec) in enumerate(zip(exam.questions, candidates, recorded), start=1):
        template = next((t for t in pool if t.id == rec["template"]), None)
        if template is None or rec.get("number") != number:
            raise ValueError(f"question {number} of the entry is not one the exam can draw")
        key = rec.get("key")
        if key_is_current(key, template):
            questions.append(question_from_key(key, template, number, q.points))
            continue
        stream = Stream(question_key(exam.id, seed, number, template.id))
        questions.append(build_question(template, stream, number, q.points, q.params or None, render=False))
        solved += 1
    variant = Variant(exam.id, exam.title, seed, tuple(questions), student, exam.instructions, exam.course,
                      exam.decimal_comma)
    return variant, solved


def manifest_keys(manifest: dict[str, Any], exam: Exam, secret: bytes | None,
                  version: str) -> tuple[dict[int, dict[str, Any]], str | None]:
    """The manifest's entries by seed that grading may take its keys from, and why none
    can be used (None when they can). Entries may be given as their JSON text
    (:func:`grader.render.folder.read_manifest_entries`): they are kept so, and parsed
    when their variant is graded.

    An entry of a student counts only when its seed is the one the exam secret gives
    that student (with no secret, every entry's seed is taken as written: the
    submissions then name their variants).
    """
    from .seeds import student_seed

    why = manifest_fits(manifest, exam, version)
    if why is not None:
        return {}, why
    entries: dict[int, dict[str, Any] | str] = {}
    for item in manifest.get("variants", []):
        entry = json.loads(item) if isinstance(item, str) else item  # an entry kept as its text stays text
        if not isinstance(entry, dict) or not isinstance(entry.get("seed"), int):
            continue
        student = entry.get("student")
        if secret is not None and isinstance(student, str) and student_seed(secret, exam.id, student) != entry["seed"]:
            continue  # not this secret's variant of the student: graded from the bank
        entries[entry["seed"]] = item
    if manifest.get("variants") and not entries:
        return {}, "no entry of the manifest belongs to this exam secret"
    return entries, None
