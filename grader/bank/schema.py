"""Templates and exams: their strict schema, checked when a file is loaded.

Every error names the file, the line and the field, and says how to fix it. The
format is documented in ``docs/authoring.md``.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from grader.answers import KINDS
from grader.answers.kinds.options import constant
from grader.answers.units import UnitError, parse_unit

from .params import PARAM_FORMS, Constraint, ParamSpec
from .yamlsafe import Located, SchemaError, load_yaml

__all__ = ["Exam", "ExamQuestion", "PartSpec", "Template", "TOPICS", "parse_exam", "parse_template"]

TOPICS = {
    "motors": "DC motors (1.1)",
    "transmissions": "reduction ratios, optimal ratio, motor torque (1.2-1.4)",
    "encoders": "absolute, incremental, multi-turn encoders, Gray code (2)",
    "dh": "Denavit-Hartenberg frames and direct kinematics (3)",
    "inverse-kinematics": "analytic and numerical inverse kinematics (4, 13.2)",
    "jacobians": "analytic and geometric Jacobians (5)",
    "singularities": "singularities and mobility analysis (6)",
    "differential-kinematics": "velocities, Euler/RPY rates (7)",
    "statics": "inverse differential kinematics, statics, ellipsoids (8)",
    "joint-trajectories": "polynomial, bang-bang and trapezoidal profiles (9)",
    "cartesian-trajectories": "paths, timing laws, orientation planning (10)",
    "kinematic-control": "kinematic control laws and error dynamics (11)",
    "time-scaling": "uniform time scaling (12)",
}

_ID = re.compile(r"^[a-z0-9][a-z0-9-]{1,63}$")
_PART_KEY = re.compile(r"^[a-z][a-z0-9]{0,7}$")
_PARAM_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,31}$")

# The options each answer kind takes, with their checks, are in the kind's record
# (grader.answers.KINDS).


@dataclass(frozen=True)
class Mistake:
    """A predicted wrong answer: a solver output, and what to tell a student who gives it."""

    answer: str
    feedback: str


@dataclass(frozen=True)
class CarryForward:
    """Grade this part with the student's answer to an earlier part carried forward."""

    source: str
    """the key of the earlier part (in the same template)"""
    credit: float = 1.0
    """the share of the points for a part right from a wrong earlier answer"""


@dataclass(frozen=True)
class PartSpec:
    key: str
    prompt: str
    answer: str
    """name of the solver output this part asks for"""
    kind: str
    points: float
    unit: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    mistakes: tuple[Mistake, ...] = ()
    carry: CarryForward | None = None
    range: tuple[float, float] | None = None
    """where every answer of this part must lie (checked by ``rob1 validate``)"""


@dataclass(frozen=True)
class Template:
    id: str
    title: str
    topic: str
    section: str
    difficulty: int
    solver: str
    params: tuple[ParamSpec, ...]
    statement: str
    parts: tuple[PartSpec, ...]
    tags: tuple[str, ...] = ()
    source: Path | None = None
    constraints: tuple[Constraint, ...] = ()

    @property
    def points(self) -> float:
        return sum(p.points for p in self.parts)

    def param(self, name: str) -> ParamSpec:
        for spec in self.params:
            if spec.name == name:
                return spec
        raise KeyError(f"template {self.id} has no parameter {name!r}; it has {[p.name for p in self.params]}")


@dataclass(frozen=True)
class ExamQuestion:
    """One question of an exam: a template by id, or one drawn per variant from a topic
    (optionally of one difficulty)."""

    template: str | None = None
    points: float | None = None
    topic: str | None = None
    difficulty: int | None = None


@dataclass(frozen=True)
class Exam:
    id: str
    title: str
    questions: tuple[ExamQuestion, ...]
    instructions: str = ""
    course: str = "Robotics 1"
    source: Path | None = None
    decimal_comma: bool = False
    """the class writes decimal commas: ``1,5`` is 1.5 everywhere, also inside brackets"""


# -- checking helpers ------------------------------------------------------------------

