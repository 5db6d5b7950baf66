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

from grader.exercises.formulas import CONSTANTS, FUNCTIONS, Formula, FormulaError, library_modules, parse_formula

from .params import PARAM_FORMS, Constraint, ParamSpec
from .yamlsafe import Located, SchemaError, load_yaml

__all__ = ["Alternative", "Exam", "ExamQuestion", "FigureSpec", "Mistake", "PartSpec", "StepSpec", "Template", "TOPICS", "parse_exam",
           "parse_template"]

FIGURE_KINDS = {"planar-arm": "a planar arm in a configuration", "time-plot": "position/velocity/acceleration "
                "against time", "path": "a path in the plane"}
FIGURE_PLACES = ("statement", "key")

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
    """A predicted wrong answer: a formula (a computed name or any expression), and what
    to tell a student who gives it."""

    answer: str
    feedback: str
    formula: Formula | None = None


@dataclass(frozen=True)
class Alternative:
    """Another answer a part accepts: the other honest reading of its prompt (the torque
    gravity exerts rather than the one that balances it), a formula like the part's
    answer, with what to tell a student who gives it and the share of the points it earns."""

    answer: str
    feedback: str
    score: float = 1.0
    """the share of the part's points (1: full credit)"""
    formula: Formula | None = None


@dataclass(frozen=True)
class StepSpec:
    """One step of a template's worked solution: Jinja text with LaTeX math (no ``$``)."""

    title: str
    formula: str = ""
    result: str = ""
    note: str = ""
    when: Formula | None = None
    """shown only in the variants where this formula is true"""


@dataclass(frozen=True)
class FigureSpec:
    """A figure of a statement or of a key: its kind and its data as formulas."""

    name: str
    kind: str
    where: str
    caption: str
    data: tuple[tuple[str, Formula], ...]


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
    """the formula of the answer, as written: a computed name, a solver output or an expression"""
    kind: str
    points: float
    unit: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    mistakes: tuple[Mistake, ...] = ()
    carry: CarryForward | None = None
    range: tuple[float, float] | None = None
    """where every answer of this part must lie (checked by ``rob1 validate``)"""
    formula: Formula | None = None
    """the parsed ``answer``"""
    alternatives: tuple[Alternative, ...] = ()
    """other answers accepted (the other standard reading of the prompt), with their feedback and credit"""


@dataclass(frozen=True)
class Template:
    id: str
    title: str
    topic: str
    section: str
    difficulty: int
    solver: str | None
    """a registered Python solver, or None when ``compute`` says it all"""
    params: tuple[ParamSpec, ...]
    statement: str
    parts: tuple[PartSpec, ...]
    tags: tuple[str, ...] = ()
    source: Path | None = None
    constraints: tuple[Constraint, ...] = ()
    compute: tuple[tuple[str, Formula], ...] = ()
    """named values, as formulas, evaluated in order after the parameters (and the solver)"""
    solution: tuple[StepSpec, ...] = ()
    """the worked solution (when empty, the solver's steps)"""
    checks: tuple[tuple[str, Formula], ...] = ()
    """named conditions that hold in every variant (the template's own checks)"""
    degenerate: tuple[tuple[str, Formula], ...] = ()
    """named conditions that make a variant unfit: such draws are rejected"""
    figures: tuple[FigureSpec, ...] = ()
    digest: str = ""
    """a fingerprint of the file's text (:func:`digest`): an answer key recorded at
    generation is used for grading only while its template is unchanged"""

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
    params: dict[str, Any] = field(default_factory=dict)
    """values given instead of drawn (a past paper's data, one set of numbers for the
    whole class), checked against the template's parameters by the bank"""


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
    digest: str = ""
    """a fingerprint of the file's text (:func:`digest`)"""


def digest(text: str) -> str:
    """A fingerprint of a template's or exam's text: the first 16 hex digits of its SHA-256.

    >>> digest("id: x")
    '56a14c9768e2e1ab'
    """
    import hashlib

    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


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


def _formula(doc: Located, where: str, text: Any, known: set[str]) -> Formula:
    """A formula (``grader.exercises.formulas``) over the names defined before it."""
    try:
        return parse_formula(text, known)
    except FormulaError as exc:
        raise doc.error(where, str(exc)) from None


def _number_formula(doc: Located, where: str, text: Any, known: set[str]) -> Formula:
    formula = _formula(doc, where, text, known)
    if type(formula.tree.body).__name__ in ("List", "Tuple", "Compare", "BoolOp"):
        raise doc.error(where, f"the formula {formula.text!r} must give a number")
    return formula


def _is_numeric(spec: ParamSpec) -> bool:
    if spec.form in ("integer", "real", "derived"):
        return True
    values = spec.choices if spec.form == "choice" else (spec.value,)
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def _condition(doc: Located, where: str, text: Any, known: set[str], what: str = "a constraint") -> Formula:
    formula = _formula(doc, where, text, known)
    if not (formula.is_comparison if what == "a constraint" else formula.may_be_truth):
        raise doc.error(where, f"{what} is a condition that compares formulas with one of < <= > >= == != "
                        f"(and, or, not), got {formula.text!r}")
    return formula


def _constraint(doc: Located, where: str, text: Any, known: set[str]) -> Constraint:
    return Constraint(str(text), _condition(doc, where, text, known))


_RESERVED = set(FUNCTIONS) | set(CONSTANTS)


def _check_name(doc: Located, where: str, name: str, defined: set[str]) -> None:
    if not _PARAM_NAME.match(name):
        raise doc.error(where, "names are letters, digits and _, starting with a letter (up to 32)")
    if name in _RESERVED or name in library_modules():
        what = "a module of the library" if name in library_modules() else "a function or constant of formulas"
        raise doc.error(where, f"the name '{name}' is {what}; choose another name")
    if name in defined:
        raise doc.error(where, f"the name '{name}' is defined twice")


def _param(doc: Located, name: str, raw: Any, known: set[str] | None = None) -> ParamSpec:
    known = known or set()
    where = f"params.{name}"
    _check_name(doc, where, name, known)
    if not isinstance(raw, dict):
        raw = {"value": raw}
    forms = [f for f in PARAM_FORMS if f in raw]
    if len(forms) != 1:
        raise doc.error(where, f"give exactly one of {', '.join(PARAM_FORMS)}, as in {{integer: [10, 16]}}")
    form = forms[0]
    extra = {"integer": {"step"}, "real": {"step", "round"}, "choice": set(), "value": set(), "derived": {"round"},
             "robot": set()}[form] | ({"domain"} if form != "robot" else set())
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
    domain = _domain(doc, f"{where}.domain", raw["domain"]) if "domain" in raw else None
    if form == "value":
        return ParamSpec(name, form, value=raw["value"], domain=domain)
    if form == "derived":
        formula = _number_formula(doc, f"{where}.derived", raw["derived"], known)
        rnd = raw.get("round")
        if rnd is not None and (isinstance(rnd, bool) or not isinstance(rnd, int) or not 0 <= rnd <= 12):
            raise doc.error(f"{where}.round", f"expected 0 to 12 decimals, got {rnd!r}")
        return ParamSpec(name, form, round=rnd, formula=formula, domain=domain)
    if form == "choice":
        choices = _get(doc, f"{where}.choice", raw["choice"], list, "a list of values")
        if not choices:
            raise doc.error(f"{where}.choice", "the list of choices is empty")
        return ParamSpec(name, form, choices=tuple(choices), domain=domain)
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
    if domain is not None and not domain[0] <= low <= high <= domain[1]:
        raise doc.error(f"{where}.domain", f"the domain {list(domain)} must contain the drawn range [{low}, {high}]")
    return ParamSpec(name, form, low=low, high=high, step=step, round=rnd, domain=domain)


def _domain(doc: Located, where: str, raw: Any) -> tuple[float, float]:
    """``[low, high]``: the real values an exam or ``--set`` may give the parameter."""
    ok = (isinstance(raw, list) and len(raw) == 2
          and all(isinstance(b, (int, float)) and not isinstance(b, bool) for b in raw) and raw[0] <= raw[1])
    if not ok:
        raise doc.error(where, f"expected [low, high], the real values the parameter may be given, got {raw!r}")
    return float(raw[0]), float(raw[1])