def _keys(doc: Located, where: str, mapping: dict, required: set[str], optional: set[str]) -> None:
    allowed = required | optional
    for key in mapping:
        if key not in allowed:
            close = difflib.get_close_matches(key, sorted(allowed), n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"allowed fields are {', '.join(sorted(allowed))}"
            raise doc.error(f"{where}.{key}" if where else key, f"unknown field '{key}'; {hint}")
    for key in sorted(required - mapping.keys()):
        raise doc.error(where, f"the field '{key}' is missing; add it")


def _get(doc: Located, where: str, value: Any, types, what: str) -> Any:
    if isinstance(value, bool) and bool not in (types if isinstance(types, tuple) else (types,)):
        raise doc.error(where, f"expected {what}, got {value!r}")
    if not isinstance(value, types):
        raise doc.error(where, f"expected {what}, got {type(value).__name__} {value!r}")
    return value


def _mapping(doc: Located, where: str, value: Any) -> dict:
    return _get(doc, where, value, dict, "a mapping of fields")


def _formula(doc: Located, where: str, text: Any, numeric: set[str]):
    """A formula in answer syntax over the numeric parameters defined so far."""
    from grader.answers import AnswerError, parse

    if not isinstance(text, str):
        text = str(text)
    try:
        expr = parse(text, sorted(numeric))
    except AnswerError as exc:
        hint = f"; it may use {', '.join(sorted(numeric))}" if numeric else ""
        raise doc.error(where, f"the formula {text!r} cannot be read: {exc}{hint} (numeric parameters defined "
                        "above it)") from None
    if expr.shape.kind != "scalar":
        raise doc.error(where, f"the formula {text!r} must give a number")
    return expr


def _is_numeric(spec: ParamSpec) -> bool:
    if spec.form in ("integer", "real", "derived"):
        return True
    values = spec.choices if spec.form == "choice" else (spec.value,)
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


_COMPARISON = re.compile(r"^(.*?)(<=|>=|!=|<|>)(.*)$")


def _constraint(doc: Located, where: str, text: Any, numeric: set[str]) -> Constraint:
    m = _COMPARISON.match(text) if isinstance(text, str) else None
    if not m or any(op in m.group(3) for op in ("<", ">", "!=")):
        raise doc.error(where, f"a constraint compares two formulas with one of <= >= < > !=, got {text!r}")
    left = _formula(doc, where, m.group(1).strip(), numeric)
    right = _formula(doc, where, m.group(3).strip(), numeric)
    return Constraint(text, left, m.group(2), right)


def _param(doc: Located, name: str, raw: Any, numeric: set[str] | None = None) -> ParamSpec:
    numeric = numeric or set()
    where = f"params.{name}"
    if not _PARAM_NAME.match(name):
        raise doc.error(where, "parameter names are letters, digits and _, starting with a letter")
    if not isinstance(raw, dict):
        raw = {"value": raw}
    forms = [f for f in PARAM_FORMS if f in raw]
    if len(forms) != 1:
        raise doc.error(where, f"give exactly one of {', '.join(PARAM_FORMS)}, as in {{integer: [10, 16]}}")
    form = forms[0]
    extra = {"integer": {"step"}, "real": {"step", "round"}, "choice": set(), "value": set(), "derived": {"round"},
             "robot": set()}[form]
    required = {form} | ({"lengths", "step"} if form == "robot" else set())
    _keys(doc, where, raw, required, extra)
    if form == "robot":
        from grader.exercises.robot_families import family_names

        families = raw["robot"] if isinstance(raw["robot"], list) else [raw["robot"]]
        for f in families:
            if f not in family_names():
                raise doc.error(f"{where}.robot", f"unknown robot family {f!r}; families: {', '.join(family_names())}")
        bounds, step = raw["lengths"], raw["step"]
        if not (isinstance(bounds, list) and len(bounds) == 2 and all(isinstance(b, (int, float)) for b in bounds)
                and 0 < bounds[0] <= bounds[1]):
            raise doc.error(f"{where}.lengths", f"expected [low, high] positive lengths in metres, got {bounds!r}")
        if isinstance(step, bool) or not isinstance(step, (int, float)) or step <= 0:
            raise doc.error(f"{where}.step", f"expected a positive step in metres, got {step!r}")
        return ParamSpec(name, form, low=bounds[0], high=bounds[1], step=step, choices=tuple(families))
    if form == "value":
        return ParamSpec(name, form, value=raw["value"])
    if form == "derived":
        formula = _formula(doc, f"{where}.derived", raw["derived"], numeric)
        rnd = raw.get("round")
        if rnd is not None and (isinstance(rnd, bool) or not isinstance(rnd, int) or not 0 <= rnd <= 12):
            raise doc.error(f"{where}.round", f"expected 0 to 12 decimals, got {rnd!r}")
        return ParamSpec(name, form, round=rnd, formula=formula)
    if form == "choice":
        choices = _get(doc, f"{where}.choice", raw["choice"], list, "a list of values")
        if not choices:
            raise doc.error(f"{where}.choice", "the list of choices is empty")
        return ParamSpec(name, form, choices=tuple(choices))
    bounds = raw[form]
    number = int if form == "integer" else (int, float)
    if not (isinstance(bounds, list) and len(bounds) == 2 and all(isinstance(b, number) and not isinstance(b, bool) for b in bounds)):
        kind = "whole numbers" if form == "integer" else "numbers"
        raise doc.error(f"{where}.{form}", f"expected [low, high] with two {kind}, got {bounds!r}")
    low, high = bounds
    if low > high:
        raise doc.error(f"{where}.{form}", f"low ({low}) is above high ({high}); swap them")
    step = raw.get("step")
    if step is not None:
        _get(doc, f"{where}.step", step, number, "a positive number")
        if step <= 0:
            raise doc.error(f"{where}.step", f"expected a positive step, got {step}")
    rnd = raw.get("round")
    if rnd is not None:
        _get(doc, f"{where}.round", rnd, int, "a number of decimals (0 to 12)")
        if not 0 <= rnd <= 12:
            raise doc.error(f"{where}.round", f"expected 0 to 12 decimals, got {rnd}")
    return ParamSpec(name, form, low=low, high=high, step=step, round=rnd)


def _part(doc: Located, key: str, raw: Any, kinds: set[str]) -> PartSpec:
    where = f"parts.{key}"
    if not _PART_KEY.match(key):
        raise doc.error(where, "part keys are short lower-case labels like a, b, c (as printed on the sheet)")
    raw = _mapping(doc, where, raw)
    kind = raw.get("kind")
    if kind not in kinds:
        close = difflib.get_close_matches(str(kind), sorted(kinds), n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise doc.error(f"{where}.kind", f"unknown answer kind {kind!r}; {hint}use one of {', '.join(sorted(kinds))}")
    answer_kind = KINDS[kind]
    option_names = set(answer_kind.option_names)
    required = set(answer_kind.required_options)
    _keys(doc, where, raw, {"prompt", "answer", "kind", "points"} | required,
          {"unit", "mistakes", "carry_forward", "range"} | option_names)
    prompt = _get(doc, f"{where}.prompt", raw["prompt"], str, "text")
    answer = _get(doc, f"{where}.answer", raw["answer"], str, "the name of a solver output")
    points = _get(doc, f"{where}.points", raw["points"], (int, float), "a number of points")
    if points <= 0:
        raise doc.error(f"{where}.points", f"expected positive points, got {points}")
    unit = _get(doc, f"{where}.unit", raw.get("unit", ""), str, "text such as rad or mm")
    try:
        parse_unit(unit)
    except UnitError as exc:
        raise doc.error(f"{where}.unit", f"{exc}; units are written like rad, mm, N m, rad/s^2, kg m^2, 1/s, bits")
    options = {}
    for name in sorted(option_names & raw.keys()):
        try:
            options[name] = answer_kind.option(name).read(raw[name])
        except ValueError as exc:
            raise doc.error(f"{where}.{name}", str(exc)) from None
    mistakes = []
    for i, m in enumerate(_get(doc, f"{where}.mistakes", raw.get("mistakes", []), list, "a list of mistakes")):
        mw = f"{where}.mistakes.{i}"
        m = _mapping(doc, mw, m)
        _keys(doc, mw, m, {"answer", "feedback"}, set())
        mistakes.append(Mistake(_get(doc, f"{mw}.answer", m["answer"], str, "the name of a solver output"),
                                _get(doc, f"{mw}.feedback", m["feedback"], str, "text for the student")))
    carry = None
    if "carry_forward" in raw:
        cw = f"{where}.carry_forward"
        c = _mapping(doc, cw, raw["carry_forward"])
        _keys(doc, cw, c, {"from"}, {"credit"})
        credit = c.get("credit", 1.0)
        if isinstance(credit, bool) or not isinstance(credit, (int, float)) or not 0 < credit <= 1:
            raise doc.error(f"{cw}.credit", f"expected a share of the points in (0, 1], got {credit!r}")
        carry = CarryForward(str(_get(doc, f"{cw}.from", c["from"], str, "the key of an earlier part")), float(credit))
    bounds = None
    if "range" in raw:
        rw = f"{where}.range"
        r = raw["range"]
        if not answer_kind.ranged:
            raise doc.error(rw, f"a range applies to numeric answers, not to {kind}")
        try:
            bounds = (constant(r[0]), constant(r[1])) if isinstance(r, list) and len(r) == 2 else None
        except ValueError as exc:
            raise doc.error(rw, str(exc)) from None
        if bounds is None or not bounds[0] <= bounds[1]:
            raise doc.error(rw, f"expected [low, high] with low <= high, got {r!r}")
    return PartSpec(key, prompt, answer, kind, points, unit, options, tuple(mistakes), carry, bounds)


def parse_template(text: str, path: str | Path | None = None, kinds: set[str] | None = None) -> Template:
    """Check a template file's text against the schema and return the :class:`Template`.

    The solver it names must exist, read only the template's parameters, and return
    every answer its parts ask for.
    """
    from grader.exercises import get_solver  # the solver registry, imported lazily

    kinds = kinds if kinds is not None else set(KINDS)
    doc = load_yaml(text, path)
    data = _mapping(doc, "", doc.data)
    _keys(doc, "", data, {"id", "title", "topic", "section", "difficulty", "solver", "statement", "parts"},
          {"params", "tags", "constraints"})
    tid = _get(doc, "id", data["id"], str, "an id")
    if not _ID.match(tid):
        raise doc.error("id", f"ids are lower-case letters, digits and dashes (2-64 characters), got {tid!r}")
    title = _get(doc, "title", data["title"], str, "a title")
    topic = _get(doc, "topic", data["topic"], str, "a topic")
    if topic not in TOPICS:
        close = difflib.get_close_matches(topic, sorted(TOPICS), n=1)
        raise doc.error("topic", f"unknown topic {topic!r}" + (f"; did you mean '{close[0]}'?" if close else "")
                        + f" Topics: {', '.join(TOPICS)}")
    section = str(_get(doc, "section", data["section"], (str, int, float), "a section number like '2.3'"))
    difficulty = _get(doc, "difficulty", data["difficulty"], int, "1, 2 or 3")
    if difficulty not in (1, 2, 3):
        raise doc.error("difficulty", f"expected 1 (basic), 2 (exam) or 3 (hard), got {difficulty}")
    statement = _get(doc, "statement", data["statement"], str, "text (Markdown with $...$ math)")
    tags = tuple(str(t) for t in _get(doc, "tags", data.get("tags", []), list, "a list of tags"))
    raw_params = _mapping(doc, "params", data.get("params", {}))
    params_list: list[ParamSpec] = []
    numeric: set[str] = set()
    for name, raw in raw_params.items():
        spec = _param(doc, name, raw, numeric)
        params_list.append(spec)
        if _is_numeric(spec):
            numeric.add(name)
    params = tuple(params_list)
    raw_constraints = _get(doc, "constraints", data.get("constraints", []), list, "a list of constraints")
    constraints = tuple(_constraint(doc, f"constraints.{i}", c, numeric) for i, c in enumerate(raw_constraints))
    raw_parts = _mapping(doc, "parts", data["parts"])
    if not raw_parts:
        raise doc.error("parts", "a template needs at least one part")
    parts = tuple(_part(doc, key, raw, kinds) for key, raw in raw_parts.items())

    solver_name = _get(doc, "solver", data["solver"], str, "a solver name like encoders.gray_reading")
    try:
        spec = get_solver(solver_name)
    except KeyError as exc:
        raise doc.error("solver", exc.args[0]) from None
    names = {p.name for p in params}
    for needed in spec.inputs:
        if needed not in names:
            raise doc.error("params", f"the solver {solver_name} reads the parameter '{needed}'; define it")
    for part in parts:
        if part.answer not in spec.outputs:
            raise doc.error(f"parts.{part.key}.answer",
                            f"the solver {solver_name} has no answer '{part.answer}'; it gives {', '.join(spec.outputs)}")
        for i, m in enumerate(part.mistakes):
            if m.answer not in spec.outputs:
                raise doc.error(f"parts.{part.key}.mistakes.{i}.answer",
                                f"the solver {solver_name} has no output '{m.answer}'; it gives {', '.join(spec.outputs)}")
    earlier: dict[str, PartSpec] = {}
    for part in parts:
        if part.carry is not None:
            where = f"parts.{part.key}.carry_forward.from"
            source = earlier.get(part.carry.source)
            if source is None:
                raise doc.error(where, f"'{part.carry.source}' is not a part before '{part.key}'")
            if source.answer not in spec.carries:
                carried = ", ".join(spec.carries) or "none"
                raise doc.error(where, f"the solver {solver_name} cannot take its '{source.answer}' from the student "
                                f"(it carries: {carried})")
        earlier[part.key] = part
    _check_statement(doc, statement)
    return Template(tid, title, topic, section, difficulty, solver_name, params, statement, parts, tags,
                    Path(path) if path else None, constraints)


def _check_statement(doc: Located, statement: str) -> None:
    from .statements import compile_statement  # jinja2, imported lazily

    try:
        compile_statement(statement)
    except SchemaError:
        raise
    except Exception as exc:  # jinja2.TemplateSyntaxError
        line = (doc.line("statement") or 0) + getattr(exc, "lineno", 0)
        raise SchemaError(doc.path, line, "statement", f"the statement does not compile: {exc}") from None


def parse_exam(text: str, path: str | Path | None = None) -> Exam:
    """Check an exam file's text against the schema and return the :class:`Exam`.

    Template ids are checked against the bank by :meth:`grader.bank.Bank.exam`.
    """
    doc = load_yaml(text, path)
    data = _mapping(doc, "", doc.data)
    _keys(doc, "", data, {"id", "title", "questions"}, {"instructions", "course", "decimal_comma"})
    eid = _get(doc, "id", data["id"], str, "an id")
    if not _ID.match(eid):
        raise doc.error("id", f"ids are lower-case letters, digits and dashes (2-64 characters), got {eid!r}")
    title = _get(doc, "title", data["title"], str, "a title")
    raw_questions = _get(doc, "questions", data["questions"], list, "a list of questions")
    if not raw_questions:
        raise doc.error("questions", "an exam needs at least one question")
    questions = []
    for i, raw in enumerate(raw_questions):
        where = f"questions.{i}"
        raw = {"template": raw} if isinstance(raw, str) else _mapping(doc, where, raw)
        _keys(doc, where, raw, set(), {"template", "topic", "difficulty", "points"})
        if ("template" in raw) == ("topic" in raw):
            raise doc.error(where, "give either a template id (template: ...) or a topic to draw from (topic: ...)")
        template = topic = difficulty = None
        if "template" in raw:
            template = _get(doc, f"{where}.template", raw["template"], str, "a template id")
            if "difficulty" in raw:
                raise doc.error(f"{where}.difficulty", "difficulty goes with topic, not with a template id")
        else:
            topic = _get(doc, f"{where}.topic", raw["topic"], str, "a topic")
            if topic not in TOPICS:
                raise doc.error(f"{where}.topic", f"unknown topic {topic!r}; topics: {', '.join(TOPICS)}")
            difficulty = raw.get("difficulty")
            if difficulty is not None and difficulty not in (1, 2, 3):
                raise doc.error(f"{where}.difficulty", f"expected 1, 2 or 3, got {difficulty!r}")
        points = raw.get("points")
        if points is not None:
            _get(doc, f"{where}.points", points, (int, float), "a number of points")
            if points <= 0:
                raise doc.error(f"{where}.points", f"expected positive points, got {points}")
        questions.append(ExamQuestion(template, points, topic, difficulty))
    instructions = _get(doc, "instructions", data.get("instructions", ""), str, "text")
    course = _get(doc, "course", data.get("course", "Robotics 1"), str, "text")
    decimal_comma = _get(doc, "decimal_comma", data.get("decimal_comma", False), bool, "true or false")
    return Exam(eid, title, tuple(questions), instructions, course, Path(path) if path else None, decimal_comma)