def _part(doc: Located, key: str, raw: Any, kinds: set[str], known: set[str], solver: str | None = None,
          outputs: tuple[str, ...] = ()) -> PartSpec:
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
          {"unit", "mistakes", "alternatives", "carry_forward", "range"} | option_names)
    prompt = _get(doc, f"{where}.prompt", raw["prompt"], str, "text")
    answer = str(_get(doc, f"{where}.answer", raw["answer"], (str, int, float), "a formula (a computed name)"))
    answer_formula = _answer_formula(doc, f"{where}.answer", answer, known, solver, outputs)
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
        wrong = str(_get(doc, f"{mw}.answer", m["answer"], (str, int, float), "a formula (a computed name)"))
        _check_text(doc, f"{mw}.feedback", str(m["feedback"]))
        mistakes.append(Mistake(wrong, _get(doc, f"{mw}.feedback", m["feedback"], str, "text for the student"),
                                _answer_formula(doc, f"{mw}.answer", wrong, known, solver, outputs)))
    alternatives = []
    for i, a in enumerate(_get(doc, f"{where}.alternatives", raw.get("alternatives", []), list,
                               "a list of alternative answers ({answer, feedback, score})")):
        aw = f"{where}.alternatives.{i}"
        a = _mapping(doc, aw, a)
        _keys(doc, aw, a, {"answer", "feedback"}, {"score"})
        other = str(_get(doc, f"{aw}.answer", a["answer"], (str, int, float), "a formula (a computed name)"))
        feedback = _get(doc, f"{aw}.feedback", a["feedback"], str, "text for the student")
        _check_text(doc, f"{aw}.feedback", feedback)
        score = a.get("score", 1.0)
        if isinstance(score, bool) or not isinstance(score, (int, float)) or not 0 < score <= 1:
            raise doc.error(f"{aw}.score", f"expected a share of the points in (0, 1] (1: full credit), got {score!r}")
        if other == answer:
            raise doc.error(f"{aw}.answer", f"the alternative is the part's own answer ({answer}); give the other "
                            "reading's formula")
        alternatives.append(Alternative(other, feedback, float(score),
                                        _answer_formula(doc, f"{aw}.answer", other, known, solver, outputs)))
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
    return PartSpec(key, prompt, answer, kind, points, unit, options, tuple(mistakes), carry, bounds, answer_formula,
                    tuple(alternatives))


def _answer_formula(doc: Located, where: str, text: str, known: set[str], solver: str | None,
                    outputs: tuple[str, ...]) -> Formula:
    if solver and _PARAM_NAME.match(text) and text not in known:
        raise doc.error(where, f"the solver {solver} has no output '{text}'; it gives {', '.join(outputs)}"
                        + ("" if set(known) <= set(outputs) else " (or use a value of compute:)"))
    return _formula(doc, where, text, known)


def parse_template(text: str, path: str | Path | None = None, kinds: set[str] | None = None) -> Template:
    """Check a template file's text against the schema and return the :class:`Template`.

    A template names a Python solver, or says what it computes in ``compute:``
    formulas (or both: the formulas then also read the solver's outputs). Every name a
    formula reads must be defined above it; the solver must read only the template's
    parameters and give every output a part names.
    """
    from grader.exercises import get_solver  # the solver registry, imported lazily

    kinds = kinds if kinds is not None else set(KINDS)
    doc = load_yaml(text, path)
    data = _mapping(doc, "", doc.data)
    _keys(doc, "", data, {"id", "title", "topic", "section", "difficulty", "statement", "parts"},
          {"solver", "params", "tags", "constraints", "compute", "solution", "checks", "degenerate", "figures"})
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
    known: set[str] = set()
    for name, raw in raw_params.items():
        params_list.append(_param(doc, name, raw, known))
        known.add(name)
    params = tuple(params_list)
    raw_constraints = _get(doc, "constraints", data.get("constraints", []), list, "a list of constraints")
    constraints = tuple(_constraint(doc, f"constraints.{i}", c, known) for i, c in enumerate(raw_constraints))

    solver_name, spec, outputs = None, None, ()
    if "solver" in data:
        solver_name = _get(doc, "solver", data["solver"], str, "a solver name like encoders.gray_reading")
        try:
            spec = get_solver(solver_name)
        except KeyError as exc:
            raise doc.error("solver", exc.args[0]) from None
        for needed in spec.inputs:
            if needed not in known:
                raise doc.error("params", f"the solver {solver_name} reads the parameter '{needed}'; define it")
        outputs = spec.outputs
        known |= set(outputs)
    elif "compute" not in data:
        raise doc.error("", "say what the template computes: add compute: (named formulas), or a solver:")
    compute = []
    for name, raw in _mapping(doc, "compute", data.get("compute", {})).items():
        where = f"compute.{name}"
        _check_name(doc, where, name, known - set(outputs))
        compute.append((name, _formula(doc, where, raw, known)))
        known.add(name)

    raw_parts = _mapping(doc, "parts", data["parts"])
    if not raw_parts:
        raise doc.error("parts", "a template needs at least one part")
    parts = tuple(_part(doc, key, raw, kinds, known, solver_name, outputs) for key, raw in raw_parts.items())
    computed = {name for name, _ in compute}
    earlier: dict[str, PartSpec] = {}
    for part in parts:
        if part.carry is not None:
            where = f"parts.{part.key}.carry_forward.from"
            source = earlier.get(part.carry.source)
            if source is None:
                raise doc.error(where, f"'{part.carry.source}' is not a part before '{part.key}'")
            if source.answer in computed:
                pass  # the values computed after it are computed again from the student's
            elif spec is None or source.answer not in spec.carries:
                carried = ", ".join(spec.carries) if spec else "none"
                raise doc.error(where, f"the answer of part '{source.key}' ({source.answer}) cannot be taken from the "
                                f"student: carry forward needs it to be a value of compute: (or a solver output "
                                f"the solver carries: {carried})")
        earlier[part.key] = part

    # a solver may return extra values (Solution.values) it does not declare: with one,
    # the names of these formulas are checked when variants are drawn (rob1 validate)
    late = None if spec is not None else known
    solution = _solution(doc, data.get("solution"), late)
    if spec is None and not solution:
        raise doc.error("", "a template without a solver needs a worked solution: add solution: (a list of steps)")
    checks = _conditions(doc, "checks", data.get("checks", {}), late, "a check")
    degenerate = _conditions(doc, "degenerate", data.get("degenerate", {}), late, "a degeneracy")
    figures = _figures(doc, data.get("figures", []), late)
    _check_statement(doc, statement)
    if spec is None:
        _check_names(doc, known, [("statement", statement)]
                     + [(f"parts.{p.key}.prompt", p.prompt) for p in parts]
                     + [(f"parts.{p.key}.mistakes.{i}.feedback", m.feedback) for p in parts for i, m in enumerate(p.mistakes)]
                     + [(f"parts.{p.key}.alternatives.{i}.feedback", a.feedback) for p in parts
                        for i, a in enumerate(p.alternatives)]
                     + [(f"solution.{i}.{k}", getattr(step, k)) for i, step in enumerate(solution)
                        for k in ("title", "formula", "result", "note")]
                     + [(f"figures.{i}.caption", f.caption) for i, f in enumerate(figures)])
    return Template(tid, title, topic, section, difficulty, solver_name, params, statement, parts, tags,
                    Path(path) if path else None, constraints, tuple(compute), solution, checks, degenerate, figures,
                    digest(text))


def _solution(doc: Located, raw: Any, known: set[str]) -> tuple[StepSpec, ...]:
    if raw is None:
        return ()
    steps = []
    for i, step in enumerate(_get(doc, "solution", raw, list, "a list of steps (title, formula, result, note)")):
        where = f"solution.{i}"
        step = _mapping(doc, where, step)
        _keys(doc, where, step, {"title"}, {"formula", "result", "note", "when"})
        texts = {k: _get(doc, f"{where}.{k}", step.get(k, ""), str, "text") for k in ("title", "formula", "result", "note")}
        for k, t in texts.items():
            _check_text(doc, f"{where}.{k}", t)
        if not (texts["formula"] or texts["result"]):
            raise doc.error(where, "a step shows a formula or a result (or both)")
        when = _condition(doc, f"{where}.when", step["when"], known, "when") if "when" in step else None
        steps.append(StepSpec(texts["title"], texts["formula"], texts["result"], texts["note"], when))
    return tuple(steps)


def _conditions(doc: Located, field_name: str, raw: Any, known: set[str], what: str):
    items = _mapping(doc, field_name, raw)
    return tuple((str(name), _condition(doc, f"{field_name}.{name}", text, known, what)) for name, text in items.items())


def _figures(doc: Located, raw: Any, known: set[str]) -> tuple[FigureSpec, ...]:
    figures = []
    for i, fig in enumerate(_get(doc, "figures", raw, list, "a list of figures")):
        where = f"figures.{i}"
        fig = _mapping(doc, where, fig)
        _keys(doc, where, fig, {"name", "kind", "data"}, {"in", "caption"})
        name = _get(doc, f"{where}.name", fig["name"], str, "a short name (letters, digits, dashes)")
        if not _ID.match(name):
            raise doc.error(f"{where}.name", f"figure names are lower-case letters, digits and dashes, got {name!r}")
        kind = fig["kind"]
        if kind not in FIGURE_KINDS:
            raise doc.error(f"{where}.kind", f"unknown figure kind {kind!r}; kinds: {', '.join(FIGURE_KINDS)}")
        place = fig.get("in", "statement")
        if place not in FIGURE_PLACES:
            raise doc.error(f"{where}.in", f"a figure goes in the statement or in the key, got {place!r}")
        caption = _get(doc, f"{where}.caption", fig.get("caption", ""), str, "text")
        data = tuple((str(k), _formula(doc, f"{where}.data.{k}", v, known))
                     for k, v in _mapping(doc, f"{where}.data", fig["data"]).items())
        figures.append(FigureSpec(name, kind, place, caption, data))
    if len({f.name for f in figures}) != len(figures):
        raise doc.error("figures", "two figures have the same name")
    return tuple(figures)


def _check_text(doc: Located, where: str, text: str) -> None:
    from .statements import check_statement

    try:
        check_statement(text)
    except Exception as exc:  # jinja2.TemplateSyntaxError
        raise doc.error(where, f"the text does not compile: {exc}") from None


def _check_names(doc: Located, known: set[str], texts: list[tuple[str, str]]) -> None:
    """Every name a text prints is defined (a misspelt name is an error when the file
    loads, not when a variant is drawn)."""
    from .statements import undeclared_names

    for where, text in texts:
        if not text:
            continue
        unknown = sorted(undeclared_names(text) - known)
        if unknown:
            close = difflib.get_close_matches(unknown[0], sorted(known), n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise doc.error(where, f"the text prints '{unknown[0]}', which is not a parameter or a computed "
                            f"value{hint}")


def _check_statement(doc: Located, statement: str) -> None:
    from .statements import check_statement  # jinja2, imported lazily

    try:
        check_statement(statement)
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
        _keys(doc, where, raw, set(), {"template", "topic", "difficulty", "points", "params"})
        if ("template" in raw) == ("topic" in raw):
            raise doc.error(where, "give either a template id (template: ...) or a topic to draw from (topic: ...)")
        template = topic = difficulty = None
        if "template" in raw:
            template = _get(doc, f"{where}.template", raw["template"], str, "a template id")
            if "difficulty" in raw:
                raise doc.error(f"{where}.difficulty", "difficulty goes with topic, not with a template id")
        elif "params" in raw:
            raise doc.error(f"{where}.params", "params go with a template id: a question drawn by topic has no "
                            "parameters of its own")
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
            if float(points * 2) != int(points * 2):  # parts get whole or half points (variants.scaled_points)
                raise doc.error(f"{where}.points", f"expected whole or half points (such as 5 or 4.5), got {points}")
        given = _mapping(doc, f"{where}.params", raw.get("params", {}))
        questions.append(ExamQuestion(template, points, topic, difficulty, dict(given)))
    instructions = _get(doc, "instructions", data.get("instructions", ""), str, "text")
    course = _get(doc, "course", data.get("course", "Robotics 1"), str, "text")
    decimal_comma = _get(doc, "decimal_comma", data.get("decimal_comma", False), bool, "true or false")
    return Exam(eid, title, tuple(questions), instructions, course, Path(path) if path else None, decimal_comma,
                digest(text))
